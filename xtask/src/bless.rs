//! `cargo xtask bless`: regenerates `tests/reference/` from the catalogue through Mesa.
//!
//! The catalogue is `illume::scene::catalogue("examples")`, the list the conformance
//! test reads: every `examples/**/*.toml`, reference `tests/reference/NAME.png`.

use std::path::Path;

use anyhow::Context as _;

/// Renders every catalogue scene (or those whose name contains `filter`) with Mesa.
pub fn run(root: &Path, filter: Option<&str>) -> anyhow::Result<()> {
    let out_dir = root.join("tests/reference");
    std::fs::create_dir_all(&out_dir)?;
    let examples = root.join("examples");
    let scenes = illume::scene::catalogue(&examples)
        .with_context(|| format!("listing {}", examples.display()))?;
    for illume::scene::CatalogueEntry { name, path } in scenes {
        if filter.is_some_and(|f| !name.contains(f)) {
            continue;
        }
        let scene = crate::render::load_scene(&path, None, None)?;
        let img = crate::mesa::render_scene(&scene)?;
        let out = out_dir.join(format!("{name}.png"));
        let pixels: Vec<[u8; 4]> = img.pixels().map(|p| p.0).collect();
        crate::render::write_png(&out, img.width(), img.height(), &pixels)?;
        println!("blessed {}", out.display());
    }
    Ok(())
}
