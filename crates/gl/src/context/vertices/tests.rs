//! Shared vertices ([`Recent`]) of immediate mode and `glDrawArrays`: each call's or
//! element's index names a vertex with its bits, and a primitive drawn from shared
//! vertices gives the pixels of one drawn from a copy per call or element.

use super::*;
use crate::Gl;
use proptest::prelude::*;

fn vtx(p: [f32; 4], n: [f32; 3], c: [f32; 4], material: u32) -> Vtx {
    Vtx {
        position: Vec4::from_array(p),
        normal: Vec3::from_array(n),
        color: Vec4::from_array(c),
        material,
    }
}

#[test]
fn only_vertices_with_the_same_bits_are_shared() {
    let (mut recent, mut verts) = (Recent::default(), Vec::new());
    let a = vtx([1.0, 2.0, 3.0, 1.0], [0.0, 0.0, 1.0], [1.0; 4], 0);
    let nan = vtx([f32::NAN, 2.0, 3.0, 1.0], [0.0, 0.0, 1.0], [1.0; 4], 0);
    let minus_zero = vtx([1.0, 2.0, 3.0, 1.0], [-0.0, 0.0, 1.0], [1.0; 4], 0);
    let other_color = vtx(
        [1.0, 2.0, 3.0, 1.0],
        [0.0, 0.0, 1.0],
        [0.5, 1.0, 1.0, 1.0],
        0,
    );
    let other_material = vtx([1.0, 2.0, 3.0, 1.0], [0.0, 0.0, 1.0], [1.0; 4], 1);
    let other_w = vtx([1.0, 2.0, 3.0, 2.0], [0.0, 0.0, 1.0], [1.0; 4], 0);
    let calls = [
        a,
        nan,
        a,
        minus_zero,
        nan,
        other_color,
        other_material,
        other_w,
        a,
    ];
    let got: Vec<u32> = calls.iter().map(|&v| recent.index(&mut verts, v)).collect();
    // The last three have `a`'s position and normal, so its slot: the last `a` is not
    // found, and stored again.
    assert_eq!(got, [0, 1, 0, 2, 1, 3, 4, 5, 6]);
    assert_eq!(verts.len(), 7);
}

/// `Alike`-style bits of a vertex, to compare whole vertices in assertions.
fn bits(v: &Vtx) -> Vec<u32> {
    let mut b: Vec<u32> = v.position.to_array().map(f32::to_bits).to_vec();
    b.extend(v.normal.to_array().map(f32::to_bits));
    b.extend(v.color.to_array().map(f32::to_bits));
    b.push(v.material);
    b
}

proptest! {
    /// Whatever the table's collisions (pools far larger than its slots, and slots left
    /// from earlier primitives), every call's index names a vertex with its bits, a
    /// vertex named again at once is shared, and no more vertices are stored than named.
    #[test]
    fn every_index_names_a_vertex_with_the_calls_bits(
        pool in 1usize..20_000,
        picks in proptest::collection::vec(any::<u32>(), 1..6000),
        primitives in 1usize..3,
    ) {
        let mut recent = Recent::default();
        for _ in 0..primitives {
            let mut verts = Vec::new();
            let mut last = None;
            for &k in &picks {
                let k = k as usize % pool;
                let f = k as f32;
                let v = vtx([f, f * 0.5, -f, 1.0], [0.0, 1.0, f], [0.5; 4], (k % 3) as u32);
                let i = recent.index(&mut verts, v);
                prop_assert!((i as usize) < verts.len());
                prop_assert_eq!(bits(&verts[i as usize]), bits(&v));
                if let Some((lk, li)) = last && lk == k {
                    prop_assert_eq!(i, li, "a vertex named again at once is shared");
                }
                last = Some((k, i));
            }
            prop_assert!(verts.len() <= picks.len());
        }
    }
}

/// A grid of `n x n` quads over `[-0.9, 0.9]^2`, bent in z, as the vertex order of `mode`
/// (each grid point named by every primitive that uses it).
fn grid(mode: u32, n: usize) -> Vec<(Vec4, Vec3)> {
    let point = |i: usize, j: usize| {
        let (x, y) = (
            -0.9 + 1.8 * i as f32 / n as f32,
            -0.9 + 1.8 * j as f32 / n as f32,
        );
        let z = 0.3 * (x * 3.0).sin() * (y * 2.0).cos();
        let normal = Vec3::new(-0.9 * (x * 3.0).cos(), 0.6 * (y * 2.0).sin(), 1.0);
        (Vec4::new(x, y, z, 1.0), normal.normalize())
    };
    let mut out = Vec::new();
    for j in 0..n {
        for i in 0..n {
            let q = [
                point(i, j),
                point(i + 1, j),
                point(i + 1, j + 1),
                point(i, j + 1),
            ];
            match mode {
                TRIANGLES => out.extend([q[0], q[1], q[2], q[0], q[2], q[3]]),
                QUADS => out.extend(q),
                LINES => out.extend([q[0], q[1], q[1], q[2]]),
                TRIANGLE_STRIP | QUAD_STRIP => {}
                // Each quad's first two corners: the second is the next quad's first.
                _ => out.extend([q[0], q[1]]),
            }
        }
        if mode == TRIANGLE_STRIP || mode == QUAD_STRIP {
            // One strip zig-zagging along the rows (degenerate turns included).
            out.extend((0..=n).flat_map(|i| [point(i, j), point(i, j + 1)]));
        }
    }
    out
}

/// The pixels of `mode`'s grid drawn in immediate mode (or by `glDrawArrays` from client
/// arrays), with sharing on or off; how many vertices the draw stored.
fn draw(mode: u32, variant: usize, arrays: bool, share: bool) -> (Vec<[u8; 4]>, usize) {
    let mut gl = Context::new(96, 80);
    gl.recent.off = !share;
    gl.work.gathered.recent.off = !share;
    gl.enable(DEPTH_TEST);
    gl.enable(LIGHTING);
    gl.enable(LIGHT0);
    gl.lightfv(LIGHT0, POSITION, &[1.0, 1.0, 2.0, 0.0]);
    gl.lightfv(LIGHT0, SPECULAR, &[1.0, 1.0, 1.0, 1.0]);
    gl.materialfv(FRONT_AND_BACK, SPECULAR, &[0.6, 0.6, 0.6, 1.0]);
    gl.materialf(FRONT_AND_BACK, SHININESS, 20.0);
    gl.matrix_mode(PROJECTION);
    gl.frustum(-0.6, 0.6, -0.5, 0.5, 1.0, 10.0);
    gl.matrix_mode(MODELVIEW);
    gl.translatef(0.0, 0.0, -2.0);
    gl.rotatef(25.0, 1.0, 0.3, 0.0);
    match variant {
        1 => gl.shade_model(FLAT),
        2 => gl.light_modeli(LIGHT_MODEL_TWO_SIDE, 1),
        _ => {}
    }
    gl.clear(COLOR_BUFFER_BIT | DEPTH_BUFFER_BIT);
    let verts = grid(mode, 9);
    if arrays {
        // Variant 3: w = 2; variant 4: a colour array under colour material.
        let w = if variant == 3 { 2.0 } else { 1.0 };
        let p: Vec<f32> = verts
            .iter()
            .flat_map(|(p, _)| (*p * w).to_array())
            .collect();
        let n: Vec<f32> = verts.iter().flat_map(|(_, n)| n.to_array()).collect();
        let c: Vec<f32> = (0..verts.len())
            .flat_map(|k| [0.3 + 0.6 * (k % 2) as f32, 0.5, 0.2, 1.0])
            .collect();
        gl.enable_client_state(VERTEX_ARRAY);
        gl.enable_client_state(NORMAL_ARRAY);
        gl.vertex_pointer(4, FLOAT, 0, &p);
        gl.normal_pointer(FLOAT, 0, &n);
        if variant == 4 {
            gl.enable(COLOR_MATERIAL);
            gl.enable_client_state(COLOR_ARRAY);
            gl.color_pointer(4, FLOAT, 0, &c);
        }
        gl.draw_arrays(mode, 0, verts.len() as i32);
        let mut px = Vec::new();
        gl.read_top_down(&mut px);
        return (px, gl.work.gathered.verts.len());
    }
    gl.begin(mode);
    for (k, &(p, n)) in verts.iter().enumerate() {
        // Variant 3: w = 2 (the general vertex stage); variant 4: a colour change and
        // a material change half way (Mesa's cut, per-vertex materials).
        let w = if variant == 3 { 2.0 } else { 1.0 };
        if variant == 4 && k == verts.len() / 2 {
            gl.materialfv(FRONT_AND_BACK, DIFFUSE, &[0.2, 0.9, 0.3, 1.0]);
            gl.color4f(0.9, 0.1, 0.1, 1.0);
        }
        gl.normal3f(n.x, n.y, n.z);
        gl.vertex4f(p.x * w, p.y * w, p.z * w, w);
    }
    gl.end();
    let mut px = Vec::new();
    gl.read_top_down(&mut px);
    (px, gl.batch.len())
}

#[test]
fn shared_vertices_draw_the_pixels_of_a_copy_per_vertex() {
    let modes = [
        TRIANGLES,
        TRIANGLE_STRIP,
        QUADS,
        QUAD_STRIP,
        POLYGON,
        LINES,
        LINE_LOOP,
        LINE_STRIP,
        POINTS,
    ];
    for arrays in [false, true] {
        for mode in modes {
            for variant in 0..5 {
                let (shared, stored) = draw(mode, variant, arrays, true);
                let (copied, calls) = draw(mode, variant, arrays, false);
                let case = format!("mode {mode:#x}, variant {variant}, arrays {arrays}");
                assert!(shared == copied, "{case}");
                assert!(
                    shared.iter().any(|&p| p != [0, 0, 0, 0]),
                    "{case}: nothing drawn"
                );
                // A colour array under colour material gives each run of equal colours a
                // material of its own, so its vertices (alternating colours) share none.
                if !(arrays && variant == 4) {
                    assert!(stored < calls, "{case}: {stored} of {calls} stored");
                }
            }
        }
    }
}
