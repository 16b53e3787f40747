//! [`MesaGl`]: [`illume_gl::Gl`] forwarded to Mesa, with slices checked, client arrays
//! owned, and errors merged in GL's first-error-wins order.

use std::collections::HashMap;
use std::ffi::c_void;

use illume_gl::*;

use crate::Error;
use crate::context::{Backend, ColorFormat, MesaContext};
use crate::ffi::{GLuint, GlFns};
use crate::phong::{PhongLight, PhongSetup, sources};

/// A client array as `gl*Pointer` set it, copied.
#[derive(Default)]
struct ClientArray {
    /// The caller's values, copied; Mesa holds a pointer into this until the next
    /// `gl*Pointer` of the same array (the `Vec` is only replaced then).
    data: Vec<f32>,
    /// How many whole elements Mesa can read from `data`.
    elements: usize,
    /// Whether the array is enabled (`glEnableClientState`).
    enabled: bool,
}

/// Mesa's OpenGL (llvmpipe) behind [`illume_gl::Gl`]: each call goes to Mesa's entry
/// point of the same name.
///
/// What the backend adds to plain forwarding, so that no call sequence can make Mesa read
/// or write outside Rust's memory, and errors follow GL's model:
///
/// - **Slices.** A slice shorter than the parameter needs records `INVALID_VALUE`
///   without calling Mesa, unless the call fails anyway (a bad enum, or a call not
///   allowed between `begin` and `end`): then Mesa gets a zero-padded copy and records
///   its own error.
/// - **Errors.** [`Gl::record_error`] merges with Mesa's error flag: the first error,
///   whoever detected it, is what [`Gl::get_error`] returns. Between `begin` and `end`,
///   where `glGetError` is itself an error, the backend makes Mesa record the error
///   through a call Mesa rejects with that code without changing state.
/// - **Client arrays.** [`Gl::vertex_pointer`], [`Gl::normal_pointer`] and
///   [`Gl::color_pointer`] copy the slice (type `FLOAT`, a stride that is a multiple of
///   4); [`Gl::draw_arrays`] and [`Gl::draw_elements`] skip every primitive with an
///   element past an enabled array's end and draw the rest. Other client arrays (texture
///   coordinates, ...) cannot be enabled (`INVALID_ENUM`), nor the pack parameters that
///   move `glReadPixels`' output (`PACK_ROW_LENGTH`, `PACK_SKIP_*`, `PACK_IMAGE_HEIGHT`).
/// - **`read_pixels`** takes RGB or RGBA with UNSIGNED_BYTE (else `INVALID_ENUM`) and
///   checks the slice against width, height, format and `PACK_ALIGNMENT`.
/// - **[`ILLUME_PHONG`]** as the shade model draws lit primitives with a GLSL program
///   ([`crate::phong`]) made for the enabled lights and light model at each draw (cached).
///   Mesa's own shade model is `SMOOTH` meanwhile; `get_integerv(SHADE_MODEL)` answers
///   `ILLUME_PHONG`.
/// - **GLU**: [`Gl::glu_look_at`] and [`Gl::glu_perspective`] call the real `libGLU`
///   when its `gl*` calls reach this context ([`crate::GluPath::Real`]), else GLU's
///   formulas ([`crate::glu_look_at_rotation`], [`illume_gl::glu::perspective_matrix`]).
///
/// Not `Send`: a GL context is current on one thread. Several `MesaGl`s may be used in
/// turn on one thread; each call makes its context current first.
pub struct MesaGl {
    ctx: MesaContext,
    f: &'static GlFns,
    /// The first error since the last `get_error`, when it has been taken out of Mesa's
    /// flag or was detected here (`NO_ERROR`: look at Mesa's flag).
    pending: u32,
    /// Between a `glBegin` Mesa accepted and its `glEnd`.
    in_begin: bool,
    /// Vertex, normal and colour arrays.
    arrays: [ClientArray; 3],
    /// `PACK_ALIGNMENT` as Mesa holds it.
    pack_alignment: usize,
    /// Whether the shade model is [`ILLUME_PHONG`].
    phong: bool,
    /// The phong program in use for the current draw, if any.
    phong_active: bool,
    /// Linked phong programs by set-up.
    programs: HashMap<PhongSetup, GLuint>,
}

const VERTEX: usize = 0;
const NORMAL: usize = 1;
const COLOR: usize = 2;

/// The client arrays other than vertex, normal and colour, which Mesa would read from
/// memory this backend does not own (index, texture coordinate, edge flag, fog
/// coordinate, secondary colour).
const FOREIGN_ARRAYS: [u32; 5] = [0x8077, 0x8078, 0x8079, 0x8457, 0x845E];

/// `glPixelStorei` parameters that move where `glReadPixels` writes.
const PACK_LAYOUT: [u32; 5] = [0x0D02, 0x0D03, 0x0D04, 0x806C, 0x806D];

/// How many values a `glGet*v` query of `pname` writes, for the pnames of illume-gl's
/// set (`None`: another pname, which Mesa may know).
fn get_count(pname: u32) -> Option<usize> {
    Some(match pname {
        MODELVIEW_MATRIX | PROJECTION_MATRIX | 0x0BA8 /* TEXTURE_MATRIX */ => 16,
        VIEWPORT | SCISSOR_BOX | COLOR_CLEAR_VALUE | COLOR_WRITEMASK | CURRENT_COLOR
        | LIGHT_MODEL_AMBIENT => 4,
        CURRENT_NORMAL => 3,
        MAX_VIEWPORT_DIMS | 0x0B70 /* DEPTH_RANGE */ => 2,
        CULL_FACE | LIGHTING | COLOR_MATERIAL | DEPTH_TEST | STENCIL_TEST | NORMALIZE
        | DITHER | BLEND | SCISSOR_TEST | RESCALE_NORMAL | VERTEX_ARRAY | NORMAL_ARRAY
        | COLOR_ARRAY | MATRIX_MODE | MODELVIEW_STACK_DEPTH | PROJECTION_STACK_DEPTH
        | MAX_MODELVIEW_STACK_DEPTH | MAX_PROJECTION_STACK_DEPTH | LIGHT_MODEL_LOCAL_VIEWER
        | LIGHT_MODEL_TWO_SIDE | LIGHT_MODEL_COLOR_CONTROL | SHADE_MODEL
        | COLOR_MATERIAL_FACE | COLOR_MATERIAL_PARAMETER | CULL_FACE_MODE | FRONT_FACE
        | DEPTH_WRITEMASK | DEPTH_CLEAR_VALUE | DEPTH_FUNC | STENCIL_CLEAR_VALUE
        | STENCIL_FUNC | STENCIL_VALUE_MASK | STENCIL_FAIL | STENCIL_PASS_DEPTH_FAIL
        | STENCIL_PASS_DEPTH_PASS | STENCIL_REF | STENCIL_WRITEMASK | BLEND_DST | BLEND_SRC
        | MAX_LIGHTS | RED_BITS | GREEN_BITS | BLUE_BITS | ALPHA_BITS | DEPTH_BITS
        | STENCIL_BITS | PACK_ALIGNMENT | UNPACK_ALIGNMENT => 1,
        p if (LIGHT0..LIGHT0 + 8).contains(&p) => 1,
        _ => return None,
    })
}

fn is_light(light: u32) -> bool {
    (LIGHT0..LIGHT0 + 8).contains(&light)
}

fn is_face(face: u32) -> bool {
    matches!(face, FRONT | BACK | FRONT_AND_BACK)
}

/// `data`, or a zero-padded copy of it, as `N` values: what Mesa may read.
fn padded<T: Copy + Default, const N: usize>(data: &[T]) -> [T; N] {
    let mut out = [T::default(); N];
    let n = data.len().min(N);
    out[..n].copy_from_slice(&data[..n]);
    out
}

impl MesaGl {
    /// A `width x height` context (RGBA8, 24-bit depth, 8-bit stencil) of the backend
    /// `ILLUME_MESA` names, or OSMesa if it loads and EGL's surfaceless platform if it
    /// does not; GL's default state.
    ///
    /// # Errors
    /// [`Error::NotInstalled`] naming what to install ("Mesa's OSMesa is not installed:
    /// apt-get install libosmesa6", and EGL's packages when both are missing), and
    /// [`MesaContext::new`]'s other errors.
    pub fn new(width: u32, height: u32) -> Result<MesaGl, Error> {
        Ok(MesaGl::from_context(MesaContext::new(
            width,
            height,
            ColorFormat::Rgba8,
        )?))
    }

    /// [`MesaGl::new`] through `backend`.
    ///
    /// # Errors
    /// As [`MesaGl::new`].
    pub fn with_backend(width: u32, height: u32, backend: Backend) -> Result<MesaGl, Error> {
        Ok(MesaGl::from_context(MesaContext::with_backend(
            width,
            height,
            ColorFormat::Rgba8,
            backend,
        )?))
    }

    /// The trait over an existing context (in GL's default state: the backend's own
    /// bookkeeping of client arrays and pack alignment starts from the defaults).
    #[must_use]
    pub fn from_context(ctx: MesaContext) -> MesaGl {
        let f = ctx.fns();
        MesaGl {
            ctx,
            f,
            pending: NO_ERROR,
            in_begin: false,
            arrays: Default::default(),
            pack_alignment: 4,
            phong: false,
            phong_active: false,
            programs: HashMap::new(),
        }
    }

    /// The context underneath (for what the trait does not offer).
    #[must_use]
    pub fn context(&self) -> &MesaContext {
        &self.ctx
    }

    /// Which interface the context goes through.
    #[must_use]
    pub fn backend(&self) -> Backend {
        self.ctx.backend()
    }

    /// The GL functions, with this context made current.
    #[inline]
    fn f(&self) -> &'static GlFns {
        self.ctx.make_current();
        self.f
    }

    /// Moves Mesa's error flag into `pending` (outside `begin`/`end` only, where
    /// `glGetError` is allowed), keeping the first.
    fn sync(&mut self) {
        let e = self.f().glGetError();
        if self.pending == NO_ERROR {
            self.pending = e;
        }
    }

    /// Records `INVALID_OPERATION` for a call not allowed between `begin` and `end` that
    /// the backend does not forward; `true` when inside.
    fn refuse_in_begin(&mut self) -> bool {
        if self.in_begin {
            self.record_error(INVALID_OPERATION);
        }
        self.in_begin
    }

    /// The phong program for the current state, made current for the next draw when the
    /// shade model is [`ILLUME_PHONG`] and lighting is on.
    fn phong_begin(&mut self) {
        if !self.phong || self.in_begin {
            return;
        }
        let f = self.f();
        if f.glIsEnabled(LIGHTING) == 0 {
            return;
        }
        let mut lights = Vec::new();
        for id in 0..8u8 {
            let light = LIGHT0 + u32::from(id);
            if f.glIsEnabled(light) == 0 {
                continue;
            }
            let mut p = [0.0f32; 4];
            let mut cutoff = [0.0f32; 4];
            // SAFETY: POSITION writes 4 floats, SPOT_CUTOFF 1.
            unsafe {
                (f.glGetLightfv)(light, POSITION, p.as_mut_ptr());
                (f.glGetLightfv)(light, SPOT_CUTOFF, cutoff.as_mut_ptr());
            }
            lights.push(PhongLight {
                id,
                positional: p[3] != 0.0,
                spot: cutoff[0] != 180.0,
            });
        }
        let geti = |pname| {
            let mut v = [0i32; 16];
            // SAFETY: these pnames write one integer.
            unsafe { (f.glGetIntegerv)(pname, v.as_mut_ptr()) };
            v[0]
        };
        let color_material = (f.glIsEnabled(COLOR_MATERIAL) != 0).then(|| {
            (
                geti(COLOR_MATERIAL_FACE) as u32,
                geti(COLOR_MATERIAL_PARAMETER) as u32,
            )
        });
        let setup = PhongSetup {
            lights,
            local_viewer: geti(LIGHT_MODEL_LOCAL_VIEWER) != 0,
            two_side: geti(LIGHT_MODEL_TWO_SIDE) != 0,
            separate_specular: geti(LIGHT_MODEL_COLOR_CONTROL) as u32 == SEPARATE_SPECULAR_COLOR,
            normalize: f.glIsEnabled(NORMALIZE) != 0,
            color_material,
        };
        let program = match self.programs.get(&setup) {
            Some(&p) => p,
            None => {
                let (vs, fs) = sources(&setup);
                // The sources are generated for GLSL 1.20, which llvmpipe compiles; a
                // failure here is a bug in the generator, drawn as fixed function.
                let Ok(p) = self.ctx.program(&vs, &fs) else {
                    return;
                };
                self.programs.insert(setup, p);
                p
            }
        };
        f.glUseProgram(program);
        self.phong_active = true;
    }

    /// Back to fixed function after a phong draw.
    fn phong_end(&mut self) {
        if self.phong_active && !self.in_begin {
            self.f().glUseProgram(0);
            self.phong_active = false;
        }
    }

    /// Sets client array `which` from `pointer` after GL's checks (in Mesa's order).
    fn set_pointer(&mut self, which: usize, size: i32, type_: u32, stride: i32, pointer: &[f32]) {
        if self.refuse_in_begin() {
            return;
        }
        let sizes: &[i32] = match which {
            VERTEX => &[2, 3, 4],
            NORMAL => &[3],
            _ => &[3, 4],
        };
        if stride < 0 {
            return self.record_error(INVALID_VALUE);
        }
        if type_ != FLOAT {
            // Mesa accepts other types, but the data is `f32`.
            return self.record_error(INVALID_ENUM);
        }
        if !sizes.contains(&size) || stride % 4 != 0 {
            return self.record_error(INVALID_VALUE);
        }
        let size = size as usize;
        let step = if stride == 0 {
            size
        } else {
            stride as usize / 4
        };
        let array = &mut self.arrays[which];
        array.data = pointer.to_vec();
        array.elements = arrays::element_count(pointer.len(), size, step);
        let ptr = array.data.as_ptr().cast::<c_void>();
        let f = self.f();
        // SAFETY: `ptr` points into `self.arrays[which].data`, which stays alive and
        // unchanged until the next call of this function for the same array (which
        // passes Mesa the new pointer) or until `self` drops (after the context). Draws
        // read only elements below `elements` (checked by `draw`).
        unsafe {
            match which {
                VERTEX => (f.glVertexPointer)(size as i32, FLOAT, stride, ptr),
                NORMAL => (f.glNormalPointer)(FLOAT, stride, ptr),
                _ => (f.glColorPointer)(size as i32, FLOAT, stride, ptr),
            }
        }
    }

    /// How many elements every enabled array holds (`usize::MAX` when none is enabled).
    fn readable(&self) -> usize {
        self.arrays
            .iter()
            .filter(|a| a.enabled)
            .map(|a| a.elements)
            .min()
            .unwrap_or(usize::MAX)
    }

    /// Tracks `glEnableClientState`/`glDisableClientState` of `array`.
    fn track_client_state(&mut self, array: u32, on: bool) {
        let which = match array {
            VERTEX_ARRAY => VERTEX,
            NORMAL_ARRAY => NORMAL,
            COLOR_ARRAY => COLOR,
            _ => return,
        };
        self.arrays[which].enabled = on;
    }

    /// Draws `indices` (all below [`Self::readable`]) as `mode`, through the phong
    /// program when it applies.
    fn draw_indices(&mut self, mode: u32, indices: &[u32]) {
        if indices.is_empty() {
            return;
        }
        let Ok(count) = i32::try_from(indices.len()) else {
            return;
        };
        self.phong_begin();
        let f = self.f();
        // SAFETY: `indices` holds `count` u32s, each below every enabled array's
        // element count, so Mesa reads only the arrays' copies.
        unsafe { (f.glDrawElements)(mode, count, UNSIGNED_INT, indices.as_ptr().cast()) };
        self.phong_end();
    }

    /// Draws the primitives of `mode` over `indices` whose elements are all below
    /// `n`, skipping the others (GL's vertex order within each kept primitive).
    fn draw_filtered(&mut self, mode: u32, indices: &[u32], n: usize) {
        for (mode, indices) in arrays::primitives_within(mode, indices, n) {
            self.draw_indices(mode, &indices);
        }
    }

    /// Makes Mesa itself record `error` between `begin` and `end` (where `glGetError` is
    /// not allowed), through a call it rejects with that code and no state change;
    /// `false` for codes no such call gives.
    fn provoke(&self, error: u32) -> bool {
        let f = self.f();
        match error {
            // Not allowed between glBegin and glEnd.
            INVALID_OPERATION => f.glLoadIdentity(),
            // Allowed, and checked: a shininess below 0.
            INVALID_VALUE => f.glMaterialf(FRONT, SHININESS, -1.0),
            // Allowed, and checked: face 0.
            INVALID_ENUM => f.glMaterialf(0, SHININESS, 0.0),
            _ => return false,
        }
        true
    }

    /// A `glGet*v`-style query through a scratch copy of `params` (so that Mesa writes
    /// in bounds whatever it writes, and elements it does not write keep their values);
    /// `count` is how many values the pname needs (`None`: unknown here, Mesa decides).
    fn get_through<T: Copy + Default>(
        &mut self,
        params: &mut [T],
        count: Option<usize>,
        call: impl FnOnce(&GlFns, *mut T),
    ) {
        if !self.in_begin && count.is_some_and(|n| params.len() < n) {
            return self.record_error(INVALID_VALUE);
        }
        // More than any glGet pname writes (the longest, the compressed texture
        // formats, are some dozens).
        let mut scratch = vec![T::default(); params.len().max(1024)];
        scratch[..params.len()].copy_from_slice(params);
        let f = self.f();
        call(f, scratch.as_mut_ptr());
        let n = params.len();
        params.copy_from_slice(&scratch[..n]);
    }
}

impl Gl for MesaGl {
    fn enable(&mut self, cap: u32) {
        if FOREIGN_ARRAYS.contains(&cap) {
            if !self.refuse_in_begin() {
                self.record_error(INVALID_ENUM);
            }
            return;
        }
        self.f().glEnable(cap);
        if !self.in_begin {
            self.track_client_state(cap, true);
        }
    }
    fn disable(&mut self, cap: u32) {
        self.f().glDisable(cap);
        if !self.in_begin {
            self.track_client_state(cap, false);
        }
    }
    fn is_enabled(&mut self, cap: u32) -> bool {
        self.f().glIsEnabled(cap) != 0
    }

    fn lightf(&mut self, light: u32, pname: u32, param: f32) {
        self.f().glLightf(light, pname, param);
    }
    fn lightfv(&mut self, light: u32, pname: u32, params: &[f32]) {
        let n = arrays::light_param_count(pname);
        if !self.in_begin && is_light(light) && params.len() < n {
            return self.record_error(INVALID_VALUE);
        }
        let p: [f32; 4] = padded(params);
        let f = self.f();
        // SAFETY: `p` holds 4 floats, the most any glLightfv pname reads.
        unsafe { (f.glLightfv)(light, pname, p.as_ptr()) };
    }
    fn lighti(&mut self, light: u32, pname: u32, param: i32) {
        self.f().glLighti(light, pname, param);
    }
    fn lightiv(&mut self, light: u32, pname: u32, params: &[i32]) {
        let n = arrays::light_param_count(pname);
        if !self.in_begin && is_light(light) && params.len() < n {
            return self.record_error(INVALID_VALUE);
        }
        let p: [i32; 4] = padded(params);
        let f = self.f();
        // SAFETY: `p` holds 4 integers, the most any glLightiv pname reads.
        unsafe { (f.glLightiv)(light, pname, p.as_ptr()) };
    }

    fn light_modelf(&mut self, pname: u32, param: f32) {
        self.f().glLightModelf(pname, param);
    }
    fn light_modelfv(&mut self, pname: u32, params: &[f32]) {
        if !self.in_begin && params.len() < arrays::light_model_param_count(pname) {
            return self.record_error(INVALID_VALUE);
        }
        let p: [f32; 4] = padded(params);
        let f = self.f();
        // SAFETY: 4 floats, the most any glLightModelfv pname reads.
        unsafe { (f.glLightModelfv)(pname, p.as_ptr()) };
    }
    fn light_modeli(&mut self, pname: u32, param: i32) {
        self.f().glLightModeli(pname, param);
    }
    fn light_modeliv(&mut self, pname: u32, params: &[i32]) {
        if !self.in_begin && params.len() < arrays::light_model_param_count(pname) {
            return self.record_error(INVALID_VALUE);
        }
        let p: [i32; 4] = padded(params);
        let f = self.f();
        // SAFETY: 4 integers, the most any glLightModeliv pname reads.
        unsafe { (f.glLightModeliv)(pname, p.as_ptr()) };
    }

    fn materialf(&mut self, face: u32, pname: u32, param: f32) {
        self.f().glMaterialf(face, pname, param);
    }
    fn materialfv(&mut self, face: u32, pname: u32, params: &[f32]) {
        // Allowed between begin and end: a short slice is INVALID_VALUE there too.
        if is_face(face) && params.len() < arrays::material_param_count(pname) {
            return self.record_error(INVALID_VALUE);
        }
        let p: [f32; 4] = padded(params);
        let f = self.f();
        // SAFETY: 4 floats, the most any glMaterialfv pname reads.
        unsafe { (f.glMaterialfv)(face, pname, p.as_ptr()) };
    }
    fn materiali(&mut self, face: u32, pname: u32, param: i32) {
        self.f().glMateriali(face, pname, param);
    }
    fn materialiv(&mut self, face: u32, pname: u32, params: &[i32]) {
        if is_face(face) && params.len() < arrays::material_param_count(pname) {
            return self.record_error(INVALID_VALUE);
        }
        let p: [i32; 4] = padded(params);
        let f = self.f();
        // SAFETY: 4 integers, the most any glMaterialiv pname reads.
        unsafe { (f.glMaterialiv)(face, pname, p.as_ptr()) };
    }
    fn color_material(&mut self, face: u32, mode: u32) {
        self.f().glColorMaterial(face, mode);
    }
    fn shade_model(&mut self, mode: u32) {
        let f = self.f();
        if mode == ILLUME_PHONG && !self.in_begin {
            // Mesa interpolates the varyings of the phong program smoothly.
            f.glShadeModel(SMOOTH);
            self.phong = true;
            return;
        }
        f.glShadeModel(mode);
        if !self.in_begin && matches!(mode, FLAT | SMOOTH) {
            self.phong = false;
        }
    }
    fn front_face(&mut self, mode: u32) {
        self.f().glFrontFace(mode);
    }
    fn cull_face(&mut self, mode: u32) {
        self.f().glCullFace(mode);
    }
    fn depth_func(&mut self, func: u32) {
        self.f().glDepthFunc(func);
    }
    fn depth_mask(&mut self, flag: bool) {
        self.f().glDepthMask(u8::from(flag));
    }
    fn color_mask(&mut self, red: bool, green: bool, blue: bool, alpha: bool) {
        self.f().glColorMask(
            u8::from(red),
            u8::from(green),
            u8::from(blue),
            u8::from(alpha),
        );
    }
    fn stencil_func(&mut self, func: u32, reference: i32, mask: u32) {
        self.f().glStencilFunc(func, reference, mask);
    }
    fn stencil_op(&mut self, sfail: u32, dpfail: u32, dppass: u32) {
        self.f().glStencilOp(sfail, dpfail, dppass);
    }
    fn stencil_mask(&mut self, mask: u32) {
        self.f().glStencilMask(mask);
    }
    fn blend_func(&mut self, sfactor: u32, dfactor: u32) {
        self.f().glBlendFunc(sfactor, dfactor);
    }
    fn scissor(&mut self, x: i32, y: i32, width: i32, height: i32) {
        self.f().glScissor(x, y, width, height);
    }
    fn clear_color(&mut self, red: f32, green: f32, blue: f32, alpha: f32) {
        self.f().glClearColor(red, green, blue, alpha);
    }
    fn clear_depth(&mut self, depth: f64) {
        self.f().glClearDepth(depth);
    }
    fn clear_stencil(&mut self, s: i32) {
        self.f().glClearStencil(s);
    }
    fn clear(&mut self, mask: u32) {
        self.f().glClear(mask);
    }
    fn viewport(&mut self, x: i32, y: i32, width: i32, height: i32) {
        self.f().glViewport(x, y, width, height);
    }
    fn pixel_storei(&mut self, pname: u32, param: i32) {
        if PACK_LAYOUT.contains(&pname) {
            if !self.refuse_in_begin() {
                self.record_error(INVALID_ENUM);
            }
            return;
        }
        self.f().glPixelStorei(pname, param);
        if !self.in_begin && pname == PACK_ALIGNMENT && matches!(param, 1 | 2 | 4 | 8) {
            self.pack_alignment = param as usize;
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
        if self.refuse_in_begin() {
            return;
        }
        if width < 0 || height < 0 {
            return self.record_error(INVALID_VALUE);
        }
        let components = match (format, type_) {
            (RGBA, UNSIGNED_BYTE) => 4,
            (RGB, UNSIGNED_BYTE) => 3,
            // Mesa knows other formats and types, but the slice is RGB(A) bytes.
            _ => return self.record_error(INVALID_ENUM),
        };
        let (w, h) = (width as usize, height as usize);
        let row = w * components;
        let stride = row.div_ceil(self.pack_alignment) * self.pack_alignment;
        let needed = if w == 0 || h == 0 {
            0
        } else {
            (h - 1) * stride + row
        };
        if pixels.len() < needed {
            return self.record_error(INVALID_VALUE);
        }
        let f = self.f();
        // SAFETY: GL writes `needed` bytes at most: `height` rows of `row` bytes, each
        // starting `stride` bytes after the previous (PACK_ALIGNMENT, tracked; the other
        // pack parameters stay at their defaults, see `pixel_storei`).
        unsafe {
            (f.glReadPixels)(
                x,
                y,
                width,
                height,
                format,
                type_,
                pixels.as_mut_ptr().cast(),
            )
        };
    }
    fn finish(&mut self) {
        self.f().glFinish();
    }
    fn flush(&mut self) {
        self.f().glFlush();
    }
    fn get_error(&mut self) -> u32 {
        let f = self.f();
        if self.in_begin {
            // Itself an error there: Mesa records INVALID_OPERATION and returns 0.
            return f.glGetError();
        }
        let mesa = f.glGetError();
        if self.pending != NO_ERROR {
            std::mem::replace(&mut self.pending, NO_ERROR)
        } else {
            mesa
        }
    }

    fn get_floatv(&mut self, pname: u32, params: &mut [f32]) {
        let phong = self.phong && pname == SHADE_MODEL && !self.in_begin;
        self.get_through(params, get_count(pname), |f, p| {
            // SAFETY: `p` points to at least 1024 floats (see `get_through`).
            unsafe { (f.glGetFloatv)(pname, p) }
        });
        if phong && !params.is_empty() {
            params[0] = ILLUME_PHONG as f32;
        }
    }
    fn get_integerv(&mut self, pname: u32, params: &mut [i32]) {
        let phong = self.phong && pname == SHADE_MODEL && !self.in_begin;
        self.get_through(params, get_count(pname), |f, p| {
            // SAFETY: `p` points to at least 1024 integers (see `get_through`).
            unsafe { (f.glGetIntegerv)(pname, p) }
        });
        if phong && !params.is_empty() {
            params[0] = ILLUME_PHONG as i32;
        }
    }
    fn get_booleanv(&mut self, pname: u32, params: &mut [bool]) {
        let mut bytes: Vec<u8> = params.iter().map(|&b| u8::from(b)).collect();
        self.get_through(&mut bytes, get_count(pname), |f, p| {
            // SAFETY: `p` points to at least 1024 GLbooleans (see `get_through`).
            unsafe { (f.glGetBooleanv)(pname, p) }
        });
        for (b, &v) in params.iter_mut().zip(&bytes) {
            *b = v != 0;
        }
    }
    fn get_lightfv(&mut self, light: u32, pname: u32, params: &mut [f32]) {
        let n = (is_light(light) && arrays::light_param_count(pname) > 0)
            .then(|| arrays::light_param_count(pname));
        self.get_through(params, n, |f, p| {
            // SAFETY: `p` points to at least 1024 floats; glGetLightfv writes at most 4.
            unsafe { (f.glGetLightfv)(light, pname, p) }
        });
    }
    fn get_materialfv(&mut self, face: u32, pname: u32, params: &mut [f32]) {
        let n = (matches!(face, FRONT | BACK) && arrays::material_param_count(pname) > 0)
            .then(|| arrays::material_param_count(pname));
        self.get_through(params, n, |f, p| {
            // SAFETY: `p` points to at least 1024 floats; glGetMaterialfv writes at most 4.
            unsafe { (f.glGetMaterialfv)(face, pname, p) }
        });
    }

    fn matrix_mode(&mut self, mode: u32) {
        self.f().glMatrixMode(mode);
    }
    fn load_identity(&mut self) {
        self.f().glLoadIdentity();
    }
    fn load_matrixf(&mut self, m: &[f32]) {
        if !self.in_begin && m.len() < 16 {
            return self.record_error(INVALID_VALUE);
        }
        let p: [f32; 16] = padded(m);
        let f = self.f();
        // SAFETY: 16 floats.
        unsafe { (f.glLoadMatrixf)(p.as_ptr()) };
    }
    fn load_matrixd(&mut self, m: &[f64]) {
        if !self.in_begin && m.len() < 16 {
            return self.record_error(INVALID_VALUE);
        }
        let p: [f64; 16] = padded(m);
        let f = self.f();
        // SAFETY: 16 doubles.
        unsafe { (f.glLoadMatrixd)(p.as_ptr()) };
    }
    fn mult_matrixf(&mut self, m: &[f32]) {
        if !self.in_begin && m.len() < 16 {
            return self.record_error(INVALID_VALUE);
        }
        let p: [f32; 16] = padded(m);
        let f = self.f();
        // SAFETY: 16 floats.
        unsafe { (f.glMultMatrixf)(p.as_ptr()) };
    }
    fn mult_matrixd(&mut self, m: &[f64]) {
        if !self.in_begin && m.len() < 16 {
            return self.record_error(INVALID_VALUE);
        }
        let p: [f64; 16] = padded(m);
        let f = self.f();
        // SAFETY: 16 doubles.
        unsafe { (f.glMultMatrixd)(p.as_ptr()) };
    }
    fn push_matrix(&mut self) {
        self.f().glPushMatrix();
    }
    fn pop_matrix(&mut self) {
        self.f().glPopMatrix();
    }
    fn translatef(&mut self, x: f32, y: f32, z: f32) {
        self.f().glTranslatef(x, y, z);
    }
    fn translated(&mut self, x: f64, y: f64, z: f64) {
        self.f().glTranslated(x, y, z);
    }
    fn rotatef(&mut self, angle: f32, x: f32, y: f32, z: f32) {
        self.f().glRotatef(angle, x, y, z);
    }
    fn rotated(&mut self, angle: f64, x: f64, y: f64, z: f64) {
        self.f().glRotated(angle, x, y, z);
    }
    fn scalef(&mut self, x: f32, y: f32, z: f32) {
        self.f().glScalef(x, y, z);
    }
    fn scaled(&mut self, x: f64, y: f64, z: f64) {
        self.f().glScaled(x, y, z);
    }
    fn frustum(&mut self, left: f64, right: f64, bottom: f64, top: f64, near: f64, far: f64) {
        self.f().glFrustum(left, right, bottom, top, near, far);
    }
    fn ortho(&mut self, left: f64, right: f64, bottom: f64, top: f64, near: f64, far: f64) {
        self.f().glOrtho(left, right, bottom, top, near, far);
    }

    fn begin(&mut self, mode: u32) {
        let valid = !self.in_begin && mode <= POLYGON;
        if valid {
            self.phong_begin();
        }
        self.f().glBegin(mode);
        if valid {
            self.in_begin = true;
        }
    }
    fn end(&mut self) {
        self.f().glEnd();
        self.in_begin = false;
        self.phong_end();
    }
    fn vertex2f(&mut self, x: f32, y: f32) {
        self.f().glVertex2f(x, y);
    }
    fn vertex3f(&mut self, x: f32, y: f32, z: f32) {
        self.f().glVertex3f(x, y, z);
    }
    fn vertex4f(&mut self, x: f32, y: f32, z: f32, w: f32) {
        self.f().glVertex4f(x, y, z, w);
    }
    fn normal3f(&mut self, x: f32, y: f32, z: f32) {
        self.f().glNormal3f(x, y, z);
    }
    fn color3f(&mut self, red: f32, green: f32, blue: f32) {
        self.f().glColor3f(red, green, blue);
    }
    fn color4f(&mut self, red: f32, green: f32, blue: f32, alpha: f32) {
        self.f().glColor4f(red, green, blue, alpha);
    }
    fn color3ub(&mut self, red: u8, green: u8, blue: u8) {
        self.f().glColor3ub(red, green, blue);
    }
    fn color4ub(&mut self, red: u8, green: u8, blue: u8, alpha: u8) {
        self.f().glColor4ub(red, green, blue, alpha);
    }

    fn enable_client_state(&mut self, array: u32) {
        if !matches!(array, VERTEX_ARRAY | NORMAL_ARRAY | COLOR_ARRAY) {
            // Mesa knows more arrays, but would read memory this backend does not own.
            if !self.refuse_in_begin() {
                self.record_error(INVALID_ENUM);
            }
            return;
        }
        self.f().glEnableClientState(array);
        if !self.in_begin {
            self.track_client_state(array, true);
        }
    }
    fn disable_client_state(&mut self, array: u32) {
        self.f().glDisableClientState(array);
        if !self.in_begin {
            self.track_client_state(array, false);
        }
    }
    fn vertex_pointer(&mut self, size: i32, type_: u32, stride: i32, pointer: &[f32]) {
        self.set_pointer(VERTEX, size, type_, stride, pointer);
    }
    fn normal_pointer(&mut self, type_: u32, stride: i32, pointer: &[f32]) {
        self.set_pointer(NORMAL, 3, type_, stride, pointer);
    }
    fn color_pointer(&mut self, size: i32, type_: u32, stride: i32, pointer: &[f32]) {
        self.set_pointer(COLOR, size, type_, stride, pointer);
    }
    fn draw_arrays(&mut self, mode: u32, first: i32, count: i32) {
        if self.refuse_in_begin() {
            return;
        }
        if first < 0 || count < 0 {
            return self.record_error(INVALID_VALUE);
        }
        if mode > POLYGON {
            return self.record_error(INVALID_ENUM);
        }
        let end = first as usize + count as usize;
        if end <= self.readable() {
            if count > 0 {
                self.phong_begin();
                self.f().glDrawArrays(mode, first, count);
                self.phong_end();
            }
            return;
        }
        let indices: Vec<u32> = (first as u32..end as u32).collect();
        let n = self.readable();
        self.draw_filtered(mode, &indices, n);
    }
    fn draw_elements(&mut self, mode: u32, count: i32, type_: u32, indices: &[u32]) {
        if self.refuse_in_begin() {
            return;
        }
        if count < 0 {
            return self.record_error(INVALID_VALUE);
        }
        if mode > POLYGON || type_ != UNSIGNED_INT {
            // Mesa takes UNSIGNED_BYTE and UNSIGNED_SHORT too, but the slice is `u32`.
            return self.record_error(INVALID_ENUM);
        }
        let Some(indices) = indices.get(..count as usize) else {
            return self.record_error(INVALID_VALUE);
        };
        let n = self.readable();
        self.draw_filtered(mode, indices, n);
    }

    fn record_error(&mut self, error: u32) {
        if error == NO_ERROR {
            return;
        }
        if self.in_begin {
            // glGetError is not allowed here: let Mesa's flag keep the order.
            if !self.provoke(error) && self.pending == NO_ERROR {
                self.pending = error;
            }
            return;
        }
        self.sync();
        if self.pending == NO_ERROR {
            self.pending = error;
        }
    }

    fn glu_look_at(
        &mut self,
        eye_x: f64,
        eye_y: f64,
        eye_z: f64,
        center_x: f64,
        center_y: f64,
        center_z: f64,
        up_x: f64,
        up_y: f64,
        up_z: f64,
    ) {
        // The real GLU when it reaches this context, else its source's formula.
        self.ctx.look_at(
            [eye_x, eye_y, eye_z],
            [center_x, center_y, center_z],
            [up_x, up_y, up_z],
        );
    }
    fn glu_perspective(&mut self, fovy: f64, aspect: f64, near: f64, far: f64) {
        // The real GLU when it reaches this context, else illume_gl::glu's formula.
        self.ctx.perspective(fovy, aspect, near, far);
    }
}

impl std::fmt::Debug for MesaGl {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("MesaGl")
            .field("backend", &self.ctx.backend())
            .field("width", &self.ctx.width())
            .field("height", &self.ctx.height())
            .finish_non_exhaustive()
    }
}
