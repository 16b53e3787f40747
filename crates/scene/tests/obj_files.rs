//! OBJ files that cannot be read: each refused with an error at the scene's `obj` value that
//! names the OBJ file, without reading what is not a regular file.

use std::path::{Path, PathBuf};

use illume_scene::{ErrorKind, parse};

/// A fresh directory under the target's temporary directory.
fn dir(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("scene-obj-{name}"));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Parses a scene in `d` whose object's mesh is `obj`; returns the error message.
fn refused(d: &Path, obj: &str) -> String {
    let text = format!("[[object]]\nmesh = {{ obj = \"{obj}\" }}\n");
    let e = parse(&text, &d.join("scene.toml")).unwrap_err();
    assert_eq!(e.kind, ErrorKind::Mesh, "{}", e.message);
    assert_eq!((e.line, e.column), (2, 16), "{}", e.message);
    assert_eq!(e.field, "object[0].mesh.obj");
    e.message
}

#[test]
fn a_directory_is_not_read() {
    let d = dir("directory");
    std::fs::create_dir(d.join("model.obj")).unwrap();
    let m = refused(&d, "model.obj");
    assert!(
        m.ends_with("model.obj: not a regular file (a directory)"),
        "{m}"
    );
}

#[test]
fn a_device_is_not_read() {
    // /dev/zero never ends: reading it would take all memory. It is outside the scene's
    // folder (refused for that by default: see tests/hostile.rs); with /dev allowed, it
    // is still refused, as a device.
    let d = dir("device");
    let text = "[[object]]\nmesh = { obj = \"/dev/zero\" }\n";
    let options = illume_scene::LoadOptions {
        allowed_dirs: vec![PathBuf::from("/dev")],
        ..Default::default()
    };
    let e = illume_scene::parse_with(text, &d.join("scene.toml"), &options).unwrap_err();
    assert_eq!((e.kind, e.line, e.column), (ErrorKind::Mesh, 2, 16));
    let m = e.message;
    assert!(
        m.ends_with(
            "cannot read OBJ file /dev/zero: not a regular file (a device, pipe or socket)"
        ),
        "{m}"
    );
}

#[test]
fn binary_content_is_refused() {
    let d = dir("binary");
    std::fs::write(d.join("model.obj"), b"v 0 0 0\n\xff\xfe\n").unwrap();
    let m = refused(&d, "model.obj");
    assert!(
        m.contains("cannot read OBJ file") && m.contains("valid UTF-8"),
        "{m}"
    );
}

#[test]
fn a_symlink_to_a_regular_file_is_read() {
    let d = dir("symlink");
    std::fs::write(d.join("real.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
    std::os::unix::fs::symlink(d.join("real.obj"), d.join("link.obj")).unwrap();
    let scene = parse(
        "[[object]]\nmesh = { obj = \"link.obj\" }\n",
        &d.join("scene.toml"),
    )
    .unwrap();
    assert_eq!(scene.objects[0].mesh.triangles.len(), 1);
}

#[test]
fn a_dangling_symlink_is_missing() {
    let d = dir("dangling");
    std::os::unix::fs::symlink(d.join("nowhere.obj"), d.join("link.obj")).unwrap();
    let m = refused(&d, "link.obj");
    assert!(
        m.contains("cannot read OBJ file") && m.contains("No such file"),
        "{m}"
    );
}
