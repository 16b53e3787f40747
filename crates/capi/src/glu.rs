//! GLU: `gluLookAt`, `gluPerspective`, `gluOrtho2D` (illume-gl's GLU formulas), the
//! quadrics ([`illume_gl::quadric`]: GLU 9.0's tessellation) and `gluErrorString`.
//!
//! A `GLUquadric*` is a boxed [`Quadric`]; GLU's error callback is not kept
//! (`gluQuadricCallback` is only named), so invalid quadric arguments are ignored as
//! GLU ignores them without a callback.

use std::ffi::c_void;

use illume_gl::quadric::{
    self, GLU_FILL, GLU_FLAT, GLU_INSIDE, GLU_LINE, GLU_NONE, GLU_OUTSIDE, GLU_POINT,
    GLU_SILHOUETTE, GLU_SMOOTH, Quadric,
};
use illume_gl::*;

use crate::state::with_gl;

/// The quadric behind a `GLUquadric*`, or `None` for null.
fn quadric<'a>(q: *mut c_void) -> Option<&'a mut Quadric> {
    // SAFETY: a non-null `GLUquadric*` is one `gluNewQuadric` returned (a boxed
    // `Quadric`) and not yet passed to `gluDeleteQuadric`: GLU's contract.
    unsafe { q.cast::<Quadric>().as_mut() }
}

/// GLU's error strings: `GLU_INVALID_ENUM` and friends, then GL's errors.
fn error_string(code: u32) -> &'static [u8] {
    match code {
        NO_ERROR => b"no error\0",
        INVALID_ENUM => b"invalid enumerant\0",
        INVALID_VALUE => b"invalid value\0",
        INVALID_OPERATION => b"invalid operation\0",
        STACK_OVERFLOW => b"stack overflow\0",
        STACK_UNDERFLOW => b"stack underflow\0",
        OUT_OF_MEMORY => b"out of memory\0",
        100_900 => b"invalid enumerant\0",
        100_901 => b"invalid value\0",
        100_902 => b"out of memory\0",
        100_903 => b"incompatible gl version\0",
        100_904 => b"invalid operation\0",
        _ => b"\0",
    }
}

exports! { IMPLEMENTED;
    /// `gluLookAt(eye, center, up)`.
    fn gluLookAt(eye_x: f64, eye_y: f64, eye_z: f64, center_x: f64, center_y: f64, center_z: f64, up_x: f64, up_y: f64, up_z: f64) {
        with_gl(|gl| gl.glu_look_at(eye_x, eye_y, eye_z, center_x, center_y, center_z, up_x, up_y, up_z));
    }
    /// `gluPerspective(fovy, aspect, near, far)`.
    fn gluPerspective(fovy: f64, aspect: f64, near: f64, far: f64) {
        with_gl(|gl| gl.glu_perspective(fovy, aspect, near, far));
    }
    /// `gluOrtho2D(left, right, bottom, top)`.
    fn gluOrtho2D(left: f64, right: f64, bottom: f64, top: f64) {
        with_gl(|gl| gl.glu_ortho_2d(left, right, bottom, top));
    }
    /// `gluErrorString(error)`: GLU's English strings for GL's and GLU's errors; an
    /// empty string for other codes (GLU answers null there).
    fn gluErrorString(error: u32) -> *const u8 {
        error_string(error).as_ptr()
    }
    /// `gluNewQuadric()`: smooth normals, outside, filled, no texture coordinates.
    fn gluNewQuadric() -> *mut c_void {
        Box::into_raw(Box::new(Quadric::default())).cast()
    }
    /// `gluDeleteQuadric(quadric)`: null does nothing.
    fn gluDeleteQuadric(q: *mut c_void) {
        if !q.is_null() {
            // SAFETY: `q` came from `gluNewQuadric`'s `Box::into_raw` and is deleted once
            // (GLU's contract).
            drop(unsafe { Box::from_raw(q.cast::<Quadric>()) });
        }
    }
    /// `gluQuadricNormals(quadric, normals)`: GLU_SMOOTH, GLU_FLAT or GLU_NONE.
    fn gluQuadricNormals(q: *mut c_void, normals: u32) {
        if let Some(q) = quadric(q).filter(|_| [GLU_SMOOTH, GLU_FLAT, GLU_NONE].contains(&normals)) {
            q.normals = normals;
        }
    }
    /// `gluQuadricOrientation(quadric, orientation)`: GLU_OUTSIDE or GLU_INSIDE.
    fn gluQuadricOrientation(q: *mut c_void, orientation: u32) {
        if let Some(q) = quadric(q).filter(|_| [GLU_OUTSIDE, GLU_INSIDE].contains(&orientation)) {
            q.orientation = orientation;
        }
    }
    /// `gluQuadricDrawStyle(quadric, style)`: GLU_FILL, GLU_LINE, GLU_SILHOUETTE or
    /// GLU_POINT.
    fn gluQuadricDrawStyle(q: *mut c_void, style: u32) {
        if let Some(q) = quadric(q).filter(|_| [GLU_POINT, GLU_LINE, GLU_FILL, GLU_SILHOUETTE].contains(&style)) {
            q.draw_style = style;
        }
    }
    /// `gluQuadricTexture(quadric, texture)`: kept (see [`Quadric::texture`]).
    fn gluQuadricTexture(q: *mut c_void, texture: u8) {
        if let Some(q) = quadric(q) {
            q.texture = texture != 0;
        }
    }
    /// `gluSphere(quadric, radius, slices, stacks)`.
    fn gluSphere(q: *mut c_void, radius: f64, slices: i32, stacks: i32) {
        if let Some(q) = quadric(q) {
            let q = *q;
            with_gl(|gl| quadric::sphere(gl, &q, radius, slices, stacks));
        }
    }
    /// `gluCylinder(quadric, base, top, height, slices, stacks)`.
    fn gluCylinder(q: *mut c_void, base: f64, top: f64, height: f64, slices: i32, stacks: i32) {
        if let Some(q) = quadric(q) {
            let q = *q;
            with_gl(|gl| quadric::cylinder(gl, &q, base, top, height, slices, stacks));
        }
    }
    /// `gluDisk(quadric, inner, outer, slices, loops)`.
    fn gluDisk(q: *mut c_void, inner: f64, outer: f64, slices: i32, loops: i32) {
        if let Some(q) = quadric(q) {
            let q = *q;
            with_gl(|gl| quadric::disk(gl, &q, inner, outer, slices, loops));
        }
    }
    /// `gluPartialDisk(quadric, inner, outer, slices, loops, start, sweep)`.
    fn gluPartialDisk(q: *mut c_void, inner: f64, outer: f64, slices: i32, loops: i32, start: f64, sweep: f64) {
        if let Some(q) = quadric(q) {
            let q = *q;
            with_gl(|gl| quadric::partial_disk(gl, &q, inner, outer, slices, loops, start, sweep));
        }
    }
}
