//! Loading OSMesa, GL and GLU at run time, and an off-screen GL context.
//!
//! 1. `libOSMesa.so.8` is opened with `RTLD_NOW | RTLD_GLOBAL`, once per
//!    process, and never closed (unloading LLVM-backed drivers is asking for
//!    trouble). Being global, its `gl*` symbols come first in the lookup of
//!    every library opened afterwards.
//! 2. `libGLU.so.1` is then opened the same way. It links glvnd's
//!    `libOpenGL.so.0`, whose dispatch knows nothing of OSMesa contexts, but
//!    its undefined `gl*` symbols bind to OSMesa's (global scope before the
//!    library's own dependencies). [`Mesa::new`] checks this on every context:
//!    after `gluLookAt` the modelview must equal the matrix GLU's source
//!    computes ([`look_at_f32`]); when GLU is missing or the check fails, the
//!    same formulas are multiplied in with `glMultMatrixf/d` instead
//!    ([`GluPath`]).
//! 3. Every GL entry point comes from `OSMesaGetProcAddress`.

use std::ffi::{CStr, c_char, c_int, c_void};
use std::sync::OnceLock;

use anyhow::{Context as _, bail, ensure};
use libloading::os::unix::{Library, RTLD_GLOBAL, RTLD_NOW};

/// `GLenum`.
pub(crate) type GLenum = u32;
/// `GLint`.
pub(crate) type GLint = i32;
/// `GLuint`.
pub(crate) type GLuint = u32;
/// `GLsizei`.
pub(crate) type GLsizei = i32;
/// `GLboolean`.
pub(crate) type GLboolean = u8;

/// GL's enumerants that the backend uses (values from `GL/gl.h` and `glext.h`).
#[allow(dead_code)]
pub(crate) mod consts {
    use super::GLenum;
    pub(crate) const COLOR_BUFFER_BIT: u32 = 0x4000;
    pub(crate) const DEPTH_BUFFER_BIT: u32 = 0x0100;
    pub(crate) const STENCIL_BUFFER_BIT: u32 = 0x0400;
    pub(crate) const LESS: GLenum = 0x0201;
    pub(crate) const EQUAL: GLenum = 0x0202;
    pub(crate) const ALWAYS: GLenum = 0x0207;
    pub(crate) const DEPTH_TEST: GLenum = 0x0B71;
    pub(crate) const DITHER: GLenum = 0x0BD0;
    pub(crate) const BLEND: GLenum = 0x0BE2;
    pub(crate) const STENCIL_TEST: GLenum = 0x0B90;
    pub(crate) const LIGHTING: GLenum = 0x0B50;
    pub(crate) const LIGHT0: GLenum = 0x4000;
    pub(crate) const NORMALIZE: GLenum = 0x0BA1;
    pub(crate) const CULL_FACE: GLenum = 0x0B44;
    pub(crate) const COLOR_MATERIAL: GLenum = 0x0B57;
    pub(crate) const MODELVIEW: GLenum = 0x1700;
    pub(crate) const PROJECTION: GLenum = 0x1701;
    pub(crate) const AMBIENT: GLenum = 0x1200;
    pub(crate) const DIFFUSE: GLenum = 0x1201;
    pub(crate) const SPECULAR: GLenum = 0x1202;
    pub(crate) const POSITION: GLenum = 0x1203;
    pub(crate) const SPOT_DIRECTION: GLenum = 0x1204;
    pub(crate) const SPOT_EXPONENT: GLenum = 0x1205;
    pub(crate) const SPOT_CUTOFF: GLenum = 0x1206;
    pub(crate) const CONSTANT_ATTENUATION: GLenum = 0x1207;
    pub(crate) const LINEAR_ATTENUATION: GLenum = 0x1208;
    pub(crate) const QUADRATIC_ATTENUATION: GLenum = 0x1209;
    pub(crate) const EMISSION: GLenum = 0x1600;
    pub(crate) const SHININESS: GLenum = 0x1601;
    pub(crate) const AMBIENT_AND_DIFFUSE: GLenum = 0x1602;
    pub(crate) const LIGHT_MODEL_LOCAL_VIEWER: GLenum = 0x0B51;
    pub(crate) const LIGHT_MODEL_TWO_SIDE: GLenum = 0x0B52;
    pub(crate) const LIGHT_MODEL_AMBIENT: GLenum = 0x0B53;
    pub(crate) const LIGHT_MODEL_COLOR_CONTROL: GLenum = 0x81F8;
    pub(crate) const SINGLE_COLOR: GLenum = 0x81F9;
    pub(crate) const SEPARATE_SPECULAR_COLOR: GLenum = 0x81FA;
    pub(crate) const FLAT: GLenum = 0x1D00;
    pub(crate) const SMOOTH: GLenum = 0x1D01;
    pub(crate) const FRONT: GLenum = 0x0404;
    pub(crate) const BACK: GLenum = 0x0405;
    pub(crate) const FRONT_AND_BACK: GLenum = 0x0408;
    pub(crate) const CCW: GLenum = 0x0901;
    pub(crate) const TRIANGLES: GLenum = 0x0004;
    pub(crate) const QUADS: GLenum = 0x0007;
    pub(crate) const KEEP: GLenum = 0x1E00;
    pub(crate) const REPLACE: GLenum = 0x1E01;
    pub(crate) const INVERT: GLenum = 0x150A;
    pub(crate) const SRC_ALPHA: GLenum = 0x0302;
    pub(crate) const ONE_MINUS_SRC_ALPHA: GLenum = 0x0303;
    pub(crate) const RGBA: GLenum = 0x1908;
    pub(crate) const UNSIGNED_BYTE: GLenum = 0x1401;
    pub(crate) const FLOAT: GLenum = 0x1406;
    pub(crate) const PACK_ALIGNMENT: GLenum = 0x0D05;
    pub(crate) const MODELVIEW_MATRIX: GLenum = 0x0BA6;
    pub(crate) const RENDERER: GLenum = 0x1F01;
    pub(crate) const VERSION: GLenum = 0x1F02;
    pub(crate) const VERTEX_SHADER: GLenum = 0x8B31;
    pub(crate) const FRAGMENT_SHADER: GLenum = 0x8B30;
    pub(crate) const COMPILE_STATUS: GLenum = 0x8B81;
    pub(crate) const LINK_STATUS: GLenum = 0x8B82;
    pub(crate) const CLAMP_VERTEX_COLOR: GLenum = 0x891A;
    pub(crate) const CLAMP_FRAGMENT_COLOR: GLenum = 0x891B;
    pub(crate) const CLAMP_READ_COLOR: GLenum = 0x891C;
    pub(crate) const FALSE: GLenum = 0;
    pub(crate) const TRUE: GLenum = 1;
    /// `OSMESA_RGBA` is `GL_RGBA`.
    pub(crate) const OSMESA_RGBA: GLenum = RGBA;
    /// `OSMESA_Y_UP`: row 0 of the buffer is the bottom row when 1 (the default).
    pub(crate) const OSMESA_Y_UP: super::GLint = 0x11;
}

/// Declares the GL function table: one function-pointer field per entry
/// point, and a safe method of the same name for every entry point whose
/// arguments are plain values (pointer-taking ones get hand-written wrappers).
macro_rules! gl_api {
    (
        values { $( fn $v:ident($($va:ident: $vt:ty),* $(,)?) $(-> $vr:ty)?; )* }
        pointers { $( fn $p:ident($($pa:ident: $pt:ty),* $(,)?) $(-> $pr:ty)?; )* }
    ) => {
        /// GL entry points, resolved through `OSMesaGetProcAddress`.
        #[allow(non_snake_case)]
        pub(crate) struct Gl {
            $( $v: unsafe extern "C" fn($($vt),*) $(-> $vr)?, )*
            $( pub(crate) $p: unsafe extern "C" fn($($pt),*) $(-> $pr)?, )*
        }

        #[allow(non_snake_case, dead_code)]
        impl Gl {
            /// Resolves every entry point; an error names the first missing one.
            fn load(get: &dyn Fn(&CStr) -> *const c_void) -> anyhow::Result<Gl> {
                Ok(Gl {
                    $( $v: {
                        let name = concat!(stringify!($v), "\0");
                        let p = get(CStr::from_bytes_with_nul(name.as_bytes()).expect("NUL-terminated"));
                        ensure!(!p.is_null(), "OSMesa does not provide {}", stringify!($v));
                        // SAFETY: the symbol is the GL entry point of this name, whose C
                        // signature is the one declared here.
                        unsafe { std::mem::transmute::<*const c_void, unsafe extern "C" fn($($vt),*) $(-> $vr)?>(p) }
                    }, )*
                    $( $p: {
                        let name = concat!(stringify!($p), "\0");
                        let p = get(CStr::from_bytes_with_nul(name.as_bytes()).expect("NUL-terminated"));
                        ensure!(!p.is_null(), "OSMesa does not provide {}", stringify!($p));
                        // SAFETY: as above.
                        unsafe { std::mem::transmute::<*const c_void, unsafe extern "C" fn($($pt),*) $(-> $pr)?>(p) }
                    }, )*
                })
            }
            $(
                /// The GL function of this name (value arguments only).
                pub(crate) fn $v(&self, $($va: $vt),*) $(-> $vr)? {
                    // SAFETY: value arguments only; without a current context Mesa's
                    // dispatch makes the call a no-op.
                    unsafe { (self.$v)($($va),*) }
                }
            )*
        }
    };
}

gl_api! {
    values {
        fn glClearColor(r: f32, g: f32, b: f32, a: f32);
        fn glClearDepth(d: f64);
        fn glClearStencil(s: GLint);
        fn glClear(mask: u32);
        fn glDepthFunc(func: GLenum);
        fn glDepthMask(flag: GLboolean);
        fn glColorMask(r: GLboolean, g: GLboolean, b: GLboolean, a: GLboolean);
        fn glEnable(cap: GLenum);
        fn glDisable(cap: GLenum);
        fn glViewport(x: GLint, y: GLint, w: GLsizei, h: GLsizei);
        fn glMatrixMode(mode: GLenum);
        fn glLoadIdentity();
        fn glOrtho(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64);
        fn glFrustum(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64);
        fn glTranslatef(x: f32, y: f32, z: f32);
        fn glTranslated(x: f64, y: f64, z: f64);
        fn glRotatef(angle: f32, x: f32, y: f32, z: f32);
        fn glScalef(x: f32, y: f32, z: f32);
        fn glPushMatrix();
        fn glPopMatrix();
        fn glLightf(light: GLenum, pname: GLenum, param: f32);
        fn glLightModeli(pname: GLenum, param: GLint);
        fn glMaterialf(face: GLenum, pname: GLenum, param: f32);
        fn glShadeModel(mode: GLenum);
        fn glCullFace(mode: GLenum);
        fn glFrontFace(mode: GLenum);
        fn glColorMaterial(face: GLenum, mode: GLenum);
        fn glColor4f(r: f32, g: f32, b: f32, a: f32);
        fn glNormal3f(x: f32, y: f32, z: f32);
        fn glVertex3f(x: f32, y: f32, z: f32);
        fn glBegin(mode: GLenum);
        fn glEnd();
        fn glBlendFunc(s: GLenum, d: GLenum);
        fn glStencilFunc(func: GLenum, reference: GLint, mask: GLuint);
        fn glStencilOp(sfail: GLenum, dpfail: GLenum, dppass: GLenum);
        fn glStencilMask(mask: GLuint);
        fn glPixelStorei(pname: GLenum, param: GLint);
        fn glFinish();
        fn glGetError() -> GLenum;
        fn glClampColor(target: GLenum, clamp: GLenum);
        fn glCreateShader(kind: GLenum) -> GLuint;
        fn glCompileShader(shader: GLuint);
        fn glCreateProgram() -> GLuint;
        fn glAttachShader(program: GLuint, shader: GLuint);
        fn glLinkProgram(program: GLuint);
        fn glUseProgram(program: GLuint);
        fn glDeleteShader(shader: GLuint);
        fn glDeleteProgram(program: GLuint);
    }
    pointers {
        fn glLightfv(light: GLenum, pname: GLenum, params: *const f32);
        fn glLightModelfv(pname: GLenum, params: *const f32);
        fn glMaterialfv(face: GLenum, pname: GLenum, params: *const f32);
        fn glMultMatrixd(m: *const f64);
        fn glMultMatrixf(m: *const f32);
        fn glLoadMatrixd(m: *const f64);
        fn glGetDoublev(pname: GLenum, params: *mut f64);
        fn glReadPixels(x: GLint, y: GLint, w: GLsizei, h: GLsizei, format: GLenum, kind: GLenum, data: *mut c_void);
        fn glGetString(name: GLenum) -> *const u8;
        fn glShaderSource(shader: GLuint, count: GLsizei, strings: *const *const c_char, lengths: *const GLint);
        fn glGetShaderiv(shader: GLuint, pname: GLenum, params: *mut GLint);
        fn glGetShaderInfoLog(shader: GLuint, max: GLsizei, len: *mut GLsizei, log: *mut c_char);
        fn glGetProgramiv(program: GLuint, pname: GLenum, params: *mut GLint);
        fn glGetProgramInfoLog(program: GLuint, max: GLsizei, len: *mut GLsizei, log: *mut c_char);
    }
}

#[allow(non_snake_case)]
impl Gl {
    /// `glLightfv` with four values (position, colours).
    pub(crate) fn light4(&self, light: GLenum, pname: GLenum, v: [f32; 4]) {
        // SAFETY: `v` holds the 4 floats these pnames read.
        unsafe { (self.glLightfv)(light, pname, v.as_ptr()) }
    }
    /// `glLightfv(GL_SPOT_DIRECTION)`: three values.
    pub(crate) fn light3(&self, light: GLenum, pname: GLenum, v: [f32; 3]) {
        // SAFETY: `v` holds the 3 floats GL_SPOT_DIRECTION reads.
        unsafe { (self.glLightfv)(light, pname, v.as_ptr()) }
    }
    /// `glLightModelfv` with four values.
    pub(crate) fn light_model4(&self, pname: GLenum, v: [f32; 4]) {
        // SAFETY: 4 floats for GL_LIGHT_MODEL_AMBIENT.
        unsafe { (self.glLightModelfv)(pname, v.as_ptr()) }
    }
    /// `glMaterialfv` with four values.
    pub(crate) fn material4(&self, face: GLenum, pname: GLenum, v: [f32; 4]) {
        // SAFETY: 4 floats for the colour pnames.
        unsafe { (self.glMaterialfv)(face, pname, v.as_ptr()) }
    }
    /// `glMultMatrixd` of a column-major matrix.
    pub(crate) fn mult_matrix_d(&self, m: &[f64; 16]) {
        // SAFETY: 16 doubles.
        unsafe { (self.glMultMatrixd)(m.as_ptr()) }
    }
    /// `glMultMatrixf` of a column-major matrix.
    pub(crate) fn mult_matrix_f(&self, m: &[f32; 16]) {
        // SAFETY: 16 floats.
        unsafe { (self.glMultMatrixf)(m.as_ptr()) }
    }
    /// `glLoadMatrixd` of a column-major matrix.
    pub(crate) fn load_matrix_d(&self, m: &[f64; 16]) {
        // SAFETY: 16 doubles.
        unsafe { (self.glLoadMatrixd)(m.as_ptr()) }
    }
    /// `glGetDoublev` of a 16-value matrix query (column-major).
    pub(crate) fn get_matrix(&self, pname: GLenum) -> [f64; 16] {
        let mut m = [0.0; 16];
        // SAFETY: matrix queries write 16 doubles.
        unsafe { (self.glGetDoublev)(pname, m.as_mut_ptr()) };
        m
    }
    /// `glGetString` as a Rust string (empty when GL returns NULL).
    pub(crate) fn get_string(&self, name: GLenum) -> String {
        // SAFETY: GL returns NULL or a static NUL-terminated string.
        unsafe {
            let p = (self.glGetString)(name);
            if p.is_null() {
                String::new()
            } else {
                CStr::from_ptr(p.cast()).to_string_lossy().into_owned()
            }
        }
    }
    /// `glNormal3fv`.
    pub(crate) fn normal(&self, n: [f32; 3]) {
        self.glNormal3f(n[0], n[1], n[2]);
    }
    /// `glVertex3fv`.
    pub(crate) fn vertex(&self, p: [f32; 3]) {
        self.glVertex3f(p[0], p[1], p[2]);
    }
    /// `glColor4fv`.
    pub(crate) fn color(&self, c: [f32; 4]) {
        self.glColor4f(c[0], c[1], c[2], c[3]);
    }
    /// Fails with the pending `glGetError` code, if any, naming `what`.
    pub(crate) fn check(&self, what: &str) -> anyhow::Result<()> {
        let e = self.glGetError();
        ensure!(e == 0, "GL error 0x{e:04X} after {what}");
        Ok(())
    }
}

type OsMesaContext = *mut c_void;

/// The OSMesa and GLU entry points, and the libraries that hold them (never closed).
struct Libs {
    create_context_ext:
        unsafe extern "C" fn(GLenum, GLint, GLint, GLint, OsMesaContext) -> OsMesaContext,
    make_current:
        unsafe extern "C" fn(OsMesaContext, *mut c_void, GLenum, GLsizei, GLsizei) -> GLboolean,
    destroy_context: unsafe extern "C" fn(OsMesaContext),
    pixel_store: unsafe extern "C" fn(GLint, GLint),
    gl: Gl,
    glu: Option<GluFns>,
    _osmesa: Library,
    _glu_lib: Option<Library>,
}

struct GluFns {
    look_at: unsafe extern "C" fn(f64, f64, f64, f64, f64, f64, f64, f64, f64),
    perspective: unsafe extern "C" fn(f64, f64, f64, f64),
}

/// The message when OSMesa cannot be loaded.
pub(crate) const MISSING: &str = "Mesa's OSMesa is not installed: apt-get install libosmesa6";

fn load_libs() -> anyhow::Result<Libs> {
    // SAFETY: loading a system library runs its initialisers; OSMesa's are sound.
    let osmesa = unsafe { Library::open(Some("libOSMesa.so.8"), RTLD_NOW | RTLD_GLOBAL) }
        .map_err(|e| anyhow::anyhow!("{MISSING} ({e})"))?;
    // SAFETY: each symbol is the OSMesa function of that name with the declared C signature.
    unsafe {
        let create_context_ext = *osmesa.get(b"OSMesaCreateContextExt\0").context(MISSING)?;
        let make_current = *osmesa.get(b"OSMesaMakeCurrent\0").context(MISSING)?;
        let destroy_context = *osmesa.get(b"OSMesaDestroyContext\0").context(MISSING)?;
        let pixel_store = *osmesa.get(b"OSMesaPixelStore\0").context(MISSING)?;
        let get_proc: unsafe extern "C" fn(*const c_char) -> *const c_void =
            *osmesa.get(b"OSMesaGetProcAddress\0").context(MISSING)?;
        let gl = Gl::load(&|name: &CStr| get_proc(name.as_ptr()))?;
        let glu_lib = Library::open(Some("libGLU.so.1"), RTLD_NOW | RTLD_GLOBAL).ok();
        let glu = glu_lib.as_ref().and_then(|lib| {
            Some(GluFns {
                look_at: *lib.get(b"gluLookAt\0").ok()?,
                perspective: *lib.get(b"gluPerspective\0").ok()?,
            })
        });
        Ok(Libs {
            create_context_ext,
            make_current,
            destroy_context,
            pixel_store,
            gl,
            glu,
            _osmesa: osmesa,
            _glu_lib: glu_lib,
        })
    }
}

fn libs() -> anyhow::Result<&'static Libs> {
    static LIBS: OnceLock<Result<Libs, String>> = OnceLock::new();
    LIBS.get_or_init(|| load_libs().map_err(|e| format!("{e:#}")))
        .as_ref()
        .map_err(|e| anyhow::anyhow!("{e}"))
}

/// How `gluLookAt` and `gluPerspective` reach the matrix stack.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum GluPath {
    /// The real `libGLU.so.1`, bound to OSMesa's GL (checked on each context).
    Real,
    /// GLU's own formulas, multiplied in by us (GLU missing or bound elsewhere).
    Formulas,
}

/// The colour buffer of a context.
enum Buffer {
    U8(Vec<u8>),
    F32(Vec<f32>),
}

/// An OSMesa context, current on the thread that made it, with its colour buffer.
///
/// 24-bit depth, 8-bit stencil, RGBA colour (8-bit or 32-bit float).
pub(crate) struct Mesa {
    libs: &'static Libs,
    ctx: OsMesaContext,
    buffer: Buffer,
    width: u32,
    height: u32,
    glu: GluPath,
}

impl Mesa {
    /// Creates a `width x height` context (`float`: a GL_FLOAT colour buffer) and makes it current.
    pub(crate) fn new(width: u32, height: u32, float: bool) -> anyhow::Result<Mesa> {
        let libs = libs()?;
        ensure!(
            (1..=16384).contains(&width) && (1..=16384).contains(&height),
            "bad size {width}x{height}"
        );
        let n = width as usize * height as usize * 4;
        let mut buffer = if float {
            Buffer::F32(vec![0.0; n])
        } else {
            Buffer::U8(vec![0; n])
        };
        // SAFETY: documented OSMesa calls; the buffer outlives the context (both are owned
        // by `Mesa`, and `Drop` releases the context first).
        let ctx = unsafe {
            (libs.create_context_ext)(consts::OSMESA_RGBA, 24, 8, 0, std::ptr::null_mut())
        };
        ensure!(!ctx.is_null(), "OSMesaCreateContextExt failed");
        let (ptr, kind) = match &mut buffer {
            Buffer::U8(b) => (b.as_mut_ptr().cast::<c_void>(), consts::UNSIGNED_BYTE),
            Buffer::F32(b) => (b.as_mut_ptr().cast::<c_void>(), consts::FLOAT),
        };
        // SAFETY: as above; `ptr` holds width*height*4 elements of `kind`.
        let ok =
            unsafe { (libs.make_current)(ctx, ptr, kind, width as GLsizei, height as GLsizei) };
        let mut mesa = Mesa {
            libs,
            ctx,
            buffer,
            width,
            height,
            glu: GluPath::Formulas,
        };
        ensure!(ok != 0, "OSMesaMakeCurrent failed");
        // SAFETY: plain OSMesa state call with a current context.
        unsafe { (libs.pixel_store)(consts::OSMESA_Y_UP, 1) };
        mesa.glu = mesa.probe_glu();
        Ok(mesa)
    }

    /// The GL functions.
    pub(crate) fn gl(&self) -> &'static Gl {
        &self.libs.gl
    }

    /// Which GLU path this context uses.
    #[cfg(test)]
    pub(crate) fn glu_path(&self) -> GluPath {
        self.glu
    }

    /// Checks that the real `gluLookAt` changes this context's modelview as GLU's source says.
    fn probe_glu(&self) -> GluPath {
        let Some(glu) = &self.libs.glu else {
            return GluPath::Formulas;
        };
        let gl = self.gl();
        let (eye, center, up) = ([6.0f32, 5.0, 8.0], [0.0f32, 0.5, 0.0], [0.0f32, 1.0, 0.0]);
        gl.glMatrixMode(consts::MODELVIEW);
        gl.glLoadIdentity();
        // SAFETY: value arguments only.
        unsafe {
            (glu.look_at)(
                eye[0].into(),
                eye[1].into(),
                eye[2].into(),
                center[0].into(),
                center[1].into(),
                center[2].into(),
                up[0].into(),
                up[1].into(),
                up[2].into(),
            )
        };
        let real = gl.get_matrix(consts::MODELVIEW_MATRIX);
        gl.glLoadIdentity();
        self.formula_look_at(eye, center, up);
        let ours = gl.get_matrix(consts::MODELVIEW_MATRIX);
        gl.glLoadIdentity();
        let close = real.iter().zip(&ours).all(|(a, b)| (a - b).abs() <= 1e-5);
        if close && real[0] != 1.0 {
            GluPath::Real
        } else {
            GluPath::Formulas
        }
    }

    /// `gluLookAt(eye, center, up)` on the current matrix.
    pub(crate) fn look_at(&self, eye: [f32; 3], center: [f32; 3], up: [f32; 3]) {
        match (self.glu, &self.libs.glu) {
            (GluPath::Real, Some(glu)) => {
                let d = |v: [f32; 3]| v.map(f64::from);
                let (e, c, u) = (d(eye), d(center), d(up));
                // SAFETY: value arguments only; GLU's gl* calls reach this context (probed).
                unsafe { (glu.look_at)(e[0], e[1], e[2], c[0], c[1], c[2], u[0], u[1], u[2]) }
            }
            _ => self.formula_look_at(eye, center, up),
        }
    }

    fn formula_look_at(&self, eye: [f32; 3], center: [f32; 3], up: [f32; 3]) {
        let gl = self.gl();
        gl.mult_matrix_f(&look_at_f32(eye, center, up));
        gl.glTranslated(-f64::from(eye[0]), -f64::from(eye[1]), -f64::from(eye[2]));
    }

    /// `gluPerspective(fovy, aspect, near, far)` on the current matrix.
    pub(crate) fn perspective(&self, fovy: f64, aspect: f64, near: f64, far: f64) {
        match (self.glu, &self.libs.glu) {
            // SAFETY: value arguments only; GLU's gl* calls reach this context (probed).
            (GluPath::Real, Some(glu)) => unsafe { (glu.perspective)(fovy, aspect, near, far) },
            _ => self
                .gl()
                .mult_matrix_d(&perspective_f64(fovy, aspect, near, far)),
        }
    }

    /// Reads the 8-bit colour buffer; row 0 of the image is the top row.
    pub(crate) fn read_rgba8(&self) -> image::RgbaImage {
        let gl = self.gl();
        let (w, h) = (self.width, self.height);
        let mut px = vec![0u8; w as usize * h as usize * 4];
        gl.glPixelStorei(consts::PACK_ALIGNMENT, 1);
        gl.glFinish();
        // SAFETY: `px` holds w*h RGBA bytes; pack alignment 1.
        unsafe {
            (gl.glReadPixels)(
                0,
                0,
                w as GLsizei,
                h as GLsizei,
                consts::RGBA,
                consts::UNSIGNED_BYTE,
                px.as_mut_ptr().cast(),
            )
        };
        let row = w as usize * 4;
        let mut img = image::RgbaImage::new(w, h);
        for (y, out) in img.chunks_exact_mut(row).enumerate() {
            let gl_row = h as usize - 1 - y;
            out.copy_from_slice(&px[gl_row * row..(gl_row + 1) * row]);
        }
        img
    }

    /// Reads the colour buffer as floats, GL row order (row 0 at the bottom), 4 per pixel.
    pub(crate) fn read_rgba_f32(&self) -> Vec<f32> {
        let gl = self.gl();
        let mut px = vec![0f32; self.width as usize * self.height as usize * 4];
        gl.glPixelStorei(consts::PACK_ALIGNMENT, 1);
        gl.glFinish();
        // SAFETY: `px` holds w*h RGBA floats.
        unsafe {
            (gl.glReadPixels)(
                0,
                0,
                self.width as GLsizei,
                self.height as GLsizei,
                consts::RGBA,
                consts::FLOAT,
                px.as_mut_ptr().cast(),
            )
        };
        px
    }

    /// Compiles `vertex` and `fragment` (GLSL) into a linked program; errors carry the info log.
    pub(crate) fn program(&self, vertex: &str, fragment: &str) -> anyhow::Result<GLuint> {
        let gl = self.gl();
        let vs = self.shader(consts::VERTEX_SHADER, vertex)?;
        let fs = self.shader(consts::FRAGMENT_SHADER, fragment)?;
        let p = gl.glCreateProgram();
        gl.glAttachShader(p, vs);
        gl.glAttachShader(p, fs);
        gl.glLinkProgram(p);
        gl.glDeleteShader(vs);
        gl.glDeleteShader(fs);
        let mut ok = 0;
        // SAFETY: one GLint out.
        unsafe { (gl.glGetProgramiv)(p, consts::LINK_STATUS, &mut ok) };
        if ok == 0 {
            let mut log = vec![0u8; 8192];
            let mut len = 0;
            // SAFETY: `log` holds 8192 bytes.
            unsafe {
                (gl.glGetProgramInfoLog)(p, log.len() as GLsizei, &mut len, log.as_mut_ptr().cast())
            };
            gl.glDeleteProgram(p);
            bail!(
                "linking the phong program failed: {}",
                String::from_utf8_lossy(&log[..len.max(0) as usize])
            );
        }
        Ok(p)
    }

    fn shader(&self, kind: GLenum, source: &str) -> anyhow::Result<GLuint> {
        let gl = self.gl();
        let s = gl.glCreateShader(kind);
        let ptr = source.as_ptr().cast::<c_char>();
        let len = source.len() as GLint;
        let mut ok: c_int = 0;
        // SAFETY: one string with an explicit length; one GLint out.
        unsafe {
            (gl.glShaderSource)(s, 1, &ptr, &len);
            gl.glCompileShader(s);
            (gl.glGetShaderiv)(s, consts::COMPILE_STATUS, &mut ok);
        }
        if ok == 0 {
            let mut log = vec![0u8; 8192];
            let mut n = 0;
            // SAFETY: `log` holds 8192 bytes.
            unsafe {
                (gl.glGetShaderInfoLog)(s, log.len() as GLsizei, &mut n, log.as_mut_ptr().cast())
            };
            gl.glDeleteShader(s);
            bail!(
                "compiling a phong shader failed: {}\n{source}",
                String::from_utf8_lossy(&log[..n.max(0) as usize])
            );
        }
        Ok(s)
    }
}

impl Drop for Mesa {
    fn drop(&mut self) {
        // SAFETY: the context was created by us and is destroyed once; the buffer is
        // still alive here (fields drop after this body).
        unsafe {
            (self.libs.make_current)(std::ptr::null_mut(), std::ptr::null_mut(), 0, 0, 0);
            (self.libs.destroy_context)(self.ctx);
        }
        let _ = &self.buffer;
    }
}

/// The rotation part of SGI GLU's `gluLookAt`, column-major, computed as its
/// source does: in `float`, `forward = normalize(center - eye)`,
/// `side = normalize(forward x up)`, `up' = side x forward`, rows
/// `(side, up', -forward)`; GLU then calls `glMultMatrixf` of it and
/// `glTranslated(-eye)`. `normalize` divides by `sqrt` of the squared length
/// (computed in double, stored in float) and leaves a zero vector alone.
pub(crate) fn look_at_f32(eye: [f32; 3], center: [f32; 3], up: [f32; 3]) -> [f32; 16] {
    fn normalize(v: &mut [f32; 3]) {
        let r = f64::from(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt() as f32;
        if r != 0.0 {
            for c in v.iter_mut() {
                *c /= r;
            }
        }
    }
    fn cross(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    }
    let mut f = [center[0] - eye[0], center[1] - eye[1], center[2] - eye[2]];
    normalize(&mut f);
    let mut s = cross(f, up);
    normalize(&mut s);
    let u = cross(s, f);
    [
        s[0], u[0], -f[0], 0.0, s[1], u[1], -f[1], 0.0, s[2], u[2], -f[2], 0.0, 0.0, 0.0, 0.0, 1.0,
    ]
}

/// GLU's `gluPerspective` matrix, column-major, in double as its source computes it:
/// `f = cos(a)/sin(a)` with `a = fovy/2` in radians; `(f/aspect, f, (far+near)/(near-far), -1,
/// 2 far near/(near-far))`.
pub(crate) fn perspective_f64(fovy: f64, aspect: f64, near: f64, far: f64) -> [f64; 16] {
    let radians = fovy / 2.0 * std::f64::consts::PI / 180.0;
    let dz = far - near;
    let cot = radians.cos() / radians.sin();
    let mut m = [0.0; 16];
    m[0] = cot / aspect;
    m[5] = cot;
    m[10] = -(far + near) / dz;
    m[11] = -1.0;
    m[14] = -2.0 * near * far / dz;
    m
}
