//! Shaft design: the bend profile that gives one golfer the longest drive.
//!
//! The design variables are the change of the shaft's Young's modulus at the butt (ξ = 0),
//! the middle (ξ = ½) and the tip (ξ = 1), each a fraction of the shaft's mean modulus Ē and
//! bounded by ±[`MAX_CHANGE`]. The change is the quadratic through those three points, added
//! to E(ξ):
//!
//! ```text
//! E'(ξ) = E(ξ) + Ē (c₀ + c₁ξ + c₂ξ²),  c₀ = b,  c₁ = −3b + 4m − t,  c₂ = 2b − 4m + 2t,
//! ```
//!
//! so E' stays a polynomial of the shaft file's degree (6), the mass distribution (ρ, A) and
//! the torsional stiffness (G) stay as they are, and the bending stiffness EI moves zone by
//! zone. Every candidate is validated as a shaft file (E' positive along the whole shaft) and
//! flown with the parametric simulator, which takes the shaft data at run time.
//!
//! The golfer's timings are held fixed while the shaft changes (those optimised for the base
//! shaft): re-optimising the timings for every candidate would multiply the cost by thousands
//! of swings. The design is therefore the best shaft *for that swing*; the golfer may gain a
//! little more by re-optimising on the designed shaft.

use generated::models::golfer_parametric;
use model_spec::{Model, Shaft, ShaftFile, ShaftProperty, ShaftPropertySet};
use thiserror::Error;

use crate::objective::Goal;
use crate::optimize::{Minimum, NelderMeadOptions, Parallel, minimize};
use crate::simulator::parametric_with;
use crate::study::{Evaluation, Study, StudyError};
use crate::swing::{SwingError, swing_sections};

/// The study every candidate shaft is flown in: the golfer with the parametric simulator.
pub type ParametricStudy =
    Study<golfer_parametric::Simulator, { golfer_parametric::DOF }, { 2 * golfer_parametric::DOF }>;

/// One swing on a candidate shaft.
pub type ParametricEvaluation = Evaluation<{ golfer_parametric::DOF }>;

/// The largest change of the modulus at each control point, as a fraction of the mean.
pub const MAX_CHANGE: f64 = 0.5;

/// Why a design could not be made.
#[derive(Debug, Error)]
pub enum DesignError {
    /// A changed modulus is not a valid shaft (E' not positive somewhere along it).
    #[error("designed shaft is invalid: {0}")]
    InvalidShaft(#[from] model_spec::SpecError),
    /// Setting up or flying the swing failed.
    #[error(transparent)]
    Study(#[from] StudyError),
    /// No candidate, the base shaft included, gave a feasible swing.
    #[error("no feasible swing on any candidate shaft after {evaluations} evaluations")]
    NoFeasibleDesign {
        /// Candidates flown.
        evaluations: usize,
    },
}

/// The modulus changes at the butt, middle and tip, as fractions of the mean modulus.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StiffnessProfile {
    /// At ξ = 0 (the hands).
    pub butt: f64,
    /// At ξ = ½.
    pub mid: f64,
    /// At ξ = 1 (the tip).
    pub tip: f64,
}

impl StiffnessProfile {
    /// c₀, c₁, c₂ of the quadratic through the three changes.
    pub fn quadratic(&self) -> [f64; 3] {
        let (b, m, t) = (self.butt, self.mid, self.tip);
        [b, -3.0 * b + 4.0 * m - t, 2.0 * b - 4.0 * m + 2.0 * t]
    }

    /// Whether every change is within ±[`MAX_CHANGE`].
    pub fn in_bounds(&self) -> bool {
        [self.butt, self.mid, self.tip].iter().all(|c| c.abs() <= MAX_CHANGE)
    }
}

/// The shaft file of `shaft` with its modulus changed by `profile`, named `name`. G, A, I, ρ,
/// the length and the damping are copied.
pub fn redesigned_file(shaft: &Shaft, profile: &StiffnessProfile, name: &str) -> ShaftFile {
    let e = &shaft.youngs_modulus.coefficients;
    // Ē = ∫₀¹ E dξ.
    let mean: f64 = e.iter().enumerate().map(|(k, c)| c / (k + 1) as f64).sum();
    let mut youngs = e.clone();
    for (k, c) in profile.quadratic().iter().enumerate() {
        if youngs.len() <= k {
            youngs.push(0.0);
        }
        youngs[k] += mean * c;
    }
    let property = |c: &[f64]| ShaftProperty {
        coefficients_xi_ascending: c.to_vec(),
        max_rel_fit_error: None,
    };
    ShaftFile {
        name: name.to_owned(),
        note: format!(
            "{} with Young's modulus changed by {:+.1} % (butt), {:+.1} % (middle), {:+.1} % \
             (tip) of its mean",
            shaft.name,
            100.0 * profile.butt,
            100.0 * profile.mid,
            100.0 * profile.tip
        ),
        source: Some(format!(
            "swingsim design from shaft {}: E'(xi) = E(xi) + mean(E) (c0 + c1 xi + c2 xi^2); \
             A, G, I, density and length unchanged",
            shaft.name
        )),
        length_m: shaft.length,
        density_kg_m3: shaft.density,
        polynomial_variable: "xi = x / length, x measured from the hands (grip end) toward the tip"
            .to_owned(),
        properties: ShaftPropertySet {
            area_m2: property(&shaft.area.coefficients),
            youngs_modulus_pa: property(&youngs),
            shear_modulus_pa: property(&shaft.shear_modulus.coefficients),
            second_moment_m4: property(&shaft.second_moment.coefficients),
        },
        derived_from_polynomials: Default::default(),
        damping_s: shaft.damping,
    }
}

/// The validated shaft of a shaft file, through the same checks as a file on disk.
pub fn validated(file: &ShaftFile) -> Result<Shaft, model_spec::SpecError> {
    let text = serde_json::to_string(file).expect("a shaft file serialises");
    model_spec::parse_shaft(&text, std::path::Path::new(&format!("{}.json", file.name)))
}

/// The model's shaft, the base of a design.
pub fn base_shaft(model: &Model) -> Result<&Shaft, DesignError> {
    let (club, _) = swing_sections(model).map_err(|e| StudyError::from(SwingError::from(e)))?;
    Ok(&club.shaft)
}

/// The study of `model`'s golfer swinging `shaft` (with the model's clubhead) through the
/// parametric simulator.
pub fn parametric_study(model: &Model, shaft: &Shaft) -> Result<ParametricStudy, DesignError> {
    let (club, _) = swing_sections(model).map_err(|e| StudyError::from(SwingError::from(e)))?;
    Ok(Study::new(parametric_with(club, shaft), model)?)
}

/// A finished design.
#[derive(Debug)]
pub struct Design {
    /// The best profile found.
    pub profile: StiffnessProfile,
    /// The designed shaft, as a file.
    pub file: ShaftFile,
    /// The base shaft's swing with the given timings.
    pub base: ParametricEvaluation,
    /// The designed shaft's swing with the same timings.
    pub designed: ParametricEvaluation,
    /// The optimiser's report (in the scaled variables, see [`design`]).
    pub minimum: Minimum,
}

/// Finds the profile that maximises `goal` for the golfer of `model` flying `timings`, from
/// the model's own shaft. Nelder–Mead works on xᵢ = 1 + changeᵢ/[`MAX_CHANGE`], so that
/// fminsearch's initial simplex (5 % of each value) tries a 2.5 % change of the mean modulus;
/// a candidate out of bounds, invalid as a shaft or infeasible as a swing costs +∞.
pub fn design(
    model: &Model,
    timings: &[f64],
    goal: Goal,
    options: &NelderMeadOptions,
    name: &str,
) -> Result<Design, DesignError> {
    let shaft = base_shaft(model)?;
    let evaluate = |profile: &StiffnessProfile| -> Result<ParametricEvaluation, DesignError> {
        let s = validated(&redesigned_file(shaft, profile, name))?;
        let study = parametric_study(model, &s)?.with_goal(goal);
        Ok(study.evaluate(timings).map_err(StudyError::from)?)
    };
    let profile_of = |x: &[f64]| StiffnessProfile {
        butt: MAX_CHANGE * (x[0] - 1.0),
        mid: MAX_CHANGE * (x[1] - 1.0),
        tip: MAX_CHANGE * (x[2] - 1.0),
    };
    let base = evaluate(&StiffnessProfile::default())?;
    // Each candidate's swing is independent of the others': they are flown in parallel where
    // the search allows it, without changing its path.
    let cost = |x: &[f64]| {
        let profile = profile_of(x);
        if !profile.in_bounds() {
            return f64::INFINITY;
        }
        evaluate(&profile).map_or(f64::INFINITY, |e| e.cost)
    };
    let minimum = minimize(Parallel::new(cost, |c| c), &[1.0; 3], options);
    if !minimum.fval.is_finite() {
        return Err(DesignError::NoFeasibleDesign { evaluations: minimum.evaluations });
    }
    let profile = profile_of(&minimum.x);
    let designed = evaluate(&profile)?;
    let file = redesigned_file(shaft, &profile, name);
    Ok(Design { profile, file, base, designed, minimum })
}
