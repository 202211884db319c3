//! The header row: which quantity each column holds and the factor of its unit to SI.

use super::units::Dimension;
use super::{HEADER_HINT, profile_error};
use crate::SpecError;
use std::path::Path;

/// Where a station is measured from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Origin {
    /// The butt, the grip end: the shaft files' x.
    Butt,
    /// The tip: x = L − s.
    Tip,
}

/// What a column holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Quantity {
    /// Distance of the station along the shaft.
    Station(Origin),
    /// EI.
    BendingStiffness,
    /// GJ.
    TorsionalStiffness,
    /// ρA.
    MassPerLength,
    /// The tube's outer diameter.
    OuterDiameter,
    /// The tube's inner diameter (0 for a solid rod).
    InnerDiameter,
    /// ρ.
    Density,
    /// A, as the shipped profiles give it.
    Area,
    /// E.
    YoungsModulus,
    /// G.
    ShearModulus,
    /// I.
    SecondMoment,
}

/// The names a header may give, normalised (lower case, `_` between words), each followed
/// by its unit.
const NAMES: &[(&str, Quantity, Dimension)] = &[
    ("x", Quantity::Station(Origin::Butt), Dimension::Length),
    ("from_butt", Quantity::Station(Origin::Butt), Dimension::Length),
    ("station_from_butt", Quantity::Station(Origin::Butt), Dimension::Length),
    ("from_tip", Quantity::Station(Origin::Tip), Dimension::Length),
    ("station_from_tip", Quantity::Station(Origin::Tip), Dimension::Length),
    ("ei", Quantity::BendingStiffness, Dimension::Stiffness),
    ("gj", Quantity::TorsionalStiffness, Dimension::Stiffness),
    ("mass_per_length", Quantity::MassPerLength, Dimension::LinearDensity),
    ("outer_diameter", Quantity::OuterDiameter, Dimension::Length),
    ("od", Quantity::OuterDiameter, Dimension::Length),
    ("inner_diameter", Quantity::InnerDiameter, Dimension::Length),
    ("id", Quantity::InnerDiameter, Dimension::Length),
    ("density", Quantity::Density, Dimension::Density),
    ("area", Quantity::Area, Dimension::Area),
    ("youngs_modulus", Quantity::YoungsModulus, Dimension::Modulus),
    ("shear_modulus", Quantity::ShearModulus, Dimension::Modulus),
    ("second_moment", Quantity::SecondMoment, Dimension::SecondMoment),
];

/// One column of the table.
#[derive(Debug, Clone)]
pub(super) struct Column {
    /// The header cell as written, to name the column in errors.
    pub header: String,
    /// What it holds.
    pub quantity: Quantity,
    /// Its unit's factor to SI.
    pub factor: f64,
}

/// The header cell in a canonical spelling: `EI (lbf·in²)` and `EI_lbf_in2` are both
/// `ei_lbf_in2`, `Young's modulus [Pa]` is `youngs_modulus_pa`.
fn normalise(header: &str) -> String {
    let mut out = String::new();
    for c in header.chars().flat_map(char::to_lowercase) {
        let c = match c {
            '\'' | '’' => continue,
            '²' => '2',
            '³' => '3',
            '⁴' => '4',
            c if c.is_ascii_alphanumeric() => c,
            _ => '_',
        };
        if c != '_' || !out.is_empty() && !out.ends_with('_') {
            out.push(c);
        }
    }
    out.trim_end_matches('_').to_owned()
}

/// Reads the header row (at `line`) into columns; every column must be known, once.
pub(super) fn columns(cells: &[&str], file: &Path, line: usize) -> Result<Vec<Column>, SpecError> {
    let mut out: Vec<Column> = Vec::new();
    for &cell in cells {
        let header = cell.trim().trim_matches('"').trim().to_owned();
        let fail = |message: String| profile_error(file, line, &header, message);
        let name = normalise(&header);
        if name == "torque" || name.starts_with("torque_") {
            // A torque rating is the twist of the whole span under 1 ft·lbf, T ∫ dx / GJ: one
            // integral, not GJ at a station.
            return Err(fail(
                "a torque (twist) reading integrates 1/GJ over the rig's span and gives no GJ \
                 at a station; give GJ (GJ_Nm2 or GJ_lbf_in2)"
                    .to_owned(),
            ));
        }
        let known = NAMES.iter().find(|(n, ..)| {
            name == *n || name.strip_prefix(n).is_some_and(|rest| rest.starts_with('_'))
        });
        let Some(&(stem, quantity, dimension)) = known else {
            return Err(fail(format!("unknown column: {HEADER_HINT}")));
        };
        let unit = name[stem.len()..].replace('_', "");
        let Some(factor) = dimension.factor(&unit) else {
            let what = if unit.is_empty() {
                "no unit".to_owned()
            } else {
                format!("unknown unit `{unit}`")
            };
            return Err(fail(format!("{what}: give {stem} in {}", dimension.units())));
        };
        let same = |c: &Column| match (c.quantity, quantity) {
            (Quantity::Station(_), Quantity::Station(_)) => true,
            (a, b) => a == b,
        };
        if let Some(first) = out.iter().find(|c| same(c)) {
            return Err(fail(format!(
                "the same quantity as column `{}`: give it once",
                first.header
            )));
        }
        out.push(Column { header, quantity, factor });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::normalise;

    #[test]
    fn headers_are_read_in_any_spelling() {
        assert_eq!(normalise("EI (lbf·in²)"), "ei_lbf_in2");
        assert_eq!(normalise("EI_Nm2"), "ei_nm2");
        assert_eq!(normalise(" Young's modulus [Pa] "), "youngs_modulus_pa");
        assert_eq!(normalise("mass_per_length_kg_m"), "mass_per_length_kg_m");
        assert_eq!(normalise("Mass per length (kg/m)"), "mass_per_length_kg_m");
    }
}
