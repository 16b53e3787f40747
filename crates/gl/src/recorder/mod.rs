//! [`Recorder`]: a [`Gl`] that writes the calls it receives as a C program, so that a
//! program written against [`Gl`] also runs on real GL (`gcc scene.c -lglut -lGLU -lGL -lm`).
//!
//! Principles:
//!
//! 1. **The C program is the same program.** Each call becomes the C call of the same
//!    name (`gl.lightfv(LIGHT0, POSITION, &p)` is
//!    `glLightfv(GL_LIGHT0, GL_POSITION, (const GLfloat[]){0.0f, 10.0f, 10.0f, 1.0f});`),
//!    GLU and GLUT calls included (`gluLookAt(...)`, `glutSolidTeapot(1.0)`), so the C
//!    side uses the real libraries rather than illume's expansion of them.
//! 2. **Exact values.** A float is printed as its shortest decimal that reads back to
//!    the same bits (Rust's `{:?}`, plus `f` for `GLfloat`; doubles without it); NaN and
//!    infinities as math.h's `NAN` and `INFINITY` (a NaN keeps its sign, not its payload).
//!    Enums are printed by name, values illume does not name in hexadecimal.
//! 3. **No call reads outside its data.** Checks that protect memory are made here, as
//!    [`crate::Context`] and the Mesa backend make them: a slice shorter than its
//!    parameter needs, an array type other than `FLOAT`, an index past an array's end.
//!    Such a call is written as a comment and recorded as GL's error; the primitives of a
//!    draw that reach past an enabled array's end are dropped, as [`Gl::draw_elements`]
//!    documents.
//! 4. **Queries are real C.** `get_error`, `glGet*`, `glIsEnabled` and `glReadPixels` are
//!    made by the C program, which prints what they answer on stderr. The recorder does
//!    not run GL, with one exception: it keeps the modelview and projection stacks (with
//!    illume-gl's formulas, GLU's included), because programs read the matrices back and
//!    load them again (`illume_render::draw_scene` keeps the camera's view that way).
//!    `get_floatv(MODELVIEW_MATRIX | PROJECTION_MATRIX)` answers that matrix, and the C
//!    program keeps GL's own answer in a variable (`modelview_1`) which a later
//!    `glLoadMatrixf`/`glMultMatrixf` of the same values names instead of literals, so
//!    the C program uses exactly what real GL computed. Otherwise [`Gl::get_error`]
//!    answers the errors of point 3 (else `NO_ERROR`), [`Gl::is_enabled`] `false`, and
//!    the other `glGet*` calls and [`Gl::read_pixels`] leave their output slices as they
//!    are.
//!
//! What has no GL 1.x equivalent: [`ILLUME_PHONG`] is written as `glShadeModel(GL_SMOOTH)`
//! with a comment (real GL lights per vertex, so the C program's picture is Gouraud's),
//! and [`ILLUME_SPECULAR_MODEL`] as a comment only (GL's `(n.h)^s` stays).
//!
//! This file holds the recorder's state, its statements and refused calls; `gl` is
//! `impl Gl for Recorder` (each call's C statement), `names` the C names of enums and
//! integers (a table), `literals` floats and `static const` arrays, `arrays` the client
//! arrays and draws, `queries` the queries, `matrices` the tracked stacks, `program` the
//! GLUT program around the calls ([`Recorder::finish`]).

use std::collections::HashMap;
use std::fmt::Write as _;

use illume_math::{Mat4, Vec3};

use crate::api::Gl;
use crate::consts::*;
use crate::{glu, matrix};

/// GL's (and Mesa's) matrix stack depth.
const MAX_STACK_DEPTH: usize = 32;

/// A [`Gl`] that appends each call to C source text; [`Recorder::finish`] wraps it in a
/// complete GLUT program.
///
/// The program opens a `width x height` single-buffered window
/// (`GLUT_RGBA | GLUT_ALPHA | GLUT_DEPTH | GLUT_STENCIL | GLUT_SINGLE`: `GLUT_ALPHA` so
/// that destination-alpha blend factors see an alpha channel, as in illume's RGBA8
/// buffer), makes the recorded calls in its display function, then reads the whole
/// window back with `glReadPixels` and writes it as a binary PPM (P6, rows top-down) to
/// the path in `argv[1]` and exits: no main-loop wait, so a test can run it
/// (`xvfb-run -a ./scene out.ppm`). GL errors that the recorded `get_error` calls (and
/// one last check at the end) find are printed on stderr, as are the answers of queries.
/// It compiles with `gcc -Wall` without warnings.
///
/// ```
/// use illume_gl::*;
/// let mut gl = Recorder::new(64, 48);
/// gl.enable(LIGHTING);
/// gl.lightfv(LIGHT0, POSITION, &[0.0, 10.0, 10.0, 1.0]);
/// gl.glut_solid_teapot(1.0);
/// assert_eq!(
///     gl.calls(),
///     "glEnable(GL_LIGHTING);\n\
///      glLightfv(GL_LIGHT0, GL_POSITION, (const GLfloat[]){0.0f, 10.0f, 10.0f, 1.0f});\n\
///      glutSolidTeapot(1.0);\n"
/// );
/// let c = gl.finish();
/// assert!(c.contains("glutInitWindowSize(64, 48);"));
/// ```
#[derive(Debug)]
pub struct Recorder {
    width: u32,
    height: u32,
    /// The display function's statements, one call a line, indented inside begin/end.
    body: String,
    /// `static const` client and index arrays, before the display function.
    statics: String,
    /// Arrays already written, by element type and bits: identical data is written once.
    written: HashMap<(&'static str, Vec<u32>), String>,
    /// The first error detected here since the last `get_error` (point 3 of the module doc).
    pending: u32,
    /// Between `begin` and `end`.
    in_begin: bool,
    /// Vertex, normal and colour arrays: (enabled, readable elements).
    client: [(bool, usize); 3],
    /// `PACK_ALIGNMENT`, for the size of `glReadPixels`' buffer.
    pack_alignment: usize,
    /// How many `get_error` calls so far (their labels in the C program).
    checks: usize,
    /// Which C helpers the body uses (only those are written: `-Wall` warns about unused ones).
    uses_floats: bool,
    uses_ints: bool,
    /// The modelview and projection stacks (never empty), and which one is current
    /// (`None`: another mode, not tracked).
    stacks: [Vec<Mat4>; 2],
    mode: Option<usize>,
    /// Matrices read back with `glGetFloatv`: their values and the C variable holding them.
    read_back: Vec<([u32; 16], String)>,
}

const VERTEX: usize = 0;
const NORMAL: usize = 1;
const COLOR: usize = 2;

impl Recorder {
    /// A recorder for a `width x height` window, with no calls yet.
    #[must_use]
    pub fn new(width: u32, height: u32) -> Recorder {
        Recorder {
            width,
            height,
            body: String::new(),
            statics: String::new(),
            written: HashMap::new(),
            pending: NO_ERROR,
            in_begin: false,
            client: [(false, 0); 3],
            pack_alignment: 4,
            checks: 0,
            uses_floats: false,
            uses_ints: false,
            stacks: [vec![Mat4::IDENTITY], vec![Mat4::IDENTITY]],
            mode: Some(0),
            read_back: Vec::new(),
        }
    }

    /// The calls recorded so far, one statement a line (the display function's body,
    /// without its indentation; the client arrays it names are in [`Recorder::finish`]'s
    /// program only).
    #[must_use]
    pub fn calls(&self) -> &str {
        &self.body
    }

    /// Appends one statement, indented inside `begin`/`end`.
    fn line(&mut self, s: &str) {
        if self.in_begin {
            self.body.push_str("    ");
        }
        self.body.push_str(s);
        self.body.push('\n');
    }

    /// A call that is not made (it would read outside its data): a comment, and `error`
    /// recorded as GL would.
    fn refuse(&mut self, call: &str, why: &str, error: u32) {
        let s = format!(
            "/* {call}: not made, {why} (illume records {}) */",
            enum_name(error, Kind::Any)
        );
        self.line(&s);
        self.record_error(error);
    }

    /// `ILLUME_SPECULAR_MODEL`'s value, written as a comment.
    fn specular_model(&mut self, value: i64) {
        let s = match u32::try_from(value) {
            Ok(ILLUME_HALF_VECTOR) => {
                "/* illume: ILLUME_SPECULAR_MODEL = ILLUME_HALF_VECTOR is GL's own (n.h)^s: nothing to call */"
            }
            Ok(ILLUME_REFLECTION) => {
                "/* illume: ILLUME_SPECULAR_MODEL = ILLUME_REFLECTION, the seed's (r.v)^s, has no GL equivalent: GL keeps (n.h)^s */"
            }
            _ => "/* illume: ILLUME_SPECULAR_MODEL with an invalid value: nothing to call */",
        };
        self.line(s);
    }
}

mod arrays;
mod gl;
mod literals;
mod matrices;
mod names;
mod program;
mod queries;
#[cfg(test)]
mod tests;

#[cfg(test)]
use names::NAMES;
use names::{Kind, boolean, clear_bits, enum_name, get_count, int, uint};
