//! The recorder's C text: golden strings for a few calls, floats that read back to the
//! same bits, and the matrices it answers. (Compiled and run on real GL by xtask's
//! `code` tests.)

use illume_gl::*;
use proptest::prelude::*;

fn recorded(f: impl FnOnce(&mut Recorder)) -> String {
    let mut gl = Recorder::new(8, 8);
    f(&mut gl);
    gl.calls().to_string()
}

#[test]
fn golden_calls() {
    let text = recorded(|gl| {
        gl.lightfv(LIGHT0, POSITION, &[0.0, 10.0, 10.0, 1.0]);
        gl.lightf(LIGHT1, SPOT_CUTOFF, 0.1);
        gl.materialfv(FRONT_AND_BACK, SHININESS, &[50.0, 99.0]);
        gl.clear(COLOR_BUFFER_BIT | DEPTH_BUFFER_BIT);
        gl.blend_func(ONE, ZERO);
        gl.stencil_op(KEEP, ZERO, INCR_WRAP);
        gl.stencil_func(EQUAL, -1, 0xFF);
        gl.depth_mask(false);
        gl.enable(0x1234);
        gl.translatef(-0.0, 1e-7, f32::NAN);
        gl.translated(0.1, f64::INFINITY, -1e300);
        gl.glu_look_at(5.0, 3.0, 2.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
        gl.glu_perspective(40.0, 1.5, 1.0, 100.0);
        gl.glut_solid_sphere(1.0, 32, 16);
        gl.begin(POINTS);
        gl.color4ub(255, 0, 7, 255);
        gl.vertex3f(1.0, 2.0, 3.0);
        gl.end();
        gl.shade_model(ILLUME_PHONG);
        gl.light_modeli(LIGHT_MODEL_COLOR_CONTROL, SEPARATE_SPECULAR_COLOR as i32);
    });
    let expected = "\
glLightfv(GL_LIGHT0, GL_POSITION, (const GLfloat[]){0.0f, 10.0f, 10.0f, 1.0f});
glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 0.1f);
glMaterialfv(GL_FRONT_AND_BACK, GL_SHININESS, (const GLfloat[]){50.0f});
glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
glBlendFunc(GL_ONE, GL_ZERO);
glStencilOp(GL_KEEP, GL_ZERO, GL_INCR_WRAP);
glStencilFunc(GL_EQUAL, -1, 0xFFu);
glDepthMask(GL_FALSE);
glEnable(0x1234);
glTranslatef(-0.0f, 1e-7f, NAN);
glTranslated(0.1, INFINITY, -1e300);
gluLookAt(5.0, 3.0, 2.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
gluPerspective(40.0, 1.5, 1.0, 100.0);
glutSolidSphere(1.0, 32, 16);
glBegin(GL_POINTS);
    glColor4ub(255, 0, 7, 255);
    glVertex3f(1.0f, 2.0f, 3.0f);
glEnd();
glShadeModel(GL_SMOOTH); /* illume: ILLUME_PHONG (per-pixel lighting) has no GL 1.x equivalent: Gouraud instead */
glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
";
    assert_eq!(text, expected);
}

#[test]
fn client_arrays_become_static_arrays_written_once() {
    let mut gl = Recorder::new(8, 8);
    let v = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0];
    gl.enable_client_state(VERTEX_ARRAY);
    gl.vertex_pointer(3, FLOAT, 0, &v);
    gl.draw_elements(TRIANGLES, 3, UNSIGNED_INT, &[0, 1, 2]);
    gl.vertex_pointer(3, FLOAT, 0, &v);
    // The second triangle reaches past the array's 3 elements: dropped, as GL's draw in
    // illume and the Mesa backend drops it.
    gl.draw_elements(TRIANGLES, 6, UNSIGNED_INT, &[0, 1, 2, 0, 1, 3]);
    gl.draw_arrays(TRIANGLE_STRIP, 0, 3);
    assert_eq!(
        gl.calls(),
        "glEnableClientState(GL_VERTEX_ARRAY);\n\
         glVertexPointer(3, GL_FLOAT, 0, array_0);\n\
         glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, indices_1);\n\
         glVertexPointer(3, GL_FLOAT, 0, array_0);\n\
         glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, indices_1);\n\
         glDrawArrays(GL_TRIANGLE_STRIP, 0, 3);\n"
    );
    let c = gl.finish();
    assert_eq!(c.matches("static const GLfloat array_0[9] = {").count(), 1);
    assert!(c.contains("static const GLuint indices_1[3] = {\n    0u, 1u, 2u,\n};"));
}

#[test]
fn short_slices_are_comments_and_invalid_value() {
    let mut gl = Recorder::new(8, 8);
    gl.lightfv(LIGHT0, DIFFUSE, &[1.0, 0.5]);
    gl.vertex_pointer(3, SHORT, 0, &[1.0; 3]);
    let mut px = [0u8; 15];
    gl.read_pixels(0, 0, 2, 2, RGBA, UNSIGNED_BYTE, &mut px);
    assert_eq!(gl.get_error(), INVALID_VALUE, "the first error wins");
    assert_eq!(gl.get_error(), NO_ERROR);
    let text = gl.calls();
    assert!(
        text.starts_with(
            "/* glLightfv: not made, too few values (illume records GL_INVALID_VALUE) */\n"
        ),
        "{text}"
    );
    assert!(text.contains(
        "/* glVertexPointer: not made, the data is GLfloat (illume records GL_INVALID_ENUM) */"
    ));
    assert!(text.contains("check_error(\"glGetError #2\");"));
}

/// The matrices the recorder answers are illume's context's, and a matrix read back and
/// loaded again is written as the C variable holding GL's own answer.
#[test]
fn matrices_read_back_are_the_contexts_and_named_in_c() {
    fn camera<G: Gl>(gl: &mut G) -> [f32; 16] {
        gl.matrix_mode(PROJECTION);
        gl.glu_perspective(35.0, 4.0 / 3.0, 0.5, 50.0);
        gl.frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 3.0);
        gl.matrix_mode(MODELVIEW);
        gl.glu_look_at(3.0, 4.0, 5.0, 0.0, 0.5, 0.0, 0.0, 1.0, 0.0);
        gl.push_matrix();
        gl.rotatef(33.0, 1.0, 2.0, 3.0);
        gl.scaled(2.0, 0.5, 1.0);
        gl.translatef(0.25, -1.0, 2.0);
        gl.pop_matrix();
        gl.rotated(10.0, 0.0, 1.0, 0.0);
        let mut m = [0.0f32; 16];
        gl.get_floatv(MODELVIEW_MATRIX, &mut m);
        let mut p = [0.0f32; 16];
        gl.get_floatv(PROJECTION_MATRIX, &mut p);
        gl.load_identity();
        gl.load_matrixf(&m);
        let mut out = [0.0f32; 16];
        for (o, (a, b)) in out.iter_mut().zip(m.iter().zip(&p)) {
            *o = a + b;
        }
        out
    }
    let mut rec = Recorder::new(8, 8);
    let mut ctx = Context::new(8, 8);
    assert_eq!(
        camera(&mut rec).map(f32::to_bits),
        camera(&mut ctx).map(f32::to_bits)
    );
    let text = rec.calls();
    assert!(
        text.contains("GLfloat modelview_1[16];\nglGetFloatv(GL_MODELVIEW_MATRIX, modelview_1);\n"),
        "{text}"
    );
    assert!(
        text.ends_with("glLoadIdentity();\nglLoadMatrixf(modelview_1);\n"),
        "{text}"
    );
}

#[test]
fn the_program_wraps_the_calls() {
    let mut gl = Recorder::new(320, 200);
    gl.clear(COLOR_BUFFER_BIT);
    let c = gl.finish();
    for part in [
        "#include <GL/freeglut.h>",
        "#include <math.h>",
        "static void draw(void)\n{\n    glClear(GL_COLOR_BUFFER_BIT);\n}\n",
        "glutInitDisplayMode(GLUT_RGBA | GLUT_ALPHA | GLUT_DEPTH | GLUT_STENCIL | GLUT_SINGLE);",
        "glutInitWindowSize(320, 200);",
        "glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, rgb);",
        "fprintf(f, \"P6\\n%d %d\\n255\\n\", w, h);",
        "out_path = argv[1];",
    ] {
        assert!(c.contains(part), "{part}\n---\n{c}");
    }
    assert!(
        !c.contains("show_floats"),
        "unused helpers are left out (-Wall)"
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(20_000))]
    /// Every finite float prints as a literal that Rust (like C) reads back to its bits.
    #[test]
    fn float_literals_round_trip(bits in any::<u32>()) {
        let f = f32::from_bits(bits);
        let s = Recorder::float_literal(f);
        if f.is_nan() {
            prop_assert_eq!(s, if f.is_sign_negative() { "-NAN" } else { "NAN" });
        } else if f.is_infinite() {
            prop_assert_eq!(s, if f < 0.0 { "-INFINITY" } else { "INFINITY" });
        } else {
            let body = s.strip_suffix('f').expect("a GLfloat literal ends in f");
            prop_assert!(body.contains('.') || body.contains('e'), "{} is a C float constant", s);
            prop_assert_eq!(body.parse::<f32>().unwrap().to_bits(), bits);
        }
    }

    #[test]
    fn double_literals_round_trip(bits in any::<u64>()) {
        let d = f64::from_bits(bits);
        prop_assume!(d.is_finite());
        let s = Recorder::double_literal(d);
        prop_assert!(s.contains('.') || s.contains('e'), "{} is a C floating constant", s);
        prop_assert_eq!(s.parse::<f64>().unwrap().to_bits(), bits);
    }
}
