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
//! A [`DrawState::clear_first`] is done in step 3, by each band before the first batch;
//! [`draw_reading`]'s read-back too, by each band after the last one.
//!
//! The thread count is the rayon pool's the call runs in (`ThreadPool::install`).

use rayon::prelude::*;

use crate::framebuffer::Target;
use crate::raster::{VertexTable, rasterize_all};
use crate::{CullFace, DrawState, Framebuffer, Rect, SetupTriangle, SpanShader, Varying, Vertex};

/// Rows per band (tile height).
///
/// Half llvmpipe's 64: a 1080p band's colour and depth (480 KB) stay in a core's L2 cache
/// between the clear and the draws, and twice as many bands balance the threads better.
/// Measured side by side against 64 (`xtask bench --no-mesa`, 3 alternations): eight-lights
/// and the phong scenes 5-10% faster, dense the same; 16 was no better.
pub(crate) const TILE_ROWS: u32 = 32;
/// Triangles set up and binned per batch: the most set-up triangles a draw holds at once.
pub const BATCH: usize = 1 << 14;
/// Triangles per parallel setup-and-binning task.
pub(crate) const SETUP_CHUNK: usize = 1024;

/// The memory a tiled draw works in: the vertex table, and the set-up triangles of two
/// batches with their band lists (one batch drawn while the next is set up).
///
/// [`draw`] keeps it between draws, so a draw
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

/// Draws an indexed triangle list into `fb` with `shader`, on the threads of the current
/// rayon pool (the viewport `state.viewport`, depth range [0, 1]).
///
/// `state.clear_first` clears first, `state.scissor` restricts the draw, `state.cull`
/// culls. The triangles are set up [`BATCH`] at a time in parallel chunks, binned into
/// bands of 32 rows, and the bands are rasterized in parallel (see the module docs); the
/// bytes are those of [`crate::reference::draw`] with `shader.fragment`, whatever the
/// thread count (tested). Vertices are transformed once and shared by the triangles that
/// index them. `bins` is the memory the draw works in: pass the same one to every draw
/// and, once it has grown, a draw allocates nothing (see [`Bins`]).
///
/// Any `Fn(&Fragment<V>) -> Vec4 + Sync` closure is a shader ([`SpanShader`]), and so is
/// a type that shades [`illume_math::lanes::LANES`] pixels at once:
///
/// ```
/// use illume_math::lanes::{LANES, Lane};
/// use illume_math::{Vec2, Vec4};
/// use illume_raster::{Bins, DrawState, Fragment, Framebuffer, Span, SpanShader, Vertex, draw};
///
/// struct Red;
/// impl SpanShader<Vec2> for Red {
///     fn fragment(&self, f: &Fragment<Vec2>) -> Vec4 { Vec4::new(f.varying.x, 0.0, 0.0, 1.0) }
///     fn span(&self, s: &Span<'_, Vec2>) -> [Lane; 4] {
///         let w = &s.weights;
///         let x: Lane = core::array::from_fn(|k| {
///             s.varying[0].x * w[0][k] + s.varying[1].x * w[1][k] + s.varying[2].x * w[2][k]
///         });
///         [x, [0.0; LANES], [0.0; LANES], [1.0; LANES]]
///     }
/// }
/// let v = |x: f32, y: f32| Vertex { clip: Vec4::new(x, y, 0.0, 1.0), varying: Vec2::new(x, y) };
/// let verts = [v(-1.0, -1.0), v(1.0, -0.8), v(0.2, 1.0)];
/// let mut bins = Bins::default();
/// let (mut a, mut b) = (Framebuffer::new(300, 200), Framebuffer::new(300, 200));
/// draw(&mut a, &DrawState::default(), &verts, &[[0, 1, 2]], &Red, &mut bins);
/// let closure = |f: &Fragment<Vec2>| Vec4::new(f.varying.x, 0.0, 0.0, 1.0);
/// draw(&mut b, &DrawState::default(), &verts, &[[0, 1, 2]], &closure, &mut bins);
/// assert_eq!(a, b);
/// assert_ne!(a.color_at(150, 100), Some([0, 0, 0, 0]));
/// ```
pub fn draw<V, S>(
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
    draw_reading(fb, state, vertices, triangles, shader, bins, None);
}

/// [`draw`], then, with `read`, [`Framebuffer::read_top_down`]`(read)`: the same bytes
/// in `fb` and in the image, but each band is read out by the thread that drew it, right
/// after its last triangle, while its rows are still in that core's cache (the last draw
/// of a frame, when a program reads the frame back next). `None` is [`draw`].
///
/// ```
/// use illume_math::Vec4;
/// use illume_raster::{Bins, DrawState, Framebuffer, Vertex, draw, draw_reading};
///
/// let v = |x: f32, y: f32| Vertex { clip: Vec4::new(x, y, 0.0, 1.0), varying: Vec4::new(x, y, 1.0, 1.0) };
/// let verts = [v(-1.0, -1.0), v(1.0, -0.8), v(0.2, 1.0)];
/// let shade = |f: &illume_raster::Fragment<Vec4>| f.varying;
/// let (mut a, mut b) = (Framebuffer::new(70, 50), Framebuffer::new(70, 50));
/// let (mut bins, mut image) = (Bins::default(), Vec::new());
/// draw(&mut a, &DrawState::default(), &verts, &[[0, 1, 2]], &shade, &mut bins);
/// draw_reading(&mut b, &DrawState::default(), &verts, &[[0, 1, 2]], &shade, &mut bins, Some(&mut image));
/// let mut expected = Vec::new();
/// a.read_top_down(&mut expected);
/// assert_eq!((a, image), (b, expected));
/// ```
pub fn draw_reading<V, S>(
    fb: &mut Framebuffer,
    state: &DrawState,
    vertices: &[Vertex<V>],
    triangles: &[[u32; 3]],
    shader: &S,
    bins: &mut Bins<V>,
    read: Option<&mut Vec<[u8; 4]>>,
) where
    V: Varying + Send + Sync,
    S: SpanShader<V>,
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
        if let Some(image) = read {
            fb.read_top_down(image);
        }
        return;
    }
    let table = std::mem::replace(&mut bins.table, VertexTable::empty());
    let table = VertexTable::new_par_in(w, h, state.viewport, vertices, table);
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
    let stencil_dirty = !fb.stencil_known_zero();
    let band_work = |b: usize, band: &mut Target<'_>, chunks: &[Binned<V>], clear| {
        if let Some(c) = clear {
            band.clear_rgba8(c, stencil_dirty);
        }
        for chunk in chunks {
            let tris = chunk.band(b).iter().map(|&i| &chunk.setups[i as usize]);
            rasterize_all(band, rect, tris, state, shader);
        }
    };
    let draw = |fb: &mut Framebuffer, chunks: &[Binned<V>], clear: Option<[u8; 4]>| {
        fb.par_bands_writing(TILE_ROWS, writes_stencil)
            .with_max_len(1)
            .for_each(|(b, mut band)| band_work(b, &mut band, chunks, clear));
    };
    // The last batch with `read`: band `b` (GL rows `32 b..`, bottom up) is the `b`-th
    // chunk of the top-down image counted from its end, its rows in reverse order (in
    // the band's order when the framebuffer is top-down too).
    let draw_and_copy = |fb: &mut Framebuffer,
                         chunks: &[Binned<V>],
                         clear: Option<[u8; 4]>,
                         out: &mut [[u8; 4]]| {
        let row = w as usize;
        fb.par_bands_writing(TILE_ROWS, writes_stencil)
            .zip(out.par_rchunks_mut(row * TILE_ROWS as usize))
            .with_max_len(1)
            .for_each(|((b, mut band), image)| {
                band_work(b, &mut band, chunks, clear);
                if band.top_down {
                    image.copy_from_slice(band.color);
                    return;
                }
                for (dst, src) in image
                    .chunks_exact_mut(row)
                    .zip(band.color.chunks_exact(row).rev())
                {
                    dst.copy_from_slice(src);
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
    match read {
        Some(image) => {
            image.resize(fb.color().len(), [0; 4]);
            draw_and_copy(fb, &current[..n], clear, image);
        }
        None => draw(fb, &current[..n], clear),
    }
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

/// Set-up alone, for `cargo xtask bench --limit`'s set-up floor: the vertex table and
/// every triangle clipped, snapped, culled and given its planes, in [`SETUP_CHUNK`]
/// chunks on rayon's threads as [`draw`] does, without binning or rasterizing. Returns
/// how many triangles were set up.
#[doc(hidden)]
pub fn set_up_only<V: Varying + Send + Sync>(
    width: u32,
    height: u32,
    cull: CullFace,
    vertices: &[Vertex<V>],
    triangles: &[[u32; 3]],
) -> usize {
    let table = VertexTable::new_par_in(width, height, None, vertices, VertexTable::empty());
    triangles
        .par_chunks(SETUP_CHUNK)
        .map(|chunk| {
            let mut n = 0usize;
            table.setup_triangles(cull, vertices, chunk, |t| {
                std::hint::black_box(&t);
                n += 1;
            });
            n
        })
        .sum()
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
mod tests;
