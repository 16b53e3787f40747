//! Property tests of the whole equation: output range, the diffuse term, and
//! f32/f64 agreement away from the documented hard cases.

use illume_light::Light;
use illume_material::{Face, LightModel, Lighting, Material, SpecularModel};
use illume_math::{DVec3, Mat4, Quat, Vec3, Vec4};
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

fn vec3(r: f32) -> impl Strategy<Value = Vec3> {
    (-r..r, -r..r, -r..r).prop_map(|(x, y, z)| Vec3::new(x, y, z))
}

/// Colours as GL takes them: unclamped, here -0.5..2 (alpha too).
fn color() -> impl Strategy<Value = Vec4> {
    (-0.5f32..2.0, -0.5f32..2.0, -0.5f32..2.0, -0.5f32..2.0)
        .prop_map(|(r, g, b, a)| Vec4::new(r, g, b, a))
}

/// A valid light: positional or directional, spot or not, attenuated or not.
fn light() -> impl Strategy<Value = Light> {
    (
        (color(), color(), color()),
        vec3(10.0),
        any::<bool>(),
        unit(),
        0.0f32..=128.0,
        prop_oneof![0.0f32..=90.0, Just(180.0f32)],
        (
            0.1f32..2.0,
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

fn model() -> impl Strategy<Value = LightModel> {
    (color(), any::<bool>(), any::<bool>(), any::<bool>()).prop_map(|(a, lv, ts, ss)| LightModel {
        ambient: a,
        local_viewer: lv,
        two_side: ts,
        separate_specular: ss,
    })
}

/// A rigid modelview (rotation and translation) to place the lights with.
fn modelview() -> impl Strategy<Value = Mat4> {
    (unit(), -3.2f32..3.2, vec3(5.0)).prop_map(|(axis, angle, t)| {
        Mat4::from_rotation_translation(Quat::from_axis_angle(axis, angle), t)
    })
}

/// A whole lighting setup.
fn lighting() -> impl Strategy<Value = Lighting> {
    (
        prop::collection::vec(light(), 1..=4),
        modelview(),
        model(),
        material(),
        material(),
        any::<bool>(),
    )
        .prop_map(|(lights, mv, model, front, back, reflection)| {
            let mut l = Lighting::new(model, front, back);
            if reflection {
                l.specular_model = SpecularModel::Reflection;
            }
            for light in &lights {
                l.add_light(light, mv);
            }
            l
        })
}

fn face() -> impl Strategy<Value = Face> {
    prop_oneof![Just(Face::Front), Just(Face::Back)]
}

/// A float that is sometimes one of glam's edge values.
fn edgy() -> impl Strategy<Value = f32> {
    prop_oneof![
        8 => -10.0f32..10.0,
        1 => Just(0.0f32),
        1 => Just(f32::MIN_POSITIVE),
        1 => Just(f32::MAX),
        1 => Just(f32::INFINITY),
        1 => Just(f32::NEG_INFINITY),
        1 => Just(f32::NAN),
    ]
}

/// Is this point one of the documented hard cases, where a tiny change of the
/// input makes a large change of the output, so that f32 and f64 may
/// legitimately differ by more than rounding?
fn hard_case(l: &Lighting, p: DVec3, n: DVec3, face: Face) -> bool {
    let (m, flip) = l.material(face);
    let n = if flip { -n } else { n };
    let ve = if l.model.local_viewer {
        // VP_e = -normalize(V) is ill-conditioned at the eye.
        if p.length() < 1e-2 {
            return true;
        }
        -p.normalize()
    } else {
        DVec3::Z
    };
    let s = f64::from(m.shininess);
    for light in l.lights_f64() {
        let sample = light.sample(p);
        let vp = sample.to_light;
        // VP is ill-conditioned next to a positional light.
        if light.is_positional() && sample.distance < 1e-2 {
            return true;
        }
        // The terminator: f_i steps from 0 to 1 at n.VP = 0.
        if n.dot(vp).abs() < 1e-4 {
            return true;
        }
        if light.is_spot() {
            let t = -vp.dot(light.spot_axis());
            // The cone's edge: the spot factor steps at t = cos(cutoff).
            if (t - light.cos_cutoff()).abs() < 1e-4 {
                return true;
            }
            // x^e with e < 1 has an unbounded slope at x = 0.
            if light.spot_exponent() < 1.0 && t.abs() < 1e-2 {
                return true;
            }
        }
        // h = normalize(VP + VP_e) is ill-conditioned when VP ~ -VP_e.
        if (vp + ve).length() < 1e-3 {
            return true;
        }
        let base = match l.specular_model {
            SpecularModel::HalfVector => n.dot((vp + ve).normalize()),
            SpecularModel::Reflection => (2.0 * vp.dot(n) * n - vp).dot(ve),
        };
        // (n.h)^s with s < 1 has an unbounded slope at 0.
        if s > 0.0 && s < 1.0 && base.abs() < 1e-2 {
            return true;
        }
        // Non-unit normals can make base^s overflow f32 (2^128 > f32::MAX):
        // f32 saturates, and opposite-signed saturated terms make NaN -> 0.
        if base > 1.0 && s * base.log2() > 100.0 {
            return true;
        }
    }
    false
}

proptest! {
    #![proptest_config(config(2000))]

    /// Every channel of color() is in [0, 1], for valid setups at any point.
    #[test]
    fn every_output_channel_is_in_0_1(l in lighting(), p in vec3(20.0), n in vec3(2.0), f in face()) {
        for c in [l.eval(p, n, f).color(), l.eval_f64(p.as_dvec3(), n.as_dvec3(), f).color().as_vec4()] {
            for x in c.to_array() {
                prop_assert!((0.0..=1.0).contains(&x), "{c}");
            }
        }
    }

    /// ... and also for edge values (0, MIN_POSITIVE, MAX, inf, NaN) in the point and the normal.
    #[test]
    fn every_output_channel_is_in_0_1_for_edge_values(
        l in lighting(), p in (edgy(), edgy(), edgy()), n in (edgy(), edgy(), edgy()), f in face(),
    ) {
        let (p, n) = (Vec3::new(p.0, p.1, p.2), Vec3::new(n.0, n.1, n.2));
        for c in [l.eval(p, n, f).color(), l.eval_f64(p.as_dvec3(), n.as_dvec3(), f).color().as_vec4()] {
            for x in c.to_array() {
                prop_assert!((0.0..=1.0).contains(&x), "{c}");
            }
        }
    }

    /// With only a diffuse light and material, the colour is `max(n.VP, 0) d_cm d_cli`.
    #[test]
    fn diffuse_term_is_the_clamped_dot_scaled(
        n in unit(), dir in unit(), d_cm in (0.0f32..1.0, 0.0f32..1.0, 0.0f32..1.0),
        d_cli in (0.0f32..1.0, 0.0f32..1.0, 0.0f32..1.0), p in vec3(5.0),
    ) {
        let black = Vec4::new(0.0, 0.0, 0.0, 1.0);
        let d_cm = Vec3::new(d_cm.0, d_cm.1, d_cm.2);
        let d_cli = Vec3::new(d_cli.0, d_cli.1, d_cli.2);
        let m = Material { ambient: black, diffuse: d_cm.extend(1.0), specular: black, emission: black, shininess: 0.0 };
        let model = LightModel { ambient: black, ..LightModel::default() };
        let mut l = Lighting::new(model, m, m);
        let light = Light { position: dir.extend(0.0), diffuse: d_cli.extend(1.0), specular: black, ..Light::gl_default(0) };
        l.add_light(&light, Mat4::IDENTITY);
        let c = l.eval(p, n, Face::Front).color().truncate();
        let expected = d_cm * d_cli * n.dot(dir).max(0.0);
        prop_assert!((c - expected).abs().max_element() < 1e-6, "{c} vs {expected}");
    }

    /// f32 and f64 agree within half an 8-bit level, away from the hard cases
    /// (terminator, cone edge, h ~ 0, next to the light or the eye, tiny
    /// bases of exponents below 1): there a step or an unbounded slope turns
    /// rounding differences into visible ones, by design.
    #[test]
    fn f32_and_f64_agree_within_half_an_8_bit_level(
        l in lighting(), p in vec3(10.0), n in prop_oneof![unit(), vec3(2.0)], f in face(),
    ) {
        prop_assume!(!hard_case(&l, p.as_dvec3(), n.as_dvec3(), f));
        let c = l.eval(p, n, f);
        let c64 = l.eval_f64(p.as_dvec3(), n.as_dvec3(), f);
        for (a, b) in [(c.primary, c64.primary), (c.secondary, c64.secondary), (c.color(), c64.color())] {
            let diff = (a.as_dvec4() - b).abs().max_element();
            prop_assert!(diff <= 0.5 / 255.0, "{a} vs {b}: {diff}");
        }
    }
}
