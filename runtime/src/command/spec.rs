//! A shaft's spec sheet as named figures, SI with the industry's units alongside (see
//! `crate::spec_sheet` for the rigs).

use serde_json::{Value, json};
use std::path::{Path, PathBuf};

use super::failure::Failure;
use crate::spec_sheet::{SpecSheet, SpecSheetError, spec_sheet};

/// The shafts shipped in `model-spec/models/shafts`.
const SHIPPED: [&str; 4] = ["green", "orange", "red", "blue"];

/// The spec sheet's figures of `shaft`, read from the file at `path` (which errors name).
pub fn spec_figures(shaft: &model_spec::Shaft, path: &Path) -> Result<Value, Failure> {
    let sheet = spec_sheet(shaft).map_err(|e| match e {
        SpecSheetError::TooShort { .. } => Failure::Model {
            message: format!("{}: $.length_m: {e}", path.display()),
            file: path.to_owned(),
            path: "$.length_m".into(),
        },
        other => Failure::Model {
            message: format!("{}: $.properties: {other}", path.display()),
            file: path.to_owned(),
            path: "$.properties".into(),
        },
    })?;
    Ok(figures(&shaft.name, &sheet))
}

/// A shipped shaft's file for its name, else the argument as a file.
pub fn shaft_path(arg: &str) -> Result<PathBuf, Failure> {
    if SHIPPED.contains(&arg) {
        let workspace = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
        // Canonical when it can be, so that the table names the file without a detour.
        let workspace = workspace.canonicalize().unwrap_or(workspace);
        return Ok(workspace.join(format!("model-spec/models/shafts/{arg}.json")));
    }
    let path = PathBuf::from(arg);
    if !path.exists() && path.extension().is_none() && path.components().count() == 1 {
        return Err(Failure::Input(format!(
            "`{arg}` is neither a shipped shaft ({}) nor a file",
            SHIPPED.join(", ")
        )));
    }
    Ok(path)
}

/// The figures as one JSON object, SI with the industry's units alongside.
fn figures(name: &str, s: &SpecSheet) -> Value {
    let [butt, mid, tip] = s.ei_nm2;
    let [butt_x, mid_x, tip_x] = s.ei_stations_m;
    let from_tip = s.length_m - s.bend_point.from_butt_m;
    json!({
        "name": name,
        "length_m": s.length_m,
        "mass_kg": s.mass_kg,
        "balance_point_from_butt_m": s.balance_point_m,
        "balance_point_from_tip_pct": 100.0 * (1.0 - s.balance_point_m / s.length_m),
        "ei_butt_nm2": butt,
        "ei_butt_station_from_butt_m": butt_x,
        "ei_mid_nm2": mid,
        "ei_mid_station_from_butt_m": mid_x,
        "ei_tip_nm2": tip,
        "ei_tip_station_from_butt_m": tip_x,
        "clamp_length_m": s.clamp_length_m,
        "tip_mass_kg": s.tip_mass_kg,
        "frequency_hz": s.frequency_hz,
        "frequency_cpm": 60.0 * s.frequency_hz,
        "torque_test_nm": s.torque_test_nm,
        "torque_span_m": s.length_m - s.clamp_length_m,
        "torque_deg": s.twist_rad.to_degrees(),
        "bend_point_from_tip_m": from_tip,
        "bend_point_from_tip_pct": 100.0 * from_tip / s.length_m,
        "buckling_load_n": s.bend_point.critical_load_n,
    })
}
