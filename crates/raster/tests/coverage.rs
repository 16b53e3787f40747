//! Coverage: the tie rule, zero area, culling, watertightness.

mod common;

use common::{count, coverage, covered, verts};
use illume_math::Vec4;
use illume_raster::reference::draw;
use illume_raster::{CullFace, DrawState, Framebuffer, Vertex};
use proptest::prelude::*;

const W: u32 = 16;
const H: u32 = 16;

#[test]
fn left_edge_owns_centres_on_it() {
    // Vertical edge x = 4.5 through the centres of column 4, interior to its right.
    let v = verts(W, H, &[(4.5, 0.0), (12.0, 8.0), (4.5, 16.0)]);
    let fb = coverage(W, H, &v, &[[0, 1, 2]]);
    assert!(covered(&fb, 4, 8));
    assert!(!covered(&fb, 3, 8));
    assert!(covered(&fb, 4, 1));
}

#[test]
fn right_edge_does_not_own_centres_on_it() {
    let v = verts(W, H, &[(11.5, 0.0), (11.5, 16.0), (4.0, 8.0)]);
    let fb = coverage(W, H, &v, &[[0, 1, 2]]);
    assert!(!covered(&fb, 11, 8));
    assert!(covered(&fb, 10, 8));
}

#[test]
fn bottom_edge_owns_centres_on_it() {
    let v = verts(W, H, &[(0.0, 4.5), (16.0, 4.5), (8.0, 12.0)]);
    let fb = coverage(W, H, &v, &[[0, 1, 2]]);
    assert!(covered(&fb, 8, 4));
    assert!(!covered(&fb, 8, 3));
}

#[test]
fn top_edge_does_not_own_centres_on_it() {
    let v = verts(W, H, &[(0.0, 11.5), (8.0, 4.0), (16.0, 11.5)]);
    let fb = coverage(W, H, &v, &[[0, 1, 2]]);
    assert!(!covered(&fb, 8, 11));
    assert!(covered(&fb, 8, 10));
}

#[test]
fn tie_rule_does_not_depend_on_winding() {
    // The same triangles wound clockwise: same pixels.
    for pts in [
        [(4.5, 0.0), (12.0, 8.0), (4.5, 16.0)],
        [(11.5, 0.0), (11.5, 16.0), (4.0, 8.0)],
        [(0.0, 4.5), (16.0, 4.5), (8.0, 12.0)],
        [(0.0, 11.5), (8.0, 4.0), (16.0, 11.5)],
    ] {
        let v = verts(W, H, &pts);
        let ccw = coverage(W, H, &v, &[[0, 1, 2]]);
        let cw = coverage(W, H, &v, &[[0, 2, 1]]);
        assert_eq!(ccw.stencil(), cw.stencil());
    }
}

#[test]
fn square_on_pixel_centres_follows_bottom_left_rule() {
    // Corners on centres (4.5, 4.5) .. (8.5, 8.5): columns 4..=7 and rows 4..=7 exactly.
    let v = verts(W, H, &[(4.5, 4.5), (8.5, 4.5), (8.5, 8.5), (4.5, 8.5)]);
    for tris in [[[0, 1, 2], [0, 2, 3]], [[0, 1, 3], [1, 2, 3]]] {
        let fb = coverage(W, H, &v, &tris);
        for y in 0..H {
            for x in 0..W {
                let inside = (4..8).contains(&x) && (4..8).contains(&y);
                assert_eq!(
                    fb.stencil_at(x, y),
                    Some(u8::from(inside)),
                    "pixel ({x}, {y})"
                );
            }
        }
    }
}

#[test]
fn vertex_on_a_centre_is_covered_once_by_a_fan_around_it() {
    // Eight triangles around the centre (8.5, 8.5): that pixel exactly once.
    let mut pts = vec![(8.5, 8.5)];
    for k in 0..8 {
        let a = k as f32 * std::f32::consts::FRAC_PI_4;
        pts.push((8.5 + 5.0 * a.cos(), 8.5 + 5.0 * a.sin()));
    }
    let v = verts(W, H, &pts);
    let tris: Vec<[u32; 3]> = (0..8).map(|k| [0, 1 + k, 1 + (k + 1) % 8]).collect();
    let fb = coverage(W, H, &v, &tris);
    assert_eq!(fb.stencil_at(8, 8), Some(1));
    assert!(fb.stencil().iter().all(|&s| s <= 1));
}

#[test]
fn zero_snapped_area_is_dropped() {
    // Collinear.
    let v = verts(W, H, &[(1.0, 1.0), (8.0, 8.0), (15.0, 15.0)]);
    assert_eq!(count(&coverage(W, H, &v, &[[0, 1, 2]])), 0);
    // Non-zero float area, but the first two vertices snap to the same point
    // and so the snapped area is 0.
    let v = verts(W, H, &[(4.0, 4.0), (4.001, 4.0), (4.0, 12.0)]);
    assert_eq!(count(&coverage(W, H, &v, &[[0, 1, 2]])), 0);
    // A sliver thinner than 1/256 pixel.
    let v = verts(W, H, &[(0.0, 4.5), (16.0, 4.5), (0.0, 4.501)]);
    assert_eq!(count(&coverage(W, H, &v, &[[0, 1, 2]])), 0);
}

#[test]
fn culling_uses_the_winding() {
    let v = verts(W, H, &[(2.0, 2.0), (14.0, 2.0), (8.0, 14.0)]);
    let draw_with = |cull: CullFace, tri: [u32; 3]| {
        let mut fb = Framebuffer::new(W, H);
        let mut facing = Vec::new();
        draw(
            &mut fb,
            &DrawState {
                cull,
                ..DrawState::default()
            },
            &v,
            &[tri],
            |f| {
                facing.push(f.front_facing);
                Vec4::ONE
            },
        );
        facing
    };
    let ccw = [0, 1, 2];
    let cw = [0, 2, 1];
    let n = draw_with(CullFace::None, ccw).len();
    assert!(n > 0);
    assert!(draw_with(CullFace::None, ccw).iter().all(|&f| f));
    assert!(draw_with(CullFace::None, cw).iter().all(|&f| !f));
    assert_eq!(draw_with(CullFace::None, cw).len(), n);
    assert_eq!(draw_with(CullFace::Back, ccw).len(), n);
    assert!(draw_with(CullFace::Back, cw).is_empty());
    assert!(draw_with(CullFace::Front, ccw).is_empty());
    assert_eq!(draw_with(CullFace::Front, cw).len(), n);
}

#[test]
fn out_of_range_index_drops_only_that_triangle() {
    let v = verts(W, H, &[(2.0, 2.0), (14.0, 2.0), (8.0, 14.0)]);
    let good = coverage(W, H, &v, &[[0, 1, 2]]);
    let mixed = coverage(W, H, &v, &[[0, 1, 3], [0, 1, 2], [u32::MAX, 0, 1]]);
    assert_eq!(good.stencil(), mixed.stencil());
}

/// A jittered grid (cells stay convex: jitter below a fifth of a cell) whose outer ring lies beyond the screen (so clipping is
/// exercised), random diagonals, random windings and random w per vertex.
fn grid_strategy() -> impl Strategy<Value = (Vec<Vertex<()>>, Vec<[u32; 3]>)> {
    let n = 6usize; // vertices per side
    (
        prop::collection::vec((-0.2f32..0.2, -0.2f32..0.2, 0.25f32..4.0), n * n),
        prop::collection::vec(
            (any::<bool>(), any::<bool>(), any::<bool>()),
            (n - 1) * (n - 1),
        ),
    )
        .prop_map(move |(jit, cells)| {
            // Cell size so that the ring at i = 0 and i = n-1 is off-screen.
            let (w, h) = (37.0f32, 29.0f32);
            let step_x = (w + 8.0) / (n - 1) as f32;
            let step_y = (h + 8.0) / (n - 1) as f32;
            let mut vs = Vec::new();
            for j in 0..n {
                for i in 0..n {
                    let (jx, jy, cw) = jit[j * n + i];
                    let border = i == 0 || j == 0 || i == n - 1 || j == n - 1;
                    let (jx, jy) = if border { (0.0, 0.0) } else { (jx, jy) };
                    let x = -4.0 + (i as f32 + jx) * step_x;
                    let y = -4.0 + (j as f32 + jy) * step_y;
                    let ndc = Vec4::new(x / (w / 2.0) - 1.0, y / (h / 2.0) - 1.0, 0.0, 1.0);
                    vs.push(Vertex {
                        clip: ndc * cw,
                        varying: (),
                    });
                }
            }
            let mut tris = Vec::new();
            for j in 0..n - 1 {
                for i in 0..n - 1 {
                    let (diag, flip_a, flip_b) = cells[j * (n - 1) + i];
                    let a = (j * n + i) as u32;
                    let b = a + 1;
                    let c = a + n as u32 + 1;
                    let d = a + n as u32;
                    let (t1, t2) = if diag {
                        ([a, b, c], [a, c, d])
                    } else {
                        ([a, b, d], [b, c, d])
                    };
                    tris.push(if flip_a { [t1[0], t1[2], t1[1]] } else { t1 });
                    tris.push(if flip_b { [t2[0], t2[2], t2[1]] } else { t2 });
                }
            }
            (vs, tris)
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    /// A mesh covering the whole screen, without T-junctions: every pixel exactly once.
    #[test]
    fn grid_covers_every_pixel_exactly_once((vs, tris) in grid_strategy()) {
        let fb = coverage(37, 29, &vs, &tris);
        for (i, &s) in fb.stencil().iter().enumerate() {
            prop_assert_eq!(s, 1, "pixel {}", i);
        }
    }

    /// Two triangulations of one convex polygon cover the same pixels, each at most once.
    #[test]
    fn fans_agree_and_never_overlap(
        n in 3usize..12,
        jitter in prop::collection::vec(-0.2f32..0.2, 12),
        radius in 5.0f32..30.0,
        cx in 20.0f32..44.0,
        cy in 20.0f32..44.0,
        rot in 0.0f32..6.3,
    ) {
        let mut pts = vec![(cx, cy)];
        for (k, j) in jitter.iter().take(n).enumerate() {
            let a = rot + (k as f32 + j) * std::f32::consts::TAU / n as f32;
            pts.push((cx + radius * a.cos(), cy + radius * a.sin()));
        }
        let v = verts(64, 64, &pts);
        let n = n as u32;
        let centre_fan: Vec<[u32; 3]> = (0..n).map(|k| [0, 1 + k, 1 + (k + 1) % n]).collect();
        let edge_fan: Vec<[u32; 3]> = (1..n - 1).map(|k| [1, 1 + k, 2 + k]).collect();
        let a = coverage(64, 64, &v, &centre_fan);
        let b = coverage(64, 64, &v, &edge_fan);
        prop_assert!(a.stencil().iter().all(|&s| s <= 1));
        prop_assert!(b.stencil().iter().all(|&s| s <= 1));
        prop_assert_eq!(a.stencil(), b.stencil());
        prop_assert!(count(&a) > 0);
    }
}
