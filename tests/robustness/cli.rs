//! Bad inputs through the command line: `xtask render SCENE -o OUT.png`.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;
use std::time::{Duration, Instant};

/// The bytes of the output file that exists before each refused render.
const PREVIOUS: &[u8] = b"\x89PNG\r\n\x1a\n a previous render that must survive";

/// The scene file's name inside each case's directory (messages name it).
const SCENE: &str = "scene.toml";

/// The release `xtask` binary, built once (`cargo build --release -p xtask`).
fn xtask() -> &'static Path {
    static BIN: OnceLock<PathBuf> = OnceLock::new();
    BIN.get_or_init(|| {
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        let status = Command::new(env!("CARGO"))
            .args(["build", "--release", "--quiet", "--package", "xtask"])
            .current_dir(root)
            .status()
            .expect("cargo runs");
        assert!(status.success(), "building xtask failed");
        let target = std::env::var_os("CARGO_TARGET_DIR")
            .map(PathBuf::from)
            .unwrap_or_else(|| root.join("target"));
        let bin = target.join("release/xtask");
        assert!(bin.is_file(), "{} was not built", bin.display());
        bin
    })
}

/// A fresh, empty directory for one case.
fn case_dir(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("robustness-{name}"));
    if dir.exists() {
        std::fs::remove_dir_all(&dir).expect("old case directory removable");
    }
    std::fs::create_dir_all(&dir).expect("case directory");
    dir
}

/// The names of the entries of `dir`.
fn listing(dir: &Path) -> BTreeSet<String> {
    std::fs::read_dir(dir)
        .expect("readable case directory")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect()
}

/// What one run of the command gave.
struct Outcome {
    code: Option<i32>,
    stderr: String,
    elapsed: Duration,
}

/// Runs `xtask render scene.toml -o out.png ARGS` in `dir` with `env` set.
fn render(dir: &Path, args: &[&str], env: &[(&str, &str)]) -> Outcome {
    let start = Instant::now();
    let out = Command::new(xtask())
        .args(["render", SCENE, "-o", "out.png"])
        .args(args)
        .env_remove("ILLUME_MEMORY_LIMIT")
        .env("RUST_BACKTRACE", "0")
        .envs(env.iter().copied())
        .current_dir(dir)
        .output()
        .expect("xtask runs");
    Outcome {
        code: out.status.code(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
        elapsed: start.elapsed(),
    }
}

/// A bad input: the scene text, extra files beside it, extra arguments and environment.
struct Case<'a> {
    name: &'a str,
    scene: &'a str,
    files: &'a [(&'a str, &'a [u8])],
    args: &'a [&'a str],
    env: &'a [(&'a str, &'a str)],
}

impl<'a> Case<'a> {
    fn new(name: &'a str, scene: &'a str) -> Self {
        Case {
            name,
            scene,
            files: &[],
            args: &[],
            env: &[],
        }
    }

    /// Runs the case, which must be refused: exit code 1, no panic, every one of `says` in
    /// the message, the output file untouched and no other file created. Returns stderr.
    fn refused(&self, says: &[&str]) -> String {
        let dir = case_dir(self.name);
        std::fs::write(dir.join(SCENE), self.scene).expect("scene written");
        for (name, bytes) in self.files {
            std::fs::write(dir.join(name), bytes).expect("file written");
        }
        std::fs::write(dir.join("out.png"), PREVIOUS).expect("output written");
        let before = listing(&dir);
        let run = render(&dir, self.args, self.env);
        let e = &run.stderr;
        assert_eq!(
            run.code,
            Some(1),
            "{}: exit code {:?}: {e}",
            self.name,
            run.code
        );
        assert!(!e.contains("panicked"), "{}: panicked: {e}", self.name);
        assert!(e.starts_with("error: "), "{}: {e}", self.name);
        for s in says {
            assert!(e.contains(s), "{}: {e:?} does not contain {s:?}", self.name);
        }
        assert_eq!(
            std::fs::read(dir.join("out.png")).expect("output still there"),
            PREVIOUS,
            "{}: the output file changed",
            self.name
        );
        assert_eq!(
            listing(&dir),
            before,
            "{}: files appeared or vanished",
            self.name
        );
        std::fs::remove_dir_all(&dir).expect("case directory removable");
        run.stderr
    }
}

/// `scene.toml:LINE:COLUMN: FIELD: ` for the one occurrence of `at` in `text`.
fn located(text: &str, at: &str, field: &str) -> String {
    assert_eq!(
        text.matches(at).count(),
        1,
        "{at:?} must occur once in {text:?}"
    );
    let offset = text.find(at).expect("marker present");
    let line = text[..offset].matches('\n').count() + 1;
    let column = text[..offset]
        .rsplit('\n')
        .next()
        .unwrap_or("")
        .chars()
        .count()
        + 1;
    if field.is_empty() {
        format!("{SCENE}:{line}:{column}: ")
    } else {
        format!("{SCENE}:{line}:{column}: {field}: ")
    }
}

/// A scene-file case: refused with the message `scene.toml:L:C: FIELD: ...` located at `at`,
/// whose reason contains every one of `says`; the miette report underlines the line.
fn scene_case(name: &str, text: &str, at: &str, field: &str, says: &[&str]) {
    let prefix = located(text, at, field);
    let mut all = vec![prefix.as_str()];
    all.extend_from_slice(says);
    let e = Case::new(name, text).refused(&all);
    let first = e.lines().next().unwrap_or("");
    assert!(
        first.starts_with(&format!("error: {prefix}")),
        "{name}: {first}"
    );
    // Printed once: the plain line, then the report's excerpt without its own header.
    let reason = first.trim_start_matches("error: ");
    assert_eq!(
        e.matches(reason).count(),
        1,
        "{name}: the message repeats: {e}"
    );
    // The miette report quotes the offending line of the file.
    let quoted = text[..text.find(at).expect("marker")]
        .rsplit('\n')
        .next()
        .unwrap_or("")
        .to_owned()
        + at;
    assert!(
        e.contains(quoted.trim()),
        "{name}: the report does not quote {quoted:?}: {e}"
    );
}

// --- Scene files: one test per case of the list ---

#[test]
fn not_toml() {
    let text = "[output]\nwidth = 640\nbackground = \"black\n";
    let e =
        Case::new("not-toml", text).refused(&["scene.toml:3:20: not valid TOML", "expected `\"`"]);
    assert!(e.contains("background = \"black"), "{e}");
    Case::new("unclosed-table", "[output\nwidth = 1\n")
        .refused(&["scene.toml:1:8: not valid TOML: unclosed table, expected `]`"]);
}

#[test]
fn unknown_field() {
    scene_case(
        "unknown-field",
        "[[light]]\nid = 0\nzzzzqqq = 1\n",
        "zzzzqqq",
        "light[0].zzzzqqq",
        &["unknown field `zzzzqqq`", "expected one of: id, ambient"],
    );
}

#[test]
fn misspelt_field() {
    scene_case(
        "misspelt-field",
        "[output]\nwidht = 640\n",
        "widht",
        "output.widht",
        &["unknown field `widht`; did you mean `width`?"],
    );
    scene_case(
        "misspelt-section",
        "[outptu]\nwidth = 640\n",
        "outptu",
        "outptu",
        &["did you mean `output`?"],
    );
}

#[test]
fn wrong_type() {
    scene_case(
        "wrong-type",
        "[output]\nwidth = \"640\"\n",
        "\"640\"",
        "output.width",
        &["expected an integer, found a string `\"640\"`"],
    );
    scene_case(
        "wrong-type-bool",
        "[light_model]\nlocal_viewer = 1\n",
        "1",
        "light_model.local_viewer",
        &["expected a boolean (true or false), found an integer `1`"],
    );
}

#[test]
fn value_out_of_gl_range() {
    scene_case(
        "spot-exponent",
        "[[light]]\nid = 0\nspot_exponent = 129\n",
        "129",
        "light[0].spot_exponent",
        &["expected 0..=128, found an integer `129`"],
    );
    scene_case(
        "spot-cutoff",
        "[[light]]\nid = 0\nspot_cutoff = 95\n",
        "95",
        "light[0].spot_cutoff",
        &["expected 0..=90 or 180 (degrees)", "`95`"],
    );
    scene_case(
        "shininess",
        "[[object]]\nmesh = { shape = \"sphere\" }\nmaterial = { shininess = 200 }\n",
        "200",
        "object[0].material.shininess",
        &["expected 0..=128, found an integer `200`"],
    );
}

#[test]
fn nan_where_a_number_is_needed() {
    scene_case(
        "nan",
        "[[light]]\nid = 0\nposition = [nan, 1.0, 0.0, 1.0]\n",
        "nan",
        "light[0].position[0]",
        &["expected a finite number, found a float `nan`"],
    );
}

#[test]
fn infinity_where_a_number_is_needed() {
    scene_case(
        "inf",
        "[camera]\neye = [0.0, inf, 5.0]\n",
        "inf",
        "camera.eye[1]",
        &["expected a finite number, found a float `inf`"],
    );
    scene_case(
        "minus-inf",
        "[[light]]\nid = 0\nlinear_attenuation = -inf\n",
        "-inf",
        "light[0].linear_attenuation",
        &["expected a finite number, found a float `-inf`"],
    );
}

#[test]
fn duplicate_names() {
    let text = "[[object]]\nname = \"a\"\nmesh = { shape = \"sphere\" }\n\
                [[object]]\nname = \"a\" \nmesh = { shape = \"cube\" }\n";
    scene_case(
        "duplicate-name",
        text,
        "\"a\" ",
        "object[1].name",
        &["object name \"a\" is already used by object[0] (line 2)"],
    );
}

#[test]
fn duplicate_light_ids() {
    scene_case(
        "duplicate-id",
        "[[light]]\nid = 2\n[[light]]\nid = 2 \n",
        "2 ",
        "light[1].id",
        &["light id 2 is already used by light[0]"],
    );
}

#[test]
fn references_to_missing_objects() {
    scene_case(
        "missing-frame",
        "[[light]]\nid = 0\nframe = \"teapott\"\n[[object]]\nname = \"teapot\"\nmesh = { shape = \"teapot\" }\n",
        "\"teapott\"",
        "light[0].frame",
        &["no object is named \"teapott\"; did you mean \"teapot\"?"],
    );
    scene_case(
        "missing-receiver",
        "[[light]]\nid = 0\n[[object]]\nname = \"a\"\nmesh = { shape = \"cube\" }\n\
         [[shadow]]\nreceiver = \"floor\"\nlight = 0\n",
        "\"floor\"",
        "shadow[0].receiver",
        &["no object is named \"floor\" (expected one of: \"a\")"],
    );
    scene_case(
        "missing-light",
        "[[light]]\nid = 0\n[[object]]\nname = \"floor\"\nmesh = { shape = \"plane\" }\n\
         [[shadow]]\nreceiver = \"floor\"\nlight = 3\n",
        "3",
        "shadow[0].light",
        &["no [[light]] has id 3 (light ids in this file: 0)"],
    );
}

#[test]
fn up_parallel_to_the_view() {
    scene_case(
        "up-parallel",
        "[camera]\neye = [0.0, 5.0, 0.0]\ncenter = [0.0, 0.0, 0.0]\nup = [0.0, 2.0, 0.0]\n",
        "[0.0, 2.0, 0.0]",
        "camera.up",
        &["must not be zero or parallel to center - eye (0, -5, 0)"],
    );
}

#[test]
fn near_not_positive() {
    scene_case(
        "near-zero",
        "[camera]\nperspective = { fovy = 45.0, near = 0.0, far = 10.0 }\n",
        "0.0,",
        "camera.perspective.near",
        &["expected near > 0, found a float `0.0`"],
    );
    scene_case(
        "near-negative",
        "[camera]\nfrustum = { left = -1, right = 1, bottom = -2, top = 1, near = -1, far = 10 }\n",
        "-1, far",
        "camera.frustum.near",
        &["expected near > 0, found an integer `-1`"],
    );
}

#[test]
fn fovy_outside_0_180() {
    for (name, value) in [
        ("fovy-0", "0.0"),
        ("fovy-180", "180"),
        ("fovy-negative", "-30.0"),
        ("fovy-200", "200.5"),
    ] {
        let text = format!("[camera]\nperspective = {{ fovy = {value} }}\n");
        scene_case(
            name,
            &text,
            value,
            "camera.perspective.fovy",
            &["expected 0 < fovy < 180 (degrees)", &format!("`{value}`")],
        );
    }
}

#[test]
fn sizes_of_zero_or_beyond_16384() {
    for (name, field, value) in [
        ("width-0", "width", "0"),
        ("height-16385", "height", "16385"),
        ("height-huge", "height", "99999999999"),
        ("width-negative", "width", "-4"),
    ] {
        let text = format!("[output]\n{field} = {value}\n");
        scene_case(
            name,
            &text,
            value,
            &format!("output.{field}"),
            &["expected an integer in 1..=16384", &format!("`{value}`")],
        );
    }
    // The command line's overrides are checked as strictly.
    for (name, flag, value) in [
        ("flag-width-0", "--width", "0"),
        ("flag-height", "--height", "16385"),
    ] {
        let args = [flag, value];
        let case = Case {
            args: &args,
            ..Case::new(name, "")
        };
        case.refused(&[&format!(
            "{flag} {value} is out of range: expected 1..=16384"
        )]);
    }
}

#[test]
fn missing_scene_file() {
    let dir = case_dir("missing-scene");
    std::fs::write(dir.join("out.png"), PREVIOUS).expect("output written");
    let run = render(&dir, &[], &[]);
    assert_eq!(run.code, Some(1), "{}", run.stderr);
    assert!(
        run.stderr
            .starts_with("error: scene.toml: cannot read the scene file"),
        "{}",
        run.stderr
    );
    assert_eq!(
        std::fs::read(dir.join("out.png")).expect("output"),
        PREVIOUS
    );
    assert_eq!(listing(&dir), BTreeSet::from(["out.png".to_owned()]));
}

// --- Meshes ---

/// A scene drawing `model.obj` (`mesh = { obj = "model.obj" }` at line 2, column 16).
const OBJ_SCENE: &str = "[[object]]\nmesh = { obj = \"model.obj\" }\n[[light]]\nid = 0\n";

/// A case whose `model.obj` holds `obj`: refused at the scene's `obj` value, naming the OBJ
/// file and, for a parse error, its line.
fn obj_case(name: &str, obj: &[u8], says: &[&str]) {
    let files = [("model.obj", obj)];
    let mut all = vec!["error: scene.toml:2:16: object[0].mesh.obj: "];
    all.extend_from_slice(says);
    Case {
        files: &files,
        ..Case::new(name, OBJ_SCENE)
    }
    .refused(&all);
}

#[test]
fn obj_missing() {
    Case::new("obj-missing", OBJ_SCENE).refused(&[
        "scene.toml:2:16: object[0].mesh.obj: cannot read OBJ file",
        "model.obj",
        "No such file",
    ]);
}

#[test]
fn obj_is_a_directory() {
    let dir = case_dir("obj-directory");
    std::fs::write(dir.join(SCENE), OBJ_SCENE).expect("scene");
    std::fs::create_dir(dir.join("model.obj")).expect("directory");
    std::fs::write(dir.join("out.png"), PREVIOUS).expect("output");
    let run = render(&dir, &[], &[]);
    assert_eq!(run.code, Some(1), "{}", run.stderr);
    assert!(
        run.stderr
            .contains("scene.toml:2:16: object[0].mesh.obj: cannot read OBJ file")
            && run
                .stderr
                .contains("model.obj: not a regular file (a directory)"),
        "{}",
        run.stderr
    );
    assert_eq!(
        std::fs::read(dir.join("out.png")).expect("output"),
        PREVIOUS
    );
    assert_eq!(listing(&dir).len(), 3);
}

#[test]
fn obj_is_a_device() {
    // `/dev/zero` never ends: reading it would exhaust memory; it is refused at once.
    // (It is outside the scene's folder too: /dev must be allowed for the device check.)
    let scene = "[[object]]\nmesh = { obj = \"/dev/zero\" }\n";
    let start = Instant::now();
    Case {
        args: &["--allow-path", "/dev"],
        ..Case::new("obj-device", scene)
    }
    .refused(&["object[0].mesh.obj: cannot read OBJ file /dev/zero: not a regular file"]);
    assert!(start.elapsed() < Duration::from_secs(20));
}

#[test]
fn obj_without_read_permission() {
    use std::os::unix::fs::PermissionsExt as _;
    let dir = case_dir("obj-permissions");
    std::fs::write(dir.join(SCENE), OBJ_SCENE).expect("scene");
    let obj = dir.join("model.obj");
    std::fs::write(&obj, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").expect("obj");
    std::fs::set_permissions(&obj, std::fs::Permissions::from_mode(0o000)).expect("chmod");
    std::fs::write(dir.join("out.png"), PREVIOUS).expect("output");
    let run = render(&dir, &[], &[]);
    if std::fs::File::open(&obj).is_err() {
        // An ordinary user: the file cannot be opened.
        assert_eq!(run.code, Some(1), "{}", run.stderr);
        assert!(
            run.stderr.contains("cannot read OBJ file") && run.stderr.contains("Permission denied"),
            "{}",
            run.stderr
        );
        assert_eq!(
            std::fs::read(dir.join("out.png")).expect("output"),
            PREVIOUS
        );
    } else {
        // root reads it regardless of its mode: the render must then succeed.
        assert_eq!(run.code, Some(0), "{}", run.stderr);
        assert_ne!(
            std::fs::read(dir.join("out.png")).expect("output"),
            PREVIOUS
        );
    }
    assert_eq!(listing(&dir).len(), 3);
    std::fs::set_permissions(&obj, std::fs::Permissions::from_mode(0o644)).expect("chmod back");
}

#[test]
fn obj_not_utf8() {
    obj_case(
        "obj-binary",
        b"v 0 0 0\nv 1 0 0\n\xff\xfe\x00\x01 binary\n",
        &["cannot read OBJ file", "model.obj", "valid UTF-8"],
    );
}

#[test]
fn obj_truncated() {
    // Cut in the middle of a face: the face has too few vertices.
    obj_case(
        "obj-truncated-face",
        b"v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4",
        &[
            "invalid OBJ file",
            "model.obj:6: a face needs at least 3 vertices, found 2",
        ],
    );
    // Cut in the middle of a vertex.
    obj_case(
        "obj-truncated-vertex",
        b"v 0 0 0\nv 1 0 0\nv 0 1",
        &["model.obj:3: `v` needs 3 coordinates, found 2"],
    );
    // Cut in the middle of a reference.
    obj_case(
        "obj-truncated-reference",
        b"v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//",
        &["model.obj:5: malformed face reference `3//` (empty normal index)"],
    );
}

#[test]
fn obj_indices_out_of_range_or_zero() {
    obj_case(
        "obj-index-zero",
        b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n",
        &["model.obj:4: vertex index 0 (OBJ indices start at 1)"],
    );
    obj_case(
        "obj-index-high",
        b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n",
        &["model.obj:4: vertex index 4 is out of range (3 defined so far)"],
    );
    obj_case(
        "obj-index-negative",
        b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n",
        &["model.obj:4: vertex index -4 is out of range (3 defined so far)"],
    );
    obj_case(
        "obj-index-huge",
        b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999999999999999\n",
        &["model.obj:4: vertex index `99999999999999999999999` is not an integer"],
    );
    obj_case(
        "obj-normal-index",
        b"v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//2\n",
        &["model.obj:5: normal index 2 is out of range (1 defined so far)"],
    );
}

#[test]
fn obj_non_numbers() {
    obj_case(
        "obj-word",
        b"v 0 0 0\nv 1 zero 0\n",
        &["model.obj:2: vertex: `zero` is not a number"],
    );
    obj_case(
        "obj-index-word",
        b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 two 3\n",
        &["model.obj:4: vertex index `two` is not an integer"],
    );
}

#[test]
fn obj_nan_or_infinite_coordinates() {
    for (name, obj, what) in [
        (
            "obj-nan",
            &b"v 0 0 0\nv 1 0 nan\n"[..],
            "vertex: `nan` is not finite",
        ),
        (
            "obj-inf",
            b"v 0 0 0\nv inf 0 0\n",
            "vertex: `inf` is not finite",
        ),
        (
            "obj-overflow",
            b"v 0 0 0\nv 1e39 0 0\n",
            "vertex: `1e39` is not finite",
        ),
        (
            "obj-normal-nan",
            b"v 0 0 0\nvn NaN 0 1\n",
            "normal: `NaN` is not finite",
        ),
    ] {
        obj_case(name, obj, &[&format!("model.obj:2: {what}")]);
    }
}

#[test]
fn obj_empty() {
    obj_case("obj-empty", b"", &["model.obj:1: no faces"]);
    obj_case(
        "obj-comments",
        b"# nothing\n\n# here\n",
        &["model.obj:3: no faces"],
    );
}

/// An OBJ grid of `n x n` quads over [-1, 1]^2 in z = 0, counter-clockwise seen from +z.
fn grid_obj(n: usize) -> String {
    use std::fmt::Write as _;
    let mut s = String::with_capacity(n * n * 40);
    for j in 0..=n {
        for i in 0..=n {
            let x = -1.0 + 2.0 * i as f64 / n as f64;
            let y = -1.0 + 2.0 * j as f64 / n as f64;
            writeln!(s, "v {x} {y} 0").expect("string");
        }
    }
    let at = |i: usize, j: usize| j * (n + 1) + i + 1;
    for j in 0..n {
        for i in 0..n {
            writeln!(
                s,
                "f {} {} {} {}",
                at(i, j),
                at(i + 1, j),
                at(i + 1, j + 1),
                at(i, j + 1)
            )
            .expect("string");
        }
    }
    s
}

#[test]
fn huge_obj_renders_like_its_outline() {
    // 1000 x 1000 quads: two million triangles, ~33 MB of text, against the same square
    // as one quad. Unlit and seen straight on through an ortho camera, both must give the
    // same bytes: the shared edges of the grid leave no gap and no double hit.
    let n = 1000;
    let dir = case_dir("huge-obj");
    std::fs::write(dir.join("grid.obj"), grid_obj(n)).expect("grid");
    std::fs::write(dir.join("quad.obj"), grid_obj(1)).expect("quad");
    let scene = |obj: &str| {
        format!(
            "[output]\nwidth = 200\nheight = 150\n\
             [camera]\neye = [0.0, 0.0, 5.0]\ncenter = [0.0, 0.0, 0.0]\n\
             ortho = {{ left = -1.7, right = 1.3, bottom = -1.1, top = 1.15, near = 1, far = 10 }}\n\
             [[object]]\nmesh = {{ obj = \"{obj}\" }}\nlighting = false\ncolor = [0.9, 0.5, 0.2, 1.0]\n"
        )
    };
    let mut frames = Vec::new();
    for obj in ["grid.obj", "quad.obj"] {
        std::fs::write(dir.join(SCENE), scene(obj)).expect("scene");
        let run = render(&dir, &[], &[]);
        assert_eq!(run.code, Some(0), "{obj}: {}", run.stderr);
        assert!(
            run.elapsed < Duration::from_secs(120),
            "{obj}: took {:?}",
            run.elapsed
        );
        frames.push(std::fs::read(dir.join("out.png")).expect("rendered"));
    }
    assert!(
        frames[0] == frames[1],
        "the 2M-triangle grid differs from its outline"
    );
    assert_eq!(
        listing(&dir),
        BTreeSet::from(["grid.obj", "quad.obj", SCENE, "out.png"].map(String::from))
    );
    std::fs::remove_dir_all(&dir).expect("removable");
}

// --- Memory ---

#[test]
fn render_beyond_the_memory_limit_is_refused_before_it_starts() {
    let text = "[output]\nwidth = 16384\nheight = 16384\n";
    let case = Case {
        env: &[("ILLUME_MEMORY_LIMIT", "1000000000")],
        ..Case::new("memory-limit", text)
    };
    let e = case.refused(&[
        "error: not enough memory: a 16384x16384 render of this scene needs about 4416.0 MiB",
        "the limit is 953.7 MiB (ILLUME_MEMORY_LIMIT)",
        "lower --width/--height",
    ]);
    assert!(!e.contains("panicked"));
    let overridden = Case {
        args: &["--width", "16384", "--height", "16384"],
        env: &[("ILLUME_MEMORY_LIMIT", "1000000000")],
        ..Case::new("memory-limit-flags", "")
    };
    overridden.refused(&["not enough memory: a 16384x16384 render"]);
    let garbage = Case {
        env: &[("ILLUME_MEMORY_LIMIT", "lots")],
        ..Case::new("memory-limit-garbage", "")
    };
    garbage.refused(&["ILLUME_MEMORY_LIMIT=\"lots\" is not a number of bytes"]);
}

// --- Success leaves exactly the output ---

#[test]
fn a_good_render_replaces_the_output_and_leaves_no_temporary_file() {
    let dir = case_dir("good");
    std::fs::write(
        dir.join(SCENE),
        "[output]\nwidth = 32\nheight = 24\n[[light]]\nid = 0\n[[object]]\nmesh = { shape = \"sphere\" }\n\
         [camera]\neye = [0.0, 0.0, 4.0]\n",
    )
    .expect("scene");
    std::fs::write(dir.join("out.png"), PREVIOUS).expect("output");
    let run = render(&dir, &[], &[]);
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    let png = image::open(dir.join("out.png")).expect("a PNG").to_rgba8();
    assert_eq!(png.dimensions(), (32, 24));
    assert_eq!(
        listing(&dir),
        BTreeSet::from([SCENE, "out.png"].map(String::from))
    );
}

// --- Issue 19: output writing ---

/// Runs `xtask ARGS` in `dir` (no `-o` added).
fn xtask_in(dir: &Path, args: &[&str], env: &[(&str, &str)]) -> Outcome {
    let start = Instant::now();
    let out = Command::new(xtask())
        .args(args)
        .env_remove("ILLUME_MEMORY_LIMIT")
        .env("RUST_BACKTRACE", "0")
        .envs(env.iter().copied())
        .current_dir(dir)
        .output()
        .expect("xtask runs");
    Outcome {
        code: out.status.code(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
        elapsed: start.elapsed(),
    }
}

/// A small valid scene.
const SMALL: &str = "[output]\nwidth = 16\nheight = 12\n[[light]]\nid = 0\n\
                     [[object]]\nmesh = { shape = \"sphere\" }\n[camera]\neye = [0.0, 0.0, 4.0]\n";

fn is_png(path: &Path) -> bool {
    std::fs::read(path).is_ok_and(|b| b.starts_with(b"\x89PNG\r\n\x1a\n") && b.len() > 60)
}

#[test]
fn output_equal_to_an_input_is_refused() {
    let files = [("model.obj", &b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"[..])];
    for (name, out) in [("out-is-scene", "scene.toml"), ("out-is-obj", "model.obj")] {
        let dir = case_dir(name);
        std::fs::write(dir.join(SCENE), OBJ_SCENE).expect("scene");
        std::fs::write(dir.join("model.obj"), files[0].1).expect("obj");
        let run = xtask_in(&dir, &["render", SCENE, "-o", out], &[]);
        assert_eq!(run.code, Some(1), "{}", run.stderr);
        assert!(
            run.stderr
                .contains(&format!("cannot write {out}: it is the input file")),
            "{}",
            run.stderr
        );
        assert_eq!(
            std::fs::read_to_string(dir.join(SCENE)).expect("scene"),
            OBJ_SCENE
        );
        assert_eq!(
            std::fs::read(dir.join("model.obj")).expect("obj"),
            files[0].1
        );
    }
    // Through a hard link to the scene: the same file under another name.
    let dir = case_dir("out-is-scene-link");
    std::fs::write(dir.join(SCENE), SMALL).expect("scene");
    std::fs::hard_link(dir.join(SCENE), dir.join("alias.png")).expect("link");
    let run = xtask_in(&dir, &["render", SCENE, "-o", "alias.png"], &[]);
    assert_eq!(run.code, Some(1), "{}", run.stderr);
    assert!(
        run.stderr.contains("it is the input file"),
        "{}",
        run.stderr
    );
    assert_eq!(
        std::fs::read_to_string(dir.join(SCENE)).expect("scene"),
        SMALL
    );
}

#[test]
fn output_extension_must_be_one_the_command_writes() {
    let case = Case::new("out-jpg", SMALL);
    let dir = case_dir(case.name);
    std::fs::write(dir.join(SCENE), SMALL).expect("scene");
    let run = xtask_in(&dir, &["render", SCENE, "-o", "out.jpg"], &[]);
    assert_eq!(run.code, Some(1), "{}", run.stderr);
    assert_eq!(
        run.stderr.trim_end(),
        "error: -o out.jpg: this command writes PNG files, not .jpg; name the output *.png"
    );
    assert_eq!(listing(&dir), BTreeSet::from([SCENE.to_owned()]));
}

#[test]
fn output_links_devices_and_permissions_are_respected() {
    use std::os::unix::fs::{FileTypeExt as _, MetadataExt as _, PermissionsExt as _};
    let dir = case_dir("out-kinds");
    std::fs::write(dir.join(SCENE), SMALL).expect("scene");
    // A symbolic link is followed: the target is written, the link stays a link.
    std::fs::write(dir.join("real.png"), PREVIOUS).expect("real");
    std::os::unix::fs::symlink("real.png", dir.join("link.png")).expect("symlink");
    let run = xtask_in(&dir, &["render", SCENE, "-o", "link.png"], &[]);
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    assert!(
        std::fs::symlink_metadata(dir.join("link.png"))
            .expect("link")
            .file_type()
            .is_symlink()
    );
    assert!(is_png(&dir.join("real.png")));
    // A hard link is kept: both names see the new picture, one inode.
    std::fs::write(dir.join("a.png"), PREVIOUS).expect("a");
    std::fs::hard_link(dir.join("a.png"), dir.join("b.png")).expect("hard link");
    let run = xtask_in(&dir, &["render", SCENE, "-o", "a.png"], &[]);
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    assert!(is_png(&dir.join("b.png")));
    let ino = |n: &str| std::fs::metadata(dir.join(n)).expect("meta").ino();
    assert_eq!(ino("a.png"), ino("b.png"));
    // A dangling link is not followed.
    std::os::unix::fs::symlink("nowhere.png", dir.join("dangling.png")).expect("symlink");
    let run = xtask_in(&dir, &["render", SCENE, "-o", "dangling.png"], &[]);
    assert_eq!(run.code, Some(1), "{}", run.stderr);
    assert!(
        run.stderr.contains(
            "cannot write dangling.png: it is a symbolic link to a file that does not exist"
        ),
        "{}",
        run.stderr
    );
    assert!(!dir.join("nowhere.png").exists());
    // /dev/null stays a device (written through, never replaced).
    let run = xtask_in(&dir, &["render", SCENE, "-o", "/dev/null"], &[]);
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    assert!(
        std::fs::metadata("/dev/null")
            .expect("null")
            .file_type()
            .is_char_device()
    );
    // A directory is refused.
    std::fs::create_dir(dir.join("folder.png")).expect("dir");
    let run = xtask_in(&dir, &["render", SCENE, "-o", "folder.png"], &[]);
    assert_eq!(run.code, Some(1), "{}", run.stderr);
    assert!(
        run.stderr
            .contains("cannot write folder.png: it is a directory"),
        "{}",
        run.stderr
    );
    // A read-only file keeps its contents and mode when the user may not write it; root
    // may, as `cp` does, and then the mode is kept.
    let ro = dir.join("ro.png");
    std::fs::write(&ro, PREVIOUS).expect("ro");
    std::fs::set_permissions(&ro, std::fs::Permissions::from_mode(0o444)).expect("chmod");
    let run = xtask_in(&dir, &["render", SCENE, "-o", "ro.png"], &[]);
    if std::fs::OpenOptions::new().write(true).open(&ro).is_err() {
        assert_eq!(run.code, Some(1), "{}", run.stderr);
        assert!(
            run.stderr
                .contains("cannot write ro.png: Permission denied"),
            "{}",
            run.stderr
        );
        assert_eq!(std::fs::read(&ro).expect("ro"), PREVIOUS);
    } else {
        assert_eq!(run.code, Some(0), "{}", run.stderr);
        assert!(is_png(&ro));
    }
    assert_eq!(
        std::fs::metadata(&ro).expect("ro").permissions().mode() & 0o777,
        0o444
    );
    // Nothing else appeared: no temporary files.
    assert_eq!(
        listing(&dir),
        BTreeSet::from(
            [
                SCENE,
                "real.png",
                "link.png",
                "a.png",
                "b.png",
                "dangling.png",
                "folder.png",
                "ro.png"
            ]
            .map(String::from)
        )
    );
}

#[test]
fn a_255_byte_output_name_is_written_under_its_own_name() {
    let dir = case_dir("out-long-name");
    std::fs::write(dir.join(SCENE), SMALL).expect("scene");
    let name = format!("{}.png", "n".repeat(251));
    assert_eq!(name.len(), 255);
    let run = xtask_in(&dir, &["render", SCENE, "-o", &name], &[]);
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    assert!(is_png(&dir.join(&name)));
    assert_eq!(listing(&dir), BTreeSet::from([SCENE.to_owned(), name]));
}

#[test]
fn interrupted_renders_leave_nothing_behind() {
    // A render long enough to be interrupted (200 frames at 4096x4096).
    let scene = "[output]\nwidth = 4096\nheight = 4096\n[[light]]\nid = 0\n\
                 [[object]]\nmesh = { shape = \"sphere\", slices = 512, stacks = 512 }\nshading = \"phong\"\n\
                 [camera]\neye = [0.0, 0.0, 3.0]\n";
    for signal in ["INT", "TERM"] {
        let dir = case_dir(&format!("interrupted-{signal}"));
        std::fs::write(dir.join(SCENE), scene).expect("scene");
        std::fs::write(dir.join("out.png"), PREVIOUS).expect("previous");
        let child = Command::new(xtask())
            .args(["render", SCENE, "-o", "out.png", "--time", "200"])
            .env_remove("ILLUME_MEMORY_LIMIT")
            .current_dir(&dir)
            .stderr(std::process::Stdio::piped())
            .spawn()
            .expect("xtask starts");
        std::thread::sleep(Duration::from_millis(700));
        let status = Command::new("kill")
            .args([&format!("-{signal}"), &child.id().to_string()])
            .status()
            .expect("kill runs");
        assert!(status.success());
        let out = child.wait_with_output().expect("xtask ends");
        assert_eq!(
            out.status.code(),
            Some(130),
            "{signal}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        assert_eq!(
            std::fs::read(dir.join("out.png")).expect("out"),
            PREVIOUS,
            "{signal}"
        );
        assert_eq!(
            listing(&dir),
            BTreeSet::from([SCENE, "out.png"].map(String::from)),
            "{signal}"
        );
    }
}

// --- Issue 19: memory and time ---

#[test]
fn every_mesh_counts_against_the_memory_limit() {
    let mut scene = String::from("[[light]]\nid = 0\n");
    for i in 0..40 {
        scene += &format!(
            "[[object]]\nmesh = {{ shape = \"teapot\", size = {}, subdivisions = 128 }}\n",
            1.0 + f64::from(i) / 64.0
        );
    }
    let case = Case {
        env: &[("ILLUME_MEMORY_LIMIT", "500000000")],
        ..Case::new("forty-teapots", &scene)
    };
    let e = case.refused(&[
        ".mesh.shape: this teapot (up to ",
        "past the memory they may use (412.8 MiB",
    ]);
    assert!(e.len() < 2_000, "{e}");
}

#[test]
fn a_fan_of_five_million_references_is_refused_at_its_line() {
    let mut obj = String::from("v 0 0 0\nv 1 0 0\nv 0 1 0\nf");
    for i in 0..5_000_000 {
        obj += [" 1", " 2", " 3"][i % 3];
    }
    obj.push('\n');
    obj_case(
        "obj-fan",
        obj.as_bytes(),
        &["model.obj:4: a face may have at most 65536 vertices, found 5000000"],
    );
}

#[test]
fn the_process_limits_bound_the_memory_estimate() {
    let dir = case_dir("ulimit");
    std::fs::write(dir.join(SCENE), "").expect("scene");
    let run = Command::new("sh")
        .arg("-c")
        .arg(format!(
            "ulimit -v 2000000 && exec '{}' render scene.toml -o out.png --width 16384 --height 16384",
            xtask().display()
        ))
        .env_remove("ILLUME_MEMORY_LIMIT")
        .env("RUST_BACKTRACE", "0")
        .current_dir(&dir)
        .output()
        .expect("sh runs");
    let e = String::from_utf8_lossy(&run.stderr);
    assert_eq!(run.status.code(), Some(1), "{e}");
    assert!(
        e.starts_with("error: not enough memory: a 16384x16384 render")
            && e.contains("(the address-space limit (ulimit -v) less what is mapped)"),
        "{e}"
    );
    assert_eq!(listing(&dir), BTreeSet::from([SCENE.to_owned()]));
}

#[test]
fn option_values_a_format_cannot_hold_are_refused() {
    let dir = case_dir("options");
    std::fs::write(dir.join(SCENE), SMALL).expect("scene");
    for (args, says) in [
        (
            &["--time", "4294967295"][..],
            "4294967295 is not in 0..=10000",
        ),
        (
            &["--turntable", "4", "--delay", "5"],
            "5 ms cannot be stored in a GIF",
        ),
        (
            &["--turntable", "4", "--delay", "4294967295"],
            "4294967295 ms cannot be stored in a GIF",
        ),
    ] {
        let mut all = vec!["render", SCENE, "-o", "out.gif"];
        all.extend_from_slice(args);
        let run = xtask_in(&dir, &all, &[]);
        assert_eq!(run.code, Some(2), "{args:?}: {}", run.stderr);
        assert!(run.stderr.contains(says), "{args:?}: {}", run.stderr);
    }
    // 3600 GIF frames of 16384x16384 are counted before the first one is drawn.
    let run = xtask_in(
        &dir,
        &[
            "render",
            SCENE,
            "-o",
            "out.gif",
            "--turntable",
            "3600",
            "--width",
            "16384",
            "--height",
            "16384",
        ],
        &[],
    );
    assert_eq!(run.code, Some(1), "{}", run.stderr);
    assert!(
        run.stderr.contains("not enough memory") && run.stderr.contains("3600 GIF frames"),
        "{}",
        run.stderr
    );
    assert!(run.elapsed < Duration::from_secs(20));
    assert_eq!(listing(&dir), BTreeSet::from([SCENE.to_owned()]));
}

// --- Issue 19: paths ---

#[test]
fn mesh_files_outside_the_scene_folder_are_not_read() {
    // Enough `..` to reach `/` from any target directory (past the root, `..` stays there).
    let dotdot = format!("{}etc/passwd", "../".repeat(32));
    for (name, path) in [("obj-etc", "/etc/passwd"), ("obj-dotdot", dotdot.as_str())] {
        let scene = format!("[[object]]\nmesh = {{ obj = \"{path}\" }}\n");
        let e = Case::new(name, &scene).refused(&[
            "scene.toml:2:16: object[0].mesh.obj: ",
            &format!("\"{path}\" resolves to /etc/passwd, outside the scene file's folder"),
            "--allow-path DIR",
        ]);
        assert!(!e.contains("root:"), "{e}");
    }
}

// --- Issue 19: error size ---

#[test]
fn errors_far_along_a_line_or_on_huge_lines_stay_short() {
    let spaces = format!("[output]\n{}width = 0\n", " ".repeat(70_000));
    let e = Case::new("column-70000", &spaces).refused(&[
        "error: scene.toml:2:70009: output.width: expected an integer in 1..=16384",
        "[scene.toml:2:70009]",
    ]);
    assert!(e.len() < 2_000, "{} bytes", e.len());
    let numbers = format!(
        "[output]\nbackground = [{}]\n",
        vec!["0.5"; 3_000_000].join(", ")
    );
    let e = Case::new("three-million", &numbers).refused(&[
        "scene.toml:2:14: output.background: expected an RGBA colour (an array of 4 numbers), found an array of 3000000 items",
    ]);
    assert!(e.len() < 2_000, "{} bytes", e.len());
    let mut many = String::from("[[light]]\nid = 0\nframe = \"nowhere\"\n");
    for i in 0..100_000 {
        many += &format!("[[object]]\nname = \"o{i}\"\nmesh = {{ shape = \"cube\" }}\n");
    }
    let e = Case::new("hundred-thousand-names", &many).refused(&["\"o7\" and 99,992 more)"]);
    assert!(e.len() < 2_000, "{} bytes", e.len());
}

#[test]
fn an_obj_file_with_a_byte_order_mark_renders() {
    let dir = case_dir("obj-bom");
    std::fs::write(dir.join(SCENE), OBJ_SCENE).expect("scene");
    std::fs::write(
        dir.join("model.obj"),
        "\u{feff}v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
    )
    .expect("obj");
    let run = render(&dir, &[], &[]);
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    assert!(is_png(&dir.join("out.png")));
}

// --- Issue 19: degenerate but valid scenes ---

#[test]
fn degenerate_scenes_are_refused_saying_why() {
    let mut receivers = String::from("[[light]]\nid = 0\nposition = [0.0, 9.0, 0.0, 1.0]\n");
    for i in 0..128 {
        receivers += &format!("[[object]]\nname = \"r{i}\"\nmesh = {{ shape = \"cube\" }}\n");
    }
    for i in 0..128 {
        receivers += &format!("[[shadow]]\nreceiver = \"r{i}\" \nlight = 0\n");
    }
    scene_case(
        "receivers-128",
        &receivers,
        "\"r127\" ",
        "shadow[127].receiver",
        &["at most 127 different objects may receive shadows"],
    );
    scene_case(
        "attenuation-zero",
        "[[light]]\nid = 0\nposition = [0.0, 1.0, 0.0, 1.0]\nconstant_attenuation = 0.0\n",
        "0.0\n",
        "light[0].constant_attenuation",
        &["infinite at every distance"],
    );
    scene_case(
        "diffuse-1e30",
        "[[object]]\nmesh = { shape = \"cube\" }\nmaterial = { diffuse = [1e30, 0.5, 0.5, 1.0] }\n",
        "1e30",
        "object[0].material.diffuse[0]",
        &["expected components <= 1e6", "found a float `1e30`"],
    );
    scene_case(
        "light-w-denormal",
        "[[light]]\nid = 0\nposition = [1.0, 1.0, 0.0, 1e-45]\n",
        "1e-45",
        "light[0].position[3]",
        &["expected w = 0 (a directional light) or a w that puts the light within 1e15"],
    );
    scene_case(
        "spot-denormal",
        "[[light]]\nid = 0\nspot_direction = [1e-40, 0.0, 0.0]\n",
        "[1e-40",
        "light[0].spot_direction",
        &["its squared length must be a normal f32"],
    );
}
