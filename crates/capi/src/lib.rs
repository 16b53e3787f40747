//! illume's GL 1.x context behind the C ABI: one shared library that is `libGL.so.1`,
//! `libGLU.so.1` and `libglut.so.3.12` at once, so that a GLUT program compiled and
//! linked against Mesa and freeglut runs on illume unchanged, with `LD_LIBRARY_PATH`.
//!
//! - [`gl`]: the `gl*` entry points illume-gl implements, with their C names and
//!   prototypes, forwarded to this thread's [`illume_gl::Context`]; pointers are checked
//!   (null where GL needs values is `GL_INVALID_VALUE`) and client arrays are read when the
//!   draw runs, as GL reads them.
//! - [`glu`]: `gluLookAt`, `gluPerspective`, `gluOrtho2D` and the quadrics
//!   ([`illume_gl::quadric::Quadric`]'s tessellation, GLU 9.0's).
//! - [`glut`]: freeglut's window, callbacks and main loop: off-screen without `DISPLAY`
//!   (`ILLUME_FRAMES=N` stops after N frames, `ILLUME_OUT=pattern%04d.png` writes each
//!   frame), an X11 window (minifb) with one; the solid and wire shapes.
//! - [`named`]: every other entry point of GL 1.0-1.5, GLU and freeglut's headers,
//!   exported so that programs load: each prints one line naming itself the first time
//!   and records `GL_INVALID_OPERATION`.
//!
//! [`entry_points`] is the one table of what is implemented and what is only named;
//! the README's list is generated from it (a test checks they agree).
//!
//! The exported functions are `#[no_mangle] extern "C"` items, private to Rust: they
//! are this crate's interface to C, not to Rust.

/// Defines exported C functions and a table of their names.
///
/// `exports!(TABLE; fn glName(args) -> ret { body } ...)` makes each function
/// `#[no_mangle] extern "C"` and `TABLE` the list of their names.
macro_rules! exports {
    ($table:ident; $( $(#[doc = $doc:literal])* fn $name:ident ( $($arg:ident : $ty:ty),* $(,)? ) $(-> $ret:ty)? $body:block )* ) => {
        $(
            $(#[doc = $doc])*
            #[unsafe(no_mangle)]
            #[allow(non_snake_case, clippy::too_many_arguments)]
            extern "C" fn $name( $($arg : $ty),* ) $(-> $ret)? $body
        )*
        /// The names of the functions this module exports.
        pub(crate) const $table: &[&str] = &[ $(stringify!($name)),* ];
    };
}

pub mod gl;
pub mod glu;
pub mod glut;
pub mod named;
mod state;
mod window;

/// Whether an exported entry point is implemented or only named.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Status {
    /// Forwarded to illume's context, GLU's or GLUT's code.
    Implemented,
    /// Exported so that programs load; prints its name once and records
    /// `GL_INVALID_OPERATION`.
    OnlyNamed,
}

/// Every exported entry point with its library (`"GL"`, `"GLU"`, `"GLUT"`) and status,
/// sorted by name within each library.
pub fn entry_points() -> Vec<(&'static str, &'static str, Status)> {
    let mut all = Vec::new();
    let lists: [(&str, &[&'static str], Status); 6] = [
        ("GL", gl::IMPLEMENTED, Status::Implemented),
        ("GLU", glu::IMPLEMENTED, Status::Implemented),
        ("GLUT", glut::IMPLEMENTED, Status::Implemented),
        ("GL", named::GL, Status::OnlyNamed),
        ("GLU", named::GLU, Status::OnlyNamed),
        ("GLUT", named::GLUT, Status::OnlyNamed),
    ];
    for (library, names, status) in lists {
        all.extend(names.iter().map(|&n| (n, library, status)));
    }
    all.sort_by_key(|&(name, library, _)| (library, name));
    all
}
