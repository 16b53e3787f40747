//! `cargo xtask capi [-o DIR]`: builds illume-capi in release and writes `DIR` (default
//! `target/capi/`) with the names the dynamic loader looks for: `libGL.so.1` (the
//! library, whose soname it is) and `libGLU.so.1`, `libglut.so.3.12`, `libglut.so.3` as
//! symbolic links to it. A GLUT program built with `gcc prog.c -lglut -lGLU -lGL` then
//! runs on illume with `LD_LIBRARY_PATH=DIR ./prog`.
//!
//! Links, not copies: the loader opens each name, finds the same file (device and
//! inode) already loaded and maps it once, so GL, GLU and GLUT share one state (see
//! crates/capi/README.md).

use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::Context as _;

/// The names beside `libGL.so.1`, as Debian 12's programs ask for them (`readelf -d`).
pub const LINKS: [&str; 3] = ["libGLU.so.1", "libglut.so.3.12", "libglut.so.3"];

/// Writes `dir` from the built library `lib`: `libGL.so.1` (replaced whole, so that a
/// running program keeps its mapping) and the links of [`LINKS`].
pub fn install(lib: &Path, dir: &Path) -> anyhow::Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("{}", dir.display()))?;
    let target = dir.join("libGL.so.1");
    let partial = dir.join(".libGL.so.1.partial");
    std::fs::copy(lib, &partial)
        .with_context(|| format!("copying {} to {}", lib.display(), partial.display()))?;
    std::fs::rename(&partial, &target).with_context(|| format!("{}", target.display()))?;
    for name in LINKS {
        let link = dir.join(name);
        let _ = std::fs::remove_file(&link);
        std::os::unix::fs::symlink("libGL.so.1", &link)
            .with_context(|| format!("linking {}", link.display()))?;
    }
    Ok(())
}

/// The `capi` task: `cargo build --release -p illume-capi`, then [`install`] into `out`.
pub fn run(out: &Path) -> anyhow::Result<()> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let output = Command::new(&cargo)
        .args([
            "build",
            "--release",
            "-p",
            "illume-capi",
            "--message-format=json-render-diagnostics",
        ])
        .stderr(std::process::Stdio::inherit())
        .output()
        .context("running cargo build")?;
    anyhow::ensure!(
        output.status.success(),
        "cargo build -p illume-capi failed: {}",
        output.status
    );
    let lib = built_library(&String::from_utf8_lossy(&output.stdout))
        .context("cargo build reported no libillume_capi.so")?;
    install(&lib, out)?;
    eprintln!(
        "{}: libGL.so.1 (from {}), {}",
        out.display(),
        lib.display(),
        LINKS.join(", ")
    );
    Ok(())
}

/// The cdylib among cargo's JSON messages.
fn built_library(messages: &str) -> Option<PathBuf> {
    messages
        .lines()
        .filter_map(|l| serde_json::from_str::<serde_json::Value>(l).ok())
        .filter(|m| m["reason"] == "compiler-artifact" && m["target"]["name"] == "illume_capi")
        .flat_map(|m| {
            m["filenames"]
                .as_array()
                .cloned()
                .unwrap_or_default()
                .into_iter()
                .filter_map(|f| f.as_str().map(PathBuf::from))
        })
        .find(|f| f.extension().is_some_and(|e| e == "so"))
}
