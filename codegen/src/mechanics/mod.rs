//! Mechanics of the joint tree: kinematics in link frames carried outward from the address
//! pose (one constant rotation and one rotation about the joint axis per coordinate), and the
//! equations of motion by Kane's method (the projection of Newton–Euler onto the partial
//! velocities). The result is M(q) and f(q, q̇, τ) with M q̈ = f; M is never
//! inverted symbolically.

pub mod beam;
pub mod club;
mod eom;
pub mod vector;

pub use beam::BeamOptions;
pub use eom::{ClubheadExprs, Equations, PoseExprs, derive};

/// A rigid body's inertial data in N at the address pose.
#[derive(Debug, Clone, PartialEq)]
pub struct RigidBody {
    /// Mass (kg).
    pub mass: f64,
    /// Centre of mass (m).
    pub com: [f64; 3],
    /// Inertia tensor about the CM (kg·m²).
    pub inertia: [[f64; 3]; 3],
}

impl RigidBody {
    /// The composite of several bodies moving together (parallel-axis theorem).
    pub fn composite(parts: &[RigidBody]) -> RigidBody {
        let mass: f64 = parts.iter().map(|b| b.mass).sum();
        let mut com = [0.0; 3];
        for b in parts {
            for (c, x) in com.iter_mut().zip(b.com) {
                *c += b.mass * x / mass;
            }
        }
        let mut inertia = [[0.0; 3]; 3];
        for b in parts {
            let shift = parallel_axis([b.com[0] - com[0], b.com[1] - com[1], b.com[2] - com[2]]);
            for i in 0..3 {
                for j in 0..3 {
                    inertia[i][j] += b.inertia[i][j] + b.mass * shift[i][j];
                }
            }
        }
        RigidBody { mass, com, inertia }
    }
}

/// r·r 1 − r rᵀ: the inertia of a unit mass at r about the origin, which the parallel-axis
/// theorem adds, times the mass, to the inertia about the centre of mass.
pub(crate) fn parallel_axis(r: [f64; 3]) -> [[f64; 3]; 3] {
    let rr = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
    [0, 1, 2].map(|i| {
        [0, 1, 2].map(|j| {
            let delta = if i == j { 1.0 } else { 0.0 };
            rr * delta - r[i] * r[j]
        })
    })
}
