//! The numbers of the command panel: each one a piece of GL state with GL's range, the
//! tutor's drag step and a one-line help.

use crate::state::State;

/// Which colour of a light or of the material.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ColorKind {
    /// `GL_AMBIENT`.
    Ambient,
    /// `GL_DIFFUSE`.
    Diffuse,
    /// `GL_SPECULAR`.
    Specular,
    /// `GL_EMISSION` (materials only).
    Emission,
}

impl ColorKind {
    fn name(self) -> &'static str {
        match self {
            ColorKind::Ambient => "ambient",
            ColorKind::Diffuse => "diffuse",
            ColorKind::Specular => "specular",
            ColorKind::Emission => "emission",
        }
    }
    fn from_name(s: &str) -> Option<ColorKind> {
        [
            ColorKind::Ambient,
            ColorKind::Diffuse,
            ColorKind::Specular,
            ColorKind::Emission,
        ]
        .into_iter()
        .find(|k| k.name() == s)
    }
}

/// One draggable number.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Param {
    /// Component `c` of a light's colour (`glLightfv(GL_LIGHTi, GL_AMBIENT/DIFFUSE/SPECULAR)`).
    LightColor {
        /// 0..=7.
        light: u8,
        /// Which colour (never `Emission`).
        kind: ColorKind,
        /// 0..=3: r, g, b, a.
        c: u8,
    },
    /// Component `c` of `GL_POSITION`.
    LightPosition {
        /// 0..=7.
        light: u8,
        /// 0..=3: x, y, z, w.
        c: u8,
    },
    /// Component `c` of `GL_SPOT_DIRECTION`.
    SpotDirection {
        /// 0..=7.
        light: u8,
        /// 0..=2.
        c: u8,
    },
    /// `GL_SPOT_CUTOFF`.
    SpotCutoff(u8),
    /// `GL_SPOT_EXPONENT`.
    SpotExponent(u8),
    /// `GL_CONSTANT/LINEAR/QUADRATIC_ATTENUATION` (`k` 0, 1, 2).
    Attenuation {
        /// 0..=7.
        light: u8,
        /// 0 constant, 1 linear, 2 quadratic.
        k: u8,
    },
    /// Component `c` of `GL_LIGHT_MODEL_AMBIENT`.
    ModelAmbient(u8),
    /// Component `c` of a material colour.
    MaterialColor {
        /// Which colour.
        kind: ColorKind,
        /// 0..=3.
        c: u8,
    },
    /// `GL_SHININESS`.
    Shininess,
    /// Component `c` of `gluLookAt`'s eye.
    Eye(u8),
    /// Component `c` of `gluLookAt`'s centre.
    Center(u8),
    /// `gluPerspective`'s fovy.
    Fovy,
    /// Component `c` of the object's `glTranslatef`.
    Translate(u8),
    /// The object's `glRotatef` angle about y.
    Rotate,
    /// The object's tessellation: 0 subdivisions / slices / sides, 1 stacks / rings.
    Tessellation(u8),
    /// The floor's quads per side.
    FloorDivisions,
    /// Component `c` of the shadow's colour.
    ShadowColor(u8),
}

/// What the page needs to drag a number: its range, step and help.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Info {
    /// The smallest value.
    pub min: f64,
    /// The largest value.
    pub max: f64,
    /// One drag step (a few pixels of mouse travel).
    pub step: f64,
    /// Decimals shown.
    pub decimals: u8,
    /// One line: what the number is, its GL range and default.
    pub help: String,
}

const RGBA: [&str; 4] = ["red", "green", "blue", "alpha"];
const XYZW: [&str; 4] = ["x", "y", "z", "w"];

impl Param {
    /// The page's name of the number, such as `l0.diffuse.1` or `mat.shininess`.
    pub fn id(self) -> String {
        match self {
            Param::LightColor { light, kind, c } => format!("l{light}.{}.{c}", kind.name()),
            Param::LightPosition { light, c } => format!("l{light}.position.{c}"),
            Param::SpotDirection { light, c } => format!("l{light}.spot_direction.{c}"),
            Param::SpotCutoff(l) => format!("l{l}.spot_cutoff"),
            Param::SpotExponent(l) => format!("l{l}.spot_exponent"),
            Param::Attenuation { light, k } => format!("l{light}.attenuation.{k}"),
            Param::ModelAmbient(c) => format!("model.ambient.{c}"),
            Param::MaterialColor { kind, c } => format!("mat.{}.{c}", kind.name()),
            Param::Shininess => "mat.shininess".to_owned(),
            Param::Eye(c) => format!("eye.{c}"),
            Param::Center(c) => format!("center.{c}"),
            Param::Fovy => "fovy".to_owned(),
            Param::Translate(c) => format!("translate.{c}"),
            Param::Rotate => "rotate".to_owned(),
            Param::Tessellation(i) => format!("tess.{i}"),
            Param::FloorDivisions => "floor.divisions".to_owned(),
            Param::ShadowColor(c) => format!("shadow.color.{c}"),
        }
    }

    /// The number named `id` (see [`Param::id`]), if there is one.
    pub fn parse(id: &str) -> Option<Param> {
        let parts: Vec<&str> = id.split('.').collect();
        let index = |s: &str, n: u8| s.parse::<u8>().ok().filter(|&i| i < n);
        let p = match parts.as_slice() {
            [l, rest @ ..] if l.starts_with('l') && l.len() == 2 => {
                let light = index(&l[1..], 8)?;
                match rest {
                    ["position", c] => Param::LightPosition {
                        light,
                        c: index(c, 4)?,
                    },
                    ["spot_direction", c] => Param::SpotDirection {
                        light,
                        c: index(c, 3)?,
                    },
                    ["spot_cutoff"] => Param::SpotCutoff(light),
                    ["spot_exponent"] => Param::SpotExponent(light),
                    ["attenuation", k] => Param::Attenuation {
                        light,
                        k: index(k, 3)?,
                    },
                    [kind, c] => {
                        let kind = ColorKind::from_name(kind)?;
                        if kind == ColorKind::Emission {
                            return None;
                        }
                        Param::LightColor {
                            light,
                            kind,
                            c: index(c, 4)?,
                        }
                    }
                    _ => return None,
                }
            }
            ["model", "ambient", c] => Param::ModelAmbient(index(c, 4)?),
            ["mat", "shininess"] => Param::Shininess,
            ["mat", kind, c] => Param::MaterialColor {
                kind: ColorKind::from_name(kind)?,
                c: index(c, 4)?,
            },
            ["eye", c] => Param::Eye(index(c, 3)?),
            ["center", c] => Param::Center(index(c, 3)?),
            ["fovy"] => Param::Fovy,
            ["translate", c] => Param::Translate(index(c, 3)?),
            ["rotate"] => Param::Rotate,
            ["tess", i] => Param::Tessellation(index(i, 2)?),
            ["floor", "divisions"] => Param::FloorDivisions,
            ["shadow", "color", c] => Param::ShadowColor(index(c, 4)?),
            _ => return None,
        };
        Some(p)
    }

    /// The number's range, step, decimals and help.
    pub fn info(self) -> Info {
        let info = |min: f64, max: f64, step: f64, decimals: u8, help: String| Info {
            min,
            max,
            step,
            decimals,
            help,
        };
        match self {
            Param::LightColor { light, kind, c } => {
                let default = match (kind, light) {
                    (ColorKind::Ambient, _) => "(0, 0, 0, 1)",
                    (_, 0) => "(1, 1, 1, 1) for GL_LIGHT0",
                    _ => "(0, 0, 0, 1) for GL_LIGHT1..7",
                };
                let what = match kind {
                    ColorKind::Ambient => "added wherever the light reaches, times the material's ambient",
                    ColorKind::Diffuse => "times the material's diffuse and n.l",
                    _ => "times the material's specular and (n.h)^shininess",
                };
                info(
                    0.0,
                    1.0,
                    0.01,
                    2,
                    format!(
                        "GL_LIGHT{light} GL_{}, {}: {what}; default {default}",
                        kind.name().to_uppercase(),
                        RGBA[usize::from(c)]
                    ),
                )
            }
            Param::LightPosition { light, c: 3 } => info(
                0.0,
                1.0,
                1.0,
                0,
                format!(
                    "GL_LIGHT{light} GL_POSITION w: 1 a point light at (x, y, z), 0 a directional light from the direction (x, y, z); default 0"
                ),
            ),
            Param::LightPosition { light, c } => info(
                -10.0,
                10.0,
                0.05,
                2,
                format!(
                    "GL_LIGHT{light} GL_POSITION {}: transformed by the modelview current at the call; default (0, 0, 1, 0)",
                    XYZW[usize::from(c)]
                ),
            ),
            Param::SpotDirection { light, c } => info(
                -10.0,
                10.0,
                0.05,
                2,
                format!(
                    "GL_LIGHT{light} GL_SPOT_DIRECTION {}: the cone's axis (by the modelview's 3x3), only with a cutoff below 180; default (0, 0, -1)",
                    XYZW[usize::from(c)]
                ),
            ),
            Param::SpotCutoff(l) => info(
                0.0,
                180.0,
                1.0,
                0,
                format!(
                    "GL_LIGHT{l} GL_SPOT_CUTOFF: the cone's half angle, 0..90 degrees, or 180 for no cone (a point light); default 180"
                ),
            ),
            Param::SpotExponent(l) => info(
                0.0,
                128.0,
                1.0,
                0,
                format!(
                    "GL_LIGHT{l} GL_SPOT_EXPONENT: the spot factor (-l.d)^exponent, 0..128: higher is a softer edge, a brighter centre; default 0"
                ),
            ),
            Param::Attenuation { light, k } => {
                let (name, default) = [
                    ("GL_CONSTANT_ATTENUATION kc", "1"),
                    ("GL_LINEAR_ATTENUATION kl", "0"),
                    ("GL_QUADRATIC_ATTENUATION kq", "0"),
                ][usize::from(k)];
                info(
                    0.0,
                    10.0,
                    if k == 2 { 0.005 } else { 0.01 },
                    if k == 2 { 3 } else { 2 },
                    format!(
                        "GL_LIGHT{light} {name}: a point light is scaled by 1 / (kc + kl d + kq d^2), d its distance; >= 0, default {default}"
                    ),
                )
            }
            Param::ModelAmbient(c) => info(
                0.0,
                1.0,
                0.01,
                2,
                format!(
                    "GL_LIGHT_MODEL_AMBIENT {}: the scene's ambient light, times the material's ambient, everywhere; default (0.2, 0.2, 0.2, 1)",
                    RGBA[usize::from(c)]
                ),
            ),
            Param::MaterialColor { kind, c } => {
                let (what, default) = match kind {
                    ColorKind::Ambient => ("reflects the ambient light", "(0.2, 0.2, 0.2, 1)"),
                    ColorKind::Diffuse => (
                        "reflects each light by n.l; its alpha is the fragment's",
                        "(0.8, 0.8, 0.8, 1)",
                    ),
                    ColorKind::Specular => (
                        "the highlight's colour, times (n.h)^shininess",
                        "(0, 0, 0, 1)",
                    ),
                    ColorKind::Emission => ("added unlit", "(0, 0, 0, 1)"),
                };
                info(
                    0.0,
                    1.0,
                    0.01,
                    2,
                    format!(
                        "material GL_{}, {}: {what}; default {default}",
                        kind.name().to_uppercase(),
                        RGBA[usize::from(c)]
                    ),
                )
            }
            Param::Shininess => info(
                0.0,
                128.0,
                1.0,
                0,
                "material GL_SHININESS s in (n.h)^s, 0..128: higher is a smaller, sharper highlight; default 0".to_owned(),
            ),
            Param::Eye(c) => info(
                -20.0,
                20.0,
                0.05,
                2,
                format!(
                    "gluLookAt eye {}: where the camera is (drag the picture to orbit, wheel to zoom)",
                    XYZW[usize::from(c)]
                ),
            ),
            Param::Center(c) => info(
                -10.0,
                10.0,
                0.05,
                2,
                format!("gluLookAt center {}: the point looked at", XYZW[usize::from(c)]),
            ),
            Param::Fovy => info(
                5.0,
                120.0,
                1.0,
                0,
                "gluPerspective fovy: the vertical field of view in degrees, 0 < fovy < 180".to_owned(),
            ),
            Param::Translate(c) => info(
                -3.0,
                3.0,
                0.05,
                2,
                format!("glTranslatef {}: moves the object", XYZW[usize::from(c)]),
            ),
            Param::Rotate => info(
                -360.0,
                360.0,
                2.0,
                0,
                "glRotatef angle about y, degrees: turns the object (a light in its frame turns with it)".to_owned(),
            ),
            Param::Tessellation(i) => {
                let what = [
                    "subdivisions per patch (teapot) / slices (sphere) / sides (torus)",
                    "stacks (sphere) / rings (torus)",
                ][usize::from(i)];
                info(
                    1.0,
                    128.0,
                    1.0,
                    0,
                    format!(
                        "tessellation, {what}: coarse meshes show Gouraud's faults (at least 3 slices, 2 stacks, 3 sides and rings)"
                    ),
                )
            }
            Param::FloorDivisions => info(
                1.0,
                128.0,
                1.0,
                0,
                "the floor's quads per side: one big quad under a spotlight shows why Gouraud needs vertices where the light falls".to_owned(),
            ),
            Param::ShadowColor(c) => info(
                0.0,
                1.0,
                0.01,
                2,
                format!(
                    "the shadow's glColor4f {}: drawn unlit through S = (P.L) I - L P^T; alpha < 1 blends",
                    RGBA[usize::from(c)]
                ),
            ),
        }
    }

    /// The number's value in `state`.
    pub fn get(self, s: &State) -> f64 {
        let u = usize::from;
        f64::from(match self {
            Param::LightColor { light, kind, c } => {
                let l = &s.lights[u(light)];
                match kind {
                    ColorKind::Ambient => l.ambient[u(c)],
                    ColorKind::Diffuse => l.diffuse[u(c)],
                    _ => l.specular[u(c)],
                }
            }
            Param::LightPosition { light, c } => s.lights[u(light)].position[u(c)],
            Param::SpotDirection { light, c } => s.lights[u(light)].spot_direction[u(c)],
            Param::SpotCutoff(l) => s.lights[u(l)].spot_cutoff,
            Param::SpotExponent(l) => s.lights[u(l)].spot_exponent,
            Param::Attenuation { light, k } => s.lights[u(light)].attenuation[u(k)],
            Param::ModelAmbient(c) => s.model_ambient[u(c)],
            Param::MaterialColor { kind, c } => material_color(&s.material, kind)[u(c)],
            Param::Shininess => s.material.shininess,
            Param::Eye(c) => s.eye[u(c)],
            Param::Center(c) => s.center[u(c)],
            Param::Fovy => s.fovy,
            Param::Translate(c) => s.translate[u(c)],
            Param::Rotate => s.rotate,
            Param::Tessellation(i) => return f64::from(s.tessellation[u(i)]),
            Param::FloorDivisions => return f64::from(s.floor_divisions),
            Param::ShadowColor(c) => s.shadow_color[u(c)],
        })
    }

    /// The value `steps` drag steps from `start`, within the range: what a drag that
    /// began at `start` gives. `GL_SPOT_CUTOFF` steps through 0..=90 and then 180.
    pub fn stepped(self, start: f64, steps: f64) -> f64 {
        let info = self.info();
        if let Param::SpotCutoff(_) = self {
            // The positions 0..=90 and one more for 180.
            let index = if start > 90.0 { 91.0 } else { start.round() };
            let i = (index + steps.round()).clamp(0.0, 91.0);
            return if i > 90.0 { 180.0 } else { i };
        }
        let v = start + steps.round() * info.step;
        self.snap(v)
    }

    /// `v` clamped to the range and rounded to the number's step.
    pub fn snap(self, v: f64) -> f64 {
        let info = self.info();
        if !v.is_finite() {
            return info.min;
        }
        if let Param::SpotCutoff(_) = self {
            return if v > 90.0 {
                180.0
            } else {
                v.round().clamp(0.0, 90.0)
            };
        }
        let snapped = (v / info.step).round() * info.step;
        let scale = 10f64.powi(i32::from(info.decimals));
        ((snapped * scale).round() / scale).clamp(info.min, info.max)
    }

    /// Sets the number in `state` to [`Param::snap`] of `v`.
    pub fn set(self, s: &mut State, v: f64) {
        let v = self.snap(v);
        let x = v as f32;
        let u = usize::from;
        match self {
            Param::LightColor { light, kind, c } => {
                let l = &mut s.lights[u(light)];
                match kind {
                    ColorKind::Ambient => l.ambient[u(c)] = x,
                    ColorKind::Diffuse => l.diffuse[u(c)] = x,
                    _ => l.specular[u(c)] = x,
                }
            }
            Param::LightPosition { light, c } => s.lights[u(light)].position[u(c)] = x,
            Param::SpotDirection { light, c } => {
                let d = &mut s.lights[u(light)].spot_direction;
                let old = d[u(c)];
                d[u(c)] = x;
                if d.iter().all(|&v| v == 0.0) {
                    d[u(c)] = old; // GL's rule here: not all zero
                }
            }
            Param::SpotCutoff(l) => s.lights[u(l)].spot_cutoff = x,
            Param::SpotExponent(l) => s.lights[u(l)].spot_exponent = x,
            Param::Attenuation { light, k } => {
                let a = &mut s.lights[u(light)].attenuation;
                let old = a[u(k)];
                a[u(k)] = x;
                if a.iter().all(|&v| v == 0.0) {
                    a[u(k)] = old; // 1 / 0: the scene format refuses all three zero
                }
            }
            Param::ModelAmbient(c) => s.model_ambient[u(c)] = x,
            Param::MaterialColor { kind, c } => {
                let m = &mut s.material;
                let color = match kind {
                    ColorKind::Ambient => &mut m.ambient,
                    ColorKind::Diffuse => &mut m.diffuse,
                    ColorKind::Specular => &mut m.specular,
                    ColorKind::Emission => &mut m.emission,
                };
                color[u(c)] = x;
            }
            Param::Shininess => s.material.shininess = x,
            Param::Eye(c) => {
                let old = s.eye[u(c)];
                s.eye[u(c)] = x;
                if !crate::camera::valid(s.eye, s.center) {
                    s.eye[u(c)] = old;
                }
            }
            Param::Center(c) => {
                let old = s.center[u(c)];
                s.center[u(c)] = x;
                if !crate::camera::valid(s.eye, s.center) {
                    s.center[u(c)] = old;
                }
            }
            Param::Fovy => s.fovy = x,
            Param::Translate(c) => s.translate[u(c)] = x,
            Param::Rotate => s.rotate = x,
            Param::Tessellation(i) => {
                s.tessellation[u(i)] = v as u32;
                s.clamp_tessellation();
            }
            Param::FloorDivisions => s.floor_divisions = v as u32,
            Param::ShadowColor(c) => s.shadow_color[u(c)] = x,
        }
    }

    /// The value as the panel shows it: the step's decimals (at least one for a `GLfloat`,
    /// so that `1.0f` is a C literal; none for the integers).
    pub fn text(self, s: &State) -> String {
        let decimals = match self {
            Param::Tessellation(_) | Param::FloorDivisions => 0,
            _ => usize::from(self.info().decimals.max(1)),
        };
        format!("{:.*}", decimals, self.get(s))
    }
}

/// The material colour `kind` of `m`.
pub(crate) fn material_color(m: &crate::state::MaterialState, kind: ColorKind) -> [f32; 4] {
    match kind {
        ColorKind::Ambient => m.ambient,
        ColorKind::Diffuse => m.diffuse,
        ColorKind::Specular => m.specular,
        ColorKind::Emission => m.emission,
    }
}
