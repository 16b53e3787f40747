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
    let a = src[3];
    let inv = 255 - a;
    core::array::from_fn(|i| (mul_norm(src[i], a) + mul_norm(dst[i], inv)).min(255) as u8)
}

/// `glDepthFunc`'s comparison of a fragment's 24-bit depth `z` with the stored `d`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum DepthFunc {
    /// `GL_NEVER`: never passes.
    Never,
    /// `GL_LESS` (GL's default): `z < d`.
    #[default]
    Less,
    /// `GL_EQUAL`: `z == d`.
    Equal,
    /// `GL_LEQUAL`: `z <= d`.
    Lequal,
    /// `GL_GREATER`: `z > d`.
    Greater,
    /// `GL_NOTEQUAL`: `z != d`.
    Notequal,
    /// `GL_GEQUAL`: `z >= d`.
    Gequal,
    /// `GL_ALWAYS`: always passes.
    Always,
}

impl DepthFunc {
    /// Every function, in declaration order.
    pub const ALL: [DepthFunc; 8] = [
        DepthFunc::Never,
        DepthFunc::Less,
        DepthFunc::Equal,
        DepthFunc::Lequal,
        DepthFunc::Greater,
        DepthFunc::Notequal,
        DepthFunc::Gequal,
        DepthFunc::Always,
    ];

    /// Whether a fragment at depth `z` passes against the stored depth `d`: `z OP d`.
    #[inline]
    #[must_use]
    pub fn passes(self, z: u32, d: u32) -> bool {
        match self {
            DepthFunc::Never => false,
            DepthFunc::Less => z < d,
            DepthFunc::Equal => z == d,
            DepthFunc::Lequal => z <= d,
            DepthFunc::Greater => z > d,
            DepthFunc::Notequal => z != d,
            DepthFunc::Gequal => z >= d,
            DepthFunc::Always => true,
        }
    }
}

/// One factor of `glBlendFunc`, as a multiplier of an 8-bit channel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BlendFactor {
    /// `GL_ZERO`: 0.
    Zero,
    /// `GL_ONE`: 255 (one).
    One,
    /// `GL_SRC_COLOR`: the source channel (its alpha for alpha).
    SrcColor,
    /// `GL_ONE_MINUS_SRC_COLOR`: `255 - src`.
    OneMinusSrcColor,
    /// `GL_SRC_ALPHA`: the source alpha.
    SrcAlpha,
    /// `GL_ONE_MINUS_SRC_ALPHA`: `255 - src_alpha`.
    OneMinusSrcAlpha,
    /// `GL_DST_ALPHA`: the stored alpha.
    DstAlpha,
    /// `GL_ONE_MINUS_DST_ALPHA`: `255 - dst_alpha`.
    OneMinusDstAlpha,
    /// `GL_DST_COLOR`: the stored channel.
    DstColor,
    /// `GL_ONE_MINUS_DST_COLOR`: `255 - dst`.
    OneMinusDstColor,
    /// `GL_SRC_ALPHA_SATURATE`: `min(src_alpha, 255 - dst_alpha)` for colour, 255 for alpha.
    SrcAlphaSaturate,
}

impl BlendFactor {
    /// The 8-bit factor for channel `i` (3 is alpha) of source `s` over destination `d`.
    #[inline]
    fn value(self, i: usize, s: [u8; 4], d: [u8; 4]) -> u8 {
        match self {
            BlendFactor::Zero => 0,
            BlendFactor::One => 255,
            BlendFactor::SrcColor => s[i],
            BlendFactor::OneMinusSrcColor => 255 - s[i],
            BlendFactor::SrcAlpha => s[3],
            BlendFactor::OneMinusSrcAlpha => 255 - s[3],
            BlendFactor::DstAlpha => d[3],
            BlendFactor::OneMinusDstAlpha => 255 - d[3],
            BlendFactor::DstColor => d[i],
            BlendFactor::OneMinusDstColor => 255 - d[i],
            BlendFactor::SrcAlphaSaturate => {
                if i == 3 {
                    255
                } else {
                    s[3].min(255 - d[3])
                }
            }
        }
    }
}

/// `glBlendFunc(src, dst)` with `GL_FUNC_ADD`, in llvmpipe's 8-bit arithmetic for an
/// RGBA8 target: per channel `out = min(255, mul(s, f_s) + mul(d, f_d))` with
/// `mul(p, q) = (pq + (pq >> 8) + 128) >> 8` (`lp_build_mul_norm`); `mul(p, 255) = p` and
/// `mul(p, 0) = 0` exactly, so ONE and ZERO factors are exact.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BlendFunc {
    /// The source factor.
    pub src: BlendFactor,
    /// The destination factor.
    pub dst: BlendFactor,
}

impl BlendFunc {
    /// `glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)`: [`blend_src_alpha`].
    pub const SRC_ALPHA: BlendFunc = BlendFunc {
        src: BlendFactor::SrcAlpha,
        dst: BlendFactor::OneMinusSrcAlpha,
    };

    /// Blends the 8-bit source `src` over the stored `dst`.
    ///
    /// ```
    /// use illume_raster::{BlendFactor, BlendFunc, blend_src_alpha};
    /// let add = BlendFunc { src: BlendFactor::One, dst: BlendFactor::One };
    /// assert_eq!(add.apply([200, 10, 0, 255], [100, 10, 0, 0]), [255, 20, 0, 255]);
    /// let (s, d) = ([255, 0, 0, 128], [0, 0, 255, 255]);
    /// assert_eq!(BlendFunc::SRC_ALPHA.apply(s, d), blend_src_alpha(s, d));
    /// ```
    #[inline]
    #[must_use]
    pub fn apply(self, src: [u8; 4], dst: [u8; 4]) -> [u8; 4] {
        if self == BlendFunc::SRC_ALPHA {
            return blend_src_alpha(src, dst);
        }
        core::array::from_fn(|i| {
            let fs = self.src.value(i, src, dst);
            let fd = self.dst.value(i, src, dst);
            (mul_norm(src[i], fs) + mul_norm(dst[i], fd)).min(255) as u8
        })
    }
}

/// llvmpipe's `lp_build_mul_norm` of two unorm8 values: `(pq + (pq >> 8) + 128) >> 8`.
#[inline]
fn mul_norm(p: u8, q: u8) -> u32 {
    let pq = u32::from(p) * u32::from(q);
    (pq + (pq >> 8) + 128) >> 8
}

/// Everything a draw call needs besides geometry and shader.
///
/// The per-fragment order is GL's: scissor, stencil test, depth test
/// ([`DepthFunc`] on 24-bit integers), stencil update, depth write, shading,
/// blending, colour write (under the colour mask).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DrawState {
    /// Which faces to discard (by the snapped area's sign, counter-clockwise = front).
    pub cull: CullFace,
    /// `GL_DEPTH_TEST` with [`Self::depth_func`]. When off, the depth test always passes
    /// and, as in GL, the depth buffer is never written.
    pub depth_test: bool,
    /// `glDepthFunc` (GL's default `GL_LESS`), used when `depth_test` is on.
    pub depth_func: DepthFunc,
    /// `glDepthMask`: write depth of fragments that pass (only with `depth_test` on).
    pub depth_write: bool,
    /// `glColorMask(r, g, b, a)`: which channels are written.
    pub color_mask: [bool; 4],
    /// `GL_BLEND` with its `glBlendFunc` ([`BlendFunc::SRC_ALPHA`] is [`blend_src_alpha`]);
    /// `None`: the colour replaces the stored one.
    pub blend: Option<BlendFunc>,
    /// `GL_STENCIL_TEST` and its state; `None`: disabled (the stencil buffer is untouched).
    pub stencil: Option<StencilState>,
    /// `GL_SCISSOR_TEST` rectangle; `None`: the whole framebuffer.
    pub scissor: Option<Rect>,
    /// `glViewport(x, y, width, height)` in framebuffer pixels (rows bottom-up); `None`:
    /// `(0, 0, W, H)`, the whole framebuffer. Window coordinates are Mesa's transform of
    /// it (f32): `x_w = x_ndc (width/2) + (width/2 + x)` and, in llvmpipe's y-down space
    /// where it snaps, `y_down = y_ndc (-height/2) + (H - (height/2 + y))`. The view
    /// volume is clipped as ever, so nothing is drawn outside the viewport but what
    /// rounding puts on its border; it cuts no fragments (pass it in [`Self::scissor`]).
    pub viewport: Option<[i32; 4]>,
    /// Not GL state but a `glClear` issued just before this draw: colour to this RGBA8
    /// value, depth to 1.0, stencil to 0, over the whole framebuffer (no scissor, no masks).
    ///
    /// The result is exactly [`crate::Framebuffer::clear_rgba8`] followed by the draw
    /// without it. [`crate::draw`] clears each band in the thread that draws it, just
    /// before its triangles, so a band is drawn while its cleared bytes are still in
    /// cache, and the frame takes one pass over memory less (llvmpipe bins its clears
    /// into tiles the same way). [`crate::reference::draw`], [`crate::draw_points`] and
    /// [`crate::draw_lines`] clear first; the per-triangle
    /// [`crate::reference::rasterize`] ignores it.
    pub clear_first: Option<[u8; 4]>,
}

impl DrawState {
    /// Whether any colour channel is written (`glColorMask` not all false).
    #[inline]
    #[must_use]
    pub fn writes_color(&self) -> bool {
        self.color_mask.iter().any(|&m| m)
    }
}

impl Default for DrawState {
    /// The scene defaults: no culling, depth test `GL_LESS` with writes, colour writes, no blending, no stencil, no scissor, the whole framebuffer as viewport, no clear.
    fn default() -> Self {
        DrawState {
            cull: CullFace::None,
            depth_test: true,
            depth_func: DepthFunc::Less,
            depth_write: true,
            color_mask: [true; 4],
            blend: None,
            stencil: None,
            scissor: None,
            viewport: None,
            clear_first: None,
        }
    }
}
