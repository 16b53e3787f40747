//! The recorder's C programs compiled with gcc, run on Mesa in a real GLX window under
//! Xvfb, and compared with the same programs drawn by `illume_mesa::MesaGl` and by
//! illume's `Context`.
//!
//! Needs gcc, freeglut's and GLU's headers (`libglut-dev`, `libglu1-mesa-dev`), `xvfb`
//! and Mesa: `cargo xtask test` installs them (see `test.rs`).

use std::path::{Path, PathBuf};
use std::process::Command;

use illume::gl::*;
use illume::shade::ShadeModel;
use illume_testkit::compare::{Comparison, Tolerance, compare};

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

/// Runs every `(program, ppm)` in one Xvfb server of its own
/// ([`illume_testkit::xvfb::Display`]: a 1280x1024x24 screen on a free display, never
/// reset between programs); returns each program's stderr.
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
    let display = illume_testkit::xvfb::Display::start();
    let out = Command::new("sh")
        .args(["-c", &script])
        .env("DISPLAY", display.name())
        .output();
    drop(display);
    let out = out.expect("sh runs");
    let logs: Vec<String> = logs
        .iter()
        .map(|l| std::fs::read_to_string(l).unwrap_or_default())
        .collect();
    assert!(
        out.status.success(),
        "the programs under Xvfb: {}\n{}\nprograms' stderr: {logs:?}",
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
    // freeglut 3's other solids (GL/freeglut_ext.h's cylinder and sponge among them).
    gl.push_matrix();
    gl.translatef(-2.6, 1.5, 0.8);
    gl.rotatef(25.0, 1.0, 1.0, 0.0);
    gl.scalef(0.3, 0.3, 0.3);
    gl.glut_solid_dodecahedron();
    gl.pop_matrix();
    gl.push_matrix();
    gl.translatef(2.6, 1.6, 0.8);
    gl.rotatef(40.0, 0.0, 1.0, 1.0);
    gl.glut_solid_sierpinski_sponge(2, [0.0, 0.0, 0.0], 0.6);
    gl.pop_matrix();
    gl.push_matrix();
    gl.translatef(-0.9, 0.1, 2.3);
    gl.rotatef(-70.0, 1.0, 0.0, 0.0);
    gl.glut_solid_cylinder(0.3, 0.6, 10, 2);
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

/// Every catalogue scene (`examples/**/*.toml`) as `cargo xtask code` writes it, on a
/// GLX window: within the conformance tolerance of MesaGl's and Context's pictures of
/// the same `draw_scene` program. Phong objects are drawn Gouraud in all three (the C
/// program has no per-pixel lighting; the recorder writes `GL_SMOOTH` for
/// `ILLUME_PHONG`, checked below).
#[test]
fn catalogue_scenes_as_c_draw_as_on_mesa_gl() {
    let dir = scratch("catalogue");
    let entries = illume::scene::catalogue(&crate::workspace_root().join("examples"))
        .expect("examples/ is readable");
    assert!(entries.len() >= 60, "{} scenes", entries.len());
    let mut cases = Vec::new();
    let mut phong = 0;
    for entry in &entries {
        let mut scene = illume::scene::load(&entry.path).expect("a catalogue scene loads");
        let source = super::program(&scene);
        if scene.objects.iter().any(|o| o.shading == ShadeModel::Phong) {
            phong += 1;
            for o in &mut scene.objects {
                if o.shading == ShadeModel::Phong {
                    o.shading = ShadeModel::Smooth;
                }
            }
            let smooth = super::program(&scene);
            assert!(source.contains("ILLUME_PHONG"), "{}", entry.name);
            let strip = |s: &str| s.replace(PHONG_COMMENT, "");
            assert_eq!(
                strip(&source),
                strip(&smooth),
                "{}: ILLUME_PHONG is GL_SMOOTH in C",
                entry.name
            );
        }
        let (w, h) = (scene.output.width, scene.output.height);
        cases.push(case!(dir, entry.name.clone(), (w, h), |gl| {
            illume::render::draw_scene(gl, &scene)
        }));
    }
    assert!(phong > 0);
    let outcomes = run_cases(&dir, cases);
    assert_passes(&outcomes);
    let identical = outcomes.iter().filter(|(o, _)| o.identical_to_mesa).count();
    eprintln!(
        "{} scenes ({phong} with phong objects, drawn Gouraud): {identical} identical to MesaGl's",
        outcomes.len()
    );
}

/// The comment the recorder puts after `glShadeModel(GL_SMOOTH)` for `ILLUME_PHONG`.
const PHONG_COMMENT: &str =
    " /* illume: ILLUME_PHONG (per-pixel lighting) has no GL 1.x equivalent: Gouraud instead */";

/// Floats printed by the recorder read back in C (gcc, `strtof`'s rules at compile time)
/// to the same bits: edge cases and 20,000 random bit patterns, as `GLfloat` and `GLdouble`.
#[test]
fn every_float_literal_reads_back_to_its_bits_in_c() {
    let mut floats: Vec<f32> = vec![
        0.0,
        -0.0,
        0.1,
        1.0 / 3.0,
        f32::MIN_POSITIVE,
        f32::from_bits(1),
        f32::from_bits(0x007F_FFFF),
        f32::MAX,
        f32::MIN,
        f32::EPSILON,
        16_777_217.0,
        1e-7,
        1e20,
        -123_456.79,
    ];
    let mut doubles: Vec<f64> = vec![
        0.0,
        -0.0,
        0.1,
        1.0 / 3.0,
        f64::MIN_POSITIVE,
        f64::from_bits(1),
        f64::MAX,
        f64::MIN,
        f64::EPSILON,
        1e300,
        -2.5e-310,
    ];
    // A fixed stream of bit patterns (finite ones; NaN and infinities below).
    let mut rng = illume_testkit::Rng::new(0x9E37_79B9_7F4A_7C15);
    let mut next = || rng.next_u64();
    while floats.len() < 10_000 {
        let f = f32::from_bits(next() as u32);
        if f.is_finite() {
            floats.push(f);
        }
    }
    while doubles.len() < 10_000 {
        let d = f64::from_bits(next());
        if d.is_finite() {
            doubles.push(d);
        }
    }
    let mut c = String::from(
        "#include <math.h>\n#include <stdio.h>\n#include <stdint.h>\n#include <string.h>\n",
    );
    c.push_str("static const float fs[] = {\n");
    for &f in &floats {
        c.push_str(&format!("    {},\n", Recorder::float_literal(f)));
    }
    c.push_str("};\nstatic const uint32_t fbits[] = {\n");
    for &f in &floats {
        c.push_str(&format!("    0x{:08X}u,\n", f.to_bits()));
    }
    c.push_str("};\nstatic const double ds[] = {\n");
    for &d in &doubles {
        c.push_str(&format!("    {},\n", Recorder::double_literal(d)));
    }
    c.push_str("};\nstatic const uint64_t dbits[] = {\n");
    for &d in &doubles {
        c.push_str(&format!("    0x{:016X}ull,\n", d.to_bits()));
    }
    c.push_str(&format!(
        r#"}};
int main(void)
{{
    int bad = 0;
    for (int i = 0; i < {nf}; i++) {{
        uint32_t b;
        memcpy(&b, &fs[i], 4);
        if (b != fbits[i]) {{ printf("float %d: %08X != %08X\n", i, b, fbits[i]); bad++; }}
    }}
    for (int i = 0; i < {nd}; i++) {{
        uint64_t b;
        memcpy(&b, &ds[i], 8);
        if (b != dbits[i]) {{ printf("double %d: %016llX\n", i, (unsigned long long)b); bad++; }}
    }}
    float specials[] = {{ {nan}, {mnan}, {inf}, {minf} }};
    if (!isnan(specials[0]) || signbit(specials[0]) || !isnan(specials[1]) || !signbit(specials[1])
        || specials[2] != INFINITY || specials[3] != -INFINITY) {{ printf("specials\n"); bad++; }}
    double dspecials[] = {{ {dnan}, {dinf} }};
    if (!isnan(dspecials[0]) || dspecials[1] != INFINITY) {{ printf("double specials\n"); bad++; }}
    printf("%d bad\n", bad);
    return bad != 0;
}}
"#,
        nf = floats.len(),
        nd = doubles.len(),
        nan = Recorder::float_literal(f32::NAN),
        mnan = Recorder::float_literal(-f32::NAN),
        inf = Recorder::float_literal(f32::INFINITY),
        minf = Recorder::float_literal(f32::NEG_INFINITY),
        dnan = Recorder::double_literal(f64::NAN),
        dinf = Recorder::double_literal(f64::INFINITY),
    ));
    let dir = scratch("floats");
    let exe = build(&dir, "floats", &c);
    let out = Command::new(&exe).output().expect("runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{stdout}");
    assert_eq!(stdout.trim(), "0 bad");
}

/// Every call of the recorder, with every enum name it can print, compiles warning-free
/// (the names exist in GL/gl.h) and runs.
#[test]
fn every_name_the_recorder_prints_compiles() {
    let mut gl = Recorder::new(16, 16);
    // Enable/disable every value of the table that GL/gl.h names: the C compiler checks
    // that each name exists; GL itself answers the non-capabilities with errors.
    for v in (0u32..0x9000).chain([ILLUME_PHONG]) {
        gl.is_enabled(v);
    }
    gl.shade_model(ILLUME_PHONG);
    gl.light_modeli(ILLUME_SPECULAR_MODEL, ILLUME_REFLECTION as i32);
    gl.light_modeli(ILLUME_SPECULAR_MODEL, ILLUME_HALF_VECTOR as i32);
    gl.clear(COLOR_BUFFER_BIT | DEPTH_BUFFER_BIT | STENCIL_BUFFER_BIT | ACCUM_BUFFER_BIT);
    for f in [ZERO, ONE, SRC_ALPHA_SATURATE, DST_COLOR] {
        gl.blend_func(f, f);
    }
    gl.stencil_op(ZERO, INCR_WRAP, DECR_WRAP);
    for mode in POINTS..=POLYGON {
        gl.begin(mode);
        gl.end();
    }
    gl.light_modeliv(LIGHT_MODEL_COLOR_CONTROL, &[SINGLE_COLOR as i32]);
    gl.lightiv(LIGHT0, DIFFUSE, &[i32::MIN, 0, i32::MAX, 7]);
    gl.materialiv(FRONT, AMBIENT, &[1, 2, 3, 4]);
    gl.stencil_func(NOTEQUAL, -5, u32::MAX);
    gl.load_matrixd(&[1.0; 16]);
    gl.load_identity();
    gl.clear_depth(f64::NAN);
    let source = gl.finish();
    assert!(source.contains("GL_SRC_ALPHA_SATURATE") && source.contains("GL_DECR_WRAP"));
    let dir = scratch("names");
    let exe = build(&dir, "names", &source);
    let logs = run_in_xvfb(&[(exe, dir.join("names.ppm"))]);
    assert!(
        logs[0].contains("glIsEnabled(GL_LIGHTING) = 0"),
        "{}",
        logs[0]
    );
    let (w, h, _) = read_ppm(&dir.join("names.ppm"));
    assert_eq!((w, h), (16, 16));
}
