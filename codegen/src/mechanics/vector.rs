//! Symbolic 3-vectors and 3×3 matrices over the expression arena.

use crate::expr::{Arena, Id};

/// A symbolic 3-vector.
pub type V3 = [Id; 3];
/// A symbolic 3×3 matrix, row-major.
pub type M3 = [[Id; 3]; 3];

/// Numeric vector as constants.
pub fn constant(a: &mut Arena, v: [f64; 3]) -> V3 {
    v.map(|x| a.constant(x))
}

/// Numeric matrix as constants.
pub fn constant_matrix(a: &mut Arena, m: [[f64; 3]; 3]) -> M3 {
    m.map(|row| row.map(|x| a.constant(x)))
}

/// The identity.
pub fn identity(a: &mut Arena) -> M3 {
    constant_matrix(a, [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
}

/// u + v.
pub fn add(a: &mut Arena, u: V3, v: V3) -> V3 {
    [a.add(&[u[0], v[0]]), a.add(&[u[1], v[1]]), a.add(&[u[2], v[2]])]
}

/// u − v.
pub fn sub(a: &mut Arena, u: V3, v: V3) -> V3 {
    [a.sub(u[0], v[0]), a.sub(u[1], v[1]), a.sub(u[2], v[2])]
}

/// s·v for a symbolic scalar s.
pub fn scale(a: &mut Arena, s: Id, v: V3) -> V3 {
    v.map(|x| a.mul(&[s, x]))
}

/// u · v.
pub fn dot(a: &mut Arena, u: V3, v: V3) -> Id {
    let terms = [a.mul(&[u[0], v[0]]), a.mul(&[u[1], v[1]]), a.mul(&[u[2], v[2]])];
    a.add(&terms)
}

/// u × v.
pub fn cross(a: &mut Arena, u: V3, v: V3) -> V3 {
    let c = |a: &mut Arena, i: usize, j: usize| {
        let p = a.mul(&[u[i], v[j]]);
        let q = a.mul(&[u[j], v[i]]);
        a.sub(p, q)
    };
    [c(a, 1, 2), c(a, 2, 0), c(a, 0, 1)]
}

/// m v.
pub fn mat_vec(a: &mut Arena, m: &M3, v: V3) -> V3 {
    [0, 1, 2].map(|r| dot(a, m[r], v))
}

/// mᵀ v.
pub fn mat_t_vec(a: &mut Arena, m: &M3, v: V3) -> V3 {
    [0, 1, 2].map(|c| dot(a, [m[0][c], m[1][c], m[2][c]], v))
}

/// m n.
pub fn mat_mul(a: &mut Arena, m: &M3, n: &M3) -> M3 {
    [0, 1, 2].map(|r| [0, 1, 2].map(|c| dot(a, m[r], [n[0][c], n[1][c], n[2][c]])))
}

/// Rotation by θ about the local z axis.
pub fn z_rotation(a: &mut Arena, theta: Id) -> M3 {
    let c = a.cos(theta);
    let s = a.sin(theta);
    let ns = a.neg(s);
    let (zero, one) = (a.zero(), a.one());
    [[c, ns, zero], [s, c, zero], [zero, zero, one]]
}

/// m n ᵀ.
pub fn mat_mul_t(a: &mut Arena, m: &M3, n: &M3) -> M3 {
    [0, 1, 2].map(|r| [0, 1, 2].map(|c| dot(a, m[r], n[c])))
}
