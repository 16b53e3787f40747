//! Reading values: the file being parsed ([`Ctx`], which builds every error), numbers,
//! integers, vectors and colours with their rules, and tables ([`Table`]) that refuse
//! keys the format does not have. Every check reports the value itself: its line, its
//! dotted field path, what was expected and what was found.

use std::ops::Range;
use std::path::Path;

use illume_math::Vec4;
use toml::Spanned;
use toml::de::{DeTable, DeValue};

use crate::error::{ErrorKind, SceneError, closest};

pub(super) type Value<'i> = Spanned<DeValue<'i>>;
pub(super) type Result<T> = std::result::Result<T, SceneError>;

/// The scene file being parsed: its text and name, for error messages.
pub(super) struct Ctx<'a> {
    pub(super) text: &'a str,
    pub(super) file: &'a Path,
}

impl Ctx<'_> {
    pub(super) fn err(
        &self,
        kind: ErrorKind,
        span: Range<usize>,
        field: &str,
        reason: String,
    ) -> SceneError {
        SceneError::at(kind, self.file, self.text, span, field, reason)
    }

    /// "float `95.0`": the value's type and how it is written (shortened to one line).
    pub(super) fn found(&self, v: &Value<'_>) -> String {
        let written = self.text.get(v.span()).unwrap_or("");
        let mut line = written.lines().next().unwrap_or("").trim().to_owned();
        if line.chars().count() > 40 || written.trim().lines().nth(1).is_some() {
            line = line.chars().take(40).collect::<String>() + "...";
        }
        format!("{} `{line}`", type_name(v.get_ref()))
    }

    pub(super) fn wrong_type(&self, v: &Value<'_>, field: &str, expected: &str) -> SceneError {
        self.err(
            ErrorKind::WrongType,
            v.span(),
            field,
            format!("expected {expected}, found {}", self.found(v)),
        )
    }

    pub(super) fn line_of(&self, span: &Range<usize>) -> u32 {
        crate::error::line_column(self.text, span.start).0
    }
}

pub(super) fn type_name(v: &DeValue<'_>) -> &'static str {
    match v {
        DeValue::String(_) => "a string",
        DeValue::Integer(_) => "an integer",
        DeValue::Float(_) => "a float",
        DeValue::Boolean(_) => "a boolean",
        DeValue::Datetime(_) => "a datetime",
        DeValue::Array(_) => "an array",
        DeValue::Table(_) => "a table",
    }
}

/// `parent.key`, or `key` at the top level.
pub(super) fn join(parent: &str, key: &str) -> String {
    if parent.is_empty() {
        key.to_owned()
    } else {
        format!("{parent}.{key}")
    }
}

/// A number (integer or float) as f32: finite and representable, else an error.
pub(super) fn number(ctx: &Ctx<'_>, v: &Value<'_>, field: &str) -> Result<f32> {
    let x = match v.get_ref() {
        DeValue::Integer(i) => i64::from_str_radix(i.as_str(), i.radix())
            .map(|i| i as f64)
            .ok(),
        DeValue::Float(f) => f.as_str().replace('_', "").parse::<f64>().ok(),
        _ => return Err(ctx.wrong_type(v, field, "a number")),
    };
    let Some(x) = x else {
        return Err(ctx.err(
            ErrorKind::OutOfRange,
            v.span(),
            field,
            format!(
                "expected a number that fits in 32 bits, found {}",
                ctx.found(v)
            ),
        ));
    };
    if !x.is_finite() || !(x as f32).is_finite() {
        let what = if x.is_finite() {
            "a number within f32's range"
        } else {
            "a finite number"
        };
        return Err(ctx.err(
            ErrorKind::NotFinite,
            v.span(),
            field,
            format!("expected {what}, found {}", ctx.found(v)),
        ));
    }
    Ok(x as f32)
}

/// An integer in `lo..=hi`.
pub(super) fn integer(ctx: &Ctx<'_>, v: &Value<'_>, field: &str, lo: i64, hi: i64) -> Result<i64> {
    let DeValue::Integer(i) = v.get_ref() else {
        return Err(ctx.wrong_type(v, field, "an integer"));
    };
    match i64::from_str_radix(i.as_str(), i.radix()) {
        Ok(n) if (lo..=hi).contains(&n) => Ok(n),
        _ => Err(ctx.err(
            ErrorKind::OutOfRange,
            v.span(),
            field,
            format!("expected an integer in {lo}..={hi}, found {}", ctx.found(v)),
        )),
    }
}

/// `Err(OutOfRange)` at `v` unless `ok`.
pub(super) fn rule(
    ctx: &Ctx<'_>,
    ok: bool,
    v: &Value<'_>,
    field: &str,
    expected: &str,
) -> Result<()> {
    if ok {
        Ok(())
    } else {
        Err(ctx.err(
            ErrorKind::OutOfRange,
            v.span(),
            field,
            format!("expected {expected}, found {}", ctx.found(v)),
        ))
    }
}

/// An array of exactly `N` numbers, each finite and satisfying `component_ok`.
pub(super) fn vector<const N: usize>(
    ctx: &Ctx<'_>,
    v: &Value<'_>,
    field: &str,
    what: &str,
    component_ok: Option<(&dyn Fn(f32) -> bool, &str)>,
) -> Result<[f32; N]> {
    let DeValue::Array(items) = v.get_ref() else {
        return Err(ctx.wrong_type(v, field, &format!("{what} (an array of {N} numbers)")));
    };
    if items.len() != N {
        return Err(ctx.err(
            ErrorKind::WrongLength,
            v.span(),
            field,
            format!(
                "expected {what} (an array of {N} numbers), found an array of {} items",
                items.len()
            ),
        ));
    }
    let mut out = [0.0; N];
    for (i, item) in items.iter().enumerate() {
        let path = format!("{field}[{i}]");
        out[i] = number(ctx, item, &path)?;
        if let Some((ok, expected)) = component_ok {
            rule(ctx, ok(out[i]), item, &path, expected)?;
        }
    }
    Ok(out)
}

pub(super) fn non_negative(x: f32) -> bool {
    x >= 0.0
}

pub(super) fn unit_interval(x: f32) -> bool {
    (0.0..=1.0).contains(&x)
}

/// A table being read: its entries, span and dotted path.
pub(super) struct Table<'c, 't, 'i> {
    pub(super) ctx: &'c Ctx<'c>,
    entries: &'t DeTable<'i>,
    pub(super) span: Range<usize>,
    pub(super) path: String,
}

impl<'c, 't, 'i> Table<'c, 't, 'i> {
    /// `v` as a table whose keys are all in `allowed`.
    pub(super) fn open(
        ctx: &'c Ctx<'c>,
        v: &'t Value<'i>,
        path: String,
        allowed: &[&str],
    ) -> Result<Self> {
        let DeValue::Table(entries) = v.get_ref() else {
            return Err(ctx.wrong_type(v, &path, "a table"));
        };
        Self::from_entries(ctx, entries, v.span(), path, allowed)
    }

    pub(super) fn from_entries(
        ctx: &'c Ctx<'c>,
        entries: &'t DeTable<'i>,
        span: Range<usize>,
        path: String,
        allowed: &[&str],
    ) -> Result<Self> {
        let table = Table {
            ctx,
            entries,
            span,
            path,
        };
        if let Some((key, _)) = table
            .sorted()
            .into_iter()
            .find(|(k, _)| !allowed.contains(&k.get_ref().as_ref()))
        {
            let name: &str = key.get_ref();
            let hint = match closest(name, allowed.iter().copied()) {
                Some(c) => format!("; did you mean `{c}`?"),
                None => format!("; expected one of: {}", allowed.join(", ")),
            };
            return Err(ctx.err(
                ErrorKind::UnknownField,
                key.span(),
                &join(&table.path, name),
                format!("unknown field `{name}`{hint}"),
            ));
        }
        Ok(table)
    }

    /// Entries in file order (toml's map is sorted by key).
    pub(super) fn sorted(&self) -> Vec<(&'t Spanned<std::borrow::Cow<'i, str>>, &'t Value<'i>)> {
        let mut entries: Vec<_> = self.entries.iter().collect();
        entries.sort_by_key(|(k, _)| k.span().start);
        entries
    }

    pub(super) fn path(&self, key: &str) -> String {
        join(&self.path, key)
    }

    pub(super) fn get(&self, key: &str) -> Option<&'t Value<'i>> {
        self.entries.get(key)
    }

    /// The span of `key`'s value, or of the table when it is absent.
    pub(super) fn span_of(&self, key: &str) -> Range<usize> {
        self.get(key).map_or(self.span.clone(), |v| v.span())
    }

    pub(super) fn missing(&self, key: &str, what: &str) -> SceneError {
        let place = if self.path.is_empty() {
            "the file".to_owned()
        } else {
            format!("`{}`", self.path)
        };
        self.ctx.err(
            ErrorKind::MissingField,
            self.span.clone(),
            &self.path(key),
            format!("missing field `{key}` ({what}) in {place}"),
        )
    }

    pub(super) fn required(&self, key: &str, what: &str) -> Result<&'t Value<'i>> {
        self.get(key).ok_or_else(|| self.missing(key, what))
    }

    /// A number satisfying `ok` (described by `expected`), or `default` when absent.
    pub(super) fn number(
        &self,
        key: &str,
        default: f32,
        ok: impl Fn(f32) -> bool,
        expected: &str,
    ) -> Result<f32> {
        match self.get(key) {
            None => Ok(default),
            Some(v) => self.checked_number(v, key, ok, expected),
        }
    }

    pub(super) fn required_number(&self, key: &str) -> Result<f32> {
        let v = self.required(key, "a number")?;
        self.checked_number(v, key, |_| true, "")
    }

    pub(super) fn checked_number(
        &self,
        v: &Value<'_>,
        key: &str,
        ok: impl Fn(f32) -> bool,
        expected: &str,
    ) -> Result<f32> {
        let path = self.path(key);
        let x = number(self.ctx, v, &path)?;
        rule(self.ctx, ok(x), v, &path, expected)?;
        Ok(x)
    }

    pub(super) fn boolean(&self, key: &str, default: bool) -> Result<bool> {
        match self.get(key) {
            None => Ok(default),
            Some(v) => match v.get_ref() {
                DeValue::Boolean(b) => Ok(*b),
                _ => Err(self
                    .ctx
                    .wrong_type(v, &self.path(key), "a boolean (true or false)")),
            },
        }
    }

    pub(super) fn string(&self, key: &str) -> Result<Option<(&'t str, Range<usize>)>> {
        match self.get(key) {
            None => Ok(None),
            Some(v) => match v.get_ref() {
                DeValue::String(s) => Ok(Some((s.as_ref(), v.span()))),
                _ => Err(self.ctx.wrong_type(v, &self.path(key), "a string")),
            },
        }
    }

    /// One of `options` (by name), or `default` when absent.
    pub(super) fn choice<T: Copy>(
        &self,
        key: &str,
        default: T,
        options: &[(&str, T)],
    ) -> Result<T> {
        let Some((word, span)) = self.string(key)? else {
            return Ok(default);
        };
        if let Some(&(_, t)) = options.iter().find(|(name, _)| *name == word) {
            return Ok(t);
        }
        let names: Vec<&str> = options.iter().map(|(n, _)| *n).collect();
        let hint = closest(word, names.iter().copied())
            .map_or(String::new(), |c| format!(" (did you mean `{c}`?)"));
        Err(self.ctx.err(
            ErrorKind::UnknownValue,
            span,
            &self.path(key),
            format!(
                "expected one of \"{}\", found \"{word}\"{hint}",
                names.join("\", \"")
            ),
        ))
    }

    pub(super) fn vector<const N: usize>(
        &self,
        key: &str,
        default: [f32; N],
        what: &str,
    ) -> Result<[f32; N]> {
        match self.get(key) {
            None => Ok(default),
            Some(v) => vector(self.ctx, v, &self.path(key), what, None),
        }
    }

    /// RGBA with every component satisfying `ok`.
    pub(super) fn rgba(
        &self,
        key: &str,
        default: Vec4,
        ok: fn(f32) -> bool,
        expected: &str,
    ) -> Result<Vec4> {
        match self.get(key) {
            None => Ok(default),
            Some(v) => {
                let c = vector::<4>(
                    self.ctx,
                    v,
                    &self.path(key),
                    "an RGBA colour",
                    Some((&ok, expected)),
                )?;
                Ok(Vec4::from_array(c))
            }
        }
    }

    /// A light, light-model or material colour: components >= 0 and at most
    /// [`crate::MAX_COLOR_COMPONENT`].
    pub(super) fn colour(&self, key: &str, default: Vec4) -> Result<Vec4> {
        let c = self.rgba(key, default, non_negative, "components >= 0")?;
        if let (Some(v), Some(i)) = (
            self.get(key),
            c.to_array()
                .iter()
                .position(|&x| x > crate::MAX_COLOR_COMPONENT),
        ) && let DeValue::Array(items) = v.get_ref()
        {
            return Err(self.ctx.err(
                ErrorKind::OutOfRange,
                items[i].span(),
                &format!("{}[{i}]", self.path(key)),
                format!(
                    "expected components <= 1e6 (the lit colour is clamped to 1, and a larger \
                         factor only magnifies rounding: f32 results then part from GL's by many \
                         levels), found {}",
                    self.ctx.found(&items[i])
                ),
            ));
        }
        Ok(c)
    }

    /// An array of tables (`[[key]]`), each with its path `key[i]`.
    pub(super) fn tables(&self, key: &str) -> Result<Vec<(&'t Value<'i>, String)>> {
        let Some(v) = self.get(key) else {
            return Ok(Vec::new());
        };
        let path = self.path(key);
        let DeValue::Array(items) = v.get_ref() else {
            return Err(self
                .ctx
                .wrong_type(v, &path, &format!("an array of tables ([[{key}]])")));
        };
        Ok(items
            .iter()
            .enumerate()
            .map(|(i, item)| (item, format!("{path}[{i}]")))
            .collect())
    }
}
