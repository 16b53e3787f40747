//! Eye-space placement and the per-point sample: worked examples and the degenerate rules.

use illume_light::{EyeLight, Light};
use illume_math::{DMat4, DVec3, Mat4, Vec3, Vec4};

fn point_light(position: Vec3) -> Light {
    Light {
        position: position.extend(1.0),
        ..Light::gl_default(0)
    }
}

fn eye(light: Light) -> EyeLight {
    light.to_eye(Mat4::IDENTITY)
}

#[test]
fn positional_lights_are_divided_by_w() {
    let l = Light {
        position: Vec4::new(2.0, 4.0, -6.0, 2.0),
        ..Light::gl_default(0)
    };
    let e = eye(l);
    assert!(e.is_positional());
    assert_eq!(e.position(), Vec4::new(1.0, 2.0, -3.0, 1.0));
    let e64 = l.to_eye_f64(DMat4::IDENTITY);
    assert_eq!(e64.position(), illume_math::DVec4::new(1.0, 2.0, -3.0, 1.0));
}

#[test]
fn directional_lights_keep_w_zero_and_ignore_translation() {
    let l = Light {
        position: Vec4::new(0.0, 3.0, 4.0, 0.0),
        ..Light::gl_default(0)
    };
    let e = l.to_eye(Mat4::from_translation(Vec3::new(10.0, 20.0, 30.0)));
    assert!(!e.is_positional());
    assert_eq!(e.position(), Vec4::new(0.0, 3.0, 4.0, 0.0));
    let s = e.sample(Vec3::new(5.0, 5.0, 5.0));
    assert_eq!(s.to_light, Vec3::new(0.0, 0.6, 0.8));
    assert_eq!(s.distance, f32::INFINITY);
    assert_eq!(s.attenuation, 1.0);
    assert_eq!(s.spot, 1.0);
}

#[test]
fn spot_direction_uses_the_upper_3x3_and_is_normalised_only_for_use() {
    let l = Light {
        spot_direction: Vec3::new(0.0, 0.0, -1.0),
        spot_cutoff: 45.0,
        ..point_light(Vec3::ZERO)
    };
    let m = Mat4::from_translation(Vec3::new(1.0, 2.0, 3.0)) * Mat4::from_scale(Vec3::splat(2.0));
    let e = l.to_eye(m);
    assert_eq!(e.spot_direction(), Vec3::new(0.0, 0.0, -2.0));
    assert_eq!(e.spot_axis(), Vec3::new(0.0, 0.0, -1.0));
    assert_eq!(e.position(), Vec4::new(1.0, 2.0, 3.0, 1.0));
}

/// The seed's three cases are three choices of modelview.
#[test]
fn camera_scene_and_object_frames() {
    // gluLookAt from (0, 0, 10) toward the origin, y up: a translation by -10 in z.
    let camera = Mat4::from_translation(Vec3::new(0.0, 0.0, -10.0));
    let light = point_light(Vec3::new(0.0, 5.0, 0.0));
    // Fixed to the camera: identity; the light stays at (0, 5, 0) in eye space.
    assert_eq!(
        light.to_eye(Mat4::IDENTITY).position(),
        Vec4::new(0.0, 5.0, 0.0, 1.0)
    );
    // Fixed in the scene: the camera matrix; world (0, 5, 0) is 10 in front of the eye.
    let fixed = light.to_eye(camera).position();
    assert!(
        (fixed - Vec4::new(0.0, 5.0, -10.0, 1.0))
            .abs()
            .max_element()
            < 1e-5
    );
    // Moving with an object translated by (3, 0, 0): camera * object.
    let object = Mat4::from_translation(Vec3::new(3.0, 0.0, 0.0));
    let moving = light.to_eye(camera * object).position();
    assert!(
        (moving - Vec4::new(3.0, 5.0, -10.0, 1.0))
            .abs()
            .max_element()
            < 1e-5
    );
}

#[test]
fn attenuation_trio_at_known_distances() {
    let at = |kc, kl, kq, d: f32| {
        let l = Light {
            constant_attenuation: kc,
            linear_attenuation: kl,
            quadratic_attenuation: kq,
            ..point_light(Vec3::new(0.0, 0.0, d))
        };
        let s = eye(l).sample(Vec3::ZERO);
        assert_eq!(s.distance, d);
        s.attenuation
    };
    assert_eq!(at(2.0, 0.0, 0.0, 3.0), 0.5); // constant: 1/2 at any distance
    assert_eq!(at(2.0, 0.0, 0.0, 300.0), 0.5);
    assert_eq!(at(1.0, 0.5, 0.0, 2.0), 0.5); // linear: 1/(1 + 0.5*2)
    assert_eq!(at(1.0, 0.0, 0.25, 2.0), 0.5); // quadratic: 1/(1 + 0.25*4)
    assert_eq!(at(1.0, 0.5, 0.25, 2.0), 1.0 / 3.0); // all three: 1/(1 + 1 + 1)
    assert_eq!(at(1.0, 1.0, 1.0, 4.0), 1.0 / 21.0);
}

#[test]
fn directional_lights_are_not_attenuated() {
    let l = Light {
        linear_attenuation: 5.0,
        constant_attenuation: 3.0,
        ..Light::gl_default(0)
    };
    assert_eq!(eye(l).sample(Vec3::new(100.0, 0.0, 0.0)).attenuation, 1.0);
}

#[test]
fn spot_factor_on_axis_inside_and_outside() {
    let l = Light {
        spot_direction: Vec3::new(0.0, -1.0, 0.0),
        spot_cutoff: 30.0,
        spot_exponent: 2.0,
        ..point_light(Vec3::new(0.0, 10.0, 0.0))
    };
    let e = eye(l);
    assert_eq!(e.sample(Vec3::ZERO).spot, 1.0); // on the axis
    // 20 degrees off the axis: inside, cos(20)^2.
    let p = Vec3::new(10.0 * 20f32.to_radians().tan(), 0.0, 0.0);
    let expected = 20f32.to_radians().cos().powi(2);
    assert!((e.sample(p).spot - expected).abs() < 1e-6);
    // 40 degrees: outside.
    let p = Vec3::new(10.0 * 40f32.to_radians().tan(), 0.0, 0.0);
    assert_eq!(e.sample(p).spot, 0.0);
    // Behind the light.
    assert_eq!(e.sample(Vec3::new(0.0, 20.0, 0.0)).spot, 0.0);
}

/// Exponent 0 at the cone's edge: the edge is inside (`t >= cos(cutoff)`) and `0^0 = x^0 = 1`.
/// Mesa differs here (D3: strict `t > cos`).
#[test]
fn spot_exponent_0_at_the_cone_edge() {
    for cutoff in [0.0f32, 30.0, 60.0, 89.0] {
        let l = Light {
            spot_cutoff: cutoff,
            ..Light::gl_default(0)
        }; // axis -z
        let e = eye(l);
        let c = e.cos_cutoff();
        // t = (-VP).(-z) = VP.z = c exactly.
        let vp = Vec3::new((1.0 - c * c).max(0.0).sqrt(), 0.0, c);
        assert_eq!(e.spot_factor(vp), 1.0, "cutoff {cutoff}");
        let just_outside = Vec3::new(vp.x, 0.0, c - 1e-4);
        assert_eq!(e.spot_factor(just_outside), 0.0, "cutoff {cutoff}");
        // With an exponent, the edge gives c^e.
        let e2 = eye(Light {
            spot_exponent: 3.0,
            ..l
        });
        assert_eq!(e2.spot_factor(vp), c.powf(3.0));
    }
    // Cutoff 90: cos is exactly 0; a perpendicular VP is on the edge: 0^0 = 1, 0^2 = 0.
    let l = Light {
        spot_cutoff: 90.0,
        ..Light::gl_default(0)
    };
    assert_eq!(eye(l).cos_cutoff(), 0.0);
    assert_eq!(eye(l).spot_factor(Vec3::X), 1.0);
    assert_eq!(
        eye(Light {
            spot_exponent: 2.0,
            ..l
        })
        .spot_factor(Vec3::X),
        0.0
    );
    assert_eq!(l.to_eye_f64(DMat4::IDENTITY).spot_factor(DVec3::X), 1.0);
}

/// A spotlight with a zero spot direction has no cone: it lights nothing (Mesa agrees).
#[test]
fn zero_spot_direction_gives_no_light() {
    for dir in [
        Vec3::ZERO,
        Vec3::new(f32::NAN, 0.0, 1.0),
        Vec3::new(f32::INFINITY, 0.0, 0.0),
    ] {
        let l = Light {
            spot_direction: dir,
            spot_cutoff: 90.0,
            ..point_light(Vec3::Z)
        };
        assert_eq!(eye(l).sample(Vec3::ZERO).spot, 0.0, "{dir}");
    }
    // A denormal (but non-zero) direction still has an axis.
    let tiny = Vec3::new(0.0, 0.0, -1e-40);
    let l = Light {
        spot_direction: tiny,
        spot_cutoff: 10.0,
        ..point_light(Vec3::Z)
    };
    assert_eq!(eye(l).spot_axis(), -Vec3::Z);
    assert_eq!(eye(l).sample(Vec3::ZERO).spot, 1.0);
    // Not a spotlight: the direction does not matter.
    let l = Light {
        spot_direction: Vec3::ZERO,
        ..point_light(Vec3::Z)
    };
    assert_eq!(eye(l).sample(Vec3::ZERO).spot, 1.0);
}

/// A point at the light: VP = 0 (no direction), d = 0, attenuation 1/kc.
#[test]
fn point_at_the_light() {
    let l = Light {
        constant_attenuation: 4.0,
        linear_attenuation: 1.0,
        ..point_light(Vec3::ONE)
    };
    let s = eye(l).sample(Vec3::ONE);
    assert_eq!(s.to_light, Vec3::ZERO);
    assert_eq!(s.distance, 0.0);
    assert_eq!(s.attenuation, 0.25);
    assert_eq!(eye(l).try_direction_to_light(Vec3::ONE), None);
    assert!(eye(l).direction_to_light(Vec3::ONE).is_nan()); // the precondition version
    // A spotlight there: t = 0, outside every cone narrower than 90 degrees.
    let spot = Light {
        spot_cutoff: 45.0,
        ..l
    };
    assert_eq!(eye(spot).sample(Vec3::ONE).spot, 0.0);
}

/// Attenuation (0, 0, 0), or kc = 0 at d = 0: a zero denominator saturates to the largest float.
/// (GL: undefined; Mesa: inf, D6.)
#[test]
fn zero_attenuation_denominator_saturates() {
    let l = Light {
        constant_attenuation: 0.0,
        ..point_light(Vec3::ZERO)
    };
    assert!(!eye(l).is_attenuated());
    assert_eq!(eye(l).sample(Vec3::ZERO).attenuation, f32::MAX);
    assert_eq!(eye(l).sample(Vec3::X).attenuation, f32::MAX);
    let l = Light {
        constant_attenuation: -0.0,
        linear_attenuation: 1.0,
        ..point_light(Vec3::ZERO)
    };
    assert_eq!(eye(l).sample(Vec3::ZERO).attenuation, f32::MAX);
    assert_eq!(eye(l).sample(Vec3::new(0.0, 2.0, 0.0)).attenuation, 0.5);
    let l64 = Light {
        constant_attenuation: 0.0,
        ..point_light(Vec3::ZERO)
    }
    .to_eye_f64(DMat4::IDENTITY);
    assert_eq!(l64.sample(DVec3::ZERO).attenuation, f64::MAX);
}

#[test]
fn nan_and_infinite_light_state_never_panics() {
    let bad = [f32::NAN, f32::INFINITY, f32::NEG_INFINITY];
    for b in bad {
        let cases = [
            Light {
                position: Vec4::new(b, 0.0, 1.0, 1.0),
                ..Light::gl_default(0)
            },
            Light {
                position: Vec4::new(0.0, 0.0, 1.0, b),
                ..Light::gl_default(0)
            },
            Light {
                position: Vec4::new(b, 0.0, 1.0, 0.0),
                ..Light::gl_default(0)
            },
            Light {
                linear_attenuation: b,
                ..point_light(Vec3::Z)
            },
            Light {
                constant_attenuation: b,
                ..point_light(Vec3::Z)
            },
            Light {
                spot_cutoff: b,
                ..point_light(Vec3::Z)
            },
            Light {
                spot_exponent: b,
                spot_cutoff: 45.0,
                ..point_light(Vec3::Z)
            },
        ];
        for l in cases {
            for p in [Vec3::ZERO, Vec3::new(b, 0.0, 0.0)] {
                let s = eye(l).sample(p);
                // Documented: NaN attenuation is 0; the spot factor is never NaN for a NaN t.
                assert!(!s.attenuation.is_nan(), "{l:?} at {p}");
                assert!(s.to_light.is_finite(), "{l:?} at {p}");
            }
        }
    }
    // An infinitely far positional light: no direction, and with kl > 0 no light.
    let far = Light {
        linear_attenuation: 1.0,
        ..point_light(Vec3::new(f32::INFINITY, 0.0, 0.0))
    };
    let s = eye(far).sample(Vec3::ZERO);
    assert_eq!((s.to_light, s.attenuation), (Vec3::ZERO, 0.0));
}

#[test]
fn widening_matches_f64_placement_under_identity() {
    let l = Light {
        position: Vec4::new(0.3, -2.0, 1.5, 1.0),
        spot_direction: Vec3::new(0.1, 1.0, -0.2),
        spot_cutoff: 70.0,
        spot_exponent: 5.0,
        linear_attenuation: 0.3,
        ..Light::gl_default(0)
    };
    assert_eq!(eye(l).to_f64(), l.to_eye_f64(DMat4::IDENTITY));
}
