//! The X11 window of a GLUT program run with `DISPLAY` set, through `minifb` (the
//! project's one window crate; its X11 backend loads libX11 at run time, so the
//! library needs no X11 packages to build or to run off-screen).
//!
//! The window shows each swapped (or, single-buffered, flushed) frame at 1:1 and
//! reports keys the way freeglut does: text keys as their character to the keyboard
//! callback, function, arrow, page, home, end, insert and modifier keys as GLUT's
//! special keys (down and up); the keyboard-up callback hears the character a key typed. Mouse buttons and motion are polled once per pass of the
//! main loop (minifb reports no mouse events): a press and release within one pass
//! (10 ms without an idle callback) are not seen.

use std::sync::{Arc, Mutex};

use minifb::{Key, MouseButton, MouseMode, Scale, Window, WindowOptions};

/// What the program's callbacks hear of the window.
pub(crate) enum Event {
    /// A character (`glutKeyboardFunc`): the byte and the mouse position.
    Key(u8, i32, i32),
    /// A character's key released (`glutKeyboardUpFunc`).
    KeyUp(u8, i32, i32),
    /// A special key (`glutSpecialFunc`): GLUT's code and the mouse position.
    Special(i32, i32, i32),
    /// A special key released (`glutSpecialUpFunc`).
    SpecialUp(i32, i32, i32),
    /// A button (`glutMouseFunc`): GLUT_LEFT_BUTTON (0), GLUT_MIDDLE_BUTTON (1) or
    /// GLUT_RIGHT_BUTTON (2), GLUT_DOWN (0) or GLUT_UP (1), the position.
    Mouse(i32, i32, i32, i32),
    /// The pointer moved with a button down (`glutMotionFunc`).
    Motion(i32, i32),
    /// The pointer moved with no button down (`glutPassiveMotionFunc`).
    PassiveMotion(i32, i32),
}

/// What minifb's input callback heard, in the order of X11's events.
enum Input {
    /// Text.
    Char(u32),
    /// A key went down (also each auto-repeat).
    Down(Key),
    /// A key went up.
    Up(Key),
}

/// The inputs since the last poll (minifb's input callback, called for every event, so
/// that a press and its release within one poll are both seen).
struct Typed(Arc<Mutex<Vec<Input>>>);

impl minifb::InputCallback for Typed {
    fn add_char(&mut self, c: u32) {
        self.0
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .push(Input::Char(c));
    }

    fn set_key_state(&mut self, key: Key, down: bool) {
        let input = if down {
            Input::Down(key)
        } else {
            Input::Up(key)
        };
        self.0.lock().unwrap_or_else(|e| e.into_inner()).push(input);
    }
}

/// An open window.
pub(crate) struct Native {
    window: Window,
    typed: Arc<Mutex<Vec<Input>>>,
    buffer: Vec<u32>,
    width: usize,
    height: usize,
    buttons: [bool; 3],
    pointer: Option<(i32, i32)>,
    /// The character each key (minifb's `Key` as an index) typed when it went down.
    typed_by: Vec<Option<u8>>,
}

/// GLUT's code of a special key (freeglut 3: GLUT_KEY_F1.., GLUT_KEY_LEFT.., and the
/// modifiers GLUT_KEY_SHIFT_L..).
fn special(key: Key) -> Option<i32> {
    Some(match key {
        Key::F1 => 1,
        Key::F2 => 2,
        Key::F3 => 3,
        Key::F4 => 4,
        Key::F5 => 5,
        Key::F6 => 6,
        Key::F7 => 7,
        Key::F8 => 8,
        Key::F9 => 9,
        Key::F10 => 10,
        Key::F11 => 11,
        Key::F12 => 12,
        Key::Left => 100,
        Key::Up => 101,
        Key::Right => 102,
        Key::Down => 103,
        Key::PageUp => 104,
        Key::PageDown => 105,
        Key::Home => 106,
        Key::End => 107,
        Key::Insert => 108,
        Key::NumLock => 0x6D,
        Key::LeftShift => 0x70,
        Key::RightShift => 0x71,
        Key::LeftCtrl => 0x72,
        Key::RightCtrl => 0x73,
        Key::LeftAlt => 0x74,
        Key::RightAlt => 0x75,
        Key::LeftSuper => 0x76,
        Key::RightSuper => 0x77,
        _ => return None,
    })
}

/// The control characters X11 gives no text for but GLUT sends to the keyboard
/// callback: Escape, Backspace, Tab, Enter, Delete.
fn control(key: Key) -> Option<u8> {
    Some(match key {
        Key::Escape => 27,
        Key::Backspace => 8,
        Key::Tab => 9,
        Key::Enter | Key::NumPadEnter => 13,
        Key::Delete => 127,
        _ => return None,
    })
}

impl Native {
    /// Opens a `width` x `height` window titled `title` at `position` (when given).
    pub(crate) fn open(
        title: &str,
        width: u32,
        height: u32,
        position: Option<(i32, i32)>,
    ) -> Result<Native, String> {
        let (w, h) = (width as usize, height as usize);
        let options = WindowOptions {
            resize: false,
            scale: Scale::X1,
            ..WindowOptions::default()
        };
        let mut window = Window::new(title, w, h, options).map_err(|e| e.to_string())?;
        window.set_target_fps(0);
        if let Some((x, y)) = position {
            window.set_position(x as isize, y as isize);
        }
        let typed = Arc::new(Mutex::new(Vec::new()));
        window.set_input_callback(Box::new(Typed(typed.clone())));
        Ok(Native {
            window,
            typed,
            buffer: vec![0; w * h],
            width: w,
            height: h,
            buttons: [false; 3],
            pointer: None,
            typed_by: vec![None; Key::Count as usize + 1],
        })
    }

    /// Shows a frame (RGBA rows, top row first), and processes the window's events.
    pub(crate) fn show(&mut self, rgba: &[[u8; 4]]) {
        for (out, [r, g, b, _]) in self.buffer.iter_mut().zip(rgba) {
            *out = (u32::from(*r) << 16) | (u32::from(*g) << 8) | u32::from(*b);
        }
        if self
            .window
            .update_with_buffer(&self.buffer, self.width, self.height)
            .is_err()
        {
            self.window.update();
        }
    }

    /// Processes the window's events (showing the last frame again: X11 keeps no copy
    /// of a window that was covered or not yet mapped); what the callbacks should hear,
    /// in order.
    pub(crate) fn poll(&mut self) -> Vec<Event> {
        if self
            .window
            .update_with_buffer(&self.buffer, self.width, self.height)
            .is_err()
        {
            self.window.update();
        }
        let (x, y) = self
            .window
            .get_mouse_pos(MouseMode::Clamp)
            .map_or((0, 0), |(x, y)| (x as i32, y as i32));
        let typed = std::mem::take(&mut *self.typed.lock().unwrap_or_else(|e| e.into_inner()));
        let mut events = Vec::new();
        // minifb reports a key press, then the text it typed: the text is remembered
        // per key, for the keyboard-up callback when the key is released.
        let mut last_down = None;
        for input in typed {
            match input {
                Input::Char(c) => {
                    if let Ok(b) = u8::try_from(c)
                        && b >= 0x20
                        && b != 0x7F
                    {
                        events.push(Event::Key(b, x, y));
                        if let Some(key) = last_down {
                            self.typed_by[key as usize] = Some(b);
                        }
                    }
                    last_down = None;
                }
                Input::Down(key) => {
                    last_down = Some(key);
                    if let Some(code) = special(key) {
                        events.push(Event::Special(code, x, y));
                    } else if let Some(b) = control(key) {
                        events.push(Event::Key(b, x, y));
                        self.typed_by[key as usize] = Some(b);
                    }
                }
                Input::Up(key) => {
                    last_down = None;
                    if let Some(code) = special(key) {
                        events.push(Event::SpecialUp(code, x, y));
                    } else if let Some(b) = self.typed_by[key as usize].take() {
                        events.push(Event::KeyUp(b, x, y));
                    }
                }
            }
        }
        let inside = self.window.get_mouse_pos(MouseMode::Discard).is_some();
        if inside && self.pointer.is_some_and(|p| p != (x, y)) {
            events.push(if self.buttons.iter().any(|&b| b) {
                Event::Motion(x, y)
            } else {
                Event::PassiveMotion(x, y)
            });
        }
        if inside {
            self.pointer = Some((x, y));
        }
        let buttons = [MouseButton::Left, MouseButton::Middle, MouseButton::Right];
        for (i, button) in buttons.into_iter().enumerate() {
            let down = self.window.get_mouse_down(button);
            if down != self.buttons[i] {
                self.buttons[i] = down;
                events.push(Event::Mouse(i as i32, i32::from(!down), x, y));
            }
        }
        events
    }

    /// GLUT_ACTIVE_SHIFT (1), GLUT_ACTIVE_CTRL (2), GLUT_ACTIVE_ALT (4) now held.
    pub(crate) fn modifiers(&self) -> i32 {
        let held = |a: Key, b: Key| self.window.is_key_down(a) || self.window.is_key_down(b);
        i32::from(held(Key::LeftShift, Key::RightShift))
            | (i32::from(held(Key::LeftCtrl, Key::RightCtrl)) << 1)
            | (i32::from(held(Key::LeftAlt, Key::RightAlt)) << 2)
    }

    /// Whether the window is still open (not closed by the user).
    pub(crate) fn is_open(&self) -> bool {
        self.window.is_open()
    }

    /// `glutSetWindowTitle`.
    pub(crate) fn set_title(&mut self, title: &str) {
        self.window.set_title(title);
    }
}
