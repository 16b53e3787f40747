//! [`Specialised`] over [`LANES`] points at once, in structure-of-arrays form.
//!
//! The lane kernel runs the specialised plan on `[f32; LANES]` arrays, one
//! array per vector component, written as plain loops over the lanes so that
//! they compile to SIMD instructions (SSE2 on the x86-64 baseline, two
//! registers per array) without `unsafe` or a SIMD crate. Per light, the
//! light's kind is branched on once per group, not per lane.
//!
//! It is not bit-identical to [`crate::Lighting::eval`]: `powf` is replaced by
//! [`pow_lanes`] (`2^(s log2 x)` with polynomials, relative error below
//! `1.5e-5`, the bound of llvmpipe's own `pow`), and the other operations are
//! the scalar kernel's in the same order. The tests bound the difference of the
//! final colour by a quarter of an 8-bit level on random inputs. A group with a
//! non-finite input, a degenerate light distance or a degenerate local-viewer
//! position is evaluated lane by lane with the scalar kernel instead.

// Lane loops index several arrays in lockstep, which is what vectorises.
#![allow(clippy::needless_range_loop)]

use illume_math::Vec3;

use super::{FacePlan, Kind, Specialised};
use crate::Face;

/// `[f(0), .., f(N - 1)]` as a plain loop (`core::array::from_fn` did not inline in these loops).
macro_rules! each {
    ($n:expr, |$k:ident| $e:expr) => {{
        let mut o = [Default::default(); $n];
        for $k in 0..$n {
            o[$k] = $e;
        }
        o
    }};
}

/// Points evaluated together.
pub const LANES: usize = 8;

/// One component of [`LANES`] points.
type F8 = [f32; LANES];

#[inline(always)]
fn splat(v: f32) -> F8 {
    [v; LANES]
}

#[inline(always)]
fn dot(a: &[F8; 3], b: &[F8; 3]) -> F8 {
    each!(LANES, |k| a[0][k] * b[0][k]
        + a[1][k] * b[1][k]
        + a[2][k] * b[2][k])
}

/// `log2(x)` for positive normal `x`: the exponent plus `(2 / ln 2) atanh((m - 1) / (m + 1))`
/// to the `t^9` term, with the mantissa `m` in `[sqrt(1/2), sqrt(2))` (absolute error below 1e-8 + rounding).
#[inline(always)]
fn log2_lane(x: f32) -> f32 {
    let bits = x.to_bits();
    let e = ((bits >> 23) & 0xff) as i32 - 127;
    let m = f32::from_bits((bits & 0x007f_ffff) | 0x3f80_0000);
    let big = m > core::f32::consts::SQRT_2;
    let m = if big { m * 0.5 } else { m };
    let e = e + i32::from(big);
    let t = (m - 1.0) / (m + 1.0);
    let t2 = t * t;
    // 2 / ln 2 times 1, 1/3, 1/5, 1/7, 1/9.
    const C1: f32 = 2.885_39;
    const C3: f32 = 0.961_796_7;
    const C5: f32 = 0.577_078;
    const C7: f32 = 0.412_198_6;
    const C9: f32 = 0.320_598_9;
    e as f32 + t * (C1 + t2 * (C3 + t2 * (C5 + t2 * (C7 + t2 * C9))))
}

/// `2^y` for `y <= 127`: `2^round(y)` built in the exponent bits times the degree-6 Taylor
/// polynomial of `2^f = e^(f ln 2)`, `|f| <= 1/2` (relative error below 2e-7); `y < -127` gives 0.
#[inline(always)]
fn exp2_lane(y: f32) -> f32 {
    const ROUND: f32 = 12_582_912.0; // 1.5 * 2^23: adding and subtracting rounds to an integer
    let y = if y < -127.0 { -127.0 } else { y };
    let y = if y > 127.0 { 127.0 } else { y };
    let r = (y + ROUND) - ROUND;
    let f = y - r;
    // (ln 2)^k / k!
    const A1: f32 = core::f32::consts::LN_2;
    const A2: f32 = 0.240_226_5;
    const A3: f32 = 0.055_504_11;
    const A4: f32 = 0.009_618_129;
    const A5: f32 = 0.001_333_356;
    const A6: f32 = 0.000_154_035_3;
    let p = 1.0 + f * (A1 + f * (A2 + f * (A3 + f * (A4 + f * (A5 + f * A6)))));
    // 2^r: the biased exponent r + 127 (0..=254) read from the low bits of a magic-biased
    // float and shifted into the exponent field (no float-to-int conversion).
    let biased = (r + (127.0 + 8_388_608.0)).to_bits();
    let scale = f32::from_bits(biased << 23);
    p * scale
}

/// `x^s` per lane for `s > 0`: `2^(s log2 x)`, and 0 where `x <= 0`, at most `f32::MAX`.
///
/// Relative error below `1.5e-5` wherever the result is at least `2^-100` (tested
/// against `powf`); results below `2^-126` may flush to zero.
#[inline(always)]
#[must_use]
pub fn pow_lanes(x: &F8, s: f32) -> F8 {
    each!(LANES, |k| {
        let v = exp2_lane(s * log2_lane(x[k]));
        let v = if v < f32::MAX { v } else { f32::MAX };
        if x[k] > 0.0 { v } else { 0.0 }
    })
}

/// Whether `f` holds on every lane (a plain loop: iterator adaptors did not inline here).
#[inline(always)]
fn all(x: &F8, f: impl Fn(f32) -> bool) -> bool {
    let mut ok = true;
    for &v in x {
        ok &= f(v);
    }
    ok
}

/// `v * (1 / sqrt(v.v))` per lane, zero where `v.v` is not positive and finite.
#[inline(always)]
fn normalize_lanes(v: &[F8; 3]) -> [F8; 3] {
    let len2 = dot(v, v);
    let inv: F8 = each!(LANES, |k| {
        if len2[k] > 0.0 && len2[k] < f32::INFINITY {
            1.0 / len2[k].sqrt()
        } else {
            0.0
        }
    });
    each!(3, |i| each!(LANES, |k| v[i][k] * inv[k]))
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
    /// use illume_material::{Face, LightModel, Lighting, Material, Specialised};
    /// use illume_math::{Mat4, Vec3};
    ///
    /// let mut lighting = Lighting::new(LightModel::default(), Material::default(), Material::default());
    /// lighting.add_light(&Light::gl_default(0), Mat4::IDENTITY);
    /// let fast = Specialised::new(&lighting);
    /// let p = [[0.1; 8], [0.2; 8], [-3.0; 8]];
    /// let n = [[0.0; 8], [0.6; 8], [0.8; 8]];
    /// let c = fast.eval_lanes(&p, &n, Face::Front);
    /// let one = lighting.eval(Vec3::new(0.1, 0.2, -3.0), Vec3::new(0.0, 0.6, 0.8), Face::Front).color();
    /// assert!((c[0][3] - one.x).abs() < 1e-3 && c[3][5] == one.w);
    /// ```
    #[must_use]
    pub fn eval_lanes(&self, position: &[F8; 3], normal: &[F8; 3], face: Face) -> [F8; 4] {
        let plan = match (face, &self.back) {
            (Face::Back, Some(b)) => b,
            _ => &self.front,
        };
        let mut finite = true;
        for i in 0..3 {
            for k in 0..LANES {
                finite &= position[i][k].is_finite() & normal[i][k].is_finite();
            }
        }
        let lanes = if finite {
            let n: [F8; 3] = if plan.flip {
                each!(3, |i| each!(LANES, |k| -normal[i][k]))
            } else {
                *normal
            };
            self.plan_lanes(plan, position, &n)
        } else {
            None
        };
        lanes.unwrap_or_else(|| {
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
        })
    }

    /// The lane kernel proper; `None` when a lane is degenerate (the caller then goes scalar).
    #[inline(always)]
    fn plan_lanes(&self, plan: &FacePlan, p: &[F8; 3], n: &[F8; 3]) -> Option<[F8; 4]> {
        let ve: [F8; 3] = if self.local_viewer {
            let len2 = dot(p, p);
            if !all(&len2, |l| l > f32::MIN_POSITIVE && l < f32::INFINITY) {
                return None;
            }
            let v = normalize_lanes(p);
            each!(3, |i| each!(LANES, |k| -v[i][k]))
        } else {
            [splat(0.0), splat(0.0), splat(1.0)]
        };
        let mut primary: [F8; 3] = each!(3, |i| splat(plan.base[i]));
        let mut secondary = [splat(0.0); 3];
        let s = plan.shininess;
        for l in &plan.lights {
            let light = &l.light;
            let (pos, spot, att, spec, const_h) = match l.kind {
                Kind::Directional(spot, spec, h) => (false, spot, false, spec, h),
                Kind::Positional(spot, att, spec) => (true, spot, att, spec, false),
            };
            let (vp, scale): ([F8; 3], F8) = if pos {
                let lp = light.position().truncate();
                let d: [F8; 3] = each!(3, |i| each!(LANES, |k| lp[i] - p[i][k]));
                let len2 = dot(&d, &d);
                if !all(&len2, |l| (f32::MIN_POSITIVE..f32::INFINITY).contains(&l)) {
                    return None;
                }
                let len: F8 = each!(LANES, |k| len2[k].sqrt());
                let vp: [F8; 3] = each!(3, |i| each!(LANES, |k| d[i][k] * (1.0 / len[k])));
                let a: F8 = if att {
                    each!(LANES, |k| light.attenuation(len[k]))
                } else {
                    splat(l.att)
                };
                let scale = if spot {
                    let f = spot_lanes(light, &vp);
                    each!(LANES, |k| a[k] * f[k])
                } else {
                    a
                };
                (vp, scale)
            } else {
                let vp = each!(3, |i| splat(l.vp[i]));
                (vp, splat(if spot { light.spot_factor(l.vp) } else { 1.0 }))
            };
            // Lanes the light reaches; the scale clamped to finite.
            let live: [bool; LANES] = each!(LANES, |k| scale[k] != 0.0 && !scale[k].is_nan());
            let mut any = false;
            for &b in &live {
                any |= b;
            }
            if !any {
                continue;
            }
            let scale: F8 = each!(LANES, |k| scale[k].clamp(-f32::MAX, f32::MAX));
            let ndv = dot(n, &vp);
            let lit: [bool; LANES] = each!(LANES, |k| ndv[k] > 0.0);
            let mut sum: [F8; 3] = each!(3, |i| {
                each!(LANES, |k| {
                    let d = if ndv[k] < f32::MAX { ndv[k] } else { f32::MAX };
                    l.ambient[i] + if lit[k] { l.diffuse[i] * d } else { 0.0 }
                })
            });
            if spec {
                let base: F8 = if self.reflection {
                    let r: [F8; 3] = each!(3, |i| {
                        each!(LANES, |k| n[i][k] * (2.0 * ndv[k]) - vp[i][k])
                    });
                    dot(&r, &ve)
                } else if const_h {
                    let h = each!(3, |i| splat(l.h[i]));
                    dot(n, &h)
                } else {
                    let hv: [F8; 3] = each!(3, |i| each!(LANES, |k| vp[i][k] + ve[i][k]));
                    dot(n, &normalize_lanes(&hv))
                };
                let base: F8 = each!(LANES, |k| if base[k] > 0.0 { base[k] } else { 0.0 });
                let f = if s == 0.0 {
                    splat(1.0)
                } else {
                    pow_lanes(&base, s)
                };
                for i in 0..3 {
                    for k in 0..LANES {
                        let v = if lit[k] { l.specular[i] * f[k] } else { 0.0 };
                        if self.separate {
                            secondary[i][k] += if live[k] { v * scale[k] } else { 0.0 };
                        } else {
                            sum[i][k] += v;
                        }
                    }
                }
            }
            let scaled = pos || spot;
            for i in 0..3 {
                for k in 0..LANES {
                    let v = if scaled {
                        sum[i][k] * scale[k]
                    } else {
                        sum[i][k]
                    };
                    primary[i][k] += if live[k] { v } else { 0.0 };
                }
            }
        }
        let clamp = |x: f32| {
            if x > 0.0 {
                if x < 1.0 { x } else { 1.0 }
            } else {
                0.0
            }
        };
        let alpha = clamp(plan.alpha);
        Some([
            each!(LANES, |k| clamp(
                clamp(primary[0][k]) + clamp(secondary[0][k])
            )),
            each!(LANES, |k| clamp(
                clamp(primary[1][k]) + clamp(secondary[1][k])
            )),
            each!(LANES, |k| clamp(
                clamp(primary[2][k]) + clamp(secondary[2][k])
            )),
            splat(alpha),
        ])
    }
}

/// The spot factor per lane: `max(-VP.s, 0)^e` inside the cone (`-VP.s >= cos cutoff`), else 0;
/// 0 for a zero axis, 1 for exponent 0 (the rules of `EyeLight::spot_factor`).
#[inline(always)]
fn spot_lanes(light: &illume_light::EyeLight, vp: &[F8; 3]) -> F8 {
    let axis = light.spot_axis();
    if axis == Vec3::ZERO {
        return splat(0.0);
    }
    let ax = each!(3, |i| splat(axis[i]));
    let d = dot(vp, &ax);
    let t: F8 = each!(LANES, |k| -d[k]);
    let cos = light.cos_cutoff();
    let e = light.spot_exponent();
    let f = if e == 0.0 {
        splat(1.0)
    } else {
        let base = each!(LANES, |k| if t[k] > 0.0 { t[k] } else { 0.0 });
        pow_lanes(&base, e)
    };
    each!(LANES, |k| if t[k] >= cos { f[k] } else { 0.0 })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{LightModel, Lighting, Material, SpecularModel};
    use illume_light::Light;
    use illume_math::{Mat4, Vec4};

    /// xorshift32 in [0, 1).
    struct Rng(u32);
    impl Rng {
        fn next(&mut self) -> f32 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 17;
            self.0 ^= self.0 << 5;
            (self.0 >> 8) as f32 / (1u32 << 24) as f32
        }
        fn range(&mut self, a: f32, b: f32) -> f32 {
            a + (b - a) * self.next()
        }
        fn color(&mut self) -> Vec4 {
            Vec4::new(self.next(), self.next(), self.next(), self.range(0.2, 1.0))
        }
    }

    #[test]
    fn pow_lanes_is_within_1_5e_5_of_powf() {
        let mut rng = Rng(0x1234_5678);
        let mut worst = 0.0f64;
        for _ in 0..20_000 {
            let s = rng.range(0.05, 128.0);
            let x: F8 = core::array::from_fn(|_| rng.next().powf(rng.range(0.0, 4.0)));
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
        assert_eq!(pow_lanes(&[0.0; LANES], 3.0), [0.0; LANES]);
        assert_eq!(pow_lanes(&[-0.5; LANES], 3.0), [0.0; LANES]);
        assert!((pow_lanes(&[1.0; LANES], 77.0)[0] - 1.0).abs() < 1e-6);
    }

    #[test]
    fn lanes_agree_with_the_scalar_equation_within_a_quarter_level() {
        let mut rng = Rng(0x9e37_79b9);
        let mut worst = 0.0f32;
        for case in 0..3000 {
            let model = LightModel {
                ambient: rng.color(),
                local_viewer: case % 2 == 1,
                two_side: case % 3 == 0,
                separate_specular: case % 5 == 0,
            };
            let mat = |rng: &mut Rng| Material {
                ambient: rng.color(),
                diffuse: rng.color(),
                specular: if rng.next() < 0.2 {
                    Vec4::new(0.0, 0.0, 0.0, 1.0)
                } else {
                    rng.color()
                },
                emission: rng.color() * 0.3,
                shininess: if rng.next() < 0.1 {
                    0.0
                } else {
                    rng.range(0.0, 128.0)
                },
            };
            let (front, back) = (mat(&mut rng), mat(&mut rng));
            let mut lighting = Lighting::new(model, front, back);
            if case % 7 == 0 {
                lighting.specular_model = SpecularModel::Reflection;
            }
            for id in 0..1 + case % 3 {
                let positional = rng.next() < 0.6;
                let (x, y, z) = (
                    rng.range(-4.0, 4.0),
                    rng.range(-4.0, 4.0),
                    rng.range(-4.0, 4.0),
                );
                let spot = rng.next() < 0.5;
                let att = rng.next() < 0.3;
                let light = Light {
                    ambient: rng.color() * 0.3,
                    diffuse: rng.color(),
                    specular: rng.color(),
                    position: Vec4::new(x, y, z + 0.01, if positional { 1.0 } else { 0.0 }),
                    spot_direction: Vec3::new(-x, -y, -z - 1.0),
                    spot_exponent: rng.range(0.0, 40.0),
                    spot_cutoff: if spot { rng.range(10.0, 90.0) } else { 180.0 },
                    constant_attenuation: if att { rng.range(0.5, 2.0) } else { 1.0 },
                    linear_attenuation: if att { rng.range(0.0, 0.5) } else { 0.0 },
                    quadratic_attenuation: if att { rng.range(0.0, 0.2) } else { 0.0 },
                };
                lighting.add_light(&light, Mat4::IDENTITY);
                let _ = id;
            }
            let fast = Specialised::new(&lighting);
            let mut p = [[0.0; LANES]; 3];
            let mut n = [[0.0; LANES]; 3];
            for k in 0..LANES {
                let pk = Vec3::new(
                    rng.range(-2.0, 2.0),
                    rng.range(-2.0, 2.0),
                    rng.range(-6.0, -1.0),
                );
                let nk = Vec3::new(
                    rng.range(-1.0, 1.0),
                    rng.range(-1.0, 1.0),
                    rng.range(-1.0, 1.0),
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
}
