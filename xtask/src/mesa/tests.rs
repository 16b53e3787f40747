//! Tests of the Mesa backend. They need Mesa (libosmesa6); without it each one
//! checks that the failure is the documented message.

use illume::light::Light;
use illume::material::{ColorMaterial, LightModel, Material};
use illume::math::{DVec4, Vec3, Vec4};
use illume::mesh::Mesh;
use illume::scene::{
    Camera, LightSpace, MeshSource, Object, Output, Projection, Scene, SceneLight, Shadow,
    Transform,
};
use illume::shade::ShadeModel;

use super::draw::shadow_matrix;
use illume_mesa::{ColorFormat, GluPath, MesaContext as Mesa, OSMESA_MISSING as MISSING};

use super::c;
use super::lit::{CaseJ, LightJ, MaterialJ, ModelJ, VertexJ, light_with_mesa, reference};
use super::render_scene;

/// A context, or `None` after checking that the error is the documented "not installed" one.
fn mesa(w: u32, h: u32) -> Option<Mesa> {
    match Mesa::new(w, h, ColorFormat::Rgba8) {
        Ok(m) => Some(m),
        Err(e) => {
            assert!(
                format!("{e:#}").contains(MISSING),
                "unexpected error: {e:#}"
            );
            None
        }
    }
}

fn object(name: &str, mesh: Mesh, material: Material) -> Object {
    Object {
        name: Some(name.to_string()),
        source: MeshSource::Shape(name.to_string()),
        material,
        back_material: material,
        ..Object::new(mesh)
    }
}

/// Looking straight down at a 4 x 4 floor (ortho, 3 x 3 visible), a headlight along the view.
fn floor_scene(w: u32, h: u32, diffuse: Vec4) -> Scene {
    let material = Material {
        diffuse,
        ..Material::default()
    };
    Scene {
        output: Output {
            width: w,
            height: h,
            background: Vec4::new(0.0, 0.0, 0.0, 1.0),
        },
        camera: Camera {
            eye: Vec3::new(0.0, 5.0, 0.0),
            center: Vec3::ZERO,
            up: Vec3::new(0.0, 0.0, -1.0),
            projection: Projection::Ortho {
                left: -1.5,
                right: 1.5,
                bottom: -1.5,
                top: 1.5,
                near: 1.0,
                far: 10.0,
            },
        },
        light_model: LightModel::default(),
        specular_model: illume::material::SpecularModel::HalfVector,
        lights: vec![SceneLight {
            id: 0,
            light: Light::gl_default(0),
            frame: LightSpace::Eye,
            enabled: true,
        }],
        objects: vec![object("floor", illume::mesh::plane(4.0, 4), material)],
        shadows: Vec::new(),
    }
}

/// The rotation part of SGI GLU's `gluLookAt`, column-major, computed as its source
/// does: in `float`, `forward = normalize(center - eye)`, `side = normalize(forward x
/// up)`, `up' = side x forward`, rows `(side, up', -forward)`. `normalize` divides by
/// `sqrt` of the squared length (computed in double, stored in float).
fn look_at_f32(eye: [f32; 3], center: [f32; 3], up: [f32; 3]) -> [f32; 16] {
    fn normalize(v: &mut [f32; 3]) {
        let r = f64::from(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt() as f32;
        if r != 0.0 {
            for c in v.iter_mut() {
                *c /= r;
            }
        }
    }
    fn cross(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    }
    let mut f = [center[0] - eye[0], center[1] - eye[1], center[2] - eye[2]];
    normalize(&mut f);
    let mut s = cross(f, up);
    normalize(&mut s);
    let u = cross(s, f);
    [
        s[0], u[0], -f[0], 0.0, s[1], u[1], -f[1], 0.0, s[2], u[2], -f[2], 0.0, 0.0, 0.0, 0.0, 1.0,
    ]
}

fn px(img: &image::RgbaImage, x: u32, y: u32) -> [u8; 4] {
    img.get_pixel(x, y).0
}

#[test]
fn glu_is_the_real_library_and_matches_its_formula() {
    let Some(m) = mesa(4, 4) else { return };
    assert_eq!(m.glu_path(), GluPath::Real);
    let gl = m.fns();
    gl.glMatrixMode(c::MODELVIEW);
    gl.glLoadIdentity();
    m.look_at([6.0, 5.0, 8.0], [0.0, 0.5, 0.0], [0.0, 1.0, 0.0]);
    let real = gl.get_matrix(c::MODELVIEW_MATRIX);
    assert_ne!(real[0], 1.0, "gluLookAt left the modelview alone");
    let rot = look_at_f32([6.0, 5.0, 8.0], [0.0, 0.5, 0.0], [0.0, 1.0, 0.0]);
    for k in 0..12 {
        assert_eq!(real[k], f64::from(rot[k]), "element {k}");
    }
}

#[test]
fn lit_floor_has_the_hand_computed_colour_and_row_zero_is_the_top() {
    if mesa(1, 1).is_none() {
        return;
    }
    let mut s = floor_scene(30, 20, Vec4::new(0.5, 0.25, 0.125, 1.0));
    // An unlit red bar over the top third of the view (world -z is up in the image).
    let mut bar = object("bar", illume::mesh::plane(4.0, 1), Material::default());
    bar.lighting = false;
    bar.color = Some(Vec4::new(1.0, 0.0, 0.0, 1.0));
    bar.transform = vec![Transform::Translate(Vec3::new(0.0, 0.5, -3.0))];
    s.objects.push(bar);
    let img = render_scene(&s).expect("renders");
    assert_eq!((img.width(), img.height()), (30, 20));
    // 0.2 * 0.2 + 0.5 * 1 = 0.54 -> 137.7; 0.29 -> 73.95; 0.165 -> 42.075.
    assert_eq!(px(&img, 15, 18), [138, 74, 42, 255]);
    assert_eq!(px(&img, 15, 1), [255, 0, 0, 255]);
}

#[test]
fn phong_equals_smooth_where_the_lit_colour_is_constant() {
    if mesa(1, 1).is_none() {
        return;
    }
    let mut s = floor_scene(24, 24, Vec4::new(0.7, 0.6, 0.2, 1.0));
    s.objects[0].material.specular = Vec4::new(0.5, 0.5, 0.5, 1.0);
    s.objects[0].material.shininess = 10.0;
    s.light_model.separate_specular = true;
    let smooth = render_scene(&s).expect("renders");
    s.objects[0].shading = ShadeModel::Phong;
    let phong = render_scene(&s).expect("renders");
    for (a, b) in smooth.pixels().zip(phong.pixels()) {
        for k in 0..4 {
            assert!(a.0[k].abs_diff(b.0[k]) <= 1, "smooth {a:?} vs phong {b:?}");
        }
    }
    // Specular at full (n.h = 1): 0.04 + 0.7 + 0.5 clamps to 1 in red.
    assert_eq!(px(&phong, 12, 12)[0], 255);
}

#[test]
fn phong_shader_compiles_with_every_feature() {
    let Some(m) = mesa(4, 4) else { return };
    let mut s = floor_scene(4, 4, Vec4::ONE);
    s.light_model = LightModel {
        ambient: Vec4::splat(0.1),
        local_viewer: true,
        two_side: true,
        separate_specular: true,
    };
    let mut spot = Light::gl_default(3);
    spot.position = Vec4::new(1.0, 2.0, 3.0, 1.0);
    spot.spot_cutoff = 30.0;
    spot.linear_attenuation = 0.5;
    s.lights.push(SceneLight {
        id: 3,
        light: spot,
        frame: LightSpace::World,
        enabled: true,
    });
    for normalize in [false, true] {
        let (vs, fs) = super::phong::sources(&s, normalize);
        assert!(fs.contains("gl_LightSource[3]") && fs.contains("gl_BackMaterial"));
        m.program(&vs, &fs).expect("compiles and links");
    }
}

#[test]
fn shadow_darkens_each_receiver_pixel_once() {
    if mesa(1, 1).is_none() {
        return;
    }
    let mut s = floor_scene(30, 30, Vec4::new(0.8, 0.8, 0.8, 1.0));
    s.lights.push(SceneLight {
        id: 1,
        light: Light {
            position: Vec4::new(0.0, 1.0, 0.0, 0.0),
            ..Light::gl_default(1)
        },
        frame: LightSpace::World,
        enabled: true,
    });
    // A cube above the middle: its top and bottom faces both project onto the same pixels.
    let mut cube = object("cube", illume::mesh::cube(1.0), Material::default());
    cube.transform = vec![Transform::Translate(Vec3::new(0.0, -10.0, 0.0))];
    s.objects.push(cube);
    s.shadows.push(Shadow {
        receiver: 0,
        light: 1,
        plane: Vec4::new(0.0, 1.0, 0.0, 0.0),
        color: Vec4::new(0.0, 0.0, 1.0, 0.5),
        casters: vec![1],
    });
    // The cube lies beyond the far plane; light 1 (directional, +y, black) projects it straight
    // onto y = 0: a 10 x 10 pixel square in the middle.
    let img = render_scene(&s).expect("renders");
    let floor = px(&img, 2, 2);
    assert_eq!(floor, [214, 214, 214, 255]); // 0.2 * 0.2 + 0.8 = 0.84 -> 214.2
    // Blended once: 0.5 * blue + 0.5 * floor (twice would give about 53 in red).
    for (x, y) in [(15, 15), (11, 11), (18, 18)] {
        let p = px(&img, x, y);
        assert!(
            (106..=108).contains(&p[0]) && p[0] == p[1] && (233..=235).contains(&p[2]),
            "got {p:?} at ({x}, {y})"
        );
    }
    assert_eq!(px(&img, 25, 15), floor);
}

#[test]
fn shadow_matrix_flattens_onto_the_plane_and_kills_the_light() {
    let plane = DVec4::new(0.0, -1.0, 0.0, 0.0); // oriented away from the light: flipped
    let light = DVec4::new(1.0, 4.0, 2.0, 1.0);
    let m = illume::math::DMat4::from_cols_array(&shadow_matrix(plane, light).expect("P.L != 0"));
    assert_eq!(m * light, DVec4::ZERO);
    let x = m * DVec4::new(3.0, 2.0, -1.0, 1.0);
    assert!(x.w > 0.0 && (x.y / x.w).abs() < 1e-12);
    assert!(shadow_matrix(plane, DVec4::new(1.0, 0.0, 1.0, 1.0)).is_none());
}

fn hand_case(two_side: bool, separate_specular: bool) -> CaseJ {
    let mat = |d: f64| MaterialJ {
        ambient: [0.2, 0.2, 0.2, 1.0],
        diffuse: [d, d, d, 0.5],
        specular: [0.5, 0.25, 1.0, 1.0],
        emission: [0.0, 0.0, 0.1, 1.0],
        shininess: 1.0,
    };
    let light = LightJ {
        ambient: [0.0, 0.0, 0.0, 1.0],
        diffuse: [1.0, 1.0, 1.0, 1.0],
        specular: [1.0, 1.0, 1.0, 1.0],
        position: [0.0, 0.0, 1.0, 0.0],
        spot_direction: [0.0, 0.0, -1.0],
        spot_exponent: 0.0,
        spot_cutoff: 180.0,
        constant_attenuation: 1.0,
        linear_attenuation: 0.0,
        quadratic_attenuation: 0.0,
    };
    let vertex = |back_facing| VertexJ {
        position: [0.5, -0.5, -3.0],
        normal: [0.0, 0.6, 0.8],
        back_facing,
        color: [0.0; 4],
    };
    CaseJ {
        lights: vec![light],
        front: mat(0.5),
        back: mat(0.25),
        model: ModelJ {
            ambient: [0.2, 0.2, 0.2, 1.0],
            local_viewer: false,
            two_side,
            separate_specular,
        },
        vertices: vec![vertex(false), vertex(true)],
    }
}

#[test]
fn lit_table_reads_back_front_back_and_secondary_colours() {
    if mesa(1, 1).is_none() {
        return;
    }
    let mut cases = vec![hand_case(true, true), hand_case(false, false)];
    light_with_mesa(&mut cases).expect("Mesa lights the cases");
    // n.VP = n.h = 0.8 (h = (0,0,1)): front = 0.04 + 0.8 * 0.5 + 0.8 * spec, + 0.1 emission in blue.
    let front: [f64; 3] = [0.04 + 0.4 + 0.4, 0.04 + 0.4 + 0.2, 0.1 + 0.04 + 0.4 + 0.8];
    // Back-facing under two-side: back material, -n: ambient and emission only.
    let back = [0.04, 0.04, 0.14];
    let expect = [(0, 0, front), (0, 1, back), (1, 0, front), (1, 1, front)];
    for (ci, vi, rgb) in expect {
        let got = cases[ci].vertices[vi].color;
        for k in 0..3 {
            assert!(
                (got[k] - rgb[k].min(1.0)).abs() < 1e-6,
                "case {ci} vertex {vi}: {got:?} vs {rgb:?}"
            );
        }
        assert!(
            (got[3] - 0.5).abs() < 1e-6,
            "alpha of case {ci} vertex {vi}: {got:?}"
        );
        let r = reference(
            &cases[ci],
            cases[ci].vertices[vi].position,
            cases[ci].vertices[vi].normal,
            vi == 1,
        );
        assert!(
            (0..4).all(|k| (r[k] - got[k]).abs() < 1e-6),
            "reference {r:?} vs {got:?}"
        );
    }
}

#[test]
fn color_material_tracks_the_current_colour() {
    if mesa(1, 1).is_none() {
        return;
    }
    for shading in [ShadeModel::Smooth, ShadeModel::Phong] {
        let mut s = floor_scene(8, 8, Vec4::new(0.5, 0.5, 0.5, 1.0));
        s.objects[0].shading = shading;
        s.objects[0].color = Some(Vec4::new(1.0, 0.5, 0.0, 1.0));
        s.objects[0].color_material = ColorMaterial::Diffuse;
        let img = render_scene(&s).expect("renders");
        // 0.2 * 0.2 + colour: (1.04 -> 1, 0.54, 0.04).
        assert_eq!(px(&img, 4, 4), [255, 138, 10, 255], "{shading:?}");
    }
}

/// Mesa's picture of `scene` drawn by the bench's immediate-mode path
/// (`draw::draw_scene_keeping` on the raw GL table).
fn render_immediate(scene: &Scene) -> Vec<u8> {
    let (w, h) = (scene.output.width, scene.output.height);
    let mesa = Mesa::new(w, h, ColorFormat::Rgba8).expect("Mesa's OpenGL");
    let mut phong = [None, None];
    super::draw::draw_scene_keeping(&mesa, scene, &mut phong).expect("draws");
    for p in phong.into_iter().flatten() {
        mesa.fns().glDeleteProgram(p);
    }
    mesa.read_rgba8_top_down()
}

/// The two ways xtask draws a scene on Mesa agree: the scene's GL program on
/// `illume_mesa::MesaGl` (`render_scene`: `mesa`, `bless`, `conform`) and the bench's
/// immediate-mode path that keeps its phong programs linked. Every frame within one level;
/// the count of byte-identical frames is printed.
#[test]
fn the_scene_program_and_the_bench_path_draw_the_same_pictures() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let entries = illume::scene::catalogue(&root.join("examples")).expect("examples/");
    let mut identical = 0;
    let mut worst = (0u8, String::new());
    for e in &entries {
        let scene = illume::scene::load(&e.path).expect("catalogue scenes load");
        let program = render_scene(&scene).expect("Mesa draws").into_raw();
        let immediate = render_immediate(&scene);
        let max = program
            .iter()
            .zip(&immediate)
            .map(|(a, b)| a.abs_diff(*b))
            .max()
            .unwrap_or(0);
        identical += usize::from(max == 0);
        if max > worst.0 {
            worst = (max, e.name.clone());
        }
    }
    eprintln!(
        "{identical} of {} byte-identical; worst {} levels ({})",
        entries.len(),
        worst.0,
        worst.1
    );
    assert!(worst.0 <= 1, "{} differs by {} levels", worst.1, worst.0);
}
