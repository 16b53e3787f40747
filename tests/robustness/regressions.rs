//! Inputs found by the fuzz targets in `fuzz/` (and hard inputs written by hand), each fed
//! to the same checks as the target that found it.

use std::path::Path;

use illume::math::Vec4;
use illume::raster::reference::draw;
use illume::raster::{DrawState, Framebuffer, Vertex};

/// The `scene` fuzz target's check: `Ok`, or an error located inside the text.
fn scene(text: &str) {
    let file = Path::new("/nonexistent-illume-fuzz/fuzz.toml");
    match illume::scene::parse(text, file) {
        Ok(s) => assert!(s.objects.iter().all(|o| o.mesh.check().is_ok())),
        Err(e) => {
            let lines = text.split('\n').count();
            assert!(e.line >= 1 && e.line as usize <= lines, "{}", e.message);
            assert!(e.column >= 1, "{}", e.message);
        }
    }
}

/// The `obj` fuzz target's check: a well-formed mesh, or an error at a line of the text.
fn obj(text: &str) -> Result<(), String> {
    match illume::mesh::obj::parse(text) {
        Ok(m) => {
            assert!(m.check().is_ok());
            Ok(())
        }
        Err(e) => {
            assert!(e.line >= 1 && e.line <= text.lines().count().max(1));
            Err(e.to_string())
        }
    }
}

/// Draws one triangle with every state the `raster` target reaches; fragments must stay
/// inside with a finite depth.
fn raster(w: u32, h: u32, clip: [[f32; 4]; 3]) {
    let verts: Vec<Vertex<f32>> = clip
        .iter()
        .map(|c| Vertex {
            clip: Vec4::from_array(*c),
            varying: 1.0,
        })
        .collect();
    let mut fb = Framebuffer::new(w, h);
    draw(
        &mut fb,
        &DrawState::default(),
        &verts,
        &[[0, 1, 2], [2, 1, 0]],
        |f| {
            assert!(f.x < w && f.y < h && f.z.is_finite());
            Vec4::splat(f.varying)
        },
    );
}

#[test]
fn hard_scene_texts() {
    for text in [
        "",
        "\u{feff}",
        "[output]\nwidth = 1e400\n",
        "[[object]]\nmesh = { obj = \"\" }\n",
        "[[object]]\nmesh = { obj = \"/dev/zero\" }\n",
        "[camera]\neye = [1e38, 1e38, 1e38]\ncenter = [-1e38, -1e38, -1e38]\n",
        "[[object]]\nmesh = { shape = \"sphere\", slices = 4294967295 }\n",
        "a = 1\n\r\n\u{2028}",
    ] {
        scene(text);
    }
}

#[test]
fn hard_obj_texts() {
    assert!(obj("v 0 0 0\\").is_err());
    assert!(obj("f -9223372036854775808 1 2\n").is_err());
    assert!(obj("v 3.4e38 0 0\nv -3.4e38 0 0\nv 0 3.4e38 0\nf 1 2 3\n").is_ok());
    assert!(obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/ 2 3\n").is_err());
}

#[test]
fn hard_triangles() {
    raster(
        1,
        1,
        [
            [f32::MAX, f32::MAX, 0.0, f32::MIN_POSITIVE],
            [0.0, 0.0, 0.0, 1.0],
            [f32::MIN, 0.0, 0.0, 1.0],
        ],
    );
    raster(
        64,
        1,
        [
            [1e-45, 0.0, 2.0, 1e-45],
            [1.0, 1.0, -2.0, 1.0],
            [-1.0, 1.0, 0.0, 1.0],
        ],
    );
}

/// The `raster` fuzz target's own check (the same file the fuzz target compiles).
#[path = "../../fuzz/fuzz_targets/raster_input.rs"]
mod raster_input;

fn raster_bytes(data: &[u8]) {
    raster_input::check(data);
}

fn unhex(chunks: &[&str]) -> Vec<u8> {
    let hex: String = chunks.concat();
    (0..hex.len())
        .step_by(2)
        .map(|i| u8::from_str_radix(&hex[i..i + 2], 16).expect("hex"))
        .collect()
}

/// Found by `fuzz/run.sh` (raster, 120 s, ~3.2M executions): finite clip coordinates near
/// f32::MAX (z = 3.4e38 at w = 48.7; w = 3.4e38) gave fragments a NaN depth, which
/// depth24 turns into 0, the nearest depth, so the fragment passes every GL_LESS test.
/// It passes on the committed rasterizer (depth planes in f64) and fails on the
/// work-in-progress f32 depth planes.
#[test]
fn fuzz_raster_nan_depth_from_huge_finite_coordinates() {
    raster_bytes(&unhex(&[
        "9c0d05ffffff00006045eeff2900000000f5dfffe0fc00000000000000004242",
        "08ff9c0dcbff0b0000104500ff29000000000b2024424242424242428d8dd68d",
        "ff800000067e0000000000fc6b6b6b7e00056b7f7f7f0000004242424242427f",
        "7f42a64242426242428d8dde1f1f262626262626262626262626262626262626",
        "262626262626036b6b6b917f7f7f7f7f7f7f7f7f7f7f7f7f7f037f7f7f7f6b6b",
        "3d6b6b6bd76b6b6b6b033d",
    ]));
}
