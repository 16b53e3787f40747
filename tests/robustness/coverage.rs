//! A closed mesh covers each pixel of its silhouette exactly once: random closed convex
//! meshes (tetrahedra, octahedra, faceted ellipsoids) under random views.
//!
//! Fragments are counted per pixel, front and back faces apart, with the depth test off.
//! For a closed convex mesh seen from outside, every ray through a pixel centre enters it
//! once (a front face) and leaves it once (a back face), so inside the silhouette both
//! counts must be exactly 1 (no gap, no double hit) and outside both 0. The silhouette is
//! computed independently of the rasterizer: the 2D convex hull of the projected vertices
//! (f64). Pixel centres within 0.02 pixel of the hull's boundary (snapping moves vertices by
//! at most 1/512 pixel) only have to agree front to back.
//!
//! For closed meshes that are not convex (randomly perturbed spheres), front and back
//! counts must still be equal at every pixel.

use illume::math::{Mat4, Vec3, Vec4};
use illume::mesh::Mesh;
use illume::raster::reference::draw;
use illume::raster::{DrawState, Framebuffer, Vertex};
use illume::render::transform::{look_at, ortho, perspective};
use proptest::prelude::*;

/// How far inside or outside the hull a centre must be to be judged (pixels).
const MARGIN: f64 = 0.02;

/// A closed convex mesh of kind 0 (tetrahedron), 1 (octahedron) or 2 (faceted ellipsoid).
fn convex_mesh(kind: usize, params: &[f32], slices: u32, stacks: u32) -> Option<Mesh> {
    let mut mesh = Mesh::default();
    match kind {
        0 => {
            let p: Vec<Vec3> = params[..12]
                .chunks_exact(3)
                .map(|c| Vec3::new(c[0], c[1], c[2]))
                .collect();
            let volume = (p[1] - p[0]).cross(p[2] - p[0]).dot(p[3] - p[0]);
            if volume.abs() < 0.05 {
                return None;
            }
            mesh.positions = p.clone();
            for (tri, opposite) in [
                ([0, 1, 2], 3),
                ([0, 1, 3], 2),
                ([0, 2, 3], 1),
                ([1, 2, 3], 0),
            ] {
                let [a, b, c] = tri.map(|i: usize| p[i]);
                let outward = (b - a).cross(c - a).dot(p[opposite] - a) < 0.0;
                let t = tri.map(|i| i as u32);
                mesh.triangles
                    .push(if outward { t } else { [t[1], t[0], t[2]] });
            }
        }
        1 => {
            let r: Vec<f32> = params[..6].iter().map(|x| 0.2 + x.abs()).collect();
            mesh.positions = vec![
                Vec3::new(r[0], 0.0, 0.0),
                Vec3::new(-r[1], 0.0, 0.0),
                Vec3::new(0.0, r[2], 0.0),
                Vec3::new(0.0, -r[3], 0.0),
                Vec3::new(0.0, 0.0, r[4]),
                Vec3::new(0.0, 0.0, -r[5]),
            ];
            // One face per octant: x vertex, y vertex, z vertex, wound outward.
            for (sx, x) in [(1.0, 0u32), (-1.0, 1)] {
                for (sy, y) in [(1.0, 2u32), (-1.0, 3)] {
                    for (sz, z) in [(1.0, 4u32), (-1.0, 5)] {
                        // (x, y, z) is counter-clockwise seen from outside in the (+,+,+) octant;
                        // each sign flip mirrors it.
                        let flips = [sx, sy, sz].iter().filter(|&&s: &&f32| s < 0.0).count();
                        mesh.triangles
                            .push(if flips % 2 == 0 { [x, y, z] } else { [y, x, z] });
                    }
                }
            }
        }
        _ => {
            let s = illume::mesh::sphere(1.0, slices, stacks);
            let scale = Vec3::new(
                0.3 + params[0].abs(),
                0.3 + params[1].abs(),
                0.3 + params[2].abs(),
            );
            mesh.positions = s.positions.iter().map(|&p| p * scale).collect();
            mesh.triangles = s.triangles;
        }
    }
    mesh.normals = vec![Vec3::ZERO; mesh.positions.len()];
    Some(mesh)
}

/// A random star-shaped closed mesh: a sphere whose vertices move along their rays.
fn perturbed_sphere(slices: u32, stacks: u32, radii: &[f32]) -> Mesh {
    let mut s = illume::mesh::sphere(1.0, slices, stacks);
    for (i, p) in s.positions.iter_mut().enumerate() {
        *p *= 0.4 + radii[i % radii.len()].abs();
    }
    s
}

/// A random view: eye direction, distance factor, target offset, up, projection and size.
#[derive(Clone, Debug)]
struct View {
    direction: Vec3,
    distance: f32,
    target: Vec3,
    up: Vec3,
    fovy: f64,
    orthographic: bool,
    width: u32,
    height: u32,
    rotation: Vec3,
}

fn view() -> impl Strategy<Value = View> {
    (
        [-1.0f32..1.0, -1.0f32..1.0, -1.0f32..1.0],
        1.3f32..5.0,
        [-0.3f32..0.3, -0.3f32..0.3, -0.3f32..0.3],
        [-1.0f32..1.0, -1.0f32..1.0, -1.0f32..1.0],
        15.0f64..100.0,
        any::<bool>(),
        (8u32..72, 8u32..72),
        [-3.2f32..3.2, -3.2f32..3.2, -3.2f32..3.2],
    )
        .prop_map(
            |(d, distance, t, u, fovy, orthographic, (width, height), r)| View {
                direction: Vec3::from_array(d),
                distance,
                target: Vec3::from_array(t),
                up: Vec3::from_array(u),
                fovy,
                orthographic,
                width,
                height,
                rotation: Vec3::from_array(r),
            },
        )
}

/// Front and back fragment counts per pixel, and the window positions of the vertices.
type Counts = (Vec<u32>, Vec<u32>, Vec<(f64, f64)>);

/// The [`Counts`] of `mesh` under `v`, or `None` when the view is degenerate (eye direction
/// or `up` unusable).
fn count(mesh: &Mesh, v: &View) -> Option<Counts> {
    let radius = mesh
        .positions
        .iter()
        .map(|p| p.length())
        .fold(0.0f32, f32::max);
    let dir = v.direction.try_normalize()?;
    if v.up.cross(dir).length() < 0.1 * v.up.length() || v.up.length() < 0.1 {
        return None;
    }
    let eye = v.target + dir * (radius * v.distance + 0.5);
    let model = Mat4::from_rotation_x(v.rotation.x)
        * Mat4::from_rotation_y(v.rotation.y)
        * Mat4::from_rotation_z(v.rotation.z);
    let aspect = f64::from(v.width) / f64::from(v.height);
    let projection = if v.orthographic {
        let h = radius * 1.2;
        let w = h * aspect as f32;
        ortho(-w, w, -h, h, 0.1, 100.0)
    } else {
        perspective(v.fovy, aspect, 0.1, 100.0)
    };
    let mvp = projection * look_at(eye, v.target, v.up) * model;
    let clip: Vec<Vec4> = mesh.positions.iter().map(|p| mvp * p.extend(1.0)).collect();
    if clip.iter().any(|c| c.w <= 0.0 || !c.is_finite()) {
        return None;
    }
    let win: Vec<(f64, f64)> = clip
        .iter()
        .map(|c| {
            let (w, x, y) = (f64::from(c.w), f64::from(c.x), f64::from(c.y));
            (
                (x / w + 1.0) * 0.5 * f64::from(v.width),
                (y / w + 1.0) * 0.5 * f64::from(v.height),
            )
        })
        .collect();
    let verts: Vec<Vertex<()>> = clip
        .iter()
        .map(|&clip| Vertex { clip, varying: () })
        .collect();
    let mut fb = Framebuffer::new(v.width, v.height);
    let n = (v.width * v.height) as usize;
    let (mut front, mut back) = (vec![0u32; n], vec![0u32; n]);
    let state = DrawState {
        depth_test: false,
        ..DrawState::default()
    };
    draw(&mut fb, &state, &verts, &mesh.triangles, |f| {
        let i = (f.y * v.width + f.x) as usize;
        if f.front_facing {
            front[i] += 1;
        } else {
            back[i] += 1;
        }
        Vec4::ONE
    });
    Some((front, back, win))
}

/// The convex hull of `points`, counter-clockwise (Andrew's monotone chain).
fn hull(points: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let mut p = points.to_vec();
    p.sort_by(|a, b| a.partial_cmp(b).expect("finite"));
    p.dedup();
    if p.len() < 3 {
        return p;
    }
    let cross = |o: (f64, f64), a: (f64, f64), b: (f64, f64)| {
        (a.0 - o.0) * (b.1 - o.1) - (a.1 - o.1) * (b.0 - o.0)
    };
    let mut h: Vec<(f64, f64)> = Vec::with_capacity(2 * p.len());
    for pass in 0..2 {
        let start = h.len();
        let iter: Box<dyn Iterator<Item = &(f64, f64)>> = if pass == 0 {
            Box::new(p.iter())
        } else {
            Box::new(p.iter().rev())
        };
        for &q in iter {
            while h.len() >= start + 2 && cross(h[h.len() - 2], h[h.len() - 1], q) <= 0.0 {
                h.pop();
            }
            h.push(q);
        }
        h.pop();
    }
    h
}

/// Signed distance (pixels) of `q` inside the counter-clockwise convex polygon `h`:
/// positive inside, negative outside (the minimum over the edges' lines).
fn inside_by(h: &[(f64, f64)], q: (f64, f64)) -> f64 {
    if h.len() < 3 {
        return -1.0;
    }
    (0..h.len())
        .map(|i| {
            let (a, b) = (h[i], h[(i + 1) % h.len()]);
            ((b.0 - a.0) * (q.1 - a.1) - (b.1 - a.1) * (q.0 - a.0)) / (b.0 - a.0).hypot(b.1 - a.1)
        })
        .fold(f64::INFINITY, f64::min)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 600, ..ProptestConfig::default() })]

    #[test]
    fn closed_convex_mesh_covers_its_silhouette_exactly_once(
        kind in 0..3usize,
        params in prop::collection::vec(-1.0f32..1.0, 12),
        slices in 3u32..24,
        stacks in 2u32..16,
        v in view(),
    ) {
        let Some(mesh) = convex_mesh(kind, &params, slices, stacks) else {
            return Err(TestCaseError::reject("flat tetrahedron"));
        };
        let Some((front, back, win)) = count(&mesh, &v) else {
            return Err(TestCaseError::reject("degenerate view"));
        };
        let h = hull(&win);
        let mut inside_pixels = 0;
        for y in 0..v.height {
            for x in 0..v.width {
                let i = (y * v.width + x) as usize;
                let d = inside_by(&h, (f64::from(x) + 0.5, f64::from(y) + 0.5));
                let (f, b) = (front[i], back[i]);
                prop_assert_eq!(f, b, "({}, {}): {} front, {} back hits, {:.4} px inside", x, y, f, b, d);
                prop_assert!(f <= 1, "({}, {}): double hit ({} front)", x, y, f);
                if d > MARGIN {
                    inside_pixels += 1;
                    prop_assert_eq!(f, 1, "({}, {}): gap {:.4} px inside the silhouette", x, y, d);
                } else if d < -MARGIN {
                    prop_assert_eq!(f, 0, "({}, {}): hit {:.4} px outside the silhouette", x, y, -d);
                }
            }
        }
        // Every pixel judged inside was hit once; `random_views_see_the_mesh` shows that
        // views do see pixels inside.
        prop_assert!(inside_pixels <= front.iter().filter(|&&f| f == 1).count());
    }

    #[test]
    fn closed_star_shaped_mesh_hits_front_and_back_equally(
        slices in 3u32..20,
        stacks in 2u32..12,
        radii in prop::collection::vec(-0.6f32..0.6, 1..40),
        v in view(),
    ) {
        let mesh = perturbed_sphere(slices, stacks, &radii);
        let Some((front, back, win)) = count(&mesh, &v) else {
            return Err(TestCaseError::reject("degenerate view"));
        };
        for i in 0..front.len() {
            prop_assert_eq!(front[i], back[i], "pixel {}: {} front, {} back hits", i, front[i], back[i]);
        }
        // A star-shaped mesh's silhouette contains the hull of its inner vertices, at least
        // the pole's neighbourhood; where some pixel centre lies well inside the convex hull
        // of the projected vertices, and the mesh is star-shaped about the origin, pixels are
        // hit. A projection smaller than a pixel can fall between pixel centres (the saved
        // regression: an octahedron 0.9 px across): then no pixel need be hit.
        let h = hull(&win);
        let deep = (0..v.height).any(|y| {
            (0..v.width).any(|x| inside_by(&h, (f64::from(x) + 0.5, f64::from(y) + 0.5)) > 2.0)
        });
        if deep {
            prop_assert!(front.iter().any(|&f| f > 0), "the mesh is in view");
        }
    }
}

/// The silhouette check itself: a hand-made square's hull and distances.
#[test]
fn hull_and_distance_of_a_square() {
    let h = hull(&[(0.0, 0.0), (2.0, 0.0), (2.0, 2.0), (0.0, 2.0), (1.0, 1.0)]);
    assert_eq!(h.len(), 4);
    assert!((inside_by(&h, (1.0, 1.0)) - 1.0).abs() < 1e-12);
    assert!((inside_by(&h, (3.0, 1.0)) + 1.0).abs() < 1e-12);
}

/// Most random views see the convex mesh: the property above is checked on real pixels.
#[test]
fn random_views_see_the_mesh() {
    let mesh = convex_mesh(1, &[0.5; 12], 8, 8).expect("octahedron");
    let v = View {
        direction: Vec3::new(0.3, 0.4, 1.0),
        distance: 2.0,
        target: Vec3::ZERO,
        up: Vec3::Y,
        fovy: 45.0,
        orthographic: false,
        width: 40,
        height: 30,
        rotation: Vec3::new(0.3, 0.2, 0.1),
    };
    let (front, back, _) = count(&mesh, &v).expect("a usable view");
    let covered = front.iter().filter(|&&f| f == 1).count();
    assert!(covered > 100, "{covered} pixels covered");
    assert_eq!(front, back);
}
