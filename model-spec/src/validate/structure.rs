//! A model as a whole: its name, gravity, the bodies' names, and the parts in the order they
//! are checked; the initial state by coordinate name.

use super::Validator;
use super::checks::{err, finite, name, within};
use crate::SpecError;
use crate::file::*;
use crate::model::*;
use std::collections::HashSet;

impl Validator<'_> {
    pub(super) fn model(&self, raw: &ModelFile) -> Result<Model, SpecError> {
        let f = self.file;
        name(f, "$.name", &raw.name)?;
        finite(f, "$.gravity_mps2", &raw.gravity_mps2)?;
        // Zero for the test bodies; Jupiter's surface has 24.8 m/s².
        let g = raw.gravity_mps2;
        within(
            f,
            "$.gravity_mps2",
            g[0].hypot(g[1]).hypot(g[2]),
            (0.0, 100.0),
            "m/s²",
            "gravity's magnitude",
        )?;
        let bodies = self.bodies(raw)?;
        let body_index = |name: &str| raw.bodies.iter().position(|b| b.name == name);

        let (joints, coordinates) = self.joint_tree(raw, &body_index)?;

        let club = match &raw.club {
            None => None,
            Some(c) => Some(self.club(c, &body_index)?),
        };

        let (torque_generators, driven) = self.torque_generators(raw, &coordinates)?;

        let objective = raw.objective.as_ref().map(|o| self.objective(o)).transpose()?;
        let initial_state = self.initial_state(raw.initial_state.as_ref(), &coordinates)?;
        let drives = self.drives(raw, &coordinates, &driven)?;

        let ball = self.ball(&raw.ball.clone().unwrap_or_default())?;
        Ok(Model {
            name: raw.name.clone(),
            file: f.to_owned(),
            gravity: raw.gravity_mps2,
            bodies,
            joints,
            coordinates,
            club,
            torque_generators,
            objective,
            initial_state,
            drives,
            ball,
        })
    }

    /// The bodies, each named once, none of them `ground`.
    fn bodies(&self, raw: &ModelFile) -> Result<Vec<Body>, SpecError> {
        let f = self.file;
        if raw.bodies.is_empty() {
            return Err(err(f, "$.bodies", "a model needs at least one body"));
        }
        let mut names = HashSet::new();
        let mut bodies = Vec::with_capacity(raw.bodies.len());
        for (i, b) in raw.bodies.iter().enumerate() {
            let p = format!("$.bodies[{i}]");
            name(f, &format!("{p}.name"), &b.name)?;
            if b.name == "ground" {
                return Err(err(
                    f,
                    format!("{p}.name"),
                    "`ground` is reserved for the fixed frame",
                ));
            }
            if !names.insert(b.name.as_str()) {
                return Err(err(
                    f,
                    format!("{p}.name"),
                    format!("duplicate body name `{}`", b.name),
                ));
            }
            bodies.push(self.body(b, &p)?);
        }
        Ok(bodies)
    }

    pub(super) fn initial_state(
        &self,
        spec: Option<&InitialStateSpec>,
        coordinates: &[String],
    ) -> Result<InitialState, SpecError> {
        let n = coordinates.len();
        let mut state = InitialState { angles: vec![0.0; n], rates: vec![0.0; n] };
        let Some(spec) = spec else { return Ok(state) };
        for (field, map, out) in [
            ("angles_deg", &spec.angles_deg, &mut state.angles),
            ("rates_degps", &spec.rates_degps, &mut state.rates),
        ] {
            for (name, value) in map {
                let p = format!("$.initial_state.{field}.{name}");
                let i = coordinates.iter().position(|c| c == name).ok_or_else(|| {
                    err(
                        self.file,
                        &p,
                        format!("unknown coordinate `{name}`; known: {}", coordinates.join(", ")),
                    )
                })?;
                // A turn either way, and ten turns a second (a club reaches 5–6 at impact,
                // 30–40 rad/s).
                let (range, unit, what) = match field {
                    "angles_deg" => ((-360.0, 360.0), "°", "an angle within a turn"),
                    _ => ((-3600.0, 3600.0), "°/s", "a rate within ten turns a second"),
                };
                within(self.file, &p, *value, range, unit, what)?;
                out[i] = value.to_radians();
            }
        }
        Ok(state)
    }
}
