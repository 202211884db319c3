//! Forward sensitivities of a swing: how what the impact reads, and the shaft tip's largest
//! deflection, change with each timing, so that a gradient-based optimiser sees exact slopes.
//!
//! With y = (q, q̇) and ẏ = F(t, y, p) for the timings p, the sensitivity S_k = ∂y/∂p_k obeys
//!
//! ```text
//! Ṡ_k = (S_k,q̇ ,  M⁻¹ [∂(f − M a)/∂q · S_k,q + ∂f/∂q̇ · S_k,q̇ + ∂τ/∂p_k + ∂τ/∂ω · S_k,ω])
//! ```
//!
//! at a = q̈, the bracket being the simulator's emitted tangent ([`Multibody::tangent`]) along
//! (S_k,q, S_k,q̇, dτ). τ is continuous in t at every switch (each ramp starts from zero), so S
//! does not jump there; ∂τ/∂t_on and ∂τ/∂t_off do, and every switch time ends a step.
//!
//! **The solve** carries S through the stages of the swing's own method (the derivative of the
//! step itself, "internal differentiation"): Dormand–Prince 5(4) for the rigid club, and for a
//! flexible shaft ROS34PW2 with the swing's W on every block of the augmented system, so one
//! factorization of I − γhW serves the state and all the sensitivities and the shaft's stiff
//! modes bind neither. The step size is controlled on y and S together, S weighed
//! `SENSITIVITY_LOOSENESS` times more loosely than y. A direction whose timing is still ahead
//! is exactly zero and costs nothing. The stretch condensed quasi-statically is refused: its
//! tangent is not the equations'.
//!
//! **Impact** is where g = F_x − F_address,x rises through zero: located by Brent's method on
//! the step from the last step end (the step re-taken to each trial time), then reached by a
//! step carrying S. Its time moves by dt/dp = −(g_y·S)/(g_y·ẏ), and the impact state by
//! S + ẏ dt/dp. **The largest deflection** is refined inside the steps on either side of the
//! largest step end the same way (golden section on re-taken steps), and moves by
//! ∂δ/∂q·S there (an interior maximum does not move to first order with its time).
//!
//! The gradients of the readouts (g, δ, and a caller's impact metrics) with respect to the state
//! are central differences of those algebraic functions of (q, q̇), accurate to about 1e-9
//! relative: the differential equation's part, the one finite differences of whole swings
//! cannot give, is exact to the solve's tolerance.

use generated::{Club, ClubheadState};

use super::{Method, Swing, SwingError, SwingResult, TYPICAL_MAGNITUDES, TypicalMagnitudes, split};
use crate::dynamics::MechanicalJacobian;
use crate::integrate::{IntegrateError, Options, Stats, find_root};
use crate::muscle::switch_times;

mod flow;

use flow::{Flow, Point};

/// A swing and the derivatives of its readings along each timing of the flat list
/// `[t_on, t_off]` per generator.
#[derive(Debug, Clone, PartialEq)]
pub struct Sensitivities<const N: usize> {
    /// The swing, as the sensitivity solve flew it (no trajectory).
    pub swing: SwingResult<N>,
    /// d(impact time)/d(timing) per timing (dimensionless).
    pub impact_time: Vec<f64>,
    /// d(q, q̇ at impact)/d(timing) per timing, the impact time's own move included (1/s and
    /// 1/s², or m/s and m/s² for a shaft's coordinates).
    pub impact_state: Vec<([f64; N], [f64; N])>,
    /// d(largest tip deflection)/d(timing) per timing (m/s).
    pub max_tip_deflection: Vec<f64>,
}

impl<const N: usize> Sensitivities<N> {
    /// d r_k/d(timing) per timing of K readouts r(q, q̇) of the impact state (clubhead
    /// metrics, a ball's carry…), evaluated together: their state gradients by central
    /// differences, times the impact state's sensitivities.
    pub fn readout_gradients<const K: usize>(
        &self,
        readout: impl Fn(&[f64; N], &[f64; N]) -> [f64; K],
    ) -> [Vec<f64>; K] {
        let state: Vec<f64> = self.swing.q.iter().chain(&self.swing.u).copied().collect();
        let slopes = central_differences(&state, |x| {
            readout(&std::array::from_fn(|i| x[i]), &std::array::from_fn(|i| x[N + i]))
        });
        std::array::from_fn(|k| {
            self.impact_state
                .iter()
                .map(|(dq, du)| dq.iter().chain(du).zip(&slopes).map(|(d, g)| d * g[k]).sum())
                .collect()
        })
    }
}

/// Safety factor, and the bounds on a step's change, of the step-size controller.
const SAFETY: f64 = 0.9;
const SHRINK_LIMIT: f64 = 0.2;
const GROW_LIMIT: f64 = 5.0;
/// Golden-section iterations of the deflection maximum's refinement: 0.618⁴⁰ of a step.
const GOLDEN_ITERATIONS: usize = 40;
/// Relative step of the readouts' central differences: about the cube root of the rounding
/// error, where truncation and rounding errors balance.
const READOUT_STEP: f64 = 6e-6;

impl<S: Club<N>, const N: usize, const M: usize> Swing<S, N, M> {
    /// Whether this swing can be flown with its sensitivities: the simulator carries the
    /// emitted tangent and the stretch is integrated.
    pub fn check_sensitivities(&self) -> Result<(), SwingError> {
        if !S::TANGENT {
            return Err(SwingError::NoSensitivities {
                why: "the simulator has no emitted tangent (run `cargo xtask gen`)",
            });
        }
        if self.quasi_static.is_some() {
            return Err(SwingError::NoSensitivities {
                why: "the stretch is condensed quasi-statically (`\"axial\": \"quasi_static\"`); \
                      `--optimizer sqp` needs it integrated",
            });
        }
        Ok(())
    }

    /// Flies the swing of the flat timings `[t_on, t_off]` per generator with its forward
    /// sensitivities, solved to `options` (see the module doc). The simulator must carry the
    /// emitted tangent, and the stretch must be integrated.
    pub fn simulate_with_sensitivities(
        &self,
        values: &[f64],
        options: &Options,
    ) -> Result<Sensitivities<N>, SwingError> {
        self.check_sensitivities()?;
        let timings = self.muscles.timings(values)?;
        let breaks = switch_times(&timings);
        let p = values.len();
        let TypicalMagnitudes { joint_angle, joint_rate, shaft_coordinate, shaft_rate } =
            TYPICAL_MAGNITUDES;
        let atol: [f64; M] = std::array::from_fn(|i| {
            let shaft = i % N >= self.first_shaft_coordinate;
            let typical = match (i < N, shaft) {
                (true, false) => joint_angle,
                (false, false) => joint_rate,
                (true, true) => shaft_coordinate,
                (false, true) => shaft_rate,
            };
            options.atol.max(options.rtol * typical)
        });
        let stages = std::array::from_fn(|_| vec![[0.0; M]; p]);
        let w = match self.search_method {
            Method::DormandPrince => None,
            Method::RosenbrockW | Method::AdditiveRungeKutta => {
                Some(MechanicalJacobian::new(&self.dynamics.model, &self.stiffness))
            }
        };
        let exponent = if w.is_some() { 1.0 / 3.0 } else { 0.2 };
        let mut flow = Flow {
            swing: self,
            timings,
            values,
            w,
            atol,
            rtol: options.rtol,
            stats: Stats::default(),
            stages,
        };
        let mut y0 = [0.0; M];
        y0[..N].copy_from_slice(&self.q0);
        y0[N..].copy_from_slice(&self.u0);
        let mut at = Point { t: 0.0, y: y0, s: vec![[0.0; M]; p] };
        let mut next = at.clone();
        let mut k0 = flow.derivative(0.0, &at.y, None, true)?;
        let simulator = &self.dynamics.model;
        let plane = |y: &[f64; M]| {
            let (q, u) = split::<N, M>(y);
            let mut head = ClubheadState::default();
            simulator.clubhead(&q, &u, &mut head);
            head.face_centre[0] - self.address.face_centre[0]
        };
        let deflection = |y: &[f64; M]| simulator.tip_deflection(&split::<N, M>(y).0);
        let mut h = options.initial_step.unwrap_or(1e-4).min(options.max_step);
        let mut g = plane(&at.y);
        // The largest step-end deflection, and the starts and lengths of the step before it
        // and the step after it (`None` until known), in buffers kept for the whole solve.
        let mut largest = (deflection(&at.y), None::<f64>, None::<f64>);
        let (mut before_largest, mut after) = (at.clone(), at.clone());
        let mut after_largest = false;
        let mut attempts = 0;
        let impact = loop {
            if at.t >= self.max_time {
                return Err(SwingError::NoImpact { max_time_s: self.max_time });
            }
            attempts += 1;
            if attempts > options.max_steps {
                let y = at.y.to_vec();
                let max_steps = options.max_steps;
                return Err(IntegrateError::TooManySteps { t: at.t, max_steps, y }.into());
            }
            let next_break = breaks.iter().copied().find(|&b| b > at.t).unwrap_or(self.max_time);
            let landing = at.t + h >= next_break;
            let h_try = if landing { next_break - at.t } else { h };
            if h_try <= 1e-14 * at.t.max(1e-3) {
                let y = at.y.to_vec();
                return Err(IntegrateError::StepSizeUnderflow { t: at.t, h: h_try, y }.into());
            }
            let err = match flow.step(&at, &k0, h_try, true, &mut next) {
                Ok(err) => err,
                Err(IntegrateError::NonFinite { .. }) => f64::INFINITY,
                Err(e) => return Err(e.into()),
            };
            let factor = if err.is_finite() {
                (SAFETY * err.max(1e-10).powf(-exponent)).clamp(SHRINK_LIMIT, GROW_LIMIT)
            } else {
                SHRINK_LIMIT
            };
            // NaN (a step that left the equations' domain) is rejected too.
            if err.is_nan() || err > 1.0 {
                flow.stats.rejected_steps += 1;
                h = h_try * factor;
                continue;
            }
            flow.stats.accepted_steps += 1;
            if landing {
                next.t = next_break;
            }
            let g_next = plane(&next.y);
            if g < 0.0 && g_next >= 0.0 {
                break (at, k0, h_try, g, g_next);
            }
            if after_largest {
                after.assign(&at);
                largest.2 = Some(h_try);
                after_largest = false;
            }
            let d = deflection(&next.y);
            if d > largest.0 {
                before_largest.assign(&at);
                largest = (d, Some(h_try), None);
                after_largest = true;
            }
            h = (h_try * factor).min(options.max_step);
            g = g_next;
            k0 = flow.derivative(next.t, &next.y, None, true)?;
            std::mem::swap(&mut at, &mut next);
        };
        let (from, k_from, span, g_from, g_to) = impact;
        let mut trial = from.clone();
        let mut landed = |flow: &mut Flow<'_, S, N, M>, dt: f64| match flow
            .step(&from, &k_from, dt, false, &mut trial)
        {
            Ok(_) => plane(&trial.y),
            Err(_) => f64::NAN,
        };
        let dt =
            find_root(|dt| landed(&mut flow, dt), 0.0, span, g_from, g_to, options.event_tolerance);
        let mut hit = from.clone();
        flow.step(&from, &k_from, dt, true, &mut hit)?;
        let velocity = flow.derivative(hit.t, &hit.y, None, false)?;
        let g_y = gradient(&plane, &hit.y);
        let rate: f64 = dot(&g_y, &velocity);
        let impact_time: Vec<f64> = hit.s.iter().map(|s| -dot(&g_y, s) / rate).collect();
        let impact_state: Vec<([f64; N], [f64; N])> = hit
            .s
            .iter()
            .zip(&impact_time)
            .map(|(s, dt)| {
                let total: [f64; M] = std::array::from_fn(|i| s[i] + velocity[i] * dt);
                split::<N, M>(&total)
            })
            .collect();

        // The largest deflection: at impact, or refined around the largest step end.
        let mut max_deflection = (largest.0, vec![0.0; p]);
        let d_hit = deflection(&hit.y);
        if d_hit > max_deflection.0 {
            let d_y = gradient(&deflection, &hit.y);
            let total = impact_state.iter().map(|(dq, du)| {
                let s: [f64; M] = std::array::from_fn(|i| if i < N { dq[i] } else { du[i - N] });
                dot(&d_y, &s)
            });
            max_deflection = (d_hit, total.collect());
        } else {
            let sides = [(&before_largest, largest.1), (&after, largest.2)];
            for (start, span) in sides.into_iter().filter_map(|(p, h)| h.map(|h| (p, h))) {
                let k_start = flow.derivative(start.t, &start.y, None, true)?;
                let mut peak = start.clone();
                let dt = golden_maximum(
                    |dt| match flow.step(start, &k_start, dt, false, &mut peak) {
                        Ok(_) => deflection(&peak.y),
                        Err(_) => f64::NEG_INFINITY,
                    },
                    span,
                );
                flow.step(start, &k_start, dt, true, &mut peak)?;
                let d = deflection(&peak.y);
                if d > max_deflection.0 {
                    let d_y = gradient(&deflection, &peak.y);
                    max_deflection = (d, peak.s.iter().map(|s| dot(&d_y, s)).collect());
                }
            }
        }
        let (q, u) = split::<N, M>(&hit.y);
        let mut clubhead = ClubheadState::default();
        simulator.clubhead(&q, &u, &mut clubhead);
        let swing = SwingResult {
            timings: values.to_vec(),
            impact_time: hit.t,
            q,
            u,
            clubhead,
            stats: flow.stats,
            max_tip_deflection_m: max_deflection.0,
            trajectory: None,
        };
        Ok(Sensitivities { swing, impact_time, impact_state, max_tip_deflection: max_deflection.1 })
    }
}

/// The largest of `f` on [0, span] by golden-section search (f smooth and single-peaked there).
fn golden_maximum(mut f: impl FnMut(f64) -> f64, span: f64) -> f64 {
    let ratio = (5f64.sqrt() - 1.0) / 2.0;
    let (mut a, mut b) = (0.0, span);
    let (mut c, mut d) = (b - ratio * (b - a), a + ratio * (b - a));
    let (mut fc, mut fd) = (f(c), f(d));
    for _ in 0..GOLDEN_ITERATIONS {
        if fc > fd {
            b = d;
            (d, fd) = (c, fc);
            c = b - ratio * (b - a);
            fc = f(c);
        } else {
            a = c;
            (c, fc) = (d, fd);
            d = a + ratio * (b - a);
            fd = f(d);
        }
    }
    let (e0, e1) = (f(0.0), f(span));
    [(0.0, e0), (c, fc), (d, fd), (span, e1)]
        .into_iter()
        .fold((0.0, f64::NEG_INFINITY), |best, (x, v)| if v > best.1 { (x, v) } else { best })
        .0
}

/// ∂r/∂y of a readout r of the state, by central differences.
pub(crate) fn gradient<const M: usize>(r: &impl Fn(&[f64; M]) -> f64, y: &[f64; M]) -> [f64; M] {
    let slopes = central_differences(y, |x| [r(x.try_into().expect("a whole state"))]);
    std::array::from_fn(|i| slopes[i][0])
}

/// The slopes of K readouts along each component of `x`, by central differences with a step
/// of [`READOUT_STEP`] of the component (at least of 1e-3), divided by the step as represented.
fn central_differences<const K: usize>(x: &[f64], r: impl Fn(&[f64]) -> [f64; K]) -> Vec<[f64; K]> {
    let mut bumped = x.to_vec();
    (0..x.len())
        .map(|i| {
            let h = READOUT_STEP * x[i].abs().max(1e-3);
            bumped[i] = x[i] + h;
            let (up, high) = (r(&bumped), bumped[i]);
            bumped[i] = x[i] - h;
            let (down, width) = (r(&bumped), high - bumped[i]);
            bumped[i] = x[i];
            std::array::from_fn(|k| (up[k] - down[k]) / width)
        })
        .collect()
}

fn dot<const M: usize>(a: &[f64; M], b: &[f64; M]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}
