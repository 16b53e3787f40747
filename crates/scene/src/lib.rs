//! illume's scene files: the data model of a scene, parsing and validation of
//! the TOML format (`shared/scene-format.md`), and mesh loading.
//!
//! Conventions:
//! - [`load`] is the only function that reads the scene file; [`parse`] takes its text
//!   (and its path, for messages and for OBJ files, which are read relative to the
//!   scene file's directory).
//! - A successful parse is a [`Scene`] with every default applied (GL's, as listed in
//!   the format), every range checked (GL's `GL_INVALID_VALUE` cases and the format's
//!   own rules) and every name resolved to an index.
//! - Any error is a [`SceneError`] whose message reads `FILE:LINE:COLUMN: FIELD: REASON`,
//!   lines and columns 1-based, `FIELD` the dotted path (`light[1].spot_cutoff`, arrays
//!   counted from 0 in file order), `REASON` saying what was expected and what was found.
//!   Only the first error is reported.
//! - Numbers: integers are accepted wherever a float is needed; floats are never accepted
//!   for integers. NaN and infinities (TOML's `nan`, `inf`) are refused everywhere.
//! - `up` counts as parallel to `center - eye` when `|up x (center - eye)| <= 1e-6 |up| |center - eye|`
//!   (computed in f64), which includes a zero `up`.
//! - A light's `frame = "eye"` or `"world"` always means the camera or the world, even if
//!   an object has that name.
//! - [`catalogue`] lists a directory's scene files (recursively, sorted, with flat names
//!   for reference images); it reads directories only, never the files.
//!
//! Additions to the format (documented here and in the crate README):
//! - shape parameters and their defaults are those of [`Shape`];
//! - `[camera] perspective` fields left out take the default projection's values
//!   (fovy 60, near 0.1, far 100); `ortho` and `frustum` need all six fields;
//! - `object.color` components must be >= 0, like material colours; shadow colours too;
//! - a shadow's `casters` may not list one object twice.

mod catalogue;
mod error;
mod model;
mod parse;
mod shape;

pub use catalogue::{CatalogueEntry, catalogue};
pub use error::{ErrorKind, SceneError};
pub use model::*;
pub use shape::{MAX_SEGMENTS, MAX_TEAPOT_SUBDIVISIONS, Shape};

use std::path::Path;

/// Reads, parses and validates a scene file; OBJ meshes are read relative to it.
///
/// Equivalent to `parse(&std::fs::read_to_string(path)?, path)`, with a read failure
/// reported as an [`ErrorKind::Io`] error naming the file.
///
/// ```
/// let error = illume_scene::load(std::path::Path::new("no/such/scene.toml")).unwrap_err();
/// assert_eq!(error.kind, illume_scene::ErrorKind::Io);
/// assert!(error.message.starts_with("no/such/scene.toml: cannot read"));
/// ```
pub fn load(path: &Path) -> Result<Scene, SceneError> {
    let meta = std::fs::metadata(path).map_err(|e| SceneError::io(path, &e))?;
    let refuse = |why: String| SceneError::io(path, &std::io::Error::other(why));
    if !meta.is_file() {
        let what = if meta.is_dir() {
            "a directory"
        } else {
            "a device, pipe or socket"
        };
        return Err(refuse(format!("not a regular file ({what})")));
    }
    if meta.len() > MAX_SCENE_BYTES {
        return Err(refuse(format!(
            "{} bytes is more than a scene file may have ({MAX_SCENE_BYTES}); meshes belong in OBJ files",
            meta.len()
        )));
    }
    let text = std::fs::read_to_string(path).map_err(|e| SceneError::io(path, &e))?;
    parse(&text, path)
}

/// The largest scene file [`load`] reads: 16 MiB (scene files are a few kilobytes; a
/// larger one is almost certainly the wrong file, and is refused before it is read).
pub const MAX_SCENE_BYTES: u64 = 16 << 20;

/// Parses and validates scene text; `path` names it in messages and anchors relative OBJ paths.
///
/// Every field of `scene-format.md` takes GL's default when left out; see the crate
/// documentation for the conventions and [`SceneError`] for the messages.
///
/// ```
/// use std::path::Path;
/// use illume_scene::{parse, Frame, Projection};
///
/// let scene = parse(
///     "[[light]]\nid = 1\nframe = \"eye\"\nspot_cutoff = 30\n",
///     Path::new("lamp.toml"),
/// )
/// .unwrap();
/// assert_eq!(scene.output.width, 640);
/// assert_eq!(scene.lights[0].frame, Frame::Eye);
/// assert_eq!(scene.lights[0].light.spot_cutoff, 30.0);
/// assert_eq!(scene.camera.projection, Projection::Perspective { fovy: 60.0, near: 0.1, far: 100.0 });
///
/// let error = parse("[[light]]\nid = 1\nspot_cutoff = 95\n", Path::new("lamp.toml")).unwrap_err();
/// assert_eq!(
///     error.message,
///     "lamp.toml:3:15: light[0].spot_cutoff: expected 0..=90 or 180 (degrees), found an integer `95`"
/// );
/// ```
pub fn parse(text: &str, path: &Path) -> Result<Scene, SceneError> {
    parse::parse_scene(text, path)
}

#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
