//! The named hard cases: the seed's floor matrix, light almost in the plane,
//! vertices at the light's height, huge and tiny coordinates, non-unit
//! normals, and planes given with the opposite sign.

use illume_math::{DVec4, Mat4, Vec3, Vec4};
use illume_shadow::{
    ShadowPoint, classify, dot4, orient_plane, oriented_shadow_matrix, project, shadow_matrix,
    shadow_matrix_f64, shadow_point,
};

/// The seed's explicit `shadowMat` for the floor y = 0 and a point light, column-major.
fn seed_shadow_mat(light: Vec3) -> Mat4 {
    let (xl, yl, zl) = (light.x, light.y, light.z);
    Mat4::from_cols_array(&[
        yl, 0.0, 0.0, 0.0, // column 0
        -xl, 0.0, -zl, -1.0, // column 1
        0.0, 0.0, yl, 0.0, // column 2
        0.0, 0.0, 0.0, yl, // column 3
    ])
}

#[test]
fn floor_matrix_is_the_seeds() {
    for l in [
        Vec3::new(-3.0, 8.0, 2.0),
        Vec3::new(2.0, 6.0, 4.0),
        Vec3::new(0.1, 0.3, -7.0),
    ] {
        let s = shadow_matrix(Vec4::Y, l.extend(1.0));
        assert_eq!(s, seed_shadow_mat(l));
        // x' = (y_L x - x_L y) / (y_L - y), z' likewise, y' = 0.
        let x = Vec3::new(0.7, 0.2, -0.4);
        let img = s * x.extend(1.0);
        assert_eq!(img.w, l.y - x.y);
        assert_eq!(img.x, l.y * x.x - l.x * x.y);
        assert_eq!(img.z, l.y * x.z - l.z * x.y);
        assert_eq!(img.y, 0.0);
        let ShadowPoint::Finite(p) = classify(img) else {
            panic!("{img}")
        };
        assert!((p.x - (l.y * x.x - l.x * x.y) / (l.y - x.y)).abs() < 1e-6);
    }
}

#[test]
fn light_in_or_almost_in_the_plane() {
    // Exactly in the plane: no shadow.
    assert_eq!(orient_plane(Vec4::Y, Vec4::new(1.0, 0.0, 3.0, 1.0)), None);
    assert_eq!(
        oriented_shadow_matrix(Vec4::Y, Vec4::new(1.0, 0.0, 3.0, 1.0)),
        None
    );
    assert_eq!(
        shadow_point(Vec4::Y, Vec4::new(1.0, 0.0, 3.0, 1.0), Vec3::ONE),
        None
    );
    // A directional light parallel to the plane: no shadow either.
    assert_eq!(orient_plane(Vec4::Y, Vec4::new(1.0, 0.0, 0.0, 0.0)), None);
    // NaN anywhere: no shadow.
    assert_eq!(
        orient_plane(Vec4::Y, Vec4::new(0.0, f32::NAN, 0.0, 1.0)),
        None
    );
    // 1e-6 above the plane: valid; vertices below the light cast far but finite shadows,
    // everything higher than the light is clipped.
    let l = Vec4::new(1.0, 1e-6, 0.0, 1.0);
    let p = orient_plane(Vec4::Y, l).unwrap();
    assert_eq!(p, Vec4::Y);
    match shadow_point(p, l, Vec3::new(0.0, 5e-7, 0.0)) {
        Some(ShadowPoint::Finite(img)) => {
            assert_eq!(img.y, 0.0);
            // Collinear with the light and the vertex: x' = x_L - (x_L - x) y_L / (y_L - y) = -1.
            assert!((img.x + 1.0).abs() < 1e-5, "{img}");
        }
        other => panic!("{other:?}"),
    }
    assert!(matches!(
        shadow_point(p, l, Vec3::new(0.0, 0.5, 0.0)),
        Some(ShadowPoint::Clipped(_))
    ));
    // Seen from below (light 1e-6 under the plane) the orientation flips the plane.
    let below = Vec4::new(1.0, -1e-6, 0.0, 1.0);
    assert_eq!(orient_plane(Vec4::Y, below), Some(-Vec4::Y));
}

#[test]
fn vertex_within_1e6_of_the_lights_height() {
    let l = Vec4::new(0.0, 4.0, 0.0, 1.0);
    let h = 4.0f32;
    // Just below: w' tiny and positive, a huge but finite image exactly on the plane.
    let below = Vec3::new(1.0, h - 1e-6, 0.0);
    let img = project(Vec4::Y, l, below.extend(1.0));
    assert!(img.w > 0.0 && img.w < 2e-6, "{img}");
    assert_eq!(img.y, 0.0);
    let Some(ShadowPoint::Finite(p)) = shadow_point(Vec4::Y, l, below) else {
        panic!()
    };
    // x' = y_L x / (y_L - y): about 4 / 1e-6 (what f32 makes of 4 - 1e-6).
    let expect = 4.0 / f64::from(h - (h - 1e-6));
    assert!(
        (f64::from(p.x) - expect).abs() < 1e-6 * expect,
        "{p} vs {expect}"
    );
    // Exactly at the height: the point at infinity in the direction away from the light.
    match shadow_point(Vec4::Y, l, Vec3::new(1.0, h, 0.0)) {
        Some(ShadowPoint::AtInfinity(dir)) => assert_eq!(dir, Vec3::new(4.0, 0.0, 0.0)),
        other => panic!("{other:?}"),
    }
    // Just above: w' < 0, removed by GL's clipping.
    let above = Vec3::new(1.0, h + 1e-6, 0.0);
    assert!(project(Vec4::Y, l, above.extend(1.0)).w < 0.0);
    assert!(matches!(
        shadow_point(Vec4::Y, l, above),
        Some(ShadowPoint::Clipped(_))
    ));
}

/// `|P.X'|` relative to `|P|_1^2 |L|_inf |X|_inf`, in units of f32 epsilon.
fn plane_residual_ulps(p: Vec4, l: Vec4, x: Vec4, img: Vec4) -> f64 {
    let (p, l, x, img) = (p.as_dvec4(), l.as_dvec4(), x.as_dvec4(), img.as_dvec4());
    let scale = p.abs().element_sum().powi(2) * l.abs().max_element() * x.abs().max_element();
    p.dot(img).abs() / scale / f64::from(f32::EPSILON)
}

#[test]
fn huge_and_tiny_coordinates() {
    for k in [1e6f32, 1e-6, 1.0] {
        let p = Vec4::new(0.3, 2.0, -0.5, 1.5 * k);
        let l = Vec4::new(2.0 * k, 9.0 * k, -3.0 * k, 1.0);
        let x = Vec4::new(0.5 * k, 3.0 * k, 1.0 * k, 1.0);
        let o = orient_plane(p, l).unwrap();
        let s = shadow_matrix(o, l);
        for img in [s * x, project(o, l, x)] {
            assert!(img.is_finite(), "{img}");
            assert!(img.w > 0.0, "{img}");
            assert!(plane_residual_ulps(o, l, x, img) < 32.0, "scale {k}: {img}");
            // Collinear with light and vertex, relative to the scene's size.
            let y = img.truncate() / img.w;
            let (u, v) = (y - l.truncate(), x.truncate() - l.truncate());
            assert!(
                u.cross(v).length() <= 1e-5 * u.length() * v.length(),
                "scale {k}"
            );
        }
        // The image scales with the scene.
        let ShadowPoint::Finite(y) = classify(s * x) else {
            panic!()
        };
        let ShadowPoint::Finite(y1) = classify(
            shadow_matrix(
                Vec4::new(0.3, 2.0, -0.5, 1.5),
                Vec4::new(2.0, 9.0, -3.0, 1.0),
            ) * Vec4::new(0.5, 3.0, 1.0, 1.0),
        ) else {
            panic!()
        };
        assert!(
            (y / k - y1).length() < 1e-5 * y1.length(),
            "{y} / {k} vs {y1}"
        );
    }
    // f64 at 1e12 keeps the plane equation to f64 precision.
    let s = shadow_matrix_f64(
        DVec4::new(0.0, 1.0, 0.0, 0.0),
        DVec4::new(1e12, 3e12, 0.0, 1.0),
    );
    let img = s * DVec4::new(2e12, 1e12, 5e11, 1.0);
    assert_eq!(img.y, 0.0);
}

#[test]
fn non_unit_plane_normals_give_the_same_shadow() {
    let l = Vec4::new(1.0, 6.0, -2.0, 1.0);
    let x = Vec3::new(0.5, 2.0, 0.25);
    // y = 0.5 written with normals of length 1, 10 and 1e-3.
    let planes = [
        Vec4::new(0.0, 1.0, 0.0, -0.5),
        Vec4::new(0.0, 10.0, 0.0, -5.0),
        Vec4::new(0.0, 1e-3, 0.0, -5e-4),
    ];
    let images: Vec<Vec3> = planes
        .iter()
        .map(|&p| match shadow_point(p, l, x) {
            Some(ShadowPoint::Finite(y)) => y,
            other => panic!("{other:?}"),
        })
        .collect();
    for y in &images {
        assert!((y.y - 0.5).abs() < 1e-6, "{y}");
        assert!((*y - images[0]).length() < 1e-5, "{y} vs {}", images[0]);
    }
    // Scaling the plane scales S: S(kP) = k S(P), exactly for k = 2^n.
    let p = Vec4::new(1.0, 2.0, -1.0, 0.5);
    assert_eq!(shadow_matrix(p * 8.0, l), shadow_matrix(p, l) * 8.0);
}

#[test]
fn plane_with_the_opposite_sign() {
    let l = Vec4::new(-3.0, 8.0, 2.0, 1.0);
    let floor = Vec4::new(0.0, 1.0, 0.0, 0.0);
    let x = Vec3::new(0.4, 1.2, -0.7);
    // Unoriented, -P gives -S: every w' is negative and GL would clip the whole shadow.
    let flipped = shadow_matrix(-floor, l);
    assert_eq!(flipped, -shadow_matrix(floor, l));
    assert!(matches!(
        classify(flipped * x.extend(1.0)),
        ShadowPoint::Clipped(_)
    ));
    assert!(dot4(-floor, l) < 0.0);
    // Oriented, both signs give the same matrix and the same image point, bit for bit.
    assert_eq!(
        oriented_shadow_matrix(-floor, l),
        oriented_shadow_matrix(floor, l)
    );
    assert_eq!(shadow_point(-floor, l, x), shadow_point(floor, l, x));
    assert!(matches!(
        shadow_point(-floor, l, x),
        Some(ShadowPoint::Finite(_))
    ));
    // The same for a tilted plane and a light on its negative side.
    let tilted = Vec4::new(0.2, -1.0, 0.1, 0.3);
    let lamp = Vec4::new(0.0, 5.0, 0.0, 1.0);
    assert!(dot4(tilted, lamp) < 0.0);
    assert_eq!(orient_plane(tilted, lamp), Some(-tilted));
    assert_eq!(
        shadow_point(tilted, lamp, x),
        shadow_point(-tilted, lamp, x)
    );
}
