//! The stretch condensed quasi-statically on a swing: the setting, and the states a caller sees
//! with the stretch and its rate filled in.

use generated::Club;

use super::{Method, Swing, condensed_options, flexible_options, split};
use crate::dynamics::{DynamicsError, QuasiStaticStretch};
use crate::muscle::Timing;

impl<S: Club<N>, const N: usize, const M: usize> Swing<S, N, M> {
    /// Condenses the shaft's stretch quasi-statically ([`QuasiStaticStretch`], the model's
    /// `"axial": "quasi_static"`) and flies every swing with Dormand–Prince, which the stretch's
    /// mode no longer bounds, the swing a user reads to [`condensed_options`]; or integrates
    /// the stretch again with the flexible shaft's methods and [`flexible_options`]. A club
    /// without a stretch coordinate is left as it is.
    pub fn with_quasi_static_stretch(mut self, on: bool) -> Self {
        let coordinates = self.simulator().coordinates();
        let Some(index) = coordinates.iter().position(|c| c.starts_with("shaft_stretch")) else {
            return self;
        };
        self.quasi_static =
            on.then(|| QuasiStaticStretch { index, stiffness: self.stiffness.k[index][index] });
        if on {
            self.with_method(Method::DormandPrince).with_options(condensed_options())
        } else {
            self.method = Method::AdditiveRungeKutta;
            self.search_method = Method::RosenbrockW;
            self.with_options(flexible_options())
        }
    }

    /// (q, q̇) with the quasi-static stretch filled in and its rate left at zero (unchanged when
    /// the stretch is integrated): enough for what depends on the positions alone, such as the
    /// impact plane's crossing, which is tested at every step.
    pub(super) fn stretched(
        &self,
        timings: &[Timing],
        t: f64,
        y: &[f64; M],
    ) -> ([f64; N], [f64; N]) {
        let (mut q, u) = split::<N, M>(y);
        if let Some(qs) = self.quasi_static
            && let Ok((s, _)) = self.stretch(&qs, timings, t, &q, &u)
        {
            q[qs.index] = s;
        }
        (q, u)
    }

    /// (q, q̇) with the quasi-static stretch and its rate filled in (unchanged when the stretch
    /// is integrated). The rate is a central difference of the stretch along the flow, over
    /// ±10 µs: the stretch follows the torques' ramps of milliseconds, so the difference errs
    /// about 1e-6 relative.
    pub(super) fn completed(
        &self,
        timings: &[Timing],
        t: f64,
        y: &[f64; M],
    ) -> ([f64; N], [f64; N]) {
        let (mut q, mut u) = split::<N, M>(y);
        let Some(qs) = self.quasi_static else { return (q, u) };
        let Ok((s, qdd)) = self.stretch(&qs, timings, t, &q, &u) else { return (q, u) };
        let h = 1e-5;
        let shifted = |sign: f64| {
            let q: [f64; N] = std::array::from_fn(|i| q[i] + sign * h * u[i]);
            let u: [f64; N] = std::array::from_fn(|i| u[i] + sign * h * qdd[i]);
            self.stretch(&qs, timings, t + sign * h, &q, &u).map(|(s, _)| s)
        };
        if let (Ok(plus), Ok(minus)) = (shifted(1.0), shifted(-1.0)) {
            u[qs.index] = (plus - minus) / (2.0 * h);
        }
        q[qs.index] = s;
        (q, u)
    }

    /// The quasi-static stretch and q̈ at (t, q, q̇).
    fn stretch(
        &self,
        qs: &QuasiStaticStretch,
        timings: &[Timing],
        t: f64,
        q: &[f64; N],
        u: &[f64; N],
    ) -> Result<(f64, [f64; N]), DynamicsError> {
        qs.accelerations(&self.dynamics.model, q, u, &self.torques(timings, t, u))
    }
}
