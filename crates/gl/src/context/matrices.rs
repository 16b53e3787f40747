//! The modelview and projection stacks (`glMatrixMode`, `glPushMatrix`, `glMultMatrix`).

use super::*;

impl Context {
    pub(super) fn stack(&mut self) -> &mut Vec<Mat4> {
        match self.matrix_mode {
            MatrixMode::Modelview => &mut self.modelview,
            MatrixMode::Projection => &mut self.projection,
        }
    }

    pub(super) fn top(&mut self) -> &mut Mat4 {
        self.stack()
            .last_mut()
            .expect("a matrix stack is never empty")
    }

    pub(super) fn modelview_top(&self) -> Mat4 {
        *self.modelview.last().expect("never empty")
    }

    pub(super) fn projection_top(&self) -> Mat4 {
        *self.projection.last().expect("never empty")
    }

    pub(super) fn mult(&mut self, m: Mat4) {
        if self.outside() {
            let t = self.top();
            *t *= m;
        }
    }
}

/// The first 16 values of `m` rounded to f32, and how many there are.
pub(super) fn matrix_f32(m: &[f64]) -> ([f32; 16], usize) {
    let mut f = [0.0f32; 16];
    for (f, &v) in f.iter_mut().zip(m) {
        *f = v as f32;
    }
    (f, m.len().min(16))
}
