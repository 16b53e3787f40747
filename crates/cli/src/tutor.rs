//! `illume tutor -o DIR` (and `cargo xtask tutor`): the browser lighting tutor as a static
//! site; `--serve` serves it on 127.0.0.1.
//!
//! The module is compiled from illume's sources when the page is built, so the command
//! needs them: `cargo xtask tutor` finds them in its workspace, and the installed
//! `illume tutor` in the checkout it was installed from ([`source_root`]).
//!
//! The site is four files, all referred to by relative URLs, so that it works from any
//! static host under any path and needs no network once loaded: `index.html`,
//! `tutor.css`, `tutor.js` (the page's glue, hand-written: see
//! `crates/tutor-wasm/src/lib.rs` for why not wasm-bindgen) and `tutor.wasm`
//! (illume-tutor-wasm built for `wasm32-unknown-unknown` with SIMD128, in the `tutor`
//! profile: release without debug information). The target is installed with
//! `rustup target add` when it is missing.

use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::Context as _;

/// The WebAssembly target.
pub const TARGET: &str = "wasm32-unknown-unknown";

/// The page's files other than the module: (name, contents).
pub const PAGE: [(&str, &str); 3] = [
    ("index.html", include_str!("tutor/index.html")),
    ("tutor.css", include_str!("tutor/tutor.css")),
    ("tutor.js", include_str!("tutor/tutor.js")),
];

fn cargo() -> String {
    std::env::var("CARGO").unwrap_or_else(|_| "cargo".into())
}

/// Installs the WebAssembly target with rustup when it is missing.
pub fn ensure_target() -> anyhow::Result<()> {
    let out = Command::new("rustup")
        .args(["target", "list", "--installed"])
        .output();
    let installed = match &out {
        Ok(o) if o.status.success() => String::from_utf8_lossy(&o.stdout)
            .lines()
            .any(|l| l.trim() == TARGET),
        // No rustup (a distribution's Rust): let cargo say whether the target is there.
        _ => return Ok(()),
    };
    if !installed {
        eprintln!("installing the {TARGET} target: rustup target add {TARGET}");
        let status = Command::new("rustup")
            .args(["target", "add", TARGET])
            .status()
            .context("running rustup")?;
        anyhow::ensure!(
            status.success(),
            "rustup target add {TARGET} failed: {status}"
        );
    }
    Ok(())
}

/// Builds illume-tutor-wasm and returns the path of the `.wasm` cargo wrote.
pub fn build_wasm(root: &Path) -> anyhow::Result<PathBuf> {
    ensure_target()?;
    let out = Command::new(cargo())
        .current_dir(root)
        .args([
            "build",
            "--package",
            "illume-tutor-wasm",
            "--lib",
            "--target",
            TARGET,
            "--profile",
            "tutor",
            "--message-format=json-render-diagnostics",
        ])
        .stderr(std::process::Stdio::inherit())
        .output()
        .context("running cargo build for the tutor's module")?;
    anyhow::ensure!(
        out.status.success(),
        "cargo build --target {TARGET} -p illume-tutor-wasm failed: {}",
        out.status
    );
    let mut wasm = None;
    for line in String::from_utf8_lossy(&out.stdout).lines() {
        let Ok(msg) = serde_json::from_str::<serde_json::Value>(line) else {
            continue;
        };
        if msg["reason"] == "compiler-artifact"
            && msg["target"]["name"] == "illume_tutor_wasm"
            && let Some(files) = msg["filenames"].as_array()
        {
            wasm = files
                .iter()
                .filter_map(|f| f.as_str())
                .find(|f| f.ends_with(".wasm"))
                .map(PathBuf::from)
                .or(wasm);
        }
    }
    wasm.context("cargo did not report the tutor's .wasm")
}

/// Builds the site into `out_dir` and returns the path of its `index.html`.
pub fn build(root: &Path, out_dir: &Path) -> anyhow::Result<PathBuf> {
    let wasm = build_wasm(root)?;
    std::fs::create_dir_all(out_dir).with_context(|| format!("creating {}", out_dir.display()))?;
    for (name, text) in PAGE {
        let path = out_dir.join(name);
        std::fs::write(&path, text).with_context(|| format!("writing {}", path.display()))?;
    }
    let dest = out_dir.join("tutor.wasm");
    std::fs::copy(&wasm, &dest)
        .with_context(|| format!("copying {} to {}", wasm.display(), dest.display()))?;
    Ok(out_dir.join("index.html"))
}

/// The content type of a site file.
fn content_type(path: &Path) -> &'static str {
    match path.extension().and_then(|e| e.to_str()) {
        Some("html") => "text/html; charset=utf-8",
        Some("js") => "text/javascript; charset=utf-8",
        Some("css") => "text/css; charset=utf-8",
        Some("wasm") => "application/wasm",
        Some("toml") => "application/toml",
        _ => "application/octet-stream",
    }
}

/// A static server of `dir` on 127.0.0.1 (`port` 0: any free one).
pub struct Server {
    server: std::sync::Arc<tiny_http::Server>,
    /// The address the site is at, `http://127.0.0.1:PORT/`.
    pub url: String,
    thread: Option<std::thread::JoinHandle<()>>,
}

impl Server {
    /// Starts serving `dir` on a thread of its own.
    pub fn start(dir: &Path, port: u16) -> anyhow::Result<Server> {
        let server = tiny_http::Server::http(("127.0.0.1", port))
            .map_err(|e| anyhow::anyhow!("listening on 127.0.0.1:{port}: {e}"))?;
        let port = server
            .server_addr()
            .to_ip()
            .map(|a| a.port())
            .context("the server's address")?;
        let server = std::sync::Arc::new(server);
        let dir = dir
            .canonicalize()
            .with_context(|| format!("{}", dir.display()))?;
        let s = server.clone();
        let thread = std::thread::spawn(move || {
            for request in s.incoming_requests() {
                let response = respond(&dir, request.url());
                let _ = request.respond(response);
            }
        });
        Ok(Server {
            server,
            url: format!("http://127.0.0.1:{port}/"),
            thread: Some(thread),
        })
    }

    /// Serves until the process is stopped.
    pub fn wait(mut self) {
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        self.server.unblock();
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

/// The response to a GET of `url` (path and query): a file directly in `dir`, or 404.
fn respond(dir: &Path, url: &str) -> tiny_http::Response<std::io::Cursor<Vec<u8>>> {
    let path = url.split(['?', '#']).next().unwrap_or("/");
    let name = path.trim_start_matches('/');
    let name = if name.is_empty() { "index.html" } else { name };
    // Only the site's own files: no subdirectories, no `..`.
    let file = (!name.contains(['/', '\\']) && name != ".." && name != ".")
        .then(|| dir.join(name))
        .and_then(|p| std::fs::read(&p).ok().map(|b| (p, b)));
    match file {
        Some((p, bytes)) => {
            let header = tiny_http::Header::from_bytes("Content-Type", content_type(&p))
                .expect("a valid header");
            tiny_http::Response::from_data(bytes).with_header(header)
        }
        None => tiny_http::Response::from_data(b"not found\n".to_vec()).with_status_code(404),
    }
}

/// The illume checkout this crate was built from (`cargo install --path crates/cli`
/// builds it in place), which `illume tutor` compiles the page's module from; an error
/// naming it when it is gone or is not an illume workspace.
pub fn source_root() -> anyhow::Result<PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let manifest = root.join("crates/tutor-wasm/Cargo.toml");
    anyhow::ensure!(
        manifest.is_file(),
        "illume tutor compiles the page from the illume sources it was installed from, but \
         {} is not there any more; run it from a checkout with `cargo xtask tutor`, or \
         reinstall with `cargo install --path crates/cli`",
        manifest.display()
    );
    Ok(root.canonicalize().unwrap_or(root))
}

/// The `tutor` task: builds the site from the sources in `root` into `out_dir`, prints
/// its `index.html`, and with `serve` serves it on 127.0.0.1 until stopped.
pub fn run(root: &Path, out_dir: &Path, serve: bool, port: u16) -> anyhow::Result<()> {
    let index = build(root, out_dir)?;
    println!("{}", index.display());
    if serve {
        let server = Server::start(out_dir, port)?;
        println!("serving {} at {}", out_dir.display(), server.url);
        server.wait();
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_sources_are_found_from_this_checkout() {
        let root = super::source_root().expect("built from a checkout");
        assert!(root.join("crates/tutor-wasm/src/lib.rs").is_file());
    }

    #[test]
    fn the_page_names_only_relative_urls() {
        for (name, text) in super::PAGE {
            for attr in ["src=\"/", "href=\"/", "http://", "https://"] {
                assert!(!text.contains(attr), "{name} has {attr}");
            }
        }
    }
}
