//! The reference backend: scenes drawn by Mesa's fixed-function OpenGL
//! (llvmpipe through OSMesa), and Mesa's per-vertex lit colours.
//!
//! 1. Mesa is loaded at run time ([`ffi`]): the workspace builds without it,
//!    and [`render_scene`] fails with "Mesa's OSMesa is not installed:
//!    apt-get install libosmesa6" when `libOSMesa.so.8` is missing.
//! 2. GLU: the real `libGLU.so.1`. OSMesa is opened with `RTLD_GLOBAL` first,
//!    so GLU's `gl*` calls bind to OSMesa rather than to glvnd's
//!    `libOpenGL` (which has no OSMesa context). Every context checks it:
//!    after `gluLookAt` the modelview must match GLU's formula; if GLU is
//!    missing or the check fails, GLU's formulas (`gluLookAt` in float with
//!    `glMultMatrixf` + `glTranslated`, `gluPerspective` in double with
//!    `glMultMatrixd`) are multiplied in by us instead.
//! 3. [`render_scene`] follows scene-format.md's "Meaning" step by step
//!    ([`draw`]); `phong` objects use a generated GLSL 1.20 program
//!    ([`phong`]). Shadows: receiver `k` (in object order) tags its pixels
//!    with stencil value `k + 1`; a shadow draws where the stencil equals its
//!    receiver's tag and sets bit 7, so each pixel darkens at most once; a
//!    `glClear` of the stencil through the write mask 0x80 clears bit 7 again.
//! 4. [`write_lit_table`] writes Mesa's per-vertex lit colours ([`lit`]).

mod draw;
mod ffi;
mod lit;
mod phong;
mod timing;

pub use lit::write_lit_table;
pub use timing::MesaTimer;

/// Renders `scene` with Mesa; row 0 of the image is the top row.
///
/// Image pixel `(x, y)` is GL's window pixel `(x, height - 1 - y)`. The context
/// has 8-bit RGBA colour, 24-bit depth and 8-bit stencil.
pub fn render_scene(scene: &illume::scene::Scene) -> anyhow::Result<image::RgbaImage> {
    let mesa = ffi::Mesa::new(scene.output.width, scene.output.height, false)?;
    draw::draw_scene(&mesa, scene)?;
    Ok(mesa.read_rgba8())
}

#[cfg(test)]
mod lines_probe;
#[cfg(test)]
mod tests;
