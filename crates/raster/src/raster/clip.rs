//! Clipping against the view volume, as Mesa's draw module does it: clip masks, plane
//! distances and Sutherland-Hodgman in Mesa's plane order and arithmetic.

use illume_math::Vec4;

use crate::Varying;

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

/// A polygon vertex during clipping.
#[derive(Clone, Copy)]
pub(crate) struct ClipVert<V> {
    pub(crate) clip: Vec4,
    pub(crate) varying: V,
    /// Made by the clipper ([`interp`]), not one of the primitive's vertices: its window
    /// coordinates are the clipper's C arithmetic ([`super::Viewport::window`]), not the
    /// vertex stage's fused one ([`super::Viewport::window_fused`]).
    pub(crate) made: bool,
}

/// Mesa's bound: `2 * (6 + PIPE_MAX_CLIP_PLANES) + 1`; 6 planes need at most 9.
pub(crate) const MAX_POLY: usize = 16;

/// Clips the triangle against the planes in `mask` (Sutherland-Hodgman, Mesa's `do_clip_tri`).
///
/// Returns the polygon length (0 when nothing is left).
pub(crate) fn clip_polygon<V: Varying>(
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
        made: true,
        varying: V::lerp(&out.varying, &inn.varying, t),
    }
}
