//! `[output]`: the image's size and background.

use super::values::{Result, Table, integer, unit_interval};
use crate::model::Output;

/// `[output]`: the image's size (1..=16384 pixels each way) and `glClearColor`.
pub(super) fn parse(root: &Table<'_, '_, '_>) -> Result<Output> {
    let ctx = root.ctx;
    let Some(v) = root.get("output") else {
        return Ok(Output::default());
    };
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
