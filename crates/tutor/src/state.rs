//! The tutor's state: one object (and an optional floor with its planar shadow) under
//! GL's eight lights, and how it is written as a scene file (format 1).

use std::fmt::Write as _;

/// Which shape the object is (each one a GLUT solid, exactly as freeglut 3 builds it).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Model {
    /// `glutSolidTeapot(size)`; the tessellation is the patches' subdivisions.
    Teapot,
    /// `glutSolidSphere(radius, slices, stacks)`.
    Sphere,
    /// `glutSolidTorus(inner, outer, sides, rings)`.
    Torus,
    /// `glutSolidCube(size)`; no tessellation.
    Cube,
}

impl Model {
    /// Every model, in the order the page lists them.
    pub const ALL: [Model; 4] = [Model::Teapot, Model::Sphere, Model::Torus, Model::Cube];

    /// The name the page and the scene file use (`teapot`, `sphere`, `torus`, `cube`).
    pub fn name(self) -> &'static str {
        match self {
            Model::Teapot => "teapot",
            Model::Sphere => "sphere",
            Model::Torus => "torus",
            Model::Cube => "cube",
        }
    }

    /// The model named `name`.
    pub fn from_name(name: &str) -> Option<Model> {
        Model::ALL.into_iter().find(|m| m.name() == name)
    }

    /// The default tessellation `(a, b)`: teapot subdivisions, sphere slices and stacks,
    /// torus sides and rings.
    pub fn default_tessellation(self) -> [u32; 2] {
        match self {
            Model::Teapot => [8, 8],
            Model::Sphere => [32, 16],
            Model::Torus => [16, 32],
            Model::Cube => [1, 1],
        }
    }
}

/// `glShadeModel`: GL's two models and illume's per-pixel one.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shading {
    /// `GL_FLAT`: the last vertex's colour over each triangle.
    Flat,
    /// `GL_SMOOTH`: Gouraud, colours lit per vertex and interpolated.
    Smooth,
    /// `ILLUME_PHONG`: normals interpolated, the same equation per pixel.
    Phong,
}

impl Shading {
    /// The scene file's name: `flat`, `smooth`, `phong`.
    pub fn name(self) -> &'static str {
        match self {
            Shading::Flat => "flat",
            Shading::Smooth => "smooth",
            Shading::Phong => "phong",
        }
    }
}

/// Where the lights' `glLightfv(GL_POSITION / GL_SPOT_DIRECTION)` calls are made: the
/// seed's three cases, which is the modelview that transforms them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LightFrame {
    /// Before `gluLookAt` (identity modelview): the light moves with the camera.
    Eye,
    /// After `gluLookAt`: the light stays put in the world.
    World,
    /// After the object's `glTranslatef`/`glRotatef`: the light turns with the object.
    Object,
}

impl LightFrame {
    /// The name the page uses (`eye`, `world`, `object`).
    pub fn name(self) -> &'static str {
        match self {
            LightFrame::Eye => "eye",
            LightFrame::World => "world",
            LightFrame::Object => "object",
        }
    }
}

/// One GL light's state, as `glLightfv`/`glLightf` set it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightState {
    /// `glEnable(GL_LIGHTi)`.
    pub enabled: bool,
    /// `GL_AMBIENT`.
    pub ambient: [f32; 4],
    /// `GL_DIFFUSE`.
    pub diffuse: [f32; 4],
    /// `GL_SPECULAR`.
    pub specular: [f32; 4],
    /// `GL_POSITION`, in the frame of [`State::frame`]; w = 0 is a direction.
    pub position: [f32; 4],
    /// `GL_SPOT_DIRECTION`.
    pub spot_direction: [f32; 3],
    /// `GL_SPOT_CUTOFF`: 0..=90, or 180 (no cone).
    pub spot_cutoff: f32,
    /// `GL_SPOT_EXPONENT`: 0..=128.
    pub spot_exponent: f32,
    /// `GL_CONSTANT_ATTENUATION`, `GL_LINEAR_ATTENUATION`, `GL_QUADRATIC_ATTENUATION`.
    pub attenuation: [f32; 3],
}

impl LightState {
    /// GL's defaults for `GL_LIGHT0 + id`: LIGHT0's diffuse and specular are white, the
    /// others' black; every light starts disabled.
    pub fn gl_default(id: u8) -> LightState {
        let white = if id == 0 { 1.0 } else { 0.0 };
        LightState {
            enabled: false,
            ambient: [0.0, 0.0, 0.0, 1.0],
            diffuse: [white, white, white, 1.0],
            specular: [white, white, white, 1.0],
            position: [0.0, 0.0, 1.0, 0.0],
            spot_direction: [0.0, 0.0, -1.0],
            spot_cutoff: 180.0,
            spot_exponent: 0.0,
            attenuation: [1.0, 0.0, 0.0],
        }
    }
}

/// The material as `glMaterialfv(GL_FRONT_AND_BACK, ...)` sets it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MaterialState {
    /// `GL_AMBIENT`.
    pub ambient: [f32; 4],
    /// `GL_DIFFUSE`.
    pub diffuse: [f32; 4],
    /// `GL_SPECULAR`.
    pub specular: [f32; 4],
    /// `GL_EMISSION`.
    pub emission: [f32; 4],
    /// `GL_SHININESS`: 0..=128.
    pub shininess: f32,
}

impl Default for MaterialState {
    /// GL's default material.
    fn default() -> MaterialState {
        MaterialState {
            ambient: [0.2, 0.2, 0.2, 1.0],
            diffuse: [0.8, 0.8, 0.8, 1.0],
            specular: [0.0, 0.0, 0.0, 1.0],
            emission: [0.0, 0.0, 0.0, 1.0],
            shininess: 0.0,
        }
    }
}

/// The floor's material (not editable: the object is what the tutor is about).
pub const FLOOR_MATERIAL: MaterialState = MaterialState {
    ambient: [0.2, 0.25, 0.2, 1.0],
    diffuse: [0.45, 0.55, 0.45, 1.0],
    specular: [0.3, 0.3, 0.3, 1.0],
    emission: [0.0, 0.0, 0.0, 1.0],
    shininess: 30.0,
};

/// The floor's side: a square of this size in y = [`FLOOR_Y`], centred under the object.
pub const FLOOR_SIZE: f32 = 10.0;
/// The height of the floor (and of the shadow's plane `y = FLOOR_Y`).
pub const FLOOR_Y: f32 = -1.0;

/// Everything the tutor draws, as GL state.
#[derive(Clone, Debug, PartialEq)]
pub struct State {
    /// The frame's size in pixels (the canvas).
    pub width: u32,
    /// See [`State::width`].
    pub height: u32,
    /// `glClearColor`.
    pub background: [f32; 4],
    /// `gluLookAt`'s eye.
    pub eye: [f32; 3],
    /// `gluLookAt`'s centre (its up is (0, 1, 0)).
    pub center: [f32; 3],
    /// `gluPerspective`'s vertical field of view, degrees.
    pub fovy: f32,
    /// `gluPerspective`'s near plane.
    pub near: f32,
    /// `gluPerspective`'s far plane.
    pub far: f32,
    /// `GL_LIGHT_MODEL_AMBIENT`.
    pub model_ambient: [f32; 4],
    /// `GL_LIGHT_MODEL_LOCAL_VIEWER`.
    pub local_viewer: bool,
    /// `GL_LIGHT_MODEL_TWO_SIDE`.
    pub two_side: bool,
    /// The seed's specular term `(r.v)^s` instead of GL's `(n.h)^s` (illume's
    /// `ILLUME_SPECULAR_MODEL`; the scene file's `[light_model] specular = "reflection"`).
    pub reflection: bool,
    /// `GL_LIGHT0` .. `GL_LIGHT7`.
    pub lights: [LightState; 8],
    /// Where the lights are specified.
    pub frame: LightFrame,
    /// The object's shape.
    pub model: Model,
    /// Its tessellation (see [`Model::default_tessellation`]).
    pub tessellation: [u32; 2],
    /// The object's `glTranslatef`.
    pub translate: [f32; 3],
    /// The object's `glRotatef(angle, 0, 1, 0)`, degrees.
    pub rotate: f32,
    /// The object's material.
    pub material: MaterialState,
    /// The shade model of the object and the floor.
    pub shading: Shading,
    /// Each triangle's own normal (`normals = "face"`) instead of the mesh's.
    pub face_normals: bool,
    /// A floor under the object.
    pub floor: bool,
    /// The floor's quads per side.
    pub floor_divisions: u32,
    /// The planar shadow of the object on the floor (needs the floor).
    pub shadow: bool,
    /// The light that casts it.
    pub shadow_light: u8,
    /// The shadow's colour (alpha < 1 blends).
    pub shadow_color: [f32; 4],
}

impl Default for State {
    /// A 512 x 512 Gouraud teapot with GL's default material and a white positional
    /// LIGHT0 above to the right, seen from the front and a little above.
    fn default() -> State {
        let mut lights: [LightState; 8] = core::array::from_fn(|i| LightState::gl_default(i as u8));
        lights[0].enabled = true;
        lights[0].position = [2.0, 3.0, 2.0, 1.0];
        lights[0].spot_direction = [-2.0, -3.0, -2.0];
        State {
            width: 512,
            height: 512,
            background: [0.1, 0.1, 0.15, 1.0],
            eye: [0.0, 1.5, 5.0],
            center: [0.0, 0.0, 0.0],
            fovy: 45.0,
            near: 1.0,
            far: 30.0,
            model_ambient: [0.2, 0.2, 0.2, 1.0],
            local_viewer: false,
            two_side: false,
            reflection: false,
            lights,
            frame: LightFrame::World,
            model: Model::Teapot,
            tessellation: Model::Teapot.default_tessellation(),
            translate: [0.0, 0.0, 0.0],
            rotate: 0.0,
            material: MaterialState {
                specular: [1.0, 1.0, 1.0, 1.0],
                shininess: 40.0,
                ..MaterialState::default()
            },
            shading: Shading::Smooth,
            face_normals: false,
            floor: false,
            floor_divisions: 8,
            shadow: false,
            shadow_light: 0,
            shadow_color: [0.0, 0.0, 0.0, 0.5],
        }
    }
}

/// `v` as a TOML float that reads back to the same `f32` (Rust's shortest round-trip
/// form, always with a `.` or an exponent).
pub fn toml_float(v: f32) -> String {
    let s = format!("{v:?}");
    if s.contains(['.', 'e', 'E']) || !v.is_finite() {
        s
    } else {
        format!("{s}.0")
    }
}

fn toml_floats(v: &[f32]) -> String {
    let items: Vec<String> = v.iter().map(|&x| toml_float(x)).collect();
    format!("[{}]", items.join(", "))
}

fn material_toml(m: &MaterialState) -> String {
    format!(
        "{{ ambient = {}, diffuse = {}, specular = {}, emission = {}, shininess = {} }}",
        toml_floats(&m.ambient),
        toml_floats(&m.diffuse),
        toml_floats(&m.specular),
        toml_floats(&m.emission),
        toml_float(m.shininess)
    )
}

impl State {
    /// The object's `mesh = { shape = ... }` table.
    pub fn mesh_toml(&self) -> String {
        let [a, b] = self.tessellation;
        match self.model {
            Model::Teapot => format!("{{ shape = \"teapot\", size = 1.0, subdivisions = {a} }}"),
            Model::Sphere => {
                format!("{{ shape = \"sphere\", radius = 1.0, slices = {a}, stacks = {b} }}")
            }
            Model::Torus => format!(
                "{{ shape = \"torus\", inner = 0.3, outer = 0.7, sides = {a}, rings = {b} }}"
            ),
            Model::Cube => "{ shape = \"cube\", size = 1.5 }".to_owned(),
        }
    }

    /// The object's shape, as its `mesh` table says.
    pub fn shape(&self) -> illume_scene::Shape {
        use illume_scene::Shape;
        let [a, b] = self.tessellation;
        match self.model {
            Model::Teapot => Shape::Teapot {
                size: 1.0,
                subdivisions: a,
            },
            Model::Sphere => Shape::Sphere {
                radius: 1.0,
                slices: a,
                stacks: b,
            },
            Model::Torus => Shape::Torus {
                inner: 0.3,
                outer: 0.7,
                sides: a,
                rings: b,
            },
            Model::Cube => Shape::Cube { size: 1.5 },
        }
    }

    /// Keeps [`State::tessellation`] within what the model's GLUT call draws: teapot
    /// subdivisions 1..=128, sphere slices >= 3 and stacks >= 2, torus sides and rings >= 3.
    pub fn clamp_tessellation(&mut self) {
        let [a, b] = &mut self.tessellation;
        let (min_a, min_b) = match self.model {
            Model::Teapot | Model::Cube => (1, 1),
            Model::Sphere => (3, 2),
            Model::Torus => (3, 3),
        };
        *a = (*a).clamp(min_a, 128);
        *b = (*b).clamp(min_b, 128);
    }

    /// Whether the planar shadow is drawn: it needs the floor, and its light enabled and
    /// on the floor's upper side (a light below the floor casts none).
    pub fn shadow_drawn(&self) -> bool {
        let l = &self.lights[usize::from(self.shadow_light)];
        self.shadow && self.floor && l.enabled
    }

    /// The state as a scene file (format 1): what `cargo xtask render` draws byte for
    /// byte as the tutor does, since the tutor draws the scene it parses from this text.
    pub fn to_toml(&self) -> String {
        let mut t = String::new();
        let f = toml_float;
        let fs = toml_floats;
        let _ = writeln!(
            t,
            "# Written by illume's lighting tutor (cargo xtask tutor)."
        );
        let _ = writeln!(t, "[output]");
        let _ = writeln!(t, "width = {}", self.width);
        let _ = writeln!(t, "height = {}", self.height);
        let _ = writeln!(t, "background = {}", fs(&self.background));
        let _ = writeln!(t, "\n[camera]");
        let _ = writeln!(t, "eye = {}", fs(&self.eye));
        let _ = writeln!(t, "center = {}", fs(&self.center));
        let _ = writeln!(t, "up = [0.0, 1.0, 0.0]");
        let _ = writeln!(
            t,
            "perspective = {{ fovy = {}, near = {}, far = {} }}",
            f(self.fovy),
            f(self.near),
            f(self.far)
        );
        let _ = writeln!(t, "\n[light_model]");
        let _ = writeln!(t, "ambient = {}", fs(&self.model_ambient));
        let _ = writeln!(t, "local_viewer = {}", self.local_viewer);
        let _ = writeln!(t, "two_side = {}", self.two_side);
        if self.reflection {
            let _ = writeln!(t, "specular = \"reflection\"");
        }
        let frame = match self.frame {
            LightFrame::Eye => "eye",
            LightFrame::World => "world",
            LightFrame::Object => "object",
        };
        for (id, l) in self.lights.iter().enumerate() {
            let _ = writeln!(t, "\n[[light]]");
            let _ = writeln!(t, "id = {id}");
            let _ = writeln!(t, "enabled = {}", l.enabled);
            let _ = writeln!(t, "frame = \"{frame}\"");
            let _ = writeln!(t, "ambient = {}", fs(&l.ambient));
            let _ = writeln!(t, "diffuse = {}", fs(&l.diffuse));
            let _ = writeln!(t, "specular = {}", fs(&l.specular));
            let _ = writeln!(t, "position = {}", fs(&l.position));
            let _ = writeln!(t, "spot_direction = {}", fs(&l.spot_direction));
            let _ = writeln!(t, "spot_cutoff = {}", f(l.spot_cutoff));
            let _ = writeln!(t, "spot_exponent = {}", f(l.spot_exponent));
            let _ = writeln!(t, "constant_attenuation = {}", f(l.attenuation[0]));
            let _ = writeln!(t, "linear_attenuation = {}", f(l.attenuation[1]));
            let _ = writeln!(t, "quadratic_attenuation = {}", f(l.attenuation[2]));
        }
        let normals = if self.face_normals { "face" } else { "mesh" };
        if self.floor {
            let _ = writeln!(t, "\n[[object]]");
            let _ = writeln!(t, "name = \"floor\"");
            let _ = writeln!(
                t,
                "mesh = {{ shape = \"plane\", size = {}, divisions = {} }}",
                f(FLOOR_SIZE),
                self.floor_divisions
            );
            let _ = writeln!(
                t,
                "transform = [{{ translate = [0.0, {}, 0.0] }}]",
                f(FLOOR_Y)
            );
            let _ = writeln!(t, "shading = \"{}\"", self.shading.name());
            let _ = writeln!(t, "normals = \"{normals}\"");
            let _ = writeln!(t, "material = {}", material_toml(&FLOOR_MATERIAL));
        }
        let _ = writeln!(t, "\n[[object]]");
        let _ = writeln!(t, "name = \"object\"");
        let _ = writeln!(t, "mesh = {}", self.mesh_toml());
        let _ = writeln!(
            t,
            "transform = [{{ translate = {} }}, {{ rotate = {{ angle = {}, axis = [0.0, 1.0, 0.0] }} }}]",
            fs(&self.translate),
            f(self.rotate)
        );
        let _ = writeln!(t, "shading = \"{}\"", self.shading.name());
        let _ = writeln!(t, "normals = \"{normals}\"");
        let _ = writeln!(t, "material = {}", material_toml(&self.material));
        if self.shadow_drawn() {
            let _ = writeln!(t, "\n[[shadow]]");
            let _ = writeln!(t, "receiver = \"floor\"");
            let _ = writeln!(t, "light = {}", self.shadow_light);
            let _ = writeln!(t, "plane = [0.0, 1.0, 0.0, {}]", f(-FLOOR_Y));
            let _ = writeln!(t, "color = {}", fs(&self.shadow_color));
            let _ = writeln!(t, "casters = [\"object\"]");
        }
        t
    }
}
