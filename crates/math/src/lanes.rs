//! The lane vocabulary every SIMD kernel of illume computes with.
//!
//! illume's hot loops (the lane lighting kernel of illume-material, the span loop of
//! illume-raster, the Phong span shader of illume-shade) work on [`LANES`] points or
//! pixels at once in structure-of-arrays form: one SIMD vector per component, every
//! operation across the lanes. The width is stated here once, as are the helpers the
//! kernels share, so that the kernels cannot drift apart on a rounding or NaN rule.
//!
//! [`F32s`] is `wide`'s `f32x16`: one AVX-512 register where the target has AVX-512,
//! two AVX registers with AVX2, four SSE2 registers on the x86-64 baseline (and
//! SIMD128 on WebAssembly), without `unsafe` in illume.
//!
//! Every helper is written with IEEE operations only, in a fixed order, and states
//! what a NaN or a degenerate lane gives:
//!
//! ```
//! use illume_math::lanes::{F32s, LANES, clamp01, dot3, normalize3_or_zero, splat3};
//! use illume_math::Vec3;
//!
//! let v = splat3(Vec3::new(3.0, 0.0, 4.0));
//! assert_eq!(dot3(&v, &v).to_array(), [25.0; LANES]);
//! assert_eq!(normalize3_or_zero(&v)[2].to_array(), [0.8; LANES]);
//! let c = clamp01(F32s::from_array([f32::NAN; LANES]));
//! assert_eq!(c.to_array(), [0.0; LANES]);
//! ```

use crate::Vec3;

/// Points (or pixels) a lane kernel evaluates together: one AVX-512 register of `f32`.
pub const LANES: usize = 16;

/// [`LANES`] `f32` lanes.
pub type F32s = wide::f32x16;

/// [`LANES`] `u32` lanes (also the bit patterns of [`F32s`] and its comparison masks).
pub type U32s = wide::u32x16;

/// [`LANES`] `i32` lanes.
pub type I32s = wide::i32x16;

/// One scalar component of [`LANES`] points, as the kernels load and store it.
pub type Lane = [f32; LANES];

/// A 3-vector of [`LANES`] points: one [`F32s`] per component `(x, y, z)`.
pub type V3s = [F32s; 3];

/// `(v.x, v.y, v.z)` in every lane.
#[inline(always)]
pub fn splat3(v: Vec3) -> V3s {
    [F32s::splat(v.x), F32s::splat(v.y), F32s::splat(v.z)]
}

/// Loads three component arrays (`x`, `y`, `z` of [`LANES`] points) into vectors.
#[inline(always)]
pub fn load3(a: &[Lane; 3]) -> V3s {
    [
        F32s::from_array(a[0]),
        F32s::from_array(a[1]),
        F32s::from_array(a[2]),
    ]
}

/// `a.b = (a.x b.x + a.y b.y) + a.z b.z` per lane, summed left to right as glam's
/// `Vec3::dot`, without fused multiply-add: a lane gives the scalar `dot`'s bits.
#[inline(always)]
pub fn dot3(a: &V3s, b: &V3s) -> F32s {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// `v * s` per lane with `s = 1 / sqrt(v.v)` where `0 < v.v < inf`, else `s = 0`.
///
/// That is glam's `normalize` (and Mesa's `NORMALIZE_3FV`) bit for bit on every lane
/// whose squared length is a positive finite float. A zero lane and a finite lane
/// whose `v.v` overflows give `(0, 0, 0)`; a component that is NaN or infinite stays
/// NaN (`NaN * 0`, `inf * 0`), so a caller sees that its input was not finite. It does not rescale tiny or huge vectors first, as
/// [`crate::normalize_or_zero`] does: kernels send such lanes to their scalar
/// fallback before they get here.
#[inline(always)]
pub fn normalize3_or_zero(v: &V3s) -> V3s {
    let len2 = dot3(v, v);
    let ok = len2.simd_gt(F32s::ZERO) & len2.simd_lt(F32s::INFINITY);
    let inv = ok.select(F32s::ONE / len2.sqrt(), F32s::ZERO);
    [v[0] * inv, v[1] * inv, v[2] * inv]
}

/// `v * (1 / sqrt(v.v))` per lane where `0 < v.v < inf` ([`normalize3_or_zero`]), and
/// [`crate::normalize_or_zero`] (rescaled first; zero for a zero or non-finite vector)
/// lane by lane elsewhere: the renormalisation of `GL_NORMALIZE` and of Phong's
/// interpolated normal, in lanes. Every lane of the result is finite.
#[inline(always)]
pub fn renormalize3(v: &V3s) -> V3s {
    let len2 = dot3(v, v);
    let ok = len2.simd_gt(F32s::ZERO) & len2.simd_lt(F32s::INFINITY);
    let n = normalize3_or_zero(v);
    if ok.all() {
        return n;
    }
    renormalize3_slow(v, n, ok.to_bitmask())
}

/// [`renormalize3`]'s lanes outside `ok` (a bit per lane), lane by lane.
#[cold]
#[inline(never)]
fn renormalize3_slow(v: &V3s, n: V3s, ok: u32) -> V3s {
    let raw = v.map(F32s::to_array);
    let mut n = n.map(F32s::to_array);
    for k in 0..LANES {
        if ok & (1 << k) == 0 {
            let u = crate::normalize_or_zero(Vec3::new(raw[0][k], raw[1][k], raw[2][k]));
            for (i, c) in n.iter_mut().enumerate() {
                c[k] = u[i];
            }
        }
    }
    n.map(F32s::from_array)
}

/// `clamp(x, 0, 1)` per lane with NaN to `0` and `-0` to `+0`: exactly
/// `let x = if x > 0 { x } else { 0 }; if x < 1 { x } else { 1 }`.
///
/// On x86-64 this is `minps(maxps(x, 0), 1)`: `maxps` returns its second operand when
/// the first is NaN and when both are zeros of either sign, which is that rule.
#[inline(always)]
pub fn clamp01(x: F32s) -> F32s {
    #[cfg(target_arch = "x86_64")]
    {
        x.fast_max(F32s::ZERO).fast_min(F32s::ONE)
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        let x = x.simd_gt(F32s::ZERO).select(x, F32s::ZERO);
        x.simd_lt(F32s::ONE).select(x, F32s::ONE)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The scalar rule [`clamp01`] implements.
    fn clamp01_scalar(x: f32) -> f32 {
        let x = if x > 0.0 { x } else { 0.0 };
        if x < 1.0 { x } else { 1.0 }
    }

    fn specials() -> Vec<f32> {
        let mut v = vec![
            0.0,
            -0.0,
            1.0,
            -1.0,
            0.5,
            1.0 + f32::EPSILON,
            1.0 - f32::EPSILON / 2.0,
            f32::MIN_POSITIVE,
            -f32::MIN_POSITIVE,
            f32::from_bits(1),
            f32::MAX,
            f32::MIN,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::NAN,
            -f32::NAN,
        ];
        let mut rng = illume_testkit::Rng::new(0x2545_f491);
        while v.len() < 4096 {
            v.push(f32::from_bits(rng.next_u64() as u32));
        }
        v
    }

    #[test]
    fn clamp01_is_the_scalar_rule_bit_for_bit() {
        for chunk in specials().chunks_exact(LANES) {
            let got = clamp01(F32s::from_array(chunk.try_into().unwrap())).to_array();
            for (x, g) in chunk.iter().zip(got) {
                assert_eq!(g.to_bits(), clamp01_scalar(*x).to_bits(), "clamp01({x:e})");
            }
        }
    }

    #[test]
    fn dot_and_normalize_are_glams_per_lane() {
        let xs = specials();
        let finite: Vec<f32> = xs
            .iter()
            .copied()
            .filter(|x| x.is_finite() && x.abs() < 1e15 && x.abs() > 1e-15)
            .collect();
        for c in finite.chunks_exact(3 * LANES) {
            let comp = |k: usize| -> Lane { std::array::from_fn(|i| c[3 * i + k]) };
            let v = load3(&[comp(0), comp(1), comp(2)]);
            let d = dot3(&v, &v).to_array();
            let n = normalize3_or_zero(&v).map(|f| f.to_array());
            for i in 0..LANES {
                let s = Vec3::new(c[3 * i], c[3 * i + 1], c[3 * i + 2]);
                assert_eq!(d[i].to_bits(), s.dot(s).to_bits());
                let want = if s.dot(s) > 0.0 && s.dot(s).is_finite() {
                    s.normalize()
                } else {
                    Vec3::ZERO
                };
                let got = Vec3::new(n[0][i], n[1][i], n[2][i]);
                assert_eq!(
                    got.to_array().map(f32::to_bits),
                    want.to_array().map(f32::to_bits)
                );
            }
        }
    }

    #[test]
    fn renormalize3_is_the_scalar_renormalisation_per_lane_and_finite() {
        let xs = specials();
        for c in xs.chunks_exact(3 * LANES) {
            let comp = |k: usize| -> Lane { std::array::from_fn(|i| c[3 * i + k]) };
            let v = load3(&[comp(0), comp(1), comp(2)]);
            let n = renormalize3(&v).map(|f| f.to_array());
            for i in 0..LANES {
                let s = Vec3::new(c[3 * i], c[3 * i + 1], c[3 * i + 2]);
                let len2 = s.dot(s);
                let want = if len2 > 0.0 && len2.is_finite() {
                    s * (1.0 / len2.sqrt())
                } else {
                    crate::normalize_or_zero(s)
                };
                let got = Vec3::new(n[0][i], n[1][i], n[2][i]);
                assert!(got.is_finite(), "{s} -> {got}");
                assert_eq!(
                    got.to_array().map(f32::to_bits),
                    want.to_array().map(f32::to_bits),
                    "{s}"
                );
            }
        }
    }

    #[test]
    fn degenerate_lanes_normalize_to_zero() {
        let v = [
            F32s::from_array([
                0.0,
                f32::NAN,
                1e30,
                f32::INFINITY,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                1.0,
            ]),
            F32s::ZERO,
            F32s::ZERO,
        ];
        let n = normalize3_or_zero(&v).map(|f| f.to_array());
        for i in [0, 2] {
            assert_eq!([n[0][i], n[1][i], n[2][i]], [0.0; 3], "lane {i}");
        }
        for i in [1, 3] {
            assert!(
                n[0][i].is_nan() && n[1][i] == 0.0 && n[2][i] == 0.0,
                "lane {i}"
            );
        }
        assert_eq!([n[0][15], n[1][15], n[2][15]], [1.0, 0.0, 0.0]);
    }
}
