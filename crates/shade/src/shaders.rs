//! The span shaders of the three shade models, and the lane kernel over vertices: what
//! the rasterizer calls per lane group, in [`illume_math::lanes`] types.

use illume_material::{Face, Lighting, Specialised, Tracking};
use illume_math::lanes::{F32s, LANES, Lane, U32s, V3s, load3, renormalize3};
use illume_math::{Vec3, Vec4};
use illume_raster::{Fragment, Span, SpanShader, Varying};
use rayon::prelude::*;

use crate::draw::VERTEX_CHUNK;
use crate::{Kernel, face_of, renormalize};

/// `(w0 v0 + w1 v1) + w2 v2` of one component in lanes: [`illume_raster::Varying::combine`]'s order.
#[inline(always)]
pub(crate) fn combine_lanes(v: [f32; 3], w: &V3s) -> Lane {
    (F32s::splat(v[0]) * w[0] + F32s::splat(v[1]) * w[1] + F32s::splat(v[2]) * w[2]).to_array()
}

/// `sum_i w_i[k] c_i` per channel and lane: [`illume_raster::Varying::combine`] of a `Vec4`, in lanes.
#[inline(always)]
pub(crate) fn combine4(v: [&Vec4; 3], w: &[Lane; 3]) -> [Lane; 4] {
    let w = load3(w);
    let c = |i: usize| combine_lanes([v[0][i], v[1][i], v[2][i]], &w);
    [c(0), c(1), c(2), c(3)]
}

/// `sum_i w_i[k] v_i` per component and lane: `Vec3` [`illume_raster::Varying::combine`], in lanes.
#[inline(always)]
pub(crate) fn combine3(v: [&Vec3; 3], w: &V3s) -> V3s {
    let c = |i: usize| F32s::from_array(combine_lanes([v[0][i], v[1][i], v[2][i]], w));
    [c(0), c(1), c(2)]
}

/// Interpolated colours (Gouraud): the varying itself, combined in lanes (the same bits).
pub(crate) struct Smooth;

impl SpanShader<Vec4> for Smooth {
    fn fragment(&self, f: &Fragment<Vec4>) -> Vec4 {
        f.varying
    }
    #[inline(always)]
    fn span(&self, s: &Span<'_, Vec4>) -> [[f32; LANES]; 4] {
        combine4(s.varying, &s.weights)
    }
}

/// Two-sided interpolated colours: front or back by the triangle's facing.
pub(crate) struct SmoothTwoSided;

impl SpanShader<(Vec4, Vec4)> for SmoothTwoSided {
    fn fragment(&self, f: &Fragment<(Vec4, Vec4)>) -> Vec4 {
        if f.front_facing {
            f.varying.0
        } else {
            f.varying.1
        }
    }
    #[inline(always)]
    fn span(&self, s: &Span<'_, (Vec4, Vec4)>) -> [[f32; LANES]; 4] {
        let [a, b, c] = s.varying;
        if s.front_facing {
            combine4([&a.0, &b.0, &c.0], &s.weights)
        } else {
            combine4([&a.1, &b.1, &c.1], &s.weights)
        }
    }
}

/// One colour per triangle (flat shading, unlit): `pick` of the provoking vertex.
pub(crate) struct Constant<F>(pub(crate) F);

impl<V: Varying, F: Fn(&V, bool) -> Vec4 + Sync> SpanShader<V> for Constant<F> {
    fn fragment(&self, f: &Fragment<V>) -> Vec4 {
        (self.0)(&f.provoking, f.front_facing)
    }
    #[inline(always)]
    fn span(&self, s: &Span<'_, V>) -> [[f32; LANES]; 4] {
        let c = (self.0)(s.provoking, s.front_facing).to_array();
        [[c[0]; LANES], [c[1]; LANES], [c[2]; LANES], [c[3]; LANES]]
    }
}

/// Phong with the lane kernel: position and normal combined in lanes, the normal
/// renormalised as [`renormalize`] does ([`renormalize3`]), then
/// [`Specialised::eval_lanes_with`], which asks for the normal only where a light
/// reaches the group (outside a spotlight's cone it is neither combined nor renormalised).
pub(crate) struct PhongLanes<'a>(pub(crate) &'a Specialised);

impl SpanShader<(Vec3, Vec3)> for PhongLanes<'_> {
    fn fragment(&self, f: &Fragment<(Vec3, Vec3)>) -> Vec4 {
        let (p, n) = f.varying;
        self.0
            .eval(p, renormalize(n), face_of(f.front_facing))
            .color()
    }
    fn span(&self, s: &Span<'_, (Vec3, Vec3)>) -> [[f32; LANES]; 4] {
        let [a, b, c] = s.varying;
        let w = load3(&s.weights);
        // Masked-out lanes repeat a live one, so that they cannot send the group to the
        // scalar fallback.
        let all = (1u32 << LANES) - 1;
        let fill = (s.live != 0 && s.live & all != all).then(|| {
            let live = s.live.trailing_zeros() as usize;
            let keep: [u32; LANES] = core::array::from_fn(|k| if s.is_live(k) { !0 } else { 0 });
            (U32s::from_array(keep), live)
        });
        let filled = |mut v: V3s| {
            if let Some((keep, live)) = fill {
                for c in &mut v {
                    *c = keep.select(*c, F32s::splat(c.to_array()[live]));
                }
            }
            v
        };
        let p = filled(combine3([&a.0, &b.0, &c.0], &w));
        let n = || renormalize3(&filled(combine3([&a.1, &b.1, &c.1], &w)));
        self.0.eval_lanes_with(p, n, face_of(s.front_facing))
    }
}

/// The colours [`Specialised::eval_lanes`] gives the points `eyes` (eye position, normal)
/// for `face`, [`LANES`] at a time, chunks over rayon's threads, into `out` (resized).
///
/// A last, partial group repeats its first point in the unused lanes (a real point, so
/// the group is not sent to the scalar fallback by padding).
///
/// With `colors` (one per point), the points' tracked colours
/// ([`Specialised::eval_lanes_tracked`]) under the plan's tracking.
pub(crate) fn lit_lanes(
    fast: &Specialised,
    eyes: &[(Vec3, Vec3)],
    colors: Option<&[Vec4]>,
    face: Face,
    out: &mut Vec<Vec4>,
) {
    out.clear();
    out.resize(eyes.len(), Vec4::ZERO);
    let chunk = |start: usize, out: &mut [Vec4], eyes: &[(Vec3, Vec3)]| {
        for (g, (out, group)) in out.chunks_mut(LANES).zip(eyes.chunks(LANES)).enumerate() {
            let mut p = [[0.0f32; LANES]; 3];
            let mut n = [[0.0f32; LANES]; 3];
            for k in 0..LANES {
                let (pk, nk) = group.get(k).unwrap_or(&group[0]);
                for i in 0..3 {
                    p[i][k] = pk[i];
                    n[i][k] = nk[i];
                }
            }
            let c = match colors {
                None => fast.eval_lanes(&p, &n, face),
                Some(colors) => {
                    let first = start + g * LANES;
                    let group = &colors[first..first + out.len()];
                    let c: [Lane; 4] = core::array::from_fn(|i| {
                        core::array::from_fn(|k| group.get(k).unwrap_or(&group[0])[i])
                    });
                    fast.eval_lanes_tracked(&p, &n, &c, face)
                }
            };
            for (k, o) in out.iter_mut().enumerate() {
                *o = Vec4::new(c[0][k], c[1][k], c[2][k], c[3][k]);
            }
        }
    };
    // One chunk (one task) on this thread, without rayon.
    if eyes.len() <= VERTEX_CHUNK {
        chunk(0, out, eyes);
    } else {
        out.par_chunks_mut(VERTEX_CHUNK)
            .zip(eyes.par_chunks(VERTEX_CHUNK))
            .enumerate()
            .for_each(|(i, (out, eyes))| chunk(i * VERTEX_CHUNK, out, eyes));
    }
}

/// The lit colour of one point with the general or the specialised kernel (the lane
/// kernel's scalar points use the specialised one); both give the same bits.
/// The general one keeps the tracking of a [`crate::Coloring::Tracked`] draw.
pub(crate) enum Eval<'a> {
    General(&'a Lighting, Option<Tracking>),
    Specialised(&'a Specialised),
}

impl<'a> Eval<'a> {
    /// The evaluator `kernel` asks for: `lighting` itself for [`Kernel::General`], else the
    /// plan kept in `fast`, replanned for `lighting` and `tracking` (made on first use).
    pub(crate) fn planned(
        kernel: Kernel,
        lighting: &'a Lighting,
        tracking: Option<Tracking>,
        fast: &'a mut Option<Specialised>,
    ) -> Eval<'a> {
        if kernel == Kernel::General {
            return Eval::General(lighting, tracking);
        }
        match fast {
            Some(f) => f.replan_tracked(lighting, tracking),
            None => *fast = Some(Specialised::new_tracked(lighting, tracking)),
        }
        match fast {
            Some(f) => Eval::Specialised(f),
            None => Eval::General(lighting, tracking),
        }
    }

    #[inline(always)]
    pub(crate) fn eval(&self, p: Vec3, n: Vec3, face: Face) -> illume_material::LitColor {
        match self {
            Eval::General(l, _) => l.eval(p, n, face),
            Eval::Specialised(s) => s.eval(p, n, face),
        }
    }

    /// [`Eval::eval`] of a point of colour `color` under the draw's tracking.
    #[inline(always)]
    pub(crate) fn eval_tracked(
        &self,
        p: Vec3,
        n: Vec3,
        color: Vec4,
        face: Face,
    ) -> illume_material::LitColor {
        match self {
            Eval::General(l, Some(t)) => l.eval_tracked(p, n, face, *t, color),
            Eval::General(l, None) => l.eval(p, n, face),
            Eval::Specialised(s) => s.eval_tracked(p, n, color, face),
        }
    }
}
