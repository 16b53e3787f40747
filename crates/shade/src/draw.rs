//! One draw of a surface: the vertex stage into a [`Scratch`], then the rasterizer with
//! the span shader of its shade model and kernel.

use illume_material::{Face, Specialised};
use illume_math::{Vec3, Vec4};
use illume_mesh::Mesh;
use illume_raster::{Bins, DrawState, Fragment, Framebuffer, Vertex};
use rayon::prelude::*;

use crate::shaders::{Constant, Eval, PhongLanes, Smooth, SmoothTwoSided, lit_lanes};
use crate::{
    Coloring, Kernel, NormalSource, ShadeModel, Surface, Tracked, eye_vertex, face_of,
    normal_matrix, renormalize,
};

/// Vertices per parallel task of the vertex stage.
pub(crate) const VERTEX_CHUNK: usize = 2048;

/// The memory [`draw`] works in, kept between draws: the face-normal copy of a mesh,
/// the vertex stage's outputs (clip positions, eye-space points, lit colours, the
/// rasterizer's vertices), the specialised lighting and the rasterizer's [`Bins`] for
/// each varying.
///
/// A draw allocates nothing once these have grown to the size of the largest draw so
/// far: a program that draws the same frame again through one `Scratch` allocates
/// nothing in illume-shade or illume-raster. It holds no pixels and no state that
/// changes a result: any `Scratch` gives the same bytes as a new one.
#[derive(Debug, Default)]
pub struct Scratch {
    pub(crate) face: Mesh,
    pub(crate) clip: Vec<Vec4>,
    pub(crate) eyes: Vec<(Vec3, Vec3)>,
    pub(crate) front: Vec<Vec4>,
    pub(crate) back: Vec<Vec4>,
    pub(crate) unlit: Vec<Vertex<()>>,
    pub(crate) smooth: Vec<Vertex<Vec4>>,
    pub(crate) two_sided: Vec<Vertex<(Vec4, Vec4)>>,
    pub(crate) phong: Vec<Vertex<(Vec3, Vec3)>>,
    /// The tracked colours of the face-normal copy's vertices.
    pub(crate) face_colors: Vec<Vec4>,
    pub(crate) phong_tracked: Vec<Vertex<((Vec3, Vec3), Vec4)>>,
    pub(crate) fast: Option<Specialised>,
    pub(crate) bins_unlit: Bins<()>,
    pub(crate) bins_smooth: Bins<Vec4>,
    pub(crate) bins_two_sided: Bins<(Vec4, Vec4)>,
    pub(crate) bins_phong: Bins<(Vec3, Vec3)>,
    pub(crate) bins_phong_tracked: Bins<((Vec3, Vec3), Vec4)>,
}

/// The mesh a draw uses (`surface.mesh`, or its face-normal copy built in `face`) and its
/// vertices in clip space, `projection * modelview * p`, written into `clip`.
pub(crate) fn clip_space<'a>(
    surface: &Surface<'a>,
    face: &'a mut Mesh,
    clip: &mut Vec<Vec4>,
) -> &'a Mesh {
    let mesh: &Mesh = match surface.normals {
        NormalSource::Mesh => surface.mesh,
        NormalSource::Face => {
            surface.mesh.face_normals_into(face);
            face
        }
    };
    let mvp = surface.projection * surface.modelview;
    fill(clip, mesh.positions.len(), |i| {
        mvp * mesh.positions[i].extend(1.0)
    });
    mesh
}

/// The tracked colours of the vertices of the drawn mesh: `colors` itself for the mesh's
/// own normals; for face normals, those of the vertices the copy's corners come from
/// (into `face_colors`, in the order of [`Mesh::face_normals_into`]: three corners per
/// triangle whose vertices exist).
pub(crate) fn drawn_colors<'a>(
    surface: &Surface<'_>,
    tracked: Option<Tracked<'a>>,
    face_colors: &'a mut Vec<Vec4>,
) -> Option<Tracked<'a>> {
    let t = tracked?;
    match surface.normals {
        NormalSource::Mesh => Some(t),
        NormalSource::Face => {
            let mesh = surface.mesh;
            face_colors.clear();
            for (i, tri) in mesh.triangles.iter().enumerate() {
                if mesh.triangle_positions(i).is_some() {
                    face_colors.extend(tri.iter().map(|&v| t.colors[v as usize]));
                }
            }
            Some(Tracked {
                colors: face_colors,
                ..t
            })
        }
    }
}

/// `out` cleared and refilled with `f(0..n)` on rayon's threads, in its own memory.
///
/// Up to [`VERTEX_CHUNK`] items (one task) are made on this thread, without rayon.
pub(crate) fn fill<T: Send>(out: &mut Vec<T>, n: usize, f: impl Fn(usize) -> T + Sync + Send) {
    out.clear();
    if n <= VERTEX_CHUNK {
        out.extend((0..n).map(f));
        return;
    }
    (0..n)
        .into_par_iter()
        .with_min_len(VERTEX_CHUNK)
        .map(f)
        .collect_into_vec(out);
}

/// Draws `surface` into `fb` with `state` (culling, depth, stencil, blending), lit (or
/// coloured) by `coloring` with the lighting kernel `kernel`, in the memory of `scratch`
/// (see [`Scratch`]: no allocation once it has served a draw as large).
///
/// Vertex work is done once per mesh vertex, not per triangle corner. Triangles whose
/// indices are out of range are skipped by the rasterizer. The work is split over the
/// threads of the current rayon pool (vertices in chunks, triangles binned into bands);
/// the pixels do not depend on the thread count.
pub fn draw(
    fb: &mut Framebuffer,
    state: &DrawState,
    surface: &Surface<'_>,
    coloring: &Coloring<'_>,
    kernel: Kernel,
    scratch: &mut Scratch,
) {
    let Scratch {
        face,
        clip,
        eyes,
        front,
        back,
        unlit,
        smooth,
        two_sided,
        phong,
        face_colors,
        phong_tracked,
        fast,
        bins_unlit,
        bins_smooth,
        bins_two_sided,
        bins_phong,
        bins_phong_tracked,
    } = scratch;
    let mesh = clip_space(surface, face, clip);
    let n = mesh.positions.len();
    let clip = &clip[..];
    let tris = &mesh.triangles;
    let Some((lighting, tracked)) = coloring.lit(surface.mesh.positions.len()) else {
        let color = match *coloring {
            Coloring::Unlit(color) => color,
            _ => Vec4::ZERO,
        };
        unlit.clear();
        unlit.extend(clip.iter().map(|&c| Vertex {
            clip: c,
            varying: (),
        }));
        let shader = Constant(|_: &(), _| color);
        illume_raster::draw(fb, state, unlit, tris, &shader, bins_unlit);
        return;
    };
    let tracked = drawn_colors(surface, tracked, face_colors).filter(|t| t.colors.len() >= n);
    let two_side = lighting.model.two_side;
    let general = lighting;
    let lighting = Eval::planned(kernel, lighting, tracked.map(|t| t.tracking), fast);
    let colors = tracked.map(|t| t.colors);
    let nm = normal_matrix(surface.modelview);
    let eye = |i: usize| eye_vertex(surface, nm, mesh, i);
    match surface.shading {
        ShadeModel::Phong => {
            if let Some(colors) = colors {
                // The colour interpolated with the position and normal, the scalar kernel
                // per pixel.
                fill(phong_tracked, n, |i| Vertex {
                    clip: clip[i],
                    varying: (eye(i), colors[i]),
                });
                let shader = |f: &Fragment<((Vec3, Vec3), Vec4)>| {
                    let ((p, n), c) = f.varying;
                    let face = face_of(f.front_facing);
                    lighting.eval_tracked(p, renormalize(n), c, face).color()
                };
                illume_raster::draw(fb, state, phong_tracked, tris, &shader, bins_phong_tracked);
                return;
            }
            fill(phong, n, |i| Vertex {
                clip: clip[i],
                varying: eye(i),
            });
            if let (Kernel::Lanes, Eval::Specialised(fast)) = (kernel, &lighting) {
                illume_raster::draw(fb, state, phong, tris, &PhongLanes(fast), bins_phong);
            } else {
                illume_raster::draw(
                    fb,
                    state,
                    phong,
                    tris,
                    &|f: &Fragment<(Vec3, Vec3)>| {
                        let (p, n) = f.varying;
                        lighting
                            .eval(p, renormalize(n), face_of(f.front_facing))
                            .color()
                    },
                    bins_phong,
                );
            }
        }
        ShadeModel::Smooth | ShadeModel::Flat => {
            let flat = surface.shading == ShadeModel::Flat;
            fill(eyes, n, eye);
            let eyes = &eyes[..];
            let colours = |face: Face, out: &mut Vec<Vec4>| {
                vertex_colours(&lighting, kernel, general, eyes, colors, face, out)
            };
            colours(Face::Front, front);
            if two_side {
                colours(Face::Back, back);
                fill(two_sided, n, |i| Vertex {
                    clip: clip[i],
                    varying: (front[i], back[i]),
                });
                if flat {
                    let shader = Constant(
                        |v: &(Vec4, Vec4), front: bool| {
                            if front { v.0 } else { v.1 }
                        },
                    );
                    illume_raster::draw(fb, state, two_sided, tris, &shader, bins_two_sided);
                } else {
                    illume_raster::draw(
                        fb,
                        state,
                        two_sided,
                        tris,
                        &SmoothTwoSided,
                        bins_two_sided,
                    );
                }
            } else {
                fill(smooth, n, |i| Vertex {
                    clip: clip[i],
                    varying: front[i],
                });
                if flat {
                    let shader = Constant(|v: &Vec4, _| *v);
                    illume_raster::draw(fb, state, smooth, tris, &shader, bins_smooth);
                } else {
                    illume_raster::draw(fb, state, smooth, tris, &Smooth, bins_smooth);
                }
            }
        }
    }
}

/// The vertex colours `clamp(primary) + clamp(secondary)` of the points `eyes` for one
/// face, into `out`: [`LANES`](illume_material::LANES) at a time with the lane kernel
/// when there is no separate specular (the secondary colour is then 0, so the sum is the
/// lane kernel's clamped colour), else point by point; with `colors`, each point's
/// tracked colour.
pub(crate) fn vertex_colours(
    lighting: &Eval<'_>,
    kernel: Kernel,
    general: &illume_material::Lighting,
    eyes: &[(Vec3, Vec3)],
    colors: Option<&[Vec4]>,
    face: Face,
    out: &mut Vec<Vec4>,
) {
    match (lighting, kernel, colors) {
        (Eval::Specialised(fast), Kernel::Lanes, _) if !general.model.separate_specular => {
            lit_lanes(fast, eyes, colors, face, out)
        }
        (_, _, Some(colors)) => fill(out, eyes.len(), |i| {
            let (p, nrm) = eyes[i];
            let c = lighting.eval_tracked(p, nrm, colors[i], face);
            c.primary + c.secondary
        }),
        (_, _, None) => fill(out, eyes.len(), |i| {
            let (p, nrm) = eyes[i];
            let c = lighting.eval(p, nrm, face);
            c.primary + c.secondary
        }),
    }
}
