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
//! The equation is [`crate::equation`]'s body, instantiated with
//! [`crate::equation::Exact`] once per light kind of [`LightKind::ALL`]
//! (directional or positional, spot or not, attenuated or not, specular or
//! not, constant `h` or not: the light's index in that table picks the
//! instance) and per model of [`ModelKind::ALL`] (local viewer, separate
//! specular, specular model), each a constant in its instance, so a feature
//! absent from the scene costs nothing: no spot test without a spotlight, no
//! `powf` for a black specular, one `sqrt` per positional light.

mod lanes;

pub use lanes::pow_lanes;

use illume_light::EyeLight;
use illume_math::{Vec3, Vec4};

use crate::equation::{
    self, At, Exact, LightKind, ModelKind, Source, Sums, Tint, Tinted, Untinted, V3, lit_alpha,
    scene_color, tint,
};
use crate::{ColorMaterial, Face, Lighting, LitColor, SpecularModel, Tracking};

/// `match $index { 0 => { const $I: usize = 0; $call } ... _ => $fallback }`: `$call`
/// instantiated once per listed index (the monomorphised kernels).
macro_rules! monomorphise {
    ($index:expr, $fallback:expr, [$($i:literal)*], |$I:ident| $call:expr) => {
        match $index {
            $( $i => {
                const $I: usize = $i;
                $call
            } )*
            _ => $fallback,
        }
    };
}

/// What one light contributes, with its constants precomputed for one material.
#[derive(Clone, Copy, Debug)]
struct LightPlan {
    light: EyeLight,
    /// What the kernel knows about the light.
    kind: LightKind,
    /// `kind`'s position in [`LightKind::ALL`]: the monomorphised instance it runs.
    index: usize,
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
    /// The spot factor of a directional light (its `VP` is constant).
    spot: f32,
}

impl Source<f32> for LightPlan {
    #[inline(always)]
    fn ambient(&self) -> V3<f32> {
        self.ambient.to_array()
    }
    #[inline(always)]
    fn diffuse(&self) -> V3<f32> {
        self.diffuse.to_array()
    }
    #[inline(always)]
    fn specular(&self) -> V3<f32> {
        self.specular.to_array()
    }
    #[inline(always)]
    fn light_ambient(&self) -> V3<f32> {
        self.light.ambient().truncate().to_array()
    }
    #[inline(always)]
    fn light_diffuse(&self) -> V3<f32> {
        self.light.diffuse().truncate().to_array()
    }
    #[inline(always)]
    fn light_specular(&self) -> V3<f32> {
        self.light.specular().truncate().to_array()
    }
    #[inline(always)]
    fn position(&self) -> V3<f32> {
        self.light.position().truncate().to_array()
    }
    #[inline(always)]
    fn direction(&self) -> V3<f32> {
        self.vp.to_array()
    }
    #[inline(always)]
    fn half_vector(&self) -> V3<f32> {
        self.h.to_array()
    }
    #[inline(always)]
    fn constant_attenuation(&self) -> f32 {
        self.att
    }
    #[inline(always)]
    fn attenuation_factors(&self) -> [f32; 3] {
        self.light.attenuation_factors()
    }
    #[inline(always)]
    fn spot_axis(&self) -> Option<V3<f32>> {
        let a = self.light.spot_axis();
        (a != Vec3::ZERO).then(|| a.to_array())
    }
    #[inline(always)]
    fn cos_cutoff(&self) -> f32 {
        self.light.cos_cutoff()
    }
    #[inline(always)]
    fn spot_exponent(&self) -> f32 {
        self.light.spot_exponent()
    }
    #[inline(always)]
    fn directional_spot<A: equation::Arithmetic<f32>>(&self, _: &A) -> f32 {
        self.spot
    }
}

/// One face's plan: its material's constants and its lights.
#[derive(Clone, Debug, Default)]
struct FacePlan {
    /// `e_cm + a_cm a_cs`.
    base: Vec3,
    /// The mode of the colour this face's material tracks (`GL_COLOR_MATERIAL`), if any.
    tracked: Option<ColorMaterial>,
    /// `e_cm`, `a_cm a_cs` and `a_cs`: the base with a tracked colour ([`tint::scene`]).
    emission: Vec3,
    scene_ambient: Vec3,
    a_cs: Vec3,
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
    model: ModelKind,
    /// The colour tracked under `GL_COLOR_MATERIAL` the plan was made for.
    tracking: Option<Tracking>,
}

impl Specialised {
    /// Analyses `lighting` (lights, model, both materials, specular model).
    #[must_use]
    pub fn new(lighting: &Lighting) -> Self {
        let mut s = Specialised {
            front: FacePlan::default(),
            back: FacePlan::default(),
            two_side: false,
            model: ModelKind::default(),
            tracking: None,
        };
        s.replan(lighting);
        s
    }

    /// [`Specialised::new`] for points with a tracked colour: the plan of
    /// [`Specialised::replan_tracked`].
    #[must_use]
    pub fn new_tracked(lighting: &Lighting, tracking: Option<Tracking>) -> Self {
        let mut s = Specialised::new(lighting);
        s.replan_tracked(lighting, tracking);
        s
    }

    /// Analyses `lighting` again in this plan's memory: the same as `*self =
    /// Specialised::new(lighting)`, without allocating once the plan has held as many
    /// lights.
    pub fn replan(&mut self, lighting: &Lighting) {
        self.replan_tracked(lighting, None);
    }

    /// [`Specialised::replan`] for points whose colour `GL_COLOR_MATERIAL` tracks as
    /// `tracking` ([`Specialised::eval_tracked`], [`Specialised::eval_lanes_tracked`]): a
    /// tracked face's plan keeps the light's own colour `x_cli` for each tracked
    /// component and the kernel multiplies it by the point's colour. Its other plans,
    /// and [`Specialised::eval`] on any plan, are those of `replan`; with `None` it is
    /// `replan`.
    pub fn replan_tracked(&mut self, lighting: &Lighting, tracking: Option<Tracking>) {
        let model = &lighting.model;
        let infinite_h =
            !model.local_viewer && lighting.specular_model == SpecularModel::HalfVector;
        let plan = |face: Face, out: &mut FacePlan| {
            let (m, flip) = lighting.material(face);
            let tracked = tracking.filter(|t| t.tracks(face)).map(|t| t.mode);
            let specular_tracked = tracked.is_some_and(|t| t == ColorMaterial::Specular);
            let a_cm = m.ambient.truncate();
            let d_cm = m.diffuse.truncate();
            let s_cm = m.specular.truncate();
            out.lights.clear();
            out.lights.extend(lighting.lights().iter().map(|l| {
                let specular = s_cm * l.specular().truncate();
                // A tracked specular colour may be non-zero where `s_cm` is zero.
                let lit = if specular_tracked {
                    l.specular().truncate() != Vec3::ZERO
                } else {
                    specular != Vec3::ZERO
                };
                let kind = LightKind::planned(l, lit, infinite_h);
                let vp = l.direction_to_light_or_zero(Vec3::ZERO);
                LightPlan {
                    light: *l,
                    kind,
                    index: kind.index(),
                    ambient: a_cm * l.ambient().truncate(),
                    diffuse: d_cm * l.diffuse().truncate(),
                    specular,
                    vp,
                    h: illume_math::half_vector_or_zero(vp, Vec3::Z),
                    att: l.attenuation(0.0),
                    spot: l.spot_factor(vp),
                }
            }));
            out.base = scene_color(m.emission.truncate(), a_cm, model.ambient.truncate());
            out.tracked = tracked;
            out.emission = m.emission.truncate();
            out.scene_ambient = a_cm * model.ambient.truncate();
            out.a_cs = model.ambient.truncate();
            out.alpha = lit_alpha(m.diffuse.w);
            out.shininess = m.shininess;
            out.flip = flip;
        };
        plan(Face::Front, &mut self.front);
        self.two_side = model.two_side;
        if model.two_side {
            plan(Face::Back, &mut self.back);
        }
        self.model = ModelKind::of(lighting);
        self.tracking = tracking;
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
        // `index()` is in 0..8: every value past 6 is 7.
        monomorphise!(
            self.model.index(),
            eval_plan::<7, _>(plan, &Untinted, position, n),
            [0 1 2 3 4 5 6],
            |M| eval_plan::<M, _>(plan, &Untinted, position, n)
        )
    }

    /// Lights one point of colour `color` under the plan's tracking
    /// ([`Specialised::replan_tracked`]): bit for bit [`Lighting::eval_tracked`]`(position,
    /// normal, face, tracking, color)`. Without tracking (or for an untracked face) it is
    /// [`Specialised::eval`].
    #[inline]
    #[must_use]
    pub fn eval_tracked(&self, position: Vec3, normal: Vec3, color: Vec4, face: Face) -> LitColor {
        let plan = self.plan(face);
        let Some(mode) = plan.tracked else {
            return self.eval(position, normal, face);
        };
        let n = if plan.flip { -normal } else { normal };
        let tint = Tinted {
            mode,
            color: color.to_array(),
        };
        monomorphise!(
            self.model.index(),
            eval_plan::<7, _>(plan, &tint, position, n),
            [0 1 2 3 4 5 6],
            |M| eval_plan::<M, _>(plan, &tint, position, n)
        )
    }

    /// The tracking the plan was made for ([`Specialised::replan_tracked`]).
    #[must_use]
    pub fn tracking(&self) -> Option<Tracking> {
        self.tracking
    }
}

/// The equation for one face plan, the model `ModelKind::ALL[MODEL]` fixed at compile
/// time, each light's kind too (`LightKind::ALL[l.index]`, which is `l.kind`).
#[inline(always)]
fn eval_plan<const MODEL: usize, T: Tint<f32>>(
    plan: &FacePlan,
    tint: &T,
    p: Vec3,
    n: Vec3,
) -> LitColor {
    // `Exact` always answers; the zero default is never taken.
    let (primary, secondary) = plan_sums::<MODEL, T>(plan, tint, p, n)
        .map_or(([0.0; 3], [0.0; 3]), |sums| equation::finish(&Exact, &sums));
    LitColor {
        primary: Vec3::from_array(primary).extend(tint::alpha(&Exact, tint, plan.alpha)),
        secondary: Vec3::from_array(secondary).extend(0.0),
    }
}

/// The sums of [`eval_plan`] before their clamps.
#[inline(always)]
fn plan_sums<const MODEL: usize, T: Tint<f32>>(
    plan: &FacePlan,
    tint: &T,
    p: Vec3,
    n: Vec3,
) -> Option<Sums<f32>> {
    let model = ModelKind::ALL[MODEL];
    let base = tint::scene(
        &Exact,
        tint,
        plan.base.to_array(),
        plan.emission.to_array(),
        plan.scene_ambient.to_array(),
        plan.a_cs.to_array(),
    );
    let (at, mut sums) = equation::begin(
        model,
        &Exact,
        base,
        p.to_array(),
        n.to_array(),
        plan.shininess,
    )?;
    for l in &plan.lights {
        // `index` is in 0..14: every value past 12 is 13.
        monomorphise!(
            l.index,
            kind_term::<13, T>(model, l, tint, &at, &mut sums),
            [0 1 2 3 4 5 6 7 8 9 10 11 12],
            |K| kind_term::<K, T>(model, l, tint, &at, &mut sums)
        )?;
    }
    Some(sums)
}

/// One light of kind `LightKind::ALL[KIND]`, fixed at compile time.
#[inline(always)]
fn kind_term<const KIND: usize, T: Tint<f32>>(
    model: ModelKind,
    l: &LightPlan,
    tint: &T,
    at: &At<f32>,
    sums: &mut Sums<f32>,
) -> Option<()> {
    equation::light_term(LightKind::ALL[KIND], model, l, &Exact, tint, at, sums)
}

const _: () = assert!(LightKind::ALL.len() == 14 && ModelKind::ALL.len() == 8);

#[cfg(test)]
mod tracked_tests;
