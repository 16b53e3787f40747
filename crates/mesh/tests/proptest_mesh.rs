//! Properties: the OBJ parser never panics and its meshes are well formed;
//! shapes are total over their parameters.

use illume_mesh::{cube, obj, plane, sphere, teapot, torus};
use proptest::prelude::*;

/// OBJ-looking lines: statements, numbers (also hostile ones) and references.
fn obj_line() -> impl Strategy<Value = String> {
    let num = prop_oneof![
        Just("0".to_owned()),
        Just("-1.5".to_owned()),
        Just("1e38".to_owned()),
        Just("1e39".to_owned()),
        Just("nan".to_owned()),
        Just("inf".to_owned()),
        Just("x".to_owned()),
        (-10.0f32..10.0).prop_map(|x| x.to_string()),
    ];
    let idx = prop_oneof![
        (-6i64..8).prop_map(|i| i.to_string()),
        Just("99999999999999999999".to_owned()),
        Just("-9223372036854775808".to_owned()),
        Just(String::new()),
    ];
    let reference =
        (idx.clone(), idx.clone(), idx, 0usize..4).prop_map(|(a, b, c, form)| match form {
            0 => a,
            1 => format!("{a}/{b}"),
            2 => format!("{a}//{c}"),
            _ => format!("{a}/{b}/{c}"),
        });
    prop_oneof![
        prop::collection::vec(num.clone(), 0..8).prop_map(|n| format!("v {}", n.join(" "))),
        prop::collection::vec(num.clone(), 0..5).prop_map(|n| format!("vn {}", n.join(" "))),
        prop::collection::vec(num, 0..5).prop_map(|n| format!("vt {}", n.join(" "))),
        prop::collection::vec(reference, 0..7).prop_map(|r| format!("f {}", r.join(" "))),
        Just("# comment \\".to_owned()),
        Just("g x".to_owned()),
        Just("v 1 2 \\".to_owned()),
        ".{0,20}",
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 512, ..ProptestConfig::default() })]

    #[test]
    fn arbitrary_text_never_panics(text in ".{0,400}") {
        let _ = obj::parse(&text);
    }

    #[test]
    fn arbitrary_bytes_never_panic(bytes in prop::collection::vec(any::<u8>(), 0..400)) {
        let text = String::from_utf8_lossy(&bytes);
        let _ = obj::parse(&text);
    }

    #[test]
    fn obj_like_text_parses_to_valid_meshes_or_names_a_line(
        lines in prop::collection::vec(obj_line(), 0..30),
        crlf in any::<bool>(),
    ) {
        let text = lines.join(if crlf { "\r\n" } else { "\n" });
        match obj::parse(&text) {
            Ok(m) => {
                prop_assert_eq!(m.check(), Ok(()));
                prop_assert!(!m.triangles.is_empty());
            }
            Err(e) => {
                prop_assert!(e.line >= 1 && e.line <= lines.len().max(1), "{} for {} lines", e, lines.len());
                prop_assert!(!e.message.is_empty());
            }
        }
    }

    #[test]
    fn shapes_are_total(
        size in prop_oneof![Just(0.0f32), Just(1e-30), Just(1e30), Just(f32::NAN), -10.0f32..10.0],
        a in 0u32..24,
        b in 0u32..24,
    ) {
        for m in [sphere(size, a, b), plane(size, a), torus(size, 1.0, a, b), cube(size)] {
            prop_assert_eq!(m.normals.len(), m.positions.len());
            prop_assert!(m.triangles.iter().flatten().all(|&i| (i as usize) < m.positions.len()));
            let flat = m.with_face_normals();
            prop_assert_eq!(flat.triangles.len(), m.triangles.len());
        }
        let pot = teapot(size, a.min(6));
        prop_assert!(pot.triangles.iter().flatten().all(|&i| (i as usize) < pot.positions.len()));
    }

    #[test]
    fn finite_shapes_check(size in 0.01f32..100.0, a in 2u32..40, b in 2u32..40) {
        prop_assert_eq!(sphere(size, a, b).check(), Ok(()));
        prop_assert_eq!(plane(size, a).check(), Ok(()));
        prop_assert_eq!(torus(size * 0.25, size, a, b).check(), Ok(()));
        prop_assert_eq!(cube(size).check(), Ok(()));
    }
}
