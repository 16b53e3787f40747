//! The C programs of `tests/c/`, compiled once with gcc against the system's headers and
//! libraries (`-lglut -lGLU -lGL`, Mesa and freeglut), then run unchanged on Mesa (a
//! GLX window under Xvfb) and on illume's libraries (`LD_LIBRARY_PATH`, no `DISPLAY`),
//! and their pictures compared; the same binaries in an X11 window on illume under
//! Xvfb; bad calls; and the exported names against the system's headers.
//!
//! Needs gcc, freeglut's and GLU's headers, Mesa, `xvfb`, `xdotool` and `xwd`
//! (`x11-apps`): `cargo xtask test` installs them (xtask/src/test.rs). The library
//! tested is the cdylib cargo built for this test (target/debug/deps/libillume_capi.so), laid
//! out as `cargo xtask capi` lays it out.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::OnceLock;

/// The programs compared with Mesa (`tests/c/NAME.c`).
const PROGRAMS: [&str; 14] = [
    "teapot",
    "spotlight",
    "attenuation",
    "colormaterial",
    "normals",
    "shadow",
    "idle",
    "light1",
    "quadrics",
    "wire",
    "arrays",
    "styles",
    "polyhedra",
    "colorarray",
];

/// The names beside libGL.so.1 (as `cargo xtask capi` writes them).
const LINKS: [&str; 3] = ["libGLU.so.1", "libglut.so.3.12", "libglut.so.3"];

fn manifest_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// This test's scratch directory: the target directory's `capi-tests/`.
fn scratch() -> PathBuf {
    target_dir().join("capi-tests")
}

/// The profile directory this test runs from (`target/debug`).
fn target_dir() -> PathBuf {
    let exe = std::env::current_exe().expect("the test's path");
    // target/debug/deps/c_programs-HASH
    exe.parent()
        .and_then(Path::parent)
        .expect("the test runs from target/PROFILE/deps")
        .to_path_buf()
}

/// The library cargo built for this test, laid out as the loader wants it, once.
fn libs() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        // cargo builds the library for this test into deps/ (the copy in the profile
        // directory is only refreshed by `cargo build`).
        let built = target_dir().join("deps/libillume_capi.so");
        assert!(built.exists(), "{} is built by cargo test", built.display());
        let dir = scratch().join("lib");
        std::fs::create_dir_all(&dir).unwrap();
        let gl = dir.join("libGL.so.1");
        let partial = dir.join(format!(".libGL.so.1.{}", std::process::id()));
        std::fs::copy(&built, &partial).unwrap();
        std::fs::rename(&partial, &gl).unwrap();
        for name in LINKS {
            let link = dir.join(name);
            let _ = std::fs::remove_file(&link);
            std::os::unix::fs::symlink("libGL.so.1", &link).unwrap();
        }
        dir
    })
}

/// Compiles `tests/c/NAME.c` (once per test run) into the scratch directory.
fn binary(name: &str) -> PathBuf {
    binary_in(&manifest_dir().join("tests/c"), name)
}

/// Compiles `SOURCES/NAME.c` (once per test run) into the scratch directory, in a
/// folder named after the last two components of `SOURCES` (`tests-c`, `benches-c`), so
/// that two programs of one name do not meet.
fn binary_in(sources: &Path, name: &str) -> PathBuf {
    static BUILT: OnceLock<std::sync::Mutex<Vec<PathBuf>>> = OnceLock::new();
    let folder = |p: &Path| p.file_name().unwrap().to_string_lossy().into_owned();
    let full = sources.canonicalize().unwrap();
    let dir = scratch().join("bin").join(format!(
        "{}-{}",
        folder(full.parent().unwrap()),
        folder(&full)
    ));
    std::fs::create_dir_all(&dir).unwrap();
    let exe = dir.join(name);
    let built = BUILT.get_or_init(Default::default);
    let mut built = built.lock().unwrap();
    if !built.contains(&exe) {
        let source = sources.join(format!("{name}.c"));
        let out = Command::new("gcc")
            .args(["-std=c99", "-Wall", "-Wextra", "-Werror", "-o"])
            .arg(&exe)
            .arg(&source)
            .args(["-lglut", "-lGLU", "-lGL", "-lm"])
            .output()
            .expect("gcc runs (cargo xtask test installs what this test needs)");
        assert!(
            out.status.success(),
            "gcc {}: {}",
            source.display(),
            String::from_utf8_lossy(&out.stderr)
        );
        built.push(exe.clone());
    }
    exe
}

/// `exe args` on illume's libraries without a display.
fn on_illume(exe: &Path, args: &[&str], env: &[(&str, &str)]) -> Output {
    let mut cmd = Command::new(exe);
    cmd.args(args)
        .env("LD_LIBRARY_PATH", libs())
        .env_remove("DISPLAY")
        .env_remove("ILLUME_FRAMES")
        .env_remove("ILLUME_OUT");
    for (k, v) in env {
        cmd.env(k, v);
    }
    cmd.output().expect("the program runs")
}

/// Runs `script` (sh) in an Xvfb server of its own ([`illume_testkit::xvfb::Display`]:
/// a 1280x1024x24 screen on a free display, never reset between programs).
fn in_xvfb(script: &str) -> Output {
    let display = illume_testkit::xvfb::Display::start();
    Command::new("sh")
        .args(["-c", script])
        .env_remove("LD_LIBRARY_PATH")
        .env("DISPLAY", display.name())
        .output()
        .expect("sh runs")
}

/// A binary PPM (P6, maxval 255): width, height, RGB bytes top-down.
fn read_ppm(path: &Path) -> (u32, u32, Vec<u8>) {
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
    let (w, h) = (fields[1].parse().unwrap(), fields[2].parse().unwrap());
    let data = bytes[i + 1..].to_vec();
    assert_eq!(data.len(), (w * h * 3) as usize, "{}", path.display());
    (w, h, data)
}

/// A PNG's pixels as RGB bytes top-down.
fn read_png_rgb(path: &Path) -> (u32, u32, Vec<u8>) {
    let file = std::fs::File::open(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut reader = png::Decoder::new(std::io::BufReader::new(file))
        .read_info()
        .unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!(info.color_type, png::ColorType::Rgb, "{}", path.display());
    buf.truncate(info.buffer_size());
    (info.width, info.height, buf)
}

/// How two RGB pictures of the same size compare.
struct Comparison {
    pixels: usize,
    within_2: usize,
    identical: usize,
    max: u8,
}

fn compare(a: &[u8], b: &[u8]) -> Comparison {
    assert_eq!(a.len(), b.len());
    let mut c = Comparison {
        pixels: a.len() / 3,
        within_2: 0,
        identical: 0,
        max: 0,
    };
    for (p, q) in a.chunks(3).zip(b.chunks(3)) {
        let d = p.iter().zip(q).map(|(x, y)| x.abs_diff(*y)).max().unwrap();
        c.max = c.max.max(d);
        c.within_2 += usize::from(d <= 2);
        c.identical += usize::from(d == 0);
    }
    c
}

/// Every program on Mesa under Xvfb and on illume off-screen: at least 99.5% of the
/// pixels within 2 levels. Prints the table for the README.
#[test]
fn programs_draw_mesas_pictures_on_illume() {
    let dir = scratch().join("pictures");
    std::fs::create_dir_all(&dir).unwrap();
    let exes: Vec<PathBuf> = PROGRAMS.iter().map(|p| binary(p)).collect();
    let mut script = String::from("set -e\n");
    for (name, exe) in PROGRAMS.iter().zip(&exes) {
        script.push_str(&format!(
            "'{}' '{}'\n",
            exe.display(),
            dir.join(format!("{name}-mesa.ppm")).display()
        ));
    }
    let out = in_xvfb(&script);
    assert!(
        out.status.success(),
        "on Mesa: {}\n{}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    let mut table = String::from(
        "| program | pixels | within 2 levels | byte-identical | max difference |\n|---|---:|---:|---:|---:|\n",
    );
    let mut failures = Vec::new();
    for (name, exe) in PROGRAMS.iter().zip(&exes) {
        let ppm = dir.join(format!("{name}-illume.ppm"));
        let run = on_illume(exe, &[ppm.to_str().unwrap()], &[]);
        assert!(
            run.status.success(),
            "{name} on illume: {}\n{}",
            run.status,
            String::from_utf8_lossy(&run.stderr)
        );
        assert!(
            run.stderr.is_empty(),
            "{name} on illume said: {}",
            String::from_utf8_lossy(&run.stderr)
        );
        let (w, h, mesa) = read_ppm(&dir.join(format!("{name}-mesa.ppm")));
        let (w2, h2, illume) = read_ppm(&ppm);
        assert_eq!((w, h), (w2, h2), "{name}");
        let c = compare(&mesa, &illume);
        let pct = |n: usize| 100.0 * n as f64 / c.pixels as f64;
        table.push_str(&format!(
            "| {name} | {w}x{h} | {:.3}% | {:.3}% | {} |\n",
            pct(c.within_2),
            pct(c.identical),
            c.max
        ));
        if (c.within_2 as f64) < 0.995 * c.pixels as f64 {
            failures.push(name);
        }
    }
    std::fs::write(dir.join("table.md"), &table).unwrap();
    eprintln!("{table}");
    assert!(
        failures.is_empty(),
        "below 99.5% within 2: {failures:?}\n{table}"
    );
}

/// `ILLUME_FRAMES=N` stops the idle turntable after N frames and `ILLUME_OUT` writes
/// each one; the 12th is the frame the program's own snapshot reads back.
#[test]
fn frames_and_out_turn_a_program_into_pictures() {
    let exe = binary("idle");
    let dir = scratch().join("frames");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let pattern = dir.join("idle%04d.png");
    let run = on_illume(
        &exe,
        &[],
        &[
            ("ILLUME_FRAMES", "12"),
            ("ILLUME_OUT", pattern.to_str().unwrap()),
        ],
    );
    assert!(run.status.success(), "{run:?}");
    let mut files: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    files.sort();
    let expected: Vec<String> = (0..12).map(|i| format!("idle{i:04}.png")).collect();
    assert_eq!(files, expected);
    let snap = dir.join("snapshot.ppm");
    let run = on_illume(&exe, &[snap.to_str().unwrap()], &[]);
    assert!(run.status.success(), "{run:?}");
    let (w, h, snapshot) = read_ppm(&snap);
    let (w2, h2, twelfth) = read_png_rgb(&dir.join("idle0011.png"));
    assert_eq!((w, h), (w2, h2));
    assert!(snapshot == twelfth, "frame 12 differs from the snapshot");
    let (_, _, first) = read_png_rgb(&dir.join("idle0000.png"));
    assert!(first != twelfth, "the teapot turns between frames");
    // Single-buffered: glFlush shows the frame.
    let single = dir.join("teapot.png");
    let run = on_illume(
        &binary("teapot"),
        &[],
        &[
            ("ILLUME_FRAMES", "1"),
            ("ILLUME_OUT", single.to_str().unwrap()),
        ],
    );
    assert!(run.status.success(), "{run:?}");
    assert!(single.exists());
}

/// GL, GLU and GLUT calls reach one library and one context: the loader maps
/// libGL.so.1 once for the three names.
#[test]
fn three_names_one_library() {
    let exe = binary("onelib");
    let run = on_illume(&exe, &[], &[]);
    let stdout = String::from_utf8_lossy(&run.stdout);
    assert!(run.status.success(), "{run:?}");
    let objects: Vec<&str> = stdout
        .lines()
        .filter_map(|l| l.strip_prefix("object "))
        .filter(|o| o.contains(libs().to_str().unwrap()))
        .collect();
    assert_eq!(objects.len(), 1, "{stdout}");
    assert!(
        stdout.contains("clear colour 0.25 0.50 0.75 1.00"),
        "{stdout}"
    );
    assert!(stdout.contains("window 1 size 64 48"), "{stdout}");
}

/// Bad calls through the C ABI give GL's errors and no crash; an only-named call
/// prints its name once and records GL_INVALID_OPERATION.
#[test]
fn bad_calls_give_gls_errors() {
    let exe = binary("errors");
    let run = on_illume(&exe, &[], &[]);
    let stdout = String::from_utf8_lossy(&run.stdout);
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert!(run.status.success(), "{run:?}");
    let expected = "\
glEnd without glBegin: 0x0502
glLightfv(NULL): 0x0501
glLightfv(bad pname, NULL): 0x0500
glEnable(0x1234): 0x0500
glLightf(SPOT_CUTOFF, 95): 0x0501
glMaterialfv(SHININESS, NULL): 0x0501
glGetFloatv(NULL): 0x0501
glGetFloatv(bad pname): 0x0500
glBegin inside glBegin: 0x0502
glVertex3fv(NULL): 0x0501
glLoadMatrixf(NULL): 0x0501
glVertexPointer(size 5): 0x0501
glVertexPointer(GL_BYTE): 0x0500
glDrawElements(NULL): 0x0501
glDrawElements(GL_FLOAT indices): 0x0500
glArrayElement in glBegin: 0x0000
glDrawElements(bad mode, NULL): 0x0500
glPopMatrix at depth 1: 0x0504
glReadPixels(NULL): 0x0501
glGetString(0x1234): null 0x0500
glAccum: 0x0502
glAccum again: 0x0502
gluSphere(NULL): 0x0000
glutSolidSphere(-1 slices): 0x0000
no error left: 0x0000
";
    assert_eq!(stdout, expected);
    assert_eq!(
        stderr.matches("glAccum").count(),
        1,
        "one line for glAccum: {stderr}"
    );
    assert!(
        stderr.contains("illume: glAccum is not implemented"),
        "{stderr}"
    );
}

/// Every GLUT shape leaves the client arrays, the error and the current normal and colour
/// as freeglut on Mesa leaves them (`tests/c/glutstate.c`, the same binary on both):
/// freeglut enables, draws and disables `GL_VERTEX_ARRAY` and `GL_NORMAL_ARRAY`, and
/// leaves `GL_COLOR_ARRAY` alone.
#[test]
fn glut_shapes_leave_freeglut_s_state() {
    let exe = binary("glutstate");
    let on_mesa = in_xvfb(&format!("'{}'", exe.display()));
    assert!(on_mesa.status.success(), "on Mesa: {on_mesa:?}");
    let run = on_illume(&exe, &[], &[]);
    assert!(run.status.success(), "on illume: {run:?}");
    let (mesa, ours) = (
        String::from_utf8_lossy(&on_mesa.stdout),
        String::from_utf8_lossy(&run.stdout),
    );
    assert_eq!(mesa.lines().count(), 51, "{mesa}");
    assert!(
        mesa.contains("glutSolidSphere(0.5, 8, 4): arrays 0 0 0, error 0x0000"),
        "{mesa}"
    );
    assert!(
        mesa.contains("glutSolidSphere(0.5, 8, 4) (colour array): arrays 0 0 1, error 0x0000"),
        "{mesa}"
    );
    for (m, o) in mesa.lines().zip(ours.lines()) {
        assert_eq!(o, m, "illume, then freeglut on Mesa");
    }
    assert_eq!(ours.lines().count(), mesa.lines().count(), "{ours}");
}

/// Every function of the system's GL 1.0-1.5, GLU and freeglut headers is exported, so
/// that any program built against them loads.
#[test]
fn every_header_function_is_exported() {
    let _ = libs();
    let out = Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(libs().join("libGL.so.1"))
        .output()
        .expect("nm runs (binutils comes with gcc)");
    assert!(out.status.success());
    let exported: std::collections::HashSet<String> = String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|l| l.split_whitespace().nth(2).map(str::to_string))
        .collect();
    let mut missing = Vec::new();
    let mut seen = 0;
    for (header, entry, range) in [
        ("/usr/include/GL/gl.h", "GLAPIENTRY", None),
        (
            "/usr/include/GL/glext.h",
            "APIENTRY",
            Some(("#ifndef GL_VERSION_1_4", "#endif /* GL_VERSION_1_5 */")),
        ),
        ("/usr/include/GL/glu.h", "GLAPIENTRY", None),
        ("/usr/include/GL/freeglut_std.h", "FGAPIENTRY", None),
        ("/usr/include/GL/freeglut_ext.h", "FGAPIENTRY", None),
    ] {
        let text = std::fs::read_to_string(header).unwrap_or_else(|e| panic!("{header}: {e}"));
        let text = match range {
            Some((from, to)) => {
                let a = text.find(from).expect("GL_VERSION_1_4 in glext.h");
                let b = a + text[a..].find(to).expect("GL_VERSION_1_5's end");
                text[a..b].to_string()
            }
            None => text,
        };
        for name in declared(&text, entry) {
            seen += 1;
            if !exported.contains(&name) {
                missing.push(name);
            }
        }
    }
    assert!(seen > 600, "read {seen} declarations");
    assert!(missing.is_empty(), "not exported: {missing:?}");
    for font in [
        "glutBitmapHelvetica18",
        "glutStrokeRoman",
        "glutBitmap9By15",
    ] {
        assert!(exported.contains(font), "{font}");
    }
}

/// The function names declared as `ENTRY name (` in a header.
fn declared(text: &str, entry: &str) -> Vec<String> {
    let mut names = Vec::new();
    let marker = format!("{entry} ");
    let mut rest = text;
    while let Some(i) = rest.find(&marker) {
        rest = &rest[i + marker.len()..];
        let trimmed = rest.trim_start();
        let name: String = trimmed
            .chars()
            .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
            .collect();
        let after = trimmed[name.len()..].trim_start();
        if name.starts_with("gl") && after.starts_with('(') {
            names.push(name);
        }
    }
    names
}

/// An XWD dump (`xwd -id`) of a 24-bit TrueColor window: width, height, RGB top-down.
fn read_xwd(path: &Path) -> (u32, u32, Vec<u8>) {
    let b = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let field = |i: usize| u32::from_be_bytes(b[4 * i..4 * i + 4].try_into().unwrap());
    let (header, width, height) = (field(0) as usize, field(4), field(5));
    let byte_order = field(7);
    let bits_per_pixel = field(11);
    let bytes_per_line = field(12) as usize;
    let masks = [field(14), field(15), field(16)];
    let ncolors = field(19) as usize;
    assert_eq!(bits_per_pixel, 32, "{}", path.display());
    let data = &b[header + 12 * ncolors..];
    let mut rgb = Vec::with_capacity((width * height * 3) as usize);
    for y in 0..height as usize {
        for x in 0..width as usize {
            let p: [u8; 4] = data[y * bytes_per_line + 4 * x..][..4].try_into().unwrap();
            let v = if byte_order == 0 {
                u32::from_le_bytes(p)
            } else {
                u32::from_be_bytes(p)
            };
            for m in masks {
                rgb.push(((v & m) >> m.trailing_zeros()) as u8);
            }
        }
    }
    (width, height, rgb)
}

/// The teapot program with `DISPLAY` under Xvfb: an X11 window opens and shows the
/// off-screen frame, a key, a special key (down and up) and a mouse button (down and
/// up) reach the callbacks, 'q' leaves the main loop and the program exits with status 0.
#[test]
fn a_window_under_xvfb() {
    let exe = binary("teapot");
    let dir = scratch().join("window");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let offscreen = dir.join("offscreen.ppm");
    let run = on_illume(&exe, &[offscreen.to_str().unwrap()], &[]);
    assert!(run.status.success(), "{run:?}");
    let shot = dir.join("window.xwd");
    let log = dir.join("program.out");
    let script = format!(
        "set -e
LD_LIBRARY_PATH='{libs}' '{exe}' > '{log}' 2>&1 &
pid=$!
wid=$(timeout 20 xdotool search --sync --onlyvisible --name '^teapot$' | head -n 1)
xdotool windowfocus --sync \"$wid\"
xdotool key r
# The first pass of the main loop displays, a later one hears the key: once the key is
# printed, the frame is in the window.
timeout 20 sh -c \"until grep -q 'key r' '{log}'; do sleep 0.1; done\"
xwd -silent -id \"$wid\" > '{shot}'
xdotool key Up
xdotool mousemove --window \"$wid\" 40 30 mousedown 1
sleep 0.3
xdotool mouseup 1
sleep 0.3
xdotool key q
status=0
timeout 20 sh -c \"while kill -0 $pid 2>/dev/null; do sleep 0.1; done\" || status=$?
wait $pid || status=$?
echo \"exit $status\"
",
        libs = libs().display(),
        exe = exe.display(),
        log = log.display(),
        shot = shot.display(),
    );
    let out = in_xvfb(&script);
    let said = std::fs::read_to_string(&log).unwrap_or_default();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success() && stdout.contains("exit 0"),
        "{}\n{stdout}\n{}\nprogram: {said}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(said.contains("key r"), "the keyboard callback: {said}");
    assert!(
        said.contains("key up r"),
        "the keyboard-up callback: {said}"
    );
    assert!(said.contains("special 101"), "GLUT_KEY_UP: {said}");
    assert!(said.contains("special up 101"), "{said}");
    assert!(
        said.contains("mouse 0 0 at 40 30"),
        "GLUT_LEFT_BUTTON down: {said}"
    );
    assert!(said.contains("mouse 0 1 at 40 30"), "and up: {said}");
    assert!(said.contains("key q"), "{said}");
    let (w, h, window) = read_xwd(&shot);
    let (w2, h2, frame) = read_ppm(&offscreen);
    assert_eq!((w, h), (w2, h2));
    let c = compare(&window, &frame);
    assert_eq!(
        c.identical, c.pixels,
        "the window shows the off-screen frame (max difference {})",
        c.max
    );
}

/// The C benchmarks of `benches/c/` (`cargo xtask bench --c-abi`) build with this test's
/// flags and run on illume: one timed frame each, drawn by illume, the time printed as
/// the bench task reads it.
#[test]
fn the_bench_programs_run_on_illume() {
    let dir = manifest_dir().join("../../benches/c");
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "c"))
        .map(|p| p.file_stem().unwrap().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert!(names.len() >= 2, "{names:?}");
    for name in names {
        let out = on_illume(&binary_in(&dir, &name), &["1"], &[]);
        let stdout = String::from_utf8_lossy(&out.stdout);
        assert!(
            out.status.success(),
            "{name}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        assert!(
            stdout.starts_with("illume (CPU, fixed function): ")
                && stdout.contains(" ms/frame (median of 1;"),
            "{name}: {stdout}"
        );
    }
}
