//! A triangle, line and point rasterizer with llvmpipe's exact coverage rules. It knows nothing of lighting.
//!
//! It takes vertices in homogeneous clip space carrying an opaque
//! [`Varying`], and calls back once per fragment that passes the stencil and
//! depth tests; the callback returns the fragment's RGBA colour.
//!
//! Conventions (GL-REFERENCE.md section 4, measured on Mesa 22.3 llvmpipe):
//!
//! 1. **Window coordinates are GL's**: origin bottom-left, y up; pixel `(x, y)`
//!    has its centre at `(x + 0.5, y + 0.5)`. The viewport is
//!    [`DrawState::viewport`] (the whole framebuffer by default) with Mesa's
//!    transform, depth range [0, 1]: `z_w = 0.5 z_ndc + 0.5`.
//! 2. **Clipping** against the full view volume `-w <= x, y, z <= w`, no guard
//!    band, in Mesa's plane order and arithmetic; attributes are interpolated
//!    linearly in clip space; only `w > 0` survives. Non-finite clip
//!    coordinates drop the triangle.
//! 3. **Snapping** to 1/256 pixel, `round_half_even((x_w - 0.5) * 256)`, done
//!    for y in llvmpipe's y-down space and mirrored (see [`reference::setup`]).
//!    Exact i64 edge functions; a centre exactly on an edge belongs to a left
//!    edge or a horizontal bottom edge, never to a right or horizontal top
//!    edge, so triangles sharing an edge never both cover a pixel and closed
//!    meshes leave no gaps. Zero snapped area: dropped. Facing: positive
//!    snapped area (counter-clockwise) is front; [`CullFace`] uses it.
//! 4. **Attributes** come from the *unsnapped* positions, as in llvmpipe's
//!    setup: per triangle, f32 plane equations (computed in f64, then rounded)
//!    of `q_i = l_i / w_i`, evaluated at the pixel centre as `(c + b dy) + a dx`
//!    relative to the triangle's vertex 0; varyings are perspective-correct with
//!    weights `q_i / sum q` (one reciprocal per pixel). Window z is linear in
//!    screen space and bit for bit llvmpipe's: its f32 set-up plane from vertex 0
//!    (after the clockwise swap) and its interpolator's two FMAs in its top-down
//!    pixel coordinates (see [`reference::setup`], rule 7), so depth ties between
//!    overlapping triangles resolve as on llvmpipe.
//! 5. **Depth** is 24-bit: [`depth24`]`(z) = round_half_even(z * 16777215)`,
//!    compared as integers with `GL_LESS`, cleared to [`DEPTH_MAX`].
//!    **Colour** is RGBA8: [`unorm8`]`(c) = round_half_even(clamp(c) * 255)`,
//!    NaN to 0; blending is llvmpipe's 8-bit arithmetic ([`blend_src_alpha`]).
//!    **Stencil** is 8-bit with GL's functions and operations.
//! 6. **Fragment order** per pixel: scissor, stencil test, depth test,
//!    stencil update, depth write, shader, blend, colour write. The shader runs
//!    only for fragments that pass both tests (an early test, equivalent to
//!    GL's late one because shaders neither discard nor write depth).
//! 7. **Tiling**: each triangle is set up once, then rasterized band by band
//!    (32-row bands on all cores); edge functions are exact and
//!    attributes are evaluated from absolute pixel coordinates, so the output does
//!    not depend on the tiling or the thread count. No allocation once [`Bins`]
//!    has grown, and no dynamic dispatch per pixel; the work per triangle is its
//!    clamped bounding box, shaded [`illume_math::lanes::LANES`] pixels at a time.
//! 8. **Points and lines** of width 1 ([`draw_points`], [`draw_lines`]) follow
//!    llvmpipe's own rules, not the triangles': points are culled (not clipped) outside
//!    the view volume and cover the pixel of their snapped position; segments are
//!    clipped like Mesa's `do_clip_line`, drawn by the diamond-exit rule as llvmpipe's
//!    4-edge quads, with attributes varying along the major axis only. They share the
//!    per-fragment path (rule 6) with triangles.
//!
//! One way to draw triangles, [`draw`]; [`reference`](mod@reference)(mod@reference) is the per-pixel oracle it is
//! tested against. The layout: `raster/` (clip, setup, coverage, lanes, spans, draw:
//! one triangle), `tiled` (binning and bands: [`draw`]), `reference`, `lines` and
//! `points`, `framebuffer`, `state` (the GL state a draw runs under), `varying`.
//!
//! ```
//! use illume_math::Vec4;
//! use illume_raster::{Bins, DrawState, Fragment, Framebuffer, Vertex, draw};
//!
//! let mut fb = Framebuffer::new(8, 8);
//! fb.clear(Vec4::new(0.0, 0.0, 0.0, 1.0));
//! let tri = [
//!     Vertex { clip: Vec4::new(-1.0, -1.0, 0.0, 1.0), varying: Vec4::new(1.0, 0.0, 0.0, 1.0) },
//!     Vertex { clip: Vec4::new(1.0, -1.0, 0.0, 1.0), varying: Vec4::new(0.0, 1.0, 0.0, 1.0) },
//!     Vertex { clip: Vec4::new(-1.0, 1.0, 0.0, 1.0), varying: Vec4::new(0.0, 0.0, 1.0, 1.0) },
//! ];
//! let shader = |f: &Fragment<Vec4>| f.varying;
//! draw(&mut fb, &DrawState::default(), &tri, &[[0, 1, 2]], &shader, &mut Bins::default());
//! assert_ne!(fb.color_at(0, 0), Some([0, 0, 0, 255])); // bottom-left is covered
//! assert_eq!(fb.color_at(7, 7), Some([0, 0, 0, 255])); // top-right is not
//! let png_bytes = fb.to_rgba8_top_down();
//! assert_eq!(png_bytes.len(), 8 * 8 * 4);
//! ```

mod framebuffer;
mod lines;
mod points;
mod raster;
pub mod reference;
mod state;
mod tiled;
mod varying;

pub use framebuffer::{
    DEPTH_MAX, Framebuffer, MAX_DIMENSION, Rect, Target, depth24, rgba8, round_half_even_unit,
    unorm8,
};
pub use lines::draw_lines;
pub use points::draw_points;
pub use raster::{
    Fragment, INPUTS, Inputs, Packer, SUBPIXEL_BITS, SetupTriangle, Span, SpanShader, Vertex,
};
pub use state::{
    BlendFactor, BlendFunc, DepthFunc, DrawState, StencilFunc, StencilOp, StencilState,
    blend_src_alpha,
};
#[doc(hidden)]
pub use tiled::set_up_only;
pub use tiled::{BATCH, Bins, draw, draw_reading};
pub use varying::Varying;

/// Which faces `glCullFace` discards (front faces wind counter-clockwise in window coordinates).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum CullFace {
    /// `GL_CULL_FACE` disabled.
    #[default]
    None,
    /// `GL_BACK`.
    Back,
    /// `GL_FRONT`.
    Front,
}

impl CullFace {
    /// Whether a triangle with this facing is discarded: `Back` discards back faces, `Front` front faces.
    #[must_use]
    pub fn discards(self, front_facing: bool) -> bool {
        match self {
            CullFace::None => false,
            CullFace::Back => !front_facing,
            CullFace::Front => front_facing,
        }
    }
}

/// The README's example, compiled and run as a doctest.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
