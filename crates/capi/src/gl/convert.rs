//! The integer type variants' conversions to float (`glColor3ub`, `glNormal3b`, ...),
//! as GL 2.1's table 2.9 and Mesa convert.

/// Mesa's `BYTE_TO_FLOAT`: `(2c + 1) / 255`.
pub(super) fn byte_to_float(c: i8) -> f32 {
    (2.0 * f32::from(c) + 1.0) * (1.0 / 255.0)
}
/// Mesa's `SHORT_TO_FLOAT`: `(2c + 1) / 65535`.
pub(super) fn short_to_float(c: i16) -> f32 {
    (2.0 * f32::from(c) + 1.0) * (1.0 / 65535.0)
}
/// Mesa's `INT_TO_FLOAT`: `(2c + 1) / (2^32 - 2)`.
pub(super) fn int_to_float(c: i32) -> f32 {
    ((2.0 * f64::from(c) + 1.0) * (1.0 / 4_294_967_294.0)) as f32
}
/// `c / 255`.
pub(super) fn ubyte_to_float(c: u8) -> f32 {
    f32::from(c) / 255.0
}
/// `c / 65535`.
pub(super) fn ushort_to_float(c: u16) -> f32 {
    f32::from(c) / 65535.0
}
/// `c / (2^32 - 1)`.
pub(super) fn uint_to_float(c: u32) -> f32 {
    (f64::from(c) / 4_294_967_295.0) as f32
}
