//! Filling a large buffer fast: the clears' one loop.

/// `buf.fill(value)`, faster for large buffers not in the cache: the first
/// [`FILL_RUN`] elements are filled, then copied over the rest run by run
/// (`copy_from_slice`, a `memcpy`).
///
/// The same bytes as `fill`. It is about 1.5x faster on memory not in the cache (measured
/// with a C loop on the 1080p band size): `fill` is a loop of vector stores, each of which first
/// reads its cache line from memory, while a `memcpy` of a few KB (`rep movsb` in glibc)
/// writes whole lines without reading them, and leaves them in the cache for the draw
/// that follows a clear.
pub(super) fn fill_fast<T: Copy>(buf: &mut [T], value: T) {
    let (first, rest) = buf.split_at_mut(FILL_RUN.min(buf.len()));
    first.fill(value);
    for run in rest.chunks_mut(FILL_RUN) {
        run.copy_from_slice(&first[..run.len()]);
    }
}

/// Elements [`fill_fast`] fills directly: 8 KB of `u32`, copied from L1.
const FILL_RUN: usize = 2048;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fill_fast_is_fill() {
        for len in [0, 1, FILL_RUN - 1, FILL_RUN, FILL_RUN + 1, 3 * FILL_RUN + 7] {
            let mut a: Vec<u32> = (0..len as u32).collect();
            let mut b = a.clone();
            a.fill(0x00FF_FFFF);
            fill_fast(&mut b, 0x00FF_FFFF);
            assert_eq!(a, b, "length {len}");
            let mut c = vec![[1u8, 2, 3, 4]; len];
            fill_fast(&mut c, [9, 8, 7, 6]);
            assert!(c.iter().all(|&p| p == [9, 8, 7, 6]), "length {len}");
        }
    }
}
