//! Shading interpolation: flat, Gouraud and Phong as three uses of one rasterizer.
//!
//! Conventions: eye space is GL's (the eye at the origin looking down -z); positions and
//! normals reach the lighting equation in eye space; colours stay unclamped until the
//! lighting equation clamps primary and secondary, and the rasterizer clamps the final
//! fragment colour when it stores it in 8 bits.
//!
//! What each [`ShadeModel`] interpolates:
//!
//! 1. **Flat** (`glShadeModel(GL_FLAT)`): lighting per vertex; every fragment takes the
//!    colour of the triangle's provoking vertex (its last), even after clipping.
//! 2. **Smooth** (Gouraud): lighting per vertex; `primary + secondary` interpolated
//!    perspective-correctly, clamped per fragment. (GL interpolates the two colours and
//!    sums them; interpolation is linear, so interpolating the sum is the same.)
//! 3. **Phong**: the eye-space position and the eye-space normal interpolated
//!    perspective-correctly, the normal renormalised per fragment
//!    (`n * (1 / sqrt(n.n))`, zero stays zero), and the lighting equation evaluated per
//!    fragment, with the facing of the triangle for two-sided lighting.
//!
//! With `two_side` on, smooth and flat shading light each vertex twice (front material
//! with `n`, back material with `-n`) and the fragment picks by its triangle's facing.
//!
//! The vertex stage is GL's: `clip = (P * MV) p`, `eye = MV p` (divided by its w when
//! that is neither 0 nor 1), `n_eye = (MV^-1)^T n` on the upper 3x3 ([`normal_matrix`]),
//! then `GL_NORMALIZE` ([`transform_normal`]).
//!
//! One way to draw: [`draw`] with a [`Kernel`] (the lighting implementation; the
//! default, [`Kernel::Lanes`], is what illume-render and the GL context use) in the memory
//! of a [`Scratch`]; a [`Batch`] merges consecutive draws of equal raster state into one
//! rasterizer draw ([`Batch::draw`], [`Batch::flush`]).
//!
//! ```
//! use illume_material::{Lighting, LightModel, Material};
//! use illume_light::Light;
//! use illume_math::{Mat4, Vec3, Vec4};
//! use illume_raster::{DrawState, Framebuffer};
//! use illume_shade::{Coloring, Kernel, NormalSource, Scratch, ShadeModel, Surface, draw};
//!
//! let sphere = illume_mesh::sphere(1.0, 16, 8);
//! let view = Mat4::from_translation(Vec3::new(0.0, 0.0, -4.0));
//! let mut lighting = Lighting::new(LightModel::default(), Material::default(), Material::default());
//! lighting.add_light(&Light::gl_default(0), Mat4::IDENTITY);
//! let mut fb = Framebuffer::new(32, 32);
//! fb.clear(Vec4::new(0.0, 0.0, 0.0, 1.0));
//! let surface = Surface {
//!     mesh: &sphere,
//!     normals: NormalSource::Mesh,
//!     normalize: true,
//!     shading: ShadeModel::Phong,
//!     modelview: view,
//!     // gluPerspective(90, 1, 1, 10) written out
//!     projection: Mat4::from_cols(Vec4::X, Vec4::Y, Vec4::new(0.0, 0.0, -11.0 / 9.0, -1.0), Vec4::new(0.0, 0.0, -20.0 / 9.0, 0.0)),
//! };
//! let mut scratch = Scratch::default();
//! draw(&mut fb, &DrawState::default(), &surface, &Coloring::Lit(&lighting), Kernel::default(), &mut scratch);
//! let centre = fb.color_at(16, 16).unwrap();
//! assert!(centre[0] > 200, "the sphere faces the default light: {centre:?}");
//! ```

use illume_material::{Face, Lighting, Specialised};
use illume_math::lanes::{F32s, LANES, Lane, U32s, V3s, dot3, load3, normalize3_or_zero};
use illume_math::{Mat3, Mat4, Vec3, Vec4};
use illume_mesh::Mesh;
use illume_raster::{Bins, DrawState, Fragment, Framebuffer, Span, SpanShader, Varying, Vertex};
use rayon::prelude::*;

/// Vertices per parallel task of the vertex stage.
const VERTEX_CHUNK: usize = 2048;

/// How colour varies over a triangle.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum ShadeModel {
    /// `glShadeModel(GL_FLAT)`: the provoking (last) vertex's lit colour.
    Flat,
    /// `glShadeModel(GL_SMOOTH)`, Gouraud: lit colours per vertex, interpolated.
    #[default]
    Smooth,
    /// Phong: position and normal interpolated, the lighting equation per pixel.
    Phong,
}

/// Where the normals come from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum NormalSource {
    /// The mesh's own per-vertex normals.
    #[default]
    Mesh,
    /// Each triangle's geometric normal (face normals): [`Mesh::with_face_normals`].
    Face,
}

/// One object to draw: its mesh, how it is shaded and the matrices it is drawn under.
#[derive(Clone, Copy, Debug)]
pub struct Surface<'a> {
    /// The triangles, object space.
    pub mesh: &'a Mesh,
    /// Mesh normals or face normals.
    pub normals: NormalSource,
    /// `GL_NORMALIZE`: renormalise eye-space normals per vertex.
    pub normalize: bool,
    /// Flat, smooth or phong.
    pub shading: ShadeModel,
    /// The modelview `MV` (camera times object transform).
    pub modelview: Mat4,
    /// The projection `P`.
    pub projection: Mat4,
}

/// Where fragment colours come from.
#[derive(Clone, Copy, Debug)]
pub enum Coloring<'a> {
    /// `GL_LIGHTING` on: the lighting equation (lights already in eye space).
    Lit(&'a Lighting),
    /// `GL_LIGHTING` off: this colour everywhere (the current `glColor`).
    Unlit(Vec4),
}

/// The normal matrix: the inverse transpose of the modelview's upper-left 3x3,
/// `N = (M3^-1)^T`.
///
/// A singular (or non-finite) modelview, such as one containing a shadow matrix, has no
/// inverse; GL leaves that undefined and Mesa uses the identity (GL-REFERENCE.md D7),
/// and so do we.
pub fn normal_matrix(modelview: Mat4) -> Mat3 {
    let m = Mat3::from_mat4(modelview);
    let det = m.determinant();
    if det == 0.0 || !det.is_finite() {
        return Mat3::IDENTITY;
    }
    m.inverse().transpose()
}

/// An eye-space normal: `n_eye = N n`, then under `GL_NORMALIZE` `n_eye * (1 / sqrt(n_eye.n_eye))`.
///
/// A zero (or non-finite-length) normal under `GL_NORMALIZE` becomes zero: it then gets
/// no diffuse or specular light, only emission and ambient, which is what Mesa's NaN
/// dots amount to (GL-REFERENCE.md D6). Without `GL_NORMALIZE` the normal is used as is,
/// so non-unit normals scale the diffuse term before the clamp, as in GL.
#[inline]
pub fn transform_normal(normal_matrix: Mat3, n: Vec3, normalize: bool) -> Vec3 {
    let e = normal_matrix * n;
    if normalize { renormalize(e) } else { e }
}

/// `v * (1 / sqrt(v.v))`, with zero for zero, denormal-underflowing or non-finite lengths.
#[inline]
fn renormalize(v: Vec3) -> Vec3 {
    let len2 = v.dot(v);
    if len2 > 0.0 && len2.is_finite() {
        v * (1.0 / len2.sqrt())
    } else {
        illume_math::normalize_or_zero(v)
    }
}

/// The eye-space point of a modelview product: `V.xyz / V.w`, or `V.xyz` when w is 0 or 1.
#[inline]
fn eye_point(v: Vec4) -> Vec3 {
    if v.w == 1.0 || v.w == 0.0 {
        v.truncate()
    } else {
        v.truncate() / v.w
    }
}

fn face_of(front_facing: bool) -> Face {
    if front_facing {
        Face::Front
    } else {
        Face::Back
    }
}

/// Which implementation of the lighting equation shades vertices and pixels.
///
/// There are three. `General` and `Specialised` give identical pixels; `Lanes`, the
/// default, differs from them only by its `pow` (within a quarter of an 8-bit level per
/// channel before rounding, tested), and is the kernel illume's renders are checked
/// against Mesa's with.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Kernel {
    /// [`Kernel::Specialised`] with phong pixels, and the vertices of Gouraud and flat draws
    /// without separate specular (where the vertex colour is the clamped primary colour),
    /// lit [`illume_material::LANES`] at a time ([`Specialised::eval_lanes`]: structure of
    /// arrays, `pow` by squaring or by polynomials). The default.
    #[default]
    Lanes,
    /// The lighting analysed once per draw ([`illume_material::Specialised`]):
    /// constants hoisted, one monomorphised kernel per light kind, scalar per pixel.
    Specialised,
    /// The straightforward reference: [`Lighting::eval`] at every vertex or pixel.
    General,
}

/// `(w0 v0 + w1 v1) + w2 v2` of one component in lanes: [`illume_raster::Varying::combine`]'s order.
#[inline(always)]
fn combine_lanes(v: [f32; 3], w: &V3s) -> Lane {
    (F32s::splat(v[0]) * w[0] + F32s::splat(v[1]) * w[1] + F32s::splat(v[2]) * w[2]).to_array()
}

/// `sum_i w_i[k] c_i` per channel and lane: [`illume_raster::Varying::combine`] of a `Vec4`, in lanes.
#[inline(always)]
fn combine4(v: [&Vec4; 3], w: &[Lane; 3]) -> [Lane; 4] {
    let w = load3(w);
    let c = |i: usize| combine_lanes([v[0][i], v[1][i], v[2][i]], &w);
    [c(0), c(1), c(2), c(3)]
}

/// `sum_i w_i[k] v_i` per component and lane: `Vec3` [`illume_raster::Varying::combine`], in lanes.
#[inline(always)]
fn combine3(v: [&Vec3; 3], w: &V3s) -> V3s {
    let c = |i: usize| F32s::from_array(combine_lanes([v[0][i], v[1][i], v[2][i]], w));
    [c(0), c(1), c(2)]
}

/// Interpolated colours (Gouraud): the varying itself, combined in lanes (the same bits).
struct Smooth;

impl SpanShader<Vec4> for Smooth {
    fn fragment(&self, f: &Fragment<Vec4>) -> Vec4 {
        f.varying
    }
    #[inline(always)]
    fn span(&self, s: &Span<'_, Vec4>) -> [[f32; LANES]; 4] {
        combine4(s.varying, &s.weights)
    }
}

/// Two-sided interpolated colours: front or back by the triangle's facing.
struct SmoothTwoSided;

impl SpanShader<(Vec4, Vec4)> for SmoothTwoSided {
    fn fragment(&self, f: &Fragment<(Vec4, Vec4)>) -> Vec4 {
        if f.front_facing {
            f.varying.0
        } else {
            f.varying.1
        }
    }
    #[inline(always)]
    fn span(&self, s: &Span<'_, (Vec4, Vec4)>) -> [[f32; LANES]; 4] {
        let [a, b, c] = s.varying;
        if s.front_facing {
            combine4([&a.0, &b.0, &c.0], &s.weights)
        } else {
            combine4([&a.1, &b.1, &c.1], &s.weights)
        }
    }
}

/// One colour per triangle (flat shading, unlit): `pick` of the provoking vertex.
struct Constant<F>(F);

impl<V: Varying, F: Fn(&V, bool) -> Vec4 + Sync> SpanShader<V> for Constant<F> {
    fn fragment(&self, f: &Fragment<V>) -> Vec4 {
        (self.0)(&f.provoking, f.front_facing)
    }
    #[inline(always)]
    fn span(&self, s: &Span<'_, V>) -> [[f32; LANES]; 4] {
        let c = (self.0)(s.provoking, s.front_facing).to_array();
        [[c[0]; LANES], [c[1]; LANES], [c[2]; LANES], [c[3]; LANES]]
    }
}

/// Phong with the lane kernel: position and normal combined in lanes, the normal
/// renormalised as [`renormalize`] does, then [`Specialised::eval_lanes`].
struct PhongLanes<'a>(&'a Specialised);

impl SpanShader<(Vec3, Vec3)> for PhongLanes<'_> {
    fn fragment(&self, f: &Fragment<(Vec3, Vec3)>) -> Vec4 {
        let (p, n) = f.varying;
        self.0
            .eval(p, renormalize(n), face_of(f.front_facing))
            .color()
    }
    fn span(&self, s: &Span<'_, (Vec3, Vec3)>) -> [[f32; LANES]; 4] {
        let [a, b, c] = s.varying;
        let w = load3(&s.weights);
        let mut p = combine3([&a.0, &b.0, &c.0], &w);
        let mut n = combine3([&a.1, &b.1, &c.1], &w);
        // Masked-out lanes repeat a live one, so that they cannot send the group to the
        // scalar fallback.
        let all = (1u32 << LANES) - 1;
        if s.live != 0 && s.live & all != all {
            let live = s.live.trailing_zeros() as usize;
            let mut keep = [0u32; LANES];
            for (k, m) in keep.iter_mut().enumerate() {
                *m = if s.is_live(k) { !0 } else { 0 };
            }
            let keep = U32s::from_array(keep);
            for v in p.iter_mut().chain(n.iter_mut()) {
                *v = keep.select(*v, F32s::splat(v.to_array()[live]));
            }
        }
        // `renormalize` in lanes: n (1 / sqrt(n.n)) where n.n is positive and finite
        // (`normalize3_or_zero`), `normalize_or_zero` lane by lane elsewhere.
        let len2 = dot3(&n, &n);
        let ok = len2.simd_gt(F32s::ZERO) & len2.simd_lt(F32s::INFINITY);
        let raw = [n[0].to_array(), n[1].to_array(), n[2].to_array()];
        let mut n = normalize3_or_zero(&n).map(F32s::to_array);
        if !ok.all() {
            let ok = ok.to_bitmask();
            for k in 0..LANES {
                if ok & (1 << k) == 0 {
                    let v =
                        illume_math::normalize_or_zero(Vec3::new(raw[0][k], raw[1][k], raw[2][k]));
                    for (i, c) in n.iter_mut().enumerate() {
                        c[k] = v[i];
                    }
                }
            }
        }
        let p = [p[0].to_array(), p[1].to_array(), p[2].to_array()];
        self.0.eval_lanes(&p, &n, face_of(s.front_facing))
    }
}

/// The colours [`Specialised::eval_lanes`] gives the points `eyes` (eye position, normal)
/// for `face`, [`LANES`] at a time, chunks over rayon's threads, into `out` (resized).
///
/// A last, partial group repeats its first point in the unused lanes (a real point, so
/// the group is not sent to the scalar fallback by padding).
fn lit_lanes(fast: &Specialised, eyes: &[(Vec3, Vec3)], face: Face, out: &mut Vec<Vec4>) {
    out.clear();
    out.resize(eyes.len(), Vec4::ZERO);
    let chunk = |(out, eyes): (&mut [Vec4], &[(Vec3, Vec3)])| {
        for (out, group) in out.chunks_mut(LANES).zip(eyes.chunks(LANES)) {
            let mut p = [[0.0f32; LANES]; 3];
            let mut n = [[0.0f32; LANES]; 3];
            for k in 0..LANES {
                let (pk, nk) = group.get(k).unwrap_or(&group[0]);
                for i in 0..3 {
                    p[i][k] = pk[i];
                    n[i][k] = nk[i];
                }
            }
            let c = fast.eval_lanes(&p, &n, face);
            for (k, o) in out.iter_mut().enumerate() {
                *o = Vec4::new(c[0][k], c[1][k], c[2][k], c[3][k]);
            }
        }
    };
    // One chunk (one task) on this thread, without rayon.
    if eyes.len() <= VERTEX_CHUNK {
        chunk((out, eyes));
    } else {
        out.par_chunks_mut(VERTEX_CHUNK)
            .zip(eyes.par_chunks(VERTEX_CHUNK))
            .for_each(chunk);
    }
}

/// The lit colour of one point with the general or the specialised kernel (the lane
/// kernel's scalar points use the specialised one); both give the same bits.
enum Eval<'a> {
    General(&'a Lighting),
    Specialised(&'a Specialised),
}

impl Eval<'_> {
    #[inline(always)]
    fn eval(&self, p: Vec3, n: Vec3, face: Face) -> illume_material::LitColor {
        match self {
            Eval::General(l) => l.eval(p, n, face),
            Eval::Specialised(s) => s.eval(p, n, face),
        }
    }
}

/// The memory [`draw`] works in, kept between draws: the face-normal copy of a mesh,
/// the vertex stage's outputs (clip positions, eye-space points, lit colours, the
/// rasterizer's vertices), the specialised lighting and the rasterizer's [`Bins`] for
/// each varying.
///
/// A draw allocates nothing once these have grown to the size of the largest draw so
/// far: a program that draws the same frame again through one `Scratch` allocates
/// nothing in illume-shade or illume-raster. It holds no pixels and no state that
/// changes a result: any `Scratch` gives the same bytes as a new one.
#[derive(Debug, Default)]
pub struct Scratch {
    face: Mesh,
    clip: Vec<Vec4>,
    eyes: Vec<(Vec3, Vec3)>,
    front: Vec<Vec4>,
    back: Vec<Vec4>,
    unlit: Vec<Vertex<()>>,
    smooth: Vec<Vertex<Vec4>>,
    two_sided: Vec<Vertex<(Vec4, Vec4)>>,
    phong: Vec<Vertex<(Vec3, Vec3)>>,
    fast: Option<Specialised>,
    bins_unlit: Bins<()>,
    bins_smooth: Bins<Vec4>,
    bins_two_sided: Bins<(Vec4, Vec4)>,
    bins_phong: Bins<(Vec3, Vec3)>,
}

/// Lit vertices of consecutive draws waiting to be rasterized as one: draws whose raster
/// state is equal (one-sided lighting, flat or smooth shading) are merged by
/// [`Batch::draw`] and drawn by [`Batch::flush`].
///
/// Merging gives the bytes of the separate draws: each draw's vertices are lit and
/// projected under its own matrices and lighting when it is added, and the rasterizer
/// sees the same triangles in the same order under the same state (a frame's pending
/// clear stays on the first of them). What merging saves is the per-draw fixed cost of
/// the rasterizer: its vertex table, binning and one parallel pass over the bands.
#[derive(Debug, Default)]
pub struct Batch {
    /// The raster state of the batch (its first draw's, clear included).
    state: Option<DrawState>,
    flat: bool,
    vertices: Vec<Vertex<Vec4>>,
    triangles: Vec<[u32; 3]>,
    bins: Bins<Vec4>,
}

/// Whether [`Batch::draw`] merges a draw of `surface` with `coloring` (lit, one-sided,
/// flat or smooth, fewer than [`Batch::MAX_TRIANGLES`] triangles) into a batch.
fn mergeable(surface: &Surface<'_>, coloring: &Coloring<'_>) -> bool {
    matches!(coloring, Coloring::Lit(l) if !l.model.two_side)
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
        self.state.is_none()
    }
}

impl Batch {
    /// Rasterizes the draws waiting in the batch (in the current rayon pool) and empties it.
    pub fn flush(&mut self, fb: &mut Framebuffer) {
        let Some(state) = self.state.take() else {
            return;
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
            illume_raster::draw(fb, &state, vertices, triangles, &shader, bins);
        } else {
            illume_raster::draw(fb, &state, vertices, triangles, &Smooth, bins);
        }
        vertices.clear();
        triangles.clear();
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
            draw(fb, state, surface, coloring, kernel, scratch);
            return;
        }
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
fn lit_vertices(
    surface: &Surface<'_>,
    coloring: &Coloring<'_>,
    kernel: Kernel,
    scratch: &mut Scratch,
    out: &mut Vec<Vertex<Vec4>>,
) {
    let Coloring::Lit(lighting) = *coloring else {
        return;
    };
    let Scratch {
        face,
        clip,
        eyes,
        front,
        fast,
        ..
    } = scratch;
    let mesh = clip_space(surface, face, clip);
    let n = mesh.positions.len();
    let general = lighting;
    let lighting = match kernel {
        Kernel::General => Eval::General(lighting),
        Kernel::Specialised | Kernel::Lanes => {
            match fast {
                Some(f) => f.replan(lighting),
                None => *fast = Some(Specialised::new(lighting)),
            }
            match fast {
                Some(f) => Eval::Specialised(f),
                None => Eval::General(lighting),
            }
        }
    };
    let nm = normal_matrix(surface.modelview);
    fill(eyes, n, |i| {
        let p = mesh.positions[i];
        let nrm = mesh.normals.get(i).copied().unwrap_or(Vec3::ZERO);
        (
            eye_point(surface.modelview * p.extend(1.0)),
            transform_normal(nm, nrm, surface.normalize),
        )
    });
    match (&lighting, kernel) {
        (Eval::Specialised(fast), Kernel::Lanes) if !general.model.separate_specular => {
            lit_lanes(fast, eyes, Face::Front, front)
        }
        _ => fill(front, n, |i| {
            let (p, nrm) = eyes[i];
            let c = lighting.eval(p, nrm, Face::Front);
            c.primary + c.secondary
        }),
    }
    out.extend(
        clip.iter()
            .zip(front.iter())
            .map(|(&clip, &varying)| Vertex { clip, varying }),
    );
}

/// The mesh a draw uses (`surface.mesh`, or its face-normal copy built in `face`) and its
/// vertices in clip space, `projection * modelview * p`, written into `clip`.
fn clip_space<'a>(surface: &Surface<'a>, face: &'a mut Mesh, clip: &mut Vec<Vec4>) -> &'a Mesh {
    let mesh: &Mesh = match surface.normals {
        NormalSource::Mesh => surface.mesh,
        NormalSource::Face => {
            surface.mesh.face_normals_into(face);
            face
        }
    };
    let mvp = surface.projection * surface.modelview;
    fill(clip, mesh.positions.len(), |i| {
        mvp * mesh.positions[i].extend(1.0)
    });
    mesh
}

/// `out` cleared and refilled with `f(0..n)` on rayon's threads, in its own memory.
///
/// Up to [`VERTEX_CHUNK`] items (one task) are made on this thread, without rayon.
fn fill<T: Send>(out: &mut Vec<T>, n: usize, f: impl Fn(usize) -> T + Sync + Send) {
    out.clear();
    if n <= VERTEX_CHUNK {
        out.extend((0..n).map(f));
        return;
    }
    (0..n)
        .into_par_iter()
        .with_min_len(VERTEX_CHUNK)
        .map(f)
        .collect_into_vec(out);
}

/// Draws `surface` into `fb` with `state` (culling, depth, stencil, blending), lit (or
/// coloured) by `coloring` with the lighting kernel `kernel`, in the memory of `scratch`
/// (see [`Scratch`]: no allocation once it has served a draw as large).
///
/// Vertex work is done once per mesh vertex, not per triangle corner. Triangles whose
/// indices are out of range are skipped by the rasterizer. The work is split over the
/// threads of the current rayon pool (vertices in chunks, triangles binned into bands);
/// the pixels do not depend on the thread count.
pub fn draw(
    fb: &mut Framebuffer,
    state: &DrawState,
    surface: &Surface<'_>,
    coloring: &Coloring<'_>,
    kernel: Kernel,
    scratch: &mut Scratch,
) {
    let Scratch {
        face,
        clip,
        eyes,
        front,
        back,
        unlit,
        smooth,
        two_sided,
        phong,
        fast,
        bins_unlit,
        bins_smooth,
        bins_two_sided,
        bins_phong,
    } = scratch;
    let mesh = clip_space(surface, face, clip);
    let n = mesh.positions.len();
    let clip = &clip[..];
    let tris = &mesh.triangles;
    let lighting = match *coloring {
        Coloring::Unlit(color) => {
            unlit.clear();
            unlit.extend(clip.iter().map(|&c| Vertex {
                clip: c,
                varying: (),
            }));
            let shader = Constant(|_: &(), _| color);
            illume_raster::draw(fb, state, unlit, tris, &shader, bins_unlit);
            return;
        }
        Coloring::Lit(l) => l,
    };
    let two_side = lighting.model.two_side;
    let general = lighting;
    let lighting = match kernel {
        Kernel::General => Eval::General(lighting),
        Kernel::Specialised | Kernel::Lanes => {
            match fast {
                Some(f) => f.replan(lighting),
                None => *fast = Some(Specialised::new(lighting)),
            }
            match fast {
                Some(f) => Eval::Specialised(f),
                None => Eval::General(lighting),
            }
        }
    };
    let nm = normal_matrix(surface.modelview);
    let eye = |i: usize| -> (Vec3, Vec3) {
        let p = mesh.positions[i];
        let n = mesh.normals.get(i).copied().unwrap_or(Vec3::ZERO);
        (
            eye_point(surface.modelview * p.extend(1.0)),
            transform_normal(nm, n, surface.normalize),
        )
    };
    match surface.shading {
        ShadeModel::Phong => {
            fill(phong, n, |i| Vertex {
                clip: clip[i],
                varying: eye(i),
            });
            if let (Kernel::Lanes, Eval::Specialised(fast)) = (kernel, &lighting) {
                illume_raster::draw(fb, state, phong, tris, &PhongLanes(fast), bins_phong);
            } else {
                illume_raster::draw(
                    fb,
                    state,
                    phong,
                    tris,
                    &|f: &Fragment<(Vec3, Vec3)>| {
                        let (p, n) = f.varying;
                        lighting
                            .eval(p, renormalize(n), face_of(f.front_facing))
                            .color()
                    },
                    bins_phong,
                );
            }
        }
        ShadeModel::Smooth | ShadeModel::Flat => {
            let flat = surface.shading == ShadeModel::Flat;
            fill(eyes, n, eye);
            let eyes = &eyes[..];
            // The vertex colours `clamp(primary) + clamp(secondary)` for one face: LANES at a
            // time with the lane kernel when there is no separate specular (the secondary
            // colour is then 0, so the sum is the lane kernel's clamped colour), else point
            // by point.
            let colours = |face: Face, out: &mut Vec<Vec4>| match (&lighting, kernel) {
                (Eval::Specialised(fast), Kernel::Lanes) if !general.model.separate_specular => {
                    lit_lanes(fast, eyes, face, out)
                }
                _ => fill(out, eyes.len(), |i| {
                    let (p, nrm) = eyes[i];
                    let c = lighting.eval(p, nrm, face);
                    c.primary + c.secondary
                }),
            };
            colours(Face::Front, front);
            if two_side {
                colours(Face::Back, back);
                fill(two_sided, n, |i| Vertex {
                    clip: clip[i],
                    varying: (front[i], back[i]),
                });
                if flat {
                    let shader = Constant(
                        |v: &(Vec4, Vec4), front: bool| {
                            if front { v.0 } else { v.1 }
                        },
                    );
                    illume_raster::draw(fb, state, two_sided, tris, &shader, bins_two_sided);
                } else {
                    illume_raster::draw(
                        fb,
                        state,
                        two_sided,
                        tris,
                        &SmoothTwoSided,
                        bins_two_sided,
                    );
                }
            } else {
                fill(smooth, n, |i| Vertex {
                    clip: clip[i],
                    varying: front[i],
                });
                if flat {
                    let shader = Constant(|v: &Vec4, _| *v);
                    illume_raster::draw(fb, state, smooth, tris, &shader, bins_smooth);
                } else {
                    illume_raster::draw(fb, state, smooth, tris, &Smooth, bins_smooth);
                }
            }
        }
    }
}
