//! A process that loads EGL before OSMesa (as where OSMesa is missing): GLU then binds
//! to glvnd's dispatch, which reaches EGL contexts; OSMesa contexts made afterwards fall
//! back to GLU's formulas. One test, so that the loading order is this file's.

use illume_gl::*;
use illume_mesa::{Backend, GluPath, MesaGl, glu_look_at_rotation};

fn camera(gl: &mut MesaGl) -> [f32; 32] {
    gl.matrix_mode(PROJECTION);
    gl.load_identity();
    gl.glu_perspective(37.0, 1.3, 0.7, 30.0);
    gl.matrix_mode(MODELVIEW);
    gl.load_identity();
    gl.glu_look_at(5.0, 3.0, 2.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0);
    let mut m = [0.0; 32];
    gl.get_floatv(PROJECTION_MATRIX, &mut m[..16]);
    gl.get_floatv(MODELVIEW_MATRIX, &mut m[16..]);
    assert_eq!(gl.get_error(), NO_ERROR);
    m
}

#[test]
fn egl_first_reaches_the_real_glu_and_osmesa_after_it_gets_the_same_matrices() {
    let mut egl = MesaGl::with_backend(8, 8, Backend::Egl).expect("EGL loads here");
    assert_eq!(
        egl.context().glu_path(),
        GluPath::Real,
        "glvnd's dispatch reaches EGL"
    );
    let real = camera(&mut egl);
    let mut osmesa = MesaGl::with_backend(8, 8, Backend::OsMesa).expect("OSMesa loads here");
    assert_eq!(
        osmesa.context().glu_path(),
        GluPath::Formulas,
        "GLU was bound to glvnd before OSMesa loaded"
    );
    let formulas = camera(&mut osmesa);
    assert_eq!(real, formulas, "GLU's formulas against the real GLU");

    // Many cameras: the real gluLookAt (EGL) against the formula (OSMesa) and GLU's
    // source, exactly.
    let mut differ = Vec::new();
    let mut x = 0.123_456_789f64;
    let mut next = || {
        x = (x * 3.987_654_321 + 0.314_159).fract();
        x * 20.0 - 10.0
    };
    for _ in 0..500 {
        let v: Vec<f64> = (0..9).map(|_| next()).collect();
        let mut m = [[0.0f32; 16]; 2];
        for (gl, m) in [&mut egl, &mut osmesa].into_iter().zip(&mut m) {
            gl.load_identity();
            gl.glu_look_at(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]);
            gl.get_floatv(MODELVIEW_MATRIX, m);
        }
        let source =
            glu_look_at_rotation([v[0], v[1], v[2]], [v[3], v[4], v[5]], [v[6], v[7], v[8]]);
        if m[0] != m[1] || m[0][..12] != source[..12] {
            differ.push((v, m));
        }
    }
    assert!(
        differ.is_empty(),
        "{} of 500 differ, first: {:?}",
        differ.len(),
        differ[0]
    );
}
