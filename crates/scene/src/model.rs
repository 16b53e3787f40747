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
///
/// [`Scene::default`] is the empty file's scene: [`Output::default`], [`Camera::default`],
/// GL's [`LightModel::default`] and no lights, objects or shadows. A scene can be built in
/// code from it, with the same defaults the parser applies:
///
/// ```
/// use illume_scene::{Object, Scene, SceneLight, Shape};
/// use illume_math::Vec3;
///
/// let mut scene = Scene::default();
/// scene.output.width = 64;
/// scene.output.height = 48;
/// scene.camera.eye = Vec3::new(0.0, 0.0, 4.0);
/// scene.camera.center = Vec3::ZERO;
/// scene.lights.push(SceneLight::new(0).expect("GL_LIGHT0 exists"));
/// scene.objects.push(Object::new(Shape::Sphere { radius: 1.0, slices: 24, stacks: 12 }.mesh()));
/// assert_eq!(scene.objects[0].shading, illume_shade::ShadeModel::Smooth);
/// ```
#[derive(Clone, Debug, Default)]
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

/// One `[[light]]`: GL light `id` with its state and the space it is specified in.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SceneLight {
    /// 0..=7: `GL_LIGHT0 + id`.
    pub id: u8,
    /// The light's state, GL defaults for `id` applied, ranges checked.
    pub light: Light,
    /// The space its position and spot direction are given in: the modelview current
    /// when `glLight` is called (the file's `frame` key).
    pub frame: LightSpace,
    /// `glEnable(GL_LIGHT0 + id)`; default true.
    pub enabled: bool,
}

impl Default for Output {
    /// The format's `[output]` defaults: 640 x 480, cleared to opaque black.
    fn default() -> Output {
        Output {
            width: 640,
            height: 480,
            background: Vec4::new(0.0, 0.0, 0.0, 1.0),
        }
    }
}

impl Projection {
    /// The format's default `fovy` (degrees), also when `perspective` leaves it out.
    pub const DEFAULT_FOVY: f32 = 60.0;
    /// The format's default near plane distance of a perspective.
    pub const DEFAULT_NEAR: f32 = 0.1;
    /// The format's default far plane distance of a perspective.
    pub const DEFAULT_FAR: f32 = 100.0;
}

impl Default for Projection {
    /// The format's default projection: `gluPerspective(60, aspect, 0.1, 100)`.
    fn default() -> Projection {
        Projection::Perspective {
            fovy: Projection::DEFAULT_FOVY,
            near: Projection::DEFAULT_NEAR,
            far: Projection::DEFAULT_FAR,
        }
    }
}

impl Default for Camera {
    /// The format's `[camera]` defaults: GL's initial view, `gluLookAt((0, 0, 0), (0, 0, -1),
    /// (0, 1, 0))`, with [`Projection::default`].
    fn default() -> Camera {
        Camera {
            eye: Vec3::ZERO,
            center: Vec3::NEG_Z,
            up: Vec3::Y,
            projection: Projection::default(),
        }
    }
}

impl SceneLight {
    /// `GL_LIGHT0 + id` with GL's defaults for that light (`Light::gl_default(id)`: light 0
    /// white, the others black but for ambient), enabled, specified in the
    /// [`LightSpace::World`] space (the format's defaults); `None` when `id > 7`.
    #[must_use]
    pub fn new(id: u8) -> Option<SceneLight> {
        (id <= 7).then(|| SceneLight {
            id,
            light: Light::gl_default(id),
            frame: LightSpace::World,
            enabled: true,
        })
    }
}

/// The space a light's position and spot direction are given in: the modelview under
/// which its `glLight` calls are made (the file's `frame = "eye" | "world" | NAME`; the
/// seed's three cases).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LightSpace {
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
    /// Built in code ([`Object::new`]), not read from a file.
    Built,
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

impl Object {
    /// `mesh` with the format's `[[object]]` defaults: no name or transform, smooth
    /// shading, the mesh's normals, `GL_NORMALIZE` and lighting on, no culling, GL's
    /// default material front and back, no `color` (so `color_material` has no effect; it
    /// is `ambient_and_diffuse`, GL's default).
    #[must_use]
    pub fn new(mesh: impl Into<Arc<Mesh>>) -> Object {
        Object {
            name: None,
            mesh: mesh.into(),
            source: MeshSource::Built,
            transform: Vec::new(),
            shading: ShadeModel::Smooth,
            normals: NormalSource::Mesh,
            normalize: true,
            lighting: true,
            cull: CullFace::None,
            material: Material::default(),
            back_material: Material::default(),
            color: None,
            color_material: ColorMaterial::AmbientAndDiffuse,
        }
    }
}

impl Shadow {
    /// The format's default plane `y = 0`.
    pub const DEFAULT_PLANE: Vec4 = Vec4::new(0.0, 1.0, 0.0, 0.0);
    /// The format's default shadow colour, opaque dark grey.
    pub const DEFAULT_COLOR: Vec4 = Vec4::new(0.2, 0.2, 0.2, 1.0);

    /// The shadow of `casters` cast by light `light` onto object `receiver`, on the
    /// default plane (`y = 0`) in the default colour (the format's defaults; the format's
    /// default casters, every object but the receiver, depend on the scene and are the
    /// caller's to list).
    #[must_use]
    pub fn new(receiver: usize, light: u8, casters: Vec<usize>) -> Shadow {
        Shadow {
            receiver,
            light,
            plane: Shadow::DEFAULT_PLANE,
            color: Shadow::DEFAULT_COLOR,
            casters,
        }
    }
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
