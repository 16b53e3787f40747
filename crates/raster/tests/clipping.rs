//! Clipping: near plane, behind the eye, huge and non-finite coordinates, provoking vertex.

mod common;

use common::{count, coverage, win};
use illume_math::Vec4;
use illume_raster::reference::{draw, setup};
use illume_raster::{DrawState, Framebuffer, Vertex};

const W: u32 = 32;
const H: u32 = 32;

#[test]
fn near_plane_cuts_the_corner_off() {
    // A = (-1,-1) is in front of the near plane (z_ndc = -2); the cut runs
    // from (0,-1) to (-1,0) in NDC, i.e. window (16,0)-(0,16).
    let v = [
        Vertex {
            clip: Vec4::new(-1.0, -1.0, -2.0, 1.0),
            varying: 0.0f32,
        },
        Vertex {
            clip: Vec4::new(1.0, -1.0, 0.0, 1.0),
            varying: 0.0,
        },
        Vertex {
            clip: Vec4::new(-1.0, 1.0, 0.0, 1.0),
            varying: 0.0,
        },
    ];
    let mut fb = Framebuffer::new(W, H);
    let mut max_z = 0.0f32;
    let mut min_z = 1.0f32;
    draw(
        &mut fb,
        &DrawState {
            depth_test: false,
            ..DrawState::default()
        },
        &v,
        &[[0, 1, 2]],
        |f| {
            max_z = max_z.max(f.z);
            min_z = min_z.min(f.z);
            Vec4::ONE
        },
    );
    for y in 0..H {
        for x in 0..W {
            let (cx, cy) = (x as f32 + 0.5, y as f32 + 0.5);
            let inside_tri = cx + cy < 32.0 - 0.01;
            let beyond_cut = cx + cy > 16.0 + 0.01;
            let drawn = fb.color_at(x, y) == Some([255; 4]);
            if inside_tri && beyond_cut {
                assert!(drawn, "({x}, {y}) should be drawn");
            }
            if !inside_tri || cx + cy < 16.0 - 0.01 {
                assert!(!drawn, "({x}, {y}) should not be drawn");
            }
        }
    }
    assert!(
        min_z >= 0.0 && max_z <= 0.5 + 1e-6,
        "z in [{min_z}, {max_z}]"
    );
}

#[test]
fn behind_the_eye_draws_nothing() {
    // w < 0 everywhere: the same projective points as a visible triangle, yet nothing is drawn.
    let v: Vec<Vertex<()>> = [(-0.5f32, -0.5f32), (0.5, -0.5), (0.0, 0.5)]
        .iter()
        .map(|&(x, y)| Vertex {
            clip: Vec4::new(x, y, 0.0, 1.0) * -2.0,
            varying: (),
        })
        .collect();
    assert_eq!(count(&coverage(W, H, &v, &[[0, 1, 2]])), 0);
    // Straddling w = 0: only the w > 0 part is drawn, and it is not empty.
    let v = [
        Vertex {
            clip: Vec4::new(0.0, -0.5, 0.0, 1.0),
            varying: (),
        },
        Vertex {
            clip: Vec4::new(0.5, 0.5, 0.0, 1.0),
            varying: (),
        },
        Vertex {
            clip: Vec4::new(-0.5, 0.5, 0.0, -1.0),
            varying: (),
        },
    ];
    let n = count(&coverage(W, H, &v, &[[0, 1, 2]]));
    assert!(n > 0 && n < (W * H) as usize, "{n}");
}

fn big_triangle(s: f32) -> [Vertex<Vec4>; 3] {
    [
        Vertex {
            clip: Vec4::new(-s, -s, 0.0, 1.0),
            varying: Vec4::ZERO,
        },
        Vertex {
            clip: Vec4::new(s, -s, 0.0, 1.0),
            varying: Vec4::ONE,
        },
        Vertex {
            clip: Vec4::new(0.0, s, 0.0, 1.0),
            varying: Vec4::ONE,
        },
    ]
}

#[test]
fn large_coordinates_are_clipped_to_the_screen() {
    // 1e4: f32 clipping is still accurate to far below a pixel; the screen is covered once.
    let fb = coverage(W, H, &big_triangle(1e4), &[[0, 1, 2]]);
    assert!(
        fb.stencil().iter().all(|&s| s == 1),
        "every pixel exactly once"
    );
}

#[test]
fn huge_coordinates_are_clipped_without_overflow() {
    // 1e30: Mesa's f32 clipping arithmetic (which we reproduce) loses the
    // intersection points (`-1e30 + 0.5 * 2e30 = 0`, not 1), so only part
    // of the screen is drawn; what matters is no panic, no overflow, each
    // pixel at most once, and finite attributes.
    let v = big_triangle(1e30);
    let fb = coverage(W, H, &v, &[[0, 1, 2]]);
    assert!(fb.stencil().iter().all(|&s| s <= 1));
    assert!(count(&fb) > 0);
    let mut fb = Framebuffer::new(W, H);
    draw(&mut fb, &DrawState::default(), &v, &[[0, 1, 2]], |f| {
        assert!(f.varying.is_finite() && f.z.is_finite());
        f.varying
    });
    // Huge in w too, and f32::MAX: no panic, nothing non-finite reaches the shader.
    let v = [
        Vertex {
            clip: Vec4::new(0.0, 0.0, 0.0, 1e30),
            varying: 0.0f32,
        },
        Vertex {
            clip: Vec4::new(f32::MAX, 0.0, 0.0, 1.0),
            varying: 1.0,
        },
        Vertex {
            clip: Vec4::new(0.0, f32::MAX, 0.0, f32::MIN_POSITIVE),
            varying: 2.0,
        },
    ];
    draw(&mut fb, &DrawState::default(), &v, &[[0, 1, 2]], |f| {
        assert!(f.varying.is_finite() && f.z.is_finite());
        Vec4::ONE
    });
}

#[test]
fn non_finite_vertices_drop_their_triangles_only() {
    let good: Vec<Vertex<()>> = [(2.0, 2.0), (30.0, 2.0), (16.0, 30.0)]
        .iter()
        .map(|&(x, y)| Vertex {
            clip: win(W, H, x, y, 0.0),
            varying: (),
        })
        .collect();
    let reference = coverage(W, H, &good, &[[0, 1, 2]]);
    for bad in [
        Vec4::new(f32::NAN, 0.0, 0.0, 1.0),
        Vec4::new(0.0, 0.0, 0.0, f32::NAN),
        Vec4::new(f32::INFINITY, 0.0, 0.0, 1.0),
        Vec4::new(0.0, f32::NEG_INFINITY, 0.0, 1.0),
        Vec4::new(0.0, 0.0, 0.0, f32::INFINITY),
    ] {
        let mut v = good.clone();
        v.push(Vertex {
            clip: bad,
            varying: (),
        });
        let fb = coverage(W, H, &v, &[[0, 1, 3], [0, 1, 2], [3, 3, 3], [2, 3, 0]]);
        assert_eq!(fb.stencil(), reference.stencil(), "{bad:?}");
    }
}

#[test]
fn vanishing_w_does_not_panic() {
    // w = 0 and a denormal w at the origin: 1/w overflows; such pieces are dropped.
    for w in [0.0f32, 1e-45, -0.0] {
        let v = [
            Vertex {
                clip: Vec4::new(0.0, 0.0, 0.0, w),
                varying: 1.0f32,
            },
            Vertex {
                clip: Vec4::new(1.0, -1.0, 0.0, 1.0),
                varying: 1.0,
            },
            Vertex {
                clip: Vec4::new(1.0, 1.0, 0.0, 1.0),
                varying: 1.0,
            },
        ];
        let mut fb = Framebuffer::new(W, H);
        draw(&mut fb, &DrawState::default(), &v, &[[0, 1, 2]], |f| {
            assert!(f.varying.is_finite());
            Vec4::ONE
        });
    }
}

#[test]
fn provoking_vertex_survives_clipping() {
    // The last vertex is clipped away by the near plane in the first
    // triangle, and by the left plane in the second; it still provokes.
    let cases = [
        [
            Vertex {
                clip: Vec4::new(-0.8, -0.8, 0.0, 1.0),
                varying: 1.0f32,
            },
            Vertex {
                clip: Vec4::new(0.8, -0.8, 0.0, 1.0),
                varying: 2.0,
            },
            Vertex {
                clip: Vec4::new(0.0, 0.8, -3.0, 1.0),
                varying: 3.0,
            },
        ],
        [
            Vertex {
                clip: Vec4::new(0.8, -0.8, 0.0, 1.0),
                varying: 1.0f32,
            },
            Vertex {
                clip: Vec4::new(0.8, 0.8, 0.0, 1.0),
                varying: 2.0,
            },
            Vertex {
                clip: Vec4::new(-5.0, 0.0, 0.0, 1.0),
                varying: 3.0,
            },
        ],
    ];
    for v in cases {
        let tris = setup(W, H, illume_raster::CullFace::None, &v, &[[0, 1, 2]]);
        assert!(tris.len() >= 2, "clipped into a fan, got {}", tris.len());
        let mut fb = Framebuffer::new(W, H);
        let mut n = 0;
        draw(&mut fb, &DrawState::default(), &v, &[[0, 1, 2]], |f| {
            assert_eq!(f.provoking, 3.0);
            assert!(f.varying < 3.0);
            n += 1;
            Vec4::ONE
        });
        assert!(n > 0);
    }
}
