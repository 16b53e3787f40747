//! `cargo xtask test`: installs what the suite needs on a fresh machine, then runs it.
//!
//! 1. Mesa's OSMesa (Debian's `libosmesa6`) for the live conformance tests, and Debian's
//!    `chromium` for the gallery page test: installed with apt-get when missing.
//! 2. `cargo fmt --check`, `cargo clippy --workspace --all-targets -D warnings`,
//!    `cargo doc --workspace --no-deps` with warnings denied, `cargo test --workspace`.

use std::process::Command;

fn osmesa_present() -> bool {
    [
        "/usr/lib/x86_64-linux-gnu/libOSMesa.so.8",
        "/usr/lib/aarch64-linux-gnu/libOSMesa.so.8",
        "/usr/lib/libOSMesa.so.8",
    ]
    .iter()
    .any(|p| std::path::Path::new(p).exists())
}

fn sh(cmd: &mut Command) -> anyhow::Result<()> {
    eprintln!("+ {cmd:?}");
    let status = cmd.status()?;
    anyhow::ensure!(status.success(), "{cmd:?} failed: {status}");
    Ok(())
}

fn chromium_present() -> bool {
    std::path::Path::new("/usr/bin/chromium").exists()
}

/// Makes sure the Debian packages the tests need (libosmesa6, chromium) are installed.
pub fn ensure_packages() -> anyhow::Result<()> {
    let mut missing = Vec::new();
    if !osmesa_present() {
        missing.push("libosmesa6");
    }
    if !chromium_present() {
        missing.push("chromium");
    }
    if missing.is_empty() {
        return Ok(());
    }
    eprintln!(
        "installing what the tests need with apt-get: {}",
        missing.join(" ")
    );
    sh(Command::new("apt-get").arg("update").arg("-qq"))?;
    sh(Command::new("apt-get")
        .args(["install", "-y", "-qq"])
        .args(&missing)
        .env("DEBIAN_FRONTEND", "noninteractive"))?;
    anyhow::ensure!(
        osmesa_present(),
        "libosmesa6 installed but libOSMesa.so.8 not found"
    );
    anyhow::ensure!(
        chromium_present(),
        "chromium installed but /usr/bin/chromium not found"
    );
    Ok(())
}

/// The `test` task.
pub fn run(quick: bool) -> anyhow::Result<()> {
    ensure_packages()?;
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    if !quick {
        sh(Command::new(&cargo).args(["fmt", "--all", "--check"]))?;
        sh(Command::new(&cargo).args([
            "clippy",
            "--workspace",
            "--all-targets",
            "--",
            "-D",
            "warnings",
        ]))?;
    }
    if !quick {
        // Every public item documented, no broken intra-doc links.
        sh(Command::new(&cargo)
            .args(["doc", "--workspace", "--no-deps"])
            .env("RUSTDOCFLAGS", "-D warnings"))?;
    }
    sh(Command::new(&cargo).args(["test", "--workspace"]))?;
    Ok(())
}
