//! Window depth, illume's `Context` against Mesa (llvmpipe), pixel by pixel: the depth
//! buffers read back with `glReadPixels(GL_DEPTH_COMPONENT, GL_UNSIGNED_INT)` after
//! drawing one triangle at a time under `GL_ALWAYS` (so each covered pixel holds that
//! triangle's interpolated depth, whatever was there).
//!
//! Random triangles (SplitMix64, [`illume_testkit::Rng`]) under an orthographic and a
//! perspective projection, each drawn in all six vertex orders (the three rotations and
//! their reversals, which flips the facing and with it llvmpipe's vertex swap), and
//! seed 140's triangle of `gl_vs_mesa` (the strip over the elements 7, 8, 4, 7, 8, 0,
//! 4, 4, which draws one triangle twice with its vertices in other orders). What is
//! compared: the 24-bit depths where both sides covered the pixel (coverage itself is
//! compared by `gl_vs_mesa`'s pictures), and whether each side gives one triangle the
//! same depths in every vertex order. `DEPTH_VS_MESA_VERBOSE=1` prints the counts.

use illume_gl::*;
use illume_mesa::MesaGl;
use illume_testkit::Rng;

const W: i32 = 64;
const H: i32 = 48;
const CLEARED: u32 = 0xFF_FFFF;

thread_local! {
    /// The `glViewport` of [`depth_of`]: the whole window unless a test says otherwise.
    static VIEWPORT: std::cell::Cell<[i32; 4]> = const { std::cell::Cell::new([0, 0, W, H]) };
}

#[derive(Clone, Copy, Debug)]
enum Projection {
    /// `glOrtho(-1, 1, -1, 1, -1, 1)`: window z is `(1 - z_eye) / 2`... linear in the vertices.
    Ortho,
    /// `glFrustum(-1, 1, -0.75, 0.75, 1, 10)`.
    Frustum,
}

/// The 24-bit depth buffer (bottom row first) after drawing `tri` (eye-space vertices)
/// alone under `GL_ALWAYS` on a buffer cleared to 1.0.
fn depth_of(gl: &mut dyn Gl, projection: Projection, tri: &[[f32; 3]; 3]) -> Vec<u32> {
    let [x, y, w, h] = VIEWPORT.with(|v| v.get());
    gl.viewport(x, y, w, h);
    gl.matrix_mode(PROJECTION);
    gl.load_identity();
    match projection {
        Projection::Ortho => gl.ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0),
        Projection::Frustum => gl.frustum(-1.0, 1.0, -0.75, 0.75, 1.0, 10.0),
    }
    gl.matrix_mode(MODELVIEW);
    gl.load_identity();
    gl.enable(DEPTH_TEST);
    gl.depth_func(ALWAYS);
    gl.clear_depth(1.0);
    gl.clear(COLOR_BUFFER_BIT | DEPTH_BUFFER_BIT);
    gl.begin(TRIANGLES);
    for v in tri {
        gl.vertex3f(v[0], v[1], v[2]);
    }
    gl.end();
    let mut bytes = vec![0u8; (W * H * 4) as usize];
    gl.read_pixels(0, 0, W, H, DEPTH_COMPONENT, UNSIGNED_INT, &mut bytes);
    assert_eq!(gl.get_error(), NO_ERROR);
    bytes
        .chunks_exact(4)
        .map(|b| u32::from_ne_bytes([b[0], b[1], b[2], b[3]]))
        .map(|d| {
            assert_eq!(
                depth_uint(d >> 8),
                d,
                "UNSIGNED_INT depth is bit replication"
            );
            d >> 8
        })
        .collect()
}

/// A random triangle in eye space that mostly lands on screen.
fn random_triangle(rng: &mut Rng, projection: Projection) -> [[f32; 3]; 3] {
    std::array::from_fn(|_| match projection {
        Projection::Ortho => [
            rng.range_f32(-1.1, 1.1),
            rng.range_f32(-1.1, 1.1),
            rng.range_f32(-0.95, 0.95),
        ],
        Projection::Frustum => {
            let z = rng.range_f32(-9.0, -1.2);
            [
                rng.range_f32(-1.1, 1.1) * -z,
                rng.range_f32(-0.8, 0.8) * -z,
                z,
            ]
        }
    })
}

/// The six orders of a triangle's vertices.
fn orders(t: &[[f32; 3]; 3]) -> [[[f32; 3]; 3]; 6] {
    [
        [t[0], t[1], t[2]],
        [t[1], t[2], t[0]],
        [t[2], t[0], t[1]],
        [t[0], t[2], t[1]],
        [t[2], t[1], t[0]],
        [t[1], t[0], t[2]],
    ]
}

#[derive(Debug, Default)]
struct Tally {
    /// Pixels both sides covered.
    both: usize,
    /// Of those, pixels whose depths differ, and the largest difference.
    differ: usize,
    max: u32,
    /// Triangles whose depths on one side change with the vertex order (illume, Mesa).
    order_dependent: [usize; 2],
    triangles: usize,
}

impl Tally {
    fn add(&mut self, ours: &[u32], theirs: &[u32]) {
        for (&a, &b) in ours.iter().zip(theirs) {
            if a != CLEARED && b != CLEARED {
                self.both += 1;
                if a != b {
                    self.differ += 1;
                    self.max = self.max.max(a.abs_diff(b));
                }
            }
        }
    }
}

/// Pixels covered in every picture where the pictures' depths are not all equal.
fn varies(pictures: &[Vec<u32>]) -> bool {
    (0..pictures[0].len()).any(|i| {
        let d = pictures[0][i];
        pictures.iter().all(|p| p[i] != CLEARED) && pictures.iter().any(|p| p[i] != d)
    })
}

fn probe(projection: Projection, triangles: &[[[f32; 3]; 3]]) -> Tally {
    let mut ours = Context::with_threads(W as u32, H as u32, Some(1));
    let mut mesa = MesaGl::new(W as u32, H as u32)
        .expect("Mesa (libosmesa6 or libEGL with llvmpipe) is required for this test");
    let mut tally = Tally::default();
    for t in triangles {
        let (mut a_all, mut b_all) = (Vec::new(), Vec::new());
        for o in orders(t) {
            let a = depth_of(&mut ours, projection, &o);
            let b = depth_of(&mut mesa, projection, &o);
            tally.add(&a, &b);
            a_all.push(a);
            b_all.push(b);
        }
        tally.triangles += 1;
        tally.order_dependent[0] += usize::from(varies(&a_all));
        tally.order_dependent[1] += usize::from(varies(&b_all));
    }
    if std::env::var_os("DEPTH_VS_MESA_VERBOSE").is_some() {
        eprintln!("{projection:?}: {tally:?}");
    }
    tally
}

fn random(projection: Projection, seed: u64, n: usize) -> Tally {
    let mut rng = Rng::new(seed);
    let triangles: Vec<_> = (0..n)
        .map(|_| random_triangle(&mut rng, projection))
        .collect();
    probe(projection, &triangles)
}

fn assert_identical(what: &str, t: &Tally) {
    assert!(t.both > 1000, "{what}: only {} pixels compared", t.both);
    assert_eq!(
        (t.differ, t.max),
        (0, 0),
        "{what}: {} of {} depths differ from Mesa's, by up to {}; {t:?}",
        t.differ,
        t.both,
        t.max
    );
}

#[test]
fn orthographic_depths_are_mesas() {
    assert_identical("ortho", &random(Projection::Ortho, 1, 60));
}

#[test]
fn perspective_depths_are_mesas() {
    assert_identical("frustum", &random(Projection::Frustum, 2, 60));
}

/// A viewport off the window's origin, partly outside it: Mesa maps clip space to it
/// with its own scale and offset (not the window's), which the depths' last bits show.
#[test]
fn offset_viewport_depths_are_mesas() {
    for (i, vp) in [[5, -7, 50, 40], [-9, 6, 71, 33], [20, 8, 49, 33]]
        .into_iter()
        .enumerate()
    {
        VIEWPORT.with(|v| v.set(vp));
        let ortho = random(Projection::Ortho, 10 + i as u64, 20);
        let frustum = random(Projection::Frustum, 20 + i as u64, 20);
        VIEWPORT.with(|v| v.set([0, 0, W, H]));
        assert_identical(&format!("ortho in {vp:?}"), &ortho);
        assert_identical(&format!("frustum in {vp:?}"), &frustum);
    }
}

#[test]
fn the_vertex_order_changes_depths_as_on_mesa() {
    // llvmpipe's plane is computed from vertex 0 (after its clockwise swap), in f32: the
    // same triangle in another order may get other last bits, on both sides alike.
    let t = random(Projection::Frustum, 3, 40);
    assert_identical("orders", &t);
    assert_eq!(t.order_dependent[0], t.order_dependent[1], "{t:?}");
}

/// How a primitive reaches GL.
#[derive(Clone, Copy, Debug)]
enum Path {
    Immediate,
    Arrays,
    Elements,
}

/// Non-overlapping vertices for `mode` (ortho, eye space), random z; `spread` > 1 puts
/// the outer ones outside the view volume (clipping).
fn primitive_vertices(rng: &mut Rng, mode: u32, spread: f32) -> Vec<[f32; 3]> {
    let mut out = Vec::new();
    if spread <= 0.0 {
        // Anywhere (`-spread` past the view volume's sides): primitives that fold over
        // themselves (twisted quads, strips and fans overlapping), where the order of the
        // triangles decides the pixels.
        let r = 0.9 - spread;
        let n = match mode {
            TRIANGLES => 9,
            QUADS => 8,
            _ => 7,
        };
        for _ in 0..n {
            out.push([
                rng.range_f32(-r, r),
                rng.range_f32(-r, r),
                rng.range_f32(-0.9, 0.9),
            ]);
        }
        return out;
    }
    let mut j = |v: f32| v + rng.range_f32(-0.04, 0.04);
    match mode {
        TRIANGLE_STRIP | QUAD_STRIP => {
            for k in 0..10 {
                let x = -0.9 + 1.8 * (k / 2) as f32 / 4.0;
                let y = if k % 2 == 0 { -0.7 } else { 0.7 };
                out.push([j(x) * spread, j(y) * spread, 0.0]);
            }
        }
        QUADS | TRIANGLES => {
            for c in 0..4 {
                let (x0, x1) = (-0.9 + 0.45 * c as f32, -0.5 + 0.45 * c as f32);
                let q = [[x0, -0.7], [x1, -0.7], [x1, 0.7], [x0, 0.7]];
                let corners: &[usize] = if mode == QUADS {
                    &[0, 1, 2, 3]
                } else {
                    &[0, 1, 3]
                };
                for &i in corners {
                    out.push([j(q[i][0]) * spread, j(q[i][1]) * spread, 0.0]);
                }
            }
        }
        _ => {
            // TRIANGLE_FAN (centre first) and POLYGON (the rim only), counter-clockwise.
            if mode == TRIANGLE_FAN {
                out.push([j(0.0), j(0.0), 0.0]);
            }
            for k in 0..7 {
                let a = std::f32::consts::TAU * k as f32 / 7.0;
                out.push([j(0.8 * a.cos()) * spread, j(0.8 * a.sin()) * spread, 0.0]);
            }
        }
    }
    for v in &mut out {
        v[2] = rng.range_f32(-0.9, 0.9);
    }
    out
}

/// How a primitive is shaded: what decides Mesa's path for quads.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Shade {
    /// Smooth, unlit, a colour per vertex.
    Smooth,
    /// Flat, lit two-sided (Mesa may take its pipeline for two-sided lighting).
    FlatLit,
    /// Flat, unlit, a colour per vertex.
    FlatColours,
    /// Flat, unlit, one colour for all vertices (no colour array, no `glColor` inside).
    FlatConstant,
}

/// The depth buffer after drawing `verts` as one `mode` primitive by `path` (ortho,
/// `GL_ALWAYS`), shaded as `shade`.
fn primitive_depth(
    gl: &mut dyn Gl,
    mode: u32,
    path: Path,
    shade: Shade,
    verts: &[[f32; 3]],
) -> Vec<u32> {
    let flat = shade != Shade::Smooth;
    let colours = shade != Shade::FlatConstant;
    gl.viewport(0, 0, W, H);
    gl.matrix_mode(PROJECTION);
    gl.load_identity();
    gl.ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    gl.matrix_mode(MODELVIEW);
    gl.load_identity();
    gl.enable(DEPTH_TEST);
    gl.depth_func(ALWAYS);
    gl.shade_model(if flat { FLAT } else { SMOOTH });
    let lit = shade == Shade::FlatLit;
    if lit {
        gl.enable(LIGHTING);
        gl.enable(LIGHT0);
    } else {
        gl.disable(LIGHTING);
    }
    gl.light_modeli(LIGHT_MODEL_TWO_SIDE, i32::from(lit));
    gl.clear(COLOR_BUFFER_BIT | DEPTH_BUFFER_BIT);
    let rgb: Vec<f32> = (0..verts.len() * 3).map(|i| (i % 7) as f32 / 7.0).collect();
    let flat_verts: Vec<f32> = verts.iter().flatten().copied().collect();
    match path {
        Path::Immediate => {
            gl.begin(mode);
            gl.color3f(0.2, 0.4, 0.6);
            for (v, c) in verts.iter().zip(rgb.chunks(3)) {
                if colours {
                    gl.color3f(c[0], c[1], c[2]);
                }
                gl.vertex3f(v[0], v[1], v[2]);
            }
            gl.end();
        }
        Path::Arrays | Path::Elements => {
            gl.enable_client_state(VERTEX_ARRAY);
            gl.vertex_pointer(3, FLOAT, 0, &flat_verts);
            if colours {
                gl.enable_client_state(COLOR_ARRAY);
                gl.color_pointer(3, FLOAT, 0, &rgb);
            }
            if let Path::Arrays = path {
                gl.draw_arrays(mode, 0, verts.len() as i32);
            } else {
                let idx: Vec<u32> = (0..verts.len() as u32).collect();
                gl.draw_elements(mode, idx.len() as i32, UNSIGNED_INT, &idx);
            }
            gl.disable_client_state(VERTEX_ARRAY);
            gl.disable_client_state(COLOR_ARRAY);
        }
    }
    let mut bytes = vec![0u8; (W * H * 4) as usize];
    gl.read_pixels(0, 0, W, H, DEPTH_COMPONENT, UNSIGNED_INT, &mut bytes);
    assert_eq!(gl.get_error(), NO_ERROR);
    bytes
        .chunks_exact(4)
        .map(|b| u32::from_ne_bytes([b[0], b[1], b[2], b[3]]) >> 8)
        .collect()
}

/// Every polygon mode by every path, smooth and flat (lit, or unlit with one colour or
/// a colour per vertex: what decides how Mesa splits quads), inside the view volume, clipped
/// and folding over itself: the same depths as Mesa's under `GL_ALWAYS`, so the same
/// triangles with their vertices in the same order (a triangle's depths depend on its
/// vertex order, see above), drawn in the same order (where they overlap, the last one
/// drawn holds the pixel).
#[test]
fn primitives_decompose_as_on_mesa() {
    let mut ours = Context::with_threads(W as u32, H as u32, Some(1));
    let mut mesa = MesaGl::new(W as u32, H as u32)
        .expect("Mesa (libosmesa6 or libEGL with llvmpipe) is required for this test");
    let mut rng = Rng::new(4);
    let mut failures = Vec::new();
    let mut compared = 0;
    for mode in [
        TRIANGLES,
        TRIANGLE_STRIP,
        TRIANGLE_FAN,
        QUADS,
        QUAD_STRIP,
        POLYGON,
    ] {
        for path in [Path::Immediate, Path::Arrays, Path::Elements] {
            for shade in [
                Shade::Smooth,
                Shade::FlatLit,
                Shade::FlatColours,
                Shade::FlatConstant,
            ] {
                for spread in [1.0, 1.3, 0.0, -0.5] {
                    for _ in 0..3 {
                        let verts = primitive_vertices(&mut rng, mode, spread);
                        let a = primitive_depth(&mut ours, mode, path, shade, &verts);
                        let b = primitive_depth(&mut mesa, mode, path, shade, &verts);
                        let differ = a.iter().zip(&b).filter(|(x, y)| x != y).count();
                        compared += a.iter().filter(|&&d| d != CLEARED).count();
                        if differ > 0 {
                            failures.push(format!(
                                "mode {mode} {path:?} {shade:?} spread {spread}: {differ} pixels"
                            ));
                        }
                    }
                }
            }
        }
    }
    assert!(compared > 100_000, "{compared} pixels compared");
    assert!(
        failures.is_empty(),
        "{} cases differ:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

/// `glClearDepth(d)` then `glClear`, of the whole window, scissored, and with the stencil
/// under a partial write mask: the same 24-bit
/// values as Mesa's for clear depths all over [0, 1] (the f32 values the random programs
/// use, and doubles between them).
#[test]
fn clear_depths_are_mesas() {
    let mut ours = Context::with_threads(W as u32, H as u32, Some(1));
    let mut mesa = MesaGl::new(W as u32, H as u32)
        .expect("Mesa (libosmesa6 or libEGL with llvmpipe) is required for this test");
    let mut rng = Rng::new(5);
    let mut differ = Vec::new();
    for i in 0..2000 {
        let d = match i {
            0..4 => 0.0,
            4..8 => 1.0,
            8..12 => 0.5,
            _ if i % 8 < 4 => f64::from(rng.unit_f32()),
            _ => rng.unit_f64(),
        };
        // Half the clears scissored, or with the stencil under a partial write mask:
        // Mesa clears those with a quad.
        let (scissored, masked) = (i % 4 == 2, i % 4 == 3);
        let read = |gl: &mut dyn Gl| {
            gl.clear_depth(d);
            if scissored {
                gl.enable(SCISSOR_TEST);
                gl.scissor(1, 1, 10, 10);
            } else {
                gl.disable(SCISSOR_TEST);
            }
            gl.stencil_mask(if masked { 0x0F } else { 0xFF });
            gl.clear(DEPTH_BUFFER_BIT | if masked { STENCIL_BUFFER_BIT } else { 0 });
            let mut px = [0u8; 4];
            gl.read_pixels(3, 2, 1, 1, DEPTH_COMPONENT, UNSIGNED_INT, &mut px);
            u32::from_ne_bytes(px) >> 8
        };
        let (a, b) = (read(&mut ours), read(&mut mesa));
        if a != b {
            differ.push((d, scissored, masked, a, b));
        }
    }
    assert!(
        differ.is_empty(),
        "{} clear depths differ: {:?}",
        differ.len(),
        &differ[..differ.len().min(5)]
    );
}
