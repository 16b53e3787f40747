//! freeglut 3's wire shapes (`glutWireSphere`, `glutWireCone`, `glutWireTorus`,
//! `glutWireCube`, `glutWireTeapot`, `glutWireCylinder`, the polyhedra and the
//! Sierpinski sponge) as the GL calls freeglut makes for them: the
//! solid shape's vertices and normals (illume-mesh's, which are freeglut's bit for bit)
//! as client arrays, then `glDrawElements` (or `glDrawArrays`) of line strips, loops or
//! segments in freeglut's order, and both arrays disabled afterwards.
//!
//! - sphere: a line strip per slice from pole to pole, then a line loop per inner stack;
//! - cone: the slices as `GL_LINES` from the base ring to the apex ring, then a line
//!   loop per stack;
//! - torus: a line loop per ring, then a line loop per side;
//! - cylinder: as the cone, the slices as `GL_LINES` from the lowest side ring to the
//!   highest, then a line loop per side ring (`stacks + 1` of them);
//! - cube, tetrahedron, octahedron, dodecahedron, icosahedron, rhombic dodecahedron,
//!   Sierpinski sponge: a line loop per face, `glDrawArrays(GL_LINE_LOOP, k f, k)` over
//!   the solid's face-by-face vertices (`k` corners per face);
//! - teapot: 10 x 10 samples per patch (freeglut's wire subdivision), a line strip per
//!   row of each patch in one direction, then in the other.
//!
//! ```
//! use illume_gl::{Context, Gl, wire};
//! let mut gl = Context::new(32, 32);
//! wire::sphere(&mut gl, 0.8, 8, 4);
//! assert_eq!(gl.get_error(), illume_gl::NO_ERROR);
//! let mut px = vec![0u8; 32 * 32 * 4];
//! gl.read_pixels(0, 0, 32, 32, illume_gl::RGBA, illume_gl::UNSIGNED_BYTE, &mut px);
//! assert!(px.chunks(4).any(|p| p[0] == 255), "white lines");
//! ```

use crate::Gl;
use crate::consts::*;
use illume_mesh::Mesh;

/// One draw call of a wire shape.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Call {
    /// `glDrawElements(mode, count, GL_UNSIGNED_INT, &indices[start..start + count])`.
    Elements {
        mode: u32,
        start: usize,
        count: usize,
    },
    /// `glDrawArrays(GL_LINE_LOOP, first, count)`.
    Loop { first: i32, count: i32 },
}

/// A wire shape as freeglut draws it: the solid's vertices and normals as packed floats,
/// the indices of its strips and loops, and its draw calls in freeglut's order.
///
/// Built once ([`Wire::sphere`], ...) and drawn any number of times ([`Wire::draw`]);
/// the free functions of this module build and draw in one go. illume's
/// [`crate::Context`] keeps the wires of the `glutWire*` calls it has drawn, so that
/// drawing them again allocates nothing.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Wire {
    positions: Vec<f32>,
    normals: Vec<f32>,
    indices: Vec<u32>,
    calls: Vec<Call>,
}

impl Wire {
    /// The wire of `mesh`'s vertices, with no calls yet.
    fn of(mesh: &Mesh) -> Wire {
        Wire {
            positions: mesh.positions.iter().flat_map(|p| p.to_array()).collect(),
            normals: mesh.normals.iter().flat_map(|n| n.to_array()).collect(),
            indices: Vec::new(),
            calls: Vec::new(),
        }
    }

    /// Appends `indices` as `glDrawElements(mode, ...)` calls of `part` indices each.
    fn parts(&mut self, mode: u32, indices: impl IntoIterator<Item = u32>, part: usize) {
        let start = self.indices.len();
        self.indices.extend(indices);
        if part == 0 {
            self.indices.truncate(start);
            return;
        }
        let runs = (self.indices.len() - start) / part;
        self.indices.truncate(start + runs * part);
        self.calls.extend((0..runs).map(|r| Call::Elements {
            mode,
            start: start + r * part,
            count: part,
        }));
    }

    /// How many vertices the draw's arrays hold: the elements a colour array the program
    /// left enabled is read for (`positions().len() / 3`).
    pub fn vertex_count(&self) -> usize {
        self.positions.len() / 3
    }

    /// Makes freeglut's calls (`fghDrawGeometryWire11`): enables the vertex and normal
    /// arrays, points them at the shape's, makes the draw calls and disables both arrays.
    /// An empty shape makes no call.
    pub fn draw<G: Gl + ?Sized>(&self, gl: &mut G) {
        if self.positions.is_empty() {
            return;
        }
        gl.enable_client_state(VERTEX_ARRAY);
        gl.enable_client_state(NORMAL_ARRAY);
        gl.vertex_pointer(3, FLOAT, 0, &self.positions);
        gl.normal_pointer(FLOAT, 0, &self.normals);
        for &call in &self.calls {
            match call {
                Call::Elements { mode, start, count } => {
                    let run = &self.indices[start..start + count];
                    gl.draw_elements(mode, count as i32, UNSIGNED_INT, run);
                }
                Call::Loop { first, count } => gl.draw_arrays(LINE_LOOP, first, count),
            }
        }
        gl.disable_client_state(VERTEX_ARRAY);
        gl.disable_client_state(NORMAL_ARRAY);
    }

    /// `glutWireSphere(radius, slices, stacks)`: a line strip per slice from pole to pole
    /// (`stacks + 1` vertices), then a line loop per inner stack (`slices` vertices);
    /// empty for `slices < 1` or `stacks < 2`.
    pub fn sphere(radius: f64, slices: i32, stacks: i32) -> Wire {
        let (Ok(slices), Ok(stacks)) = (u32::try_from(slices), u32::try_from(stacks)) else {
            return Wire::default();
        };
        let mesh = illume_mesh::sphere(radius as f32, slices, stacks);
        if mesh.positions.is_empty() || stacks < 1 {
            return Wire::default();
        }
        let last = mesh.positions.len() as u32 - 1;
        let mut w = Wire::of(&mesh);
        let strips = (0..slices).flat_map(|i| {
            std::iter::once(0)
                .chain((0..stacks - 1).map(move |j| 1 + i + j * slices))
                .chain([last])
        });
        w.parts(LINE_STRIP, strips, stacks as usize + 1);
        let loops = (0..stacks - 1).flat_map(|i| (0..slices).map(move |j| 1 + i * slices + j));
        w.parts(LINE_LOOP, loops, slices as usize);
        w
    }

    /// `glutWireCone(base, height, slices, stacks)`: the slices as one `GL_LINES` call
    /// from the base ring to the apex ring, then a line loop per stack; empty for
    /// `slices < 1` or `stacks < 1`.
    pub fn cone(base: f64, height: f64, slices: i32, stacks: i32) -> Wire {
        let (Ok(slices), Ok(stacks)) = (u32::try_from(slices), u32::try_from(stacks)) else {
            return Wire::default();
        };
        let mesh = illume_mesh::cone(base as f32, height as f32, slices, stacks);
        Wire::of(&mesh).slices_and_rings(slices, stacks, stacks)
    }

    /// `glutWireCylinder(radius, height, slices, stacks)`: as the cone, the slices as
    /// `GL_LINES` from the lowest side ring to the highest, then a line loop per side ring
    /// (`stacks + 1` of them); empty for `slices < 1` or `stacks < 1`.
    pub fn cylinder(radius: f64, height: f64, slices: i32, stacks: i32) -> Wire {
        let (Ok(slices), Ok(stacks)) = (u32::try_from(slices), u32::try_from(stacks)) else {
            return Wire::default();
        };
        let mesh = illume_mesh::cylinder(radius as f32, height as f32, slices, stacks);
        Wire::of(&mesh).slices_and_rings(slices, stacks, stacks + 1)
    }

    /// The cone's and cylinder's calls: `GL_LINES` from ring 1 to ring `stacks + 1`
    /// (after the centre vertex and the base ring), then a loop per ring `1..=rings`.
    fn slices_and_rings(mut self, slices: u32, stacks: u32, rings: u32) -> Wire {
        if self.positions.is_empty() {
            return Wire::default();
        }
        let lines = (0..slices).flat_map(|i| [1 + i + slices, 1 + i + (stacks + 1) * slices]);
        self.parts(LINES, lines, 2 * slices as usize);
        let loops = (0..rings).flat_map(|i| (0..slices).map(move |j| 1 + (i + 1) * slices + j));
        self.parts(LINE_LOOP, loops, slices as usize);
        self
    }

    /// `glutWireTorus(inner, outer, sides, rings)`: a line loop per ring, then a line
    /// loop per side; empty for `sides < 2` or `rings < 2`.
    pub fn torus(inner: f64, outer: f64, sides: i32, rings: i32) -> Wire {
        let (Ok(sides), Ok(rings)) = (u32::try_from(sides), u32::try_from(rings)) else {
            return Wire::default();
        };
        let mesh = illume_mesh::torus(inner as f32, outer as f32, sides, rings);
        if mesh.positions.is_empty() {
            return Wire::default();
        }
        let mut w = Wire::of(&mesh);
        let ring_loops = (0..rings).flat_map(|j| (0..sides).map(move |i| j * sides + i));
        w.parts(LINE_LOOP, ring_loops, sides as usize);
        let side_loops = (0..sides).flat_map(|i| (0..rings).map(move |j| j * sides + i));
        w.parts(LINE_LOOP, side_loops, rings as usize);
        w
    }

    /// `glutWireCube(size)`: a line loop per face, `glDrawArrays(GL_LINE_LOOP, 4f, 4)`.
    pub fn cube(size: f64) -> Wire {
        Wire::face_loops(&illume_mesh::cube(size as f32), 4)
    }

    /// `glutWireTeapot(size)`: 32 patches of 10 x 10 samples; for each patch a line strip
    /// per column (constant v), then for each patch a line strip per row.
    pub fn teapot(size: f64) -> Wire {
        let n = TEAPOT_WIRE_SUBDIVISIONS;
        let mesh = illume_mesh::teapot(size as f32, n);
        let patches = mesh.positions.len() as u32 / (n * n);
        let mut w = Wire::of(&mesh);
        let columns = (0..patches)
            .flat_map(|p| (0..n).flat_map(move |c| (0..n).map(move |r| n * n * p + r * n + c)));
        let rows = (0..patches)
            .flat_map(|p| (0..n).flat_map(move |r| (0..n).map(move |c| n * n * p + r * n + c)));
        w.parts(LINE_STRIP, columns.chain(rows), n as usize);
        w
    }

    /// A line loop per face of a flat-faced `mesh` whose vertices run `corners` per face
    /// (freeglut's `fghDrawGeometryWire` without indices).
    fn face_loops(mesh: &Mesh, corners: u32) -> Wire {
        let mut w = Wire::of(mesh);
        let k = corners as usize;
        let faces = i32::try_from(mesh.positions.len() / k.max(1)).unwrap_or(0);
        w.calls.extend((0..faces).map(|f| Call::Loop {
            first: f * k as i32,
            count: k as i32,
        }));
        w
    }

    /// `glutWireTetrahedron()`: 4 line loops of 3.
    pub fn tetrahedron() -> Wire {
        Wire::face_loops(&illume_mesh::tetrahedron(), 3)
    }

    /// `glutWireOctahedron()`: 8 line loops of 3.
    pub fn octahedron() -> Wire {
        Wire::face_loops(&illume_mesh::octahedron(), 3)
    }

    /// `glutWireDodecahedron()`: 12 line loops of 5.
    pub fn dodecahedron() -> Wire {
        let pentagons = illume_mesh::FaceSize::of_dodecahedron();
        Wire::face_loops(&illume_mesh::dodecahedron(), pentagons.corners())
    }

    /// `glutWireIcosahedron()`: 20 line loops of 3.
    pub fn icosahedron() -> Wire {
        Wire::face_loops(&illume_mesh::icosahedron(), 3)
    }

    /// `glutWireRhombicDodecahedron()`: 12 line loops of 4.
    pub fn rhombic_dodecahedron() -> Wire {
        let rhombi = illume_mesh::FaceSize::of_rhombic_dodecahedron();
        Wire::face_loops(&illume_mesh::rhombic_dodecahedron(), rhombi.corners())
    }

    /// `glutWireSierpinskiSponge(num_levels, offset, scale)`: a line loop of 3 per face
    /// of its `4^num_levels` tetrahedra; empty for a negative level.
    pub fn sierpinski_sponge(num_levels: i32, offset: [f64; 3], scale: f64) -> Wire {
        let mesh = illume_mesh::sierpinski_sponge(num_levels, offset, scale as f32);
        Wire::face_loops(&mesh, 3)
    }
}

/// freeglut's wire subdivision of a teapot patch.
const TEAPOT_WIRE_SUBDIVISIONS: u32 = 10;

/// `glutWireSphere(radius, slices, stacks)` on `gl` ([`Wire::sphere`]).
pub fn sphere<G: Gl + ?Sized>(gl: &mut G, radius: f64, slices: i32, stacks: i32) {
    Wire::sphere(radius, slices, stacks).draw(gl);
}

/// `glutWireCone(base, height, slices, stacks)` on `gl` ([`Wire::cone`]).
pub fn cone<G: Gl + ?Sized>(gl: &mut G, base: f64, height: f64, slices: i32, stacks: i32) {
    Wire::cone(base, height, slices, stacks).draw(gl);
}

/// `glutWireTorus(inner, outer, sides, rings)` on `gl` ([`Wire::torus`]).
pub fn torus<G: Gl + ?Sized>(gl: &mut G, inner: f64, outer: f64, sides: i32, rings: i32) {
    Wire::torus(inner, outer, sides, rings).draw(gl);
}

/// `glutWireCube(size)` on `gl` ([`Wire::cube`]).
pub fn cube<G: Gl + ?Sized>(gl: &mut G, size: f64) {
    Wire::cube(size).draw(gl);
}

/// `glutWireTeapot(size)` on `gl` ([`Wire::teapot`]).
pub fn teapot<G: Gl + ?Sized>(gl: &mut G, size: f64) {
    Wire::teapot(size).draw(gl);
}

/// `glutWireCylinder(radius, height, slices, stacks)` on `gl` ([`Wire::cylinder`]).
pub fn cylinder<G: Gl + ?Sized>(gl: &mut G, radius: f64, height: f64, slices: i32, stacks: i32) {
    Wire::cylinder(radius, height, slices, stacks).draw(gl);
}

/// `glutWireTetrahedron()` on `gl` ([`Wire::tetrahedron`]).
pub fn tetrahedron<G: Gl + ?Sized>(gl: &mut G) {
    Wire::tetrahedron().draw(gl);
}

/// `glutWireOctahedron()` on `gl` ([`Wire::octahedron`]).
pub fn octahedron<G: Gl + ?Sized>(gl: &mut G) {
    Wire::octahedron().draw(gl);
}

/// `glutWireDodecahedron()` on `gl` ([`Wire::dodecahedron`]).
pub fn dodecahedron<G: Gl + ?Sized>(gl: &mut G) {
    Wire::dodecahedron().draw(gl);
}

/// `glutWireIcosahedron()` on `gl` ([`Wire::icosahedron`]).
pub fn icosahedron<G: Gl + ?Sized>(gl: &mut G) {
    Wire::icosahedron().draw(gl);
}

/// `glutWireRhombicDodecahedron()` on `gl` ([`Wire::rhombic_dodecahedron`]).
pub fn rhombic_dodecahedron<G: Gl + ?Sized>(gl: &mut G) {
    Wire::rhombic_dodecahedron().draw(gl);
}

/// `glutWireSierpinskiSponge(num_levels, offset, scale)` on `gl`
/// ([`Wire::sierpinski_sponge`]).
pub fn sierpinski_sponge<G: Gl + ?Sized>(
    gl: &mut G,
    num_levels: i32,
    offset: [f64; 3],
    scale: f64,
) {
    Wire::sierpinski_sponge(num_levels, offset, scale).draw(gl);
}
