//! The classical fourth-order Runge–Kutta method, fixed step: an independent, textbook reference
//! against which the adaptive solver can be checked, and the ball flight's integrator.

/// One step of classical RK4 from (t, y) with step h: four right-hand-side evaluations, global
/// error O(h⁴).
pub fn rk4_step<const N: usize, E, F>(
    rhs: &mut F,
    t: f64,
    y: &[f64; N],
    h: f64,
) -> Result<[f64; N], E>
where
    F: FnMut(f64, &[f64; N], &mut [f64; N]) -> Result<(), E>,
{
    let mut k1 = [0.0; N];
    rhs(t, y, &mut k1)?;
    rk4_step_from(rhs, t, y, &k1, h)
}

/// [`rk4_step`] given the first stage `k1`, the derivative at (t, y): three right-hand-side
/// evaluations, for a caller that already has it (from the end of the previous step, whose
/// state this step starts from).
pub fn rk4_step_from<const N: usize, E, F>(
    rhs: &mut F,
    t: f64,
    y: &[f64; N],
    k1: &[f64; N],
    h: f64,
) -> Result<[f64; N], E>
where
    F: FnMut(f64, &[f64; N], &mut [f64; N]) -> Result<(), E>,
{
    let mut k2 = [0.0; N];
    let mut k3 = [0.0; N];
    let mut k4 = [0.0; N];
    let y2: [f64; N] = std::array::from_fn(|i| y[i] + 0.5 * h * k1[i]);
    rhs(t + 0.5 * h, &y2, &mut k2)?;
    let y3: [f64; N] = std::array::from_fn(|i| y[i] + 0.5 * h * k2[i]);
    rhs(t + 0.5 * h, &y3, &mut k3)?;
    let y4: [f64; N] = std::array::from_fn(|i| y[i] + h * k3[i]);
    rhs(t + h, &y4, &mut k4)?;
    Ok(std::array::from_fn(|i| y[i] + h / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i])))
}
