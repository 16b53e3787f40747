//! `cargo xtask conform`: random scenes, rendered by illume and by Mesa, compared.
//!
//! The catalogue covers each feature on purpose; this covers their combinations by
//! chance. Each scene is written as scene-file text (so the parser is in the loop too),
//! from a seeded generator: the same seed gives the same scenes. Scenes stay out of
//! Mesa's known deviations (GL-REFERENCE.md D1-D7): no shininess 0 with spotlights or
//! attenuated lights (D1), the same shininess on both faces when it is 0 (D2).
//! Failures are written to `target/conform/` (scene, both pictures, difference).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use illume_testkit::compare::{Tolerance, compare, difference_image};

/// The scene generator's draws, on the one deterministic generator (SplitMix64,
/// [`illume_testkit::Rng`]): the same stream as ever, so a seed names the same scene.
struct Draws(illume_testkit::Rng);

impl Draws {
    fn next(&mut self) -> u64 {
        self.0.next_u64()
    }
    /// Uniform in [lo, hi).
    fn f(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Uniform integer in lo..=hi.
    fn i(&mut self, lo: u32, hi: u32) -> u32 {
        lo + (self.next() % u64::from(hi - lo + 1)) as u32
    }
    fn chance(&mut self, p: f64) -> bool {
        self.f(0.0, 1.0) < p
    }
    fn pick<'a>(&mut self, items: &[&'a str]) -> &'a str {
        items[self.next() as usize % items.len()]
    }
    fn v3(&mut self, lo: f64, hi: f64) -> String {
        format!(
            "[{:.4}, {:.4}, {:.4}]",
            self.f(lo, hi),
            self.f(lo, hi),
            self.f(lo, hi)
        )
    }
    fn rgba(&mut self, hi: f64) -> String {
        format!(
            "[{:.4}, {:.4}, {:.4}, {:.4}]",
            self.f(0.0, hi),
            self.f(0.0, hi),
            self.f(0.0, hi),
            1.0
        )
    }
}

/// Generates the text of one random, valid scene.
pub fn random_scene(seed: u64) -> String {
    let mut r = Draws(illume_testkit::Rng::new(
        seed.wrapping_mul(0x2545_F491_4F6C_DD1D) ^ 0x5DEE_CE66,
    ));
    let mut s = String::new();
    let (w, h) = (r.i(64, 160), r.i(48, 120));
    let _ = writeln!(
        s,
        "# random scene, seed {seed}\n[output]\nwidth = {w}\nheight = {h}"
    );
    let _ = writeln!(
        s,
        "background = [{:.3}, {:.3}, {:.3}, 1.0]",
        r.f(0.0, 0.3),
        r.f(0.0, 0.3),
        r.f(0.0, 0.3)
    );

    let (az, el, dist) = (
        r.f(0.0, std::f64::consts::TAU),
        r.f(0.15, 1.2),
        r.f(4.0, 9.0),
    );
    let eye = [
        dist * el.cos() * az.cos(),
        dist * el.sin(),
        dist * el.cos() * az.sin(),
    ];
    let _ = writeln!(
        s,
        "[camera]\neye = [{:.4}, {:.4}, {:.4}]\ncenter = {}\nup = [0.0, 1.0, 0.0]",
        eye[0],
        eye[1],
        eye[2],
        r.v3(-0.5, 0.5)
    );
    let aspect = f64::from(w) / f64::from(h);
    match r.i(0, 9) {
        0..=5 => {
            let _ = writeln!(
                s,
                "perspective = {{ fovy = {:.2}, near = {:.3}, far = {:.2} }}",
                r.f(25.0, 70.0),
                r.f(0.5, 2.0),
                r.f(20.0, 40.0)
            );
        }
        6 | 7 => {
            let e = r.f(2.5, 5.0);
            let _ = writeln!(
                s,
                "ortho = {{ left = {:.4}, right = {:.4}, bottom = {:.4}, top = {:.4}, near = {:.3}, far = {:.2} }}",
                -e * aspect,
                e * aspect,
                -e,
                e,
                r.f(-2.0, 1.0),
                r.f(15.0, 30.0)
            );
        }
        _ => {
            let e = r.f(0.3, 0.7);
            let _ = writeln!(
                s,
                "frustum = {{ left = {:.4}, right = {:.4}, bottom = {:.4}, top = {:.4}, near = {:.3}, far = {:.2} }}",
                -e * aspect,
                e * aspect * r.f(0.7, 1.3),
                -e,
                e,
                r.f(0.8, 1.5),
                r.f(20.0, 40.0)
            );
        }
    }
    let _ = writeln!(
        s,
        "[light_model]\nambient = {}\nlocal_viewer = {}\ntwo_side = {}\nseparate_specular = {}",
        r.rgba(0.3),
        r.chance(0.5),
        r.chance(0.5),
        r.chance(0.4)
    );

    let n_objects = r.i(1, 4) as usize;
    let n_lights = r.i(1, 8) as usize;
    let mut ids: Vec<u32> = (0..8).collect();
    for i in (1..8).rev() {
        ids.swap(i, r.next() as usize % (i + 1));
    }
    let mut spot_or_attenuated = false;
    let mut light_ids = Vec::new();
    for &id in &ids[..n_lights] {
        light_ids.push(id);
        let _ = writeln!(s, "\n[[light]]\nid = {id}");
        let directional = r.chance(0.3);
        let p = [r.f(-5.0, 5.0), r.f(1.0, 6.0), r.f(-5.0, 5.0)];
        let _ = writeln!(
            s,
            "position = [{:.4}, {:.4}, {:.4}, {}]",
            p[0],
            p[1],
            p[2],
            if directional { "0.0" } else { "1.0" }
        );
        let frame = match r.i(0, 5) {
            0 => "eye".to_string(),
            1 => format!("obj{}", r.i(0, n_objects as u32 - 1)),
            _ => "world".to_string(),
        };
        let _ = writeln!(s, "frame = \"{frame}\"");
        let k = 1.0 / (n_lights as f64).sqrt();
        let _ = writeln!(
            s,
            "ambient = {}\ndiffuse = {}\nspecular = {}",
            r.rgba(0.2),
            r.rgba(1.1 * k),
            r.rgba(1.0)
        );
        if r.chance(0.4) {
            spot_or_attenuated = true;
            let d = [-p[0] + r.f(-1.0, 1.0), -p[1], -p[2] + r.f(-1.0, 1.0)];
            let _ = writeln!(
                s,
                "spot_direction = [{:.4}, {:.4}, {:.4}]\nspot_cutoff = {:.2}\nspot_exponent = {:.2}",
                d[0],
                d[1],
                d[2],
                r.f(10.0, 80.0),
                if r.chance(0.3) { 0.0 } else { r.f(0.0, 40.0) }
            );
        }
        if !directional && r.chance(0.4) {
            spot_or_attenuated = true;
            let _ = writeln!(
                s,
                "constant_attenuation = {:.3}\nlinear_attenuation = {:.3}\nquadratic_attenuation = {:.3}",
                r.f(0.2, 1.0),
                r.f(0.0, 0.3),
                r.f(0.0, 0.1)
            );
        }
        if r.chance(0.05) {
            let _ = writeln!(s, "enabled = false");
        }
    }

    let mut planes = Vec::new();
    for i in 0..n_objects {
        let _ = writeln!(s, "\n[[object]]\nname = \"obj{i}\"");
        // At most one floor (an untransformed plane): coplanar floors would z-fight.
        let shape = match r.pick(&["sphere", "torus", "teapot", "cube", "plane", "plane"]) {
            "plane" if !planes.is_empty() => "cube",
            other => other,
        };
        let mesh = match shape {
            "sphere" => format!(
                "{{ shape = \"sphere\", radius = {:.3}, slices = {}, stacks = {} }}",
                r.f(0.4, 1.2),
                r.i(6, 40),
                r.i(4, 20)
            ),
            "torus" => format!(
                "{{ shape = \"torus\", inner = {:.3}, outer = {:.3}, sides = {}, rings = {} }}",
                r.f(0.1, 0.3),
                r.f(0.5, 1.0),
                r.i(6, 24),
                r.i(8, 40)
            ),
            "teapot" => format!(
                "{{ shape = \"teapot\", size = {:.3}, subdivisions = {} }}",
                r.f(0.4, 1.0),
                r.i(4, 10)
            ),
            "cube" => format!("{{ shape = \"cube\", size = {:.3} }}", r.f(0.5, 1.5)),
            _ => format!(
                "{{ shape = \"plane\", size = {:.3}, divisions = {} }}",
                r.f(4.0, 10.0),
                r.i(1, 16)
            ),
        };
        let _ = writeln!(s, "mesh = {mesh}");
        if shape == "plane" {
            planes.push(i);
        } else {
            let mut t = vec![format!(
                "{{ translate = [{:.3}, {:.3}, {:.3}] }}",
                r.f(-1.5, 1.5),
                r.f(0.6, 2.0),
                r.f(-1.5, 1.5)
            )];
            t.push(format!(
                "{{ rotate = {{ angle = {:.2}, axis = {} }} }}",
                r.f(-180.0, 180.0),
                r.v3(-1.0, 1.0)
            ));
            if r.chance(0.3) {
                t.push(format!(
                    "{{ scale = [{:.3}, {:.3}, {:.3}] }}",
                    r.f(0.6, 1.4),
                    r.f(0.6, 1.4),
                    r.f(0.6, 1.4)
                ));
            }
            let _ = writeln!(s, "transform = [{}]", t.join(", "));
        }
        let _ = writeln!(
            s,
            "shading = \"{}\"",
            r.pick(&["flat", "smooth", "smooth", "phong"])
        );
        if r.chance(0.2) {
            let _ = writeln!(s, "normals = \"face\"");
        }
        if r.chance(0.15) {
            let _ = writeln!(s, "normalize = false");
        }
        if r.chance(0.25) {
            let _ = writeln!(s, "cull = \"{}\"", r.pick(&["back", "front"]));
        }
        if r.chance(0.1) {
            let _ = writeln!(s, "lighting = false");
        }
        let shininess = if spot_or_attenuated || r.chance(0.8) {
            r.f(1.0, 128.0)
        } else {
            0.0
        };
        let _ = writeln!(
            s,
            "material = {{ ambient = {}, diffuse = {}, specular = {}, emission = {}, shininess = {:.2} }}",
            r.rgba(0.4),
            r.rgba(1.0),
            r.rgba(1.0),
            if r.chance(0.2) {
                r.rgba(0.3)
            } else {
                "[0.0, 0.0, 0.0, 1.0]".into()
            },
            shininess
        );
        if r.chance(0.4) {
            let _ = writeln!(
                s,
                "back_material = {{ diffuse = {}, ambient = {} }}",
                r.rgba(1.0),
                r.rgba(0.4)
            );
        }
        if r.chance(0.25) {
            let _ = writeln!(
                s,
                "color = {}\ncolor_material = \"{}\"",
                r.rgba(1.0),
                r.pick(&[
                    "ambient",
                    "diffuse",
                    "specular",
                    "emission",
                    "ambient_and_diffuse"
                ])
            );
        }
    }
    if !planes.is_empty() && r.chance(0.6) {
        for _ in 0..r.i(1, 2) {
            let receiver = planes[r.next() as usize % planes.len()];
            let light = light_ids[r.next() as usize % light_ids.len()];
            let alpha = if r.chance(0.5) { 1.0 } else { r.f(0.2, 0.9) };
            let _ = writeln!(
                s,
                "\n[[shadow]]\nreceiver = \"obj{receiver}\"\nlight = {light}\ncolor = [{:.3}, {:.3}, {:.3}, {alpha:.3}]",
                r.f(0.0, 0.3),
                r.f(0.0, 0.3),
                r.f(0.0, 0.3)
            );
        }
    }
    s
}

/// Renders scene `seed` both ways and compares: `None` when they agree, else a
/// description of the failure (scene and pictures saved under `out_dir`).
pub fn check_seed(seed: u64, out_dir: &Path) -> Option<String> {
    let text = random_scene(seed);
    let name = format!("random-{seed}");
    let path = PathBuf::from(format!("{name}.toml"));
    let fail = |msg: String| {
        let _ = std::fs::create_dir_all(out_dir);
        let _ = std::fs::write(out_dir.join(&path), &text);
        Some(msg)
    };
    let scene = match illume::scene::parse(&text, &path) {
        Ok(s) => s,
        Err(e) => return fail(format!("{name}: the generator wrote an invalid scene: {e}")),
    };
    let ours = illume::render::render(&scene);
    let mesa = match crate::mesa::render_scene(&scene) {
        Ok(img) => img,
        Err(e) => return fail(format!("{name}: Mesa: {e:#}")),
    };
    let expected: Vec<[u8; 4]> = mesa.pixels().map(|p| p.0).collect();
    let tol = Tolerance::default();
    let Some(c) = compare(&ours.pixels, &expected, ours.width, tol.levels) else {
        return fail(format!("{name}: sizes differ"));
    };
    if c.passes(&tol) {
        return None;
    }
    let _ = std::fs::create_dir_all(out_dir);
    let save = |suffix: &str, px: &[[u8; 4]]| {
        let _ = crate::render::write_png(
            &out_dir.join(format!("{name}-{suffix}.png")),
            ours.width,
            ours.height,
            px,
        );
    };
    save("illume", &ours.pixels);
    save("mesa", &expected);
    save(
        "diff",
        &difference_image(&ours.pixels, &expected, tol.levels),
    );
    fail(format!(
        "{name}: {:.3}% within {} levels, mean {:.3}, max {} at ({}, {}): illume {:?}, Mesa {:?}",
        100.0 * c.share_within(),
        tol.levels,
        c.mean,
        c.max,
        c.worst.0,
        c.worst.1,
        c.worst_colors.0,
        c.worst_colors.1
    ))
}

/// The `conform` task: `count` scenes from `first`.
pub fn run(first: u64, count: u64, out_dir: &Path) -> anyhow::Result<()> {
    let mut failed = 0;
    for seed in first..first + count {
        if let Some(f) = check_seed(seed, out_dir) {
            failed += 1;
            println!("FAIL {f}");
        }
    }
    println!("{} passed, {failed} failed", count - failed);
    anyhow::ensure!(
        failed == 0,
        "{failed} of {count} random scenes differ from Mesa; see {}",
        out_dir.display()
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_generator_is_deterministic_and_writes_valid_scenes() {
        assert_eq!(random_scene(7), random_scene(7));
        assert_ne!(random_scene(7), random_scene(8));
        for seed in 0..200 {
            let text = random_scene(seed);
            if let Err(e) = illume::scene::parse(&text, Path::new("random.toml")) {
                panic!("seed {seed}: {e}\n{text}");
            }
        }
    }

    /// Scenes nobody chose: 24 random scenes must match Mesa like the catalogue does.
    #[test]
    fn random_scenes_match_mesa() {
        let out = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target/conform");
        let failures: Vec<String> = (1000..1024).filter_map(|s| check_seed(s, &out)).collect();
        assert!(
            failures.is_empty(),
            "{} random scenes differ from Mesa:\n{}",
            failures.len(),
            failures.join("\n")
        );
    }
}
