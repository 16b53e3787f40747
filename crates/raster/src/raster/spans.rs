//! What a shader sees: one [`Fragment`], or a [`Span`] of up to [`LANES`] of them, and
//! the lane group that hands a span to a [`SpanShader`] between the tests and the writes.

// Lane and edge loops index several arrays in lockstep, which is what vectorises.
#![allow(clippy::needless_range_loop)]

use illume_math::Vec4;
use illume_math::lanes::{F32s, I32s, LANES, Lane, U32s};

use super::coverage::LANE_BIT;
use super::draw::{store, tests};
use super::lanes::{Lanes, blend_src_alpha_lanes, merge, rgba8_lanes, tests_lanes};
use super::setup::SetupTriangle;
use crate::framebuffer::{Target, row_up};
use crate::{BlendFunc, DrawState, Varying};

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
    /// The shading in two halves ([`Packer`]), for a shader whose `span` costs far more
    /// than moving a lane's inputs (a lighting kernel per pixel): the rasterizer then
    /// gathers the live lanes of partly live groups, of any of the draw's triangles, into
    /// full [`Packer::shade`] calls. `None` (the default): each lane group is one `span`
    /// call, as for a shader that is a few multiply-adds a lane.
    fn packer(&self) -> Option<&dyn Packer<V>> {
        None
    }
}

/// Numbers per lane in [`Inputs`]: enough for an eye position and a normal.
pub const INPUTS: usize = 6;

/// What a [`Packer`] shades a lane from: [`INPUTS`] numbers per lane, one array each.
pub type Inputs = [Lane; INPUTS];

/// A [`SpanShader`]'s shading split at its lanes' inputs, so that lanes of different
/// lane groups and triangles can share one call of the costly half.
///
/// For every span `s`, `shade(&inputs(s), s.live, s.front_facing)` must give each live
/// lane the colour `span(s)` gives it: the same bits where `span` is lane by lane, or
/// within `span`'s own documented bound where a group's result depends on its other
/// lanes (a lane kernel's scalar fallback). A lane's inputs must depend on its own
/// weights and the span's varyings only.
pub trait Packer<V>: Sync {
    /// Each lane's inputs: its varyings combined with its weights (lanes not live may
    /// hold anything).
    fn inputs(&self, span: &Span<'_, V>) -> Inputs;
    /// The colours of the lanes with bit `k` of `live` set, each from its lane of
    /// `inputs`, all of a triangle facing as `front_facing` says (other lanes are
    /// ignored; they may hold the inputs of earlier calls).
    fn shade(&self, inputs: &Inputs, live: u32, front_facing: bool) -> [Lane; 4];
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
    /// The shader's [`SpanShader::packer`].
    pub(crate) packer: Option<&'a dyn Packer<V>>,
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
///
/// With a [`Packer`], a group whose lanes are not all live is gathered into `pending`
/// instead of shaded; so is a full group while lanes of an earlier triangle wait, and
/// else a full group is shaded at once.
#[inline(always)]
pub(crate) fn span_group<const FAST: bool, const COLS: usize, V: Varying, S: SpanShader<V>>(
    target: &mut Target<'_>,
    t: &Triangle<'_, V, S>,
    group: &LaneGroup,
    lanes: &Lanes,
    pending: &mut Pending,
) {
    let (tri, state) = (t.tri, t.state);
    let &LaneGroup { x, y, rows, cover } = group;
    let (width, top_down) = (target.width as usize, target.top_down);
    let start = target.row_start(y) + x as usize;
    // The framebuffer index of lane k.
    let index = move |k: usize| row_up(top_down, width, start, k / COLS) + k % COLS;
    // Bit k: lane k passed its tests.
    let mut live = 0u32;
    // When each row of the group has COLS pixels from x on, the tests run in lanes
    // (`pass`: the all-ones mask of the lanes that passed), and so does the colour write
    // under a full colour mask, unblended or blended with `GL_SRC_ALPHA,
    // GL_ONE_MINUS_SRC_ALPHA` (a planar shadow's: `blend_lanes`).
    let simd = x as usize + COLS <= width;
    let blend_lanes = state.blend == Some(BlendFunc::SRC_ALPHA);
    let simd_store =
        simd && state.color_mask == [true; 4] && (state.blend.is_none() || blend_lanes);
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
    if let Some(packer) = t.packer {
        // A full group waits too when lanes of an earlier triangle, perhaps at its
        // pixels, wait before it (they fill the next call; then its own lanes wait).
        if live != FULL || pending.older {
            pending.push::<FAST, V>(target, t.state, packer, &span, index);
            return;
        }
    }
    let c = t.shader.span(&span);
    let px = rgba8_lanes(&c);
    if simd_store {
        let mut old = [0u32; LANES];
        for (r, o) in old.chunks_exact_mut(COLS).enumerate().take(rows) {
            let i = target.up(start, r);
            for (o, c) in o.iter_mut().zip(&target.color[i..][..COLS]) {
                *o = u32::from_le_bytes(*c);
            }
        }
        let old = U32s::from_array(old);
        let px = if blend_lanes {
            blend_src_alpha_lanes(px, old)
        } else {
            px
        };
        let out = merge(pass, px.cast_signed(), old.cast_signed())
            .cast_unsigned()
            .to_array();
        for (r, o) in out.chunks_exact(COLS).enumerate().take(rows) {
            let i = target.up(start, r);
            for (c, o) in target.color[i..][..COLS].iter_mut().zip(o) {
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

/// Every lane of a group live.
const FULL: u32 = ((1u64 << LANES) - 1) as u32;

/// The live lanes of partly live lane groups, gathered for a [`Packer`]: each lane's
/// inputs and framebuffer index, in the order the groups came (their tests are done and
/// written already; their colours are not).
///
/// The colours are written in that order, one lane after the other, so a pixel two
/// triangles reached gets the later one's colour (blended over the earlier one's), as
/// in GL's order. They are written when [`LANES`] lanes wait, when the facing changes,
/// and when the draw of the band ends; a full group shaded at once never overtakes a
/// waiting lane of an earlier triangle ([`Pending::older`]).
pub(crate) struct Pending {
    n: usize,
    inputs: Inputs,
    index: [usize; LANES],
    front_facing: bool,
    /// Some waiting lane is of a triangle before the one being drawn.
    pub(crate) older: bool,
}

impl Pending {
    pub(crate) fn new() -> Self {
        Pending {
            n: 0,
            inputs: [[0.0; LANES]; INPUTS],
            index: [0; LANES],
            front_facing: true,
            older: false,
        }
    }

    /// Marks the waiting lanes as an earlier triangle's: call between triangles.
    #[inline(always)]
    pub(crate) fn next_triangle(&mut self) {
        self.older = self.n != 0;
    }

    /// Gathers the live lanes of `span`, whose lane `k` is at framebuffer index
    /// `index(k)`, shading whenever [`LANES`] wait.
    #[inline]
    fn push<const FAST: bool, V>(
        &mut self,
        target: &mut Target<'_>,
        state: &DrawState,
        packer: &dyn Packer<V>,
        span: &Span<'_, V>,
        index: impl Fn(usize) -> usize,
    ) {
        if self.n != 0 && self.front_facing != span.front_facing {
            self.flush::<FAST, V>(target, state, packer);
        }
        self.front_facing = span.front_facing;
        let inputs = packer.inputs(span);
        let mut bits = span.live;
        while bits != 0 {
            let k = bits.trailing_zeros() as usize;
            bits &= bits - 1;
            let n = self.n;
            for i in 0..INPUTS {
                self.inputs[i][n] = inputs[i][k];
            }
            self.index[n] = index(k);
            self.n = n + 1;
            if self.n == LANES {
                self.flush::<FAST, V>(target, state, packer);
            }
        }
    }

    /// Shades the waiting lanes in one [`Packer::shade`] call and writes their colours in
    /// order; nothing when none waits.
    #[inline]
    pub(crate) fn flush<const FAST: bool, V>(
        &mut self,
        target: &mut Target<'_>,
        state: &DrawState,
        packer: &dyn Packer<V>,
    ) {
        if self.n == 0 {
            return;
        }
        let live = ((1u64 << self.n) - 1) as u32;
        let px = rgba8_lanes(&packer.shade(&self.inputs, live, self.front_facing)).to_array();
        for (&idx, px) in self.index.iter().zip(px).take(self.n) {
            store::<FAST>(target, idx, px.to_le_bytes(), state);
        }
        self.n = 0;
        self.older = false;
    }
}
