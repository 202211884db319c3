//! Least-squares fits of the four property polynomials, and how far they miss the stations.
//!
//! Each polynomial has degree 6 in ξ = x/L ∈ [0, 1], as the shipped shaft files. The fits
//! minimise the relative error, Σ (p(ξₖ)·sₖ/yₖ − 1)², so the soft tip weighs as much as the
//! stiff butt: A against the stations' A, I against their I, then E against EI through the
//! fitted I (sₖ = I(ξₖ)) and G against GJ through it (sₖ = 2I(ξₖ)). What enters the equations
//! is a product (ρA, EI, GJ = 2GI, EA, ρI), and fitting E and G through the fitted I lets the
//! products, not the factors, follow the data. Solved by SVD, not the normal equations, whose
//! condition number is the square of the Vandermonde matrix's.

use super::profile_error;
use super::section::{Profile, Station};
use crate::{Polynomial, SpecError};
use nalgebra::{DMatrix, DVector};
use std::path::Path;

/// Degree of each property polynomial, as the shipped shaft files.
pub(super) const DEGREE: usize = 6;

/// Below this ratio of the smallest to the largest singular value the stations do not
/// determine a degree-6 polynomial: the coefficients would lose ten of sixteen digits.
const RANK_TOLERANCE: f64 = 1e-10;

/// How far a fitted quantity misses the stations at worst.
#[derive(Debug, Clone, PartialEq)]
pub struct FitError {
    /// The largest |fit − station| / station.
    pub max_rel: f64,
    /// Where (m, from the grip end).
    pub x_m: f64,
    /// The line of that station's row.
    pub line: usize,
}

/// How well the polynomials follow a measured profile, station by station.
#[derive(Debug, Clone, PartialEq)]
pub struct FitReport {
    /// Number of stations fitted.
    pub stations: usize,
    /// The first and last station (m, from the grip end): beyond them the polynomials
    /// extrapolate.
    pub span_m: (f64, f64),
    /// ρA against the mass per length.
    pub mass_per_length: FitError,
    /// EI.
    pub bending_stiffness: FitError,
    /// GJ.
    pub torsional_stiffness: FitError,
    /// I (rotary inertia and EA only: EI and GJ are fitted through it).
    pub second_moment: FitError,
    /// The bound on the relative error of ρA, EI and GJ that the fit passed.
    pub bound: f64,
}

/// The four polynomials and their report.
pub(super) struct Fit {
    pub area: Polynomial,
    pub youngs_modulus: Polynomial,
    pub shear_modulus: Polynomial,
    pub second_moment: Polynomial,
    pub report: FitReport,
}

/// The polynomial p of degree [`DEGREE`] minimising Σ (p(ξₖ) sₖ / yₖ − 1)², or `None` when
/// the stations do not determine it.
fn least_squares(xi: &[f64], scale: &[f64], target: &[f64]) -> Option<Polynomial> {
    let n = DEGREE + 1;
    let a = DMatrix::from_fn(xi.len(), n, |k, j| xi[k].powi(j as i32) * scale[k] / target[k]);
    let svd = a.svd(true, true);
    let (max, min) = (svd.singular_values.max(), svd.singular_values.min());
    if min.is_nan() || min <= RANK_TOLERANCE * max {
        return None;
    }
    let c = svd.solve(&DVector::from_element(xi.len(), 1.0), 0.0).ok()?;
    Some(Polynomial::new(c.iter().copied().collect()))
}

/// The worst relative miss of `fitted` against `measured` over the stations.
fn worst(
    stations: &[Station],
    fitted: impl Fn(&Station) -> f64,
    measured: impl Fn(&Station) -> f64,
) -> FitError {
    stations.iter().fold(FitError { max_rel: 0.0, x_m: 0.0, line: 0 }, |w, s| {
        let e = (fitted(s) / measured(s) - 1.0).abs();
        if e > w.max_rel || w.line == 0 {
            FitError { max_rel: e, x_m: s.x, line: s.line }
        } else {
            w
        }
    })
}

/// Fits the polynomials to `profile`; refuses when ρA, EI or GJ misses a station by more
/// than `bound` (relative), naming the station.
pub(super) fn fit(
    profile: &Profile,
    length: f64,
    bound: f64,
    file: &Path,
) -> Result<Fit, SpecError> {
    let stations = &profile.stations;
    if stations.len() < DEGREE + 2 {
        return Err(profile_error(
            file,
            profile.header_line,
            &profile.station_column,
            format!(
                "{} stations: a degree-{DEGREE} fit needs at least {} (with {} it interpolates, \
                 leaving no error to judge it by)",
                stations.len(),
                DEGREE + 2,
                DEGREE + 1
            ),
        ));
    }
    let xi: Vec<f64> = stations.iter().map(|s| s.x / length).collect();
    let ones = vec![1.0; stations.len()];
    let column = |f: fn(&Station) -> f64| stations.iter().map(f).collect::<Vec<f64>>();
    let fitted = (|| {
        let area = least_squares(&xi, &ones, &column(|s| s.area))?;
        let second_moment = least_squares(&xi, &ones, &column(|s| s.second_moment))?;
        let i_fit: Vec<f64> = xi.iter().map(|&x| second_moment.eval(x)).collect();
        let two_i: Vec<f64> = i_fit.iter().map(|i| 2.0 * i).collect();
        let youngs_modulus = least_squares(&xi, &i_fit, &column(|s| s.bending))?;
        let shear_modulus = least_squares(&xi, &two_i, &column(|s| s.torsional))?;
        Some((area, second_moment, youngs_modulus, shear_modulus))
    })();
    let Some((area, second_moment, youngs_modulus, shear_modulus)) = fitted else {
        return Err(profile_error(
            file,
            profile.header_line,
            &profile.station_column,
            format!(
                "the stations lie too close together to determine a degree-{DEGREE} polynomial"
            ),
        ));
    };
    let at = |s: &Station| s.x / length;
    let rho = profile.density;
    let report = FitReport {
        stations: stations.len(),
        span_m: (
            stations.iter().map(|s| s.x).fold(f64::INFINITY, f64::min),
            stations.iter().map(|s| s.x).fold(f64::NEG_INFINITY, f64::max),
        ),
        mass_per_length: worst(stations, |s| rho * area.eval(at(s)), |s| s.mass_per_length),
        bending_stiffness: worst(
            stations,
            |s| youngs_modulus.eval(at(s)) * second_moment.eval(at(s)),
            |s| s.bending,
        ),
        torsional_stiffness: worst(
            stations,
            |s| 2.0 * shear_modulus.eval(at(s)) * second_moment.eval(at(s)),
            |s| s.torsional,
        ),
        second_moment: worst(stations, |s| second_moment.eval(at(s)), |s| s.second_moment),
        bound,
    };
    for (what, error, column) in [
        ("the mass per length", &report.mass_per_length, &profile.mass_column),
        ("EI", &report.bending_stiffness, &profile.bending_column),
        ("GJ", &report.torsional_stiffness, &profile.torsional_column),
    ] {
        if error.max_rel.is_nan() || error.max_rel > bound {
            return Err(profile_error(
                file,
                error.line,
                column,
                format!(
                    "the degree-{DEGREE} fit misses {what} by {:.1} % at x = {:.4} m, more than \
                     the {:.1} % allowed: the profile changes faster than a polynomial of this \
                     degree follows, or this station is a misreading",
                    100.0 * error.max_rel,
                    error.x_m,
                    100.0 * bound
                ),
            ));
        }
    }
    Ok(Fit { area, youngs_modulus, shear_modulus, second_moment, report })
}
