//! `illume view` in a real X server (Xvfb): the window's pixels, read back with
//! `GetImage`, equal the PNG `illume render` writes for the same scene; keys (sent with
//! XTest) and a mouse drag change the picture; a bad save keeps the last picture and puts
//! the error in the title (`WM_NAME`) and on stderr; a good save replaces it.
//!
//! Needs `Xvfb` (Debian's `xvfb`; `cargo xtask test` installs it) and libX11 and
//! libXcursor, which minifb loads at run time.

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use x11rb::connection::Connection as _;
use x11rb::protocol::xproto::{self, ConnectionExt as _};
use x11rb::protocol::xtest::ConnectionExt as _;
use x11rb::rust_connection::RustConnection;
use x11rb::wrapper::ConnectionExt as _;

/// How long to wait for the viewer to do something before failing.
const PATIENCE: Duration = Duration::from_secs(60);

const SCENE: &str = r#"[output]
width = 96
height = 72
background = [0.1, 0.2, 0.3, 1.0]
[camera]
eye = [0.0, 1.5, 4.0]
center = [0.0, 0.0, 0.0]
[[light]]
id = 0
position = [2.0, 3.0, 2.0, 1.0]
[[object]]
mesh = { shape = "sphere", radius = 1.0, slices = 10, stacks = 6 }
material = { diffuse = [0.8, 0.3, 0.2, 1.0], specular = [1.0, 1.0, 1.0, 1.0], shininess = 40 }
"#;

/// A scratch folder for one test (of this process: test runs may overlap), removed by the
/// test when it passes.
fn scratch(name: &str) -> PathBuf {
    let dir =
        Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("view-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Kills the child (one this test started) when dropped.
struct Reaped(Child);

impl Drop for Reaped {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

/// An Xvfb server of our own ([`illume_testkit::xvfb::Display`], a 320x240 screen) and a
/// connection to it.
struct Display {
    name: String,
    conn: RustConnection,
    root: xproto::Window,
    _server: illume_testkit::xvfb::Display,
}

impl Display {
    fn start() -> Display {
        let server = illume_testkit::xvfb::Display::with_screen(320, 240);
        let name = server.name().to_owned();
        let (conn, screen) = x11rb::connect(Some(&name)).expect("connecting to Xvfb");
        let root = conn.setup().roots[screen].root;
        Display {
            name,
            conn,
            root,
            _server: server,
        }
    }

    /// The top-level windows and their `WM_NAME`s.
    fn windows(&self) -> Vec<(xproto::Window, String)> {
        let tree = self.conn.query_tree(self.root).unwrap().reply().unwrap();
        tree.children
            .into_iter()
            .filter_map(|w| {
                let p = self
                    .conn
                    .get_property(
                        false,
                        w,
                        xproto::AtomEnum::WM_NAME,
                        xproto::AtomEnum::ANY,
                        0,
                        4096,
                    )
                    .ok()?
                    .reply()
                    .ok()?;
                (!p.value.is_empty()).then(|| (w, String::from_utf8_lossy(&p.value).into_owned()))
            })
            .collect()
    }

    /// Waits for a window whose title satisfies `ok`; the window and its title.
    fn wait_for(&self, what: &str, ok: impl Fn(&str) -> bool) -> (xproto::Window, String) {
        let start = Instant::now();
        loop {
            let windows = self.windows();
            if let Some(found) = windows.iter().find(|(_, t)| ok(t)) {
                return found.clone();
            }
            assert!(
                start.elapsed() < PATIENCE,
                "no window titled {what} within {PATIENCE:?}; windows: {windows:?}"
            );
            std::thread::sleep(Duration::from_millis(20));
        }
    }

    /// The window's pixels as RGB (24-bit TrueColor: 32-bit pixels, blue first).
    fn screenshot(&self, window: xproto::Window, (w, h): (u16, u16)) -> Vec<[u8; 3]> {
        let image = self
            .conn
            .get_image(xproto::ImageFormat::Z_PIXMAP, window, 0, 0, w, h, !0)
            .unwrap()
            .reply()
            .unwrap();
        assert_eq!(image.depth, 24);
        assert_eq!(
            self.conn.setup().image_byte_order,
            xproto::ImageOrder::LSB_FIRST
        );
        image
            .data
            .chunks_exact(4)
            .map(|p| [p[2], p[1], p[0]])
            .collect()
    }

    /// The keycode of an unshifted key sym (a lowercase letter's ASCII code).
    fn keycode(&self, keysym: u32) -> u8 {
        let setup = self.conn.setup();
        let (min, max) = (setup.min_keycode, setup.max_keycode);
        let map = self
            .conn
            .get_keyboard_mapping(min, max - min + 1)
            .unwrap()
            .reply()
            .unwrap();
        let per = usize::from(map.keysyms_per_keycode);
        let i = map
            .keysyms
            .chunks(per)
            .position(|syms| syms.first() == Some(&keysym))
            .expect("the key is on Xvfb's keyboard");
        min + i as u8
    }

    /// Presses and releases a key in `window` (given the focus first), as a person would:
    /// the key held for a few frames.
    fn tap(&self, window: xproto::Window, key: char) {
        let code = self.keycode(key as u32);
        self.conn
            .set_input_focus(
                xproto::InputFocus::POINTER_ROOT,
                window,
                x11rb::CURRENT_TIME,
            )
            .unwrap();
        self.fake(xproto::KEY_PRESS_EVENT, code, (0, 0));
        std::thread::sleep(Duration::from_millis(50));
        self.fake(xproto::KEY_RELEASE_EVENT, code, (0, 0));
    }

    /// Drags with the left button from `from` to `to` (window coordinates) in steps.
    fn drag(&self, window: xproto::Window, from: (i16, i16), to: (i16, i16)) {
        let origin = self
            .conn
            .translate_coordinates(window, self.root, 0, 0)
            .unwrap()
            .reply()
            .unwrap();
        let at = |(x, y): (i16, i16)| (origin.dst_x + x, origin.dst_y + y);
        self.fake(xproto::MOTION_NOTIFY_EVENT, 0, at(from));
        std::thread::sleep(Duration::from_millis(50));
        self.fake(xproto::BUTTON_PRESS_EVENT, 1, (0, 0));
        // Held still for a dozen of the viewer's frames, so that it sees the button down
        // at `from` even on a loaded machine (the drag counts from where it first sees it).
        std::thread::sleep(Duration::from_millis(200));
        for i in 1..=5 {
            std::thread::sleep(Duration::from_millis(50));
            let p = (
                from.0 + (to.0 - from.0) * i / 5,
                from.1 + (to.1 - from.1) * i / 5,
            );
            self.fake(xproto::MOTION_NOTIFY_EVENT, 0, at(p));
        }
        std::thread::sleep(Duration::from_millis(200));
        self.fake(xproto::BUTTON_RELEASE_EVENT, 1, (0, 0));
    }

    fn fake(&self, kind: u8, detail: u8, (x, y): (i16, i16)) {
        self.conn
            .xtest_fake_input(kind, detail, x11rb::CURRENT_TIME, self.root, x, y, 0)
            .unwrap();
        self.conn.sync().unwrap();
    }
}

/// `illume ARGS`, with `DISPLAY` set, stderr to `stderr`.
fn illume(args: &[&Path], display: &str, stderr: &Path) -> Command {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_illume"));
    cmd.args(args)
        .env("DISPLAY", display)
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(std::fs::File::create(stderr).unwrap());
    cmd
}

/// The RGBA pixels of a PNG.
fn png(path: &Path) -> (u32, u32, Vec<[u8; 4]>) {
    let img = image::open(path).unwrap().to_rgba8();
    let (w, h) = img.dimensions();
    (w, h, img.pixels().map(|p| p.0).collect())
}

/// `illume render` of `scene` to `dir/render.png`.
fn render(dir: &Path, scene: &Path) -> (u32, u32, Vec<[u8; 4]>) {
    let out = dir.join("render.png");
    let _ = std::fs::remove_file(&out);
    let status = illume(
        &[Path::new("render"), scene, Path::new("-o"), &out],
        "",
        &dir.join("render.log"),
    )
    .status()
    .unwrap();
    assert!(status.success(), "illume render: {status}");
    png(&out)
}

/// Starts `illume view scene` on `display` and waits for its first picture (its title is
/// set after the pixels).
fn view(display: &Display, dir: &Path, scene: &Path) -> (Reaped, xproto::Window, String) {
    let child = illume(
        &[Path::new("view"), scene],
        &display.name,
        &dir.join("view.log"),
    )
    .spawn()
    .unwrap();
    // The title is "illume view: PATH (drawing)" until the first picture is in.
    let (window, title) = display.wait_for("illume view: ball.toml: ...", |t| {
        t.starts_with("illume view: ball.toml: ")
    });
    (Reaped(child), window, title)
}

#[test]
fn the_window_shows_the_png_that_render_writes() {
    let dir = scratch("png");
    let scene = dir.join("ball.toml");
    std::fs::write(&scene, SCENE).unwrap();
    let (w, h, expected) = render(&dir, &scene);
    assert_eq!((w, h), (96, 72));
    assert!(expected.iter().all(|p| p[3] == 255), "an opaque picture");
    let display = Display::start();
    let (_viewer, window, title) = view(&display, &dir, &scene);
    assert_eq!(
        title,
        "illume view: ball.toml: gouraud, vertex normals, infinite viewer, lights in the world frame"
    );
    let shot = display.screenshot(window, (96, 72));
    let rgb: Vec<[u8; 3]> = expected.iter().map(|p| [p[0], p[1], p[2]]).collect();
    let differing = shot.iter().zip(&rgb).filter(|(a, b)| a != b).count();
    assert_eq!(differing, 0, "pixels that differ from the PNG's");
    assert!(
        rgb.iter().any(|p| p != &rgb[0]),
        "the sphere is in the picture"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn keys_and_a_drag_change_the_picture_and_q_quits() {
    let dir = scratch("keys");
    let scene = dir.join("ball.toml");
    std::fs::write(&scene, SCENE).unwrap();
    let display = Display::start();
    let (mut viewer, window, _) = view(&display, &dir, &scene);
    let gouraud = display.screenshot(window, (96, 72));
    display.tap(window, 'f');
    display.wait_for("... flat ...", |t| t.contains(": flat, "));
    let flat = display.screenshot(window, (96, 72));
    assert_ne!(flat, gouraud, "F (flat shading) changes the picture");
    display.tap(window, 'l');
    display.wait_for("... local viewer ...", |t| {
        t.contains("flat, vertex normals, local viewer")
    });
    assert_ne!(
        display.screenshot(window, (96, 72)),
        flat,
        "L changes the picture"
    );
    let local = display.screenshot(window, (96, 72));
    display.drag(window, (20, 36), (60, 36));
    // 40 pixels to the right at half a degree each: the eye turns 20 degrees clockwise
    // (negative yaw) and not up or down.
    let (_, title) = display.wait_for("... camera turned -20/0 ...", |t| {
        t.contains("camera turned -20/0 degrees")
    });
    assert!(title.ends_with("zoom 1.00"), "{title}");
    let turned = display.screenshot(window, (96, 72));
    assert_ne!(turned, local, "the drag orbits the camera");
    // A notch of the wheel towards the screen (button 4): the eye 0.9 times as far.
    display.fake(xproto::BUTTON_PRESS_EVENT, 4, (0, 0));
    display.fake(xproto::BUTTON_RELEASE_EVENT, 4, (0, 0));
    display.wait_for("... zoom 1.11", |t| t.ends_with("zoom 1.11"));
    assert_ne!(
        display.screenshot(window, (96, 72)),
        turned,
        "the wheel zooms"
    );
    display.tap(window, 'r');
    display.wait_for("the file's settings", |t| {
        t.ends_with(": gouraud, vertex normals, infinite viewer, lights in the world frame")
    });
    assert_eq!(display.screenshot(window, (96, 72)), gouraud, "R resets");
    display.tap(window, 'q');
    let start = Instant::now();
    let status = loop {
        if let Some(status) = viewer.0.try_wait().unwrap() {
            break status;
        }
        assert!(start.elapsed() < PATIENCE, "Q did not close the viewer");
        std::thread::sleep(Duration::from_millis(20));
    };
    assert!(status.success(), "{status}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_bad_save_keeps_the_last_picture_and_a_good_one_replaces_it() {
    let dir = scratch("reload");
    let scene = dir.join("ball.toml");
    std::fs::write(&scene, SCENE).unwrap();
    let display = Display::start();
    let (_viewer, window, _) = view(&display, &dir, &scene);
    let before = display.screenshot(window, (96, 72));
    std::fs::write(&scene, SCENE.replace("shininess = 40", "shininess = 400")).unwrap();
    let (_, title) = display.wait_for("... error ...", |t| t.contains(": error: "));
    assert!(
        title.contains("ball.toml:13:91: ") && title.contains("object[0].material.shininess"),
        "{title}"
    );
    assert!(title.ends_with("(the last good scene is shown)"), "{title}");
    assert_eq!(
        display.screenshot(window, (96, 72)),
        before,
        "the last good picture stays"
    );
    let log = std::fs::read_to_string(dir.join("view.log")).unwrap();
    assert!(
        log.contains("error: ") && log.contains("object[0].material.shininess"),
        "stderr: {log}"
    );
    std::fs::write(&scene, SCENE.replace("0.1, 0.2, 0.3", "0.3, 0.2, 0.1")).unwrap();
    display.wait_for("... without error", |t| {
        t.starts_with("illume view:") && !t.contains("error")
    });
    let after = display.screenshot(window, (96, 72));
    assert_ne!(after, before, "the good save is drawn");
    let (_, _, expected) = render(&dir, &scene);
    let rgb: Vec<[u8; 3]> = expected.iter().map(|p| [p[0], p[1], p[2]]).collect();
    assert_eq!(after, rgb, "the reloaded picture is render's too");
    // A new size: the window is made again at that size.
    std::fs::write(&scene, SCENE.replace("width = 96", "width = 64")).unwrap();
    let start = Instant::now();
    let window = loop {
        let (window, _) = display.wait_for("illume view: ball.toml: ...", |t| {
            t.starts_with("illume view: ball.toml: ")
        });
        // (The old window may be gone between the two requests.)
        let size = display
            .conn
            .get_geometry(window)
            .ok()
            .and_then(|c| c.reply().ok())
            .map(|g| (g.width, g.height));
        if size == Some((64, 72)) {
            break window;
        }
        assert!(start.elapsed() < PATIENCE, "the window stays 96 wide");
        std::thread::sleep(Duration::from_millis(20));
    };
    let (_, _, expected) = render(&dir, &scene);
    let rgb: Vec<[u8; 3]> = expected.iter().map(|p| [p[0], p[1], p[2]]).collect();
    assert_eq!(display.screenshot(window, (64, 72)), rgb);
    std::fs::remove_dir_all(&dir).unwrap();
}
