//! Mesa (llvmpipe) behaviours that differ from GL and that illume does not reproduce,
//! probed on both: each test checks that illume gives GL's answer and that Mesa still
//! gives its own (when Mesa changes, the test says so, and the generator of
//! `gl_vs_mesa` may stop avoiding the case).

use illume_gl::*;
use illume_mesa::MesaGl;

fn mesa() -> MesaGl {
    MesaGl::new(8, 8).expect("Mesa (libosmesa6 or libEGL with llvmpipe) is required for this test")
}

/// One back-facing triangle over the whole window, lit by `GL_LIGHT0`'s defaults from
/// the front (so only the ambient term lights the back), two-sided, with
/// `glColorMaterial(face, mode)` and a colour per vertex (about (0.2, 0.8, 0.1)); the
/// pixel near the centre.
fn back_face(gl: &mut dyn Gl, face: u32, mode: u32) -> [u8; 4] {
    gl.enable(LIGHTING);
    gl.enable(LIGHT0);
    gl.light_modeli(LIGHT_MODEL_TWO_SIDE, 1);
    gl.color_material(face, mode);
    gl.enable(COLOR_MATERIAL);
    gl.normal3f(0.0, 0.0, 1.0);
    gl.begin(TRIANGLES);
    gl.color3f(0.2, 0.9, 0.1);
    gl.vertex2f(-1.0, -1.0);
    gl.color3f(0.3, 0.8, 0.0);
    gl.vertex2f(-1.0, 3.0);
    gl.color3f(0.1, 0.7, 0.2);
    gl.vertex2f(3.0, -1.0);
    gl.end();
    let mut px = [0u8; 4];
    gl.read_pixels(4, 4, 1, 1, RGBA, UNSIGNED_BYTE, &mut px);
    assert_eq!(gl.get_error(), NO_ERROR);
    px
}

/// `glColorMaterial(GL_BACK, ...)` under two-sided lighting, the colour changing from
/// vertex to vertex inside begin/end: GL lights the back face with the global ambient
/// times the back ambient, 0.2 x 0.2 (10 in bytes) when the ambient is not tracked, 0.2 x
/// the colour when it is, and illume does. Mesa's green and blue there are not GL's and
/// not even stable (runs gave (10, 0, 0), (10, 255, 255) and (10, 177, 177) for the same
/// program: an attribute read that nothing wrote), so only illume's answer is asserted;
/// this is `gl_vs_mesa`'s seed 32. Tracking the front or both faces agrees with Mesa.
#[test]
fn back_only_colour_material_lights_back_faces_as_gl_says() {
    let cases = [
        (DIFFUSE, [10, 10, 10, 255]),
        (SPECULAR, [10, 10, 10, 255]),
        (AMBIENT_AND_DIFFUSE, [10, 42, 5, 255]),
    ];
    for (mode, gl_answer) in cases {
        let ours = back_face(&mut Context::with_threads(8, 8, Some(1)), BACK, mode);
        assert!(
            ours.iter().zip(gl_answer).all(|(a, b)| a.abs_diff(b) <= 1),
            "{mode:#x}: illume {ours:?}, GL {gl_answer:?}"
        );
        eprintln!(
            "glColorMaterial(GL_BACK, {mode:#x}): GL {gl_answer:?}, Mesa {:?}",
            back_face(&mut mesa(), BACK, mode)
        );
        for face in [FRONT, FRONT_AND_BACK] {
            let ours = back_face(&mut Context::with_threads(8, 8, Some(1)), face, mode);
            let theirs = back_face(&mut mesa(), face, mode);
            assert_eq!(ours, theirs, "{face:#x} {mode:#x}");
        }
    }
}

/// `glMaterial` then `glEnable(GL_COLOR_MATERIAL)` with no call between that flushes
/// Mesa's vertex buffer: GL applies them in order (the tracked diffuse becomes the
/// current colour); Mesa applies the pending `glMaterial` after the enable's update (a
/// query between the two calls makes Mesa agree).
#[test]
fn a_pending_material_outlives_enabling_colour_material_on_mesa() {
    let run = |gl: &mut dyn Gl, flush_between: bool| {
        gl.color4f(0.9, 0.5, 0.2, 1.0);
        gl.materialfv(FRONT_AND_BACK, DIFFUSE, &[0.3, 0.7, 0.4, 1.0]);
        if flush_between {
            let mut d = [0.0; 4];
            gl.get_materialfv(FRONT, DIFFUSE, &mut d);
        }
        gl.enable(COLOR_MATERIAL);
        let mut d = [0.0; 4];
        gl.get_materialfv(FRONT, DIFFUSE, &mut d);
        d
    };
    let tracked = [0.9, 0.5, 0.2, 1.0];
    for flush in [false, true] {
        assert_eq!(
            run(&mut Context::with_threads(8, 8, Some(1)), flush),
            tracked
        );
    }
    assert_eq!(run(&mut mesa(), true), tracked);
    assert_eq!(
        run(&mut mesa(), false),
        [0.3, 0.7, 0.4, 1.0],
        "Mesa changed"
    );
}
