//! The C names of GL's enumerants and the C literals of values: the reverse table of
//! [`crate::consts`] ([`NAMES`]), the names chosen by a parameter's [`Kind`], glClear's
//! bits, booleans and integers.

use super::*;

/// `(value, C name)` for every constant of [`crate::consts`] but illume's own.
macro_rules! names {
    ($($name:ident),* $(,)?) => { &[$(($name, concat!("GL_", stringify!($name)))),*] };
}

/// The reverse table of GL's enumerants: every name of [`crate::consts`] (a test keeps it
/// complete). Values 0 and 1 have several names (`GL_POINTS`, `GL_ZERO`, `GL_FALSE`...):
/// those are chosen by the parameter ([`Kind`]), not from this table; so are glClear's
/// bits ([`clear_bits`]), which share values with enums (`GL_COLOR_BUFFER_BIT` is
/// `GL_LIGHT0`'s 0x4000).
pub(super) const NAMES: &[(u32, &str)] = names![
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
    DEPTH_COMPONENT,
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
pub(super) const PRIMITIVES: [&str; 10] = [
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
pub(super) enum Kind {
    /// Any enum: 0 and 1 (ambiguous) are printed as numbers.
    Any,
    /// A primitive mode: 0..=9 are `GL_POINTS`..`GL_POLYGON`.
    Primitive,
    /// A blend factor or stencil operation: 0 is `GL_ZERO`, 1 `GL_ONE`.
    Factor,
}

/// `value`'s name in C for a parameter of `kind`, or its hexadecimal value.
pub(super) fn enum_name(value: u32, kind: Kind) -> String {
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
pub(super) fn clear_bits(mask: u32) -> String {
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
pub(super) fn boolean(b: bool) -> &'static str {
    if b { "GL_TRUE" } else { "GL_FALSE" }
}

/// A `GLint` literal (`INT_MIN` written so that it stays an `int`).
pub(super) fn int(v: i32) -> String {
    if v == i32::MIN {
        "(-2147483647 - 1)".to_string()
    } else {
        v.to_string()
    }
}

/// A `GLuint` literal in hexadecimal (masks).
pub(super) fn uint(v: u32) -> String {
    format!("0x{v:X}u")
}

/// Values a `glGet*v(pname)` writes, for the pnames illume knows (`None`: another).
pub(super) fn get_count(pname: u32) -> Option<usize> {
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
