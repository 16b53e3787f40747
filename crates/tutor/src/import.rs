//! Importing a scene file dropped on the page.
//!
//! The file is validated by illume-scene (its errors name the line and the field) and
//! then read into the tutor's [`State`]: a file the tutor exported comes back exactly;
//! from any other scene the tutor takes what it can show (the camera, the light model,
//! the lights, the first object that is one of its models, a plane as the floor, the
//! first shadow) and says in its notes what it left out or changed.

use illume_scene::{LightSpace, MeshSource, Projection, Scene, Transform};
use illume_shade::{NormalSource, ShadeModel};

use crate::state::{LightFrame, LightState, MaterialState, Model, Shading, State};

fn rgba(v: illume_math::Vec4) -> [f32; 4] {
    v.to_array()
}

/// The scene file `text` as a tutor state, with notes on what did not fit; or the
/// scene parser's error message.
pub fn import(text: &str) -> Result<(State, Vec<String>), String> {
    let path = std::path::Path::new("dropped.toml");
    let scene = illume_scene::parse(text, path).map_err(|e| e.message.clone())?;
    let table: toml::Table = text.parse().map_err(|e| format!("dropped.toml: {e}"))?;
    let mut notes = Vec::new();
    let mut s = State {
        floor: false,
        shadow: false,
        ..State::default()
    };
    read_scene(&scene, &table, &mut s, &mut notes);
    // What the tutor draws must be a valid scene too.
    illume_scene::parse(&s.to_toml(), path)
        .map_err(|e| format!("dropped.toml cannot be shown by the tutor: {}", e.message))?;
    Ok((s, notes))
}

fn read_scene(scene: &Scene, table: &toml::Table, s: &mut State, notes: &mut Vec<String>) {
    let out = scene.output;
    let (w, h) = (out.width.clamp(16, 1024), out.height.clamp(16, 1024));
    if (w, h) != (out.width, out.height) {
        notes.push(format!(
            "[output] {}x{} shown at {w}x{h} (the tutor draws 16..=1024 pixels a side)",
            out.width, out.height
        ));
    }
    (s.width, s.height) = (w, h);
    s.background = rgba(out.background);
    let c = scene.camera;
    s.eye = c.eye.to_array();
    s.center = c.center.to_array();
    if c.up != illume_math::Vec3::Y {
        notes.push("[camera] up replaced by (0, 1, 0)".to_owned());
    }
    match c.projection {
        Projection::Perspective { fovy, near, far } => {
            (s.fovy, s.near, s.far) = (fovy, near, far);
        }
        _ => notes.push("[camera] ortho/frustum replaced by the tutor's perspective".to_owned()),
    }
    if !crate::camera::valid(s.eye, s.center) {
        notes.push("[camera] looking straight up or down: the tutor's eye used".to_owned());
        let d = State::default();
        (s.eye, s.center) = (d.eye, d.center);
    }
    let lm = scene.light_model;
    s.model_ambient = rgba(lm.ambient);
    s.local_viewer = lm.local_viewer;
    s.two_side = lm.two_side;
    s.reflection = scene.specular_model == illume_material::SpecularModel::Reflection;
    if lm.separate_specular {
        notes.push("[light_model] separate_specular is not shown by the tutor: off".to_owned());
    }

    // The object: the first with a model the tutor has; the floor: the first plane.
    let objects: Vec<(usize, &toml::Table)> = table
        .get("object")
        .and_then(|o| o.as_array())
        .map(|a| {
            a.iter()
                .enumerate()
                .filter_map(|(i, o)| o.as_table().map(|t| (i, t)))
                .collect()
        })
        .unwrap_or_default();
    let mesh_table = |i: usize| {
        objects
            .iter()
            .find(|(j, _)| *j == i)
            .and_then(|(_, t)| t.get("mesh"))
            .and_then(|m| m.as_table())
    };
    // A built-in shape's name; OBJ files (and meshes built in code) have none.
    let shape_of = |i: usize| match &scene.objects[i].source {
        MeshSource::Shape(name) => Some(name.as_str()),
        _ => None,
    };
    let object =
        (0..scene.objects.len()).find(|&i| shape_of(i).and_then(Model::from_name).is_some());
    let floor = (0..scene.objects.len()).find(|&i| shape_of(i) == Some("plane"));
    for i in 0..scene.objects.len() {
        if Some(i) != object && Some(i) != floor {
            let name = scene.objects[i].name.as_deref().unwrap_or("(unnamed)");
            notes.push(format!(
                "[[object]] {name} left out (the tutor shows one object and a floor)"
            ));
        }
    }
    if let Some(i) = object {
        let o = &scene.objects[i];
        let model = shape_of(i)
            .and_then(Model::from_name)
            .unwrap_or(Model::Teapot);
        s.model = model;
        let m = mesh_table(i);
        let int = |key: &str, default: u32| {
            m.and_then(|m| m.get(key))
                .and_then(|v| v.as_integer())
                .and_then(|v| u32::try_from(v).ok())
                .unwrap_or(default)
        };
        let [da, db] = model.default_tessellation();
        s.tessellation = match model {
            Model::Teapot => [int("subdivisions", 8), db],
            Model::Sphere => [int("slices", 32), int("stacks", 16)],
            Model::Torus => [int("sides", 16), int("rings", 32)],
            Model::Cube => [da, db],
        };
        s.clamp_tessellation();
        if let Some(m) = m {
            let sizes = ["size", "radius", "inner", "outer"];
            if sizes.iter().any(|k| m.contains_key(*k)) && s.shape().mesh() != *o.mesh {
                notes.push(format!(
                    "[[object]] {}: its size replaced by the tutor's (teapot 1, sphere 1, torus 0.3/0.7, cube 1.5)",
                    model.name()
                ));
            }
        }
        read_transform(&o.transform, s, notes);
        s.shading = match o.shading {
            ShadeModel::Flat => Shading::Flat,
            ShadeModel::Smooth => Shading::Smooth,
            ShadeModel::Phong => Shading::Phong,
        };
        s.face_normals = o.normals == NormalSource::Face;
        let mat = o.material;
        s.material = MaterialState {
            ambient: rgba(mat.ambient),
            diffuse: rgba(mat.diffuse),
            specular: rgba(mat.specular),
            emission: rgba(mat.emission),
            shininess: mat.shininess,
        };
        if o.back_material != o.material {
            notes.push(
                "[[object]] back_material: the tutor uses the front material for both".to_owned(),
            );
        }
        if o.color.is_some()
            || !o.lighting
            || !o.normalize
            || o.cull != illume_raster::CullFace::None
        {
            notes.push(
                "[[object]] color, lighting, normalize and cull: the tutor's defaults".to_owned(),
            );
        }
    } else {
        notes.push("no teapot, sphere, torus or cube in the file: the tutor's teapot".to_owned());
    }
    if let Some(i) = floor {
        s.floor = true;
        let divisions = mesh_table(i)
            .and_then(|m| m.get("divisions"))
            .and_then(|v| v.as_integer())
            .and_then(|v| u32::try_from(v).ok())
            .unwrap_or(1);
        s.floor_divisions = divisions.clamp(1, 128);
        notes.push("the plane is the tutor's floor (10 x 10 at y = -1, its material)".to_owned());
    }

    for (id, slot) in s.lights.iter_mut().enumerate() {
        *slot = LightState::gl_default(id as u8);
    }
    let mut frame = None;
    for l in &scene.lights {
        let g = &l.light;
        s.lights[usize::from(l.id)] = LightState {
            enabled: l.enabled,
            ambient: rgba(g.ambient),
            diffuse: rgba(g.diffuse),
            specular: rgba(g.specular),
            position: g.position.to_array(),
            spot_direction: g.spot_direction.to_array(),
            spot_cutoff: g.spot_cutoff,
            spot_exponent: g.spot_exponent,
            attenuation: [
                g.constant_attenuation,
                g.linear_attenuation,
                g.quadratic_attenuation,
            ],
        };
        let f = match l.frame {
            LightSpace::Eye => LightFrame::Eye,
            LightSpace::World => LightFrame::World,
            LightSpace::Object(i) if Some(i) == object => LightFrame::Object,
            LightSpace::Object(_) => {
                notes.push(format!(
                    "light {}: its object's frame replaced by the world's",
                    l.id
                ));
                LightFrame::World
            }
        };
        match frame {
            None => frame = Some(f),
            Some(first) if first != f => {
                notes.push(format!(
                    "light {}: the tutor puts every light in one frame, light {}'s",
                    l.id, scene.lights[0].id
                ));
            }
            Some(_) => {}
        }
    }
    s.frame = frame.unwrap_or(LightFrame::World);

    if let Some(sh) = scene.shadows.first() {
        if floor == Some(sh.receiver) {
            s.shadow = true;
            s.shadow_light = sh.light;
            s.shadow_color = rgba(sh.color);
        } else {
            notes.push("[[shadow]] on something other than the floor left out".to_owned());
        }
    }
    if scene.shadows.len() > 1 {
        notes.push("only the first [[shadow]] is shown".to_owned());
    }
}

/// The tutor's object transform is `glTranslatef(t); glRotatef(angle, 0, 1, 0)`.
fn read_transform(steps: &[Transform], s: &mut State, notes: &mut Vec<String>) {
    s.translate = [0.0; 3];
    s.rotate = 0.0;
    let mut rest = steps;
    if let [Transform::Translate(t), tail @ ..] = rest {
        s.translate = t.to_array();
        rest = tail;
    }
    if let [Transform::Rotate { angle, axis }, tail @ ..] = rest
        && axis.x == 0.0
        && axis.z == 0.0
        && axis.y > 0.0
    {
        s.rotate = *angle;
        rest = tail;
    }
    if !rest.is_empty() {
        notes.push(
            "[[object]] transform: the tutor keeps one glTranslatef and one glRotatef about y"
                .to_owned(),
        );
    }
}
