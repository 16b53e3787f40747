//! Points and lines of width 1: the diamond-exit rule, clipping, attributes, the
//! per-fragment path, and totality on degenerate input (no Mesa needed; xtask's
//! `lines_probe` compares them with llvmpipe).

mod common;

use common::{count, counting, covered};
use illume_math::Vec4;
use illume_raster::{
    DrawState, Framebuffer, Rect, StencilFunc, StencilOp, StencilState, Vertex, draw_lines,
    draw_points,
};
use proptest::prelude::*;

/// A vertex at GL window `(x, y)` of a `w` x `h` framebuffer, NDC depth `z`, clip `cw`.
fn at(w: u32, h: u32, x: f32, y: f32, z: f32, cw: f32, c: Vec4) -> Vertex<Vec4> {
    let (hw, hh) = (w as f32 / 2.0, h as f32 / 2.0);
    Vertex {
        clip: Vec4::new((x / hw - 1.0) * cw, (y / hh - 1.0) * cw, z * cw, cw),
        varying: c,
    }
}

fn win(w: u32, h: u32, x: f32, y: f32) -> Vertex<Vec4> {
    at(w, h, x, y, 0.0, 1.0, Vec4::ONE)
}

/// Stencil counts after drawing `segments` over `verts` with [`counting`].
fn line_counts(w: u32, h: u32, verts: &[Vertex<Vec4>], segments: &[[u32; 2]]) -> Framebuffer {
    let mut fb = Framebuffer::new(w, h);
    draw_lines(&mut fb, &counting(), verts, segments, |_| Vec4::ONE);
    fb
}

fn pixels(fb: &Framebuffer) -> Vec<(u32, u32)> {
    let mut out = Vec::new();
    for y in 0..fb.height() {
        for x in 0..fb.width() {
            if covered(fb, x, y) {
                out.push((x, y));
            }
        }
    }
    out
}

#[test]
fn horizontal_centre_to_centre_draws_the_start_not_the_end() {
    let v = [win(16, 8, 2.5, 3.5), win(16, 8, 9.5, 3.5)];
    let fb = line_counts(16, 8, &v, &[[0, 1]]);
    assert_eq!(pixels(&fb), (2..9).map(|x| (x, 3)).collect::<Vec<_>>());
    // Reversed: the other end is drawn instead.
    let fb = line_counts(16, 8, &v, &[[1, 0]]);
    assert_eq!(pixels(&fb), (3..10).map(|x| (x, 3)).collect::<Vec<_>>());
}

#[test]
fn vertical_and_diagonal_centre_to_centre() {
    let v = [win(8, 16, 4.5, 1.5), win(8, 16, 4.5, 12.5)];
    let fb = line_counts(8, 16, &v, &[[0, 1]]);
    assert_eq!(pixels(&fb), (1..12).map(|y| (4, y)).collect::<Vec<_>>());
    let v = [win(16, 16, 1.5, 1.5), win(16, 16, 9.5, 9.5)];
    let fb = line_counts(16, 16, &v, &[[0, 1]]);
    assert_eq!(pixels(&fb), (1..9).map(|k| (k, k)).collect::<Vec<_>>());
}

#[test]
fn zero_length_segments_and_ones_that_never_leave_a_diamond_draw_nothing() {
    let v = [
        win(8, 8, 3.5, 3.5),
        win(8, 8, 3.5, 3.5),
        win(8, 8, 3.6, 3.55),
    ];
    assert_eq!(count(&line_counts(8, 8, &v, &[[0, 1]])), 0);
    // Both ends inside the diamond of pixel (3, 3): the segment never leaves it, so
    // GL's diamond exit draws nothing, in either direction (and
    // llvmpipe's quad for it holds no pixel centre).
    assert_eq!(count(&line_counts(8, 8, &v, &[[0, 2]])), 0);
    assert_eq!(count(&line_counts(8, 8, &v, &[[2, 0]])), 0);
    // Leaving it draws it: to (4.1, 3.5), outside the diamond.
    let v = [win(8, 8, 3.5, 3.5), win(8, 8, 4.1, 3.5)];
    assert_eq!(pixels(&line_counts(8, 8, &v, &[[0, 1]])), [(3, 3)]);
}

#[test]
fn a_row_crossing_the_whole_viewport_is_clipped_and_covered_once() {
    for cw in [1.0, 0.5, 3.0] {
        let v = [
            at(32, 8, -100.25, 4.5, 0.0, cw, Vec4::ONE),
            at(32, 8, 140.75, 4.5, 0.0, cw, Vec4::ONE),
        ];
        let fb = line_counts(32, 8, &v, &[[0, 1]]);
        assert_eq!(
            pixels(&fb),
            (0..32).map(|x| (x, 4)).collect::<Vec<_>>(),
            "w {cw}"
        );
    }
}

#[test]
fn segments_entirely_outside_one_plane_or_behind_the_eye_draw_nothing() {
    let far = [
        at(8, 8, 1.5, 1.5, 1.5, 1.0, Vec4::ONE),
        at(8, 8, 6.5, 5.5, 1.2, 1.0, Vec4::ONE),
    ];
    assert_eq!(count(&line_counts(8, 8, &far, &[[0, 1]])), 0);
    let left = [win(8, 8, -3.0, 1.5), win(8, 8, -0.5, 7.5)];
    assert_eq!(count(&line_counts(8, 8, &left, &[[0, 1]])), 0);
    let mut behind = [win(8, 8, 1.5, 1.5), win(8, 8, 6.5, 5.5)];
    for v in &mut behind {
        v.clip = -v.clip;
    }
    assert_eq!(count(&line_counts(8, 8, &behind, &[[0, 1]])), 0);
}

#[test]
fn a_segment_through_the_near_plane_keeps_its_front_part() {
    // From z_ndc = 0 to z_ndc = -3 (in front of near): the near plane cuts it at a third.
    let v = [
        at(32, 4, 2.5, 1.5, 0.0, 1.0, Vec4::ONE),
        at(32, 4, 29.5, 1.5, -3.0, 1.0, Vec4::ONE),
    ];
    let got = pixels(&line_counts(32, 4, &v, &[[0, 1]]));
    // x = 2.5 + 27 / 3 = 11.5: columns 2..=11 (the clipped end is at a pixel centre
    // inside its diamond, so its pixel is not drawn: 2..11), give or take the rounding.
    let xs: Vec<u32> = got.iter().map(|p| p.0).collect();
    assert!(
        xs.first() == Some(&2) && (10..=11).contains(xs.last().unwrap()),
        "{xs:?}"
    );
    assert!(got.iter().all(|p| p.1 == 1));
}

#[test]
fn colours_are_linear_along_the_major_axis_at_w_1() {
    let (a, b) = (Vec4::new(0.0, 1.0, 0.2, 1.0), Vec4::new(1.0, 0.0, 0.6, 1.0));
    let v = [
        at(64, 8, 3.5, 2.25, 0.0, 1.0, a),
        at(64, 8, 59.5, 5.75, 0.0, 1.0, b),
    ];
    let mut seen = 0;
    let mut fb = Framebuffer::new(64, 8);
    draw_lines(&mut fb, &counting(), &v, &[[0, 1]], |f| {
        let t = (f.x as f32 + 0.5 - 3.5) / 56.0;
        let want = a + (b - a) * t;
        assert!(
            (f.varying - want).abs().max_element() < 1e-5,
            "{f:?} want {want}"
        );
        assert_eq!(f.provoking, b);
        assert!(f.front_facing);
        seen += 1;
        Vec4::ONE
    });
    assert_eq!(seen, 56);
}

#[test]
fn colours_are_perspective_correct() {
    // Ends at w = 1 and w = 4: the colour at screen fraction s is
    // (s c1 / w1 + (1 - s) c0 / w0) / (s / w1 + (1 - s) / w0).
    let (c0, c1) = (Vec4::ZERO, Vec4::ONE);
    let (w0, w1) = (1.0f32, 4.0f32);
    let v = [
        at(64, 4, 0.5, 1.5, 0.0, w0, c0),
        at(64, 4, 63.5, 1.5, 0.5, w1, c1),
    ];
    let mut fb = Framebuffer::new(64, 4);
    let mut n = 0;
    draw_lines(&mut fb, &counting(), &v, &[[0, 1]], |f| {
        let s = (f.x as f32 + 0.5 - 0.5) / 63.0;
        let want = (s / w1) / (s / w1 + (1.0 - s) / w0);
        assert!(
            (f.varying.x - want).abs() < 2e-6,
            "x {} got {} want {want}",
            f.x,
            f.varying.x
        );
        // Window z is linear in screen space: from 0.5 to 0.75.
        assert!((f.z - (0.5 + 0.25 * s)).abs() < 1e-6);
        n += 1;
        Vec4::ONE
    });
    assert_eq!(n, 63);
}

#[test]
fn the_per_fragment_path_is_the_triangles_one() {
    let v = [win(16, 4, 0.5, 1.5), win(16, 4, 12.5, 1.5)];
    // Depth: the same segment twice with GL_LESS draws once.
    let mut fb = Framebuffer::new(16, 4);
    let mut calls = 0;
    for _ in 0..2 {
        draw_lines(&mut fb, &DrawState::default(), &v, &[[0, 1]], |f| {
            calls += 1;
            f.varying
        });
    }
    assert_eq!(calls, 12);
    assert_eq!(fb.depth_at(3, 1), Some(8_388_608));
    // Scissor.
    let mut fb = Framebuffer::new(16, 4);
    let state = DrawState {
        scissor: Some(Rect::new(4, 0, 8, 4)),
        ..counting()
    };
    draw_lines(&mut fb, &state, &v, &[[0, 1]], |_| Vec4::ONE);
    assert_eq!(pixels(&fb), (4..8).map(|x| (x, 1)).collect::<Vec<_>>());
    // Stencil test: only where the stencil is 1.
    let mut fb = Framebuffer::new(16, 4);
    draw_points(&mut fb, &counting(), &[win(16, 4, 5.5, 1.5)], &[0], |_| {
        Vec4::ONE
    });
    let state = DrawState {
        depth_test: false,
        stencil: Some(StencilState {
            func: StencilFunc::Equal,
            reference: 1,
            depth_pass: StencilOp::Keep,
            ..StencilState::default()
        }),
        ..DrawState::default()
    };
    draw_lines(&mut fb, &state, &v, &[[0, 1]], |_| {
        Vec4::new(1.0, 0.0, 0.0, 1.0)
    });
    let red: Vec<u32> = (0..16)
        .filter(|&x| fb.color_at(x, 1) == Some([255, 0, 0, 255]))
        .collect();
    assert_eq!(red, [5]);
    // Blending and colour writes.
    let mut fb = Framebuffer::new(16, 4);
    fb.clear(Vec4::new(0.0, 0.0, 1.0, 1.0));
    let state = DrawState {
        blend: Some(illume_raster::BlendFunc::SRC_ALPHA),
        depth_test: false,
        ..DrawState::default()
    };
    draw_lines(&mut fb, &state, &v, &[[0, 1]], |_| {
        Vec4::new(1.0, 0.0, 0.0, 0.5)
    });
    // Alpha blends too: 0.5 * 128 + 255 * 127 / 255.
    assert_eq!(fb.color_at(2, 1), Some([128, 0, 127, 191]));
    let state = DrawState {
        color_mask: [false; 4],
        ..DrawState::default()
    };
    draw_lines(&mut fb, &state, &v, &[[0, 1]], |_| Vec4::ONE);
    assert_eq!(fb.color_at(2, 1), Some([128, 0, 127, 191]));
    // clear_first clears before drawing.
    let state = DrawState {
        clear_first: Some([9, 9, 9, 9]),
        ..DrawState::default()
    };
    draw_lines(&mut fb, &state, &v, &[[0, 1]], |_| Vec4::ONE);
    assert_eq!(fb.color_at(2, 0), Some([9, 9, 9, 9]));
    assert_eq!(fb.color_at(2, 1), Some([255; 4]));
}

#[test]
fn points_cover_the_floor_pixel_and_are_culled_outside_the_volume() {
    let pts = [
        win(8, 8, 0.0, 0.0),                       // corner: pixel (0, 0)
        win(8, 8, 3.999, 5.001),                   // snapped to (4, 5): pixel (4, 5)
        win(8, 8, 3.99, 5.01),                     // (3, 5)
        win(8, 8, 8.0, 2.5),                       // x_w = W: no pixel
        win(8, 8, 2.5, 8.0),                       // y_w = H: no pixel
        at(8, 8, 6.5, 6.5, 1.5, 1.0, Vec4::ONE),   // beyond far: culled
        at(8, 8, 6.5, 1.5, -0.5, 2.0, Vec4::ONE),  // (6, 1)
        at(8, 8, -0.01, 1.5, 0.0, 1.0, Vec4::ONE), // just left: culled
    ];
    let mut fb = Framebuffer::new(8, 8);
    let mut zs = Vec::new();
    draw_points(
        &mut fb,
        &counting(),
        &pts,
        &[0, 1, 2, 3, 4, 5, 6, 7, 99],
        |f| {
            zs.push(f.z);
            f.varying
        },
    );
    assert_eq!(pixels(&fb), [(0, 0), (6, 1), (3, 5), (4, 5)]);
    assert_eq!(zs, [0.5, 0.5, 0.5, 0.25]);
}

/// A strip through `pts` (GL window coordinates), as `GL_LINE_STRIP` decomposes.
fn strip(w: u32, h: u32, pts: &[(f32, f32)]) -> Framebuffer {
    let verts: Vec<_> = pts.iter().map(|&(x, y)| win(w, h, x, y)).collect();
    let segs: Vec<[u32; 2]> = (1..pts.len() as u32).map(|i| [i - 1, i]).collect();
    line_counts(w, h, &verts, &segs)
}

proptest! {
    /// A strip whose vertices lie inside their pixels' diamonds, heading right with
    /// x-major segments, covers each column from the first vertex's to the last one's
    /// exactly once and nothing else: the shared vertices are drawn once.
    ///
    /// The offsets from the centres are multiples of 1/32 pixel: a vertex less than half
    /// a subpixel (1/512) from its centre snaps onto it, and then llvmpipe's quad can
    /// leave that pixel's centre exactly on its top edge, where the fill rule drops it
    /// (a start 1/2000 above a centre, heading down, loses its pixel).
    #[test]
    fn x_major_strip_covers_each_column_once(
        steps in prop::collection::vec((1u32..12, -1.0f32..1.0), 1..6),
        off in prop::collection::vec((-6i32..=6, -6i32..=6), 7),
        y0 in 20u32..44,
    ) {
        let (mut x, mut y) = (2u32, y0 as i64);
        let mut pts = vec![(x as f32 + 0.5 + off[0].0 as f32 / 32.0, y as f32 + 0.5 + off[0].1 as f32 / 32.0)];
        for (i, &(dx, slope)) in steps.iter().enumerate() {
            x += dx;
            y += (slope * dx as f32).trunc() as i64;
            pts.push((x as f32 + 0.5 + off[i + 1].0 as f32 / 32.0, y as f32 + 0.5 + off[i + 1].1 as f32 / 32.0));
        }
        // A strip leaving the window is cut by clipping: its columns there are empty.
        if pts.iter().any(|&(_, y)| !(1.0..63.0).contains(&y)) {
            return Err(TestCaseError::reject("leaves the window"));
        }
        let fb = strip(64, 64, &pts);
        let mut per_column = [0u32; 64];
        for yy in 0..64 {
            for xx in 0..64 {
                let s = u32::from(fb.stencil_at(xx, yy).unwrap());
                prop_assert!(s <= 1, "pixel ({xx}, {yy}) drawn {s} times, strip {pts:?}");
                per_column[xx as usize] += s;
            }
        }
        for (c, &n) in per_column.iter().enumerate() {
            let want = u32::from((2..x as usize).contains(&c));
            prop_assert_eq!(n, want, "column {} of strip {:?}", c, pts);
        }
    }

    /// The same for y-major strips heading down (toward GL row 0).
    #[test]
    fn y_major_strip_covers_each_row_once(
        steps in prop::collection::vec((1u32..12, -1.0f32..1.0), 1..6),
        off in prop::collection::vec((-6i32..=6, -6i32..=6), 7),
        x0 in 20u32..44,
    ) {
        let (mut x, mut y) = (x0 as i64, 61u32);
        let mut pts = vec![(x as f32 + 0.5 + off[0].0 as f32 / 32.0, y as f32 + 0.5 + off[0].1 as f32 / 32.0)];
        for (i, &(dy, slope)) in steps.iter().enumerate() {
            y -= dy;
            x += (slope * dy as f32).trunc() as i64;
            pts.push((x as f32 + 0.5 + off[i + 1].0 as f32 / 32.0, y as f32 + 0.5 + off[i + 1].1 as f32 / 32.0));
        }
        if pts.iter().any(|&(x, _)| !(1.0..63.0).contains(&x)) {
            return Err(TestCaseError::reject("leaves the window"));
        }
        let fb = strip(64, 64, &pts);
        for yy in 0..64u32 {
            let n: u32 = (0..64).map(|xx| u32::from(fb.stencil_at(xx, yy).unwrap())).sum();
            let want = u32::from(yy > y && yy <= 61);
            prop_assert_eq!(n, want, "row {} of strip {:?}", yy, pts);
        }
    }

    /// Moving a segment by whole pixels moves its pixels (dyadic coordinates, so the
    /// window positions move exactly).
    #[test]
    fn whole_pixel_translation_moves_the_pixels(
        a in (8u32..24, 8u32..24), b in (8u32..24, 8u32..24),
        fa in (0u32..16, 0u32..16), fb_ in (0u32..16, 0u32..16),
        t in (0u32..8, 0u32..8),
    ) {
        let f = |v: u32| v as f32 / 16.0;
        let p = [(a.0 as f32 + f(fa.0), a.1 as f32 + f(fa.1)), (b.0 as f32 + f(fb_.0), b.1 as f32 + f(fb_.1))];
        let q = p.map(|(x, y)| (x + t.0 as f32, y + t.1 as f32));
        let one = pixels(&strip(64, 64, &p));
        let two = pixels(&strip(64, 64, &q));
        let moved: Vec<_> = one.iter().map(|&(x, y)| (x + t.0, y + t.1)).collect();
        let mut two_sorted = two.clone();
        two_sorted.sort_by_key(|&(x, y)| (y, x));
        let mut moved_sorted = moved.clone();
        moved_sorted.sort_by_key(|&(x, y)| (y, x));
        prop_assert_eq!(moved_sorted, two_sorted);
    }

    /// Reversing a segment between pixel centres trades its start pixel for its end
    /// pixel and keeps the rest.
    #[test]
    fn reversing_a_centre_to_centre_segment_swaps_the_end_pixels(
        a in (2u32..30, 2u32..30), b in (2u32..30, 2u32..30),
    ) {
        prop_assume!(a != b);
        let p = [(a.0 as f32 + 0.5, a.1 as f32 + 0.5), (b.0 as f32 + 0.5, b.1 as f32 + 0.5)];
        let fwd = pixels(&strip(32, 32, &p));
        let back = pixels(&strip(32, 32, &[p[1], p[0]]));
        prop_assert!(fwd.contains(&a) && !fwd.contains(&b));
        prop_assert!(back.contains(&b) && !back.contains(&a));
        let inner = |v: &[(u32, u32)]| v.iter().copied().filter(|&q| q != a && q != b).collect::<Vec<_>>();
        // Ties along the way (a line through pixel corners) may resolve differently in
        // the two directions only where the segment passes exactly between two centres.
        let (fi, bi) = (inner(&fwd), inner(&back));
        let dx = a.0.abs_diff(b.0);
        let dy = a.1.abs_diff(b.1);
        let ties = dx == 0 || dy == 0 || dx == dy || (dx.max(dy) % dx.min(dy).max(1) == 0);
        if !ties {
            prop_assert_eq!(fi.len(), bi.len());
        }
        prop_assert_eq!(fwd.len(), dx.max(dy) as usize);
    }

    /// Every path is total: any clip coordinates, NaN and infinities included, draw
    /// without a panic, and whatever is drawn lies in the framebuffer with a finite depth.
    #[test]
    fn any_input_is_total(
        coords in prop::collection::vec(prop_oneof![
            Just(f32::NAN), Just(f32::INFINITY), Just(f32::NEG_INFINITY), Just(f32::MAX),
            Just(-f32::MAX), Just(0.0f32), Just(-0.0f32), Just(f32::MIN_POSITIVE), Just(1e-30f32),
            Just(1e30f32), -4.0f32..4.0, -1.0f32..1.0,
        ], 16),
        segs in prop::collection::vec((0u32..5, 0u32..5), 1..6),
    ) {
        let verts: Vec<Vertex<Vec4>> = coords.chunks_exact(4).map(|c| Vertex {
            clip: Vec4::new(c[0], c[1], c[2], c[3]),
            varying: Vec4::new(c[0], 1.0, 0.5, 1.0),
        }).collect();
        let segments: Vec<[u32; 2]> = segs.iter().map(|&(a, b)| [a, b]).collect();
        let mut fb = Framebuffer::new(16, 16);
        draw_lines(&mut fb, &DrawState::default(), &verts, &segments, |f| {
            assert!(f.x < 16 && f.y < 16 && f.z.is_finite());
            f.varying
        });
        let points: Vec<u32> = segs.iter().map(|s| s.0).collect();
        draw_points(&mut fb, &DrawState::default(), &verts, &points, |f| {
            assert!(f.x < 16 && f.y < 16 && f.z.is_finite());
            f.varying
        });
    }
}

#[test]
fn non_finite_and_out_of_range_input_draws_nothing() {
    let bad = [
        Vec4::new(f32::NAN, 0.0, 0.0, 1.0),
        Vec4::new(0.0, f32::INFINITY, 0.0, 1.0),
        Vec4::new(0.0, 0.0, 0.0, 0.0),
        Vec4::new(0.0, 0.0, 0.0, f32::NAN),
    ];
    for c in bad {
        let verts = [
            Vertex {
                clip: c,
                varying: Vec4::ONE,
            },
            win(8, 8, 4.5, 4.5),
        ];
        let fb = line_counts(8, 8, &verts, &[[0, 0], [2, 1], [u32::MAX, 0]]);
        assert_eq!(count(&fb), 0, "{c}");
        let mut fb = Framebuffer::new(8, 8);
        draw_points(&mut fb, &counting(), &verts, &[0, 2, u32::MAX], |_| {
            Vec4::ONE
        });
        assert_eq!(count(&fb), 0, "{c}");
    }
    // One good end, one NaN end: nothing.
    let verts = [
        Vertex {
            clip: Vec4::new(f32::NAN, 0.0, 0.0, 1.0),
            varying: Vec4::ONE,
        },
        win(8, 8, 4.5, 4.5),
    ];
    assert_eq!(count(&line_counts(8, 8, &verts, &[[0, 1], [1, 0]])), 0);
}
