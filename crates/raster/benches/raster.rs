//! Rasterizing one triangle of a given size (setup + coverage + depth + colour write).
#![allow(missing_docs)]

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use illume_math::Vec4;
use illume_raster::{Bins, DrawState, Fragment, Framebuffer, Vertex, draw};

fn triangles(c: &mut Criterion) {
    let mut group = c.benchmark_group("rasterize triangle");
    let (w, h) = (1024u32, 1024u32);
    let mut fb = Framebuffer::new(w, h);
    let mut bins = Bins::default();
    for size in [2.0f32, 8.0, 32.0, 128.0, 512.0] {
        // A right triangle with legs of `size` pixels: size^2 / 2 pixels.
        let clip = |x: f32, y: f32| {
            Vec4::new(x / w as f32 * 2.0 - 1.0, y / h as f32 * 2.0 - 1.0, 0.0, 1.0)
        };
        let v = |x: f32, y: f32, c: Vec4| Vertex {
            clip: clip(x, y),
            varying: c,
        };
        let verts = [
            v(100.3, 100.7, Vec4::new(1.0, 0.0, 0.0, 1.0)),
            v(100.3 + size, 100.7, Vec4::new(0.0, 1.0, 0.0, 1.0)),
            v(100.3, 100.7 + size, Vec4::new(0.0, 0.0, 1.0, 1.0)),
        ];
        let state = DrawState {
            depth_test: false,
            ..DrawState::default()
        };
        group.bench_with_input(BenchmarkId::from_parameter(size), &verts, |b, verts| {
            let shader = |f: &Fragment<Vec4>| f.varying;
            b.iter(|| draw(&mut fb, &state, verts, &[[0, 1, 2]], &shader, &mut bins));
        });
    }
    group.finish();
}

criterion_group!(benches, triangles);
criterion_main!(benches);
