//! An OpenGL 1.x fixed-function context in safe Rust, with GL's names, arguments and
//! error model: the lecture's code ports line by line.
//!
//! - [`Gl`] is the API: every `glXxxYyy` call as the method `xxx_yyy`, plus the GLU and
//!   GLUT calls a lighting program makes. illume's [`Context`] implements it; so do the
//!   Mesa backend and a recorder that prints C, so that one program draws on illume, on
//!   real GL, or becomes C source.
//! - The constants are GL's names without `GL_` ([`LIGHT0`], [`POSITION`],
//!   [`COLOR_BUFFER_BIT`]), with GL's values.
//! - [`Recorder`] is the recorder: a [`Gl`] whose calls become a C program on real GL.
//! - [`glu`] holds GLU's matrix formulas and [`matrix`] Mesa's, each with the precision
//!   of the real call.
//!
//! Inside, [`Context`] and [`Recorder`] are each a directory of modules by idea
//! (`context/`: state and errors, the `Gl` calls, capabilities and raster state,
//! lighting, matrices, vertices and client arrays, draws, shapes, framebuffer, queries;
//! `recorder/`: the calls, enum names, literals, arrays, queries, matrices, the C
//! program around them); the README has the table.
//!
//! The lecture's lighting example, line by line:
//!
//! ```
//! use illume_gl::*;
//! let mut gl = Context::new(96, 64);
//! gl.enable(LIGHTING);
//! gl.enable(LIGHT0);
//! gl.enable(DEPTH_TEST);
//! gl.lightfv(LIGHT0, AMBIENT, &[0.0, 0.0, 0.0, 1.0]);
//! gl.lightfv(LIGHT0, DIFFUSE, &[1.0, 1.0, 1.0, 1.0]);
//! gl.lightfv(LIGHT0, SPECULAR, &[1.0, 1.0, 1.0, 1.0]);
//! gl.materialfv(FRONT, DIFFUSE, &[0.0, 0.0, 1.0, 1.0]);
//! gl.materialfv(FRONT, SPECULAR, &[1.0, 1.0, 1.0, 1.0]);
//! gl.materialf(FRONT, SHININESS, 50.0);
//! gl.clear(COLOR_BUFFER_BIT | DEPTH_BUFFER_BIT);
//! gl.matrix_mode(PROJECTION);
//! gl.load_identity();
//! gl.glu_perspective(40.0, 1.5, 1.0, 20.0);
//! gl.matrix_mode(MODELVIEW);
//! gl.load_identity();
//! gl.glu_look_at(5.0, 3.0, 2.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0);
//! gl.lightfv(LIGHT0, POSITION, &[0.0, 10.0, 10.0, 1.0]); // after the camera: fixed in the scene
//! gl.translatef(0.0, 1.2, 0.0);
//! gl.rotatef(30.0, 0.0, 1.0, 0.0);
//! gl.glut_solid_teapot(1.0);
//! assert_eq!(gl.get_error(), NO_ERROR);
//! let mut px = vec![0u8; 96 * 64 * 4];
//! gl.read_pixels(0, 0, 96, 64, RGBA, UNSIGNED_BYTE, &mut px);
//! assert!(px.chunks(4).any(|p| p[2] > 100 && p[0] < 50), "a blue teapot");
//! ```

mod api;
pub mod arrays;
mod consts;
mod context;
pub mod glu;
pub mod matrix;
pub mod quadric;
mod recorder;
pub mod solid;
pub mod wire;

pub use api::{Gl, draw_mesh};
pub use consts::*;
pub use context::{Context, depth_uint};
pub use illume_shade::Kernel;
pub use recorder::Recorder;

/// The README's example, compiled and run as a doctest.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
