//! The current context: one illume [`Context`] per thread (GL's "current context" is
//! per thread too), created by `glutCreateWindow`, and the client arrays C programs
//! point at.
//!
//! Every exported call borrows the context only for the call itself, never across a
//! callback into the program, so that callbacks can make GL calls.

use std::cell::RefCell;
use std::collections::HashSet;
use std::sync::Mutex;

use illume_gl::{Context, Gl, INVALID_OPERATION};

thread_local! {
    static CURRENT: RefCell<Option<Current>> = const { RefCell::new(None) };
}

/// A client array as `glVertexPointer` and friends set it: the program's pointer, read
/// when a draw call runs, as GL reads it.
#[derive(Clone, Copy)]
pub(crate) struct ClientArray {
    /// Components per element.
    pub(crate) size: i32,
    /// GL's type of each component.
    pub(crate) type_: u32,
    /// Bytes from one element to the next (0: tightly packed).
    pub(crate) stride: i32,
    /// The program's memory.
    pub(crate) pointer: *const u8,
}

/// The context and what the C ABI keeps beside it.
pub(crate) struct Current {
    /// illume's GL context.
    pub(crate) gl: Context,
    /// `glVertexPointer`, `glNormalPointer`, `glColorPointer`.
    pub(crate) arrays: [Option<ClientArray>; 3],
    /// Whether the vertex, normal and colour arrays are enabled, as the context last
    /// said outside `glBegin`/`glEnd` ([`Current::refresh_enabled`]): `glArrayElement`
    /// runs inside them, where GL allows no query.
    pub(crate) enabled: [bool; 3],
    /// The vertex, normal and colour arrays as packed floats, and `glDrawElements`'
    /// indices as `u32`: rebuilt for each draw in buffers kept here, so that a program
    /// drawing frame after frame allocates nothing per draw.
    pub(crate) scratch: Scratch,
}

/// The buffers a draw through client arrays converts the program's arrays into.
#[derive(Default)]
pub(crate) struct Scratch {
    /// One per client array: vertex, normal, colour.
    pub(crate) floats: [Vec<f32>; 3],
    /// `glDrawElements`' indices.
    pub(crate) indices: Vec<u32>,
}

impl Current {
    /// Reads the three client-array flags from the context into [`Current::enabled`],
    /// leaving its error state as it was.
    pub(crate) fn refresh_enabled(&mut self) {
        let pending = self.gl.get_error();
        let arrays = [
            illume_gl::VERTEX_ARRAY,
            illume_gl::NORMAL_ARRAY,
            illume_gl::COLOR_ARRAY,
        ];
        let flags = arrays.map(|a| self.gl.is_enabled(a));
        let inside_begin_end = self.gl.get_error() != illume_gl::NO_ERROR;
        if !inside_begin_end {
            self.enabled = flags;
        }
        if pending != illume_gl::NO_ERROR {
            self.gl.record_error(pending);
        }
    }
}

/// Makes a `width` x `height` context current on this thread (replacing any).
pub(crate) fn make_current(width: u32, height: u32) {
    CURRENT.with(|c| {
        *c.borrow_mut() = Some(Current {
            gl: Context::new(width, height),
            arrays: [None; 3],
            enabled: [false; 3],
            scratch: Scratch::default(),
        })
    });
}

/// Drops this thread's context (`glutDestroyWindow`).
pub(crate) fn release() {
    CURRENT.with(|c| *c.borrow_mut() = None);
}

/// `f` on this thread's context and arrays; `R::default()` when there is none (GL calls
/// without a current context do nothing) or when it is already borrowed (a GL call made
/// from inside a GL call, which C cannot do).
pub(crate) fn with_current<R: Default>(f: impl FnOnce(&mut Current) -> R) -> R {
    CURRENT.with(|c| match c.try_borrow_mut() {
        Ok(mut c) => c.as_mut().map(f).unwrap_or_default(),
        Err(_) => R::default(),
    })
}

/// `f` on this thread's GL context; `R::default()` without one.
pub(crate) fn with_gl<R: Default>(f: impl FnOnce(&mut Context) -> R) -> R {
    with_current(|c| f(&mut c.gl))
}

static REPORTED: Mutex<Option<HashSet<&'static str>>> = Mutex::new(None);

/// What an entry point illume only names does: prints `illume: NAME is not implemented`
/// on stderr the first time it is called, and, for a `gl*` call, records
/// `GL_INVALID_OPERATION` in the current context.
pub(crate) fn only_named(name: &'static str) {
    let first = {
        let mut set = REPORTED.lock().unwrap_or_else(|e| e.into_inner());
        set.get_or_insert_with(HashSet::new).insert(name)
    };
    if first {
        eprintln!("illume: {name} is not implemented (only named); calls to it do nothing");
    }
    if name.starts_with("gl") && !name.starts_with("glu") && !name.starts_with("glut") {
        with_gl(|gl| gl.record_error(INVALID_OPERATION));
    }
}
