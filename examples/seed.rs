//! The lecture's lighting example (slides 7-8), line by line on illume's GL context:
//! a blue teapot with a white highlight, lit by one light placed after the camera.
//!
//! `cargo run --example seed -- seed.png` writes the picture; the same program is the
//! scene file `examples/seed-teapot.toml`, and `tests/gl_context.rs` checks the two
//! pictures against each other and against Mesa's.

use illume::gl::*;

/// The seed's display function on any GL: `glClear`, the camera, the light, the teapot.
pub(crate) fn seed<G: Gl>(gl: &mut G, width: i32, height: i32) {
    gl.viewport(0, 0, width, height);
    gl.clear_color(0.0, 0.0, 0.0, 1.0);
    gl.enable(DEPTH_TEST);
    gl.enable(LIGHTING);
    gl.enable(LIGHT0);
    gl.lightfv(LIGHT0, AMBIENT, &[0.0, 0.0, 0.0, 1.0]);
    gl.lightfv(LIGHT0, DIFFUSE, &[1.0, 1.0, 1.0, 1.0]);
    gl.lightfv(LIGHT0, SPECULAR, &[1.0, 1.0, 1.0, 1.0]);
    gl.materialfv(FRONT_AND_BACK, AMBIENT, &[0.0, 0.0, 1.0, 1.0]);
    gl.materialfv(FRONT_AND_BACK, DIFFUSE, &[0.0, 0.0, 1.0, 1.0]);
    gl.materialfv(FRONT_AND_BACK, SPECULAR, &[1.0, 1.0, 1.0, 1.0]);
    gl.materialf(FRONT_AND_BACK, SHININESS, 50.0);

    gl.clear(COLOR_BUFFER_BIT | DEPTH_BUFFER_BIT | STENCIL_BUFFER_BIT);
    gl.matrix_mode(PROJECTION);
    gl.load_identity();
    gl.glu_perspective(40.0, f64::from(width) / f64::from(height), 1.0, 100.0);
    gl.matrix_mode(MODELVIEW);
    gl.load_identity();
    gl.glu_look_at(5.0, 3.0, 2.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    // Set after the camera: the light stays fixed in the scene.
    gl.lightfv(LIGHT0, POSITION, &[0.0, 10.0, 10.0, 1.0]);
    gl.push_matrix();
    gl.translatef(0.0, 1.2, 0.0);
    gl.rotatef(30.0, 0.0, 1.0, 0.0);
    gl.glut_solid_teapot(1.0);
    gl.pop_matrix();
    gl.finish();
}

#[allow(dead_code)] // `tests/gl_context.rs` includes this file for `seed` alone.
fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = std::env::args()
        .nth(1)
        .ok_or("usage: cargo run --example seed -- OUT.png")?;
    let (w, h) = (600, 600);
    let mut gl = Context::new(w, h);
    seed(&mut gl, w as i32, h as i32);
    let mut pixels = Vec::new();
    gl.read_top_down(&mut pixels);
    let bytes: Vec<u8> = pixels.concat();
    image::RgbaImage::from_raw(w, h, bytes)
        .ok_or("frame size")?
        .save(&out)?;
    eprintln!("wrote {out}");
    Ok(())
}
