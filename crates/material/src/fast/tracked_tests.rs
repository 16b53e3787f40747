//! The tracked colour (`GL_COLOR_MATERIAL`) in the specialised kernels: the scalar one
//! bit for bit [`Lighting::eval_tracked`], the lane kernel within a quarter of an 8-bit
//! level of it, in every mode, on both faces, with and without two-sided lighting.

use illume_light::Light;
use illume_math::{Mat4, Vec3, Vec4};
use illume_testkit::Rng;

use crate::{
    ColorMaterial, Face, LANES, LightModel, Lighting, Material, Specialised, SpecularModel,
    Tracking,
};

fn color(rng: &mut Rng) -> Vec4 {
    Vec4::new(
        rng.unit_f32(),
        rng.unit_f32(),
        rng.unit_f32(),
        rng.unit_f32(),
    )
}

/// A random lighting: one to three lights of every kind, random materials and model.
fn lighting(rng: &mut Rng, case: usize) -> Lighting {
    let model = LightModel {
        ambient: color(rng),
        local_viewer: case % 2 == 1,
        two_side: case.is_multiple_of(3),
        separate_specular: case.is_multiple_of(5),
    };
    let mat = |rng: &mut Rng| Material {
        ambient: color(rng),
        diffuse: color(rng),
        // Black now and then: the tracked specular colour may still light.
        specular: if rng.unit_f32() < 0.3 {
            Vec4::new(0.0, 0.0, 0.0, 1.0)
        } else {
            color(rng)
        },
        emission: color(rng) * 0.3,
        shininess: rng.range_f32(0.0, 128.0),
    };
    let (front, back) = (mat(rng), mat(rng));
    let mut lighting = Lighting::new(model, front, back);
    if case.is_multiple_of(7) {
        lighting.specular_model = SpecularModel::Reflection;
    }
    for _ in 0..1 + case % 3 {
        let positional = rng.unit_f32() < 0.6;
        let (x, y, z) = (
            rng.range_f32(-4.0, 4.0),
            rng.range_f32(-4.0, 4.0),
            rng.range_f32(-4.0, 4.0),
        );
        let att = rng.unit_f32() < 0.3;
        let light = Light {
            ambient: color(rng) * 0.3,
            diffuse: color(rng),
            specular: color(rng),
            position: Vec4::new(x, y, z + 0.01, if positional { 1.0 } else { 0.0 }),
            spot_direction: Vec3::new(-x, -y, -z - 1.0),
            spot_exponent: rng.range_f32(0.0, 40.0),
            spot_cutoff: if rng.unit_f32() < 0.5 {
                rng.range_f32(10.0, 90.0)
            } else {
                180.0
            },
            linear_attenuation: if att { rng.range_f32(0.0, 0.5) } else { 0.0 },
            ..Light::gl_default(0)
        };
        lighting.add_light(&light, Mat4::IDENTITY);
    }
    lighting
}

#[test]
fn tracked_kernels_agree_with_the_general_one() {
    let mut rng = Rng::new(0x1f83_d9ab);
    let mut worst = 0.0f32;
    let mut fast = Specialised::new(&lighting(&mut rng, 1));
    for case in 0..2000 {
        let lighting = lighting(&mut rng, case);
        let tracking = Tracking {
            mode: ColorMaterial::ALL[case % 5],
            front: case % 4 != 1,
            back: case % 4 != 2,
        };
        // Replanned in one plan's memory, as the shade path does.
        fast.replan_tracked(&lighting, Some(tracking));
        let mut p = [[0.0; LANES]; 3];
        let mut n = [[0.0; LANES]; 3];
        let mut c = [[0.0; LANES]; 4];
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
            let ck = color(&mut rng);
            for i in 0..3 {
                p[i][k] = pk[i];
                n[i][k] = nk[i];
            }
            for i in 0..4 {
                c[i][k] = ck[i];
            }
        }
        for face in [Face::Front, Face::Back] {
            let got = fast.eval_lanes_tracked(&p, &n, &c, face);
            for k in 0..LANES {
                let pk = Vec3::new(p[0][k], p[1][k], p[2][k]);
                let nk = Vec3::new(n[0][k], n[1][k], n[2][k]);
                let ck = Vec4::new(c[0][k], c[1][k], c[2][k], c[3][k]);
                let want = lighting.eval_tracked(pk, nk, face, tracking, ck);
                let scalar = fast.eval_tracked(pk, nk, ck, face);
                let bits =
                    |l: crate::LitColor| (l.primary + l.secondary).to_array().map(f32::to_bits);
                assert_eq!(
                    bits(scalar),
                    bits(want),
                    "case {case} {face:?} {tracking:?}"
                );
                let want = want.color();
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
fn a_tracked_plan_without_colours_is_the_untracked_plan() {
    let mut rng = Rng::new(0x5be0_cd19);
    for case in 0..300 {
        let lighting = lighting(&mut rng, case);
        let tracking = Tracking {
            mode: ColorMaterial::ALL[case % 5],
            front: true,
            back: true,
        };
        let (plain, tracked) = (
            Specialised::new(&lighting),
            Specialised::new_tracked(&lighting, Some(tracking)),
        );
        assert_eq!(tracked.tracking(), Some(tracking));
        let p = Vec3::new(0.3, -0.2, -3.0);
        let n = Vec3::new(rng.range_f32(-1.0, 1.0), 0.5, 0.7).normalize();
        for face in [Face::Front, Face::Back] {
            let (a, b) = (plain.eval(p, n, face), tracked.eval(p, n, face));
            assert_eq!(a.color().to_array(), b.color().to_array(), "case {case}");
        }
    }
}
