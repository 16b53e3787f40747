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

use illume_gl::{Context, Gl, wire};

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

/// A frame is shown: written to `ILLUME_OUT`, shown in the window, counted.
fn show_frame() {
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
/// A `glutSolid*` call on the context. freeglut leaves `GL_COLOR_ARRAY` alone, so that a
/// colour array the program left enabled colours the shape, reading as many of its
/// elements as the shape has vertices (past the array's end when it is shorter): the
/// context only holds the elements the program's last draw read, so here the shape is
/// drawn in the current colour instead, and the colour array stays enabled.
fn solid(c: &mut state::Current, draw: impl FnOnce(&mut Context)) {
    let colors = c.enabled[2];
    if colors {
        c.gl.disable_client_state(illume_gl::COLOR_ARRAY);
    }
    draw(&mut c.gl);
    if colors {
        c.gl.enable_client_state(illume_gl::COLOR_ARRAY);
    }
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

exports! { IMPLEMENTED;
    /// `glutInit(&argc, argv)`: starts GLUT's clock (`GLUT_ELAPSED_TIME`); the
    /// arguments are left as they are.
    fn glutInit(argc: *mut c_int, argv: *mut *mut c_char) {
        let _ = (argc, argv);
        glut(|g| g.start = Instant::now());
    }
    /// `glutInitDisplayMode(mode)`: GLUT_SINGLE or GLUT_DOUBLE decide which calls show a
    /// frame; the context always has RGBA8, 24-bit depth and 8-bit stencil buffers.
    fn glutInitDisplayMode(mode: c_uint) {
        glut(|g| g.display_mode = mode);
    }
    /// `glutInitWindowSize(width, height)`: freeglut's default is 300 x 300.
    fn glutInitWindowSize(width: c_int, height: c_int) {
        glut(|g| g.init_size = (width, height));
    }
    /// `glutInitWindowPosition(x, y)`: negative lets the window system choose.
    fn glutInitWindowPosition(x: c_int, y: c_int) {
        glut(|g| g.init_position = (x, y));
    }
    /// `glutCreateWindow(title)`: the window (number 1) and its current GL context;
    /// an X11 window when `DISPLAY` is set (off-screen, with a note, when it cannot
    /// open). One window only: a second call says so and returns 1.
    fn glutCreateWindow(title: *const c_char) -> c_int {
        let title = string(title);
        if glut(|g| g.window.is_some()) {
            eprintln!("illume: glutCreateWindow: one window only; \"{title}\" is window 1");
            return 1;
        }
        let ((w, h), (x, y)) = glut(|g| (g.init_size, g.init_position));
        let (w, h) = (w.max(1) as u32, h.max(1) as u32);
        state::make_current(w, h);
        let display = std::env::var_os("DISPLAY").is_some_and(|d| !d.is_empty());
        let native = if display {
            let position = (x >= 0 && y >= 0).then_some((x, y));
            match Native::open(&title, w, h, position) {
                Ok(n) => Some(n),
                Err(e) => {
                    eprintln!("illume: glutCreateWindow: no X11 window ({e}); drawing off-screen");
                    None
                }
            }
        } else {
            None
        };
        glut(|g| {
            g.window = Some(Win {
                width: w,
                height: h,
                title,
                redisplay: true,
                reshape: true,
                visible_told: false,
                native,
            });
        });
        1
    }
    /// `glutDestroyWindow(window)`: the window and its context go; the main loop ends.
    fn glutDestroyWindow(window: c_int) {
        if window == 1 && glut(|g| g.window.take().is_some()) {
            state::release();
        }
    }
    /// `glutGetWindow()`: 1 while the window exists, else 0.
    fn glutGetWindow() -> c_int {
        glut(|g| c_int::from(g.window.is_some()))
    }
    /// `glutSetWindowTitle(title)`.
    fn glutSetWindowTitle(title: *const c_char) {
        let title = string(title);
        glut(|g| {
            if let Some(w) = g.window.as_mut() {
                if let Some(n) = w.native.as_mut() {
                    n.set_title(&title);
                }
                w.title = title;
            }
        });
    }
    /// `glutDisplayFunc(callback)`.
    fn glutDisplayFunc(callback: Option<Display>) {
        if !glut(|g| g.window.is_some()) {
            no_window("glutDisplayFunc");
        }
        glut(|g| g.display = callback);
    }
    /// `glutReshapeFunc(callback)`.
    fn glutReshapeFunc(callback: Option<Reshape>) {
        glut(|g| g.reshape = callback);
    }
    /// `glutKeyboardFunc(callback)`: the key's character and the mouse position.
    fn glutKeyboardFunc(callback: Option<Keyboard>) {
        glut(|g| g.keyboard = callback);
    }
    /// `glutSpecialFunc(callback)`: GLUT_KEY_* and the mouse position.
    fn glutSpecialFunc(callback: Option<Special>) {
        glut(|g| g.special = callback);
    }
    /// `glutKeyboardUpFunc(callback)`: the character a released key typed.
    fn glutKeyboardUpFunc(callback: Option<Keyboard>) {
        glut(|g| g.keyboard_up = callback);
    }
    /// `glutSpecialUpFunc(callback)`: a special key released.
    fn glutSpecialUpFunc(callback: Option<Special>) {
        glut(|g| g.special_up = callback);
    }
    /// `glutMouseFunc(callback)`: button (GLUT_LEFT_BUTTON, _MIDDLE_, _RIGHT_), state
    /// (GLUT_DOWN, GLUT_UP) and position, polled once per pass of the main loop.
    fn glutMouseFunc(callback: Option<Mouse>) {
        glut(|g| g.mouse = callback);
    }
    /// `glutMotionFunc(callback)`: the pointer moved with a button down.
    fn glutMotionFunc(callback: Option<Motion>) {
        glut(|g| g.motion = callback);
    }
    /// `glutPassiveMotionFunc(callback)`: the pointer moved with no button down.
    fn glutPassiveMotionFunc(callback: Option<Motion>) {
        glut(|g| g.passive_motion = callback);
    }
    /// `glutCloseFunc(callback)`: called when the user closes the window.
    fn glutCloseFunc(callback: Option<Display>) {
        glut(|g| g.close = callback);
    }
    /// `glutWMCloseFunc(callback)`: freeglut's older name of `glutCloseFunc`.
    fn glutWMCloseFunc(callback: Option<Display>) {
        glut(|g| g.close = callback);
    }
    /// `glutGetModifiers()`: GLUT_ACTIVE_SHIFT, _CTRL, _ALT held, inside the keyboard,
    /// special and mouse callbacks (0 elsewhere, where freeglut warns).
    fn glutGetModifiers() -> c_int {
        glut(|g| g.modifiers)
    }
    /// `glutSetWindow(window)`: window 1 is the only one, and always current.
    fn glutSetWindow(window: c_int) {
        let _ = window;
    }
    /// `glutPostWindowRedisplay(window)`: [`glutPostRedisplay`] for window 1.
    fn glutPostWindowRedisplay(window: c_int) {
        if window == 1 {
            glutPostRedisplay();
        }
    }
    /// `glutIdleFunc(callback)`: called on each pass of the main loop; null removes it.
    fn glutIdleFunc(callback: Option<Display>) {
        glut(|g| g.idle = callback);
    }
    /// `glutVisibilityFunc(callback)`: told GLUT_VISIBLE once the window is shown.
    fn glutVisibilityFunc(callback: Option<Visibility>) {
        glut(|g| g.visibility = callback);
    }
    /// `glutTimerFunc(ms, callback, value)`: `callback(value)` once, `ms` from now.
    fn glutTimerFunc(ms: c_uint, callback: Option<Timer>, value: c_int) {
        if let Some(f) = callback {
            glut(|g| {
                g.timer_serial += 1;
                let due = Instant::now() + Duration::from_millis(u64::from(ms));
                g.timers.push((due, g.timer_serial, f, value));
            });
        }
    }
    /// `glutPostRedisplay()`: the display callback runs on the next pass.
    fn glutPostRedisplay() {
        let ok = glut(|g| match g.window.as_mut() {
            Some(w) => {
                w.redisplay = true;
                true
            }
            None => false,
        });
        if !ok {
            no_window("glutPostRedisplay");
        }
    }
    /// `glutSwapBuffers()`: the frame is shown (freeglut flushes first; a
    /// single-buffered window shows it through that flush).
    fn glutSwapBuffers() {
        with_gl(|gl| gl.flush());
        let double = glut(|g| g.display_mode & GLUT_DOUBLE != 0);
        if double {
            show_frame();
        } else {
            flushed();
        }
    }
    /// `glutMainLoop()`: see the module doc; exits with status 0 when it ends, unless
    /// GLUT_ACTION_ON_WINDOW_CLOSE says to return.
    fn glutMainLoop() {
        if !glut(|g| g.window.is_some()) {
            no_window("glutMainLoop");
        }
        main_loop();
        if glut(|g| g.action_on_close) == GLUT_ACTION_EXIT {
            std::process::exit(0);
        }
    }
    /// `glutMainLoopEvent()`: one pass of the main loop without the idle callback.
    fn glutMainLoopEvent() {
        main_loop_event();
    }
    /// `glutLeaveMainLoop()`: the main loop ends after this pass.
    fn glutLeaveMainLoop() {
        glut(|g| g.running = false);
    }
    /// `glutSetOption(what, value)`: GLUT_ACTION_ON_WINDOW_CLOSE (GLUT_ACTION_EXIT,
    /// GLUT_ACTION_GLUTMAINLOOP_RETURNS, GLUT_ACTION_CONTINUE_EXECUTION); other options
    /// are ignored.
    fn glutSetOption(what: c_uint, value: c_int) {
        if what as c_int == GLUT_ACTION_ON_WINDOW_CLOSE {
            glut(|g| g.action_on_close = value);
        }
    }
    /// `glutGet(what)`: the window's position, size and buffers, the initial settings,
    /// GLUT_ELAPSED_TIME (milliseconds since `glutInit`), GLUT_ACTION_ON_WINDOW_CLOSE,
    /// GLUT_SCREEN_WIDTH/HEIGHT (the window's size off-screen); -1 for others.
    fn glutGet(what: c_uint) -> c_int {
        glut(|g| {
            let (w, h) = g.window.as_ref().map_or((0, 0), |w| (w.width as c_int, w.height as c_int));
            match what {
                0x0064 | 0x0065 => 0,                       // GLUT_WINDOW_X, _Y
                0x0066 => w,                                // GLUT_WINDOW_WIDTH
                0x0067 => h,                                // GLUT_WINDOW_HEIGHT
                0x0068 => 32,                               // GLUT_WINDOW_BUFFER_SIZE
                0x0069 => 8,                                // GLUT_WINDOW_STENCIL_SIZE
                0x006A => 24,                               // GLUT_WINDOW_DEPTH_SIZE
                0x006B..=0x006E => 8,                       // GLUT_WINDOW_RED.._ALPHA_SIZE
                0x006F..=0x0072 => 0,                       // accumulation sizes
                0x0073 => c_int::from(g.display_mode & GLUT_DOUBLE != 0), // GLUT_WINDOW_DOUBLEBUFFER
                0x0074 => 1,                                // GLUT_WINDOW_RGBA
                0x0075 | 0x0076 => 0,                       // parent, children
                0x0078 | 0x0079 => 0,                       // samples, stereo
                0x00C8 => w.max(g.init_size.0),             // GLUT_SCREEN_WIDTH
                0x00C9 => h.max(g.init_size.1),             // GLUT_SCREEN_HEIGHT
                0x01F4 => g.init_position.0,
                0x01F5 => g.init_position.1,
                0x01F6 => g.init_size.0,
                0x01F7 => g.init_size.1,
                0x01F8 => g.display_mode as c_int,          // GLUT_INIT_DISPLAY_MODE
                0x01F9 => g.action_on_close,
                0x0190 => 1,                                // GLUT_DISPLAY_MODE_POSSIBLE
                0x02BC => g.start.elapsed().as_millis().min(c_int::MAX as u128) as c_int,
                _ => -1,
            }
        })
    }
    /// `glutSolidTeapot(size)`: freeglut 3's teapot.
    fn glutSolidTeapot(size: f64) {
        with_current(|c| {
            solid(c, |gl| gl.glut_solid_teapot(size));
            c.refresh_enabled();
        });
    }
    /// `glutSolidSphere(radius, slices, stacks)`.
    fn glutSolidSphere(radius: f64, slices: c_int, stacks: c_int) {
        with_current(|c| {
            solid(c, |gl| gl.glut_solid_sphere(radius, slices, stacks));
            c.refresh_enabled();
        });
    }
    /// `glutSolidTorus(inner, outer, sides, rings)`.
    fn glutSolidTorus(inner: f64, outer: f64, sides: c_int, rings: c_int) {
        with_current(|c| {
            solid(c, |gl| gl.glut_solid_torus(inner, outer, sides, rings));
            c.refresh_enabled();
        });
    }
    /// `glutSolidCube(size)`.
    fn glutSolidCube(size: f64) {
        with_current(|c| {
            solid(c, |gl| gl.glut_solid_cube(size));
            c.refresh_enabled();
        });
    }
    /// `glutWireSphere(radius, slices, stacks)`: freeglut 3's line strips and loops.
    fn glutWireSphere(radius: f64, slices: c_int, stacks: c_int) {
        with_current(|c| {
            wire::sphere(&mut c.gl, radius, slices, stacks);
            c.refresh_enabled();
        });
    }
    /// `glutWireCone(base, height, slices, stacks)`.
    fn glutWireCone(base: f64, height: f64, slices: c_int, stacks: c_int) {
        with_current(|c| {
            wire::cone(&mut c.gl, base, height, slices, stacks);
            c.refresh_enabled();
        });
    }
    /// `glutWireTorus(inner, outer, sides, rings)`.
    fn glutWireTorus(inner: f64, outer: f64, sides: c_int, rings: c_int) {
        with_current(|c| {
            wire::torus(&mut c.gl, inner, outer, sides, rings);
            c.refresh_enabled();
        });
    }
    /// `glutWireCube(size)`.
    fn glutWireCube(size: f64) {
        with_current(|c| {
            wire::cube(&mut c.gl, size);
            c.refresh_enabled();
        });
    }
    /// `glutWireTeapot(size)`: freeglut 3's 10 x 10 samples per patch.
    fn glutWireTeapot(size: f64) {
        with_current(|c| {
            wire::teapot(&mut c.gl, size);
            c.refresh_enabled();
        });
    }
    /// `glutSolidCone(base, height, slices, stacks)`.
    fn glutSolidCone(base: f64, height: f64, slices: c_int, stacks: c_int) {
        with_current(|c| {
            solid(c, |gl| gl.glut_solid_cone(base, height, slices, stacks));
            c.refresh_enabled();
        });
    }
    /// `glutSolidCylinder(radius, height, slices, stacks)`: closed, from z = 0 to `height`.
    fn glutSolidCylinder(radius: f64, height: f64, slices: c_int, stacks: c_int) {
        with_current(|c| {
            solid(c, |gl| gl.glut_solid_cylinder(radius, height, slices, stacks));
            c.refresh_enabled();
        });
    }
    /// `glutWireCylinder(radius, height, slices, stacks)`.
    fn glutWireCylinder(radius: f64, height: f64, slices: c_int, stacks: c_int) {
        with_current(|c| {
            wire::cylinder(&mut c.gl, radius, height, slices, stacks);
            c.refresh_enabled();
        });
    }
    /// `glutSolidTetrahedron()`: corners on the unit sphere, per-face normals.
    fn glutSolidTetrahedron() {
        with_current(|c| {
            solid(c, |gl| gl.glut_solid_tetrahedron());
            c.refresh_enabled();
        });
    }
    /// `glutWireTetrahedron()`.
    fn glutWireTetrahedron() {
        with_current(|c| {
            wire::tetrahedron(&mut c.gl);
            c.refresh_enabled();
        });
    }
    /// `glutSolidOctahedron()`.
    fn glutSolidOctahedron() {
        with_current(|c| {
            solid(c, |gl| gl.glut_solid_octahedron());
            c.refresh_enabled();
        });
    }
    /// `glutWireOctahedron()`.
    fn glutWireOctahedron() {
        with_current(|c| {
            wire::octahedron(&mut c.gl);
            c.refresh_enabled();
        });
    }
    /// `glutSolidDodecahedron()`: round the cube `(+-1, +-1, +-1)`.
    fn glutSolidDodecahedron() {
        with_current(|c| {
            solid(c, |gl| gl.glut_solid_dodecahedron());
            c.refresh_enabled();
        });
    }
    /// `glutWireDodecahedron()`.
    fn glutWireDodecahedron() {
        with_current(|c| {
            wire::dodecahedron(&mut c.gl);
            c.refresh_enabled();
        });
    }
    /// `glutSolidIcosahedron()`.
    fn glutSolidIcosahedron() {
        with_current(|c| {
            solid(c, |gl| gl.glut_solid_icosahedron());
            c.refresh_enabled();
        });
    }
    /// `glutWireIcosahedron()`.
    fn glutWireIcosahedron() {
        with_current(|c| {
            wire::icosahedron(&mut c.gl);
            c.refresh_enabled();
        });
    }
    /// `glutSolidRhombicDodecahedron()`.
    fn glutSolidRhombicDodecahedron() {
        with_current(|c| {
            solid(c, |gl| gl.glut_solid_rhombic_dodecahedron());
            c.refresh_enabled();
        });
    }
    /// `glutWireRhombicDodecahedron()`.
    fn glutWireRhombicDodecahedron() {
        with_current(|c| {
            wire::rhombic_dodecahedron(&mut c.gl);
            c.refresh_enabled();
        });
    }
    /// `glutSolidSierpinskiSponge(num_levels, offset, scale)`: `offset` is 3 doubles; a
    /// null `offset` draws nothing (freeglut would read through it).
    fn glutSolidSierpinskiSponge(num_levels: c_int, offset: *const f64, scale: f64) {
        if let Some(offset) = three_doubles(offset) {
            with_current(|c| {
                solid(c, |gl| gl.glut_solid_sierpinski_sponge(num_levels, offset, scale));
                c.refresh_enabled();
            });
        }
    }
    /// `glutWireSierpinskiSponge(num_levels, offset, scale)`: as the solid one.
    fn glutWireSierpinskiSponge(num_levels: c_int, offset: *const f64, scale: f64) {
        if let Some(offset) = three_doubles(offset) {
            with_current(|c| {
                wire::sierpinski_sponge(&mut c.gl, num_levels, offset, scale);
                c.refresh_enabled();
            });
        }
    }
}

/// freeglut's font handles are the addresses of these (`GLUT_BITMAP_HELVETICA_18` is
/// `&glutBitmapHelvetica18`); they must exist for programs that name a font to load.
/// The text calls themselves are only named.
macro_rules! fonts {
    ($($name:ident)*) => {
        $(
            #[unsafe(no_mangle)]
            #[allow(non_upper_case_globals)]
            static $name: [usize; 1] = [0];
        )*
    };
}
fonts! {
    glutStrokeRoman glutStrokeMonoRoman glutBitmap9By15 glutBitmap8By13
    glutBitmapTimesRoman10 glutBitmapTimesRoman24 glutBitmapHelvetica10
    glutBitmapHelvetica12 glutBitmapHelvetica18
}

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
