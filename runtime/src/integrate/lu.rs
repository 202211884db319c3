//! LU factorization with partial pivoting of a small dense matrix held on the stack, for the
//! linear systems of the Rosenbrock–W steps (nalgebra's LU needs dimension bounds that a
//! generic `const N` cannot state; this one needs none and allocates nothing). The reciprocal
//! pivots are stored so that the elimination and the solves multiply instead of dividing, and
//! both are inlined so that the factor is built in place.

/// P A = L U of an N × N matrix, L unit lower triangular, stored in one array.
#[derive(Debug, Clone, Copy)]
pub struct Lu<const N: usize> {
    lu: [[f64; N]; N],
    /// 1 / U_kk.
    inv_diag: [f64; N],
    pivots: [usize; N],
}

impl<const N: usize> Lu<N> {
    /// Factors `a` (row-major). `None` when a pivot is zero or not finite: the matrix is
    /// singular to working precision or holds NaN.
    #[inline]
    pub fn new(mut a: [[f64; N]; N]) -> Option<Self> {
        let mut pivots = [0; N];
        let mut inv_diag = [0.0; N];
        for k in 0..N {
            let p = (k..N).max_by(|&i, &j| a[i][k].abs().total_cmp(&a[j][k].abs()))?;
            let pivot = a[p][k];
            if pivot == 0.0 || !pivot.is_finite() {
                return None;
            }
            a.swap(k, p);
            pivots[k] = p;
            let inv = 1.0 / pivot;
            inv_diag[k] = inv;
            let (top, below) = a.split_at_mut(k + 1);
            let row_k = &top[k];
            for row_i in below {
                let l = row_i[k] * inv;
                row_i[k] = l;
                for (aij, akj) in row_i[k + 1..].iter_mut().zip(&row_k[k + 1..]) {
                    *aij -= l * akj;
                }
            }
        }
        Some(Self { lu: a, inv_diag, pivots })
    }

    /// Solves A x = b in place.
    #[inline]
    pub fn solve(&self, b: &mut [f64; N]) {
        for (k, &p) in self.pivots.iter().enumerate() {
            b.swap(k, p);
        }
        for (i, row) in self.lu.iter().enumerate() {
            let (solved, rest) = b.split_at_mut(i);
            rest[0] -= dot(&row[..i], solved);
        }
        for (i, row) in self.lu.iter().enumerate().rev() {
            let (b_i, solved) = b[i..].split_at_mut(1);
            b_i[0] = (b_i[0] - dot(&row[i + 1..], solved)) * self.inv_diag[i];
        }
    }
}

/// Σ xᵢ yᵢ in index order; inlined into the callers' monomorphized loops (the swing's
/// instantiations live in downstream crates).
#[inline]
pub(super) fn dot(x: &[f64], y: &[f64]) -> f64 {
    x.iter().zip(y).map(|(a, b)| a * b).sum()
}
