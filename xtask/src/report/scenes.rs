//! The report's scenes (`report/scenes/*.toml`) and their tessellation ladders.
//!
//! A tessellation level rewrites the named object's `mesh` parameters in the scene file's
//! TOML before parsing it, so the file stays the one description of the scene.

use std::path::{Path, PathBuf};

use anyhow::Context as _;
use illume::scene::Scene;

/// One tessellation level: `mesh` parameters of the varied object.
pub type Level = &'static [(&'static str, i64)];

/// A report scene: its file, the object whose mesh is varied and the levels tried.
#[derive(Clone, Copy, Debug)]
pub struct SceneSpec {
    /// Short name (file stem), used for images and the table.
    pub name: &'static str,
    /// What the scene is for.
    pub about: &'static str,
    /// Index of the `[[object]]` whose mesh is varied.
    pub object: usize,
    /// The levels, coarse to fine.
    pub levels: &'static [Level],
    /// The level the scene file itself has (used for every other variant).
    pub default_level: usize,
    /// Whether the scene is the local-viewer one (the viewer variants run there).
    pub local_viewer: bool,
}

const SPHERE: &[Level] = &[
    &[("slices", 8), ("stacks", 4)],
    &[("slices", 16), ("stacks", 8)],
    &[("slices", 32), ("stacks", 16)],
    &[("slices", 64), ("stacks", 32)],
    &[("slices", 128), ("stacks", 64)],
];

/// The scenes of the report, in table order.
pub const SCENES: &[SceneSpec] = &[
    SceneSpec {
        name: "seed-teapot",
        about: "the seed's blue teapot, shininess 50",
        object: 0,
        levels: &[
            &[("subdivisions", 2)],
            &[("subdivisions", 4)],
            &[("subdivisions", 8)],
            &[("subdivisions", 16)],
            &[("subdivisions", 32)],
        ],
        default_level: 2,
        local_viewer: false,
    },
    SceneSpec {
        name: "sphere-spot",
        about: "shininess-128 sphere under a 12-degree spotlight",
        object: 0,
        levels: SPHERE,
        default_level: 2,
        local_viewer: false,
    },
    SceneSpec {
        name: "floor-spot",
        about: "coarse floor under a spotlight between its vertices",
        object: 0,
        levels: &[
            &[("divisions", 1)],
            &[("divisions", 2)],
            &[("divisions", 8)],
            &[("divisions", 32)],
            &[("divisions", 128)],
        ],
        default_level: 1,
        local_viewer: false,
    },
    SceneSpec {
        name: "many-lights",
        about: "eight lights (points, spots, directional) on a shiny sphere",
        object: 0,
        levels: SPHERE,
        default_level: 2,
        local_viewer: false,
    },
    SceneSpec {
        name: "local-viewer",
        about: "local viewer over a wide shiny floor and a sphere",
        object: 0,
        levels: &[
            &[("divisions", 4)],
            &[("divisions", 16)],
            &[("divisions", 64)],
        ],
        default_level: 1,
        local_viewer: true,
    },
];

impl SceneSpec {
    /// `report/scenes/NAME.toml` under `root`.
    pub fn path(&self, root: &Path) -> PathBuf {
        root.join("report/scenes")
            .join(format!("{}.toml", self.name))
    }

    /// A short label of a level: `"32x16"`, `"8"`.
    pub fn level_label(&self, level: usize) -> String {
        self.levels[level]
            .iter()
            .map(|(_, v)| v.to_string())
            .collect::<Vec<_>>()
            .join("x")
    }

    /// The scene at tessellation `level`.
    pub fn load(&self, root: &Path, level: usize) -> anyhow::Result<Scene> {
        let path = self.path(root);
        let text = std::fs::read_to_string(&path)
            .with_context(|| format!("reading {}", path.display()))?;
        let text = with_mesh_parameters(&text, self.object, self.levels[level])
            .with_context(|| format!("{}: object {}", path.display(), self.object))?;
        illume::scene::parse(&text, &path).map_err(crate::render::scene_error)
    }
}

/// The scene text with `object[index].mesh.KEY = VALUE` for each parameter.
pub fn with_mesh_parameters(text: &str, index: usize, params: Level) -> anyhow::Result<String> {
    let mut doc: toml::Table = toml::from_str(text).context("parsing the scene as TOML")?;
    let object = doc
        .get_mut("object")
        .and_then(|o| o.as_array_mut())
        .and_then(|a| a.get_mut(index))
        .context("no such [[object]]")?;
    let mesh = object
        .get_mut("mesh")
        .and_then(|m| m.as_table_mut())
        .context("the object has no `mesh = { shape = ... }` table")?;
    for &(key, value) in params {
        mesh.insert(key.to_string(), toml::Value::Integer(value));
    }
    Ok(toml::to_string(&doc)?)
}
