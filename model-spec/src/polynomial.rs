/// A polynomial in one variable, coefficients in ascending powers.
#[derive(Debug, Clone, PartialEq)]
pub struct Polynomial {
    /// `c[k]` multiplies `ξ^k`.
    pub coefficients: Vec<f64>,
}

impl Polynomial {
    /// Wraps ascending coefficients.
    pub fn new(coefficients: Vec<f64>) -> Self {
        Polynomial { coefficients }
    }

    /// Horner evaluation.
    pub fn eval(&self, xi: f64) -> f64 {
        self.coefficients.iter().rev().fold(0.0, |acc, &c| acc * xi + c)
    }

    /// Product of two polynomials.
    pub fn mul(&self, other: &Polynomial) -> Polynomial {
        if self.coefficients.is_empty() || other.coefficients.is_empty() {
            return Polynomial::new(Vec::new());
        }
        let mut c = vec![0.0; self.coefficients.len() + other.coefficients.len() - 1];
        for (i, a) in self.coefficients.iter().enumerate() {
            for (j, b) in other.coefficients.iter().enumerate() {
                c[i + j] += a * b;
            }
        }
        Polynomial::new(c)
    }

    /// The derivative.
    pub fn derivative(&self) -> Polynomial {
        let c = self.coefficients.iter().enumerate().skip(1).map(|(k, c)| k as f64 * c).collect();
        Polynomial::new(c)
    }

    /// The smallest value on `[0, 1]` and where it occurs (the first place, for equal values):
    /// it is at an end or where the derivative changes sign, and those places are found exactly
    /// ([`Polynomial::sign_changes`]), so no dip is too narrow to be seen.
    pub fn minimum_on_unit_interval(&self) -> (f64, f64) {
        let mut best = (0.0, self.eval(0.0));
        for xi in self.derivative().sign_changes(0.0, 1.0).into_iter().chain([1.0]) {
            let value = self.eval(xi);
            if value < best.1 || value.is_nan() {
                best = (xi, value);
            }
        }
        best
    }

    /// Where the polynomial changes sign in `[a, b]` (or is exactly zero at the end of a
    /// monotone piece), ascending: enough for its extrema, which is what they are for. Between
    /// consecutive sign changes of the derivative it is monotone, so each such piece holds at
    /// most one, which bisection locates to rounding; the derivative's are found the same way,
    /// down to a linear polynomial.
    fn sign_changes(&self, a: f64, b: f64) -> Vec<f64> {
        let degree = self.coefficients.iter().rposition(|&c| c != 0.0).unwrap_or(0);
        if degree == 0 {
            return Vec::new();
        }
        let mut ends = vec![a];
        ends.extend(self.derivative().sign_changes(a, b));
        ends.push(b);
        let mut found: Vec<f64> = Vec::new();
        for piece in ends.windows(2) {
            let (mut lo, mut hi) = (piece[0], piece[1]);
            let (f_lo, f_hi) = (self.eval(lo), self.eval(hi));
            let root = if f_lo == 0.0 {
                lo
            } else if f_hi == 0.0 {
                hi
            } else if (f_lo < 0.0) != (f_hi < 0.0) {
                // Bisection until the midpoint no longer splits the bracket.
                loop {
                    let mid = 0.5 * (lo + hi);
                    if mid <= lo || mid >= hi {
                        break;
                    }
                    if (self.eval(mid) < 0.0) == (f_lo < 0.0) {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                0.5 * (lo + hi)
            } else {
                continue;
            };
            if found.last() != Some(&root) {
                found.push(root);
            }
        }
        found
    }
}

#[cfg(test)]
mod tests {
    use super::Polynomial;

    /// A dip below zero 2e-4 wide, with the polynomial's lowest sample at the tip: sampling at
    /// 2,001 points refined around the lowest one reported a positive minimum.
    #[test]
    fn a_narrow_dip_is_found() {
        // 4e12 ((ξ − 0.50025)² − 1e-8) · (1 + 1e-9 − ξ): negative on (0.50015, 0.50035),
        // 1e5 at the samples beside it, 1e3 at the tip.
        let dip = Polynomial::new(vec![4e12 * (0.50025f64.powi(2) - 1e-8), -8e12 * 0.50025, 4e12]);
        let p = dip.mul(&Polynomial::new(vec![1.0 + 1e-9, -1.0]));
        let (xi, min) = p.minimum_on_unit_interval();
        assert!((xi - 0.50025).abs() < 1e-4, "{xi}");
        assert!(min < -1e4, "{min}");
    }

    #[test]
    fn minima_at_the_ends_and_inside() {
        // (ξ − 0.3)² (ξ − 0.8)² + ξ/10: interior minima near 0.3 and 0.8, the left one lower.
        let a = Polynomial::new(vec![0.09, -0.6, 1.0]);
        let b = Polynomial::new(vec![0.64, -1.6, 1.0]);
        let p = a.mul(&b);
        let mut c = p.coefficients.clone();
        c[1] += 0.1;
        let p = Polynomial::new(c);
        let (xi, min) = p.minimum_on_unit_interval();
        let sampled = (0..=100_000)
            .map(|k| k as f64 / 1e5)
            .map(|x| (x, p.eval(x)))
            .fold((0.0, f64::INFINITY), |m, (x, v)| if v < m.1 { (x, v) } else { m });
        assert!(min <= sampled.1 && (xi - sampled.0).abs() < 1e-4, "{xi} {min} vs {sampled:?}");
        assert!(xi < 0.31, "{xi}");
        // Monotone: the minimum is at an end.
        assert_eq!(Polynomial::new(vec![1.0, 2.0, 3.0]).minimum_on_unit_interval(), (0.0, 1.0));
        assert_eq!(Polynomial::new(vec![1.0, -2.0]).minimum_on_unit_interval(), (1.0, -1.0));
        // A constant: its value, first at ξ = 0.
        assert_eq!(Polynomial::new(vec![2.5]).minimum_on_unit_interval(), (0.0, 2.5));
    }
}
