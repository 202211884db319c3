//! Points, directions and inertias: positions within reach, unit and perpendicular axes,
//! principal moments that a mass distribution can have.

use super::checks::{err, finite, within};
use crate::SpecError;
use std::path::Path;

/// A direction, normalised. One whose squared length overflows (components of 1e155 and
/// more) is scaled by its largest component first instead of turning into a zero vector;
/// others are divided by their length directly, which keeps the shipped models' axes, and
/// the emitted code, bit for bit.
pub(super) fn unit(file: &Path, path: &str, v: [f64; 3]) -> Result<[f64; 3], SpecError> {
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
pub(super) const MAX_POSITION_M: f64 = 100.0;

/// A point or offset (m) with every component within ±[`MAX_POSITION_M`].
pub(super) fn position(file: &Path, path: &str, v: [f64; 3]) -> Result<(), SpecError> {
    let range = (-MAX_POSITION_M, MAX_POSITION_M);
    for (k, &x) in v.iter().enumerate() {
        within(file, &format!("{path}[{k}]"), x, range, "m", "a position in a mechanism")?;
    }
    Ok(())
}

/// A principal moment of inertia (kg·m²), at most that of ten tonnes at a metre.
const MAX_PRINCIPAL_INERTIA_KGM2: f64 = 1e4;

pub(super) fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

pub(super) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

pub(super) fn perpendicular(
    file: &Path,
    path: &str,
    a: [f64; 3],
    b: [f64; 3],
) -> Result<(), SpecError> {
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
pub(super) fn principal_inertia(file: &Path, path: &str, i: [f64; 3]) -> Result<(), SpecError> {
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

/// Inertia tensor in N from principal moments along the given orthonormal axes: Σ I_k a_k a_kᵀ.
pub(super) fn rotate_principal(axes: &[[f64; 3]; 3], principal: [f64; 3]) -> [[f64; 3]; 3] {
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
