//! A triangle rasterizer with llvmpipe's exact coverage rules. It knows nothing of lighting.

/// Which faces `glCullFace` discards (front faces wind counter-clockwise in window coordinates).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum CullFace {
    /// `GL_CULL_FACE` disabled.
    #[default]
    None,
    /// `GL_BACK`.
    Back,
    /// `GL_FRONT`.
    Front,
}
