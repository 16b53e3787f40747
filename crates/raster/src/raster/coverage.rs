//! Coverage: the exact integer edge functions of a set-up triangle, stepped from pixel
//! to pixel, a row's covered span solved in integers, and a lane group's coverage mask.

// Lane and edge loops index several arrays in lockstep, which is what vectorises.
#![allow(clippy::needless_range_loop)]

use illume_math::lanes::{I32s, LANES};

use super::lanes::BLOCK;
use super::setup::{FIXED_ONE, SetupTriangle, ceil_div, floor_div};
use crate::framebuffer::Rect;

/// Edge values `E_i + bias_i - 1` at the centre of pixel `(r.x0, r.y0)` and their x and y steps.
#[inline]
pub(crate) fn edge_start<V>(tri: &SetupTriangle<V>, r: Rect) -> ([i64; 3], [i64; 3], [i64; 3]) {
    let mut row = [0i64; 3];
    let mut step_x = [0i64; 3];
    let mut step_y = [0i64; 3];
    let (px0, py0) = (i64::from(r.x0) * FIXED_ONE, i64::from(r.y0) * FIXED_ONE);
    for i in 0..3 {
        let j = (i + 1) % 3;
        let (fxi, fyi) = (i64::from(tri.fx[i]), i64::from(tri.fy[i]));
        let dx = i64::from(tri.fx[j]) - fxi;
        let dy = i64::from(tri.fy[j]) - fyi;
        // E + bias > 0  <=>  E + bias - 1 >= 0.
        row[i] = dx * (py0 - fyi) - dy * (px0 - fxi) + i64::from(tri.bias[i]) - 1;
        step_x[i] = -dy * FIXED_ONE;
        step_y[i] = dx * FIXED_ONE;
    }
    (row, step_x, step_y)
}

/// The columns `k0..k1` (relative, within `0..cols`) where all three edge values
/// `e_i + k step_i` are `>= 0`, solved exactly in integers; `None` when empty.
///
/// For `step > 0` the edge holds from `ceil(-e / step)` on, for `step < 0` up to
/// `floor(e / -step)`, for `step = 0` everywhere or nowhere. This is the same set
/// of pixels as testing `e_i + k step_i >= 0` at every `k` (tested against that).
/// (An f64 estimate with integer checks was measured 25% slower on the Gouraud bench
/// scenes than these i64 divisions.)
#[inline]
pub(crate) fn span(e: &[i64; 3], step: &[i64; 3], cols: i64) -> Option<(i64, i64)> {
    let (mut k0, mut k1) = (0i64, cols);
    for i in 0..3 {
        let (e, s) = (e[i], step[i]);
        if s > 0 {
            k0 = k0.max(ceil_div(-e, s));
        } else if s < 0 {
            k1 = k1.min(floor_div(e, -s) + 1);
        } else if e < 0 {
            return None;
        }
    }
    (k0 < k1).then_some((k0, k1))
}

/// The coverage of a lane group whose lane `k` is the pixel `k % COLS` columns right and
/// `k / COLS` rows up of the pixel where the edge values are `e` (`COLS` is [`LANES`] for
/// a run along a row, [`BLOCK`] for a block): bit `k` set where all three
/// `e_i + col sx_i + row sy_i` are `>= 0`, for `col < cols` and `row < rows` only. In i32
/// lanes when every value fits, else in i64 lane by lane (the same bits).
#[inline(always)]
pub(crate) fn cover_group<const COLS: usize>(
    e: &[i64; 3],
    sx: &[i64; 3],
    sy: &[i64; 3],
    cols: u32,
    rows: u32,
) -> u32 {
    // |e| < 2^29 and |sx|, |sy| < 2^25: e + 15 sx + 3 sy stays below 2^31.
    const LIMIT: i64 = 1 << 29;
    const STEP_LIMIT: i64 = 1 << 25;
    let (col, row) = if COLS == BLOCK {
        (BLOCK_COL, BLOCK_ROW)
    } else {
        (LANE_INDEX, I32s::ZERO)
    };
    let fits =
        (0..3).all(|i| e[i].abs() < LIMIT && sx[i].abs() < STEP_LIMIT && sy[i].abs() < STEP_LIMIT);
    let inside = if fits {
        let mut acc = I32s::ZERO;
        for i in 0..3 {
            acc |= I32s::splat(e[i] as i32)
                + col * I32s::splat(sx[i] as i32)
                + row * I32s::splat(sy[i] as i32);
        }
        // A lane is inside when the OR of its values is non-negative (no sign bit).
        acc.simd_gt(I32s::splat(-1)).to_bitmask()
    } else {
        let mut bits = 0u32;
        for k in 0..LANES {
            let (c, r) = ((k % COLS) as i64, (k / COLS) as i64);
            if (0..3).all(|i| e[i] + c * sx[i] + r * sy[i] >= 0) {
                bits |= 1 << k;
            }
        }
        bits
    };
    // The lanes inside the cols x rows corner of the group.
    let col_mask = (1u32 << cols) - 1;
    let mut in_rect = 0u32;
    for r in 0..rows {
        in_rect |= col_mask << (COLS as u32 * r);
    }
    inside & in_rect
}

/// `k % BLOCK` as integers.
pub(crate) const BLOCK_COL: I32s =
    I32s::from_array([0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3]);

/// `k / BLOCK` as integers.
pub(crate) const BLOCK_ROW: I32s =
    I32s::from_array([0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3]);

/// `k` in lane `k`.
pub(crate) const LANE_INDEX: I32s =
    I32s::from_array([0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15]);

/// `1 << k` in lane `k`.
pub(crate) const LANE_BIT: I32s = I32s::from_array([
    1,
    1 << 1,
    1 << 2,
    1 << 3,
    1 << 4,
    1 << 5,
    1 << 6,
    1 << 7,
    1 << 8,
    1 << 9,
    1 << 10,
    1 << 11,
    1 << 12,
    1 << 13,
    1 << 14,
    1 << 15,
]);
