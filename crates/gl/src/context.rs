//! [`Context`]: illume's implementation of [`Gl`], a GL 1.x fixed-function state machine
//! over illume's lighting (illume-material), shading (illume-shade) and rasterizer
//! (illume-raster).

use illume_light::Light;
use illume_material::{ColorMaterial, Face, LightModel, Lighting, Material, SpecularModel};
use illume_math::{Mat3, Mat4, Vec3, Vec4};
use illume_mesh::Mesh;
use illume_raster::{
    Bins, BlendFactor, BlendFunc, CullFace, DepthFunc, DrawState, Fragment, Framebuffer, Rect,
    StencilFunc, StencilOp, StencilState, Vertex,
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

/// The capabilities of `glEnable`.
#[derive(Clone, Copy, Debug, Default)]
struct Caps {
    lighting: bool,
    light: [bool; LIGHT_COUNT],
    normalize: bool,
    rescale_normal: bool,
    color_material: bool,
    depth_test: bool,
    cull_face: bool,
    stencil_test: bool,
    blend: bool,
    scissor_test: bool,
    dither: bool,
}

/// One client array as `glXxxPointer` set it: a copy of the data, the components per
/// element and the stride in floats.
#[derive(Clone, Debug, Default)]
struct Array {
    enabled: bool,
    data: Vec<f32>,
    size: usize,
    stride: usize,
}

impl Array {
    /// Element `i`'s first `size` floats, or `None` past the end of the data.
    fn get(&self, i: usize) -> Option<&[f32]> {
        let start = i.checked_mul(self.stride)?;
        self.data.get(start..start.checked_add(self.size)?)
    }
}

/// A vertex as the vertex stage receives it: object-space position, the current normal
/// and colour, and the index of its material pair in the draw's material table.
#[derive(Clone, Copy, Debug)]
struct Vtx {
    position: Vec4,
    normal: Vec3,
    color: Vec4,
    material: u32,
}

/// The stencil state of `glStencilFunc`, `glStencilOp` and `glStencilMask`, as GL values.
#[derive(Clone, Copy, Debug)]
struct Stencil {
    func: u32,
    reference: i32,
    value_mask: u32,
    fail: u32,
    depth_fail: u32,
    depth_pass: u32,
    write_mask: u32,
}

/// Up to 16 values (a query's answer) without allocating.
#[derive(Clone, Copy, Debug)]
struct Vals<T> {
    buf: [T; 16],
    len: usize,
}

impl<T: Copy + Default> Vals<T> {
    /// The first 16 of `v`.
    fn of(v: &[T]) -> Self {
        v.iter().copied().collect()
    }

    fn len(&self) -> usize {
        self.len
    }
}

impl<T: Copy + Default> FromIterator<T> for Vals<T> {
    fn from_iter<I: IntoIterator<Item = T>>(iter: I) -> Self {
        let mut out = Vals {
            buf: [T::default(); 16],
            len: 0,
        };
        for (slot, v) in out.buf.iter_mut().zip(iter) {
            *slot = v;
            out.len += 1;
        }
        out
    }
}

impl<T> IntoIterator for Vals<T> {
    type Item = T;
    type IntoIter = std::iter::Take<std::array::IntoIter<T, 16>>;
    fn into_iter(self) -> Self::IntoIter {
        self.buf.into_iter().take(self.len)
    }
}

/// A query's value and how GL converts it between `glGetFloatv`, `glGetIntegerv` and
/// `glGetBooleanv`.
enum Value {
    /// Integers and enums.
    Int(Vals<i64>),
    /// Floats (matrices, normals, depths).
    Float(Vals<f64>),
    /// Colours: to integers as Mesa converts them, `trunc((2^31 - 1) c)` (GL 4's
    /// `c (2^31 - 1)` truncated; GL 2.1's `((2^32 - 1) c - 1) / 2` differs at 0, where it
    /// is -1/2, and by rounding).
    Color(Vals<f64>),
    /// Booleans.
    Bool(Vals<bool>),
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
    /// The primitive of the `glBegin` in progress.
    begin: Option<u32>,
    /// The vertices since `glBegin`.
    batch: Vec<Vtx>,
    /// The material pairs of this draw; `Vtx::material` indexes it.
    materials: Vec<[Material; 2]>,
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
        Context::with_parts(Framebuffer::new(w, h), pool)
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
            batch: Vec::new(),
            materials: Vec::new(),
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
    pub fn read_top_down(&mut self, out: &mut Vec<[u8; 4]>) {
        self.resolve_clear();
        let fb = &self.fb;
        install(self.pool.as_ref(), || fb.read_top_down(out));
    }

    // ---- helpers ----------------------------------------------------------------------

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

    fn stack(&mut self) -> &mut Vec<Mat4> {
        match self.matrix_mode {
            MatrixMode::Modelview => &mut self.modelview,
            MatrixMode::Projection => &mut self.projection,
        }
    }

    fn top(&mut self) -> &mut Mat4 {
        self.stack()
            .last_mut()
            .expect("a matrix stack is never empty")
    }

    fn modelview_top(&self) -> Mat4 {
        *self.modelview.last().expect("never empty")
    }

    fn projection_top(&self) -> Mat4 {
        *self.projection.last().expect("never empty")
    }

    fn mult(&mut self, m: Mat4) {
        if self.outside() {
            let t = self.top();
            *t *= m;
        }
    }

    fn light_index(&mut self, light: u32) -> Option<usize> {
        match light.checked_sub(LIGHT0) {
            Some(i) if (i as usize) < LIGHT_COUNT => Some(i as usize),
            _ => {
                self.error(INVALID_ENUM);
                None
            }
        }
    }

    fn faces(&mut self, face: u32) -> Option<&'static [usize]> {
        match face {
            FRONT => Some(&[0]),
            BACK => Some(&[1]),
            FRONT_AND_BACK => Some(&[0, 1]),
            _ => {
                self.error(INVALID_ENUM);
                None
            }
        }
    }

    fn color_material_kind(mode: u32) -> Option<ColorMaterial> {
        Some(match mode {
            AMBIENT => ColorMaterial::Ambient,
            DIFFUSE => ColorMaterial::Diffuse,
            SPECULAR => ColorMaterial::Specular,
            EMISSION => ColorMaterial::Emission,
            AMBIENT_AND_DIFFUSE => ColorMaterial::AmbientAndDiffuse,
            _ => return None,
        })
    }

    /// `materials` with the colour tracked under COLOR_MATERIAL applied (when enabled).
    fn tracked(&self, mut m: [Material; 2], color: Vec4) -> [Material; 2] {
        if self.caps.color_material {
            let mode = Self::color_material_kind(self.color_material_mode)
                .unwrap_or(ColorMaterial::AmbientAndDiffuse);
            for (i, face) in [FRONT, BACK].into_iter().enumerate() {
                if self.color_material_face == face || self.color_material_face == FRONT_AND_BACK {
                    m[i] = m[i].with_color(mode, color);
                }
            }
        }
        m
    }

    /// Applies the current colour to the material under COLOR_MATERIAL, as GL does on
    /// `glColor`, `glEnable(GL_COLOR_MATERIAL)` and `glColorMaterial`.
    fn update_color_material(&mut self) {
        let m = self.tracked(self.material, self.color);
        self.set_material(m);
    }

    /// Sets the material; between begin and end, the vertices that follow use it.
    fn set_material(&mut self, m: [Material; 2]) {
        self.material = m;
        if self.begin.is_some() && self.materials.last() != Some(&m) {
            self.materials.push(m);
        }
    }

    fn set_cap(&mut self, cap: u32, on: bool) {
        if !self.outside() {
            return;
        }
        let c = &mut self.caps;
        match cap {
            LIGHTING => c.lighting = on,
            NORMALIZE => c.normalize = on,
            RESCALE_NORMAL => c.rescale_normal = on,
            COLOR_MATERIAL => {
                c.color_material = on;
                if on {
                    self.update_color_material();
                }
            }
            DEPTH_TEST => c.depth_test = on,
            CULL_FACE => c.cull_face = on,
            STENCIL_TEST => c.stencil_test = on,
            BLEND => c.blend = on,
            SCISSOR_TEST => c.scissor_test = on,
            DITHER => c.dither = on,
            l if (LIGHT0..LIGHT0 + LIGHT_COUNT as u32).contains(&l) => {
                c.light[(l - LIGHT0) as usize] = on;
            }
            _ => self.error(INVALID_ENUM),
        }
    }

    fn cap(&self, cap: u32) -> Option<bool> {
        let c = &self.caps;
        Some(match cap {
            LIGHTING => c.lighting,
            NORMALIZE => c.normalize,
            RESCALE_NORMAL => c.rescale_normal,
            COLOR_MATERIAL => c.color_material,
            DEPTH_TEST => c.depth_test,
            CULL_FACE => c.cull_face,
            STENCIL_TEST => c.stencil_test,
            BLEND => c.blend,
            SCISSOR_TEST => c.scissor_test,
            DITHER => c.dither,
            VERTEX_ARRAY => self.vertex_array.enabled,
            NORMAL_ARRAY => self.normal_array.enabled,
            COLOR_ARRAY => self.color_array.enabled,
            l if (LIGHT0..LIGHT0 + LIGHT_COUNT as u32).contains(&l) => {
                c.light[(l - LIGHT0) as usize]
            }
            _ => return None,
        })
    }

    /// Sets one light parameter from floats (`params` already long enough for `pname`).
    fn set_light(&mut self, i: usize, pname: u32, p: &[f32]) {
        let need = match pname {
            AMBIENT | DIFFUSE | SPECULAR | POSITION => 4,
            SPOT_DIRECTION => 3,
            SPOT_EXPONENT
            | SPOT_CUTOFF
            | CONSTANT_ATTENUATION
            | LINEAR_ATTENUATION
            | QUADRATIC_ATTENUATION => 1,
            _ => {
                self.error(INVALID_ENUM);
                return;
            }
        };
        if p.len() < need {
            self.error(INVALID_VALUE);
            return;
        }
        let v4 = || Vec4::new(p[0], p[1], p[2], p[3]);
        let mv = self.modelview_top();
        let l = &mut self.lights[i];
        let bad = match pname {
            AMBIENT => {
                l.ambient = v4();
                false
            }
            DIFFUSE => {
                l.diffuse = v4();
                false
            }
            SPECULAR => {
                l.specular = v4();
                false
            }
            // GL: transformed by the modelview current now, as a point.
            POSITION => {
                l.position = mv * v4();
                false
            }
            // By the modelview's upper 3x3 (Mesa's TRANSFORM_DIRECTION).
            SPOT_DIRECTION => {
                l.spot_direction = Mat3::from_mat4(mv) * Vec3::new(p[0], p[1], p[2]);
                false
            }
            SPOT_EXPONENT => {
                !(0.0..=128.0).contains(&p[0]) || {
                    l.spot_exponent = p[0];
                    false
                }
            }
            SPOT_CUTOFF => {
                !((0.0..=90.0).contains(&p[0]) || p[0] == 180.0) || {
                    l.spot_cutoff = p[0];
                    false
                }
            }
            CONSTANT_ATTENUATION => {
                p[0].is_nan() || p[0] < 0.0 || {
                    l.constant_attenuation = p[0];
                    false
                }
            }
            LINEAR_ATTENUATION => {
                p[0].is_nan() || p[0] < 0.0 || {
                    l.linear_attenuation = p[0];
                    false
                }
            }
            QUADRATIC_ATTENUATION => {
                p[0].is_nan() || p[0] < 0.0 || {
                    l.quadratic_attenuation = p[0];
                    false
                }
            }
            _ => unreachable!("checked above"),
        };
        if bad {
            self.error(INVALID_VALUE);
        }
    }

    fn set_light_model(&mut self, pname: u32, p: &[f32]) {
        if p.is_empty() {
            self.error(INVALID_VALUE);
            return;
        }
        match pname {
            LIGHT_MODEL_AMBIENT => match p {
                [r, g, b, a, ..] => self.model.ambient = Vec4::new(*r, *g, *b, *a),
                _ => self.error(INVALID_VALUE),
            },
            LIGHT_MODEL_LOCAL_VIEWER => self.model.local_viewer = p[0] != 0.0,
            LIGHT_MODEL_TWO_SIDE => self.model.two_side = p[0] != 0.0,
            LIGHT_MODEL_COLOR_CONTROL => match p[0] as u32 {
                SINGLE_COLOR if p[0] == SINGLE_COLOR as f32 => self.model.separate_specular = false,
                SEPARATE_SPECULAR_COLOR if p[0] == SEPARATE_SPECULAR_COLOR as f32 => {
                    self.model.separate_specular = true
                }
                _ => self.error(INVALID_ENUM),
            },
            _ => self.error(INVALID_ENUM),
        }
    }

    fn set_material_param(&mut self, face: u32, pname: u32, p: &[f32]) {
        let Some(faces) = self.faces(face) else {
            return;
        };
        let need = match pname {
            AMBIENT | DIFFUSE | SPECULAR | EMISSION | AMBIENT_AND_DIFFUSE => 4,
            SHININESS => 1,
            _ => {
                self.error(INVALID_ENUM);
                return;
            }
        };
        if p.len() < need {
            self.error(INVALID_VALUE);
            return;
        }
        if pname == SHININESS && !(0.0..=128.0).contains(&p[0]) {
            self.error(INVALID_VALUE);
            return;
        }
        let mut m = self.material;
        for &f in faces {
            let c = || Vec4::new(p[0], p[1], p[2], p[3]);
            // Under GL_COLOR_MATERIAL the tracked colours follow the current colour
            // continuously: glMaterial leaves them alone (as Mesa does).
            let tracked = |which: u32| {
                self.caps.color_material
                    && (self.color_material_face == FRONT_AND_BACK
                        || self.color_material_face == [FRONT, BACK][f])
                    && (self.color_material_mode == which
                        || (self.color_material_mode == AMBIENT_AND_DIFFUSE
                            && matches!(which, AMBIENT | DIFFUSE)))
            };
            if !tracked(AMBIENT) && matches!(pname, AMBIENT | AMBIENT_AND_DIFFUSE) {
                m[f].ambient = c();
            }
            if !tracked(DIFFUSE) && matches!(pname, DIFFUSE | AMBIENT_AND_DIFFUSE) {
                m[f].diffuse = c();
            }
            match pname {
                SPECULAR if !tracked(SPECULAR) => m[f].specular = c(),
                EMISSION if !tracked(EMISSION) => m[f].emission = c(),
                SHININESS => m[f].shininess = p[0],
                _ => {}
            }
        }
        self.set_material(m);
    }

    /// Draws the merged draws waiting in the batch now.
    fn flush_batch(&mut self) {
        if !self.merged.is_empty() {
            let (fb, batch) = (&mut self.fb, &mut self.merged);
            install(self.pool.as_ref(), || batch.flush(fb));
        }
    }

    /// Does the waiting draws and a pending full clear now, in that order (before anything
    /// reads or partly writes the buffers, or draws otherwise).
    fn resolve_clear(&mut self) {
        self.flush_batch();
        if let Some(c) = self.pending_clear.take() {
            let fb = &mut self.fb;
            match &self.pool {
                Some(p) => p.install(|| fb.clear_rgba8(c)),
                None => fb.clear_rgba8(c),
            }
        }
    }

    /// The window rectangle fragments may reach: the scissor box when enabled.
    fn scissor_rect(&self) -> Option<Rect> {
        self.caps.scissor_test.then(|| rect_of(self.scissor_box))
    }

    /// The per-draw raster state from GL's state (culling not included).
    fn draw_state(&mut self) -> DrawState {
        let blend = self.caps.blend.then(|| BlendFunc {
            src: blend_factor(self.blend_src).unwrap_or(BlendFactor::One),
            dst: blend_factor(self.blend_dst).unwrap_or(BlendFactor::Zero),
        });
        let s = &self.stencil;
        let stencil = self.caps.stencil_test.then(|| StencilState {
            func: stencil_func(s.func).unwrap_or_default(),
            reference: s.reference.clamp(0, 255) as u8,
            value_mask: s.value_mask as u8,
            fail: stencil_op(s.fail).unwrap_or_default(),
            depth_fail: stencil_op(s.depth_fail).unwrap_or_default(),
            depth_pass: stencil_op(s.depth_pass).unwrap_or_default(),
            write_mask: s.write_mask as u8,
        });
        // The viewport is applied as a scissor too (see `viewport_matrix`).
        let vp = rect_of(self.viewport);
        let scissor = match self.scissor_rect() {
            Some(s) => s.intersect(&vp),
            None => vp,
        };
        let full = scissor.intersect(&self.fb.rect()) == self.fb.rect();
        if !full {
            // The raster fuses a clear into a draw only when the draw covers the whole
            // framebuffer; a draw cut by the viewport or the scissor must see it done.
            self.resolve_clear();
        }
        DrawState {
            cull: CullFace::None,
            depth_test: self.caps.depth_test,
            depth_func: depth_func(self.depth_func).unwrap_or_default(),
            depth_write: self.depth_mask,
            color_mask: self.color_mask,
            blend,
            stencil,
            scissor: (!full).then_some(scissor),
            clear_first: if full {
                self.pending_clear.take()
            } else {
                None
            },
        }
    }

    /// The matrix that maps GL's viewport into the whole framebuffer's clip space: the
    /// raster draws with `glViewport(0, 0, W, H)`, so `V P` with `V` taking NDC of the
    /// viewport `(x, y, w, h)` to NDC of the framebuffer; fragments outside the viewport
    /// are cut by the scissor of [`Self::draw_state`].
    fn viewport_matrix(&self) -> Mat4 {
        let [x, y, w, h] = self.viewport.map(|v| v as f32);
        let (fw, fh) = (self.fb.width() as f32, self.fb.height() as f32);
        if (x, y, w, h) == (0.0, 0.0, fw, fh) {
            return Mat4::IDENTITY;
        }
        Mat4::from_cols(
            Vec4::new(w / fw, 0.0, 0.0, 0.0),
            Vec4::new(0.0, h / fh, 0.0, 0.0),
            Vec4::Z,
            Vec4::new((2.0 * x + w) / fw - 1.0, (2.0 * y + h) / fh - 1.0, 0.0, 1.0),
        )
    }

    /// The raster's culling for GL's `glCullFace` and `glFrontFace`; `None` when every
    /// polygon is culled (`GL_FRONT_AND_BACK`).
    fn cull(&self) -> Option<CullFace> {
        if !self.caps.cull_face {
            return Some(CullFace::None);
        }
        // The raster calls counter-clockwise front.
        Some(match (self.cull_mode, self.front_ccw) {
            (FRONT_AND_BACK, _) => return None,
            (BACK, true) | (FRONT, false) => CullFace::Back,
            _ => CullFace::Front,
        })
    }

    fn lighting(&self) -> Lighting {
        let mut lighting = Lighting::new(self.model, self.material[0], self.material[1]);
        self.fill_lighting(&mut lighting);
        lighting
    }

    /// [`Self::lighting`] into `self.lit`, in its own memory.
    fn update_lighting(&mut self) {
        let mut lit = std::mem::replace(
            &mut self.lit,
            Lighting::new(
                LightModel::default(),
                Material::default(),
                Material::default(),
            ),
        );
        self.fill_lighting(&mut lit);
        self.lit = lit;
    }

    /// Sets `lighting` to the current light model, materials, specular model and enabled
    /// lights (eye space, in index order).
    fn fill_lighting(&self, lighting: &mut Lighting) {
        lighting.model = self.model;
        lighting.front = self.material[0];
        lighting.back = self.material[1];
        lighting.specular_model = self.specular_model;
        lighting.clear_lights();
        for (l, _) in self
            .lights
            .iter()
            .zip(self.caps.light)
            .filter(|(_, on)| *on)
        {
            lighting.add_light(l, Mat4::IDENTITY);
        }
    }

    /// Whether a vertex of `tris` lies outside GL's view volume (`|x|, |y|, |z| <= w`
    /// in clip space, before the viewport), so that Mesa's draw module sends the whole
    /// draw through its clipping pipeline.
    fn clips(&self, verts: &[Vtx], tris: &[[u32; 3]]) -> bool {
        let mvp = self.projection_top() * self.modelview_top();
        tris.iter().flatten().any(|&i| {
            let Some(v) = verts.get(i as usize) else {
                return true;
            };
            let c = mvp * v.position;
            !(c.x.abs() <= c.w && c.y.abs() <= c.w && c.z.abs() <= c.w)
        })
    }

    /// Draws `verts` assembled as `mode` over `indices` (into `verts`); `indexed` for
    /// `glDrawElements`, which Mesa decomposes otherwise (see [`QuadSplit`]).
    fn draw(
        &mut self,
        mode: u32,
        verts: &[Vtx],
        indices: &[u32],
        materials: &[[Material; 2]],
        indexed: bool,
    ) {
        if matches!(mode, POINTS | LINES | LINE_STRIP | LINE_LOOP) {
            self.draw_points_lines(mode, verts, indices, materials);
            return;
        }
        let split = if indexed {
            QuadSplit::Indexed
        } else {
            QuadSplit::Pipeline
        };
        let mut tris = triangles(mode, indices, split);
        if matches!(mode, QUADS | QUAD_STRIP)
            && !indexed
            && self.shading != Shading::Flat
            && !self.clips(verts, &tris)
        {
            tris = triangles(mode, indices, QuadSplit::Setup);
        }
        if tris.is_empty() {
            // Nothing to draw leaves the framebuffer as it is (a pending clear stays pending).
            return;
        }
        let Some(cull) = self.cull() else {
            return;
        };
        let state = DrawState {
            cull,
            ..self.draw_state()
        };
        let lit = self.caps.lighting;
        let two_side = lit && self.model.two_side;
        let one_material =
            materials.len() <= 1 || verts.iter().all(|v| v.material == verts[0].material);
        let one_color = verts.iter().all(|v| v.color == verts[0].color);
        let w_one = verts.iter().all(|v| v.position.w == 1.0);
        let fast = one_material
            && w_one
            && (lit || one_color)
            && (!self.caps.rescale_normal || self.caps.normalize)
            && (!two_side || self.front_ccw);
        if fast {
            let mesh = Mesh {
                positions: verts.iter().map(|v| v.position.truncate()).collect(),
                normals: verts.iter().map(|v| v.normal).collect(),
                triangles: tris,
            };
            let material = verts
                .first()
                .and_then(|v| materials.get(v.material as usize))
                .copied()
                .unwrap_or(self.material);
            self.shade_mesh(
                &mesh,
                illume_shade::NormalSource::Mesh,
                state,
                material,
                verts[0].color,
            );
            return;
        }
        let projection = self.viewport_matrix() * self.projection_top();
        let modelview = self.modelview_top();
        let shading = self.shade_model_of_draw();
        let mut lighting = self.lighting();
        self.flush_batch();
        let fb = &mut self.fb;
        let pool = self.pool.as_ref();
        let stage = VertexStage {
            modelview,
            mvp: projection * modelview,
            normal_matrix: illume_shade::normal_matrix(modelview),
            normalize: self.caps.normalize,
            rescale: self.caps.rescale_normal && !self.caps.normalize,
            front_ccw: self.front_ccw,
        };
        install(pool, || {
            stage.draw(
                fb,
                &state,
                verts,
                &tris,
                materials,
                lit.then_some(&mut lighting),
                shading,
            );
        });
    }

    /// Points and lines of width 1 (llvmpipe's rules, illume-raster): lit per vertex
    /// with the front material, flat or smooth; never culled.
    fn draw_points_lines(
        &mut self,
        mode: u32,
        verts: &[Vtx],
        indices: &[u32],
        materials: &[[Material; 2]],
    ) {
        let n = indices.len();
        let segments: Vec<[u32; 2]> = match mode {
            LINES => indices.chunks_exact(2).map(|s| [s[0], s[1]]).collect(),
            LINE_STRIP => indices.windows(2).map(|s| [s[0], s[1]]).collect(),
            LINE_LOOP if n >= 2 => indices
                .windows(2)
                .map(|s| [s[0], s[1]])
                .chain([[indices[n - 1], indices[0]]])
                .collect(),
            _ => Vec::new(),
        };
        if mode != POINTS && segments.is_empty() || n == 0 {
            return;
        }
        let state = self.draw_state();
        let projection = self.viewport_matrix() * self.projection_top();
        let modelview = self.modelview_top();
        let stage = VertexStage {
            modelview,
            mvp: projection * modelview,
            normal_matrix: illume_shade::normal_matrix(modelview),
            normalize: self.caps.normalize,
            rescale: self.caps.rescale_normal && !self.caps.normalize,
            front_ccw: self.front_ccw,
        };
        let mut lighting = self.caps.lighting.then(|| self.lighting());
        let flat = self.shading == Shading::Flat;
        let colors = stage.colors(verts, materials, lighting.as_mut(), Face::Front);
        let pverts: Vec<Vertex<Vec4>> = verts
            .iter()
            .zip(colors)
            .map(|(v, c)| Vertex {
                clip: stage.mvp * v.position,
                varying: c,
            })
            .collect();
        self.flush_batch();
        let shader = |f: &illume_raster::Fragment<Vec4>| if flat { f.provoking } else { f.varying };
        let fb = &mut self.fb;
        if mode == POINTS {
            illume_raster::draw_points(fb, &state, &pverts, indices, shader);
        } else {
            illume_raster::draw_lines(fb, &state, &pverts, &segments, shader);
        }
    }

    /// The vertices `indices` pick from the enabled client arrays, with their materials.
    ///
    /// Elements up to the largest index are gathered once each (vertices are shared
    /// between the primitives that index them); an index past the vertex array's end
    /// points at one extra NaN vertex, so the raster drops the primitives using it.
    fn gather(&self, indices: &[u32]) -> (Vec<Vtx>, Vec<u32>, Vec<[Material; 2]>) {
        let a = &self.vertex_array;
        let elements = if a.data.len() < a.size {
            0
        } else {
            (a.data.len() - a.size) / a.stride.max(1) + 1
        };
        let n = indices
            .iter()
            .map(|&i| i as usize + 1)
            .max()
            .unwrap_or(0)
            .min(elements);
        let per_vertex_material =
            self.caps.color_material && self.caps.lighting && self.color_array.enabled;
        let mut verts = Vec::with_capacity(n);
        let mut materials = vec![self.material];
        let mut last_color = None;
        for i in 0..n {
            let position = match self.vertex_array.get(i) {
                Some(p) => match *p {
                    [x, y] => Vec4::new(x, y, 0.0, 1.0),
                    [x, y, z] => Vec4::new(x, y, z, 1.0),
                    [x, y, z, w, ..] => Vec4::new(x, y, z, w),
                    _ => Vec4::NAN,
                },
                // Past the end of the array: NaN, so that the raster drops every
                // primitive using it.
                None => Vec4::NAN,
            };
            // An element past the end of an enabled array makes the vertex NaN, so that
            // the raster drops every primitive using it.
            let mut missing = false;
            let normal = if self.normal_array.enabled {
                match self.normal_array.get(i) {
                    Some(n) => Vec3::new(n[0], n[1], n[2]),
                    None => {
                        missing = true;
                        self.normal
                    }
                }
            } else {
                self.normal
            };
            let color = if self.color_array.enabled {
                match self.color_array.get(i) {
                    Some(&[r, g, b]) => Vec4::new(r, g, b, 1.0),
                    Some(&[r, g, b, a, ..]) => Vec4::new(r, g, b, a),
                    _ => {
                        missing = true;
                        self.color
                    }
                }
            } else {
                self.color
            };
            // One material per run of equal colours, so a uniform colour array keeps
            // the draw on the one-material path.
            let material = if per_vertex_material {
                if last_color != Some(color) {
                    materials.push(self.tracked(self.material, color));
                    last_color = Some(color);
                }
                (materials.len() - 1) as u32
            } else {
                0
            };
            let position = if missing { Vec4::NAN } else { position };
            verts.push(Vtx {
                position,
                normal,
                color,
                material,
            });
        }
        let past_end = n as u32;
        if indices.iter().any(|&i| i >= past_end) {
            verts.push(Vtx {
                position: Vec4::NAN,
                normal: self.normal,
                color: self.color,
                material: 0,
            });
        }
        let indices = indices.iter().map(|&i| i.min(past_end)).collect();
        (verts, indices, materials)
    }

    /// Validates a client array pointer: FLOAT, a stride that is a non-negative multiple
    /// of 4 bytes, a size in `sizes`.
    fn set_array(
        &mut self,
        which: u32,
        size: i32,
        type_: u32,
        stride: i32,
        data: &[f32],
        sizes: &[i32],
    ) {
        if !self.outside() {
            return;
        }
        if type_ != FLOAT {
            self.error(INVALID_ENUM);
            return;
        }
        if !sizes.contains(&size) || stride < 0 || stride % 4 != 0 {
            self.error(INVALID_VALUE);
            return;
        }
        let size = size as usize;
        let stride = if stride == 0 {
            size
        } else {
            stride as usize / 4
        };
        let a = match which {
            VERTEX_ARRAY => &mut self.vertex_array,
            NORMAL_ARRAY => &mut self.normal_array,
            _ => &mut self.color_array,
        };
        a.data.clear();
        a.data.extend_from_slice(data);
        a.size = size;
        a.stride = stride;
    }

    fn state_value(&mut self, pname: u32) -> Option<Value> {
        let m = |m: Mat4| Value::Float(m.to_cols_array().iter().map(|&v| f64::from(v)).collect());
        let i = |v: &[i64]| Value::Int(Vals::of(v));
        let s = self.stencil;
        Some(match pname {
            MODELVIEW_MATRIX => m(self.modelview_top()),
            PROJECTION_MATRIX => m(self.projection_top()),
            MATRIX_MODE => i(&[match self.matrix_mode {
                MatrixMode::Modelview => i64::from(MODELVIEW),
                MatrixMode::Projection => i64::from(PROJECTION),
            }]),
            MODELVIEW_STACK_DEPTH => i(&[self.modelview.len() as i64]),
            PROJECTION_STACK_DEPTH => i(&[self.projection.len() as i64]),
            MAX_MODELVIEW_STACK_DEPTH | MAX_PROJECTION_STACK_DEPTH => i(&[MAX_STACK_DEPTH as i64]),
            VIEWPORT => Value::Int(self.viewport.iter().map(|&v| i64::from(v)).collect()),
            SCISSOR_BOX => Value::Int(self.scissor_box.iter().map(|&v| i64::from(v)).collect()),
            MAX_LIGHTS => i(&[LIGHT_COUNT as i64]),
            MAX_VIEWPORT_DIMS => i(&[i64::from(MAX_VIEWPORT), i64::from(MAX_VIEWPORT)]),
            RED_BITS | GREEN_BITS | BLUE_BITS | ALPHA_BITS | STENCIL_BITS => i(&[8]),
            DEPTH_BITS => i(&[24]),
            CURRENT_COLOR => {
                Value::Color(self.color.to_array().map(f64::from).into_iter().collect())
            }
            CURRENT_NORMAL => {
                Value::Float(self.normal.to_array().map(f64::from).into_iter().collect())
            }
            SHADE_MODEL => i(&[i64::from(match self.shading {
                Shading::Flat => FLAT,
                Shading::Smooth => SMOOTH,
                Shading::Phong => ILLUME_PHONG,
            })]),
            COLOR_MATERIAL_FACE => i(&[i64::from(self.color_material_face)]),
            COLOR_MATERIAL_PARAMETER => i(&[i64::from(self.color_material_mode)]),
            CULL_FACE_MODE => i(&[i64::from(self.cull_mode)]),
            FRONT_FACE => i(&[i64::from(if self.front_ccw { CCW } else { CW })]),
            DEPTH_FUNC => i(&[i64::from(self.depth_func)]),
            DEPTH_WRITEMASK => Value::Bool(Vals::of(&[self.depth_mask])),
            COLOR_WRITEMASK => Value::Bool(self.color_mask.into_iter().collect()),
            COLOR_CLEAR_VALUE => Value::Color(
                self.clear_color
                    .to_array()
                    .map(f64::from)
                    .into_iter()
                    .collect(),
            ),
            DEPTH_CLEAR_VALUE => Value::Float(Vals::of(&[self.clear_depth])),
            STENCIL_CLEAR_VALUE => i(&[i64::from(self.clear_stencil)]),
            STENCIL_FUNC => i(&[i64::from(s.func)]),
            STENCIL_REF => i(&[i64::from(s.reference)]),
            STENCIL_VALUE_MASK => i(&[i64::from(s.value_mask as i32)]),
            STENCIL_WRITEMASK => i(&[i64::from(s.write_mask as i32)]),
            STENCIL_FAIL => i(&[i64::from(s.fail)]),
            STENCIL_PASS_DEPTH_FAIL => i(&[i64::from(s.depth_fail)]),
            STENCIL_PASS_DEPTH_PASS => i(&[i64::from(s.depth_pass)]),
            BLEND_SRC => i(&[i64::from(self.blend_src)]),
            BLEND_DST => i(&[i64::from(self.blend_dst)]),
            LIGHT_MODEL_AMBIENT => Value::Color(
                self.model
                    .ambient
                    .to_array()
                    .map(f64::from)
                    .into_iter()
                    .collect(),
            ),
            LIGHT_MODEL_LOCAL_VIEWER => Value::Bool(Vals::of(&[self.model.local_viewer])),
            LIGHT_MODEL_TWO_SIDE => Value::Bool(Vals::of(&[self.model.two_side])),
            LIGHT_MODEL_COLOR_CONTROL => i(&[i64::from(if self.model.separate_specular {
                SEPARATE_SPECULAR_COLOR
            } else {
                SINGLE_COLOR
            })]),
            PACK_ALIGNMENT => i(&[i64::from(self.pack_alignment)]),
            UNPACK_ALIGNMENT => i(&[i64::from(self.unpack_alignment)]),
            cap => Value::Bool(Vals::of(&[self.cap(cap)?])),
        })
    }

    /// A query's value, or `None` after recording the error (inside begin/end, unknown
    /// `pname`, or `len` too short).
    fn query(&mut self, pname: u32, len: usize) -> Option<Value> {
        if !self.outside() {
            return None;
        }
        let Some(v) = self.state_value(pname) else {
            self.error(INVALID_ENUM);
            return None;
        };
        let n = match &v {
            Value::Int(v) => v.len(),
            Value::Float(v) | Value::Color(v) => v.len(),
            Value::Bool(v) => v.len(),
        };
        if len < n {
            self.error(INVALID_VALUE);
            return None;
        }
        Some(v)
    }
}

/// The first 16 values of `m` rounded to f32, and how many there are.
fn matrix_f32(m: &[f64]) -> ([f32; 16], usize) {
    let mut f = [0.0f32; 16];
    for (f, &v) in f.iter_mut().zip(m) {
        *f = v as f32;
    }
    (f, m.len().min(16))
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

fn depth_func(f: u32) -> Option<DepthFunc> {
    Some(match f {
        NEVER => DepthFunc::Never,
        LESS => DepthFunc::Less,
        EQUAL => DepthFunc::Equal,
        LEQUAL => DepthFunc::Lequal,
        GREATER => DepthFunc::Greater,
        NOTEQUAL => DepthFunc::Notequal,
        GEQUAL => DepthFunc::Gequal,
        ALWAYS => DepthFunc::Always,
        _ => return None,
    })
}

fn stencil_func(f: u32) -> Option<StencilFunc> {
    Some(match f {
        NEVER => StencilFunc::Never,
        LESS => StencilFunc::Less,
        EQUAL => StencilFunc::Equal,
        LEQUAL => StencilFunc::Lequal,
        GREATER => StencilFunc::Greater,
        NOTEQUAL => StencilFunc::Notequal,
        GEQUAL => StencilFunc::Gequal,
        ALWAYS => StencilFunc::Always,
        _ => return None,
    })
}

fn stencil_op(op: u32) -> Option<StencilOp> {
    Some(match op {
        KEEP => StencilOp::Keep,
        ZERO => StencilOp::Zero,
        REPLACE => StencilOp::Replace,
        INCR => StencilOp::Incr,
        DECR => StencilOp::Decr,
        INVERT => StencilOp::Invert,
        INCR_WRAP => StencilOp::IncrWrap,
        DECR_WRAP => StencilOp::DecrWrap,
        _ => return None,
    })
}

fn blend_factor(f: u32) -> Option<BlendFactor> {
    Some(match f {
        ZERO => BlendFactor::Zero,
        ONE => BlendFactor::One,
        SRC_COLOR => BlendFactor::SrcColor,
        ONE_MINUS_SRC_COLOR => BlendFactor::OneMinusSrcColor,
        SRC_ALPHA => BlendFactor::SrcAlpha,
        ONE_MINUS_SRC_ALPHA => BlendFactor::OneMinusSrcAlpha,
        DST_ALPHA => BlendFactor::DstAlpha,
        ONE_MINUS_DST_ALPHA => BlendFactor::OneMinusDstAlpha,
        DST_COLOR => BlendFactor::DstColor,
        ONE_MINUS_DST_COLOR => BlendFactor::OneMinusDstColor,
        SRC_ALPHA_SATURATE => BlendFactor::SrcAlphaSaturate,
        _ => return None,
    })
}

/// How quads and quad strips become triangles: Mesa's three paths differ (in the
/// diagonal, or in the order of the two triangles, which shows where they overlap).
/// Measured on llvmpipe with quads of four colours (the two diagonals differ in 732 of
/// 1024 pixels) and twisted quad strips (the two orders differ in 21 of 1024).
#[derive(Clone, Copy, PartialEq, Eq)]
enum QuadSplit {
    /// `glDrawElements`: Mesa translates the indices (u_indices, provoking vertex last):
    /// quads `(0, 1, 3), (1, 2, 3)`, quad strips `(i, i+1, i+3), (i+2, i, i+3)`.
    Indexed,
    /// Mesa's draw pipeline, taken by flat shading and by every draw with a vertex
    /// outside the view volume: quads `(0, 1, 3), (1, 2, 3)`, quad strips
    /// `(i+2, i, i+3), (i, i+1, i+3)`.
    Pipeline,
    /// llvmpipe's own setup, for smooth immediate-mode and `glDrawArrays` draws needing
    /// no clipping: quads `(0, 1, 2), (0, 2, 3)`, quad strips `(i, i+1, i+3), (i+2, i, i+3)`.
    Setup,
}

/// The triangles of a primitive over `idx`, each with its provoking vertex last, as
/// Mesa's draw module decomposes them (for last-vertex provoking):
/// strips alternate `(i, i+1, i+2)` and `(i+1, i, i+2)`; fans `(0, i+1, i+2)`; quads and
/// quad strips as `split` says;
/// polygons `(i+1, i+2, 0)` (GL's provoking vertex of a polygon is its first).
/// Incomplete primitives at the end are ignored; points and lines give none.
fn triangles(mode: u32, idx: &[u32], split: QuadSplit) -> Vec<[u32; 3]> {
    let n = idx.len();
    let t = |a: usize, b: usize, c: usize| [idx[a], idx[b], idx[c]];
    let mut out = Vec::new();
    match mode {
        TRIANGLES => out.extend((0..n / 3).map(|i| t(3 * i, 3 * i + 1, 3 * i + 2))),
        TRIANGLE_STRIP => out.extend((0..n.saturating_sub(2)).map(|i| {
            if i % 2 == 0 {
                t(i, i + 1, i + 2)
            } else {
                t(i + 1, i, i + 2)
            }
        })),
        TRIANGLE_FAN => out.extend((0..n.saturating_sub(2)).map(|i| t(0, i + 1, i + 2))),
        QUADS => {
            for q in 0..n / 4 {
                let b = 4 * q;
                if split != QuadSplit::Setup {
                    out.push(t(b, b + 1, b + 3));
                    out.push(t(b + 1, b + 2, b + 3));
                } else {
                    out.push(t(b, b + 1, b + 2));
                    out.push(t(b, b + 2, b + 3));
                }
            }
        }
        QUAD_STRIP => {
            let mut i = 0;
            while i + 3 < n {
                if split != QuadSplit::Pipeline {
                    out.push(t(i, i + 1, i + 3));
                    out.push(t(i + 2, i, i + 3));
                } else {
                    out.push(t(i + 2, i, i + 3));
                    out.push(t(i, i + 1, i + 3));
                }
                i += 2;
            }
        }
        POLYGON => out.extend((0..n.saturating_sub(2)).map(|i| t(i + 1, i + 2, 0))),
        _ => {}
    }
    out
}

fn is_primitive(mode: u32) -> bool {
    mode <= POLYGON
}

/// GL's vertex stage for the general path: eye position and normal, clip position.
struct VertexStage {
    modelview: Mat4,
    mvp: Mat4,
    normal_matrix: Mat3,
    normalize: bool,
    /// `GL_RESCALE_NORMAL` without `GL_NORMALIZE`.
    rescale: bool,
    front_ccw: bool,
}

impl VertexStage {
    /// Eye-space point (divided by w when w is neither 0 nor 1) and normal of `v`.
    fn eye(&self, v: &Vtx) -> (Vec3, Vec3) {
        let e = self.modelview * v.position;
        let p = if e.w == 1.0 || e.w == 0.0 {
            e.truncate()
        } else {
            e.truncate() / e.w
        };
        let mut n = illume_shade::transform_normal(self.normal_matrix, v.normal, self.normalize);
        if self.rescale {
            // GL_RESCALE_NORMAL: 1 / |third row of MV^-1|, the third column of N.
            let len = self.normal_matrix.z_axis.length();
            if len > 0.0 && len.is_finite() {
                n *= 1.0 / len;
            }
        }
        (p, n)
    }

    /// Each vertex's colour for `face`: `clamp(primary) + clamp(secondary)` of the
    /// lighting equation with the vertex's material, or its clamped colour unlit.
    fn colors(
        &self,
        verts: &[Vtx],
        materials: &[[Material; 2]],
        lighting: Option<&mut Lighting>,
        face: Face,
    ) -> Vec<Vec4> {
        let Some(lighting) = lighting else {
            return verts.iter().map(|v| clamp4(v.color)).collect();
        };
        verts
            .iter()
            .map(|v| {
                if let Some(m) = materials.get(v.material as usize) {
                    lighting.front = m[0];
                    lighting.back = m[1];
                }
                let (p, n) = self.eye(v);
                let c = lighting.eval(p, n, face);
                c.primary + c.secondary
            })
            .collect()
    }

    fn face(&self, raster_front: bool) -> Face {
        if raster_front == self.front_ccw {
            Face::Front
        } else {
            Face::Back
        }
    }

    /// Lights (or colours) the vertices and rasterizes the triangles.
    #[allow(clippy::too_many_arguments)]
    fn draw(
        &self,
        fb: &mut Framebuffer,
        state: &DrawState,
        verts: &[Vtx],
        tris: &[[u32; 3]],
        materials: &[[Material; 2]],
        lighting: Option<&mut Lighting>,
        shading: ShadeModel,
    ) {
        let clip: Vec<Vec4> = verts.iter().map(|v| self.mvp * v.position).collect();
        let Some(lighting) = lighting else {
            let verts: Vec<Vertex<Vec4>> = verts
                .iter()
                .zip(&clip)
                .map(|(v, &clip)| Vertex {
                    clip,
                    varying: clamp4(v.color),
                })
                .collect();
            let flat = shading == ShadeModel::Flat;
            let shader = |f: &Fragment<Vec4>| if flat { f.provoking } else { f.varying };
            illume_raster::draw(fb, state, &verts, tris, &shader, &mut Bins::default());
            return;
        };
        if shading == ShadeModel::Phong {
            let eyes: Vec<(Vec3, Vec3)> = verts.iter().map(|v| self.eye(v)).collect();
            // Per pixel, each run of consecutive triangles whose provoking vertices share
            // a material drawn with that material (the provoking vertex's).
            let pverts: Vec<Vertex<(Vec3, Vec3)>> = eyes
                .iter()
                .zip(&clip)
                .map(|(&e, &clip)| Vertex { clip, varying: e })
                .collect();
            let mut start = 0;
            while start < tris.len() {
                let key = |t: &[u32; 3]| verts.get(t[2] as usize).map(|v| v.material);
                let k = key(&tris[start]);
                let end = start + tris[start..].iter().take_while(|t| key(t) == k).count();
                if let Some(m) = k.and_then(|k| materials.get(k as usize)) {
                    lighting.front = m[0];
                    lighting.back = m[1];
                }
                let fast = illume_material::Specialised::new(lighting);
                let mut run_state = *state;
                if start > 0 {
                    run_state.clear_first = None;
                }
                let shader = |f: &Fragment<(Vec3, Vec3)>| {
                    let (p, n) = f.varying;
                    let n = illume_shade::transform_normal(Mat3::IDENTITY, n, true);
                    fast.eval(p, n, self.face(f.front_facing)).color()
                };
                let tris = &tris[start..end];
                illume_raster::draw(fb, &run_state, &pverts, tris, &shader, &mut Bins::default());
                start = end;
            }
            return;
        }
        let two_side = lighting.model.two_side;
        let front = self.colors(verts, materials, Some(lighting), Face::Front);
        let back = if two_side {
            self.colors(verts, materials, Some(lighting), Face::Back)
        } else {
            Vec::new()
        };
        let flat = shading == ShadeModel::Flat;
        if two_side {
            let verts: Vec<Vertex<(Vec4, Vec4)>> = (0..verts.len())
                .map(|i| Vertex {
                    clip: clip[i],
                    varying: (front[i], back[i]),
                })
                .collect();
            let shader = |f: &Fragment<(Vec4, Vec4)>| {
                let v = if flat { f.provoking } else { f.varying };
                match self.face(f.front_facing) {
                    Face::Front => v.0,
                    Face::Back => v.1,
                }
            };
            illume_raster::draw(fb, state, &verts, tris, &shader, &mut Bins::default());
        } else {
            let verts: Vec<Vertex<Vec4>> = (0..verts.len())
                .map(|i| Vertex {
                    clip: clip[i],
                    varying: front[i],
                })
                .collect();
            let shader = |f: &Fragment<Vec4>| if flat { f.provoking } else { f.varying };
            illume_raster::draw(fb, state, &verts, tris, &shader, &mut Bins::default());
        }
    }
}

/// GL's conversion of an integer colour component to float: `(2c + 1) / (2^32 - 1)`.
fn int_color(c: i32) -> f32 {
    ((2.0 * f64::from(c) + 1.0) / 4_294_967_295.0) as f32
}

impl Gl for Context {
    fn enable(&mut self, cap: u32) {
        self.set_cap(cap, true);
    }

    fn disable(&mut self, cap: u32) {
        self.set_cap(cap, false);
    }

    fn is_enabled(&mut self, cap: u32) -> bool {
        if !self.outside() {
            return false;
        }
        match self.cap(cap) {
            Some(on) => on,
            None => {
                self.error(INVALID_ENUM);
                false
            }
        }
    }

    fn lightf(&mut self, light: u32, pname: u32, param: f32) {
        self.lightfv(light, pname, &[param]);
        // Single-valued glLightf takes only the scalar parameters.
        if matches!(
            pname,
            AMBIENT | DIFFUSE | SPECULAR | POSITION | SPOT_DIRECTION
        ) {
            // lightfv recorded INVALID_VALUE for the short slice; GL says INVALID_ENUM.
            if self.error == INVALID_VALUE {
                self.error = INVALID_ENUM;
            }
        }
    }

    fn lightfv(&mut self, light: u32, pname: u32, params: &[f32]) {
        if !self.outside() {
            return;
        }
        if let Some(i) = self.light_index(light) {
            self.set_light(i, pname, params);
        }
    }

    fn lighti(&mut self, light: u32, pname: u32, param: i32) {
        self.lightf(light, pname, param as f32);
    }

    fn lightiv(&mut self, light: u32, pname: u32, params: &[i32]) {
        let f: Vec<f32> = match pname {
            AMBIENT | DIFFUSE | SPECULAR => params.iter().map(|&c| int_color(c)).collect(),
            _ => params.iter().map(|&c| c as f32).collect(),
        };
        self.lightfv(light, pname, &f);
    }

    fn light_modelf(&mut self, pname: u32, param: f32) {
        if pname == LIGHT_MODEL_AMBIENT {
            if self.outside() {
                self.error(INVALID_ENUM);
            }
            return;
        }
        self.light_modelfv(pname, &[param]);
    }

    fn light_modelfv(&mut self, pname: u32, params: &[f32]) {
        if !self.outside() {
            return;
        }
        if pname == ILLUME_SPECULAR_MODEL {
            match params.first().map(|&p| p as u32) {
                Some(ILLUME_HALF_VECTOR) => self.specular_model = SpecularModel::HalfVector,
                Some(ILLUME_REFLECTION) => self.specular_model = SpecularModel::Reflection,
                Some(_) => self.error(INVALID_ENUM),
                None => self.error(INVALID_VALUE),
            }
            return;
        }
        self.set_light_model(pname, params);
    }

    fn light_modeli(&mut self, pname: u32, param: i32) {
        if pname == LIGHT_MODEL_AMBIENT {
            if self.outside() {
                self.error(INVALID_ENUM);
            }
            return;
        }
        if matches!(pname, LIGHT_MODEL_COLOR_CONTROL | ILLUME_SPECULAR_MODEL) {
            // Enum values do not survive a round trip through f32 in general.
            if !self.outside() {
                return;
            }
            let v = param as u32;
            match (pname, v) {
                (LIGHT_MODEL_COLOR_CONTROL, SINGLE_COLOR) => self.model.separate_specular = false,
                (LIGHT_MODEL_COLOR_CONTROL, SEPARATE_SPECULAR_COLOR) => {
                    self.model.separate_specular = true
                }
                (ILLUME_SPECULAR_MODEL, ILLUME_HALF_VECTOR) => {
                    self.specular_model = SpecularModel::HalfVector
                }
                (ILLUME_SPECULAR_MODEL, ILLUME_REFLECTION) => {
                    self.specular_model = SpecularModel::Reflection
                }
                _ => self.error(INVALID_ENUM),
            }
            return;
        }
        self.light_modelfv(pname, &[param as f32]);
    }

    fn light_modeliv(&mut self, pname: u32, params: &[i32]) {
        match (pname, params) {
            (LIGHT_MODEL_AMBIENT, p) => {
                let f: Vec<f32> = p.iter().map(|&c| int_color(c)).collect();
                self.light_modelfv(pname, &f);
            }
            (_, [p, ..]) => self.light_modeli(pname, *p),
            (_, []) => {
                if self.outside() {
                    self.error(INVALID_VALUE);
                }
            }
        }
    }

    fn materialf(&mut self, face: u32, pname: u32, param: f32) {
        if pname != SHININESS {
            if self.faces(face).is_some() {
                self.error(INVALID_ENUM);
            }
            return;
        }
        self.materialfv(face, pname, &[param]);
    }

    fn materialfv(&mut self, face: u32, pname: u32, params: &[f32]) {
        self.set_material_param(face, pname, params);
    }

    fn materiali(&mut self, face: u32, pname: u32, param: i32) {
        self.materialf(face, pname, param as f32);
    }

    fn materialiv(&mut self, face: u32, pname: u32, params: &[i32]) {
        let f: Vec<f32> = match pname {
            SHININESS => params.iter().map(|&c| c as f32).collect(),
            _ => params.iter().map(|&c| int_color(c)).collect(),
        };
        self.materialfv(face, pname, &f);
    }

    fn color_material(&mut self, face: u32, mode: u32) {
        if !self.outside() {
            return;
        }
        if !matches!(face, FRONT | BACK | FRONT_AND_BACK)
            || Self::color_material_kind(mode).is_none()
        {
            self.error(INVALID_ENUM);
            return;
        }
        self.color_material_face = face;
        self.color_material_mode = mode;
        if self.caps.color_material {
            self.update_color_material();
        }
    }

    fn shade_model(&mut self, mode: u32) {
        if !self.outside() {
            return;
        }
        self.shading = match mode {
            FLAT => Shading::Flat,
            SMOOTH => Shading::Smooth,
            ILLUME_PHONG => Shading::Phong,
            _ => return self.error(INVALID_ENUM),
        };
    }

    fn front_face(&mut self, mode: u32) {
        if !self.outside() {
            return;
        }
        match mode {
            CCW => self.front_ccw = true,
            CW => self.front_ccw = false,
            _ => self.error(INVALID_ENUM),
        }
    }

    fn cull_face(&mut self, mode: u32) {
        if !self.outside() {
            return;
        }
        match mode {
            FRONT | BACK | FRONT_AND_BACK => self.cull_mode = mode,
            _ => self.error(INVALID_ENUM),
        }
    }

    fn depth_func(&mut self, func: u32) {
        if !self.outside() {
            return;
        }
        match depth_func(func) {
            Some(_) => self.depth_func = func,
            None => self.error(INVALID_ENUM),
        }
    }

    fn depth_mask(&mut self, flag: bool) {
        if self.outside() {
            self.depth_mask = flag;
        }
    }

    fn color_mask(&mut self, red: bool, green: bool, blue: bool, alpha: bool) {
        if self.outside() {
            self.color_mask = [red, green, blue, alpha];
        }
    }

    fn stencil_func(&mut self, func: u32, reference: i32, mask: u32) {
        if !self.outside() {
            return;
        }
        if stencil_func(func).is_none() {
            self.error(INVALID_ENUM);
            return;
        }
        self.stencil.func = func;
        self.stencil.reference = reference.clamp(0, 255);
        self.stencil.value_mask = mask;
    }

    fn stencil_op(&mut self, sfail: u32, dpfail: u32, dppass: u32) {
        if !self.outside() {
            return;
        }
        if [sfail, dpfail, dppass]
            .iter()
            .any(|&o| stencil_op(o).is_none())
        {
            self.error(INVALID_ENUM);
            return;
        }
        self.stencil.fail = sfail;
        self.stencil.depth_fail = dpfail;
        self.stencil.depth_pass = dppass;
    }

    fn stencil_mask(&mut self, mask: u32) {
        if self.outside() {
            self.stencil.write_mask = mask;
        }
    }

    fn blend_func(&mut self, sfactor: u32, dfactor: u32) {
        if !self.outside() {
            return;
        }
        // GL 1.4+: every factor is valid on both sides.
        if blend_factor(sfactor).is_none() || blend_factor(dfactor).is_none() {
            self.error(INVALID_ENUM);
            return;
        }
        self.blend_src = sfactor;
        self.blend_dst = dfactor;
    }

    fn scissor(&mut self, x: i32, y: i32, width: i32, height: i32) {
        if !self.outside() {
            return;
        }
        if width < 0 || height < 0 {
            self.error(INVALID_VALUE);
            return;
        }
        self.scissor_box = [x, y, width, height];
    }

    fn clear_color(&mut self, red: f32, green: f32, blue: f32, alpha: f32) {
        if self.outside() {
            self.clear_color = clamp4(Vec4::new(red, green, blue, alpha));
        }
    }

    fn clear_depth(&mut self, depth: f64) {
        if self.outside() {
            self.clear_depth = if depth > 0.0 { depth.min(1.0) } else { 0.0 };
        }
    }

    fn clear_stencil(&mut self, s: i32) {
        if self.outside() {
            self.clear_stencil = s;
        }
    }

    fn clear(&mut self, mask: u32) {
        if !self.outside() {
            return;
        }
        if mask & !(COLOR_BUFFER_BIT | DEPTH_BUFFER_BIT | STENCIL_BUFFER_BIT | ACCUM_BUFFER_BIT)
            != 0
        {
            self.error(INVALID_VALUE);
            return;
        }
        let color = mask & COLOR_BUFFER_BIT != 0;
        let depth = mask & DEPTH_BUFFER_BIT != 0;
        let stencil = mask & STENCIL_BUFFER_BIT != 0;
        let c8 = illume_raster::rgba8(self.clear_color);
        let rect = self.scissor_rect();
        let whole = rect.is_none_or(|r| r.intersect(&self.fb.rect()) == self.fb.rect());
        let everything = color
            && depth
            && stencil
            && whole
            && self.color_mask == [true; 4]
            && self.depth_mask
            && self.clear_depth == 1.0
            && self.clear_stencil & 0xFF == 0
            && self.stencil.write_mask & 0xFF == 0xFF;
        if everything {
            self.pending_clear = Some(c8);
            return;
        }
        self.resolve_clear();
        let rect = rect.unwrap_or(self.fb.rect());
        self.fb.clear_region(
            rect,
            color.then_some((c8, self.color_mask)),
            (depth && self.depth_mask).then(|| illume_raster::depth24(self.clear_depth as f32)),
            stencil.then_some((self.clear_stencil as u8, self.stencil.write_mask as u8)),
        );
    }

    fn viewport(&mut self, x: i32, y: i32, width: i32, height: i32) {
        if !self.outside() {
            return;
        }
        if width < 0 || height < 0 {
            self.error(INVALID_VALUE);
            return;
        }
        self.viewport = [x, y, width.min(MAX_VIEWPORT), height.min(MAX_VIEWPORT)];
    }

    fn pixel_storei(&mut self, pname: u32, param: i32) {
        if !self.outside() {
            return;
        }
        if !matches!(pname, PACK_ALIGNMENT | UNPACK_ALIGNMENT) {
            self.error(INVALID_ENUM);
            return;
        }
        if ![1, 2, 4, 8].contains(&param) {
            self.error(INVALID_VALUE);
            return;
        }
        if pname == PACK_ALIGNMENT {
            self.pack_alignment = param;
        } else {
            self.unpack_alignment = param;
        }
    }

    fn read_pixels(
        &mut self,
        x: i32,
        y: i32,
        width: i32,
        height: i32,
        format: u32,
        type_: u32,
        pixels: &mut [u8],
    ) {
        if !self.outside() {
            return;
        }
        let bpp = match format {
            RGBA => 4,
            RGB => 3,
            _ => return self.error(INVALID_ENUM),
        };
        if type_ != UNSIGNED_BYTE {
            return self.error(INVALID_ENUM);
        }
        if width < 0 || height < 0 {
            return self.error(INVALID_VALUE);
        }
        let (w, h) = (width as usize, height as usize);
        if w == 0 || h == 0 {
            return;
        }
        let align = self.pack_alignment as usize;
        let row = w * bpp;
        let stride = row.div_ceil(align) * align;
        let need = stride * (h - 1) + row;
        if pixels.len() < need {
            return self.error(INVALID_VALUE);
        }
        self.resolve_clear();
        let (fw, fh) = (i64::from(self.fb.width()), i64::from(self.fb.height()));
        let color = self.fb.color();
        for r in 0..h {
            let gy = i64::from(y) + r as i64;
            if !(0..fh).contains(&gy) {
                continue;
            }
            let out = &mut pixels[r * stride..r * stride + row];
            for c in 0..w {
                let gx = i64::from(x) + c as i64;
                if !(0..fw).contains(&gx) {
                    continue;
                }
                let px = color[(gy * fw + gx) as usize];
                out[c * bpp..(c + 1) * bpp].copy_from_slice(&px[..bpp]);
            }
        }
    }

    fn finish(&mut self) {
        if self.outside() {
            self.resolve_clear();
        }
    }

    fn flush(&mut self) {
        if self.outside() {
            self.resolve_clear();
        }
    }

    fn get_error(&mut self) -> u32 {
        if !self.outside() {
            return NO_ERROR;
        }
        std::mem::replace(&mut self.error, NO_ERROR)
    }

    fn get_floatv(&mut self, pname: u32, params: &mut [f32]) {
        match self.query(pname, params.len()) {
            Some(Value::Int(v)) => params.iter_mut().zip(v).for_each(|(p, v)| *p = v as f32),
            Some(Value::Float(v) | Value::Color(v)) => {
                params.iter_mut().zip(v).for_each(|(p, v)| *p = v as f32)
            }
            Some(Value::Bool(v)) => params
                .iter_mut()
                .zip(v)
                .for_each(|(p, v)| *p = if v { 1.0 } else { 0.0 }),
            None => {}
        }
    }

    fn get_integerv(&mut self, pname: u32, params: &mut [i32]) {
        match self.query(pname, params.len()) {
            Some(Value::Int(v)) => params.iter_mut().zip(v).for_each(|(p, v)| *p = v as i32),
            Some(Value::Float(v)) => params
                .iter_mut()
                .zip(v)
                .for_each(|(p, v)| *p = v.round() as i32),
            Some(Value::Color(v)) => params.iter_mut().zip(v).for_each(|(p, v)| {
                *p = (2_147_483_647.0 * v).trunc() as i32;
            }),
            Some(Value::Bool(v)) => params
                .iter_mut()
                .zip(v)
                .for_each(|(p, v)| *p = i32::from(v)),
            None => {}
        }
    }

    fn get_booleanv(&mut self, pname: u32, params: &mut [bool]) {
        match self.query(pname, params.len()) {
            Some(Value::Int(v)) => params.iter_mut().zip(v).for_each(|(p, v)| *p = v != 0),
            Some(Value::Float(v) | Value::Color(v)) => {
                params.iter_mut().zip(v).for_each(|(p, v)| *p = v != 0.0)
            }
            Some(Value::Bool(v)) => params.iter_mut().zip(v).for_each(|(p, v)| *p = v),
            None => {}
        }
    }

    fn get_lightfv(&mut self, light: u32, pname: u32, params: &mut [f32]) {
        if !self.outside() {
            return;
        }
        let Some(i) = self.light_index(light) else {
            return;
        };
        let l = self.lights[i];
        let v: Vals<f32> = match pname {
            AMBIENT => Vals::of(&l.ambient.to_array()),
            DIFFUSE => Vals::of(&l.diffuse.to_array()),
            SPECULAR => Vals::of(&l.specular.to_array()),
            POSITION => Vals::of(&l.position.to_array()),
            SPOT_DIRECTION => Vals::of(&l.spot_direction.to_array()),
            SPOT_EXPONENT => Vals::of(&[l.spot_exponent]),
            SPOT_CUTOFF => Vals::of(&[l.spot_cutoff]),
            CONSTANT_ATTENUATION => Vals::of(&[l.constant_attenuation]),
            LINEAR_ATTENUATION => Vals::of(&[l.linear_attenuation]),
            QUADRATIC_ATTENUATION => Vals::of(&[l.quadratic_attenuation]),
            _ => return self.error(INVALID_ENUM),
        };
        if params.len() < v.len() {
            return self.error(INVALID_VALUE);
        }
        params[..v.len()].copy_from_slice(&v.buf[..v.len()]);
    }

    fn get_materialfv(&mut self, face: u32, pname: u32, params: &mut [f32]) {
        if !self.outside() {
            return;
        }
        let m = match face {
            FRONT => self.material[0],
            BACK => self.material[1],
            _ => return self.error(INVALID_ENUM),
        };
        let v: Vals<f32> = match pname {
            AMBIENT => Vals::of(&m.ambient.to_array()),
            DIFFUSE => Vals::of(&m.diffuse.to_array()),
            SPECULAR => Vals::of(&m.specular.to_array()),
            EMISSION => Vals::of(&m.emission.to_array()),
            SHININESS => Vals::of(&[m.shininess]),
            _ => return self.error(INVALID_ENUM),
        };
        if params.len() < v.len() {
            return self.error(INVALID_VALUE);
        }
        params[..v.len()].copy_from_slice(&v.buf[..v.len()]);
    }

    fn matrix_mode(&mut self, mode: u32) {
        if !self.outside() {
            return;
        }
        self.matrix_mode = match mode {
            MODELVIEW => MatrixMode::Modelview,
            PROJECTION => MatrixMode::Projection,
            _ => return self.error(INVALID_ENUM),
        };
    }

    fn load_identity(&mut self) {
        if self.outside() {
            *self.top() = Mat4::IDENTITY;
        }
    }

    fn load_matrixf(&mut self, m: &[f32]) {
        if !self.outside() {
            return;
        }
        match <&[f32; 16]>::try_from(m.get(..16).unwrap_or_default()) {
            Ok(a) => *self.top() = Mat4::from_cols_array(a),
            Err(_) => self.error(INVALID_VALUE),
        }
    }

    fn load_matrixd(&mut self, m: &[f64]) {
        let (f, n) = matrix_f32(m);
        self.load_matrixf(&f[..n]);
    }

    fn mult_matrixf(&mut self, m: &[f32]) {
        match <&[f32; 16]>::try_from(m.get(..16).unwrap_or_default()) {
            Ok(a) => self.mult(Mat4::from_cols_array(a)),
            Err(_) => {
                if self.outside() {
                    self.error(INVALID_VALUE);
                }
            }
        }
    }

    fn mult_matrixd(&mut self, m: &[f64]) {
        let (f, n) = matrix_f32(m);
        self.mult_matrixf(&f[..n]);
    }

    fn push_matrix(&mut self) {
        if !self.outside() {
            return;
        }
        let s = self.stack();
        if s.len() >= MAX_STACK_DEPTH {
            self.error(STACK_OVERFLOW);
            return;
        }
        let top = *s.last().expect("never empty");
        s.push(top);
    }

    fn pop_matrix(&mut self) {
        if !self.outside() {
            return;
        }
        let s = self.stack();
        if s.len() <= 1 {
            self.error(STACK_UNDERFLOW);
            return;
        }
        s.pop();
    }

    fn translatef(&mut self, x: f32, y: f32, z: f32) {
        self.mult(Mat4::from_translation(Vec3::new(x, y, z)));
    }

    fn rotatef(&mut self, angle: f32, x: f32, y: f32, z: f32) {
        self.mult(matrix::rotate(angle, Vec3::new(x, y, z)));
    }

    fn scalef(&mut self, x: f32, y: f32, z: f32) {
        self.mult(Mat4::from_scale(Vec3::new(x, y, z)));
    }

    fn frustum(&mut self, left: f64, right: f64, bottom: f64, top: f64, near: f64, far: f64) {
        if !self.outside() {
            return;
        }
        let [l, r, b, t, n, f] = [left, right, bottom, top, near, far].map(|v| v as f32);
        if n <= 0.0 || f <= 0.0 || n == f || l == r || b == t {
            self.error(INVALID_VALUE);
            return;
        }
        self.mult(matrix::frustum(l, r, b, t, n, f));
    }

    fn ortho(&mut self, left: f64, right: f64, bottom: f64, top: f64, near: f64, far: f64) {
        if !self.outside() {
            return;
        }
        let [l, r, b, t, n, f] = [left, right, bottom, top, near, far].map(|v| v as f32);
        if n == f || l == r || b == t {
            self.error(INVALID_VALUE);
            return;
        }
        self.mult(matrix::ortho(l, r, b, t, n, f));
    }

    fn begin(&mut self, mode: u32) {
        if !self.outside() {
            return;
        }
        if !is_primitive(mode) {
            self.error(INVALID_ENUM);
            return;
        }
        self.begin = Some(mode);
        self.batch.clear();
        self.materials.clear();
        self.materials.push(self.material);
    }

    fn end(&mut self) {
        let Some(mode) = self.begin.take() else {
            self.error(INVALID_OPERATION);
            return;
        };
        let verts = std::mem::take(&mut self.batch);
        let materials = std::mem::take(&mut self.materials);
        let indices: Vec<u32> = (0..verts.len() as u32).collect();
        self.draw(mode, &verts, &indices, &materials, false);
        self.batch = verts;
        self.materials = materials;
    }

    fn vertex4f(&mut self, x: f32, y: f32, z: f32, w: f32) {
        if self.begin.is_none() {
            // Outside begin/end a vertex is undefined in GL; Mesa ignores it.
            return;
        }
        let material = (self.materials.len() - 1) as u32;
        self.batch.push(Vtx {
            position: Vec4::new(x, y, z, w),
            normal: self.normal,
            color: self.color,
            material,
        });
    }

    fn normal3f(&mut self, x: f32, y: f32, z: f32) {
        self.normal = Vec3::new(x, y, z);
    }

    fn color4f(&mut self, red: f32, green: f32, blue: f32, alpha: f32) {
        self.color = Vec4::new(red, green, blue, alpha);
        if self.caps.color_material {
            self.update_color_material();
        }
    }

    fn enable_client_state(&mut self, array: u32) {
        self.client_state(array, true);
    }

    fn disable_client_state(&mut self, array: u32) {
        self.client_state(array, false);
    }

    fn vertex_pointer(&mut self, size: i32, type_: u32, stride: i32, pointer: &[f32]) {
        self.set_array(VERTEX_ARRAY, size, type_, stride, pointer, &[2, 3, 4]);
    }

    fn normal_pointer(&mut self, type_: u32, stride: i32, pointer: &[f32]) {
        self.set_array(NORMAL_ARRAY, 3, type_, stride, pointer, &[3]);
    }

    fn color_pointer(&mut self, size: i32, type_: u32, stride: i32, pointer: &[f32]) {
        self.set_array(COLOR_ARRAY, size, type_, stride, pointer, &[3, 4]);
    }

    fn draw_arrays(&mut self, mode: u32, first: i32, count: i32) {
        if !self.outside() {
            return;
        }
        if !is_primitive(mode) {
            return self.error(INVALID_ENUM);
        }
        if first < 0 || count < 0 {
            return self.error(INVALID_VALUE);
        }
        if !self.vertex_array.enabled || count == 0 {
            return;
        }
        let indices: Vec<u32> = (first as u32..first as u32 + count as u32).collect();
        let (verts, indices, materials) = self.gather(&indices);
        self.draw(mode, &verts, &indices, &materials, false);
    }

    fn draw_elements(&mut self, mode: u32, count: i32, type_: u32, indices: &[u32]) {
        if !self.outside() {
            return;
        }
        if !is_primitive(mode) {
            return self.error(INVALID_ENUM);
        }
        if type_ != UNSIGNED_INT {
            return self.error(INVALID_ENUM);
        }
        if count < 0 || count as usize > indices.len() {
            return self.error(INVALID_VALUE);
        }
        if !self.vertex_array.enabled || count == 0 {
            return;
        }
        let (verts, indices, materials) = self.gather(&indices[..count as usize]);
        self.draw(mode, &verts, &indices, &materials, true);
    }

    fn record_error(&mut self, error: u32) {
        self.error(error);
    }

    fn illume_draw_mesh(&mut self, mesh: &Mesh, normals: bool, color: Option<[f32; 4]>) {
        self.draw_borrowed_mesh(mesh, normals, false, color);
    }

    fn illume_draw_mesh_face_normals(&mut self, mesh: &Mesh, color: Option<[f32; 4]>) {
        self.draw_borrowed_mesh(mesh, true, true, color);
    }
}

impl Context {
    fn client_state(&mut self, array: u32, on: bool) {
        if !self.outside() {
            return;
        }
        match array {
            VERTEX_ARRAY => self.vertex_array.enabled = on,
            NORMAL_ARRAY => self.normal_array.enabled = on,
            COLOR_ARRAY => self.color_array.enabled = on,
            _ => self.error(INVALID_ENUM),
        }
    }
}

#[path = "context_mesh.rs"]
mod mesh;
