//! The declarative model a user writes: bodies, joints, torque generators, the club
//! (shaft property polynomials and clubhead), the objective and the ball, as JSON.
//!
//! Conventions (see the model reference, section 1): SI units everywhere, except angles in
//! fields whose names end in `_deg`. All geometry is given in the ground frame N at the
//! *address pose* (every generalized coordinate zero); body-fixed data (centre of mass,
//! principal inertia) is given in the body's own frame, which the model places at address.
//!
//! [`load_model`] parses and validates a model file; [`load_shaft`] a shaft file. Both return a
//! [`SpecError`] that names the file, the JSON path and what is wrong.

#![warn(missing_docs)]

mod error;
mod file;
mod fingerprint;
mod model;
mod polynomial;
mod profile;
mod shaft;
mod unique;
mod validate;

pub use error::SpecError;
pub use file::{
    AerodynamicsSpec, Axial, BallSpec, BasisSpec, BodySpec, ClubFile, ClubSpec, ClubheadSpec,
    DriveSpec, EccentricPlateau, ForceVelocityLaw, ForceVelocitySpec, FrameSpec, InitialStateSpec,
    JointKind, JointSpec, ModelFile, MotionSpec, NoPlateau, ObjectiveSpec, ObjectiveWeights,
    SectionInertia, ShaftRef, TorqueGeneratorSpec,
};
pub use model::{
    Aerodynamics, Ball, Body, Club, ClubChange, Clubhead, Drive, InitialState, Joint, Model,
    Motion, Objective, TorqueGenerator,
};
pub use polynomial::Polynomial;
pub use profile::{
    FitError, FitReport, FittedProfile, ProfileOptions, load_profile, parse_profile,
};
pub use shaft::{Shaft, ShaftFile, ShaftProperty, ShaftPropertySet};
pub use validate::{
    load_club, load_model, load_shaft, parse_model, parse_shaft, validate_club, within,
    without_byte_order_mark,
};
