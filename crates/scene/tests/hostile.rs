//! Issue 19: what a hostile or careless scene file can no longer do. Each case is a golden
//! message (or a checked refusal) of the scene crate itself; `tests/robustness/cli.rs`
//! runs the same cases through `cargo xtask render`.

use std::path::{Path, PathBuf};

use illume_scene::{ErrorKind, LoadOptions, load, load_with, parse, parse_with};

const FILE: &str = "scene.toml";

fn refused(text: &str) -> illume_scene::SceneError {
    parse(text, Path::new(FILE)).unwrap_err()
}

fn dir(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("hostile-{name}"));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

const TRIANGLE: &str = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

#[test]
fn mesh_paths_stay_inside_the_scene_folder() {
    let d = dir("paths");
    std::fs::create_dir_all(d.join("scene")).unwrap();
    std::fs::create_dir_all(d.join("secrets")).unwrap();
    // A secret whose first token would be quoted by an OBJ error.
    std::fs::write(d.join("secrets/key.obj"), "hunter2 is the password\n").unwrap();
    std::fs::write(d.join("scene/ok.obj"), TRIANGLE).unwrap();
    std::os::unix::fs::symlink(d.join("secrets/key.obj"), d.join("scene/link.obj")).unwrap();
    let scene = d.join("scene/s.toml");
    for written in ["../secrets/key.obj", "link.obj", "/etc/passwd"] {
        std::fs::write(
            &scene,
            format!("[[object]]\nmesh = {{ obj = \"{written}\" }}\n"),
        )
        .unwrap();
        let e = load(&scene).unwrap_err();
        assert_eq!(e.kind, ErrorKind::Mesh);
        assert_eq!(
            (e.line, e.column, e.field.as_str()),
            (2, 16, "object[0].mesh.obj")
        );
        assert!(
            e.reason.starts_with(&format!("\"{written}\" resolves to "))
                && e.reason.contains("outside the scene file's folder")
                && e.reason.contains("--allow-path DIR")
                && !e.message.contains("hunter2"),
            "{}",
            e.message
        );
    }
    // Inside the folder: read.
    std::fs::write(&scene, "[[object]]\nmesh = { obj = \"ok.obj\" }\n").unwrap();
    assert_eq!(load(&scene).unwrap().objects[0].mesh.triangles.len(), 1);
    // An allowed folder widens the rule; its files are then read and may be quoted.
    std::fs::write(
        &scene,
        "[[object]]\nmesh = { obj = \"../secrets/key.obj\" }\n",
    )
    .unwrap();
    let options = LoadOptions {
        allowed_dirs: vec![d.join("secrets")],
        ..LoadOptions::default()
    };
    let e = load_with(&scene, &options).unwrap_err();
    assert!(e.reason.contains("invalid OBJ file"), "{}", e.message);
}

#[test]
fn error_reports_are_bounded_and_never_panic() {
    use miette::Diagnostic as _;
    // 70,000 spaces before the error: past miette's 16-bit padding.
    let text = format!("[output]\n{}width = 0\n", " ".repeat(70_000));
    let e = refused(&text);
    assert!(
        e.message
            .starts_with("scene.toml:2:70009: output.width: expected an integer in 1..=16384"),
        "{}",
        e.message
    );
    let mut report = String::new();
    miette::GraphicalReportHandler::new_themed(miette::GraphicalTheme::unicode_nocolor())
        .render_report(&mut report, &e)
        .unwrap();
    assert!(report.contains("[scene.toml:2:70009]"), "{report}");
    assert!(report.len() < 2_000, "{} bytes of report", report.len());
    // An array of 3 million numbers on one line: the report stays short.
    let numbers = vec!["1"; 3_000_000].join(", ");
    let e = refused(&format!("[output]\nbackground = [{numbers}]\n"));
    assert!(e.message.len() < 300, "{}", e.message.len());
    let mut report = String::new();
    miette::GraphicalReportHandler::new_themed(miette::GraphicalTheme::unicode_nocolor())
        .render_report(&mut report, &e)
        .unwrap();
    assert!(report.len() < 2_000, "{} bytes of report", report.len());
    assert!(e.labels().is_some());
}

#[test]
fn lists_of_names_are_capped() {
    let mut text = String::from("[[light]]\nid = 0\nframe = \"nowhere\"\n");
    for i in 0..100_000 {
        text += &format!("[[object]]\nname = \"o{i}\"\nmesh = {{ shape = \"cube\" }}\n");
    }
    let e = refused(&text);
    assert_eq!(
        e.message,
        "scene.toml:3:9: light[0].frame: no object is named \"nowhere\" (expected one of: \
         \"eye\", \"world\", \"o0\", \"o1\", \"o2\", \"o3\", \"o4\", \"o5\", \"o6\", \"o7\" and 99,992 more)"
    );
}

#[test]
fn more_than_127_shadow_receivers_are_refused() {
    let mut text = String::from("[[light]]\nid = 0\nposition = [0.0, 9.0, 0.0, 1.0]\n");
    for i in 0..128 {
        text += &format!("[[object]]\nname = \"r{i}\"\nmesh = {{ shape = \"cube\" }}\n");
    }
    let mut ok = text.clone();
    for i in 0..127 {
        ok += &format!("[[shadow]]\nreceiver = \"r{i}\"\nlight = 0\n");
        // The same receiver twice is still one receiver.
        ok += &format!("[[shadow]]\nreceiver = \"r{i}\"\nlight = 0\n");
    }
    assert_eq!(parse(&ok, Path::new(FILE)).unwrap().shadows.len(), 254);
    let bad = ok + "[[shadow]]\nreceiver = \"r127\"\nlight = 0\n";
    let e = refused(&bad);
    assert_eq!(e.field, "shadow[254].receiver");
    assert!(
        e.reason
            .starts_with("at most 127 different objects may receive shadows"),
        "{}",
        e.message
    );
}

#[test]
fn degenerate_lights_and_colours_are_refused_saying_why() {
    let light = |extra: &str| refused(&format!("[[light]]\nid = 0\n{extra}\n"));
    let e = light("position = [0.0, 1.0, 0.0, 1.0]\nconstant_attenuation = 0.0");
    assert_eq!(e.field, "light[0].constant_attenuation");
    assert!(
        e.reason.contains("infinite at every distance"),
        "{}",
        e.message
    );
    // A directional light ignores attenuation: all zero is fine there.
    parse(
        "[[light]]\nid = 0\nconstant_attenuation = 0.0\n",
        Path::new(FILE),
    )
    .unwrap();
    let e = light("position = [1.0, 1.0, 0.0, 1e-45]");
    assert_eq!((e.field.as_str(), e.column), ("light[0].position[3]", 28));
    assert!(
        e.reason.contains("use") || e.reason.contains("w = 0"),
        "{}",
        e.message
    );
    let e = light("spot_direction = [1e-40, 0.0, 0.0]");
    assert_eq!(e.field, "light[0].spot_direction");
    assert!(e.reason.contains("normal f32"), "{}", e.message);
    let e = refused(
        "[[object]]\nmesh = { shape = \"cube\" }\nmaterial = { diffuse = [1e30, 0.5, 0.5, 1.0] }\n",
    );
    assert_eq!(e.field, "object[0].material.diffuse[0]");
    assert!(
        e.reason.starts_with("expected components <= 1e6"),
        "{}",
        e.message
    );
    // Large but sane values still pass.
    parse(
        "[[light]]\nid = 0\ndiffuse = [1e6, 2.0, 1.0, 1.0]\nposition = [1e14, 0.0, 0.0, 1.0]\n",
        Path::new(FILE),
    )
    .unwrap();
}

#[test]
fn obj_files_with_a_byte_order_mark_keep_their_first_line() {
    let m = illume_mesh::obj::parse(&format!("\u{feff}{TRIANGLE}")).unwrap();
    assert_eq!(m.triangles.len(), 1);
}

#[test]
fn obj_faces_and_sizes_are_capped() {
    let refs = vec!["1"; illume_mesh::obj::MAX_FACE_REFERENCES + 1].join(" ");
    let e = illume_mesh::obj::parse(&format!("v 0 0 0\nf {refs}\n")).unwrap_err();
    assert_eq!(e.line, 2);
    assert_eq!(
        e.message,
        "a face may have at most 65536 vertices, found 65537"
    );
}

#[test]
fn meshes_are_counted_against_the_budget_before_they_are_built() {
    let mut text = String::new();
    for i in 0..40 {
        text += &format!(
            "[[object]]\nmesh = {{ shape = \"teapot\", size = {}, subdivisions = 128 }}\n",
            1.0 + i as f32 / 64.0
        );
    }
    let options = LoadOptions {
        mesh_budget: Some(100 << 20),
        ..LoadOptions::default()
    };
    let e = parse_with(&text, Path::new(FILE), &options).unwrap_err();
    assert_eq!(e.kind, ErrorKind::Mesh);
    assert!(e.field.ends_with(".mesh.shape"), "{}", e.message);
    assert!(e.reason.contains("100.0 MiB"), "{}", e.message);
    // OBJ files count too, as they are parsed.
    let d = dir("budget");
    let mut grid = String::new();
    for i in 0..2000 {
        grid += &format!("v {i} 0 0\nv {i} 1 0\nv {i} 0 1\nf -1 -2 -3\n");
    }
    std::fs::write(d.join("grid.obj"), grid).unwrap();
    std::fs::write(
        d.join("s.toml"),
        "[[object]]\nmesh = { obj = \"grid.obj\" }\n",
    )
    .unwrap();
    let small = LoadOptions {
        mesh_budget: Some(10_000),
        ..LoadOptions::default()
    };
    let e = load_with(&d.join("s.toml"), &small).unwrap_err();
    assert!(
        e.reason
            .contains("the mesh would need more than 10000 bytes"),
        "{}",
        e.message
    );
    load_with(&d.join("s.toml"), &LoadOptions::default()).unwrap();
}

#[test]
fn many_different_shapes_load_in_linear_time() {
    let mut text = String::new();
    for i in 0..20_000 {
        text += &format!(
            "[[object]]\nmesh = {{ shape = \"cube\", size = {} }}\n",
            1.0 + i as f32 * 1e-4
        );
    }
    let start = std::time::Instant::now();
    let scene = parse(&text, Path::new(FILE)).unwrap();
    assert_eq!(scene.objects.len(), 20_000);
    // Quadratic lookup took ~0.8 s for 20k here; a hash map takes a few milliseconds.
    assert!(
        start.elapsed() < std::time::Duration::from_secs(5),
        "{:?}",
        start.elapsed()
    );
}

#[test]
fn shape_bounds_hold() {
    use illume_scene::Shape;
    for n in [1, 2, 7, 31] {
        for shape in [
            Shape::Teapot {
                size: 1.0,
                subdivisions: n,
            },
            Shape::Sphere {
                radius: 1.0,
                slices: n + 2,
                stacks: n + 1,
            },
            Shape::Plane {
                size: 1.0,
                divisions: n,
            },
            Shape::Cube { size: 1.0 },
            Shape::Torus {
                inner: 0.2,
                outer: 1.0,
                sides: n + 2,
                rings: n + 2,
            },
        ] {
            let m = shape.mesh();
            let bytes = 24 * m.positions.len() as u64 + 12 * m.triangles.len() as u64;
            assert!(bytes <= shape.mesh_bytes_bound(), "{shape:?}: {bytes}");
        }
    }
}
