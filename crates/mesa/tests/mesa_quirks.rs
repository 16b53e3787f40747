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

/// A `GL_LINE_LOOP` of `n` vertices round a circle, unlit and flat (a colour per
/// vertex), with `glMaterial(face, pname)` calls before the vertices `at` names: the
/// picture (32 x 32).
fn line_loop(gl: &mut dyn Gl, n: usize, at: &[(usize, u32, u32)]) -> Vec<u8> {
    gl.viewport(0, 0, 32, 32);
    gl.shade_model(FLAT);
    gl.begin(LINE_LOOP);
    for i in 0..n {
        for &(_, face, pname) in at.iter().filter(|a| a.0 == i) {
            if pname == SHININESS {
                gl.materialf(face, pname, 10.0);
            } else {
                gl.materialfv(face, pname, &[0.5, 0.5, 0.5, 1.0]);
            }
        }
        let a = i as f32 / n as f32 * std::f32::consts::TAU;
        gl.color3f(
            (i % 2) as f32,
            (i / 2 % 2) as f32,
            0.5 + (i / 4 % 2) as f32 * 0.5,
        );
        gl.vertex2f(0.9 * a.cos(), 0.9 * a.sin());
    }
    gl.end();
    let mut px = vec![0u8; 32 * 32 * 4];
    gl.read_pixels(0, 0, 32, 32, RGBA, UNSIGNED_BYTE, &mut px);
    assert_eq!(gl.get_error(), NO_ERROR);
    px
}

/// `glMaterial` between begin and end cuts Mesa's draw where it adds an attribute to the
/// vertex format, and a cut line loop loses and repeats segments (`Context` follows the
/// rule, context/wraps.rs): 300 random loops of 3 to 10 vertices with 0 to 5 material
/// calls (every face and parameter) draw the same pictures on both; the loop with a
/// front ambient before vertex 3 and a front diffuse before vertex 5 is not GL's picture.
#[test]
fn line_loops_cut_by_glmaterial_are_mesas() {
    let mut r = illume_testkit::Rng::new(12345);
    for case in 0..300 {
        let n = 3 + r.below(8);
        let mut at: Vec<(usize, u32, u32)> = (0..r.below(6))
            .map(|_| {
                (
                    r.below(n),
                    [FRONT, BACK, FRONT_AND_BACK][r.below(3)],
                    [
                        AMBIENT,
                        DIFFUSE,
                        SPECULAR,
                        EMISSION,
                        AMBIENT_AND_DIFFUSE,
                        SHININESS,
                    ][r.below(6)],
                )
            })
            .collect();
        at.sort_by_key(|a| a.0);
        let ours = line_loop(&mut Context::with_threads(32, 32, Some(1)), n, &at);
        let theirs = line_loop(&mut MesaGl::new(32, 32).unwrap(), n, &at);
        assert!(
            ours == theirs,
            "case {case}: {n} vertices, materials {at:?}"
        );
    }
    let cut = [(3, FRONT, AMBIENT), (5, FRONT, DIFFUSE)];
    assert_ne!(
        line_loop(&mut mesa_32(), 7, &cut),
        line_loop(&mut mesa_32(), 7, &[]),
        "Mesa draws cut line loops as GL now"
    );
}

fn mesa_32() -> MesaGl {
    MesaGl::new(32, 32).expect("Mesa is required for this test")
}

/// One triangle over the window, back-facing (normal away from `GL_LIGHT0`, so the back
/// is lit) under two-sided lighting, whose back `pname` is set between begin and end by
/// the calls `calls`; the state before: front (0.3, 0.3, 0.3), back (0, 0, 0.6).
fn back_material_in_begin(gl: &mut dyn Gl, pname: u32, calls: &[(u32, [f32; 4])]) -> [u8; 4] {
    gl.enable(LIGHTING);
    gl.enable(LIGHT0);
    gl.lightfv(LIGHT0, AMBIENT, &[1.0, 1.0, 1.0, 1.0]);
    gl.light_modelfv(LIGHT_MODEL_AMBIENT, &[0.0, 0.0, 0.0, 1.0]);
    gl.light_modeli(LIGHT_MODEL_TWO_SIDE, 1);
    for p in [AMBIENT, DIFFUSE, SPECULAR, EMISSION] {
        gl.materialfv(FRONT_AND_BACK, p, &[0.0, 0.0, 0.0, 1.0]);
    }
    gl.materialfv(FRONT, pname, &[0.3, 0.3, 0.3, 1.0]);
    gl.materialfv(BACK, pname, &[0.0, 0.0, 0.6, 1.0]);
    gl.normal3f(0.0, 0.0, -1.0);
    gl.begin(TRIANGLES);
    for (face, c) in calls {
        gl.materialfv(*face, pname, c);
    }
    gl.vertex2f(-1.0, -1.0);
    gl.vertex2f(-1.0, 3.0);
    gl.vertex2f(3.0, -1.0);
    gl.end();
    let mut px = [0u8; 4];
    gl.read_pixels(4, 4, 1, 1, RGBA, UNSIGNED_BYTE, &mut px);
    assert_eq!(gl.get_error(), NO_ERROR);
    px
}

/// A back material set between begin and end (a per-vertex attribute) under two-sided
/// lighting: GL lights back faces with it, and illume does; Mesa (llvmpipe) reads
/// something else for the back ambient and diffuse (specular too, probed with the
/// light's specular) unless the call set both faces: `glMaterial(GL_BACK)` alone gave
/// (0, 255, 255) for green (0, 204, 0), like seed 32's unwritten attribute, and
/// `GL_FRONT` then `GL_BACK` gave black; in a strip the back faces took the front
/// ambient set at a later vertex. Emission, and `GL_FRONT_AND_BACK`, agree, but not for
/// the vertices before that call in a strip (the ones Mesa copies into its next draw):
/// with front ambient (0.6, 0, 0) and back (0, 0.6, 0) before `glBegin` and
/// `glMaterial(GL_FRONT_AND_BACK, GL_AMBIENT)` at vertex 3, the back faces there come
/// out as if their back ambient were 0 (black for GL's 76 green); restricting the random
/// programs to `GL_FRONT_AND_BACK` under two-sided lighting still left 5 of 400 seeds
/// differing (122 133 158 264 315). This is why
/// `gl_vs_mesa` holds material changes between begin and end out under two-sided
/// lighting; only illume's answer is asserted (Mesa's value is not stable).
#[test]
fn back_materials_between_begin_and_end_are_not_gls_on_mesa() {
    let green = [0.0, 0.8, 0.0, 1.0];
    let red = [0.8, 0.0, 0.0, 1.0];
    for pname in [AMBIENT, DIFFUSE] {
        for calls in [
            vec![(BACK, green)],
            vec![(FRONT, red), (BACK, green)],
            vec![(FRONT_AND_BACK, green)],
        ] {
            let ours =
                back_material_in_begin(&mut Context::with_threads(8, 8, Some(1)), pname, &calls);
            assert_eq!(ours, [0, 204, 0, 255], "{pname:#x} {calls:?}");
            let theirs = back_material_in_begin(&mut mesa(), pname, &calls);
            eprintln!("{pname:#x} {calls:?}: GL {ours:?}, Mesa {theirs:?}");
            if calls[0].0 == FRONT_AND_BACK {
                assert_eq!(theirs, ours, "{pname:#x}");
            }
        }
    }
}
