//! The teapot against an independent `f64` evaluation of `data/teapot.txt`,
//! and the freeglut details (copies, fixed normals, triangle order, winding).

use illume_math::{DVec3, Vec3};
use illume_mesh::{Mesh, TEAPOT_DATA, teapot, teapot_ccw};

/// `(patches, points)` of the data file, parsed here independently of the crate.
fn data() -> (Vec<Vec<usize>>, Vec<DVec3>) {
    let mut lines = TEAPOT_DATA
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty());
    let n: usize = lines
        .next()
        .unwrap()
        .strip_prefix("patches ")
        .unwrap()
        .parse()
        .unwrap();
    let patches: Vec<Vec<usize>> = (0..n)
        .map(|_| {
            lines
                .next()
                .unwrap()
                .split_whitespace()
                .map(|t| t.parse().unwrap())
                .collect()
        })
        .collect();
    let m: usize = lines
        .next()
        .unwrap()
        .strip_prefix("points ")
        .unwrap()
        .parse()
        .unwrap();
    let points = (0..m)
        .map(|_| {
            let c: Vec<f64> = lines
                .next()
                .unwrap()
                .split_whitespace()
                .map(|t| t.parse().unwrap())
                .collect();
            DVec3::new(c[0], c[1], c[2])
        })
        .collect();
    (patches, points)
}

/// Cubic Bernstein polynomial `C(3,i) x^i (1-x)^(3-i)` and its derivative.
fn bern(i: usize, x: f64) -> (f64, f64) {
    let c = [1.0, 3.0, 3.0, 1.0][i];
    let v = c * x.powi(i as i32) * (1.0 - x).powi(3 - i as i32);
    let d = c
        * (if i > 0 {
            i as f64 * x.powi(i as i32 - 1) * (1.0 - x).powi(3 - i as i32)
        } else {
            0.0
        } - if i < 3 {
            (3 - i) as f64 * x.powi(i as i32) * (1.0 - x).powi(2 - i as i32)
        } else {
            0.0
        });
    (v, d)
}

/// The 32 grids of the header's recipe in f64: positions and (unfixed) normals.
fn reference(size: f64, n: usize) -> (Vec<DVec3>, Vec<DVec3>) {
    let (patches, points) = data();
    let map = |p: DVec3| DVec3::new(p.x, p.z - 1.575, -p.y) * size / 2.0;
    let (mut pos, mut nrm) = (Vec::new(), Vec::new());
    for (pi, patch) in patches.iter().enumerate() {
        let cp: Vec<DVec3> = patch.iter().map(|&k| map(points[k])).collect();
        let (mut gp, mut gn) = (Vec::new(), Vec::new());
        for r in 0..n {
            for c in 0..n {
                let (u, v) = (r as f64 / (n - 1) as f64, c as f64 / (n - 1) as f64);
                let (mut p, mut du, mut dv) = (DVec3::ZERO, DVec3::ZERO, DVec3::ZERO);
                for i in 0..4 {
                    for j in 0..4 {
                        let (bu, dbu) = bern(i, u);
                        let (bv, dbv) = bern(j, v);
                        p += bu * bv * cp[i * 4 + j];
                        du += dbu * bv * cp[i * 4 + j];
                        dv += bu * dbv * cp[i * 4 + j];
                    }
                }
                gp.push(p);
                gn.push(dv.cross(du).normalize_or_zero());
            }
        }
        let copies: Vec<Box<dyn Fn(DVec3) -> DVec3>> = if pi < 6 {
            vec![
                Box::new(|p| p),
                Box::new(|p: DVec3| DVec3::new(p.z, p.y, -p.x)),
                Box::new(|p: DVec3| DVec3::new(-p.x, p.y, -p.z)),
                Box::new(|p: DVec3| DVec3::new(-p.z, p.y, p.x)),
            ]
        } else {
            vec![
                Box::new(|p| p),
                Box::new(|p: DVec3| DVec3::new(p.x, p.y, -p.z)),
            ]
        };
        for (k, f) in copies.iter().enumerate() {
            for r in 0..n {
                let src = if pi >= 6 && k == 1 { n - 1 - r } else { r };
                for c in 0..n {
                    pos.push(f(gp[src * n + c]));
                    nrm.push(f(gn[src * n + c]));
                }
            }
        }
    }
    (pos, nrm)
}

/// (triangles whose face normal agrees with their vertex normals, non-degenerate triangles).
fn agreeing(m: &Mesh) -> (usize, usize) {
    let mut agree = 0;
    let mut total = 0;
    for (t, tri) in m.triangles.iter().enumerate() {
        let f = m.face_normal(t);
        if f == Vec3::ZERO {
            continue;
        }
        total += 1;
        let n: Vec3 = tri.iter().map(|&i| m.normals[i as usize]).sum();
        agree += usize::from(f.dot(n) > 0.0);
    }
    (agree, total)
}

#[test]
fn counts_and_validity() {
    let m = teapot(1.0, 8);
    assert_eq!(m.positions.len(), 32 * 64);
    assert_eq!(m.normals.len(), 32 * 64);
    assert_eq!(m.triangles.len(), 3136);
    assert_eq!(m.check(), Ok(()));
    for (i, n) in m.normals.iter().enumerate() {
        assert!((n.length() - 1.0).abs() < 1e-5, "normal {i} = {n}");
    }
    let m4 = teapot(1.0, 4);
    assert_eq!(
        (m4.positions.len(), m4.triangles.len()),
        (32 * 16, 32 * 9 * 2)
    );
    assert_eq!(teapot(1.0, 1), Mesh::default());
    assert_eq!(teapot(1.0, 0), Mesh::default());
}

#[test]
fn matches_independent_f64_evaluation() {
    for (size, n) in [(1.0f32, 8usize), (2.5, 8), (0.75, 5)] {
        let m = teapot(size, n as u32);
        let (pos, nrm) = reference(f64::from(size), n);
        assert_eq!(m.positions.len(), pos.len());
        for (k, (p, q)) in m.positions.iter().zip(&pos).enumerate() {
            assert!(
                (p.as_dvec3() - *q).length() < 2e-6 * f64::from(size),
                "vertex {k}: {p} vs {q}"
            );
        }
        let per = n * n;
        for (k, (a, b)) in m.normals.iter().zip(&nrm).enumerate() {
            let (grid, row) = (k / per, (k % per) / n);
            let fixed = row == 0 && ((12..16).contains(&grid) || (20..24).contains(&grid));
            if fixed {
                let y = if grid < 16 { 1.0 } else { -1.0 };
                assert_eq!(*a, Vec3::new(0.0, y, 0.0), "fixed normal {k}");
            } else if *b != DVec3::ZERO {
                assert!(
                    (a.as_dvec3() - *b).length() < 1e-4,
                    "normal {k}: {a} vs {b}"
                );
            }
        }
    }
}

#[test]
fn bounding_box() {
    for size in [1.0f32, 2.5] {
        let (lo, hi) = teapot(size, 8).bounds().unwrap();
        let (pos, _) = reference(f64::from(size), 8);
        let rlo = pos.iter().fold(DVec3::INFINITY, |a, &p| a.min(p));
        let rhi = pos.iter().fold(DVec3::NEG_INFINITY, |a, &p| a.max(p));
        assert!(
            (lo.as_dvec3() - rlo).abs().max_element() < 2e-6,
            "{lo} vs {rlo}"
        );
        assert!(
            (hi.as_dvec3() - rhi).abs().max_element() < 2e-6,
            "{hi} vs {rhi}"
        );
        // Known figures: height 3.15 centred (+-0.7875), body radius 2 -> 1,
        // handle back at data x = -3.0 -> -1.5, spout tip near 3.43 -> 1.717.
        let s = f64::from(size);
        assert!((rlo.y + 0.7875 * s).abs() < 1e-9 && (rhi.y - 0.7875 * s).abs() < 1e-9);
        assert!((rlo.z + s).abs() < 1e-9 && (rhi.z - s).abs() < 1e-9);
        assert!((rlo.x + 1.5 * s).abs() < 1e-9);
        assert!(rhi.x > 1.7 * s && rhi.x < 1.7625 * s);
    }
}

#[test]
fn freeglut_layout_bit_for_bit() {
    let size = 1.5f32;
    let m = teapot(size, 8);
    // Grid 0 vertex 0 is control point 0 of patch 0, data (1.4, 0, 2.4).
    assert_eq!(
        m.positions[0],
        Vec3::new(1.4 * size / 2.0, (2.4 - 1.575) * size / 2.0, 0.0)
    );
    for k in 0..64 {
        let (p, n) = (m.positions[k], m.normals[k]);
        assert_eq!(m.positions[64 + k], Vec3::new(p.z, p.y, -p.x));
        assert_eq!(m.positions[128 + k], Vec3::new(-p.x, p.y, -p.z));
        assert_eq!(m.positions[192 + k], Vec3::new(-p.z, p.y, p.x));
        assert_eq!(m.normals[64 + k], Vec3::new(n.z, n.y, -n.x));
    }
    for r in 0..8 {
        for c in 0..8 {
            let a = m.positions[24 * 64 + r * 8 + c];
            let b = m.positions[25 * 64 + (7 - r) * 8 + c];
            assert_eq!(b, Vec3::new(a.x, a.y, -a.z));
        }
    }
    assert_eq!(&m.triangles[..3], &[[0, 8, 9], [0, 9, 1], [1, 9, 10]]);
    assert_eq!(m.triangles[98], [64, 72, 73]);
}

#[test]
fn winding_is_gluts_clockwise_and_ccw_variant_is_outward() {
    let cw = teapot(1.0, 8);
    let ccw = teapot_ccw(1.0, 8);
    let (agree_cw, total) = agreeing(&cw);
    let (agree_ccw, total_ccw) = agreeing(&ccw);
    assert_eq!(total, total_ccw);
    // Vertex normals point outward; GLUT's triangles are clockwise seen from outside.
    assert!(agree_ccw * 100 >= total * 98, "{agree_ccw} of {total}");
    assert_eq!(agree_cw + agree_ccw, total);
    // Degenerate triangles only at the lid's and bottom's centre points.
    assert!(
        cw.triangles.len() - total <= 2 * 4 * 7,
        "{}",
        cw.triangles.len() - total
    );
    // Same vertices, same provoking vertex.
    assert_eq!(
        (cw.positions.clone(), cw.normals.clone()),
        (ccw.positions.clone(), ccw.normals.clone())
    );
    for (a, b) in cw.triangles.iter().zip(&ccw.triangles) {
        assert_eq!([a[1], a[0], a[2]], *b);
    }
    // Outward normals: on the body (input patches 1, 2 -> grids 4..12) n points away from the y axis.
    for k in 4 * 64..12 * 64 {
        let (p, n) = (cw.positions[k], cw.normals[k]);
        assert!(n.x * p.x + n.z * p.z > 0.0, "vertex {k}: p {p} n {n}");
    }
}
