//! Many small draws per frame on one `Context`: 400 `glutSolidCube`s, each under its own
//! modelview and material, merged into one rasterizer draw per run of equal raster
//! state (the default) or kept apart by a `glFlush` after each (what every draw cost
//! before merging), side by side.
#![allow(missing_docs)]

use criterion::{Criterion, criterion_group, criterion_main};
use illume_gl::*;

/// One frame of `n` cubes in a grid; `separate` flushes after every cube.
fn frame(gl: &mut Context, n: usize, separate: bool) {
    gl.clear(COLOR_BUFFER_BIT | DEPTH_BUFFER_BIT | STENCIL_BUFFER_BIT);
    gl.matrix_mode(PROJECTION);
    gl.load_identity();
    gl.glu_perspective(50.0, 16.0 / 9.0, 1.0, 60.0);
    gl.matrix_mode(MODELVIEW);
    gl.load_identity();
    gl.glu_look_at(0.0, 0.0, 30.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    gl.lightfv(LIGHT0, POSITION, &[2.0, 5.0, 4.0, 1.0]);
    for k in 0..n {
        let (x, y) = ((k % 25) as f32 - 12.0, (k / 25) as f32 - 8.0);
        let c = [(k % 3) as f32 / 2.0, (k % 5) as f32 / 4.0, 0.6, 1.0];
        gl.materialfv(FRONT_AND_BACK, AMBIENT_AND_DIFFUSE, &c);
        gl.push_matrix();
        gl.translatef(x * 1.2, y * 1.2, 0.0);
        gl.rotatef(k as f32 * 17.0, 0.3, 1.0, 0.2);
        gl.glut_solid_cube(0.8);
        gl.pop_matrix();
        if separate {
            gl.flush();
        }
    }
    gl.finish();
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("400 cubes at 640x360");
    for (name, separate) in [("merged", false), ("separate", true)] {
        let mut gl = Context::new(640, 360);
        gl.enable(LIGHTING);
        gl.enable(LIGHT0);
        gl.enable(DEPTH_TEST);
        gl.enable(CULL_FACE);
        frame(&mut gl, 400, separate);
        g.bench_function(name, |b| b.iter(|| frame(&mut gl, 400, separate)));
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
