//! `cargo xtask diff A.png B.png [-o DIFF.png]`: how far two pictures are apart, judged
//! like the conformance tests.

use std::path::Path;

use anyhow::Context as _;
use illume_testkit::compare::{Tolerance, compare, difference_image};

fn pixels(path: &Path) -> anyhow::Result<(u32, u32, Vec<[u8; 4]>)> {
    let img = image::open(path)
        .with_context(|| format!("reading {}", path.display()))?
        .to_rgba8();
    Ok((
        img.width(),
        img.height(),
        img.pixels().map(|p| p.0).collect(),
    ))
}

/// The `diff` task: prints the comparison and optionally writes a difference image.
pub fn run(a: &Path, b: &Path, out: Option<&Path>) -> anyhow::Result<()> {
    let (wa, ha, pa) = pixels(a)?;
    let (wb, hb, pb) = pixels(b)?;
    anyhow::ensure!(
        (wa, ha) == (wb, hb),
        "sizes differ: {wa}x{ha} against {wb}x{hb}"
    );
    let tol = Tolerance::default();
    let c = compare(&pa, &pb, wa, tol.levels).context("sizes")?;
    println!(
        "{:.3}% within {} levels, mean {:.4}, max {} at ({}, {}): {:?} vs {:?}: {}",
        100.0 * c.share_within(),
        tol.levels,
        c.mean,
        c.max,
        c.worst.0,
        c.worst.1,
        c.worst_colors.0,
        c.worst_colors.1,
        if c.passes(&tol) { "pass" } else { "FAIL" }
    );
    if let Some(out) = out {
        crate::render::write_png(out, wa, ha, &difference_image(&pa, &pb, tol.levels))?;
    }
    Ok(())
}
