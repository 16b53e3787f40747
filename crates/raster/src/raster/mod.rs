//! Triangles, from clip space to the framebuffer, one idea per module:
//!
//! - [`clip`]: clip masks and Sutherland-Hodgman against the view volume (Mesa's order
//!   and arithmetic);
//! - [`setup`]: window coordinates, snapping, facing and culling, bounding boxes and
//!   attribute planes ([`SetupTriangle`]), the per-vertex half once per draw;
//! - [`coverage`]: exact integer edge functions, a row's covered span, a lane group's
//!   coverage mask;
//! - [`lanes`]: the planes, depth and colour conversions and the stencil and depth tests
//!   of [`illume_math::lanes::LANES`] pixels at once;
//! - [`spans`]: what a shader sees ([`Fragment`], [`Span`], [`SpanShader`]) and the lane
//!   group that calls it between the tests and the writes; a costly shader's [`Packer`],
//!   whose partly live groups wait in `Pending` to be shaded in full ones;
//! - [`draw`]: the per-triangle loop choosing blocks, rows or spans, and the per-pixel
//!   tests and writes.
//!
//! The tiled draw over all cores is [`crate::draw`]; the per-pixel oracle is
//! [`crate::reference`](mod@crate::reference).

mod clip;
mod coverage;
mod draw;
mod lanes;
mod setup;
mod spans;
#[cfg(test)]
mod tests;

pub(crate) use clip::{ClipVert, clip_mask, interp, plane_dist};
pub(crate) use coverage::edge_start;
pub(crate) use draw::{rasterize_all, store, tests};
pub(crate) use lanes::RowPlanes;
pub(crate) use setup::{FIXED_ONE, VertexTable, Viewport, Window, setup_each};
pub use setup::{SUBPIXEL_BITS, SetupTriangle, Vertex};
pub(crate) use spans::weights;
pub use spans::{Fragment, INPUTS, Inputs, Packer, Span, SpanShader};
