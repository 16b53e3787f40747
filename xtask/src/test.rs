//! `cargo xtask test`: installs what the suite needs on a fresh machine, then runs it.
//!
//! 1. Mesa for the live conformance tests (illume-mesa: OSMesa, Debian's `libosmesa6`, or
//!    Mesa's EGL where OSMesa is gone), Debian's `chromium` for the gallery page test, and
//!    for the recorder's C programs (`cargo xtask code`; `xtask/src/code/tests.rs`)
//!    freeglut's and GLU's headers (`libglut-dev`, `libglu1-mesa-dev`) and `xvfb` with
//!    `xauth` for a real GLX window, and for illume-capi's C tests `xdotool`, `x11-apps`
//!    (xwd), libX11 and libXcursor (illume's window, which the viewer's tests in
//!    `crates/cli/tests/view.rs` open too): installed with apt-get when missing
//!    (`libosmesa6` whenever OSMesa is missing and the distribution packages it: the
//!    backend tests compare OSMesa with EGL).
//!    For the browser tutor's end-to-end test (`xtask/src/tutor_tests.rs`), Node.js and
//!    npm (`nodejs`, `npm`), which install playwright-core into a cache directory; the
//!    tutor's build adds the `wasm32-unknown-unknown` target with rustup when missing.
//! 2. `cargo fmt --check`, `cargo clippy --workspace --all-targets -D warnings`,
//!    `cargo doc --workspace --no-deps` with warnings denied, `cargo test --workspace`.
//! 3. On x86-64 with AVX2 (not AVX-512): no masked store in illume's machine code
//!    ([`crate::codegen`]: they are microcode on AMD Zen 1-3).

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

/// Whether apt knows `package` (after `apt-get update`).
fn apt_offers(package: &str) -> bool {
    Command::new("apt-cache")
        .args(["show", package])
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .status()
        .is_ok_and(|s| s.success())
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

/// The packages the C tests (the recorder's, and illume-capi's in
/// `crates/capi/tests/c_programs.rs`) and the tutor's browser test need, each with a file
/// that shows it is installed: xdotool presses keys in illume's X11 window, xwd
/// (x11-apps) takes its screenshot, minifb loads libX11 and libXcursor when the window
/// opens, and Node.js with npm runs playwright-core.
const C_PROGRAM_PACKAGES: [(&str, &str); 10] = [
    ("libglut-dev", "/usr/include/GL/glut.h"),
    ("libglu1-mesa-dev", "/usr/include/GL/glu.h"),
    ("xvfb", "/usr/bin/xvfb-run"),
    ("xauth", "/usr/bin/xauth"),
    ("xdotool", "/usr/bin/xdotool"),
    ("x11-apps", "/usr/bin/xwd"),
    ("libx11-6", "libX11.so.6"),
    ("libxcursor1", "libXcursor.so.1"),
    ("nodejs", "/usr/bin/node"),
    ("npm", "/usr/bin/npm"),
];

/// Whether the file that shows a package is installed is there: an absolute path, or
/// a library's name in the system's library directories.
fn installed(file: &str) -> bool {
    if file.starts_with('/') {
        std::path::Path::new(file).exists()
    } else {
        present(file)
    }
}

/// Makes sure the Debian packages the tests need (libosmesa6, chromium, and those of
/// [`C_PROGRAM_PACKAGES`]) are installed, and the tutor's WebAssembly target.
pub fn ensure_packages() -> anyhow::Result<()> {
    let mut missing = Vec::new();
    // OSMesa whenever it is missing, even with Mesa's EGL there: illume-mesa's backend
    // tests (crates/mesa/tests/backends.rs) compare the two. Where the distribution no
    // longer packages it (Mesa 25.1 removed OSMesa), the rest of the suite runs on EGL
    // and those tests fail, saying OSMesa is missing.
    let want_osmesa = !present("libOSMesa.so.8");
    if want_osmesa {
        missing.push("libosmesa6");
    }
    if !chromium_present() {
        missing.push("chromium");
    }
    for (package, file) in C_PROGRAM_PACKAGES {
        if !installed(file) {
            missing.push(package);
        }
    }
    illume_cli::tutor::ensure_target()?;
    if missing.is_empty() {
        return Ok(());
    }
    eprintln!(
        "installing what the tests need with apt-get: {}",
        missing.join(" ")
    );
    sh(Command::new("apt-get").arg("update").arg("-qq"))?;
    if want_osmesa && !apt_offers("libosmesa6") {
        anyhow::ensure!(
            mesa_present(),
            "neither OSMesa (libosmesa6 is not packaged here) nor Mesa's EGL is installed"
        );
        eprintln!(
            "libosmesa6 is not packaged here: Mesa through EGL; the OSMesa backend tests will fail"
        );
        missing.retain(|&p| p != "libosmesa6");
    }
    sh(Command::new("apt-get")
        .args(["install", "-y", "-qq"])
        .args(&missing)
        .env("DEBIAN_FRONTEND", "noninteractive"))?;
    anyhow::ensure!(
        !missing.contains(&"libosmesa6") || present("libOSMesa.so.8"),
        "libosmesa6 installed but libOSMesa.so.8 not found"
    );
    anyhow::ensure!(
        chromium_present(),
        "chromium installed but /usr/bin/chromium not found"
    );
    for (package, file) in C_PROGRAM_PACKAGES {
        anyhow::ensure!(installed(file), "{package} installed but {file} not found");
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
    crate::codegen::check_no_masked_stores()?;
    Ok(())
}
