//! The built-in shapes of `mesh = { shape = ... }`: their parameters, defaults and ranges.

use illume_mesh::Mesh;

/// Largest accepted tessellation count (`slices`, `stacks`, `sides`, `rings`,
/// `divisions`), so that a typo cannot exhaust memory: 1024 x 1024 grid cells are
/// about a million vertices.
pub const MAX_SEGMENTS: u32 = 1024;

/// Largest accepted teapot `subdivisions`: 32 patches of (n + 1)^2 vertices each.
pub const MAX_TEAPOT_SUBDIVISIONS: u32 = 128;

/// A built-in shape with its parameters (every one defaulted and range-checked).
///
/// | shape | parameters (default) | rule |
/// |---|---|---|
/// | `teapot` | `size` (1), `subdivisions` (8, as GLUT) | size > 0; 1..=[`MAX_TEAPOT_SUBDIVISIONS`] |
/// | `sphere` | `radius` (1), `slices` (32), `stacks` (16) | radius > 0; slices 3..=[`MAX_SEGMENTS`], stacks 2..=[`MAX_SEGMENTS`] |
/// | `plane` | `size` (10), `divisions` (1) | size > 0; 1..=[`MAX_SEGMENTS`] |
/// | `cube` | `size` (1, as `glutSolidCube(1)`) | size > 0 |
/// | `torus` | `inner` (0.25), `outer` (1), `sides` (16), `rings` (32) | radii > 0; sides, rings 3..=[`MAX_SEGMENTS`] |
///
/// Sizes and radii must also be finite. `torus` follows `glutSolidTorus(inner, outer,
/// sides, rings)`: `inner` is the tube radius, `outer` the distance from the centre to
/// the middle of the tube.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Shape {
    /// `glutSolidTeapot(size)`, each Bezier patch sampled on a `subdivisions` grid.
    Teapot {
        /// `glutSolidTeapot`'s size.
        size: f32,
        /// Grid cells per patch side.
        subdivisions: u32,
    },
    /// A UV sphere centred on the origin.
    Sphere {
        /// Radius.
        radius: f32,
        /// Divisions around the z axis.
        slices: u32,
        /// Divisions along the z axis.
        stacks: u32,
    },
    /// The square `-size/2..=size/2` in x and z at y = 0, normal +y.
    Plane {
        /// Side length.
        size: f32,
        /// Quads per side.
        divisions: u32,
    },
    /// An axis-aligned cube centred on the origin.
    Cube {
        /// Edge length.
        size: f32,
    },
    /// `glutSolidTorus(inner, outer, sides, rings)`.
    Torus {
        /// Tube radius.
        inner: f32,
        /// Distance from the centre to the middle of the tube.
        outer: f32,
        /// Divisions around the tube.
        sides: u32,
        /// Divisions around the torus.
        rings: u32,
    },
}

impl Shape {
    /// The names accepted by `shape = "..."`.
    pub const NAMES: [&'static str; 5] = ["teapot", "sphere", "plane", "cube", "torus"];

    /// The shape's name as written in a scene file.
    pub fn name(&self) -> &'static str {
        match self {
            Shape::Teapot { .. } => "teapot",
            Shape::Sphere { .. } => "sphere",
            Shape::Plane { .. } => "plane",
            Shape::Cube { .. } => "cube",
            Shape::Torus { .. } => "torus",
        }
    }

    /// The parameter names a shape accepts besides `shape` (empty for an unknown name).
    pub fn parameters(name: &str) -> &'static [&'static str] {
        match name {
            "teapot" => &["size", "subdivisions"],
            "sphere" => &["radius", "slices", "stacks"],
            "plane" => &["size", "divisions"],
            "cube" => &["size"],
            "torus" => &["inner", "outer", "sides", "rings"],
            _ => &[],
        }
    }

    /// An upper bound of the bytes [`Shape::mesh`] keeps (as counted by
    /// [`crate::MESH_BYTES_PER_VERTEX`] and [`crate::MESH_BYTES_PER_TRIANGLE`]), computed
    /// from the parameters alone, before anything is built.
    ///
    /// ```
    /// use illume_scene::Shape;
    /// let pot = Shape::Teapot { size: 1.0, subdivisions: 8 };
    /// let mesh = pot.mesh();
    /// assert!(24 * mesh.positions.len() as u64 + 12 * mesh.triangles.len() as u64 <= pot.mesh_bytes_bound());
    /// ```
    pub fn mesh_bytes_bound(&self) -> u64 {
        let grid = |a: u32, b: u32| {
            let (a, b) = (u64::from(a), u64::from(b));
            ((a + 2) * (b + 2), 2 * a * b)
        };
        let (vertices, triangles) = match *self {
            Shape::Teapot { subdivisions, .. } => {
                let (v, t) = grid(subdivisions, subdivisions);
                (32 * v, 32 * t)
            }
            Shape::Sphere { slices, stacks, .. } => grid(slices, stacks),
            Shape::Plane { divisions, .. } => grid(divisions, divisions),
            Shape::Cube { .. } => (24, 12),
            Shape::Torus { sides, rings, .. } => grid(sides, rings),
        };
        vertices * crate::MESH_BYTES_PER_VERTEX + triangles * crate::MESH_BYTES_PER_TRIANGLE
    }

    /// The triangles of the shape, built by `illume_mesh`.
    ///
    /// ```
    /// use illume_scene::Shape;
    /// assert_eq!(Shape::Cube { size: 2.0 }.name(), "cube");
    /// ```
    pub fn mesh(&self) -> Mesh {
        match *self {
            Shape::Teapot { size, subdivisions } => illume_mesh::teapot(size, subdivisions),
            Shape::Sphere {
                radius,
                slices,
                stacks,
            } => illume_mesh::sphere(radius, slices, stacks),
            Shape::Plane { size, divisions } => illume_mesh::plane(size, divisions),
            Shape::Cube { size } => illume_mesh::cube(size),
            Shape::Torus {
                inner,
                outer,
                sides,
                rings,
            } => illume_mesh::torus(inner, outer, sides, rings),
        }
    }
}
