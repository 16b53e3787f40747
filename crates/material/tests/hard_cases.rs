//! The hard cases of GL-REFERENCE.md section 7: each test says what illume does.

use illume_light::Light;
use illume_material::{Face, LightModel, Lighting, LitColor, Material};
use illume_math::{Mat4, Vec3, Vec4, normalize_or_zero};

const BLACK: Vec4 = Vec4::new(0.0, 0.0, 0.0, 1.0);

/// Emission 0.1 red, ambient 0.5 green, diffuse 0.5 blue, specular 0.5 white (alpha 1).
fn material(shininess: f32) -> Material {
    Material {
        emission: Vec4::new(0.1, 0.0, 0.0, 1.0),
        ambient: Vec4::new(0.0, 0.5, 0.0, 1.0),
        diffuse: Vec4::new(0.0, 0.0, 0.5, 1.0),
        specular: Vec4::new(0.5, 0.5, 0.5, 1.0),
        shininess,
    }
}

/// A white light (ambient 0.2, diffuse 1, specular 1).
fn white(position: Vec4) -> Light {
    Light {
        position,
        ambient: Vec4::new(0.2, 0.2, 0.2, 1.0),
        ..Light::gl_default(0)
    }
}

fn lit(m: Material, lights: &[Light]) -> Lighting {
    let mut l = Lighting::new(
        LightModel {
            ambient: BLACK,
            ..LightModel::default()
        },
        m,
        m,
    );
    for light in lights {
        l.add_light(light, Mat4::IDENTITY);
    }
    l
}

/// Evaluates in f32 and f64, checks both agree and every channel is in [0, 1].
fn eval(l: &Lighting, p: Vec3, n: Vec3) -> LitColor {
    let c = l.eval(p, n, Face::Front);
    let c64 = l.eval_f64(p.as_dvec3(), n.as_dvec3(), Face::Front);
    for x in c.color().to_array() {
        assert!((0.0..=1.0).contains(&x), "{c:?}");
    }
    assert!(
        (c.color().as_dvec4() - c64.color()).abs().max_element() < 1e-5,
        "{c:?} vs {c64:?}"
    );
    c
}

/// Emission + attenuated ambient of one white light: what is left without diffuse and specular.
const UNLIT: Vec4 = Vec4::new(0.1, 0.1, 0.0, 1.0);

/// l = -v: the light exactly opposite the viewer gives h = 0. illume (like
/// Mesa, D5) takes the specular term as 0 for shininess > 0; with shininess 0
/// it is `0^0 = 1`, the full specular colour.
#[test]
fn light_opposite_the_viewer_h_is_zero() {
    let behind = white(Vec4::new(0.0, 0.0, -1.0, 0.0)); // VP = -z = -VP_e
    let n = -Vec3::Z; // facing the light: n.VP = 1, so f = 1
    let c = eval(&lit(material(10.0), &[behind]), Vec3::ZERO, n).color();
    assert_eq!(c, Vec4::new(0.1, 0.1, 0.5, 1.0), "no highlight");
    let c = eval(&lit(material(0.0), &[behind]), Vec3::ZERO, n).color();
    assert_eq!(c, Vec4::new(0.6, 0.6, 1.0, 1.0), "0^0 = 1");
}

/// Grazing light: n.VP within 1e-6 of 0. The highlight switches on with
/// `n.VP > 0` (strict): a hard step at the terminator, not smoothed. The
/// diffuse term is continuous (about 1e-7 either way).
#[test]
fn grazing_light_switches_the_highlight_at_the_terminator() {
    for (dz, lit_side) in [(1e-7f32, true), (0.0, false), (-1e-7, false)] {
        let light = white(Vec4::new(1.0, 0.0, dz, 0.0));
        let c = eval(&lit(material(0.0), &[light]), Vec3::ZERO, Vec3::Z).color();
        if lit_side {
            // Shininess 0: specular factor 1 as soon as n.VP > 0.
            assert!(
                (c - Vec4::new(0.6, 0.6, 0.5, 1.0)).abs().max_element() < 1e-6,
                "{c}"
            );
        } else {
            assert_eq!(c, UNLIT, "dz = {dz}");
        }
        // With shininess 128 the jump is (n.h)^128 = cos(45)^128 ~ 5e-20: invisible.
        let c = eval(&lit(material(128.0), &[light]), Vec3::ZERO, Vec3::Z).color();
        assert!((c - UNLIT).abs().max_element() < 1e-6, "{c}");
    }
}

/// Zero normal (as given, or from normalising zero: `normalize_or_zero`): no
/// diffuse, no specular; emission and ambient only. Mesa, normalising a zero
/// normal to NaN, gets the same because its NaN dots act as 0 (D6).
#[test]
fn zero_normal_gives_emission_and_ambient_only() {
    let l = lit(material(0.0), &[white(Vec4::new(0.0, 0.0, 1.0, 0.0))]);
    assert_eq!(eval(&l, Vec3::ZERO, Vec3::ZERO).color(), UNLIT);
    assert_eq!(
        eval(&l, Vec3::ZERO, normalize_or_zero(Vec3::ZERO)).color(),
        UNLIT
    );
}

/// Denormal normals. Without normalisation they are used as given: n.VP is
/// about 1e-40 > 0, so the diffuse term is ~0 but the strict step makes
/// `f = 1` and with shininess 0 the full specular colour appears; with
/// shininess > 0, `(n.h)^s` is 0. With normalisation (GL_NORMALIZE, robust:
/// illume rescales before normalising) they light exactly like the unit normal.
#[test]
fn denormal_normals_with_and_without_normalisation() {
    let light = white(Vec4::new(0.0, 0.0, 1.0, 0.0));
    let tiny = Vec3::new(0.0, 0.0, 1e-40);
    let c = eval(&lit(material(0.0), &[light]), Vec3::ZERO, tiny).color();
    assert_eq!(c, Vec4::new(0.6, 0.6, 0.5, 1.0), "specular 1, diffuse ~0");
    let c = eval(&lit(material(5.0), &[light]), Vec3::ZERO, tiny).color();
    assert!(
        (c - UNLIT).abs().max_element() < 1e-30,
        "diffuse 1e-40 * 0.5, no specular: {c}"
    );
    let unit = eval(&lit(material(5.0), &[light]), Vec3::ZERO, Vec3::Z).color();
    let normalised = eval(
        &lit(material(5.0), &[light]),
        Vec3::ZERO,
        normalize_or_zero(tiny),
    )
    .color();
    assert_eq!(normalised, unit);
    assert_eq!(unit, Vec4::new(0.6, 0.6, 1.0, 1.0));
}

/// Huge normals without normalisation: n.VP is huge and the diffuse term
/// saturates (clamps to 1) in every channel with a non-zero diffuse product;
/// channels whose product is 0 keep their value: no `0 * inf = NaN`, even when
/// n.VP itself overflows to infinity. Normalised, they light like unit normals.
#[test]
fn huge_normals_with_and_without_normalisation() {
    let light = white(Vec4::new(0.0, 0.0, 1.0, 0.0));
    let m = Material {
        specular: BLACK,
        ..material(5.0)
    };
    for huge in [Vec3::new(0.0, 0.0, 1e30), Vec3::splat(f32::MAX)] {
        let c = eval(&lit(m, &[light]), Vec3::ZERO, huge).color();
        assert_eq!(c, Vec4::new(0.1, 0.1, 1.0, 1.0), "{huge}");
    }
    let unit = eval(&lit(m, &[light]), Vec3::ZERO, Vec3::Z).color();
    let c = eval(
        &lit(m, &[light]),
        Vec3::ZERO,
        normalize_or_zero(Vec3::new(0.0, 0.0, 1e30)),
    )
    .color();
    assert_eq!(c, unit);
    assert_eq!(unit, Vec4::new(0.1, 0.1, 0.5, 1.0));
}

/// Shininess 0: `x^0 = 1` everywhere on the lit side, even where n.h = 0.
/// (Mesa deviates for spot/attenuated lights, D1, and two-sided mixes, D2.)
#[test]
fn shininess_0_gives_full_specular_on_the_lit_side() {
    let m = Material {
        ambient: BLACK,
        diffuse: BLACK,
        emission: BLACK,
        ..material(0.0)
    };
    // Light at 89 degrees: n.h = cos(44.5 deg), far from 1, still factor 1.
    let pos = Vec4::new(89f32.to_radians().sin(), 0.0, 89f32.to_radians().cos(), 0.0);
    let c = eval(&lit(m, &[white(pos)]), Vec3::ZERO, Vec3::Z).color();
    assert_eq!(c, Vec4::new(0.5, 0.5, 0.5, 1.0));
    // A spotlight (Mesa's D1 case): still 1.
    let spot = Light {
        spot_cutoff: 45.0,
        ..white(Vec4::new(0.0, 0.0, 1.0, 1.0))
    };
    let c = eval(&lit(m, &[spot]), Vec3::ZERO, Vec3::new(0.6, 0.0, 0.8)).color();
    assert_eq!(c, Vec4::new(0.5, 0.5, 0.5, 1.0));
}

/// Shininess 128: tiny n.h gives 0 (no underflow trouble), n.h = 1 gives 1.
#[test]
fn shininess_128_tiny_and_full_highlights() {
    let m = Material {
        ambient: BLACK,
        diffuse: BLACK,
        emission: BLACK,
        ..material(128.0)
    };
    let c = eval(
        &lit(m, &[white(Vec4::new(0.0, 0.0, 1.0, 0.0))]),
        Vec3::ZERO,
        Vec3::Z,
    )
    .color();
    assert_eq!(c, Vec4::new(0.5, 0.5, 0.5, 1.0));
    let pos = Vec4::new(60f32.to_radians().sin(), 0.0, 60f32.to_radians().cos(), 0.0);
    let c = eval(&lit(m, &[white(pos)]), Vec3::ZERO, Vec3::Z).color();
    let expected = 0.5 * 30f32.to_radians().cos().powf(128.0); // ~5e-9
    assert!((c.x - expected).abs() < 1e-9, "{c}");
    // A grazing light at 89.9 degrees: n.h ~ 0.71, 0.71^128 ~ 1e-19.
    let pos = Vec4::new(1.0, 0.0, 1e-3, 0.0);
    let c = eval(&lit(m, &[white(pos)]), Vec3::ZERO, Vec3::Z).color();
    assert!(c.x < 1e-15 && c.x >= 0.0, "{c}");
}

/// Spot exponent 0 at the cone's edge: the edge is inside (`t >= cos(cutoff)`)
/// and the factor is `x^0 = 1`. Mesa's boundary is strict (D3).
#[test]
fn spot_exponent_0_at_the_cone_edge() {
    // Cutoff 90 at (0,0,1) pointing down -z: the plane z = 1 is the cone's edge, t = 0 exactly.
    let spot = Light {
        spot_cutoff: 90.0,
        ..white(Vec4::new(0.0, 0.0, 1.0, 1.0))
    };
    let m = Material {
        diffuse: BLACK,
        specular: BLACK,
        ..material(0.0)
    };
    let c = eval(&lit(m, &[spot]), Vec3::new(3.0, 0.0, 1.0), Vec3::Z).color();
    assert_eq!(c, UNLIT, "edge inside, factor 1: ambient 0.2 * 0.5 counted");
    let c = eval(&lit(m, &[spot]), Vec3::new(3.0, 0.0, 1.0 + 1e-3), Vec3::Z).color();
    assert_eq!(c, Vec4::new(0.1, 0.0, 0.0, 1.0), "just outside");
    let sharp = Light {
        spot_exponent: 1.0,
        ..spot
    };
    let c = eval(&lit(m, &[sharp]), Vec3::new(3.0, 0.0, 1.0), Vec3::Z).color();
    assert_eq!(c, Vec4::new(0.1, 0.0, 0.0, 1.0), "0^1 = 0 on the edge");
}

/// Attenuation (0, 0, 0) at distance 0: VP = 0 (no diffuse/specular) and the
/// zero denominator saturates the attenuation, so every channel where the
/// light's ambient times the material's is non-zero saturates to 1; other
/// channels keep emission (Mesa: inf, and NaN channels clamp to 1, D6).
#[test]
fn attenuation_000_at_distance_0() {
    let light = Light {
        constant_attenuation: 0.0,
        ..white(Vec4::new(0.0, 0.0, 0.0, 1.0))
    };
    let c = eval(&lit(material(0.0), &[light]), Vec3::ZERO, Vec3::Z).color();
    assert_eq!(c, Vec4::new(0.1, 1.0, 0.0, 1.0));
    // Away from the light the whole light saturates where it has colour.
    let c = eval(
        &lit(material(0.0), &[light]),
        Vec3::new(0.0, 0.0, -1.0),
        Vec3::Z,
    )
    .color();
    assert_eq!(c, Vec4::new(1.0, 1.0, 1.0, 1.0));
}

/// A spotlight with a zero direction lights nothing, not even ambient (Mesa agrees).
#[test]
fn zero_spot_direction() {
    let spot = Light {
        spot_cutoff: 45.0,
        spot_direction: Vec3::ZERO,
        ..white(Vec4::new(0.0, 0.0, 1.0, 1.0))
    };
    let c = eval(&lit(material(0.0), &[spot]), Vec3::ZERO, Vec3::Z).color();
    assert_eq!(c, Vec4::new(0.1, 0.0, 0.0, 1.0));
}

/// Huge and tiny coordinates: lighting depends on directions only (plus
/// attenuation); 1e6 and 1e-6 scenes light like unit ones.
#[test]
fn huge_and_tiny_coordinates() {
    for s in [1e-6f32, 1e6] {
        let light = white(Vec4::new(0.0, s, s, 1.0));
        let c = eval(&lit(material(4.0), &[light]), Vec3::ZERO, Vec3::Z).color();
        let unit = eval(
            &lit(material(4.0), &[white(Vec4::new(0.0, 1.0, 1.0, 1.0))]),
            Vec3::ZERO,
            Vec3::Z,
        )
        .color();
        assert!((c - unit).abs().max_element() < 1e-6, "{s}: {c} vs {unit}");
    }
}

/// NaN and infinity anywhere in the input: never a panic, every channel in
/// [0, 1] (checked by `eval`), and these documented outputs:
/// - NaN normal: n.VP is NaN, not > 0: emission + ambient only (like Mesa, D6);
/// - NaN in a colour: that channel's sum is NaN and the clamp makes it 0
///   (Mesa clamps NaN to 1: D6, outside our Mesa comparisons);
/// - NaN position with an attenuated positional light: NaN attenuation is 0,
///   the light contributes nothing.
#[test]
fn nan_and_infinity_in_any_input() {
    let base = white(Vec4::new(0.3, 0.4, 1.0, 1.0));
    let spot = Light {
        spot_cutoff: 60.0,
        spot_exponent: 2.0,
        linear_attenuation: 0.1,
        ..base
    };
    let n = Vec3::new(0.0, 0.6, 0.8);
    let p = Vec3::new(0.1, -0.2, -1.0);
    for bad in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
        let b3 = [
            Vec3::new(bad, 0.0, 0.0),
            Vec3::new(0.0, bad, 1.0),
            Vec3::splat(bad),
        ];
        let b4 = [
            Vec4::new(bad, 0.5, 0.5, 1.0),
            Vec4::new(0.5, 0.5, 0.5, bad),
            Vec4::splat(bad),
        ];
        let mut lightings = Vec::new();
        for v in b4 {
            let lights = [
                Light {
                    position: v,
                    ..spot
                },
                Light { ambient: v, ..spot },
                Light { diffuse: v, ..spot },
                Light {
                    specular: v,
                    ..spot
                },
            ];
            for l in lights {
                lightings.push(lit(material(3.0), &[l, base]));
            }
            let materials = [
                Material {
                    ambient: v,
                    ..material(3.0)
                },
                Material {
                    diffuse: v,
                    ..material(3.0)
                },
                Material {
                    specular: v,
                    ..material(3.0)
                },
                Material {
                    emission: v,
                    ..material(3.0)
                },
            ];
            for m in materials {
                lightings.push(lit(m, &[spot, base]));
            }
            let mut model = lit(material(3.0), &[spot]);
            model.model.ambient = v;
            model.model.local_viewer = true;
            lightings.push(model);
        }
        for v in b3 {
            lightings.push(lit(
                material(3.0),
                &[Light {
                    spot_direction: v,
                    ..spot
                }],
            ));
        }
        for s in [
            Light {
                spot_exponent: bad,
                ..spot
            },
            Light {
                spot_cutoff: bad,
                ..spot
            },
            Light {
                constant_attenuation: bad,
                ..spot
            },
            Light {
                linear_attenuation: bad,
                ..spot
            },
            Light {
                quadratic_attenuation: bad,
                ..spot
            },
        ] {
            lightings.push(lit(material(3.0), &[s, base]));
        }
        lightings.push(lit(
            Material {
                shininess: bad,
                ..material(3.0)
            },
            &[spot],
        ));
        for l in &lightings {
            eval(l, p, n);
            for v in b3 {
                let c = l.eval(v, n, Face::Back).color();
                assert!(c.cmpge(Vec4::ZERO).all() && c.cmple(Vec4::ONE).all(), "{c}");
                let c = l.eval(p, v, Face::Front).color();
                assert!(c.cmpge(Vec4::ZERO).all() && c.cmple(Vec4::ONE).all(), "{c}");
                let c = l.eval_f64(v.as_dvec3(), n.as_dvec3(), Face::Front).color();
                assert!(
                    c.cmpge(illume_math::DVec4::ZERO).all()
                        && c.cmple(illume_math::DVec4::ONE).all()
                );
            }
        }
    }
    // The documented outputs.
    let l = lit(material(3.0), &[base]);
    assert_eq!(
        l.eval(p, Vec3::NAN, Face::Front).color(),
        Vec4::new(0.1, 0.1, 0.0, 1.0)
    );
    let poisoned = lit(
        Material {
            diffuse: Vec4::new(0.0, 0.0, f32::NAN, 1.0),
            ..material(3.0)
        },
        &[base],
    );
    assert_eq!(poisoned.eval(p, n, Face::Front).color().z, 0.0);
    let nan_alpha = lit(
        Material {
            diffuse: Vec4::new(0.0, 0.0, 0.5, f32::NAN),
            ..material(3.0)
        },
        &[base],
    );
    assert_eq!(nan_alpha.eval(p, n, Face::Front).color().w, 0.0);
    let l = lit(
        Material {
            emission: BLACK,
            ..material(3.0)
        },
        &[spot],
    );
    assert_eq!(l.eval(Vec3::NAN, n, Face::Front).color(), BLACK);
}
