//! Reading TOML values against what the description expects, with errors that name the file,
//! line, column and key.
// `!(x > 0.0)` on purpose: it refuses NaN too.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use std::fmt;
use std::ops::Range;

use toml::de::{DeTable, DeValue};
use toml::Spanned;

use crate::meta::params::ParamSpec;

#[derive(Clone, Debug, PartialEq)]
pub struct DescriptionError {
    pub file: String,
    pub line: usize,
    pub column: usize,
    pub key: String,
    pub message: String,
}

impl fmt::Display for DescriptionError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}:{}: ", self.file, self.line, self.column)?;
        if !self.key.is_empty() {
            write!(f, "`{}`: ", self.key)?;
        }
        write!(f, "{}", self.message)
    }
}

impl std::error::Error for DescriptionError {}

pub struct Source<'a> {
    pub file: &'a str,
    pub text: &'a str,
}

impl Source<'_> {
    pub fn error(&self, span: Range<usize>, key: &str, message: impl Into<String>) -> DescriptionError {
        let before = &self.text[..span.start.min(self.text.len())];
        let line = before.matches('\n').count() + 1;
        let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
        DescriptionError { file: self.file.into(), line, column, key: key.into(), message: message.into() }
    }
}

pub type Entry<'i> = (&'i Spanned<std::borrow::Cow<'i, str>>, &'i Spanned<DeValue<'i>>);

/// A table's entries in the order they were written. `toml` is built without `preserve_order`:
/// its IndexMap seeds a std RandomState, which pulls the OS's random source (ProcessPrng of
/// bcryptprimitives.dll, absent before Windows 10 and in Wine 8) into the FMU binary. Its tables
/// are then sorted by key, and the keys' spans give back the order of the document (which
/// orders the components, hence the FMU's variables).
pub fn in_order<'i>(t: &'i DeTable<'i>) -> Vec<Entry<'i>> {
    let mut entries: Vec<Entry> = t.iter().collect();
    entries.sort_by_key(|(k, _)| k.span().start);
    entries
}

pub fn number(src: &Source, value: &Spanned<DeValue>, key: &str) -> Result<f64, DescriptionError> {
    let x = match value.get_ref() {
        DeValue::Float(f) => f.as_str().replace('_', "").parse::<f64>().ok(),
        DeValue::Integer(i) => {
            i64::from_str_radix(&i.as_str().replace('_', ""), i.radix()).ok().map(|i| i as f64)
        }
        other => {
            return Err(src.error(
                value.span(),
                key,
                format!("expected a number, found a {}", other.type_str()),
            ))
        }
    };
    match x {
        Some(x) if x.is_finite() => Ok(x),
        _ => Err(src.error(value.span(), key, "expected a finite number")),
    }
}

pub fn boolean(src: &Source, value: &Spanned<DeValue>, key: &str) -> Result<bool, DescriptionError> {
    value.get_ref().as_bool().ok_or_else(|| src.error(value.span(), key, "expected true or false"))
}

pub fn string<'i>(
    src: &Source,
    value: &'i Spanned<DeValue<'i>>,
    key: &str,
) -> Result<&'i str, DescriptionError> {
    value.get_ref().as_str().ok_or_else(|| {
        src.error(value.span(), key, format!("expected a string, found a {}", value.get_ref().type_str()))
    })
}

pub fn table<'i>(
    src: &Source,
    value: &'i Spanned<DeValue<'i>>,
    key: &str,
) -> Result<&'i DeTable<'i>, DescriptionError> {
    value.get_ref().as_table().ok_or_else(|| {
        src.error(value.span(), key, format!("expected a table, found a {}", value.get_ref().type_str()))
    })
}

pub fn is_identifier(s: &str) -> bool {
    s.chars().next().is_some_and(|c| c.is_ascii_alphabetic())
        && s.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// Reads a table of numbers against parameter specs: unknown keys and inadmissible values are
/// errors; `prefix` qualifies the keys in messages. Specs marked required must be given.
pub fn params(
    src: &Source,
    entries: &[Entry],
    specs: &[(ParamSpec, bool)],
    prefix: &str,
    whole: Range<usize>,
) -> Result<Vec<f64>, DescriptionError> {
    let mut values: Vec<Option<f64>> = specs.iter().map(|(s, req)| (!req).then_some(s.default)).collect();
    for (k, v) in entries {
        let key = format!("{prefix}{}", k.get_ref());
        let i = specs.iter().position(|(s, _)| s.name == k.get_ref().as_ref()).ok_or_else(|| {
            let known: Vec<&str> = specs.iter().map(|(s, _)| s.name).collect();
            src.error(k.span(), &key, format!("unknown parameter (known: {})", known.join(", ")))
        })?;
        let x = number(src, v, &key)?;
        specs[i].0.check(x).map_err(|m| src.error(v.span(), &key, format!("non-physical value: {m}")))?;
        values[i] = Some(x);
    }
    values
        .iter()
        .zip(specs)
        .map(|(v, (s, _))| {
            v.ok_or_else(|| {
                src.error(
                    whole.clone(),
                    &format!("{prefix}{}", s.name),
                    format!("missing parameter {} ({}, {})", s.name, s.description, s.unit),
                )
            })
        })
        .collect()
}

/// Reads `enabled` and the parameters of an effect's table. Declaring an effect switches it on
/// unless it says `enabled = false`.
pub fn effect_table(
    src: &Source,
    table: &DeTable,
    specs: &[ParamSpec],
    prefix: &str,
    whole: Range<usize>,
) -> Result<(bool, Vec<f64>), DescriptionError> {
    let mut enabled = true;
    let mut entries = Vec::new();
    for e in in_order(table) {
        if e.0.get_ref() == "enabled" {
            enabled = boolean(src, e.1, &format!("{prefix}enabled"))?;
        } else {
            entries.push(e);
        }
    }
    let specs: Vec<_> = specs.iter().map(|s| (*s, false)).collect();
    Ok((enabled, params(src, &entries, &specs, prefix, whole)?))
}
