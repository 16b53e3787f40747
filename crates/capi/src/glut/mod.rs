//! GLUT with freeglut 3's behaviour: one window, its callbacks and the main loop.
//!
//! `glutCreateWindow` makes the window's GL context current. With `DISPLAY` set the
//! window is a real X11 window (minifb); without, an off-screen framebuffer.
//! The main loop does what freeglut's does, in its order: each pass handles the
//! window's events (keys to the keyboard and special callbacks), fires the timers that
//! are due, calls the reshape callback once for the new window (or, without one,
//! `glViewport(0, 0, w, h)`), calls the display callback when a redisplay is posted
//! (a new window has one), then calls the idle callback, or, without one, waits for the
//! next timer or event. `glutLeaveMainLoop` and closing the window end it; then, as in
//! freeglut, the program exits with status 0 unless `glutSetOption
//! (GLUT_ACTION_ON_WINDOW_CLOSE, ...)` asked `glutMainLoop` to return. Off-screen, where
//! no event can come, a loop with no idle callback, no timer and no redisplay posted
//! ends the same way.
//!
//! A frame is shown by `glutSwapBuffers`, and in a single-buffered window by `glFlush`
//! and `glFinish`. Two environment variables turn any GLUT program into pictures:
//! - `ILLUME_FRAMES=N`: the main loop ends after N frames have been shown.
//! - `ILLUME_OUT=pattern`: each shown frame is written as a PNG to `pattern` with a
//!   printf-style `%d` (`%04d`, ...) replaced by the frame's number from 0 (RGB, as the
//!   window shows it); a pattern without one is overwritten by each frame.

use std::cell::RefCell;
use std::ffi::{CStr, c_char, c_int, c_uchar, c_uint};
use std::time::{Duration, Instant};

use illume_gl::wire::Wire;
use illume_gl::{Context, Gl, solid};

use crate::state::{self, with_current, with_gl};
use crate::window::{Event, Native};

/// `GLUT_DOUBLE`.
const GLUT_DOUBLE: c_uint = 2;
/// `GLUT_ACTION_ON_WINDOW_CLOSE` and its values.
const GLUT_ACTION_ON_WINDOW_CLOSE: c_int = 0x01F9;
const GLUT_ACTION_EXIT: c_int = 0;
/// `GLUT_VISIBLE`.
const GLUT_VISIBLE: c_int = 1;

type Display = extern "C" fn();
type Reshape = extern "C" fn(c_int, c_int);
type Keyboard = extern "C" fn(c_uchar, c_int, c_int);
type Special = extern "C" fn(c_int, c_int, c_int);
type Timer = extern "C" fn(c_int);
type Visibility = extern "C" fn(c_int);
type Mouse = extern "C" fn(c_int, c_int, c_int, c_int);
type Motion = extern "C" fn(c_int, c_int);

/// The window: its size, title, and what it still has to do.
struct Win {
    width: u32,
    height: u32,
    title: String,
    redisplay: bool,
    reshape: bool,
    visible_told: bool,
    native: Option<Native>,
}

/// GLUT's state (one per thread, like the context).
struct Glut {
    start: Instant,
    display_mode: c_uint,
    init_size: (c_int, c_int),
    init_position: (c_int, c_int),
    window: Option<Win>,
    display: Option<Display>,
    reshape: Option<Reshape>,
    keyboard: Option<Keyboard>,
    special: Option<Special>,
    special_up: Option<Special>,
    keyboard_up: Option<Keyboard>,
    mouse: Option<Mouse>,
    motion: Option<Motion>,
    passive_motion: Option<Motion>,
    close: Option<Display>,
    modifiers: c_int,
    idle: Option<Display>,
    visibility: Option<Visibility>,
    timers: Vec<(Instant, u64, Timer, c_int)>,
    timer_serial: u64,
    running: bool,
    action_on_close: c_int,
    frames: u64,
    frame_limit: Option<u64>,
    out_pattern: Option<String>,
    out_failed: bool,
    pixels: Vec<[u8; 4]>,
}

impl Glut {
    fn new() -> Glut {
        Glut {
            start: Instant::now(),
            display_mode: 0,
            init_size: (300, 300),
            init_position: (-1, -1),
            window: None,
            display: None,
            reshape: None,
            keyboard: None,
            special: None,
            special_up: None,
            keyboard_up: None,
            mouse: None,
            motion: None,
            passive_motion: None,
            close: None,
            modifiers: 0,
            idle: None,
            visibility: None,
            timers: Vec::new(),
            timer_serial: 0,
            running: false,
            action_on_close: GLUT_ACTION_EXIT,
            frames: 0,
            frame_limit: std::env::var("ILLUME_FRAMES")
                .ok()
                .and_then(|v| v.trim().parse().ok()),
            out_pattern: std::env::var("ILLUME_OUT").ok().filter(|p| !p.is_empty()),
            out_failed: false,
            pixels: Vec::new(),
        }
    }
}

thread_local! {
    static GLUT: RefCell<Option<Glut>> = const { RefCell::new(None) };
}

/// `f` on GLUT's state (made on first use); never held across a callback.
fn glut<R>(f: impl FnOnce(&mut Glut) -> R) -> R {
    GLUT.with(|g| {
        let mut g = g.borrow_mut();
        f(g.get_or_insert_with(Glut::new))
    })
}

/// `pattern` with its first printf-style integer conversion (`%d`, `%4d`, `%04d`)
/// replaced by `n`; `%%` is `%`; a pattern without one is itself.
///
/// ```text
/// frame_path("out%04d.png", 7) == "out0007.png"
/// ```
fn frame_path(pattern: &str, n: u64) -> String {
    let mut out = String::new();
    let mut rest = pattern;
    let mut done = false;
    while let Some(i) = rest.find('%') {
        out.push_str(&rest[..i]);
        let spec = &rest[i + 1..];
        if let Some(after) = spec.strip_prefix('%') {
            out.push('%');
            rest = after;
            continue;
        }
        let digits = spec.bytes().take_while(u8::is_ascii_digit).count();
        if done || spec.as_bytes().get(digits) != Some(&b'd') {
            out.push('%');
            rest = spec;
            continue;
        }
        let flags = &spec[..digits];
        let width: usize = flags.parse().unwrap_or(0);
        if flags.starts_with('0') {
            out.push_str(&format!("{n:0width$}"));
        } else {
            out.push_str(&format!("{n:width$}"));
        }
        rest = &spec[digits + 1..];
        done = true;
    }
    out.push_str(rest);
    out
}

/// Writes `pixels` (RGBA rows top-down) as an RGB PNG at `path`: the window's colours,
/// as a screenshot shows them (a window's alpha is not part of what it shows).
fn write_png(path: &str, width: u32, height: u32, pixels: &[[u8; 4]]) -> Result<(), String> {
    let file = std::fs::File::create(path).map_err(|e| format!("{path}: {e}"))?;
    let mut encoder = png::Encoder::new(std::io::BufWriter::new(file), width, height);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    let rgb: Vec<u8> = pixels.iter().flat_map(|&[r, g, b, _]| [r, g, b]).collect();
    let mut writer = encoder.write_header().map_err(|e| format!("{path}: {e}"))?;
    writer
        .write_image_data(&rgb)
        .map_err(|e| format!("{path}: {e}"))?;
    writer.finish().map_err(|e| format!("{path}: {e}"))
}

/// A frame is shown: written to `ILLUME_OUT`, shown in the window, counted. Off-screen
/// without `ILLUME_OUT` nothing looks at it: the frame's draws are done (as `glFinish`),
/// not read back.
fn show_frame() {
    let seen =
        glut(|g| g.out_pattern.is_some() || g.window.as_ref().is_some_and(|w| w.native.is_some()));
    if !seen {
        with_gl(|gl: &mut Context| {
            gl.framebuffer();
        });
        glut(|g| g.frames += 1);
        return;
    }
    let mut pixels = glut(|g| std::mem::take(&mut g.pixels));
    let have = with_gl(|gl: &mut Context| {
        gl.read_top_down(&mut pixels);
        Some((gl.width(), gl.height()))
    });
    let Some((w, h)) = have else {
        glut(|g| g.pixels = pixels);
        return;
    };
    glut(|g| {
        if let Some(pattern) = &g.out_pattern {
            let path = frame_path(pattern, g.frames);
            if let Err(e) = write_png(&path, w, h, &pixels)
                && !g.out_failed
            {
                eprintln!("illume: ILLUME_OUT: cannot write the frame: {e}");
                g.out_failed = true;
            }
        }
        if let Some(native) = g.window.as_mut().and_then(|w| w.native.as_mut()) {
            native.show(&pixels);
        }
        g.frames += 1;
        g.pixels = pixels;
    });
}

/// `glFlush` or `glFinish` ran: a single-buffered window shows its frame.
pub(crate) fn flushed() {
    let single = glut(|g| g.window.is_some() && g.display_mode & GLUT_DOUBLE == 0);
    if single {
        show_frame();
    }
}

/// Whether the frame limit (`ILLUME_FRAMES`) has been reached.
fn limit_reached() -> bool {
    glut(|g| g.frame_limit.is_some_and(|n| g.frames >= n))
}

/// One pass of freeglut's main loop without the idle step (`glutMainLoopEvent`):
/// events, timers, reshape, display.
fn main_loop_event() {
    // Events.
    let (events, modifiers) = glut(|g| {
        g.window
            .as_mut()
            .and_then(|w| w.native.as_mut())
            .map(|n| (n.poll(), n.modifiers()))
            .unwrap_or_default()
    });
    for e in events {
        // glutGetModifiers answers inside the input callbacks only.
        glut(|g| g.modifiers = modifiers);
        match e {
            Event::Key(k, x, y) => {
                if let Some(f) = glut(|g| g.keyboard) {
                    f(k, x, y);
                }
            }
            Event::Special(k, x, y) => {
                if let Some(f) = glut(|g| g.special) {
                    f(k, x, y);
                }
            }
            Event::KeyUp(k, x, y) => {
                if let Some(f) = glut(|g| g.keyboard_up) {
                    f(k, x, y);
                }
            }
            Event::SpecialUp(k, x, y) => {
                if let Some(f) = glut(|g| g.special_up) {
                    f(k, x, y);
                }
            }
            Event::Mouse(button, state, x, y) => {
                if let Some(f) = glut(|g| g.mouse) {
                    f(button, state, x, y);
                }
            }
            Event::Motion(x, y) => {
                if let Some(f) = glut(|g| g.motion) {
                    f(x, y);
                }
            }
            Event::PassiveMotion(x, y) => {
                if let Some(f) = glut(|g| g.passive_motion) {
                    f(x, y);
                }
            }
        }
        glut(|g| g.modifiers = 0);
    }
    let closed = glut(|g| {
        g.window
            .as_ref()
            .and_then(|w| w.native.as_ref())
            .is_some_and(|n| !n.is_open())
    });
    if closed {
        // The user closed the window: freeglut calls the close callback, destroys the
        // window, and the loop ends.
        if let Some(f) = glut(|g| g.close) {
            f();
        }
        glut(|g| g.window = None);
        state::release();
        glut(|g| g.running = false);
        return;
    }
    // Timers that are due, in the order they fall due; those set by a timer callback
    // wait for the next pass.
    let now = Instant::now();
    let mut due: Vec<(Instant, u64, Timer, c_int)> = glut(|g| {
        let (due, later) = g.timers.drain(..).partition(|t| t.0 <= now);
        g.timers = later;
        due
    });
    due.sort_by_key(|t| (t.0, t.1));
    for (_, _, f, value) in due {
        f(value);
    }
    // Reshape once for a new window, then visibility, then display when posted.
    let reshape = glut(|g| match g.window.as_mut() {
        Some(w) if w.reshape => {
            w.reshape = false;
            Some((g.reshape, w.width as c_int, w.height as c_int))
        }
        _ => None,
    });
    if let Some((f, w, h)) = reshape {
        match f {
            Some(f) => f(w, h),
            None => with_gl(|gl| gl.viewport(0, 0, w, h)),
        }
    }
    let visibility = glut(|g| match g.window.as_mut() {
        Some(w) if !w.visible_told => {
            w.visible_told = true;
            g.visibility
        }
        _ => None,
    });
    if let Some(f) = visibility {
        f(GLUT_VISIBLE);
    }
    let display = glut(|g| match g.window.as_mut() {
        Some(w) if w.redisplay => {
            w.redisplay = false;
            g.display
        }
        _ => None,
    });
    if let Some(f) = display {
        f();
    }
}

/// `glutMainLoop`'s loop; returns when it ends.
fn main_loop() {
    glut(|g| g.running = true);
    loop {
        main_loop_event();
        if limit_reached() {
            break;
        }
        let (running, has_window, idle) = glut(|g| (g.running, g.window.is_some(), g.idle));
        if !running || !has_window {
            break;
        }
        if let Some(f) = idle {
            f();
            if limit_reached() {
                break;
            }
            continue;
        }
        // No idle callback: wait for the next timer, or (in a window) the next event.
        let (windowed, next_timer, posted) = glut(|g| {
            let w = g.window.as_ref();
            (
                w.is_some_and(|w| w.native.is_some()),
                g.timers.iter().map(|t| t.0).min(),
                w.is_some_and(|w| w.redisplay || w.reshape),
            )
        });
        if posted {
            continue;
        }
        let wait = next_timer.map(|t| t.saturating_duration_since(Instant::now()));
        match (windowed, wait) {
            (true, w) => {
                std::thread::sleep(w.unwrap_or(Duration::MAX).min(Duration::from_millis(10)))
            }
            (false, Some(w)) => std::thread::sleep(w),
            // Off-screen with nothing left to do: no event can ever come.
            (false, None) => break,
        }
    }
    glut(|g| g.running = false);
}

/// The string at `p`, or `""` for null.
/// A `glutSolid*` or `glutWire*` call on the context, for a shape whose arrays hold
/// `vertices()` vertices. freeglut leaves `GL_COLOR_ARRAY` alone, so a colour array the
/// program left enabled colours the shape, read for as many elements as the shape has
/// vertices (GL's contract for the program's pointer, as for any draw of that many
/// elements): those elements are handed to the context first, as before a draw. The
/// shape is only built to count its vertices when the colour array is enabled.
fn shape(
    c: &mut state::Current,
    vertices: impl FnOnce() -> usize,
    draw: impl FnOnce(&mut Context),
) {
    if c.enabled[2] {
        crate::gl::sync_colors(c, vertices());
    }
    draw(&mut c.gl);
}

fn string(p: *const c_char) -> String {
    if p.is_null() {
        return String::new();
    }
    // SAFETY: a non-null title is a NUL-terminated C string (GLUT's contract).
    unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
}

/// The 3 doubles at `p` (the sponge's `offset[3]`), or `None` for null.
fn three_doubles(p: *const f64) -> Option<[f64; 3]> {
    if p.is_null() {
        return None;
    }
    // SAFETY: a non-null `offset` points to 3 doubles (freeglut's prototype,
    // `double offset[3]`).
    Some(unsafe { [*p, *p.add(1), *p.add(2)] })
}

/// freeglut's "no current window" error, which exits.
fn no_window(function: &str) -> ! {
    eprintln!(
        "illume (freeglut): ERROR:  Function <{function}> called with no current window defined."
    );
    std::process::exit(1);
}

mod exports;
pub(crate) use exports::IMPLEMENTED;

#[cfg(test)]
mod tests {
    use super::frame_path;

    #[test]
    fn frame_paths_follow_printf() {
        assert_eq!(frame_path("out%04d.png", 7), "out0007.png");
        assert_eq!(frame_path("f%d.png", 12), "f12.png");
        assert_eq!(frame_path("f%3d-%d.png", 5), "f  5-%d.png");
        assert_eq!(frame_path("100%%-%02d.png", 3), "100%-03.png");
        assert_eq!(frame_path("plain.png", 3), "plain.png");
        assert_eq!(frame_path("odd%s%d", 1), "odd%s1");
    }
}
