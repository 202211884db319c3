//! Model variants: a model file whose `extends` names another model file (relative to its own
//! directory) is that model with the variant's other members merged in, as a JSON merge patch
//! (RFC 7396): an object merges member by member, anything else (a number, a list, a string)
//! replaces what it names, and `null` removes it. So a variant states only what it changes,
//! and the paths inside the base (its shaft file) keep their meaning. A variant says what it
//! changes and why in `source`.

use super::checks::err;
use crate::SpecError;
use serde_json::Value;
use std::path::{Path, PathBuf};

/// The member naming the base model.
pub(super) const EXTENDS: &str = "extends";

/// The member of a variant saying what it changes and why.
const SOURCE: &str = "source";

/// How deep variants may extend variants: deeper is taken for a cycle.
const MAX_DEPTH: usize = 8;

/// The variant `value` of `file` merged into its base (and the base into its own), and the
/// file at the root of the chain, which anchors the paths inside.
pub(super) fn resolve(value: Value, file: &Path) -> Result<(Value, PathBuf), SpecError> {
    let mut chain = vec![(value, file.to_owned())];
    loop {
        let (value, at) = chain.last().expect("the chain starts with the variant");
        let Some(base) = value.get(EXTENDS) else { break };
        let Some(base) = base.as_str() else {
            return Err(err(at, "$.extends", "must name a model file (a string)"));
        };
        if chain.len() > MAX_DEPTH {
            return Err(err(
                file,
                "$.extends",
                format!("more than {MAX_DEPTH} variants extend each other (a cycle?)"),
            ));
        }
        let path = at.parent().unwrap_or(Path::new(".")).join(base);
        let text = std::fs::read_to_string(&path).map_err(|e| {
            err(at, "$.extends", format!("cannot read the base model {}: {e}", path.display()))
        })?;
        let base_value: Value = super::deserialize(&text, &path)?;
        chain.push((base_value, path));
    }
    let (mut merged, anchor) = chain.pop().expect("the chain ends with a model");
    while let Some((mut patch, at)) = chain.pop() {
        let members = patch.as_object_mut().expect("a model file is an object");
        members.remove(EXTENDS);
        match members.remove(SOURCE) {
            Some(Value::String(s)) if !s.trim().is_empty() => {}
            _ => {
                return Err(err(
                    &at,
                    "$.source",
                    "a variant says in `source` what it changes and why (a string)",
                ));
            }
        }
        merge(&mut merged, patch);
    }
    Ok((merged, anchor))
}

/// RFC 7396: `patch` merged into `target`.
fn merge(target: &mut Value, patch: Value) {
    let Value::Object(patch) = patch else {
        *target = patch;
        return;
    };
    if !target.is_object() {
        *target = Value::Object(Default::default());
    }
    let members = target.as_object_mut().expect("made an object");
    for (key, value) in patch {
        if value.is_null() {
            members.remove(&key);
        } else {
            merge(members.entry(key).or_insert(Value::Null), value);
        }
    }
}

/// The merged model as `T`, a shape error naming the variant and the JSON path.
pub(super) fn from_value<T: serde::de::DeserializeOwned>(
    value: Value,
    file: &Path,
) -> Result<T, SpecError> {
    serde_path_to_error::deserialize(value).map_err(|e| {
        let path = e.path().to_string();
        let path = if path == "." { "$".to_owned() } else { format!("$.{path}") };
        err(file, path, format!("{} (after merging the variant into its base)", e.into_inner()))
    })
}
