//! The lane forms of the per-pixel work: the attribute planes evaluated for a run or a
//! block of pixels, depth and colour conversion, and the stencil and depth tests of a
//! lane group, each the per-pixel rule's bits lane by lane.

// Lane loops index several arrays in lockstep, which is what vectorises.
#![allow(clippy::needless_range_loop)]

use illume_math::lanes::{F32s, I32s, LANES, Lane, U32s, clamp01};

use super::setup::SetupTriangle;
use crate::framebuffer::Target;
use crate::{DepthFunc, DrawState, StencilFunc, StencilOp, StencilState};

/// The planes of one triangle on one row: llvmpipe's row of the z plane, and the `q`
/// planes' `c + b dy`, then `+ a dx` per pixel.
#[derive(Clone, Copy)]
pub(crate) struct RowPlanes {
    /// The top-down row `H - 1 - y` ([`super::setup::ZPlane`]).
    row: f32,
    q: [f32; 3],
}

/// z, `q_i` and `1 / sum q` for [`LANES`] consecutive pixels, in SIMD registers.
pub(crate) struct Lanes {
    pub(crate) z: F32s,
    pub(crate) depth: U32s,
    pub(crate) q: [F32s; 3],
    pub(crate) inv: F32s,
}

impl RowPlanes {
    #[inline(always)]
    pub(crate) fn new<V>(tri: &SetupTriangle<V>, y: u32) -> Self {
        let dy = (y as f32 + 0.5) - tri.oy;
        let p = &tri.planes;
        RowPlanes {
            // Exact: both are integers below 2^24.
            row: tri.top - y as f32,
            q: [
                p.q[0][0] + p.q[0][2] * dy,
                p.q[1][0] + p.q[1][2] * dy,
                p.q[2][0] + p.q[2][2] * dy,
            ],
        }
    }

    /// z, `q` and `1 / ((q0 + q1) + q2)` at the centre of pixel `x` of the row.
    #[inline(always)]
    pub(crate) fn at<V>(&self, tri: &SetupTriangle<V>, x: u32) -> (f32, [f32; 3], f32) {
        let dx = (x as f32 + 0.5) - tri.ox;
        let p = &tri.planes;
        let q = [
            self.q[0] + p.q[0][1] * dx,
            self.q[1] + p.q[1][1] * dx,
            self.q[2] + p.q[2][1] * dx,
        ];
        (p.z.at(x as f32, self.row), q, 1.0 / (q[0] + q[1] + q[2]))
    }

    /// [`Self::at`] for the pixels `x..x + LANES`, the same arithmetic in [`F32s`] lanes.
    #[inline(always)]
    pub(crate) fn lanes<V>(&self, tri: &SetupTriangle<V>, x: u32) -> Lanes {
        let p = &tri.planes;
        // x + k is exact in f32 (x < 2^24), as in `at`.
        let col = F32s::splat(x as f32) + STEPS;
        let dx = (col + F32s::splat(0.5)) - F32s::splat(tri.ox);
        let z = z_lanes(tri, col, F32s::splat(self.row));
        let q = [
            F32s::splat(self.q[0]) + F32s::splat(p.q[0][1]) * dx,
            F32s::splat(self.q[1]) + F32s::splat(p.q[1][1]) * dx,
            F32s::splat(self.q[2]) + F32s::splat(p.q[2][1]) * dx,
        ];
        let inv = F32s::ONE / (q[0] + q[1] + q[2]);
        Lanes {
            z,
            depth: depth24_lanes(z),
            q,
            inv,
        }
    }
}

/// The side of the square blocks small triangles are shaded in: `BLOCK * BLOCK == LANES`.
pub(crate) const BLOCK: usize = 4;

const _: () = assert!(BLOCK * BLOCK == LANES);

/// `k % BLOCK` in lane `k` (the column in a block).
pub(crate) const BLOCK_DX: F32s = F32s::from_array([
    0.0, 1.0, 2.0, 3.0, 0.0, 1.0, 2.0, 3.0, 0.0, 1.0, 2.0, 3.0, 0.0, 1.0, 2.0, 3.0,
]);

/// `k / BLOCK` in lane `k` (the row in a block).
pub(crate) const BLOCK_DY: F32s = F32s::from_array([
    0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0, 2.0, 2.0, 2.0, 2.0, 3.0, 3.0, 3.0, 3.0,
]);

/// [`RowPlanes::lanes`] for the block of pixels `(x + k % BLOCK, y + k / BLOCK)`: per lane
/// the same operations in the same order (`(c + b dy) + a dx`, and z's two FMAs), so each
/// pixel gets the bits the row form gives it.
#[inline(always)]
pub(crate) fn block_lanes<V>(tri: &SetupTriangle<V>, x: u32, y: u32) -> Lanes {
    let p = &tri.planes;
    // x + col, y + row and top - (y + row) are exact in f32 (all below 2^24).
    let col = F32s::splat(x as f32) + BLOCK_DX;
    let gl_row = F32s::splat(y as f32) + BLOCK_DY;
    let dx = (col + F32s::splat(0.5)) - F32s::splat(tri.ox);
    let dy = (gl_row + F32s::splat(0.5)) - F32s::splat(tri.oy);
    let plane =
        |c: &[f32; 3]| (F32s::splat(c[0]) + F32s::splat(c[2]) * dy) + F32s::splat(c[1]) * dx;
    let z = z_lanes(tri, col, F32s::splat(tri.top) - gl_row);
    let q = [plane(&p.q[0]), plane(&p.q[1]), plane(&p.q[2])];
    let inv = F32s::ONE / (q[0] + q[1] + q[2]);
    Lanes {
        z,
        depth: depth24_lanes(z),
        q,
        inv,
    }
}

/// [`super::setup::ZPlane::at`] in lanes: `fma(dady, row, fma(dadx, col, a0))` per lane.
#[inline(always)]
fn z_lanes<V>(tri: &SetupTriangle<V>, col: F32s, row: F32s) -> F32s {
    let z = &tri.planes.z;
    let inner = fma_lanes(F32s::splat(z.dadx), col, F32s::splat(z.a0));
    fma_lanes(F32s::splat(z.dady), row, inner)
}

/// `a b + c` rounded once per lane (`f32::mul_add` lane by lane): one fused instruction
/// where the target has FMA (wide's `mul_add` fuses there), else lane by lane in
/// software, so the bits never depend on the target.
#[inline(always)]
pub(crate) fn fma_lanes(a: F32s, b: F32s, c: F32s) -> F32s {
    #[cfg(any(
        all(target_arch = "x86_64", target_feature = "fma"),
        all(target_arch = "aarch64", target_feature = "neon")
    ))]
    {
        a.mul_add(b, c)
    }
    #[cfg(not(any(
        all(target_arch = "x86_64", target_feature = "fma"),
        all(target_arch = "aarch64", target_feature = "neon")
    )))]
    {
        let (a, b, c) = (a.to_array(), b.to_array(), c.to_array());
        F32s::from_array(std::array::from_fn(|k| a[k].mul_add(b[k], c[k])))
    }
}

/// `0, 1, ..., LANES - 1`: the column offsets of a lane group.
pub(crate) const STEPS: F32s = F32s::from_array([
    0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0, 13.0, 14.0, 15.0,
]);

/// [`depth24`] in lanes: the same clamp (NaN to 0), product and round-half-even.
#[inline(always)]
pub(crate) fn depth24_lanes(z: F32s) -> U32s {
    let c = clamp01(z) * F32s::splat(16_777_215.0);
    // `round_half_even_unit`: below 2^23 the magic sum rounds; above, c is an integer.
    let magic = F32s::splat(8_388_608.0);
    let r = c.simd_lt(magic).select((c + magic) - magic, c);
    // 0 <= r <= 2^24 - 1 is an integer (never NaN): the plain conversion is exact.
    r.fast_trunc_int().cast_unsigned()
}

/// [`rgba8`] of [`LANES`] colours given channel by channel (the same bytes, computed per channel in lanes).
///
/// Each channel's byte is the low byte of `clamp(v) 255 + 2^23` (see [`rgba8`]); the four
/// bytes of a lane are assembled with shifts into a `u32` (little-endian `[r, g, b, a]`).
#[inline(always)]
pub(crate) fn rgba8_lanes(c: &[Lane; 4]) -> U32s {
    let magic = F32s::splat(8_388_608.0); // 2^23, as in `rgba8`
    let byte = |i: usize| {
        let v = clamp01(F32s::from_array(c[i]));
        (v * F32s::splat(255.0) + magic).to_bits() & U32s::splat(0xff)
    };
    byte(0) | (byte(1) << 8) | (byte(2) << 16) | (byte(3) << 24)
}

/// [`crate::blend_src_alpha`] of [`LANES`] source and destination colours (little-endian
/// `[r, g, b, a]` in each `u32`), in lanes: per channel
/// `min(255, mul(s, a) + mul(d, 255 - a))` with `mul(p, q) = (pq + (pq >> 8) + 128) >> 8`,
/// the same bytes.
#[inline(always)]
pub(crate) fn blend_src_alpha_lanes(src: U32s, dst: U32s) -> U32s {
    let byte = U32s::splat(0xff);
    let a = src >> 24;
    let inv = byte - a;
    let mul = |p: U32s, q: U32s| -> U32s {
        let pq = p * q;
        (pq + (pq >> 8) + U32s::splat(128)) >> 8
    };
    let mut out = U32s::ZERO;
    for shift in [0, 8, 16, 24] {
        let (s, d) = ((src >> shift) & byte, (dst >> shift) & byte);
        out |= (mul(s, a) + mul(d, inv)).min(byte) << shift;
    }
    out
}

/// [`tests`] for the covered lanes of a group (`covered`: all-ones lanes), in lanes: lane
/// `k` is pixel `target.up(start, k / COLS) + k % COLS`, only the first `rows` rows exist.
/// The same stencil and depth updates as [`tests`] pixel by pixel (lanes not covered are
/// left alone); returns the all-ones mask of the lanes that passed.
#[inline(always)]
pub(crate) fn tests_lanes<const FAST: bool, const COLS: usize>(
    target: &mut Target<'_>,
    start: usize,
    rows: usize,
    covered: I32s,
    depth: U32s,
    state: &DrawState,
) -> I32s {
    // Depths are below 2^24, so signed comparisons are the unsigned ones.
    let new = depth.cast_signed();
    let depth_test = FAST || state.depth_test;
    let depth_write = FAST || (state.depth_test && state.depth_write);
    let old = if depth_test {
        let mut old = [0u32; LANES];
        for (r, o) in old.chunks_exact_mut(COLS).enumerate().take(rows) {
            let i = target.up(start, r);
            o.copy_from_slice(&target.depth[i..][..COLS]);
        }
        U32s::from_array(old).cast_signed()
    } else {
        I32s::ZERO
    };
    let depth_pass = if depth_test {
        let not = |m: I32s| m ^ I32s::splat(-1);
        match if FAST {
            DepthFunc::Less
        } else {
            state.depth_func
        } {
            DepthFunc::Never => I32s::ZERO,
            DepthFunc::Less => new.simd_lt(old),
            DepthFunc::Equal => new.simd_eq(old),
            DepthFunc::Lequal => not(new.simd_gt(old)),
            DepthFunc::Greater => new.simd_gt(old),
            DepthFunc::Notequal => not(new.simd_eq(old)),
            DepthFunc::Gequal => not(new.simd_lt(old)),
            DepthFunc::Always => I32s::splat(-1),
        }
    } else {
        I32s::splat(-1)
    };
    let pass = match (FAST, &state.stencil) {
        (false, Some(st)) => {
            let mut s = [0i32; LANES];
            for (r, o) in s.chunks_exact_mut(COLS).enumerate().take(rows) {
                let i = target.up(start, r);
                for (o, v) in o.iter_mut().zip(&target.stencil[i..][..COLS]) {
                    *o = i32::from(*v);
                }
            }
            let s = I32s::from_array(s);
            let stencil_pass = stencil_passes_lanes(st.func, st.reference, st.value_mask, s);
            let updated = stencil_pass.select(
                depth_pass.select(
                    stencil_update_lanes(st, st.depth_pass, s),
                    stencil_update_lanes(st, st.depth_fail, s),
                ),
                stencil_update_lanes(st, st.fail, s),
            );
            let out = covered.select(updated, s).to_array();
            for (r, o) in out.chunks_exact(COLS).enumerate().take(rows) {
                let i = target.up(start, r);
                for (v, o) in target.stencil[i..][..COLS].iter_mut().zip(o) {
                    // 0..=255 by construction.
                    *v = *o as u8;
                }
            }
            covered & stencil_pass & depth_pass
        }
        _ => covered & depth_pass,
    };
    if depth_write {
        // The fast state's depth test is `GL_LESS`, so the row written back is
        // `min(new, old)` where covered; a minimum rather than a select of `old` (see
        // `merge`).
        let out = if FAST {
            covered.select(new, I32s::splat(i32::MAX)).min(old)
        } else {
            bit_select(pass, new, old)
        }
        .cast_unsigned()
        .to_array();
        for (r, o) in out.chunks_exact(COLS).enumerate().take(rows) {
            let i = target.up(start, r);
            target.depth[i..][..COLS].copy_from_slice(o);
        }
    }
    pass
}

/// `mask ? t : f` per lane for a mask of all-ones or all-zeros lanes, as bit operations:
/// `(t & mask) | (f & !mask)`, one `vpternlogd` with AVX-512 (`select` on 32-bit integer
/// lanes blends bytes there, and turns the mask into a byte mask first).
#[inline(always)]
pub(crate) fn bit_select(mask: I32s, t: I32s, f: I32s) -> I32s {
    (t & mask) | (f & (mask ^ I32s::splat(-1)))
}

/// `mask ? t : f` per lane, as [`bit_select`], written `f ^ ((f ^ t) & mask)` for a row
/// `f` loaded from where the result is stored back.
///
/// Not a select there: LLVM 22 turns the store of `select(mask, t, load p)` to `p` into
/// a masked store (`vpmaskmovd`), which AMD's Zen 1-3 run as microcode
/// (llvm-project#213195, fixed in LLVM 23); this form stays a plain load and store (the
/// colour rows of a lane group; the fast depth rows are a minimum, [`tests_lanes`]).
/// On this Zen 3 machine the masked stores took a third of the raster loop's samples;
/// without them eight-lights' and gouraud-3lights' frames are a quarter shorter.
#[inline(always)]
pub(crate) fn merge(mask: I32s, t: I32s, f: I32s) -> I32s {
    f ^ ((f ^ t) & mask)
}

/// [`StencilFunc::passes`] in lanes (stencil values `0..=255`): all-ones where it passes.
#[inline(always)]
pub(crate) fn stencil_passes_lanes(func: StencilFunc, reference: u8, mask: u8, s: I32s) -> I32s {
    let r = I32s::splat(i32::from(reference & mask));
    let s = s & I32s::splat(i32::from(mask));
    let not = |m: I32s| m ^ I32s::splat(-1);
    match func {
        StencilFunc::Never => I32s::ZERO,
        StencilFunc::Less => r.simd_lt(s),
        StencilFunc::Lequal => not(r.simd_gt(s)),
        StencilFunc::Greater => r.simd_gt(s),
        StencilFunc::Gequal => not(r.simd_lt(s)),
        StencilFunc::Equal => r.simd_eq(s),
        StencilFunc::Notequal => not(r.simd_eq(s)),
        StencilFunc::Always => I32s::splat(-1),
    }
}

/// [`StencilState::update`] in lanes (stencil values `0..=255`).
#[inline(always)]
pub(crate) fn stencil_update_lanes(st: &StencilState, op: StencilOp, s: I32s) -> I32s {
    let byte = I32s::splat(0xff);
    let one = I32s::splat(1);
    let v = match op {
        StencilOp::Keep => s,
        StencilOp::Zero => I32s::ZERO,
        StencilOp::Replace => I32s::splat(i32::from(st.reference)),
        StencilOp::Incr => (s + one).min(byte),
        StencilOp::IncrWrap => (s + one) & byte,
        StencilOp::Decr => (s - one).max(I32s::ZERO),
        StencilOp::DecrWrap => (s - one) & byte,
        StencilOp::Invert => s ^ byte,
    };
    let wm = i32::from(st.write_mask);
    (s & I32s::splat(!wm & 0xff)) | (v & I32s::splat(wm))
}
