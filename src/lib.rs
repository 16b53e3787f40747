//! illume: the classic OpenGL 1.x lighting model on the CPU, matching Mesa's llvmpipe.
//!
//! This facade re-exports every illume crate for users who want one dependency:
//!
//! | module | crate | what |
//! |---|---|---|
//! | [`math`] | illume-math | `reflect` (`r = 2(l.n)n - l`), half-way vector `h = normalize(l + v)`, clamped dot |
//! | [`light`] | illume-light | `glLight` state, eye-space placement, attenuation `1 / (kc + kl d + kq d^2)`, spot factor |
//! | [`material`] | illume-material | `glMaterial`, `glLightModel` and the lighting equation (GL 2.1 section 2.14.1) |
//! | [`raster`] | illume-raster | llvmpipe's rasterization: clipping, 1/256 snapping, tie rule, depth, stencil, blending |
//! | [`shade`] | illume-shade | flat, Gouraud and Phong shading; the normal matrix `(M3^-1)^T` |
//! | [`shadow`] | illume-shadow | the planar shadow matrix `S = (P.L) I - L P^T` |
//! | [`mesh`] | illume-mesh | glutSolidTeapot's exact teapot, sphere, plane, cube, torus, OBJ |
//! | [`scene`] | illume-scene | scene files (TOML): parsing, validation, the catalogue; the only I/O |
//! | [`render`] | illume-render | a scene in, an RGBA frame out |
//! | [`gl`] | illume-gl | a GL 1.x fixed-function context: `glLightfv`, `glMaterialfv`, `glBegin`, GLU, GLUT solids |
//!
//! Conventions, shared by every crate:
//! - **Eye space is GL's**: the eye at the origin looking down `-z`, `y` up; lights are
//!   placed in eye space by the modelview current when they are specified (the scene's
//!   `frame`: eye, world or an object).
//! - **`l` and `v` point away from the surface**: `l` (GL's `VP`) towards the light, `v`
//!   towards the viewer (`(0, 0, 1)` for GL's default infinite viewer), `n` the unit
//!   normal; so diffuse is `max(n.l, 0)` and the seed's reflection `r = 2(l.n)n - l` is
//!   glam's `(-l).reflect(n)`.
//! - **Colours are unclamped until the final sum**: light and material colours may exceed
//!   1; GL clamps only the lit colour (primary and secondary) and the stored fragment.
//! - **Total hot code**: degenerate input (zero normals, `h = 0`, NaN) follows a
//!   documented rule, never a panic; where Mesa deviates from the spec (D1-D7) illume
//!   follows the spec, as the README's "Deviations from GL" lists.
//!
//! ```
//! let scene = illume::scene::load(std::path::Path::new(concat!(
//!     env!("CARGO_MANIFEST_DIR"),
//!     "/examples/seed-teapot.toml"
//! )))
//! .unwrap();
//! let image = illume::render::render(&scene);
//! assert_eq!((image.width, image.height), (600, 600));
//!
//! // Frame after frame: one renderer keeps its GL context and image.
//! let mut renderer = illume::render::Renderer::new(illume::render::RenderOptions::default());
//! assert_eq!(renderer.render(&scene), &image);
//! ```
//!
//! The same kind of scene built in code, with the format's defaults (`Default` and the
//! constructors) and no TOML:
//!
//! ```
//! use illume::math::{Vec3, Vec4};
//! use illume::scene::{Object, Scene, SceneLight, Shape, Transform};
//!
//! let mut scene = Scene::default();
//! scene.output.width = 96;
//! scene.output.height = 72;
//! scene.camera.eye = Vec3::new(5.0, 3.0, 2.0);
//! scene.camera.center = Vec3::ZERO;
//! let mut light = SceneLight::new(0).expect("GL_LIGHT0");
//! light.light.position = Vec4::new(0.0, 10.0, 10.0, 1.0);
//! scene.lights.push(light);
//! let mut teapot = Object::new(Shape::Teapot { size: 1.0, subdivisions: 10 }.mesh());
//! teapot.transform.push(Transform::Translate(Vec3::new(0.0, 0.2, 0.0)));
//! teapot.material.diffuse = Vec4::new(0.1, 0.2, 0.9, 1.0);
//! teapot.material.specular = Vec4::ONE;
//! teapot.material.shininess = 50.0;
//! scene.objects.push(teapot);
//!
//! let image = illume::render::render(&scene);
//! let centre = image.pixels[36 * 96 + 48];
//! assert!(centre[2] > centre[0], "the teapot is blue in the middle: {centre:?}");
//! ```

pub use illume_gl as gl;
pub use illume_light as light;
pub use illume_material as material;
pub use illume_math as math;
pub use illume_mesh as mesh;
pub use illume_raster as raster;
pub use illume_render as render;
pub use illume_scene as scene;
pub use illume_shade as shade;
pub use illume_shadow as shadow;

/// The README's Rust examples ("Using each crate alone"), compiled and run as doc tests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
