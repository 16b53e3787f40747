//! The documented rules for zero, denormal, huge, infinite and NaN input.

use illume_math::{
    DVec3, Vec3, clamped_dot, half_vector, half_vector_or_zero, normalize_or, normalize_or_zero,
    try_half_vector, try_normalize,
};

#[test]
fn zero_has_no_direction() {
    assert_eq!(try_normalize(Vec3::ZERO), None);
    assert_eq!(try_normalize(Vec3::new(-0.0, 0.0, -0.0)), None);
    assert_eq!(normalize_or(Vec3::ZERO, Vec3::Y), Vec3::Y);
    assert_eq!(normalize_or_zero(Vec3::ZERO), Vec3::ZERO);
}

#[test]
fn denormal_vectors_are_rescaled_then_normalised() {
    let tiny = f32::from_bits(1); // the smallest denormal
    assert_eq!(try_normalize(Vec3::new(tiny, 0.0, 0.0)), Some(Vec3::X));
    assert_eq!(
        try_normalize(Vec3::new(0.0, 0.0, -f32::MIN_POSITIVE)),
        Some(-Vec3::Z)
    );
    let u = try_normalize(Vec3::new(tiny, tiny, 0.0)).unwrap();
    assert!((u - Vec3::new(1.0, 1.0, 0.0).normalize()).length() < 1e-7);
    // glam gives up on these.
    assert_eq!(Vec3::new(1e-30, 0.0, 0.0).try_normalize(), None);
    assert_eq!(try_normalize(Vec3::new(1e-30, 0.0, 0.0)), Some(Vec3::X));
}

#[test]
fn huge_vectors_are_rescaled_then_normalised() {
    assert_eq!(try_normalize(Vec3::new(f32::MAX, 0.0, 0.0)), Some(Vec3::X));
    let u = try_normalize(Vec3::splat(f32::MAX)).unwrap();
    assert!((u - Vec3::ONE.normalize()).length() < 1e-7);
    let d = illume_math::f64::try_normalize(DVec3::new(0.0, -f64::MAX, 0.0));
    assert_eq!(d, Some(-DVec3::Y));
}

#[test]
fn infinite_and_nan_vectors_have_no_direction() {
    for bad in [f32::INFINITY, f32::NEG_INFINITY, f32::NAN] {
        for v in [
            Vec3::new(bad, 0.0, 0.0),
            Vec3::new(1.0, bad, 1.0),
            Vec3::new(0.0, 0.0, bad),
        ] {
            assert_eq!(try_normalize(v), None, "{v}");
            assert_eq!(normalize_or(v, Vec3::X), Vec3::X);
            assert_eq!(normalize_or_zero(v), Vec3::ZERO);
        }
    }
    assert_eq!(
        illume_math::f64::try_normalize(DVec3::new(f64::NAN, 1.0, 0.0)),
        None
    );
}

#[test]
fn half_vector_of_opposite_vectors() {
    // l = -v: GL leaves h undefined.
    assert_eq!(try_half_vector(Vec3::Z, -Vec3::Z), None);
    assert_eq!(half_vector_or_zero(Vec3::Z, -Vec3::Z), Vec3::ZERO);
    // The precondition version does not panic; it gives NaN.
    assert!(half_vector(Vec3::Z, -Vec3::Z).is_nan());
    assert_eq!(
        illume_math::f64::half_vector_or_zero(DVec3::X, -DVec3::X),
        DVec3::ZERO
    );
}

#[test]
fn half_vector_at_45_degrees() {
    let h = half_vector(Vec3::X, Vec3::Y);
    assert!((h - Vec3::new(1.0, 1.0, 0.0).normalize()).length() < 1e-7);
}

#[test]
fn clamped_dot_rules() {
    assert_eq!(clamped_dot(Vec3::X, Vec3::new(0.5, 1.0, 0.0)), 0.5);
    assert_eq!(clamped_dot(Vec3::X, -Vec3::X), 0.0);
    // Never -0.
    assert!(clamped_dot(Vec3::X, Vec3::new(-0.0, 1.0, 0.0)).is_sign_positive());
    // NaN acts as 0 (Mesa, D6); 0 * inf is NaN too.
    assert_eq!(clamped_dot(Vec3::X, Vec3::NAN), 0.0);
    assert_eq!(
        clamped_dot(Vec3::Y, Vec3::new(f32::INFINITY, 0.0, 0.0)),
        0.0
    );
    assert_eq!(
        clamped_dot(Vec3::X, Vec3::new(f32::INFINITY, 0.0, 0.0)),
        f32::INFINITY
    );
    assert_eq!(illume_math::f64::clamped_dot(DVec3::X, DVec3::NAN), 0.0);
}
