//! The GLSL 1.20 program for `shading = "phong"`: GL's lighting equation
//! (GL-REFERENCE.md section 1) per fragment, specialised for one scene.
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

use std::fmt::Write as _;

use illume::scene::Scene;

/// The vertex and fragment shader sources for `scene`; `normalize` is the object's GL_NORMALIZE.
///
/// Varyings: the eye-space position `V = (MV v).xyz / (MV v).w` and the eye-space
/// normal `N = normal_matrix n` (normalised per vertex when `normalize`), both
/// interpolated perspective-correctly; `gl_Position = ftransform()` so that
/// coverage and depth equal the fixed-function objects'.
pub(crate) fn sources(scene: &Scene, normalize: bool) -> (String, String) {
    let normal = if normalize {
        "normalize(gl_NormalMatrix * gl_Normal)"
    } else {
        "gl_NormalMatrix * gl_Normal"
    };
    let vertex = format!(
        "#version 120
varying vec3 eye_pos;
varying vec3 eye_normal;
void main() {{
    vec4 e = gl_ModelViewMatrix * gl_Vertex;
    eye_pos = e.xyz / e.w;
    eye_normal = {normal};
    gl_Position = ftransform();
}}
"
    );

    let lm = &scene.light_model;
    let mut f = String::from(
        "#version 120
varying vec3 eye_pos;
varying vec3 eye_normal;
// x^y with x^0 = 1 (also 0^0) and 0^y = 0 for y > 0; GLSL's pow(0, y) is undefined.
float power(float x, float y) {
    if (y == 0.0) return 1.0;
    if (x <= 0.0) return 0.0;
    return pow(x, y);
}
void main() {
    vec3 n = normalize(eye_normal);
    vec4 ma = gl_FrontMaterial.ambient;
    vec4 md = gl_FrontMaterial.diffuse;
    vec4 ms = gl_FrontMaterial.specular;
    vec4 me = gl_FrontMaterial.emission;
    float sh = gl_FrontMaterial.shininess;
",
    );
    if lm.two_side {
        f.push_str(
            "    if (!gl_FrontFacing) {
        n = -n;
        ma = gl_BackMaterial.ambient;
        md = gl_BackMaterial.diffuse;
        ms = gl_BackMaterial.specular;
        me = gl_BackMaterial.emission;
        sh = gl_BackMaterial.shininess;
    }
",
        );
    }
    f.push_str("    vec3 V = eye_pos;\n");
    f.push_str(if lm.local_viewer {
        "    vec3 vpe = -normalize(V);\n"
    } else {
        "    vec3 vpe = vec3(0.0, 0.0, 1.0);\n"
    });
    f.push_str("    vec3 primary = me.rgb + ma.rgb * gl_LightModel.ambient.rgb;\n    vec3 secondary = vec3(0.0);\n");
    let spec_target = if lm.separate_specular {
        "secondary"
    } else {
        "primary"
    };
    for l in scene.lights.iter().filter(|l| l.enabled) {
        let i = l.id;
        let ls = format!("gl_LightSource[{i}]");
        let _ = writeln!(f, "    {{ // GL_LIGHT{i}");
        if l.light.position.w == 0.0 {
            let _ = writeln!(
                f,
                "        vec3 vp = normalize({ls}.position.xyz);\n        float fac = 1.0;"
            );
        } else {
            let _ = writeln!(
                f,
                "        vec3 d = {ls}.position.xyz / {ls}.position.w - V;
        float dist = length(d);
        vec3 vp = d / dist;
        float fac = 1.0 / ({ls}.constantAttenuation + {ls}.linearAttenuation * dist + {ls}.quadraticAttenuation * dist * dist);"
            );
        }
        if l.light.spot_cutoff != 180.0 {
            let _ = writeln!(
                f,
                "        float t = dot(-vp, normalize({ls}.spotDirection));
        fac *= t >= {ls}.spotCosCutoff ? power(max(t, 0.0), {ls}.spotExponent) : 0.0;"
            );
        }
        let _ = writeln!(
            f,
            "        float ndotl = dot(n, vp);
        vec3 h = vp + vpe;
        float hl = length(h);
        float ndoth = hl > 0.0 ? max(dot(n, h / hl), 0.0) : 0.0;
        float fi = ndotl > 0.0 ? 1.0 : 0.0;
        primary += fac * (ma.rgb * {ls}.ambient.rgb + max(ndotl, 0.0) * md.rgb * {ls}.diffuse.rgb);
        {spec_target} += fac * fi * power(ndoth, sh) * ms.rgb * {ls}.specular.rgb;
    }}"
        );
    }
    f.push_str(
        "    vec3 c = clamp(clamp(primary, 0.0, 1.0) + clamp(secondary, 0.0, 1.0), 0.0, 1.0);
    gl_FragColor = vec4(c, clamp(md.a, 0.0, 1.0));
}
",
    );
    (vertex, f)
}
