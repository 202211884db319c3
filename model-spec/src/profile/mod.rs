//! Measured bend profiles: a table of stations from a bend rig (EI, GJ, the section's mass or
//! geometry, in SI or US units, from the butt or the tip) fitted by least squares to the
//! shaft's four property polynomials, A, E, G and I (degree 6 in ξ = x/L, x from the grip
//! end), and validated as a shaft file is. How each polynomial comes from the rig's columns
//! is in `section.rs`; the fit and the bound it must pass in `fit.rs` and `load.rs`.

mod columns;
mod fit;
mod load;
mod section;
mod table;
mod units;

pub use fit::{FitError, FitReport};
pub use load::{FittedProfile, ProfileOptions, load_profile, parse_profile};

use crate::SpecError;
use std::path::Path;

/// The columns a profile takes, for the error that names an unknown one.
const HEADER_HINT: &str = "a profile takes a station (x, from_butt or from_tip, in m, mm or \
    in), EI and GJ (Nm2, lbf_in2 or kgf_mm2), mass_per_length_kg_m, outer_diameter and \
    inner_diameter (m, mm or in), density_kg_m3, and the shaft files' area_m2, \
    youngs_modulus_pa, shear_modulus_pa and second_moment_m4";

fn profile_error(file: &Path, line: usize, column: &str, message: String) -> SpecError {
    SpecError::Profile { file: file.to_owned(), line, column: column.to_owned(), message }
}
