//! LU factorization with partial pivoting of a small dense matrix held on the stack, for the
//! linear systems of the Rosenbrock–W steps (nalgebra's LU needs dimension bounds that a
//! generic `const N` cannot state; this one needs none and allocates nothing).

/// P A = L U of an N × N matrix, L unit lower triangular, stored in one array.
#[derive(Debug, Clone, Copy)]
pub struct Lu<const N: usize> {
    lu: [[f64; N]; N],
    pivots: [usize; N],
}

impl<const N: usize> Lu<N> {
    /// Factors `a` (row-major). `None` when a pivot is zero or not finite: the matrix is
    /// singular to working precision or holds NaN.
    pub fn new(mut a: [[f64; N]; N]) -> Option<Self> {
        let mut pivots = [0; N];
        for k in 0..N {
            let p = (k..N).max_by(|&i, &j| a[i][k].abs().total_cmp(&a[j][k].abs()))?;
            let pivot = a[p][k];
            if pivot == 0.0 || !pivot.is_finite() {
                return None;
            }
            a.swap(k, p);
            pivots[k] = p;
            let (top, below) = a.split_at_mut(k + 1);
            let row_k = &top[k];
            for row_i in below {
                let l = row_i[k] / pivot;
                row_i[k] = l;
                for (aij, akj) in row_i[k + 1..].iter_mut().zip(&row_k[k + 1..]) {
                    *aij -= l * akj;
                }
            }
        }
        Some(Self { lu: a, pivots })
    }

    /// Solves A x = b in place.
    pub fn solve(&self, b: &mut [f64; N]) {
        for k in 0..N {
            b.swap(k, self.pivots[k]);
        }
        for i in 0..N {
            let s: f64 = (0..i).map(|j| self.lu[i][j] * b[j]).sum();
            b[i] -= s;
        }
        for i in (0..N).rev() {
            let s: f64 = (i + 1..N).map(|j| self.lu[i][j] * b[j]).sum();
            b[i] = (b[i] - s) / self.lu[i][i];
        }
    }
}
