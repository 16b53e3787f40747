//! Binning and tile-parallel rasterization: one draw call over all cores, the same bytes as one thread.
//!
//! 1. **Batches.** Triangles are set up [`BATCH`] at a time (in parallel,
//!    in chunks whose results are concatenated in draw order), so memory stays
//!    bounded for meshes of millions of triangles.
//! 2. **Bins.** Each set-up triangle is appended, in draw order, to the bin of
//!    every band of [`TILE_ROWS`] framebuffer rows its bounding box touches.
//! 3. **Tiles in parallel.** The bands are disjoint mutable views
//!    ([`Framebuffer::bands`]); rayon renders them concurrently, each band
//!    running its bin in order. Every pixel therefore sees exactly the
//!    fragments of a serial draw, in the same order, whatever the thread
//!    count or scheduling: the output is identical.
//!
//! The thread count is the rayon pool's the call runs in (`ThreadPool::install`).

use illume_math::Vec4;
use rayon::prelude::*;

use crate::raster::{VertexTable, rasterize};
use crate::{DrawState, Fragment, Framebuffer, SetupTriangle, Varying, Vertex};

/// Rows per band (tile height), llvmpipe's tile size.
pub const TILE_ROWS: u32 = 64;
/// Triangles set up and binned per batch.
pub const BATCH: usize = 1 << 14;
/// Triangles per parallel setup task.
const SETUP_CHUNK: usize = 1024;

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
    let (w, h) = (fb.width(), fb.height());
    let rect = match state.scissor {
        Some(s) => s.intersect(&fb.rect()),
        None => fb.rect(),
    };
    if rect.is_empty() || vertices.is_empty() {
        return;
    }
    let table = VertexTable::new_par(w, h, vertices);
    let nbands = h.div_ceil(TILE_ROWS) as usize;
    let mut bins: Vec<Vec<u32>> = vec![Vec::new(); nbands];
    for batch in triangles.chunks(BATCH) {
        let setups: Vec<SetupTriangle<V>> = batch
            .par_chunks(SETUP_CHUNK)
            .flat_map_iter(|chunk| {
                let mut out = Vec::with_capacity(chunk.len());
                table.setup_triangles(state.cull, vertices, chunk, |t| out.push(t));
                out
            })
            .collect();
        for bin in &mut bins {
            bin.clear();
        }
        for (i, t) in setups.iter().enumerate() {
            let b = t.bounds().intersect(&rect);
            if b.is_empty() {
                continue;
            }
            for bin in &mut bins[(b.y0 / TILE_ROWS) as usize..=((b.y1 - 1) / TILE_ROWS) as usize] {
                bin.push(i as u32);
            }
        }
        fb.bands(TILE_ROWS)
            .into_par_iter()
            .zip(bins.par_iter())
            .with_max_len(1)
            .for_each(|(mut band, bin)| {
                let mut sh = |f: &Fragment<V>| shader(f);
                for &i in bin {
                    rasterize(&mut band, rect, &setups[i as usize], state, &mut sh);
                }
            });
    }
}
