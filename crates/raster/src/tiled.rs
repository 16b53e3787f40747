//! Binning and tile-parallel rasterization: one draw call over all cores, the same bytes as one thread.
//!
//! 1. **Batches.** Triangles are set up [`BATCH`] at a time, so memory stays
//!    bounded for meshes of millions of triangles; batch `k + 1` is set up while
//!    batch `k` is drawn.
//! 2. **Chunks and bins.** A batch is split into chunks of [`SETUP_CHUNK`] triangles,
//!    set up and binned on all threads: each chunk lists, for every band of
//!    [`TILE_ROWS`] framebuffer rows, its triangles whose bounding box touches the band,
//!    in draw order.
//! 3. **Tiles in parallel.** The bands are disjoint mutable views
//!    ([`Framebuffer::bands`]); rayon renders them concurrently, each band
//!    running the chunks' bins in chunk order. Every pixel therefore sees exactly the
//!    fragments of a serial draw, in the same order, whatever the thread
//!    count or scheduling: the output is identical.
//!
//! A [`DrawState::clear_first`] is done in step 3, by each band before the first batch.
//!
//! The thread count is the rayon pool's the call runs in (`ThreadPool::install`).

use illume_math::Vec4;
use rayon::prelude::*;

use crate::raster::{VertexTable, rasterize, rasterize_spans};
use crate::{
    DrawState, Fragment, Framebuffer, Rect, SetupTriangle, SpanShader, Target, Varying, Vertex,
};

/// Rows per band (tile height).
///
/// Half llvmpipe's 64: a 1080p band's colour and depth (480 KB) stay in a core's L2 cache
/// between the clear and the draws, and twice as many bands balance the threads better.
/// Measured side by side against 64 (`xtask bench --no-mesa`, 3 alternations): eight-lights
/// and the phong scenes 5-10% faster, dense the same; 16 was no better.
pub const TILE_ROWS: u32 = 32;
/// Triangles set up and binned per batch.
pub const BATCH: usize = 1 << 14;
/// Triangles per parallel setup-and-binning task.
pub const SETUP_CHUNK: usize = 1024;

/// [`crate::draw`] split over rayon's threads: set up in parallel, binned into bands of [`TILE_ROWS`] rows, bands rasterized in parallel.
///
/// Gives exactly the framebuffer [`crate::draw`] gives (see the module docs).
///
/// ```
/// use illume_math::{Vec2, Vec4};
/// use illume_raster::{draw, draw_tiled, DrawState, Framebuffer, Vertex};
///
/// let v = |x: f32, y: f32| Vertex { clip: Vec4::new(x, y, 0.0, 1.0), varying: Vec2::new(x, y) };
/// let verts = [v(-1.0, -1.0), v(1.0, -0.8), v(0.2, 1.0)];
/// let shader = |f: &illume_raster::Fragment<Vec2>| f.varying.extend(0.0).extend(1.0);
/// let (mut a, mut b) = (Framebuffer::new(300, 200), Framebuffer::new(300, 200));
/// draw(&mut a, &DrawState::default(), &verts, &[[0, 1, 2]], shader);
/// draw_tiled(&mut b, &DrawState::default(), &verts, &[[0, 1, 2]], &shader);
/// assert_eq!(a, b);
/// ```
pub fn draw_tiled<V, F>(
    fb: &mut Framebuffer,
    state: &DrawState,
    vertices: &[Vertex<V>],
    triangles: &[[u32; 3]],
    shader: &F,
) where
    V: Varying + Send + Sync,
    F: Fn(&Fragment<V>) -> Vec4 + Sync,
{
    draw_tiled_in(fb, state, vertices, triangles, shader, &mut Bins::default());
}

/// [`draw_tiled`] with a [`SpanShader`]: each triangle goes through [`rasterize_spans`],
/// so wide rows are shaded [`illume_math::lanes::LANES`] pixels at a time.
///
/// The same bytes whatever the thread count; with a `span` equal to `fragment` lane by
/// lane, the same bytes as [`draw_tiled`] with `fragment`.
///
/// ```
/// use illume_math::{Vec2, Vec4};
/// use illume_math::lanes::LANES;
/// use illume_raster::{draw_tiled, draw_tiled_spans, DrawState, Fragment, Framebuffer, Span, SpanShader, Vertex};
///
/// struct Red;
/// impl SpanShader<Vec2> for Red {
///     fn fragment(&self, f: &Fragment<Vec2>) -> Vec4 { Vec4::new(f.varying.x, 0.0, 0.0, 1.0) }
///     fn span(&self, s: &Span<'_, Vec2>) -> [[f32; LANES]; 4] { s.per_fragment(|f| self.fragment(f)) }
/// }
/// let v = |x: f32, y: f32| Vertex { clip: Vec4::new(x, y, 0.0, 1.0), varying: Vec2::new(x, y) };
/// let verts = [v(-1.0, -1.0), v(1.0, -0.8), v(0.2, 1.0)];
/// let (mut a, mut b) = (Framebuffer::new(300, 200), Framebuffer::new(300, 200));
/// draw_tiled(&mut a, &DrawState::default(), &verts, &[[0, 1, 2]], &|f: &Fragment<Vec2>| Red.fragment(f));
/// draw_tiled_spans(&mut b, &DrawState::default(), &verts, &[[0, 1, 2]], &Red);
/// assert_eq!(a, b);
/// ```
pub fn draw_tiled_spans<V, S>(
    fb: &mut Framebuffer,
    state: &DrawState,
    vertices: &[Vertex<V>],
    triangles: &[[u32; 3]],
    shader: &S,
) where
    V: Varying + Send + Sync,
    S: SpanShader<V>,
{
    draw_tiled_spans_in(fb, state, vertices, triangles, shader, &mut Bins::default());
}

/// The memory a tiled draw works in: the vertex table, and the set-up triangles of two
/// batches with their band lists (one batch drawn while the next is set up).
///
/// [`draw_tiled_in`] and [`draw_tiled_spans_in`] keep it between draws, so a draw
/// allocates nothing once the memory has grown to the size of the largest draw so far
/// (a program drawing the same frame again allocates nothing here). A `Bins` holds no
/// pixels: one can serve draws into any framebuffer, of any size.
pub struct Bins<V> {
    table: VertexTable,
    current: Vec<Binned<V>>,
    next: Vec<Binned<V>>,
}

impl<V> Default for Bins<V> {
    fn default() -> Self {
        Bins {
            table: VertexTable::empty(),
            current: Vec::new(),
            next: Vec::new(),
        }
    }
}

impl<V> std::fmt::Debug for Bins<V> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Bins")
            .field("chunks", &(self.current.len(), self.next.len()))
            .finish_non_exhaustive()
    }
}

/// [`draw_tiled`] in the memory of `bins` (see [`Bins`]): the same bytes.
pub fn draw_tiled_in<V, F>(
    fb: &mut Framebuffer,
    state: &DrawState,
    vertices: &[Vertex<V>],
    triangles: &[[u32; 3]],
    shader: &F,
    bins: &mut Bins<V>,
) where
    V: Varying + Send + Sync,
    F: Fn(&Fragment<V>) -> Vec4 + Sync,
{
    draw_bins(fb, state, vertices, triangles, bins, &|band, rect, t| {
        let mut sh = |f: &Fragment<V>| shader(f);
        rasterize(band, rect, t, state, &mut sh);
    });
}

/// [`draw_tiled_spans`] in the memory of `bins` (see [`Bins`]): the same bytes.
pub fn draw_tiled_spans_in<V, S>(
    fb: &mut Framebuffer,
    state: &DrawState,
    vertices: &[Vertex<V>],
    triangles: &[[u32; 3]],
    shader: &S,
    bins: &mut Bins<V>,
) where
    V: Varying + Send + Sync,
    S: SpanShader<V>,
{
    draw_bins(fb, state, vertices, triangles, bins, &|band, rect, t| {
        rasterize_spans(band, rect, t, state, shader);
    });
}

/// Setup, binning and the parallel band loop; `raster` draws one set-up triangle into one band.
fn draw_bins<V, R>(
    fb: &mut Framebuffer,
    state: &DrawState,
    vertices: &[Vertex<V>],
    triangles: &[[u32; 3]],
    bins: &mut Bins<V>,
    raster: &R,
) where
    V: Varying + Send + Sync,
    R: Fn(&mut Target<'_>, Rect, &SetupTriangle<V>) + Sync,
{
    let (w, h) = (fb.width(), fb.height());
    let rect = match state.scissor {
        Some(s) => s.intersect(&fb.rect()),
        None => fb.rect(),
    };
    if rect.is_empty() || vertices.is_empty() || triangles.is_empty() {
        if let Some(c) = state.clear_first {
            fb.clear_rgba8(c);
        }
        return;
    }
    let table = std::mem::replace(&mut bins.table, VertexTable::empty());
    let table = VertexTable::new_par_in(w, h, vertices, table);
    let nbands = h.div_ceil(TILE_ROWS) as usize;
    // Set up and binned chunk by chunk on all threads; the bands then walk the chunks in
    // order, so every band sees its triangles in draw order. A set-up triangle is a few
    // hundred bytes: it is written once, in the thread that binned it, never copied.
    // Returns how many chunks of `out` the batch filled.
    let setup = |batch: &[[u32; 3]], out: &mut Vec<Binned<V>>| -> usize {
        let n = batch.len().div_ceil(SETUP_CHUNK);
        if out.len() < n {
            out.resize_with(n, Binned::default);
        }
        batch
            .par_chunks(SETUP_CHUNK)
            .zip(out[..n].par_iter_mut())
            .for_each(|(chunk, binned)| {
                binned.setups.clear();
                table.setup_triangles(state.cull, vertices, chunk, |t| binned.setups.push(t));
                binned.bin(rect, nbands);
            });
        n
    };
    // Stencil rows are cleared only if something may have written them since the last
    // clear; a draw without a stencil test never writes them.
    let writes_stencil = state.stencil.is_some();
    let stencil_dirty = !fb.stencil_zero();
    let draw = |fb: &mut Framebuffer, chunks: &[Binned<V>], clear: Option<[u8; 4]>| {
        fb.par_bands_writing(TILE_ROWS, writes_stencil)
            .with_max_len(1)
            .for_each(|(b, mut band)| {
                if let Some(c) = clear {
                    band.clear_rgba8(c, stencil_dirty);
                }
                for chunk in chunks {
                    for &i in chunk.band(b) {
                        raster(&mut band, rect, &chunk.setups[i as usize]);
                    }
                }
            });
    };
    // `state.clear_first`: each band is cleared just before the first batch's triangles.
    // While the bands draw one batch, the next is set up (`rayon::join`): a batch often
    // falls on a few bands only (a mesh's triangles are near their neighbours in draw
    // order), and the threads those leave idle set up the next one instead of waiting.
    let (mut current, mut next) = (
        std::mem::take(&mut bins.current),
        std::mem::take(&mut bins.next),
    );
    let mut batches = triangles.chunks(BATCH);
    let mut n = setup(batches.next().unwrap_or(&[]), &mut current);
    let mut clear = state.clear_first;
    let mut swapped = false;
    for batch in batches {
        let (m, ()) = rayon::join(
            || setup(batch, &mut next),
            || draw(fb, &current[..n], clear),
        );
        std::mem::swap(&mut current, &mut next);
        swapped = !swapped;
        n = m;
        clear = None;
    }
    draw(fb, &current[..n], clear);
    if state.clear_first.is_some() && !writes_stencil {
        fb.mark_stencil_zero();
    }
    // Each draw starts in the same one of the two lists, so that the same draws again
    // find the memory they had (and allocate nothing).
    if swapped {
        std::mem::swap(&mut current, &mut next);
    }
    *bins = Bins {
        table,
        current,
        next,
    };
}

/// The set-up triangles of one chunk, with the index lists of the bands each touches.
struct Binned<V> {
    setups: Vec<SetupTriangle<V>>,
    /// Band `b`'s indices into `setups` are `items[starts[b]..starts[b + 1]]`, ascending.
    starts: Vec<u32>,
    /// Scratch of [`Self::bin`]: the next free slot of each band.
    next: Vec<u32>,
    items: Vec<u32>,
}

impl<V> Default for Binned<V> {
    fn default() -> Self {
        Binned {
            setups: Vec::new(),
            starts: Vec::new(),
            next: Vec::new(),
            items: Vec::new(),
        }
    }
}

impl<V> Binned<V> {
    /// Bins `setups` into `nbands` bands of [`TILE_ROWS`] rows, by bounding box within `rect`
    /// (a counting sort: each band's list in the order of `setups`), reusing the lists' memory.
    fn bin(&mut self, rect: Rect, nbands: usize) {
        let bands = |t: &SetupTriangle<V>| {
            let b = t.bounds().intersect(&rect);
            if b.is_empty() {
                0..0
            } else {
                (b.y0 / TILE_ROWS) as usize..((b.y1 - 1) / TILE_ROWS) as usize + 1
            }
        };
        let starts = &mut self.starts;
        starts.clear();
        starts.resize(nbands + 1, 0);
        for t in &self.setups {
            for b in bands(t) {
                starts[b + 1] += 1;
            }
        }
        for b in 0..nbands {
            starts[b + 1] += starts[b];
        }
        self.next.clear();
        self.next.extend_from_slice(starts);
        self.items.clear();
        self.items.resize(starts[nbands] as usize, 0);
        for (i, t) in self.setups.iter().enumerate() {
            for b in bands(t) {
                self.items[self.next[b] as usize] = i as u32;
                self.next[b] += 1;
            }
        }
    }

    /// Band `b`'s triangles, as indices into `setups`.
    fn band(&self, b: usize) -> &[u32] {
        &self.items[self.starts[b] as usize..self.starts[b + 1] as usize]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{CullFace, Span, StencilFunc, StencilOp, StencilState};
    use illume_math::lanes::LANES;
    use illume_testkit::Rng;

    /// Colour from the varying; `span` is the per-fragment reference, or (`lanes`) the
    /// same weighted sum written per channel over the lanes.
    struct Colour {
        lanes: bool,
    }

    impl SpanShader<Vec4> for Colour {
        fn fragment(&self, f: &Fragment<Vec4>) -> Vec4 {
            f.varying
        }
        fn span(&self, s: &Span<'_, Vec4>) -> [[f32; LANES]; 4] {
            if !self.lanes {
                return s.per_fragment(|f| self.fragment(f));
            }
            let [a, b, c] = s.varying;
            let w = &s.weights;
            core::array::from_fn(|i| {
                core::array::from_fn(|k| a[i] * w[0][k] + b[i] * w[1][k] + c[i] * w[2][k])
            })
        }
    }

    /// Draws `tris` over `start` three ways (per fragment, spans shaded per fragment,
    /// spans shaded in lanes) and asserts that the three framebuffers are equal.
    fn assert_spans_match(
        start: &Framebuffer,
        state: &DrawState,
        verts: &[Vertex<Vec4>],
        tris: &[[u32; 3]],
        context: &str,
    ) {
        let (mut want, mut got, mut lanes) = (start.clone(), start.clone(), start.clone());
        draw_tiled(&mut want, state, verts, tris, &|f: &Fragment<Vec4>| {
            f.varying
        });
        draw_tiled_spans(&mut got, state, verts, tris, &Colour { lanes: false });
        draw_tiled_spans(&mut lanes, state, verts, tris, &Colour { lanes: true });
        assert!(
            got == want,
            "{context}, {state:?}: per-fragment spans differ"
        );
        assert!(lanes == want, "{context}, {state:?}: lane spans differ");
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
                draw_tiled(&mut want, &pre, &v, &tris[..8], &|f: &Fragment<Vec4>| {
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
                // A centre anywhere (also just outside), corners within `size` pixels.
                let size = 0.3 + 7.0 * rng(&mut seed);
                let (cx, cy) = (
                    rng(&mut seed) * (w as f32 + 8.0) - 4.0,
                    rng(&mut seed) * (h as f32 + 8.0) - 4.0,
                );
                for _ in 0..3 {
                    let x = cx + (rng(&mut seed) - 0.5) * size;
                    let y = cy + (rng(&mut seed) - 0.5) * size;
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
                draw_tiled(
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
        draw_tiled(&mut dirty, &marks, &verts, &tris[..500], &|f: &Fragment<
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
                crate::draw(&mut want, &state, &verts, tris, |f| f.varying);
                let fused = DrawState {
                    clear_first: Some(c),
                    ..state
                };
                let mut serial = dirty.clone();
                crate::draw(&mut serial, &fused, &verts, tris, |f| f.varying);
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
                        draw_tiled(&mut tiled, &fused, &verts, tris, &|f: &Fragment<Vec4>| {
                            f.varying
                        });
                        draw_tiled_spans(&mut spans, &fused, &verts, tris, &Colour { lanes: true });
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
            draw_tiled_spans(
                &mut fresh,
                &state,
                &verts,
                &tris[..count],
                &Colour { lanes: true },
            );
            draw_tiled_spans_in(
                &mut reused,
                &state,
                &verts,
                &tris[..count],
                &Colour { lanes: true },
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
        let shader = |f: &Fragment<Vec4>| f.varying;
        type Write = fn(&mut Framebuffer, &DrawState, &[Vertex<Vec4>], &[[u32; 3]]);
        let writes: [(&str, Write); 4] = [
            ("tiled", |fb, st, v, t| {
                draw_tiled(fb, st, v, t, &|f: &Fragment<Vec4>| f.varying)
            }),
            ("spans", |fb, st, v, t| {
                draw_tiled_spans(fb, st, v, t, &Colour { lanes: true })
            }),
            ("serial", |fb, st, v, t| {
                crate::draw(fb, st, v, t, |f| f.varying)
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
                draw_tiled(fb, &st, v, &t[..1], &|f: &Fragment<Vec4>| f.varying);
            }),
            ("serial clear_first", |fb, v, t| {
                let st = DrawState {
                    clear_first: Some([0; 4]),
                    ..DrawState::default()
                };
                crate::draw(fb, &st, v, &t[..1], |f| f.varying);
            }),
        ];
        for (wname, write) in writes {
            for (cname, clear) in clears {
                let mut fb = Framebuffer::new(w, h);
                // A clear with nothing to clear, a draw without stencil, then the write.
                fb.clear(Vec4::ONE);
                draw_tiled(&mut fb, &DrawState::default(), &quad, &tris, &shader);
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
}
