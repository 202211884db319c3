//! A shaft's spec sheet: the figures shaft makers list (mass, balance point, EI at three
//! stations, frequency in cpm, torque, bend point), computed from the model's section
//! polynomials the way the shop instruments measure them. No industry standard fixes the rigs
//! (ASTM draft F08.18 was never approved, csfa.com/technote17.php); the ones used here are the
//! common ones:
//!
//! - **Frequency:** a frequency analyser clamps the butt over [`CLAMP_LENGTH_M`] and hangs
//!   [`TIP_MASS_KG`] on the tip; it reads the first cantilever bending mode in cycles per
//!   minute. Here that mode is the lowest eigenpair of the Rayleigh beam (Euler–Bernoulli plus
//!   the sections' rotary inertia ρI, as the model's shaft; model reference sec. 4) clamped at
//!   the clamp's edge, `(EI w″)″ = ω² (ρA w − (ρI w′)′)`, with the tip mass in the shear
//!   condition `(EI w″)′ = −ω² m w`, by finite elements with Hermite cubics. Gravity's
//!   prestress on a horizontal shaft and the tip weight's own rotary inertia are left out: the
//!   notes give neither, and the analyser is calibrated to read the bending mode alone.
//! - **Torque:** the butt clamped over the same length, 1 ft·lbf at the tip, the twist in
//!   degrees (csfa.com/technote14.php; Club Scout clamps 5 in, technote17):
//!   φ = T ∫ dx / GJ(x) over the free span, J = 2I for a round tube.
//! - **Bend point:** the compression test, the ends pushed together until the shaft bows; the
//!   apex of the bow is the bend point (tutelman.com/golf/design/shaft.php; koikegolf.jp). Here
//!   that is the apex of the first buckling mode of the whole shaft, both ends pinned (free to
//!   rotate, as the ends sit in the hands or the rig's cups), measured from the tip.
//! - **EI:** the section's EI at three stations: [`EI_STATION_FROM_END_M`] from the butt and
//!   from the tip (the nearest a three-point rig with supports ±150 mm from the station reaches,
//!   golfclubsuuchi.com's 剛性分布 test) and at mid-length.
//!
//! Every figure is SI here; degrees, cpm, grams and inches belong to the CLI's table.

use model_spec::{Polynomial, Shaft};
use nalgebra::{DMatrix, DVector};
use thiserror::Error;

/// The analyser's butt clamp: 5 in, the common length (csfa.com/technote33.php;
/// tutelman.com/golf/measure/NF4_FreqFlex.php).
pub const CLAMP_LENGTH_M: f64 = 0.127;

/// The analyser's tip weight for a raw wood shaft: 205 g (tutelman.com/golf/measure/
/// NF4_FreqFlex.php; an Auditor user reports 205.7 g, clubfitter.eu).
pub const TIP_MASS_KG: f64 = 0.205;

/// The torque test's load, 1 ft·lbf: 0.3048 m (the international foot) × 4.4482216152605 N
/// (the pound-force), both exact by definition.
pub const TORQUE_TEST_NM: f64 = 0.3048 * 4.448_221_615_260_5;

/// How far the butt and tip EI stations sit from their ends: a three-point rig's supports
/// stand 150 mm either side of the station (golfclubsuuchi.com), so no nearer station can be
/// measured.
pub const EI_STATION_FROM_END_M: f64 = 0.15;

/// Elements of the default mesh. Hermite cubics converge as h⁴ in the eigenvalues: measured
/// on the four shafts, 64 elements give the frequency to about 1e-8 relative (1e-5 cpm; see
/// the tests' convergence study), far below what an analyser resolves (1 cpm in 300). Finer
/// meshes gain nothing: beyond about 128 elements rounding in the eigen solve, whose stiffness
/// matrix's condition number grows as the fourth power of the elements, outweighs the h⁴ gain.
pub const DEFAULT_ELEMENTS: usize = 64;

/// Why a spec sheet could not be computed.
#[derive(Debug, Error, PartialEq)]
pub enum SpecSheetError {
    /// The shaft does not reach beyond the EI stations (and the clamp).
    #[error(
        "a spec sheet needs a shaft longer than {min_length_m} m (the butt and tip EI stations \
         sit {EI_STATION_FROM_END_M} m from each end, beyond the {CLAMP_LENGTH_M} m clamp), got \
         {length_m} m"
    )]
    TooShort {
        /// The shaft's length (m).
        length_m: f64,
        /// The shortest length accepted (m).
        min_length_m: f64,
    },
    /// The clamp is negative or leaves no free span.
    #[error("the clamp ({clamp_length_m} m) must lie within [0, {length_m}) m, the shaft's length")]
    ClampOutsideShaft {
        /// The clamp's length (m).
        clamp_length_m: f64,
        /// The shaft's length (m).
        length_m: f64,
    },
    /// The stiffness matrix is not positive definite: EI or GJ is not positive somewhere.
    #[error("the shaft's stiffness is not positive along its length")]
    NotPositiveDefinite,
}

/// A straight beam's section data along its length L, as polynomials in ξ = x/L with x from the
/// butt: what the instruments respond to.
#[derive(Debug, Clone, PartialEq)]
pub struct BeamProfile {
    /// Length L (m).
    pub length_m: f64,
    /// Bending stiffness EI(ξ) (N·m²).
    pub bending_stiffness_nm2: Polynomial,
    /// Torsional stiffness GJ(ξ), J = 2I (N·m²).
    pub torsional_stiffness_nm2: Polynomial,
    /// Mass per length ρA(ξ) (kg/m).
    pub mass_per_length_kg_m: Polynomial,
    /// The sections' rotary inertia per length ρI(ξ) (kg·m): the Rayleigh beam's term; zero
    /// makes it the Euler–Bernoulli beam.
    pub rotary_inertia_kg_m: Polynomial,
}

impl BeamProfile {
    /// The profile of a model shaft.
    pub fn of(shaft: &Shaft) -> Self {
        let rho = Polynomial::new(vec![shaft.density]);
        let two_g = Polynomial::new(vec![2.0]).mul(&shaft.shear_modulus);
        BeamProfile {
            length_m: shaft.length,
            bending_stiffness_nm2: shaft.youngs_modulus.mul(&shaft.second_moment),
            torsional_stiffness_nm2: two_g.mul(&shaft.second_moment),
            mass_per_length_kg_m: rho.mul(&shaft.area),
            rotary_inertia_kg_m: rho.mul(&shaft.second_moment),
        }
    }

    /// Mass ∫ ρA dx (kg), exact.
    pub fn mass_kg(&self) -> f64 {
        self.length_m * moment(&self.mass_per_length_kg_m, 0)
    }

    /// Distance of the centre of mass from the butt, ∫ ρA x dx / ∫ ρA dx (m), exact.
    pub fn balance_point_m(&self) -> f64 {
        self.length_m * moment(&self.mass_per_length_kg_m, 1)
            / moment(&self.mass_per_length_kg_m, 0)
    }

    /// EI at `x_m` from the butt (N·m²).
    pub fn bending_stiffness_at(&self, x_m: f64) -> f64 {
        self.bending_stiffness_nm2.eval(x_m / self.length_m)
    }

    /// First bending frequency (Hz) with the butt clamped over `clamp_m` and a point mass
    /// `tip_mass_kg` at the tip, on `elements` equal elements of the free span (at least one).
    pub fn first_bending_frequency_hz(
        &self,
        clamp_m: f64,
        tip_mass_kg: f64,
        elements: usize,
    ) -> Result<f64, SpecSheetError> {
        self.free_span(clamp_m)?;
        let mesh = Mesh::new(clamp_m, self.length_m, elements);
        let mut k = mesh.assemble(|x, b| vec![(self.bending_stiffness_at(x), b.curvature)]);
        let mut m = mesh.assemble(|x, b| {
            let xi = x / self.length_m;
            vec![
                (self.mass_per_length_kg_m.eval(xi), b.n),
                (self.rotary_inertia_kg_m.eval(xi), b.slope),
            ]
        });
        let tip = 2 * mesh.elements;
        m[(tip, tip)] += tip_mass_kg;
        // Clamped: the clamp edge's deflection and slope are zero.
        let kept: Vec<usize> = (2..mesh.dofs()).collect();
        k = k.select_rows(&kept).select_columns(&kept);
        m = m.select_rows(&kept).select_columns(&kept);
        let (omega_squared, _) = lowest_mode(k, &m)?;
        Ok(omega_squared.sqrt() / std::f64::consts::TAU)
    }

    /// Twist (rad) under `torque_nm` at the tip with the butt clamped over `clamp_m`:
    /// T ∫ dx / GJ over the free span, by Gauss–Legendre on `elements` equal pieces (1/GJ is
    /// not a polynomial; it is smooth, so the rule converges fast).
    pub fn twist_rad(
        &self,
        torque_nm: f64,
        clamp_m: f64,
        elements: usize,
    ) -> Result<f64, SpecSheetError> {
        self.free_span(clamp_m)?;
        let mesh = Mesh::new(clamp_m, self.length_m, elements);
        let mut compliance = 0.0;
        for e in 0..mesh.elements {
            for &(s, w) in &mesh.rule {
                let x = mesh.start + (e as f64 + s) * mesh.h;
                let gj = self.torsional_stiffness_nm2.eval(x / self.length_m);
                if gj.is_nan() || gj <= 0.0 {
                    return Err(SpecSheetError::NotPositiveDefinite);
                }
                compliance += w * mesh.h / gj;
            }
        }
        Ok(torque_nm * compliance)
    }

    /// The compression test's bend point: the apex of the first buckling mode of the whole
    /// beam, both ends pinned, on `elements` equal elements (at least one).
    pub fn bend_point(&self, elements: usize) -> Result<BendPoint, SpecSheetError> {
        let mesh = Mesh::new(0.0, self.length_m, elements);
        let k = mesh.assemble(|x, b| vec![(self.bending_stiffness_at(x), b.curvature)]);
        // The axial load's geometric stiffness: P ∫ w′² dx is the work of the ends' approach.
        let g = mesh.assemble(|_, b| vec![(1.0, b.slope)]);
        // Pinned: both ends' deflections are zero, their slopes free.
        let last = mesh.dofs() - 2;
        let kept: Vec<usize> = (1..mesh.dofs()).filter(|&i| i != last).collect();
        let (load, reduced) = lowest_mode(
            k.select_rows(&kept).select_columns(&kept),
            &g.select_rows(&kept).select_columns(&kept),
        )?;
        let mut mode = DVector::zeros(mesh.dofs());
        for (&i, &v) in kept.iter().zip(reduced.iter()) {
            mode[i] = v;
        }
        let apex = mesh.apex(&mode);
        Ok(BendPoint { from_butt_m: apex, critical_load_n: load })
    }

    fn free_span(&self, clamp_m: f64) -> Result<(), SpecSheetError> {
        if (0.0..self.length_m).contains(&clamp_m) {
            Ok(())
        } else {
            Err(SpecSheetError::ClampOutsideShaft {
                clamp_length_m: clamp_m,
                length_m: self.length_m,
            })
        }
    }
}

/// Where the compressed shaft bows most, and the load that buckles it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BendPoint {
    /// The apex's distance from the butt (m).
    pub from_butt_m: f64,
    /// The Euler buckling load of the pinned shaft (N).
    pub critical_load_n: f64,
}

/// The spec sheet's figures, SI.
#[derive(Debug, Clone, PartialEq)]
pub struct SpecSheet {
    /// Length (m).
    pub length_m: f64,
    /// Mass (kg).
    pub mass_kg: f64,
    /// Balance point, from the butt (m).
    pub balance_point_m: f64,
    /// The EI stations, from the butt (m): butt, mid, tip.
    pub ei_stations_m: [f64; 3],
    /// EI at the stations (N·m²).
    pub ei_nm2: [f64; 3],
    /// The frequency analyser's clamp, also the torque test's (m).
    pub clamp_length_m: f64,
    /// The analyser's tip mass (kg).
    pub tip_mass_kg: f64,
    /// First bending frequency on the analyser (Hz).
    pub frequency_hz: f64,
    /// The torque test's load (N·m).
    pub torque_test_nm: f64,
    /// The twist under it over the free span (rad).
    pub twist_rad: f64,
    /// The compression test's bend point.
    pub bend_point: BendPoint,
}

/// The spec sheet of `shaft` on the common rigs ([`CLAMP_LENGTH_M`], [`TIP_MASS_KG`],
/// [`TORQUE_TEST_NM`]) with [`DEFAULT_ELEMENTS`].
pub fn spec_sheet(shaft: &Shaft) -> Result<SpecSheet, SpecSheetError> {
    let profile = BeamProfile::of(shaft);
    let length = profile.length_m;
    let min_length_m = 2.0 * EI_STATION_FROM_END_M;
    if length <= min_length_m {
        return Err(SpecSheetError::TooShort { length_m: length, min_length_m });
    }
    let ei_stations_m = [EI_STATION_FROM_END_M, 0.5 * length, length - EI_STATION_FROM_END_M];
    Ok(SpecSheet {
        length_m: length,
        mass_kg: profile.mass_kg(),
        balance_point_m: profile.balance_point_m(),
        ei_stations_m,
        ei_nm2: ei_stations_m.map(|x| profile.bending_stiffness_at(x)),
        clamp_length_m: CLAMP_LENGTH_M,
        tip_mass_kg: TIP_MASS_KG,
        frequency_hz: profile.first_bending_frequency_hz(
            CLAMP_LENGTH_M,
            TIP_MASS_KG,
            DEFAULT_ELEMENTS,
        )?,
        torque_test_nm: TORQUE_TEST_NM,
        twist_rad: profile.twist_rad(TORQUE_TEST_NM, CLAMP_LENGTH_M, DEFAULT_ELEMENTS)?,
        bend_point: profile.bend_point(DEFAULT_ELEMENTS)?,
    })
}

/// ∫₀¹ p(ξ) ξᵏ dξ, exact.
fn moment(p: &Polynomial, k: usize) -> f64 {
    p.coefficients.iter().enumerate().map(|(i, c)| c / (i + k + 1) as f64).sum()
}

/// Equal Hermite-cubic elements on [start, end]; node j carries the deflection (DOF 2j) and
/// the slope (2j + 1).
struct Mesh {
    start: f64,
    h: f64,
    elements: usize,
    /// Gauss–Legendre nodes and weights on [0, 1].
    rule: Vec<(f64, f64)>,
}

impl Mesh {
    /// Twelve points integrate a product of degree 23 exactly: the element integrands are EI,
    /// ρA or ρI (degree 12 for 6th-order E·I) times shape-function products of degree ≤ 6, and
    /// a file may hold a few more coefficients than seven.
    const POINTS: usize = 12;

    fn new(start: f64, end: f64, elements: usize) -> Self {
        let elements = elements.max(1);
        Mesh {
            start,
            h: (end - start) / elements as f64,
            elements,
            rule: gauss_legendre(Self::POINTS),
        }
    }

    fn dofs(&self) -> usize {
        2 * (self.elements + 1)
    }

    /// The global matrix ∑ₑ ∫ Σ c v vᵀ dx over the pairs (c, v) the integrand gives at x from
    /// the element's shape functions there (a section property and a row of shapes).
    fn assemble(&self, integrand: impl Fn(f64, &Shapes) -> Vec<(f64, [f64; 4])>) -> DMatrix<f64> {
        let mut global = DMatrix::zeros(self.dofs(), self.dofs());
        for e in 0..self.elements {
            for &(s, w) in &self.rule {
                let x = self.start + (e as f64 + s) * self.h;
                for (c, v) in integrand(x, &Shapes::at(s, self.h)) {
                    for (i, a) in v.iter().enumerate() {
                        for (j, b) in v.iter().enumerate() {
                            global[(2 * e + i, 2 * e + j)] += w * self.h * c * a * b;
                        }
                    }
                }
            }
        }
        global
    }

    /// Where |w| is largest, from the start (m): at a node or where the element's cubic has a
    /// zero slope.
    fn apex(&self, mode: &DVector<f64>) -> f64 {
        let mut best = (self.start, 0.0f64);
        for e in 0..self.elements {
            let dofs = [mode[2 * e], mode[2 * e + 1], mode[2 * e + 2], mode[2 * e + 3]];
            let value = |s: f64| -> f64 {
                Shapes::at(s, self.h).n.iter().zip(dofs).map(|(n, d)| n * d).sum()
            };
            // w′(s) = a s² + b s + c from the shape functions' slopes.
            let slope: [f64; 3] = {
                let [w0, t0, w1, t1] = dofs;
                let h = self.h;
                [
                    6.0 * w0 + 3.0 * h * t0 - 6.0 * w1 + 3.0 * h * t1,
                    -6.0 * w0 - 4.0 * h * t0 + 6.0 * w1 - 2.0 * h * t1,
                    h * t0,
                ]
            };
            let candidates = quadratic_roots(slope).into_iter().filter(|s| (0.0..=1.0).contains(s));
            for s in candidates.chain([0.0, 1.0]) {
                let w = value(s).abs();
                if w > best.1 {
                    best = (self.start + (e as f64 + s) * self.h, w);
                }
            }
        }
        best.0
    }
}

/// Real roots of a s² + b s + c.
fn quadratic_roots([a, b, c]: [f64; 3]) -> Vec<f64> {
    if a == 0.0 {
        return if b == 0.0 { Vec::new() } else { vec![-c / b] };
    }
    let discriminant = b * b - 4.0 * a * c;
    if discriminant < 0.0 {
        return Vec::new();
    }
    // The root of the larger magnitude first, then the other from the product c/a, without
    // cancellation.
    let q = -0.5 * (b + b.signum() * discriminant.sqrt());
    if q == 0.0 { vec![0.0] } else { vec![q / a, c / q] }
}

/// The Hermite cubics of an element of length h at s ∈ [0, 1], and their x-derivatives.
struct Shapes {
    n: [f64; 4],
    slope: [f64; 4],
    curvature: [f64; 4],
}

impl Shapes {
    fn at(s: f64, h: f64) -> Self {
        let s2 = s * s;
        let s3 = s2 * s;
        Shapes {
            n: [
                1.0 - 3.0 * s2 + 2.0 * s3,
                h * (s - 2.0 * s2 + s3),
                3.0 * s2 - 2.0 * s3,
                h * (s3 - s2),
            ],
            slope: [
                (6.0 * s2 - 6.0 * s) / h,
                1.0 - 4.0 * s + 3.0 * s2,
                (6.0 * s - 6.0 * s2) / h,
                3.0 * s2 - 2.0 * s,
            ],
            curvature: [
                (12.0 * s - 6.0) / (h * h),
                (6.0 * s - 4.0) / h,
                (6.0 - 12.0 * s) / (h * h),
                (6.0 * s - 2.0) / h,
            ],
        }
    }
}

/// The lowest λ of K v = λ B v (K positive definite, B positive semidefinite) and its v. Reduced
/// by K's Cholesky factor to the symmetric C = L⁻¹ B L⁻ᵀ, whose largest eigenvalue is 1/λ:
/// the dominant eigenvalue is the one a symmetric solver gets to working precision, whatever
/// the mesh does to K's condition number.
fn lowest_mode(k: DMatrix<f64>, b: &DMatrix<f64>) -> Result<(f64, DVector<f64>), SpecSheetError> {
    let l = k.cholesky().ok_or(SpecSheetError::NotPositiveDefinite)?.unpack();
    let half = l.solve_lower_triangular(b).ok_or(SpecSheetError::NotPositiveDefinite)?;
    let c =
        l.solve_lower_triangular(&half.transpose()).ok_or(SpecSheetError::NotPositiveDefinite)?;
    let c = 0.5 * (&c + c.transpose());
    let eigen = c.symmetric_eigen();
    let (top, mu) = eigen
        .eigenvalues
        .iter()
        .enumerate()
        .fold((0, f64::NEG_INFINITY), |best, (i, &v)| if v > best.1 { (i, v) } else { best });
    if mu.is_nan() || mu <= 0.0 {
        return Err(SpecSheetError::NotPositiveDefinite);
    }
    let v = l
        .tr_solve_lower_triangular(&eigen.eigenvectors.column(top).into_owned())
        .ok_or(SpecSheetError::NotPositiveDefinite)?;
    Ok((1.0 / mu, v))
}

/// The n-point Gauss–Legendre rule on [0, 1]: Newton's method on the Legendre polynomial from
/// the three-term recurrence, started at Tricomi's estimate cos(π(i + 3/4)/(n + 1/2))
/// (Numerical Recipes, 3rd ed., sec. 4.6.1, `gauleg`).
fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    (0..n)
        .map(|i| {
            let mut z = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            let mut derivative = 0.0;
            for _ in 0..100 {
                let (mut p, mut previous) = (1.0, 0.0);
                for j in 0..n {
                    let j = j as f64;
                    (p, previous) = (((2.0 * j + 1.0) * z * p - j * previous) / (j + 1.0), p);
                }
                derivative = n as f64 * (z * p - previous) / (z * z - 1.0);
                let step = p / derivative;
                z -= step;
                if step.abs() < 1e-15 {
                    break;
                }
            }
            (0.5 * (1.0 - z), 1.0 / ((1.0 - z * z) * derivative * derivative))
        })
        .collect()
}
