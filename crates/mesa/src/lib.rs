//! Mesa's OpenGL (llvmpipe) as an [`illume_gl::Gl`]: the reference illume checks itself
//! against, behind the same trait as illume's own context.
//!
//! 1. **Loaded at run time.** Nothing links Mesa: the workspace builds without it, and
//!    [`MesaGl::new`] fails with an [`Error`] naming what to install when it is missing.
//! 2. **OSMesa, else EGL.** `libOSMesa.so.8` where it exists; where it does not (Mesa
//!    25.1 removed it), `libEGL.so.1`'s surfaceless platform with a compatibility-profile
//!    context drawing into a pbuffer. `ILLUME_MESA=osmesa` or `ILLUME_MESA=egl`
//!    forces one ([`Backend::from_env`]); both give the same pixels (tested).
//! 3. **The trait, forwarded.** [`MesaGl`] passes each call to Mesa's entry point of the
//!    same name. Where a Rust slice stands for a C pointer, its length is checked first:
//!    too short is `GL_INVALID_VALUE` without calling Mesa, and the errors this backend
//!    records merge with Mesa's own `glGetError` so that the first error wins, as in GL.
//!    Client arrays are copied into storage the backend owns, and draws never let Mesa
//!    read past them.
//! 4. **illume's extensions.** `glShadeModel(ILLUME_PHONG)` draws the following lit
//!    primitives with a generated GLSL program that evaluates GL's lighting equation per
//!    pixel ([`phong`]).
//! 5. **The raw layer.** [`MesaContext`] (one context, its buffers, GLU, reading pixels,
//!    compiling programs) and [`GlFns`] (the C entry points) are public too, for callers
//!    that need what the trait does not offer (a float colour buffer, GLSL).
//!
//! The files: `loader` and `ffi` load Mesa and its entry points, `context` is
//! [`MesaContext`], `gl/` is [`MesaGl`] (`mod.rs` its state and error merging,
//! `calls.rs` the `Gl` calls, `client_arrays.rs`, `per_pixel.rs` for `ILLUME_PHONG`,
//! `queries.rs`), [`phong`] and `programs` the per-pixel lighting and its GLSL.
//!
//! Every `unsafe` block of this crate (the FFI) says why it is sound.

mod context;
mod ffi;
mod gl;
mod loader;
pub mod phong;
#[cfg(feature = "programs")]
pub mod programs;

pub use context::{Backend, ColorFormat, GluPath, MesaContext};
pub use ffi::{GLboolean, GLenum, GLint, GLsizei, GLuint, GlFns, consts};
pub use gl::MesaGl;
/// GLU's `gluLookAt` rotation (the fallback when the real GLU does not reach a context).
pub use illume_gl::glu::look_at_rotation as glu_look_at_rotation;

/// Why a Mesa context could not be made or used.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Error {
    /// A library is missing; `detail` says what to install (and why loading failed).
    NotInstalled {
        /// The library (or libraries) tried.
        library: &'static str,
        /// What to install, and the loader's message.
        detail: String,
    },
    /// A library loaded but lacks an entry point.
    MissingFunction {
        /// The library.
        library: &'static str,
        /// The missing function.
        name: &'static str,
    },
    /// `ILLUME_MESA` names no backend.
    BadBackend(String),
    /// A context size outside 1..=16384.
    BadSize {
        /// The width asked for.
        width: u32,
        /// The height asked for.
        height: u32,
    },
    /// Creating or binding the context failed.
    Context(String),
    /// A GLSL program did not compile or link (with the info log).
    Shader(String),
    /// GL reported an error code.
    Gl {
        /// `glGetError`'s code.
        code: u32,
        /// What was being done.
        what: String,
    },
}

impl std::fmt::Display for Error {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Error::NotInstalled { detail, .. } => f.write_str(detail),
            Error::MissingFunction { library, name } => {
                write!(f, "{library} does not provide {name}")
            }
            Error::BadBackend(v) => {
                write!(f, "ILLUME_MESA={v:?}: expected \"osmesa\" or \"egl\"")
            }
            Error::BadSize { width, height } => {
                write!(f, "bad context size {width}x{height} (each side 1..=16384)")
            }
            Error::Context(m) | Error::Shader(m) => f.write_str(m),
            Error::Gl { code, what } => write!(f, "GL error 0x{code:04X} after {what}"),
        }
    }
}

impl std::error::Error for Error {}

/// The start of [`Error::NotInstalled`]'s message when OSMesa is missing.
pub const OSMESA_MISSING: &str = loader::OSMESA_MISSING;
/// The start of [`Error::NotInstalled`]'s message when EGL is missing.
pub const EGL_MISSING: &str = loader::EGL_MISSING;
