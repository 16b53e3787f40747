//! The house rules that a reviewer would otherwise have to remember (rust-analyzer's
//! `tidy` test, for illume):
//!
//! 1. every crate under `crates/` has a `README.md`, and every crate's root source file
//!    (the facade's, xtask's too) opens with a `//!` comment;
//! 2. ARCHITECTURE.md's dependency list is the workspace's: for each crate, exactly the
//!    illume crates its `[dependencies]` name, every crate listed, and each crate listed
//!    below every crate it depends on (dependencies in one direction);
//! 3. no source file has more than [`LIMIT`] lines before its `#[cfg(test)]` module
//!    unless its opening lines give the reason in a `tidy: long file: REASON` comment
//!    (test files, benches and examples are exempt);
//! 4. `unsafe` appears only in the crates whose manifests allow it (illume-mesa,
//!    illume-capi, illume-tutor-wasm) and in two xtask files (glibc's `mallopt`, the
//!    allocation test's counting allocator), and
//!    no other manifest relaxes the workspace's `unsafe_code = "forbid"`.

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Path, PathBuf};

/// The most lines of non-test code a source file may hold without a stated reason.
const LIMIT: usize = 700;

/// Crates that may contain `unsafe` code (their manifests allow it).
const UNSAFE_CRATES: [&str; 3] = ["illume-mesa", "illume-capi", "illume-tutor-wasm"];

/// The files outside [`UNSAFE_CRATES`] with `unsafe`: xtask's `mallopt` call, and the
/// allocation test's counting allocator (`GlobalAlloc` is an unsafe trait).
const UNSAFE_FILES: [&str; 2] = ["xtask/src/main.rs", "xtask/tests/frame_allocations.rs"];

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("xtask sits in the workspace root")
        .to_path_buf()
}

/// One workspace member: its directory (relative to the root) and manifest.
struct Member {
    dir: PathBuf,
    name: String,
    manifest: toml::Table,
}

impl Member {
    /// The illume crates named in `[dependencies]` (not dev- or build-dependencies).
    fn illume_dependencies(&self) -> BTreeSet<String> {
        self.manifest
            .get("dependencies")
            .and_then(|d| d.as_table())
            .map(|d| {
                d.keys()
                    .filter(|k| k.starts_with("illume") || *k == "xtask")
                    .cloned()
                    .collect()
            })
            .unwrap_or_default()
    }

    /// The crate's root source file: `src/lib.rs`, else `src/main.rs`.
    fn root_source(&self, root: &Path) -> PathBuf {
        let lib = root.join(&self.dir).join("src/lib.rs");
        if lib.exists() {
            lib
        } else {
            root.join(&self.dir).join("src/main.rs")
        }
    }
}

fn members() -> Vec<Member> {
    let root = root();
    let mut dirs = vec![PathBuf::from("."), PathBuf::from("xtask")];
    let mut crates: Vec<PathBuf> = fs::read_dir(root.join("crates"))
        .expect("crates/")
        .map(|e| e.expect("crates/ entry").path())
        .filter(|p| p.join("Cargo.toml").exists())
        .map(|p| p.strip_prefix(&root).unwrap().to_path_buf())
        .collect();
    crates.sort();
    dirs.extend(crates);
    dirs.into_iter()
        .map(|dir| {
            let text = fs::read_to_string(root.join(&dir).join("Cargo.toml")).unwrap();
            let manifest: toml::Table = toml::from_str(&text).unwrap();
            let name = manifest["package"]["name"].as_str().unwrap().to_string();
            Member {
                dir,
                name,
                manifest,
            }
        })
        .collect()
}

/// Every `.rs` file below `dir`, skipping build output.
fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = fs::read_dir(dir) else {
        return;
    };
    for entry in entries {
        let path = entry.unwrap().path();
        let name = path.file_name().unwrap().to_string_lossy().to_string();
        if path.is_dir() {
            if !matches!(name.as_str(), "target" | "node_modules" | ".git")
                && !name.starts_with('.')
            {
                rust_files(&path, out);
            }
        } else if name.ends_with(".rs") {
            out.push(path);
        }
    }
}

/// The sources of the workspace's crates (not fuzz/, which is its own workspace).
fn sources() -> Vec<PathBuf> {
    let root = root();
    let mut files = Vec::new();
    for dir in ["src", "tests", "benches", "examples", "xtask", "crates"] {
        rust_files(&root.join(dir), &mut files);
    }
    files.sort();
    files
}

fn relative(path: &Path) -> String {
    path.strip_prefix(root())
        .unwrap()
        .to_string_lossy()
        .replace('\\', "/")
}

#[test]
fn every_crate_has_a_readme_and_an_opening_doc_comment() {
    let root = root();
    let mut missing = Vec::new();
    for m in members() {
        if m.dir.starts_with("crates") && !root.join(&m.dir).join("README.md").exists() {
            missing.push(format!("{}: no README.md", m.dir.display()));
        }
        let src = m.root_source(&root);
        let text = fs::read_to_string(&src).unwrap_or_default();
        if !text.trim_start().starts_with("//!") {
            missing.push(format!(
                "{}: does not open with a //! comment",
                relative(&src)
            ));
        }
    }
    assert!(missing.is_empty(), "{}", missing.join("\n"));
}

/// The `- crate: dep, dep` lines of ARCHITECTURE.md's "Dependencies" section, in order.
fn documented_dependencies() -> Vec<(String, BTreeSet<String>)> {
    let text = fs::read_to_string(root().join("ARCHITECTURE.md")).unwrap();
    let section = text
        .split("\n## ")
        .find(|s| s.starts_with("Dependencies"))
        .expect("ARCHITECTURE.md has a \"## Dependencies\" section");
    section
        .lines()
        .filter_map(|line| {
            let line = line.strip_prefix("- `")?;
            let (name, rest) = line.split_once('`')?;
            let deps = rest.trim_start().strip_prefix(':')?;
            let deps = deps.split(" (").next().unwrap_or("");
            let deps = deps
                .split(',')
                .map(|d| d.trim().trim_matches('`').trim_end_matches('.').to_string())
                .filter(|d| !d.is_empty() && d != "nothing")
                .collect();
            Some((name.to_string(), deps))
        })
        .collect()
}

#[test]
fn architecture_lists_the_dependencies_of_the_manifests() {
    let documented = documented_dependencies();
    let actual: BTreeMap<String, BTreeSet<String>> = members()
        .iter()
        .map(|m| (m.name.clone(), m.illume_dependencies()))
        .collect();
    let mut problems = Vec::new();
    let mut seen = BTreeSet::new();
    for (name, deps) in &documented {
        match actual.get(name) {
            None => problems.push(format!(
                "{name}: listed, but no workspace crate has that name"
            )),
            Some(real) if real != deps => problems.push(format!(
                "{name}: ARCHITECTURE.md says {deps:?}, Cargo.toml says {real:?}"
            )),
            Some(_) => {}
        }
        for d in deps {
            if !seen.contains(d) {
                problems.push(format!(
                    "{name}: depends on {d}, which is not listed above it"
                ));
            }
        }
        seen.insert(name.clone());
    }
    for name in actual.keys() {
        if !documented.iter().any(|(n, _)| n == name) {
            problems.push(format!("{name}: not in ARCHITECTURE.md's dependency list"));
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

/// Whether a file is test, bench or example code (exempt from the size limit).
fn is_test_code(rel: &str) -> bool {
    rel.split('/')
        .any(|part| matches!(part, "tests" | "benches" | "examples"))
        || rel.ends_with("/tests.rs")
}

#[test]
fn no_file_is_longer_than_the_limit_without_a_reason() {
    let mut long = Vec::new();
    for path in sources() {
        let rel = relative(&path);
        if is_test_code(&rel) {
            continue;
        }
        let text = fs::read_to_string(&path).unwrap();
        let code_lines = text
            .lines()
            .take_while(|l| l.trim() != "#[cfg(test)]")
            .count();
        if code_lines <= LIMIT {
            continue;
        }
        let reason = text.lines().take(30).find_map(|l| {
            let (_, r) = l.split_once("tidy: long file:")?;
            Some(r.trim().to_string())
        });
        if reason.is_none_or(|r| r.is_empty()) {
            long.push(format!("{rel}: {code_lines} lines (limit {LIMIT})"));
        }
    }
    assert!(
        long.is_empty(),
        "split these files by idea, or give the reason at the top \
         (`// tidy: long file: REASON`):\n{}",
        long.join("\n")
    );
}

/// `line` without its `//` comment and string literals (a rough cut, enough for a
/// keyword search: it does not track strings across lines or raw strings).
fn code_of(line: &str) -> String {
    let mut out = String::new();
    let mut in_string = false;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '\\' if in_string => {
                chars.next();
            }
            '"' => in_string = !in_string,
            '/' if !in_string && chars.peek() == Some(&'/') => break,
            _ if !in_string => out.push(c),
            _ => {}
        }
    }
    out
}

#[test]
fn unsafe_only_where_ffi_needs_it() {
    let root = root();
    let members = members();
    let mut problems = Vec::new();
    for m in &members {
        let rust = m.manifest.get("lints").and_then(|l| l.get("rust"));
        let relaxed = match rust.and_then(|r| r.get("unsafe_code")) {
            Some(level) => level.as_str() != Some("forbid"),
            // Inherits the workspace lints, or (xtask) sets none: only xtask may.
            None => rust.is_some() && m.name != "xtask",
        };
        if relaxed && !UNSAFE_CRATES.contains(&m.name.as_str()) {
            problems.push(format!(
                "{}: its manifest relaxes unsafe_code = \"forbid\"",
                m.name
            ));
        }
    }
    let allowed_dirs: Vec<PathBuf> = members
        .iter()
        .filter(|m| UNSAFE_CRATES.contains(&m.name.as_str()))
        .map(|m| root.join(&m.dir))
        .collect();
    for path in sources() {
        let rel = relative(&path);
        if allowed_dirs.iter().any(|d| path.starts_with(d)) || UNSAFE_FILES.contains(&rel.as_str())
        {
            continue;
        }
        if rel == "xtask/tests/tidy.rs" {
            continue;
        }
        let text = fs::read_to_string(&path).unwrap();
        for (i, line) in text.lines().enumerate() {
            let code = code_of(line);
            let has = code
                .split(|c: char| !(c.is_alphanumeric() || c == '_'))
                .any(|w| w == "unsafe");
            if has {
                problems.push(format!("{rel}:{}: unsafe outside the FFI crates", i + 1));
            }
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn the_rules_catch_what_they_are_for() {
    // The comment stripper keeps code and drops comments and strings.
    assert_eq!(code_of("let x = 1; // unsafe"), "let x = 1; ");
    assert_eq!(
        code_of(r#"println!("unsafe \" still"); unsafe {"#),
        "println!(); unsafe {"
    );
    // Test code is exempt from the size limit, library code is not.
    assert!(is_test_code("crates/gl/tests/context.rs"));
    assert!(is_test_code("crates/raster/src/raster/tests.rs"));
    assert!(!is_test_code("crates/gl/src/context.rs"));
    // The dependency list is read (it would be vacuous if the section were not found).
    assert!(documented_dependencies().len() >= 10);
}
