//! What the model needs at each station (A, I, EI, GJ and ρA), from what the rig gives.
//!
//! - EI from an EI column, or E × I; GJ from a GJ column, or 2 G I (the model's J = 2I).
//! - A and I, in this order of preference: the `area_m2` and `second_moment_m4` columns; a
//!   round tube's outer and inner diameters D, d (A = π(D² − d²)/4, I = π(D⁴ − d⁴)/64); or
//!   the mass per length with a given wall thickness t (A = ρA/ρ, and the tube of that area
//!   and wall: D = A/(πt) + t, d = D − 2t). EI, GJ and ρA do not depend on the assumed wall:
//!   E and G are fitted to them through I. The wall sets I, hence the sections' rotary
//!   inertia ρI and the axial stiffness EA = EI·A/I, both of which barely move a swing.

use super::columns::{Origin, Quantity};
use super::table::Table;
use super::{ProfileOptions, profile_error};
use crate::SpecError;
use std::f64::consts::PI;
use std::path::Path;

/// A station, in SI, with x from the grip end.
#[derive(Debug, Clone)]
pub(super) struct Station {
    /// 1-based line of its row.
    pub line: usize,
    /// x (m), from the grip end.
    pub x: f64,
    /// A (m²).
    pub area: f64,
    /// I (m⁴).
    pub second_moment: f64,
    /// EI (N·m²).
    pub bending: f64,
    /// GJ (N·m²).
    pub torsional: f64,
    /// ρA (kg/m).
    pub mass_per_length: f64,
}

/// The stations and the headers of the columns each fitted quantity comes from.
pub(super) struct Profile {
    /// 1-based line of the header.
    pub header_line: usize,
    /// Stations in file order.
    pub stations: Vec<Station>,
    /// ρ (kg/m³).
    pub density: f64,
    /// The station column.
    pub station_column: String,
    /// The column EI comes from.
    pub bending_column: String,
    /// The column GJ comes from.
    pub torsional_column: String,
    /// The column ρA comes from.
    pub mass_column: String,
}

/// Two values that stand for the same quantity must agree to this: the shipped profiles'
/// EI (four decimals) and E × I (seven digits each) agree to 3.6e-6, GJ and 2GI to 8.6e-6.
const CONSISTENT: f64 = 1e-3;

/// A station may pass an end of the shaft by rounding of the unit conversion, no more.
const END_SLACK: f64 = 1e-9;

/// The stations of `table`, checked row by row.
pub(super) fn profile(
    table: &Table,
    file: &Path,
    options: &ProfileOptions,
) -> Result<Profile, SpecError> {
    let find = |q: Quantity| table.columns.iter().position(|c| c.quantity == q);
    let header = |i: usize| table.columns[i].header.clone();
    let at_header =
        |column: &str, message: String| profile_error(file, table.header_line, column, message);
    let station = table.columns.iter().enumerate().find_map(|(i, c)| match c.quantity {
        Quantity::Station(origin) => Some((i, origin)),
        _ => None,
    });
    let Some((station, origin)) = station else {
        return Err(at_header(
            "x_m",
            "no station column: name one x_m, from_butt_m or from_tip_m (or in mm, in)".to_owned(),
        ));
    };
    let mass = find(Quantity::MassPerLength);
    let geometry = section_source(&find, options, &header, &at_header)?;
    let density = match (find(Quantity::Density), options.density_kg_m3) {
        (Some(c), Some(_)) => {
            return Err(at_header(
                &header(c),
                "density given twice: here and in the options".into(),
            ));
        }
        (Some(c), None) => {
            let first = table.rows.first().map_or(f64::NAN, |r| r.values[c]);
            for row in &table.rows {
                let rho = row.values[c];
                if rho <= 0.0 || (rho - first).abs() > END_SLACK * first {
                    return Err(profile_error(
                        file,
                        row.line,
                        &header(c),
                        format!(
                            "density {rho} kg/m³, but the model takes one density for the shaft \
                             (the first row's {first}); vary the area instead"
                        ),
                    ));
                }
            }
            first
        }
        (None, Some(rho)) => rho,
        (None, None) => {
            return Err(at_header(
                "density_kg_m3",
                "no density: give a density_kg_m3 column or ProfileOptions::density_kg_m3".into(),
            ));
        }
    };
    let stiffness =
        |total: Quantity, modulus: Quantity, what: &str| match (find(total), find(modulus)) {
            (Some(total), Some(modulus)) => Ok(Stiffness::Both { total, modulus }),
            (Some(total), None) => Ok(Stiffness::Total(total)),
            (None, Some(modulus)) => Ok(Stiffness::Modulus(modulus)),
            (None, None) => Err(at_header(
                what,
                format!("no {what}: give {what} (N·m², lbf·in² or kgf·mm²) or its modulus in Pa"),
            )),
        };
    let bending = stiffness(Quantity::BendingStiffness, Quantity::YoungsModulus, "EI")?;
    let torsional = stiffness(Quantity::TorsionalStiffness, Quantity::ShearModulus, "GJ")?;
    let length = options.length_m;
    let mut stations: Vec<Station> = Vec::with_capacity(table.rows.len());
    let mut previous: Option<(f64, usize)> = None;
    for row in &table.rows {
        let fail = |c: usize, message: String| profile_error(file, row.line, &header(c), message);
        for (c, column) in table.columns.iter().enumerate() {
            let v = row.values[c];
            let (ok, needs) = match column.quantity {
                Quantity::Station(_) | Quantity::InnerDiameter => (v >= 0.0, "at least 0"),
                _ => (v > 0.0, "positive"),
            };
            if !ok {
                return Err(fail(c, format!("{v} (in SI) must be {needs}")));
            }
        }
        let s = row.values[station];
        if let Some((before, line)) = previous {
            if s == before {
                return Err(fail(station, format!("duplicate station: line {line} has it too")));
            }
            if s < before {
                return Err(fail(
                    station,
                    format!("stations must increase down the file; line {line} is at {before} m"),
                ));
            }
        }
        previous = Some((s, row.line));
        if s > length * (1.0 + END_SLACK) {
            return Err(fail(station, format!("{s} m is beyond the shaft's length, {length} m")));
        }
        let x = match origin {
            Origin::Butt => s,
            Origin::Tip => length - s,
        }
        .clamp(0.0, length);
        let v = |c: usize| row.values[c];
        let (section_area, second_moment) = match geometry {
            Geometry::Columns { area, second } => (v(area), v(second)),
            Geometry::Diameters { outer, inner } => {
                let (d_out, d_in) = (v(outer), v(inner));
                if d_in >= d_out {
                    return Err(fail(
                        inner,
                        format!("the inner diameter {d_in} m is not below the outer {d_out} m"),
                    ));
                }
                tube(d_out, d_in)
            }
            Geometry::Wall { mass, wall } => {
                let a = v(mass) / density;
                // A ring of wall t and area A has D = A/(πt) + t, hollow while A > πt².
                if a <= PI * wall * wall {
                    return Err(fail(
                        mass,
                        format!(
                            "a tube of {} kg/m at {density} kg/m³ with a {wall} m wall would be \
                             solid: the wall thickness is too large for this mass per length",
                            v(mass)
                        ),
                    ));
                }
                let d_out = a / (PI * wall) + wall;
                (a, tube(d_out, d_out - 2.0 * wall).1)
            }
        };
        // EI = E·I, GJ = 2·G·I.
        let total = |source: Stiffness, factor: f64, name: &str| match source {
            Stiffness::Total(t) => Ok(v(t)),
            Stiffness::Modulus(m) => Ok(factor * v(m) * second_moment),
            Stiffness::Both { total, modulus } => {
                let product = factor * v(modulus) * second_moment;
                if (product - v(total)).abs() > CONSISTENT * v(total) {
                    return Err(fail(
                        modulus,
                        format!(
                            "gives {name} = {product:.6e} N·m² with the second moment, but \
                             column `{}` says {:.6e}",
                            header(total),
                            v(total)
                        ),
                    ));
                }
                Ok(v(total))
            }
        };
        stations.push(Station {
            line: row.line,
            x,
            area: section_area,
            second_moment,
            bending: total(bending, 1.0, "EI")?,
            torsional: total(torsional, 2.0, "GJ")?,
            mass_per_length: mass.map_or(density * section_area, v),
        });
    }
    let mass_column = match geometry {
        Geometry::Columns { area, .. } => mass.unwrap_or(area),
        Geometry::Diameters { outer, .. } => mass.unwrap_or(outer),
        Geometry::Wall { mass, .. } => mass,
    };
    Ok(Profile {
        header_line: table.header_line,
        stations,
        density,
        station_column: header(station),
        bending_column: header(bending.column()),
        torsional_column: header(torsional.column()),
        mass_column: header(mass_column),
    })
}

/// A and I of a round tube (a rod when `d_in` is 0).
fn tube(d_out: f64, d_in: f64) -> (f64, f64) {
    let (o2, i2) = (d_out * d_out, d_in * d_in);
    (PI / 4.0 * (o2 - i2), PI / 64.0 * (o2 * o2 - i2 * i2))
}

/// Where EI or GJ comes from: its own column, the modulus's (times I, or 2I), or both,
/// checked against each other.
#[derive(Clone, Copy)]
enum Stiffness {
    Total(usize),
    Modulus(usize),
    Both { total: usize, modulus: usize },
}

impl Stiffness {
    /// The column the value is taken from.
    fn column(self) -> usize {
        match self {
            Stiffness::Total(total) | Stiffness::Both { total, .. } => total,
            Stiffness::Modulus(modulus) => modulus,
        }
    }
}

/// Where A and I come from.
#[derive(Clone, Copy)]
enum Geometry {
    /// The `area_m2` and `second_moment_m4` columns.
    Columns { area: usize, second: usize },
    /// The outer and inner diameter columns.
    Diameters { outer: usize, inner: usize },
    /// The mass per length column and the given wall thickness (m).
    Wall { mass: usize, wall: f64 },
}

/// The one description of the section the columns and options give.
fn section_source(
    find: &dyn Fn(Quantity) -> Option<usize>,
    options: &ProfileOptions,
    header: &dyn Fn(usize) -> String,
    at_header: &dyn Fn(&str, String) -> SpecError,
) -> Result<Geometry, SpecError> {
    let [area, second, outer, inner, mass] = [
        Quantity::Area,
        Quantity::SecondMoment,
        Quantity::OuterDiameter,
        Quantity::InnerDiameter,
        Quantity::MassPerLength,
    ]
    .map(find);
    let pair = |a: Option<usize>, b: Option<usize>, what: &str| match (a, b) {
        (Some(a), Some(b)) => Ok(Some((a, b))),
        (None, None) => Ok(None),
        (Some(c), None) | (None, Some(c)) => {
            Err(at_header(&header(c), format!("needs its partner column: {what}")))
        }
    };
    let columns = pair(area, second, "area_m2 and second_moment_m4 go together")?;
    let diameters = pair(outer, inner, "the outer and inner diameters go together")?;
    let geometry = match (columns, diameters, options.wall_thickness_m) {
        (Some(_), Some((outer, _)), _) => {
            return Err(at_header(
                &header(outer),
                "the section is given twice (area and second moment, and diameters): give one"
                    .into(),
            ));
        }
        (Some(_), None, Some(_)) | (None, Some(_), Some(_)) => {
            return Err(at_header(
                "wall_thickness_m",
                "a wall thickness is for a profile that gives only the mass per length; this \
                 one gives the section"
                    .into(),
            ));
        }
        (Some((area, second)), None, None) => Geometry::Columns { area, second },
        (None, Some((outer, inner)), None) => Geometry::Diameters { outer, inner },
        (None, None, wall) => {
            let Some(mass) = mass else {
                return Err(at_header(
                    "mass_per_length_kg_m",
                    "no section: give the outer and inner diameters, area_m2 and \
                     second_moment_m4, or the mass per length with a wall thickness"
                        .into(),
                ));
            };
            let Some(wall) = wall else {
                return Err(at_header(
                    &header(mass),
                    "the mass per length gives A but not I (rotary inertia, and E = EI/I): \
                     give the diameters, or ProfileOptions::wall_thickness_m"
                        .into(),
                ));
            };
            if !(wall > 0.0 && wall.is_finite()) {
                return Err(at_header(
                    "wall_thickness_m",
                    format!("the wall thickness {wall} m must be positive"),
                ));
            }
            Geometry::Wall { mass, wall }
        }
    };
    Ok(geometry)
}
