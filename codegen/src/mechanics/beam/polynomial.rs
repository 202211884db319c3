//! Polynomials in ξ = x/L with symbolic coefficients, and the vector and matrix algebra of
//! the shaft's fields built from them.

use crate::expr::{Arena, Id};

use super::kinematics::Coordinates;

/// A polynomial in ξ with symbolic coefficients, ascending powers.
#[derive(Clone, Debug)]
pub struct XiPoly(pub Vec<Id>);

impl XiPoly {
    pub(super) fn constant(c: Id) -> Self {
        XiPoly(vec![c])
    }

    pub(super) fn zero(a: &mut Arena) -> Self {
        XiPoly(vec![a.zero()])
    }

    pub(super) fn add(&self, a: &mut Arena, o: &XiPoly) -> XiPoly {
        let n = self.0.len().max(o.0.len());
        let zero = a.zero();
        XiPoly(
            (0..n)
                .map(|k| {
                    let x = *self.0.get(k).unwrap_or(&zero);
                    let y = *o.0.get(k).unwrap_or(&zero);
                    a.add(&[x, y])
                })
                .collect(),
        )
    }

    pub(super) fn scale(&self, a: &mut Arena, s: Id) -> XiPoly {
        XiPoly(self.0.iter().map(|&c| a.mul(&[s, c])).collect())
    }

    pub(super) fn mul(&self, a: &mut Arena, o: &XiPoly) -> XiPoly {
        let mut terms: Vec<Vec<Id>> = vec![Vec::new(); self.0.len() + o.0.len() - 1];
        for (i, &x) in self.0.iter().enumerate() {
            for (j, &y) in o.0.iter().enumerate() {
                terms[i + j].push(a.mul(&[x, y]));
            }
        }
        XiPoly(terms.iter().map(|t| a.add(t)).collect())
    }

    /// d/dξ.
    pub(super) fn derivative(&self, a: &mut Arena) -> XiPoly {
        if self.0.len() < 2 {
            return XiPoly::zero(a);
        }
        XiPoly(self.0[1..].iter().enumerate().map(|(k, &c)| a.scale((k + 1) as f64, c)).collect())
    }

    /// ∫₀^ξ.
    pub(super) fn antiderivative(&self, a: &mut Arena) -> XiPoly {
        let mut c = vec![a.zero()];
        c.extend(self.0.iter().enumerate().map(|(k, &x)| a.scale(1.0 / (k + 1) as f64, x)));
        XiPoly(c)
    }

    /// Value at the tip, ξ = 1.
    pub(super) fn at_tip(&self, a: &mut Arena) -> Id {
        a.add(&self.0)
    }

    /// Value at ξ: Σ cₖ ξᵏ.
    pub(super) fn at(&self, a: &mut Arena, xi: f64) -> Id {
        let terms: Vec<Id> =
            self.0.iter().enumerate().map(|(k, &c)| a.scale(xi.powi(k as i32), c)).collect();
        a.add(&terms)
    }

    /// Time derivative through the flexible coordinates: Σ ∂/∂ηᵢ η̇ᵢ, coefficient-wise.
    pub(super) fn rate(&self, a: &mut Arena, beam: &mut Coordinates) -> XiPoly {
        XiPoly(self.0.iter().map(|&c| beam.rate(a, c)).collect())
    }
}

pub(super) type V3p = [XiPoly; 3];

pub(super) fn vadd(a: &mut Arena, x: &V3p, y: &V3p) -> V3p {
    [x[0].add(a, &y[0]), x[1].add(a, &y[1]), x[2].add(a, &y[2])]
}

pub(super) fn dot(a: &mut Arena, x: &V3p, y: &V3p) -> XiPoly {
    let p = [x[0].mul(a, &y[0]), x[1].mul(a, &y[1]), x[2].mul(a, &y[2])];
    let s = p[0].add(a, &p[1]);
    s.add(a, &p[2])
}

pub(super) fn cross(a: &mut Arena, x: &V3p, y: &V3p) -> V3p {
    let c = |a: &mut Arena, i: usize, j: usize| {
        let p = x[i].mul(a, &y[j]);
        let q = x[j].mul(a, &y[i]);
        let m = a.constant(-1.0);
        let q = q.scale(a, m);
        p.add(a, &q)
    };
    [c(a, 1, 2), c(a, 2, 0), c(a, 0, 1)]
}

/// Constant matrix (numeric) times a polynomial vector.
pub(super) fn cmat_vec(a: &mut Arena, m: &[[f64; 3]; 3], x: &V3p) -> V3p {
    [0, 1, 2].map(|r| {
        let mut acc = XiPoly::zero(a);
        for (c, xc) in x.iter().enumerate() {
            if m[r][c] != 0.0 {
                let k = a.constant(m[r][c]);
                let t = xc.scale(a, k);
                acc = acc.add(a, &t);
            }
        }
        acc
    })
}

pub(super) fn pmat_mul(
    a: &mut Arena,
    m: &[[XiPoly; 3]; 3],
    n: &[[XiPoly; 3]; 3],
) -> [[XiPoly; 3]; 3] {
    [0, 1, 2].map(|r| {
        [0, 1, 2].map(|c| {
            let mut acc = XiPoly::zero(a);
            for k in 0..3 {
                let t = m[r][k].mul(a, &n[k][c]);
                acc = acc.add(a, &t);
            }
            acc
        })
    })
}

/// Skew matrix of a polynomial vector.
pub(super) fn skew(a: &mut Arena, b: &V3p) -> [[XiPoly; 3]; 3] {
    let z = XiPoly::zero(a);
    let m = a.constant(-1.0);
    let neg = |a: &mut Arena, p: &XiPoly| p.scale(a, m);
    let (n0, n1, n2) = (neg(a, &b[0]), neg(a, &b[1]), neg(a, &b[2]));
    [[z.clone(), n2, b[1].clone()], [b[2].clone(), z.clone(), n0], [n1, b[0].clone(), z]]
}

/// I + K + ½K², the second-order exponential of a skew matrix.
pub(super) fn second_order_exp(a: &mut Arena, k: &[[XiPoly; 3]; 3]) -> [[XiPoly; 3]; 3] {
    let k2 = pmat_mul(a, k, k);
    let half = a.constant(0.5);
    let one = a.one();
    [0, 1, 2].map(|r| {
        [0, 1, 2].map(|c| {
            let h = k2[r][c].scale(a, half);
            let s = k[r][c].add(a, &h);
            if r == c { s.add(a, &XiPoly::constant(one)) } else { s }
        })
    })
}
