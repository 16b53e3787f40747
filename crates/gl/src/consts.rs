//! GL's enumerants: the names of `GL/gl.h` without `GL_`, with GL's values.
//!
//! Only the names the context understands are here, plus the few illume extensions
//! (prefixed `ILLUME_`), which lie outside every range GL allocates, so real GL answers
//! them with `GL_INVALID_ENUM`.

#![allow(missing_docs)] // each name is GL's own; its meaning is in the GL 2.1 specification.

// Booleans and errors.
pub const FALSE: u32 = 0;
pub const TRUE: u32 = 1;
pub const NO_ERROR: u32 = 0;
pub const INVALID_ENUM: u32 = 0x0500;
pub const INVALID_VALUE: u32 = 0x0501;
pub const INVALID_OPERATION: u32 = 0x0502;
pub const STACK_OVERFLOW: u32 = 0x0503;
pub const STACK_UNDERFLOW: u32 = 0x0504;
pub const OUT_OF_MEMORY: u32 = 0x0505;

// Primitives.
pub const POINTS: u32 = 0x0000;
pub const LINES: u32 = 0x0001;
pub const LINE_LOOP: u32 = 0x0002;
pub const LINE_STRIP: u32 = 0x0003;
pub const TRIANGLES: u32 = 0x0004;
pub const TRIANGLE_STRIP: u32 = 0x0005;
pub const TRIANGLE_FAN: u32 = 0x0006;
pub const QUADS: u32 = 0x0007;
pub const QUAD_STRIP: u32 = 0x0008;
pub const POLYGON: u32 = 0x0009;

// glClear bits.
pub const DEPTH_BUFFER_BIT: u32 = 0x0000_0100;
pub const ACCUM_BUFFER_BIT: u32 = 0x0000_0200;
pub const STENCIL_BUFFER_BIT: u32 = 0x0000_0400;
pub const COLOR_BUFFER_BIT: u32 = 0x0000_4000;

// Capabilities (glEnable).
pub const CULL_FACE: u32 = 0x0B44;
pub const LIGHTING: u32 = 0x0B50;
pub const COLOR_MATERIAL: u32 = 0x0B57;
pub const DEPTH_TEST: u32 = 0x0B71;
pub const STENCIL_TEST: u32 = 0x0B90;
pub const NORMALIZE: u32 = 0x0BA1;
pub const DITHER: u32 = 0x0BD0;
pub const BLEND: u32 = 0x0BE2;
pub const SCISSOR_TEST: u32 = 0x0C11;
pub const RESCALE_NORMAL: u32 = 0x803A;
pub const LIGHT0: u32 = 0x4000;
pub const LIGHT1: u32 = 0x4001;
pub const LIGHT2: u32 = 0x4002;
pub const LIGHT3: u32 = 0x4003;
pub const LIGHT4: u32 = 0x4004;
pub const LIGHT5: u32 = 0x4005;
pub const LIGHT6: u32 = 0x4006;
pub const LIGHT7: u32 = 0x4007;

// Client arrays.
pub const VERTEX_ARRAY: u32 = 0x8074;
pub const NORMAL_ARRAY: u32 = 0x8075;
pub const COLOR_ARRAY: u32 = 0x8076;

// Data types.
pub const BYTE: u32 = 0x1400;
pub const UNSIGNED_BYTE: u32 = 0x1401;
pub const SHORT: u32 = 0x1402;
pub const UNSIGNED_SHORT: u32 = 0x1403;
pub const INT: u32 = 0x1404;
pub const UNSIGNED_INT: u32 = 0x1405;
pub const FLOAT: u32 = 0x1406;
pub const DOUBLE: u32 = 0x140A;

// Matrices.
pub const MATRIX_MODE: u32 = 0x0BA0;
pub const MODELVIEW: u32 = 0x1700;
pub const PROJECTION: u32 = 0x1701;
pub const TEXTURE: u32 = 0x1702;
pub const MODELVIEW_STACK_DEPTH: u32 = 0x0BA3;
pub const PROJECTION_STACK_DEPTH: u32 = 0x0BA4;
pub const MODELVIEW_MATRIX: u32 = 0x0BA6;
pub const PROJECTION_MATRIX: u32 = 0x0BA7;
pub const MAX_MODELVIEW_STACK_DEPTH: u32 = 0x0D36;
pub const MAX_PROJECTION_STACK_DEPTH: u32 = 0x0D38;

// Lights (glLight).
pub const AMBIENT: u32 = 0x1200;
pub const DIFFUSE: u32 = 0x1201;
pub const SPECULAR: u32 = 0x1202;
pub const POSITION: u32 = 0x1203;
pub const SPOT_DIRECTION: u32 = 0x1204;
pub const SPOT_EXPONENT: u32 = 0x1205;
pub const SPOT_CUTOFF: u32 = 0x1206;
pub const CONSTANT_ATTENUATION: u32 = 0x1207;
pub const LINEAR_ATTENUATION: u32 = 0x1208;
pub const QUADRATIC_ATTENUATION: u32 = 0x1209;

// Materials (glMaterial).
pub const EMISSION: u32 = 0x1600;
pub const SHININESS: u32 = 0x1601;
pub const AMBIENT_AND_DIFFUSE: u32 = 0x1602;

// Light model (glLightModel).
pub const LIGHT_MODEL_LOCAL_VIEWER: u32 = 0x0B51;
pub const LIGHT_MODEL_TWO_SIDE: u32 = 0x0B52;
pub const LIGHT_MODEL_AMBIENT: u32 = 0x0B53;
pub const LIGHT_MODEL_COLOR_CONTROL: u32 = 0x81F8;
pub const SINGLE_COLOR: u32 = 0x81F9;
pub const SEPARATE_SPECULAR_COLOR: u32 = 0x81FA;

// Faces, winding, shading.
pub const FRONT: u32 = 0x0404;
pub const BACK: u32 = 0x0405;
pub const FRONT_AND_BACK: u32 = 0x0408;
pub const CW: u32 = 0x0900;
pub const CCW: u32 = 0x0901;
pub const FLAT: u32 = 0x1D00;
pub const SMOOTH: u32 = 0x1D01;

// Comparison functions (glDepthFunc, glStencilFunc).
pub const NEVER: u32 = 0x0200;
pub const LESS: u32 = 0x0201;
pub const EQUAL: u32 = 0x0202;
pub const LEQUAL: u32 = 0x0203;
pub const GREATER: u32 = 0x0204;
pub const NOTEQUAL: u32 = 0x0205;
pub const GEQUAL: u32 = 0x0206;
pub const ALWAYS: u32 = 0x0207;

// Stencil operations.
pub const ZERO: u32 = 0;
pub const KEEP: u32 = 0x1E00;
pub const REPLACE: u32 = 0x1E01;
pub const INCR: u32 = 0x1E02;
pub const DECR: u32 = 0x1E03;
pub const INVERT: u32 = 0x150A;
pub const INCR_WRAP: u32 = 0x8507;
pub const DECR_WRAP: u32 = 0x8508;

// Blend factors.
pub const ONE: u32 = 1;
pub const SRC_COLOR: u32 = 0x0300;
pub const ONE_MINUS_SRC_COLOR: u32 = 0x0301;
pub const SRC_ALPHA: u32 = 0x0302;
pub const ONE_MINUS_SRC_ALPHA: u32 = 0x0303;
pub const DST_ALPHA: u32 = 0x0304;
pub const ONE_MINUS_DST_ALPHA: u32 = 0x0305;
pub const DST_COLOR: u32 = 0x0306;
pub const ONE_MINUS_DST_COLOR: u32 = 0x0307;
pub const SRC_ALPHA_SATURATE: u32 = 0x0308;

// Pixels.
pub const UNPACK_ALIGNMENT: u32 = 0x0CF5;
pub const PACK_ALIGNMENT: u32 = 0x0D05;
pub const RGB: u32 = 0x1907;
pub const RGBA: u32 = 0x1908;
/// `glReadPixels` format of the depth buffer.
pub const DEPTH_COMPONENT: u32 = 0x1902;

// Queries (glGet).
pub const CURRENT_COLOR: u32 = 0x0B00;
pub const CURRENT_NORMAL: u32 = 0x0B02;
pub const SHADE_MODEL: u32 = 0x0B54;
pub const COLOR_MATERIAL_FACE: u32 = 0x0B55;
pub const COLOR_MATERIAL_PARAMETER: u32 = 0x0B56;
pub const CULL_FACE_MODE: u32 = 0x0B45;
pub const FRONT_FACE: u32 = 0x0B46;
pub const DEPTH_WRITEMASK: u32 = 0x0B72;
pub const DEPTH_CLEAR_VALUE: u32 = 0x0B73;
pub const DEPTH_FUNC: u32 = 0x0B74;
pub const STENCIL_CLEAR_VALUE: u32 = 0x0B91;
pub const STENCIL_FUNC: u32 = 0x0B92;
pub const STENCIL_VALUE_MASK: u32 = 0x0B93;
pub const STENCIL_FAIL: u32 = 0x0B94;
pub const STENCIL_PASS_DEPTH_FAIL: u32 = 0x0B95;
pub const STENCIL_PASS_DEPTH_PASS: u32 = 0x0B96;
pub const STENCIL_REF: u32 = 0x0B97;
pub const STENCIL_WRITEMASK: u32 = 0x0B98;
pub const VIEWPORT: u32 = 0x0BA2;
pub const BLEND_DST: u32 = 0x0BE0;
pub const BLEND_SRC: u32 = 0x0BE1;
pub const SCISSOR_BOX: u32 = 0x0C10;
pub const COLOR_CLEAR_VALUE: u32 = 0x0C22;
pub const COLOR_WRITEMASK: u32 = 0x0C23;
pub const MAX_LIGHTS: u32 = 0x0D31;
pub const MAX_VIEWPORT_DIMS: u32 = 0x0D3A;
pub const RED_BITS: u32 = 0x0D52;
pub const GREEN_BITS: u32 = 0x0D53;
pub const BLUE_BITS: u32 = 0x0D54;
pub const ALPHA_BITS: u32 = 0x0D55;
pub const DEPTH_BITS: u32 = 0x0D56;
pub const STENCIL_BITS: u32 = 0x0D57;

// illume's extensions, outside GL's enum ranges.

/// `glShadeModel(ILLUME_PHONG)`: the eye-space position and normal interpolated and the
/// lighting equation evaluated per pixel (not GL 1.x; real GL answers `GL_INVALID_ENUM`).
pub const ILLUME_PHONG: u32 = 0x7E11_0001;
/// `glLightModeli(ILLUME_SPECULAR_MODEL, ...)`: which specular term the equation uses.
pub const ILLUME_SPECULAR_MODEL: u32 = 0x7E11_0002;
/// The value of [`ILLUME_SPECULAR_MODEL`] for GL's term `(n.h)^s` (the default).
pub const ILLUME_HALF_VECTOR: u32 = 0x7E11_0003;
/// The value of [`ILLUME_SPECULAR_MODEL`] for the seed's term `(r.v)^s`, `r = 2(l.n)n - l`.
pub const ILLUME_REFLECTION: u32 = 0x7E11_0004;
