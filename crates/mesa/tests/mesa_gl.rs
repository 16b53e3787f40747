//! What `MesaGl` adds to forwarding: owned client arrays, skipped primitives, checked
//! pixel reads, refused short slices, and `ILLUME_PHONG`.

use illume_gl::*;
use illume_mesa::MesaGl;

const W: i32 = 32;
const H: i32 = 32;

fn gl() -> MesaGl {
    let mut gl = MesaGl::new(W as u32, H as u32).expect("Mesa loads here");
    gl.matrix_mode(PROJECTION);
    gl.ortho(0.0, f64::from(W), 0.0, f64::from(H), -1.0, 1.0);
    gl.matrix_mode(MODELVIEW);
    gl.clear_color(0.0, 0.0, 0.0, 1.0);
    gl.clear(COLOR_BUFFER_BIT);
    gl
}

fn frame(gl: &mut MesaGl) -> Vec<u8> {
    let mut px = vec![0u8; (W * H * 4) as usize];
    gl.read_pixels(0, 0, W, H, RGBA, UNSIGNED_BYTE, &mut px);
    assert_eq!(gl.get_error(), NO_ERROR);
    px
}

fn pixel(px: &[u8], x: i32, y: i32) -> [u8; 4] {
    let i = ((y * W + x) * 4) as usize;
    [px[i], px[i + 1], px[i + 2], px[i + 3]]
}

/// A 4 x 4 grid of vertices 8 pixels apart, with a colour each.
fn grid(gl: &mut MesaGl) {
    let mut pos = Vec::new();
    let mut col = Vec::new();
    for j in 0..4 {
        for i in 0..4 {
            pos.extend([2.0 + 9.0 * i as f32, 2.0 + 9.0 * j as f32, 0.0]);
            col.extend([i as f32 / 3.0, j as f32 / 3.0, 0.5, 1.0]);
        }
    }
    gl.enable_client_state(VERTEX_ARRAY);
    gl.enable_client_state(COLOR_ARRAY);
    gl.vertex_pointer(3, FLOAT, 0, &pos);
    gl.color_pointer(4, FLOAT, 0, &col);
    // `pos` and `col` drop here: the backend holds its own copies.
}

#[test]
fn client_arrays_outlive_the_slices_and_draw_like_immediate_mode() {
    let mut a = gl();
    grid(&mut a);
    a.draw_elements(TRIANGLES, 6, UNSIGNED_INT, &[0, 1, 4, 1, 5, 4]);
    let arrays = frame(&mut a);
    let mut b = gl();
    b.begin(TRIANGLES);
    for k in [0u32, 1, 4, 1, 5, 4] {
        let (i, j) = (k % 4, k / 4);
        b.color4f(i as f32 / 3.0, j as f32 / 3.0, 0.5, 1.0);
        b.vertex3f(2.0 + 9.0 * i as f32, 2.0 + 9.0 * j as f32, 0.0);
    }
    b.end();
    assert_eq!(arrays, frame(&mut b));
    assert_ne!(pixel(&arrays, 6, 6), [0, 0, 0, 255]);
}

#[test]
fn primitives_with_an_index_past_the_end_are_skipped_and_the_rest_drawn() {
    let bad = 16; // the grid has 16 vertices
    let cases: [(u32, &[u32], u32, &[u32]); 4] = [
        (
            TRIANGLES,
            &[0, 1, 4, 1, bad, 4, 5, 6, 9],
            TRIANGLES,
            &[0, 1, 4, 5, 6, 9],
        ),
        (
            TRIANGLE_FAN,
            &[5, 0, 1, 2, bad, 10, 9],
            TRIANGLES,
            &[5, 0, 1, 5, 1, 2, 5, 10, 9],
        ),
        (
            QUADS,
            &[0, 1, 5, 4, 1, 2, bad, 5, 10, 11, 15, 14],
            QUADS,
            &[0, 1, 5, 4, 10, 11, 15, 14],
        ),
        (
            QUAD_STRIP,
            &[0, 4, 1, 5, 2, bad, 3, 7],
            QUAD_STRIP,
            &[0, 4, 1, 5],
        ),
    ];
    for (mode, indices, same_mode, same) in cases {
        let mut a = gl();
        grid(&mut a);
        a.draw_elements(mode, indices.len() as i32, UNSIGNED_INT, indices);
        assert_eq!(a.get_error(), NO_ERROR);
        let mut b = gl();
        grid(&mut b);
        b.draw_elements(same_mode, same.len() as i32, UNSIGNED_INT, same);
        let (pa, pb) = (frame(&mut a), frame(&mut b));
        assert!(
            pa.chunks(4).any(|p| p != [0, 0, 0, 255]),
            "mode 0x{mode:X} drew nothing"
        );
        assert_eq!(pa, pb, "mode 0x{mode:X}");
    }
}

#[test]
fn a_strip_with_a_bad_index_keeps_every_triangle_without_it() {
    let (mut a, mut b) = (gl(), gl());
    for gl in [&mut a, &mut b] {
        grid(gl);
        // The grid's strip winds clockwise: cull the back faces of that, which checks
        // the winding of every kept triangle.
        gl.front_face(CW);
        gl.enable(CULL_FACE);
    }
    a.draw_elements(
        TRIANGLE_STRIP,
        9,
        UNSIGNED_INT,
        &[0, 4, 1, 5, 16, 6, 2, 7, 3],
    );
    // Triangles 0 and 1 (before the bad index), 5 and 6 (after it), in GL's order: the
    // odd ones as i + 1, i, i + 2.
    b.draw_elements(
        TRIANGLES,
        12,
        UNSIGNED_INT,
        &[0, 4, 1, 1, 4, 5, 2, 6, 7, 2, 7, 3],
    );
    let (pa, pb) = (frame(&mut a), frame(&mut b));
    assert!(pixel(&pa, 4, 6) != [0, 0, 0, 255] && pixel(&pa, 22, 6) != [0, 0, 0, 255]);
    assert_eq!(pa, pb);
}

#[test]
fn draw_arrays_past_the_end_draws_the_whole_primitives_before_it() {
    let mut a = gl();
    grid(&mut a);
    a.draw_arrays(TRIANGLES, 9, 9); // elements 9..18: one whole triangle (9, 10, 11)
    assert_eq!(a.get_error(), NO_ERROR);
    let mut b = gl();
    grid(&mut b);
    b.draw_arrays(TRIANGLES, 9, 3);
    assert_eq!(frame(&mut a), frame(&mut b));
}

#[test]
fn an_enabled_array_without_a_pointer_draws_nothing() {
    let mut a = gl();
    grid(&mut a);
    a.enable_client_state(NORMAL_ARRAY); // never given a pointer: 0 elements
    a.draw_arrays(TRIANGLES, 0, 3);
    a.draw_elements(TRIANGLES, 3, UNSIGNED_INT, &[0, 1, 4]);
    assert_eq!(a.get_error(), NO_ERROR);
    assert!(frame(&mut a).chunks(4).all(|p| p == [0, 0, 0, 255]));
}

#[test]
fn read_pixels_leaves_row_padding_and_pixels_outside_alone() {
    let mut gl = gl();
    gl.clear_color(1.0, 0.5, 0.0, 1.0);
    gl.clear(COLOR_BUFFER_BIT);
    // RGB, 3 x 2 at alignment 4: rows of 9 bytes, 12 apart.
    let mut px = [0xAAu8; 24];
    gl.read_pixels(0, 0, 3, 2, RGB, UNSIGNED_BYTE, &mut px);
    assert_eq!(gl.get_error(), NO_ERROR);
    assert_eq!(px[..9], [255, 128, 0, 255, 128, 0, 255, 128, 0]);
    assert_eq!(px[9..12], [0xAA; 3], "row padding untouched");
    assert_eq!(px[12..21], px[..9]);
    assert_eq!(px[21..], [0xAA; 3]);
    // A pixel outside the framebuffer is left as it was.
    let mut one = [7u8; 8];
    gl.read_pixels(W - 1, 0, 2, 1, RGBA, UNSIGNED_BYTE, &mut one);
    assert_eq!(one, [255, 128, 0, 255, 7, 7, 7, 7]);
}

#[test]
fn a_refused_call_changes_no_state() {
    let mut gl = gl();
    gl.lightfv(LIGHT0, POSITION, &[1.0, 2.0, 3.0]);
    gl.load_matrixf(&[2.0; 15]);
    gl.vertex_pointer(3, FLOAT, -4, &[9.0; 9]);
    assert_eq!(gl.get_error(), INVALID_VALUE);
    let mut p = [0.0; 4];
    gl.get_lightfv(LIGHT0, POSITION, &mut p);
    assert_eq!(p, [0.0, 0.0, 1.0, 0.0], "GL's default");
    let mut m = [0.0; 16];
    gl.get_floatv(MODELVIEW_MATRIX, &mut m);
    assert_eq!(m[0], 1.0);
    assert_eq!(gl.get_error(), NO_ERROR);
}

#[test]
fn queries_write_only_what_the_pname_holds() {
    let mut gl = gl();
    let mut v = [-1i32; 6];
    gl.get_integerv(VIEWPORT, &mut v);
    assert_eq!(v, [0, 0, W, H, -1, -1]);
    let mut b = [false; 5];
    gl.get_booleanv(COLOR_WRITEMASK, &mut b);
    assert_eq!(b, [true, true, true, true, false]);
    let mut f = [5.0f32; 2];
    gl.get_floatv(DEPTH_FUNC, &mut f);
    assert_eq!(f, [LESS as f32, 5.0]);
    assert_eq!(gl.get_error(), NO_ERROR);
}

/// A coarse sphere under a close positional light with a tight highlight.
fn sphere(gl: &mut MesaGl, model: u32) -> Vec<u8> {
    gl.matrix_mode(PROJECTION);
    gl.load_identity();
    gl.ortho(-1.2, 1.2, -1.2, 1.2, -5.0, 5.0);
    gl.matrix_mode(MODELVIEW);
    gl.load_identity();
    gl.clear(COLOR_BUFFER_BIT | DEPTH_BUFFER_BIT);
    gl.enable(DEPTH_TEST);
    gl.enable(LIGHTING);
    gl.enable(LIGHT0);
    gl.lightfv(LIGHT0, POSITION, &[0.5, 0.5, 2.0, 1.0]);
    gl.materialfv(FRONT, SPECULAR, &[1.0, 1.0, 1.0, 1.0]);
    gl.materialf(FRONT, SHININESS, 80.0);
    gl.shade_model(model);
    gl.glut_solid_sphere(1.0, 8, 6);
    frame(gl)
}

#[test]
fn illume_phong_lights_per_pixel() {
    let mut gl = gl();
    let smooth = sphere(&mut gl, SMOOTH);
    let phong = sphere(&mut gl, ILLUME_PHONG);
    assert_eq!(gl.get_error(), NO_ERROR);
    let mut model = [0];
    gl.get_integerv(SHADE_MODEL, &mut model);
    assert_eq!(model[0], ILLUME_PHONG as i32);
    // Same coverage, different colours: the highlight is between the coarse vertices.
    let covered = |px: &[u8]| px.chunks(4).filter(|p| p[..3] != [0, 0, 0]).count();
    assert_eq!(covered(&smooth), covered(&phong));
    let brightest = |px: &[u8]| px.chunks(4).map(|p| p[1]).max().unwrap_or(0);
    assert_eq!(brightest(&phong), 255, "phong reaches the highlight's peak");
    assert!(smooth != phong);
    // Back to smooth: Mesa's fixed function again, the same pixels as before.
    assert_eq!(sphere(&mut gl, SMOOTH), smooth);
}
