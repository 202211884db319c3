//! Deterministic pseudo-random samples without a dependency.

/// Knuth's MMIX linear congruential generator: the same states on every run and platform.
#[derive(Debug, Clone)]
pub struct Lcg(pub u64);

impl Lcg {
    /// Uniform in [−1, 1).
    #[allow(
        clippy::should_implement_trait,
        reason = "an endless stream of samples, not an iterator of options"
    )]
    pub fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }

    /// `n` samples uniform in [−scale, scale).
    pub fn vec(&mut self, n: usize, scale: f64) -> Vec<f64> {
        (0..n).map(|_| scale * self.next()).collect()
    }
}

/// A random state of a golfer with four joints and then a flexible shaft: joints anywhere and
/// fast, deformations of a realistic size (tip deflections of centimetres).
pub fn golfer_state<const N: usize>(rng: &mut rand::rngs::StdRng) -> ([f64; N], [f64; N]) {
    use rand::Rng;
    let mut q = [0.0; N];
    let mut u = [0.0; N];
    for i in 0..N {
        let (amp, rate) = if i < 4 { (3.2, 20.0) } else { (0.02, 1.0) };
        q[i] = rng.random_range(-amp..amp);
        u[i] = rng.random_range(-rate..rate);
    }
    (q, u)
}
