//! OBJ parsing: every accepted form, every error with its line, a cube round trip.

use illume_math::Vec3;
use illume_mesh::obj::{ObjError, parse};
use illume_mesh::{Mesh, cube};

const TRI: &str = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

fn err(text: &str) -> ObjError {
    match parse(text) {
        Ok(m) => panic!("expected an error for {text:?}, got {m:?}"),
        Err(e) => e,
    }
}

fn assert_err(text: &str, line: usize, needle: &str) {
    let e = err(text);
    assert_eq!(e.line, line, "{text:?}: {e}");
    assert!(
        e.message.contains(needle),
        "{text:?}: `{}` lacks `{needle}`",
        e.message
    );
}

#[test]
fn plain_face_gets_geometric_normal() {
    let m = parse(&format!("{TRI}f 1 2 3\n")).unwrap();
    assert_eq!(m.positions, vec![Vec3::ZERO, Vec3::X, Vec3::Y]);
    assert_eq!(m.normals, vec![Vec3::Z; 3]);
    assert_eq!(m.triangles, vec![[0, 1, 2]]);
    // Clockwise order gives the opposite normal.
    let m = parse(&format!("{TRI}f 1 3 2\n")).unwrap();
    assert_eq!(m.normals, vec![Vec3::NEG_Z; 3]);
}

#[test]
fn every_reference_form() {
    let base = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1\nvt 1 1 0\nvn 0 0 2\nvn 0 0 -1\n";
    // v/vt: no normals -> geometric normal, unwelded.
    let m = parse(&format!("{base}f 1/1 2/2 3/3\n")).unwrap();
    assert_eq!((m.positions.len(), m.normals[0]), (3, Vec3::Z));
    // v//vn and v/vt/vn: welded by (v, vn), normals kept as written (not normalised).
    let m = parse(&format!("{base}f 1//1 2//1 3//1\nf 1/1/1 3/3/1 4/2/1\n")).unwrap();
    assert_eq!(m.positions.len(), 4);
    assert_eq!(m.normals, vec![Vec3::new(0.0, 0.0, 2.0); 4]);
    assert_eq!(m.triangles, vec![[0, 1, 2], [0, 2, 3]]);
    // The same position with another normal is another vertex.
    let m = parse(&format!("{base}f 1//1 2//1 3//1\nf 1//2 3//2 2//2\n")).unwrap();
    assert_eq!(m.positions.len(), 6);
    // Negative (relative) indices: -1 is the latest defined.
    let m = parse(&format!("{base}f -4//-2 -3//-2 -2//-2\n")).unwrap();
    assert_eq!(
        m.positions,
        vec![Vec3::ZERO, Vec3::X, Vec3::new(1.0, 1.0, 0.0)]
    );
    let m = parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 5 5 5\nf -4 -3 -1\n").unwrap();
    assert_eq!(m.positions[5], Vec3::splat(5.0));
}

#[test]
fn polygons_become_fans() {
    let quad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv -1 1 0\n";
    let m = parse(&format!("{quad}vn 0 0 1\nf 1//1 2//1 3//1 4//1 5//1\n")).unwrap();
    assert_eq!(m.triangles, vec![[0, 1, 2], [0, 2, 3], [0, 3, 4]]);
    // Without normals each fan triangle has its own three vertices.
    let m = parse(&format!("{quad}f 1 2 3 4\n")).unwrap();
    assert_eq!(m.triangles, vec![[0, 1, 2], [3, 4, 5]]);
    assert_eq!(
        m.positions[3..6],
        [Vec3::ZERO, Vec3::new(1.0, 1.0, 0.0), Vec3::Y]
    );
}

#[test]
fn tolerated_syntax() {
    let text = "# a comment\r\n\r\n  o thing\r\nmtllib a.mtl\r\ng group\r\ns 1\r\nusemtl red\r\n\
                v 0 0 0 1.0 # w is ignored\r\nv 1 0 0 0.5 0.5 0.5\r\nv 0 1 \\\r\n 0\r\n\
                l 1 2\r\np 1\r\nvp 0.5\r\ncstype bezier\r\n\tf 1 2 3\r\n";
    let m = parse(text).unwrap();
    assert_eq!(m.triangles.len(), 1);
    assert_eq!(m.positions[2], Vec3::Y);
    // No trailing newline, exponents, signs.
    let m = parse("v 0 0 0\nv 1e0 0 0\nv -0 +1.0 0\nf 1 2 3").unwrap();
    assert_eq!(m.positions[1], Vec3::X);
}

#[test]
fn errors_name_their_line() {
    assert_err("", 1, "no faces");
    assert_err("# nothing\nv 0 0 0\n", 2, "no faces");
    assert_err(&format!("{TRI}f 0 1 2\n"), 4, "index 0");
    assert_err(&format!("{TRI}f 1 2 4\n"), 4, "out of range");
    assert_err(&format!("{TRI}f 1 2 -4\n"), 4, "out of range");
    assert_err(
        &format!("{TRI}f 1 2 99999999999999999999999\n"),
        4,
        "not an integer",
    );
    assert_err(&format!("{TRI}f 1 2 x\n"), 4, "not an integer");
    assert_err(&format!("{TRI}f 1 2\n"), 4, "at least 3");
    assert_err(&format!("{TRI}f\n"), 4, "at least 3");
    assert_err(
        &format!("{TRI}f 1//1 2//1 3//1\n"),
        4,
        "normal index 1 is out of range",
    );
    assert_err(
        &format!("{TRI}f 1/1 2 3\n"),
        4,
        "texture coordinate index 1",
    );
    assert_err(&format!("{TRI}vn 0 0 1\nf 1//1 2 3\n"), 5, "mixes");
    assert_err(&format!("{TRI}f 1/ 2 3\n"), 4, "malformed");
    assert_err(
        &format!("{TRI}vn 0 0 1\nf 1// 2 3\n"),
        5,
        "empty normal index",
    );
    assert_err(&format!("{TRI}f 1/1/1/1 2 3\n"), 4, "malformed");
    assert_err(&format!("{TRI}f /1 2 3\n"), 4, "malformed");
    assert_err("v 0 0\n", 1, "needs 3");
    assert_err("v 0 0 0 1 2\n", 1, "found 5");
    assert_err("v\n", 1, "needs 3");
    assert_err("v 0 zero 0\n", 1, "not a number");
    assert_err("v 0 0 0\nv 0 NaN 0\n", 2, "not finite");
    assert_err("v 0 inf 0\n", 1, "not finite");
    assert_err("v 0 1e39 0\n", 1, "not finite");
    assert_err("v 0 0 0 nan\n", 1, "not finite");
    assert_err("vn 0 0\n", 1, "needs 3");
    assert_err("vn 0 0 1 1\n", 1, "needs 3");
    assert_err("vn 0 x 1\n", 1, "not a number");
    assert_err("vt\n", 1, "1 to 3");
    assert_err("vt 0 0 0 0\n", 1, "1 to 3");
    assert_err("vt 0 a\n", 1, "not a number");
    // Line numbers count CRLF lines and name the first line of a continued statement.
    assert_err(
        "v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\n\r\nf 1 2 \\\r\n 5\r\n",
        5,
        "out of range",
    );
    // Later lines are not read after an error.
    let e = err(&format!("{TRI}f 1 2 9\nf 0 0 0\n"));
    assert_eq!(
        e.to_string(),
        "line 4: vertex index 9 is out of range (3 defined so far)"
    );
}

#[test]
fn degenerate_face_is_kept_with_zero_normal() {
    let m = parse("v 0 0 0\nv 1 1 1\nv 2 2 2\nf 1 2 3\n").unwrap();
    assert_eq!(m.triangles.len(), 1);
    assert_eq!(m.normals, vec![Vec3::ZERO; 3]);
}

/// Writes a mesh as OBJ text with `v`, `vn` and `f v//vn`.
fn to_obj(m: &Mesh) -> String {
    let mut s = String::from("# written by the round-trip test\n");
    for p in &m.positions {
        s.push_str(&format!("v {} {} {}\n", p.x, p.y, p.z));
    }
    for n in &m.normals {
        s.push_str(&format!("vn {} {} {}\n", n.x, n.y, n.z));
    }
    for t in &m.triangles {
        let [a, b, c] = t.map(|i| i + 1);
        s.push_str(&format!("f {a}//{a} {b}//{b} {c}//{c}\n"));
    }
    s
}

#[test]
fn cube_round_trip() {
    let c = cube(1.7);
    let back = parse(&to_obj(&c)).unwrap();
    assert_eq!(back, c);
    // Without normals the cube comes back unwelded with the same face normals.
    let plain: String = to_obj(&c)
        .lines()
        .filter(|l| !l.starts_with("vn"))
        .map(|l| {
            if let Some(rest) = l.strip_prefix("f ") {
                let refs: Vec<&str> = rest
                    .split(' ')
                    .map(|r| r.split("//").next().unwrap())
                    .collect();
                format!("f {}\n", refs.join(" "))
            } else {
                format!("{l}\n")
            }
        })
        .collect();
    let flat = parse(&plain).unwrap();
    assert_eq!(flat, c.with_face_normals());
}
