//! Points and lines of width 1: illume-raster's `draw_points` and `draw_lines` against
//! Mesa's llvmpipe on random cases.
//!
//! Each case clears a small framebuffer, draws a few random segments (or points) with
//! per-vertex colours through `glBegin(GL_LINES)` (or `GL_POINTS`), and compares the
//! picture with illume's, pixel by pixel: the covered pixels must be the same and the
//! colours within 1 level. A vertex's clip coordinates reach Mesa exactly: the
//! modelview is the identity and the projection is the matrix whose first two columns
//! are the two clip vectors (the rest 0), so the vertices `(1, 0, 0)` and `(0, 1, 0)`
//! become them (products by 0 and 1, sums with 0: no rounding).
//!
//! The cases mix endpoints at pixel centres, on pixel edges, half a subpixel off them
//! and anywhere; horizontal, vertical, diagonal, x-major and y-major segments, strips
//! and loops (Mesa draws `GL_LINE_STRIP` / `GL_LINE_LOOP`, illume their segments); ends
//! outside the viewport, behind the eye or beyond the far plane (clipped); `w` from
//! 0.5 to 3 (perspective-correct colours); the depth test on, and some cases blended
//! without it. Without OSMesa the test says so on stderr and checks nothing else.

use illume::math::Vec4;
use illume::raster::{DrawState, Framebuffer, Vertex, draw_lines, draw_points};

use illume::gl as c;
use illume_mesa::{ColorFormat, MesaContext as Mesa};

/// `GL_POINTS`, `GL_LINES`, `GL_LINE_LOOP`, `GL_LINE_STRIP`.
const POINTS: u32 = 0x0000;
const LINES: u32 = 0x0001;
const LINE_LOOP: u32 = 0x0002;
const LINE_STRIP: u32 = 0x0003;

const W: u32 = 40;
const H: u32 = 30;

/// xorshift64*: the cases are the same on every run.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    /// Uniform in [0, 1).
    fn unit(&mut self) -> f32 {
        (self.next() >> 40) as f32 / (1u64 << 24) as f32
    }
    fn range(&mut self, lo: f32, hi: f32) -> f32 {
        lo + (hi - lo) * self.unit()
    }
    fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }
}

/// A window coordinate in `[-margin, size + margin]`: a pixel centre, a pixel edge,
/// half or a quarter of a subpixel beside either, a quarter or an eighth, or anywhere.
fn coord(rng: &mut Rng, size: u32, margin: f32) -> f32 {
    let k = rng.range(-margin, size as f32 + margin).floor();
    let tiny = if rng.below(2) == 0 { 1.0 } else { 0.25 } / 512.0;
    let sign = if rng.below(2) == 0 { 1.0 } else { -1.0 };
    match rng.below(7) {
        0 => k + 0.5,
        1 => k,
        2 => k + 0.5 + sign * tiny,
        3 => k + sign * tiny,
        4 => k + rng.below(4) as f32 * 0.25,
        5 => k + rng.below(8) as f32 * 0.125,
        _ => k + rng.unit(),
    }
}

/// Clip coordinates of the GL window point `(x, y)` at NDC depth `z` with clip `w`.
fn clip(x: f32, y: f32, z: f32, w: f32) -> Vec4 {
    let (hw, hh) = (W as f32 / 2.0, H as f32 / 2.0);
    Vec4::new((x / hw - 1.0) * w, (y / hh - 1.0) * w, z * w, w)
}

/// A random vertex: mostly on screen, sometimes outside it, behind the eye or beyond far.
fn vertex(rng: &mut Rng, at: Option<(f32, f32)>, alpha: f32) -> Vertex<Vec4> {
    let margin = if rng.below(4) == 0 { 12.0 } else { 0.0 };
    let (x, y) = at.unwrap_or_else(|| (coord(rng, W, margin), coord(rng, H, margin)));
    let z = match rng.below(8) {
        0 => rng.range(-1.6, -1.0), // in front of near
        1 => rng.range(1.0, 1.6),   // beyond far
        _ => rng.range(-0.95, 0.95),
    };
    let w = match rng.below(4) {
        0 => 1.0,
        1 => rng.range(0.5, 3.0),
        2 => 2.0,
        _ => rng.range(0.9, 1.2),
    };
    let mut clip = clip(x, y, z, w);
    if rng.below(24) == 0 {
        // Behind the eye: the same point through w < 0 (clipped by the near plane).
        clip = -clip;
    }
    let colour = Vec4::new(rng.unit(), rng.unit(), rng.unit(), alpha);
    Vertex {
        clip,
        varying: colour,
    }
}

/// The second end of a segment from `a`: a chosen direction (horizontal, vertical,
/// diagonal, x- or y-major, short) or anywhere.
fn second_end(rng: &mut Rng, a: (f32, f32)) -> Option<(f32, f32)> {
    let d = rng.range(1.0, 20.0).floor() + if rng.below(2) == 0 { 0.0 } else { rng.unit() };
    let s = if rng.below(2) == 0 { 1.0 } else { -1.0 };
    let t = if rng.below(2) == 0 { 1.0 } else { -1.0 };
    Some(match rng.below(8) {
        0 => (a.0 + s * d, a.1),
        1 => (a.0, a.1 + s * d),
        2 => (a.0 + s * d, a.1 + t * d),
        3 => (a.0 + s * d, a.1 + t * d * rng.unit()),
        4 => (a.0 + s * d * rng.unit(), a.1 + t * d),
        5 => (a.0 + s * rng.unit() * 1.5, a.1 + t * rng.unit() * 1.5),
        _ => return None,
    })
}

/// One case: what to draw and in which state.
struct Case {
    vertices: Vec<Vertex<Vec4>>,
    /// Segments (pairs) or points (single indices in `.0`), as illume draws them.
    prims: Vec<[u32; 2]>,
    points: bool,
    /// Mesa draws `GL_LINE_STRIP` or `GL_LINE_LOOP` of the three vertices, not `prims`.
    strip: Option<u32>,
    blend: bool,
}

fn case(rng: &mut Rng, points: bool) -> Case {
    let blend = rng.below(5) == 0;
    if !points && rng.below(6) == 0 {
        // A strip or a loop of three vertices, each end a random step from the last.
        let alpha = if blend { 0.5 } else { 1.0 };
        let margin = if rng.below(4) == 0 { 12.0 } else { 0.0 };
        let mut p = (coord(rng, W, margin), coord(rng, H, margin));
        let mut vertices = vec![vertex(rng, Some(p), alpha)];
        for _ in 0..2 {
            p = second_end(rng, p).unwrap_or_else(|| (coord(rng, W, 0.0), coord(rng, H, 0.0)));
            vertices.push(vertex(rng, Some(p), alpha));
        }
        let (mode, prims) = if rng.below(2) == 0 {
            (LINE_STRIP, vec![[0, 1], [1, 2]])
        } else {
            (LINE_LOOP, vec![[0, 1], [1, 2], [2, 0]])
        };
        return Case {
            vertices,
            prims,
            points,
            strip: Some(mode),
            blend,
        };
    }
    let alpha = if blend { 0.5 } else { 1.0 };
    let n = 1 + rng.below(if points { 8 } else { 3 }) as u32;
    let mut vertices = Vec::new();
    let mut prims = Vec::new();
    for i in 0..n {
        if points {
            vertices.push(vertex(rng, None, alpha));
            prims.push([i, i]);
        } else {
            let margin = if rng.below(4) == 0 { 12.0 } else { 0.0 };
            let a = (coord(rng, W, margin), coord(rng, H, margin));
            let b = second_end(rng, a);
            vertices.push(vertex(rng, Some(a), alpha));
            vertices.push(vertex(rng, b, alpha));
            prims.push([2 * i, 2 * i + 1]);
        }
    }
    Case {
        vertices,
        prims,
        points,
        strip: None,
        blend,
    }
}

/// Mesa's picture of `case` (top row first).
fn with_mesa(mesa: &Mesa, case: &Case) -> Vec<u8> {
    let gl = mesa.fns();
    gl.glViewport(0, 0, W as i32, H as i32);
    gl.glClearColor(0.0, 0.0, 0.0, 0.0);
    gl.glClearDepth(1.0);
    gl.glClear(c::COLOR_BUFFER_BIT | c::DEPTH_BUFFER_BIT);
    gl.glDisable(c::DITHER);
    gl.glDisable(c::LIGHTING);
    gl.glShadeModel(c::SMOOTH);
    gl.glDepthFunc(c::LESS);
    if case.blend {
        gl.glDisable(c::DEPTH_TEST);
        gl.glEnable(c::BLEND);
        gl.glBlendFunc(c::SRC_ALPHA, c::ONE_MINUS_SRC_ALPHA);
    } else {
        gl.glEnable(c::DEPTH_TEST);
        gl.glDepthMask(1);
        gl.glDisable(c::BLEND);
    }
    gl.glMatrixMode(c::MODELVIEW);
    gl.glLoadIdentity();
    gl.glMatrixMode(c::PROJECTION);
    if let Some(mode) = case.strip {
        // The three clip vectors as the first three columns: vertex e_k becomes column k.
        let mut m = [0.0f64; 16];
        for (j, v) in case.vertices.iter().enumerate() {
            for k in 0..4 {
                m[4 * j + k] = f64::from(v.clip[k]);
            }
        }
        gl.load_matrix_d(&m);
        gl.glBegin(mode);
        for (j, v) in case.vertices.iter().enumerate() {
            let mut e = [0.0f32; 3];
            e[j] = 1.0;
            gl.color(v.varying.to_array());
            gl.vertex(e);
        }
        gl.glEnd();
    }
    for p in case.prims.iter().filter(|_| case.strip.is_none()) {
        let (a, b) = (&case.vertices[p[0] as usize], &case.vertices[p[1] as usize]);
        let mut m = [0.0f64; 16];
        for k in 0..4 {
            m[k] = f64::from(a.clip[k]);
            m[4 + k] = f64::from(b.clip[k]);
        }
        gl.load_matrix_d(&m);
        gl.glBegin(if case.points { POINTS } else { LINES });
        gl.color(a.varying.to_array());
        gl.vertex([1.0, 0.0, 0.0]);
        if !case.points {
            gl.color(b.varying.to_array());
            gl.vertex([0.0, 1.0, 0.0]);
        }
        gl.glEnd();
    }
    gl.glMatrixMode(c::PROJECTION);
    gl.glLoadIdentity();
    gl.check("drawing the probe").expect("GL error");
    mesa.read_rgba8_top_down()
}

/// illume's picture of `case` (top row first).
fn with_illume(case: &Case) -> Vec<u8> {
    let mut fb = Framebuffer::new(W, H);
    fb.clear(Vec4::ZERO);
    let state = DrawState {
        depth_test: !case.blend,
        depth_write: !case.blend,
        blend: case.blend.then_some(illume::raster::BlendFunc::SRC_ALPHA),
        ..DrawState::default()
    };
    if case.points {
        let points: Vec<u32> = case.prims.iter().map(|p| p[0]).collect();
        draw_points(&mut fb, &state, &case.vertices, &points, |f| f.varying);
    } else {
        draw_lines(&mut fb, &state, &case.vertices, &case.prims, |f| f.varying);
    }
    fb.to_rgba8_top_down()
}

/// Compares `cases` cases; returns (identical pictures, max colour difference, covered
/// pixels, cases with a vertex outside the view volume) and
/// panics, naming the first bad case and pixel, on a coverage difference or a colour
/// more than 1 level off.
fn compare(mesa: &Mesa, seed: u64, cases: usize, points: bool) -> (usize, u8, usize, usize) {
    let mut rng = Rng(seed);
    let (mut identical, mut max_diff, mut pixels, mut outside) = (0, 0u8, 0usize, 0usize);
    for i in 0..cases {
        let case = case(&mut rng, points);
        let out = |c: Vec4| (0..3).any(|k| c[k] > c.w || c[k] < -c.w);
        outside += usize::from(case.vertices.iter().any(|v| out(v.clip)));
        let (theirs, ours) = (with_mesa(mesa, &case), with_illume(&case));
        if theirs == ours {
            identical += 1;
        }
        for (k, (t, o)) in theirs.chunks_exact(4).zip(ours.chunks_exact(4)).enumerate() {
            let (x, y) = (k as u32 % W, H - 1 - k as u32 / W);
            let covered = (t[3] != 0, o[3] != 0);
            assert_eq!(
                covered.0,
                covered.1,
                "case {i} ({}): pixel ({x}, {y}) covered by Mesa: {}, by illume: {}; \
                 vertices {:?}, prims {:?}",
                if points { "points" } else { "lines" },
                covered.0,
                covered.1,
                case.vertices.iter().map(|v| v.clip).collect::<Vec<_>>(),
                case.prims,
            );
            pixels += usize::from(covered.0);
            let d = t
                .iter()
                .zip(o)
                .map(|(a, b)| a.abs_diff(*b))
                .max()
                .unwrap_or(0);
            assert!(
                d <= 1,
                "case {i}: pixel ({x}, {y}) Mesa {t:?}, illume {o:?}; vertices {:?}",
                case.vertices
            );
            max_diff = max_diff.max(d);
        }
    }
    (identical, max_diff, pixels, outside)
}

/// Mesa is a required test dependency (`cargo xtask test` installs it).
fn mesa() -> Option<Mesa> {
    Some(Mesa::new(W, H, ColorFormat::Rgba8).expect("Mesa's OpenGL: apt-get install libosmesa6"))
}

#[test]
fn lines_match_llvmpipe() {
    let Some(mesa) = mesa() else { return };
    let cases = 3000;
    let (identical, max_diff, pixels, outside) = compare(&mesa, 0x1badb002, cases, false);
    eprintln!(
        "lines: {cases} cases ({outside} with an end outside the view volume), {pixels} \
         covered pixels, same coverage everywhere; {identical} pictures identical, max \
         colour difference {max_diff}"
    );
}

#[test]
fn points_match_llvmpipe() {
    let Some(mesa) = mesa() else { return };
    let cases = 1000;
    let (identical, max_diff, pixels, outside) = compare(&mesa, 0x5eed_0001, cases, true);
    eprintln!(
        "points: {cases} cases ({outside} with a point outside the view volume), {pixels} \
         covered pixels, same coverage everywhere; {identical} pictures identical, max \
         colour difference {max_diff}"
    );
}
