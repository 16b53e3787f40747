//! The classic table of named materials.
//!
//! Source: the values of Mark J. Kilgard's `teapots.c` demo (Silicon Graphics, 1994), as
//! tabulated at <http://devernay.free.fr/cours/opengl/materials.html> (shininess given
//! there as a fraction of 128, multiplied out here), and pewter from McReynolds and
//! Blythe, "Advanced Graphics Programming Techniques Using OpenGL" (SIGGRAPH 1999
//! course notes, section 10.8, table 7). Alpha is 1 throughout; emission is black.

use crate::state::MaterialState;

/// One row: name, ambient, diffuse, specular (RGB), shininess as a fraction of 128.
type Row = (&'static str, [f32; 3], [f32; 3], [f32; 3], f32);

// The digits as published (some have more than an f32 holds).
#[allow(clippy::excessive_precision)]
const TABLE: [Row; 25] = [
    (
        "emerald",
        [0.0215, 0.1745, 0.0215],
        [0.07568, 0.61424, 0.07568],
        [0.633, 0.727811, 0.633],
        0.6,
    ),
    (
        "jade",
        [0.135, 0.2225, 0.1575],
        [0.54, 0.89, 0.63],
        [0.316228, 0.316228, 0.316228],
        0.1,
    ),
    (
        "obsidian",
        [0.05375, 0.05, 0.06625],
        [0.18275, 0.17, 0.22525],
        [0.332741, 0.328634, 0.346435],
        0.3,
    ),
    (
        "pearl",
        [0.25, 0.20725, 0.20725],
        [1.0, 0.829, 0.829],
        [0.296648, 0.296648, 0.296648],
        0.088,
    ),
    (
        "ruby",
        [0.1745, 0.01175, 0.01175],
        [0.61424, 0.04136, 0.04136],
        [0.727811, 0.626959, 0.626959],
        0.6,
    ),
    (
        "turquoise",
        [0.1, 0.18725, 0.1745],
        [0.396, 0.74151, 0.69102],
        [0.297254, 0.30829, 0.306678],
        0.1,
    ),
    (
        "brass",
        [0.329412, 0.223529, 0.027451],
        [0.780392, 0.568627, 0.113725],
        [0.992157, 0.941176, 0.807843],
        0.21794872,
    ),
    (
        "bronze",
        [0.2125, 0.1275, 0.054],
        [0.714, 0.4284, 0.18144],
        [0.393548, 0.271906, 0.166721],
        0.2,
    ),
    (
        "chrome",
        [0.25, 0.25, 0.25],
        [0.4, 0.4, 0.4],
        [0.774597, 0.774597, 0.774597],
        0.6,
    ),
    (
        "copper",
        [0.19125, 0.0735, 0.0225],
        [0.7038, 0.27048, 0.0828],
        [0.256777, 0.137622, 0.086014],
        0.1,
    ),
    (
        "gold",
        [0.24725, 0.1995, 0.0745],
        [0.75164, 0.60648, 0.22648],
        [0.628281, 0.555802, 0.366065],
        0.4,
    ),
    (
        "silver",
        [0.19225, 0.19225, 0.19225],
        [0.50754, 0.50754, 0.50754],
        [0.508273, 0.508273, 0.508273],
        0.4,
    ),
    (
        "pewter",
        [0.105882, 0.058824, 0.113725],
        [0.427451, 0.470588, 0.541176],
        [0.333333, 0.333333, 0.521569],
        9.84615 / 128.0,
    ),
    (
        "black plastic",
        [0.0, 0.0, 0.0],
        [0.01, 0.01, 0.01],
        [0.5, 0.5, 0.5],
        0.25,
    ),
    (
        "cyan plastic",
        [0.0, 0.1, 0.06],
        [0.0, 0.50980392, 0.50980392],
        [0.50196078, 0.50196078, 0.50196078],
        0.25,
    ),
    (
        "green plastic",
        [0.0, 0.0, 0.0],
        [0.1, 0.35, 0.1],
        [0.45, 0.55, 0.45],
        0.25,
    ),
    (
        "red plastic",
        [0.0, 0.0, 0.0],
        [0.5, 0.0, 0.0],
        [0.7, 0.6, 0.6],
        0.25,
    ),
    (
        "white plastic",
        [0.0, 0.0, 0.0],
        [0.55, 0.55, 0.55],
        [0.7, 0.7, 0.7],
        0.25,
    ),
    (
        "yellow plastic",
        [0.0, 0.0, 0.0],
        [0.5, 0.5, 0.0],
        [0.6, 0.6, 0.5],
        0.25,
    ),
    (
        "black rubber",
        [0.02, 0.02, 0.02],
        [0.01, 0.01, 0.01],
        [0.4, 0.4, 0.4],
        0.078125,
    ),
    (
        "cyan rubber",
        [0.0, 0.05, 0.05],
        [0.4, 0.5, 0.5],
        [0.04, 0.7, 0.7],
        0.078125,
    ),
    (
        "green rubber",
        [0.0, 0.05, 0.0],
        [0.4, 0.5, 0.4],
        [0.04, 0.7, 0.04],
        0.078125,
    ),
    (
        "red rubber",
        [0.05, 0.0, 0.0],
        [0.5, 0.4, 0.4],
        [0.7, 0.04, 0.04],
        0.078125,
    ),
    (
        "white rubber",
        [0.05, 0.05, 0.05],
        [0.5, 0.5, 0.5],
        [0.7, 0.7, 0.7],
        0.078125,
    ),
    (
        "yellow rubber",
        [0.05, 0.05, 0.0],
        [0.5, 0.5, 0.4],
        [0.7, 0.7, 0.04],
        0.078125,
    ),
];

/// The names of the presets, in the table's order.
pub fn names() -> impl Iterator<Item = &'static str> {
    TABLE.iter().map(|r| r.0)
}

/// The preset `name` as a material: the table's colours with alpha 1, shininess
/// `128 * fraction`.
pub fn material(name: &str) -> Option<MaterialState> {
    let &(_, a, d, s, shininess) = TABLE.iter().find(|r| r.0 == name)?;
    let rgba = |c: [f32; 3]| [c[0], c[1], c[2], 1.0];
    Some(MaterialState {
        ambient: rgba(a),
        diffuse: rgba(d),
        specular: rgba(s),
        emission: [0.0, 0.0, 0.0, 1.0],
        shininess: shininess * 128.0,
    })
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_table_has_the_classic_names_and_gl_ranges() {
        for name in [
            "brass",
            "bronze",
            "chrome",
            "copper",
            "gold",
            "silver",
            "pewter",
            "emerald",
            "jade",
            "obsidian",
            "pearl",
            "ruby",
            "turquoise",
            "red plastic",
            "black rubber",
        ] {
            let m = super::material(name).unwrap_or_else(|| panic!("{name}"));
            assert!((0.0..=128.0).contains(&m.shininess), "{name}");
        }
        assert_eq!(super::material("gold").map(|m| m.shininess), Some(51.2));
        assert_eq!(super::names().count(), 25);
    }
}
