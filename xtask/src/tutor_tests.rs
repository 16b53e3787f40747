//! The tutor end to end: the site built, served on 127.0.0.1 and driven in Debian's
//! headless Chromium by playwright-core (installed with npm into a cache directory when
//! missing); its frames compared with illume's native frames of the scene files it
//! exports, byte for byte, and its C program compiled with gcc.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

/// The playwright-core release the test drives Chromium with.
const PLAYWRIGHT_CORE: &str = "1.65.2";

fn root() -> PathBuf {
    crate::workspace_root()
}

fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root().join("target"))
}

/// playwright-core in `$ILLUME_NPM_CACHE` (default `~/.cache/illume/npm`), installed by
/// npm when it is not there; returns the package's directory.
pub fn playwright_core() -> anyhow::Result<PathBuf> {
    let cache = std::env::var_os("ILLUME_NPM_CACHE")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".cache/illume/npm")))
        .unwrap_or_else(|| target_dir().join("npm"));
    let prefix = cache.join(format!("playwright-core-{PLAYWRIGHT_CORE}"));
    let package = prefix.join("node_modules/playwright-core");
    if !package.join("package.json").exists() {
        std::fs::create_dir_all(&prefix)?;
        let status = Command::new("npm")
            .args([
                "install",
                "--no-audit",
                "--no-fund",
                "--no-save",
                "--prefix",
            ])
            .arg(&prefix)
            .arg(format!("playwright-core@{PLAYWRIGHT_CORE}"))
            .status()?;
        anyhow::ensure!(
            status.success(),
            "npm install playwright-core failed: {status}"
        );
    }
    Ok(package)
}

/// The states checked for exactness besides the one the UI made: each a list of
/// commands after a reset. Between them they cover the lane `pow` by squaring and by
/// polynomial (whole and fractional shininess and spot exponents), every shade model,
/// face normals, both viewers, two-sided lighting, each light frame, the blended shadow,
/// a rotation and field of view that are not round, and every model and tessellation.
fn states() -> serde_json::Value {
    serde_json::json!({
        "gouraud": [],
        "phong-spot": [
            {"cmd": "option", "name": "shading", "value": "phong"},
            {"cmd": "set", "param": "l0.spot_cutoff", "value": 25},
            {"cmd": "set", "param": "l0.spot_exponent", "value": 7},
            {"cmd": "set", "param": "mat.shininess", "value": 37}
        ],
        "flat-torus-shadow": [
            {"cmd": "option", "name": "model", "value": "torus"},
            {"cmd": "option", "name": "shading", "value": "flat"},
            {"cmd": "option", "name": "shadow", "value": "on"},
            {"cmd": "option", "name": "frame", "value": "object"},
            {"cmd": "set", "param": "rotate", "value": 38},
            {"cmd": "set", "param": "floor.divisions", "value": 3}
        ],
        "sphere-local-two-sided": [
            {"cmd": "option", "name": "model", "value": "sphere"},
            {"cmd": "set", "param": "tess.0", "value": 9},
            {"cmd": "set", "param": "tess.1", "value": 5},
            {"cmd": "option", "name": "viewer", "value": "local"},
            {"cmd": "option", "name": "two_side", "value": "on"},
            {"cmd": "option", "name": "preset", "value": "brass"},
            {"cmd": "set", "param": "fovy", "value": 37}
        ],
        "cube-face-eye-lights": [
            {"cmd": "option", "name": "model", "value": "cube"},
            {"cmd": "option", "name": "normals", "value": "face"},
            {"cmd": "option", "name": "frame", "value": "eye"},
            {"cmd": "option", "name": "light", "value": "2 on"},
            {"cmd": "set", "param": "l2.diffuse.0", "value": 0.7},
            {"cmd": "set", "param": "l2.position.3", "value": 0},
            {"cmd": "set", "param": "l0.attenuation.1", "value": 0.3},
            {"cmd": "orbit", "azimuth": 33, "elevation": 17}
        ],
        "phong-floor-pearl": [
            {"cmd": "option", "name": "shading", "value": "phong"},
            {"cmd": "option", "name": "floor", "value": "on"},
            {"cmd": "option", "name": "preset", "value": "pearl"},
            {"cmd": "set", "param": "l0.spot_cutoff", "value": 40},
            {"cmd": "set", "param": "l0.spot_exponent", "value": 2.5},
            {"cmd": "set", "param": "tess.0", "value": 3}
        ]
    })
}

fn read_rgba(path: &Path) -> Vec<u8> {
    std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// `(index, page, native)` of the first differing pixel, if any.
fn first_difference(page: &[u8], native: &[u8]) -> Option<(usize, [u8; 4], [u8; 4])> {
    page.chunks(4)
        .zip(native.chunks(4))
        .enumerate()
        .find(|(_, (a, b))| a != b)
        .map(|(i, (a, b))| (i, [a[0], a[1], a[2], a[3]], [b[0], b[1], b[2], b[3]]))
}

#[test]
fn the_page_in_chromium_draws_what_render_draws_and_exports_a_c_program() {
    let out = target_dir().join("tutor-e2e");
    let _ = std::fs::remove_dir_all(&out);
    let site = out.join("site");
    illume_cli::tutor::build(&root(), &site).expect("the site builds");
    let chromium =
        crate::gallery::find_chromium().expect("chromium (cargo xtask test installs it)");
    let playwright = playwright_core().expect("playwright-core");
    let catalogue: Vec<(String, PathBuf, String)> =
        illume::scene::catalogue(&root().join("examples"))
            .expect("the catalogue")
            .into_iter()
            .map(|e| {
                let text = std::fs::read_to_string(&e.path).expect("reads");
                (e.name, e.path, text)
            })
            .filter(|(_, _, text)| !text.contains("obj =") && !text.contains("obj="))
            .collect();
    assert!(catalogue.len() >= 40, "{} scenes", catalogue.len());
    let catalogue_json = out.join("catalogue.json");
    std::fs::create_dir_all(&out).expect("mkdir");
    std::fs::write(
        &catalogue_json,
        serde_json::Value::Array(
            catalogue
                .iter()
                .map(|(name, _, text)| serde_json::json!({"name": name, "text": text}))
                .collect(),
        )
        .to_string(),
    )
    .expect("writes the catalogue");
    let server = illume_cli::tutor::Server::start(&site, 0).expect("the server starts");
    let mut child = Command::new("node")
        .arg(root().join("xtask/src/tutor_e2e.cjs"))
        .arg(&server.url)
        .arg(&chromium)
        .arg(&out)
        .env("PLAYWRIGHT_CORE", &playwright)
        .env("TUTOR_STATES", states().to_string())
        .env("TUTOR_CATALOGUE", &catalogue_json)
        .spawn()
        .expect("node runs");
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().expect("waiting for node") {
            break status;
        }
        if start.elapsed() > Duration::from_secs(300) {
            let _ = child.kill();
            panic!("the Chromium run did not finish in 300 s");
        }
        std::thread::sleep(Duration::from_millis(100));
    };
    drop(server);
    assert!(status.success(), "the Chromium run failed: {status}");
    let results: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(out.join("results.json")).expect("results.json"),
    )
    .expect("results.json is JSON");
    eprintln!("{results:#}");

    assert_eq!(
        results["console"],
        serde_json::json!([]),
        "no console error or warning"
    );
    for request in results["requests"].as_array().expect("requests") {
        let url = request.as_str().unwrap_or_default();
        assert!(
            url.starts_with("http://127.0.0.1:") || url.starts_with("blob:"),
            "the page fetched {url}: nothing but its own files"
        );
    }
    let checks = &results["checks"];
    assert_eq!(checks["drag_changes_picture"], true, "dragging a number");
    assert_ne!(
        checks["shininess_after_drag"], "40.0",
        "the shininess moved"
    );
    assert_eq!(checks["phong_changes_picture"], true, "toggling Phong");
    assert_eq!(checks["orbit_changes_picture"], true, "orbiting");
    assert_eq!(checks["reset_changes_picture"], true, "Reset");
    assert_eq!(
        checks["dropped_file_restores_picture"], true,
        "dropping the exported scene file on the page"
    );
    assert!(
        results["help"]
            .as_str()
            .unwrap_or_default()
            .contains("GL_SHININESS"),
        "the help line names the parameter under the mouse"
    );
    assert!(
        checks["probe"].as_str().unwrap_or_default().contains("n.l"),
        "the vectors under the mouse: {}",
        checks["probe"]
    );

    // Exactness: every frame the page drew is `render`'s of the exported scene file.
    let names = results["states"].as_array().expect("states");
    assert_eq!(names.len(), 1 + states().as_object().map_or(0, |o| o.len()));
    for name in names {
        let name = name.as_str().unwrap_or_default();
        let toml_path = out.join(format!("state-{name}.toml"));
        let scene = crate::render::load_scene(&toml_path, None, None).expect("the export loads");
        let native = illume::render::render(&scene).pixels.concat();
        let frame = read_rgba(&out.join(format!("frame-{name}.rgba")));
        assert_eq!(frame.len(), native.len(), "{name}: the frame's size");
        if let Some((i, a, b)) = first_difference(&frame, &native) {
            panic!(
                "{name}: pixel {} of the wasm frame is {a:?}, natively {b:?}",
                i
            );
        }
        // The canvas shows the frame's colours, opaque as a GL window.
        let canvas = read_rgba(&out.join(format!("canvas-{name}.rgba")));
        let opaque: Vec<u8> = native
            .chunks(4)
            .flat_map(|p| [p[0], p[1], p[2], 255])
            .collect();
        if let Some((i, a, b)) = first_difference(&canvas, &opaque) {
            panic!("{name}: canvas pixel {i} is {a:?}, the frame's {b:?}");
        }
    }

    // Every catalogue scene without OBJ files, drawn by the wasm build in the page through
    // illume_render and through draw_scene on illume_gl's Context: the same bytes as
    // natively (SIMD128 lanes against AVX-512 or SSE2 ones).
    let drawn = results["catalogue"].as_array().expect("catalogue results");
    assert_eq!(drawn.len(), catalogue.len());
    for ((name, path, _), r) in catalogue.iter().zip(drawn) {
        assert!(r.get("error").is_none(), "{name}: {}", r["error"]);
        let scene = crate::render::load_scene(path, None, None).expect("loads");
        let native = illume::render::render(&scene).pixels.concat();
        for suffix in ["", "-gl"] {
            let frame = read_rgba(&out.join(format!("scene-{name}{suffix}.rgba")));
            if let Some((i, a, b)) = first_difference(&frame, &native) {
                panic!("{name}{suffix}: pixel {i} of the wasm frame is {a:?}, natively {b:?}");
            }
        }
    }

    // The exported C program compiles.
    let exe = out.join("tutor");
    let gcc = Command::new("gcc")
        .args(["-Wall", "-O0", "-o"])
        .arg(&exe)
        .arg(out.join("tutor.c"))
        .args(["-lglut", "-lGLU", "-lGL", "-lm"])
        .output()
        .expect("gcc runs");
    assert!(
        gcc.status.success(),
        "gcc: {}",
        String::from_utf8_lossy(&gcc.stderr)
    );
    assert!(exe.exists());
}

#[test]
fn the_server_serves_the_site_files_and_nothing_else() {
    let dir = target_dir().join("tutor-serve-test");
    std::fs::create_dir_all(&dir).expect("mkdir");
    std::fs::write(dir.join("index.html"), "<p>hi</p>").expect("write");
    let server = illume_cli::tutor::Server::start(&dir, 0).expect("starts");
    let get = |path: &str| {
        use std::io::{Read, Write};
        let addr = server
            .url
            .trim_start_matches("http://")
            .trim_end_matches('/');
        let mut s = std::net::TcpStream::connect(addr).expect("connects");
        write!(s, "GET {path} HTTP/1.0\r\nHost: x\r\n\r\n").expect("writes");
        let mut reply = String::new();
        s.read_to_string(&mut reply).expect("reads");
        reply
    };
    let index = get("/");
    assert!(
        index.starts_with("HTTP/1.") && index.contains(" 200 "),
        "{index}"
    );
    assert!(
        index.contains("text/html") && index.ends_with("<p>hi</p>"),
        "{index}"
    );
    assert!(get("/../Cargo.toml").contains(" 404 "));
    assert!(get("/missing.js").contains(" 404 "));
}
