//! Property tests of the vector functions, f32 and f64.

use illume_math::{
    DVec3, Vec3, clamped_dot, half_vector, half_vector_or_zero, reflect, try_half_vector,
    try_normalize,
};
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

/// A unit f32 vector (uniform enough: a normalised point of the cube, away from 0).
fn unit() -> impl Strategy<Value = Vec3> {
    (-1.0f32..1.0, -1.0f32..1.0, -1.0f32..1.0)
        .prop_map(|(x, y, z)| Vec3::new(x, y, z))
        .prop_filter("not near zero", |v| v.length() > 0.1)
        .prop_map(|v| v.normalize())
}

/// A unit f64 vector.
fn unit64() -> impl Strategy<Value = DVec3> {
    (-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0)
        .prop_map(|(x, y, z)| DVec3::new(x, y, z))
        .prop_filter("not near zero", |v| v.length() > 0.1)
        .prop_map(|v| v.normalize())
}

/// Any f32 vector with a finite non-zero length scale, from 2^-160 (denormal
/// or flushed to zero) to 2^127 (huge, `v.v` overflows).
fn any_magnitude() -> impl Strategy<Value = Vec3> {
    (-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0, -160i32..=127).prop_map(|(x, y, z, k)| {
        let s = 2f64.powi(k);
        Vec3::new((x * s) as f32, (y * s) as f32, (z * s) as f32)
    })
}

proptest! {
    #![proptest_config(config(1000))]

    #[test]
    fn reflection_of_unit_vectors_is_unit(l in unit(), n in unit()) {
        prop_assert!((reflect(l, n).length() - 1.0).abs() < 1e-5);
    }

    #[test]
    fn reflection_makes_the_same_angle_with_n(l in unit(), n in unit()) {
        prop_assert!((reflect(l, n).dot(n) - l.dot(n)).abs() < 1e-5);
    }

    #[test]
    fn reflection_lies_in_the_plane_of_l_and_n(l in unit(), n in unit()) {
        let plane_normal = l.cross(n);
        prop_assert!(reflect(l, n).dot(plane_normal).abs() < 1e-5);
    }

    #[test]
    fn reflecting_twice_gives_l_back(l in unit(), n in unit()) {
        prop_assert!((reflect(reflect(l, n), n) - l).length() < 1e-5);
    }

    #[test]
    fn reflect_is_glam_reflect_of_the_incident_vector(l in unit(), n in unit()) {
        prop_assert!((reflect(l, n) - (-l).reflect(n)).length() < 1e-6);
    }

    #[test]
    fn f64_reflection_has_the_same_properties(l in unit64(), n in unit64()) {
        use illume_math::f64::reflect;
        let r = reflect(l, n);
        prop_assert!((r.length() - 1.0).abs() < 1e-12);
        prop_assert!((r.dot(n) - l.dot(n)).abs() < 1e-12);
        prop_assert!(r.dot(l.cross(n)).abs() < 1e-12);
        prop_assert!((reflect(r, n) - l).length() < 1e-12);
        prop_assert!((r - (-l).reflect(n)).length() < 1e-12);
    }

    #[test]
    fn half_vector_is_unit_and_bisects(l in unit(), v in unit()) {
        // Away from l = -v, where h is undefined (tested by name in the unit tests).
        prop_assume!((l + v).length() > 1e-2);
        let h = half_vector(l, v);
        prop_assert!((h.length() - 1.0).abs() < 1e-5);
        // The direction of l + v is known to about eps / |l + v| (its components lose
        // that much relative precision when l and v nearly cancel): the tolerance of the
        // bisection follows that conditioning.
        let tol = 1e-5f32.max(8.0 * f32::EPSILON / (l + v).length());
        prop_assert!((h.dot(l) - h.dot(v)).abs() < tol, "{} vs {tol}", (h.dot(l) - h.dot(v)).abs());
        prop_assert!(h.dot(l.cross(v)).abs() < tol);
        prop_assert_eq!(try_half_vector(l, v), Some(h));
        prop_assert_eq!(half_vector_or_zero(l, v), h);
    }

    #[test]
    fn f64_half_vector_is_unit_and_bisects(l in unit64(), v in unit64()) {
        use illume_math::f64::half_vector;
        prop_assume!((l + v).length() > 1e-6);
        let h = half_vector(l, v);
        prop_assert!((h.length() - 1.0).abs() < 1e-12);
        prop_assert!((h.dot(l) - h.dot(v)).abs() < 1e-12);
    }

    #[test]
    fn every_finite_nonzero_vector_normalises(v in any_magnitude()) {
        match try_normalize(v) {
            None => prop_assert_eq!(v, Vec3::ZERO, "only zero has no direction"),
            Some(u) => {
                prop_assert!((u.length() - 1.0).abs() < 1e-6);
                // Same direction as the exact f64 normalisation of the same values.
                let exact = v.as_dvec3() / v.as_dvec3().length();
                prop_assert!((u.as_dvec3() - exact).length() < 1e-6, "{u} vs {exact}");
            }
        }
    }

    #[test]
    fn fast_path_is_exactly_glams_normalize(v in unit().prop_flat_map(|u| (Just(u), 1e-3f32..1e3))) {
        let (u, s) = v;
        let w = u * s;
        prop_assert_eq!(try_normalize(w), Some(w.normalize()));
    }

    #[test]
    fn clamped_dot_is_max_of_dot_and_zero(a in unit(), b in unit()) {
        let d = clamped_dot(a, b);
        prop_assert!(d >= 0.0);
        prop_assert!(d.is_sign_positive());
        prop_assert_eq!(d, a.dot(b).max(0.0));
    }
}
