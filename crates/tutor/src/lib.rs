//! The browser lighting tutor, in the manner of Nate Robins' OpenGL tutors: the scene's
//! GL calls as C text with every number draggable, and the picture redrawn at once by
//! illume.
//!
//! Principles:
//!
//! 1. **The page draws the scene file it exports.** The tutor's [`State`] is written as
//!    a scene file ([`State::to_toml`]), parsed by illume-scene and drawn by
//!    an [`illume_render::Renderer`] kept from frame to frame, exactly as `cargo xtask render` draws that file: the
//!    page's pixels for a state are `cargo xtask render`'s of the exported file, byte for
//!    byte (the same text, the same parser, the same arithmetic; the lane code gives the
//!    same bytes on WebAssembly's SIMD128 as on x86, which the tutor's end-to-end test
//!    checks).
//! 2. **Pure Rust, tested natively.** Everything here runs the same natively and in the
//!    browser; illume-tutor-wasm only passes [`Tutor::command`]'s JSON and the frame's
//!    bytes across the WebAssembly boundary.
//! 3. **GL's names and ranges.** Each draggable number is one piece of GL state
//!    ([`Param`]) with GL's valid range, a step and a one-line help.
//!
//! ```
//! let mut tutor = illume_tutor::Tutor::new();
//! let before = tutor.render().to_vec();
//! let reply = tutor.command(r#"{"cmd":"set","param":"mat.shininess","value":5}"#);
//! assert!(reply.contains("\"ok\":true"), "{reply}");
//! assert_ne!(tutor.render(), &before[..], "a broader highlight");
//! ```

mod camera;
mod code;
mod import;
mod params;
mod presets;
mod state;
mod world;

pub use code::{Page, Token, listing};
pub use import::import;
pub use params::{ColorKind, Info, Param};
pub use presets::{material as preset, names as preset_names};
pub use state::*;
pub use world::{Probe, WorldView, probe, world_view};

use serde::{Deserialize, Serialize};

/// The tutor: its state, the page of the panel, and the frame last drawn.
pub struct Tutor {
    state: State,
    page: Page,
    scene: Option<illume_scene::Scene>,
    renderer: illume_render::Renderer,
    bytes: Vec<u8>,
}

/// A command from the page (JSON, tagged by `cmd`).
#[derive(Debug, Deserialize)]
#[serde(tag = "cmd", rename_all = "snake_case")]
enum Command {
    /// Only the reply: the listing and the toggles.
    View,
    /// Sets a number to `value` (snapped to its step and range).
    Set { param: String, value: f64 },
    /// Sets a number `steps` drag steps from `start`.
    Drag {
        param: String,
        start: f64,
        steps: f64,
    },
    /// A toggle or choice: `shading`, `normals`, `viewer`, `two_side`, `specular`, `frame`, `floor`,
    /// `shadow`, `model`, `preset`, `page`, `light` (`"N on"` / `"N off"`).
    Option { name: String, value: String },
    /// Orbits the eye by degrees.
    Orbit { azimuth: f64, elevation: f64 },
    /// Scales the eye's distance.
    Zoom { factor: f64 },
    /// The surface point under the pixel `(x, y)` (row 0 at the top) and its vectors.
    Probe { x: f64, y: f64 },
    /// Replaces the state with a scene file's.
    Import { text: String },
    /// GL's defaults again.
    Reset,
    /// Draws any scene file's text (not the tutor's state) into the frame, as
    /// `illume_render::render` does, or with `gl` as its GL calls
    /// (`illume_render::draw_scene`) on an `illume_gl::Context`; for checking the
    /// WebAssembly build against native frames. The state is unchanged.
    RenderScene {
        text: String,
        #[serde(default)]
        gl: bool,
    },
}

/// What the page shows besides the picture.
#[derive(Serialize)]
struct View<'a> {
    ok: bool,
    width: u32,
    height: u32,
    page: &'static str,
    code: Vec<Token>,
    params: std::collections::BTreeMap<String, Info>,
    options: Options,
    notes: &'a [String],
    world: WorldView,
}

#[derive(Serialize)]
struct Options {
    shading: &'static str,
    normals: &'static str,
    viewer: &'static str,
    two_side: bool,
    specular: &'static str,
    frame: &'static str,
    floor: bool,
    shadow: bool,
    model: &'static str,
    lights: [bool; 8],
    presets: Vec<&'static str>,
}

impl Default for Tutor {
    fn default() -> Tutor {
        Tutor::new()
    }
}

impl Tutor {
    /// The tutor at [`State::default`], on the material page.
    pub fn new() -> Tutor {
        Tutor::with_state(State::default())
    }

    /// The tutor showing `state`.
    pub fn with_state(state: State) -> Tutor {
        Tutor {
            renderer: illume_render::Renderer::new(illume_render::RenderOptions::default()),
            state,
            page: Page::Material,
            scene: None,
            bytes: Vec::new(),
        }
    }

    /// The state.
    pub fn state(&self) -> &State {
        &self.state
    }

    /// Replaces the state.
    pub fn set_state(&mut self, state: State) {
        self.state = state;
        self.scene = None;
    }

    /// The scene the tutor draws: [`State::to_toml`] parsed by illume-scene.
    ///
    /// # Panics
    /// Never for a state the tutor's commands produce (every number is kept within the
    /// scene format's ranges); a state built by hand that the format refuses panics with
    /// the parser's message.
    pub fn scene(&mut self) -> &illume_scene::Scene {
        let state = &self.state;
        self.scene.get_or_insert_with(|| {
            let text = state.to_toml();
            illume_scene::parse(&text, std::path::Path::new("tutor.toml"))
                .unwrap_or_else(|e| panic!("the tutor's own scene is invalid: {e}\n{text}"))
        })
    }

    /// Draws the state and returns the frame: `width * height` RGBA8 pixels, row 0 at
    /// the top, as `illume_render::render` draws the exported scene file.
    pub fn render(&mut self) -> &[u8] {
        self.scene();
        if let Some(scene) = &self.scene {
            let image = self.renderer.render(scene);
            self.bytes.clear();
            self.bytes.extend(image.pixels.iter().flatten());
        }
        &self.bytes
    }

    /// The frame last drawn by [`Tutor::render`] or the `render_scene` command (empty
    /// before the first).
    pub fn frame(&self) -> &[u8] {
        &self.bytes
    }

    /// The state as a scene file ([`State::to_toml`]).
    pub fn export_toml(&self) -> String {
        self.state.to_toml()
    }

    /// The state as a C/GLUT program: the scene's GL calls (`illume_render::draw_scene`)
    /// recorded by [`illume_gl::Recorder`], as `cargo xtask code` writes it.
    pub fn export_c(&mut self) -> String {
        let (w, h) = (self.state.width, self.state.height);
        let scene = self.scene();
        let mut gl = illume_gl::Recorder::new(w, h);
        illume_render::draw_scene(&mut gl, scene);
        gl.finish()
    }

    /// Handles one command from the page (JSON: `{"cmd": "set", "param": "l0.diffuse.0",
    /// "value": 0.5}` and the others of the page's script) and returns the reply (JSON:
    /// `{"ok": true, "code": [...], ...}`, or `{"ok": false, "error": "..."}`).
    pub fn command(&mut self, json: &str) -> String {
        let reply = serde_json::from_str::<Command>(json)
            .map_err(|e| format!("a command the tutor does not know: {e}"))
            .and_then(|c| self.apply(c));
        match reply {
            Ok(r) => r,
            Err(e) => serde_json::json!({ "ok": false, "error": e }).to_string(),
        }
    }

    fn apply(&mut self, command: Command) -> Result<String, String> {
        let mut notes = Vec::new();
        let before = (self.state.clone(), self.page);
        match command {
            Command::View => {}
            Command::Set { param, value } => {
                let p = Param::parse(&param).ok_or(format!("no number {param:?}"))?;
                p.set(&mut self.state, value);
            }
            Command::Drag {
                param,
                start,
                steps,
            } => {
                let p = Param::parse(&param).ok_or(format!("no number {param:?}"))?;
                p.set(&mut self.state, p.stepped(start, steps));
            }
            Command::Option { name, value } => self.option(&name, &value)?,
            Command::Orbit { azimuth, elevation } => {
                let s = &mut self.state;
                s.eye = camera::orbit(s.eye, s.center, azimuth, elevation);
            }
            Command::Zoom { factor } => {
                let s = &mut self.state;
                s.eye = camera::zoom(s.eye, s.center, factor);
            }
            Command::Probe { x, y } => {
                let probe = world::probe(&self.state, x, y);
                return Ok(serde_json::json!({ "ok": true, "probe": probe }).to_string());
            }
            Command::Import { text } => {
                let (state, import_notes) = import::import(&text)?;
                self.state = state;
                notes = import_notes;
            }
            Command::Reset => {
                self.state = State::default();
                self.page = Page::Material;
            }
            Command::RenderScene { text, gl } => {
                let scene = illume_scene::parse(&text, std::path::Path::new("scene.toml"))
                    .map_err(|e| e.message.clone())?;
                let (width, height) = (scene.output.width, scene.output.height);
                let pixels = if gl {
                    let mut context = illume_gl::Context::new(width, height);
                    illume_render::draw_scene(&mut context, &scene);
                    let mut pixels = Vec::new();
                    context.read_top_down(&mut pixels);
                    pixels
                } else {
                    illume_render::render(&scene).pixels
                };
                self.bytes.clear();
                self.bytes.extend(pixels.iter().flatten());
                return Ok(serde_json::json!({
                    "ok": true,
                    "width": width,
                    "height": height,
                })
                .to_string());
            }
        }
        // A change the scene format would refuse (such as a light position of all
        // zeros) is undone, and said.
        let text = self.state.to_toml();
        match illume_scene::parse(&text, std::path::Path::new("tutor.toml")) {
            Ok(scene) => self.scene = Some(scene),
            Err(e) => {
                (self.state, self.page) = before;
                self.scene = None;
                return Err(format!("not applied: {}", e.message));
            }
        }
        Ok(self.view(&notes))
    }

    fn option(&mut self, name: &str, value: &str) -> Result<(), String> {
        let s = &mut self.state;
        let bad = || format!("option {name}: no value {value:?}");
        let on = || match value {
            "on" | "true" => Ok(true),
            "off" | "false" => Ok(false),
            _ => Err(bad()),
        };
        match name {
            "shading" => {
                s.shading = match value {
                    "flat" => Shading::Flat,
                    "smooth" => Shading::Smooth,
                    "phong" => Shading::Phong,
                    _ => return Err(bad()),
                }
            }
            "normals" => {
                s.face_normals = match value {
                    "face" => true,
                    "vertex" | "mesh" => false,
                    _ => return Err(bad()),
                }
            }
            "viewer" => {
                s.local_viewer = match value {
                    "local" => true,
                    "infinite" => false,
                    _ => return Err(bad()),
                }
            }
            "two_side" => s.two_side = on()?,
            "specular" => {
                s.reflection = match value {
                    "reflection" => true,
                    "half_vector" => false,
                    _ => return Err(bad()),
                }
            }
            "floor" => s.floor = on()?,
            "shadow" => {
                s.shadow = on()?;
                if s.shadow {
                    s.floor = true;
                }
            }
            "frame" => {
                s.frame = match value {
                    "eye" => LightFrame::Eye,
                    "world" => LightFrame::World,
                    "object" => LightFrame::Object,
                    _ => return Err(bad()),
                }
            }
            "model" => {
                let m = Model::from_name(value).ok_or_else(bad)?;
                if m != s.model {
                    s.model = m;
                    s.tessellation = m.default_tessellation();
                }
            }
            "preset" => s.material = presets::material(value).ok_or_else(bad)?,
            "page" => self.page = Page::from_name(value).ok_or_else(bad)?,
            "light" => {
                let (id, state) = value.split_once(' ').ok_or_else(bad)?;
                let id: usize = id.parse().ok().filter(|&i| i < 8).ok_or_else(bad)?;
                let enabled = match state {
                    "on" => true,
                    "off" => false,
                    _ => return Err(bad()),
                };
                s.lights[id].enabled = enabled;
            }
            _ => return Err(format!("no option {name:?}")),
        }
        Ok(())
    }

    fn view(&self, notes: &[String]) -> String {
        let s = &self.state;
        let code = code::listing(s, self.page);
        let params = code
            .iter()
            .filter_map(|t| match t {
                Token::Number { p, .. } => Param::parse(p).map(|param| (p.clone(), param.info())),
                Token::Text { .. } => None,
            })
            .collect();
        let view = View {
            ok: true,
            width: s.width,
            height: s.height,
            page: self.page.name(),
            code,
            params,
            options: Options {
                shading: s.shading.name(),
                normals: if s.face_normals { "face" } else { "vertex" },
                viewer: if s.local_viewer { "local" } else { "infinite" },
                two_side: s.two_side,
                specular: if s.reflection {
                    "reflection"
                } else {
                    "half_vector"
                },
                frame: s.frame.name(),
                floor: s.floor,
                shadow: s.shadow,
                model: s.model.name(),
                lights: core::array::from_fn(|i| s.lights[i].enabled),
                presets: presets::names().collect(),
            },
            notes,
            world: world::world_view(s),
        };
        serde_json::to_string(&view).unwrap_or_else(|e| {
            serde_json::json!({ "ok": false, "error": e.to_string() }).to_string()
        })
    }
}

#[cfg(test)]
mod tests;
