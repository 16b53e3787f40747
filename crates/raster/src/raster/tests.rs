//! The lane and span helpers against their scalar rules.

use illume_math::Vec4;
use illume_math::lanes::{F32s, LANES, U32s};

use super::coverage::span;
use super::lanes::{blend_src_alpha_lanes, depth24_lanes, fma_lanes, rgba8_lanes};
use crate::blend_src_alpha;
use crate::framebuffer::{depth24, rgba8};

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

/// `fma_lanes` rounds once, as `f32::mul_add` does, lane by lane, including products
/// whose separate rounding would change the sum (and non-finite lanes).
#[test]
fn fma_lanes_is_mul_add() {
    let mut rng = illume_testkit::Rng::new(0xfa57_f00d);
    let mut fused_differs = 0;
    for round in 0..20_000 {
        let mut a = [0.0f32; LANES];
        let mut b = [0.0f32; LANES];
        let mut c = [0.0f32; LANES];
        for k in 0..LANES {
            a[k] = rng.range_f32(-2.0, 2.0);
            b[k] = rng.range_f32(-64.0, 64.0);
            // Often nearly cancelling the product: where fusing shows.
            c[k] = if rng.below(2) == 0 {
                -(a[k] * b[k]) * (1.0 + rng.range_f32(-1e-6, 1e-6))
            } else {
                rng.range_f32(-1.0, 1.0)
            };
        }
        if round == 0 {
            (a[0], b[0], c[0]) = (f32::INFINITY, 0.0, 1.0);
            (a[1], b[1], c[1]) = (f32::MAX, 2.0, -f32::MAX);
            (a[2], b[2], c[2]) = (f32::NAN, 1.0, 1.0);
        }
        let got = fma_lanes(
            F32s::from_array(a),
            F32s::from_array(b),
            F32s::from_array(c),
        );
        for (k, g) in got.to_array().into_iter().enumerate() {
            let want = a[k].mul_add(b[k], c[k]);
            assert!(
                g.to_bits() == want.to_bits() || (g.is_nan() && want.is_nan()),
                "lane {k}: fma({}, {}, {}) = {want}, got {g}",
                a[k],
                b[k],
                c[k]
            );
            fused_differs += usize::from(want != a[k] * b[k] + c[k]);
        }
    }
    assert!(
        fused_differs > 1000,
        "{fused_differs} cases tell fused from unfused"
    );
}

/// The lane blend gives [`blend_src_alpha`]'s bytes for every source alpha, source and
/// destination value (each channel its own value: the red channel takes every source and
/// destination, the others the same values mixed).
#[test]
fn blend_src_alpha_lanes_is_the_scalar_blend() {
    for a in 0..=255u32 {
        for s in 0..=255u32 {
            for d0 in (0..256u32).step_by(LANES) {
                let src: [u32; LANES] = core::array::from_fn(|k| {
                    s | (255 - s) << 8 | ((s + 7 * k as u32) & 255) << 16 | a << 24
                });
                let dst: [u32; LANES] = core::array::from_fn(|k| {
                    let d = d0 + k as u32;
                    d | (255 - d) << 8 | ((d * 3) & 255) << 16 | ((d + a) & 255) << 24
                });
                let got =
                    blend_src_alpha_lanes(U32s::from_array(src), U32s::from_array(dst)).to_array();
                for k in 0..LANES {
                    let want = blend_src_alpha(src[k].to_le_bytes(), dst[k].to_le_bytes());
                    assert_eq!(
                        got[k].to_le_bytes(),
                        want,
                        "src {:08x} dst {:08x}",
                        src[k],
                        dst[k]
                    );
                }
            }
        }
    }
}
