//! The routing of [`Context::draw`] under `GL_COLOR_MATERIAL`: a draw whose vertices'
//! materials differ only by the tracked colour goes to illume-shade (counted by
//! `shade_draws`) and gives the general path's pixels.

use super::*;
use crate::Gl;
use crate::api::draw_mesh;

fn pixels(gl: &mut Context) -> Vec<[u8; 4]> {
    let mut px = Vec::new();
    gl.read_top_down(&mut px);
    px
}

/// A colour per vertex of `mesh`, alpha included, every vertex its own.
fn colors(mesh: &Mesh) -> Vec<Vec4> {
    mesh.positions
        .iter()
        .map(|p| {
            Vec4::new(
                0.5 + 0.5 * p.x,
                0.5 + 0.5 * p.y,
                0.5 - 0.5 * p.z,
                0.3 + 0.6 * p.x.abs(),
            )
        })
        .collect()
}

/// One case: `glColorMaterial(face, mode)`, one- or two-sided, separate specular or not,
/// flat or smooth.
#[derive(Clone, Copy, Debug)]
struct Case {
    mode: u32,
    face: u32,
    two_side: bool,
    separate: bool,
    flat: bool,
}

fn setup(gl: &mut Context, case: Case, kernel: Kernel) {
    gl.set_kernel(kernel);
    gl.enable(LIGHTING);
    gl.enable(LIGHT0);
    gl.enable(LIGHT1);
    gl.matrix_mode(PROJECTION);
    gl.ortho(-1.0, 1.0, -1.0, 1.0, -5.0, 5.0);
    gl.matrix_mode(MODELVIEW);
    gl.lightfv(LIGHT0, POSITION, &[1.0, 1.0, 2.0, 1.0]);
    gl.lightfv(LIGHT0, SPECULAR, &[1.0, 0.9, 0.8, 1.0]);
    gl.lightfv(LIGHT1, POSITION, &[-1.0, 0.5, 1.0, 0.0]);
    gl.lightfv(LIGHT1, DIFFUSE, &[0.3, 0.4, 0.9, 1.0]);
    gl.lightfv(LIGHT1, SPECULAR, &[0.5, 0.5, 0.5, 1.0]);
    gl.lightfv(LIGHT1, AMBIENT, &[0.1, 0.2, 0.1, 1.0]);
    gl.materialfv(FRONT_AND_BACK, SPECULAR, &[0.7, 0.7, 0.7, 1.0]);
    gl.materialfv(FRONT, EMISSION, &[0.05, 0.0, 0.1, 1.0]);
    gl.materialfv(BACK, DIFFUSE, &[0.2, 0.8, 0.3, 0.5]);
    // Not a whole number: the lane kernel's `pow` is its polynomial one.
    gl.materialf(FRONT_AND_BACK, SHININESS, 13.7);
    if case.two_side {
        gl.light_modeli(LIGHT_MODEL_TWO_SIDE, 1);
    }
    if case.separate {
        gl.light_modeli(LIGHT_MODEL_COLOR_CONTROL, SEPARATE_SPECULAR_COLOR as i32);
    }
    if case.flat {
        gl.shade_model(FLAT);
    }
    gl.color_material(case.face, case.mode);
    gl.enable(COLOR_MATERIAL);
    gl.clear(COLOR_BUFFER_BIT | DEPTH_BUFFER_BIT);
}

/// `mesh` through the client arrays with a colour array.
fn draw_arrays(gl: &mut Context, mesh: &Mesh, colors: &[Vec4]) {
    let c: Vec<f32> = colors.iter().flat_map(|c| c.to_array()).collect();
    gl.enable_client_state(COLOR_ARRAY);
    gl.color_pointer(4, FLOAT, 0, &c);
    draw_mesh(gl, mesh);
    gl.disable_client_state(COLOR_ARRAY);
}

/// `mesh` in immediate mode, a `glColor` before each vertex.
fn draw_immediate(gl: &mut Context, mesh: &Mesh, colors: &[Vec4]) {
    gl.begin(TRIANGLES);
    for &i in mesh.triangles.iter().flatten() {
        let (p, n, c) = (
            mesh.positions[i as usize],
            mesh.normals[i as usize],
            colors[i as usize],
        );
        gl.color4f(c.x, c.y, c.z, c.w);
        gl.normal3f(n.x, n.y, n.z);
        gl.vertex3f(p.x, p.y, p.z);
    }
    gl.end();
}

fn cases() -> Vec<Case> {
    let mut out = Vec::new();
    let modes = [AMBIENT_AND_DIFFUSE, DIFFUSE, AMBIENT, SPECULAR, EMISSION];
    for (k, mode) in modes.into_iter().enumerate() {
        for (j, face) in [FRONT_AND_BACK, FRONT, BACK].into_iter().enumerate() {
            for two_side in [false, true] {
                out.push(Case {
                    mode,
                    face,
                    two_side,
                    separate: (k + j) % 2 == 1,
                    flat: (k + j + two_side as usize) % 3 == 2,
                });
            }
        }
    }
    out
}

#[test]
fn colour_material_draws_with_per_vertex_colours_take_the_shade_path_with_the_general_pixels() {
    // No depth test or culling: back faces drawn over front ones show the back material.
    let sphere = illume_mesh::sphere(0.8, 14, 9);
    let colors = colors(&sphere);
    for case in cases() {
        let draw = |kernel: Kernel, general: bool, immediate: bool| {
            let mut gl = Context::new(48, 48);
            setup(&mut gl, case, kernel);
            if general {
                // A no-op under the identity modelview that the shade path does not take.
                gl.enable(RESCALE_NORMAL);
            }
            let before = gl.shade_draws;
            if immediate {
                draw_immediate(&mut gl, &sphere, &colors);
            } else {
                draw_arrays(&mut gl, &sphere, &colors);
            }
            assert_eq!(gl.get_error(), NO_ERROR);
            let shaded = gl.shade_draws - before;
            assert_eq!(shaded, u64::from(!general), "{case:?} general {general}");
            pixels(&mut gl)
        };
        let reference = draw(Kernel::General, true, true);
        let lit = reference
            .iter()
            .filter(|p| p[0].max(p[1]).max(p[2]) > 60)
            .count();
        assert!(
            lit > 100,
            "{case:?}: lit {lit} {:?}",
            reference.iter().max()
        );
        for immediate in [false, true] {
            assert_eq!(
                draw(Kernel::General, false, immediate),
                reference,
                "{case:?}"
            );
            assert_eq!(
                draw(Kernel::Specialised, false, immediate),
                reference,
                "{case:?}"
            );
            let lanes = draw(Kernel::Lanes, false, immediate);
            for (a, b) in lanes.iter().zip(&reference) {
                for c in 0..4 {
                    // A quarter level before rounding: at most one level after.
                    assert!(a[c].abs_diff(b[c]) <= 1, "{case:?}: {a:?} vs {b:?}");
                }
            }
        }
    }
}

#[test]
fn a_material_change_between_vertices_keeps_the_general_path() {
    let sphere = illume_mesh::sphere(0.8, 8, 5);
    let colors = colors(&sphere);
    let case = cases()[0];
    let mut gl = Context::new(16, 16);
    setup(&mut gl, case, Kernel::General);
    gl.begin(TRIANGLES);
    for (k, &i) in sphere.triangles.iter().flatten().enumerate() {
        let (p, n, c) = (
            sphere.positions[i as usize],
            sphere.normals[i as usize],
            colors[i as usize],
        );
        if k == 30 {
            // Not a tracked colour: a material of its own.
            gl.materialf(FRONT_AND_BACK, SHININESS, 40.0);
        }
        gl.color4f(c.x, c.y, c.z, c.w);
        gl.normal3f(n.x, n.y, n.z);
        gl.vertex3f(p.x, p.y, p.z);
    }
    gl.end();
    assert_eq!(gl.get_error(), NO_ERROR);
    assert_eq!(gl.shade_draws, 0);
    // The same colours without the change: the shade path.
    draw_immediate(&mut gl, &sphere, &colors);
    assert_eq!(gl.shade_draws, 1);
}

/// [`Alike::of`] answers each question as asking it alone does, and copies the
/// positions and normals out in order.
#[test]
fn alike_is_each_question_asked_alone() {
    let v = |i: u32, material: u32, color: f32, w: f32| Vtx {
        position: Vec4::new(i as f32, 1.0, 2.0, w),
        normal: Vec3::new(0.0, i as f32, 1.0),
        color: Vec4::new(color, 0.5, 0.5, 1.0),
        material,
    };
    let cases: Vec<Vec<Vtx>> = vec![
        vec![],
        vec![v(0, 0, 0.1, 1.0)],
        (0..9).map(|i| v(i, 0, 0.1, 1.0)).collect(),
        (0..9).map(|i| v(i, i / 8, 0.1, 1.0)).collect(),
        (0..9)
            .map(|i| v(i, 0, if i == 4 { 0.2 } else { 0.1 }, 1.0))
            .collect(),
        (0..9)
            .map(|i| v(i, 0, 0.1, if i == 8 { 2.0 } else { 1.0 }))
            .collect(),
    ];
    let (mut positions, mut normals) = (vec![Vec3::ONE], vec![Vec3::ONE]);
    for verts in cases {
        let a = Alike::of(&verts, &mut positions, &mut normals);
        let all = |f: &dyn Fn(&Vtx) -> bool| verts.iter().all(f);
        assert_eq!(a.material, all(&|x| x.material == verts[0].material));
        assert_eq!(a.color, all(&|x| x.color == verts[0].color));
        assert_eq!(a.w_one, all(&|x| x.position.w == 1.0));
        let xyz: Vec<Vec3> = verts.iter().map(|x| x.position.truncate()).collect();
        let n: Vec<Vec3> = verts.iter().map(|x| x.normal).collect();
        assert_eq!((positions.clone(), normals.clone()), (xyz, n));
    }
}
