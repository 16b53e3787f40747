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
//! - a shadow's `casters` may not list one object twice;
//! - (issue 19) mesh paths must resolve inside the scene file's folder unless
//!   [`LoadOptions::allowed_dirs`] widens it; at most [`MAX_SHADOW_RECEIVERS`] objects
//!   receive shadows; light and material colour components are at most
//!   [`MAX_COLOR_COMPONENT`]; a positional light with all three attenuations 0, a
//!   positional light farther than [`MAX_LIGHT_DISTANCE`] (or with a denormal `w`) and a
//!   spot direction outside [`MIN_DIRECTION_COMPONENT`]..=[`MAX_DIRECTION_COMPONENT`] are
//!   refused, each with a message saying why; OBJ files are at most [`MAX_OBJ_BYTES`].
//! - Error reports quote at most a window of the offending line, and lists of names at
//!   most ten names ("and 99,990 more").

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
    load_with(path, &LoadOptions::default())
}

/// Reads a scene file like [`load`], with `options` (which folders mesh files may come
/// from, how much memory the meshes may take).
pub fn load_with(path: &Path, options: &LoadOptions) -> Result<Scene, SceneError> {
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
    parse_with(&text, path, options)
}

/// How a scene's meshes are loaded ([`load_with`], [`parse_with`]); the default is what
/// [`load`] and [`parse`] use.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct LoadOptions {
    /// Folders besides the scene file's own whose files `mesh = { obj = ... }` may name.
    ///
    /// By default a mesh path must resolve (symbolic links followed) inside the scene
    /// file's folder, so that a shared or downloaded scene cannot make the renderer read,
    /// or quote in an error, a file elsewhere (`/etc/shadow`, `../../secrets`). A path
    /// outside every allowed folder is refused, naming the field and this rule, before the
    /// file is opened.
    pub allowed_dirs: Vec<std::path::PathBuf>,
    /// The bytes all meshes together may take ([`MESH_BYTES_PER_VERTEX`],
    /// [`MESH_BYTES_PER_TRIANGLE`]); `None`: no limit. Shapes are checked against it from
    /// their parameters before they are built ([`Shape::mesh_bytes_bound`]), OBJ files as
    /// they are parsed ([`illume_mesh::obj::parse_limited`]).
    pub mesh_budget: Option<u64>,
}

/// Bytes a loaded mesh keeps per vertex: its position and normal (three f32 each).
pub const MESH_BYTES_PER_VERTEX: u64 = 24;
/// Bytes a loaded mesh keeps per triangle: three u32 indices.
pub const MESH_BYTES_PER_TRIANGLE: u64 = 12;

/// The largest OBJ file read: 256 MiB, refused from its size before it is read (the
/// 2-million-triangle grid of the robustness tests is 33 MB).
pub const MAX_OBJ_BYTES: u64 = 256 << 20;

/// The most objects that may receive shadows in one scene: 127. Each receiver is tagged in
/// the low seven bits of the 8-bit stencil buffer (the eighth marks shadowed pixels), as in
/// the Mesa backend, which refuses more; an eighth bit of tags would make receiver 128's
/// tag collide with receiver 0's.
pub const MAX_SHADOW_RECEIVERS: usize = 127;

/// The largest light or material colour component: 1e6. GL accepts any value; but the lit
/// colour is clamped to 1, so a factor this large only turns rounding differences (a dot
/// product of 1e-7 against 0) into whole levels: with a diffuse of 1e30 illume and Mesa
/// were 15 to 102 levels apart on average.
pub const MAX_COLOR_COMPONENT: f32 = 1e6;

/// The farthest a positional light may be from the origin, in each coordinate of
/// `(x/w, y/w, z/w)`: 1e15, so that its squared distance (1e30) stays within f32. A light
/// with `w = 1e-45` is refused; use `w = 0` for a light at infinity.
pub const MAX_LIGHT_DISTANCE: f32 = 1e15;

/// A spot direction's largest component must be at least this in magnitude (1e-18), so
/// that its squared length is a normal f32 and normalising it is exact enough; a denormal
/// direction is refused.
pub const MIN_DIRECTION_COMPONENT: f32 = 1e-18;
/// ... and at most this (1e18), so that its squared length does not overflow.
pub const MAX_DIRECTION_COMPONENT: f32 = 1e18;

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
/// use illume_scene::{parse, LightSpace, Projection};
///
/// let scene = parse(
///     "[[light]]\nid = 1\nframe = \"eye\"\nspot_cutoff = 30\n",
///     Path::new("lamp.toml"),
/// )
/// .unwrap();
/// assert_eq!(scene.output.width, 640);
/// assert_eq!(scene.lights[0].frame, LightSpace::Eye);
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
    parse::parse_scene(text, path, &LoadOptions::default())
}

/// [`parse`] with `options` (see [`LoadOptions`]).
pub fn parse_with(text: &str, path: &Path, options: &LoadOptions) -> Result<Scene, SceneError> {
    parse::parse_scene(text, path, options)
}

#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
