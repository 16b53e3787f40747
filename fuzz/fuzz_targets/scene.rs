//! The scene parser on arbitrary text: it must return `Ok` or an error located inside the text.
//!
//! The scene's path lies in a directory that does not exist, so OBJ files named relative to
//! it are never found and the target reads no file of the machine it runs on.

#![no_main]

use std::path::Path;

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let file = Path::new("/nonexistent-illume-fuzz/fuzz.toml");
    match illume_scene::parse(text, file) {
        Ok(scene) => {
            let o = scene.output;
            assert!((1..=16384).contains(&o.width) && (1..=16384).contains(&o.height));
            for object in &scene.objects {
                assert!(object.mesh.check().is_ok());
            }
        }
        Err(e) => {
            let lines = text.split('\n').count();
            assert!(e.line >= 1 && e.line as usize <= lines, "{}", e.message);
            assert!(e.column >= 1, "{}", e.message);
            assert!(e.message.starts_with(&format!(
                "{}:{}:{}: ",
                file.display(),
                e.line,
                e.column
            )));
        }
    }
});
