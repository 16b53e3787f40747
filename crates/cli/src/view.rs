//! `illume view SCENE` (also `cargo xtask view`): a window drawing a scene file with
//! illume, redrawn whenever the file is saved.
//!
//! 1. **The same picture as `render`.** Each frame is drawn by one
//!    [`illume::render::Renderer`] kept for the window (the pictures of
//!    [`illume::render::render`], the function `illume render` writes to PNG), put in the window unscaled at
//!    the scene's `[output]` size: with the file's own settings and camera, the window's
//!    pixels are the PNG's colour channels byte for byte (the window has no alpha; the
//!    Xvfb test in `tests/view.rs` compares them). Keys and the mouse change a copy of the
//!    last good scene ([`View::scene`]), never the file.
//! 2. **The window is minifb's** (X11 through libX11 loaded at run time, or Wayland,
//!    macOS and Windows where those are built): it takes a `u32` buffer and gives keys,
//!    the mouse and the wheel, which is all a viewer of CPU-drawn frames needs; the
//!    project uses one window crate (the C ABI's GLUT window is minifb too).
//! 3. **Reload by polling** each input's modification time and size every
//!    [`POLL_INTERVAL`] in the window's own loop, not by a file watcher (the `notify`
//!    crate): the loop runs anyway at [`FRAMES_PER_SECOND`], so polling needs no thread
//!    and no channel; it sees saves that replace the file (editors that write a new file
//!    and rename it over the old one, which a watch on the file itself loses); and it
//!    watches the OBJ meshes as easily as the scene file. A change is loaded once two
//!    polls in a row agree, so a save seen while it is being written is loaded when it is
//!    done (a writer that pauses for longer than a poll can still be read mid-file: an
//!    error until the rest is written, which is a change again).
//! 4. **A bad save keeps the last good scene** on screen: the error's first line goes
//!    into the window title and the whole report (as `render` prints it) to stderr; the
//!    next good save replaces both. A file that is bad when the viewer starts is an error
//!    exit, as for `render`.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant, SystemTime};

use anyhow::Context as _;
use illume::math::{Quat, Vec3};
use illume::scene::{LightSpace, Scene};
use illume::shade::{NormalSource, ShadeModel};

/// How often the viewer looks at its files' modification times and sizes.
pub const POLL_INTERVAL: Duration = Duration::from_millis(100);

/// The window loop's rate while nothing changes (minifb sleeps the rest of each frame).
pub const FRAMES_PER_SECOND: usize = 60;

/// Degrees the camera orbits per pixel dragged.
pub const DEGREES_PER_PIXEL: f32 = 0.5;

/// The eye's distance to the centre is multiplied by this per notch of the wheel towards
/// the screen (and divided by it per notch away).
pub const ZOOM_PER_NOTCH: f32 = 0.9;

/// What minifb's `get_scroll_wheel` adds up per notch of the wheel. Its X11 backend (the
/// one built on Linux and the BSDs here) counts a notch on both the press and the release
/// of X's wheel button (4 or 5), so 2 there (measured under Xvfb with XTest's button 4);
/// its other backends report 1.
pub const WHEEL_UNITS_PER_NOTCH: f32 = if cfg!(any(
    target_os = "linux",
    target_os = "freebsd",
    target_os = "openbsd",
    target_os = "netbsd",
    target_os = "dragonfly"
)) {
    2.0
} else {
    1.0
};

/// `view --help`'s description (the keys included).
pub const LONG_ABOUT: &str = "\
Open a window drawing a scene file with illume (the picture `render` writes), reloaded \
whenever the file or one of its OBJ meshes is saved. An error in a saved file is shown \
in the window title and on stderr, and the last good scene stays on screen. The keys \
change the picture, never the file.

Keys:
  F / G / P    flat / Gouraud / Phong shading, for every object
  N            face / vertex normals, for every object (toggles)
  L            local / infinite viewer (toggles GL_LIGHT_MODEL_LOCAL_VIEWER)
  E / W / O    every light in the eye's / the world's / the first object's frame
               (glLightfv before gluLookAt / after it / after the first object's
               transform)
  R            back to the file's settings and camera
  Q / Escape   quit
Mouse:
  drag         orbit the camera about its centre (left button)
  wheel        zoom (the eye moves along the line to the centre)";

/// A key the viewer acts on (the window's keys, named by what they do).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Action {
    /// Every object drawn with this shading (F, G, P).
    Shading(ShadeModel),
    /// Face normals for every object if the first is drawn with vertex normals, vertex
    /// normals otherwise (N).
    ToggleNormals,
    /// `GL_LIGHT_MODEL_LOCAL_VIEWER` toggled (L).
    ToggleLocalViewer,
    /// Every light placed in this frame (E, W, O; O is object 0's frame).
    LightSpace(LightSpace),
    /// The file's settings and camera again (R).
    Reset,
}

/// The file's scene and what the keys and the mouse have changed in it.
#[derive(Clone, Debug)]
pub struct View {
    file: Scene,
    shading: Option<ShadeModel>,
    normals: Option<NormalSource>,
    local_viewer: Option<bool>,
    frame: Option<LightSpace>,
    /// Degrees about the camera's up vector (dragging sideways).
    yaw: f32,
    /// Degrees about the camera's right vector (dragging up and down).
    pitch: f32,
    /// Notches of the wheel towards the screen.
    zoom: f32,
}

impl View {
    /// A view of `scene` with the file's own settings and camera.
    pub fn new(scene: Scene) -> View {
        View {
            file: scene,
            shading: None,
            normals: None,
            local_viewer: None,
            frame: None,
            yaw: 0.0,
            pitch: 0.0,
            zoom: 0.0,
        }
    }

    /// Replaces the file's scene (a good save), keeping the keys' settings and the camera.
    pub fn reload(&mut self, scene: Scene) {
        if let Some(LightSpace::Object(i)) = self.frame
            && i >= scene.objects.len()
        {
            self.frame = None;
        }
        self.file = scene;
    }

    /// The scene as the file has it.
    pub fn file(&self) -> &Scene {
        &self.file
    }

    /// Applies a key; whether the picture may have changed.
    pub fn act(&mut self, action: Action) -> bool {
        match action {
            Action::Shading(s) => self.shading = Some(s),
            Action::ToggleNormals => {
                self.normals = Some(match self.normals_now() {
                    Some(NormalSource::Mesh) | None => NormalSource::Face,
                    Some(NormalSource::Face) => NormalSource::Mesh,
                });
            }
            Action::ToggleLocalViewer => {
                self.local_viewer = Some(!self.local_viewer_now());
            }
            Action::LightSpace(LightSpace::Object(i)) if i >= self.file.objects.len() => {
                return false;
            }
            Action::LightSpace(f) => self.frame = Some(f),
            Action::Reset => *self = View::new(self.file.clone()),
        }
        true
    }

    /// Orbits the camera by a drag of `(dx, dy)` pixels (right and down positive).
    pub fn drag(&mut self, dx: f32, dy: f32) {
        self.yaw -= dx * DEGREES_PER_PIXEL;
        self.pitch += dy * DEGREES_PER_PIXEL;
        // Keep the eye off the up axis, where gluLookAt has no "up" left: the elevation
        // above the plane through the centre perpendicular to `up` stays within 89 degrees.
        let c = &self.file.camera;
        let elevation = (c.eye - c.center)
            .normalize_or_zero()
            .dot(c.up.normalize_or_zero())
            .clamp(-1.0, 1.0)
            .asin()
            .to_degrees();
        self.pitch = self.pitch.clamp(-89.0 - elevation, 89.0 - elevation);
    }

    /// Zooms by `notches` of the wheel (towards the screen positive).
    pub fn wheel(&mut self, notches: f32) {
        // Within a factor of about 1e4 either way, so the eye never reaches the centre.
        self.zoom = (self.zoom + notches).clamp(-90.0, 90.0);
    }

    /// The scene to draw: the file's, with the keys' settings and the camera's orbit.
    /// With none of them (a fresh view, or after [`Action::Reset`]) it is the file's
    /// scene unchanged, bit for bit.
    pub fn scene(&self) -> Scene {
        let mut s = self.file.clone();
        for o in &mut s.objects {
            if let Some(shading) = self.shading {
                o.shading = shading;
            }
            if let Some(normals) = self.normals {
                o.normals = normals;
            }
        }
        if let Some(local) = self.local_viewer {
            s.light_model.local_viewer = local;
        }
        if let Some(frame) = self.frame {
            for l in &mut s.lights {
                l.frame = frame;
            }
        }
        if self.yaw != 0.0 || self.pitch != 0.0 || self.zoom != 0.0 {
            let c = &mut s.camera;
            let up = c.up.normalize_or_zero();
            let offset = c.eye - c.center;
            let right = offset.cross(up).normalize_or_zero();
            // A zero axis (an eye on the up axis, or a zero up vector: a degenerate
            // gluLookAt in the file itself) turns nothing, rather than scaling the offset.
            let about = |axis: Vec3, degrees: f32| {
                if axis == Vec3::ZERO {
                    Quat::IDENTITY
                } else {
                    Quat::from_axis_angle(axis, degrees.to_radians())
                }
            };
            let turn = about(up, self.yaw) * about(right, self.pitch);
            let scale = ZOOM_PER_NOTCH.powf(self.zoom);
            c.eye = c.center + turn * offset * scale;
        }
        s
    }

    /// The shading every object has, if they agree.
    fn shading_now(&self) -> Option<ShadeModel> {
        self.shading
            .or_else(|| agreed(self.file.objects.iter().map(|o| o.shading)))
    }

    /// The normals every object has, if they agree.
    fn normals_now(&self) -> Option<NormalSource> {
        self.normals
            .or_else(|| agreed(self.file.objects.iter().map(|o| o.normals)))
    }

    fn local_viewer_now(&self) -> bool {
        self.local_viewer
            .unwrap_or(self.file.light_model.local_viewer)
    }

    /// What the picture shows, for the window title: `flat|gouraud|phong`, face or vertex
    /// normals, local or infinite viewer, the lights' frame, and the camera when moved.
    pub fn describe(&self) -> String {
        let shading = match self.shading_now() {
            Some(ShadeModel::Flat) => "flat",
            Some(ShadeModel::Smooth) => "gouraud",
            Some(ShadeModel::Phong) => "phong",
            None => "mixed shading",
        };
        let normals = match self.normals_now() {
            Some(NormalSource::Face) => "face normals",
            Some(NormalSource::Mesh) => "vertex normals",
            None => "mixed normals",
        };
        let viewer = if self.local_viewer_now() {
            "local viewer"
        } else {
            "infinite viewer"
        };
        let frame = match self
            .frame
            .or_else(|| agreed(self.file.lights.iter().map(|l| l.frame)))
        {
            Some(LightSpace::Eye) => "lights in the eye frame".to_owned(),
            Some(LightSpace::World) => "lights in the world frame".to_owned(),
            Some(LightSpace::Object(i)) => format!("lights in object {i}'s frame"),
            None if self.file.lights.is_empty() => "no lights".to_owned(),
            None => "lights in mixed frames".to_owned(),
        };
        let mut text = format!("{shading}, {normals}, {viewer}, {frame}");
        if self.yaw != 0.0 || self.pitch != 0.0 || self.zoom != 0.0 {
            text += &format!(
                ", camera turned {:.0}/{:.0} degrees, zoom {:.2}",
                self.yaw,
                self.pitch,
                ZOOM_PER_NOTCH.powf(-self.zoom)
            );
        }
        text
    }
}

/// The one value all items share; `None` if they differ or there are none.
fn agreed<T: PartialEq>(mut items: impl Iterator<Item = T>) -> Option<T> {
    let first = items.next()?;
    items.all(|x| x == first).then_some(first)
}

/// The frame's pixels (RGBA, row 0 at the top) as minifb's `0RGB` words: alpha dropped.
pub fn to_window(pixels: &[[u8; 4]], out: &mut Vec<u32>) {
    out.clear();
    out.extend(
        pixels
            .iter()
            .map(|&[r, g, b, _]| u32::from(r) << 16 | u32::from(g) << 8 | u32::from(b)),
    );
}

/// The window title: `illume view: FILE: WHAT` for a good scene, `illume view: FILE:
/// error: FIRST LINE (the last good scene is shown)` after a bad save.
pub fn title(file: &Path, view: &View, error: Option<&str>) -> String {
    let name = file.file_name().map_or_else(
        || file.display().to_string(),
        |n| n.to_string_lossy().into_owned(),
    );
    match error {
        None => format!("illume view: {name}: {}", view.describe()),
        Some(e) => {
            let first = e.lines().next().unwrap_or_default();
            format!("illume view: {name}: error: {first} (the last good scene is shown)")
        }
    }
}

/// What the viewer knows of one input file: its modification time and size, or that it
/// cannot be read.
type Stamp = Option<(SystemTime, u64)>;

fn stamp(path: &Path) -> Stamp {
    let meta = std::fs::metadata(path).ok()?;
    Some((meta.modified().ok()?, meta.len()))
}

/// The files a view reads (the scene file and its OBJ meshes) and their stamps, polled
/// for saves (see the module documentation, point 3).
#[derive(Debug)]
pub struct Watch {
    files: Vec<PathBuf>,
    loaded: Vec<Stamp>,
    seen: Vec<Stamp>,
}

impl Watch {
    /// Watches `files` as they are now (just loaded).
    pub fn new(files: Vec<PathBuf>) -> Watch {
        let loaded: Vec<Stamp> = files.iter().map(|f| stamp(f)).collect();
        Watch {
            files,
            seen: loaded.clone(),
            loaded,
        }
    }

    /// Whether to load again: some file's stamp differs from what was loaded, and agrees
    /// with the previous poll (so a file still being written is loaded at the next poll).
    pub fn poll(&mut self) -> bool {
        let now: Vec<Stamp> = self.files.iter().map(|f| stamp(f)).collect();
        let settled = now == self.seen;
        self.seen = now;
        settled && self.seen != self.loaded
    }

    /// The files' current stamps count as loaded (after a load, good or bad), and `files`
    /// are watched from now on.
    pub fn loaded(&mut self, files: Vec<PathBuf>) {
        *self = Watch::new(files);
    }
}

/// Loads the scene at `args.scene` as `render` does (size overrides, allowed mesh
/// folders, the memory check); returns it with the files it read.
fn load(args: &crate::ViewArgs) -> anyhow::Result<(Scene, Vec<PathBuf>)> {
    for dir in &args.allow_path {
        anyhow::ensure!(dir.is_dir(), "--allow-path {}: not a folder", dir.display());
    }
    // The meshes' budget as `render` gives it: what the limit leaves once the fixed part
    // and (when the size is given on the command line) the frame are counted.
    let frame_bytes = match (args.width, args.height) {
        (Some(w), Some(h)) => u64::from(w) * u64::from(h) * crate::render::BYTES_PER_PIXEL,
        _ => 0,
    };
    let options = illume::scene::LoadOptions {
        allowed_dirs: args.allow_path.clone(),
        mesh_budget: crate::render::memory_limit()?
            .map(|(limit, _)| limit.saturating_sub(crate::render::FIXED_BYTES + frame_bytes)),
    };
    let scene = crate::render::load_scene_with(&args.scene, args.width, args.height, &options)?;
    crate::render::check_memory(&scene, 0)?;
    let mut files = vec![args.scene.clone()];
    files.extend(crate::render::inputs(&scene));
    Ok((scene, files))
}

/// The keys pressed since the loop last looked, in order. minifb's own
/// `get_keys_pressed` compares the keys held at two frames, so a key pressed and released
/// within one frame (a quick tap, or a synthetic one) would be lost; its input callback
/// hears every press.
#[derive(Clone, Default)]
struct Presses(std::rc::Rc<std::cell::RefCell<Vec<minifb::Key>>>);

impl minifb::InputCallback for Presses {
    fn add_char(&mut self, _: u32) {}

    fn set_key_state(&mut self, key: minifb::Key, down: bool) {
        if down {
            self.0.borrow_mut().push(key);
        }
    }
}

/// The window, its buffer and its key presses.
struct Screen {
    window: minifb::Window,
    size: (usize, usize),
    buffer: Vec<u32>,
    presses: Presses,
    /// Draws every frame: its GL context and image are kept between frames.
    renderer: illume::render::Renderer,
}

impl Screen {
    fn open(width: u32, height: u32, title: &str) -> anyhow::Result<Screen> {
        let size = (width as usize, height as usize);
        let options = minifb::WindowOptions {
            resize: false,
            scale: minifb::Scale::X1,
            // Pixels copied as they are (the default, Stretch, resamples).
            scale_mode: minifb::ScaleMode::UpperLeft,
            ..minifb::WindowOptions::default()
        };
        let mut window = minifb::Window::new(title, size.0, size.1, options).map_err(|e| {
            anyhow::anyhow!(
                "cannot open a {width}x{height} window: {e} (without a display, run it \
                 under xvfb-run)"
            )
        })?;
        window.set_target_fps(FRAMES_PER_SECOND);
        let presses = Presses::default();
        window.set_input_callback(Box::new(presses.clone()));
        Ok(Screen {
            window,
            size,
            buffer: Vec::new(),
            presses,
            renderer: illume::render::Renderer::new(illume::render::RenderOptions::default()),
        })
    }

    /// Draws `scene` (resizing the window to its size first if needed), then sets `title`.
    fn draw(&mut self, scene: &Scene, title: &str) -> anyhow::Result<()> {
        let (w, h) = (scene.output.width, scene.output.height);
        if self.size != (w as usize, h as usize) {
            *self = Screen::open(w, h, "illume view: (drawing)")?;
        }
        let image = self.renderer.render(scene);
        to_window(&image.pixels, &mut self.buffer);
        self.window
            .update_with_buffer(&self.buffer, self.size.0, self.size.1)
            .context("drawing into the window")?;
        // After the pixels: a client that sees the title has the picture too.
        self.window.set_title(title);
        Ok(())
    }
}

/// The `view` command: opens the window and runs until it is closed (or Q, Escape).
pub fn run(args: &crate::ViewArgs) -> anyhow::Result<()> {
    use minifb::{Key, MouseButton, MouseMode};
    let (scene, files) = load(args)?;
    let mut watch = Watch::new(files);
    let mut view = View::new(scene);
    let mut error: Option<String> = None;
    let first = view.scene();
    // Titled "drawing" until the first picture is in: a client that sees the full title
    // sees the picture (see `Screen::draw`).
    let mut screen = Screen::open(
        first.output.width,
        first.output.height,
        &format!("illume view: {} (drawing)", args.scene.display()),
    )?;
    let mut dirty = true;
    let mut last_poll = Instant::now();
    let mut dragging: Option<(f32, f32)> = None;
    while screen.window.is_open() {
        if last_poll.elapsed() >= POLL_INTERVAL {
            last_poll = Instant::now();
            if watch.poll() {
                match load(args) {
                    Ok((scene, files)) => {
                        view.reload(scene);
                        watch.loaded(files);
                        error = None;
                        eprintln!("{}: reloaded", args.scene.display());
                    }
                    Err(e) => {
                        let mut files = vec![args.scene.clone()];
                        files.extend(crate::render::inputs(view.file()));
                        watch.loaded(files);
                        let message = format!("{e:#}");
                        eprintln!("error: {message}");
                        error = Some(message);
                    }
                }
                dirty = true;
            }
        }
        let keys = std::mem::take(&mut *screen.presses.0.borrow_mut());
        for key in keys {
            let action = match key {
                Key::F => Action::Shading(ShadeModel::Flat),
                Key::G => Action::Shading(ShadeModel::Smooth),
                Key::P => Action::Shading(ShadeModel::Phong),
                Key::N => Action::ToggleNormals,
                Key::L => Action::ToggleLocalViewer,
                Key::E => Action::LightSpace(LightSpace::Eye),
                Key::W => Action::LightSpace(LightSpace::World),
                Key::O => Action::LightSpace(LightSpace::Object(0)),
                Key::R => Action::Reset,
                Key::Q | Key::Escape => return Ok(()),
                _ => continue,
            };
            dirty |= view.act(action);
        }
        let mouse = screen.window.get_mouse_pos(MouseMode::Pass);
        match (screen.window.get_mouse_down(MouseButton::Left), mouse) {
            (true, Some(now)) => {
                if let Some(before) = dragging
                    && before != now
                {
                    view.drag(now.0 - before.0, now.1 - before.1);
                    dirty = true;
                }
                dragging = Some(now);
            }
            _ => dragging = None,
        }
        if let Some((_, units)) = screen.window.get_scroll_wheel()
            && units != 0.0
        {
            view.wheel(units / WHEEL_UNITS_PER_NOTCH);
            dirty = true;
        }
        if dirty {
            dirty = false;
            screen.draw(&view.scene(), &title(&args.scene, &view, error.as_deref()))?;
        } else {
            screen.window.update();
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scene(text: &str) -> Scene {
        illume::scene::parse(text, Path::new("view.toml")).unwrap()
    }

    /// Scenes compared through `Debug` (which prints every float exactly): `Scene` has
    /// no `PartialEq`.
    fn same(a: &Scene, b: &Scene) -> bool {
        format!("{a:?}") == format!("{b:?}")
    }

    const POT: &str = "[output]\nwidth = 48\nheight = 40\n[camera]\neye = [0.0, 1.0, 4.0]\n\
        center = [0.0, 0.0, 0.0]\n[[light]]\nid = 0\nposition = [1.0, 2.0, 3.0, 1.0]\n\
        frame = \"world\"\n[[object]]\nmesh = { shape = \"teapot\", subdivisions = 4 }\n\
        material = { specular = [1.0, 1.0, 1.0, 1.0], shininess = 30 }\n\
        transform = [{ rotate = { angle = 60, axis = [0.0, 1.0, 0.0] } }]\n";

    #[test]
    fn a_fresh_view_draws_the_file_unchanged_and_reset_returns_to_it() {
        let file = scene(POT);
        let mut view = View::new(file.clone());
        assert!(same(&view.scene(), &file));
        assert_eq!(
            view.describe(),
            "gouraud, vertex normals, infinite viewer, lights in the world frame"
        );
        view.act(Action::Shading(ShadeModel::Phong));
        view.drag(30.0, -10.0);
        view.wheel(2.0);
        assert!(!same(&view.scene(), &file));
        view.act(Action::Reset);
        assert!(same(&view.scene(), &file));
    }

    #[test]
    fn each_key_changes_the_scene_and_the_picture() {
        let file = scene(POT);
        let base = illume::render::render(&file);
        for action in [
            Action::Shading(ShadeModel::Flat),
            Action::Shading(ShadeModel::Phong),
            Action::ToggleNormals,
            Action::ToggleLocalViewer,
            Action::LightSpace(LightSpace::Eye),
            Action::LightSpace(LightSpace::Object(0)),
        ] {
            let mut view = View::new(file.clone());
            assert!(view.act(action));
            let changed = view.scene();
            assert!(!same(&changed, &file), "{action:?}");
            assert!(
                illume::render::render(&changed).pixels != base.pixels,
                "{action:?} changes the picture"
            );
        }
        let mut view = View::new(file.clone());
        assert!(
            !view.act(Action::LightSpace(LightSpace::Object(1))),
            "no object 1"
        );
        view.act(Action::ToggleNormals);
        assert_eq!(view.scene().objects[0].normals, NormalSource::Face);
        view.act(Action::ToggleNormals);
        assert_eq!(view.scene().objects[0].normals, NormalSource::Mesh);
        view.act(Action::ToggleLocalViewer);
        assert!(view.scene().light_model.local_viewer);
        assert_eq!(
            view.describe(),
            "gouraud, vertex normals, local viewer, lights in the world frame"
        );
    }

    #[test]
    fn the_camera_orbits_about_its_centre_and_zooms_along_the_line() {
        let file = scene(POT);
        let c = file.camera;
        let distance = (c.eye - c.center).length();
        let mut view = View::new(file.clone());
        view.drag(180.0, 0.0); // 90 degrees about up
        let eye = view.scene().camera.eye;
        assert!(((eye - c.center).length() - distance).abs() < 1e-5);
        assert!((eye - Vec3::new(-4.0, 1.0, 0.0)).length() < 1e-5, "{eye}");
        // Dragging far down stops 89 degrees above the plane, never at the up axis.
        view.drag(0.0, 10_000.0);
        let offset = (view.scene().camera.eye - c.center).normalize();
        assert!((offset.dot(Vec3::Y).asin().to_degrees() - 89.0).abs() < 1e-3);
        let mut view = View::new(file);
        view.wheel(1.0);
        let eye = view.scene().camera.eye;
        assert!(((eye - c.center).length() - 0.9 * distance).abs() < 1e-5);
        assert!((eye.normalize() - c.eye.normalize()).length() < 1e-6);
    }

    #[test]
    fn a_reload_keeps_the_keys_and_forgets_a_missing_object_frame() {
        let mut view = View::new(scene(POT));
        view.act(Action::Shading(ShadeModel::Flat));
        view.act(Action::LightSpace(LightSpace::Object(0)));
        view.reload(scene(
            &POT.replace("[[object]]", "[[object]]\nname = \"pot\""),
        ));
        assert_eq!(view.scene().objects[0].shading, ShadeModel::Flat);
        assert_eq!(view.scene().lights[0].frame, LightSpace::Object(0));
        view.reload(scene("[[light]]\nid = 0\n"));
        assert_eq!(view.scene().lights[0].frame, LightSpace::World);
        assert_eq!(
            view.describe(),
            "flat, mixed normals, infinite viewer, lights in the world frame"
        );
    }

    #[test]
    fn the_title_names_the_file_and_the_first_line_of_an_error() {
        let view = View::new(scene(POT));
        let path = Path::new("some/dir/pot.toml");
        assert_eq!(
            title(path, &view, None),
            "illume view: pot.toml: gouraud, vertex normals, infinite viewer, lights in the world frame"
        );
        assert_eq!(
            title(path, &view, Some("pot.toml:3:1: light[0]: bad\n  excerpt")),
            "illume view: pot.toml: error: pot.toml:3:1: light[0]: bad (the last good scene is shown)"
        );
    }

    #[test]
    fn the_window_gets_0rgb_words() {
        let mut out = vec![7];
        to_window(&[[1, 2, 3, 4], [255, 0, 128, 0]], &mut out);
        assert_eq!(out, [0x0001_0203, 0x00ff_0080]);
    }

    #[test]
    fn a_save_is_loaded_once_two_polls_agree() {
        let dir = std::env::temp_dir().join(format!("illume-watch-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join("s.toml");
        std::fs::write(&file, "a").unwrap();
        let mut watch = Watch::new(vec![file.clone()]);
        assert!(!watch.poll(), "nothing changed");
        std::fs::write(&file, "bb").unwrap();
        assert!(!watch.poll(), "the first poll that sees a change waits");
        assert!(watch.poll(), "the second loads it");
        watch.loaded(vec![file.clone()]);
        assert!(!watch.poll());
        std::fs::remove_file(&file).unwrap();
        watch.poll();
        assert!(watch.poll(), "a deleted file is a change (its load fails)");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
