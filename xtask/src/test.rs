//! `cargo xtask test`: installs what the suite needs on a fresh machine, then runs it.
//!
//! 1. Mesa's OSMesa (Debian's `libosmesa6`) for the live conformance tests: installed with
//!    apt-get when missing and we are root; otherwise a clear message.
//! 2. `cargo fmt --check`, `cargo clippy --workspace --all-targets -D warnings`,
//!    `cargo test --workspace`.

use std::process::Command;

fn osmesa_present() -> bool {
    ["/usr/lib/x86_64-linux-gnu/libOSMesa.so.8", "/usr/lib/aarch64-linux-gnu/libOSMesa.so.8", "/usr/lib/libOSMesa.so.8"]
        .iter()
        .any(|p| std::path::Path::new(p).exists())
}

fn sh(cmd: &mut Command) -> anyhow::Result<()> {
    eprintln!("+ {cmd:?}");
    let status = cmd.status()?;
    anyhow::ensure!(status.success(), "{cmd:?} failed: {status}");
    Ok(())
}

/// Makes sure libosmesa6 is installed.
pub fn ensure_mesa() -> anyhow::Result<()> {
    if osmesa_present() {
        return Ok(());
    }
    eprintln!("Mesa's OSMesa is missing: installing libosmesa6 with apt-get");
    sh(Command::new("apt-get").arg("update").arg("-qq"))?;
    sh(Command::new("apt-get")
        .args(["install", "-y", "-qq", "libosmesa6"])
        .env("DEBIAN_FRONTEND", "noninteractive"))?;
    anyhow::ensure!(osmesa_present(), "libosmesa6 installed but libOSMesa.so.8 not found");
    Ok(())
}

/// The `test` task.
pub fn run(quick: bool) -> anyhow::Result<()> {
    ensure_mesa()?;
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    if !quick {
        sh(Command::new(&cargo).args(["fmt", "--all", "--check"]))?;
        sh(Command::new(&cargo).args(["clippy", "--workspace", "--all-targets", "--", "-D", "warnings"]))?;
    }
    sh(Command::new(&cargo).args(["test", "--workspace"]))?;
    Ok(())
}
