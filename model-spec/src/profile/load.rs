//! The public entry: a profile file and what the table does not say (name, length, density,
//! wall) in, a validated shaft and its fit report out.

use super::fit::{DEGREE, Fit, FitReport, fit};
use super::section::profile;
use super::table::read;
use crate::shaft::{ShaftProperty, ShaftPropertySet};
use crate::{Polynomial, Shaft, ShaftFile, SpecError, parse_shaft};
use std::collections::BTreeMap;
use std::path::Path;

/// What a profile's table does not say.
#[derive(Debug, Clone, PartialEq)]
pub struct ProfileOptions {
    /// The shaft's name.
    pub name: String,
    /// Length L below the hands, grip point to tip (m): stations from the tip are at
    /// x = L − s, and none may lie beyond L.
    pub length_m: f64,
    /// ρ (kg/m³), unless the table has a density column.
    pub density_kg_m3: Option<f64>,
    /// The tube's wall (m), for a profile that gives the mass per length and no section.
    pub wall_thickness_m: Option<f64>,
    /// The largest relative error of ρA, EI or GJ at a station that the fit may leave.
    pub max_rel_error: f64,
}

impl ProfileOptions {
    /// The default bound on the relative error of ρA, EI and GJ at any station, 15 %. The
    /// sharpest profile the project ships (blue: E drops 40 % within 9 cm) fits EI to 13 %
    /// at that drop, and no degree-6 polynomial does much better there. A misread station
    /// (EI doubled at one of 41) leaves far more. The bound is local: a frequency, which
    /// goes as √EI averaged along the shaft, moves far less than half of it (one flex step
    /// is ≈ 4 % of a shaft's frequency).
    pub const DEFAULT_MAX_REL_ERROR: f64 = 0.15;

    /// A shaft named `name` of length `length_m`, the rest to be set by the caller or read
    /// from the table, the bound at its default.
    pub fn new(name: impl Into<String>, length_m: f64) -> Self {
        ProfileOptions {
            name: name.into(),
            length_m,
            density_kg_m3: None,
            wall_thickness_m: None,
            max_rel_error: Self::DEFAULT_MAX_REL_ERROR,
        }
    }
}

/// A profile fitted: the validated shaft, the shaft file that writes it, and how well it fits.
#[derive(Debug, Clone)]
pub struct FittedProfile {
    /// The shaft, validated as a shaft file is.
    pub shaft: Shaft,
    /// The same shaft as a shaft file, to save as JSON.
    pub file: ShaftFile,
    /// The fit's errors at the stations.
    pub report: FitReport,
}

/// Reads a profile (CSV) and fits it; errors name the file, line and column.
pub fn load_profile(path: &Path, options: &ProfileOptions) -> Result<FittedProfile, SpecError> {
    let text = std::fs::read_to_string(path)
        .map_err(|source| SpecError::Io { file: path.to_owned(), source })?;
    parse_profile(&text, path, options)
}

/// Fits profile text; `file` names it in errors.
pub fn parse_profile(
    text: &str,
    file: &Path,
    options: &ProfileOptions,
) -> Result<FittedProfile, SpecError> {
    let invalid = |path: &str, message: String| SpecError::Invalid {
        file: file.to_owned(),
        path: path.to_owned(),
        message,
    };
    let length = options.length_m;
    if !(length > 0.0 && length.is_finite()) {
        return Err(invalid("$.length_m", format!("the length {length} m must be positive")));
    }
    if let Some(rho) = options.density_kg_m3.filter(|r| !(*r > 0.0 && r.is_finite())) {
        return Err(invalid("$.density_kg_m3", format!("the density {rho} must be positive")));
    }
    let bound = options.max_rel_error;
    if !(bound > 0.0 && bound.is_finite()) {
        return Err(invalid("max_rel_error", format!("the bound {bound} must be positive")));
    }
    let table = read(text, file)?;
    let profile = profile(&table, file, options)?;
    let fit = fit(&profile, length, bound, file)?;
    let r = &fit.report;
    let property = |p: &Polynomial, error: f64| ShaftProperty {
        coefficients_xi_ascending: p.coefficients.clone(),
        max_rel_fit_error: Some(error),
    };
    let name = file
        .file_name()
        .map_or_else(|| file.display().to_string(), |n| n.to_string_lossy().into_owned());
    let shaft_file = ShaftFile {
        name: options.name.clone(),
        note: String::new(),
        source: Some(format!(
            "Fitted by least squares (degree {DEGREE} in xi, relative error) to the measured \
             profile {name}: {} stations, x = {:.4} to {:.4} m; largest relative errors at a \
             station: rhoA {:.2e}, EI {:.2e}, GJ {:.2e}, I {:.2e}. Each polynomial's \
             max_rel_fit_error is that of the product it was fitted to: A of rhoA, E of EI, G \
             of GJ.",
            r.stations,
            r.span_m.0,
            r.span_m.1,
            r.mass_per_length.max_rel,
            r.bending_stiffness.max_rel,
            r.torsional_stiffness.max_rel,
            r.second_moment.max_rel,
        )),
        length_m: length,
        density_kg_m3: profile.density,
        polynomial_variable: "xi = x / length, x measured from the hands (grip end) toward the tip"
            .to_owned(),
        properties: ShaftPropertySet {
            area_m2: property(&fit.area, r.mass_per_length.max_rel),
            youngs_modulus_pa: property(&fit.youngs_modulus, r.bending_stiffness.max_rel),
            shear_modulus_pa: property(&fit.shear_modulus, r.torsional_stiffness.max_rel),
            second_moment_m4: property(&fit.second_moment, r.second_moment.max_rel),
        },
        derived_from_polynomials: derived_figures(&fit, profile.density, length),
        damping_s: 0.0,
    };
    let json = serde_json::to_string(&shaft_file)
        .map_err(|e| invalid("$", format!("the fitted shaft does not serialise: {e}")))?;
    // Validated as the shaft file it would be saved as, which carries the shaft's name; the
    // errors name the profile, with the fitted shaft's JSON path.
    let as_saved = file.with_file_name(format!("{}.json", options.name));
    let shaft = parse_shaft(&json, &as_saved).map_err(|e| match e {
        SpecError::Invalid { path, message, .. } | SpecError::Syntax { path, message, .. } => {
            invalid(&path, format!("the fitted shaft: {message}"))
        }
        other => other,
    })?;
    Ok(FittedProfile { shaft, file: shaft_file, report: fit.report })
}

/// The figures a shaft file states for its reader (mass; EI and GJ at the grip, middle and
/// tip), from the fitted polynomials: the validator checks them against the same.
fn derived_figures(fit: &Fit, density: f64, length: f64) -> BTreeMap<String, f64> {
    let mean_area: f64 =
        fit.area.coefficients.iter().enumerate().map(|(k, c)| c / (k + 1) as f64).sum();
    let ei = |xi: f64| fit.youngs_modulus.eval(xi) * fit.second_moment.eval(xi);
    let gj = |xi: f64| 2.0 * fit.shear_modulus.eval(xi) * fit.second_moment.eval(xi);
    [
        ("mass_kg", density * length * mean_area),
        ("EI_grip_Nm2", ei(0.0)),
        ("EI_mid_Nm2", ei(0.5)),
        ("EI_tip_Nm2", ei(1.0)),
        ("GJ_grip_Nm2", gj(0.0)),
        ("GJ_tip_Nm2", gj(1.0)),
    ]
    .into_iter()
    .map(|(k, v)| (k.to_owned(), v))
    .collect()
}
