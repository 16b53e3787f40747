//! Drives the rasterizer for one shading variant, capturing every pixel's unrounded colour.
//!
//! The vertex stage is illume-render's and illume-shade's (the same matrices, normal
//! matrix and `GL_NORMALIZE`); the rasterizer is `illume_raster::reference::draw`, so coverage is
//! identical for every variant and the errors measured are pure shading errors. The
//! fragment callback computes the variant's colour and records it (clamped to [0, 1],
//! before the framebuffer rounds it to 8 bits) in a [`Capture`].

use std::borrow::Cow;
use std::sync::Arc;

use super::approx::{Approximations, PowApprox, RsqrtApprox, eval_approx};
use illume::material::{Face, Lighting, SpecularModel};
use illume::math::{Mat4, Vec3, Vec4};
use illume::mesh::Mesh;
use illume::raster::{CullFace, DrawState, Framebuffer, Vertex};
use illume::render::transform;
use illume::scene::{LightSpace, Scene};
use illume::shade::{NormalSource, eye_point, normal_matrix, renormalize, transform_normal};

/// One object ready to draw: eye-space lighting with its materials applied, matrices, mesh.
#[derive(Clone, Debug)]
pub struct Prepared {
    mesh: Arc<Mesh>,
    modelview: Mat4,
    projection: Mat4,
    normalize: bool,
    cull: CullFace,
    /// `None` for an unlit object (drawn in this colour).
    lighting: Option<Lighting>,
    unlit: Vec4,
}

/// A scene ready to draw many times.
#[derive(Clone, Debug)]
pub struct PreparedScene {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    background: Vec4,
    objects: Vec<Prepared>,
    /// Triangles over all objects.
    pub triangles: usize,
}

impl PreparedScene {
    /// The scene's matrices and lights, as illume-render sets them up (shadows are not drawn).
    pub fn new(scene: &Scene) -> PreparedScene {
        let (w, h) = (scene.output.width, scene.output.height);
        let c = &scene.camera;
        let projection = transform::projection(&c.projection, w, h);
        let view = transform::look_at(c.eye, c.center, c.up);
        let objects: Vec<Mat4> = scene
            .objects
            .iter()
            .map(|o| transform::object_matrix(&o.transform))
            .collect();
        let mut base = Lighting::new(scene.light_model, Default::default(), Default::default());
        let mut lights: Vec<_> = scene.lights.iter().filter(|l| l.enabled).collect();
        lights.sort_by_key(|l| l.id);
        for l in lights {
            let mv = match l.frame {
                LightSpace::Eye => Mat4::IDENTITY,
                LightSpace::World => view,
                LightSpace::Object(i) => view * objects[i],
            };
            base.add_light(&l.light, mv);
        }
        let prepared = scene
            .objects
            .iter()
            .zip(&objects)
            .map(|(o, m)| {
                let mesh = match o.normals {
                    NormalSource::Mesh => Arc::clone(&o.mesh),
                    NormalSource::Face => Arc::new(o.mesh.with_face_normals()),
                };
                let lighting = o.lighting.then(|| {
                    let mut l = base.clone();
                    let (front, back) = match o.color {
                        Some(color) => (
                            o.material.with_color(o.color_material, color),
                            o.back_material.with_color(o.color_material, color),
                        ),
                        None => (o.material, o.back_material),
                    };
                    l.front = front;
                    l.back = back;
                    l
                });
                Prepared {
                    mesh,
                    modelview: view * *m,
                    projection,
                    normalize: o.normalize,
                    cull: o.cull,
                    lighting,
                    unlit: o.color.unwrap_or(o.material.diffuse),
                }
            })
            .collect::<Vec<_>>();
        let triangles = prepared.iter().map(|p| p.mesh.triangles.len()).sum();
        PreparedScene {
            width: w,
            height: h,
            background: scene.output.background,
            objects: prepared,
            triangles,
        }
    }
}

/// Where lighting is evaluated.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interp {
    /// Per vertex, the provoking (last) vertex's colour over the triangle.
    Flat,
    /// Per vertex, colours interpolated.
    Gouraud,
    /// Per pixel, position and normal interpolated, the normal renormalised.
    Phong,
}

/// Arithmetic of the lighting equation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Precision {
    /// `Lighting::eval` (or `eval_approx` with approximations).
    F32,
    /// `Lighting::eval_f64` on the widened f32 varyings: the reference.
    F64,
}

/// One way of shading a scene.
#[derive(Clone, Debug, PartialEq)]
pub struct Shading {
    /// Flat, Gouraud or phong.
    pub interp: Interp,
    /// f32 or f64 lighting.
    pub precision: Precision,
    /// `pow` approximation (f32 only).
    pub pow: PowApprox,
    /// `1/sqrt` approximation (f32 only; also the per-pixel renormalisation).
    pub rsqrt: RsqrtApprox,
    /// GL's half vector or the seed's reflection vector.
    pub specular: SpecularModel,
    /// Multiplies every material's shininess (the exponent fitted for the reflection term).
    pub shininess_scale: f32,
    /// Overrides the light model's `local_viewer`.
    pub local_viewer: Option<bool>,
    /// Evaluate through `eval_approx` even when every choice is exact (the like-for-like
    /// baseline of the approximations' timings).
    pub generic: bool,
}

impl Shading {
    /// Phong, f32, exact: `Lighting::eval` per pixel.
    pub fn phong() -> Shading {
        Shading {
            interp: Interp::Phong,
            precision: Precision::F32,
            pow: PowApprox::Exact,
            rsqrt: RsqrtApprox::Exact,
            specular: SpecularModel::HalfVector,
            shininess_scale: 1.0,
            local_viewer: None,
            generic: false,
        }
    }

    /// The reference: phong, f64, exact.
    pub fn reference() -> Shading {
        Shading {
            precision: Precision::F64,
            ..Shading::phong()
        }
    }

    fn is_exact(&self) -> bool {
        self.pow == PowApprox::Exact && self.rsqrt == RsqrtApprox::Exact
    }
}

/// A drawn frame: the 8-bit framebuffer and each covered pixel's unrounded colour.
#[derive(Clone, Debug)]
pub struct Capture {
    /// The framebuffer (GL order, row 0 at the bottom).
    pub fb: Framebuffer,
    /// RGB in [0, 1] per pixel (GL order), as the shader returned it, before rounding.
    pub color: Vec<[f64; 3]>,
    /// Whether a lit or unlit fragment was stored at the pixel.
    pub covered: Vec<bool>,
}

fn clamp01(c: Vec4) -> [f64; 3] {
    let f = |x: f32| f64::from(x.clamp(0.0, 1.0));
    [f(c.x), f(c.y), f(c.z)]
}

/// Draws `scene` with `shading`, recording the unrounded colour of every stored fragment.
pub fn draw(scene: &PreparedScene, shading: &Shading) -> Capture {
    let mut fb = Framebuffer::new(scene.width, scene.height);
    fb.clear(scene.background);
    let n = (scene.width * scene.height) as usize;
    let mut color = vec![clamp01(scene.background); n];
    let mut covered = vec![false; n];
    let w = scene.width as usize;
    for o in &scene.objects {
        let mut record = |x: u32, y: u32, c: [f64; 3]| {
            let i = y as usize * w + x as usize;
            color[i] = c;
            covered[i] = true;
        };
        draw_object(&mut fb, o, shading, &mut record);
    }
    Capture { fb, color, covered }
}

fn draw_object(
    fb: &mut Framebuffer,
    o: &Prepared,
    shading: &Shading,
    record: &mut impl FnMut(u32, u32, [f64; 3]),
) {
    let state = DrawState {
        cull: o.cull,
        ..DrawState::default()
    };
    let mesh = &o.mesh;
    let mvp = o.projection * o.modelview;
    let clip: Vec<Vec4> = mesh.positions.iter().map(|p| mvp * p.extend(1.0)).collect();
    let tris = &mesh.triangles;
    let Some(base) = &o.lighting else {
        let verts: Vec<Vertex<()>> = clip
            .iter()
            .map(|&c| Vertex {
                clip: c,
                varying: (),
            })
            .collect();
        illume::raster::reference::draw(fb, &state, &verts, tris, |f| {
            record(f.x, f.y, clamp01(o.unlit));
            o.unlit
        });
        return;
    };
    let lighting: Cow<'_, Lighting> = if shading.specular == base.specular_model
        && shading.shininess_scale == 1.0
        && shading.local_viewer.is_none()
    {
        Cow::Borrowed(base)
    } else {
        let mut l = base.clone();
        l.specular_model = shading.specular;
        l.front.shininess = (l.front.shininess * shading.shininess_scale).clamp(0.0, 128.0);
        l.back.shininess = (l.back.shininess * shading.shininess_scale).clamp(0.0, 128.0);
        if let Some(lv) = shading.local_viewer {
            l.model.local_viewer = lv;
        }
        Cow::Owned(l)
    };
    let lighting = &*lighting;
    let approx = Approximations::for_lighting(lighting, shading.pow, shading.rsqrt);
    let exact = shading.is_exact() && !shading.generic;
    let nm = normal_matrix(o.modelview);
    let eye: Vec<(Vec3, Vec3)> = (0..mesh.positions.len())
        .map(|i| {
            let p = mesh.positions[i];
            let n = mesh.normals.get(i).copied().unwrap_or(Vec3::ZERO);
            (
                eye_point(o.modelview * p.extend(1.0)),
                transform_normal(nm, n, o.normalize),
            )
        })
        .collect();
    let face = |front: bool| if front { Face::Front } else { Face::Back };
    match (shading.interp, shading.precision) {
        (Interp::Phong, Precision::F64) => {
            let verts = vertices(&clip, &eye);
            illume::raster::reference::draw(fb, &state, &verts, tris, |f| {
                let (p, n) = f.varying;
                let n = illume::math::f64::normalize_or_zero(n.as_dvec3());
                let c = lighting
                    .eval_f64(p.as_dvec3(), n, face(f.front_facing))
                    .color();
                // Record the f64 colour itself (already in [0, 1]), not its f32 rounding.
                record(f.x, f.y, [c.x, c.y, c.z]);
                c.as_vec4()
            });
        }
        (Interp::Phong, Precision::F32) => {
            let verts = vertices(&clip, &eye);
            illume::raster::reference::draw(fb, &state, &verts, tris, |f| {
                let (p, n) = f.varying;
                let c = if exact {
                    lighting.eval(p, renormalize(n), face(f.front_facing))
                } else {
                    eval_approx(
                        lighting,
                        p,
                        approx.normalize_or_zero(n),
                        face(f.front_facing),
                        &approx,
                    )
                };
                let c = c.color();
                record(f.x, f.y, clamp01(c));
                c
            });
        }
        (interp, precision) => {
            let flat = interp == Interp::Flat;
            let lit = |p: Vec3, n: Vec3, face: Face| -> Vec4 {
                if precision == Precision::F64 {
                    let c = lighting.eval_f64(p.as_dvec3(), n.as_dvec3(), face);
                    (c.primary + c.secondary).as_vec4()
                } else {
                    let c = if exact {
                        lighting.eval(p, n, face)
                    } else {
                        eval_approx(lighting, p, n, face, &approx)
                    };
                    c.primary + c.secondary
                }
            };
            let verts: Vec<Vertex<(Vec4, Vec4)>> = eye
                .iter()
                .zip(&clip)
                .map(|(&(p, n), &c)| {
                    let front = lit(p, n, Face::Front);
                    let back = if lighting.model.two_side {
                        lit(p, n, Face::Back)
                    } else {
                        front
                    };
                    Vertex {
                        clip: c,
                        varying: (front, back),
                    }
                })
                .collect();
            illume::raster::reference::draw(fb, &state, &verts, tris, |f| {
                let (front, back) = if flat { f.provoking } else { f.varying };
                let c = if f.front_facing { front } else { back };
                record(f.x, f.y, clamp01(c));
                c
            });
        }
    }
}

fn vertices(clip: &[Vec4], eye: &[(Vec3, Vec3)]) -> Vec<Vertex<(Vec3, Vec3)>> {
    clip.iter()
        .zip(eye)
        .map(|(&c, &e)| Vertex {
            clip: c,
            varying: e,
        })
        .collect()
}
