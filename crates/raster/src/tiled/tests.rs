//! The tiled draw against the reference and against itself: lanes, bands, threads, clears, reused memory.

use illume_math::Vec4;

use super::*;
use crate::{
    CullFace, Fragment, INPUTS, Inputs, Packer, Span, StencilFunc, StencilOp, StencilState,
    reference,
};
use illume_math::lanes::LANES;
use illume_testkit::Rng;

/// Colour from the varying; `span` is the per-fragment reference, or (`lanes`) the
/// same weighted sum written per channel over the lanes. `PACK`: it has a [`Packer`] whose
/// inputs are the lanes' colours, so the rasterizer gathers its partly live groups.
struct Colour<const PACK: bool> {
    lanes: bool,
}

impl<const PACK: bool> SpanShader<Vec4> for Colour<PACK> {
    fn fragment(&self, f: &Fragment<Vec4>) -> Vec4 {
        colour(f)
    }
    fn span(&self, s: &Span<'_, Vec4>) -> [[f32; LANES]; 4] {
        if !self.lanes {
            return s.per_fragment(|f| self.fragment(f));
        }
        let [a, b, c] = s.varying;
        let w = &s.weights;
        let at: [Vec4; LANES] = core::array::from_fn(|k| {
            let f = s.fragment(k);
            offset(f.x, f.y)
        });
        let face = facing(s.front_facing);
        core::array::from_fn(|i| {
            core::array::from_fn(|k| {
                ((a[i] * w[0][k] + b[i] * w[1][k] + c[i] * w[2][k]) + at[k][i]) + face[i]
            })
        })
    }
    fn packer(&self) -> Option<&dyn Packer<Vec4>> {
        PACK.then_some(self)
    }
}

impl<const PACK: bool> Packer<Vec4> for Colour<PACK> {
    /// The colour but for the facing term, which [`Packer::shade`] adds.
    fn inputs(&self, s: &Span<'_, Vec4>) -> Inputs {
        let [a, b, c] = s.varying;
        let w = &s.weights;
        let mut out = [[0.0; LANES]; INPUTS];
        for k in 0..LANES {
            let f = s.fragment(k);
            let at = offset(f.x, f.y);
            for i in 0..4 {
                out[i][k] = (a[i] * w[0][k] + b[i] * w[1][k] + c[i] * w[2][k]) + at[i];
            }
        }
        out
    }
    fn shade(&self, inputs: &Inputs, _: u32, front_facing: bool) -> [[f32; LANES]; 4] {
        let face = facing(front_facing);
        core::array::from_fn(|i| core::array::from_fn(|k| inputs[i][k] + face[i]))
    }
}

/// The varying plus a term of the pixel's position and one of the facing: what
/// [`Colour`] gives a fragment.
fn colour(f: &Fragment<Vec4>) -> Vec4 {
    (f.varying + offset(f.x, f.y)) + facing(f.front_facing)
}

/// `(0, 0, 1/4, 0)` for a back-facing triangle, else 0.
fn facing(front_facing: bool) -> Vec4 {
    Vec4::new(0.0, 0.0, if front_facing { 0.0 } else { 0.25 }, 0.0)
}

/// `(x mod 3, y mod 3, 0, 0) / 4`.
fn offset(x: u32, y: u32) -> Vec4 {
    Vec4::new((x % 3) as f32 * 0.25, (y % 3) as f32 * 0.25, 0.0, 0.0)
}

/// Draws `tris` over `start` five ways (the reference; spans shaded per fragment and in
/// lanes, each as they come and packed) and asserts that the framebuffers are equal.
fn assert_spans_match(
    start: &Framebuffer,
    state: &DrawState,
    verts: &[Vertex<Vec4>],
    tris: &[[u32; 3]],
    context: &str,
) {
    let mut want = start.clone();
    reference::draw(&mut want, state, verts, tris, colour);
    for (lanes, packed) in [(false, false), (true, false), (false, true), (true, true)] {
        let mut got = start.clone();
        if packed {
            draw_new(&mut got, state, verts, tris, &Colour::<true> { lanes });
        } else {
            draw_new(&mut got, state, verts, tris, &Colour::<false> { lanes });
        }
        assert!(
            got == want,
            "{context}, {state:?}: spans (lanes {lanes}, packed {packed}) differ"
        );
    }
}

/// [`draw`] in new memory.
fn draw_new<S: SpanShader<Vec4>>(
    fb: &mut Framebuffer,
    state: &DrawState,
    verts: &[Vertex<Vec4>],
    tris: &[[u32; 3]],
    shader: &S,
) {
    draw(fb, state, verts, tris, shader, &mut Bins::default());
}

/// Uniform in [0, 1).
fn rng(r: &mut Rng) -> f32 {
    r.unit_f32()
}

/// Every stencil function and operation, with varied reference, masks and stored values,
/// with and without the depth test: the lane tests give the per-pixel bytes.
#[test]
fn lane_tests_give_the_per_fragment_stencil_and_depth() {
    let (funcs, ops) = (StencilFunc::ALL, StencilOp::ALL);
    let mut seed = Rng::new(0x0bad_cafe);
    let verts = |n: usize, seed: &mut Rng| -> Vec<Vertex<Vec4>> {
        (0..n)
            .map(|_| {
                let w = 0.5 + rng(seed);
                Vertex {
                    clip: Vec4::new(
                        (rng(seed) * 2.4 - 1.2) * w,
                        (rng(seed) * 2.4 - 1.2) * w,
                        (rng(seed) * 1.8 - 0.9) * w,
                        w,
                    ),
                    varying: Vec4::new(rng(seed), rng(seed), rng(seed), 1.0),
                }
            })
            .collect()
    };
    for (fi, &func) in funcs.iter().enumerate() {
        for round in 0..8 {
            let v = verts(24, &mut seed);
            let tris: Vec<[u32; 3]> = (0..16)
                .map(|_| core::array::from_fn(|_| (rng(&mut seed) * 24.0) as u32 % 24))
                .collect();
            let byte = |seed: &mut Rng| (rng(seed) * 256.0) as u8;
            let stencil = StencilState {
                func,
                reference: byte(&mut seed),
                value_mask: if round % 2 == 0 {
                    0xFF
                } else {
                    byte(&mut seed)
                },
                fail: ops[(fi + round) % 8],
                depth_fail: ops[(fi + 3 * round + 1) % 8],
                depth_pass: ops[(2 * fi + round + 2) % 8],
                write_mask: if round % 3 == 0 {
                    0xFF
                } else {
                    byte(&mut seed)
                },
            };
            let state = DrawState {
                depth_test: round % 4 != 3,
                depth_write: round % 5 != 4,
                stencil: Some(stencil),
                ..DrawState::default()
            };
            // Varied stored stencil values and depths first.
            let mut want = Framebuffer::new(131, 77);
            let pre = DrawState {
                stencil: Some(StencilState {
                    func: StencilFunc::Always,
                    depth_pass: StencilOp::IncrWrap,
                    depth_fail: StencilOp::DecrWrap,
                    ..StencilState::default()
                }),
                ..DrawState::default()
            };
            draw_new(&mut want, &pre, &v, &tris[..8], &|f: &Fragment<Vec4>| {
                f.varying
            });
            assert_spans_match(&want, &state, &v, &tris, &format!("{func:?}"));
        }
    }
}

/// Small triangles (a few pixels, so most go through the BLOCK x BLOCK lane groups),
/// including ones cut by the band boundaries and the framebuffer's edges.
#[test]
fn small_triangles_in_blocks_give_the_per_fragment_bytes() {
    let (w, h) = (97u32, 150u32);
    let mut seed = Rng::new(0x1234_5678);
    for round in 0..30 {
        let mut verts: Vec<Vertex<Vec4>> = Vec::new();
        let mut tris: Vec<[u32; 3]> = Vec::new();
        for t in 0..400u32 {
            // A centre anywhere (also just outside), corners within `size` pixels; a
            // third of them wide and low, a third narrow and tall.
            let size = 0.3 + 7.0 * rng(&mut seed);
            let (sx, sy) = match t % 3 {
                0 => (size, size),
                1 => (size * 2.0, size * 0.4),
                _ => (size * 0.4, size * 2.0),
            };
            let (cx, cy) = (
                rng(&mut seed) * (w as f32 + 8.0) - 4.0,
                rng(&mut seed) * (h as f32 + 8.0) - 4.0,
            );
            for _ in 0..3 {
                let x = cx + (rng(&mut seed) - 0.5) * sx;
                let y = cy + (rng(&mut seed) - 0.5) * sy;
                let ww = 0.5 + rng(&mut seed);
                verts.push(Vertex {
                    clip: Vec4::new(
                        (x / w as f32 * 2.0 - 1.0) * ww,
                        (y / h as f32 * 2.0 - 1.0) * ww,
                        (rng(&mut seed) * 1.8 - 0.9) * ww,
                        ww,
                    ),
                    varying: Vec4::new(
                        rng(&mut seed),
                        rng(&mut seed),
                        rng(&mut seed),
                        rng(&mut seed),
                    ),
                });
            }
            tris.push([3 * t, 3 * t + 1, 3 * t + 2]);
        }
        let states = [
            DrawState::default(),
            DrawState {
                blend: Some(crate::BlendFunc::SRC_ALPHA),
                stencil: Some(StencilState {
                    func: StencilFunc::Always,
                    depth_pass: StencilOp::IncrWrap,
                    ..StencilState::default()
                }),
                ..DrawState::default()
            },
        ];
        for state in &states {
            let start = Framebuffer::new(w, h);
            assert_spans_match(&start, state, &verts, &tris, &format!("round {round}"));
        }
    }
}

#[test]
fn spans_give_the_per_fragment_bytes_in_every_state() {
    let states = [
        DrawState::default(),
        DrawState {
            cull: CullFace::Back,
            blend: Some(crate::BlendFunc::SRC_ALPHA),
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
            stencil: Some(StencilState {
                func: StencilFunc::Equal,
                reference: 1,
                depth_pass: StencilOp::Invert,
                ..StencilState::default()
            }),
            blend: Some(crate::BlendFunc::SRC_ALPHA),
            ..DrawState::default()
        },
    ];
    let mut seed = Rng::new(0x2545_f491);
    for round in 0..40 {
        let verts: Vec<Vertex<Vec4>> = (0..30)
            .map(|_| {
                let w = 0.3 + 1.7 * rng(&mut seed);
                let c = |s: &mut Rng| (rng(s) * 3.2 - 1.6) * w;
                Vertex {
                    clip: Vec4::new(
                        c(&mut seed),
                        c(&mut seed),
                        (rng(&mut seed) * 2.6 - 1.3) * w,
                        w,
                    ),
                    varying: Vec4::new(
                        rng(&mut seed),
                        rng(&mut seed),
                        rng(&mut seed),
                        rng(&mut seed),
                    ),
                }
            })
            .collect();
        let tris: Vec<[u32; 3]> = (0..40)
            .map(|_| core::array::from_fn(|_| (rng(&mut seed) * 30.0) as u32 % 30))
            .collect();
        for state in &states {
            let mut want = Framebuffer::new(197, 131);
            // Some stencil values so that GL_EQUAL passes on part of the frame.
            draw_new(
                &mut want,
                &DrawState {
                    depth_test: false,
                    stencil: Some(StencilState {
                        depth_pass: StencilOp::Replace,
                        reference: 1,
                        ..StencilState::default()
                    }),
                    ..DrawState::default()
                },
                &verts,
                &tris[..5],
                &|f: &Fragment<Vec4>| f.varying,
            );
            assert_spans_match(&want, state, &verts, &tris, &format!("round {round}"));
        }
    }
}

/// `clear_first` is `clear_rgba8` then the draw: over a dirty framebuffer, for the
/// serial, tiled and span draws, on 1 and 3 threads, with more than one batch, with no
/// triangles, with a scissor that leaves nothing to draw, and with a stencil draw.
#[test]
fn clear_first_is_a_clear_then_the_draw() {
    let mut seed = Rng::new(0x1234_5678);
    let (w, h) = (173u32, 301u32);
    // Many small triangles (more than one batch), over the whole frame.
    let n = BATCH + 777;
    let mut verts = Vec::with_capacity(3 * n);
    for _ in 0..n {
        let (cx, cy) = (rng(&mut seed) * 2.2 - 1.1, rng(&mut seed) * 2.2 - 1.1);
        for _ in 0..3 {
            verts.push(Vertex {
                clip: Vec4::new(
                    cx + (rng(&mut seed) - 0.5) * 0.1,
                    cy + (rng(&mut seed) - 0.5) * 0.1,
                    rng(&mut seed) * 1.8 - 0.9,
                    1.0,
                ),
                varying: Vec4::new(rng(&mut seed), rng(&mut seed), rng(&mut seed), 1.0),
            });
        }
    }
    let tris: Vec<[u32; 3]> = (0..n as u32)
        .map(|t| [3 * t, 3 * t + 1, 3 * t + 2])
        .collect();
    // A dirty start: colours, depths and stencil values left by an earlier frame.
    let mut dirty = Framebuffer::new(w, h);
    let marks = DrawState {
        stencil: Some(StencilState {
            depth_pass: StencilOp::IncrWrap,
            ..StencilState::default()
        }),
        ..DrawState::default()
    };
    draw_new(&mut dirty, &marks, &verts, &tris[..500], &|f: &Fragment<
        Vec4,
    >| {
        Vec4::new(f.varying.z, f.varying.y, f.varying.x, 0.5)
    });
    let c = [9, 80, 200, 255];
    let states = [
        DrawState::default(),
        DrawState {
            scissor: Some(Rect::new(w, 0, w + 5, h)),
            ..DrawState::default()
        },
        marks,
    ];
    for state in states {
        for tris in [&tris[..], &tris[..0], &tris[..3]] {
            let mut want = dirty.clone();
            want.clear_rgba8(c);
            reference::draw(&mut want, &state, &verts, tris, colour);
            let fused = DrawState {
                clear_first: Some(c),
                ..state
            };
            let mut serial = dirty.clone();
            reference::draw(&mut serial, &fused, &verts, tris, colour);
            assert!(
                serial == want,
                "serial, {} triangles, {state:?}",
                tris.len()
            );
            for threads in [1, 3] {
                let pool = rayon::ThreadPoolBuilder::new()
                    .num_threads(threads)
                    .build()
                    .expect("a pool");
                let (mut tiled, mut spans) = (dirty.clone(), dirty.clone());
                pool.install(|| {
                    draw_new(&mut tiled, &fused, &verts, tris, &colour);
                    draw_new(
                        &mut spans,
                        &fused,
                        &verts,
                        tris,
                        &Colour::<false> { lanes: true },
                    );
                });
                let what = format!("{threads} threads, {} triangles, {state:?}", tris.len());
                assert!(tiled == want, "tiled, {what}");
                assert!(spans == want, "spans, {what}");
            }
        }
    }
}

/// One [`Bins`] serving draws of different sizes (one batch, several batches, none)
/// and framebuffers of different sizes gives the bytes of a fresh one each time.
#[test]
fn reused_bins_give_the_bytes_of_new_ones() {
    let mut seed = Rng::new(0x5eed_0001);
    let n = 2 * BATCH + 99;
    let verts: Vec<Vertex<Vec4>> = (0..3 * n)
        .map(|_| Vertex {
            clip: Vec4::new(
                rng(&mut seed) * 2.4 - 1.2,
                rng(&mut seed) * 2.4 - 1.2,
                rng(&mut seed) * 1.8 - 0.9,
                1.0,
            ),
            varying: Vec4::new(rng(&mut seed), rng(&mut seed), rng(&mut seed), 1.0),
        })
        .collect();
    let tris: Vec<[u32; 3]> = (0..n as u32)
        .map(|t| [3 * t, 3 * t + 1, 3 * t + 2])
        .collect();
    let mut bins = Bins::default();
    let state = DrawState {
        clear_first: Some([1, 2, 3, 4]),
        ..DrawState::default()
    };
    for (k, (w, h, count)) in [
        (90, 70, n),
        (90, 70, 5),
        (40, 130, BATCH + 1),
        (90, 70, 0),
        (90, 70, n),
    ]
    .into_iter()
    .enumerate()
    {
        let (mut fresh, mut reused) = (Framebuffer::new(w, h), Framebuffer::new(w, h));
        draw_new(
            &mut fresh,
            &state,
            &verts,
            &tris[..count],
            &Colour::<false> { lanes: true },
        );
        draw(
            &mut reused,
            &state,
            &verts,
            &tris[..count],
            &Colour::<false> { lanes: true },
            &mut bins,
        );
        assert!(fresh == reused, "draw {k}: {w}x{h}, {count} triangles");
    }
}

/// Every way of writing the stencil buffer, then every way of clearing it: the stencil
/// is 0 after each clear (clears skip the stencil only when nothing wrote it).
#[test]
fn clears_zero_the_stencil_whatever_wrote_it() {
    let (w, h) = (70u32, 150u32);
    let v = |x: f32, y: f32| Vertex {
        clip: Vec4::new(x, y, 0.0, 1.0),
        varying: Vec4::ONE,
    };
    let quad = [v(-1.0, -1.0), v(1.0, -1.0), v(1.0, 1.0), v(-1.0, 1.0)];
    let tris = [[0, 1, 2], [0, 2, 3]];
    let marks = DrawState {
        stencil: Some(StencilState {
            depth_pass: StencilOp::IncrWrap,
            ..StencilState::default()
        }),
        depth_test: false,
        ..DrawState::default()
    };
    let shader = colour;
    type Write = fn(&mut Framebuffer, &DrawState, &[Vertex<Vec4>], &[[u32; 3]]);
    let writes: [(&str, Write); 4] = [
        ("tiled", |fb, st, v, t| draw_new(fb, st, v, t, &colour)),
        ("spans", |fb, st, v, t| {
            draw_new(fb, st, v, t, &Colour::<false> { lanes: true })
        }),
        ("serial", |fb, st, v, t| {
            reference::draw(fb, st, v, t, colour)
        }),
        ("masked clear", |fb, _, _, _| {
            fb.clear_stencil_masked(0xFF, 0x81)
        }),
    ];
    type Clear = fn(&mut Framebuffer, &[Vertex<Vec4>], &[[u32; 3]]);
    let clears: [(&str, Clear); 4] = [
        ("clear", |fb, _, _| fb.clear(Vec4::ZERO)),
        ("clear_stencil", |fb, _, _| fb.clear_stencil()),
        ("tiled clear_first", |fb, v, t| {
            let st = DrawState {
                clear_first: Some([0; 4]),
                ..DrawState::default()
            };
            draw_new(fb, &st, v, &t[..1], &colour);
        }),
        ("serial clear_first", |fb, v, t| {
            let st = DrawState {
                clear_first: Some([0; 4]),
                ..DrawState::default()
            };
            reference::draw(fb, &st, v, &t[..1], colour);
        }),
    ];
    for (wname, write) in writes {
        for (cname, clear) in clears {
            let mut fb = Framebuffer::new(w, h);
            // A clear with nothing to clear, a draw without stencil, then the write.
            fb.clear(Vec4::ONE);
            draw_new(&mut fb, &DrawState::default(), &quad, &tris, &shader);
            write(&mut fb, &marks, &quad, &tris);
            assert!(
                fb.stencil().iter().any(|&s| s != 0),
                "{wname} wrote no stencil"
            );
            clear(&mut fb, &quad, &tris);
            assert!(fb.stencil().iter().all(|&s| s == 0), "{wname} then {cname}");
            // And again: a clear after a clear, then a write through `target`.
            clear(&mut fb, &quad, &tris);
            assert!(
                fb.stencil().iter().all(|&s| s == 0),
                "{wname}, {cname} twice"
            );
            fb.target().stencil[7] = 3;
            clear(&mut fb, &quad, &tris);
            assert!(fb.stencil().iter().all(|&s| s == 0), "target, then {cname}");
        }
    }
}
