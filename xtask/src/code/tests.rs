//! The recorder's C programs compiled with gcc, run on Mesa in a real GLX window under
//! Xvfb, and compared with the same programs drawn by `illume_mesa::MesaGl` and by
//! illume's `Context`.
//!
//! Needs gcc, freeglut's and GLU's headers (`libglut-dev`, `libglu1-mesa-dev`), `xvfb`
//! and Mesa: `cargo xtask test` installs them (see `test.rs`).

use std::path::{Path, PathBuf};
use std::process::Command;

use illume::gl::*;
use illume::render::compare::{Comparison, Tolerance, compare};
use illume::shade::ShadeModel;

/// A scratch directory under `target/` for this test's files.
fn scratch(name: &str) -> PathBuf {
    let dir = crate::workspace_root().join("target/code-tests").join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("target/ is writable");
    dir
}

/// Compiles `source` as `dir/name.c` with `-Wall -Wextra -Werror`; the executable's path.
fn build(dir: &Path, name: &str, source: &str) -> PathBuf {
    let c = dir.join(format!("{name}.c"));
    let exe = dir.join(name);
    std::fs::write(&c, source).expect("writable");
    let out = Command::new("gcc")
        .args(["-std=c99", "-Wall", "-Wextra", "-Werror", "-o"])
        .arg(&exe)
        .arg(&c)
        .args(["-lglut", "-lGLU", "-lGL", "-lm"])
        .output()
        .expect("gcc runs (cargo xtask test installs what this test needs)");
    assert!(
        out.status.success(),
        "gcc {}: {}",
        c.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    exe
}

/// Runs every `(program, ppm)` in one Xvfb server (`xvfb-run -a`, a 1280x1024x24
/// screen); returns each program's stderr.
fn run_in_xvfb(runs: &[(PathBuf, PathBuf)]) -> Vec<String> {
    let mut script = String::from("set -e\n");
    let logs: Vec<PathBuf> = runs
        .iter()
        .map(|(_, ppm)| ppm.with_extension("log"))
        .collect();
    for ((exe, ppm), log) in runs.iter().zip(&logs) {
        script.push_str(&format!(
            "'{}' '{}' 2> '{}'\n",
            exe.display(),
            ppm.display(),
            log.display()
        ));
    }
    let out = Command::new("xvfb-run")
        .args(["-a", "-s", "-screen 0 1280x1024x24", "sh", "-c", &script])
        .output()
        .expect("xvfb-run runs (apt-get install xvfb; cargo xtask test installs it)");
    let logs: Vec<String> = logs
        .iter()
        .map(|l| std::fs::read_to_string(l).unwrap_or_default())
        .collect();
    assert!(
        out.status.success(),
        "xvfb-run: {}\n{}\nprograms' stderr: {logs:?}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    logs
}

/// A binary PPM (P6, maxval 255) as RGBA rows top-down, alpha 255.
fn read_ppm(path: &Path) -> (u32, u32, Vec<[u8; 4]>) {
    let bytes = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut fields = Vec::new();
    let mut i = 0;
    while fields.len() < 4 {
        while bytes[i].is_ascii_whitespace() {
            i += 1;
        }
        let start = i;
        while !bytes[i].is_ascii_whitespace() {
            i += 1;
        }
        fields.push(String::from_utf8_lossy(&bytes[start..i]).into_owned());
    }
    assert_eq!((fields[0].as_str(), fields[3].as_str()), ("P6", "255"));
    let (w, h): (u32, u32) = (fields[1].parse().unwrap(), fields[2].parse().unwrap());
    let data = &bytes[i + 1..];
    assert_eq!(data.len(), (w * h * 3) as usize, "{}", path.display());
    let px = data.chunks(3).map(|p| [p[0], p[1], p[2], 255]).collect();
    (w, h, px)
}

/// RGB with alpha 255: the window's PPM has no alpha to compare.
fn opaque(px: Vec<[u8; 4]>) -> Vec<[u8; 4]> {
    px.into_iter().map(|[r, g, b, _]| [r, g, b, 255]).collect()
}

/// `draw` on illume's context, top-down.
fn on_context(w: u32, h: u32, draw: &dyn Fn(&mut Context)) -> Vec<[u8; 4]> {
    let mut gl = Context::new(w, h);
    draw(&mut gl);
    gl.finish();
    let mut px = Vec::new();
    gl.read_top_down(&mut px);
    opaque(px)
}

/// `draw` on Mesa through `MesaGl`, top-down.
fn on_mesa(w: u32, h: u32, draw: &dyn Fn(&mut illume_mesa::MesaGl)) -> Vec<[u8; 4]> {
    let mut gl = illume_mesa::MesaGl::new(w, h).expect("Mesa loads (cargo xtask test installs it)");
    draw(&mut gl);
    gl.finish();
    let px = gl.context().read_rgba8_top_down();
    opaque(px.chunks(4).map(|p| [p[0], p[1], p[2], p[3]]).collect())
}

/// One program drawn three ways: the C program's window, MesaGl, Context.
struct Case {
    name: String,
    width: u32,
    height: u32,
    mesa: Vec<[u8; 4]>,
    context: Vec<[u8; 4]>,
    ppm: PathBuf,
}

/// How the window's picture compares with MesaGl's and Context's.
struct Outcome {
    name: String,
    against_mesa: Comparison,
    against_context: Comparison,
    identical_to_mesa: bool,
}

/// Builds each case's C program (recorded by `record`), runs them all in one Xvfb
/// server, compares; the outcomes and each program's stderr.
fn run_cases(dir: &Path, cases: Vec<(Case, String)>) -> Vec<(Outcome, String)> {
    let runs: Vec<(PathBuf, PathBuf)> = cases
        .iter()
        .map(|(case, source)| (build(dir, &case.name, source), case.ppm.clone()))
        .collect();
    let logs = run_in_xvfb(&runs);
    let tol = Tolerance::default();
    cases
        .into_iter()
        .zip(logs)
        .map(|((case, _), log)| {
            let (w, h, window) = read_ppm(&case.ppm);
            assert_eq!((w, h), (case.width, case.height), "{}", case.name);
            let against_mesa = compare(&window, &case.mesa, w, tol.levels).expect("same size");
            let against_context =
                compare(&window, &case.context, w, tol.levels).expect("same size");
            let outcome = Outcome {
                name: case.name,
                identical_to_mesa: window == case.mesa,
                against_mesa,
                against_context,
            };
            (outcome, log)
        })
        .collect()
}

fn summary(o: &Outcome) -> String {
    let c = |c: &Comparison| {
        format!(
            "{:.4}% within 2, max {}, mean {:.5}",
            100.0 * c.share_within(),
            c.max,
            c.mean
        )
    };
    format!(
        "{}: window vs MesaGl {}{}; window vs Context {}",
        o.name,
        c(&o.against_mesa),
        if o.identical_to_mesa {
            " (identical)"
        } else {
            ""
        },
        c(&o.against_context)
    )
}

/// A case: the program `$draw` (a closure body over `gl`, any `Gl`) recorded as C and
/// drawn on Mesa and on illume.
macro_rules! case {
    ($dir:expr, $name:expr, ($w:expr, $h:expr), |$gl:ident| $draw:expr) => {{
        let (w, h): (u32, u32) = ($w, $h);
        let mut rec = Recorder::new(w, h);
        {
            let $gl = &mut rec;
            $draw;
        }
        let source = rec.finish();
        let mesa = on_mesa(w, h, &|$gl| $draw);
        let context = on_context(w, h, &|$gl| $draw);
        let name: String = $name.to_string();
        let ppm = $dir.join(format!("{name}.ppm"));
        (
            Case {
                name,
                width: w,
                height: h,
                mesa,
                context,
                ppm,
            },
            source,
        )
    }};
}

/// A program using most of the calls: lights placed before and after the camera, a
/// spotlight, the light model, colour material with per-vertex colours, every GLUT solid,
/// flat shading with a material change inside begin/end, lines, blending over client
/// arrays (one triangle past the arrays' end, dropped), the stencil, queries, and an
/// invalid call.
fn features<G: Gl>(gl: &mut G, w: i32, h: i32) {
    gl.viewport(0, 0, w, h);
    gl.clear_color(0.1, 0.15, 0.2, 1.0);
    gl.clear_stencil(0);
    gl.clear(COLOR_BUFFER_BIT | DEPTH_BUFFER_BIT | STENCIL_BUFFER_BIT);
    gl.enable(DEPTH_TEST);
    gl.matrix_mode(PROJECTION);
    gl.load_identity();
    gl.frustum(-0.6, 0.6, -0.45, 0.45, 1.0, 30.0);
    gl.matrix_mode(MODELVIEW);
    gl.load_identity();
    gl.enable(LIGHTING);
    gl.enable(LIGHT0);
    // Before the camera: fixed to the eye.
    gl.lightfv(LIGHT0, POSITION, &[1.0, 1.0, 1.0, 0.0]);
    gl.lightfv(LIGHT0, DIFFUSE, &[0.6, 0.6, 0.6, 1.0]);
    gl.glu_look_at(0.0, 2.5, 7.0, 0.0, 0.3, 0.0, 0.0, 1.0, 0.0);
    gl.enable(LIGHT1);
    gl.lightfv(LIGHT1, POSITION, &[0.3, 4.0, 1.0, 1.0]);
    gl.lightfv(LIGHT1, DIFFUSE, &[1.0, 0.8, 0.6, 1.0]);
    gl.lightfv(LIGHT1, SPECULAR, &[1.0, 1.0, 1.0, 1.0]);
    gl.lightfv(LIGHT1, SPOT_DIRECTION, &[0.0, -1.0, 0.0]);
    gl.lightf(LIGHT1, SPOT_CUTOFF, 40.0);
    gl.lightf(LIGHT1, SPOT_EXPONENT, 8.0);
    gl.lightf(LIGHT1, QUADRATIC_ATTENUATION, 0.05);
    gl.lightf(LIGHT1, SPOT_CUTOFF, 95.0); // INVALID_VALUE, no change
    let _ = gl.get_error();
    gl.light_modelfv(LIGHT_MODEL_AMBIENT, &[0.1, 0.1, 0.1, 1.0]);
    gl.light_modeli(LIGHT_MODEL_COLOR_CONTROL, SEPARATE_SPECULAR_COLOR as i32);
    gl.light_modeli(LIGHT_MODEL_TWO_SIDE, 1);
    gl.enable(NORMALIZE);

    // The floor: a quad strip, colours tracked by the material.
    gl.enable(COLOR_MATERIAL);
    gl.color_material(FRONT_AND_BACK, AMBIENT_AND_DIFFUSE);
    gl.materialfv(FRONT_AND_BACK, SPECULAR, &[0.5, 0.5, 0.5, 1.0]);
    gl.materialf(FRONT_AND_BACK, SHININESS, 30.0);
    gl.begin(QUAD_STRIP);
    gl.normal3f(0.0, 1.0, 0.0);
    for i in 0..=8 {
        let x = -3.0 + 0.75 * i as f32;
        gl.color3f(0.2 + 0.1 * (i % 3) as f32, 0.6, 0.3);
        gl.vertex3f(x, 0.0, -3.0);
        gl.vertex3f(x, 0.0, 3.0);
    }
    gl.end();
    gl.disable(COLOR_MATERIAL);

    gl.materialfv(FRONT, DIFFUSE, &[0.8, 0.2, 0.2, 1.0]);
    gl.materialfv(BACK, DIFFUSE, &[0.2, 0.2, 0.8, 1.0]);
    gl.push_matrix();
    gl.translatef(-1.9, 0.7, 0.0);
    gl.glut_solid_sphere(0.7, 24, 16);
    gl.pop_matrix();
    gl.push_matrix();
    gl.translatef(0.0, 0.7, -0.8);
    gl.rotated(60.0, 1.0, 0.0, 0.0);
    gl.glut_solid_torus(0.2, 0.5, 12, 24);
    gl.pop_matrix();
    gl.push_matrix();
    gl.translatef(1.9, 0.5, 0.3);
    gl.rotatef(30.0, 0.0, 1.0, 0.0);
    gl.glut_solid_cube(0.9);
    gl.pop_matrix();
    gl.push_matrix();
    gl.translatef(0.0, 0.0, 1.6);
    gl.rotatef(-90.0, 1.0, 0.0, 0.0);
    gl.glut_solid_cone(0.5, 1.2, 16, 4);
    gl.pop_matrix();
    gl.push_matrix();
    gl.translated(1.0, 1.8, 1.0);
    gl.scalef(0.5, 0.5, 0.5);
    gl.glut_solid_teapot(0.6);
    gl.pop_matrix();

    // Flat shading, a material change inside begin/end.
    gl.shade_model(FLAT);
    gl.begin(TRIANGLE_FAN);
    gl.normal3fv(&[0.0, 0.0, 1.0]);
    gl.vertex3f(-2.5, 2.0, -1.0);
    gl.vertex3f(-1.5, 2.0, -1.0);
    gl.vertex3f(-1.5, 2.8, -1.0);
    gl.materialfv(FRONT_AND_BACK, AMBIENT_AND_DIFFUSE, &[0.9, 0.9, 0.1, 1.0]);
    gl.vertex3fv(&[-2.5, 2.9, -1.0]);
    gl.end();
    gl.shade_model(SMOOTH);

    // Unlit lines.
    gl.disable(LIGHTING);
    gl.color4ub(255, 255, 0, 255);
    gl.begin(LINE_LOOP);
    gl.vertex2f(-1.0, 2.2);
    gl.vertex3f(1.0, 2.2, 0.0);
    gl.vertex4f(1.0, 3.0, 0.0, 1.0);
    gl.end();

    // Blended client arrays: the second triangle reaches past the arrays, and is dropped.
    gl.enable(BLEND);
    gl.blend_func(SRC_ALPHA, ONE_MINUS_SRC_ALPHA);
    gl.depth_mask(false);
    let verts = [-2.0, 0.2, 2.0, 2.0, 0.2, 2.0, 0.0, 1.8, 2.0, 0.0, 0.2, 3.0];
    let colors = [
        1.0, 0.0, 0.0, 0.5, 0.0, 1.0, 0.0, 0.5, 0.0, 0.0, 1.0, 0.5, 1.0, 1.0, 1.0, 0.5,
    ];
    gl.enable_client_state(VERTEX_ARRAY);
    gl.enable_client_state(COLOR_ARRAY);
    gl.vertex_pointer(3, FLOAT, 0, &verts);
    gl.color_pointer(4, FLOAT, 0, &colors);
    gl.draw_arrays(TRIANGLES, 0, 6);
    gl.disable_client_state(COLOR_ARRAY);
    gl.disable_client_state(VERTEX_ARRAY);
    gl.depth_mask(true);
    gl.disable(BLEND);

    // The stencil: a rectangle marked, then a colour only inside it.
    gl.enable(STENCIL_TEST);
    gl.stencil_func(ALWAYS, 1, 0xFF);
    gl.stencil_op(KEEP, KEEP, REPLACE);
    gl.color_mask(false, false, false, false);
    gl.matrix_mode(PROJECTION);
    gl.push_matrix();
    gl.load_identity();
    gl.glu_ortho_2d(0.0, 1.0, 0.0, 1.0);
    gl.matrix_mode(MODELVIEW);
    gl.push_matrix();
    gl.load_identity();
    gl.disable(DEPTH_TEST);
    gl.begin(QUADS);
    gl.vertex2f(0.05, 0.05);
    gl.vertex2f(0.3, 0.05);
    gl.vertex2f(0.3, 0.2);
    gl.vertex2f(0.05, 0.2);
    gl.end();
    gl.color_mask(true, true, true, true);
    gl.stencil_func(EQUAL, 1, 0xFF);
    gl.stencil_op(KEEP, KEEP, ZERO);
    gl.color4f(1.0, 0.5, 0.0, 1.0);
    gl.begin(TRIANGLES);
    gl.vertex2f(0.0, 0.0);
    gl.vertex2f(0.4, 0.0);
    gl.vertex2f(0.0, 0.4);
    gl.end();
    gl.disable(STENCIL_TEST);
    gl.enable(DEPTH_TEST);
    gl.pop_matrix();
    gl.matrix_mode(PROJECTION);
    gl.pop_matrix();
    gl.matrix_mode(MODELVIEW);

    // Queries.
    let mut m = [0.0f32; 16];
    gl.get_floatv(MODELVIEW_MATRIX, &mut m);
    let mut v = [0i32; 4];
    gl.get_integerv(VIEWPORT, &mut v);
    let mut b = [false; 1];
    gl.get_booleanv(DEPTH_TEST, &mut b);
    let _ = gl.is_enabled(LIGHTING);
    let mut p = [0.0f32; 4];
    gl.get_lightfv(LIGHT1, POSITION, &mut p);
    gl.get_materialfv(FRONT, DIFFUSE, &mut p);
    let mut px = [0u8; 4 * 4 * 4];
    gl.read_pixels(0, 0, 4, 4, RGBA, UNSIGNED_BYTE, &mut px);
    gl.pop_matrix(); // STACK_UNDERFLOW
    let _ = gl.get_error();
    gl.finish();
}

fn assert_passes(outcomes: &[(Outcome, String)]) {
    let tol = Tolerance::default();
    for (o, _) in outcomes {
        eprintln!("{}", summary(o));
    }
    for (o, log) in outcomes {
        assert!(
            o.against_mesa.passes(&tol) && o.against_context.passes(&tol),
            "{} (stderr: {log})",
            summary(o)
        );
    }
}

/// The seed program and a program using most calls, as C on a GLX window: Mesa's
/// pictures (and illume's) within the conformance tolerance; the C program's stderr
/// shows the errors and query answers of the same program.
#[test]
fn recorded_programs_draw_on_real_gl_as_on_mesa_gl() {
    let dir = scratch("programs");
    let cases = vec![
        case!(dir, "seed", (300, 200), |gl| super::seed::seed(
            gl, 300, 200
        )),
        case!(dir, "features", (320, 240), |gl| features(gl, 320, 240)),
    ];
    let outcomes = run_cases(&dir, cases);
    assert_passes(&outcomes);
    let log = &outcomes[1].1;
    assert!(
        log.contains("glGetError #1: glGetError() = GL_INVALID_VALUE"),
        "the spot cutoff 95: {log}"
    );
    assert!(
        log.contains("glGetError #2: glGetError() = GL_STACK_UNDERFLOW"),
        "the extra pop: {log}"
    );
    assert!(
        log.contains("glGetIntegerv(GL_VIEWPORT) = 0 0 320 240"),
        "{log}"
    );
    assert!(log.contains("glIsEnabled(GL_LIGHTING) = 0"), "{log}");
    assert!(log.contains("glGetBooleanv(GL_DEPTH_TEST) = 1"), "{log}");
}
