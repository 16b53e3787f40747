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

/// Enables the vertex and normal arrays of `mesh`, calls `draw`, disables both (as
/// freeglut's `fghDrawGeometryWire11`).
fn with_arrays<G: Gl + ?Sized>(gl: &mut G, mesh: &Mesh, draw: impl FnOnce(&mut G)) {
    if mesh.positions.is_empty() {
        return;
    }
    let positions: Vec<f32> = mesh.positions.iter().flat_map(|p| p.to_array()).collect();
    let normals: Vec<f32> = mesh.normals.iter().flat_map(|n| n.to_array()).collect();
    gl.enable_client_state(VERTEX_ARRAY);
    gl.enable_client_state(NORMAL_ARRAY);
    gl.vertex_pointer(3, FLOAT, 0, &positions);
    gl.normal_pointer(FLOAT, 0, &normals);
    draw(gl);
    gl.disable_client_state(VERTEX_ARRAY);
    gl.disable_client_state(NORMAL_ARRAY);
}

/// `glDrawElements(mode, ...)` of each `part`-long run of `indices`.
fn draw_parts<G: Gl + ?Sized>(gl: &mut G, mode: u32, indices: &[u32], part: usize) {
    if part == 0 {
        return;
    }
    for run in indices.chunks_exact(part) {
        gl.draw_elements(mode, part as i32, UNSIGNED_INT, run);
    }
}

/// `glutWireSphere(radius, slices, stacks)`: nothing for `slices < 1` or `stacks < 2`.
pub fn sphere<G: Gl + ?Sized>(gl: &mut G, radius: f64, slices: i32, stacks: i32) {
    let (Ok(slices), Ok(stacks)) = (u32::try_from(slices), u32::try_from(stacks)) else {
        return;
    };
    let mesh = illume_mesh::sphere(radius as f32, slices, stacks);
    let last = mesh.positions.len().saturating_sub(1) as u32;
    with_arrays(gl, &mesh, |gl| {
        let mut slice_idx = Vec::new();
        for i in 0..slices {
            slice_idx.push(0);
            slice_idx.extend((0..stacks - 1).map(|j| 1 + i + j * slices));
            slice_idx.push(last);
        }
        draw_parts(gl, LINE_STRIP, &slice_idx, stacks as usize + 1);
        let stack_idx: Vec<u32> = (0..stacks - 1)
            .flat_map(|i| (0..slices).map(move |j| 1 + i * slices + j))
            .collect();
        draw_parts(gl, LINE_LOOP, &stack_idx, slices as usize);
    });
}

/// `glutWireCone(base, height, slices, stacks)`: nothing for `slices < 1` or
/// `stacks < 1`.
pub fn cone<G: Gl + ?Sized>(gl: &mut G, base: f64, height: f64, slices: i32, stacks: i32) {
    let (Ok(slices), Ok(stacks)) = (u32::try_from(slices), u32::try_from(stacks)) else {
        return;
    };
    let mesh = illume_mesh::cone(base as f32, height as f32, slices, stacks);
    with_arrays(gl, &mesh, |gl| {
        let slice_idx: Vec<u32> = (0..slices)
            .flat_map(|i| [1 + i + slices, 1 + i + (stacks + 1) * slices])
            .collect();
        draw_parts(gl, LINES, &slice_idx, 2 * slices as usize);
        let stack_idx: Vec<u32> = (0..stacks)
            .flat_map(|i| (0..slices).map(move |j| 1 + (i + 1) * slices + j))
            .collect();
        draw_parts(gl, LINE_LOOP, &stack_idx, slices as usize);
    });
}

/// `glutWireTorus(inner, outer, sides, rings)`: nothing for `sides < 2` or `rings < 2`.
pub fn torus<G: Gl + ?Sized>(gl: &mut G, inner: f64, outer: f64, sides: i32, rings: i32) {
    let (Ok(sides), Ok(rings)) = (u32::try_from(sides), u32::try_from(rings)) else {
        return;
    };
    let mesh = illume_mesh::torus(inner as f32, outer as f32, sides, rings);
    with_arrays(gl, &mesh, |gl| {
        let ring_idx: Vec<u32> = (0..rings)
            .flat_map(|j| (0..sides).map(move |i| j * sides + i))
            .collect();
        draw_parts(gl, LINE_LOOP, &ring_idx, sides as usize);
        let side_idx: Vec<u32> = (0..sides)
            .flat_map(|i| (0..rings).map(move |j| j * sides + i))
            .collect();
        draw_parts(gl, LINE_LOOP, &side_idx, rings as usize);
    });
}

/// `glutWireCube(size)`: a line loop per face, `glDrawArrays(GL_LINE_LOOP, 4f, 4)`.
pub fn cube<G: Gl + ?Sized>(gl: &mut G, size: f64) {
    let mesh = illume_mesh::cube(size as f32);
    with_arrays(gl, &mesh, |gl| {
        for face in 0..6 {
            gl.draw_arrays(LINE_LOOP, 4 * face, 4);
        }
    });
}

/// freeglut's wire subdivision of a teapot patch.
const TEAPOT_WIRE_SUBDIVISIONS: u32 = 10;

/// `glutWireTeapot(size)`: 32 patches of 10 x 10 samples; for each patch a line strip
/// per column (constant v), then for each patch a line strip per row.
pub fn teapot<G: Gl + ?Sized>(gl: &mut G, size: f64) {
    let n = TEAPOT_WIRE_SUBDIVISIONS;
    let mesh = illume_mesh::teapot(size as f32, n);
    let patches = mesh.positions.len() as u32 / (n * n);
    with_arrays(gl, &mesh, |gl| {
        let mut idx = Vec::new();
        for p in 0..patches {
            let base = n * n * p;
            for c in 0..n {
                idx.extend((0..n).map(|r| base + r * n + c));
            }
        }
        for p in 0..patches {
            let base = n * n * p;
            for r in 0..n {
                idx.extend((0..n).map(|c| base + r * n + c));
            }
        }
        draw_parts(gl, LINE_STRIP, &idx, n as usize);
    });
}

/// `glutWireCylinder(radius, height, slices, stacks)`: nothing for `slices < 1` or
/// `stacks < 1`.
pub fn cylinder<G: Gl + ?Sized>(gl: &mut G, radius: f64, height: f64, slices: i32, stacks: i32) {
    let (Ok(slices), Ok(stacks)) = (u32::try_from(slices), u32::try_from(stacks)) else {
        return;
    };
    let mesh = illume_mesh::cylinder(radius as f32, height as f32, slices, stacks);
    with_arrays(gl, &mesh, |gl| {
        let slice_idx: Vec<u32> = (0..slices)
            .flat_map(|i| [1 + i + slices, 1 + i + (stacks + 1) * slices])
            .collect();
        draw_parts(gl, LINES, &slice_idx, 2 * slices as usize);
        let stack_idx: Vec<u32> = (0..=stacks)
            .flat_map(|i| (0..slices).map(move |j| 1 + (i + 1) * slices + j))
            .collect();
        draw_parts(gl, LINE_LOOP, &stack_idx, slices as usize);
    });
}

/// A line loop per face of a flat-faced `mesh` whose vertices run `face.corners()` per
/// face (freeglut's `fghDrawGeometryWire` without indices).
fn face_loops<G: Gl + ?Sized>(gl: &mut G, mesh: &Mesh, face: illume_mesh::FaceSize) {
    let k = face.corners() as usize;
    let Ok(faces) = i32::try_from(mesh.positions.len() / k) else {
        return;
    };
    with_arrays(gl, mesh, |gl| {
        for f in 0..faces {
            gl.draw_arrays(LINE_LOOP, f * k as i32, k as i32);
        }
    });
}

/// `glutWireTetrahedron()`: 4 line loops of 3.
pub fn tetrahedron<G: Gl + ?Sized>(gl: &mut G) {
    let triangles = illume_mesh::FaceSize::of_triangles();
    face_loops(gl, &illume_mesh::tetrahedron(), triangles);
}

/// `glutWireOctahedron()`: 8 line loops of 3.
pub fn octahedron<G: Gl + ?Sized>(gl: &mut G) {
    let triangles = illume_mesh::FaceSize::of_triangles();
    face_loops(gl, &illume_mesh::octahedron(), triangles);
}

/// `glutWireDodecahedron()`: 12 line loops of 5.
pub fn dodecahedron<G: Gl + ?Sized>(gl: &mut G) {
    let pentagons = illume_mesh::FaceSize::of_dodecahedron();
    face_loops(gl, &illume_mesh::dodecahedron(), pentagons);
}

/// `glutWireIcosahedron()`: 20 line loops of 3.
pub fn icosahedron<G: Gl + ?Sized>(gl: &mut G) {
    let triangles = illume_mesh::FaceSize::of_triangles();
    face_loops(gl, &illume_mesh::icosahedron(), triangles);
}

/// `glutWireRhombicDodecahedron()`: 12 line loops of 4.
pub fn rhombic_dodecahedron<G: Gl + ?Sized>(gl: &mut G) {
    let rhombi = illume_mesh::FaceSize::of_rhombic_dodecahedron();
    face_loops(gl, &illume_mesh::rhombic_dodecahedron(), rhombi);
}

/// `glutWireSierpinskiSponge(num_levels, offset, scale)`: a line loop of 3 per face of
/// its `4^num_levels` tetrahedra; nothing for a negative level.
pub fn sierpinski_sponge<G: Gl + ?Sized>(
    gl: &mut G,
    num_levels: i32,
    offset: [f64; 3],
    scale: f64,
) {
    let mesh = illume_mesh::sierpinski_sponge(num_levels, offset, scale as f32);
    face_loops(gl, &mesh, illume_mesh::FaceSize::of_triangles());
}
