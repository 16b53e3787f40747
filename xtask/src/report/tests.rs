//! The report's numbers come from running code: small renders checked against values
//! computed independently, by hand formulas.

use std::path::Path;

use super::approx::PowApprox;
use illume::raster::Framebuffer;
use illume::render::Kernel;

use super::drive::{self, Capture, PreparedScene, Shading};
use super::metrics;
use super::scenes::{SCENES, with_mesh_parameters};

fn root() -> std::path::PathBuf {
    crate::workspace_root()
}

/// A floor seen from straight above through an orthographic camera, filling the frame:
/// eye-space normal +z, a directional light from eye-space (0, 0.6, 0.8), infinite viewer,
/// so n.VP = 0.8 and n.h = 1.8 / sqrt(0.36 + 3.24) at every pixel.
const FLAT_FLOOR: &str = r#"
[output]
width = 4
height = 4

[camera]
eye = [0.0, 5.0, 0.0]
center = [0.0, 0.0, 0.0]
up = [0.0, 0.0, -1.0]
ortho = { left = -1.0, right = 1.0, bottom = -1.0, top = 1.0, near = 1.0, far = 10.0 }

[light_model]
ambient = [0.0, 0.0, 0.0, 1.0]

[[light]]
id = 0
frame = "eye"
position = [0.0, 0.6, 0.8, 0.0]

[[object]]
mesh = { shape = "plane", size = 10.0, divisions = 1 }
material = { ambient = [0.0, 0.0, 0.0, 1.0], diffuse = [0.3, 0.3, 0.3, 1.0], specular = [0.5, 0.5, 0.5, 1.0], shininess = 20.0 }
"#;

fn flat_floor() -> PreparedScene {
    let scene = illume::scene::parse(FLAT_FLOOR, Path::new("flat-floor.toml")).unwrap();
    PreparedScene::new(&scene)
}

#[test]
fn a_schlick_variant_is_off_by_the_hand_computed_constant() {
    let scene = flat_floor();
    let reference = drive::draw(&scene, &Shading::reference());
    let schlick = drive::draw(
        &scene,
        &Shading {
            pow: PowApprox::Schlick,
            ..Shading::phong()
        },
    );
    // By hand: colour = 0.3 * 0.8 + 0.5 * f, with f = x^20 (reference) or
    // x / (20 - 20x + x) (Schlick), x = n.h.
    let x = 1.8 / (0.36f64 + 3.24).sqrt();
    let exact = 0.24 + 0.5 * x.powi(20);
    let approx = 0.24 + 0.5 * x / (20.0 - 20.0 * x + x);
    let offset = (approx - exact) * 255.0;
    assert!(offset > 10.0, "a visible offset: {offset}");

    assert!(
        reference.covered.iter().all(|&c| c),
        "the floor fills the frame"
    );
    for c in &reference.color {
        for &k in c {
            assert!((k - exact).abs() < 1e-6, "reference {k} vs {exact}");
        }
    }
    let e = metrics::compare(&reference, &schlick);
    assert_eq!(e.pixels, 16);
    // f32 evaluation against the f64 hand value: agreement to 1e-3 levels.
    assert!((e.max - offset).abs() < 1e-3, "{} vs {offset}", e.max);
    assert!((e.mean - offset).abs() < 1e-3, "{} vs {offset}", e.mean);
    let psnr = 20.0 * (255.0 / offset).log10();
    assert!((e.psnr - psnr).abs() < 1e-3, "{} vs {psnr}", e.psnr);
    assert_eq!(e.within_one, 0.0);
    let rounded = ((approx * 255.0).round() - (exact * 255.0).round()).abs() as u8;
    assert_eq!(e.max_rounded, rounded);
}

#[test]
fn exact_variants_of_a_constant_floor_have_no_shading_error() {
    let scene = flat_floor();
    let reference = drive::draw(&scene, &Shading::reference());
    for interp in [
        drive::Interp::Flat,
        drive::Interp::Gouraud,
        drive::Interp::Phong,
    ] {
        let c = drive::draw(
            &scene,
            &Shading {
                interp,
                ..Shading::phong()
            },
        );
        let e = metrics::compare(&reference, &c);
        // f32 against f64 only: far below a level.
        assert!(e.max < 1e-3, "{interp:?}: {e:?}");
        assert_eq!(e.within_one, 1.0);
    }
}

fn capture(color: Vec<[f64; 3]>, covered: Vec<bool>) -> Capture {
    Capture {
        fb: Framebuffer::new(2, 2),
        color,
        covered,
    }
}

#[test]
fn metrics_of_a_2x2_image_computed_by_hand() {
    // Three covered pixels, one not (its huge difference must not count).
    let reference = capture(
        vec![
            [0.5, 0.5, 0.5],
            [0.0, 0.0, 0.0],
            [1.0, 1.0, 1.0],
            [0.2, 0.2, 0.2],
        ],
        vec![true, true, true, false],
    );
    let l = 1.0 / 255.0;
    let variant = capture(
        vec![
            [0.5 + 3.0 * l, 0.5, 0.5], // 3 levels on red
            [0.0, 0.5 * l, 0.0],       // half a level on green
            [1.0, 1.0, 1.0],           // exact
            [0.9, 0.9, 0.9],           // not covered
        ],
        vec![true, true, true, true],
    );
    let e = metrics::compare(&reference, &variant);
    assert_eq!(e.pixels, 3);
    assert!((e.max - 3.0).abs() < 1e-9);
    // 9 samples: 3 + 0.5 + zeros.
    assert!((e.mean - 3.5 / 9.0).abs() < 1e-9);
    let mse = (9.0 + 0.25) / 9.0;
    assert!((e.psnr - 10.0 * (255.0f64 * 255.0 / mse).log10()).abs() < 1e-9);
    assert!((e.within_one - 2.0 / 3.0).abs() < 1e-12);
    // Rounded: 0.5*255 = 127.5 -> 128 (half to even), +3 -> 130.5 -> 130: 2 levels;
    // green 0.5 -> 0 (half to even): 0.
    assert_eq!(e.max_rounded, 2);
}

/// The driver's exact phong (`Lighting::eval` per pixel) is the pipeline's with its exact
/// kernel, byte for byte; the default lane kernel (polynomial or by-squaring `pow`) is
/// within one level of it.
#[test]
fn our_phong_driver_draws_what_the_pipeline_draws() {
    for spec in SCENES {
        let mut scene = spec.load(&root(), spec.default_level).unwrap();
        scene.output.width = 96;
        scene.output.height = 96;
        let ours = drive::draw(&PreparedScene::new(&scene), &Shading::phong());
        let top_down = ours.fb.to_rgba8_top_down();
        let exact = illume::render::Renderer::new(illume::render::RenderOptions {
            threads: None,
            kernel: Kernel::Specialised,
        })
        .render(&scene)
        .clone();
        let theirs: Vec<u8> = exact.pixels.iter().flatten().copied().collect();
        assert!(
            top_down == theirs,
            "{}: our driver differs from the Renderer (Specialised)",
            spec.name
        );
        let lanes = illume::render::render(&scene);
        let worst = lanes
            .pixels
            .iter()
            .flatten()
            .zip(&top_down)
            .map(|(&a, &b)| a.abs_diff(b))
            .max();
        assert!(
            worst <= Some(1),
            "{}: the lane kernel is {worst:?} levels from the driver",
            spec.name
        );
    }
}

#[test]
fn every_scene_loads_at_every_level_and_the_file_is_its_default_level() {
    for spec in SCENES {
        let file = illume::scene::load(&spec.path(&root())).unwrap();
        let default = spec.load(&root(), spec.default_level).unwrap();
        assert_eq!(
            file.objects[spec.object].mesh.triangles, default.objects[spec.object].mesh.triangles,
            "{}: the file's mesh is not the default level",
            spec.name
        );
        let mut triangles = Vec::new();
        for level in 0..spec.levels.len() {
            let s = spec.load(&root(), level).unwrap();
            assert_eq!(s.output.width, 512, "{}", spec.name);
            triangles.push(s.objects[spec.object].mesh.triangles.len());
        }
        assert!(
            triangles.windows(2).all(|w| w[0] < w[1]),
            "{}: levels not coarse to fine: {triangles:?}",
            spec.name
        );
    }
}

#[test]
fn mesh_parameters_are_rewritten_and_errors_named() {
    let text = "[[object]]\nmesh = { shape = \"sphere\", slices = 8 }\n";
    let out = with_mesh_parameters(text, 0, &[("slices", 64), ("stacks", 32)]).unwrap();
    assert!(
        out.contains("slices = 64") && out.contains("stacks = 32"),
        "{out}"
    );
    let err = with_mesh_parameters(text, 1, &[("slices", 4)]).unwrap_err();
    assert!(err.to_string().contains("no such [[object]]"), "{err}");
}

#[test]
fn a_tiny_report_runs_end_to_end() {
    let out = std::env::temp_dir().join(format!("illume-report-{}", std::process::id()));
    let opts = super::Options {
        runs: 1,
        filter: Some("floor-spot".to_string()),
        size: Some(48),
        images: true,
    };
    super::run(&root(), &out, &opts).unwrap();
    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(md.contains("| floor-spot | shading | gouraud |"), "{md}");
    assert!(md.contains("## Numerical stability"));
    assert!(out.join("speed-vs-error.png").exists());
    assert!(out.join("images/floor-spot/reference.png").exists());
    std::fs::remove_dir_all(&out).unwrap();
}
