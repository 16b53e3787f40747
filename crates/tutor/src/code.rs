//! The command panel: the scene's GL calls as C text, each number of GL state a token the
//! page makes draggable.
//!
//! The text is the display function of the program the tutor draws, in the order a C
//! program makes the calls: the lights' `glLightfv(GL_POSITION)` before `gluLookAt`,
//! after it, or after the object's transform as [`State::frame`] says. Calls are written
//! as illume's recorder writes them (`glLightfv(GL_LIGHT0, GL_POSITION, (const
//! GLfloat[]){...})`), with the numbers rounded to their drag step; the exported C program
//! (`Tutor::export_c`) is the recorder's exact one.

use serde::Serialize;

use crate::params::{ColorKind, Param};
use crate::state::{FLOOR_SIZE, FLOOR_Y, LightFrame, Model, Shading, State};

/// A page of the panel: which calls are written out in full (the others are folded into
/// a comment).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Page {
    /// The material's `glMaterialfv` calls, the shade model, the object.
    Material,
    /// The lights' colours and positions, and `glLightModel`.
    Lights,
    /// The spotlight's direction, cutoff and exponent, and the attenuation.
    Spot,
    /// The floor, the stencil and the shadow matrix.
    Shadows,
}

impl Page {
    /// Every page, in the order of the tabs.
    pub const ALL: [Page; 4] = [Page::Material, Page::Lights, Page::Spot, Page::Shadows];

    /// The page's name (`material`, `lights`, `spot`, `shadows`).
    pub fn name(self) -> &'static str {
        match self {
            Page::Material => "material",
            Page::Lights => "lights",
            Page::Spot => "spot",
            Page::Shadows => "shadows",
        }
    }

    /// The page named `name`.
    pub fn from_name(name: &str) -> Option<Page> {
        Page::ALL.into_iter().find(|p| p.name() == name)
    }
}

/// One piece of the listing.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Token {
    /// Plain text (may contain newlines).
    Text {
        /// The text.
        t: String,
    },
    /// A draggable number.
    Number {
        /// [`Param::id`].
        p: String,
        /// The value as shown.
        v: String,
    },
}

/// Builds the token list.
struct Listing<'a> {
    s: &'a State,
    tokens: Vec<Token>,
}

impl Listing<'_> {
    fn text(&mut self, t: &str) {
        if let Some(Token::Text { t: last }) = self.tokens.last_mut() {
            last.push_str(t);
        } else {
            self.tokens.push(Token::Text { t: t.to_owned() });
        }
    }

    fn num(&mut self, p: Param) {
        let v = p.text(self.s);
        self.tokens.push(Token::Number { p: p.id(), v });
    }

    /// `a, b, c` of `params`, each followed by `suffix` (`f` for GLfloat literals).
    fn nums(&mut self, params: &[Param], suffix: &str) {
        for (i, &p) in params.iter().enumerate() {
            if i > 0 {
                self.text(", ");
            }
            self.num(p);
            self.text(suffix);
        }
    }

    fn line(&mut self, t: &str) {
        self.text("    ");
        self.text(t);
        self.text("\n");
    }

    fn light_position_calls(&mut self, page: Page) {
        let lights: Vec<u8> = (0..8u8)
            .filter(|&i| self.s.lights[usize::from(i)].enabled)
            .collect();
        if lights.is_empty() {
            self.line("/* no light enabled */");
        }
        for light in lights {
            self.text(&format!(
                "    glLightfv(GL_LIGHT{light}, GL_POSITION, (const GLfloat[]){{"
            ));
            let ps: Vec<Param> = (0..4).map(|c| Param::LightPosition { light, c }).collect();
            self.nums(&ps, "f");
            self.text("});\n");
            let l = &self.s.lights[usize::from(light)];
            if page == Page::Spot || l.spot_cutoff != 180.0 {
                self.text(&format!(
                    "    glLightfv(GL_LIGHT{light}, GL_SPOT_DIRECTION, (const GLfloat[]){{"
                ));
                let ds: Vec<Param> = (0..3).map(|c| Param::SpotDirection { light, c }).collect();
                self.nums(&ds, "f");
                self.text("});\n");
            }
        }
    }

    fn light_setup_calls(&mut self, page: Page) {
        for light in 0..8u8 {
            let l = &self.s.lights[usize::from(light)];
            if !l.enabled {
                continue;
            }
            if page == Page::Lights {
                for (kind, name) in [
                    (ColorKind::Ambient, "GL_AMBIENT"),
                    (ColorKind::Diffuse, "GL_DIFFUSE"),
                    (ColorKind::Specular, "GL_SPECULAR"),
                ] {
                    self.text(&format!(
                        "    glLightfv(GL_LIGHT{light}, {name}, (const GLfloat[]){{"
                    ));
                    let ps: Vec<Param> = (0..4)
                        .map(|c| Param::LightColor { light, kind, c })
                        .collect();
                    self.nums(&ps, "f");
                    self.text("});\n");
                }
            }
            if page == Page::Spot {
                self.text(&format!("    glLightf(GL_LIGHT{light}, GL_SPOT_CUTOFF, "));
                self.num(Param::SpotCutoff(light));
                self.text("f);\n");
                self.text(&format!("    glLightf(GL_LIGHT{light}, GL_SPOT_EXPONENT, "));
                self.num(Param::SpotExponent(light));
                self.text("f);\n");
                for (k, name) in [
                    "GL_CONSTANT_ATTENUATION",
                    "GL_LINEAR_ATTENUATION",
                    "GL_QUADRATIC_ATTENUATION",
                ]
                .iter()
                .enumerate()
                {
                    self.text(&format!("    glLightf(GL_LIGHT{light}, {name}, "));
                    self.num(Param::Attenuation { light, k: k as u8 });
                    self.text("f);\n");
                }
            }
            self.line(&format!("glEnable(GL_LIGHT{light});"));
        }
        if page != Page::Lights && page != Page::Spot {
            self.line(
                "/* the lights' colours: the Lights page; spot and attenuation: the Spot page */",
            );
        }
    }

    fn object_transform(&mut self) {
        self.text("    glTranslatef(");
        self.nums(
            &[
                Param::Translate(0),
                Param::Translate(1),
                Param::Translate(2),
            ],
            "f",
        );
        self.text(");\n    glRotatef(");
        self.num(Param::Rotate);
        self.text("f, 0.0f, 1.0f, 0.0f);\n");
    }

    fn draw_object(&mut self) {
        match self.s.model {
            Model::Teapot => {
                self.text("    glutSolidTeapot(1.0); /* freeglut's teapot, ");
                self.num(Param::Tessellation(0));
                self.text(" subdivisions per patch */\n");
            }
            Model::Sphere => {
                self.text("    glutSolidSphere(1.0, ");
                self.nums(&[Param::Tessellation(0), Param::Tessellation(1)], "");
                self.text(");\n");
            }
            Model::Torus => {
                self.text("    glutSolidTorus(0.3, 0.7, ");
                self.nums(&[Param::Tessellation(0), Param::Tessellation(1)], "");
                self.text(");\n");
            }
            Model::Cube => self.line("glutSolidCube(1.5);"),
        }
    }

    fn material_calls(&mut self, page: Page) {
        if page != Page::Material {
            self.line("/* the material: the Material page */");
            return;
        }
        for (kind, name) in [
            (ColorKind::Ambient, "GL_AMBIENT"),
            (ColorKind::Diffuse, "GL_DIFFUSE"),
            (ColorKind::Specular, "GL_SPECULAR"),
            (ColorKind::Emission, "GL_EMISSION"),
        ] {
            self.text(&format!(
                "    glMaterialfv(GL_FRONT_AND_BACK, {name}, (const GLfloat[]){{"
            ));
            let ps: Vec<Param> = (0..4).map(|c| Param::MaterialColor { kind, c }).collect();
            self.nums(&ps, "f");
            self.text("});\n");
        }
        self.text("    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, ");
        self.num(Param::Shininess);
        self.text("f);\n");
    }

    fn floor_and_shadow(&mut self, page: Page) {
        if !self.s.floor {
            return;
        }
        let shadow = self.s.shadow_drawn();
        if page != Page::Shadows {
            self.line(if shadow {
                "/* the floor and its shadow: the Shadows page */"
            } else {
                "/* the floor: the Shadows page */"
            });
            return;
        }
        if shadow {
            self.line("/* the floor tags its pixels in the stencil */");
            self.line("glEnable(GL_STENCIL_TEST);");
            self.line("glStencilFunc(GL_ALWAYS, 1, 0xFF);");
            self.line("glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);");
        }
        self.line("glPushMatrix();");
        self.line(&format!("glTranslatef(0.0f, {FLOOR_Y:.1}f, 0.0f);"));
        self.line("/* the floor's own material */");
        self.text(&format!("    drawFloor({FLOOR_SIZE:.1}f, "));
        self.num(Param::FloorDivisions);
        self.text("); /* y = 0, N x N quads, normal +y */\n");
        self.line("glPopMatrix();");
        if !shadow {
            let why = if self.s.shadow {
                "/* the shadow's light is off: no shadow */"
            } else {
                "/* planar shadow: off */"
            };
            self.line(why);
            return;
        }
        let l = self.s.shadow_light;
        self.line(&format!(
            "/* S = (P.L) I - L P^T: P = (0, 1, 0, {:.1}) the floor, L = GL_LIGHT{l}'s world position */",
            -FLOOR_Y
        ));
        self.line("glDisable(GL_LIGHTING);");
        self.line("glDisable(GL_DEPTH_TEST);");
        if self.s.shadow_color[3] < 1.0 {
            self.line("glEnable(GL_BLEND);");
            self.line("glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);");
        }
        self.line("glStencilFunc(GL_EQUAL, 1, 0xFF); /* only on the floor, once */");
        self.line("glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT);");
        self.text("    glColor4f(");
        let cs: Vec<Param> = (0..4).map(Param::ShadowColor).collect();
        self.nums(&cs, "f");
        self.text(");\n");
        self.line("glPushMatrix();");
        self.line("glMultMatrixd(S);");
        self.object_transform();
        self.draw_object();
        self.line("glPopMatrix();");
        self.line("glEnable(GL_DEPTH_TEST);");
        self.line("glEnable(GL_LIGHTING);");
        self.line("glDisable(GL_BLEND);");
        self.line("glDisable(GL_STENCIL_TEST);");
    }
}

/// The panel's listing of `state` on `page`.
pub fn listing(state: &State, page: Page) -> Vec<Token> {
    let mut l = Listing {
        s: state,
        tokens: Vec::new(),
    };
    let s = state;
    l.text("void display(void)\n{\n");
    let bg = s.background;
    l.line(&format!(
        "glClearColor({:.2}f, {:.2}f, {:.2}f, {:.2}f);",
        bg[0], bg[1], bg[2], bg[3]
    ));
    l.line("glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);");
    l.line("glMatrixMode(GL_PROJECTION);");
    l.line("glLoadIdentity();");
    l.text("    gluPerspective(");
    l.num(Param::Fovy);
    l.text(&format!(
        ", {}.0 / {}.0, {:.1}, {:.1});\n",
        s.width, s.height, s.near, s.far
    ));
    l.line("glMatrixMode(GL_MODELVIEW);");
    l.line("glLoadIdentity();");
    if s.frame == LightFrame::Eye {
        l.line("/* the lights before gluLookAt: fixed to the eye (a headlight) */");
        l.light_position_calls(page);
    }
    l.text("    gluLookAt(");
    l.nums(&[Param::Eye(0), Param::Eye(1), Param::Eye(2)], "");
    l.text(", ");
    l.nums(&[Param::Center(0), Param::Center(1), Param::Center(2)], "");
    l.text(", 0.0, 1.0, 0.0);\n");
    match s.frame {
        LightFrame::World => {
            l.line("/* the lights after gluLookAt: fixed in the world */");
            l.light_position_calls(page);
        }
        LightFrame::Object => {
            l.line("/* the lights after the object's transform: they turn with it */");
            l.line("glPushMatrix();");
            l.object_transform();
            l.light_position_calls(page);
            l.line("glPopMatrix();");
        }
        LightFrame::Eye => {}
    }
    l.light_setup_calls(page);
    if page == Page::Lights {
        l.text("    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (const GLfloat[]){");
        let ps: Vec<Param> = (0..4).map(Param::ModelAmbient).collect();
        l.nums(&ps, "f");
        l.text("});\n");
    }
    let b = |v: bool| if v { "GL_TRUE" } else { "GL_FALSE" };
    l.line(&format!(
        "glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, {});",
        b(s.local_viewer)
    ));
    l.line(&format!(
        "glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, {});",
        b(s.two_side)
    ));
    if s.reflection {
        l.line("glLightModeli(ILLUME_SPECULAR_MODEL, ILLUME_REFLECTION); /* the seed's (r.v)^s: illume's, not GL */");
    }
    l.line("glEnable(GL_LIGHTING);");
    l.line("glEnable(GL_NORMALIZE);");
    l.line(match s.shading {
        Shading::Flat => "glShadeModel(GL_FLAT);",
        Shading::Smooth => "glShadeModel(GL_SMOOTH);",
        Shading::Phong => "glShadeModel(ILLUME_PHONG); /* per pixel: illume's, not GL 1.x */",
    });
    if s.face_normals {
        l.line("/* face normals: each triangle drawn with its own geometric normal */");
    }
    l.floor_and_shadow(page);
    l.line("glPushMatrix();");
    l.object_transform();
    l.material_calls(page);
    l.draw_object();
    l.line("glPopMatrix();");
    l.text("}\n");
    l.tokens
}

#[cfg(test)]
mod tests {
    use super::*;

    fn text(tokens: &[Token]) -> String {
        tokens
            .iter()
            .map(|t| match t {
                Token::Text { t } => t.clone(),
                Token::Number { v, .. } => v.clone(),
            })
            .collect()
    }

    #[test]
    fn the_light_frame_reorders_the_calls() {
        let mut s = State::default();
        let order = |s: &State| {
            let t = text(&listing(s, Page::Lights));
            let look = t.find("gluLookAt(").expect("gluLookAt");
            let pos = t.find("GL_POSITION").expect("the position");
            let rot = t.find("glRotatef(").expect("the object's transform");
            (pos < look, pos < rot)
        };
        s.frame = LightFrame::Eye;
        assert_eq!(order(&s), (true, true));
        s.frame = LightFrame::World;
        assert_eq!(order(&s), (false, true));
        s.frame = LightFrame::Object;
        assert_eq!(order(&s), (false, false));
    }

    #[test]
    fn every_number_names_a_parameter_and_shows_its_value() {
        let s = State {
            floor: true,
            shadow: true,
            ..State::default()
        };
        for page in Page::ALL {
            for t in listing(&s, page) {
                if let Token::Number { p, v } = t {
                    let param = Param::parse(&p).unwrap_or_else(|| panic!("{p} parses"));
                    assert_eq!(param.id(), p);
                    assert_eq!(v, param.text(&s));
                }
            }
        }
        let t = text(&listing(&s, Page::Lights));
        assert!(
            t.contains(
                "glLightfv(GL_LIGHT0, GL_POSITION, (const GLfloat[]){2.00f, 3.00f, 2.00f, 1.0f});"
            ),
            "{t}"
        );
    }
}
