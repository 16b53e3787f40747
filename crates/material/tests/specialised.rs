//! The specialised kernel gives exactly `Lighting::eval`'s bits on random scenes.

use illume_light::Light;
use illume_material::{Face, LightModel, Lighting, Material, Specialised, SpecularModel};
use illume_math::{Mat4, Vec3, Vec4};
use proptest::prelude::*;

fn color() -> impl Strategy<Value = Vec4> {
    prop_oneof![
        Just(Vec4::new(0.0, 0.0, 0.0, 1.0)),
        (0.0f32..1.2, 0.0f32..1.2, 0.0f32..1.2, 0.0f32..1.0)
            .prop_map(|(r, g, b, a)| Vec4::new(r, g, b, a)),
    ]
}

fn light() -> impl Strategy<Value = Light> {
    (
        (color(), color(), color()),
        (-4.0f32..4.0, -4.0f32..4.0, -4.0f32..4.0, prop::bool::ANY),
        (prop_oneof![Just(180.0f32), 0.0f32..=90.0], 0.0f32..20.0),
        (
            prop_oneof![Just(1.0f32), 0.1f32..2.0],
            prop_oneof![Just(0.0f32), 0.0f32..0.5],
            prop_oneof![Just(0.0f32), 0.0f32..0.2],
        ),
    )
        .prop_map(
            |(
                (ambient, diffuse, specular),
                (x, y, z, positional),
                (cutoff, exponent),
                (kc, kl, kq),
            )| Light {
                ambient,
                diffuse,
                specular,
                position: Vec4::new(x, y, z + 0.01, if positional { 1.0 } else { 0.0 }),
                spot_direction: Vec3::new(-x, -y, -z - 1.0),
                spot_exponent: exponent,
                spot_cutoff: cutoff,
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
        prop_oneof![Just(0.0f32), 0.0f32..128.0],
    )
        .prop_map(
            |(ambient, diffuse, specular, emission, shininess)| Material {
                ambient,
                diffuse,
                specular,
                emission,
                shininess,
            },
        )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn specialised_equals_general(
        lights in prop::collection::vec(light(), 0..8),
        front in material(),
        back in material(),
        flags in any::<[bool; 4]>(),
        points in prop::collection::vec((-3.0f32..3.0, -3.0f32..3.0, -6.0f32..0.5, -1.0f32..1.0, -1.0f32..1.0, -1.0f32..1.0), 1..16),
    ) {
        let model = LightModel {
            ambient: Vec4::new(0.2, 0.1, 0.3, 1.0),
            local_viewer: flags[0],
            two_side: flags[1],
            separate_specular: flags[2],
        };
        let mut lighting = Lighting::new(model, front, back);
        if flags[3] {
            lighting = lighting.with_specular_model(SpecularModel::Reflection);
        }
        let view = Mat4::from_rotation_y(0.4) * Mat4::from_translation(Vec3::new(0.5, -1.0, -4.0));
        for l in &lights {
            lighting.add_light(l, view);
        }
        let fast = Specialised::new(&lighting);
        for &(x, y, z, nx, ny, nz) in &points {
            let (p, n) = (Vec3::new(x, y, z), Vec3::new(nx, ny, nz));
            for face in [Face::Front, Face::Back] {
                let (a, b) = (lighting.eval(p, n, face), fast.eval(p, n, face));
                prop_assert!(
                    a.primary.to_array().map(f32::to_bits) == b.primary.to_array().map(f32::to_bits)
                        && a.secondary.to_array().map(f32::to_bits) == b.secondary.to_array().map(f32::to_bits),
                    "{a:?} != {b:?} at {p} {n} {face:?}"
                );
            }
        }
    }
}

#[test]
fn point_at_a_positional_light_follows_the_general_rules() {
    let mut lighting = Lighting::new(
        LightModel::default(),
        Material::default(),
        Material::default(),
    );
    let mut l = Light::gl_default(1);
    l.position = Vec4::new(0.0, 0.0, -2.0, 1.0);
    l.linear_attenuation = 0.5;
    lighting.add_light(&l, Mat4::IDENTITY);
    let fast = Specialised::new(&lighting);
    let p = Vec3::new(0.0, 0.0, -2.0);
    assert_eq!(
        fast.eval(p, Vec3::Z, Face::Front),
        lighting.eval(p, Vec3::Z, Face::Front)
    );
}
