//! The buffers: the merged draws and the pending full clear resolved, `glClear`,
//! `glPixelStorei` and `glReadPixels`.

use super::*;

impl Context {
    /// Draws the merged draws waiting in the batch now.
    pub(super) fn flush_batch(&mut self) {
        if !self.merged.is_empty() {
            let (fb, batch) = (&mut self.fb, &mut self.merged);
            install(self.pool.as_ref(), || batch.flush(fb));
        }
    }

    /// Does the waiting draws and a pending full clear now, in that order (before anything
    /// reads or partly writes the buffers, or draws otherwise).
    pub(super) fn resolve_clear(&mut self) {
        self.flush_batch();
        if let Some(c) = self.pending_clear.take() {
            let fb = &mut self.fb;
            match &self.pool {
                Some(p) => p.install(|| fb.clear_rgba8(c)),
                None => fb.clear_rgba8(c),
            }
        }
    }

    /// `glClear(mask)`: a full clear of every buffer is kept pending (done by the next
    /// draw's threads); so is a full clear of colour and depth that leaves a stencil
    /// buffer known to be all 0 alone (`glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)`,
    /// what most programs call: the same buffers after it). Any other is done now.
    pub(super) fn clear_buffers(&mut self, mask: u32) {
        if !self.outside() {
            return;
        }
        if mask & !(COLOR_BUFFER_BIT | DEPTH_BUFFER_BIT | STENCIL_BUFFER_BIT | ACCUM_BUFFER_BIT)
            != 0
        {
            self.error(INVALID_VALUE);
            return;
        }
        let color = mask & COLOR_BUFFER_BIT != 0;
        let depth = mask & DEPTH_BUFFER_BIT != 0;
        let stencil = mask & STENCIL_BUFFER_BIT != 0;
        let c8 = illume_raster::rgba8(self.clear_color);
        let rect = self.scissor_rect();
        let whole = rect.is_none_or(|r| r.intersect(&self.fb.rect()) == self.fb.rect());
        // The stencil ends all 0 either way: cleared to 0 through a full write mask, or
        // left alone while the framebuffer knows it is all 0 and no draw waits (a
        // waiting draw may still write it).
        let stencil_zero = if stencil {
            self.clear_stencil & 0xFF == 0 && self.stencil.write_mask & 0xFF == 0xFF
        } else {
            self.merged.is_empty() && self.fb.stencil_known_zero()
        };
        let everything = color
            && depth
            && stencil_zero
            && whole
            && self.color_mask == [true; 4]
            && self.depth_mask
            && self.clear_depth == 1.0;
        if everything {
            self.pending_clear = Some(c8);
            return;
        }
        self.resolve_clear();
        // Mesa clears the depth with its quad when scissored, or when the stencil is
        // cleared with a partial write mask (it clears depth and stencil together).
        let quad = !whole || (stencil && self.stencil.write_mask & 0xFF != 0xFF);
        let rect = rect.unwrap_or(self.fb.rect());
        self.fb.clear_region(
            rect,
            color.then_some((c8, self.color_mask)),
            (depth && self.depth_mask).then(|| clear_depth24(self.clear_depth, quad)),
            stencil.then_some((self.clear_stencil as u8, self.stencil.write_mask as u8)),
        );
    }

    /// `glPixelStorei(pname, param)`: the pack and unpack alignments.
    pub(super) fn set_pixel_store(&mut self, pname: u32, param: i32) {
        if !self.outside() {
            return;
        }
        if !matches!(pname, PACK_ALIGNMENT | UNPACK_ALIGNMENT) {
            self.error(INVALID_ENUM);
            return;
        }
        if ![1, 2, 4, 8].contains(&param) {
            self.error(INVALID_VALUE);
            return;
        }
        if pname == PACK_ALIGNMENT {
            self.pack_alignment = param;
        } else {
            self.unpack_alignment = param;
        }
    }

    /// `glReadPixels` of RGBA or RGB bytes, or of DEPTH_COMPONENT as UNSIGNED_INT (native
    /// byte order, [`depth_uint`] of the 24-bit value), rows `PACK_ALIGNMENT`-aligned;
    /// pixels outside the framebuffer left as they are.
    #[allow(clippy::too_many_arguments)] // GL's arguments, as the call takes them
    pub(super) fn read_pixels_into(
        &mut self,
        x: i32,
        y: i32,
        width: i32,
        height: i32,
        format: u32,
        type_: u32,
        pixels: &mut [u8],
    ) {
        if !self.outside() {
            return;
        }
        let (bpp, depth) = match (format, type_) {
            (RGBA, UNSIGNED_BYTE) => (4, false),
            (RGB, UNSIGNED_BYTE) => (3, false),
            (DEPTH_COMPONENT, UNSIGNED_INT) => (4, true),
            _ => return self.error(INVALID_ENUM),
        };
        if width < 0 || height < 0 {
            return self.error(INVALID_VALUE);
        }
        let (w, h) = (width as usize, height as usize);
        if w == 0 || h == 0 {
            return;
        }
        let align = self.pack_alignment as usize;
        let row = w * bpp;
        let stride = row.div_ceil(align) * align;
        let need = stride * (h - 1) + row;
        if pixels.len() < need {
            return self.error(INVALID_VALUE);
        }
        self.resolve_clear();
        let (fw, fh) = (i64::from(self.fb.width()), i64::from(self.fb.height()));
        // The columns of the framebuffer the rows read: `c0..c1` of each output row.
        let c0 = (-i64::from(x)).clamp(0, w as i64) as usize;
        let c1 = (fw - i64::from(x)).clamp(0, w as i64) as usize;
        let fb = &self.fb;
        let read_row = |(r, out): (usize, &mut [u8])| {
            let gy = i64::from(y) + r as i64;
            if !(0..fh).contains(&gy) || c0 >= c1 {
                return;
            }
            let first = fb.row_start(gy as u32) + (i64::from(x) + c0 as i64) as usize;
            let (out, src) = (&mut out[..row], first..first + (c1 - c0));
            if depth {
                let dst = out[c0 * 4..c1 * 4].chunks_exact_mut(4);
                for (d, &z) in dst.zip(&fb.depth()[src]) {
                    d.copy_from_slice(&depth_uint(z).to_ne_bytes());
                }
            } else if bpp == 4 {
                out[c0 * 4..c1 * 4].copy_from_slice(fb.color()[src].as_flattened());
            } else {
                let dst = out[c0 * 3..c1 * 3].chunks_exact_mut(3);
                for (d, c) in dst.zip(&fb.color()[src]) {
                    d.copy_from_slice(&c[..3]);
                }
            }
        };
        // Rows on the context's threads, a few dozen to a task.
        install(self.pool.as_ref(), || {
            use rayon::prelude::*;
            pixels[..need]
                .par_chunks_mut(stride)
                .enumerate()
                .with_min_len(32)
                .for_each(read_row);
        });
    }
}

/// A 24-bit depth `d` as `glReadPixels` returns it in an UNSIGNED_INT: the bit
/// replication `(d << 8) | (d >> 16)` (Mesa's `Z24` to `uint` unpacking, measured equal
/// in illume-mesa's `depth_vs_mesa` test), so 0 stays 0 and `2^24 - 1` becomes
/// `2^32 - 1`, and `value >> 8` gives `d` back.
///
/// ```
/// # use illume_gl::depth_uint;
/// assert_eq!(depth_uint(0xFF_FFFF), u32::MAX);
/// assert_eq!(depth_uint(0x80_0000), 0x8000_0080);
/// ```
#[must_use]
pub fn depth_uint(d: u32) -> u32 {
    let d = d & 0xFF_FFFF;
    (d << 8) | (d >> 16)
}

/// The 24-bit value `glClear` writes for the clear depth `d` (in [0, 1], as
/// `glClearDepth` clamps it), as Mesa does it. A clear by llvmpipe's `clear`:
/// `round_half_even(d * 16777215)` in f64, 1.0 exactly `2^24 - 1` (`util_pack_z`:
/// `lrint(z * 0xffffff)` on the double). One by the state tracker's `quad` (scissored,
/// or with the stencil under a partial write mask): a fragment at `z_ndc = f32(2 d - 1)`,
/// so [`illume_raster::depth24`]`(fma(z_ndc, 0.5, 0.5))`. Measured equal to Mesa's in
/// illume-mesa's `depth_vs_mesa` test.
fn clear_depth24(d: f64, quad: bool) -> u32 {
    if quad {
        let z_ndc = (d * 2.0 - 1.0) as f32;
        return illume_raster::depth24(z_ndc.mul_add(0.5, 0.5));
    }
    if d >= 1.0 {
        0xFF_FFFF
    } else if d > 0.0 {
        (d * 16_777_215.0).round_ties_even() as u32
    } else {
        0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::api::draw_mesh;

    /// Two lit spheres (merged into one batch after the frame's clear), smooth, flat or
    /// Phong (`shading` 0, 1, 2: the last Phong draw waits alone), optionally scissored
    /// and stencilled.
    fn frame(gl: &mut Context, shading: usize, scissor: bool, stencil: bool) {
        gl.enable(LIGHTING);
        gl.enable(LIGHT0);
        gl.enable(DEPTH_TEST);
        gl.clear_color(0.1, 0.2, 0.3, 1.0);
        gl.clear(COLOR_BUFFER_BIT | DEPTH_BUFFER_BIT | STENCIL_BUFFER_BIT);
        gl.shade_model([SMOOTH, FLAT, ILLUME_PHONG][shading]);
        if scissor {
            gl.enable(SCISSOR_TEST);
            gl.scissor(3, 5, 40, 31);
        }
        if stencil {
            gl.enable(STENCIL_TEST);
            gl.stencil_func(ALWAYS, 3, 0xFF);
            gl.stencil_op(KEEP, KEEP, REPLACE);
        }
        let sphere = illume_mesh::sphere(0.7, 24, 12);
        gl.matrix_mode(MODELVIEW);
        gl.load_identity();
        gl.translatef(-0.3, 0.1, 0.0);
        draw_mesh(gl, &sphere);
        gl.translatef(0.6, -0.2, -0.1);
        draw_mesh(gl, &sphere);
    }

    /// `read_top_down` drawing the waiting draws and reading each band out in one pass
    /// gives the bytes of drawing them first and reading afterwards, and leaves the same
    /// framebuffer; also with a clear after the draws (then the draws are done first).
    #[test]
    fn reading_waiting_draws_band_by_band_is_drawing_then_reading() {
        for (w, h) in [(70, 50), (33, 97), (64, 64), (1, 1), (5, 200)] {
            for threads in [1, 2, 3] {
                for case in 0..12 {
                    let (shading, scissor, stencil) = (case % 3, case & 4 != 0, case & 8 != 0);
                    let mut a = Context::with_threads(w, h, Some(threads));
                    let mut b = Context::with_threads(w, h, Some(threads));
                    frame(&mut a, shading, scissor, stencil);
                    frame(&mut b, shading, scissor, stencil);
                    assert!(!a.merged.is_empty(), "the last draw waits");
                    let mut read = Vec::new();
                    a.read_top_down(&mut read);
                    assert!(a.merged.is_empty());
                    let mut expected = Vec::new();
                    b.framebuffer().read_top_down(&mut expected);
                    let what = format!("{w}x{h} on {threads} threads, case {case}");
                    assert_eq!(read, expected, "{what}");
                    assert!(a.framebuffer() == b.framebuffer(), "{what}");
                    // A full clear after the draws: drawn, cleared, then read.
                    frame(&mut a, shading, scissor, stencil);
                    a.clear(COLOR_BUFFER_BIT | DEPTH_BUFFER_BIT | STENCIL_BUFFER_BIT);
                    a.read_top_down(&mut read);
                    let clear = illume_raster::rgba8(Vec4::new(0.1, 0.2, 0.3, 1.0));
                    assert!(read.iter().all(|&p| p == clear), "{what}");
                }
            }
        }
    }

    /// `glReadPixels` row by row on the threads gives what reading pixel by pixel gives:
    /// every format, pack alignment and rectangle (partly or wholly outside the
    /// framebuffer, negative corners), the pixels outside left as they were.
    #[test]
    fn read_pixels_is_the_per_pixel_read() {
        let (w, h) = (37, 23);
        let mut gl = Context::with_threads(w, h, Some(2));
        frame(&mut gl, 0, false, true);
        let fb = gl.framebuffer().clone();
        let rects = [
            (0, 0, 37, 23),
            (5, 3, 10, 7),
            (-4, -2, 12, 9),
            (30, 18, 20, 20),
            (-50, 0, 10, 5),
            (0, 40, 5, 5),
            (36, 22, 1, 1),
            (-3, -3, 50, 40),
        ];
        for (format, bpp) in [(RGBA, 4), (RGB, 3), (DEPTH_COMPONENT, 4)] {
            let type_ = if format == DEPTH_COMPONENT {
                UNSIGNED_INT
            } else {
                UNSIGNED_BYTE
            };
            for align in [1, 2, 4, 8] {
                gl.pixel_storei(PACK_ALIGNMENT, align);
                for &(x, y, rw, rh) in &rects {
                    let row = rw as usize * bpp;
                    let stride = row.div_ceil(align as usize) * align as usize;
                    let len = stride * (rh as usize - 1) + row;
                    let mut expected = vec![0xAB; len];
                    for r in 0..rh {
                        for c in 0..rw {
                            let (gx, gy) = (x + c, y + r);
                            if gx < 0 || gy < 0 || gx >= w as i32 || gy >= h as i32 {
                                continue;
                            }
                            let i = (gy * w as i32 + gx) as usize;
                            let at = r as usize * stride + c as usize * bpp;
                            let out = &mut expected[at..at + bpp];
                            if format == DEPTH_COMPONENT {
                                out.copy_from_slice(&depth_uint(fb.depth()[i]).to_ne_bytes());
                            } else {
                                out.copy_from_slice(&fb.color()[i][..bpp]);
                            }
                        }
                    }
                    let mut got = vec![0xAB; len];
                    gl.read_pixels(x, y, rw, rh, format, type_, &mut got);
                    assert_eq!(gl.get_error(), NO_ERROR);
                    assert!(
                        got == expected,
                        "format {format:#x}, alignment {align}, rect {:?}",
                        (x, y, rw, rh)
                    );
                }
            }
        }
    }

    /// A context whose framebuffer is stored top row first gives every read the bytes of
    /// one stored bottom-up: `glReadPixels` in every format over rectangles in and out
    /// of the framebuffer, `read_top_down` (waiting draws read band by band), and its
    /// `exchange_frame` hands out that frame.
    #[test]
    fn a_top_down_context_reads_what_a_bottom_up_one_does() {
        for (w, h) in [(37, 23), (33, 97), (64, 64)] {
            for case in 0..12 {
                let (shading, scissor, stencil) = (case % 3, case & 4 != 0, case & 8 != 0);
                let what = format!("{w}x{h}, case {case}");
                let mut a = Context::with_threads(w, h, Some(2));
                let mut b = Context::with_threads_top_down(w, h, Some(2));
                assert!(b.framebuffer().is_top_down());
                frame(&mut a, shading, scissor, stencil);
                frame(&mut b, shading, scissor, stencil);
                a.pixel_storei(PACK_ALIGNMENT, 1);
                b.pixel_storei(PACK_ALIGNMENT, 1);
                for (format, type_, bpp) in [
                    (RGBA, UNSIGNED_BYTE, 4),
                    (RGB, UNSIGNED_BYTE, 3),
                    (DEPTH_COMPONENT, UNSIGNED_INT, 4),
                ] {
                    for (x, y, rw, rh) in
                        [(0, 0, w as i32, h as i32), (-3, 5, 20, 40), (4, -2, 9, 7)]
                    {
                        let len = (rw * rh) as usize * bpp;
                        let (mut pa, mut pb) = (vec![0xAB; len], vec![0xAB; len]);
                        a.read_pixels(x, y, rw, rh, format, type_, &mut pa);
                        b.read_pixels(x, y, rw, rh, format, type_, &mut pb);
                        assert!(
                            pa == pb,
                            "{what}: format {format:#x}, rect {:?}",
                            (x, y, rw, rh)
                        );
                    }
                }
                frame(&mut a, shading, scissor, stencil);
                frame(&mut b, shading, scissor, stencil);
                let (mut ra, mut rb) = (Vec::new(), Vec::new());
                a.read_top_down(&mut ra);
                b.read_top_down(&mut rb);
                assert_eq!(ra, rb, "{what}: read_top_down");
                let mut frame_b = Vec::new();
                b.exchange_frame(&mut frame_b);
                assert_eq!(frame_b, ra, "{what}: exchange_frame");
                assert_eq!(a.get_error(), NO_ERROR);
                assert_eq!(b.get_error(), NO_ERROR);
            }
        }
    }

    /// `glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)` waits for the next draw, as a
    /// clear of all three buffers does, while the stencil is known to be all 0, and gives
    /// the same buffers as clearing at once; over a stencil a draw has written (here one
    /// still waiting), it is done at once and the stencil is kept.
    #[test]
    fn a_colour_and_depth_clear_waits_while_the_stencil_is_zero() {
        let (w, h) = (41, 29);
        let mut a = Context::with_threads(w, h, Some(2));
        let mut b = Context::with_threads(w, h, Some(2));
        for gl in [&mut a, &mut b] {
            frame(gl, 0, false, false);
            gl.finish();
            gl.clear(COLOR_BUFFER_BIT | DEPTH_BUFFER_BIT);
        }
        assert!(
            a.pending_clear.is_some(),
            "the stencil is all 0: the clear waits"
        );
        // `b` clears now: a clear of part of the frame makes the waiting one happen.
        b.resolve_clear();
        assert!(b.pending_clear.is_none());
        for gl in [&mut a, &mut b] {
            frame(gl, 1, false, false);
        }
        assert!(a.framebuffer() == b.framebuffer());

        // A stencilled frame leaves 3 where the spheres are (the draws still waiting).
        frame(&mut a, 0, false, true);
        a.clear(COLOR_BUFFER_BIT | DEPTH_BUFFER_BIT);
        assert!(
            a.pending_clear.is_none(),
            "the stencil is not all 0: cleared at once"
        );
        let fb = a.framebuffer();
        assert!(fb.stencil().contains(&3), "the stencil is kept");
        let clear = illume_raster::rgba8(Vec4::new(0.1, 0.2, 0.3, 1.0));
        assert!(fb.color().iter().all(|&p| p == clear));
        assert!(fb.depth().iter().all(|&d| d == illume_raster::DEPTH_MAX));
    }
}
