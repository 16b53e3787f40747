//! The semantics of planar projected shadows in illume's own renderer (scene-format.md,
//! "Meaning", steps 3-4): confined to the receiver, each pixel darkened at most once per
//! shadow, overlapping shadows from two lights darker, nothing cast from above a light.

use std::path::Path;

use illume::raster::blend_src_alpha;
use illume::render::{Image, render};

const BASE: &str = r#"
[output]
width = 160
height = 120
background = [0.1, 0.2, 0.3, 1.0]

[camera]
eye = [0.0, 7.0, 6.0]
center = [0.0, 0.0, 0.0]
perspective = { fovy = 45.0, near = 1.0, far = 40.0 }

[[light]]
id = 0
position = [-1.0, 5.0, 0.5, 1.0]

[[light]]
id = 1
position = [2.0, 4.0, 1.0, 1.0]
diffuse = [0.5, 0.5, 0.5, 1.0]

[[object]]
name = "floor"
mesh = { shape = "plane", size = 6.0, divisions = 4 }
material = { diffuse = [0.8, 0.8, 0.8, 1.0] }

[[object]]
name = "ball"
mesh = { shape = "sphere", radius = 0.7, slices = 24, stacks = 12 }
transform = [{ translate = [0.0, 1.2, 0.0] }]
"#;

fn render_text(text: &str) -> Image {
    let scene = illume::scene::parse(text, Path::new("shadows.toml")).expect("valid scene");
    render(&scene)
}

fn shadow(light: u8, alpha: f32) -> String {
    format!(
        "\n[[shadow]]\nreceiver = \"floor\"\nlight = {light}\ncolor = [0.0, 0.0, 0.2, {alpha}]\n"
    )
}

/// The colour a shadow fragment writes over `dst`, exactly as the rasterizer blends it.
fn over(dst: [u8; 4], alpha: f32) -> [u8; 4] {
    let src = illume::raster::rgba8(illume::math::Vec4::new(0.0, 0.0, 0.2, alpha));
    blend_src_alpha(src, dst)
}

#[test]
fn a_translucent_shadow_darkens_each_receiver_pixel_exactly_once() {
    let plain = render_text(BASE);
    let shadowed = render_text(&(BASE.to_string() + &shadow(0, 0.5)));
    let mut darkened = 0;
    for (i, (&p, &s)) in plain.pixels.iter().zip(&shadowed.pixels).enumerate() {
        if p != s {
            // The sphere's front and back faces both project onto these pixels:
            // a second darkening would give over(over(p)).
            assert_eq!(
                s,
                over(p, 0.5),
                "pixel {i}: {p:?} became {s:?}, not one blend of it"
            );
            darkened += 1;
        }
    }
    assert!(darkened > 200, "the shadow is visible: {darkened} pixels");
}

#[test]
fn shadows_stay_on_their_receiver() {
    let plain = render_text(BASE);
    let shadowed = render_text(&(BASE.to_string() + &shadow(0, 1.0)));
    let background = illume::raster::rgba8(illume::math::Vec4::new(0.1, 0.2, 0.3, 1.0));
    for (&p, &s) in plain.pixels.iter().zip(&shadowed.pixels) {
        if p == background {
            assert_eq!(s, background, "a shadow fell off the floor");
        }
    }
    let opaque = illume::raster::rgba8(illume::math::Vec4::new(0.0, 0.0, 0.2, 1.0));
    assert!(shadowed.pixels.contains(&opaque));
}

#[test]
fn two_shadows_overlap_darker_and_each_darkens_once() {
    let plain = render_text(BASE);
    let both = render_text(&(BASE.to_string() + &shadow(0, 0.4) + &shadow(1, 0.4)));
    let only0 = render_text(&(BASE.to_string() + &shadow(0, 0.4)));
    let only1 = render_text(&(BASE.to_string() + &shadow(1, 0.4)));
    let mut overlap = 0;
    for i in 0..plain.pixels.len() {
        let (p, a, b, ab) = (
            plain.pixels[i],
            only0.pixels[i],
            only1.pixels[i],
            both.pixels[i],
        );
        let in0 = a != p;
        let in1 = b != p;
        let expected = match (in0, in1) {
            (true, true) => {
                overlap += 1;
                over(over(p, 0.4), 0.4)
            }
            (true, false) => over(p, 0.4),
            (false, true) => over(p, 0.4),
            (false, false) => p,
        };
        assert_eq!(ab, expected, "pixel {i}");
    }
    assert!(overlap > 50, "the two shadows overlap: {overlap} pixels");
}

#[test]
fn a_caster_entirely_above_a_positional_light_casts_nothing() {
    let above = BASE.replace("translate = [0.0, 1.2, 0.0]", "translate = [0.0, 6.5, 0.0]");
    let plain = render_text(&above);
    let shadowed = render_text(&(above.clone() + &shadow(0, 1.0)));
    assert_eq!(
        plain.pixels, shadowed.pixels,
        "w' < 0 everywhere: GL's clipping removes it all"
    );
}

#[test]
fn a_light_in_the_receiving_plane_casts_no_shadow() {
    let text = BASE.to_string()
        + &shadow(0, 1.0).replace("light = 0", "light = 0\nplane = [1.0, 0.0, 0.0, 1.0]");
    // The plane x = -1 contains the light (-1, 5, 0.5): P.L = 0.
    assert_eq!(render_text(&text).pixels, render_text(BASE).pixels);
}

/// Receivers are drawn in file order (scene-format.md "Meaning", step 3), whatever order
/// the shadows name them in. Order decides only exact depth ties, so the second receiver
/// is the same plane as the floor (bit-identical depths): with GL_LESS the one drawn
/// first, the floor, keeps every pixel, and the red mat never shows.
#[test]
fn receivers_are_drawn_in_file_order_not_shadow_order() {
    let two_floors = BASE.replace(
        "[[object]]\nname = \"ball\"",
        "[[object]]\nname = \"mat\"\nmesh = { shape = \"plane\", size = 6.0, divisions = 4 }\n\
         material = { diffuse = [0.9, 0.1, 0.1, 1.0] }\n\n[[object]]\nname = \"ball\"",
    );
    let shadow_on = |r: &str| {
        format!(
            "\n[[shadow]]\nreceiver = \"{r}\"\nlight = 0\ncolor = [0.0, 0.0, 0.2, 0.5]\ncasters = [\"ball\"]\n"
        )
    };
    let differing = |x: &Image, y: &Image| {
        x.pixels
            .iter()
            .zip(&y.pixels)
            .filter(|(p, q)| p != q)
            .count()
    };
    let a = render_text(&(two_floors.clone() + &shadow_on("floor") + &shadow_on("mat")));
    let b = render_text(&(two_floors.clone() + &shadow_on("mat") + &shadow_on("floor")));
    assert_eq!(
        differing(&a, &b),
        0,
        "the shadows' order changed which receiver was drawn first"
    );
    let plain = render_text(BASE);
    let floor_only = render_text(&(BASE.to_string() + &shadow_on("floor")));
    assert_eq!(
        differing(&a, &floor_only),
        0,
        "the floor, drawn first, owns every tied pixel"
    );
    assert!(differing(&a, &plain) > 200, "the floor's shadow shows");
}
