//! The opaque per-vertex data the rasterizer interpolates.
//!
//! The rasterizer never looks inside a varying: it only needs the two
//! operations of [`Varying`], one for clipping (a point on an edge) and one
//! for fragments (a weighted sum of three vertices).
//!
//! # Implementing `Varying` for your own struct
//!
//! Apply the operation field by field, using the field types' own
//! implementations:
//!
//! ```
//! use illume_math::{Vec3, Vec4};
//! use illume_raster::Varying;
//!
//! #[derive(Clone, Copy)]
//! struct Lit {
//!     colour: Vec4,
//!     normal: Vec3,
//! }
//!
//! impl Varying for Lit {
//!     fn lerp(a: &Self, b: &Self, t: f32) -> Self {
//!         Lit {
//!             colour: Varying::lerp(&a.colour, &b.colour, t),
//!             normal: Varying::lerp(&a.normal, &b.normal, t),
//!         }
//!     }
//!     fn combine(v: [&Self; 3], w: [f32; 3]) -> Self {
//!         Lit {
//!             colour: Varying::combine([&v[0].colour, &v[1].colour, &v[2].colour], w),
//!             normal: Varying::combine([&v[0].normal, &v[1].normal, &v[2].normal], w),
//!         }
//!     }
//! }
//!
//! let a = Lit { colour: Vec4::ZERO, normal: Vec3::X };
//! let b = Lit { colour: Vec4::ONE, normal: Vec3::Y };
//! let m = Lit::lerp(&a, &b, 0.5);
//! assert_eq!(m.colour, Vec4::splat(0.5));
//! ```

use illume_math::{Vec2, Vec3, Vec4};

/// Per-vertex data interpolated over a triangle (colours, normals, positions...).
///
/// Both operations must act component by component, as GL interpolates
/// every attribute component independently.
pub trait Varying: Copy {
    /// The point a fraction `t` of the way from `a` to `b`: `a + t (b - a)`.
    ///
    /// Used by clipping, in clip space, exactly as Mesa's `LINTERP`
    /// (`out + t * (in - out)`, evaluated in that order in f32, no FMA).
    fn lerp(a: &Self, b: &Self, t: f32) -> Self;

    /// The weighted sum `w0 v0 + w1 v1 + w2 v2` (the weights sum to 1).
    ///
    /// Used per fragment with perspective-correct barycentric weights.
    fn combine(v: [&Self; 3], w: [f32; 3]) -> Self;
}

impl Varying for f32 {
    /// `a + t (b - a)`.
    #[inline]
    fn lerp(a: &Self, b: &Self, t: f32) -> Self {
        *a + t * (*b - *a)
    }
    /// `w0 v0 + w1 v1 + w2 v2`.
    #[inline]
    fn combine(v: [&Self; 3], w: [f32; 3]) -> Self {
        *v[0] * w[0] + *v[1] * w[1] + *v[2] * w[2]
    }
}

macro_rules! impl_glam {
    ($t:ty) => {
        impl Varying for $t {
            /// `a + t (b - a)` per component.
            #[inline]
            fn lerp(a: &Self, b: &Self, t: f32) -> Self {
                *a + (*b - *a) * t
            }
            /// `w0 v0 + w1 v1 + w2 v2` per component.
            #[inline]
            fn combine(v: [&Self; 3], w: [f32; 3]) -> Self {
                *v[0] * w[0] + *v[1] * w[1] + *v[2] * w[2]
            }
        }
    };
}
impl_glam!(Vec2);
impl_glam!(Vec3);
impl_glam!(Vec4);

/// No varying at all (depth-only or constant-colour draws).
impl Varying for () {
    /// Nothing to interpolate.
    #[inline]
    fn lerp(_: &Self, _: &Self, _: f32) -> Self {}
    /// Nothing to interpolate.
    #[inline]
    fn combine(_: [&Self; 3], _: [f32; 3]) -> Self {}
}

impl<T: Varying, const N: usize> Varying for [T; N] {
    /// Element-wise [`Varying::lerp`].
    #[inline]
    fn lerp(a: &Self, b: &Self, t: f32) -> Self {
        core::array::from_fn(|i| T::lerp(&a[i], &b[i], t))
    }
    /// Element-wise [`Varying::combine`].
    #[inline]
    fn combine(v: [&Self; 3], w: [f32; 3]) -> Self {
        core::array::from_fn(|i| T::combine([&v[0][i], &v[1][i], &v[2][i]], w))
    }
}

impl<A: Varying, B: Varying> Varying for (A, B) {
    /// Field-wise [`Varying::lerp`].
    #[inline]
    fn lerp(a: &Self, b: &Self, t: f32) -> Self {
        (A::lerp(&a.0, &b.0, t), B::lerp(&a.1, &b.1, t))
    }
    /// Field-wise [`Varying::combine`].
    #[inline]
    fn combine(v: [&Self; 3], w: [f32; 3]) -> Self {
        (
            A::combine([&v[0].0, &v[1].0, &v[2].0], w),
            B::combine([&v[0].1, &v[1].1, &v[2].1], w),
        )
    }
}

impl<A: Varying, B: Varying, C: Varying> Varying for (A, B, C) {
    /// Field-wise [`Varying::lerp`].
    #[inline]
    fn lerp(a: &Self, b: &Self, t: f32) -> Self {
        (
            A::lerp(&a.0, &b.0, t),
            B::lerp(&a.1, &b.1, t),
            C::lerp(&a.2, &b.2, t),
        )
    }
    /// Field-wise [`Varying::combine`].
    #[inline]
    fn combine(v: [&Self; 3], w: [f32; 3]) -> Self {
        (
            A::combine([&v[0].0, &v[1].0, &v[2].0], w),
            B::combine([&v[0].1, &v[1].1, &v[2].1], w),
            C::combine([&v[0].2, &v[1].2, &v[2].2], w),
        )
    }
}
