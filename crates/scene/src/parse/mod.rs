//! From TOML text to a validated [`Scene`]: a walk over toml's spanned document tree,
//! one module per section of the format (`shared/scene-format.md`, "Fields").
//!
//! 1. Syntax ([`document`]): `toml::de::DeTable::parse` gives a tree whose keys and
//!    values carry byte spans; its own errors (not TOML, duplicate keys) become
//!    [`ErrorKind::Syntax`].
//! 2. Structure and ranges, section by section in this order: `output` ([`output`]),
//!    `camera` ([`camera`]), `light_model` and `light` ([`lights`]), `object`
//!    ([`objects`]), `shadow` ([`shadows`]). Every table refuses keys that are not in
//!    the format (the first one in file order, with the closest valid name), every value
//!    is checked for type, length, finiteness and its rule where it is read
//!    ([`values`]), so the error points at the value itself.
//! 3. References: light frames and shadow receivers, casters and lights, once all
//!    names and ids are known.
//! 4. Meshes, last (the expensive part, [`meshes`]): OBJ files are read relative to the
//!    scene file; identical OBJ paths and identical shapes share one `Arc<Mesh>`.
//!
//! Only the first error is reported: each step returns it as soon as it is found, so
//! the order above is the order in which a file's errors are reported.

mod camera;
mod lights;
mod meshes;
mod objects;
mod output;
mod shadows;
mod values;

use std::path::Path;

use toml::Spanned;
use toml::de::DeTable;

use crate::LoadOptions;
use crate::error::ErrorKind;
use crate::model::Scene;
use values::{Ctx, Result, Table};

/// The top-level keys of a scene file: its sections.
const SECTIONS: [&str; 6] = [
    "output",
    "camera",
    "light_model",
    "light",
    "object",
    "shadow",
];

/// See [`crate::parse`].
pub(crate) fn parse_scene(text: &str, file: &Path, options: &LoadOptions) -> Result<Scene> {
    let ctx = Ctx { text, file };
    let document = document(&ctx)?;
    let root = Table::from_entries(
        &ctx,
        document.get_ref(),
        document.span(),
        String::new(),
        &SECTIONS,
    )?;

    let output = output::parse(&root)?;
    let camera = camera::parse(&root)?;
    let (light_model, specular_model) = lights::parse_light_model(&root)?;
    let (objects, names) = objects::parse(&root)?;
    let lights = lights::parse(&root)?;
    let shadows = shadows::parse(&root)?;

    let lights = lights::resolve(&ctx, &lights, &names)?;
    let shadows = shadows::resolve(&ctx, &shadows, &lights, &names, objects.len())?;

    let objects = meshes::build(&ctx, objects, file, options)?;

    Ok(Scene {
        output,
        camera,
        light_model,
        specular_model,
        lights,
        objects,
        shadows,
    })
}

/// The TOML document of `ctx`'s text; a syntax error reads `not valid TOML: REASON`, with
/// the offending text quoted when it is short and on one line.
fn document<'i>(ctx: &Ctx<'i>) -> Result<Spanned<DeTable<'i>>> {
    let text = ctx.text;
    DeTable::parse(text).map_err(|e| {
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
    })
}
