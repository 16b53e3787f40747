//! `glEnable`/`glDisable` ([`Caps`]) and the per-draw raster state they make with the
//! depth, stencil, blend, scissor, viewport and culling calls ([`illume_raster::DrawState`]).

use super::*;

/// The capabilities of `glEnable`.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct Caps {
    pub(super) lighting: bool,
    pub(super) light: [bool; LIGHT_COUNT],
    pub(super) normalize: bool,
    pub(super) rescale_normal: bool,
    pub(super) color_material: bool,
    pub(super) depth_test: bool,
    pub(super) cull_face: bool,
    pub(super) stencil_test: bool,
    pub(super) blend: bool,
    pub(super) scissor_test: bool,
    pub(super) dither: bool,
}

/// The stencil state of `glStencilFunc`, `glStencilOp` and `glStencilMask`, as GL values.
#[derive(Clone, Copy, Debug)]
pub(super) struct Stencil {
    pub(super) func: u32,
    pub(super) reference: i32,
    pub(super) value_mask: u32,
    pub(super) fail: u32,
    pub(super) depth_fail: u32,
    pub(super) depth_pass: u32,
    pub(super) write_mask: u32,
}

impl Context {
    pub(super) fn set_cap(&mut self, cap: u32, on: bool) {
        if !self.outside() {
            return;
        }
        let c = &mut self.caps;
        match cap {
            LIGHTING => c.lighting = on,
            NORMALIZE => c.normalize = on,
            RESCALE_NORMAL => c.rescale_normal = on,
            COLOR_MATERIAL => {
                c.color_material = on;
                if on {
                    self.update_color_material();
                }
            }
            DEPTH_TEST => c.depth_test = on,
            CULL_FACE => c.cull_face = on,
            STENCIL_TEST => c.stencil_test = on,
            BLEND => c.blend = on,
            SCISSOR_TEST => c.scissor_test = on,
            DITHER => c.dither = on,
            l if (LIGHT0..LIGHT0 + LIGHT_COUNT as u32).contains(&l) => {
                c.light[(l - LIGHT0) as usize] = on;
            }
            _ => self.error(INVALID_ENUM),
        }
    }

    pub(super) fn cap(&self, cap: u32) -> Option<bool> {
        let c = &self.caps;
        Some(match cap {
            LIGHTING => c.lighting,
            NORMALIZE => c.normalize,
            RESCALE_NORMAL => c.rescale_normal,
            COLOR_MATERIAL => c.color_material,
            DEPTH_TEST => c.depth_test,
            CULL_FACE => c.cull_face,
            STENCIL_TEST => c.stencil_test,
            BLEND => c.blend,
            SCISSOR_TEST => c.scissor_test,
            DITHER => c.dither,
            VERTEX_ARRAY => self.vertex_array.enabled,
            NORMAL_ARRAY => self.normal_array.enabled,
            COLOR_ARRAY => self.color_array.enabled,
            l if (LIGHT0..LIGHT0 + LIGHT_COUNT as u32).contains(&l) => {
                c.light[(l - LIGHT0) as usize]
            }
            _ => return None,
        })
    }

    /// The window rectangle fragments may reach: the scissor box when enabled.
    pub(super) fn scissor_rect(&self) -> Option<Rect> {
        self.caps.scissor_test.then(|| rect_of(self.scissor_box))
    }

    /// The per-draw raster state from GL's state (culling not included).
    pub(super) fn draw_state(&mut self) -> DrawState {
        let blend = self.caps.blend.then(|| BlendFunc {
            src: blend_factor(self.blend_src).unwrap_or(BlendFactor::One),
            dst: blend_factor(self.blend_dst).unwrap_or(BlendFactor::Zero),
        });
        let s = &self.stencil;
        let stencil = self.caps.stencil_test.then(|| StencilState {
            func: stencil_func(s.func).unwrap_or_default(),
            reference: s.reference.clamp(0, 255) as u8,
            value_mask: s.value_mask as u8,
            fail: stencil_op(s.fail).unwrap_or_default(),
            depth_fail: stencil_op(s.depth_fail).unwrap_or_default(),
            depth_pass: stencil_op(s.depth_pass).unwrap_or_default(),
            write_mask: s.write_mask as u8,
        });
        // The raster maps clip space to the viewport as Mesa does (`DrawState::viewport`);
        // the viewport also cuts fragments, as a scissor (llvmpipe's draw region).
        let vp = rect_of(self.viewport);
        let (fw, fh) = (self.fb.width() as i32, self.fb.height() as i32);
        let viewport = (self.viewport != [0, 0, fw, fh]).then_some(self.viewport);
        let scissor = match self.scissor_rect() {
            Some(s) => s.intersect(&vp),
            None => vp,
        };
        let full = scissor.intersect(&self.fb.rect()) == self.fb.rect();
        if !full {
            // The raster fuses a clear into a draw only when the draw covers the whole
            // framebuffer; a draw cut by the viewport or the scissor must see it done.
            self.resolve_clear();
        }
        DrawState {
            cull: CullFace::None,
            depth_test: self.caps.depth_test,
            depth_func: depth_func(self.depth_func).unwrap_or_default(),
            depth_write: self.depth_mask,
            color_mask: self.color_mask,
            blend,
            stencil,
            scissor: (!full).then_some(scissor),
            viewport,
            clear_first: if full {
                self.pending_clear.take()
            } else {
                None
            },
        }
    }

    /// The raster's culling for GL's `glCullFace` and `glFrontFace`; `None` when every
    /// polygon is culled (`GL_FRONT_AND_BACK`).
    pub(super) fn cull(&self) -> Option<CullFace> {
        if !self.caps.cull_face {
            return Some(CullFace::None);
        }
        // The raster calls counter-clockwise front.
        Some(match (self.cull_mode, self.front_ccw) {
            (FRONT_AND_BACK, _) => return None,
            (BACK, true) | (FRONT, false) => CullFace::Back,
            _ => CullFace::Front,
        })
    }
}

pub(super) fn depth_func(f: u32) -> Option<DepthFunc> {
    Some(match f {
        NEVER => DepthFunc::Never,
        LESS => DepthFunc::Less,
        EQUAL => DepthFunc::Equal,
        LEQUAL => DepthFunc::Lequal,
        GREATER => DepthFunc::Greater,
        NOTEQUAL => DepthFunc::Notequal,
        GEQUAL => DepthFunc::Gequal,
        ALWAYS => DepthFunc::Always,
        _ => return None,
    })
}

pub(super) fn stencil_func(f: u32) -> Option<StencilFunc> {
    Some(match f {
        NEVER => StencilFunc::Never,
        LESS => StencilFunc::Less,
        EQUAL => StencilFunc::Equal,
        LEQUAL => StencilFunc::Lequal,
        GREATER => StencilFunc::Greater,
        NOTEQUAL => StencilFunc::Notequal,
        GEQUAL => StencilFunc::Gequal,
        ALWAYS => StencilFunc::Always,
        _ => return None,
    })
}

pub(super) fn stencil_op(op: u32) -> Option<StencilOp> {
    Some(match op {
        KEEP => StencilOp::Keep,
        ZERO => StencilOp::Zero,
        REPLACE => StencilOp::Replace,
        INCR => StencilOp::Incr,
        DECR => StencilOp::Decr,
        INVERT => StencilOp::Invert,
        INCR_WRAP => StencilOp::IncrWrap,
        DECR_WRAP => StencilOp::DecrWrap,
        _ => return None,
    })
}

pub(super) fn blend_factor(f: u32) -> Option<BlendFactor> {
    Some(match f {
        ZERO => BlendFactor::Zero,
        ONE => BlendFactor::One,
        SRC_COLOR => BlendFactor::SrcColor,
        ONE_MINUS_SRC_COLOR => BlendFactor::OneMinusSrcColor,
        SRC_ALPHA => BlendFactor::SrcAlpha,
        ONE_MINUS_SRC_ALPHA => BlendFactor::OneMinusSrcAlpha,
        DST_ALPHA => BlendFactor::DstAlpha,
        ONE_MINUS_DST_ALPHA => BlendFactor::OneMinusDstAlpha,
        DST_COLOR => BlendFactor::DstColor,
        ONE_MINUS_DST_COLOR => BlendFactor::OneMinusDstColor,
        SRC_ALPHA_SATURATE => BlendFactor::SrcAlphaSaturate,
        _ => return None,
    })
}
