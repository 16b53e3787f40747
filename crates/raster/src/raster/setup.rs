//! Set-up: window coordinates, snapping to the 1/256-pixel grid, facing and culling,
//! bounding boxes and the f32 attribute planes of each triangle, with the per-vertex
//! half ([`VertexTable`]) done once per draw.

// Lane and edge loops index several arrays in lockstep, which is what vectorises.
#![allow(clippy::needless_range_loop)]

use illume_math::Vec4;

use super::clip::{ClipVert, MAX_POLY, clip_mask, clip_polygon};
use crate::framebuffer::Rect;
use crate::{CullFace, Varying};

/// Number of fractional bits of snapped window coordinates (1/256 pixel), llvmpipe's `FIXED_ORDER`.
pub const SUBPIXEL_BITS: u32 = 8;

pub(crate) const FIXED_ONE: i64 = 1 << SUBPIXEL_BITS;

/// The largest snapped coordinate set up (2^21 pixels): edge products stay below 2^63.
pub(crate) const MAX_SNAPPED: u64 = 1 << 29;

/// A vertex in homogeneous clip space with its varying.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Vertex<V> {
    /// Clip coordinates `(x, y, z, w)`: the view volume is `-w <= x, y, z <= w`.
    pub clip: Vec4,
    /// Data interpolated over the triangle (perspective-correct).
    pub varying: V,
}

/// Window coordinates of one vertex, computed exactly as Mesa's draw module does (f32, no FMA).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Window {
    /// `x_ndc sx + tx` ([`Viewport`]), with `x_ndc = x * (1/w)`.
    pub(crate) x: f32,
    /// llvmpipe's y-down window y: `y_ndc sy + ty` (GL's `y_w` is `H - y_down`).
    pub(crate) y_down: f32,
    /// `z_ndc * 0.5 + 0.5`.
    pub(crate) z: f32,
    /// `1/w`.
    pub(crate) oow: f32,
}

/// The viewport transform to llvmpipe's window space: `x_w = x_ndc sx + tx`,
/// `y_down = y_ndc sy + ty` ([`crate::DrawState::viewport`]), for a framebuffer `height`
/// rows high.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Viewport {
    sx: f32,
    tx: f32,
    sy: f32,
    ty: f32,
    pub(crate) height: u32,
}

impl Viewport {
    /// `glViewport(0, 0, width, height)` on a `width` x `height` framebuffer.
    pub(crate) fn new(width: u32, height: u32) -> Self {
        Self::of(width, height, None)
    }

    /// `glViewport(x, y, w, h)` (`None`: `(0, 0, width, height)`) on a `width` x
    /// `height` framebuffer, as Mesa computes it: `sx = w/2`, `tx = w/2 + x`,
    /// `sy = -(h/2)`, `ty = height - (h/2 + y)` in f32 (`_mesa_get_viewport_xform`, then
    /// the state tracker's flip to y-down).
    pub(crate) fn of(width: u32, height: u32, viewport: Option<[i32; 4]>) -> Self {
        let [x, y, w, h] = viewport.unwrap_or([0, 0, width as i32, height as i32]);
        let (hw, hh) = (w as f32 * 0.5, h as f32 * 0.5);
        Viewport {
            sx: hw,
            tx: hw + x as f32,
            sy: -hh,
            ty: height as f32 - (hh + y as f32),
            height,
        }
    }

    /// The window coordinates as llvmpipe's vertex stage computes them (draw's
    /// `generate_viewport`), for every vertex of a primitive: `fma(x (1/w), sx, tx)`
    /// (LLVM's `fmuladd`, fused on FMA hardware; `f32::mul_add` is fused everywhere),
    /// where [`Self::window`] rounds the product first (the clipper's C arithmetic).
    #[inline]
    pub(crate) fn window_fused(&self, c: Vec4) -> Window {
        let oow = 1.0 / c.w;
        Window {
            x: (c.x * oow).mul_add(self.sx, self.tx),
            y_down: (c.y * oow).mul_add(self.sy, self.ty),
            z: (c.z * oow).mul_add(0.5, 0.5),
            oow,
        }
    }

    /// The window coordinates llvmpipe's set-up receives for a vertex of a clipped
    /// polygon: the vertex stage's ([`Self::window_fused`]) for one of the primitive's
    /// own vertices, the clipper's ([`Self::window`]) for one it made.
    #[inline]
    pub(crate) fn window_of<V>(&self, v: &ClipVert<V>) -> Window {
        if v.made {
            self.window(v.clip)
        } else {
            self.window_fused(v.clip)
        }
    }

    /// The window coordinates as Mesa's clipper computes them for the vertices it makes
    /// (C, each operation rounded): `x (1/w) sx + tx`.
    #[inline]
    pub(crate) fn window(&self, c: Vec4) -> Window {
        let oow = 1.0 / c.w;
        Window {
            x: c.x * oow * self.sx + self.tx,
            y_down: c.y * oow * self.sy + self.ty,
            z: c.z * oow * 0.5 + 0.5,
            oow,
        }
    }
}

/// A triangle after clipping, snapping and culling, ready to be rasterized into any rectangle.
///
/// Made by [`crate::reference::setup`] (and inside [`crate::draw`]); its coverage and
/// attribute planes are fixed, so rasterizing it tile by tile gives exactly the pixels
/// of one full pass.
#[derive(Clone, Copy, Debug)]
pub struct SetupTriangle<V> {
    /// Snapped vertices `(X, Y)` in 1/256 pixel units relative to pixel centres
    /// (pixel `(px, py)` has its centre at `(256 px, 256 py)`), counter-clockwise.
    /// (i32 keeps the struct small: `|X| <= 2^29`, and `|Y|` is checked to fit by [`Snapped::new`].)
    pub(crate) fx: [i32; 3],
    pub(crate) fy: [i32; 3],
    /// `1` for edges that own the pixel centres on them (left or horizontal bottom), else `0`.
    pub(crate) bias: [u8; 3],
    /// Inclusive pixel bounds of the snapped triangle, clamped to the framebuffer.
    pub(crate) bounds: Rect,
    /// The origin of the planes: vertex 0's unsnapped window position (GL orientation).
    pub(crate) ox: f32,
    pub(crate) oy: f32,
    /// `H - 1` for a viewport `H` rows high: pixel row `y` (GL, bottom up) is llvmpipe's
    /// row `top - y` (top down), where window z is interpolated ([`ZPlane`]).
    pub(crate) top: f32,
    /// llvmpipe's plane of window z ([`ZPlane`]) and the f32 planes `c + a dx + b dy`
    /// (`dx = x + 0.5 - ox`, `dy = y + 0.5 - oy`) of the perspective numerators
    /// `q_i = l_i / w_i` (see [`Planes`]).
    pub(crate) planes: Planes,
    /// `1/w` of the three vertices (the fallback weights `q_i w_i` when `sum q_i` is not positive).
    pub(crate) oow: [f32; 3],
    pub(crate) varying: [V; 3],
    pub(crate) provoking: V,
    pub(crate) front_facing: bool,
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

/// `round_half_even((c - 0.5) * 256)` in f32, llvmpipe's `subpixel_snap(v - pixel_offset)`.
#[inline]
pub(crate) fn snap(c: f32) -> i64 {
    ((c - 0.5) * FIXED_ONE as f32).round_ties_even() as i64
}

#[inline]
pub(crate) fn floor_div(a: i64, b: i64) -> i64 {
    a.div_euclid(b)
}

#[inline]
pub(crate) fn ceil_div(a: i64, b: i64) -> i64 {
    -(-a).div_euclid(b)
}

/// Sets up one post-clip triangle from its snapped vertices ([`Snapped::new`] has dropped
/// non-finite ones); `None` when it is dropped (zero snapped area, culled, off-screen,
/// planes not finite).
///
/// Inlined into the loop over unclipped triangles (its arguments, passed in memory,
/// would stall on store forwarding); clipped pieces go through [`setup_piece`].
#[inline(always)]
pub(crate) fn setup_one<V: Varying>(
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
            z: ZPlane::new(&w),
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
            z: ZPlane::new(&w),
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
    let top = (vp.height as f32) - 1.0;
    let eval = |p: &[f32; 3], x: u32, y: u32| {
        let (dx, dy) = (x as f32 + 0.5 - ox, y as f32 + 0.5 - oy);
        (p[0] + p[2] * dy) + p[1] * dx
    };
    let eval_z = |x: u32, y: u32| planes.z.at(x as f32, top - y as f32);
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
    // The z plane's columns and rows lie in 0..2^21 (the bounds are clamped to the framebuffer).
    let z = &planes.z;
    let small_z = z.a0.abs() + (z.dadx.abs() + z.dady.abs()) * 2.1e6 < 1.0e37;
    let surely_finite =
        small_z && small(&planes.q[0]) && small(&planes.q[1]) && small(&planes.q[2]);
    if !surely_finite
        && !corners.iter().all(|&(x, y)| {
            eval_z(x, y).is_finite() && planes.q.iter().all(|q| eval(q, x, y).is_finite())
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
        top,
        planes,
        oow: [w[0].oow, w[1].oow, w[2].oow],
        varying: [*varying[0], *varying[1], *varying[2]],
        provoking: *provoking,
        front_facing,
    })
}

/// [`setup_one`] out of line, for the pieces of clipped triangles (rare: not worth the code).
#[inline(never)]
pub(crate) fn setup_piece<V: Varying>(
    vp: &Viewport,
    width: u32,
    cull: CullFace,
    v: [Snapped; 3],
    varying: [&V; 3],
    provoking: &V,
) -> Option<SetupTriangle<V>> {
    setup_one(vp, width, cull, v, varying, provoking)
}

/// The attribute planes of a set-up triangle: window z as llvmpipe computes it
/// ([`ZPlane`]), and the perspective numerators in f32 relative to vertex 0.
///
/// Each `q` plane `[c, a, b]` is evaluated at a pixel centre as `(c + b dy) + a dx`
/// (in that order, f32, no FMA) with `dx = (x + 0.5) - ox`, `dy = (y + 0.5) - oy`:
/// `q_i = l_i / w_i`, where `l_i` are the screen-space barycentrics of the unsnapped
/// triangle (computed in f64 at setup, then rounded). The perspective-correct weights
/// are `q_i / sum q`. Evaluating from absolute pixel coordinates keeps the output
/// independent of tiling, and the span loop ([`rasterize`]) and the per-pixel loop
/// ([`rasterize_reference`]) use the same arithmetic, so they agree bit for bit.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Planes {
    pub(crate) z: ZPlane,
    pub(crate) q: [[f32; 3]; 3],
}

/// Window z as llvmpipe 22.3 interpolates it: the plane `a0 + dadx col + dady row` in
/// its pixel coordinates (column `col = x`, top-down row `row = H - 1 - y`, the pixel
/// centre offset folded into `a0`), evaluated as `fma(dady, row, fma(dadx, col, a0))`
/// (its interpolator's two `fmuladd`s, fused on FMA hardware).
///
/// The coefficients are its set-up's (`lp_state_setup.c`), in f32 with every product
/// rounded, from the unsnapped y-down window positions `(x_i, y_i, z_i)` of the
/// vertices in set-up order (counter-clockwise: a clockwise triangle has v0 and v1
/// swapped):
///
/// ```text
/// ooa  = 1 / ((x0 - x1)(y2 - y0) - (y0 - y1)(x2 - x0))
/// dadx = (z0 - z1)((y2 - y0) ooa) - (z2 - z0)((y0 - y1) ooa)
/// dady = (z2 - z0)((x0 - x1) ooa) - (z0 - z1)((x2 - x0) ooa)
/// a0   = z0 - (dadx (x0 - 1/2) + dady (y0 - 1/2))
/// ```
///
/// Total: when a coefficient is not finite (a float area of 0, which a non-zero snapped
/// area can have), the plane is the constant `((z0 + z1) + z2) / 3` instead.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct ZPlane {
    pub(crate) a0: f32,
    pub(crate) dadx: f32,
    pub(crate) dady: f32,
}

impl ZPlane {
    /// The plane of the vertices `w` (set-up order), by the formulas above.
    #[inline(always)]
    pub(crate) fn new(w: &[Window; 3]) -> Self {
        let (dx01, dy01) = (w[0].x - w[1].x, w[0].y_down - w[1].y_down);
        let (dx20, dy20) = (w[2].x - w[0].x, w[2].y_down - w[0].y_down);
        let ooa = 1.0 / (dx01 * dy20 - dy01 * dx20);
        let (dx01, dy01, dx20, dy20) = (dx01 * ooa, dy01 * ooa, dx20 * ooa, dy20 * ooa);
        let (da01, da20) = (w[0].z - w[1].z, w[2].z - w[0].z);
        let dadx = da01 * dy20 - da20 * dy01;
        let dady = da20 * dx01 - da01 * dx20;
        let a0 = w[0].z - (dadx * (w[0].x - 0.5) + dady * (w[0].y_down - 0.5));
        if a0.is_finite() && dadx.is_finite() && dady.is_finite() {
            ZPlane { a0, dadx, dady }
        } else {
            ZPlane {
                a0: ((w[0].z + w[1].z) + w[2].z) / 3.0,
                dadx: 0.0,
                dady: 0.0,
            }
        }
    }

    /// `fma(dady, row, fma(dadx, col, a0))`.
    #[inline(always)]
    pub(crate) fn at(&self, col: f32, row: f32) -> f32 {
        self.dady.mul_add(row, self.dadx.mul_add(col, self.a0))
    }
}

/// Per-vertex work shared by all triangles of a draw: clip mask, window coordinates, snapped.
#[derive(Clone, Copy, Debug)]
pub(crate) struct VertexInfo {
    finite: bool,
    mask: u8,
    /// `None` when the vertex would drop any unclipped triangle using it ([`Snapped::new`]).
    snapped: Option<Snapped>,
}

/// A vertex's window coordinates and its snapped position (rules 3-5 of [`setup_each`]).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Snapped {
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

/// Clips, snaps and culls an indexed triangle list for a `width` x `height` framebuffer and `viewport` (`None`: `glViewport(0, 0, width, height)`).
///
/// Calls `emit` for every resulting triangle in draw order (a clipped triangle becomes a
/// fan of up to 7), by the rules 1-6 stated on [`crate::reference::setup`] (which
/// collects them).
pub(crate) fn setup_each<V: Varying>(
    width: u32,
    height: u32,
    viewport: Option<[i32; 4]>,
    cull: CullFace,
    vertices: &[Vertex<V>],
    triangles: &[[u32; 3]],
    emit: impl FnMut(SetupTriangle<V>),
) {
    let info = VertexTable::new(width, height, viewport, vertices);
    info.setup_triangles(cull, vertices, triangles, emit);
}

/// The per-vertex half of [`setup_each`], computed once per draw: clip masks and window coordinates.
///
/// Lets several threads set up disjoint runs of the same triangle list
/// ([`VertexTable::setup_triangles`]) without repeating the vertex work.
#[derive(Clone, Debug)]
pub(crate) struct VertexTable {
    vp: Viewport,
    width: u32,
    info: Vec<VertexInfo>,
}

impl VertexTable {
    /// Clip mask and window coordinates (rule 3 of [`setup_each`]) of every vertex, for a `width` x `height` viewport.
    #[must_use]
    pub(crate) fn new<V>(
        width: u32,
        height: u32,
        viewport: Option<[i32; 4]>,
        vertices: &[Vertex<V>],
    ) -> Self {
        let vp = Viewport::of(width, height, viewport);
        let info = vertices.iter().map(|v| vertex_info(&vp, v.clip)).collect();
        VertexTable { vp, width, info }
    }

    /// [`Self::new`] with the vertices split over rayon's threads, into the memory of `info` (a table of an earlier draw, or an
    /// empty one): the same table, without allocating once `info` has held as many
    /// vertices.
    #[must_use]
    pub(crate) fn new_par_in<V: Sync>(
        width: u32,
        height: u32,
        viewport: Option<[i32; 4]>,
        vertices: &[Vertex<V>],
        info: VertexTable,
    ) -> Self {
        use rayon::prelude::*;
        let vp = Viewport::of(width, height, viewport);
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
    pub(crate) fn empty() -> Self {
        VertexTable {
            vp: Viewport::new(0, 0),
            width: 0,
            info: Vec::new(),
        }
    }

    /// Rules 1-5 of [`setup_each`] for `triangles` (indices into the `vertices` this table was made from).
    pub(crate) fn setup_triangles<V: Varying>(
        &self,
        cull: CullFace,
        vertices: &[Vertex<V>],
        triangles: &[[u32; 3]],
        mut emit: impl FnMut(SetupTriangle<V>),
    ) {
        let (vp, width, info) = (&self.vp, self.width, &self.info);
        let n = vertices.len().min(info.len());
        let mut poly = [ClipVert {
            made: false,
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
                made: false,
            });
            let n = clip_polygon(tri, or, &mut poly);
            for i in 2..n {
                let p = [poly[i - 1], poly[i], poly[0]];
                let snapped = (
                    Snapped::new(vp, vp.window_of(&p[0])),
                    Snapped::new(vp, vp.window_of(&p[1])),
                    Snapped::new(vp, vp.window_of(&p[2])),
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
pub(crate) fn vertex_info(vp: &Viewport, clip: Vec4) -> VertexInfo {
    let finite = clip.is_finite();
    VertexInfo {
        finite,
        mask: if finite { clip_mask(clip) } else { 0x3F },
        snapped: Snapped::new(vp, vp.window_fused(clip)),
    }
}
