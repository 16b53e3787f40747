//! A scene drawn with fixed-function GL calls, step by step as the "Meaning"
//! section of `shared/scene-format.md` says.

use illume::light::Light;
use illume::material::{ColorMaterial, Material};
use illume::math::{DMat4, DVec4, Vec4};
use illume::raster::CullFace;
use illume::scene::{LightSpace, Object, Projection, Scene, Shadow, Transform};
use illume::shade::{NormalSource, ShadeModel};

use illume_mesa::{GLuint, GlFns as Gl, MesaContext as Mesa};

use super::c;
use super::phong;

/// Stencil bit 7 marks "already darkened by the current shadow"; bits 0..=6 hold receiver tags.
const DONE_BIT: u32 = 0x80;

fn v4(v: Vec4) -> [f32; 4] {
    v.to_array()
}

/// Multiplies the transform steps onto the current matrix, first listed outermost.
pub(crate) fn apply_transform(gl: &Gl, steps: &[Transform]) {
    for step in steps {
        match *step {
            Transform::Translate(t) => gl.glTranslatef(t.x, t.y, t.z),
            Transform::Rotate { angle, axis } => gl.glRotatef(angle, axis.x, axis.y, axis.z),
            Transform::Scale(s) => gl.glScalef(s.x, s.y, s.z),
        }
    }
}

/// Sets every parameter of `GL_LIGHT0 + id` under the current modelview, and enables it.
pub(crate) fn set_light(gl: &Gl, id: u8, l: &Light) {
    let n = c::LIGHT0 + u32::from(id);
    gl.light4(n, c::AMBIENT, v4(l.ambient));
    gl.light4(n, c::DIFFUSE, v4(l.diffuse));
    gl.light4(n, c::SPECULAR, v4(l.specular));
    gl.light4(n, c::POSITION, v4(l.position));
    gl.light3(n, c::SPOT_DIRECTION, l.spot_direction.to_array());
    gl.glLightf(n, c::SPOT_EXPONENT, l.spot_exponent);
    gl.glLightf(n, c::SPOT_CUTOFF, l.spot_cutoff);
    gl.glLightf(n, c::CONSTANT_ATTENUATION, l.constant_attenuation);
    gl.glLightf(n, c::LINEAR_ATTENUATION, l.linear_attenuation);
    gl.glLightf(n, c::QUADRATIC_ATTENUATION, l.quadratic_attenuation);
    gl.glEnable(n);
}

/// Sets the material of `face` (`GL_FRONT` or `GL_BACK`).
pub(crate) fn set_material(gl: &Gl, face: u32, m: &Material) {
    gl.material4(face, c::AMBIENT, v4(m.ambient));
    gl.material4(face, c::DIFFUSE, v4(m.diffuse));
    gl.material4(face, c::SPECULAR, v4(m.specular));
    gl.material4(face, c::EMISSION, v4(m.emission));
    gl.glMaterialf(face, c::SHININESS, m.shininess);
}

/// `m` with the colours that `mode` tracks replaced by `color` (what GL_COLOR_MATERIAL does).
pub(crate) fn tracked(m: &Material, mode: ColorMaterial, color: Vec4) -> Material {
    let mut m = *m;
    match mode {
        ColorMaterial::Ambient => m.ambient = color,
        ColorMaterial::Diffuse => m.diffuse = color,
        ColorMaterial::Specular => m.specular = color,
        ColorMaterial::Emission => m.emission = color,
        ColorMaterial::AmbientAndDiffuse => {
            m.ambient = color;
            m.diffuse = color;
        }
    }
    m
}

fn color_material_mode(mode: ColorMaterial) -> u32 {
    match mode {
        ColorMaterial::Ambient => c::AMBIENT,
        ColorMaterial::Diffuse => c::DIFFUSE,
        ColorMaterial::Specular => c::SPECULAR,
        ColorMaterial::Emission => c::EMISSION,
        ColorMaterial::AmbientAndDiffuse => c::AMBIENT_AND_DIFFUSE,
    }
}

/// `glBegin(GL_TRIANGLES)`: every triangle of `object`, with normals when `normals` is set and
/// `glColor4fv(color)` first when `color` is given.
fn emit_mesh(gl: &Gl, object: &Object, normals: bool, color: Option<Vec4>) {
    let mesh = &*object.mesh;
    gl.glBegin(c::TRIANGLES);
    if let Some(col) = color {
        gl.color(v4(col));
    }
    for tri in &mesh.triangles {
        let p = tri.map(|i| mesh.positions[i as usize]);
        // `normals = "face"`: illume_mesh's geometric normal (zero for a degenerate triangle).
        let face = (normals && object.normals == NormalSource::Face)
            .then(|| illume::mesh::face_normal(p[0], p[1], p[2]));
        for (k, &i) in tri.iter().enumerate() {
            if normals {
                let n = face.unwrap_or_else(|| mesh.normals[i as usize]);
                gl.normal(n.to_array());
            }
            gl.vertex(p[k].to_array());
        }
    }
    gl.glEnd();
}

/// What a scene draw keeps between its steps: the camera's modelview and the linked
/// phong programs.
struct SceneDrawState {
    /// The camera's modelview (`gluLookAt`) as GL holds it.
    view: [f64; 16],
    /// Linked phong programs, by `normalize`.
    phong: [Option<GLuint>; 2],
}

/// Draws `scene` into the current context on the raw GL table, keeping the linked phong
/// programs in `phong` (by `normalize`) for the next frame, as a program that draws many
/// frames does (used to time Mesa: `illume_mesa::MesaGl` links a phong program per draw).
/// The same calls as `illume::render::draw_scene`, in immediate mode; the catalogue's
/// pictures from the two agree (xtask's `the_scene_program_on_mesa_gl_draws_the_references`).
pub(crate) fn draw_scene_keeping(
    mesa: &Mesa,
    scene: &Scene,
    phong: &mut [Option<GLuint>; 2],
) -> anyhow::Result<()> {
    let gl = mesa.fns();
    let (w, h) = (scene.output.width, scene.output.height);

    // Step 1: clear and fixed state.
    gl.glViewport(0, 0, w as i32, h as i32);
    let bg = scene.output.background;
    gl.glClearColor(bg.x, bg.y, bg.z, bg.w);
    gl.glClearDepth(1.0);
    gl.glClearStencil(0);
    gl.glClear(c::COLOR_BUFFER_BIT | c::DEPTH_BUFFER_BIT | c::STENCIL_BUFFER_BIT);
    gl.glDepthFunc(c::LESS);
    gl.glEnable(c::DEPTH_TEST);
    gl.glDepthMask(1);
    gl.glDisable(c::DITHER);
    gl.glDisable(c::BLEND);
    gl.glDisable(c::STENCIL_TEST);
    gl.glFrontFace(c::CCW);

    // Step 2: projection, camera, lights, light model.
    gl.glMatrixMode(c::PROJECTION);
    gl.glLoadIdentity();
    match scene.camera.projection {
        Projection::Perspective { fovy, near, far } => {
            mesa.perspective(
                fovy.into(),
                f64::from(w) / f64::from(h),
                near.into(),
                far.into(),
            );
        }
        Projection::Ortho {
            left,
            right,
            bottom,
            top,
            near,
            far,
        } => {
            gl.glOrtho(
                left.into(),
                right.into(),
                bottom.into(),
                top.into(),
                near.into(),
                far.into(),
            );
        }
        Projection::Frustum {
            left,
            right,
            bottom,
            top,
            near,
            far,
        } => {
            gl.glFrustum(
                left.into(),
                right.into(),
                bottom.into(),
                top.into(),
                near.into(),
                far.into(),
            );
        }
    }
    gl.glMatrixMode(c::MODELVIEW);
    gl.glLoadIdentity();
    let cam = &scene.camera;
    let d = |v: illume::math::Vec3| v.to_array().map(f64::from);
    mesa.look_at(d(cam.eye), d(cam.center), d(cam.up));
    let view = gl.get_matrix(c::MODELVIEW_MATRIX);
    for i in 0..8 {
        gl.glDisable(c::LIGHT0 + i);
    }
    for l in scene.lights.iter().filter(|l| l.enabled) {
        load_light_frame(gl, &view, scene, l.frame);
        set_light(gl, l.id, &l.light);
    }
    let lm = &scene.light_model;
    gl.light_model4(c::LIGHT_MODEL_AMBIENT, v4(lm.ambient));
    gl.glLightModeli(c::LIGHT_MODEL_LOCAL_VIEWER, i32::from(lm.local_viewer));
    gl.glLightModeli(c::LIGHT_MODEL_TWO_SIDE, i32::from(lm.two_side));
    let control = if lm.separate_specular {
        c::SEPARATE_SPECULAR_COLOR
    } else {
        c::SINGLE_COLOR
    };
    gl.glLightModeli(c::LIGHT_MODEL_COLOR_CONTROL, control as i32);
    gl.glEnable(c::LIGHTING);
    gl.check("setting up the lights")?;

    let mut frame = SceneDrawState {
        view,
        phong: *phong,
    };

    // Step 3: receivers, tagged 1, 2, ... in the stencil.
    let mut receivers: Vec<usize> = scene.shadows.iter().map(|s| s.receiver).collect();
    receivers.sort_unstable();
    receivers.dedup();
    anyhow::ensure!(
        receivers.len() < DONE_BIT as usize,
        "at most 127 shadow receivers"
    );
    if !receivers.is_empty() {
        gl.glEnable(c::STENCIL_TEST);
        gl.glStencilMask(0xFF);
        gl.glStencilOp(c::KEEP, c::KEEP, c::REPLACE);
        for (k, &r) in receivers.iter().enumerate() {
            gl.glStencilFunc(c::ALWAYS, k as i32 + 1, 0xFF);
            draw_object(mesa, scene, &mut frame, r)?;
        }
        gl.glDisable(c::STENCIL_TEST);
    }

    // Step 4: shadows, in file order.
    for s in &scene.shadows {
        let tag = receivers
            .iter()
            .position(|&r| r == s.receiver)
            .expect("collected above") as u32
            + 1;
        draw_shadow(mesa, scene, &frame, s, tag)?;
    }

    // Step 5: everything else.
    for i in (0..scene.objects.len()).filter(|i| !receivers.contains(i)) {
        draw_object(mesa, scene, &mut frame, i)?;
    }
    gl.glUseProgram(0);
    *phong = frame.phong;
    Ok(gl.check("drawing the scene")?)
}

/// Loads the modelview a light of `frame` is specified under.
fn load_light_frame(gl: &Gl, view: &[f64; 16], scene: &Scene, frame: LightSpace) {
    match frame {
        LightSpace::Eye => gl.glLoadIdentity(),
        LightSpace::World => gl.load_matrix_d(view),
        LightSpace::Object(i) => {
            gl.load_matrix_d(view);
            apply_transform(gl, &scene.objects[i].transform);
        }
    }
}

/// Draws object `index` with its own transform, state and material.
fn draw_object(
    mesa: &Mesa,
    scene: &Scene,
    frame: &mut SceneDrawState,
    index: usize,
) -> anyhow::Result<()> {
    let gl = mesa.fns();
    let o = &scene.objects[index];
    gl.load_matrix_d(&frame.view);
    apply_transform(gl, &o.transform);
    gl.glShadeModel(if o.shading == ShadeModel::Flat {
        c::FLAT
    } else {
        c::SMOOTH
    });
    if o.normalize {
        gl.glEnable(c::NORMALIZE)
    } else {
        gl.glDisable(c::NORMALIZE)
    }
    match o.cull {
        CullFace::None => gl.glDisable(c::CULL_FACE),
        CullFace::Back => {
            gl.glEnable(c::CULL_FACE);
            gl.glCullFace(c::BACK);
        }
        CullFace::Front => {
            gl.glEnable(c::CULL_FACE);
            gl.glCullFace(c::FRONT);
        }
    }
    if !o.lighting {
        gl.glDisable(c::LIGHTING);
        gl.color(v4(o.color.unwrap_or(o.material.diffuse)));
        emit_mesh(gl, o, false, None);
        gl.glEnable(c::LIGHTING);
        return Ok(gl.check("drawing an unlit object")?);
    }
    if o.shading == ShadeModel::Phong {
        // The tracked colour goes straight into the material the shader reads.
        let (front, back) = match o.color {
            Some(col) => (
                tracked(&o.material, o.color_material, col),
                tracked(&o.back_material, o.color_material, col),
            ),
            None => (o.material, o.back_material),
        };
        set_material(gl, c::FRONT, &front);
        set_material(gl, c::BACK, &back);
        let slot = usize::from(o.normalize);
        let program = match frame.phong[slot] {
            Some(p) => p,
            None => {
                let (vs, fs) = phong::sources(scene, o.normalize);
                let p = mesa.program(&vs, &fs)?;
                frame.phong[slot] = Some(p);
                p
            }
        };
        gl.glUseProgram(program);
        emit_mesh(gl, o, true, None);
        gl.glUseProgram(0);
        return Ok(gl.check("drawing a phong object")?);
    }
    set_material(gl, c::FRONT, &o.material);
    set_material(gl, c::BACK, &o.back_material);
    if let Some(col) = o.color {
        // GL_COLOR_MATERIAL: the material follows the current colour while enabled. Mesa 22
        // ignores a glColor made before glBegin here (the lit colour keeps the glMaterial
        // values), so `emit_mesh` repeats it inside glBegin/glEnd, which it honours.
        gl.glColorMaterial(c::FRONT_AND_BACK, color_material_mode(o.color_material));
        gl.color(v4(col));
        gl.glEnable(c::COLOR_MATERIAL);
        gl.color(v4(col));
    }
    emit_mesh(gl, o, true, o.color);
    gl.glDisable(c::COLOR_MATERIAL);
    Ok(gl.check("drawing an object")?)
}

/// Column-major f64 matrix from GL's layout.
fn dmat(m: &[f64; 16]) -> DMat4 {
    DMat4::from_cols_array(m)
}

/// The light's position in world space: `frame`'s matrix without the camera, times `position`.
fn light_world_position(
    mesa: &Mesa,
    scene: &Scene,
    view: &[f64; 16],
    light: &illume::scene::SceneLight,
) -> DVec4 {
    let p = light.light.position.as_dvec4();
    match light.frame {
        LightSpace::World => p,
        LightSpace::Eye => dmat(view).inverse() * p,
        LightSpace::Object(i) => {
            let gl = mesa.fns();
            gl.glLoadIdentity();
            apply_transform(gl, &scene.objects[i].transform);
            dmat(&gl.get_matrix(c::MODELVIEW_MATRIX)) * p
        }
    }
}

/// The planar shadow matrix `S = (P.L) I - L P^T` (column-major), with `P` oriented so that
/// `P.L > 0`; `None` when `P.L = 0` (the light lies in the plane).
pub(crate) fn shadow_matrix(plane: DVec4, light: DVec4) -> Option<[f64; 16]> {
    let mut p = plane;
    let mut pl = p.dot(light);
    if pl == 0.0 || !pl.is_finite() {
        return None;
    }
    if pl < 0.0 {
        p = -p;
        pl = -pl;
    }
    let mut m = [0.0; 16];
    for col in 0..4 {
        for row in 0..4 {
            let id = if row == col { pl } else { 0.0 };
            m[col * 4 + row] = id - light[row] * p[col];
        }
    }
    Some(m)
}

/// Step 4 for one shadow: its casters flattened onto the plane, unlit, only on pixels tagged
/// `tag`, each at most once; then the done bits are cleared again.
fn draw_shadow(
    mesa: &Mesa,
    scene: &Scene,
    frame: &SceneDrawState,
    s: &Shadow,
    tag: u32,
) -> anyhow::Result<()> {
    let gl = mesa.fns();
    let Some(light) = scene.lights.iter().find(|l| l.id == s.light) else {
        anyhow::bail!(
            "shadow refers to light {} which the scene does not have",
            s.light
        )
    };
    let l = light_world_position(mesa, scene, &frame.view, light);
    let Some(matrix) = shadow_matrix(s.plane.as_dvec4(), l) else {
        return Ok(());
    };

    gl.glDisable(c::LIGHTING);
    gl.glDisable(c::DEPTH_TEST);
    gl.glDepthMask(0);
    gl.glDisable(c::CULL_FACE);
    if s.color.w < 1.0 {
        gl.glEnable(c::BLEND);
        gl.glBlendFunc(c::SRC_ALPHA, c::ONE_MINUS_SRC_ALPHA);
    }
    gl.glEnable(c::STENCIL_TEST);
    gl.glStencilFunc(c::EQUAL, tag as i32, 0xFF);
    gl.glStencilMask(DONE_BIT);
    gl.glStencilOp(c::KEEP, c::KEEP, c::INVERT);
    gl.color(v4(s.color));
    for &k in &s.casters {
        let o = &scene.objects[k];
        gl.load_matrix_d(&frame.view);
        gl.mult_matrix_d(&matrix);
        apply_transform(gl, &o.transform);
        emit_mesh(gl, o, false, None);
    }
    gl.glDisable(c::BLEND);

    // Clear the done bits: glClear through the stencil write mask DONE_BIT (what illume's
    // renderer does too; the same stencil as a full-screen quad inverting the set bits).
    gl.glClearStencil(0);
    gl.glClear(c::STENCIL_BUFFER_BIT);
    gl.glStencilMask(0xFF);
    gl.glDisable(c::STENCIL_TEST);
    gl.glDepthMask(1);
    gl.glEnable(c::DEPTH_TEST);
    gl.glEnable(c::LIGHTING);
    Ok(gl.check("drawing a shadow")?)
}
