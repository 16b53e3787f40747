//! OpenGL materials, the light model and the fixed-function lighting equation.
//!
//! [`Lighting`] bundles what the equation needs (eye-space lights, the
//! [`LightModel`], front and back [`Material`]s and a [`SpecularModel`]) and
//! [`Lighting::eval`] computes the lit colour of one point, in eye space:
//!
//! ```text
//! primary   = e_cm + a_cm*a_cs
//!           + sum_i att_i * spot_i * ( a_cm*a_cli
//!                                     + (n (.) VP_i) * d_cm*d_cli
//!                                     + f_i * (n (.) h_i)^s * s_cm*s_cli )
//! secondary = 0         (or the specular terms, under separate_specular)
//! color     = clamp(clamp(primary) + clamp(secondary)),  alpha = d_cm.a
//! ```
//!
//! This is OpenGL 2.1 section 2.14.1 (GL-REFERENCE.md section 1). It is
//! written once, in [`equation`] (its terms as a table, [`equation::Term`], and one
//! body generic over the number type and over what is known about each light):
//! [`Lighting::eval`], [`Lighting::eval_with`], [`Lighting::eval_f64`],
//! [`Specialised::eval`] and [`Specialised::eval_lanes`] are instances of it.
//! Principles:
//!
//! 1. **Lights are stored in eye space.** Place each with
//!    [`Light::to_eye`](illume_light::Light::to_eye) and the modelview of its
//!    frame ([`Lighting::add_light`] does it for you, in f32 and f64); see
//!    `illume_light` for the camera / scene / object cases.
//! 2. **`eval` is cheap and allocation-free**: per light one
//!    [`EyeLight::sample`](illume_light::EyeLight::sample) (one `sqrt` for a
//!    positional light, none for a directional one), two dots, one `powf`
//!    when lit; lights whose `att * spot` is 0 are skipped.
//! 3. **The spec, not Mesa's shortcuts**: `f_i = 1` exactly when
//!    `n . VP > 0` (strict); `x^0 = 1` including `0^0`; `h = 0` gives
//!    `(n (.) h)^s = 0^s`: 0 for `s > 0` (Mesa's choice, D5), 1 for `s = 0`;
//!    exponents use `powf`. `VP_e = -normalize(V)` under `local_viewer`, else
//!    `(0, 0, 1)`. Two-sided lighting: a [`Face::Back`] point uses the back
//!    material and `-n`; with `two_side` off it is lit as a front face.
//!    Normals are used as given (normalise them first for `GL_NORMALIZE`).
//! 4. **f64 reference.** [`Lighting::eval_f64`] evaluates the same formulas,
//!    the same rules, in f64 (lights placed in f64, materials widened
//!    exactly). In 2,600 random samples Mesa equalled such an f64 evaluation
//!    rounded to 8 bits (GL-REFERENCE.md section 4).
//! 5. **Total**: no input panics. Degenerate rules, in order of application:
//!    - the light-side rules of `illume_light` (point at the light: `VP = 0`;
//!      zero spot direction: no light; zero attenuation denominator:
//!      attenuation saturates to the largest finite float);
//!    - a light whose `att * spot` is NaN contributes nothing;
//!    - `n . VP` and the specular factor saturate to the largest finite
//!      float (huge non-normalised normals), so a colour channel that is 0
//!      stays 0 instead of becoming `0 * inf = NaN`;
//!    - a NaN `n . VP` (NaN normal) is not `> 0`: no diffuse, no specular
//!      (emission and ambient only, as Mesa's NaN dots give, D6);
//!    - the clamps map NaN to 0, `+inf` to 1 and `-inf` to 0, per channel
//!      (Mesa clamps NaN to 1, D6: one of the cases our Mesa comparisons
//!      avoid).
//!
//! Mesa deviations (GL-REFERENCE.md section 5) and what we do: D1 (shininess
//! 0 on spot/attenuated lights: Mesa `(n.VP)^(n.VP)`) and D2 (shininess 0,
//! `n.h <= 0`: Mesa 0): we use `0^0 = 1`, specular factor 1 when lit. D3
//! (cone boundary: Mesa strict `t > cosf(cutoff)`, cosine clamped to >= 0):
//! we use `t >= cos(cutoff)`. D4 (eye-space w != 1): `eval` takes the
//! divided point `V.xyz / V.w`; the caller divides. D5 (`h = 0`): specular 0
//! for `s > 0`, like Mesa; 1 for `s = 0` (Mesa too via its shortcut). D6
//! (NaN/inf): the rules above. D7 (singular modelview): not ours, the normal
//! matrix is the caller's.
//!
//! # Example
//!
//! ```
//! use illume_light::Light;
//! use illume_material::{Face, LightModel, Lighting, Material};
//! use illume_math::{Mat4, Vec3, Vec4};
//!
//! // GL's default LIGHT0 (white, directional toward +z) placed at the camera,
//! // a blue material with a white highlight.
//! let material = Material {
//!     ambient: Vec4::new(0.0, 0.0, 1.0, 1.0),
//!     diffuse: Vec4::new(0.0, 0.0, 0.5, 1.0),
//!     specular: Vec4::new(1.0, 1.0, 1.0, 1.0),
//!     shininess: 10.0,
//!     ..Material::default()
//! };
//! let mut lighting = Lighting::new(LightModel::default(), material, material);
//! lighting.add_light(&Light::gl_default(0), Mat4::IDENTITY);
//!
//! // A vertex facing the light and the (non-local) viewer: n = VP = h = +z.
//! let lit = lighting.eval(Vec3::new(0.0, 0.0, -5.0), Vec3::Z, Face::Front);
//! // ambient 0.2 * 1 + diffuse 0.5 + specular 1^10 = 1.7 -> clamped
//! assert_eq!(lit.color(), Vec4::new(1.0, 1.0, 1.0, 1.0));
//!
//! // Facing away: only the model ambient, (0.2, 0.2, 0.2) x (0, 0, 1).
//! let dark = lighting.eval(Vec3::new(0.0, 0.0, -5.0), -Vec3::Z, Face::Front);
//! assert!((dark.color() - Vec4::new(0.0, 0.0, 0.2, 1.0)).abs().max_element() < 1e-6);
//! ```

pub mod equation;
mod fast;
mod general;

pub use fast::{Specialised, pow_lanes};
/// Points the lane kernel evaluates together: [`illume_math::lanes::LANES`].
pub use illume_math::lanes::LANES;

use equation::Num;

use core::fmt;

use illume_light::{EyeLight, EyeLight64, Light};
use illume_math::{DVec3, DVec4, Mat4, Vec3, Vec4};

/// The material of one face, as `glMaterialfv` sets it.
///
/// Colours are not clamped (GL clamps only the final colour).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    /// `GL_AMBIENT` `a_cm`, RGBA; default (0.2, 0.2, 0.2, 1).
    #[doc(alias = "GL_AMBIENT")]
    pub ambient: Vec4,
    /// `GL_DIFFUSE` `d_cm`, RGBA; default (0.8, 0.8, 0.8, 1). Its alpha is the lit alpha.
    #[doc(alias = "GL_DIFFUSE")]
    pub diffuse: Vec4,
    /// `GL_SPECULAR` `s_cm`, RGBA; default (0, 0, 0, 1).
    #[doc(alias = "GL_SPECULAR")]
    pub specular: Vec4,
    /// `GL_EMISSION` `e_cm`, RGBA; default (0, 0, 0, 1).
    #[doc(alias = "GL_EMISSION")]
    pub emission: Vec4,
    /// `GL_SHININESS` `s_rm`, 0..=128; default 0.
    #[doc(alias = "GL_SHININESS")]
    pub shininess: f32,
}

/// The light model, as `glLightModel*` sets it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightModel {
    /// `GL_LIGHT_MODEL_AMBIENT` `a_cs`; default (0.2, 0.2, 0.2, 1).
    #[doc(alias = "GL_LIGHT_MODEL_AMBIENT")]
    pub ambient: Vec4,
    /// `GL_LIGHT_MODEL_LOCAL_VIEWER`: `VP_e = -normalize(V)` instead of (0, 0, 1); default false.
    #[doc(alias = "GL_LIGHT_MODEL_LOCAL_VIEWER")]
    pub local_viewer: bool,
    /// `GL_LIGHT_MODEL_TWO_SIDE`: back faces use the back material and `-n`; default false.
    #[doc(alias = "GL_LIGHT_MODEL_TWO_SIDE")]
    pub two_side: bool,
    /// `GL_LIGHT_MODEL_COLOR_CONTROL = GL_SEPARATE_SPECULAR_COLOR`: specular goes to the secondary colour; default false.
    #[doc(alias = "GL_SEPARATE_SPECULAR_COLOR")]
    pub separate_specular: bool,
}

/// Which material colours follow the current colour under `GL_COLOR_MATERIAL`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
#[doc(alias = "GL_COLOR_MATERIAL")]
pub enum ColorMaterial {
    /// `GL_AMBIENT`.
    Ambient,
    /// `GL_DIFFUSE`.
    Diffuse,
    /// `GL_SPECULAR`.
    Specular,
    /// `GL_EMISSION`.
    Emission,
    /// `GL_AMBIENT_AND_DIFFUSE` (GL's default mode).
    #[default]
    AmbientAndDiffuse,
}

impl ColorMaterial {
    /// Every mode.
    pub const ALL: [ColorMaterial; 5] = [
        ColorMaterial::Ambient,
        ColorMaterial::Diffuse,
        ColorMaterial::Specular,
        ColorMaterial::Emission,
        ColorMaterial::AmbientAndDiffuse,
    ];

    /// Whether the material colour `term` reads is the tracked colour `c` in this mode:
    /// [`equation::Term::Emission`] reads `e_cm` (`c + a_cm a_cs`),
    /// [`equation::Term::SceneAmbient`] and [`equation::Term::Ambient`] `a_cm` (`e_cm
    /// + c a_cs`, `c a_cli`), [`equation::Term::Diffuse`] `d_cm` (`c d_cli`),
    /// [`equation::Term::Specular`] `s_cm` (`c s_cli`) and [`equation::Term::Clamp`]
    /// the lit alpha `d_cm.a` (`clamp(c.a)`); no other term reads a material colour.
    ///
    /// ```
    /// use illume_material::ColorMaterial;
    /// use illume_material::equation::Term;
    /// assert!(ColorMaterial::AmbientAndDiffuse.tracks(Term::Clamp));
    /// assert!(!ColorMaterial::Specular.tracks(Term::Diffuse));
    /// ```
    #[must_use]
    pub fn tracks(self, term: equation::Term) -> bool {
        use ColorMaterial as C;
        use equation::Term as T;
        match term {
            T::Emission => self == C::Emission,
            T::SceneAmbient | T::Ambient => matches!(self, C::Ambient | C::AmbientAndDiffuse),
            T::Diffuse | T::Clamp => matches!(self, C::Diffuse | C::AmbientAndDiffuse),
            T::Specular => self == C::Specular,
            _ => false,
        }
    }
}

/// What `GL_COLOR_MATERIAL` makes a per-vertex input: the mode (`glColorMaterial`'s
/// `mode`) and the faces whose material follows the colour (its `face`).
///
/// The material of a tracked face at a point with colour `c` is
/// `material.with_color(mode, c)` ([`Material::with_color`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Tracking {
    /// Which material colours follow the colour.
    pub mode: ColorMaterial,
    /// The front material follows it (`GL_FRONT` or `GL_FRONT_AND_BACK`).
    pub front: bool,
    /// The back material follows it (`GL_BACK` or `GL_FRONT_AND_BACK`).
    pub back: bool,
}

impl Tracking {
    /// The material of `face` at a point of colour `color`: `material.with_color(mode,
    /// color)` when that face is tracked, else `material`.
    #[must_use]
    pub fn apply(self, material: Material, face: Face, color: Vec4) -> Material {
        if self.tracks(face) {
            material.with_color(self.mode, color)
        } else {
            material
        }
    }

    /// Whether the material of `face` (front or back) follows the colour.
    #[must_use]
    pub fn tracks(self, face: Face) -> bool {
        match face {
            Face::Front => self.front,
            Face::Back => self.back,
        }
    }
}

impl Default for Material {
    /// GL's default material.
    fn default() -> Self {
        Material {
            ambient: Vec4::new(0.2, 0.2, 0.2, 1.0),
            diffuse: Vec4::new(0.8, 0.8, 0.8, 1.0),
            specular: Vec4::new(0.0, 0.0, 0.0, 1.0),
            emission: Vec4::new(0.0, 0.0, 0.0, 1.0),
            shininess: 0.0,
        }
    }
}

impl Default for LightModel {
    /// GL's default light model.
    fn default() -> Self {
        LightModel {
            ambient: Vec4::new(0.2, 0.2, 0.2, 1.0),
            local_viewer: false,
            two_side: false,
            separate_specular: false,
        }
    }
}

impl Material {
    /// Checks GL's range for shininess (0..=128).
    ///
    /// NaN is invalid; `-0.0` is valid. Colours are not checked (GL does not).
    pub fn validate(&self) -> Result<(), MaterialError> {
        if (0.0..=128.0).contains(&self.shininess) {
            Ok(())
        } else {
            Err(MaterialError::Shininess(self.shininess))
        }
    }

    /// The material with the current colour applied under `GL_COLOR_MATERIAL` in `mode`.
    ///
    /// The colour replaces the material colour(s) `mode` names, all four
    /// components: `Ambient` sets `ambient`, `Diffuse` `diffuse` (and so the
    /// lit alpha), `Specular` `specular`, `Emission` `emission`,
    /// `AmbientAndDiffuse` both `ambient` and `diffuse`. Shininess is kept.
    ///
    /// ```
    /// use illume_material::{ColorMaterial, Material};
    /// use illume_math::Vec4;
    ///
    /// let red = Vec4::new(1.0, 0.0, 0.0, 0.5);
    /// let m = Material::default().with_color(ColorMaterial::AmbientAndDiffuse, red);
    /// assert_eq!((m.ambient, m.diffuse), (red, red));
    /// assert_eq!(m.specular, Material::default().specular);
    /// ```
    #[must_use]
    pub fn with_color(self, mode: ColorMaterial, color: Vec4) -> Material {
        let mut m = self;
        match mode {
            ColorMaterial::Ambient => m.ambient = color,
            ColorMaterial::Diffuse => m.diffuse = color,
            ColorMaterial::Specular => m.specular = color,
            ColorMaterial::Emission => m.emission = color,
            ColorMaterial::AmbientAndDiffuse => {
                m.ambient = color;
                m.diffuse = color;
            }
        }
        m
    }
}

/// A material value outside GL's range.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum MaterialError {
    /// shininess outside 0..=128 (or NaN).
    Shininess(f32),
}

impl fmt::Display for MaterialError {
    /// `"shininess 130 is outside 0..=128"`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            MaterialError::Shininess(v) => write!(f, "shininess {v} is outside 0..=128"),
        }
    }
}

impl std::error::Error for MaterialError {}

/// Which specular term the equation uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum SpecularModel {
    /// GL's Blinn-Phong term `(n (.) h)^s` with `h = normalize(VP + VP_e)` (the default).
    #[default]
    HalfVector,
    /// The seed's Phong term `(r (.) VP_e)^s` with `r = 2(VP.n)n - VP`
    /// (`illume_math::reflect`); everything else as in GL.
    Reflection,
}

/// Which face of a primitive a point belongs to (the rasterizer decides: counter-clockwise is front).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Face {
    /// A front face: front material, `n` as given.
    #[default]
    Front,
    /// A back face: back material and `-n` when `two_side` is on; else lit as a front face.
    Back,
}

/// Generates a lit-colour type for one scalar type.
macro_rules! lit_color {
    ($Lit:ident, $V4:ident, $S:ident, $doc_kind:literal) => {
        /// The two colours lighting produces at one point
        #[doc = concat!("(", $doc_kind, "): each already clamped to [0, 1].")]
        ///
        /// Interpolate `primary` and `secondary` separately (Gouraud), then
        /// take [`Self::color`] per fragment.
        #[derive(Clone, Copy, Debug, PartialEq, Default)]
        pub struct $Lit {
            /// Emission, ambient, diffuse (and specular unless separate); alpha = `d_cm.a`.
            pub primary: $V4,
            /// The specular terms under `separate_specular`, else 0; alpha 0.
            pub secondary: $V4,
        }

        impl $Lit {
            /// The fragment colour `clamp(primary + secondary)` per channel, alpha included.
            ///
            /// The clamp maps NaN to 0, `-inf` to 0 and `+inf` to 1.
            #[inline]
            #[must_use]
            pub fn color(&self) -> $V4 {
                <$V4>::from_array(
                    (self.primary + self.secondary)
                        .to_array()
                        .map(<$S as Num>::clamp01),
                )
            }
        }
    };
}
lit_color!(LitColor, Vec4, f32, "f32");
lit_color!(LitColor64, DVec4, f64, "f64");

/// Everything the lighting equation needs, bundled for cheap per-vertex / per-pixel evaluation.
///
/// Lights are stored in eye space, in f32 and in f64 (kept in step; hence
/// private); the light model, materials and specular model are plain
/// fields the caller may change between evaluations (e.g. to apply
/// [`Material::with_color`] per vertex under `GL_COLOR_MATERIAL`).
#[derive(Clone, Debug, PartialEq)]
pub struct Lighting {
    lights: Vec<EyeLight>,
    lights64: Vec<EyeLight64>,
    /// The light model (`glLightModel`).
    pub model: LightModel,
    /// Material of front faces (and of back faces when `two_side` is off).
    pub front: Material,
    /// Material of back faces when `two_side` is on.
    pub back: Material,
    /// GL's half-vector term (default) or the seed's reflection term.
    pub specular_model: SpecularModel,
}

impl Lighting {
    /// No lights yet, the given light model and materials, GL's half-vector specular.
    pub fn new(model: LightModel, front: Material, back: Material) -> Lighting {
        Lighting {
            lights: Vec::new(),
            lights64: Vec::new(),
            model,
            front,
            back,
            specular_model: SpecularModel::HalfVector,
        }
    }

    /// The same, with the specular term `specular_model`.
    #[must_use]
    pub fn with_specular_model(mut self, specular_model: SpecularModel) -> Lighting {
        self.specular_model = specular_model;
        self
    }

    /// Adds (enables) `light`, placed in eye space under the modelview of its frame.
    ///
    /// Stores `light.to_eye(modelview)` for [`Self::eval`] and
    /// `light.to_eye_f64(modelview.as_dmat4())` for [`Self::eval_f64`].
    pub fn add_light(&mut self, light: &Light, modelview: Mat4) {
        self.lights.push(light.to_eye(modelview));
        self.lights64.push(light.to_eye_f64(modelview.as_dmat4()));
    }

    /// Removes every light (keeping the memory, so adding as many again allocates nothing).
    pub fn clear_lights(&mut self) {
        self.lights.clear();
        self.lights64.clear();
    }

    /// Adds (enables) a light already placed in eye space; its f64 twin is [`EyeLight::to_f64`].
    pub fn add_eye_light(&mut self, light: EyeLight) {
        self.lights64.push(light.to_f64());
        self.lights.push(light);
    }

    /// The enabled lights, eye space, f32, in the order added.
    pub fn lights(&self) -> &[EyeLight] {
        &self.lights
    }

    /// The enabled lights, eye space, f64, in the order added.
    pub fn lights_f64(&self) -> &[EyeLight64] {
        &self.lights64
    }

    /// The material and normal sign a `face` is lit with: back material and `-n` only for a back face under `two_side`.
    #[inline]
    pub fn material(&self, face: Face) -> (&Material, bool) {
        match (face, self.model.two_side) {
            (Face::Back, true) => (&self.back, true),
            _ => (&self.front, false),
        }
    }

    /// Lights one point (f32): the equation of the crate docs.
    ///
    /// `position` is the eye-space point `V` (already divided by its w),
    /// `normal` the eye-space normal, used as given (no normalisation);
    /// `face` picks material and normal sign (see [`Face`]). Allocation-free.
    /// [`Self::eval_with`] with [`equation::Exact`].
    pub fn eval(&self, position: Vec3, normal: Vec3, face: Face) -> LitColor {
        // `Exact` always answers; the default is never taken.
        general::eval(self, position, normal, face, &equation::Exact).unwrap_or_default()
    }

    /// Lights one point (f32) with the arithmetic `ops`: the equation of
    /// [`Self::eval`] with `ops`' `pow`, normalisations and `VP`
    /// ([`equation::Arithmetic`]); with [`equation::Exact`] it is [`Self::eval`].
    ///
    /// Where `ops` gives up (returns `None`), the point is evaluated with
    /// [`equation::Exact`].
    pub fn eval_with<A: equation::Arithmetic<f32>>(
        &self,
        position: Vec3,
        normal: Vec3,
        face: Face,
        ops: &A,
    ) -> LitColor {
        general::eval(self, position, normal, face, ops)
            .unwrap_or_else(|| self.eval(position, normal, face))
    }

    /// Lights one point in f64: [`Self::eval`] with the same rules, exact f64 formulas.
    ///
    /// Uses the f64 lights (see [`Self::add_light`]); materials and the
    /// model ambient are widened exactly.
    pub fn eval_f64(&self, position: DVec3, normal: DVec3, face: Face) -> LitColor64 {
        general::eval_f64(self, position, normal, face)
    }

    /// Lights one point whose colour `color` is tracked under `GL_COLOR_MATERIAL`:
    /// [`Self::eval`] with the material of `face` (see [`Self::material`]) replaced by
    /// `tracking.apply(material, face, color)` ([`Tracking::apply`]). Under one-sided
    /// lighting both faces use the front material, so `tracking.front` decides.
    ///
    /// ```
    /// use illume_light::Light;
    /// use illume_material::{ColorMaterial, Face, LightModel, Lighting, Material, Tracking};
    /// use illume_math::{Mat4, Vec3, Vec4};
    ///
    /// let mut lighting = Lighting::new(LightModel::default(), Material::default(), Material::default());
    /// lighting.add_light(&Light::gl_default(0), Mat4::IDENTITY);
    /// let tracking = Tracking { mode: ColorMaterial::Diffuse, front: true, back: true };
    /// let red = Vec4::new(1.0, 0.0, 0.0, 0.5);
    /// let (p, n) = (Vec3::new(0.0, 0.0, -3.0), Vec3::Z);
    /// let c = lighting.eval_tracked(p, n, Face::Front, tracking, red);
    /// lighting.front.diffuse = red;
    /// assert_eq!(c, lighting.eval(p, n, Face::Front));
    /// ```
    pub fn eval_tracked(
        &self,
        position: Vec3,
        normal: Vec3,
        face: Face,
        tracking: Tracking,
        color: Vec4,
    ) -> LitColor {
        let (m, flip) = self.material(face);
        let tracked_face = if flip { Face::Back } else { Face::Front };
        let m = tracking.apply(*m, tracked_face, color);
        general::eval_material(self, &m, flip, position, normal, &equation::Exact)
            .unwrap_or_default()
    }
}

/// The README example, compiled and run as a doc test.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
