//! [`SceneError`]: what is wrong, where (file, line, column, field) and a source snippet.

use std::fmt;
use std::ops::Range;
use std::path::{Path, PathBuf};

use miette::{NamedSource, SourceSpan};

/// The class of a scene-file error (the cases of `scene-format.md`, "Errors").
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ErrorKind {
    /// The scene file itself could not be read.
    Io,
    /// The text is not valid TOML.
    Syntax,
    /// A field that is not in the format (possibly misspelt).
    UnknownField,
    /// A required field is missing.
    MissingField,
    /// A value of the wrong TOML type (a string where a number is needed, ...).
    WrongType,
    /// An array of the wrong length (RGBA must have 4 components, vectors 3, ...).
    WrongLength,
    /// A number that is NaN or infinite, or too large for `f32`.
    NotFinite,
    /// A value outside its rule (GL's `GL_INVALID_VALUE` cases and the format's own).
    OutOfRange,
    /// A string that is not one of the allowed words (an unknown shape, shading, ...).
    UnknownValue,
    /// An object name, light id or shadow caster given twice.
    Duplicate,
    /// A name or light id that refers to nothing.
    UnknownReference,
    /// Fields that cannot be given together (two projections) or a degenerate combination
    /// (`eye == center`, `up` parallel to the view direction).
    Conflict,
    /// A mesh file that is missing, unreadable or not valid OBJ.
    Mesh,
}

/// An error in a scene file, naming the file, line, column and field.
///
/// `Display` (and [`SceneError::message`]) render the whole message on one line:
///
/// `FILE:LINE:COLUMN: FIELD: REASON`
///
/// for example `scene.toml:12:15: light[1].spot_cutoff: expected 0..=90 or 180, found 95`.
/// `LINE` and `COLUMN` are 1-based (columns count characters, not bytes); `FIELD` is the
/// dotted path of the field, where `light[1]` is the second `[[light]]` table of the
/// file (arrays count from 0). An I/O error on the scene file itself has no line, column
/// or field and renders as `FILE: REASON`.
///
/// It is also a [`miette::Diagnostic`] whose source snippet underlines the offending text.
#[derive(Clone, Debug, thiserror::Error)]
#[error("{message}")]
pub struct SceneError {
    /// The whole rendered message, `FILE:LINE:COLUMN: FIELD: REASON`.
    pub message: String,
    /// The class of the error.
    pub kind: ErrorKind,
    /// The scene file, as given to [`crate::load`] or [`crate::parse`].
    pub file: PathBuf,
    /// 1-based line of the offending text; 0 when there is none (I/O errors).
    pub line: u32,
    /// 1-based column (in characters) of the offending text; 0 when there is none.
    pub column: u32,
    /// Dotted path of the field, e.g. `light[1].spot_cutoff`; empty for the whole file.
    pub field: String,
    /// What was expected and what was found, without the location.
    pub reason: String,
    /// The source snippet for miette (boxed: keeps `Result<_, SceneError>` small).
    snippet: Box<Snippet>,
}

/// The scene text and the offending span, for [`miette::Diagnostic`].
#[derive(Clone, Debug)]
struct Snippet {
    source: NamedSource<String>,
    span: Option<SourceSpan>,
}

impl miette::Diagnostic for SceneError {
    fn source_code(&self) -> Option<&dyn miette::SourceCode> {
        Some(&self.snippet.source)
    }

    fn labels(&self) -> Option<Box<dyn Iterator<Item = miette::LabeledSpan> + '_>> {
        let span = self.snippet.span?;
        Some(Box::new(std::iter::once(
            miette::LabeledSpan::new_with_span(Some(self.kind.to_string()), span),
        )))
    }
}

impl fmt::Display for ErrorKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let s = match self {
            ErrorKind::Io => "cannot read",
            ErrorKind::Syntax => "not TOML",
            ErrorKind::UnknownField => "unknown field",
            ErrorKind::MissingField => "missing field",
            ErrorKind::WrongType => "wrong type",
            ErrorKind::WrongLength => "wrong length",
            ErrorKind::NotFinite => "not a finite number",
            ErrorKind::OutOfRange => "out of range",
            ErrorKind::UnknownValue => "unknown value",
            ErrorKind::Duplicate => "duplicate",
            ErrorKind::UnknownReference => "refers to nothing",
            ErrorKind::Conflict => "conflict",
            ErrorKind::Mesh => "bad mesh",
        };
        f.write_str(s)
    }
}

/// 1-based (line, column) of byte `offset` in `text`; the column counts characters.
///
/// An offset past the end or inside a character is clamped to the nearest character start
/// at or before it.
pub(crate) fn line_column(text: &str, offset: usize) -> (u32, u32) {
    let mut offset = offset.min(text.len());
    while !text.is_char_boundary(offset) {
        offset -= 1;
    }
    let before = &text[..offset];
    let line = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let column = before[line_start..].chars().count() + 1;
    let to_u32 = |n: usize| u32::try_from(n).unwrap_or(u32::MAX);
    (to_u32(line), to_u32(column))
}

impl SceneError {
    /// An error at byte range `span` of `text` (the scene file `file`), in field `field`.
    pub(crate) fn at(
        kind: ErrorKind,
        file: &Path,
        text: &str,
        span: Range<usize>,
        field: &str,
        reason: String,
    ) -> SceneError {
        let (line, column) = line_column(text, span.start);
        let location = format!("{}:{line}:{column}", file.display());
        let message = if field.is_empty() {
            format!("{location}: {reason}")
        } else {
            format!("{location}: {field}: {reason}")
        };
        let start = span.start.min(text.len());
        let len = span.end.min(text.len()).saturating_sub(start);
        SceneError {
            message,
            kind,
            file: file.to_path_buf(),
            line,
            column,
            field: field.to_owned(),
            reason,
            snippet: Box::new(Snippet {
                source: NamedSource::new(file.display().to_string(), text.to_owned()),
                span: Some(SourceSpan::new(start.into(), len)),
            }),
        }
    }

    /// An error reading the scene file itself: no line, column or field.
    pub(crate) fn io(file: &Path, error: &std::io::Error) -> SceneError {
        let reason = format!("cannot read the scene file: {error}");
        SceneError {
            message: format!("{}: {reason}", file.display()),
            kind: ErrorKind::Io,
            file: file.to_path_buf(),
            line: 0,
            column: 0,
            field: String::new(),
            reason,
            snippet: Box::new(Snippet {
                source: NamedSource::new(file.display().to_string(), String::new()),
                span: None,
            }),
        }
    }
}

/// The closest of `candidates` to `word` by edit distance, if it is close enough to be a
/// likely misspelling: distance <= 2 and less than half of `word`'s length (case-insensitive).
pub(crate) fn closest<'c>(
    word: &str,
    candidates: impl IntoIterator<Item = &'c str>,
) -> Option<&'c str> {
    let word_lower = word.to_lowercase();
    let limit = 2.min(word.chars().count() / 2);
    candidates
        .into_iter()
        .map(|c| (edit_distance(&word_lower, &c.to_lowercase()), c))
        .filter(|&(d, _)| d <= limit)
        .min_by_key(|&(d, _)| d)
        .map(|(_, c)| c)
}

/// Levenshtein distance between `a` and `b`, in characters.
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut diagonal = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let above = row[j + 1];
            row[j + 1] = (above + 1)
                .min(row[j] + 1)
                .min(diagonal + usize::from(ca != cb));
            diagonal = above;
        }
    }
    row[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_column_counts_from_one_in_characters() {
        let text = "ab\nçd = 1\n";
        assert_eq!(line_column(text, 0), (1, 1));
        assert_eq!(line_column(text, 3), (2, 1));
        // 'ç' is two bytes: 'd' is the second character of line 2.
        assert_eq!(line_column(text, 5), (2, 2));
        assert_eq!(line_column(text, 1000), (3, 1));
    }

    #[test]
    fn closest_suggests_misspellings_only() {
        assert_eq!(
            closest("spot_cutof", ["spot_cutoff", "spot_exponent"]),
            Some("spot_cutoff")
        );
        assert_eq!(closest("Diffuse", ["ambient", "diffuse"]), Some("diffuse"));
        assert_eq!(closest("xyz", ["ambient", "diffuse"]), None);
        assert_eq!(edit_distance("kitten", "sitting"), 3);
    }
}
