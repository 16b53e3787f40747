//! Mesa's time per frame, measured the way a program drawing many frames would see it.

use std::time::Instant;

use super::{draw, ffi};

/// Renders `scene` `frames` times in one OSMesa context and returns the median ms/frame.
///
/// One untimed warm-up frame first (it links the phong programs, which are then
/// kept, and lets llvmpipe JIT its shaders); each timed frame is `draw_scene`
/// (clear, state, immediate-mode geometry) followed by `glFinish`, so llvmpipe's
/// deferred rasterization is included.
pub fn time_scene(scene: &illume::scene::Scene, frames: u32) -> anyhow::Result<f64> {
    let mesa = ffi::Mesa::new(scene.output.width, scene.output.height, false)?;
    let gl = mesa.gl();
    let mut programs = [None, None];
    draw::draw_scene_keeping(&mesa, scene, &mut programs)?;
    gl.glFinish();
    let mut times = Vec::with_capacity(frames as usize);
    for _ in 0..frames.max(1) {
        let start = Instant::now();
        draw::draw_scene_keeping(&mesa, scene, &mut programs)?;
        gl.glFinish();
        times.push(start.elapsed().as_secs_f64() * 1e3);
    }
    for p in programs.into_iter().flatten() {
        gl.glDeleteProgram(p);
    }
    times.sort_by(f64::total_cmp);
    Ok(times[times.len() / 2])
}
