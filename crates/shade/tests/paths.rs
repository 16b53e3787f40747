//! One surface through every shading path (ripgrep's `SearcherTester` idea): where the lit
//! colour is constant over a triangle, flat, Gouraud and Phong must agree exactly.

use illume_light::Light;
use illume_material::{LightModel, Lighting, Material};
use illume_math::{Mat3, Mat4, Vec3, Vec4};
use illume_mesh::Mesh;
use illume_raster::{CullFace, DrawState, Framebuffer};
use illume_shade::{
    Coloring, Kernel, NormalSource, Scratch, ShadeModel, Surface, normal_matrix, transform_normal,
};

/// [`illume_shade::draw`] with the default kernel, in new memory.
fn draw(fb: &mut Framebuffer, state: &DrawState, surface: &Surface<'_>, coloring: &Coloring<'_>) {
    illume_shade::draw(
        fb,
        state,
        surface,
        coloring,
        Kernel::default(),
        &mut Scratch::default(),
    );
}
use proptest::prelude::*;

/// `gluPerspective(57.3 degrees, 1, 0.5, 10)` written out: cot(0.5) on the diagonal.
fn projection() -> Mat4 {
    let f = 1.0 / 0.5f32.tan();
    let (n, fa) = (0.5f32, 10.0f32);
    Mat4::from_cols(
        Vec4::new(f, 0.0, 0.0, 0.0),
        Vec4::new(0.0, f, 0.0, 0.0),
        Vec4::new(0.0, 0.0, (fa + n) / (n - fa), -1.0),
        Vec4::new(0.0, 0.0, 2.0 * fa * n / (n - fa), 0.0),
    )
}

fn render(
    mesh: &Mesh,
    shading: ShadeModel,
    normals: NormalSource,
    lighting: &Lighting,
) -> Framebuffer {
    let mut fb = Framebuffer::new(48, 48);
    fb.clear(Vec4::new(0.0, 0.0, 0.0, 1.0));
    let surface = Surface {
        mesh,
        normals,
        normalize: true,
        shading,
        modelview: Mat4::from_translation(Vec3::new(0.0, 0.0, -3.0)) * Mat4::from_rotation_x(0.4),
        projection: projection(),
    };
    draw(
        &mut fb,
        &DrawState::default(),
        &surface,
        &Coloring::Lit(lighting),
    );
    fb
}

/// A directional light, an infinite viewer and no specular: the lit colour of a flat
/// face is the same at every point, so all three models must give the same pixels.
fn constant_lighting(two_side: bool) -> Lighting {
    let model = LightModel {
        two_side,
        ..LightModel::default()
    };
    let front = Material {
        diffuse: Vec4::new(0.7, 0.4, 0.2, 1.0),
        ..Material::default()
    };
    let back = Material {
        diffuse: Vec4::new(0.1, 0.5, 0.8, 1.0),
        ..Material::default()
    };
    let mut l = Lighting::new(model, front, back);
    let light = Light {
        position: Vec4::new(0.3, 0.5, 1.0, 0.0),
        ..Light::gl_default(0)
    };
    l.add_light(&light, Mat4::IDENTITY);
    l
}

#[test]
fn flat_gouraud_and_phong_agree_where_the_lit_colour_is_constant() {
    for two_side in [false, true] {
        let lighting = constant_lighting(two_side);
        // A cube with face normals, and a plane: every face is flat.
        for mesh in [illume_mesh::cube(1.2), illume_mesh::plane(2.0, 3)] {
            let flat = render(&mesh, ShadeModel::Flat, NormalSource::Face, &lighting);
            let smooth = render(&mesh, ShadeModel::Smooth, NormalSource::Face, &lighting);
            let phong = render(&mesh, ShadeModel::Phong, NormalSource::Face, &lighting);
            assert!(
                flat.color().iter().any(|&c| c != [0, 0, 0, 255]),
                "something is drawn"
            );
            assert_eq!(
                flat.color(),
                smooth.color(),
                "flat vs Gouraud, two_side {two_side}"
            );
            assert_eq!(
                flat.color(),
                phong.color(),
                "flat vs Phong, two_side {two_side}"
            );
            assert_eq!(
                flat.depth(),
                phong.depth(),
                "shading never changes coverage or depth"
            );
        }
    }
}

#[test]
fn shading_models_differ_on_a_curved_highlight() {
    let mut lighting = constant_lighting(false);
    lighting.front.specular = Vec4::ONE;
    lighting.front.shininess = 40.0;
    let sphere = illume_mesh::sphere(1.0, 10, 6);
    let flat = render(&sphere, ShadeModel::Flat, NormalSource::Mesh, &lighting);
    let smooth = render(&sphere, ShadeModel::Smooth, NormalSource::Mesh, &lighting);
    let phong = render(&sphere, ShadeModel::Phong, NormalSource::Mesh, &lighting);
    assert_ne!(flat.color(), smooth.color());
    assert_ne!(smooth.color(), phong.color());
    assert_eq!(flat.depth(), phong.depth());
}

#[test]
fn flat_shading_uses_the_last_vertex_of_each_triangle() {
    // One triangle whose vertices have different normals: flat takes the third's colour.
    let mesh = Mesh {
        positions: vec![
            Vec3::new(-1.0, -1.0, 0.0),
            Vec3::new(1.0, -1.0, 0.0),
            Vec3::new(0.0, 1.0, 0.0),
        ],
        normals: vec![Vec3::X, Vec3::Y, Vec3::Z],
        triangles: vec![[0, 1, 2]],
    };
    let lighting = {
        let mut l = Lighting::new(
            LightModel::default(),
            Material::default(),
            Material::default(),
        );
        l.add_light(&Light::gl_default(0), Mat4::IDENTITY); // from +z, directional
        l
    };
    let fb = render(&mesh, ShadeModel::Flat, NormalSource::Mesh, &lighting);
    let n = transform_normal(normal_matrix(Mat4::from_rotation_x(0.4)), Vec3::Z, true);
    let expected = illume_raster::rgba8(
        lighting
            .eval(Vec3::ZERO, n, illume_material::Face::Front)
            .color(),
    );
    let drawn: Vec<_> = fb
        .color()
        .iter()
        .filter(|&&c| c != [0, 0, 0, 255])
        .collect();
    assert!(!drawn.is_empty());
    assert!(drawn.iter().all(|&&c| c == expected), "{expected:?}");
}

#[test]
fn normal_matrix_is_the_inverse_transpose_and_identity_when_singular() {
    let m = Mat4::from_scale(Vec3::new(2.0, 1.0, 0.5));
    let n = normal_matrix(m);
    assert_eq!(n, Mat3::from_diagonal(Vec3::new(0.5, 1.0, 2.0)));
    let singular = Mat4::from_scale(Vec3::new(1.0, 0.0, 1.0));
    assert_eq!(
        normal_matrix(singular),
        Mat3::IDENTITY,
        "D7: Mesa uses the identity"
    );
    assert_eq!(
        transform_normal(Mat3::IDENTITY, Vec3::ZERO, true),
        Vec3::ZERO,
        "zero stays zero"
    );
    assert_eq!(
        transform_normal(n, Vec3::Y * 3.0, false),
        Vec3::Y * 3.0,
        "no GL_NORMALIZE: as is"
    );
}

#[test]
fn unlit_surfaces_take_one_colour_and_culling_applies() {
    let cube = illume_mesh::cube(1.0);
    let mut fb = Framebuffer::new(32, 32);
    fb.clear(Vec4::ZERO);
    let surface = Surface {
        mesh: &cube,
        normals: NormalSource::Mesh,
        normalize: true,
        shading: ShadeModel::Smooth,
        modelview: Mat4::from_translation(Vec3::new(0.0, 0.0, -3.0)),
        projection: projection(),
    };
    let color = Vec4::new(0.25, 0.5, 0.75, 1.0);
    let front_only = DrawState {
        cull: CullFace::Front,
        ..DrawState::default()
    };
    draw(&mut fb, &front_only, &surface, &Coloring::Unlit(color));
    // Culling the front faces of a cube seen from outside leaves its inside (back faces).
    assert!(fb.color().iter().any(|&c| c == illume_raster::rgba8(color)));
    let mut all = Framebuffer::new(32, 32);
    all.clear(Vec4::ZERO);
    draw(
        &mut all,
        &DrawState::default(),
        &surface,
        &Coloring::Unlit(color),
    );
    let count = |f: &Framebuffer| f.color().iter().filter(|&&c| c != [0, 0, 0, 0]).count();
    assert_eq!(count(&fb), count(&all), "same silhouette either way");
}

proptest! {
    /// Random non-degenerate triangles and lights: every drawn pixel has every channel in
    /// 0..=255 by construction, and Phong never draws a pixel that Gouraud does not.
    #[test]
    fn every_path_covers_the_same_pixels(
        ax in -1.5f32..1.5, ay in -1.5f32..1.5, bx in -1.5f32..1.5, by in -1.5f32..1.5,
        cx in -1.5f32..1.5, cy in -1.5f32..1.5, lx in -1f32..1.0, ly in -1f32..1.0,
    ) {
        let mesh = Mesh {
            positions: vec![Vec3::new(ax, ay, 0.0), Vec3::new(bx, by, 0.0), Vec3::new(cx, cy, 0.3)],
            normals: vec![Vec3::Z, Vec3::new(0.3, 0.0, 1.0), Vec3::new(0.0, -0.4, 1.0)],
            triangles: vec![[0, 1, 2]],
        };
        let mut lighting = constant_lighting(true);
        lighting.add_light(&Light { position: Vec4::new(lx, ly, 1.0, 1.0), ..Light::gl_default(0) }, Mat4::IDENTITY);
        let depths: Vec<Vec<u32>> = [ShadeModel::Flat, ShadeModel::Smooth, ShadeModel::Phong]
            .into_iter()
            .map(|s| render(&mesh, s, NormalSource::Mesh, &lighting).depth().to_vec())
            .collect();
        prop_assert_eq!(&depths[0], &depths[1]);
        prop_assert_eq!(&depths[1], &depths[2]);
    }
}
