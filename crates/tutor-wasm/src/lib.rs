//! The lighting tutor's WebAssembly module: [`illume_tutor::Tutor`] behind a few plain
//! `extern "C"` functions, for the page's hand-written script (`tutor.js`, written by
//! `cargo xtask tutor`).
//!
//! Why plain exports and not wasm-bindgen: the boundary is six calls that pass numbers,
//! one UTF-8 buffer each way and the frame's bytes; wasm-bindgen would need its
//! command-line tool installed at the exact version of the crate on every machine that
//! builds the site, for glue that is here forty lines of JavaScript.
//!
//! The protocol (all addresses and lengths in bytes of the module's memory):
//! 1. `tutor_input(len)` returns the address of a buffer of `len` bytes; the script
//!    writes a JSON command there (UTF-8);
//! 2. `tutor_command(len)` runs it ([`illume_tutor::Tutor::command`]) and returns the
//!    length of the JSON reply, which is at `tutor_output()`;
//! 3. `tutor_render()` draws the state and returns the address of its
//!    `width * height * 4` RGBA bytes (row 0 at the top; width and height are in every
//!    reply);
//! 4. `tutor_frame()` is the address of the frame last drawn, by `tutor_render` or by the
//!    `render_scene` command (any scene file's text, for tests);
//! 5. `tutor_export(kind)` puts the scene file (`kind` 0) or the C program (1) at
//!    `tutor_output()` and returns its length.
//!
//! Addresses stay valid until the next call. The module is single-threaded: on
//! `wasm32-unknown-unknown` no thread can start, and illume's rayon pools run on this one
//! (`rayon`'s global pool falls back to the calling thread, and `illume_gl::Context`'s own
//! pools to none).

use std::cell::RefCell;

use illume_tutor::Tutor;

struct Module {
    tutor: Tutor,
    input: Vec<u8>,
    output: String,
}

thread_local! {
    static MODULE: RefCell<Module> = RefCell::new(Module {
        tutor: Tutor::new(),
        input: Vec::new(),
        output: String::new(),
    });
}

/// The address of a zeroed input buffer of `len` bytes for the next [`tutor_command`].
#[unsafe(no_mangle)]
pub extern "C" fn tutor_input(len: usize) -> usize {
    MODULE.with_borrow_mut(|m| {
        m.input.clear();
        m.input.resize(len, 0);
        m.input.as_ptr() as usize
    })
}

/// Runs the JSON command in the first `len` bytes of the input buffer and returns the
/// length of the reply at [`tutor_output`].
#[unsafe(no_mangle)]
pub extern "C" fn tutor_command(len: usize) -> usize {
    MODULE.with_borrow_mut(|m| {
        let len = len.min(m.input.len());
        let reply = match std::str::from_utf8(&m.input[..len]) {
            Ok(text) => m.tutor.command(text),
            Err(e) => format!(r#"{{"ok":false,"error":"the command is not UTF-8: {e}"}}"#),
        };
        m.output = reply;
        m.output.len()
    })
}

/// The address of the last reply or export.
#[unsafe(no_mangle)]
pub extern "C" fn tutor_output() -> usize {
    MODULE.with_borrow(|m| m.output.as_ptr() as usize)
}

/// Draws the state; returns the address of the frame's RGBA bytes.
#[unsafe(no_mangle)]
pub extern "C" fn tutor_render() -> usize {
    MODULE.with_borrow_mut(|m| m.tutor.render().as_ptr() as usize)
}

/// The address of the frame last drawn (by [`tutor_render`] or the `render_scene`
/// command; its size is in that command's reply).
#[unsafe(no_mangle)]
pub extern "C" fn tutor_frame() -> usize {
    MODULE.with_borrow(|m| m.tutor.frame().as_ptr() as usize)
}

/// Puts the scene file (`kind` 0) or the C/GLUT program (`kind` 1) at [`tutor_output`]
/// and returns its length.
#[unsafe(no_mangle)]
pub extern "C" fn tutor_export(kind: u32) -> usize {
    MODULE.with_borrow_mut(|m| {
        m.output = if kind == 0 {
            m.tutor.export_toml()
        } else {
            m.tutor.export_c()
        };
        m.output.len()
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The protocol natively: a command through the buffers, then a frame.
    #[test]
    fn a_command_and_a_frame_through_the_exports() {
        let command = br#"{"cmd":"view"}"#;
        let at = tutor_input(command.len());
        assert_ne!(at, 0);
        MODULE.with_borrow_mut(|m| m.input.copy_from_slice(command));
        let len = tutor_command(command.len());
        let reply = MODULE.with_borrow(|m| m.output.clone());
        assert_eq!(reply.len(), len);
        assert!(reply.starts_with(r#"{"ok":true"#), "{reply}");
        assert_ne!(tutor_render(), 0);
        assert!(tutor_export(0) > 0);
        assert!(MODULE.with_borrow(|m| m.output.contains("[[light]]")));
    }
}
