//! `[[object]]`: a mesh with its transform, shading, material and colour state, and the
//! names by which lights and shadows refer to objects.

use std::collections::HashMap;
use std::ops::Range;
use std::path::PathBuf;

use illume_material::{ColorMaterial, Material};
use illume_math::{Vec3, Vec4};
use illume_mesh::Mesh;
use illume_raster::CullFace;
use illume_shade::{NormalSource, ShadeModel};
use toml::de::DeValue;

use super::meshes::{MeshSpec, parse_mesh};
use super::values::{Ctx, Result, Table, Value, number, vector};
use crate::error::{ErrorKind, SceneError, capped_list, closest};
use crate::model::{MeshSource, Object, Transform};

/// The objects' names, each with its object's index and where it is written.
pub(super) struct Names<'t> {
    names: HashMap<&'t str, (usize, Range<usize>)>,
}

impl Names<'_> {
    /// The index of the object named `name`.
    pub(super) fn index(&self, name: &str) -> Option<usize> {
        self.names.get(name).map(|&(index, _)| index)
    }

    /// "no object is named NAME; did you mean ...? (expected one of: ...)" at `span`,
    /// `extra` (such as `"eye"`, `"world"`) listed first among the names expected, then
    /// the objects' names in file order.
    pub(super) fn unknown(
        &self,
        ctx: &Ctx<'_>,
        name: &str,
        span: Range<usize>,
        field: &str,
        extra: &[&str],
    ) -> SceneError {
        let object_names = || self.names.keys().copied();
        let hint = closest(name, object_names().chain(extra.iter().copied()))
            .map_or(String::new(), |c| format!("; did you mean \"{c}\"?"));
        let mut known: Vec<&str> = extra.iter().copied().chain(object_names()).collect();
        known[extra.len()..].sort_by_key(|n| self.names[n].0);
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
    }
}

/// Every `[[object]]` in file order, and their names; a name used twice is refused at
/// the second.
pub(super) fn parse<'t>(root: &Table<'_, 't, '_>) -> Result<(Vec<PendingObject<'t>>, Names<'t>)> {
    let ctx = root.ctx;
    let mut objects = Vec::new();
    let mut names: HashMap<&str, (usize, Range<usize>)> = HashMap::new();
    for (v, path) in root.tables("object")? {
        let (pending, name) = parse_object(ctx, v, path)?;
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
    Ok((objects, Names { names }))
}

/// An object before its mesh is built.
pub(super) struct PendingObject<'t> {
    pub(super) object: Object,
    pub(super) mesh: MeshSpec<'t>,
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
