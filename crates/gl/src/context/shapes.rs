//! `Gl::illume_draw_mesh` on [`Context`]: a borrowed mesh drawn straight through
//! illume-shade's tiled path, with no copy into client arrays; and the GLUT solids,
//! whose meshes the context keeps ([`Shapes`]).

use illume_material::Material;
use illume_mesh::Mesh;
use illume_shade::{Coloring, NormalSource, ShadeModel, Surface};

use super::{Context, Shading, clamp4, install};
use crate::Gl;
use crate::consts::{INVALID_OPERATION, TRIANGLES, UNSIGNED_INT};
use crate::solid;
use crate::wire::Wire;

/// A GLUT solid and the arguments its mesh is built from (floats by their bits).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Shape {
    Teapot(u32),
    Sphere(u32, u32, u32),
    Torus(u32, u32, u32, u32),
    Cube(u32),
    Cone(u32, u32, u32, u32),
    Cylinder(u32, u32, u32, u32),
    Tetrahedron,
    Octahedron,
    Dodecahedron,
    Icosahedron,
    RhombicDodecahedron,
    SierpinskiSponge(i32, [u64; 3], u32),
}

impl Shape {
    /// `glutSolidTeapot(size)` / `glutWireTeapot(size)`.
    pub(super) fn teapot(size: f64) -> Shape {
        Shape::Teapot(bits(size))
    }
    /// `glut*Sphere(radius, slices, stacks)`; `None` for a negative count.
    pub(super) fn sphere(radius: f64, slices: i32, stacks: i32) -> Option<Shape> {
        let (slices, stacks) = counts(slices, stacks)?;
        Some(Shape::Sphere(bits(radius), slices, stacks))
    }
    /// `glut*Torus(inner, outer, sides, rings)`; `None` for a negative count.
    pub(super) fn torus(inner: f64, outer: f64, sides: i32, rings: i32) -> Option<Shape> {
        let (sides, rings) = counts(sides, rings)?;
        Some(Shape::Torus(bits(inner), bits(outer), sides, rings))
    }
    /// `glut*Cube(size)`.
    pub(super) fn cube(size: f64) -> Shape {
        Shape::Cube(bits(size))
    }
    /// `glut*Cone(base, height, slices, stacks)`; `None` for a negative count.
    pub(super) fn cone(base: f64, height: f64, slices: i32, stacks: i32) -> Option<Shape> {
        let (slices, stacks) = counts(slices, stacks)?;
        Some(Shape::Cone(bits(base), bits(height), slices, stacks))
    }
    /// `glut*Cylinder(radius, height, slices, stacks)`; `None` for a negative count.
    pub(super) fn cylinder(radius: f64, height: f64, slices: i32, stacks: i32) -> Option<Shape> {
        let (slices, stacks) = counts(slices, stacks)?;
        Some(Shape::Cylinder(bits(radius), bits(height), slices, stacks))
    }
    /// `glut*SierpinskiSponge(num_levels, offset, scale)`.
    pub(super) fn sierpinski_sponge(num_levels: i32, offset: [f64; 3], scale: f64) -> Shape {
        Shape::SierpinskiSponge(num_levels, offset.map(f64::to_bits), bits(scale))
    }
}

/// The bits of `v` rounded to `f32`, as freeglut and the provided methods round it.
fn bits(v: f64) -> u32 {
    (v as f32).to_bits()
}

/// Two counts as `u32`, or `None` when either is negative.
fn counts(a: i32, b: i32) -> Option<(u32, u32)> {
    Some((u32::try_from(a).ok()?, u32::try_from(b).ok()?))
}

impl Shape {
    /// The shape's mesh, as the `Gl` trait's provided `glut_solid_*` method builds it
    /// ([`crate::solid`]).
    fn mesh(self) -> Mesh {
        let f = |bits: u32| f64::from(f32::from_bits(bits));
        // The counts came from non-negative `i32`s.
        let i = |n: u32| n as i32;
        match self {
            Shape::Teapot(size) => solid::teapot(f(size)),
            Shape::Sphere(r, slices, stacks) => solid::sphere(f(r), i(slices), i(stacks)),
            Shape::Torus(inner, outer, sides, rings) => {
                solid::torus(f(inner), f(outer), i(sides), i(rings))
            }
            Shape::Cube(size) => solid::cube(f(size)),
            Shape::Cone(base, height, slices, stacks) => {
                solid::cone(f(base), f(height), i(slices), i(stacks))
            }
            Shape::Cylinder(r, height, slices, stacks) => {
                solid::cylinder(f(r), f(height), i(slices), i(stacks))
            }
            Shape::Tetrahedron => solid::tetrahedron(),
            Shape::Octahedron => solid::octahedron(),
            Shape::Dodecahedron => solid::dodecahedron(),
            Shape::Icosahedron => solid::icosahedron(),
            Shape::RhombicDodecahedron => solid::rhombic_dodecahedron(),
            Shape::SierpinskiSponge(levels, offset, scale) => {
                solid::sierpinski_sponge(levels, offset.map(f64::from_bits), f(scale))
            }
        }
    }

    /// The shape's wire, as the `Gl` trait's provided `glut_wire_*` method builds it
    /// (the teapot with freeglut's wire subdivision, not the solid's).
    fn wire(self) -> Wire {
        let f = |bits: u32| f64::from(f32::from_bits(bits));
        // The counts came from non-negative `i32`s.
        let i = |n: u32| n as i32;
        match self {
            Shape::Teapot(size) => Wire::teapot(f(size)),
            Shape::Sphere(r, slices, stacks) => Wire::sphere(f(r), i(slices), i(stacks)),
            Shape::Torus(inner, outer, sides, rings) => {
                Wire::torus(f(inner), f(outer), i(sides), i(rings))
            }
            Shape::Cube(size) => Wire::cube(f(size)),
            Shape::Cone(base, height, slices, stacks) => {
                Wire::cone(f(base), f(height), i(slices), i(stacks))
            }
            Shape::Cylinder(r, height, slices, stacks) => {
                Wire::cylinder(f(r), f(height), i(slices), i(stacks))
            }
            Shape::Tetrahedron => Wire::tetrahedron(),
            Shape::Octahedron => Wire::octahedron(),
            Shape::Dodecahedron => Wire::dodecahedron(),
            Shape::Icosahedron => Wire::icosahedron(),
            Shape::RhombicDodecahedron => Wire::rhombic_dodecahedron(),
            Shape::SierpinskiSponge(levels, offset, scale) => {
                Wire::sierpinski_sponge(levels, offset.map(f64::from_bits), f(scale))
            }
        }
    }
}

/// What the context keeps of the last [`Kept::KEPT`] distinct GLUT shapes drawn (their
/// solid meshes, or their wires), so that a frame drawing the same shapes again builds
/// and allocates none of them.
#[derive(Debug)]
pub(super) struct Kept<T> {
    items: Vec<(Shape, T)>,
    /// The slot the next new shape replaces once all are taken.
    next: usize,
}

impl<T> Default for Kept<T> {
    fn default() -> Self {
        Kept {
            items: Vec::new(),
            next: 0,
        }
    }
}

impl<T: Default> Kept<T> {
    /// How many shapes are kept.
    const KEPT: usize = 32;

    /// `shape`'s item, built by `build` unless kept, taken out of its slot (the slot
    /// number returned, for [`Kept::put`]).
    fn take(&mut self, shape: Shape, build: impl FnOnce(Shape) -> T) -> (usize, T) {
        let i = if let Some(i) = self.items.iter().position(|(s, _)| *s == shape) {
            i
        } else if self.items.len() < Self::KEPT {
            self.items.push((shape, build(shape)));
            self.items.len() - 1
        } else {
            let i = self.next;
            self.next = (i + 1) % Self::KEPT;
            self.items[i] = (shape, build(shape));
            i
        };
        (i, std::mem::take(&mut self.items[i].1))
    }

    /// Puts back the item [`Kept::take`] took from slot `i`.
    fn put(&mut self, i: usize, item: T) {
        self.items[i].1 = item;
    }
}

/// The kept meshes of the GLUT solids and arrays of the wire shapes.
#[derive(Debug, Default)]
pub(super) struct Shapes {
    solids: Kept<Mesh>,
    wires: Kept<Wire>,
}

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
        if mesh.triangles.is_empty() {
            // As the client-array calls (and freeglut): nothing drawn, no state changed.
            return;
        }
        if self.begin.is_some() {
            self.error(INVALID_OPERATION);
            return;
        }
        let lit = self.caps.lighting;
        let two_side = lit && self.model.two_side;
        // A colour array the program left enabled colours the client-array draw (as
        // freeglut's solids leave it), so only a draw with its own colour ignores it.
        let covered = (normals || !lit)
            && (face || mesh.normals.len() == mesh.positions.len())
            && (!self.caps.rescale_normal || self.caps.normalize)
            && (!two_side || self.front_ccw)
            && (color.is_some() || !self.color_array.enabled);
        if !covered {
            if face {
                let mut copy = std::mem::take(&mut self.work.face_mesh);
                mesh.face_normals_into(&mut copy);
                self.draw_mesh_arrays(&copy, true, color);
                self.work.face_mesh = copy;
            } else {
                self.draw_mesh_arrays(mesh, normals, color);
            }
            return;
        }
        // The client state the client-array calls leave: the arrays they enabled, and
        // the normal array, disabled (freeglut's fghDrawGeometrySolid11).
        self.vertex_array.enabled = false;
        self.normal_array.enabled = false;
        if color.is_some() {
            self.color_array.enabled = false;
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
        self.shade_mesh(
            mesh,
            source,
            state,
            materials,
            color.unwrap_or(self.color),
            None,
        );
    }
}

impl Context {
    /// `glutSolid*`: `shape`'s mesh, kept between draws, drawn as
    /// [`crate::api::draw_mesh`] draws it.
    pub(super) fn glut_solid(&mut self, shape: Shape) {
        let (i, mesh) = self.shapes.solids.take(shape, Shape::mesh);
        self.draw_borrowed_mesh(&mesh, true, false, None);
        self.shapes.solids.put(i, mesh);
    }

    /// `glutWire*`: `shape`'s wire, kept between draws, drawn as the provided
    /// `glut_wire_*` methods draw it.
    pub(super) fn glut_wire(&mut self, shape: Shape) {
        let (i, wire) = self.shapes.wires.take(shape, Shape::wire);
        wire.draw(self);
        self.shapes.wires.put(i, wire);
    }

    /// The client-array calls of [`crate::api::draw_mesh_arrays`] (the same state changes,
    /// errors and pixels), with the arrays filled in the context's own memory rather than
    /// copied from temporary ones: the same draw again allocates nothing.
    fn draw_mesh_arrays(&mut self, mesh: &Mesh, normals: bool, color: Option<[f32; 4]>) {
        let Ok(count) = i32::try_from(mesh.triangles.len() * 3) else {
            return;
        };
        if count == 0 {
            return;
        }
        // Outside begin/end (checked by the caller), so every call below succeeds: these
        // are their effects.
        let set = |a: &mut super::Array, size: usize, data: &mut dyn Iterator<Item = f32>| {
            a.enabled = true;
            a.data.clear();
            a.data.extend(data);
            a.size = size;
            a.stride = size;
        };
        set(
            &mut self.vertex_array,
            3,
            &mut mesh.positions.iter().flat_map(|p| p.to_array()),
        );
        if normals {
            set(
                &mut self.normal_array,
                3,
                &mut mesh.normals.iter().flat_map(|n| n.to_array()),
            );
        }
        if let Some(c) = color {
            set(
                &mut self.color_array,
                4,
                &mut (0..mesh.positions.len()).flat_map(|_| c),
            );
        }
        let mut indices = std::mem::take(&mut self.work.mesh_indices);
        indices.clear();
        indices.extend(mesh.triangles.iter().flatten().copied());
        self.draw_elements(TRIANGLES, count, UNSIGNED_INT, &indices);
        self.work.mesh_indices = indices;
        self.vertex_array.enabled = false;
        self.normal_array.enabled = false;
        if color.is_some() {
            self.color_array.enabled = false;
        }
    }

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
    /// With `colors` (one per mesh vertex, lit), each vertex's colour is tracked under
    /// COLOR_MATERIAL ([`Coloring::Tracked`] with [`Context::tracking`]).
    pub(super) fn shade_mesh(
        &mut self,
        mesh: &Mesh,
        normals: NormalSource,
        state: illume_raster::DrawState,
        material: [Material; 2],
        unlit: illume_math::Vec4,
        colors: Option<&[illume_math::Vec4]>,
    ) {
        self.shade_draws += 1;
        let projection = self.projection_top();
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
        let tracking = self.tracking();
        let coloring = if self.caps.lighting {
            match colors {
                Some(colors) => Coloring::Tracked {
                    lighting: &self.lit,
                    tracking,
                    colors,
                },
                None => Coloring::Lit(&self.lit),
            }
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
