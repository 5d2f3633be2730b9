//! The validated geometry of a radial ball bearing, in SI units.
//!
//! Ball diameter `D`, pitch diameter `d_m`, `z` balls, contact angle `α`, diametral
//! clearance `P_d` (Harris' `P_d`, the total radial play of the inner ring, what ISO calls
//! radial internal clearance) and groove curvature factors `f_i`, `f_o` (groove radius /
//! ball diameter). With `γ = D cos α / d_m`, the raceway (groove-bottom) radii are
//!
//! `R_i = (d_m − D)/2 − P_d/4`, `R_o = (d_m + D)/2 + P_d/4`:
//!
//! the clearance is split evenly so the pitch circle stays half-way between the races;
//! along any ball line the radial gap with the inner ring centred is `R_o − R_i − D = P_d/2`.
//! A negative `P_d` is an interference (preload), allowed down to
//! [`Geometry::MAX_PRELOAD_FRACTION`]` · D`.
//!
//! ```
//! use bearing_kinematics::Geometry;
//! // the CWRU drive-end SKF 6205-2RS JEM, from CWRU's inch figures
//! let g = Geometry::from_inches(9, 0.3126, 1.537).unwrap();
//! assert!((g.fault_multiples().bpfo - 3.5848).abs() < 1e-4);
//! let g = g.with_diametral_clearance_m(10e-6).unwrap();
//! assert!((g.outer_raceway_radius_m() - g.inner_raceway_radius_m() - g.ball_diameter_m() - 5e-6).abs() < 1e-15);
//! ```

use crate::check::{self, ParameterError};
use crate::frequencies::FaultFrequencies;
use core::f64::consts::PI;

/// Metres per inch (exact, by definition).
pub const METRES_PER_INCH: f64 = 0.0254;

/// Validated geometry of a radial deep-groove ball bearing (SI units).
///
/// Built with [`Geometry::new`] (metres), [`Geometry::from_mm`] or
/// [`Geometry::from_inches`], then refined with the validated `with_*` setters. Defaults:
/// `α = 0`, `P_d = 0`, `f_i = f_o = 0.52` (a typical deep-groove conformity, Harris &
/// Kotzalas, *Rolling Bearing Analysis*, ch. 2).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(try_from = "Dimensions", into = "Dimensions"))]
pub struct Geometry {
    d: Dimensions,
}

/// The fields of a [`Geometry`] as plain data: what it stores once validated, and what
/// it (de)serialises as, through the validating constructors.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
struct Dimensions {
    n_balls: usize,
    ball_diameter_m: f64,
    pitch_diameter_m: f64,
    contact_angle_rad: f64,
    diametral_clearance_m: f64,
    inner_groove_factor: f64,
    outer_groove_factor: f64,
}

impl Geometry {
    /// Largest allowed interference, as a fraction of the ball diameter (`P_d >= −0.001 D`):
    /// beyond it the small-deflection Hertz theory of the contacts no longer applies.
    pub const MAX_PRELOAD_FRACTION: f64 = 1e-3;
    /// Default groove curvature factor of both races.
    pub const DEFAULT_GROOVE_FACTOR: f64 = 0.52;

    /// Validates and builds a geometry from `z` balls of diameter `D` on pitch diameter
    /// `d_m` (metres); `α = 0`, `P_d = 0`, `f_i = f_o = 0.52`.
    ///
    /// # Errors
    /// [`ParameterError`] naming the parameter for: non-finite or non-positive diameters,
    /// `d_m <= D`, fewer than 2 balls or balls that overlap on the pitch circle
    /// (`d_m sin(π/z) < D`).
    pub fn new(
        n_balls: usize,
        ball_diameter_m: f64,
        pitch_diameter_m: f64,
    ) -> Result<Self, ParameterError> {
        let d = check::positive("ball_diameter_m", ball_diameter_m)?;
        let dm = check::positive("pitch_diameter_m", pitch_diameter_m)?;
        if dm <= d {
            return Err(ParameterError::new(
                "pitch_diameter_m",
                dm,
                "must be larger than the ball diameter",
            ));
        }
        if n_balls < 2 || dm * (PI / n_balls as f64).sin() < d {
            return Err(ParameterError::new(
                "n_balls",
                n_balls as f64,
                "need at least 2 balls that fit round the pitch circle (d_m sin(pi/z) >= D)",
            ));
        }
        Ok(Self {
            d: Dimensions {
                n_balls,
                ball_diameter_m: d,
                pitch_diameter_m: dm,
                contact_angle_rad: 0.0,
                diametral_clearance_m: 0.0,
                inner_groove_factor: Self::DEFAULT_GROOVE_FACTOR,
                outer_groove_factor: Self::DEFAULT_GROOVE_FACTOR,
            },
        })
    }

    /// [`Geometry::new`] with the diameters in millimetres.
    ///
    /// # Errors
    /// As [`Geometry::new`].
    pub fn from_mm(
        n_balls: usize,
        ball_diameter_mm: f64,
        pitch_diameter_mm: f64,
    ) -> Result<Self, ParameterError> {
        check::positive("ball_diameter_mm", ball_diameter_mm)?;
        check::positive("pitch_diameter_mm", pitch_diameter_mm)?;
        Self::new(n_balls, ball_diameter_mm * 1e-3, pitch_diameter_mm * 1e-3)
    }

    /// [`Geometry::new`] with the diameters in inches (as CWRU and US catalogues give them).
    ///
    /// # Errors
    /// As [`Geometry::new`].
    pub fn from_inches(
        n_balls: usize,
        ball_diameter_in: f64,
        pitch_diameter_in: f64,
    ) -> Result<Self, ParameterError> {
        check::positive("ball_diameter_in", ball_diameter_in)?;
        check::positive("pitch_diameter_in", pitch_diameter_in)?;
        Self::new(
            n_balls,
            ball_diameter_in * METRES_PER_INCH,
            pitch_diameter_in * METRES_PER_INCH,
        )
    }

    /// Sets the contact angle `α`, rad.
    ///
    /// # Errors
    /// [`ParameterError`] unless `α ∈ [0, π/2)`.
    pub fn with_contact_angle_rad(
        mut self,
        contact_angle_rad: f64,
    ) -> Result<Self, ParameterError> {
        self.d.contact_angle_rad = check::in_range(
            "contact_angle_rad",
            contact_angle_rad,
            0.0..PI / 2.0,
            "must lie in [0, pi/2)",
        )?;
        Ok(self)
    }

    /// Sets the contact angle `α` in degrees.
    ///
    /// # Errors
    /// [`ParameterError`] unless `α ∈ [0°, 90°)`.
    pub fn with_contact_angle_deg(self, contact_angle_deg: f64) -> Result<Self, ParameterError> {
        check::in_range(
            "contact_angle_deg",
            contact_angle_deg,
            0.0..90.0,
            "must lie in [0, 90) degrees",
        )?;
        self.with_contact_angle_rad(contact_angle_deg.to_radians())
    }

    /// Sets the diametral clearance `P_d`, m (negative: interference).
    ///
    /// # Errors
    /// [`ParameterError`] for a non-finite value or an interference beyond
    /// [`Self::MAX_PRELOAD_FRACTION`]` · D`.
    pub fn with_diametral_clearance_m(
        mut self,
        diametral_clearance_m: f64,
    ) -> Result<Self, ParameterError> {
        let pd = check::finite("diametral_clearance_m", diametral_clearance_m)?;
        if pd < -Self::MAX_PRELOAD_FRACTION * self.d.ball_diameter_m {
            return Err(ParameterError::new(
                "diametral_clearance_m",
                pd,
                "interference (negative clearance) beyond the preload limit 0.001 D",
            ));
        }
        self.d.diametral_clearance_m = pd;
        Ok(self)
    }

    /// Sets the groove curvature factors `f_i`, `f_o` (groove radius / ball diameter).
    ///
    /// # Errors
    /// [`ParameterError`] naming `inner_groove_factor` or `outer_groove_factor` unless it
    /// lies in `(0.5, 1)`.
    pub fn with_groove_factors(mut self, inner: f64, outer: f64) -> Result<Self, ParameterError> {
        for (name, f) in [
            ("inner_groove_factor", inner),
            ("outer_groove_factor", outer),
        ] {
            if !(f.is_finite() && f > 0.5 && f < 1.0) {
                return Err(ParameterError::new(
                    name,
                    f,
                    "groove curvature factor must lie in (0.5, 1)",
                ));
            }
        }
        self.d.inner_groove_factor = inner;
        self.d.outer_groove_factor = outer;
        Ok(self)
    }

    /// Number of balls `z`.
    pub fn n_balls(&self) -> usize {
        self.d.n_balls
    }
    /// Ball diameter `D`, m.
    pub fn ball_diameter_m(&self) -> f64 {
        self.d.ball_diameter_m
    }
    /// Ball radius `D/2`, m.
    pub fn ball_radius_m(&self) -> f64 {
        0.5 * self.d.ball_diameter_m
    }
    /// Pitch diameter `d_m`, m.
    pub fn pitch_diameter_m(&self) -> f64 {
        self.d.pitch_diameter_m
    }
    /// Contact angle `α`, rad.
    pub fn contact_angle_rad(&self) -> f64 {
        self.d.contact_angle_rad
    }
    /// Diametral clearance `P_d`, m.
    pub fn diametral_clearance_m(&self) -> f64 {
        self.d.diametral_clearance_m
    }
    /// Inner groove curvature factor `f_i`.
    pub fn inner_groove_factor(&self) -> f64 {
        self.d.inner_groove_factor
    }
    /// Outer groove curvature factor `f_o`.
    pub fn outer_groove_factor(&self) -> f64 {
        self.d.outer_groove_factor
    }
    /// `γ = D cos α / d_m`.
    pub fn gamma(&self) -> f64 {
        self.d.ball_diameter_m * self.d.contact_angle_rad.cos() / self.d.pitch_diameter_m
    }
    /// Inner raceway (groove-bottom) radius `R_i = (d_m − D)/2 − P_d/4`, m.
    pub fn inner_raceway_radius_m(&self) -> f64 {
        0.5 * (self.d.pitch_diameter_m - self.d.ball_diameter_m)
            - 0.25 * self.d.diametral_clearance_m
    }
    /// Outer raceway (groove-bottom) radius `R_o = (d_m + D)/2 + P_d/4`, m.
    pub fn outer_raceway_radius_m(&self) -> f64 {
        0.5 * (self.d.pitch_diameter_m + self.d.ball_diameter_m)
            + 0.25 * self.d.diametral_clearance_m
    }
    /// Mass of one solid ball of density `density_kg_m3`: `ρ π D³/6`, kg.
    pub fn ball_mass_kg(&self, density_kg_m3: f64) -> f64 {
        density_kg_m3 * PI * self.d.ball_diameter_m.powi(3) / 6.0
    }

    /// The kinematic frequencies as multiples of the shaft frequency (`shaft = 1`), outer
    /// race fixed, pure rolling: the one definition of FTF, BPFO, BPFI and BSF in the
    /// workspace (formulas in [`crate::frequencies`]).
    pub fn fault_multiples(&self) -> FaultFrequencies {
        FaultFrequencies::multiples(
            self.d.n_balls,
            self.gamma(),
            self.d.pitch_diameter_m / self.d.ball_diameter_m,
        )
    }

    /// Cage (FTF) speed over shaft speed, `(1 − γ)/2`: [`Self::fault_multiples`]`.ftf`.
    pub fn cage_ratio(&self) -> f64 {
        self.fault_multiples().ftf
    }

    /// The kinematic frequencies in Hz for a shaft frequency `shaft_hz`.
    ///
    /// # Errors
    /// [`ParameterError`] for a non-finite or non-positive `shaft_hz`.
    pub fn fault_frequencies_hz(&self, shaft_hz: f64) -> Result<FaultFrequencies, ParameterError> {
        let s = check::positive("shaft_hz", shaft_hz)?;
        Ok(self.fault_multiples().scaled(s))
    }
}

#[cfg(feature = "serde")]
impl TryFrom<Dimensions> for Geometry {
    type Error = ParameterError;
    fn try_from(r: Dimensions) -> Result<Self, ParameterError> {
        Geometry::new(r.n_balls, r.ball_diameter_m, r.pitch_diameter_m)?
            .with_contact_angle_rad(r.contact_angle_rad)?
            .with_diametral_clearance_m(r.diametral_clearance_m)?
            .with_groove_factors(r.inner_groove_factor, r.outer_groove_factor)
    }
}

#[cfg(feature = "serde")]
impl From<Geometry> for Dimensions {
    fn from(g: Geometry) -> Self {
        g.d
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn impossible_geometry_is_named() {
        let name = |r: Result<Geometry, ParameterError>| r.unwrap_err().name;
        assert_eq!(name(Geometry::new(9, 7.94e-3, 7.0e-3)), "pitch_diameter_m");
        assert_eq!(name(Geometry::new(16, 7.94e-3, 39.04e-3)), "n_balls");
        assert_eq!(name(Geometry::new(1, 1e-3, 39.04e-3)), "n_balls");
        assert_eq!(
            name(Geometry::new(9, f64::NAN, 39.04e-3)),
            "ball_diameter_m"
        );
        assert_eq!(name(Geometry::from_mm(9, -1.0, 39.04)), "ball_diameter_mm");
        assert_eq!(
            name(Geometry::from_inches(9, 0.3, 0.0)),
            "pitch_diameter_in"
        );
        let g = Geometry::new(9, 7.94e-3, 39.04e-3).unwrap();
        assert_eq!(
            name(g.with_diametral_clearance_m(-1e-5)),
            "diametral_clearance_m"
        );
        assert_eq!(
            name(g.with_groove_factors(0.5, 0.52)),
            "inner_groove_factor"
        );
        assert_eq!(
            name(g.with_groove_factors(0.52, 1.0)),
            "outer_groove_factor"
        );
        assert_eq!(
            name(g.with_contact_angle_rad(PI / 2.0)),
            "contact_angle_rad"
        );
        assert_eq!(name(g.with_contact_angle_deg(-1.0)), "contact_angle_deg");
        // a small preload is accepted
        assert!(g.with_diametral_clearance_m(-5e-6).is_ok());
    }

    #[test]
    fn clearance_is_the_gap_per_ball_line() {
        let g = Geometry::new(9, 7.94e-3, 39.04e-3)
            .unwrap()
            .with_diametral_clearance_m(20e-6)
            .unwrap();
        let gap = g.outer_raceway_radius_m() - g.inner_raceway_radius_m() - g.ball_diameter_m();
        assert!((gap - 10e-6).abs() < 1e-15);
    }

    #[test]
    fn units_agree() {
        let a = Geometry::from_inches(9, 0.3126, 1.537).unwrap();
        let b = Geometry::from_mm(9, 0.3126 * 25.4, 1.537 * 25.4).unwrap();
        assert!((a.ball_diameter_m() - b.ball_diameter_m()).abs() < 1e-15);
        assert!((a.pitch_diameter_m() - b.pitch_diameter_m()).abs() < 1e-15);
        // a steel ball (7850 kg/m³) of 7.94 mm: 7850 π (7.94e-3)³ / 6 = 2.0575 g
        let m = Geometry::from_mm(9, 7.94, 39.04)
            .unwrap()
            .ball_mass_kg(7850.0);
        assert!((m - 2.0575e-3).abs() < 1e-7);
    }
}
