//! `[light_model]` and `[[light]]`: `glLightModel` and `glLight` for each light, whose
//! `frame` names the eye, the world or an object (resolved once every object is known).

use std::ops::Range;

use illume_light::Light;
use illume_material::{LightModel, SpecularModel};
use illume_math::{Vec3, Vec4};
use toml::de::DeValue;

use super::objects::Names;
use super::values::{Ctx, Result, Table, Value, integer, join, non_negative};
use crate::error::ErrorKind;
use crate::model::{LightSpace, SceneLight};

/// A light before its frame is resolved.
pub(super) struct PendingLight<'t> {
    light: SceneLight,
    path: String,
    frame: Option<(&'t str, Range<usize>)>,
}

/// `[light_model]`, and its `specular` (an extension: GL's half-vector term or the
/// seed's reflection term).
/// GL's defaults and the half-vector term when the section is left out.
pub(super) fn parse_light_model(root: &Table<'_, '_, '_>) -> Result<(LightModel, SpecularModel)> {
    let ctx = root.ctx;
    let Some(v) = root.get("light_model") else {
        return Ok((LightModel::default(), SpecularModel::HalfVector));
    };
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
            frame: LightSpace::World,
            enabled,
        },
        path: t.path.clone(),
        frame,
    };
    Ok((pending, id_value.span()))
}

/// Every `[[light]]` in file order; a light id used twice is refused at the second.
pub(super) fn parse<'t>(root: &Table<'_, 't, '_>) -> Result<Vec<PendingLight<'t>>> {
    let ctx = root.ctx;
    let mut lights: Vec<PendingLight<'_>> = Vec::new();
    for (v, path) in root.tables("light")? {
        let (pending, id_span) = parse_light(ctx, v, path)?;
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
    Ok(lights)
}

/// The lights with their frames resolved: `"eye"` and `"world"` always mean the camera
/// and the world (even if an object has that name), any other name an object.
pub(super) fn resolve(
    ctx: &Ctx<'_>,
    lights: &[PendingLight<'_>],
    names: &Names<'_>,
) -> Result<Vec<SceneLight>> {
    let mut scene_lights = Vec::with_capacity(lights.len());
    for pending in lights {
        let mut light = pending.light;
        if let Some((name, span)) = &pending.frame {
            light.frame = match *name {
                "eye" => LightSpace::Eye,
                "world" => LightSpace::World,
                _ => match names.index(name) {
                    Some(index) => LightSpace::Object(index),
                    None => {
                        return Err(names.unknown(
                            ctx,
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
    Ok(scene_lights)
}
