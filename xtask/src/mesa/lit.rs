//! `cargo xtask mesa-lit`: Mesa's per-vertex lit colours for random cases.
//!
//! How a colour is read back, exactly (no 8-bit rounding):
//! 1. The context has a `GL_FLOAT` (RGBA32F) colour buffer, so a fragment
//!    holds Mesa's f32 colour before any 8-bit conversion. Mesa writes
//!    `clamp(primary) + clamp(secondary)` there without the final clamp, even
//!    with `glClampColor(GL_CLAMP_FRAGMENT_COLOR, GL_TRUE)`; the read-back
//!    clamps it to [0, 1], which is what the 8-bit path's saturation does.
//! 2. Each vertex gets its own pixel. It is drawn as the provoking (last)
//!    vertex of a flat-shaded triangle whose three vertices share its
//!    normal; the pixel's colour is then that vertex's lit colour exactly.
//!    The other two vertices only place the triangle: the projection is the
//!    affine map `clip = (e.x - V.x + c.x, e.y - V.y + c.y, 0, 1)` which puts the
//!    vertex's eye position `V` at a point `c` inside its pixel; the other
//!    two sit 0.4-0.8 pixel away, so only the pixel's centre is covered.
//!    Counter-clockwise gives a front face, clockwise (`back_facing`) a back
//!    face, which two-sided lighting lights with the back material and `-n`.
//! 3. Modelview identity throughout (lights and vertices are in eye space),
//!    GL_NORMALIZE off.
//!
//! The cases avoid Mesa's deviations (GL-REFERENCE.md section 5): no
//! shininess 0 on a face when a spot or attenuated light is present (D1), both
//! faces' shininess zero or both non-zero (D2), no vertex within 1e-3 of a
//! spot cone's boundary (D3), w = 1 vertices (D4), |h| > 1e-3 (D5), unit
//! normals and attenuation with kc > 0 (D6), identity modelview (D7). They also
//! keep |n.VP| > 1e-4, away from the highlight's on/off step. Every value is
//! rounded to 7 significant digits (inputs are rounded before Mesa sees
//! them, so the file's inputs are exactly what was lit); the generator
//! checks Mesa against an f64 evaluation of the spec's equation and reports
//! the largest difference.

use std::path::Path;

use anyhow::{Context as _, ensure};
use illume::light::Light;
use illume::material::Material;
use illume::math::{DVec3, DVec4, Vec3, Vec4};
use illume_testkit::Rng;
use serde::Serialize;

use super::draw::{set_light, set_material};
use illume_mesa::{ColorFormat, MesaContext as Mesa};

use super::c;

/// The seed of the case generator (fixed: the table is reproducible).
const SEED: u64 = 0x5EED_0001_1AB1_E5ED;

/// Rounds to 7 significant digits, the precision of every value in the file.
fn r7(x: f64) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    format!("{x:.6e}").parse().expect("formatted float parses")
}

/// Rounds to `digits` decimals (shorter text for generated inputs).
fn dec(x: f64, digits: i32) -> f64 {
    r7((x * 10f64.powi(digits)).round() / 10f64.powi(digits))
}

#[derive(Serialize, Clone, Copy)]
pub(super) struct LightJ {
    pub(super) ambient: [f64; 4],
    pub(super) diffuse: [f64; 4],
    pub(super) specular: [f64; 4],
    pub(super) position: [f64; 4],
    pub(super) spot_direction: [f64; 3],
    pub(super) spot_exponent: f64,
    pub(super) spot_cutoff: f64,
    pub(super) constant_attenuation: f64,
    pub(super) linear_attenuation: f64,
    pub(super) quadratic_attenuation: f64,
}

#[derive(Serialize, Clone, Copy)]
pub(super) struct MaterialJ {
    pub(super) ambient: [f64; 4],
    pub(super) diffuse: [f64; 4],
    pub(super) specular: [f64; 4],
    pub(super) emission: [f64; 4],
    pub(super) shininess: f64,
}

#[derive(Serialize, Clone, Copy)]
pub(super) struct ModelJ {
    pub(super) ambient: [f64; 4],
    pub(super) local_viewer: bool,
    pub(super) two_side: bool,
    pub(super) separate_specular: bool,
}

#[derive(Serialize, Clone, Copy)]
pub(super) struct VertexJ {
    pub(super) position: [f64; 3],
    pub(super) normal: [f64; 3],
    pub(super) back_facing: bool,
    pub(super) color: [f64; 4],
}

#[derive(Serialize, Clone)]
pub(super) struct CaseJ {
    pub(super) lights: Vec<LightJ>,
    pub(super) front: MaterialJ,
    pub(super) back: MaterialJ,
    pub(super) model: ModelJ,
    pub(super) vertices: Vec<VertexJ>,
}

#[derive(Serialize)]
struct TableJ {
    generator: String,
    renderer: String,
    version: String,
    method: String,
    cases: Vec<CaseJ>,
}

fn f4(v: [f64; 4]) -> Vec4 {
    Vec4::new(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32)
}
fn f3(v: [f64; 3]) -> Vec3 {
    Vec3::new(v[0] as f32, v[1] as f32, v[2] as f32)
}
/// The f32 value Mesa sees, widened back to f64.
fn d3(v: [f64; 3]) -> DVec3 {
    f3(v).as_dvec3()
}
fn d4(v: [f64; 4]) -> DVec4 {
    f4(v).as_dvec4()
}

impl LightJ {
    fn to_light(self) -> Light {
        Light {
            ambient: f4(self.ambient),
            diffuse: f4(self.diffuse),
            specular: f4(self.specular),
            position: f4(self.position),
            spot_direction: f3(self.spot_direction),
            spot_exponent: self.spot_exponent as f32,
            spot_cutoff: self.spot_cutoff as f32,
            constant_attenuation: self.constant_attenuation as f32,
            linear_attenuation: self.linear_attenuation as f32,
            quadratic_attenuation: self.quadratic_attenuation as f32,
        }
    }
    fn is_spot(&self) -> bool {
        self.spot_cutoff != 180.0
    }
    fn is_attenuated(&self) -> bool {
        self.position[3] != 0.0
            && (self.constant_attenuation != 1.0
                || self.linear_attenuation != 0.0
                || self.quadratic_attenuation != 0.0)
    }
}

impl MaterialJ {
    fn to_material(self) -> Material {
        Material {
            ambient: f4(self.ambient),
            diffuse: f4(self.diffuse),
            specular: f4(self.specular),
            emission: f4(self.emission),
            shininess: self.shininess as f32,
        }
    }
}

/// The spec's lit colour (GL-REFERENCE.md section 1) in f64, of the f32 inputs:
/// `clamp(clamp(primary) + clamp(secondary))`, alpha the face's diffuse alpha.
pub(super) fn reference(
    case: &CaseJ,
    position: [f64; 3],
    normal: [f64; 3],
    back_facing: bool,
) -> [f64; 4] {
    let back = case.model.two_side && back_facing;
    let m = if back { &case.back } else { &case.front };
    let n = if back { -d3(normal) } else { d3(normal) };
    let v = d3(position);
    let (ma, md, ms, me) = (d4(m.ambient), d4(m.diffuse), d4(m.specular), d4(m.emission));
    let sh = f64::from(m.shininess as f32);
    let power = |x: f64, y: f64| {
        if y == 0.0 {
            1.0
        } else if x <= 0.0 {
            0.0
        } else {
            x.powf(y)
        }
    };
    let mut primary = me.truncate() + ma.truncate() * d4(case.model.ambient).truncate();
    let mut secondary = DVec3::ZERO;
    let vpe = if case.model.local_viewer {
        -v.normalize()
    } else {
        DVec3::Z
    };
    for l in &case.lights {
        let p = d4(l.position);
        let (vp, mut fac) = if p.w == 0.0 {
            (p.truncate().normalize(), 1.0)
        } else {
            let d = p.truncate() / p.w - v;
            let dist = d.length();
            let kc = f64::from(l.constant_attenuation as f32);
            let kl = f64::from(l.linear_attenuation as f32);
            let kq = f64::from(l.quadratic_attenuation as f32);
            (d / dist, 1.0 / (kc + kl * dist + kq * dist * dist))
        };
        if l.is_spot() {
            let t = (-vp).dot(d3(l.spot_direction).normalize());
            let cos_cut = f64::from(l.spot_cutoff as f32).to_radians().cos();
            fac *= if t >= cos_cut {
                power(t.max(0.0), f64::from(l.spot_exponent as f32))
            } else {
                0.0
            };
        }
        let ndotl = n.dot(vp);
        let h = vp + vpe;
        let ndoth = if h.length() > 0.0 {
            n.dot(h.normalize()).max(0.0)
        } else {
            0.0
        };
        let fi = if ndotl > 0.0 { 1.0 } else { 0.0 };
        let (la, ld, lspec) = (
            d4(l.ambient).truncate(),
            d4(l.diffuse).truncate(),
            d4(l.specular).truncate(),
        );
        primary += fac * (ma.truncate() * la + ndotl.max(0.0) * md.truncate() * ld);
        let s = fac * fi * power(ndoth, sh) * ms.truncate() * lspec;
        if case.model.separate_specular {
            secondary += s;
        } else {
            primary += s;
        }
    }
    let c = (primary.clamp(DVec3::ZERO, DVec3::ONE) + secondary.clamp(DVec3::ZERO, DVec3::ONE))
        .clamp(DVec3::ZERO, DVec3::ONE);
    [c.x, c.y, c.z, md.w.clamp(0.0, 1.0)]
}

fn color(rng: &mut Rng, lo: f64, hi: f64) -> [f64; 4] {
    let mut c = [0.0; 4];
    for x in &mut c[..3] {
        *x = dec(rng.range_f64(lo, hi), 3);
    }
    c[3] = if rng.chance(0.5) {
        1.0
    } else {
        dec(rng.unit_f64(), 3)
    };
    c
}

fn unit_vector(rng: &mut Rng) -> [f64; 3] {
    loop {
        let v = DVec3::new(
            rng.range_f64(-1.0, 1.0),
            rng.range_f64(-1.0, 1.0),
            rng.range_f64(-1.0, 1.0),
        );
        let l = v.length();
        if l > 0.1 && l <= 1.0 {
            let u = v / l;
            return [r7(u.x), r7(u.y), r7(u.z)];
        }
    }
}

fn material(rng: &mut Rng) -> MaterialJ {
    let emission = if rng.chance(0.3) {
        color(rng, 0.0, 0.3)
    } else {
        [0.0, 0.0, 0.0, 1.0]
    };
    let shininess = match rng.below(8) {
        0 => 0.0,
        1 => 128.0,
        2 => dec(rng.range_f64(0.0, 2.0), 3),
        _ => dec(rng.range_f64(0.0, 128.0), 2),
    };
    MaterialJ {
        ambient: color(rng, 0.0, 1.0),
        diffuse: color(rng, 0.0, 1.0),
        specular: color(rng, 0.0, 1.0),
        emission,
        shininess,
    }
}

fn light(rng: &mut Rng, center: DVec3) -> LightJ {
    let kind = rng.below(4); // 0 directional, 1 positional, 2 spot, 3 attenuated
    let ambient = if rng.chance(0.6) {
        color(rng, 0.0, 0.3)
    } else {
        [0.0, 0.0, 0.0, 1.0]
    };
    let mut l = LightJ {
        ambient,
        diffuse: color(rng, 0.0, 1.0),
        specular: color(rng, 0.0, 1.0),
        position: [0.0, 0.0, 1.0, 0.0],
        spot_direction: [0.0, 0.0, -1.0],
        spot_exponent: 0.0,
        spot_cutoff: 180.0,
        constant_attenuation: 1.0,
        linear_attenuation: 0.0,
        quadratic_attenuation: 0.0,
    };
    if kind == 0 {
        let d = unit_vector(rng);
        let s = rng.range_f64(0.5, 3.0);
        l.position = [dec(d[0] * s, 3), dec(d[1] * s, 3), dec(d[2] * s, 3), 0.0];
        if l.position[..3].iter().all(|&x| x == 0.0) {
            l.position = [0.0, 0.0, 1.0, 0.0];
        }
        return l;
    }
    let p = DVec3::new(
        rng.range_f64(-8.0, 8.0),
        rng.range_f64(-8.0, 8.0),
        rng.range_f64(-8.0, 8.0),
    );
    l.position = [dec(p.x, 3), dec(p.y, 3), dec(p.z, 3), 1.0];
    if kind == 2 {
        let to = center - p
            + DVec3::new(
                rng.range_f64(-1.5, 1.5),
                rng.range_f64(-1.5, 1.5),
                rng.range_f64(-1.5, 1.5),
            );
        let s = rng.range_f64(0.3, 2.0) / to.length().max(1e-3);
        l.spot_direction = [dec(to.x * s, 3), dec(to.y * s, 3), dec(to.z * s, 3)];
        if l.spot_direction.iter().all(|&x| x == 0.0) {
            l.spot_direction = [0.0, 0.0, -1.0];
        }
        l.spot_cutoff = dec(rng.range_f64(10.0, 90.0), 2);
        l.spot_exponent = if rng.chance(0.25) {
            0.0
        } else {
            dec(rng.range_f64(0.0, 128.0), 2)
        };
    }
    if kind == 3 || (kind == 2 && rng.chance(0.5)) {
        l.constant_attenuation = dec(rng.range_f64(0.2, 2.0), 3);
        l.linear_attenuation = if rng.chance(0.7) {
            dec(rng.range_f64(0.0, 1.0), 3)
        } else {
            0.0
        };
        l.quadratic_attenuation = if rng.chance(0.7) {
            dec(rng.range_f64(0.0, 0.3), 4)
        } else {
            0.0
        };
    }
    l
}

/// True when vertex `(v, n)` stays clear of the hard cases for every light of `case`.
fn well_conditioned(case: &CaseJ, v: [f64; 3], n: [f64; 3], back_facing: bool) -> bool {
    let back = case.model.two_side && back_facing;
    let n = if back { -d3(n) } else { d3(n) };
    let v = d3(v);
    let vpe = if case.model.local_viewer {
        -v.normalize()
    } else {
        DVec3::Z
    };
    case.lights.iter().all(|l| {
        let p = d4(l.position);
        let vp = if p.w == 0.0 {
            p.truncate().normalize()
        } else {
            let d = p.truncate() / p.w - v;
            if d.length() < 0.5 {
                return false;
            }
            d.normalize()
        };
        if n.dot(vp).abs() < 1e-4 || (vp + vpe).length() < 1e-3 {
            return false;
        }
        if l.is_spot() {
            let t = (-vp).dot(d3(l.spot_direction).normalize());
            let cos_cut = f64::from(l.spot_cutoff as f32).to_radians().cos();
            if (t - cos_cut).abs() < 1e-3 {
                return false;
            }
        }
        true
    })
}

/// One random case, deviations D1-D7 avoided.
fn case(rng: &mut Rng) -> CaseJ {
    let n_lights = match rng.below(24) {
        0..=8 => 1,
        9..=13 => 2,
        14..=16 => 3,
        17..=18 => 4,
        19 => 5,
        20 => 6,
        21 => 7,
        _ => 8,
    };
    let center = DVec3::new(
        rng.range_f64(-2.0, 2.0),
        rng.range_f64(-2.0, 2.0),
        rng.range_f64(-6.0, -1.0),
    );
    let lights: Vec<LightJ> = (0..n_lights).map(|_| light(rng, center)).collect();
    let model = ModelJ {
        ambient: if rng.chance(0.5) {
            [0.2, 0.2, 0.2, 1.0]
        } else {
            color(rng, 0.0, 0.3)
        },
        local_viewer: rng.chance(0.5),
        two_side: rng.chance(0.5),
        separate_specular: rng.chance(0.5),
    };
    let mut front = material(rng);
    let mut back = material(rng);
    // D1: no shininess 0 under a spot or attenuated light; D2: zero on both faces or neither.
    if lights.iter().any(|l| l.is_spot() || l.is_attenuated()) {
        for m in [&mut front, &mut back] {
            if m.shininess == 0.0 {
                m.shininess = dec(rng.range_f64(0.5, 64.0), 2);
            }
        }
    }
    if (front.shininess == 0.0) != (back.shininess == 0.0) {
        back.shininess = front.shininess;
    }
    let mut case = CaseJ {
        lights,
        front,
        back,
        model,
        vertices: Vec::new(),
    };
    let count = 1 + rng.below(4);
    let mut tries = 0;
    while case.vertices.len() < count && tries < 200 {
        tries += 1;
        let p = center
            + DVec3::new(
                rng.range_f64(-2.0, 2.0),
                rng.range_f64(-2.0, 2.0),
                rng.range_f64(-2.0, 2.0),
            );
        let position = [dec(p.x, 3), dec(p.y, 3), dec(p.z, 3)];
        let normal = unit_vector(rng);
        let back_facing = rng.chance(0.4);
        if well_conditioned(&case, position, normal, back_facing) {
            case.vertices.push(VertexJ {
                position,
                normal,
                back_facing,
                color: [0.0; 4],
            });
        }
    }
    case
}

/// The width of the colour buffer in pixels (one pixel per vertex).
const WIDTH: u32 = 256;

/// Lights every vertex of `cases` with Mesa; fills in `color`. Returns (GL_RENDERER, GL_VERSION).
pub(super) fn light_with_mesa(cases: &mut [CaseJ]) -> anyhow::Result<(String, String)> {
    let total: usize = cases.iter().map(|c| c.vertices.len()).sum();
    let height = (total as u32).div_ceil(WIDTH).max(1);
    let mesa = Mesa::new(WIDTH, height, ColorFormat::Rgba32F)?;
    let gl = mesa.fns();
    gl.glViewport(0, 0, WIDTH as i32, height as i32);
    gl.glClampColor(c::CLAMP_VERTEX_COLOR, c::TRUE);
    gl.glClampColor(c::CLAMP_FRAGMENT_COLOR, c::TRUE);
    gl.glClampColor(c::CLAMP_READ_COLOR, c::FALSE);
    gl.glClearColor(0.0, 0.0, 0.0, 0.0);
    gl.glClear(c::COLOR_BUFFER_BIT | c::DEPTH_BUFFER_BIT);
    gl.glDisable(c::DEPTH_TEST);
    gl.glDisable(c::DITHER);
    gl.glDisable(c::BLEND);
    gl.glDisable(c::CULL_FACE);
    gl.glDisable(c::NORMALIZE);
    gl.glShadeModel(c::FLAT);
    gl.glFrontFace(c::CCW);
    gl.glEnable(c::LIGHTING);
    gl.glMatrixMode(c::MODELVIEW);
    gl.glLoadIdentity();
    gl.check("setting up the lit-table context")?;

    let (w, h) = (f64::from(WIDTH), f64::from(height));
    let mut slot = 0u32;
    for case in cases.iter() {
        for i in 0..8u8 {
            gl.glDisable(c::LIGHT0 + u32::from(i));
        }
        for (i, l) in case.lights.iter().enumerate() {
            set_light(gl, i as u8, &l.to_light());
        }
        let m = &case.model;
        gl.light_model4(c::LIGHT_MODEL_AMBIENT, f4(m.ambient).to_array());
        gl.glLightModeli(c::LIGHT_MODEL_LOCAL_VIEWER, i32::from(m.local_viewer));
        gl.glLightModeli(c::LIGHT_MODEL_TWO_SIDE, i32::from(m.two_side));
        let control = if m.separate_specular {
            c::SEPARATE_SPECULAR_COLOR
        } else {
            c::SINGLE_COLOR
        };
        gl.glLightModeli(c::LIGHT_MODEL_COLOR_CONTROL, control as i32);
        set_material(gl, c::FRONT, &case.front.to_material());
        set_material(gl, c::BACK, &case.back.to_material());
        for v in &case.vertices {
            let (px, py) = (f64::from(slot % WIDTH), f64::from(slot / WIDTH));
            slot += 1;
            let pos = f3(v.position);
            // ndc of window point (x, y): 2x/W - 1.
            let ndc = |x: f64, y: f64| (2.0 * x / w - 1.0, 2.0 * y / h - 1.0);
            let (cx, cy) = ndc(px + 0.5, py + 0.9);
            let mut proj = [0.0; 16];
            proj[0] = 1.0;
            proj[5] = 1.0;
            proj[15] = 1.0;
            proj[12] = cx - f64::from(pos.x);
            proj[13] = cy - f64::from(pos.y);
            gl.glMatrixMode(c::PROJECTION);
            gl.load_matrix_d(&proj);
            gl.glMatrixMode(c::MODELVIEW);
            // Eye-space offsets that land 0.4 pixel left/right and 0.8 pixel below.
            let (dx, dy) = (0.4 * 2.0 / w, 0.8 * 2.0 / h);
            let left = [pos.x - dx as f32, pos.y - dy as f32, pos.z];
            let right = [pos.x + dx as f32, pos.y - dy as f32, pos.z];
            let (a, b) = if v.back_facing {
                (right, left)
            } else {
                (left, right)
            };
            gl.normal(f3(v.normal).to_array());
            gl.glBegin(c::TRIANGLES);
            gl.vertex(a);
            gl.vertex(b);
            gl.vertex(pos.to_array());
            gl.glEnd();
        }
        gl.check("lighting a case")?;
    }
    let px = mesa.read_rgba_f32();
    let mut slot = 0usize;
    for case in cases.iter_mut() {
        for v in &mut case.vertices {
            let c = &px[slot * 4..slot * 4 + 4];
            // The float buffer holds clamp(primary) + clamp(secondary) unclamped (Mesa ignores
            // GL_CLAMP_FRAGMENT_COLOR here); the 8-bit path saturates it, so clamp it the same way.
            v.color = [c[0], c[1], c[2], c[3]].map(|x| r7(f64::from(x.clamp(0.0, 1.0))));
            slot += 1;
        }
    }
    Ok((gl.get_string(c::RENDERER), gl.get_string(c::VERSION)))
}

/// The largest |Mesa - f64 spec evaluation| over every vertex component.
fn max_error(cases: &[CaseJ]) -> f64 {
    let mut worst = 0.0f64;
    for case in cases {
        for v in &case.vertices {
            let r = reference(case, v.position, v.normal, v.back_facing);
            for (a, b) in r.iter().zip(&v.color) {
                worst = worst.max((a - b).abs());
            }
        }
    }
    worst
}

/// Writes the lit-colour table: `cases` random cases lit by Mesa, as JSON (one case a line).
///
/// Schema: `{generator, renderer, version, method, cases: [{lights: [{ambient, diffuse,
/// specular, position, spot_direction, spot_exponent, spot_cutoff, constant_attenuation,
/// linear_attenuation, quadratic_attenuation}], front: {ambient, diffuse, specular,
/// emission, shininess}, back, model: {ambient, local_viewer, two_side,
/// separate_specular}, vertices: [{position, normal, back_facing, color}]}]}` where
/// `color = clamp(primary + secondary)` as Mesa computes it for that vertex.
pub fn write_lit_table(path: &Path, cases: usize) -> anyhow::Result<()> {
    let mut rng = Rng::new(SEED);
    let mut table: Vec<CaseJ> = (0..cases).map(|_| case(&mut rng)).collect();
    let (renderer, version) = light_with_mesa(&mut table)?;
    let worst = max_error(&table);
    let vertices: usize = table.iter().map(|c| c.vertices.len()).sum();
    eprintln!(
        "mesa-lit: {cases} cases, {vertices} vertices; largest |Mesa - f64 spec| = {worst:.3e}"
    );
    ensure!(
        worst < 1e-4,
        "Mesa differs from the spec's equation by {worst}: the read-back is broken"
    );
    let out = TableJ {
        generator: format!("cargo xtask mesa-lit --cases {cases} (splitmix64 seed {SEED:#x})"),
        renderer,
        version,
        method: METHOD.to_string(),
        cases: table,
    };
    let text = to_json_lines(&out)?;
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    }
    std::fs::write(path, text).with_context(|| format!("writing {}", path.display()))
}

/// The "method" field: how the colours were read back.
const METHOD: &str = "OSMesa GL_FLOAT (RGBA32F) colour buffer (Mesa leaves clamp(primary) + clamp(secondary) unclamped \
there even with glClampColor(GL_CLAMP_FRAGMENT_COLOR, GL_TRUE), so the read-back clamps it to [0, 1] as the 8-bit path does); \
each vertex is the provoking (last) vertex of a flat-shaded triangle covering one pixel centre, \
counter-clockwise (front) or clockwise (back_facing), the other two vertices sharing its normal; \
modelview identity, GL_NORMALIZE off; read with glReadPixels(GL_RGBA, GL_FLOAT): Mesa's f32 \
clamp(primary + secondary) exactly, rounded to 7 significant digits";

/// `1.0` -> `1`: drops the `.0` serde_json writes after integral floats (JSON numbers either way).
fn trim_zero_fractions(json: &str) -> String {
    let b = json.as_bytes();
    let mut out = String::with_capacity(json.len());
    let mut i = 0;
    while i < b.len() {
        let integral = b[i] == b'.'
            && b.get(i + 1) == Some(&b'0')
            && matches!(b.get(i + 2), Some(b',' | b']' | b'}'))
            && i > 0
            && b[i - 1].is_ascii_digit();
        if integral {
            i += 2;
        } else {
            out.push(char::from(b[i]));
            i += 1;
        }
    }
    out
}

/// Compact JSON with one case per line.
fn to_json_lines(t: &TableJ) -> anyhow::Result<String> {
    let mut s = String::from("{\n");
    for (k, v) in [
        ("generator", &t.generator),
        ("renderer", &t.renderer),
        ("version", &t.version),
        ("method", &t.method),
    ] {
        s += &format!("\"{k}\": {},\n", serde_json::to_string(v)?);
    }
    s += "\"cases\": [\n";
    for (i, c) in t.cases.iter().enumerate() {
        s += &trim_zero_fractions(&serde_json::to_string(c)?);
        s += if i + 1 < t.cases.len() { ",\n" } else { "\n" };
    }
    s += "]\n}\n";
    Ok(s)
}
