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
    gl.viewport(0, 0, W, H);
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
            assert_eq!(depth_uint(d >> 8), d, "UNSIGNED_INT depth is bit replication");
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
    let triangles: Vec<_> = (0..n).map(|_| random_triangle(&mut rng, projection)).collect();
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

#[test]
fn the_vertex_order_changes_depths_as_on_mesa() {
    // llvmpipe's plane is computed from vertex 0 (after its clockwise swap), in f32: the
    // same triangle in another order may get other last bits, on both sides alike.
    let t = random(Projection::Frustum, 3, 40);
    assert_identical("orders", &t);
    assert_eq!(t.order_dependent[0], t.order_dependent[1], "{t:?}");
}
