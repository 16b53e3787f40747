//! `Gl::illume_draw_mesh` on [`Context`]: a borrowed mesh drawn straight through
//! illume-shade's tiled path, with no copy into client arrays.

use illume_material::Material;
use illume_mesh::Mesh;
use illume_shade::{Coloring, NormalSource, ShadeModel, Surface};

use super::{Context, Shading, clamp4, install};
use crate::consts::INVALID_OPERATION;

impl Context {
    /// [`crate::Gl::illume_draw_mesh`]: the same pixels as the client-array calls it
    /// stands for (the colour under `GL_COLOR_MATERIAL` as the material's tracked colour,
    /// or unlit as the colour of every vertex), drawn from the borrowed mesh. What the
    /// shade path does not cover (no normals while lit, `GL_RESCALE_NORMAL`, two-sided
    /// lighting with `GL_CW` fronts) goes through the client arrays.
    ///
    /// With `face`, the mesh is drawn with face normals
    /// ([`crate::Gl::illume_draw_mesh_face_normals`]): illume-shade builds the unshared copy
    /// in the context's memory.
    pub(super) fn draw_borrowed_mesh(
        &mut self,
        mesh: &Mesh,
        normals: bool,
        face: bool,
        color: Option<[f32; 4]>,
    ) {
        if self.begin.is_some() {
            self.error(INVALID_OPERATION);
            return;
        }
        let lit = self.caps.lighting;
        let two_side = lit && self.model.two_side;
        let covered = (normals || !lit)
            && (face || mesh.normals.len() == mesh.positions.len())
            && (!self.caps.rescale_normal || self.caps.normalize)
            && (!two_side || self.front_ccw);
        if !covered {
            if face {
                crate::api::draw_mesh_arrays(self, &mesh.with_face_normals(), true, color);
            } else {
                crate::api::draw_mesh_arrays(self, mesh, normals, color);
            }
            return;
        }
        if mesh.triangles.is_empty() {
            return;
        }
        let Some(cull) = self.cull() else {
            return;
        };
        let color = color.map(illume_math::Vec4::from_array);
        let materials: [Material; 2] = match color {
            Some(c) => self.tracked(self.material, c),
            None => self.material,
        };
        let state = illume_raster::DrawState {
            cull,
            ..self.draw_state()
        };
        let source = if face {
            NormalSource::Face
        } else {
            NormalSource::Mesh
        };
        self.shade_mesh(mesh, source, state, materials, color.unwrap_or(self.color));
    }
}

impl Context {
    /// The shade model of a triangle draw: `ILLUME_PHONG` lights per pixel only when
    /// lighting is on (unlit, it is smooth shading).
    pub(super) fn shade_model_of_draw(&self) -> ShadeModel {
        match self.shading {
            Shading::Phong if self.caps.lighting => ShadeModel::Phong,
            Shading::Phong | Shading::Smooth => ShadeModel::Smooth,
            Shading::Flat => ShadeModel::Flat,
        }
    }

    /// Draws `mesh` (w = 1 positions, per-vertex normals) through illume-shade's tiled
    /// path under the current matrices, lights and `state`: lit with the front and back
    /// `material` when lighting is on, else in the clamped colour `unlit` everywhere.
    pub(super) fn shade_mesh(
        &mut self,
        mesh: &Mesh,
        normals: NormalSource,
        state: illume_raster::DrawState,
        material: [Material; 2],
        unlit: illume_math::Vec4,
    ) {
        let projection = self.viewport_matrix() * self.projection_top();
        let surface = Surface {
            mesh,
            normals,
            normalize: self.caps.normalize,
            shading: self.shade_model_of_draw(),
            modelview: self.modelview_top(),
            projection,
        };
        self.update_lighting();
        self.lit.front = material[0];
        self.lit.back = material[1];
        let coloring = if self.caps.lighting {
            Coloring::Lit(&self.lit)
        } else {
            Coloring::Unlit(clamp4(unlit))
        };
        let kernel = self.kernel;
        let (fb, scratch, batch) = (&mut self.fb, &mut self.scratch, &mut self.merged);
        // A small draw that only joins the waiting ones is lit on this thread: handing it
        // to the pool would cost more than its vertices.
        if batch.joins_on_this_thread(&state, &surface, &coloring) {
            batch.draw(fb, &state, &surface, &coloring, kernel, scratch);
            return;
        }
        install(self.pool.as_ref(), || {
            batch.draw(fb, &state, &surface, &coloring, kernel, scratch);
        });
    }
}
