//! Reading JSON: serde's errors as positions, `$`-rooted paths and messages in JSON's words.

use crate::SpecError;
use std::path::Path;

/// `text` without the byte-order mark an editor may save before it: JSON has no use for it.
/// Public so that every JSON file a user writes (timings too) is read alike.
pub fn without_byte_order_mark(text: &str) -> &str {
    text.strip_prefix('\u{feff}').unwrap_or(text)
}

pub(super) fn deserialize<T: serde::de::DeserializeOwned>(
    text: &str,
    file: &Path,
) -> Result<T, SpecError> {
    let text = without_byte_order_mark(text);
    // serde would read a struct from an array, field by field, and blame the first element.
    let start = text.len() - text.trim_start().len();
    if let Some(first) = text[start..].chars().next().filter(|&c| c != '{') {
        let before = &text[..start];
        let line = before.matches('\n').count() + 1;
        let column = before.len() - before.rfind('\n').map_or(0, |i| i + 1) + 1;
        return Err(SpecError::Syntax {
            file: file.to_owned(),
            path: "$".to_owned(),
            message: format!("expected a JSON object ({{ … }}), found `{first}`"),
            line,
            column,
        });
    }
    let de = &mut serde_json::Deserializer::from_str(text);
    let syntax = |path: String, inner: serde_json::Error| SpecError::Syntax {
        file: file.to_owned(),
        path,
        message: plain_message(&inner.to_string()),
        line: inner.line(),
        column: inner.column(),
    };
    let value = serde_path_to_error::deserialize(&mut *de)
        .map_err(|err| syntax(json_path(&err.path().to_string()), err.into_inner()))?;
    // Text after the document is an error too.
    de.end().map_err(|inner| syntax("$".to_owned(), inner))?;
    Ok(value)
}

/// `$`-rooted JSON path from serde_path_to_error's (`.` for the root, `?` for a segment it
/// could not name, as when the file ends inside a value).
fn json_path(inner: &str) -> String {
    let known: Vec<&str> = inner.split('.').filter(|s| !s.is_empty() && *s != "?").collect();
    let mut path = "$".to_owned();
    for segment in known {
        if !segment.starts_with('[') {
            path.push('.');
        }
        path.push_str(segment);
    }
    path
}

/// serde's message without its position (reported separately) and without the names of our
/// Rust types: `expected struct BodySpec` says `expected an object`.
fn plain_message(message: &str) -> String {
    let message = match message.rfind(" at line ") {
        Some(i) => &message[..i],
        None => message,
    };
    let message = match message.find("internally tagged enum ").or(message.find("enum ")) {
        // A kind by name (`"revolute"`) or an object naming its `type`, where serde names
        // our Rust enum.
        Some(i) if message[..i].ends_with("expected ") => {
            format!("{}one of the kinds the model reference lists", &message[..i])
        }
        _ => message.to_owned(),
    };
    let message = match message.find("expected struct ") {
        // serde read an array as the struct's fields in order and found too few.
        Some(_) if message.starts_with("invalid length") => {
            return "invalid type: array, expected an object".to_owned();
        }
        Some(i) => format!("{}expected an object", &message[..i]),
        None => message.to_owned(),
    };
    // serde's data model in JSON's words.
    [
        ("expected f64", "expected a number"),
        ("expected u32", "expected a non-negative integer"),
        ("expected usize", "expected a non-negative integer"),
        ("invalid type: sequence", "invalid type: array"),
        ("expected a sequence", "expected an array"),
        ("invalid type: map", "invalid type: object"),
        ("expected a map", "expected an object"),
    ]
    .iter()
    .fold(message, |m, (rust, json)| m.replace(rust, json))
}
