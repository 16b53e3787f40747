//! Arbitrary triangles, hard numbers: no panic anywhere, fragments inside the framebuffer
//! with depth in [0, 1], depth clipped as GL clips it.

use std::path::Path;
use std::sync::Arc;

use illume::math::{Vec3, Vec4};
use illume::mesh::Mesh;
use illume::raster::{
    CullFace, DrawState, Framebuffer, Rect, StencilFunc, StencilOp, StencilState, Vertex,
    reference::draw,
};
use illume::shade::{NormalSource, ShadeModel};
use proptest::prelude::*;

/// Any f32: every bit pattern, the hard values named, and ordinary numbers near the view.
fn hard_f32() -> impl Strategy<Value = f32> {
    prop_oneof![
        3 => any::<u32>().prop_map(f32::from_bits),
        2 => prop::sample::select(vec![
            0.0,
            -0.0,
            f32::NAN,
            -f32::NAN,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::MAX,
            f32::MIN,
            f32::MIN_POSITIVE,
            -f32::MIN_POSITIVE,
            f32::from_bits(1),
            f32::from_bits(0x8000_0001),
            f32::from_bits(0x007F_FFFF),
            f32::EPSILON,
            1.0,
            -1.0,
            1e30,
            -1e30,
            1e-30,
        ]),
        4 => -2.0f32..2.0,
        1 => -1e6f32..1e6,
    ]
}

fn hard_vec4() -> impl Strategy<Value = Vec4> {
    [hard_f32(), hard_f32(), hard_f32(), hard_f32()].prop_map(Vec4::from_array)
}

fn hard_vec3() -> impl Strategy<Value = Vec3> {
    [hard_f32(), hard_f32(), hard_f32()].prop_map(Vec3::from_array)
}

/// Vertices and triangles whose indices may point past the vertices.
fn triangle_list() -> impl Strategy<Value = (Vec<Vec4>, Vec<[u32; 3]>)> {
    prop::collection::vec(hard_vec4(), 0..12).prop_flat_map(|v| {
        let n = v.len() as u32 + 2;
        let tris = prop::collection::vec([0..n, 0..n, 0..n], 0..24);
        (Just(v), tris)
    })
}

fn draw_state() -> impl Strategy<Value = DrawState> {
    (
        (0..3usize, 0..8usize),
        any::<[bool; 3]>(),
        any::<[bool; 4]>(),
        prop::option::of((0usize..11, 0usize..11)),
        prop::option::of((0u8..8, any::<u8>(), 0u8..8)),
        (
            prop::option::of([0u32..40, 0u32..40, 0u32..40, 0u32..40]),
            // Viewports off the origin, past the framebuffer, empty and mirrored.
            prop::option::of([-50i32..50, -50i32..50, -80i32..80, -80i32..80]),
        ),
    )
        .prop_map(
            |(
                (cull, depth_func),
                [depth_test, depth_write, _],
                color_mask,
                blend,
                stencil,
                (scissor, viewport),
            )| {
                let (funcs, ops) = (StencilFunc::ALL, StencilOp::ALL);
                use illume::raster::{BlendFactor as F, BlendFunc, DepthFunc};
                let factors = [
                    F::Zero,
                    F::One,
                    F::SrcColor,
                    F::OneMinusSrcColor,
                    F::SrcAlpha,
                    F::OneMinusSrcAlpha,
                    F::DstAlpha,
                    F::OneMinusDstAlpha,
                    F::DstColor,
                    F::OneMinusDstColor,
                    F::SrcAlphaSaturate,
                ];
                DrawState {
                    cull: [CullFace::None, CullFace::Back, CullFace::Front][cull],
                    depth_test,
                    depth_func: DepthFunc::ALL[depth_func],
                    depth_write,
                    color_mask,
                    blend: blend.map(|(s, d)| BlendFunc {
                        src: factors[s],
                        dst: factors[d],
                    }),
                    stencil: stencil.map(|(f, reference, op)| StencilState {
                        func: funcs[usize::from(f)],
                        reference,
                        value_mask: 0xFF,
                        fail: ops[usize::from(op)],
                        depth_fail: ops[usize::from(7 - op)],
                        depth_pass: ops[usize::from(op)],
                        write_mask: 0xFF,
                    }),
                    scissor: scissor.map(|[x0, y0, x1, y1]| Rect::new(x0, y0, x1, y1)),
                    viewport,
                    clear_first: None,
                }
            },
        )
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, ..ProptestConfig::default() })]

    /// The rasterizer takes any triangle list: every fragment lies inside the framebuffer
    /// and the scissor, with a finite depth and a finite varying (the varyings are finite).
    #[test]
    fn any_triangle_list_rasterizes_inside_the_framebuffer(
        (clips, tris) in triangle_list(),
        varyings in prop::collection::vec(-10.0f32..10.0, 12),
        state in draw_state(),
        w in 1u32..33,
        h in 1u32..33,
    ) {
        let verts: Vec<Vertex<f32>> = clips
            .iter()
            .zip(&varyings)
            .map(|(&clip, &varying)| Vertex { clip, varying })
            .collect();
        let mut fb = Framebuffer::new(w, h);
        let allowed = match state.scissor {
            Some(s) => s.intersect(&fb.rect()),
            None => fb.rect(),
        };
        let mut bad = Vec::new();
        draw(&mut fb, &state, &verts, &tris, |f| {
            let inside = f.x >= allowed.x0 && f.x < allowed.x1 && f.y >= allowed.y0 && f.y < allowed.y1;
            // Depth may overshoot [0, 1] slightly at clipped edges (see below; depth24
            // clamps it) but must be a number: a NaN would pass every depth test.
            if !inside || !f.z.is_finite() || !f.varying.is_finite() {
                bad.push((f.x, f.y, f.z, f.varying));
            }
            Vec4::new(f.varying, 0.5, 0.25, 0.5)
        });
        prop_assert!(bad.is_empty(), "bad fragments {bad:?}");
        prop_assert_eq!(fb.color().len(), (w * h) as usize);
    }

    /// The whole pipeline (lighting, every shading path, face normals, two-sided lighting,
    /// culling) takes any mesh: positions and normals of any bit pattern.
    #[test]
    fn any_mesh_renders_without_panic(
        (clips, tris) in triangle_list(),
        normals in prop::collection::vec(hard_vec3(), 12),
        shading in 0..3usize,
        face_normals in any::<bool>(),
        two_side in any::<bool>(),
        cull in 0..3usize,
    ) {
        let text = format!(
            "[output]\nwidth = 24\nheight = 16\n[light_model]\ntwo_side = {two_side}\n\
             [[light]]\nid = 0\nposition = [1.0, 2.0, 3.0, 1.0]\nspot_cutoff = 40\nlinear_attenuation = 0.5\n\
             [[object]]\nname = \"floor\"\nmesh = {{ shape = \"plane\" }}\n\
             [[object]]\nmesh = {{ shape = \"cube\" }}\nmaterial = {{ specular = [1.0, 1.0, 1.0, 1.0], shininess = 30 }}\n\
             [[shadow]]\nreceiver = \"floor\"\nlight = 0\ncolor = [0.0, 0.0, 0.0, 0.5]\n\
             [camera]\neye = [0.0, 1.0, 4.0]\n"
        );
        let mut scene = illume::scene::parse(&text, Path::new("inline.toml")).expect("valid scene");
        let mesh = Mesh {
            positions: clips.iter().map(|c| c.truncate()).collect(),
            normals: normals[..clips.len()].to_vec(),
            triangles: tris,
        };
        let object = &mut scene.objects[1];
        object.mesh = Arc::new(mesh);
        object.shading = [ShadeModel::Flat, ShadeModel::Smooth, ShadeModel::Phong][shading];
        object.normals = if face_normals { NormalSource::Face } else { NormalSource::Mesh };
        object.cull = [CullFace::None, CullFace::Back, CullFace::Front][cull];
        let frame = illume::render::render(&scene);
        prop_assert_eq!(frame.pixels.len(), 24 * 16);
    }

    /// Depth outside [0, 1] is clipped as GL clips it (against `-w <= z <= w`): with w = 1
    /// everywhere, a pixel is drawn where the triangle covers its centre and the interpolated
    /// `z_ndc` is in [-1, 1], not elsewhere, and its window depth is `0.5 z_ndc + 0.5`.
    #[test]
    fn depth_outside_the_range_is_clipped(
        xy in prop::collection::vec(-1.5f64..1.5, 6),
        z in prop::collection::vec(-3.0f64..3.0, 3),
    ) {
        const N: u32 = 32;
        let clip: Vec<Vec4> = (0..3)
            .map(|i| Vec4::new(xy[2 * i] as f32, xy[2 * i + 1] as f32, z[i] as f32, 1.0))
            .collect();
        // Window positions and depth of the inputs, exactly as given (f64).
        let p: Vec<(f64, f64, f64)> = clip
            .iter()
            .map(|c| {
                let s = f64::from(N) / 2.0;
                ((f64::from(c.x) + 1.0) * s, (f64::from(c.y) + 1.0) * s, f64::from(c.z))
            })
            .collect();
        let area = (p[1].0 - p[0].0) * (p[2].1 - p[0].1) - (p[2].0 - p[0].0) * (p[1].1 - p[0].1);
        prop_assume!(area.abs() > 1.0);
        let verts: Vec<Vertex<()>> = clip.iter().map(|&clip| Vertex { clip, varying: () }).collect();
        let mut fb = Framebuffer::new(N, N);
        let mut drawn = vec![None; (N * N) as usize];
        let state = DrawState { depth_test: false, ..DrawState::default() };
        draw(&mut fb, &state, &verts, &[[0, 1, 2]], |f| {
            drawn[(f.y * N + f.x) as usize] = Some(f.z);
            Vec4::ONE
        });
        // Edge distances (pixels) and the plane of z_ndc over the window.
        let edge = |a: usize, b: usize, x: f64, y: f64| {
            let (ax, ay, bx, by) = (p[a].0, p[a].1, p[b].0, p[b].1);
            let d = ((bx - ax) * (y - ay) - (by - ay) * (x - ax)) / (bx - ax).hypot(by - ay);
            d * area.signum()
        };
        let zx = ((p[1].2 - p[0].2) * (p[2].1 - p[0].1) - (p[2].2 - p[0].2) * (p[1].1 - p[0].1)) / area;
        let zy = ((p[2].2 - p[0].2) * (p[1].0 - p[0].0) - (p[1].2 - p[0].2) * (p[2].0 - p[0].0)) / area;
        let slope = zx.hypot(zy);
        const MARGIN: f64 = 0.05;
        for y in 0..N {
            for x in 0..N {
                let (cx, cy) = (f64::from(x) + 0.5, f64::from(y) + 0.5);
                let inside = [edge(0, 1, cx, cy), edge(1, 2, cx, cy), edge(2, 0, cx, cy)];
                let zn = p[0].2 + zx * (cx - p[0].0) + zy * (cy - p[0].1);
                // Distance (pixels) from the centre to the planes z_ndc = -1 and 1.
                let to_range = (1.0 - zn.abs()) / slope.max(1e-12);
                let got = drawn[(y * N + x) as usize];
                if inside.iter().all(|&d| d > MARGIN) && to_range > MARGIN {
                    let z = got.ok_or_else(|| TestCaseError::fail(format!("({x}, {y}) not drawn, z_ndc {zn}")))?;
                    prop_assert!((f64::from(z) - (0.5 * zn + 0.5)).abs() < 1e-4, "({x}, {y}): z {z}, z_ndc {zn}");
                }
                if inside.iter().any(|&d| d < -MARGIN) || to_range < -MARGIN {
                    prop_assert!(got.is_none(), "({x}, {y}) drawn at z {got:?}, z_ndc {zn}");
                }
                if let Some(z) = got {
                    // A centre just past a clipped edge may be covered once the edge is
                    // snapped (1/256 pixel): its depth then overshoots by at most the depth
                    // change over 0.01 pixel, and depth24 clamps it as GL's conversion does.
                    let overshoot = (f64::from(z) - f64::from(z).clamp(0.0, 1.0)).abs();
                    prop_assert!(overshoot <= 0.5 * slope * 0.01 + 1e-6, "({}, {}): z {:e}, z_ndc {}", x, y, z, zn);
                }
            }
        }
    }
}
