//! The fast paths give the reference's bytes: span coverage vs per-pixel tests, tiled and
//! parallel drawing vs one serial pass, magic-bias rounding vs `round_ties_even`.

use illume_math::Vec4;
use illume_raster::{
    Bins, CullFace, DrawState, Fragment, Framebuffer, StencilFunc, StencilOp, StencilState, Vertex,
    draw, reference, round_half_even_unit,
};
use proptest::prelude::*;

fn shader(f: &Fragment<Vec4>) -> Vec4 {
    f.varying
}

/// Random triangles (some off-screen, some crossing the near plane) with colour varyings.
fn scene() -> impl Strategy<Value = (Vec<Vertex<Vec4>>, Vec<[u32; 3]>)> {
    let coord = -1.6f32..1.6;
    let vertex = (
        coord.clone(),
        coord.clone(),
        -1.3f32..1.3,
        0.3f32..2.0,
        0.0f32..1.0,
        0.0f32..1.0,
    )
        .prop_map(|(x, y, z, w, r, g)| Vertex {
            clip: Vec4::new(x * w, y * w, z * w, w),
            varying: Vec4::new(r, g, 1.0 - r, 1.0),
        });
    (
        prop::collection::vec(vertex, 3..24),
        prop::collection::vec(any::<[u8; 3]>(), 1..40),
    )
        .prop_map(|(v, t)| {
            let n = v.len() as u32;
            let tris = t.iter().map(|t| t.map(|i| u32::from(i) % n)).collect();
            (v, tris)
        })
}

fn states() -> Vec<DrawState> {
    vec![
        DrawState::default(),
        DrawState {
            cull: CullFace::Back,
            blend: Some(illume_raster::BlendFunc::SRC_ALPHA),
            ..DrawState::default()
        },
        DrawState {
            depth_test: false,
            stencil: Some(StencilState {
                func: StencilFunc::Always,
                depth_pass: StencilOp::IncrWrap,
                ..StencilState::default()
            }),
            ..DrawState::default()
        },
        DrawState {
            scissor: Some(illume_raster::Rect::new(7, 50, 150, 140)),
            ..DrawState::default()
        },
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn tiled_parallel_equals_serial((verts, tris) in scene(), w in 1u32..260, h in 1u32..300) {
        for state in states() {
            let mut a = Framebuffer::new(w, h);
            let mut b = Framebuffer::new(w, h);
            reference::draw(&mut a, &state, &verts, &tris, shader);
            for threads in [1, 3] {
                b.clear(Vec4::ZERO);
                let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
                pool.install(|| draw(&mut b, &state, &verts, &tris, &shader, &mut Bins::default()));
                prop_assert!(a == b, "{threads} threads differ from the reference");
            }
        }
    }

    #[test]
    fn spans_equal_per_pixel_tests((verts, tris) in scene(), w in 1u32..200, h in 1u32..200) {
        for state in states() {
            let mut a = Framebuffer::new(w, h);
            let mut b = Framebuffer::new(w, h);
            draw(&mut a, &state, &verts, &tris, &shader, &mut Bins::default());
            let rect = state.scissor.map_or(b.rect(), |s| s.intersect(&b.rect()));
            let mut t = b.target();
            for tri in reference::setup(w, h, state.cull, &verts, &tris) {
                reference::rasterize(&mut t, rect, &tri, &state, &mut shader);
            }
            prop_assert!(a == b);
        }
    }
}

#[test]
fn magic_bias_rounding_is_round_half_even() {
    let check = |x: f32| assert_eq!(round_half_even_unit(x), x.round_ties_even(), "{x}");
    for k in 0..(1u32 << 17) {
        let k = k as f32;
        for d in [0.0, 0.25, 0.5, 0.75, 0.499_999_97, 0.500_000_06] {
            check(k + d);
        }
    }
    for bits in (0u32..=16_777_215.0f32.to_bits()).step_by(997) {
        check(f32::from_bits(bits));
    }
    for x in [
        0.0,
        f32::MIN_POSITIVE,
        8_388_607.5,
        8_388_608.0,
        8_388_609.0,
        16_777_215.0,
        16_777_216.0,
    ] {
        check(x);
    }
}
