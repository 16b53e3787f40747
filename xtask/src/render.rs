//! `cargo xtask render SCENE -o OUT.png`: a scene file to a PNG, with illume.

use std::path::Path;
use std::time::Instant;

use anyhow::Context as _;

/// Loads a scene, applies the size overrides, and reports scene errors in full.
pub fn load_scene(
    path: &Path,
    width: Option<u32>,
    height: Option<u32>,
) -> anyhow::Result<illume::scene::Scene> {
    let mut scene = illume::scene::load(path).map_err(|e| anyhow::anyhow!("{e}"))?;
    for (name, value) in [("--width", width), ("--height", height)] {
        if let Some(v) = value {
            anyhow::ensure!(
                (1..=16384).contains(&v),
                "{name} {v} is out of range: expected 1..=16384"
            );
        }
    }
    if let Some(w) = width {
        scene.output.width = w;
    }
    if let Some(h) = height {
        scene.output.height = h;
    }
    Ok(scene)
}

/// Writes `pixels` (row 0 at the top) as an RGBA PNG, atomically: a temporary file
/// beside `out`, renamed over it only once complete, so a failure never clobbers `out`.
pub fn write_png(out: &Path, width: u32, height: u32, pixels: &[[u8; 4]]) -> anyhow::Result<()> {
    let bytes: Vec<u8> = pixels.iter().flatten().copied().collect();
    let img = image::RgbaImage::from_raw(width, height, bytes)
        .context("frame buffer does not match its size")?;
    let dir = out.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    let name = out.file_name().context("the output path has no file name")?;
    let tmp = dir.join(format!(".{}.tmp-{}", name.to_string_lossy(), std::process::id()));
    let result = img
        .save_with_format(&tmp, image::ImageFormat::Png)
        .with_context(|| format!("writing {}", tmp.display()))
        .and_then(|()| {
            std::fs::rename(&tmp, out).with_context(|| format!("writing {}", out.display()))
        });
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}

/// The `render` task.
pub fn run(
    scene_path: &Path,
    out: &Path,
    width: Option<u32>,
    height: Option<u32>,
    time: Option<u32>,
) -> anyhow::Result<()> {
    let scene = load_scene(scene_path, width, height)?;
    let frame = illume::render::render(&scene);
    if let Some(n) = time.filter(|&n| n > 0) {
        let start = Instant::now();
        for _ in 0..n {
            std::hint::black_box(illume::render::render(std::hint::black_box(&scene)));
        }
        let ms = start.elapsed().as_secs_f64() * 1e3 / f64::from(n);
        println!(
            "{}: {}x{}, {n} frames: {ms:.3} ms/frame",
            scene_path.display(),
            frame.width,
            frame.height
        );
    }
    write_png(out, frame.width, frame.height, &frame.pixels)
}
