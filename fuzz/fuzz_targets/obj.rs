//! The OBJ loader on arbitrary text: `Ok` with a well-formed mesh, or an error at a line of the text.

#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    match illume_mesh::obj::parse(text) {
        Ok(mesh) => {
            if let Err(e) = mesh.check() {
                panic!("malformed mesh: {e}");
            }
            assert!(!mesh.triangles.is_empty());
        }
        Err(e) => {
            let lines = text.lines().count().max(1);
            assert!(e.line >= 1 && e.line <= lines, "line {} of {lines}", e.line);
        }
    }
});
