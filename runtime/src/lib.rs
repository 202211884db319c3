//! Runtime of the swing simulator: state-space wrapper around the emitted equations of motion,
//! integrators, muscle torque generators, optimisation and ball flight.

#![warn(missing_docs)]

pub mod ball;
pub mod clubhead;
pub mod command;
pub mod constrained;
pub mod design;
pub mod drive;
pub mod dynamics;
pub mod equilibrium;
pub mod fit;
pub mod integrate;
pub mod metrics;
pub mod muscle;
pub mod objective;
pub mod optimize;
pub mod page;
pub mod plot;
pub mod report;
pub mod simulator;
pub mod spec_sheet;
pub mod study;
pub mod sweep;
pub mod swing;
pub mod timings;
