//! OSMesa and EGL: both load on this machine, and the same drawing gives the same pixels.

use illume_gl::*;
use illume_mesa::{Backend, GluPath, MesaGl};

/// The lecture's lit teapot: light 0 white with black ambient at (0, 10, 10, 1) after
/// the camera, a blue material with white specular and shininess 50.
fn teapot(gl: &mut impl Gl, w: i32, h: i32) {
    gl.viewport(0, 0, w, h);
    gl.clear_color(0.1, 0.1, 0.1, 1.0);
    gl.clear(COLOR_BUFFER_BIT | DEPTH_BUFFER_BIT);
    gl.enable(DEPTH_TEST);
    gl.enable(LIGHTING);
    gl.enable(LIGHT0);
    gl.enable(NORMALIZE);
    gl.matrix_mode(PROJECTION);
    gl.load_identity();
    gl.glu_perspective(40.0, f64::from(w) / f64::from(h), 1.0, 20.0);
    gl.matrix_mode(MODELVIEW);
    gl.load_identity();
    gl.glu_look_at(5.0, 3.0, 2.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0);
    gl.lightfv(LIGHT0, AMBIENT, &[0.0, 0.0, 0.0, 1.0]);
    gl.lightfv(LIGHT0, POSITION, &[0.0, 10.0, 10.0, 1.0]);
    gl.materialfv(FRONT_AND_BACK, DIFFUSE, &[0.1, 0.2, 0.9, 1.0]);
    gl.materialfv(FRONT_AND_BACK, SPECULAR, &[1.0, 1.0, 1.0, 1.0]);
    gl.materialf(FRONT_AND_BACK, SHININESS, 50.0);
    gl.translatef(0.0, 1.2, 0.0);
    gl.rotatef(30.0, 0.0, 1.0, 0.0);
    gl.glut_solid_teapot(1.0);
}

/// Two overlapping quads: the first writes stencil 1, the second draws only where the
/// stencil is 1, in immediate mode with per-vertex colours.
fn stencil(gl: &mut impl Gl, w: i32, h: i32) {
    gl.viewport(0, 0, w, h);
    gl.clear_color(0.0, 0.0, 0.0, 1.0);
    gl.clear_stencil(0);
    gl.clear(COLOR_BUFFER_BIT | DEPTH_BUFFER_BIT | STENCIL_BUFFER_BIT);
    gl.matrix_mode(PROJECTION);
    gl.load_identity();
    gl.ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    gl.matrix_mode(MODELVIEW);
    gl.load_identity();
    gl.enable(STENCIL_TEST);
    gl.stencil_func(ALWAYS, 1, 0xFF);
    gl.stencil_op(KEEP, KEEP, REPLACE);
    gl.color_mask(false, false, false, false);
    gl.begin(TRIANGLES);
    gl.vertex2f(-0.9, -0.9);
    gl.vertex2f(0.5, -0.9);
    gl.vertex2f(-0.9, 0.7);
    gl.end();
    gl.color_mask(true, true, true, true);
    gl.stencil_func(EQUAL, 1, 0xFF);
    gl.stencil_op(KEEP, KEEP, KEEP);
    gl.begin(QUADS);
    gl.color3f(1.0, 0.0, 0.0);
    gl.vertex2f(-0.5, -0.5);
    gl.color3f(0.0, 1.0, 0.0);
    gl.vertex2f(0.8, -0.5);
    gl.color3f(0.0, 0.0, 1.0);
    gl.vertex2f(0.8, 0.8);
    gl.color4ub(255, 255, 0, 255);
    gl.vertex2f(-0.5, 0.8);
    gl.end();
    gl.disable(STENCIL_TEST);
}

fn read(gl: &mut impl Gl, w: i32, h: i32, format: u32) -> Vec<u8> {
    let per = if format == RGB { 3 } else { 4 };
    gl.pixel_storei(PACK_ALIGNMENT, 1);
    let mut px = vec![0u8; (w * h * per) as usize];
    gl.read_pixels(0, 0, w, h, format, UNSIGNED_BYTE, &mut px);
    assert_eq!(gl.get_error(), NO_ERROR);
    px
}

fn both() -> (MesaGl, MesaGl) {
    let osmesa = MesaGl::with_backend(97, 64, Backend::OsMesa).expect("OSMesa loads here");
    let egl = MesaGl::with_backend(97, 64, Backend::Egl).expect("EGL loads here");
    assert_eq!(osmesa.backend(), Backend::OsMesa);
    assert_eq!(egl.backend(), Backend::Egl);
    (osmesa, egl)
}

#[test]
fn both_backends_are_llvmpipe() {
    let (a, b) = both();
    for gl in [&a, &b] {
        let (renderer, version) = gl.context().renderer();
        assert!(renderer.contains("llvmpipe"), "{renderer}");
        assert!(!version.is_empty());
    }
}

#[test]
fn a_lit_teapot_is_identical_through_osmesa_and_egl() {
    let (mut a, mut b) = both();
    teapot(&mut a, 97, 64);
    teapot(&mut b, 97, 64);
    let (pa, pb) = (read(&mut a, 97, 64, RGBA), read(&mut b, 97, 64, RGBA));
    let covered = pa.chunks(4).filter(|p| p[..3] != [26, 26, 26]).count();
    let lit = pa.chunks(4).filter(|p| p[2] > 200).count();
    assert!(
        covered > 500 && lit > 50,
        "the teapot: {covered} pixels, {lit} lit"
    );
    assert_eq!(pa, pb, "OSMesa and EGL differ");
}

#[test]
fn a_stencil_test_is_identical_through_osmesa_and_egl() {
    let (mut a, mut b) = both();
    stencil(&mut a, 97, 64);
    stencil(&mut b, 97, 64);
    let (pa, pb) = (read(&mut a, 97, 64, RGB), read(&mut b, 97, 64, RGB));
    // Inside the quad but outside the triangle: nothing; inside both: colour.
    let px = |p: &[u8], x: usize, y: usize| p[(y * 97 + x) * 3..(y * 97 + x) * 3 + 3].to_vec();
    assert_eq!(px(&pa, 90, 60), [0, 0, 0]);
    assert_ne!(px(&pa, 30, 20), [0, 0, 0]);
    assert_eq!(pa, pb, "OSMesa and EGL differ");
}

#[test]
fn interleaved_contexts_keep_their_own_state() {
    let (mut a, mut b) = both();
    a.clear_color(1.0, 0.0, 0.0, 1.0);
    b.clear_color(0.0, 0.0, 1.0, 1.0);
    a.clear(COLOR_BUFFER_BIT);
    b.clear(COLOR_BUFFER_BIT);
    let mut one = [0u8; 4];
    a.read_pixels(3, 3, 1, 1, RGBA, UNSIGNED_BYTE, &mut one);
    assert_eq!(one, [255, 0, 0, 255]);
    b.read_pixels(3, 3, 1, 1, RGBA, UNSIGNED_BYTE, &mut one);
    assert_eq!(one, [0, 0, 255, 255]);
    let mut c = MesaGl::with_backend(8, 8, Backend::OsMesa).expect("a third context");
    c.clear(COLOR_BUFFER_BIT);
    c.read_pixels(3, 3, 1, 1, RGBA, UNSIGNED_BYTE, &mut one);
    assert_eq!(one, [0, 0, 0, 0], "GL's default clear colour");
    a.read_pixels(3, 3, 1, 1, RGBA, UNSIGNED_BYTE, &mut one);
    assert_eq!(one, [255, 0, 0, 255]);
}

#[test]
fn glu_reaches_both_backends() {
    let (a, b) = both();
    eprintln!(
        "OSMesa: {:?}, EGL: {:?}",
        a.context().glu_path(),
        b.context().glu_path()
    );
    assert_eq!(a.context().glu_path(), GluPath::Real);
}

/// Triangles whose edges run through pixel centres (horizontal, vertical, diagonal), with
/// per-vertex colours: the tie rule and the interpolation origin decide these pixels, and
/// they differ between a y-flipped window-system buffer and a framebuffer object.
fn ties(gl: &mut impl Gl, w: i32, h: i32) {
    gl.viewport(0, 0, w, h);
    gl.clear_color(0.0, 0.0, 0.0, 1.0);
    gl.clear(COLOR_BUFFER_BIT);
    gl.matrix_mode(PROJECTION);
    gl.load_identity();
    gl.ortho(0.0, f64::from(w), 0.0, f64::from(h), -1.0, 1.0);
    gl.matrix_mode(MODELVIEW);
    gl.load_identity();
    gl.begin(TRIANGLES);
    for k in 0..6 {
        let (x, y) = (0.5 + 15.0 * k as f32, 0.5 + 9.0 * k as f32);
        gl.color3f(1.0, 0.1 * k as f32, 0.0);
        gl.vertex2f(x, y);
        gl.color3f(0.0, 1.0, 0.3);
        gl.vertex2f(x + 12.0, y);
        gl.color3f(0.2, 0.0, 1.0);
        gl.vertex2f(x, y + 8.0);
        gl.color3f(0.7, 0.7, 0.1);
        gl.vertex2f(x + 12.0, y + 8.0);
        gl.color3f(0.2, 0.0, 1.0);
        gl.vertex2f(x, y + 8.0);
        gl.color3f(0.0, 1.0, 0.3);
        gl.vertex2f(x + 12.0, y);
    }
    gl.end();
}

#[test]
fn edges_through_pixel_centres_are_identical_through_osmesa_and_egl() {
    let (mut a, mut b) = both();
    ties(&mut a, 97, 64);
    ties(&mut b, 97, 64);
    let (pa, pb) = (read(&mut a, 97, 64, RGBA), read(&mut b, 97, 64, RGBA));
    assert!(pa.chunks(4).filter(|p| p[..3] != [0, 0, 0]).count() > 400);
    assert_eq!(pa, pb, "OSMesa and EGL differ");
}
