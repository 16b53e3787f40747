//! Loading Mesa at run time: OSMesa where it exists, EGL's surfaceless platform where it
//! does not (Mesa 25.1 removed OSMesa), and GLU.
//!
//! 1. `libOSMesa.so.8` is opened with `RTLD_NOW | RTLD_GLOBAL`, once per process, and
//!    never closed (unloading LLVM-backed drivers is asking for trouble). Being global,
//!    its `gl*` symbols come first in the lookup of every library opened afterwards.
//!    Every GL entry point comes from `OSMesaGetProcAddress`.
//! 2. `libEGL.so.1` (glvnd, with Mesa's `libEGL_mesa.so.0` as its vendor) is opened the
//!    same way; one display of the `EGL_PLATFORM_SURFACELESS_MESA` platform is
//!    initialised per process and never terminated. Every GL entry point comes from
//!    `eglGetProcAddress` (glvnd's dispatch stubs, which reach the current context).
//! 3. `libGLU.so.1` is opened after the first of the two. It links glvnd's
//!    `libOpenGL.so.0`; its undefined `gl*` symbols bind to OSMesa's when OSMesa was
//!    loaded first (global scope before the library's own dependencies), else to glvnd's
//!    dispatch, which reaches EGL contexts. Each context probes which of these reaches it
//!    ([`crate::GluPath`]).

use std::ffi::{CStr, c_char, c_void};
use std::sync::OnceLock;

use libloading::os::unix::{Library, RTLD_GLOBAL, RTLD_NOW};

use crate::Error;
use crate::ffi::{GLboolean, GLenum, GLint, GLsizei, GlFns};

/// An `OSMesaContext`.
pub(crate) type OsMesaContext = *mut c_void;

/// OSMesa's entry points and GL through it.
pub(crate) struct OsMesaLib {
    pub(crate) create_context_ext:
        unsafe extern "C" fn(GLenum, GLint, GLint, GLint, OsMesaContext) -> OsMesaContext,
    pub(crate) make_current:
        unsafe extern "C" fn(OsMesaContext, *mut c_void, GLenum, GLsizei, GLsizei) -> GLboolean,
    pub(crate) destroy_context: unsafe extern "C" fn(OsMesaContext),
    pub(crate) pixel_store: unsafe extern "C" fn(GLint, GLint),
    pub(crate) gl: GlFns,
    _lib: Library,
}

// SAFETY: the struct holds function pointers into a library that is never unloaded, and
// the library handle itself; OSMesa's functions may be called from any thread (each
// thread has its own current context).
unsafe impl Send for OsMesaLib {}
// SAFETY: as above; nothing in the struct is mutated after loading.
unsafe impl Sync for OsMesaLib {}

/// `EGLDisplay`, `EGLConfig`, `EGLContext`, `EGLSurface`.
pub(crate) type EglHandle = *mut c_void;
/// `EGLint`.
pub(crate) type EglInt = i32;
/// `EGLBoolean`.
pub(crate) type EglBoolean = u32;

/// EGL's enumerants (values from `EGL/egl.h` and `eglext.h`).
pub(crate) mod egl {
    use super::EglInt;
    pub(crate) const NONE: EglInt = 0x3038;
    pub(crate) const EXTENSIONS: EglInt = 0x3055;
    pub(crate) const RENDERABLE_TYPE: EglInt = 0x3040;
    pub(crate) const OPENGL_BIT: EglInt = 0x0008;
    pub(crate) const SURFACE_TYPE: EglInt = 0x3033;
    pub(crate) const PBUFFER_BIT: EglInt = 0x0001;
    pub(crate) const OPENGL_API: u32 = 0x30A2;
    pub(crate) const PLATFORM_SURFACELESS_MESA: u32 = 0x31DD;
    pub(crate) const CONTEXT_OPENGL_PROFILE_MASK: EglInt = 0x30FD;
    pub(crate) const CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT: EglInt = 0x0002;
    pub(crate) const ALPHA_SIZE: EglInt = 0x3021;
    pub(crate) const BLUE_SIZE: EglInt = 0x3022;
    pub(crate) const GREEN_SIZE: EglInt = 0x3023;
    pub(crate) const RED_SIZE: EglInt = 0x3024;
    pub(crate) const DEPTH_SIZE: EglInt = 0x3025;
    pub(crate) const STENCIL_SIZE: EglInt = 0x3026;
    pub(crate) const HEIGHT: EglInt = 0x3056;
    pub(crate) const WIDTH: EglInt = 0x3057;
}

/// EGL's entry points, the process's surfaceless display and its config, and GL through it.
pub(crate) struct EglLib {
    pub(crate) display: EglHandle,
    /// A config with exactly RGBA8, 24-bit depth and 8-bit stencil, for pbuffers.
    pub(crate) config: EglHandle,
    pub(crate) create_pbuffer_surface:
        unsafe extern "C" fn(EglHandle, EglHandle, *const EglInt) -> EglHandle,
    pub(crate) destroy_surface: unsafe extern "C" fn(EglHandle, EglHandle) -> EglBoolean,
    pub(crate) create_context:
        unsafe extern "C" fn(EglHandle, EglHandle, EglHandle, *const EglInt) -> EglHandle,
    pub(crate) destroy_context: unsafe extern "C" fn(EglHandle, EglHandle) -> EglBoolean,
    pub(crate) make_current:
        unsafe extern "C" fn(EglHandle, EglHandle, EglHandle, EglHandle) -> EglBoolean,
    pub(crate) bind_api: unsafe extern "C" fn(u32) -> EglBoolean,
    pub(crate) get_error: unsafe extern "C" fn() -> EglInt,
    pub(crate) gl: GlFns,
    _lib: Library,
}

// SAFETY: function pointers into a library that is never unloaded and a display handle
// that EGL allows every thread to use (EGL is thread-safe; current contexts are per thread).
unsafe impl Send for EglLib {}
// SAFETY: as above; nothing in the struct is mutated after loading.
unsafe impl Sync for EglLib {}

/// GLU's two matrix functions.
pub(crate) struct GluLib {
    pub(crate) look_at: unsafe extern "C" fn(f64, f64, f64, f64, f64, f64, f64, f64, f64),
    pub(crate) perspective: unsafe extern "C" fn(f64, f64, f64, f64),
    _lib: Library,
}

// SAFETY: function pointers into a library that is never unloaded.
unsafe impl Send for GluLib {}
// SAFETY: as above.
unsafe impl Sync for GluLib {}

/// What to install when OSMesa is missing.
pub(crate) const OSMESA_MISSING: &str =
    "Mesa's OSMesa is not installed: apt-get install libosmesa6";
/// What to install when EGL is missing.
pub(crate) const EGL_MISSING: &str =
    "Mesa's EGL is not installed: apt-get install libegl1 libegl-mesa0";

fn load_osmesa() -> Result<OsMesaLib, Error> {
    let missing = |detail: String| Error::NotInstalled {
        library: "libOSMesa.so.8",
        detail: format!("{OSMESA_MISSING} ({detail})"),
    };
    // SAFETY: loading a system library runs its initialisers; OSMesa's are sound.
    let lib = unsafe { Library::open(Some("libOSMesa.so.8"), RTLD_NOW | RTLD_GLOBAL) }
        .map_err(|e| missing(e.to_string()))?;
    // SAFETY: each symbol is the OSMesa function of that name with the declared C
    // signature (GL/osmesa.h).
    unsafe {
        let create_context_ext = *lib
            .get(b"OSMesaCreateContextExt\0")
            .map_err(|e| missing(e.to_string()))?;
        let make_current = *lib
            .get(b"OSMesaMakeCurrent\0")
            .map_err(|e| missing(e.to_string()))?;
        let destroy_context = *lib
            .get(b"OSMesaDestroyContext\0")
            .map_err(|e| missing(e.to_string()))?;
        let pixel_store = *lib
            .get(b"OSMesaPixelStore\0")
            .map_err(|e| missing(e.to_string()))?;
        let get_proc: unsafe extern "C" fn(*const c_char) -> *const c_void = *lib
            .get(b"OSMesaGetProcAddress\0")
            .map_err(|e| missing(e.to_string()))?;
        let gl = GlFns::load("libOSMesa.so.8", &|name: &CStr| get_proc(name.as_ptr()))?;
        Ok(OsMesaLib {
            create_context_ext,
            make_current,
            destroy_context,
            pixel_store,
            gl,
            _lib: lib,
        })
    }
}

fn load_egl() -> Result<EglLib, Error> {
    let missing = |detail: String| Error::NotInstalled {
        library: "libEGL.so.1",
        detail: format!("{EGL_MISSING} ({detail})"),
    };
    let failed = |what: &str, code: EglInt| {
        Error::Context(format!("{what} failed (EGL error 0x{code:04X})"))
    };
    // SAFETY: loading a system library runs its initialisers; glvnd's are sound.
    let lib = unsafe { Library::open(Some("libEGL.so.1"), RTLD_NOW | RTLD_GLOBAL) }
        .map_err(|e| missing(e.to_string()))?;
    // SAFETY: each symbol is the EGL 1.5 function of that name with the declared C
    // signature (EGL/egl.h); every pointer handed to EGL below is a live, NONE-terminated
    // attribute list or a valid out-parameter.
    unsafe {
        macro_rules! sym {
            ($name:literal) => {
                *lib.get(concat!($name, "\0").as_bytes())
                    .map_err(|e| missing(e.to_string()))?
            };
        }
        let get_proc: unsafe extern "C" fn(*const c_char) -> *const c_void =
            sym!("eglGetProcAddress");
        let query_string: unsafe extern "C" fn(EglHandle, EglInt) -> *const c_char =
            sym!("eglQueryString");
        let get_platform_display: unsafe extern "C" fn(
            u32,
            *mut c_void,
            *const isize,
        ) -> EglHandle = sym!("eglGetPlatformDisplay");
        let initialize: unsafe extern "C" fn(EglHandle, *mut EglInt, *mut EglInt) -> EglBoolean =
            sym!("eglInitialize");
        let choose_config: unsafe extern "C" fn(
            EglHandle,
            *const EglInt,
            *mut EglHandle,
            EglInt,
            *mut EglInt,
        ) -> EglBoolean = sym!("eglChooseConfig");
        let get_config_attrib: unsafe extern "C" fn(
            EglHandle,
            EglHandle,
            EglInt,
            *mut EglInt,
        ) -> EglBoolean = sym!("eglGetConfigAttrib");
        let bind_api: unsafe extern "C" fn(u32) -> EglBoolean = sym!("eglBindAPI");
        let create_pbuffer_surface = sym!("eglCreatePbufferSurface");
        let destroy_surface = sym!("eglDestroySurface");
        let get_error: unsafe extern "C" fn() -> EglInt = sym!("eglGetError");
        let create_context = sym!("eglCreateContext");
        let destroy_context = sym!("eglDestroyContext");
        let make_current = sym!("eglMakeCurrent");

        let client = query_string(std::ptr::null_mut(), egl::EXTENSIONS);
        let client = if client.is_null() {
            String::new()
        } else {
            CStr::from_ptr(client).to_string_lossy().into_owned()
        };
        if !client
            .split(' ')
            .any(|e| e == "EGL_MESA_platform_surfaceless")
        {
            return Err(missing(format!(
                "libEGL.so.1 lacks EGL_MESA_platform_surfaceless (client extensions: {client})"
            )));
        }
        let attribs = [egl::NONE as isize];
        let display = get_platform_display(
            egl::PLATFORM_SURFACELESS_MESA,
            std::ptr::null_mut(),
            attribs.as_ptr(),
        );
        if display.is_null() {
            return Err(failed(
                "eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA)",
                get_error(),
            ));
        }
        let (mut major, mut minor) = (0, 0);
        if initialize(display, &mut major, &mut minor) == 0 {
            return Err(failed("eglInitialize", get_error()));
        }
        let config_attribs = [
            egl::RENDERABLE_TYPE,
            egl::OPENGL_BIT,
            egl::SURFACE_TYPE,
            egl::PBUFFER_BIT,
            egl::RED_SIZE,
            8,
            egl::GREEN_SIZE,
            8,
            egl::BLUE_SIZE,
            8,
            egl::ALPHA_SIZE,
            8,
            egl::DEPTH_SIZE,
            24,
            egl::STENCIL_SIZE,
            8,
            egl::NONE,
        ];
        let mut configs = [std::ptr::null_mut(); 256];
        let mut n = 0;
        if choose_config(
            display,
            config_attribs.as_ptr(),
            configs.as_mut_ptr(),
            256,
            &mut n,
        ) == 0
        {
            return Err(failed("eglChooseConfig", get_error()));
        }
        // The sizes are minimums: take the config that has exactly OSMesa's buffers.
        let exact = [
            (egl::RED_SIZE, 8),
            (egl::GREEN_SIZE, 8),
            (egl::BLUE_SIZE, 8),
            (egl::ALPHA_SIZE, 8),
            (egl::DEPTH_SIZE, 24),
            (egl::STENCIL_SIZE, 8),
        ];
        let config = configs[..n.clamp(0, 256) as usize]
            .iter()
            .copied()
            .find(|&c| {
                exact.iter().all(|&(attr, want)| {
                    let mut v = 0;
                    get_config_attrib(display, c, attr, &mut v) != 0 && v == want
                })
            })
            .ok_or_else(|| {
                Error::Context(
                    "EGL has no pbuffer config with RGBA8, 24-bit depth and 8-bit stencil".into(),
                )
            })?;
        let gl = GlFns::load("libEGL.so.1", &|name: &CStr| get_proc(name.as_ptr()))?;
        Ok(EglLib {
            display,
            config,
            create_pbuffer_surface,
            destroy_surface,
            create_context,
            destroy_context,
            make_current,
            bind_api,
            get_error,
            gl,
            _lib: lib,
        })
    }
}

fn load_glu() -> Option<GluLib> {
    // SAFETY: loading a system library runs its initialisers; GLU's are sound. The two
    // symbols are GLU's functions with the declared C signatures (GL/glu.h).
    unsafe {
        let lib = Library::open(Some("libGLU.so.1"), RTLD_NOW | RTLD_GLOBAL).ok()?;
        Some(GluLib {
            look_at: *lib.get(b"gluLookAt\0").ok()?,
            perspective: *lib.get(b"gluPerspective\0").ok()?,
            _lib: lib,
        })
    }
}

static OSMESA_LIB: OnceLock<Result<OsMesaLib, Error>> = OnceLock::new();
static EGL_LIB: OnceLock<Result<EglLib, Error>> = OnceLock::new();

/// OSMesa, loaded once per process (then GLU, if it was not loaded yet).
pub(crate) fn osmesa() -> Result<&'static OsMesaLib, Error> {
    let lib = OSMESA_LIB
        .get_or_init(load_osmesa)
        .as_ref()
        .map_err(Clone::clone)?;
    glu();
    Ok(lib)
}

/// EGL with its surfaceless display, loaded once per process (then GLU).
pub(crate) fn egl() -> Result<&'static EglLib, Error> {
    let lib = EGL_LIB
        .get_or_init(load_egl)
        .as_ref()
        .map_err(Clone::clone)?;
    glu();
    Ok(lib)
}

/// OSMesa if it has been loaded in this process (without loading it).
pub(crate) fn osmesa_if_loaded() -> Option<&'static OsMesaLib> {
    OSMESA_LIB.get()?.as_ref().ok()
}

/// EGL if it has been loaded in this process (without loading it).
pub(crate) fn egl_if_loaded() -> Option<&'static EglLib> {
    EGL_LIB.get()?.as_ref().ok()
}

/// GLU, loaded once per process, after the first GL library.
pub(crate) fn glu() -> Option<&'static GluLib> {
    static LIB: OnceLock<Option<GluLib>> = OnceLock::new();
    LIB.get_or_init(load_glu).as_ref()
}
