//! illume's scene files: the data model of a scene, parsing and validation of
//! the TOML format (`shared/scene-format.md`), and mesh loading.

mod model;

pub use model::*;

// CONTRACT (the scene helper fills in; signatures are fixed):

/// An error in a scene file, naming the file, line, column and field.
#[derive(Debug)]
pub struct SceneError {
    /// The rendered message.
    pub message: String,
}

/// Reads, parses and validates a scene file; OBJ meshes are read relative to it.
pub fn load(path: &std::path::Path) -> Result<Scene, SceneError> {
    let _ = path;
    todo!("scene helper")
}

/// Parses and validates scene text; `path` names it in messages and anchors relative OBJ paths.
pub fn parse(text: &str, path: &std::path::Path) -> Result<Scene, SceneError> {
    let _ = (text, path);
    todo!("scene helper")
}
