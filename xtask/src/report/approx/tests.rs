//! The approximate evaluations: exact choices equal `Lighting::eval` bit for bit, and
//! each approximation stays within its documented bound.

use super::{
    Approximations, Exp2Log2, PowApprox, PowTable, RsqrtApprox, eval_approx, pow_schlick,
    rsqrt_newton, rsqrt_newton3,
};
use illume::light::Light;
use illume::material::{Face, LightModel, Lighting, Material, SpecularModel};
use illume::math::{Mat4, Vec3, Vec4};
use proptest::prelude::*;

fn vec3(r: f32) -> impl Strategy<Value = Vec3> {
    (-r..r, -r..r, -r..r).prop_map(|(x, y, z)| Vec3::new(x, y, z))
}

fn color() -> impl Strategy<Value = Vec4> {
    (-0.5f32..2.0, -0.5f32..2.0, -0.5f32..2.0, -0.5f32..2.0)
        .prop_map(|(r, g, b, a)| Vec4::new(r, g, b, a))
}

/// A float that is sometimes one of glam's edge values.
fn edgy() -> impl Strategy<Value = f32> {
    prop_oneof![
        8 => -10.0f32..10.0,
        1 => Just(0.0f32),
        1 => Just(f32::MIN_POSITIVE),
        1 => Just(f32::MAX),
        1 => Just(f32::INFINITY),
        1 => Just(f32::NAN),
    ]
}

fn light() -> impl Strategy<Value = Light> {
    (
        (color(), color(), color()),
        vec3(10.0),
        any::<bool>(),
        vec3(1.0),
        0.0f32..=128.0,
        prop_oneof![0.0f32..=90.0, Just(180.0f32)],
        (
            0.0f32..2.0,
            prop_oneof![Just(0.0f32), 0.0f32..1.0],
            prop_oneof![Just(0.0f32), 0.0f32..1.0],
        ),
    )
        .prop_map(
            |((a, d, s), p, directional, sd, e, c, (kc, kl, kq))| Light {
                ambient: a,
                diffuse: d,
                specular: s,
                position: p.extend(if directional { 0.0 } else { 1.0 }),
                spot_direction: sd,
                spot_exponent: e,
                spot_cutoff: c,
                constant_attenuation: kc,
                linear_attenuation: kl,
                quadratic_attenuation: kq,
            },
        )
}

fn material() -> impl Strategy<Value = Material> {
    (
        color(),
        color(),
        color(),
        color(),
        prop_oneof![Just(0.0f32), 0.0f32..=128.0],
    )
        .prop_map(|(a, d, s, e, sh)| Material {
            ambient: a,
            diffuse: d,
            specular: s,
            emission: e,
            shininess: sh,
        })
}

fn lighting() -> impl Strategy<Value = Lighting> {
    (
        prop::collection::vec(light(), 1..=4),
        (color(), any::<bool>(), any::<bool>(), any::<bool>()),
        material(),
        material(),
        any::<bool>(),
    )
        .prop_map(|(lights, (a, lv, ts, ss), front, back, reflection)| {
            let model = LightModel {
                ambient: a,
                local_viewer: lv,
                two_side: ts,
                separate_specular: ss,
            };
            let mut l = Lighting::new(model, front, back);
            if reflection {
                l.specular_model = SpecularModel::Reflection;
            }
            for light in &lights {
                l.add_light(light, Mat4::IDENTITY);
            }
            l
        })
}

fn bits(c: Vec4) -> [u32; 4] {
    c.to_array().map(f32::to_bits)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 1024, ..ProptestConfig::default() })]

    /// With exact choices `eval_approx` is `Lighting::eval`, bit for bit, degenerate input included.
    #[test]
    fn exact_is_eval_bit_for_bit(
        lighting in lighting(),
        p in (edgy(), edgy(), edgy()),
        n in (edgy(), edgy(), edgy()),
        back in any::<bool>(),
    ) {
        let (p, n) = (Vec3::new(p.0, p.1, p.2), Vec3::new(n.0, n.1, n.2));
        let face = if back { Face::Back } else { Face::Front };
        let want = lighting.eval(p, n, face);
        let got = eval_approx(&lighting, p, n, face, &Approximations::default());
        prop_assert_eq!(bits(got.primary), bits(want.primary));
        prop_assert_eq!(bits(got.secondary), bits(want.secondary));
    }

    /// Approximate choices never panic and still give colours in [0, 1].
    #[test]
    fn approximations_stay_in_range(
        lighting in lighting(),
        p in vec3(10.0),
        n in vec3(1.5),
        which in 0usize..4,
    ) {
        let pow = [
            PowApprox::Table { size: 64 },
            PowApprox::Schlick,
            PowApprox::Exp2Log2 { degree: 3 },
            PowApprox::Exact,
        ][which];
        let a = Approximations::for_lighting(&lighting, pow, RsqrtApprox::NewtonOnce);
        let c = eval_approx(&lighting, p, n, Face::Front, &a).color();
        prop_assert!(c.cmpge(Vec4::ZERO).all() && c.cmple(Vec4::ONE).all(), "{c:?}");
    }
}

/// Every positive normal float: mantissas swept finely over a few octaves, and every
/// exponent with a few mantissas.
fn positive_floats() -> impl Iterator<Item = f32> {
    let fine = (0..1u32 << 16).map(|k| f32::from_bits(0x3f80_0000 + (k << 8)));
    let fine_odd = (0..1u32 << 16).map(|k| f32::from_bits(0x4000_0000 + (k << 8) + 0x55));
    let octaves = (1..254u32).flat_map(|e| {
        [0u32, 0x12_3456, 0x40_0000, 0x7f_ffff]
            .into_iter()
            .map(move |m| f32::from_bits((e << 23) | m))
    });
    fine.chain(fine_odd).chain(octaves)
}

#[test]
fn rsqrt_newton_relative_error_is_below_1_76e_3() {
    let mut worst = 0.0f64;
    for x in positive_floats() {
        let exact = 1.0 / f64::from(x).sqrt();
        let rel = (f64::from(rsqrt_newton(x)) - exact).abs() / exact;
        worst = worst.max(rel);
        // One Newton step from any estimate lands at or below the true value.
        assert!(
            f64::from(rsqrt_newton(x)) <= exact * (1.0 + 1e-6),
            "x = {x}"
        );
    }
    assert!(worst < 1.76e-3, "worst relative error {worst}");
    // ... and the bound is nearly attained: the estimate is not accidentally exact.
    assert!(worst > 1.7e-3, "worst relative error {worst}");
}

#[test]
fn newton_normalisation_is_within_its_bound_and_exact_rules_for_degenerate_vectors() {
    let a = Approximations::new(PowApprox::Exact, RsqrtApprox::NewtonOnce, &[]);
    for v in [
        Vec3::new(1.0, 2.0, 3.0),
        Vec3::new(1e-20, 0.0, 0.0),
        Vec3::new(3e30, 1e30, 0.0),
        Vec3::new(0.3, -0.4, 0.5),
    ] {
        let len = a.normalize_or_zero(v).length();
        assert!((1.0 - 1.8e-3..=1.0 + 1e-6).contains(&len), "{v}: {len}");
    }
    // Zero, denormal-length and non-finite vectors follow illume_math's exact rules.
    assert_eq!(a.normalize_or_zero(Vec3::ZERO), Vec3::ZERO);
    assert_eq!(
        a.normalize_or_zero(Vec3::new(f32::INFINITY, 0.0, 0.0)),
        Vec3::ZERO
    );
    assert_eq!(a.normalize_or_zero(Vec3::new(1e-30, 0.0, 0.0)), Vec3::X);
}

/// `max |approx(x) - x^s|` over a fine grid of [0, 1], in f64.
fn max_abs_error(s: f32, f: impl Fn(f32) -> f32) -> f64 {
    (0..=20_000)
        .map(|k| k as f32 / 20_000.0)
        .map(|x| (f64::from(f(x)) - f64::from(x).powf(f64::from(s))).abs())
        .fold(0.0, f64::max)
}

#[test]
fn table_error_is_within_the_interpolation_bound() {
    for size in [16u32, 64, 256, 1024] {
        let h = 1.0 / f64::from(size - 1);
        for s in [0.5f32, 1.0, 1.5, 2.0, 5.0, 20.0, 50.0, 128.0] {
            let table = PowTable::new(s, size);
            let err = max_abs_error(s, |x| table.eval(x));
            let sd = f64::from(s);
            let bound = if sd >= 2.0 {
                h * h * sd * (sd - 1.0) / 8.0
            } else {
                h.powf(sd)
            } + 1e-6;
            assert!(err <= bound, "size {size}, s {s}: {err} > {bound}");
        }
    }
    // The classic 256-entry table at shininess 128 is visibly wrong: several 8-bit levels.
    let err = max_abs_error(128.0, |x| PowTable::new(128.0, 256).eval(x));
    assert!(err * 255.0 > 2.0, "{}", err * 255.0);
    // Outside [0, 1]: v[0] below, powf above.
    let t = PowTable::new(3.0, 16);
    assert_eq!(t.eval(-1.0), 0.0);
    assert_eq!(t.eval(f32::NAN), 0.0);
    assert_eq!(t.eval(2.0), 8.0);
    assert_eq!(t.eval(1.0), 1.0);
}

#[test]
fn schlick_is_exact_at_the_ends_above_pow_and_within_0_204() {
    let mut worst = 0.0f64;
    for s in [1.0f32, 2.0, 3.0, 5.0, 10.0, 20.0, 50.0, 100.0, 128.0] {
        assert_eq!(pow_schlick(0.0, s), 0.0);
        assert_eq!(pow_schlick(1.0, s), 1.0);
        for k in 0..=20_000 {
            let x = k as f32 / 20_000.0;
            let approx = f64::from(pow_schlick(x, s));
            let exact = f64::from(x).powf(f64::from(s));
            assert!(approx >= exact - 1e-6, "x {x}, s {s}");
            worst = worst.max(approx - exact);
        }
    }
    assert!(worst < 0.204, "{worst}");
    // The limit 1/(1+t) - e^-t peaks at about 0.2036: the bound is tight (0.2016 at s = 128).
    assert!(worst > 0.2, "{worst}");
    let e = max_abs_error(1.0, |x| pow_schlick(x, 1.0));
    assert!(e < 1e-6, "s = 1 is exact: {e}");
}

#[test]
fn exp2_log2_error_is_within_the_chebyshev_bound() {
    let ln2 = std::f64::consts::LN_2;
    let mut previous = f64::INFINITY;
    for degree in 1u32..=6 {
        let p = Exp2Log2::new(degree);
        let d = f64::from(degree);
        let fact: f64 = (1..=degree + 1).map(f64::from).product();
        let e_log = 2.0 / (ln2 * (d + 1.0) * 4f64.powf(d + 1.0));
        let e_exp = 4.0 * ln2.powf(d + 1.0) / (fact * 4f64.powf(d + 1.0));
        // The pieces, against their own bounds (plus f32 rounding).
        for k in 0..4096 {
            let m = 1.0 + k as f32 / 4096.0;
            let err = (f64::from(p.log2(m)) - f64::from(m).log2()).abs();
            assert!(err <= e_log + 1e-6, "log2, degree {degree}, m {m}: {err}");
            let f = k as f32 / 4096.0;
            let err = (f64::from(p.exp2(f)) - f64::from(f).exp2()).abs();
            assert!(err <= e_exp + 1e-6, "exp2, degree {degree}, f {f}: {err}");
        }
        // The whole pow, relative.
        let mut worst = 0.0f64;
        for s in [1.0f32, 8.0, 50.0, 128.0] {
            let bound =
                2f64.powf(f64::from(s) * (e_log + 1e-6)) * (1.0 + e_exp + 1e-6) - 1.0 + 1e-5;
            for k in 1..=4000 {
                let x = k as f32 / 4000.0;
                let exact = f64::from(x).powf(f64::from(s));
                if exact < 1e-30 {
                    continue;
                }
                let rel = (f64::from(p.pow(x, s)) / exact - 1.0).abs();
                assert!(
                    rel <= bound,
                    "degree {degree}, s {s}, x {x}: {rel} > {bound}"
                );
                if s == 50.0 {
                    worst = worst.max(rel);
                }
            }
        }
        assert!(
            worst < previous,
            "degree {degree} is no better than {}",
            degree - 1
        );
        previous = worst;
    }
    // Degenerate bases.
    let p = Exp2Log2::new(4);
    assert_eq!(p.pow(0.0, 3.0), 0.0);
    assert_eq!(p.log2(0.0), f32::NEG_INFINITY);
    assert!(p.log2(-1.0).is_nan());
    assert_eq!(p.exp2(-200.0), 0.0);
    assert_eq!(p.exp2(200.0), f32::INFINITY);
    // Denormal bases are scaled into range first.
    let tiny = f32::from_bits(1000);
    assert!((f64::from(p.log2(tiny)) - f64::from(tiny).log2()).abs() < 1e-2);
}

#[test]
fn the_pow_approximations_reach_the_spot_factor_too() {
    let spot = Light {
        position: Vec4::new(0.0, 0.0, 0.0, 1.0),
        spot_direction: Vec3::NEG_Z,
        spot_cutoff: 60.0,
        spot_exponent: 100.0,
        ..Light::gl_default(0)
    };
    let dark = LightModel {
        ambient: Vec4::ZERO,
        ..LightModel::default()
    };
    let mut lighting = Lighting::new(dark, Material::default(), Material::default());
    lighting.add_light(&spot, Mat4::IDENTITY);
    // A point off the axis: t = cos(angle) ~ 0.995, t^100 ~ 0.6.
    let p = Vec3::new(0.1, 0.0, -1.0);
    let exact = eval_approx(
        &lighting,
        p,
        Vec3::Z,
        Face::Front,
        &Approximations::default(),
    );
    let schlick = Approximations::for_lighting(&lighting, PowApprox::Schlick, RsqrtApprox::Exact);
    let approx = eval_approx(&lighting, p, Vec3::Z, Face::Front, &schlick);
    let t = 1.0 / (1.0f32 + 0.01).sqrt();
    let want_ratio = pow_schlick(t, 100.0) / t.powf(100.0);
    let got_ratio = approx.primary.x / exact.primary.x;
    assert!(
        (got_ratio - want_ratio).abs() < 1e-3,
        "{got_ratio} vs {want_ratio}"
    );
}

#[test]
fn a_table_for_an_unlisted_exponent_falls_back_to_powf() {
    let a = Approximations::new(PowApprox::Table { size: 16 }, RsqrtApprox::Exact, &[8.0]);
    assert_eq!(a.pow(0.5, 3.0), 0.5f32.powf(3.0));
    assert_ne!(a.pow(0.55, 8.0), 0.55f32.powf(8.0));
}

#[test]
fn rsqrt_newton3_is_within_4e_7_of_the_reciprocal_square_root_in_every_binade() {
    let mut worst = 0.0f64;
    for e in -126..128 {
        for m in 0..64 {
            let x = 2f32.powi(e) * (1.0 + m as f32 / 64.0);
            if !x.is_finite() {
                continue;
            }
            let want = 1.0 / f64::from(x).sqrt();
            let got = f64::from(rsqrt_newton3(x));
            worst = worst.max(((got - want) / want).abs());
        }
    }
    assert!(worst < 4e-7, "worst relative error {worst}");
}
