//! `[[shadow]]`: a planar shadow of some objects (the casters) on one object (the
//! receiver), from one light; names and the light id are resolved once all are known.

use std::ops::Range;

use illume_math::Vec4;
use toml::de::DeValue;

use super::objects::Names;
use super::values::{Ctx, Result, Table, Value, integer, join, non_negative};
use crate::error::ErrorKind;
use crate::model::{SceneLight, Shadow};

/// A shadow before its names are resolved.
pub(super) struct PendingShadow<'t> {
    path: String,
    receiver: (&'t str, Range<usize>),
    light: (u8, Range<usize>),
    plane: Vec4,
    color: Vec4,
    casters: Option<Vec<(&'t str, Range<usize>)>>,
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

/// Every `[[shadow]]` in file order, its names not yet resolved.
pub(super) fn parse<'t>(root: &Table<'_, 't, '_>) -> Result<Vec<PendingShadow<'t>>> {
    let mut shadows = Vec::new();
    for (v, path) in root.tables("shadow")? {
        shadows.push(parse_shadow(root.ctx, v, path)?);
    }
    Ok(shadows)
}

/// The shadows with their receiver, light and casters resolved (`casters` left out:
/// every one of the `objects` objects but the receiver); at most
/// [`crate::MAX_SHADOW_RECEIVERS`] different receivers.
pub(super) fn resolve(
    ctx: &Ctx<'_>,
    shadows: &[PendingShadow<'_>],
    lights: &[SceneLight],
    names: &Names<'_>,
    objects: usize,
) -> Result<Vec<Shadow>> {
    let mut scene_shadows = Vec::with_capacity(shadows.len());
    let mut receivers: Vec<usize> = Vec::new();
    for s in shadows {
        let (name, span) = &s.receiver;
        let receiver = match names.index(name) {
            Some(index) => index,
            None => {
                return Err(names.unknown(
                    ctx,
                    name,
                    span.clone(),
                    &join(&s.path, "receiver"),
                    &[],
                ));
            }
        };
        let (id, span) = &s.light;
        if !lights.iter().any(|l| l.id == *id) {
            let ids: Vec<String> = lights.iter().map(|l| l.id.to_string()).collect();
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
            None => (0..objects).filter(|&i| i != receiver).collect(),
            Some(list) => {
                let mut casters: Vec<usize> = Vec::with_capacity(list.len());
                for (i, (name, span)) in list.iter().enumerate() {
                    let field = format!("{}.casters[{i}]", s.path);
                    let Some(index) = names.index(name) else {
                        return Err(names.unknown(ctx, name, span.clone(), &field, &[]));
                    };
                    if casters.contains(&index) {
                        return Err(ctx.err(
                            ErrorKind::Duplicate,
                            span.clone(),
                            &field,
                            format!("\"{name}\" is already listed as a caster"),
                        ));
                    }
                    casters.push(index);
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
    Ok(scene_shadows)
}
