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

use illume_gl::Context;
use illume_raster::Framebuffer;
use illume_scene::Scene;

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
/// The same as [`render_with`] with [`RenderOptions::default`]: [`draw_scene`] on a new
/// [`illume_gl::Context`], read back top row first. There is one way to draw a scene; a
/// program drawing many frames keeps the context (see [`render_into_with`]).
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
    let mut gl = Context::from_framebuffer(Framebuffer::new(width, height));
    gl.set_kernel(kernel);
    draw_scene(&mut gl, scene);
    let mut pixels = Vec::new();
    gl.read_top_down(&mut pixels);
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

/// Renders `scene` into `fb` with the default (lane) kernel: [`render_into_with`].
pub fn render_into(scene: &Scene, fb: &mut Framebuffer) {
    render_into_with(scene, fb, Kernel::default());
}

/// [`draw_scene`] on an [`illume_gl::Context`] drawing into `fb` (whose contents are
/// replaced: the program clears first), with the shading kernel `kernel`, in the current
/// rayon pool. The viewport and the projection's aspect ratio are the scene's `[output]`
/// size, as for every implementation of the program; `fb` is normally that size.
///
/// A new context per call: its working memory is allocated for each frame. A program
/// drawing frame after frame keeps one [`illume_gl::Context`] and calls [`draw_scene`]
/// on it, which allocates nothing after the first frame.
pub fn render_into_with(scene: &Scene, fb: &mut Framebuffer, kernel: Kernel) {
    let mut gl = Context::from_framebuffer(std::mem::replace(fb, Framebuffer::new(0, 0)));
    gl.set_kernel(kernel);
    draw_scene(&mut gl, scene);
    *fb = gl.into_framebuffer();
}

#[cfg(test)]
mod tests {
    use super::*;
    use illume_math::Vec4;
    use illume_raster::{DrawState, StencilFunc, StencilOp, StencilState};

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
        illume_raster::reference::draw(&mut fb, &state, &quad, &[[0, 1, 2], [0, 2, 3]], |_| {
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
