//! GLU's quadrics (`illume_gl::quadric`) and freeglut's wire shapes (`illume_gl::wire`):
//! the primitives they issue (read from the recorder's C text), where their vertices
//! lie, and what they cover on illume's context. (Their pictures are compared with the
//! real libGLU and freeglut on Mesa by illume-capi's C programs.)

use illume_gl::quadric::{self, GLU_FLAT, GLU_INSIDE, Quadric};
use illume_gl::{wire, *};

/// The C text of `f`'s calls.
fn recorded(f: impl FnOnce(&mut Recorder)) -> String {
    let mut gl = Recorder::new(8, 8);
    f(&mut gl);
    gl.calls().to_string()
}

/// Every `glVertex3f(x, y, z)` of recorded text.
fn vertices(text: &str) -> Vec<[f32; 3]> {
    text.lines()
        .filter_map(|l| l.trim().strip_prefix("glVertex3f("))
        .map(|args| {
            let v: Vec<f32> = args
                .trim_end_matches(");")
                .split(", ")
                .map(|a| a.trim_end_matches('f').parse().unwrap())
                .collect();
            [v[0], v[1], v[2]]
        })
        .collect()
}

fn count(text: &str, call: &str) -> usize {
    text.matches(call).count()
}

#[test]
fn sphere_is_two_fans_and_quad_strips_on_the_sphere() {
    let text = recorded(|gl| quadric::sphere(gl, &Quadric::default(), 2.0, 12, 6));
    assert_eq!(count(&text, "glBegin(GL_TRIANGLE_FAN)"), 2);
    assert_eq!(count(&text, "glBegin(GL_QUAD_STRIP)"), 4);
    let v = vertices(&text);
    // Two fans of 1 + 13 vertices, four strips of 2 * 13.
    assert_eq!(v.len(), 2 * 14 + 4 * 26);
    for p in &v {
        let r = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
        assert!((r - 2.0).abs() < 1e-5, "{p:?} is {r} from the centre");
    }
    assert_eq!(v[0], [0.0, 0.0, 2.0], "the +z pole first, as GLU");
    // With texture coordinates GLU draws the poles as strips too.
    let textured = Quadric {
        texture: true,
        ..Quadric::default()
    };
    let text = recorded(|gl| quadric::sphere(gl, &textured, 2.0, 12, 6));
    assert_eq!(count(&text, "glBegin(GL_TRIANGLE_FAN)"), 0);
    assert_eq!(count(&text, "glBegin(GL_QUAD_STRIP)"), 6);
}

#[test]
fn cylinder_and_disk_vertices_lie_within_their_radii() {
    let text = recorded(|gl| quadric::cylinder(gl, &Quadric::default(), 1.0, 0.5, 3.0, 10, 3));
    assert_eq!(count(&text, "glBegin(GL_QUAD_STRIP)"), 3);
    for p in vertices(&text) {
        let r = (p[0] * p[0] + p[1] * p[1]).sqrt();
        let expected = 1.0 - 0.5 * p[2] / 3.0;
        assert!((r - expected).abs() < 1e-5, "{p:?}");
        assert!((0.0..=3.0).contains(&p[2]));
    }
    let text = recorded(|gl| quadric::disk(gl, &Quadric::default(), 0.0, 1.0, 10, 3));
    assert_eq!(
        count(&text, "glBegin(GL_TRIANGLE_FAN)"),
        1,
        "inner radius 0: a fan"
    );
    assert_eq!(count(&text, "glBegin(GL_QUAD_STRIP)"), 2);
    let text =
        recorded(|gl| quadric::partial_disk(gl, &Quadric::default(), 0.5, 1.0, 10, 2, 0.0, 90.0));
    assert_eq!(count(&text, "glBegin(GL_QUAD_STRIP)"), 2);
    for p in vertices(&text) {
        let r = (p[0] * p[0] + p[1] * p[1]).sqrt();
        assert!((0.5 - 1e-6..=1.0 + 1e-6).contains(&r), "{p:?}");
        // 0 to 90 degrees clockwise from +y: x >= 0, y >= 0.
        assert!(p[0] >= -1e-6 && p[1] >= -1e-6, "{p:?}");
    }
}

#[test]
fn invalid_quadrics_draw_nothing() {
    let q = Quadric::default();
    for text in [
        recorded(|gl| quadric::sphere(gl, &q, 1.0, 1, 8)),
        recorded(|gl| quadric::sphere(gl, &q, -1.0, 8, 8)),
        recorded(|gl| quadric::sphere(gl, &q, 1.0, 8, 0)),
        recorded(|gl| quadric::cylinder(gl, &q, 1.0, 1.0, 0.0, 8, 1)),
        recorded(|gl| quadric::cylinder(gl, &q, -1.0, 1.0, 1.0, 8, 1)),
        recorded(|gl| quadric::disk(gl, &q, 2.0, 1.0, 8, 1)),
        recorded(|gl| quadric::disk(gl, &q, 0.0, 0.0, 8, 1)),
    ] {
        assert_eq!(text, "", "nothing drawn");
    }
}

/// The pixels `draw` covers in a 64 x 64 context looking down -z, unlit, with back
/// faces culled.
fn coverage(draw: impl FnOnce(&mut Context)) -> Vec<bool> {
    let mut gl = Context::new(64, 64);
    gl.enable(DEPTH_TEST);
    gl.enable(CULL_FACE);
    gl.matrix_mode(PROJECTION);
    gl.ortho(-1.0, 1.0, -1.0, 1.0, -5.0, 5.0);
    gl.matrix_mode(MODELVIEW);
    gl.color3f(1.0, 1.0, 1.0);
    draw(&mut gl);
    let mut px = vec![0u8; 64 * 64 * 4];
    gl.read_pixels(0, 0, 64, 64, RGBA, UNSIGNED_BYTE, &mut px);
    px.chunks(4).map(|p| p[0] > 0).collect()
}

#[test]
fn glu_and_glut_spheres_cover_the_same_disc() {
    let glu = coverage(|gl| quadric::sphere(gl, &Quadric::default(), 0.8, 32, 16));
    let glut = coverage(|gl| gl.glut_solid_sphere(0.8, 32, 16));
    let covered = glu.iter().filter(|&&c| c).count();
    let differ = glu.iter().zip(&glut).filter(|(a, b)| a != b).count();
    // pi (0.8 * 32)^2 = 2059 pixels; the two tessellations differ only along the rim.
    assert!((1950..2100).contains(&covered), "{covered}");
    assert!(differ < 60, "{differ} pixels differ");
}

#[test]
fn orientation_decides_which_side_faces_front() {
    // An open tube seen from the side with back faces culled, then a green square
    // through its axis: outside, the tube's near wall is drawn and hides the square;
    // inside, the far wall's inner side is drawn, behind the square.
    let green_in_tube = |q: Quadric| {
        let mut gl = Context::new(64, 64);
        gl.enable(DEPTH_TEST);
        gl.enable(CULL_FACE);
        gl.matrix_mode(PROJECTION);
        gl.ortho(-1.0, 1.0, -1.0, 1.0, -5.0, 5.0);
        gl.matrix_mode(MODELVIEW);
        gl.color3f(1.0, 0.0, 0.0);
        gl.push_matrix();
        gl.rotatef(-90.0, 1.0, 0.0, 0.0); // the tube's axis along the viewer's y
        gl.translatef(0.0, 0.0, -0.5);
        quadric::cylinder(&mut gl, &q, 0.5, 0.5, 1.0, 24, 2);
        gl.pop_matrix();
        let mut tube = vec![0u8; 64 * 64 * 4];
        gl.read_pixels(0, 0, 64, 64, RGBA, UNSIGNED_BYTE, &mut tube);
        gl.color3f(0.0, 1.0, 0.0);
        gl.begin(QUADS);
        for [x, y] in [[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]] {
            gl.vertex3f(x, y, 0.0);
        }
        gl.end();
        let mut after = vec![0u8; 64 * 64 * 4];
        gl.read_pixels(0, 0, 64, 64, RGBA, UNSIGNED_BYTE, &mut after);
        let in_tube: Vec<usize> = (0..64 * 64).filter(|&i| tube[4 * i] > 0).collect();
        let green = in_tube.iter().filter(|&&i| after[4 * i + 1] > 0).count();
        (in_tube.len(), green)
    };
    let (outside, outside_green) = green_in_tube(Quadric::default());
    let (inside, inside_green) = green_in_tube(Quadric {
        orientation: GLU_INSIDE,
        ..Quadric::default()
    });
    // The silhouette: 1 x 1 of the 2 x 2 view, a quarter of the pixels.
    assert!(
        (950..1100).contains(&outside) && (950..1100).contains(&inside),
        "{outside} {inside}"
    );
    assert_eq!(outside_green, 0, "the near wall hides the square");
    assert_eq!(inside_green, inside, "the square hides the far wall");
    // Flat normals change the shading, not which faces are drawn.
    let flat = green_in_tube(Quadric {
        normals: GLU_FLAT,
        ..Quadric::default()
    });
    assert_eq!(flat, (outside, 0));
}

#[test]
fn wire_shapes_draw_freeglut_primitives() {
    let text = recorded(|gl| wire::sphere(gl, 1.0, 8, 4));
    assert_eq!(
        count(&text, "glDrawElements(GL_LINE_STRIP, 5,"),
        8,
        "a strip per slice, pole to pole"
    );
    assert_eq!(
        count(&text, "glDrawElements(GL_LINE_LOOP, 8,"),
        3,
        "a loop per inner stack"
    );
    let text = recorded(|gl| wire::cone(gl, 1.0, 2.0, 6, 3));
    assert_eq!(count(&text, "glDrawElements(GL_LINES, 12,"), 1);
    assert_eq!(count(&text, "glDrawElements(GL_LINE_LOOP, 6,"), 3);
    let text = recorded(|gl| wire::torus(gl, 0.25, 1.0, 6, 10));
    assert_eq!(
        count(&text, "glDrawElements(GL_LINE_LOOP, 6,"),
        10,
        "a loop per ring"
    );
    assert_eq!(
        count(&text, "glDrawElements(GL_LINE_LOOP, 10,"),
        6,
        "a loop per side"
    );
    let text = recorded(|gl| wire::cube(gl, 1.0));
    assert_eq!(count(&text, "glDrawArrays(GL_LINE_LOOP,"), 6);
    let text = recorded(|gl| wire::teapot(gl, 1.0));
    assert_eq!(
        count(&text, "glDrawElements(GL_LINE_STRIP, 10,"),
        32 * 10 * 2
    );
    assert!(text.ends_with(
        "glDisableClientState(GL_VERTEX_ARRAY);\nglDisableClientState(GL_NORMAL_ARRAY);\n"
    ));
    let text = recorded(|gl| wire::cylinder(gl, 1.0, 2.0, 6, 3));
    assert_eq!(count(&text, "glDrawElements(GL_LINES, 12,"), 1);
    assert_eq!(
        count(&text, "glDrawElements(GL_LINE_LOOP, 6,"),
        4,
        "a loop per side ring, both ends included"
    );
    for (text, faces, corners) in [
        (recorded(wire::tetrahedron), 4, 3),
        (recorded(wire::octahedron), 8, 3),
        (recorded(wire::dodecahedron), 12, 5),
        (recorded(wire::icosahedron), 20, 3),
        (recorded(wire::rhombic_dodecahedron), 12, 4),
        (
            recorded(|gl| wire::sierpinski_sponge(gl, 2, [0.0; 3], 1.0)),
            64,
            3,
        ),
    ] {
        assert_eq!(count(&text, "glDrawArrays(GL_LINE_LOOP,"), faces, "{text}");
        let last = format!(
            "glDrawArrays(GL_LINE_LOOP, {}, {corners});",
            (faces - 1) * corners
        );
        assert!(text.contains(&last), "{last} in {text}");
    }
    for text in [
        recorded(|gl| wire::sierpinski_sponge(gl, -1, [0.0; 3], 1.0)),
        recorded(|gl| wire::cylinder(gl, 1.0, 1.0, 8, 0)),
        recorded(|gl| wire::sphere(gl, 1.0, 8, 1)),
        recorded(|gl| wire::sphere(gl, 1.0, -8, 4)),
        recorded(|gl| wire::torus(gl, 0.2, 1.0, 1, 8)),
        recorded(|gl| wire::cone(gl, 1.0, 1.0, 0, 8)),
    ] {
        assert_eq!(text, "", "nothing drawn");
    }
}

#[test]
fn draw_styles_issue_glus_lines_and_points() {
    use illume_gl::quadric::{GLU_LINE, GLU_POINT, GLU_SILHOUETTE};
    let style = |draw_style| Quadric {
        draw_style,
        ..Quadric::default()
    };
    let text = recorded(|gl| quadric::sphere(gl, &style(GLU_LINE), 1.0, 8, 4));
    assert_eq!(
        count(&text, "glBegin(GL_LINE_STRIP)"),
        3 + 8,
        "inner stacks, then slices"
    );
    assert_eq!(count(&text, "glBegin(GL_QUAD_STRIP)"), 0);
    let text = recorded(|gl| quadric::sphere(gl, &style(GLU_POINT), 1.0, 8, 4));
    assert_eq!(
        vertices(&text).len(),
        5 * 8,
        "slices at each of stacks + 1 rings"
    );
    let text = recorded(|gl| quadric::cylinder(gl, &style(GLU_LINE), 1.0, 1.0, 2.0, 8, 4));
    assert_eq!(count(&text, "glBegin(GL_LINE_STRIP)"), 3 + 2 + 8);
    let text = recorded(|gl| quadric::cylinder(gl, &style(GLU_SILHOUETTE), 1.0, 1.0, 2.0, 8, 4));
    assert_eq!(
        count(&text, "glBegin(GL_LINE_STRIP)"),
        2 + 8,
        "end rings and slices"
    );
    let text = recorded(|gl| quadric::disk(gl, &style(GLU_LINE), 0.5, 1.0, 8, 2));
    assert_eq!(
        count(&text, "glBegin(GL_LINE_STRIP)"),
        3 + 8,
        "rings, then radii"
    );
    let text =
        recorded(|gl| quadric::partial_disk(gl, &style(GLU_SILHOUETTE), 0.5, 1.0, 8, 2, 0.0, 90.0));
    assert_eq!(
        count(&text, "glBegin(GL_LINE_STRIP)"),
        2 + 2,
        "two edges, two arcs"
    );
    let text = recorded(|gl| quadric::disk(gl, &style(GLU_SILHOUETTE), 0.5, 1.0, 8, 2));
    assert_eq!(
        count(&text, "glBegin(GL_LINE_STRIP)"),
        2,
        "a whole disk: its two rims"
    );
    let text =
        recorded(|gl| quadric::partial_disk(gl, &style(GLU_POINT), 0.0, 1.0, 8, 2, 0.0, 90.0));
    assert_eq!(
        vertices(&text).len(),
        9 * 3,
        "slices + 1 radii of loops + 1 points"
    );
}

/// The new solids cover what their wire outlines enclose: each solid, drawn unlit,
/// covers pixels, and the solid and wire shapes agree on the bounding box of what they
/// draw (the wire's edges are the solid's outline, within a pixel).
#[test]
fn solids_fill_their_wire_outlines() {
    type Draw = fn(&mut Context);
    let shapes: [(Draw, Draw); 7] = [
        (|gl| gl.glut_solid_tetrahedron(), |gl| wire::tetrahedron(gl)),
        (|gl| gl.glut_solid_octahedron(), |gl| wire::octahedron(gl)),
        (
            |gl| gl.glut_solid_dodecahedron(),
            |gl| wire::dodecahedron(gl),
        ),
        (|gl| gl.glut_solid_icosahedron(), |gl| wire::icosahedron(gl)),
        (
            |gl| gl.glut_solid_rhombic_dodecahedron(),
            |gl| wire::rhombic_dodecahedron(gl),
        ),
        (
            |gl| gl.glut_solid_cylinder(0.8, 1.0, 10, 2),
            |gl| wire::cylinder(gl, 0.8, 1.0, 10, 2),
        ),
        (
            |gl| gl.glut_solid_sierpinski_sponge(1, [0.0; 3], 1.0),
            |gl| wire::sierpinski_sponge(gl, 1, [0.0; 3], 1.0),
        ),
    ];
    let bbox = |c: &[bool]| {
        let lit: Vec<(usize, usize)> = (0..c.len())
            .filter(|&i| c[i])
            .map(|i| (i % 64, i / 64))
            .collect();
        let xs = lit.iter().map(|p| p.0);
        let ys = lit.iter().map(|p| p.1);
        (
            xs.clone().min().unwrap(),
            xs.max().unwrap(),
            ys.clone().min().unwrap(),
            ys.max().unwrap(),
        )
    };
    for (i, (solid, outline)) in shapes.iter().enumerate() {
        let tilted = |gl: &mut Context, draw: &Draw| {
            gl.matrix_mode(PROJECTION);
            gl.ortho(-2.0, 2.0, -2.0, 2.0, -3.0, 3.0);
            gl.matrix_mode(MODELVIEW);
            gl.rotatef(30.0, 1.0, 1.0, 0.0);
            draw(gl);
        };
        let s = coverage_64(|gl| tilted(gl, solid));
        let w = coverage_64(|gl| tilted(gl, outline));
        let filled = s.iter().filter(|&&c| c).count();
        let edges = w.iter().filter(|&&c| c).count();
        assert!(
            filled > edges,
            "shape {i}: {filled} filled, {edges} on edges"
        );
        let (a, b) = (bbox(&s), bbox(&w));
        for (p, q) in [(a.0, b.0), (a.1, b.1), (a.2, b.2), (a.3, b.3)] {
            assert!(p.abs_diff(q) <= 1, "shape {i}: {a:?} against {b:?}");
        }
    }
}

/// Which pixels of a 64 x 64 context `draw` covers (unlit, white on black).
fn coverage_64(draw: impl FnOnce(&mut Context)) -> Vec<bool> {
    let mut gl = Context::new(64, 64);
    draw(&mut gl);
    let mut px = vec![0u8; 64 * 64 * 4];
    gl.read_pixels(0, 0, 64, 64, RGBA, UNSIGNED_BYTE, &mut px);
    px.chunks(4).map(|p| p[0] > 0).collect()
}

/// The `Gl` trait's `glut_wire_*` methods: on the context (which keeps each shape's
/// arrays) the same pixels and client state as `wire`'s free functions, drawn twice to
/// use the kept arrays, with a shape of the same kind but other arguments between; on
/// the recorder the one GLUT call.
#[test]
fn wire_methods_draw_as_the_wire_functions() {
    type Draw = fn(&mut Context);
    let shapes: [(Draw, Draw); 12] = [
        (|gl| gl.glut_wire_teapot(0.8), |gl| wire::teapot(gl, 0.8)),
        (
            |gl| gl.glut_wire_sphere(0.9, 10, 6),
            |gl| wire::sphere(gl, 0.9, 10, 6),
        ),
        (
            |gl| gl.glut_wire_torus(0.2, 0.7, 6, 12),
            |gl| wire::torus(gl, 0.2, 0.7, 6, 12),
        ),
        (|gl| gl.glut_wire_cube(1.1), |gl| wire::cube(gl, 1.1)),
        (
            |gl| gl.glut_wire_cone(0.6, 1.2, 8, 3),
            |gl| wire::cone(gl, 0.6, 1.2, 8, 3),
        ),
        (
            |gl| gl.glut_wire_cylinder(0.6, 1.2, 8, 3),
            |gl| wire::cylinder(gl, 0.6, 1.2, 8, 3),
        ),
        (|gl| gl.glut_wire_tetrahedron(), |gl| wire::tetrahedron(gl)),
        (|gl| gl.glut_wire_octahedron(), |gl| wire::octahedron(gl)),
        (
            |gl| gl.glut_wire_dodecahedron(),
            |gl| wire::dodecahedron(gl),
        ),
        (|gl| gl.glut_wire_icosahedron(), |gl| wire::icosahedron(gl)),
        (
            |gl| gl.glut_wire_rhombic_dodecahedron(),
            |gl| wire::rhombic_dodecahedron(gl),
        ),
        (
            |gl| gl.glut_wire_sierpinski_sponge(2, [0.1, 0.0, 0.0], 0.9),
            |gl| wire::sierpinski_sponge(gl, 2, [0.1, 0.0, 0.0], 0.9),
        ),
    ];
    let picture = |draw: Draw| {
        let mut gl = Context::new(64, 64);
        gl.matrix_mode(PROJECTION);
        gl.ortho(-2.0, 2.0, -2.0, 2.0, -3.0, 3.0);
        gl.matrix_mode(MODELVIEW);
        gl.rotatef(30.0, 1.0, 1.0, 0.0);
        gl.enable(LIGHTING);
        gl.enable(LIGHT0);
        let mut frames = Vec::new();
        for _ in 0..2 {
            gl.clear(COLOR_BUFFER_BIT);
            draw(&mut gl);
            gl.glut_wire_sphere(0.3, 5, 3);
            let mut px = vec![0u8; 64 * 64 * 4];
            gl.read_pixels(0, 0, 64, 64, RGBA, UNSIGNED_BYTE, &mut px);
            frames.push(px);
        }
        assert_eq!(gl.get_error(), NO_ERROR);
        assert!(!gl.is_enabled(VERTEX_ARRAY) && !gl.is_enabled(NORMAL_ARRAY));
        frames
    };
    for (i, (method, function)) in shapes.iter().enumerate() {
        let (by_method, by_function) = (picture(*method), picture(*function));
        assert!(by_method == by_function, "shape {i}");
        assert!(by_method[0] == by_method[1], "shape {i}: the kept arrays");
        assert!(
            by_method[0].chunks(4).filter(|p| p[0] > 0).count() > 40,
            "shape {i}"
        );
    }
    assert_eq!(
        recorded(|gl| {
            gl.glut_wire_torus(0.25, 1.0, 6, 10);
            gl.glut_wire_sphere(1.0, -1, 4);
            gl.glut_wire_sierpinski_sponge(1, [0.0; 3], 1.5);
        }),
        "glutWireTorus(0.25, 1.0, 6, 10);\n\
         /* glutWireSphere with a negative count: nothing to draw */\n\
         glutWireSierpinskiSponge(1, (GLdouble[3]){0.0, 0.0, 0.0}, 1.5);\n"
    );
}
