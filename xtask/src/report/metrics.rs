//! Errors of a variant against the reference, in 8-bit levels.
//!
//! Both colours are taken *before* rounding to 8 bits (the shader's clamped output times
//! 255), so the figures are shading error alone, without the half-level quantisation
//! floor; [`Errors::max_rounded`] adds what the 8-bit frames show (both rounded half to
//! even, as the framebuffer does). Statistics run over the pixels the reference covers,
//! the three colour channels of each: max and mean absolute error, PSNR
//! `10 log10(255^2 / MSE)`, and the share of pixels whose worst channel is within 1 level.

use super::drive::Capture;

/// A variant's error against the reference.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Errors {
    /// Largest `|c - r| * 255` over covered pixels and RGB channels.
    pub max: f64,
    /// Mean of `|c - r| * 255` over covered pixels and RGB channels.
    pub mean: f64,
    /// `10 log10(255^2 / MSE)`, with MSE in levels squared; infinite when identical.
    pub psnr: f64,
    /// Share of covered pixels whose largest channel error is at most 1 level.
    pub within_one: f64,
    /// Largest difference between the two frames rounded to 8 bits.
    pub max_rounded: u8,
    /// Covered pixels compared.
    pub pixels: usize,
}

fn round8(c: f64) -> i32 {
    (c.clamp(0.0, 1.0) * 255.0).round_ties_even() as i32
}

/// Compares `variant` with `reference` over the reference's covered pixels.
pub fn compare(reference: &Capture, variant: &Capture) -> Errors {
    let mut max = 0.0f64;
    let mut sum = 0.0f64;
    let mut sum2 = 0.0f64;
    let mut within = 0usize;
    let mut pixels = 0usize;
    let mut max_rounded = 0i32;
    for ((r, c), &cov) in reference
        .color
        .iter()
        .zip(&variant.color)
        .zip(&reference.covered)
    {
        if !cov {
            continue;
        }
        pixels += 1;
        let mut worst = 0.0f64;
        for k in 0..3 {
            let e = (c[k] - r[k]).abs() * 255.0;
            worst = worst.max(e);
            sum += e;
            sum2 += e * e;
            max_rounded = max_rounded.max((round8(c[k]) - round8(r[k])).abs());
        }
        max = max.max(worst);
        if worst <= 1.0 {
            within += 1;
        }
    }
    let samples = (pixels * 3).max(1) as f64;
    let mse = sum2 / samples;
    Errors {
        max,
        mean: sum / samples,
        psnr: if mse == 0.0 {
            f64::INFINITY
        } else {
            10.0 * (255.0f64 * 255.0 / mse).log10()
        },
        within_one: if pixels == 0 {
            1.0
        } else {
            within as f64 / pixels as f64
        },
        max_rounded: max_rounded.clamp(0, 255) as u8,
        pixels,
    }
}

/// The errors of an 8-bit frame (GL order) against the reference, when only the rounded
/// colours exist (illume-render's own output).
pub fn compare_rgba8(reference: &Capture, frame: &[[u8; 4]]) -> Errors {
    let variant = Capture {
        fb: reference.fb.clone(),
        color: frame
            .iter()
            .map(|p| [0, 1, 2].map(|k| f64::from(p[k]) / 255.0))
            .collect(),
        covered: reference.covered.clone(),
    };
    compare(reference, &variant)
}
