//! Clipping, setup and the per-pixel loop.

// Lane loops index several arrays in lockstep, which is what vectorises.
#![allow(clippy::needless_range_loop)]

use illume_math::Vec4;
use illume_math::lanes::{F32s, I32s, LANES, U32s, clamp01};

use crate::framebuffer::{Rect, Target, depth24, rgba8};
use crate::{
    CullFace, DepthFunc, DrawState, Framebuffer, StencilFunc, StencilOp, StencilState, Varying,
};

/// Number of fractional bits of snapped window coordinates (1/256 pixel), llvmpipe's `FIXED_ORDER`.
pub const SUBPIXEL_BITS: u32 = 8;
pub(crate) const FIXED_ONE: i64 = 1 << SUBPIXEL_BITS;
/// The largest snapped coordinate set up (2^21 pixels): edge products stay below 2^63.
const MAX_SNAPPED: u64 = 1 << 29;

/// A vertex in homogeneous clip space with its varying.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Vertex<V> {
    /// Clip coordinates `(x, y, z, w)`: the view volume is `-w <= x, y, z <= w`.
    pub clip: Vec4,
    /// Data interpolated over the triangle (perspective-correct).
    pub varying: V,
}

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

/// Window coordinates of one vertex, computed exactly as Mesa's draw module does (f32, no FMA).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Window {
    /// `x_ndc * (W/2) + W/2`, with `x_ndc = x * (1/w)`.
    pub(crate) x: f32,
    /// llvmpipe's y-down window y: `y_ndc * (-H/2) + H/2` (GL's `y_w` is `H - y_down`).
    pub(crate) y_down: f32,
    /// `z_ndc * 0.5 + 0.5`.
    pub(crate) z: f32,
    /// `1/w`.
    pub(crate) oow: f32,
}

#[derive(Clone, Copy, Debug)]
pub(crate) struct Viewport {
    half_w: f32,
    half_h: f32,
    pub(crate) height: u32,
}

impl Viewport {
    pub(crate) fn new(width: u32, height: u32) -> Self {
        Viewport {
            half_w: width as f32 * 0.5,
            half_h: height as f32 * 0.5,
            height,
        }
    }

    /// The window coordinates as llvmpipe's vertex stage computes them for points and
    /// lines: `fma(x (1/w), W/2, W/2)` (LLVM's `fmuladd`, fused on FMA hardware), where
    /// [`Self::window`] rounds the product first (the clipper's C arithmetic).
    #[inline]
    pub(crate) fn window_fused(&self, c: Vec4) -> Window {
        let oow = 1.0 / c.w;
        Window {
            x: (c.x * oow).mul_add(self.half_w, self.half_w),
            y_down: (c.y * oow).mul_add(-self.half_h, self.half_h),
            z: (c.z * oow).mul_add(0.5, 0.5),
            oow,
        }
    }

    #[inline]
    pub(crate) fn window(&self, c: Vec4) -> Window {
        let oow = 1.0 / c.w;
        Window {
            x: c.x * oow * self.half_w + self.half_w,
            y_down: c.y * oow * -self.half_h + self.half_h,
            z: c.z * oow * 0.5 + 0.5,
            oow,
        }
    }
}

/// Distances to the six view-volume planes in Mesa's order (bit i of the clip mask):
/// `x <= w`, `x >= -w`, `y <= w`, `y >= -w`, `z >= -w`, `z <= w`; inside when `>= 0`.
#[inline]
pub(crate) fn plane_dist(c: Vec4, plane: usize) -> f32 {
    match plane {
        0 => c.w - c.x,
        1 => c.x + c.w,
        2 => c.w - c.y,
        3 => c.y + c.w,
        4 => c.z + c.w,
        _ => c.w - c.z,
    }
}

#[inline]
pub(crate) fn clip_mask(c: Vec4) -> u8 {
    let mut m = 0;
    for p in 0..6 {
        // NaN counts as outside, as in Mesa's `!(d >= 0)`.
        let d = plane_dist(c, p);
        if d < 0.0 || d.is_nan() {
            m |= 1 << p;
        }
    }
    m
}

#[inline]
fn finite4(c: Vec4) -> bool {
    c.is_finite()
}

/// A triangle after clipping, snapping and culling, ready to be rasterized into any rectangle.
///
/// Produced by [`setup`]; its coverage and attribute planes are fixed, so
/// rasterizing it tile by tile gives exactly the pixels of one full pass.
#[derive(Clone, Copy, Debug)]
pub struct SetupTriangle<V> {
    /// Snapped vertices `(X, Y)` in 1/256 pixel units relative to pixel centres
    /// (pixel `(px, py)` has its centre at `(256 px, 256 py)`), counter-clockwise.
    /// (i32 keeps the struct small: `|X| <= 2^29`, and `|Y|` is checked to fit by [`Snapped::new`].)
    fx: [i32; 3],
    fy: [i32; 3],
    /// `1` for edges that own the pixel centres on them (left or horizontal bottom), else `0`.
    bias: [u8; 3],
    /// Inclusive pixel bounds of the snapped triangle, clamped to the framebuffer.
    bounds: Rect,
    /// The origin of the planes: vertex 0's unsnapped window position (GL orientation).
    ox: f32,
    oy: f32,
    /// f32 planes `c + a dx + b dy` (`dx = x + 0.5 - ox`, `dy = y + 0.5 - oy`) of window z
    /// and of the perspective numerators `q_i = l_i / w_i` (see [`Planes`]).
    planes: Planes,
    /// `1/w` of the three vertices (the fallback weights `q_i w_i` when `sum q_i` is not positive).
    oow: [f32; 3],
    varying: [V; 3],
    provoking: V,
    front_facing: bool,
}

impl<V> SetupTriangle<V> {
    /// Counter-clockwise in window coordinates (positive snapped area).
    #[must_use]
    pub fn front_facing(&self) -> bool {
        self.front_facing
    }

    /// The pixels the triangle may cover: its snapped bounding box clamped to the framebuffer.
    #[must_use]
    pub fn bounds(&self) -> Rect {
        self.bounds
    }
}

/// A polygon vertex during clipping.
#[derive(Clone, Copy)]
pub(crate) struct ClipVert<V> {
    pub(crate) clip: Vec4,
    pub(crate) varying: V,
}

/// Mesa's bound: `2 * (6 + PIPE_MAX_CLIP_PLANES) + 1`; 6 planes need at most 9.
const MAX_POLY: usize = 16;

/// Clips the triangle against the planes in `mask` (Sutherland-Hodgman, Mesa's `do_clip_tri`).
///
/// Returns the polygon length (0 when nothing is left).
fn clip_polygon<V: Varying>(
    tri: [ClipVert<V>; 3],
    mut mask: u8,
    out: &mut [ClipVert<V>; MAX_POLY],
) -> usize {
    let mut a = [tri[0]; MAX_POLY];
    let mut b = [tri[0]; MAX_POLY];
    a[..3].copy_from_slice(&tri);
    let mut n = 3;
    let (mut inl, mut outl) = (&mut a, &mut b);
    while mask != 0 && n >= 3 {
        let plane = mask.trailing_zeros() as usize;
        mask &= !(1 << plane);
        inl[n] = inl[0];
        let mut prev = inl[0];
        let mut dp_prev = plane_dist(prev.clip, plane);
        if !dp_prev.is_finite() {
            return 0;
        }
        let mut count = 0;
        for &vert in &inl[1..=n] {
            let dp = plane_dist(vert.clip, plane);
            if !dp.is_finite() {
                return 0;
            }
            let different_sign = if dp_prev >= 0.0 {
                if count >= MAX_POLY {
                    return 0;
                }
                outl[count] = prev;
                count += 1;
                dp < 0.0
            } else {
                dp >= 0.0
            };
            if different_sign {
                if count >= MAX_POLY {
                    return 0;
                }
                let denom = dp - dp_prev;
                // Interpolate from the vertex nearer the plane, as Mesa does, so
                // that both triangles sharing an edge compute the same point.
                let (t, from, to) = if dp < 0.0 {
                    if -dp < dp_prev {
                        (dp / denom, vert, prev)
                    } else {
                        (-dp_prev / denom, prev, vert)
                    }
                } else if -dp_prev < dp {
                    (-dp_prev / denom, prev, vert)
                } else {
                    (dp / denom, vert, prev)
                };
                outl[count] = interp(t, &from, &to);
                count += 1;
            }
            prev = vert;
            dp_prev = dp;
        }
        core::mem::swap(&mut inl, &mut outl);
        n = count;
    }
    if n < 3 {
        return 0;
    }
    out[..n].copy_from_slice(&inl[..n]);
    n
}

/// `out + t (in - out)` for position and varying (Mesa's `interp`).
#[inline]
pub(crate) fn interp<V: Varying>(t: f32, out: &ClipVert<V>, inn: &ClipVert<V>) -> ClipVert<V> {
    let o = out.clip;
    let i = inn.clip;
    ClipVert {
        clip: Vec4::new(
            o.x + t * (i.x - o.x),
            o.y + t * (i.y - o.y),
            o.z + t * (i.z - o.z),
            o.w + t * (i.w - o.w),
        ),
        varying: V::lerp(&out.varying, &inn.varying, t),
    }
}

/// `round_half_even((c - 0.5) * 256)` in f32, llvmpipe's `subpixel_snap(v - pixel_offset)`.
#[inline]
fn snap(c: f32) -> i64 {
    ((c - 0.5) * FIXED_ONE as f32).round_ties_even() as i64
}

#[inline]
fn floor_div(a: i64, b: i64) -> i64 {
    a.div_euclid(b)
}

#[inline]
fn ceil_div(a: i64, b: i64) -> i64 {
    -(-a).div_euclid(b)
}

/// Sets up one post-clip triangle from its snapped vertices ([`Snapped::new`] has dropped
/// non-finite ones); `None` when it is dropped (zero snapped area, culled, off-screen,
/// planes not finite).
///
/// Inlined into the loop over unclipped triangles (its arguments, passed in memory,
/// would stall on store forwarding); clipped pieces go through [`setup_piece`].
#[inline(always)]
fn setup_one<V: Varying>(
    vp: &Viewport,
    width: u32,
    cull: CullFace,
    v: [Snapped; 3],
    mut varying: [&V; 3],
    provoking: &V,
) -> Option<SetupTriangle<V>> {
    let mut w = [v[0].window, v[1].window, v[2].window];
    let mut fx = [v[0].x, v[1].x, v[2].x];
    let mut fy = [v[0].y, v[1].y, v[2].y];
    let area = (fx[1] - fx[0]) * (fy[2] - fy[0]) - (fx[2] - fx[0]) * (fy[1] - fy[0]);
    if area == 0 {
        return None;
    }
    let front_facing = area > 0;
    if cull.discards(front_facing) {
        return None;
    }
    // Make the order counter-clockwise; for a clockwise triangle swap v0 and v1 (llvmpipe's rotate_fixed_position_01).
    // (Swaps, not `[T; 3]::map`, which is not inlined here.)
    if !front_facing {
        fx.swap(0, 1);
        fy.swap(0, 1);
        w.swap(0, 1);
        varying.swap(0, 1);
    }

    let mut bias = [0u8; 3];
    for i in 0..3 {
        let j = (i + 1) % 3;
        let dx = fx[j] - fx[i];
        let dy = fy[j] - fy[i];
        // Counter-clockwise with y up: left edges run downwards, bottom edges run right.
        bias[i] = u8::from(dy < 0 || (dy == 0 && dx > 0));
    }

    let min_x = ceil_div(*fx.iter().min()?, FIXED_ONE).max(0);
    let max_x = floor_div(*fx.iter().max()?, FIXED_ONE).min(i64::from(width) - 1);
    let min_y = ceil_div(*fy.iter().min()?, FIXED_ONE).max(0);
    let max_y = floor_div(*fy.iter().max()?, FIXED_ONE).min(i64::from(vp.height) - 1);
    if min_x > max_x || min_y > max_y {
        return None;
    }
    let bounds = Rect::new(
        min_x as u32,
        min_y as u32,
        max_x as u32 + 1,
        max_y as u32 + 1,
    );

    let h = f64::from(vp.height);
    let px = [f64::from(w[0].x), f64::from(w[1].x), f64::from(w[2].x)];
    let py = [
        h - f64::from(w[0].y_down),
        h - f64::from(w[1].y_down),
        h - f64::from(w[2].y_down),
    ];
    let (ex1, ey1) = (px[1] - px[0], py[1] - py[0]);
    let (ex2, ey2) = (px[2] - px[0], py[2] - py[0]);
    let farea = ex1 * ey2 - ex2 * ey1;
    let z = [f64::from(w[0].z), f64::from(w[1].z), f64::from(w[2].z)];
    let oow = [
        f64::from(w[0].oow),
        f64::from(w[1].oow),
        f64::from(w[2].oow),
    ];
    let planes = if farea != 0.0 && farea.is_finite() {
        let inv = 1.0 / farea;
        // l1 = (dx ey2 - dy ex2) / area, l2 = (ex1 dy - ey1 dx) / area, l0 = 1 - l1 - l2.
        let (a1, b1, a2, b2) = (ey2 * inv, -ex2 * inv, -ey1 * inv, ex1 * inv);
        let plane = |c: f64, a: f64, b: f64| [c as f32, a as f32, b as f32];
        Planes {
            z: plane(
                z[0],
                (z[1] - z[0]) * a1 + (z[2] - z[0]) * a2,
                (z[1] - z[0]) * b1 + (z[2] - z[0]) * b2,
            ),
            q: [
                plane(oow[0], -oow[0] * (a1 + a2), -oow[0] * (b1 + b2)),
                plane(0.0, oow[1] * a1, oow[1] * b1),
                plane(0.0, oow[2] * a2, oow[2] * b2),
            ],
        }
    } else {
        // No float area: every point takes the vertices' mean.
        let third = 1.0 / 3.0;
        Planes {
            z: [((z[0] + z[1] + z[2]) * third) as f32, 0.0, 0.0],
            q: [
                [(oow[0] * third) as f32, 0.0, 0.0],
                [(oow[1] * third) as f32, 0.0, 0.0],
                [(oow[2] * third) as f32, 0.0, 0.0],
            ],
        }
    };
    let (ox, oy) = (px[0] as f32, py[0] as f32);
    // Rule 6: the planes are linear, so their largest magnitude over the bounding box
    // is at a corner; a piece whose planes overflow there (only inputs of huge
    // magnitude make one) is dropped rather than shading NaN depths.
    let corners = [
        (bounds.x0, bounds.y0),
        (bounds.x1, bounds.y0),
        (bounds.x0, bounds.y1),
        (bounds.x1, bounds.y1),
    ];
    let eval = |p: &[f32; 3], x: u32, y: u32| {
        let (dx, dy) = (x as f32 + 0.5 - ox, y as f32 + 0.5 - oy);
        (p[0] + p[2] * dy) + p[1] * dx
    };
    // Fast path: when `|c| + |a| max|dx| + |b| max|dy|` is far below f32::MAX for every
    // plane, no evaluation in the box can overflow (nor is any coefficient NaN, which
    // fails the comparison), so the exact corner test below cannot fail.
    let (mdx, mdy) = (
        (bounds.x0 as f32 + 0.5 - ox)
            .abs()
            .max((bounds.x1 as f32 + 0.5 - ox).abs()),
        (bounds.y0 as f32 + 0.5 - oy)
            .abs()
            .max((bounds.y1 as f32 + 0.5 - oy).abs()),
    );
    let small = |p: &[f32; 3]| p[0].abs() + p[1].abs() * mdx + p[2].abs() * mdy < 1.0e37;
    let surely_finite =
        small(&planes.z) && small(&planes.q[0]) && small(&planes.q[1]) && small(&planes.q[2]);
    if !surely_finite
        && !corners.iter().all(|&(x, y)| {
            eval(&planes.z, x, y).is_finite() && planes.q.iter().all(|q| eval(q, x, y).is_finite())
        })
    {
        return None;
    }
    // In i32 range: |X| <= MAX_SNAPPED = 2^29 and Y was checked by `Snapped::new`.
    Some(SetupTriangle {
        fx: [fx[0] as i32, fx[1] as i32, fx[2] as i32],
        fy: [fy[0] as i32, fy[1] as i32, fy[2] as i32],
        bias,
        bounds,
        ox,
        oy,
        planes,
        oow: [w[0].oow, w[1].oow, w[2].oow],
        varying: [*varying[0], *varying[1], *varying[2]],
        provoking: *provoking,
        front_facing,
    })
}

/// [`setup_one`] out of line, for the pieces of clipped triangles (rare: not worth the code).
#[inline(never)]
fn setup_piece<V: Varying>(
    vp: &Viewport,
    width: u32,
    cull: CullFace,
    v: [Snapped; 3],
    varying: [&V; 3],
    provoking: &V,
) -> Option<SetupTriangle<V>> {
    setup_one(vp, width, cull, v, varying, provoking)
}

/// The attribute planes of a set-up triangle, f32, relative to its vertex 0.
///
/// Each plane `[c, a, b]` is evaluated at a pixel centre as `(c + b dy) + a dx`
/// (in that order, f32, no FMA) with `dx = (x + 0.5) - ox`, `dy = (y + 0.5) - oy`:
/// window z is `l0 z0 + l1 z1 + l2 z2`, and `q_i = l_i / w_i`, where `l_i` are
/// the screen-space barycentrics of the unsnapped triangle (computed in f64 at
/// setup, then rounded). The perspective-correct weights are `q_i / sum q`.
/// Evaluating from absolute pixel coordinates keeps the output independent of
/// tiling, and the span loop ([`rasterize`]) and the per-pixel loop
/// ([`rasterize_reference`]) use the same arithmetic, so they agree bit for bit.
#[derive(Clone, Copy, Debug)]
struct Planes {
    z: [f32; 3],
    q: [[f32; 3]; 3],
}

/// Per-vertex work shared by all triangles of a draw: clip mask, window coordinates, snapped.
#[derive(Clone, Copy, Debug)]
struct VertexInfo {
    finite: bool,
    mask: u8,
    /// `None` when the vertex would drop any unclipped triangle using it ([`Snapped::new`]).
    snapped: Option<Snapped>,
}

/// A vertex's window coordinates and its snapped position (rules 3-5 of [`setup_each`]).
#[derive(Clone, Copy, Debug)]
struct Snapped {
    window: Window,
    /// `X = round_half_even((x_w - 0.5) 256)`.
    x: i64,
    /// `Y = 256 (H - 1) - round_half_even((y_down - 0.5) 256)`.
    y: i64,
}

impl Snapped {
    /// `None` when a triangle with this vertex is dropped whatever the others: `1/w` not
    /// positive and finite, a coordinate not finite, or a snapped coordinate beyond 2^21
    /// pixels.
    #[inline]
    fn new(vp: &Viewport, w: Window) -> Option<Snapped> {
        if w.oow <= 0.0
            || !(w.x.is_finite() && w.y_down.is_finite() && w.z.is_finite() && w.oow.is_finite())
        {
            return None;
        }
        let (sx, sy) = (snap(w.x), snap(w.y_down));
        // Clipping keeps vertices on the viewport, but from inputs of huge magnitude its
        // rounding can leave one far outside; beyond 2^21 pixels the i64 edge functions
        // would overflow.
        if sx.unsigned_abs() > MAX_SNAPPED || sy.unsigned_abs() > MAX_SNAPPED {
            return None;
        }
        // Snap in llvmpipe's y-down space, then mirror exactly onto GL rows. The mirrored
        // row fits i32 (as set-up triangles store it) for any viewport up to 2^22 rows.
        let hmax = (i64::from(vp.height) - 1) * FIXED_ONE;
        let y = hmax - sy;
        i32::try_from(y).ok()?;
        Some(Snapped {
            window: w,
            x: sx,
            y,
        })
    }
}

/// Clips, snaps and culls an indexed triangle list for a `width` x `height` viewport (`glViewport(0, 0, width, height)`).
///
/// Calls `emit` for every resulting triangle in draw order (a clipped
/// triangle becomes a fan of up to 7). The rules:
///
/// 1. A triangle with an index out of range, or with a non-finite clip
///    coordinate (NaN, infinity) is dropped.
/// 2. Clipping is against the full view volume `-w <= x, y, z <= w` (no guard
///    band), planes in Mesa's order (`x <= w`, `x >= -w`, `y <= w`,
///    `y >= -w`, `z >= -w`, `z <= w`), only the planes some vertex is outside
///    of; a new vertex is `out + t (in - out)` with `t = d_out / (d_out - d_in)`
///    taken from the vertex nearer the plane. The polygon `p0..pn` is emitted
///    as the fan `(p[i-1], p[i], p0)`, and every piece keeps the original
///    triangle's last vertex as its provoking vertex.
/// 3. Window coordinates: `x_w = x (1/w) (W/2) + W/2`, `z_w = z (1/w) 0.5 + 0.5`
///    in f32; `y` is computed in llvmpipe's y-down space
///    (`y_down = y (1/w) (-H/2) + H/2`, `y_w = H - y_down`) because that is
///    where llvmpipe snaps. A piece whose `1/w` is not positive and finite is dropped.
/// 4. Snapping: `X = round_half_even((x_w - 0.5) 256)`, and
///    `Y = 256 (H - 1) - round_half_even((y_down - 0.5) 256)`: the
///    same grid as `round_half_even((y_w - 0.5) 256)`, differing only in how
///    exact half-subpixel ties round.
/// 5. Zero snapped area: dropped. Facing: positive snapped area (counter-clockwise) is front; `cull` applies to it.
///    A piece with a snapped coordinate beyond 2^21 pixels (only clipping's rounding on
///    inputs of huge magnitude makes one) is dropped: its edge functions would overflow
///    (so is one whose mirrored row `Y` is outside i32, which needs a viewport over 2^22
///    rows, far beyond [`crate::MAX_DIMENSION`]).
/// 6. A piece whose attribute planes (window z, `q_i = l_i / w_i`) are not finite at every
///    corner of its bounding box (again only inputs near `f32::MAX`) is dropped, so no
///    fragment ever gets a NaN depth or weight.
pub fn setup_each<V: Varying>(
    width: u32,
    height: u32,
    cull: CullFace,
    vertices: &[Vertex<V>],
    triangles: &[[u32; 3]],
    emit: impl FnMut(SetupTriangle<V>),
) {
    let info = VertexTable::new(width, height, vertices);
    info.setup_triangles(cull, vertices, triangles, emit);
}

/// The per-vertex half of [`setup_each`], computed once per draw: clip masks and window coordinates.
///
/// Lets several threads set up disjoint runs of the same triangle list
/// ([`VertexTable::setup_triangles`]) without repeating the vertex work.
#[derive(Clone, Debug)]
pub struct VertexTable {
    vp: Viewport,
    width: u32,
    info: Vec<VertexInfo>,
}

impl VertexTable {
    /// Clip mask and window coordinates (rule 3 of [`setup_each`]) of every vertex, for a `width` x `height` viewport.
    #[must_use]
    pub fn new<V>(width: u32, height: u32, vertices: &[Vertex<V>]) -> Self {
        let vp = Viewport::new(width, height);
        let info = vertices.iter().map(|v| vertex_info(&vp, v.clip)).collect();
        VertexTable { vp, width, info }
    }

    /// [`Self::new`] with the vertices split over rayon's threads (the same table).
    #[must_use]
    pub fn new_par<V: Sync>(width: u32, height: u32, vertices: &[Vertex<V>]) -> Self {
        use rayon::prelude::*;
        let vp = Viewport::new(width, height);
        let info = vertices
            .par_iter()
            .with_min_len(4096)
            .map(|v| vertex_info(&vp, v.clip))
            .collect();
        VertexTable { vp, width, info }
    }

    /// [`Self::new_par`] into the memory of `info` (a table of an earlier draw, or an
    /// empty one): the same table, without allocating once `info` has held as many
    /// vertices.
    #[must_use]
    pub fn new_par_in<V: Sync>(
        width: u32,
        height: u32,
        vertices: &[Vertex<V>],
        info: VertexTable,
    ) -> Self {
        use rayon::prelude::*;
        let vp = Viewport::new(width, height);
        let mut info = info.info;
        vertices
            .par_iter()
            .with_min_len(4096)
            .map(|v| vertex_info(&vp, v.clip))
            .collect_into_vec(&mut info);
        VertexTable { vp, width, info }
    }

    /// A table of no vertices, holding no memory (for [`Self::new_par_in`]).
    #[must_use]
    pub fn empty() -> Self {
        VertexTable {
            vp: Viewport::new(0, 0),
            width: 0,
            info: Vec::new(),
        }
    }

    /// Rules 1-5 of [`setup_each`] for `triangles` (indices into the `vertices` this table was made from).
    pub fn setup_triangles<V: Varying>(
        &self,
        cull: CullFace,
        vertices: &[Vertex<V>],
        triangles: &[[u32; 3]],
        mut emit: impl FnMut(SetupTriangle<V>),
    ) {
        let (vp, width, info) = (&self.vp, self.width, &self.info);
        let n = vertices.len().min(info.len());
        let mut poly = [ClipVert {
            clip: Vec4::ZERO,
            varying: match vertices.first() {
                Some(v) => v.varying,
                None => return,
            },
        }; MAX_POLY];
        for t in triangles {
            let index = |i: u32| usize::try_from(i).unwrap_or(usize::MAX);
            let (i0, i1, i2) = (index(t[0]), index(t[1]), index(t[2]));
            if i0.max(i1).max(i2) >= n {
                continue;
            }
            let (a, b, c) = (&info[i0], &info[i1], &info[i2]);
            if !(a.finite && b.finite && c.finite) {
                continue;
            }
            // The varyings by reference: copies built on the stack here and read back
            // wider in `setup_one` would stall on store forwarding.
            let provoking = &vertices[i2].varying;
            let or = a.mask | b.mask | c.mask;
            if or == 0 {
                let var = [
                    &vertices[i0].varying,
                    &vertices[i1].varying,
                    &vertices[i2].varying,
                ];
                if let (Some(a), Some(b), Some(c)) = (a.snapped, b.snapped, c.snapped)
                    && let Some(s) = setup_one(vp, width, cull, [a, b, c], var, provoking)
                {
                    emit(s);
                }
                continue;
            }
            if a.mask & b.mask & c.mask != 0 {
                continue;
            }
            let tri = [i0, i1, i2].map(|i| ClipVert {
                clip: vertices[i].clip,
                varying: vertices[i].varying,
            });
            let n = clip_polygon(tri, or, &mut poly);
            for i in 2..n {
                let p = [poly[i - 1], poly[i], poly[0]];
                let snapped = (
                    Snapped::new(vp, vp.window(p[0].clip)),
                    Snapped::new(vp, vp.window(p[1].clip)),
                    Snapped::new(vp, vp.window(p[2].clip)),
                );
                if let (Some(a), Some(b), Some(c)) = snapped
                    && let Some(s) = setup_piece(
                        vp,
                        width,
                        cull,
                        [a, b, c],
                        [&p[0].varying, &p[1].varying, &p[2].varying],
                        provoking,
                    )
                {
                    emit(s);
                }
            }
        }
    }
}

#[inline]
fn vertex_info(vp: &Viewport, clip: Vec4) -> VertexInfo {
    let finite = finite4(clip);
    VertexInfo {
        finite,
        mask: if finite { clip_mask(clip) } else { 0x3F },
        snapped: Snapped::new(vp, vp.window(clip)),
    }
}

/// [`setup_each`] collected into a `Vec`, for rasterizing the same triangles into several tiles.
#[must_use]
pub fn setup<V: Varying>(
    width: u32,
    height: u32,
    cull: CullFace,
    vertices: &[Vertex<V>],
    triangles: &[[u32; 3]],
) -> Vec<SetupTriangle<V>> {
    let mut out = Vec::new();
    setup_each(width, height, cull, vertices, triangles, |t| out.push(t));
    out
}

/// Rasterizes one set-up triangle into the pixels of `rect` that lie in `target`, in GL's fragment order.
///
/// Coverage: the pixel centre `(256 px, 256 py)` is inside when each edge
/// function `E_i = (X_j - X_i)(py - Y_i) - (Y_j - Y_i)(px - X_i)` (exact
/// i64, counter-clockwise order) is `> 0`, or `= 0` on a left edge or a
/// horizontal bottom edge. Edge functions are stepped incrementally, and for
/// boxes wider than 8 pixels each row's covered span is solved exactly in
/// integers (`ceil(-E / step)`, `floor(E / -step)`), so covered pixels take no
/// per-pixel edge test (with a [`SpanShader`], [`rasterize_spans`] tests boxes up to
/// [`LANES`] wide in lanes instead) ([`rasterize_reference`] tests every pixel: same
/// pixels, same order). Attributes are evaluated from absolute pixel
/// coordinates, so the result does not depend on how the framebuffer is cut
/// into rectangles.
///
/// Per covered pixel: stencil test, depth test (`GL_LESS` on
/// [`depth24`]`(z)`), stencil update, depth write; then, only for fragments
/// that passed both tests, `shader` is called and its colour written
/// (converted with [`rgba8`], blended when `state.blend` is set). Calling the shader
/// after the tests is equivalent to GL's late tests because our shaders
/// neither discard nor write depth. `state.scissor` is ignored here (pass it
/// in `rect`); `state.cull` was applied by [`setup`].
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
    let mut sh = PerFragment(shader);
    if is_fast(state) {
        rasterize_rows::<true, V, _>(target, r, tri, state, &mut sh);
    } else {
        rasterize_rows::<false, V, _>(target, r, tri, state, &mut sh);
    }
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
pub struct Span<'a, V> {
    /// Window column of lane 0.
    pub x: u32,
    /// Window row in GL coordinates (0 = bottom) of lane 0.
    pub y: u32,
    /// Lanes per row: lane `k` is pixel `(x + k % width, y + k / width)`. [`LANES`] for a
    /// run along one row; [`BLOCK`] for a `BLOCK` x `BLOCK` block (a small triangle).
    pub width: u32,
    /// The lanes to shade: bit `k` set for lane `k` ([`Self::is_live`]); higher bits are 0.
    pub live: u32,
    /// Window depth per lane, as [`Fragment::z`].
    pub z: [f32; LANES],
    /// Perspective-correct weights of the three vertices, per lane.
    pub weights: [[f32; LANES]; 3],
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
    pub fn per_fragment(&self, mut shader: impl FnMut(&Fragment<V>) -> Vec4) -> [[f32; LANES]; 4] {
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

/// A shader that can colour [`LANES`] pixels at once (structure of arrays).
///
/// `fragment` colours one pixel (narrow triangles, and the reference);
/// `span` colours the masked lanes of a [`Span`], one array per channel (r, g, b, a).
/// [`Span::per_fragment`] is a valid (slow) `span`.
pub trait SpanShader<V>: Sync {
    /// The colour of one fragment.
    fn fragment(&self, f: &Fragment<V>) -> Vec4;
    /// The colours of the masked lanes of `span` (other lanes are ignored).
    fn span(&self, span: &Span<'_, V>) -> [[f32; LANES]; 4];
}

/// How the row loop calls a shader: per fragment (closures) or per span.
trait Shade<V> {
    /// Whether full spans go through [`Shade::span`].
    const SPANS: bool;
    fn frag(&mut self, f: &Fragment<V>) -> Vec4;
    fn span(&mut self, s: &Span<'_, V>) -> [[f32; LANES]; 4];
}

/// A per-fragment closure.
struct PerFragment<'a, F>(&'a mut F);

impl<V: Varying, F: FnMut(&Fragment<V>) -> Vec4> Shade<V> for PerFragment<'_, F> {
    const SPANS: bool = false;
    #[inline(always)]
    fn frag(&mut self, f: &Fragment<V>) -> Vec4 {
        (self.0)(f)
    }
    #[inline(always)]
    fn span(&mut self, s: &Span<'_, V>) -> [[f32; LANES]; 4] {
        s.per_fragment(&mut *self.0)
    }
}

/// A [`SpanShader`].
struct BySpan<'a, S>(&'a S);

impl<V, S: SpanShader<V>> Shade<V> for BySpan<'_, S> {
    const SPANS: bool = true;
    #[inline(always)]
    fn frag(&mut self, f: &Fragment<V>) -> Vec4 {
        self.0.fragment(f)
    }
    #[inline(always)]
    fn span(&mut self, s: &Span<'_, V>) -> [[f32; LANES]; 4] {
        self.0.span(s)
    }
}

/// [`rasterize`] with a [`SpanShader`]: the same coverage, tests and writes, but the
/// covered pixels of wide rows are shaded [`LANES`] at a time through [`SpanShader::span`]
/// (a bounding box at most [`LANES`] wide is one lane group per row, its coverage tested
/// in lanes), so [`SpanShader::fragment`] is not called.
///
/// With a `span` that equals `fragment` lane by lane (such as [`Span::per_fragment`])
/// the framebuffer is exactly [`rasterize`]'s (tested).
pub fn rasterize_spans<V: Varying, S: SpanShader<V>>(
    target: &mut Target<'_>,
    rect: Rect,
    tri: &SetupTriangle<V>,
    state: &DrawState,
    shader: &S,
) {
    let r = rect.intersect(&target.rect()).intersect(&tri.bounds);
    if r.is_empty() {
        return;
    }
    let mut sh = BySpan(shader);
    if is_fast(state) {
        rasterize_rows::<true, V, _>(target, r, tri, state, &mut sh);
    } else {
        rasterize_rows::<false, V, _>(target, r, tri, state, &mut sh);
    }
}

/// The common state (no stencil, `GL_LESS` depth test with writes, colour written
/// without blending) gets a per-pixel loop with those tests compiled in.
#[inline]
fn is_fast(state: &DrawState) -> bool {
    state.stencil.is_none()
        && state.depth_test
        && state.depth_func == DepthFunc::Less
        && state.depth_write
        && state.color_mask == [true; 4]
        && state.blend.is_none()
}

/// [`rasterize`] over the non-empty rectangle `r`; `FAST` when [`is_fast`]`(state)`.
fn rasterize_rows<const FAST: bool, V: Varying, S: Shade<V>>(
    target: &mut Target<'_>,
    r: Rect,
    tri: &SetupTriangle<V>,
    state: &DrawState,
    shader: &mut S,
) {
    let width = target.width as usize;
    // Edge functions at the centre of pixel (r.x0, r.y0), and their steps.
    let (mut row, step_x, step_y) = edge_start(tri, r);
    let cols = i64::from(r.x1 - r.x0);
    let (bw, bh) = (r.x1 - r.x0, r.y1 - r.y0);
    let block = BLOCK as u32;
    if S::SPANS && bw <= LANES as u32 && bw.div_ceil(block) * bh.div_ceil(block) < bh {
        // A small box: BLOCK x BLOCK lane groups, fewer than its rows would take.
        for by in (r.y0..r.y1).step_by(BLOCK) {
            for bx in (r.x0..r.x1).step_by(BLOCK) {
                let (c, rr) = (i64::from(bx - r.x0), i64::from(by - r.y0));
                let e: [i64; 3] = core::array::from_fn(|i| row[i] + c * step_x[i] + rr * step_y[i]);
                let (cols, rows) = ((r.x1 - bx).min(block), (r.y1 - by).min(block));
                let cover = cover_group::<BLOCK>(&e, &step_x, &step_y, cols, rows);
                if cover != 0 {
                    let lanes = block_lanes(tri, bx, by);
                    let base = (by - target.y0) as usize * width;
                    span_group::<FAST, BLOCK, V, S>(
                        target,
                        base,
                        bx,
                        by,
                        LANES,
                        rows as usize,
                        cover,
                        &lanes,
                        tri,
                        state,
                        shader,
                    );
                }
            }
        }
        return;
    }
    for y in r.y0..r.y1 {
        let base = (y - target.y0) as usize * width;
        let rp = RowPlanes::new(tri, y);
        if S::SPANS && cols <= LANES as i64 {
            // Narrow boxes with a span shader: the row's coverage as one lane mask, then one
            // lane group, like a span's.
            let cover = cover_group::<LANES>(&row, &step_x, &step_y, cols as u32, 1);
            if cover != 0 {
                let lanes = rp.lanes(tri, r.x0);
                span_group::<FAST, LANES, V, S>(
                    target,
                    base,
                    r.x0,
                    y,
                    cols as usize,
                    1,
                    cover,
                    &lanes,
                    tri,
                    state,
                    shader,
                );
            }
        } else if cols <= SPAN_MIN_WIDTH {
            // Narrow boxes: testing each pixel is cheaper than three divisions.
            let mut e = row;
            for x in r.x0..r.x1 {
                if (e[0] | e[1] | e[2]) >= 0 {
                    let (z, q, inv) = rp.at(tri, x);
                    let d = depth24(z);
                    fragment::<FAST, _, _>(
                        target,
                        base + x as usize,
                        x,
                        y,
                        z,
                        d,
                        q,
                        inv,
                        tri,
                        state,
                        shader,
                    );
                }
                for i in 0..3 {
                    e[i] += step_x[i];
                }
            }
        } else if let Some((k0, k1)) = span(&row, &step_x, cols) {
            // Every pixel of the span is inside all three edges: no per-pixel edge tests;
            // the planes are evaluated LANES pixels at a time (SIMD), with the same
            // arithmetic as the per-pixel path.
            let (xa, xb) = (r.x0 + k0 as u32, r.x0 + k1 as u32);
            let mut x = xa;
            while S::SPANS && x < xb {
                let n = ((xb - x) as usize).min(LANES);
                let lanes = rp.lanes(tri, x);
                let cover = (1u32 << n) - 1;
                span_group::<FAST, LANES, V, S>(
                    target, base, x, y, n, 1, cover, &lanes, tri, state, shader,
                );
                x += n as u32;
            }
            while !S::SPANS && x < xb {
                let n = ((xb - x) as usize).min(LANES);
                let lanes = rp.lanes(tri, x);
                let (z, depth, inv) = (
                    lanes.z.to_array(),
                    lanes.depth.to_array(),
                    lanes.inv.to_array(),
                );
                let qs = lanes.q.map(F32s::to_array);
                for k in 0..n {
                    let xk = x + k as u32;
                    let idx = base + xk as usize;
                    if FAST && depth[k] >= target.depth[idx] {
                        // Occluded: skip before gathering the lanes.
                        continue;
                    }
                    let q = [qs[0][k], qs[1][k], qs[2][k]];
                    fragment::<FAST, _, _>(
                        target, idx, xk, y, z[k], depth[k], q, inv[k], tri, state, shader,
                    );
                }
                x += n as u32;
            }
        }
        for i in 0..3 {
            row[i] += step_y[i];
        }
    }
}

/// The planes of one triangle on one row: `c + b dy`, then `+ a dx` per pixel.
#[derive(Clone, Copy)]
struct RowPlanes {
    z: f32,
    q: [f32; 3],
}

/// z, `q_i` and `1 / sum q` for [`LANES`] consecutive pixels, in SIMD registers.
struct Lanes {
    z: F32s,
    depth: U32s,
    q: [F32s; 3],
    inv: F32s,
}

impl RowPlanes {
    #[inline(always)]
    fn new<V>(tri: &SetupTriangle<V>, y: u32) -> Self {
        let dy = (y as f32 + 0.5) - tri.oy;
        let p = &tri.planes;
        RowPlanes {
            z: p.z[0] + p.z[2] * dy,
            q: [
                p.q[0][0] + p.q[0][2] * dy,
                p.q[1][0] + p.q[1][2] * dy,
                p.q[2][0] + p.q[2][2] * dy,
            ],
        }
    }

    /// z, `q` and `1 / ((q0 + q1) + q2)` at the centre of pixel `x` of the row.
    #[inline(always)]
    fn at<V>(&self, tri: &SetupTriangle<V>, x: u32) -> (f32, [f32; 3], f32) {
        let dx = (x as f32 + 0.5) - tri.ox;
        let p = &tri.planes;
        let q = [
            self.q[0] + p.q[0][1] * dx,
            self.q[1] + p.q[1][1] * dx,
            self.q[2] + p.q[2][1] * dx,
        ];
        (self.z + p.z[1] * dx, q, 1.0 / (q[0] + q[1] + q[2]))
    }

    /// [`Self::at`] for the pixels `x..x + LANES`, the same arithmetic in [`F32s`] lanes.
    #[inline(always)]
    fn lanes<V>(&self, tri: &SetupTriangle<V>, x: u32) -> Lanes {
        let p = &tri.planes;
        // x + k is exact in f32 (x < 2^24), as in `at`.
        let dx = (F32s::splat(x as f32) + STEPS + F32s::splat(0.5)) - F32s::splat(tri.ox);
        let z = F32s::splat(self.z) + F32s::splat(p.z[1]) * dx;
        let q = [
            F32s::splat(self.q[0]) + F32s::splat(p.q[0][1]) * dx,
            F32s::splat(self.q[1]) + F32s::splat(p.q[1][1]) * dx,
            F32s::splat(self.q[2]) + F32s::splat(p.q[2][1]) * dx,
        ];
        let inv = F32s::ONE / (q[0] + q[1] + q[2]);
        Lanes {
            z,
            depth: depth24_lanes(z),
            q,
            inv,
        }
    }
}

/// The side of the square blocks small triangles are shaded in: `BLOCK * BLOCK == LANES`.
pub const BLOCK: usize = 4;
const _: () = assert!(BLOCK * BLOCK == LANES);

/// `k % BLOCK` in lane `k` (the column in a block).
const BLOCK_DX: F32s = F32s::from_array([
    0.0, 1.0, 2.0, 3.0, 0.0, 1.0, 2.0, 3.0, 0.0, 1.0, 2.0, 3.0, 0.0, 1.0, 2.0, 3.0,
]);
/// `k / BLOCK` in lane `k` (the row in a block).
const BLOCK_DY: F32s = F32s::from_array([
    0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0, 2.0, 2.0, 2.0, 2.0, 3.0, 3.0, 3.0, 3.0,
]);
/// `k % BLOCK` as integers.
const BLOCK_COL: I32s = I32s::from_array([0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3]);
/// `k / BLOCK` as integers.
const BLOCK_ROW: I32s = I32s::from_array([0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3]);

/// [`RowPlanes::lanes`] for the block of pixels `(x + k % BLOCK, y + k / BLOCK)`: per lane
/// the same operations in the same order (`(c + b dy) + a dx`), so each pixel gets the
/// bits the row form gives it.
#[inline(always)]
fn block_lanes<V>(tri: &SetupTriangle<V>, x: u32, y: u32) -> Lanes {
    let p = &tri.planes;
    // x + col and y + row are exact in f32 (both below 2^24).
    let dx = (F32s::splat(x as f32) + BLOCK_DX + F32s::splat(0.5)) - F32s::splat(tri.ox);
    let dy = (F32s::splat(y as f32) + BLOCK_DY + F32s::splat(0.5)) - F32s::splat(tri.oy);
    let plane =
        |c: &[f32; 3]| (F32s::splat(c[0]) + F32s::splat(c[2]) * dy) + F32s::splat(c[1]) * dx;
    let z = plane(&p.z);
    let q = [plane(&p.q[0]), plane(&p.q[1]), plane(&p.q[2])];
    let inv = F32s::ONE / (q[0] + q[1] + q[2]);
    Lanes {
        z,
        depth: depth24_lanes(z),
        q,
        inv,
    }
}

/// The coverage of a lane group whose lane `k` is the pixel `k % COLS` columns right and
/// `k / COLS` rows up of the pixel where the edge values are `e` (`COLS` is [`LANES`] for
/// a run along a row, [`BLOCK`] for a block): bit `k` set where all three
/// `e_i + col sx_i + row sy_i` are `>= 0`, for `col < cols` and `row < rows` only. In i32
/// lanes when every value fits, else in i64 lane by lane (the same bits).
#[inline(always)]
fn cover_group<const COLS: usize>(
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

/// `k` in lane `k`.
const LANE_INDEX: I32s = I32s::from_array([0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15]);

/// `1 << k` in lane `k`.
const LANE_BIT: I32s = I32s::from_array([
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

/// `0, 1, ..., LANES - 1`: the column offsets of a lane group.
const STEPS: F32s = F32s::from_array([
    0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0, 13.0, 14.0, 15.0,
]);

/// [`depth24`] in lanes: the same clamp (NaN to 0), product and round-half-even.
#[inline(always)]
fn depth24_lanes(z: F32s) -> U32s {
    let c = clamp01(z) * F32s::splat(16_777_215.0);
    // `round_half_even_unit`: below 2^23 the magic sum rounds; above, c is an integer.
    let magic = F32s::splat(8_388_608.0);
    let r = c.simd_lt(magic).select((c + magic) - magic, c);
    // 0 <= r <= 2^24 - 1 is an integer (never NaN): the plain conversion is exact.
    r.fast_trunc_int().cast_unsigned()
}

/// Bounding boxes at most this wide are scanned pixel by pixel; wider ones span by span.
const SPAN_MIN_WIDTH: i64 = 8;

/// The columns `k0..k1` (relative, within `0..cols`) where all three edge values
/// `e_i + k step_i` are `>= 0`, solved exactly in integers; `None` when empty.
///
/// For `step > 0` the edge holds from `ceil(-e / step)` on, for `step < 0` up to
/// `floor(e / -step)`, for `step = 0` everywhere or nowhere. This is the same set
/// of pixels as testing `e_i + k step_i >= 0` at every `k` (tested against that).
/// (An f64 estimate with integer checks was measured 25% slower on the Gouraud bench
/// scenes than these i64 divisions.)
#[inline]
fn span(e: &[i64; 3], step: &[i64; 3], cols: i64) -> Option<(i64, i64)> {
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

/// [`rasterize`] with the edge functions tested at every pixel of the bounding box.
///
/// The straightforward form of the coverage rule, kept as the reference the
/// span-based [`rasterize`] is tested against: both cover exactly the same
/// pixels and call `shader` in the same order.
pub fn rasterize_reference<V: Varying, F: FnMut(&Fragment<V>) -> Vec4>(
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
    let width = target.width as usize;
    let (row0, step_x, step_y) = edge_start(tri, r);
    let mut row = row0;
    let mut shader = PerFragment(shader);
    for y in r.y0..r.y1 {
        let mut e = row;
        let base = (y - target.y0) as usize * width;
        for x in r.x0..r.x1 {
            if (e[0] | e[1] | e[2]) >= 0 {
                let (z, q, inv) = RowPlanes::new(tri, y).at(tri, x);
                let d = depth24(z);
                fragment::<false, _, _>(
                    target,
                    base + x as usize,
                    x,
                    y,
                    z,
                    d,
                    q,
                    inv,
                    tri,
                    state,
                    &mut shader,
                );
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

/// Edge values `E_i + bias_i - 1` at the centre of pixel `(r.x0, r.y0)` and their x and y steps.
#[inline]
fn edge_start<V>(tri: &SetupTriangle<V>, r: Rect) -> ([i64; 3], [i64; 3], [i64; 3]) {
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

/// One covered pixel: tests, then (if they pass) the weights, the varying, the shader and the colour write.
///
/// The perspective-correct weights are `q_i * inv` with `inv = 1 / sum q`; when
/// `inv` is not positive and finite (a sum that is not positive, or too small),
/// they fall back to the screen-space barycentrics `l_i = q_i w_i`.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn fragment<const FAST: bool, V: Varying, S: Shade<V>>(
    target: &mut Target<'_>,
    idx: usize,
    x: u32,
    y: u32,
    z: f32,
    depth: u32,
    q: [f32; 3],
    inv: f32,
    tri: &SetupTriangle<V>,
    state: &DrawState,
    shader: &mut S,
) {
    if !tests::<FAST>(target, idx, depth, state) {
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
    let c = shader.frag(&frag);
    store::<FAST>(target, idx, rgba8(c), state);
}

/// The perspective-correct weights `q_i * inv`, or the screen-space `l_i = q_i / (1/w_i)`
/// when `inv` is not positive and finite.
#[inline(always)]
fn weights<V>(q: [f32; 3], inv: f32, tri: &SetupTriangle<V>) -> [f32; 3] {
    if inv > 0.0 && inv.is_finite() {
        [q[0] * inv, q[1] * inv, q[2] * inv]
    } else {
        [q[0] / tri.oow[0], q[1] / tri.oow[1], q[2] / tri.oow[2]]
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

/// [`rgba8`] of [`LANES`] colours given channel by channel (the same bytes, computed per channel in lanes).
///
/// Each channel's byte is the low byte of `clamp(v) 255 + 2^23` (see [`rgba8`]); the four
/// bytes of a lane are assembled with shifts into a `u32` (little-endian `[r, g, b, a]`).
#[inline(always)]
fn rgba8_lanes(c: &[[f32; LANES]; 4]) -> U32s {
    let magic = F32s::splat(8_388_608.0); // 2^23, as in `rgba8`
    let byte = |i: usize| {
        let v = clamp01(F32s::from_array(c[i]));
        (v * F32s::splat(255.0) + magic).to_bits() & U32s::splat(0xff)
    };
    byte(0) | (byte(1) << 8) | (byte(2) << 16) | (byte(3) << 24)
}

/// [`tests`] for the covered lanes of a group (`covered`: all-ones lanes), in lanes: lane
/// `k` is pixel `start + (k / COLS) * width + k % COLS`, only the first `rows` rows exist.
/// The same stencil and depth updates as [`tests`] pixel by pixel (lanes not covered are
/// left alone); returns the all-ones mask of the lanes that passed.
#[inline(always)]
fn tests_lanes<const FAST: bool, const COLS: usize>(
    target: &mut Target<'_>,
    start: usize,
    rows: usize,
    covered: I32s,
    depth: U32s,
    state: &DrawState,
) -> I32s {
    let width = target.width as usize;
    // Depths are below 2^24, so signed comparisons are the unsigned ones.
    let new = depth.cast_signed();
    let depth_test = FAST || state.depth_test;
    let depth_write = FAST || (state.depth_test && state.depth_write);
    let old = if depth_test {
        let mut old = [0u32; LANES];
        for (r, o) in old.chunks_exact_mut(COLS).enumerate().take(rows) {
            o.copy_from_slice(&target.depth[start + r * width..][..COLS]);
        }
        U32s::from_array(old).cast_signed()
    } else {
        I32s::ZERO
    };
    let depth_pass = if depth_test {
        let not = |m: I32s| m ^ I32s::splat(-1);
        match if FAST {
            DepthFunc::Less
        } else {
            state.depth_func
        } {
            DepthFunc::Never => I32s::ZERO,
            DepthFunc::Less => new.simd_lt(old),
            DepthFunc::Equal => new.simd_eq(old),
            DepthFunc::Lequal => not(new.simd_gt(old)),
            DepthFunc::Greater => new.simd_gt(old),
            DepthFunc::Notequal => not(new.simd_eq(old)),
            DepthFunc::Gequal => not(new.simd_lt(old)),
            DepthFunc::Always => I32s::splat(-1),
        }
    } else {
        I32s::splat(-1)
    };
    let pass = match (FAST, &state.stencil) {
        (false, Some(st)) => {
            let mut s = [0i32; LANES];
            for (r, o) in s.chunks_exact_mut(COLS).enumerate().take(rows) {
                for (o, v) in o
                    .iter_mut()
                    .zip(&target.stencil[start + r * width..][..COLS])
                {
                    *o = i32::from(*v);
                }
            }
            let s = I32s::from_array(s);
            let stencil_pass = stencil_passes_lanes(st.func, st.reference, st.value_mask, s);
            let updated = stencil_pass.select(
                depth_pass.select(
                    stencil_update_lanes(st, st.depth_pass, s),
                    stencil_update_lanes(st, st.depth_fail, s),
                ),
                stencil_update_lanes(st, st.fail, s),
            );
            let out = covered.select(updated, s).to_array();
            for (r, o) in out.chunks_exact(COLS).enumerate().take(rows) {
                for (v, o) in target.stencil[start + r * width..][..COLS]
                    .iter_mut()
                    .zip(o)
                {
                    // 0..=255 by construction.
                    *v = *o as u8;
                }
            }
            covered & stencil_pass & depth_pass
        }
        _ => covered & depth_pass,
    };
    if depth_write {
        let out = bit_select(pass, new, old).cast_unsigned().to_array();
        for (r, o) in out.chunks_exact(COLS).enumerate().take(rows) {
            target.depth[start + r * width..][..COLS].copy_from_slice(o);
        }
    }
    pass
}

/// `mask ? t : f` per lane for a mask of all-ones or all-zeros lanes, as bit operations:
/// `(t & mask) | (f & !mask)`, one `vpternlogd` with AVX-512 (`select` on 32-bit integer
/// lanes blends bytes there, and turns the mask into a byte mask first).
#[inline(always)]
fn bit_select(mask: I32s, t: I32s, f: I32s) -> I32s {
    (t & mask) | (f & (mask ^ I32s::splat(-1)))
}

/// [`StencilFunc::passes`] in lanes (stencil values `0..=255`): all-ones where it passes.
#[inline(always)]
fn stencil_passes_lanes(func: StencilFunc, reference: u8, mask: u8, s: I32s) -> I32s {
    let r = I32s::splat(i32::from(reference & mask));
    let s = s & I32s::splat(i32::from(mask));
    let not = |m: I32s| m ^ I32s::splat(-1);
    match func {
        StencilFunc::Never => I32s::ZERO,
        StencilFunc::Less => r.simd_lt(s),
        StencilFunc::Lequal => not(r.simd_gt(s)),
        StencilFunc::Greater => r.simd_gt(s),
        StencilFunc::Gequal => not(r.simd_lt(s)),
        StencilFunc::Equal => r.simd_eq(s),
        StencilFunc::Notequal => not(r.simd_eq(s)),
        StencilFunc::Always => I32s::splat(-1),
    }
}

/// [`StencilState::update`] in lanes (stencil values `0..=255`).
#[inline(always)]
fn stencil_update_lanes(st: &StencilState, op: StencilOp, s: I32s) -> I32s {
    let byte = I32s::splat(0xff);
    let one = I32s::splat(1);
    let v = match op {
        StencilOp::Keep => s,
        StencilOp::Zero => I32s::ZERO,
        StencilOp::Replace => I32s::splat(i32::from(st.reference)),
        StencilOp::Incr => (s + one).min(byte),
        StencilOp::IncrWrap => (s + one) & byte,
        StencilOp::Decr => (s - one).max(I32s::ZERO),
        StencilOp::DecrWrap => (s - one) & byte,
        StencilOp::Invert => s ^ byte,
    };
    let wm = i32::from(st.write_mask);
    (s & I32s::splat(!wm & 0xff)) | (v & I32s::splat(wm))
}

/// One group of pixels: lane `k` (`k < n <= LANES`, bit `k` of `cover` set) is pixel
/// `(x + k % COLS, y + k / COLS)` (`COLS` is [`LANES`] for a run along row `y`, [`BLOCK`]
/// for a block, of which only the first `rows` rows are in `target` and may be covered):
/// per-pixel tests in lane
/// order, then one [`Shade::span`] call for those that passed, then their colour writes.
///
/// The same framebuffer as [`fragment`] pixel by pixel, because the shader sees
/// neither the framebuffer nor the other pixels.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn span_group<const FAST: bool, const COLS: usize, V: Varying, S: Shade<V>>(
    target: &mut Target<'_>,
    base: usize,
    x: u32,
    y: u32,
    n: usize,
    rows: usize,
    cover: u32,
    lanes: &Lanes,
    tri: &SetupTriangle<V>,
    state: &DrawState,
    shader: &mut S,
) {
    let start = base + x as usize;
    let width = target.width as usize;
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
        for (k, &d) in depth.iter().enumerate().take(n) {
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
    let finite = lanes.inv.simd_gt(F32s::ZERO) & lanes.inv.simd_lt(F32s::splat(f32::INFINITY));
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
    let c = shader.span(&span);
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
        for k in 0..n {
            if live >> k & 1 == 1 {
                store::<FAST>(target, index(k), px[k].to_le_bytes(), state);
            }
        }
    }
}

/// Draws an indexed triangle list into `fb` (`glViewport(0, 0, width, height)`, depth range [0, 1]).
///
/// [`setup_each`] then [`rasterize`] for each triangle, restricted to
/// `state.scissor` when set. Vertices are transformed once and shared by the
/// triangles that index them.
///
/// ```
/// use illume_math::{Vec2, Vec4};
/// use illume_raster::{draw, DrawState, Framebuffer, Vertex};
///
/// let mut fb = Framebuffer::new(4, 4);
/// let v = |x: f32, y: f32| Vertex { clip: Vec4::new(x, y, 0.0, 1.0), varying: Vec2::new(x, y) };
/// // A full-screen quad, counter-clockwise.
/// let verts = [v(-1.0, -1.0), v(1.0, -1.0), v(1.0, 1.0), v(-1.0, 1.0)];
/// draw(&mut fb, &DrawState::default(), &verts, &[[0, 1, 2], [0, 2, 3]], |f| {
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
    setup_each(w, h, state.cull, vertices, triangles, |t| {
        rasterize(&mut target, rect, &t, state, &mut shader);
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `span` is the set of `k` in `0..cols` where every `e_i + k step_i >= 0`, from small
    /// edge values to ones near the i64 range the edge functions reach.
    #[test]
    fn span_is_the_per_pixel_edge_test() {
        let mut rng = illume_testkit::Rng::new(0x8bad_f00d);
        // The top `bits` bits, negated half the time.
        let mut next = |bits: u32| {
            let x = rng.next_u64();
            let v = (x >> (64 - bits)) as i64;
            if x & 1 == 0 { v } else { -v }
        };
        for round in 0..200_000 {
            let cols = 1 + (next(8).unsigned_abs() as i64) % 200;
            let (eb, sb) = [(12, 10), (20, 16), (40, 30), (61, 38), (61, 38)][round % 5];
            let step: [i64; 3] = core::array::from_fn(|_| next(sb));
            // Edges crossing the span most of the time: e = -k_cross step + noise, the noise
            // often within 2 of a multiple of the step (edges through or next to a pixel
            // centre, where the division's rounding decides).
            let e: [i64; 3] = core::array::from_fn(|i| {
                let cross = next(9) % (cols + 20);
                let noise = if round % 3 == 0 {
                    next(3) % 3
                } else {
                    next(eb) % (step[i].abs() + 1)
                };
                (-cross * step[i] + noise).clamp(-(1 << 61), 1 << 61)
            });
            let want: Vec<i64> = (0..cols)
                .filter(|&k| (0..3).all(|i| e[i] + k * step[i] >= 0))
                .collect();
            let got: Vec<i64> = match span(&e, &step, cols) {
                Some((k0, k1)) => (k0..k1).collect(),
                None => Vec::new(),
            };
            assert_eq!(got, want, "e {e:?}, step {step:?}, cols {cols}");
        }
    }

    #[test]
    fn depth24_lanes_is_depth24() {
        let mut v = [0.0f32; LANES];
        v[..8].copy_from_slice(&[0.0f32, 1.0, 0.5, -0.0, f32::NAN, 2.0, -1.0, 1.0e-8]);
        let mut rng = illume_testkit::Rng::new(0x9e37_79b9);
        for round in 0..20_000 {
            if round > 0 {
                for x in &mut v {
                    // Near 0 or 1 two times in three, anywhere in [-0.25, 1.25] otherwise.
                    let u = rng.unit_f32();
                    *x = match rng.below(3) {
                        0 => u * 1.5 - 0.25,
                        1 => 1.0 - u * 1e-6,
                        _ => u * 1e-6,
                    };
                }
            }
            let got = depth24_lanes(F32s::from_array(v)).to_array();
            for k in 0..LANES {
                assert_eq!(got[k], depth24(v[k]), "z = {:e}", v[k]);
            }
        }
    }

    #[test]
    fn rgba8_lanes_is_rgba8() {
        let specials = [
            0.0f32,
            1.0,
            0.5,
            -0.0,
            f32::NAN,
            2.0,
            -1.0,
            127.5 / 255.0,
            f32::INFINITY,
            f32::NEG_INFINITY,
            1.0e-30,
            0.999_999,
            1.0 / 510.0,
            3.0 / 510.0,
            -1.0e-30,
            1.5,
        ];
        let mut rng = illume_testkit::Rng::new(0x2545_f491);
        for round in 0..5_000 {
            let mut c = [[0.0f32; LANES]; 4];
            for ch in &mut c {
                for (k, x) in ch.iter_mut().enumerate() {
                    *x = if round == 0 {
                        specials[k]
                    } else {
                        rng.range_f32(-0.1, 1.1)
                    };
                }
            }
            let got = rgba8_lanes(&c).to_array();
            for k in 0..LANES {
                let want = rgba8(Vec4::new(c[0][k], c[1][k], c[2][k], c[3][k]));
                assert_eq!(got[k].to_le_bytes(), want);
            }
        }
    }
}
