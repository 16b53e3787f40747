//! Perspective-correct varyings, linear window z, 24-bit depth and GL_LESS.

mod common;

use common::win;
use illume_math::{Vec3, Vec4};
use illume_raster::reference::draw;
use illume_raster::{DrawState, Framebuffer, Vertex, depth24};
use proptest::prelude::*;

/// The f64 reference: window positions from clip coordinates, screen-space
/// barycentrics at the pixel centre, then `sum(l_i a_i / w_i) / sum(l_i / w_i)`.
fn reference(w: u32, h: u32, v: &[Vertex<Vec3>; 3], px: u32, py: u32) -> (Vec3, f64) {
    let win: Vec<(f64, f64, f64, f64)> = v
        .iter()
        .map(|v| {
            let c = v.clip.as_dvec4();
            let (hw, hh) = (f64::from(w) / 2.0, f64::from(h) / 2.0);
            (
                c.x / c.w * hw + hw,
                c.y / c.w * hh + hh,
                c.z / c.w * 0.5 + 0.5,
                c.w,
            )
        })
        .collect();
    let (x, y) = (f64::from(px) + 0.5, f64::from(py) + 0.5);
    let area = |a: (f64, f64), b: (f64, f64), c: (f64, f64)| {
        (b.0 - a.0) * (c.1 - a.1) - (c.0 - a.0) * (b.1 - a.1)
    };
    let p = [
        (win[0].0, win[0].1),
        (win[1].0, win[1].1),
        (win[2].0, win[2].1),
    ];
    let total = area(p[0], p[1], p[2]);
    let l = [
        area((x, y), p[1], p[2]) / total,
        area(p[0], (x, y), p[2]) / total,
        area(p[0], p[1], (x, y)) / total,
    ];
    let q: Vec<f64> = (0..3).map(|i| l[i] / win[i].3).collect();
    let s: f64 = q.iter().sum();
    let mut a = [0.0f64; 3];
    for i in 0..3 {
        let va = v[i].varying.as_dvec3();
        for (k, ak) in a.iter_mut().enumerate() {
            *ak += q[i] / s * va[k];
        }
    }
    let z = l[0] * win[0].2 + l[1] * win[1].2 + l[2] * win[2].2;
    (Vec3::new(a[0] as f32, a[1] as f32, a[2] as f32), z)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    #[test]
    fn varyings_are_perspective_correct(
        pts in prop::collection::vec((2.0f32..62.0, 2.0f32..62.0, -0.9f32..0.9, 0.1f32..10.0), 3),
        cols in prop::collection::vec((0.0f32..1.0, 0.0f32..1.0, 0.0f32..1.0), 3),
    ) {
        let (w, h) = (64, 64);
        let v: [Vertex<Vec3>; 3] = core::array::from_fn(|i| {
            let (x, y, z, cw) = pts[i];
            Vertex { clip: win(w, h, x, y, z) * cw, varying: Vec3::new(cols[i].0, cols[i].1, cols[i].2) }
        });
        let mut fb = Framebuffer::new(w, h);
        let mut n = 0;
        let mut worst = 0.0f32;
        let state = DrawState { depth_test: false, ..DrawState::default() };
        // Window z is llvmpipe's f32 plane from vertex 0 (f32 window positions, f32
        // gradients over the f32 area), so its error against this f64 reference grows with
        // how thin the triangle is: 1e-5 times the area's condition number
        // `(|dx01 dy20| + |dy01 dx20|) / |dx01 dy20 - dy01 dx20|` (1 for a right triangle).
        let p: Vec<(f64, f64)> = v
            .iter()
            .map(|v| (f64::from(v.clip.x / v.clip.w), f64::from(v.clip.y / v.clip.w)))
            .collect();
        let (dx01, dy01) = (p[0].0 - p[1].0, p[0].1 - p[1].1);
        let (dx20, dy20) = (p[2].0 - p[0].0, p[2].1 - p[0].1);
        let cond = ((dx01 * dy20).abs() + (dy01 * dx20).abs()) / (dx01 * dy20 - dy01 * dx20).abs();
        let z_tolerance = 1e-5 * cond.max(1.0);
        draw(&mut fb, &state, &v, &[[0, 1, 2]], |f| {
            let (want, z) = reference(w, h, &v, f.x, f.y);
            // Pixels on the snapped but not the float triangle extrapolate a little.
            worst = worst.max((f.varying - want).abs().max_element());
            assert!((f64::from(f.z) - z).abs() < z_tolerance, "z {} vs {z} (tolerance {z_tolerance})", f.z);
            n += 1;
            f.varying.extend(1.0)
        });
        prop_assert!(worst < 2e-4, "worst error {} over {} fragments", worst, n);
        // A triangle of some size must have produced fragments.
        let p: Vec<(f32, f32)> = v.iter().map(|v| (v.clip.x / v.clip.w, v.clip.y / v.clip.w)).collect();
        let area_px = ((p[1].0 - p[0].0) * (p[2].1 - p[0].1) - (p[2].0 - p[0].0) * (p[1].1 - p[0].1)).abs() * 32.0 * 32.0 / 2.0;
        prop_assert!(area_px < 50.0 || n > 0, "area {} px but no fragment", area_px);
    }
}

#[test]
fn perspective_correct_differs_from_screen_linear() {
    // One vertex far away (w = 8): the perspective-correct midpoint differs from the affine one.
    let (w, h) = (32, 32);
    let v = [
        Vertex {
            clip: win(w, h, 0.0, 0.0, 0.0),
            varying: 0.0f32,
        },
        Vertex {
            clip: win(w, h, 32.0, 0.0, 0.0) * 8.0,
            varying: 1.0,
        },
        Vertex {
            clip: win(w, h, 0.0, 32.0, 0.0),
            varying: 0.0,
        },
    ];
    let mut fb = Framebuffer::new(w, h);
    let mut seen = None;
    draw(&mut fb, &DrawState::default(), &v, &[[0, 1, 2]], |f| {
        if (f.x, f.y) == (15, 0) {
            seen = Some(f.varying);
        }
        Vec4::ONE
    });
    // Centre (15.5, 0.5): l1 = 15.5/32, l0 + l2 = 1 - l1; perspective: (l1/8) / (l1/8 + l0 + l2).
    let l1 = 15.5f64 / 32.0;
    let want = (l1 / 8.0) / (l1 / 8.0 + (1.0 - l1));
    let got = f64::from(seen.expect("pixel (15, 0) drawn"));
    assert!((got - want).abs() < 1e-6, "{got} vs {want}");
    assert!((got - l1).abs() > 0.3);
}

#[test]
fn depth_is_quantised_to_24_bits() {
    for z_ndc in [-1.0f32, -0.5, 0.0, 0.123_456_7, 0.999_999, 1.0] {
        let (w, h) = (4, 4);
        let quad: Vec<Vertex<()>> = [(0.0, 0.0), (4.0, 0.0), (4.0, 4.0), (0.0, 4.0)]
            .iter()
            .map(|&(x, y)| Vertex {
                clip: win(w, h, x, y, z_ndc),
                varying: (),
            })
            .collect();
        let mut fb = Framebuffer::new(w, h);
        draw(
            &mut fb,
            &DrawState::default(),
            &quad,
            &[[0, 1, 2], [0, 2, 3]],
            |_| Vec4::ONE,
        );
        let z_w = z_ndc * 0.5 + 0.5;
        let want = (f64::from(z_w) * 16_777_215.0).round_ties_even() as u32;
        if z_ndc < 1.0 {
            assert!(
                fb.depth().iter().all(|&d| d == want),
                "z_ndc {z_ndc}: {:?} vs {want}",
                fb.depth()
            );
            assert_eq!(depth24(z_w), want);
        } else {
            // z_w = 1 equals the cleared depth: GL_LESS fails, nothing is drawn.
            assert!(fb.color().iter().all(|&c| c == [0; 4]));
        }
    }
}

fn quad_at(z_ndc: f32) -> Vec<Vertex<()>> {
    [(0.0, 0.0), (8.0, 0.0), (8.0, 8.0), (0.0, 8.0)]
        .iter()
        .map(|&(x, y)| Vertex {
            clip: win(8, 8, x, y, z_ndc),
            varying: (),
        })
        .collect()
}

#[test]
fn gl_less_rejects_equal_depth_and_accepts_nearer() {
    let tris = [[0, 1, 2], [0, 2, 3]];
    let mut fb = Framebuffer::new(8, 8);
    let red = Vec4::new(1.0, 0.0, 0.0, 1.0);
    let green = Vec4::new(0.0, 1.0, 0.0, 1.0);
    let blue = Vec4::new(0.0, 0.0, 1.0, 1.0);
    draw(
        &mut fb,
        &DrawState::default(),
        &quad_at(0.25),
        &tris,
        |_| red,
    );
    // Same depth: rejected.
    draw(
        &mut fb,
        &DrawState::default(),
        &quad_at(0.25),
        &tris,
        |_| green,
    );
    assert!(fb.color().iter().all(|&c| c == [255, 0, 0, 255]));
    // Farther: rejected; nearer by one 24-bit step: accepted.
    draw(&mut fb, &DrawState::default(), &quad_at(0.3), &tris, |_| {
        green
    });
    assert!(fb.color().iter().all(|&c| c == [255, 0, 0, 255]));
    let d = fb.depth()[0];
    let nearer = ((d - 1) as f32 / 16_777_215.0) * 2.0 - 1.0;
    draw(
        &mut fb,
        &DrawState::default(),
        &quad_at(nearer),
        &tris,
        |_| blue,
    );
    assert!(fb.color().iter().all(|&c| c == [0, 0, 255, 255]));
    assert!(fb.depth().iter().all(|&x| x < d));
}

#[test]
fn depth_test_and_depth_write_switches() {
    let tris = [[0, 1, 2], [0, 2, 3]];
    let mut fb = Framebuffer::new(8, 8);
    let no_write = DrawState {
        depth_write: false,
        ..DrawState::default()
    };
    draw(&mut fb, &no_write, &quad_at(0.0), &tris, |_| Vec4::ONE);
    assert!(fb.depth().iter().all(|&d| d == illume_raster::DEPTH_MAX));
    assert!(fb.color().iter().all(|&c| c == [255; 4]));
    draw(&mut fb, &DrawState::default(), &quad_at(0.0), &tris, |_| {
        Vec4::ONE
    });
    let d = fb.depth()[0];
    // Depth test off: farther fragments draw, and the depth buffer is not written.
    let off = DrawState {
        depth_test: false,
        ..DrawState::default()
    };
    draw(&mut fb, &off, &quad_at(0.5), &tris, |_| {
        Vec4::new(0.0, 0.0, 0.0, 1.0)
    });
    assert!(fb.color().iter().all(|&c| c == [0, 0, 0, 255]));
    assert!(fb.depth().iter().all(|&x| x == d));
    // Colour writes off: depth still written.
    let no_colour = DrawState {
        color_mask: [false; 4],
        ..DrawState::default()
    };
    draw(&mut fb, &no_colour, &quad_at(-0.5), &tris, |_| Vec4::ONE);
    assert!(fb.color().iter().all(|&c| c == [0, 0, 0, 255]));
    assert!(fb.depth().iter().all(|&x| x < d));
}
