//! The numbers the equation is written over: one point (`f32`, `f64`) or [`LANES`] points
//! at once ([`F32s`]), with comparisons that give masks and a `select` that keeps the
//! scalar code's NaN rules.
//!
//! [`LANES`]: illume_math::lanes::LANES

use core::ops::{Add, BitAnd, Div, Mul, Neg, Sub};

use illume_math::lanes::{self, F32s};

/// A 3-vector of [`Num`]s, `(x, y, z)`.
pub type V3<N> = [N; 3];

/// What the lighting equation computes with: IEEE `+ - * /`, `sqrt`, comparisons giving a
/// [`Num::Mask`], and [`Num::select`].
///
/// For a scalar type the mask is a `bool` and `select` an `if`, so code written with
/// masks is the plain scalar code; for [`F32s`] every operation works across the lanes.
/// No fused multiply-add anywhere: a lane of [`F32s`] computes the bits of the `f32` code.
pub trait Num:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// One lane's scalar: `f32` (also for [`F32s`]) or `f64`.
    type Elem: Copy;
    /// A comparison's result: `bool`, or one flag per lane.
    type Mask: Copy + BitAnd<Output = Self::Mask>;
    /// `0`.
    const ZERO: Self;
    /// `1`.
    const ONE: Self;
    /// `2`.
    const TWO: Self;
    /// The largest finite value.
    const MAX: Self;
    /// `x` in every lane.
    fn splat(x: Self::Elem) -> Self;
    /// `x == 0` (of one scalar, e.g. an exponent).
    fn is_zero(x: Self::Elem) -> bool;
    /// `self > o` (false where either is NaN).
    fn gt(self, o: Self) -> Self::Mask;
    /// `self < o` (false where either is NaN).
    fn lt(self, o: Self) -> Self::Mask;
    /// `self >= o` (false where either is NaN).
    fn ge(self, o: Self) -> Self::Mask;
    /// `self == o` (false where either is NaN).
    fn eq(self, o: Self) -> Self::Mask;
    /// `self != o` (true where either is NaN).
    fn ne(self, o: Self) -> Self::Mask;
    /// `if m { a } else { b }`, per lane.
    fn select(m: Self::Mask, a: Self, b: Self) -> Self;
    /// Whether `m` holds in some lane (for a scalar: `m`).
    fn any(m: Self::Mask) -> bool;
    /// The correctly rounded square root.
    fn sqrt(self) -> Self;
    /// `clamp(x, 0, 1)` with NaN to 0: `if x > 0 { if x < 1 { x } else { 1 } } else { 0 }`.
    fn clamp01(self) -> Self;
}

macro_rules! scalar_num {
    ($S:ident) => {
        impl Num for $S {
            type Elem = $S;
            type Mask = bool;
            const ZERO: $S = 0.0;
            const ONE: $S = 1.0;
            const TWO: $S = 2.0;
            const MAX: $S = $S::MAX;
            #[inline(always)]
            fn splat(x: $S) -> $S {
                x
            }
            #[inline(always)]
            fn is_zero(x: $S) -> bool {
                x == 0.0
            }
            #[inline(always)]
            fn gt(self, o: $S) -> bool {
                self > o
            }
            #[inline(always)]
            fn lt(self, o: $S) -> bool {
                self < o
            }
            #[inline(always)]
            fn ge(self, o: $S) -> bool {
                self >= o
            }
            #[inline(always)]
            fn eq(self, o: $S) -> bool {
                self == o
            }
            #[inline(always)]
            fn ne(self, o: $S) -> bool {
                self != o
            }
            #[inline(always)]
            fn select(m: bool, a: $S, b: $S) -> $S {
                if m { a } else { b }
            }
            #[inline(always)]
            fn any(m: bool) -> bool {
                m
            }
            #[inline(always)]
            fn sqrt(self) -> $S {
                $S::sqrt(self)
            }
            #[inline(always)]
            fn clamp01(self) -> $S {
                if self > 0.0 {
                    if self < 1.0 { self } else { 1.0 }
                } else {
                    0.0
                }
            }
        }
    };
}
scalar_num!(f32);
scalar_num!(f64);

impl Num for F32s {
    type Elem = f32;
    type Mask = F32s;
    const ZERO: F32s = F32s::ZERO;
    const ONE: F32s = F32s::ONE;
    const TWO: F32s = F32s::splat(2.0);
    const MAX: F32s = F32s::MAX;
    #[inline(always)]
    fn splat(x: f32) -> F32s {
        F32s::splat(x)
    }
    #[inline(always)]
    fn is_zero(x: f32) -> bool {
        x == 0.0
    }
    #[inline(always)]
    fn gt(self, o: F32s) -> F32s {
        self.simd_gt(o)
    }
    #[inline(always)]
    fn lt(self, o: F32s) -> F32s {
        self.simd_lt(o)
    }
    #[inline(always)]
    fn ge(self, o: F32s) -> F32s {
        self.simd_ge(o)
    }
    #[inline(always)]
    fn eq(self, o: F32s) -> F32s {
        self.simd_eq(o)
    }
    #[inline(always)]
    fn ne(self, o: F32s) -> F32s {
        self.simd_ne(o)
    }
    #[inline(always)]
    fn select(m: F32s, a: F32s, b: F32s) -> F32s {
        m.select(a, b)
    }
    #[inline(always)]
    fn any(m: F32s) -> bool {
        m.any()
    }
    #[inline(always)]
    fn sqrt(self) -> F32s {
        F32s::sqrt(self)
    }
    #[inline(always)]
    fn clamp01(self) -> F32s {
        lanes::clamp01(self)
    }
}

/// `a.b = (a.x b.x + a.y b.y) + a.z b.z`, glam's order.
#[inline(always)]
pub(crate) fn dot<N: Num>(a: &V3<N>, b: &V3<N>) -> N {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// `a + b` per component.
#[inline(always)]
pub(crate) fn add<N: Num>(a: &V3<N>, b: &V3<N>) -> V3<N> {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

/// `a - b` per component.
#[inline(always)]
pub(crate) fn sub<N: Num>(a: &V3<N>, b: &V3<N>) -> V3<N> {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// `v s`.
#[inline(always)]
pub(crate) fn scale<N: Num>(v: &V3<N>, s: N) -> V3<N> {
    [v[0] * s, v[1] * s, v[2] * s]
}

/// `if m { v } else { 0 }` per component.
#[inline(always)]
pub(crate) fn keep<N: Num>(m: N::Mask, v: &V3<N>) -> V3<N> {
    v.map(|x| N::select(m, x, N::ZERO))
}

/// `max(x, 0)` with NaN to 0: `if x > 0 { x } else { 0 }`.
#[inline(always)]
pub(crate) fn max0<N: Num>(x: N) -> N {
    N::select(x.gt(N::ZERO), x, N::ZERO)
}

/// `min(x, MAX)` (NaN to MAX, as `f32::min`).
#[inline(always)]
pub(crate) fn min_max<N: Num>(x: N) -> N {
    N::select(x.lt(N::MAX), x, N::MAX)
}

/// `clamp(x, -MAX, MAX)` (NaN stays NaN).
#[inline(always)]
pub(crate) fn clamp_finite<N: Num>(x: N) -> N {
    let x = N::select(x.lt(-N::MAX), -N::MAX, x);
    N::select(x.gt(N::MAX), N::MAX, x)
}
