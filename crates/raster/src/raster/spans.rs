//! What a shader sees: one [`Fragment`], or a [`Span`] of up to [`LANES`] of them, and
//! the lane group that hands a span to a [`SpanShader`] between the tests and the writes.

// Lane and edge loops index several arrays in lockstep, which is what vectorises.
#![allow(clippy::needless_range_loop)]

use illume_math::Vec4;
use illume_math::lanes::{F32s, I32s, LANES, Lane, U32s};

use super::coverage::LANE_BIT;
use super::draw::{store, tests};
use super::lanes::{Lanes, bit_select, rgba8_lanes, tests_lanes};
use super::setup::SetupTriangle;
use crate::framebuffer::Target;
use crate::{DrawState, Varying};

/// What the fragment callback sees for one covered pixel that passed the stencil and depth tests.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fragment<V> {
    /// Window column; the pixel centre is at `x + 0.5`.
    pub x: u32,
    /// Window row in GL coordinates (0 = bottom); the centre is at `y + 0.5`.
    pub y: u32,
    /// Window depth in [0, 1] (`z_w = 0.5 z_ndc + 0.5`), interpolated linearly in screen space.
    pub z: f32,
    /// The varying, perspective-correct: `sum(b_i a_i / w_i) / sum(b_i / w_i)`.
    pub varying: V,
    /// The provoking (last) vertex of the original triangle, unchanged by clipping (flat shading).
    pub provoking: V,
    /// Counter-clockwise in window coordinates (positive snapped area).
    pub front_facing: bool,
}

/// Up to [`LANES`] consecutive pixels of one row of a triangle, handed to a [`SpanShader`] at once.
///
/// Lane `k` is the pixel `(x + k, y)`; only the lanes with bit `k` of `live` set are
/// covered and passed the stencil and depth tests (their depth and stencil are
/// already written), and only their returned colours are stored. The weights are
/// the perspective-correct barycentrics of [`Fragment::varying`]:
/// `weights[i][k] = q_i / (q_0 + q_1 + q_2)` at the pixel centre (the screen-space
/// `l_i` when that sum is not positive and finite), so
/// `sum_i weights[i][k] v_i` is exactly lane `k`'s [`Varying::combine`].
#[derive(Clone, Copy, Debug)]
// The lane arrays first, on a 64-byte boundary: each is then whole cache lines, so the
// rasterizer's stores and the shader's loads of a lane row never straddle two lines.
#[repr(C, align(64))]
pub struct Span<'a, V> {
    /// Window depth per lane, as [`Fragment::z`].
    pub z: [f32; LANES],
    /// Perspective-correct weights of the three vertices, per lane.
    pub weights: [[f32; LANES]; 3],
    /// Window column of lane 0.
    pub x: u32,
    /// Window row in GL coordinates (0 = bottom) of lane 0.
    pub y: u32,
    /// Lanes per row: lane `k` is pixel `(x + k % width, y + k / width)`. [`LANES`] for a
    /// run along one row; 4 for a 4 x 4 block (a small triangle).
    pub width: u32,
    /// The lanes to shade: bit `k` set for lane `k` ([`Self::is_live`]); higher bits are 0.
    pub live: u32,
    /// The varyings of the three (clipped) vertices.
    pub varying: [&'a V; 3],
    /// The provoking vertex's varying, as [`Fragment::provoking`].
    pub provoking: &'a V,
    /// Counter-clockwise in window coordinates.
    pub front_facing: bool,
}

impl<V: Varying> Span<'_, V> {
    /// Whether lane `k` is to be shaded: bit `k` of [`Self::live`] (false for `k >= LANES`).
    ///
    /// ```
    /// use illume_math::Vec4;
    /// use illume_math::lanes::LANES;
    /// use illume_raster::Span;
    /// let v = Vec4::ZERO;
    /// let span = Span {
    ///     x: 0, y: 0, width: LANES as u32, live: 0b101, z: [0.0; LANES],
    ///     weights: [[0.0; LANES]; 3], varying: [&v, &v, &v], provoking: &v, front_facing: true,
    /// };
    /// assert_eq!((0..LANES + 1).filter(|&k| span.is_live(k)).collect::<Vec<_>>(), [0, 2]);
    /// ```
    #[inline]
    #[must_use]
    pub fn is_live(&self, k: usize) -> bool {
        k < LANES && self.live >> k & 1 == 1
    }

    /// The fragment of lane `k`: what the per-fragment path would pass for its pixel
    /// `(x + k % width, y + k / width)`.
    #[inline]
    #[must_use]
    pub fn fragment(&self, k: usize) -> Fragment<V> {
        let w = [self.weights[0][k], self.weights[1][k], self.weights[2][k]];
        let k32 = k as u32;
        Fragment {
            x: self.x + k32 % self.width,
            y: self.y + k32 / self.width,
            z: self.z[k],
            varying: V::combine(self.varying, w),
            provoking: *self.provoking,
            front_facing: self.front_facing,
        }
    }

    /// Shades lane by lane with `shader` (masked-out lanes get zero): the per-fragment
    /// reference of a [`SpanShader::span`].
    #[inline]
    pub fn per_fragment(&self, mut shader: impl FnMut(&Fragment<V>) -> Vec4) -> [Lane; 4] {
        let mut out = [[0.0; LANES]; 4];
        for k in 0..LANES {
            if self.is_live(k) {
                let c = shader(&self.fragment(k));
                out[0][k] = c.x;
                out[1][k] = c.y;
                out[2][k] = c.z;
                out[3][k] = c.w;
            }
        }
        out
    }
}

/// A shader that colours [`LANES`] pixels at once (structure of arrays).
///
/// `fragment` colours one pixel; `span` colours the live lanes of a [`Span`], one array
/// per channel (r, g, b, a), and must give each live lane the bits `fragment` gives its
/// [`Span::fragment`] ([`Span::per_fragment`] is such a `span`). The rasterizer calls
/// only `span`; `fragment` is the per-pixel definition it is tested against.
///
/// Every closure `Fn(&Fragment<V>) -> Vec4 + Sync` is a `SpanShader` whose `span` is
/// [`Span::per_fragment`] of the closure:
///
/// ```
/// use illume_math::Vec4;
/// use illume_raster::{Fragment, SpanShader};
///
/// fn colour<S: SpanShader<Vec4>>(s: &S, f: &Fragment<Vec4>) -> Vec4 { s.fragment(f) }
/// let f = Fragment { x: 0, y: 0, z: 0.5, varying: Vec4::X, provoking: Vec4::Y, front_facing: true };
/// assert_eq!(colour(&|f: &Fragment<Vec4>| f.provoking, &f), Vec4::Y);
/// ```
pub trait SpanShader<V>: Sync {
    /// The colour of one fragment.
    fn fragment(&self, f: &Fragment<V>) -> Vec4;
    /// The colours of the live lanes of `span` (other lanes are ignored).
    fn span(&self, span: &Span<'_, V>) -> [Lane; 4];
}

impl<V: Varying, F: Fn(&Fragment<V>) -> Vec4 + Sync> SpanShader<V> for F {
    #[inline(always)]
    fn fragment(&self, f: &Fragment<V>) -> Vec4 {
        self(f)
    }
    #[inline(always)]
    fn span(&self, span: &Span<'_, V>) -> [Lane; 4] {
        span.per_fragment(self)
    }
}

/// The triangle a lane group belongs to, with the state and shader it is drawn with.
pub(crate) struct Triangle<'a, V, S> {
    pub(crate) tri: &'a SetupTriangle<V>,
    pub(crate) state: &'a DrawState,
    pub(crate) shader: &'a S,
}

/// Where a lane group lies: lane `k` is pixel `(x + k % COLS, y + k / COLS)` of a group
/// `COLS` wide ([`LANES`] for a run along row `y`, `BLOCK` for a block), of which only
/// the first `rows` rows are in the target and only the lanes with bit `k` of `cover` set
/// are inside the triangle.
pub(crate) struct LaneGroup {
    pub(crate) x: u32,
    pub(crate) y: u32,
    pub(crate) rows: usize,
    pub(crate) cover: u32,
}

/// The perspective-correct weights `q_i * inv`, or the screen-space `l_i = q_i / (1/w_i)`
/// when `inv` is not positive and finite.
#[inline(always)]
pub(crate) fn weights<V>(q: [f32; 3], inv: f32, tri: &SetupTriangle<V>) -> [f32; 3] {
    if inv > 0.0 && inv.is_finite() {
        [q[0] * inv, q[1] * inv, q[2] * inv]
    } else {
        [q[0] / tri.oow[0], q[1] / tri.oow[1], q[2] / tri.oow[2]]
    }
}

/// One lane group ([`LaneGroup`]): the per-pixel tests of its covered lanes in lane
/// order, then one [`SpanShader::span`] call for those that passed, then their colour
/// writes.
///
/// The same framebuffer as the reference's fragment-by-fragment loop, because the
/// shader sees neither the framebuffer nor the other pixels.
#[inline(always)]
pub(crate) fn span_group<const FAST: bool, const COLS: usize, V: Varying, S: SpanShader<V>>(
    target: &mut Target<'_>,
    t: &Triangle<'_, V, S>,
    group: &LaneGroup,
    lanes: &Lanes,
) {
    let (tri, state) = (t.tri, t.state);
    let &LaneGroup { x, y, rows, cover } = group;
    let width = target.width as usize;
    let start = (y - target.y0) as usize * width + x as usize;
    // The framebuffer index of lane k.
    let index = |k: usize| start + (k / COLS) * width + k % COLS;
    // Bit k: lane k passed its tests.
    let mut live = 0u32;
    // When each row of the group has COLS pixels from x on, the tests run in lanes
    // (`pass`: the all-ones mask of the lanes that passed), and so does the colour write
    // unless blending.
    let simd = x as usize + COLS <= width;
    let simd_store = simd && state.color_mask == [true; 4] && state.blend.is_none();
    let mut pass = I32s::ZERO;
    if simd {
        let bit = LANE_BIT;
        let covered = (I32s::splat(cover as i32) & bit).simd_eq(bit);
        pass = tests_lanes::<FAST, COLS>(target, start, rows, covered, lanes.depth, state);
        live = pass.to_bitmask();
    } else {
        let depth = lanes.depth.to_array();
        for (k, &d) in depth.iter().enumerate() {
            if cover & (1 << k) != 0 && tests::<FAST>(target, index(k), d, state) {
                live |= 1 << k;
            }
        }
    }
    if live == 0 {
        return;
    }
    // Only the lanes that passed need their weights (the others are never written), so
    // outside-the-triangle lanes of a narrow group, whose `sum q` may be negative or zero,
    // don't send the group to the per-lane fallback.
    let finite = lanes.inv.simd_gt(F32s::ZERO) & lanes.inv.simd_lt(F32s::INFINITY);
    let w = if finite.to_bitmask() & live == live {
        [
            (lanes.q[0] * lanes.inv).to_array(),
            (lanes.q[1] * lanes.inv).to_array(),
            (lanes.q[2] * lanes.inv).to_array(),
        ]
    } else {
        let (inv, qs) = (lanes.inv.to_array(), lanes.q.map(F32s::to_array));
        let mut w = [[0.0f32; LANES]; 3];
        for k in 0..LANES {
            let wk = weights([qs[0][k], qs[1][k], qs[2][k]], inv[k], tri);
            w[0][k] = wk[0];
            w[1][k] = wk[1];
            w[2][k] = wk[2];
        }
        w
    };
    let span = Span {
        x,
        y,
        width: COLS as u32,
        live,
        z: lanes.z.to_array(),
        weights: w,
        varying: [&tri.varying[0], &tri.varying[1], &tri.varying[2]],
        provoking: &tri.provoking,
        front_facing: tri.front_facing,
    };
    let c = t.shader.span(&span);
    let px = rgba8_lanes(&c);
    if simd_store {
        let mut old = [0u32; LANES];
        for (r, o) in old.chunks_exact_mut(COLS).enumerate().take(rows) {
            for (o, c) in o.iter_mut().zip(&target.color[start + r * width..][..COLS]) {
                *o = u32::from_le_bytes(*c);
            }
        }
        let out = bit_select(pass, px.cast_signed(), U32s::from_array(old).cast_signed())
            .cast_unsigned()
            .to_array();
        for (r, o) in out.chunks_exact(COLS).enumerate().take(rows) {
            for (c, o) in target.color[start + r * width..][..COLS].iter_mut().zip(o) {
                *c = o.to_le_bytes();
            }
        }
    } else {
        let px = px.to_array();
        for k in 0..LANES {
            if live >> k & 1 == 1 {
                store::<FAST>(target, index(k), px[k].to_le_bytes(), state);
            }
        }
    }
}
