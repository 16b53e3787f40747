//! `illume`: render a scene file, view it in a window, print its GL program as C.
//!
//! `cargo install --path crates/cli` installs it. The commands are [`illume_cli::Command`],
//! the same that `cargo xtask` runs.

use clap::Parser as _;

/// The command line (its description is the package's).
#[derive(clap::Parser)]
#[command(name = "illume", version, about)]
struct Cli {
    #[command(subcommand)]
    command: illume_cli::Command,
}

fn main() -> std::process::ExitCode {
    illume_cli::main_with(|| Cli::parse().command.run())
}
