//! `load` refuses what is not a scene file before reading it.

use illume_scene::{ErrorKind, MAX_SCENE_BYTES, load};

#[test]
fn a_directory_is_refused_by_name() {
    let dir = std::env::temp_dir();
    let e = load(&dir).unwrap_err();
    assert_eq!(e.kind, ErrorKind::Io);
    assert!(
        e.message.contains("not a regular file (a directory)"),
        "{e}"
    );
    assert!(e.message.starts_with(&dir.display().to_string()), "{e}");
}

#[test]
fn an_oversized_file_is_refused_before_it_is_read() {
    let path = std::env::temp_dir().join(format!("illume-huge-{}.toml", std::process::id()));
    let file = std::fs::File::create(&path).unwrap();
    // A sparse file: its length is over the limit without writing 16 MiB.
    file.set_len(MAX_SCENE_BYTES + 1).unwrap();
    let e = load(&path).unwrap_err();
    std::fs::remove_file(&path).unwrap();
    assert_eq!(e.kind, ErrorKind::Io);
    assert!(
        e.message.contains("is more than a scene file may have"),
        "{e}"
    );
}

#[test]
fn a_missing_file_names_itself() {
    let e = load(std::path::Path::new("no/such/scene.toml")).unwrap_err();
    assert!(
        e.message
            .starts_with("no/such/scene.toml: cannot read the scene file"),
        "{e}"
    );
}
