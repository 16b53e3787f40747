//! Shading interpolation: flat, Gouraud and Phong as three uses of one rasterizer.

/// How colour varies over a triangle.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum ShadeModel {
    /// `glShadeModel(GL_FLAT)`: the provoking (last) vertex's lit colour.
    Flat,
    /// `glShadeModel(GL_SMOOTH)`, Gouraud: lit colours per vertex, interpolated.
    #[default]
    Smooth,
    /// Phong: position and normal interpolated, the lighting equation per pixel.
    Phong,
}

/// Where the normals come from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum NormalSource {
    /// The mesh's own per-vertex normals.
    #[default]
    Mesh,
    /// Each triangle's geometric normal (face normals).
    Face,
}
