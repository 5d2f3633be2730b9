//! The wandering spin axis of a ball: why a spot on a ball strikes the races only now
//! and then.
//!
//! A ball in a deep-groove bearing under radial load does not spin about a fixed axis. In
//! the unloaded part of each cage revolution it is free, and friction at the cage and the
//! lands turns its spin axis; a spot on its surface then runs along another great circle
//! (Harris & Kotzalas, *Rolling Bearing Analysis*, 5th ed., on ball motions; CWRU's ball
//! faults are known to strike intermittently, Smith & Randall 2015, MSSP 64–65:100). The
//! contacts with the races lie on the ball's rolling great circle; the spot meets a race
//! only while its distance from that circle is smaller than the contact's half-width.
//!
//! The model: the spot's **latitude** `λ` (rad) relative to the rolling circle is a smooth
//! seeded random function of the cage angle `θ_c` (rad), the same cubic-B-spline process
//! as the slip ([`crate::slip`]), with rms `σ` and knots every `Δ` rad of cage angle
//! (default one cage revolution, `Δ = 2π`: the ball passes the unloaded zone once per
//! revolution), from its own stream of the seed. The spot (of width `w` across the track,
//! the profile's length) lies at `y = R_b sin λ` (m) from the rolling circle; the contact
//! band is `|y'| ≤ a`, `a` the semi-axis of the Hertz contact ellipse across the rolling
//! direction at the most loaded ball. The drop of the spot is scaled by the share of its
//! width inside the band,
//!
//! ```text
//! g(y) = |[y − w/2, y + w/2] ∩ [−a, a]| / min(w, 2a)      ∈ [0, 1]
//! h_eff = g(y) · h(s)
//! ```
//!
//! (`g = 1` while the band covers the spot or the spot the band, `0` once they part; a
//! continuous, piecewise linear function of `y`). With `σ = 0` the spot stays on the
//! rolling circle, `g = 1`, and the model is the fixed-axis model to the bit.
//!
//! The band's half-width `a` is the semi-axis across the rolling direction of the Hertz
//! contact ellipse ([`crate::contact::hertz_semi_axes`]) at Stribeck's most loaded ball,
//! `Q = 5 F_r / z`.

use std::f64::consts::PI;

use crate::error::ModelError;
use crate::slip::SplineProcess;
use bearing_kinematics::check;

/// Largest accepted rms latitude, degrees.
const MAX_RMS_DEG: f64 = 180.0;

/// The stream of the latitude's knots: the seed mixed with this constant, so that the
/// slip (knots from the seed itself) and the latitude of one run are independent.
const STREAM: u64 = 0xBA11_A815_0000_0001;

/// A seeded wandering spin axis of the balls (module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BallAxisWander {
    rms_rad: f64,
    seed: u64,
    process: SplineProcess,
}

impl BallAxisWander {
    /// A spot's latitude of rms `rms_deg` degrees for the seed `seed`, knots every cage
    /// revolution.
    ///
    /// # Errors
    /// [`ModelError::Parameter`] (`ball_axis_wander_deg`) unless finite and in
    /// `[0, 180]`.
    pub fn new(rms_deg: f64, seed: u64) -> Result<Self, ModelError> {
        let rms = check::in_range(
            "ball_axis_wander_deg",
            rms_deg,
            0.0..=MAX_RMS_DEG,
            "an rms angle in [0, 180] degrees",
        )?
        .to_radians();
        Ok(Self {
            rms_rad: rms,
            seed,
            process: SplineProcess::new(rms, seed ^ STREAM, 2.0 * PI),
        })
    }

    /// Sets the knot spacing to `revolutions` cage revolutions (default 1).
    ///
    /// # Errors
    /// [`ModelError::Parameter`] (`ball_axis_knot_spacing_rev`) unless finite and
    /// positive.
    pub fn with_knot_spacing_rev(mut self, revolutions: f64) -> Result<Self, ModelError> {
        let spacing = 2.0 * PI * check::positive("ball_axis_knot_spacing_rev", revolutions)?;
        self.process = self.process.with_spacing(spacing);
        Ok(self)
    }

    /// The rms latitude, degrees.
    pub fn rms_deg(&self) -> f64 {
        self.rms_rad.to_degrees()
    }
    /// The seed.
    pub fn seed(&self) -> u64 {
        self.seed
    }
    /// The knot spacing, cage revolutions.
    pub fn knot_spacing_rev(&self) -> f64 {
        self.process.knot_spacing() / (2.0 * PI)
    }
    /// True if the axis does not wander (the fixed-axis model).
    pub fn is_zero(&self) -> bool {
        self.rms_rad == 0.0
    }

    /// The spot's latitude `λ` (rad) and its slope `dλ/dθ_c` at cage angle
    /// `cage_angle_rad`.
    pub fn latitude_and_slope(&self, cage_angle_rad: f64) -> (f64, f64) {
        self.process.value_and_slope(cage_angle_rad)
    }
}

/// The share `g` of a spot of width `w` (m) at `y` (m) from the rolling circle that lies
/// in the contact band `|y'| ≤ a` (module docs), and `dg/dy` (1/m).
pub(crate) fn band_share(y: f64, w: f64, a: f64) -> (f64, f64) {
    let (lo, hi) = (y - 0.5 * w, y + 0.5 * w);
    let (l, h) = (lo.max(-a), hi.min(a));
    if h <= l {
        return (0.0, 0.0);
    }
    let norm = 1.0 / w.min(2.0 * a);
    // d(h − l)/dy: +1 from the spot's upper edge while it is inside the band, −1 from
    // its lower edge while inside
    let slope = f64::from(u8::from(hi < a)) - f64::from(u8::from(lo > -a));
    ((h - l) * norm, slope * norm)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::{
        elliptic_k_e, ellipticity, hertz_point_contact, hertz_semi_axes, outer_curvature, Material,
    };

    #[test]
    fn the_band_share_covers_every_overlap() {
        let (w, a) = (0.2, 0.5);
        assert_eq!(band_share(0.0, w, a), (1.0, 0.0)); // inside
        assert_eq!(band_share(0.6, w, a).0, 0.0); // its lower edge on the band's
        let (g, dg) = band_share(0.5, w, a); // half out
        assert!((g - 0.5).abs() < 1e-12 && (dg + 1.0 / w).abs() < 1e-12);
        assert_eq!(band_share(0.7, w, a), (0.0, 0.0)); // out
                                                       // a spot wider than the band: 1 while it covers the band
        assert_eq!(band_share(0.1, 2.0, 0.5).0, 1.0);
    }

    /// An outer contact of a 209-size deep-groove ball bearing (12.7 mm balls, 65 mm
    /// pitch, groove factor 0.52): the half-width through the stiffness against Harris &
    /// Kotzalas' formula with the material, `a = a* (3Q/(E'Σρ))^{1/3}`.
    #[test]
    fn the_semi_axes_through_the_stiffness_are_the_material_formulas() {
        let (d, r_o, f) = (12.7e-3, 0.5 * 65.0e-3 + 0.5 * 12.7e-3, 0.52);
        let (sum, fr) = outer_curvature(d, r_o, f);
        let steel = Material::STEEL;
        let k = hertz_point_contact(sum, fr, steel).unwrap();
        let q = 4000.0;
        let (a, b) = hertz_semi_axes(sum, fr, k, q).unwrap();
        let kappa = ellipticity(fr).unwrap();
        let (_, e2) = elliptic_k_e(1.0 - 1.0 / (kappa * kappa));
        let a_star = (2.0 * kappa * kappa * e2 / PI).cbrt();
        let b_star = (2.0 * e2 / (PI * kappa)).cbrt();
        let scale = (3.0 * q / (steel.effective_modulus_pa() * sum)).cbrt();
        assert!((a / (a_star * scale) - 1.0).abs() < 1e-9, "{a}");
        assert!((b / (b_star * scale) - 1.0).abs() < 1e-9, "{b}");
        assert!((a / b - kappa).abs() < 1e-9 * kappa);
        // of the order of a millimetre, as Harris' figures for this size of bearing
        assert!(a > 0.5e-3 && a < 5e-3, "{a}");
    }

    #[test]
    fn the_latitude_has_its_rms_and_a_zero_rms_is_none() {
        let w = BallAxisWander::new(30.0, 4).unwrap();
        let lat: Vec<f64> = (0..200_000)
            .map(|k| w.latitude_and_slope(0.01 * k as f64).0)
            .collect();
        let rms = (lat.iter().map(|v| v * v).sum::<f64>() / lat.len() as f64).sqrt();
        // 318 knots: the sample rms within 15 % of σ
        assert!((rms / 30f64.to_radians() - 1.0).abs() < 0.15, "{rms}");
        assert!(BallAxisWander::new(0.0, 4).unwrap().is_zero());
        assert!(BallAxisWander::new(-1.0, 4).is_err());
        assert!(BallAxisWander::new(f64::NAN, 4).is_err());
    }
}
