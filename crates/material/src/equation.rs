//! The lighting equation, written once: its terms as data ([`Term`]), the kinds of light
//! and light model it is specialised on ([`LightKind`], [`ModelKind`]), and one generic
//! body every kernel instantiates.
//!
//! ```text
//! primary   = e_cm + a_cm*a_cs                                   Emission, SceneAmbient
//!           + sum_i att_i * spot_i * ( a_cm*a_cli                Attenuation, Spot, Ambient
//!                                     + (n (.) VP_i) * d_cm*d_cli             Diffuse
//!                                     + f_i * (n (.) h_i)^s * s_cm*s_cli )    Specular
//! h_i       = normalize(VP_i + VP_e)            (HalfVector; Reflection: (r (.) VP_e)^s)
//! VP_e      = -normalize(V) under local_viewer, else (0, 0, 1)        LocalViewer
//! secondary = the specular terms under separate_specular, else 0     SecondaryColor
//! color     = clamp(clamp(primary) + clamp(secondary))              Clamp
//! ```
//!
//! The body is generic over two things:
//!
//! 1. **the number type** ([`Num`]): `f32` ([`crate::Lighting::eval`],
//!    [`crate::Specialised::eval`]), `f64` ([`crate::Lighting::eval_f64`]) or
//!    [`illume_math::lanes::F32s`] ([`crate::Specialised::eval_lanes`], sixteen points
//!    at once). Branches are written as masks and [`Num::select`]; for a scalar they
//!    are the plain `if`s (the compiler folds a `select` on a condition already tested);
//! 2. **what is known** about each light and the model ([`LightKind`], [`ModelKind`]):
//!    the general kernel passes what it learns at run time, the specialised kernel a
//!    constant per monomorphised instance (so a feature the scene does not use costs
//!    nothing), and **how `pow` and `1/sqrt` are computed** ([`Arithmetic`]: [`Exact`],
//!    the lane kernel's `pow` by squaring or polynomials, or the speed-against-error
//!    report's approximations).
//!
//! A kernel evaluates a point as `begin`, `light_term` for each light, `finish` (crate
//! private: the kernels are the public API).
//!
//! Under `GL_COLOR_MATERIAL` the material colours the mode names are a per-point input
//! (a tint, crate private): the body multiplies the light's own colour by the point's
//! colour where it would read the plan's product `x_cm x_cli` (announced with
//! [`Arithmetic::tracked`], checked against [`crate::ColorMaterial::tracks`]); a kernel
//! without tracking is instantiated without it.
//!
//! Each term the body evaluates is announced with [`Arithmetic::term`] (a no-op except
//! for a test's recorder); the tests check that the body evaluates exactly the terms
//! [`Term::applies`] lists, for every kind and model, and the GLSL of the Mesa phong
//! programs (`illume_mesa::phong`) is generated term by term from the same table.
//!
//! The degenerate rules are the crate docs' (in this order): a light whose
//! `att * spot` is 0 or NaN adds nothing; `att * spot` is clamped to finite; a NaN
//! `n . VP` is not `> 0` (no diffuse, no specular); `n . VP` and the specular factor
//! saturate at the largest finite float; the clamps map NaN to 0.

mod num;
pub(crate) mod tint;

pub use num::{Num, V3};
pub(crate) use num::{add, clamp_finite, dot, keep, max0, min_max, scale, sub};
pub(crate) use tint::{Tint, Tinted, Untinted};

/// One term of the lighting equation (GL 2.1 section 2.14.1).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Term {
    /// `e_cm`, the material emission.
    Emission,
    /// `a_cm * a_cs`, the material ambient times the light model ambient.
    SceneAmbient,
    /// `att_i = 1 / (kc + kl d + kq d^2)` with `d = |P_i - V|` (positional lights only;
    /// the constant `1/kc` when `kl = kq = 0`). Zero denominator: the largest finite
    /// float; NaN: 0.
    Attenuation,
    /// `spot_i = max(t, 0)^e` when `t = (-VP_i) . normalize(s_i) >= cos(cutoff)`, else 0
    /// (spotlights only; a zero spot direction gives 0, `x^0 = 1`).
    Spot,
    /// `a_cm * a_cli`.
    Ambient,
    /// `(n (.) VP_i) d_cm d_cli`, only where `n . VP_i > 0`.
    Diffuse,
    /// `f_i (x)^s s_cm s_cli` with `f_i = 1` exactly where `n . VP_i > 0`, `x^0 = 1`;
    /// `x` is [`Term::HalfVector`]'s or [`Term::Reflection`]'s.
    Specular,
    /// `x = n (.) h_i`, `h_i = normalize(VP_i + VP_e)` (zero when the sum is zero): GL's.
    HalfVector,
    /// `x = r (.) VP_e`, `r = 2 (n . VP_i) n - VP_i`: the seed's Phong term.
    Reflection,
    /// `VP_e = -normalize(V)` (else `(0, 0, 1)`).
    LocalViewer,
    /// The specular terms go to the secondary colour (`separate_specular`).
    SecondaryColor,
    /// `color = clamp(clamp(primary) + clamp(secondary))`, alpha `clamp(d_cm.a)`.
    Clamp,
}

impl Term {
    /// Every term, in the order of the equation.
    pub const ALL: [Term; 12] = [
        Term::Emission,
        Term::SceneAmbient,
        Term::Attenuation,
        Term::Spot,
        Term::Ambient,
        Term::Diffuse,
        Term::Specular,
        Term::HalfVector,
        Term::Reflection,
        Term::LocalViewer,
        Term::SecondaryColor,
        Term::Clamp,
    ];

    /// Whether the term is part of the equation for a light of kind `light` (`None`: the
    /// terms of the point, outside the sum over lights) under `model`.
    ///
    /// This is the table every kernel is checked against.
    #[must_use]
    pub fn applies(self, light: Option<LightKind>, model: ModelKind) -> bool {
        match (self, light) {
            (Term::Emission | Term::SceneAmbient | Term::Clamp, None) => true,
            (Term::LocalViewer, None) => model.local_viewer,
            (Term::Attenuation, Some(k)) => k.positional,
            (Term::Spot, Some(k)) => k.spot,
            (Term::Ambient | Term::Diffuse, Some(_)) => true,
            (Term::Specular, Some(k)) => k.specular,
            (Term::HalfVector, Some(k)) => k.specular && !model.reflection,
            (Term::Reflection, Some(k)) => k.specular && model.reflection,
            (Term::SecondaryColor, Some(k)) => k.specular && model.separate_specular,
            _ => false,
        }
    }

    /// The terms that apply (see [`Term::applies`]), in the order of [`Term::ALL`].
    pub fn all_applying(light: Option<LightKind>, model: ModelKind) -> impl Iterator<Item = Term> {
        Term::ALL
            .into_iter()
            .filter(move |t| t.applies(light, model))
    }
}

/// What a kernel knows about one light, as named flags.
///
/// The general kernel knows only the light ([`LightKind::of`]); the specialised one also
/// the material ([`LightKind::planned`]: a black specular product drops the specular
/// term, a directional light under an infinite viewer has a constant half vector).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct LightKind {
    /// Eye-space `w != 0`: `VP` and the attenuation depend on the point.
    pub positional: bool,
    /// `spot_cutoff != 180`: the spot factor applies.
    pub spot: bool,
    /// `kl != 0` or `kq != 0` (positional only): the attenuation depends on the distance.
    pub attenuated: bool,
    /// The specular term is evaluated (`s_cm s_cli` may be non-zero).
    pub specular: bool,
    /// `h` is the light's constant (directional light, infinite viewer, half vector).
    pub constant_h: bool,
}

/// Shorthand for the table of [`LightKind::ALL`].
const fn k(
    positional: bool,
    spot: bool,
    attenuated: bool,
    specular: bool,
    constant_h: bool,
) -> LightKind {
    LightKind {
        positional,
        spot,
        attenuated,
        specular,
        constant_h,
    }
}

impl LightKind {
    /// Every kind the specialised kernels are monomorphised for (`attenuated` only for
    /// positional lights, `constant_h` only for directional ones with a specular term),
    /// as `k(positional, spot, attenuated, specular, constant_h)`.
    pub const ALL: [LightKind; 14] = [
        k(false, false, false, false, false),
        k(false, false, false, true, false),
        k(false, false, false, true, true),
        k(false, true, false, false, false),
        k(false, true, false, true, false),
        k(false, true, false, true, true),
        k(true, false, false, false, false),
        k(true, false, false, true, false),
        k(true, false, true, false, false),
        k(true, false, true, true, false),
        k(true, true, false, false, false),
        k(true, true, false, true, false),
        k(true, true, true, false, false),
        k(true, true, true, true, false),
    ];

    /// What the light alone tells: positional, spot and attenuated as the light says,
    /// specular always evaluated, no constant half vector.
    #[must_use]
    pub fn of(light: &illume_light::EyeLight) -> LightKind {
        LightKind {
            positional: light.is_positional(),
            spot: light.is_spot(),
            attenuated: light.is_positional() && light.is_attenuated(),
            specular: true,
            constant_h: false,
        }
    }

    /// The f64 light's [`LightKind::of`].
    #[must_use]
    pub fn of_f64(light: &illume_light::EyeLight64) -> LightKind {
        LightKind {
            positional: light.is_positional(),
            spot: light.is_spot(),
            attenuated: light.is_positional() && light.is_attenuated(),
            specular: true,
            constant_h: false,
        }
    }

    /// [`LightKind::of`] refined by the material and model: `specular` only when
    /// `s_cm s_cli` is not zero, `constant_h` for a directional light with a specular
    /// term under `infinite_h` (infinite viewer and half-vector model). One of
    /// [`LightKind::ALL`].
    #[must_use]
    pub fn planned(light: &illume_light::EyeLight, specular: bool, infinite_h: bool) -> LightKind {
        let positional = light.is_positional();
        LightKind {
            positional,
            spot: light.is_spot(),
            attenuated: positional && light.is_attenuated(),
            specular,
            constant_h: !positional && specular && infinite_h,
        }
    }

    /// The position in [`LightKind::ALL`] of `self` with the flags that do not apply
    /// cleared (`attenuated` of a directional light; `constant_h` of a positional light
    /// or of one without specular term): `spot * 3 + specular * (1 + constant_h)` for
    /// a directional light, `6 + spot * 4 + attenuated * 2 + specular` for a
    /// positional one. Always in `0..14`; `LightKind::ALL[k.index()] == k` for every
    /// kind [`LightKind::planned`] makes (tested).
    #[must_use]
    pub const fn index(self) -> usize {
        if self.positional {
            6 + (self.spot as usize) * 4 + (self.attenuated as usize) * 2 + self.specular as usize
        } else if self.specular {
            (self.spot as usize) * 3 + 1 + self.constant_h as usize
        } else {
            (self.spot as usize) * 3
        }
    }
}

/// What a kernel knows about the light model and specular term, as named flags.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub struct ModelKind {
    /// `GL_LIGHT_MODEL_LOCAL_VIEWER`: `VP_e = -normalize(V)`.
    pub local_viewer: bool,
    /// `GL_SEPARATE_SPECULAR_COLOR`: specular to the secondary colour.
    pub separate_specular: bool,
    /// The seed's reflection term instead of GL's half vector.
    pub reflection: bool,
}

impl ModelKind {
    /// Every model, indexed by `local_viewer * 4 + separate_specular * 2 + reflection`.
    pub const ALL: [ModelKind; 8] = {
        let mut all = [ModelKind {
            local_viewer: false,
            separate_specular: false,
            reflection: false,
        }; 8];
        let mut i = 0;
        while i < 8 {
            all[i] = ModelKind {
                local_viewer: i & 4 != 0,
                separate_specular: i & 2 != 0,
                reflection: i & 1 != 0,
            };
            i += 1;
        }
        all
    };

    /// The model of `lighting`.
    #[must_use]
    pub fn of(lighting: &crate::Lighting) -> ModelKind {
        ModelKind {
            local_viewer: lighting.model.local_viewer,
            separate_specular: lighting.model.separate_specular,
            reflection: lighting.specular_model == crate::SpecularModel::Reflection,
        }
    }

    /// The position of `self` in [`ModelKind::ALL`].
    #[must_use]
    pub const fn index(self) -> usize {
        (self.local_viewer as usize) * 4
            + (self.separate_specular as usize) * 2
            + self.reflection as usize
    }
}

/// How the equation computes `x^s`, normalisations and `VP`: the part kernels may do
/// differently ([`Exact`] is the reference's).
///
/// A method may return `None` to say it cannot evaluate this input (the lane kernel
/// does, for a group with a degenerate lane); the kernel then evaluates it otherwise
/// (the lane kernel lane by lane with the scalar one, [`crate::Lighting::eval_with`]
/// with [`Exact`]).
pub trait Arithmetic<N: Num> {
    /// `x^s` for `x >= 0` (a clamped dot product) and `s != 0`.
    fn pow(&self, x: N, s: N::Elem) -> N;
    /// `v` normalised, zero when it has no direction (the half vector).
    fn normalize_or_zero(&self, v: V3<N>) -> V3<N>;
    /// `VP_e = -normalize(V)` under a local viewer, from the point `V`.
    fn to_viewer(&self, point: V3<N>) -> Option<V3<N>>;
    /// `(VP, d)` of a positional light from `d = P - V` and `len2 = d.d`.
    fn to_light(&self, d: V3<N>, len2: N) -> Option<(V3<N>, N)>;
    /// Called with each term as the equation evaluates it (to check the kernels against
    /// the table of [`Term::applies`]); does nothing by default.
    #[inline(always)]
    fn term(&self, term: Term) {
        let _ = term;
    }
    /// Called with each term whose material colour the body reads from the point's
    /// tracked colour (`GL_COLOR_MATERIAL`, [`crate::ColorMaterial::tracks`]) rather
    /// than from the plan; does nothing by default.
    #[inline(always)]
    fn tracked(&self, term: Term) {
        let _ = term;
    }
}

/// The reference arithmetic: `powf`, [`illume_math::normalize_or_zero`] (and its f64
/// twin), `VP = d (1 / sqrt(d.d))` and `|d| = sqrt(d.d)` (the general rules of
/// `illume_light` for a degenerate `d.d`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Exact;

macro_rules! exact {
    ($S:ident, $V3:ident, $math:path) => {
        impl Arithmetic<$S> for Exact {
            #[inline(always)]
            fn pow(&self, x: $S, s: $S) -> $S {
                x.powf(s)
            }
            #[inline(always)]
            fn normalize_or_zero(&self, v: V3<$S>) -> V3<$S> {
                use $math as m;
                m::normalize_or_zero(illume_math::$V3::from_array(v)).to_array()
            }
            #[inline(always)]
            fn to_viewer(&self, point: V3<$S>) -> Option<V3<$S>> {
                let v = <Exact as Arithmetic<$S>>::normalize_or_zero(self, point);
                Some(v.map(|x| -x))
            }
            #[inline(always)]
            fn to_light(&self, d: V3<$S>, len2: $S) -> Option<(V3<$S>, $S)> {
                if (<$S>::MIN_POSITIVE..<$S>::INFINITY).contains(&len2) {
                    let len = len2.sqrt();
                    Some((scale(&d, 1.0 / len), len))
                } else {
                    Some(degenerate_to_light(d, len2))
                }
            }
        }

        /// `(VP, |d|)` for a degenerate `d.d` (zero, denormal, huge, NaN): the general
        /// rules of `direction_to_light_or_zero` and `distance`. Out of line: kept out
        /// of the kernels' hot loops.
        #[cold]
        #[inline(never)]
        fn degenerate_to_light(d: V3<$S>, len2: $S) -> (V3<$S>, $S) {
            use $math as m;
            let vp = m::normalize_or_zero(illume_math::$V3::from_array(d)).to_array();
            (vp, len2.sqrt())
        }
    };
}
mod exact32 {
    use super::*;
    exact!(f32, Vec3, illume_math);
}
mod exact64 {
    use super::*;
    exact!(f64, DVec3, illume_math::f64);
}

/// One light as the body reads it: the products with the material, the light's
/// geometry and factors, in the number type `N`.
///
/// Implemented by the specialised plans (everything precomputed) and by the general
/// kernel's view of an eye-space light and a material (computed when read).
pub(crate) trait Source<N: Num> {
    /// `a_cm * a_cli`.
    fn ambient(&self) -> V3<N>;
    /// `d_cm * d_cli`.
    fn diffuse(&self) -> V3<N>;
    /// `s_cm * s_cli`.
    fn specular(&self) -> V3<N>;
    /// `a_cli`, the light's own ambient (the constant of a tracked ambient colour).
    fn light_ambient(&self) -> V3<N>;
    /// `d_cli`, the light's own diffuse (the constant of a tracked diffuse colour).
    fn light_diffuse(&self) -> V3<N>;
    /// `s_cli`, the light's own specular (the constant of a tracked specular colour).
    fn light_specular(&self) -> V3<N>;
    /// The eye-space position `P` (positional lights).
    fn position(&self) -> V3<N>;
    /// `VP` of a directional light.
    fn direction(&self) -> V3<N>;
    /// The constant `h = normalize(VP + (0, 0, 1))` (directional, [`LightKind::constant_h`]).
    fn half_vector(&self) -> V3<N>;
    /// `1/kc`: the attenuation of a positional light that is not [`LightKind::attenuated`].
    fn constant_attenuation(&self) -> N;
    /// `(kc, kl, kq)`.
    fn attenuation_factors(&self) -> [N; 3];
    /// `normalize(spot_direction)`, `None` when it is zero.
    fn spot_axis(&self) -> Option<V3<N>>;
    /// `cos(cutoff)`.
    fn cos_cutoff(&self) -> N;
    /// The spot exponent `e`.
    fn spot_exponent(&self) -> N::Elem;
    /// The spot factor of a directional spotlight (the same at every point).
    #[inline(always)]
    fn directional_spot<A: Arithmetic<N>>(&self, ops: &A) -> N
    where
        Self: Sized,
    {
        spot_factor(self, ops, &self.direction())
    }
}

/// [`Term::Spot`]: `max(t, 0)^e` where `t = -VP . axis >= cos(cutoff)`, else 0; 0 for a
/// zero axis; `x^0 = 1`. (A NaN `t` is outside the cone.)
#[inline(always)]
pub(crate) fn spot_factor<N: Num, S: Source<N>, A: Arithmetic<N>>(
    light: &S,
    ops: &A,
    vp: &V3<N>,
) -> N {
    let Some(axis) = light.spot_axis() else {
        return N::ZERO;
    };
    let t = -dot(vp, &axis);
    let inside = t.ge(light.cos_cutoff());
    let e = light.spot_exponent();
    if N::is_zero(e) {
        N::select(inside, N::ONE, N::ZERO)
    } else if N::any(inside) {
        N::select(inside, ops.pow(max0(t), e), N::ZERO)
    } else {
        N::ZERO
    }
}

/// [`Term::Attenuation`] at `distance` for an attenuated light: `1 / (kc + kl d + kq d^2)`
/// saturating (`+-0 -> MAX`, NaN -> 0, clamped to `[-MAX, MAX]`), `illume_light`'s rule.
#[inline(always)]
pub(crate) fn attenuation<N: Num, S: Source<N>>(light: &S, distance: N) -> N {
    let [kc, kl, kq] = light.attenuation_factors();
    let d = distance;
    let x = kc + kl * d + kq * d * d;
    let r = clamp_finite(N::ONE / x);
    let r = N::select(x.ne(x), N::ZERO, r);
    N::select(x.eq(N::ZERO), N::MAX, r)
}

/// The point the equation is evaluated at: `V`, `n` (already flipped for a back face),
/// `VP_e` and the shininess.
#[derive(Clone, Copy, Debug)]
pub(crate) struct At<N: Num> {
    pub p: V3<N>,
    pub n: V3<N>,
    pub ve: V3<N>,
    pub shininess: N::Elem,
}

/// The two sums, before their clamps.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Sums<N: Num> {
    pub primary: V3<N>,
    pub secondary: V3<N>,
}

/// `e_cm + a_cm a_cs` ([`Term::Emission`], [`Term::SceneAmbient`]), evaluated first.
#[inline(always)]
pub(crate) fn scene_color<V>(emission: V, a_cm: V, a_cs: V) -> V
where
    V: core::ops::Add<Output = V> + core::ops::Mul<Output = V>,
{
    emission + a_cm * a_cs
}

/// The lit alpha `clamp(d_cm.a)` ([`Term::Clamp`]).
#[inline(always)]
pub(crate) fn lit_alpha<N: Num>(diffuse_alpha: N) -> N {
    diffuse_alpha.clamp01()
}

/// The start of the equation at one point (or group): `VP_e` and the sums started at
/// `base = e_cm + a_cm a_cs` ([`scene_color`]). The kernel then adds every light with
/// [`light_term`] and ends with [`finish`]. `None` when `ops` gives up.
///
/// (A loop written by each kernel between the two, rather than a closure passed in:
/// LLVM does not always inline a closure holding fifteen monomorphised light terms, and
/// the sums then live in memory.)
#[inline(always)]
pub(crate) fn begin<N: Num, A: Arithmetic<N>>(
    model: ModelKind,
    ops: &A,
    base: V3<N>,
    p: V3<N>,
    n: V3<N>,
    shininess: N::Elem,
) -> Option<(At<N>, Sums<N>)> {
    ops.term(Term::Emission);
    ops.term(Term::SceneAmbient);
    let ve = if model.local_viewer {
        ops.term(Term::LocalViewer);
        ops.to_viewer(p)?
    } else {
        [N::ZERO, N::ZERO, N::ONE]
    };
    let at = At {
        p,
        n,
        ve,
        shininess,
    };
    let sums = Sums {
        primary: base,
        secondary: [N::ZERO; 3],
    };
    Some((at, sums))
}

/// The end of the equation: `(clamp(primary), clamp(secondary))` ([`Term::Clamp`]).
#[inline(always)]
pub(crate) fn finish<N: Num, A: Arithmetic<N>>(ops: &A, sums: &Sums<N>) -> (V3<N>, V3<N>) {
    ops.term(Term::Clamp);
    (sums.primary.map(N::clamp01), sums.secondary.map(N::clamp01))
}

/// One light's term `att * spot * (ambient + diffuse + specular)`, added to `sums`:
/// [`light_reach`], then [`light_shade`] when the light reaches a lane.
///
/// `kind` and `model` are what the kernel knows; the specialised kernels pass constants
/// (each instance then keeps only its own branches). `None` when `ops` gives up.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(crate) fn light_term<N: Num, S: Source<N>, A: Arithmetic<N>, T: Tint<N>>(
    kind: LightKind,
    model: ModelKind,
    light: &S,
    ops: &A,
    tint: &T,
    at: &At<N>,
    sums: &mut Sums<N>,
) -> Option<()> {
    if let Some(reach) = light_reach(kind, light, ops, &at.p)? {
        light_shade(kind, model, light, ops, tint, at, &reach, sums);
    }
    Some(())
}

/// What of a light reaches the point `p`: `VP` and `att * spot`, the part of the light's
/// term that does not depend on the normal.
pub(crate) struct Reach<N: Num> {
    /// `VP`, the unit vector to the light.
    pub vp: V3<N>,
    /// `att * spot`.
    pub scale_factor: N,
    /// The lanes (the point) the light reaches: `att * spot` neither 0 nor NaN.
    pub live: N::Mask,
}

/// The first half of [`light_term`]: `VP` ([`Term::Attenuation`] for a positional light)
/// and `att * spot` ([`Term::Spot`]) at `p`. `Some(None)` when the light reaches no lane
/// (`att * spot` 0 or NaN everywhere: it adds nothing), `None` when `ops` gives up.
#[inline(always)]
pub(crate) fn light_reach<N: Num, S: Source<N>, A: Arithmetic<N>>(
    kind: LightKind,
    light: &S,
    ops: &A,
    p: &V3<N>,
) -> Option<Option<Reach<N>>> {
    let (vp, scale_factor) = if kind.positional {
        ops.term(Term::Attenuation);
        let d = sub(&light.position(), p);
        let len2 = dot(&d, &d);
        let (vp, distance) = ops.to_light(d, len2)?;
        let att = if kind.attenuated {
            attenuation(light, distance)
        } else {
            light.constant_attenuation()
        };
        if kind.spot {
            ops.term(Term::Spot);
            (vp, att * spot_factor(light, ops, &vp))
        } else {
            (vp, att)
        }
    } else if kind.spot {
        ops.term(Term::Spot);
        (light.direction(), light.directional_spot(ops))
    } else {
        (light.direction(), N::ONE)
    };
    let live = scale_factor.ne(N::ZERO) & scale_factor.eq(scale_factor);
    Some(N::any(live).then_some(Reach {
        vp,
        scale_factor,
        live,
    }))
}

/// The second half of [`light_term`]: ambient, diffuse and specular with the normal
/// `at.n`, scaled by `att * spot` and added to `sums` in the lanes `reach.live`. The
/// material colours `tint` tracks are its colour times the light's ([`tint::product`]).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(crate) fn light_shade<N: Num, S: Source<N>, A: Arithmetic<N>, T: Tint<N>>(
    kind: LightKind,
    model: ModelKind,
    light: &S,
    ops: &A,
    tint: &T,
    at: &At<N>,
    reach: &Reach<N>,
    sums: &mut Sums<N>,
) {
    let (vp, scale_factor, live) = (reach.vp, reach.scale_factor, reach.live);
    let s = clamp_finite(scale_factor);
    ops.term(Term::Ambient);
    ops.term(Term::Diffuse);
    let n_dot_vp = dot(&at.n, &vp);
    // f_i: the lit side, strictly (NaN is not > 0).
    let lit = n_dot_vp.gt(N::ZERO);
    let mut sum = tint::product(ops, tint, Term::Ambient, light.ambient(), || {
        light.light_ambient()
    });
    if kind.specular {
        ops.term(Term::Specular);
        if model.reflection {
            ops.term(Term::Reflection);
        } else {
            ops.term(Term::HalfVector);
        }
        if model.separate_specular {
            ops.term(Term::SecondaryColor);
        }
    }
    // Diffuse and specular only on the lit side (a scalar kernel skips them).
    if N::any(lit) {
        let d = tint::product(ops, tint, Term::Diffuse, light.diffuse(), || {
            light.light_diffuse()
        });
        let diffuse = keep(lit, &scale(&d, min_max(n_dot_vp)));
        sum = add(&sum, &diffuse);
        if kind.specular {
            let base = if model.reflection {
                // r = n (2 (VP . n)) - VP: illume_math::reflect.
                let r = sub(&scale(&at.n, N::TWO * n_dot_vp), &vp);
                max0(dot(&r, &at.ve))
            } else if kind.constant_h {
                max0(dot(&at.n, &light.half_vector()))
            } else {
                max0(dot(&at.n, &ops.normalize_or_zero(add(&vp, &at.ve))))
            };
            let f = if N::is_zero(at.shininess) {
                N::ONE
            } else {
                min_max(ops.pow(base, at.shininess))
            };
            let sp = tint::product(ops, tint, Term::Specular, light.specular(), || {
                light.light_specular()
            });
            let spec = keep(lit, &scale(&sp, f));
            if model.separate_specular {
                sums.secondary = add(&sums.secondary, &keep(live, &scale(&spec, s)));
            } else {
                sum = add(&sum, &spec);
            }
        }
    }
    let sum = if kind.positional || kind.spot {
        scale(&sum, s)
    } else {
        sum
    };
    sums.primary = add(&sums.primary, &keep(live, &sum));
}

#[cfg(test)]
mod tests;
