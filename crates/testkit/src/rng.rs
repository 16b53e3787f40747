//! SplitMix64 (Steele, Lea and Flood, "Fast splittable pseudorandom number
//! generators", 2014).

/// A small deterministic generator: SplitMix64.
///
/// Each step adds `0x9E37_79B9_7F4A_7C15` (the golden ratio in 64 bits) to the
/// state and returns the state mixed by `z = (z ^ z >> 30) * 0xBF58_476D_1CE4_E5B9;
/// z = (z ^ z >> 27) * 0x94D0_49BB_1331_11EB; z ^ z >> 31`. Every 64-bit seed,
/// including zero, gives a full-period stream. The derived draws take the top bits
/// (the best mixed ones).
///
/// ```
/// use illume_testkit::Rng;
///
/// let mut a = Rng::new(7);
/// let mut b = Rng::new(7);
/// assert_eq!(a.next_u64(), b.next_u64());
/// let x = a.unit_f32();
/// assert!((0.0..1.0).contains(&x));
/// assert!(a.below(10) < 10);
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Rng(u64);

impl Rng {
    /// A generator whose first draw mixes `seed + 0x9E37_79B9_7F4A_7C15`.
    pub const fn new(seed: u64) -> Self {
        Self(seed)
    }

    /// The next 64 bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in `[0, 1)` on the 2^24 multiples of 2^-24: `(next >> 40) / 2^24`.
    pub fn unit_f32(&mut self) -> f32 {
        (self.next_u64() >> 40) as f32 / (1u64 << 24) as f32
    }

    /// Uniform in `[0, 1)` on the 2^53 multiples of 2^-53: `(next >> 11) / 2^53`.
    pub fn unit_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// `lo + (hi - lo) u` for `u = unit_f32()`: in `[lo, hi)` up to rounding.
    pub fn range_f32(&mut self, lo: f32, hi: f32) -> f32 {
        lo + (hi - lo) * self.unit_f32()
    }

    /// `lo + (hi - lo) u` for `u = unit_f64()`: in `[lo, hi)` up to rounding.
    pub fn range_f64(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit_f64()
    }

    /// `next % n`, in `0..n` (modulo bias below 2^-40 for the small `n` tests use).
    /// `n = 0` gives 0.
    pub fn below(&mut self, n: usize) -> usize {
        self.next_u64().checked_rem(n as u64).unwrap_or(0) as usize
    }

    /// `true` with probability `p`: `unit_f64() < p`.
    pub fn chance(&mut self, p: f64) -> bool {
        self.unit_f64() < p
    }

    /// One element of `items`, uniformly (`items[below(len)]`); `None` when empty.
    pub fn pick<'a, T>(&mut self, items: &'a [T]) -> Option<&'a T> {
        if items.is_empty() {
            None
        } else {
            Some(&items[self.below(items.len())])
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The published SplitMix64 stream for seed 0 (as in Vigna's reference
    /// `splitmix64.c` and `java.util.SplittableRandom`).
    #[test]
    fn stream_of_seed_zero_is_the_reference() {
        let mut r = Rng::new(0);
        assert_eq!(r.next_u64(), 0xE220_A839_7B1D_CDAF);
        assert_eq!(r.next_u64(), 0x6E78_9E6A_A1B9_65F4);
        assert_eq!(r.next_u64(), 0x06C4_5D18_8009_454F);
    }

    #[test]
    fn draws_stay_in_their_ranges() {
        let mut r = Rng::new(0x5EED);
        for _ in 0..10_000 {
            assert!((0.0..1.0).contains(&r.unit_f32()));
            assert!((0.0..1.0).contains(&r.unit_f64()));
            assert!(r.below(7) < 7);
            let x = r.range_f64(-2.0, 3.0);
            assert!((-2.0..3.0).contains(&x));
        }
        assert_eq!(r.below(0), 0);
        assert_eq!(r.pick::<u8>(&[]), None);
        assert!(!Rng::new(1).chance(0.0));
        assert!(Rng::new(1).chance(1.0));
    }
}
