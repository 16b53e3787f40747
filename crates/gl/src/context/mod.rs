//! [`Context`]: illume's implementation of [`Gl`], a GL 1.x fixed-function state machine
//! over illume's lighting (illume-material), shading (illume-shade) and rasterizer
//! (illume-raster).
//!
//! This file holds the context's state (the struct), its constructors and GL's error
//! model (the first error kept; calls between `glBegin` and `glEnd` refused); each idea
//! has its own module:
//!
//! - `gl`: `impl Gl for Context`, every call's entry point;
//! - `capabilities`: `glEnable` and the raster state (depth, stencil, blend, scissor,
//!   viewport, culling) a draw takes;
//! - `lighting`: lights, light model, materials, colour material;
//! - `matrices`: the modelview and projection stacks;
//! - `vertices`: immediate mode, client arrays, `glDrawArrays`/`glDrawElements`, and how
//!   Mesa assembles primitives into triangles;
//! - `wraps`: where Mesa cuts an immediate-mode primitive at a `glMaterial`, and the
//!   segments of a line loop so cut;
//! - `draw`: a primitive drawn through illume-shade or the context's own vertex stage;
//! - `shapes`: borrowed meshes (`illume_draw_mesh`), the GLUT solids' kept meshes and
//!   the wire shapes' kept arrays;
//! - `framebuffer`: the pending clear, `glClear`, `glReadPixels`;
//! - `query`: `glGet*`.

use illume_light::Light;
use illume_material::{ColorMaterial, Face, LightModel, Lighting, Material, SpecularModel};
use illume_math::{Mat3, Mat4, Vec3, Vec4};
use illume_mesh::Mesh;
use illume_raster::{
    Bins, BlendFactor, BlendFunc, CullFace, DepthFunc, DrawState, Framebuffer, Rect, StencilFunc,
    StencilOp, StencilState, Vertex,
};
use illume_shade::{Kernel, ShadeModel};

use crate::consts::*;
use crate::{Gl, matrix};

/// `GL_MAX_LIGHTS` (Mesa's).
const LIGHT_COUNT: usize = 8;
/// Mesa's modelview and projection stack depths.
const MAX_STACK_DEPTH: usize = 32;
/// The largest viewport and framebuffer side (`GL_MAX_VIEWPORT_DIMS`).
const MAX_VIEWPORT: i32 = illume_raster::MAX_DIMENSION as i32;

/// How colours vary over a polygon: `glShadeModel`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Shading {
    Flat,
    Smooth,
    Phong,
}

/// Which matrix stack the matrix calls change: `glMatrixMode`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum MatrixMode {
    Modelview,
    Projection,
}

/// An OpenGL 1.x context drawn by illume: an RGBA8 colour buffer, a 24-bit depth buffer,
/// an 8-bit stencil buffer and all of GL's fixed-function state, starting from GL's
/// defaults (depth test off, `GL_LESS`, `GL_LIGHT0` white, and so on).
///
/// Draw calls run on the context's own thread pool (all cores; or, for
/// [`Context::from_framebuffer`], the caller's); the pixels do not depend on its size.
/// The context keeps its working memory (lighting, vertex-stage outputs, the
/// rasterizer's bins) between draws: drawing the same frame again through
/// [`Gl::illume_draw_mesh`] allocates nothing. A `glClear` of every buffer is kept pending and done by the next draw's
/// threads, band by band, just before its triangles (as llvmpipe bins its clears).
///
/// Beyond GL 1.x: `glShadeModel(`[`ILLUME_PHONG`]`)` lights every pixel, and
/// [`Context::set_kernel`] picks the implementation of the lighting equation.
///
/// ```
/// use illume_gl::*;
/// let mut gl = Context::new(4, 4);
/// gl.clear_color(1.0, 0.0, 0.0, 1.0);
/// gl.clear(COLOR_BUFFER_BIT);
/// gl.begin(TRIANGLES);
/// gl.color3f(0.0, 0.0, 1.0);
/// gl.vertex2f(-1.0, -1.0);
/// gl.vertex2f(3.0, -1.0);
/// gl.vertex2f(-1.0, 3.0);
/// gl.end();
/// let mut px = [0u8; 4 * 16];
/// gl.read_pixels(0, 0, 4, 4, RGBA, UNSIGNED_BYTE, &mut px);
/// assert_eq!(&px[..4], &[0, 0, 255, 255]);
/// assert_eq!(gl.get_error(), NO_ERROR);
/// ```
pub struct Context {
    fb: Framebuffer,
    pool: Option<rayon::ThreadPool>,
    kernel: Kernel,
    /// Triangle draws sent to illume-shade's path ([`Context::shade_mesh`]): what the
    /// tests of the routing in [`Context::draw`] read.
    shade_draws: u64,
    error: u32,
    matrix_mode: MatrixMode,
    modelview: Vec<Mat4>,
    projection: Vec<Mat4>,
    viewport: [i32; 4],
    scissor_box: [i32; 4],
    caps: Caps,
    /// Lights with position and spot direction in eye space, as `glLightfv` stored them.
    lights: [Light; LIGHT_COUNT],
    model: LightModel,
    specular_model: SpecularModel,
    /// Front and back materials.
    material: [Material; 2],
    color_material_face: u32,
    color_material_mode: u32,
    shading: Shading,
    front_ccw: bool,
    cull_mode: u32,
    depth_func: u32,
    depth_mask: bool,
    color_mask: [bool; 4],
    stencil: Stencil,
    blend_src: u32,
    blend_dst: u32,
    clear_color: Vec4,
    clear_depth: f64,
    clear_stencil: i32,
    pack_alignment: i32,
    unpack_alignment: i32,
    normal: Vec3,
    color: Vec4,
    /// Whether the draw being made has a colour per vertex in Mesa's vertex format
    /// (`glColor` between this `glBegin` and `glEnd`, or an enabled colour array): with
    /// flat shading it changes how Mesa splits quads ([`QuadSplit`]).
    colour_per_vertex: bool,
    /// The primitive of the `glBegin` in progress.
    begin: Option<u32>,
    /// The distinct vertices since `glBegin` ([`vertices::Recent`]).
    batch: Vec<Vtx>,
    /// The index in `batch` of each `glVertex` call's vertex since `glBegin`.
    batch_elements: Vec<u32>,
    /// Where `glVertex` looks for an equal vertex in `batch`.
    recent: vertices::Recent,
    /// The material pairs of this draw; `Vtx::material` indexes it.
    materials: Vec<[Material; 2]>,
    /// The material attributes `glMaterial` added to Mesa's vertex format since
    /// `glBegin`, and the `glVertex` call counts where each addition cut Mesa's draw (`wraps`).
    format_materials: u16,
    wraps: Vec<u32>,
    vertex_array: Array,
    normal_array: Array,
    color_array: Array,
    /// A full `glClear` not done yet: the colour; depth 1.0, stencil 0.
    pending_clear: Option<[u8; 4]>,
    /// The lighting of the last draw, rebuilt in place by [`Self::update_lighting`].
    lit: Lighting,
    /// The memory illume-shade draws in, kept between draws.
    scratch: illume_shade::Scratch,
    /// Consecutive draws with equal raster state, merged until a flush
    /// ([`Self::resolve_clear`], or a draw that cannot join them).
    merged: illume_shade::Batch,
    /// The draw calls' own memory.
    work: Work,
    /// The meshes of the GLUT solids and the arrays of the wire shapes drawn lately, so
    /// that drawing them again neither builds nor allocates them.
    shapes: shapes::Shapes,
}

impl Context {
    /// A `width` x `height` context (each clamped to 1..=16384), every buffer cleared as
    /// GL's defaults say (colour (0, 0, 0, 0), depth 1, stencil 0), drawing on all cores.
    #[must_use]
    pub fn new(width: u32, height: u32) -> Context {
        Context::with_threads(width, height, None)
    }

    /// [`Context::new`] with a pool of `threads` threads (`None`: one per core; 0 is 1).
    /// When no thread can be started, draws run on the calling thread; the pixels are the
    /// same for every count.
    #[must_use]
    pub fn with_threads(width: u32, height: u32, threads: Option<usize>) -> Context {
        Context::with_storage(width, height, threads, false)
    }

    /// [`Context::with_threads`] whose framebuffer stores its rows top row first
    /// ([`Framebuffer::new_top_down`]): the same pixels and the same answers to every
    /// call, but [`Context::exchange_frame`] hands its frame out in image order without
    /// a copy (what [`Context::read_top_down`] copies).
    #[must_use]
    pub fn with_threads_top_down(width: u32, height: u32, threads: Option<usize>) -> Context {
        Context::with_storage(width, height, threads, true)
    }

    fn with_storage(width: u32, height: u32, threads: Option<usize>, top_down: bool) -> Context {
        let (w, h) = (
            width.clamp(1, illume_raster::MAX_DIMENSION),
            height.clamp(1, illume_raster::MAX_DIMENSION),
        );
        let mut builder = rayon::ThreadPoolBuilder::new();
        if let Some(n) = threads {
            builder = builder.num_threads(n.max(1));
        }
        let pool = builder.build().ok();
        if let Some(p) = &pool {
            // Every thread started and past its first look for work (which registers it
            // with crossbeam's epoch collector) before the context is used, so that this
            // one-time set-up never falls in a later frame.
            p.broadcast(|_| ());
        }
        let fb = if top_down {
            Framebuffer::new_top_down(w, h)
        } else {
            Framebuffer::new(w, h)
        };
        Context::with_parts(fb, pool)
    }

    /// A context drawing into `fb`, whose contents it keeps as its buffers' contents, in
    /// the rayon pool of each call's caller (it has no pool of its own); GL's state
    /// starts from GL's defaults, with the viewport and scissor box the whole of `fb`.
    /// [`Context::into_framebuffer`] gives the buffers back.
    ///
    /// ```
    /// use illume_gl::*;
    /// let mut gl = Context::from_framebuffer(illume_raster::Framebuffer::new(3, 2));
    /// gl.clear_color(0.0, 1.0, 0.0, 1.0);
    /// gl.clear(COLOR_BUFFER_BIT);
    /// let fb = gl.into_framebuffer();
    /// assert_eq!(fb.color_at(2, 1), Some([0, 255, 0, 255]));
    /// ```
    #[must_use]
    pub fn from_framebuffer(fb: Framebuffer) -> Context {
        Context::with_parts(fb, None)
    }

    /// The framebuffer after every command so far (a pending clear done), given back.
    #[must_use]
    pub fn into_framebuffer(mut self) -> Framebuffer {
        self.resolve_clear();
        self.fb
    }

    fn with_parts(fb: Framebuffer, pool: Option<rayon::ThreadPool>) -> Context {
        let (w, h) = (fb.width(), fb.height());
        let stencil = Stencil {
            func: ALWAYS,
            reference: 0,
            // GL: "all 1's" of the stencil buffer's 8 bits (Mesa answers 255); a mask the
            // program sets is kept whole.
            value_mask: 0xFF,
            fail: KEEP,
            depth_fail: KEEP,
            depth_pass: KEEP,
            write_mask: 0xFF,
        };
        Context {
            fb,
            pool,
            kernel: Kernel::default(),
            shade_draws: 0,
            error: NO_ERROR,
            matrix_mode: MatrixMode::Modelview,
            modelview: vec![Mat4::IDENTITY],
            projection: vec![Mat4::IDENTITY],
            viewport: [0, 0, w as i32, h as i32],
            scissor_box: [0, 0, w as i32, h as i32],
            caps: Caps {
                dither: true,
                ..Caps::default()
            },
            lights: core::array::from_fn(|i| Light::gl_default(i as u8)),
            model: LightModel::default(),
            specular_model: SpecularModel::HalfVector,
            material: [Material::default(); 2],
            color_material_face: FRONT_AND_BACK,
            color_material_mode: AMBIENT_AND_DIFFUSE,
            shading: Shading::Smooth,
            front_ccw: true,
            cull_mode: BACK,
            depth_func: LESS,
            depth_mask: true,
            color_mask: [true; 4],
            stencil,
            blend_src: ONE,
            blend_dst: ZERO,
            clear_color: Vec4::ZERO,
            clear_depth: 1.0,
            clear_stencil: 0,
            pack_alignment: 4,
            unpack_alignment: 4,
            normal: Vec3::Z,
            color: Vec4::ONE,
            begin: None,
            colour_per_vertex: false,
            batch: Vec::new(),
            batch_elements: Vec::new(),
            recent: vertices::Recent::default(),
            materials: Vec::new(),
            format_materials: 0,
            wraps: Vec::new(),
            vertex_array: Array::default(),
            normal_array: Array::default(),
            color_array: Array::default(),
            pending_clear: None,
            lit: Lighting::new(
                LightModel::default(),
                Material::default(),
                Material::default(),
            ),
            scratch: illume_shade::Scratch::default(),
            merged: illume_shade::Batch::default(),
            work: Work::default(),
            shapes: shapes::Shapes::default(),
        }
    }

    /// The framebuffer's width in pixels.
    #[must_use]
    pub fn width(&self) -> u32 {
        self.fb.width()
    }

    /// The framebuffer's height in pixels.
    #[must_use]
    pub fn height(&self) -> u32 {
        self.fb.height()
    }

    /// Which implementation of the lighting equation draws (illume's extension; the
    /// default is [`Kernel::Lanes`]). [`Kernel::General`] is the scalar reference.
    pub fn set_kernel(&mut self, kernel: Kernel) {
        self.kernel = kernel;
    }

    /// The framebuffer after every command so far (`glFinish`, then the buffers).
    pub fn framebuffer(&mut self) -> &Framebuffer {
        self.resolve_clear();
        &self.fb
    }

    /// How many values `glGetFloatv(pname)` (and the other `glGet*v`) writes: 16 for a
    /// matrix, 4 for a colour or the viewport, 1 for a capability; `None` for a `pname`
    /// this context does not answer. What a caller with a raw pointer must know (the C
    /// ABI) to hand the query a slice of the right length.
    pub fn get_count(&mut self, pname: u32) -> Option<usize> {
        Some(match self.state_value(pname)? {
            Value::Int(v) => v.len(),
            Value::Float(v) | Value::Color(v) => v.len(),
            Value::Bool(v) => v.len(),
        })
    }

    /// The colour buffer as RGBA8 rows, top row first (image order), into `out`
    /// (resized; no allocation once it has the size).
    ///
    /// When draws are waiting (merged ones, or a Phong draw alone) and no clear after
    /// them, they are drawn and read out in one pass over the bands ([`illume_shade::Batch::flush_and_read_top_down`]):
    /// each band leaves the cache once, not twice.
    pub fn read_top_down(&mut self, out: &mut Vec<[u8; 4]>) {
        if self.pending_clear.is_none() && !self.merged.is_empty() {
            let (fb, batch) = (&mut self.fb, &mut self.merged);
            install(self.pool.as_ref(), || {
                batch.flush_and_read_top_down(fb, out)
            });
            return;
        }
        self.resolve_clear();
        let fb = &self.fb;
        install(self.pool.as_ref(), || fb.read_top_down(out));
    }

    /// Does every command so far (waiting draws, a pending clear), then exchanges the
    /// colour buffer with `pixels` without copying ([`Framebuffer::exchange_color`]:
    /// `pixels` is resized to `width * height` first, rows in the framebuffer's order).
    ///
    /// On a context made by [`Context::with_threads_top_down`], `pixels` then holds the
    /// frame top row first, as [`Context::read_top_down`] would have copied it, and the
    /// colour buffer holds what `pixels` held: exchanging the same vector back before
    /// the next command restores it, so that a program drawing frame after frame hands
    /// each frame out for free (`illume_render::Renderer` does).
    ///
    /// ```
    /// use illume_gl::*;
    /// let mut gl = Context::with_threads_top_down(3, 2, Some(1));
    /// gl.clear_color(0.0, 1.0, 0.0, 1.0);
    /// gl.clear(COLOR_BUFFER_BIT);
    /// let mut want = Vec::new();
    /// gl.read_top_down(&mut want);
    /// let mut frame = Vec::new();
    /// gl.exchange_frame(&mut frame);
    /// assert_eq!(frame, want);
    /// gl.exchange_frame(&mut frame);
    /// assert_eq!(frame, [[0; 4]; 6], "the context had the first (new) vector's pixels");
    /// ```
    pub fn exchange_frame(&mut self, pixels: &mut Vec<[u8; 4]>) {
        self.resolve_clear();
        self.fb.exchange_color(pixels);
    }

    // ---- GL's error model -------------------------------------------------------------

    /// Records `e` unless an error is pending (GL keeps the first).
    fn error(&mut self, e: u32) {
        if self.error == NO_ERROR {
            self.error = e;
        }
    }

    /// False (with `INVALID_OPERATION`) between `glBegin` and `glEnd`.
    fn outside(&mut self) -> bool {
        if self.begin.is_some() {
            self.error(INVALID_OPERATION);
            false
        } else {
            true
        }
    }
}

fn install<R: Send>(pool: Option<&rayon::ThreadPool>, f: impl FnOnce() -> R + Send) -> R {
    match pool {
        Some(p) => p.install(f),
        None => f(),
    }
}

/// The window rectangle of GL's `(x, y, width, height)`, clamped to be non-negative.
fn rect_of([x, y, w, h]: [i32; 4]) -> Rect {
    let x0 = x.max(0) as u32;
    let y0 = y.max(0) as u32;
    let x1 = (i64::from(x) + i64::from(w)).clamp(0, i64::from(u32::MAX)) as u32;
    let y1 = (i64::from(y) + i64::from(h)).clamp(0, i64::from(u32::MAX)) as u32;
    Rect::new(x0, y0, x1.max(x0), y1.max(y0))
}

fn clamp4(c: Vec4) -> Vec4 {
    Vec4::from_array(c.to_array().map(|x| if x > 0.0 { x.min(1.0) } else { 0.0 }))
}

/// GL's conversion of an integer colour component to float: `(2c + 1) / (2^32 - 1)`.
fn int_color(c: i32) -> f32 {
    ((2.0 * f64::from(c) + 1.0) / 4_294_967_295.0) as f32
}

mod capabilities;
mod draw;
mod framebuffer;
pub use framebuffer::depth_uint;
mod gl;
mod lighting;
mod matrices;
mod query;
mod shapes;
mod vertices;
mod wraps;

use capabilities::{Caps, Stencil, blend_factor, depth_func, stencil_func, stencil_op};
use draw::DrawWork;
use matrices::matrix_f32;
use query::{Vals, Value};
use shapes::Shape;
use vertices::{Array, QuadSplit, Vtx, Work, triangles};
