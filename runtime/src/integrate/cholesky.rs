//! Cholesky factorization of a small symmetric positive definite matrix held on the stack, for
//! the mass matrix solved at every right-hand-side evaluation. N is fixed and small (2 to 10
//! coordinates), where nalgebra's generic factorization spends more time on its general
//! storage and checks than on arithmetic; this one is straight loops over arrays that the
//! compiler unrolls for the given N, allocates nothing, stores the reciprocal diagonal so that
//! solves only multiply, and is inlined so that the factor is built in the caller's frame
//! instead of being copied out.

use super::lu::dot;

/// A = L Lᵀ of a symmetric N × N matrix, L lower triangular.
#[derive(Debug, Clone, Copy)]
pub struct Cholesky<const N: usize> {
    /// L in the lower triangle and on the diagonal; the strict upper triangle holds A's.
    l: [[f64; N]; N],
    /// 1 / L_ii.
    inv_diag: [f64; N],
}

impl<const N: usize> Cholesky<N> {
    /// Factors `a` (row-major), reading only its lower triangle. `None` when a pivot is not
    /// positive and finite: the matrix is not positive definite to working precision, or holds
    /// NaN or an infinity.
    #[inline]
    pub fn new(mut a: [[f64; N]; N]) -> Option<Self> {
        let mut inv_diag = [0.0; N];
        for i in 0..N {
            let (done, rest) = a.split_at_mut(i);
            let row = &mut rest[0];
            for (j, row_j) in done.iter().enumerate() {
                let s = dot(&row[..j], &row_j[..j]);
                row[j] = (row[j] - s) * inv_diag[j];
            }
            let d = row[i] - dot(&row[..i], &row[..i]);
            // Written to reject NaN too.
            if !(d > 0.0 && d < f64::INFINITY) {
                return None;
            }
            let l_ii = d.sqrt();
            row[i] = l_ii;
            inv_diag[i] = 1.0 / l_ii;
        }
        Some(Self { l: a, inv_diag })
    }

    /// Solves A x = b in place.
    #[inline]
    pub fn solve(&self, b: &mut [f64; N]) {
        for i in 0..N {
            let (solved, rest) = b.split_at_mut(i);
            rest[0] = (rest[0] - dot(&self.l[i][..i], solved)) * self.inv_diag[i];
        }
        for i in (0..N).rev() {
            let (open, rest) = b.split_at_mut(i);
            let x_i = rest[0] * self.inv_diag[i];
            rest[0] = x_i;
            for (b_j, l_ij) in open.iter_mut().zip(&self.l[i][..i]) {
                *b_j -= l_ij * x_i;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Cholesky;

    /// A reproducible stream of numbers in [−1, 1).
    fn uniform(state: &mut u64) -> f64 {
        *state =
            state.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
        (*state >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }

    /// Bᵀ B + I for a random B: symmetric positive definite, condition number in the tens.
    fn random_spd<const N: usize>(seed: u64) -> [[f64; N]; N] {
        let mut state = seed;
        let b: [[f64; N]; N] =
            std::array::from_fn(|_| std::array::from_fn(|_| uniform(&mut state)));
        std::array::from_fn(|r| {
            std::array::from_fn(|c| {
                (0..N).map(|k| b[k][r] * b[k][c]).sum::<f64>() + f64::from(u8::from(r == c))
            })
        })
    }

    fn product<const N: usize>(a: &[[f64; N]; N], x: &[f64; N]) -> [f64; N] {
        std::array::from_fn(|r| (0..N).map(|c| a[r][c] * x[c]).sum())
    }

    #[test]
    fn solves_a_random_spd_system_to_rounding() {
        const N: usize = 10;
        for seed in 1..=20 {
            let a = random_spd::<N>(seed);
            let mut state = seed ^ 0x9e37_79b9_7f4a_7c15;
            let x: [f64; N] = std::array::from_fn(|_| uniform(&mut state));
            let mut b = product(&a, &x);
            Cholesky::new(a).expect("Bᵀ B + I is positive definite").solve(&mut b);
            let scale = x.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
            for (got, want) in b.iter().zip(&x) {
                assert!((got - want).abs() <= 1e-12 * scale, "seed {seed}: {b:?} vs {x:?}");
            }
        }
    }

    #[test]
    fn reads_only_the_lower_triangle() {
        let a = random_spd::<6>(7);
        let mut garbled = a;
        for (r, row) in garbled.iter_mut().enumerate() {
            for v in &mut row[r + 1..] {
                *v = f64::NAN;
            }
        }
        let x = [1.0, -2.0, 0.5, 3.0, -0.25, 1.5];
        let (mut b, mut b_garbled) = (product(&a, &x), product(&a, &x));
        Cholesky::new(a).unwrap().solve(&mut b);
        Cholesky::new(garbled).unwrap().solve(&mut b_garbled);
        assert_eq!(b, b_garbled);
    }

    #[test]
    fn refuses_indefinite_singular_and_nan_matrices() {
        // Eigenvalues 3 and −1.
        assert!(Cholesky::new([[1.0, 2.0], [2.0, 1.0]]).is_none());
        // Positive leading pivots, then 1 − 3² in the last.
        assert!(Cholesky::new([[1.0, 2.0, 0.0], [2.0, 5.0, 3.0], [0.0, 3.0, 1.0]]).is_none());
        // Singular: the second pivot is exactly zero.
        assert!(Cholesky::new([[1.0, 1.0], [1.0, 1.0]]).is_none());
        let mut a = random_spd::<10>(3);
        a[6][4] = f64::NAN;
        assert!(Cholesky::new(a).is_none());
        let mut a = random_spd::<10>(3);
        a[9][9] = f64::NAN;
        assert!(Cholesky::new(a).is_none());
        assert!(Cholesky::new([[f64::INFINITY]]).is_none());
    }
}
