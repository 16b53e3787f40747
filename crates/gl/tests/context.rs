//! illume's GL context: GL's error model, state, primitives and the two drawing paths.

use illume_gl::*;
use proptest::prelude::*;

fn pixels(gl: &mut Context) -> Vec<[u8; 4]> {
    let (w, h) = (gl.width() as i32, gl.height() as i32);
    let mut px = vec![0u8; (w * h * 4) as usize];
    gl.read_pixels(0, 0, w, h, RGBA, UNSIGNED_BYTE, &mut px);
    px.chunks(4).map(|c| [c[0], c[1], c[2], c[3]]).collect()
}

fn light_floats(gl: &mut Context, pname: u32, n: usize) -> Vec<f32> {
    let mut v = vec![0.0; n];
    gl.get_lightfv(LIGHT0, pname, &mut v);
    v
}

#[test]
fn out_of_range_values_are_invalid_value_and_change_nothing() {
    let mut gl = Context::new(4, 4);
    let cases: [(u32, f32); 6] = [
        (SPOT_CUTOFF, 95.0),
        (SPOT_CUTOFF, -1.0),
        (SPOT_EXPONENT, 129.0),
        (CONSTANT_ATTENUATION, -0.5),
        (LINEAR_ATTENUATION, f32::NAN),
        (QUADRATIC_ATTENUATION, -1e-9),
    ];
    for (pname, v) in cases {
        let before = light_floats(&mut gl, pname, 1);
        gl.lightf(LIGHT0, pname, v);
        assert_eq!(gl.get_error(), INVALID_VALUE, "{pname:#x} = {v}");
        assert_eq!(
            light_floats(&mut gl, pname, 1),
            before,
            "{pname:#x} changed"
        );
    }
    gl.materialf(FRONT, SHININESS, 200.0);
    assert_eq!(gl.get_error(), INVALID_VALUE);
    let mut s = [0.0];
    gl.get_materialfv(FRONT, SHININESS, &mut s);
    assert_eq!(s, [0.0]);
    gl.lightf(LIGHT0, SPOT_CUTOFF, 180.0);
    gl.lightf(LIGHT0, SPOT_CUTOFF, 90.0);
    assert_eq!(gl.get_error(), NO_ERROR);
    assert_eq!(light_floats(&mut gl, SPOT_CUTOFF, 1), [90.0]);
}

#[test]
fn invalid_enums_and_short_slices() {
    let mut gl = Context::new(4, 4);
    gl.enable(0x1234);
    assert_eq!(gl.get_error(), INVALID_ENUM);
    gl.lightfv(LIGHT0 + 8, DIFFUSE, &[1.0; 4]);
    assert_eq!(gl.get_error(), INVALID_ENUM);
    gl.lightfv(LIGHT0, 0x9999, &[1.0; 4]);
    assert_eq!(gl.get_error(), INVALID_ENUM);
    gl.lightfv(LIGHT0, DIFFUSE, &[1.0, 0.5]);
    assert_eq!(gl.get_error(), INVALID_VALUE);
    assert_eq!(
        light_floats(&mut gl, DIFFUSE, 4),
        [1.0; 4],
        "LIGHT0's default diffuse"
    );
    gl.materialfv(FRONT, SPECULAR, &[]);
    assert_eq!(gl.get_error(), INVALID_VALUE);
    gl.load_matrixf(&[1.0; 15]);
    assert_eq!(gl.get_error(), INVALID_VALUE);
    let mut m = [0.0f32; 16];
    gl.get_floatv(MODELVIEW_MATRIX, &mut m[..8]);
    assert_eq!(gl.get_error(), INVALID_VALUE);
    gl.get_floatv(MODELVIEW_MATRIX, &mut m);
    assert_eq!(m, illume_math::Mat4::IDENTITY.to_cols_array());
    let mut px = [0u8; 15];
    gl.read_pixels(0, 0, 2, 2, RGBA, UNSIGNED_BYTE, &mut px);
    assert_eq!(gl.get_error(), INVALID_VALUE, "16 bytes needed");
    gl.read_pixels(0, 0, 2, 2, 0x1902, UNSIGNED_BYTE, &mut px);
    assert_eq!(gl.get_error(), INVALID_ENUM);
    gl.draw_elements(TRIANGLES, 6, UNSIGNED_INT, &[0, 1, 2]);
    assert_eq!(gl.get_error(), INVALID_VALUE);
    gl.draw_elements(TRIANGLES, 3, UNSIGNED_SHORT, &[0, 1, 2]);
    assert_eq!(gl.get_error(), INVALID_ENUM);
    gl.begin(0x77);
    assert_eq!(gl.get_error(), INVALID_ENUM);
}

#[test]
fn the_first_error_wins_until_read() {
    let mut gl = Context::new(4, 4);
    gl.lightf(LIGHT0, SPOT_CUTOFF, 95.0);
    gl.enable(0x1234);
    gl.pop_matrix();
    assert_eq!(gl.get_error(), INVALID_VALUE);
    assert_eq!(gl.get_error(), NO_ERROR);
}

#[test]
fn calls_between_begin_and_end() {
    let mut gl = Context::new(4, 4);
    gl.begin(TRIANGLES);
    gl.materialf(FRONT, SHININESS, 10.0); // allowed
    gl.normal3f(0.0, 0.0, 1.0);
    gl.color3f(1.0, 0.0, 0.0);
    gl.vertex3f(0.0, 0.0, 0.0);
    assert_eq!(
        gl.get_error(),
        NO_ERROR,
        "glGetError itself is not allowed: reports nothing"
    );
    gl.enable(LIGHTING);
    gl.end();
    assert_eq!(gl.get_error(), INVALID_OPERATION);
    assert!(
        !gl.is_enabled(LIGHTING),
        "the offending call changed nothing"
    );
    gl.begin(TRIANGLES);
    gl.begin(TRIANGLES);
    gl.end();
    assert_eq!(gl.get_error(), INVALID_OPERATION);
    gl.end();
    assert_eq!(gl.get_error(), INVALID_OPERATION, "end without begin");
    let mut s = [0.0];
    gl.get_materialfv(FRONT, SHININESS, &mut s);
    assert_eq!(s, [10.0]);
}

#[test]
fn matrix_stacks_overflow_and_underflow_at_mesas_depths() {
    let mut gl = Context::new(4, 4);
    for mode in [MODELVIEW, PROJECTION] {
        gl.matrix_mode(mode);
        gl.pop_matrix();
        assert_eq!(gl.get_error(), STACK_UNDERFLOW);
        for _ in 1..32 {
            gl.push_matrix();
        }
        assert_eq!(gl.get_error(), NO_ERROR);
        gl.translatef(1.0, 2.0, 3.0);
        gl.push_matrix();
        assert_eq!(gl.get_error(), STACK_OVERFLOW);
        let mut depth = [0];
        let pname = if mode == MODELVIEW {
            MODELVIEW_STACK_DEPTH
        } else {
            PROJECTION_STACK_DEPTH
        };
        gl.get_integerv(pname, &mut depth);
        assert_eq!(depth, [32]);
        for _ in 1..32 {
            gl.pop_matrix();
        }
        let mut m = [0.0f32; 16];
        gl.get_floatv(
            if mode == MODELVIEW {
                MODELVIEW_MATRIX
            } else {
                PROJECTION_MATRIX
            },
            &mut m,
        );
        assert_eq!(
            m,
            illume_math::Mat4::IDENTITY.to_cols_array(),
            "pushed identity restored"
        );
    }
}

/// The seed's three cases fall out of call order: the position is taken under the
/// modelview current at the `glLightfv` call.
#[test]
fn light_positions_are_taken_under_the_current_modelview() {
    let mut gl = Context::new(4, 4);
    gl.lightfv(LIGHT0, POSITION, &[1.0, 2.0, 3.0, 1.0]);
    assert_eq!(light_floats(&mut gl, POSITION, 4), [1.0, 2.0, 3.0, 1.0]);
    gl.translatef(10.0, 0.0, 0.0);
    gl.rotatef(90.0, 0.0, 0.0, 1.0);
    assert_eq!(
        light_floats(&mut gl, POSITION, 4),
        [1.0, 2.0, 3.0, 1.0],
        "stored, not live"
    );
    gl.lightfv(LIGHT0, POSITION, &[1.0, 0.0, 0.0, 1.0]);
    let p = light_floats(&mut gl, POSITION, 4);
    assert!(
        (p[0] - 10.0).abs() < 1e-6 && (p[1] - 1.0).abs() < 1e-6,
        "{p:?}"
    );
    gl.lightfv(LIGHT0, SPOT_DIRECTION, &[1.0, 0.0, 0.0]);
    let d = light_floats(&mut gl, SPOT_DIRECTION, 3);
    assert!(
        d[0].abs() < 1e-6 && (d[1] - 1.0).abs() < 1e-6,
        "rotated, not translated: {d:?}"
    );
}

/// A unit square at z = 0 over the whole 8x8 window, one colour per corner.
fn square(gl: &mut Context, mode: u32, order: &[usize]) {
    let corners = [[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]];
    let colors = [
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
        [1.0, 1.0, 1.0],
    ];
    gl.begin(mode);
    for &i in order {
        gl.color3f(colors[i][0], colors[i][1], colors[i][2]);
        gl.vertex2f(corners[i][0], corners[i][1]);
    }
    gl.end();
}

#[test]
fn polygon_primitives_decompose_with_gls_provoking_vertex() {
    let draw = |mode: u32, order: &[usize], flat: bool| {
        let mut gl = Context::new(8, 8);
        if flat {
            gl.shade_model(FLAT);
        }
        square(&mut gl, mode, order);
        assert_eq!(gl.get_error(), NO_ERROR);
        pixels(&mut gl)
    };
    // A smooth quad inside the view volume splits into (0, 1, 2) and (0, 2, 3), as
    // llvmpipe's setup does (Mesa draws exactly these pixels); flat ones, and every quad
    // of a draw that clips, into (0, 1, 3) and (1, 2, 3), as Mesa's draw pipeline does.
    let quad = draw(QUADS, &[0, 1, 2, 3], false);
    assert_eq!(quad, draw(TRIANGLES, &[0, 1, 2, 0, 2, 3], false));
    assert_ne!(quad, draw(TRIANGLES, &[0, 1, 3, 1, 2, 3], false));
    let clipped = |mode: u32, order: &[usize]| {
        let mut gl = Context::new(8, 8);
        gl.scalef(1.5, 1.5, 1.0); // the corners leave the view volume
        square(&mut gl, mode, order);
        pixels(&mut gl)
    };
    assert_eq!(
        clipped(QUADS, &[0, 1, 2, 3]),
        clipped(TRIANGLES, &[0, 1, 3, 1, 2, 3])
    );
    assert_ne!(
        clipped(QUADS, &[0, 1, 2, 3]),
        clipped(TRIANGLES, &[0, 1, 2, 0, 2, 3])
    );
    // Quad strips split into (i+2, i, i+3) and (i, i+1, i+3).
    assert_eq!(
        draw(QUAD_STRIP, &[0, 1, 3, 2], false),
        draw(TRIANGLES, &[3, 0, 2, 0, 1, 2], false)
    );
    // Flat: quads take their last vertex (white), polygons their first (red).
    assert!(
        draw(QUADS, &[0, 1, 2, 3], true)
            .iter()
            .all(|p| *p == [255; 4])
    );
    assert!(
        draw(POLYGON, &[0, 1, 2, 3], true)
            .iter()
            .all(|p| *p == [255, 0, 0, 255])
    );
    let fan = draw(TRIANGLE_FAN, &[0, 1, 2, 3], true);
    assert!(fan.contains(&[0, 0, 255, 255]) && fan.contains(&[255; 4]));
    // A strip's odd triangle keeps the winding and the provoking vertex.
    let mut gl = Context::new(8, 8);
    gl.enable(CULL_FACE);
    square(&mut gl, TRIANGLE_STRIP, &[0, 1, 3, 2]);
    assert!(
        pixels(&mut gl).iter().all(|p| p[3] == 255),
        "both triangles front-facing"
    );
    gl.front_face(CW);
    gl.clear(COLOR_BUFFER_BIT);
    square(&mut gl, TRIANGLE_STRIP, &[0, 1, 3, 2]);
    assert!(
        pixels(&mut gl).iter().all(|p| *p == [0; 4]),
        "both culled as back faces"
    );
}

#[test]
fn depth_functions_masks_and_scissored_clears() {
    let mut gl = Context::new(8, 8);
    gl.enable(DEPTH_TEST);
    gl.clear(COLOR_BUFFER_BIT | DEPTH_BUFFER_BIT);
    let tri = |gl: &mut Context, r: f32| {
        gl.begin(TRIANGLES);
        gl.color3f(r, 0.0, 1.0 - r);
        gl.vertex2f(-1.0, -1.0);
        gl.vertex2f(3.0, -1.0);
        gl.vertex2f(-1.0, 3.0);
        gl.end();
    };
    tri(&mut gl, 1.0);
    tri(&mut gl, 0.0);
    assert_eq!(
        pixels(&mut gl)[0],
        [255, 0, 0, 255],
        "GL_LESS keeps the first"
    );
    gl.depth_func(LEQUAL);
    tri(&mut gl, 0.0);
    assert_eq!(
        pixels(&mut gl)[0],
        [0, 0, 255, 255],
        "GL_LEQUAL takes the second"
    );
    gl.color_mask(true, false, false, true);
    gl.depth_func(ALWAYS);
    tri(&mut gl, 1.0);
    assert_eq!(
        pixels(&mut gl)[0],
        [255, 0, 255, 255],
        "green and blue masked"
    );
    gl.color_mask(true, true, true, true);
    gl.enable(SCISSOR_TEST);
    gl.scissor(0, 0, 2, 1);
    gl.clear_color(0.0, 1.0, 0.0, 1.0);
    gl.clear(COLOR_BUFFER_BIT);
    let px = pixels(&mut gl);
    assert_eq!(
        (px[0], px[1], px[2]),
        ([0, 255, 0, 255], [0, 255, 0, 255], [255, 0, 255, 255])
    );
    let mut b = [false; 4];
    gl.get_booleanv(COLOR_WRITEMASK, &mut b);
    assert_eq!(b, [true; 4]);
    let mut i = [0; 4];
    gl.get_integerv(SCISSOR_BOX, &mut i);
    assert_eq!(i, [0, 0, 2, 1]);
}

#[test]
fn blending_and_viewports() {
    let mut gl = Context::new(8, 8);
    gl.clear_color(0.0, 0.0, 1.0, 1.0);
    gl.clear(COLOR_BUFFER_BIT);
    gl.enable(BLEND);
    gl.blend_func(ONE, ONE);
    gl.viewport(0, 0, 4, 4);
    gl.begin(QUADS);
    gl.color4f(1.0, 0.0, 0.0, 0.5);
    for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
        gl.vertex2f(x, y);
    }
    gl.end();
    let px = pixels(&mut gl);
    assert_eq!(px[0], [255, 0, 255, 255], "additive");
    assert_eq!(px[3], [255, 0, 255, 255], "the viewport's last column");
    assert_eq!(px[4], [0, 0, 255, 255], "outside the viewport");
    assert_eq!(px[4 * 8], [0, 0, 255, 255], "outside the viewport, above");
}

/// Lit drawing: the shade crate's path (one material, w = 1) and the context's general
/// path (here forced by GL_RESCALE_NORMAL, a no-op under an identity modelview) agree
/// byte for byte with the reference kernel, and immediate mode equals vertex arrays.
#[test]
fn the_fast_and_general_paths_draw_the_same_pixels() {
    let sphere = illume_mesh::sphere(0.8, 12, 8);
    let setup = |gl: &mut Context| {
        gl.set_kernel(Kernel::General);
        gl.enable(LIGHTING);
        gl.enable(LIGHT0);
        gl.enable(DEPTH_TEST);
        gl.matrix_mode(PROJECTION);
        gl.ortho(-1.0, 1.0, -1.0, 1.0, -5.0, 5.0);
        gl.matrix_mode(MODELVIEW);
        gl.lightfv(LIGHT0, POSITION, &[1.0, 1.0, 2.0, 1.0]);
        gl.materialfv(FRONT, SPECULAR, &[1.0, 1.0, 1.0, 1.0]);
        gl.materialf(FRONT, SHININESS, 20.0);
        gl.clear(COLOR_BUFFER_BIT | DEPTH_BUFFER_BIT);
    };
    let mut arrays = Context::new(32, 32);
    setup(&mut arrays);
    draw_mesh(&mut arrays, &sphere);
    let mut general = Context::new(32, 32);
    setup(&mut general);
    general.enable(RESCALE_NORMAL);
    general.begin(TRIANGLES);
    for t in &sphere.triangles {
        for &i in t {
            let (p, n) = (sphere.positions[i as usize], sphere.normals[i as usize]);
            general.normal3f(n.x, n.y, n.z);
            general.vertex3f(p.x, p.y, p.z);
        }
    }
    general.end();
    let a = pixels(&mut arrays);
    assert!(a.iter().any(|p| p[0] > 200), "lit");
    let g = pixels(&mut general);
    let diff: Vec<_> = a
        .iter()
        .zip(&g)
        .enumerate()
        .filter(|(_, (x, y))| x != y)
        .collect();
    assert!(
        diff.is_empty(),
        "{} differ: {:?}",
        diff.len(),
        &diff[..diff.len().min(5)]
    );
}

#[test]
fn color_material_tracks_the_current_colour() {
    let mut gl = Context::new(4, 4);
    gl.color4f(0.5, 0.25, 1.0, 1.0);
    gl.enable(COLOR_MATERIAL);
    let mut d = [0.0; 4];
    gl.get_materialfv(BACK, DIFFUSE, &mut d);
    assert_eq!(d, [0.5, 0.25, 1.0, 1.0], "applied when enabled");
    gl.color_material(FRONT, SPECULAR);
    gl.color3f(0.0, 1.0, 0.0);
    gl.get_materialfv(FRONT, SPECULAR, &mut d);
    assert_eq!(d, [0.0, 1.0, 0.0, 1.0]);
    gl.get_materialfv(BACK, DIFFUSE, &mut d);
    assert_eq!(d, [0.5, 0.25, 1.0, 1.0], "no longer tracked");
}

/// Any call sequence, with any enums and values, never panics and leaves the context
/// usable.
fn call() -> impl Strategy<Value = (u8, u32, [f32; 4], i32)> {
    let enums = prop_oneof![
        Just(0u32),
        0u32..16,
        0x0B40u32..0x0BF0,
        0x1200u32..0x120A,
        0x1600u32..0x1603,
        0x4000u32..0x4009,
        0x0400u32..0x0409,
        any::<u32>(),
    ];
    let floats = prop_oneof![
        -2.0f32..2.0,
        Just(f32::NAN),
        Just(f32::INFINITY),
        Just(1e30),
        Just(0.0)
    ];
    (
        0u8..24,
        enums,
        [floats.clone(), floats.clone(), floats.clone(), floats],
        -3i32..40,
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    #[test]
    fn no_call_sequence_panics(calls in prop::collection::vec(call(), 0..80)) {
        let mut gl = Context::with_threads(9, 7, Some(1));
        for (op, e, v, i) in calls {
            let [a, b, c, d] = v;
            match op {
                0 => gl.enable(e),
                1 => gl.disable(e),
                2 => gl.lightfv(LIGHT0 + (e & 7), e, &v[..(i.rem_euclid(5)) as usize]),
                3 => gl.materialfv(FRONT_AND_BACK, e, &v),
                4 => gl.begin(e & 15),
                5 => gl.end(),
                6 => gl.vertex4f(a, b, c, d),
                7 => gl.vertex3f(a, b, c),
                8 => gl.normal3f(a, b, c),
                9 => gl.color4f(a, b, c, d),
                10 => gl.rotatef(a * 90.0, b, c, d),
                11 => gl.translatef(a, b, c),
                12 => gl.push_matrix(),
                13 => gl.pop_matrix(),
                14 => gl.matrix_mode(e),
                15 => gl.frustum(f64::from(a), f64::from(b), f64::from(c), f64::from(d), 1.0, f64::from(i)),
                16 => gl.viewport(i, -i, i * 3, i * 2),
                17 => gl.clear(e),
                18 => gl.shade_model(e),
                19 => gl.stencil_func(e, i, 0xFF),
                20 => gl.light_modeli(e, i),
                21 => {
                    gl.enable_client_state(VERTEX_ARRAY);
                    gl.vertex_pointer(3, FLOAT, 0, &[a, b, c, d, a, b, c, d, a]);
                    gl.draw_arrays(e & 15, 0, i);
                }
                22 => gl.draw_elements(e & 15, i.min(3), UNSIGNED_INT, &[0, 1, u32::MAX]),
                _ => {
                    let mut px = vec![0u8; (i.max(0) as usize) * 4];
                    gl.read_pixels(0, 0, i, 1, RGBA, UNSIGNED_BYTE, &mut px);
                }
            }
        }
        gl.get_error();
        let px = pixels(&mut gl);
        prop_assert_eq!(px.len(), 63);
    }
}

#[test]
fn points_and_lines_follow_the_rasterizers_rules() {
    let mut gl = Context::new(8, 8);
    gl.matrix_mode(PROJECTION);
    gl.glu_ortho_2d(0.0, 8.0, 0.0, 8.0);
    gl.matrix_mode(MODELVIEW);
    gl.begin(POINTS);
    gl.color3f(1.0, 0.0, 0.0);
    gl.vertex2f(2.5, 3.5);
    gl.end();
    gl.begin(LINE_STRIP);
    gl.color3f(0.0, 1.0, 0.0);
    gl.vertex2f(0.5, 6.5);
    gl.vertex2f(7.5, 6.5);
    gl.end();
    assert_eq!(gl.get_error(), NO_ERROR);
    let px = pixels(&mut gl);
    let lit: Vec<usize> = (0..64).filter(|&i| px[i] != [0; 4]).collect();
    assert_eq!(px[3 * 8 + 2], [255, 0, 0, 255], "the point's pixel");
    assert!(
        lit.contains(&(6 * 8)) && lit.iter().filter(|&&i| i / 8 == 6).count() >= 7,
        "{lit:?}"
    );
    assert_eq!(
        lit.iter().filter(|&&i| i / 8 != 6).count(),
        1,
        "only the point off the line"
    );
}

/// `illume_draw_mesh` (the borrowed mesh straight to the shade path) gives the pixels of
/// the client-array calls it stands for, lit with colour material and unlit.
#[test]
fn the_mesh_extension_draws_what_its_client_arrays_draw() {
    let mesh = illume_mesh::torus(0.3, 0.7, 10, 14);
    for (lit, color) in [
        (true, None),
        (true, Some([0.9, 0.2, 0.1, 1.0])),
        (false, Some([0.2, 0.5, 0.9, 1.0])),
    ] {
        let setup = |gl: &mut Context| {
            gl.matrix_mode(PROJECTION);
            gl.ortho(-1.0, 1.0, -1.0, 1.0, -5.0, 5.0);
            gl.matrix_mode(MODELVIEW);
            gl.rotatef(40.0, 1.0, 0.5, 0.0);
            gl.enable(DEPTH_TEST);
            gl.enable(LIGHT0);
            if lit {
                gl.enable(LIGHTING);
                gl.enable(COLOR_MATERIAL);
            }
            gl.clear(COLOR_BUFFER_BIT | DEPTH_BUFFER_BIT);
        };
        let mut a = Context::new(40, 40);
        setup(&mut a);
        a.illume_draw_mesh(&mesh, true, color);
        let mut b = Context::new(40, 40);
        setup(&mut b);
        let p: Vec<f32> = mesh.positions.iter().flat_map(|v| v.to_array()).collect();
        let n: Vec<f32> = mesh.normals.iter().flat_map(|v| v.to_array()).collect();
        let idx: Vec<u32> = mesh.triangles.iter().flatten().copied().collect();
        b.enable_client_state(VERTEX_ARRAY);
        b.enable_client_state(NORMAL_ARRAY);
        b.vertex_pointer(3, FLOAT, 0, &p);
        b.normal_pointer(FLOAT, 0, &n);
        if let Some(c) = color {
            let cs: Vec<f32> = (0..mesh.positions.len()).flat_map(|_| c).collect();
            b.enable_client_state(COLOR_ARRAY);
            b.color_pointer(4, FLOAT, 0, &cs);
        }
        b.draw_elements(TRIANGLES, idx.len() as i32, UNSIGNED_INT, &idx);
        let pa = pixels(&mut a);
        assert!(pa.iter().any(|p| p[..3] != [0, 0, 0]), "drawn");
        assert_eq!(pa, pixels(&mut b), "lit {lit}, colour {color:?}");
    }
}

/// Consecutive draws with equal raster state are merged into one rasterizer draw; a
/// `glFlush` after every draw keeps them apart. Both programs give the same colour,
/// depth and stencil bytes, through changes of material, matrices, shade model, culling,
/// blending, stencil, a point draw, a masked clear and a fused full clear between them.
#[test]
fn merged_draws_give_the_bytes_of_separate_ones() {
    let program = |gl: &mut Context, separate: bool| {
        gl.clear_color(0.1, 0.2, 0.3, 1.0);
        gl.clear(COLOR_BUFFER_BIT | DEPTH_BUFFER_BIT | STENCIL_BUFFER_BIT);
        gl.matrix_mode(PROJECTION);
        gl.load_identity();
        gl.glu_perspective(50.0, 4.0 / 3.0, 1.0, 30.0);
        gl.matrix_mode(MODELVIEW);
        gl.load_identity();
        gl.glu_look_at(0.0, 2.0, 12.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
        gl.enable(LIGHTING);
        gl.enable(LIGHT0);
        gl.lightfv(LIGHT0, POSITION, &[2.0, 5.0, 4.0, 1.0]);
        gl.enable(DEPTH_TEST);
        gl.enable(NORMALIZE);
        for k in 0..60 {
            let (x, y) = ((k % 10) as f32 - 4.5, (k / 10) as f32 - 2.5);
            if k == 20 {
                gl.shade_model(FLAT);
            }
            if k == 25 {
                gl.enable(CULL_FACE);
            }
            if k == 30 {
                gl.enable(STENCIL_TEST);
                gl.stencil_func(ALWAYS, 3, 0xFF);
                gl.stencil_op(KEEP, KEEP, REPLACE);
            }
            if k == 35 {
                gl.enable(BLEND);
                gl.blend_func(SRC_ALPHA, ONE_MINUS_SRC_ALPHA);
            }
            if k == 40 {
                gl.disable(LIGHTING);
                gl.begin(POINTS);
                gl.vertex3f(0.0, 0.0, 0.0);
                gl.end();
                gl.enable(LIGHTING);
            }
            if k == 45 {
                gl.clear(STENCIL_BUFFER_BIT);
            }
            if k == 50 {
                gl.clear(COLOR_BUFFER_BIT | DEPTH_BUFFER_BIT | STENCIL_BUFFER_BIT);
                gl.disable(BLEND);
                gl.disable(STENCIL_TEST);
                gl.shade_model(SMOOTH);
            }
            let c = [(k % 3) as f32 / 2.0, (k % 5) as f32 / 4.0, 0.6, 0.7];
            gl.materialfv(FRONT_AND_BACK, AMBIENT_AND_DIFFUSE, &c);
            gl.push_matrix();
            gl.translatef(x * 1.1, y * 1.1, (k % 4) as f32 * 0.3);
            gl.rotatef(k as f32 * 17.0, 0.3, 1.0, 0.2);
            if k % 7 == 0 {
                gl.glut_solid_sphere(0.6, 12, 8);
            } else {
                gl.glut_solid_cube(0.8);
            }
            gl.pop_matrix();
            if separate {
                gl.flush();
            }
        }
        assert_eq!(gl.get_error(), NO_ERROR);
    };
    let (mut merged, mut separate) = (Context::new(96, 72), Context::new(96, 72));
    program(&mut merged, false);
    program(&mut separate, true);
    assert!(
        merged.framebuffer() == separate.framebuffer(),
        "merged draws differ from separate ones"
    );
    // And again into the buffers as they are, on the same contexts.
    program(&mut merged, false);
    program(&mut separate, true);
    assert!(
        merged.framebuffer() == separate.framebuffer(),
        "second frame"
    );
}

/// A primitive with an element past an enabled array's end is skipped whole (a quad both
/// of its triangles, a polygon all of them), as `Gl::draw_elements` documents; the other
/// primitives of the draw are drawn.
#[test]
fn a_primitive_reaching_past_the_arrays_is_skipped_whole() {
    let positions = [
        -1.0f32, -1.0, 0.0, 1.0, -1.0, 0.0, 1.0, 0.0, 0.0, -1.0, 0.0, 0.0, // the lower half
        -1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.0, // three corners of the upper half
    ];
    let draw = |mode: u32, indices: &[u32]| {
        let mut gl = Context::with_threads(8, 8, Some(1));
        gl.enable_client_state(VERTEX_ARRAY);
        gl.vertex_pointer(3, FLOAT, 0, &positions);
        gl.draw_elements(mode, indices.len() as i32, UNSIGNED_INT, indices);
        assert_eq!(gl.get_error(), NO_ERROR);
        pixels(&mut gl)
    };
    let lower = draw(QUADS, &[0, 1, 2, 3]);
    assert!(
        lower[..32].iter().all(|p| p[0] == 255),
        "the lower half is drawn"
    );
    assert!(lower[32..].iter().all(|p| p[0] == 0));
    // The upper quad's first corner is element 7 of 7: none of it is drawn (its triangle
    // (4, 5, 6) does not use element 7, and is not drawn either).
    assert_eq!(draw(QUADS, &[0, 1, 2, 3, 7, 4, 5, 6]), lower);
    assert_eq!(draw(POLYGON, &[4, 5, 6, 7]), draw(POLYGON, &[]));
    // Through glDrawArrays too.
    let mut gl = Context::with_threads(8, 8, Some(1));
    gl.enable_client_state(VERTEX_ARRAY);
    gl.vertex_pointer(3, FLOAT, 0, &positions);
    gl.draw_arrays(QUADS, 0, 8);
    assert_eq!(pixels(&mut gl), lower);
}
