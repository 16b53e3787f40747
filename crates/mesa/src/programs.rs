//! GL programs generic over any [`Gl`], to run the same checks on Mesa and on illume's
//! own context (feature `programs`).
//!
//! [`error_cases`] is every call's error cases as a table: each case a short program
//! and the error GL's specification gives for it (Mesa's answer on this machine, tested
//! in `tests/errors.rs`). [`run_error_cases`] runs the table on any implementation and
//! returns what it answered, for comparing with [`ErrorCase::expected`].

use illume_gl::*;

/// One error case: a program and the error `get_error` must return after it.
#[derive(Clone, Copy)]
pub struct ErrorCase {
    /// What the program does (`"lightf SPOT_CUTOFF 95"`).
    pub name: &'static str,
    /// The program; it leaves GL as it found it apart from the error (it closes every
    /// `begin` and pops every push).
    pub run: fn(&mut dyn Gl),
    /// The first error GL's specification says it records (`NO_ERROR` for cases that
    /// must not record one).
    pub expected: u32,
    /// What Mesa 22.3 (llvmpipe) records: [`ErrorCase::expected`] except where Mesa
    /// deviates from the specification (then the name says so).
    pub mesa: u32,
}

impl std::fmt::Debug for ErrorCase {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ErrorCase")
            .field("name", &self.name)
            .field("expected", &self.expected)
            .field("mesa", &self.mesa)
            .finish_non_exhaustive()
    }
}

/// What one implementation answered to one [`ErrorCase`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ErrorAnswer {
    /// [`ErrorCase::name`].
    pub name: &'static str,
    /// `get_error` right after the program.
    pub first: u32,
    /// `get_error` once more (`NO_ERROR` when the first call cleared the flag).
    pub second: u32,
}

/// Runs every case of [`error_cases`] on `gl` (pending errors are cleared first).
pub fn run_error_cases<G: Gl + ?Sized>(gl: &mut G) -> Vec<ErrorAnswer> {
    let mut out = Vec::new();
    for case in error_cases() {
        for _ in 0..8 {
            if gl.get_error() == NO_ERROR {
                break;
            }
        }
        let mut dyn_gl = DynGl(gl);
        (case.run)(&mut dyn_gl);
        let first = gl.get_error();
        let second = gl.get_error();
        out.push(ErrorAnswer {
            name: case.name,
            first,
            second,
        });
    }
    out
}

/// A `&mut G` as a `&mut dyn Gl` also when `G` is itself unsized.
struct DynGl<'a, G: Gl + ?Sized>(&'a mut G);

macro_rules! forward {
    ($( fn $name:ident(&mut self $(, $arg:ident: $ty:ty)*) $(-> $ret:ty)?; )*) => {
        impl<G: Gl + ?Sized> Gl for DynGl<'_, G> {
            $( fn $name(&mut self $(, $arg: $ty)*) $(-> $ret)? { self.0.$name($($arg),*) } )*
        }
    };
}

forward! {
    fn enable(&mut self, cap: u32);
    fn disable(&mut self, cap: u32);
    fn is_enabled(&mut self, cap: u32) -> bool;
    fn lightf(&mut self, light: u32, pname: u32, param: f32);
    fn lightfv(&mut self, light: u32, pname: u32, params: &[f32]);
    fn lighti(&mut self, light: u32, pname: u32, param: i32);
    fn lightiv(&mut self, light: u32, pname: u32, params: &[i32]);
    fn light_modelf(&mut self, pname: u32, param: f32);
    fn light_modelfv(&mut self, pname: u32, params: &[f32]);
    fn light_modeli(&mut self, pname: u32, param: i32);
    fn light_modeliv(&mut self, pname: u32, params: &[i32]);
    fn materialf(&mut self, face: u32, pname: u32, param: f32);
    fn materialfv(&mut self, face: u32, pname: u32, params: &[f32]);
    fn materiali(&mut self, face: u32, pname: u32, param: i32);
    fn materialiv(&mut self, face: u32, pname: u32, params: &[i32]);
    fn color_material(&mut self, face: u32, mode: u32);
    fn shade_model(&mut self, mode: u32);
    fn front_face(&mut self, mode: u32);
    fn cull_face(&mut self, mode: u32);
    fn depth_func(&mut self, func: u32);
    fn depth_mask(&mut self, flag: bool);
    fn color_mask(&mut self, red: bool, green: bool, blue: bool, alpha: bool);
    fn stencil_func(&mut self, func: u32, reference: i32, mask: u32);
    fn stencil_op(&mut self, sfail: u32, dpfail: u32, dppass: u32);
    fn stencil_mask(&mut self, mask: u32);
    fn blend_func(&mut self, sfactor: u32, dfactor: u32);
    fn scissor(&mut self, x: i32, y: i32, width: i32, height: i32);
    fn clear_color(&mut self, red: f32, green: f32, blue: f32, alpha: f32);
    fn clear_depth(&mut self, depth: f64);
    fn clear_stencil(&mut self, s: i32);
    fn clear(&mut self, mask: u32);
    fn viewport(&mut self, x: i32, y: i32, width: i32, height: i32);
    fn pixel_storei(&mut self, pname: u32, param: i32);
    fn read_pixels(&mut self, x: i32, y: i32, width: i32, height: i32, format: u32, type_: u32, pixels: &mut [u8]);
    fn finish(&mut self);
    fn flush(&mut self);
    fn get_error(&mut self) -> u32;
    fn get_floatv(&mut self, pname: u32, params: &mut [f32]);
    fn get_integerv(&mut self, pname: u32, params: &mut [i32]);
    fn get_booleanv(&mut self, pname: u32, params: &mut [bool]);
    fn get_lightfv(&mut self, light: u32, pname: u32, params: &mut [f32]);
    fn get_materialfv(&mut self, face: u32, pname: u32, params: &mut [f32]);
    fn matrix_mode(&mut self, mode: u32);
    fn load_identity(&mut self);
    fn load_matrixf(&mut self, m: &[f32]);
    fn load_matrixd(&mut self, m: &[f64]);
    fn mult_matrixf(&mut self, m: &[f32]);
    fn mult_matrixd(&mut self, m: &[f64]);
    fn push_matrix(&mut self);
    fn pop_matrix(&mut self);
    fn translatef(&mut self, x: f32, y: f32, z: f32);
    fn translated(&mut self, x: f64, y: f64, z: f64);
    fn rotatef(&mut self, angle: f32, x: f32, y: f32, z: f32);
    fn rotated(&mut self, angle: f64, x: f64, y: f64, z: f64);
    fn scalef(&mut self, x: f32, y: f32, z: f32);
    fn scaled(&mut self, x: f64, y: f64, z: f64);
    fn frustum(&mut self, left: f64, right: f64, bottom: f64, top: f64, near: f64, far: f64);
    fn ortho(&mut self, left: f64, right: f64, bottom: f64, top: f64, near: f64, far: f64);
    fn begin(&mut self, mode: u32);
    fn end(&mut self);
    fn vertex2f(&mut self, x: f32, y: f32);
    fn vertex3f(&mut self, x: f32, y: f32, z: f32);
    fn vertex4f(&mut self, x: f32, y: f32, z: f32, w: f32);
    fn vertex3fv(&mut self, v: &[f32]);
    fn normal3f(&mut self, x: f32, y: f32, z: f32);
    fn normal3fv(&mut self, v: &[f32]);
    fn color3f(&mut self, red: f32, green: f32, blue: f32);
    fn color4f(&mut self, red: f32, green: f32, blue: f32, alpha: f32);
    fn color3ub(&mut self, red: u8, green: u8, blue: u8);
    fn color4ub(&mut self, red: u8, green: u8, blue: u8, alpha: u8);
    fn color4fv(&mut self, v: &[f32]);
    fn enable_client_state(&mut self, array: u32);
    fn disable_client_state(&mut self, array: u32);
    fn vertex_pointer(&mut self, size: i32, type_: u32, stride: i32, pointer: &[f32]);
    fn normal_pointer(&mut self, type_: u32, stride: i32, pointer: &[f32]);
    fn color_pointer(&mut self, size: i32, type_: u32, stride: i32, pointer: &[f32]);
    fn draw_arrays(&mut self, mode: u32, first: i32, count: i32);
    fn draw_elements(&mut self, mode: u32, count: i32, type_: u32, indices: &[u32]);
    fn record_error(&mut self, error: u32);
    fn glu_look_at(&mut self, eye_x: f64, eye_y: f64, eye_z: f64, center_x: f64, center_y: f64, center_z: f64, up_x: f64, up_y: f64, up_z: f64);
    fn glu_perspective(&mut self, fovy: f64, aspect: f64, near: f64, far: f64);
    fn glu_ortho_2d(&mut self, left: f64, right: f64, bottom: f64, top: f64);
    fn glut_solid_teapot(&mut self, size: f64);
    fn glut_solid_sphere(&mut self, radius: f64, slices: i32, stacks: i32);
    fn glut_solid_torus(&mut self, inner_radius: f64, outer_radius: f64, sides: i32, rings: i32);
    fn glut_solid_cube(&mut self, size: f64);
    fn glut_solid_cone(&mut self, base: f64, height: f64, slices: i32, stacks: i32);
    fn glut_solid_cylinder(&mut self, radius: f64, height: f64, slices: i32, stacks: i32);
    fn glut_solid_tetrahedron(&mut self);
    fn glut_solid_octahedron(&mut self);
    fn glut_solid_dodecahedron(&mut self);
    fn glut_solid_icosahedron(&mut self);
    fn glut_solid_rhombic_dodecahedron(&mut self);
    fn glut_solid_sierpinski_sponge(&mut self, num_levels: i32, offset: [f64; 3], scale: f64);
}

/// An enum no GL call accepts.
const BAD: u32 = 0x1234;

/// Runs `f` between `begin(TRIANGLES)` and `end()`.
fn inside(gl: &mut dyn Gl, f: impl FnOnce(&mut dyn Gl)) {
    gl.begin(TRIANGLES);
    f(gl);
    gl.end();
}

/// The first of its arguments.
macro_rules! first {
    ($a:ident $(, $b:ident)?) => {
        $a
    };
}

/// `"name" => SPEC: |gl| program;`, or `"name" => SPEC, mesa MESA: |gl| program;` where
/// Mesa answers otherwise.
macro_rules! cases {
    ($( $name:literal => $expected:ident $(, mesa $mesa:ident)? : |$gl:ident| $body:expr ; )*) => {
        vec![ $( ErrorCase {
            name: $name,
            run: |$gl: &mut dyn Gl| { $body; },
            expected: $expected,
            mesa: first!($($mesa,)? $expected),
        }, )* ]
    };
}

/// Every call's error cases: invalid enums, out-of-range values, short slices, calls
/// not allowed between `begin` and `end`, stack overflow and underflow, and the order in
/// which errors are kept (the first wins).
#[must_use]
pub fn error_cases() -> Vec<ErrorCase> {
    cases! {
        // State.
        "enable BAD" => INVALID_ENUM: |gl| gl.enable(BAD);
        "disable BAD" => INVALID_ENUM: |gl| gl.disable(BAD);
        "is_enabled BAD" => INVALID_ENUM: |gl| gl.is_enabled(BAD);
        "enable LIGHTING inside begin/end" => INVALID_OPERATION: |gl| inside(gl, |gl| gl.enable(LIGHTING));
        "lightf SPOT_CUTOFF 95" => INVALID_VALUE: |gl| gl.lightf(LIGHT0, SPOT_CUTOFF, 95.0);
        "lightf SPOT_CUTOFF -1" => INVALID_VALUE: |gl| gl.lightf(LIGHT0, SPOT_CUTOFF, -1.0);
        "lightf SPOT_CUTOFF 180" => NO_ERROR: |gl| gl.lightf(LIGHT0, SPOT_CUTOFF, 180.0);
        "lightf SPOT_EXPONENT 129" => INVALID_VALUE: |gl| gl.lightf(LIGHT0, SPOT_EXPONENT, 129.0);
        "lightf CONSTANT_ATTENUATION -0.5" => INVALID_VALUE: |gl| gl.lightf(LIGHT0, CONSTANT_ATTENUATION, -0.5);
        "lightf QUADRATIC_ATTENUATION -1" => INVALID_VALUE: |gl| gl.lightf(LIGHT0, QUADRATIC_ATTENUATION, -1.0);
        "lightf LIGHT0+8" => INVALID_ENUM: |gl| gl.lightf(LIGHT0 + 8, SPOT_CUTOFF, 45.0);
        "lightf BAD pname" => INVALID_ENUM: |gl| gl.lightf(LIGHT0, BAD, 1.0);
        "lighti SPOT_CUTOFF 100" => INVALID_VALUE: |gl| gl.lighti(LIGHT0, SPOT_CUTOFF, 100);
        "lightfv POSITION 3 values" => INVALID_VALUE: |gl| gl.lightfv(LIGHT0, POSITION, &[1.0, 2.0, 3.0]);
        "lightfv SPOT_DIRECTION 2 values" => INVALID_VALUE: |gl| gl.lightfv(LIGHT0, SPOT_DIRECTION, &[0.0, 0.0]);
        "lightfv SPOT_CUTOFF no values" => INVALID_VALUE: |gl| gl.lightfv(LIGHT0, SPOT_CUTOFF, &[]);
        "lightfv BAD pname" => INVALID_ENUM: |gl| gl.lightfv(LIGHT0, BAD, &[0.0; 4]);
        "lightfv LIGHT0+8 short" => INVALID_ENUM: |gl| gl.lightfv(LIGHT0 + 8, POSITION, &[0.0]);
        "lightfv POSITION inside begin/end" => INVALID_OPERATION: |gl| inside(gl, |gl| gl.lightfv(LIGHT0, POSITION, &[0.0; 4]));
        "lightfv short inside begin/end" => INVALID_OPERATION: |gl| inside(gl, |gl| gl.lightfv(LIGHT0, POSITION, &[0.0]));
        "lightiv SPOT_EXPONENT 200" => INVALID_VALUE: |gl| gl.lightiv(LIGHT0, SPOT_EXPONENT, &[200]);
        "lightiv DIFFUSE 3 values" => INVALID_VALUE: |gl| gl.lightiv(LIGHT0, DIFFUSE, &[0, 0, 0]);
        "light_modelf BAD" => INVALID_ENUM: |gl| gl.light_modelf(BAD, 0.0);
        "light_modeli COLOR_CONTROL BAD" => INVALID_ENUM: |gl| gl.light_modeli(LIGHT_MODEL_COLOR_CONTROL, BAD as i32);
        "light_modelfv AMBIENT 1 value" => INVALID_VALUE: |gl| gl.light_modelfv(LIGHT_MODEL_AMBIENT, &[0.2]);
        "light_modeliv AMBIENT 3 values" => INVALID_VALUE: |gl| gl.light_modeliv(LIGHT_MODEL_AMBIENT, &[0, 0, 0]);
        "light_modeli inside begin/end" => INVALID_OPERATION: |gl| inside(gl, |gl| gl.light_modeli(LIGHT_MODEL_LOCAL_VIEWER, 1));
        "materialf SHININESS 129" => INVALID_VALUE: |gl| gl.materialf(FRONT, SHININESS, 129.0);
        "materialf SHININESS -1" => INVALID_VALUE: |gl| gl.materialf(FRONT, SHININESS, -1.0);
        "materialf BAD face" => INVALID_ENUM: |gl| gl.materialf(BAD, SHININESS, 1.0);
        "materialf BAD pname" => INVALID_ENUM: |gl| gl.materialf(FRONT, BAD, 1.0);
        // Mesa takes a vector pname through the scalar call as (param, 0, 0, 0); each case
        // puts GL's default back afterwards (a no-op where the call was refused).
        "materialf AMBIENT (a vector pname; Mesa accepts it)" => INVALID_ENUM, mesa NO_ERROR: |gl| {
            gl.materialf(FRONT, AMBIENT, 1.0);
            let e = gl.get_error();
            gl.materialfv(FRONT, AMBIENT, &[0.2, 0.2, 0.2, 1.0]);
            gl.record_error(e)
        };
        "lightf DIFFUSE (a vector pname; Mesa accepts it)" => INVALID_ENUM, mesa NO_ERROR: |gl| {
            gl.lightf(LIGHT1, DIFFUSE, 1.0);
            let e = gl.get_error();
            gl.lightfv(LIGHT1, DIFFUSE, &[0.0, 0.0, 0.0, 1.0]);
            gl.record_error(e)
        };
        "light_modelf LIGHT_MODEL_AMBIENT (a vector pname; Mesa accepts it)" => INVALID_ENUM, mesa NO_ERROR: |gl| {
            gl.light_modelf(LIGHT_MODEL_AMBIENT, 1.0);
            let e = gl.get_error();
            gl.light_modelfv(LIGHT_MODEL_AMBIENT, &[0.2, 0.2, 0.2, 1.0]);
            gl.record_error(e)
        };
        "materiali SHININESS 200" => INVALID_VALUE: |gl| gl.materiali(FRONT, SHININESS, 200);
        "materialfv DIFFUSE 2 values" => INVALID_VALUE: |gl| gl.materialfv(FRONT, DIFFUSE, &[1.0, 1.0]);
        "materialfv SHININESS no values" => INVALID_VALUE: |gl| gl.materialfv(FRONT_AND_BACK, SHININESS, &[]);
        "materialiv EMISSION 1 value" => INVALID_VALUE: |gl| gl.materialiv(BACK, EMISSION, &[0]);
        "materialfv inside begin/end" => NO_ERROR: |gl| inside(gl, |gl| gl.materialfv(FRONT, DIFFUSE, &[1.0; 4]));
        "materialfv short inside begin/end" => INVALID_VALUE: |gl| inside(gl, |gl| gl.materialfv(FRONT, DIFFUSE, &[1.0]));
        "materialf SHININESS 200 inside begin/end" => INVALID_VALUE: |gl| inside(gl, |gl| gl.materialf(FRONT, SHININESS, 200.0));
        "materialf BAD face inside begin/end" => INVALID_ENUM: |gl| inside(gl, |gl| gl.materialf(BAD, SHININESS, 1.0));
        "color_material BAD mode" => INVALID_ENUM: |gl| gl.color_material(FRONT, BAD);
        "color_material BAD face" => INVALID_ENUM: |gl| gl.color_material(BAD, DIFFUSE);
        "shade_model BAD" => INVALID_ENUM: |gl| gl.shade_model(BAD);
        "shade_model ILLUME_PHONG (illume's extension)" => NO_ERROR: |gl| { gl.shade_model(ILLUME_PHONG); gl.shade_model(SMOOTH) };
        "shade_model inside begin/end" => INVALID_OPERATION: |gl| inside(gl, |gl| gl.shade_model(FLAT));
        "front_face BAD" => INVALID_ENUM: |gl| gl.front_face(BAD);
        "cull_face BAD" => INVALID_ENUM: |gl| gl.cull_face(BAD);
        "depth_func BAD" => INVALID_ENUM: |gl| gl.depth_func(BAD);
        "depth_mask inside begin/end" => INVALID_OPERATION: |gl| inside(gl, |gl| gl.depth_mask(true));
        "stencil_func BAD" => INVALID_ENUM: |gl| gl.stencil_func(BAD, 0, 0xFF);
        "stencil_op BAD" => INVALID_ENUM: |gl| gl.stencil_op(BAD, KEEP, KEEP);
        "stencil_op dppass BAD" => INVALID_ENUM: |gl| gl.stencil_op(KEEP, KEEP, BAD);
        "blend_func BAD" => INVALID_ENUM: |gl| gl.blend_func(BAD, ONE);
        "scissor width -1" => INVALID_VALUE: |gl| gl.scissor(0, 0, -1, 1);
        "viewport height -1" => INVALID_VALUE: |gl| gl.viewport(0, 0, 1, -1);
        "clear BAD bit" => INVALID_VALUE: |gl| gl.clear(0x1);
        "clear inside begin/end" => INVALID_OPERATION: |gl| inside(gl, |gl| gl.clear(COLOR_BUFFER_BIT));
        "pixel_storei PACK_ALIGNMENT 3" => INVALID_VALUE: |gl| gl.pixel_storei(PACK_ALIGNMENT, 3);
        "pixel_storei BAD" => INVALID_ENUM: |gl| gl.pixel_storei(BAD, 1);
        "read_pixels width -1" => INVALID_VALUE: |gl| gl.read_pixels(0, 0, -1, 1, RGBA, UNSIGNED_BYTE, &mut [0; 4]);
        "read_pixels BAD format" => INVALID_ENUM: |gl| gl.read_pixels(0, 0, 1, 1, BAD, UNSIGNED_BYTE, &mut [0; 16]);
        "read_pixels BAD type" => INVALID_ENUM: |gl| gl.read_pixels(0, 0, 1, 1, RGBA, BAD, &mut [0; 16]);
        "read_pixels RGBA 2x2 into 15 bytes" => INVALID_VALUE: |gl| gl.read_pixels(0, 0, 2, 2, RGBA, UNSIGNED_BYTE, &mut [0; 15]);
        "read_pixels RGB 3x2 into 20 bytes (alignment 4: 12 + 9 needed)" => INVALID_VALUE: |gl| gl.read_pixels(0, 0, 3, 2, RGB, UNSIGNED_BYTE, &mut [0; 20]);
        "read_pixels RGB 3x2 into 21 bytes" => NO_ERROR: |gl| gl.read_pixels(0, 0, 3, 2, RGB, UNSIGNED_BYTE, &mut [0; 21]);
        "read_pixels RGB 3x2 into 17 bytes at alignment 1" => NO_ERROR: |gl| {
            gl.pixel_storei(PACK_ALIGNMENT, 1);
            gl.read_pixels(0, 0, 3, 2, RGB, UNSIGNED_BYTE, &mut [0; 18]);
            gl.pixel_storei(PACK_ALIGNMENT, 4)
        };
        "read_pixels inside begin/end" => INVALID_OPERATION: |gl| inside(gl, |gl| gl.read_pixels(0, 0, 1, 1, RGBA, UNSIGNED_BYTE, &mut [0; 4]));
        "finish inside begin/end" => INVALID_OPERATION: |gl| inside(gl, |gl| gl.finish());
        "get_error inside begin/end" => INVALID_OPERATION: |gl| inside(gl, |gl| { gl.get_error(); });
        "get_floatv MODELVIEW_MATRIX into 15" => INVALID_VALUE: |gl| gl.get_floatv(MODELVIEW_MATRIX, &mut [0.0; 15]);
        "get_floatv BAD" => INVALID_ENUM: |gl| gl.get_floatv(BAD, &mut [0.0; 16]);
        "get_integerv VIEWPORT into 3" => INVALID_VALUE: |gl| gl.get_integerv(VIEWPORT, &mut [0; 3]);
        "get_integerv inside begin/end" => INVALID_OPERATION: |gl| inside(gl, |gl| gl.get_integerv(VIEWPORT, &mut [0; 4]));
        "get_booleanv COLOR_WRITEMASK into 3" => INVALID_VALUE: |gl| gl.get_booleanv(COLOR_WRITEMASK, &mut [false; 3]);
        "get_booleanv BAD" => INVALID_ENUM: |gl| gl.get_booleanv(BAD, &mut [false; 16]);
        "get_lightfv POSITION into 3" => INVALID_VALUE: |gl| gl.get_lightfv(LIGHT0, POSITION, &mut [0.0; 3]);
        "get_lightfv LIGHT0+8" => INVALID_ENUM: |gl| gl.get_lightfv(LIGHT0 + 8, POSITION, &mut [0.0; 4]);
        "get_lightfv BAD pname" => INVALID_ENUM: |gl| gl.get_lightfv(LIGHT0, BAD, &mut [0.0; 4]);
        "get_materialfv FRONT_AND_BACK" => INVALID_ENUM: |gl| gl.get_materialfv(FRONT_AND_BACK, DIFFUSE, &mut [0.0; 4]);
        "get_materialfv DIFFUSE into 3" => INVALID_VALUE: |gl| gl.get_materialfv(FRONT, DIFFUSE, &mut [0.0; 3]);
        // Matrices.
        "matrix_mode BAD" => INVALID_ENUM: |gl| gl.matrix_mode(BAD);
        "load_matrixf 15 values" => INVALID_VALUE: |gl| gl.load_matrixf(&[0.0; 15]);
        "load_matrixd 15 values" => INVALID_VALUE: |gl| gl.load_matrixd(&[0.0; 15]);
        "mult_matrixf 15 values" => INVALID_VALUE: |gl| gl.mult_matrixf(&[0.0; 15]);
        "mult_matrixd 15 values" => INVALID_VALUE: |gl| gl.mult_matrixd(&[0.0; 15]);
        "load_matrixf inside begin/end" => INVALID_OPERATION: |gl| inside(gl, |gl| gl.load_matrixf(&[0.0; 16]));
        "push_matrix 31 times (depth 32)" => NO_ERROR: |gl| {
            for _ in 0..31 { gl.push_matrix(); }
            for _ in 0..31 { gl.pop_matrix(); }
        };
        "push_matrix 32 times (modelview)" => STACK_OVERFLOW: |gl| {
            for _ in 0..32 { gl.push_matrix(); }
            for _ in 0..31 { gl.pop_matrix(); }
        };
        "push_matrix 32 times (projection)" => STACK_OVERFLOW: |gl| {
            gl.matrix_mode(PROJECTION);
            for _ in 0..32 { gl.push_matrix(); }
            for _ in 0..31 { gl.pop_matrix(); }
            gl.matrix_mode(MODELVIEW)
        };
        "pop_matrix at depth 1" => STACK_UNDERFLOW: |gl| gl.pop_matrix();
        "pop_matrix at depth 1 (projection)" => STACK_UNDERFLOW: |gl| {
            gl.matrix_mode(PROJECTION);
            gl.pop_matrix();
            gl.matrix_mode(MODELVIEW)
        };
        "push_matrix inside begin/end" => INVALID_OPERATION: |gl| inside(gl, |gl| gl.push_matrix());
        "load_identity inside begin/end" => INVALID_OPERATION: |gl| inside(gl, |gl| gl.load_identity());
        "translatef inside begin/end" => INVALID_OPERATION: |gl| inside(gl, |gl| gl.translatef(1.0, 0.0, 0.0));
        "frustum near 0" => INVALID_VALUE: |gl| gl.frustum(-1.0, 1.0, -1.0, 1.0, 0.0, 10.0);
        "frustum far -1" => INVALID_VALUE: |gl| gl.frustum(-1.0, 1.0, -1.0, 1.0, 1.0, -1.0);
        "frustum left = right" => INVALID_VALUE: |gl| gl.frustum(1.0, 1.0, -1.0, 1.0, 1.0, 10.0);
        "ortho bottom = top" => INVALID_VALUE: |gl| gl.ortho(-1.0, 1.0, 2.0, 2.0, -1.0, 1.0);
        "ortho near = far" => INVALID_VALUE: |gl| gl.ortho(-1.0, 1.0, -1.0, 1.0, 3.0, 3.0);
        "glu_ortho_2d left = right" => INVALID_VALUE: |gl| gl.glu_ortho_2d(1.0, 1.0, 0.0, 1.0);
        "glu_perspective aspect 0 (GLU does nothing)" => NO_ERROR: |gl| {
            gl.matrix_mode(PROJECTION);
            gl.push_matrix();
            gl.glu_perspective(40.0, 0.0, 1.0, 10.0);
            gl.pop_matrix();
            gl.matrix_mode(MODELVIEW)
        };
        // Geometry.
        "begin BAD" => INVALID_ENUM: |gl| gl.begin(BAD);
        "begin inside begin/end" => INVALID_OPERATION: |gl| inside(gl, |gl| gl.begin(TRIANGLES));
        "end without begin" => INVALID_OPERATION: |gl| gl.end();
        "vertex, normal, colour inside begin/end" => NO_ERROR: |gl| inside(gl, |gl| {
            gl.color4f(1.0, 0.0, 0.0, 1.0);
            gl.normal3f(0.0, 0.0, 1.0);
            gl.vertex3f(0.0, 0.0, 0.0);
            gl.vertex2f(1.0, 0.0);
            gl.vertex4f(0.0, 1.0, 0.0, 1.0);
        });
        "vertex3fv 2 values" => INVALID_VALUE: |gl| gl.vertex3fv(&[1.0, 2.0]);
        "vertex3fv 2 values inside begin/end" => INVALID_VALUE: |gl| inside(gl, |gl| gl.vertex3fv(&[1.0, 2.0]));
        "normal3fv 1 value" => INVALID_VALUE: |gl| gl.normal3fv(&[1.0]);
        "color4fv 3 values" => INVALID_VALUE: |gl| gl.color4fv(&[1.0, 1.0, 1.0]);
        "enable_client_state BAD" => INVALID_ENUM: |gl| gl.enable_client_state(BAD);
        "enable_client_state inside begin/end" => INVALID_OPERATION: |gl| inside(gl, |gl| gl.enable_client_state(VERTEX_ARRAY));
        "vertex_pointer size 5" => INVALID_VALUE: |gl| gl.vertex_pointer(5, FLOAT, 0, &[0.0; 15]);
        "vertex_pointer size 1" => INVALID_VALUE: |gl| gl.vertex_pointer(1, FLOAT, 0, &[0.0; 15]);
        "vertex_pointer BAD type" => INVALID_ENUM: |gl| gl.vertex_pointer(3, BAD, 0, &[0.0; 9]);
        "vertex_pointer stride -4" => INVALID_VALUE: |gl| gl.vertex_pointer(3, FLOAT, -4, &[0.0; 9]);
        "color_pointer size 2" => INVALID_VALUE: |gl| gl.color_pointer(2, FLOAT, 0, &[0.0; 8]);
        "normal_pointer BAD type" => INVALID_ENUM: |gl| gl.normal_pointer(BAD, 0, &[0.0; 9]);
        "vertex_pointer inside begin/end" => INVALID_OPERATION: |gl| inside(gl, |gl| gl.vertex_pointer(3, FLOAT, 0, &[0.0; 9]));
        "draw_arrays BAD mode" => INVALID_ENUM: |gl| gl.draw_arrays(BAD, 0, 3);
        "draw_arrays count -1" => INVALID_VALUE: |gl| gl.draw_arrays(TRIANGLES, 0, -1);
        "draw_arrays inside begin/end" => INVALID_OPERATION: |gl| inside(gl, |gl| gl.draw_arrays(TRIANGLES, 0, 0));
        "draw_arrays past the arrays' end (skipped)" => NO_ERROR: |gl| {
            gl.enable_client_state(VERTEX_ARRAY);
            gl.vertex_pointer(3, FLOAT, 0, &[0.0; 9]);
            gl.draw_arrays(TRIANGLES, 0, 300);
            gl.disable_client_state(VERTEX_ARRAY)
        };
        "draw_elements count 6 with 3 indices" => INVALID_VALUE: |gl| gl.draw_elements(TRIANGLES, 6, UNSIGNED_INT, &[0, 1, 2]);
        "draw_elements count -1" => INVALID_VALUE: |gl| gl.draw_elements(TRIANGLES, -1, UNSIGNED_INT, &[0, 1, 2]);
        "draw_elements BAD mode" => INVALID_ENUM: |gl| gl.draw_elements(BAD, 3, UNSIGNED_INT, &[0, 1, 2]);
        "draw_elements BAD type" => INVALID_ENUM: |gl| gl.draw_elements(TRIANGLES, 3, BAD, &[0, 1, 2]);
        "draw_elements inside begin/end" => INVALID_OPERATION: |gl| inside(gl, |gl| gl.draw_elements(TRIANGLES, 3, UNSIGNED_INT, &[0, 1, 2]));
        "draw_elements index past the arrays' end (skipped)" => NO_ERROR: |gl| {
            gl.enable_client_state(VERTEX_ARRAY);
            gl.enable_client_state(NORMAL_ARRAY);
            gl.vertex_pointer(3, FLOAT, 0, &[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0]);
            gl.normal_pointer(FLOAT, 0, &[0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0]);
            gl.draw_elements(TRIANGLES, 6, UNSIGNED_INT, &[0, 1, 2, 1, 3, 2]);
            gl.draw_elements(TRIANGLE_STRIP, 5, UNSIGNED_INT, &[0, 1, 2, 3, 70_000]);
            gl.disable_client_state(VERTEX_ARRAY);
            gl.disable_client_state(NORMAL_ARRAY)
        };
        "glut_solid_sphere slices -1 (draws nothing)" => NO_ERROR: |gl| gl.glut_solid_sphere(1.0, -1, 4);
        // The first error wins.
        "INVALID_VALUE then INVALID_ENUM" => INVALID_VALUE: |gl| {
            gl.lightf(LIGHT0, SPOT_CUTOFF, 95.0);
            gl.enable(BAD)
        };
        "short slice then a GL error" => INVALID_VALUE: |gl| {
            gl.lightfv(LIGHT0, POSITION, &[1.0]);
            gl.enable(BAD)
        };
        "a GL error then a short slice" => INVALID_ENUM: |gl| {
            gl.enable(BAD);
            gl.lightfv(LIGHT0, POSITION, &[1.0])
        };
        "record_error then a GL error" => STACK_OVERFLOW: |gl| {
            gl.record_error(STACK_OVERFLOW);
            gl.pop_matrix()
        };
        "short slice then a GL error, inside begin/end" => INVALID_VALUE: |gl| inside(gl, |gl| {
            gl.vertex3fv(&[1.0]);
            gl.lightf(LIGHT0, SPOT_CUTOFF, 45.0)
        });
        "a GL error then a short slice, inside begin/end" => INVALID_OPERATION: |gl| inside(gl, |gl| {
            gl.load_identity();
            gl.vertex3fv(&[1.0])
        });
        "an error before begin, then one inside" => INVALID_ENUM: |gl| {
            gl.shade_model(BAD);
            inside(gl, |gl| gl.color4fv(&[]))
        };
    }
}
