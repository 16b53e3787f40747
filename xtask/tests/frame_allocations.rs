//! Repeated frames allocate nothing: a program drawing the same scene again on one
//! `illume::gl::Context` (`illume::render::draw_scene`), or with one
//! `illume::render::Renderer`, makes no heap allocation of its own after the first frame
//! (issue 14), whether it draws the catalogue's scenes or goes through every draw path
//! of the context (immediate mode, client arrays, the GLUT solids).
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

/// Held by each test for its whole run: the counter sees every thread, so the tests of
/// this binary must not run side by side.
static ONE_AT_A_TIME: std::sync::Mutex<()> = std::sync::Mutex::new(());

#[test]
fn frames_after_the_first_allocate_nothing_but_rayons_injector_blocks() {
    let _alone = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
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

/// One frame through every draw path of the context: immediate mode (every primitive,
/// per-vertex colours and normals, a material change between begin and end, `w != 1`,
/// two-sided lighting, flat shading, `ILLUME_PHONG`), `glDrawArrays` and
/// `glDrawElements` (with a colour array under `GL_COLOR_MATERIAL`), every GLUT solid
/// and `mesh` with face normals (the borrowed-mesh path, and the client-array path under
/// `GL_RESCALE_NORMAL`), every GLUT wire shape, the integer calls, a partial clear and
/// the read. Returns how many draws it hands to the context's pool (an upper bound).
fn every_path(gl: &mut Context, mesh: &illume::mesh::Mesh, pixels: &mut Vec<[u8; 4]>) -> usize {
    use illume::gl::*;
    gl.clear_color(0.1, 0.1, 0.2, 1.0);
    gl.clear(COLOR_BUFFER_BIT | DEPTH_BUFFER_BIT | STENCIL_BUFFER_BIT);
    gl.enable(DEPTH_TEST);
    gl.enable(LIGHTING);
    gl.enable(LIGHT0);
    gl.enable(LIGHT1);
    gl.matrix_mode(MODELVIEW);
    gl.load_identity();
    gl.lightfv(LIGHT1, POSITION, &[1.0, 2.0, 3.0, 1.0]);
    gl.lightiv(LIGHT1, DIFFUSE, &[i32::MAX / 2, i32::MAX / 3, 0, i32::MAX]);
    gl.materialiv(FRONT, SPECULAR, &[i32::MAX, i32::MAX, i32::MAX, i32::MAX]);
    gl.light_modeliv(LIGHT_MODEL_AMBIENT, &[0, 0, i32::MAX / 8, i32::MAX]);
    // The state the frame changes, set again: every frame starts from the same.
    gl.materialfv(FRONT_AND_BACK, AMBIENT, &[0.2, 0.2, 0.2, 1.0]);
    gl.materialfv(FRONT_AND_BACK, DIFFUSE, &[0.8, 0.8, 0.8, 1.0]);
    gl.materialfv(FRONT_AND_BACK, EMISSION, &[0.0, 0.0, 0.0, 1.0]);
    gl.materialf(FRONT_AND_BACK, SHININESS, 20.0);
    gl.color3f(1.0, 1.0, 1.0);
    gl.normal3f(0.0, 0.0, 1.0);
    gl.matrix_mode(PROJECTION);
    gl.load_identity();
    gl.glu_perspective(40.0, 1.0, 1.0, 20.0);
    gl.matrix_mode(MODELVIEW);
    gl.load_identity();
    gl.glu_look_at(0.0, 1.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    let mut draws = 0;
    let strip = |gl: &mut Context, mode: u32, w: f32| {
        gl.begin(mode);
        for i in 0..8 {
            let (x, y) = ((i / 2) as f32 * 0.5 - 1.0, (i % 2) as f32 * 0.7 - 0.3);
            gl.normal3f(0.1 * i as f32, 0.3, 1.0);
            gl.color3f(0.1 * i as f32, 0.5, 1.0 - 0.1 * i as f32);
            if i == 4 {
                gl.materialfv(FRONT_AND_BACK, DIFFUSE, &[0.8, 0.2, 0.2, 1.0]);
            }
            gl.vertex4f(x * w, y * w, 0.2, w);
        }
        gl.end();
    };
    for mode in [
        POINTS,
        LINES,
        LINE_STRIP,
        LINE_LOOP,
        TRIANGLES,
        TRIANGLE_STRIP,
        TRIANGLE_FAN,
        QUADS,
        QUAD_STRIP,
        POLYGON,
    ] {
        strip(gl, mode, 1.0);
        draws += 1;
    }
    gl.disable(LIGHTING);
    strip(gl, TRIANGLE_STRIP, 2.0); // w != 1, unlit
    gl.enable(LIGHTING);
    gl.light_modeli(LIGHT_MODEL_TWO_SIDE, 1);
    gl.front_face(CW);
    strip(gl, QUAD_STRIP, 1.0); // two-sided, clockwise fronts
    gl.front_face(CCW);
    gl.light_modeli(LIGHT_MODEL_TWO_SIDE, 0);
    gl.shade_model(FLAT);
    strip(gl, TRIANGLE_FAN, 1.0);
    gl.shade_model(ILLUME_PHONG);
    strip(gl, TRIANGLES, 1.0);
    gl.shade_model(SMOOTH);
    draws += 4;
    // Client arrays.
    // The program's arrays, on the stack (a frame of the program allocates nothing).
    let positions: [f32; 36] = std::array::from_fn(|k| match (k / 3, k % 3) {
        (i, 0) => (i % 4) as f32 * 0.4 - 0.6,
        (i, 1) => (i / 4) as f32 * 0.4 - 1.2,
        _ => 0.5,
    });
    let normals: [f32; 36] = std::array::from_fn(|k| match (k / 3, k % 3) {
        (i, 1) => 0.1 * i as f32,
        (_, 0) => 0.0,
        _ => 1.0,
    });
    let colors: [f32; 48] = std::array::from_fn(|k| match (k / 4, k % 4) {
        (i, 0) => 0.08 * i as f32,
        (_, 1) => 0.4,
        (_, 2) => 0.9,
        _ => 1.0,
    });
    gl.enable_client_state(VERTEX_ARRAY);
    gl.enable_client_state(NORMAL_ARRAY);
    gl.vertex_pointer(3, FLOAT, 0, &positions);
    gl.normal_pointer(FLOAT, 0, &normals);
    gl.draw_arrays(TRIANGLE_STRIP, 0, 8);
    gl.draw_arrays(LINE_LOOP, 4, 8);
    gl.draw_elements(TRIANGLES, 6, UNSIGNED_INT, &[0, 1, 4, 1, 5, 4]);
    gl.enable(COLOR_MATERIAL);
    gl.enable_client_state(COLOR_ARRAY);
    gl.color_pointer(4, FLOAT, 0, &colors);
    gl.draw_elements(QUADS, 8, UNSIGNED_INT, &[4, 5, 9, 8, 6, 7, 11, 10]);
    gl.draw_arrays(POINTS, 0, 12);
    gl.disable_client_state(COLOR_ARRAY);
    gl.disable(COLOR_MATERIAL);
    draws += 5;
    // The GLUT solids, through the borrowed mesh and through the client arrays.
    for rescale in [false, true] {
        if rescale {
            gl.enable(RESCALE_NORMAL);
        }
        gl.push_matrix();
        gl.translatef(-1.5, 0.8, 0.0);
        gl.glut_solid_teapot(0.4);
        gl.translatef(1.0, 0.0, 0.0);
        gl.glut_solid_sphere(0.4, 16, 8);
        gl.translatef(1.0, 0.0, 0.0);
        gl.glut_solid_torus(0.1, 0.3, 8, 16);
        gl.translatef(1.0, 0.0, 0.0);
        gl.glut_solid_cube(0.5);
        gl.translatef(-3.0, -1.0, 0.0);
        gl.glut_solid_cone(0.3, 0.6, 12, 3);
        gl.translatef(0.6, 0.0, 0.0);
        gl.glut_solid_cylinder(0.3, 0.6, 12, 3);
        gl.scalef(0.3, 0.3, 0.3);
        gl.translatef(2.0, 0.0, 0.0);
        gl.glut_solid_tetrahedron();
        gl.translatef(2.0, 0.0, 0.0);
        gl.glut_solid_octahedron();
        gl.translatef(2.0, 0.0, 0.0);
        gl.glut_solid_dodecahedron();
        gl.translatef(2.0, 0.0, 0.0);
        gl.glut_solid_icosahedron();
        gl.translatef(2.0, 0.0, 0.0);
        gl.glut_solid_rhombic_dodecahedron();
        gl.translatef(2.0, 0.0, 0.0);
        gl.glut_solid_sierpinski_sponge(2, [0.0; 3], 1.0);
        gl.translatef(-8.0, -3.0, 0.0);
        gl.illume_draw_mesh_face_normals(mesh, None);
        gl.pop_matrix();
        gl.disable(RESCALE_NORMAL);
        draws += 13;
    }
    // The GLUT wire shapes (their arrays kept by the context).
    gl.push_matrix();
    gl.translatef(-1.5, -0.5, 0.5);
    gl.glut_wire_teapot(0.3);
    gl.glut_wire_sphere(0.3, 10, 6);
    gl.glut_wire_torus(0.1, 0.3, 6, 10);
    gl.glut_wire_cube(0.4);
    gl.translatef(1.0, 0.0, 0.0);
    gl.glut_wire_cone(0.3, 0.6, 8, 3);
    gl.glut_wire_cylinder(0.3, 0.6, 8, 3);
    gl.scalef(0.3, 0.3, 0.3);
    gl.translatef(3.0, 0.0, 0.0);
    gl.glut_wire_tetrahedron();
    gl.glut_wire_octahedron();
    gl.glut_wire_dodecahedron();
    gl.glut_wire_icosahedron();
    gl.glut_wire_rhombic_dodecahedron();
    gl.glut_wire_sierpinski_sponge(2, [0.0; 3], 1.0);
    gl.pop_matrix();
    draws += 12;
    // A partial clear, and the picture.
    gl.enable(SCISSOR_TEST);
    gl.scissor(0, 0, 8, 8);
    gl.clear(COLOR_BUFFER_BIT);
    gl.disable(SCISSOR_TEST);
    gl.read_top_down(pixels);
    draws + 2
}

#[test]
fn every_draw_path_allocates_nothing_after_the_first_frame() {
    let _alone = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let mut gl = Context::new(96, 96);
    let mut pixels = Vec::new();
    let mesh = illume::mesh::sphere(0.5, 12, 6);
    let jobs = every_path(&mut gl, &mesh, &mut pixels);
    let first = pixels.clone();
    assert_eq!(gl.get_error(), illume::gl::NO_ERROR);
    let n = allocations(|| {
        for _ in 0..FRAMES {
            every_path(&mut gl, &mesh, &mut pixels);
        }
    });
    assert_eq!(gl.get_error(), illume::gl::NO_ERROR);
    assert!(pixels == first, "a later frame differs");
    assert!(
        first.iter().filter(|p| **p != first[0]).count() > 96 * 96 / 4,
        "the frame draws something"
    );
    let allowed = (FRAMES * jobs).div_ceil(63);
    assert!(
        n <= allowed,
        "{n} allocations in {FRAMES} frames after the first (rayon's injector blocks \
         allowed: {allowed})"
    );
}
