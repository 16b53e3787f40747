//! The lighting equation per vertex or pixel: the general `Lighting::eval` against the specialised
//! kernel, point by point, and the lane kernel `Specialised::eval_lanes`, `LANES` (16) points per call.
#![allow(missing_docs)]

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use illume_light::Light;
use illume_material::{Face, LANES, LightModel, Lighting, Material, Specialised};
use illume_math::{Mat4, Vec3, Vec4};

fn lighting(lights: usize, spot: bool) -> Lighting {
    let m = Material {
        specular: Vec4::ONE,
        shininess: 40.0,
        ..Material::default()
    };
    let mut l = Lighting::new(LightModel::default(), m, m);
    for i in 0..lights {
        let mut light = Light::gl_default(1);
        light.position = if i % 2 == 0 {
            Vec4::new(i as f32, 3.0, 1.0, 1.0)
        } else {
            Vec4::new(-1.0, 1.0, 1.0, 0.0)
        };
        light.specular = Vec4::ONE;
        if spot {
            light.spot_cutoff = 40.0;
            light.spot_exponent = 5.0;
            light.spot_direction = Vec3::new(0.0, -1.0, -1.0);
        }
        l.add_light(&light, Mat4::IDENTITY);
    }
    l
}

fn points() -> Vec<(Vec3, Vec3)> {
    (0..1024)
        .map(|i| {
            let t = i as f32 * 0.01;
            (
                Vec3::new(t.sin(), t.cos(), -4.0),
                Vec3::new(t.cos(), 0.3, t.sin()).normalize(),
            )
        })
        .collect()
}

/// The points in groups of [`LANES`], structure of arrays (position, normal).
type Group = ([[f32; LANES]; 3], [[f32; LANES]; 3]);

fn groups(pts: &[(Vec3, Vec3)]) -> Vec<Group> {
    pts.chunks_exact(LANES)
        .map(|c| {
            let mut p = [[0.0; LANES]; 3];
            let mut n = [[0.0; LANES]; 3];
            for (k, (pk, nk)) in c.iter().enumerate() {
                for i in 0..3 {
                    p[i][k] = pk[i];
                    n[i][k] = nk[i];
                }
            }
            (p, n)
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let pts = points();
    let grouped = groups(&pts);
    let mut group = c.benchmark_group("lighting 1024 points");
    for (name, n, spot) in [
        ("1 light", 1, false),
        ("3 lights", 3, false),
        ("1 spot", 1, true),
        ("8 lights", 8, false),
    ] {
        let general = lighting(n, spot);
        let fast = Specialised::new(&general);
        group.bench_with_input(BenchmarkId::new("general", name), &pts, |b, pts| {
            b.iter(|| {
                pts.iter()
                    .map(|&(p, n)| general.eval(p, n, Face::Front).color())
                    .sum::<Vec4>()
            });
        });
        group.bench_with_input(BenchmarkId::new("specialised", name), &pts, |b, pts| {
            b.iter(|| {
                pts.iter()
                    .map(|&(p, n)| fast.eval(p, n, Face::Front).color())
                    .sum::<Vec4>()
            });
        });
        group.bench_with_input(BenchmarkId::new("lanes", name), &grouped, |b, groups| {
            b.iter(|| {
                let mut acc = [0.0f32; LANES];
                for (p, n) in groups {
                    let c = fast.eval_lanes(p, n, Face::Front);
                    for k in 0..LANES {
                        acc[k] += c[0][k] + c[1][k] + c[2][k] + c[3][k];
                    }
                }
                acc
            });
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
