//! `bench --c-abi`: what a C program pays, the same binary on illume's libGL and on
//! Mesa's.
//!
//! Each program of `benches/c/` (a bench scene as a GL 1.x program draws it: client
//! arrays and `glDrawElements`, or `glBegin`/`glEnd` and `glutSolidTeapot`) is compiled
//! once with gcc against the system's Mesa and freeglut (`-lglut -lGLU -lGL`), then run
//! unchanged in alternating rounds: on illume (`LD_LIBRARY_PATH=target/capi`, built by
//! [`crate::capi::run`], off-screen: no `DISPLAY`) and on Mesa (llvmpipe, under an Xvfb
//! of its own, the program's window 1920x1080). The program times its own frames
//! (`benches/c/bench.h`: clear, draw, `glFinish`, `glReadPixels` of the frame; the swap
//! after the clock) and prints the median; each side's column is the median of its
//! rounds, the speed-up the median of the per-round ratios. Each run's renderer string
//! is checked, so that a library not found cannot time Mesa twice.

use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{Context as _, bail, ensure};

/// Compiles every `benches/c/*.c` into `out/`, sorted by name: `(name, binary)`.
fn compile(root: &Path, out: &Path) -> anyhow::Result<Vec<(String, PathBuf)>> {
    let dir = root.join("benches/c");
    let mut sources: Vec<PathBuf> = std::fs::read_dir(&dir)
        .with_context(|| format!("reading {}", dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "c"))
        .collect();
    sources.sort();
    std::fs::create_dir_all(out).with_context(|| format!("{}", out.display()))?;
    let mut programs = Vec::new();
    for source in sources {
        let name = source
            .file_stem()
            .context("a file name")?
            .to_string_lossy()
            .into_owned();
        let binary = out.join(&name);
        let result = Command::new("gcc")
            .args(["-std=c99", "-O2", "-Wall", "-Wextra", "-Werror", "-o"])
            .arg(&binary)
            .arg(&source)
            .args(["-lglut", "-lGLU", "-lGL", "-lm"])
            .output()
            .context("running gcc (cargo xtask test installs it, with freeglut's headers)")?;
        ensure!(
            result.status.success(),
            "gcc {}: {}",
            source.display(),
            String::from_utf8_lossy(&result.stderr)
        );
        programs.push((name, binary));
    }
    ensure!(!programs.is_empty(), "no C programs in {}", dir.display());
    Ok(programs)
}

/// The milliseconds per frame a program printed, checking that `renderer` drew it.
fn parse(stdout: &str, renderer: &str) -> anyhow::Result<f64> {
    let line = stdout
        .lines()
        .find(|l| l.contains(" ms/frame"))
        .with_context(|| format!("no \"ms/frame\" in the program's output {stdout:?}"))?;
    let (name, rest) = line
        .split_once(": ")
        .with_context(|| format!("no renderer in {line:?}"))?;
    ensure!(
        name.contains(renderer),
        "the frame was drawn by {name:?}, not {renderer}"
    );
    let ms = rest.split(' ').next().unwrap_or_default();
    ms.parse()
        .with_context(|| format!("{ms:?} in {line:?} is not a number"))
}

/// Runs `binary frames` with `envs` set and `DISPLAY` removed unless given.
fn run(binary: &Path, frames: u32, envs: &[(&str, &str)]) -> anyhow::Result<String> {
    let mut command = Command::new(binary);
    command
        .arg(frames.to_string())
        .env_remove("DISPLAY")
        .env_remove("LD_LIBRARY_PATH");
    for (k, v) in envs {
        command.env(k, v);
    }
    let out = command
        .output()
        .with_context(|| format!("running {}", binary.display()))?;
    if !out.status.success() {
        bail!(
            "{} {frames}: {}; {}",
            binary.display(),
            out.status,
            String::from_utf8_lossy(&out.stderr)
        );
    }
    Ok(String::from_utf8_lossy(&out.stdout).into_owned())
}

/// The `--c-abi` table: `rounds` alternating rounds of `frames` frames per program.
pub fn table(root: &Path, frames: u32, rounds: u32) -> anyhow::Result<()> {
    let capi = root.join("target/capi");
    crate::capi::run(&capi)?;
    let programs = compile(root, &root.join("target/bench-c"))?;
    // Mesa's side needs an X server: say so, rather than panic in `Display`.
    let xvfb = Command::new("Xvfb").arg("-help").output();
    ensure!(
        xvfb.is_ok(),
        "bench --c-abi runs Mesa's side under Xvfb, which is not installed (apt-get install xvfb; \
         cargo xtask test installs it)"
    );
    let display = illume_testkit::xvfb::Display::with_screen(1920, 1080);
    let lib = capi.to_string_lossy().into_owned();
    println!(
        "\nC programs (`--c-abi`, benches/c/): the same binary on illume's libGL (target/capi, off-screen) and on\n\
         Mesa's (llvmpipe, Xvfb); each prints the median of {frames} frames (clear, draw, glFinish, glReadPixels);\n\
         median of {rounds} alternating rounds, speed-up the median per-round ratio.\n\n\
         | program | illume ms/frame | llvmpipe ms/frame | speed-up |\n|---|---:|---:|---:|"
    );
    for (name, binary) in &programs {
        let (mut ours, mut mesa, mut ratios) = (Vec::new(), Vec::new(), Vec::new());
        for _ in 0..rounds {
            let a = parse(
                &run(binary, frames, &[("LD_LIBRARY_PATH", &lib)])?,
                "illume",
            )?;
            let b = parse(
                &run(binary, frames, &[("DISPLAY", display.name())])?,
                "llvmpipe",
            )?;
            ours.push(a);
            mesa.push(b);
            ratios.push(b / a);
        }
        println!(
            "| {name} | {:.1} | {:.1} | {:.1}x |",
            super::median(ours),
            super::median(mesa),
            super::median(ratios)
        );
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parse_reads_the_time_and_checks_the_renderer() {
        let out = "illume (CPU, fixed function): 28.531 ms/frame (median of 30; min 27.210)\n";
        assert_eq!(parse(out, "illume").ok(), Some(28.531));
        assert!(parse(out, "llvmpipe").is_err(), "another renderer");
        assert!(parse("no time here\n", "illume").is_err());
        assert!(parse("illume: fast ms/frame\n", "illume").is_err());
    }
}
