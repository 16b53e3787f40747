//! The matrices of a fixed-function program, computed the way GLU and Mesa compute them.
//!
//! GL post-multiplies: every call `M = M * T`, so the first transform listed is the
//! outermost. glam's `Mat4` is column-major like `glLoadMatrixf`. We reproduce the
//! precision of the real calls: `gluLookAt` works in `float` (SGI GLU 9.0),
//! `gluPerspective` in `double` then `glMultMatrixd` (rounded to `float` by Mesa),
//! `glOrtho`/`glFrustum`/`glRotatef` in `float` (Mesa's `m_matrix.c`).

use illume_math::{Mat4, Vec3, Vec4};
use illume_scene::{Projection, Transform};

/// `gluLookAt(eye, center, up)`: `M = [s; u; -f] * T(-eye)` with `f = normalize(center - eye)`,
/// `s = normalize(f x up)`, `u = s x f`.
///
/// Degenerate input (eye == center, up parallel to the view) gives NaN entries, like GLU;
/// the scene crate refuses such cameras.
pub fn look_at(eye: Vec3, center: Vec3, up: Vec3) -> Mat4 {
    // GLU's normalize: float products, double sqrt and division, rounded back to float.
    fn glu_normalize(v: Vec3) -> Vec3 {
        let r = f64::from(v.x * v.x + v.y * v.y + v.z * v.z).sqrt();
        if r == 0.0 {
            return v;
        }
        Vec3::new(
            (f64::from(v.x) / r) as f32,
            (f64::from(v.y) / r) as f32,
            (f64::from(v.z) / r) as f32,
        )
    }
    let forward = glu_normalize(center - eye);
    let side = glu_normalize(forward.cross(up));
    let up = side.cross(forward);
    let m = Mat4::from_cols(
        Vec4::new(side.x, up.x, -forward.x, 0.0),
        Vec4::new(side.y, up.y, -forward.y, 0.0),
        Vec4::new(side.z, up.z, -forward.z, 0.0),
        Vec4::W,
    );
    m * translate(-eye)
}

/// `gluPerspective(fovy, aspect, near, far)`: `cot = 1 / tan(fovy / 2)`,
/// diag `(cot / aspect, cot, -(f + n) / (f - n))`, `m[3][2] = -2 f n / (f - n)`, `m[2][3] = -1`,
/// computed in f64 like GLU, then rounded to f32 like Mesa's `glMultMatrixd`.
pub fn perspective(fovy: f64, aspect: f64, near: f64, far: f64) -> Mat4 {
    let radians = fovy / 2.0 * std::f64::consts::PI / 180.0;
    let delta_z = far - near;
    let sine = radians.sin();
    if delta_z == 0.0 || sine == 0.0 || aspect == 0.0 {
        return Mat4::IDENTITY; // GLU returns without touching the matrix.
    }
    let cotangent = radians.cos() / sine;
    Mat4::from_cols(
        Vec4::new((cotangent / aspect) as f32, 0.0, 0.0, 0.0),
        Vec4::new(0.0, cotangent as f32, 0.0, 0.0),
        Vec4::new(0.0, 0.0, (-(far + near) / delta_z) as f32, -1.0),
        Vec4::new(0.0, 0.0, (-2.0 * near * far / delta_z) as f32, 0.0),
    )
}

/// `glFrustum(l, r, b, t, n, f)`: `x = 2n/(r-l)`, `y = 2n/(t-b)`, `a = (r+l)/(r-l)`,
/// `b = (t+b)/(t-b)`, `c = -(f+n)/(f-n)`, `d = -2fn/(f-n)`, in f32 like Mesa.
pub fn frustum(left: f32, right: f32, bottom: f32, top: f32, near: f32, far: f32) -> Mat4 {
    let x = (2.0 * near) / (right - left);
    let y = (2.0 * near) / (top - bottom);
    let a = (right + left) / (right - left);
    let b = (top + bottom) / (top - bottom);
    let c = -(far + near) / (far - near);
    let d = -(2.0 * far * near) / (far - near);
    Mat4::from_cols(
        Vec4::new(x, 0.0, 0.0, 0.0),
        Vec4::new(0.0, y, 0.0, 0.0),
        Vec4::new(a, b, c, -1.0),
        Vec4::new(0.0, 0.0, d, 0.0),
    )
}

/// `glOrtho(l, r, b, t, n, f)`: diag `(2/(r-l), 2/(t-b), -2/(f-n))`, translation
/// `(-(r+l)/(r-l), -(t+b)/(t-b), -(f+n)/(f-n))`, in f32 like Mesa.
pub fn ortho(left: f32, right: f32, bottom: f32, top: f32, near: f32, far: f32) -> Mat4 {
    Mat4::from_cols(
        Vec4::new(2.0 / (right - left), 0.0, 0.0, 0.0),
        Vec4::new(0.0, 2.0 / (top - bottom), 0.0, 0.0),
        Vec4::new(0.0, 0.0, -2.0 / (far - near), 0.0),
        Vec4::new(
            -(right + left) / (right - left),
            -(top + bottom) / (top - bottom),
            -(far + near) / (far - near),
            1.0,
        ),
    )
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

/// `glRotatef(angle, x, y, z)` as Mesa's `_math_matrix_rotate` builds it (f32): the
/// axis-aligned cases exactly (`c` and `+-s` in place), otherwise
/// `R = (1 - c) a a^T + c I + s [a]x` with `a` the normalised axis; an axis shorter
/// than 1e-4 leaves the matrix unchanged, as Mesa does.
pub fn rotate(angle_degrees: f32, axis: Vec3) -> Mat4 {
    let rad = (f64::from(angle_degrees) * std::f64::consts::PI / 180.0) as f32;
    let (s, c) = (rad.sin(), rad.cos());
    let Vec3 { x, y, z } = axis;
    let mut m = [[0.0f32; 4]; 4]; // m[row][col]
    m[3][3] = 1.0;
    if x == 0.0 && y == 0.0 && z != 0.0 {
        let s = if z < 0.0 { -s } else { s };
        m[0][0] = c;
        m[1][1] = c;
        m[0][1] = -s;
        m[1][0] = s;
        m[2][2] = 1.0;
    } else if x == 0.0 && z == 0.0 && y != 0.0 {
        let s = if y < 0.0 { -s } else { s };
        m[0][0] = c;
        m[2][2] = c;
        m[0][2] = s;
        m[2][0] = -s;
        m[1][1] = 1.0;
    } else if y == 0.0 && z == 0.0 && x != 0.0 {
        let s = if x < 0.0 { -s } else { s };
        m[1][1] = c;
        m[2][2] = c;
        m[1][2] = -s;
        m[2][1] = s;
        m[0][0] = 1.0;
    } else {
        let mag = (x * x + y * y + z * z).sqrt();
        if mag <= 1.0e-4 || !mag.is_finite() {
            return Mat4::IDENTITY;
        }
        let (x, y, z) = (x / mag, y / mag, z / mag);
        let (xx, yy, zz) = (x * x, y * y, z * z);
        let (xy, yz, zx) = (x * y, y * z, z * x);
        let (xs, ys, zs) = (x * s, y * s, z * s);
        let one_c = 1.0 - c;
        m[0][0] = (one_c * xx) + c;
        m[0][1] = (one_c * xy) - zs;
        m[0][2] = (one_c * zx) + ys;
        m[1][0] = (one_c * xy) + zs;
        m[1][1] = (one_c * yy) + c;
        m[1][2] = (one_c * yz) - xs;
        m[2][0] = (one_c * zx) - ys;
        m[2][1] = (one_c * yz) + xs;
        m[2][2] = (one_c * zz) + c;
    }
    Mat4::from_cols_array_2d(&m).transpose()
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
