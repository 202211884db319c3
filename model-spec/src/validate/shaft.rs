//! A shaft file: length, density and damping; the property polynomials, bounded by real
//! materials and positive along the whole length; the derived figures it states.

use super::checks::{err, finite, name, within};
use crate::shaft::{Shaft, ShaftFile, ShaftProperty};
use crate::{Polynomial, SpecError};
use std::path::Path;

fn property(file: &Path, path: &str, p: &ShaftProperty) -> Result<Polynomial, SpecError> {
    if let Some(fit) = p.max_rel_fit_error {
        within(
            file,
            &format!("{path}.max_rel_fit_error"),
            fit,
            (0.0, 1.0),
            "",
            "a relative error",
        )?;
    }
    let c = &p.coefficients_xi_ascending;
    if c.is_empty() {
        return Err(err(
            file,
            format!("{path}.coefficients_xi_ascending"),
            "needs at least one coefficient",
        ));
    }
    finite(file, &format!("{path}.coefficients_xi_ascending"), c)?;
    // Beyond degree 12 a monomial fit along the shaft is numerically meaningless.
    if c.len() > MAX_COEFFICIENTS {
        return Err(err(
            file,
            format!("{path}.coefficients_xi_ascending"),
            format!("{} coefficients: at most {MAX_COEFFICIENTS} (degree 12)", c.len()),
        ));
    }
    Ok(Polynomial::new(c.clone()))
}

/// Coefficients of a shaft property polynomial, at most (degree 12).
const MAX_COEFFICIENTS: usize = 13;

/// Upper bound on a shaft's density (kg/m³): osmium's, 22,590, rounded up.
const MAX_DENSITY: f64 = 22_600.0;

/// Upper bound on a shaft's moduli (Pa): diamond's Young's modulus, the largest known.
const MAX_MODULUS: f64 = 1.2e12;

const STIFFEST: &str = "stiffer than any material (diamond: E ≈ 1.2e12 Pa)";

/// The largest value on `[0, 1]` and where it occurs.
fn maximum(p: &Polynomial) -> (f64, f64) {
    let negated = Polynomial::new(p.coefficients.iter().map(|c| -c).collect());
    let (xi, min) = negated.minimum_on_unit_interval();
    (xi, -min)
}

pub(super) fn validate_shaft(raw: &ShaftFile, file: &Path) -> Result<Shaft, SpecError> {
    name(file, "$.name", &raw.name)?;
    // Golf shafts are about a metre; the spin-up benchmark's beam is 10 m.
    within(file, "$.length_m", raw.length_m, (0.01, 100.0), "m", "a beam's length")?;
    // Foams are tens of kg/m³; osmium, the densest element, is 22,590.
    within(
        file,
        "$.density_kg_m3",
        raw.density_kg_m3,
        (1.0, MAX_DENSITY),
        "kg/m³",
        "a solid's density (osmium, the densest, has 22,590)",
    )?;
    // β = 1 s overdamps every mode above 0.32 Hz (ζ = πβf): no shaft is that lossy.
    within(file, "$.damping_s", raw.damping_s, (0.0, 1.0), "s", "stiffness-proportional damping")?;
    let pr = &raw.properties;
    let area = property(file, "$.properties.area_m2", &pr.area_m2)?;
    let e = property(file, "$.properties.youngs_modulus_pa", &pr.youngs_modulus_pa)?;
    let g = property(file, "$.properties.shear_modulus_pa", &pr.shear_modulus_pa)?;
    let i = property(file, "$.properties.second_moment_m4", &pr.second_moment_m4)?;
    // Diamond, the stiffest material, has E ≈ 1.05–1.2e12 Pa, and no shear modulus exceeds
    // it; a section of a square metre, or a solid disc's I = A²/4π ≈ 0.08 m⁴ for it, is no
    // shaft. Within these bounds no stiffness overflows, even as `design` scales it.
    for (what, path, poly, bound, reason) in [
        ("Young's modulus", "$.properties.youngs_modulus_pa", &e, MAX_MODULUS, STIFFEST),
        ("shear modulus", "$.properties.shear_modulus_pa", &g, MAX_MODULUS, STIFFEST),
        ("area", "$.properties.area_m2", &area, 1.0, "a square metre is no shaft's section"),
        (
            "second moment",
            "$.properties.second_moment_m4",
            &i,
            0.1,
            "more than 0.1 m⁴ is no shaft's",
        ),
    ] {
        let (xi, max) = maximum(poly);
        if max.is_nan() || max > bound {
            return Err(err(
                file,
                path,
                format!(
                    "{what} reaches {max:.4e} at x = {:.4} m (ξ = {xi:.4}): {reason}; are the \
                     units SI?",
                    xi * raw.length_m
                ),
            ));
        }
    }
    let rho = Polynomial::new(vec![raw.density_kg_m3]);
    let two = Polynomial::new(vec![2.0]);
    let checks = [
        ("ρA (mass per length)", "$.properties.area_m2", rho.mul(&area)),
        ("EA (axial stiffness)", "$.properties.youngs_modulus_pa", e.mul(&area)),
        ("EI (bending stiffness)", "$.properties.second_moment_m4", e.mul(&i)),
        ("GJ = 2GI (torsional stiffness)", "$.properties.shear_modulus_pa", two.mul(&g).mul(&i)),
    ];
    for (what, path, poly) in checks {
        let (xi, min) = poly.minimum_on_unit_interval();
        if min.is_nan() || min <= 0.0 {
            return Err(err(
                file,
                path,
                format!(
                    "{what} is {min:.4e} at x = {:.4} m (ξ = {xi:.4}): it must be positive over \
                     the whole length; refit the polynomial",
                    xi * raw.length_m
                ),
            ));
        }
    }
    derived_figures(raw, file, &area, &e, &g, &i)?;
    // Simulators and commands find a shaft by its name, as `<name>.json`.
    if let Some(stem) = file.file_stem().and_then(|s| s.to_str())
        && stem != raw.name
    {
        return Err(err(
            file,
            "$.name",
            format!(
                "the shaft is named `{}` and its file `{stem}`: a shaft file carries its \
                 shaft's name",
                raw.name
            ),
        ));
    }
    Ok(Shaft {
        name: raw.name.clone(),
        length: raw.length_m,
        density: raw.density_kg_m3,
        area,
        youngs_modulus: e,
        shear_modulus: g,
        second_moment: i,
        damping: raw.damping_s,
    })
}

/// The figures of `derived_from_polynomials` that this crate knows how to derive (the mass,
/// EI and GJ at the grip, the middle and the tip; a uniform shaft's EI and GJ) must be what
/// the polynomials give: a figure left over from an earlier fit would mislead its reader.
/// Other keys are notes for the reader and are not checked. To four significant digits, as a
/// reader takes them (a figure rounded to four digits is within 5e-4 of the value): the
/// shipped files' stiffnesses agree to rounding, their masses (integrated numerically) to
/// 3.4e-6.
fn derived_figures(
    raw: &ShaftFile,
    file: &Path,
    area: &Polynomial,
    e: &Polynomial,
    g: &Polynomial,
    i: &Polynomial,
) -> Result<(), SpecError> {
    let mean_area: f64 =
        area.coefficients.iter().enumerate().map(|(k, c)| c / (k + 1) as f64).sum();
    let ei = |xi: f64| e.eval(xi) * i.eval(xi);
    let gj = |xi: f64| 2.0 * g.eval(xi) * i.eval(xi);
    for (key, &stated) in &raw.derived_from_polynomials {
        let (derived, unit) = match key.as_str() {
            "mass_kg" => (raw.density_kg_m3 * raw.length_m * mean_area, "kg"),
            "EI_grip_Nm2" | "EI_Nm2" => (ei(0.0), "N·m²"),
            "EI_mid_Nm2" => (ei(0.5), "N·m²"),
            "EI_tip_Nm2" => (ei(1.0), "N·m²"),
            "GJ_grip_Nm2" | "GJ_Nm2" => (gj(0.0), "N·m²"),
            "GJ_tip_Nm2" => (gj(1.0), "N·m²"),
            _ => continue,
        };
        let path = format!("$.derived_from_polynomials.{key}");
        finite(file, &path, &[stated])?;
        if (stated - derived).abs() > 5e-4 * derived.abs() {
            return Err(err(
                file,
                path,
                format!(
                    "says {stated} {unit}, but the polynomials give {derived} {unit}: update or \
                     remove it"
                ),
            ));
        }
    }
    Ok(())
}
