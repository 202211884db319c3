//! Parsing and validation. Every rejection names the file, the JSON path and the fix.
//!
//! One file per part of a model: its structure and names (`structure`), the bodies and the
//! joint tree (`joints`), what moves the coordinates (`generators`), the `objective`, the
//! `club` and its `shaft`, and the `ball` and the air. The field checks they share (finite,
//! positive, within a range, a name) are in `checks`; points, directions and inertias in
//! `geometry`; reading JSON in `json`.

mod ball;
mod checks;
mod club;
mod generators;
mod geometry;
mod joints;
mod json;
mod objective;
mod shaft;
mod structure;
mod variant;

use crate::SpecError;
use crate::file::{ClubFile, ModelFile};
use crate::model::{ClubChange, Model};
use crate::shaft::{Shaft, ShaftFile};
use std::path::Path;

pub use checks::within;
use json::deserialize;
pub use json::without_byte_order_mark;
use shaft::validate_shaft;

/// Reads, parses and validates a model file (and the shaft file it names).
pub fn load_model(path: &Path) -> Result<Model, SpecError> {
    let text = read(path)?;
    parse_model(&text, path)
}

/// Reads, parses and validates a shaft file.
pub fn load_shaft(path: &Path) -> Result<Shaft, SpecError> {
    let text = read(path)?;
    parse_shaft(&text, path)
}

fn read(path: &Path) -> Result<String, SpecError> {
    std::fs::read_to_string(path).map_err(|source| SpecError::Io { file: path.to_owned(), source })
}

/// Parses and validates model text; `file` names it in errors and anchors the shaft path.
/// A model that `extends` another is that model with its own members merged in
/// ([`variant`]).
pub fn parse_model(text: &str, file: &Path) -> Result<Model, SpecError> {
    let value: serde_json::Value = deserialize(text, file)?;
    if value.get(variant::EXTENDS).is_none() {
        let raw: ModelFile = deserialize(text, file)?;
        return Validator { file, anchor: file }.model(&raw);
    }
    let (merged, anchor) = variant::resolve(value, file)?;
    let raw: ModelFile = variant::from_value(merged, file)?;
    Validator { file, anchor: &anchor }.model(&raw)
}

/// Reads, parses and validates a club file: its figures as written, and the change they make.
pub fn load_club(path: &Path) -> Result<(ClubFile, ClubChange), SpecError> {
    let text = read(path)?;
    let raw: ClubFile = deserialize(&text, path)?;
    let change = club::club_change(path, &raw)?;
    Ok((raw, change))
}

/// Validates a club file's figures; `file` names them in errors.
pub fn validate_club(raw: &ClubFile, file: &Path) -> Result<ClubChange, SpecError> {
    club::club_change(file, raw)
}

/// Parses and validates shaft text; `file` names it in errors.
pub fn parse_shaft(text: &str, file: &Path) -> Result<Shaft, SpecError> {
    let raw: ShaftFile = deserialize(text, file)?;
    validate_shaft(&raw, file)
}

/// Checks a model file; `file` names it in every error, and the paths inside it are
/// relative to `anchor`'s directory (the file itself, or for a variant the model it extends).
struct Validator<'a> {
    file: &'a Path,
    anchor: &'a Path,
}
