//! Wavefront OBJ text parsing.
//!
//! Hand-written rather than `tobj` because `tobj` reports no line numbers, and
//! the scene format promises errors that name the line.
//!
//! Accepted statements (one per line; `\n` or `\r\n` endings; a line ending
//! in `\` continues on the next one; `#` starts a comment):
//!
//! - `v x y z`, optionally followed by `w` (a rational weight, ignored, not a
//!   divisor) or by `r g b` (vertex colours, ignored);
//! - `vn x y z`: a normal, kept as written (not normalised);
//! - `vt u [v [w]]`: parsed and checked, otherwise ignored;
//! - `f r1 r2 r3 ...` with references `v`, `v/vt`, `v//vn` or `v/vt/vn`;
//!   index `k > 0` is the k-th element defined so far, `k < 0` counts back
//!   from the last one defined (`-1` is the latest). A polygon of `n >= 3`
//!   references becomes the fan `(r0, ri, ri+1)`, `i = 1..n-1`.
//!
//! Faces whose references all carry a normal share vertices: one mesh vertex
//! per distinct `(v, vn)` pair. Faces without normals use the geometric
//! normal of each fan triangle ([`crate::face_normal`], zero for a degenerate
//! one): each such triangle gets three vertices of its own. A face that mixes
//! references with and without normals is an error.
//!
//! Ignored without error: `o`, `g`, `s`, `usemtl`, `mtllib`, `l`, `p`, and
//! every other statement this module does not know (`vp`, `cstype`, ...), as
//! most loaders do: they do not change the triangles.
//!
//! A text may start with a UTF-8 byte-order mark (U+FEFF), which is skipped, as TOML
//! readers do. A face may have at most [`MAX_FACE_REFERENCES`] references, and
//! [`parse_limited`] stops, with an error at the line that crosses it, as soon as what it
//! has built would exceed a number of bytes.
//!
//! Errors name the 1-based line: a number that does not parse, NaN or
//! infinite values, missing or extra numbers, index 0, an index out of
//! range, a face with fewer than 3 references, a malformed reference, and a
//! text without any face ("no faces", reported at the last line). Parsing
//! never panics, whatever the input.

use super::{Mesh, face_normal};
use illume_math::Vec3;
use std::collections::HashMap;

/// An OBJ error at a 1-based line.
#[derive(Clone, Debug, PartialEq)]
pub struct ObjError {
    /// 1-based line number.
    pub line: usize,
    /// What is wrong there.
    pub message: String,
}

impl std::fmt::Display for ObjError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "line {}: {}", self.line, self.message)
    }
}

impl std::error::Error for ObjError {}

/// One parsed face reference: position index, normal index (zero-based, resolved).
#[derive(Clone, Copy)]
struct Ref {
    v: usize,
    vn: Option<usize>,
}

/// The most references a face may have: 65,536. A polygon of more is not a model but an
/// attack: one line of 5 million references once took 2.5 GB to load.
pub const MAX_FACE_REFERENCES: usize = 1 << 16;

/// Parser state.
#[derive(Default)]
struct Parser {
    positions: Vec<Vec3>,
    normals: Vec<Vec3>,
    texcoords: usize,
    mesh: Mesh,
    welded: HashMap<(usize, usize), u32>,
    faces: usize,
}

/// Parses `tok` as a finite `f32`.
fn number(tok: &str, what: &str) -> Result<f32, String> {
    let x: f32 = tok
        .parse()
        .map_err(|_| format!("{what}: `{}` is not a number", clip(tok)))?;
    if x.is_finite() {
        Ok(x)
    } else {
        Err(format!("{what}: `{}` is not finite", clip(tok)))
    }
}

/// At most 40 characters of `tok`, for messages.
fn clip(tok: &str) -> String {
    let mut s: String = tok.chars().take(40).collect();
    if s.len() < tok.len() {
        s.push_str("...");
    }
    s
}

/// Resolves an OBJ index (1-based, or negative = relative) against `count` elements.
fn resolve(tok: &str, count: usize, what: &str) -> Result<usize, String> {
    let k: i64 = tok
        .parse()
        .map_err(|_| format!("{what} index `{}` is not an integer", clip(tok)))?;
    if k == 0 {
        return Err(format!("{what} index 0 (OBJ indices start at 1)"));
    }
    let resolved = if k > 0 {
        usize::try_from(k - 1).ok().filter(|&i| i < count)
    } else {
        usize::try_from(k.unsigned_abs())
            .ok()
            .and_then(|back| count.checked_sub(back))
    };
    resolved.ok_or_else(|| format!("{what} index {k} is out of range ({count} defined so far)"))
}

impl Parser {
    fn statement(&mut self, line: &str) -> Result<(), String> {
        let mut toks = line.split_ascii_whitespace();
        let Some(keyword) = toks.next() else {
            return Ok(());
        };
        let args: Vec<&str> = toks.collect();
        match keyword {
            "v" => {
                if args.len() < 3 {
                    return Err(format!("`v` needs 3 coordinates, found {}", args.len()));
                }
                if !matches!(args.len(), 3 | 4 | 6) {
                    return Err(format!(
                        "`v` takes x y z, x y z w or x y z r g b; found {} numbers",
                        args.len()
                    ));
                }
                let mut c = [0f32; 3];
                for (i, tok) in args.iter().enumerate() {
                    let x = number(tok, "vertex")?;
                    if let Some(slot) = c.get_mut(i) {
                        *slot = x;
                    }
                }
                self.positions.push(Vec3::from_array(c));
            }
            "vn" => {
                if args.len() != 3 {
                    return Err(format!("`vn` needs 3 numbers, found {}", args.len()));
                }
                let mut c = [0f32; 3];
                for (slot, tok) in c.iter_mut().zip(&args) {
                    *slot = number(tok, "normal")?;
                }
                self.normals.push(Vec3::from_array(c));
            }
            "vt" => {
                if !(1..=3).contains(&args.len()) {
                    return Err(format!("`vt` needs 1 to 3 numbers, found {}", args.len()));
                }
                for tok in &args {
                    number(tok, "texture coordinate")?;
                }
                self.texcoords += 1;
            }
            "f" => self.face(&args)?,
            _ => {}
        }
        Ok(())
    }

    fn reference(&self, tok: &str) -> Result<Ref, String> {
        let mut parts = tok.split('/');
        let v = parts.next().unwrap_or("");
        let vt = parts.next();
        let vn = parts.next();
        if parts.next().is_some() || v.is_empty() {
            return Err(format!(
                "malformed face reference `{}` (expected v, v/vt, v//vn or v/vt/vn)",
                clip(tok)
            ));
        }
        let v = resolve(v, self.positions.len(), "vertex")?;
        if let Some(vt) = vt.filter(|s| !s.is_empty()) {
            resolve(vt, self.texcoords, "texture coordinate")?;
        } else if vt.is_some() && vn.is_none() {
            return Err(format!(
                "malformed face reference `{}` (empty texture index)",
                clip(tok)
            ));
        }
        let vn = match vn {
            Some("") => {
                return Err(format!(
                    "malformed face reference `{}` (empty normal index)",
                    clip(tok)
                ));
            }
            Some(s) => Some(resolve(s, self.normals.len(), "normal")?),
            None => None,
        };
        Ok(Ref { v, vn })
    }

    fn face(&mut self, args: &[&str]) -> Result<(), String> {
        if args.len() < 3 {
            return Err(format!(
                "a face needs at least 3 vertices, found {}",
                args.len()
            ));
        }
        if args.len() > MAX_FACE_REFERENCES {
            return Err(format!(
                "a face may have at most {MAX_FACE_REFERENCES} vertices, found {}",
                args.len()
            ));
        }
        let refs = args
            .iter()
            .map(|t| self.reference(t))
            .collect::<Result<Vec<_>, _>>()?;
        let with_normals = refs.iter().filter(|r| r.vn.is_some()).count();
        if with_normals != 0 && with_normals != refs.len() {
            return Err("a face mixes vertices with and without normals".to_owned());
        }
        let too_many = || "too many vertices for u32 indices".to_owned();
        if with_normals == refs.len() {
            let mut ids = Vec::with_capacity(refs.len());
            for r in &refs {
                let vn = r.vn.unwrap_or(0);
                let id = match self.welded.get(&(r.v, vn)) {
                    Some(&id) => id,
                    None => {
                        let id =
                            u32::try_from(self.mesh.positions.len()).map_err(|_| too_many())?;
                        self.mesh.positions.push(self.positions[r.v]);
                        self.mesh.normals.push(self.normals[vn]);
                        self.welded.insert((r.v, vn), id);
                        id
                    }
                };
                ids.push(id);
            }
            for i in 1..ids.len() - 1 {
                self.mesh.triangles.push([ids[0], ids[i], ids[i + 1]]);
            }
        } else {
            for i in 1..refs.len() - 1 {
                let p = [
                    self.positions[refs[0].v],
                    self.positions[refs[i].v],
                    self.positions[refs[i + 1].v],
                ];
                let base = u32::try_from(self.mesh.positions.len()).map_err(|_| too_many())?;
                let last = base.checked_add(2).ok_or_else(too_many)?;
                let n = face_normal(p[0], p[1], p[2]);
                self.mesh.positions.extend_from_slice(&p);
                self.mesh.normals.extend_from_slice(&[n, n, n]);
                self.mesh.triangles.push([base, base + 1, last]);
            }
        }
        self.faces += 1;
        Ok(())
    }
}

/// Parses OBJ text (v, vn, f) into a mesh.
///
/// See the [module documentation](self) for the accepted statements, how
/// vertices are welded and which errors are reported.
///
/// ```
/// let m = illume_mesh::obj::parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
/// assert_eq!(m.triangles, vec![[0, 1, 2]]);
/// assert_eq!(m.normals[0], illume_math::Vec3::Z);
/// let e = illume_mesh::obj::parse("v 0 0 0\nf 1 2 3\n").unwrap_err();
/// assert_eq!(e.line, 2);
/// ```
pub fn parse(text: &str) -> Result<Mesh, ObjError> {
    parse_limited(text, u64::MAX)
}

/// Bytes the parser holds per element: a position or normal read (12), a mesh vertex
/// (position and normal, 24), a triangle (12) and a welded `(v, vn)` pair (32, with the
/// hash map's overhead).
const BYTES_READ: u64 = 12;
const BYTES_VERTEX: u64 = 24;
const BYTES_TRIANGLE: u64 = 12;
const BYTES_WELDED: u64 = 32;

impl Parser {
    /// The bytes of what has been read and built so far (see [`BYTES_READ`] and the rest).
    fn bytes(&self) -> u64 {
        let n = |x: usize| x as u64;
        (n(self.positions.len()) + n(self.normals.len())) * BYTES_READ
            + n(self.mesh.positions.len()) * BYTES_VERTEX
            + n(self.mesh.triangles.len()) * BYTES_TRIANGLE
            + n(self.welded.len()) * BYTES_WELDED
    }
}

/// [`parse`], but refused as soon as what it reads and builds would take more than
/// `max_bytes` (24 bytes per mesh vertex, 12 per triangle, 12 per `v` or `vn` read, 32 per
/// welded vertex), with an error at the line that crosses the limit. A statement adds at
/// most [`MAX_FACE_REFERENCES`] triangles, so the limit is never passed by more than that.
///
/// ```
/// let e = illume_mesh::obj::parse_limited("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", 100).unwrap_err();
/// assert_eq!(e.line, 4);
/// assert!(e.message.starts_with("the mesh would need more than 100 bytes"));
/// ```
pub fn parse_limited(text: &str, max_bytes: u64) -> Result<Mesh, ObjError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut parser = Parser::default();
    let mut pending = String::new();
    let mut pending_line = 0usize;
    let mut last_line = 0usize;
    let fail = |line: usize| move |message: String| ObjError { line, message };
    for (i, raw) in text.lines().enumerate() {
        let number = i + 1;
        last_line = number;
        if pending.is_empty() {
            pending_line = number;
        }
        let (code, has_comment) = match raw.split_once('#') {
            Some((code, _)) => (code, true),
            None => (raw, false),
        };
        match code.trim_end().strip_suffix('\\') {
            // A `\` at the very end of a line (not in a comment) continues the statement.
            Some(head) if !has_comment => {
                pending.push_str(head);
                pending.push(' ');
            }
            _ => {
                pending.push_str(code);
                let statement = std::mem::take(&mut pending);
                parser.statement(&statement).map_err(fail(pending_line))?;
                if parser.bytes() > max_bytes {
                    return Err(ObjError {
                        line: pending_line,
                        message: format!(
                            "the mesh would need more than {max_bytes} bytes (the memory it may use)"
                        ),
                    });
                }
            }
        }
    }
    if !pending.is_empty() {
        parser.statement(&pending).map_err(fail(pending_line))?;
    }
    if parser.faces == 0 {
        return Err(ObjError {
            line: last_line.max(1),
            message: "no faces".to_owned(),
        });
    }
    Ok(parser.mesh)
}
