//! One predictive swing: from the top of the backswing, at rest, the golfer's joints are driven
//! by the four torque generators (paper eq. 1–2, [`crate::muscle`]) and the equations of motion
//! are integrated forward until the clubhead reaches the ball (model reference section 5).
//!
//! **Impact** is the first instant at which the face centre F crosses the vertical plane
//! through its address position F_address, normal to X, *while moving toward +X*. The event
//! function is `g = F_x(q) − F_address,x` with [`Direction::Rising`]: from the top of the
//! backswing the face centre first passes that plane moving toward −X, behind the golfer, early
//! in the downswing, and a falling crossing is ignored by construction. The crossing is located
//! by Brent's method on the integrator's dense output ([`crate::integrate`]), so the impact time
//! does not depend on where the steps fell.
//!
//! The torques' time derivatives jump at every switch time t_on, t_off; those are breakpoints of
//! the solve (a step ends exactly there and the step-size controller restarts).
//!
//! A swing is **infeasible** when the timings violate `0 ≤ t_on ≤ t_off`, when no impact happens
//! before the model's time limit (0.5 s), or when the integration fails (a singular pose or a
//! diverging state). Each is a [`SwingError`] variant; the objective maps them to +∞. A swing
//! whose shaft tip deflects too far is flown to impact all the same: an observer tracks the
//! largest [`Club::tip_deflection`] over the swing, from t = 0 to impact, on each step's dense
//! output (the step's samples, refined to the interpolant's maximum where one lies inside the
//! step: between step ends a 33–68 Hz bending mode peaks up to a few tenths of a millimetre
//! higher), and [`SwingResult::max_tip_deflection_m`]
//! reports it; the objective decides feasibility ([`crate::objective`]).
//!
//! **The stretch.** By default the shaft's stretch is integrated like every coordinate. With the
//! model's `"axial": "quasi_static"` it is solved at every evaluation from the axial balance
//! instead ([`QuasiStaticStretch`]); the state then carries zeros in its place, and every
//! state a caller sees (the impact, the trajectory, the impact plane's crossing) has the
//! stretch and its rate filled in.
//!
//! **Initial state.** The top of the backswing at rest, from the model file's joint angles. A
//! flexible shaft starts in static equilibrium under gravity with the joints held
//! ([`crate::equilibrium`]), solved once when the swing is built, so the downswing does not
//! start with an artificial vibration.
//!
//! The code is generic over any simulator implementing [`Club<N>`]: the state of the solve is
//! y = (q, q̇) of length `M = 2N` (a second const parameter because stable Rust cannot write
//! `2 * N` in a type; [`Swing::new`] checks `M == 2N` at compile time). The rigid-club golfer
//! is [`RigidSwing`].

use std::ops::ControlFlow;

use generated::models::golfer_rigid;
use generated::{Club, ClubheadState};
use model_spec::{Club as ClubSpec, Model, Objective, SpecError};

use crate::dynamics::{
    DynamicsError, MechanicalJacobian, QuasiStaticStretch, StateSpace, Stiffness,
};
use crate::equilibrium::{Equilibrium, EquilibriumOptions, static_equilibrium};
use crate::integrate::{Direction, Options, Recorder, Solver, Stats, Stop};
use crate::muscle::{MuscleSet, Timing, switch_times};

mod accuracy;
mod deflection;
mod error;
mod sensitivity;
mod stretch;

pub use accuracy::{
    TYPICAL_MAGNITUDES, TypicalMagnitudes, condensed_options, flexible_options,
    flexible_search_options, rigid_options,
};
use deflection::step_max_deflection;
pub use error::SwingError;
pub use sensitivity::Sensitivities;

/// The golfer with the rigid club: 4 coordinates, state of 8.
pub type RigidSwing =
    Swing<golfer_rigid::Simulator, { golfer_rigid::DOF }, { 2 * golfer_rigid::DOF }>;

/// A recorded swing trajectory, for plots and CSV output: samples at a fixed interval (from the
/// dense output, so independent of the steps) plus the impact instant as the last sample.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Trajectory<const N: usize> {
    /// Sample times (s).
    pub times: Vec<f64>,
    /// Coordinates at each time (rad, and m for flexible coordinates).
    pub q: Vec<[f64; N]>,
    /// Rates at each time.
    pub u: Vec<[f64; N]>,
    /// Generalized torques from the generators at each time (N·m).
    pub torques: Vec<[f64; N]>,
}

/// The outcome of a feasible swing.
#[derive(Debug, Clone, PartialEq)]
pub struct SwingResult<const N: usize> {
    /// The timings flown, `[t_on, t_off]` per generator in model order (s).
    pub timings: Vec<f64>,
    /// Impact time (s), located on the dense output to [`Options::event_tolerance`].
    pub impact_time: f64,
    /// Coordinates at impact.
    pub q: [f64; N],
    /// Rates at impact.
    pub u: [f64; N],
    /// The clubhead at impact, evaluated from (q, u).
    pub clubhead: ClubheadState,
    /// Integration work: accepted and rejected steps, right-hand-side evaluations.
    pub stats: Stats,
    /// Largest distance of the shaft tip from the undeformed shaft line over the swing, from
    /// t = 0 to impact, on the dense output (m; 0 for a rigid club).
    pub max_tip_deflection_m: f64,
    /// The trajectory, if it was asked for.
    pub trajectory: Option<Trajectory<N>>,
}

impl<const N: usize> SwingResult<N> {
    /// Step attempts (accepted plus rejected).
    pub fn steps(&self) -> usize {
        self.stats.accepted_steps + self.stats.rejected_steps
    }
}

/// A swing problem: simulator, torque generators, initial state, time limit and solver settings.
/// Immutable once built, so one value can be shared by threads that fly different timings.
#[derive(Debug, Clone)]
pub struct Swing<S, const N: usize, const M: usize> {
    dynamics: StateSpace<S>,
    muscles: MuscleSet,
    q0: [f64; N],
    u0: [f64; N],
    max_time: f64,
    options: Options,
    search_options: Options,
    address: ClubheadState,
    equilibrium: Option<Equilibrium<N>>,
    /// The method of the swings a user reads…
    method: Method,
    /// …and of an optimiser's candidates.
    search_method: Method,
    stiffness: Stiffness<N>,
    /// Coordinates from this index on are the shaft's.
    first_shaft_coordinate: usize,
    /// The stretch condensed quasi-statically, or `None` when it is integrated.
    quasi_static: Option<QuasiStaticStretch>,
}

/// The integration method of a swing.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// Dormand–Prince 5(4): the default for a rigid club, whose equations are not stiff.
    DormandPrince,
    /// Rosenbrock–W ROS34PW2 with W from the mass matrix and the stiffness at the initial
    /// state ([`MechanicalJacobian`]): the method of an optimiser's candidates with a flexible
    /// shaft, whose axial mode (about 950 Hz for the blue shaft in the golfer's hands) would
    /// otherwise be resolved step by step (Nelder–Mead's search stays the same to the bit).
    RosenbrockW,
    /// The additive Runge–Kutta pair ARK4(3)6L[2]SA with the same W's part of the equations
    /// implicit and the rest explicit: fourth order where ROS34PW2 is third, so the swing a user
    /// reads with a flexible shaft (its default) keeps the accuracy contract in about half the
    /// right-hand sides.
    AdditiveRungeKutta,
}

impl<S: Club<N>, const N: usize, const M: usize> Swing<S, N, M> {
    /// Builds the swing of `model` with `simulator`: generators, time limit (the objective's
    /// `max_time`) and initial joint angles and rates from the model file. Coordinates beyond
    /// the model's joint coordinates (a flexible shaft's) start in static equilibrium under
    /// gravity with the joints held and at rest ([`static_equilibrium`]); their rates start at
    /// zero.
    pub fn new(simulator: S, model: &Model) -> Result<Self, SwingError> {
        const { assert!(M == 2 * N, "the swing's state holds q and q̇: M must be 2N") };
        let (_, objective) = swing_sections(model)?;
        let compiled_in = if S::CLUBHEAD_AT_RUN_TIME {
            model.fingerprint_without_clubhead()
        } else {
            model.mechanics_fingerprint()
        };
        if S::MECHANICS_FINGERPRINT.is_some_and(|f| f != compiled_in) {
            return Err(SwingError::StaleSimulator {
                model: model.name.clone(),
                file: model.file.display().to_string(),
            });
        }
        if let (Some((name, fingerprint)), Some(club)) = (S::SHAFT, model.club.as_ref()) {
            unchanged_shaft(name, fingerprint, club)?;
        }
        let joints = model.joint_dof();
        let generators = model.torque_generators.len();
        let fits = joints <= N
            && model.initial_state.angles.len() == joints
            && model.initial_state.rates.len() == joints
            && model.torque_generators.iter().all(|g| g.coordinate < joints);
        if !fits {
            return Err(SwingError::DimensionMismatch {
                model_coordinates: joints,
                generators,
                simulator_coordinates: N,
            });
        }
        // A flexible simulator compiles in the model's basis (its shaft coordinates name it)
        // and its foreshortening and section-inertia switches.
        let shaft_coordinates = &simulator.coordinates()[joints..];
        let club = model.club.as_ref();
        let basis = club.map(|c| c.basis.coordinate_names()).unwrap_or_default();
        let switch = club.map(|c| c.foreshortening);
        let grip_axes = club.map(|c| c.section_inertia == model_spec::SectionInertia::GripAxes);
        let stale_switch = S::FORESHORTENING.is_some_and(|keep| Some(keep) != switch)
            || S::SECTION_INERTIA_IN_GRIP_AXES.is_some_and(|g| Some(g) != grip_axes);
        if !shaft_coordinates.is_empty() && (shaft_coordinates != basis.as_slice() || stale_switch)
        {
            return Err(SwingError::StaleSimulator {
                model: model.name.clone(),
                file: model.file.display().to_string(),
            });
        }
        let mut q0 = [0.0; N];
        let mut u0 = [0.0; N];
        q0[..joints].copy_from_slice(&model.initial_state.angles);
        u0[..joints].copy_from_slice(&model.initial_state.rates);
        let equilibrium = if joints < N {
            let e = static_equilibrium(&simulator, &q0, joints, &EquilibriumOptions::default())?;
            q0 = e.q;
            Some(e)
        } else {
            None
        };
        let mut address = ClubheadState::default();
        simulator.clubhead(&[0.0; N], &[0.0; N], &mut address);
        let (method, search_method) = if joints < N {
            (Method::AdditiveRungeKutta, Method::RosenbrockW)
        } else {
            (Method::DormandPrince, Method::DormandPrince)
        };
        let stiffness = Stiffness::at(&simulator, &q0, &u0);
        let swing = Self {
            dynamics: StateSpace::new(simulator),
            muscles: MuscleSet::new(&model.torque_generators),
            q0,
            u0,
            max_time: objective.max_time,
            options: if joints < N { flexible_options() } else { rigid_options() },
            search_options: if joints < N { flexible_search_options() } else { Options::default() },
            address,
            equilibrium,
            method,
            search_method,
            stiffness,
            first_shaft_coordinate: joints,
            quasi_static: None,
        };
        let quasi_static = club.is_some_and(|c| c.axial == model_spec::Axial::QuasiStatic);
        Ok(swing.with_max_time(objective.max_time)?.with_quasi_static_stretch(quasi_static))
    }

    /// Replaces the time limit by which impact must happen (s).
    pub fn with_max_time(mut self, max_time: f64) -> Result<Self, SwingError> {
        if !(max_time.is_finite() && max_time > 0.0) {
            return Err(SwingError::InvalidSetting { name: "max_time", value: max_time });
        }
        self.max_time = max_time;
        Ok(self)
    }

    /// Replaces the integration method of every swing (defaults: with a flexible shaft
    /// [`Method::AdditiveRungeKutta`] for the swings a user reads and [`Method::RosenbrockW`]
    /// for an optimiser's candidates, with a rigid club [`Method::DormandPrince`] for both).
    pub fn with_method(mut self, method: Method) -> Self {
        self.method = method;
        self.search_method = method;
        self
    }

    /// The integration method of the swings a user reads.
    pub fn method(&self) -> Method {
        self.method
    }

    /// The integration method of an optimiser's candidates.
    pub fn search_method(&self) -> Method {
        self.search_method
    }

    /// Replaces the integrator settings of the swings a user reads (defaults:
    /// [`flexible_options`] with a flexible shaft, [`rigid_options`] with a rigid club).
    pub fn with_options(mut self, options: Options) -> Self {
        self.options = options;
        self
    }

    /// Replaces the integrator settings of an optimiser's candidate swings
    /// ([`simulate_candidate`](Self::simulate_candidate); defaults: [`flexible_search_options`]
    /// with a flexible shaft, [`Options::default`] with a rigid club).
    pub fn with_search_options(mut self, options: Options) -> Self {
        self.search_options = options;
        self
    }

    /// The simulator.
    pub fn simulator(&self) -> &S {
        &self.dynamics.model
    }

    /// The torque generators.
    pub fn muscles(&self) -> &MuscleSet {
        &self.muscles
    }

    /// Initial coordinates and rates.
    pub fn initial_state(&self) -> ([f64; N], [f64; N]) {
        (self.q0, self.u0)
    }

    /// The shaft's static equilibrium the swing starts from (`None` for a rigid club or an
    /// initial state set by hand).
    pub fn equilibrium(&self) -> Option<&Equilibrium<N>> {
        self.equilibrium.as_ref()
    }

    /// The shaft tip's distance from the undeformed shaft line at the start (m): the static
    /// sag under gravity for a flexible shaft, 0 for a rigid club.
    pub fn initial_tip_deflection(&self) -> f64 {
        self.dynamics.model.tip_deflection(&self.q0)
    }

    /// Time limit (s).
    pub fn max_time(&self) -> f64 {
        self.max_time
    }

    /// Integrator settings of the swings a user reads.
    pub fn options(&self) -> &Options {
        &self.options
    }

    /// Integrator settings of an optimiser's candidate swings.
    pub fn search_options(&self) -> &Options {
        &self.search_options
    }

    /// The clubhead at the address pose (q = 0, at rest): its face centre is F_address, the
    /// ball's contact point and the reference for the impact plane and face-centre offsets.
    pub fn address(&self) -> &ClubheadState {
        &self.address
    }

    /// Flies one swing with the flat timings `[t_on, t_off]` per generator, in model order.
    pub fn simulate(&self, timings: &[f64]) -> Result<SwingResult<N>, SwingError> {
        self.run(timings, None, &self.options, self.method)
    }

    /// As [`simulate`](Self::simulate), solved as an optimiser's candidate: to the looser
    /// [`search_options`](Self::search_options), which rank swings as the contract's solve does
    /// but need not keep the contract on what the user reads. An optimiser flies its best
    /// candidate again with [`simulate`](Self::simulate).
    pub fn simulate_candidate(&self, timings: &[f64]) -> Result<SwingResult<N>, SwingError> {
        self.run(timings, None, &self.search_options, self.search_method)
    }

    /// As [`simulate_candidate`](Self::simulate_candidate), solved to `options` instead.
    pub fn simulate_with(
        &self,
        timings: &[f64],
        options: &Options,
    ) -> Result<SwingResult<N>, SwingError> {
        self.run(timings, None, options, self.search_method)
    }

    /// As [`simulate`](Self::simulate), also recording the trajectory every `sample_interval`
    /// seconds from t = 0, plus the impact instant.
    pub fn simulate_recorded(
        &self,
        timings: &[f64],
        sample_interval: f64,
    ) -> Result<SwingResult<N>, SwingError> {
        if !(sample_interval.is_finite() && sample_interval > 0.0) {
            return Err(SwingError::InvalidSetting {
                name: "sample_interval",
                value: sample_interval,
            });
        }
        self.run(timings, Some(sample_interval), &self.options, self.method)
    }

    /// The generator torques at time t for rates u.
    fn torques(&self, timings: &[Timing], t: f64, u: &[f64; N]) -> [f64; N] {
        let mut tau = [0.0; N];
        self.muscles.torques(timings, t, u, &mut tau);
        tau
    }

    fn run(
        &self,
        values: &[f64],
        sample_interval: Option<f64>,
        options: &Options,
        method: Method,
    ) -> Result<SwingResult<N>, SwingError> {
        let timings = self.muscles.timings(values)?;
        let mut y0 = [0.0; M];
        y0[..N].copy_from_slice(&self.q0);
        y0[N..].copy_from_slice(&self.u0);

        if let Some(qs) = self.quasi_static {
            y0[qs.index] = 0.0;
            y0[N + qs.index] = 0.0;
        }
        let rhs = |t: f64, y: &[f64; M], dy: &mut [f64; M]| -> Result<(), DynamicsError> {
            let (q, u) = split::<N, M>(y);
            let tau = self.torques(&timings, t, &u);
            let qdd = match self.quasi_static {
                None => self.dynamics.accelerations(&q, &u, &tau)?,
                Some(qs) => qs.accelerations(&self.dynamics.model, &q, &u, &tau)?.1,
            };
            dy[..N].copy_from_slice(&u);
            if let Some(qs) = self.quasi_static {
                dy[qs.index] = 0.0;
            }
            dy[N..].copy_from_slice(&qdd);
            Ok(())
        };
        let plane_x = self.address.face_centre[0];
        let simulator = &self.dynamics.model;
        let impact_plane = |t: f64, y: &[f64; M]| -> f64 {
            let (q, u) = self.stretched(&timings, t, y);
            let mut head = ClubheadState::default();
            simulator.clubhead(&q, &u, &mut head);
            head.face_centre[0] - plane_x
        };

        let mut recorder = sample_interval.map(Recorder::<M>::every);
        let mut max_tip_deflection = 0.0_f64;
        let TypicalMagnitudes { joint_angle, joint_rate, shaft_coordinate, shaft_rate } =
            TYPICAL_MAGNITUDES;
        let Options { rtol, atol: floor, .. } = *options;
        let atol: [f64; M] = std::array::from_fn(|i| {
            let shaft = i % N >= self.first_shaft_coordinate;
            let typical = match (i < N, shaft) {
                (true, false) => joint_angle,
                (false, false) => joint_rate,
                (true, true) => shaft_coordinate,
                (false, true) => shaft_rate,
            };
            floor.max(rtol * typical)
        });
        let solver = Solver::new(*options)
            .absolute_tolerances(atol)
            .breakpoints(&switch_times(&timings))
            .event(Direction::Rising, impact_plane)
            .observer(|step| {
                max_tip_deflection = max_tip_deflection.max(step_max_deflection(simulator, step));
                if let Some(recorder) = recorder.as_mut() {
                    recorder.record(step);
                }
                ControlFlow::Continue(())
            });
        let solution = match method {
            Method::DormandPrince => solver.solve(rhs, 0.0, y0, self.max_time)?,
            Method::RosenbrockW => {
                let w = MechanicalJacobian::<S, N, M>::new(simulator, &self.stiffness);
                solver.solve_stiff(rhs, w, 0.0, y0, self.max_time)?
            }
            Method::AdditiveRungeKutta => {
                let w = MechanicalJacobian::<S, N, M>::new(simulator, &self.stiffness);
                solver.solve_additive(rhs, w, 0.0, y0, self.max_time)?
            }
        };
        if solution.stop != (Stop::Event { index: 0 }) {
            return Err(SwingError::NoImpact { max_time_s: self.max_time });
        }
        let (q, u) = self.completed(&timings, solution.t, &solution.y);
        let mut clubhead = ClubheadState::default();
        self.dynamics.model.clubhead(&q, &u, &mut clubhead);

        let trajectory = recorder.map(|recorder| {
            let mut times = recorder.times().to_vec();
            let mut states = recorder.states().to_vec();
            if times.last() != Some(&solution.t) {
                times.push(solution.t);
                states.push(solution.y);
            }
            let mut trajectory = Trajectory::default();
            for (&t, y) in times.iter().zip(&states) {
                let (q, u) = self.completed(&timings, t, y);
                trajectory.torques.push(self.torques(&timings, t, &u));
                trajectory.q.push(q);
                trajectory.u.push(u);
            }
            trajectory.times = times;
            trajectory
        });

        Ok(SwingResult {
            timings: values.to_vec(),
            impact_time: solution.t,
            q,
            u,
            clubhead,
            stats: solution.stats,
            max_tip_deflection_m: max_tip_deflection,
            trajectory,
        })
    }
}

/// The sections a model needs to be swung, or why it has no swing: a club, an objective (the
/// time limit and the impact's bands) and torque generators to drive it, and no prescribed
/// motions (a passive model is valid for a ball's flight, a driven one for the spin-up
/// benchmark, but neither has a swing to time). One check for every caller, so that each
/// refuses the same models with the same message.
pub fn swing_sections(model: &Model) -> Result<(&ClubSpec, &Objective), SpecError> {
    let refuse = |path: &str, message: &str| SpecError::Invalid {
        file: model.file.clone(),
        path: path.to_owned(),
        message: message.to_owned(),
    };
    let club =
        model.club.as_ref().ok_or_else(|| refuse("$.club", "the model has no club to swing"))?;
    let objective = model.objective.as_ref().ok_or_else(|| {
        refuse(
            "$.objective",
            "the model has no objective, which holds the swing's time limit and its bands",
        )
    })?;
    if model.torque_generators.is_empty() {
        return Err(refuse(
            "$.torque_generators",
            "the model has no torque generators, so there is no swing to time",
        ));
    }
    if !model.drives.is_empty() {
        return Err(refuse(
            "$.drives",
            "a swing moves its joints by torque generators only; prescribed motions are for the \
             spin-up benchmark",
        ));
    }
    Ok((club, objective))
}

/// Whether the shaft file a simulator folded in, `name`.json beside the model's shaft file,
/// is the one it was generated from (its [`model_spec::Shaft::fingerprint`]).
fn unchanged_shaft(name: &str, fingerprint: u64, club: &ClubSpec) -> Result<(), SwingError> {
    let file = club.shaft_file.with_file_name(format!("{name}.json"));
    let shaft = model_spec::load_shaft(&file)
        .map_err(|source| SwingError::ShaftFile { shaft: name.to_owned(), source })?;
    if shaft.fingerprint() == fingerprint {
        Ok(())
    } else {
        Err(SwingError::StaleShaft { shaft: name.to_owned(), file: file.display().to_string() })
    }
}

/// (q, q̇) from the solver's state y.
pub(crate) fn split<const N: usize, const M: usize>(y: &[f64; M]) -> ([f64; N], [f64; N]) {
    (std::array::from_fn(|i| y[i]), std::array::from_fn(|i| y[N + i]))
}
