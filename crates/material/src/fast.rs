//! The lighting equation specialised for one scene: analysed once, then evaluated with only what the scene uses.
//!
//! [`Specialised::new`] looks at a [`Lighting`] once and precomputes what is
//! constant over the object (all exact, so [`Specialised::eval`] returns the
//! same bits as [`Lighting::eval`]):
//!
//! 1. the products `e_cm + a_cm a_cs`, `a_cm a_cli`, `d_cm d_cli`, `s_cm s_cli`
//!    (the equation evaluates them first, left to right, so hoisting them
//!    changes no rounding);
//! 2. `VP` of directional lights, and `h = normalize(VP + (0, 0, 1))` for a
//!    directional light under an infinite viewer (the seed's "rendering speed
//!    is increased if v is constant");
//! 3. the attenuation `1/kc` of positional lights without `kl`, `kq`.
//!
//! Each light runs a kernel monomorphised for its kind (const generics:
//! directional or positional, spot or not, attenuated or not, specular or
//! not, constant `h` or not) and the whole evaluation is monomorphised over
//! local viewer, separate specular and the specular model, so a feature
//! absent from the scene costs nothing: no spot test without a spotlight, no
//! `powf` for a black specular, one `sqrt` per positional light.

mod lanes;

pub use lanes::{LANES, pow_lanes};

use illume_light::EyeLight;
use illume_math::Vec3;

use crate::{Face, Lighting, LitColor, SpecularModel};

/// What one light contributes, with its constants precomputed for one material.
#[derive(Clone, Copy, Debug)]
struct LightPlan {
    light: EyeLight,
    kind: Kind,
    /// `a_cm * a_cli`.
    ambient: Vec3,
    /// `d_cm * d_cli`.
    diffuse: Vec3,
    /// `s_cm * s_cli`.
    specular: Vec3,
    /// The directional `VP`.
    vp: Vec3,
    /// The constant half vector (directional light, infinite viewer, half-vector model).
    h: Vec3,
    /// `1/kc` (positional, not attenuated).
    att: f32,
}

/// The kernel a light runs: one monomorphised instance of [`contribution`] each.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    /// Directional; the flags are (spot, specular, constant h).
    Directional(bool, bool, bool),
    /// Positional; the flags are (spot, attenuated, specular).
    Positional(bool, bool, bool),
}

/// One face's plan: its material's constants and its lights.
#[derive(Clone, Debug, Default)]
struct FacePlan {
    /// `e_cm + a_cm a_cs`.
    base: Vec3,
    /// The lit alpha, `clamp(d_cm.a)`.
    alpha: f32,
    shininess: f32,
    flip: bool,
    lights: Vec<LightPlan>,
}

/// A [`Lighting`] analysed once for fast evaluation; [`Self::eval`] gives exactly [`Lighting::eval`]'s result.
///
/// ```
/// use illume_light::Light;
/// use illume_material::{Face, LightModel, Lighting, Material, Specialised};
/// use illume_math::{Mat4, Vec3};
///
/// let mut lighting = Lighting::new(LightModel::default(), Material::default(), Material::default());
/// lighting.add_light(&Light::gl_default(0), Mat4::IDENTITY);
/// let fast = Specialised::new(&lighting);
/// let (p, n) = (Vec3::new(0.1, 0.2, -3.0), Vec3::new(0.0, 0.6, 0.8));
/// assert_eq!(fast.eval(p, n, Face::Front), lighting.eval(p, n, Face::Front));
/// ```
#[derive(Clone, Debug)]
pub struct Specialised {
    front: FacePlan,
    /// The back plan, used under `two_side` only (kept otherwise, for its memory).
    back: FacePlan,
    two_side: bool,
    local_viewer: bool,
    separate: bool,
    reflection: bool,
}

impl Specialised {
    /// Analyses `lighting` (lights, model, both materials, specular model).
    #[must_use]
    pub fn new(lighting: &Lighting) -> Self {
        let mut s = Specialised {
            front: FacePlan::default(),
            back: FacePlan::default(),
            two_side: false,
            local_viewer: false,
            separate: false,
            reflection: false,
        };
        s.replan(lighting);
        s
    }

    /// Analyses `lighting` again in this plan's memory: the same as `*self =
    /// Specialised::new(lighting)`, without allocating once the plan has held as many
    /// lights.
    pub fn replan(&mut self, lighting: &Lighting) {
        let model = &lighting.model;
        let infinite_h =
            !model.local_viewer && lighting.specular_model == SpecularModel::HalfVector;
        let plan = |face: Face, out: &mut FacePlan| {
            let (m, flip) = lighting.material(face);
            let a_cm = m.ambient.truncate();
            let d_cm = m.diffuse.truncate();
            let s_cm = m.specular.truncate();
            out.lights.clear();
            out.lights.extend(lighting.lights().iter().map(|l| {
                let specular = s_cm * l.specular().truncate();
                let has_spec = specular != Vec3::ZERO;
                let vp = l.direction_to_light_or_zero(Vec3::ZERO);
                let kind = if l.is_positional() {
                    Kind::Positional(l.is_spot(), l.is_attenuated(), has_spec)
                } else {
                    Kind::Directional(l.is_spot(), has_spec, infinite_h)
                };
                LightPlan {
                    light: *l,
                    kind,
                    ambient: a_cm * l.ambient().truncate(),
                    diffuse: d_cm * l.diffuse().truncate(),
                    specular,
                    vp,
                    h: illume_math::half_vector_or_zero(vp, Vec3::Z),
                    att: l.attenuation(0.0),
                }
            }));
            let dw = m.diffuse.w;
            out.base = m.emission.truncate() + a_cm * model.ambient.truncate();
            out.alpha = if dw > 0.0 { dw.min(1.0) } else { 0.0 };
            out.shininess = m.shininess;
            out.flip = flip;
        };
        plan(Face::Front, &mut self.front);
        self.two_side = model.two_side;
        if model.two_side {
            plan(Face::Back, &mut self.back);
        }
        self.local_viewer = model.local_viewer;
        self.separate = model.separate_specular;
        self.reflection = lighting.specular_model == SpecularModel::Reflection;
    }

    /// The plan of `face`: the back one only under two-sided lighting.
    #[inline(always)]
    fn plan(&self, face: Face) -> &FacePlan {
        match face {
            Face::Back if self.two_side => &self.back,
            _ => &self.front,
        }
    }

    /// Lights one point: bit for bit [`Lighting::eval`]`(position, normal, face)`.
    #[inline]
    #[must_use]
    pub fn eval(&self, position: Vec3, normal: Vec3, face: Face) -> LitColor {
        let plan = self.plan(face);
        let n = if plan.flip { -normal } else { normal };
        match (self.local_viewer, self.separate, self.reflection) {
            (false, false, false) => eval_plan::<false, false, false>(plan, position, n),
            (false, false, true) => eval_plan::<false, false, true>(plan, position, n),
            (false, true, false) => eval_plan::<false, true, false>(plan, position, n),
            (false, true, true) => eval_plan::<false, true, true>(plan, position, n),
            (true, false, false) => eval_plan::<true, false, false>(plan, position, n),
            (true, false, true) => eval_plan::<true, false, true>(plan, position, n),
            (true, true, false) => eval_plan::<true, true, false>(plan, position, n),
            (true, true, true) => eval_plan::<true, true, true>(plan, position, n),
        }
    }
}

#[inline(always)]
fn eval_plan<const LOCAL: bool, const SEPARATE: bool, const REFLECT: bool>(
    plan: &FacePlan,
    p: Vec3,
    n: Vec3,
) -> LitColor {
    let ve = if LOCAL {
        -illume_math::normalize_or_zero(p)
    } else {
        Vec3::Z
    };
    let mut primary = plan.base;
    let mut secondary = Vec3::ZERO;
    let s = plan.shininess;
    for l in &plan.lights {
        let args = (l, p, n, ve, s, &mut primary, &mut secondary);
        match l.kind {
            Kind::Directional(false, false, _) => {
                contribution::<false, false, false, false, false, SEPARATE, REFLECT>(args)
            }
            Kind::Directional(false, true, false) => {
                contribution::<false, false, false, true, false, SEPARATE, REFLECT>(args)
            }
            Kind::Directional(false, true, true) => {
                contribution::<false, false, false, true, true, SEPARATE, REFLECT>(args)
            }
            Kind::Directional(true, false, _) => {
                contribution::<false, true, false, false, false, SEPARATE, REFLECT>(args)
            }
            Kind::Directional(true, true, false) => {
                contribution::<false, true, false, true, false, SEPARATE, REFLECT>(args)
            }
            Kind::Directional(true, true, true) => {
                contribution::<false, true, false, true, true, SEPARATE, REFLECT>(args)
            }
            Kind::Positional(false, false, false) => {
                contribution::<true, false, false, false, false, SEPARATE, REFLECT>(args)
            }
            Kind::Positional(false, false, true) => {
                contribution::<true, false, false, true, false, SEPARATE, REFLECT>(args)
            }
            Kind::Positional(false, true, false) => {
                contribution::<true, false, true, false, false, SEPARATE, REFLECT>(args)
            }
            Kind::Positional(false, true, true) => {
                contribution::<true, false, true, true, false, SEPARATE, REFLECT>(args)
            }
            Kind::Positional(true, false, false) => {
                contribution::<true, true, false, false, false, SEPARATE, REFLECT>(args)
            }
            Kind::Positional(true, false, true) => {
                contribution::<true, true, false, true, false, SEPARATE, REFLECT>(args)
            }
            Kind::Positional(true, true, false) => {
                contribution::<true, true, true, false, false, SEPARATE, REFLECT>(args)
            }
            Kind::Positional(true, true, true) => {
                contribution::<true, true, true, true, false, SEPARATE, REFLECT>(args)
            }
        }
    }
    let clamp = |v: Vec3| {
        Vec3::from_array(v.to_array().map(|x| {
            if x > 0.0 {
                if x < 1.0 { x } else { 1.0 }
            } else {
                0.0
            }
        }))
    };
    LitColor {
        primary: clamp(primary).extend(plan.alpha),
        secondary: clamp(secondary).extend(0.0),
    }
}

type Args<'a> = (
    &'a LightPlan,
    Vec3,
    Vec3,
    Vec3,
    f32,
    &'a mut Vec3,
    &'a mut Vec3,
);

/// One light's term, the equation's loop body with the light's kind fixed at compile time.
#[inline(always)]
fn contribution<
    const POS: bool,
    const SPOT: bool,
    const ATT: bool,
    const SPEC: bool,
    const CONST_H: bool,
    const SEPARATE: bool,
    const REFLECT: bool,
>(
    (l, p, n, ve, s, primary, secondary): Args<'_>,
) {
    let light = &l.light;
    let (vp, scale) = if POS {
        let d = light.position().truncate() - p;
        let len2 = d.dot(d);
        if !(f32::MIN_POSITIVE..f32::INFINITY).contains(&len2) {
            // Degenerate distance: the general rules, unchanged.
            let sample = light.sample(p);
            (sample.to_light, sample.scale())
        } else {
            let len = len2.sqrt();
            let vp = d * (1.0 / len);
            let att = if ATT { light.attenuation(len) } else { l.att };
            let spot = if SPOT { light.spot_factor(vp) } else { 1.0 };
            (vp, att * spot)
        }
    } else {
        (l.vp, if SPOT { light.spot_factor(l.vp) } else { 1.0 })
    };
    if scale == 0.0 || scale.is_nan() {
        return;
    }
    let scale = scale.clamp(-f32::MAX, f32::MAX);
    let mut sum = l.ambient;
    let n_dot_vp = n.dot(vp);
    if n_dot_vp > 0.0 {
        sum += l.diffuse * n_dot_vp.min(f32::MAX);
        if SPEC {
            let base = if REFLECT {
                illume_math::clamped_dot(illume_math::reflect(vp, n), ve)
            } else if CONST_H {
                illume_math::clamped_dot(n, l.h)
            } else {
                illume_math::clamped_dot(n, illume_math::half_vector_or_zero(vp, ve))
            };
            let f = if s == 0.0 {
                1.0
            } else {
                base.powf(s).min(f32::MAX)
            };
            let spec = l.specular * f;
            if SEPARATE {
                *secondary += spec * scale;
            } else {
                sum += spec;
            }
        }
    }
    *primary += if POS || SPOT { sum * scale } else { sum };
}
