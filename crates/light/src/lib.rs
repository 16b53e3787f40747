//! OpenGL lights (`glLight*`): the state of one light and what it contributes at a surface point.
//!
//! Conventions:
//!
//! 1. **[`Light`] is GL state as specified**, in the coordinates of the
//!    modelview current when `glLightfv(GL_POSITION / GL_SPOT_DIRECTION)` is
//!    called. [`Light::validate`] checks GL's ranges (spec section 2.14.2).
//! 2. **[`EyeLight`] is a light placed in eye space** by
//!    [`Light::to_eye`]`(modelview)` (spec section 2.14.2, GL-REFERENCE.md
//!    section 3): the position is transformed by the whole matrix as a point
//!    and, when positional (eye-space `w != 0`), divided by `w`; the spot
//!    direction is transformed by the upper-left 3x3 (not its inverse
//!    transpose) and normalised only for use. The modelview you pass
//!    expresses the seed's three cases:
//!    - a light **fixed to the camera** (a headlight): the identity,
//!      `Mat4::IDENTITY`;
//!    - a light **fixed in the scene**: the camera (`gluLookAt`) matrix;
//!    - a light **moving with an object**: the camera matrix times the
//!      object's model transform, re-placed whenever the object moves.
//! 3. **Everything an `EyeLight` needs per point is precomputed**: the
//!    normalised direction of a directional light, the normalised spot axis,
//!    `cos(cutoff)`, `1/kc`, and the flags positional / spot / attenuated.
//!    [`EyeLight::sample`] then gives a [`LightSample`] per surface point:
//!    unit vector to the light `VP`, distance `d`, attenuation
//!    `1 / (kc + kl d + kq d^2)` and spot factor.
//! 4. **f64 twin.** [`EyeLight64`] and [`LightSample64`] are the same in f64
//!    (same formulas, same rules); [`Light::to_eye_f64`] places a light with
//!    an f64 modelview, [`EyeLight::to_f64`] widens an already placed one.
//! 5. **Total.** Evaluation never panics; degenerate input follows these rules:
//!    - *point at the light* (`d = 0`): `VP = 0` (no direction), so diffuse
//!      and specular drop out; attenuation is `1/kc`; the spot factor uses
//!      `t = 0` (inside only for cutoff 90, giving `0^e`);
//!    - *zero spot direction* (or one with infinite/NaN components) on a
//!      spotlight: there is no cone, the spot factor is 0 everywhere (the
//!      light contributes nothing), which is what Mesa computes; a denormal
//!      but non-zero direction is normalised (see `illume_math`);
//!    - *zero attenuation denominator* (`kc + kl d + kq d^2 = 0`, e.g.
//!      attenuation (0,0,0), or `kc = 0` at `d = 0`): GL leaves it undefined
//!      and Mesa gets `inf` (D6). We saturate: the attenuation is the largest
//!      finite float, so every non-zero light colour channel saturates to 1
//!      after the final clamp while zero channels stay 0 (no `0 * inf = NaN`);
//!    - a NaN attenuation (NaN distance or factors) is 0; a NaN spot
//!      cosine `t` is outside the cone (spot factor 0);
//!    - cutoff exactly 90 uses `cos = 0` exactly, so f32 and f64 agree on
//!      the boundary `t = 0`.
//!
//! # Example
//!
//! ```
//! use illume_light::Light;
//! use illume_math::{Mat4, Vec3, Vec4};
//!
//! // A spotlight at (0, 0, 5) in the scene, pointing down -z, 30 degree cone;
//! // the camera is moved back by 10: the light is fixed in the scene.
//! let light = Light {
//!     position: Vec4::new(0.0, 0.0, 5.0, 1.0),
//!     spot_cutoff: 30.0,
//!     spot_exponent: 2.0,
//!     linear_attenuation: 0.5,
//!     ..Light::gl_default(0)
//! };
//! light.validate().unwrap();
//! let camera = Mat4::from_translation(Vec3::new(0.0, 0.0, -10.0));
//! let eye = light.to_eye(camera);
//! assert_eq!(eye.position(), Vec4::new(0.0, 0.0, -5.0, 1.0));
//!
//! // A surface point on the axis, 2 units below the light.
//! let s = eye.sample(Vec3::new(0.0, 0.0, -7.0));
//! assert_eq!(s.to_light, Vec3::Z);
//! assert_eq!(s.distance, 2.0);
//! assert_eq!(s.attenuation, 0.5); // 1 / (1 + 0.5 * 2)
//! assert_eq!(s.spot, 1.0); // on the axis: 1^2
//! ```

use core::fmt;

use illume_math::{DMat3, DMat4, DVec3, DVec4, Mat3, Mat4, Vec3, Vec4};

/// The state of one OpenGL light, as `glLightfv(GL_LIGHT0 + i, ...)` sets it.
///
/// `position` and `spot_direction` are as specified, in the coordinates of the
/// modelview current when they are set; [`Light::to_eye`] places them in eye
/// space. Colours are not clamped (GL clamps only the final colour).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light {
    /// `GL_AMBIENT`, RGBA; default (0, 0, 0, 1).
    #[doc(alias = "GL_AMBIENT")]
    pub ambient: Vec4,
    /// `GL_DIFFUSE`, RGBA; default (1, 1, 1, 1) for LIGHT0, (0, 0, 0, 1) for the others.
    #[doc(alias = "GL_DIFFUSE")]
    pub diffuse: Vec4,
    /// `GL_SPECULAR`, RGBA; default (1, 1, 1, 1) for LIGHT0, (0, 0, 0, 1) for the others.
    #[doc(alias = "GL_SPECULAR")]
    pub specular: Vec4,
    /// `GL_POSITION`, homogeneous: w = 0 directional, otherwise positional; default (0, 0, 1, 0).
    #[doc(alias = "GL_POSITION")]
    pub position: Vec4,
    /// `GL_SPOT_DIRECTION`; default (0, 0, -1). Need not be unit: normalised when used.
    #[doc(alias = "GL_SPOT_DIRECTION")]
    pub spot_direction: Vec3,
    /// `GL_SPOT_EXPONENT`, 0..=128; default 0.
    #[doc(alias = "GL_SPOT_EXPONENT")]
    pub spot_exponent: f32,
    /// `GL_SPOT_CUTOFF` in degrees, 0..=90 or 180 (no spotlight); default 180.
    #[doc(alias = "GL_SPOT_CUTOFF")]
    pub spot_cutoff: f32,
    /// `GL_CONSTANT_ATTENUATION` `kc`, >= 0; default 1.
    #[doc(alias = "GL_CONSTANT_ATTENUATION")]
    pub constant_attenuation: f32,
    /// `GL_LINEAR_ATTENUATION` `kl`, >= 0; default 0.
    #[doc(alias = "GL_LINEAR_ATTENUATION")]
    pub linear_attenuation: f32,
    /// `GL_QUADRATIC_ATTENUATION` `kq`, >= 0; default 0.
    #[doc(alias = "GL_QUADRATIC_ATTENUATION")]
    pub quadratic_attenuation: f32,
}

impl Light {
    /// GL's defaults for `GL_LIGHT0 + index` (LIGHT0: white diffuse and specular; others black).
    ///
    /// Ambient (0,0,0,1); diffuse and specular (1,1,1,1) for index 0 and
    /// (0,0,0,1) otherwise; position (0,0,1,0) (directional, toward +z);
    /// spot direction (0,0,-1), exponent 0, cutoff 180; attenuation (1,0,0).
    /// Every index other than 0 (including ones past `GL_MAX_LIGHTS` = 8)
    /// gets the black defaults.
    pub fn gl_default(index: u8) -> Light {
        let white = if index == 0 {
            Vec4::ONE
        } else {
            Vec4::new(0.0, 0.0, 0.0, 1.0)
        };
        Light {
            ambient: Vec4::new(0.0, 0.0, 0.0, 1.0),
            diffuse: white,
            specular: white,
            position: Vec4::new(0.0, 0.0, 1.0, 0.0),
            spot_direction: Vec3::new(0.0, 0.0, -1.0),
            spot_exponent: 0.0,
            spot_cutoff: 180.0,
            constant_attenuation: 1.0,
            linear_attenuation: 0.0,
            quadratic_attenuation: 0.0,
        }
    }

    /// Checks GL's ranges (the cases where glLight raises GL_INVALID_VALUE).
    ///
    /// Valid: spot exponent in `0..=128`, spot cutoff in `0..=90` or exactly
    /// `180`, each attenuation factor `>= 0`. NaN is invalid everywhere;
    /// `-0.0` counts as 0 and is valid. The first failing check, in field
    /// order (exponent, cutoff, constant, linear, quadratic), is returned.
    /// Colours, position and direction are not range-checked (GL does not).
    pub fn validate(&self) -> Result<(), LightError> {
        let e = self.spot_exponent;
        if !(0.0..=128.0).contains(&e) {
            return Err(LightError::SpotExponent(e));
        }
        let c = self.spot_cutoff;
        if !((0.0..=90.0).contains(&c) || c == 180.0) {
            return Err(LightError::SpotCutoff(c));
        }
        let non_negative = |k: f32| k >= 0.0; // false for NaN
        if !non_negative(self.constant_attenuation) {
            return Err(LightError::ConstantAttenuation(self.constant_attenuation));
        }
        if !non_negative(self.linear_attenuation) {
            return Err(LightError::LinearAttenuation(self.linear_attenuation));
        }
        if !non_negative(self.quadratic_attenuation) {
            return Err(LightError::QuadraticAttenuation(self.quadratic_attenuation));
        }
        Ok(())
    }

    /// Places the light in eye space under `modelview` (f32).
    ///
    /// `P_e = M P`, then `P_e / P_e.w` when `P_e.w != 0` (positional; w
    /// becomes 1); a directional light (`P_e.w == 0`) keeps `P_e.xyz` and
    /// `w = 0`. Spot direction `s_e = M3 s` with `M3` the upper-left 3x3 of
    /// `M`, normalised only for use. Which matrix to pass for a light fixed
    /// to the camera, fixed in the scene or moving with an object: see the
    /// crate docs.
    ///
    /// See also [`Light::to_eye_f64`].
    pub fn to_eye(&self, modelview: Mat4) -> EyeLight {
        let p = modelview * self.position;
        let s = Mat3::from_mat4(modelview) * self.spot_direction;
        EyeLight::from_eye_space(
            self.ambient,
            self.diffuse,
            self.specular,
            p,
            s,
            [
                self.spot_exponent,
                self.spot_cutoff,
                self.constant_attenuation,
                self.linear_attenuation,
                self.quadratic_attenuation,
            ],
        )
    }

    /// Places the light in eye space under an f64 `modelview`: [`Light::to_eye`] in f64.
    ///
    /// The f32 state is widened exactly, then transformed and divided in f64.
    pub fn to_eye_f64(&self, modelview: DMat4) -> EyeLight64 {
        let p = modelview * self.position.as_dvec4();
        let s = DMat3::from_mat4(modelview) * self.spot_direction.as_dvec3();
        EyeLight64::from_eye_space(
            self.ambient.as_dvec4(),
            self.diffuse.as_dvec4(),
            self.specular.as_dvec4(),
            p,
            s,
            [
                f64::from(self.spot_exponent),
                f64::from(self.spot_cutoff),
                f64::from(self.constant_attenuation),
                f64::from(self.linear_attenuation),
                f64::from(self.quadratic_attenuation),
            ],
        )
    }
}

/// A value outside GL's range; the variant carries the bad value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LightError {
    /// spot exponent outside 0..=128 (or NaN).
    SpotExponent(f32),
    /// spot cutoff outside 0..=90 and not 180 (or NaN).
    SpotCutoff(f32),
    /// constant attenuation < 0 (or NaN).
    ConstantAttenuation(f32),
    /// linear attenuation < 0 (or NaN).
    LinearAttenuation(f32),
    /// quadratic attenuation < 0 (or NaN).
    QuadraticAttenuation(f32),
}

impl fmt::Display for LightError {
    /// `"spot exponent 130 is outside 0..=128"` and the like.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            LightError::SpotExponent(v) => write!(f, "spot exponent {v} is outside 0..=128"),
            LightError::SpotCutoff(v) => {
                write!(f, "spot cutoff {v} is outside 0..=90 and is not 180")
            }
            LightError::ConstantAttenuation(v) => {
                write!(f, "constant attenuation {v} is not >= 0")
            }
            LightError::LinearAttenuation(v) => write!(f, "linear attenuation {v} is not >= 0"),
            LightError::QuadraticAttenuation(v) => {
                write!(f, "quadratic attenuation {v} is not >= 0")
            }
        }
    }
}

impl std::error::Error for LightError {}

/// Generates an eye-space light type and its per-point sample for one scalar type.
macro_rules! eye_light {
    (
        $EyeLight:ident, $Sample:ident, $S:ident, $V3:ident, $V4:ident,
        $math:path, $doc_kind:literal
    ) => {
        /// What one light contributes at one surface point, before the colours
        #[doc = concat!("(", $doc_kind, ").")]
        ///
        /// The lighting equation uses it as
        /// `attenuation * spot * (ambient + (n (.) to_light) diffuse + specular)`.
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct $Sample {
            /// `VP`: unit vector from the point to the light; zero when the
            /// point is at the light or the direction is undefined.
            pub to_light: $V3,
            /// `d = |P - V|` for a positional light; `+inf` for a directional one.
            pub distance: $S,
            /// `att = 1 / (kc + kl d + kq d^2)`; 1 for directional lights
            /// (saturating, see the crate docs).
            pub attenuation: $S,
            /// The spot factor in `[0, 1]` for valid lights: 1 when not a spotlight.
            pub spot: $S,
        }

        impl $Sample {
            /// The factor `att * spot` that scales the light's whole contribution.
            #[inline]
            #[must_use]
            pub fn scale(&self) -> $S {
                self.attenuation * self.spot
            }
        }

        /// A light placed in eye space, with what per-point evaluation needs precomputed
        #[doc = concat!("(", $doc_kind, ").")]
        ///
        /// Made by [`Light::to_eye`] / [`Light::to_eye_f64`]; see the crate
        /// docs for the placement rules and the degenerate cases.
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct $EyeLight {
            ambient: $V4,
            diffuse: $V4,
            specular: $V4,
            position: $V4,
            spot_direction: $V3,
            spot_exponent: $S,
            spot_cutoff: $S,
            constant_attenuation: $S,
            linear_attenuation: $S,
            quadratic_attenuation: $S,
            // Precomputed.
            direction: $V3,
            spot_axis: $V3,
            cos_cutoff: $S,
            constant_factor: $S,
            positional: bool,
            spot: bool,
            attenuated: bool,
        }

        impl $EyeLight {
            /// Builds from eye-space state; `position` is divided by w here when w != 0.
            /// `factors` = [spot exponent, spot cutoff, kc, kl, kq].
            pub(crate) fn from_eye_space(
                ambient: $V4,
                diffuse: $V4,
                specular: $V4,
                position: $V4,
                spot_direction: $V3,
                factors: [$S; 5],
            ) -> Self {
                use $math as m;
                let [spot_exponent, spot_cutoff, kc, kl, kq] = factors;
                let positional = position.w != 0.0;
                let position = if positional {
                    (position.truncate() / position.w).extend(1.0)
                } else {
                    position
                };
                let direction = if positional {
                    <$V3>::ZERO
                } else {
                    m::normalize_or_zero(position.truncate())
                };
                let cos_cutoff = if spot_cutoff == 90.0 {
                    0.0 // exactly, so that f32 and f64 agree on the t = 0 boundary
                } else {
                    spot_cutoff.to_radians().cos()
                };
                Self {
                    ambient,
                    diffuse,
                    specular,
                    position,
                    spot_direction,
                    spot_exponent,
                    spot_cutoff,
                    constant_attenuation: kc,
                    linear_attenuation: kl,
                    quadratic_attenuation: kq,
                    direction,
                    spot_axis: m::normalize_or_zero(spot_direction),
                    cos_cutoff,
                    constant_factor: saturating_recip(kc),
                    positional,
                    spot: spot_cutoff != 180.0,
                    attenuated: kl != 0.0 || kq != 0.0,
                }
            }

            /// `GL_AMBIENT` of the light.
            #[inline]
            pub fn ambient(&self) -> $V4 {
                self.ambient
            }
            /// `GL_DIFFUSE` of the light.
            #[inline]
            pub fn diffuse(&self) -> $V4 {
                self.diffuse
            }
            /// `GL_SPECULAR` of the light.
            #[inline]
            pub fn specular(&self) -> $V4 {
                self.specular
            }
            /// Eye-space position: `(x/w, y/w, z/w, 1)` when positional, `(x, y, z, 0)` when directional.
            #[inline]
            pub fn position(&self) -> $V4 {
                self.position
            }
            /// Eye-space spot direction `M3 s`, as transformed (not normalised).
            #[inline]
            pub fn spot_direction(&self) -> $V3 {
                self.spot_direction
            }
            /// The normalised spot direction `normalize(M3 s)`, or zero when it has no direction.
            #[inline]
            pub fn spot_axis(&self) -> $V3 {
                self.spot_axis
            }
            /// `GL_SPOT_EXPONENT`.
            #[inline]
            pub fn spot_exponent(&self) -> $S {
                self.spot_exponent
            }
            /// `GL_SPOT_CUTOFF` in degrees.
            #[inline]
            pub fn spot_cutoff(&self) -> $S {
                self.spot_cutoff
            }
            /// `cos(cutoff)`, exactly 0 for cutoff 90 (unused when the cutoff is 180).
            #[inline]
            pub fn cos_cutoff(&self) -> $S {
                self.cos_cutoff
            }
            /// `(kc, kl, kq)`: constant, linear and quadratic attenuation.
            #[inline]
            pub fn attenuation_factors(&self) -> [$S; 3] {
                [
                    self.constant_attenuation,
                    self.linear_attenuation,
                    self.quadratic_attenuation,
                ]
            }
            /// Eye-space `w != 0`: a point light (possibly a spotlight).
            #[inline]
            pub fn is_positional(&self) -> bool {
                self.positional
            }
            /// Cutoff other than 180: the spot factor applies.
            #[inline]
            pub fn is_spot(&self) -> bool {
                self.spot
            }
            /// `kl != 0` or `kq != 0`: the attenuation depends on the distance
            /// (otherwise it is the constant `1/kc` for positional lights).
            #[inline]
            pub fn is_attenuated(&self) -> bool {
                self.attenuated
            }

            /// `VP`: unit vector from `point` to the light (precondition: the point is not at the light).
            ///
            /// Positional: `normalize(P.xyz - point)`, computed without a
            /// check (NaN at the light). Directional: `normalize(P.xyz)`,
            /// independent of the point (zero if `P.xyz` has no direction).
            ///
            /// See also [`Self::try_direction_to_light`], [`Self::direction_to_light_or_zero`].
            #[inline]
            pub fn direction_to_light(&self, point: $V3) -> $V3 {
                if self.positional {
                    let d = self.position.truncate() - point;
                    d * (1.0 / d.dot(d).sqrt())
                } else {
                    self.direction
                }
            }

            /// `VP`, or `None` when it is undefined (point at the light, non-finite input).
            ///
            /// See also [`Self::direction_to_light_or_zero`].
            #[inline]
            pub fn try_direction_to_light(&self, point: $V3) -> Option<$V3> {
                use $math as m;
                if self.positional {
                    m::try_normalize(self.position.truncate() - point)
                } else if self.direction == <$V3>::ZERO {
                    None
                } else {
                    Some(self.direction)
                }
            }

            /// `VP`, or zero when it is undefined (point at the light, non-finite input).
            ///
            /// A zero `VP` makes the diffuse and specular terms 0.
            #[inline]
            pub fn direction_to_light_or_zero(&self, point: $V3) -> $V3 {
                self.try_direction_to_light(point).unwrap_or(<$V3>::ZERO)
            }

            /// Distance `d = |P.xyz - point|` for a positional light; `+inf` for a directional one.
            #[inline]
            pub fn distance(&self, point: $V3) -> $S {
                if self.positional {
                    (self.position.truncate() - point).length()
                } else {
                    <$S>::INFINITY
                }
            }

            /// Distance attenuation `att = 1 / (kc + kl d + kq d^2)` (1 for directional lights).
            ///
            /// When `kl = kq = 0` this is the precomputed `1/kc` for any `d`
            /// (so `d = inf` does not make `0 * inf`). A zero denominator
            /// gives the largest finite float (saturation, see the crate
            /// docs), a NaN one gives 0. For valid factors the result is at
            /// most `1/kc` and never increases with `d`.
            #[doc(alias = "GL_CONSTANT_ATTENUATION")]
            #[inline]
            pub fn attenuation(&self, distance: $S) -> $S {
                if !self.positional {
                    1.0
                } else if !self.attenuated {
                    self.constant_factor
                } else {
                    let d = distance;
                    saturating_recip(
                        self.constant_attenuation
                            + self.linear_attenuation * d
                            + self.quadratic_attenuation * d * d,
                    )
                }
            }

            /// The spot factor for the unit vector `to_light` (`VP`).
            ///
            /// 1 when the cutoff is 180. Otherwise, with
            /// `t = (-VP) . normalize(spot_direction)`: `max(t, 0)^e` when
            /// `t >= cos(cutoff)`, else 0; `x^0 = 1` (so exponent 0 gives 1
            /// everywhere inside the cone, edge included). A spotlight whose
            /// direction is zero has no cone and gives 0; a NaN `t` gives 0.
            /// Applies to directional lights too, as the spec says.
            #[doc(alias = "GL_SPOT_CUTOFF")]
            #[inline]
            pub fn spot_factor(&self, to_light: $V3) -> $S {
                if !self.spot {
                    return 1.0;
                }
                if self.spot_axis == <$V3>::ZERO {
                    return 0.0;
                }
                let t = -to_light.dot(self.spot_axis);
                if t >= self.cos_cutoff {
                    if self.spot_exponent == 0.0 {
                        1.0
                    } else {
                        let base = if t > 0.0 { t } else { 0.0 };
                        base.powf(self.spot_exponent)
                    }
                } else {
                    0.0
                }
            }

            /// Everything the light gives at `point`: `VP`, `d`, attenuation, spot factor.
            ///
            /// `to_light` is [`Self::direction_to_light_or_zero`], `distance`
            /// [`Self::distance`], `attenuation` [`Self::attenuation`] of it,
            /// `spot` [`Self::spot_factor`] of `to_light`.
            #[inline]
            pub fn sample(&self, point: $V3) -> $Sample {
                let to_light = self.direction_to_light_or_zero(point);
                let distance = self.distance(point);
                $Sample {
                    to_light,
                    distance,
                    attenuation: self.attenuation(distance),
                    spot: self.spot_factor(to_light),
                }
            }
        }

        /// `1/x` with the attenuation rules: `+-0 -> MAX`, NaN -> 0, results clamped to `[-MAX, MAX]`.
        #[inline]
        fn saturating_recip(x: $S) -> $S {
            if x == 0.0 {
                <$S>::MAX
            } else if x.is_nan() {
                0.0
            } else {
                (1.0 / x).clamp(-<$S>::MAX, <$S>::MAX)
            }
        }
    };
}

mod single {
    use super::*;
    eye_light!(EyeLight, LightSample, f32, Vec3, Vec4, illume_math, "f32");
}
mod double {
    use super::*;
    eye_light!(
        EyeLight64,
        LightSample64,
        f64,
        DVec3,
        DVec4,
        illume_math::f64,
        "f64"
    );
}

pub use double::{EyeLight64, LightSample64};
pub use single::{EyeLight, LightSample};

impl EyeLight {
    /// Widens an eye-space light to f64, exactly, recomputing the precomputed values in f64.
    ///
    /// The f64 reference evaluation of a light placed with an f32 modelview.
    pub fn to_f64(&self) -> EyeLight64 {
        let [kc, kl, kq] = self.attenuation_factors();
        EyeLight64::from_eye_space(
            self.ambient().as_dvec4(),
            self.diffuse().as_dvec4(),
            self.specular().as_dvec4(),
            self.position().as_dvec4(),
            self.spot_direction().as_dvec3(),
            [
                f64::from(self.spot_exponent()),
                f64::from(self.spot_cutoff()),
                f64::from(kc),
                f64::from(kl),
                f64::from(kq),
            ],
        )
    }
}

/// The README example, compiled and run as a doc test.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
