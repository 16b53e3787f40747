//! A scene drawn through GL calls on any [`Gl`]: the program that `scene-format.md`
//! "Meaning" describes, call by call, so that illume's [`illume_gl::Context`], Mesa
//! (illume-mesa's `MesaGl`) and a recorder that prints C all draw the same program.

use illume_gl::*;
use illume_material::{ColorMaterial, Material};
use illume_math::{DMat4, DVec4, Mat4, Vec4};
use illume_raster::CullFace;
use illume_scene::{LightSpace, Object, Projection, Scene, SceneLight, Shadow, Transform};
use illume_shade::{NormalSource, ShadeModel};

/// Stencil bit 7 marks "already darkened by the current shadow"; bits 0..=6 hold the
/// receivers' tags (the scene format allows at most 127 receivers).
const DONE_BIT: u32 = 0x80;

/// Draws `scene` on `gl` at the viewport `(0, 0, width, height)` of its `[output]`:
/// clear, projection, `gluLookAt`, the lights under their frames' modelviews, the
/// receivers of shadows tagging the stencil, each shadow through `S = (P.L) I - L P^T`
/// (built in f64, then `glMultMatrixd`), then every other object in file order.
///
/// Meshes go through client arrays (`glDrawElements(GL_TRIANGLES)`); face normals
/// through the mesh's unshared copy ([`Gl::illume_draw_mesh_face_normals`]). Phong objects use
/// illume's `ILLUME_PHONG` shade model. The calls leave `gl` in a documented state: depth
/// test and lighting on, every light enabled by the scene, the modelview current.
///
/// ```
/// use illume_gl::{Context, Gl};
/// let scene = illume_scene::parse(
///     "[output]\nwidth = 32\nheight = 24\n[[light]]\nid = 0\n[[object]]\nmesh = { shape = \"sphere\" }\n\
///      [camera]\neye = [0.0, 0.0, 4.0]\ncenter = [0.0, 0.0, 0.0]\n",
///     std::path::Path::new("inline.toml"),
/// ).unwrap();
/// let mut gl = Context::new(32, 24);
/// illume_render::draw_scene(&mut gl, &scene);
/// assert_eq!(gl.get_error(), illume_gl::NO_ERROR);
/// let mut pixels = Vec::new();
/// gl.read_top_down(&mut pixels);
/// assert_eq!(pixels, illume_render::render(&scene).pixels);
/// ```
pub fn draw_scene<G: Gl + ?Sized>(gl: &mut G, scene: &Scene) {
    let (w, h) = (scene.output.width, scene.output.height);

    // Step 1: clear and fixed state.
    gl.viewport(0, 0, w as i32, h as i32);
    let bg = scene.output.background;
    gl.clear_color(bg.x, bg.y, bg.z, bg.w);
    gl.clear_depth(1.0);
    gl.clear_stencil(0);
    gl.stencil_mask(0xFF);
    gl.color_mask(true, true, true, true);
    gl.depth_mask(true);
    gl.disable(SCISSOR_TEST);
    gl.clear(COLOR_BUFFER_BIT | DEPTH_BUFFER_BIT | STENCIL_BUFFER_BIT);
    gl.depth_func(LESS);
    gl.enable(DEPTH_TEST);
    gl.disable(DITHER);
    gl.disable(BLEND);
    gl.disable(STENCIL_TEST);
    gl.front_face(CCW);

    // Step 2: projection, camera, lights, light model.
    gl.matrix_mode(PROJECTION);
    gl.load_identity();
    let d = f64::from;
    match scene.camera.projection {
        Projection::Perspective { fovy, near, far } => {
            gl.glu_perspective(d(fovy), f64::from(w) / f64::from(h), d(near), d(far));
        }
        Projection::Ortho {
            left,
            right,
            bottom,
            top,
            near,
            far,
        } => gl.ortho(d(left), d(right), d(bottom), d(top), d(near), d(far)),
        Projection::Frustum {
            left,
            right,
            bottom,
            top,
            near,
            far,
        } => gl.frustum(d(left), d(right), d(bottom), d(top), d(near), d(far)),
    }
    gl.matrix_mode(MODELVIEW);
    gl.load_identity();
    let c = &scene.camera;
    gl.glu_look_at(
        d(c.eye.x),
        d(c.eye.y),
        d(c.eye.z),
        d(c.center.x),
        d(c.center.y),
        d(c.center.z),
        d(c.up.x),
        d(c.up.y),
        d(c.up.z),
    );
    let mut view = [0.0f32; 16];
    gl.get_floatv(MODELVIEW_MATRIX, &mut view);
    for i in 0..8 {
        gl.disable(LIGHT0 + i);
    }
    for l in scene.lights.iter().filter(|l| l.enabled) {
        load_light_frame(gl, &view, scene, l.frame);
        set_light(gl, l);
    }
    let lm = &scene.light_model;
    gl.light_modelfv(LIGHT_MODEL_AMBIENT, &lm.ambient.to_array());
    gl.light_modeli(LIGHT_MODEL_LOCAL_VIEWER, i32::from(lm.local_viewer));
    gl.light_modeli(LIGHT_MODEL_TWO_SIDE, i32::from(lm.two_side));
    let control = if lm.separate_specular {
        SEPARATE_SPECULAR_COLOR
    } else {
        SINGLE_COLOR
    };
    gl.light_modeli(LIGHT_MODEL_COLOR_CONTROL, control as i32);
    if scene.specular_model == illume_material::SpecularModel::Reflection {
        // illume's extension (`[light_model] specular = "reflection"`); GL's default
        // half-vector term needs no call, so plain scenes stay plain GL.
        gl.light_modeli(ILLUME_SPECULAR_MODEL, ILLUME_REFLECTION as i32);
    }
    gl.enable(LIGHTING);

    // Step 3: receivers, tagged 1, 2, ... in the stencil (the last one over a pixel owns it).
    let (mut fixed, mut spill) = ([0usize; FIXED_RECEIVERS], Vec::new());
    let receivers = receivers_of(scene, &mut fixed, &mut spill);
    if !receivers.is_empty() {
        gl.enable(STENCIL_TEST);
        gl.stencil_op(KEEP, KEEP, REPLACE);
        for (k, &r) in receivers.iter().enumerate() {
            // The scene format refuses more than 127 receivers; the mask keeps the tag
            // off the done bit whatever the input.
            gl.stencil_func(ALWAYS, (k as i32 % 127) + 1, 0xFF);
            draw_object(gl, &view, scene, r);
        }
        gl.disable(STENCIL_TEST);
    }

    // Step 4: shadows, in file order.
    for s in &scene.shadows {
        let tag = receivers
            .iter()
            .position(|&r| r == s.receiver)
            .map_or(0, |k| (k as i32 % 127) + 1);
        draw_shadow(gl, &view, scene, s, tag);
    }

    // Step 5: everything else.
    for i in (0..scene.objects.len()).filter(|i| receivers.binary_search(i).is_err()) {
        draw_object(gl, &view, scene, i);
    }
}

/// Receivers beyond which [`receivers_of`] allocates (the scene format allows 127).
const FIXED_RECEIVERS: usize = 127;

/// The objects that receive a shadow, ascending, each once: in `fixed` when there are at
/// most [`FIXED_RECEIVERS`] (no allocation, as every valid scene), else in `spill`.
fn receivers_of<'a>(
    scene: &Scene,
    fixed: &'a mut [usize; FIXED_RECEIVERS],
    spill: &'a mut Vec<usize>,
) -> &'a [usize] {
    let mut n = 0;
    for s in &scene.shadows {
        if let Err(at) = fixed[..n].binary_search(&s.receiver) {
            if n == FIXED_RECEIVERS {
                spill.extend(scene.shadows.iter().map(|s| s.receiver));
                spill.sort_unstable();
                spill.dedup();
                return spill;
            }
            fixed.copy_within(at..n, at + 1);
            fixed[at] = s.receiver;
            n += 1;
        }
    }
    &fixed[..n]
}

/// Multiplies the transform steps onto the current matrix, first listed outermost.
fn apply_transform<G: Gl + ?Sized>(gl: &mut G, steps: &[Transform]) {
    for step in steps {
        match *step {
            Transform::Translate(t) => gl.translatef(t.x, t.y, t.z),
            Transform::Rotate { angle, axis } => gl.rotatef(angle, axis.x, axis.y, axis.z),
            Transform::Scale(s) => gl.scalef(s.x, s.y, s.z),
        }
    }
}

/// Loads the modelview a light of `frame` is specified under.
fn load_light_frame<G: Gl + ?Sized>(
    gl: &mut G,
    view: &[f32; 16],
    scene: &Scene,
    frame: LightSpace,
) {
    match frame {
        LightSpace::Eye => gl.load_identity(),
        LightSpace::World => gl.load_matrixf(view),
        LightSpace::Object(i) => {
            gl.load_matrixf(view);
            apply_transform(gl, &scene.objects[i].transform);
        }
    }
}

/// Every parameter of `GL_LIGHT0 + id` under the current modelview; then enables it.
fn set_light<G: Gl + ?Sized>(gl: &mut G, l: &SceneLight) {
    let n = LIGHT0 + u32::from(l.id);
    let p = &l.light;
    gl.lightfv(n, AMBIENT, &p.ambient.to_array());
    gl.lightfv(n, DIFFUSE, &p.diffuse.to_array());
    gl.lightfv(n, SPECULAR, &p.specular.to_array());
    gl.lightfv(n, POSITION, &p.position.to_array());
    gl.lightfv(n, SPOT_DIRECTION, &p.spot_direction.to_array());
    gl.lightf(n, SPOT_EXPONENT, p.spot_exponent);
    gl.lightf(n, SPOT_CUTOFF, p.spot_cutoff);
    gl.lightf(n, CONSTANT_ATTENUATION, p.constant_attenuation);
    gl.lightf(n, LINEAR_ATTENUATION, p.linear_attenuation);
    gl.lightf(n, QUADRATIC_ATTENUATION, p.quadratic_attenuation);
    gl.enable(n);
}

/// Sets the material of `face` (`FRONT` or `BACK`).
fn set_material<G: Gl + ?Sized>(gl: &mut G, face: u32, m: &Material) {
    gl.materialfv(face, AMBIENT, &m.ambient.to_array());
    gl.materialfv(face, DIFFUSE, &m.diffuse.to_array());
    gl.materialfv(face, SPECULAR, &m.specular.to_array());
    gl.materialfv(face, EMISSION, &m.emission.to_array());
    gl.materialf(face, SHININESS, m.shininess);
}

fn color_material_mode(mode: ColorMaterial) -> u32 {
    match mode {
        ColorMaterial::Ambient => AMBIENT,
        ColorMaterial::Diffuse => DIFFUSE,
        ColorMaterial::Specular => SPECULAR,
        ColorMaterial::Emission => EMISSION,
        ColorMaterial::AmbientAndDiffuse => AMBIENT_AND_DIFFUSE,
    }
}

/// The object's triangles ([`Gl::illume_draw_mesh`]: client arrays for Mesa and the
/// recorder), normals when `normals` is set (face normals from the unshared copy of the
/// mesh), and the colour `color` as a colour array when given (Mesa 22 lights a draw
/// under `GL_COLOR_MATERIAL` with the material set before it, not with a `glColor` made
/// outside `glBegin`/`glEnd`; a per-vertex colour it honours).
fn draw_mesh<G: Gl + ?Sized>(gl: &mut G, object: &Object, normals: bool, color: Option<Vec4>) {
    if normals && object.normals == NormalSource::Face {
        gl.illume_draw_mesh_face_normals(&object.mesh, color.map(|c| c.to_array()));
    } else {
        gl.illume_draw_mesh(&object.mesh, normals, color.map(|c| c.to_array()));
    }
}

/// Draws object `index` with its own transform, state and material.
fn draw_object<G: Gl + ?Sized>(gl: &mut G, view: &[f32; 16], scene: &Scene, index: usize) {
    let o = &scene.objects[index];
    gl.load_matrixf(view);
    apply_transform(gl, &o.transform);
    gl.shade_model(match o.shading {
        ShadeModel::Flat => FLAT,
        ShadeModel::Smooth => SMOOTH,
        ShadeModel::Phong => ILLUME_PHONG,
    });
    if o.normalize {
        gl.enable(NORMALIZE);
    } else {
        gl.disable(NORMALIZE);
    }
    match o.cull {
        CullFace::None => gl.disable(CULL_FACE),
        CullFace::Back => {
            gl.enable(CULL_FACE);
            gl.cull_face(BACK);
        }
        CullFace::Front => {
            gl.enable(CULL_FACE);
            gl.cull_face(FRONT);
        }
    }
    if !o.lighting {
        gl.disable(LIGHTING);
        gl.color4fv(&o.color.unwrap_or(o.material.diffuse).to_array());
        draw_mesh(gl, o, false, None);
        gl.enable(LIGHTING);
        return;
    }
    set_material(gl, FRONT, &o.material);
    set_material(gl, BACK, &o.back_material);
    if let Some(col) = o.color {
        // GL_COLOR_MATERIAL: the material follows the current colour while enabled.
        gl.color_material(FRONT_AND_BACK, color_material_mode(o.color_material));
        gl.enable(COLOR_MATERIAL);
        gl.color4fv(&col.to_array());
    }
    draw_mesh(gl, o, true, o.color);
    gl.disable(COLOR_MATERIAL);
}

/// The light's position in world space: its frame's matrix without the camera, times
/// its position, in f64 (the shadow matrix of both renderers is built from it).
pub(crate) fn light_world_position(view: Mat4, scene: &Scene, light: &SceneLight) -> DVec4 {
    let p = light.light.position.as_dvec4();
    match light.frame {
        LightSpace::World => p,
        LightSpace::Eye => view.as_dmat4().inverse() * p,
        LightSpace::Object(i) => {
            crate::transform::object_matrix(&scene.objects[i].transform).as_dmat4() * p
        }
    }
}

/// Step 4 for one shadow: its casters flattened onto the plane, unlit, only on pixels
/// tagged `tag`, each at most once; then the done bits are cleared again.
fn draw_shadow<G: Gl + ?Sized>(gl: &mut G, view: &[f32; 16], scene: &Scene, s: &Shadow, tag: i32) {
    let Some(light) = scene.lights.iter().find(|l| l.id == s.light) else {
        return;
    };
    let l = light_world_position(Mat4::from_cols_array(view), scene, light);
    let Some(matrix) = illume_shadow::oriented_shadow_matrix_f64(s.plane.as_dvec4(), l) else {
        return;
    };
    let matrix: [f64; 16] = DMat4::to_cols_array(&matrix);
    gl.disable(LIGHTING);
    gl.disable(DEPTH_TEST);
    gl.depth_mask(false);
    gl.disable(CULL_FACE);
    gl.shade_model(FLAT);
    if s.color.w < 1.0 {
        gl.enable(BLEND);
        gl.blend_func(SRC_ALPHA, ONE_MINUS_SRC_ALPHA);
    }
    gl.enable(STENCIL_TEST);
    gl.stencil_func(EQUAL, tag, 0xFF);
    gl.stencil_mask(DONE_BIT);
    gl.stencil_op(KEEP, KEEP, INVERT);
    gl.color4fv(&s.color.to_array());
    for &k in &s.casters {
        let o = &scene.objects[k];
        gl.load_matrixf(view);
        gl.mult_matrixd(&matrix);
        apply_transform(gl, &o.transform);
        draw_mesh(gl, o, false, None);
    }
    gl.disable(BLEND);
    // Clear the done bits: glClear through the stencil write mask DONE_BIT.
    gl.clear_stencil(0);
    gl.clear(STENCIL_BUFFER_BIT);
    gl.stencil_mask(0xFF);
    gl.disable(STENCIL_TEST);
    gl.depth_mask(true);
    gl.enable(DEPTH_TEST);
    gl.enable(LIGHTING);
}
