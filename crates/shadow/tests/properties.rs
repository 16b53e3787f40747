//! Properties of `S = (P.L) I - L P^T`, in f64 (tight) and f32 (the GL path).

use illume_math::{DVec3, DVec4, Vec4};
use illume_shadow::{
    dot4_f64, orient_plane, orient_plane_f64, project, project_f64, shadow_matrix,
    shadow_matrix_f64,
};
use proptest::prelude::*;

const EPS64: f64 = f64::EPSILON;
const EPS32: f64 = f32::EPSILON as f64;

fn l1(v: DVec4) -> f64 {
    v.abs().element_sum()
}
fn linf(v: DVec4) -> f64 {
    v.abs().max_element()
}

/// A plane whose normal is not tiny (any length, any sign) and offset.
fn plane() -> impl Strategy<Value = DVec4> {
    (
        -10.0f64..10.0,
        -10.0f64..10.0,
        -10.0f64..10.0,
        -50.0f64..50.0,
    )
        .prop_filter("normal not tiny", |(a, b, c, _)| {
            a.abs() + b.abs() + c.abs() > 0.1
        })
        .prop_map(|(a, b, c, d)| DVec4::new(a, b, c, d))
}
fn point() -> impl Strategy<Value = DVec4> {
    (-100.0f64..100.0, -100.0f64..100.0, -100.0f64..100.0)
        .prop_map(|(x, y, z)| DVec4::new(x, y, z, 1.0))
}
fn light() -> impl Strategy<Value = DVec4> {
    (
        -100.0f64..100.0,
        -100.0f64..100.0,
        -100.0f64..100.0,
        prop_oneof![Just(0.0), Just(1.0)],
    )
        .prop_map(|(x, y, z, w)| DVec4::new(x, y, z, w))
}

/// `|P.X'|` is bounded by a few roundings of `|P|_1^2 |L|_inf |X|_inf` (independent of w').
fn plane_residual_bound(p: DVec4, l: DVec4, x: DVec4, eps: f64) -> f64 {
    32.0 * eps * l1(p) * l1(p) * linf(l) * linf(x)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, ..ProptestConfig::default() })]

    #[test]
    fn image_lies_on_the_plane(p in plane(), l in light(), x in point()) {
        prop_assume!(dot4_f64(p, l).abs() > 1e-6);
        let s = shadow_matrix_f64(p, l);
        for img in [s * x, project_f64(p, l, x)] {
            prop_assert!(dot4_f64(p, img).abs() <= plane_residual_bound(p, l, x, EPS64), "{img}");
        }
        // The f32 matrix, as GL multiplies it.
        let (pf, lf, xf) = (p.as_vec4(), l.as_vec4(), x.as_vec4());
        let img = (shadow_matrix(pf, lf) * xf).as_dvec4();
        prop_assert!(dot4_f64(p, img).abs() <= plane_residual_bound(p, l, x, EPS32) * 4.0, "{img}");
        let img = project(pf, lf, xf).as_dvec4();
        prop_assert!(dot4_f64(p, img).abs() <= plane_residual_bound(p, l, x, EPS32) * 4.0, "{img}");
        // Dehomogenised (finite images only): |P.(X'/w')| relative to the image's size.
        let oriented = orient_plane_f64(p, l).unwrap();
        let img = shadow_matrix_f64(oriented, l) * x;
        if img.w > 1e-9 * linf(img) {
            let y = img / img.w;
            prop_assert!(dot4_f64(p, y).abs() <= 1e-10 * l1(p) * linf(y).max(1.0));
        }
    }

    #[test]
    fn light_vertex_and_image_are_collinear(p in plane(), l in light(), x in point()) {
        let o = orient_plane_f64(p, l);
        prop_assume!(o.is_some());
        let img = shadow_matrix_f64(o.unwrap(), l) * x;
        // X' is a combination of X and L: the 4x3 matrix [X L X'] has rank <= 2,
        // i.e. X' minus its least-squares fit in span(X, L) vanishes.
        let (a, b) = (x, l);
        let (aa, ab, bb) = (a.dot(a), a.dot(b), b.dot(b));
        let det = aa * bb - ab * ab;
        prop_assume!(det > 1e-6 * aa * bb);
        let (ra, rb) = (img.dot(a), img.dot(b));
        let ca = (ra * bb - rb * ab) / det;
        let cb = (rb * aa - ra * ab) / det;
        let residual = img - a * ca - b * cb;
        let scale = l1(p) * linf(l) * linf(x) * (aa * bb / det);
        prop_assert!(linf(residual) <= 1e-9 * scale, "{residual} vs {scale}");
        // For point lights with a finite image: Y - L parallel to X - L.
        if l.w == 1.0 && img.w > 1e-6 * linf(img) {
            let y = (img / img.w).truncate();
            let (u, v) = (y - l.truncate(), x.truncate() - l.truncate());
            prop_assert!(u.cross(v).length() <= 1e-9 * u.length() * v.length() + 1e-12);
        }
    }

    #[test]
    fn plane_points_are_fixed_up_to_p_dot_l(p in plane(), l in light(), y in point()) {
        let n = p.truncate();
        // Orthogonal projection of y onto the plane.
        let x3 = y.truncate() - n * (dot4_f64(p, y) / n.dot(n));
        let x = x3.extend(1.0);
        let d = dot4_f64(p, l);
        let sx = shadow_matrix_f64(p, l) * x;
        let bound = 64.0 * EPS64 * l1(p) * linf(l) * linf(x) * (1.0 + l1(p) * linf(y) / n.length());
        prop_assert!(linf(sx - x * d) <= bound, "{} > {bound}", linf(sx - x * d));
    }

    #[test]
    fn s_annihilates_the_light(p in plane(), l in light()) {
        let s = shadow_matrix_f64(p, l);
        prop_assert!(linf(s * l) <= 16.0 * EPS64 * l1(p) * linf(l) * linf(l));
        let sf = shadow_matrix(p.as_vec4(), l.as_vec4());
        let r = (sf * l.as_vec4()).as_dvec4();
        prop_assert!(linf(r) <= 16.0 * EPS32 * l1(p) * linf(l) * linf(l));
    }

    #[test]
    fn s_squared_is_p_dot_l_times_s(p in plane(), l in light()) {
        let s = shadow_matrix_f64(p, l);
        let d = dot4_f64(p, l);
        let diff = s * s - s * d;
        let bound = 64.0 * EPS64 * (l1(p) * linf(l)).powi(2);
        for c in 0..4 {
            prop_assert!(linf(diff.col(c)) <= bound);
        }
    }

    #[test]
    fn directional_light_is_a_parallel_projection(
        p in plane(),
        dir in (-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0),
        xs in prop::collection::vec(point(), 2..6),
    ) {
        let l = DVec3::new(dir.0, dir.1, dir.2).extend(0.0);
        let o = orient_plane_f64(p, l);
        prop_assume!(o.is_some() && dot4_f64(p, l).abs() > 1e-3 * l1(p) * linf(l));
        let s = shadow_matrix_f64(o.unwrap(), l);
        for x in xs {
            let img = s * x;
            // w' = P.L > 0 for every vertex: never at infinity, never clipped.
            prop_assert!(img.w > 0.0);
            let moved = (img / img.w).truncate() - x.truncate();
            let dir = l.truncate();
            prop_assert!(
                moved.cross(dir).length() <= 1e-9 * (moved.length() + linf(x)) * dir.length(),
                "{moved} not along {dir}"
            );
        }
    }

    #[test]
    fn orientation_makes_p_dot_l_positive_and_keeps_the_image(p in plane(), l in light(), x in point()) {
        let (pf, lf) = (p.as_vec4(), l.as_vec4());
        match (orient_plane(pf, lf), orient_plane(-pf, lf)) {
            (Some(a), Some(b)) => {
                prop_assert_eq!(a, b);
                prop_assert!(illume_shadow::dot4(a, lf) > 0.0);
                let xf = x.as_vec4();
                prop_assert_eq!(shadow_matrix(a, lf) * xf, shadow_matrix(b, lf) * xf);
                // The unoriented matrix of the other sign is exactly -S: every w flips.
                let flipped = if a == pf { -pf } else { pf };
                prop_assert_eq!(shadow_matrix(flipped, lf), -shadow_matrix(a, lf));
            }
            (None, None) => prop_assert_eq!(illume_shadow::dot4(pf, lf), 0.0),
            _ => prop_assert!(false, "orientation depends on the sign"),
        }
    }
}

#[test]
fn f32_and_f64_agree_on_an_ordinary_scene() {
    let p = Vec4::new(0.0, 1.0, 0.0, 0.0);
    let l = Vec4::new(-3.0, 8.0, 2.0, 1.0);
    let s32 = shadow_matrix(p, l).as_dmat4();
    let s64 = shadow_matrix_f64(p.as_dvec4(), l.as_dvec4());
    assert_eq!(s32, s64);
}
