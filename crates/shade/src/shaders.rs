//! The span shaders of the three shade models, and the lane kernel over vertices: what
//! the rasterizer calls per lane group, in [`illume_math::lanes`] types.

use illume_material::{Face, Lighting, Specialised, Tracking};
use illume_math::lanes::{F32s, LANES, Lane, U32s, V3s, load3, renormalize3};
use illume_math::{Vec3, Vec4};
use illume_raster::{Fragment, Inputs, Packer, Span, SpanShader, Varying};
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
/// reaches the group (outside a spotlight's cone it is neither renormalised, nor, in
/// `span`, combined).
///
/// It is also its own [`Packer`]: the inputs are the combined position and normal, so the
/// rasterizer gathers the live lanes of partly live groups (a small triangle's, a row's
/// end) into full groups for the kernel, about 1,750 instructions a group on AVX2.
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
        let p = filled(s.live, combine3([&a.0, &b.0, &c.0], &w));
        let n = || renormalize3(&filled(s.live, combine3([&a.1, &b.1, &c.1], &w)));
        self.0.eval_lanes_with(p, n, face_of(s.front_facing))
    }
    fn packer(&self) -> Option<&dyn Packer<(Vec3, Vec3)>> {
        Some(self)
    }
}

impl Packer<(Vec3, Vec3)> for PhongLanes<'_> {
    /// The eye position (0..3) and the normal before renormalising (3..6), combined as
    /// `span` combines them.
    fn inputs(&self, s: &Span<'_, (Vec3, Vec3)>) -> Inputs {
        let [a, b, c] = s.varying;
        let w = load3(&s.weights);
        let p = combine3([&a.0, &b.0, &c.0], &w);
        let n = combine3([&a.1, &b.1, &c.1], &w);
        [p[0], p[1], p[2], n[0], n[1], n[2]].map(F32s::to_array)
    }
    fn shade(&self, inputs: &Inputs, live: u32, front_facing: bool) -> [[f32; LANES]; 4] {
        let v = |i: usize| -> V3s { core::array::from_fn(|j| F32s::from_array(inputs[i + j])) };
        let p = filled(live, v(0));
        let n = || renormalize3(&filled(live, v(3)));
        self.0.eval_lanes_with(p, n, face_of(front_facing))
    }
}

/// `v` with the lanes not in `live` set to the first live lane's value, so that a lane
/// not shaded cannot send the group to the kernel's scalar fallback.
#[inline(always)]
fn filled(live: u32, mut v: V3s) -> V3s {
    let all = (1u32 << LANES) - 1;
    if live != 0 && live & all != all {
        let first = live.trailing_zeros() as usize;
        let keep: [u32; LANES] = core::array::from_fn(|k| if live >> k & 1 == 1 { !0 } else { 0 });
        let keep = U32s::from_array(keep);
        for c in &mut v {
            *c = keep.select(*c, F32s::splat(c.to_array()[first]));
        }
    }
    v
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

#[cfg(test)]
mod tests {
    use super::*;
    use illume_light::Light;
    use illume_material::{LightModel, Material};
    use illume_math::Mat4;
    use illume_raster::{Bins, CullFace, DrawState, Framebuffer, Vertex};
    use illume_testkit::Rng;

    /// [`PhongLanes`] without its packer: each lane group one `span` call.
    struct Unpacked<'a>(PhongLanes<'a>);

    impl SpanShader<(Vec3, Vec3)> for Unpacked<'_> {
        fn fragment(&self, f: &Fragment<(Vec3, Vec3)>) -> Vec4 {
            self.0.fragment(f)
        }
        fn span(&self, s: &Span<'_, (Vec3, Vec3)>) -> [Lane; 4] {
            self.0.span(s)
        }
    }

    /// A shader behind a reference to the trait, packer and all.
    struct Dyn<'a>(&'a dyn SpanShader<(Vec3, Vec3)>);

    impl SpanShader<(Vec3, Vec3)> for Dyn<'_> {
        fn fragment(&self, f: &Fragment<(Vec3, Vec3)>) -> Vec4 {
            self.0.fragment(f)
        }
        fn span(&self, s: &Span<'_, (Vec3, Vec3)>) -> [Lane; 4] {
            self.0.span(s)
        }
        fn packer(&self) -> Option<&dyn Packer<(Vec3, Vec3)>> {
            self.0.packer()
        }
    }

    /// Two-sided, a local viewer, a spotlight, an attenuated point light and a directional one.
    fn lighting() -> Lighting {
        let model = LightModel {
            two_side: true,
            local_viewer: true,
            ..LightModel::default()
        };
        let front = Material {
            diffuse: Vec4::new(0.7, 0.4, 0.2, 1.0),
            specular: Vec4::new(0.9, 0.9, 0.9, 1.0),
            shininess: 40.0,
            ..Material::default()
        };
        let back = Material {
            diffuse: Vec4::new(0.1, 0.5, 0.8, 1.0),
            specular: Vec4::new(0.5, 0.5, 0.5, 1.0),
            shininess: 7.5,
            ..Material::default()
        };
        let mut l = Lighting::new(model, front, back);
        let spot = Light {
            position: Vec4::new(0.5, 2.0, 0.0, 1.0),
            spot_direction: Vec3::new(-0.2, -1.0, -1.0),
            spot_cutoff: 40.0,
            spot_exponent: 6.0,
            ..Light::gl_default(0)
        };
        let point = Light {
            position: Vec4::new(-1.0, 0.5, -1.0, 1.0),
            linear_attenuation: 0.3,
            ..Light::gl_default(1)
        };
        let sun = Light {
            position: Vec4::new(0.3, 0.5, 1.0, 0.0),
            ..Light::gl_default(1)
        };
        for light in [spot, point, sun] {
            l.add_light(&light, Mat4::IDENTITY);
        }
        l
    }

    /// Small triangles of both facings over each other (most lane groups partly live,
    /// pixels reached by several triangles), drawn with the packer and without: the same
    /// bytes, on one thread and on three.
    #[test]
    fn packed_phong_gives_the_bytes_of_unpacked() {
        let (w, h) = (93u32, 61u32);
        let mut rng = Rng::new(0x9a11_7e57);
        let mut verts = Vec::new();
        for _ in 0..3 * 900 {
            let (x, y) = (rng.range_f32(-1.1, 1.1), rng.range_f32(-1.1, 1.1));
            // Triangles a few pixels across: corners near a centre that changes every 3.
            let eye = Vec3::new(x * 1.5, y, -2.5 + rng.range_f32(-0.5, 0.5));
            let n = Vec3::new(
                rng.range_f32(-1.0, 1.0),
                rng.range_f32(-1.0, 1.0),
                rng.range_f32(0.2, 1.0),
            );
            verts.push((eye, n));
        }
        for t in verts.chunks_mut(3) {
            let c = t[0].0;
            for v in &mut t[1..] {
                v.0 = c + (v.0 - c) * 0.15;
            }
        }
        // gluPerspective(57.3 degrees, 1.5, 0.5, 10) written out.
        let (f, near, far) = (1.0 / 0.5f32.tan(), 0.5f32, 10.0f32);
        let proj = Mat4::from_cols(
            Vec4::new(f / 1.5, 0.0, 0.0, 0.0),
            Vec4::new(0.0, f, 0.0, 0.0),
            Vec4::new(0.0, 0.0, (far + near) / (near - far), -1.0),
            Vec4::new(0.0, 0.0, 2.0 * far * near / (near - far), 0.0),
        );
        let vertices: Vec<Vertex<(Vec3, Vec3)>> = verts
            .iter()
            .map(|&(p, n)| Vertex {
                clip: proj * p.extend(1.0),
                varying: (p, n),
            })
            .collect();
        let tris: Vec<[u32; 3]> = (0..900).map(|t| [3 * t, 3 * t + 1, 3 * t + 2]).collect();
        let plan = Specialised::new(&lighting());
        let state = DrawState {
            cull: CullFace::None,
            ..DrawState::default()
        };
        let draw = |shader: &dyn SpanShader<(Vec3, Vec3)>| {
            let mut fb = Framebuffer::new(w, h);
            fb.clear(Vec4::new(0.0, 0.0, 0.0, 1.0));
            let mut bins = Bins::default();
            illume_raster::draw(&mut fb, &state, &vertices, &tris, &Dyn(shader), &mut bins);
            fb
        };
        for threads in [1, 3] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .expect("a pool");
            let (packed, unpacked) =
                pool.install(|| (draw(&PhongLanes(&plan)), draw(&Unpacked(PhongLanes(&plan)))));
            let drawn = packed
                .color()
                .iter()
                .filter(|c| **c != [0, 0, 0, 255])
                .count();
            assert!(drawn > 1000, "{drawn} pixels drawn");
            assert!(
                packed == unpacked,
                "{threads} threads: packed Phong differs"
            );
        }
    }
}
