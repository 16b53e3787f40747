//! The `raster` fuzz target's check, shared with its regression replay
//! (`tests/robustness/regressions.rs` includes this file with `#[path]`, so a saved
//! crash input is replayed through exactly this code). The rasterizer fed arbitrary triangles: any clip coordinates (every f32 bit pattern,
//! NaN, infinities, denormals), any indices (also out of range) and any draw state.
//!
//! Input layout (short input is padded with zeros):
//! - byte 0: width - 1 (mod 64), byte 1: height - 1 (mod 64);
//! - byte 2: state flags (bits 0-1 cull, 2 depth test, 3 depth write, 4 blend,
//!   5 stencil on, 6 scissor on, 7 a colour mask of red and alpha only); bytes 3-6: scissor
//!   x0, y0, x1, y1; byte 7: stencil function; byte 8: stencil operation (bits 0-2) and
//!   depth function (bits 3-5);
//! - byte 9: triangle count (mod 32), then 3 index bytes per triangle (mod vertices + 2,
//!   so some are out of range);
//! - the rest: vertices of 20 bytes each, clip x, y, z, w and a scalar varying, as
//!   little-endian f32 bit patterns.
//!
//! Every fragment must lie inside the framebuffer (and the scissor), with a finite depth.

use illume_math::Vec4;
use illume_raster::{
    Bins, BlendFunc, CullFace, DepthFunc, DrawState, Fragment, Framebuffer, Rect, StencilFunc,
    StencilOp, StencilState, Vertex, draw,
};

/// Decodes `data` (the layout above) into a framebuffer, a draw state and triangles,
/// draws them, and panics if a fragment lies outside the framebuffer or scissor or has a
/// non-finite depth.
pub(crate) fn check(data: &[u8]) {
    let byte = |i: usize| data.get(i).copied().unwrap_or(0);
    let (w, h) = (u32::from(byte(0) % 64) + 1, u32::from(byte(1) % 64) + 1);
    let flags = byte(2);
    let funcs = [
        StencilFunc::Never,
        StencilFunc::Less,
        StencilFunc::Equal,
        StencilFunc::Lequal,
        StencilFunc::Greater,
        StencilFunc::Notequal,
        StencilFunc::Gequal,
        StencilFunc::Always,
    ];
    let ops = [
        StencilOp::Keep,
        StencilOp::Zero,
        StencilOp::Replace,
        StencilOp::Incr,
        StencilOp::Decr,
        StencilOp::Invert,
        StencilOp::IncrWrap,
        StencilOp::DecrWrap,
    ];
    let op = ops[usize::from(byte(8) % 8)];
    let scissor = Rect::new(
        u32::from(byte(3)),
        u32::from(byte(4)),
        u32::from(byte(5)),
        u32::from(byte(6)),
    );
    let state = DrawState {
        cull: [
            CullFace::None,
            CullFace::Back,
            CullFace::Front,
            CullFace::None,
        ][usize::from(flags & 3)],
        depth_test: flags & 4 != 0,
        depth_write: flags & 8 != 0,
        depth_func: DepthFunc::ALL[usize::from(byte(8) >> 3 & 7)],
        color_mask: if flags & 128 != 0 {
            [true, false, false, true]
        } else {
            [true; 4]
        },
        blend: (flags & 16 != 0).then_some(BlendFunc::SRC_ALPHA),
        stencil: (flags & 32 != 0).then(|| StencilState {
            func: funcs[usize::from(byte(7) % 8)],
            reference: byte(7),
            value_mask: 0xFF,
            fail: op,
            depth_fail: op,
            depth_pass: op,
            write_mask: 0xFF,
        }),
        scissor: (flags & 64 != 0).then_some(scissor),
        // Off the origin, past the framebuffer, empty or mirrored.
        viewport: (byte(3) & 1 != 0).then(|| {
            let v = |b: u8| i32::from(b as i8);
            [v(byte(4)), v(byte(5)), v(byte(6)), v(byte(9))]
        }),
        clear_first: None,
    };
    let triangle_count = usize::from(byte(9) % 32);
    let vertex_bytes = data.get(10 + 3 * triangle_count..).unwrap_or(&[]);
    let vertices: Vec<Vertex<f32>> = vertex_bytes
        .chunks_exact(20)
        .map(|c| {
            let f =
                |k: usize| f32::from_le_bytes([c[4 * k], c[4 * k + 1], c[4 * k + 2], c[4 * k + 3]]);
            Vertex {
                clip: Vec4::new(f(0), f(1), f(2), f(3)),
                varying: f(4),
            }
        })
        .collect();
    let modulus = vertices.len() as u32 + 2;
    let triangles: Vec<[u32; 3]> = (0..triangle_count)
        .map(|t| [0, 1, 2].map(|k| u32::from(byte(10 + 3 * t + k)) % modulus))
        .collect();
    let mut fb = Framebuffer::new(w, h);
    let allowed = match state.scissor {
        Some(s) => s.intersect(&fb.rect()),
        None => fb.rect(),
    };
    let shader = |f: &Fragment<f32>| {
        assert!(
            f.x >= allowed.x0 && f.x < allowed.x1 && f.y >= allowed.y0 && f.y < allowed.y1,
            "fragment ({}, {}) outside {allowed:?}",
            f.x,
            f.y
        );
        // Depth may overshoot [0, 1] by rounding at clipped edges (depth24 clamps it, as
        // GL's conversion does) but must be a number: a NaN would pass every depth test.
        assert!(f.z.is_finite(), "depth {}", f.z);
        Vec4::new(f.varying, 0.5, 0.25, 0.5)
    };
    draw(
        &mut fb,
        &state,
        &vertices,
        &triangles,
        &shader,
        &mut Bins::default(),
    );
}
