//! Random GL programs, written once over any `Gl`, run on illume's `Context` and on Mesa
//! (llvmpipe): per program at least 99.9% of the pixels within 1 level, the same
//! `get_error` answers at every checkpoint and the same queried state (matrices and
//! light positions within a few ulps, enums, masks and capabilities exactly).
//!
//! Each seed makes one program: a viewport, a projection (frustum, ortho or
//! gluPerspective), a camera (gluLookAt or rotations), lights placed before the camera,
//! after it or after an object's transform (directional, positional, spot, attenuated),
//! then 6 to 15 random steps: immediate-mode primitives of every mode (with per-vertex
//! normals and colours, material changes between begin and end), client arrays
//! (`draw_arrays`, `draw_elements`, strides), GLUT solids, state changes (culling, front
//! face, shade model, depth functions, blending, colour masks, scissor, viewport, two-sided
//! lighting, colour material), planar shadows through the stencil buffer, partial clears,
//! and invalid calls (bad enums, out-of-range values, calls between begin and end, stack
//! overflow and underflow).
//!
//! The programs stay out of Mesa's documented deviations (GL-REFERENCE.md D1-D7):
//! shininess is never 0, normals are never zero, a vertex has `w != 1` only while
//! lighting is off, the modelview is singular or projective only while lighting is off
//! (the shadow pass), attenuation is never (0, 0, 0), and spot cutoffs stay away from 90.
//! They never pass a vector pname through a scalar call (`glLightf(GL_DIFFUSE)`, which
//! Mesa accepts).
//!
//! On a failure the test prints each failing seed, writes both pictures and their
//! difference to `target/gl-vs-mesa/` (`seed-N-WHAT.png`: illume, Mesa and the
//! difference side by side, 4x), and names a test to add: seeds that found a bug can stay
//! in `seeds!` as tests named after them (`seed_17: 17..18;`). To replay one seed:
//! `GL_VS_MESA_SEED=N cargo test -p illume-mesa --test gl_vs_mesa`; add
//! `GL_VS_MESA_TRACE=1` for a checkpoint and a picture after every step (which step
//! differs), `GL_VS_MESA_LOG=1` to print illume's calls, `GL_VS_MESA_DUMP=1` to print
//! what illume observed, `GL_VS_MESA_OPEN=1` to compare the pictures of the seeds of
//! `PIXELS_OPEN` too, `GL_VS_MESA_DEPTH=1` to compare the depth buffers (exactly) with
//! every picture.
//!
//! 400 seeds, each 6 to 15 steps (some hundreds of GL calls, a few thousand triangles
//! with the GLUT solids), run in about 5 s on two cores.

use std::fmt::Write as _;
use std::path::PathBuf;

use illume_gl::*;
use illume_mesa::MesaGl;

const W: i32 = 64;
const H: i32 = 48;
/// An enum no call accepts.
const BAD: u32 = 0x1234;

// Differences the programs found that Context does not match yet: the generator leaves
// these out until they are fixed. Each was measured with `GL_VS_MESA_HELD_OUT=NAME` (the
// part back in; every seed then makes another program), `GL_VS_MESA_TRACE=1` (the first
// step that differs) and the pictures.
/// The planar-shadow step (tag, occluder, shadow through the stencil buffer): back in,
/// as all 400 seeds agree with it (measured with `GL_VS_MESA_HELD_OUT=shadows` when
/// window depth, the vertex stage's window positions and the viewport transform became
/// Mesa's). Before, 14 of the 400 seeds differed (17 31 38 41 67 69 77 81 83 85 123 146
/// 150 160), each first at a shadow step, in 4 to 174 pixels: rows of the flattened
/// occluder's sliver triangles, nearly edge-on, that one side rasterized and the other
/// did not, which the last bits of their window positions decide.
const OPEN_SHADOWS: bool = false;
/// `glMaterial` between begin and end while two-sided lighting may be on: a Mesa
/// (llvmpipe) bug illume does not reproduce. Under two-sided lighting Mesa lights back
/// faces with a wrong back ambient, diffuse or specular once that back material is a
/// per-vertex attribute (set between begin and end) unless the call set both faces
/// (tests/mesa_quirks.rs: `glMaterial(GL_BACK)` alone read (0, 255, 255) for (0, 204, 0),
/// `GL_FRONT` then `GL_BACK` black, and in seed 81's strip the back faces took the front
/// ambient of a later vertex); emission and `GL_FRONT_AND_BACK` agree. With two-sided
/// lighting off, material changes between begin and end are in, and all 400 seeds agree
/// (since `Context` draws the line loops Mesa cuts at a `glMaterial` as Mesa does,
/// context/wraps.rs: seeds 41 and 245 differed by those segments). With this part back in
/// (`GL_VS_MESA_HELD_OUT=material`), 13 of the 400 seeds differ (38 81 114 121 133 158
/// 185 239 257 264 271 308 315; the programs are the same up to the first such call, so
/// each differs from there), against 17 before the line loops were Mesa's (41 148 245
/// 335 left).
const OPEN_MATERIAL_IN_BEGIN: bool = true;

/// Whether a held-out part of the generator (`open`, named `name`) stays out:
/// `GL_VS_MESA_HELD_OUT=shadows,material` puts those parts back in (every seed then makes
/// another program), to study them.
fn held_out(open: bool, name: &str) -> bool {
    let back = std::env::var("GL_VS_MESA_HELD_OUT").unwrap_or_default();
    open && !back.split(',').any(|n| n.trim() == name)
}

/// Seeds whose pictures differ from Mesa's in more than 0.1% of the pixels (their errors
/// and queried state must still agree). The test `the_open_seeds_still_differ` fails once
/// one of them agrees, so that it leaves this list; `GL_VS_MESA_OPEN=1` compares them.
///
/// - 32, a Mesa (llvmpipe) bug that illume does not reproduce:
///   `glColorMaterial(GL_BACK, mode)` with two-sided lighting lights back faces with a
///   wrong back material. Probed with one back-facing triangle lit by `GL_LIGHT0`'s
///   defaults (`n.L < 0`: only the ambient term) and a colour per vertex: with
///   `GL_DIFFUSE` or `GL_SPECULAR` tracked, GL's `(0.04, 0.04, 0.04)` (10, 10, 10 in
///   bytes, illume's) comes out (10, 0, 0) or (10, 255, 255) from run to run; with
///   `GL_AMBIENT_AND_DIFFUSE`, GL's (10, 42, 5) came out (10, 177, 177).
///   `GL_FRONT` and `GL_FRONT_AND_BACK` agree (tests/mesa_quirks.rs).
///
/// Seeds 57 88 102 103 106 119 140 154 169 170 179 182 186 205 212 218 243 299 left the
/// list when illume's window depth became llvmpipe's bit for bit (measured with
/// `depth_vs_mesa.rs`, which reads both depth buffers back). They differed in 4 to 46
/// pixels along primitives that fold over themselves, where two triangles of one
/// primitive lie at (nearly) equal depth and the last bits of the interpolated depth
/// decide which passes `GL_LESS`. The causes, each measured by depth read-back, in the
/// order they were fixed: illume-raster's z plane (f64 from vertex 0, evaluated at pixel
/// centres) was not llvmpipe's (an f32 set-up plane, evaluated with two FMAs in its
/// top-down pixel coordinates): 50% of the depths of random triangles differed, by up to
/// 74 in 2^24, and still 8-12% with llvmpipe's plane until the window positions of a
/// primitive's own vertices were the vertex stage's fused `fma(x/w, W/2, W/2)` rather
/// than the clipper's rounded steps (0 then: seeds 88 103 106 119 140 154 170 179 243
/// 299); quad strips take llvmpipe's own triangle order unless the draw clips, indexed
/// or not (169 218), and flat quads llvmpipe's own split unless their colour varies per
/// vertex (57 212): splits that were Mesa's in coverage but not in order, which folded
/// primitives show; and a viewport off the window's origin was folded into the
/// projection, other last bits than Mesa's own viewport transform (102 182 186 205).
///
/// Seeds 23, 114 and 235 left the list when `Context` skipped a primitive reaching past
/// an enabled array's end whole (a quad, a polygon) rather than triangle by triangle, as
/// `Gl::draw_elements` documents and the Mesa backend draws.
const PIXELS_OPEN: [u64; 1] = [32];

// ---- A small deterministic generator ------------------------------------------------

/// The test's draws, on the one deterministic generator (SplitMix64,
/// [`illume_testkit::Rng`]): the same stream as ever, so a seed names the same case.
struct Draws(illume_testkit::Rng);

impl Draws {
    fn next(&mut self) -> u64 {
        self.0.next_u64()
    }
    /// In [0, 1).
    fn unit(&mut self) -> f32 {
        (self.next() >> 40) as f32 / (1u64 << 24) as f32
    }
    fn range(&mut self, lo: f32, hi: f32) -> f32 {
        lo + (hi - lo) * self.unit()
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    fn int(&mut self, lo: i32, hi: i32) -> i32 {
        (i64::from(lo) + self.below((i64::from(hi) - i64::from(lo) + 1) as usize) as i64) as i32
    }
    fn chance(&mut self, p: f32) -> bool {
        self.unit() < p
    }
    fn pick<T: Copy>(&mut self, xs: &[T]) -> T {
        xs[self.below(xs.len())]
    }
    fn color(&mut self) -> [f32; 4] {
        [self.unit(), self.unit(), self.unit(), self.range(0.2, 1.0)]
    }
    /// A vector with components in [-1, 1] and length in [0.5, 1.5].
    fn dir(&mut self) -> [f32; 3] {
        loop {
            let v = [
                self.range(-1.0, 1.0),
                self.range(-1.0, 1.0),
                self.range(-1.0, 1.0),
            ];
            let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
            if (0.5..=1.5).contains(&l) {
                return v;
            }
        }
    }
}

// ---- What a program observes ----------------------------------------------------------

#[derive(Clone, Debug)]
enum Obs {
    /// `get_error` at a checkpoint.
    Error(String, u32),
    /// Matrices, light positions: compared within a few ulps of their largest entry.
    Floats(String, Vec<f32>),
    /// Colours and clear values as floats: within 1e-6.
    Values(String, Vec<f32>),
    Ints(String, Vec<i32>),
    Bools(String, Vec<bool>),
    /// `read_pixels` of the whole framebuffer, RGBA, rows bottom-up.
    Pixels(String, Vec<u8>),
    /// With `GL_VS_MESA_DEPTH=1`, the 24-bit depth buffer at each picture, rows bottom-up:
    /// compared exactly (the count of differing depths and the largest difference).
    Depth(String, Vec<u32>),
}

/// Enums and masks read back through `get_integerv` (with their value counts).
const INT_STATE: [(u32, usize, &str); 27] = [
    (VIEWPORT, 4, "VIEWPORT"),
    (SCISSOR_BOX, 4, "SCISSOR_BOX"),
    (MATRIX_MODE, 1, "MATRIX_MODE"),
    (MODELVIEW_STACK_DEPTH, 1, "MODELVIEW_STACK_DEPTH"),
    (PROJECTION_STACK_DEPTH, 1, "PROJECTION_STACK_DEPTH"),
    (SHADE_MODEL, 1, "SHADE_MODEL"),
    (CULL_FACE_MODE, 1, "CULL_FACE_MODE"),
    (FRONT_FACE, 1, "FRONT_FACE"),
    (DEPTH_FUNC, 1, "DEPTH_FUNC"),
    (BLEND_SRC, 1, "BLEND_SRC"),
    (BLEND_DST, 1, "BLEND_DST"),
    (STENCIL_FUNC, 1, "STENCIL_FUNC"),
    (STENCIL_REF, 1, "STENCIL_REF"),
    (STENCIL_VALUE_MASK, 1, "STENCIL_VALUE_MASK"),
    (STENCIL_WRITEMASK, 1, "STENCIL_WRITEMASK"),
    (STENCIL_FAIL, 1, "STENCIL_FAIL"),
    (STENCIL_PASS_DEPTH_FAIL, 1, "STENCIL_PASS_DEPTH_FAIL"),
    (STENCIL_PASS_DEPTH_PASS, 1, "STENCIL_PASS_DEPTH_PASS"),
    (STENCIL_CLEAR_VALUE, 1, "STENCIL_CLEAR_VALUE"),
    (COLOR_MATERIAL_FACE, 1, "COLOR_MATERIAL_FACE"),
    (COLOR_MATERIAL_PARAMETER, 1, "COLOR_MATERIAL_PARAMETER"),
    (LIGHT_MODEL_COLOR_CONTROL, 1, "LIGHT_MODEL_COLOR_CONTROL"),
    (PACK_ALIGNMENT, 1, "PACK_ALIGNMENT"),
    (COLOR_CLEAR_VALUE, 4, "COLOR_CLEAR_VALUE (as integers)"),
    (LIGHT_MODEL_AMBIENT, 4, "LIGHT_MODEL_AMBIENT (as integers)"),
    (
        LIGHT_MODEL_TWO_SIDE,
        1,
        "LIGHT_MODEL_TWO_SIDE (as an integer)",
    ),
    (DEPTH_WRITEMASK, 1, "DEPTH_WRITEMASK (as an integer)"),
];

/// Capabilities and masks read back through `get_booleanv`.
const BOOL_STATE: [(u32, usize, &str); 22] = [
    (COLOR_WRITEMASK, 4, "COLOR_WRITEMASK"),
    (DEPTH_WRITEMASK, 1, "DEPTH_WRITEMASK"),
    (LIGHT_MODEL_TWO_SIDE, 1, "LIGHT_MODEL_TWO_SIDE"),
    (LIGHT_MODEL_LOCAL_VIEWER, 1, "LIGHT_MODEL_LOCAL_VIEWER"),
    (LIGHTING, 1, "LIGHTING"),
    (LIGHT0, 1, "LIGHT0"),
    (LIGHT0 + 1, 1, "LIGHT1"),
    (LIGHT0 + 2, 1, "LIGHT2"),
    (LIGHT0 + 3, 1, "LIGHT3"),
    (LIGHT0 + 4, 1, "LIGHT4"),
    (LIGHT0 + 5, 1, "LIGHT5"),
    (LIGHT0 + 6, 1, "LIGHT6"),
    (LIGHT0 + 7, 1, "LIGHT7"),
    (NORMALIZE, 1, "NORMALIZE"),
    (RESCALE_NORMAL, 1, "RESCALE_NORMAL"),
    (COLOR_MATERIAL, 1, "COLOR_MATERIAL"),
    (DEPTH_TEST, 1, "DEPTH_TEST"),
    (CULL_FACE, 1, "CULL_FACE"),
    (STENCIL_TEST, 1, "STENCIL_TEST"),
    (BLEND, 1, "BLEND"),
    (SCISSOR_TEST, 1, "SCISSOR_TEST"),
    (DITHER, 1, "DITHER"),
];

// ---- The program generator --------------------------------------------------------------

/// Where a light's position is given: which modelview is current at its `glLightfv`.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Frame {
    /// Before the camera: fixed to the eye.
    Eye,
    /// After the camera: fixed in the scene.
    World,
    /// After an object's transform: moves with the object.
    Object,
}

struct Gen<'g, G: Gl> {
    gl: &'g mut G,
    r: Draws,
    obs: Vec<Obs>,
    checkpoints: usize,
    /// What the generator must know of GL's state to stay out of D4 and of undefined
    /// cases: lighting on, and the modelview stack depth.
    lighting: bool,
    mv_depth: usize,
    /// Whether two-sided lighting may be on (`GL_LIGHT_MODEL_TWO_SIDE` last set non-zero).
    two_side: bool,
    /// The current colour and normal (and the colour-tracked material) are what the
    /// last `glColor`/`glNormal` set; false after an array draw with a colour or normal
    /// array, where GL leaves them indeterminate.
    current_known: bool,
    /// The lights in use and the frame each is placed in.
    lights: Vec<(u32, Frame)>,
}

/// The random GL program of `seed`, run on `gl` (a fresh context of `W x H`); returns
/// what it observed, in order.
fn program<G: Gl>(gl: &mut G, seed: u64) -> Vec<Obs> {
    let mut g = Gen {
        gl,
        r: Draws(illume_testkit::Rng::new(
            seed.wrapping_mul(0x2545_F491_4F6C_DD1D) ^ 0x1234_5678,
        )),
        obs: Vec::new(),
        checkpoints: 0,
        lighting: false,
        mv_depth: 1,
        two_side: false,
        current_known: true,
        lights: Vec::new(),
    };
    g.setup();
    let steps = 6 + g.r.below(10);
    // GL_VS_MESA_TRACE=1: a checkpoint after every step, to find the step that differs.
    let trace = std::env::var_os("GL_VS_MESA_TRACE").is_some();
    for i in 0..steps {
        let kind = g.step();
        if trace {
            let what = format!("after step {i}: {kind}");
            g.checkpoint(&what);
            g.pixels(&what);
        }
    }
    g.checkpoint("end");
    g.pixels("end");
    g.obs
}

impl<G: Gl> Gen<'_, G> {
    // ---- observations ----

    fn checkpoint(&mut self, what: &str) {
        self.checkpoints += 1;
        let at = format!("checkpoint {} ({what})", self.checkpoints);
        let e = self.gl.get_error();
        self.obs.push(Obs::Error(at.clone(), e));
        for pname in [MODELVIEW_MATRIX, PROJECTION_MATRIX] {
            let mut m = [0.0f32; 16];
            self.gl.get_floatv(pname, &mut m);
            let name = if pname == MODELVIEW_MATRIX {
                "MODELVIEW_MATRIX"
            } else {
                "PROJECTION_MATRIX"
            };
            self.obs
                .push(Obs::Floats(format!("{at}: {name}"), m.to_vec()));
        }
        for (pname, n, name) in INT_STATE {
            let mut v = vec![0i32; n];
            self.gl.get_integerv(pname, &mut v);
            self.obs.push(Obs::Ints(format!("{at}: {name}"), v));
        }
        for (pname, n, name) in BOOL_STATE {
            let mut v = vec![false; n];
            self.gl.get_booleanv(pname, &mut v);
            self.obs.push(Obs::Bools(format!("{at}: {name}"), v));
        }
        for (pname, n, name) in [
            (COLOR_CLEAR_VALUE, 4, "COLOR_CLEAR_VALUE"),
            (DEPTH_CLEAR_VALUE, 1, "DEPTH_CLEAR_VALUE"),
            (LIGHT_MODEL_AMBIENT, 4, "LIGHT_MODEL_AMBIENT"),
        ] {
            let mut v = vec![0.0f32; n];
            self.gl.get_floatv(pname, &mut v);
            self.obs.push(Obs::Values(format!("{at}: {name}"), v));
        }
        if self.current_known {
            let mut c = [0.0f32; 4];
            self.gl.get_floatv(CURRENT_COLOR, &mut c);
            self.obs
                .push(Obs::Values(format!("{at}: CURRENT_COLOR"), c.to_vec()));
            let mut ci = [0i32; 4];
            self.gl.get_integerv(CURRENT_COLOR, &mut ci);
            self.obs.push(Obs::Ints(
                format!("{at}: CURRENT_COLOR (as integers)"),
                ci.to_vec(),
            ));
            let mut n = [0.0f32; 3];
            self.gl.get_floatv(CURRENT_NORMAL, &mut n);
            self.obs
                .push(Obs::Values(format!("{at}: CURRENT_NORMAL"), n.to_vec()));
            for (face, fname) in [(FRONT, "FRONT"), (BACK, "BACK")] {
                for (pname, n, name) in [
                    (AMBIENT, 4, "AMBIENT"),
                    (DIFFUSE, 4, "DIFFUSE"),
                    (SPECULAR, 4, "SPECULAR"),
                    (EMISSION, 4, "EMISSION"),
                    (SHININESS, 1, "SHININESS"),
                ] {
                    let mut v = vec![0.0f32; n];
                    self.gl.get_materialfv(face, pname, &mut v);
                    self.obs
                        .push(Obs::Values(format!("{at}: material {fname} {name}"), v));
                }
            }
        }
        let lights: Vec<u32> = self.lights.iter().map(|l| l.0).collect();
        for light in lights {
            let l = light - LIGHT0;
            for (pname, n, name) in [
                (POSITION, 4, "POSITION"),
                (SPOT_DIRECTION, 3, "SPOT_DIRECTION"),
            ] {
                let mut v = vec![0.0f32; n];
                self.gl.get_lightfv(light, pname, &mut v);
                self.obs
                    .push(Obs::Floats(format!("{at}: LIGHT{l} {name}"), v));
            }
            for (pname, n, name) in [
                (AMBIENT, 4, "AMBIENT"),
                (DIFFUSE, 4, "DIFFUSE"),
                (SPECULAR, 4, "SPECULAR"),
                (SPOT_EXPONENT, 1, "SPOT_EXPONENT"),
                (SPOT_CUTOFF, 1, "SPOT_CUTOFF"),
                (CONSTANT_ATTENUATION, 1, "CONSTANT_ATTENUATION"),
                (LINEAR_ATTENUATION, 1, "LINEAR_ATTENUATION"),
                (QUADRATIC_ATTENUATION, 1, "QUADRATIC_ATTENUATION"),
            ] {
                let mut v = vec![0.0f32; n];
                self.gl.get_lightfv(light, pname, &mut v);
                self.obs
                    .push(Obs::Values(format!("{at}: LIGHT{l} {name}"), v));
            }
        }
        let e = self.gl.get_error();
        self.obs
            .push(Obs::Error(format!("{at}: after the queries"), e));
    }

    fn pixels(&mut self, what: &str) {
        let mut px = vec![0u8; (W * H * 4) as usize];
        self.gl
            .read_pixels(0, 0, W, H, RGBA, UNSIGNED_BYTE, &mut px);
        self.obs.push(Obs::Pixels(what.to_owned(), px));
        if std::env::var_os("GL_VS_MESA_DEPTH").is_some() {
            let mut bytes = vec![0u8; (W * H * 4) as usize];
            self.gl
                .read_pixels(0, 0, W, H, DEPTH_COMPONENT, UNSIGNED_INT, &mut bytes);
            let depth = bytes
                .chunks_exact(4)
                .map(|b| u32::from_ne_bytes([b[0], b[1], b[2], b[3]]) >> 8)
                .collect();
            self.obs.push(Obs::Depth(what.to_owned(), depth));
        }
    }

    // ---- the program ----

    fn setup(&mut self) {
        let r = &mut self.r;
        if r.chance(0.3) {
            let (x, y) = (r.int(-16, 32), r.int(-12, 24));
            let (w, h) = (r.int(16, 80), r.int(12, 60));
            self.gl.viewport(x, y, w, h);
        }
        let c = self.r.color();
        self.gl.clear_color(c[0], c[1], c[2], c[3]);
        if self.r.chance(0.3) {
            let d = self.r.range(0.5, 1.0);
            self.gl.clear_depth(f64::from(d));
        }
        if self.r.chance(0.3) {
            let s = self.r.int(0, 255);
            self.gl.clear_stencil(s);
        }
        if self.r.chance(0.85) {
            self.gl.enable(DEPTH_TEST);
        }
        self.gl
            .clear(COLOR_BUFFER_BIT | DEPTH_BUFFER_BIT | STENCIL_BUFFER_BIT);
        self.projection();
        self.gl.matrix_mode(MODELVIEW);
        self.gl.load_identity();
        if self.r.chance(0.85) {
            self.gl.enable(LIGHTING);
            self.lighting = true;
        }
        // The light model.
        if self.r.chance(0.5) {
            let a = self.r.color().map(|c| c * 0.4);
            self.gl.light_modelfv(LIGHT_MODEL_AMBIENT, &a);
        }
        if self.r.chance(0.3) {
            self.gl.light_modeli(LIGHT_MODEL_LOCAL_VIEWER, 1);
        }
        if self.r.chance(0.4) {
            self.gl.light_modeli(LIGHT_MODEL_TWO_SIDE, 1);
            self.two_side = true;
        }
        if self.r.chance(0.3) {
            self.gl
                .light_modeli(LIGHT_MODEL_COLOR_CONTROL, SEPARATE_SPECULAR_COLOR as i32);
        }
        // Materials: shininess never 0 (D1, D2).
        let s = self.r.range(1.0, 128.0);
        self.gl.materialf(FRONT_AND_BACK, SHININESS, s);
        for face in [FRONT, BACK] {
            for pname in [AMBIENT, DIFFUSE, SPECULAR] {
                if self.r.chance(0.6) {
                    let c = self.r.color();
                    self.gl.materialfv(face, pname, &c);
                }
            }
        }
        if self.r.chance(0.7) {
            let s = self.r.range(1.0, 128.0);
            self.gl.materialf(BACK, SHININESS, s);
        }
        if self.r.chance(0.5) {
            self.gl.enable(NORMALIZE);
        }
        if self.r.chance(0.3) {
            self.gl.shade_model(FLAT);
        }
        if self.r.chance(0.3) {
            self.gl.front_face(CW);
        }
        // The lights, each in the frame of its own.
        let count = 1 + self.r.below(3);
        let mut ids: Vec<u32> = (0..8).map(|i| LIGHT0 + i).collect();
        for _ in 0..count {
            let id = ids.remove(self.r.below(ids.len()));
            let frame = self.r.pick(&[Frame::Eye, Frame::World, Frame::Object]);
            self.lights.push((id, frame));
            self.light_params(id);
            self.gl.enable(id);
        }
        self.place_lights(Frame::Eye);
        self.camera();
        self.place_lights(Frame::World);
        self.checkpoint("setup");
    }

    fn projection(&mut self) {
        self.gl.matrix_mode(PROJECTION);
        self.gl.load_identity();
        let aspect = f64::from(W) / f64::from(H) * f64::from(self.r.range(0.8, 1.25));
        match self.r.below(3) {
            0 => {
                let fovy = f64::from(self.r.range(30.0, 70.0));
                let near = f64::from(self.r.range(0.5, 2.0));
                let far = f64::from(self.r.range(9.0, 30.0));
                self.gl.glu_perspective(fovy, aspect, near, far);
            }
            1 => {
                let near = f64::from(self.r.range(0.8, 2.0));
                let t = near * f64::from(self.r.range(0.3, 0.7));
                let dx = f64::from(self.r.range(-0.2, 0.2)) * t;
                let far = f64::from(self.r.range(9.0, 30.0));
                self.gl
                    .frustum(-t * aspect + dx, t * aspect + dx, -t, t, near, far);
            }
            _ => {
                let t = f64::from(self.r.range(1.8, 3.0));
                self.gl.ortho(
                    -t * aspect,
                    t * aspect,
                    -t,
                    t,
                    0.5,
                    f64::from(self.r.range(9.0, 20.0)),
                );
            }
        }
    }

    fn camera(&mut self) {
        let d = self.r.range(4.0, 7.0);
        if self.r.chance(0.75) {
            let yaw = self.r.range(0.0, std::f32::consts::TAU);
            let pitch = self.r.range(-0.9, 1.2);
            let eye = [
                d * pitch.cos() * yaw.sin(),
                d * pitch.sin(),
                d * pitch.cos() * yaw.cos(),
            ];
            let c = [
                self.r.range(-0.3, 0.3),
                self.r.range(-0.3, 0.3),
                self.r.range(-0.3, 0.3),
            ];
            let [ex, ey, ez, cx, cy, cz] =
                [eye[0], eye[1], eye[2], c[0], c[1], c[2]].map(f64::from);
            self.gl.glu_look_at(ex, ey, ez, cx, cy, cz, 0.0, 1.0, 0.0);
        } else {
            self.gl.translatef(0.0, 0.0, -d);
            let a = self.r.range(-60.0, 60.0);
            self.gl.rotatef(a, 1.0, 0.0, 0.0);
            let b = self.r.range(0.0, 360.0);
            self.gl.rotatef(b, 0.0, 1.0, 0.0);
        }
    }

    /// A light's colours, spot and attenuation (its position is set by `place_lights`).
    fn light_params(&mut self, id: u32) {
        for pname in [AMBIENT, DIFFUSE, SPECULAR] {
            if self.r.chance(0.7) {
                let mut c = self.r.color();
                if pname == AMBIENT {
                    c = c.map(|v| v * 0.3);
                }
                self.gl.lightfv(id, pname, &c);
            }
        }
        if self.r.chance(0.35) {
            // D3: stay away from cutoff 90, where Mesa clamps the cosine to 0.
            let cutoff = self.r.range(10.0, 80.0);
            self.gl.lightf(id, SPOT_CUTOFF, cutoff);
            let mid = self.r.range(0.0, 40.0);
            let e = self.r.pick(&[0.0, 1.0, mid, 128.0]);
            self.gl.lightf(id, SPOT_EXPONENT, e);
        }
        if self.r.chance(0.35) {
            // Never (0, 0, 0) (D6).
            let kc = self.r.range(0.3, 1.5);
            let kl = self.r.range(0.0, 0.4);
            let kq = self.r.range(0.0, 0.1);
            self.gl.lightf(id, CONSTANT_ATTENUATION, kc);
            if self.r.chance(0.5) {
                self.gl.lighti(id, LINEAR_ATTENUATION, 0);
                self.gl.lightf(id, LINEAR_ATTENUATION, kl);
            } else {
                self.gl.lightfv(id, LINEAR_ATTENUATION, &[kl]);
            }
            self.gl.lightf(id, QUADRATIC_ATTENUATION, kq);
        }
    }

    /// Sets the position (and spot direction) of the lights placed in `frame`, under the
    /// modelview current now.
    fn place_lights(&mut self, frame: Frame) {
        let ids: Vec<u32> = self
            .lights
            .iter()
            .filter(|l| l.1 == frame)
            .map(|l| l.0)
            .collect();
        for id in ids {
            let p = if self.r.chance(0.3) {
                let d = self.r.dir();
                [d[0], d[1], d[2], 0.0]
            } else {
                let d = self.r.dir();
                let s = self.r.range(2.0, 5.0);
                [d[0] * s, d[1] * s + 1.0, d[2] * s, 1.0]
            };
            if self.r.chance(0.2) {
                let pi = p.map(|v| (v * 4.0).round() as i32);
                self.gl.lightiv(id, POSITION, &pi);
            } else {
                self.gl.lightfv(id, POSITION, &p);
            }
            // Aim the spot near the origin (of this frame).
            let dir = [
                -p[0] + self.r.range(-0.5, 0.5),
                -p[1] + self.r.range(-0.5, 0.5),
                -p[2] + self.r.range(-0.5, 0.5),
            ];
            self.gl.lightfv(id, SPOT_DIRECTION, &dir);
        }
    }

    /// One random step; returns what it did.
    fn step(&mut self) -> String {
        match self.r.below(100) {
            0..25 => {
                self.object(|g| g.immediate());
                return "immediate".into();
            }
            25..43 => {
                self.object(|g| g.arrays());
                return "arrays".into();
            }
            43..53 => {
                self.object(|g| g.solid());
                return "solid".into();
            }
            53..73 => {
                let n = 1 + self.r.below(4);
                let done: Vec<String> = (0..n).map(|_| self.state_change().to_string()).collect();
                return format!("state changes {done:?}");
            }
            73..78 if !held_out(OPEN_SHADOWS, "shadows") => {
                return self.shadow();
            }
            78..83 => {
                self.partial_clear();
                return "partial clear".into();
            }
            83..93 => {
                let what = self.invalid();
                self.checkpoint("invalid calls");
                return format!("invalid call {what}");
            }
            93..96 => self.pixels("mid-program"),
            _ => self.checkpoint("step"),
        }
        String::new()
    }

    /// Draws `draw` under an object transform (and the object-frame lights).
    fn object(&mut self, draw: impl FnOnce(&mut Self)) {
        self.gl.push_matrix();
        self.mv_depth += 1;
        let t = [
            self.r.range(-1.0, 1.0),
            self.r.range(-0.8, 0.8),
            self.r.range(-1.0, 1.0),
        ];
        self.gl.translatef(t[0], t[1], t[2]);
        if self.r.chance(0.7) {
            let a = self.r.range(-180.0, 180.0);
            let axis = self.r.dir();
            self.gl.rotatef(a, axis[0], axis[1], axis[2]);
        }
        if self.r.chance(0.4) {
            let s = if self.r.chance(0.5) {
                let s = self.r.range(0.6, 1.3);
                [s, s, s]
            } else {
                [
                    self.r.range(0.6, 1.3),
                    self.r.range(0.6, 1.3),
                    self.r.range(0.6, 1.3),
                ]
            };
            let sign = if self.r.chance(0.15) { -1.0 } else { 1.0 };
            self.gl.scalef(s[0] * sign, s[1], s[2]);
        }
        if self.r.chance(0.5) {
            self.place_lights(Frame::Object);
        }
        if self.r.chance(0.2) {
            // A nested push, for the stack.
            self.gl.push_matrix();
            self.mv_depth += 1;
            let a = self.r.range(-90.0, 90.0);
            self.gl.rotated(f64::from(a), 0.0, 0.0, 1.0);
            draw(self);
            self.gl.pop_matrix();
            self.mv_depth -= 1;
        } else {
            draw(self);
        }
        self.gl.pop_matrix();
        self.mv_depth -= 1;
    }

    fn normal(&mut self) {
        let n = self.r.dir();
        if self.r.chance(0.2) {
            self.gl.normal3fv(&n);
        } else {
            self.gl.normal3f(n[0], n[1], n[2]);
        }
    }

    /// A random `glColor` call (three or four components: `None` picks either).
    ///
    /// Mesa 22.3 deviates here: between begin and end, a `glColor3` after a `glColor4`
    /// that followed a `glColor3` keeps the `glColor4`'s alpha instead of 1 (probed:
    /// colour calls 4, 3, 4, 3 leave the current alpha at the third call's), so a
    /// primitive's colour calls are all three- or all four-component.
    fn color(&mut self, four: Option<bool>) {
        let four = four.unwrap_or_else(|| self.r.chance(0.5));
        match 2 * usize::from(four) + self.r.below(2) {
            2 => {
                let c = self.r.color();
                self.gl.color4f(c[0], c[1], c[2], c[3]);
            }
            0 => {
                let c = self.r.color();
                self.gl.color3f(c[0], c[1], c[2]);
            }
            1 => {
                let c =
                    [self.r.int(0, 255), self.r.int(0, 255), self.r.int(0, 255)].map(|v| v as u8);
                self.gl.color3ub(c[0], c[1], c[2]);
            }
            _ => {
                let c = self.r.color();
                self.gl.color4fv(&c);
            }
        }
    }

    /// `count` vertex positions for `mode`: a convex shape in a random plane for the
    /// polygon modes (most of the time), else points in a box.
    fn positions(&mut self, mode: u32, count: usize) -> Vec<[f32; 3]> {
        let convex =
            matches!(mode, POLYGON | QUADS | QUAD_STRIP | TRIANGLE_FAN) && self.r.chance(0.7);
        if convex && matches!(mode, POLYGON | TRIANGLE_FAN) {
            let (a, b) = (self.r.range(0.6, 1.3), self.r.range(0.6, 1.3));
            let start = self.r.range(0.0, 6.0);
            let mut out = Vec::new();
            for i in 0..count {
                let t = start + std::f32::consts::TAU * i as f32 / count as f32;
                out.push([a * t.cos(), b * t.sin(), self.r.range(-0.1, 0.1)]);
            }
            return out;
        }
        if convex {
            // A strip of quads along x: columns of two vertices.
            let mut out = Vec::new();
            let y = self.r.range(0.5, 1.2);
            for i in 0..count {
                let col = (i / 2) as f32;
                let x = -1.2 + col * self.r.range(0.3, 0.7);
                let top = match mode {
                    // Quads go round: 0 bottom-left, 1 bottom-right, 2 top-right, 3 top-left.
                    QUADS => {
                        let k = i % 4;
                        let base = (i / 4) as f32 * 0.9 - 1.2;
                        let xx = if k == 1 || k == 2 { base + 0.8 } else { base };
                        out.push([xx, if k >= 2 { y } else { -y }, self.r.range(-0.3, 0.3)]);
                        continue;
                    }
                    _ => i % 2 == 1,
                };
                out.push([x, if top { y } else { -y }, self.r.range(-0.3, 0.3)]);
            }
            return out;
        }
        (0..count)
            .map(|_| {
                [
                    self.r.range(-1.3, 1.3),
                    self.r.range(-1.3, 1.3),
                    self.r.range(-1.0, 1.0),
                ]
            })
            .collect()
    }

    fn mode(&mut self) -> (u32, usize) {
        let mode = self.r.pick(&[
            POINTS,
            LINES,
            LINE_STRIP,
            LINE_LOOP,
            TRIANGLES,
            TRIANGLE_STRIP,
            TRIANGLE_FAN,
            QUADS,
            QUAD_STRIP,
            POLYGON,
        ]);
        let count = match mode {
            POINTS => self.r.int(1, 12),
            LINES => 2 * self.r.int(1, 5),
            TRIANGLES => 3 * self.r.int(1, 4),
            QUADS => 4 * self.r.int(1, 3),
            QUAD_STRIP => 2 * self.r.int(2, 6),
            _ => self.r.int(3, 10),
        } as usize;
        // Sometimes a vertex too many (an incomplete primitive at the end).
        let extra = usize::from(self.r.chance(0.1));
        (mode, count + extra)
    }

    fn immediate(&mut self) {
        let (mode, count) = self.mode();
        let pos = self.positions(mode, count);
        let per_vertex_normal = self.r.chance(0.6);
        let per_vertex_color = self.r.chance(0.5);
        let material_changes = self.r.chance(0.25);
        let four = self.r.chance(0.5);
        self.normal();
        self.color(Some(four));
        // w != 1 only while lighting is off (D4).
        let w4 = !self.lighting && self.r.chance(0.3);
        self.gl.begin(mode);
        for (i, p) in pos.iter().enumerate() {
            if per_vertex_normal {
                self.normal();
            }
            if per_vertex_color {
                self.color(Some(four));
            }
            if material_changes
                && !(self.two_side && held_out(OPEN_MATERIAL_IN_BEGIN, "material"))
                && self.r.chance(0.4)
            {
                let face = self.r.pick(&[FRONT, BACK, FRONT_AND_BACK]);
                let pname =
                    self.r
                        .pick(&[AMBIENT, DIFFUSE, SPECULAR, EMISSION, AMBIENT_AND_DIFFUSE]);
                let mut c = self.r.color();
                if pname == EMISSION {
                    c = c.map(|v| v * 0.3);
                }
                self.gl.materialfv(face, pname, &c);
                if self.r.chance(0.2) {
                    let s = self.r.range(1.0, 128.0);
                    self.gl.materialf(face, SHININESS, s);
                }
            }
            match (w4, i % 3) {
                (true, _) => {
                    let w = self.r.range(0.5, 2.0);
                    self.gl.vertex4f(p[0] * w, p[1] * w, p[2] * w, w);
                }
                (false, 0) if p[2].abs() < 0.15 => self.gl.vertex2f(p[0], p[1]),
                (false, 1) => self.gl.vertex3fv(p),
                _ => self.gl.vertex3f(p[0], p[1], p[2]),
            }
        }
        self.gl.end();
    }

    fn arrays(&mut self) {
        let (mode, count) = self.mode();
        let n = count + self.r.below(4);
        let pos = self.positions(mode, n);
        // Positions of size 2, 3 or 4 (w != 1 only unlit), padded to a stride sometimes.
        let size = if !self.lighting && self.r.chance(0.3) {
            4
        } else if self.r.chance(0.15) {
            2
        } else {
            3
        };
        let pad = if self.r.chance(0.3) {
            self.r.below(3) + 1
        } else {
            0
        };
        let mut pdata = Vec::new();
        for p in &pos {
            match size {
                2 => pdata.extend([p[0], p[1]]),
                3 => pdata.extend(*p),
                _ => {
                    let w = self.r.range(0.5, 2.0);
                    pdata.extend([p[0] * w, p[1] * w, p[2] * w, w]);
                }
            }
            pdata.extend(std::iter::repeat_n(9.0, pad));
        }
        let stride = if pad == 0 && self.r.chance(0.5) {
            0
        } else {
            ((size + pad) * 4) as i32
        };
        self.gl.enable_client_state(VERTEX_ARRAY);
        self.gl.vertex_pointer(size as i32, FLOAT, stride, &pdata);
        let normals = self.r.chance(0.7);
        if normals {
            let data: Vec<f32> = (0..n).flat_map(|_| self.r.dir()).collect();
            self.gl.enable_client_state(NORMAL_ARRAY);
            self.gl.normal_pointer(FLOAT, 0, &data);
        } else {
            self.normal();
        }
        let colors = self.r.chance(0.5);
        if colors {
            let csize = self.r.pick(&[3usize, 4]);
            let data: Vec<f32> = (0..n)
                .flat_map(|_| self.r.color().into_iter().take(csize))
                .collect();
            self.gl.enable_client_state(COLOR_ARRAY);
            self.gl.color_pointer(csize as i32, FLOAT, 0, &data);
        } else {
            self.color(None);
        }
        if self.r.chance(0.5) {
            let first = self.r.below(n - count + 1);
            self.gl.draw_arrays(mode, first as i32, count as i32);
        } else {
            let mut idx: Vec<u32> = (0..count).map(|_| self.r.below(n) as u32).collect();
            if self.r.chance(0.05) {
                let i = self.r.below(idx.len());
                idx[i] = (n + 5) as u32; // past the end: that primitive is skipped
            }
            self.gl
                .draw_elements(mode, idx.len() as i32, UNSIGNED_INT, &idx);
        }
        self.gl.disable_client_state(VERTEX_ARRAY);
        if normals {
            self.gl.disable_client_state(NORMAL_ARRAY);
        }
        if colors {
            self.gl.disable_client_state(COLOR_ARRAY);
        }
        if normals || colors {
            self.current_known = false;
        }
    }

    fn solid(&mut self) {
        if self.r.chance(0.5) {
            self.color(None);
        }
        match self.r.below(9) {
            0..3 => {
                let (sl, st) = (self.r.int(5, 16), self.r.int(4, 10));
                self.gl
                    .glut_solid_sphere(f64::from(self.r.range(0.5, 1.2)), sl, st);
            }
            3..5 => self.gl.glut_solid_cube(f64::from(self.r.range(0.6, 1.5))),
            5..7 => {
                let (si, ri) = (self.r.int(5, 12), self.r.int(6, 16));
                self.gl.glut_solid_torus(
                    f64::from(self.r.range(0.15, 0.35)),
                    f64::from(self.r.range(0.6, 1.0)),
                    si,
                    ri,
                );
            }
            7 => {
                let (sl, st) = (self.r.int(5, 16), self.r.int(1, 4));
                self.gl.glut_solid_cone(
                    f64::from(self.r.range(0.4, 1.0)),
                    f64::from(self.r.range(0.8, 1.6)),
                    sl,
                    st,
                );
            }
            _ => self.gl.glut_solid_teapot(f64::from(self.r.range(0.6, 1.0))),
        }
    }

    fn state_change(&mut self) -> usize {
        let k = self.r.below(20);
        match k {
            0 => {
                let on = self.r.chance(0.6);
                self.set(LIGHTING, on);
                self.lighting = on;
            }
            1 => {
                let cap = self
                    .r
                    .pick(&[NORMALIZE, RESCALE_NORMAL, DEPTH_TEST, CULL_FACE, DITHER]);
                let on = self.r.chance(0.5);
                self.set(cap, on);
            }
            2 => {
                let light = self
                    .r
                    .pick(&self.lights.iter().map(|l| l.0).collect::<Vec<_>>());
                let on = self.r.chance(0.6);
                self.set(light, on);
            }
            3 => {
                let f = self.r.pick(&[
                    NEVER, LESS, EQUAL, LEQUAL, GREATER, NOTEQUAL, GEQUAL, ALWAYS,
                ]);
                self.gl.depth_func(f);
            }
            4 => {
                let m = self.r.chance(0.7);
                self.gl.depth_mask(m);
            }
            5 => {
                let m = self.r.pick(&[BACK, FRONT, FRONT_AND_BACK]);
                self.gl.cull_face(m);
                if self.r.chance(0.5) {
                    self.gl.enable(CULL_FACE);
                }
            }
            6 => {
                let m = self.r.pick(&[CW, CCW]);
                self.gl.front_face(m);
            }
            7 => {
                let m = self.r.pick(&[FLAT, SMOOTH]);
                self.gl.shade_model(m);
            }
            8 => {
                let pairs = [
                    (SRC_ALPHA, ONE_MINUS_SRC_ALPHA),
                    (ONE, ONE),
                    (DST_COLOR, ZERO),
                    (ONE, ONE_MINUS_SRC_ALPHA),
                    (SRC_ALPHA, ONE),
                    (ONE_MINUS_DST_ALPHA, DST_ALPHA),
                    (ZERO, SRC_COLOR),
                    (SRC_ALPHA_SATURATE, ONE),
                    (ONE_MINUS_DST_COLOR, ONE_MINUS_SRC_COLOR),
                ];
                let (s, d) = self.r.pick(&pairs);
                self.gl.blend_func(s, d);
                let on = self.r.chance(0.7);
                self.set(BLEND, on);
            }
            9 => {
                let m = [0; 4].map(|_: i32| self.r.chance(0.7));
                self.gl.color_mask(m[0], m[1], m[2], m[3]);
            }
            10 => {
                let (x, y) = (self.r.int(-8, 40), self.r.int(-8, 30));
                let (w, h) = (self.r.int(0, 64), self.r.int(0, 48));
                self.gl.scissor(x, y, w, h);
                let on = self.r.chance(0.6);
                self.set(SCISSOR_TEST, on);
            }
            11 => {
                if self.r.chance(0.5) {
                    self.gl.viewport(0, 0, W, H);
                } else {
                    let (x, y) = (self.r.int(-16, 32), self.r.int(-12, 24));
                    let (w, h) = (self.r.int(16, 80), self.r.int(12, 60));
                    self.gl.viewport(x, y, w, h);
                }
            }
            12 => {
                let pname = self
                    .r
                    .pick(&[LIGHT_MODEL_TWO_SIDE, LIGHT_MODEL_LOCAL_VIEWER]);
                let v = self.r.int(0, 1);
                if pname == LIGHT_MODEL_TWO_SIDE {
                    self.two_side = v != 0;
                }
                if self.r.chance(0.5) {
                    self.gl.light_modeli(pname, v);
                } else {
                    self.gl.light_modelf(pname, v as f32);
                }
                if self.r.chance(0.3) {
                    let cc = self.r.pick(&[SINGLE_COLOR, SEPARATE_SPECULAR_COLOR]);
                    self.gl
                        .light_modeliv(LIGHT_MODEL_COLOR_CONTROL, &[cc as i32]);
                }
            }
            13 => {
                let face = self.r.pick(&[FRONT, BACK, FRONT_AND_BACK]);
                let pname = self.r.pick(&[
                    AMBIENT,
                    DIFFUSE,
                    SPECULAR,
                    EMISSION,
                    AMBIENT_AND_DIFFUSE,
                    SHININESS,
                ]);
                if pname == SHININESS {
                    if self.r.chance(0.5) {
                        let s = self.r.int(1, 128);
                        self.gl.materiali(face, SHININESS, s);
                    } else {
                        let s = self.r.range(1.0, 128.0);
                        self.gl.materialfv(face, SHININESS, &[s]);
                    }
                } else if self.r.chance(0.2) {
                    let c = [0; 4].map(|_: i32| self.r.int(0, i32::MAX));
                    self.gl.materialiv(face, pname, &c);
                } else {
                    let mut c = self.r.color();
                    if pname == EMISSION {
                        c = c.map(|v| v * 0.3);
                    }
                    self.gl.materialfv(face, pname, &c);
                }
            }
            14 => {
                let face = self.r.pick(&[FRONT, BACK, FRONT_AND_BACK]);
                let mode =
                    self.r
                        .pick(&[AMBIENT, DIFFUSE, SPECULAR, EMISSION, AMBIENT_AND_DIFFUSE]);
                self.gl.color_material(face, mode);
                let on = self.r.chance(0.7);
                self.set(COLOR_MATERIAL, on);
            }
            15 => {
                let light = self
                    .r
                    .pick(&self.lights.iter().map(|l| l.0).collect::<Vec<_>>());
                self.light_params(light);
            }
            16 => self.color(None),
            17 => self.normal(),
            18 => {
                let c = self.r.color();
                self.gl.clear_color(c[0], c[1], c[2], c[3]);
                let d = self.r.range(0.0, 1.0);
                self.gl.clear_depth(f64::from(d));
                self.gl.clear_stencil(self.r.int(0, 255));
            }
            _ => {
                let f = self.r.pick(&[ALWAYS, EQUAL, NOTEQUAL, LESS, GEQUAL]);
                let reference = self.r.int(0, 3);
                self.gl.stencil_func(f, reference, 0xFF);
                let op = self.r.pick(&[KEEP, REPLACE, INCR, DECR, INVERT, ZERO]);
                self.gl.stencil_op(KEEP, KEEP, op);
                let on = self.r.chance(0.4);
                self.set(STENCIL_TEST, on);
            }
        }
        k
    }

    fn set(&mut self, cap: u32, on: bool) {
        if on {
            self.gl.enable(cap);
        } else {
            self.gl.disable(cap);
        }
    }

    /// A planar shadow on the floor y = -1: tag the floor in the stencil buffer, draw an
    /// occluder, then its shadow (unlit, blended) where the stencil holds the tag, with
    /// INVERT, INCR or ZERO so that each pixel darkens once.
    /// Returns what it drew (the trace's step name).
    fn shadow(&mut self) -> String {
        let tag = self.r.int(1, 200);
        self.gl.enable(STENCIL_TEST);
        if self.r.chance(0.5) {
            self.gl.clear(STENCIL_BUFFER_BIT);
        }
        self.gl.stencil_mask(0xFF);
        self.gl.stencil_func(ALWAYS, tag, 0xFF);
        self.gl.stencil_op(KEEP, KEEP, REPLACE);
        self.gl.normal3f(0.0, 1.0, 0.0);
        self.color(None);
        let e = self.r.range(1.5, 2.5);
        self.gl.begin(QUADS);
        self.gl.vertex3f(-e, -1.0, e);
        self.gl.vertex3f(e, -1.0, e);
        self.gl.vertex3f(e, -1.0, -e);
        self.gl.vertex3f(-e, -1.0, -e);
        self.gl.end();
        self.gl.stencil_op(KEEP, KEEP, KEEP);
        let occluder = self.r.below(3);
        let size = self.r.range(0.4, 0.8);
        let draw = |g: &mut Self| match occluder {
            0 => g.gl.glut_solid_cube(f64::from(size)),
            1 => g.gl.glut_solid_sphere(f64::from(size) * 0.6, 10, 6),
            _ => g.gl.glut_solid_torus(0.15, f64::from(size) * 0.7, 6, 10),
        };
        self.gl.push_matrix();
        self.gl.translatef(0.0, 0.3, 0.0);
        draw(self);
        self.gl.pop_matrix();
        // The shadow: S = (P.L) I - L P^T for the plane y = -1, P = (0, 1, 0, 1).
        let d = self.r.dir();
        let light = if self.r.chance(0.2) {
            [d[0] * 0.3, 1.0, d[2] * 0.3, 0.0]
        } else {
            [d[0], self.r.range(2.5, 4.0), d[2], 1.0]
        };
        let plane = [0.0, 1.0, 0.0, 1.0];
        let dot: f32 = (0..4).map(|i| plane[i] * light[i]).sum();
        let mut s = [0.0f32; 16];
        for col in 0..4 {
            for row in 0..4 {
                s[col * 4 + row] = if row == col { dot } else { 0.0 } - light[row] * plane[col];
            }
        }
        self.gl.disable(LIGHTING);
        let depth = self.r.chance(0.5);
        if depth {
            self.gl.disable(DEPTH_TEST);
        }
        self.gl.enable(BLEND);
        self.gl.blend_func(SRC_ALPHA, ONE_MINUS_SRC_ALPHA);
        self.gl.color4f(0.0, 0.0, 0.0, self.r.range(0.3, 0.8));
        let op = self.r.pick(&[INVERT, INCR, ZERO]);
        self.gl.stencil_func(EQUAL, tag, 0xFF);
        self.gl.stencil_op(KEEP, KEEP, op);
        self.gl.push_matrix();
        if self.r.chance(0.5) {
            self.gl.mult_matrixf(&s);
        } else {
            self.gl.mult_matrixd(&s.map(f64::from));
        }
        self.gl.translatef(0.0, 0.3, 0.0);
        draw(self);
        self.gl.pop_matrix();
        self.gl.disable(BLEND);
        self.gl.disable(STENCIL_TEST);
        if depth {
            self.gl.enable(DEPTH_TEST);
        }
        if self.lighting {
            self.gl.enable(LIGHTING);
        }
        let occluder = ["cube", "sphere", "torus"][occluder];
        let test = if depth { "off" } else { "as it was" };
        format!(
            "shadow ({occluder}, depth test {test}, light w {})",
            light[3]
        )
    }

    fn partial_clear(&mut self) {
        let scissor = self.r.chance(0.6);
        if scissor {
            let (x, y) = (self.r.int(-8, 40), self.r.int(-8, 30));
            let (w, h) = (self.r.int(1, 48), self.r.int(1, 36));
            self.gl.scissor(x, y, w, h);
            self.gl.enable(SCISSOR_TEST);
        }
        let masks = self.r.chance(0.5);
        if masks {
            let m = [0; 4].map(|_: i32| self.r.chance(0.5));
            self.gl.color_mask(m[0], m[1], m[2], m[3]);
            if self.r.chance(0.5) {
                self.gl.depth_mask(false);
            }
            if self.r.chance(0.5) {
                self.gl.stencil_mask(self.r.int(0, 255) as u32);
            }
        }
        let c = self.r.color();
        self.gl.clear_color(c[0], c[1], c[2], c[3]);
        let bits = [COLOR_BUFFER_BIT, DEPTH_BUFFER_BIT, STENCIL_BUFFER_BIT]
            .into_iter()
            .filter(|_| self.r.chance(0.6))
            .fold(0, |a, b| a | b);
        self.gl.clear(bits);
        if masks {
            self.gl.color_mask(true, true, true, true);
            self.gl.depth_mask(true);
            self.gl.stencil_mask(0xFF);
        }
        if scissor && self.r.chance(0.7) {
            self.gl.disable(SCISSOR_TEST);
        }
    }

    /// One or two calls that record an error (and change nothing); a few calls that
    /// record none.
    fn invalid(&mut self) -> usize {
        let light = LIGHT0 + self.r.below(8) as u32;
        let k = self.r.below(34);
        match k {
            0 => self.gl.enable(BAD),
            1 => self
                .gl
                .lightf(light, SPOT_CUTOFF, self.r.range(90.5, 179.0)),
            2 => self
                .gl
                .lightf(light, SPOT_EXPONENT, self.r.range(128.5, 1000.0)),
            3 => self.gl.lightf(LIGHT0 + 8, SPOT_CUTOFF, 45.0),
            4 => self
                .gl
                .materialf(FRONT, SHININESS, self.r.range(129.0, 300.0)),
            5 => self.gl.materialf(BAD, SHININESS, 1.0),
            6 => self.gl.depth_func(BAD),
            7 => self.gl.blend_func(ONE, BAD),
            8 => self.gl.stencil_op(KEEP, BAD, KEEP),
            9 => self.gl.viewport(0, 0, -1, 4),
            10 => self.gl.scissor(0, 0, 4, -2),
            11 => self.gl.clear(COLOR_BUFFER_BIT | 0x1),
            12 => self.gl.begin(BAD),
            13 => self.gl.end(),
            14 => {
                if self.mv_depth == 1 {
                    self.gl.pop_matrix();
                } else {
                    self.gl.depth_func(BAD);
                }
            }
            15 => {
                // Overflow, then back to where the stack was.
                let n = 33 - self.mv_depth;
                for _ in 0..n {
                    self.gl.push_matrix();
                }
                for _ in 0..n - 1 {
                    self.gl.pop_matrix();
                }
            }
            16 => self.gl.matrix_mode(BAD),
            17 => self.gl.frustum(-1.0, 1.0, -1.0, 1.0, 0.0, 10.0),
            18 => self.gl.ortho(1.0, 1.0, -1.0, 1.0, -1.0, 1.0),
            19 => self.gl.color_material(FRONT, BAD),
            20 => self.gl.shade_model(BAD),
            21 => self.gl.cull_face(BAD),
            22 => self.gl.front_face(BAD),
            23 => self.gl.draw_arrays(BAD, 0, 3),
            24 => self
                .gl
                .draw_elements(TRIANGLES, -1, UNSIGNED_INT, &[0, 1, 2]),
            25 => self.gl.pixel_storei(PACK_ALIGNMENT, 3),
            26 => self.gl.get_floatv(BAD, &mut [0.0; 16]),
            27 => {
                self.gl.is_enabled(BAD);
            }
            28 => self.gl.light_modeli(LIGHT_MODEL_COLOR_CONTROL, BAD as i32),
            29 => self
                .gl
                .lightf(light, CONSTANT_ATTENUATION, -self.r.range(0.1, 2.0)),
            30 => {
                // Two errors: the first is kept.
                self.gl.lightf(light, SPOT_CUTOFF, 100.0);
                self.gl.enable(BAD);
            }
            31 => {
                self.gl.lightfv(light, POSITION, &[1.0, 2.0]);
            }
            32 => self.gl.light_modelf(BAD, 1.0),
            _ => self.inside_begin_end(),
        }
        k
    }

    /// Calls not allowed between begin and end, among vertices that draw.
    fn inside_begin_end(&mut self) {
        let (mode, count) = (TRIANGLES, 3 * self.r.int(1, 2) as usize);
        let pos = self.positions(mode, count);
        let bad_at = self.r.below(count + 1);
        self.gl.begin(mode);
        for (i, p) in pos.iter().enumerate() {
            if i == bad_at {
                self.bad_inside();
            }
            self.gl.vertex3f(p[0], p[1], p[2]);
        }
        if bad_at == count {
            self.bad_inside();
        }
        self.gl.end();
    }

    fn bad_inside(&mut self) {
        match self.r.below(16) {
            0 => self.gl.enable(LIGHTING),
            1 => self.gl.load_identity(),
            2 => self.gl.lightfv(LIGHT0, POSITION, &[0.0, 0.0, 1.0, 0.0]),
            3 => self.gl.depth_func(ALWAYS),
            4 => self.gl.matrix_mode(PROJECTION),
            5 => self.gl.push_matrix(),
            6 => self.gl.shade_model(FLAT),
            7 => self.gl.get_integerv(VIEWPORT, &mut [0; 4]),
            8 => self.gl.viewport(0, 0, 8, 8),
            9 => self.gl.clear(COLOR_BUFFER_BIT),
            10 => self.gl.enable(BAD),
            11 => self.gl.lightf(LIGHT0 + 9, BAD, 1.0),
            12 => self.gl.begin(BAD),
            13 => self.gl.translatef(1.0, 0.0, 0.0),
            14 => self.gl.materialf(FRONT, SHININESS, -1.0),
            _ => {
                self.gl.get_error();
            }
        }
    }
}

/// `GL_VS_MESA_LOG=1`: illume's side of each program prints its calls (to find what a
/// differing step did).
struct Log<'a, G: Gl>(&'a mut G);

/// Forwards each call to the wrapped `Gl`, printing it first.
macro_rules! log_forward {
    ($( fn $name:ident(&mut self $(, $arg:ident: $ty:ty)*) $(-> $ret:ty)?; )*) => {
        impl<G: Gl> Gl for Log<'_, G> {
            $( fn $name(&mut self $(, $arg: $ty)*) $(-> $ret)? {
                #[allow(unused_mut)]
                let mut line = format!("{}(", stringify!($name));
                $( let _ = write!(line, "{:?}, ", $arg); )*
                let name = stringify!($name);
                if !name.starts_with("get_") && name != "read_pixels" {
                    eprintln!("{line})");
                }
                self.0.$name($($arg),*)
            } )*
        }
    };
}

log_forward! {
    fn enable(&mut self, cap: u32);
    fn disable(&mut self, cap: u32);
    fn is_enabled(&mut self, cap: u32) -> bool;
    fn lightf(&mut self, light: u32, pname: u32, param: f32);
    fn lightfv(&mut self, light: u32, pname: u32, params: &[f32]);
    fn lighti(&mut self, light: u32, pname: u32, param: i32);
    fn lightiv(&mut self, light: u32, pname: u32, params: &[i32]);
    fn light_modelf(&mut self, pname: u32, param: f32);
    fn light_modelfv(&mut self, pname: u32, params: &[f32]);
    fn light_modeli(&mut self, pname: u32, param: i32);
    fn light_modeliv(&mut self, pname: u32, params: &[i32]);
    fn materialf(&mut self, face: u32, pname: u32, param: f32);
    fn materialfv(&mut self, face: u32, pname: u32, params: &[f32]);
    fn materiali(&mut self, face: u32, pname: u32, param: i32);
    fn materialiv(&mut self, face: u32, pname: u32, params: &[i32]);
    fn color_material(&mut self, face: u32, mode: u32);
    fn shade_model(&mut self, mode: u32);
    fn front_face(&mut self, mode: u32);
    fn cull_face(&mut self, mode: u32);
    fn depth_func(&mut self, func: u32);
    fn depth_mask(&mut self, flag: bool);
    fn color_mask(&mut self, red: bool, green: bool, blue: bool, alpha: bool);
    fn stencil_func(&mut self, func: u32, reference: i32, mask: u32);
    fn stencil_op(&mut self, sfail: u32, dpfail: u32, dppass: u32);
    fn stencil_mask(&mut self, mask: u32);
    fn blend_func(&mut self, sfactor: u32, dfactor: u32);
    fn scissor(&mut self, x: i32, y: i32, width: i32, height: i32);
    fn clear_color(&mut self, red: f32, green: f32, blue: f32, alpha: f32);
    fn clear_depth(&mut self, depth: f64);
    fn clear_stencil(&mut self, s: i32);
    fn clear(&mut self, mask: u32);
    fn viewport(&mut self, x: i32, y: i32, width: i32, height: i32);
    fn pixel_storei(&mut self, pname: u32, param: i32);
    fn read_pixels(&mut self, x: i32, y: i32, width: i32, height: i32, format: u32, type_: u32, pixels: &mut [u8]);
    fn finish(&mut self);
    fn flush(&mut self);
    fn get_error(&mut self) -> u32;
    fn get_floatv(&mut self, pname: u32, params: &mut [f32]);
    fn get_integerv(&mut self, pname: u32, params: &mut [i32]);
    fn get_booleanv(&mut self, pname: u32, params: &mut [bool]);
    fn get_lightfv(&mut self, light: u32, pname: u32, params: &mut [f32]);
    fn get_materialfv(&mut self, face: u32, pname: u32, params: &mut [f32]);
    fn matrix_mode(&mut self, mode: u32);
    fn load_identity(&mut self);
    fn load_matrixf(&mut self, m: &[f32]);
    fn load_matrixd(&mut self, m: &[f64]);
    fn mult_matrixf(&mut self, m: &[f32]);
    fn mult_matrixd(&mut self, m: &[f64]);
    fn push_matrix(&mut self);
    fn pop_matrix(&mut self);
    fn translatef(&mut self, x: f32, y: f32, z: f32);
    fn translated(&mut self, x: f64, y: f64, z: f64);
    fn rotatef(&mut self, angle: f32, x: f32, y: f32, z: f32);
    fn rotated(&mut self, angle: f64, x: f64, y: f64, z: f64);
    fn scalef(&mut self, x: f32, y: f32, z: f32);
    fn scaled(&mut self, x: f64, y: f64, z: f64);
    fn frustum(&mut self, left: f64, right: f64, bottom: f64, top: f64, near: f64, far: f64);
    fn ortho(&mut self, left: f64, right: f64, bottom: f64, top: f64, near: f64, far: f64);
    fn begin(&mut self, mode: u32);
    fn end(&mut self);
    fn vertex2f(&mut self, x: f32, y: f32);
    fn vertex3f(&mut self, x: f32, y: f32, z: f32);
    fn vertex4f(&mut self, x: f32, y: f32, z: f32, w: f32);
    fn vertex3fv(&mut self, v: &[f32]);
    fn normal3f(&mut self, x: f32, y: f32, z: f32);
    fn normal3fv(&mut self, v: &[f32]);
    fn color3f(&mut self, red: f32, green: f32, blue: f32);
    fn color4f(&mut self, red: f32, green: f32, blue: f32, alpha: f32);
    fn color3ub(&mut self, red: u8, green: u8, blue: u8);
    fn color4ub(&mut self, red: u8, green: u8, blue: u8, alpha: u8);
    fn color4fv(&mut self, v: &[f32]);
    fn enable_client_state(&mut self, array: u32);
    fn disable_client_state(&mut self, array: u32);
    fn vertex_pointer(&mut self, size: i32, type_: u32, stride: i32, pointer: &[f32]);
    fn normal_pointer(&mut self, type_: u32, stride: i32, pointer: &[f32]);
    fn color_pointer(&mut self, size: i32, type_: u32, stride: i32, pointer: &[f32]);
    fn draw_arrays(&mut self, mode: u32, first: i32, count: i32);
    fn draw_elements(&mut self, mode: u32, count: i32, type_: u32, indices: &[u32]);
    fn record_error(&mut self, error: u32);
    fn glu_look_at(&mut self, eye_x: f64, eye_y: f64, eye_z: f64, center_x: f64, center_y: f64, center_z: f64, up_x: f64, up_y: f64, up_z: f64);
    fn glu_perspective(&mut self, fovy: f64, aspect: f64, near: f64, far: f64);
    fn glu_ortho_2d(&mut self, left: f64, right: f64, bottom: f64, top: f64);
    fn glut_solid_teapot(&mut self, size: f64);
    fn glut_solid_sphere(&mut self, radius: f64, slices: i32, stacks: i32);
    fn glut_solid_torus(&mut self, inner_radius: f64, outer_radius: f64, sides: i32, rings: i32);
    fn glut_solid_cube(&mut self, size: f64);
    fn glut_solid_cone(&mut self, base: f64, height: f64, slices: i32, stacks: i32);
    fn glut_solid_cylinder(&mut self, radius: f64, height: f64, slices: i32, stacks: i32);
    fn glut_solid_tetrahedron(&mut self);
    fn glut_solid_octahedron(&mut self);
    fn glut_solid_dodecahedron(&mut self);
    fn glut_solid_icosahedron(&mut self);
    fn glut_solid_rhombic_dodecahedron(&mut self);
    fn glut_solid_sierpinski_sponge(&mut self, num_levels: i32, offset: [f64; 3], scale: f64);
}

// ---- Running and comparing ----------------------------------------------------------------

/// Largest allowed difference of two floats of a matrix or light position: 8 ulps of its
/// largest entry.
fn float_tolerance(v: &[f32]) -> f32 {
    let big = v.iter().fold(1.0f32, |m, x| m.max(x.abs()));
    8.0 * f32::EPSILON * big
}

/// The mismatches between illume's and Mesa's observations of one program.
fn compare(seed: u64, ours: &[Obs], mesa: &[Obs]) -> Vec<String> {
    compare_with(seed, ours, mesa, true)
}

/// [`compare`], with the pictures left out when `pixels` is false.
fn compare_with(seed: u64, ours: &[Obs], mesa: &[Obs], pixels: bool) -> Vec<String> {
    let mut out = Vec::new();
    if ours.len() != mesa.len() {
        out.push(format!(
            "{} observations against Mesa's {}",
            ours.len(),
            mesa.len()
        ));
    }
    for (a, b) in ours.iter().zip(mesa) {
        match (a, b) {
            (Obs::Error(at, x), Obs::Error(_, y)) if x != y => {
                out.push(format!("{at}: get_error 0x{x:04X}, Mesa 0x{y:04X}"));
            }
            (Obs::Floats(at, x), Obs::Floats(_, y)) => {
                let tol = float_tolerance(y);
                if x.iter()
                    .zip(y)
                    .any(|(a, b)| (a - b).abs() > tol || a.is_nan() != b.is_nan())
                {
                    out.push(format!("{at}: {x:?}, Mesa {y:?}"));
                }
            }
            (Obs::Values(at, x), Obs::Values(_, y)) => {
                if x.iter()
                    .zip(y)
                    .any(|(a, b)| (a - b).abs() > 1e-6 || a.is_nan() != b.is_nan())
                {
                    out.push(format!("{at}: {x:?}, Mesa {y:?}"));
                }
            }
            (Obs::Ints(at, x), Obs::Ints(_, y)) if x != y => {
                out.push(format!("{at}: {x:?}, Mesa {y:?}"));
            }
            (Obs::Bools(at, x), Obs::Bools(_, y)) if x != y => {
                out.push(format!("{at}: {x:?}, Mesa {y:?}"));
            }
            (Obs::Pixels(..), Obs::Pixels(..)) | (Obs::Depth(..), Obs::Depth(..)) if !pixels => {}
            (Obs::Pixels(at, x), Obs::Pixels(_, y)) => {
                let (off, worst) = pixel_difference(x, y);
                // At least 99.9% of the pixels within 1 level.
                if off * 1000 > (W * H) as usize {
                    out.push(format!(
                        "pixels ({at}): {off} of {} differ by more than 1 level (worst {worst}); \
                         pictures in {}",
                        W * H,
                        write_pictures(seed, at, x, y).display()
                    ));
                }
            }
            (Obs::Depth(at, x), Obs::Depth(_, y)) => {
                let off = x.iter().zip(y).filter(|(a, b)| a != b).count();
                let worst = x.iter().zip(y).map(|(a, b)| a.abs_diff(*b)).max();
                if off > 0 {
                    let first: Vec<_> = (0..x.len())
                        .filter(|&i| x[i] != y[i])
                        .take(4)
                        .map(|i| (i as i32 % W, i as i32 / W, x[i], y[i]))
                        .collect();
                    out.push(format!(
                        "depth ({at}): {off} of {} differ (by up to {worst:?}; first \
                         (x, y, illume, Mesa): {first:?})",
                        W * H
                    ));
                }
            }
            (Obs::Error(..), Obs::Error(..))
            | (Obs::Ints(..), Obs::Ints(..))
            | (Obs::Bools(..), Obs::Bools(..)) => {}
            _ => out.push("the observations differ in kind".to_owned()),
        }
    }
    out
}

/// How many pixels differ by more than 1 level in some channel, and the largest difference.
fn pixel_difference(a: &[u8], b: &[u8]) -> (usize, u8) {
    let mut off = 0;
    let mut worst = 0;
    for (p, q) in a.chunks(4).zip(b.chunks(4)) {
        let d = p
            .iter()
            .zip(q)
            .map(|(x, y)| x.abs_diff(*y))
            .max()
            .unwrap_or(0);
        worst = worst.max(d);
        if d > 1 {
            off += 1;
        }
    }
    (off, worst)
}

/// Writes illume's and Mesa's pictures and their difference (x8, red where more than 1
/// level) to `target/gl-vs-mesa/`.
fn write_pictures(seed: u64, what: &str, ours: &[u8], mesa: &[u8]) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .parent()
        .map(|p| p.join("gl-vs-mesa"))
        .unwrap_or_else(|| PathBuf::from("gl-vs-mesa"));
    let _ = std::fs::create_dir_all(&dir);
    let flip = |px: &[u8]| -> Vec<u8> {
        let row = (W * 4) as usize;
        px.chunks(row).rev().flatten().copied().collect()
    };
    let diff: Vec<u8> = ours
        .chunks(4)
        .zip(mesa.chunks(4))
        .flat_map(|(p, q)| {
            let d = p
                .iter()
                .zip(q)
                .map(|(x, y)| x.abs_diff(*y))
                .max()
                .unwrap_or(0);
            if d > 1 {
                [255, d.saturating_mul(8).min(200), 0, 255]
            } else {
                [d * 60, d * 60, d * 60, 255]
            }
        })
        .collect();
    let tag: String = what
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() { c } else { '-' })
        .collect();
    let mut side = image::RgbaImage::new(3 * W as u32 * 4, H as u32 * 4);
    for (k, (name, px)) in [("illume", ours), ("mesa", mesa), ("diff", &diff[..])]
        .into_iter()
        .enumerate()
    {
        let Some(img) = image::RgbaImage::from_raw(W as u32, H as u32, flip(px)) else {
            continue;
        };
        let _ = img.save(dir.join(format!("seed-{seed}-{tag}-{name}.png")));
        let big =
            image::imageops::resize(&img, W as u32 * 4, H as u32 * 4, image::imageops::Nearest);
        image::imageops::replace(&mut side, &big, i64::from(k as u32 * W as u32 * 4), 0);
    }
    // illume, Mesa and the difference side by side, 4x.
    let _ = side.save(dir.join(format!("seed-{seed}-{tag}.png")));
    dir
}

/// Runs `seeds` on both implementations; panics naming every failing seed.
///
/// `GL_VS_MESA_SEED=N` runs only seed `N` (in the test whose range holds it).
fn run_seeds(seeds: std::ops::Range<u64>) {
    let only: Option<u64> = std::env::var("GL_VS_MESA_SEED")
        .ok()
        .and_then(|s| s.parse().ok());
    let mut failures = String::new();
    for seed in seeds.filter(|s| only.is_none_or(|o| o == *s)) {
        let mut ours = Context::with_threads(W as u32, H as u32, Some(1));
        let mut mesa = MesaGl::new(W as u32, H as u32)
            .expect("Mesa (libosmesa6 or libEGL with llvmpipe) is required for this test");
        let a = if std::env::var_os("GL_VS_MESA_LOG").is_some() {
            program(&mut Log(&mut ours), seed)
        } else {
            program(&mut ours, seed)
        };
        let b = program(&mut mesa, seed);
        if std::env::var_os("GL_VS_MESA_DUMP").is_some() {
            for o in a
                .iter()
                .filter(|o| !matches!(o, Obs::Pixels(..) | Obs::Depth(..)))
            {
                eprintln!("{o:?}");
            }
        }
        let open = PIXELS_OPEN.contains(&seed) && std::env::var_os("GL_VS_MESA_OPEN").is_none();
        let wrong = compare_with(seed, &a, &b, !open);
        if !wrong.is_empty() {
            let _ = writeln!(
                failures,
                "seed {seed} (keep it as a test: `seed_{seed}: {seed}..{};` in `seeds!`):\n  {}",
                seed + 1,
                wrong.join("\n  ")
            );
        }
    }
    assert!(failures.is_empty(), "illume and Mesa differ:\n{failures}");
}

macro_rules! seeds {
    ($($name:ident: $range:expr;)*) => {
        $( #[test] fn $name() { run_seeds($range); } )*
    };
}

seeds! {
    seeds_0_to_99: 0..100;
    seeds_100_to_199: 100..200;
    seeds_200_to_299: 200..300;
    seeds_300_to_399: 300..400;
}

#[test]
fn the_open_seeds_still_differ() {
    let fixed: Vec<u64> = PIXELS_OPEN
        .iter()
        .copied()
        .filter(|&seed| {
            let mut ours = Context::with_threads(W as u32, H as u32, Some(1));
            let mut mesa = MesaGl::new(W as u32, H as u32)
                .expect("Mesa (libosmesa6 or libEGL with llvmpipe) is required for this test");
            let (a, b) = (program(&mut ours, seed), program(&mut mesa, seed));
            a.iter().zip(&b).all(|pair| match pair {
                (Obs::Pixels(_, x), Obs::Pixels(_, y)) => {
                    pixel_difference(x, y).0 * 1000 <= (W * H) as usize
                }
                _ => true,
            })
        })
        .collect();
    assert!(
        fixed.is_empty(),
        "these seeds now agree with Mesa: take them out of PIXELS_OPEN: {fixed:?}"
    );
}

#[test]
fn the_programs_are_deterministic_and_draw_something() {
    let mut a = Context::with_threads(W as u32, H as u32, Some(1));
    let mut b = Context::with_threads(W as u32, H as u32, Some(1));
    let (x, y) = (program(&mut a, 7), program(&mut b, 7));
    assert!(compare(7, &x, &y).is_empty());
    let Some(Obs::Pixels(_, px)) = x.last() else {
        panic!("a program ends with its picture");
    };
    let first = &px[..4];
    assert!(px.chunks(4).any(|p| p != first), "seed 7 draws something");
    // Some program records errors, and the checkpoints see them.
    let errors = (0..20u64)
        .flat_map(|s| {
            let mut gl = Context::with_threads(W as u32, H as u32, Some(1));
            program(&mut gl, s)
        })
        .filter(|o| matches!(o, Obs::Error(_, e) if *e != NO_ERROR))
        .count();
    assert!(errors > 5, "{errors} errors in 20 programs");
}
