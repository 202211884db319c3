//! What every front end of the simulator (the `swingsim` command line, the Python module)
//! does the same way, so that both report the same results and the same errors: the model a
//! command reads, the shafts it flies, the checks on its settings and the failure it reports.

mod ball;
mod checks;
mod failure;
mod model;
mod shafts;
mod spec;

pub use ball::{LaunchConditions, Strike, fly_ball, strike_ball};
pub use checks::{GoalName, OptimizerName, Search, finite, goal};
pub use failure::{Failure, design_failure, one_line, study_failure, swing_failure, visible};
pub use model::{default_start, flight_model, model_path, read_timings, swing_model};
pub use shafts::{
    Prepared, Run, SAMPLE_INTERVAL, Shaft, one, parse_shaft, parse_shafts, prepare, with_club,
};
pub use spec::{shaft_path, spec_figures};
