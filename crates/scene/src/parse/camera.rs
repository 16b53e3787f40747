//! `[camera]`: `gluLookAt`'s eye, center and up, and one projection (`perspective`,
//! `ortho` or `frustum`).

use illume_math::Vec3;
use toml::de::DeTable;

use super::values::{Result, Table, Value};
use crate::error::ErrorKind;
use crate::model::{Camera, Projection};

/// `[camera]`, or GL's default camera and projection when the section is left out.
pub(super) fn parse(root: &Table<'_, '_, '_>) -> Result<Camera> {
    let ctx = root.ctx;
    match root.get("camera") {
        None => parse_camera(&Table::from_entries(
            ctx,
            &DeTable::new(),
            0..0,
            "camera".into(),
            &[],
        )?),
        Some(v) => parse_camera(&Table::open(
            ctx,
            v,
            "camera".into(),
            &["eye", "center", "up", "perspective", "ortho", "frustum"],
        )?),
    }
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
