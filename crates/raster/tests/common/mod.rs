//! Helpers shared by the integration tests.
#![allow(dead_code, unreachable_pub)]

use illume_math::Vec4;
use illume_raster::reference::draw;
use illume_raster::{DrawState, Framebuffer, StencilFunc, StencilOp, StencilState, Vertex};

/// Clip coordinates (w = 1) of the window point `(x, y)` in a `w` x `h` framebuffer.
///
/// Exact for dyadic inputs when `w` and `h` are powers of two.
pub fn win(fb_w: u32, fb_h: u32, x: f32, y: f32, z_ndc: f32) -> Vec4 {
    let (hw, hh) = (fb_w as f32 / 2.0, fb_h as f32 / 2.0);
    Vec4::new((x - hw) / hw, (y - hh) / hh, z_ndc, 1.0)
}

/// Vertices with no varying from window points.
pub fn verts(fb_w: u32, fb_h: u32, pts: &[(f32, f32)]) -> Vec<Vertex<()>> {
    pts.iter()
        .map(|&(x, y)| Vertex {
            clip: win(fb_w, fb_h, x, y, 0.0),
            varying: (),
        })
        .collect()
}

/// A state that counts fragments in the stencil buffer (IncrWrap), no depth test.
pub fn counting() -> DrawState {
    DrawState {
        depth_test: false,
        depth_write: false,
        color_mask: [false; 4],
        stencil: Some(StencilState {
            func: StencilFunc::Always,
            depth_pass: StencilOp::IncrWrap,
            ..StencilState::default()
        }),
        ..DrawState::default()
    }
}

/// The set of covered pixels (stencil counts) after drawing `tris` with [`counting`].
pub fn coverage<V: illume_raster::Varying>(
    fb_w: u32,
    fb_h: u32,
    vertices: &[Vertex<V>],
    tris: &[[u32; 3]],
) -> Framebuffer {
    let mut fb = Framebuffer::new(fb_w, fb_h);
    draw(&mut fb, &counting(), vertices, tris, |_| Vec4::ONE);
    fb
}

/// Whether pixel (x, y) was covered by the drawing.
pub fn covered(fb: &Framebuffer, x: u32, y: u32) -> bool {
    fb.stencil_at(x, y).unwrap_or(0) > 0
}

/// Number of covered pixels.
pub fn count(fb: &Framebuffer) -> usize {
    fb.stencil().iter().filter(|&&s| s > 0).count()
}
