//! The validated meaning of a scene file: what a fixed-function GL program would set up.

use std::path::PathBuf;
use std::sync::Arc;

use illume_light::Light;
use illume_material::{ColorMaterial, LightModel, Material, SpecularModel};
use illume_math::{Vec3, Vec4};
use illume_mesh::Mesh;
use illume_raster::CullFace;
use illume_shade::{NormalSource, ShadeModel};

/// A whole scene, validated: every default applied, every range checked, every name resolved.
#[derive(Clone, Debug)]
pub struct Scene {
    /// `[output]`.
    pub output: Output,
    /// `[camera]`.
    pub camera: Camera,
    /// `[light_model]`.
    pub light_model: LightModel,
    /// `[light_model] specular`, an extension of format 1: `"half_vector"` (GL's
    /// `(n.h)^s`, the default) or `"reflection"` (the seed's `(r.v)^s`,
    /// `r = 2(l.n)n - l`; illume's `ILLUME_SPECULAR_MODEL`, which Mesa does not have).
    pub specular_model: SpecularModel,
    /// `[[light]]`, in file order (disabled lights included, with `enabled = false`).
    pub lights: Vec<SceneLight>,
    /// `[[object]]`, in file order.
    pub objects: Vec<Object>,
    /// `[[shadow]]`, in file order.
    pub shadows: Vec<Shadow>,
}

/// `[output]`: the frame's size and clear colour.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Output {
    /// Width in pixels, 1..=16384; default 640.
    pub width: u32,
    /// Height in pixels, 1..=16384; default 480.
    pub height: u32,
    /// `glClearColor`, each component 0..=1; default (0, 0, 0, 1).
    pub background: Vec4,
}

/// `[camera]`: `gluLookAt(eye, center, up)` and one projection.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// Default (0, 0, 0).
    pub eye: Vec3,
    /// Default (0, 0, -1).
    pub center: Vec3,
    /// Default (0, 1, 0); never parallel to `center - eye`.
    pub up: Vec3,
    /// Default: perspective, fovy 60, near 0.1, far 100.
    pub projection: Projection,
}

/// The projection matrix of `[camera]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Projection {
    /// `gluPerspective(fovy, width / height, near, far)`; 0 < fovy < 180, 0 < near < far.
    Perspective {
        /// Vertical field of view, degrees.
        fovy: f32,
        /// Near plane distance.
        near: f32,
        /// Far plane distance.
        far: f32,
    },
    /// `glOrtho(left, right, bottom, top, near, far)`; left != right, bottom != top, near != far.
    Ortho {
        /// Left clipping plane.
        left: f32,
        /// Right clipping plane.
        right: f32,
        /// Bottom clipping plane.
        bottom: f32,
        /// Top clipping plane.
        top: f32,
        /// Near plane.
        near: f32,
        /// Far plane.
        far: f32,
    },
    /// `glFrustum(left, right, bottom, top, near, far)`; left != right, bottom != top, 0 < near < far.
    Frustum {
        /// Left clipping plane at the near distance.
        left: f32,
        /// Right clipping plane at the near distance.
        right: f32,
        /// Bottom clipping plane at the near distance.
        bottom: f32,
        /// Top clipping plane at the near distance.
        top: f32,
        /// Near plane distance.
        near: f32,
        /// Far plane distance.
        far: f32,
    },
}

/// One `[[light]]`: GL light `id` with its state and the frame it is specified in.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SceneLight {
    /// 0..=7: `GL_LIGHT0 + id`.
    pub id: u8,
    /// The light's state, GL defaults for `id` applied, ranges checked.
    pub light: Light,
    /// The modelview under which position and spot direction are specified.
    pub frame: Frame,
    /// `glEnable(GL_LIGHT0 + id)`; default true.
    pub enabled: bool,
}

/// Which modelview a light is specified under (the seed's three cases).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Frame {
    /// Identity: fixed relative to the camera (a headlight).
    Eye,
    /// The camera's `gluLookAt` matrix: fixed in the scene.
    World,
    /// The camera matrix times this object's transform (index into [`Scene::objects`]).
    Object(usize),
}

/// One transform step, applied like consecutive `glTranslate/glRotate/glScale` calls.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Transform {
    /// `glTranslatef(x, y, z)`.
    Translate(Vec3),
    /// `glRotatef(angle, x, y, z)`: angle in degrees about `axis` (not necessarily unit, never zero).
    Rotate {
        /// Degrees, counter-clockwise looking down the axis.
        angle: f32,
        /// The axis; GL normalises it.
        axis: Vec3,
    },
    /// `glScalef(x, y, z)`; `scale = s` is `Scale(s, s, s)`.
    Scale(Vec3),
}

/// Where an object's mesh came from (for messages and for the GL backend).
#[derive(Clone, Debug, PartialEq)]
pub enum MeshSource {
    /// `{ obj = "..." }`, resolved relative to the scene file.
    Obj(PathBuf),
    /// `{ shape = "..." , ... }`: the shape's name.
    Shape(String),
}

/// One `[[object]]`.
#[derive(Clone, Debug)]
pub struct Object {
    /// Unique name, if given.
    pub name: Option<String>,
    /// The triangles, object space; shared so that scenes can be cloned cheaply.
    pub mesh: Arc<Mesh>,
    /// Where `mesh` came from.
    pub source: MeshSource,
    /// Transform steps; the first listed is the outermost.
    pub transform: Vec<Transform>,
    /// `shading`: default smooth.
    pub shading: ShadeModel,
    /// `normals`: default mesh.
    pub normals: NormalSource,
    /// `normalize` (`GL_NORMALIZE`): default true.
    pub normalize: bool,
    /// `lighting` (`GL_LIGHTING`): default true; false draws `unlit_color()`.
    pub lighting: bool,
    /// `cull`: default none.
    pub cull: CullFace,
    /// Front material (GL defaults for fields left out).
    pub material: Material,
    /// Back material: fields left out fall back to `material`'s.
    pub back_material: Material,
    /// `color`: the current `glColor`, which the material tracks under `color_material`.
    pub color: Option<Vec4>,
    /// `color_material`: which material colours follow `color` (only when `color` is given).
    pub color_material: ColorMaterial,
}

/// One `[[shadow]]`: a planar projected shadow.
#[derive(Clone, Debug, PartialEq)]
pub struct Shadow {
    /// The receiving object (index into [`Scene::objects`]).
    pub receiver: usize,
    /// The id of the light that casts it.
    pub light: u8,
    /// `(a, b, c, d)` of `ax + by + cz + d = 0`, world space; default (0, 1, 0, 0).
    pub plane: Vec4,
    /// Unlit RGBA; default (0.2, 0.2, 0.2, 1).
    pub color: Vec4,
    /// Casting objects (indices into [`Scene::objects`]); default every object but the receiver.
    pub casters: Vec<usize>,
}
