//! GL's defaults, range checks and the error messages.

use illume_light::{Light, LightError};
use illume_math::{Vec3, Vec4};

#[test]
fn light0_default() {
    let l = Light::gl_default(0);
    assert_eq!(l.ambient, Vec4::new(0.0, 0.0, 0.0, 1.0));
    assert_eq!(l.diffuse, Vec4::ONE);
    assert_eq!(l.specular, Vec4::ONE);
    assert_eq!(l.position, Vec4::new(0.0, 0.0, 1.0, 0.0));
    assert_eq!(l.spot_direction, Vec3::new(0.0, 0.0, -1.0));
    assert_eq!(l.spot_exponent, 0.0);
    assert_eq!(l.spot_cutoff, 180.0);
    assert_eq!(l.constant_attenuation, 1.0);
    assert_eq!(l.linear_attenuation, 0.0);
    assert_eq!(l.quadratic_attenuation, 0.0);
    assert_eq!(l.validate(), Ok(()));
}

#[test]
fn lights_1_to_7_default_to_black() {
    let black = Vec4::new(0.0, 0.0, 0.0, 1.0);
    for i in 1..=7 {
        let l = Light::gl_default(i);
        assert_eq!(l.diffuse, black, "LIGHT{i}");
        assert_eq!(l.specular, black, "LIGHT{i}");
        // Everything else as LIGHT0.
        let expected = Light {
            diffuse: black,
            specular: black,
            ..Light::gl_default(0)
        };
        assert_eq!(l, expected, "LIGHT{i}");
        assert_eq!(l.validate(), Ok(()));
    }
    assert_eq!(Light::gl_default(8), Light::gl_default(1));
    assert_eq!(Light::gl_default(255), Light::gl_default(1));
}

fn with(f: impl FnOnce(&mut Light)) -> Light {
    let mut l = Light::gl_default(0);
    f(&mut l);
    l
}

#[test]
fn spot_exponent_range() {
    for ok in [0.0, -0.0, 1.0, 128.0] {
        assert_eq!(with(|l| l.spot_exponent = ok).validate(), Ok(()), "{ok}");
    }
    for bad in [
        -1e-6,
        -1.0,
        128.001,
        129.0,
        f32::INFINITY,
        f32::NEG_INFINITY,
    ] {
        assert_eq!(
            with(|l| l.spot_exponent = bad).validate(),
            Err(LightError::SpotExponent(bad))
        );
    }
    let nan = with(|l| l.spot_exponent = f32::NAN).validate();
    assert!(matches!(nan, Err(LightError::SpotExponent(v)) if v.is_nan()));
}

#[test]
fn spot_cutoff_range() {
    for ok in [0.0, -0.0, 45.0, 90.0, 180.0] {
        assert_eq!(with(|l| l.spot_cutoff = ok).validate(), Ok(()), "{ok}");
    }
    for bad in [-1e-6, 90.0001, 91.0, 179.99, 180.001, 360.0, f32::INFINITY] {
        assert_eq!(
            with(|l| l.spot_cutoff = bad).validate(),
            Err(LightError::SpotCutoff(bad))
        );
    }
    let nan = with(|l| l.spot_cutoff = f32::NAN).validate();
    assert!(matches!(nan, Err(LightError::SpotCutoff(v)) if v.is_nan()));
}

#[test]
fn attenuation_ranges() {
    type Set = fn(&mut Light, f32);
    type Variant = fn(f32) -> LightError;
    let cases: [(Set, Variant); 3] = [
        (
            |l, v| l.constant_attenuation = v,
            LightError::ConstantAttenuation,
        ),
        (
            |l, v| l.linear_attenuation = v,
            LightError::LinearAttenuation,
        ),
        (
            |l, v| l.quadratic_attenuation = v,
            LightError::QuadraticAttenuation,
        ),
    ];
    for (set, err) in cases {
        for ok in [0.0, -0.0, 1e-30, 1e30, f32::INFINITY] {
            assert_eq!(with(|l| set(l, ok)).validate(), Ok(()), "{ok}");
        }
        for bad in [-1e-30, -1.0, f32::NEG_INFINITY] {
            assert_eq!(with(|l| set(l, bad)).validate(), Err(err(bad)));
        }
        let nan = with(|l| set(l, f32::NAN)).validate();
        assert!(matches!(nan, Err(e) if format!("{e}").contains("NaN")));
    }
}

#[test]
fn first_failing_check_in_field_order() {
    let l = Light {
        spot_exponent: 200.0,
        spot_cutoff: 100.0,
        constant_attenuation: -1.0,
        ..Light::gl_default(0)
    };
    assert_eq!(l.validate(), Err(LightError::SpotExponent(200.0)));
    let l = Light {
        spot_exponent: 1.0,
        ..l
    };
    assert_eq!(l.validate(), Err(LightError::SpotCutoff(100.0)));
}

#[test]
fn error_messages_name_the_value_and_the_range() {
    let msg = |e: LightError| e.to_string();
    assert_eq!(
        msg(LightError::SpotExponent(130.0)),
        "spot exponent 130 is outside 0..=128"
    );
    assert_eq!(
        msg(LightError::SpotCutoff(95.5)),
        "spot cutoff 95.5 is outside 0..=90 and is not 180"
    );
    assert_eq!(
        msg(LightError::ConstantAttenuation(-1.0)),
        "constant attenuation -1 is not >= 0"
    );
    assert_eq!(
        msg(LightError::LinearAttenuation(-2.0)),
        "linear attenuation -2 is not >= 0"
    );
    assert_eq!(
        msg(LightError::QuadraticAttenuation(-3.0)),
        "quadratic attenuation -3 is not >= 0"
    );
    let boxed: Box<dyn std::error::Error> = Box::new(LightError::SpotExponent(-1.0));
    assert!(boxed.to_string().contains("-1"));
}
