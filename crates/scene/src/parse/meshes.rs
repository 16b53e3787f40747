//! Meshes: an object's `mesh` value (a shape with its parameters, or an OBJ file) and,
//! last, the meshes themselves, within the scene's memory budget. OBJ files are read
//! relative to the scene file and only from the folders allowed; identical OBJ paths and
//! identical shapes share one `Arc<Mesh>`.

use std::collections::HashMap;
use std::ops::Range;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use illume_mesh::Mesh;
use toml::de::DeValue;

use super::objects::PendingObject;
use super::values::{Ctx, Result, Table, Value, integer, join};
use crate::error::{ErrorKind, closest};
use crate::model::{MeshSource, Object};
use crate::shape::{MAX_SEGMENTS, MAX_TEAPOT_SUBDIVISIONS, Shape};
use crate::{LoadOptions, MESH_BYTES_PER_TRIANGLE, MESH_BYTES_PER_VERTEX};

/// Where an object's mesh comes from, checked but not yet built.
pub(super) enum MeshSpec<'t> {
    Obj {
        written: &'t str,
        span: Range<usize>,
        field: String,
    },
    Shape(Shape, Range<usize>),
}

/// The objects with their meshes: shapes built, OBJ files (relative to `file`'s folder,
/// inside the folders `options` allows) read, in file order, each new mesh counted
/// against `options.mesh_budget`.
pub(super) fn build(
    ctx: &Ctx<'_>,
    objects: Vec<PendingObject<'_>>,
    file: &Path,
    options: &LoadOptions,
) -> Result<Vec<Object>> {
    let base = file.parent().unwrap_or(Path::new(""));
    let folders = MeshFolders::new(base, options);
    let mut budget = options.mesh_budget.unwrap_or(u64::MAX);
    let mut obj_cache: HashMap<PathBuf, Arc<Mesh>> = HashMap::new();
    let mut shape_cache: HashMap<ShapeKey, Arc<Mesh>> = HashMap::new();
    let mut scene_objects = Vec::with_capacity(objects.len());
    let over_budget = |span: Range<usize>, field: &str, what: &str| {
        ctx.err(
            ErrorKind::Mesh,
            span,
            field,
            format!(
                "{what} would take the meshes of this scene past the memory they may use ({:.1} MiB, \
                 counting {MESH_BYTES_PER_VERTEX} bytes per vertex and {MESH_BYTES_PER_TRIANGLE} per triangle)",
                options.mesh_budget.unwrap_or(u64::MAX) as f64 / (1024.0 * 1024.0)
            ),
        )
    };
    for (index, pending) in objects.into_iter().enumerate() {
        let mut object = pending.object;
        match pending.mesh {
            MeshSpec::Shape(shape, span) => {
                let key = ShapeKey::of(&shape);
                object.mesh = match shape_cache.get(&key) {
                    Some(mesh) => Arc::clone(mesh),
                    None => {
                        let field = format!("object[{index}].mesh.shape");
                        let bound = shape.mesh_bytes_bound();
                        if bound > budget {
                            return Err(over_budget(
                                span,
                                &field,
                                &format!("this {} (up to {bound} bytes)", shape.name()),
                            ));
                        }
                        let mesh = Arc::new(shape.mesh());
                        budget = budget.saturating_sub(mesh_bytes(&mesh));
                        shape_cache.insert(key, Arc::clone(&mesh));
                        mesh
                    }
                };
            }
            MeshSpec::Obj {
                written,
                span,
                field,
            } => {
                // `components()` drops interior `.`, so `a/./b.obj` and `a/b.obj` share a mesh.
                let resolved: PathBuf = base.join(written).components().collect();
                object.mesh = match obj_cache.get(&resolved) {
                    Some(mesh) => Arc::clone(mesh),
                    None => {
                        folders.check(ctx, &resolved, written, span.clone(), &field)?;
                        let mesh = read_obj(ctx, &resolved, span.clone(), &field, budget)?;
                        let bytes = mesh_bytes(&mesh);
                        if bytes > budget {
                            return Err(over_budget(span, &field, "this OBJ file"));
                        }
                        budget -= bytes;
                        let mesh = Arc::new(mesh);
                        obj_cache.insert(resolved.clone(), Arc::clone(&mesh));
                        mesh
                    }
                };
                object.source = MeshSource::Obj(resolved);
            }
        }
        scene_objects.push(object);
    }
    Ok(scene_objects)
}

/// Reads and parses one OBJ file; errors name the OBJ file (and its line) at the scene's `obj` value.
///
/// Only regular files are read: a directory, a device (`/dev/zero` never ends), a pipe or
/// a socket is refused before reading, as `cannot read OBJ file PATH: not a regular file`;
/// so is a file larger than [`crate::MAX_OBJ_BYTES`]. The mesh it builds may take at most
/// `budget` bytes ([`illume_mesh::obj::parse_limited`]).
fn read_obj(
    ctx: &Ctx<'_>,
    path: &Path,
    span: Range<usize>,
    field: &str,
    budget: u64,
) -> Result<Mesh> {
    let cannot = |why: String| {
        ctx.err(
            ErrorKind::Mesh,
            span.clone(),
            field,
            format!("cannot read OBJ file {}: {why}", path.display()),
        )
    };
    let meta = std::fs::metadata(path).map_err(|e| cannot(e.to_string()))?;
    if !meta.is_file() {
        let what = if meta.is_dir() {
            "a directory"
        } else {
            "a device, pipe or socket"
        };
        return Err(cannot(format!("not a regular file ({what})")));
    }
    if meta.len() > crate::MAX_OBJ_BYTES {
        return Err(cannot(format!(
            "{} bytes is more than an OBJ file may have ({} bytes, {} MiB)",
            meta.len(),
            crate::MAX_OBJ_BYTES,
            crate::MAX_OBJ_BYTES >> 20
        )));
    }
    let text = std::fs::read_to_string(path).map_err(|e| cannot(e.to_string()))?;
    illume_mesh::obj::parse_limited(&text, budget).map_err(|e| {
        ctx.err(
            ErrorKind::Mesh,
            span,
            field,
            format!(
                "invalid OBJ file {}:{}: {}",
                path.display(),
                e.line,
                e.message
            ),
        )
    })
}

/// Bytes a loaded mesh keeps: [`MESH_BYTES_PER_VERTEX`] per vertex, [`MESH_BYTES_PER_TRIANGLE`]
/// per triangle.
fn mesh_bytes(mesh: &Mesh) -> u64 {
    (mesh.positions.len() as u64) * MESH_BYTES_PER_VERTEX
        + (mesh.triangles.len() as u64) * MESH_BYTES_PER_TRIANGLE
}

/// A shape's parameters as exact bits, for the shape cache (sizes are > 0, so `-0.0` never
/// meets `0.0`).
#[derive(Clone, Copy, PartialEq, Eq, Hash)]
struct ShapeKey(&'static str, [u32; 4]);

impl ShapeKey {
    fn of(shape: &Shape) -> ShapeKey {
        let p = match *shape {
            Shape::Teapot { size, subdivisions } => [size.to_bits(), subdivisions, 0, 0],
            Shape::Sphere {
                radius,
                slices,
                stacks,
            } => [radius.to_bits(), slices, stacks, 0],
            Shape::Plane { size, divisions } => [size.to_bits(), divisions, 0, 0],
            Shape::Cube { size } => [size.to_bits(), 0, 0, 0],
            Shape::Torus {
                inner,
                outer,
                sides,
                rings,
            } => [inner.to_bits(), outer.to_bits(), sides, rings],
        };
        ShapeKey(shape.name(), p)
    }
}

/// The folders mesh files may be read from: the scene file's own and
/// [`LoadOptions::allowed_dirs`], each resolved (symbolic links followed).
struct MeshFolders {
    folders: Vec<PathBuf>,
}

impl MeshFolders {
    fn new(base: &Path, options: &LoadOptions) -> MeshFolders {
        let base = if base.as_os_str().is_empty() {
            Path::new(".")
        } else {
            base
        };
        let folders = std::iter::once(base)
            .chain(options.allowed_dirs.iter().map(PathBuf::as_path))
            .filter_map(|d| std::fs::canonicalize(d).ok())
            .collect();
        MeshFolders { folders }
    }

    /// Refuses `path` (as written: `written`) unless it resolves inside one of the folders.
    /// A path that cannot be resolved is left to [`read_obj`], which reports why.
    fn check(
        &self,
        ctx: &Ctx<'_>,
        path: &Path,
        written: &str,
        span: Range<usize>,
        field: &str,
    ) -> Result<()> {
        let Ok(real) = std::fs::canonicalize(path) else {
            return Ok(());
        };
        if self.folders.iter().any(|f| real.starts_with(f)) {
            return Ok(());
        }
        let scene_folder = self
            .folders
            .first()
            .map_or("?".to_owned(), |f| f.display().to_string());
        Err(ctx.err(
            ErrorKind::Mesh,
            span,
            field,
            format!(
                "\"{written}\" resolves to {}, outside the scene file's folder {scene_folder}: \
                 mesh files must be inside it (after symbolic links) unless a folder is allowed \
                 explicitly (`cargo xtask render --allow-path DIR`); the file was not read",
                real.display()
            ),
        ))
    }
}

pub(super) fn parse_mesh<'t>(
    ctx: &Ctx<'_>,
    v: &'t Value<'_>,
    path: String,
) -> Result<MeshSpec<'t>> {
    let DeValue::Table(entries) = v.get_ref() else {
        return Err(ctx.wrong_type(
            v,
            &path,
            "a table, { shape = ... } or { obj = \"file.obj\" }",
        ));
    };
    let has = |k: &str| entries.get(k).is_some();
    if has("obj") && has("shape") {
        let span = entries.get("shape").map_or(v.span(), |s| s.span());
        return Err(ctx.err(
            ErrorKind::Conflict,
            span,
            &join(&path, "shape"),
            "give either `obj` or `shape`, not both".into(),
        ));
    }
    if has("obj") {
        let t = Table::open(ctx, v, path, &["obj"])?;
        let (written, span) = t.string("obj")?.unwrap_or(("", v.span()));
        if written.is_empty() {
            return Err(ctx.err(
                ErrorKind::OutOfRange,
                span,
                &t.path("obj"),
                "expected the path of an OBJ file, found \"\"".into(),
            ));
        }
        return Ok(MeshSpec::Obj {
            written,
            span,
            field: t.path("obj"),
        });
    }
    let Some(shape_value) = entries.get("shape") else {
        // Report unknown keys first (`shap = "sphere"`), then the missing one.
        let t = Table::open(ctx, v, path, &["shape", "obj"])?;
        return Err(t.missing("shape", "or `obj`"));
    };
    let shape_path = join(&path, "shape");
    let DeValue::String(name) = shape_value.get_ref() else {
        return Err(ctx.wrong_type(shape_value, &shape_path, "a shape name (a string)"));
    };
    let name: &str = name.as_ref();
    if !Shape::NAMES.contains(&name) {
        let hint = closest(name, Shape::NAMES)
            .map_or(String::new(), |c| format!(" (did you mean \"{c}\"?)"));
        return Err(ctx.err(
            ErrorKind::UnknownValue,
            shape_value.span(),
            &shape_path,
            format!(
                "expected one of \"{}\", found \"{name}\"{hint}",
                Shape::NAMES.join("\", \"")
            ),
        ));
    }
    let mut allowed = vec!["shape"];
    allowed.extend_from_slice(Shape::parameters(name));
    let t = Table::open(ctx, v, path, &allowed)?;
    let size = |key: &str, default: f32| t.number(key, default, |s| s > 0.0, "> 0");
    let count = |key: &str, default: u32, lo: u32, hi: u32| -> Result<u32> {
        match t.get(key) {
            None => Ok(default),
            Some(v) => Ok(integer(ctx, v, &t.path(key), lo.into(), hi.into())? as u32),
        }
    };
    let shape = match name {
        "teapot" => Shape::Teapot {
            size: size("size", 1.0)?,
            subdivisions: count("subdivisions", 8, 1, MAX_TEAPOT_SUBDIVISIONS)?,
        },
        "sphere" => Shape::Sphere {
            radius: size("radius", 1.0)?,
            slices: count("slices", 32, 3, MAX_SEGMENTS)?,
            stacks: count("stacks", 16, 2, MAX_SEGMENTS)?,
        },
        "plane" => Shape::Plane {
            size: size("size", 10.0)?,
            divisions: count("divisions", 1, 1, MAX_SEGMENTS)?,
        },
        "cube" => Shape::Cube {
            size: size("size", 1.0)?,
        },
        _ => Shape::Torus {
            inner: size("inner", 0.25)?,
            outer: size("outer", 1.0)?,
            sides: count("sides", 16, 3, MAX_SEGMENTS)?,
            rings: count("rings", 32, 3, MAX_SEGMENTS)?,
        },
    };
    Ok(MeshSpec::Shape(shape, shape_value.span()))
}
