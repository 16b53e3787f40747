//! illume's developer tasks (`cargo xtask <task>`).

mod bench;
mod bless;
mod capi;
mod code;
mod codegen;
mod conform;
mod diff;
mod gallery;
mod mesa;
mod report;
mod test;
#[cfg(test)]
mod tutor_tests;

use std::path::PathBuf;

// The user-facing commands (render, view, code) live in illume-cli, shared with the
// `illume` binary; the developer tasks below use their scene loading and PNG writing.
use illume_cli::render;

use clap::{Parser, Subcommand};

#[derive(Parser)]
#[command(name = "cargo xtask", about = "illume's developer tasks")]
struct Cli {
    #[command(subcommand)]
    task: Task,
}

#[derive(Subcommand)]
enum Task {
    /// The user-facing commands, the same as the `illume` binary's.
    #[command(flatten)]
    User(illume_cli::Command),
    /// Render the lecture's figures (examples/gallery/) to PNGs and an index.html.
    Gallery {
        /// The directory to write (index.html and one folder per figure).
        #[arg(short, long, default_value = "target/gallery")]
        output: PathBuf,
        /// Also regenerate the README's composites in docs/gallery/.
        #[arg(long)]
        docs: bool,
        /// Then load the page in headless Chromium and check that every image loaded.
        #[arg(long)]
        check: bool,
    },
    /// Random scenes rendered by illume and by Mesa, compared (failures under target/conform/).
    Conform {
        /// The first seed.
        #[arg(long, default_value_t = 0)]
        seed: u64,
        /// How many scenes.
        #[arg(long, default_value_t = 100)]
        count: u64,
    },
    /// Compare two PNGs like the conformance tests do.
    Diff {
        /// The first picture (illume's, say).
        a: PathBuf,
        /// The second picture (Mesa's, say).
        b: PathBuf,
        /// Write a difference image here.
        #[arg(short, long)]
        output: Option<PathBuf>,
    },
    /// Time illume against Mesa's llvmpipe on benches/scenes/ (and scaling tables, peak memory).
    Bench {
        /// Frames timed per measurement (the median is reported).
        #[arg(long, default_value_t = 10)]
        frames: u32,
        /// Also print the scaling tables (resolution, triangles, lights, threads).
        #[arg(long)]
        scaling: bool,
        /// Only measure the peak memory of the dense scene at 3840x2160.
        #[arg(long)]
        memory: bool,
        /// Only the bench scenes whose file name contains this.
        #[arg(long)]
        only: Option<String>,
        /// Time illume alone (no Mesa column; for profiling illume).
        #[arg(long)]
        no_mesa: bool,
        /// Also time each scene's floors (memory, lighting arithmetic, set-up) and print its
        /// frame time as a multiple of their sum.
        #[arg(long)]
        limit: bool,
        /// Also time frames after idle gaps (asleep, and busy evicting the caches), their
        /// page faults, and the thread pool's wake-up.
        #[arg(long)]
        gap: bool,
        /// Only time the C programs of benches/c/ (one binary each) on illume's libGL and
        /// on Mesa's, in three alternating rounds.
        #[arg(long, conflicts_with_all = ["scaling", "memory", "only", "no_mesa", "limit", "gap"])]
        c_abi: bool,
    },
    /// Regenerate the reference images in tests/reference/ through Mesa.
    Bless {
        /// Only scenes whose name contains this.
        filter: Option<String>,
    },
    /// Install what the test suite needs (Mesa) and run it: fmt, clippy, cargo test.
    Test {
        /// Only `cargo test --workspace` (skip fmt and clippy).
        #[arg(long)]
        quick: bool,
    },
    /// Render a scene with Mesa's OpenGL (llvmpipe through OSMesa): the reference backend.
    Mesa {
        /// The scene file.
        scene: PathBuf,
        /// The PNG to write.
        #[arg(short, long)]
        output: PathBuf,
        /// Override `[output] width`.
        #[arg(long)]
        width: Option<u32>,
        /// Override `[output] height`.
        #[arg(long)]
        height: Option<u32>,
        /// Draw N more frames on the same context and print the time per frame (read-back
        /// included, as `render --time`); at most 10000.
        #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(0..=10_000))]
        time: Option<u32>,
    },
    /// Write the table of Mesa's per-vertex lit colours that illume-material's tests compare against.
    MesaLit {
        /// The JSON file to write.
        #[arg(
            short,
            long,
            default_value = "crates/material/tests/data/mesa-lit.json"
        )]
        output: PathBuf,
        /// How many random cases.
        #[arg(long, default_value_t = 2000)]
        cases: usize,
    },
    /// Build illume's C libraries (libGL.so.1, libGLU.so.1, libglut.so.3.12) for
    /// unmodified GLUT programs: `LD_LIBRARY_PATH=target/capi ./prog`.
    Capi {
        /// The directory to write.
        #[arg(short, long, default_value = "target/capi")]
        output: PathBuf,
    },
    /// Speed against error: time and error of each shading/lighting approximation (report.md, plot, images).
    Report {
        /// The output directory.
        #[arg(short, long, default_value = "target/report")]
        output: PathBuf,
        /// Timed frames per variant (median).
        #[arg(long, default_value_t = 5)]
        runs: usize,
        /// Only scenes whose name contains this.
        #[arg(long)]
        scene: Option<String>,
    },
}

/// Keeps freed memory in the process (glibc's `mallopt`): a frame allocates a few MB of
/// per-draw buffers (vertices, set-up triangles, bins) and frees them, and by default
/// glibc hands blocks that large back to the kernel at each free (mmap, heap trimming),
/// so every frame paid page faults and page zeroing again: 13% of the dense bench
/// scene's samples were in the kernel, 3% with this (mimalloc was tried and made it
/// worse: 24%).
#[cfg(all(target_os = "linux", target_env = "gnu"))]
fn keep_freed_memory() {
    use std::ffi::c_int;
    unsafe extern "C" {
        fn mallopt(param: c_int, value: c_int) -> c_int;
    }
    const M_TRIM_THRESHOLD: c_int = -1;
    const M_MMAP_THRESHOLD: c_int = -3;
    // SAFETY: mallopt only sets allocator parameters; it is called before any thread
    // starts. Blocks up to 32 MiB (glibc's maximum) come from the heap, which is trimmed
    // only when 1 GiB is free at its top. A rejected value leaves glibc's default.
    unsafe {
        mallopt(M_MMAP_THRESHOLD, 32 << 20);
        mallopt(M_TRIM_THRESHOLD, 1 << 30);
    }
}

#[cfg(not(all(target_os = "linux", target_env = "gnu")))]
fn keep_freed_memory() {}

fn main() -> std::process::ExitCode {
    keep_freed_memory();
    illume_cli::main_with(|| run(Cli::parse()))
}

fn run(cli: Cli) -> anyhow::Result<()> {
    match cli.task {
        Task::User(command) => command.run(),
        Task::Gallery {
            output,
            docs,
            check,
        } => gallery::run(&workspace_root(), &output, docs, check),
        Task::Conform { seed, count } => {
            conform::run(seed, count, &workspace_root().join("target/conform"))
        }
        Task::Diff { a, b, output } => diff::run(&a, &b, output.as_deref()),
        Task::Bench {
            frames,
            scaling,
            memory,
            only,
            no_mesa,
            limit,
            gap,
            c_abi,
        } => bench::run(
            &workspace_root(),
            &bench::Options {
                frames,
                scaling,
                memory,
                only,
                mesa: !no_mesa,
                limit,
                gap,
                c_abi,
            },
        ),
        Task::Bless { filter } => bless::run(&workspace_root(), filter.as_deref()),
        Task::Test { quick } => test::run(quick),
        Task::Capi { output } => capi::run(&output),
        Task::Mesa {
            scene,
            output,
            width,
            height,
            time,
        } => {
            let s = render::load_scene(&scene, width, height)?;
            let img = mesa::render_scene(&s)?;
            if let Some(n) = time.filter(|&n| n > 0) {
                let ms = mesa::time_scene(&s, n)?;
                println!(
                    "{}: {}x{}, {n} frames through Mesa's GL context: {ms:.3} ms/frame",
                    scene.display(),
                    img.width(),
                    img.height()
                );
            }
            let pixels: Vec<[u8; 4]> = img.pixels().map(|p| p.0).collect();
            render::write_png(&output, img.width(), img.height(), &pixels)
        }
        Task::MesaLit { output, cases } => mesa::write_lit_table(&output, cases),
        Task::Report {
            output,
            runs,
            scene,
        } => report::run(
            &workspace_root(),
            &output,
            &report::Options {
                runs,
                filter: scene,
                size: None,
                images: true,
            },
        ),
    }
}

/// The workspace root (xtask's parent directory).
fn workspace_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map(PathBuf::from)
        .unwrap_or_default()
}
