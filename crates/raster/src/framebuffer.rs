//! The framebuffer: RGBA8 colour, 24-bit depth and 8-bit stencil, rows bottom-up as in GL
//! (or top-down, as an image is, for a frame handed out without a copy).

use illume_math::Vec4;

mod fill;
mod target;

use fill::fill_fast;

pub use target::Target;
pub(crate) use target::row_up;

/// The largest framebuffer width or height accepted (llvmpipe's own limit is 16384).
///
/// It bounds the snapped coordinates to 2^23 and so every edge-function
/// product to well under 2^63.
pub const MAX_DIMENSION: u32 = 16384;

/// The cleared (farthest) 24-bit depth value, `2^24 - 1`: depth 1.0.
#[doc(alias = "GL_DEPTH_CLEAR_VALUE")]
pub const DEPTH_MAX: u32 = 0x00FF_FFFF;

/// `round_half_even(x)` for `0 <= x <= 2^24` without a library call: `(x + 2^23) - 2^23` below `2^23`, else `x`.
///
/// In `[2^23, 2^24)` the f32 spacing is 1 and the representable numbers with an
/// even significand are the even integers, so the IEEE round-to-nearest-even
/// addition rounds `x` exactly as `round_ties_even` does (llvmpipe's "magic
/// bias"); from `2^23` on every f32 is already an integer. Equal to
/// `x.round_ties_even()` on the whole range (tested); SSE2 has no rounding
/// instruction, so `round_ties_even` costs a call to `rintf` per use.
///
/// ```
/// use illume_raster::round_half_even_unit;
/// assert_eq!(round_half_even_unit(2.5), 2.0);
/// assert_eq!(round_half_even_unit(3.5), 4.0);
/// assert_eq!(round_half_even_unit(16_777_215.0), 16_777_215.0);
/// ```
#[inline(always)]
#[must_use]
pub fn round_half_even_unit(x: f32) -> f32 {
    const MAGIC: f32 = 8_388_608.0; // 2^23
    if x < MAGIC { (x + MAGIC) - MAGIC } else { x }
}

/// A float colour component to 8 bits: `round_half_even(clamp(c, 0, 1) * 255)` in f32; NaN gives 0.
///
/// This is llvmpipe's conversion (its "magic bias" trick equals this exactly).
///
/// ```
/// use illume_raster::unorm8;
/// assert_eq!(unorm8(0.5), 128); // 127.5 rounds to even
/// assert_eq!(unorm8(1.5 / 255.0), 2);
/// assert_eq!(unorm8(f32::NAN), 0);
/// assert_eq!(unorm8(-3.0), 0);
/// assert_eq!(unorm8(f32::INFINITY), 255);
/// ```
#[inline]
#[must_use]
pub fn unorm8(c: f32) -> u8 {
    // The clamp keeps the product in 0..=255, so the cast is exact.
    round_half_even_unit(clamp_unit(c) * 255.0) as u8
}

/// `clamp(v, 0, 1)` with NaN to 0, without a branch: comparisons with NaN are false, so
/// NaN takes the 0 arm (SSE's `maxss`/`minss` operand order).
#[inline(always)]
fn clamp_unit(v: f32) -> f32 {
    let v = if v > 0.0 { v } else { 0.0 };
    if v < 1.0 { v } else { 1.0 }
}

/// A float RGBA colour to 8 bits per channel with [`unorm8`].
///
/// Computed as llvmpipe does, without a float-to-integer conversion: for
/// `0 <= v <= 255`, `v + 2^23` rounds `v` to the nearest integer, ties to even,
/// and that integer is the low byte of the sum's bit pattern
/// (`0x4B00_0000 + round_half_even(v)`). The same bytes as [`unorm8`] (tested).
#[inline]
#[must_use]
pub fn rgba8(c: Vec4) -> [u8; 4] {
    const MAGIC: f32 = 8_388_608.0; // 2^23
    #[inline(always)]
    fn one(v: f32) -> u8 {
        (clamp_unit(v) * 255.0 + MAGIC).to_bits() as u8
    }
    [one(c.x), one(c.y), one(c.z), one(c.w)]
}

/// A window depth to the 24-bit depth buffer: `round_half_even(clamp(z, 0, 1) * 16777215)` in f32; NaN gives 0.
///
/// The f32 product is llvmpipe's (`float * 0xffffff`, then round to nearest even).
///
/// ```
/// use illume_raster::depth24;
/// assert_eq!(depth24(1.0), 0xFF_FFFF);
/// assert_eq!(depth24(0.0), 0);
/// assert_eq!(depth24(0.5), 8_388_608); // 8388607.5 rounds to even
/// ```
#[inline]
#[must_use]
pub fn depth24(z: f32) -> u32 {
    // The clamp keeps the product in 0..=2^24 - 1, so the cast is exact.
    round_half_even_unit(clamp_unit(z) * 16_777_215.0) as u32
}

/// A half-open rectangle of pixels `[x0, x1) x [y0, y1)` in GL window coordinates (origin bottom-left, y up).
///
/// Used for scissor rectangles and render tiles.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub struct Rect {
    /// First column.
    pub x0: u32,
    /// First row (bottom).
    pub y0: u32,
    /// One past the last column.
    pub x1: u32,
    /// One past the last row.
    pub y1: u32,
}

impl Rect {
    /// The rectangle `[x0, x1) x [y0, y1)`.
    #[must_use]
    pub const fn new(x0: u32, y0: u32, x1: u32, y1: u32) -> Self {
        Rect { x0, y0, x1, y1 }
    }

    /// The whole of a `width` x `height` framebuffer: `[0, width) x [0, height)`.
    #[must_use]
    pub const fn full(width: u32, height: u32) -> Self {
        Rect::new(0, 0, width, height)
    }

    /// True when the rectangle holds no pixel (`x0 >= x1` or `y0 >= y1`).
    #[must_use]
    pub const fn is_empty(&self) -> bool {
        self.x0 >= self.x1 || self.y0 >= self.y1
    }

    /// The common part of two rectangles (possibly empty).
    #[inline]
    #[must_use]
    pub fn intersect(&self, other: &Rect) -> Rect {
        Rect::new(
            self.x0.max(other.x0),
            self.y0.max(other.y0),
            self.x1.min(other.x1),
            self.y1.min(other.y1),
        )
    }

    /// The `size` x `size` tiles covering `self`, row by row from the bottom (the last ones clipped to `self`).
    ///
    /// A `size` of 0 is taken as 1.
    ///
    /// ```
    /// use illume_raster::Rect;
    /// let tiles: Vec<Rect> = Rect::full(100, 70).tiles(64).collect();
    /// assert_eq!(tiles, vec![
    ///     Rect::new(0, 0, 64, 64), Rect::new(64, 0, 100, 64),
    ///     Rect::new(0, 64, 64, 70), Rect::new(64, 64, 100, 70),
    /// ]);
    /// ```
    pub fn tiles(&self, size: u32) -> impl Iterator<Item = Rect> + '_ {
        let size = size.max(1);
        let r = *self;
        let (rows, cols) = if r.is_empty() {
            (0, 0)
        } else {
            ((r.y1 - r.y0).div_ceil(size), (r.x1 - r.x0).div_ceil(size))
        };
        (0..rows).flat_map(move |j| {
            (0..cols).map(move |i| {
                let x0 = r.x0 + i * size;
                let y0 = r.y0 + j * size;
                Rect::new(x0, y0, (x0 + size).min(r.x1), (y0 + size).min(r.y1))
            })
        })
    }
}

/// Colour (RGBA8), depth (24-bit values in a `u32`) and stencil (`u8`) buffers.
///
/// Pixel `(x, y)` is GL's window pixel: row 0 is the bottom row. Rows are stored
/// bottom-up (index `y * width + x`), as GL does, or, in a framebuffer made by
/// [`Self::new_top_down`], top-down (index `(height - 1 - y) * width + x`), as an image
/// is, so that its colour buffer can be handed out as the image
/// ([`Self::exchange_color`]) instead of copied. [`Self::row_start`] says where a row is;
/// the pixels drawn are the same either way (tested).
#[derive(Clone, Debug)]
pub struct Framebuffer {
    width: u32,
    height: u32,
    /// Rows stored top row first.
    top_down: bool,
    color: Vec<[u8; 4]>,
    depth: Vec<u32>,
    stencil: Vec<u8>,
    /// Every stencil value is known to be 0 (nothing wrote it since it was cleared), so a
    /// clear need not write it again: 2 of the 18 MB of a 1080p clear. Not part of the
    /// value (`==` ignores it).
    stencil_zero: bool,
}

impl PartialEq for Framebuffer {
    fn eq(&self, other: &Self) -> bool {
        self.width == other.width
            && self.height == other.height
            && self.top_down == other.top_down
            && self.color == other.color
            && self.depth == other.depth
            && self.stencil == other.stencil
    }
}

impl Eq for Framebuffer {}

impl Framebuffer {
    /// A `width` x `height` framebuffer cleared to black (0,0,0,0), depth 1.0 ([`DEPTH_MAX`]), stencil 0.
    ///
    /// # Panics
    /// When `width` or `height` exceeds [`MAX_DIMENSION`].
    #[must_use]
    pub fn new(width: u32, height: u32) -> Self {
        assert!(
            width <= MAX_DIMENSION && height <= MAX_DIMENSION,
            "framebuffer {width}x{height} exceeds {MAX_DIMENSION}"
        );
        let n = width as usize * height as usize;
        Framebuffer {
            width,
            height,
            top_down: false,
            color: vec![[0; 4]; n],
            depth: vec![DEPTH_MAX; n],
            stencil: vec![0; n],
            stencil_zero: true,
        }
    }

    /// [`Self::new`] with its rows stored top row first: GL row `y` at index
    /// `(height - 1 - y) * width`, so that [`Self::color`] is the frame in image order
    /// and [`Self::exchange_color`] hands it out without a copy.
    ///
    /// ```
    /// use illume_raster::Framebuffer;
    /// let mut fb = Framebuffer::new_top_down(2, 3);
    /// fb.clear_region(illume_raster::Rect::new(0, 2, 1, 3), Some(([9; 4], [true; 4])), None, None);
    /// assert_eq!(fb.color_at(0, 2), Some([9; 4]));
    /// assert_eq!((fb.row_start(2), fb.color()[0]), (0, [9; 4]), "GL's top row comes first");
    /// ```
    ///
    /// # Panics
    /// When `width` or `height` exceeds [`MAX_DIMENSION`].
    #[must_use]
    pub fn new_top_down(width: u32, height: u32) -> Self {
        Framebuffer {
            top_down: true,
            ..Framebuffer::new(width, height)
        }
    }

    /// Whether rows are stored top row first ([`Self::new_top_down`]).
    #[must_use]
    pub fn is_top_down(&self) -> bool {
        self.top_down
    }

    /// The index in [`Self::color`], [`Self::depth`] and [`Self::stencil`] of pixel
    /// `(0, y)`: `y * width`, or `(height - 1 - y) * width` when top-down (`y` below
    /// the height; a row's pixels follow left to right).
    #[must_use]
    pub fn row_start(&self, y: u32) -> usize {
        let row = if self.top_down {
            self.height - 1 - y
        } else {
            y
        };
        row as usize * self.width as usize
    }

    /// Exchanges the colour buffer with `pixels`, rows in this framebuffer's storage
    /// order ([`Self::row_start`]), without copying: `pixels` is first resized to
    /// `width * height` (new pixels `[0; 4]`). On a top-down framebuffer, `pixels` then
    /// holds the frame in image order; exchanging again with the same vector restores
    /// the buffer.
    ///
    /// ```
    /// use illume_math::Vec4;
    /// use illume_raster::Framebuffer;
    /// let mut fb = Framebuffer::new_top_down(2, 2);
    /// fb.clear(Vec4::ONE);
    /// let mut image = Vec::new();
    /// fb.exchange_color(&mut image);
    /// assert_eq!(image, [[255; 4]; 4]);
    /// assert_eq!(fb.color(), [[0; 4]; 4]);
    /// fb.exchange_color(&mut image);
    /// assert_eq!(fb.color_at(1, 1), Some([255; 4]));
    /// ```
    pub fn exchange_color(&mut self, pixels: &mut Vec<[u8; 4]>) {
        pixels.resize(self.color.len(), [0; 4]);
        std::mem::swap(&mut self.color, pixels);
    }

    /// Width in pixels.
    #[must_use]
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height in pixels.
    #[must_use]
    pub fn height(&self) -> u32 {
        self.height
    }

    /// `[0, width) x [0, height)`.
    #[must_use]
    pub fn rect(&self) -> Rect {
        Rect::full(self.width, self.height)
    }

    /// `glClear` of all three buffers: colour to [`rgba8`]`(color)`, depth to 1.0, stencil to 0.
    #[doc(alias = "glClear")]
    pub fn clear(&mut self, color: Vec4) {
        self.clear_rgba8(rgba8(color));
    }

    /// [`Self::clear`] to the RGBA8 colour `c`, in chunks over rayon's threads (a 1080p
    /// clear writes 18 MB). See [`crate::DrawState::clear_first`] for a clear fused into a draw.
    pub fn clear_rgba8(&mut self, c: [u8; 4]) {
        use rayon::prelude::*;
        const CHUNK: usize = 1 << 16;
        let stencil = !self.stencil_zero;
        self.color
            .par_chunks_mut(CHUNK)
            .zip(self.depth.par_chunks_mut(CHUNK))
            .zip(self.stencil.par_chunks_mut(CHUNK))
            .for_each(|((c8, d), s)| {
                fill_fast(c8, c);
                fill_fast(d, DEPTH_MAX);
                if stencil {
                    s.fill(0);
                }
            });
        self.stencil_zero = true;
    }

    /// Clears the colour buffer to [`rgba8`]`(color)`.
    pub fn clear_color(&mut self, color: Vec4) {
        fill_fast(&mut self.color, rgba8(color));
    }

    /// Clears the depth buffer to 1.0 ([`DEPTH_MAX`]).
    pub fn clear_depth(&mut self) {
        fill_fast(&mut self.depth, DEPTH_MAX);
    }

    /// Clears the stencil buffer to 0.
    pub fn clear_stencil(&mut self) {
        if !self.stencil_zero {
            self.stencil.fill(0);
        }
        self.stencil_zero = true;
    }

    /// `glClearStencil(value); glStencilMask(write_mask); glClear(GL_STENCIL_BUFFER_BIT)`:
    /// every stencil value becomes `(s & !write_mask) | (value & write_mask)`.
    ///
    /// ```
    /// use illume_raster::Framebuffer;
    /// let mut fb = Framebuffer::new(2, 1);
    /// fb.clear_stencil_masked(0xFF, 0x81);
    /// fb.clear_stencil_masked(0x00, 0x80);
    /// assert_eq!(fb.stencil(), &[0x01, 0x01]);
    /// ```
    #[doc(alias = "glStencilMask")]
    pub fn clear_stencil_masked(&mut self, value: u8, write_mask: u8) {
        use rayon::prelude::*;
        let set = value & write_mask;
        if self.stencil_zero && set == 0 {
            // (0 & !mask) | 0 = 0 everywhere.
            return;
        }
        self.stencil_zero = false;
        self.stencil
            .par_chunks_mut(1 << 16)
            .for_each(|c| c.iter_mut().for_each(|s| *s = (*s & !write_mask) | set));
    }

    /// `glClear` under a scissor box and the write masks: within `rect` (clamped to the
    /// framebuffer), colour channels `i` with `color.1[i]` become `color.0[i]`, depths
    /// become `depth`, stencil values `s` become `(s & !m) | (v & m)` for `stencil = (v, m)`.
    ///
    /// ```
    /// use illume_raster::{Framebuffer, Rect};
    /// let mut fb = Framebuffer::new(2, 1);
    /// fb.clear_region(Rect::new(1, 0, 2, 1), Some(([9, 9, 9, 9], [true, false, true, true])), Some(7), Some((0xFF, 0x0F)));
    /// assert_eq!(fb.color(), &[[0, 0, 0, 0], [9, 0, 9, 9]]);
    /// assert_eq!((fb.depth()[1], fb.stencil()[1]), (7, 0x0F));
    /// ```
    #[doc(alias = "glClear")]
    pub fn clear_region(
        &mut self,
        rect: Rect,
        color: Option<([u8; 4], [bool; 4])>,
        depth: Option<u32>,
        stencil: Option<(u8, u8)>,
    ) {
        let r = rect.intersect(&self.rect());
        if r.is_empty() {
            return;
        }
        if let Some((v, m)) = stencil
            && v & m != 0
        {
            self.stencil_zero = false;
        }
        for y in r.y0..r.y1 {
            let row = self.row_start(y);
            let span = row + r.x0 as usize..row + r.x1 as usize;
            if let Some((c, mask)) = color {
                for px in &mut self.color[span.clone()] {
                    for i in 0..4 {
                        if mask[i] {
                            px[i] = c[i];
                        }
                    }
                }
            }
            if let Some(d) = depth {
                self.depth[span.clone()].fill(d);
            }
            if let Some((v, m)) = stencil {
                for s in &mut self.stencil[span] {
                    *s = (*s & !m) | (v & m);
                }
            }
        }
    }

    fn index(&self, x: u32, y: u32) -> Option<usize> {
        (x < self.width && y < self.height).then(|| self.row_start(y) + x as usize)
    }

    /// The RGBA8 colour of window pixel `(x, y)`, or `None` outside the framebuffer.
    #[must_use]
    pub fn color_at(&self, x: u32, y: u32) -> Option<[u8; 4]> {
        self.index(x, y).map(|i| self.color[i])
    }

    /// The 24-bit depth of window pixel `(x, y)`, or `None` outside the framebuffer.
    #[must_use]
    pub fn depth_at(&self, x: u32, y: u32) -> Option<u32> {
        self.index(x, y).map(|i| self.depth[i])
    }

    /// The stencil value of window pixel `(x, y)`, or `None` outside the framebuffer.
    #[must_use]
    pub fn stencil_at(&self, x: u32, y: u32) -> Option<u8> {
        self.index(x, y).map(|i| self.stencil[i])
    }

    /// The colour buffer, bottom row first (index `y * width + x`), or top row first in a
    /// top-down framebuffer ([`Self::row_start`]).
    #[must_use]
    pub fn color(&self) -> &[[u8; 4]] {
        &self.color
    }

    /// The depth buffer, in the colour buffer's order ([`Self::row_start`]).
    #[must_use]
    pub fn depth(&self) -> &[u32] {
        &self.depth
    }

    /// Whether every stencil value is known to be 0 (the framebuffer tracks it: nothing
    /// has written a nonzero value since the last clear to 0), so that a clear of the
    /// stencil to 0 may be skipped, or a clear that leaves the stencil alone treated as
    /// one that clears it.
    ///
    /// ```
    /// use illume_raster::Framebuffer;
    /// let mut fb = Framebuffer::new(2, 1);
    /// assert!(fb.stencil_known_zero());
    /// fb.clear_stencil_masked(0x01, 0xFF);
    /// assert!(!fb.stencil_known_zero());
    /// ```
    #[must_use]
    pub fn stencil_known_zero(&self) -> bool {
        self.stencil_zero
    }

    /// The stencil buffer, in the colour buffer's order ([`Self::row_start`]).
    #[must_use]
    pub fn stencil(&self) -> &[u8] {
        &self.stencil
    }

    /// The colour as RGBA8 bytes, top row first, as an image file wants them.
    ///
    /// Byte `4 * (r * width + x)` starts image pixel `(x, r)`, which is GL
    /// window pixel `(x, height - 1 - r)`.
    #[must_use]
    pub fn to_rgba8_top_down(&self) -> Vec<u8> {
        let w = self.width as usize;
        let mut out = Vec::with_capacity(self.color.len() * 4);
        if w == 0 {
            return out;
        }
        if self.top_down {
            out.extend_from_slice(self.color.as_flattened());
            return out;
        }
        for row in self.color.chunks_exact(w).rev() {
            for px in row {
                out.extend_from_slice(px);
            }
        }
        out
    }

    /// Copies the colour buffer into `out`, top row first (image order), rows over rayon's threads.
    ///
    /// `out` is resized to `width * height`; pixel `(x, r)` of the image is window pixel
    /// `(x, height - 1 - r)`, as in [`Self::to_rgba8_top_down`].
    ///
    /// ```
    /// use illume_math::Vec4;
    /// use illume_raster::Framebuffer;
    /// let mut fb = Framebuffer::new(3, 2);
    /// fb.clear(Vec4::new(1.0, 0.0, 0.0, 1.0));
    /// let mut out = Vec::new();
    /// fb.read_top_down(&mut out);
    /// assert_eq!(out.concat(), fb.to_rgba8_top_down());
    /// ```
    pub fn read_top_down(&self, out: &mut Vec<[u8; 4]>) {
        use rayon::prelude::*;
        let w = self.width as usize;
        out.resize(self.color.len(), [0; 4]);
        if w == 0 {
            return;
        }
        if self.top_down {
            out.par_chunks_mut(w)
                .zip(self.color.par_chunks_exact(w))
                .with_min_len(64)
                .for_each(|(dst, src)| dst.copy_from_slice(src));
            return;
        }
        out.par_chunks_mut(w)
            .zip(self.color.par_chunks_exact(w).rev())
            .with_min_len(64)
            .for_each(|(dst, src)| dst.copy_from_slice(src));
    }

    /// A mutable view of the whole framebuffer to rasterize into.
    pub fn target(&mut self) -> Target<'_> {
        self.target_writing(true)
    }

    /// [`Self::target`] for a draw that writes the stencil buffer only if `stencil`.
    pub(crate) fn target_writing(&mut self, stencil: bool) -> Target<'_> {
        self.stencil_zero &= !stencil;
        Target {
            width: self.width,
            y0: 0,
            rows: self.height,
            top_down: self.top_down,
            color: &mut self.color,
            depth: &mut self.depth,
            stencil: &mut self.stencil,
        }
    }

    /// Disjoint mutable views of consecutive bands of `rows` full-width rows, bottom band
    /// first (in a top-down framebuffer too: band `i` holds GL rows `i rows..`).
    ///
    /// For rendering in parallel (e.g. with rayon): each band is rasterized
    /// independently with [`crate::reference::rasterize`]. The last band may be shorter;
    /// a `rows` of 0 is taken as 1.
    pub fn bands(&mut self, rows: u32) -> Vec<Target<'_>> {
        self.bands_writing(rows, true)
    }

    /// Records that every stencil value is 0 (a draw cleared every band, stencil included,
    /// and wrote no stencil).
    pub(crate) fn mark_stencil_zero(&mut self) {
        self.stencil_zero = true;
    }

    /// [`Self::bands_writing`] as a parallel iterator (band index, band), allocating nothing.
    pub(crate) fn par_bands_writing(
        &mut self,
        rows: u32,
        stencil: bool,
    ) -> impl rayon::iter::IndexedParallelIterator<Item = (usize, Target<'_>)> {
        use rayon::iter::Either;
        use rayon::prelude::*;
        self.stencil_zero &= !stencil;
        let rows = rows.max(1);
        let (width, top_down) = (self.width, self.top_down);
        let w = (self.width as usize).max(1);
        let chunk = w * rows as usize;
        let (color, depth, stencil) = (&mut self.color, &mut self.depth, &mut self.stencil);
        // Top-down, GL's band `i` is the `i`-th chunk from the end.
        let chunks = if top_down {
            Either::Right(
                (color.par_rchunks_mut(chunk))
                    .zip(depth.par_rchunks_mut(chunk))
                    .zip(stencil.par_rchunks_mut(chunk)),
            )
        } else {
            Either::Left(
                (color.par_chunks_mut(chunk))
                    .zip(depth.par_chunks_mut(chunk))
                    .zip(stencil.par_chunks_mut(chunk)),
            )
        };
        chunks
            .enumerate()
            .map(move |(i, ((color, depth), stencil))| {
                (
                    i,
                    Target {
                        width,
                        y0: i as u32 * rows,
                        rows: (color.len() / w) as u32,
                        top_down,
                        color,
                        depth,
                        stencil,
                    },
                )
            })
    }

    /// [`Self::bands`] for a draw that writes the stencil buffer only if `stencil`.
    pub(crate) fn bands_writing(&mut self, rows: u32, stencil: bool) -> Vec<Target<'_>> {
        use rayon::prelude::*;
        (self.par_bands_writing(rows, stencil))
            .map(|(_, band)| band)
            .collect()
    }
}
