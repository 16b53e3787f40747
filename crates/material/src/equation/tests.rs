//! The body against the table: for every light kind and model, the terms the body
//! evaluates are exactly those [`Term::applies`] lists.

use std::cell::RefCell;
use std::collections::BTreeSet;

use illume_light::{EyeLight, Light};
use illume_math::{Mat4, Vec3, Vec4};

use super::*;

/// [`Exact`], recording every term announced (and, apart, every term announced as
/// reading the tracked colour).
#[derive(Default)]
struct Recorder(RefCell<BTreeSet<Term>>, RefCell<BTreeSet<Term>>);

impl Recorder {
    fn take(&self) -> BTreeSet<Term> {
        std::mem::take(&mut *self.0.borrow_mut())
    }
    fn take_tracked(&self) -> BTreeSet<Term> {
        std::mem::take(&mut *self.1.borrow_mut())
    }
}

impl Arithmetic<f32> for Recorder {
    fn pow(&self, x: f32, s: f32) -> f32 {
        Exact.pow(x, s)
    }
    fn normalize_or_zero(&self, v: V3<f32>) -> V3<f32> {
        Arithmetic::<f32>::normalize_or_zero(&Exact, v)
    }
    fn to_viewer(&self, point: V3<f32>) -> Option<V3<f32>> {
        Arithmetic::<f32>::to_viewer(&Exact, point)
    }
    fn to_light(&self, d: V3<f32>, len2: f32) -> Option<(V3<f32>, f32)> {
        Arithmetic::<f32>::to_light(&Exact, d, len2)
    }
    fn term(&self, term: Term) {
        self.0.borrow_mut().insert(term);
    }
    fn tracked(&self, term: Term) {
        self.1.borrow_mut().insert(term);
    }
}

/// An eye-space light read directly (white colours, the material folded in as 1).
struct Plain(EyeLight);

impl Source<f32> for Plain {
    fn ambient(&self) -> V3<f32> {
        self.0.ambient().truncate().to_array()
    }
    fn diffuse(&self) -> V3<f32> {
        self.0.diffuse().truncate().to_array()
    }
    fn specular(&self) -> V3<f32> {
        self.0.specular().truncate().to_array()
    }
    fn light_ambient(&self) -> V3<f32> {
        self.ambient()
    }
    fn light_diffuse(&self) -> V3<f32> {
        self.diffuse()
    }
    fn light_specular(&self) -> V3<f32> {
        self.specular()
    }
    fn position(&self) -> V3<f32> {
        self.0.position().truncate().to_array()
    }
    fn direction(&self) -> V3<f32> {
        self.0.direction_to_light_or_zero(Vec3::ZERO).to_array()
    }
    fn half_vector(&self) -> V3<f32> {
        illume_math::half_vector_or_zero(self.0.direction_to_light_or_zero(Vec3::ZERO), Vec3::Z)
            .to_array()
    }
    fn constant_attenuation(&self) -> f32 {
        self.0.attenuation(0.0)
    }
    fn attenuation_factors(&self) -> [f32; 3] {
        self.0.attenuation_factors()
    }
    fn spot_axis(&self) -> Option<V3<f32>> {
        let a = self.0.spot_axis();
        (a != Vec3::ZERO).then(|| a.to_array())
    }
    fn cos_cutoff(&self) -> f32 {
        self.0.cos_cutoff()
    }
    fn spot_exponent(&self) -> f32 {
        self.0.spot_exponent()
    }
}

/// A light of `kind` that reaches the point (0, 0, -2) with the normal +z, lit.
fn light_of(kind: LightKind) -> EyeLight {
    let position = if kind.positional {
        Vec4::new(0.0, 0.5, 1.0, 1.0)
    } else {
        Vec4::new(0.0, 0.5, 1.0, 0.0)
    };
    Light {
        position,
        specular: Vec4::ONE,
        spot_cutoff: if kind.spot { 60.0 } else { 180.0 },
        spot_exponent: 2.0,
        spot_direction: Vec3::new(0.0, -0.5, -3.0),
        linear_attenuation: if kind.attenuated { 0.25 } else { 0.0 },
        ..Light::gl_default(0)
    }
    .to_eye(Mat4::IDENTITY)
}

fn set(terms: impl Iterator<Item = Term>) -> BTreeSet<Term> {
    terms.collect()
}

/// The point's terms as a kernel evaluates them: the base with the tint
/// ([`tint::scene`]), [`begin`], [`finish`] and the lit alpha ([`tint::alpha`]).
fn point_terms<T: Tint<f32>>(ops: &Recorder, model: ModelKind, tint: &T) {
    let (p, n) = ([0.0, 0.0, -2.0], [0.0, 0.0, 1.0]);
    let base = tint::scene(ops, tint, [0.1; 3], [0.0; 3], [0.1; 3], [0.2; 3]);
    let Some((_, sums)) = begin(model, ops, base, p, n, 8.0) else {
        panic!("Exact gave up")
    };
    finish(ops, &sums);
    tint::alpha(ops, tint, 1.0);
}

/// One light's terms at a point it reaches and lights; the sum it added.
fn light_terms<T: Tint<f32>>(
    ops: &Recorder,
    kind: LightKind,
    model: ModelKind,
    tint: &T,
) -> V3<f32> {
    let (p, n) = ([0.0, 0.0, -2.0], [0.0, 0.0, 1.0]);
    let light = Plain(light_of(kind));
    let Some((at, mut sums)) = begin(model, &Exact, [0.0; 3], p, n, 8.0) else {
        panic!("Exact gave up")
    };
    assert!(light_term(kind, model, &light, ops, tint, &at, &mut sums).is_some());
    sums.primary
}

#[test]
fn the_body_evaluates_exactly_the_terms_of_the_table() {
    for model in ModelKind::ALL {
        let ops = Recorder::default();
        point_terms(&ops, model, &Untinted);
        assert_eq!(
            ops.take(),
            set(Term::all_applying(None, model)),
            "{model:?}"
        );
        assert!(ops.take_tracked().is_empty());
        for kind in LightKind::ALL {
            let added = light_terms(&ops, kind, model, &Untinted);
            // The light reached the point: its terms were all evaluated.
            assert!(
                added.iter().all(|&c| c > 0.0),
                "{kind:?} {model:?}: {added:?}"
            );
            let want = set(Term::all_applying(Some(kind), model));
            assert_eq!(ops.take(), want, "{kind:?} {model:?}");
            assert!(ops.take_tracked().is_empty(), "{kind:?} {model:?}");
        }
    }
}

/// The tracked colour (`GL_COLOR_MATERIAL`): in each mode, the body evaluates the same
/// terms as without it, and reads the point's colour in exactly those of them whose
/// material colour the mode tracks ([`crate::ColorMaterial::tracks`]).
#[test]
fn a_tracked_colour_is_read_in_exactly_the_terms_its_mode_tracks() {
    let tracked = |terms: BTreeSet<Term>, mode: crate::ColorMaterial| -> BTreeSet<Term> {
        terms.into_iter().filter(|&t| mode.tracks(t)).collect()
    };
    for mode in crate::ColorMaterial::ALL {
        let tint = Tinted {
            mode,
            color: [0.5, 0.75, 1.0, 0.5],
        };
        for model in ModelKind::ALL {
            let ops = Recorder::default();
            point_terms(&ops, model, &tint);
            let want = set(Term::all_applying(None, model));
            assert_eq!(ops.take(), want, "{mode:?} {model:?}");
            assert_eq!(
                ops.take_tracked(),
                tracked(want, mode),
                "{mode:?} {model:?}"
            );
            for kind in LightKind::ALL {
                let added = light_terms(&ops, kind, model, &tint);
                assert!(added.iter().all(|&c| c > 0.0), "{mode:?} {kind:?}");
                let want = set(Term::all_applying(Some(kind), model));
                assert_eq!(ops.take(), want, "{mode:?} {kind:?} {model:?}");
                let got = ops.take_tracked();
                assert_eq!(got, tracked(want, mode), "{mode:?} {kind:?} {model:?}");
            }
        }
    }
    // Every term a mode tracks is read somewhere.
    for mode in crate::ColorMaterial::ALL {
        assert!(Term::ALL.iter().any(|&t| mode.tracks(t)), "{mode:?}");
    }
}

#[test]
fn every_term_applies_somewhere_and_the_tables_are_complete() {
    for term in Term::ALL {
        let somewhere = ModelKind::ALL.iter().any(|&m| {
            term.applies(None, m) || LightKind::ALL.iter().any(|&k| term.applies(Some(k), m))
        });
        assert!(somewhere, "{term:?} applies nowhere");
    }
    // Every valid combination of flags, once: attenuated only for positional lights,
    // constant_h only for directional ones with a specular term.
    let mut seen = BTreeSet::new();
    for bits in 0..32u32 {
        let kind = LightKind {
            positional: bits & 1 != 0,
            spot: bits & 2 != 0,
            attenuated: bits & 4 != 0,
            specular: bits & 8 != 0,
            constant_h: bits & 16 != 0,
        };
        let valid = (kind.positional || !kind.attenuated)
            && (!kind.positional && kind.specular || !kind.constant_h);
        let i = kind.index();
        assert!(i < LightKind::ALL.len(), "{kind:?}");
        assert_eq!(LightKind::ALL[i] == kind, valid, "{kind:?}");
        if valid {
            assert!(seen.insert(i));
        }
    }
    assert_eq!(seen.len(), LightKind::ALL.len());
    for (i, m) in ModelKind::ALL.iter().enumerate() {
        assert_eq!(m.index(), i);
    }
}

#[test]
fn planned_kinds_are_in_the_table() {
    for l in &LightKind::ALL.map(light_of) {
        for specular in [false, true] {
            for infinite_h in [false, true] {
                let kind = LightKind::planned(l, specular, infinite_h);
                assert_eq!(LightKind::ALL[kind.index()], kind);
                assert_eq!(kind.positional, l.is_positional());
                assert_eq!(kind.specular, specular);
            }
        }
    }
}
