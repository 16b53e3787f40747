//! Approximate evaluations of the lighting equation: what cheaper `pow` and `1/sqrt` cost.
//!
//! [`Approximations`] is an [`Arithmetic`] of `illume_material::equation`: with it,
//! [`Lighting::eval_with`] runs the one equation of [`Lighting::eval`] (same order of
//! operations, same degenerate rules) except where the [`Approximations`] say otherwise:
//!
//! 1. **`pow`** ([`PowApprox`]): the specular factor `(n (.) h)^s` and the spot factor
//!    `t^e`, either `powf`, a linearly interpolated lookup table per exponent (as old GL
//!    implementations kept, e.g. Mesa's 256-entry shine table), Schlick's rational
//!    `x / (s - s x + x)`, or `exp2(s * log2(x))` with polynomials of a chosen degree.
//! 2. **`1/sqrt`** ([`RsqrtApprox`]): every normalisation (`VP`, `h`, `VP_e`, the distance
//!    to a positional light `d = d2 / sqrt(d2)`), either correctly rounded or a bit-trick
//!    estimate refined by one Newton step ([`rsqrt_newton`]).
//!
//! With [`Approximations::default`] the result equals [`Lighting::eval`] bit for bit (tested).
//! Each approximation documents its error bound, and the tests check it. (This module
//! was `illume_material::approx`; it is the report's tool, not part of the library.)

use illume::light::EyeLight;
use illume::material::equation::{Arithmetic, V3};
use illume::material::{Face, Lighting, LitColor};
use illume::math::Vec3;

/// How `x^s` is evaluated (the specular and spot exponents).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum PowApprox {
    /// `f32::powf`: correctly rounded or nearly so; the equation of [`Lighting::eval`].
    #[default]
    Exact,
    /// A table of `size` samples `(k / (size - 1))^s`, linearly interpolated.
    ///
    /// Error for `x` in [0, 1]: at most `h^2 s (s - 1) / 8` with `h = 1 / (size - 1)` when
    /// `s >= 2`, at most `h^s` when `s < 2`. Bases above 1 (non-unit normals) fall back to
    /// `powf`. `size` is clamped to at least 2.
    Table {
        /// Number of samples over [0, 1].
        size: u32,
    },
    /// Schlick's rational approximation `x^s ~ x / (s - s x + x)`.
    ///
    /// Exact at 0 and 1 and for `s = 1`; never below `x^s` on [0, 1] for `s >= 1`
    /// (weighted AM-GM); absolute error below 0.204, about 52 levels of 8 bits (with
    /// `x = 1 - t/s` the error tends to `1/(1+t) - e^-t` as `s` grows, largest, 0.2036,
    /// near `t = 2.5`; 0.2016 at `s = 128`). Bases above 1 fall back to `powf`.
    Schlick,
    /// `exp2(s * log2(x))`, `log2` on the mantissa and `exp2` on the fraction by
    /// polynomials of `degree` interpolating at Chebyshev nodes (how GPUs and Mesa do it).
    ///
    /// Interpolation errors: `E_log <= 2 / (ln 2 (d + 1) 4^(d+1))` on [1, 2] and
    /// `E_exp <= 4 (ln 2)^(d+1) / ((d + 1)! 4^(d+1))` on [0, 1], so the relative error of
    /// `x^s` is at most `2^(s E_log) (1 + E_exp) - 1` (plus f32 rounding). `degree` is
    /// clamped to 1..=8.
    Exp2Log2 {
        /// Polynomial degree of both `log2` and `exp2`.
        degree: u32,
    },
}

/// How `1/sqrt(x)` is evaluated in normalisations.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum RsqrtApprox {
    /// `1 / x.sqrt()` (correctly rounded `sqrt`, then a division), as [`Lighting::eval`].
    #[default]
    Exact,
    /// [`rsqrt_newton`]: the bit-trick estimate `0x5f3759df - (bits >> 1)` and one Newton
    /// step; relative error below 1.76e-3.
    NewtonOnce,
    /// [`rsqrt_newton3`]: Lomont's constant `0x5f375a86` and three Newton steps; within
    /// 4e-7 of `1/sqrt(x)`.
    NewtonThrice,
}

/// The bit-trick reciprocal square root: `y0 = from_bits(0x5f3759df - (bits(x) >> 1))`,
/// then one Newton step `y = y0 (1.5 - 0.5 x y0^2)`.
///
/// Precondition: `x` is a positive, normal, finite float; the relative error against
/// `1/sqrt(x)` is then below 1.76e-3 (Lomont's analysis: 1.7513e-3 for this constant).
/// Zero, denormal, infinite, negative or NaN input gives a meaningless (but never
/// panicking) result: callers guard, as [`Approximations::normalize_or_zero`] does.
///
/// ```
/// let y = crate::report::approx::rsqrt_newton(4.0);
/// assert!((y - 0.5).abs() < 0.5 * 1.76e-3);
/// ```
#[inline]
pub fn rsqrt_newton(x: f32) -> f32 {
    let y0 = f32::from_bits(0x5f37_59df_u32.wrapping_sub(x.to_bits() >> 1));
    y0 * (1.5 - 0.5 * x * y0 * y0)
}

/// A near-exact bit-trick reciprocal square root:
/// `y0 = from_bits(0x5f375a86 - (bits(x) >> 1))` (Lomont's constant: relative error below
/// 1.8e-3), then three Newton steps `y = y (1.5 - (0.5 x) y^2)`, each squaring the
/// relative error until f32 rounding dominates: within 4e-7 of `1 / sqrt(x)` (tested
/// over every binade). Tried in the lane kernel in place of `sqrt` and a division and
/// measured slower there on AVX-512 (the README's speed section), so only the report
/// times it.
///
/// Precondition: `x` is a positive, normal, finite float.
///
/// ```
/// let y = crate::report::approx::rsqrt_newton3(4.0);
/// assert!((y - 0.5).abs() < 1e-6);
/// ```
#[inline]
pub fn rsqrt_newton3(x: f32) -> f32 {
    let half = x * 0.5;
    let mut y = f32::from_bits(0x5f37_5a86_u32.wrapping_sub(x.to_bits() >> 1));
    for _ in 0..3 {
        y = y * (1.5 - half * y * y);
    }
    y
}

/// Schlick's rational `x^s ~ x / (s - s x + x)` (`x` in [0, 1]; see [`PowApprox::Schlick`]).
///
/// ```
/// use crate::report::approx::pow_schlick;
/// assert_eq!(pow_schlick(1.0, 64.0), 1.0);
/// assert_eq!(pow_schlick(0.0, 64.0), 0.0);
/// assert!(pow_schlick(0.9, 8.0) >= 0.9f32.powf(8.0));
/// ```
#[inline]
pub fn pow_schlick(x: f32, s: f32) -> f32 {
    x / (s - s * x + x)
}

/// A linearly interpolated table of `x^s` over [0, 1] (see [`PowApprox::Table`]).
#[derive(Clone, Debug, PartialEq)]
pub struct PowTable {
    exponent: f32,
    values: Vec<f32>,
}

impl PowTable {
    /// `size` samples `values[k] = (k / (size - 1))^s` (computed with `powf`); `size >= 2`.
    pub fn new(exponent: f32, size: u32) -> PowTable {
        let n = size.max(2) as usize;
        let step = 1.0 / (n - 1) as f32;
        let values = (0..n).map(|k| (k as f32 * step).powf(exponent)).collect();
        PowTable { exponent, values }
    }

    /// `x^s` by linear interpolation: `f = x (size - 1)`, `k = min(floor f, size - 2)`,
    /// `v[k] + (f - k)(v[k+1] - v[k])`.
    ///
    /// Bases at or below 0 (and NaN) give `v[0]`; bases above 1 fall back to `powf`.
    #[inline]
    pub fn eval(&self, x: f32) -> f32 {
        if x > 1.0 {
            return x.powf(self.exponent);
        }
        if x.is_nan() || x <= 0.0 {
            return self.values[0];
        }
        let last = self.values.len() - 1;
        let f = x * last as f32;
        let k = (f as usize).min(last - 1);
        let t = f - k as f32;
        self.values[k] + t * (self.values[k + 1] - self.values[k])
    }
}

/// `exp2(s log2 x)` with polynomial `log2` and `exp2` (see [`PowApprox::Exp2Log2`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Exp2Log2 {
    /// Monomial coefficients (lowest first) of `p(m) ~ log2(m)` on [1, 2].
    log2: Vec<f32>,
    /// Monomial coefficients (lowest first) of `q(f) ~ 2^f` on [0, 1].
    exp2: Vec<f32>,
}

/// Monomial coefficients (lowest first) of the polynomial interpolating `f` at the `d + 1`
/// Chebyshev nodes of [a, b] (Newton's divided differences in f64).
fn chebyshev_fit(f: impl Fn(f64) -> f64, a: f64, b: f64, degree: usize) -> Vec<f32> {
    let n = degree + 1;
    let xs: Vec<f64> = (0..n)
        .map(|k| {
            let c = ((2 * k + 1) as f64 * std::f64::consts::PI / (2 * n) as f64).cos();
            0.5 * (a + b) + 0.5 * (b - a) * c
        })
        .collect();
    let mut dd: Vec<f64> = xs.iter().map(|&x| f(x)).collect();
    for j in 1..n {
        for i in (j..n).rev() {
            dd[i] = (dd[i] - dd[i - 1]) / (xs[i] - xs[i - j]);
        }
    }
    // Newton form to monomials: p = dd[n-1]; p = p (x - xs[i]) + dd[i] for i descending.
    let mut coef = vec![0.0f64; n];
    coef[0] = dd[n - 1];
    for (len, i) in (1..).zip((0..n - 1).rev()) {
        // coef <- coef * (x - xs[i]) + dd[i]
        let mut next = vec![0.0f64; len + 1];
        for (k, &c) in coef[..len].iter().enumerate() {
            next[k + 1] += c;
            next[k] -= c * xs[i];
        }
        next[0] += dd[i];
        coef[..=len].copy_from_slice(&next);
    }
    coef.iter().map(|&c| c as f32).collect()
}

#[inline]
fn horner(c: &[f32], x: f32) -> f32 {
    c.iter().rev().fold(0.0, |acc, &k| acc * x + k)
}

impl Exp2Log2 {
    /// Fits both polynomials at `degree + 1` Chebyshev nodes; `degree` clamped to 1..=8.
    pub fn new(degree: u32) -> Exp2Log2 {
        let d = degree.clamp(1, 8) as usize;
        Exp2Log2 {
            log2: chebyshev_fit(f64::log2, 1.0, 2.0, d),
            exp2: chebyshev_fit(f64::exp2, 0.0, 1.0, d),
        }
    }

    /// `log2(x)` for positive finite `x`: `e + p(m)` with `x = m 2^e`, `m` in [1, 2)
    /// (denormals are scaled by `2^24` first). Zero gives `-inf`; NaN and negative give NaN.
    #[inline]
    pub fn log2(&self, x: f32) -> f32 {
        if x.is_nan() || x <= 0.0 {
            return if x == 0.0 {
                f32::NEG_INFINITY
            } else {
                f32::NAN
            };
        }
        if x == f32::INFINITY {
            return f32::INFINITY;
        }
        let (x, offset) = if x < f32::MIN_POSITIVE {
            (x * 16_777_216.0, -24)
        } else {
            (x, 0)
        };
        let bits = x.to_bits();
        let e = ((bits >> 23) & 0xff) as i32 - 127 + offset;
        let m = f32::from_bits((bits & 0x007f_ffff) | 0x3f80_0000);
        e as f32 + horner(&self.log2, m)
    }

    /// `2^y`: `q(y - floor y) 2^floor(y)` with the power of two built from its exponent bits;
    /// 0 below `2^-126`, `+inf` above `2^128`, NaN for NaN.
    #[inline]
    pub fn exp2(&self, y: f32) -> f32 {
        if y.is_nan() {
            return f32::NAN;
        }
        if y < -126.0 {
            return 0.0;
        }
        if y >= 128.0 {
            return f32::INFINITY;
        }
        let i = y.floor();
        let f = y - i;
        let scale = f32::from_bits(((i as i32 + 127) as u32) << 23);
        horner(&self.exp2, f) * scale
    }

    /// `x^s = exp2(s log2 x)` for `x >= 0`; `0^s = 0` for `s > 0`.
    #[inline]
    pub fn pow(&self, x: f32, s: f32) -> f32 {
        if x == 0.0 {
            return 0.0;
        }
        self.exp2(s * self.log2(x))
    }
}

/// The approximations [`eval_approx`] uses, with what they precompute (tables, polynomials).
///
/// The default is no approximation: [`eval_approx`] is then [`Lighting::eval`], bit for
/// bit.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Approximations {
    /// How `x^s` is evaluated.
    pub pow: PowApprox,
    /// How `1/sqrt(x)` is evaluated.
    pub rsqrt: RsqrtApprox,
    tables: Vec<PowTable>,
    poly: Option<Exp2Log2>,
}

impl Approximations {
    /// `pow` and `rsqrt`, with tables (for [`PowApprox::Table`]) built for `exponents`.
    ///
    /// A table exponent that was not listed falls back to `powf` (build a new
    /// `Approximations` when a material's shininess changes).
    pub fn new(pow: PowApprox, rsqrt: RsqrtApprox, exponents: &[f32]) -> Approximations {
        let mut tables: Vec<PowTable> = Vec::new();
        if let PowApprox::Table { size } = pow {
            for &e in exponents {
                if !tables.iter().any(|t| t.exponent.to_bits() == e.to_bits()) {
                    tables.push(PowTable::new(e, size));
                }
            }
        }
        let poly = match pow {
            PowApprox::Exp2Log2 { degree } => Some(Exp2Log2::new(degree)),
            _ => None,
        };
        Approximations {
            pow,
            rsqrt,
            tables,
            poly,
        }
    }

    /// [`Self::new`] with the exponents `lighting` uses: both shininesses and every spot exponent.
    pub fn for_lighting(lighting: &Lighting, pow: PowApprox, rsqrt: RsqrtApprox) -> Approximations {
        let mut exponents = vec![lighting.front.shininess, lighting.back.shininess];
        exponents.extend(lighting.lights().iter().map(EyeLight::spot_exponent));
        Approximations::new(pow, rsqrt, &exponents)
    }

    /// `x^s` the chosen way, for `x >= 0` (a clamped dot product).
    #[inline]
    pub fn pow(&self, x: f32, s: f32) -> f32 {
        match self.pow {
            PowApprox::Exact => x.powf(s),
            PowApprox::Table { .. } => match self
                .tables
                .iter()
                .find(|t| t.exponent.to_bits() == s.to_bits())
            {
                Some(t) => t.eval(x),
                None => x.powf(s),
            },
            PowApprox::Schlick => {
                if x > 1.0 {
                    x.powf(s)
                } else {
                    pow_schlick(x, s)
                }
            }
            PowApprox::Exp2Log2 { .. } => match &self.poly {
                Some(p) => p.pow(x, s),
                None => x.powf(s),
            },
        }
    }

    /// `1/sqrt(x)` the chosen way (precondition for the Newton variants: `x` positive normal finite).
    #[inline]
    pub fn rsqrt(&self, x: f32) -> f32 {
        match self.rsqrt {
            RsqrtApprox::Exact => 1.0 / x.sqrt(),
            RsqrtApprox::NewtonOnce => rsqrt_newton(x),
            RsqrtApprox::NewtonThrice => rsqrt_newton3(x),
        }
    }

    /// `v` normalised, or zero when it has no direction: [`illume::math::normalize_or_zero`]
    /// when exact; `v * rsqrt(v.v)` when `v.v` is a positive normal finite float, else the
    /// exact rule.
    #[inline]
    pub fn normalize_or_zero(&self, v: Vec3) -> Vec3 {
        match self.rsqrt {
            RsqrtApprox::Exact => illume::math::normalize_or_zero(v),
            RsqrtApprox::NewtonOnce | RsqrtApprox::NewtonThrice => {
                let len2 = v.dot(v);
                if len2 >= f32::MIN_POSITIVE && len2.is_finite() {
                    v * self.rsqrt(len2)
                } else {
                    illume::math::normalize_or_zero(v)
                }
            }
        }
    }
}

impl Arithmetic<f32> for Approximations {
    /// [`Approximations::pow`].
    #[inline]
    fn pow(&self, x: f32, s: f32) -> f32 {
        Approximations::pow(self, x, s)
    }

    /// [`Approximations::normalize_or_zero`].
    #[inline]
    fn normalize_or_zero(&self, v: V3<f32>) -> V3<f32> {
        Approximations::normalize_or_zero(self, Vec3::from_array(v)).to_array()
    }

    /// `-normalize_or_zero(V)`.
    #[inline]
    fn to_viewer(&self, point: V3<f32>) -> Option<V3<f32>> {
        Some((-Approximations::normalize_or_zero(self, Vec3::from_array(point))).to_array())
    }

    /// With a Newton `rsqrt` and `d.d` a positive normal finite float: `VP = d r` and
    /// `|d| = d.d r` with `r = rsqrt(d.d)`; otherwise exactly the reference's
    /// (`d / sqrt(d.d)` and `sqrt(d.d)`, or the degenerate rules).
    #[inline]
    fn to_light(&self, d: V3<f32>, len2: f32) -> Option<(V3<f32>, f32)> {
        let newton = matches!(
            self.rsqrt,
            RsqrtApprox::NewtonOnce | RsqrtApprox::NewtonThrice
        );
        if newton && len2 >= f32::MIN_POSITIVE && len2.is_finite() {
            let r = self.rsqrt(len2);
            Some(((Vec3::from_array(d) * r).to_array(), len2 * r))
        } else {
            illume::material::equation::Exact.to_light(d, len2)
        }
    }
}

/// Lights one point like [`Lighting::eval`], with the approximations of `approx`:
/// [`Lighting::eval_with`]`(position, normal, face, approx)`.
///
/// Only `x^s` ([`Approximations::pow`]), the normalisations
/// ([`Approximations::normalize_or_zero`]) and `VP` and the distance to a positional light
/// change. With [`Approximations::default`] the result is `lighting.eval(position, normal,
/// face)` exactly.
pub fn eval_approx(
    lighting: &Lighting,
    position: Vec3,
    normal: Vec3,
    face: Face,
    approx: &Approximations,
) -> LitColor {
    lighting.eval_with(position, normal, face, approx)
}

#[cfg(test)]
mod tests;
