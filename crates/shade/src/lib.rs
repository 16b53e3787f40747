//! Shading interpolation: flat, Gouraud and Phong as three uses of one rasterizer.
//!
//! Conventions: eye space is GL's (the eye at the origin looking down -z); positions and
//! normals reach the lighting equation in eye space; colours stay unclamped until the
//! lighting equation clamps primary and secondary, and the rasterizer clamps the final
//! fragment colour when it stores it in 8 bits.
//!
//! What each [`ShadeModel`] interpolates:
//!
//! 1. **Flat** (`glShadeModel(GL_FLAT)`): lighting per vertex; every fragment takes the
//!    colour of the triangle's provoking vertex (its last), even after clipping.
//! 2. **Smooth** (Gouraud): lighting per vertex; `primary + secondary` interpolated
//!    perspective-correctly, clamped per fragment. (GL interpolates the two colours and
//!    sums them; interpolation is linear, so interpolating the sum is the same.)
//! 3. **Phong**: the eye-space position and the eye-space normal interpolated
//!    perspective-correctly, the normal renormalised per fragment
//!    (`n * (1 / sqrt(n.n))`, zero stays zero), and the lighting equation evaluated per
//!    fragment, with the facing of the triangle for two-sided lighting.
//!
//! With `two_side` on, smooth and flat shading light each vertex twice (front material
//! with `n`, back material with `-n`) and the fragment picks by its triangle's facing.
//!
//! The vertex stage is GL's: `clip = (P * MV) p`, `eye = MV p` (divided by its w when
//! that is neither 0 nor 1), `n_eye = (MV^-1)^T n` on the upper 3x3 ([`normal_matrix`]),
//! then `GL_NORMALIZE` ([`transform_normal`]).
//!
//! One way to draw: [`draw`] with a [`Kernel`] (the lighting implementation; the
//! default, [`Kernel::Lanes`], is what illume-render and the GL context use) in the memory
//! of a [`Scratch`]; a [`Batch`] merges consecutive draws of equal raster state into one
//! rasterizer draw ([`Batch::draw`], [`Batch::flush`]).
//!
//! ```
//! use illume_material::{Lighting, LightModel, Material};
//! use illume_light::Light;
//! use illume_math::{Mat4, Vec3, Vec4};
//! use illume_raster::{DrawState, Framebuffer};
//! use illume_shade::{Coloring, Kernel, NormalSource, Scratch, ShadeModel, Surface, draw};
//!
//! let sphere = illume_mesh::sphere(1.0, 16, 8);
//! let view = Mat4::from_translation(Vec3::new(0.0, 0.0, -4.0));
//! let mut lighting = Lighting::new(LightModel::default(), Material::default(), Material::default());
//! lighting.add_light(&Light::gl_default(0), Mat4::IDENTITY);
//! let mut fb = Framebuffer::new(32, 32);
//! fb.clear(Vec4::new(0.0, 0.0, 0.0, 1.0));
//! let surface = Surface {
//!     mesh: &sphere,
//!     normals: NormalSource::Mesh,
//!     normalize: true,
//!     shading: ShadeModel::Phong,
//!     modelview: view,
//!     // gluPerspective(90, 1, 1, 10) written out
//!     projection: Mat4::from_cols(Vec4::X, Vec4::Y, Vec4::new(0.0, 0.0, -11.0 / 9.0, -1.0), Vec4::new(0.0, 0.0, -20.0 / 9.0, 0.0)),
//! };
//! let mut scratch = Scratch::default();
//! draw(&mut fb, &DrawState::default(), &surface, &Coloring::Lit(&lighting), Kernel::default(), &mut scratch);
//! let centre = fb.color_at(16, 16).unwrap();
//! assert!(centre[0] > 200, "the sphere faces the default light: {centre:?}");
//! ```

mod batch;
mod draw;
mod shaders;

use illume_material::{Face, Lighting, Tracking};
use illume_math::{Mat3, Mat4, Vec3, Vec4};
use illume_mesh::Mesh;

pub use batch::Batch;
pub use draw::{Scratch, draw};

/// How colour varies over a triangle.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum ShadeModel {
    /// `glShadeModel(GL_FLAT)`: the provoking (last) vertex's lit colour.
    Flat,
    /// `glShadeModel(GL_SMOOTH)`, Gouraud: lit colours per vertex, interpolated.
    #[default]
    Smooth,
    /// Phong: position and normal interpolated, the lighting equation per pixel.
    Phong,
}

/// Where the normals come from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum NormalSource {
    /// The mesh's own per-vertex normals.
    #[default]
    Mesh,
    /// Each triangle's geometric normal (face normals): [`Mesh::with_face_normals`].
    Face,
}

/// One object to draw: its mesh, how it is shaded and the matrices it is drawn under.
#[derive(Clone, Copy, Debug)]
pub struct Surface<'a> {
    /// The triangles, object space.
    pub mesh: &'a Mesh,
    /// Mesh normals or face normals.
    pub normals: NormalSource,
    /// `GL_NORMALIZE`: renormalise eye-space normals per vertex.
    pub normalize: bool,
    /// Flat, smooth or phong.
    pub shading: ShadeModel,
    /// The modelview `MV` (camera times object transform).
    pub modelview: Mat4,
    /// The projection `P`.
    pub projection: Mat4,
}

/// Where fragment colours come from.
#[derive(Clone, Copy, Debug)]
pub enum Coloring<'a> {
    /// `GL_LIGHTING` on: the lighting equation (lights already in eye space).
    Lit(&'a Lighting),
    /// `GL_LIGHTING` off: this colour everywhere (the current `glColor`).
    Unlit(Vec4),
    /// `GL_LIGHTING` and `GL_COLOR_MATERIAL` on with a colour per vertex: vertex `i` of
    /// the mesh is lit with `lighting`'s material of its face replaced by
    /// `tracking.apply(material, face, colors[i])` ([`Tracking::apply`],
    /// [`Lighting::eval_tracked`]). Gouraud and flat vertices take the kernels' tracked
    /// paths (the lane kernel: [`illume_material::Specialised::eval_lanes_tracked`]);
    /// Phong interpolates the colour with the position and normal and lights each pixel
    /// with the scalar kernel (specialised for [`Kernel::Lanes`]). With fewer colours
    /// than mesh vertices the draw is [`Coloring::Lit`]`(lighting)`.
    Tracked {
        /// The lights, model and the materials the colour is applied to.
        lighting: &'a Lighting,
        /// Which material colours follow the vertex colour, and on which faces.
        tracking: Tracking,
        /// The colour of each mesh vertex (`glColor` or the colour array).
        colors: &'a [Vec4],
    },
}

impl<'a> Coloring<'a> {
    /// The lighting of a lit colouring, and the tracked colours when there are enough
    /// for `vertices` vertices; `None` unlit.
    pub(crate) fn lit(&self, vertices: usize) -> Option<(&'a Lighting, Option<Tracked<'a>>)> {
        match *self {
            Coloring::Unlit(_) => None,
            Coloring::Lit(l) => Some((l, None)),
            Coloring::Tracked {
                lighting,
                tracking,
                colors,
            } => Some((
                lighting,
                (colors.len() >= vertices).then_some(Tracked { tracking, colors }),
            )),
        }
    }
}

/// The tracked colours of a [`Coloring::Tracked`] draw.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Tracked<'a> {
    pub(crate) tracking: Tracking,
    pub(crate) colors: &'a [Vec4],
}

/// The normal matrix: the inverse transpose of the modelview's upper-left 3x3,
/// `N = (M3^-1)^T`.
///
/// A singular (or non-finite) modelview, such as one containing a shadow matrix, has no
/// inverse; GL leaves that undefined and Mesa uses the identity (GL-REFERENCE.md D7),
/// and so do we.
pub fn normal_matrix(modelview: Mat4) -> Mat3 {
    let m = Mat3::from_mat4(modelview);
    let det = m.determinant();
    if det == 0.0 || !det.is_finite() {
        return Mat3::IDENTITY;
    }
    m.inverse().transpose()
}

/// An eye-space normal: `n_eye = N n`, then under `GL_NORMALIZE` `n_eye * (1 / sqrt(n_eye.n_eye))`.
///
/// A zero (or non-finite-length) normal under `GL_NORMALIZE` becomes zero: it then gets
/// no diffuse or specular light, only emission and ambient, which is what Mesa's NaN
/// dots amount to (GL-REFERENCE.md D6). Without `GL_NORMALIZE` the normal is used as is,
/// so non-unit normals scale the diffuse term before the clamp, as in GL.
#[inline]
pub fn transform_normal(normal_matrix: Mat3, n: Vec3, normalize: bool) -> Vec3 {
    let e = normal_matrix * n;
    if normalize { renormalize(e) } else { e }
}

/// `v * (1 / sqrt(v.v))`, with zero for zero, denormal-underflowing or non-finite lengths:
/// the renormalisation of `GL_NORMALIZE` and of Phong's interpolated normal, bit for bit as
/// the kernels do it (unlike `transform_normal(Mat3::IDENTITY, n, true)`, whose identity
/// product turns `-0` into `+0`).
///
/// ```
/// use illume_shade::renormalize;
/// use illume_math::Vec3;
/// assert_eq!(renormalize(Vec3::new(0.0, 3.0, 4.0)), Vec3::new(0.0, 0.6, 0.8));
/// assert_eq!(renormalize(Vec3::ZERO), Vec3::ZERO);
/// ```
#[inline]
pub fn renormalize(v: Vec3) -> Vec3 {
    let len2 = v.dot(v);
    if len2 > 0.0 && len2.is_finite() {
        v * (1.0 / len2.sqrt())
    } else {
        illume_math::normalize_or_zero(v)
    }
}

/// The eye-space point of a modelview product: `V.xyz / V.w`, or `V.xyz` when w is 0 or 1
/// (the point the kernels light; w = 0 is a point at infinity and keeps its direction).
///
/// ```
/// use illume_shade::eye_point;
/// use illume_math::{Vec3, Vec4};
/// assert_eq!(eye_point(Vec4::new(2.0, 4.0, 6.0, 2.0)), Vec3::new(1.0, 2.0, 3.0));
/// ```
#[inline]
pub fn eye_point(v: Vec4) -> Vec3 {
    if v.w == 1.0 || v.w == 0.0 {
        v.truncate()
    } else {
        v.truncate() / v.w
    }
}

/// Vertex `i` of `mesh` in eye space, as the vertex stage lights it: the position through
/// the surface's modelview ([`eye_point`]) and the normal through `normal_matrix`
/// ([`transform_normal`], renormalised under `GL_NORMALIZE`); a vertex without a normal
/// gets the zero normal.
#[inline]
pub(crate) fn eye_vertex(
    surface: &Surface<'_>,
    normal_matrix: Mat3,
    mesh: &Mesh,
    i: usize,
) -> (Vec3, Vec3) {
    let p = mesh.positions[i];
    let n = mesh.normals.get(i).copied().unwrap_or(Vec3::ZERO);
    (
        eye_point(surface.modelview * p.extend(1.0)),
        transform_normal(normal_matrix, n, surface.normalize),
    )
}

pub(crate) fn face_of(front_facing: bool) -> Face {
    if front_facing {
        Face::Front
    } else {
        Face::Back
    }
}

/// Which implementation of the lighting equation shades vertices and pixels.
///
/// There are three. `General` and `Specialised` give identical pixels; `Lanes`, the
/// default, differs from them only by its `pow` (within a quarter of an 8-bit level per
/// channel before rounding, tested), and is the kernel illume's renders are checked
/// against Mesa's with.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Kernel {
    /// [`Kernel::Specialised`] with phong pixels, and the vertices of Gouraud and flat draws
    /// without separate specular (where the vertex colour is the clamped primary colour),
    /// lit [`illume_math::lanes::LANES`] at a time ([`illume_material::Specialised::eval_lanes`]: structure of
    /// arrays, `pow` by squaring or by polynomials). The default.
    #[default]
    Lanes,
    /// The lighting analysed once per draw ([`illume_material::Specialised`]):
    /// constants hoisted, one monomorphised kernel per light kind, scalar per pixel.
    Specialised,
    /// The straightforward reference: [`Lighting::eval`] at every vertex or pixel.
    General,
}
