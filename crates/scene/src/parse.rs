//! From TOML text to a validated [`Scene`]: a walk over toml's spanned document tree.
//!
//! 1. Syntax: `toml::de::DeTable::parse` gives a tree whose keys and values carry byte
//!    spans; its own errors (not TOML, duplicate keys) become [`ErrorKind::Syntax`].
//! 2. Structure and ranges, section by section (`output`, `camera`, `light_model`,
//!    `object`, `light`, `shadow`): every table refuses keys that are not in the format
//!    (the first one in file order, with the closest valid name), every value is checked
//!    for type, length, finiteness and its rule where it is read, so the error points at
//!    the value itself.
//! 3. References: light frames and shadow receivers, casters and lights, once all
//!    names and ids are known.
//! 4. Meshes, last (the expensive part): OBJ files are read relative to the scene file;
//!    identical OBJ paths and identical shapes share one `Arc<Mesh>`.

use std::collections::HashMap;
use std::ops::Range;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use illume_light::Light;
use illume_material::{ColorMaterial, LightModel, Material, SpecularModel};
use illume_math::{Vec3, Vec4};
use illume_mesh::Mesh;
use illume_raster::CullFace;
use illume_shade::{NormalSource, ShadeModel};
use toml::Spanned;
use toml::de::{DeTable, DeValue};

use crate::error::{ErrorKind, SceneError, capped_list, closest};
use crate::model::*;
use crate::shape::{MAX_SEGMENTS, MAX_TEAPOT_SUBDIVISIONS, Shape};
use crate::{LoadOptions, MESH_BYTES_PER_TRIANGLE, MESH_BYTES_PER_VERTEX};

type Value<'i> = Spanned<DeValue<'i>>;
type Result<T> = std::result::Result<T, SceneError>;

/// The scene file being parsed: its text and name, for error messages.
struct Ctx<'a> {
    text: &'a str,
    file: &'a Path,
}

impl Ctx<'_> {
    fn err(&self, kind: ErrorKind, span: Range<usize>, field: &str, reason: String) -> SceneError {
        SceneError::at(kind, self.file, self.text, span, field, reason)
    }

    /// "float `95.0`": the value's type and how it is written (shortened to one line).
    fn found(&self, v: &Value<'_>) -> String {
        let written = self.text.get(v.span()).unwrap_or("");
        let mut line = written.lines().next().unwrap_or("").trim().to_owned();
        if line.chars().count() > 40 || written.trim().lines().nth(1).is_some() {
            line = line.chars().take(40).collect::<String>() + "...";
        }
        format!("{} `{line}`", type_name(v.get_ref()))
    }

    fn wrong_type(&self, v: &Value<'_>, field: &str, expected: &str) -> SceneError {
        self.err(
            ErrorKind::WrongType,
            v.span(),
            field,
            format!("expected {expected}, found {}", self.found(v)),
        )
    }

    fn line_of(&self, span: &Range<usize>) -> u32 {
        crate::error::line_column(self.text, span.start).0
    }
}

fn type_name(v: &DeValue<'_>) -> &'static str {
    match v {
        DeValue::String(_) => "a string",
        DeValue::Integer(_) => "an integer",
        DeValue::Float(_) => "a float",
        DeValue::Boolean(_) => "a boolean",
        DeValue::Datetime(_) => "a datetime",
        DeValue::Array(_) => "an array",
        DeValue::Table(_) => "a table",
    }
}

/// `parent.key`, or `key` at the top level.
fn join(parent: &str, key: &str) -> String {
    if parent.is_empty() {
        key.to_owned()
    } else {
        format!("{parent}.{key}")
    }
}

/// A number (integer or float) as f32: finite and representable, else an error.
fn number(ctx: &Ctx<'_>, v: &Value<'_>, field: &str) -> Result<f32> {
    let x = match v.get_ref() {
        DeValue::Integer(i) => i64::from_str_radix(i.as_str(), i.radix())
            .map(|i| i as f64)
            .ok(),
        DeValue::Float(f) => f.as_str().replace('_', "").parse::<f64>().ok(),
        _ => return Err(ctx.wrong_type(v, field, "a number")),
    };
    let Some(x) = x else {
        return Err(ctx.err(
            ErrorKind::OutOfRange,
            v.span(),
            field,
            format!(
                "expected a number that fits in 32 bits, found {}",
                ctx.found(v)
            ),
        ));
    };
    if !x.is_finite() || !(x as f32).is_finite() {
        let what = if x.is_finite() {
            "a number within f32's range"
        } else {
            "a finite number"
        };
        return Err(ctx.err(
            ErrorKind::NotFinite,
            v.span(),
            field,
            format!("expected {what}, found {}", ctx.found(v)),
        ));
    }
    Ok(x as f32)
}

/// An integer in `lo..=hi`.
fn integer(ctx: &Ctx<'_>, v: &Value<'_>, field: &str, lo: i64, hi: i64) -> Result<i64> {
    let DeValue::Integer(i) = v.get_ref() else {
        return Err(ctx.wrong_type(v, field, "an integer"));
    };
    match i64::from_str_radix(i.as_str(), i.radix()) {
        Ok(n) if (lo..=hi).contains(&n) => Ok(n),
        _ => Err(ctx.err(
            ErrorKind::OutOfRange,
            v.span(),
            field,
            format!("expected an integer in {lo}..={hi}, found {}", ctx.found(v)),
        )),
    }
}

/// `Err(OutOfRange)` at `v` unless `ok`.
fn rule(ctx: &Ctx<'_>, ok: bool, v: &Value<'_>, field: &str, expected: &str) -> Result<()> {
    if ok {
        Ok(())
    } else {
        Err(ctx.err(
            ErrorKind::OutOfRange,
            v.span(),
            field,
            format!("expected {expected}, found {}", ctx.found(v)),
        ))
    }
}

/// An array of exactly `N` numbers, each finite and satisfying `component_ok`.
fn vector<const N: usize>(
    ctx: &Ctx<'_>,
    v: &Value<'_>,
    field: &str,
    what: &str,
    component_ok: Option<(&dyn Fn(f32) -> bool, &str)>,
) -> Result<[f32; N]> {
    let DeValue::Array(items) = v.get_ref() else {
        return Err(ctx.wrong_type(v, field, &format!("{what} (an array of {N} numbers)")));
    };
    if items.len() != N {
        return Err(ctx.err(
            ErrorKind::WrongLength,
            v.span(),
            field,
            format!(
                "expected {what} (an array of {N} numbers), found an array of {} items",
                items.len()
            ),
        ));
    }
    let mut out = [0.0; N];
    for (i, item) in items.iter().enumerate() {
        let path = format!("{field}[{i}]");
        out[i] = number(ctx, item, &path)?;
        if let Some((ok, expected)) = component_ok {
            rule(ctx, ok(out[i]), item, &path, expected)?;
        }
    }
    Ok(out)
}

fn non_negative(x: f32) -> bool {
    x >= 0.0
}

fn unit_interval(x: f32) -> bool {
    (0.0..=1.0).contains(&x)
}

/// A table being read: its entries, span and dotted path.
struct Table<'c, 't, 'i> {
    ctx: &'c Ctx<'c>,
    entries: &'t DeTable<'i>,
    span: Range<usize>,
    path: String,
}

impl<'c, 't, 'i> Table<'c, 't, 'i> {
    /// `v` as a table whose keys are all in `allowed`.
    fn open(ctx: &'c Ctx<'c>, v: &'t Value<'i>, path: String, allowed: &[&str]) -> Result<Self> {
        let DeValue::Table(entries) = v.get_ref() else {
            return Err(ctx.wrong_type(v, &path, "a table"));
        };
        Self::from_entries(ctx, entries, v.span(), path, allowed)
    }

    fn from_entries(
        ctx: &'c Ctx<'c>,
        entries: &'t DeTable<'i>,
        span: Range<usize>,
        path: String,
        allowed: &[&str],
    ) -> Result<Self> {
        let table = Table {
            ctx,
            entries,
            span,
            path,
        };
        if let Some((key, _)) = table
            .sorted()
            .into_iter()
            .find(|(k, _)| !allowed.contains(&k.get_ref().as_ref()))
        {
            let name: &str = key.get_ref();
            let hint = match closest(name, allowed.iter().copied()) {
                Some(c) => format!("; did you mean `{c}`?"),
                None => format!("; expected one of: {}", allowed.join(", ")),
            };
            return Err(ctx.err(
                ErrorKind::UnknownField,
                key.span(),
                &join(&table.path, name),
                format!("unknown field `{name}`{hint}"),
            ));
        }
        Ok(table)
    }

    /// Entries in file order (toml's map is sorted by key).
    fn sorted(&self) -> Vec<(&'t Spanned<std::borrow::Cow<'i, str>>, &'t Value<'i>)> {
        let mut entries: Vec<_> = self.entries.iter().collect();
        entries.sort_by_key(|(k, _)| k.span().start);
        entries
    }

    fn path(&self, key: &str) -> String {
        join(&self.path, key)
    }

    fn get(&self, key: &str) -> Option<&'t Value<'i>> {
        self.entries.get(key)
    }

    /// The span of `key`'s value, or of the table when it is absent.
    fn span_of(&self, key: &str) -> Range<usize> {
        self.get(key).map_or(self.span.clone(), |v| v.span())
    }

    fn missing(&self, key: &str, what: &str) -> SceneError {
        let place = if self.path.is_empty() {
            "the file".to_owned()
        } else {
            format!("`{}`", self.path)
        };
        self.ctx.err(
            ErrorKind::MissingField,
            self.span.clone(),
            &self.path(key),
            format!("missing field `{key}` ({what}) in {place}"),
        )
    }

    fn required(&self, key: &str, what: &str) -> Result<&'t Value<'i>> {
        self.get(key).ok_or_else(|| self.missing(key, what))
    }

    /// A number satisfying `ok` (described by `expected`), or `default` when absent.
    fn number(
        &self,
        key: &str,
        default: f32,
        ok: impl Fn(f32) -> bool,
        expected: &str,
    ) -> Result<f32> {
        match self.get(key) {
            None => Ok(default),
            Some(v) => self.checked_number(v, key, ok, expected),
        }
    }

    fn required_number(&self, key: &str) -> Result<f32> {
        let v = self.required(key, "a number")?;
        self.checked_number(v, key, |_| true, "")
    }

    fn checked_number(
        &self,
        v: &Value<'_>,
        key: &str,
        ok: impl Fn(f32) -> bool,
        expected: &str,
    ) -> Result<f32> {
        let path = self.path(key);
        let x = number(self.ctx, v, &path)?;
        rule(self.ctx, ok(x), v, &path, expected)?;
        Ok(x)
    }

    fn boolean(&self, key: &str, default: bool) -> Result<bool> {
        match self.get(key) {
            None => Ok(default),
            Some(v) => match v.get_ref() {
                DeValue::Boolean(b) => Ok(*b),
                _ => Err(self
                    .ctx
                    .wrong_type(v, &self.path(key), "a boolean (true or false)")),
            },
        }
    }

    fn string(&self, key: &str) -> Result<Option<(&'t str, Range<usize>)>> {
        match self.get(key) {
            None => Ok(None),
            Some(v) => match v.get_ref() {
                DeValue::String(s) => Ok(Some((s.as_ref(), v.span()))),
                _ => Err(self.ctx.wrong_type(v, &self.path(key), "a string")),
            },
        }
    }

    /// One of `options` (by name), or `default` when absent.
    fn choice<T: Copy>(&self, key: &str, default: T, options: &[(&str, T)]) -> Result<T> {
        let Some((word, span)) = self.string(key)? else {
            return Ok(default);
        };
        if let Some(&(_, t)) = options.iter().find(|(name, _)| *name == word) {
            return Ok(t);
        }
        let names: Vec<&str> = options.iter().map(|(n, _)| *n).collect();
        let hint = closest(word, names.iter().copied())
            .map_or(String::new(), |c| format!(" (did you mean `{c}`?)"));
        Err(self.ctx.err(
            ErrorKind::UnknownValue,
            span,
            &self.path(key),
            format!(
                "expected one of \"{}\", found \"{word}\"{hint}",
                names.join("\", \"")
            ),
        ))
    }

    fn vector<const N: usize>(&self, key: &str, default: [f32; N], what: &str) -> Result<[f32; N]> {
        match self.get(key) {
            None => Ok(default),
            Some(v) => vector(self.ctx, v, &self.path(key), what, None),
        }
    }

    /// RGBA with every component satisfying `ok`.
    fn rgba(&self, key: &str, default: Vec4, ok: fn(f32) -> bool, expected: &str) -> Result<Vec4> {
        match self.get(key) {
            None => Ok(default),
            Some(v) => {
                let c = vector::<4>(
                    self.ctx,
                    v,
                    &self.path(key),
                    "an RGBA colour",
                    Some((&ok, expected)),
                )?;
                Ok(Vec4::from_array(c))
            }
        }
    }

    /// A light, light-model or material colour: components >= 0 and at most
    /// [`crate::MAX_COLOR_COMPONENT`].
    fn colour(&self, key: &str, default: Vec4) -> Result<Vec4> {
        let c = self.rgba(key, default, non_negative, "components >= 0")?;
        if let (Some(v), Some(i)) = (
            self.get(key),
            c.to_array()
                .iter()
                .position(|&x| x > crate::MAX_COLOR_COMPONENT),
        ) && let DeValue::Array(items) = v.get_ref()
        {
            return Err(self.ctx.err(
                ErrorKind::OutOfRange,
                items[i].span(),
                &format!("{}[{i}]", self.path(key)),
                format!(
                    "expected components <= 1e6 (the lit colour is clamped to 1, and a larger \
                         factor only magnifies rounding: f32 results then part from GL's by many \
                         levels), found {}",
                    self.ctx.found(&items[i])
                ),
            ));
        }
        Ok(c)
    }

    /// An array of tables (`[[key]]`), each with its path `key[i]`.
    fn tables(&self, key: &str) -> Result<Vec<(&'t Value<'i>, String)>> {
        let Some(v) = self.get(key) else {
            return Ok(Vec::new());
        };
        let path = self.path(key);
        let DeValue::Array(items) = v.get_ref() else {
            return Err(self
                .ctx
                .wrong_type(v, &path, &format!("an array of tables ([[{key}]])")));
        };
        Ok(items
            .iter()
            .enumerate()
            .map(|(i, item)| (item, format!("{path}[{i}]")))
            .collect())
    }
}

/// A light before its frame is resolved.
struct PendingLight<'t> {
    light: SceneLight,
    path: String,
    frame: Option<(&'t str, Range<usize>)>,
}

/// Where an object's mesh comes from, checked but not yet built.
enum MeshSpec<'t> {
    Obj {
        written: &'t str,
        span: Range<usize>,
        field: String,
    },
    Shape(Shape, Range<usize>),
}

/// An object before its mesh is built.
struct PendingObject<'t> {
    object: Object,
    mesh: MeshSpec<'t>,
}

/// A shadow before its names are resolved.
struct PendingShadow<'t> {
    path: String,
    receiver: (&'t str, Range<usize>),
    light: (u8, Range<usize>),
    plane: Vec4,
    color: Vec4,
    casters: Option<Vec<(&'t str, Range<usize>)>>,
}

/// See [`crate::parse`].
pub(crate) fn parse_scene(text: &str, file: &Path, options: &LoadOptions) -> Result<Scene> {
    let ctx = Ctx { text, file };
    let document = DeTable::parse(text).map_err(|e| {
        let span = e.span().unwrap_or(0..0);
        let mut reason = e.message().trim().replace('\n', "; ");
        if let Some(at) = text
            .get(span.clone())
            .filter(|s| !s.trim().is_empty() && s.len() <= 40 && !s.contains('\n'))
        {
            reason.push_str(&format!(" (at `{at}`)"));
        }
        ctx.err(
            ErrorKind::Syntax,
            span,
            "",
            format!("not valid TOML: {reason}"),
        )
    })?;
    let root = Table::from_entries(
        &ctx,
        document.get_ref(),
        document.span(),
        String::new(),
        &[
            "output",
            "camera",
            "light_model",
            "light",
            "object",
            "shadow",
        ],
    )?;

    let output = match root.get("output") {
        None => Output::default(),
        Some(v) => parse_output(&ctx, v)?,
    };
    let camera = match root.get("camera") {
        None => parse_camera(&Table::from_entries(
            &ctx,
            &DeTable::new(),
            0..0,
            "camera".into(),
            &[],
        )?)?,
        Some(v) => parse_camera(&Table::open(
            &ctx,
            v,
            "camera".into(),
            &["eye", "center", "up", "perspective", "ortho", "frustum"],
        )?)?,
    };
    let (light_model, specular_model) = match root.get("light_model") {
        None => (LightModel::default(), SpecularModel::HalfVector),
        Some(v) => parse_light_model(&ctx, v)?,
    };

    let mut objects = Vec::new();
    let mut names: HashMap<&str, (usize, Range<usize>)> = HashMap::new();
    for (v, path) in root.tables("object")? {
        let (pending, name) = parse_object(&ctx, v, path)?;
        if let Some((name, span)) = name {
            if let Some((first, first_span)) = names.get(name) {
                return Err(ctx.err(
                    ErrorKind::Duplicate,
                    span,
                    &format!("object[{}].name", objects.len()),
                    format!(
                        "object name \"{name}\" is already used by object[{first}] (line {})",
                        ctx.line_of(first_span)
                    ),
                ));
            }
            names.insert(name, (objects.len(), span));
        }
        objects.push(pending);
    }

    let mut lights: Vec<PendingLight<'_>> = Vec::new();
    for (v, path) in root.tables("light")? {
        let (pending, id_span) = parse_light(&ctx, v, path)?;
        if let Some(first) = lights.iter().find(|l| l.light.id == pending.light.id) {
            return Err(ctx.err(
                ErrorKind::Duplicate,
                id_span,
                &join(&pending.path, "id"),
                format!(
                    "light id {} is already used by {}",
                    pending.light.id, first.path
                ),
            ));
        }
        lights.push(pending);
    }

    let mut shadows = Vec::new();
    for (v, path) in root.tables("shadow")? {
        shadows.push(parse_shadow(&ctx, v, path)?);
    }

    // References.
    let object_names = || names.keys().copied();
    let unknown_object = |name: &str, span: Range<usize>, field: &str, extra: &[&str]| {
        let hint = closest(name, object_names().chain(extra.iter().copied()))
            .map_or(String::new(), |c| format!("; did you mean \"{c}\"?"));
        let mut known: Vec<&str> = extra.iter().copied().chain(object_names()).collect();
        known[extra.len()..].sort_by_key(|n| names[n].0);
        let known = if known.is_empty() {
            "none".to_owned()
        } else {
            let quoted: Vec<String> = known.iter().map(|n| format!("\"{n}\"")).collect();
            capped_list(&quoted, ", ")
        };
        ctx.err(
            ErrorKind::UnknownReference,
            span,
            field,
            format!("no object is named \"{name}\"{hint} (expected one of: {known})"),
        )
    };
    let mut scene_lights = Vec::with_capacity(lights.len());
    for pending in &lights {
        let mut light = pending.light;
        if let Some((name, span)) = &pending.frame {
            light.frame = match *name {
                "eye" => Frame::Eye,
                "world" => Frame::World,
                _ => match names.get(name) {
                    Some((index, _)) => Frame::Object(*index),
                    None => {
                        return Err(unknown_object(
                            name,
                            span.clone(),
                            &join(&pending.path, "frame"),
                            &["eye", "world"],
                        ));
                    }
                },
            };
        }
        scene_lights.push(light);
    }
    let mut scene_shadows = Vec::with_capacity(shadows.len());
    let mut receivers: Vec<usize> = Vec::new();
    for s in &shadows {
        let (name, span) = &s.receiver;
        let receiver = match names.get(name) {
            Some((index, _)) => *index,
            None => {
                return Err(unknown_object(
                    name,
                    span.clone(),
                    &join(&s.path, "receiver"),
                    &[],
                ));
            }
        };
        let (id, span) = &s.light;
        if !lights.iter().any(|l| l.light.id == *id) {
            let ids: Vec<String> = lights.iter().map(|l| l.light.id.to_string()).collect();
            let ids = if ids.is_empty() {
                "none".to_owned()
            } else {
                ids.join(", ")
            };
            return Err(ctx.err(
                ErrorKind::UnknownReference,
                span.clone(),
                &join(&s.path, "light"),
                format!("no [[light]] has id {id} (light ids in this file: {ids})"),
            ));
        }
        let casters = match &s.casters {
            None => (0..objects.len()).filter(|&i| i != receiver).collect(),
            Some(list) => {
                let mut casters: Vec<usize> = Vec::with_capacity(list.len());
                for (i, (name, span)) in list.iter().enumerate() {
                    let field = format!("{}.casters[{i}]", s.path);
                    let Some((index, _)) = names.get(name) else {
                        return Err(unknown_object(name, span.clone(), &field, &[]));
                    };
                    if casters.contains(index) {
                        return Err(ctx.err(
                            ErrorKind::Duplicate,
                            span.clone(),
                            &field,
                            format!("\"{name}\" is already listed as a caster"),
                        ));
                    }
                    casters.push(*index);
                }
                casters
            }
        };
        if !receivers.contains(&receiver) {
            if receivers.len() == crate::MAX_SHADOW_RECEIVERS {
                return Err(ctx.err(
                    ErrorKind::OutOfRange,
                    s.receiver.1.clone(),
                    &join(&s.path, "receiver"),
                    format!(
                        "at most {} different objects may receive shadows (each is tagged in \
                         the 8-bit stencil buffer, beside the bit that marks shadowed pixels), \
                         and this is receiver {}",
                        crate::MAX_SHADOW_RECEIVERS,
                        crate::MAX_SHADOW_RECEIVERS + 1
                    ),
                ));
            }
            receivers.push(receiver);
        }
        scene_shadows.push(Shadow {
            receiver,
            light: *id,
            plane: s.plane,
            color: s.color,
            casters,
        });
    }

    // Meshes.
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
                        folders.check(&ctx, &resolved, written, span.clone(), &field)?;
                        let mesh = read_obj(&ctx, &resolved, span.clone(), &field, budget)?;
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

    Ok(Scene {
        output,
        camera,
        light_model,
        specular_model,
        lights: scene_lights,
        objects: scene_objects,
        shadows: scene_shadows,
    })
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

fn parse_output(ctx: &Ctx<'_>, v: &Value<'_>) -> Result<Output> {
    let t = Table::open(ctx, v, "output".into(), &["width", "height", "background"])?;
    let size = |key: &str, default: u32| -> Result<u32> {
        match t.get(key) {
            None => Ok(default),
            Some(v) => Ok(integer(ctx, v, &t.path(key), 1, 16384)? as u32),
        }
    };
    let d = Output::default();
    Ok(Output {
        width: size("width", d.width)?,
        height: size("height", d.height)?,
        background: t.rgba(
            "background",
            d.background,
            unit_interval,
            "each component in 0..=1",
        )?,
    })
}

fn parse_camera(t: &Table<'_, '_, '_>) -> Result<Camera> {
    let ctx = t.ctx;
    let d = Camera::default();
    let eye = Vec3::from_array(t.vector("eye", d.eye.to_array(), "a point")?);
    let center = Vec3::from_array(t.vector("center", d.center.to_array(), "a point")?);
    let up = Vec3::from_array(t.vector("up", d.up.to_array(), "a vector")?);

    let mut given: Vec<(&str, &Value<'_>)> = Vec::new();
    for (key, v) in t.sorted() {
        if matches!(key.get_ref().as_ref(), "perspective" | "ortho" | "frustum") {
            if let Some((first, first_v)) = given.first() {
                return Err(ctx.err(
                    ErrorKind::Conflict,
                    key.span(),
                    &t.path(key.get_ref()),
                    format!(
                        "only one of perspective, ortho, frustum may be given, and `{first}` is already given (line {})",
                        ctx.line_of(&first_v.span())
                    ),
                ));
            }
            given.push((key.get_ref().as_ref(), v));
        }
    }
    let projection = match given.first() {
        None => Projection::default(),
        Some(&("perspective", v)) => {
            let p = Table::open(ctx, v, t.path("perspective"), &["fovy", "near", "far"])?;
            let fovy = p.number(
                "fovy",
                Projection::DEFAULT_FOVY,
                |f| f > 0.0 && f < 180.0,
                "0 < fovy < 180 (degrees)",
            )?;
            let near = p.number("near", Projection::DEFAULT_NEAR, |n| n > 0.0, "near > 0")?;
            let far = p.number(
                "far",
                Projection::DEFAULT_FAR,
                |f| f > near,
                &format!("far > near ({near})"),
            )?;
            if far <= near {
                // `far` was left out and the given `near` is beyond the default far plane.
                return Err(ctx.err(
                    ErrorKind::OutOfRange,
                    p.span_of("near"),
                    &p.path("near"),
                    format!("expected near < far (default far {far}), found {near}"),
                ));
            }
            Projection::Perspective { fovy, near, far }
        }
        Some(&(kind, v)) => {
            let frustum = kind == "frustum";
            let p = Table::open(
                ctx,
                v,
                t.path(kind),
                &["left", "right", "bottom", "top", "near", "far"],
            )?;
            let left = p.required_number("left")?;
            let right = p.checked_number(
                p.required("right", "a number")?,
                "right",
                |r| r != left,
                &format!("right != left ({left})"),
            )?;
            let bottom = p.required_number("bottom")?;
            let top = p.checked_number(
                p.required("top", "a number")?,
                "top",
                |x| x != bottom,
                &format!("top != bottom ({bottom})"),
            )?;
            let (near, far) = if frustum {
                let near = p.checked_number(
                    p.required("near", "a number")?,
                    "near",
                    |n| n > 0.0,
                    "near > 0",
                )?;
                let far = p.checked_number(
                    p.required("far", "a number")?,
                    "far",
                    |f| f > near,
                    &format!("far > near ({near})"),
                )?;
                (near, far)
            } else {
                let near = p.required_number("near")?;
                let far = p.checked_number(
                    p.required("far", "a number")?,
                    "far",
                    |f| f != near,
                    &format!("far != near ({near})"),
                )?;
                (near, far)
            };
            if frustum {
                Projection::Frustum {
                    left,
                    right,
                    bottom,
                    top,
                    near,
                    far,
                }
            } else {
                Projection::Ortho {
                    left,
                    right,
                    bottom,
                    top,
                    near,
                    far,
                }
            }
        }
    };

    let forward = (center - eye).as_dvec3();
    let up64 = up.as_dvec3();
    let blame = |keys: &[&str]| {
        let key = keys
            .iter()
            .find(|k| t.get(k).is_some())
            .copied()
            .unwrap_or(keys[0]);
        (t.span_of(key), t.path(key))
    };
    if forward == illume_math::DVec3::ZERO {
        let (span, field) = blame(&["center", "eye"]);
        return Err(ctx.err(
            ErrorKind::Conflict,
            span,
            &field,
            format!(
                "eye and center must differ, both are ({}, {}, {})",
                eye.x, eye.y, eye.z
            ),
        ));
    }
    // Parallel (or zero): |up x f| <= 1e-6 |up| |f|.
    if up64.cross(forward).length() <= 1e-6 * up64.length() * forward.length() {
        let (span, field) = blame(&["up", "center", "eye"]);
        return Err(ctx.err(
            ErrorKind::Conflict,
            span,
            &field,
            format!(
                "up ({}, {}, {}) must not be zero or parallel to center - eye ({}, {}, {})",
                up.x, up.y, up.z, forward.x, forward.y, forward.z
            ),
        ));
    }
    Ok(Camera {
        eye,
        center,
        up,
        projection,
    })
}

/// `[light_model]`, and its `specular` (an extension: GL's half-vector term or the
/// seed's reflection term).
fn parse_light_model(ctx: &Ctx<'_>, v: &Value<'_>) -> Result<(LightModel, SpecularModel)> {
    let t = Table::open(
        ctx,
        v,
        "light_model".into(),
        &[
            "ambient",
            "local_viewer",
            "two_side",
            "separate_specular",
            "specular",
        ],
    )?;
    let d = LightModel::default();
    let model = LightModel {
        ambient: t.colour("ambient", d.ambient)?,
        local_viewer: t.boolean("local_viewer", d.local_viewer)?,
        two_side: t.boolean("two_side", d.two_side)?,
        separate_specular: t.boolean("separate_specular", d.separate_specular)?,
    };
    let specular = t.choice(
        "specular",
        SpecularModel::HalfVector,
        &[
            ("half_vector", SpecularModel::HalfVector),
            ("reflection", SpecularModel::Reflection),
        ],
    )?;
    Ok((model, specular))
}

const LIGHT_FIELDS: [&str; 13] = [
    "id",
    "ambient",
    "diffuse",
    "specular",
    "position",
    "frame",
    "spot_direction",
    "spot_exponent",
    "spot_cutoff",
    "constant_attenuation",
    "linear_attenuation",
    "quadratic_attenuation",
    "enabled",
];

fn parse_light<'t>(
    ctx: &Ctx<'_>,
    v: &'t Value<'_>,
    path: String,
) -> Result<(PendingLight<'t>, Range<usize>)> {
    let t = Table::open(ctx, v, path, &LIGHT_FIELDS)?;
    let id_value = t.required("id", "the light number 0..=7")?;
    let id = integer(ctx, id_value, &t.path("id"), 0, 7)? as u8;
    let d = Light::gl_default(id);
    let rgba = |key: &str, default: Vec4| t.colour(key, default);
    let position = t.vector(
        "position",
        d.position.to_array(),
        "a homogeneous position (x, y, z, w)",
    )?;
    if position == [0.0; 4] {
        return Err(ctx.err(
            ErrorKind::OutOfRange,
            t.span_of("position"),
            &t.path("position"),
            "expected a position that is not all zero, found (0, 0, 0, 0)".into(),
        ));
    }
    let [x, y, z, w] = position;
    let far = x.abs().max(y.abs()).max(z.abs());
    if w != 0.0 && (!w.is_normal() || far / w.abs() > crate::MAX_LIGHT_DISTANCE) {
        let span = match t.get("position").map(|v| v.get_ref()) {
            Some(DeValue::Array(items)) if items.len() == 4 => items[3].span(),
            _ => t.span_of("position"),
        };
        return Err(ctx.err(
            ErrorKind::OutOfRange,
            span,
            &format!("{}[3]", t.path("position")),
            format!(
                "expected w = 0 (a directional light) or a w that puts the light within 1e15 of \
                 the origin (x/w, y/w, z/w; beyond that its distance overflows f32 and GL's result \
                 is undefined), found w = {w:e} with largest |x, y, z| = {far:e}"
            ),
        ));
    }
    let spot_direction = t.vector(
        "spot_direction",
        d.spot_direction.to_array(),
        "a direction (x, y, z)",
    )?;
    if spot_direction == [0.0; 3] {
        return Err(ctx.err(
            ErrorKind::OutOfRange,
            t.span_of("spot_direction"),
            &t.path("spot_direction"),
            "expected a direction that is not all zero, found (0, 0, 0)".into(),
        ));
    }
    let longest = spot_direction.iter().fold(0f32, |m, c| m.max(c.abs()));
    if !(crate::MIN_DIRECTION_COMPONENT..=crate::MAX_DIRECTION_COMPONENT).contains(&longest) {
        return Err(ctx.err(
            ErrorKind::OutOfRange,
            t.span_of("spot_direction"),
            &t.path("spot_direction"),
            format!(
                "expected a direction whose largest component is within 1e-18..=1e18 in \
                 magnitude (its squared length must be a normal f32 to normalise it), found a \
                 largest component of {longest:e}"
            ),
        ));
    }
    let light = Light {
        ambient: rgba("ambient", d.ambient)?,
        diffuse: rgba("diffuse", d.diffuse)?,
        specular: rgba("specular", d.specular)?,
        position: Vec4::from_array(position),
        spot_direction: Vec3::from_array(spot_direction),
        spot_exponent: t.number(
            "spot_exponent",
            d.spot_exponent,
            |e| (0.0..=128.0).contains(&e),
            "0..=128",
        )?,
        spot_cutoff: t.number(
            "spot_cutoff",
            d.spot_cutoff,
            |c| (0.0..=90.0).contains(&c) || c == 180.0,
            "0..=90 or 180 (degrees)",
        )?,
        constant_attenuation: t.number(
            "constant_attenuation",
            d.constant_attenuation,
            non_negative,
            ">= 0",
        )?,
        linear_attenuation: t.number(
            "linear_attenuation",
            d.linear_attenuation,
            non_negative,
            ">= 0",
        )?,
        quadratic_attenuation: t.number(
            "quadratic_attenuation",
            d.quadratic_attenuation,
            non_negative,
            ">= 0",
        )?,
    };
    if let Err(e) = light.validate() {
        return Err(ctx.err(
            ErrorKind::OutOfRange,
            t.span.clone(),
            &t.path,
            format!("GL refuses this light: {e}"),
        ));
    }
    if w != 0.0
        && light.constant_attenuation == 0.0
        && light.linear_attenuation == 0.0
        && light.quadratic_attenuation == 0.0
    {
        let key = [
            "constant_attenuation",
            "linear_attenuation",
            "quadratic_attenuation",
        ]
        .into_iter()
        .find(|k| t.get(k).is_some())
        .unwrap_or("constant_attenuation");
        return Err(ctx.err(
            ErrorKind::OutOfRange,
            t.span_of(key),
            &t.path(key),
            "expected one of constant, linear or quadratic attenuation > 0 for a positional \
             light: with all three 0 the attenuation 1 / (kc + kl d + kq d^2) is infinite at \
             every distance (GL leaves the result undefined)"
                .into(),
        ));
    }
    let enabled = t.boolean("enabled", true)?;
    let frame = t.string("frame")?;
    let pending = PendingLight {
        light: SceneLight {
            id,
            light,
            frame: Frame::World,
            enabled,
        },
        path: t.path.clone(),
        frame,
    };
    Ok((pending, id_value.span()))
}

const OBJECT_FIELDS: [&str; 12] = [
    "name",
    "mesh",
    "transform",
    "shading",
    "normals",
    "normalize",
    "lighting",
    "cull",
    "material",
    "back_material",
    "color",
    "color_material",
];

type Name<'t> = Option<(&'t str, Range<usize>)>;

fn parse_object<'t>(
    ctx: &Ctx<'_>,
    v: &'t Value<'_>,
    path: String,
) -> Result<(PendingObject<'t>, Name<'t>)> {
    let t = Table::open(ctx, v, path, &OBJECT_FIELDS)?;
    let name = t.string("name")?;
    let mesh = parse_mesh(
        ctx,
        t.required("mesh", "{ shape = ... } or { obj = \"file.obj\" }")?,
        t.path("mesh"),
    )?;
    let transform = match t.get("transform") {
        None => Vec::new(),
        Some(v) => parse_transform(ctx, v, t.path("transform"))?,
    };
    let material = match t.get("material") {
        None => Material::default(),
        Some(v) => parse_material(ctx, v, t.path("material"), Material::default())?,
    };
    let back_material = match t.get("back_material") {
        None => material,
        Some(v) => parse_material(ctx, v, t.path("back_material"), material)?,
    };
    let color = match t.get("color") {
        None => None,
        Some(_) => Some(t.colour("color", Vec4::ONE)?),
    };
    let source = match &mesh {
        MeshSpec::Shape(shape, _) => MeshSource::Shape(shape.name().to_owned()),
        MeshSpec::Obj { written, .. } => MeshSource::Obj(PathBuf::from(written)),
    };
    // The format's defaults, from one place (`Object::new`); the mesh is loaded later.
    let d = Object::new(Mesh::default());
    let object = Object {
        name: name.as_ref().map(|(n, _)| (*n).to_owned()),
        mesh: d.mesh.clone(),
        source,
        transform,
        shading: t.choice(
            "shading",
            d.shading,
            &[
                ("flat", ShadeModel::Flat),
                ("smooth", ShadeModel::Smooth),
                ("phong", ShadeModel::Phong),
            ],
        )?,
        normals: t.choice(
            "normals",
            d.normals,
            &[("mesh", NormalSource::Mesh), ("face", NormalSource::Face)],
        )?,
        normalize: t.boolean("normalize", d.normalize)?,
        lighting: t.boolean("lighting", d.lighting)?,
        cull: t.choice(
            "cull",
            d.cull,
            &[
                ("none", CullFace::None),
                ("back", CullFace::Back),
                ("front", CullFace::Front),
            ],
        )?,
        material,
        back_material,
        color,
        color_material: t.choice(
            "color_material",
            d.color_material,
            &[
                ("ambient", ColorMaterial::Ambient),
                ("diffuse", ColorMaterial::Diffuse),
                ("specular", ColorMaterial::Specular),
                ("emission", ColorMaterial::Emission),
                ("ambient_and_diffuse", ColorMaterial::AmbientAndDiffuse),
            ],
        )?,
    };
    Ok((PendingObject { object, mesh }, name))
}

fn parse_material(ctx: &Ctx<'_>, v: &Value<'_>, path: String, base: Material) -> Result<Material> {
    let t = Table::open(
        ctx,
        v,
        path,
        &["ambient", "diffuse", "specular", "emission", "shininess"],
    )?;
    let rgba = |key: &str, default: Vec4| t.colour(key, default);
    let material = Material {
        ambient: rgba("ambient", base.ambient)?,
        diffuse: rgba("diffuse", base.diffuse)?,
        specular: rgba("specular", base.specular)?,
        emission: rgba("emission", base.emission)?,
        shininess: t.number(
            "shininess",
            base.shininess,
            |s| (0.0..=128.0).contains(&s),
            "0..=128",
        )?,
    };
    if let Err(e) = material.validate() {
        return Err(ctx.err(
            ErrorKind::OutOfRange,
            t.span.clone(),
            &t.path,
            format!("GL refuses this material: {e}"),
        ));
    }
    Ok(material)
}

fn parse_mesh<'t>(ctx: &Ctx<'_>, v: &'t Value<'_>, path: String) -> Result<MeshSpec<'t>> {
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

fn parse_transform(ctx: &Ctx<'_>, v: &Value<'_>, path: String) -> Result<Vec<Transform>> {
    let DeValue::Array(items) = v.get_ref() else {
        return Err(ctx.wrong_type(
            v,
            &path,
            "an array of { translate = ... }, { rotate = ... }, { scale = ... }",
        ));
    };
    let mut steps = Vec::with_capacity(items.len());
    for (i, item) in items.iter().enumerate() {
        let t = Table::open(
            ctx,
            item,
            format!("{path}[{i}]"),
            &["translate", "rotate", "scale"],
        )?;
        let entries = t.sorted();
        let Some((key, value)) = entries.first() else {
            return Err(ctx.err(
                ErrorKind::MissingField,
                item.span(),
                &t.path,
                "expected exactly one of translate, rotate, scale, found an empty table".into(),
            ));
        };
        if let Some((second, _)) = entries.get(1) {
            return Err(ctx.err(
                ErrorKind::Conflict,
                second.span(),
                &t.path(second.get_ref()),
                format!(
                    "a transform step has exactly one key, and this one already has `{}`",
                    key.get_ref()
                ),
            ));
        }
        let field = t.path(key.get_ref());
        steps.push(match key.get_ref().as_ref() {
            "translate" => Transform::Translate(Vec3::from_array(vector(
                ctx,
                value,
                &field,
                "an offset (x, y, z)",
                None,
            )?)),
            "scale" => match value.get_ref() {
                DeValue::Integer(_) | DeValue::Float(_) => {
                    Transform::Scale(Vec3::splat(number(ctx, value, &field)?))
                }
                DeValue::Array(_) => Transform::Scale(Vec3::from_array(vector(
                    ctx,
                    value,
                    &field,
                    "scale factors (x, y, z)",
                    None,
                )?)),
                _ => {
                    return Err(ctx.wrong_type(value, &field, "a number or an array of 3 numbers"));
                }
            },
            _ => {
                let r = Table::open(ctx, value, field, &["angle", "axis"])?;
                let angle = r.required_number("angle")?;
                let axis = r.required("axis", "the rotation axis (x, y, z)")?;
                let axis = vector::<3>(ctx, axis, &r.path("axis"), "an axis (x, y, z)", None)?;
                if axis == [0.0; 3] {
                    return Err(ctx.err(
                        ErrorKind::OutOfRange,
                        r.span_of("axis"),
                        &r.path("axis"),
                        "expected an axis that is not zero, found (0, 0, 0)".into(),
                    ));
                }
                Transform::Rotate {
                    angle,
                    axis: Vec3::from_array(axis),
                }
            }
        });
    }
    Ok(steps)
}

fn parse_shadow<'t>(ctx: &Ctx<'_>, v: &'t Value<'_>, path: String) -> Result<PendingShadow<'t>> {
    let t = Table::open(
        ctx,
        v,
        path,
        &["receiver", "light", "plane", "color", "casters"],
    )?;
    t.required("receiver", "the name of an object")?;
    let receiver = t.string("receiver")?.unwrap_or(("", t.span.clone()));
    let light_value = t.required("light", "a light id")?;
    let light = (
        integer(ctx, light_value, &t.path("light"), 0, 7)? as u8,
        light_value.span(),
    );
    let plane = t.vector(
        "plane",
        Shadow::DEFAULT_PLANE.to_array(),
        "a plane (a, b, c, d)",
    )?;
    if plane[..3] == [0.0; 3] {
        return Err(ctx.err(
            ErrorKind::OutOfRange,
            t.span_of("plane"),
            &t.path("plane"),
            format!(
                "expected a plane whose (a, b, c) is not all zero, found ({}, {}, {}, {})",
                plane[0], plane[1], plane[2], plane[3]
            ),
        ));
    }
    let color = t.rgba(
        "color",
        Shadow::DEFAULT_COLOR,
        non_negative,
        "components >= 0",
    )?;
    let casters = match t.get("casters") {
        None => None,
        Some(v) => {
            let field = t.path("casters");
            let DeValue::Array(items) = v.get_ref() else {
                return Err(ctx.wrong_type(v, &field, "an array of object names"));
            };
            let mut names = Vec::with_capacity(items.len());
            for (i, item) in items.iter().enumerate() {
                match item.get_ref() {
                    DeValue::String(s) => names.push((s.as_ref(), item.span())),
                    _ => {
                        return Err(ctx.wrong_type(
                            item,
                            &format!("{field}[{i}]"),
                            "an object name (a string)",
                        ));
                    }
                }
            }
            Some(names)
        }
    };
    Ok(PendingShadow {
        path: t.path.clone(),
        receiver,
        light,
        plane: Vec4::from_array(plane),
        color,
        casters,
    })
}
