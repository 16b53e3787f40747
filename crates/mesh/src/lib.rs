//! Indexed triangle meshes and the shapes of the scene format.

use illume_math::Vec3;

/// An indexed triangle mesh with one normal per vertex.
///
/// Triangles wind counter-clockwise seen from the side their normals face.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    /// Vertex positions, object space.
    pub positions: Vec<Vec3>,
    /// One normal per vertex (same length as `positions`), object space; not necessarily unit.
    pub normals: Vec<Vec3>,
    /// Vertex indices, three per triangle; the last one is the provoking vertex.
    pub triangles: Vec<[u32; 3]>,
}

// CONTRACT (the mesh helper replaces these bodies; signatures are fixed):

/// `glutSolidTeapot(size)` sampled on `subdivisions x subdivisions` grids per patch (GLUT: 8).
pub fn teapot(size: f32, subdivisions: u32) -> Mesh {
    let _ = (size, subdivisions);
    todo!("mesh helper")
}
/// A UV sphere centred on the origin.
pub fn sphere(radius: f32, slices: u32, stacks: u32) -> Mesh {
    let _ = (radius, slices, stacks);
    todo!("mesh helper")
}
/// The format's plane in y = 0.
pub fn plane(size: f32, divisions: u32) -> Mesh {
    let _ = (size, divisions);
    todo!("mesh helper")
}
/// A cube centred on the origin with face normals.
pub fn cube(size: f32) -> Mesh {
    let _ = size;
    todo!("mesh helper")
}
/// `glutSolidTorus(inner, outer, sides, rings)`.
pub fn torus(inner: f32, outer: f32, sides: u32, rings: u32) -> Mesh {
    let _ = (inner, outer, sides, rings);
    todo!("mesh helper")
}
/// Wavefront OBJ text parsing.
pub mod obj {
    use super::Mesh;
    /// An OBJ error at a 1-based line.
    #[derive(Clone, Debug, PartialEq)]
    pub struct ObjError {
        /// 1-based line number.
        pub line: usize,
        /// What is wrong there.
        pub message: String,
    }
    /// Parses OBJ text (v, vn, f) into a mesh.
    pub fn parse(text: &str) -> Result<Mesh, ObjError> {
        let _ = text;
        todo!("mesh helper")
    }
}
