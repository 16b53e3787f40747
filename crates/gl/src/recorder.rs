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

/// `(value, C name)` for every constant of [`crate::consts`] but illume's own.
macro_rules! names {
    ($($name:ident),* $(,)?) => { &[$(($name, concat!("GL_", stringify!($name)))),*] };
}

/// The reverse table of GL's enumerants: every name of [`crate::consts`] (a test keeps it
/// complete). Values 0 and 1 have several names (`GL_POINTS`, `GL_ZERO`, `GL_FALSE`...):
/// those are chosen by the parameter ([`Kind`]), not from this table; so are glClear's
/// bits ([`clear_bits`]), which share values with enums (`GL_COLOR_BUFFER_BIT` is
/// `GL_LIGHT0`'s 0x4000).
const NAMES: &[(u32, &str)] = names![
    FALSE,
    TRUE,
    NO_ERROR,
    INVALID_ENUM,
    INVALID_VALUE,
    INVALID_OPERATION,
    STACK_OVERFLOW,
    STACK_UNDERFLOW,
    OUT_OF_MEMORY,
    POINTS,
    LINES,
    LINE_LOOP,
    LINE_STRIP,
    TRIANGLES,
    TRIANGLE_STRIP,
    TRIANGLE_FAN,
    QUADS,
    QUAD_STRIP,
    POLYGON,
    DEPTH_BUFFER_BIT,
    ACCUM_BUFFER_BIT,
    STENCIL_BUFFER_BIT,
    COLOR_BUFFER_BIT,
    CULL_FACE,
    LIGHTING,
    COLOR_MATERIAL,
    DEPTH_TEST,
    STENCIL_TEST,
    NORMALIZE,
    DITHER,
    BLEND,
    SCISSOR_TEST,
    RESCALE_NORMAL,
    LIGHT0,
    LIGHT1,
    LIGHT2,
    LIGHT3,
    LIGHT4,
    LIGHT5,
    LIGHT6,
    LIGHT7,
    VERTEX_ARRAY,
    NORMAL_ARRAY,
    COLOR_ARRAY,
    BYTE,
    UNSIGNED_BYTE,
    SHORT,
    UNSIGNED_SHORT,
    INT,
    UNSIGNED_INT,
    FLOAT,
    DOUBLE,
    MATRIX_MODE,
    MODELVIEW,
    PROJECTION,
    TEXTURE,
    MODELVIEW_STACK_DEPTH,
    PROJECTION_STACK_DEPTH,
    MODELVIEW_MATRIX,
    PROJECTION_MATRIX,
    MAX_MODELVIEW_STACK_DEPTH,
    MAX_PROJECTION_STACK_DEPTH,
    AMBIENT,
    DIFFUSE,
    SPECULAR,
    POSITION,
    SPOT_DIRECTION,
    SPOT_EXPONENT,
    SPOT_CUTOFF,
    CONSTANT_ATTENUATION,
    LINEAR_ATTENUATION,
    QUADRATIC_ATTENUATION,
    EMISSION,
    SHININESS,
    AMBIENT_AND_DIFFUSE,
    LIGHT_MODEL_LOCAL_VIEWER,
    LIGHT_MODEL_TWO_SIDE,
    LIGHT_MODEL_AMBIENT,
    LIGHT_MODEL_COLOR_CONTROL,
    SINGLE_COLOR,
    SEPARATE_SPECULAR_COLOR,
    FRONT,
    BACK,
    FRONT_AND_BACK,
    CW,
    CCW,
    FLAT,
    SMOOTH,
    NEVER,
    LESS,
    EQUAL,
    LEQUAL,
    GREATER,
    NOTEQUAL,
    GEQUAL,
    ALWAYS,
    ZERO,
    KEEP,
    REPLACE,
    INCR,
    DECR,
    INVERT,
    INCR_WRAP,
    DECR_WRAP,
    ONE,
    SRC_COLOR,
    ONE_MINUS_SRC_COLOR,
    SRC_ALPHA,
    ONE_MINUS_SRC_ALPHA,
    DST_ALPHA,
    ONE_MINUS_DST_ALPHA,
    DST_COLOR,
    ONE_MINUS_DST_COLOR,
    SRC_ALPHA_SATURATE,
    UNPACK_ALIGNMENT,
    PACK_ALIGNMENT,
    RGB,
    RGBA,
    CURRENT_COLOR,
    CURRENT_NORMAL,
    SHADE_MODEL,
    COLOR_MATERIAL_FACE,
    COLOR_MATERIAL_PARAMETER,
    CULL_FACE_MODE,
    FRONT_FACE,
    DEPTH_WRITEMASK,
    DEPTH_CLEAR_VALUE,
    DEPTH_FUNC,
    STENCIL_CLEAR_VALUE,
    STENCIL_FUNC,
    STENCIL_VALUE_MASK,
    STENCIL_FAIL,
    STENCIL_PASS_DEPTH_FAIL,
    STENCIL_PASS_DEPTH_PASS,
    STENCIL_REF,
    STENCIL_WRITEMASK,
    VIEWPORT,
    BLEND_DST,
    BLEND_SRC,
    SCISSOR_BOX,
    COLOR_CLEAR_VALUE,
    COLOR_WRITEMASK,
    MAX_LIGHTS,
    MAX_VIEWPORT_DIMS,
    RED_BITS,
    GREEN_BITS,
    BLUE_BITS,
    ALPHA_BITS,
    DEPTH_BITS,
    STENCIL_BITS,
];

/// The names GL gives 0..=9 as primitive modes.
const PRIMITIVES: [&str; 10] = [
    "GL_POINTS",
    "GL_LINES",
    "GL_LINE_LOOP",
    "GL_LINE_STRIP",
    "GL_TRIANGLES",
    "GL_TRIANGLE_STRIP",
    "GL_TRIANGLE_FAN",
    "GL_QUADS",
    "GL_QUAD_STRIP",
    "GL_POLYGON",
];

/// What an enum parameter holds, which decides the names of 0 and 1.
#[derive(Clone, Copy)]
enum Kind {
    /// Any enum: 0 and 1 (ambiguous) are printed as numbers.
    Any,
    /// A primitive mode: 0..=9 are `GL_POINTS`..`GL_POLYGON`.
    Primitive,
    /// A blend factor or stencil operation: 0 is `GL_ZERO`, 1 `GL_ONE`.
    Factor,
}

/// `value`'s name in C for a parameter of `kind`, or its hexadecimal value.
fn enum_name(value: u32, kind: Kind) -> String {
    let named = match (kind, value) {
        (Kind::Primitive, v) if (v as usize) < PRIMITIVES.len() => Some(PRIMITIVES[v as usize]),
        (Kind::Factor, 0) => Some("GL_ZERO"),
        (Kind::Factor, 1) => Some("GL_ONE"),
        (_, 0 | 1) => None,
        (_, v) => NAMES
            .iter()
            .find(|(n, name)| *n == v && !name.ends_with("_BUFFER_BIT"))
            .map(|(_, name)| *name),
    };
    match named {
        Some(name) => name.to_string(),
        None if value <= 9 => value.to_string(),
        None => format!("0x{value:04X}"),
    }
}

/// `glClear`'s mask as `GL_COLOR_BUFFER_BIT | ...`, unknown bits in hexadecimal.
fn clear_bits(mask: u32) -> String {
    let bits = [
        (COLOR_BUFFER_BIT, "GL_COLOR_BUFFER_BIT"),
        (DEPTH_BUFFER_BIT, "GL_DEPTH_BUFFER_BIT"),
        (STENCIL_BUFFER_BIT, "GL_STENCIL_BUFFER_BIT"),
        (ACCUM_BUFFER_BIT, "GL_ACCUM_BUFFER_BIT"),
    ];
    let mut parts: Vec<String> = bits
        .iter()
        .filter(|(b, _)| mask & b != 0)
        .map(|(_, n)| n.to_string())
        .collect();
    let rest = bits.iter().fold(mask, |m, (b, _)| m & !b);
    if rest != 0 || parts.is_empty() {
        parts.push(format!("0x{rest:X}"));
    }
    parts.join(" | ")
}

/// `GL_TRUE` or `GL_FALSE`.
fn boolean(b: bool) -> &'static str {
    if b { "GL_TRUE" } else { "GL_FALSE" }
}

/// A `GLint` literal (`INT_MIN` written so that it stays an `int`).
fn int(v: i32) -> String {
    if v == i32::MIN {
        "(-2147483647 - 1)".to_string()
    } else {
        v.to_string()
    }
}

/// A `GLuint` literal in hexadecimal (masks).
fn uint(v: u32) -> String {
    format!("0x{v:X}u")
}

/// Values a `glGet*v(pname)` writes, for the pnames illume knows (`None`: another).
fn get_count(pname: u32) -> Option<usize> {
    Some(match pname {
        MODELVIEW_MATRIX | PROJECTION_MATRIX => 16,
        VIEWPORT | SCISSOR_BOX | COLOR_CLEAR_VALUE | COLOR_WRITEMASK | CURRENT_COLOR
        | LIGHT_MODEL_AMBIENT => 4,
        CURRENT_NORMAL => 3,
        MAX_VIEWPORT_DIMS => 2,
        p if NAMES.iter().any(|(v, _)| *v == p) && p > 1 => 1,
        _ => return None,
    })
}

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

    /// The current matrix, when tracked and outside begin/end (where GL refuses matrix calls).
    fn top(&mut self) -> Option<&mut Mat4> {
        if self.in_begin {
            return None;
        }
        let stack = &mut self.stacks[self.mode?];
        stack.last_mut()
    }

    /// `C = C * m` on the tracked matrix.
    fn mult(&mut self, m: Mat4) {
        if let Some(t) = self.top() {
            *t *= m;
        }
    }

    /// `m` as C: the variable that holds these values read back from GL, or literals.
    fn matrix_f(&self, m: &[f32]) -> String {
        let bits: Vec<u32> = m.iter().map(|v| v.to_bits()).collect();
        match self.read_back.iter().rev().find(|(b, _)| b[..] == bits[..]) {
            Some((_, name)) => name.clone(),
            None => Self::floats(m),
        }
    }

    /// The calls recorded so far, one statement a line (the display function's body,
    /// without its indentation; the client arrays it names are in [`Recorder::finish`]'s
    /// program only).
    #[must_use]
    pub fn calls(&self) -> &str {
        &self.body
    }

    /// The complete C program: includes, the client arrays, the display function with
    /// the recorded calls, and `main` (see [`Recorder`]).
    #[must_use]
    pub fn finish(self) -> String {
        let (w, h) = (self.width, self.height);
        let mut c = String::new();
        c.push_str(PROLOGUE);
        if self.uses_floats {
            c.push_str(SHOW_FLOATS);
        }
        if self.uses_ints {
            c.push_str(SHOW_INTS);
        }
        if !self.statics.is_empty() {
            c.push_str("\n/* Client arrays and indices. */\n");
            c.push_str(&self.statics);
        }
        c.push_str("\n/* The recorded calls. */\nstatic void draw(void)\n{\n");
        for line in self.body.lines() {
            let _ = writeln!(c, "    {line}");
        }
        c.push_str("}\n");
        let _ = write!(
            c,
            "{}",
            EPILOGUE
                .replace("@W@", &w.to_string())
                .replace("@H@", &h.to_string())
        );
        c
    }

    /// `v` as a C `GLfloat` literal that reads back to the same bits (`0.1f`, `1e-7f`,
    /// `-0.0f`); NaN and infinities as math.h's `NAN`, `-NAN`, `INFINITY`, `-INFINITY`
    /// (a NaN's payload is not kept).
    #[must_use]
    pub fn float_literal(v: f32) -> String {
        if v.is_nan() {
            if v.is_sign_negative() { "-NAN" } else { "NAN" }.to_string()
        } else if v.is_infinite() {
            if v < 0.0 { "-INFINITY" } else { "INFINITY" }.to_string()
        } else {
            format!("{v:?}f")
        }
    }

    /// `v` as a C `GLdouble` literal that reads back to the same bits (`0.1`, `1e300`),
    /// NaN and infinities as in [`Recorder::float_literal`].
    #[must_use]
    pub fn double_literal(v: f64) -> String {
        if v.is_nan() {
            if v.is_sign_negative() { "-NAN" } else { "NAN" }.to_string()
        } else if v.is_infinite() {
            if v < 0.0 { "-INFINITY" } else { "INFINITY" }.to_string()
        } else {
            format!("{v:?}")
        }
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

    /// `(const GLfloat[]){...}` of `v`.
    fn floats(v: &[f32]) -> String {
        let items: Vec<String> = v.iter().map(|&x| Self::float_literal(x)).collect();
        format!("(const GLfloat[]){{{}}}", items.join(", "))
    }

    /// `(const GLdouble[]){...}` of `v`.
    fn doubles(v: &[f64]) -> String {
        let items: Vec<String> = v.iter().map(|&x| Self::double_literal(x)).collect();
        format!("(const GLdouble[]){{{}}}", items.join(", "))
    }

    /// `(const GLint[]){...}` of `v`, an enum-valued parameter by name when `as_enum`.
    fn ints(v: &[i32], as_enum: bool) -> String {
        let items: Vec<String> = v
            .iter()
            .map(|&x| {
                if as_enum {
                    enum_name(x as u32, Kind::Any)
                } else {
                    int(x)
                }
            })
            .collect();
        format!("(const GLint[]){{{}}}", items.join(", "))
    }

    /// The first `n` values of `v`, or all of them when `n` is 0 (an unknown pname: GL
    /// answers `GL_INVALID_ENUM` and reads nothing), at least one (C has no empty array).
    fn used<T: Copy + Default>(v: &[T], n: usize) -> Vec<T> {
        let mut out: Vec<T> = if n == 0 { v.to_vec() } else { v[..n].to_vec() };
        if out.is_empty() {
            out.push(T::default());
        }
        out
    }

    /// The name of a static array holding `items` (written once per distinct content).
    fn static_array(&mut self, c_type: &'static str, bits: Vec<u32>, items: Vec<String>) -> String {
        if let Some(name) = self.written.get(&(c_type, bits.clone())) {
            return name.clone();
        }
        let prefix = if c_type == "GLuint" {
            "indices"
        } else {
            "array"
        };
        let name = format!("{prefix}_{}", self.written.len());
        let _ = writeln!(
            self.statics,
            "static const {c_type} {name}[{}] = {{",
            items.len().max(1)
        );
        let per_line = if c_type == "GLuint" { 12 } else { 6 };
        if items.is_empty() {
            self.statics.push_str("    0,\n");
        }
        for chunk in items.chunks(per_line) {
            let _ = writeln!(self.statics, "    {},", chunk.join(", "));
        }
        self.statics.push_str("};\n");
        self.written.insert((c_type, bits), name.clone());
        name
    }

    /// `gl*Pointer` for array `which` after the checks that keep GL inside the data.
    fn set_pointer(&mut self, which: usize, size: i32, type_: u32, stride: i32, pointer: &[f32]) {
        let call = match which {
            VERTEX => "glVertexPointer",
            NORMAL => "glNormalPointer",
            _ => "glColorPointer",
        };
        let sizes: &[i32] = match which {
            VERTEX => &[2, 3, 4],
            NORMAL => &[3],
            _ => &[3, 4],
        };
        if self.in_begin {
            return self.refuse(call, "between glBegin and glEnd", INVALID_OPERATION);
        }
        if stride < 0 {
            return self.refuse(call, "a negative stride", INVALID_VALUE);
        }
        if type_ != FLOAT {
            return self.refuse(call, "the data is GLfloat", INVALID_ENUM);
        }
        if !sizes.contains(&size) || stride % 4 != 0 {
            return self.refuse(call, "size or stride", INVALID_VALUE);
        }
        let step = if stride == 0 {
            size as usize
        } else {
            stride as usize / 4
        };
        self.client[which].1 = crate::arrays::element_count(pointer.len(), size as usize, step);
        let items = pointer.iter().map(|&x| Self::float_literal(x)).collect();
        let bits = pointer.iter().map(|x| x.to_bits()).collect();
        let name = self.static_array("GLfloat", bits, items);
        let s = if which == NORMAL {
            format!("{call}(GL_FLOAT, {stride}, {name});")
        } else {
            format!("{call}({size}, GL_FLOAT, {stride}, {name});")
        };
        self.line(&s);
    }

    /// Tracks `glEnableClientState`/`glDisableClientState` (also through `glEnable`).
    fn track_client_state(&mut self, array: u32, on: bool) {
        let which = match array {
            VERTEX_ARRAY => VERTEX,
            NORMAL_ARRAY => NORMAL,
            COLOR_ARRAY => COLOR,
            _ => return,
        };
        if !self.in_begin {
            self.client[which].0 = on;
        }
    }

    /// Elements every enabled array holds (`usize::MAX` when none is enabled).
    fn readable(&self) -> usize {
        self.client
            .iter()
            .filter(|(on, _)| *on)
            .map(|(_, n)| *n)
            .min()
            .unwrap_or(usize::MAX)
    }

    /// `glDrawElements` of `indices` (all readable) from a static index array.
    fn draw_indices(&mut self, mode: u32, indices: &[u32]) {
        if indices.is_empty() {
            return;
        }
        let items = indices.iter().map(|i| format!("{i}u")).collect();
        let name = self.static_array("GLuint", indices.to_vec(), items);
        let s = format!(
            "glDrawElements({}, {}, GL_UNSIGNED_INT, {name});",
            enum_name(mode, Kind::Primitive),
            indices.len()
        );
        self.line(&s);
    }

    /// A query's answer printed on stderr: `helper(label, v, n)` after `call` into `v`.
    fn query(&mut self, c_type: &str, call: &str, args: &str, n: usize) {
        let helper = if c_type == "GLfloat" {
            self.uses_floats = true;
            "show_floats"
        } else {
            self.uses_ints = true;
            "show_ints"
        };
        let label = format!("{call}({})", args.replace(", v", ""));
        self.line("{");
        self.line(&format!("    {c_type} v[16] = {{0}};"));
        self.line(&format!("    {call}({args});"));
        if c_type == "GLboolean" {
            self.line("    GLint iv[16];");
            self.line("    for (int i = 0; i < 16; i++) iv[i] = v[i];");
            self.line(&format!("    {helper}(\"{label}\", iv, {n});"));
        } else {
            self.line(&format!("    {helper}(\"{label}\", v, {n});"));
        }
        self.line("}");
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

/// The program's start: includes and the error check.
const PROLOGUE: &str = r#"/* A GL 1.x program recorded by illume (illume_gl::Recorder).
 * Build: gcc -Wall scene.c -lglut -lGLU -lGL -lm
 * Run:   ./a.out out.ppm   (draws once, writes the window as a binary PPM, exits) */
#include <GL/freeglut.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

static const char *out_path;

static const char *error_name(GLenum e)
{
    switch (e) {
    case GL_NO_ERROR: return "GL_NO_ERROR";
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "an unknown error";
    }
}

/* glGetError() at a recorded point: an error is printed on stderr. */
static void check_error(const char *where)
{
    GLenum e = glGetError();
    if (e != GL_NO_ERROR)
        fprintf(stderr, "%s: glGetError() = %s (0x%04X)\n", where, error_name(e), e);
}
"#;

/// Prints a float query's answer.
const SHOW_FLOATS: &str = r#"
static void show_floats(const char *what, const GLfloat *v, int n)
{
    fprintf(stderr, "%s =", what);
    for (int i = 0; i < n; i++)
        fprintf(stderr, " %.9g", v[i]);
    fputc('\n', stderr);
}
"#;

/// Prints an integer or boolean query's answer.
const SHOW_INTS: &str = r#"
static void show_ints(const char *what, const GLint *v, int n)
{
    fprintf(stderr, "%s =", what);
    for (int i = 0; i < n; i++)
        fprintf(stderr, " %d", v[i]);
    fputc('\n', stderr);
}
"#;

/// The display function and `main` (`@W@` and `@H@` the window size).
const EPILOGUE: &str = r#"
/* The window as a binary PPM (P6, rows top-down) at out_path. */
static void write_ppm(void)
{
    const int w = @W@, h = @H@;
    GLubyte *rgb = malloc((size_t)w * (size_t)h * 3 + 1);
    if (rgb == NULL) {
        fprintf(stderr, "out of memory\n");
        exit(1);
    }
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    check_error("glReadPixels of the window");
    FILE *f = fopen(out_path, "wb");
    if (f == NULL) {
        perror(out_path);
        exit(1);
    }
    fprintf(f, "P6\n%d %d\n255\n", w, h);
    for (int y = h - 1; y >= 0; y--)
        fwrite(rgb + (size_t)y * (size_t)w * 3, 3, (size_t)w, f);
    if (fclose(f) != 0) {
        perror(out_path);
        exit(1);
    }
    free(rgb);
}

static void display(void)
{
    draw();
    glFinish();
    check_error("at the end of the recorded calls");
    write_ppm();
    exit(0);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    if (argc < 2) {
        fprintf(stderr, "usage: %s OUT.ppm\n", argv[0]);
        return 2;
    }
    out_path = argv[1];
    glutInitDisplayMode(GLUT_RGBA | GLUT_ALPHA | GLUT_DEPTH | GLUT_STENCIL | GLUT_SINGLE);
    glutInitWindowSize(@W@, @H@);
    if (glutGet(GLUT_SCREEN_WIDTH) < @W@ || glutGet(GLUT_SCREEN_HEIGHT) < @H@)
        fprintf(stderr, "warning: the window is larger than the screen; pixels outside it are undefined\n");
    glutCreateWindow("illume");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
"#;

impl Gl for Recorder {
    fn enable(&mut self, cap: u32) {
        self.line(&format!("glEnable({});", enum_name(cap, Kind::Any)));
        self.track_client_state(cap, true);
    }
    fn disable(&mut self, cap: u32) {
        self.line(&format!("glDisable({});", enum_name(cap, Kind::Any)));
        self.track_client_state(cap, false);
    }
    fn is_enabled(&mut self, cap: u32) -> bool {
        let name = enum_name(cap, Kind::Any);
        self.line(&format!(
            "fprintf(stderr, \"glIsEnabled({name}) = %d\\n\", glIsEnabled({name}));"
        ));
        false
    }

    fn lightf(&mut self, light: u32, pname: u32, param: f32) {
        let s = format!(
            "glLightf({}, {}, {});",
            enum_name(light, Kind::Any),
            enum_name(pname, Kind::Any),
            Self::float_literal(param)
        );
        self.line(&s);
    }
    fn lightfv(&mut self, light: u32, pname: u32, params: &[f32]) {
        let n = crate::arrays::light_param_count(pname);
        if params.len() < n {
            return self.refuse("glLightfv", "too few values", INVALID_VALUE);
        }
        let s = format!(
            "glLightfv({}, {}, {});",
            enum_name(light, Kind::Any),
            enum_name(pname, Kind::Any),
            Self::floats(&Self::used(params, n))
        );
        self.line(&s);
    }
    fn lighti(&mut self, light: u32, pname: u32, param: i32) {
        let s = format!(
            "glLighti({}, {}, {});",
            enum_name(light, Kind::Any),
            enum_name(pname, Kind::Any),
            int(param)
        );
        self.line(&s);
    }
    fn lightiv(&mut self, light: u32, pname: u32, params: &[i32]) {
        let n = crate::arrays::light_param_count(pname);
        if params.len() < n {
            return self.refuse("glLightiv", "too few values", INVALID_VALUE);
        }
        let s = format!(
            "glLightiv({}, {}, {});",
            enum_name(light, Kind::Any),
            enum_name(pname, Kind::Any),
            Self::ints(&Self::used(params, n), false)
        );
        self.line(&s);
    }

    fn light_modelf(&mut self, pname: u32, param: f32) {
        if pname == ILLUME_SPECULAR_MODEL {
            return self.specular_model(param as i64);
        }
        let s = format!(
            "glLightModelf({}, {});",
            enum_name(pname, Kind::Any),
            Self::float_literal(param)
        );
        self.line(&s);
    }
    fn light_modelfv(&mut self, pname: u32, params: &[f32]) {
        if pname == ILLUME_SPECULAR_MODEL {
            return self.specular_model(params.first().map_or(-1, |&v| v as i64));
        }
        let n = crate::arrays::light_model_param_count(pname);
        if params.len() < n {
            return self.refuse("glLightModelfv", "too few values", INVALID_VALUE);
        }
        let s = format!(
            "glLightModelfv({}, {});",
            enum_name(pname, Kind::Any),
            Self::floats(&Self::used(params, n))
        );
        self.line(&s);
    }
    fn light_modeli(&mut self, pname: u32, param: i32) {
        if pname == ILLUME_SPECULAR_MODEL {
            return self.specular_model(i64::from(param as u32));
        }
        let value = if pname == LIGHT_MODEL_COLOR_CONTROL {
            enum_name(param as u32, Kind::Any)
        } else {
            int(param)
        };
        let s = format!("glLightModeli({}, {value});", enum_name(pname, Kind::Any));
        self.line(&s);
    }
    fn light_modeliv(&mut self, pname: u32, params: &[i32]) {
        if pname == ILLUME_SPECULAR_MODEL {
            return self.specular_model(params.first().map_or(-1, |&v| i64::from(v as u32)));
        }
        let n = crate::arrays::light_model_param_count(pname);
        if params.len() < n {
            return self.refuse("glLightModeliv", "too few values", INVALID_VALUE);
        }
        let s = format!(
            "glLightModeliv({}, {});",
            enum_name(pname, Kind::Any),
            Self::ints(&Self::used(params, n), pname == LIGHT_MODEL_COLOR_CONTROL)
        );
        self.line(&s);
    }

    fn materialf(&mut self, face: u32, pname: u32, param: f32) {
        let s = format!(
            "glMaterialf({}, {}, {});",
            enum_name(face, Kind::Any),
            enum_name(pname, Kind::Any),
            Self::float_literal(param)
        );
        self.line(&s);
    }
    fn materialfv(&mut self, face: u32, pname: u32, params: &[f32]) {
        let n = crate::arrays::material_param_count(pname);
        if params.len() < n {
            return self.refuse("glMaterialfv", "too few values", INVALID_VALUE);
        }
        let s = format!(
            "glMaterialfv({}, {}, {});",
            enum_name(face, Kind::Any),
            enum_name(pname, Kind::Any),
            Self::floats(&Self::used(params, n))
        );
        self.line(&s);
    }
    fn materiali(&mut self, face: u32, pname: u32, param: i32) {
        let s = format!(
            "glMateriali({}, {}, {});",
            enum_name(face, Kind::Any),
            enum_name(pname, Kind::Any),
            int(param)
        );
        self.line(&s);
    }
    fn materialiv(&mut self, face: u32, pname: u32, params: &[i32]) {
        let n = crate::arrays::material_param_count(pname);
        if params.len() < n {
            return self.refuse("glMaterialiv", "too few values", INVALID_VALUE);
        }
        let s = format!(
            "glMaterialiv({}, {}, {});",
            enum_name(face, Kind::Any),
            enum_name(pname, Kind::Any),
            Self::ints(&Self::used(params, n), false)
        );
        self.line(&s);
    }
    fn color_material(&mut self, face: u32, mode: u32) {
        let s = format!(
            "glColorMaterial({}, {});",
            enum_name(face, Kind::Any),
            enum_name(mode, Kind::Any)
        );
        self.line(&s);
    }
    fn shade_model(&mut self, mode: u32) {
        if mode == ILLUME_PHONG {
            self.line(
                "glShadeModel(GL_SMOOTH); /* illume: ILLUME_PHONG (per-pixel lighting) has no GL 1.x equivalent: Gouraud instead */",
            );
        } else {
            self.line(&format!("glShadeModel({});", enum_name(mode, Kind::Any)));
        }
    }
    fn front_face(&mut self, mode: u32) {
        self.line(&format!("glFrontFace({});", enum_name(mode, Kind::Any)));
    }
    fn cull_face(&mut self, mode: u32) {
        self.line(&format!("glCullFace({});", enum_name(mode, Kind::Any)));
    }
    fn depth_func(&mut self, func: u32) {
        self.line(&format!("glDepthFunc({});", enum_name(func, Kind::Any)));
    }
    fn depth_mask(&mut self, flag: bool) {
        self.line(&format!("glDepthMask({});", boolean(flag)));
    }
    fn color_mask(&mut self, red: bool, green: bool, blue: bool, alpha: bool) {
        let s = format!(
            "glColorMask({}, {}, {}, {});",
            boolean(red),
            boolean(green),
            boolean(blue),
            boolean(alpha)
        );
        self.line(&s);
    }
    fn stencil_func(&mut self, func: u32, reference: i32, mask: u32) {
        let s = format!(
            "glStencilFunc({}, {}, {});",
            enum_name(func, Kind::Any),
            int(reference),
            uint(mask)
        );
        self.line(&s);
    }
    fn stencil_op(&mut self, sfail: u32, dpfail: u32, dppass: u32) {
        let s = format!(
            "glStencilOp({}, {}, {});",
            enum_name(sfail, Kind::Factor),
            enum_name(dpfail, Kind::Factor),
            enum_name(dppass, Kind::Factor)
        );
        self.line(&s);
    }
    fn stencil_mask(&mut self, mask: u32) {
        self.line(&format!("glStencilMask({});", uint(mask)));
    }
    fn blend_func(&mut self, sfactor: u32, dfactor: u32) {
        let s = format!(
            "glBlendFunc({}, {});",
            enum_name(sfactor, Kind::Factor),
            enum_name(dfactor, Kind::Factor)
        );
        self.line(&s);
    }
    fn scissor(&mut self, x: i32, y: i32, width: i32, height: i32) {
        let s = format!(
            "glScissor({}, {}, {}, {});",
            int(x),
            int(y),
            int(width),
            int(height)
        );
        self.line(&s);
    }
    fn clear_color(&mut self, red: f32, green: f32, blue: f32, alpha: f32) {
        let s = format!(
            "glClearColor({}, {}, {}, {});",
            Self::float_literal(red),
            Self::float_literal(green),
            Self::float_literal(blue),
            Self::float_literal(alpha)
        );
        self.line(&s);
    }
    fn clear_depth(&mut self, depth: f64) {
        self.line(&format!("glClearDepth({});", Self::double_literal(depth)));
    }
    fn clear_stencil(&mut self, s: i32) {
        self.line(&format!("glClearStencil({});", int(s)));
    }
    fn clear(&mut self, mask: u32) {
        self.line(&format!("glClear({});", clear_bits(mask)));
    }
    fn viewport(&mut self, x: i32, y: i32, width: i32, height: i32) {
        let s = format!(
            "glViewport({}, {}, {}, {});",
            int(x),
            int(y),
            int(width),
            int(height)
        );
        self.line(&s);
    }
    fn pixel_storei(&mut self, pname: u32, param: i32) {
        if !matches!(pname, PACK_ALIGNMENT | UNPACK_ALIGNMENT) {
            // The other pack parameters move where glReadPixels writes.
            return self.refuse(
                "glPixelStorei",
                "only the alignments are recorded",
                INVALID_ENUM,
            );
        }
        self.line(&format!(
            "glPixelStorei({}, {});",
            enum_name(pname, Kind::Any),
            int(param)
        ));
        if !self.in_begin && pname == PACK_ALIGNMENT && matches!(param, 1 | 2 | 4 | 8) {
            self.pack_alignment = param as usize;
        }
    }
    fn read_pixels(
        &mut self,
        x: i32,
        y: i32,
        width: i32,
        height: i32,
        format: u32,
        type_: u32,
        pixels: &mut [u8],
    ) {
        if width < 0 || height < 0 {
            return self.refuse("glReadPixels", "a negative size", INVALID_VALUE);
        }
        let components = match (format, type_) {
            (RGBA, UNSIGNED_BYTE) => 4,
            (RGB, UNSIGNED_BYTE) => 3,
            _ => return self.refuse("glReadPixels", "RGB or RGBA bytes only", INVALID_ENUM),
        };
        let (w, h) = (width as usize, height as usize);
        let row = w * components;
        let stride = row.div_ceil(self.pack_alignment) * self.pack_alignment;
        let needed = if w == 0 || h == 0 {
            0
        } else {
            (h - 1) * stride + row
        };
        if pixels.len() < needed {
            return self.refuse("glReadPixels", "the buffer is too small", INVALID_VALUE);
        }
        self.line("{");
        self.line(&format!("    static GLubyte pixels[{}];", needed.max(1)));
        self.line(&format!(
            "    glReadPixels({}, {}, {width}, {height}, {}, GL_UNSIGNED_BYTE, pixels);",
            int(x),
            int(y),
            enum_name(format, Kind::Any)
        ));
        self.line("}");
    }
    fn finish(&mut self) {
        self.line("glFinish();");
    }
    fn flush(&mut self) {
        self.line("glFlush();");
    }
    fn get_error(&mut self) -> u32 {
        self.checks += 1;
        self.line(&format!("check_error(\"glGetError #{}\");", self.checks));
        std::mem::replace(&mut self.pending, NO_ERROR)
    }

    fn get_floatv(&mut self, pname: u32, params: &mut [f32]) {
        let count = get_count(pname);
        if count.is_some_and(|n| params.len() < n) {
            return self.refuse("glGetFloatv", "too small an array", INVALID_VALUE);
        }
        let which = match pname {
            MODELVIEW_MATRIX => Some((0, "modelview")),
            PROJECTION_MATRIX => Some((1, "projection")),
            _ => None,
        };
        if let (Some((stack, prefix)), false) = (which, self.in_begin) {
            // The tracked matrix for the Rust side; GL's own answer in a C variable.
            let m = self.stacks[stack]
                .last()
                .expect("never empty")
                .to_cols_array();
            params[..16].copy_from_slice(&m);
            let name = format!("{prefix}_{}", self.read_back.len() + 1);
            let pname = enum_name(pname, Kind::Any);
            self.uses_floats = true;
            self.line(&format!("GLfloat {name}[16];"));
            self.line(&format!("glGetFloatv({pname}, {name});"));
            self.line(&format!(
                "show_floats(\"glGetFloatv({pname})\", {name}, 16);"
            ));
            self.read_back.push((m.map(f32::to_bits), name));
            return;
        }
        let n = count.unwrap_or(params.len()).min(16);
        let args = format!("{}, v", enum_name(pname, Kind::Any));
        self.query("GLfloat", "glGetFloatv", &args, n);
    }
    fn get_integerv(&mut self, pname: u32, params: &mut [i32]) {
        let count = get_count(pname);
        if count.is_some_and(|n| params.len() < n) {
            return self.refuse("glGetIntegerv", "too small an array", INVALID_VALUE);
        }
        let n = count.unwrap_or(params.len()).min(16);
        let args = format!("{}, v", enum_name(pname, Kind::Any));
        self.query("GLint", "glGetIntegerv", &args, n);
    }
    fn get_booleanv(&mut self, pname: u32, params: &mut [bool]) {
        let count = get_count(pname);
        if count.is_some_and(|n| params.len() < n) {
            return self.refuse("glGetBooleanv", "too small an array", INVALID_VALUE);
        }
        let n = count.unwrap_or(params.len()).min(16);
        let args = format!("{}, v", enum_name(pname, Kind::Any));
        self.query("GLboolean", "glGetBooleanv", &args, n);
    }
    fn get_lightfv(&mut self, light: u32, pname: u32, params: &mut [f32]) {
        let n = crate::arrays::light_param_count(pname);
        if params.len() < n {
            return self.refuse("glGetLightfv", "too small an array", INVALID_VALUE);
        }
        let args = format!(
            "{}, {}, v",
            enum_name(light, Kind::Any),
            enum_name(pname, Kind::Any)
        );
        self.query("GLfloat", "glGetLightfv", &args, n.max(1));
    }
    fn get_materialfv(&mut self, face: u32, pname: u32, params: &mut [f32]) {
        let n = crate::arrays::material_param_count(pname);
        if params.len() < n {
            return self.refuse("glGetMaterialfv", "too small an array", INVALID_VALUE);
        }
        let args = format!(
            "{}, {}, v",
            enum_name(face, Kind::Any),
            enum_name(pname, Kind::Any)
        );
        self.query("GLfloat", "glGetMaterialfv", &args, n.max(1));
    }

    fn matrix_mode(&mut self, mode: u32) {
        self.line(&format!("glMatrixMode({});", enum_name(mode, Kind::Any)));
        if !self.in_begin {
            match mode {
                MODELVIEW => self.mode = Some(0),
                PROJECTION => self.mode = Some(1),
                TEXTURE => self.mode = None,
                _ => {}
            }
        }
    }
    fn load_identity(&mut self) {
        self.line("glLoadIdentity();");
        if let Some(t) = self.top() {
            *t = Mat4::IDENTITY;
        }
    }
    fn load_matrixf(&mut self, m: &[f32]) {
        let Ok(a) = <&[f32; 16]>::try_from(m.get(..16).unwrap_or_default()) else {
            return self.refuse("glLoadMatrixf", "fewer than 16 values", INVALID_VALUE);
        };
        self.line(&format!("glLoadMatrixf({});", self.matrix_f(a)));
        if let Some(t) = self.top() {
            *t = Mat4::from_cols_array(a);
        }
    }
    fn load_matrixd(&mut self, m: &[f64]) {
        if m.len() < 16 {
            return self.refuse("glLoadMatrixd", "fewer than 16 values", INVALID_VALUE);
        }
        self.line(&format!("glLoadMatrixd({});", Self::doubles(&m[..16])));
        let a: [f32; 16] = std::array::from_fn(|i| m[i] as f32);
        if let Some(t) = self.top() {
            *t = Mat4::from_cols_array(&a);
        }
    }
    fn mult_matrixf(&mut self, m: &[f32]) {
        let Ok(a) = <&[f32; 16]>::try_from(m.get(..16).unwrap_or_default()) else {
            return self.refuse("glMultMatrixf", "fewer than 16 values", INVALID_VALUE);
        };
        self.line(&format!("glMultMatrixf({});", self.matrix_f(a)));
        self.mult(Mat4::from_cols_array(a));
    }
    fn mult_matrixd(&mut self, m: &[f64]) {
        if m.len() < 16 {
            return self.refuse("glMultMatrixd", "fewer than 16 values", INVALID_VALUE);
        }
        self.line(&format!("glMultMatrixd({});", Self::doubles(&m[..16])));
        let a: [f32; 16] = std::array::from_fn(|i| m[i] as f32);
        self.mult(Mat4::from_cols_array(&a));
    }
    fn push_matrix(&mut self) {
        self.line("glPushMatrix();");
        if let (false, Some(mode)) = (self.in_begin, self.mode) {
            let s = &mut self.stacks[mode];
            if s.len() < MAX_STACK_DEPTH {
                s.push(*s.last().expect("never empty"));
            }
        }
    }
    fn pop_matrix(&mut self) {
        self.line("glPopMatrix();");
        if let (false, Some(mode)) = (self.in_begin, self.mode) {
            let s = &mut self.stacks[mode];
            if s.len() > 1 {
                s.pop();
            }
        }
    }
    fn translatef(&mut self, x: f32, y: f32, z: f32) {
        let f = Self::float_literal;
        self.line(&format!("glTranslatef({}, {}, {});", f(x), f(y), f(z)));
        self.mult(Mat4::from_translation(Vec3::new(x, y, z)));
    }
    fn translated(&mut self, x: f64, y: f64, z: f64) {
        let d = Self::double_literal;
        self.line(&format!("glTranslated({}, {}, {});", d(x), d(y), d(z)));
        self.mult(Mat4::from_translation(Vec3::new(
            x as f32, y as f32, z as f32,
        )));
    }
    fn rotatef(&mut self, angle: f32, x: f32, y: f32, z: f32) {
        let f = Self::float_literal;
        self.line(&format!(
            "glRotatef({}, {}, {}, {});",
            f(angle),
            f(x),
            f(y),
            f(z)
        ));
        self.mult(matrix::rotate(angle, Vec3::new(x, y, z)));
    }
    fn rotated(&mut self, angle: f64, x: f64, y: f64, z: f64) {
        let d = Self::double_literal;
        self.line(&format!(
            "glRotated({}, {}, {}, {});",
            d(angle),
            d(x),
            d(y),
            d(z)
        ));
        let v = Vec3::new(x as f32, y as f32, z as f32);
        self.mult(matrix::rotate(angle as f32, v));
    }
    fn scalef(&mut self, x: f32, y: f32, z: f32) {
        let f = Self::float_literal;
        self.line(&format!("glScalef({}, {}, {});", f(x), f(y), f(z)));
        self.mult(Mat4::from_scale(Vec3::new(x, y, z)));
    }
    fn scaled(&mut self, x: f64, y: f64, z: f64) {
        let d = Self::double_literal;
        self.line(&format!("glScaled({}, {}, {});", d(x), d(y), d(z)));
        self.mult(Mat4::from_scale(Vec3::new(x as f32, y as f32, z as f32)));
    }
    fn frustum(&mut self, left: f64, right: f64, bottom: f64, top: f64, near: f64, far: f64) {
        let [l, r, b, t, n, f] = [left, right, bottom, top, near, far].map(|v| v as f32);
        if !(n <= 0.0 || f <= 0.0 || n == f || l == r || b == t) {
            self.mult(matrix::frustum(l, r, b, t, n, f));
        }
        let d = Self::double_literal;
        let v = [left, right, bottom, top, near, far].map(d);
        self.line(&format!("glFrustum({});", v.join(", ")));
    }
    fn ortho(&mut self, left: f64, right: f64, bottom: f64, top: f64, near: f64, far: f64) {
        let [l, r, b, t, n, f] = [left, right, bottom, top, near, far].map(|v| v as f32);
        if !(n == f || l == r || b == t) {
            self.mult(matrix::ortho(l, r, b, t, n, f));
        }
        let d = Self::double_literal;
        let v = [left, right, bottom, top, near, far].map(d);
        self.line(&format!("glOrtho({});", v.join(", ")));
    }
    fn begin(&mut self, mode: u32) {
        self.line(&format!("glBegin({});", enum_name(mode, Kind::Primitive)));
        if mode <= POLYGON {
            self.in_begin = true;
        }
    }
    fn end(&mut self) {
        self.in_begin = false;
        self.line("glEnd();");
    }
    fn vertex2f(&mut self, x: f32, y: f32) {
        let f = Self::float_literal;
        self.line(&format!("glVertex2f({}, {});", f(x), f(y)));
    }
    fn vertex3f(&mut self, x: f32, y: f32, z: f32) {
        let f = Self::float_literal;
        self.line(&format!("glVertex3f({}, {}, {});", f(x), f(y), f(z)));
    }
    fn vertex4f(&mut self, x: f32, y: f32, z: f32, w: f32) {
        let f = Self::float_literal;
        self.line(&format!(
            "glVertex4f({}, {}, {}, {});",
            f(x),
            f(y),
            f(z),
            f(w)
        ));
    }
    fn vertex3fv(&mut self, v: &[f32]) {
        if v.len() < 3 {
            return self.refuse("glVertex3fv", "fewer than 3 values", INVALID_VALUE);
        }
        self.line(&format!("glVertex3fv({});", Self::floats(&v[..3])));
    }
    fn normal3f(&mut self, x: f32, y: f32, z: f32) {
        let f = Self::float_literal;
        self.line(&format!("glNormal3f({}, {}, {});", f(x), f(y), f(z)));
    }
    fn normal3fv(&mut self, v: &[f32]) {
        if v.len() < 3 {
            return self.refuse("glNormal3fv", "fewer than 3 values", INVALID_VALUE);
        }
        self.line(&format!("glNormal3fv({});", Self::floats(&v[..3])));
    }
    fn color3f(&mut self, red: f32, green: f32, blue: f32) {
        let f = Self::float_literal;
        self.line(&format!(
            "glColor3f({}, {}, {});",
            f(red),
            f(green),
            f(blue)
        ));
    }
    fn color4f(&mut self, red: f32, green: f32, blue: f32, alpha: f32) {
        let f = Self::float_literal;
        let s = format!(
            "glColor4f({}, {}, {}, {});",
            f(red),
            f(green),
            f(blue),
            f(alpha)
        );
        self.line(&s);
    }
    fn color3ub(&mut self, red: u8, green: u8, blue: u8) {
        self.line(&format!("glColor3ub({red}, {green}, {blue});"));
    }
    fn color4ub(&mut self, red: u8, green: u8, blue: u8, alpha: u8) {
        self.line(&format!("glColor4ub({red}, {green}, {blue}, {alpha});"));
    }
    fn color4fv(&mut self, v: &[f32]) {
        if v.len() < 4 {
            return self.refuse("glColor4fv", "fewer than 4 values", INVALID_VALUE);
        }
        self.line(&format!("glColor4fv({});", Self::floats(&v[..4])));
    }

    fn enable_client_state(&mut self, array: u32) {
        if !matches!(array, VERTEX_ARRAY | NORMAL_ARRAY | COLOR_ARRAY) {
            // GL knows more arrays, but they would read memory the recorder never wrote.
            return self.refuse(
                "glEnableClientState",
                "only vertex, normal and colour arrays are recorded",
                INVALID_ENUM,
            );
        }
        self.line(&format!(
            "glEnableClientState({});",
            enum_name(array, Kind::Any)
        ));
        self.track_client_state(array, true);
    }
    fn disable_client_state(&mut self, array: u32) {
        self.line(&format!(
            "glDisableClientState({});",
            enum_name(array, Kind::Any)
        ));
        self.track_client_state(array, false);
    }
    fn vertex_pointer(&mut self, size: i32, type_: u32, stride: i32, pointer: &[f32]) {
        self.set_pointer(VERTEX, size, type_, stride, pointer);
    }
    fn normal_pointer(&mut self, type_: u32, stride: i32, pointer: &[f32]) {
        self.set_pointer(NORMAL, 3, type_, stride, pointer);
    }
    fn color_pointer(&mut self, size: i32, type_: u32, stride: i32, pointer: &[f32]) {
        self.set_pointer(COLOR, size, type_, stride, pointer);
    }
    fn draw_arrays(&mut self, mode: u32, first: i32, count: i32) {
        if self.in_begin {
            return self.refuse(
                "glDrawArrays",
                "between glBegin and glEnd",
                INVALID_OPERATION,
            );
        }
        if first < 0 || count < 0 {
            return self.refuse("glDrawArrays", "a negative first or count", INVALID_VALUE);
        }
        if mode > POLYGON {
            return self.refuse("glDrawArrays", "not a primitive", INVALID_ENUM);
        }
        let end = first as usize + count as usize;
        if end <= self.readable() {
            let s = format!(
                "glDrawArrays({}, {first}, {count});",
                enum_name(mode, Kind::Primitive)
            );
            return self.line(&s);
        }
        let indices: Vec<u32> = (first as u32..end as u32).collect();
        for (mode, indices) in crate::arrays::primitives_within(mode, &indices, self.readable()) {
            self.draw_indices(mode, &indices);
        }
    }
    fn draw_elements(&mut self, mode: u32, count: i32, type_: u32, indices: &[u32]) {
        if self.in_begin {
            return self.refuse(
                "glDrawElements",
                "between glBegin and glEnd",
                INVALID_OPERATION,
            );
        }
        if count < 0 {
            return self.refuse("glDrawElements", "a negative count", INVALID_VALUE);
        }
        if mode > POLYGON || type_ != UNSIGNED_INT {
            return self.refuse(
                "glDrawElements",
                "not a primitive, or not GL_UNSIGNED_INT",
                INVALID_ENUM,
            );
        }
        let Some(indices) = indices.get(..count as usize) else {
            return self.refuse("glDrawElements", "fewer indices than count", INVALID_VALUE);
        };
        for (mode, indices) in crate::arrays::primitives_within(mode, indices, self.readable()) {
            self.draw_indices(mode, &indices);
        }
    }

    fn record_error(&mut self, error: u32) {
        if self.pending == NO_ERROR {
            self.pending = error;
        }
    }

    fn glu_look_at(
        &mut self,
        eye_x: f64,
        eye_y: f64,
        eye_z: f64,
        center_x: f64,
        center_y: f64,
        center_z: f64,
        up_x: f64,
        up_y: f64,
        up_z: f64,
    ) {
        let v = [
            eye_x, eye_y, eye_z, center_x, center_y, center_z, up_x, up_y, up_z,
        ]
        .map(Self::double_literal);
        self.line(&format!("gluLookAt({});", v.join(", ")));
        // GLU's own steps, with illume-gl's copy of its formula (which the real GLU matches).
        let m = glu::look_at_rotation(
            [eye_x, eye_y, eye_z],
            [center_x, center_y, center_z],
            [up_x, up_y, up_z],
        );
        self.mult(Mat4::from_cols_array(&m));
        let eye = Vec3::new(-eye_x as f32, -eye_y as f32, -eye_z as f32);
        self.mult(Mat4::from_translation(eye));
    }
    fn glu_perspective(&mut self, fovy: f64, aspect: f64, near: f64, far: f64) {
        let v = [fovy, aspect, near, far].map(Self::double_literal);
        self.line(&format!("gluPerspective({});", v.join(", ")));
        if let Some(m) = glu::perspective_matrix(fovy, aspect, near, far) {
            let a: [f32; 16] = std::array::from_fn(|i| m[i] as f32);
            self.mult(Mat4::from_cols_array(&a));
        }
    }
    fn glu_ortho_2d(&mut self, left: f64, right: f64, bottom: f64, top: f64) {
        let v = [left, right, bottom, top].map(Self::double_literal);
        self.line(&format!("gluOrtho2D({});", v.join(", ")));
        let [l, r, b, t] = [left, right, bottom, top].map(|v| v as f32);
        if !(l == r || b == t) {
            self.mult(matrix::ortho(l, r, b, t, -1.0, 1.0));
        }
    }
    fn glut_solid_teapot(&mut self, size: f64) {
        self.line(&format!("glutSolidTeapot({});", Self::double_literal(size)));
    }
    fn glut_solid_sphere(&mut self, radius: f64, slices: i32, stacks: i32) {
        if slices < 0 || stacks < 0 {
            return self.line("/* glutSolidSphere with a negative count: nothing to draw */");
        }
        let s = format!(
            "glutSolidSphere({}, {slices}, {stacks});",
            Self::double_literal(radius)
        );
        self.line(&s);
    }
    fn glut_solid_torus(&mut self, inner_radius: f64, outer_radius: f64, sides: i32, rings: i32) {
        if sides < 0 || rings < 0 {
            return self.line("/* glutSolidTorus with a negative count: nothing to draw */");
        }
        let s = format!(
            "glutSolidTorus({}, {}, {sides}, {rings});",
            Self::double_literal(inner_radius),
            Self::double_literal(outer_radius)
        );
        self.line(&s);
    }
    fn glut_solid_cube(&mut self, size: f64) {
        self.line(&format!("glutSolidCube({});", Self::double_literal(size)));
    }
    fn glut_solid_cone(&mut self, base: f64, height: f64, slices: i32, stacks: i32) {
        if slices < 0 || stacks < 0 {
            return self.line("/* glutSolidCone with a negative count: nothing to draw */");
        }
        let s = format!(
            "glutSolidCone({}, {}, {slices}, {stacks});",
            Self::double_literal(base),
            Self::double_literal(height)
        );
        self.line(&s);
    }
    fn glut_solid_cylinder(&mut self, radius: f64, height: f64, slices: i32, stacks: i32) {
        if slices < 0 || stacks < 0 {
            return self.line("/* glutSolidCylinder with a negative count: nothing to draw */");
        }
        let s = format!(
            "glutSolidCylinder({}, {}, {slices}, {stacks});",
            Self::double_literal(radius),
            Self::double_literal(height)
        );
        self.line(&s);
    }
    fn glut_solid_tetrahedron(&mut self) {
        self.line("glutSolidTetrahedron();");
    }
    fn glut_solid_octahedron(&mut self) {
        self.line("glutSolidOctahedron();");
    }
    fn glut_solid_dodecahedron(&mut self) {
        self.line("glutSolidDodecahedron();");
    }
    fn glut_solid_icosahedron(&mut self) {
        self.line("glutSolidIcosahedron();");
    }
    fn glut_solid_rhombic_dodecahedron(&mut self) {
        self.line("glutSolidRhombicDodecahedron();");
    }
    fn glut_solid_sierpinski_sponge(&mut self, num_levels: i32, offset: [f64; 3], scale: f64) {
        let [x, y, z] = offset.map(Self::double_literal);
        let s = format!(
            "glutSolidSierpinskiSponge({num_levels}, (GLdouble[3]){{{x}, {y}, {z}}}, {});",
            Self::double_literal(scale)
        );
        self.line(&s);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every constant of consts.rs but illume's own is in the reverse table, once.
    #[test]
    fn the_table_names_every_constant() {
        let source = include_str!("consts.rs");
        let declared: Vec<&str> = source
            .lines()
            .filter_map(|l| l.trim().strip_prefix("pub const "))
            .filter_map(|l| l.split(':').next())
            .filter(|n| !n.starts_with("ILLUME_"))
            .collect();
        assert!(declared.len() > 100, "{} constants parsed", declared.len());
        for name in &declared {
            let c = format!("GL_{name}");
            assert_eq!(
                NAMES.iter().filter(|(_, n)| *n == c).count(),
                1,
                "{c} is missing from the recorder's table (or twice in it)"
            );
        }
        assert_eq!(NAMES.len(), declared.len());
        // Above 1, a value has one name (glClear's bits aside, which `clear_bits` names),
        // so the reverse table is a function.
        let enums = || {
            NAMES
                .iter()
                .filter(|(v, n)| *v > 1 && !n.ends_with("_BUFFER_BIT"))
        };
        for (v, n) in enums() {
            let same: Vec<_> = enums().filter(|(w, _)| w == v).collect();
            assert_eq!(same.len(), 1, "{n}: {same:?}");
        }
    }

    #[test]
    fn names_depend_on_the_parameter_for_0_and_1() {
        assert_eq!(enum_name(0, Kind::Primitive), "GL_POINTS");
        assert_eq!(enum_name(9, Kind::Primitive), "GL_POLYGON");
        assert_eq!(enum_name(0, Kind::Factor), "GL_ZERO");
        assert_eq!(enum_name(1, Kind::Factor), "GL_ONE");
        assert_eq!(enum_name(0x0302, Kind::Factor), "GL_SRC_ALPHA");
        assert_eq!(enum_name(0, Kind::Any), "0");
        assert_eq!(enum_name(LIGHT0 + 3, Kind::Any), "GL_LIGHT3");
        assert_eq!(enum_name(0x1234, Kind::Any), "0x1234");
        assert_eq!(enum_name(ILLUME_PHONG, Kind::Any), "0x7E110001");
        assert_eq!(
            clear_bits(COLOR_BUFFER_BIT | DEPTH_BUFFER_BIT),
            "GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT"
        );
        assert_eq!(clear_bits(0), "0x0");
        assert_eq!(
            clear_bits(STENCIL_BUFFER_BIT | 0x8000_0000),
            "GL_STENCIL_BUFFER_BIT | 0x80000000"
        );
    }

    #[test]
    fn primitives_past_the_arrays_are_dropped_in_gl_order() {
        assert_eq!(
            crate::arrays::primitives_within(TRIANGLES, &[0, 1, 2, 3, 9, 4], 5),
            [(TRIANGLES, vec![0, 1, 2])]
        );
        assert_eq!(
            crate::arrays::primitives_within(TRIANGLE_STRIP, &[0, 1, 2, 3, 9], 5),
            [(TRIANGLES, vec![0, 1, 2, 2, 1, 3])]
        );
        assert_eq!(
            crate::arrays::primitives_within(LINE_LOOP, &[0, 1, 9], 5),
            [(LINES, vec![0, 1])]
        );
        assert_eq!(crate::arrays::primitives_within(POLYGON, &[0, 1, 9], 5), []);
        assert_eq!(
            crate::arrays::primitives_within(QUADS, &[0, 1, 2, 3], 5),
            [(QUADS, vec![0, 1, 2, 3])]
        );
    }
}
