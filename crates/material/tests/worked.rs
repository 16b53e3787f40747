//! Worked examples with known answers, the defaults and the range checks.

use illume_light::Light;
use illume_material::{
    ColorMaterial, Face, LightModel, Lighting, LitColor, Material, MaterialError, SpecularModel,
};
use illume_math::{DVec3, Mat4, Vec3, Vec4};

const BLACK: Vec4 = Vec4::new(0.0, 0.0, 0.0, 1.0);

/// A material with every colour black (alpha 1).
fn black_material() -> Material {
    Material {
        ambient: BLACK,
        diffuse: BLACK,
        specular: BLACK,
        emission: BLACK,
        shininess: 0.0,
    }
}

/// A white light of one kind only.
fn light(position: Vec4, ambient: f32, diffuse: f32, specular: f32) -> Light {
    let c = |v| Vec4::new(v, v, v, 1.0);
    Light {
        position,
        ambient: c(ambient),
        diffuse: c(diffuse),
        specular: c(specular),
        ..Light::gl_default(0)
    }
}

fn lighting(material: Material, lights: &[Light]) -> Lighting {
    let model = LightModel {
        ambient: BLACK,
        ..LightModel::default()
    };
    let mut l = Lighting::new(model, material, material);
    for light in lights {
        l.add_light(light, Mat4::IDENTITY);
    }
    l
}

fn assert_close(actual: Vec4, expected: Vec4, what: &str) {
    assert!(
        (actual - expected).abs().max_element() < 1e-6,
        "{what}: {actual} vs {expected}"
    );
}

/// Both evaluations must give the answer.
fn eval_both(l: &Lighting, p: Vec3, n: Vec3, face: Face) -> LitColor {
    let c = l.eval(p, n, face);
    let c64 = l.eval_f64(p.as_dvec3(), n.as_dvec3(), face);
    assert!(
        (c.color().as_dvec4() - c64.color()).abs().max_element() < 1e-6,
        "{c:?} vs {c64:?}"
    );
    c
}

#[test]
fn model_ambient_times_material_ambient() {
    // The seed: ambient (0.2, 0.2, 0.2) x material (0, 0, 1) = (0, 0, 0.2).
    let material = Material {
        ambient: Vec4::new(0.0, 0.0, 1.0, 1.0),
        ..black_material()
    };
    let l = Lighting::new(LightModel::default(), material, material);
    let c = eval_both(&l, Vec3::ZERO, Vec3::Z, Face::Front).color();
    assert_eq!(c, Vec4::new(0.0, 0.0, 0.2, 1.0));
}

#[test]
fn diffuse_at_45_degrees() {
    let d = Vec4::new(0.5, 0.6, 0.7, 1.0);
    let material = Material {
        diffuse: d,
        ..black_material()
    };
    let l = lighting(
        material,
        &[light(Vec4::new(1.0, 0.0, 1.0, 0.0), 0.0, 1.0, 0.0)],
    );
    let c = eval_both(&l, Vec3::ZERO, Vec3::Z, Face::Front).color();
    let cos45 = std::f32::consts::FRAC_1_SQRT_2;
    assert_close(c, (d.truncate() * cos45).extend(1.0), "cos 45 x diffuse");
}

#[test]
fn specular_with_known_n_dot_h() {
    // Light 60 degrees from n in the xz plane, viewer along +z: h is 30 degrees
    // from n, (n.h)^10 = (sqrt(3)/2)^10 = (3/4)^5 = 243/1024.
    let s = Vec4::new(1.0, 0.5, 0.25, 1.0);
    let material = Material {
        specular: s,
        shininess: 10.0,
        ..black_material()
    };
    let pos = Vec4::new(60f32.to_radians().sin(), 0.0, 60f32.to_radians().cos(), 0.0);
    let l = lighting(material, &[light(pos, 0.0, 0.0, 1.0)]);
    let c = eval_both(&l, Vec3::ZERO, Vec3::Z, Face::Front).color();
    assert_close(c, (s.truncate() * (243.0 / 1024.0)).extend(1.0), "(n.h)^10");
    // The seed's reflection term: r is 60 degrees on the other side, r.v = cos 60 = 1/2.
    let r = l.with_specular_model(SpecularModel::Reflection);
    let c = eval_both(&r, Vec3::ZERO, Vec3::Z, Face::Front).color();
    assert_close(c, (s.truncate() / 1024.0).extend(1.0), "(r.v)^10");
}

#[test]
fn local_viewer_changes_the_half_vector() {
    let material = Material {
        specular: Vec4::ONE,
        shininess: 8.0,
        ..black_material()
    };
    // Point at (1, 0, -1): local VP_e = (-1, 0, 1)/sqrt2; light in that direction, so h = VP_e.
    let pos = Vec4::new(-1.0, 0.0, 1.0, 0.0);
    let p = Vec3::new(1.0, 0.0, -1.0);
    let mut l = lighting(material, &[light(pos, 0.0, 0.0, 1.0)]);
    l.model.local_viewer = true;
    let local = eval_both(&l, p, Vec3::Z, Face::Front).color().x;
    assert!(
        (local - 0.5f32.powi(4)).abs() < 1e-6,
        "cos45^8 = 1/16: {local}"
    );
    l.model.local_viewer = false; // h halfway between 45 degrees and +z: 22.5 degrees
    let infinite = eval_both(&l, p, Vec3::Z, Face::Front).color().x;
    assert!(
        (infinite - 22.5f32.to_radians().cos().powi(8)).abs() < 1e-6,
        "{infinite}"
    );
}

#[test]
fn attenuation_trio_through_the_equation() {
    // Light ambient 1 x material ambient 0.8, attenuated at distance 2.
    let material = Material {
        ambient: Vec4::new(0.8, 0.8, 0.8, 1.0),
        ..black_material()
    };
    let at = |kc, kl, kq| {
        let l = Light {
            constant_attenuation: kc,
            linear_attenuation: kl,
            quadratic_attenuation: kq,
            ..light(Vec4::new(0.0, 0.0, 2.0, 1.0), 1.0, 0.0, 0.0)
        };
        eval_both(&lighting(material, &[l]), Vec3::ZERO, Vec3::Z, Face::Front)
            .color()
            .x
    };
    assert!((at(2.0, 0.0, 0.0) - 0.4).abs() < 1e-6); // 0.8 / 2
    assert!((at(1.0, 1.5, 0.0) - 0.2).abs() < 1e-6); // 0.8 / (1 + 3)
    assert!((at(1.0, 0.0, 0.75) - 0.2).abs() < 1e-6); // 0.8 / (1 + 3)
    assert!((at(1.0, 1.0, 1.0) - 0.8 / 7.0).abs() < 1e-6);
}

#[test]
fn spot_masks_ambient_too() {
    let material = Material {
        ambient: Vec4::ONE,
        ..black_material()
    };
    let spot = Light {
        spot_cutoff: 10.0,
        ..light(Vec4::new(0.0, 0.0, 5.0, 1.0), 0.5, 0.0, 0.0)
    };
    let l = lighting(material, &[spot]);
    assert_close(
        eval_both(&l, Vec3::ZERO, Vec3::Z, Face::Front).color(),
        Vec4::new(0.5, 0.5, 0.5, 1.0),
        "in",
    );
    let outside = eval_both(&l, Vec3::new(5.0, 0.0, 0.0), Vec3::Z, Face::Front).color();
    assert_eq!(outside, BLACK);
}

#[test]
fn emission_and_several_lights_add_up_then_clamp() {
    let material = Material {
        emission: Vec4::new(0.1, 0.0, 0.0, 1.0),
        diffuse: Vec4::new(0.5, 0.5, 0.5, 0.25),
        ..black_material()
    };
    let a = light(Vec4::new(0.0, 0.0, 1.0, 0.0), 0.0, 1.0, 0.0);
    let l = lighting(material, &[a, a]);
    // 0.1 + 0.5 + 0.5 = 1.1 -> 1 in red; 1.0 in green and blue; alpha = diffuse alpha.
    assert_close(
        eval_both(&l, Vec3::ZERO, Vec3::Z, Face::Front).color(),
        Vec4::new(1.0, 1.0, 1.0, 0.25),
        "sum",
    );
    let l = lighting(
        material,
        &[light(Vec4::new(0.0, 0.0, 1.0, 0.0), 0.0, 0.5, 0.0)],
    );
    assert_close(
        eval_both(&l, Vec3::ZERO, Vec3::Z, Face::Front).color(),
        Vec4::new(0.35, 0.25, 0.25, 0.25),
        "one",
    );
}

#[test]
fn separate_specular_goes_to_the_secondary_colour() {
    let material = Material {
        diffuse: Vec4::new(0.7, 0.0, 0.0, 1.0),
        specular: Vec4::new(0.0, 0.6, 0.0, 1.0),
        shininess: 1.0,
        ..black_material()
    };
    let mut l = lighting(
        material,
        &[light(Vec4::new(0.0, 0.0, 1.0, 0.0), 0.0, 1.0, 1.0)],
    );
    let joint = eval_both(&l, Vec3::ZERO, Vec3::Z, Face::Front);
    assert_close(joint.primary, Vec4::new(0.7, 0.6, 0.0, 1.0), "primary");
    assert_eq!(joint.secondary, Vec4::ZERO);
    l.model.separate_specular = true;
    let split = eval_both(&l, Vec3::ZERO, Vec3::Z, Face::Front);
    assert_close(split.primary, Vec4::new(0.7, 0.0, 0.0, 1.0), "primary");
    assert_close(split.secondary, Vec4::new(0.0, 0.6, 0.0, 0.0), "secondary");
    assert_close(split.color(), joint.color(), "same sum");
    // Each is clamped separately before the sum.
    l.front.diffuse = Vec4::new(2.0, 0.0, 0.0, 1.0);
    l.front.specular = Vec4::new(0.5, 0.0, 0.0, 1.0);
    let c = eval_both(&l, Vec3::ZERO, Vec3::Z, Face::Front);
    assert_eq!(c.primary.x, 1.0);
    assert_eq!(c.secondary.x, 0.5);
    assert_eq!(c.color().x, 1.0);
}

#[test]
fn two_sided_lighting_uses_the_back_material_and_minus_n() {
    let front = Material {
        diffuse: Vec4::new(1.0, 0.0, 0.0, 1.0),
        ..black_material()
    };
    let back = Material {
        diffuse: Vec4::new(0.0, 1.0, 0.0, 0.5),
        ..black_material()
    };
    let mut l = Lighting::new(
        LightModel {
            ambient: BLACK,
            ..LightModel::default()
        },
        front,
        back,
    );
    l.add_light(
        &light(Vec4::new(0.0, 0.0, 1.0, 0.0), 0.0, 1.0, 0.0),
        Mat4::IDENTITY,
    );
    // The normal points away from the light: the back side faces it.
    let n = -Vec3::Z;
    assert_eq!(
        eval_both(&l, Vec3::ZERO, n, Face::Back).color(),
        BLACK,
        "two_side off: front material, n as given"
    );
    assert_eq!(
        eval_both(&l, Vec3::ZERO, -n, Face::Back).color(),
        Vec4::new(1.0, 0.0, 0.0, 1.0)
    );
    l.model.two_side = true;
    assert_eq!(
        eval_both(&l, Vec3::ZERO, n, Face::Back).color(),
        Vec4::new(0.0, 1.0, 0.0, 0.5)
    );
    assert_eq!(eval_both(&l, Vec3::ZERO, n, Face::Front).color(), BLACK);
    assert_eq!(l.material(Face::Back), (&back, true));
}

#[test]
fn eval_f64_takes_f64_input() {
    let l = lighting(Material::default(), &[Light::gl_default(0)]);
    let c = l
        .eval_f64(DVec3::new(0.0, 0.0, -1.0), DVec3::Z, Face::Front)
        .color();
    assert!(
        (c - illume_math::DVec4::new(0.8, 0.8, 0.8, 1.0))
            .abs()
            .max_element()
            < 1e-7
    );
}

#[test]
fn defaults() {
    let m = Material::default();
    assert_eq!(m.ambient, Vec4::new(0.2, 0.2, 0.2, 1.0));
    assert_eq!(m.diffuse, Vec4::new(0.8, 0.8, 0.8, 1.0));
    assert_eq!(m.specular, BLACK);
    assert_eq!(m.emission, BLACK);
    assert_eq!(m.shininess, 0.0);
    assert_eq!(m.validate(), Ok(()));
    let lm = LightModel::default();
    assert_eq!(lm.ambient, Vec4::new(0.2, 0.2, 0.2, 1.0));
    assert!(!lm.local_viewer && !lm.two_side && !lm.separate_specular);
    assert_eq!(ColorMaterial::default(), ColorMaterial::AmbientAndDiffuse);
    assert_eq!(SpecularModel::default(), SpecularModel::HalfVector);
    assert_eq!(Face::default(), Face::Front);
    let l = Lighting::new(lm, m, m);
    assert_eq!(l.specular_model, SpecularModel::HalfVector);
    assert!(l.lights().is_empty() && l.lights_f64().is_empty());
    // GL's default state lit by LIGHT0 facing it: 0.2*0.2 + 0.8 = 0.84.
    let mut l = l;
    l.add_eye_light(Light::gl_default(0).to_eye(Mat4::IDENTITY));
    assert_eq!(l.lights().len(), 1);
    assert_close(
        eval_both(&l, Vec3::ZERO, Vec3::Z, Face::Front).color(),
        Vec4::new(0.84, 0.84, 0.84, 1.0),
        "default",
    );
}

#[test]
fn shininess_range() {
    let with = |s| {
        Material {
            shininess: s,
            ..Material::default()
        }
        .validate()
    };
    for ok in [0.0, -0.0, 1.0, 127.9, 128.0] {
        assert_eq!(with(ok), Ok(()), "{ok}");
    }
    for bad in [
        -1e-6,
        -1.0,
        128.001,
        1000.0,
        f32::INFINITY,
        f32::NEG_INFINITY,
    ] {
        assert_eq!(with(bad), Err(MaterialError::Shininess(bad)));
    }
    assert!(matches!(with(f32::NAN), Err(MaterialError::Shininess(v)) if v.is_nan()));
    assert_eq!(
        MaterialError::Shininess(130.0).to_string(),
        "shininess 130 is outside 0..=128"
    );
    let boxed: Box<dyn std::error::Error> = Box::new(MaterialError::Shininess(-1.0));
    assert_eq!(boxed.to_string(), "shininess -1 is outside 0..=128");
}

#[test]
fn color_material_modes() {
    let c = Vec4::new(0.1, 0.2, 0.3, 0.4);
    let m = Material {
        shininess: 7.0,
        ..Material::default()
    };
    let d = Material::default();
    let apply = |mode| m.with_color(mode, c);
    assert_eq!(apply(ColorMaterial::Ambient), Material { ambient: c, ..m });
    assert_eq!(apply(ColorMaterial::Diffuse), Material { diffuse: c, ..m });
    assert_eq!(
        apply(ColorMaterial::Specular),
        Material { specular: c, ..m }
    );
    assert_eq!(
        apply(ColorMaterial::Emission),
        Material { emission: c, ..m }
    );
    assert_eq!(
        apply(ColorMaterial::AmbientAndDiffuse),
        Material {
            ambient: c,
            diffuse: c,
            ..m
        }
    );
    assert_eq!(apply(ColorMaterial::Emission).diffuse, d.diffuse);
}
