//! Rasterizing one triangle of a given size (setup + coverage + depth + colour write), and
//! a dense mesh of small triangles (the per-triangle cost: set-up, binning, the raster loop).
#![allow(missing_docs)]

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use illume_math::Vec4;
use illume_math::lanes::Lane;
use illume_raster::{Bins, DrawState, Fragment, Framebuffer, Span, SpanShader, Vertex, draw};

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

/// Gouraud in lanes: `sum_i w_i c_i` per channel, as illume-shade's smooth shader.
struct Smooth;

impl SpanShader<Vec4> for Smooth {
    fn fragment(&self, f: &Fragment<Vec4>) -> Vec4 {
        f.varying
    }
    fn span(&self, s: &Span<'_, Vec4>) -> [Lane; 4] {
        let [a, b, c] = s.varying;
        let w = &s.weights;
        core::array::from_fn(|i| {
            core::array::from_fn(|k| a[i] * w[0][k] + b[i] * w[1][k] + c[i] * w[2][k])
        })
    }
}

/// A 1920 x 1080 frame of a regular grid of 2 x 256 x 512 = 262,144 triangles of about
/// 4 x 4 pixels (the dense bench scene's triangle count and size), cleared and drawn
/// with depth test, Gouraud colours.
fn dense(c: &mut Criterion) {
    let (w, h) = (1920u32, 1080u32);
    let (cols, rows) = (512u32, 256u32);
    let mut verts = Vec::new();
    for j in 0..=rows {
        for i in 0..=cols {
            let (u, v) = (i as f32 / cols as f32, j as f32 / rows as f32);
            // Bulging in depth, so that the depth test has work.
            let z = (u - 0.5) * (u - 0.5) + (v - 0.5) * (v - 0.5) - 0.3;
            verts.push(Vertex {
                clip: Vec4::new(u * 2.2 - 1.1, v * 2.2 - 1.1, z, 1.0),
                varying: Vec4::new(u, v, 1.0 - u, 1.0),
            });
        }
    }
    let at = |i: u32, j: u32| j * (cols + 1) + i;
    let mut tris = Vec::new();
    for j in 0..rows {
        for i in 0..cols {
            tris.push([at(i, j), at(i + 1, j), at(i + 1, j + 1)]);
            tris.push([at(i, j), at(i + 1, j + 1), at(i, j + 1)]);
        }
    }
    let mut fb = Framebuffer::new(w, h);
    let mut bins = Bins::default();
    let state = DrawState {
        clear_first: Some([0, 0, 0, 255]),
        ..DrawState::default()
    };
    c.bench_function("dense 262k triangles 1920x1080", |b| {
        b.iter(|| draw(&mut fb, &state, &verts, &tris, &Smooth, &mut bins));
    });
}

criterion_group!(benches, triangles, dense);
criterion_main!(benches);
