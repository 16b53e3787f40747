//! `cargo xtask render SCENE -o OUT.png`: a scene file to a PNG, with illume.
//!
//! `--turntable N -o OUT.gif` renders N frames instead, turning the objects a full circle
//! about the world's y axis like the seed's idle loop (`angle += step;
//! glRotatef(angle, 0, 1, 0)` before drawing), and writes them as a looping animated GIF;
//! `--frames DIR` also writes them as `DIR/frame-0000.png`, ... (see [`Turntable`]).

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::Context as _;
use illume::scene::{Scene, Transform};

/// Loads a scene, applies the size overrides, and reports scene errors in full.
pub fn load_scene(
    path: &Path,
    width: Option<u32>,
    height: Option<u32>,
) -> anyhow::Result<illume::scene::Scene> {
    let mut scene = illume::scene::load(path).map_err(scene_error)?;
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

/// A scene error for the command line: its one-line message (`FILE:LINE:COLUMN: FIELD:
/// REASON`), then miette's graphical report, which shows the line and underlines the value.
pub fn scene_error(e: illume::scene::SceneError) -> anyhow::Error {
    let handler =
        miette::GraphicalReportHandler::new_themed(miette::GraphicalTheme::unicode_nocolor());
    let mut report = String::new();
    if handler.render_report(&mut report, &e).is_err() {
        report.clear();
    }
    anyhow::anyhow!("{}\n{}", e.message, report.trim_end())
}

/// Writes `pixels` (row 0 at the top) as an RGBA PNG, atomically: a temporary file
/// beside `out`, renamed over it only once complete, so a failure never clobbers `out`.
pub fn write_png(out: &Path, width: u32, height: u32, pixels: &[[u8; 4]]) -> anyhow::Result<()> {
    let bytes: Vec<u8> = pixels.iter().flatten().copied().collect();
    let img = image::RgbaImage::from_raw(width, height, bytes)
        .context("frame buffer does not match its size")?;
    let dir = out
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let name = out
        .file_name()
        .context("the output path has no file name")?;
    let tmp = dir.join(format!(
        ".{}.tmp-{}",
        name.to_string_lossy(),
        std::process::id()
    ));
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

/// Peak bytes per output pixel of `render` then `write_png`: the framebuffer's colour (4),
/// 24-bit depth (4) and stencil (1), then the top-down copy (4) and the frame's pixels (4),
/// which coexist for a moment.
pub const BYTES_PER_PIXEL: u64 = 4 + 4 + 1 + 4 + 4;

/// Working bytes per vertex drawn: the clip position (16), the vertex with its varying
/// (up to 48, two-sided Gouraud), the rasterizer's per-vertex window coordinates and clip
/// mask (32), with headroom: 128.
pub const BYTES_PER_DRAWN_VERTEX: u64 = 128;

/// Bytes for everything else (the program, the loaded scene's bookkeeping, the PNG
/// encoder's buffers): 64 MiB. Measured: an 8192x8192 sphere render peaks at 1092 MiB
/// resident (`/usr/bin/time -v`), against 1088 MiB for its pixels and vertices alone.
pub const FIXED_BYTES: u64 = 64 << 20;

/// The environment variable that lowers the memory limit below `MemAvailable` (bytes).
pub const MEMORY_LIMIT_VAR: &str = "ILLUME_MEMORY_LIMIT";

/// An upper estimate of the memory a render of `scene` needs beyond the loaded scene:
/// `FIXED_BYTES + width * height * BYTES_PER_PIXEL + max over objects of (drawn vertices * BYTES_PER_DRAWN_VERTEX + copy)`.
///
/// Objects are drawn one at a time, so only the largest counts. An object drawn with
/// `normals = "face"` draws an unwelded copy of its mesh: `3 * triangles` vertices, and the
/// copy itself (24 bytes per vertex, 12 per triangle).
pub fn estimate_bytes(scene: &Scene) -> u64 {
    let pixels = u64::from(scene.output.width) * u64::from(scene.output.height);
    let largest = scene
        .objects
        .iter()
        .map(|o| {
            let triangles = o.mesh.triangles.len() as u64;
            match o.normals {
                illume::shade::NormalSource::Mesh => {
                    o.mesh.positions.len() as u64 * BYTES_PER_DRAWN_VERTEX
                }
                illume::shade::NormalSource::Face => {
                    let vertices = 3 * triangles;
                    vertices * (BYTES_PER_DRAWN_VERTEX + 24) + triangles * 12
                }
            }
        })
        .max()
        .unwrap_or(0);
    pixels
        .saturating_mul(BYTES_PER_PIXEL)
        .saturating_add(largest)
        .saturating_add(FIXED_BYTES)
}

/// The memory a render may use, in bytes, and where that figure comes from: the smaller of
/// `MemAvailable` in `/proc/meminfo` and [`MEMORY_LIMIT_VAR`]; `None` when neither is known.
pub fn memory_limit() -> anyhow::Result<Option<(u64, String)>> {
    let from_env = match std::env::var(MEMORY_LIMIT_VAR) {
        Ok(v) => Some(
            v.trim()
                .parse::<u64>()
                .with_context(|| format!("{MEMORY_LIMIT_VAR}={v:?} is not a number of bytes"))?,
        ),
        Err(_) => None,
    };
    let from_proc = std::fs::read_to_string("/proc/meminfo")
        .ok()
        .and_then(|text| mem_available(&text));
    Ok(match (from_env, from_proc) {
        (Some(e), Some(p)) if p < e => Some((p, "MemAvailable in /proc/meminfo".to_owned())),
        (Some(e), _) => Some((e, MEMORY_LIMIT_VAR.to_owned())),
        (None, Some(p)) => Some((p, "MemAvailable in /proc/meminfo".to_owned())),
        (None, None) => None,
    })
}

/// `MemAvailable` of a `/proc/meminfo` text, in bytes (the file gives kB = 1024 bytes).
pub fn mem_available(meminfo: &str) -> Option<u64> {
    let line = meminfo.lines().find(|l| l.starts_with("MemAvailable:"))?;
    let mut words = line.split_whitespace().skip(1);
    let kb: u64 = words.next()?.parse().ok()?;
    match words.next() {
        Some("kB") | None => kb.checked_mul(1024),
        Some(_) => None,
    }
}

/// Refuses, before anything is allocated, a render whose [`estimate_bytes`] exceeds the
/// [`memory_limit`]; the message gives both figures and where the limit comes from.
pub fn check_memory(scene: &Scene) -> anyhow::Result<()> {
    let need = estimate_bytes(scene);
    let Some((limit, source)) = memory_limit()? else {
        return Ok(());
    };
    let mib = |b: u64| b as f64 / (1024.0 * 1024.0);
    anyhow::ensure!(
        need <= limit,
        "not enough memory: a {}x{} render of this scene needs about {:.1} MiB \
         ({BYTES_PER_PIXEL} bytes per pixel and {BYTES_PER_DRAWN_VERTEX} per vertex of the largest mesh), \
         but the limit is {:.1} MiB ({source}); lower --width/--height or use a smaller mesh",
        scene.output.width,
        scene.output.height,
        mib(need),
        mib(limit),
    );
    Ok(())
}

/// The turntable options of `cargo xtask render`.
#[derive(Clone, Debug, Default, clap::Args)]
pub struct Turntable {
    /// Render N frames turning the objects 360/N degrees about the world y axis each
    /// (the seed's `glRotatef(angle, 0, 1, 0)` idle loop); `-o` must then end in `.gif`.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=3600))]
    pub turntable: Option<u32>,
    /// With `--turntable`: also write each frame as DIR/frame-0000.png, ...
    #[arg(long, value_name = "DIR", requires = "turntable")]
    pub frames: Option<PathBuf>,
    /// With `--turntable`: turn only the object with this name (repeatable; default: all).
    #[arg(long, value_name = "NAME", requires = "turntable")]
    pub spin: Vec<String>,
    /// With `--turntable`: milliseconds per GIF frame.
    #[arg(long, value_name = "MS", default_value_t = 40, requires = "turntable")]
    pub delay: u32,
}

/// The scene of turntable frame `angle` (degrees): `glRotatef(angle, 0, 1, 0)` prepended to
/// the transform of every object named in `spin` (every object when `spin` is empty), so
/// they turn about the world's y axis; lights in an object's frame turn with it.
///
/// An unknown name in `spin` is an error.
pub fn turned(scene: &Scene, angle: f32, spin: &[String]) -> anyhow::Result<Scene> {
    for name in spin {
        anyhow::ensure!(
            scene
                .objects
                .iter()
                .any(|o| o.name.as_deref() == Some(name)),
            "--spin {name}: the scene has no object named {name:?}"
        );
    }
    let mut out = scene.clone();
    for o in &mut out.objects {
        if spin.is_empty() || o.name.as_ref().is_some_and(|n| spin.contains(n)) {
            o.transform.insert(
                0,
                Transform::Rotate {
                    angle,
                    axis: illume::math::Vec3::Y,
                },
            );
        }
    }
    Ok(out)
}

/// Renders the turntable: `n` frames, frame `i` at `360 i / n` degrees, into an animated
/// GIF at `out` (written through a temporary file, like [`write_png`]) and, with
/// `frames_dir`, a PNG per frame; a progress bar on the terminal while it renders.
fn run_turntable(scene: &Scene, out: &Path, n: u32, opts: &Turntable) -> anyhow::Result<()> {
    use image::codecs::gif::{GifEncoder, Repeat};
    anyhow::ensure!(
        out.extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("gif")),
        "--turntable writes an animated GIF: -o must end in .gif, not {}",
        out.display()
    );
    if let Some(dir) = &opts.frames {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    }
    let bar = indicatif::ProgressBar::new(u64::from(n)).with_style(
        indicatif::ProgressStyle::with_template(
            "{bar:40} {pos}/{len} frames {elapsed} (eta {eta})",
        )
        .context("progress bar template")?,
    );
    let dir = out
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let name = out
        .file_name()
        .context("the output path has no file name")?;
    let tmp = dir.join(format!(
        ".{}.tmp-{}",
        name.to_string_lossy(),
        std::process::id()
    ));
    let result = (|| -> anyhow::Result<()> {
        let file =
            std::fs::File::create(&tmp).with_context(|| format!("writing {}", tmp.display()))?;
        let mut gif = GifEncoder::new_with_speed(std::io::BufWriter::new(file), 10);
        gif.set_repeat(Repeat::Infinite)?;
        for i in 0..n {
            // The angle in f64 so that 360 i / n is exact where it can be, then rounded once.
            let angle = (360.0 * f64::from(i) / f64::from(n)) as f32;
            let frame = illume::render::render(&turned(scene, angle, &opts.spin)?);
            if let Some(dir) = &opts.frames {
                write_png(
                    &dir.join(format!("frame-{i:04}.png")),
                    frame.width,
                    frame.height,
                    &frame.pixels,
                )?;
            }
            let bytes: Vec<u8> = frame.pixels.iter().flatten().copied().collect();
            let img = image::RgbaImage::from_raw(frame.width, frame.height, bytes)
                .context("frame buffer does not match its size")?;
            let delay = image::Delay::from_numer_denom_ms(opts.delay, 1);
            gif.encode_frame(image::Frame::from_parts(img, 0, 0, delay))?;
            bar.inc(1);
        }
        drop(gif);
        std::fs::rename(&tmp, out).with_context(|| format!("writing {}", out.display()))
    })();
    bar.finish_and_clear();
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
    turntable: &Turntable,
) -> anyhow::Result<()> {
    let scene = load_scene(scene_path, width, height)?;
    check_memory(&scene)?;
    if let Some(n) = turntable.turntable {
        return run_turntable(&scene, out, n, turntable);
    }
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mem_available_reads_kilobytes() {
        let text = "MemTotal:       24000000 kB\nMemFree:  100 kB\nMemAvailable:   2048 kB\n";
        assert_eq!(mem_available(text), Some(2048 * 1024));
        assert_eq!(mem_available("MemTotal: 5 kB\n"), None);
        assert_eq!(mem_available("MemAvailable: x kB\n"), None);
    }

    #[test]
    fn memory_estimate_grows_with_pixels_and_vertices() {
        let path = Path::new("inline.toml");
        let small = illume::scene::parse("[output]\nwidth = 10\nheight = 10\n", path).unwrap();
        assert_eq!(estimate_bytes(&small), FIXED_BYTES + 100 * BYTES_PER_PIXEL);
        let big = illume::scene::parse(
            "[output]\nwidth = 16384\nheight = 16384\n[[object]]\nmesh = { shape = \"cube\" }\nnormals = \"face\"\n",
            path,
        )
        .unwrap();
        let tris = big.objects[0].mesh.triangles.len() as u64;
        assert_eq!(
            estimate_bytes(&big),
            FIXED_BYTES
                + 16384 * 16384 * BYTES_PER_PIXEL
                + 3 * tris * (BYTES_PER_DRAWN_VERTEX + 24)
                + tris * 12
        );
    }

    fn seed() -> Scene {
        load_scene(
            &crate::workspace_root().join("examples/seed-teapot.toml"),
            Some(64),
            Some(64),
        )
        .unwrap()
    }

    #[test]
    fn turned_prepends_the_idle_loop_rotation() {
        let scene = seed();
        let t = turned(&scene, 90.0, &[]).unwrap();
        assert_eq!(
            t.objects[0].transform[0],
            Transform::Rotate {
                angle: 90.0,
                axis: illume::math::Vec3::Y
            }
        );
        assert_eq!(
            &t.objects[0].transform[1..],
            &scene.objects[0].transform[..]
        );
        let e = turned(&scene, 90.0, &["kettle".to_owned()]).unwrap_err();
        assert_eq!(
            e.to_string(),
            "--spin kettle: the scene has no object named \"kettle\""
        );
        // Frame 0 (glRotatef(0, ...) is the identity) draws the scene as it is; a quarter
        // turn does not.
        let base = illume::render::render(&scene);
        assert_eq!(
            illume::render::render(&turned(&scene, 0.0, &[]).unwrap()),
            base
        );
        assert_ne!(
            illume::render::render(&turned(&scene, 90.0, &[]).unwrap()).pixels,
            base.pixels
        );
    }

    #[test]
    fn turntable_writes_an_animated_gif_and_frames() {
        use image::AnimationDecoder as _;
        let dir = std::env::temp_dir().join(format!("illume-turntable-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let opts = Turntable {
            turntable: Some(4),
            frames: Some(dir.join("frames")),
            spin: vec![],
            delay: 40,
        };
        let err = run_turntable(&seed(), &dir.join("spin.png"), 4, &opts).unwrap_err();
        assert!(err.to_string().contains("-o must end in .gif"), "{err}");
        run_turntable(&seed(), &dir.join("spin.gif"), 4, &opts).unwrap();
        let file = std::io::BufReader::new(std::fs::File::open(dir.join("spin.gif")).unwrap());
        let frames = image::codecs::gif::GifDecoder::new(file)
            .unwrap()
            .into_frames()
            .collect_frames()
            .unwrap();
        assert_eq!(frames.len(), 4);
        assert_eq!(frames[0].buffer().dimensions(), (64, 64));
        assert_eq!(frames[1].delay().numer_denom_ms(), (40, 1));
        for i in 0..4 {
            let png = image::open(dir.join(format!("frames/frame-{i:04}.png")))
                .unwrap()
                .to_rgba8();
            let expected = illume::render::render(&turned(&seed(), 90.0 * i as f32, &[]).unwrap());
            assert_eq!(png.into_raw(), expected.pixels.concat(), "frame {i}");
        }
        assert_ne!(frames[0].buffer(), frames[1].buffer(), "the teapot turns");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
