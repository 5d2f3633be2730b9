//! Raceway defects: depth profiles and their placement on a race.
//!
//! A defect removes material from a raceway. Its [`DefectProfile`] gives the **drop of the
//! ball centre** `h(s) >= 0` (m) — how much further the ball must travel towards the race
//! before it touches it — as a function of the arc length `s` (m) from the defect centre
//! along the raceway, together with `dh/ds`. A [`Defect`] places a profile on a race at an
//! angular position `φ_d` (rad, from +x counter-clockwise: 90° top, 270° bottom, where the
//! load points) and converts to the ball angle `θ`: `s = R_race · wrap(θ − φ_d)`,
//! `dh/dθ = R_race · dh/ds`, with `wrap` into `(−π, π]` (so angles of any size work).
//!
//! For an outer-race defect the outer contact deflection becomes
//! `δ_o = q + D/2 − (R_o + h(θ))`: the ball loses contact unless it moves out by `h`.
//!
//! Profiles (`a_d` defect length along the race, `h_d` depth, `r_d` edge radius, `R_b` ball
//! radius):
//! * [`EdgeRadius`] — the paper's Eqs. 6-8 as meant: the ball centre rolls round the rounded
//!   edge (radius `r_d`, tangent to the race surface at `s = ±a_d/2`), so
//!   `h(s) = min(h_d, (R_b + r_d)(1 − cos β))`, `sin β = (a_d/2 − |s|)/(R_b + r_d)`. The drop
//!   enters smoothly (`dh/ds = 0` at the edges). The ball's chord over the opening,
//!   `R_b − √(R_b² − (a_d/2)²)`, bounds the drop (it is the `r_d → 0` limit of the edge
//!   term, which decreases with `r_d`), so it is implied.
//! * [`Rectangular`] — the classic step: `h = h_d` over `|s| < a_d/2` (derivative zero; the
//!   jumps are discontinuities the integrator must resolve).
//! * [`HalfSine`] — `h = h_d cos(π s / a_d)` over `|s| < a_d/2`.
//!
//! New profiles implement the two-method trait; new races are a [`Race`] variant: the
//! equations only ask the model for the summed depth per race at each ball.
//!
//! ```
//! use bearing_model::defect::{DefectProfile, EdgeRadius};
//! // Table I of the paper: r_d 0.5 mm, a_d 4 mm, h_d 0.4 mm, ball radius 3.915 mm
//! let p = EdgeRadius::new(4e-3, 0.4e-3, 0.5e-3, 3.915e-3).unwrap();
//! let (h, _) = p.depth(0.0);
//! assert!((h - 0.4e-3).abs() < 1e-15); // the depth cap h_d binds at the centre
//! assert_eq!(p.depth(2.1e-3).0, 0.0);  // outside the defect
//! ```

use crate::error::{check_non_negative, check_positive, ModelError};
use std::f64::consts::PI;
use std::fmt::Debug;
use std::sync::Arc;

/// Depth profile of a defect along the raceway.
pub trait DefectProfile: Debug + Send + Sync {
    /// Half of the defect's extent along the raceway, m (`h = 0` for `|s| >= half_length`).
    fn half_length(&self) -> f64;
    /// Drop `h(s)` of the ball centre (m, `>= 0`) and its slope `dh/ds` at arc length `s`
    /// (m) from the defect centre.
    fn depth(&self, s: f64) -> (f64, f64);
}

/// The paper's rounded-edge spall (Eqs. 6-8 corrected), see the module docs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EdgeRadius {
    half_length: f64,
    depth: f64,
    edge_radius: f64,
    ball_radius: f64,
}

impl EdgeRadius {
    /// Defect of length `length` (a_d), depth `depth` (h_d) and edge radius `edge_radius`
    /// (r_d), met by balls of radius `ball_radius` (R_b), all in metres.
    ///
    /// # Errors
    /// [`ModelError::InvalidParameter`] for non-positive length, depth or ball radius, a
    /// negative edge radius, or an opening wider than the ball (`a_d/2 >= R_b + r_d`).
    pub fn new(
        length: f64,
        depth: f64,
        edge_radius: f64,
        ball_radius: f64,
    ) -> Result<Self, ModelError> {
        check_positive("defect_length", length)?;
        check_positive("defect_depth", depth)?;
        check_non_negative("defect_edge_radius", edge_radius)?;
        check_positive("ball_radius", ball_radius)?;
        if length / 2.0 >= ball_radius + edge_radius {
            return Err(ModelError::InvalidParameter {
                field: "defect_length",
                value: length,
                reason: "half the length must be smaller than ball radius + edge radius",
            });
        }
        Ok(Self {
            half_length: length / 2.0,
            depth,
            edge_radius,
            ball_radius,
        })
    }

    /// Largest drop of the ball centre the edges allow (at `s = 0`), before the depth cap:
    /// `(R_b + r_d) − √((R_b + r_d)² − (a_d/2)²)`.
    pub fn edge_limited_depth(&self) -> f64 {
        let rr = self.ball_radius + self.edge_radius;
        rr - (rr * rr - self.half_length * self.half_length).sqrt()
    }

    /// The ball's chord sag over the opening, `R_b − √(R_b² − (a_d/2)²)` (sharp edges).
    pub fn chord_depth(&self) -> f64 {
        let r = self.ball_radius;
        r - (r * r - self.half_length * self.half_length).sqrt()
    }
}

impl DefectProfile for EdgeRadius {
    fn half_length(&self) -> f64 {
        self.half_length
    }
    fn depth(&self, s: f64) -> (f64, f64) {
        let u = self.half_length - s.abs();
        if u <= 0.0 {
            return (0.0, 0.0);
        }
        let rr = self.ball_radius + self.edge_radius;
        let root = (rr * rr - u * u).sqrt();
        let h = rr - root;
        if h >= self.depth {
            (self.depth, 0.0)
        } else {
            // dh/du = u / root, du/ds = -sign(s)
            (h, -s.signum() * u / root)
        }
    }
}

/// Step profile: depth `h_d` over the length `a_d`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rectangular {
    half_length: f64,
    depth: f64,
}

impl Rectangular {
    /// Step of length `length` and depth `depth` (m).
    ///
    /// # Errors
    /// [`ModelError::InvalidParameter`] unless both are finite and positive.
    pub fn new(length: f64, depth: f64) -> Result<Self, ModelError> {
        Ok(Self {
            half_length: check_positive("defect_length", length)? / 2.0,
            depth: check_positive("defect_depth", depth)?,
        })
    }
}

impl DefectProfile for Rectangular {
    fn half_length(&self) -> f64 {
        self.half_length
    }
    fn depth(&self, s: f64) -> (f64, f64) {
        if s.abs() < self.half_length {
            (self.depth, 0.0)
        } else {
            (0.0, 0.0)
        }
    }
}

/// Half-sine profile `h_d cos(π s / a_d)` over the length `a_d`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HalfSine {
    half_length: f64,
    depth: f64,
}

impl HalfSine {
    /// Half-sine of length `length` and depth `depth` (m).
    ///
    /// # Errors
    /// [`ModelError::InvalidParameter`] unless both are finite and positive.
    pub fn new(length: f64, depth: f64) -> Result<Self, ModelError> {
        Ok(Self {
            half_length: check_positive("defect_length", length)? / 2.0,
            depth: check_positive("defect_depth", depth)?,
        })
    }
}

impl DefectProfile for HalfSine {
    fn half_length(&self) -> f64 {
        self.half_length
    }
    fn depth(&self, s: f64) -> (f64, f64) {
        if s.abs() < self.half_length {
            let k = PI / (2.0 * self.half_length);
            (self.depth * (k * s).cos(), -self.depth * k * (k * s).sin())
        } else {
            (0.0, 0.0)
        }
    }
}

/// The race that carries a defect.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum Race {
    /// The fixed outer race: the defect stays at its angle.
    Outer,
}

/// A defect: a profile placed on a race at an angular position.
#[derive(Debug, Clone)]
pub struct Defect {
    race: Race,
    position: f64,
    profile: Arc<dyn DefectProfile>,
}

impl Defect {
    /// A defect on the fixed outer race centred at `position` (rad, from +x
    /// counter-clockwise; 270° = `3π/2` is the bottom, on the load line).
    ///
    /// # Errors
    /// [`ModelError::InvalidParameter`] (`defect_position`) for a non-finite angle.
    pub fn outer<P: DefectProfile + 'static>(
        position: f64,
        profile: P,
    ) -> Result<Self, ModelError> {
        crate::error::check_finite("defect_position", position)?;
        Ok(Self {
            race: Race::Outer,
            position,
            profile: Arc::new(profile),
        })
    }

    /// The race.
    pub fn race(&self) -> Race {
        self.race
    }
    /// Angular position, rad.
    pub fn position(&self) -> f64 {
        self.position
    }
    /// The depth profile.
    pub fn profile(&self) -> &dyn DefectProfile {
        &*self.profile
    }

    pub(crate) fn profile_arc(&self) -> Arc<dyn DefectProfile> {
        Arc::clone(&self.profile)
    }

    /// Drop `h` (m) and `dh/dθ` (m/rad) seen by a ball at angle `theta` (rad) on a race of
    /// radius `race_radius` (m).
    pub fn depth_at(&self, theta: f64, race_radius: f64) -> (f64, f64) {
        let d = wrap_angle(theta - self.position);
        let (h, dh) = self.profile.depth(race_radius * d);
        (h, dh * race_radius)
    }
}

/// Wraps an angle into `(−π, π]`.
pub fn wrap_angle(a: f64) -> f64 {
    let w = (a + PI).rem_euclid(2.0 * PI) - PI;
    if w == -PI {
        PI
    } else {
        w
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn table_i() -> EdgeRadius {
        EdgeRadius::new(4e-3, 0.4e-3, 0.5e-3, 3.915e-3).unwrap()
    }

    #[test]
    fn table_i_caps() {
        // hand calculation: chord sag 3.915 − √(3.915² − 2²) = 0.54941 mm,
        // edge-limited 4.415 − √(4.415² − 2²) = 0.47898 mm, both above h_d = 0.4 mm
        let p = table_i();
        assert!((p.chord_depth() - 0.549_41e-3).abs() < 1e-8);
        assert!((p.edge_limited_depth() - 0.478_98e-3).abs() < 1e-8);
        // h = h_d where (R_b + r_d)(1 − cos β) >= h_d: |s| < 2 − √(4.415² − 4.015²) = 0.1638 mm
        assert_eq!(p.depth(0.16e-3).0, 0.4e-3);
        assert!(p.depth(0.17e-3).0 < 0.4e-3);
    }

    proptest! {
        #[test]
        fn slopes_match_finite_differences(s in -2.5e-3f64..2.5e-3) {
            let profiles: [Box<dyn DefectProfile>; 2] = [
                Box::new(table_i()),
                Box::new(HalfSine::new(4e-3, 0.1e-3).unwrap()),
            ];
            for p in &profiles {
                let e = 1e-9;
                // skip kinks (edges, cap boundary, centre)
                let (hm, hp) = (p.depth(s - e).0, p.depth(s + e).0);
                let (h, dh) = p.depth(s);
                prop_assert!(h >= 0.0);
                let fd = (hp - hm) / (2.0 * e);
                let near_kink = (s.abs() - 2e-3).abs() < 1e-8 || (s.abs() - 0.163_8e-3).abs() < 2e-6 || s.abs() < 1e-8;
                if !near_kink {
                    prop_assert!((fd - dh).abs() < 1e-5 * (1.0 + dh.abs()), "{fd} {dh}");
                }
            }
        }

        #[test]
        fn wrap_is_periodic(a in -100.0f64..100.0) {
            let w = wrap_angle(a);
            prop_assert!(w > -PI && w <= PI);
            prop_assert!(((a - w) / (2.0 * PI) - ((a - w) / (2.0 * PI)).round()).abs() < 1e-9);
        }
    }

    #[test]
    fn defect_angle_conversion() {
        let d = Defect::outer(1.5 * PI, table_i()).unwrap();
        // a ball at 270° + 1 full turn sits on the defect centre
        assert_eq!(d.depth_at(1.5 * PI + 2.0 * PI, 0.023).0, 0.4e-3);
        assert_eq!(d.depth_at(0.5 * PI, 0.023).0, 0.0);
        assert!(EdgeRadius::new(10e-3, 1e-4, 0.0, 3e-3).is_err());
        let r = Rectangular::new(2e-3, 1e-4).unwrap();
        assert_eq!(r.depth(0.9e-3), (1e-4, 0.0));
        assert_eq!(r.depth(1.1e-3), (0.0, 0.0));
        let hs = HalfSine::new(2e-3, 1e-4).unwrap();
        assert!((hs.depth(0.0).0 - 1e-4).abs() < 1e-18);
        assert!((hs.depth(0.5e-3).0 - 1e-4 * (PI / 4.0).cos()).abs() < 1e-18);
        assert!(Defect::outer(f64::NAN, table_i()).is_err());
    }
}
