//! The modelview and projection stacks the recorder tracks (programs read them back and
//! load them again), and matrices written as C.

use super::*;

impl Recorder {
    /// The current matrix, when tracked and outside begin/end (where GL refuses matrix calls).
    pub(super) fn top(&mut self) -> Option<&mut Mat4> {
        if self.in_begin {
            return None;
        }
        let stack = &mut self.stacks[self.mode?];
        stack.last_mut()
    }

    /// `C = C * m` on the tracked matrix.
    pub(super) fn mult(&mut self, m: Mat4) {
        if let Some(t) = self.top() {
            *t *= m;
        }
    }

    /// `m` as C: the variable that holds these values read back from GL, or literals.
    pub(super) fn matrix_f(&self, m: &[f32]) -> String {
        let bits: Vec<u32> = m.iter().map(|v| v.to_bits()).collect();
        match self.read_back.iter().rev().find(|(b, _)| b[..] == bits[..]) {
            Some((_, name)) => name.clone(),
            None => Self::floats(m),
        }
    }

    /// `gluLookAt`: written as itself, the tracked modelview multiplied by GLU's matrix.
    #[allow(clippy::too_many_arguments)] // GL's arguments, as the call takes them
    pub(super) fn record_look_at(
        &mut self,
        eye_x: f64,
        eye_y: f64,
        eye_z: f64,
        center_x: f64,
        center_y: f64,
        center_z: f64,
        up_x: f64,
        up_y: f64,
        up_z: f64,
    ) {
        let v = [
            eye_x, eye_y, eye_z, center_x, center_y, center_z, up_x, up_y, up_z,
        ]
        .map(Self::double_literal);
        self.line(&format!("gluLookAt({});", v.join(", ")));
        // GLU's own steps, with illume-gl's copy of its formula (which the real GLU matches).
        let m = glu::look_at_rotation(
            [eye_x, eye_y, eye_z],
            [center_x, center_y, center_z],
            [up_x, up_y, up_z],
        );
        self.mult(Mat4::from_cols_array(&m));
        let eye = Vec3::new(-eye_x as f32, -eye_y as f32, -eye_z as f32);
        self.mult(Mat4::from_translation(eye));
    }
}
