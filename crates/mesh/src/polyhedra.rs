//! freeglut 3's polyhedra: `glutSolidTetrahedron`, `glutSolidOctahedron`,
//! `glutSolidDodecahedron`, `glutSolidIcosahedron`, `glutSolidRhombicDodecahedron` and
//! `glutSolidSierpinskiSponge`, as the arrays freeglut hands to GL.
//!
//! 1. **Flat faces.** Every face owns its own copy of its corners, all with the face's
//!    normal; a mesh's vertices run face by face, `k` per face for a `k`-gon, in the
//!    face's order (counter-clockwise seen from outside), and the faces run in freeglut's
//!    order. That is the vertex array freeglut draws, and the one its wire shapes loop
//!    over (`glDrawArrays(GL_LINE_LOOP, k f, k)` per face; [`FaceSize`]).
//! 2. **freeglut's triangles.** A triangle face is one triangle `(0, 1, 2)` (freeglut
//!    draws those solids with `glDrawArrays(GL_TRIANGLES)`); a quad is `(0, 1, 2)`,
//!    `(0, 2, 3)` and a pentagon `(0, 1, 2)`, `(0, 2, 4)`, `(4, 2, 3)` of its corners
//!    (freeglut's decomposition, drawn with `glDrawElements(GL_TRIANGLES)`).
//! 3. **Derived, then rounded once.** Coordinates come from the geometry (the golden
//!    ratio, `sqrt 2`, `sqrt 5`, the symmetry that maps one face onto the next),
//!    computed in `f64` and rounded to `f32`, which gives the `f32` values of freeglut's
//!    decimal tables; symmetries are sign changes and coordinate swaps, exact in any
//!    precision (a negative zero they make is written `+0`, as freeglut's tables have it).
//! 4. **freeglut's normals, quirks kept.** They are what freeglut's tables hold: unit
//!    face normals for the tetrahedron, octahedron and dodecahedron; for the icosahedron
//!    the cross product `(b - a) x (c - a)` of each face's corners, **not normalised**
//!    (length `0.9575`); for the rhombic dodecahedron unit normals on the 4 faces round
//!    the equator and normals of length `sqrt(1/2)` on the 8 faces that touch the poles.
//!    Without `GL_NORMALIZE` lighting sees those lengths, in freeglut as here.

use crate::Mesh;
use illume_math::Vec3;

/// Most vertices a shape may have (indices are `u32`); larger requests give an empty mesh.
const MAX_VERTICES: u64 = 1 << 31;

/// How many corners each face of a polyhedron has: its vertices come `k` per face.
///
/// ```
/// use illume_mesh::FaceSize;
/// assert_eq!(FaceSize::of_dodecahedron().corners(), 5);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FaceSize(u32);

impl FaceSize {
    /// 3: the tetrahedron, octahedron, icosahedron and Sierpinski sponge.
    pub const fn of_triangles() -> Self {
        Self(3)
    }
    /// 4: the rhombic dodecahedron (and the cube).
    pub const fn of_rhombic_dodecahedron() -> Self {
        Self(4)
    }
    /// 5: the dodecahedron.
    pub const fn of_dodecahedron() -> Self {
        Self(5)
    }
    /// The number of corners `k`.
    pub const fn corners(self) -> u32 {
        self.0
    }
}

/// `x` rounded to `f32`, a negative zero as `+0`.
fn f(x: f64) -> f32 {
    (x + 0.0) as f32
}

/// A point of `f64` coordinates rounded to `f32`.
fn v(x: f64, y: f64, z: f64) -> Vec3 {
    Vec3::new(f(x), f(y), f(z))
}

/// One face in `f64`: its corners in order and its normal.
type Face = (Vec<[f64; 3]>, [f64; 3]);

/// Applies `map` to every corner and to the normal of `face`.
fn mapped(face: &Face, map: impl Fn([f64; 3]) -> [f64; 3]) -> Face {
    (face.0.iter().map(|&p| map(p)).collect(), map(face.1))
}

/// The mesh of principle 1 and 2 from `faces` (all with the same number of corners).
fn flat_mesh(faces: &[Face]) -> Mesh {
    let mut m = Mesh::default();
    for (corners, n) in faces {
        let b = m.positions.len() as u32;
        for &[x, y, z] in corners {
            m.positions.push(v(x, y, z));
            m.normals.push(v(n[0], n[1], n[2]));
        }
        match corners.len() {
            3 => m.triangles.push([b, b + 1, b + 2]),
            4 => m
                .triangles
                .extend_from_slice(&[[b, b + 1, b + 2], [b, b + 2, b + 3]]),
            _ => m.triangles.extend_from_slice(&[
                [b, b + 1, b + 2],
                [b, b + 2, b + 4],
                [b + 4, b + 2, b + 3],
            ]),
        }
    }
    m
}

/// The tetrahedron's corners (unit distance from the centre, in `f64`): `r0 = (1, 0, 0)`,
/// `r1 = (-1/3, 2 sqrt 2 / 3, 0)`, `r2 = (-1/3, -sqrt 2 / 3, sqrt 6 / 3)`,
/// `r3 = (-1/3, -sqrt 2 / 3, -sqrt 6 / 3)`.
fn tetrahedron_corners() -> [[f64; 3]; 4] {
    let third = 1.0 / 3.0;
    let s2 = 2f64.sqrt() / 3.0;
    let s6 = 6f64.sqrt() / 3.0;
    [
        [1.0, 0.0, 0.0],
        [-third, 2.0 * s2, 0.0],
        [-third, -s2, s6],
        [-third, -s2, -s6],
    ]
}

/// The faces of the tetrahedron of [`tetrahedron_corners`], as freeglut orders them:
/// face `i` is the one opposite corner `i`, its normal `-r_i`, its corners the other
/// three from the lowest-numbered one, counter-clockwise seen from outside
/// (`(1, 3, 2)`, `(0, 2, 3)`, `(0, 3, 1)`, `(0, 1, 2)`).
fn tetrahedron_faces() -> Vec<Face> {
    let r = tetrahedron_corners();
    (0..4)
        .map(|i| {
            let mut others: Vec<usize> = (0..4).filter(|&k| k != i).collect();
            let [a, b, c] = [r[others[0]], r[others[1]], r[others[2]]];
            let n = cross(sub(b, a), sub(c, a));
            if dot(n, r[i]) > 0.0 {
                others.swap(1, 2); // the face is seen clockwise from outside: turn it
            }
            let normal = r[i].map(|x| -x);
            (others.iter().map(|&k| r[k]).collect(), normal)
        })
        .collect()
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// `glutSolidTetrahedron()` of freeglut 3: the regular tetrahedron with its corners
/// on the unit sphere.
///
/// Corners `r0 = (1, 0, 0)`, `r1 = (-1/3, 2 sqrt 2 / 3, 0)`,
/// `r2 = (-1/3, -sqrt 2 / 3, sqrt 6 / 3)`, `r3 = (-1/3, -sqrt 2 / 3, -sqrt 6 / 3)`
/// (edge `2 sqrt 6 / 3`); face `i` is the one opposite `r_i`, with the unit normal
/// `-r_i`, its corners the other three from the lowest-numbered, counter-clockwise seen
/// from outside. 12 vertices, 4 triangles (module docs: principles 1-3).
///
/// ```
/// let t = illume_mesh::tetrahedron();
/// assert_eq!((t.positions.len(), t.triangles.len()), (12, 4));
/// assert_eq!(t.normals[0], illume_math::Vec3::NEG_X);
/// ```
#[doc(alias = "glutSolidTetrahedron")]
pub fn tetrahedron() -> Mesh {
    flat_mesh(&tetrahedron_faces())
}

/// `glutSolidOctahedron()` of freeglut 3: the regular octahedron with corners
/// `(+-1, 0, 0)`, `(0, +-1, 0)`, `(0, 0, +-1)`.
///
/// One face per octant `(sx, sy, sz)`, in the order `x` sign, then `y`, then `z`, plus
/// before minus (`(+,+,+)`, `(+,+,-)`, `(+,-,+)`, ..., `(-,-,-)`); its unit normal
/// `(sx, sy, sz) / sqrt 3`, its corners the one on the x axis first, then the y and z
/// ones in the order that is counter-clockwise seen from outside. 24 vertices, 8
/// triangles.
///
/// ```
/// let o = illume_mesh::octahedron();
/// assert_eq!((o.positions.len(), o.triangles.len()), (24, 8));
/// assert_eq!(o.positions[0], illume_math::Vec3::X);
/// ```
#[doc(alias = "glutSolidOctahedron")]
pub fn octahedron() -> Mesh {
    let n = 1.0 / 3f64.sqrt();
    let mut faces = Vec::with_capacity(8);
    for octant in 0..8 {
        let s = [4, 2, 1].map(|bit| if octant & bit == 0 { 1.0 } else { -1.0 });
        let x = [s[0], 0.0, 0.0];
        let y = [0.0, s[1], 0.0];
        let z = [0.0, 0.0, s[2]];
        // (x, y, z) is counter-clockwise from outside when the octant is even.
        let corners = if s[0] * s[1] * s[2] > 0.0 {
            vec![x, y, z]
        } else {
            vec![x, z, y]
        };
        faces.push((corners, s.map(|c| c * n)));
    }
    flat_mesh(&faces)
}

/// `glutSolidDodecahedron()` of freeglut 3: the regular dodecahedron round the cube
/// `(+-1, +-1, +-1)`, with the golden ratio `phi = (1 + sqrt 5) / 2`.
///
/// Its 20 corners are the cube's 8 and the 12 points `(0, +-phi, +-1/phi)`,
/// `(+-1/phi, 0, +-phi)`, `(+-phi, +-1/phi, 0)` (radius `sqrt 3`). Face 0 has the unit
/// normal `(0, 1, phi) / sqrt(1 + phi^2)` and the corners `(0, phi, 1/phi)` (its apex),
/// `(-1, 1, 1)`, `(-1/phi, 0, phi)`, `(1/phi, 0, phi)`, `(1, 1, 1)`,
/// counter-clockwise seen from outside; faces 1, 2, 3 are face 0 turned half a turn
/// about the y, z and x axes; faces `4 + i` and `8 + i` are faces `i` and `4 + i`
/// under the rotation `(x, y, z) -> (z, x, y)` (a third of a turn about `(1, 1, 1)`).
/// 60 vertices, 36 triangles (3 per pentagon, module docs: principle 2).
///
/// ```
/// let d = illume_mesh::dodecahedron();
/// assert_eq!((d.positions.len(), d.triangles.len()), (60, 36));
/// assert!((d.positions[1].length() - 3f32.sqrt()).abs() < 1e-6);
/// ```
#[doc(alias = "glutSolidDodecahedron")]
pub fn dodecahedron() -> Mesh {
    let phi = (1.0 + 5f64.sqrt()) / 2.0;
    let inv = phi - 1.0; // 1 / phi
    let len = (1.0 + phi * phi).sqrt();
    let face0: Face = (
        vec![
            [0.0, phi, inv],
            [-1.0, 1.0, 1.0],
            [-inv, 0.0, phi],
            [inv, 0.0, phi],
            [1.0, 1.0, 1.0],
        ],
        [0.0, 1.0 / len, phi / len],
    );
    let mut faces = vec![
        face0.clone(),
        mapped(&face0, |[x, y, z]| [-x, y, -z]),
        mapped(&face0, |[x, y, z]| [-x, -y, z]),
        mapped(&face0, |[x, y, z]| [x, -y, -z]),
    ];
    for k in 0..8 {
        let next = mapped(&faces[k], |[x, y, z]| [z, x, y]);
        faces.push(next);
    }
    flat_mesh(&faces)
}

/// `glutSolidIcosahedron()` of freeglut 3: the regular icosahedron with corners on the
/// unit sphere, two of them at `(+-1, 0, 0)`.
///
/// Corners: `top = (1, 0, 0)`; the upper ring `u_k = (1/sqrt 5, (2/sqrt 5) cos(k 72deg),
/// (2/sqrt 5) sin(k 72deg))`, `k = 0..5` (the cosines and sines of multiples of 72
/// degrees in closed form, `cos 72 = (sqrt 5 - 1) / 4`, ...); the lower ring
/// `m_k = -u_(k+3 mod 5)`, the antipode of `u`'s point half-way between `u_k` and
/// `u_(k+1)`; `bottom = -top`. Faces, each counter-clockwise seen from outside, in
/// freeglut's order: `(top, u_k, u_k+1)`, then `(u_k, m_k, u_k+1)`, then
/// `(u_k, m_k-1, m_k)`, then `(bottom, m_k-1, m_k-2)`, each for `k = 0..5`. Normals are
/// freeglut's: `(b - a) x (c - a)` of the face's corners `(a, b, c)`, not normalised
/// (length `0.957`). 60 vertices, 20 triangles.
///
/// ```
/// let i = illume_mesh::icosahedron();
/// assert_eq!((i.positions.len(), i.triangles.len()), (60, 20));
/// assert!((i.normals[0].length() - 0.9575).abs() < 1e-4);
/// ```
#[doc(alias = "glutSolidIcosahedron")]
pub fn icosahedron() -> Mesh {
    let r5 = 5f64.sqrt();
    let x = 1.0 / r5;
    // (2 / sqrt 5) (cos, sin) of 0, 72, 144, 216 and 288 degrees, in closed form.
    let (p, q) = ((5.0 - r5) / 10.0, ((5.0 + r5) / 10.0).sqrt());
    let (s, t) = ((5.0 + r5) / 10.0, ((5.0 - r5) / 10.0).sqrt());
    let ring = [(2.0 / r5, 0.0), (p, q), (-s, t), (-s, -t), (p, -q)];
    let top = [1.0, 0.0, 0.0];
    let bottom = [-1.0, 0.0, 0.0];
    let u = |k: usize| {
        let (c, sn) = ring[k % 5];
        [x, c, sn]
    };
    let m = |k: usize| u(k + 3).map(|c| -c);
    let mut corners: Vec<[[f64; 3]; 3]> = Vec::with_capacity(20);
    corners.extend((0..5).map(|k| [top, u(k), u(k + 1)]));
    corners.extend((0..5).map(|k| [u(k), m(k), u(k + 1)]));
    corners.extend((0..5).map(|k| [u(k), m(k + 4), m(k)]));
    corners.extend((0..5).map(|k| [bottom, m(k + 4), m(k + 3)]));
    let faces: Vec<Face> = corners
        .iter()
        .map(|&[a, b, c]| (vec![a, b, c], cross(sub(b, a), sub(c, a))))
        .collect();
    flat_mesh(&faces)
}

/// `glutSolidRhombicDodecahedron()` of freeglut 3: the rhombic dodecahedron with its
/// 4-valent corners on the unit sphere, at `(0, 0, +-1)` and
/// `(+-sqrt(1/2), +-sqrt(1/2), 0)`, and its 3-valent ones at
/// `(+-sqrt(1/2), 0, +-1/2)` and `(0, +-sqrt(1/2), +-1/2)`.
///
/// With `R` the quarter turn `(x, y, z) -> (-y, x, z)` about z, `a = sqrt(1/2)`, the
/// rings `U_k = R^k (a, 0, 1/2)`, `E_k = R^k (a, a, 0)`, `L_k = R^k (a, 0, -1/2)`, the
/// faces are, for `k = 0..4` each: the top ones `(top, U_k, E_k, U_k+1)`, then
/// `(E_k, L_k+1, E_k+1, U_k+1)` round the equator, then the bottom ones
/// `(E_k, L_k, bottom, L_k+1)`, counter-clockwise seen from outside. Normals as
/// freeglut's table: `R^k (0, 1, 0)` round the equator, and
/// `R^k (sqrt 2 / 4, sqrt 2 / 4, +-1/2)` on the top and bottom faces: the unit normal
/// times `sqrt(1/2)` (module docs: principle 4). 48 vertices, 24 triangles.
///
/// ```
/// let r = illume_mesh::rhombic_dodecahedron();
/// assert_eq!((r.positions.len(), r.triangles.len()), (48, 24));
/// assert_eq!(r.positions[0], illume_math::Vec3::Z);
/// ```
#[doc(alias = "glutSolidRhombicDodecahedron")]
pub fn rhombic_dodecahedron() -> Mesh {
    let a = 0.5f64.sqrt();
    let q = 2f64.sqrt() / 4.0;
    let turn = |p: [f64; 3], k: usize| (0..k).fold(p, |[x, y, z], _| [-y, x, z]);
    let (top, bottom) = ([0.0, 0.0, 1.0], [0.0, 0.0, -1.0]);
    let upper = |k: usize| turn([a, 0.0, 0.5], k % 4);
    let equator = |k: usize| turn([a, a, 0.0], k % 4);
    let lower = |k: usize| turn([a, 0.0, -0.5], k % 4);
    let mut faces: Vec<Face> = Vec::with_capacity(12);
    for k in 0..4 {
        let corners = vec![top, upper(k), equator(k), upper(k + 1)];
        faces.push((corners, turn([q, q, 0.5], k)));
    }
    for k in 0..4 {
        let corners = vec![equator(k), lower(k + 1), equator(k + 1), upper(k + 1)];
        faces.push((corners, turn([0.0, 1.0, 0.0], k)));
    }
    for k in 0..4 {
        let corners = vec![equator(k), lower(k), bottom, lower(k + 1)];
        faces.push((corners, turn([q, q, -0.5], k)));
    }
    flat_mesh(&faces)
}

/// `glutSolidSierpinskiSponge(num_levels, offset, scale)` of freeglut 3: the tetrahedron
/// of [`tetrahedron`] subdivided `num_levels` times, `4^num_levels` small tetrahedra.
///
/// Level 0 is the tetrahedron scaled by `scale` about `offset`: its corners
/// `(offset as f32) + scale * r_i`, in `f32` (freeglut's arithmetic), with the
/// tetrahedron's faces and normals. Level `n > 0` is, for `i = 0..4`, the sponge of
/// level `n - 1` with scale `scale / 2` about `offset + (scale / 2) * r_i` (the product
/// in `f32`, the sum in `f64`, as freeglut computes it), one after the other. `12 *
/// 4^n` vertices, `4^(n+1)` triangles; a negative `num_levels`, or more than 2^31
/// vertices, gives an empty mesh.
///
/// ```
/// let s = illume_mesh::sierpinski_sponge(2, [0.0; 3], 1.0);
/// assert_eq!(s.triangles.len(), 4 * 16);
/// assert!(illume_mesh::sierpinski_sponge(-1, [0.0; 3], 1.0).positions.is_empty());
/// ```
#[doc(alias = "glutSolidSierpinskiSponge")]
pub fn sierpinski_sponge(num_levels: i32, offset: [f64; 3], scale: f32) -> Mesh {
    let Ok(levels) = u32::try_from(num_levels) else {
        return Mesh::default();
    };
    let tetrahedra = 4u64.checked_pow(levels);
    match tetrahedra {
        Some(t) if t * 12 <= MAX_VERTICES => {}
        _ => return Mesh::default(),
    }
    let base = tetrahedron();
    let corners = tetrahedron_corners().map(|c| v(c[0], c[1], c[2]));
    let mut m = Mesh::default();
    sponge_into(&mut m, &base, &corners, levels, offset, scale);
    m
}

/// Appends the sponge of `levels` levels about `offset` to `out` (see
/// [`sierpinski_sponge`]).
fn sponge_into(
    out: &mut Mesh,
    base: &Mesh,
    corners: &[Vec3; 4],
    levels: u32,
    offset: [f64; 3],
    scale: f32,
) {
    if levels == 0 {
        let o = Vec3::new(offset[0] as f32, offset[1] as f32, offset[2] as f32);
        let b = out.positions.len() as u32;
        for (p, n) in base.positions.iter().zip(&base.normals) {
            out.positions.push(Vec3::new(
                o.x + scale * p.x,
                o.y + scale * p.y,
                o.z + scale * p.z,
            ));
            out.normals.push(*n);
        }
        out.triangles
            .extend(base.triangles.iter().map(|t| t.map(|i| b + i)));
        return;
    }
    let half = scale / 2.0;
    for r in corners {
        let local = [
            offset[0] + f64::from(half * r.x),
            offset[1] + f64::from(half * r.y),
            offset[2] + f64::from(half * r.z),
        ];
        sponge_into(out, base, corners, levels - 1, local, half);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every triangle of `m` turns counter-clockwise about its normal, and a face's
    /// normal points away from the centre.
    fn outward_and_ccw(m: &Mesh) {
        for t in &m.triangles {
            let [a, b, c] = t.map(|i| m.positions[i as usize]);
            let n = m.normals[t[0] as usize];
            let g = (b - a).cross(c - a);
            assert!(g.dot(n) > 0.0, "{t:?}: {g} against {n}");
            assert!(n.dot(a + b + c) > 0.0, "{t:?} faces inward");
        }
    }

    #[test]
    fn every_solid_is_wound_counter_clockwise_with_outward_normals() {
        for m in [
            tetrahedron(),
            octahedron(),
            dodecahedron(),
            icosahedron(),
            rhombic_dodecahedron(),
        ] {
            outward_and_ccw(&m);
            assert!(m.check().is_ok());
        }
    }

    #[test]
    fn faces_are_planar_and_regular() {
        // Every corner of a face lies in the plane through its first corner normal to
        // the face normal, and the solids' corners lie on their spheres.
        for (m, k, radius) in [
            (tetrahedron(), 3, 1.0),
            (octahedron(), 3, 1.0),
            (dodecahedron(), 5, 3f32.sqrt()),
            (icosahedron(), 3, 1.0),
        ] {
            for face in m.positions.chunks(k).zip(m.normals.chunks(k)) {
                let (ps, ns) = face;
                assert!(ns.iter().all(|n| *n == ns[0]), "one normal per face");
                for p in ps {
                    assert!((p.length() - radius).abs() < 1e-6, "{p}");
                    assert!((*p - ps[0]).dot(ns[0]).abs() < 1e-6, "{p} off its face");
                }
                // Equal edges round the face.
                let edge = (ps[1] - ps[0]).length();
                for i in 0..k {
                    let e = (ps[(i + 1) % k] - ps[i]).length();
                    assert!((e - edge).abs() < 1e-5, "edge {e} against {edge}");
                }
            }
        }
    }

    #[test]
    fn normal_lengths_are_freeglut_s() {
        for n in tetrahedron().normals.iter().chain(&octahedron().normals) {
            assert!((n.length() - 1.0).abs() < 1e-6);
        }
        for n in &dodecahedron().normals {
            assert!((n.length() - 1.0).abs() < 1e-6);
        }
        // The icosahedron's are edge^2 sin 60deg long, edge = 4 / sqrt(10 + 2 sqrt 5).
        let edge = 4.0 / (10.0 + 2.0 * 5f64.sqrt()).sqrt();
        let want = (edge * edge * 3f64.sqrt() / 2.0) as f32;
        for n in &icosahedron().normals {
            assert!((n.length() - want).abs() < 1e-6, "{}", n.length());
        }
        let r = rhombic_dodecahedron();
        for (i, n) in r.normals.iter().enumerate() {
            let face = i / 4;
            let want = if (4..8).contains(&face) {
                1.0
            } else {
                0.5f32.sqrt()
            };
            assert!((n.length() - want).abs() < 1e-6, "face {face}: {n}");
        }
    }

    #[test]
    fn symmetry_zeros_are_positive_zeros() {
        for m in [
            octahedron(),
            dodecahedron(),
            icosahedron(),
            rhombic_dodecahedron(),
        ] {
            for c in m
                .positions
                .iter()
                .chain(&m.normals)
                .flat_map(|p| p.to_array())
            {
                assert!(c != 0.0 || c.is_sign_positive(), "a negative zero");
            }
        }
    }

    #[test]
    fn sponge_level_one_is_four_half_tetrahedra_at_the_corners() {
        let t = tetrahedron();
        let s = sierpinski_sponge(1, [0.5, 0.0, -1.0], 2.0);
        assert_eq!(s.positions.len(), 48);
        for (i, r) in tetrahedron_corners().iter().enumerate() {
            for (j, p) in t.positions.iter().enumerate() {
                let q = s.positions[12 * i + j];
                let want = Vec3::new(0.5 + r[0] as f32, r[1] as f32, -1.0 + r[2] as f32) + *p;
                assert!((q - want).length() < 1e-6, "{q} against {want}");
                assert_eq!(s.normals[12 * i + j], t.normals[j]);
            }
        }
        assert_eq!(sierpinski_sponge(0, [0.0; 3], 1.0), t);
        assert!(sierpinski_sponge(14, [0.0; 3], 1.0).positions.is_empty());
    }
}
