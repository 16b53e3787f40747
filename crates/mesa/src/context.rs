//! [`MesaContext`]: one off-screen Mesa context (OSMesa or EGL), its buffers, GLU, and
//! which context is current on this thread.

use std::cell::Cell;
use std::ffi::{c_char, c_int, c_void};
use std::sync::atomic::{AtomicUsize, Ordering};

use illume_gl as gl;

use crate::Error;
use crate::ffi::{GLsizei, GLuint, GlFns, consts as c};
use crate::loader::{self, EglHandle, egl};

/// Which of Mesa's two off-screen interfaces a context goes through.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Backend {
    /// `libOSMesa.so.8` (Debian's `libosmesa6`; removed in Mesa 25.1): Mesa renders
    /// into a buffer the context owns.
    OsMesa,
    /// `libEGL.so.1` on `EGL_PLATFORM_SURFACELESS_MESA`, a compatibility-profile context
    /// drawing into a pbuffer with RGBA8, 24-bit depth and 8-bit stencil (a float colour
    /// buffer: a framebuffer object with RGBA32F and DEPTH24_STENCIL8 renderbuffers).
    ///
    /// Not a framebuffer object for RGBA8: Mesa's state tracker draws window-system
    /// buffers (OSMesa's, a pbuffer) with y flipped and framebuffer objects without, and
    /// llvmpipe's rasterization then differs at ties and in the last bit of
    /// interpolation (30 of the 61 catalogue scenes differed by 1 level in some pixels
    /// through an FBO; through the pbuffer all 61 are identical to OSMesa's).
    Egl,
}

impl Backend {
    /// The backend `ILLUME_MESA` asks for (`osmesa` or `egl`), or `None` when it is unset
    /// or empty (then [`MesaContext::new`] tries OSMesa first and EGL second).
    ///
    /// # Errors
    /// [`Error::BadBackend`] for any other value.
    pub fn from_env() -> Result<Option<Backend>, Error> {
        match std::env::var("ILLUME_MESA") {
            Err(_) => Ok(None),
            Ok(v) => match v.as_str() {
                "" => Ok(None),
                "osmesa" => Ok(Some(Backend::OsMesa)),
                "egl" => Ok(Some(Backend::Egl)),
                _ => Err(Error::BadBackend(v)),
            },
        }
    }

    /// `"OSMesa"` or `"EGL"`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Backend::OsMesa => "OSMesa",
            Backend::Egl => "EGL",
        }
    }
}

impl std::fmt::Display for Backend {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// The colour buffer's format.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ColorFormat {
    /// 8 bits per channel, as a window.
    Rgba8,
    /// 32-bit float per channel (Mesa leaves colours unclamped in it: for reading lit
    /// colours exactly).
    Rgba32F,
}

/// How `gluLookAt` and `gluPerspective` reach the matrix stack.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GluPath {
    /// The real `libGLU.so.1`, whose `gl*` calls reach this context (probed on creation).
    Real,
    /// GLU's own formulas ([`illume_gl::glu`]), multiplied in by the backend (GLU is
    /// missing, or its `gl*` calls reach another GL).
    Formulas,
}

/// The OSMesa side of a context.
struct OsMesa {
    ctx: loader::OsMesaContext,
    /// The colour buffer OSMesa renders into (`u8` or `f32` elements).
    buffer: Vec<u32>,
    kind: u32,
}

/// The EGL side of a context.
struct Egl {
    ctx: EglHandle,
    /// The pbuffer (null with a framebuffer object).
    surface: EglHandle,
    framebuffer: GLuint,
    renderbuffers: [GLuint; 2],
}

enum Inner {
    OsMesa(OsMesa),
    Egl(Egl),
}

thread_local! {
    /// The id of the context current on this thread (0: none of ours) and its backend.
    static CURRENT: Cell<(usize, Option<Backend>)> = const { Cell::new((0, None)) };
}

static NEXT_ID: AtomicUsize = AtomicUsize::new(1);

/// An off-screen Mesa context (llvmpipe) with 24-bit depth and 8-bit stencil, usable on
/// the thread that made it.
///
/// Every method makes the context current first (a thread-local check when it already
/// is), so several contexts, even of both backends, can be used in turn on one thread.
/// The raw function table ([`MesaContext::fns`]) does not: call
/// [`MesaContext::make_current`] before using it after another context.
pub struct MesaContext {
    id: usize,
    backend: Backend,
    fns: &'static GlFns,
    inner: Inner,
    width: u32,
    height: u32,
    glu: GluPath,
    /// Neither `Send` nor `Sync`: a GL context is current on one thread.
    _not_send: std::marker::PhantomData<*mut ()>,
}

impl MesaContext {
    /// A `width x height` context of the backend `ILLUME_MESA` names, or else OSMesa if it
    /// loads and EGL if it does not; current on this thread.
    ///
    /// # Errors
    /// [`Error::NotInstalled`] naming what to install when no backend loads (both
    /// reasons when both were tried), [`Error::BadSize`] outside 1..=16384, and the
    /// backend's own failures.
    pub fn new(width: u32, height: u32, color: ColorFormat) -> Result<MesaContext, Error> {
        match Backend::from_env()? {
            Some(b) => MesaContext::with_backend(width, height, color, b),
            None => match MesaContext::with_backend(width, height, color, Backend::OsMesa) {
                Err(Error::NotInstalled { detail: osmesa, .. }) => {
                    MesaContext::with_backend(width, height, color, Backend::Egl).map_err(|e| {
                        match e {
                            Error::NotInstalled { detail, .. } => Error::NotInstalled {
                                library: "libOSMesa.so.8 or libEGL.so.1",
                                detail: format!("{osmesa}; {detail}"),
                            },
                            e => e,
                        }
                    })
                }
                r => r,
            },
        }
    }

    /// A `width x height` context of `backend`, current on this thread.
    ///
    /// # Errors
    /// As [`MesaContext::new`].
    pub fn with_backend(
        width: u32,
        height: u32,
        color: ColorFormat,
        backend: Backend,
    ) -> Result<MesaContext, Error> {
        if !(1..=16384).contains(&width) || !(1..=16384).contains(&height) {
            return Err(Error::BadSize { width, height });
        }
        let id = NEXT_ID.fetch_add(1, Ordering::Relaxed);
        let (fns, inner) = match backend {
            Backend::OsMesa => {
                let lib = loader::osmesa()?;
                // SAFETY: documented OSMesa call with value arguments.
                let ctx =
                    unsafe { (lib.create_context_ext)(gl::RGBA, 24, 8, 0, std::ptr::null_mut()) };
                if ctx.is_null() {
                    return Err(Error::Context("OSMesaCreateContextExt failed".into()));
                }
                let kind = match color {
                    ColorFormat::Rgba8 => gl::UNSIGNED_BYTE,
                    ColorFormat::Rgba32F => gl::FLOAT,
                };
                // One u32 holds an RGBA8 pixel; four hold an RGBA32F one.
                let per_pixel = if kind == gl::FLOAT { 4 } else { 1 };
                let buffer = vec![0u32; width as usize * height as usize * per_pixel];
                (&lib.gl, Inner::OsMesa(OsMesa { ctx, buffer, kind }))
            }
            Backend::Egl => {
                let lib = loader::egl()?;
                // SAFETY: EGL calls with value arguments and a NONE-terminated attribute list.
                let ctx = unsafe {
                    (lib.bind_api)(loader::egl::OPENGL_API);
                    let attribs = [
                        loader::egl::CONTEXT_OPENGL_PROFILE_MASK,
                        loader::egl::CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT,
                        loader::egl::NONE,
                    ];
                    (lib.create_context)(
                        lib.display,
                        lib.config,
                        std::ptr::null_mut(),
                        attribs.as_ptr(),
                    )
                };
                if ctx.is_null() {
                    // SAFETY: no arguments.
                    let code = unsafe { (lib.get_error)() };
                    return Err(Error::Context(format!(
                        "eglCreateContext (OpenGL, compatibility profile) failed (EGL error 0x{code:04X})"
                    )));
                }
                let mut surface = std::ptr::null_mut();
                if color == ColorFormat::Rgba8 {
                    let attribs = [
                        loader::egl::WIDTH,
                        width as i32,
                        loader::egl::HEIGHT,
                        height as i32,
                        loader::egl::NONE,
                    ];
                    // SAFETY: a config of this display and a NONE-terminated list.
                    surface = unsafe {
                        (lib.create_pbuffer_surface)(lib.display, lib.config, attribs.as_ptr())
                    };
                    if surface.is_null() {
                        // SAFETY: created above, destroyed once; no arguments for the error.
                        let code = unsafe {
                            (lib.destroy_context)(lib.display, ctx);
                            (lib.get_error)()
                        };
                        return Err(Error::Context(format!(
                            "eglCreatePbufferSurface({width}x{height}) failed (EGL error 0x{code:04X})"
                        )));
                    }
                }
                let egl = Egl {
                    ctx,
                    surface,
                    framebuffer: 0,
                    renderbuffers: [0; 2],
                };
                (&lib.gl, Inner::Egl(egl))
            }
        };
        let mut mesa = MesaContext {
            id,
            backend,
            fns,
            inner,
            width,
            height,
            glu: GluPath::Formulas,
            _not_send: std::marker::PhantomData,
        };
        if !mesa.bind() {
            return Err(Error::Context(format!(
                "making the {backend} context current failed"
            )));
        }
        if let Inner::Egl(e) = &mesa.inner
            && e.surface.is_null()
        {
            mesa.make_framebuffer(color)?;
        }
        let renderer = mesa.fns.get_string(c::RENDERER);
        if !renderer.contains("llvmpipe") {
            return Err(Error::Context(format!(
                "Mesa's {backend} picked the renderer {renderer:?}, not llvmpipe \
                 (LIBGL_ALWAYS_SOFTWARE=1 forces it)"
            )));
        }
        mesa.glu = mesa.probe_glu();
        Ok(mesa)
    }

    /// The EGL context's framebuffer object: RGBA8 (or RGBA32F) colour and
    /// DEPTH24_STENCIL8, bound for drawing and reading.
    fn make_framebuffer(&mut self, color: ColorFormat) -> Result<(), Error> {
        let f = self.fns;
        let (w, h) = (self.width as GLsizei, self.height as GLsizei);
        let mut fb = 0;
        let mut rb = [0; 2];
        // SAFETY: one and two GLuints out.
        unsafe {
            (f.glGenFramebuffers)(1, &mut fb);
            (f.glGenRenderbuffers)(2, rb.as_mut_ptr());
        }
        f.glBindFramebuffer(c::FRAMEBUFFER, fb);
        let format = match color {
            ColorFormat::Rgba8 => c::RGBA8,
            ColorFormat::Rgba32F => c::RGBA32F,
        };
        f.glBindRenderbuffer(c::RENDERBUFFER, rb[0]);
        f.glRenderbufferStorage(c::RENDERBUFFER, format, w, h);
        f.glFramebufferRenderbuffer(c::FRAMEBUFFER, c::COLOR_ATTACHMENT0, c::RENDERBUFFER, rb[0]);
        f.glBindRenderbuffer(c::RENDERBUFFER, rb[1]);
        f.glRenderbufferStorage(c::RENDERBUFFER, c::DEPTH24_STENCIL8, w, h);
        f.glFramebufferRenderbuffer(
            c::FRAMEBUFFER,
            c::DEPTH_STENCIL_ATTACHMENT,
            c::RENDERBUFFER,
            rb[1],
        );
        f.glBindRenderbuffer(c::RENDERBUFFER, 0);
        if let Inner::Egl(e) = &mut self.inner {
            e.framebuffer = fb;
            e.renderbuffers = rb;
        }
        let status = f.glCheckFramebufferStatus(c::FRAMEBUFFER);
        if status != c::FRAMEBUFFER_COMPLETE {
            return Err(Error::Context(format!(
                "the EGL context's framebuffer is incomplete (status 0x{status:04X})"
            )));
        }
        // A window's viewport starts at its size; a new framebuffer object's does not
        // change the context's, which EGL set from no surface (0 x 0).
        f.glViewport(0, 0, w, h);
        f.glScissor(0, 0, w, h);
        f.check("creating the framebuffer")
    }

    /// Makes this context current on this thread (nothing when it already is); `false`
    /// when Mesa refused.
    pub fn make_current(&self) -> bool {
        let (id, _) = CURRENT.get();
        id == self.id || self.bind()
    }

    /// Binds this context, releasing first a context of the other backend current on
    /// this thread (so that both libraries' notions of "current" stay consistent).
    #[cold]
    fn bind(&self) -> bool {
        let (_, previous) = CURRENT.get();
        if previous.is_some_and(|b| b != self.backend) {
            release(previous);
        }
        let ok = match &self.inner {
            Inner::OsMesa(o) => {
                let Ok(lib) = loader::osmesa() else {
                    return false;
                };
                // SAFETY: `o.buffer` holds width*height pixels of `o.kind` and lives as
                // long as the context (both are owned by `self`; `Drop` releases the
                // context before the buffer is freed).
                let ok = unsafe {
                    (lib.make_current)(
                        o.ctx,
                        o.buffer.as_ptr().cast_mut().cast::<c_void>(),
                        o.kind,
                        self.width as GLsizei,
                        self.height as GLsizei,
                    ) != 0
                };
                if ok {
                    // SAFETY: plain OSMesa state call with a current context: row 0 of
                    // the buffer is the bottom row, as in GL.
                    unsafe {
                        (lib.pixel_store)(0x11 /* OSMESA_Y_UP */, 1)
                    };
                }
                ok
            }
            Inner::Egl(e) => {
                let Ok(lib) = egl() else { return false };
                // SAFETY: a context and a pbuffer (or no surface: EGL_KHR_surfaceless_context)
                // of this display, both alive while `self` is.
                unsafe { (lib.make_current)(lib.display, e.surface, e.surface, e.ctx) != 0 }
            }
        };
        CURRENT.set(if ok {
            (self.id, Some(self.backend))
        } else {
            (0, None)
        });
        ok
    }

    /// Which interface this context goes through.
    #[must_use]
    pub fn backend(&self) -> Backend {
        self.backend
    }

    /// The GL entry points (see the type's note on current contexts).
    #[must_use]
    pub fn fns(&self) -> &'static GlFns {
        self.fns
    }

    /// The width in pixels.
    #[must_use]
    pub fn width(&self) -> u32 {
        self.width
    }

    /// The height in pixels.
    #[must_use]
    pub fn height(&self) -> u32 {
        self.height
    }

    /// Which GLU path this context uses.
    #[must_use]
    pub fn glu_path(&self) -> GluPath {
        self.glu
    }

    /// `GL_RENDERER` and `GL_VERSION`.
    #[must_use]
    pub fn renderer(&self) -> (String, String) {
        self.make_current();
        (
            self.fns.get_string(c::RENDERER),
            self.fns.get_string(c::VERSION),
        )
    }

    /// Checks that the real `gluLookAt` changes this context's modelview as GLU's source says.
    fn probe_glu(&self) -> GluPath {
        let Some(glu) = loader::glu() else {
            return GluPath::Formulas;
        };
        let f = self.fns;
        let (eye, center, up) = ([6.0, 5.0, 8.0], [0.0, 0.5, 0.0], [0.0, 1.0, 0.0]);
        f.glMatrixMode(gl::MODELVIEW);
        f.glLoadIdentity();
        // SAFETY: value arguments only; GLU's gl* calls reach some GL's current context
        // or a no-op dispatch.
        unsafe {
            (glu.look_at)(
                eye[0], eye[1], eye[2], center[0], center[1], center[2], up[0], up[1], up[2],
            )
        };
        let real = f.get_matrix(gl::MODELVIEW_MATRIX);
        f.glLoadIdentity();
        self.formula_look_at(eye, center, up);
        let ours = f.get_matrix(gl::MODELVIEW_MATRIX);
        f.glLoadIdentity();
        let close = real.iter().zip(&ours).all(|(a, b)| (a - b).abs() <= 1e-5);
        if close && real[0] != 1.0 {
            GluPath::Real
        } else {
            GluPath::Formulas
        }
    }

    /// `gluLookAt(eye, center, up)` on the current matrix: the real GLU when it reaches
    /// this context, else GLU's formulas.
    pub fn look_at(&self, eye: [f64; 3], center: [f64; 3], up: [f64; 3]) {
        self.make_current();
        match (self.glu, loader::glu()) {
            (GluPath::Real, Some(glu)) => {
                let (e, c, u) = (eye, center, up);
                // SAFETY: value arguments only; GLU's gl* calls reach this context (probed).
                unsafe { (glu.look_at)(e[0], e[1], e[2], c[0], c[1], c[2], u[0], u[1], u[2]) }
            }
            _ => self.formula_look_at(eye, center, up),
        }
    }

    fn formula_look_at(&self, eye: [f64; 3], center: [f64; 3], up: [f64; 3]) {
        self.fns
            .mult_matrix_f(&gl::glu::look_at_rotation(eye, center, up));
        self.fns.glTranslated(-eye[0], -eye[1], -eye[2]);
    }

    /// `gluPerspective(fovy, aspect, near, far)` on the current matrix: the real GLU when
    /// it reaches this context, else GLU's formula.
    pub fn perspective(&self, fovy: f64, aspect: f64, near: f64, far: f64) {
        self.make_current();
        match (self.glu, loader::glu()) {
            // SAFETY: value arguments only; GLU's gl* calls reach this context (probed).
            (GluPath::Real, Some(glu)) => unsafe { (glu.perspective)(fovy, aspect, near, far) },
            _ => {
                if let Some(m) = gl::glu::perspective_matrix(fovy, aspect, near, far) {
                    self.fns.mult_matrix_d(&m);
                }
            }
        }
    }

    /// Reads the whole 8-bit colour buffer, RGBA, row 0 at the top (`glFinish` first).
    #[must_use]
    pub fn read_rgba8_top_down(&self) -> Vec<u8> {
        self.make_current();
        let f = self.fns;
        let (w, h) = (self.width as usize, self.height as usize);
        let mut px = vec![0u8; w * h * 4];
        f.glPixelStorei(gl::PACK_ALIGNMENT, 1);
        f.glFinish();
        // SAFETY: `px` holds w*h RGBA bytes at pack alignment 1.
        unsafe {
            (f.glReadPixels)(
                0,
                0,
                w as GLsizei,
                h as GLsizei,
                gl::RGBA,
                gl::UNSIGNED_BYTE,
                px.as_mut_ptr().cast(),
            )
        };
        f.glPixelStorei(gl::PACK_ALIGNMENT, 4);
        let row = w * 4;
        let mut out = vec![0u8; w * h * 4];
        for (y, dst) in out.chunks_exact_mut(row).enumerate() {
            let src = (h - 1 - y) * row;
            dst.copy_from_slice(&px[src..src + row]);
        }
        out
    }

    /// Reads the colour buffer as floats, GL row order (row 0 at the bottom), 4 per pixel.
    #[must_use]
    pub fn read_rgba_f32(&self) -> Vec<f32> {
        self.make_current();
        let f = self.fns;
        let mut px = vec![0f32; self.width as usize * self.height as usize * 4];
        f.glPixelStorei(gl::PACK_ALIGNMENT, 1);
        f.glFinish();
        // SAFETY: `px` holds w*h RGBA floats.
        unsafe {
            (f.glReadPixels)(
                0,
                0,
                self.width as GLsizei,
                self.height as GLsizei,
                gl::RGBA,
                gl::FLOAT,
                px.as_mut_ptr().cast(),
            )
        };
        f.glPixelStorei(gl::PACK_ALIGNMENT, 4);
        px
    }

    /// Compiles `vertex` and `fragment` (GLSL) into a linked program.
    ///
    /// # Errors
    /// [`Error::Shader`] with the info log.
    pub fn program(&self, vertex: &str, fragment: &str) -> Result<GLuint, Error> {
        self.make_current();
        let f = self.fns;
        let vs = self.shader(c::VERTEX_SHADER, vertex)?;
        let fs = match self.shader(c::FRAGMENT_SHADER, fragment) {
            Ok(s) => s,
            Err(e) => {
                f.glDeleteShader(vs);
                return Err(e);
            }
        };
        let p = f.glCreateProgram();
        f.glAttachShader(p, vs);
        f.glAttachShader(p, fs);
        f.glLinkProgram(p);
        f.glDeleteShader(vs);
        f.glDeleteShader(fs);
        let mut ok = 0;
        // SAFETY: one GLint out.
        unsafe { (f.glGetProgramiv)(p, c::LINK_STATUS, &mut ok) };
        if ok == 0 {
            let mut log = vec![0u8; 8192];
            let mut len = 0;
            // SAFETY: `log` holds 8192 bytes.
            unsafe {
                (f.glGetProgramInfoLog)(p, log.len() as GLsizei, &mut len, log.as_mut_ptr().cast())
            };
            f.glDeleteProgram(p);
            return Err(Error::Shader(format!(
                "linking a program failed: {}",
                String::from_utf8_lossy(&log[..len.max(0) as usize])
            )));
        }
        Ok(p)
    }

    fn shader(&self, kind: u32, source: &str) -> Result<GLuint, Error> {
        let f = self.fns;
        let s = f.glCreateShader(kind);
        let ptr = source.as_ptr().cast::<c_char>();
        let len = source.len() as i32;
        let mut ok: c_int = 0;
        // SAFETY: one string with an explicit length; one GLint out.
        unsafe {
            (f.glShaderSource)(s, 1, &ptr, &len);
            f.glCompileShader(s);
            (f.glGetShaderiv)(s, c::COMPILE_STATUS, &mut ok);
        }
        if ok == 0 {
            let mut log = vec![0u8; 8192];
            let mut n = 0;
            // SAFETY: `log` holds 8192 bytes.
            unsafe {
                (f.glGetShaderInfoLog)(s, log.len() as GLsizei, &mut n, log.as_mut_ptr().cast())
            };
            f.glDeleteShader(s);
            return Err(Error::Shader(format!(
                "compiling a shader failed: {}\n{source}",
                String::from_utf8_lossy(&log[..n.max(0) as usize])
            )));
        }
        Ok(s)
    }
}

/// Releases the current context of `backend` on this thread.
fn release(backend: Option<Backend>) {
    match backend {
        Some(Backend::OsMesa) => {
            if let Some(lib) = loader::osmesa_if_loaded() {
                // SAFETY: OSMesaMakeCurrent(NULL, NULL, ...) releases the current context.
                unsafe {
                    (lib.make_current)(std::ptr::null_mut(), std::ptr::null_mut(), 0, 0, 0);
                }
            }
        }
        Some(Backend::Egl) => {
            if let Some(lib) = loader::egl_if_loaded() {
                // SAFETY: releasing with no surfaces and no context is always allowed.
                unsafe {
                    (lib.make_current)(
                        lib.display,
                        std::ptr::null_mut(),
                        std::ptr::null_mut(),
                        std::ptr::null_mut(),
                    );
                }
            }
        }
        None => {}
    }
    CURRENT.set((0, None));
}

impl Drop for MesaContext {
    fn drop(&mut self) {
        if CURRENT.get().0 == self.id {
            release(Some(self.backend));
        }
        match &self.inner {
            Inner::OsMesa(o) => {
                if let Some(lib) = loader::osmesa_if_loaded() {
                    // SAFETY: created by us, destroyed once, no longer current here; the
                    // buffer is freed only after this body.
                    unsafe { (lib.destroy_context)(o.ctx) };
                }
            }
            Inner::Egl(e) => {
                if let Some(lib) = loader::egl_if_loaded() {
                    // SAFETY: created by us on this display, destroyed once, not current
                    // (its framebuffer and renderbuffers go with it).
                    unsafe {
                        (lib.destroy_context)(lib.display, e.ctx);
                        if !e.surface.is_null() {
                            (lib.destroy_surface)(lib.display, e.surface);
                        }
                    }
                }
            }
        }
    }
}
