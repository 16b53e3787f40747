//! The world view: the scene seen from outside (the eye and its frustum, each light where
//! it is, the object as a wireframe) and, at the surface point under the mouse, the
//! vectors of the lighting equation `n`, `l`, `v`, `h` and `r`.
//!
//! Everything is in world coordinates; the page projects it with its own outside camera.

use illume_math::{Mat4, Vec3, Vec4};
use illume_render::transform;
use illume_scene::{Projection, Transform};
use serde::Serialize;

use crate::state::{FLOOR_SIZE, FLOOR_Y, LightFrame, Model, State};

/// One light as the world view draws it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct WorldLight {
    /// 0..=7.
    pub id: u8,
    /// World position (w = 1) or direction towards the light (w = 0), `[x, y, z, w]`.
    pub position: [f32; 4],
    /// The spot cone's axis in world space, with its half angle in degrees (`None`:
    /// cutoff 180).
    pub spot: Option<([f32; 3], f32)>,
    /// The light's diffuse colour (to colour its marker).
    pub color: [f32; 3],
}

/// The scene from outside, in world coordinates.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct WorldView {
    /// `gluLookAt`'s eye.
    pub eye: [f32; 3],
    /// `gluLookAt`'s centre.
    pub center: [f32; 3],
    /// The frustum's corners at the near plane and at the far end drawn (the centre's
    /// distance times 1.5, not the far plane), each in the order bottom-left,
    /// bottom-right, top-right, top-left.
    pub frustum: [[[f32; 3]; 4]; 2],
    /// The enabled lights.
    pub lights: Vec<WorldLight>,
    /// The object's edges, a coarse copy of its mesh: pairs of points.
    pub edges: Vec<[[f32; 3]; 2]>,
    /// The floor's corners (empty without a floor).
    pub floor: Vec<[f32; 3]>,
}

/// The vectors of the lighting equation at the surface point under a pixel.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Probe {
    /// The point, world coordinates.
    pub point: [f32; 3],
    /// Which surface: `object` or `floor`.
    pub surface: &'static str,
    /// The unit normal (the mesh's interpolated normal, or the face's with face normals).
    pub n: [f32; 3],
    /// The unit vector to the viewer: `normalize(eye - p)` with a local viewer, else the
    /// direction opposite the view axis (GL's infinite viewer, `(0, 0, 1)` in eye space).
    pub v: [f32; 3],
    /// Per enabled light: `l` (to the light), `h = normalize(l + v)`,
    /// `r = 2 (l.n) n - l`, and the dots `n.l`, `n.h`, `r.v`.
    pub lights: Vec<ProbeLight>,
}

/// One light's vectors at a probed point.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ProbeLight {
    /// 0..=7.
    pub id: u8,
    /// The light's position, for the line from the light (w = 0: far along `l`).
    pub from: [f32; 3],
    /// Unit vector to the light.
    pub l: [f32; 3],
    /// The half-way vector.
    pub h: [f32; 3],
    /// The reflection of `l` about `n`.
    pub r: [f32; 3],
    /// `n.l`.
    pub n_dot_l: f32,
    /// `n.h`.
    pub n_dot_h: f32,
    /// `r.v`.
    pub r_dot_v: f32,
}

fn view_matrix(s: &State) -> Mat4 {
    transform::look_at(Vec3::from(s.eye), Vec3::from(s.center), Vec3::Y)
}

fn object_matrix(s: &State) -> Mat4 {
    transform::object_matrix(&[
        Transform::Translate(Vec3::from(s.translate)),
        Transform::Rotate {
            angle: s.rotate,
            axis: Vec3::Y,
        },
    ])
}

/// The matrix that takes a light's `glLightfv` coordinates to world coordinates.
fn light_to_world(s: &State) -> Mat4 {
    match s.frame {
        LightFrame::Eye => view_matrix(s).inverse(),
        LightFrame::World => Mat4::IDENTITY,
        LightFrame::Object => object_matrix(s),
    }
}

fn world_lights(s: &State) -> Vec<WorldLight> {
    let m = light_to_world(s);
    (0..8u8)
        .filter(|&i| s.lights[usize::from(i)].enabled)
        .map(|id| {
            let l = &s.lights[usize::from(id)];
            let p = m * Vec4::from(l.position);
            let position = if p.w != 0.0 {
                (p.truncate() / p.w).extend(1.0)
            } else {
                p.truncate().normalize_or_zero().extend(0.0)
            };
            let spot = (l.spot_cutoff != 180.0 && p.w != 0.0).then(|| {
                let d = m.transform_vector3(Vec3::from(l.spot_direction));
                (d.normalize_or_zero().to_array(), l.spot_cutoff)
            });
            WorldLight {
                id,
                position: position.to_array(),
                spot,
                color: [l.diffuse[0], l.diffuse[1], l.diffuse[2]],
            }
        })
        .collect()
}

/// The object's mesh at a coarse tessellation (for the wireframe), object space.
fn coarse_mesh(s: &State) -> illume_mesh::Mesh {
    match s.model {
        Model::Teapot => illume_mesh::teapot(1.0, 3),
        Model::Sphere => illume_mesh::sphere(1.0, 12, 6),
        Model::Torus => illume_mesh::torus(0.3, 0.7, 6, 12),
        Model::Cube => illume_mesh::cube(1.5),
    }
}

/// The world view of `s`.
pub fn world_view(s: &State) -> WorldView {
    let eye = Vec3::from(s.eye);
    let center = Vec3::from(s.center);
    let forward = (center - eye).normalize_or_zero();
    let right = forward.cross(Vec3::Y).normalize_or_zero();
    let up = right.cross(forward);
    let aspect = s.width as f32 / s.height as f32;
    let tan = (s.fovy.to_radians() / 2.0).tan();
    let corners = |d: f32| {
        let (hh, hw) = (d * tan, d * tan * aspect);
        let c = eye + forward * d;
        [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
            .map(|(x, y)| (c + right * (x * hw) + up * (y * hh)).to_array())
    };
    let far = (center - eye).length() * 1.5;
    let m = object_matrix(s);
    let mesh = coarse_mesh(s);
    let mut seen = std::collections::HashSet::new();
    let mut edges = Vec::new();
    for t in &mesh.triangles {
        for (a, b) in [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])] {
            let (pa, pb) = (mesh.positions[a as usize], mesh.positions[b as usize]);
            let key = |p: Vec3| p.to_array().map(f32::to_bits);
            let (ka, kb) = (key(pa), key(pb));
            if ka == kb || !seen.insert(if ka < kb { (ka, kb) } else { (kb, ka) }) {
                continue;
            }
            edges.push([
                m.transform_point3(pa).to_array(),
                m.transform_point3(pb).to_array(),
            ]);
        }
    }
    let half = FLOOR_SIZE / 2.0;
    let floor = if s.floor {
        [(-half, -half), (half, -half), (half, half), (-half, half)]
            .map(|(x, z)| [x, FLOOR_Y, z])
            .to_vec()
    } else {
        Vec::new()
    };
    WorldView {
        eye: s.eye,
        center: s.center,
        frustum: [corners(s.near), corners(far)],
        lights: world_lights(s),
        edges,
        floor,
    }
}

/// Möller-Trumbore: the ray's parameter and barycentrics `(t, u, v)` at triangle `abc`.
fn intersect(o: Vec3, d: Vec3, a: Vec3, b: Vec3, c: Vec3) -> Option<(f32, f32, f32)> {
    let (e1, e2) = (b - a, c - a);
    let p = d.cross(e2);
    let det = e1.dot(p);
    if det.abs() < 1e-12 {
        return None;
    }
    let inv = 1.0 / det;
    let s = o - a;
    let u = s.dot(p) * inv;
    if !(0.0..=1.0).contains(&u) {
        return None;
    }
    let q = s.cross(e1);
    let v = d.dot(q) * inv;
    if v < 0.0 || u + v > 1.0 {
        return None;
    }
    let t = e2.dot(q) * inv;
    (t > 0.0).then_some((t, u, v))
}

/// The surface point under the pixel centre `(x, y)` of the camera view (row 0 at the
/// top) and the lighting vectors there, or `None` when the pixel shows the background.
pub fn probe(s: &State, x: f64, y: f64) -> Option<Probe> {
    let projection = transform::projection(
        &Projection::Perspective {
            fovy: s.fovy,
            near: s.near,
            far: s.far,
        },
        s.width,
        s.height,
    );
    let view = view_matrix(s);
    let inverse = (projection * view).inverse();
    let ndc_x = (2.0 * x / f64::from(s.width) - 1.0) as f32;
    let ndc_y = (1.0 - 2.0 * y / f64::from(s.height)) as f32;
    let near = inverse.project_point3(Vec3::new(ndc_x, ndc_y, -1.0));
    let far = inverse.project_point3(Vec3::new(ndc_x, ndc_y, 1.0));
    let dir = (far - near).normalize_or_zero();
    let m = object_matrix(s);
    let normal_matrix = m.inverse().transpose();
    let mesh = s.shape().mesh();
    let mut best: Option<(f32, Vec3, &'static str)> = None;
    for t in &mesh.triangles {
        let [a, b, c] = t.map(|i| m.transform_point3(mesh.positions[i as usize]));
        if let Some((dist, u, v)) = intersect(near, dir, a, b, c)
            && best.is_none_or(|(bd, _, _)| dist < bd)
        {
            let n = if s.face_normals || mesh.normals.is_empty() {
                (b - a).cross(c - a)
            } else {
                let [na, nb, nc] = t.map(|i| mesh.normals[i as usize]);
                normal_matrix.transform_vector3(na * (1.0 - u - v) + nb * u + nc * v)
            };
            best = Some((dist, n.normalize_or_zero(), "object"));
        }
    }
    if s.floor && dir.y.abs() > 1e-9 {
        let dist = (FLOOR_Y - near.y) / dir.y;
        let p = near + dir * dist;
        let half = FLOOR_SIZE / 2.0;
        if dist > 0.0
            && p.x.abs() <= half
            && p.z.abs() <= half
            && best.is_none_or(|(bd, _, _)| dist < bd)
        {
            best = Some((dist, Vec3::Y, "floor"));
        }
    }
    let (dist, n, surface) = best?;
    let point = near + dir * dist;
    let eye = Vec3::from(s.eye);
    let v = if s.local_viewer {
        (eye - point).normalize_or_zero()
    } else {
        (eye - Vec3::from(s.center)).normalize_or_zero()
    };
    let lights = world_lights(s)
        .into_iter()
        .map(|wl| {
            let p = Vec4::from(wl.position);
            let (l, from) = if p.w != 0.0 {
                ((p.truncate() - point).normalize_or_zero(), p.truncate())
            } else {
                let l = p.truncate().normalize_or_zero();
                (l, point + l * 3.0)
            };
            let h = (l + v).normalize_or_zero();
            let r = 2.0 * l.dot(n) * n - l;
            ProbeLight {
                id: wl.id,
                from: from.to_array(),
                l: l.to_array(),
                h: h.to_array(),
                r: r.to_array(),
                n_dot_l: n.dot(l),
                n_dot_h: n.dot(h),
                r_dot_v: r.dot(v),
            }
        })
        .collect();
    Some(Probe {
        point: point.to_array(),
        surface,
        n: n.to_array(),
        v: v.to_array(),
        lights,
    })
}
