//! The GLSL 1.20 program for `shading = "phong"` (`illume_mesa::phong`), specialised
//! for one scene.
//!
//! The source is generated: one straight-line block per enabled light (its
//! kind - directional or positional, spot or not - and the light model's
//! switches are decided here; the values come from GL's built-in uniforms
//! `gl_LightSource[i]`, `gl_FrontMaterial`/`gl_BackMaterial` and
//! `gl_LightModel`, i.e. from the same state the fixed-function objects use).
//! It follows the spec, not Mesa's deviations D1-D7:
//! `x^0 = 1` (including `0^0`), `f_i` a strict step on `n.VP > 0`, spot cone
//! `t >= cos(cutoff)`, `h = 0` gives `n.h = 0`, primary and secondary clamped
//! separately and then their sum.

use illume::scene::Scene;
use illume_mesa::phong::{PhongLight, PhongSetup};

/// The vertex and fragment shader sources for `scene`; `normalize` is the object's GL_NORMALIZE.
///
/// The lights' terms are summed in file order; the tracked colour of `color` objects is
/// baked into the material by the caller, so GL_COLOR_MATERIAL stays off here.
pub(crate) fn sources(scene: &Scene, normalize: bool) -> (String, String) {
    let lm = &scene.light_model;
    let setup = PhongSetup {
        lights: scene
            .lights
            .iter()
            .filter(|l| l.enabled)
            .map(|l| PhongLight {
                id: l.id,
                positional: l.light.position.w != 0.0,
                spot: l.light.spot_cutoff != 180.0,
            })
            .collect(),
        local_viewer: lm.local_viewer,
        two_side: lm.two_side,
        separate_specular: lm.separate_specular,
        normalize,
        color_material: None,
    };
    illume_mesa::phong::sources(&setup)
}
