//! Repeated frames allocate nothing: a program drawing the same scene again on one
//! `illume::gl::Context` (`illume::render::draw_scene`), or with one
//! `illume::render::Renderer`, makes no heap allocation of its own after the first frame
//! (issue 14).
//!
//! The counting allocator below counts every allocation of the process, on every
//! thread (the context's pool included), so this test is its own binary (in xtask, the
//! one package of the workspace where a test may implement `GlobalAlloc`, which is
//! `unsafe`).
//!
//! One allocation is rayon's, not ours, and is allowed for: a job handed to a pool from
//! a thread outside it (each draw: `ThreadPool::install`) goes through crossbeam's
//! `Injector`, a list of blocks of 63 slots, which allocates its next block when one
//! fills. A frame of `j` jobs may so allocate `ceil(j / 63)` blocks, and over `k` frames
//! `ceil(k j / 63)`: the bound asserted below, with `j` counted generously from the
//! scene (every object, every shadow caster, every shadow's stencil clear, the read and
//! one clear).

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

use illume::gl::{Context, Gl};
use illume::render::{RenderOptions, Renderer};

/// The system allocator, counting allocations and reallocations while `COUNTING` is set.
struct Counting;

static COUNTING: AtomicBool = AtomicBool::new(false);
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

// SAFETY: every call is forwarded unchanged to the system allocator; the counter is a
// relaxed atomic, which allocates nothing.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNTING.load(Ordering::Relaxed) {
            ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        }
        // SAFETY: the caller's contract is the system allocator's.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: `ptr` came from `System.alloc` or `System.realloc` with this layout.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        if COUNTING.load(Ordering::Relaxed) {
            ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        }
        // SAFETY: as `alloc`.
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        if COUNTING.load(Ordering::Relaxed) {
            ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        }
        // SAFETY: as `dealloc`, and `new_size` is the caller's valid size.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// The allocations `f` makes, on every thread.
fn allocations(f: impl FnOnce()) -> usize {
    ALLOCATIONS.store(0, Ordering::SeqCst);
    COUNTING.store(true, Ordering::SeqCst);
    f();
    COUNTING.store(false, Ordering::SeqCst);
    ALLOCATIONS.load(Ordering::SeqCst)
}

/// Frames counted after the first.
const FRAMES: usize = 4;

#[test]
fn frames_after_the_first_allocate_nothing_but_rayons_injector_blocks() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples");
    let entries = illume::scene::catalogue(&root).expect("the catalogue");
    assert!(entries.len() >= 10, "the catalogue: {}", entries.len());
    let (mut over, mut total, mut allowed_total) = (Vec::new(), 0, 0);
    // Every context lives to the end: a dropped pool's threads would free memory (and
    // their epoch handles allocate) while a later scene is counted.
    let mut contexts = Vec::new();
    let mut renderers = Vec::new();
    for entry in &entries {
        let scene = illume::scene::load(&entry.path).expect("catalogue scenes load");
        let (w, h) = (scene.output.width, scene.output.height);
        let mut gl = Context::new(w, h);
        let mut pixels = Vec::new();
        let frame = |gl: &mut Context, pixels: &mut Vec<[u8; 4]>| {
            illume::render::draw_scene(gl, &scene);
            gl.read_top_down(pixels);
        };
        frame(&mut gl, &mut pixels);
        let first = pixels.clone();
        let n = allocations(|| {
            for _ in 0..FRAMES {
                frame(&mut gl, &mut pixels);
            }
        });
        assert_eq!(gl.get_error(), illume::gl::NO_ERROR, "{}", entry.name);
        assert!(pixels == first, "{}: a later frame differs", entry.name);
        // The same frames from a renderer: its context and image kept between frames.
        let mut renderer = Renderer::new(RenderOptions::default());
        assert!(renderer.render(&scene).pixels == first, "{}", entry.name);
        let by_renderer = allocations(|| {
            for _ in 0..FRAMES {
                renderer.render(&scene);
            }
        });
        assert!(
            renderer.render(&scene).pixels == first,
            "{}: a later frame of the renderer differs",
            entry.name
        );
        let casters: usize = scene.shadows.iter().map(|s| s.casters.len()).sum();
        let jobs = scene.objects.len() + casters + scene.shadows.len() + 2;
        let allowed = (FRAMES * jobs).div_ceil(63);
        if n > allowed {
            over.push((entry.name.clone(), n, allowed));
        }
        if by_renderer > allowed {
            over.push((format!("{} (Renderer)", entry.name), by_renderer, allowed));
        }
        total += n + by_renderer;
        allowed_total += 2 * allowed;
        contexts.push(gl);
        renderers.push(renderer);
    }
    eprintln!(
        "{} scenes, {FRAMES} frames each after the first: {total} allocations in all \
         (injector blocks allowed: {allowed_total})",
        entries.len()
    );
    assert!(
        over.is_empty(),
        "scenes whose later frames allocate more than rayon's injector blocks \
         (name, allocations, allowed): {over:?}"
    );
}
