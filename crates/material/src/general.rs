//! The general kernel: [`crate::Lighting::eval`] and [`crate::Lighting::eval_f64`], the
//! equation of [`crate::equation`] with what the light alone tells ([`LightKind::of`])
//! and every product with the material computed when the body reads it.

use illume_light::{EyeLight, EyeLight64};
use illume_math::{DVec3, Vec3};

use crate::equation::{
    self, Arithmetic, Exact, LightKind, ModelKind, Source, Untinted, V3, lit_alpha, scene_color,
};
use crate::{Face, Lighting, LitColor, LitColor64};

/// An eye-space light seen with one material's colours (ambient, diffuse, specular).
struct Unplanned<'a, L, V> {
    light: &'a L,
    a_cm: V,
    d_cm: V,
    s_cm: V,
}

macro_rules! unplanned_source {
    ($L:ident, $S:ident, $V3:ident, $math:path) => {
        impl Source<$S> for Unplanned<'_, $L, $V3> {
            #[inline(always)]
            fn ambient(&self) -> V3<$S> {
                (self.a_cm * self.light.ambient().truncate()).to_array()
            }
            #[inline(always)]
            fn diffuse(&self) -> V3<$S> {
                (self.d_cm * self.light.diffuse().truncate()).to_array()
            }
            #[inline(always)]
            fn specular(&self) -> V3<$S> {
                (self.s_cm * self.light.specular().truncate()).to_array()
            }
            #[inline(always)]
            fn light_ambient(&self) -> V3<$S> {
                self.light.ambient().truncate().to_array()
            }
            #[inline(always)]
            fn light_diffuse(&self) -> V3<$S> {
                self.light.diffuse().truncate().to_array()
            }
            #[inline(always)]
            fn light_specular(&self) -> V3<$S> {
                self.light.specular().truncate().to_array()
            }
            #[inline(always)]
            fn position(&self) -> V3<$S> {
                self.light.position().truncate().to_array()
            }
            #[inline(always)]
            fn direction(&self) -> V3<$S> {
                self.light.direction_to_light_or_zero($V3::ZERO).to_array()
            }
            #[inline(always)]
            fn half_vector(&self) -> V3<$S> {
                use $math as m;
                let vp = self.light.direction_to_light_or_zero($V3::ZERO);
                m::half_vector_or_zero(vp, $V3::Z).to_array()
            }
            #[inline(always)]
            fn constant_attenuation(&self) -> $S {
                self.light.attenuation(0.0)
            }
            #[inline(always)]
            fn attenuation_factors(&self) -> [$S; 3] {
                self.light.attenuation_factors()
            }
            #[inline(always)]
            fn spot_axis(&self) -> Option<V3<$S>> {
                let a = self.light.spot_axis();
                (a != $V3::ZERO).then(|| a.to_array())
            }
            #[inline(always)]
            fn cos_cutoff(&self) -> $S {
                self.light.cos_cutoff()
            }
            #[inline(always)]
            fn spot_exponent(&self) -> $S {
                self.light.spot_exponent()
            }
        }
    };
}
unplanned_source!(EyeLight, f32, Vec3, illume_math);
unplanned_source!(EyeLight64, f64, DVec3, illume_math::f64);

/// [`Lighting::eval_with`]; `None` when `ops` gives up.
#[inline(always)]
pub(crate) fn eval<A: Arithmetic<f32>>(
    lighting: &Lighting,
    position: Vec3,
    normal: Vec3,
    face: Face,
    ops: &A,
) -> Option<LitColor> {
    let (m, flip) = lighting.material(face);
    eval_material(lighting, m, flip, position, normal, ops)
}

/// [`eval`] with the material `m` and normal sign `flip` given (the material of a face
/// with a tracked colour applied, [`Lighting::eval_tracked`]).
#[inline(always)]
pub(crate) fn eval_material<A: Arithmetic<f32>>(
    lighting: &Lighting,
    m: &crate::Material,
    flip: bool,
    position: Vec3,
    normal: Vec3,
    ops: &A,
) -> Option<LitColor> {
    let n = if flip { -normal } else { normal };
    let model = ModelKind::of(lighting);
    let (a_cm, d_cm, s_cm) = (
        m.ambient.truncate(),
        m.diffuse.truncate(),
        m.specular.truncate(),
    );
    let base = scene_color(
        m.emission.truncate(),
        a_cm,
        lighting.model.ambient.truncate(),
    );
    let (at, mut sums) = equation::begin(
        model,
        ops,
        base.to_array(),
        position.to_array(),
        n.to_array(),
        m.shininess,
    )?;
    for light in lighting.lights() {
        let source = Unplanned {
            light,
            a_cm,
            d_cm,
            s_cm,
        };
        let kind = LightKind::of(light);
        equation::light_term(kind, model, &source, ops, &Untinted, &at, &mut sums)?;
    }
    let (primary, secondary) = equation::finish(ops, &sums);
    Some(LitColor {
        primary: Vec3::from_array(primary).extend(lit_alpha(m.diffuse.w)),
        secondary: Vec3::from_array(secondary).extend(0.0),
    })
}

/// [`Lighting::eval_f64`].
#[inline]
pub(crate) fn eval_f64(
    lighting: &Lighting,
    position: DVec3,
    normal: DVec3,
    face: Face,
) -> LitColor64 {
    let (m, _) = lighting.material(face);
    // `Exact` always answers; the zero default is never taken.
    let (primary, secondary) = sums_f64(lighting, position, normal, face)
        .map_or(([0.0; 3], [0.0; 3]), |sums| equation::finish(&Exact, &sums));
    LitColor64 {
        primary: DVec3::from_array(primary).extend(lit_alpha(f64::from(m.diffuse.w))),
        secondary: DVec3::from_array(secondary).extend(0.0),
    }
}

/// The sums of [`eval_f64`] before their clamps.
#[inline]
fn sums_f64(
    lighting: &Lighting,
    position: DVec3,
    normal: DVec3,
    face: Face,
) -> Option<equation::Sums<f64>> {
    let (m, flip) = lighting.material(face);
    let n = if flip { -normal } else { normal };
    let model = ModelKind::of(lighting);
    let (a_cm, d_cm, s_cm) = (
        m.ambient.truncate().as_dvec3(),
        m.diffuse.truncate().as_dvec3(),
        m.specular.truncate().as_dvec3(),
    );
    let base = scene_color(
        m.emission.truncate().as_dvec3(),
        a_cm,
        lighting.model.ambient.truncate().as_dvec3(),
    );
    let (at, mut sums) = equation::begin(
        model,
        &Exact,
        base.to_array(),
        position.to_array(),
        n.to_array(),
        f64::from(m.shininess),
    )?;
    for light in lighting.lights_f64() {
        let source = Unplanned {
            light,
            a_cm,
            d_cm,
            s_cm,
        };
        let kind = LightKind::of_f64(light);
        equation::light_term(kind, model, &source, &Exact, &Untinted, &at, &mut sums)?;
    }
    Some(sums)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_never_gives_up() {
        let degenerate = [
            [0.0; 3],
            [f32::NAN, 0.0, 1.0],
            [f32::INFINITY, 0.0, 0.0],
            [1e-30, 0.0, 0.0],
            [1e30, 1e30, 1e30],
        ];
        for d in degenerate {
            let len2 = equation::dot(&d, &d);
            assert!(Arithmetic::<f32>::to_light(&Exact, d, len2).is_some());
            assert!(Arithmetic::<f32>::to_viewer(&Exact, d).is_some());
            let d64 = d.map(f64::from);
            let len2 = equation::dot(&d64, &d64);
            assert!(Arithmetic::<f64>::to_light(&Exact, d64, len2).is_some());
            assert!(Arithmetic::<f64>::to_viewer(&Exact, d64).is_some());
        }
    }
}
