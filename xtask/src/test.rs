//! `cargo xtask test`: installs what the suite needs on a fresh machine, then runs it.
//!
//! 1. Mesa for the live conformance tests (illume-mesa: OSMesa, Debian's `libosmesa6`, or
//!    Mesa's EGL where OSMesa is gone), Debian's `chromium` for the gallery page test, and
//!    for the recorder's C programs (`cargo xtask code`; `xtask/src/code/tests.rs`)
//!    freeglut's and GLU's headers (`libglut-dev`, `libglu1-mesa-dev`) and `xvfb` with
//!    `xauth` for a real GLX window, and for the viewer's tests (`crates/cli/tests/view.rs`:
//!    `illume view` under Xvfb) the libraries minifb loads at run time, libX11 and
//!    libXcursor (`libx11-6`, `libxcursor1`): installed with apt-get when missing
//!    (`libosmesa6` when neither Mesa library is there).
//! 2. `cargo fmt --check`, `cargo clippy --workspace --all-targets -D warnings`,
//!    `cargo doc --workspace --no-deps` with warnings denied, `cargo test --workspace`.

use std::process::Command;

fn present(library: &str) -> bool {
    [
        "/usr/lib/x86_64-linux-gnu",
        "/usr/lib/aarch64-linux-gnu",
        "/usr/lib",
    ]
    .iter()
    .any(|dir| std::path::Path::new(dir).join(library).exists())
}

/// OSMesa, or Mesa's EGL (which illume-mesa falls back to).
fn mesa_present() -> bool {
    present("libOSMesa.so.8") || (present("libEGL.so.1") && present("libEGL_mesa.so.0"))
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

/// The packages the recorder's C tests need, each with a file that shows it is installed.
const C_PROGRAM_PACKAGES: [(&str, &str); 4] = [
    ("libglut-dev", "/usr/include/GL/glut.h"),
    ("libglu1-mesa-dev", "/usr/include/GL/glu.h"),
    ("xvfb", "/usr/bin/xvfb-run"),
    ("xauth", "/usr/bin/xauth"),
];

/// The libraries the viewer's window (minifb) loads at run time, each with its package;
/// its tests also need `xvfb` (in [`C_PROGRAM_PACKAGES`]).
const VIEWER_LIBRARIES: [(&str, &str); 2] = [
    ("libx11-6", "libX11.so.6"),
    ("libxcursor1", "libXcursor.so.1"),
];

/// Makes sure the Debian packages the tests need (libosmesa6, chromium, and those of
/// [`C_PROGRAM_PACKAGES`] and [`VIEWER_LIBRARIES`]) are installed.
pub fn ensure_packages() -> anyhow::Result<()> {
    let mut missing = Vec::new();
    if !mesa_present() {
        missing.push("libosmesa6");
    }
    if !chromium_present() {
        missing.push("chromium");
    }
    for (package, file) in C_PROGRAM_PACKAGES {
        if !std::path::Path::new(file).exists() {
            missing.push(package);
        }
    }
    for (package, library) in VIEWER_LIBRARIES {
        if !present(library) {
            missing.push(package);
        }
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
        mesa_present(),
        "libosmesa6 installed but libOSMesa.so.8 not found"
    );
    anyhow::ensure!(
        chromium_present(),
        "chromium installed but /usr/bin/chromium not found"
    );
    for (package, file) in C_PROGRAM_PACKAGES {
        anyhow::ensure!(
            std::path::Path::new(file).exists(),
            "{package} installed but {file} not found"
        );
    }
    for (package, library) in VIEWER_LIBRARIES {
        anyhow::ensure!(
            present(library),
            "{package} installed but {library} not found"
        );
    }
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
