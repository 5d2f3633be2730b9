//! Seeded random slip of the rolling elements: a smooth, deterministic fluctuation of the
//! cage speed about its kinematic value.
//!
//! Real cages do not follow the pure-rolling kinematics exactly: the ball-pass intervals
//! vary randomly by 1–2 % (Randall & Antoni 2011, MSSP 25:485, §2.2), which smears the
//! higher fault harmonics. The model's cage speed is `ω_c = κ ω_s (1 + ε)` (see
//! [`crate::speed`]), with the slip fraction `ε` a function of the kinematic cage angle
//! `Θ = κ θ_s` (rad), so that it is stationary per cage revolution whatever the speed
//! profile, and deterministic for a seed:
//!
//! * knots every `Δ` rad of `Θ` (default `Δ = π`, half a cage revolution; about 4.5 ball
//!   passes for 9 balls), knot `k` at `Θ_k = k Δ`;
//! * knot values `v_k = s u_k` with `u_k` uniform on `[−√3, √3]` (unit variance) from the
//!   SplitMix64 hash of `(seed, k)`: any knot is computed on its own, so the process needs
//!   no table, covers any run length and gives the same value on any thread;
//! * `ε(Θ) = Σ_{j=0}^{3} v_{k−1+j} b_j(u)`, the uniform cubic B-spline (`k = ⌊Θ/Δ⌋`,
//!   `u = Θ/Δ − k`, `b_0 = (1−u)³/6`, `b_1 = (3u³ − 6u² + 4)/6`, `b_2 = (−3u³ + 3u² + 3u + 1)/6`,
//!   `b_3 = u³/6`): twice continuously differentiable, so the adaptive integrator sees a
//!   smooth right-hand side;
//! * `s = σ / √(151/315)`: `151/315 = ∫₀¹ Σ_j b_j(u)² du` is the variance of the spline of
//!   unit-variance knots averaged over a knot interval, so `ε` has zero mean and rms `σ`
//!   (the local variance varies by ±4 % within an interval: `Σ_j b_j² ∈ [0.46, 0.5]`), and
//!   `|ε| <= √3 s = 2.50 σ`.
//!
//! The ball-pass intervals then vary by about `σ` (the slip is nearly constant over one
//! interval and independent over a few knots), and the `h`-th harmonic of a fault
//! frequency `f` spreads with an rms width `h f σ` (the second moment of a phase-modulated
//! line is the mean square of its instantaneous frequency deviation).
//!
//! ```
//! use bearing_model::Slip;
//! let s = Slip::new(0.01, 7).unwrap();
//! let e: Vec<f64> = (0..20_000).map(|k| s.fraction_at(0.01 * k as f64)).collect();
//! let rms = (e.iter().map(|v| v * v).sum::<f64>() / e.len() as f64).sqrt();
//! assert!((rms / 0.01 - 1.0).abs() < 0.3); // 64 knots: the sample rms is near σ
//! assert_eq!(s.fraction_at(3.7), Slip::new(0.01, 7).unwrap().fraction_at(3.7));
//! ```

use std::f64::consts::PI;

use crate::error::ModelError;
use bearing_kinematics::check;

/// `∫₀¹ Σ_j b_j(u)² du` of the uniform cubic B-spline.
const SPLINE_VARIANCE: f64 = 151.0 / 315.0;

/// Largest accepted rms slip fraction (literature: 0.01–0.02).
const MAX_RMS: f64 = 0.1;

/// A seeded smooth slip process (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Slip {
    rms: f64,
    seed: u64,
    process: SplineProcess,
}

impl Slip {
    /// Slip of rms `rms_fraction` (0.01 = 1 %) for the seed `seed`, knots every half cage
    /// revolution.
    ///
    /// # Errors
    /// [`ModelError::Parameter`] (`slip_rms_fraction`) unless finite and in `[0, 0.1]`.
    pub fn new(rms_fraction: f64, seed: u64) -> Result<Self, ModelError> {
        let rms = check::in_range(
            "slip_rms_fraction",
            rms_fraction,
            0.0..=MAX_RMS,
            "a fraction in [0, 0.1] (0.01 = 1 %)",
        )?;
        Ok(Self {
            rms,
            seed,
            process: SplineProcess::new(rms, seed, PI),
        })
    }

    /// Sets the knot spacing to `revolutions` cage revolutions (default 0.5).
    ///
    /// # Errors
    /// [`ModelError::Parameter`] (`slip_knot_spacing_rev`) unless finite and positive.
    pub fn with_knot_spacing_rev(mut self, revolutions: f64) -> Result<Self, ModelError> {
        let spacing = 2.0 * PI * check::positive("slip_knot_spacing_rev", revolutions)?;
        self.process = self.process.with_spacing(spacing);
        Ok(self)
    }

    /// The rms slip fraction `σ`.
    pub fn rms_fraction(&self) -> f64 {
        self.rms
    }
    /// The seed.
    pub fn seed(&self) -> u64 {
        self.seed
    }
    /// The knot spacing, cage revolutions.
    pub fn knot_spacing_rev(&self) -> f64 {
        self.process.knot_spacing / (2.0 * PI)
    }
    /// True if the slip is zero (the model then takes the slip-free path).
    pub fn is_zero(&self) -> bool {
        self.rms == 0.0
    }

    /// Slip fraction `ε(Θ)` at the kinematic cage angle `cage_angle_rad` (module docs).
    #[inline]
    pub fn fraction_at(&self, cage_angle_rad: f64) -> f64 {
        self.process.value(cage_angle_rad)
    }

    /// Its slope `dε/dΘ`, 1/rad.
    pub fn fraction_slope(&self, cage_angle_rad: f64) -> f64 {
        self.process.slope(cage_angle_rad)
    }

    /// [`Self::fraction_at`] and [`Self::fraction_slope`] at one angle, the knot values
    /// drawn once (the same numbers to the bit as the two calls).
    #[inline]
    pub(crate) fn fraction_and_slope(&self, cage_angle_rad: f64) -> (f64, f64) {
        self.process.value_and_slope(cage_angle_rad)
    }
}

/// The seeded smooth process of the module docs: a uniform cubic B-spline of the cage
/// angle through knots every `Δ` rad, the knot values `s u_k` from the SplitMix64 hash of
/// `(seed, k)`, scaled so that the process has rms `σ` (`s = σ/√(151/315)`). The slip and
/// the balls' wandering spin axis ([`crate::axis_wander`]) are two of them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct SplineProcess {
    seed: u64,
    knot_spacing: f64,
    inv_spacing: f64,
    scale: f64,
}

impl SplineProcess {
    /// The process of rms `rms` for `seed`, knots every `spacing_rad`.
    pub(crate) fn new(rms: f64, seed: u64, spacing_rad: f64) -> Self {
        Self {
            seed,
            knot_spacing: spacing_rad,
            inv_spacing: 1.0 / spacing_rad,
            scale: rms / SPLINE_VARIANCE.sqrt(),
        }
    }

    /// The same process with knots every `spacing_rad`.
    pub(crate) fn with_spacing(self, spacing_rad: f64) -> Self {
        Self {
            knot_spacing: spacing_rad,
            inv_spacing: 1.0 / spacing_rad,
            ..self
        }
    }

    /// The knot spacing, rad.
    pub(crate) fn knot_spacing(&self) -> f64 {
        self.knot_spacing
    }

    /// The value at `theta` (rad).
    #[inline]
    pub(crate) fn value(&self, theta: f64) -> f64 {
        let (k, u) = self.knot(theta);
        spline_value(u, self.values(k))
    }

    /// The slope per radian at `theta`.
    pub(crate) fn slope(&self, theta: f64) -> f64 {
        let (k, u) = self.knot(theta);
        spline_slope(u, self.values(k)) * self.inv_spacing
    }

    /// [`Self::value`] and [`Self::slope`] at one angle, the knot values drawn once.
    #[inline]
    pub(crate) fn value_and_slope(&self, theta: f64) -> (f64, f64) {
        let (k, u) = self.knot(theta);
        let v = self.values(k);
        (spline_value(u, v), spline_slope(u, v) * self.inv_spacing)
    }

    /// Knot index `⌊Θ/Δ⌋` and the position `u ∈ [0, 1)` within its interval.
    #[inline]
    fn knot(&self, theta: f64) -> (i64, f64) {
        let x = theta * self.inv_spacing;
        let k = x.floor();
        (k as i64, x - k)
    }

    /// The four knot values `v_{k−1} … v_{k+2}`.
    #[inline]
    fn values(&self, k: i64) -> [f64; 4] {
        let v = |j: i64| self.scale * unit_uniform(self.seed, j);
        [v(k - 1), v(k), v(k + 1), v(k + 2)]
    }
}

/// The uniform cubic B-spline through the knot values `v_{k−1} … v_{k+2}` at `u ∈ [0, 1)`
/// (module docs).
#[inline(always)]
fn spline_value(u: f64, v: [f64; 4]) -> f64 {
    let u2 = u * u;
    let u3 = u2 * u;
    let w = 1.0 - u;
    let b = [
        w * w * w,
        3.0 * u3 - 6.0 * u2 + 4.0,
        -3.0 * u3 + 3.0 * u2 + 3.0 * u + 1.0,
        u3,
    ];
    (v[0] * b[0] + v[1] * b[1] + v[2] * b[2] + v[3] * b[3]) / 6.0
}

/// Its derivative in `u` (multiply by `1/Δ` for the slope per radian).
#[inline(always)]
fn spline_slope(u: f64, v: [f64; 4]) -> f64 {
    let w = 1.0 - u;
    let b = [
        -3.0 * w * w,
        9.0 * u * u - 12.0 * u,
        -9.0 * u * u + 6.0 * u + 3.0,
        3.0 * u * u,
    ];
    (v[0] * b[0] + v[1] * b[1] + v[2] * b[2] + v[3] * b[3]) / 6.0
}

/// A value uniform on `[−√3, √3]` (zero mean, unit variance) from the SplitMix64 hash of
/// `(seed, index)` (Steele, Lea & Flood 2014; the finaliser of `java.util.SplittableRandom`).
#[inline]
fn unit_uniform(seed: u64, index: i64) -> f64 {
    let z = crate::seed::splitmix64(seed, index as u64);
    let u = (z >> 11) as f64 * (1.0 / (1u64 << 53) as f64); // [0, 1)
    3f64.sqrt() * (2.0 * u - 1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spline_variance_constant_is_the_integral_of_the_squared_basis() {
        // midpoint rule of Σ b_j(u)² over [0, 1] against 151/315
        let n = 100_000;
        let mut acc = 0.0;
        for i in 0..n {
            let u = (i as f64 + 0.5) / n as f64;
            let w = 1.0 - u;
            let b = [
                w * w * w,
                3.0 * u.powi(3) - 6.0 * u * u + 4.0,
                -3.0 * u.powi(3) + 3.0 * u * u + 3.0 * u + 1.0,
                u.powi(3),
            ];
            acc += b.iter().map(|v| (v / 6.0).powi(2)).sum::<f64>();
        }
        assert!((acc / n as f64 - SPLINE_VARIANCE).abs() < 1e-9);
    }

    #[test]
    fn process_statistics_smoothness_and_determinism() {
        let s = Slip::new(0.02, 12345).unwrap();
        // statistics over 4000 knots: mean ≈ 0, rms ≈ σ (standard error ≈ σ/√(4000/2))
        let n = 400_000;
        let (mut m1, mut m2, mut peak) = (0.0, 0.0, 0.0f64);
        for i in 0..n {
            let e = s.fraction_at(-2000.0 * PI + 4000.0 * PI * i as f64 / n as f64);
            m1 += e;
            m2 += e * e;
            peak = peak.max(e.abs());
        }
        let (mean, rms) = (m1 / n as f64, (m2 / n as f64).sqrt());
        assert!(mean.abs() < 0.1 * 0.02, "mean {mean}");
        assert!((rms / 0.02 - 1.0).abs() < 0.05, "rms {rms}");
        assert!(peak <= 3f64.sqrt() * s.process.scale + 1e-15);
        // continuity of ε and ε' across a knot, and the slope against a central difference
        let knot = 7.0 * PI;
        for f in [Slip::fraction_at, Slip::fraction_slope] {
            assert!((f(&s, knot - 1e-12) - f(&s, knot + 1e-12)).abs() < 1e-9);
        }
        for th in [-3.3, 0.2, 5.0, 1e4] {
            let fd = (s.fraction_at(th + 1e-6) - s.fraction_at(th - 1e-6)) / 2e-6;
            assert!(
                (fd - s.fraction_slope(th)).abs() < 1e-7,
                "{fd} vs {}",
                s.fraction_slope(th)
            );
        }
        // the same seed gives the same bits, another seed other values
        let t = Slip::new(0.02, 12345).unwrap();
        let u = Slip::new(0.02, 12346).unwrap();
        assert_eq!(s.fraction_at(11.1).to_bits(), t.fraction_at(11.1).to_bits());
        assert!(s.fraction_at(11.1) != u.fraction_at(11.1));
        assert!(Slip::new(0.2, 0).is_err() && Slip::new(f64::NAN, 0).is_err());
        assert!(s.with_knot_spacing_rev(0.0).is_err());
    }
}
