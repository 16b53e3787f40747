//! The meshes of freeglut 3's solids (`glutSolidTeapot`, `glutSolidSphere`, ...) from
//! the calls' arguments: illume-mesh's shapes, which are freeglut's vertex for vertex,
//! with freeglut's rounding of the arguments to `float` and its rule for negative
//! counts (an empty mesh: freeglut draws nothing). The `Gl` trait's provided
//! `glut_solid_*` methods draw these meshes ([`crate::draw_mesh`]).
//!
//! ```
//! use illume_gl::solid;
//! assert_eq!(solid::sphere(1.0, 8, 4).positions.len(), 8 * 3 + 2);
//! assert!(solid::sphere(1.0, -8, 4).positions.is_empty());
//! ```

use illume_mesh::Mesh;

/// freeglut's subdivision of a solid teapot patch (8 x 8 samples).
pub const TEAPOT_SUBDIVISIONS: u32 = 8;

/// `glutSolidTeapot(size)`: 32 patches of 8 x 8 samples, 3136 triangles, clockwise seen
/// from outside as GLUT's.
pub fn teapot(size: f64) -> Mesh {
    illume_mesh::teapot(size as f32, TEAPOT_SUBDIVISIONS)
}

/// `glutSolidSphere(radius, slices, stacks)`: pole on z; empty for a negative count.
pub fn sphere(radius: f64, slices: i32, stacks: i32) -> Mesh {
    match (u32::try_from(slices), u32::try_from(stacks)) {
        (Ok(slices), Ok(stacks)) => illume_mesh::sphere(radius as f32, slices, stacks),
        _ => Mesh::default(),
    }
}

/// `glutSolidTorus(inner_radius, outer_radius, sides, rings)`; empty for a negative count.
pub fn torus(inner_radius: f64, outer_radius: f64, sides: i32, rings: i32) -> Mesh {
    match (u32::try_from(sides), u32::try_from(rings)) {
        (Ok(sides), Ok(rings)) => {
            illume_mesh::torus(inner_radius as f32, outer_radius as f32, sides, rings)
        }
        _ => Mesh::default(),
    }
}

/// `glutSolidCube(size)`: 24 vertices, face normals.
pub fn cube(size: f64) -> Mesh {
    illume_mesh::cube(size as f32)
}

/// `glutSolidCone(base, height, slices, stacks)`: apex on +z; empty for a negative count.
pub fn cone(base: f64, height: f64, slices: i32, stacks: i32) -> Mesh {
    match (u32::try_from(slices), u32::try_from(stacks)) {
        (Ok(slices), Ok(stacks)) => illume_mesh::cone(base as f32, height as f32, slices, stacks),
        _ => Mesh::default(),
    }
}

/// `glutSolidCylinder(radius, height, slices, stacks)`: closed, from z = 0 to z =
/// `height` ([`illume_mesh::cylinder`]); empty for a negative count.
pub fn cylinder(radius: f64, height: f64, slices: i32, stacks: i32) -> Mesh {
    match (u32::try_from(slices), u32::try_from(stacks)) {
        (Ok(slices), Ok(stacks)) => {
            illume_mesh::cylinder(radius as f32, height as f32, slices, stacks)
        }
        _ => Mesh::default(),
    }
}

/// `glutSolidTetrahedron()`: corners on the unit sphere, per-face normals.
pub fn tetrahedron() -> Mesh {
    illume_mesh::tetrahedron()
}

/// `glutSolidOctahedron()`: corners `(+-1, 0, 0)`, `(0, +-1, 0)`, `(0, 0, +-1)`, per-face
/// normals.
pub fn octahedron() -> Mesh {
    illume_mesh::octahedron()
}

/// `glutSolidDodecahedron()`: round the cube `(+-1, +-1, +-1)`, each pentagon as
/// freeglut's 3 triangles, per-face normals.
pub fn dodecahedron() -> Mesh {
    illume_mesh::dodecahedron()
}

/// `glutSolidIcosahedron()`: corners on the unit sphere, freeglut's unnormalised face
/// normals.
pub fn icosahedron() -> Mesh {
    illume_mesh::icosahedron()
}

/// `glutSolidRhombicDodecahedron()`: each rhombus as 2 triangles, freeglut's face normals.
pub fn rhombic_dodecahedron() -> Mesh {
    illume_mesh::rhombic_dodecahedron()
}

/// `glutSolidSierpinskiSponge(num_levels, offset, scale)`: `4^num_levels` tetrahedra,
/// `scale` rounded to `f32` as freeglut does; empty for a negative level.
pub fn sierpinski_sponge(num_levels: i32, offset: [f64; 3], scale: f64) -> Mesh {
    illume_mesh::sierpinski_sponge(num_levels, offset, scale as f32)
}
