//! The tutor's state, commands and exports, natively.

use super::*;

fn ok(reply: &str) -> serde_json::Value {
    let v: serde_json::Value = serde_json::from_str(reply).expect("the reply is JSON");
    assert_eq!(v["ok"], true, "{reply}");
    v
}

#[test]
fn the_frame_is_render_of_the_exported_scene_file() {
    let mut tutor = Tutor::new();
    for command in [
        r#"{"cmd":"view"}"#,
        r#"{"cmd":"option","name":"shading","value":"phong"}"#,
        r#"{"cmd":"option","name":"shadow","value":"on"}"#,
        r#"{"cmd":"option","name":"model","value":"torus"}"#,
        r#"{"cmd":"option","name":"frame","value":"object"}"#,
        r#"{"cmd":"set","param":"l0.spot_cutoff","value":30}"#,
    ] {
        ok(&tutor.command(command));
        let frame = tutor.render().to_vec();
        let scene = illume_scene::parse(&tutor.export_toml(), std::path::Path::new("t.toml"))
            .expect("the export parses");
        let want = illume_render::render(&scene);
        assert_eq!(frame, want.pixels.concat(), "after {command}");
    }
}

#[test]
fn numbers_change_the_picture_and_stay_in_gl_ranges() {
    let mut tutor = Tutor::new();
    let before = tutor.render().to_vec();
    ok(&tutor.command(r#"{"cmd":"drag","param":"l0.position.0","start":2.0,"steps":-40}"#));
    assert_eq!(tutor.state().lights[0].position[0], 0.0);
    assert_ne!(tutor.render(), &before[..]);
    ok(&tutor.command(r#"{"cmd":"set","param":"mat.shininess","value":500}"#));
    assert_eq!(tutor.state().material.shininess, 128.0);
    // The cutoff steps from 90 to 180 and back.
    ok(&tutor.command(r#"{"cmd":"drag","param":"l0.spot_cutoff","start":180,"steps":-1}"#));
    assert_eq!(tutor.state().lights[0].spot_cutoff, 90.0);
    ok(&tutor.command(r#"{"cmd":"drag","param":"l0.spot_cutoff","start":90,"steps":1}"#));
    assert_eq!(tutor.state().lights[0].spot_cutoff, 180.0);
    let reply = tutor.command(r#"{"cmd":"set","param":"l9.diffuse.0","value":1}"#);
    assert!(reply.contains("\"ok\":false"), "{reply}");
    // All three attenuations zero is refused by the format: the last one stays.
    for k in 0..3 {
        tutor.command(&format!(
            r#"{{"cmd":"set","param":"l0.attenuation.{k}","value":0}}"#
        ));
    }
    assert_eq!(tutor.state().lights[0].attenuation, [1.0, 0.0, 0.0]);
}

#[test]
fn toggles_change_the_picture() {
    let mut tutor = Tutor::new();
    let smooth = tutor.render().to_vec();
    for (name, value) in [
        ("shading", "phong"),
        ("shading", "flat"),
        ("normals", "face"),
        ("viewer", "local"),
        ("frame", "eye"),
        ("floor", "on"),
        ("shadow", "on"),
        ("model", "sphere"),
        ("preset", "gold"),
        ("specular", "reflection"),
        ("light", "0 off"),
    ] {
        let mut t = Tutor::new();
        ok(&t.command(&format!(
            r#"{{"cmd":"option","name":"{name}","value":"{value}"}}"#
        )));
        assert_ne!(t.render(), &smooth[..], "{name} = {value}");
    }
    // LIGHT1 on with GL's defaults adds nothing: black diffuse and specular.
    ok(&tutor.command(r#"{"cmd":"option","name":"light","value":"1 on"}"#));
    assert_eq!(tutor.render(), &smooth[..]);
}

#[test]
fn exports_import_back_to_the_same_state() {
    let mut tutor = Tutor::new();
    for c in [
        r#"{"cmd":"option","name":"shadow","value":"on"}"#,
        r#"{"cmd":"option","name":"model","value":"sphere"}"#,
        r#"{"cmd":"option","name":"preset","value":"ruby"}"#,
        r#"{"cmd":"option","name":"light","value":"3 on"}"#,
        r#"{"cmd":"set","param":"l3.diffuse.1","value":0.5}"#,
        r#"{"cmd":"set","param":"tess.0","value":7}"#,
        r#"{"cmd":"orbit","azimuth":30,"elevation":10}"#,
    ] {
        ok(&tutor.command(c));
    }
    let (state, notes) = import(&tutor.export_toml()).expect("imports");
    assert_eq!(&state, tutor.state());
    assert_eq!(
        notes,
        ["the plane is the tutor's floor (10 x 10 at y = -1, its material)"]
    );
    let c = tutor.export_c();
    assert!(c.contains("int main(int argc, char **argv)") && c.contains("glLightfv(GL_LIGHT3"));
}

#[test]
fn a_bad_file_is_refused_with_its_line() {
    let mut tutor = Tutor::new();
    let reply = tutor.command(
        &serde_json::json!({"cmd": "import", "text": "[[light]]\nid = 0\nspot_cutoff = 95.0\n"})
            .to_string(),
    );
    let v: serde_json::Value = serde_json::from_str(&reply).expect("JSON");
    assert_eq!(v["ok"], false);
    let e = v["error"].as_str().unwrap_or_default();
    assert!(
        e.contains("dropped.toml:3") && e.contains("spot_cutoff"),
        "{e}"
    );
}

#[test]
fn every_catalogue_scene_imports_to_a_valid_state() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples");
    for entry in illume_scene::catalogue(std::path::Path::new(dir)).expect("the catalogue") {
        let text = std::fs::read_to_string(&entry.path).expect("reads");
        if text.contains("obj =") {
            continue; // meshes from files: the page has no file system
        }
        let (state, _) = import(&text).unwrap_or_else(|e| panic!("{}: {e}", entry.path.display()));
        Tutor::with_state(state).scene();
    }
}

#[test]
fn the_probe_finds_the_object_under_the_centre() {
    let s = State::default();
    let p = probe(&s, 256.0, 256.0).expect("the teapot is in the middle");
    assert_eq!(p.surface, "object");
    let n = illume_math::Vec3::from(p.n);
    assert!((n.length() - 1.0).abs() < 1e-4);
    assert!(n.z > 0.5, "it faces the camera: {n:?}");
    let l = &p.lights[0];
    let r = illume_math::Vec3::from(l.r);
    assert!(
        (r.dot(n) - l.n_dot_l).abs() < 1e-5,
        "r and l make the same angle with n"
    );
    assert!(probe(&s, 2.0, 2.0).is_none(), "the corner is background");
    let w = world_view(&s);
    assert_eq!(w.lights.len(), 1);
    assert!(!w.edges.is_empty());
}

#[test]
fn the_reflection_term_is_drawn_alike_by_render_and_by_the_gl_context() {
    let mut tutor = Tutor::new();
    ok(&tutor.command(r#"{"cmd":"option","name":"specular","value":"reflection"}"#));
    ok(&tutor.command(r#"{"cmd":"option","name":"viewer","value":"local"}"#));
    assert!(tutor.export_toml().contains("specular = \"reflection\""));
    let frame = tutor.render().to_vec();
    let scene = tutor.scene().clone();
    let mut gl = illume_gl::Context::new(scene.output.width, scene.output.height);
    illume_render::draw_scene(&mut gl, &scene);
    let mut pixels = Vec::new();
    gl.read_top_down(&mut pixels);
    assert_eq!(pixels.concat(), frame);
    assert!(tutor.export_c().contains("ILLUME_REFLECTION"));
    let (state, _) = import(&tutor.export_toml()).expect("imports");
    assert!(state.reflection);
}

#[test]
fn a_change_the_format_refuses_is_undone() {
    let mut tutor = Tutor::new();
    for c in 0..3 {
        ok(&tutor.command(&format!(
            r#"{{"cmd":"set","param":"l0.position.{c}","value":0}}"#
        )));
    }
    // The fourth zero would make the position (0, 0, 0, 0).
    let reply = tutor.command(r#"{"cmd":"set","param":"l0.position.3","value":0}"#);
    assert!(
        reply.contains("\"ok\":false") && reply.contains("position"),
        "{reply}"
    );
    assert_eq!(tutor.state().lights[0].position, [0.0, 0.0, 0.0, 1.0]);
    assert!(!tutor.render().is_empty());
}
