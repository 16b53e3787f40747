//! The hard cases of GL-REFERENCE.md section 7: f32 against f64, and what keeps f32 stable.
//!
//! Each case builds a small lighting setup, evaluates `Lighting::eval` (f32) and
//! `Lighting::eval_f64` on the same (f32) inputs widened, over a sweep of inputs where the
//! case has one, and reports the worst colour difference in 8-bit levels (unrounded).

use illume::light::Light;
use illume::material::{Face, LightModel, Lighting, Material};
use illume::math::{Mat4, Vec3, Vec4};

/// One hard case and what it measured.
#[derive(Clone, Debug)]
pub struct HardCase {
    /// What is hard.
    pub name: &'static str,
    /// What the code does about it.
    pub rule: &'static str,
    /// Inputs evaluated.
    pub samples: usize,
    /// Worst `|f32 - f64| * 255` over RGB and samples.
    pub max_error: f64,
    /// Samples where f32 and f64 differ by more than 1 level.
    pub over_one: usize,
}

fn white_spec(shininess: f32) -> Material {
    Material {
        ambient: Vec4::new(0.1, 0.1, 0.1, 1.0),
        diffuse: Vec4::new(0.3, 0.3, 0.3, 1.0),
        specular: Vec4::ONE,
        emission: Vec4::new(0.0, 0.0, 0.0, 1.0),
        shininess,
    }
}

fn lighting(light: &Light, modelview: Mat4, m: Material, local_viewer: bool) -> Lighting {
    let model = LightModel {
        local_viewer,
        ..LightModel::default()
    };
    let mut l = Lighting::new(model, m, m);
    l.add_light(light, modelview);
    l
}

fn directional(d: Vec3) -> Light {
    Light {
        position: d.extend(0.0),
        ..Light::gl_default(0)
    }
}

/// Worst f32-against-f64 error in levels of one evaluation.
fn error(l: &Lighting, p: Vec3, n: Vec3) -> f64 {
    let a = l.eval(p, n, Face::Front).color().as_dvec4();
    let b = l.eval_f64(p.as_dvec3(), n.as_dvec3(), Face::Front).color();
    (a - b).truncate().abs().max_element() * 255.0
}

fn case(
    name: &'static str,
    rule: &'static str,
    samples: impl IntoIterator<Item = (Lighting, Vec3, Vec3)>,
) -> HardCase {
    let mut max_error = 0.0f64;
    let mut over_one = 0;
    let mut count = 0;
    for (l, p, n) in samples {
        let e = error(&l, p, n);
        max_error = max_error.max(e);
        over_one += usize::from(e > 1.0);
        count += 1;
    }
    HardCase {
        name,
        rule,
        samples: count,
        max_error,
        over_one,
    }
}

/// `steps` values spread over `[a, b]`.
fn sweep(a: f64, b: f64, steps: usize) -> impl Iterator<Item = f64> {
    (0..steps).map(move |k| a + (b - a) * k as f64 / (steps - 1) as f64)
}

/// The hard cases, measured.
pub fn cases() -> Vec<HardCase> {
    let p = Vec3::new(0.0, 0.0, -3.0);
    vec![
        case(
            "h when l and v nearly cancel (light 1e-6..1e-2 rad from opposite the viewer, s = 128)",
            "`half_vector_or_zero` normalises `l + v` through `try_normalize`, which rescales by \
             the largest component before squaring, so a tiny sum keeps its direction; an exact \
             `h = 0` gives specular 0 (D5)",
            sweep(-6.0, -2.0, 400).map(|e| {
                let a = 10f64.powf(e) as f32;
                let l = lighting(
                    &directional(Vec3::new(a.sin(), 0.0, -a.cos())),
                    Mat4::IDENTITY,
                    white_spec(128.0),
                    false,
                );
                (l, p, Vec3::new(1.0, 0.0, -0.02).normalize())
            }),
        ),
        case(
            "attenuation with a tiny or zero denominator (kc = 0, kq = 1, d = 1e-30..1e-10; all factors 0)",
            "`saturating_recip`: a zero or overflowing `1/(kc + kl d + kq d^2)` saturates to \
             f32::MAX instead of inf, so `0 * att` stays 0 and the colour clamps to 1",
            sweep(-30.0, -10.0, 200)
                .map(|e| (10f64.powf(e) as f32, 1.0f32))
                .chain([(1e-3f32, 0.0f32)])
                .map(|(d, kq)| {
                    let light = Light {
                        position: (p + Vec3::new(0.0, d, 0.0)).extend(1.0),
                        constant_attenuation: 0.0,
                        quadratic_attenuation: kq,
                        ..Light::gl_default(0)
                    };
                    let mut m = white_spec(10.0);
                    m.specular = Vec4::new(0.0, 0.0, 0.0, 1.0);
                    m.diffuse = Vec4::new(0.5, 0.0, 0.0, 1.0);
                    (lighting(&light, Mat4::IDENTITY, m, false), p, Vec3::Y)
                }),
        ),
        case(
            "pow of a base just under 1 with exponent 128 (n.h = cos 0..0.3 rad)",
            "none needed: `powf` is accurate and the f32 rounding of n.h (6e-8 relative) grows to \
             at most 128 x 6e-8 = 8e-6 relative in `(n.h)^128`",
            sweep(0.0, 0.3, 2000).map(|a| {
                let a = a as f32;
                // l = v = h = +z and n tilted by a: n.h = cos(a).
                let l = lighting(
                    &directional(Vec3::Z),
                    Mat4::IDENTITY,
                    white_spec(128.0),
                    false,
                );
                (l, p, Vec3::new(a.sin(), 0.0, a.cos()))
            }),
        ),
        case(
            "grazing light (n.VP within 2e-7 of 0, 40 normals, s = 10)",
            "the spec's strict step `f = 1` only when `n.VP > 0`, in each precision: where f32 \
             rounds n.VP to the other side of 0 than f64 (|n.VP| below about 1e-7) the \
             highlight switches; nothing smooths it (GL does not)",
            (0..40).flat_map(|j| {
                let a = j as f32 * 0.157;
                let n = Vec3::new(a.cos() * 0.6, a.sin() * 0.6, 0.8).normalize();
                let perp = n.cross(Vec3::new(a.sin(), -a.cos(), 0.3)).normalize();
                sweep(-2e-7, 2e-7, 101).map(move |t| {
                    let l = lighting(
                        &directional(perp + n * t as f32),
                        Mat4::IDENTITY,
                        white_spec(10.0),
                        false,
                    );
                    (l, Vec3::new(0.0, 0.0, -3.0), n)
                })
            }),
        ),
        case(
            "huge coordinates (light 1e6 away from the origin of a rotated modelview, point 3 units from it)",
            "none: the f32 modelview product rounds the light's eye position to about 0.06 (1e6 \
             ulp), which moves VP by up to 0.02 rad 3 units away; keep scenes near the origin \
             (GL has the same f32 limit)",
            sweep(0.0, 1.0, 200).map(|k| {
                let k = k as f32;
                let far = Vec3::new(1.0e6, 0.0, 0.0);
                let mv = Mat4::from_rotation_y(0.5) * Mat4::from_translation(-far);
                let light = Light {
                    position: (far + Vec3::new(0.7 + k, 2.3, 0.1 * k)).extend(1.0),
                    ..Light::gl_default(0)
                };
                let point = (mv * (far + Vec3::new(0.0, 0.0, -3.0)).extend(1.0)).truncate();
                (
                    lighting(&light, mv, white_spec(50.0), true),
                    point,
                    (Mat4::from_rotation_y(0.5) * Vec4::new(0.3, 1.0, 0.2, 0.0))
                        .truncate()
                        .normalize(),
                )
            }),
        ),
        case(
            "tiny coordinates (the whole setup scaled by 1e-6, with quadratic attenuation)",
            "none needed: relative precision does not depend on scale while d^2 stays a normal \
             float (d > 1e-19)",
            sweep(0.0, 1.0, 200).map(|k| {
                let s = 1e-6f32;
                let light = Light {
                    position: Vec4::new(s * (0.5 + k as f32), s * 2.0, -s, 1.0),
                    constant_attenuation: 0.0,
                    quadratic_attenuation: 1e-12,
                    ..Light::gl_default(0)
                };
                let n = Vec3::new(0.1, 1.0, 0.3).normalize();
                (
                    lighting(&light, Mat4::IDENTITY, white_spec(30.0), true),
                    Vec3::new(0.0, 0.0, -3.0 * s),
                    n,
                )
            }),
        ),
        case(
            "zero and denormal normals under GL_NORMALIZE (|n| = 0, 1e-45..1e-38)",
            "`normalize_or_zero` rescales by the largest component first, so denormal normals \
             normalise exactly; a zero normal stays zero (emission and ambient only, D6)",
            sweep(-45.0, -38.0, 100)
                .map(|e| 10f64.powf(e) as f32)
                .chain([0.0])
                .map(|len| {
                    let n = illume::math::normalize_or_zero(Vec3::new(len, len * 0.5, len));
                    let l = lighting(
                        &directional(Vec3::new(1.0, 0.5, 1.0)),
                        Mat4::IDENTITY,
                        white_spec(20.0),
                        false,
                    );
                    (l, p, n)
                }),
        ),
        case(
            "non-unit normals without GL_NORMALIZE (|n| = 1e-3..1e30)",
            "the normal is used as given; `n.VP` and the specular factor saturate to f32::MAX \
             instead of inf, so a zero colour channel stays 0 (not NaN) and the rest clamps",
            sweep(-3.0, 30.0, 100).map(|e| {
                let len = 10f64.powf(e) as f32;
                let l = lighting(
                    &directional(Vec3::new(0.2, 0.3, 1.0)),
                    Mat4::IDENTITY,
                    white_spec(20.0),
                    false,
                );
                (l, p, Vec3::new(0.0, 0.3, 1.0).normalize() * len)
            }),
        ),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn by_name(cases: &[HardCase], start: &str) -> HardCase {
        cases
            .iter()
            .find(|c| c.name.starts_with(start))
            .cloned()
            .unwrap_or_else(|| panic!("no case {start}"))
    }

    #[test]
    fn the_stable_cases_agree_with_f64_to_a_tenth_of_a_level() {
        let cases = cases();
        let h = by_name(&cases, "h when");
        assert!(h.max_error < 0.1, "{}: {} levels", h.name, h.max_error);
        for start in [
            "attenuation",
            "pow of",
            "tiny",
            "zero and denormal",
            "non-unit",
        ] {
            let c = by_name(&cases, start);
            assert!(c.samples > 50, "{}: {} samples", c.name, c.samples);
            assert!(c.max_error < 0.01, "{}: {} levels", c.name, c.max_error);
        }
    }

    #[test]
    fn grazing_light_disagrees_only_where_f32_rounds_n_dot_vp_across_zero() {
        let c = by_name(&cases(), "grazing");
        // The highlight switches on in one precision only ...
        assert!(c.over_one > 0, "no disagreement measured: {c:?}");
        // ... and only very close to grazing: here |n.VP| <= 1e-6 over 2001 samples, the
        // disagreements are the few whose f32 n.VP rounds to the other side of zero.
        assert!(c.over_one * 10 < c.samples, "{c:?}");
    }

    #[test]
    fn huge_coordinates_lose_precision_in_the_modelview_product() {
        let c = by_name(&cases(), "huge");
        assert!(c.max_error > 0.01, "{c:?}");
    }

    #[test]
    fn an_exact_h_of_zero_gives_no_highlight_in_either_precision() {
        let l = lighting(
            &directional(Vec3::NEG_Z),
            Mat4::IDENTITY,
            white_spec(128.0),
            false,
        );
        let n = Vec3::NEG_Z;
        let p = Vec3::new(0.0, 0.0, -3.0);
        let a = l.eval(p, n, Face::Front).color();
        let b = l.eval_f64(p.as_dvec3(), n.as_dvec3(), Face::Front).color();
        // ambient 0.2*0.1 + 0.1*0 + diffuse 0.3: no specular at all.
        assert!((a.x - 0.32).abs() < 1e-6, "{a}");
        assert!((b.x - 0.32).abs() < 1e-6, "{b}");
    }
}
