//! A band of a framebuffer's rows to rasterize into, and how its rows are indexed.

use super::fill::fill_fast;
use super::{DEPTH_MAX, Rect};

/// A mutable view of the full-width rows `[y0, y0 + rows)` of a [`Framebuffer`](crate::Framebuffer).
///
/// Rasterizing into a target touches only its rows; targets from
/// [`Framebuffer::bands`](crate::Framebuffer::bands) are disjoint and can be filled in parallel. Its slices hold
/// the rows in the framebuffer's order: bottom-up, or top-down ([`Framebuffer::row_start`](crate::Framebuffer::row_start)).
#[derive(Debug)]
pub struct Target<'a> {
    pub(crate) width: u32,
    pub(crate) y0: u32,
    pub(crate) rows: u32,
    /// The rows are stored top row first ([`Framebuffer::new_top_down`](crate::Framebuffer::new_top_down)).
    pub(crate) top_down: bool,
    pub(crate) color: &'a mut [[u8; 4]],
    pub(crate) depth: &'a mut [u32],
    pub(crate) stencil: &'a mut [u8],
}

impl Target<'_> {
    /// The pixels this target covers: `[0, width) x [y0, y0 + rows)`.
    #[must_use]
    pub fn rect(&self) -> Rect {
        Rect::new(0, self.y0, self.width, self.y0 + self.rows)
    }

    /// The index in the target's slices of pixel `(0, y)`, for a row `y` of the target:
    /// `(y - y0) width`, or `(y0 + rows - 1 - y) width` when top-down.
    #[inline(always)]
    pub(crate) fn row_start(&self, y: u32) -> usize {
        let row = if self.top_down {
            self.y0 + self.rows - 1 - y
        } else {
            y - self.y0
        };
        row as usize * self.width as usize
    }

    /// The index `r` rows above index `i` (GL's `y + r`): `i + r width`, or `i - r width`
    /// when top-down.
    #[inline(always)]
    pub(crate) fn up(&self, i: usize, r: usize) -> usize {
        row_up(self.top_down, self.width as usize, i, r)
    }

    /// [`Framebuffer::clear_rgba8`](crate::Framebuffer::clear_rgba8) of this target's rows only; the stencil rows only if
    /// `stencil` (they are known to be 0 otherwise).
    pub(crate) fn clear_rgba8(&mut self, c: [u8; 4], stencil: bool) {
        fill_fast(self.color, c);
        fill_fast(self.depth, DEPTH_MAX);
        if stencil {
            self.stencil.fill(0);
        }
    }
}

/// [`Target::up`] from a target's `top_down` and `width`, for a closure that must not
/// borrow the target.
#[inline(always)]
pub(crate) fn row_up(top_down: bool, width: usize, i: usize, r: usize) -> usize {
    let step = r * width;
    if top_down { i - step } else { i + step }
}
