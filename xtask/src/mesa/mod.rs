//! The reference backend: scenes drawn by Mesa's fixed-function OpenGL through OSMesa.

use std::path::Path;

/// Renders `scene` with Mesa; row 0 of the image is the top row.
pub fn render_scene(scene: &illume::scene::Scene) -> anyhow::Result<image::RgbaImage> {
    let _ = scene;
    anyhow::bail!("the Mesa backend is being written")
}

/// Writes the lit-colour table.
pub fn write_lit_table(path: &Path, cases: usize) -> anyhow::Result<()> {
    let _ = (path, cases);
    anyhow::bail!("the Mesa backend is being written")
}
