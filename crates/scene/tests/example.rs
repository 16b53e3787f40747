//! The format's own example and a minimal file: documented values and every default.

use std::path::Path;
use std::sync::Arc;

use illume_light::Light;
use illume_material::{ColorMaterial, LightModel, Material};
use illume_math::{Vec3, Vec4};
use illume_raster::CullFace;
use illume_scene::{LightSpace, MeshSource, Projection, Shape, Transform, load, parse};
use illume_shade::{NormalSource, ShadeModel};

fn data(name: &str) -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name)
}

#[test]
fn the_format_example_gives_its_documented_values() {
    let scene = load(&data("example.toml")).unwrap();

    assert_eq!((scene.output.width, scene.output.height), (640, 480));
    assert_eq!(scene.output.background, Vec4::new(0.1, 0.1, 0.15, 1.0));

    assert_eq!(scene.camera.eye, Vec3::new(6.0, 5.0, 8.0));
    assert_eq!(scene.camera.center, Vec3::new(0.0, 0.5, 0.0));
    assert_eq!(scene.camera.up, Vec3::Y);
    assert_eq!(
        scene.camera.projection,
        Projection::Perspective {
            fovy: 45.0,
            near: 1.0,
            far: 50.0
        }
    );

    let model = LightModel {
        ambient: Vec4::new(0.1, 0.1, 0.1, 1.0),
        local_viewer: true,
        two_side: false,
        separate_specular: false,
    };
    assert_eq!(scene.light_model, model);

    assert_eq!(scene.lights.len(), 2);
    let l0 = &scene.lights[0];
    assert_eq!((l0.id, l0.frame, l0.enabled), (0, LightSpace::World, true));
    assert_eq!(
        l0.light,
        Light {
            position: Vec4::new(-3.0, 8.0, 2.0, 1.0),
            ..Light::gl_default(0)
        }
    );
    let l1 = &scene.lights[1];
    assert_eq!((l1.id, l1.frame, l1.enabled), (1, LightSpace::World, true));
    let expected = Light {
        ambient: Vec4::new(0.0, 0.0, 0.0, 1.0),
        diffuse: Vec4::new(0.9, 0.8, 0.3, 1.0),
        specular: Vec4::ONE,
        position: Vec4::new(2.0, 6.0, 4.0, 1.0),
        spot_direction: Vec3::new(-2.0, -6.0, -4.0),
        spot_exponent: 8.0,
        spot_cutoff: 25.0,
        constant_attenuation: 1.0,
        linear_attenuation: 0.05,
        quadratic_attenuation: 0.0,
    };
    assert_eq!(l1.light, expected);

    assert_eq!(scene.objects.len(), 2);
    let floor = &scene.objects[0];
    assert_eq!(floor.name.as_deref(), Some("floor"));
    assert_eq!(floor.source, MeshSource::Shape("plane".into()));
    assert_eq!(
        *floor.mesh,
        Shape::Plane {
            size: 12.0,
            divisions: 2
        }
        .mesh()
    );
    assert_eq!(floor.mesh.triangles.len(), 2 * 2 * 2);
    assert_eq!(floor.shading, ShadeModel::Phong);
    let floor_material = Material {
        ambient: Vec4::new(0.3, 0.5, 0.3, 1.0),
        diffuse: Vec4::new(0.3, 0.6, 0.3, 1.0),
        specular: Vec4::new(0.2, 0.2, 0.2, 1.0),
        emission: Vec4::new(0.0, 0.0, 0.0, 1.0),
        shininess: 20.0,
    };
    assert_eq!(floor.material, floor_material);
    assert_eq!(floor.back_material, floor_material);
    assert!(floor.transform.is_empty());

    let teapot = &scene.objects[1];
    assert_eq!(teapot.name.as_deref(), Some("teapot"));
    assert_eq!(teapot.source, MeshSource::Shape("teapot".into()));
    assert_eq!(*teapot.mesh, illume_mesh::teapot(1.2, 8));
    assert_eq!(
        teapot.transform,
        vec![
            Transform::Translate(Vec3::new(0.0, 1.5, 0.0)),
            Transform::Rotate {
                angle: 40.0,
                axis: Vec3::Y
            },
        ]
    );
    assert_eq!(teapot.shading, ShadeModel::Smooth);
    assert_eq!(teapot.material.shininess, 80.0);
    assert_eq!(teapot.material.diffuse, Vec4::new(0.8, 0.1, 0.1, 1.0));

    assert_eq!(scene.shadows.len(), 1);
    let shadow = &scene.shadows[0];
    assert_eq!((shadow.receiver, shadow.light), (0, 0));
    assert_eq!(shadow.plane, Vec4::new(0.0, 1.0, 0.0, 0.0));
    assert_eq!(shadow.color, Vec4::new(0.0, 0.0, 0.0, 0.5));
    assert_eq!(shadow.casters, vec![1]);
}

#[test]
fn a_minimal_file_gets_every_default() {
    let scene = parse(
        "[[object]]\nmesh = { shape = \"sphere\" }\n",
        Path::new("min.toml"),
    )
    .unwrap();
    assert_eq!((scene.output.width, scene.output.height), (640, 480));
    assert_eq!(scene.output.background, Vec4::new(0.0, 0.0, 0.0, 1.0));
    assert_eq!(scene.camera.eye, Vec3::ZERO);
    assert_eq!(scene.camera.center, Vec3::new(0.0, 0.0, -1.0));
    assert_eq!(scene.camera.up, Vec3::Y);
    assert_eq!(
        scene.camera.projection,
        Projection::Perspective {
            fovy: 60.0,
            near: 0.1,
            far: 100.0
        }
    );
    assert_eq!(scene.light_model, LightModel::default());
    assert_eq!(scene.light_model.ambient, Vec4::new(0.2, 0.2, 0.2, 1.0));
    assert!(scene.lights.is_empty());
    assert!(scene.shadows.is_empty());

    let object = &scene.objects[0];
    assert_eq!(object.name, None);
    assert_eq!(object.source, MeshSource::Shape("sphere".into()));
    assert_eq!(*object.mesh, illume_mesh::sphere(1.0, 32, 16));
    assert!(object.transform.is_empty());
    assert_eq!(object.shading, ShadeModel::Smooth);
    assert_eq!(object.normals, NormalSource::Mesh);
    assert!(object.normalize);
    assert!(object.lighting);
    assert_eq!(object.cull, CullFace::None);
    assert_eq!(object.material, Material::default());
    assert_eq!(object.material.diffuse, Vec4::new(0.8, 0.8, 0.8, 1.0));
    assert_eq!(object.back_material, Material::default());
    assert_eq!(object.color, None);
    assert_eq!(object.color_material, ColorMaterial::AmbientAndDiffuse);
}

#[test]
fn light_defaults_depend_on_the_id() {
    let scene = parse(
        "[[light]]\nid = 0\n[[light]]\nid = 5\nenabled = false\n",
        Path::new("l.toml"),
    )
    .unwrap();
    let black = Vec4::new(0.0, 0.0, 0.0, 1.0);
    assert_eq!(scene.lights[0].light.diffuse, Vec4::ONE);
    assert_eq!(scene.lights[0].light.specular, Vec4::ONE);
    assert_eq!(scene.lights[1].light.diffuse, black);
    assert_eq!(scene.lights[1].light.specular, black);
    for l in &scene.lights {
        assert_eq!(l.light.ambient, black);
        assert_eq!(l.light.position, Vec4::new(0.0, 0.0, 1.0, 0.0));
        assert_eq!(l.light.spot_direction, Vec3::new(0.0, 0.0, -1.0));
        assert_eq!((l.light.spot_exponent, l.light.spot_cutoff), (0.0, 180.0));
        assert_eq!(
            (
                l.light.constant_attenuation,
                l.light.linear_attenuation,
                l.light.quadratic_attenuation
            ),
            (1.0, 0.0, 0.0)
        );
        assert_eq!(l.frame, LightSpace::World);
    }
    assert!(scene.lights[0].enabled);
    assert!(!scene.lights[1].enabled);
    assert_eq!(scene.lights[1].id, 5);
}

#[test]
fn every_field_can_be_set() {
    let text = r#"
[output]
width = 0x20
height = 1_6
background = [1, 0.5, 0, 0]

[camera]
eye = [0, 0, 5]
center = [0, 0, 0]
up = [0, 1, 0]
frustum = { left = -1, right = 1, bottom = -0.75, top = 0.75, near = 1, far = 50 }

[light_model]
two_side = true
separate_specular = true

[[object]]
name = "box"
mesh = { shape = "cube", size = 2 }
transform = [{ scale = 3 }, { scale = [1, 2, 3] }, { rotate = { axis = [1, 0, 0], angle = -90 } }]
shading = "flat"
normals = "face"
normalize = false
lighting = false
cull = "back"
material = { ambient = [1, 1, 1, 1], emission = [0.1, 0.2, 0.3, 1], shininess = 128 }
back_material = { diffuse = [0, 0, 1, 1] }
color = [0.5, 0.5, 0.5, 1]
color_material = "emission"

[[object]]
name = "ring"
mesh = { shape = "torus", inner = 0.5, outer = 2, sides = 5, rings = 7 }
cull = "front"

[[light]]
id = 7
frame = "ring"

[[light]]
id = 3
frame = "eye"
spot_cutoff = 90
spot_exponent = 128

[[shadow]]
receiver = "ring"
light = 3
plane = [0, 0, 1, 2]
casters = ["box", "ring"]
"#;
    let scene = parse(text, Path::new("all.toml")).unwrap();
    assert_eq!((scene.output.width, scene.output.height), (32, 16));
    assert_eq!(scene.output.background, Vec4::new(1.0, 0.5, 0.0, 0.0));
    assert_eq!(
        scene.camera.projection,
        Projection::Frustum {
            left: -1.0,
            right: 1.0,
            bottom: -0.75,
            top: 0.75,
            near: 1.0,
            far: 50.0
        }
    );
    assert!(
        scene.light_model.two_side
            && scene.light_model.separate_specular
            && !scene.light_model.local_viewer
    );
    let b = &scene.objects[0];
    assert_eq!(
        b.transform,
        vec![
            Transform::Scale(Vec3::splat(3.0)),
            Transform::Scale(Vec3::new(1.0, 2.0, 3.0)),
            Transform::Rotate {
                angle: -90.0,
                axis: Vec3::X
            },
        ]
    );
    assert_eq!(
        (b.shading, b.normals, b.normalize, b.lighting, b.cull),
        (
            ShadeModel::Flat,
            NormalSource::Face,
            false,
            false,
            CullFace::Back
        )
    );
    assert_eq!(b.material.ambient, Vec4::ONE);
    assert_eq!(b.material.diffuse, Material::default().diffuse);
    assert_eq!(b.material.emission, Vec4::new(0.1, 0.2, 0.3, 1.0));
    assert_eq!(b.material.shininess, 128.0);
    // back_material: diffuse given, every other field from `material`.
    assert_eq!(
        b.back_material,
        Material {
            diffuse: Vec4::new(0.0, 0.0, 1.0, 1.0),
            ..b.material
        }
    );
    assert_eq!(b.color, Some(Vec4::new(0.5, 0.5, 0.5, 1.0)));
    assert_eq!(b.color_material, ColorMaterial::Emission);
    assert_eq!(*b.mesh, illume_mesh::cube(2.0));
    assert_eq!(*scene.objects[1].mesh, illume_mesh::torus(0.5, 2.0, 5, 7));
    assert_eq!(scene.objects[1].cull, CullFace::Front);
    assert_eq!(scene.lights[0].frame, LightSpace::Object(1));
    assert_eq!(scene.lights[1].frame, LightSpace::Eye);
    assert_eq!(
        (
            scene.lights[1].light.spot_cutoff,
            scene.lights[1].light.spot_exponent
        ),
        (90.0, 128.0)
    );
    assert_eq!(scene.shadows[0].casters, vec![0, 1]);
    assert_eq!(scene.shadows[0].plane, Vec4::new(0.0, 0.0, 1.0, 2.0));
    assert_eq!(scene.shadows[0].color, Vec4::new(0.2, 0.2, 0.2, 1.0));
}

#[test]
fn ortho_and_shape_defaults() {
    let text = r#"
[camera]
ortho = { left = -4, right = 4, bottom = -3, top = 3, near = 1, far = -50 }
[[object]]
mesh = { shape = "teapot" }
[[object]]
mesh = { shape = "plane" }
[[object]]
mesh = { shape = "cube" }
[[object]]
mesh = { shape = "torus" }
[[object]]
mesh = { shape = "sphere", slices = 3, stacks = 2 }
[[object]]
mesh = { shape = "sphere", slices = 3, stacks = 2 }
"#;
    let scene = parse(text, Path::new("o.toml")).unwrap();
    assert_eq!(
        scene.camera.projection,
        Projection::Ortho {
            left: -4.0,
            right: 4.0,
            bottom: -3.0,
            top: 3.0,
            near: 1.0,
            far: -50.0
        }
    );
    let meshes: Vec<_> = scene.objects.iter().map(|o| (*o.mesh).clone()).collect();
    assert_eq!(meshes[0], illume_mesh::teapot(1.0, 8));
    assert_eq!(meshes[1], illume_mesh::plane(10.0, 1));
    assert_eq!(meshes[2], illume_mesh::cube(1.0));
    assert_eq!(meshes[3], illume_mesh::torus(0.25, 1.0, 16, 32));
    assert_eq!(meshes[4], illume_mesh::sphere(1.0, 3, 2));
    // Identical shapes share one mesh.
    assert!(Arc::ptr_eq(&scene.objects[4].mesh, &scene.objects[5].mesh));
}

#[test]
fn perspective_fields_default_one_by_one() {
    let scene = parse(
        "[camera]\nperspective = { fovy = 30 }\n",
        Path::new("p.toml"),
    )
    .unwrap();
    assert_eq!(
        scene.camera.projection,
        Projection::Perspective {
            fovy: 30.0,
            near: 0.1,
            far: 100.0
        }
    );
    let scene = parse("[camera]\nperspective = { far = 7 }\n", Path::new("p.toml")).unwrap();
    assert_eq!(
        scene.camera.projection,
        Projection::Perspective {
            fovy: 60.0,
            near: 0.1,
            far: 7.0
        }
    );
}

#[test]
fn obj_meshes_are_read_relative_to_the_scene_file_and_shared() {
    let path = data("with_obj.toml");
    let scene = load(&path).unwrap();
    let a = &scene.objects[0];
    assert_eq!(a.source, MeshSource::Obj(data("quad.obj")));
    assert_eq!(a.mesh.triangles.len(), 2);
    assert_eq!(a.mesh.positions.len(), 4);
    assert_eq!(scene.objects[1].source, MeshSource::Obj(data("quad.obj")));
    assert!(Arc::ptr_eq(&a.mesh, &scene.objects[1].mesh));
    assert_eq!(
        scene.objects[1].transform,
        vec![Transform::Scale(Vec3::splat(2.0))]
    );
}

#[test]
fn eye_and_world_frames_win_over_object_names() {
    let text = "[[object]]\nname = \"eye\"\nmesh = { shape = \"cube\" }\n[[light]]\nid = 0\nframe = \"eye\"\n";
    let scene = parse(text, Path::new("f.toml")).unwrap();
    assert_eq!(scene.lights[0].frame, LightSpace::Eye);
}
