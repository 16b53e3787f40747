//! Hard OBJ input: extreme indices and numbers, odd line structure, and a huge file, each
//! parsed without panic into a well-formed mesh or an error at the right line.

use illume_mesh::obj::parse;

fn err_at(text: &str, line: usize, needle: &str) {
    let e = parse(text).unwrap_err();
    assert_eq!(e.line, line, "{e}");
    assert!(e.message.contains(needle), "{e}");
}

const TRI: &str = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

#[test]
fn extreme_indices() {
    err_at(
        &format!("{TRI}f 1 2 -9223372036854775808\n"),
        4,
        "out of range",
    );
    err_at(
        &format!("{TRI}f 1 2 9223372036854775807\n"),
        4,
        "out of range",
    );
    err_at(
        &format!("{TRI}f 1 2 9223372036854775808\n"),
        4,
        "not an integer",
    );
    err_at(&format!("{TRI}f 1 2 +3x\n"), 4, "not an integer");
    err_at(&format!("{TRI}f 1 2 3.0\n"), 4, "not an integer");
    err_at(
        &format!("{TRI}f 1/1 2 3\n"),
        4,
        "texture coordinate index 1 is out of range",
    );
    err_at(&format!("{TRI}f 1/// 2 3\n"), 4, "malformed face reference");
    err_at(&format!("{TRI}f / 2 3\n"), 4, "malformed face reference");
}

#[test]
fn extreme_numbers() {
    // The largest finite coordinates parse; their triangle's normal is zero, not NaN.
    let m =
        parse("v 3.4028235e38 0 0\nv -3.4028235e38 0 0\nv 0 3.4028235e38 0\nf 1 2 3\n").unwrap();
    assert!(m.check().is_ok());
    assert!(m.normals.iter().all(|n| n.is_finite()));
    // Denormals and signed zeros are numbers.
    let m = parse("v 1e-45 -0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
    assert!(m.check().is_ok());
    err_at("v 0 0 0\nv 1e39 0 0\n", 2, "is not finite");
    err_at("v 0 0 0\nv -infinity 0 0\n", 2, "is not finite");
    err_at("v 0 0 0\nv 0x10 0 0\n", 2, "is not a number");
    err_at("v 0 0 0\nv 1,5 0 0\n", 2, "is not a number");
}

#[test]
fn odd_line_structure() {
    // CRLF endings, a continuation, a comment, a face split over lines.
    let m = parse("v 0 0 0\r\nv 1 0 0\r\nv 0 1 0 # third\r\nf 1 \\\r\n 2 3\r\n").unwrap();
    assert_eq!(m.triangles.len(), 1);
    // A continuation at the very end of the text still ends the statement.
    let m = parse(&format!("{TRI}f 1 2 3 \\")).unwrap();
    assert_eq!(m.triangles.len(), 1);
    // A NUL byte or other control characters are not numbers.
    err_at("v 0 0 \u{0}\n", 1, "is not a number");
    // Only comments and blank lines: no faces, at the last line.
    err_at("\n\n\n# x\n", 4, "no faces");
}

#[test]
fn a_polygon_with_thousands_of_vertices_becomes_a_fan() {
    let n = 5000;
    let mut s = String::new();
    for i in 0..n {
        let a = i as f64 / n as f64 * std::f64::consts::TAU;
        s.push_str(&format!("v {} {} 0\n", a.cos(), a.sin()));
    }
    s.push('f');
    for i in 1..=n {
        s.push_str(&format!(" {i}"));
    }
    let m = parse(&s).unwrap();
    assert_eq!(m.triangles.len(), n - 2);
    assert!(m.check().is_ok());
}

#[test]
fn two_million_triangles_parse_in_bounded_time() {
    // A 1000 x 1000 grid of quads with shared normals (welded): 2M triangles.
    let n = 1000usize;
    let mut s = String::with_capacity(48 * (n + 1) * (n + 1));
    for j in 0..=n {
        for i in 0..=n {
            s.push_str(&format!("v {i} {j} 0\n"));
        }
    }
    s.push_str("vn 0 0 1\n");
    let at = |i: usize, j: usize| j * (n + 1) + i + 1;
    for j in 0..n {
        for i in 0..n {
            s.push_str(&format!(
                "f {}//1 {}//1 {}//1 {}//1\n",
                at(i, j),
                at(i + 1, j),
                at(i + 1, j + 1),
                at(i, j + 1)
            ));
        }
    }
    let start = std::time::Instant::now();
    let m = parse(&s).unwrap();
    let took = start.elapsed();
    assert_eq!(m.triangles.len(), 2 * n * n);
    assert_eq!(m.positions.len(), (n + 1) * (n + 1));
    assert!(m.check().is_ok());
    assert!(took.as_secs() < 60, "parsing took {took:?}");
}
