//! Counts, winding and normals of the analytic shapes and the teapot.

use illume_math::Vec3;
use illume_mesh::{
    Mesh, MeshError, cube, cylinder, dodecahedron, face_normal, icosahedron, octahedron, plane,
    rhombic_dodecahedron, sierpinski_sponge, sphere, tetrahedron, torus,
};

/// Fraction of non-degenerate triangles whose geometric normal agrees with the
/// sum of their vertex normals (counter-clockwise seen from the normal side).
fn agreeing_fraction(m: &Mesh) -> (usize, usize) {
    let mut agree = 0;
    let mut total = 0;
    for (t, tri) in m.triangles.iter().enumerate() {
        let f = m.face_normal(t);
        if f == Vec3::ZERO {
            continue;
        }
        total += 1;
        let n: Vec3 = tri.iter().map(|&i| m.normals[i as usize]).sum();
        if f.dot(n) > 0.0 {
            agree += 1;
        }
    }
    (agree, total)
}

/// Signed volume `sum p0 . (p1 x p2) / 6`: positive for an outward-wound closed surface.
fn signed_volume(m: &Mesh) -> f64 {
    m.triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| m.positions[i as usize].as_dvec3());
            a.dot(b.cross(c)) / 6.0
        })
        .sum()
}

fn assert_unit_normals(m: &Mesh, tol: f32) {
    for (i, n) in m.normals.iter().enumerate() {
        assert!(
            (n.length() - 1.0).abs() <= tol,
            "normal {i} = {n} has length {}",
            n.length()
        );
    }
}

#[test]
fn sphere_layout() {
    let (r, sl, st) = (2.0f32, 12u32, 6u32);
    let m = sphere(r, sl, st);
    assert_eq!(m.positions.len(), (sl * (st - 1) + 2) as usize);
    assert_eq!(m.triangles.len(), (2 * sl * (st - 1)) as usize);
    assert_eq!(m.check(), Ok(()));
    assert_eq!(m.positions[0], Vec3::new(0.0, 0.0, r));
    assert_eq!(*m.positions.last().unwrap(), Vec3::new(0.0, 0.0, -r));
    assert_unit_normals(&m, 1e-6);
    for (p, n) in m.positions.iter().zip(&m.normals) {
        assert!((p.length() - r).abs() < 1e-5);
        assert!((*p / r - *n).length() < 1e-6);
    }
    let (agree, total) = agreeing_fraction(&m);
    assert_eq!((agree, total), (m.triangles.len(), m.triangles.len()));
    // Slices run clockwise seen from +z: vertex 2 is at a negative angle.
    assert!(m.positions[2].y < 0.0);
    let vol = signed_volume(&sphere(1.0, 64, 32));
    assert!(
        (vol - 4.0 / 3.0 * std::f64::consts::PI).abs() < 0.02,
        "{vol}"
    );
}

#[test]
fn sphere_degenerate_parameters() {
    assert_eq!(sphere(1.0, 0, 8), Mesh::default());
    assert_eq!(sphere(1.0, 8, 1), Mesh::default());
    assert_eq!(sphere(1.0, 8, 0), Mesh::default());
    let two = sphere(1.0, 3, 2);
    assert_eq!((two.positions.len(), two.triangles.len()), (5, 6));
    // One slice: every ring is a single point, every strip triangle repeats an index.
    let one = sphere(1.0, 1, 4);
    assert!(one.triangles.is_empty());
    assert_eq!(one.check(), Ok(()));
}

#[test]
fn plane_layout() {
    let m = plane(4.0, 2);
    assert_eq!(m.positions.len(), 9);
    assert_eq!(m.triangles.len(), 8);
    assert_eq!(m.check(), Ok(()));
    assert!(m.normals.iter().all(|&n| n == Vec3::Y));
    let (lo, hi) = m.bounds().unwrap();
    assert_eq!(
        (lo, hi),
        (Vec3::new(-2.0, 0.0, -2.0), Vec3::new(2.0, 0.0, 2.0))
    );
    // Quad [x0,x1]x[z0,z1]: (x0,z0)(x0,z1)(x1,z1) and (x0,z0)(x1,z1)(x1,z0).
    let p = |i: u32| m.positions[i as usize];
    let [a, b, c] = m.triangles[0];
    assert_eq!(
        (p(a), p(b), p(c)),
        (
            Vec3::new(-2., 0., -2.),
            Vec3::new(-2., 0., 0.),
            Vec3::new(0., 0., 0.)
        )
    );
    let [a, b, c] = m.triangles[1];
    assert_eq!(
        (p(a), p(b), p(c)),
        (
            Vec3::new(-2., 0., -2.),
            Vec3::new(0., 0., 0.),
            Vec3::new(0., 0., -2.)
        )
    );
    for t in 0..m.triangles.len() {
        assert_eq!(m.face_normal(t), Vec3::Y);
    }
    // Symmetric coordinates, exact edges, for an awkward size and division count.
    let odd = plane(0.7, 7);
    for k in 0..8 {
        assert_eq!(odd.positions[k].x, -odd.positions[7 - k].x);
    }
    assert_eq!(odd.positions[0].x, -0.35);
    assert_eq!(odd.positions[7].x, 0.35);
    assert_eq!(plane(1.0, 0), Mesh::default());
}

#[test]
fn cube_layout() {
    let m = cube(3.0);
    assert_eq!((m.positions.len(), m.triangles.len()), (24, 12));
    assert_eq!(m.check(), Ok(()));
    for t in 0..12 {
        let n = m.normals[m.triangles[t][0] as usize];
        assert_eq!(m.face_normal(t), n, "triangle {t}");
        for &i in &m.triangles[t] {
            assert_eq!(m.normals[i as usize], n);
            // Every vertex of the face lies on the face's plane at distance size/2.
            assert_eq!(m.positions[i as usize].dot(n), 1.5);
        }
    }
    assert!((signed_volume(&m) - 27.0).abs() < 1e-9);
    assert_eq!(m.normals[0], Vec3::Z);
    assert_eq!(m.normals[23], Vec3::NEG_Z);
}

#[test]
fn torus_layout() {
    let (inner, outer, sides, rings) = (0.3f32, 1.0f32, 10u32, 20u32);
    let m = torus(inner, outer, sides, rings);
    assert_eq!(m.positions.len(), (sides * rings) as usize);
    assert_eq!(m.triangles.len(), (2 * sides * rings) as usize);
    assert_eq!(m.check(), Ok(()));
    assert_unit_normals(&m, 1e-6);
    for (p, n) in m.positions.iter().zip(&m.normals) {
        // The tube centre is the point at distance `outer` from the z axis under p.
        let centre = Vec3::new(p.x, p.y, 0.0).normalize() * outer;
        assert!(((*p - centre).length() - inner).abs() < 1e-5);
        assert!(((*p - centre) / inner - *n).length() < 1e-5);
    }
    let (agree, total) = agreeing_fraction(&m);
    assert_eq!((agree, total), (m.triangles.len(), m.triangles.len()));
    let vol = signed_volume(&torus(0.25, 1.0, 48, 96));
    let exact = 2.0 * std::f64::consts::PI.powi(2) * 0.25f64.powi(2);
    assert!((vol - exact).abs() < 0.01 * exact, "{vol} vs {exact}");
    assert_eq!(torus(0.3, 1.0, 1, 8), Mesh::default());
    assert_eq!(torus(0.3, 1.0, 8, 1), Mesh::default());
}

#[test]
fn face_normal_rules() {
    assert_eq!(face_normal(Vec3::ZERO, Vec3::Y, Vec3::X), Vec3::NEG_Z);
    // Tiny and huge triangles still give unit normals.
    let tiny = face_normal(Vec3::ZERO, Vec3::X * 1e-38, Vec3::Z * 1e-38);
    assert!((tiny - Vec3::NEG_Y).length() < 1e-6, "{tiny}");
    let huge = face_normal(Vec3::ZERO, Vec3::X * 1e38, Vec3::Y * 1e38);
    assert!((huge - Vec3::Z).length() < 1e-6, "{huge}");
    // Degenerate, NaN and infinite input give zero.
    assert_eq!(face_normal(Vec3::ONE, Vec3::ONE, Vec3::ONE), Vec3::ZERO);
    assert_eq!(face_normal(Vec3::ZERO, Vec3::NAN, Vec3::Y), Vec3::ZERO);
    assert_eq!(face_normal(Vec3::ZERO, Vec3::INFINITY, Vec3::Y), Vec3::ZERO);
    // Out-of-range triangles of a mesh give zero too.
    let m = Mesh {
        positions: vec![Vec3::ZERO],
        normals: vec![Vec3::Z],
        triangles: vec![[0, 1, 2]],
    };
    assert_eq!(m.face_normal(0), Vec3::ZERO);
    assert_eq!(m.face_normal(7), Vec3::ZERO);
}

#[test]
fn with_face_normals_unwelds() {
    let s = sphere(1.0, 8, 4);
    let f = s.with_face_normals();
    assert_eq!(f.triangles.len(), s.triangles.len());
    assert_eq!(f.positions.len(), 3 * s.triangles.len());
    assert_eq!(f.check(), Ok(()));
    for (t, tri) in s.triangles.iter().enumerate() {
        let n = s.face_normal(t);
        assert_eq!(
            f.triangles[t],
            [3 * t as u32, 3 * t as u32 + 1, 3 * t as u32 + 2]
        );
        for (k, &i) in tri.iter().enumerate() {
            assert_eq!(f.positions[3 * t + k], s.positions[i as usize]);
            assert_eq!(f.normals[3 * t + k], n);
        }
    }
    // Triangles referring to missing vertices are dropped.
    let bad = Mesh {
        positions: vec![Vec3::ZERO, Vec3::X, Vec3::Y],
        normals: vec![Vec3::Z; 3],
        triangles: vec![[0, 1, 9], [0, 1, 2]],
    };
    let fb = bad.with_face_normals();
    assert_eq!(fb.triangles, vec![[0, 1, 2]]);
    assert_eq!(fb.normals, vec![Vec3::Z; 3]);
}

#[test]
fn check_reports_each_problem() {
    let mut m = cube(1.0);
    m.normals.pop();
    assert_eq!(
        m.check(),
        Err(MeshError::NormalCount {
            positions: 24,
            normals: 23
        })
    );
    let mut m = cube(1.0);
    m.triangles[5][1] = 24;
    assert_eq!(
        m.check(),
        Err(MeshError::IndexOutOfRange {
            triangle: 5,
            index: 24,
            vertices: 24
        })
    );
    let mut m = cube(1.0);
    m.positions[3].y = f32::NAN;
    assert_eq!(
        m.check(),
        Err(MeshError::NonFinite {
            vertex: 3,
            what: "position"
        })
    );
    let mut m = cube(1.0);
    m.normals[4].z = f32::INFINITY;
    let e = m.check().unwrap_err();
    assert_eq!(
        e,
        MeshError::NonFinite {
            vertex: 4,
            what: "normal"
        }
    );
    assert_eq!(e.to_string(), "vertex 4 has a non-finite normal");
    assert_eq!(Mesh::default().check(), Ok(()));
    assert_eq!(Mesh::default().bounds(), None);
}

#[test]
fn cylinder_layout() {
    let (r, h, slices, stacks) = (0.5f32, 2.0f32, 12u32, 4u32);
    let m = cylinder(r, h, slices, stacks);
    assert_eq!(m.positions.len(), (slices * (stacks + 3) + 2) as usize);
    // The caps' fans and two triangles per slice and stack.
    assert_eq!(
        m.triangles.len(),
        (2 * slices + 2 * slices * stacks) as usize
    );
    assert_eq!(m.check(), Ok(()));
    assert_unit_normals(&m, 1e-6);
    for (p, n) in m.positions.iter().zip(&m.normals) {
        if n.z == 0.0 {
            // A side vertex: on the radius, its normal the radial direction.
            assert!((Vec3::new(p.x, p.y, 0.0).length() - r).abs() < 1e-6);
            assert!((Vec3::new(p.x, p.y, 0.0) / r - *n).length() < 1e-6);
        } else {
            // A cap vertex: at z = 0 facing down or at the top facing up.
            let want = if n.z < 0.0 { 0.0 } else { h };
            assert!((p.z - want).abs() < 1e-6, "{p} {n}");
        }
    }
    let (agree, total) = agreeing_fraction(&m);
    assert_eq!(agree, total);
    let vol = signed_volume(&cylinder(1.0, 1.0, 96, 2));
    let exact = 96.0 / 2.0 * (2.0 * std::f64::consts::PI / 96.0).sin();
    assert!((vol - exact).abs() < 1e-5, "{vol} vs {exact}");
    assert_eq!(cylinder(1.0, 1.0, 0, 3), Mesh::default());
    assert_eq!(cylinder(1.0, 1.0, 8, 0), Mesh::default());
}

#[test]
fn polyhedra_enclose_their_volumes() {
    let phi = (1.0 + 5f64.sqrt()) / 2.0;
    // Edge lengths: tetrahedron 2 sqrt 6 / 3, octahedron sqrt 2, dodecahedron 2 / phi,
    // icosahedron 4 / sqrt(10 + 2 sqrt 5); the rhombic dodecahedron's 3-valent corners
    // are a unit cube, and its volume is twice the cube's.
    let a = 2.0 * 6f64.sqrt() / 3.0;
    let e = 2.0 / phi;
    let i = 4.0 / (10.0 + 2.0 * 5f64.sqrt()).sqrt();
    for (m, want) in [
        (tetrahedron(), a.powi(3) / (6.0 * 2f64.sqrt())),
        (octahedron(), 4.0 / 3.0),
        (dodecahedron(), (15.0 + 7.0 * 5f64.sqrt()) / 4.0 * e.powi(3)),
        (icosahedron(), 5.0 * (3.0 + 5f64.sqrt()) / 12.0 * i.powi(3)),
        (rhombic_dodecahedron(), 2.0),
    ] {
        let v = signed_volume(&m);
        assert!((v - want).abs() < 1e-5 * want, "{v} vs {want}");
    }
    // The sponge of n levels: 4^n tetrahedra of scale 2^-n, volume (1/2)^n of level 0.
    let t = signed_volume(&tetrahedron());
    for n in 0..4 {
        let v = signed_volume(&sierpinski_sponge(n, [0.0; 3], 1.0));
        assert!((v - t / 2f64.powi(n)).abs() < 1e-5, "level {n}: {v}");
    }
}
