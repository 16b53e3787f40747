//! Points of size 1 with llvmpipe's rules (`GL_POINTS` without point sprites).
//!
//! Mesa 22.3, read in its source (`src/gallium/drivers/llvmpipe/lp_setup_point.c`,
//! `src/gallium/auxiliary/draw/draw_pipe_clip.c`, `st_atom_rasterizer.c`) and checked
//! pixel by pixel against llvmpipe (xtask's `lines_probe` test):
//!
//! 1. **Culling, not clipping**: a point is drawn only when its vertex is inside the
//!    whole view volume `-w <= x, y, z <= w` (Mesa's `clip_point`: no guard band, as
//!    desktop GL leaves `point_line_tri_clip` off). Non-finite clip or window
//!    coordinates draw nothing.
//! 2. **The "legacy" rule** (GL 2.1 section 3.3.1; llvmpipe's `legacy_points`, since
//!    `point_quad_rasterization` is only set for point sprites): size 1 covers exactly
//!    one pixel, found from the window position snapped to 1/256 pixel with
//!    `util_iround` (`trunc(256 v +- 0.5)`, [`crate::draw_lines`]' snap): column
//!    `floor(X / 256)`, and in llvmpipe's y-down space row `floor((Y - 1) / 256)` (the
//!    bottom-edge adjustment), so a point exactly on a pixel boundary belongs to the
//!    pixel right of it and above it, as GL's `floor(x_w)`, `floor(y_w)`. No half-pixel
//!    offset is subtracted.
//!    Window coordinates are the vertex stage's, `fma(x (1/w), sx, tx)` (see
//!    [`crate::draw_lines`]).
//! 3. **Attributes are the vertex's**: window z is constant (linear z of the vertex),
//!    [`Fragment::varying`] and [`Fragment::provoking`] are the vertex's varying
//!    (llvmpipe computes `(a / w) w` for perspective varyings, which can differ from
//!    `a` in the last bit), `front_facing` is true.
//! 4. The fragment then takes the triangles' per-fragment path (scissor, stencil,
//!    depth, shader, blend, colour write); `state.cull` does not apply.

use illume_math::Vec4;

use crate::lines::{shade_pixel, snap_iround};
use crate::raster::{Viewport, clip_mask};
use crate::{DrawState, Fragment, Framebuffer, SUBPIXEL_BITS, Varying, Vertex};

/// Draws points of size 1 into `fb` (the viewport `state.viewport`, depth range [0, 1]).
///
/// Each entry of `points` indexes `vertices`; a point inside the view volume covers one
/// pixel (the module docs give the rule), which takes the per-fragment path of
/// triangles; `shader` is called when it passes the stencil and depth tests, in the
/// order of `points`. `state.clear_first` clears first; `state.scissor` restricts the
/// pixels; `state.cull` is ignored. Indices out of range and non-finite or culled
/// vertices draw nothing.
///
/// ```
/// use illume_math::Vec4;
/// use illume_raster::{draw_points, DrawState, Framebuffer, Vertex};
///
/// let mut fb = Framebuffer::new(4, 4);
/// // Window (1.25, 2.75): pixel (1, 2). Window (2.0, 3.0), a pixel corner: pixel (2, 3).
/// let v = |x: f32, y: f32| Vertex { clip: Vec4::new(x / 2.0 - 1.0, y / 2.0 - 1.0, 0.0, 1.0), varying: () };
/// let mut drawn = Vec::new();
/// draw_points(&mut fb, &DrawState::default(), &[v(1.25, 2.75), v(2.0, 3.0)], &[0, 1], |f| {
///     drawn.push((f.x, f.y));
///     Vec4::ONE
/// });
/// assert_eq!(drawn, [(1, 2), (2, 3)]);
/// ```
#[doc(alias = "GL_POINTS")]
pub fn draw_points<V: Varying>(
    fb: &mut Framebuffer,
    state: &DrawState,
    vertices: &[Vertex<V>],
    points: &[u32],
    mut shader: impl FnMut(&Fragment<V>) -> Vec4,
) {
    if let Some(c) = state.clear_first {
        fb.clear_rgba8(c);
    }
    let (width, height) = (fb.width(), fb.height());
    let rect = match state.scissor {
        Some(s) => s.intersect(&fb.rect()),
        None => fb.rect(),
    };
    if rect.is_empty() {
        return;
    }
    let vp = Viewport::of(width, height, state.viewport);
    let mut target = fb.target_writing(state.stencil.is_some());
    for &i in points {
        let Some(v) = usize::try_from(i).ok().and_then(|i| vertices.get(i)) else {
            continue;
        };
        if !v.clip.is_finite() || clip_mask(v.clip) != 0 {
            continue;
        }
        let w = vp.window_fused(v.clip);
        if !(w.x.is_finite() && w.y_down.is_finite() && w.z.is_finite()) {
            continue;
        }
        let col = snap_iround(w.x) >> SUBPIXEL_BITS;
        let row_down = (snap_iround(w.y_down) - 1) >> SUBPIXEL_BITS;
        if !(0..i64::from(width)).contains(&col) || !(0..i64::from(height)).contains(&row_down) {
            continue;
        }
        let (x, y) = (col as u32, (i64::from(height) - 1 - row_down) as u32);
        if x < rect.x0 || x >= rect.x1 || y < rect.y0 || y >= rect.y1 {
            continue;
        }
        let idx = target.row_start(y) + x as usize;
        shade_pixel(
            &mut target,
            idx,
            x,
            y,
            w.z,
            || v.varying,
            v.varying,
            state,
            &mut shader,
        );
    }
}
