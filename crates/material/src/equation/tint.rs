//! The colour tracked under `GL_COLOR_MATERIAL` as an input of the body, per point (or
//! per lane): the material colours `glColorMaterial` names are the point's colour `c`,
//! the others the plan's constants.
//!
//! ```text
//! e_cm + a_cm a_cs   ->  c + a_cm a_cs        (Emission tracked)
//!                        e_cm + c a_cs        (Ambient, AmbientAndDiffuse)
//! a_cm a_cli         ->  c a_cli              (Ambient, AmbientAndDiffuse)
//! d_cm d_cli         ->  c d_cli              (Diffuse, AmbientAndDiffuse)
//! s_cm s_cli         ->  c s_cli              (Specular)
//! clamp(d_cm.a)      ->  clamp(c.a)           (Diffuse, AmbientAndDiffuse)
//! ```
//!
//! Each product is the one the general kernel computes from the material with the colour
//! applied ([`crate::Material::with_color`]), in the same order, so the same bits. A
//! kernel without tracking passes [`Untinted`], whose answers are constants: its
//! instance has no extra multiply.

use super::{Arithmetic, Num, Term, V3, add};
use crate::ColorMaterial;

/// The per-point colour the body reads in place of the tracked material colours.
pub(crate) trait Tint<N: Num> {
    /// The tracking mode and the point's colour `(r, g, b, a)`, `None` without tracking.
    fn tracked(&self) -> Option<(ColorMaterial, &[N; 4])>;
}

/// No tracked colour: every material colour is the plan's.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Untinted;

impl<N: Num> Tint<N> for Untinted {
    #[inline(always)]
    fn tracked(&self) -> Option<(ColorMaterial, &[N; 4])> {
        None
    }
}

/// The colour `color` tracked in `mode`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Tinted<N: Num> {
    pub mode: ColorMaterial,
    pub color: [N; 4],
}

impl<N: Num> Tint<N> for Tinted<N> {
    #[inline(always)]
    fn tracked(&self) -> Option<(ColorMaterial, &[N; 4])> {
        Some((self.mode, &self.color))
    }
}

/// `c` when `tint` tracks the material colour of `term`, announced with
/// [`Arithmetic::tracked`].
#[inline(always)]
fn color_of<'a, N: Num, T: Tint<N>, A: Arithmetic<N>>(
    ops: &A,
    tint: &'a T,
    term: Term,
) -> Option<&'a [N; 4]> {
    let (mode, c) = tint.tracked()?;
    mode.tracks(term).then(|| {
        ops.tracked(term);
        c
    })
}

/// The product of `term` (ambient, diffuse or specular): `c * light()` (the light's own
/// colour) when tracked, else `product` (the plan's `x_cm * x_cli`).
#[inline(always)]
pub(crate) fn product<N: Num, T: Tint<N>, A: Arithmetic<N>>(
    ops: &A,
    tint: &T,
    term: Term,
    product: V3<N>,
    light: impl FnOnce() -> V3<N>,
) -> V3<N> {
    match color_of(ops, tint, term) {
        Some(c) => {
            let l = light();
            [c[0] * l[0], c[1] * l[1], c[2] * l[2]]
        }
        None => product,
    }
}

/// The base `e_cm + a_cm a_cs` ([`super::scene_color`]) with the tracked colour: `c +
/// a_cm a_cs` (emission tracked), `e_cm + c a_cs` (ambient tracked), else `base`.
/// `emission` is `e_cm`, `ambient` `a_cm a_cs`, `a_cs` the model ambient.
#[inline(always)]
pub(crate) fn scene<N: Num, T: Tint<N>, A: Arithmetic<N>>(
    ops: &A,
    tint: &T,
    base: V3<N>,
    emission: V3<N>,
    ambient: V3<N>,
    a_cs: V3<N>,
) -> V3<N> {
    if let Some(c) = color_of(ops, tint, Term::Emission) {
        return add(&[c[0], c[1], c[2]], &ambient);
    }
    match color_of(ops, tint, Term::SceneAmbient) {
        Some(c) => add(&emission, &[c[0] * a_cs[0], c[1] * a_cs[1], c[2] * a_cs[2]]),
        None => base,
    }
}

/// The lit alpha ([`super::lit_alpha`]): `clamp(c.a)` when the diffuse colour is tracked,
/// else `lit`, the plan's `clamp(d_cm.a)`.
#[inline(always)]
pub(crate) fn alpha<N: Num, T: Tint<N>, A: Arithmetic<N>>(ops: &A, tint: &T, lit: N) -> N {
    match color_of(ops, tint, Term::Clamp) {
        Some(c) => super::lit_alpha(c[3]),
        None => lit,
    }
}
