//! The straightforward rasterizer: every pixel of a triangle's bounding box edge-tested,
//! one fragment at a time, on the calling thread. It is the oracle the tests hold
//! [`crate::draw`] to, byte for byte, and the draw of callers that need a shader that
//! mutates (`FnMut`), such as one recording every fragment.
//!
//! It shares the set-up ([`setup`]) and the per-pixel rules with [`crate::draw`]: the
//! same exact edge functions, the same f32 plane arithmetic (`(c + b dy) + a dx`, and
//! window z's two FMAs), the
//! same stencil, depth and colour operations in the same order. What it does not share
//! is how the pixels are found (no span solving, no lanes, no bands), which is what the
//! comparison checks.
//!
//! ```
//! use illume_math::{Vec2, Vec4};
//! use illume_raster::{Bins, DrawState, Fragment, Framebuffer, Vertex, draw, reference};
//!
//! let v = |x: f32, y: f32| Vertex { clip: Vec4::new(x, y, 0.0, 1.0), varying: Vec2::new(x, y) };
//! let verts = [v(-1.0, -1.0), v(1.0, -0.8), v(0.2, 1.0)];
//! let shader = |f: &Fragment<Vec2>| f.varying.extend(0.0).extend(1.0);
//! let (mut a, mut b) = (Framebuffer::new(300, 200), Framebuffer::new(300, 200));
//! let mut fragments = 0;
//! reference::draw(&mut a, &DrawState::default(), &verts, &[[0, 1, 2]], |f| {
//!     fragments += 1;
//!     shader(f)
//! });
//! draw(&mut b, &DrawState::default(), &verts, &[[0, 1, 2]], &shader, &mut Bins::default());
//! assert_eq!(a, b);
//! assert!(fragments > 10_000);
//! ```

// Lane and edge loops index several arrays in lockstep, which is what vectorises.
#![allow(clippy::needless_range_loop)]

use illume_math::Vec4;

use crate::framebuffer::{Rect, Target, depth24, rgba8};
use crate::raster::{RowPlanes, SetupTriangle, edge_start, setup_each, store, tests, weights};
use crate::{CullFace, DrawState, Fragment, Framebuffer, Varying, Vertex};

/// Clips, snaps and culls an indexed triangle list for a `width` x `height` viewport
/// (`glViewport(0, 0, width, height)`): the triangles [`rasterize`] draws, in draw order.
///
/// The rules (those of [`crate::draw`]):
///
/// 1. A triangle with an index out of range, or with a non-finite clip coordinate (NaN,
///    infinity) is dropped.
/// 2. Clipping is against the full view volume `-w <= x, y, z <= w` (no guard band),
///    planes in Mesa's order (`x <= w`, `x >= -w`, `y <= w`, `y >= -w`, `z >= -w`,
///    `z <= w`), only the planes some vertex is outside of; a new vertex is
///    `out + t (in - out)` with `t = d_out / (d_out - d_in)` taken from the vertex nearer
///    the plane. The polygon `p0..pn` is emitted as the fan `(p[i-1], p[i], p0)`, and
///    every piece keeps the original triangle's last vertex as its provoking vertex.
/// 3. Window coordinates, for the viewport `(x0, y0, w, h)` ([`crate::DrawState::viewport`];
///    `reference::setup` takes the whole framebuffer): `x_w = x (1/w) (w/2) + (w/2 + x0)`,
///    `z_w = z (1/w) 0.5 + 0.5` in f32; `y` is computed in llvmpipe's y-down space
///    (`y_down = y (1/w) (-h/2) + (H - (h/2 + y0))`, `y_w = H - y_down`) because that is
///    where llvmpipe snaps. A vertex of the primitive gets the vertex stage's fused
///    `fma(x (1/w), w/2, w/2 + x0)`, a vertex the clipper made the rounded-step form (Mesa's
///    C clipper). A piece whose `1/w` is not positive and finite is dropped.
/// 4. Snapping: `X = round_half_even((x_w - 0.5) 256)`, and
///    `Y = 256 (H - 1) - round_half_even((y_down - 0.5) 256)`: the same grid as
///    `round_half_even((y_w - 0.5) 256)`, differing only in how exact half-subpixel ties
///    round.
/// 5. Zero snapped area: dropped. Facing: positive snapped area (counter-clockwise) is
///    front; `cull` applies to it. A piece with a snapped coordinate beyond 2^21 pixels
///    (only clipping's rounding on inputs of huge magnitude makes one) is dropped: its
///    edge functions would overflow (so is one whose mirrored row `Y` is outside i32,
///    which needs a viewport over 2^22 rows, far beyond [`crate::MAX_DIMENSION`]).
/// 6. A piece whose attribute planes (window z, `q_i = l_i / w_i`) are not finite at
///    every corner of its bounding box (again only inputs near `f32::MAX`) is dropped, so
///    no fragment ever gets a NaN depth or weight.
/// 7. Window z is llvmpipe's plane (`lp_state_setup.c`, `lp_bld_interp.c`): from the
///    unsnapped y-down window positions of the vertices in set-up order (a clockwise
///    triangle has v0 and v1 swapped), in f32 with every product rounded,
///    `ooa = 1 / ((x0 - x1)(y2 - y0) - (y0 - y1)(x2 - x0))`,
///    `dzdx = (z0 - z1)((y2 - y0) ooa) - (z2 - z0)((y0 - y1) ooa)`,
///    `dzdy = (z2 - z0)((x0 - x1) ooa) - (z0 - z1)((x2 - x0) ooa)`,
///    `a0 = z0 - (dzdx (x0 - 1/2) + dzdy (y0 - 1/2))`; pixel `(x, y)` (GL row `y`) gets
///    `fma(dzdy, H - 1 - y, fma(dzdx, x, a0))` (`f32::mul_add`). When a coefficient is not
///    finite the plane is the constant `((z0 + z1) + z2) / 3`. So the same triangle with
///    its vertices in another order may get other last bits, as on llvmpipe.
#[must_use]
pub fn setup<V: Varying>(
    width: u32,
    height: u32,
    cull: CullFace,
    vertices: &[Vertex<V>],
    triangles: &[[u32; 3]],
) -> Vec<SetupTriangle<V>> {
    let mut out = Vec::new();
    setup_each(width, height, None, cull, vertices, triangles, |t| {
        out.push(t)
    });
    out
}

/// Rasterizes one set-up triangle into the pixels of `rect` that lie in `target`, testing
/// the edge functions at every pixel of the bounding box, in GL's fragment order.
///
/// Coverage: the pixel centre `(256 px, 256 py)` is inside when each edge function
/// `E_i = (X_j - X_i)(py - Y_i) - (Y_j - Y_i)(px - X_i)` (exact i64, counter-clockwise
/// order) is `> 0`, or `= 0` on a left edge or a horizontal bottom edge. Per covered
/// pixel: stencil test, depth test on [`depth24`]`(z)`, stencil update, depth write;
/// then, only for a fragment that passed both, `shader` is called and its colour written
/// (converted with [`rgba8`], blended when `state.blend` is set). `state.scissor` is
/// ignored here (pass it in `rect`); `state.cull` was applied by [`setup`].
pub fn rasterize<V: Varying, F: FnMut(&Fragment<V>) -> Vec4>(
    target: &mut Target<'_>,
    rect: Rect,
    tri: &SetupTriangle<V>,
    state: &DrawState,
    shader: &mut F,
) {
    let r = rect.intersect(&target.rect()).intersect(&tri.bounds);
    if r.is_empty() {
        return;
    }
    let (mut row, step_x, step_y) = edge_start(tri, r);
    for y in r.y0..r.y1 {
        let mut e = row;
        for x in r.x0..r.x1 {
            if (e[0] | e[1] | e[2]) >= 0 {
                fragment(target, tri, state, shader, x, y);
            }
            for i in 0..3 {
                e[i] += step_x[i];
            }
        }
        for i in 0..3 {
            row[i] += step_y[i];
        }
    }
}

/// One covered pixel `(x, y)`: its planes, tests, then (if they pass) the weights, the
/// varying, the shader and the colour write.
///
/// The perspective-correct weights are `q_i * inv` with `inv = 1 / sum q`; when `inv` is
/// not positive and finite (a sum that is not positive, or too small), they fall back to
/// the screen-space barycentrics `l_i = q_i w_i`.
fn fragment<V: Varying, F: FnMut(&Fragment<V>) -> Vec4>(
    target: &mut Target<'_>,
    tri: &SetupTriangle<V>,
    state: &DrawState,
    shader: &mut F,
    x: u32,
    y: u32,
) {
    let (z, q, inv) = RowPlanes::new(tri, y).at(tri, x);
    let idx = target.row_start(y) + x as usize;
    if !tests::<false>(target, idx, depth24(z), state) {
        return;
    }
    let wts = weights(q, inv, tri);
    let frag = Fragment {
        x,
        y,
        z,
        varying: V::combine([&tri.varying[0], &tri.varying[1], &tri.varying[2]], wts),
        provoking: tri.provoking,
        front_facing: tri.front_facing,
    };
    let c = shader(&frag);
    store::<false>(target, idx, rgba8(c), state);
}

/// Draws an indexed triangle list into `fb` (the viewport `state.viewport`, depth
/// range [0, 1]) on the calling thread: `state.clear_first`, then [`setup`] and
/// [`rasterize`] for each triangle in order, restricted to `state.scissor` when set.
///
/// The same framebuffer as [`crate::draw`] (tested), for any `shader` that is a function
/// of its fragment.
///
/// ```
/// use illume_math::{Vec2, Vec4};
/// use illume_raster::{DrawState, Framebuffer, Vertex, reference};
///
/// let mut fb = Framebuffer::new(4, 4);
/// let v = |x: f32, y: f32| Vertex { clip: Vec4::new(x, y, 0.0, 1.0), varying: Vec2::new(x, y) };
/// // A full-screen quad, counter-clockwise.
/// let verts = [v(-1.0, -1.0), v(1.0, -1.0), v(1.0, 1.0), v(-1.0, 1.0)];
/// reference::draw(&mut fb, &DrawState::default(), &verts, &[[0, 1, 2], [0, 2, 3]], |f| {
///     assert!(f.front_facing);
///     Vec4::new(1.0, 0.0, 0.0, 1.0)
/// });
/// assert!(fb.color().iter().all(|&c| c == [255, 0, 0, 255]));
/// assert_eq!(fb.depth_at(0, 0), Some(8_388_608)); // z_w = 0.5
/// ```
pub fn draw<V: Varying>(
    fb: &mut Framebuffer,
    state: &DrawState,
    vertices: &[Vertex<V>],
    triangles: &[[u32; 3]],
    mut shader: impl FnMut(&Fragment<V>) -> Vec4,
) {
    if let Some(c) = state.clear_first {
        fb.clear_rgba8(c);
    }
    let (w, h) = (fb.width(), fb.height());
    let rect = match state.scissor {
        Some(s) => s.intersect(&fb.rect()),
        None => fb.rect(),
    };
    if rect.is_empty() {
        return;
    }
    let mut target = fb.target_writing(state.stencil.is_some());
    setup_each(w, h, state.viewport, state.cull, vertices, triangles, |t| {
        rasterize(&mut target, rect, &t, state, &mut shader);
    });
}
