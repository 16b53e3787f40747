//! `illume render SCENE -o OUT.png` (also `cargo xtask render`): a scene file to a PNG, with
//! illume.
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
    load_scene_with(path, width, height, &illume::scene::LoadOptions::default())
}

/// [`load_scene`] with [`illume::scene::LoadOptions`] (allowed mesh folders, mesh budget).
pub fn load_scene_with(
    path: &Path,
    width: Option<u32>,
    height: Option<u32>,
    options: &illume::scene::LoadOptions,
) -> anyhow::Result<illume::scene::Scene> {
    let mut scene = illume::scene::load_with(path, options).map_err(scene_error)?;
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
///
/// Reporting never panics: should miette's handler fail or panic (it once did past column
/// 65,535; the scene crate now hands it a window of the line), only the one-line message
/// is given. The panic hook is silenced meanwhile, so no panic message is printed either.
pub fn scene_error(e: illume::scene::SceneError) -> anyhow::Error {
    let handler =
        miette::GraphicalReportHandler::new_themed(miette::GraphicalTheme::unicode_nocolor());
    let hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    let report = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        let mut report = String::new();
        handler.render_report(&mut report, &e).map(|()| report)
    }));
    std::panic::set_hook(hook);
    match report {
        // miette's report opens with `  × MESSAGE`: the message is printed once, as the
        // plain first line, followed by the report's source excerpt.
        Ok(Ok(report)) => {
            let excerpt: Vec<&str> = report
                .trim_end()
                .lines()
                .skip_while(|l| !l.trim_start().starts_with('\u{256d}'))
                .collect();
            if excerpt.is_empty() {
                anyhow::anyhow!("{}", e.message)
            } else {
                anyhow::anyhow!("{}\n{}", e.message, excerpt.join("\n"))
            }
        }
        _ => anyhow::anyhow!("{}", e.message),
    }
}

/// Writes `pixels` (row 0 at the top) as an RGBA PNG to `out`, following the rules of
/// [`crate::output`]: encoded in memory first, then written in place (never through a
/// temporary file, never replacing a link, device or FIFO).
pub fn write_png(out: &Path, width: u32, height: u32, pixels: &[[u8; 4]]) -> anyhow::Result<()> {
    let png = crate::output::encode_png(width, height, pixels)?;
    crate::output::write_checked(out, &[], &[], &png)
}

/// Peak bytes per output pixel of `render` then `write_png`: the framebuffer's colour (4),
/// 24-bit depth (4) and stencil (1), then the top-down copy (4) and the frame's pixels (4),
/// which coexist for a moment. (The PNG, encoded in memory once the framebuffer is freed,
/// needs at most the frame's size again, which is less.)
pub const BYTES_PER_PIXEL: u64 = 4 + 4 + 1 + 4 + 4;

/// Working bytes per vertex drawn: the clip position (16), the vertex with its varying
/// (up to 48, two-sided Gouraud), the rasterizer's per-vertex window coordinates and clip
/// mask (32), with headroom: 128.
pub const BYTES_PER_DRAWN_VERTEX: u64 = 128;

/// Bytes a loaded mesh keeps per vertex (position and normal, 12 each) and per triangle
/// (three u32 indices): the mesh stays in memory for the whole run.
pub const MESH_BYTES_PER_VERTEX: u64 = 24;
/// See [`MESH_BYTES_PER_VERTEX`].
pub const MESH_BYTES_PER_TRIANGLE: u64 = 12;

/// Bytes of the in-memory animated GIF per pixel per frame: LZW with 8-bit colour indices
/// can grow to 12 bits per pixel on noise (1.5 bytes), and the growing buffer can hold
/// twice that: 3.
pub const GIF_BYTES_PER_PIXEL: u64 = 3;

/// Bytes for everything else (the program, the loaded scene's bookkeeping, the PNG
/// encoder's buffers): 64 MiB. Measured: an 8192x8192 sphere render peaks at 1092 MiB
/// resident (`/usr/bin/time -v`), against 1088 MiB for its pixels and vertices alone.
pub const FIXED_BYTES: u64 = 64 << 20;

/// The environment variable that lowers the memory limit below `MemAvailable` (bytes).
pub const MEMORY_LIMIT_VAR: &str = "ILLUME_MEMORY_LIMIT";

/// An upper estimate of the memory a render of `scene` (with `frames` turntable frames, 0
/// for a still) needs, counting everything that is alive at its peak:
///
/// `FIXED_BYTES + width * height * (BYTES_PER_PIXEL + frames * GIF_BYTES_PER_PIXEL)
///  + every distinct loaded mesh (MESH_BYTES_PER_VERTEX, MESH_BYTES_PER_TRIANGLE)
///  + max over objects of (drawn vertices * BYTES_PER_DRAWN_VERTEX + copy)`.
///
/// Meshes shared between objects (the same OBJ path or the same shape) count once.
/// Objects are drawn one at a time, so only the largest draw's working set counts. An
/// object drawn with `normals = "face"` draws an unwelded copy of its mesh: `3 * triangles`
/// vertices, and the copy itself (24 bytes per vertex, 12 per triangle).
pub fn estimate_bytes(scene: &Scene, frames: u32) -> u64 {
    let pixels = u64::from(scene.output.width) * u64::from(scene.output.height);
    let mut seen = std::collections::HashSet::new();
    let meshes: u64 = scene
        .objects
        .iter()
        .filter(|o| seen.insert(std::sync::Arc::as_ptr(&o.mesh)))
        .map(|o| {
            (o.mesh.positions.len() as u64)
                .saturating_mul(MESH_BYTES_PER_VERTEX)
                .saturating_add(
                    (o.mesh.triangles.len() as u64).saturating_mul(MESH_BYTES_PER_TRIANGLE),
                )
        })
        .fold(0, u64::saturating_add);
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
    let per_pixel =
        BYTES_PER_PIXEL.saturating_add(u64::from(frames).saturating_mul(GIF_BYTES_PER_PIXEL));
    pixels
        .saturating_mul(per_pixel)
        .saturating_add(meshes)
        .saturating_add(largest)
        .saturating_add(FIXED_BYTES)
}

/// The memory a render may use, in bytes, and where that figure comes from: the smallest of
/// `MemAvailable` in `/proc/meminfo`, the process's address-space limit (`ulimit -v`,
/// `RLIMIT_AS`, from `/proc/self/limits`) less what it has mapped already (`VmSize`), its
/// cgroup's `memory.max` less `memory.current` (cgroup v2), and [`MEMORY_LIMIT_VAR`];
/// `None` when none is known.
pub fn memory_limit() -> anyhow::Result<Option<(u64, String)>> {
    let from_env = match std::env::var(MEMORY_LIMIT_VAR) {
        Ok(v) => Some(
            v.trim()
                .parse::<u64>()
                .with_context(|| format!("{MEMORY_LIMIT_VAR}={v:?} is not a number of bytes"))?,
        ),
        Err(_) => None,
    };
    let read = |p: &str| std::fs::read_to_string(p).ok();
    let candidates = [
        (
            read("/proc/meminfo").and_then(|t| mem_available(&t)),
            "MemAvailable in /proc/meminfo".to_owned(),
        ),
        (
            read("/proc/self/limits")
                .and_then(|t| address_space_limit(&t))
                .map(|limit| {
                    let used = read("/proc/self/status")
                        .and_then(|t| vm_size(&t))
                        .unwrap_or(0);
                    limit.saturating_sub(used)
                }),
            "the address-space limit (ulimit -v) less what is mapped".to_owned(),
        ),
        (
            cgroup_room(&read),
            "the cgroup's memory.max less memory.current".to_owned(),
        ),
        (from_env, MEMORY_LIMIT_VAR.to_owned()),
    ];
    Ok(candidates
        .into_iter()
        .filter_map(|(v, source)| v.map(|v| (v, source)))
        .min_by_key(|(v, _)| *v))
}

/// `MemAvailable` of a `/proc/meminfo` text, in bytes (the file gives kB = 1024 bytes).
pub fn mem_available(meminfo: &str) -> Option<u64> {
    kilobytes_field(meminfo, "MemAvailable:")
}

/// `VmSize` of a `/proc/self/status` text, in bytes.
pub fn vm_size(status: &str) -> Option<u64> {
    kilobytes_field(status, "VmSize:")
}

fn kilobytes_field(text: &str, key: &str) -> Option<u64> {
    let line = text.lines().find(|l| l.starts_with(key))?;
    let mut words = line.split_whitespace().skip(1);
    let kb: u64 = words.next()?.parse().ok()?;
    match words.next() {
        Some("kB") | None => kb.checked_mul(1024),
        Some(_) => None,
    }
}

/// The soft `Max address space` of a `/proc/self/limits` text, in bytes; `None` when
/// unlimited.
pub fn address_space_limit(limits: &str) -> Option<u64> {
    let line = limits
        .lines()
        .find(|l| l.starts_with("Max address space"))?;
    line["Max address space".len()..]
        .split_whitespace()
        .next()?
        .parse()
        .ok()
}

/// Room left in this process's cgroup (v2): `memory.max - memory.current`; `None` when
/// unlimited or unknown.
fn cgroup_room(read: &dyn Fn(&str) -> Option<String>) -> Option<u64> {
    let cgroup = read("/proc/self/cgroup")?;
    let path = cgroup.lines().find_map(|l| l.strip_prefix("0::"))?.trim();
    let dir = format!("/sys/fs/cgroup{}", path.trim_end_matches('/'));
    let max: u64 = read(&format!("{dir}/memory.max"))?.trim().parse().ok()?;
    let current: u64 = read(&format!("{dir}/memory.current"))
        .and_then(|t| t.trim().parse().ok())
        .unwrap_or(0);
    Some(max.saturating_sub(current))
}

/// Refuses, before anything is allocated, a render whose [`estimate_bytes`] exceeds the
/// [`memory_limit`]; the message gives both figures and where the limit comes from.
pub fn check_memory(scene: &Scene, frames: u32) -> anyhow::Result<()> {
    let need = estimate_bytes(scene, frames);
    let Some((limit, source)) = memory_limit()? else {
        return Ok(());
    };
    let mib = |b: u64| b as f64 / (1024.0 * 1024.0);
    let frames_note = if frames > 0 {
        format!(", {frames} GIF frames at {GIF_BYTES_PER_PIXEL} bytes per pixel")
    } else {
        String::new()
    };
    anyhow::ensure!(
        need <= limit,
        "not enough memory: a {}x{} render of this scene needs about {:.1} MiB \
         ({BYTES_PER_PIXEL} bytes per pixel{frames_note}, every mesh loaded and {BYTES_PER_DRAWN_VERTEX} per vertex of the largest draw), \
         but the limit is {:.1} MiB ({source}); lower --width/--height or use smaller meshes",
        scene.output.width,
        scene.output.height,
        mib(need),
        mib(limit),
    );
    Ok(())
}

/// The turntable options of `illume render` (and `cargo xtask render`).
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
    /// With `--turntable`: milliseconds per GIF frame, 10..=655350 in steps of 10 (GIF
    /// stores hundredths of a second in 16 bits).
    #[arg(long, value_name = "MS", default_value_t = 40, requires = "turntable", value_parser = gif_delay)]
    pub delay: u32,
}

/// Parses `--delay`: a GIF frame delay GIF can hold exactly (see [`Turntable::delay`]).
fn gif_delay(text: &str) -> Result<u32, String> {
    let ms: u32 = text
        .parse()
        .map_err(|_| format!("`{text}` is not a whole number of milliseconds"))?;
    if !(10..=655_350).contains(&ms) || !ms.is_multiple_of(10) {
        return Err(format!(
            "{ms} ms cannot be stored in a GIF: expected 10..=655350 in steps of 10 \
             (GIF counts hundredths of a second in 16 bits)"
        ));
    }
    Ok(ms)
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
/// GIF written to `out` once complete (see [`crate::output`]) and, with `frames_dir`, a PNG
/// per frame; a progress bar on the terminal while it renders. The GIF is encoded in
/// memory, which [`estimate_bytes`] counts ([`GIF_BYTES_PER_PIXEL`] per pixel per frame).
/// `read` lists the input files, which `out` must not be.
fn run_turntable(
    scene: &Scene,
    out: &Path,
    n: u32,
    opts: &Turntable,
    read: &[&Path],
) -> anyhow::Result<()> {
    anyhow::ensure!(
        out.extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("gif")),
        "--turntable writes an animated GIF: -o must end in .gif, not {}",
        out.display()
    );
    let target = crate::output::Target::prepare(out, &["gif"], read)?;
    encode_turntable(scene, n, opts).and_then(|gif| target.write(out, &gif))
}

/// The GIF of [`run_turntable`], in memory (and the `--frames` PNGs, written as they come).
fn encode_turntable(scene: &Scene, n: u32, opts: &Turntable) -> anyhow::Result<Vec<u8>> {
    use image::codecs::gif::{GifEncoder, Repeat};
    if let Some(dir) = &opts.frames {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    }
    let bar = indicatif::ProgressBar::new(u64::from(n)).with_style(
        indicatif::ProgressStyle::with_template(
            "{bar:40} {pos}/{len} frames {elapsed} (eta {eta})",
        )
        .context("progress bar template")?,
    );
    let mut bytes = Vec::new();
    let result = (|| -> anyhow::Result<()> {
        let mut gif = GifEncoder::new_with_speed(&mut bytes, 10);
        gif.set_repeat(Repeat::Infinite)?;
        // One renderer for every frame: its GL context and image are kept.
        let mut renderer = illume::render::Renderer::new(illume::render::RenderOptions::default());
        for i in 0..n {
            // The angle in f64 so that 360 i / n is exact where it can be, then rounded once.
            let angle = (360.0 * f64::from(i) / f64::from(n)) as f32;
            let frame = renderer.render(&turned(scene, angle, &opts.spin)?);
            if let Some(dir) = &opts.frames {
                write_png(
                    &dir.join(format!("frame-{i:04}.png")),
                    frame.width,
                    frame.height,
                    &frame.pixels,
                )?;
            }
            let pixels: Vec<u8> = frame.pixels.iter().flatten().copied().collect();
            let img = image::RgbaImage::from_raw(frame.width, frame.height, pixels)
                .context("frame buffer does not match its size")?;
            let delay = image::Delay::from_numer_denom_ms(opts.delay, 1);
            gif.encode_frame(image::Frame::from_parts(img, 0, 0, delay))?;
            bar.inc(1);
        }
        Ok(())
    })();
    bar.finish_and_clear();
    result.map(|()| bytes)
}

/// The files a render of `scene` reads besides the scene file: its OBJ meshes.
pub fn inputs(scene: &Scene) -> Vec<PathBuf> {
    scene
        .objects
        .iter()
        .filter_map(|o| match &o.source {
            illume::scene::MeshSource::Obj(path) => Some(path.clone()),
            illume::scene::MeshSource::Shape(_) | illume::scene::MeshSource::Built => None,
        })
        .collect()
}

/// The `render` task; `allow` lists the folders besides the scene's own that its meshes
/// may come from (`--allow-path`).
pub fn run(
    scene_path: &Path,
    out: &Path,
    (width, height): (Option<u32>, Option<u32>),
    time: Option<u32>,
    turntable: &Turntable,
    allow: &[PathBuf],
) -> anyhow::Result<()> {
    // The meshes may use what the limit leaves once the fixed part and (when the size is
    // given on the command line) the frame are counted; the whole estimate is checked
    // again once the scene is loaded.
    let frame_bytes = match (width, height) {
        (Some(w), Some(h)) => u64::from(w) * u64::from(h) * BYTES_PER_PIXEL,
        _ => 0,
    };
    let limit = memory_limit()?;
    if let (Some((limit, source)), Some(w), Some(h)) = (&limit, width, height) {
        // The frame alone does not fit: say so before reading anything.
        let need = FIXED_BYTES + frame_bytes;
        anyhow::ensure!(
            need <= *limit,
            "not enough memory: a {w}x{h} render needs about {:.1} MiB before any mesh \
             ({BYTES_PER_PIXEL} bytes per pixel), but the limit is {:.1} MiB ({source}); \
             lower --width/--height",
            need as f64 / (1024.0 * 1024.0),
            *limit as f64 / (1024.0 * 1024.0),
        );
    }
    let options = illume::scene::LoadOptions {
        allowed_dirs: allow.to_vec(),
        mesh_budget: limit.map(|(limit, _)| limit.saturating_sub(FIXED_BYTES + frame_bytes)),
    };
    for dir in allow {
        anyhow::ensure!(dir.is_dir(), "--allow-path {}: not a folder", dir.display());
    }
    let scene = load_scene_with(scene_path, width, height, &options)?;
    let mut read = inputs(&scene);
    read.push(scene_path.to_path_buf());
    let read: Vec<&Path> = read.iter().map(PathBuf::as_path).collect();
    let frames = turntable.turntable.unwrap_or(0);
    check_memory(&scene, frames)?;
    if let Some(n) = turntable.turntable {
        return run_turntable(&scene, out, n, turntable, &read);
    }
    let target = crate::output::Target::prepare(out, &["png"], &read)?;
    let frame = illume::render::render(&scene);
    if let Some(n) = time.filter(|&n| n > 0) {
        // As a program draws frame after frame: one renderer (its GL context, buffers and
        // image made at the first frame), the scene's GL calls, the frame read back.
        let mut renderer = illume::render::Renderer::new(illume::render::RenderOptions::default());
        anyhow::ensure!(
            *renderer.render(&scene) == frame,
            "the renderer's second frame differs from its first"
        );
        let start = Instant::now();
        for _ in 0..n {
            std::hint::black_box(renderer.render(std::hint::black_box(&scene)));
        }
        let ms = start.elapsed().as_secs_f64() * 1e3 / f64::from(n);
        println!(
            "{}: {}x{}, {n} frames through one renderer: {ms:.3} ms/frame",
            scene_path.display(),
            frame.width,
            frame.height
        );
    }
    let png = crate::output::encode_png(frame.width, frame.height, &frame.pixels)?;
    drop(frame);
    target.write(out, &png)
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
    fn proc_limits_are_read() {
        let limits = "Limit                     Soft Limit           Hard Limit           Units     \n\
                      Max stack size            8388608              unlimited            bytes     \n\
                      Max address space         2048000000           unlimited            bytes     \n";
        assert_eq!(address_space_limit(limits), Some(2_048_000_000));
        let unlimited =
            "Max address space         unlimited            unlimited            bytes\n";
        assert_eq!(address_space_limit(unlimited), None);
        assert_eq!(vm_size("Name: x\nVmSize:\t  1000 kB\n"), Some(1_024_000));
    }

    #[test]
    fn memory_estimate_counts_pixels_every_mesh_and_frames() {
        let path = Path::new("inline.toml");
        let small = illume::scene::parse("[output]\nwidth = 10\nheight = 10\n", path).unwrap();
        assert_eq!(
            estimate_bytes(&small, 0),
            FIXED_BYTES + 100 * BYTES_PER_PIXEL
        );
        assert_eq!(
            estimate_bytes(&small, 36),
            FIXED_BYTES + 100 * (BYTES_PER_PIXEL + 36 * GIF_BYTES_PER_PIXEL)
        );
        let big = illume::scene::parse(
            "[output]\nwidth = 16384\nheight = 16384\n[[object]]\nmesh = { shape = \"cube\" }\nnormals = \"face\"\n",
            path,
        )
        .unwrap();
        let tris = big.objects[0].mesh.triangles.len() as u64;
        let verts = big.objects[0].mesh.positions.len() as u64;
        let mesh = verts * MESH_BYTES_PER_VERTEX + tris * MESH_BYTES_PER_TRIANGLE;
        assert_eq!(
            estimate_bytes(&big, 0),
            FIXED_BYTES
                + 16384 * 16384 * BYTES_PER_PIXEL
                + mesh
                + 3 * tris * (BYTES_PER_DRAWN_VERTEX + 24)
                + tris * 12
        );
        // Forty different teapots count forty times; forty identical ones once.
        let pots = |same: bool| {
            let mut text = String::new();
            for i in 0..40 {
                let size = if same { 1.0 } else { 1.0 + i as f32 / 64.0 };
                text += &format!(
                    "[[object]]\nmesh = {{ shape = \"teapot\", size = {size}, subdivisions = 16 }}\n"
                );
            }
            estimate_bytes(&illume::scene::parse(&text, path).unwrap(), 0)
        };
        let one = illume::scene::parse(
            "[[object]]\nmesh = { shape = \"teapot\", subdivisions = 16 }\n",
            path,
        )
        .unwrap();
        let pot = &one.objects[0].mesh;
        let pot_bytes = pot.positions.len() as u64 * MESH_BYTES_PER_VERTEX
            + pot.triangles.len() as u64 * MESH_BYTES_PER_TRIANGLE;
        assert_eq!(pots(false) - pots(true), 39 * pot_bytes);
    }

    fn seed() -> Scene {
        load_scene(
            &Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/seed-teapot.toml"),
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
        let err = run_turntable(&seed(), &dir.join("spin.png"), 4, &opts, &[]).unwrap_err();
        assert!(err.to_string().contains("-o must end in .gif"), "{err}");
        run_turntable(&seed(), &dir.join("spin.gif"), 4, &opts, &[]).unwrap();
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
