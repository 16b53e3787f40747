//! GLU's matrices, computed as SGI GLU 9.0 (Debian's `libGLU.so.1`) computes them.

/// The rotation of `gluLookAt`, column-major, as GLU's source computes it in `float`:
/// `f = normalize(center - eye)`, `s = normalize(f x up)`, `u = s x f`, rows
/// `(s, u, -f)`. GLU then calls `glMultMatrixf` of it and `glTranslated(-eye)`.
///
/// GLU's `normalize` takes `float r = sqrt(x.x)` (the sum in `float`, the root in
/// `double`, stored in `float`), divides in `float` and leaves a zero vector alone (equal
/// to the real `libGLU.so.1` in 500 of 500 random cameras, `crates/mesa/tests`), so
/// `eye == center` or `up` parallel to the view gives zero rows, as in GLU.
///
/// ```
/// let m = illume_gl::glu::look_at_rotation([0.0, 0.0, 5.0], [0.0; 3], [0.0, 1.0, 0.0]);
/// assert_eq!(m, [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0]);
/// ```
#[must_use]
pub fn look_at_rotation(eye: [f64; 3], center: [f64; 3], up: [f64; 3]) -> [f32; 16] {
    fn normalize(v: &mut [f32; 3]) {
        let r = f64::from(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt() as f32;
        if r != 0.0 {
            for c in v.iter_mut() {
                *c /= r;
            }
        }
    }
    fn cross(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    }
    let mut f = [
        (center[0] - eye[0]) as f32,
        (center[1] - eye[1]) as f32,
        (center[2] - eye[2]) as f32,
    ];
    let up = [up[0] as f32, up[1] as f32, up[2] as f32];
    normalize(&mut f);
    let mut s = cross(f, up);
    normalize(&mut s);
    let u = cross(s, f);
    [
        s[0], u[0], -f[0], 0.0, s[1], u[1], -f[1], 0.0, s[2], u[2], -f[2], 0.0, 0.0, 0.0, 0.0, 1.0,
    ]
}

/// `gluPerspective`'s matrix, column-major, in `double` as GLU computes it: with
/// `a = fovy / 2` in radians and `cot = cos(a) / sin(a)`, the diagonal
/// `(cot / aspect, cot, -(far + near) / (far - near), 0)`, `m[11] = -1` and
/// `m[14] = -2 far near / (far - near)`.
///
/// `None` where GLU returns without touching the matrix: `far == near`, `sin(a) == 0` or
/// `aspect == 0`.
#[must_use]
pub fn perspective_matrix(fovy: f64, aspect: f64, near: f64, far: f64) -> Option<[f64; 16]> {
    let radians = fovy / 2.0 * std::f64::consts::PI / 180.0;
    let dz = far - near;
    let sine = radians.sin();
    if dz == 0.0 || sine == 0.0 || aspect == 0.0 {
        return None;
    }
    let cot = radians.cos() / sine;
    let mut m = [0.0; 16];
    m[0] = cot / aspect;
    m[5] = cot;
    m[10] = -(far + near) / dz;
    m[11] = -1.0;
    m[14] = -2.0 * near * far / dz;
    Some(m)
}
