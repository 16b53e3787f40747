//! [`SceneError`]: what is wrong, where (file, line, column, field) and a source snippet.

use std::fmt;
use std::ops::Range;
use std::path::{Path, PathBuf};

use miette::SourceSpan;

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

/// The offending part of the scene text and its span, for [`miette::Diagnostic`].
#[derive(Clone, Debug)]
struct Snippet {
    source: Excerpt,
    span: Option<SourceSpan>,
}

/// At most this many characters of the offending line are kept before the error's start,
/// and at most [`EXCERPT_AFTER`] from it on: the report of an error on a 3-million-number
/// line, or past column 65,535 (where miette's graphical handler cannot pad), stays a
/// few lines long.
pub(crate) const EXCERPT_BEFORE: usize = 120;
/// See [`EXCERPT_BEFORE`].
pub(crate) const EXCERPT_AFTER: usize = 120;

/// A window of one line of the scene text, which miette shows at its real line and
/// column: the source of a [`SceneError`]'s report.
#[derive(Clone, Debug)]
struct Excerpt {
    name: String,
    text: String,
    /// 0-based line of the window in the scene file.
    line: usize,
    /// 0-based column (in characters) of the window's first character.
    column: usize,
}

impl Excerpt {
    /// The window of `text` around byte range `span` (its first line only), and the span
    /// relative to the window.
    fn around(name: String, text: &str, span: Range<usize>) -> (Excerpt, SourceSpan) {
        let start = floor_char(text, span.start.min(text.len()));
        let line_start = text[..start].rfind('\n').map_or(0, |i| i + 1);
        let line_end = text[start..].find('\n').map_or(text.len(), |i| start + i);
        let before = &text[line_start..start];
        let skip = before.chars().count().saturating_sub(EXCERPT_BEFORE);
        let from = line_start
            + before
                .char_indices()
                .nth(skip)
                .map_or(before.len(), |(i, _)| i);
        let after = &text[start..line_end];
        let to = start
            + after
                .char_indices()
                .nth(EXCERPT_AFTER)
                .map_or(after.len(), |(i, _)| i);
        let end = floor_char(text, span.end.clamp(start, to));
        let excerpt = Excerpt {
            name,
            text: text[from..to].to_owned(),
            line: text[..line_start].matches('\n').count(),
            column: skip,
        };
        (excerpt, SourceSpan::new((start - from).into(), end - start))
    }
}

/// The largest character boundary of `text` at or before `offset`.
fn floor_char(text: &str, mut offset: usize) -> usize {
    while !text.is_char_boundary(offset) {
        offset -= 1;
    }
    offset
}

impl miette::SourceCode for Excerpt {
    fn read_span<'a>(
        &'a self,
        span: &SourceSpan,
        context_lines_before: usize,
        context_lines_after: usize,
    ) -> Result<Box<dyn miette::SpanContents<'a> + 'a>, miette::MietteError> {
        let inner = self
            .text
            .read_span(span, context_lines_before, context_lines_after)?;
        let column = if inner.line() == 0 {
            inner.column() + self.column
        } else {
            inner.column()
        };
        Ok(Box::new(miette::MietteSpanContents::new_named(
            self.name.clone(),
            inner.data(),
            *inner.span(),
            inner.line() + self.line,
            column,
            inner.line_count(),
        )))
    }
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
        let (excerpt, span) = Excerpt::around(file.display().to_string(), text, span);
        SceneError {
            message,
            kind,
            file: file.to_path_buf(),
            line,
            column,
            field: field.to_owned(),
            reason,
            snippet: Box::new(Snippet {
                source: excerpt,
                span: Some(span),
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
                source: Excerpt {
                    name: file.display().to_string(),
                    text: String::new(),
                    line: 0,
                    column: 0,
                },
                span: None,
            }),
        }
    }
}

/// At most this many names are listed in a message; the rest are counted ("and 99,990 more").
pub(crate) const MAX_LISTED: usize = 10;

/// `items` joined by `sep`, at most [`MAX_LISTED`] of them, then `and N more`.
pub(crate) fn capped_list(items: &[String], sep: &str) -> String {
    let mut out = items
        .iter()
        .take(MAX_LISTED)
        .cloned()
        .collect::<Vec<_>>()
        .join(sep);
    if items.len() > MAX_LISTED {
        out.push_str(&format!(
            " and {} more",
            thousands(items.len() - MAX_LISTED)
        ));
    }
    out
}

/// `n` with a comma every three digits: `99990` is `99,990`.
pub(crate) fn thousands(n: usize) -> String {
    let digits = n.to_string();
    let mut out = String::new();
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i).is_multiple_of(3) {
            out.push(',');
        }
        out.push(c);
    }
    out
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
