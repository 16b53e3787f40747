//! [`Specialised`] over [`LANES`] points at once, in structure-of-arrays form.
//!
//! The lane kernel runs the specialised plan on [`wide::f32x16`] vectors, one
//! vector per vector component of the sixteen points: the arrays are loaded
//! once at entry, every operation works across the sixteen lanes, and the
//! colours are stored once at exit. `wide` lowers each operation to SIMD
//! instructions (one AVX-512 register per vector where enabled, two AVX
//! registers with AVX2, four SSE2 ones on the x86-64 baseline) without
//! `unsafe` in this crate. The width is stated once, in `illume_math::lanes`. The kernel is latency-bound (a long dependent chain per
//! group), so sixteen lanes in one AVX-512 register cost about what eight
//! did, and on narrower machines the two halves fill each other's latency.
//! Plain loops over `[f32; LANES]` arrays, what this kernel used to be, left
//! the choice to LLVM's SLP vectoriser, which often vectorised across the 3
//! or 4 components of a vector instead of across the lanes (transposes,
//! stack spills, store-forwarding stalls); explicit vectors fix the axis. Per
//! light, the light's kind is branched on once per group, not per lane.
//!
//! The equation is [`crate::equation`]'s body instantiated over
//! [`F32s`] with the lane arithmetic below (the light's kind and the model known at
//! run time, branched on once per group, not per lane).
//!
//! It is not bit-identical to [`crate::Lighting::eval`]: `powf` is replaced by
//! [`pow_lanes`] (`x^n` by squaring for a whole exponent up to 128, else `2^(s log2 x)`
//! with polynomials; relative error below `1.5e-5`, the bound of llvmpipe's own `pow`),
//! and the other operations are the scalar kernel's in the same order (no fused
//! multiply-add, no approximate reciprocals, comparisons and selects written to keep
//! the scalar code's NaN rules). The tests bound the difference of the final
//! colour by a quarter of an 8-bit level on random inputs. A group with a
//! non-finite input, a degenerate light distance or a degenerate
//! local-viewer position is evaluated lane by lane with the scalar kernel
//! instead.

use illume_math::lanes::{F32s, LANES, Lane, U32s, V3s, dot3, load3, normalize3_or_zero, splat3};

use super::{FacePlan, LightPlan, Specialised};
use crate::Face;
use crate::equation::{self, Arithmetic, Num, Source, Tint, Untinted, V3, tint};
use illume_math::{Vec3, Vec4};

/// One lane vector.
type F = F32s;
/// Its bits.
type U = U32s;

const ZERO: F = F::ZERO;
const ONE: F = F::ONE;
const MAX: F = F::MAX;

#[inline(always)]
fn splat(v: f32) -> F {
    F::splat(v)
}

/// `2^23 + 127`: an integer `e` in `-127..=128` plus this, as f32, has the biased exponent
/// `e + 127` in its low mantissa bits (and back: those bits as a float, minus this, are `e`).
const EXP_BIAS: F = F::splat(8_388_608.0 + 127.0);

/// `log2(x)` for positive normal `x`: the exponent plus `(2 / ln 2) atanh((m - 1) / (m + 1))`
/// to the `t^9` term, with the mantissa `m` in `[sqrt(1/2), sqrt(2))` (absolute error below 1e-8 + rounding).
#[inline(always)]
fn log2_v(x: F) -> F {
    // 2 / ln 2 times 1, 1/3, 1/5, 1/7, 1/9.
    const C1: F = F::splat(2.885_39);
    const C3: F = F::splat(0.961_796_7);
    const C5: F = F::splat(0.577_078);
    const C7: F = F::splat(0.412_198_6);
    const C9: F = F::splat(0.320_598_9);
    let bits = x.to_bits();
    // The exponent as a float, exactly (an integer in -127..=128), without an
    // int-to-float conversion (lane by lane in `wide` without AVX2).
    let biased = ((bits >> 23) & U::splat(0xff)) | U::splat(0x4b00_0000);
    let e = F::from_bits(biased) - EXP_BIAS;
    let m = F::from_bits((bits & U::splat(0x007f_ffff)) | U::splat(0x3f80_0000));
    let big = m.simd_gt(F::SQRT_2);
    let m = big.select(m * F::HALF, m);
    let e = e + big.select(ONE, ZERO);
    let t = (m - ONE) / (m + ONE);
    let t2 = t * t;
    e + t * (C1 + t2 * (C3 + t2 * (C5 + t2 * (C7 + t2 * C9))))
}

/// `2^y` for `y <= 127`: `2^round(y)` built in the exponent bits times the degree-6 Taylor
/// polynomial of `2^f = e^(f ln 2)`, `|f| <= 1/2` (relative error below 2e-7); `y < -127` gives 0.
#[inline(always)]
fn exp2_v(y: F) -> F {
    const ROUND: F = F::splat(12_582_912.0); // 1.5 * 2^23: adding and subtracting rounds to an integer
    const LO: F = F::splat(-127.0);
    const HI: F = F::splat(127.0);
    // (ln 2)^k / k!
    const A1: F = F::LN_2;
    const A2: F = F::splat(0.240_226_5);
    const A3: F = F::splat(0.055_504_11);
    const A4: F = F::splat(0.009_618_129);
    const A5: F = F::splat(0.001_333_356);
    const A6: F = F::splat(0.000_154_035_3);
    let y = y.simd_lt(LO).select(LO, y);
    let y = y.simd_gt(HI).select(HI, y);
    let r = (y + ROUND) - ROUND;
    let f = y - r;
    let p = ONE + f * (A1 + f * (A2 + f * (A3 + f * (A4 + f * (A5 + f * A6)))));
    // 2^r: the biased exponent r + 127 (0..=254) read from the low bits of a magic-biased
    // float and shifted into the exponent field (no float-to-int conversion).
    let biased = (r + EXP_BIAS).to_bits();
    let scale = F::from_bits(biased << 23);
    p * scale
}

/// [`pow_lanes`] on a vector: `x^n` by squaring for a whole `s = n` in `1..=`[`MAX_POWI`],
/// else `2^(s log2 x)`; 0 where `x <= 0` (or NaN), at most `f32::MAX`.
#[inline(always)]
fn pow_v(x: F, s: f32) -> F {
    let v = match whole(s) {
        Some(n) => powi_v(x, n),
        None => exp2_v(splat(s) * log2_v(x)),
    };
    let v = v.simd_lt(MAX).select(v, MAX);
    x.simd_gt(ZERO).select(v, ZERO)
}

/// The largest exponent [`pow_v`] takes by squaring: GL's limit for shininess and the
/// spot exponent.
const MAX_POWI: u32 = 128;

/// `s` as a whole number in `1..=MAX_POWI`, if it is one.
#[inline(always)]
fn whole(s: f32) -> Option<u32> {
    (s >= 1.0 && s <= MAX_POWI as f32 && s.fract() == 0.0).then_some(s as u32)
}

/// `x^n` for `n >= 1` by binary exponentiation, from the low bit up: `base` runs through
/// `x, x^2, x^4, ...` and the result is the product, in that order, of the powers whose
/// bit of `n` is set. At most 7 squarings and 7 products for `n <= 128`, so a relative
/// error of at most `(n - 1) 2^-24` (each squaring doubles its input's error and adds
/// one rounding), far inside the polynomial's `1.5e-5`, and a dependent chain a fraction
/// as long as `log2`'s division and two polynomials.
#[inline(always)]
fn powi_v(x: F, n: u32) -> F {
    let (mut base, mut n) = (x, n);
    while n & 1 == 0 {
        base = base * base;
        n >>= 1;
    }
    let mut out = base;
    n >>= 1;
    while n != 0 {
        base = base * base;
        if n & 1 == 1 {
            out *= base;
        }
        n >>= 1;
    }
    out
}

/// `x^s` per lane for `s > 0`: by squaring when `s` is a whole number up to 128 (GL's
/// shininess and spot exponents usually are), else `2^(s log2 x)`; 0 where `x <= 0`, at
/// most `f32::MAX`.
///
/// Relative error below `1.5e-5` wherever the result is at least `2^-100` (tested
/// against `powf`; below `(s - 1) 2^-24` for a whole `s`); results below `2^-126` may
/// flush to zero.
#[inline(always)]
#[must_use]
pub fn pow_lanes(x: &Lane, s: f32) -> Lane {
    pow_v(F::from_array(*x), s).to_array()
}

/// The lane kernel's arithmetic: [`pow_v`], `v * (1 / sqrt(v.v))`; it gives up on a
/// group where a lane's distance to a positional light, or its distance to a local
/// viewer, has a squared length outside the normal floats.
struct LaneArithmetic;

impl Arithmetic<F> for LaneArithmetic {
    #[inline(always)]
    fn pow(&self, x: F, s: f32) -> F {
        pow_v(x, s)
    }
    /// A square root and a division: measured faster on this machine's AVX-512 than
    /// Lomont's estimate refined by three Newton steps (which the speed-against-error
    /// report times as an approximation), see the README.
    #[inline(always)]
    fn normalize_or_zero(&self, v: V3s) -> V3s {
        normalize3_or_zero(&v)
    }
    #[inline(always)]
    fn to_viewer(&self, p: V3s) -> Option<V3s> {
        let len2 = dot3(&p, &p);
        if !(len2.simd_gt(F::MIN_POSITIVE) & len2.simd_lt(F::INFINITY)).all() {
            return None;
        }
        let v = normalize3_or_zero(&p);
        Some([-v[0], -v[1], -v[2]])
    }
    #[inline(always)]
    fn to_light(&self, d: V3s, len2: F) -> Option<(V3s, F)> {
        if !(len2.simd_ge(F::MIN_POSITIVE) & len2.simd_lt(F::INFINITY)).all() {
            return None;
        }
        let len = len2.sqrt();
        let inv = ONE / len;
        Some(([d[0] * inv, d[1] * inv, d[2] * inv], len))
    }
}

impl Source<F> for LightPlan {
    #[inline(always)]
    fn ambient(&self) -> V3s {
        splat3(self.ambient)
    }
    #[inline(always)]
    fn diffuse(&self) -> V3s {
        splat3(self.diffuse)
    }
    #[inline(always)]
    fn specular(&self) -> V3s {
        splat3(self.specular)
    }
    #[inline(always)]
    fn light_ambient(&self) -> V3s {
        splat3(self.light.ambient().truncate())
    }
    #[inline(always)]
    fn light_diffuse(&self) -> V3s {
        splat3(self.light.diffuse().truncate())
    }
    #[inline(always)]
    fn light_specular(&self) -> V3s {
        splat3(self.light.specular().truncate())
    }
    #[inline(always)]
    fn position(&self) -> V3s {
        splat3(self.light.position().truncate())
    }
    #[inline(always)]
    fn direction(&self) -> V3s {
        splat3(self.vp)
    }
    #[inline(always)]
    fn half_vector(&self) -> V3s {
        splat3(self.h)
    }
    #[inline(always)]
    fn constant_attenuation(&self) -> F {
        splat(self.att)
    }
    #[inline(always)]
    fn attenuation_factors(&self) -> [F; 3] {
        self.light.attenuation_factors().map(splat)
    }
    #[inline(always)]
    fn spot_axis(&self) -> Option<V3<F>> {
        let a = self.light.spot_axis();
        (a != Vec3::ZERO).then(|| splat3(a))
    }
    #[inline(always)]
    fn cos_cutoff(&self) -> F {
        splat(self.light.cos_cutoff())
    }
    #[inline(always)]
    fn spot_exponent(&self) -> f32 {
        self.light.spot_exponent()
    }
    /// The scalar spot factor (with `powf`), splatted.
    #[inline(always)]
    fn directional_spot<A: Arithmetic<F>>(&self, _: &A) -> F {
        splat(self.spot)
    }
}

impl Specialised {
    /// Lights [`LANES`] points at once and returns their final colours
    /// `clamp(clamp(primary) + clamp(secondary))`, one array per channel (r, g, b, a).
    ///
    /// `position[i][k]` is component `i` of point `k`, likewise `normal`; all points
    /// share `face`. The same as [`Specialised::eval`]`(..).color()` per lane except for
    /// `pow` (see the module docs): within a quarter of an 8-bit level (tested).
    ///
    /// ```
    /// use illume_light::Light;
    /// use illume_material::{Face, LANES, LightModel, Lighting, Material, Specialised};
    /// use illume_math::{Mat4, Vec3};
    ///
    /// let mut lighting = Lighting::new(LightModel::default(), Material::default(), Material::default());
    /// lighting.add_light(&Light::gl_default(0), Mat4::IDENTITY);
    /// let fast = Specialised::new(&lighting);
    /// let p = [[0.1; LANES], [0.2; LANES], [-3.0; LANES]];
    /// let n = [[0.0; LANES], [0.6; LANES], [0.8; LANES]];
    /// let c = fast.eval_lanes(&p, &n, Face::Front);
    /// let one = lighting.eval(Vec3::new(0.1, 0.2, -3.0), Vec3::new(0.0, 0.6, 0.8), Face::Front).color();
    /// assert!((c[0][3] - one.x).abs() < 1e-3 && c[3][LANES - 1] == one.w);
    /// ```
    #[must_use]
    pub fn eval_lanes(&self, position: &[Lane; 3], normal: &[Lane; 3], face: Face) -> [Lane; 4] {
        let n = load3(normal);
        if (n[0].is_finite() & n[1].is_finite() & n[2].is_finite()).all() {
            self.eval_lanes_with(load3(position), || n, face)
        } else {
            self.eval_scalar(&load3(position), &n, face)
        }
    }

    /// [`Specialised::eval_lanes`]`(position, normal(), face)`, bit for bit, for a
    /// `normal()` finite in every lane (a renormalised normal always is), with `normal`
    /// called only when it is needed: when a light reaches some lane of the group
    /// (`att * spot` neither 0 nor NaN), or when the group goes to the scalar kernel.
    ///
    /// A group that no light reaches (outside every spotlight's cone) is
    /// `clamp(e_cm + a_cm a_cs)` whatever its normal, so a Phong span need not
    /// interpolate and renormalise its normals there.
    #[inline]
    #[must_use]
    pub fn eval_lanes_with(
        &self,
        position: V3s,
        normal: impl Fn() -> V3s,
        face: Face,
    ) -> [Lane; 4] {
        let p = position;
        let finite = (p[0].is_finite() & p[1].is_finite() & p[2].is_finite()).all();
        let mut n = None;
        let plan = self.plan(face);
        if finite && let Some(c) = self.plan_lanes(plan, &Untinted, p, &normal, &mut n) {
            return c;
        }
        let n = n.unwrap_or_else(normal);
        self.eval_scalar(&p, &n, face)
    }

    /// [`Specialised::eval_lanes`] for points of colours `color` (`color[i][k]` is channel
    /// `i` of point `k`) under the plan's tracking ([`Specialised::replan_tracked`]): the
    /// lane kernel with the tracked material colours read per lane. The same as
    /// [`Specialised::eval_tracked`]`(..).color()` per lane except for `pow`: within a
    /// quarter of an 8-bit level (tested). Without tracking (or for an untracked face) it
    /// is `eval_lanes`.
    ///
    /// ```
    /// use illume_light::Light;
    /// use illume_material::{ColorMaterial, Face, LANES, LightModel, Lighting, Material, Specialised, Tracking};
    /// use illume_math::{Mat4, Vec3, Vec4};
    ///
    /// let mut lighting = Lighting::new(LightModel::default(), Material::default(), Material::default());
    /// lighting.add_light(&Light::gl_default(0), Mat4::IDENTITY);
    /// let tracking = Tracking { mode: ColorMaterial::AmbientAndDiffuse, front: true, back: true };
    /// let fast = Specialised::new_tracked(&lighting, Some(tracking));
    /// let p = [[0.1; LANES], [0.2; LANES], [-3.0; LANES]];
    /// let n = [[0.0; LANES], [0.6; LANES], [0.8; LANES]];
    /// let c = [[1.0; LANES], [0.5; LANES], [0.0; LANES], [0.25; LANES]];
    /// let got = fast.eval_lanes_tracked(&p, &n, &c, Face::Front);
    /// let (pk, nk) = (Vec3::new(0.1, 0.2, -3.0), Vec3::new(0.0, 0.6, 0.8));
    /// let one = lighting.eval_tracked(pk, nk, Face::Front, tracking, Vec4::new(1.0, 0.5, 0.0, 0.25));
    /// assert!((got[1][3] - one.color().y).abs() < 1e-3 && got[3][0] == 0.25);
    /// ```
    #[must_use]
    pub fn eval_lanes_tracked(
        &self,
        position: &[Lane; 3],
        normal: &[Lane; 3],
        color: &[Lane; 4],
        face: Face,
    ) -> [Lane; 4] {
        let plan = self.plan(face);
        let Some(mode) = plan.tracked else {
            return self.eval_lanes(position, normal, face);
        };
        let (p, n) = (load3(position), load3(normal));
        let finite = |v: &V3s| (v[0].is_finite() & v[1].is_finite() & v[2].is_finite()).all();
        if finite(&p) && finite(&n) {
            let tint = equation::Tinted {
                mode,
                color: color.map(F::from_array),
            };
            if let Some(c) = self.plan_lanes(plan, &tint, p, &|| n, &mut None) {
                return c;
            }
        }
        self.eval_scalar_tracked(&p, &n, color, face)
    }

    /// [`Specialised::eval_tracked`]`(..).color()` lane by lane: the tracked kernel's
    /// fallback.
    #[cold]
    #[inline(never)]
    fn eval_scalar_tracked(
        &self,
        position: &V3s,
        normal: &V3s,
        color: &[Lane; 4],
        face: Face,
    ) -> [Lane; 4] {
        let position = position.map(F::to_array);
        let normal = normal.map(F::to_array);
        let mut out = [[0.0; LANES]; 4];
        for k in 0..LANES {
            let p = Vec3::new(position[0][k], position[1][k], position[2][k]);
            let n = Vec3::new(normal[0][k], normal[1][k], normal[2][k]);
            let c = Vec4::new(color[0][k], color[1][k], color[2][k], color[3][k]);
            let c = self.eval_tracked(p, n, c, face).color();
            for (i, v) in c.to_array().into_iter().enumerate() {
                out[i][k] = v;
            }
        }
        out
    }

    /// [`Specialised::eval`]`(..).color()` lane by lane: the kernel's fallback.
    #[cold]
    #[inline(never)]
    fn eval_scalar(&self, position: &V3s, normal: &V3s, face: Face) -> [Lane; 4] {
        let position = position.map(F::to_array);
        let normal = normal.map(F::to_array);
        let mut out = [[0.0; LANES]; 4];
        for k in 0..LANES {
            let p = Vec3::new(position[0][k], position[1][k], position[2][k]);
            let n = Vec3::new(normal[0][k], normal[1][k], normal[2][k]);
            let c = self.eval(p, n, face).color();
            for (i, v) in c.to_array().into_iter().enumerate() {
                out[i][k] = v;
            }
        }
        out
    }

    /// The lane kernel proper; `None` when a lane is degenerate (the caller then goes
    /// scalar). The normal is `normal()`, asked for (into `n`, unflipped) by the first
    /// light that reaches a lane; `None` too when it is not finite.
    #[inline(always)]
    fn plan_lanes<T: Tint<F>>(
        &self,
        plan: &FacePlan,
        tint: &T,
        p: V3s,
        normal: &impl Fn() -> V3s,
        n: &mut Option<V3s>,
    ) -> Option<[Lane; 4]> {
        let model = self.model;
        let ops = LaneArithmetic;
        let zero = [ZERO; 3];
        let base = tint::scene(
            &ops,
            tint,
            splat3(plan.base),
            splat3(plan.emission),
            splat3(plan.scene_ambient),
            splat3(plan.a_cs),
        );
        let (mut at, mut sums) = equation::begin(model, &ops, base, p, zero, plan.shininess)?;
        for l in &plan.lights {
            let Some(reach) = equation::light_reach(l.kind, l, &ops, &at.p)? else {
                continue;
            };
            if n.is_none() {
                let v = normal();
                *n = Some(v);
                if !(v[0].is_finite() & v[1].is_finite() & v[2].is_finite()).all() {
                    return None;
                }
                at.n = if plan.flip { [-v[0], -v[1], -v[2]] } else { v };
            }
            equation::light_shade(l.kind, model, l, &ops, tint, &at, &reach, &mut sums);
        }
        let (primary, secondary) = equation::finish(&ops, &sums);
        let alpha = tint::alpha(&ops, tint, equation::lit_alpha(splat(plan.alpha)));
        let color = |i: usize| (primary[i] + secondary[i]).clamp01().to_array();
        Some([color(0), color(1), color(2), alpha.to_array()])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{LightModel, Lighting, Material, SpecularModel};
    use illume_light::Light;
    use illume_math::{Mat4, Vec4};

    use crate::equation::{Exact, LightKind};
    use illume_light::EyeLight;
    use illume_testkit::Rng;

    /// A colour with channels in [0, 1) and alpha in [0.2, 1).
    fn color(rng: &mut Rng) -> Vec4 {
        Vec4::new(
            rng.unit_f32(),
            rng.unit_f32(),
            rng.unit_f32(),
            rng.range_f32(0.2, 1.0),
        )
    }

    /// `light` planned with a white specular product.
    fn plan_of(light: EyeLight) -> LightPlan {
        let vp = light.direction_to_light_or_zero(Vec3::ZERO);
        let kind = LightKind::planned(&light, true, false);
        LightPlan {
            light,
            kind,
            index: kind.index(),
            ambient: Vec3::ZERO,
            diffuse: Vec3::ONE,
            specular: Vec3::ONE,
            vp,
            h: Vec3::Z,
            att: light.attenuation(0.0),
            spot: light.spot_factor(vp),
        }
    }

    #[test]
    fn pow_lanes_is_within_1_5e_5_of_powf() {
        let mut rng = Rng::new(0x1234_5678);
        let mut worst = 0.0f64;
        for _ in 0..20_000 {
            let s = rng.range_f32(0.05, 128.0);
            let x: Lane = core::array::from_fn(|_| rng.unit_f32().powf(rng.range_f32(0.0, 4.0)));
            let got = pow_lanes(&x, s);
            for k in 0..LANES {
                let want = f64::from(x[k]).powf(f64::from(s));
                if want >= 2f64.powi(-100) {
                    let rel = ((f64::from(got[k]) - want) / want).abs();
                    worst = worst.max(rel);
                }
            }
        }
        assert!(worst < 1.5e-5, "worst relative error {worst}");
        // Whole exponents (by squaring): within (n - 1) 2^-24, every n GL allows.
        for n in 1..=MAX_POWI {
            let x: Lane = core::array::from_fn(|_| rng.unit_f32().powf(rng.range_f32(0.0, 1.0)));
            let got = pow_lanes(&x, n as f32);
            for k in 0..LANES {
                let want = f64::from(x[k]).powi(n as i32);
                if want >= 2f64.powi(-100) {
                    let rel = ((f64::from(got[k]) - want) / want).abs();
                    let bound = f64::from(n.max(2) - 1) * 2f64.powi(-24) * 1.01;
                    assert!(rel <= bound, "x {} ^ {n}: {rel} > {bound}", x[k]);
                }
            }
        }
        assert_eq!(pow_lanes(&[2.0; LANES], 7.0), [128.0; LANES]);
        assert_eq!(pow_lanes(&[3.0; LANES], 1.0), [3.0; LANES]);
        assert_eq!(pow_lanes(&[f32::MAX; LANES], 2.0), [f32::MAX; LANES]);
        assert_eq!(pow_lanes(&[f32::NAN; LANES], 2.0), [0.0; LANES]);
        assert_eq!(whole(2.5), None);
        assert_eq!(whole(0.0), None);
        assert_eq!(whole(129.0), None);
        assert_eq!(whole(128.0), Some(128));
        assert_eq!(pow_lanes(&[0.0; LANES], 3.0), [0.0; LANES]);
        assert_eq!(pow_lanes(&[-0.5; LANES], 3.0), [0.0; LANES]);
        assert!((pow_lanes(&[1.0; LANES], 77.0)[0] - 1.0).abs() < 1e-6);
    }

    fn eye_light(spot: (f32, f32, Vec3), att: [f32; 3], positional: bool) -> EyeLight {
        Light {
            position: Vec4::new(0.5, 1.0, 2.0, if positional { 1.0 } else { 0.0 }),
            spot_exponent: spot.0,
            spot_cutoff: spot.1,
            spot_direction: spot.2,
            constant_attenuation: att[0],
            linear_attenuation: att[1],
            quadratic_attenuation: att[2],
            ..Light::gl_default(0)
        }
        .to_eye(Mat4::IDENTITY)
    }

    #[test]
    fn attenuation_lanes_and_scalar_are_the_lights_attenuation_bit_for_bit() {
        let mut rng = Rng::new(0x2545_f491);
        let mut d: Vec<f32> = vec![
            0.0,
            -0.0,
            1.0,
            f32::MIN_POSITIVE,
            1e-30,
            1e-20,
            1e19,
            1e20,
            f32::MAX,
            f32::INFINITY,
            f32::NAN,
            -1.0,
        ];
        d.extend((0..4000).map(|_| rng.range_f32(0.0, 20.0)));
        d.truncate(d.len() / LANES * LANES);
        let factors = [
            [1.0, 0.0, 0.0],
            [2.0, 0.0, 0.0],
            [0.0, 0.0, 0.0],
            [1.0, 0.5, 0.0],
            [0.5, 0.25, 0.125],
            [0.0, 0.0, 1e-30],
            [0.0, 1e-38, 0.0],
            [1.0, -1.0, 0.0],
            [-1e-39, 0.0, 0.0],
            [3.0, 2.0, 1e30],
            // -0 + 0 * -0 + (-1 * -0) * -0 = -0 at distance -0: MAX, not -MAX.
            [-0.0, 0.0, -1.0],
        ];
        for att in factors {
            for positional in [true, false] {
                let light = eye_light((0.0, 180.0, Vec3::NEG_Z), att, positional);
                let plan = plan_of(light);
                for chunk in d.chunks_exact(LANES) {
                    let x: Lane = chunk.try_into().unwrap();
                    let got = if plan.kind.attenuated {
                        equation::attenuation(&plan, F::from_array(x)).to_array()
                    } else if positional {
                        [<LightPlan as Source<F>>::constant_attenuation(&plan).to_array()[0]; LANES]
                    } else {
                        [1.0; LANES]
                    };
                    for k in 0..LANES {
                        let want = light.attenuation(x[k]).to_bits();
                        assert_eq!(got[k].to_bits(), want, "{att:?} {positional} d {}", x[k]);
                        if plan.kind.attenuated {
                            let scalar = equation::attenuation(&plan, x[k]);
                            assert_eq!(scalar.to_bits(), want, "{att:?} scalar d {}", x[k]);
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn spot_lanes_follow_the_lights_spot_factor_and_scalar_is_it() {
        let mut rng = Rng::new(0x6a09_e667);
        let axes = [Vec3::NEG_Z, Vec3::new(0.3, -1.0, -2.0), Vec3::ZERO];
        for axis in axes {
            for cutoff in [0.0, 15.0, 45.0, 89.0, 90.0] {
                for e in [0.0, 0.5, 7.0, 128.0] {
                    let light = eye_light((e, cutoff, axis), [1.0, 0.0, 0.0], true);
                    for _ in 0..200 {
                        let v: [Vec3; LANES] = core::array::from_fn(|k| match k {
                            0 => -light.spot_axis(),
                            1 => Vec3::new(f32::NAN, 0.0, 0.0),
                            _ => Vec3::new(
                                rng.range_f32(-1.0, 1.0),
                                rng.range_f32(-1.0, 1.0),
                                rng.range_f32(-1.0, 1.0),
                            )
                            .normalize_or_zero(),
                        });
                        let vp: V3s = [0, 1, 2].map(|i| F::from_array(v.map(|v| v[i])));
                        let plan = plan_of(light);
                        let got = equation::spot_factor(&plan, &LaneArithmetic, &vp).to_array();
                        for k in 0..LANES {
                            let want = light.spot_factor(v[k]);
                            let scalar = equation::spot_factor(&plan, &Exact, &v[k].to_array());
                            assert_eq!(
                                scalar.to_bits(),
                                want.to_bits(),
                                "scalar {axis} {cutoff} {e}"
                            );
                            // Bit for bit without `pow` (exponent 0, outside the cone, no
                            // axis); else within `pow_lanes`' bound.
                            if e == 0.0 || want == 0.0 || axis == Vec3::ZERO {
                                assert_eq!(got[k].to_bits(), want.to_bits(), "{axis} {cutoff} {e}");
                            } else if want >= 2f32.powi(-100) {
                                let rel = ((got[k] - want) / want).abs();
                                assert!(rel < 1.5e-5, "{axis} {cutoff} {e}: {} vs {want}", got[k]);
                            }
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn lanes_agree_with_the_scalar_equation_within_a_quarter_level() {
        let mut rng = Rng::new(0x9e37_79b9);
        let mut worst = 0.0f32;
        for case in 0..3000 {
            let model = LightModel {
                ambient: color(&mut rng),
                local_viewer: case % 2 == 1,
                two_side: case % 3 == 0,
                separate_specular: case % 5 == 0,
            };
            let mat = |rng: &mut Rng| Material {
                ambient: color(rng),
                diffuse: color(rng),
                specular: if rng.unit_f32() < 0.2 {
                    Vec4::new(0.0, 0.0, 0.0, 1.0)
                } else {
                    color(rng)
                },
                emission: color(rng) * 0.3,
                shininess: if rng.unit_f32() < 0.1 {
                    0.0
                } else {
                    rng.range_f32(0.0, 128.0)
                },
            };
            let (front, back) = (mat(&mut rng), mat(&mut rng));
            let mut lighting = Lighting::new(model, front, back);
            if case % 7 == 0 {
                lighting.specular_model = SpecularModel::Reflection;
            }
            for id in 0..1 + case % 3 {
                let positional = rng.unit_f32() < 0.6;
                let (x, y, z) = (
                    rng.range_f32(-4.0, 4.0),
                    rng.range_f32(-4.0, 4.0),
                    rng.range_f32(-4.0, 4.0),
                );
                let spot = rng.unit_f32() < 0.5;
                let att = rng.unit_f32() < 0.3;
                let light = Light {
                    ambient: color(&mut rng) * 0.3,
                    diffuse: color(&mut rng),
                    specular: color(&mut rng),
                    position: Vec4::new(x, y, z + 0.01, if positional { 1.0 } else { 0.0 }),
                    spot_direction: Vec3::new(-x, -y, -z - 1.0),
                    spot_exponent: rng.range_f32(0.0, 40.0),
                    spot_cutoff: if spot {
                        rng.range_f32(10.0, 90.0)
                    } else {
                        180.0
                    },
                    constant_attenuation: if att { rng.range_f32(0.5, 2.0) } else { 1.0 },
                    linear_attenuation: if att { rng.range_f32(0.0, 0.5) } else { 0.0 },
                    quadratic_attenuation: if att { rng.range_f32(0.0, 0.2) } else { 0.0 },
                };
                lighting.add_light(&light, Mat4::IDENTITY);
                let _ = id;
            }
            let fast = Specialised::new(&lighting);
            let mut p = [[0.0; LANES]; 3];
            let mut n = [[0.0; LANES]; 3];
            for k in 0..LANES {
                let pk = Vec3::new(
                    rng.range_f32(-2.0, 2.0),
                    rng.range_f32(-2.0, 2.0),
                    rng.range_f32(-6.0, -1.0),
                );
                let nk = Vec3::new(
                    rng.range_f32(-1.0, 1.0),
                    rng.range_f32(-1.0, 1.0),
                    rng.range_f32(-1.0, 1.0),
                )
                .normalize_or_zero();
                for i in 0..3 {
                    p[i][k] = pk[i];
                    n[i][k] = nk[i];
                }
            }
            for face in [Face::Front, Face::Back] {
                let got = fast.eval_lanes(&p, &n, face);
                for k in 0..LANES {
                    let pk = Vec3::new(p[0][k], p[1][k], p[2][k]);
                    let nk = Vec3::new(n[0][k], n[1][k], n[2][k]);
                    let want = lighting.eval(pk, nk, face).color();
                    for i in 0..4 {
                        worst = worst.max((got[i][k] - want[i]).abs());
                    }
                }
            }
        }
        assert!(
            worst <= 0.25 / 255.0,
            "worst difference {worst} (bound 1/1020)"
        );
    }

    #[test]
    fn eval_lanes_with_is_eval_lanes_and_asks_for_the_normal_only_where_a_light_reaches() {
        let mut rng = Rng::new(0x510e_527f);
        let shiny = Material {
            specular: Vec4::ONE,
            shininess: 20.0,
            ..Material::default()
        };
        let (mut asked, mut skipped) = (0, 0);
        for case in 0..400 {
            let mut lighting = Lighting::new(LightModel::default(), shiny, shiny);
            for _ in 0..1 + case % 2 {
                let light = Light {
                    position: Vec4::new(0.5, 4.0, 1.0, if case % 5 == 4 { 0.0 } else { 1.0 }),
                    spot_direction: Vec3::new(0.0, -1.0, -0.2),
                    spot_cutoff: [10.0, 35.0, 180.0][case % 3],
                    spot_exponent: 8.0,
                    ..Light::gl_default(0)
                };
                lighting.add_light(&light, Mat4::IDENTITY);
            }
            let fast = Specialised::new(&lighting);
            // A group on a floor: inside, outside or across the cone.
            let (cx, cz) = (rng.range_f32(-6.0, 6.0), rng.range_f32(-6.0, 6.0));
            let p: [Lane; 3] = [
                core::array::from_fn(|_| cx + rng.range_f32(-0.5, 0.5)),
                [0.0; LANES],
                core::array::from_fn(|_| cz + rng.range_f32(-0.5, 0.5)),
            ];
            let n: [Lane; 3] = [[0.0; LANES], [1.0; LANES], [0.0; LANES]];
            let calls = core::cell::Cell::new(0);
            let got = fast.eval_lanes_with(
                load3(&p),
                || {
                    calls.set(calls.get() + 1);
                    load3(&n)
                },
                Face::Front,
            );
            let want = fast.eval_lanes(&p, &n, Face::Front);
            assert_eq!(
                got.map(|c| c.map(f32::to_bits)),
                want.map(|c| c.map(f32::to_bits))
            );
            assert!(calls.get() <= 1);
            if calls.get() == 1 {
                asked += 1;
            } else {
                skipped += 1;
            }
        }
        assert!(
            asked > 50 && skipped > 50,
            "asked {asked}, skipped {skipped}"
        );
    }

    #[test]
    fn degenerate_groups_take_the_scalar_kernel() {
        let mut lighting = Lighting::new(
            LightModel::default(),
            Material::default(),
            Material::default(),
        );
        lighting.add_light(
            &Light {
                position: Vec4::new(0.0, 0.0, 0.0, 1.0),
                ..Light::gl_default(0)
            },
            Mat4::IDENTITY,
        );
        let fast = Specialised::new(&lighting);
        // Lane 0 sits on the light (distance 0), lane 1 has a NaN normal.
        let mut p = [[0.5; LANES], [0.5; LANES], [-2.0; LANES]];
        p[0][0] = 0.0;
        p[1][0] = 0.0;
        p[2][0] = 0.0;
        let mut n = [[0.0; LANES], [0.0; LANES], [1.0; LANES]];
        n[0][1] = f32::NAN;
        let got = fast.eval_lanes(&p, &n, Face::Front);
        for k in 0..LANES {
            let pk = Vec3::new(p[0][k], p[1][k], p[2][k]);
            let nk = Vec3::new(n[0][k], n[1][k], n[2][k]);
            let want = lighting.eval(pk, nk, Face::Front).color();
            assert_eq!(
                [got[0][k], got[1][k], got[2][k], got[3][k]],
                want.to_array(),
                "lane {k}"
            );
        }
    }

    #[test]
    fn one_degenerate_lane_anywhere_sends_the_whole_group_scalar() {
        let shiny = Material {
            specular: Vec4::ONE,
            shininess: 37.0,
            ..Material::default()
        };
        let mut lighting = Lighting::new(LightModel::default(), shiny, shiny);
        lighting.add_light(
            &Light {
                position: Vec4::new(1.0, 2.0, 1.0, 1.0),
                specular: Vec4::ONE,
                ..Light::gl_default(0)
            },
            Mat4::IDENTITY,
        );
        let fast = Specialised::new(&lighting);
        let mut rng = Rng::new(0x3c6e_f372);
        let mut p = [[0.0; LANES]; 3];
        let mut n = [[0.0; LANES]; 3];
        for k in 0..LANES {
            let nk = Vec3::new(rng.range_f32(-0.3, 0.3), rng.range_f32(-0.3, 0.3), 1.0).normalize();
            for i in 0..3 {
                p[i][k] = [rng.range_f32(-1.0, 1.0), rng.range_f32(-1.0, 1.0), -3.0][i];
                n[i][k] = nk[i];
            }
        }
        let scalar = |p: &[Lane; 3], n: &[Lane; 3], k: usize| {
            let pk = Vec3::new(p[0][k], p[1][k], p[2][k]);
            let nk = Vec3::new(n[0][k], n[1][k], n[2][k]);
            fast.eval(pk, nk, Face::Front).color().to_array()
        };
        let lane = |c: &[Lane; 4], k: usize| [c[0][k], c[1][k], c[2][k], c[3][k]];
        // The lane kernel's `pow` shows: some lane of the clean group is not the scalar result.
        let clean = fast.eval_lanes(&p, &n, Face::Front);
        assert!((0..LANES).any(|k| lane(&clean, k) != scalar(&p, &n, k)));
        for bad in 0..LANES {
            let mut n = n;
            n[2][bad] = f32::NAN;
            let got = fast.eval_lanes(&p, &n, Face::Front);
            for k in 0..LANES {
                assert_eq!(
                    lane(&got, k),
                    scalar(&p, &n, k),
                    "NaN in lane {bad}, lane {k}"
                );
            }
        }
    }
}
