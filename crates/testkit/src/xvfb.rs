//! An X server of a test's own: Xvfb on a free display, for the programs and windows
//! the C, GLUT and viewer tests open.

use std::io::BufRead;
use std::process::{Child, Command, Stdio};

/// A running `Xvfb` (by default with a 1280x1024x24 screen), killed when dropped.
///
/// Rules it keeps:
///
/// - **Its own display.** Xvfb picks a free display number itself (`-displayfd 1`: it
///   prints the number once it listens), so tests running at the same time never share
///   or race for one, as `xvfb-run -a` can; [`Display::start`] returns only after that
///   line, when the server accepts connections.
/// - **No reset** (`-noreset`): a client connecting while the server resets after its
///   last client left fails to open the display, so the server never resets.
/// - **Local only** (`-nolisten tcp`); the server's own messages are discarded.
///
/// ```no_run
/// let display = illume_testkit::xvfb::Display::start();
/// let status = std::process::Command::new("xdpyinfo")
///     .env("DISPLAY", display.name())
///     .status()
///     .unwrap();
/// assert!(status.success());
/// ```
#[derive(Debug)]
pub struct Display {
    server: Child,
    name: String,
}

impl Display {
    /// Starts the server with a 1280x1024x24 screen and waits until it accepts
    /// connections: [`Display::with_screen`]`(1280, 1024)`.
    ///
    /// # Panics
    ///
    /// As [`Display::with_screen`].
    #[must_use]
    pub fn start() -> Display {
        Display::with_screen(1280, 1024)
    }

    /// Starts the server with a `width` x `height` screen of depth 24 and waits until it
    /// accepts connections.
    ///
    /// # Panics
    ///
    /// When `Xvfb` cannot be started (not installed: Debian's `xvfb`, which `cargo xtask
    /// test` installs) or exits before printing its display number.
    #[must_use]
    pub fn with_screen(width: u32, height: u32) -> Display {
        let screen = format!("{width}x{height}x24");
        let mut server = Command::new("Xvfb")
            .args([
                "-displayfd",
                "1",
                "-noreset",
                "-screen",
                "0",
                &screen,
                "-nolisten",
                "tcp",
            ])
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .expect("Xvfb runs (apt-get install xvfb; cargo xtask test installs it)");
        let mut number = String::new();
        let read = std::io::BufReader::new(server.stdout.take().expect("Xvfb's stdout"))
            .read_line(&mut number);
        let number = number.trim();
        if read.is_err() || number.is_empty() || !number.bytes().all(|b| b.is_ascii_digit()) {
            let _ = server.kill();
            let _ = server.wait();
            panic!("Xvfb did not print its display number (read {number:?}: {read:?})");
        }
        Display {
            name: format!(":{number}"),
            server,
        }
    }

    /// The display's name for `DISPLAY`: `":N"`.
    #[must_use]
    pub fn name(&self) -> &str {
        &self.name
    }
}

impl Drop for Display {
    /// Kills the server and reaps it.
    fn drop(&mut self) {
        let _ = self.server.kill();
        let _ = self.server.wait();
    }
}
