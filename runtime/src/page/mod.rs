//! The swing as one watches it: `swing.html`, a page that draws recorded swings in 3-D with
//! three.js (embedded, with its licence: the page opens from disk with no network), with
//! playback, bend exaggeration, camera presets and readouts; and `swing_frames.{png,svg}`, a
//! filmstrip of the golfer and club face-on and down the line, like the paper's Figure 1.

mod filmstrip;
mod html;
mod scene;

pub use filmstrip::{write_filmstrip, write_gif};
pub use html::{THREE_VERSION, page};
pub use scene::{Generator, Golfer, READOUT_DIGITS, scene};

use std::path::PathBuf;
use thiserror::Error;

/// Why a page or a filmstrip could not be written.
#[derive(Debug, Error)]
pub enum PageError {
    /// Nothing to draw.
    #[error("no swing to draw")]
    NoSwing,
    /// An outcome has no recorded trajectory.
    #[error("shaft {shaft} has no recorded trajectory to draw")]
    NoTrajectory {
        /// The shaft's name.
        shaft: String,
    },
    /// A recorded trajectory without samples.
    #[error("shaft {shaft}: the recorded trajectory is empty")]
    EmptyTrajectory {
        /// The shaft's name.
        shaft: String,
    },
    /// A recorded trajectory that cannot be drawn.
    #[error("shaft {shaft}: malformed trajectory: {what}")]
    Malformed {
        /// The shaft's name.
        shaft: String,
        /// What is wrong.
        what: String,
    },
    /// Drawing a still failed.
    #[error("cannot draw {path}: {message}")]
    Draw {
        /// The file being drawn.
        path: PathBuf,
        /// The drawing library's message.
        message: String,
    },
    /// Writing a file failed.
    #[error("cannot write {path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
}

impl Golfer {
    /// The joints, torque generators and ball of `model`.
    pub fn of(model: &model_spec::Model) -> Self {
        Golfer {
            joints: model.joints.iter().map(|j| j.name.clone()).collect(),
            generators: model
                .torque_generators
                .iter()
                .map(|g| Generator { name: g.name.clone(), coordinate: g.coordinate })
                .collect(),
            ball_radius_m: model.ball.radius,
        }
    }
}
