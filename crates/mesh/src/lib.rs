//! Indexed triangle meshes, the shapes of the scene format and GLUT's shapes.
//!
//! Conventions (every function in this crate follows them):
//!
//! 1. A [`Mesh`] is a list of positions, one normal per position and a list of
//!    index triples. Triangles wind **counter-clockwise seen from the side their
//!    normals face** (GL's default front face), and the **last** index of a
//!    triangle is its provoking vertex (the one `GL_FLAT` takes its colour from).
//! 2. All arithmetic is `f32`, in the order the GL-era code it reproduces uses
//!    (freeglut 3.x for [`teapot`], [`sphere`], [`cube`], [`torus`], [`cone`] and
//!    [`cylinder`]), so the positions and normals are bit-for-bit what that code feeds
//!    to GL. freeglut's polyhedra ([`tetrahedron`], [`octahedron`], [`dodecahedron`],
//!    [`icosahedron`], [`rhombic_dodecahedron`], [`sierpinski_sponge`]) are derived
//!    from their geometry in `f64` and rounded once, which gives its tables' values.
//! 3. Shapes are total: parameters that give no surface (0 slices, 0 divisions,
//!    ...) give an empty mesh, never a panic. Range checks are the scene crate's
//!    job. Triangles whose three indices are not distinct are never emitted
//!    (they cover no pixel in GL either); triangles that are degenerate only in
//!    their positions (the teapot's poles) are kept.
//! 5. The one exception to rule 1 is [`teapot`]: GLUT's teapot, and so
//!    freeglut's index order that it reproduces, is wound **clockwise** seen
//!    from outside (its normals do point outward), a well-known GLUT quirk
//!    (programs that cull use `glFrontFace(GL_CW)` around it).
//!    [`teapot_ccw`] is the same mesh with every triangle's first two indices
//!    swapped: counter-clockwise, same provoking vertex.
//! 4. No I/O: OBJ text is parsed from a `&str` ([`obj::parse`]); the teapot's
//!    control points are compiled in (`data/teapot.txt`).
//!
//! The geometric normal of a triangle, used by the scene format's
//! `normals = "face"` by both renderers, is [`Mesh::face_normal`] /
//! [`face_normal`]; [`Mesh::with_face_normals`] builds the unwelded mesh that
//! draws every triangle with it.

use illume_math::Vec3;

pub mod obj;
mod polyhedra;
mod shapes;
mod teapot;

pub use polyhedra::{
    FaceSize, dodecahedron, icosahedron, octahedron, rhombic_dodecahedron, sierpinski_sponge,
    tetrahedron,
};
pub use shapes::{cone, cube, cylinder, plane, sphere, torus};
pub use teapot::{TEAPOT_DATA, teapot, teapot_ccw};

/// An indexed triangle mesh with one normal per vertex.
///
/// Triangles wind counter-clockwise seen from the side their normals face
/// (the one exception is [`teapot`], which keeps GLUT's clockwise teapot;
/// [`teapot_ccw`] is the same mesh wound counter-clockwise).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    /// Vertex positions, object space.
    pub positions: Vec<Vec3>,
    /// One normal per vertex (same length as `positions`), object space; not necessarily unit.
    pub normals: Vec<Vec3>,
    /// Vertex indices, three per triangle; the last one is the provoking vertex.
    pub triangles: Vec<[u32; 3]>,
}

/// Why a [`Mesh`] is malformed (see [`Mesh::check`]).
#[derive(Clone, Debug, PartialEq)]
pub enum MeshError {
    /// `normals.len() != positions.len()`.
    NormalCount {
        /// Number of positions.
        positions: usize,
        /// Number of normals.
        normals: usize,
    },
    /// A triangle refers to a vertex that does not exist.
    IndexOutOfRange {
        /// The triangle's index in `triangles`.
        triangle: usize,
        /// The bad vertex index.
        index: u32,
        /// Number of vertices.
        vertices: usize,
    },
    /// A position or normal has a NaN or infinite component.
    NonFinite {
        /// The vertex index.
        vertex: usize,
        /// `"position"` or `"normal"`.
        what: &'static str,
    },
}

impl std::fmt::Display for MeshError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::NormalCount { positions, normals } => {
                write!(f, "mesh has {positions} positions but {normals} normals")
            }
            Self::IndexOutOfRange {
                triangle,
                index,
                vertices,
            } => write!(
                f,
                "triangle {triangle} refers to vertex {index}, but the mesh has {vertices} vertices"
            ),
            Self::NonFinite { vertex, what } => {
                write!(f, "vertex {vertex} has a non-finite {what}")
            }
        }
    }
}

impl std::error::Error for MeshError {}

/// The geometric normal of the triangle `(p0, p1, p2)`: `normalize((p1 - p0) x (p2 - p0))`, in `f32`.
///
/// Exactly, in this order of operations (every step component-wise in `f32`):
///
/// 1. `e1 = p1 - p0`, `e2 = p2 - p0`;
/// 2. `m1 = max(|e1.x|, |e1.y|, |e1.z|)`, likewise `m2`; if either is not a
///    finite number `> 0` the result is `Vec3::ZERO`; else `a = e1 / m1`,
///    `b = e2 / m2` (positive scalings keep the direction and keep the cross
///    product clear of under- and overflow for tiny and huge triangles);
/// 3. `c = (a.y*b.z - a.z*b.y, a.z*b.x - a.x*b.z, a.x*b.y - a.y*b.x)`;
/// 4. `m = max(|c.x|, |c.y|, |c.z|)`; if `m` is not `> 0` (collinear
///    vertices) the result is `Vec3::ZERO`;
/// 5. `s = c / m`, `len = sqrt((s.x*s.x + s.y*s.y) + s.z*s.z)`, result `s / len`.
///
/// The result is unit (to rounding) and points to the side from which the
/// triangle is seen counter-clockwise. NaN or infinite input gives zero.
///
/// ```
/// use illume_mesh::face_normal;
/// use illume_math::Vec3;
/// let n = face_normal(Vec3::ZERO, Vec3::X, Vec3::Y);
/// assert_eq!(n, Vec3::Z);
/// assert_eq!(face_normal(Vec3::ZERO, Vec3::X, Vec3::X * 2.0), Vec3::ZERO);
/// ```
pub fn face_normal(p0: Vec3, p1: Vec3, p2: Vec3) -> Vec3 {
    let max_abs = |v: Vec3| v.x.abs().max(v.y.abs()).max(v.z.abs());
    let usable = |m: f32| m > 0.0 && m.is_finite();
    let e1 = p1 - p0;
    let e2 = p2 - p0;
    let (m1, m2) = (max_abs(e1), max_abs(e2));
    if !(usable(m1) && usable(m2) && e1.is_finite() && e2.is_finite()) {
        return Vec3::ZERO;
    }
    let a = Vec3::new(e1.x / m1, e1.y / m1, e1.z / m1);
    let b = Vec3::new(e2.x / m2, e2.y / m2, e2.z / m2);
    let c = Vec3::new(
        a.y * b.z - a.z * b.y,
        a.z * b.x - a.x * b.z,
        a.x * b.y - a.y * b.x,
    );
    let m = max_abs(c);
    if !usable(m) {
        return Vec3::ZERO;
    }
    let s = Vec3::new(c.x / m, c.y / m, c.z / m);
    let len = (s.x * s.x + s.y * s.y + s.z * s.z).sqrt();
    Vec3::new(s.x / len, s.y / len, s.z / len)
}

impl Mesh {
    /// Number of vertices (`positions.len()`).
    pub fn vertex_count(&self) -> usize {
        self.positions.len()
    }

    /// Number of triangles (`triangles.len()`).
    pub fn triangle_count(&self) -> usize {
        self.triangles.len()
    }

    /// The three positions of triangle `triangle_index`, or `None` when the
    /// triangle or one of its vertices does not exist.
    pub fn triangle_positions(&self, triangle_index: usize) -> Option<[Vec3; 3]> {
        let t = self.triangles.get(triangle_index)?;
        let p = |i: u32| self.positions.get(usize::try_from(i).ok()?).copied();
        Some([p(t[0])?, p(t[1])?, p(t[2])?])
    }

    /// The geometric normal of triangle `triangle_index`: [`face_normal`]`(p0, p1, p2)`.
    ///
    /// `Vec3::ZERO` for a degenerate triangle, and also when the triangle or
    /// one of its vertices does not exist.
    ///
    /// ```
    /// let floor = illume_mesh::plane(2.0, 1);
    /// assert_eq!(floor.face_normal(0), illume_math::Vec3::Y);
    /// ```
    pub fn face_normal(&self, triangle_index: usize) -> Vec3 {
        match self.triangle_positions(triangle_index) {
            Some([p0, p1, p2]) => face_normal(p0, p1, p2),
            None => Vec3::ZERO,
        }
    }

    /// The unwelded mesh that draws every triangle with its geometric normal
    /// (the scene format's `normals = "face"`).
    ///
    /// Triangle `t` of the result is `[3t, 3t + 1, 3t + 2]`, its vertices are
    /// the positions of triangle `t` of `self` in the same order (so winding
    /// and provoking vertex are kept) and all three normals are
    /// [`Mesh::face_normal`]`(t)`. Triangles that refer to missing vertices
    /// are dropped (a mesh that passes [`Mesh::check`] has none).
    ///
    /// ```
    /// let flat = illume_mesh::cube(1.0).with_face_normals();
    /// assert_eq!(flat.positions.len(), 36);
    /// assert_eq!(flat.triangles[1], [3, 4, 5]);
    /// ```
    pub fn with_face_normals(&self) -> Mesh {
        let mut out = Mesh {
            positions: Vec::with_capacity(self.triangles.len() * 3),
            normals: Vec::with_capacity(self.triangles.len() * 3),
            triangles: Vec::with_capacity(self.triangles.len()),
        };
        self.face_normals_into(&mut out);
        out
    }

    /// [`Self::with_face_normals`] into `out`, replacing its contents and reusing its
    /// memory (no allocation once `out` has held a copy as large).
    ///
    /// ```
    /// let cube = illume_mesh::cube(1.0);
    /// let mut out = illume_mesh::Mesh::default();
    /// cube.face_normals_into(&mut out);
    /// assert_eq!(out, cube.with_face_normals());
    /// ```
    pub fn face_normals_into(&self, out: &mut Mesh) {
        out.positions.clear();
        out.normals.clear();
        out.triangles.clear();
        for t in 0..self.triangles.len() {
            let Some(ps) = self.triangle_positions(t) else {
                continue;
            };
            let Ok(base) = u32::try_from(out.positions.len()) else {
                break;
            };
            let Some(last) = base.checked_add(2) else {
                break;
            };
            let n = face_normal(ps[0], ps[1], ps[2]);
            out.positions.extend_from_slice(&ps);
            out.normals.extend_from_slice(&[n, n, n]);
            out.triangles.push([base, base + 1, last]);
        }
    }

    /// Checks that the mesh is well formed: as many normals as positions,
    /// every index `< positions.len()`, every position and normal finite.
    ///
    /// Every mesh this crate builds from finite parameters passes.
    ///
    /// ```
    /// use illume_mesh::{Mesh, MeshError};
    /// assert!(illume_mesh::sphere(1.0, 8, 4).check().is_ok());
    /// let bad = Mesh { triangles: vec![[0, 1, 2]], ..Mesh::default() };
    /// assert!(matches!(bad.check(), Err(MeshError::IndexOutOfRange { triangle: 0, .. })));
    /// ```
    pub fn check(&self) -> Result<(), MeshError> {
        if self.normals.len() != self.positions.len() {
            return Err(MeshError::NormalCount {
                positions: self.positions.len(),
                normals: self.normals.len(),
            });
        }
        let n = self.positions.len();
        for (triangle, t) in self.triangles.iter().enumerate() {
            for &index in t {
                if usize::try_from(index).map_or(true, |i| i >= n) {
                    return Err(MeshError::IndexOutOfRange {
                        triangle,
                        index,
                        vertices: n,
                    });
                }
            }
        }
        for (vertex, (p, nm)) in self.positions.iter().zip(&self.normals).enumerate() {
            if !p.is_finite() {
                return Err(MeshError::NonFinite {
                    vertex,
                    what: "position",
                });
            }
            if !nm.is_finite() {
                return Err(MeshError::NonFinite {
                    vertex,
                    what: "normal",
                });
            }
        }
        Ok(())
    }

    /// The axis-aligned bounding box `(min, max)` of all positions (also the
    /// ones no triangle uses), or `None` for a mesh without positions.
    ///
    /// NaN components are ignored (`f32::min`/`max` semantics).
    pub fn bounds(&self) -> Option<(Vec3, Vec3)> {
        let first = *self.positions.first()?;
        Some(
            self.positions
                .iter()
                .fold((first, first), |(lo, hi), &p| (lo.min(p), hi.max(p))),
        )
    }
}

/// Appends the triangles of one `GL_TRIANGLE_STRIP` over `strip` (vertex
/// indices) to `out`, exactly as GL assembles them: triangle `i` is
/// `(s[i], s[i+1], s[i+2])` for even `i` and `(s[i+1], s[i], s[i+2])` for odd
/// `i` (so the provoking vertex `s[i+2]` stays last); triangles with repeated
/// indices are skipped.
pub(crate) fn push_strip(strip: &[u32], out: &mut Vec<[u32; 3]>) {
    for (i, w) in strip.windows(3).enumerate() {
        let t = if i % 2 == 0 {
            [w[0], w[1], w[2]]
        } else {
            [w[1], w[0], w[2]]
        };
        if t[0] != t[1] && t[1] != t[2] && t[0] != t[2] {
            out.push(t);
        }
    }
}
