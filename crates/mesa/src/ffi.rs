//! GL's C types, the raw enumerants the backend needs beyond illume-gl's, and
//! [`GlFns`]: every GL entry point the backend calls, resolved at run time.

use std::ffi::{CStr, c_char, c_void};

use crate::Error;

/// `GLenum`.
pub type GLenum = u32;
/// `GLint`.
pub type GLint = i32;
/// `GLuint`.
pub type GLuint = u32;
/// `GLsizei`.
pub type GLsizei = i32;
/// `GLboolean`.
pub type GLboolean = u8;

/// GL's enumerants the backend uses that are not in illume-gl's set (values from
/// `GL/gl.h` and `glext.h`).
pub mod consts {
    use super::GLenum;
    /// `GL_RENDERER`.
    pub const RENDERER: GLenum = 0x1F01;
    /// `GL_VERSION`.
    pub const VERSION: GLenum = 0x1F02;
    /// `GL_VERTEX_SHADER`.
    pub const VERTEX_SHADER: GLenum = 0x8B31;
    /// `GL_FRAGMENT_SHADER`.
    pub const FRAGMENT_SHADER: GLenum = 0x8B30;
    /// `GL_COMPILE_STATUS`.
    pub const COMPILE_STATUS: GLenum = 0x8B81;
    /// `GL_LINK_STATUS`.
    pub const LINK_STATUS: GLenum = 0x8B82;
    /// `GL_CLAMP_VERTEX_COLOR`.
    pub const CLAMP_VERTEX_COLOR: GLenum = 0x891A;
    /// `GL_CLAMP_FRAGMENT_COLOR`.
    pub const CLAMP_FRAGMENT_COLOR: GLenum = 0x891B;
    /// `GL_CLAMP_READ_COLOR`.
    pub const CLAMP_READ_COLOR: GLenum = 0x891C;
    /// `GL_FRAMEBUFFER`.
    pub const FRAMEBUFFER: GLenum = 0x8D40;
    /// `GL_RENDERBUFFER`.
    pub const RENDERBUFFER: GLenum = 0x8D41;
    /// `GL_FRAMEBUFFER_COMPLETE`.
    pub const FRAMEBUFFER_COMPLETE: GLenum = 0x8CD5;
    /// `GL_COLOR_ATTACHMENT0`.
    pub const COLOR_ATTACHMENT0: GLenum = 0x8CE0;
    /// `GL_DEPTH_STENCIL_ATTACHMENT`.
    pub const DEPTH_STENCIL_ATTACHMENT: GLenum = 0x821A;
    /// `GL_RGBA8`.
    pub const RGBA8: GLenum = 0x8058;
    /// `GL_RGBA32F`.
    pub const RGBA32F: GLenum = 0x8814;
    /// `GL_DEPTH24_STENCIL8`.
    pub const DEPTH24_STENCIL8: GLenum = 0x88F0;
    /// `GL_CURRENT_PROGRAM`.
    pub const CURRENT_PROGRAM: GLenum = 0x8B8D;
}

/// Declares the GL function table: one function-pointer field per entry point, and a
/// safe method of the same name for every entry point whose arguments are plain values
/// (pointer-taking ones are called through their public fields, in `unsafe` blocks).
macro_rules! gl_api {
    (
        values { $( fn $v:ident($($va:ident: $vt:ty),* $(,)?) $(-> $vr:ty)?; )* }
        pointers { $( fn $p:ident($($pa:ident: $pt:ty),* $(,)?) $(-> $pr:ty)?; )* }
    ) => {
        /// GL's entry points, resolved through `OSMesaGetProcAddress` or
        /// `eglGetProcAddress`: a plain-value call is a safe method of GL's name (without
        /// a current context Mesa's dispatch makes it a no-op); a call taking pointers is
        /// a public field, called in `unsafe` with the pointer's length checked.
        #[allow(non_snake_case)]
        pub struct GlFns {
            $( $v: unsafe extern "C" fn($($vt),*) $(-> $vr)?, )*
            $(
                #[doc = concat!("`", stringify!($p), "`.")]
                pub $p: unsafe extern "C" fn($($pt),*) $(-> $pr)?,
            )*
        }

        #[allow(non_snake_case)]
        impl GlFns {
            /// Resolves every entry point through `get`; an error names the first missing one.
            pub(crate) fn load(
                library: &'static str,
                get: &dyn Fn(&CStr) -> *const c_void,
            ) -> Result<GlFns, Error> {
                Ok(GlFns {
                    $( $v: {
                        let p = get(c_name(concat!(stringify!($v), "\0")));
                        if p.is_null() {
                            return Err(Error::MissingFunction { library, name: stringify!($v) });
                        }
                        // SAFETY: the symbol is the GL entry point of this name, whose C
                        // signature is the one declared here (GL/gl.h, glext.h).
                        unsafe { std::mem::transmute::<*const c_void, unsafe extern "C" fn($($vt),*) $(-> $vr)?>(p) }
                    }, )*
                    $( $p: {
                        let p = get(c_name(concat!(stringify!($p), "\0")));
                        if p.is_null() {
                            return Err(Error::MissingFunction { library, name: stringify!($p) });
                        }
                        // SAFETY: as above.
                        unsafe { std::mem::transmute::<*const c_void, unsafe extern "C" fn($($pt),*) $(-> $pr)?>(p) }
                    }, )*
                })
            }
            $(
                #[doc = concat!("`", stringify!($v), "` (value arguments only).")]
                #[inline]
                pub fn $v(&self, $($va: $vt),*) $(-> $vr)? {
                    // SAFETY: value arguments only, which GL validates itself; without a
                    // current context Mesa's dispatch makes the call a no-op.
                    unsafe { (self.$v)($($va),*) }
                }
            )*
        }
    };
}

fn c_name(s: &'static str) -> &'static CStr {
    CStr::from_bytes_with_nul(s.as_bytes()).unwrap_or(c"")
}

gl_api! {
    values {
        fn glEnable(cap: GLenum);
        fn glDisable(cap: GLenum);
        fn glIsEnabled(cap: GLenum) -> GLboolean;
        fn glEnableClientState(array: GLenum);
        fn glDisableClientState(array: GLenum);
        fn glLightf(light: GLenum, pname: GLenum, param: f32);
        fn glLighti(light: GLenum, pname: GLenum, param: GLint);
        fn glLightModelf(pname: GLenum, param: f32);
        fn glLightModeli(pname: GLenum, param: GLint);
        fn glMaterialf(face: GLenum, pname: GLenum, param: f32);
        fn glMateriali(face: GLenum, pname: GLenum, param: GLint);
        fn glColorMaterial(face: GLenum, mode: GLenum);
        fn glShadeModel(mode: GLenum);
        fn glFrontFace(mode: GLenum);
        fn glCullFace(mode: GLenum);
        fn glDepthFunc(func: GLenum);
        fn glDepthMask(flag: GLboolean);
        fn glColorMask(r: GLboolean, g: GLboolean, b: GLboolean, a: GLboolean);
        fn glStencilFunc(func: GLenum, reference: GLint, mask: GLuint);
        fn glStencilOp(sfail: GLenum, dpfail: GLenum, dppass: GLenum);
        fn glStencilMask(mask: GLuint);
        fn glBlendFunc(s: GLenum, d: GLenum);
        fn glScissor(x: GLint, y: GLint, w: GLsizei, h: GLsizei);
        fn glClearColor(r: f32, g: f32, b: f32, a: f32);
        fn glClearDepth(d: f64);
        fn glClearStencil(s: GLint);
        fn glClear(mask: u32);
        fn glViewport(x: GLint, y: GLint, w: GLsizei, h: GLsizei);
        fn glPixelStorei(pname: GLenum, param: GLint);
        fn glFinish();
        fn glFlush();
        fn glGetError() -> GLenum;
        fn glMatrixMode(mode: GLenum);
        fn glLoadIdentity();
        fn glPushMatrix();
        fn glPopMatrix();
        fn glTranslatef(x: f32, y: f32, z: f32);
        fn glTranslated(x: f64, y: f64, z: f64);
        fn glRotatef(angle: f32, x: f32, y: f32, z: f32);
        fn glRotated(angle: f64, x: f64, y: f64, z: f64);
        fn glScalef(x: f32, y: f32, z: f32);
        fn glScaled(x: f64, y: f64, z: f64);
        fn glOrtho(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64);
        fn glFrustum(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64);
        fn glBegin(mode: GLenum);
        fn glEnd();
        fn glVertex2f(x: f32, y: f32);
        fn glVertex3f(x: f32, y: f32, z: f32);
        fn glVertex4f(x: f32, y: f32, z: f32, w: f32);
        fn glNormal3f(x: f32, y: f32, z: f32);
        fn glColor3f(r: f32, g: f32, b: f32);
        fn glColor4f(r: f32, g: f32, b: f32, a: f32);
        fn glColor3ub(r: u8, g: u8, b: u8);
        fn glColor4ub(r: u8, g: u8, b: u8, a: u8);
        fn glDrawArrays(mode: GLenum, first: GLint, count: GLsizei);
        fn glClampColor(target: GLenum, clamp: GLenum);
        fn glCreateShader(kind: GLenum) -> GLuint;
        fn glCompileShader(shader: GLuint);
        fn glCreateProgram() -> GLuint;
        fn glAttachShader(program: GLuint, shader: GLuint);
        fn glLinkProgram(program: GLuint);
        fn glUseProgram(program: GLuint);
        fn glDeleteShader(shader: GLuint);
        fn glDeleteProgram(program: GLuint);
        fn glBindFramebuffer(target: GLenum, framebuffer: GLuint);
        fn glBindRenderbuffer(target: GLenum, renderbuffer: GLuint);
        fn glRenderbufferStorage(target: GLenum, format: GLenum, w: GLsizei, h: GLsizei);
        fn glFramebufferRenderbuffer(target: GLenum, attachment: GLenum, rbtarget: GLenum, rb: GLuint);
        fn glCheckFramebufferStatus(target: GLenum) -> GLenum;
    }
    pointers {
        fn glLightfv(light: GLenum, pname: GLenum, params: *const f32);
        fn glLightiv(light: GLenum, pname: GLenum, params: *const GLint);
        fn glLightModelfv(pname: GLenum, params: *const f32);
        fn glLightModeliv(pname: GLenum, params: *const GLint);
        fn glMaterialfv(face: GLenum, pname: GLenum, params: *const f32);
        fn glMaterialiv(face: GLenum, pname: GLenum, params: *const GLint);
        fn glLoadMatrixf(m: *const f32);
        fn glLoadMatrixd(m: *const f64);
        fn glMultMatrixf(m: *const f32);
        fn glMultMatrixd(m: *const f64);
        fn glGetFloatv(pname: GLenum, params: *mut f32);
        fn glGetIntegerv(pname: GLenum, params: *mut GLint);
        fn glGetBooleanv(pname: GLenum, params: *mut GLboolean);
        fn glGetDoublev(pname: GLenum, params: *mut f64);
        fn glGetLightfv(light: GLenum, pname: GLenum, params: *mut f32);
        fn glGetMaterialfv(face: GLenum, pname: GLenum, params: *mut f32);
        fn glVertexPointer(size: GLint, kind: GLenum, stride: GLsizei, ptr: *const c_void);
        fn glNormalPointer(kind: GLenum, stride: GLsizei, ptr: *const c_void);
        fn glColorPointer(size: GLint, kind: GLenum, stride: GLsizei, ptr: *const c_void);
        fn glDrawElements(mode: GLenum, count: GLsizei, kind: GLenum, indices: *const c_void);
        fn glReadPixels(x: GLint, y: GLint, w: GLsizei, h: GLsizei, format: GLenum, kind: GLenum, data: *mut c_void);
        fn glGetString(name: GLenum) -> *const u8;
        fn glShaderSource(shader: GLuint, count: GLsizei, strings: *const *const c_char, lengths: *const GLint);
        fn glGetShaderiv(shader: GLuint, pname: GLenum, params: *mut GLint);
        fn glGetShaderInfoLog(shader: GLuint, max: GLsizei, len: *mut GLsizei, log: *mut c_char);
        fn glGetProgramiv(program: GLuint, pname: GLenum, params: *mut GLint);
        fn glGetProgramInfoLog(program: GLuint, max: GLsizei, len: *mut GLsizei, log: *mut c_char);
        fn glGenFramebuffers(n: GLsizei, ids: *mut GLuint);
        fn glGenRenderbuffers(n: GLsizei, ids: *mut GLuint);
        fn glDeleteFramebuffers(n: GLsizei, ids: *const GLuint);
        fn glDeleteRenderbuffers(n: GLsizei, ids: *const GLuint);
    }
}

impl GlFns {
    /// `glLightfv` with four values (position, colours).
    pub fn light4(&self, light: GLenum, pname: GLenum, v: [f32; 4]) {
        // SAFETY: `v` holds 4 floats, the most any glLightfv pname reads.
        unsafe { (self.glLightfv)(light, pname, v.as_ptr()) }
    }
    /// `glLightfv(GL_SPOT_DIRECTION)` and other pnames reading at most three values.
    pub fn light3(&self, light: GLenum, pname: GLenum, v: [f32; 3]) {
        let v = [v[0], v[1], v[2], 0.0];
        // SAFETY: `v` holds 4 floats, the most any glLightfv pname reads.
        unsafe { (self.glLightfv)(light, pname, v.as_ptr()) }
    }
    /// `glLightModelfv` with four values.
    pub fn light_model4(&self, pname: GLenum, v: [f32; 4]) {
        // SAFETY: 4 floats, the most any glLightModelfv pname reads.
        unsafe { (self.glLightModelfv)(pname, v.as_ptr()) }
    }
    /// `glMaterialfv` with four values.
    pub fn material4(&self, face: GLenum, pname: GLenum, v: [f32; 4]) {
        // SAFETY: 4 floats, the most any glMaterialfv pname reads.
        unsafe { (self.glMaterialfv)(face, pname, v.as_ptr()) }
    }
    /// `glMultMatrixd` of a column-major matrix.
    pub fn mult_matrix_d(&self, m: &[f64; 16]) {
        // SAFETY: 16 doubles.
        unsafe { (self.glMultMatrixd)(m.as_ptr()) }
    }
    /// `glMultMatrixf` of a column-major matrix.
    pub fn mult_matrix_f(&self, m: &[f32; 16]) {
        // SAFETY: 16 floats.
        unsafe { (self.glMultMatrixf)(m.as_ptr()) }
    }
    /// `glLoadMatrixd` of a column-major matrix.
    pub fn load_matrix_d(&self, m: &[f64; 16]) {
        // SAFETY: 16 doubles.
        unsafe { (self.glLoadMatrixd)(m.as_ptr()) }
    }
    /// `glGetDoublev` of a 16-value matrix query (column-major); other pnames write into
    /// the same 16 doubles (at most 16 for every pname this backend asks for).
    pub fn get_matrix(&self, pname: GLenum) -> [f64; 16] {
        let mut m = [0.0; 64];
        // SAFETY: 64 doubles, more than any matrix or state pname writes.
        unsafe { (self.glGetDoublev)(pname, m.as_mut_ptr()) };
        let mut out = [0.0; 16];
        out.copy_from_slice(&m[..16]);
        out
    }
    /// `glGetString` as a Rust string (empty when GL returns NULL).
    pub fn get_string(&self, name: GLenum) -> String {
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
    pub fn normal(&self, n: [f32; 3]) {
        self.glNormal3f(n[0], n[1], n[2]);
    }
    /// `glVertex3fv`.
    pub fn vertex(&self, p: [f32; 3]) {
        self.glVertex3f(p[0], p[1], p[2]);
    }
    /// `glColor4fv`.
    pub fn color(&self, c: [f32; 4]) {
        self.glColor4f(c[0], c[1], c[2], c[3]);
    }
    /// The pending `glGetError` code, if any, as an error naming `what`.
    pub fn check(&self, what: &str) -> Result<(), Error> {
        match self.glGetError() {
            0 => Ok(()),
            code => Err(Error::Gl {
                code,
                what: what.to_string(),
            }),
        }
    }
}
