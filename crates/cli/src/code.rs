//! `illume code SCENE > scene.c` (also `cargo xtask code`): a scene file as a C program on
//! real GL.
//!
//! The scene's GL program (`illume::render::draw_scene`, the calls illume's context and
//! the Mesa backend run) is recorded by `illume_gl::Recorder`, which writes each call as
//! its C call and wraps them in a GLUT program: `gcc -Wall scene.c -lglut -lGLU -lGL -lm`
//! builds it, `./a.out out.ppm` draws the scene once in a window and writes the window as
//! a binary PPM. Phong objects (`ILLUME_PHONG`, not GL 1.x) become Gouraud-shaded in C.

use std::path::Path;

use illume::gl::Recorder;
use illume::scene::Scene;

/// The C program of `scene` (its `[output]` size is the window's).
pub fn program(scene: &Scene) -> String {
    let mut gl = Recorder::new(scene.output.width, scene.output.height);
    illume::render::draw_scene(&mut gl, scene);
    gl.finish()
}

/// The `code` task: prints the C program of the scene file at `path` on stdout.
pub fn run(path: &Path, width: Option<u32>, height: Option<u32>) -> anyhow::Result<()> {
    use std::io::Write as _;
    let scene = crate::render::load_scene(path, width, height)?;
    let c = program(&scene);
    let mut out = std::io::stdout().lock();
    out.write_all(c.as_bytes())?;
    out.flush()?;
    Ok(())
}
