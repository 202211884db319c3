//! The club: where it is held, its axes, the shaft's basis and file, the clubhead.

use super::checks::{err, finite, positive, within};
use super::geometry::{MAX_POSITION_M, perpendicular, position, principal_inertia, unit};
use super::joints::BODY_MASS_KG;
use super::{Validator, parse_shaft};
use crate::SpecError;
use crate::file::*;
use crate::model::*;
use std::collections::HashSet;
use std::path::Path;

/// A club's length: the rules limit a club to 48 in (1.219 m, Rules of Golf, Equipment Rules
/// part 2, 1b), putters aside; the range leaves room for long-drive and junior clubs.
const CLUB_LENGTH_M: (f64, f64) = (0.3, 1.6);

/// Largest shape-function exponent accepted: beyond it the monomial basis is numerically
/// useless (its Gram matrix is hopelessly ill-conditioned in double precision).
const MAX_EXPONENT: u32 = 12;

/// Shape functions of a shaft in all fields together. The symbolic derivation grows steeply
/// with them: measured for the golfer (with its other targets), 6 take 2 s, 18 take 18 s and
/// 0.33 GB, 24 take 53 s and 0.72 GB, and 46 exhausted 8 GB.
const MAX_SHAPE_FUNCTIONS: usize = 24;

impl Validator<'_> {
    pub(super) fn club(
        &self,
        c: &ClubSpec,
        body_index: &dyn Fn(&str) -> Option<usize>,
    ) -> Result<Club, SpecError> {
        let f = self.file;
        let held_by = body_index(&c.held_by)
            .ok_or_else(|| err(f, "$.club.held_by", format!("unknown body `{}`", c.held_by)))?;
        position(f, "$.club.grip_m", c.grip_m)?;
        let shaft_axis = unit(f, "$.club.shaft_axis", c.shaft_axis)?;
        let toe_axis = unit(f, "$.club.toe_axis", c.toe_axis)?;
        perpendicular(f, "$.club.toe_axis", toe_axis, shaft_axis)?;
        self.basis(&c.shaft.basis)?;
        if c.shaft.axial == Axial::QuasiStatic && c.shaft.basis.stretch.len() != 1 {
            return Err(err(
                f,
                "$.club.shaft.axial",
                format!(
                    "a quasi-static stretch needs a stretch basis of one term, this one has {}",
                    c.shaft.basis.stretch.len()
                ),
            ));
        }
        let shaft_path = self.anchor.parent().unwrap_or(Path::new(".")).join(&c.shaft.file);
        let shaft = match std::fs::read_to_string(&shaft_path) {
            Ok(text) => parse_shaft(&text, &shaft_path)?,
            Err(e) => {
                return Err(err(
                    f,
                    "$.club.shaft.file",
                    format!("cannot read shaft file {}: {e}", shaft_path.display()),
                ));
            }
        };
        let clubhead = clubhead(f, "$.club.clubhead", &c.clubhead)?;
        Ok(Club {
            held_by,
            grip: c.grip_m,
            shaft_axis,
            toe_axis,
            shaft,
            basis: c.shaft.basis.clone(),
            foreshortening: c.shaft.foreshortening,
            section_inertia: c.shaft.section_inertia,
            axial: c.shaft.axial,
            shaft_file: shaft_path,
            clubhead,
        })
    }

    /// Clamped at the grip: stretch and twist need ξ^k with k ≥ 1 (zero at x = 0), bending
    /// k ≥ 2 (zero deflection and zero slope at x = 0).
    fn basis(&self, b: &BasisSpec) -> Result<(), SpecError> {
        // The smallest exponent of each field, in the order of `BasisSpec::fields`.
        const MINIMUM: [u32; 4] = [1, 1, 2, 2];
        for ((name, exps), min) in b.fields().into_iter().zip(MINIMUM) {
            let mut seen = HashSet::new();
            for (i, &k) in exps.iter().enumerate() {
                let p = format!("$.club.shaft.basis.{name}[{i}]");
                if k < min {
                    return Err(err(
                        self.file,
                        p,
                        format!(
                            "exponent {k} breaks the clamped grip: {name} shape functions need exponents ≥ {min}"
                        ),
                    ));
                }
                if k > MAX_EXPONENT {
                    return Err(err(
                        self.file,
                        p,
                        format!("exponent {k} is out of range (at most {MAX_EXPONENT})"),
                    ));
                }
                if !seen.insert(k) {
                    return Err(err(self.file, p, format!("exponent {k} is repeated")));
                }
            }
        }
        let count = b.coordinate_names().len();
        if count > MAX_SHAPE_FUNCTIONS {
            return Err(err(
                self.file,
                "$.club.shaft.basis",
                format!(
                    "{count} shape functions are more than the {MAX_SHAPE_FUNCTIONS} the \
                     equations can be derived for in reasonable time and memory"
                ),
            ));
        }
        Ok(())
    }
}

/// The clubhead at `path` in `file`.
fn clubhead(f: &Path, path: &str, h: &ClubheadSpec) -> Result<Clubhead, SpecError> {
    within(f, &format!("{path}.mass_kg"), h.mass_kg, BODY_MASS_KG, "kg", "a body's mass")?;
    position(f, &format!("{path}.com_m"), h.com_m)?;
    let inertia_path = format!("{path}.principal_inertia_kgm2");
    principal_inertia(f, &inertia_path, h.principal_inertia_kgm2)?;
    // A clubhead is a solid: the ball's impact turns it about every axis.
    for (k, &moment) in h.principal_inertia_kgm2.iter().enumerate() {
        positive(f, &format!("{inertia_path}[{k}]"), moment, "clubhead principal inertia")?;
    }
    // The CG sits behind the face (or on it, for a test body whose face is not used).
    let depth_path = format!("{path}.face_centre_depth_m");
    finite(f, &depth_path, &[h.face_centre_depth_m])?;
    if h.face_centre_depth_m < 0.0 {
        return Err(err(f, depth_path, "the CG cannot lie in front of the face"));
    }
    within(f, &depth_path, h.face_centre_depth_m, (0.0, MAX_POSITION_M), "m", "an offset")?;
    let loft_path = format!("{path}.static_loft_deg");
    finite(f, &loft_path, &[h.static_loft_deg])?;
    if !(0.0..90.0).contains(&h.static_loft_deg) {
        return Err(err(f, loft_path, "static loft must lie in [0°, 90°)"));
    }
    Ok(Clubhead {
        mass: h.mass_kg,
        com: h.com_m,
        principal_inertia: h.principal_inertia_kgm2,
        face_centre_depth: h.face_centre_depth_m,
        static_loft: h.static_loft_deg.to_radians(),
    })
}

/// A club file's change, validated as a model's club is; `f` names it in errors.
pub(super) fn club_change(f: &Path, raw: &ClubFile) -> Result<ClubChange, SpecError> {
    if let Some(length) = raw.length_m {
        within(f, "$.length_m", length, CLUB_LENGTH_M, "m", "a club's length")?;
    }
    let clubhead = raw.clubhead.as_ref().map(|h| clubhead(f, "$.clubhead", h)).transpose()?;
    Ok(ClubChange { length: raw.length_m, clubhead })
}
