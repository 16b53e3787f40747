//! The scene types' `Default`s and constructors are the parser's defaults: a scene built in
//! code and the same scene written as TOML with every field left out are equal.

use std::path::Path;

use illume_scene::{Object, Scene, SceneLight, Shadow, parse};

fn parsed(text: &str) -> Scene {
    parse(text, Path::new("defaults.toml")).expect("the scene parses")
}

#[test]
fn the_empty_file_is_the_default_scene() {
    let (file, code) = (parsed(""), Scene::default());
    assert_eq!(file.output, code.output);
    assert_eq!(file.camera, code.camera);
    assert_eq!(file.light_model, code.light_model);
    assert!(file.lights.is_empty() && file.objects.is_empty() && file.shadows.is_empty());
}

#[test]
fn an_empty_perspective_is_the_default_projection() {
    let file = parsed("[camera]\nperspective = {}\n");
    assert_eq!(file.camera, Scene::default().camera);
}

#[test]
fn a_light_with_only_an_id_is_scene_light_new() {
    for id in 0..=7u8 {
        let file = parsed(&format!("[[light]]\nid = {id}\n"));
        assert_eq!(file.lights[0], SceneLight::new(id).unwrap(), "light {id}");
    }
    assert_eq!(SceneLight::new(8), None);
}

#[test]
fn an_object_with_only_a_mesh_is_object_new() {
    let file = parsed("[[object]]\nmesh = { shape = \"cube\" }\n");
    let (f, c) = (&file.objects[0], Object::new(file.objects[0].mesh.clone()));
    assert_eq!(f.mesh, c.mesh);
    assert_eq!(f.name, c.name);
    assert_eq!(f.transform, c.transform);
    assert_eq!(f.shading, c.shading);
    assert_eq!(f.normals, c.normals);
    assert_eq!(f.normalize, c.normalize);
    assert_eq!(f.lighting, c.lighting);
    assert_eq!(f.cull, c.cull);
    assert_eq!(f.material, c.material);
    assert_eq!(f.back_material, c.back_material);
    assert_eq!(f.color, c.color);
    assert_eq!(f.color_material, c.color_material);
    assert_eq!(c.source, illume_scene::MeshSource::Built);
}

#[test]
fn a_shadow_with_only_its_receiver_and_light_is_shadow_new() {
    let file = parsed(
        "[[light]]\nid = 0\nposition = [0.0, 5.0, 0.0, 1.0]\n\
         [[object]]\nname = \"floor\"\nmesh = { shape = \"plane\" }\n\
         [[object]]\nname = \"ball\"\nmesh = { shape = \"sphere\" }\n\
         [[shadow]]\nreceiver = \"floor\"\nlight = 0\n",
    );
    assert_eq!(file.shadows[0], Shadow::new(0, 0, vec![1]));
}
