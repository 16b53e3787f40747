//! Every catalogue scene (`illume_scene::catalogue`: examples/ and its gallery) gives the same bytes on 1, 2 or 3 threads and with either kernel.

use illume_render::{Image, Kernel, RenderOptions, Renderer};

fn render_with(scene: &illume_scene::Scene, options: &RenderOptions) -> Image {
    Renderer::new(*options).render(scene).clone()
}

#[test]
fn thread_count_and_kernel_do_not_change_a_pixel() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples");
    let paths: Vec<_> = illume_scene::catalogue(std::path::Path::new(dir))
        .expect("the catalogue")
        .into_iter()
        .map(|e| e.path)
        .collect();
    assert!(paths.len() >= 10, "catalogue found: {paths:?}");
    for path in &paths {
        let scene = illume_scene::load(path).expect("catalogue scenes are valid");
        let reference = render_with(
            &scene,
            &RenderOptions {
                threads: Some(1),
                kernel: Kernel::General,
            },
        );
        for threads in [Some(1), Some(2), Some(3), None] {
            for kernel in [Kernel::General, Kernel::Specialised] {
                let frame = render_with(&scene, &RenderOptions { threads, kernel });
                assert!(
                    frame == reference,
                    "{}: {threads:?} threads, {kernel:?} kernel differ from one thread, general kernel",
                    path.display()
                );
            }
        }
    }
}
