//! Writing `-o`: what the commands may write over, and how, so that nothing is lost or leaked.
//!
//! The rules (issue 19), each tested in `tests/robustness/cli.rs`:
//!
//! 1. **Decide before rendering.** [`Target::prepare`] looks at `-o` before any work is
//!    done and refuses what cannot or must not be written: an extension the command does
//!    not write (`-o out.jpg`), a path that is one of the command's inputs (the scene file
//!    or an OBJ file it reads, compared as files: hard links and symbolic links included),
//!    a directory, a block device, a socket, a dangling symbolic link, a folder that does
//!    not exist, and a file the user may not write (the operating system's own check: the
//!    file is opened for writing, without truncating it, before rendering).
//! 2. **Write in place, never replace.** The image is encoded in memory first; only then
//!    is the file opened. An existing regular file is truncated and written through, so it
//!    keeps its inode, its hard links, its owner and its permissions; a symbolic link is
//!    followed deliberately (its target is written, the link stays); a character device
//!    (`/dev/null`) or a FIFO is written through, never replaced by a regular file; a new
//!    file is created with `O_CREAT | O_EXCL` (it must still not exist).
//! 3. **No temporary file.** Nothing is written beside the target, so no temporary name can
//!    be too long (a 255-byte target name works) and none can be left behind; every
//!    message names the user's path as given.
//! 4. **Signals.** `SIGINT`, `SIGTERM` and `SIGHUP` (the `ctrlc` crate, chosen over a
//!    hand-written `sigaction` because the command line otherwise needs no `unsafe` for this, and over
//!    `signal-hook` because one handler thread is all we need) wait for a write in
//!    progress to finish, then end the process with status 130. Before the write nothing
//!    exists to clean up; after it, the file is complete. An interrupted run therefore
//!    leaves either the previous file or the whole new one, never a partial or stray file.
//!    (`SIGKILL` and power loss can still cut a write of an existing file short: writing in
//!    place is the price of keeping its links and permissions.)

use std::fs::OpenOptions;
use std::io::Write as _;
#[cfg(unix)]
use std::os::unix::fs::FileTypeExt as _;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use anyhow::Context as _;

/// Held while a file is being written; the signal handler takes it before exiting.
static WRITING: Mutex<()> = Mutex::new(());

/// Installs the handler for `SIGINT`, `SIGTERM` and `SIGHUP` described in the module
/// documentation (rule 4). Call once, at start-up.
pub fn install_signal_handler() -> anyhow::Result<()> {
    ctrlc::set_handler(|| {
        // Wait for a write in progress (a poisoned lock still means nobody is writing).
        let _done = WRITING.lock();
        eprintln!("error: interrupted; no file was left half-written");
        std::process::exit(130);
    })
    .context("installing the signal handler")
}

/// What `-o` leads to, checked by [`Target::prepare`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Target {
    /// A file that does not exist yet: created exclusively.
    New(PathBuf),
    /// An existing regular file (a symbolic link's target, resolved): written in place.
    Regular(PathBuf),
    /// A character device or a FIFO: written through.
    Stream(PathBuf),
}

impl Target {
    /// Checks `out` (rule 1 of the module documentation): `extensions` lists the file name
    /// extensions the command writes (compared without case; a name without extension is
    /// accepted, so `-o /dev/null` works; an empty list skips the check), `inputs` the
    /// files the command reads, which `out` must not be.
    pub fn prepare(out: &Path, extensions: &[&str], inputs: &[&Path]) -> anyhow::Result<Target> {
        // What the path is comes first: `-o scene.toml` is refused as the input it is.
        let target = Target::resolve(out, inputs)?;
        if let (Some(ext), false) = (out.extension(), extensions.is_empty()) {
            let ext = ext.to_string_lossy();
            anyhow::ensure!(
                extensions.iter().any(|e| e.eq_ignore_ascii_case(&ext)),
                "-o {}: this command writes {} files, not .{ext}; name the output *.{}",
                out.display(),
                extensions.join(", ").to_uppercase(),
                extensions[0]
            );
        }
        Ok(target)
    }

    /// [`Target::prepare`] without the extension check.
    fn resolve(out: &Path, inputs: &[&Path]) -> anyhow::Result<Target> {
        let shown = out.display();
        let cannot = |why: &str| anyhow::anyhow!("cannot write {shown}: {why}");
        let link = match std::fs::symlink_metadata(out) {
            Ok(meta) => meta,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                let dir = out
                    .parent()
                    .filter(|p| !p.as_os_str().is_empty())
                    .unwrap_or(Path::new("."));
                anyhow::ensure!(
                    dir.is_dir(),
                    cannot(&format!("the folder {} does not exist", dir.display()))
                );
                anyhow::ensure!(out.file_name().is_some(), cannot("it names no file"));
                return Ok(Target::New(out.to_path_buf()));
            }
            Err(e) => return Err(cannot(&e.to_string())),
        };
        let (meta, path) = if link.file_type().is_symlink() {
            let resolved = std::fs::canonicalize(out).map_err(|_| {
                cannot("it is a symbolic link to a file that does not exist (not followed)")
            })?;
            let meta = std::fs::metadata(&resolved).map_err(|e| cannot(&e.to_string()))?;
            (meta, resolved)
        } else {
            (link, out.to_path_buf())
        };
        let kind = meta.file_type();
        if kind.is_file() {
            for input in inputs {
                if same_file::is_same_file(&path, input).unwrap_or(false) {
                    return Err(cannot(&format!(
                        "it is the input file {}; name another output",
                        input.display()
                    )));
                }
            }
            // The operating system's own permission check, without touching the contents.
            OpenOptions::new()
                .write(true)
                .open(&path)
                .map_err(|e| cannot(&e.to_string()))?;
            return Ok(Target::Regular(path));
        }
        #[cfg(unix)]
        if kind.is_char_device() || kind.is_fifo() {
            return Ok(Target::Stream(path));
        }
        let what = if kind.is_dir() {
            "it is a directory"
        } else {
            "it is not a regular file, a character device or a FIFO (a block device or a socket is never written over)"
        };
        Err(cannot(what))
    }

    /// Writes `bytes` to the target (rule 2); `shown` is the path as the user gave it, for
    /// messages. A new file that cannot be written completely is removed again.
    pub fn write(&self, shown: &Path, bytes: &[u8]) -> anyhow::Result<()> {
        let _writing = WRITING.lock().unwrap_or_else(|e| e.into_inner());
        let context = || format!("cannot write {}", shown.display());
        match self {
            Target::New(path) => {
                let mut file = OpenOptions::new()
                    .write(true)
                    .create_new(true)
                    .open(path)
                    .with_context(context)?;
                let written = file.write_all(bytes).and_then(|()| file.flush());
                if written.is_err() {
                    drop(file);
                    let _ = std::fs::remove_file(path);
                }
                written.with_context(context)
            }
            Target::Regular(path) => {
                let mut file = OpenOptions::new()
                    .write(true)
                    .open(path)
                    .with_context(context)?;
                file.set_len(0)
                    .and_then(|()| file.write_all(bytes))
                    .and_then(|()| file.flush())
                    .with_context(context)
            }
            Target::Stream(path) => {
                let mut file = OpenOptions::new()
                    .write(true)
                    .open(path)
                    .with_context(context)?;
                file.write_all(bytes)
                    .and_then(|()| file.flush())
                    .with_context(context)
            }
        }
    }
}

/// [`Target::prepare`] then [`Target::write`]: for outputs whose bytes are already known.
pub fn write_checked(
    out: &Path,
    extensions: &[&str],
    inputs: &[&Path],
    bytes: &[u8],
) -> anyhow::Result<()> {
    Target::prepare(out, extensions, inputs)?.write(out, bytes)
}

/// `pixels` (row 0 at the top) encoded as an RGBA PNG, in memory.
pub fn encode_png(width: u32, height: u32, pixels: &[[u8; 4]]) -> anyhow::Result<Vec<u8>> {
    use image::ImageEncoder as _;
    let bytes: &[u8] = pixels.as_flattened();
    anyhow::ensure!(
        bytes.len() as u64 == u64::from(width) * u64::from(height) * 4,
        "frame buffer does not match its size"
    );
    let mut png = Vec::new();
    image::codecs::png::PngEncoder::new(&mut png)
        .write_image(bytes, width, height, image::ExtendedColorType::Rgba8)
        .context("encoding the PNG")?;
    Ok(png)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dir(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("illume-output-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn an_existing_file_keeps_its_inode_and_links() {
        use std::os::unix::fs::MetadataExt as _;
        let d = dir("inode");
        let a = d.join("a.png");
        std::fs::write(&a, b"old contents, longer than the new").unwrap();
        std::fs::hard_link(&a, d.join("b.png")).unwrap();
        let ino = std::fs::metadata(&a).unwrap().ino();
        write_checked(&a, &["png"], &[], b"new").unwrap();
        assert_eq!(std::fs::read(&a).unwrap(), b"new");
        assert_eq!(std::fs::read(d.join("b.png")).unwrap(), b"new");
        assert_eq!(std::fs::metadata(&a).unwrap().ino(), ino);
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn extensions_and_inputs_are_refused_by_name() {
        let d = dir("refuse");
        let scene = d.join("s.toml");
        std::fs::write(&scene, b"scene").unwrap();
        let e = Target::prepare(&d.join("x.jpg"), &["png"], &[]).unwrap_err();
        assert!(e.to_string().contains("writes PNG files, not .jpg"), "{e}");
        let e = Target::prepare(&scene, &[], &[&scene]).unwrap_err();
        assert!(e.to_string().contains("it is the input file"), "{e}");
        assert_eq!(std::fs::read(&scene).unwrap(), b"scene");
        assert_eq!(
            Target::prepare(&d.join("new.PNG"), &["png"], &[]).unwrap(),
            Target::New(d.join("new.PNG"))
        );
        std::fs::remove_dir_all(&d).unwrap();
    }
}
