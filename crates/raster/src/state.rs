//! Per-draw fixed-function state: culling, depth, stencil, blending, colour mask, scissor.

use crate::{CullFace, Rect};

/// `glStencilFunc`'s comparison, applied as `(ref & mask) OP (stencil & mask)`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum StencilFunc {
    /// `GL_NEVER`: never passes.
    Never,
    /// `GL_LESS`: passes when `(ref & mask) < (stencil & mask)`.
    Less,
    /// `GL_LEQUAL`: `(ref & mask) <= (stencil & mask)`.
    Lequal,
    /// `GL_GREATER`: `(ref & mask) > (stencil & mask)`.
    Greater,
    /// `GL_GEQUAL`: `(ref & mask) >= (stencil & mask)`.
    Gequal,
    /// `GL_EQUAL`: `(ref & mask) == (stencil & mask)`.
    Equal,
    /// `GL_NOTEQUAL`: `(ref & mask) != (stencil & mask)`.
    Notequal,
    /// `GL_ALWAYS` (GL's default): always passes.
    #[default]
    Always,
}

impl StencilFunc {
    /// Every function, in declaration order.
    pub const ALL: [StencilFunc; 8] = [
        StencilFunc::Never,
        StencilFunc::Less,
        StencilFunc::Lequal,
        StencilFunc::Greater,
        StencilFunc::Gequal,
        StencilFunc::Equal,
        StencilFunc::Notequal,
        StencilFunc::Always,
    ];

    /// Whether the stencil test passes: `(reference & mask) OP (stencil & mask)`.
    #[inline]
    #[must_use]
    pub fn passes(self, reference: u8, mask: u8, stencil: u8) -> bool {
        let r = reference & mask;
        let s = stencil & mask;
        match self {
            StencilFunc::Never => false,
            StencilFunc::Less => r < s,
            StencilFunc::Lequal => r <= s,
            StencilFunc::Greater => r > s,
            StencilFunc::Gequal => r >= s,
            StencilFunc::Equal => r == s,
            StencilFunc::Notequal => r != s,
            StencilFunc::Always => true,
        }
    }
}

/// `glStencilOp`'s action on the stored 8-bit stencil value.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum StencilOp {
    /// `GL_KEEP` (GL's default): unchanged.
    #[default]
    Keep,
    /// `GL_ZERO`: 0.
    Zero,
    /// `GL_REPLACE`: the reference value.
    Replace,
    /// `GL_INCR`: `min(s + 1, 255)`.
    Incr,
    /// `GL_INCR_WRAP`: `(s + 1) mod 256`.
    IncrWrap,
    /// `GL_DECR`: `max(s - 1, 0)`.
    Decr,
    /// `GL_DECR_WRAP`: `(s - 1) mod 256`.
    DecrWrap,
    /// `GL_INVERT`: `!s` (bitwise).
    Invert,
}

impl StencilOp {
    /// Every operation, in declaration order.
    pub const ALL: [StencilOp; 8] = [
        StencilOp::Keep,
        StencilOp::Zero,
        StencilOp::Replace,
        StencilOp::Incr,
        StencilOp::IncrWrap,
        StencilOp::Decr,
        StencilOp::DecrWrap,
        StencilOp::Invert,
    ];

    /// The new value before the write mask: see each variant.
    #[inline]
    #[must_use]
    pub fn apply(self, stencil: u8, reference: u8) -> u8 {
        match self {
            StencilOp::Keep => stencil,
            StencilOp::Zero => 0,
            StencilOp::Replace => reference,
            StencilOp::Incr => stencil.saturating_add(1),
            StencilOp::IncrWrap => stencil.wrapping_add(1),
            StencilOp::Decr => stencil.saturating_sub(1),
            StencilOp::DecrWrap => stencil.wrapping_sub(1),
            StencilOp::Invert => !stencil,
        }
    }
}

/// The enabled stencil test (`glStencilFunc`, `glStencilOp`, `glStencilMask`), one state for both faces.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StencilState {
    /// The comparison.
    pub func: StencilFunc,
    /// The reference value `ref`.
    pub reference: u8,
    /// The value mask ANDed with both `ref` and the stored value before comparing.
    pub value_mask: u8,
    /// Action when the stencil test fails (`sfail`).
    pub fail: StencilOp,
    /// Action when the stencil test passes and the depth test fails (`dpfail`).
    pub depth_fail: StencilOp,
    /// Action when both pass, or the stencil test passes with the depth test disabled (`dppass`).
    pub depth_pass: StencilOp,
    /// Bits of the stored value that may change: `s' = (s & !m) | (new & m)`.
    pub write_mask: u8,
}

impl Default for StencilState {
    /// GL's defaults: `GL_ALWAYS`, ref 0, masks 0xFF, all ops `GL_KEEP`.
    fn default() -> Self {
        StencilState {
            func: StencilFunc::Always,
            reference: 0,
            value_mask: 0xFF,
            fail: StencilOp::Keep,
            depth_fail: StencilOp::Keep,
            depth_pass: StencilOp::Keep,
            write_mask: 0xFF,
        }
    }
}

impl StencilState {
    /// Applies `op` to the stored value `s` under the write mask: `(s & !m) | (op(s) & m)`.
    #[inline]
    #[must_use]
    pub fn update(&self, op: StencilOp, s: u8) -> u8 {
        (s & !self.write_mask) | (op.apply(s, self.reference) & self.write_mask)
    }
}

/// `glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)` with `GL_FUNC_ADD`, the one blend mode we need.
///
/// Computed as llvmpipe does for an RGBA8 target, in 8-bit integers: the
/// source is first converted with [`crate::unorm8`], then per channel (alpha
/// included) `out = min(255, mul(src, a) + mul(dst, 255 - a))` with
/// `mul(p, q) = (pq + (pq >> 8) + 128) >> 8` (llvmpipe's `lp_build_mul_norm`).
///
/// ```
/// use illume_raster::blend_src_alpha;
/// assert_eq!(blend_src_alpha([255, 0, 0, 255], [0, 0, 255, 255]), [255, 0, 0, 255]);
/// assert_eq!(blend_src_alpha([255, 0, 0, 0], [0, 0, 255, 255]), [0, 0, 255, 255]);
/// assert_eq!(blend_src_alpha([0, 0, 0, 128], [200, 200, 200, 255]), [100, 100, 100, 191]);
/// ```
#[inline]
#[must_use]
pub fn blend_src_alpha(src: [u8; 4], dst: [u8; 4]) -> [u8; 4] {
    #[inline]
    fn mul(p: u8, q: u8) -> u32 {
        let pq = u32::from(p) * u32::from(q);
        (pq + (pq >> 8) + 128) >> 8
    }
    let a = src[3];
    let inv = 255 - a;
    core::array::from_fn(|i| (mul(src[i], a) + mul(dst[i], inv)).min(255) as u8)
}

/// Everything a draw call needs besides geometry and shader.
///
/// The per-fragment order is GL's: scissor, stencil test, depth test
/// (`GL_LESS` on 24-bit integers), stencil update, depth write, shading,
/// blending, colour write.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DrawState {
    /// Which faces to discard (by the snapped area's sign, counter-clockwise = front).
    pub cull: CullFace,
    /// `GL_DEPTH_TEST` with `GL_LESS`. When off, the depth test always passes and,
    /// as in GL, the depth buffer is never written.
    pub depth_test: bool,
    /// `glDepthMask`: write depth of fragments that pass (only with `depth_test` on).
    pub depth_write: bool,
    /// `glColorMask` for all four channels.
    pub color_write: bool,
    /// `GL_BLEND` with [`blend_src_alpha`]; off: the colour replaces the stored one.
    pub blend: bool,
    /// `GL_STENCIL_TEST` and its state; `None`: disabled (the stencil buffer is untouched).
    pub stencil: Option<StencilState>,
    /// `GL_SCISSOR_TEST` rectangle; `None`: the whole framebuffer.
    pub scissor: Option<Rect>,
    /// Not GL state but a `glClear` issued just before this draw: colour to this RGBA8
    /// value, depth to 1.0, stencil to 0, over the whole framebuffer (no scissor, no masks).
    ///
    /// The result is exactly [`crate::Framebuffer::clear_rgba8`] followed by the draw
    /// without it. The tiled draws ([`crate::draw_tiled`], [`crate::draw_tiled_spans`])
    /// clear each band in the thread that draws it, just before its triangles, so a band
    /// is drawn while its cleared bytes are still in cache, and the frame takes one pass
    /// over memory less (llvmpipe bins its clears into tiles the same way).
    /// [`crate::draw`] clears first; the per-triangle calls ([`crate::rasterize`],
    /// [`crate::rasterize_spans`]) ignore it.
    pub clear_first: Option<[u8; 4]>,
}

impl Default for DrawState {
    /// The scene defaults: no culling, depth test `GL_LESS` with writes, colour writes, no blending, no stencil, no scissor, no clear.
    fn default() -> Self {
        DrawState {
            cull: CullFace::None,
            depth_test: true,
            depth_write: true,
            color_write: true,
            blend: false,
            stencil: None,
            scissor: None,
            clear_first: None,
        }
    }
}
