//! The [`Gl`] trait: GL 1.x's fixed-function calls, with GL's names, arguments and errors.

use crate::consts::*;
use crate::glu;

/// The GL 1.x fixed-function API (with the GLU and GLUT calls a lighting program makes),
/// implemented by illume's [`crate::Context`], by the Mesa backend and by a recorder that
/// prints C.
///
/// # Names and arguments
/// Every call `glXxxYyy` is the method `xxx_yyy`: the snake case of the name without
/// `gl`, the type suffix kept on the last word (`glLightfv` is [`Gl::lightfv`],
/// `glMultMatrixf` is [`Gl::mult_matrixf`]); GLU and GLUT calls keep their prefix
/// ([`Gl::glu_look_at`], [`Gl::glut_solid_teapot`]). Argument types follow the C
/// prototypes: `GLenum` and `GLbitfield` are `u32`, `GLint` and `GLsizei` `i32`, `GLuint`
/// `u32`, `GLfloat` and `GLclampf` `f32`, `GLdouble` `f64`, `GLboolean` `bool`,
/// `const GLfloat *` is `&[f32]` and an output array `&mut [T]`.
///
/// # Errors
/// As in GL, a call never fails in Rust: an invalid enum records `INVALID_ENUM`, an
/// out-of-range value `INVALID_VALUE` (a slice shorter than the parameter needs is one
/// too), a call not allowed between [`Gl::begin`] and [`Gl::end`] `INVALID_OPERATION`;
/// the offending call changes no state, and [`Gl::get_error`] returns and clears the
/// first error recorded since the last call to it. No call sequence panics.
///
/// # Client memory
/// GL reads the arrays of [`Gl::vertex_pointer`] and friends when a draw call runs. A
/// Rust borrow cannot outlive the call that passes it, so implementations copy the
/// slice when the pointer is set; programs observe the same pictures.
///
/// ```
/// use illume_gl::{Context, Gl, *};
/// let mut gl = Context::new(64, 64);
/// gl.clear_color(0.0, 0.0, 0.0, 1.0);
/// gl.clear(COLOR_BUFFER_BIT | DEPTH_BUFFER_BIT);
/// gl.enable(LIGHTING);
/// gl.enable(LIGHT0);
/// gl.enable(DEPTH_TEST);
/// gl.matrix_mode(PROJECTION);
/// gl.glu_perspective(40.0, 1.0, 1.0, 10.0);
/// gl.matrix_mode(MODELVIEW);
/// gl.glu_look_at(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
/// gl.glut_solid_sphere(1.0, 32, 16);
/// gl.lightf(LIGHT0, SPOT_CUTOFF, 95.0); // outside 0..=90 and not 180
/// assert_eq!(gl.get_error(), INVALID_VALUE);
/// assert_eq!(gl.get_error(), NO_ERROR);
/// let mut px = [0u8; 4];
/// gl.read_pixels(32, 32, 1, 1, RGBA, UNSIGNED_BYTE, &mut px);
/// assert!(px[0] > 150, "the sphere's centre faces the light: {px:?}");
/// ```
pub trait Gl {
    // ---- State ------------------------------------------------------------------------

    /// `glEnable(cap)`: LIGHTING, LIGHT0..7, NORMALIZE, RESCALE_NORMAL, COLOR_MATERIAL,
    /// DEPTH_TEST, CULL_FACE, STENCIL_TEST, BLEND, SCISSOR_TEST, DITHER.
    fn enable(&mut self, cap: u32);
    /// `glDisable(cap)`.
    fn disable(&mut self, cap: u32);
    /// `glIsEnabled(cap)`; also the client arrays (VERTEX_ARRAY, NORMAL_ARRAY, COLOR_ARRAY).
    fn is_enabled(&mut self, cap: u32) -> bool;

    /// `glLightf(light, pname, param)`: SPOT_EXPONENT (0..=128), SPOT_CUTOFF (0..=90 or
    /// 180) and the attenuation factors (>= 0).
    fn lightf(&mut self, light: u32, pname: u32, param: f32);
    /// `glLightfv(light, pname, params)`: also AMBIENT, DIFFUSE, SPECULAR (4 values),
    /// POSITION (4, transformed by the current modelview as a point) and SPOT_DIRECTION
    /// (3, by the modelview's upper 3x3).
    fn lightfv(&mut self, light: u32, pname: u32, params: &[f32]);
    /// `glLighti`: [`Gl::lightf`] of `param as f32`.
    fn lighti(&mut self, light: u32, pname: u32, param: i32);
    /// `glLightiv`: colours map `i32::MAX` to 1.0 and `i32::MIN` to -1.0 linearly
    /// (`(2c + 1) / (2^32 - 1)`); positions and directions convert directly.
    fn lightiv(&mut self, light: u32, pname: u32, params: &[i32]);

    /// `glLightModelf(pname, param)`: LOCAL_VIEWER and TWO_SIDE (non-zero is true), COLOR_CONTROL.
    fn light_modelf(&mut self, pname: u32, param: f32);
    /// `glLightModelfv(pname, params)`: also LIGHT_MODEL_AMBIENT (4 values).
    fn light_modelfv(&mut self, pname: u32, params: &[f32]);
    /// `glLightModeli(pname, param)`.
    fn light_modeli(&mut self, pname: u32, param: i32);
    /// `glLightModeliv(pname, params)`: the ambient colour as in [`Gl::lightiv`].
    fn light_modeliv(&mut self, pname: u32, params: &[i32]);

    /// `glMaterialf(face, pname, param)`: SHININESS (0..=128). Allowed between begin and end.
    fn materialf(&mut self, face: u32, pname: u32, param: f32);
    /// `glMaterialfv(face, pname, params)`: AMBIENT, DIFFUSE, SPECULAR, EMISSION,
    /// AMBIENT_AND_DIFFUSE (4 values), SHININESS (1). Allowed between begin and end.
    fn materialfv(&mut self, face: u32, pname: u32, params: &[f32]);
    /// `glMateriali`.
    fn materiali(&mut self, face: u32, pname: u32, param: i32);
    /// `glMaterialiv`: colours as in [`Gl::lightiv`].
    fn materialiv(&mut self, face: u32, pname: u32, params: &[i32]);
    /// `glColorMaterial(face, mode)`: which material colours follow [`Gl::color4f`] under COLOR_MATERIAL.
    fn color_material(&mut self, face: u32, mode: u32);
    /// `glShadeModel(mode)`: FLAT, SMOOTH, or illume's [`ILLUME_PHONG`].
    fn shade_model(&mut self, mode: u32);
    /// `glFrontFace(mode)`: CCW (default) or CW.
    fn front_face(&mut self, mode: u32);
    /// `glCullFace(mode)`: BACK (default), FRONT or FRONT_AND_BACK.
    fn cull_face(&mut self, mode: u32);
    /// `glDepthFunc(func)`: NEVER, LESS (default), EQUAL, LEQUAL, GREATER, NOTEQUAL, GEQUAL, ALWAYS.
    fn depth_func(&mut self, func: u32);
    /// `glDepthMask(flag)`.
    fn depth_mask(&mut self, flag: bool);
    /// `glColorMask(r, g, b, a)`.
    fn color_mask(&mut self, red: bool, green: bool, blue: bool, alpha: bool);
    /// `glStencilFunc(func, ref, mask)`: `ref` is clamped to 0..=255.
    fn stencil_func(&mut self, func: u32, reference: i32, mask: u32);
    /// `glStencilOp(sfail, dpfail, dppass)`.
    fn stencil_op(&mut self, sfail: u32, dpfail: u32, dppass: u32);
    /// `glStencilMask(mask)`.
    fn stencil_mask(&mut self, mask: u32);
    /// `glBlendFunc(sfactor, dfactor)`.
    fn blend_func(&mut self, sfactor: u32, dfactor: u32);
    /// `glScissor(x, y, width, height)`.
    fn scissor(&mut self, x: i32, y: i32, width: i32, height: i32);
    /// `glClearColor(r, g, b, a)`: clamped to [0, 1].
    fn clear_color(&mut self, red: f32, green: f32, blue: f32, alpha: f32);
    /// `glClearDepth(depth)`: clamped to [0, 1].
    fn clear_depth(&mut self, depth: f64);
    /// `glClearStencil(s)`.
    fn clear_stencil(&mut self, s: i32);
    /// `glClear(mask)`: COLOR_BUFFER_BIT, DEPTH_BUFFER_BIT, STENCIL_BUFFER_BIT, under the
    /// scissor box and the write masks.
    fn clear(&mut self, mask: u32);
    /// `glViewport(x, y, width, height)`.
    fn viewport(&mut self, x: i32, y: i32, width: i32, height: i32);
    /// `glPixelStorei(pname, param)`: PACK_ALIGNMENT and UNPACK_ALIGNMENT (1, 2, 4, 8).
    fn pixel_storei(&mut self, pname: u32, param: i32);
    /// `glReadPixels(x, y, width, height, format, type, pixels)`: RGBA or RGB,
    /// UNSIGNED_BYTE, or DEPTH_COMPONENT, UNSIGNED_INT (4 bytes a pixel in native byte
    /// order: the 24-bit depth `d` as [`crate::depth_uint`]`(d)`, so `value >> 8 == d`);
    /// rows bottom-up, each padded to PACK_ALIGNMENT. Pixels outside the framebuffer are
    /// left as they are in `pixels`.
    #[allow(clippy::too_many_arguments)]
    fn read_pixels(
        &mut self,
        x: i32,
        y: i32,
        width: i32,
        height: i32,
        format: u32,
        type_: u32,
        pixels: &mut [u8],
    );
    /// `glFinish()`: every command so far has reached the framebuffer.
    fn finish(&mut self);
    /// `glFlush()`.
    fn flush(&mut self);
    /// `glGetError()`: the first error recorded since the last call, then `NO_ERROR`.
    fn get_error(&mut self) -> u32;

    /// `glGetFloatv(pname, params)`: matrices (column-major), colours, the viewport,
    /// clear values, and every integer state as a float.
    fn get_floatv(&mut self, pname: u32, params: &mut [f32]);
    /// `glGetIntegerv(pname, params)`.
    fn get_integerv(&mut self, pname: u32, params: &mut [i32]);
    /// `glGetBooleanv(pname, params)`: capabilities and the write masks.
    fn get_booleanv(&mut self, pname: u32, params: &mut [bool]);
    /// `glGetLightfv(light, pname, params)`: positions and directions in eye space, as stored.
    fn get_lightfv(&mut self, light: u32, pname: u32, params: &mut [f32]);
    /// `glGetMaterialfv(face, pname, params)`: FRONT or BACK.
    fn get_materialfv(&mut self, face: u32, pname: u32, params: &mut [f32]);

    // ---- Matrices ---------------------------------------------------------------------

    /// `glMatrixMode(mode)`: MODELVIEW or PROJECTION.
    fn matrix_mode(&mut self, mode: u32);
    /// `glLoadIdentity()`.
    fn load_identity(&mut self);
    /// `glLoadMatrixf(m)`: 16 values, column-major.
    fn load_matrixf(&mut self, m: &[f32]);
    /// `glLoadMatrixd(m)`: rounded to f32, as Mesa stores matrices.
    fn load_matrixd(&mut self, m: &[f64]);
    /// `glMultMatrixf(m)`: `C = C * M`.
    fn mult_matrixf(&mut self, m: &[f32]);
    /// `glMultMatrixd(m)`: rounded to f32, then [`Gl::mult_matrixf`].
    fn mult_matrixd(&mut self, m: &[f64]);
    /// `glPushMatrix()`: STACK_OVERFLOW past 32 modelview or 32 projection matrices (Mesa's depths).
    fn push_matrix(&mut self);
    /// `glPopMatrix()`: STACK_UNDERFLOW at depth 1.
    fn pop_matrix(&mut self);
    /// `glTranslatef(x, y, z)`.
    fn translatef(&mut self, x: f32, y: f32, z: f32);
    /// `glTranslated(x, y, z)`: rounded to f32.
    fn translated(&mut self, x: f64, y: f64, z: f64) {
        self.translatef(x as f32, y as f32, z as f32);
    }
    /// `glRotatef(angle, x, y, z)`: degrees, counter-clockwise about the axis.
    fn rotatef(&mut self, angle: f32, x: f32, y: f32, z: f32);
    /// `glRotated(angle, x, y, z)`: rounded to f32.
    fn rotated(&mut self, angle: f64, x: f64, y: f64, z: f64) {
        self.rotatef(angle as f32, x as f32, y as f32, z as f32);
    }
    /// `glScalef(x, y, z)`.
    fn scalef(&mut self, x: f32, y: f32, z: f32);
    /// `glScaled(x, y, z)`: rounded to f32.
    fn scaled(&mut self, x: f64, y: f64, z: f64) {
        self.scalef(x as f32, y as f32, z as f32);
    }
    /// `glFrustum(left, right, bottom, top, near, far)`: INVALID_VALUE when near or far
    /// is not positive, or left = right, bottom = top or near = far.
    fn frustum(&mut self, left: f64, right: f64, bottom: f64, top: f64, near: f64, far: f64);
    /// `glOrtho(left, right, bottom, top, near, far)`: INVALID_VALUE when left = right,
    /// bottom = top or near = far.
    fn ortho(&mut self, left: f64, right: f64, bottom: f64, top: f64, near: f64, far: f64);

    // ---- Geometry ---------------------------------------------------------------------

    /// `glBegin(mode)`: POINTS, LINES, LINE_STRIP, LINE_LOOP, TRIANGLES, TRIANGLE_STRIP,
    /// TRIANGLE_FAN, QUADS, QUAD_STRIP, POLYGON.
    fn begin(&mut self, mode: u32);
    /// `glEnd()`.
    fn end(&mut self);
    /// `glVertex2f(x, y)`: `(x, y, 0, 1)`.
    fn vertex2f(&mut self, x: f32, y: f32) {
        self.vertex4f(x, y, 0.0, 1.0);
    }
    /// `glVertex3f(x, y, z)`: `(x, y, z, 1)`.
    fn vertex3f(&mut self, x: f32, y: f32, z: f32) {
        self.vertex4f(x, y, z, 1.0);
    }
    /// `glVertex4f(x, y, z, w)`: a vertex with the current normal, colour and material.
    fn vertex4f(&mut self, x: f32, y: f32, z: f32, w: f32);
    /// `glVertex3fv(v)`: three values.
    fn vertex3fv(&mut self, v: &[f32]) {
        match v {
            [x, y, z, ..] => self.vertex3f(*x, *y, *z),
            _ => self.record_error(INVALID_VALUE),
        }
    }
    /// `glNormal3f(x, y, z)`: the current normal.
    fn normal3f(&mut self, x: f32, y: f32, z: f32);
    /// `glNormal3fv(v)`: three values.
    fn normal3fv(&mut self, v: &[f32]) {
        match v {
            [x, y, z, ..] => self.normal3f(*x, *y, *z),
            _ => self.record_error(INVALID_VALUE),
        }
    }
    /// `glColor3f(r, g, b)`: `(r, g, b, 1)`.
    fn color3f(&mut self, red: f32, green: f32, blue: f32) {
        self.color4f(red, green, blue, 1.0);
    }
    /// `glColor4f(r, g, b, a)`: the current colour (not clamped until used).
    fn color4f(&mut self, red: f32, green: f32, blue: f32, alpha: f32);
    /// `glColor3ub(r, g, b)`: `c / 255`.
    fn color3ub(&mut self, red: u8, green: u8, blue: u8) {
        self.color4ub(red, green, blue, 255);
    }
    /// `glColor4ub(r, g, b, a)`: `c / 255`.
    fn color4ub(&mut self, red: u8, green: u8, blue: u8, alpha: u8) {
        let f = |c: u8| f32::from(c) / 255.0;
        self.color4f(f(red), f(green), f(blue), f(alpha));
    }
    /// `glColor4fv(v)`: four values.
    fn color4fv(&mut self, v: &[f32]) {
        match v {
            [r, g, b, a, ..] => self.color4f(*r, *g, *b, *a),
            _ => self.record_error(INVALID_VALUE),
        }
    }

    /// `glEnableClientState(array)`: VERTEX_ARRAY, NORMAL_ARRAY, COLOR_ARRAY.
    fn enable_client_state(&mut self, array: u32);
    /// `glDisableClientState(array)`.
    fn disable_client_state(&mut self, array: u32);
    /// `glVertexPointer(size, type, stride, pointer)`: size 2, 3 or 4, type FLOAT, stride
    /// in bytes (0: tightly packed; a multiple of 4 here, since the data is `f32`).
    fn vertex_pointer(&mut self, size: i32, type_: u32, stride: i32, pointer: &[f32]);
    /// `glNormalPointer(type, stride, pointer)`: three values per normal, type FLOAT.
    fn normal_pointer(&mut self, type_: u32, stride: i32, pointer: &[f32]);
    /// `glColorPointer(size, type, stride, pointer)`: size 3 or 4, type FLOAT.
    fn color_pointer(&mut self, size: i32, type_: u32, stride: i32, pointer: &[f32]);
    /// `glDrawArrays(mode, first, count)`: elements `first..first + count` of the enabled arrays.
    fn draw_arrays(&mut self, mode: u32, first: i32, count: i32);
    /// `glDrawElements(mode, count, type, indices)`: type UNSIGNED_INT (the slice is `u32`);
    /// a primitive with an index past the arrays' end is skipped.
    fn draw_elements(&mut self, mode: u32, count: i32, type_: u32, indices: &[u32]);

    /// Records `error` as GL does (kept only when no error is pending). Used by the
    /// provided methods; not a GL call.
    fn record_error(&mut self, error: u32);

    /// illume's extension, not a GL call: draws `mesh` as
    /// `glDrawElements(GL_TRIANGLES)` over client arrays of its positions, its normals
    /// (when `normals`) and, when `color` is given, a colour array of that one colour;
    /// afterwards the vertex and normal arrays are disabled, and the colour array when
    /// `color` set it, as freeglut's solids leave them (`fghDrawGeometrySolid11` enables,
    /// draws and disables `GL_VERTEX_ARRAY` and `GL_NORMAL_ARRAY`, and leaves
    /// `GL_COLOR_ARRAY` as it was: a colour array left enabled colours the draw). The
    /// current normal and colour do not change, and an empty mesh changes nothing.
    /// The array pointers afterwards are unspecified (freeglut frees the arrays of its
    /// sphere, cone, cylinder and torus when it returns): set them again before drawing
    /// client arrays.
    ///
    /// The provided method makes exactly those GL calls (so Mesa and the recorder see
    /// plain GL); illume's [`crate::Context`] draws the borrowed mesh directly, without
    /// copying it into arrays, and gives the same pixels.
    fn illume_draw_mesh(
        &mut self,
        mesh: &illume_mesh::Mesh,
        normals: bool,
        color: Option<[f32; 4]>,
    ) {
        draw_mesh_arrays(self, mesh, normals, color);
    }

    /// illume's extension, not a GL call: [`Gl::illume_draw_mesh`] of `mesh` with face
    /// normals, that is of its unshared copy [`illume_mesh::Mesh::with_face_normals`]
    /// (each triangle's three corners with its geometric normal), normals on.
    ///
    /// The provided method makes that copy and draws it with `illume_draw_mesh`;
    /// illume's [`crate::Context`] builds it in memory it keeps between draws (drawing
    /// it again allocates nothing) and gives the same pixels.
    fn illume_draw_mesh_face_normals(&mut self, mesh: &illume_mesh::Mesh, color: Option<[f32; 4]>) {
        self.illume_draw_mesh(&mesh.with_face_normals(), true, color);
    }

    // ---- GLU --------------------------------------------------------------------------

    /// `gluLookAt(eye, center, up)`, as SGI GLU 9.0 computes it: the rotation in `float`
    /// ([`glu::look_at_rotation`]) through `glMultMatrixf`, then `glTranslated(-eye)`.
    #[allow(clippy::too_many_arguments)]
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
        let m = glu::look_at_rotation(
            [eye_x, eye_y, eye_z],
            [center_x, center_y, center_z],
            [up_x, up_y, up_z],
        );
        self.mult_matrixf(&m);
        self.translated(-eye_x, -eye_y, -eye_z);
    }
    /// `gluPerspective(fovy, aspect, near, far)`: GLU's matrix in double
    /// ([`glu::perspective_matrix`]) through `glMultMatrixd`; GLU does nothing when
    /// `far = near`, `sin(fovy / 2) = 0` or `aspect = 0`.
    fn glu_perspective(&mut self, fovy: f64, aspect: f64, near: f64, far: f64) {
        if let Some(m) = glu::perspective_matrix(fovy, aspect, near, far) {
            self.mult_matrixd(&m);
        }
    }
    /// `gluOrtho2D(left, right, bottom, top)`: `glOrtho(left, right, bottom, top, -1, 1)`.
    fn glu_ortho_2d(&mut self, left: f64, right: f64, bottom: f64, top: f64) {
        self.ortho(left, right, bottom, top, -1.0, 1.0);
    }

    // ---- GLUT solids ------------------------------------------------------------------

    /// `glutSolidTeapot(size)`: freeglut 3's teapot (8 x 8 samples per patch, 3136
    /// triangles, clockwise seen from outside as GLUT's), drawn as vertex arrays.
    fn glut_solid_teapot(&mut self, size: f64) {
        draw_mesh(self, &crate::solid::teapot(size));
    }
    /// `glutSolidSphere(radius, slices, stacks)`: freeglut 3's sphere (pole on z).
    fn glut_solid_sphere(&mut self, radius: f64, slices: i32, stacks: i32) {
        draw_mesh(self, &crate::solid::sphere(radius, slices, stacks));
    }
    /// `glutSolidTorus(inner_radius, outer_radius, sides, rings)`: freeglut 3's torus.
    fn glut_solid_torus(&mut self, inner_radius: f64, outer_radius: f64, sides: i32, rings: i32) {
        draw_mesh(
            self,
            &crate::solid::torus(inner_radius, outer_radius, sides, rings),
        );
    }
    /// `glutSolidCube(size)`: freeglut 3's cube (24 vertices, face normals).
    fn glut_solid_cube(&mut self, size: f64) {
        draw_mesh(self, &crate::solid::cube(size));
    }
    /// `glutSolidCone(base, height, slices, stacks)`: freeglut 3's cone (apex on +z).
    fn glut_solid_cone(&mut self, base: f64, height: f64, slices: i32, stacks: i32) {
        draw_mesh(self, &crate::solid::cone(base, height, slices, stacks));
    }
    /// `glutSolidCylinder(radius, height, slices, stacks)`: freeglut 3's closed cylinder
    /// from z = 0 to z = `height` ([`illume_mesh::cylinder`]: its caps and stacks as
    /// triangle strips); nothing for negative counts.
    fn glut_solid_cylinder(&mut self, radius: f64, height: f64, slices: i32, stacks: i32) {
        draw_mesh(
            self,
            &crate::solid::cylinder(radius, height, slices, stacks),
        );
    }
    /// `glutSolidTetrahedron()`: freeglut 3's tetrahedron with corners on the unit
    /// sphere and per-face normals ([`illume_mesh::tetrahedron`]); freeglut draws it
    /// with `glDrawArrays(GL_TRIANGLES)`, here the same triangles as elements.
    fn glut_solid_tetrahedron(&mut self) {
        draw_mesh(self, &crate::solid::tetrahedron());
    }
    /// `glutSolidOctahedron()`: corners `(+-1, 0, 0)`, `(0, +-1, 0)`, `(0, 0, +-1)`,
    /// per-face normals ([`illume_mesh::octahedron`]).
    fn glut_solid_octahedron(&mut self) {
        draw_mesh(self, &crate::solid::octahedron());
    }
    /// `glutSolidDodecahedron()`: freeglut 3's dodecahedron round the cube
    /// `(+-1, +-1, +-1)`, each pentagon as freeglut's 3 triangles, per-face normals
    /// ([`illume_mesh::dodecahedron`]).
    fn glut_solid_dodecahedron(&mut self) {
        draw_mesh(self, &crate::solid::dodecahedron());
    }
    /// `glutSolidIcosahedron()`: freeglut 3's icosahedron with corners on the unit
    /// sphere and freeglut's unnormalised face normals ([`illume_mesh::icosahedron`]).
    fn glut_solid_icosahedron(&mut self) {
        draw_mesh(self, &crate::solid::icosahedron());
    }
    /// `glutSolidRhombicDodecahedron()`: freeglut 3's rhombic dodecahedron, each rhombus
    /// as 2 triangles, with freeglut's face normals ([`illume_mesh::rhombic_dodecahedron`]).
    fn glut_solid_rhombic_dodecahedron(&mut self) {
        draw_mesh(self, &crate::solid::rhombic_dodecahedron());
    }
    /// `glutSolidSierpinskiSponge(num_levels, offset, scale)`: `4^num_levels`
    /// tetrahedra ([`illume_mesh::sierpinski_sponge`], `scale` rounded to `f32` as
    /// freeglut does); nothing for a negative level.
    fn glut_solid_sierpinski_sponge(&mut self, num_levels: i32, offset: [f64; 3], scale: f64) {
        draw_mesh(
            self,
            &crate::solid::sierpinski_sponge(num_levels, offset, scale),
        );
    }

    // ---- GLUT wire shapes -------------------------------------------------------------
    //
    // The provided methods make freeglut's calls through [`crate::wire`]; illume's
    // [`crate::Context`] keeps each shape's arrays between draws (drawing it again
    // allocates nothing) and gives the same pixels.

    /// `glutWireTeapot(size)`: [`crate::wire::Wire::teapot`].
    fn glut_wire_teapot(&mut self, size: f64) {
        crate::wire::teapot(self, size);
    }
    /// `glutWireSphere(radius, slices, stacks)`: [`crate::wire::Wire::sphere`].
    fn glut_wire_sphere(&mut self, radius: f64, slices: i32, stacks: i32) {
        crate::wire::sphere(self, radius, slices, stacks);
    }
    /// `glutWireTorus(inner_radius, outer_radius, sides, rings)`: [`crate::wire::Wire::torus`].
    fn glut_wire_torus(&mut self, inner_radius: f64, outer_radius: f64, sides: i32, rings: i32) {
        crate::wire::torus(self, inner_radius, outer_radius, sides, rings);
    }
    /// `glutWireCube(size)`: [`crate::wire::Wire::cube`].
    fn glut_wire_cube(&mut self, size: f64) {
        crate::wire::cube(self, size);
    }
    /// `glutWireCone(base, height, slices, stacks)`: [`crate::wire::Wire::cone`].
    fn glut_wire_cone(&mut self, base: f64, height: f64, slices: i32, stacks: i32) {
        crate::wire::cone(self, base, height, slices, stacks);
    }
    /// `glutWireCylinder(radius, height, slices, stacks)`: [`crate::wire::Wire::cylinder`].
    fn glut_wire_cylinder(&mut self, radius: f64, height: f64, slices: i32, stacks: i32) {
        crate::wire::cylinder(self, radius, height, slices, stacks);
    }
    /// `glutWireTetrahedron()`: [`crate::wire::Wire::tetrahedron`].
    fn glut_wire_tetrahedron(&mut self) {
        crate::wire::tetrahedron(self);
    }
    /// `glutWireOctahedron()`: [`crate::wire::Wire::octahedron`].
    fn glut_wire_octahedron(&mut self) {
        crate::wire::octahedron(self);
    }
    /// `glutWireDodecahedron()`: [`crate::wire::Wire::dodecahedron`].
    fn glut_wire_dodecahedron(&mut self) {
        crate::wire::dodecahedron(self);
    }
    /// `glutWireIcosahedron()`: [`crate::wire::Wire::icosahedron`].
    fn glut_wire_icosahedron(&mut self) {
        crate::wire::icosahedron(self);
    }
    /// `glutWireRhombicDodecahedron()`: [`crate::wire::Wire::rhombic_dodecahedron`].
    fn glut_wire_rhombic_dodecahedron(&mut self) {
        crate::wire::rhombic_dodecahedron(self);
    }
    /// `glutWireSierpinskiSponge(num_levels, offset, scale)`:
    /// [`crate::wire::Wire::sierpinski_sponge`].
    fn glut_wire_sierpinski_sponge(&mut self, num_levels: i32, offset: [f64; 3], scale: f64) {
        crate::wire::sierpinski_sponge(self, num_levels, offset, scale);
    }
}

/// Draws `mesh` as freeglut 3 draws its solids: vertex and normal arrays enabled,
/// `glDrawElements(GL_TRIANGLES, ...)`, both arrays disabled afterwards
/// ([`Gl::illume_draw_mesh`] with normals and no colour).
pub fn draw_mesh<G: Gl + ?Sized>(gl: &mut G, mesh: &illume_mesh::Mesh) {
    gl.illume_draw_mesh(mesh, true, None);
}

/// [`Gl::illume_draw_mesh`] as plain GL calls on client arrays.
pub(crate) fn draw_mesh_arrays<G: Gl + ?Sized>(
    gl: &mut G,
    mesh: &illume_mesh::Mesh,
    normals: bool,
    color: Option<[f32; 4]>,
) {
    let Ok(count) = i32::try_from(mesh.triangles.len() * 3) else {
        return;
    };
    if count == 0 {
        return;
    }
    let positions: Vec<f32> = mesh.positions.iter().flat_map(|p| p.to_array()).collect();
    let indices: Vec<u32> = mesh.triangles.iter().flatten().copied().collect();
    gl.enable_client_state(VERTEX_ARRAY);
    gl.vertex_pointer(3, FLOAT, 0, &positions);
    if normals {
        let n: Vec<f32> = mesh.normals.iter().flat_map(|n| n.to_array()).collect();
        gl.enable_client_state(NORMAL_ARRAY);
        gl.normal_pointer(FLOAT, 0, &n);
    }
    if let Some(c) = color {
        let colors: Vec<f32> = (0..mesh.positions.len()).flat_map(|_| c).collect();
        gl.enable_client_state(COLOR_ARRAY);
        gl.color_pointer(4, FLOAT, 0, &colors);
    }
    gl.draw_elements(TRIANGLES, count, UNSIGNED_INT, &indices);
    gl.disable_client_state(VERTEX_ARRAY);
    gl.disable_client_state(NORMAL_ARRAY);
    if color.is_some() {
        gl.disable_client_state(COLOR_ARRAY);
    }
}
