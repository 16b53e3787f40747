//! The pipeline: a scene in, an RGBA frame out, the way a fixed-function OpenGL program
//! draws it (`shared/scene-format.md`, "Meaning").
//!
//! Principles:
//!
//! 1. **GL's program, step by step.** Clear; projection and `gluLookAt`; lights placed in
//!    eye space under the modelview of their frame; receivers of shadows first (tagging
//!    their pixels in the stencil), then each shadow, then every other object in file
//!    order. Each step is the GL call sequence a C program would make, so a difference
//!    from Mesa is a bug in one named step.
//! 2. **GL's arithmetic where it shows.** Matrices are built with GLU's and Mesa's formulas
//!    and precision ([`transform`]); lighting follows the spec (illume-material); coverage
//!    follows llvmpipe (illume-raster).
//! 3. **Total.** A validated [`Scene`] always renders; degenerate geometry follows the
//!    documented rules of the crates below.
//!
//! ```
//! let scene = illume_scene::parse(
//!     "[output]\nwidth = 64\nheight = 48\n[[light]]\nid = 0\n[[object]]\nmesh = { shape = \"sphere\" }\n\
//!      [camera]\neye = [0.0, 0.0, 4.0]\ncenter = [0.0, 0.0, 0.0]\n",
//!     std::path::Path::new("inline.toml"),
//! ).unwrap();
//! let frame = illume_render::render(&scene);
//! assert_eq!((frame.width, frame.height, frame.pixels.len()), (64, 48, 64 * 48));
//! assert_ne!(frame.pixels[24 * 64 + 32], [0, 0, 0, 255], "the sphere is lit in the middle");
//! ```

pub mod compare;
mod gl;
pub mod transform;

pub use gl::draw_scene;

use illume_material::Lighting;
use illume_math::{Mat4, Vec4};
use illume_raster::{CullFace, DrawState, Framebuffer, StencilFunc, StencilOp, StencilState};
use illume_scene::{Frame as LightFrame, Object, Scene};
use illume_shade::{Coloring, Surface};

/// A rendered frame: `width * height` RGBA8 pixels, row 0 at the top (PNG order).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Frame {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Pixels, row-major, top row first.
    pub pixels: Vec<[u8; 4]>,
}

/// The stencil bit a shadow sets on the pixels it has darkened, so that it darkens each
/// pixel at most once; the low seven bits tag the receiver.
const SHADOWED: u8 = 0x80;
/// Receivers get tags 1..=127 (0 is "no receiver").
const MAX_TAG: usize = 127;

/// How to render: how many threads and which shading kernel.
///
/// The output is the same bytes for every thread count; the two kernels are
/// tested to agree (see [`Kernel`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct RenderOptions {
    /// Worker threads; `None`: all cores (rayon's global pool).
    pub threads: Option<usize>,
    /// The shading kernel.
    pub kernel: Kernel,
}

pub use illume_shade::Kernel;

/// Renders `scene` at its `[output]` size, on all cores with the default (lane) kernel.
///
/// The same as [`render_with`] with [`RenderOptions::default`].
pub fn render(scene: &Scene) -> Frame {
    render_with(scene, &RenderOptions::default())
}

/// Renders `scene` at its `[output]` size with `options`.
///
/// With `threads: Some(n)` the frame is rendered in a rayon pool of `n`
/// threads (`n = 0` is taken as 1); the pixels do not depend on `n`.
///
/// ```
/// use illume_render::{Kernel, RenderOptions, render_with};
/// let scene = illume_scene::parse(
///     "[output]\nwidth = 40\nheight = 30\n[[light]]\nid = 0\n[[object]]\nmesh = { shape = \"sphere\" }\n\
///      shading = \"phong\"\n[camera]\neye = [0.0, 0.0, 4.0]\ncenter = [0.0, 0.0, 0.0]\n",
///     std::path::Path::new("inline.toml"),
/// ).unwrap();
/// let one = render_with(&scene, &RenderOptions { threads: Some(1), kernel: Kernel::General });
/// let all = render_with(&scene, &RenderOptions { threads: None, kernel: Kernel::Specialised });
/// assert_eq!(one, all);
/// // The default lane kernel differs from them only by its lane `pow`.
/// let lanes = render_with(&scene, &RenderOptions::default());
/// assert!(lanes.pixels.iter().zip(&one.pixels).all(|(a, b)| (0..4).all(|i| a[i].abs_diff(b[i]) <= 1)));
/// ```
pub fn render_with(scene: &Scene, options: &RenderOptions) -> Frame {
    with_threads(options.threads, || render_frame(scene, options.kernel))
}

/// Runs `f` in a new rayon pool of `threads` threads (at least 1), or in the current pool
/// for `None`. When no thread can be started, `f` runs on this one: the pixels do not
/// depend on the thread count.
///
/// ```
/// let n = illume_render::with_threads(Some(3), rayon::current_num_threads);
/// assert_eq!(n, 3);
/// ```
pub fn with_threads<R: Send>(threads: Option<usize>, f: impl FnOnce() -> R + Send) -> R {
    match threads {
        None => f(),
        Some(n) => match rayon::ThreadPoolBuilder::new()
            .num_threads(n.max(1))
            .build()
        {
            Ok(pool) => pool.install(f),
            Err(_) => f(),
        },
    }
}

fn render_frame(scene: &Scene, kernel: Kernel) -> Frame {
    let (width, height) = (scene.output.width, scene.output.height);
    let mut fb = Framebuffer::new(width, height);
    render_into_with(scene, &mut fb, kernel);
    let mut pixels = Vec::new();
    fb.read_top_down(&mut pixels);
    Frame {
        width,
        height,
        pixels,
    }
}

/// [`render_into_with`] with `options`: the kernel, and the frame drawn in a rayon pool of
/// `options.threads` threads when set (the pixels do not depend on the count).
///
/// For drawing many frames into one framebuffer (benchmarks, animation) without
/// allocating one per frame as [`render_with`] does.
///
/// ```
/// use illume_raster::Framebuffer;
/// use illume_render::{RenderOptions, render_into_options, render_with};
/// let scene = illume_scene::parse(
///     "[output]\nwidth = 24\nheight = 16\n[[light]]\nid = 0\n[[object]]\nmesh = { shape = \"sphere\" }\n\
///      [camera]\neye = [0.0, 0.0, 4.0]\ncenter = [0.0, 0.0, 0.0]\n",
///     std::path::Path::new("inline.toml"),
/// ).unwrap();
/// let mut fb = Framebuffer::new(24, 16);
/// let one = RenderOptions { threads: Some(1), ..RenderOptions::default() };
/// render_into_options(&scene, &mut fb, &one);
/// render_into_options(&scene, &mut fb, &one); // the same frame again: the buffer is cleared first
/// assert_eq!(fb.to_rgba8_top_down(), render_with(&scene, &RenderOptions::default()).pixels.concat());
/// ```
pub fn render_into_options(scene: &Scene, fb: &mut Framebuffer, options: &RenderOptions) {
    with_threads(options.threads, || {
        render_into_with(scene, fb, options.kernel)
    });
}

/// The matrices every pass needs.
struct Camera {
    projection: Mat4,
    view: Mat4,
    /// Each object's own transform `T1 * ... * Tn`.
    objects: Vec<Mat4>,
}

/// Renders `scene` into `fb` (whose size is used for the projection's aspect ratio), with the default (lane) kernel.
pub fn render_into(scene: &Scene, fb: &mut Framebuffer) {
    render_into_with(scene, fb, Kernel::default());
}

/// [`render_into`] with the shading kernel `kernel`, in the current rayon pool.
pub fn render_into_with(scene: &Scene, fb: &mut Framebuffer, kernel: Kernel) {
    // The frame's `glClear` goes with its first draw (`DrawState::clear_first`: each band
    // cleared just before it is drawn); with nothing to draw it is done here.
    let mut clear = Some(illume_raster::rgba8(scene.output.background));
    let c = &scene.camera;
    let cam = Camera {
        projection: transform::projection(&c.projection, fb.width(), fb.height()),
        view: transform::look_at(c.eye, c.center, c.up),
        objects: scene
            .objects
            .iter()
            .map(|o| transform::object_matrix(&o.transform))
            .collect(),
    };
    let lighting = scene_lighting(scene, &cam);

    // Receivers first, in file order, each tagging its pixels (the last one drawn over a
    // pixel owns it).
    let mut tags = vec![0u8; scene.objects.len()];
    let mut receiver = vec![false; scene.objects.len()];
    for s in &scene.shadows {
        receiver[s.receiver] = true;
    }
    let mut next_tag = 0usize;
    for r in (0..scene.objects.len()).filter(|&i| receiver[i]) {
        next_tag = next_tag % MAX_TAG + 1;
        tags[r] = next_tag as u8;
        let stencil = StencilState {
            func: StencilFunc::Always,
            reference: tags[r],
            value_mask: 0xFF,
            fail: StencilOp::Keep,
            depth_fail: StencilOp::Keep,
            depth_pass: StencilOp::Replace,
            write_mask: 0xFF,
        };
        let state = DrawState {
            stencil: Some(stencil),
            clear_first: clear.take(),
            ..DrawState::default()
        };
        draw_object(fb, &cam, &lighting, scene, r, state, kernel);
    }

    if !scene.shadows.is_empty()
        && let Some(c) = clear.take()
    {
        fb.clear_rgba8(c);
    }
    for shadow in &scene.shadows {
        draw_shadow(fb, &cam, scene, shadow, tags[shadow.receiver]);
    }

    for (i, _) in receiver.iter().enumerate().filter(|(_, r)| !**r) {
        let state = DrawState {
            clear_first: clear.take(),
            ..DrawState::default()
        };
        draw_object(fb, &cam, &lighting, scene, i, state, kernel);
    }
    if let Some(c) = clear {
        fb.clear_rgba8(c);
    }
}

/// The scene's enabled lights in eye space (in id order, as GL sums them), with the light
/// model; materials are set per object.
fn scene_lighting(scene: &Scene, cam: &Camera) -> Lighting {
    let mut lighting = Lighting::new(scene.light_model, Default::default(), Default::default())
        .with_specular_model(scene.specular_model);
    let mut lights: Vec<_> = scene.lights.iter().filter(|l| l.enabled).collect();
    lights.sort_by_key(|l| l.id);
    for l in lights {
        let modelview = match l.frame {
            LightFrame::Eye => Mat4::IDENTITY,
            LightFrame::World => cam.view,
            LightFrame::Object(i) => cam.view * cam.objects[i],
        };
        lighting.add_light(&l.light, modelview);
    }
    lighting
}

/// The colour an unlit object is drawn in: its `color`, else its material diffuse.
fn unlit_color(o: &Object) -> Vec4 {
    o.color.unwrap_or(o.material.diffuse)
}

fn draw_object(
    fb: &mut Framebuffer,
    cam: &Camera,
    base: &Lighting,
    scene: &Scene,
    index: usize,
    state: DrawState,
    kernel: Kernel,
) {
    let o = &scene.objects[index];
    let surface = Surface {
        mesh: &o.mesh,
        normals: o.normals,
        normalize: o.normalize,
        shading: o.shading,
        modelview: cam.view * cam.objects[index],
        projection: cam.projection,
    };
    // The pass's state (stencil, clear) with the object's culling.
    let state = DrawState {
        cull: o.cull,
        ..state
    };
    if !o.lighting {
        illume_shade::draw(fb, &state, &surface, &Coloring::Unlit(unlit_color(o)));
        return;
    }
    let mut lighting = base.clone();
    let (front, back) = match o.color {
        // glColorMaterial(GL_FRONT_AND_BACK, mode) with the current colour.
        Some(color) => (
            o.material.with_color(o.color_material, color),
            o.back_material.with_color(o.color_material, color),
        ),
        None => (o.material, o.back_material),
    };
    lighting.front = front;
    lighting.back = back;
    illume_shade::draw_with(fb, &state, &surface, &Coloring::Lit(&lighting), kernel);
}

/// Scene-format step 4: every caster through `gluLookAt * S * transform`, unlit, no depth
/// test or writes, blended when alpha < 1, only on the receiver's pixels and at most once
/// per pixel; then the "darkened" marks are cleared for the next shadow.
fn draw_shadow(
    fb: &mut Framebuffer,
    cam: &Camera,
    scene: &Scene,
    shadow: &illume_scene::Shadow,
    tag: u8,
) {
    let Some(light) = scene.lights.iter().find(|l| l.id == shadow.light) else {
        return;
    };
    let light = gl::light_world_position(cam.view, scene, light);
    // The plane oriented so that P.L > 0; the light in the plane casts no shadow. Built in
    // f64 and rounded, as `draw_scene`'s `glMultMatrixd` does.
    let Some(s) = illume_shadow::oriented_shadow_matrix_f64(shadow.plane.as_dvec4(), light)
        .map(|m| m.as_mat4())
    else {
        return;
    };
    let stencil = StencilState {
        func: StencilFunc::Equal,
        reference: tag,
        value_mask: 0xFF,
        fail: StencilOp::Keep,
        depth_fail: StencilOp::Keep,
        depth_pass: StencilOp::Invert,
        write_mask: SHADOWED,
    };
    let state = DrawState {
        cull: CullFace::None,
        depth_test: false,
        depth_func: illume_raster::DepthFunc::Less,
        depth_write: false,
        color_mask: [true; 4],
        blend: (shadow.color.w < 1.0).then_some(illume_raster::BlendFunc::SRC_ALPHA),
        stencil: Some(stencil),
        scissor: None,
        clear_first: None,
    };
    for &c in &shadow.casters {
        let o = &scene.objects[c];
        let surface = Surface {
            mesh: &o.mesh,
            normals: illume_shade::NormalSource::Mesh,
            normalize: false,
            shading: illume_shade::ShadeModel::Flat,
            modelview: cam.view * s * cam.objects[c],
            projection: cam.projection,
        };
        illume_shade::draw(fb, &state, &surface, &Coloring::Unlit(shadow.color));
    }
    // Clear the SHADOWED bit everywhere, as `glStencilMask(SHADOWED); glClear(GL_STENCIL_BUFFER_BIT)`
    // (clear value 0) does: the same stencil as a full-screen quad with `GL_ZERO` through
    // that write mask, without rasterizing every pixel.
    fb.clear_stencil_masked(0, SHADOWED);
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A framebuffer as a previous frame may leave it: every pixel coloured, at depth 0
    /// (nothing passes `GL_LESS`), with stencil 0x5A.
    fn dirty(width: u32, height: u32) -> Framebuffer {
        use illume_raster::Vertex;
        let mut fb = Framebuffer::new(width, height);
        let v = |x: f32, y: f32| Vertex {
            clip: Vec4::new(x, y, -1.0, 1.0),
            varying: (),
        };
        let quad = [v(-1.0, -1.0), v(1.0, -1.0), v(1.0, 1.0), v(-1.0, 1.0)];
        let state = DrawState {
            depth_test: true,
            stencil: Some(StencilState {
                func: StencilFunc::Always,
                reference: 0x5A,
                value_mask: 0xFF,
                fail: StencilOp::Keep,
                depth_fail: StencilOp::Keep,
                depth_pass: StencilOp::Replace,
                write_mask: 0xFF,
            }),
            ..DrawState::default()
        };
        illume_raster::draw(&mut fb, &state, &quad, &[[0, 1, 2], [0, 2, 3]], |_| {
            Vec4::new(0.2, 0.9, 0.4, 0.6)
        });
        fb
    }

    /// The lane kernel on every catalogue scene: the same bytes on 1, 2 and 3 threads, and
    /// every channel within one 8-bit level of the general (scalar reference) kernel.
    #[test]
    fn lane_kernel_is_thread_independent_and_within_a_level_of_the_reference() {
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples");
        let paths: Vec<_> = illume_scene::catalogue(std::path::Path::new(dir))
            .expect("the catalogue")
            .into_iter()
            .map(|e| e.path)
            .collect();
        assert!(paths.len() >= 10, "catalogue found: {paths:?}");
        let mut differing = 0usize;
        for path in &paths {
            let scene = illume_scene::load(path).expect("catalogue scenes are valid");
            let general = render_with(
                &scene,
                &RenderOptions {
                    threads: Some(1),
                    kernel: Kernel::General,
                },
            );
            let one = render_with(
                &scene,
                &RenderOptions {
                    threads: Some(1),
                    kernel: Kernel::Lanes,
                },
            );
            // Into a framebuffer left dirty by an earlier frame (colour, depth 0, stencil
            // set everywhere): the frame's clear must reach every pixel.
            let mut fb = dirty(scene.output.width, scene.output.height);
            render_into_options(
                &scene,
                &mut fb,
                &RenderOptions {
                    threads: Some(2),
                    kernel: Kernel::Lanes,
                },
            );
            let mut again = Vec::new();
            fb.read_top_down(&mut again);
            assert!(
                again == one.pixels,
                "{}: rendering into a dirty framebuffer differs",
                path.display()
            );
            for threads in [2, 3] {
                let frame = render_with(
                    &scene,
                    &RenderOptions {
                        threads: Some(threads),
                        kernel: Kernel::Lanes,
                    },
                );
                assert!(
                    frame == one,
                    "{}: {threads} threads differ from one",
                    path.display()
                );
            }
            for (a, b) in one.pixels.iter().zip(&general.pixels) {
                let d = (0..4).map(|i| a[i].abs_diff(b[i])).max().unwrap_or(0);
                assert!(
                    d <= 1,
                    "{}: lane kernel {a:?}, general {b:?}",
                    path.display()
                );
                differing += usize::from(d > 0);
            }
        }
        // Informative only: how many pixels the lane kernel's pow moved by one level.
        eprintln!("{differing} pixels differ by one level from the general kernel");
    }
}
