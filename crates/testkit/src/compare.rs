//! Comparing two RGBA8 images the way the conformance tests judge them.
//!
//! A pixel's difference is the largest absolute difference of its four channels, in 8-bit
//! levels. An image passes when at least [`Tolerance::min_share_within`] of its pixels differ
//! by at most [`Tolerance::levels`] and the mean difference is under [`Tolerance::max_mean`].

/// What two images' differences add up to.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Comparison {
    /// Pixels compared.
    pub pixels: usize,
    /// Largest per-pixel difference, levels.
    pub max: u8,
    /// Mean per-pixel difference, levels.
    pub mean: f64,
    /// Pixels whose difference is at most the tolerance's `levels`.
    pub within: usize,
    /// The (x, y) of the first pixel with the largest difference, row 0 at the top.
    pub worst: (u32, u32),
    /// The two colours at `worst`: (actual, expected).
    pub worst_colors: ([u8; 4], [u8; 4]),
}

impl Comparison {
    /// Share of pixels within the tolerance's levels: `within / pixels`.
    pub fn share_within(&self) -> f64 {
        if self.pixels == 0 {
            1.0
        } else {
            self.within as f64 / self.pixels as f64
        }
    }

    /// Whether the comparison meets `tol`.
    pub fn passes(&self, tol: &Tolerance) -> bool {
        self.share_within() >= tol.min_share_within && self.mean < tol.max_mean
    }
}

/// The conformance goal: 99.5% of pixels within 2 levels and a mean under 0.3 levels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerance {
    /// A pixel is "within" when its difference is at most this many levels.
    pub levels: u8,
    /// The share of pixels that must be within.
    pub min_share_within: f64,
    /// The mean difference must be below this.
    pub max_mean: f64,
}

impl Default for Tolerance {
    /// The project's conformance goal (issue 3): 99.5% within 2 levels, mean < 0.3.
    fn default() -> Self {
        Tolerance {
            levels: 2,
            min_share_within: 0.995,
            max_mean: 0.3,
        }
    }
}

/// Compares `actual` with `expected` (both `width * height` RGBA8 pixels, same layout).
///
/// Returns `None` when the lengths differ from `width * height`.
pub fn compare(
    actual: &[[u8; 4]],
    expected: &[[u8; 4]],
    width: u32,
    levels: u8,
) -> Option<Comparison> {
    if actual.len() != expected.len() || width == 0 || !actual.len().is_multiple_of(width as usize)
    {
        return None;
    }
    let mut max = 0u8;
    let mut sum = 0u64;
    let mut within = 0usize;
    let mut worst = 0usize;
    for (i, (a, e)) in actual.iter().zip(expected).enumerate() {
        let d = pixel_difference(*a, *e);
        sum += u64::from(d);
        if d <= levels {
            within += 1;
        }
        if d > max {
            max = d;
            worst = i;
        }
    }
    let pixels = actual.len();
    Some(Comparison {
        pixels,
        max,
        mean: if pixels == 0 {
            0.0
        } else {
            sum as f64 / pixels as f64
        },
        within,
        worst: (
            (worst % width as usize) as u32,
            (worst / width as usize) as u32,
        ),
        worst_colors: (
            actual.get(worst).copied().unwrap_or_default(),
            expected.get(worst).copied().unwrap_or_default(),
        ),
    })
}

/// The largest absolute channel difference of two pixels: `max_c |a_c - e_c|`.
pub fn pixel_difference(a: [u8; 4], e: [u8; 4]) -> u8 {
    (0..4).map(|c| a[c].abs_diff(e[c])).max().unwrap_or(0)
}

/// A difference image for people: black where equal, grey where within `levels`,
/// red scaled by the difference elsewhere (at least half bright so single pixels show).
pub fn difference_image(actual: &[[u8; 4]], expected: &[[u8; 4]], levels: u8) -> Vec<[u8; 4]> {
    actual
        .iter()
        .zip(expected)
        .map(|(a, e)| match pixel_difference(*a, *e) {
            0 => [0, 0, 0, 255],
            d if d <= levels => [60, 60, 60, 255],
            d => [128u8.saturating_add(d / 2).max(128), 0, 0, 255],
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn identical_frames_pass_with_zero_difference() {
        let a = vec![[1, 2, 3, 255]; 6];
        let c = compare(&a, &a, 3, 2).unwrap();
        assert_eq!((c.max, c.within, c.pixels), (0, 6, 6));
        assert!(c.passes(&Tolerance::default()));
    }

    #[test]
    fn worst_pixel_is_located_and_judged() {
        let e = vec![[0, 0, 0, 255]; 8];
        let mut a = e.clone();
        a[5] = [0, 9, 0, 255];
        let c = compare(&a, &e, 4, 2).unwrap();
        assert_eq!(c.max, 9);
        assert_eq!(c.worst, (1, 1));
        assert_eq!(c.within, 7);
        assert!(
            !c.passes(&Tolerance::default()),
            "1 of 8 pixels off is 12.5%"
        );
        assert_eq!(compare(&a, &e[..4], 4, 2), None);
    }
}
