//! Property tests of attenuation and the spot factor, and f32/f64 agreement.

use illume_light::Light;
use illume_math::{DMat4, Mat4, Vec3};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

/// Failing cases are kept in the crate's committed `proptest-regressions/`.
fn config(cases: u32) -> ProptestConfig {
    ProptestConfig {
        cases,
        failure_persistence: Some(Box::new(FileFailurePersistence::Direct(
            "proptest-regressions/props.txt",
        ))),
        ..ProptestConfig::default()
    }
}

fn unit() -> impl Strategy<Value = Vec3> {
    (-1.0f32..1.0, -1.0f32..1.0, -1.0f32..1.0)
        .prop_map(|(x, y, z)| Vec3::new(x, y, z))
        .prop_filter("not near zero", |v| v.length() > 0.1)
        .prop_map(|v| v.normalize())
}

fn attenuated(kc: f32, kl: f32, kq: f32) -> Light {
    Light {
        position: Vec3::ZERO.extend(1.0),
        constant_attenuation: kc,
        linear_attenuation: kl,
        quadratic_attenuation: kq,
        ..Light::gl_default(0)
    }
}

proptest! {
    #![proptest_config(config(1000))]

    #[test]
    fn attenuation_is_at_most_1_over_kc_and_never_increases(
        kc in 0.0f32..10.0, kl in 0.0f32..10.0, kq in 0.0f32..10.0,
        d1 in 0.0f32..1e3, dd in 0.0f32..1e3,
    ) {
        let e = attenuated(kc, kl, kq).to_eye(Mat4::IDENTITY);
        let (a1, a2) = (e.attenuation(d1), e.attenuation(d1 + dd));
        prop_assert!(a1 <= 1.0 / kc, "{a1} > 1/{kc}");
        prop_assert!(a2 <= a1, "att({}) = {a2} > att({d1}) = {a1}", d1 + dd);
        prop_assert!(a2 >= 0.0);
    }

    #[test]
    fn spot_factor_is_in_0_1_zero_outside_one_on_axis(
        axis in unit(), vp in unit(), cutoff in 0.0f32..=90.0, exponent in 0.0f32..=128.0,
    ) {
        let l = Light { spot_direction: axis * 3.0, spot_cutoff: cutoff, spot_exponent: exponent, ..Light::gl_default(0) };
        let e = l.to_eye(Mat4::IDENTITY);
        let f = e.spot_factor(vp);
        prop_assert!((0.0..=1.0).contains(&f), "{f}");
        let t = -vp.dot(e.spot_axis());
        if t < e.cos_cutoff() {
            prop_assert_eq!(f, 0.0);
        }
        // On the axis the factor is 1, except for a cone of (almost) zero width: there
        // t = normalize(a).normalize(a) can round to 1 ulp under cos(0) = 1 and the step
        // `t >= cos(cutoff)` decides (see `cutoff_zero_is_the_axis_alone`).
        if cutoff > 0.1 {
            let on_axis = e.spot_factor(-e.spot_axis());
            prop_assert!((on_axis - 1.0).abs() < 1e-4, "{on_axis}");
        }
    }

    /// f32 and f64 samples agree, away from the cone's edge (a step: excluded).
    #[test]
    fn f32_and_f64_samples_agree(
        p in (-10.0f32..10.0, -10.0f32..10.0, -10.0f32..10.0),
        light_at in (-10.0f32..10.0, -10.0f32..10.0, -10.0f32..10.0),
        axis in unit(), cutoff in 0.0f32..=90.0, exponent in 0.0f32..=128.0,
        kc in 0.1f32..2.0, kl in 0.0f32..1.0, kq in 0.0f32..1.0,
    ) {
        let p = Vec3::new(p.0, p.1, p.2);
        let light_at = Vec3::new(light_at.0, light_at.1, light_at.2);
        prop_assume!(p.distance(light_at) > 1e-2); // VP is ill-conditioned at the light
        let l = Light {
            spot_direction: axis, spot_cutoff: cutoff, spot_exponent: exponent,
            ..attenuated(kc, kl, kq)
        };
        let l = Light { position: light_at.extend(1.0), ..l };
        let (e, e64) = (l.to_eye(Mat4::IDENTITY), l.to_eye_f64(DMat4::IDENTITY));
        let (s, s64) = (e.sample(p), e64.sample(p.as_dvec3()));
        let t = -s64.to_light.dot(e64.spot_axis());
        prop_assume!((t - e64.cos_cutoff()).abs() > 1e-4);
        prop_assert!((s.to_light.as_dvec3() - s64.to_light).length() < 1e-5);
        prop_assert!((f64::from(s.attenuation) - s64.attenuation).abs() < 1e-5);
        prop_assert!((f64::from(s.spot) - s64.spot).abs() < 1e-3, "{} vs {}", s.spot, s64.spot);
    }
}

/// Hard case: `spot_cutoff = 0` lights only the axis itself, where `t` is 1 up to the
/// rounding of the normalised spot direction; whatever that rounding gives, the factor
/// is exactly 0 or exactly `1^e = 1`, never in between, and 0 off the axis.
#[test]
fn cutoff_zero_is_the_axis_alone() {
    for axis in [
        Vec3::new(0.26485896, 0.93712854, -0.22724392),
        Vec3::Z,
        Vec3::new(1.0, 2.0, 3.0),
    ] {
        let l = Light {
            spot_direction: axis,
            spot_cutoff: 0.0,
            spot_exponent: 0.0,
            ..Light::gl_default(0)
        };
        let e = l.to_eye(Mat4::IDENTITY);
        let on_axis = e.spot_factor(-e.spot_axis());
        assert!(on_axis == 0.0 || on_axis == 1.0, "{on_axis}");
        let off = (-e.spot_axis() + Vec3::splat(1e-3)).normalize();
        assert_eq!(e.spot_factor(off), 0.0);
    }
}
