//! illume's GL context (illume-gl) drawing the lecture's programs: the same pictures as
//! the scene renderer and as Mesa.

use std::path::PathBuf;

use illume::gl::{Context, Gl, Kernel};
use illume_testkit::compare::{Tolerance, compare};

#[path = "../examples/seed.rs"]
#[allow(dead_code)]
mod seed;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn reference(name: &str) -> Vec<[u8; 4]> {
    let path = root().join("tests/reference").join(format!("{name}.png"));
    image::open(&path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .to_rgba8()
        .pixels()
        .map(|p| p.0)
        .collect()
}

/// The seed program through `Gl` on illume's context: the picture the scene file
/// `examples/seed-teapot.toml` renders, byte for byte, and Mesa's within the
/// conformance tolerance.
#[test]
fn the_seed_program_draws_the_seed_scene() {
    let scene = illume::scene::load(&root().join("examples/seed-teapot.toml")).expect("loads");
    let (w, h) = (scene.output.width, scene.output.height);
    for kernel in [Kernel::Lanes, Kernel::General] {
        let mut gl = Context::new(w, h);
        gl.set_kernel(kernel);
        seed::seed(&mut gl, w as i32, h as i32);
        assert_eq!(gl.get_error(), illume::gl::NO_ERROR);
        let mut ours = Vec::new();
        gl.read_top_down(&mut ours);
        let mut renderer = illume::render::Renderer::new(illume::render::RenderOptions {
            threads: None,
            kernel,
        });
        let rendered = renderer.render(&scene);
        assert!(
            ours == rendered.pixels,
            "{kernel:?}: the GL program and the scene file differ"
        );
        let tol = Tolerance::default();
        let c = compare(&ours, &reference("seed-teapot"), w, tol.levels).expect("same size");
        assert!(c.passes(&tol), "{kernel:?}: against Mesa {c:?}");
    }
}
