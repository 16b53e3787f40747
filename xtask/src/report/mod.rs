//! `cargo xtask report -o DIR`: what each shading and lighting approximation costs and saves.
//!
//! Principles:
//!
//! 1. **One reference per mesh.** Every variant is compared with the same mesh drawn with
//!    phong shading and `Lighting::eval_f64` per pixel (exact f64 formulas, true
//!    normalisation, exact `pow`) at the same resolution. All variants go through the same
//!    rasterizer ([`drive`]), so coverage is identical and the error is shading error only.
//!    (The varyings themselves are interpolated in f32 by the rasterizer in every variant,
//!    the reference included; f64 starts at the lighting equation.)
//! 2. **Unrounded errors** ([`metrics`]): final colour x 255 before rounding, both sides,
//!    over the covered pixels; plus the largest difference of the rounded 8-bit frames.
//! 3. **Measured time**: one thread, the median of `--runs` frames after one warm-up frame
//!    (which is also the frame measured for error), the whole frame (vertex work, setup,
//!    rasterization, shading).
//! 4. **Everything written**: `report.md`, `speed-vs-error.png`, and every reference and
//!    variant image under `images/`.

pub mod approx;
pub mod drive;
pub mod metrics;
pub mod plot;
pub mod scenes;
pub mod stability;

use std::fmt::Write as _;
use std::path::Path;
use std::time::Instant;

use self::approx::{PowApprox, RsqrtApprox};
use anyhow::Context as _;
use illume::material::SpecularModel;
use illume::render::{Kernel, RenderOptions, Renderer};

use drive::{Capture, Interp, PreparedScene, Shading};
use metrics::Errors;
use scenes::{SCENES, SceneSpec};

/// One measured row of the table.
#[derive(Clone, Debug)]
pub struct Row {
    /// Scene name.
    pub scene: &'static str,
    /// What is compared (`"shading"`, `"pow"`, ...).
    pub group: &'static str,
    /// Variant label.
    pub variant: String,
    /// Tessellation label.
    pub mesh: String,
    /// Triangles drawn.
    pub triangles: usize,
    /// Median ms per frame.
    pub ms: f64,
    /// Errors against the reference of the same mesh.
    pub errors: Errors,
}

/// Options of one report run.
#[derive(Clone, Debug)]
pub struct Options {
    /// Timed frames per variant (after one warm-up).
    pub runs: usize,
    /// Only scenes whose name contains this.
    pub filter: Option<String>,
    /// Override the scenes' 512x512 (tests use small frames).
    pub size: Option<u32>,
    /// Write the images (variants and references).
    pub images: bool,
}

/// Median of `runs` timings of `f`, in ms.
fn time_ms(runs: usize, mut f: impl FnMut()) -> f64 {
    let mut t: Vec<f64> = (0..runs.max(1))
        .map(|_| {
            let start = Instant::now();
            f();
            start.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    t.sort_by(f64::total_cmp);
    t[t.len() / 2]
}

fn slug(s: &str) -> String {
    s.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() {
                c.to_ascii_lowercase()
            } else {
                '-'
            }
        })
        .collect::<String>()
        .split('-')
        .filter(|p| !p.is_empty())
        .collect::<Vec<_>>()
        .join("-")
}

fn save(dir: &Path, name: &str, c: &Capture, opts: &Options) -> anyhow::Result<()> {
    if !opts.images {
        return Ok(());
    }
    let (w, h) = (c.fb.width(), c.fb.height());
    let img = image::RgbaImage::from_raw(w, h, c.fb.to_rgba8_top_down()).context("frame size")?;
    let path = dir.join(format!("{}.png", slug(name)));
    img.save(&path)
        .with_context(|| format!("writing {}", path.display()))
}

/// A reference capture from an f64 colour buffer (for writing the reference image with
/// its own, f64, rounding rather than the f32 one the framebuffer did).
fn reference_png(dir: &Path, c: &Capture, opts: &Options) -> anyhow::Result<()> {
    if !opts.images {
        return Ok(());
    }
    let (w, h) = (c.fb.width(), c.fb.height());
    let mut bytes = Vec::with_capacity((w * h * 4) as usize);
    for y in (0..h).rev() {
        for x in 0..w {
            let p = c.color[(y * w + x) as usize];
            for k in p {
                bytes.push((k.clamp(0.0, 1.0) * 255.0).round_ties_even() as u8);
            }
            bytes.push(255);
        }
    }
    let img = image::RgbaImage::from_raw(w, h, bytes).context("frame size")?;
    let path = dir.join("reference.png");
    img.save(&path)
        .with_context(|| format!("writing {}", path.display()))
}

/// The measurements of one scene at one tessellation.
struct Bench<'a> {
    spec: &'a SceneSpec,
    prepared: PreparedScene,
    mesh: String,
    reference: Capture,
    dir: std::path::PathBuf,
}

impl Bench<'_> {
    fn run(
        &self,
        group: &'static str,
        variant: &str,
        shading: &Shading,
        opts: &Options,
    ) -> anyhow::Result<Row> {
        let capture = drive::draw(&self.prepared, shading);
        let ms = time_ms(opts.runs, || {
            std::hint::black_box(drive::draw(&self.prepared, shading));
        });
        save(
            &self.dir,
            &format!("{}-{variant}", self.mesh),
            &capture,
            opts,
        )?;
        Ok(self.row(
            group,
            variant,
            ms,
            metrics::compare(&self.reference, &capture),
        ))
    }

    fn row(&self, group: &'static str, variant: &str, ms: f64, errors: Errors) -> Row {
        Row {
            scene: self.spec.name,
            group,
            variant: variant.to_string(),
            mesh: self.mesh.clone(),
            triangles: self.prepared.triangles,
            ms,
            errors,
        }
    }
}

/// Everything the report measured.
pub struct Measured {
    /// The table.
    pub rows: Vec<Row>,
    /// Per scene: the fitted reflection exponent ratio `k` (`s_reflect = s_half / k`) and
    /// the mean error it leaves.
    pub fits: Vec<(&'static str, f32, f64)>,
    /// Per scene: whether our phong f32 frame equals `illume_render::Renderer`'s (general kernel) byte for byte.
    pub same_as_render: Vec<(&'static str, bool)>,
}

/// The candidate ratios for `s_reflect = s_half / k`.
const FIT_RATIOS: [f32; 13] = [
    1.0, 1.5, 2.0, 2.5, 3.0, 3.25, 3.5, 3.75, 4.0, 4.25, 4.5, 5.0, 6.0,
];

/// Measures every scene and variant.
pub fn measure(root: &Path, out: &Path, opts: &Options) -> anyhow::Result<Measured> {
    let mut rows = Vec::new();
    let mut fits = Vec::new();
    let mut same_as_render = Vec::new();
    for spec in SCENES {
        if let Some(f) = &opts.filter
            && !spec.name.contains(f.as_str())
        {
            continue;
        }
        eprintln!("report: {} ...", spec.name);
        for level in 0..spec.levels.len() {
            let mut scene = spec.load(root, level)?;
            if let Some(s) = opts.size {
                scene.output.width = s;
                scene.output.height = s;
            }
            let prepared = PreparedScene::new(&scene);
            let dir = out.join("images").join(spec.name);
            std::fs::create_dir_all(&dir).with_context(|| format!("creating {}", dir.display()))?;
            let mesh = spec.level_label(level);
            let reference = drive::draw(&prepared, &Shading::reference());
            let bench = Bench {
                spec,
                prepared,
                mesh: mesh.clone(),
                reference,
                dir: dir.clone(),
            };
            if level == spec.default_level {
                reference_png(&dir, &bench.reference, opts)?;
            }
            for (name, interp) in [
                ("flat", Interp::Flat),
                ("gouraud", Interp::Gouraud),
                ("phong", Interp::Phong),
            ] {
                let shading = Shading {
                    interp,
                    ..Shading::phong()
                };
                rows.push(bench.run("shading", name, &shading, opts)?);
            }
            if level != spec.default_level {
                continue;
            }
            let reference_ms = time_ms(opts.runs, || {
                std::hint::black_box(drive::draw(&bench.prepared, &Shading::reference()));
            });
            rows.push(bench.row(
                "precision",
                "phong f64 (the reference)",
                reference_ms,
                metrics::compare(&bench.reference, &bench.reference),
            ));

            // Specular model: the seed's reflection term, as is and with a fitted exponent.
            let reflection = |scale: f32| Shading {
                specular: SpecularModel::Reflection,
                shininess_scale: scale,
                ..Shading::phong()
            };
            rows.push(bench.run("specular", "reflection (r.v)^s", &reflection(1.0), opts)?);
            let (k, err) = FIT_RATIOS
                .iter()
                .map(|&k| {
                    let c = drive::draw(&bench.prepared, &reflection(1.0 / k));
                    (k, metrics::compare(&bench.reference, &c).mean)
                })
                .min_by(|a, b| a.1.total_cmp(&b.1))
                .unwrap_or((1.0, f64::NAN));
            fits.push((spec.name, k, err));
            rows.push(bench.run(
                "specular",
                &format!("reflection (r.v)^(s/{k}) (fitted)"),
                &reflection(1.0 / k),
                opts,
            )?);

            if spec.local_viewer {
                let infinite = Shading {
                    local_viewer: Some(false),
                    ..Shading::phong()
                };
                rows.push(bench.run("viewer", "infinite viewer", &infinite, opts)?);
            }

            let approx = |pow, rsqrt| Shading {
                pow,
                rsqrt,
                ..Shading::phong()
            };
            rows.push(bench.run(
                "pow",
                "pow: powf via eval_approx",
                &Shading {
                    generic: true,
                    ..Shading::phong()
                },
                opts,
            )?);
            for (name, pow) in [
                ("pow: table 256", PowApprox::Table { size: 256 }),
                ("pow: table 4096", PowApprox::Table { size: 4096 }),
                ("pow: Schlick", PowApprox::Schlick),
                ("pow: exp2/log2 deg 3", PowApprox::Exp2Log2 { degree: 3 }),
                ("pow: exp2/log2 deg 5", PowApprox::Exp2Log2 { degree: 5 }),
            ] {
                rows.push(bench.run("pow", name, &approx(pow, RsqrtApprox::Exact), opts)?);
            }
            rows.push(bench.run(
                "rsqrt",
                "rsqrt: Newton once",
                &approx(PowApprox::Exact, RsqrtApprox::NewtonOnce),
                opts,
            )?);
            rows.push(bench.run(
                "rsqrt",
                "rsqrt: Newton thrice",
                &approx(PowApprox::Exact, RsqrtApprox::NewtonThrice),
                opts,
            )?);
            rows.push(bench.run(
                "rsqrt",
                "table 256 + Newton rsqrt",
                &approx(PowApprox::Table { size: 256 }, RsqrtApprox::NewtonOnce),
                opts,
            )?);
            rows.push(bench.run(
                "shading",
                "gouraud + table 256 + Newton",
                &Shading {
                    interp: Interp::Gouraud,
                    ..approx(PowApprox::Table { size: 256 }, RsqrtApprox::NewtonOnce)
                },
                opts,
            )?);

            // The pipeline itself, both kernels, one thread, rounded to 8 bits.
            let ours = drive::draw(&bench.prepared, &Shading::phong());
            for (name, kernel) in [
                ("Renderer: general kernel", Kernel::General),
                ("Renderer: specialised kernel", Kernel::Specialised),
                ("Renderer: lane kernel", Kernel::Lanes),
            ] {
                let options = RenderOptions {
                    threads: Some(1),
                    kernel,
                };
                let mut renderer = Renderer::new(options);
                let frame = renderer.render(&scene).clone();
                // One renderer for every run (its one-thread pool made at the first frame).
                let ms = time_ms(opts.runs, || {
                    std::hint::black_box(renderer.render(&scene));
                });
                let mut gl_order = Vec::with_capacity(frame.pixels.len());
                let w = frame.width as usize;
                for row in frame.pixels.chunks_exact(w).rev() {
                    gl_order.extend_from_slice(row);
                }
                if kernel == Kernel::General {
                    same_as_render.push((spec.name, ours.fb.color() == gl_order.as_slice()));
                }
                rows.push(bench.row(
                    "kernel",
                    name,
                    ms,
                    metrics::compare_rgba8(&bench.reference, &gl_order),
                ));
            }
        }
    }
    Ok(Measured {
        rows,
        fits,
        same_as_render,
    })
}

fn fmt_psnr(p: f64) -> String {
    if p.is_finite() {
        format!("{p:.1}")
    } else {
        "inf".to_string()
    }
}

/// The markdown table of `rows`.
pub fn table(rows: &[Row]) -> String {
    let mut s = String::from(
        "| scene | group | variant | mesh | triangles | ms/frame | max err | mean err | PSNR dB | within 1 | max 8-bit |\n\
         |---|---|---|---|---:|---:|---:|---:|---:|---:|---:|\n",
    );
    for r in rows {
        let e = &r.errors;
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {:.2} | {:.3} | {:.4} | {} | {:.2}% | {} |",
            r.scene,
            r.group,
            r.variant,
            r.mesh,
            r.triangles,
            r.ms,
            e.max,
            e.mean,
            fmt_psnr(e.psnr),
            e.within_one * 100.0,
            e.max_rounded
        );
    }
    s
}

/// Headline findings computed from the rows.
pub fn findings(m: &Measured) -> String {
    let mut s = String::new();
    let find = |scene: &str, variant: &str| {
        m.rows
            .iter()
            .find(|r| r.scene == scene && r.variant == variant)
    };
    let mut scenes: Vec<&str> = Vec::new();
    for r in &m.rows {
        if !scenes.contains(&r.scene) {
            scenes.push(r.scene);
        }
    }
    for scene in &scenes {
        let _ = writeln!(s, "- **{scene}**:");
        let phong = find(scene, "phong f64 (the reference)").and_then(|_| {
            SCENES
                .iter()
                .find(|sp| sp.name == *scene)
                .map(|sp| sp.level_label(sp.default_level))
        });
        let phong_row = m
            .rows
            .iter()
            .find(|r| r.scene == *scene && r.variant == "phong" && Some(&r.mesh) == phong.as_ref());
        let gouraud: Vec<&Row> = m
            .rows
            .iter()
            .filter(|r| r.scene == *scene && r.variant == "gouraud")
            .collect();
        if let (Some(p), Some(first)) = (phong_row, gouraud.first()) {
            let good = gouraud.iter().find(|g| g.errors.within_one >= 0.99);
            let _ = match good {
                Some(g) => writeln!(
                    s,
                    "  Gouraud needs mesh {} ({} triangles, {:.2} ms) to put 99% of pixels within \
                     1 level of per-pixel f64 lighting (max error {:.1}); phong f32 at {} costs \
                     {:.2} ms with max error {:.3}. Coarsest Gouraud ({}): max error {:.1}, mean {:.2}.",
                    g.mesh,
                    g.triangles,
                    g.ms,
                    g.errors.max,
                    p.mesh,
                    p.ms,
                    p.errors.max,
                    first.mesh,
                    first.errors.max,
                    first.errors.mean
                ),
                None => writeln!(
                    s,
                    "  no Gouraud mesh tried puts 99% of pixels within 1 level (finest {}: {:.1}% \
                     within, max error {:.1}); phong f32 at {} costs {:.2} ms with max error {:.3}.",
                    gouraud.last().map_or("-", |g| g.mesh.as_str()),
                    gouraud.last().map_or(0.0, |g| g.errors.within_one * 100.0),
                    gouraud.last().map_or(0.0, |g| g.errors.max),
                    p.mesh,
                    p.ms,
                    p.errors.max
                ),
            };
        }
        if let (Some(p), Some(r)) = (phong_row, find(scene, "phong f64 (the reference)")) {
            let _ = writeln!(
                s,
                "  f32 against f64: max error {:.4} levels, f64 costs {:.2}x the time.",
                p.errors.max,
                r.ms / p.ms
            );
        }
        if let Some(&(_, k, err)) = m.fits.iter().find(|f| f.0 == *scene) {
            let plain = find(scene, "reflection (r.v)^s").map_or(f64::NAN, |r| r.errors.mean);
            let _ = writeln!(
                s,
                "  reflection term: mean error {plain:.2} at the same exponent, {err:.2} with the \
                 fitted s_reflect = s_half / {k}."
            );
        }
        if let Some(p) = find(scene, "pow: powf via eval_approx") {
            let mut parts = Vec::new();
            for r in m.rows.iter().filter(|r| {
                r.scene == *scene
                    && (r.group == "pow" || r.group == "rsqrt")
                    && r.variant != p.variant
            }) {
                parts.push(format!(
                    "{} {:.2}x time, max {:.1}",
                    r.variant,
                    r.ms / p.ms,
                    r.errors.max
                ));
            }
            let _ = writeln!(
                s,
                "  against powf through the same code ({:.2} ms): {}.",
                p.ms,
                parts.join("; ")
            );
        }
        if let (Some(g), Some(k)) = (
            find(scene, "Renderer: general kernel"),
            find(scene, "Renderer: specialised kernel"),
        ) {
            let _ = writeln!(
                s,
                "  kernels (illume_render::Renderer, one thread): general {:.2} ms, specialised \
                 {:.2} ms ({:.2}x), the same error (max 8-bit {} and {}).",
                g.ms,
                k.ms,
                g.ms / k.ms,
                g.errors.max_rounded,
                k.errors.max_rounded
            );
        }
        if let Some(r) = find(scene, "infinite viewer") {
            let _ = writeln!(
                s,
                "  infinite viewer on a local-viewer scene: max error {:.1}, mean {:.2}, {:.1}% within 1 level.",
                r.errors.max,
                r.errors.mean,
                r.errors.within_one * 100.0
            );
        }
    }
    s
}

/// The stability section's table.
pub fn stability_table(cases: &[stability::HardCase]) -> String {
    let mut s = String::from(
        "| case | samples | max \\|f32 - f64\\| (levels) | samples > 1 level | what the code does |\n\
         |---|---:|---:|---:|---|\n",
    );
    for c in cases {
        let _ = writeln!(
            s,
            "| {} | {} | {:.2e} | {} | {} |",
            c.name.replace('|', "\\|"),
            c.samples,
            c.max_error,
            c.over_one,
            c.rule.replace('|', "\\|")
        );
    }
    s
}

/// `cargo xtask report -o DIR`.
pub fn run(root: &Path, out: &Path, opts: &Options) -> anyhow::Result<()> {
    let start = Instant::now();
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    let m = measure(root, out, opts)?;
    let cases = stability::cases();
    let points: Vec<plot::Point> = m
        .rows
        .iter()
        .map(|r| plot::Point {
            scene: r.scene.to_string(),
            label: format!("{} {}", r.variant, r.mesh),
            ms: r.ms,
            error: r.errors.mean,
        })
        .collect();
    plot::draw(&points, &out.join("speed-vs-error.png"), 1200, 800)?;

    let mut md = String::new();
    let _ = writeln!(md, "# Speed against error\n");
    let _ = writeln!(
        md,
        "Written by `cargo xtask report -o {}` in {:.0} s. Each variant is drawn at the \
         scene's size (512x512) on one thread; ms/frame is the median of {} frames after a \
         warm-up. Errors are against the same mesh drawn with phong shading and the f64 \
         lighting equation per pixel (exact formulas, true normalisation, exact pow), in \
         8-bit levels, *before rounding* (final colour x 255 on both sides), over the \
         covered pixels and the three colour channels: max, mean, PSNR \
         `10 log10(255^2 / MSE)`, and the share of pixels whose worst channel is within 1 \
         level. `max 8-bit` is the largest difference once both are rounded to 8 bits. \
         Images: `images/SCENE/`.\n",
        out.display(),
        start.elapsed().as_secs_f64(),
        opts.runs
    );
    let _ = writeln!(md, "![time against error](speed-vs-error.png)\n");
    let _ = writeln!(md, "Scenes (`report/scenes/`):\n");
    for spec in SCENES {
        let levels: Vec<String> = (0..spec.levels.len())
            .map(|l| spec.level_label(l))
            .collect();
        let _ = writeln!(
            md,
            "- `{}`: {}; meshes {} (the file's: {}).",
            spec.name,
            spec.about,
            levels.join(", "),
            spec.level_label(spec.default_level)
        );
    }
    md.push('\n');
    let _ = writeln!(md, "## Findings\n\n{}", findings(&m));
    let _ = writeln!(
        md,
        "The `kernel` rows time an `illume_render::Renderer` on one thread, with the general \
         kernel (`Lighting::eval` per pixel) and the specialised one; their output is the 8-bit \
         frame, so their error includes the half-level rounding. Our own driver's phong f32 \
         frame equals the `Renderer`'s byte for byte: {}.\n",
        m.same_as_render
            .iter()
            .map(|(s, same)| format!("{s} {}", if *same { "yes" } else { "NO" }))
            .collect::<Vec<_>>()
            .join(", ")
    );
    let _ = writeln!(md, "## Table\n\n{}", table(&m.rows));
    let _ = writeln!(
        md,
        "## Numerical stability (GL-REFERENCE.md section 7)\n\n\
         `Lighting::eval` (f32) against `Lighting::eval_f64` on the same inputs, widened.\n\n{}",
        stability_table(&cases)
    );
    let path = out.join("report.md");
    std::fs::write(&path, md).with_context(|| format!("writing {}", path.display()))?;
    eprintln!(
        "report: {} rows in {:.1} s -> {}",
        m.rows.len(),
        start.elapsed().as_secs_f64(),
        path.display()
    );
    Ok(())
}

#[cfg(test)]
mod tests;
