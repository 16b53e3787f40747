//! Line segments of width 1 with llvmpipe's rules: clipping, the diamond-exit rule, attributes.
//!
//! `GL_LINES`, `GL_LINE_STRIP` and `GL_LINE_LOOP` decompose upstream into segments
//! `[a, b]`; [`draw_lines`] rasterizes them. The rules are Mesa 22.3's, read in its
//! source and checked pixel by pixel against llvmpipe (xtask's `lines_probe` test):
//!
//! 1. **No wide, smooth or stipple stage.** At width 1, without `GL_LINE_SMOOTH`,
//!    stipple or multisampling, the draw module hands segments straight to llvmpipe's
//!    `lp_setup_line` (llvmpipe sets the wide-line threshold to 10000, and GL's
//!    `line_rectangular` is only set for smooth or multisampled lines), so every
//!    segment takes the diamond-exit path of `lp_setup_line.c`.
//! 2. **Clipping** (`draw_pipe_clip.c`, `do_clip_line`): llvmpipe keeps no guard band
//!    for lines (`guard_band_points_lines_xy` needs `point_line_tri_clip`, which desktop
//!    GL leaves off). A segment whose ends are both outside one plane of the view volume
//!    is dropped; otherwise, for each plane either end is outside of (Mesa's plane order,
//!    as for triangles), `t_a = max(t_a, d_a / (d_a - d_b))` for an end `a` outside
//!    (`d_a < 0`), and likewise `t_b`; the segment is dropped once `t_a + t_b >= 1` or a
//!    distance is not finite. An end that was outside any plane moves to
//!    `a + t_a (b - a)` (clip position and varying, Mesa's `LINTERP`). Window
//!    coordinates are in llvmpipe's y-down space: for an end the clipper made,
//!    `x (1/w) sx + tx` rounded step by step (the clipper's C code), for an original
//!    end `fma(x (1/w), sx, tx)` (the vertex stage's LLVM `fmuladd`, fused on this
//!    hardware: the one-ulp difference decides the major axis of near-diagonal
//!    segments).
//! 3. **Major axis**: x-major when `|dx| >= |dy|` (window space, `d = a - b`).
//!    A segment with `dx = dy = 0` is dropped.
//! 4. **Diamond exit** (GL 2.1 section 3.4.1): each pixel owns the diamond
//!    `|x - x_c| + |y - y_c| < 1/2` around its centre; a segment draws the pixels whose
//!    diamond it leaves, so the pixel of its start is drawn when the start lies inside
//!    that diamond, the pixel of its end is not, and a strip's shared vertex is drawn once.
//!    llvmpipe decides, per end, whether its pixel is to be drawn from where the end lies
//!    relative to its pixel centre (inside the diamond, before or after it along the
//!    major axis, and else where the segment crosses the centre's minor-axis line), and
//!    when the plain quad would decide otherwise, moves that end half a pixel along the
//!    major axis (the minor coordinate follows the slope). A strip whose vertices are
//!    all at pixel centres thus draws every pixel of the path once.
//! 5. **Coverage**: the segment becomes the quad of its (moved) ends offset by
//!    `+-1/2` pixel along the minor axis, snapped to 1/256 pixel with llvmpipe's
//!    `util_iround` on x86-64 (`trunc(256 v +- 0.5)`, half away from zero, the sum in
//!    f32) after subtracting the half-pixel centre offset. Its four integer edge
//!    functions use the triangles' fill rule in y-down space (a centre on a left edge,
//!    or on a horizontal edge at the bottom of the quad, is inside), clipped by
//!    llvmpipe's bounding box (`ceil` of the extents, the bottom-edge adjustment in y).
//!    So a width-1 segment covers at most one pixel per major-axis column.
//! 6. **Attributes** (`setup_line_coefficients` and `lp_bld_interp.c`) vary along the
//!    major axis only: for an attribute with values `a1`, `a2` at the first and second
//!    end, `da/dmajor = (a1 - a2) d_major (1 + slope^2) / (dx^2 + dy^2)` (f32, in that
//!    order) and `a0 = a1 - da/dmajor (major1 - 1/2)`, evaluated at the pixel's column
//!    (x-major) or y-down row (y-major) as `fma(da/dmajor, i, a0)`. Window z is this
//!    plane (linear, as for triangles); varyings are perspective-correct: the planes of
//!    `l_k / w_k` divided by the plane of `1/w` ([`Fragment::varying`] gets the weights
//!    `q_k / W`; the screen-space weights when `W` is not positive and finite).
//! 7. Every fragment has `front_facing = true` and the segment's last vertex as
//!    [`Fragment::provoking`] (unchanged by clipping, as Mesa copies flat attributes
//!    from it). `state.cull` does not apply (GL culls polygons only); everything else in
//!    [`DrawState`] applies exactly as for triangles, through the same per-fragment path.
//!
//! Total on any input: indices out of range, non-finite coordinates and segments of
//! zero length draw nothing, and so does a segment whose attribute planes (window z,
//! `1/w`, the weights) are not finite at every corner of its bounding box (only inputs
//! near `f32::MAX`, whose clipping overflows, make one), so no fragment gets a NaN
//! depth; nothing panics.

use illume_math::Vec4;

use crate::framebuffer::{Rect, Target, depth24, rgba8};
use crate::raster::{
    ClipVert, FIXED_ONE, Viewport, Window, clip_mask, interp, plane_dist, store, tests,
};
use crate::{DrawState, Fragment, Framebuffer, SUBPIXEL_BITS, Varying, Vertex};

/// `util_iround(256 a)` as llvmpipe computes it on x86-64: `trunc(f + 0.5)` for
/// `f = 256 a >= 0`, else `trunc(f - 0.5)`, with the sum rounded to f32 first.
///
/// Half-way cases round away from zero (the triangles' snap rounds them to even).
/// Saturates for inputs beyond the i64 range (never reached: the callers drop
/// non-finite and huge coordinates first).
#[inline]
pub(crate) fn snap_iround(a: f32) -> i64 {
    let f = a * FIXED_ONE as f32;
    let r = if f >= 0.0 { f + 0.5 } else { f - 0.5 };
    r.trunc() as i64
}

/// Mesa's `sign(x)`: `x >= 0` (true for `-0.0`, false for NaN).
#[inline]
fn nonneg(x: f32) -> bool {
    x >= 0.0
}

/// `v - floor(v)`.
#[inline]
fn fract(v: f32) -> f32 {
    v - v.floor()
}

/// Where `v` lies relative to its pixel's centre: `(v - floor(v)) - 1/2`, in `[-1/2, 1/2)`.
#[inline]
fn centre_offset(v: f32) -> f32 {
    fract(v) - 0.5
}

/// A segment end in llvmpipe's y-down window space.
#[derive(Clone, Copy, Debug)]
struct End {
    x: f32,
    y: f32,
}

/// The largest snapped coordinate a quad may have (2^24 pixels): the edge products stay
/// far below 2^63. Clipped segments lie within the viewport, so only rounding of
/// inputs near `f32::MAX` could pass it; such segments are dropped.
const MAX_SNAPPED: i64 = 1 << 32;

/// An attribute plane `a0 + dadx x + dady y` in llvmpipe's pixel coordinates (column,
/// y-down row; the pixel centre offset is folded into `a0`).
#[derive(Clone, Copy, Debug)]
struct Plane {
    a0: f32,
    dadx: f32,
    dady: f32,
}

impl Plane {
    /// `fma(dady, row, fma(dadx, col, a0))`, as llvmpipe's interpolator.
    #[inline]
    fn at(&self, col: f32, row: f32) -> f32 {
        self.dady.mul_add(row, self.dadx.mul_add(col, self.a0))
    }
}

/// The per-segment constants of rule 6: the first end, `1 / (dx^2 + dy^2)` and the
/// major-axis deltas `d (1 + slope^2)` (the other one 0).
#[derive(Clone, Copy, Debug)]
struct Coefficients {
    x1: f32,
    y1: f32,
    ooa: f32,
    idx: f32,
    idy: f32,
}

impl Coefficients {
    /// The plane of an attribute worth `a1` at the first end and `a2` at the second.
    #[inline]
    fn plane(&self, a1: f32, a2: f32) -> Plane {
        let da = a1 - a2;
        let dadx = da * self.idx * self.ooa;
        let dady = da * self.idy * self.ooa;
        Plane {
            a0: a1 - (dadx * (self.x1 - 0.5) + dady * (self.y1 - 0.5)),
            dadx,
            dady,
        }
    }
}

/// A segment set up for rasterization: its quad and its attribute planes.
#[derive(Clone, Copy, Debug)]
struct SetupLine {
    /// Quad corners in 1/256 pixel, y-down, relative to pixel centres (pixel `(c, r)`
    /// has its centre at `(256 c, 256 r)`), in llvmpipe's order.
    x: [i64; 4],
    y: [i64; 4],
    /// Window z.
    z: Plane,
    /// `1/w`.
    w: Plane,
    /// `l_k / w_k` of the first and the second end.
    q: [Plane; 2],
    /// The screen-space weight of the first end (the fallback weights).
    l: Plane,
}

/// The half-pixel moves `(x, y)` of the two ends of a segment (rule 4), or zero.
#[derive(Clone, Copy, Debug, Default)]
struct Moves {
    a: (f32, f32),
    b: (f32, f32),
}

/// Rules 3-5 for the ends `p1`, `p2` (y-down window space): the quad corners, or `None`
/// for a zero-length segment.
///
/// The quad runs from end `A` to end `B`: for x-major segments `A` is the right end,
/// for y-major ones the upper (smaller y-down) end, which makes its edge functions
/// positive inside.
fn quad(p1: End, p2: End) -> Option<([i64; 4], [i64; 4], bool)> {
    let dx = p1.x - p2.x;
    let dy = p1.y - p2.y;
    if dx * dx + dy * dy == 0.0 {
        return None;
    }
    let x1d = centre_offset(p1.x);
    let y1d = centre_offset(p1.y);
    let mut x2d = centre_offset(p2.x);
    let mut y2d = centre_offset(p2.y);
    let half = FIXED_ONE / 2;
    let x_major = dx.abs() >= dy.abs();
    let moved = |v: f32, m: f32| snap_iround((v + m) - 0.5);
    if x_major {
        let dydx = dy / dx;
        if y2d == -0.5 && dy < 0.0 {
            y2d = 0.5;
        }
        // Whether each end's pixel is to be drawn (the diamond-exit rule) ...
        let draw_start = if x1d.abs() + y1d.abs() < 0.5 {
            true
        } else if nonneg(x1d) == nonneg(-dx) {
            false
        } else if nonneg(-y1d) != nonneg(dy) {
            true
        } else {
            let t = fract(p1.y) + x1d * dydx;
            t < 1.0 && t > 0.0
        };
        // An end inside its diamond, or before its centre, leaves its pixel undrawn.
        let draw_end = if x2d.abs() + y2d.abs() < 0.5 || nonneg(x2d) != nonneg(-dx) {
            false
        } else if nonneg(-y2d) == nonneg(dy) {
            true
        } else {
            let t = fract(p2.y) + x2d * dydx;
            t < 1.0 && t > 0.0
        };
        // ... and whether the unmoved quad would draw it.
        let will_start = nonneg(-x1d) != nonneg(dx);
        let will_end = nonneg(x2d) == nonneg(-dx) || x2d == 0.0;
        let along = |m: f32| (m, m * dydx);
        let mut mv = Moves::default();
        let (a, b) = if dx < 0.0 {
            if will_start != draw_start {
                mv.b = along(-x1d - 0.5);
            }
            if will_end != draw_end {
                mv.a = along(-x2d - 0.5);
            }
            (p2, p1)
        } else {
            if will_start != draw_start {
                mv.a = along(-x1d + 0.5);
            }
            if will_end != draw_end {
                mv.b = along(-x2d + 0.5);
            }
            (p1, p2)
        };
        let (xa, xb) = (moved(a.x, mv.a.0), moved(b.x, mv.b.0));
        let (ya, yb) = (moved(a.y, mv.a.1), moved(b.y, mv.b.1));
        Some((
            [xa, xb, xb, xa],
            [ya - half, yb - half, yb + half, ya + half],
            true,
        ))
    } else {
        let dxdy = dx / dy;
        if x2d == -0.5 && dx < 0.0 {
            x2d = 0.5;
        }
        let draw_start = if x1d.abs() + y1d.abs() < 0.5 {
            true
        } else if nonneg(-y1d) == nonneg(dy) {
            false
        } else if nonneg(x1d) != nonneg(-dx) {
            true
        } else {
            let t = fract(p1.x) + y1d * dxdy;
            t < 1.0 && t > 0.0
        };
        let draw_end = if x2d.abs() + y2d.abs() < 0.5 || nonneg(-y2d) != nonneg(dy) {
            false
        } else if nonneg(x2d) == nonneg(-dx) {
            true
        } else {
            let t = fract(p2.x) + y2d * dxdy;
            // (This one test is half-open, unlike the other three.)
            (0.0..1.0).contains(&t)
        };
        let will_start = nonneg(y1d) == nonneg(dy);
        let will_end = nonneg(-y2d) == nonneg(dy) || y2d == 0.0;
        let along = |m: f32| (m * dxdy, m);
        let mut mv = Moves::default();
        let (a, b) = if dy > 0.0 {
            if will_start != draw_start {
                mv.b = along(-y1d + 0.5);
            }
            if will_end != draw_end {
                mv.a = along(-y2d + 0.5);
            }
            (p2, p1)
        } else {
            if will_start != draw_start {
                mv.a = along(-y1d - 0.5);
            }
            if will_end != draw_end {
                mv.b = along(-y2d - 0.5);
            }
            (p1, p2)
        };
        let (xa, xb) = (moved(a.x, mv.a.0), moved(b.x, mv.b.0));
        let (ya, yb) = (moved(a.y, mv.a.1), moved(b.y, mv.b.1));
        Some((
            [xa - half, xb - half, xb + half, xa + half],
            [ya, yb, yb, ya],
            false,
        ))
    }
}

/// Rules 3-6 for a segment whose (clipped) ends have the window coordinates `w1`, `w2`.
fn setup_line(w1: &Window, w2: &Window) -> Option<SetupLine> {
    let finite = |w: &Window| {
        w.x.is_finite() && w.y_down.is_finite() && w.z.is_finite() && w.oow.is_finite()
    };
    if !(finite(w1) && finite(w2)) {
        return None;
    }
    let (p1, p2) = (
        End {
            x: w1.x,
            y: w1.y_down,
        },
        End {
            x: w2.x,
            y: w2.y_down,
        },
    );
    let (x, y, x_major) = quad(p1, p2)?;
    if x.iter().chain(&y).any(|c| c.abs() > MAX_SNAPPED) {
        return None;
    }
    let dx = p1.x - p2.x;
    let dy = p1.y - p2.y;
    let ooa = 1.0 / (dx * dx + dy * dy);
    let (idx, idy) = if x_major {
        let s = dy / dx;
        (dx * (1.0 + s * s), 0.0)
    } else {
        let s = dx / dy;
        (0.0, dy * (1.0 + s * s))
    };
    let k = Coefficients {
        x1: p1.x,
        y1: p1.y,
        ooa,
        idx,
        idy,
    };
    Some(SetupLine {
        x,
        y,
        z: k.plane(w1.z, w2.z),
        w: k.plane(w1.oow, w2.oow),
        q: [k.plane(w1.oow, 0.0), k.plane(0.0, w2.oow)],
        l: k.plane(1.0, 0.0),
    })
}

/// Rule 2: the segment `a`-`b` clipped to the view volume, or `None` when nothing is left.
fn clip_segment<V: Varying>(a: ClipVert<V>, b: ClipVert<V>) -> Option<Clipped<V>> {
    if !(a.clip.is_finite() && b.clip.is_finite()) {
        return None;
    }
    let (ma, mb) = (clip_mask(a.clip), clip_mask(b.clip));
    if ma | mb == 0 {
        return Some(Clipped {
            ends: [a, b],
            moved: [false, false],
        });
    }
    if ma & mb != 0 {
        return None;
    }
    let (mut ta, mut tb) = (0.0f32, 0.0f32);
    let mut mask = ma | mb;
    while mask != 0 {
        let plane = mask.trailing_zeros() as usize;
        mask &= mask - 1;
        let (da, db) = (plane_dist(a.clip, plane), plane_dist(b.clip, plane));
        if !(da.is_finite() && db.is_finite()) {
            return None;
        }
        // Mesa's MAX2(t, new): the new value unless the old one is larger.
        if db < 0.0 {
            let t = db / (db - da);
            tb = if tb > t { tb } else { t };
        }
        if da < 0.0 {
            let t = da / (da - db);
            ta = if ta > t { ta } else { t };
        }
        if ta + tb >= 1.0 || ta.is_nan() || tb.is_nan() {
            return None;
        }
    }
    let a2 = if ma != 0 { interp(ta, &a, &b) } else { a };
    let b2 = if mb != 0 { interp(tb, &b, &a) } else { b };
    Some(Clipped {
        ends: [a2, b2],
        moved: [ma != 0, mb != 0],
    })
}

/// The clip-space ends of a segment after rule 2, and which of them clipping moved.
struct Clipped<V> {
    ends: [ClipVert<V>; 2],
    moved: [bool; 2],
}

/// The per-fragment path shared with triangles, for one pixel of a point or a segment:
/// stencil and depth tests and updates, then (if they passed) the shader and the
/// colour write. `idx` indexes the target's buffers; `(x, y)` is the GL window pixel.
#[allow(clippy::too_many_arguments)]
#[inline]
pub(crate) fn shade_pixel<V: Copy>(
    target: &mut Target<'_>,
    idx: usize,
    x: u32,
    y: u32,
    z: f32,
    varying: impl FnOnce() -> V,
    provoking: V,
    state: &DrawState,
    shader: &mut impl FnMut(&Fragment<V>) -> Vec4,
) {
    if !tests::<false>(target, idx, depth24(z), state) {
        return;
    }
    let frag = Fragment {
        x,
        y,
        z,
        varying: varying(),
        provoking,
        front_facing: true,
    };
    let c = shader(&frag);
    store::<false>(target, idx, rgba8(c), state);
}

/// Draws line segments of width 1 into `fb` (the viewport `state.viewport`, depth range [0, 1]).
///
/// Each `[a, b]` indexes `vertices`; the segment is clipped, set up and covered with
/// llvmpipe's rules (the module docs list them), and `shader` is called for every covered
/// pixel that passes the stencil and depth tests, in the order of `segments`.
/// [`Fragment::provoking`] is `b`'s varying, [`Fragment::front_facing`] is true.
/// `state.clear_first` clears first (as [`crate::draw`]); `state.scissor` restricts the
/// pixels; `state.cull` is ignored. Segments with an index out of range, a non-finite
/// clip coordinate or zero length in window space draw nothing.
///
/// ```
/// use illume_math::Vec4;
/// use illume_raster::{draw_lines, DrawState, Framebuffer, Vertex};
///
/// let mut fb = Framebuffer::new(8, 8);
/// // Window (0.5, 0.5) to (4.5, 0.5): pixel centres of row 0, columns 0 and 4.
/// let v = |x: f32| Vertex { clip: Vec4::new(x / 4.0 - 1.0, -0.875, 0.0, 1.0), varying: () };
/// let mut drawn = Vec::new();
/// draw_lines(&mut fb, &DrawState::default(), &[v(0.5), v(4.5)], &[[0, 1]], |f| {
///     drawn.push((f.x, f.y));
///     Vec4::ONE
/// });
/// drawn.sort();
/// assert_eq!(drawn, [(0, 0), (1, 0), (2, 0), (3, 0)]); // the last pixel is not drawn
/// ```
#[doc(alias = "GL_LINES")]
pub fn draw_lines<V: Varying>(
    fb: &mut Framebuffer,
    state: &DrawState,
    vertices: &[Vertex<V>],
    segments: &[[u32; 2]],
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
    let vert = |i: u32| {
        let v = vertices.get(usize::try_from(i).ok()?)?;
        Some(ClipVert {
            clip: v.clip,
            varying: v.varying,
            made: false,
        })
    };
    for &[ia, ib] in segments {
        let (Some(a), Some(b)) = (vert(ia), vert(ib)) else {
            continue;
        };
        let provoking = b.varying;
        let Some(Clipped {
            ends: [a, b],
            moved,
        }) = clip_segment(a, b)
        else {
            continue;
        };
        // The vertex stage's window coordinates for the original ends, the clipper's
        // for the ends it made.
        let window = |v: &ClipVert<V>, moved: bool| {
            if moved {
                vp.window(v.clip)
            } else {
                vp.window_fused(v.clip)
            }
        };
        let (wa, wb) = (window(&a, moved[0]), window(&b, moved[1]));
        let Some(line) = setup_line(&wa, &wb) else {
            continue;
        };
        rasterize_line(
            &mut target,
            rect,
            &line,
            [&a.varying, &b.varying],
            provoking,
            state,
            &mut shader,
        );
    }
}

/// Covers the pixels of `line` within `rect` (GL window coordinates) and shades them.
fn rasterize_line<V: Varying>(
    target: &mut Target<'_>,
    rect: Rect,
    line: &SetupLine,
    varying: [&V; 2],
    provoking: V,
    state: &DrawState,
    shader: &mut impl FnMut(&Fragment<V>) -> Vec4,
) {
    let (x, y) = (&line.x, &line.y);
    let min = |v: &[i64; 4]| v[0].min(v[1]).min(v[2]).min(v[3]);
    let max = |v: &[i64; 4]| v[0].max(v[1]).max(v[2]).max(v[3]);
    let one = FIXED_ONE;
    // llvmpipe's bounding box (inclusive), y-down: ceil in x, and in y with the
    // bottom-edge adjustment (a centre on the top extent is out, one on the bottom in).
    let b = SUBPIXEL_BITS;
    let (cx0, cx1) = ((min(x) + one - 1) >> b, ((max(x) + one - 1) >> b) - 1);
    let (ry0, ry1) = ((min(y) + one) >> b, ((max(y) + one) >> b) - 1);
    // The rows and columns of `rect`, y-down.
    let height = i64::from(target.rows) + i64::from(target.y0);
    let (rx0, rx1) = (i64::from(rect.x0), i64::from(rect.x1) - 1);
    let (rr0, rr1) = (height - i64::from(rect.y1), height - 1 - i64::from(rect.y0));
    let (c0, c1) = (cx0.max(rx0), cx1.min(rx1));
    let (r0, r1) = (ry0.max(rr0), ry1.min(rr1));
    if c0 > c1 || r0 > r1 {
        return;
    }
    // The planes are linear: when they are finite at the corners of the box, they are
    // finite inside it. Only inputs near f32::MAX (whose clipping overflows) fail this.
    let planes = [line.z, line.w, line.q[0], line.q[1], line.l];
    let corners = [(c0, r0), (c1, r0), (c0, r1), (c1, r1)];
    if !corners
        .iter()
        .all(|&(c, r)| planes.iter().all(|p| p.at(c as f32, r as f32).is_finite()))
    {
        return;
    }
    // Edge i runs from corner i to corner i + 1: value at centre (256 c, 256 r) is
    // dcdx (x_i - 256 c) - dcdy (y_i - 256 r), inside when > 0 after the fill-rule bias.
    let mut edges = [(0i64, 0i64, 0i64); 4];
    for (i, e) in edges.iter_mut().enumerate() {
        let j = (i + 1) % 4;
        let dcdx = y[i] - y[j];
        let dcdy = x[i] - x[j];
        let bias = i64::from(dcdx < 0 || (dcdx == 0 && dcdy < 0));
        *e = (dcdx, dcdy, dcdx * x[i] - dcdy * y[i] + bias);
    }
    // Bottom-up in GL rows, left to right.
    for r in (r0..=r1).rev() {
        let gl_y = (height - 1 - r) as u32;
        let base = target.row_start(gl_y);
        for c in c0..=c1 {
            let (px, py) = (c * one, r * one);
            if !edges
                .iter()
                .all(|&(dcdx, dcdy, k)| k + dcdy * py - dcdx * px > 0)
            {
                continue;
            }
            let (col, row) = (c as f32, r as f32);
            let z = line.z.at(col, row);
            let weights = || {
                let q = [line.q[0].at(col, row), line.q[1].at(col, row)];
                let inv = 1.0 / line.w.at(col, row);
                if inv > 0.0 && inv.is_finite() {
                    [q[0] * inv, q[1] * inv]
                } else {
                    let l = line.l.at(col, row);
                    [l, 1.0 - l]
                }
            };
            let var = || {
                let w = weights();
                V::combine([varying[0], varying[1], varying[1]], [w[0], w[1], 0.0])
            };
            shade_pixel(
                target,
                base + c as usize,
                c as u32,
                gl_y,
                z,
                var,
                provoking,
                state,
                shader,
            );
        }
    }
}
