//! The matrices of GL's matrix calls, computed with Mesa's formulas and precision
//! (`src/mesa/math/m_matrix.c`): `glRotatef`, `glFrustum` and `glOrtho` in `float`.
//!
//! GL post-multiplies: every call does `C = C * M`. glam's `Mat4` is column-major like
//! `glLoadMatrixf`.

use illume_math::{Mat4, Vec3, Vec4};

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
