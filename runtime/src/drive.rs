//! Driven joints: coordinates whose angle, rate and acceleration are prescribed functions of
//! time (the model file's `drives`), for a spun-up hub (model reference sec. 4) or a club
//! moved by captured kinematics.
//!
//! A driven coordinate's acceleration replaces its equation of motion
//! ([`StateSpace::accelerations_driven`](crate::dynamics::StateSpace::accelerations_driven));
//! its generalized force is whatever the drive supplies. Starting the state at the drive's
//! angle and rate at t = 0 ([`Drives::initial_state`]) keeps the integrated coordinate on the
//! prescribed motion to the integrator's accuracy.

use model_spec::{Model, Motion};

/// Angle (rad), rate (rad/s) and acceleration (rad/s²) of a prescribed motion at one time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Kinematics {
    /// θ (rad).
    pub angle: f64,
    /// θ̇ (rad/s).
    pub rate: f64,
    /// θ̈ (rad/s²).
    pub acceleration: f64,
}

/// A prescribed motion, ready to evaluate.
#[derive(Debug, Clone, PartialEq)]
pub enum Prescribed {
    /// Kane, Ryan & Banerjee's spin-up to Ωs over T.
    SpinUp {
        /// Ωs (rad/s).
        final_rate: f64,
        /// T (s).
        duration: f64,
    },
    /// A natural cubic spline.
    Spline(Spline),
}

impl Prescribed {
    /// The motion of the model file's drive.
    pub fn new(motion: &Motion) -> Self {
        match motion {
            Motion::SpinUp { final_rate, duration } => {
                Prescribed::SpinUp { final_rate: *final_rate, duration: *duration }
            }
            Motion::Samples { times, angles } => Prescribed::Spline(Spline::new(times, angles)),
        }
    }

    /// The motion at time t (s).
    pub fn at(&self, t: f64) -> Kinematics {
        match self {
            Prescribed::SpinUp { final_rate, duration } => spin_up(*final_rate, *duration, t),
            Prescribed::Spline(s) => s.at(t),
        }
    }
}

/// θ̈ = (Ωs/T)(1 − cos 2πt/T), integrated from rest at θ = 0; Ωs after T.
fn spin_up(final_rate: f64, duration: f64, t: f64) -> Kinematics {
    let (w, big_t) = (final_rate, duration);
    if t >= big_t {
        return Kinematics { angle: w * big_t / 2.0 + w * (t - big_t), rate: w, acceleration: 0.0 };
    }
    let k = 2.0 * std::f64::consts::PI / big_t;
    let (s, c) = (k * t).sin_cos();
    Kinematics {
        angle: w / big_t * (t * t / 2.0 + (c - 1.0) / (k * k)),
        rate: w / big_t * (t - s / k),
        acceleration: w / big_t * (1.0 - c),
    }
}

/// The natural cubic spline through samples (zero second derivative at both ends), with the
/// end rate continued linearly outside the samples.
#[derive(Debug, Clone, PartialEq)]
pub struct Spline {
    times: Vec<f64>,
    values: Vec<f64>,
    /// Second derivatives at the samples.
    curvature: Vec<f64>,
}

impl Spline {
    /// The spline through `(times, values)`; `times` strictly increasing, at least two (as the
    /// model file's validation guarantees).
    pub fn new(times: &[f64], values: &[f64]) -> Self {
        let n = times.len();
        let mut curvature = vec![0.0; n];
        if n > 2 {
            // The tridiagonal system for the interior second derivatives, by Thomas' algorithm.
            let h: Vec<f64> = times.windows(2).map(|w| w[1] - w[0]).collect();
            let slope: Vec<f64> = (0..n - 1).map(|i| (values[i + 1] - values[i]) / h[i]).collect();
            let mut diag = vec![0.0; n];
            let mut rhs = vec![0.0; n];
            for i in 1..n - 1 {
                diag[i] = 2.0 * (h[i - 1] + h[i]);
                rhs[i] = 6.0 * (slope[i] - slope[i - 1]);
                if i > 1 {
                    let m = h[i - 1] / diag[i - 1];
                    diag[i] -= m * h[i - 1];
                    rhs[i] -= m * rhs[i - 1];
                }
            }
            for i in (1..n - 1).rev() {
                let next = if i + 1 < n - 1 { h[i] * curvature[i + 1] } else { 0.0 };
                curvature[i] = (rhs[i] - next) / diag[i];
            }
        }
        Self { times: times.to_vec(), values: values.to_vec(), curvature }
    }

    /// Value, first and second derivative at t.
    pub fn at(&self, t: f64) -> Kinematics {
        let n = self.times.len();
        let (first, last) = (self.times[0], self.times[n - 1]);
        if t < first || t > last {
            let end = if t < first { first } else { last };
            let k = self.inside(end);
            return Kinematics {
                angle: k.angle + k.rate * (t - end),
                rate: k.rate,
                acceleration: 0.0,
            };
        }
        self.inside(t)
    }

    fn inside(&self, t: f64) -> Kinematics {
        let i = self.times.partition_point(|&x| x <= t).clamp(1, self.times.len() - 1) - 1;
        let (t0, t1) = (self.times[i], self.times[i + 1]);
        let (y0, y1) = (self.values[i], self.values[i + 1]);
        let (m0, m1) = (self.curvature[i], self.curvature[i + 1]);
        let h = t1 - t0;
        let (a, b) = ((t1 - t) / h, (t - t0) / h);
        Kinematics {
            angle: a * y0 + b * y1 + ((a * a * a - a) * m0 + (b * b * b - b) * m1) * h * h / 6.0,
            rate: (y1 - y0) / h - (3.0 * a * a - 1.0) / 6.0 * h * m0
                + (3.0 * b * b - 1.0) / 6.0 * h * m1,
            acceleration: a * m0 + b * m1,
        }
    }
}

/// Every drive of a model.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Drives {
    drives: Vec<(usize, Prescribed)>,
}

impl Drives {
    /// The model file's drives.
    pub fn new(model: &Model) -> Self {
        Self {
            drives: model
                .drives
                .iter()
                .map(|d| (d.coordinate, Prescribed::new(&d.motion)))
                .collect(),
        }
    }

    /// Whether no coordinate is driven.
    pub fn is_empty(&self) -> bool {
        self.drives.is_empty()
    }

    /// Fills `out` with `(coordinate, θ̈)` at t for
    /// [`StateSpace::accelerations_driven`](crate::dynamics::StateSpace::accelerations_driven)
    /// and returns how many were written (no allocation: `out` lives on the caller's stack).
    pub fn accelerations<const N: usize>(&self, t: f64, out: &mut [(usize, f64); N]) -> usize {
        for (slot, (c, m)) in out.iter_mut().zip(&self.drives) {
            *slot = (*c, m.at(t).acceleration);
        }
        self.drives.len().min(N)
    }

    /// Sets the driven coordinates of (q, q̇) to the prescribed angle and rate at t.
    pub fn initial_state<const N: usize>(&self, t: f64, q: &mut [f64; N], u: &mut [f64; N]) {
        for (c, m) in &self.drives {
            let k = m.at(t);
            q[*c] = k.angle;
            u[*c] = k.rate;
        }
    }
}
