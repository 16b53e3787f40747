//! The matrices of a fixed-function program, computed the way GLU and Mesa compute them.
//!
//! GL post-multiplies: every call `M = M * T`, so the first transform listed is the
//! outermost. glam's `Mat4` is column-major like `glLoadMatrixf`. We reproduce the
//! precision of the real calls: `gluLookAt` works in `float` (SGI GLU 9.0),
//! `gluPerspective` in `double` then `glMultMatrixd` (rounded to `float` by Mesa),
//! `glOrtho`/`glFrustum`/`glRotatef` in `float` (Mesa's `m_matrix.c`).

use illume_math::{Mat4, Vec3};
use illume_scene::{Projection, Transform};

pub use illume_gl::matrix::{frustum, ortho, rotate};

/// `gluLookAt(eye, center, up)`: GLU's rotation in `float`
/// ([`illume_gl::glu::look_at_rotation`]) times `T(-eye)`.
///
/// Degenerate input (eye == center, up parallel to the view) gives zero rows, like GLU;
/// the scene crate refuses such cameras.
pub fn look_at(eye: Vec3, center: Vec3, up: Vec3) -> Mat4 {
    let d = |v: Vec3| v.as_dvec3().to_array();
    let r = illume_gl::glu::look_at_rotation(d(eye), d(center), d(up));
    Mat4::from_cols_array(&r) * translate(-eye)
}

/// `gluPerspective(fovy, aspect, near, far)`: GLU's matrix in f64
/// ([`illume_gl::glu::perspective_matrix`]), rounded to f32 like Mesa's `glMultMatrixd`;
/// the identity where GLU leaves the matrix alone.
pub fn perspective(fovy: f64, aspect: f64, near: f64, far: f64) -> Mat4 {
    match illume_gl::glu::perspective_matrix(fovy, aspect, near, far) {
        Some(m) => Mat4::from_cols_array(&m.map(|v| v as f32)),
        None => Mat4::IDENTITY,
    }
}

/// The projection of `[camera]` for a `width x height` frame (aspect = width / height).
pub fn projection(p: &Projection, width: u32, height: u32) -> Mat4 {
    match *p {
        Projection::Perspective { fovy, near, far } => perspective(
            f64::from(fovy),
            f64::from(width) / f64::from(height),
            f64::from(near),
            f64::from(far),
        ),
        Projection::Ortho {
            left,
            right,
            bottom,
            top,
            near,
            far,
        } => ortho(left, right, bottom, top, near, far),
        Projection::Frustum {
            left,
            right,
            bottom,
            top,
            near,
            far,
        } => frustum(left, right, bottom, top, near, far),
    }
}

/// `glTranslatef(t)`.
pub fn translate(t: Vec3) -> Mat4 {
    Mat4::from_translation(t)
}

/// `glScalef(s)`.
pub fn scale(s: Vec3) -> Mat4 {
    Mat4::from_scale(s)
}

/// The matrix of one transform step.
pub fn step(t: &Transform) -> Mat4 {
    match *t {
        Transform::Translate(v) => translate(v),
        Transform::Rotate { angle, axis } => rotate(angle, axis),
        Transform::Scale(s) => scale(s),
    }
}

/// `T1 * T2 * ... * Tn`: the steps applied like consecutive GL calls (first listed outermost).
pub fn object_matrix(steps: &[Transform]) -> Mat4 {
    steps.iter().fold(Mat4::IDENTITY, |m, t| m * step(t))
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use illume_math::Vec4;

    #[test]
    fn look_at_maps_eye_to_origin_and_center_down_minus_z() {
        let m = look_at(Vec3::new(5.0, 3.0, 2.0), Vec3::ZERO, Vec3::Y);
        assert_relative_eq!(
            m.transform_point3(Vec3::new(5.0, 3.0, 2.0)),
            Vec3::ZERO,
            epsilon = 1e-6
        );
        let c = m.transform_point3(Vec3::ZERO);
        let d = 38f32.sqrt();
        assert_relative_eq!(c, Vec3::new(0.0, 0.0, -d), epsilon = 1e-5);
    }

    #[test]
    fn perspective_matches_the_glu_formula() {
        let m = perspective(90.0, 2.0, 1.0, 3.0);
        assert_relative_eq!(m.x_axis.x, 0.5, epsilon = 1e-7);
        assert_relative_eq!(m.y_axis.y, 1.0, epsilon = 1e-7);
        assert_relative_eq!(m.z_axis.z, -2.0, epsilon = 1e-7);
        assert_relative_eq!(m.w_axis.z, -3.0, epsilon = 1e-7);
        assert_eq!(m.z_axis.w, -1.0);
    }

    #[test]
    fn rotations_about_axes_agree_with_glam_and_the_general_case() {
        for axis in [
            Vec3::X,
            Vec3::Y,
            Vec3::Z,
            -Vec3::Y,
            Vec3::new(1.0, 1.0, 0.0),
        ] {
            let ours = rotate(30.0, axis);
            let glam = Mat4::from_axis_angle(axis.normalize(), 30f32.to_radians());
            assert_relative_eq!(ours, glam, epsilon = 1e-6);
        }
        assert_eq!(rotate(30.0, Vec3::splat(1e-6)), Mat4::IDENTITY);
    }

    #[test]
    fn frustum_and_ortho_map_their_corners_to_the_unit_cube() {
        let f = frustum(-1.0, 1.0, -0.5, 0.5, 1.0, 10.0);
        let p = f * Vec4::new(1.0, 0.5, -1.0, 1.0);
        assert_relative_eq!(
            p.truncate() / p.w,
            Vec3::new(1.0, 1.0, -1.0),
            epsilon = 1e-6
        );
        let o = ortho(-2.0, 2.0, -1.0, 1.0, 0.5, 5.0);
        assert_relative_eq!(
            o.transform_point3(Vec3::new(-2.0, 1.0, -5.0)),
            Vec3::new(-1.0, 1.0, 1.0),
            epsilon = 1e-6
        );
    }

    #[test]
    fn object_matrix_applies_the_first_step_outermost() {
        let m = object_matrix(&[
            Transform::Translate(Vec3::X),
            Transform::Scale(Vec3::splat(2.0)),
        ]);
        assert_relative_eq!(m.transform_point3(Vec3::Y), Vec3::new(1.0, 2.0, 0.0));
    }
}
