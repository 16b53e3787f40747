//! The `gl*` entry points illume implements, with GL's C names and prototypes
//! (`GLenum` is `u32`, `GLboolean` `u8`, `GLint` and `GLsizei` `i32`, `GLfloat` `f32`,
//! `GLdouble` `f64`), forwarded to this thread's [`illume_gl::Context`].
//!
//! What the C ABI adds to the [`Gl`] trait:
//! - Pointers: a null pointer where GL reads or writes values is `GL_INVALID_VALUE`
//!   (Mesa would crash); otherwise the call reads as many values as its `pname` takes
//!   ([`illume_gl::arrays`]), and an unknown `pname` is the context's `GL_INVALID_ENUM`.
//! - The type variants (`glVertex3d`, `glColor3ub`, `glNormal3b`, ...): converted to
//!   float as GL 2.1's table 2.9 and Mesa do (`ub`: `c / 255`; `b`: `(2c + 1) / 255`; `s`:
//!   `(2c + 1) / 65535`; `i`: `(2c + 1) / (2^32 - 2)`; `us`, `ui`: `c / (2^n - 1)`).
//! - Client arrays: `glVertexPointer` keeps the program's pointer (types `GL_SHORT`,
//!   `GL_INT`, `GL_FLOAT`, `GL_DOUBLE`, and for normals and colours the integer types
//!   too); `glDrawArrays`, `glDrawElements` (indices of `GL_UNSIGNED_BYTE`,
//!   `GL_UNSIGNED_SHORT`, `GL_UNSIGNED_INT`) and `glArrayElement` read the elements they
//!   draw at that moment, as GL does.
//! - `glFlush` and `glFinish` show a single-buffered GLUT window's frame
//!   ([`crate::glut`]).

// tidy: long file: the export table, one short forwarding function per GL entry point in
// the order of gl.h; splitting it would scatter one list.

use std::ffi::c_void;

use illume_gl::arrays::{light_model_param_count, light_param_count, material_param_count};
use illume_gl::*;

use crate::state::{ClientArray, Current, with_current, with_gl};

mod client_arrays;
mod convert;

pub(crate) use client_arrays::sync_colors;
use client_arrays::{component, read_indices, set_pointer, sync_arrays};
use convert::*;

/// `GL_VENDOR`, `GL_RENDERER`, `GL_VERSION`, `GL_EXTENSIONS`.
const VENDOR: u32 = 0x1F00;
const RENDERER: u32 = 0x1F01;
const VERSION: u32 = 0x1F02;
const EXTENSIONS: u32 = 0x1F03;

/// What `glGetString` answers (NUL-terminated).
const VENDOR_STRING: &[u8] = b"illume\0";
const RENDERER_STRING: &[u8] = b"illume (CPU, fixed function)\0";
const VERSION_STRING: &[u8] = b"1.1 illume\0";
const EXTENSIONS_STRING: &[u8] = b"\0";

/// GL's `glHint` targets and modes (hints may be ignored; illume ignores them).
const HINT_TARGETS: [u32; 7] = [0x0C50, 0x0C51, 0x0C52, 0x0C53, 0x0C54, 0x8192, 0x84EF];
const HINT_MODES: [u32; 3] = [0x1100, 0x1101, 0x1102];

/// `glDrawBuffer` and `glReadBuffer`: NONE, FRONT_LEFT .. BACK_RIGHT, FRONT, BACK, LEFT,
/// RIGHT, FRONT_AND_BACK; AUX0..3 exist in GL but not here.
const COLOR_BUFFERS: [u32; 10] = [
    0x0400, 0x0401, 0x0402, 0x0403, 0x0404, 0x0405, 0x0406, 0x0407, 0x0408, 0,
];
const AUX_BUFFERS: [u32; 4] = [0x0409, 0x040A, 0x040B, 0x040C];

/// `f` on the `n` values at `p`; null is `GL_INVALID_VALUE` (GL needs the values).
fn with_values<T: Copy>(p: *const T, n: usize, f: impl FnOnce(&mut Context, &[T])) {
    with_gl(|gl| {
        if p.is_null() {
            gl.record_error(INVALID_VALUE);
        } else {
            // SAFETY: GL's contract: a non-null pointer passed to this call points to the
            // `n` values the call reads.
            f(gl, unsafe { std::slice::from_raw_parts(p, n) });
        }
    });
}

/// `f` on the values at `p` of a call whose `pname` takes `n` of them; `n = 0` (a
/// `pname` GL does not know) passes an empty slice, for the call to record
/// `GL_INVALID_ENUM`.
fn with_params<T: Copy>(p: *const T, n: usize, f: impl FnOnce(&mut Context, &[T])) {
    if n == 0 {
        with_gl(|gl| f(gl, &[]));
    } else {
        with_values(p, n, f);
    }
}

/// `f` on the `n` values at `p` to be written; null is `GL_INVALID_VALUE`, `n = 0` an
/// empty slice (`GL_INVALID_ENUM` from the call).
fn with_out<T: Copy>(p: *mut T, n: usize, f: impl FnOnce(&mut Context, &mut [T])) {
    with_gl(|gl| {
        if n == 0 {
            f(gl, &mut []);
        } else if p.is_null() {
            gl.record_error(INVALID_VALUE);
        } else {
            // SAFETY: GL's contract: the pointer points to room for the `n` values this
            // query writes.
            f(gl, unsafe { std::slice::from_raw_parts_mut(p, n) });
        }
    });
}

/// A 4x4 matrix read transposed (`glLoadTransposeMatrix`).
fn transposed<T: Copy>(m: &[T]) -> Vec<T> {
    (0..16).map(|i| m[(i % 4) * 4 + i / 4]).collect()
}

/// `glRect`: `glBegin(GL_POLYGON)`, `(x1, y1), (x2, y1), (x2, y2), (x1, y2)`, `glEnd()`.
fn rect(gl: &mut Context, x1: f32, y1: f32, x2: f32, y2: f32) {
    gl.begin(POLYGON);
    gl.vertex2f(x1, y1);
    gl.vertex2f(x2, y1);
    gl.vertex2f(x2, y2);
    gl.vertex2f(x1, y2);
    gl.end();
}

/// GL's `GLboolean` of a Rust `bool`.
fn boolean(b: bool) -> u8 {
    u8::from(b)
}

/// Bytes `glReadPixels` writes for a `width` x `height` block of `components` bytes
/// per pixel with rows padded to `alignment`.
fn read_pixels_len(width: i32, height: i32, components: usize, alignment: i32) -> usize {
    if width <= 0 || height <= 0 {
        return 0;
    }
    let row = width as usize * components;
    let a = alignment.max(1) as usize;
    let padded = row.div_ceil(a) * a;
    padded * (height as usize - 1) + row
}

exports! { IMPLEMENTED;
    // ---- State -----------------------------------------------------------------------
    /// `glEnable(cap)`.
    fn glEnable(cap: u32) {
        with_gl(|gl| gl.enable(cap));
    }
    /// `glDisable(cap)`.
    fn glDisable(cap: u32) {
        with_gl(|gl| gl.disable(cap));
    }
    /// `glIsEnabled(cap)`.
    fn glIsEnabled(cap: u32) -> u8 {
        with_gl(|gl| boolean(gl.is_enabled(cap)))
    }
    /// `glHint(target, mode)`: checked, then ignored (GL allows it).
    fn glHint(target: u32, mode: u32) {
        with_gl(|gl| {
            if !HINT_TARGETS.contains(&target) || !HINT_MODES.contains(&mode) {
                gl.record_error(INVALID_ENUM);
            }
        });
    }
    /// `glLightf(light, pname, param)`.
    fn glLightf(light: u32, pname: u32, param: f32) {
        with_gl(|gl| gl.lightf(light, pname, param));
    }
    /// `glLightfv(light, pname, params)`.
    fn glLightfv(light: u32, pname: u32, params: *const f32) {
        with_params(params, light_param_count(pname), |gl, p| gl.lightfv(light, pname, p));
    }
    /// `glLighti(light, pname, param)`.
    fn glLighti(light: u32, pname: u32, param: i32) {
        with_gl(|gl| gl.lighti(light, pname, param));
    }
    /// `glLightiv(light, pname, params)`.
    fn glLightiv(light: u32, pname: u32, params: *const i32) {
        with_params(params, light_param_count(pname), |gl, p| gl.lightiv(light, pname, p));
    }
    /// `glLightModelf(pname, param)`.
    fn glLightModelf(pname: u32, param: f32) {
        with_gl(|gl| gl.light_modelf(pname, param));
    }
    /// `glLightModelfv(pname, params)`.
    fn glLightModelfv(pname: u32, params: *const f32) {
        with_params(params, light_model_param_count(pname), |gl, p| gl.light_modelfv(pname, p));
    }
    /// `glLightModeli(pname, param)`.
    fn glLightModeli(pname: u32, param: i32) {
        with_gl(|gl| gl.light_modeli(pname, param));
    }
    /// `glLightModeliv(pname, params)`.
    fn glLightModeliv(pname: u32, params: *const i32) {
        with_params(params, light_model_param_count(pname), |gl, p| gl.light_modeliv(pname, p));
    }
    /// `glMaterialf(face, pname, param)`.
    fn glMaterialf(face: u32, pname: u32, param: f32) {
        with_gl(|gl| gl.materialf(face, pname, param));
    }
    /// `glMaterialfv(face, pname, params)`.
    fn glMaterialfv(face: u32, pname: u32, params: *const f32) {
        with_params(params, material_param_count(pname), |gl, p| gl.materialfv(face, pname, p));
    }
    /// `glMateriali(face, pname, param)`.
    fn glMateriali(face: u32, pname: u32, param: i32) {
        with_gl(|gl| gl.materiali(face, pname, param));
    }
    /// `glMaterialiv(face, pname, params)`.
    fn glMaterialiv(face: u32, pname: u32, params: *const i32) {
        with_params(params, material_param_count(pname), |gl, p| gl.materialiv(face, pname, p));
    }
    /// `glColorMaterial(face, mode)`.
    fn glColorMaterial(face: u32, mode: u32) {
        with_gl(|gl| gl.color_material(face, mode));
    }
    /// `glShadeModel(mode)`.
    fn glShadeModel(mode: u32) {
        with_gl(|gl| gl.shade_model(mode));
    }
    /// `glFrontFace(mode)`.
    fn glFrontFace(mode: u32) {
        with_gl(|gl| gl.front_face(mode));
    }
    /// `glCullFace(mode)`.
    fn glCullFace(mode: u32) {
        with_gl(|gl| gl.cull_face(mode));
    }
    /// `glDepthFunc(func)`.
    fn glDepthFunc(func: u32) {
        with_gl(|gl| gl.depth_func(func));
    }
    /// `glDepthMask(flag)`.
    fn glDepthMask(flag: u8) {
        with_gl(|gl| gl.depth_mask(flag != 0));
    }
    /// `glColorMask(red, green, blue, alpha)`.
    fn glColorMask(red: u8, green: u8, blue: u8, alpha: u8) {
        with_gl(|gl| gl.color_mask(red != 0, green != 0, blue != 0, alpha != 0));
    }
    /// `glStencilFunc(func, ref, mask)`.
    fn glStencilFunc(func: u32, reference: i32, mask: u32) {
        with_gl(|gl| gl.stencil_func(func, reference, mask));
    }
    /// `glStencilOp(sfail, dpfail, dppass)`.
    fn glStencilOp(sfail: u32, dpfail: u32, dppass: u32) {
        with_gl(|gl| gl.stencil_op(sfail, dpfail, dppass));
    }
    /// `glStencilMask(mask)`.
    fn glStencilMask(mask: u32) {
        with_gl(|gl| gl.stencil_mask(mask));
    }
    /// `glBlendFunc(sfactor, dfactor)`.
    fn glBlendFunc(sfactor: u32, dfactor: u32) {
        with_gl(|gl| gl.blend_func(sfactor, dfactor));
    }
    /// `glScissor(x, y, width, height)`.
    fn glScissor(x: i32, y: i32, width: i32, height: i32) {
        with_gl(|gl| gl.scissor(x, y, width, height));
    }
    /// `glClearColor(red, green, blue, alpha)`.
    fn glClearColor(red: f32, green: f32, blue: f32, alpha: f32) {
        with_gl(|gl| gl.clear_color(red, green, blue, alpha));
    }
    /// `glClearDepth(depth)`.
    fn glClearDepth(depth: f64) {
        with_gl(|gl| gl.clear_depth(depth));
    }
    /// `glClearStencil(s)`.
    fn glClearStencil(s: i32) {
        with_gl(|gl| gl.clear_stencil(s));
    }
    /// `glClear(mask)`.
    fn glClear(mask: u32) {
        with_gl(|gl| gl.clear(mask));
    }
    /// `glViewport(x, y, width, height)`.
    fn glViewport(x: i32, y: i32, width: i32, height: i32) {
        with_gl(|gl| gl.viewport(x, y, width, height));
    }
    /// `glPixelStorei(pname, param)`.
    fn glPixelStorei(pname: u32, param: i32) {
        with_gl(|gl| gl.pixel_storei(pname, param));
    }
    /// `glPixelStoref(pname, param)`: rounded to the nearest integer, as GL says.
    fn glPixelStoref(pname: u32, param: f32) {
        with_gl(|gl| gl.pixel_storei(pname, param.round() as i32));
    }
    /// `glReadPixels(x, y, width, height, format, type, pixels)`: GL_RGBA or GL_RGB of
    /// GL_UNSIGNED_BYTE, rows bottom-up padded to GL_PACK_ALIGNMENT.
    fn glReadPixels(x: i32, y: i32, width: i32, height: i32, format: u32, type_: u32, pixels: *mut c_void) {
        with_gl(|gl| {
            let components = match format {
                RGBA => 4,
                RGB => 3,
                _ => 0,
            };
            let mut alignment = [4];
            gl.get_integerv(PACK_ALIGNMENT, &mut alignment);
            let len = if type_ == UNSIGNED_BYTE {
                read_pixels_len(width, height, components, alignment[0])
            } else {
                0
            };
            if len == 0 {
                return gl.read_pixels(x, y, width, height, format, type_, &mut []);
            }
            if pixels.is_null() {
                return gl.record_error(INVALID_VALUE);
            }
            // SAFETY: GL's contract: `pixels` has room for the block as the pack state
            // lays it out, `len` bytes.
            let out = unsafe { std::slice::from_raw_parts_mut(pixels.cast::<u8>(), len) };
            gl.read_pixels(x, y, width, height, format, type_, out);
        });
    }
    /// `glReadBuffer(mode)`: checked; illume's window has one colour buffer, which both
    /// GL_FRONT and GL_BACK read (after a swap they hold the same frame).
    fn glReadBuffer(mode: u32) {
        with_gl(|gl| {
            if AUX_BUFFERS.contains(&mode) || mode == 0 {
                gl.record_error(INVALID_OPERATION);
            } else if !COLOR_BUFFERS.contains(&mode) {
                gl.record_error(INVALID_ENUM);
            }
        });
    }
    /// `glDrawBuffer(mode)`: checked; every colour buffer is the window's one buffer.
    fn glDrawBuffer(mode: u32) {
        with_gl(|gl| {
            if AUX_BUFFERS.contains(&mode) {
                gl.record_error(INVALID_OPERATION);
            } else if !COLOR_BUFFERS.contains(&mode) {
                gl.record_error(INVALID_ENUM);
            }
        });
    }
    /// `glFinish()`: also shows a single-buffered GLUT window's frame.
    fn glFinish() {
        with_gl(|gl| gl.finish());
        crate::glut::flushed();
    }
    /// `glFlush()`: also shows a single-buffered GLUT window's frame.
    fn glFlush() {
        with_gl(|gl| gl.flush());
        crate::glut::flushed();
    }
    /// `glGetError()`.
    fn glGetError() -> u32 {
        with_gl(|gl| gl.get_error())
    }
    /// `glGetString(name)`: GL_VENDOR, GL_RENDERER, GL_VERSION (`1.1 illume`),
    /// GL_EXTENSIONS (none); null and GL_INVALID_ENUM otherwise.
    fn glGetString(name: u32) -> *const u8 {
        let s = match name {
            VENDOR => VENDOR_STRING,
            RENDERER => RENDERER_STRING,
            VERSION => VERSION_STRING,
            EXTENSIONS => EXTENSIONS_STRING,
            _ => {
                with_gl(|gl| gl.record_error(INVALID_ENUM));
                return std::ptr::null();
            }
        };
        s.as_ptr()
    }
    /// `glGetFloatv(pname, params)`.
    fn glGetFloatv(pname: u32, params: *mut f32) {
        let n = with_gl(|gl| gl.get_count(pname)).unwrap_or(0);
        with_out(params, n, |gl, p| gl.get_floatv(pname, p));
    }
    /// `glGetDoublev(pname, params)`: the float values, widened.
    fn glGetDoublev(pname: u32, params: *mut f64) {
        let n = with_gl(|gl| gl.get_count(pname)).unwrap_or(0);
        with_out(params, n, |gl, p| {
            // A NaN no query answers marks the values the query left alone.
            let untouched = f32::from_bits(0x7FC0_1CE5);
            let mut f = vec![untouched; p.len()];
            gl.get_floatv(pname, &mut f);
            for (d, f) in p.iter_mut().zip(f) {
                if f.to_bits() != untouched.to_bits() {
                    *d = f64::from(f);
                }
            }
        });
    }
    /// `glGetIntegerv(pname, params)`.
    fn glGetIntegerv(pname: u32, params: *mut i32) {
        let n = with_gl(|gl| gl.get_count(pname)).unwrap_or(0);
        with_out(params, n, |gl, p| gl.get_integerv(pname, p));
    }
    /// `glGetBooleanv(pname, params)`.
    fn glGetBooleanv(pname: u32, params: *mut u8) {
        let n = with_gl(|gl| gl.get_count(pname)).unwrap_or(0);
        with_out(params, n, |gl, p| {
            let before: Vec<bool> = p.iter().map(|&d| d != 0).collect();
            let mut b = before.clone();
            gl.get_booleanv(pname, &mut b);
            for ((d, b), was) in p.iter_mut().zip(b).zip(before) {
                if b != was {
                    *d = boolean(b);
                }
            }
        });
    }
    /// `glGetLightfv(light, pname, params)`.
    fn glGetLightfv(light: u32, pname: u32, params: *mut f32) {
        with_out(params, light_param_count(pname), |gl, p| gl.get_lightfv(light, pname, p));
    }
    /// `glGetMaterialfv(face, pname, params)`.
    fn glGetMaterialfv(face: u32, pname: u32, params: *mut f32) {
        with_out(params, material_param_count(pname), |gl, p| gl.get_materialfv(face, pname, p));
    }

    // ---- Matrices --------------------------------------------------------------------
    /// `glMatrixMode(mode)`.
    fn glMatrixMode(mode: u32) {
        with_gl(|gl| gl.matrix_mode(mode));
    }
    /// `glLoadIdentity()`.
    fn glLoadIdentity() {
        with_gl(|gl| gl.load_identity());
    }
    /// `glLoadMatrixf(m)`: 16 values, column-major.
    fn glLoadMatrixf(m: *const f32) {
        with_values(m, 16, |gl, m| gl.load_matrixf(m));
    }
    /// `glLoadMatrixd(m)`.
    fn glLoadMatrixd(m: *const f64) {
        with_values(m, 16, |gl, m| gl.load_matrixd(m));
    }
    /// `glMultMatrixf(m)`.
    fn glMultMatrixf(m: *const f32) {
        with_values(m, 16, |gl, m| gl.mult_matrixf(m));
    }
    /// `glMultMatrixd(m)`.
    fn glMultMatrixd(m: *const f64) {
        with_values(m, 16, |gl, m| gl.mult_matrixd(m));
    }
    /// `glLoadTransposeMatrixf(m)`: 16 values, row-major.
    fn glLoadTransposeMatrixf(m: *const f32) {
        with_values(m, 16, |gl, m| gl.load_matrixf(&transposed(m)));
    }
    /// `glLoadTransposeMatrixd(m)`.
    fn glLoadTransposeMatrixd(m: *const f64) {
        with_values(m, 16, |gl, m| gl.load_matrixd(&transposed(m)));
    }
    /// `glMultTransposeMatrixf(m)`.
    fn glMultTransposeMatrixf(m: *const f32) {
        with_values(m, 16, |gl, m| gl.mult_matrixf(&transposed(m)));
    }
    /// `glMultTransposeMatrixd(m)`.
    fn glMultTransposeMatrixd(m: *const f64) {
        with_values(m, 16, |gl, m| gl.mult_matrixd(&transposed(m)));
    }
    /// `glPushMatrix()`.
    fn glPushMatrix() {
        with_gl(|gl| gl.push_matrix());
    }
    /// `glPopMatrix()`.
    fn glPopMatrix() {
        with_gl(|gl| gl.pop_matrix());
    }
    /// `glTranslatef(x, y, z)`.
    fn glTranslatef(x: f32, y: f32, z: f32) {
        with_gl(|gl| gl.translatef(x, y, z));
    }
    /// `glTranslated(x, y, z)`.
    fn glTranslated(x: f64, y: f64, z: f64) {
        with_gl(|gl| gl.translated(x, y, z));
    }
    /// `glRotatef(angle, x, y, z)`.
    fn glRotatef(angle: f32, x: f32, y: f32, z: f32) {
        with_gl(|gl| gl.rotatef(angle, x, y, z));
    }
    /// `glRotated(angle, x, y, z)`.
    fn glRotated(angle: f64, x: f64, y: f64, z: f64) {
        with_gl(|gl| gl.rotated(angle, x, y, z));
    }
    /// `glScalef(x, y, z)`.
    fn glScalef(x: f32, y: f32, z: f32) {
        with_gl(|gl| gl.scalef(x, y, z));
    }
    /// `glScaled(x, y, z)`.
    fn glScaled(x: f64, y: f64, z: f64) {
        with_gl(|gl| gl.scaled(x, y, z));
    }
    /// `glFrustum(left, right, bottom, top, near, far)`.
    fn glFrustum(left: f64, right: f64, bottom: f64, top: f64, near: f64, far: f64) {
        with_gl(|gl| gl.frustum(left, right, bottom, top, near, far));
    }
    /// `glOrtho(left, right, bottom, top, near, far)`.
    fn glOrtho(left: f64, right: f64, bottom: f64, top: f64, near: f64, far: f64) {
        with_gl(|gl| gl.ortho(left, right, bottom, top, near, far));
    }

    // ---- Geometry --------------------------------------------------------------------
    /// `glBegin(mode)`.
    fn glBegin(mode: u32) {
        with_gl(|gl| gl.begin(mode));
    }
    /// `glEnd()`.
    fn glEnd() {
        with_gl(|gl| gl.end());
    }
    /// `glRectf(x1, y1, x2, y2)`: GL's `glBegin(GL_POLYGON)` of the four corners
    /// counter-clockwise from `(x1, y1)`.
    fn glRectf(x1: f32, y1: f32, x2: f32, y2: f32) {
        with_gl(|gl| rect(gl, x1, y1, x2, y2));
    }
    /// `glRectd(x1, y1, x2, y2)`.
    fn glRectd(x1: f64, y1: f64, x2: f64, y2: f64) {
        with_gl(|gl| rect(gl, x1 as f32, y1 as f32, x2 as f32, y2 as f32));
    }
    /// `glRecti(x1, y1, x2, y2)`.
    fn glRecti(x1: i32, y1: i32, x2: i32, y2: i32) {
        with_gl(|gl| rect(gl, x1 as f32, y1 as f32, x2 as f32, y2 as f32));
    }
    /// `glRects(x1, y1, x2, y2)`.
    fn glRects(x1: i16, y1: i16, x2: i16, y2: i16) {
        with_gl(|gl| rect(gl, f32::from(x1), f32::from(y1), f32::from(x2), f32::from(y2)));
    }
    /// `glEnableClientState(array)`.
    fn glEnableClientState(array: u32) {
        with_current(|c| {
            c.gl.enable_client_state(array);
            c.refresh_enabled();
        });
    }
    /// `glDisableClientState(array)`.
    fn glDisableClientState(array: u32) {
        with_current(|c| {
            c.gl.disable_client_state(array);
            c.refresh_enabled();
        });
    }
    /// `glVertexPointer(size, type, stride, pointer)`: GL_SHORT, GL_INT, GL_FLOAT or
    /// GL_DOUBLE, read when a draw runs.
    fn glVertexPointer(size: i32, type_: u32, stride: i32, pointer: *const c_void) {
        set_pointer(0, size, type_, stride, pointer, &[SHORT, INT, FLOAT, DOUBLE]);
    }
    /// `glNormalPointer(type, stride, pointer)`: GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT or
    /// GL_DOUBLE (integers normalised).
    fn glNormalPointer(type_: u32, stride: i32, pointer: *const c_void) {
        set_pointer(1, 3, type_, stride, pointer, &[BYTE, SHORT, INT, FLOAT, DOUBLE]);
    }
    /// `glColorPointer(size, type, stride, pointer)`: every number type (integers
    /// normalised).
    fn glColorPointer(size: i32, type_: u32, stride: i32, pointer: *const c_void) {
        let types = [BYTE, UNSIGNED_BYTE, SHORT, UNSIGNED_SHORT, INT, UNSIGNED_INT, FLOAT, DOUBLE];
        set_pointer(2, size, type_, stride, pointer, &types);
    }
    /// `glDrawArrays(mode, first, count)`.
    fn glDrawArrays(mode: u32, first: i32, count: i32) {
        with_current(|c| {
            if first >= 0 && count > 0 {
                sync_arrays(c, first as usize + count as usize);
            }
            c.gl.draw_arrays(mode, first, count);
        });
    }
    /// `glDrawElements(mode, count, type, indices)`.
    fn glDrawElements(mode: u32, count: i32, type_: u32, indices: *const c_void) {
        with_current(|c| {
            let mut idx = std::mem::take(&mut c.scratch.indices);
            match read_indices(count, type_, indices, &mut idx) {
                // GL checks the mode first.
                Err(e) => c.gl.record_error(if mode > POLYGON { INVALID_ENUM } else { e }),
                Ok(()) => {
                    let n = idx.iter().max().map_or(0, |&m| m as usize + 1);
                    sync_arrays(c, n);
                    c.gl.draw_elements(mode, count, UNSIGNED_INT, &idx);
                }
            }
            c.scratch.indices = idx;
        });
    }
    /// `glArrayElement(i)`: element `i` of each enabled array, as the current colour,
    /// the current normal, then a vertex.
    fn glArrayElement(i: i32) {
        with_current(|c| {
            if i < 0 {
                return c.gl.record_error(INVALID_VALUE);
            }
            let i = i as usize;
            let get = |slot: usize| -> Option<[f32; 4]> {
                let a = c.arrays[slot].filter(|a| c.enabled[slot] && !a.pointer.is_null())?;
                let mut v = [0.0, 0.0, 0.0, 1.0];
                for (k, out) in v.iter_mut().enumerate().take(a.size as usize) {
                    *out = component(&a, i, k, slot != 0);
                }
                Some(v)
            };
            let (v, n, col) = (get(0), get(1), get(2));
            if let Some([r, g, b, a]) = col {
                c.gl.color4f(r, g, b, a);
            }
            if let Some([x, y, z, _]) = n {
                c.gl.normal3f(x, y, z);
            }
            if let Some([x, y, z, w]) = v {
                c.gl.vertex4f(x, y, z, w);
            }
        });
    }

    // ---- The type variants -------------------------------------------------------
    /// `glVertex2s`: `(x, y, 0, 1)`.
    fn glVertex2s(x: i16, y: i16) {
        with_gl(|gl| gl.vertex4f(x as f32, y as f32, 0.0, 1.0));
    }
    /// `glVertex2sv(v)`: 2 values; null is `GL_INVALID_VALUE`.
    fn glVertex2sv(v: *const i16) {
        with_values(v, 2, |gl, v| gl.vertex4f(v[0] as f32, v[1] as f32, 0.0, 1.0));
    }
    /// `glVertex2i`: `(x, y, 0, 1)`.
    fn glVertex2i(x: i32, y: i32) {
        with_gl(|gl| gl.vertex4f(x as f32, y as f32, 0.0, 1.0));
    }
    /// `glVertex2iv(v)`: 2 values; null is `GL_INVALID_VALUE`.
    fn glVertex2iv(v: *const i32) {
        with_values(v, 2, |gl, v| gl.vertex4f(v[0] as f32, v[1] as f32, 0.0, 1.0));
    }
    /// `glVertex2f`: `(x, y, 0, 1)`.
    fn glVertex2f(x: f32, y: f32) {
        with_gl(|gl| gl.vertex4f(x, y, 0.0, 1.0));
    }
    /// `glVertex2fv(v)`: 2 values; null is `GL_INVALID_VALUE`.
    fn glVertex2fv(v: *const f32) {
        with_values(v, 2, |gl, v| gl.vertex4f(v[0], v[1], 0.0, 1.0));
    }
    /// `glVertex2d`: `(x, y, 0, 1)`.
    fn glVertex2d(x: f64, y: f64) {
        with_gl(|gl| gl.vertex4f(x as f32, y as f32, 0.0, 1.0));
    }
    /// `glVertex2dv(v)`: 2 values; null is `GL_INVALID_VALUE`.
    fn glVertex2dv(v: *const f64) {
        with_values(v, 2, |gl, v| gl.vertex4f(v[0] as f32, v[1] as f32, 0.0, 1.0));
    }
    /// `glVertex3s`: `(x, y, z, 1)`.
    fn glVertex3s(x: i16, y: i16, z: i16) {
        with_gl(|gl| gl.vertex4f(x as f32, y as f32, z as f32, 1.0));
    }
    /// `glVertex3sv(v)`: 3 values; null is `GL_INVALID_VALUE`.
    fn glVertex3sv(v: *const i16) {
        with_values(v, 3, |gl, v| gl.vertex4f(v[0] as f32, v[1] as f32, v[2] as f32, 1.0));
    }
    /// `glVertex3i`: `(x, y, z, 1)`.
    fn glVertex3i(x: i32, y: i32, z: i32) {
        with_gl(|gl| gl.vertex4f(x as f32, y as f32, z as f32, 1.0));
    }
    /// `glVertex3iv(v)`: 3 values; null is `GL_INVALID_VALUE`.
    fn glVertex3iv(v: *const i32) {
        with_values(v, 3, |gl, v| gl.vertex4f(v[0] as f32, v[1] as f32, v[2] as f32, 1.0));
    }
    /// `glVertex3f`: `(x, y, z, 1)`.
    fn glVertex3f(x: f32, y: f32, z: f32) {
        with_gl(|gl| gl.vertex4f(x, y, z, 1.0));
    }
    /// `glVertex3fv(v)`: 3 values; null is `GL_INVALID_VALUE`.
    fn glVertex3fv(v: *const f32) {
        with_values(v, 3, |gl, v| gl.vertex4f(v[0], v[1], v[2], 1.0));
    }
    /// `glVertex3d`: `(x, y, z, 1)`.
    fn glVertex3d(x: f64, y: f64, z: f64) {
        with_gl(|gl| gl.vertex4f(x as f32, y as f32, z as f32, 1.0));
    }
    /// `glVertex3dv(v)`: 3 values; null is `GL_INVALID_VALUE`.
    fn glVertex3dv(v: *const f64) {
        with_values(v, 3, |gl, v| gl.vertex4f(v[0] as f32, v[1] as f32, v[2] as f32, 1.0));
    }
    /// `glVertex4s`: `(x, y, z, w)`.
    fn glVertex4s(x: i16, y: i16, z: i16, w: i16) {
        with_gl(|gl| gl.vertex4f(x as f32, y as f32, z as f32, w as f32));
    }
    /// `glVertex4sv(v)`: 4 values; null is `GL_INVALID_VALUE`.
    fn glVertex4sv(v: *const i16) {
        with_values(v, 4, |gl, v| gl.vertex4f(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32));
    }
    /// `glVertex4i`: `(x, y, z, w)`.
    fn glVertex4i(x: i32, y: i32, z: i32, w: i32) {
        with_gl(|gl| gl.vertex4f(x as f32, y as f32, z as f32, w as f32));
    }
    /// `glVertex4iv(v)`: 4 values; null is `GL_INVALID_VALUE`.
    fn glVertex4iv(v: *const i32) {
        with_values(v, 4, |gl, v| gl.vertex4f(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32));
    }
    /// `glVertex4f`: `(x, y, z, w)`.
    fn glVertex4f(x: f32, y: f32, z: f32, w: f32) {
        with_gl(|gl| gl.vertex4f(x, y, z, w));
    }
    /// `glVertex4fv(v)`: 4 values; null is `GL_INVALID_VALUE`.
    fn glVertex4fv(v: *const f32) {
        with_values(v, 4, |gl, v| gl.vertex4f(v[0], v[1], v[2], v[3]));
    }
    /// `glVertex4d`: `(x, y, z, w)`.
    fn glVertex4d(x: f64, y: f64, z: f64, w: f64) {
        with_gl(|gl| gl.vertex4f(x as f32, y as f32, z as f32, w as f32));
    }
    /// `glVertex4dv(v)`: 4 values; null is `GL_INVALID_VALUE`.
    fn glVertex4dv(v: *const f64) {
        with_values(v, 4, |gl, v| gl.vertex4f(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32));
    }
    /// `glNormal3b`: signed integers map to [-1, 1] as `(2c + 1) / (2^n - 1)`.
    fn glNormal3b(x: i8, y: i8, z: i8) {
        with_gl(|gl| gl.normal3f(byte_to_float(x), byte_to_float(y), byte_to_float(z)));
    }
    /// `glNormal3bv(v)`: 3 values; null is `GL_INVALID_VALUE`.
    fn glNormal3bv(v: *const i8) {
        with_values(v, 3, |gl, v| gl.normal3f(byte_to_float(v[0]), byte_to_float(v[1]), byte_to_float(v[2])));
    }
    /// `glNormal3s`: signed integers map to [-1, 1] as `(2c + 1) / (2^n - 1)`.
    fn glNormal3s(x: i16, y: i16, z: i16) {
        with_gl(|gl| gl.normal3f(short_to_float(x), short_to_float(y), short_to_float(z)));
    }
    /// `glNormal3sv(v)`: 3 values; null is `GL_INVALID_VALUE`.
    fn glNormal3sv(v: *const i16) {
        with_values(v, 3, |gl, v| gl.normal3f(short_to_float(v[0]), short_to_float(v[1]), short_to_float(v[2])));
    }
    /// `glNormal3i`: signed integers map to [-1, 1] as `(2c + 1) / (2^n - 1)`.
    fn glNormal3i(x: i32, y: i32, z: i32) {
        with_gl(|gl| gl.normal3f(int_to_float(x), int_to_float(y), int_to_float(z)));
    }
    /// `glNormal3iv(v)`: 3 values; null is `GL_INVALID_VALUE`.
    fn glNormal3iv(v: *const i32) {
        with_values(v, 3, |gl, v| gl.normal3f(int_to_float(v[0]), int_to_float(v[1]), int_to_float(v[2])));
    }
    /// `glNormal3f`.
    fn glNormal3f(x: f32, y: f32, z: f32) {
        with_gl(|gl| gl.normal3f(x, y, z));
    }
    /// `glNormal3fv(v)`: 3 values; null is `GL_INVALID_VALUE`.
    fn glNormal3fv(v: *const f32) {
        with_values(v, 3, |gl, v| gl.normal3f(v[0], v[1], v[2]));
    }
    /// `glNormal3d`.
    fn glNormal3d(x: f64, y: f64, z: f64) {
        with_gl(|gl| gl.normal3f(x as f32, y as f32, z as f32));
    }
    /// `glNormal3dv(v)`: 3 values; null is `GL_INVALID_VALUE`.
    fn glNormal3dv(v: *const f64) {
        with_values(v, 3, |gl, v| gl.normal3f(v[0] as f32, v[1] as f32, v[2] as f32));
    }
    /// `glColor3b`: alpha 1.
    fn glColor3b(red: i8, green: i8, blue: i8) {
        with_gl(|gl| gl.color4f(byte_to_float(red), byte_to_float(green), byte_to_float(blue), 1.0));
    }
    /// `glColor3bv(v)`: 3 values; null is `GL_INVALID_VALUE`.
    fn glColor3bv(v: *const i8) {
        with_values(v, 3, |gl, v| gl.color4f(byte_to_float(v[0]), byte_to_float(v[1]), byte_to_float(v[2]), 1.0));
    }
    /// `glColor3s`: alpha 1.
    fn glColor3s(red: i16, green: i16, blue: i16) {
        with_gl(|gl| gl.color4f(short_to_float(red), short_to_float(green), short_to_float(blue), 1.0));
    }
    /// `glColor3sv(v)`: 3 values; null is `GL_INVALID_VALUE`.
    fn glColor3sv(v: *const i16) {
        with_values(v, 3, |gl, v| gl.color4f(short_to_float(v[0]), short_to_float(v[1]), short_to_float(v[2]), 1.0));
    }
    /// `glColor3i`: alpha 1.
    fn glColor3i(red: i32, green: i32, blue: i32) {
        with_gl(|gl| gl.color4f(int_to_float(red), int_to_float(green), int_to_float(blue), 1.0));
    }
    /// `glColor3iv(v)`: 3 values; null is `GL_INVALID_VALUE`.
    fn glColor3iv(v: *const i32) {
        with_values(v, 3, |gl, v| gl.color4f(int_to_float(v[0]), int_to_float(v[1]), int_to_float(v[2]), 1.0));
    }
    /// `glColor3f`: alpha 1.
    fn glColor3f(red: f32, green: f32, blue: f32) {
        with_gl(|gl| gl.color4f(red, green, blue, 1.0));
    }
    /// `glColor3fv(v)`: 3 values; null is `GL_INVALID_VALUE`.
    fn glColor3fv(v: *const f32) {
        with_values(v, 3, |gl, v| gl.color4f(v[0], v[1], v[2], 1.0));
    }
    /// `glColor3d`: alpha 1.
    fn glColor3d(red: f64, green: f64, blue: f64) {
        with_gl(|gl| gl.color4f(red as f32, green as f32, blue as f32, 1.0));
    }
    /// `glColor3dv(v)`: 3 values; null is `GL_INVALID_VALUE`.
    fn glColor3dv(v: *const f64) {
        with_values(v, 3, |gl, v| gl.color4f(v[0] as f32, v[1] as f32, v[2] as f32, 1.0));
    }
    /// `glColor3ub`: alpha 1.
    fn glColor3ub(red: u8, green: u8, blue: u8) {
        with_gl(|gl| gl.color4f(ubyte_to_float(red), ubyte_to_float(green), ubyte_to_float(blue), 1.0));
    }
    /// `glColor3ubv(v)`: 3 values; null is `GL_INVALID_VALUE`.
    fn glColor3ubv(v: *const u8) {
        with_values(v, 3, |gl, v| gl.color4f(ubyte_to_float(v[0]), ubyte_to_float(v[1]), ubyte_to_float(v[2]), 1.0));
    }
    /// `glColor3us`: alpha 1.
    fn glColor3us(red: u16, green: u16, blue: u16) {
        with_gl(|gl| gl.color4f(ushort_to_float(red), ushort_to_float(green), ushort_to_float(blue), 1.0));
    }
    /// `glColor3usv(v)`: 3 values; null is `GL_INVALID_VALUE`.
    fn glColor3usv(v: *const u16) {
        with_values(v, 3, |gl, v| gl.color4f(ushort_to_float(v[0]), ushort_to_float(v[1]), ushort_to_float(v[2]), 1.0));
    }
    /// `glColor3ui`: alpha 1.
    fn glColor3ui(red: u32, green: u32, blue: u32) {
        with_gl(|gl| gl.color4f(uint_to_float(red), uint_to_float(green), uint_to_float(blue), 1.0));
    }
    /// `glColor3uiv(v)`: 3 values; null is `GL_INVALID_VALUE`.
    fn glColor3uiv(v: *const u32) {
        with_values(v, 3, |gl, v| gl.color4f(uint_to_float(v[0]), uint_to_float(v[1]), uint_to_float(v[2]), 1.0));
    }
    /// `glColor4b`.
    fn glColor4b(red: i8, green: i8, blue: i8, alpha: i8) {
        with_gl(|gl| gl.color4f(byte_to_float(red), byte_to_float(green), byte_to_float(blue), byte_to_float(alpha)));
    }
    /// `glColor4bv(v)`: 4 values; null is `GL_INVALID_VALUE`.
    fn glColor4bv(v: *const i8) {
        with_values(v, 4, |gl, v| gl.color4f(byte_to_float(v[0]), byte_to_float(v[1]), byte_to_float(v[2]), byte_to_float(v[3])));
    }
    /// `glColor4s`.
    fn glColor4s(red: i16, green: i16, blue: i16, alpha: i16) {
        with_gl(|gl| gl.color4f(short_to_float(red), short_to_float(green), short_to_float(blue), short_to_float(alpha)));
    }
    /// `glColor4sv(v)`: 4 values; null is `GL_INVALID_VALUE`.
    fn glColor4sv(v: *const i16) {
        with_values(v, 4, |gl, v| gl.color4f(short_to_float(v[0]), short_to_float(v[1]), short_to_float(v[2]), short_to_float(v[3])));
    }
    /// `glColor4i`.
    fn glColor4i(red: i32, green: i32, blue: i32, alpha: i32) {
        with_gl(|gl| gl.color4f(int_to_float(red), int_to_float(green), int_to_float(blue), int_to_float(alpha)));
    }
    /// `glColor4iv(v)`: 4 values; null is `GL_INVALID_VALUE`.
    fn glColor4iv(v: *const i32) {
        with_values(v, 4, |gl, v| gl.color4f(int_to_float(v[0]), int_to_float(v[1]), int_to_float(v[2]), int_to_float(v[3])));
    }
    /// `glColor4f`.
    fn glColor4f(red: f32, green: f32, blue: f32, alpha: f32) {
        with_gl(|gl| gl.color4f(red, green, blue, alpha));
    }
    /// `glColor4fv(v)`: 4 values; null is `GL_INVALID_VALUE`.
    fn glColor4fv(v: *const f32) {
        with_values(v, 4, |gl, v| gl.color4f(v[0], v[1], v[2], v[3]));
    }
    /// `glColor4d`.
    fn glColor4d(red: f64, green: f64, blue: f64, alpha: f64) {
        with_gl(|gl| gl.color4f(red as f32, green as f32, blue as f32, alpha as f32));
    }
    /// `glColor4dv(v)`: 4 values; null is `GL_INVALID_VALUE`.
    fn glColor4dv(v: *const f64) {
        with_values(v, 4, |gl, v| gl.color4f(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32));
    }
    /// `glColor4ub`.
    fn glColor4ub(red: u8, green: u8, blue: u8, alpha: u8) {
        with_gl(|gl| gl.color4f(ubyte_to_float(red), ubyte_to_float(green), ubyte_to_float(blue), ubyte_to_float(alpha)));
    }
    /// `glColor4ubv(v)`: 4 values; null is `GL_INVALID_VALUE`.
    fn glColor4ubv(v: *const u8) {
        with_values(v, 4, |gl, v| gl.color4f(ubyte_to_float(v[0]), ubyte_to_float(v[1]), ubyte_to_float(v[2]), ubyte_to_float(v[3])));
    }
    /// `glColor4us`.
    fn glColor4us(red: u16, green: u16, blue: u16, alpha: u16) {
        with_gl(|gl| gl.color4f(ushort_to_float(red), ushort_to_float(green), ushort_to_float(blue), ushort_to_float(alpha)));
    }
    /// `glColor4usv(v)`: 4 values; null is `GL_INVALID_VALUE`.
    fn glColor4usv(v: *const u16) {
        with_values(v, 4, |gl, v| gl.color4f(ushort_to_float(v[0]), ushort_to_float(v[1]), ushort_to_float(v[2]), ushort_to_float(v[3])));
    }
    /// `glColor4ui`.
    fn glColor4ui(red: u32, green: u32, blue: u32, alpha: u32) {
        with_gl(|gl| gl.color4f(uint_to_float(red), uint_to_float(green), uint_to_float(blue), uint_to_float(alpha)));
    }
    /// `glColor4uiv(v)`: 4 values; null is `GL_INVALID_VALUE`.
    fn glColor4uiv(v: *const u32) {
        with_values(v, 4, |gl, v| gl.color4f(uint_to_float(v[0]), uint_to_float(v[1]), uint_to_float(v[2]), uint_to_float(v[3])));
    }

}
