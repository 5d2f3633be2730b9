//! Bearing geometry and rolling kinematics.
//!
//! Lengths in metres, angles in radians. With ball diameter `D`, pitch diameter `d_m`,
//! contact angle `α`, `γ = D cos α / d_m` and diametral clearance `P_d` (Harris' `P_d`, the
//! total radial play of the inner ring, = ISO "radial internal clearance"), the raceway
//! (groove-bottom) radii are
//!
//! `R_i = (d_m − D)/2 − P_d/4`, `R_o = (d_m + D)/2 + P_d/4`,
//!
//! i.e. the clearance is split evenly so the pitch circle stays half-way between the races;
//! along any ball line the radial gap with the inner ring centred is `R_o − R_i − D = P_d/2`.
//! A negative `P_d` is an interference (preload), allowed down to
//! [`Geometry::MAX_PRELOAD_FRACTION`]` · D`.
//!
//! Kinematics with the outer race fixed and pure rolling: the cage turns at
//! `ω_c = ω_s (1 − γ)/2` (FTF), balls pass a point of the outer race at
//! `BPFO = z (1 − γ)/2 · f_s` (the model needs only these two; every fault frequency of a
//! bearing, BPFI and BSF included, is computed by the `diagnostics` crate).
//!
//! ```
//! use bearing_model::Geometry;
//! let g = Geometry::new(7.94e-3, 39.04e-3, 9, 0.0, 0.0, 0.52, 0.52).unwrap();
//! assert!((g.bpfo_ratio() - 3.5848).abs() < 1e-4); // CWRU's published multiple
//! ```

use crate::error::{check_finite, check_positive, ModelError};
use std::f64::consts::PI;

/// Validated geometry of a radial deep-groove ball bearing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Geometry {
    ball_diameter: f64,
    pitch_diameter: f64,
    n_balls: usize,
    contact_angle: f64,
    diametral_clearance: f64,
    inner_groove_factor: f64,
    outer_groove_factor: f64,
}

impl Geometry {
    /// Largest allowed interference, as a fraction of the ball diameter (`P_d >= −0.001 D`):
    /// beyond it the small-deflection Hertz theory of the contacts no longer applies.
    pub const MAX_PRELOAD_FRACTION: f64 = 1e-3;

    /// Validates and builds a geometry: ball diameter `D`, pitch diameter `d_m`, number of
    /// balls `z`, contact angle `α` (rad), diametral clearance `P_d` and groove curvature
    /// factors `f_i`, `f_o` (groove radius / ball diameter).
    ///
    /// # Errors
    /// [`ModelError::InvalidParameter`] naming the field for: non-finite or non-positive
    /// sizes, `d_m <= D`, fewer than 2 balls or balls that overlap on the pitch circle
    /// (`d_m sin(π/z) < D`), `α` outside `[0, π/2)`, `P_d < −0.001 D`, `f <= 0.5` or `f >= 1`.
    pub fn new(
        ball_diameter: f64,
        pitch_diameter: f64,
        n_balls: usize,
        contact_angle: f64,
        diametral_clearance: f64,
        inner_groove_factor: f64,
        outer_groove_factor: f64,
    ) -> Result<Self, ModelError> {
        let d = check_positive("ball_diameter", ball_diameter)?;
        let dm = check_positive("pitch_diameter", pitch_diameter)?;
        if dm <= d {
            return Err(ModelError::InvalidParameter {
                field: "pitch_diameter",
                value: dm,
                reason: "must be larger than the ball diameter",
            });
        }
        if n_balls < 2 || dm * (PI / n_balls as f64).sin() < d {
            return Err(ModelError::InvalidParameter {
                field: "n_balls",
                value: n_balls as f64,
                reason:
                    "need at least 2 balls that fit round the pitch circle (d_m sin(pi/z) >= D)",
            });
        }
        let alpha = check_finite("contact_angle", contact_angle)?;
        if !(0.0..PI / 2.0).contains(&alpha) {
            return Err(ModelError::InvalidParameter {
                field: "contact_angle",
                value: alpha,
                reason: "must lie in [0, pi/2)",
            });
        }
        let pd = check_finite("diametral_clearance", diametral_clearance)?;
        if pd < -Self::MAX_PRELOAD_FRACTION * d {
            return Err(ModelError::InvalidParameter {
                field: "diametral_clearance",
                value: pd,
                reason: "interference (negative clearance) beyond the preload limit 0.001 D",
            });
        }
        for (field, f) in [
            ("inner_groove_factor", inner_groove_factor),
            ("outer_groove_factor", outer_groove_factor),
        ] {
            if !(f.is_finite() && f > 0.5 && f < 1.0) {
                return Err(ModelError::InvalidParameter {
                    field,
                    value: f,
                    reason: "groove curvature factor must lie in (0.5, 1)",
                });
            }
        }
        Ok(Self {
            ball_diameter: d,
            pitch_diameter: dm,
            n_balls,
            contact_angle: alpha,
            diametral_clearance: pd,
            inner_groove_factor,
            outer_groove_factor,
        })
    }

    /// Ball diameter `D`, m.
    pub fn ball_diameter(&self) -> f64 {
        self.ball_diameter
    }
    /// Pitch diameter `d_m`, m.
    pub fn pitch_diameter(&self) -> f64 {
        self.pitch_diameter
    }
    /// Number of balls `z`.
    pub fn n_balls(&self) -> usize {
        self.n_balls
    }
    /// Contact angle `α`, rad.
    pub fn contact_angle(&self) -> f64 {
        self.contact_angle
    }
    /// Diametral clearance `P_d`, m.
    pub fn diametral_clearance(&self) -> f64 {
        self.diametral_clearance
    }
    /// Inner groove curvature factor `f_i`.
    pub fn inner_groove_factor(&self) -> f64 {
        self.inner_groove_factor
    }
    /// Outer groove curvature factor `f_o`.
    pub fn outer_groove_factor(&self) -> f64 {
        self.outer_groove_factor
    }
    /// `γ = D cos α / d_m`.
    pub fn gamma(&self) -> f64 {
        self.ball_diameter * self.contact_angle.cos() / self.pitch_diameter
    }
    /// Inner raceway (groove-bottom) radius `R_i = (d_m − D)/2 − P_d/4`, m.
    pub fn inner_raceway_radius(&self) -> f64 {
        0.5 * (self.pitch_diameter - self.ball_diameter) - 0.25 * self.diametral_clearance
    }
    /// Outer raceway (groove-bottom) radius `R_o = (d_m + D)/2 + P_d/4`, m.
    pub fn outer_raceway_radius(&self) -> f64 {
        0.5 * (self.pitch_diameter + self.ball_diameter) + 0.25 * self.diametral_clearance
    }
    /// Cage (FTF) speed / shaft speed, `(1 − γ)/2` (outer race fixed).
    pub fn cage_ratio(&self) -> f64 {
        0.5 * (1.0 - self.gamma())
    }
    /// BPFO / shaft frequency, `z (1 − γ)/2`: `z` balls each passing a point of the fixed
    /// outer race once per cage revolution. (The other fault frequencies — BPFI, BSF — are
    /// not needed by the model; they live in `diagnostics::frequencies`, their one
    /// definition.)
    pub fn bpfo_ratio(&self) -> f64 {
        self.n_balls as f64 * self.cage_ratio()
    }
    /// Mass of one solid ball of the given density (kg/m³): `ρ π D³/6`, kg.
    pub fn ball_mass(&self, density: f64) -> f64 {
        density * PI * self.ball_diameter.powi(3) / 6.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cwru_fault_multiples() {
        // CWRU Bearing Data Center's published multiples for the 6205-2RS JEM
        let g = Geometry::new(7.94e-3, 39.04e-3, 9, 0.0, 0.0, 0.52, 0.52).unwrap();
        assert!((g.bpfo_ratio() - 3.5848).abs() < 1e-4);
        assert!((g.cage_ratio() - 0.39828).abs() < 5e-5); // CWRU rounds its dimensions
    }

    #[test]
    fn impossible_geometry_is_named() {
        let e = Geometry::new(7.94e-3, 7.0e-3, 9, 0.0, 0.0, 0.52, 0.52).unwrap_err();
        assert!(matches!(
            e,
            ModelError::InvalidParameter {
                field: "pitch_diameter",
                ..
            }
        ));
        let e = Geometry::new(7.94e-3, 39.04e-3, 16, 0.0, 0.0, 0.52, 0.52).unwrap_err();
        assert!(
            matches!(e, ModelError::InvalidParameter { field: "n_balls", value, .. } if value == 16.0)
        );
        let e = Geometry::new(7.94e-3, 39.04e-3, 9, 0.0, -1e-5, 0.52, 0.52).unwrap_err();
        assert!(matches!(
            e,
            ModelError::InvalidParameter {
                field: "diametral_clearance",
                ..
            }
        ));
        let e = Geometry::new(f64::NAN, 39.04e-3, 9, 0.0, 0.0, 0.52, 0.52).unwrap_err();
        assert!(matches!(
            e,
            ModelError::InvalidParameter {
                field: "ball_diameter",
                ..
            }
        ));
        let e = Geometry::new(7.94e-3, 39.04e-3, 9, 0.0, 0.0, 0.5, 0.52).unwrap_err();
        assert!(matches!(
            e,
            ModelError::InvalidParameter {
                field: "inner_groove_factor",
                ..
            }
        ));
        // a small preload is accepted
        assert!(Geometry::new(7.94e-3, 39.04e-3, 9, 0.0, -5e-6, 0.52, 0.52).is_ok());
    }

    #[test]
    fn clearance_is_the_gap_per_ball_line() {
        let g = Geometry::new(7.94e-3, 39.04e-3, 9, 0.0, 20e-6, 0.52, 0.52).unwrap();
        let gap = g.outer_raceway_radius() - g.inner_raceway_radius() - g.ball_diameter();
        assert!((gap - 10e-6).abs() < 1e-15);
    }
}
