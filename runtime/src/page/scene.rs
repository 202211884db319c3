//! What the swing page draws, from recorded swings: per shaft, the pose at each sample (joint
//! centres, the shaft's centroid line deformed and undeformed), the clubhead (CM, tip section
//! frame, face centre and normal), the readouts, and the ball's flight; checked before it is
//! written, so a malformed or empty trajectory is an error, not a blank page.

use serde_json::{Value, json};

use super::PageError;
use crate::metrics::heading;
use crate::simulator::{Outcome, Series};

/// The most samples of one swing the page embeds: at about 1.3 kB each (measured), under
/// 2 MB per shaft. A 1 ms record of a 0.4 s swing has about 400.
const MAX_SAMPLES: usize = 1500;

/// The most points of one ball flight the page embeds (a flight is drawn as a line).
const MAX_FLIGHT_POINTS: usize = 300;

/// Positions are embedded to the micrometre: far below a pixel at any zoom the page offers.
const POSITION_STEP: f64 = 1e-6;

/// Decimals of each readout, as the results table prints them (`swingsim compare`).
pub const READOUT_DIGITS: [(&str, usize); 5] =
    [("t", 3), ("speed", 2), ("tip_mm", 1), ("face", 2), ("torque", 1)];

/// A colour per shaft: the paper's colours for its shafts, others from a palette.
pub(super) fn colour(name: &str, k: usize) -> &'static str {
    const PALETTE: [&str; 6] = ["#7b3fa0", "#00838f", "#8d6e63", "#c2185b", "#558b2f", "#5c6bc0"];
    match name {
        "green" => "#2e9d47",
        "orange" => "#f08c00",
        "red" => "#d62828",
        "blue" => "#1f5fd6",
        "rigid" => "#555555",
        _ => PALETTE[k % PALETTE.len()],
    }
}

/// The torque generators whose torques the page reads out: name and driven coordinate.
#[derive(Debug, Clone, PartialEq)]
pub struct Generator {
    /// Name.
    pub name: String,
    /// Index of the coordinate it drives.
    pub coordinate: usize,
}

/// The golfer's side of the scene, shared by every shaft.
#[derive(Debug, Clone, PartialEq)]
pub struct Golfer {
    /// Joint names, in the order of the pose's joint centres.
    pub joints: Vec<String>,
    /// The torque generators.
    pub generators: Vec<Generator>,
    /// Ball radius (m).
    pub ball_radius_m: f64,
}

fn round(x: f64) -> f64 {
    (x / POSITION_STEP).round() * POSITION_STEP
}

fn flat<'a>(points: impl IntoIterator<Item = &'a [f64; 3]>) -> Vec<f64> {
    points.into_iter().flat_map(|p| p.map(round)).collect()
}

/// Every `step`-th index of `0..n`, and the last.
fn thinned(n: usize, most: usize) -> Vec<usize> {
    let step = n.div_ceil(most).max(1);
    let mut picked: Vec<usize> = (0..n).step_by(step).collect();
    if picked.last() != Some(&(n - 1)) {
        picked.push(n - 1);
    }
    picked
}

/// Checks that `series` is a trajectory that can be drawn: samples, rows of one length each,
/// finite numbers, increasing times, and poses of the golfer's joints.
fn check(series: &Series, golfer: &Golfer, shaft: &str, dof: usize) -> Result<(), PageError> {
    let malformed = |what: String| PageError::Malformed { shaft: shaft.to_owned(), what };
    let n = series.times.len();
    if n == 0 {
        return Err(PageError::EmptyTrajectory { shaft: shaft.to_owned() });
    }
    let lengths = [
        ("q", series.q.len()),
        ("u", series.u.len()),
        ("torques", series.torques.len()),
        ("clubhead", series.clubhead.len()),
        ("tip_deflection", series.tip_deflection.len()),
        ("pose", series.pose.len()),
    ];
    for (name, len) in lengths {
        if len != n {
            return Err(malformed(format!("{len} {name} rows for {n} times")));
        }
    }
    if let Some(w) = series
        .times
        .windows(2)
        .position(|w| w[1].partial_cmp(&w[0]) != Some(std::cmp::Ordering::Greater))
    {
        return Err(malformed(format!("times not increasing at sample {}", w + 1)));
    }
    for (i, pose) in series.pose.iter().enumerate() {
        if pose.joints.len() != golfer.joints.len() {
            return Err(malformed(format!(
                "{} joint centres at sample {i}, for {} joints",
                pose.joints.len(),
                golfer.joints.len()
            )));
        }
        if pose.shaft.len() < 2 || pose.shaft_undeformed.len() != pose.shaft.len() {
            return Err(malformed(format!("shaft stations at sample {i}")));
        }
    }
    if let Some(g) = golfer.generators.iter().find(|g| g.coordinate >= dof) {
        return Err(malformed(format!("generator {} drives no coordinate", g.name)));
    }
    if series.torques.iter().any(|row| row.len() != dof) {
        return Err(malformed(format!("torque rows not of {dof} coordinates")));
    }
    let numbers = series.times.iter().chain(series.tip_deflection.iter()).chain(
        series.clubhead.iter().flat_map(|h| {
            h.com.iter().chain(&h.com_velocity).chain(&h.face_centre).chain(&h.face_normal)
        }),
    );
    let points =
        series.pose.iter().flat_map(|p| p.joints.iter().chain(&p.shaft).chain(&p.shaft_undeformed));
    if numbers.copied().chain(points.flatten().copied()).any(|x| !x.is_finite())
        || series.torques.iter().flatten().any(|x| !x.is_finite())
    {
        return Err(malformed("a number that is not finite".to_owned()));
    }
    Ok(())
}

/// One shaft's part of the scene.
fn shaft_scene(o: &Outcome, golfer: &Golfer, k: usize) -> Result<Value, PageError> {
    let series =
        o.series.as_ref().ok_or_else(|| PageError::NoTrajectory { shaft: o.shaft.clone() })?;
    check(series, golfer, &o.shaft, o.coordinates.len())?;
    let picked = thinned(series.times.len(), MAX_SAMPLES);
    let pick = |f: &dyn Fn(usize) -> Value| -> Value { picked.iter().map(|&i| f(i)).collect() };
    let pose = &series.pose;
    let head = |i: usize| {
        let h = &series.clubhead[i];
        let r = h.orientation;
        let columns: Vec<[f64; 3]> = (0..3).map(|c| [r[0][c], r[1][c], r[2][c]]).collect();
        let points =
            std::iter::once(&h.com).chain(&columns).chain([&h.face_centre, &h.face_normal]);
        json!(flat(points))
    };
    let speed = |i: usize| {
        let v = series.clubhead[i].com_velocity;
        json!(v.iter().map(|x| x * x).sum::<f64>().sqrt())
    };
    let torques = |i: usize| {
        json!(golfer.generators.iter().map(|g| series.torques[i][g.coordinate]).collect::<Vec<_>>())
    };
    let face_angle = |i: usize| json!(heading(&series.clubhead[i].face_normal).to_degrees());
    let last = *series.times.last().expect("checked non-empty");
    let ball = ball_scene(o, golfer)?;
    Ok(json!({
        "name": o.shaft,
        "colour": colour(&o.shaft, k),
        "impact_time_s": last,
        "stations": pose[0].shaft.len(),
        "t": pick(&|i| json!(series.times[i])),
        "joints": pick(&|i| json!(flat(&pose[i].joints))),
        "shaft": pick(&|i| json!(flat(&pose[i].shaft))),
        "undeformed": pick(&|i| json!(flat(&pose[i].shaft_undeformed))),
        "head": pick(&head),
        "readouts": {
            "speed_mps": pick(&speed),
            "tip_deflection_m": pick(&|i| json!(series.tip_deflection[i])),
            "face_angle_deg": pick(&face_angle),
            "torques_nm": pick(&torques),
        },
        "ball": ball,
    }))
}

/// The ball: where it sits, on the face at the impact (the face centre plus a radius along
/// the face normal), and its flight from there.
fn ball_scene(o: &Outcome, golfer: &Golfer) -> Result<Value, PageError> {
    let series =
        o.series.as_ref().ok_or_else(|| PageError::NoTrajectory { shaft: o.shaft.clone() })?;
    let impact = series
        .clubhead
        .last()
        .ok_or_else(|| PageError::EmptyTrajectory { shaft: o.shaft.clone() })?;
    let start: [f64; 3] = std::array::from_fn(|i| {
        impact.face_centre[i] + golfer.ball_radius_m * impact.face_normal[i]
    });
    let trajectory = &o.ball.flight.trajectory;
    let flight: Vec<Value> = if trajectory.is_empty() {
        vec![json!([0.0, 0.0, 0.0, 0.0])]
    } else {
        thinned(trajectory.len(), MAX_FLIGHT_POINTS)
            .into_iter()
            .map(|i| {
                let (t, p) = &trajectory[i];
                json!([t, round(p.x), round(p.y), round(p.z)])
            })
            .collect()
    };
    if flight
        .iter()
        .flat_map(|p| p.as_array().into_iter().flatten())
        .any(|x| !x.as_f64().is_some_and(f64::is_finite))
    {
        return Err(PageError::Malformed {
            shaft: o.shaft.clone(),
            what: "a ball flight that is not finite".to_owned(),
        });
    }
    Ok(json!({
        "start": start.map(round),
        "flight_time_s": o.ball.flight.flight_time_s,
        "carry_m": o.ball.flight.carry_m,
        "flight": flight,
    }))
}

/// The scene of `outcomes`, each with its recorded trajectory, as the page's JSON.
pub fn scene(outcomes: &[&Outcome], golfer: &Golfer) -> Result<Value, PageError> {
    if outcomes.is_empty() {
        return Err(PageError::NoSwing);
    }
    let shafts = outcomes
        .iter()
        .enumerate()
        .map(|(k, o)| shaft_scene(o, golfer, k))
        .collect::<Result<Vec<_>, _>>()?;
    // The ground is where the first ball rests; the camera looks at the middle of all the
    // first golfer's poses.
    let first = outcomes[0].series.as_ref().expect("checked");
    let start = shafts[0]["ball"]["start"].as_array().and_then(|s| s[2].as_f64()).unwrap_or(0.0);
    let mut points = first.pose.iter().flat_map(|p| p.joints.iter().chain(&p.shaft));
    let mut low = *points.next().expect("checked: stations");
    let mut high = low;
    for p in points {
        for i in 0..3 {
            low[i] = low[i].min(p[i]);
            high[i] = high[i].max(p[i]);
        }
    }
    let digits: serde_json::Map<String, Value> =
        READOUT_DIGITS.iter().map(|(k, d)| (k.to_string(), json!(d))).collect();
    let focus: [f64; 3] = std::array::from_fn(|i| round(0.5 * (low[i] + high[i])));
    Ok(json!({
        "background": "#dfe9f3",
        "ground_z": round(start - golfer.ball_radius_m),
        "ball_radius_m": golfer.ball_radius_m,
        "joints": golfer.joints,
        "generators": golfer.generators.iter().map(|g| &g.name).collect::<Vec<_>>(),
        "readout_digits": digits,
        "focus": focus,
        "shafts": shafts,
    }))
}
