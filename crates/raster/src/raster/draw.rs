//! The per-triangle loop: which pixels of a set-up triangle's box go to the lanes, in
//! which groups, and the per-pixel tests and colour writes the lane code falls back on.
//!
//! Every covered pixel is shaded in a lane group ([`super::spans`]): a bounding box at
//! most [`LANES`] wide whose [`BLOCK`] x [`BLOCK`] blocks are fewer than its rows is
//! walked block by block; any other box at most [`LANES`] wide takes one lane group per
//! row, its coverage tested in lanes; a wider box solves each row's covered span exactly
//! in integers ([`span`]) and shades it [`LANES`] pixels at a time. All three give each
//! pixel the bits of the per-pixel reference ([`crate::reference::rasterize`]): the same
//! edge test, the same plane arithmetic, the same fragment order per pixel.

// Lane and edge loops index several arrays in lockstep, which is what vectorises.
#![allow(clippy::needless_range_loop)]

use illume_math::lanes::LANES;

use super::coverage::{cover_group, edge_start, span};
use super::lanes::{BLOCK, RowPlanes, block_lanes};
use super::setup::SetupTriangle;
use super::spans::{LaneGroup, Pending, SpanShader, Triangle, span_group};
use crate::framebuffer::{Rect, Target};
use crate::{DepthFunc, DrawState, Varying};

/// Rasterizes the set-up triangles `tris`, one after the other, into the pixels of `rect`
/// that lie in `target`, in GL's fragment order, shading with `shader`.
///
/// The state's fast path ([`is_fast`]) is chosen and `rect` clipped to the target once
/// for all of them, not per triangle: the band loop of [`crate::draw`], where most
/// triangles cover a few pixels (measured 19.0 -> 16.0 ms a frame on dense against a
/// call per triangle).
///
/// Coverage: the pixel centre `(256 px, 256 py)` is inside when each edge function
/// `E_i = (X_j - X_i)(py - Y_i) - (Y_j - Y_i)(px - X_i)` (exact i64, counter-clockwise
/// order) is `> 0`, or `= 0` on a left edge or a horizontal bottom edge. Attributes are
/// evaluated from absolute pixel coordinates, so the result does not depend on how the
/// framebuffer is cut into rectangles.
///
/// Per covered pixel: stencil test, depth test, stencil update, depth write; then, only
/// for fragments that passed both tests, the shader's colour is written (converted with
/// [`crate::rgba8`], blended when `state.blend` is set). Calling the shader after the
/// tests is equivalent to GL's late tests because our shaders neither discard nor write
/// depth. `state.scissor` is ignored here (pass it in `rect`); `state.cull` was applied
/// at set-up.
pub(crate) fn rasterize_all<'t, V: Varying + 't, S: SpanShader<V>>(
    target: &mut Target<'_>,
    rect: Rect,
    tris: impl Iterator<Item = &'t SetupTriangle<V>>,
    state: &DrawState,
    shader: &S,
) {
    let rect = rect.intersect(&target.rect());
    if rect.is_empty() {
        return;
    }
    if is_fast(state) {
        rasterize_each::<true, V, S>(target, rect, tris, state, shader);
    } else {
        rasterize_each::<false, V, S>(target, rect, tris, state, shader);
    }
}

/// [`rasterize_all`]'s loop over the triangles, `FAST` when [`is_fast`]`(state)`; a
/// [`super::spans::Packer`]'s waiting lanes are marked between triangles and shaded at
/// the end.
#[inline(always)]
fn rasterize_each<'t, const FAST: bool, V: Varying + 't, S: SpanShader<V>>(
    target: &mut Target<'_>,
    rect: Rect,
    tris: impl Iterator<Item = &'t SetupTriangle<V>>,
    state: &DrawState,
    shader: &S,
) {
    let packer = shader.packer();
    let pending = &mut Pending::new();
    for tri in tris {
        let r = rect.intersect(&tri.bounds);
        if !r.is_empty() {
            let t = &Triangle {
                tri,
                state,
                shader,
                packer,
            };
            rasterize_rows::<FAST, V, S>(target, r, t, pending);
            pending.next_triangle();
        }
    }
    if let Some(packer) = packer {
        pending.flush::<FAST, V>(target, state, packer);
    }
}

/// The common state (no stencil, `GL_LESS` depth test with writes, colour written
/// without blending) gets lane groups with those tests compiled in.
#[inline]
fn is_fast(state: &DrawState) -> bool {
    state.stencil.is_none()
        && state.depth_test
        && state.depth_func == DepthFunc::Less
        && state.depth_write
        && state.color_mask == [true; 4]
        && state.blend.is_none()
}

/// One triangle of [`rasterize_all`] over the non-empty rectangle `r`; `FAST` when [`is_fast`]`(state)`.
///
/// A [`super::spans::Packer`]'s partly live groups wait in `pending` ([`span_group`]).
fn rasterize_rows<const FAST: bool, V: Varying, S: SpanShader<V>>(
    target: &mut Target<'_>,
    r: Rect,
    t: &Triangle<'_, V, S>,
    pending: &mut Pending,
) {
    let tri = t.tri;
    // Edge functions at the centre of pixel (r.x0, r.y0), and their steps.
    let (mut row, step_x, step_y) = edge_start(tri, r);
    let cols = i64::from(r.x1 - r.x0);
    let (bw, bh) = (r.x1 - r.x0, r.y1 - r.y0);
    let block = BLOCK as u32;
    if bw <= LANES as u32 && bw.div_ceil(block) * bh.div_ceil(block) < bh {
        // A small box: BLOCK x BLOCK lane groups, fewer than its rows would take.
        for by in (r.y0..r.y1).step_by(BLOCK) {
            for bx in (r.x0..r.x1).step_by(BLOCK) {
                let (c, rr) = (i64::from(bx - r.x0), i64::from(by - r.y0));
                let e: [i64; 3] = core::array::from_fn(|i| row[i] + c * step_x[i] + rr * step_y[i]);
                let (cols, rows) = ((r.x1 - bx).min(block), (r.y1 - by).min(block));
                let cover = cover_group::<BLOCK>(&e, &step_x, &step_y, cols, rows);
                if cover != 0 {
                    let group = LaneGroup {
                        x: bx,
                        y: by,
                        rows: rows as usize,
                        cover,
                    };
                    span_group::<FAST, BLOCK, V, S>(
                        target,
                        t,
                        &group,
                        &block_lanes(tri, bx, by),
                        pending,
                    );
                }
            }
        }
        return;
    }
    for y in r.y0..r.y1 {
        let rp = RowPlanes::new(tri, y);
        if cols <= LANES as i64 {
            // A narrow box: the row's coverage as one lane mask, then one lane group.
            let cover = cover_group::<LANES>(&row, &step_x, &step_y, cols as u32, 1);
            if cover != 0 {
                let group = LaneGroup {
                    x: r.x0,
                    y,
                    rows: 1,
                    cover,
                };
                span_group::<FAST, LANES, V, S>(target, t, &group, &rp.lanes(tri, r.x0), pending);
            }
        } else if let Some((k0, k1)) = span(&row, &step_x, cols) {
            // Every pixel of the span is inside all three edges: no per-pixel edge tests,
            // LANES pixels at a time.
            let (xa, xb) = (r.x0 + k0 as u32, r.x0 + k1 as u32);
            let mut x = xa;
            while x < xb {
                let n = (xb - x).min(LANES as u32);
                let group = LaneGroup {
                    x,
                    y,
                    rows: 1,
                    cover: (1u32 << n) - 1,
                };
                span_group::<FAST, LANES, V, S>(target, t, &group, &rp.lanes(tri, x), pending);
                x += n;
            }
        }
        for i in 0..3 {
            row[i] += step_y[i];
        }
    }
}

/// Stencil test, depth test, stencil update and depth write of one pixel; whether it passed.
#[inline(always)]
pub(crate) fn tests<const FAST: bool>(
    target: &mut Target<'_>,
    idx: usize,
    depth: u32,
    state: &DrawState,
) -> bool {
    if FAST {
        // No stencil, depth test and write on, colour written unblended (see `is_fast`).
        if depth >= target.depth[idx] {
            return false;
        }
        target.depth[idx] = depth;
        return true;
    } else if let Some(st) = &state.stencil {
        let s = target.stencil[idx];
        if !st.func.passes(st.reference, st.value_mask, s) {
            target.stencil[idx] = st.update(st.fail, s);
            return false;
        }
        if state.depth_test && !state.depth_func.passes(depth, target.depth[idx]) {
            target.stencil[idx] = st.update(st.depth_fail, s);
            return false;
        }
        target.stencil[idx] = st.update(st.depth_pass, s);
    } else if state.depth_test && !state.depth_func.passes(depth, target.depth[idx]) {
        return false;
    }
    if state.depth_test && state.depth_write {
        target.depth[idx] = depth;
    }
    true
}

/// Writes the 8-bit colour `src` of one pixel that passed (blended when `state.blend`
/// is set), under the colour mask.
#[inline(always)]
pub(crate) fn store<const FAST: bool>(
    target: &mut Target<'_>,
    idx: usize,
    src: [u8; 4],
    state: &DrawState,
) {
    let dst = &mut target.color[idx];
    if FAST {
        *dst = src;
        return;
    }
    let new = match state.blend {
        Some(b) => b.apply(src, *dst),
        None => src,
    };
    if state.color_mask == [true; 4] {
        *dst = new;
    } else {
        for i in 0..4 {
            if state.color_mask[i] {
                dst[i] = new[i];
            }
        }
    }
}
