//! Parsing and validation. Every rejection names the file, the JSON path and the fix.

use crate::file::*;
use crate::model::*;
use crate::shaft::{Shaft, ShaftFile, ShaftProperty};
use crate::{Polynomial, SpecError};
use std::collections::HashSet;
use std::path::Path;

/// Largest shape-function exponent accepted: beyond it the monomial basis is numerically
/// useless (its Gram matrix is hopelessly ill-conditioned in double precision).
const MAX_EXPONENT: u32 = 12;

/// Shape functions of a shaft in all fields together. The symbolic derivation grows steeply
/// with them: measured for the golfer (with its other targets), 6 take 2 s, 18 take 18 s and
/// 0.33 GB, 24 take 53 s and 0.72 GB, and 46 exhausted 8 GB.
const MAX_SHAPE_FUNCTIONS: usize = 24;

/// Reads, parses and validates a model file (and the shaft file it names).
pub fn load_model(path: &Path) -> Result<Model, SpecError> {
    let text = read(path)?;
    parse_model(&text, path)
}

/// Reads, parses and validates a shaft file.
pub fn load_shaft(path: &Path) -> Result<Shaft, SpecError> {
    let text = read(path)?;
    parse_shaft(&text, path)
}

fn read(path: &Path) -> Result<String, SpecError> {
    std::fs::read_to_string(path).map_err(|source| SpecError::Io { file: path.to_owned(), source })
}

/// `text` without the byte-order mark an editor may save before it: JSON has no use for it.
/// Public so that every JSON file a user writes (timings too) is read alike.
pub fn without_byte_order_mark(text: &str) -> &str {
    text.strip_prefix('\u{feff}').unwrap_or(text)
}

fn deserialize<T: serde::de::DeserializeOwned>(text: &str, file: &Path) -> Result<T, SpecError> {
    let text = without_byte_order_mark(text);
    // serde would read a struct from an array, field by field, and blame the first element.
    let start = text.len() - text.trim_start().len();
    if let Some(first) = text[start..].chars().next().filter(|&c| c != '{') {
        let before = &text[..start];
        let line = before.matches('\n').count() + 1;
        let column = before.len() - before.rfind('\n').map_or(0, |i| i + 1) + 1;
        return Err(SpecError::Syntax {
            file: file.to_owned(),
            path: "$".to_owned(),
            message: format!("expected a JSON object ({{ … }}), found `{first}`"),
            line,
            column,
        });
    }
    let de = &mut serde_json::Deserializer::from_str(text);
    let syntax = |path: String, inner: serde_json::Error| SpecError::Syntax {
        file: file.to_owned(),
        path,
        message: plain_message(&inner.to_string()),
        line: inner.line(),
        column: inner.column(),
    };
    let value = serde_path_to_error::deserialize(&mut *de)
        .map_err(|err| syntax(json_path(&err.path().to_string()), err.into_inner()))?;
    // Text after the document is an error too.
    de.end().map_err(|inner| syntax("$".to_owned(), inner))?;
    Ok(value)
}

/// `$`-rooted JSON path from serde_path_to_error's (`.` for the root, `?` for a segment it
/// could not name, as when the file ends inside a value).
fn json_path(inner: &str) -> String {
    let known: Vec<&str> = inner.split('.').filter(|s| !s.is_empty() && *s != "?").collect();
    let mut path = "$".to_owned();
    for segment in known {
        if !segment.starts_with('[') {
            path.push('.');
        }
        path.push_str(segment);
    }
    path
}

/// serde's message without its position (reported separately) and without the names of our
/// Rust types: `expected struct BodySpec` says `expected an object`.
fn plain_message(message: &str) -> String {
    let message = match message.rfind(" at line ") {
        Some(i) => &message[..i],
        None => message,
    };
    let message = match message.find("internally tagged enum ").or(message.find("enum ")) {
        // A kind by name (`"revolute"`) or an object naming its `type`, where serde names
        // our Rust enum.
        Some(i) if message[..i].ends_with("expected ") => {
            format!("{}one of the kinds the model reference lists", &message[..i])
        }
        _ => message.to_owned(),
    };
    let message = match message.find("expected struct ") {
        // serde read an array as the struct's fields in order and found too few.
        Some(_) if message.starts_with("invalid length") => {
            return "invalid type: array, expected an object".to_owned();
        }
        Some(i) => format!("{}expected an object", &message[..i]),
        None => message.to_owned(),
    };
    // serde's data model in JSON's words.
    [
        ("expected f64", "expected a number"),
        ("expected u32", "expected a non-negative integer"),
        ("expected usize", "expected a non-negative integer"),
        ("invalid type: sequence", "invalid type: array"),
        ("expected a sequence", "expected an array"),
        ("invalid type: map", "invalid type: object"),
        ("expected a map", "expected an object"),
    ]
    .iter()
    .fold(message, |m, (rust, json)| m.replace(rust, json))
}

/// Parses and validates model text; `file` names it in errors and anchors the shaft path.
pub fn parse_model(text: &str, file: &Path) -> Result<Model, SpecError> {
    let raw: ModelFile = deserialize(text, file)?;
    Validator { file }.model(&raw)
}

/// Parses and validates shaft text; `file` names it in errors.
pub fn parse_shaft(text: &str, file: &Path) -> Result<Shaft, SpecError> {
    let raw: ShaftFile = deserialize(text, file)?;
    validate_shaft(&raw, file)
}

struct Validator<'a> {
    file: &'a Path,
}

fn err(file: &Path, path: impl Into<String>, message: impl Into<String>) -> SpecError {
    SpecError::Invalid { file: file.to_owned(), path: path.into(), message: message.into() }
}

fn finite(file: &Path, path: &str, values: &[f64]) -> Result<(), SpecError> {
    match values.iter().position(|v| !v.is_finite()) {
        Some(i) if values.len() > 1 => {
            Err(err(file, format!("{path}[{i}]"), "must be a finite number"))
        }
        Some(_) => Err(err(file, path, "must be a finite number")),
        None => Ok(()),
    }
}

fn positive(file: &Path, path: &str, value: f64, what: &str) -> Result<(), SpecError> {
    finite(file, path, &[value])?;
    if value > 0.0 {
        Ok(())
    } else {
        Err(err(file, path, format!("{what} must be positive, got {value}")))
    }
}

/// A name as messages and files show it: 1 to 100 characters, none of them a control
/// character (a newline would split a one-line error).
fn name(file: &Path, path: &str, name: &str) -> Result<(), SpecError> {
    if name.trim().is_empty() {
        return Err(err(file, path, "must not be empty"));
    }
    if name.chars().count() > 100 || name.chars().any(char::is_control) {
        return Err(err(
            file,
            path,
            "must be at most 100 characters, none of them a control character",
        ));
    }
    Ok(())
}

/// A finite value in `[lo, hi]`, or an error at `path` of `file` saying what the range is
/// (`what`) in `unit`. Public for checks a use of a model adds to its validation (a strike
/// needs a heavier head than the test bodies have).
pub fn within(
    file: &Path,
    path: &str,
    value: f64,
    (lo, hi): (f64, f64),
    unit: &str,
    what: &str,
) -> Result<(), SpecError> {
    finite(file, path, &[value])?;
    if (lo..=hi).contains(&value) {
        return Ok(());
    }
    let unit = if unit.is_empty() { String::new() } else { format!(" {unit}") };
    let (value, lo, hi) = (number(value), number(lo), number(hi));
    Err(err(file, path, format!("{value}{unit} is outside [{lo}, {hi}]{unit}, {what}")))
}

/// A number as written by hand: plain between 1e-3 and 1e5, in scientific notation beyond.
fn number(x: f64) -> String {
    if x == 0.0 || (1e-3..1e5).contains(&x.abs()) { format!("{x}") } else { format!("{x:e}") }
}

/// A direction, normalised. One whose squared length overflows (components of 1e155 and
/// more) is scaled by its largest component first instead of turning into a zero vector;
/// others are divided by their length directly, which keeps the shipped models' axes, and
/// the emitted code, bit for bit.
fn unit(file: &Path, path: &str, v: [f64; 3]) -> Result<[f64; 3], SpecError> {
    finite(file, path, &v)?;
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    if n.is_finite() {
        if n < 1e-9 {
            return Err(err(file, path, "axis has zero length: give a nonzero direction"));
        }
        return Ok(v.map(|x| x / n));
    }
    let largest = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let s = v.map(|x| x / largest);
    let n = (s[0] * s[0] + s[1] * s[1] + s[2] * s[2]).sqrt();
    Ok(s.map(|x| x / n))
}

/// Positions (m) lie within this distance of the origin on every axis: a golfer spans two
/// metres and the largest test mechanism a ten-metre beam. Far larger coordinates only lose
/// the digits of the small ones, and at 1e200 the equations overflow.
const MAX_POSITION_M: f64 = 100.0;

/// A point or offset (m) with every component within ±[`MAX_POSITION_M`].
fn position(file: &Path, path: &str, v: [f64; 3]) -> Result<(), SpecError> {
    let range = (-MAX_POSITION_M, MAX_POSITION_M);
    for (k, &x) in v.iter().enumerate() {
        within(file, &format!("{path}[{k}]"), x, range, "m", "a position in a mechanism")?;
    }
    Ok(())
}

/// A rigid body's mass (kg): from the spin-up benchmark's 1 mg stand-in for a tip body to
/// ten tonnes.
const BODY_MASS_KG: (f64, f64) = (1e-6, 1e4);

/// A principal moment of inertia (kg·m²), at most that of ten tonnes at a metre.
const MAX_PRINCIPAL_INERTIA_KGM2: f64 = 1e4;

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

fn perpendicular(file: &Path, path: &str, a: [f64; 3], b: [f64; 3]) -> Result<(), SpecError> {
    let c = dot(a, b);
    if c.abs() > 1e-6 {
        return Err(err(
            file,
            path,
            format!("must be perpendicular to the other axis (cosine between them is {c:.3e})"),
        ));
    }
    Ok(())
}

/// Principal moments of a rigid body must be non-negative and obey the triangle inequality
/// (I_a + I_b ≥ I_c): no mass distribution violates it.
fn principal_inertia(file: &Path, path: &str, i: [f64; 3]) -> Result<(), SpecError> {
    finite(file, path, &i)?;
    if let Some(k) = i.iter().position(|&v| v < 0.0) {
        return Err(err(file, format!("{path}[{k}]"), "principal inertia must not be negative"));
    }
    for (k, &moment) in i.iter().enumerate() {
        let range = (0.0, MAX_PRINCIPAL_INERTIA_KGM2);
        within(file, &format!("{path}[{k}]"), moment, range, "kg·m²", "a body's moment")?;
    }
    for k in 0..3 {
        let (a, b) = (i[(k + 1) % 3], i[(k + 2) % 3]);
        // Relative slack for values typed with few digits (a thin rod has I_a + I_b = I_c exactly).
        if a + b < i[k] * (1.0 - 1e-9) {
            return Err(err(
                file,
                format!("{path}[{k}]"),
                format!(
                    "principal inertia {} exceeds the sum of the other two ({a} + {b}): \
                     no mass distribution has these moments (triangle inequality)",
                    i[k]
                ),
            ));
        }
    }
    Ok(())
}

impl Validator<'_> {
    fn model(&self, raw: &ModelFile) -> Result<Model, SpecError> {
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
        let body_index = |name: &str| raw.bodies.iter().position(|b| b.name == name);

        let (joints, coordinates) = self.joint_tree(raw, &body_index)?;

        let club = match &raw.club {
            None => None,
            Some(c) => Some(self.club(c, &body_index)?),
        };

        let mut generator_names = HashSet::new();
        let mut driven = HashSet::new();
        let mut torque_generators = Vec::new();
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
            });
        }

        let objective = raw.objective.as_ref().map(|o| self.objective(o)).transpose()?;
        let initial_state = self.initial_state(raw.initial_state.as_ref(), &coordinates)?;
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

    fn ball(&self, b: &BallSpec) -> Result<Ball, SpecError> {
        let f = self.file;
        within(f, "$.ball.mass_kg", b.mass_kg, BALL_MASS_KG, "kg", "a golf ball's mass")?;
        within(f, "$.ball.radius_m", b.radius_m, BALL_RADIUS_M, "m", "a golf ball's radius")?;
        // A sphere's I / (m r²) runs from 0 (all mass at the centre) to 2/3 (a thin shell).
        positive(f, "$.ball.inertia_factor", b.inertia_factor, "inertia factor")?;
        if b.inertia_factor > 2.0 / 3.0 {
            return Err(err(
                f,
                "$.ball.inertia_factor",
                format!(
                    "{} exceeds 2/3, a thin spherical shell's I / (m r²), which no ball can",
                    b.inertia_factor
                ),
            ));
        }
        finite(f, "$.ball.restitution", &[b.restitution])?;
        if !(0.0..=1.0).contains(&b.restitution) {
            return Err(err(f, "$.ball.restitution", "restitution must lie in [0, 1]"));
        }
        finite(f, "$.ball.friction", &[b.friction])?;
        if b.friction < 0.0 {
            return Err(err(f, "$.ball.friction", "must not be negative"));
        }
        within(
            f,
            "$.ball.air_density_kg_m3",
            b.air_density_kg_m3,
            AIR_DENSITY_KG_M3,
            "kg/m³",
            "air's density (0 for a vacuum)",
        )?;
        within(
            f,
            "$.ball.air_viscosity_pa_s",
            b.air_viscosity_pa_s,
            AIR_VISCOSITY_PA_S,
            "Pa·s",
            "air's viscosity",
        )?;
        within(
            f,
            "$.ball.spin_decay",
            b.spin_decay,
            SPIN_DECAY,
            "",
            "a spin decay (the reference's is 2e-5)",
        )?;
        Ok(Ball {
            mass: b.mass_kg,
            radius: b.radius_m,
            inertia: b.inertia_factor * b.mass_kg * b.radius_m * b.radius_m,
            restitution: b.restitution,
            friction: b.friction,
            air_density: b.air_density_kg_m3,
            air_viscosity: b.air_viscosity_pa_s,
            spin_decay: b.spin_decay,
            aerodynamics: b.aerodynamics,
        })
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

    fn body(&self, b: &BodySpec, p: &str) -> Result<Body, SpecError> {
        let f = self.file;
        within(f, &format!("{p}.mass_kg"), b.mass_kg, BODY_MASS_KG, "kg", "a body's mass")?;
        position(f, &format!("{p}.frame.origin_m"), b.frame.origin_m)?;
        let z = unit(f, &format!("{p}.frame.z_axis"), b.frame.z_axis)?;
        let x = unit(f, &format!("{p}.frame.x_axis"), b.frame.x_axis)?;
        perpendicular(f, &format!("{p}.frame.x_axis"), x, z)?;
        let y = cross(z, x);
        position(f, &format!("{p}.com_m"), b.com_m)?;
        principal_inertia(f, &format!("{p}.principal_inertia_kgm2"), b.principal_inertia_kgm2)?;
        let axes = [x, y, z];
        let mut com = b.frame.origin_m;
        for (k, axis) in axes.iter().enumerate() {
            for d in 0..3 {
                com[d] += b.com_m[k] * axis[d];
            }
        }
        Ok(Body {
            name: b.name.clone(),
            mass: b.mass_kg,
            com,
            inertia: rotate_principal(&axes, b.principal_inertia_kgm2),
        })
    }

    fn joint_tree(
        &self,
        raw: &ModelFile,
        body_index: &dyn Fn(&str) -> Option<usize>,
    ) -> Result<(Vec<Joint>, Vec<String>), SpecError> {
        let f = self.file;
        let n = raw.bodies.len();
        let mut joint_names = HashSet::new();
        let mut parent_joint: Vec<Option<usize>> = vec![None; n];
        let mut resolved = Vec::with_capacity(raw.joints.len());
        let mut root: Option<usize> = None;
        for (i, j) in raw.joints.iter().enumerate() {
            let p = format!("$.joints[{i}]");
            name(f, &format!("{p}.name"), &j.name)?;
            if !joint_names.insert(j.name.as_str()) {
                return Err(err(
                    f,
                    format!("{p}.name"),
                    format!("duplicate joint name `{}`", j.name),
                ));
            }
            let child = body_index(&j.child).ok_or_else(|| {
                err(f, format!("{p}.child"), format!("unknown body `{}`", j.child))
            })?;
            let parent = if j.parent == "ground" {
                if let Some(r) = root {
                    return Err(err(
                        f,
                        format!("{p}.parent"),
                        format!(
                            "second root: joint `{}` is already attached to ground; \
                             the joint tree must have exactly one root",
                            raw.joints[r].name
                        ),
                    ));
                }
                root = Some(i);
                None
            } else if j.parent.is_empty() {
                return Err(err(
                    f,
                    format!("{p}.parent"),
                    "missing parent: name a body or `ground`",
                ));
            } else {
                Some(body_index(&j.parent).ok_or_else(|| {
                    err(
                        f,
                        format!("{p}.parent"),
                        format!("unknown parent `{}`: name a body or `ground`", j.parent),
                    )
                })?)
            };
            if parent == Some(child) {
                return Err(err(
                    f,
                    format!("{p}.parent"),
                    "a joint cannot connect a body to itself",
                ));
            }
            if let Some(other) = parent_joint[child] {
                return Err(err(
                    f,
                    format!("{p}.child"),
                    format!(
                        "body `{}` already hangs from joint `{}`: each body has one parent joint",
                        j.child, raw.joints[other].name
                    ),
                ));
            }
            parent_joint[child] = Some(i);
            position(f, &format!("{p}.origin_m"), j.origin_m)?;
            let axes = match j.kind {
                JointKind::Revolute => {
                    if j.axes.is_some() {
                        return Err(err(
                            f,
                            format!("{p}.axes"),
                            "a revolute joint takes `axis`, not `axes`",
                        ));
                    }
                    let a = j.axis.ok_or_else(|| {
                        err(f, format!("{p}.axis"), "missing `axis` of the revolute joint")
                    })?;
                    vec![unit(f, &format!("{p}.axis"), a)?]
                }
                JointKind::Universal => {
                    if j.axis.is_some() {
                        return Err(err(
                            f,
                            format!("{p}.axis"),
                            "a universal joint takes `axes`, not `axis`",
                        ));
                    }
                    let [a, b] = j.axes.ok_or_else(|| {
                        err(
                            f,
                            format!("{p}.axes"),
                            "missing `axes` (two directions) of the universal joint",
                        )
                    })?;
                    let a = unit(f, &format!("{p}.axes[0]"), a)?;
                    let b = unit(f, &format!("{p}.axes[1]"), b)?;
                    if dot(a, b).abs() > 1.0 - 1e-6 {
                        return Err(err(
                            f,
                            format!("{p}.axes[1]"),
                            "the two axes of a universal joint must not be parallel",
                        ));
                    }
                    vec![a, b]
                }
                JointKind::Fixed => {
                    if j.axis.is_some() || j.axes.is_some() {
                        return Err(err(f, format!("{p}.axis"), "a fixed joint has no axis"));
                    }
                    vec![]
                }
            };
            if j.coordinates.len() != axes.len() {
                return Err(err(
                    f,
                    format!("{p}.coordinates"),
                    format!(
                        "a {:?} joint needs {} coordinate name(s), got {}",
                        j.kind,
                        axes.len(),
                        j.coordinates.len()
                    )
                    .to_lowercase(),
                ));
            }
            resolved.push((parent, child, axes));
        }
        let Some(root) = root else {
            return Err(err(
                f,
                "$.joints",
                "no joint is attached to `ground`: the tree needs one root",
            ));
        };
        for (b, pj) in parent_joint.iter().enumerate() {
            if pj.is_none() {
                return Err(err(
                    f,
                    format!("$.bodies[{b}]"),
                    format!("body `{}` is not the child of any joint", raw.bodies[b].name),
                ));
            }
        }
        // Order joints from the root outward; a body never reached lies on a cycle.
        let mut order = vec![root];
        let mut reached = vec![false; n];
        reached[resolved[root].1] = true;
        let mut k = 0;
        while k < order.len() {
            let body = resolved[order[k]].1;
            for (i, (parent, _, _)) in resolved.iter().enumerate() {
                if *parent == Some(body) {
                    reached[resolved[i].1] = true;
                    order.push(i);
                }
            }
            k += 1;
        }
        if let Some(b) = reached.iter().position(|r| !r) {
            let j = parent_joint[b].unwrap_or(root);
            return Err(err(
                f,
                format!("$.joints[{j}].parent"),
                format!(
                    "joint `{}` closes a cycle: body `{}` cannot be reached from ground",
                    raw.joints[j].name, raw.bodies[b].name
                ),
            ));
        }
        let mut coordinates: Vec<String> = Vec::new();
        let mut joints = Vec::with_capacity(order.len());
        for &i in &order {
            let (parent, child, axes) = resolved[i].clone();
            let mut indices = Vec::new();
            for (c, name) in raw.joints[i].coordinates.iter().enumerate() {
                self::name(f, &format!("$.joints[{i}].coordinates[{c}]"), name)?;
                if coordinates.contains(name) {
                    return Err(err(
                        f,
                        format!("$.joints[{i}].coordinates[{c}]"),
                        format!("duplicate coordinate name `{name}`"),
                    ));
                }
                indices.push(coordinates.len());
                coordinates.push(name.clone());
            }
            joints.push(Joint {
                name: raw.joints[i].name.clone(),
                parent,
                child,
                origin: raw.joints[i].origin_m,
                axes,
                coordinates: indices,
            });
        }
        Ok((joints, coordinates))
    }

    fn club(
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
        let shaft_path = self.file.parent().unwrap_or(Path::new(".")).join(&c.shaft.file);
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
        let h = &c.clubhead;
        within(f, "$.club.clubhead.mass_kg", h.mass_kg, BODY_MASS_KG, "kg", "a body's mass")?;
        position(f, "$.club.clubhead.com_m", h.com_m)?;
        let inertia_path = "$.club.clubhead.principal_inertia_kgm2";
        principal_inertia(f, inertia_path, h.principal_inertia_kgm2)?;
        // A clubhead is a solid: the ball's impact turns it about every axis.
        for (k, &moment) in h.principal_inertia_kgm2.iter().enumerate() {
            positive(f, &format!("{inertia_path}[{k}]"), moment, "clubhead principal inertia")?;
        }
        // The CG sits behind the face (or on it, for a test body whose face is not used).
        let depth_path = "$.club.clubhead.face_centre_depth_m";
        finite(f, depth_path, &[h.face_centre_depth_m])?;
        if h.face_centre_depth_m < 0.0 {
            return Err(err(f, depth_path, "the CG cannot lie in front of the face"));
        }
        within(f, depth_path, h.face_centre_depth_m, (0.0, MAX_POSITION_M), "m", "an offset")?;
        finite(f, "$.club.clubhead.static_loft_deg", &[h.static_loft_deg])?;
        if !(0.0..90.0).contains(&h.static_loft_deg) {
            return Err(err(
                f,
                "$.club.clubhead.static_loft_deg",
                "static loft must lie in [0°, 90°)",
            ));
        }
        Ok(Club {
            held_by,
            grip: c.grip_m,
            shaft_axis,
            toe_axis,
            shaft,
            basis: c.shaft.basis.clone(),
            foreshortening: c.shaft.foreshortening,
            clubhead: Clubhead {
                mass: h.mass_kg,
                com: h.com_m,
                principal_inertia: h.principal_inertia_kgm2,
                face_centre_depth: h.face_centre_depth_m,
                static_loft: h.static_loft_deg.to_radians(),
            },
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

    fn objective(&self, o: &ObjectiveSpec) -> Result<Objective, SpecError> {
        let f = self.file;
        let w = &o.weights;
        let weights = [w.attack, w.path, w.face, w.loft];
        for (name, v) in ["attack", "path", "face", "loft"].iter().zip(weights) {
            let p = format!("$.objective.weights.{name}");
            // Eq. 3's weights are 1 m/s per degree; at 1000 a thousandth of a degree costs
            // 1 m/s already.
            within(f, &p, v, (0.0, 1e3), "", "a weight (m/s per degree; the paper's is 1)")?;
        }
        // The paper has no face-offset term (0); at 1e4 m/s per metre a tenth of a millimetre
        // costs 1 m/s.
        let p = "$.objective.weights.face_offset";
        within(f, p, w.face_offset, (0.0, 1e4), "", "a weight (m/s per metre; the paper's is 0)")?;
        for (name, band) in
            [("attack_band_deg", o.attack_band_deg), ("loft_band_deg", o.loft_band_deg)]
        {
            let p = format!("$.objective.{name}");
            finite(f, &p, &band)?;
            for (k, edge) in band.iter().enumerate() {
                within(f, &format!("{p}[{k}]"), *edge, (-90.0, 90.0), "°", "an angle")?;
            }
            if band[0] > band[1] {
                return Err(err(f, p, "band must be [low, high] with low ≤ high"));
            }
        }
        // A downswing takes a quarter of a second.
        within(f, "$.objective.max_time_s", o.max_time_s, (1e-3, 10.0), "s", "a time limit")?;
        positive(
            f,
            "$.objective.max_tip_deflection_m",
            o.max_tip_deflection_m,
            "deflection limit",
        )?;
        Ok(Objective {
            weights,
            face_offset_weight: w.face_offset,
            attack_band_deg: o.attack_band_deg,
            loft_band_deg: o.loft_band_deg,
            max_time: o.max_time_s,
            max_tip_deflection: o.max_tip_deflection_m,
        })
    }

    fn initial_state(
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

/// Inertia tensor in N from principal moments along the given orthonormal axes: Σ I_k a_k a_kᵀ.
fn rotate_principal(axes: &[[f64; 3]; 3], principal: [f64; 3]) -> [[f64; 3]; 3] {
    let mut out = [[0.0; 3]; 3];
    for (k, a) in axes.iter().enumerate() {
        for r in 0..3 {
            for c in 0..3 {
                out[r][c] += principal[k] * a[r] * a[c];
            }
        }
    }
    out
}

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

fn validate_shaft(raw: &ShaftFile, file: &Path) -> Result<Shaft, SpecError> {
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
