//! Property tests: arbitrary text and mutated valid scenes never panic; every error is
//! located inside the text, and every accepted scene satisfies the model's invariants.

use std::path::{Path, PathBuf};

use illume_scene::{ErrorKind, LightSpace, Scene, SceneError, parse};
use proptest::prelude::*;

fn data_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data")
}

/// Checks what every result of `parse(text, file)` must satisfy.
fn check(text: &str, file: &Path) {
    match parse(text, file) {
        Ok(scene) => check_scene(&scene),
        Err(e) => check_error(&e, text, file),
    }
}

fn check_error(e: &SceneError, text: &str, file: &Path) {
    assert_ne!(e.kind, ErrorKind::Io, "{}", e.message);
    let lines = text.split('\n').count();
    assert!(
        e.line >= 1 && e.line as usize <= lines,
        "{} (text has {lines} lines)",
        e.message
    );
    assert!(e.column >= 1, "{}", e.message);
    let prefix = format!("{}:{}:{}: ", file.display(), e.line, e.column);
    assert!(e.message.starts_with(&prefix), "{}", e.message);
    assert!(e.message.ends_with(&e.reason), "{}", e.message);
}

fn check_scene(scene: &Scene) {
    let o = &scene.output;
    assert!((1..=16384).contains(&o.width) && (1..=16384).contains(&o.height));
    assert!(
        o.background
            .to_array()
            .iter()
            .all(|c| (0.0..=1.0).contains(c))
    );
    let n = scene.objects.len();
    for (i, l) in scene.lights.iter().enumerate() {
        assert!(l.id <= 7);
        assert!(scene.lights[..i].iter().all(|m| m.id != l.id));
        assert!(l.light.validate().is_ok());
        if let LightSpace::Object(k) = l.frame {
            assert!(k < n);
        }
    }
    for object in &scene.objects {
        assert!(object.material.validate().is_ok() && object.back_material.validate().is_ok());
        let v = object.mesh.positions.len() as u32;
        assert!(object.mesh.triangles.iter().flatten().all(|&i| i < v));
    }
    for s in &scene.shadows {
        assert!(s.receiver < n && s.casters.iter().all(|&c| c < n));
        assert!(scene.lights.iter().any(|l| l.id == s.light));
    }
}

const TOKENS: &[&str] = &[
    "nan",
    "inf",
    "-inf",
    "-0",
    "0",
    "1",
    "-1",
    "2.5",
    "1e39",
    "180",
    "90.5",
    "128",
    "129",
    "16385",
    "7",
    "8",
    "99999999999999999999",
    "0x10",
    "\"x\"",
    "\"floor\"",
    "\"teapot\"",
    "\"eye\"",
    "[]",
    "[0, 0, 0]",
    "[0, 0, 0, 0]",
    "[1, 2]",
    "{}",
    "{ shape = \"cube\" }",
    "true",
    "=",
    "[",
    "]",
    "{",
    "}",
    ",",
    "\n",
    "#",
    "[[object]]",
    "[[light]]",
    "[[shadow]]",
    "[camera]",
    "ortho = {}",
    "id = 0",
    "name = \"floor\"",
    "é",
    "\"",
];

#[derive(Clone, Debug)]
enum Mutation {
    /// Delete `len` characters at the given fraction of the text.
    Delete(f64, usize),
    /// Insert a token at the given fraction of the text.
    Insert(f64, usize),
    /// Replace the n-th number of the text by a token.
    ReplaceNumber(usize, usize),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        (0.0..1.0, 1usize..20).prop_map(|(at, len)| Mutation::Delete(at, len)),
        (0.0..1.0, 0..TOKENS.len()).prop_map(|(at, t)| Mutation::Insert(at, t)),
        (0usize..200, 0..TOKENS.len()).prop_map(|(n, t)| Mutation::ReplaceNumber(n, t)),
    ]
}

fn apply(text: &str, mutations: &[Mutation]) -> String {
    let mut chars: Vec<char> = text.chars().collect();
    for m in mutations {
        match *m {
            Mutation::Delete(at, len) => {
                let start = ((chars.len() as f64) * at) as usize;
                let end = (start + len).min(chars.len());
                chars.drain(start.min(end)..end);
            }
            Mutation::Insert(at, t) => {
                let at = ((chars.len() as f64) * at) as usize;
                chars.splice(at..at, TOKENS[t].chars());
            }
            Mutation::ReplaceNumber(n, t) => {
                let s: String = chars.iter().collect();
                let numbers: Vec<(usize, usize)> = number_spans(&s);
                if let Some(&(start, end)) = numbers.get(n % numbers.len().max(1)) {
                    chars.splice(start..end, TOKENS[t].chars());
                }
            }
        }
    }
    chars.into_iter().collect()
}

/// Character ranges of the runs of digits (with `.`, `-`) in `s`.
fn number_spans(s: &str) -> Vec<(usize, usize)> {
    let mut spans = Vec::new();
    let mut start = None;
    for (i, c) in s.chars().chain(std::iter::once(' ')).enumerate() {
        let numeric = c.is_ascii_digit() || c == '.' || c == '-';
        match (start, numeric) {
            (None, true) => start = Some(i),
            (Some(s0), false) => {
                spans.push((s0, i));
                start = None;
            }
            _ => {}
        }
    }
    spans
}

fn seeds() -> Vec<String> {
    ["example.toml", "with_obj.toml"]
        .iter()
        .map(|f| std::fs::read_to_string(data_dir().join(f)).unwrap())
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 512, ..ProptestConfig::default() })]

    #[test]
    fn arbitrary_text_never_panics(text in any::<String>()) {
        check(&text, Path::new("any.toml"));
    }

    #[test]
    fn toml_like_text_never_panics(text in "([\\[\\]a-z_ =\"0-9.,{}#\n-]|light|object|shadow|camera|output|mesh|shape|id|sphere){0,120}") {
        check(&text, Path::new("like.toml"));
    }

    #[test]
    fn mutated_scenes_never_panic(seed in 0usize..2, mutations in prop::collection::vec(mutation(), 1..4)) {
        let text = apply(&seeds()[seed], &mutations);
        check(&text, &data_dir().join("mutated.toml"));
    }
}

#[test]
fn the_seeds_are_valid() {
    for seed in seeds() {
        let scene = parse(&seed, &data_dir().join("seed.toml")).unwrap();
        check_scene(&scene);
    }
}
