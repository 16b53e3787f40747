//! Times frames of one large mesh drawn with a colour array under `GL_COLOR_MATERIAL`
//! through [`illume_gl::Context`]: a sphere of `slices x stacks` (default 400 x 200,
//! 159,200 triangles) with `glVertexPointer`, `glNormalPointer`, `glColorPointer` and
//! `glDrawElements`, `GL_AMBIENT_AND_DIFFUSE` tracking a colour that changes from vertex
//! to vertex, one positional light with a specular term, 800 x 600.
//!
//! ```text
//! cargo run --release -p illume-gl --example color_material_frames -- [frames] [slices] [stacks]
//! ```
//!
//! Prints the minimum and median wall time of `frames`
//! (default 30) frames after one warm-up frame, in milliseconds, and a checksum of the
//! last frame's pixels (the same before and after a change that keeps the pixels).
#![allow(missing_docs)]

use std::io::Write;
use std::time::Instant;

use illume_gl::*;

fn main() {
    let arg = |i: usize, default: u32| {
        std::env::args()
            .nth(i)
            .and_then(|a| a.parse().ok())
            .unwrap_or(default)
    };
    let (frames, slices, stacks) = (arg(1, 30) as usize, arg(2, 400), arg(3, 200));
    let mesh = illume_mesh::sphere(1.0, slices, stacks);
    let positions: Vec<f32> = mesh.positions.iter().flat_map(|p| p.to_array()).collect();
    let normals: Vec<f32> = mesh.normals.iter().flat_map(|n| n.to_array()).collect();
    // A colour per vertex: a smooth function of the position, every vertex its own.
    let colors: Vec<f32> = mesh
        .positions
        .iter()
        .flat_map(|p| [0.5 + 0.5 * p.x, 0.5 + 0.5 * p.y, 0.5 + 0.5 * p.z, 1.0])
        .collect();
    let indices: Vec<u32> = mesh.triangles.iter().flatten().copied().collect();
    let count = i32::try_from(indices.len()).expect("fewer than 2^31 indices");

    let mut gl = Context::new(800, 600);
    gl.enable(LIGHTING);
    gl.enable(LIGHT0);
    gl.enable(DEPTH_TEST);
    gl.enable(CULL_FACE);
    gl.enable(COLOR_MATERIAL);
    gl.color_material(FRONT_AND_BACK, AMBIENT_AND_DIFFUSE);
    gl.materialfv(FRONT_AND_BACK, SPECULAR, &[0.6, 0.6, 0.6, 1.0]);
    gl.materialf(FRONT_AND_BACK, SHININESS, 24.0);
    gl.enable_client_state(VERTEX_ARRAY);
    gl.enable_client_state(NORMAL_ARRAY);
    gl.enable_client_state(COLOR_ARRAY);
    gl.vertex_pointer(3, FLOAT, 0, &positions);
    gl.normal_pointer(FLOAT, 0, &normals);
    gl.color_pointer(4, FLOAT, 0, &colors);

    let frame = |gl: &mut Context| {
        gl.clear(COLOR_BUFFER_BIT | DEPTH_BUFFER_BIT);
        gl.matrix_mode(PROJECTION);
        gl.load_identity();
        gl.glu_perspective(40.0, 800.0 / 600.0, 1.0, 20.0);
        gl.matrix_mode(MODELVIEW);
        gl.load_identity();
        gl.glu_look_at(0.0, 0.0, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
        gl.lightfv(LIGHT0, POSITION, &[2.0, 3.0, 4.0, 1.0]);
        gl.draw_elements(TRIANGLES, count, UNSIGNED_INT, &indices);
        gl.finish();
    };
    frame(&mut gl);
    let mut times = Vec::with_capacity(frames);
    for _ in 0..frames {
        let t = Instant::now();
        frame(&mut gl);
        times.push(t.elapsed().as_secs_f64() * 1e3);
    }
    times.sort_by(f64::total_cmp);
    let mut pixels = Vec::new();
    gl.read_top_down(&mut pixels);
    let checksum = pixels.iter().flatten().fold(0u64, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    });
    let mut out = std::io::stdout().lock();
    writeln!(
        out,
        "{} triangles, {frames} frames: min {:.2} ms, median {:.2} ms per frame; checksum {checksum:016x}",
        mesh.triangles.len(),
        times.first().copied().unwrap_or(0.0),
        times.get(times.len() / 2).copied().unwrap_or(0.0),
    )
    .expect("stdout");
}
