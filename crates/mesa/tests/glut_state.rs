//! The state every `glutSolid*` and `glutWire*` call leaves, on illume's `Context` and on
//! Mesa: the client arrays enabled, `get_error`, the current normal and colour, the
//! material, and the picture, from several states before the call.
//!
//! freeglut 3 (`fg_geometry.c`, `fghDrawGeometrySolid11` and `fghDrawGeometryWire11`)
//! enables `GL_VERTEX_ARRAY` and `GL_NORMAL_ARRAY`, points them at its arrays, draws with
//! `glDrawElements` or `glDrawArrays`, and disables both; it never touches
//! `GL_COLOR_ARRAY`, so a colour array the program left enabled stays enabled and colours
//! the shape; a shape with no vertices (`glutSolidSphere(r, 0, 0)`) returns before any
//! call. On Mesa the shapes are exactly those calls (the `Gl` trait's provided methods
//! and `illume_gl::wire`); illume's `Context` draws the solids from the borrowed mesh
//! and must leave the same state.

use illume_gl::*;
use illume_mesa::MesaGl;

const W: i32 = 48;
const H: i32 = 48;

type Shape = (&'static str, fn(&mut dyn Gl));

/// Every GLUT shape, solid and wire, at a size that fills the window.
const SHAPES: [Shape; 27] = [
    ("glutSolidTeapot", |gl| gl.glut_solid_teapot(0.6)),
    ("glutSolidSphere", |gl| gl.glut_solid_sphere(0.8, 12, 8)),
    ("glutSolidSphere(0 slices)", |gl| {
        gl.glut_solid_sphere(0.8, 0, 0)
    }),
    ("glutSolidTorus", |gl| gl.glut_solid_torus(0.2, 0.6, 8, 12)),
    ("glutSolidCube", |gl| gl.glut_solid_cube(1.0)),
    ("glutSolidCone", |gl| gl.glut_solid_cone(0.6, 1.0, 10, 3)),
    ("glutSolidCylinder", |gl| {
        gl.glut_solid_cylinder(0.5, 1.0, 10, 3)
    }),
    ("glutSolidTetrahedron", |gl| gl.glut_solid_tetrahedron()),
    ("glutSolidOctahedron", |gl| gl.glut_solid_octahedron()),
    ("glutSolidDodecahedron", |gl| {
        gl.scalef(0.5, 0.5, 0.5);
        gl.glut_solid_dodecahedron();
    }),
    ("glutSolidIcosahedron", |gl| gl.glut_solid_icosahedron()),
    ("glutSolidRhombicDodecahedron", |gl| {
        gl.glut_solid_rhombic_dodecahedron()
    }),
    ("glutSolidSierpinskiSponge", |gl| {
        gl.glut_solid_sierpinski_sponge(2, [0.0; 3], 0.8)
    }),
    ("glutWireTeapot", |gl| wire::teapot(gl, 0.6)),
    ("glutWireSphere", |gl| wire::sphere(gl, 0.8, 12, 8)),
    ("glutWireSphere(0 slices)", |gl| wire::sphere(gl, 0.8, 0, 0)),
    ("glutWireTorus", |gl| wire::torus(gl, 0.2, 0.6, 8, 12)),
    ("glutWireCube", |gl| wire::cube(gl, 1.0)),
    ("glutWireCone", |gl| wire::cone(gl, 0.6, 1.0, 10, 3)),
    ("glutWireCylinder", |gl| wire::cylinder(gl, 0.5, 1.0, 10, 3)),
    ("glutWireTetrahedron", |gl| wire::tetrahedron(gl)),
    ("glutWireOctahedron", |gl| wire::octahedron(gl)),
    ("glutWireDodecahedron", |gl| {
        gl.scalef(0.5, 0.5, 0.5);
        wire::dodecahedron(gl);
    }),
    ("glutWireIcosahedron", |gl| wire::icosahedron(gl)),
    ("glutWireRhombicDodecahedron", |gl| {
        wire::rhombic_dodecahedron(gl)
    }),
    ("glutWireSierpinskiSponge", |gl| {
        wire::sierpinski_sponge(gl, 2, [0.0; 3], 0.8)
    }),
    ("glutSolidTorus(negative sides)", |gl| {
        gl.glut_solid_torus(0.2, 0.6, -1, 12)
    }),
];

/// The state before the shape is drawn.
#[derive(Clone, Copy, Debug)]
enum Before {
    /// GL's defaults: no client array enabled.
    Nothing,
    /// The program's own vertex and normal arrays enabled.
    OwnArrays,
    /// Its vertex, normal and colour arrays enabled (the colour array long enough for
    /// every shape's indices), under `GL_COLOR_MATERIAL`.
    OwnColorArray,
    /// `GL_RESCALE_NORMAL` without `GL_NORMALIZE` (illume's client-array path), with
    /// the program's arrays enabled.
    RescaleNormal,
    /// Unlit, with the program's arrays enabled.
    Unlit,
    /// Between `glBegin` and `glEnd`: every call of the shape is an error.
    InBegin,
    /// An error pending from before (`glEnable` of a bad enum).
    ErrorPending,
}

const BEFORE: [Before; 7] = [
    Before::Nothing,
    Before::OwnArrays,
    Before::OwnColorArray,
    Before::RescaleNormal,
    Before::Unlit,
    Before::InBegin,
    Before::ErrorPending,
];

/// What a program can observe after the shape.
#[derive(Debug, PartialEq)]
struct State {
    enabled: [bool; 3],
    errors: [u32; 2],
    normal: [f32; 3],
    color: [f32; 4],
    diffuse: [f32; 4],
}

/// Sets up `before`, draws the shape, and reads back the state and the picture.
fn run(gl: &mut dyn Gl, before: Before, shape: fn(&mut dyn Gl)) -> (State, Vec<u8>) {
    gl.clear_color(0.1, 0.1, 0.1, 1.0);
    gl.clear(COLOR_BUFFER_BIT | DEPTH_BUFFER_BIT);
    gl.enable(DEPTH_TEST);
    gl.enable(LIGHTING);
    gl.enable(LIGHT0);
    gl.matrix_mode(PROJECTION);
    gl.load_identity();
    gl.ortho(-1.0, 1.0, -1.0, 1.0, -2.0, 2.0);
    gl.matrix_mode(MODELVIEW);
    gl.load_identity();
    gl.rotatef(30.0, 1.0, 0.5, 0.0);
    if let Before::OwnColorArray = before {
        // Before the glMaterial: Mesa applies a glMaterial still pending in its vertex
        // buffer after the glEnable(GL_COLOR_MATERIAL) that follows it (probed), where
        // GL (and illume) apply them in order.
        gl.enable(COLOR_MATERIAL);
    }
    gl.normal3f(0.0, 0.6, 0.8);
    gl.color4f(0.9, 0.5, 0.2, 1.0);
    gl.materialfv(FRONT_AND_BACK, DIFFUSE, &[0.3, 0.7, 0.4, 1.0]);
    // The program's own arrays: one triangle's worth of vertices and normals, and a
    // colour for each of 20000 elements (more than any shape's vertices).
    let positions = [0.0f32, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0];
    let normals = [0.0f32, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0];
    let colors: Vec<f32> = (0..20_000).flat_map(|_| [0.2, 0.4, 0.9, 1.0]).collect();
    gl.vertex_pointer(3, FLOAT, 0, &positions);
    gl.normal_pointer(FLOAT, 0, &normals);
    gl.color_pointer(4, FLOAT, 0, &colors);
    match before {
        Before::Nothing | Before::InBegin | Before::ErrorPending => {}
        Before::OwnArrays | Before::RescaleNormal | Before::Unlit => {
            gl.enable_client_state(VERTEX_ARRAY);
            gl.enable_client_state(NORMAL_ARRAY);
        }
        Before::OwnColorArray => {
            gl.enable_client_state(VERTEX_ARRAY);
            gl.enable_client_state(NORMAL_ARRAY);
            gl.enable_client_state(COLOR_ARRAY);
        }
    }
    match before {
        Before::RescaleNormal => gl.enable(RESCALE_NORMAL),
        Before::Unlit => gl.disable(LIGHTING),
        Before::InBegin => gl.begin(TRIANGLES),
        _ => {}
    }
    assert_eq!(gl.get_error(), NO_ERROR, "the set-up is valid GL");
    if let Before::ErrorPending = before {
        gl.enable(0x1234);
    }
    shape(gl);
    if let Before::InBegin = before {
        gl.end();
    }
    let errors = [gl.get_error(), gl.get_error()];
    let enabled = [VERTEX_ARRAY, NORMAL_ARRAY, COLOR_ARRAY].map(|a| gl.is_enabled(a));
    let mut normal = [0.0; 3];
    gl.get_floatv(CURRENT_NORMAL, &mut normal);
    let mut color = [0.0; 4];
    gl.get_floatv(CURRENT_COLOR, &mut color);
    let mut diffuse = [0.0; 4];
    gl.get_materialfv(FRONT, DIFFUSE, &mut diffuse);
    let mut px = vec![0u8; (W * H * 4) as usize];
    gl.read_pixels(0, 0, W, H, RGBA, UNSIGNED_BYTE, &mut px);
    assert_eq!(gl.get_error(), NO_ERROR, "the queries are valid GL");
    let state = State {
        enabled,
        errors,
        normal,
        color,
        diffuse,
    };
    (state, px)
}

/// Pixels that differ by more than 1 level in some channel.
fn pixels_off(a: &[u8], b: &[u8]) -> usize {
    a.chunks(4)
        .zip(b.chunks(4))
        .filter(|(p, q)| p.iter().zip(*q).any(|(x, y)| x.abs_diff(*y) > 1))
        .count()
}

#[test]
fn every_glut_shape_leaves_mesas_state() {
    let mut failures = Vec::new();
    for before in BEFORE {
        for (name, shape) in SHAPES {
            let mut ours = Context::with_threads(W as u32, H as u32, Some(1));
            let mut mesa = MesaGl::new(W as u32, H as u32)
                .expect("Mesa (libosmesa6 or libEGL with llvmpipe) is required for this test");
            let (a, pa) = run(&mut ours, before, shape);
            let (b, pb) = run(&mut mesa, before, shape);
            if a != b {
                failures.push(format!(
                    "{name} after {before:?}:\n  illume {a:?}\n  Mesa   {b:?}"
                ));
            }
            // The pictures as gl_vs_mesa compares them: 99.9% within 1 level.
            let off = pixels_off(&pa, &pb);
            if off * 1000 > (W * H) as usize {
                failures.push(format!(
                    "{name} after {before:?}: {off} pixels differ from Mesa's"
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// What freeglut's source says, checked on illume alone: the arrays the shape used are
/// disabled after it, a colour array is left as it was, and an empty shape changes
/// nothing.
#[test]
fn the_solids_leave_the_client_arrays_as_freeglut() {
    let mut gl = Context::with_threads(W as u32, H as u32, Some(1));
    gl.enable(LIGHTING);
    for array in [VERTEX_ARRAY, NORMAL_ARRAY, COLOR_ARRAY] {
        gl.enable_client_state(array);
    }
    gl.glut_solid_sphere(0.5, 0, 0);
    let all = [VERTEX_ARRAY, NORMAL_ARRAY, COLOR_ARRAY].map(|a| gl.is_enabled(a));
    assert_eq!(all, [true; 3], "an empty sphere makes no call");
    gl.disable_client_state(COLOR_ARRAY);
    gl.glut_solid_sphere(0.5, 8, 4);
    let after = [VERTEX_ARRAY, NORMAL_ARRAY, COLOR_ARRAY].map(|a| gl.is_enabled(a));
    assert_eq!(after, [false; 3]);
    gl.enable_client_state(COLOR_ARRAY);
    gl.glut_solid_cube(0.5);
    let after = [VERTEX_ARRAY, NORMAL_ARRAY, COLOR_ARRAY].map(|a| gl.is_enabled(a));
    assert_eq!(
        after,
        [false, false, true],
        "freeglut never touches the colour array"
    );
    assert_eq!(gl.get_error(), NO_ERROR);
}
