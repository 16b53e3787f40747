//! The scene catalogue: every scene file under a directory, with a flat name for each.
//!
//! The conformance test (`tests/conformance.rs`), `cargo xtask bless` and
//! `cargo xtask gallery` all list the catalogue through [`catalogue`], so they agree on
//! which scenes exist and what their reference images are called.

use std::io;
use std::path::{Path, PathBuf};

/// One scene of the catalogue: its flat name and its path.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub struct CatalogueEntry {
    /// The path relative to the catalogue directory, without the `.toml` extension, with
    /// each `/` replaced by `--`: `examples/gallery/shininess/s10.toml` under `examples/`
    /// is `gallery--shininess--s10`. Reference images are `tests/reference/NAME.png`.
    pub name: String,
    /// The scene file: the catalogue directory joined with the relative path.
    pub path: PathBuf,
}

/// Lists every `*.toml` file under `dir`, recursively, sorted by name.
///
/// `name = relative_path_without_extension.replace('/', "--")` (see
/// [`CatalogueEntry::name`]); the list is sorted by that name, so sub-directories sort
/// among the files by their own name. Hidden entries (names starting with `.`) are
/// skipped. Symbolic links are followed. A directory that cannot be read, or a file name
/// that is not valid UTF-8, is an error.
///
/// ```
/// let dir = std::env::temp_dir().join(format!("illume-catalogue-doc-{}", std::process::id()));
/// std::fs::create_dir_all(dir.join("gallery/shininess")).unwrap();
/// std::fs::write(dir.join("seed.toml"), "").unwrap();
/// std::fs::write(dir.join("gallery/shininess/s10.toml"), "").unwrap();
/// std::fs::write(dir.join("gallery/shininess/notes.txt"), "").unwrap();
/// let names: Vec<String> = illume_scene::catalogue(&dir).unwrap().into_iter().map(|e| e.name).collect();
/// assert_eq!(names, ["gallery--shininess--s10", "seed"]);
/// std::fs::remove_dir_all(&dir).unwrap();
/// ```
pub fn catalogue(dir: &Path) -> io::Result<Vec<CatalogueEntry>> {
    let mut entries = Vec::new();
    walk(dir, "", &mut entries)?;
    entries.sort();
    Ok(entries)
}

/// Adds the scene files under `dir` (whose flat-name prefix is `prefix`) to `out`.
fn walk(dir: &Path, prefix: &str, out: &mut Vec<CatalogueEntry>) -> io::Result<()> {
    for entry in std::fs::read_dir(dir)? {
        let path = entry?.path();
        let file_name = path.file_name().unwrap_or_default();
        let file_name = file_name.to_str().ok_or_else(|| {
            io::Error::new(
                io::ErrorKind::InvalidData,
                format!("{}: the file name is not UTF-8", path.display()),
            )
        })?;
        if file_name.starts_with('.') {
            continue;
        }
        if path.is_dir() {
            walk(&path, &format!("{prefix}{file_name}--"), out)?;
        } else if let Some(stem) = file_name.strip_suffix(".toml") {
            out.push(CatalogueEntry {
                name: format!("{prefix}{stem}"),
                path,
            });
        }
    }
    Ok(())
}
