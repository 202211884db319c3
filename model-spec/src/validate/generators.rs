//! What moves the coordinates: torque generators (one per coordinate) and prescribed drives.

use super::Validator;
use super::checks::{err, finite, name, positive, within};
use crate::SpecError;
use crate::file::*;
use crate::model::*;
use std::collections::HashSet;

impl Validator<'_> {
    /// The torque generators, and the coordinates they drive (one generator each at most).
    pub(super) fn torque_generators(
        &self,
        raw: &ModelFile,
        coordinates: &[String],
    ) -> Result<(Vec<TorqueGenerator>, HashSet<usize>), SpecError> {
        let f = self.file;
        let mut generator_names = HashSet::new();
        let mut driven = HashSet::new();
        let mut torque_generators = Vec::new();
        let eccentric_plateau = match raw.force_velocity.eccentric_plateau {
            EccentricPlateau::Factor(cap) => {
                // Eccentric muscle holds 1.5–1.8 times its isometric force (Katz 1939; Joyce,
                // Rack & Westbury 1969); below 1 the cap would bite at rest.
                let what = "an eccentric cap on the force–velocity factor";
                within(f, "$.force_velocity.eccentric_plateau", cap, (1.0, 2.0), "", what)?;
                Some(cap)
            }
            EccentricPlateau::Unbounded(_) => None,
        };
        for (i, g) in raw.torque_generators.iter().enumerate() {
            let p = format!("$.torque_generators[{i}]");
            name(f, &format!("{p}.name"), &g.name)?;
            if !generator_names.insert(g.name.as_str()) {
                return Err(err(
                    f,
                    format!("{p}.name"),
                    format!("duplicate generator `{}`", g.name),
                ));
            }
            let coordinate =
                coordinates.iter().position(|c| c == &g.coordinate).ok_or_else(|| {
                    err(
                        f,
                        format!("{p}.coordinate"),
                        format!(
                            "unknown coordinate `{}`; known: {}",
                            g.coordinate,
                            coordinates.join(", ")
                        ),
                    )
                })?;
            if !driven.insert(coordinate) {
                return Err(err(
                    f,
                    format!("{p}.coordinate"),
                    format!("coordinate `{}` already has a torque generator", g.coordinate),
                ));
            }
            // Human joints peak at a few hundred N·m and 30–50 rad/s (the paper's Table 2);
            // muscles activate in tens of milliseconds; Hill's Γ is 3–4. Each range is ten
            // times wider than any golfer's either way, or more.
            let field = |name: &str| format!("{p}.{name}");
            let checks = [
                ("max_torque_nm", g.max_torque_nm, (1e-3, 1e4), "N·m", "a joint's peak torque"),
                ("activation_time_s", g.activation_time_s, (1e-4, 1.0), "s", "a time constant"),
                ("deactivation_time_s", g.deactivation_time_s, (1e-4, 1.0), "s", "a time constant"),
                ("gamma", g.gamma, (0.1, 100.0), "", "Hill's curvature Γ"),
                ("max_velocity_radps", g.max_velocity_radps, (0.1, 1e3), "rad/s", "a joint's ωmax"),
            ];
            for (name, value, range, unit, what) in checks {
                within(f, &field(name), value, range, unit, what)?;
            }
            torque_generators.push(TorqueGenerator {
                name: g.name.clone(),
                coordinate,
                max_torque: g.max_torque_nm,
                activation_time: g.activation_time_s,
                deactivation_time: g.deactivation_time_s,
                gamma: g.gamma,
                max_velocity: g.max_velocity_radps,
                law: raw.force_velocity.law,
                eccentric_plateau,
            });
        }
        Ok((torque_generators, driven))
    }

    /// The prescribed drives, each on a coordinate that nothing else moves.
    pub(super) fn drives(
        &self,
        raw: &ModelFile,
        coordinates: &[String],
        driven: &HashSet<usize>,
    ) -> Result<Vec<Drive>, SpecError> {
        let f = self.file;
        let mut drives: Vec<Drive> = Vec::new();
        for (i, d) in raw.drives.iter().enumerate() {
            let p = format!("$.drives[{i}]");
            let coordinate =
                coordinates.iter().position(|c| c == &d.coordinate).ok_or_else(|| {
                    err(
                        f,
                        format!("{p}.coordinate"),
                        format!(
                            "unknown coordinate `{}`; known: {}",
                            d.coordinate,
                            coordinates.join(", ")
                        ),
                    )
                })?;
            if driven.contains(&coordinate) || drives.iter().any(|o| o.coordinate == coordinate) {
                return Err(err(
                    f,
                    format!("{p}.coordinate"),
                    format!(
                        "coordinate `{}` is already moved by a torque generator or another drive",
                        d.coordinate
                    ),
                ));
            }
            drives.push(Drive { coordinate, motion: self.motion(&d.motion, &p)? });
        }
        Ok(drives)
    }

    fn motion(&self, m: &MotionSpec, p: &str) -> Result<Motion, SpecError> {
        let f = self.file;
        match m {
            MotionSpec::SpinUp { final_rate_radps, duration_s } => {
                positive(f, &format!("{p}.motion.final_rate_radps"), *final_rate_radps, "rate")?;
                positive(f, &format!("{p}.motion.duration_s"), *duration_s, "duration")?;
                Ok(Motion::SpinUp { final_rate: *final_rate_radps, duration: *duration_s })
            }
            MotionSpec::Samples { times_s, angles_deg } => {
                if times_s.len() < 2 || times_s.len() != angles_deg.len() {
                    return Err(err(
                        f,
                        format!("{p}.motion"),
                        format!(
                            "need at least two samples and as many angles as times, got {} \
                             times and {} angles",
                            times_s.len(),
                            angles_deg.len()
                        ),
                    ));
                }
                finite(f, &format!("{p}.motion.times_s"), times_s)?;
                finite(f, &format!("{p}.motion.angles_deg"), angles_deg)?;
                if let Some(k) = times_s.windows(2).position(|w| w[1] <= w[0]) {
                    return Err(err(
                        f,
                        format!("{p}.motion.times_s[{}]", k + 1),
                        "sample times must be strictly increasing",
                    ));
                }
                Ok(Motion::Samples {
                    times: times_s.clone(),
                    angles: angles_deg.iter().map(|a| a.to_radians()).collect(),
                })
            }
        }
    }
}
