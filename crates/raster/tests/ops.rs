//! Stencil, blending, colour conversion, scissor and tiles.

mod common;

use common::win;
use illume_math::{Vec3, Vec4};
use illume_raster::reference::{draw, rasterize, setup};
use illume_raster::{
    CullFace, DrawState, Framebuffer, Rect, StencilFunc, StencilOp, StencilState, Vertex,
    blend_src_alpha, rgba8, unorm8,
};
use proptest::prelude::*;

#[test]
fn stencil_functions_compare_masked_values() {
    use StencilFunc::*;
    let table = [
        (Never, [false, false, false]),
        (Less, [false, false, true]),
        (Lequal, [false, true, true]),
        (Greater, [true, false, false]),
        (Gequal, [true, true, false]),
        (Equal, [false, true, false]),
        (Notequal, [true, false, true]),
        (Always, [true, true, true]),
    ];
    // ref = 5 against stored 4, 5, 6.
    for (f, want) in table {
        for (s, w) in [4u8, 5, 6].into_iter().zip(want) {
            assert_eq!(f.passes(5, 0xFF, s), w, "{f:?} 5 vs {s}");
        }
    }
    // The mask applies to both sides: 0x15 & 0x0F == 0x35 & 0x0F.
    assert!(Equal.passes(0x15, 0x0F, 0x35));
    assert!(!Equal.passes(0x15, 0xFF, 0x35));
}

#[test]
fn stencil_ops_and_write_mask() {
    use StencilOp::*;
    let cases = [
        (Keep, 7, 7),
        (Zero, 7, 0),
        (Replace, 7, 42),
        (Incr, 7, 8),
        (Incr, 255, 255),
        (IncrWrap, 255, 0),
        (Decr, 7, 6),
        (Decr, 0, 0),
        (DecrWrap, 0, 255),
        (Invert, 0x0F, 0xF0),
    ];
    for (op, s, want) in cases {
        assert_eq!(op.apply(s, 42), want, "{op:?} on {s}");
    }
    let st = StencilState {
        reference: 0xFF,
        write_mask: 0x0F,
        ..StencilState::default()
    };
    assert_eq!(st.update(Replace, 0xA0), 0xAF);
    assert_eq!(st.update(Invert, 0xA5), 0xAA);
}

fn quad(fb: u32, x0: f32, y0: f32, x1: f32, y1: f32, z: f32) -> Vec<Vertex<()>> {
    [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
        .iter()
        .map(|&(x, y)| Vertex {
            clip: win(fb, fb, x, y, z),
            varying: (),
        })
        .collect()
}
const QUAD: [[u32; 3]; 2] = [[0, 1, 2], [0, 2, 3]];

#[test]
fn stencil_confines_and_darkens_once() {
    // The receiver tags its pixels with 1; the "shadow" draws only there,
    // zeroing the tag so that overlapping casters darken each pixel once.
    let mut fb = Framebuffer::new(16, 16);
    fb.clear(Vec4::new(0.5, 0.5, 0.5, 1.0));
    let tag = DrawState {
        stencil: Some(StencilState {
            depth_pass: StencilOp::Replace,
            reference: 1,
            ..StencilState::default()
        }),
        ..DrawState::default()
    };
    draw(
        &mut fb,
        &tag,
        &quad(16, 0.0, 0.0, 8.0, 16.0, 0.0),
        &QUAD,
        |_| Vec4::ONE,
    );
    let shadow = DrawState {
        depth_test: false,
        blend: Some(illume_raster::BlendFunc::SRC_ALPHA),
        stencil: Some(StencilState {
            func: StencilFunc::Equal,
            reference: 1,
            depth_pass: StencilOp::Zero,
            ..StencilState::default()
        }),
        ..DrawState::default()
    };
    let dark = Vec4::new(0.0, 0.0, 0.0, 0.5);
    // Two overlapping casters, both straddling the receiver's edge.
    draw(
        &mut fb,
        &shadow,
        &quad(16, 4.0, 4.0, 12.0, 12.0, 0.0),
        &QUAD,
        |_| dark,
    );
    draw(
        &mut fb,
        &shadow,
        &quad(16, 2.0, 2.0, 10.0, 10.0, 0.0),
        &QUAD,
        |_| dark,
    );
    let once = blend_src_alpha(rgba8(dark), [255; 4]);
    for y in 0..16 {
        for x in 0..16 {
            let in_receiver = x < 8;
            let in_shadow = (4..12).contains(&x) && (4..12).contains(&y)
                || (2..10).contains(&x) && (2..10).contains(&y);
            let want = match (in_receiver, in_shadow) {
                (true, true) => once,
                (true, false) => [255; 4],
                (false, _) => [128, 128, 128, 255],
            };
            assert_eq!(fb.color_at(x, y), Some(want), "({x}, {y})");
        }
    }
}

#[test]
fn stencil_fail_and_depth_fail_ops() {
    let mut fb = Framebuffer::new(8, 8);
    draw(
        &mut fb,
        &DrawState::default(),
        &quad(8, 0.0, 0.0, 8.0, 8.0, 0.0),
        &QUAD,
        |_| Vec4::ONE,
    );
    let st = StencilState {
        func: StencilFunc::Always,
        reference: 9,
        fail: StencilOp::Zero,
        depth_fail: StencilOp::Replace,
        depth_pass: StencilOp::Incr,
        ..StencilState::default()
    };
    let state = DrawState {
        stencil: Some(st),
        ..DrawState::default()
    };
    // Farther: depth fails everywhere -> Replace (9).
    draw(
        &mut fb,
        &state,
        &quad(8, 0.0, 0.0, 8.0, 8.0, 0.5),
        &QUAD,
        |_| Vec4::ZERO,
    );
    assert!(fb.stencil().iter().all(|&s| s == 9));
    // Nearer on the left half: depth passes -> Incr (10).
    draw(
        &mut fb,
        &state,
        &quad(8, 0.0, 0.0, 4.0, 8.0, -0.5),
        &QUAD,
        |_| Vec4::ZERO,
    );
    // A Never test everywhere -> fail op Zero, and nothing is drawn.
    let never = DrawState {
        stencil: Some(StencilState {
            func: StencilFunc::Never,
            ..st
        }),
        ..DrawState::default()
    };
    draw(
        &mut fb,
        &never,
        &quad(8, 0.0, 0.0, 8.0, 4.0, -0.9),
        &QUAD,
        |_| Vec4::new(0.0, 1.0, 0.0, 1.0),
    );
    for y in 0..8 {
        for x in 0..8 {
            let want = if y < 4 {
                0
            } else if x < 4 {
                10
            } else {
                9
            };
            assert_eq!(fb.stencil_at(x, y), Some(want), "({x}, {y})");
            assert_ne!(fb.color_at(x, y), Some([0, 255, 0, 255]));
        }
    }
}

#[test]
fn colour_conversion_rounds_half_to_even() {
    assert_eq!(unorm8(0.5), 128);
    assert_eq!(unorm8(0.5 / 255.0), 0);
    assert_eq!(unorm8(2.5 / 255.0), 2);
    assert_eq!(unorm8(1.0), 255);
    assert_eq!(unorm8(2.0), 255);
    assert_eq!(unorm8(-0.0), 0);
    assert_eq!(unorm8(f32::NAN), 0);
    assert_eq!(rgba8(Vec4::new(0.2, 0.4, 0.6, 0.8)), [51, 102, 153, 204]);
}

#[test]
fn rgba8_magic_bias_equals_unorm8() {
    // Every f32 step near the rounding ties, the whole unit range at 1/65536, and the edge cases.
    let mut values: Vec<f32> = (0..=65536).map(|i| i as f32 / 65536.0).collect();
    for n in 0..=255u32 {
        let tie = (n as f32 + 0.5) / 255.0;
        let mut v = tie;
        for _ in 0..8 {
            v = f32::from_bits(v.to_bits() - 1);
        }
        for _ in 0..16 {
            values.push(v);
            v = f32::from_bits(v.to_bits() + 1);
        }
    }
    values.extend([
        f32::NAN,
        -f32::NAN,
        f32::INFINITY,
        f32::NEG_INFINITY,
        f32::MAX,
        f32::MIN,
        f32::MIN_POSITIVE,
        -0.0,
        1.0 + f32::EPSILON,
        -1.0,
    ]);
    for v in values {
        let want = unorm8(v);
        let want_ref = if v.is_nan() {
            0
        } else {
            (f64::from(v.clamp(0.0, 1.0) * 255.0)).round_ties_even() as u8
        };
        assert_eq!(want, want_ref, "unorm8({v:e})");
        assert_eq!(rgba8(Vec4::splat(v)), [want; 4], "rgba8({v:e})");
    }
}

#[test]
fn blend_matches_llvmpipe_integer_arithmetic() {
    let mul = |p: u32, q: u32| {
        let pq = p * q;
        (pq + (pq >> 8) + 128) >> 8
    };
    for a in (0..=255u8).step_by(3) {
        for s in (0..=255u8).step_by(5) {
            for d in (0..=255u8).step_by(7) {
                let out = blend_src_alpha([s, d, 0, a], [d, s, 255, d]);
                let want = (mul(u32::from(s), u32::from(a))
                    + mul(u32::from(d), 255 - u32::from(a)))
                .min(255);
                assert_eq!(u32::from(out[0]), want);
                // Within one level of the exact (s a + d (255 - a)) / 255.
                let exact =
                    (f64::from(s) * f64::from(a) + f64::from(d) * (255.0 - f64::from(a))) / 255.0;
                assert!((f64::from(out[0]) - exact).abs() <= 1.0, "{s} {d} {a}");
            }
        }
    }
    // Alpha 255 replaces, alpha 0 keeps.
    assert_eq!(
        blend_src_alpha([1, 2, 3, 255], [9, 9, 9, 9]),
        [1, 2, 3, 255]
    );
    assert_eq!(blend_src_alpha([1, 2, 3, 0], [9, 9, 9, 9]), [9, 9, 9, 9]);
}

#[test]
fn blending_in_a_draw_uses_the_stored_colour() {
    let mut fb = Framebuffer::new(4, 4);
    fb.clear(Vec4::new(0.2, 0.4, 0.6, 1.0));
    let state = DrawState {
        blend: Some(illume_raster::BlendFunc::SRC_ALPHA),
        ..DrawState::default()
    };
    let c = Vec4::new(1.0, 0.0, 0.5, 0.25);
    draw(
        &mut fb,
        &state,
        &quad(4, 0.0, 0.0, 4.0, 4.0, 0.0),
        &QUAD,
        |_| c,
    );
    let want = blend_src_alpha(rgba8(c), [51, 102, 153, 255]);
    assert!(fb.color().iter().all(|&p| p == want));
}

#[test]
fn top_down_bytes_flip_rows() {
    let mut fb = Framebuffer::new(2, 2);
    // Only the bottom row.
    draw(
        &mut fb,
        &DrawState::default(),
        &quad(2, 0.0, 0.0, 2.0, 1.0, 0.0),
        &QUAD,
        |_| Vec4::ONE,
    );
    assert_eq!(fb.color_at(0, 0), Some([255; 4]));
    assert_eq!(fb.color_at(0, 1), Some([0; 4]));
    let bytes = fb.to_rgba8_top_down();
    assert_eq!(&bytes[..8], &[0; 8]);
    assert_eq!(&bytes[8..], &[255; 8]);
}

/// A random scene of overlapping coloured triangles, some crossing the screen edges.
fn scene() -> impl Strategy<Value = (Vec<Vertex<Vec3>>, Vec<[u32; 3]>)> {
    prop::collection::vec(
        (
            -1.5f32..1.5,
            -1.5f32..1.5,
            -1.2f32..1.2,
            0.3f32..3.0,
            0.0f32..1.0,
        ),
        3..30,
    )
    .prop_map(|v| {
        let verts: Vec<Vertex<Vec3>> = v
            .iter()
            .map(|&(x, y, z, w, c)| Vertex {
                clip: Vec4::new(x, y, z, 1.0) * w,
                varying: Vec3::new(c, 1.0 - c, x.abs().min(1.0)),
            })
            .collect();
        let tris = (0..verts.len() as u32 / 3)
            .map(|i| [3 * i, 3 * i + 1, 3 * i + 2])
            .collect();
        (verts, tris)
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 32, ..ProptestConfig::default() })]

    /// Tiles (odd sizes), bands and scissored draws all give exactly the full draw.
    #[test]
    fn tiling_does_not_change_the_image((verts, tris) in scene(), tile in 1u32..20, band in 1u32..20) {
        let (w, h) = (45, 38);
        let state = DrawState { cull: CullFace::None, ..DrawState::default() };
        let shade = |f: &illume_raster::Fragment<Vec3>| f.varying.extend(if f.front_facing { 1.0 } else { 0.5 });
        let mut full = Framebuffer::new(w, h);
        draw(&mut full, &state, &verts, &tris, shade);

        // Scissored tiled draw per tile.
        let mut scissored = Framebuffer::new(w, h);
        let mut bins = illume_raster::Bins::default();
        for r in scissored.rect().tiles(tile) {
            illume_raster::draw(&mut scissored, &DrawState { scissor: Some(r), ..state }, &verts, &tris, &shade, &mut bins);
        }
        prop_assert_eq!(&full, &scissored);

        // Setup once, rasterize (the reference) band by band and tile by tile inside each band.
        let set_up = setup(w, h, state.cull, &verts, &tris);
        let mut banded = Framebuffer::new(w, h);
        let mut shader = shade;
        for mut target in banded.bands(band) {
            let band_rect = target.rect();
            for r in band_rect.tiles(tile) {
                for t in &set_up {
                    rasterize(&mut target, r, t, &state, &mut shader);
                }
            }
        }
        prop_assert_eq!(&full, &banded);
    }
}

#[test]
fn scissor_restricts_drawing() {
    let mut fb = Framebuffer::new(8, 8);
    let state = DrawState {
        scissor: Some(Rect::new(2, 3, 5, 100)),
        ..DrawState::default()
    };
    draw(
        &mut fb,
        &state,
        &quad(8, 0.0, 0.0, 8.0, 8.0, 0.0),
        &QUAD,
        |_| Vec4::ONE,
    );
    for y in 0..8 {
        for x in 0..8 {
            let inside = (2..5).contains(&x) && y >= 3;
            assert_eq!(fb.color_at(x, y) == Some([255; 4]), inside, "({x}, {y})");
        }
    }
}
