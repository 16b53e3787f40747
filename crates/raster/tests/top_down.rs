//! A framebuffer stored top row first draws the pixels a bottom-up one does: every draw
//! kind (tiled triangles, the per-pixel reference, lines, points, clears) in every kind
//! of state, on sizes that are not a multiple of the band height.

use illume_math::Vec4;
use illume_math::lanes::LANES;
use illume_raster::reference;
use illume_raster::{
    Bins, BlendFunc, CullFace, DepthFunc, DrawState, Fragment, Framebuffer, Rect, Span, SpanShader,
    StencilFunc, StencilOp, StencilState, Vertex, draw, draw_lines, draw_points, draw_reading,
};
use illume_testkit::Rng;

/// The varying with a term of the pixel's row (so a row drawn in the wrong place shows)
/// and half alpha on back faces (so blending sees both facings).
fn colour(f: &Fragment<Vec4>) -> Vec4 {
    let a = if f.front_facing { 1.0 } else { 0.5 };
    f.varying * Vec4::new(1.0, 1.0, 1.0, a) + Vec4::new(0.0, (f.y % 5) as f32 * 0.1, 0.0, 0.0)
}

/// [`colour`] in lanes, through [`Span::per_fragment`].
struct Lanes;

impl SpanShader<Vec4> for Lanes {
    fn fragment(&self, f: &Fragment<Vec4>) -> Vec4 {
        colour(f)
    }
    fn span(&self, s: &Span<'_, Vec4>) -> [[f32; LANES]; 4] {
        s.per_fragment(colour)
    }
}

/// Every pixel's colour, depth and stencil by window position, and the image read back.
fn assert_same(a: &Framebuffer, b: &Framebuffer, context: &str) {
    assert!(!a.is_top_down() && b.is_top_down());
    for y in 0..a.height() {
        for x in 0..a.width() {
            let at = |fb: &Framebuffer| (fb.color_at(x, y), fb.depth_at(x, y), fb.stencil_at(x, y));
            assert_eq!(at(a), at(b), "{context}: pixel ({x}, {y})");
        }
    }
    let (mut ia, mut ib) = (Vec::new(), Vec::new());
    a.read_top_down(&mut ia);
    b.read_top_down(&mut ib);
    assert!(ia == ib, "{context}: read_top_down");
    assert!(
        a.to_rgba8_top_down() == b.to_rgba8_top_down(),
        "{context}: to_rgba8_top_down"
    );
    assert_eq!(
        ib.as_flattened(),
        b.color().as_flattened(),
        "{context}: top-down storage"
    );
}

fn random_vertices(rng: &mut Rng, n: usize) -> Vec<Vertex<Vec4>> {
    let mut u = |lo: f32, hi: f32| lo + (hi - lo) * rng.unit_f32();
    (0..n)
        .map(|_| Vertex {
            clip: Vec4::new(u(-1.3, 1.3), u(-1.3, 1.3), u(-1.1, 1.1), 1.0),
            varying: Vec4::new(u(0.0, 1.0), u(0.0, 1.0), u(0.0, 1.0), u(0.0, 1.0)),
        })
        .collect()
}

/// The states the raster loop takes different paths for.
fn states(w: u32, h: u32) -> Vec<DrawState> {
    let stencil = StencilState {
        func: StencilFunc::Equal,
        reference: 1,
        fail: StencilOp::Incr,
        depth_fail: StencilOp::Invert,
        depth_pass: StencilOp::Replace,
        ..StencilState::default()
    };
    vec![
        DrawState::default(),
        DrawState {
            cull: CullFace::Back,
            clear_first: Some([10, 20, 30, 40]),
            ..DrawState::default()
        },
        DrawState {
            depth_func: DepthFunc::Lequal,
            blend: Some(BlendFunc::SRC_ALPHA),
            ..DrawState::default()
        },
        DrawState {
            stencil: Some(stencil),
            ..DrawState::default()
        },
        DrawState {
            depth_test: false,
            color_mask: [true, false, true, false],
            stencil: Some(StencilState {
                func: StencilFunc::Always,
                depth_pass: StencilOp::IncrWrap,
                ..StencilState::default()
            }),
            scissor: Some(Rect::new(3, 5, w - 7, h - 2)),
            ..DrawState::default()
        },
        DrawState {
            viewport: Some([-9, 4, w as i32 / 2 + 11, h as i32 - 3]),
            ..DrawState::default()
        },
    ]
}

#[test]
fn a_top_down_framebuffer_draws_the_pixels_of_a_bottom_up_one() {
    let mut rng = Rng::new(0x70d0_0d0e);
    // Heights below, at and across band boundaries (32 rows), one not a multiple.
    for (w, h) in [(61, 17), (97, 75), (40, 64), (130, 101)] {
        let mut verts = random_vertices(&mut rng, 60);
        let mut tris: Vec<[u32; 3]> = (0..40)
            .map(|_| [0, 1, 2].map(|_| (rng.unit_f32() * 60.0) as u32 % 60))
            .collect();
        // Small triangles too (the raster loop's 4 x 4 blocks): 3 vertices near each other.
        for k in 0..30u32 {
            let c = random_vertices(&mut rng, 1)[0];
            for mut v in random_vertices(&mut rng, 3) {
                v.clip = c.clip + (v.clip - c.clip) * Vec4::new(0.05, 0.05, 0.5, 0.0);
                verts.push(v);
            }
            tris.push([60 + 3 * k, 61 + 3 * k, 62 + 3 * k]);
        }
        let segments: Vec<[u32; 2]> = (0..30).map(|i| [i, (i * 7 + 3) % 60]).collect();
        let points: Vec<u32> = (0..60).collect();
        let (mut a, mut b) = (Framebuffer::new(w, h), Framebuffer::new_top_down(w, h));
        for (i, state) in states(w, h).iter().enumerate() {
            let context = format!("{w}x{h}, state {i}");
            let mut bins = Bins::default();
            draw(&mut a, state, &verts, &tris, &Lanes, &mut bins);
            draw(&mut b, state, &verts, &tris, &Lanes, &mut bins);
            assert_same(&a, &b, &format!("{context}, draw"));
            let (mut ia, mut ib) = (Vec::new(), Vec::new());
            draw_reading(
                &mut a,
                state,
                &verts,
                &tris,
                &Lanes,
                &mut bins,
                Some(&mut ia),
            );
            draw_reading(
                &mut b,
                state,
                &verts,
                &tris,
                &Lanes,
                &mut bins,
                Some(&mut ib),
            );
            assert!(ia == ib, "{context}: draw_reading's image");
            assert_same(&a, &b, &format!("{context}, draw_reading"));
            reference::draw(&mut a, state, &verts, &tris, colour);
            reference::draw(&mut b, state, &verts, &tris, colour);
            assert_same(&a, &b, &format!("{context}, reference"));
            draw_lines(&mut a, state, &verts, &segments, colour);
            draw_lines(&mut b, state, &verts, &segments, colour);
            assert_same(&a, &b, &format!("{context}, lines"));
            draw_points(&mut a, state, &verts, &points, colour);
            draw_points(&mut b, state, &verts, &points, colour);
            assert_same(&a, &b, &format!("{context}, points"));
        }
        let r = Rect::new(2, 3, w / 2, h - 1);
        for fb in [&mut a, &mut b] {
            fb.clear_region(
                r,
                Some(([1, 2, 3, 4], [true, false, true, true])),
                Some(99),
                Some((5, 0x0F)),
            );
            fb.clear_stencil_masked(0xF0, 0x30);
        }
        assert_same(&a, &b, &format!("{w}x{h}, clears"));
        for fb in [&mut a, &mut b] {
            fb.clear(Vec4::new(0.5, 0.25, 1.0, 1.0));
        }
        assert_same(&a, &b, &format!("{w}x{h}, clear"));
    }
}

#[test]
fn exchanging_the_colour_of_a_top_down_framebuffer_hands_out_its_image() {
    let (w, h) = (45, 70);
    let mut rng = Rng::new(7);
    let verts = random_vertices(&mut rng, 30);
    let tris: Vec<[u32; 3]> = (0..10).map(|i| [i, i + 10, i + 20]).collect();
    let mut fb = Framebuffer::new_top_down(w, h);
    draw(
        &mut fb,
        &DrawState::default(),
        &verts,
        &tris,
        &Lanes,
        &mut Bins::default(),
    );
    let before = fb.clone();
    let mut image = vec![[7; 4]; 3];
    fb.exchange_color(&mut image);
    let mut want = Vec::new();
    before.read_top_down(&mut want);
    assert!(image == want, "the image is the frame, top row first");
    assert!(fb.color().iter().all(|&c| c == [7; 4] || c == [0; 4]));
    fb.exchange_color(&mut image);
    assert!(fb == before, "exchanging back restores the buffer");
    assert_eq!(image.len(), (w * h) as usize);
}

#[test]
fn the_bands_of_a_top_down_framebuffer_hold_the_rows_of_a_bottom_up_ones() {
    let mut rng = Rng::new(0xba2d);
    for (w, h, band) in [(30, 70, 32), (16, 32, 8), (21, 9, 4), (40, 45, 100)] {
        let verts = random_vertices(&mut rng, 24);
        let tris: Vec<[u32; 3]> = (0..8).map(|i| [i, i + 8, i + 16]).collect();
        let state = DrawState::default();
        let set_up = reference::setup(w, h, state.cull, &verts, &tris);
        let (mut a, mut b) = (Framebuffer::new(w, h), Framebuffer::new_top_down(w, h));
        for fb in [&mut a, &mut b] {
            let mut shader = colour;
            for mut target in fb.bands(band) {
                let rect = target.rect();
                for t in &set_up {
                    reference::rasterize(&mut target, rect, t, &state, &mut shader);
                }
            }
        }
        assert_same(&a, &b, &format!("{w}x{h} in bands of {band} rows"));
    }
}
