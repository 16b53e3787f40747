//! Unit tests of the recorder's tables and literals.

use super::*;

/// Every constant of consts.rs but illume's own is in the reverse table, once.
#[test]
fn the_table_names_every_constant() {
    let source = include_str!("../consts.rs");
    let declared: Vec<&str> = source
        .lines()
        .filter_map(|l| l.trim().strip_prefix("pub const "))
        .filter_map(|l| l.split(':').next())
        .filter(|n| !n.starts_with("ILLUME_"))
        .collect();
    assert!(declared.len() > 100, "{} constants parsed", declared.len());
    for name in &declared {
        let c = format!("GL_{name}");
        assert_eq!(
            NAMES.iter().filter(|(_, n)| *n == c).count(),
            1,
            "{c} is missing from the recorder's table (or twice in it)"
        );
    }
    assert_eq!(NAMES.len(), declared.len());
    // Above 1, a value has one name (glClear's bits aside, which `clear_bits` names),
    // so the reverse table is a function.
    let enums = || {
        NAMES
            .iter()
            .filter(|(v, n)| *v > 1 && !n.ends_with("_BUFFER_BIT"))
    };
    for (v, n) in enums() {
        let same: Vec<_> = enums().filter(|(w, _)| w == v).collect();
        assert_eq!(same.len(), 1, "{n}: {same:?}");
    }
}

#[test]
fn names_depend_on_the_parameter_for_0_and_1() {
    assert_eq!(enum_name(0, Kind::Primitive), "GL_POINTS");
    assert_eq!(enum_name(9, Kind::Primitive), "GL_POLYGON");
    assert_eq!(enum_name(0, Kind::Factor), "GL_ZERO");
    assert_eq!(enum_name(1, Kind::Factor), "GL_ONE");
    assert_eq!(enum_name(0x0302, Kind::Factor), "GL_SRC_ALPHA");
    assert_eq!(enum_name(0, Kind::Any), "0");
    assert_eq!(enum_name(LIGHT0 + 3, Kind::Any), "GL_LIGHT3");
    assert_eq!(enum_name(0x1234, Kind::Any), "0x1234");
    assert_eq!(enum_name(ILLUME_PHONG, Kind::Any), "0x7E110001");
    assert_eq!(
        clear_bits(COLOR_BUFFER_BIT | DEPTH_BUFFER_BIT),
        "GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT"
    );
    assert_eq!(clear_bits(0), "0x0");
    assert_eq!(
        clear_bits(STENCIL_BUFFER_BIT | 0x8000_0000),
        "GL_STENCIL_BUFFER_BIT | 0x80000000"
    );
}

#[test]
fn primitives_past_the_arrays_are_dropped_in_gl_order() {
    assert_eq!(
        crate::arrays::primitives_within(TRIANGLES, &[0, 1, 2, 3, 9, 4], 5),
        [(TRIANGLES, vec![0, 1, 2])]
    );
    assert_eq!(
        crate::arrays::primitives_within(TRIANGLE_STRIP, &[0, 1, 2, 3, 9], 5),
        [(TRIANGLES, vec![0, 1, 2, 2, 1, 3])]
    );
    assert_eq!(
        crate::arrays::primitives_within(LINE_LOOP, &[0, 1, 9], 5),
        [(LINES, vec![0, 1])]
    );
    assert_eq!(crate::arrays::primitives_within(POLYGON, &[0, 1, 9], 5), []);
    assert_eq!(
        crate::arrays::primitives_within(QUADS, &[0, 1, 2, 3], 5),
        [(QUADS, vec![0, 1, 2, 3])]
    );
}
