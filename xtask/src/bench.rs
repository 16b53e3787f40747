//! `cargo xtask bench`: illume against Mesa's llvmpipe, side by side, on the scenes of `benches/scenes/`.
//!
//! 1. **Side by side.** Each scene is rendered at its size (1920x1080) by
//!    illume ([`Renderer`]: one GL context and one image kept, all cores, the default
//!    lane kernel, its frame handed out top-down without a copy) and by Mesa through the project's GL backend
//!    ([`MesaTimer`]: one context, warm-up frame, `glFinish` per frame)
//!    in the same run. Each times `--frames` frames in a row after one warm-up (the
//!    steady state of a program drawing frame after frame), and the speed-up is the
//!    ratio of the medians. A second speed-up alternates the two frame by frame and
//!    takes the median of the per-pair ratios: both then see the same load on a shared
//!    machine, but also each other's evictions from the caches.
//! 2. **Scaling** (`--scaling`): illume's time against resolution, triangle
//!    count, number of lights and threads, each table varying one thing.
//! 3. **Memory** (`--memory`): renders the dense scene once at 3840x2160 and
//!    prints the process's peak resident set (`VmHWM`), nothing else.
//! 4. **Floors** (`--limit`, [`limit`]): each scene's memory, lighting-arithmetic and
//!    set-up floors, and its frame as a multiple of their sum.
//! 5. **Idle gaps** (`--gap`, [`gap`]): the frame after gaps asleep and busy, its page
//!    faults, and the thread pool's wake-up.
//! 6. **C programs** (`--c-abi`, [`c_abi`]): the programs of `benches/c/`, one binary
//!    each, on illume's libGL and on Mesa's, nothing else.

use std::path::Path;
use std::time::Instant;

use anyhow::Context as _;
use illume::render::{Kernel, RenderOptions, Renderer};
use illume::scene::Scene;

use crate::mesa::MesaTimer;

mod c_abi;
mod gap;
mod limit;

/// Frames of one scene drawn by illume the way [`MesaTimer`] draws them with Mesa.
///
/// Like Mesa's timing (one context, its buffers allocated once), every frame is
/// drawn by one [`Renderer`] made before the clock starts (its GL context, buffers and
/// pool made at the warm-up frame): clear, all passes, then the frame handed out as its
/// one image, top row first (its context's rows are stored top-down and exchanged with
/// the image's, no copy), as OSMesa leaves its frame in the caller's buffer.
struct IllumeTimer<'a> {
    scene: &'a Scene,
    renderer: Renderer,
}

impl<'a> IllumeTimer<'a> {
    /// Buffers for `scene`, after one untimed warm-up frame.
    fn new(scene: &'a Scene, options: RenderOptions) -> Self {
        let mut timer = IllumeTimer {
            scene,
            renderer: Renderer::new(options),
        };
        timer.frame();
        timer
    }

    /// The ms one frame takes, the frame handed out included.
    fn frame(&mut self) -> f64 {
        let start = Instant::now();
        let image = self.renderer.render(std::hint::black_box(self.scene));
        std::hint::black_box(image);
        start.elapsed().as_secs_f64() * 1e3
    }
}

/// Frames of one scene drawn as a program calls GL: `illume::render::draw_scene` on one
/// `illume::gl::Context` kept from frame to frame (its buffers and thread pool made
/// once, its rows stored top-down), the frame handed out with `Context::exchange_frame`
/// into one reused buffer and exchanged back before the next (no copy, as `Renderer`
/// does).
struct GlTimer<'a> {
    scene: &'a Scene,
    gl: illume::gl::Context,
    out: Vec<[u8; 4]>,
}

impl<'a> GlTimer<'a> {
    /// A context for `scene`, after one untimed warm-up frame.
    fn new(scene: &'a Scene) -> Self {
        let (w, h) = (scene.output.width, scene.output.height);
        let mut timer = GlTimer {
            scene,
            gl: illume::gl::Context::with_threads_top_down(w, h, None),
            out: Vec::new(),
        };
        timer.frame();
        timer
    }

    /// The ms one frame takes, the frame handed out included.
    fn frame(&mut self) -> f64 {
        let start = Instant::now();
        if !self.out.is_empty() {
            self.gl.exchange_frame(&mut self.out);
        }
        illume::render::draw_scene(&mut self.gl, std::hint::black_box(self.scene));
        self.gl.exchange_frame(&mut self.out);
        std::hint::black_box(&self.out);
        start.elapsed().as_secs_f64() * 1e3
    }
}

/// The median ms/frame of `frames` frames through the GL context ([`GlTimer`]).
fn time_gl(scene: &Scene, frames: u32) -> f64 {
    let mut timer = GlTimer::new(scene);
    median((0..frames.max(1)).map(|_| timer.frame()).collect())
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// The median ms/frame of `frames` renders of `scene` with `options`, after one warm-up ([`IllumeTimer`]).
///
/// With `options.threads` set, the frames run in the renderer's own pool of that many
/// threads, built at the warm-up frame, before the clock starts.
pub fn time_illume(scene: &Scene, options: &RenderOptions, frames: u32) -> f64 {
    let mut timer = IllumeTimer::new(scene, *options);
    median((0..frames.max(1)).map(|_| timer.frame()).collect())
}

/// illume (default kernel) and Mesa frame by frame, alternately, so that both see the same
/// load on a shared machine: the median of the per-pair ratios `mesa / illume`.
fn time_alternating(scene: &Scene, frames: u32) -> anyhow::Result<f64> {
    let mut illume = IllumeTimer::new(scene, RenderOptions::default());
    let mut mesa = MesaTimer::new(scene)?;
    let mut ratios = Vec::new();
    for i in 0..frames.max(1) {
        // Alternate which goes first, so neither always follows the other.
        let (a, b) = if i % 2 == 0 {
            let a = illume.frame();
            (a, mesa.frame(scene)?)
        } else {
            let b = mesa.frame(scene)?;
            (illume.frame(), b)
        };
        ratios.push(b / a);
    }
    Ok(median(ratios))
}

fn triangles(scene: &Scene) -> usize {
    scene.objects.iter().map(|o| o.mesh.triangles.len()).sum()
}

fn parse(text: &str) -> anyhow::Result<Scene> {
    illume::scene::parse(text, Path::new("bench.toml")).map_err(|e| anyhow::anyhow!("{e}"))
}

/// What `cargo xtask bench` was asked for.
pub struct Options {
    /// Frames timed per measurement (the median is reported).
    pub frames: u32,
    /// Also print the scaling tables.
    pub scaling: bool,
    /// Only measure the peak memory of the 4K dense frame.
    pub memory: bool,
    /// Only the scenes whose file name contains this.
    pub only: Option<String>,
    /// Time Mesa beside illume.
    pub mesa: bool,
    /// Also time the floors of each scene ([`limit`]).
    pub limit: bool,
    /// Also time frames after idle gaps ([`gap`]).
    pub gap: bool,
    /// Only time the C programs of `benches/c/` on both libGLs ([`c_abi`]).
    pub c_abi: bool,
}

/// The `bench` task.
pub fn run(root: &Path, opts: &Options) -> anyhow::Result<()> {
    let &Options {
        frames,
        scaling,
        memory,
        ..
    } = opts;
    if opts.c_abi {
        println!("Machine: {}.", machine());
        return c_abi::table(root, frames, 3);
    }
    let dir = root.join("benches/scenes");
    if memory {
        let mut scene = crate::render::load_scene(&dir.join("dense.toml"), Some(3840), Some(2160))?;
        scene.output.width = 3840;
        let frame = illume::render::render(&scene);
        let status =
            std::fs::read_to_string("/proc/self/status").context("reading /proc/self/status")?;
        let peak = status
            .lines()
            .find(|l| l.starts_with("VmHWM:"))
            .context("no VmHWM in /proc/self/status")?;
        println!(
            "dense.toml at {}x{} ({} triangles): peak resident memory {}",
            frame.width,
            frame.height,
            triangles(&scene),
            peak.trim_start_matches("VmHWM:").trim()
        );
        return Ok(());
    }
    let mut paths: Vec<_> = std::fs::read_dir(&dir)
        .with_context(|| format!("reading {}", dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .filter(|p| {
            opts.only.as_deref().is_none_or(|f| {
                p.file_name()
                    .is_some_and(|n| n.to_string_lossy().contains(f))
            })
        })
        .collect();
    paths.sort();
    // Which interface the Mesa contexts go through (OSMesa, or EGL where it is gone).
    let backend = illume_mesa::MesaContext::new(1, 1, illume_mesa::ColorFormat::Rgba8)
        .map_or("no Mesa", |m| m.backend().name());
    println!("Machine: {}.", machine());
    println!(
        "{} threads, median of {frames} frames after a warm-up; Mesa through {backend} (llvmpipe), glFinish per frame.\n\
         Speed-up: llvmpipe's median over illume's, each timed {frames} frames in a row; alternating frames:\n\
         the median ratio of {frames} illume/llvmpipe frame pairs timed back to back (the same machine load, caches shared).\n",
        std::thread::available_parallelism().map_or(1, |n| n.get())
    );
    if opts.mesa {
        println!(
            "| scene | size | triangles | illume ms/frame | illume through Gl | illume general | llvmpipe ms/frame | speed-up | speed-up through Gl | speed-up, alternating frames |"
        );
        println!("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|");
    } else {
        println!(
            "| scene | size | triangles | illume ms/frame | illume through Gl | illume general |"
        );
        println!("|---|---|---:|---:|---:|---:|");
    }
    for path in &paths {
        let scene = crate::render::load_scene(path, None, None)?;
        let name = path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        // Steady state: each renderer's frames in a row (its caches warm), illume first.
        let fast = time_illume(&scene, &RenderOptions::default(), frames);
        let (mesa, alternating) = if opts.mesa {
            let mut timer = MesaTimer::new(&scene)?;
            let mesa = median(
                (0..frames.max(1))
                    .map(|_| timer.frame(&scene))
                    .collect::<anyhow::Result<_>>()?,
            );
            drop(timer);
            (mesa, time_alternating(&scene, frames)?)
        } else {
            (f64::NAN, f64::NAN)
        };
        let general = time_illume(
            &scene,
            &RenderOptions {
                threads: None,
                kernel: Kernel::General,
            },
            frames,
        );
        let through_gl = time_gl(&scene, frames);
        let (w, h, t) = (scene.output.width, scene.output.height, triangles(&scene));
        if opts.mesa {
            println!(
                "| {name} | {w}x{h} | {t} | {fast:.1} | {through_gl:.1} | {general:.1} | {mesa:.1} | {:.1}x | {:.1}x | {alternating:.1}x |",
                mesa / fast,
                mesa / through_gl,
            );
        } else {
            println!("| {name} | {w}x{h} | {t} | {fast:.1} | {through_gl:.1} | {general:.1} |");
        }
    }
    if opts.limit {
        limit_table(&paths, frames)?;
    }
    if opts.gap {
        println!(
            "\nIdle gaps (`--gap`, see xtask/src/bench/gap.rs): ms/frame through the GL context after each gap \
             (minor page faults in the frame), and an empty broadcast on a rayon pool of the same size after each gap, ms.\n\n{}",
            gap::header()
        );
        for path in &paths {
            let scene = crate::render::load_scene(path, None, None)?;
            let name = path
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_default();
            println!("{}", gap::row(&name, &scene, frames));
        }
    }
    if scaling {
        scaling_tables(&dir, frames)?;
    }
    Ok(())
}

/// The `--limit` table: each scene's frame (the first column's timing) against its floors.
fn limit_table(paths: &[std::path::PathBuf], frames: u32) -> anyhow::Result<()> {
    println!(
        "\nFloors (`--limit`, ms/frame on all cores; see xtask/src/bench/limit.rs): memory = clear, one colour and depth\n\
         write per pixel, copy-out; arithmetic = the lane lighting kernel over the points the frame shades;\n\
         set-up = vertex transform and triangle set-up of every draw, no rasterization.\n\n\
         | scene | illume ms/frame | memory | arithmetic | points shaded | set-up | floor | frame / floor |\n\
         |---|---:|---:|---:|---:|---:|---:|---:|"
    );
    for path in paths {
        let scene = crate::render::load_scene(path, None, None)?;
        let name = path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        let f = limit::floors(&scene, frames);
        let frame = time_illume(&scene, &RenderOptions::default(), frames);
        println!(
            "| {name} | {frame:.1} | {:.2} | {:.2} | {} | {:.2} | {:.2} | {:.1}x |",
            f.memory,
            f.arithmetic,
            f.points,
            f.setup,
            f.sum(),
            frame / f.sum()
        );
    }
    Ok(())
}

fn scaling_tables(dir: &Path, frames: u32) -> anyhow::Result<()> {
    let all = RenderOptions::default();
    println!(
        "\nResolution (phong-spot.toml):\n\n| size | pixels | ms/frame | ns/pixel |\n|---|---:|---:|---:|"
    );
    for (w, h) in [
        (320, 240),
        (640, 480),
        (1280, 720),
        (1920, 1080),
        (3840, 2160),
    ] {
        let scene = crate::render::load_scene(&dir.join("phong-spot.toml"), Some(w), Some(h))?;
        let ms = time_illume(&scene, &all, frames);
        let px = f64::from(w * h);
        println!("| {w}x{h} | {px} | {ms:.2} | {:.1} |", ms * 1e6 / px);
    }
    println!(
        "\nTriangle count (a Gouraud sphere filling the 1920x1080 frame):\n\n| triangles | ms/frame | ns/triangle |\n|---:|---:|---:|"
    );
    for (slices, stacks) in [(32, 16), (100, 50), (320, 160), (1024, 512)] {
        let scene = parse(&format!(
            "[output]\nwidth = 1920\nheight = 1080\n[camera]\neye = [0.0, 0.0, 4.0]\ncenter = [0.0, 0.0, 0.0]\n\
             perspective = {{ fovy = 40.0, near = 1.0, far = 20.0 }}\n[[light]]\nid = 0\nposition = [-1.0, 1.0, 1.0, 0.0]\n\
             specular = [1.0, 1.0, 1.0, 1.0]\n[[object]]\nmesh = {{ shape = \"sphere\", radius = 1.3, slices = {slices}, stacks = {stacks} }}\n\
             material = {{ specular = [0.8, 0.8, 0.8, 1.0], shininess = 60.0 }}\n"
        ))?;
        let ms = time_illume(&scene, &all, frames);
        let n = triangles(&scene);
        println!("| {n} | {ms:.2} | {:.0} |", ms * 1e6 / n as f64);
    }
    println!(
        "\nLights (positional, phong sphere and floor at 1920x1080):\n\n| lights | ms/frame |\n|---:|---:|"
    );
    for n in 1..=8u32 {
        let mut text = String::from(
            "[output]\nwidth = 1920\nheight = 1080\n[camera]\neye = [0.0, 4.0, 6.0]\ncenter = [0.0, 0.5, 0.0]\n\
             perspective = { fovy = 45.0, near = 1.0, far = 40.0 }\n",
        );
        for i in 0..n {
            let a = f64::from(i) * std::f64::consts::TAU / 8.0;
            text += &format!(
                "[[light]]\nid = {i}\nposition = [{:.3}, 3.0, {:.3}, 1.0]\ndiffuse = [0.2, 0.2, 0.2, 1.0]\nspecular = [0.3, 0.3, 0.3, 1.0]\n",
                3.0 * a.cos(),
                3.0 * a.sin()
            );
        }
        text += "[[object]]\nmesh = { shape = \"plane\", size = 12.0, divisions = 4 }\nshading = \"phong\"\n\
                 material = { specular = [0.5, 0.5, 0.5, 1.0], shininess = 20.0 }\n\
                 [[object]]\nmesh = { shape = \"sphere\", radius = 1.2, slices = 64, stacks = 32 }\n\
                 transform = [{ translate = [0.0, 1.2, 0.0] }]\nshading = \"phong\"\n\
                 material = { specular = [1.0, 1.0, 1.0, 1.0], shininess = 50.0 }\n";
        let scene = parse(&text)?;
        println!("| {n} | {:.2} |", time_illume(&scene, &all, frames));
    }
    println!(
        "\nThreads (every bench scene):\n\n| scene | 1 thread ms | 2 threads ms | speed-up |\n|---|---:|---:|---:|"
    );
    let mut paths: Vec<_> = std::fs::read_dir(dir)?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    paths.sort();
    for path in &paths {
        let scene = crate::render::load_scene(path, None, None)?;
        let t = |n| {
            time_illume(
                &scene,
                &RenderOptions {
                    threads: Some(n),
                    kernel: Kernel::default(),
                },
                frames,
            )
        };
        let (one, two) = (t(1), t(2));
        let name = path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        println!("| {name} | {one:.1} | {two:.1} | {:.2}x |", one / two);
    }
    Ok(())
}

/// The CPU (the first `model name` of `/proc/cpuinfo`, where there is one) and the
/// vector width the lane types were compiled for: `wide`'s 16 lanes are one AVX-512
/// register, two AVX2 registers or four SSE2 ones, which changes every speed-up (the
/// README's tables name the machine they were measured on).
fn machine() -> String {
    let model = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|info| {
            info.lines()
                .find_map(|l| l.strip_prefix("model name"))
                .map(|l| l.trim_start_matches([' ', '\t', ':']).trim().to_string())
        })
        .unwrap_or_else(|| "unknown CPU".to_string());
    let lanes = if cfg!(target_feature = "avx512f") {
        "lanes compiled for AVX-512 (one register per 16 lanes)"
    } else if cfg!(target_feature = "avx2") {
        "lanes compiled for AVX2 (two registers per 16 lanes)"
    } else if cfg!(target_arch = "x86_64") {
        "lanes compiled for SSE2 (four registers per 16 lanes)"
    } else {
        "lanes compiled for this target's own vectors"
    };
    format!("{model}, {lanes}")
}
