//! [`MesaGl`]: [`illume_gl::Gl`] forwarded to Mesa, with slices checked, client arrays
//! owned, and errors merged in GL's first-error-wins order.

use std::collections::HashMap;
use std::ffi::c_void;

use illume_gl::*;

use crate::Error;
use crate::context::{Backend, ColorFormat, MesaContext};
use crate::ffi::{GLuint, GlFns};
use crate::phong::{PhongLight, PhongSetup, sources};

/// Mesa's OpenGL (llvmpipe) behind [`illume_gl::Gl`]: each call goes to Mesa's entry
/// point of the same name.
///
/// What the backend adds to plain forwarding, so that no call sequence can make Mesa read
/// or write outside Rust's memory, and errors follow GL's model:
///
/// - **Slices.** A slice shorter than the parameter needs records `INVALID_VALUE`
///   without calling Mesa, unless the call fails anyway (a bad enum, or a call not
///   allowed between `begin` and `end`): then Mesa gets a zero-padded copy and records
///   its own error.
/// - **Errors.** [`Gl::record_error`] merges with Mesa's error flag: the first error,
///   whoever detected it, is what [`Gl::get_error`] returns. Between `begin` and `end`,
///   where `glGetError` is itself an error, the backend makes Mesa record the error
///   through a call Mesa rejects with that code without changing state.
/// - **Client arrays.** [`Gl::vertex_pointer`], [`Gl::normal_pointer`] and
///   [`Gl::color_pointer`] copy the slice (type `FLOAT`, a stride that is a multiple of
///   4); [`Gl::draw_arrays`] and [`Gl::draw_elements`] skip every primitive with an
///   element past an enabled array's end and draw the rest. Other client arrays (texture
///   coordinates, ...) cannot be enabled (`INVALID_ENUM`), nor the pack parameters that
///   move `glReadPixels`' output (`PACK_ROW_LENGTH`, `PACK_SKIP_*`, `PACK_IMAGE_HEIGHT`).
/// - **`read_pixels`** takes RGB or RGBA with UNSIGNED_BYTE (else `INVALID_ENUM`) and
///   checks the slice against width, height, format and `PACK_ALIGNMENT`.
/// - **[`ILLUME_PHONG`]** as the shade model draws lit primitives with a GLSL program
///   ([`crate::phong`]) made for the enabled lights and light model at each draw (cached).
///   Mesa's own shade model is `SMOOTH` meanwhile; `get_integerv(SHADE_MODEL)` answers
///   `ILLUME_PHONG`.
/// - **GLU**: [`Gl::glu_look_at`] and [`Gl::glu_perspective`] call the real `libGLU`
///   when its `gl*` calls reach this context ([`crate::GluPath::Real`]), else GLU's
///   formulas ([`crate::glu_look_at_rotation`], [`illume_gl::glu::perspective_matrix`]).
///
/// Not `Send`: a GL context is current on one thread. Several `MesaGl`s may be used in
/// turn on one thread; each call makes its context current first.
pub struct MesaGl {
    ctx: MesaContext,
    f: &'static GlFns,
    /// The first error since the last `get_error`, when it has been taken out of Mesa's
    /// flag or was detected here (`NO_ERROR`: look at Mesa's flag).
    pending: u32,
    /// Between a `glBegin` Mesa accepted and its `glEnd`.
    in_begin: bool,
    /// Vertex, normal and colour arrays.
    arrays: [ClientArray; 3],
    /// `PACK_ALIGNMENT` as Mesa holds it.
    pack_alignment: usize,
    /// Whether the shade model is [`ILLUME_PHONG`].
    phong: bool,
    /// The phong program in use for the current draw, if any.
    phong_active: bool,
    /// Linked phong programs by set-up.
    programs: HashMap<PhongSetup, GLuint>,
}

const VERTEX: usize = 0;
const NORMAL: usize = 1;
const COLOR: usize = 2;

/// `glPixelStorei` parameters that move where `glReadPixels` writes.
const PACK_LAYOUT: [u32; 5] = [0x0D02, 0x0D03, 0x0D04, 0x806C, 0x806D];

fn is_light(light: u32) -> bool {
    (LIGHT0..LIGHT0 + 8).contains(&light)
}

fn is_face(face: u32) -> bool {
    matches!(face, FRONT | BACK | FRONT_AND_BACK)
}

/// `data`, or a zero-padded copy of it, as `N` values: what Mesa may read.
fn padded<T: Copy + Default, const N: usize>(data: &[T]) -> [T; N] {
    let mut out = [T::default(); N];
    let n = data.len().min(N);
    out[..n].copy_from_slice(&data[..n]);
    out
}

impl MesaGl {
    /// A `width x height` context (RGBA8, 24-bit depth, 8-bit stencil) of the backend
    /// `ILLUME_MESA` names, or OSMesa if it loads and EGL's surfaceless platform if it
    /// does not; GL's default state.
    ///
    /// # Errors
    /// [`Error::NotInstalled`] naming what to install ("Mesa's OSMesa is not installed:
    /// apt-get install libosmesa6", and EGL's packages when both are missing), and
    /// [`MesaContext::new`]'s other errors.
    pub fn new(width: u32, height: u32) -> Result<MesaGl, Error> {
        Ok(MesaGl::from_context(MesaContext::new(
            width,
            height,
            ColorFormat::Rgba8,
        )?))
    }

    /// [`MesaGl::new`] through `backend`.
    ///
    /// # Errors
    /// As [`MesaGl::new`].
    pub fn with_backend(width: u32, height: u32, backend: Backend) -> Result<MesaGl, Error> {
        Ok(MesaGl::from_context(MesaContext::with_backend(
            width,
            height,
            ColorFormat::Rgba8,
            backend,
        )?))
    }

    /// The trait over an existing context (in GL's default state: the backend's own
    /// bookkeeping of client arrays and pack alignment starts from the defaults).
    #[must_use]
    pub fn from_context(ctx: MesaContext) -> MesaGl {
        let f = ctx.fns();
        MesaGl {
            ctx,
            f,
            pending: NO_ERROR,
            in_begin: false,
            arrays: Default::default(),
            pack_alignment: 4,
            phong: false,
            phong_active: false,
            programs: HashMap::new(),
        }
    }

    /// The context underneath (for what the trait does not offer).
    #[must_use]
    pub fn context(&self) -> &MesaContext {
        &self.ctx
    }

    /// Which interface the context goes through.
    #[must_use]
    pub fn backend(&self) -> Backend {
        self.ctx.backend()
    }

    /// The GL functions, with this context made current.
    #[inline]
    fn f(&self) -> &'static GlFns {
        self.ctx.make_current();
        self.f
    }

    /// Moves Mesa's error flag into `pending` (outside `begin`/`end` only, where
    /// `glGetError` is allowed), keeping the first.
    fn sync(&mut self) {
        let e = self.f().glGetError();
        if self.pending == NO_ERROR {
            self.pending = e;
        }
    }

    /// Records `INVALID_OPERATION` for a call not allowed between `begin` and `end` that
    /// the backend does not forward; `true` when inside.
    fn refuse_in_begin(&mut self) -> bool {
        if self.in_begin {
            self.record_error(INVALID_OPERATION);
        }
        self.in_begin
    }

    /// Makes Mesa itself record `error` between `begin` and `end` (where `glGetError` is
    /// not allowed), through a call it rejects with that code and no state change;
    /// `false` for codes no such call gives.
    fn provoke(&self, error: u32) -> bool {
        let f = self.f();
        match error {
            // Not allowed between glBegin and glEnd.
            INVALID_OPERATION => f.glLoadIdentity(),
            // Allowed, and checked: a shininess below 0.
            INVALID_VALUE => f.glMaterialf(FRONT, SHININESS, -1.0),
            // Allowed, and checked: face 0.
            INVALID_ENUM => f.glMaterialf(0, SHININESS, 0.0),
            _ => return false,
        }
        true
    }
}

impl std::fmt::Debug for MesaGl {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("MesaGl")
            .field("backend", &self.ctx.backend())
            .field("width", &self.ctx.width())
            .field("height", &self.ctx.height())
            .finish_non_exhaustive()
    }
}

mod calls;
mod client_arrays;
mod per_pixel;
mod queries;

use client_arrays::{ClientArray, FOREIGN_ARRAYS};
use queries::get_count;
