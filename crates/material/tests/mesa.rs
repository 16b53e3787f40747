//! Mesa comparison: illume's lit colours against Mesa's fixed-function
//! pipeline (llvmpipe) for random vertices, within 1/255 per channel.
//!
//! The data, `tests/data/mesa-lit.json`, is written by `cargo xtask mesa-lit`
//! (it needs Mesa's OSMesa). Lights and vertices are in eye space (specified
//! under an identity modelview), normals are used as given (GL_NORMALIZE off),
//! and the generator avoids Mesa's deviations D1-D7 of GL-REFERENCE.md.
//! `color` is Mesa's final fragment colour `clamp(primary + secondary)`.

use std::path::PathBuf;

use illume_light::Light;
use illume_material::{Face, LightModel, Lighting, Material};
use illume_math::{Mat4, Vec3, Vec4};
use serde::Deserialize;

/// The tolerance: one 8-bit level.
const TOLERANCE: f64 = 1.0 / 255.0;

#[derive(Deserialize)]
struct Table {
    generator: String,
    renderer: String,
    version: String,
    method: String,
    cases: Vec<Case>,
}

#[derive(Deserialize)]
struct Case {
    lights: Vec<LightJ>,
    front: MaterialJ,
    back: MaterialJ,
    model: ModelJ,
    vertices: Vec<VertexJ>,
}

#[derive(Deserialize)]
struct LightJ {
    ambient: [f32; 4],
    diffuse: [f32; 4],
    specular: [f32; 4],
    position: [f32; 4],
    spot_direction: [f32; 3],
    spot_exponent: f32,
    spot_cutoff: f32,
    constant_attenuation: f32,
    linear_attenuation: f32,
    quadratic_attenuation: f32,
}

#[derive(Deserialize)]
struct MaterialJ {
    ambient: [f32; 4],
    diffuse: [f32; 4],
    specular: [f32; 4],
    emission: [f32; 4],
    shininess: f32,
}

#[derive(Deserialize)]
struct ModelJ {
    ambient: [f32; 4],
    local_viewer: bool,
    two_side: bool,
    separate_specular: bool,
}

#[derive(Deserialize)]
struct VertexJ {
    position: [f32; 3],
    normal: [f32; 3],
    back_facing: bool,
    color: [f64; 4],
}

impl LightJ {
    fn light(&self) -> Light {
        Light {
            ambient: Vec4::from_array(self.ambient),
            diffuse: Vec4::from_array(self.diffuse),
            specular: Vec4::from_array(self.specular),
            position: Vec4::from_array(self.position),
            spot_direction: Vec3::from_array(self.spot_direction),
            spot_exponent: self.spot_exponent,
            spot_cutoff: self.spot_cutoff,
            constant_attenuation: self.constant_attenuation,
            linear_attenuation: self.linear_attenuation,
            quadratic_attenuation: self.quadratic_attenuation,
        }
    }
}

impl MaterialJ {
    fn material(&self) -> Material {
        Material {
            ambient: Vec4::from_array(self.ambient),
            diffuse: Vec4::from_array(self.diffuse),
            specular: Vec4::from_array(self.specular),
            emission: Vec4::from_array(self.emission),
            shininess: self.shininess,
        }
    }
}

impl Case {
    fn lighting(&self) -> Lighting {
        let model = LightModel {
            ambient: Vec4::from_array(self.model.ambient),
            local_viewer: self.model.local_viewer,
            two_side: self.model.two_side,
            separate_specular: self.model.separate_specular,
        };
        let mut l = Lighting::new(model, self.front.material(), self.back.material());
        for light in &self.lights {
            let light = light.light();
            light.validate().expect("the generator writes valid lights");
            l.add_light(&light, Mat4::IDENTITY); // given in eye space
        }
        l.front.validate().expect("valid front material");
        l.back.validate().expect("valid back material");
        l
    }
}

/// `tests/data/mesa-lit.json`, or the file named by `ILLUME_MESA_LIT` (to try another table).
fn data_path() -> PathBuf {
    std::env::var_os("ILLUME_MESA_LIT")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/mesa-lit.json")
        })
}

#[test]
fn lit_colours_match_mesa_within_one_8_bit_level() {
    let path = data_path();
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| {
        panic!(
            "cannot read {}: {e}\nThe Mesa comparison data is missing: regenerate it with `cargo xtask mesa-lit` \
             (needs Mesa's OSMesa, e.g. Debian's libosmesa6).",
            path.display()
        )
    });
    let table: Table = serde_json::from_str(&text).unwrap_or_else(|e| {
        panic!("{} does not follow the mesa-lit schema: {e}\nRegenerate it with `cargo xtask mesa-lit`.", path.display())
    });
    let vertices: usize = table.cases.iter().map(|c| c.vertices.len()).sum();
    assert!(
        vertices > 0,
        "{} has no vertices; regenerate it with `cargo xtask mesa-lit`",
        path.display()
    );

    let mut failures = Vec::new();
    let mut worst = (0.0f64, String::new());
    for (ci, case) in table.cases.iter().enumerate() {
        let lighting = case.lighting();
        for (vi, v) in case.vertices.iter().enumerate() {
            let face = if v.back_facing {
                Face::Back
            } else {
                Face::Front
            };
            let p = Vec3::from_array(v.position);
            let n = Vec3::from_array(v.normal);
            let ours = lighting.eval(p, n, face).color().as_dvec4().to_array();
            let ours64 = lighting
                .eval_f64(p.as_dvec3(), n.as_dvec3(), face)
                .color()
                .to_array();
            for (which, got) in [("f32", ours), ("f64", ours64)] {
                let diff = (0..4)
                    .map(|k| (got[k] - v.color[k]).abs())
                    .fold(0.0, f64::max);
                let what = format!(
                    "case {ci} vertex {vi} ({which}): illume {got:?}, Mesa {:?}",
                    v.color
                );
                if diff > worst.0 {
                    worst = (diff, what.clone());
                }
                if diff > TOLERANCE {
                    failures.push(what);
                }
            }
        }
    }
    eprintln!(
        "mesa-lit: {} comparisons, worst difference {:.3e} ({})",
        2 * vertices,
        worst.0,
        worst.1
    );
    assert!(
        failures.is_empty(),
        "{} of {} comparisons differ from Mesa by more than 1/255 ({}, {}, {}; {}; {}).\nWorst ({:.2} levels): {}\nFirst ones:\n{}",
        failures.len(),
        2 * vertices,
        table.generator,
        table.renderer,
        table.version,
        table.method,
        path.display(),
        worst.0 * 255.0,
        worst.1,
        failures
            .iter()
            .take(10)
            .cloned()
            .collect::<Vec<_>>()
            .join("\n"),
    );
}
