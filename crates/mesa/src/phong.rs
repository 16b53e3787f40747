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
//!
//! The equation's terms are those of `illume_material::equation::Term`: the program has
//! exactly the terms [`Term::applies`] lists for each light's kind and the light model
//! (each spelled once, by [`glsl`], and marked `/* Term */` in the source), so a term
//! added to the table must be spelled here too (the match is exhaustive) and the tests
//! check the markers against the table.

use std::fmt::Write as _;

use illume_material::equation::{LightKind, ModelKind, Term};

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

impl PhongLight {
    /// What the program knows about the light: positional lights always evaluate the
    /// full attenuation, every light the specular term with a half vector per fragment.
    #[must_use]
    pub fn kind(&self) -> LightKind {
        LightKind {
            positional: self.positional,
            spot: self.spot,
            attenuated: self.positional,
            specular: true,
            constant_h: false,
        }
    }
}

impl PhongSetup {
    /// The light model as the equation's table names it (GL's half-vector term).
    #[must_use]
    pub fn model(&self) -> ModelKind {
        ModelKind {
            local_viewer: self.local_viewer,
            separate_specular: self.separate_specular,
            reflection: false,
        }
    }
}

/// The GLSL of `term`, marked `/* Term */`; for a light's term `ls` is its
/// `gl_LightSource[i]`.
///
/// Statements end in `;`; the products of [`Term::Ambient`], [`Term::Diffuse`],
/// [`Term::Specular`], [`Term::Emission`] and [`Term::SceneAmbient`] are expressions, and
/// [`Term::SecondaryColor`] is the name of the sum the specular terms go to. The
/// variables are the program's: `V`, `n`, `vp`, `vpe`, `dist`, `fac`, `ndotl`, `fi`,
/// `ndoth`, `sh` and the material colours `ma`, `md`, `ms`, `me`.
#[must_use]
pub fn glsl(term: Term, ls: &str) -> String {
    let code = match term {
        Term::Emission => "me.rgb".to_string(),
        Term::SceneAmbient => "ma.rgb * gl_LightModel.ambient.rgb".to_string(),
        Term::Attenuation => format!(
            "float fac = 1.0 / ({ls}.constantAttenuation + {ls}.linearAttenuation * dist + {ls}.quadraticAttenuation * dist * dist);"
        ),
        Term::Spot => format!(
            "float t = dot(-vp, normalize({ls}.spotDirection));
        fac *= t >= {ls}.spotCosCutoff ? power(max(t, 0.0), {ls}.spotExponent) : 0.0;"
        ),
        Term::Ambient => format!("ma.rgb * {ls}.ambient.rgb"),
        Term::Diffuse => format!("max(ndotl, 0.0) * md.rgb * {ls}.diffuse.rgb"),
        Term::Specular => format!("fac * fi * power(ndoth, sh) * ms.rgb * {ls}.specular.rgb"),
        Term::HalfVector => "vec3 h = vp + vpe;
        float hl = length(h);
        float ndoth = hl > 0.0 ? max(dot(n, h / hl), 0.0) : 0.0;"
            .to_string(),
        // r = 2 (n . VP) n - VP; (r (.) VP_e) takes the place of (n (.) h).
        Term::Reflection => "float ndoth = max(dot(n * (2.0 * ndotl) - vp, vpe), 0.0);".to_string(),
        Term::LocalViewer => "vec3 vpe = -normalize(V);".to_string(),
        Term::SecondaryColor => "secondary".to_string(),
        Term::Clamp => {
            "vec3 c = clamp(clamp(primary, 0.0, 1.0) + clamp(secondary, 0.0, 1.0), 0.0, 1.0);
    gl_FragColor = vec4(c, clamp(md.a, 0.0, 1.0));"
                .to_string()
        }
    };
    format!("{code} /* {term:?} */")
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
    let model = setup.model();
    if Term::LocalViewer.applies(None, model) {
        let _ = writeln!(f, "    {}", glsl(Term::LocalViewer, ""));
    } else {
        f.push_str("    vec3 vpe = vec3(0.0, 0.0, 1.0);\n");
    }
    let _ = writeln!(
        f,
        "    vec3 primary = {} + {};\n    vec3 secondary = vec3(0.0);",
        glsl(Term::Emission, ""),
        glsl(Term::SceneAmbient, "")
    );
    for l in &setup.lights {
        let i = l.id;
        let ls = format!("gl_LightSource[{i}]");
        let has = |t: Term| t.applies(Some(l.kind()), model);
        let term = |t: Term| glsl(t, &ls);
        let _ = writeln!(f, "    {{ // GL_LIGHT{i}");
        if has(Term::Attenuation) {
            let _ = writeln!(
                f,
                "        vec3 d = {ls}.position.xyz / {ls}.position.w - V;
        float dist = length(d);
        vec3 vp = d / dist;
        {}",
                term(Term::Attenuation)
            );
        } else {
            let _ = writeln!(
                f,
                "        vec3 vp = normalize({ls}.position.xyz);\n        float fac = 1.0;"
            );
        }
        if has(Term::Spot) {
            let _ = writeln!(f, "        {}", term(Term::Spot));
        }
        f.push_str("        float ndotl = dot(n, vp);\n");
        if has(Term::Specular) {
            let base = if has(Term::Reflection) {
                Term::Reflection
            } else {
                Term::HalfVector
            };
            let _ = writeln!(f, "        {}", term(base));
        }
        let _ = writeln!(
            f,
            "        float fi = ndotl > 0.0 ? 1.0 : 0.0;
        primary += fac * ({} + {});",
            term(Term::Ambient),
            term(Term::Diffuse)
        );
        if has(Term::Specular) {
            let target = if has(Term::SecondaryColor) {
                term(Term::SecondaryColor)
            } else {
                "primary".to_string()
            };
            let _ = writeln!(f, "        {target} += {};", term(Term::Specular));
        }
        f.push_str("    }\n");
    }
    let _ = writeln!(f, "    {}\n}}", glsl(Term::Clamp, ""));
    (vertex, f)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::BTreeSet;

    /// The `/* Term */` markers of `src`, by name.
    fn markers(src: &str) -> BTreeSet<String> {
        src.split("/* ")
            .skip(1)
            .filter_map(|s| s.split_once(" */").map(|(name, _)| name.to_string()))
            .collect()
    }

    fn names(terms: impl Iterator<Item = Term>) -> BTreeSet<String> {
        terms.map(|t| format!("{t:?}")).collect()
    }

    #[test]
    fn each_light_block_has_exactly_the_terms_of_the_table() {
        for bits in 0..16u32 {
            let lights = vec![
                PhongLight {
                    id: 0,
                    positional: bits & 1 != 0,
                    spot: bits & 2 != 0,
                },
                PhongLight {
                    id: 5,
                    positional: bits & 2 != 0,
                    spot: bits & 1 == 0,
                },
            ];
            let setup = PhongSetup {
                lights,
                local_viewer: bits & 4 != 0,
                two_side: bits & 8 != 0,
                separate_specular: bits & 8 == 0,
                normalize: bits & 1 != 0,
                color_material: None,
            };
            let model = setup.model();
            let (_, fragment) = sources(&setup);
            let mut blocks = fragment.split("    { // GL_LIGHT");
            let head = blocks.next().unwrap_or_default();
            let mut outside = markers(head);
            let mut seen = 0;
            for (block, light) in blocks.zip(&setup.lights) {
                let (body, tail) = block.split_once("\n    }\n").unwrap_or((block, ""));
                assert!(body.starts_with(&format!("{}\n", light.id)), "{body}");
                let want = names(Term::all_applying(Some(light.kind()), model));
                assert_eq!(markers(body), want, "light {light:?} in\n{fragment}");
                outside.extend(markers(tail));
                seen += 1;
            }
            assert_eq!(seen, setup.lights.len());
            assert_eq!(
                outside,
                names(Term::all_applying(None, model)),
                "{fragment}"
            );
        }
    }

    #[test]
    fn every_term_has_one_marked_spelling() {
        for term in Term::ALL {
            let code = glsl(term, "gl_LightSource[3]");
            assert_eq!(markers(&code), names([term].into_iter()), "{code}");
            assert!(!code.contains("{ls}"), "{code}");
        }
    }
}
