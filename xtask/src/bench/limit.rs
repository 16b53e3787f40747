//! `cargo xtask bench --limit`: how far each bench scene's frame is from what the machine
//! can do at all.
//!
//! Three floors, each timed on all cores at the scene's size (the median of `--frames`
//! runs after a warm-up), and each a lower bound that no renderer drawing this scene the
//! way illume does can go below:
//!
//! - **memory**: the frame's traffic with nothing else: the colour and depth buffers
//!   cleared, each pixel's colour and depth written once more (as the one fragment that
//!   survives per pixel writes them; timed as a second clear, illume's fastest store),
//!   and the frame copied out top-down ([`Framebuffer::read_top_down`]), as the issue
//!   that asked for the floors defines it. Since session 14 `bench`'s frames hand the
//!   frame out without that copy (`Context::exchange_frame`), so on this one count the
//!   floor is above what a frame must do.
//! - **arithmetic**: the lane lighting kernel ([`Specialised::eval_lanes`], the default
//!   kernel's) of each lit object over as many points as the frame shades, with no
//!   rasterization: the object's unique vertices (per face drawn: two with two-sided
//!   lighting) for flat and Gouraud, and for Phong the fragments that pass the depth test
//!   in draw order (counted in an untimed pass, rounded up to whole lane groups, as the
//!   span shader shades them). The inputs are the object's eye-space vertices and normals
//!   in lane groups, cycled to that count, so that they stay in the cache.
//! - **set-up**: every draw's vertices transformed to clip space, their window
//!   coordinates and clip masks, and its triangles clipped, snapped, culled and given
//!   edge functions and attribute planes (`illume_raster::set_up_only`, the set-up of
//!   `illume_raster::draw` without binning or rasterizing) with the varying the draw interpolates (a
//!   colour for Gouraud and flat, eye position and normal for Phong, none for unlit
//!   objects and shadow casters), without binning or rasterizing. Shadow casters are set
//!   up once more per shadow, under their own matrix (clipping aside, set-up does not
//!   depend on the matrix).
//!
//! The frame's time is then printed as a multiple of their sum: 1x would be a renderer
//! that overlaps nothing and wastes nothing.

use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Instant;

use illume::material::{Face, Lighting, Specialised};
use illume::math::lanes::LANES;
use illume::math::{Mat4, Vec3, Vec4};
use illume::raster::{
    Bins, CullFace, DrawState, Fragment, Framebuffer, Span, SpanShader, Varying, Vertex,
};
use illume::render::transform;
use illume::scene::{LightSpace, Scene};
use illume::shade::{NormalSource, ShadeModel};
use rayon::prelude::*;

use super::median;

/// The three floors of one scene, in ms per frame.
#[derive(Clone, Copy, Debug)]
pub struct Floors {
    /// Clear, one colour and depth write per pixel, copy-out.
    pub memory: f64,
    /// The lane lighting kernel over the points the frame shades.
    pub arithmetic: f64,
    /// Vertex transform and triangle set-up of every draw.
    pub setup: f64,
    /// The points the arithmetic floor shades.
    pub points: u64,
}

impl Floors {
    /// `memory + arithmetic + setup`.
    pub fn sum(&self) -> f64 {
        self.memory + self.arithmetic + self.setup
    }
}

/// One object's draw as the floors see it.
struct Draw {
    /// The mesh as drawn (face normals expanded).
    positions: Vec<Vec3>,
    normals: Vec<Vec3>,
    triangles: Vec<[u32; 3]>,
    modelview: Mat4,
    cull: CullFace,
    /// `None`: unlit (or a shadow caster).
    lit: Option<Lit>,
    /// A shadow caster: drawn with the depth test off and no depth writes (and under
    /// its shadow matrix), so it hides no fragment of a later draw.
    caster: bool,
}

struct Lit {
    kernel: Specialised,
    phong: bool,
    faces: usize,
}

/// The floors of `scene`, each the median of `frames` runs after one warm-up.
pub fn floors(scene: &Scene, frames: u32) -> Floors {
    let (w, h) = (scene.output.width, scene.output.height);
    let projection = transform::projection(&scene.camera.projection, w, h);
    let draws = draws(scene);
    let points = shaded_points(&draws, projection, w, h);
    let inputs: Vec<Vec<Group>> = draws.iter().map(|d| groups(&eye_points(d))).collect();

    let mut fb = Framebuffer::new(w, h);
    let mut out = vec![[0u8; 4]; w as usize * h as usize];
    let memory = time(frames, || {
        memory_pass(&mut fb, &mut out, scene.output.background)
    });

    let arithmetic = time(frames, || {
        for ((d, groups), &n) in draws.iter().zip(&inputs).zip(&points) {
            if let Some(lit) = &d.lit {
                shade_points(&lit.kernel, groups, n);
            }
        }
    });

    let setup = time(frames, || {
        let mut emitted = 0usize;
        for d in &draws {
            emitted += setup_pass(d, projection, w, h);
        }
        std::hint::black_box(emitted);
    });
    Floors {
        memory,
        arithmetic,
        setup,
        points: points.iter().sum(),
    }
}

/// The median ms of `frames` calls of `f` after one untimed call.
fn time(frames: u32, mut f: impl FnMut()) -> f64 {
    f();
    let times = (0..frames.max(1))
        .map(|_| {
            let start = Instant::now();
            f();
            start.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    median(times)
}

/// Every draw of the frame in the order `render` makes them: receivers, shadow casters
/// (once per shadow, unlit), the other objects.
fn draws(scene: &Scene) -> Vec<Draw> {
    let c = &scene.camera;
    let view = transform::look_at(c.eye, c.center, c.up);
    let objects: Vec<Mat4> = scene
        .objects
        .iter()
        .map(|o| transform::object_matrix(&o.transform))
        .collect();
    // The scene's enabled lights in id order, each placed under its frame's modelview
    // (scene-format.md, "Meaning", step 2).
    let mut lights: Vec<_> = scene.lights.iter().filter(|l| l.enabled).collect();
    lights.sort_by_key(|l| l.id);
    let draw = |i: usize, lit: bool| -> Draw {
        let o = &scene.objects[i];
        let mesh = match o.normals {
            NormalSource::Mesh => (*o.mesh).clone(),
            NormalSource::Face => o.mesh.with_face_normals(),
        };
        let lit = (lit && o.lighting).then(|| {
            let (front, back) = match o.color {
                Some(color) => (
                    o.material.with_color(o.color_material, color),
                    o.back_material.with_color(o.color_material, color),
                ),
                None => (o.material, o.back_material),
            };
            let mut lighting = Lighting::new(scene.light_model, front, back);
            for l in &lights {
                let modelview = match l.frame {
                    LightSpace::Eye => Mat4::IDENTITY,
                    LightSpace::World => view,
                    LightSpace::Object(k) => view * objects[k],
                };
                lighting.add_light(&l.light, modelview);
            }
            Lit {
                kernel: Specialised::new(&lighting),
                phong: o.shading == ShadeModel::Phong,
                faces: if scene.light_model.two_side { 2 } else { 1 },
            }
        });
        Draw {
            positions: mesh.positions.clone(),
            normals: mesh.normals.clone(),
            triangles: mesh.triangles.clone(),
            modelview: view * objects[i],
            cull: o.cull,
            lit,
            caster: false,
        }
    };
    let mut receiver = vec![false; scene.objects.len()];
    for s in &scene.shadows {
        receiver[s.receiver] = true;
    }
    let mut out: Vec<Draw> = (0..scene.objects.len())
        .filter(|&i| receiver[i])
        .map(|i| draw(i, true))
        .collect();
    for s in &scene.shadows {
        out.extend(s.casters.iter().map(|&i| Draw {
            cull: CullFace::None,
            caster: true,
            ..draw(i, false)
        }));
    }
    out.extend(
        (0..scene.objects.len())
            .filter(|&i| !receiver[i])
            .map(|i| draw(i, true)),
    );
    out
}

/// The points each draw's lighting shades (0 for unlit draws): see the module's doc.
fn shaded_points(draws: &[Draw], projection: Mat4, w: u32, h: u32) -> Vec<u64> {
    // The Phong fragments that pass the depth test, counted by drawing every draw's
    // triangles with the real rasterizer and a shader that only counts.
    let mut fb = Framebuffer::new(w, h);
    fb.clear(Vec4::ZERO);
    draws
        .iter()
        .map(|d| {
            if d.caster {
                // Its depth test is off and it writes no depth: it changes no count.
                return 0;
            }
            let Some(lit) = &d.lit else {
                let verts = clip_vertices(d, projection, |_| ());
                illume::raster::draw(
                    &mut fb,
                    &state(d.cull),
                    &verts,
                    &d.triangles,
                    &Count(AtomicU64::new(0)),
                    &mut Bins::default(),
                );
                return 0;
            };
            if !lit.phong {
                return (d.positions.len() * lit.faces) as u64;
            }
            let verts = clip_vertices(d, projection, |_| ());
            let count = Count(AtomicU64::new(0));
            let mut bins = Bins::default();
            illume::raster::draw(
                &mut fb,
                &state(d.cull),
                &verts,
                &d.triangles,
                &count,
                &mut bins,
            );
            count.0.load(Ordering::Relaxed).div_ceil(LANES as u64) * LANES as u64
        })
        .collect()
}

fn state(cull: CullFace) -> DrawState {
    DrawState {
        cull,
        ..DrawState::default()
    }
}

/// A span shader that counts the fragments it is asked to shade.
struct Count(AtomicU64);

impl<V: Varying> SpanShader<V> for Count {
    fn fragment(&self, _: &Fragment<V>) -> Vec4 {
        self.0.fetch_add(1, Ordering::Relaxed);
        Vec4::ONE
    }
    fn span(&self, s: &Span<'_, V>) -> [[f32; LANES]; 4] {
        self.0
            .fetch_add(u64::from(s.live.count_ones()), Ordering::Relaxed);
        [[1.0; LANES]; 4]
    }
}

/// The draw's vertices in clip space, each with the varying `varying(i)`.
fn clip_vertices<V: Send>(
    d: &Draw,
    projection: Mat4,
    varying: impl Fn(usize) -> V + Sync,
) -> Vec<Vertex<V>> {
    let mvp = projection * d.modelview;
    d.positions
        .par_iter()
        .enumerate()
        .with_min_len(4096)
        .map(|(i, p)| Vertex {
            clip: mvp * p.extend(1.0),
            varying: varying(i),
        })
        .collect()
}

/// The draw's vertices and normals in eye space (the normals under the inverse transpose).
fn eye_points(d: &Draw) -> Vec<(Vec3, Vec3)> {
    let nm = illume::shade::normal_matrix(d.modelview);
    d.positions
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let n = d.normals.get(i).copied().unwrap_or(Vec3::Z);
            (
                (d.modelview * p.extend(1.0)).truncate(),
                (nm * n).normalize_or_zero(),
            )
        })
        .collect()
}

/// One lane group's inputs: eye positions and normals, structure of arrays.
type Group = ([[f32; LANES]; 3], [[f32; LANES]; 3]);

/// `eyes` in lane groups (a last partial group repeats the first point, as the vertex
/// kernel pads).
fn groups(eyes: &[(Vec3, Vec3)]) -> Vec<Group> {
    eyes.chunks(LANES)
        .map(|chunk| {
            let mut g: Group = ([[0.0; LANES]; 3], [[0.0; LANES]; 3]);
            for k in 0..LANES {
                let (p, n) = chunk.get(k).unwrap_or(&chunk[0]);
                for i in 0..3 {
                    g.0[i][k] = p[i];
                    g.1[i][k] = n[i];
                }
            }
            g
        })
        .collect()
}

/// `n` points (a whole number of lane groups) through the lane kernel on all cores, the
/// groups of `groups` cycled; inputs and outputs stay in the cache (the kernel's
/// arithmetic alone).
fn shade_points(kernel: &Specialised, groups: &[Group], n: u64) {
    if groups.is_empty() {
        return;
    }
    let count = n.div_ceil(LANES as u64) as usize;
    (0..count).into_par_iter().with_min_len(256).for_each(|i| {
        let (p, nrm) = &groups[i % groups.len()];
        std::hint::black_box(kernel.eval_lanes(p, nrm, Face::Front));
    });
}

/// One draw's vertex transform and triangle set-up (see the module's doc); the triangles
/// set up.
fn setup_pass(d: &Draw, projection: Mat4, w: u32, h: u32) -> usize {
    match &d.lit {
        None => setup_with(d, projection, w, h, |_| ()),
        Some(l) if l.phong => setup_with(d, projection, w, h, |i| {
            (d.positions[i], d.normals.get(i).copied().unwrap_or(Vec3::Z))
        }),
        Some(_) => setup_with(d, projection, w, h, |i| d.positions[i].extend(1.0)),
    }
}

fn setup_with<V: Varying + Send + Sync>(
    d: &Draw,
    projection: Mat4,
    w: u32,
    h: u32,
    varying: impl Fn(usize) -> V + Sync,
) -> usize {
    let verts = clip_vertices(d, projection, varying);
    illume::raster::set_up_only(w, h, d.cull, &verts, &d.triangles)
}

/// Clear colour and depth, write every pixel's colour and depth once, copy the frame out.
///
/// The write is a second clear (to another colour): the same bytes stored to the same
/// buffers on all cores, at the fastest rate illume stores them.
fn memory_pass(fb: &mut Framebuffer, out: &mut Vec<[u8; 4]>, background: Vec4) {
    fb.clear(background);
    fb.clear(Vec4::new(0.8, 0.4, 0.2, 1.0));
    fb.read_top_down(out);
    std::hint::black_box(out);
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scene(shading: &str, two_side: bool) -> Scene {
        let text = format!(
            "[output]\nwidth = 64\nheight = 48\n[light_model]\ntwo_side = {two_side}\n\
             [[light]]\nid = 0\n[[object]]\nmesh = {{ shape = \"sphere\" }}\nshading = \"{shading}\"\n\
             [camera]\neye = [0.0, 0.0, 4.0]\ncenter = [0.0, 0.0, 0.0]\n"
        );
        illume::scene::parse(&text, std::path::Path::new("limit.toml")).unwrap()
    }

    #[test]
    fn gouraud_shades_each_vertex_once_per_face() {
        let one = scene("smooth", false);
        let vertices = one.objects[0].mesh.positions.len() as u64;
        assert_eq!(floors(&one, 1).points, vertices);
        assert_eq!(floors(&scene("smooth", true), 1).points, 2 * vertices);
    }

    #[test]
    fn a_shadow_caster_hides_none_of_its_object() {
        // A Phong floor and sphere, with and without the sphere's shadow on the floor: the
        // flattened caster is drawn without depth, so the lit sphere drawn after it shades
        // the same fragments.
        let text = |shadow: &str| {
            format!(
                "[output]\nwidth = 64\nheight = 48\n[[light]]\nid = 0\nposition = [0.5, 4.0, 1.0, 1.0]\n\
                 [[object]]\nname = \"floor\"\nmesh = {{ shape = \"plane\", size = 6.0 }}\nshading = \"phong\"\n\
                 [[object]]\nmesh = {{ shape = \"sphere\" }}\ntransform = [{{ translate = [0.0, 1.0, 0.0] }}]\n\
                 shading = \"phong\"\n[camera]\neye = [0.0, 3.0, 5.0]\ncenter = [0.0, 0.5, 0.0]\n{shadow}"
            )
        };
        let parse =
            |t: String| illume::scene::parse(&t, std::path::Path::new("limit.toml")).unwrap();
        let plain = floors(&parse(text("")), 1).points;
        let shadowed = floors(
            &parse(text("[[shadow]]\nreceiver = \"floor\"\nlight = 0\n")),
            1,
        )
        .points;
        assert_eq!(shadowed, plain);
    }

    #[test]
    fn phong_shades_the_visible_fragments_in_whole_groups() {
        let s = scene("phong", false);
        let f = floors(&s, 1);
        assert_eq!(f.points % LANES as u64, 0);
        // The sphere of radius 1 at distance 4 covers a disc in the middle of the frame:
        // more than a few hundred pixels, fewer than the frame.
        assert!(f.points > 300 && f.points < 64 * 48, "{}", f.points);
        assert!(f.memory > 0.0 && f.arithmetic > 0.0 && f.setup > 0.0);
    }
}
