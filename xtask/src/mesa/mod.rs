//! The reference backend: scenes drawn by Mesa's fixed-function OpenGL
//! (llvmpipe through the `illume-mesa` crate: OSMesa, or EGL's surfaceless platform
//! where OSMesa is gone), and Mesa's per-vertex lit colours.
//!
//! 1. Mesa is loaded at run time (`illume_mesa::MesaContext`): the workspace builds
//!    without it, and [`render_scene`] fails with "Mesa's OSMesa is not installed:
//!    apt-get install libosmesa6" (and EGL's packages) when neither loads.
//!    `ILLUME_MESA=osmesa|egl` forces one.
//! 2. GLU: the real `libGLU.so.1` when its `gl*` calls reach the context (each context
//!    probes it), else GLU's formulas multiplied in by the backend.
//! 3. [`render_scene`] follows scene-format.md's "Meaning" step by step
//!    ([`draw`]); `phong` objects use a generated GLSL 1.20 program
//!    ([`phong`]). Shadows: receiver `k` (in object order) tags its pixels
//!    with stencil value `k + 1`; a shadow draws where the stencil equals its
//!    receiver's tag and sets bit 7, so each pixel darkens at most once; a
//!    `glClear` of the stencil through the write mask 0x80 clears bit 7 again.
//! 4. [`write_lit_table`] writes Mesa's per-vertex lit colours ([`lit`]).

mod draw;
mod lit;
mod phong;
mod timing;

pub use lit::write_lit_table;
pub use timing::MesaTimer;

/// Renders `scene` with Mesa through the scene's GL program (`illume::render::draw_scene`
/// on `illume_mesa::MesaGl`, the same calls illume's context runs); row 0 of the image
/// is the top row.
///
/// Image pixel `(x, y)` is GL's window pixel `(x, height - 1 - y)`. The context
/// has 8-bit RGBA colour, 24-bit depth and 8-bit stencil.
pub fn render_scene(scene: &illume::scene::Scene) -> anyhow::Result<image::RgbaImage> {
    use illume::gl::Gl;
    let (w, h) = (scene.output.width, scene.output.height);
    let mut gl = illume_mesa::MesaGl::new(w, h)?;
    illume::render::draw_scene(&mut gl, scene);
    let e = gl.get_error();
    anyhow::ensure!(e == c::NO_ERROR, "GL error 0x{e:04X} drawing the scene");
    gl.finish();
    image::RgbaImage::from_raw(w, h, gl.context().read_rgba8_top_down())
        .ok_or_else(|| anyhow::anyhow!("Mesa's frame is not {w}x{h}"))
}

/// The ms per frame of `frames` frames of `scene` on one Mesa context, as a program
/// drawing frame after frame sees them: `draw_scene` on one `MesaGl` (made, and one
/// untimed frame drawn, before the clock starts), then the frame read back with
/// `glReadPixels` (RGBA, which waits for llvmpipe) into one reused buffer. The mirror of
/// `cargo xtask render --time` on illume's context.
pub fn time_scene(scene: &illume::scene::Scene, frames: u32) -> anyhow::Result<f64> {
    use illume::gl::Gl;
    let (w, h) = (scene.output.width, scene.output.height);
    let mut gl = illume_mesa::MesaGl::new(w, h)?;
    let mut pixels = vec![0u8; w as usize * h as usize * 4];
    let mut frame = |gl: &mut illume_mesa::MesaGl| {
        illume::render::draw_scene(gl, std::hint::black_box(scene));
        gl.read_pixels(
            0,
            0,
            w as i32,
            h as i32,
            c::RGBA,
            c::UNSIGNED_BYTE,
            &mut pixels,
        );
        std::hint::black_box(&pixels);
    };
    frame(&mut gl);
    let e = gl.get_error();
    anyhow::ensure!(e == c::NO_ERROR, "GL error 0x{e:04X} drawing the scene");
    let start = std::time::Instant::now();
    for _ in 0..frames {
        frame(&mut gl);
    }
    Ok(start.elapsed().as_secs_f64() * 1e3 / f64::from(frames.max(1)))
}

/// GL's enumerants: illume-gl's and the raw extras of illume-mesa.
pub(crate) mod c {
    pub(crate) use illume_gl::*;
    pub(crate) use illume_mesa::consts::*;
}

#[cfg(test)]
mod lines_probe;
#[cfg(test)]
mod tests;
