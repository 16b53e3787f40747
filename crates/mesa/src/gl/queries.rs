//! `glGet*` through Mesa: how many values each `pname` writes, and the calls with the
//! slice checked first.

use super::*;

/// How many values a `glGet*v` query of `pname` writes, for the pnames of illume-gl's
/// set (`None`: another pname, which Mesa may know).
pub(super) fn get_count(pname: u32) -> Option<usize> {
    Some(match pname {
        MODELVIEW_MATRIX | PROJECTION_MATRIX | 0x0BA8 /* TEXTURE_MATRIX */ => 16,
        VIEWPORT | SCISSOR_BOX | COLOR_CLEAR_VALUE | COLOR_WRITEMASK | CURRENT_COLOR
        | LIGHT_MODEL_AMBIENT => 4,
        CURRENT_NORMAL => 3,
        MAX_VIEWPORT_DIMS | 0x0B70 /* DEPTH_RANGE */ => 2,
        CULL_FACE | LIGHTING | COLOR_MATERIAL | DEPTH_TEST | STENCIL_TEST | NORMALIZE
        | DITHER | BLEND | SCISSOR_TEST | RESCALE_NORMAL | VERTEX_ARRAY | NORMAL_ARRAY
        | COLOR_ARRAY | MATRIX_MODE | MODELVIEW_STACK_DEPTH | PROJECTION_STACK_DEPTH
        | MAX_MODELVIEW_STACK_DEPTH | MAX_PROJECTION_STACK_DEPTH | LIGHT_MODEL_LOCAL_VIEWER
        | LIGHT_MODEL_TWO_SIDE | LIGHT_MODEL_COLOR_CONTROL | SHADE_MODEL
        | COLOR_MATERIAL_FACE | COLOR_MATERIAL_PARAMETER | CULL_FACE_MODE | FRONT_FACE
        | DEPTH_WRITEMASK | DEPTH_CLEAR_VALUE | DEPTH_FUNC | STENCIL_CLEAR_VALUE
        | STENCIL_FUNC | STENCIL_VALUE_MASK | STENCIL_FAIL | STENCIL_PASS_DEPTH_FAIL
        | STENCIL_PASS_DEPTH_PASS | STENCIL_REF | STENCIL_WRITEMASK | BLEND_DST | BLEND_SRC
        | MAX_LIGHTS | RED_BITS | GREEN_BITS | BLUE_BITS | ALPHA_BITS | DEPTH_BITS
        | STENCIL_BITS | PACK_ALIGNMENT | UNPACK_ALIGNMENT => 1,
        p if (LIGHT0..LIGHT0 + 8).contains(&p) => 1,
        _ => return None,
    })
}

impl MesaGl {
    /// A `glGet*v`-style query through a scratch copy of `params` (so that Mesa writes
    /// in bounds whatever it writes, and elements it does not write keep their values);
    /// `count` is how many values the pname needs (`None`: unknown here, Mesa decides).
    pub(super) fn get_through<T: Copy + Default>(
        &mut self,
        params: &mut [T],
        count: Option<usize>,
        call: impl FnOnce(&GlFns, *mut T),
    ) {
        if !self.in_begin && count.is_some_and(|n| params.len() < n) {
            return self.record_error(INVALID_VALUE);
        }
        // More than any glGet pname writes (the longest, the compressed texture
        // formats, are some dozens).
        let mut scratch = vec![T::default(); params.len().max(1024)];
        scratch[..params.len()].copy_from_slice(params);
        let f = self.f();
        call(f, scratch.as_mut_ptr());
        let n = params.len();
        params.copy_from_slice(&scratch[..n]);
    }
}
