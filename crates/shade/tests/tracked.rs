//! [`Coloring::Tracked`]: a colour per vertex under `GL_COLOR_MATERIAL`. With one colour
//! everywhere it is [`Coloring::Lit`] with that colour applied to the material, on every
//! path and kernel; with a colour per vertex the kernels agree (the lane kernel within
//! one level after rounding).

use illume_light::Light;
use illume_material::{ColorMaterial, Face, LightModel, Lighting, Material, Tracking};
use illume_math::{Mat4, Vec3, Vec4};
use illume_mesh::Mesh;
use illume_raster::{DrawState, Framebuffer};
use illume_shade::{Coloring, Kernel, NormalSource, Scratch, ShadeModel, Surface};

fn render(
    mesh: &Mesh,
    shading: ShadeModel,
    normals: NormalSource,
    coloring: &Coloring<'_>,
    kernel: Kernel,
) -> Vec<[u8; 4]> {
    let mut fb = Framebuffer::new(40, 40);
    fb.clear(Vec4::new(0.0, 0.0, 0.0, 1.0));
    let surface = Surface {
        mesh,
        normals,
        normalize: true,
        shading,
        modelview: Mat4::from_translation(Vec3::new(0.0, 0.0, -3.0)) * Mat4::from_rotation_x(0.4),
        // gluPerspective(57.3 degrees, 1, 0.5, 10) written out.
        projection: Mat4::from_cols(
            Vec4::new(1.830_49, 0.0, 0.0, 0.0),
            Vec4::new(0.0, 1.830_49, 0.0, 0.0),
            Vec4::new(0.0, 0.0, -10.5 / 9.5, -1.0),
            Vec4::new(0.0, 0.0, -10.0 / 9.5, 0.0),
        ),
    };
    let mut scratch = Scratch::default();
    illume_shade::draw(
        &mut fb,
        &DrawState::default(),
        &surface,
        coloring,
        kernel,
        &mut scratch,
    );
    (0..40)
        .flat_map(|y| (0..40).map(move |x| (x, y)))
        .map(|(x, y)| fb.color_at(x, y).unwrap())
        .collect()
}

fn lighting(two_side: bool, separate: bool) -> Lighting {
    let model = LightModel {
        two_side,
        separate_specular: separate,
        ..LightModel::default()
    };
    let front = Material {
        specular: Vec4::new(0.6, 0.6, 0.6, 1.0),
        shininess: 17.5,
        emission: Vec4::new(0.05, 0.0, 0.1, 1.0),
        ..Material::default()
    };
    let back = Material {
        diffuse: Vec4::new(0.2, 0.7, 0.3, 0.5),
        ..front
    };
    let mut l = Lighting::new(model, front, back);
    l.add_light(
        &Light {
            position: Vec4::new(1.0, 2.0, 1.0, 1.0),
            specular: Vec4::ONE,
            ..Light::gl_default(0)
        },
        Mat4::IDENTITY,
    );
    l
}

const SHADINGS: [ShadeModel; 3] = [ShadeModel::Flat, ShadeModel::Smooth, ShadeModel::Phong];
const KERNELS: [Kernel; 3] = [Kernel::General, Kernel::Specialised, Kernel::Lanes];

#[test]
fn one_colour_everywhere_is_the_lit_draw_of_the_coloured_material() {
    // Open: back faces show.
    let mesh = illume_mesh::cylinder(0.8, 1.2, 9, 2);
    let c = Vec4::new(0.9, 0.4, 0.2, 0.6);
    let colors = vec![c; mesh.positions.len()];
    for (k, mode) in ColorMaterial::ALL.into_iter().enumerate() {
        let lighting = lighting(k % 2 == 0, k == 3);
        let tracking = Tracking {
            mode,
            front: true,
            back: k != 1,
        };
        let mut coloured = lighting.clone();
        coloured.front = tracking.apply(lighting.front, Face::Front, c);
        coloured.back = tracking.apply(lighting.back, Face::Back, c);
        let tracked = Coloring::Tracked {
            lighting: &lighting,
            tracking,
            colors: &colors,
        };
        for shading in SHADINGS {
            for normals in [NormalSource::Mesh, NormalSource::Face] {
                for kernel in KERNELS {
                    let want = render(&mesh, shading, normals, &Coloring::Lit(&coloured), kernel);
                    let got = render(&mesh, shading, normals, &tracked, kernel);
                    if (shading, kernel) == (ShadeModel::Phong, Kernel::Lanes) {
                        // Tracked Phong pixels are the scalar kernel's, untracked the lanes'.
                        let near = got
                            .iter()
                            .zip(&want)
                            .all(|(a, b)| (0..4).all(|i| a[i].abs_diff(b[i]) <= 1));
                        assert!(near, "{mode:?} {normals:?}");
                    } else {
                        assert_eq!(got, want, "{mode:?} {shading:?} {normals:?} {kernel:?}");
                    }
                }
            }
        }
    }
}

#[test]
fn a_colour_per_vertex_gives_the_same_pixels_on_every_kernel() {
    let mesh = illume_mesh::sphere(0.9, 12, 8);
    let colors: Vec<Vec4> = mesh
        .positions
        .iter()
        .map(|p| {
            Vec4::new(
                0.5 + 0.5 * p.x,
                0.5 + 0.5 * p.y,
                0.5 + 0.5 * p.z,
                0.4 + 0.5 * p.x.abs(),
            )
        })
        .collect();
    // The unwelded copy with each corner's colour: what face normals draw.
    let unwelded = mesh.with_face_normals();
    let corner_colors: Vec<Vec4> = mesh
        .triangles
        .iter()
        .flatten()
        .map(|&i| colors[i as usize])
        .collect();
    for (k, mode) in ColorMaterial::ALL.into_iter().enumerate() {
        let lighting = lighting(k % 2 == 1, k == 2);
        let tracking = Tracking {
            mode,
            front: true,
            back: true,
        };
        let corners = Coloring::Tracked {
            lighting: &lighting,
            tracking,
            colors: &corner_colors,
        };
        let tracked = Coloring::Tracked {
            lighting: &lighting,
            tracking: Tracking {
                mode,
                front: true,
                back: true,
            },
            colors: &colors,
        };
        for shading in SHADINGS {
            for normals in [NormalSource::Mesh, NormalSource::Face] {
                let want = render(&mesh, shading, normals, &tracked, Kernel::General);
                assert!(want.iter().any(|p| p[0] > 100), "{mode:?} {shading:?}: lit");
                if normals == NormalSource::Face {
                    let copy = render(
                        &unwelded,
                        shading,
                        NormalSource::Mesh,
                        &corners,
                        Kernel::General,
                    );
                    assert_eq!(copy, want, "{mode:?} {shading:?}: the corners' colours");
                }
                let fast = render(&mesh, shading, normals, &tracked, Kernel::Specialised);
                assert_eq!(fast, want, "{mode:?} {shading:?} {normals:?}");
                let lanes = render(&mesh, shading, normals, &tracked, Kernel::Lanes);
                for (a, b) in lanes.iter().zip(&want) {
                    for i in 0..4 {
                        assert!(
                            a[i].abs_diff(b[i]) <= 1,
                            "{mode:?} {shading:?}: {a:?} {b:?}"
                        );
                    }
                }
            }
        }
    }
}
