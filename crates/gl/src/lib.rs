//! An OpenGL 1.x fixed-function context in safe Rust, with GL's names, arguments and
//! error model: the lecture's code ports line by line.
//!
//! - [`Gl`] is the API: every `glXxxYyy` call as the method `xxx_yyy`, plus the GLU and
//!   GLUT calls a lighting program makes. The Mesa backend and a recorder that prints C
//!   implement it too, so one program draws on illume, on real GL, or becomes C source.
//! - The constants are GL's names without `GL_` ([`LIGHT0`], [`POSITION`],
//!   [`COLOR_BUFFER_BIT`]), with GL's values.
//! - [`glu`] holds GLU's matrix formulas, computed with GLU's precision.

mod api;
mod consts;
pub mod glu;

pub use api::{Gl, draw_mesh};
pub use consts::*;
