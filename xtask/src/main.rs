//! illume's developer tasks (`cargo xtask <task>`).

mod mesa;

use std::path::PathBuf;

use anyhow::Context as _;
use clap::{Parser, Subcommand};

#[derive(Parser)]
#[command(name = "cargo xtask", about = "illume's developer tasks")]
struct Cli {
    #[command(subcommand)]
    task: Task,
}

#[derive(Subcommand)]
enum Task {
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
    },
    /// Write the table of Mesa's per-vertex lit colours that illume-material's tests compare against.
    MesaLit {
        /// The JSON file to write.
        #[arg(short, long, default_value = "crates/material/tests/data/mesa-lit.json")]
        output: PathBuf,
        /// How many random cases.
        #[arg(long, default_value_t = 2000)]
        cases: usize,
    },
}

fn main() -> std::process::ExitCode {
    match run(Cli::parse()) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            std::process::ExitCode::FAILURE
        }
    }
}

fn run(cli: Cli) -> anyhow::Result<()> {
    match cli.task {
        Task::Mesa { scene, output, width, height } => {
            let mut s = illume::scene::load(&scene).map_err(|e| anyhow::anyhow!("{}", e.message))?;
            if let Some(w) = width {
                s.output.width = w;
            }
            if let Some(h) = height {
                s.output.height = h;
            }
            let img = mesa::render_scene(&s)?;
            img.save(&output).with_context(|| format!("writing {}", output.display()))?;
            Ok(())
        }
        Task::MesaLit { output, cases } => mesa::write_lit_table(&output, cases),
    }
}
