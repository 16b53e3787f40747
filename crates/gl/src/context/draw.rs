//! The draw of a primitive: triangles through illume-shade's tiled path when one
//! material and `w = 1` allow it, else through the context's own vertex stage
//! ([`VertexStage`]); points and lines through illume-raster's llvmpipe rules.

use super::*;

/// The memory of [`Context::draw`]: the primitive's triangles (as the mesh the shade path
/// draws, whose positions and normals it fills too), segments, and the general vertex
/// stage's outputs with the rasterizer's bins for each kind of varying.
#[derive(Default)]
pub(super) struct DrawWork {
    pub(super) mesh: Mesh,
    /// The vertex colours of a colour-material draw on the shade path.
    pub(super) colors: Vec<Vec4>,
    /// Set by the caller of [`Context::draw`] when its materials differ only by the
    /// colour COLOR_MATERIAL tracks by construction (gathered from a colour array:
    /// [`Context::gather`]); otherwise `draw` checks the materials. Cleared by `draw`.
    pub(super) tracked_colors: bool,
    pub(super) segments: Vec<[u32; 2]>,
    pub(super) stage: StageWork,
}

/// The outputs of [`VertexStage`], kept between draws.
#[derive(Default)]
pub(super) struct StageWork {
    pub(super) clip: Vec<Vec4>,
    pub(super) front: Vec<Vec4>,
    pub(super) back: Vec<Vec4>,
    pub(super) colored: Vec<Vertex<Vec4>>,
    pub(super) two_sided: Vec<Vertex<(Vec4, Vec4)>>,
    pub(super) eyed: Vec<Vertex<(Vec3, Vec3)>>,
    pub(super) colored_bins: Bins<Vec4>,
    pub(super) two_sided_bins: Bins<(Vec4, Vec4)>,
    pub(super) eyed_bins: Bins<(Vec3, Vec3)>,
    /// The per-pixel lighting plan of `ILLUME_PHONG`, replanned for each material.
    pub(super) plan: Option<illume_material::Specialised>,
}

/// What a draw's vertices share, found in one pass that also copies out their positions
/// and normals (what the fast path draws), so that a large `glBegin`/`glEnd` draw reads
/// its vertices once instead of once per question. (`benches/c/immediate.c`, 786,432
/// vertices of 48 bytes a frame before they were shared ([`super::vertices::Recent`]): `perf`
/// counted the calling thread at 47 ms a frame when they were read five times, 30 ms
/// after.)
struct Alike {
    /// Every vertex has the first one's material index.
    material: bool,
    /// Every vertex has the first one's colour.
    color: bool,
    /// Every vertex has `w = 1`.
    w_one: bool,
}

impl Alike {
    /// `verts` summarised, and their `xyz` and normals into `positions` and `normals`
    /// (cleared first). All true for no vertices.
    fn of(verts: &[Vtx], positions: &mut Vec<Vec3>, normals: &mut Vec<Vec3>) -> Alike {
        positions.clear();
        normals.clear();
        let mut alike = Alike {
            material: true,
            color: true,
            w_one: true,
        };
        let Some(first) = verts.first() else {
            return alike;
        };
        positions.reserve(verts.len());
        normals.reserve(verts.len());
        for v in verts {
            alike.material &= v.material == first.material;
            alike.color &= v.color == first.color;
            alike.w_one &= v.position.w == 1.0;
            positions.push(v.position.truncate());
            normals.push(v.normal);
        }
        alike
    }
}

impl Context {
    /// Whether a vertex of `tris` lies outside GL's view volume (`|x|, |y|, |z| <= w`
    /// in clip space, before the viewport), so that Mesa's draw module sends the whole
    /// draw through its clipping pipeline.
    pub(super) fn clips(&self, verts: &[Vtx], tris: &[[u32; 3]]) -> bool {
        let mvp = self.projection_top() * self.modelview_top();
        tris.iter().flatten().any(|&i| {
            let Some(v) = verts.get(i as usize) else {
                return true;
            };
            let c = mvp * v.position;
            !(c.x.abs() <= c.w && c.y.abs() <= c.w && c.z.abs() <= c.w)
        })
    }

    /// Draws `verts` assembled as `mode` over `indices` (into `verts`); `indexed` for
    /// `glDrawElements`, which Mesa decomposes otherwise (see [`QuadSplit`]). Works in
    /// `work`'s memory.
    pub(super) fn draw(
        &mut self,
        mode: u32,
        verts: &[Vtx],
        indices: &[u32],
        materials: &[[Material; 2]],
        indexed: bool,
        work: &mut DrawWork,
    ) {
        if matches!(mode, POINTS | LINES | LINE_STRIP | LINE_LOOP) {
            self.draw_points_lines(mode, verts, indices, materials, work);
            return;
        }
        let split = if indexed {
            QuadSplit::Indexed
        } else {
            QuadSplit::Pipeline
        };
        let DrawWork {
            mesh,
            colors,
            stage,
            tracked_colors,
            ..
        } = work;
        let known_tracked = std::mem::take(tracked_colors);
        triangles(mode, indices, split, &mut mesh.triangles);
        // Quads: llvmpipe's own split for `glBegin`/`glDrawArrays` draws that need no
        // clipping, unless flat with a colour varying from vertex to vertex. Quad strips:
        // its own order unless the draw clips, indexed or not, flat or smooth (measured by
        // the depths of folded primitives, illume-mesa's depth_vs_mesa.rs).
        let flat_varying =
            self.shading == Shading::Flat && (self.caps.lighting || self.colour_per_vertex);
        let setup = match mode {
            QUADS => !indexed && !flat_varying,
            QUAD_STRIP => true,
            _ => false,
        };
        if setup && !self.clips(verts, &mesh.triangles) {
            triangles(mode, indices, QuadSplit::Setup, &mut mesh.triangles);
        } else if mode == QUAD_STRIP && indexed {
            triangles(mode, indices, QuadSplit::Pipeline, &mut mesh.triangles);
        }
        let tris = &mesh.triangles;
        if tris.is_empty() {
            // Nothing to draw leaves the framebuffer as it is (a pending clear stays pending).
            return;
        }
        let Some(cull) = self.cull() else {
            return;
        };
        let state = DrawState {
            cull,
            ..self.draw_state()
        };
        let lit = self.caps.lighting;
        let two_side = lit && self.model.two_side;
        let alike = Alike::of(verts, &mut mesh.positions, &mut mesh.normals);
        let one_material = materials.len() <= 1 || alike.material;
        // Materials that differ only by the colour COLOR_MATERIAL tracks: the shade path
        // with the colours as a per-vertex input (per pixel, ILLUME_PHONG, the general path
        // keeps the provoking vertex's material).
        let tracked = !one_material
            && lit
            && self.caps.color_material
            && self.shade_model_of_draw() != ShadeModel::Phong
            && (known_tracked || self.tracks_colors_only(verts, materials));
        let fast = (one_material || tracked)
            && alike.w_one
            && (lit || alike.color)
            && (!self.caps.rescale_normal || self.caps.normalize)
            && (!two_side || self.front_ccw);
        if fast {
            let material = verts
                .first()
                .and_then(|v| materials.get(v.material as usize))
                .copied()
                .unwrap_or(self.material);
            colors.clear();
            if tracked {
                colors.extend(verts.iter().map(|v| v.color));
            }
            self.shade_mesh(
                mesh,
                illume_shade::NormalSource::Mesh,
                state,
                material,
                verts[0].color,
                tracked.then_some(&colors[..]),
            );
            return;
        }
        let projection = self.projection_top();
        let modelview = self.modelview_top();
        let shading = self.shade_model_of_draw();
        self.update_lighting();
        self.flush_batch();
        let (fb, lighting) = (&mut self.fb, &mut self.lit);
        let pool = self.pool.as_ref();
        let work_stage = stage;
        let stage = VertexStage {
            modelview,
            mvp: projection * modelview,
            normal_matrix: illume_shade::normal_matrix(modelview),
            normalize: self.caps.normalize,
            rescale: self.caps.rescale_normal && !self.caps.normalize,
            front_ccw: self.front_ccw,
        };
        install(pool, || {
            stage.draw(
                fb,
                &state,
                verts,
                tris,
                materials,
                lit.then_some(lighting),
                shading,
                work_stage,
            );
        });
    }

    /// Whether every vertex's material is the first vertex's with the vertex's colour
    /// tracked under COLOR_MATERIAL ([`Context::tracked`]): the materials differ by the
    /// tracked colour only (not by a `glMaterial` between begin and end).
    fn tracks_colors_only(&self, verts: &[Vtx], materials: &[[Material; 2]]) -> bool {
        let Some(&base) = verts
            .first()
            .and_then(|v| materials.get(v.material as usize))
        else {
            return false;
        };
        let mut last = None;
        verts.iter().all(|v| {
            // Consecutive vertices of one material and colour are checked once.
            if last == Some((v.material, v.color)) {
                return true;
            }
            last = Some((v.material, v.color));
            materials
                .get(v.material as usize)
                .is_some_and(|m| *m == self.tracked(base, v.color))
        })
    }

    /// Points and lines of width 1 (llvmpipe's rules, illume-raster): lit per vertex
    /// with the front material, flat or smooth; never culled.
    pub(super) fn draw_points_lines(
        &mut self,
        mode: u32,
        verts: &[Vtx],
        indices: &[u32],
        materials: &[[Material; 2]],
        work: &mut DrawWork,
    ) {
        let n = indices.len();
        let segments = &mut work.segments;
        segments.clear();
        match mode {
            LINES => segments.extend(indices.chunks_exact(2).map(|s| [s[0], s[1]])),
            LINE_STRIP => segments.extend(indices.windows(2).map(|s| [s[0], s[1]])),
            LINE_LOOP if n >= 2 => segments.extend(
                indices
                    .windows(2)
                    .map(|s| [s[0], s[1]])
                    .chain([[indices[n - 1], indices[0]]]),
            ),
            _ => {}
        }
        if mode != POINTS && segments.is_empty() || n == 0 {
            return;
        }
        let state = self.draw_state();
        let projection = self.projection_top();
        let modelview = self.modelview_top();
        let stage = VertexStage {
            modelview,
            mvp: projection * modelview,
            normal_matrix: illume_shade::normal_matrix(modelview),
            normalize: self.caps.normalize,
            rescale: self.caps.rescale_normal && !self.caps.normalize,
            front_ccw: self.front_ccw,
        };
        let lit = self.caps.lighting;
        if lit {
            self.update_lighting();
        }
        let flat = self.shading == Shading::Flat;
        let StageWork {
            front: colors,
            colored: pverts,
            ..
        } = &mut work.stage;
        stage.colors(
            verts,
            materials,
            lit.then_some(&mut self.lit),
            Face::Front,
            colors,
        );
        pverts.clear();
        pverts.extend(verts.iter().zip(colors.iter()).map(|(v, &c)| Vertex {
            clip: stage.mvp * v.position,
            varying: c,
        }));
        self.flush_batch();
        let shader = |f: &illume_raster::Fragment<Vec4>| if flat { f.provoking } else { f.varying };
        let fb = &mut self.fb;
        if mode == POINTS {
            illume_raster::draw_points(fb, &state, pverts, indices, shader);
        } else {
            illume_raster::draw_lines(fb, &state, pverts, segments, shader);
        }
    }
}

/// GL's vertex stage for the general path: eye position and normal, clip position.
pub(super) struct VertexStage {
    pub(super) modelview: Mat4,
    pub(super) mvp: Mat4,
    pub(super) normal_matrix: Mat3,
    pub(super) normalize: bool,
    /// `GL_RESCALE_NORMAL` without `GL_NORMALIZE`.
    pub(super) rescale: bool,
    pub(super) front_ccw: bool,
}

impl VertexStage {
    /// Eye-space point (divided by w when w is neither 0 nor 1) and normal of `v`.
    fn eye(&self, v: &Vtx) -> (Vec3, Vec3) {
        let e = self.modelview * v.position;
        let p = if e.w == 1.0 || e.w == 0.0 {
            e.truncate()
        } else {
            e.truncate() / e.w
        };
        let mut n = illume_shade::transform_normal(self.normal_matrix, v.normal, self.normalize);
        if self.rescale {
            // GL_RESCALE_NORMAL: 1 / |third row of MV^-1|, the third column of N.
            let len = self.normal_matrix.z_axis.length();
            if len > 0.0 && len.is_finite() {
                n *= 1.0 / len;
            }
        }
        (p, n)
    }

    /// Each vertex's colour for `face`: `clamp(primary) + clamp(secondary)` of the
    /// lighting equation with the vertex's material, or its clamped colour unlit; into
    /// `out`, cleared first.
    fn colors(
        &self,
        verts: &[Vtx],
        materials: &[[Material; 2]],
        lighting: Option<&mut Lighting>,
        face: Face,
        out: &mut Vec<Vec4>,
    ) {
        out.clear();
        let Some(lighting) = lighting else {
            out.extend(verts.iter().map(|v| clamp4(v.color)));
            return;
        };
        out.extend(verts.iter().map(|v| {
            if let Some(m) = materials.get(v.material as usize) {
                lighting.front = m[0];
                lighting.back = m[1];
            }
            let (p, n) = self.eye(v);
            let c = lighting.eval(p, n, face);
            c.primary + c.secondary
        }));
    }

    fn face(&self, raster_front: bool) -> Face {
        if raster_front == self.front_ccw {
            Face::Front
        } else {
            Face::Back
        }
    }

    /// Lights (or colours) the vertices and rasterizes the triangles, in `work`'s memory.
    #[allow(clippy::too_many_arguments)]
    fn draw(
        &self,
        fb: &mut Framebuffer,
        state: &DrawState,
        verts: &[Vtx],
        tris: &[[u32; 3]],
        materials: &[[Material; 2]],
        lighting: Option<&mut Lighting>,
        shading: ShadeModel,
        work: &mut StageWork,
    ) {
        let StageWork {
            clip,
            front,
            back,
            colored,
            two_sided,
            eyed,
            colored_bins,
            two_sided_bins,
            eyed_bins,
            plan,
        } = work;
        clip.clear();
        clip.extend(verts.iter().map(|v| self.mvp * v.position));
        let flat = shading == ShadeModel::Flat;
        let Some(lighting) = lighting else {
            colored.clear();
            colored.extend(verts.iter().zip(clip.iter()).map(|(v, &clip)| Vertex {
                clip,
                varying: clamp4(v.color),
            }));
            let shader = |f: &illume_raster::Fragment<Vec4>| {
                if flat { f.provoking } else { f.varying }
            };
            illume_raster::draw(fb, state, colored, tris, &shader, colored_bins);
            return;
        };
        if shading == ShadeModel::Phong {
            // Per pixel, each run of consecutive triangles whose provoking vertices share
            // a material drawn with that material (the provoking vertex's).
            eyed.clear();
            eyed.extend(verts.iter().zip(clip.iter()).map(|(v, &clip)| Vertex {
                clip,
                varying: self.eye(v),
            }));
            let mut start = 0;
            while start < tris.len() {
                let key = |t: &[u32; 3]| verts.get(t[2] as usize).map(|v| v.material);
                let k = key(&tris[start]);
                let end = start + tris[start..].iter().take_while(|t| key(t) == k).count();
                if let Some(m) = k.and_then(|k| materials.get(k as usize)) {
                    lighting.front = m[0];
                    lighting.back = m[1];
                }
                let fast = match plan {
                    Some(p) => {
                        p.replan(lighting);
                        &*p
                    }
                    None => plan.insert(illume_material::Specialised::new(lighting)),
                };
                let mut run_state = *state;
                if start > 0 {
                    run_state.clear_first = None;
                }
                let shader = |f: &illume_raster::Fragment<(Vec3, Vec3)>| {
                    let (p, n) = f.varying;
                    let n = illume_shade::transform_normal(Mat3::IDENTITY, n, true);
                    fast.eval(p, n, self.face(f.front_facing)).color()
                };
                illume_raster::draw(fb, &run_state, eyed, &tris[start..end], &shader, eyed_bins);
                start = end;
            }
            return;
        }
        let two_side = lighting.model.two_side;
        self.colors(verts, materials, Some(&mut *lighting), Face::Front, front);
        if two_side {
            self.colors(verts, materials, Some(lighting), Face::Back, back);
            two_sided.clear();
            two_sided.extend((0..verts.len()).map(|i| Vertex {
                clip: clip[i],
                varying: (front[i], back[i]),
            }));
            let shader = |f: &illume_raster::Fragment<(Vec4, Vec4)>| {
                let v = if flat { f.provoking } else { f.varying };
                match self.face(f.front_facing) {
                    Face::Front => v.0,
                    Face::Back => v.1,
                }
            };
            illume_raster::draw(fb, state, two_sided, tris, &shader, two_sided_bins);
        } else {
            colored.clear();
            colored.extend((0..verts.len()).map(|i| Vertex {
                clip: clip[i],
                varying: front[i],
            }));
            let shader = |f: &illume_raster::Fragment<Vec4>| {
                if flat { f.provoking } else { f.varying }
            };
            illume_raster::draw(fb, state, colored, tris, &shader, colored_bins);
        }
    }
}

#[cfg(test)]
mod tests;
