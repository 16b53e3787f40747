//! Vector math of the lighting model, on glam.
//!
//! Conventions (they hold for every function here and in [`f64`](mod@f64)):
//!
//! 1. **Vectors point away from the surface.** `l` points from the surface to
//!    the light, `v` from the surface to the eye, `n` is the surface normal.
//!    The lighting equation of OpenGL 2.1 section 2.14.1 is written this way.
//! 2. **Reflection follows the seed, not GLSL.** [`reflect`]`(l, n)` is the
//!    seed's `r = 2(l.n)n - l`, the mirror image of `l` about `n`, pointing
//!    away from the surface. glam's and GLSL's `reflect(I, N) = I - 2(I.N)N`
//!    take the *incident* vector `I`, pointing toward the surface, so
//!    `reflect(l, n) == (-l).reflect(n)`.
//! 3. **Degenerate input is named in the function** (glam's grammar):
//!    `half_vector` has a precondition (like glam's `normalize`),
//!    `try_half_vector` returns `None`, `half_vector_or_zero` returns zero.
//!    Nothing here panics.
//! 4. **Robust normalisation.** [`try_normalize`], [`normalize_or`] and
//!    [`normalize_or_zero`] normalise every vector that has a finite,
//!    non-zero length, even when `v.v` under- or overflows:
//!    - fast path: when `v.v` is a normal, finite float the result is
//!      `v * (1 / sqrt(v.v))`, exactly glam's `normalize` and Mesa's
//!      `NORMALIZE_3FV`;
//!    - denormal or tiny vectors (`v.v` below `MIN_POSITIVE`, down to zero)
//!      and huge ones (`v.v` overflows to infinity) are first divided by their
//!      largest absolute component, then normalised: `(1e-30, 0, 0)` and
//!      `(1e30, 0, 0)` both give `(1, 0, 0)`; glam gives `None` for both;
//!    - the zero vector (`0` or `-0` components) has no direction: `None`;
//!    - a vector with any infinite or NaN component has no defined direction:
//!      `None`.
//! 5. **Clamped dot.** [`clamped_dot`]`(a, b) = max(a.b, 0)` is the spec's
//!    `a (.) b`; a NaN dot product gives `0` (Mesa's behaviour, deviation D6
//!    of GL-REFERENCE.md) and the result is never `-0`.
//! 6. **No fast-math.** Plain IEEE arithmetic, no FMA contraction: results
//!    are deterministic across runs and platforms.
//!
//! The f32 functions live at the crate root; [`f64`](mod@f64) has the same functions,
//! with the same names and rules, for glam's `DVec3`.
//!
//! # Example
//!
//! ```
//! use illume_math::{Vec3, clamped_dot, half_vector_or_zero, normalize_or_zero, reflect};
//!
//! let n = Vec3::Z;
//! let l = normalize_or_zero(Vec3::new(1.0, 0.0, 1.0)); // light at 45 degrees
//! let v = Vec3::Z; // non-local viewer
//! assert!((clamped_dot(n, l) - std::f32::consts::FRAC_1_SQRT_2).abs() < 1e-6);
//! // The seed's mirror direction, and the same via glam's incident convention.
//! let r = reflect(l, n);
//! assert!((r - (-l).reflect(n)).length() < 1e-6);
//! assert!((r - normalize_or_zero(Vec3::new(-1.0, 0.0, 1.0))).length() < 1e-6);
//! // The half-way vector bisects l and v.
//! let h = half_vector_or_zero(l, v);
//! assert!((h.dot(l) - h.dot(v)).abs() < 1e-6);
//! // Robust normalisation: denormal and huge vectors still have a direction.
//! assert_eq!(normalize_or_zero(Vec3::new(1e-40, 0.0, 0.0)), Vec3::X);
//! assert_eq!(normalize_or_zero(Vec3::new(0.0, -1e30, 0.0)), -Vec3::Y);
//! assert_eq!(normalize_or_zero(Vec3::ZERO), Vec3::ZERO);
//! assert_eq!(normalize_or_zero(Vec3::new(f32::NAN, 0.0, 1.0)), Vec3::ZERO);
//! ```

pub mod lanes;

pub use glam::{DMat3, DMat4, DQuat, DVec3, DVec4, Mat3, Mat4, Quat, Vec2, Vec3, Vec4};

/// Generates the vector functions for one scalar type (f32 at the root, f64 in [`f64`]).
macro_rules! vector_fns {
    ($S:ident, $V:ident, $path:literal) => {
        #[doc = concat!("The seed's mirror direction `r = 2(l.n)n - l` of `l` about `n`.")]
        ///
        /// `l` points from the surface to the light, and so does `r`'s
        /// counterpart: `r` points away from the surface. This is *not*
        /// GLSL's/glam's `reflect(I, N) = I - 2(I.N)N`, which takes the
        /// incident vector: `reflect(l, n) == (-l).reflect(n)`.
        ///
        /// For unit `n` the result has the length of `l` and makes the same
        /// angle with `n` as `l`; it lies in the plane of `l` and `n`, and
        /// reflecting twice gives `l` back. For a non-unit `n` the formula is
        /// applied as written (the result is then not a mirror image). NaN or
        /// infinite input propagates into the result; nothing panics.
        ///
        /// ```
        #[doc = concat!("use ", $path, "::reflect;")]
        #[doc = concat!("use illume_math::", stringify!($V), ";")]
        #[doc = concat!("let r = reflect(", stringify!($V), "::new(1.0, 0.0, 1.0), ", stringify!($V), "::Z);")]
        #[doc = concat!("assert_eq!(r, ", stringify!($V), "::new(-1.0, 0.0, 1.0));")]
        /// ```
        #[doc(alias = "mirror")]
        #[inline]
        #[must_use]
        pub fn reflect(l: $V, n: $V) -> $V {
            n * (2.0 * l.dot(n)) - l
        }

        /// `l` normalised, or `None` when it has no direction.
        ///
        /// `Some(v / |v|)` for every vector with a finite, non-zero length;
        /// `v.v` underflowing (denormal components) or overflowing (huge
        /// components) is handled by rescaling with the largest absolute
        /// component first. `None` for the zero vector and for any vector with
        /// an infinite or NaN component. When `v.v` is a normal finite float
        /// the result is exactly `v * (1 / sqrt(v.v))`.
        ///
        /// See also [`normalize_or`], [`normalize_or_zero`].
        ///
        /// ```
        #[doc = concat!("use ", $path, "::try_normalize;")]
        #[doc = concat!("use illume_math::", stringify!($V), ";")]
        #[doc = concat!("assert_eq!(try_normalize(", stringify!($V), "::new(0.0, 3.0, 0.0)), Some(", stringify!($V), "::Y));")]
        #[doc = concat!("assert_eq!(try_normalize(", stringify!($V), "::ZERO), None);")]
        #[doc = concat!("assert_eq!(try_normalize(", stringify!($V), "::new(", stringify!($S), "::INFINITY, 0.0, 0.0)), None);")]
        /// ```
        #[inline]
        #[must_use]
        pub fn try_normalize(v: $V) -> Option<$V> {
            let len2 = v.dot(v);
            if (<$S>::MIN_POSITIVE..<$S>::INFINITY).contains(&len2) {
                // Fast path: exactly glam's normalize and Mesa's NORMALIZE_3FV.
                return Some(v * (1.0 / len2.sqrt()));
            }
            // Slow path: zero, denormal, huge, infinite or NaN.
            let scale = v.abs().max_element();
            // `max_element` may skip a NaN component, so check every component.
            if !v.is_finite() || scale == 0.0 {
                return None;
            }
            let u = v / scale; // largest component is now +-1: u.u is in [1, 3]
            Some(u * (1.0 / u.dot(u).sqrt()))
        }

        /// `v` normalised, or `fallback` when it has no direction.
        ///
        /// `try_normalize(v).unwrap_or(fallback)`: the fallback is returned
        /// for the zero vector and for vectors with an infinite or NaN
        /// component; denormal and huge vectors are normalised.
        ///
        /// See also [`try_normalize`], [`normalize_or_zero`].
        #[inline]
        #[must_use]
        pub fn normalize_or(v: $V, fallback: $V) -> $V {
            try_normalize(v).unwrap_or(fallback)
        }

        /// `v` normalised, or the zero vector when it has no direction.
        ///
        /// `try_normalize(v).unwrap_or(0)`: zero for the zero vector and for
        /// vectors with an infinite or NaN component. A zero result makes
        /// every [`clamped_dot`] with it 0, which is how a missing direction
        /// drops out of the lighting equation.
        ///
        /// See also [`try_normalize`], [`normalize_or`].
        #[inline]
        #[must_use]
        pub fn normalize_or_zero(v: $V) -> $V {
            normalize_or(v, <$V>::ZERO)
        }

        /// The half-way vector `h = normalize(l + v)` (precondition: `l + v != 0`).
        ///
        /// `l` points to the light, `v` to the eye; for unit `l` and `v`,
        /// `h` bisects them. Computed as `(l + v) * (1 / sqrt((l+v).(l+v)))`
        /// without any check, like glam's `normalize`: when `l + v` is zero
        /// (light exactly opposite the viewer) the result is NaN; it never
        /// panics.
        ///
        /// See also [`try_half_vector`], [`half_vector_or_zero`].
        #[doc(alias = "blinn")]
        #[inline]
        #[must_use]
        pub fn half_vector(l: $V, v: $V) -> $V {
            let s = l + v;
            s * (1.0 / s.dot(s).sqrt())
        }

        /// The half-way vector `h = normalize(l + v)`, or `None` when `l + v` has no direction.
        ///
        /// `try_normalize(l + v)`: `None` when `l = -v` (GL leaves the
        /// highlight undefined there) and when the sum has infinite or NaN
        /// components.
        ///
        /// See also [`half_vector`], [`half_vector_or_zero`].
        #[inline]
        #[must_use]
        pub fn try_half_vector(l: $V, v: $V) -> Option<$V> {
            try_normalize(l + v)
        }

        /// The half-way vector `h = normalize(l + v)`, or zero when `l + v` has no direction.
        ///
        /// `normalize_or_zero(l + v)`. With `h = 0`, `n (.) h = 0` and the
        /// specular factor `0^s` is 0 for shininess `s > 0`, Mesa's choice
        /// for GL's undefined case (D5 of GL-REFERENCE.md).
        ///
        /// ```
        #[doc = concat!("use ", $path, "::half_vector_or_zero;")]
        #[doc = concat!("use illume_math::", stringify!($V), ";")]
        #[doc = concat!("assert_eq!(half_vector_or_zero(", stringify!($V), "::X, ", stringify!($V), "::NEG_X), ", stringify!($V), "::ZERO);")]
        #[doc = concat!("assert_eq!(half_vector_or_zero(", stringify!($V), "::X, ", stringify!($V), "::X), ", stringify!($V), "::X);")]
        /// ```
        ///
        /// See also [`half_vector`], [`try_half_vector`].
        #[inline]
        #[must_use]
        pub fn half_vector_or_zero(l: $V, v: $V) -> $V {
            normalize_or_zero(l + v)
        }

        /// The spec's clamped dot product `a (.) b = max(a.b, 0)`.
        ///
        /// Returns `a.b` when it is greater than zero, else `+0`; a NaN dot
        /// product (a NaN component, or `0 * inf`) gives `0`, as Mesa's
        /// shaders act (D6 of GL-REFERENCE.md). `+inf` stays `+inf`.
        ///
        /// ```
        #[doc = concat!("use ", $path, "::clamped_dot;")]
        #[doc = concat!("use illume_math::", stringify!($V), ";")]
        #[doc = concat!("assert_eq!(clamped_dot(", stringify!($V), "::X, ", stringify!($V), "::NEG_X), 0.0);")]
        #[doc = concat!("assert_eq!(clamped_dot(", stringify!($V), "::X, ", stringify!($V), "::NAN), 0.0);")]
        /// ```
        #[doc(alias = "max_dot")]
        #[inline]
        #[must_use]
        pub fn clamped_dot(a: $V, b: $V) -> $S {
            let d = a.dot(b);
            if d > 0.0 { d } else { 0.0 }
        }
    };
}

vector_fns!(f32, Vec3, "illume_math");

/// The same functions as the crate root, for `f64` vectors ([`DVec3`]).
///
/// Names, formulas and degenerate-input rules are those of the f32
/// functions; the thresholds (`MIN_POSITIVE`, overflow) are f64's. The
/// lighting crates use these for their f64 reference evaluation.
pub mod f64 {
    use glam::DVec3;

    vector_fns!(f64, DVec3, "illume_math::f64");
}

/// The README example, compiled and run as a doc test.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
