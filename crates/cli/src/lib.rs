//! The `illume` command's implementation: `render`, `view` and `code`.
//!
//! This is an application crate, not a library of the renderer: it reads scene files,
//! writes PNG and GIF files, prints to the terminal and opens a window. The renderer's
//! library crates do no I/O (ARCHITECTURE.md); this crate is their edge, shared by two
//! binaries so that each command exists once:
//!
//! - `illume` (this crate's binary, `cargo install --path crates/cli`): the user-facing
//!   commands, [`Command`].
//! - `cargo xtask` (the developer tasks): the same [`Command`] flattened among its own
//!   tasks (bless, bench, conform, report, test, ...), so `cargo xtask render` and
//!   `illume render` are one implementation with one set of options and messages.
//!
//! Modules: [`render`] (scene loading with its error reports, the memory estimate, PNG
//! and turntable GIF), [`output`] (what `-o` may write over, and how), [`code`] (the
//! scene's GL program as C) and [`view`] (the window).

pub mod code;
pub mod output;
pub mod render;
pub mod tutor;
pub mod view;

use std::path::PathBuf;

/// The user-facing commands, as `illume` and `cargo xtask` both parse them.
#[derive(Debug, clap::Subcommand)]
pub enum Command {
    /// Render a scene file to a PNG with illume.
    Render(RenderArgs),
    /// Open a window drawing a scene file with illume; it redraws whenever the file is
    /// saved. Keys: see `view --help`.
    #[command(long_about = view::LONG_ABOUT)]
    View(ViewArgs),
    /// Print the scene's GL program as C (`code SCENE > scene.c`; build with
    /// `gcc scene.c -lglut -lGLU -lGL -lm`, run `./a.out out.ppm`).
    Code(CodeArgs),
    /// Build the browser lighting tutor as a static site (index.html, tutor.js, tutor.css,
    /// tutor.wasm; relative URLs only) from the illume sources, and with --serve serve it
    /// on 127.0.0.1.
    Tutor(TutorArgs),
}

impl Command {
    /// Runs the command.
    pub fn run(self) -> anyhow::Result<()> {
        match self {
            Command::Render(a) => render::run(
                &a.scene,
                &a.output,
                (a.width, a.height),
                a.time,
                &a.turntable,
                &a.allow_path,
            ),
            Command::View(a) => view::run(&a),
            Command::Code(a) => code::run(&a.scene, a.width, a.height),
            Command::Tutor(a) => tutor::run(&tutor::source_root()?, &a.output, a.serve, a.port),
        }
    }
}

/// The options of `tutor`.
#[derive(Debug, clap::Args)]
pub struct TutorArgs {
    /// The directory to write.
    #[arg(short, long, default_value = "target/tutor")]
    pub output: PathBuf,
    /// Then serve the site on 127.0.0.1 and print its address (until stopped).
    #[arg(long)]
    pub serve: bool,
    /// The port to serve on (0: any free one).
    #[arg(long, default_value_t = 8000)]
    pub port: u16,
}

/// The options of `render`.
#[derive(Debug, clap::Args)]
pub struct RenderArgs {
    /// The scene file.
    pub scene: PathBuf,
    /// The PNG to write (written only when the render succeeds; see `output.rs` for
    /// what may be written over).
    #[arg(short, long)]
    pub output: PathBuf,
    /// Override `[output] width`.
    #[arg(long)]
    pub width: Option<u32>,
    /// Override `[output] height`.
    #[arg(long)]
    pub height: Option<u32>,
    /// Render N more frames and print the time per frame (rendering only); at most 10000.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(0..=10_000))]
    pub time: Option<u32>,
    /// The turntable options.
    #[command(flatten)]
    pub turntable: render::Turntable,
    /// Also let the scene's meshes come from DIR (repeatable; by default mesh files
    /// must be inside the scene file's folder, symbolic links resolved).
    #[arg(long = "allow-path", value_name = "DIR")]
    pub allow_path: Vec<PathBuf>,
}

/// The options of `view`.
#[derive(Debug, clap::Args)]
pub struct ViewArgs {
    /// The scene file (watched: saving it redraws the window).
    pub scene: PathBuf,
    /// Override `[output] width` (the window's).
    #[arg(long)]
    pub width: Option<u32>,
    /// Override `[output] height`.
    #[arg(long)]
    pub height: Option<u32>,
    /// Also let the scene's meshes come from DIR (repeatable; as for `render`).
    #[arg(long = "allow-path", value_name = "DIR")]
    pub allow_path: Vec<PathBuf>,
}

/// The options of `code`.
#[derive(Debug, clap::Args)]
pub struct CodeArgs {
    /// The scene file.
    pub scene: PathBuf,
    /// Override `[output] width` (the window's).
    #[arg(long)]
    pub width: Option<u32>,
    /// Override `[output] height`.
    #[arg(long)]
    pub height: Option<u32>,
}

/// Runs a binary's commands: installs the signal handler of [`output`] (rule 4), runs
/// `run`, and prints an error as `error: MESSAGE` (with its causes) on stderr, giving the
/// exit status.
pub fn main_with(run: impl FnOnce() -> anyhow::Result<()>) -> std::process::ExitCode {
    if let Err(e) = output::install_signal_handler() {
        eprintln!("error: {e:#}");
        return std::process::ExitCode::FAILURE;
    }
    match run() {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            std::process::ExitCode::FAILURE
        }
    }
}
