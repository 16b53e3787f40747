//! The GLSL 1.20 program that draws `ILLUME_PHONG`: GL's lighting equation
//! (GL-REFERENCE.md section 1) per fragment, specialised for one light set-up.
//!
//! The source is generated: one straight-line block per enabled light (its kind -
//! directional or positional, spot or not - and the light model's switches are decided
//! here; the values come from GL's built-in uniforms `gl_LightSource[i]`,
//! `gl_FrontMaterial`/`gl_BackMaterial` and `gl_LightModel`, i.e. from the same state
//! the fixed-function draws use). It follows the spec, not Mesa's deviations D1-D7:
//! `x^0 = 1` (including `0^0`), `f_i` a strict step on `n.VP > 0`, spot cone
//! `t >= cos(cutoff)`, `h = 0` gives `n.h = 0`, primary and secondary clamped separately
//! and then their sum.

use std::fmt::Write as _;

/// One enabled light as the program needs to know it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct PhongLight {
    /// `GL_LIGHT0 + id`.
    pub id: u8,
    /// Eye-space position `w != 0`.
    pub positional: bool,
    /// Spot cutoff other than 180.
    pub spot: bool,
}

/// Everything a phong program is specialised on.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct PhongSetup {
    /// The enabled lights, in the order their terms are summed.
    pub lights: Vec<PhongLight>,
    /// `GL_LIGHT_MODEL_LOCAL_VIEWER`.
    pub local_viewer: bool,
    /// `GL_LIGHT_MODEL_TWO_SIDE`.
    pub two_side: bool,
    /// `GL_LIGHT_MODEL_COLOR_CONTROL` is `GL_SEPARATE_SPECULAR_COLOR`.
    pub separate_specular: bool,
    /// `GL_NORMALIZE`: the eye-space normal is normalised per vertex too.
    pub normalize: bool,
    /// `GL_COLOR_MATERIAL` when enabled: its face and mode (`glColorMaterial`); the
    /// tracked material colours then come from the interpolated vertex colour.
    pub color_material: Option<(u32, u32)>,
}

/// The vertex and fragment shader sources for `setup`.
///
/// Varyings: the eye-space position `V = (MV v).xyz / (MV v).w` and the eye-space normal
/// `N = normal_matrix n` (normalised per vertex under `normalize`), both interpolated
/// perspective-correctly; `gl_Position = ftransform()` so that coverage and depth equal
/// the fixed-function draws'.
#[must_use]
pub fn sources(setup: &PhongSetup) -> (String, String) {
    use illume_gl::{AMBIENT, AMBIENT_AND_DIFFUSE, BACK, DIFFUSE, EMISSION, FRONT, SPECULAR};
    let normal = if setup.normalize {
        "normalize(gl_NormalMatrix * gl_Normal)"
    } else {
        "gl_NormalMatrix * gl_Normal"
    };
    let (color_varying, color_assign) = if setup.color_material.is_some() {
        (
            "varying vec4 vertex_color;\n",
            "    vertex_color = gl_Color;\n",
        )
    } else {
        ("", "")
    };
    let vertex = format!(
        "#version 120
varying vec3 eye_pos;
varying vec3 eye_normal;
{color_varying}void main() {{
    vec4 e = gl_ModelViewMatrix * gl_Vertex;
    eye_pos = e.xyz / e.w;
    eye_normal = {normal};
{color_assign}    gl_Position = ftransform();
}}
"
    );

    let mut f = format!(
        "#version 120
varying vec3 eye_pos;
varying vec3 eye_normal;
{color_varying}// x^y with x^0 = 1 (also 0^0) and 0^y = 0 for y > 0; GLSL's pow(0, y) is undefined.
float power(float x, float y) {{
    if (y == 0.0) return 1.0;
    if (x <= 0.0) return 0.0;
    return pow(x, y);
}}
void main() {{
    vec3 n = normalize(eye_normal);
    vec4 ma = gl_FrontMaterial.ambient;
    vec4 md = gl_FrontMaterial.diffuse;
    vec4 ms = gl_FrontMaterial.specular;
    vec4 me = gl_FrontMaterial.emission;
    float sh = gl_FrontMaterial.shininess;
"
    );
    // The tracked colours of `face` replaced by the vertex colour (GL_COLOR_MATERIAL).
    let tracked = |f: &mut String, face: u32, indent: &str| {
        if let Some((cm_face, mode)) = setup.color_material
            && (cm_face == face || cm_face == illume_gl::FRONT_AND_BACK)
        {
            let names: &[&str] = match mode {
                AMBIENT => &["ma"],
                DIFFUSE => &["md"],
                SPECULAR => &["ms"],
                EMISSION => &["me"],
                AMBIENT_AND_DIFFUSE => &["ma", "md"],
                _ => &[],
            };
            for name in names {
                let _ = writeln!(f, "{indent}{name} = vertex_color;");
            }
        }
    };
    tracked(&mut f, FRONT, "    ");
    if setup.two_side {
        f.push_str(
            "    if (!gl_FrontFacing) {
        n = -n;
        ma = gl_BackMaterial.ambient;
        md = gl_BackMaterial.diffuse;
        ms = gl_BackMaterial.specular;
        me = gl_BackMaterial.emission;
        sh = gl_BackMaterial.shininess;
",
        );
        tracked(&mut f, BACK, "        ");
        f.push_str("    }\n");
    }
    f.push_str("    vec3 V = eye_pos;\n");
    f.push_str(if setup.local_viewer {
        "    vec3 vpe = -normalize(V);\n"
    } else {
        "    vec3 vpe = vec3(0.0, 0.0, 1.0);\n"
    });
    f.push_str("    vec3 primary = me.rgb + ma.rgb * gl_LightModel.ambient.rgb;\n    vec3 secondary = vec3(0.0);\n");
    let spec_target = if setup.separate_specular {
        "secondary"
    } else {
        "primary"
    };
    for l in &setup.lights {
        let i = l.id;
        let ls = format!("gl_LightSource[{i}]");
        let _ = writeln!(f, "    {{ // GL_LIGHT{i}");
        if l.positional {
            let _ = writeln!(
                f,
                "        vec3 d = {ls}.position.xyz / {ls}.position.w - V;
        float dist = length(d);
        vec3 vp = d / dist;
        float fac = 1.0 / ({ls}.constantAttenuation + {ls}.linearAttenuation * dist + {ls}.quadraticAttenuation * dist * dist);"
            );
        } else {
            let _ = writeln!(
                f,
                "        vec3 vp = normalize({ls}.position.xyz);\n        float fac = 1.0;"
            );
        }
        if l.spot {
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
