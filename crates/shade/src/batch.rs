//! Merged draws: consecutive lit, one-sided, flat or smooth draws of equal raster state
//! lit one by one and rasterized as one.

use illume_material::{Face, Specialised};
use illume_math::{Vec3, Vec4};
use illume_mesh::Mesh;
use illume_raster::{Bins, DrawState, Framebuffer, Vertex};

use crate::draw::{VERTEX_CHUNK, clip_space, draw, drawn_colors, fill, vertex_colours};
use crate::shaders::{Constant, Eval, PhongLanes, Smooth};
use crate::{
    Coloring, Kernel, NormalSource, Scratch, ShadeModel, Surface, eye_vertex, normal_matrix,
};

/// Lit vertices of consecutive draws waiting to be rasterized as one: draws whose raster
/// state is equal (one-sided lighting, flat or smooth shading) are merged by
/// [`Batch::draw`] and drawn by [`Batch::flush`].
///
/// Merging gives the bytes of the separate draws: each draw's vertices are lit and
/// projected under its own matrices and lighting when it is added, and the rasterizer
/// sees the same triangles in the same order under the same state (a frame's pending
/// clear stays on the first of them). What merging saves is the per-draw fixed cost of
/// the rasterizer: its vertex table, binning and one parallel pass over the bands.
///
/// A Phong draw with the lane kernel is not merged, but it waits too, until the next
/// draw or flush: so that the last draw of a frame, whatever its shade model, can be
/// drawn and read back in one pass ([`Batch::flush_and_read_top_down`]). At most one
/// of the two waits at a time.
#[derive(Debug, Default)]
pub struct Batch {
    /// The raster state of the batch (its first draw's, clear included).
    state: Option<DrawState>,
    flat: bool,
    vertices: Vec<Vertex<Vec4>>,
    triangles: Vec<[u32; 3]>,
    bins: Bins<Vec4>,
    phong: Waiting,
}

/// A Phong draw with the lane kernel waiting in a [`Batch`]: its raster state, its
/// rasterizer vertices (clip position, eye position and normal), its triangles and
/// its lighting plan, in memory kept from draw to draw.
#[derive(Debug, Default)]
struct Waiting {
    /// `Some` while a draw waits.
    state: Option<DrawState>,
    vertices: Vec<Vertex<(Vec3, Vec3)>>,
    triangles: Vec<[u32; 3]>,
    plan: Option<Specialised>,
    bins: Bins<(Vec3, Vec3)>,
}

impl Waiting {
    /// Takes the draw of `surface` if it is a lit Phong draw with the lane kernel and no
    /// tracked colours (the draw [`draw`] gives [`PhongLanes`]): its vertex stage now,
    /// exactly as [`draw`] does it, its rasterization later. Whether it took it.
    fn take(
        &mut self,
        state: &DrawState,
        surface: &Surface<'_>,
        coloring: &Coloring<'_>,
        kernel: Kernel,
        scratch: &mut Scratch,
    ) -> bool {
        if surface.shading != ShadeModel::Phong || kernel != Kernel::Lanes {
            return false;
        }
        let Some((lighting, tracked)) = coloring.lit(surface.mesh.positions.len()) else {
            return false;
        };
        let Scratch {
            face,
            clip,
            face_colors,
            ..
        } = scratch;
        let mesh = clip_space(surface, face, clip);
        let n = mesh.positions.len();
        let tracked = drawn_colors(surface, tracked, face_colors).filter(|t| t.colors.len() >= n);
        if tracked.is_some() {
            return false;
        }
        if !matches!(
            Eval::planned(kernel, lighting, None, &mut self.plan),
            Eval::Specialised(_)
        ) {
            return false;
        }
        let nm = normal_matrix(surface.modelview);
        let clip = &clip[..];
        fill(&mut self.vertices, n, |i| Vertex {
            clip: clip[i],
            varying: eye_vertex(surface, nm, mesh, i),
        });
        self.triangles.clear();
        self.triangles.extend_from_slice(&mesh.triangles);
        self.state = Some(*state);
        true
    }

    /// Rasterizes the waiting draw, reading the frame back into `out` in the same pass
    /// when given; whether a draw was waiting.
    fn flush(&mut self, fb: &mut Framebuffer, out: Option<&mut Vec<[u8; 4]>>) -> bool {
        let (Some(state), Some(plan)) = (self.state.take(), &self.plan) else {
            return false;
        };
        let shader = PhongLanes(plan);
        illume_raster::draw_reading(
            fb,
            &state,
            &self.vertices,
            &self.triangles,
            &shader,
            &mut self.bins,
            out,
        );
        true
    }
}

/// Whether [`Batch::draw`] merges a draw of `surface` with `coloring` (lit, one-sided,
/// flat or smooth, fewer than [`Batch::MAX_TRIANGLES`] triangles) into a batch.
pub(crate) fn mergeable(surface: &Surface<'_>, coloring: &Coloring<'_>) -> bool {
    coloring.lit(0).is_some_and(|(l, _)| !l.model.two_side)
        && surface.shading != ShadeModel::Phong
        && surface.mesh.triangles.len() < Batch::MAX_TRIANGLES
}

impl Batch {
    /// The largest batch, in triangles: a draw that would take it past this is drawn
    /// after the batch is flushed, and a draw this large alone is never batched.
    pub const MAX_TRIANGLES: usize = illume_raster::BATCH;

    /// Whether a draw of `surface` under `state` joins the waiting draws (the same raster
    /// state and shade model, no clear of its own, room left).
    fn fits(&self, state: &DrawState, surface: &Surface<'_>) -> bool {
        self.state.is_some_and(|s| {
            state.clear_first.is_none()
                && DrawState {
                    clear_first: None,
                    ..s
                } == *state
                && self.flat == (surface.shading == ShadeModel::Flat)
                && self.triangles.len() + surface.mesh.triangles.len() <= Batch::MAX_TRIANGLES
                && self.vertices.len()
                    + surface.mesh.triangles.len() * 3
                    + surface.mesh.positions.len()
                    < u32::MAX as usize
        })
    }

    /// Whether [`Batch::draw`] of this draw only adds it to the batch, rasterizing
    /// nothing, with vertices few enough that its vertex stage runs on the calling thread
    /// (at most 2048 after the face-normal copy): then it needs no thread pool.
    #[must_use]
    pub fn joins_on_this_thread(
        &self,
        state: &DrawState,
        surface: &Surface<'_>,
        coloring: &Coloring<'_>,
    ) -> bool {
        let vertices = match surface.normals {
            NormalSource::Mesh => surface.mesh.positions.len(),
            NormalSource::Face => surface.mesh.triangles.len() * 3,
        };
        mergeable(surface, coloring)
            && vertices <= VERTEX_CHUNK
            && (self.is_empty() || self.fits(state, surface))
    }

    /// Whether no draw is waiting.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.state.is_none() && self.phong.state.is_none()
    }
}

impl Batch {
    /// Rasterizes the draws waiting in the batch (in the current rayon pool) and empties it.
    pub fn flush(&mut self, fb: &mut Framebuffer) {
        self.flush_reading(fb, None);
    }

    /// [`Batch::flush`], then [`Framebuffer::read_top_down`]`(out)`, in one pass over the
    /// bands ([`illume_raster::draw_reading`]): each band is read out by the
    /// thread that drew it, while its rows are in that core's cache. The same bytes in
    /// `fb` and `out`; an empty batch just reads.
    pub fn flush_and_read_top_down(&mut self, fb: &mut Framebuffer, out: &mut Vec<[u8; 4]>) {
        if !self.flush_reading(fb, Some(&mut *out)) {
            fb.read_top_down(out);
        }
    }

    /// Rasterizes what waits, reading the frame into `out` in the same pass when given;
    /// whether anything waited. At most one of the two waits (a Phong draw flushes the
    /// merged draws before it waits, a merged draw flushes a waiting Phong draw first).
    fn flush_reading(&mut self, fb: &mut Framebuffer, mut out: Option<&mut Vec<[u8; 4]>>) -> bool {
        debug_assert!(self.state.is_none() || self.phong.state.is_none());
        if self.phong.flush(fb, out.as_deref_mut()) {
            return true;
        }
        let Some(state) = self.state.take() else {
            return false;
        };
        let Batch {
            flat,
            vertices,
            triangles,
            bins,
            ..
        } = self;
        if *flat {
            let shader = Constant(|v: &Vec4, _| *v);
            illume_raster::draw_reading(fb, &state, vertices, triangles, &shader, bins, out);
        } else {
            illume_raster::draw_reading(fb, &state, vertices, triangles, &Smooth, bins, out);
        }
        vertices.clear();
        triangles.clear();
        true
    }

    /// [`draw`], merged with the draws waiting in the batch when it can be (lit,
    /// one-sided, flat or smooth, not larger than [`Batch::MAX_TRIANGLES`], and the same
    /// raster state with no clear of its own): the same bytes once [`Batch::flush`]ed. A
    /// draw that cannot be merged flushes the batch first and is drawn at once.
    pub fn draw(
        &mut self,
        fb: &mut Framebuffer,
        state: &DrawState,
        surface: &Surface<'_>,
        coloring: &Coloring<'_>,
        kernel: Kernel,
        scratch: &mut Scratch,
    ) {
        if !mergeable(surface, coloring) {
            self.flush(fb);
            if !self.phong.take(state, surface, coloring, kernel, scratch) {
                draw(fb, state, surface, coloring, kernel, scratch);
            }
            return;
        }
        // A waiting Phong draw is drawn before the draws merged after it.
        self.phong.flush(fb, None);
        let flat = surface.shading == ShadeModel::Flat;
        if !self.fits(state, surface) {
            self.flush(fb);
            self.state = Some(*state);
            self.flat = flat;
        }
        let base = self.vertices.len();
        lit_vertices(surface, coloring, kernel, scratch, &mut self.vertices);
        let n = (self.vertices.len() - base) as u32;
        let mesh: &Mesh = match surface.normals {
            NormalSource::Mesh => surface.mesh,
            NormalSource::Face => &scratch.face,
        };
        // A triangle indexing past this draw's vertices is skipped, as the rasterizer skips
        // it in a draw of its own (in the batch it would reach another draw's vertices).
        let base = base as u32;
        self.triangles.extend(
            mesh.triangles
                .iter()
                .filter(|t| t.iter().all(|&i| i < n))
                .map(|t| t.map(|i| i + base)),
        );
    }
}

/// The front colours of a lit, one-sided, flat or smooth draw, appended to `out` as the
/// rasterizer's vertices (what [`draw`] draws them with).
pub(crate) fn lit_vertices(
    surface: &Surface<'_>,
    coloring: &Coloring<'_>,
    kernel: Kernel,
    scratch: &mut Scratch,
    out: &mut Vec<Vertex<Vec4>>,
) {
    let Some((lighting, tracked)) = coloring.lit(surface.mesh.positions.len()) else {
        return;
    };
    let Scratch {
        face,
        clip,
        eyes,
        front,
        fast,
        face_colors,
        ..
    } = scratch;
    let mesh = clip_space(surface, face, clip);
    let n = mesh.positions.len();
    let tracked = drawn_colors(surface, tracked, face_colors).filter(|t| t.colors.len() >= n);
    let general = lighting;
    let lighting = Eval::planned(kernel, lighting, tracked.map(|t| t.tracking), fast);
    let nm = normal_matrix(surface.modelview);
    fill(eyes, n, |i| eye_vertex(surface, nm, mesh, i));
    let colors = tracked.map(|t| t.colors);
    vertex_colours(&lighting, kernel, general, eyes, colors, Face::Front, front);
    out.extend(
        clip.iter()
            .zip(front.iter())
            .map(|(&clip, &varying)| Vertex { clip, varying }),
    );
}
