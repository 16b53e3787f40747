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
//! let image = illume_render::render(&scene);
//! assert_eq!((image.width, image.height, image.pixels.len()), (64, 48, 64 * 48));
//! assert_ne!(image.pixels[24 * 64 + 32], [0, 0, 0, 255], "the sphere is lit in the middle");
//! ```
//!
//! The API is three entry points on one program ([`draw_scene`]):
//!
//! - [`render`]: one picture of a scene, on all cores with the default kernel;
//! - [`Renderer`]: frame after frame with [`RenderOptions`] (kernel, threads), its GL
//!   context and its image kept between frames, so that a frame after the first
//!   allocates nothing;
//! - [`draw_scene`]: the scene's GL calls on any [`illume_gl::Gl`] (illume's context,
//!   Mesa, a recorder that prints C).

mod gl;
pub mod transform;

pub use gl::draw_scene;
pub use illume_shade::Kernel;

use illume_gl::Context;
use illume_scene::Scene;

/// A rendered image: `width * height` RGBA8 pixels, row 0 at the top (PNG order).
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct Image {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Pixels, row-major, top row first.
    pub pixels: Vec<[u8; 4]>,
}

/// How to render: how many threads and which shading kernel.
///
/// The output is the same bytes for every thread count; the two scalar kernels give the
/// same bytes and the default lane kernel is within one level of them (see [`Kernel`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct RenderOptions {
    /// Worker threads of the renderer's own pool: `Some(n)`, `n` threads (0 is taken as
    /// 1); `None`, one per core. Where no thread can start (WebAssembly), frames are
    /// drawn on the calling thread.
    pub threads: Option<usize>,
    /// The shading kernel.
    pub kernel: Kernel,
}

/// Renders `scene` at its `[output]` size, on all cores with the default (lane) kernel:
/// a new [`Renderer`] with [`RenderOptions::default`], its one frame.
///
/// For many frames keep a [`Renderer`]: this allocates the buffers for each call.
pub fn render(scene: &Scene) -> Image {
    let mut renderer = Renderer::new(RenderOptions::default());
    renderer.render(scene);
    renderer.image
}

/// Renders frame after frame: [`draw_scene`] on one [`illume_gl::Context`] kept from
/// frame to frame ([`illume_gl::Context::with_threads_top_down`]: its buffers, working
/// memory and thread pool made at the first frame), its frame handed out as one kept
/// [`Image`] without a copy.
///
/// The context stores its rows top row first, as an image does, and its colour buffer
/// and the image's pixels are exchanged ([`illume_gl::Context::exchange_frame`]) after
/// each frame and back before the next: the frame is never copied out (on this
/// project's machine the copy was 8% of a Gouraud frame's time).
///
/// A frame of a scene the size of the previous one allocates nothing of its own; a scene
/// of another `[output]` size makes a new context at that size. Every frame starts from
/// the scene's clear, so nothing of an earlier frame shows. This is what `cargo xtask
/// bench` times.
///
/// ```
/// use illume_render::{Kernel, RenderOptions, Renderer};
/// let scene = illume_scene::parse(
///     "[output]\nwidth = 40\nheight = 30\n[[light]]\nid = 0\n[[object]]\nmesh = { shape = \"sphere\" }\n\
///      shading = \"phong\"\n[camera]\neye = [0.0, 0.0, 4.0]\ncenter = [0.0, 0.0, 0.0]\n",
///     std::path::Path::new("inline.toml"),
/// ).unwrap();
/// let mut one = Renderer::new(RenderOptions { threads: Some(1), kernel: Kernel::General });
/// let mut all = Renderer::new(RenderOptions { threads: None, kernel: Kernel::Specialised });
/// let first = one.render(&scene).clone();
/// assert_eq!(&first, all.render(&scene));
/// assert_eq!(&first, one.render(&scene), "the same frame again");
/// // The default lane kernel differs from them only by its lane `pow`.
/// let lanes = illume_render::render(&scene);
/// assert!(lanes.pixels.iter().zip(&first.pixels).all(|(a, b)| (0..4).all(|i| a[i].abs_diff(b[i]) <= 1)));
/// ```
pub struct Renderer {
    options: RenderOptions,
    /// The context of the last frame's size; `None` before the first frame.
    gl: Option<Context>,
    image: Image,
    /// `image.pixels` holds the context's colour buffer (exchanged after the last
    /// frame), to be exchanged back before the next.
    lent: bool,
}

impl Renderer {
    /// A renderer drawing with `options`; its context is made at the first frame.
    #[must_use]
    pub fn new(options: RenderOptions) -> Renderer {
        Renderer {
            options,
            gl: None,
            image: Image::default(),
            lent: false,
        }
    }

    /// The options it draws with.
    #[must_use]
    pub fn options(&self) -> RenderOptions {
        self.options
    }

    /// Draws `scene` at its `[output]` size ([`draw_scene`]): the image, top row first,
    /// valid until the next frame.
    pub fn render(&mut self, scene: &Scene) -> &Image {
        let (width, height) = (scene.output.width, scene.output.height);
        if (self.gl.as_ref()).is_some_and(|gl| (gl.width(), gl.height()) != (width, height)) {
            // A new context starts from GL's cleared buffers, not the last frame's.
            self.gl = None;
            self.lent = false;
        }
        let threads = self.options.threads;
        let gl = self
            .gl
            .get_or_insert_with(|| Context::with_threads_top_down(width, height, threads));
        if self.lent {
            gl.exchange_frame(&mut self.image.pixels);
        }
        gl.set_kernel(self.options.kernel);
        draw_scene(gl, scene);
        gl.exchange_frame(&mut self.image.pixels);
        self.lent = true;
        self.image.width = width;
        self.image.height = height;
        &self.image
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use illume_math::Vec4;
    use illume_raster::{DrawState, Framebuffer, StencilFunc, StencilOp, StencilState};

    /// A framebuffer as a previous frame may leave it: every pixel coloured, at depth 0
    /// (nothing passes `GL_LESS`), with stencil 0x5A; top-down, as a [`Renderer`]'s is.
    fn dirty(width: u32, height: u32) -> Framebuffer {
        use illume_raster::Vertex;
        let mut fb = Framebuffer::new_top_down(width, height);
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
            let render_with = |threads, kernel| {
                Renderer::new(RenderOptions { threads, kernel })
                    .render(&scene)
                    .clone()
            };
            let general = render_with(Some(1), Kernel::General);
            let one = render_with(Some(1), Kernel::Lanes);
            // Into a framebuffer left dirty by an earlier frame (colour, depth 0, stencil
            // set everywhere): the frame's clear must reach every pixel.
            let mut renderer = Renderer::new(RenderOptions {
                threads: None,
                kernel: Kernel::Lanes,
            });
            renderer.gl = Some(Context::from_framebuffer(dirty(
                scene.output.width,
                scene.output.height,
            )));
            assert!(
                *renderer.render(&scene) == one,
                "{}: rendering into a dirty framebuffer differs",
                path.display()
            );
            assert!(
                *renderer.render(&scene) == one,
                "{}: the second frame of a renderer differs",
                path.display()
            );
            for threads in [2, 3] {
                let image = render_with(Some(threads), Kernel::Lanes);
                assert!(
                    image == one,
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
