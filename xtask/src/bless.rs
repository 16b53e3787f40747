//! `cargo xtask bless`: regenerates `tests/reference/` from the catalogue through Mesa.

use std::path::{Path, PathBuf};

/// The catalogue: every `examples/*.toml`, sorted (the conformance test reads the same).
pub fn catalogue(root: &Path) -> anyhow::Result<Vec<PathBuf>> {
    let mut scenes: Vec<PathBuf> = std::fs::read_dir(root.join("examples"))?
        .map(|e| e.map(|e| e.path()))
        .collect::<Result<_, _>>()?;
    scenes.retain(|p| p.extension().is_some_and(|e| e == "toml"));
    scenes.sort();
    Ok(scenes)
}

/// Renders every catalogue scene (or those whose name contains `filter`) with Mesa.
pub fn run(root: &Path, filter: Option<&str>) -> anyhow::Result<()> {
    let out_dir = root.join("tests/reference");
    std::fs::create_dir_all(&out_dir)?;
    for scene_path in catalogue(root)? {
        let name = scene_path.file_stem().unwrap_or_default().to_string_lossy().into_owned();
        if filter.is_some_and(|f| !name.contains(f)) {
            continue;
        }
        let scene = crate::render::load_scene(&scene_path, None, None)?;
        let img = crate::mesa::render_scene(&scene)?;
        let out = out_dir.join(format!("{name}.png"));
        let pixels: Vec<[u8; 4]> = img.pixels().map(|p| p.0).collect();
        crate::render::write_png(&out, img.width(), img.height(), &pixels)?;
        println!("blessed {}", out.display());
    }
    Ok(())
}
