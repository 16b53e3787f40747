//! Mesa's time per frame, measured the way a program drawing many frames would see it.

use std::time::Instant;

use illume_mesa::{ColorFormat, GLuint, MesaContext};

use super::draw;

/// One OSMesa context kept for timing frames of one scene.
///
/// [`Self::new`] draws one untimed warm-up frame (it links the phong programs, which
/// are then kept, and lets llvmpipe JIT its shaders); each [`Self::frame`] is
/// `draw_scene` (clear, state, immediate-mode geometry) followed by `glFinish`, so
/// llvmpipe's deferred rasterization is included.
pub struct MesaTimer {
    mesa: MesaContext,
    programs: [Option<GLuint>; 2],
}

impl MesaTimer {
    /// A context of the scene's size, after the warm-up frame.
    pub fn new(scene: &illume::scene::Scene) -> anyhow::Result<Self> {
        let mesa = MesaContext::new(scene.output.width, scene.output.height, ColorFormat::Rgba8)?;
        let mut programs = [None, None];
        draw::draw_scene_keeping(&mesa, scene, &mut programs)?;
        mesa.fns().glFinish();
        Ok(MesaTimer { mesa, programs })
    }

    /// The ms one frame of `scene` takes, up to `glFinish`.
    pub fn frame(&mut self, scene: &illume::scene::Scene) -> anyhow::Result<f64> {
        let start = Instant::now();
        draw::draw_scene_keeping(&self.mesa, scene, &mut self.programs)?;
        self.mesa.fns().glFinish();
        Ok(start.elapsed().as_secs_f64() * 1e3)
    }
}

impl Drop for MesaTimer {
    fn drop(&mut self) {
        let gl = self.mesa.fns();
        for p in self.programs.iter_mut().filter_map(Option::take) {
            gl.glDeleteProgram(p);
        }
    }
}
