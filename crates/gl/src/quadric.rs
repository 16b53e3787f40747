//! GLU's quadrics (`gluSphere`, `gluCylinder`, `gluDisk`, `gluPartialDisk`) as the GL
//! calls SGI GLU 9.0 (Debian's `libGLU.so.1`) makes for them, with its arithmetic: the
//! angles in `float` from `double` expressions, `sin` and `cos` in `double` stored in
//! `float`, so that the vertices are GLU's bit for bit.
//!
//! Drawn with GLU's primitives: a sphere is two triangle fans at the poles (GLU's
//! order: the +z pole first) and a quad strip per stack between them; a cylinder a quad
//! strip per stack; a disk a fan in the middle when the inner radius is 0 and a quad
//! strip per loop (`GLU_FILL`). `GLU_LINE` draws GLU's line strips along both parameter
//! directions, `GLU_SILHOUETTE` the outline GLU draws (a cylinder's end rings and
//! slices, a disk's rim and, when partial, its straight edges; a sphere as `GLU_LINE`),
//! `GLU_POINT` GLU's points.
//!
//! ```
//! use illume_gl::{Context, Gl, quadric::{Quadric, sphere}};
//! let mut gl = Context::new(32, 32);
//! gl.enable(illume_gl::LIGHTING);
//! gl.enable(illume_gl::LIGHT0);
//! gl.enable(illume_gl::DEPTH_TEST); // GLU draws the far side too
//! gl.matrix_mode(illume_gl::PROJECTION);
//! gl.ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0); // the viewer on +z, nearer is less deep
//! gl.matrix_mode(illume_gl::MODELVIEW);
//! sphere(&mut gl, &Quadric::default(), 0.8, 16, 8);
//! assert_eq!(gl.get_error(), illume_gl::NO_ERROR);
//! let mut px = [0u8; 4];
//! gl.read_pixels(16, 16, 1, 1, illume_gl::RGBA, illume_gl::UNSIGNED_BYTE, &mut px);
//! assert!(px[0] > 150, "the sphere faces the light: {px:?}");
//! ```

use crate::Gl;
use crate::consts::{LINE_STRIP, POINTS, QUAD_STRIP, TRIANGLE_FAN};

/// `GLU_SMOOTH`, `GLU_FLAT`, `GLU_NONE` (`gluQuadricNormals`).
pub const GLU_SMOOTH: u32 = 100_000;
/// Face normals.
pub const GLU_FLAT: u32 = 100_001;
/// No normals.
pub const GLU_NONE: u32 = 100_002;
/// `GLU_POINT`, `GLU_LINE`, `GLU_FILL`, `GLU_SILHOUETTE` (`gluQuadricDrawStyle`).
pub const GLU_POINT: u32 = 100_010;
/// Lines.
pub const GLU_LINE: u32 = 100_011;
/// Filled polygons.
pub const GLU_FILL: u32 = 100_012;
/// The outline.
pub const GLU_SILHOUETTE: u32 = 100_013;
/// `GLU_OUTSIDE`, `GLU_INSIDE` (`gluQuadricOrientation`).
pub const GLU_OUTSIDE: u32 = 100_020;
/// Normals pointing inwards, polygons wound the other way.
pub const GLU_INSIDE: u32 = 100_021;

/// GLU's cache of sines: at most 239 slices (and stacks, for a sphere).
const CACHE_SIZE: i32 = 240;

const PI: f64 = std::f64::consts::PI;

/// A GLU quadric's state, `gluNewQuadric`'s defaults: smooth normals, outside, filled,
/// no texture coordinates.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Quadric {
    /// `gluQuadricNormals`: [`GLU_SMOOTH`], [`GLU_FLAT`] or [`GLU_NONE`].
    pub normals: u32,
    /// `gluQuadricOrientation`: [`GLU_OUTSIDE`] or [`GLU_INSIDE`].
    pub orientation: u32,
    /// `gluQuadricDrawStyle`: [`GLU_FILL`], [`GLU_LINE`], [`GLU_SILHOUETTE`] or
    /// [`GLU_POINT`].
    pub draw_style: u32,
    /// `gluQuadricTexture`: kept; illume has no texturing, so GLU's texture
    /// coordinates would change nothing, except that with them GLU draws a sphere's
    /// poles as quad strips instead of fans (done here too).
    pub texture: bool,
}

impl Default for Quadric {
    fn default() -> Quadric {
        Quadric {
            normals: GLU_SMOOTH,
            orientation: GLU_OUTSIDE,
            draw_style: GLU_FILL,
            texture: false,
        }
    }
}

/// `(float) angle`, then `sin` and `cos` of it in `double`, each stored in `float`.
fn sin_cos(angle: f64) -> (f32, f32) {
    let a = f64::from(angle as f32);
    (a.sin() as f32, a.cos() as f32)
}

/// `gluSphere(quadric, radius, slices, stacks)`: the sphere about the z axis, poles at
/// `z = +-radius`; slices clamped to 239, stacks too; nothing for `slices < 2`,
/// `stacks < 1` or a negative radius (GLU's `GLU_INVALID_VALUE`, reported through its
/// error callback, not GL).
pub fn sphere<G: Gl + ?Sized>(gl: &mut G, q: &Quadric, radius: f64, slices: i32, stacks: i32) {
    let slices = slices.min(CACHE_SIZE - 1);
    let stacks = stacks.min(CACHE_SIZE - 1);
    if slices < 2 || stacks < 1 || radius < 0.0 {
        return;
    }
    let (ns, nt) = (slices as usize, stacks as usize);
    let outside = q.orientation != GLU_INSIDE;
    let sign = if outside { 1.0 } else { -1.0 };
    // 1a: slice angles; 1b: stack positions (radius * sin, radius * cos); 2b: stack
    // normals; 3a and 3b: face normals' angles, half a step back.
    let mut sin1a = vec![0f32; ns + 1];
    let mut cos1a = vec![0f32; ns + 1];
    for i in 0..ns {
        (sin1a[i], cos1a[i]) = sin_cos(2.0 * PI * i as f64 / f64::from(slices));
    }
    sin1a[ns] = sin1a[0];
    cos1a[ns] = cos1a[0];
    let mut sin1b = vec![0f32; nt + 1];
    let mut cos1b = vec![0f32; nt + 1];
    let mut sin2b = vec![0f32; nt + 1];
    let mut cos2b = vec![0f32; nt + 1];
    for j in 0..=nt {
        let a = f64::from((PI * j as f64 / f64::from(stacks)) as f32);
        sin2b[j] = sign * a.sin() as f32;
        cos2b[j] = sign * a.cos() as f32;
        sin1b[j] = (radius * a.sin()) as f32;
        cos1b[j] = (radius * a.cos()) as f32;
    }
    sin1b[0] = 0.0;
    sin1b[nt] = 0.0;
    let mut sin3a = vec![0f32; ns + 1];
    let mut cos3a = vec![0f32; ns + 1];
    let mut sin3b = vec![0f32; nt + 1];
    let mut cos3b = vec![0f32; nt + 1];
    if q.normals == GLU_FLAT {
        for i in 0..ns {
            (sin3a[i], cos3a[i]) = sin_cos(2.0 * PI * (i as f64 - 0.5) / f64::from(slices));
        }
        sin3a[ns] = sin3a[0];
        cos3a[ns] = cos3a[0];
        for j in 0..=nt {
            let (s, c) = sin_cos(PI * (j as f64 - 0.5) / f64::from(stacks));
            sin3b[j] = sign * s;
            cos3b[j] = sign * c;
        }
    }
    let (sin2a, cos2a) = (&sin1a, &cos1a);
    let smooth = q.normals == GLU_SMOOTH;
    let flat = q.normals == GLU_FLAT;
    match q.draw_style {
        GLU_POINT => {
            gl.begin(POINTS);
            for j in 0..=nt {
                for i in 0..ns {
                    if smooth || flat {
                        gl.normal3f(sin2a[i] * sin2b[j], cos2a[i] * sin2b[j], cos2b[j]);
                    }
                    gl.vertex3f(sin1b[j] * sin1a[i], sin1b[j] * cos1a[i], cos1b[j]);
                }
            }
            gl.end();
            return;
        }
        GLU_LINE | GLU_SILHOUETTE => {
            // The inner stacks' circles, then each slice from pole to pole.
            for j in 1..nt {
                gl.begin(LINE_STRIP);
                for i in 0..=ns {
                    if flat {
                        gl.normal3f(sin3a[i] * sin2b[j], cos3a[i] * sin2b[j], cos2b[j]);
                    } else if smooth {
                        gl.normal3f(sin2a[i] * sin2b[j], cos2a[i] * sin2b[j], cos2b[j]);
                    }
                    gl.vertex3f(sin1b[j] * sin1a[i], sin1b[j] * cos1a[i], cos1b[j]);
                }
                gl.end();
            }
            for i in 0..ns {
                gl.begin(LINE_STRIP);
                for j in 0..=nt {
                    if flat {
                        gl.normal3f(sin2a[i] * sin3b[j], cos2a[i] * sin3b[j], cos3b[j]);
                    } else if smooth {
                        gl.normal3f(sin2a[i] * sin2b[j], cos2a[i] * sin2b[j], cos2b[j]);
                    }
                    gl.vertex3f(sin1a[i] * sin1b[j], cos1a[i] * sin1b[j], cos1b[j]);
                }
                gl.end();
            }
            return;
        }
        GLU_FILL => {}
        _ => return,
    }
    let (start, finish) = if q.texture {
        (0, nt)
    } else {
        // The poles as fans: +z first.
        for pole in [0usize, 1] {
            let (ring, apex_z) = if pole == 0 {
                (1, radius)
            } else {
                (nt - 1, -radius)
            };
            let sintemp2 = sin1b[ring];
            let z_high = cos1b[ring];
            let (sintemp3, costemp3) = if flat {
                let k = if pole == 0 { 1 } else { nt };
                (sin3b[k], cos3b[k])
            } else {
                (sin2b[ring], cos2b[ring])
            };
            if smooth {
                let k = if pole == 0 { 0 } else { nt };
                // GLU indexes the slice cache by the stack here (sinCache2a[stacks]).
                let s = if k <= ns { sin2a[k] } else { 0.0 };
                let c = if k <= ns { cos2a[k] } else { 0.0 };
                gl.normal3f(s * sin2b[k], c * sin2b[k], cos2b[k]);
            }
            gl.begin(TRIANGLE_FAN);
            gl.vertex3f(0.0, 0.0, apex_z as f32);
            // Outside: the +z fan runs from slice `slices` down, the -z fan up; inside
            // the other way.
            let descending = (pole == 0) == outside;
            for step in 0..=ns {
                let i = if descending { ns - step } else { step };
                if smooth {
                    gl.normal3f(sin2a[i] * sintemp3, cos2a[i] * sintemp3, costemp3);
                } else if flat {
                    if descending {
                        if i != ns {
                            gl.normal3f(sin3a[i + 1] * sintemp3, cos3a[i + 1] * sintemp3, costemp3);
                        }
                    } else {
                        gl.normal3f(sin3a[i] * sintemp3, cos3a[i] * sintemp3, costemp3);
                    }
                }
                gl.vertex3f(sintemp2 * sin1a[i], sintemp2 * cos1a[i], z_high);
            }
            gl.end();
        }
        (1, nt.saturating_sub(1))
    };
    for j in start..finish {
        let (z_low, z_high) = (cos1b[j], cos1b[j + 1]);
        let (sintemp1, sintemp2) = (sin1b[j], sin1b[j + 1]);
        let (mut sintemp3, mut costemp3, mut sintemp4, mut costemp4) = (0.0, 0.0, 0.0, 0.0);
        if flat {
            (sintemp4, costemp4) = (sin3b[j + 1], cos3b[j + 1]);
        } else if smooth {
            if outside {
                (sintemp3, costemp3) = (sin2b[j + 1], cos2b[j + 1]);
                (sintemp4, costemp4) = (sin2b[j], cos2b[j]);
            } else {
                (sintemp3, costemp3) = (sin2b[j], cos2b[j]);
                (sintemp4, costemp4) = (sin2b[j + 1], cos2b[j + 1]);
            }
        }
        gl.begin(QUAD_STRIP);
        for i in 0..=ns {
            if smooth {
                gl.normal3f(sin2a[i] * sintemp3, cos2a[i] * sintemp3, costemp3);
            }
            if outside {
                gl.vertex3f(sintemp2 * sin1a[i], sintemp2 * cos1a[i], z_high);
            } else {
                gl.vertex3f(sintemp1 * sin1a[i], sintemp1 * cos1a[i], z_low);
            }
            if smooth {
                gl.normal3f(sin2a[i] * sintemp4, cos2a[i] * sintemp4, costemp4);
            } else if flat {
                gl.normal3f(sin3a[i] * sintemp4, cos3a[i] * sintemp4, costemp4);
            }
            if outside {
                gl.vertex3f(sintemp1 * sin1a[i], sintemp1 * cos1a[i], z_low);
            } else {
                gl.vertex3f(sintemp2 * sin1a[i], sintemp2 * cos1a[i], z_high);
            }
        }
        gl.end();
    }
}

/// `gluCylinder(quadric, base, top, height, slices, stacks)`: the side of a cone
/// frustum along +z from radius `base` at `z = 0` to `top` at `z = height`, no caps;
/// nothing for `slices < 2`, `stacks < 1`, negative sizes or a zero slant length.
pub fn cylinder<G: Gl + ?Sized>(
    gl: &mut G,
    q: &Quadric,
    base: f64,
    top: f64,
    height: f64,
    slices: i32,
    stacks: i32,
) {
    let slices = slices.min(CACHE_SIZE - 1);
    if slices < 2 || stacks < 1 || base < 0.0 || top < 0.0 || height < 0.0 {
        return;
    }
    let delta = (base - top) as f32;
    let length = (f64::from(delta * delta) + height * height).sqrt() as f32;
    if length == 0.0 {
        return;
    }
    let ns = slices as usize;
    let sign = if q.orientation == GLU_INSIDE {
        -1.0
    } else {
        1.0
    };
    let z_normal = delta / length;
    let xy_ratio = (height / f64::from(length)) as f32;
    let ratio = f64::from(xy_ratio);
    let mut sin = vec![0f32; ns + 1];
    let mut cos = vec![0f32; ns + 1];
    let mut sin2 = vec![0f32; ns + 1];
    let mut cos2 = vec![0f32; ns + 1];
    let mut sin3 = vec![0f32; ns + 1];
    let mut cos3 = vec![0f32; ns + 1];
    for i in 0..ns {
        let a = f64::from((2.0 * PI * i as f64 / f64::from(slices)) as f32);
        sin2[i] = (sign * ratio * a.sin()) as f32;
        cos2[i] = (sign * ratio * a.cos()) as f32;
        sin[i] = a.sin() as f32;
        cos[i] = a.cos() as f32;
        let a3 = f64::from((2.0 * PI * (i as f64 - 0.5) / f64::from(slices)) as f32);
        sin3[i] = (sign * ratio * a3.sin()) as f32;
        cos3[i] = (sign * ratio * a3.cos()) as f32;
    }
    for v in [
        &mut sin, &mut cos, &mut sin2, &mut cos2, &mut sin3, &mut cos3,
    ] {
        v[ns] = v[0];
    }
    let z_at = |j: i32| (f64::from(j) * height / f64::from(stacks)) as f32;
    let r_at = |j: i32| (base - f64::from(delta * (j as f32 / stacks as f32))) as f32;
    let lit = q.normals == GLU_FLAT || q.normals == GLU_SMOOTH;
    match q.draw_style {
        GLU_POINT => {
            gl.begin(POINTS);
            for i in 0..ns {
                if lit {
                    gl.normal3f(sin2[i], cos2[i], z_normal);
                }
                for j in 0..=stacks {
                    let r = r_at(j);
                    gl.vertex3f(r * sin[i], r * cos[i], z_at(j));
                }
            }
            gl.end();
            return;
        }
        GLU_LINE | GLU_SILHOUETTE => {
            // GLU_LINE: the inner rings, then (as GLU_SILHOUETTE) the two end rings and
            // a line along each slice.
            let inner: Vec<i32> = if q.draw_style == GLU_LINE {
                (1..stacks).collect()
            } else {
                Vec::new()
            };
            for j in inner.into_iter().chain([0, stacks]) {
                let (z, r) = (z_at(j), r_at(j));
                gl.begin(LINE_STRIP);
                for i in 0..=ns {
                    match q.normals {
                        GLU_FLAT => gl.normal3f(sin3[i], cos3[i], z_normal),
                        GLU_SMOOTH => gl.normal3f(sin2[i], cos2[i], z_normal),
                        _ => {}
                    }
                    gl.vertex3f(r * sin[i], r * cos[i], z);
                }
                gl.end();
            }
            for i in 0..ns {
                if lit {
                    gl.normal3f(sin2[i], cos2[i], 0.0);
                }
                gl.begin(LINE_STRIP);
                for j in 0..=stacks {
                    let r = r_at(j);
                    gl.vertex3f(r * sin[i], r * cos[i], z_at(j));
                }
                gl.end();
            }
            return;
        }
        GLU_FILL => {}
        _ => return,
    }
    for j in 0..stacks {
        let z_low = (f64::from(j) * height / f64::from(stacks)) as f32;
        let z_high = (f64::from(j + 1) * height / f64::from(stacks)) as f32;
        let r_low = (base - f64::from(delta * (j as f32 / stacks as f32))) as f32;
        let r_high = (base - f64::from(delta * ((j + 1) as f32 / stacks as f32))) as f32;
        gl.begin(QUAD_STRIP);
        for i in 0..=ns {
            match q.normals {
                GLU_FLAT => gl.normal3f(sin3[i], cos3[i], z_normal),
                GLU_SMOOTH => gl.normal3f(sin2[i], cos2[i], z_normal),
                _ => {}
            }
            let low = [r_low * sin[i], r_low * cos[i], z_low];
            let high = [r_high * sin[i], r_high * cos[i], z_high];
            let (a, b) = if q.orientation == GLU_INSIDE {
                (high, low)
            } else {
                (low, high)
            };
            gl.vertex3f(a[0], a[1], a[2]);
            gl.vertex3f(b[0], b[1], b[2]);
        }
        gl.end();
    }
}

/// `gluDisk(quadric, inner, outer, slices, loops)`: [`partial_disk`] from 0 to 360
/// degrees.
pub fn disk<G: Gl + ?Sized>(
    gl: &mut G,
    q: &Quadric,
    inner: f64,
    outer: f64,
    slices: i32,
    loops: i32,
) {
    partial_disk(gl, q, inner, outer, slices, loops, 0.0, 360.0);
}

/// `gluPartialDisk(quadric, inner, outer, slices, loops, start, sweep)`: the ring in the
/// plane `z = 0` between the radii, from `start` degrees (clockwise from +y) over
/// `sweep` (clamped to 360; negative sweeps run from `start + sweep`), normal +z (or -z
/// inside); nothing for `slices < 2`, `loops < 1`, `outer <= 0`, `inner < 0` or
/// `inner > outer`.
#[allow(clippy::too_many_arguments)]
pub fn partial_disk<G: Gl + ?Sized>(
    gl: &mut G,
    q: &Quadric,
    inner: f64,
    outer: f64,
    slices: i32,
    loops: i32,
    start: f64,
    sweep: f64,
) {
    let slices = slices.min(CACHE_SIZE - 1);
    if slices < 2 || loops < 1 || outer <= 0.0 || inner < 0.0 || inner > outer {
        return;
    }
    let (mut start, mut sweep) = (start, sweep);
    if !sweep.is_nan() && !(-360.0..=360.0).contains(&sweep) {
        sweep = 360.0;
    }
    if sweep < 0.0 {
        start += sweep;
        sweep = -sweep;
    }
    let ns = slices as usize;
    let delta = (outer - inner) as f32;
    let offset = (start / 180.0 * PI) as f32;
    let mut sin = vec![0f32; ns + 1];
    let mut cos = vec![0f32; ns + 1];
    for i in 0..=ns {
        let a = (f64::from(offset) + (PI * sweep / 180.0) * i as f64 / f64::from(slices)) as f32;
        sin[i] = f64::from(a).sin() as f32;
        cos[i] = f64::from(a).cos() as f32;
    }
    if sweep == 360.0 {
        sin[ns] = sin[0];
        cos[ns] = cos[0];
    }
    let outside = q.orientation != GLU_INSIDE;
    if q.normals == GLU_FLAT || q.normals == GLU_SMOOTH {
        gl.normal3f(0.0, 0.0, if outside { 1.0 } else { -1.0 });
    }
    let radius = |j: i32| (outer - f64::from(delta * (j as f32 / loops as f32))) as f32;
    // The radial lines: one per slice, and one more at the end of a partial disk.
    let radials = if sweep == 360.0 { ns } else { ns + 1 };
    let ring = |gl: &mut G, r: f32| {
        gl.begin(LINE_STRIP);
        for i in 0..=ns {
            gl.vertex3f(r * sin[i], r * cos[i], 0.0);
        }
        gl.end();
    };
    let radial = |gl: &mut G, i: usize| {
        gl.begin(LINE_STRIP);
        for j in 0..=loops {
            let r = radius(j);
            gl.vertex3f(r * sin[i], r * cos[i], 0.0);
        }
        gl.end();
    };
    match q.draw_style {
        GLU_POINT => {
            gl.begin(POINTS);
            for i in 0..radials {
                for j in 0..=loops {
                    let r = radius(j);
                    gl.vertex3f(r * sin[i], r * cos[i], 0.0);
                }
            }
            gl.end();
            return;
        }
        GLU_LINE => {
            if inner == outer {
                gl.begin(LINE_STRIP);
                for i in 0..=ns {
                    let (x, y) = (inner * f64::from(sin[i]), inner * f64::from(cos[i]));
                    gl.vertex3f(x as f32, y as f32, 0.0);
                }
                gl.end();
                return;
            }
            for j in 0..=loops {
                ring(gl, radius(j));
            }
            for i in 0..radials {
                radial(gl, i);
            }
            return;
        }
        GLU_SILHOUETTE => {
            if sweep < 360.0 {
                radial(gl, 0);
                radial(gl, ns);
            }
            ring(gl, radius(0));
            if inner != outer {
                ring(gl, radius(loops));
            }
            return;
        }
        GLU_FILL => {}
        _ => return,
    }
    let finish = if inner == 0.0 {
        let r = radius(loops - 1);
        gl.begin(TRIANGLE_FAN);
        gl.vertex3f(0.0, 0.0, 0.0);
        for step in 0..=ns {
            let i = if outside { ns - step } else { step };
            gl.vertex3f(r * sin[i], r * cos[i], 0.0);
        }
        gl.end();
        loops - 1
    } else {
        loops
    };
    for j in 0..finish {
        let (low, high) = (radius(j), radius(j + 1));
        gl.begin(QUAD_STRIP);
        for i in 0..=ns {
            let (a, b) = if outside { (low, high) } else { (high, low) };
            gl.vertex3f(a * sin[i], a * cos[i], 0.0);
            gl.vertex3f(b * sin[i], b * cos[i], 0.0);
        }
        gl.end();
    }
}
