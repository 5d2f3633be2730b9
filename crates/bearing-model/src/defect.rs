//! Defects: their shape ([`DefectProfile`]) and their place ([`Defect`]: a [`Race`] — the
//! outer race, the inner race or one ball — and an angle). The search for the balls on
//! them and the drops they cause are in `crate::drops`.
//!
//! A defect removes material from a surface. Its [`DefectProfile`] gives the **drop of the
//! ball centre** `h(s) >= 0` (m) — how much further the ball must travel towards the race
//! before it touches it — as a function of the arc length `s` (m) from the defect centre
//! along the surface that carries it, for a rolling radius `R` (m, supplied by the model,
//! not by the caller), together with `dh/ds`. A [`Defect`] places a profile on a [`Race`]
//! at an angle `φ_d` (rad, from +x counter-clockwise: 90° top, 270° bottom, where the load
//! points; its meaning per race is on [`Defect::new`]).
//!
//! Where the drop enters (`crate::model::ball`), per race (angles of any size work, differences
//! are taken within `(−π, π]`):
//!
//! * **outer race** (fixed): ball `i` at `θ_i = θ_c + 2πi/z` is `s = R_o (θ_i − φ_d)` from
//!   the centre; `δ_o = q + D/2 − (R_o + h)`: the ball loses its outer contact unless it
//!   moves out by `h`. Rate `ḣ = h'(s) R_o ω_c`.
//! * **inner race** (turning with the shaft angle `θ_s` of the state): the defect is at
//!   `φ_d + θ_s`, so `s = R_i (θ_i − θ_s − φ_d)` (ball 0 at `θ_c − θ_s` relative to the
//!   race); `δ_i = R_i + D/2 − X − h`: it reduces the inner contact of the ball passing
//!   over it. Rate `ḣ = h'(s) R_i (ω_c − ω_s)`. The angle is the ball's angle about the
//!   origin; seen from the displaced ring centre it differs by at most `|r|/q ≈ 1e-3` rad.
//! * **ball** `k` (spinning and carried by the cage): the pure-rolling spin angle is
//!   computed from the cage angle, `ψ = ρ θ_c` with `ρ = BSF/FTF = (d_m/D)(1 + γ)` (the
//!   ball rolls without sliding on the fixed outer race, so its spin relative to the cage
//!   follows the cage angle; with the cage at `κ θ_s` it equals the inner-race rolling
//!   condition too). The defect faces `β = β₀ − ψ` from the ball's radial direction
//!   (`β₀ = φ_d − 2πk/z`, clockwise spin for a counter-clockwise cage): it meets the outer
//!   race where `β ≡ 0` (`s = R_b β`, outer contact) and the inner race where `β ≡ π`
//!   (`s = R_b (β − π)`, inner contact), twice per spin revolution (2×BSF). Rate
//!   `ḣ = −h'(s) R_b ρ ω_c`. The rolling radius the profile sees is the radius of relative
//!   curvature of the ball and the race it meets, `(1/R_b ∓ 1/R_race)⁻¹` (outer: concave
//!   race, minus; inner: plus): a pit on the ball is bridged by the race.
//!
//! For race defects the rolling radius is the ball's `R_b` (the raceway locally flat, the
//! convention of the paper's Eqs. 6-8). Overlapping drops at one contact: the deeper one
//! counts.
//!
//! Profiles (`a_d` defect length along the surface, `h_d` depth, `r_d` edge radius, `R` the
//! rolling radius):
//! * [`EdgeRadius`] — the paper's Eqs. 6-8 as meant: the ball centre rolls round the rounded
//!   edge (radius `r_d`, tangent to the race surface at `s = ±a_d/2`), so
//!   `h(s) = min(h_d, (R + r_d)(1 − cos β))`, `sin β = (a_d/2 − |s|)/(R + r_d)`. The drop
//!   enters smoothly (`dh/ds = 0` at the edges). The ball's chord over the opening,
//!   `R − √(R² − (a_d/2)²)`, bounds the drop (it is the `r_d → 0` limit of the edge
//!   term, which decreases with `r_d`), so it is implied. The model checks
//!   `a_d/2 < R + r_d` when it is built.
//! * [`Rectangular`] — the classic flat-bottomed step: `h = h_d` over `|s| < a_d/2`
//!   (derivative zero; the jumps are discontinuities the integrator must resolve).
//! * [`HalfSine`] — `h = h_d cos(π s / a_d)` over `|s| < a_d/2`.
//!
//! ```
//! use bearing_model::defect::{DefectProfile, EdgeRadius};
//! // Table I of the paper: r_d 0.5 mm, a_d 4 mm, h_d 0.4 mm, met by a ball of radius 3.915 mm
//! let p = EdgeRadius::new(4e-3, 0.4e-3, 0.5e-3).unwrap();
//! let (h, _) = p.ball_centre_drop(0.0, 3.915e-3);
//! assert!((h - 0.4e-3).abs() < 1e-15); // the depth cap h_d binds at the centre
//! assert_eq!(p.ball_centre_drop(2.1e-3, 3.915e-3).0, 0.0); // outside the defect
//! ```

use crate::error::ModelError;
use bearing_kinematics::check::{self, ParameterError};
use std::f64::consts::PI;
use std::fmt::Debug;
use std::sync::Arc;

/// Shape of a defect along the raceway: the drop of the centre of the ball that meets it.
///
/// Implement it for your own shapes; the model evaluates it at the balls on the defect.
/// Two methods are required, a third (a check against the ball) is optional:
///
/// ```
/// use bearing_model::defect::DefectProfile;
/// /// A V-shaped notch of half-length `a` (m) and depth `d` (m).
/// #[derive(Debug)]
/// struct Notch { a: f64, d: f64 }
/// impl DefectProfile for Notch {
///     fn half_length_m(&self) -> f64 { self.a }
///     fn ball_centre_drop(&self, s_m: f64, _ball_radius_m: f64) -> (f64, f64) {
///         if s_m.abs() < self.a {
///             (self.d * (1.0 - s_m.abs() / self.a), -s_m.signum() * self.d / self.a)
///         } else {
///             (0.0, 0.0)
///         }
///     }
/// }
/// let d = bearing_model::Defect::outer(1.5 * std::f64::consts::PI, Notch { a: 1e-3, d: 1e-5 }).unwrap();
/// assert_eq!(d.profile().half_length_m(), 1e-3);
/// ```
pub trait DefectProfile: Debug + Send + Sync {
    /// Half of the defect's extent along the surface that carries it, m (`h = 0` for
    /// `|s| >= half_length`).
    fn half_length_m(&self) -> f64;

    /// Drop `h` (m, `>= 0`) of the ball's centre and its slope `dh/ds` at arc length `s_m`
    /// (m) from the defect centre, for the rolling radius `ball_radius_m` (m): the ball's
    /// radius for a defect on a race, the radius of relative curvature of ball and race
    /// for a defect on a ball (module docs).
    fn ball_centre_drop(&self, s_m: f64, ball_radius_m: f64) -> (f64, f64);

    /// Checks the profile against the balls that meet it; called once when the model is
    /// built. The default accepts every ball.
    ///
    /// # Errors
    /// A [`ParameterError`] naming the profile's parameter that does not fit the ball.
    fn check_ball_radius(&self, ball_radius_m: f64) -> Result<(), ParameterError> {
        let _ = ball_radius_m;
        Ok(())
    }
}

/// The paper's rounded-edge spall (Eqs. 6-8 corrected), see the module docs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EdgeRadius {
    half_length: f64,
    depth: f64,
    edge_radius: f64,
}

impl EdgeRadius {
    /// Defect of length `length_m` (a_d), depth `depth_m` (h_d) and edge radius
    /// `edge_radius_m` (r_d), all in metres. The ball it meets is the model's.
    ///
    /// # Errors
    /// [`ModelError::Parameter`] for a non-positive length or depth or a negative edge
    /// radius. (An opening too wide for the ball, `a_d/2 >= R_b + r_d`, is rejected when
    /// the model is built.)
    pub fn new(length_m: f64, depth_m: f64, edge_radius_m: f64) -> Result<Self, ModelError> {
        let length = check::positive("defect_length_m", length_m)?;
        Ok(Self {
            half_length: length / 2.0,
            depth: check::positive("defect_depth_m", depth_m)?,
            edge_radius: check::non_negative("defect_edge_radius_m", edge_radius_m)?,
        })
    }

    /// Length `a_d`, m.
    pub fn length_m(&self) -> f64 {
        2.0 * self.half_length
    }
    /// Depth `h_d`, m.
    pub fn depth_m(&self) -> f64 {
        self.depth
    }
    /// Edge radius `r_d`, m.
    pub fn edge_radius_m(&self) -> f64 {
        self.edge_radius
    }

    /// Largest drop of the centre of a ball of radius `ball_radius_m` the edges allow (at
    /// `s = 0`), before the depth cap: `(R_b + r_d) − √((R_b + r_d)² − (a_d/2)²)`, m.
    pub fn edge_limited_depth_m(&self, ball_radius_m: f64) -> f64 {
        let rr = ball_radius_m + self.edge_radius;
        rr - (rr * rr - self.half_length * self.half_length).sqrt()
    }

    /// The ball's chord sag over the opening, `R_b − √(R_b² − (a_d/2)²)` (sharp edges), m.
    pub fn chord_depth_m(&self, ball_radius_m: f64) -> f64 {
        let r = ball_radius_m;
        r - (r * r - self.half_length * self.half_length).sqrt()
    }
}

impl DefectProfile for EdgeRadius {
    fn half_length_m(&self) -> f64 {
        self.half_length
    }

    fn ball_centre_drop(&self, s_m: f64, ball_radius_m: f64) -> (f64, f64) {
        let u = self.half_length - s_m.abs();
        if u <= 0.0 {
            return (0.0, 0.0);
        }
        let rr = ball_radius_m + self.edge_radius;
        let root = (rr * rr - u * u).sqrt();
        let h = rr - root;
        if h >= self.depth {
            (self.depth, 0.0)
        } else {
            // dh/du = u / root, du/ds = -sign(s)
            (h, -s_m.signum() * u / root)
        }
    }

    /// The ball must bridge the opening: `a_d/2 < R_b + r_d`.
    fn check_ball_radius(&self, ball_radius_m: f64) -> Result<(), ParameterError> {
        if self.half_length >= ball_radius_m + self.edge_radius {
            return Err(ParameterError::new(
                "defect_length_m",
                self.length_m(),
                "half the length must be smaller than ball radius + edge radius",
            ));
        }
        Ok(())
    }
}

/// Step profile: depth `h_d` over the length `a_d`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rectangular {
    half_length: f64,
    depth: f64,
}

impl Rectangular {
    /// Step of length `length_m` and depth `depth_m` (m).
    ///
    /// # Errors
    /// [`ModelError::Parameter`] unless both are finite and positive.
    pub fn new(length_m: f64, depth_m: f64) -> Result<Self, ModelError> {
        Ok(Self {
            half_length: check::positive("defect_length_m", length_m)? / 2.0,
            depth: check::positive("defect_depth_m", depth_m)?,
        })
    }
}

impl Rectangular {
    /// Length `a_d`, m.
    pub fn length_m(&self) -> f64 {
        2.0 * self.half_length
    }
    /// Depth `h_d` (the maximum), m.
    pub fn depth_m(&self) -> f64 {
        self.depth
    }
}

impl DefectProfile for Rectangular {
    fn half_length_m(&self) -> f64 {
        self.half_length
    }
    fn ball_centre_drop(&self, s_m: f64, _ball_radius_m: f64) -> (f64, f64) {
        if s_m.abs() < self.half_length {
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
    /// Half-sine of length `length_m` and depth `depth_m` (m).
    ///
    /// # Errors
    /// [`ModelError::Parameter`] unless both are finite and positive.
    pub fn new(length_m: f64, depth_m: f64) -> Result<Self, ModelError> {
        Ok(Self {
            half_length: check::positive("defect_length_m", length_m)? / 2.0,
            depth: check::positive("defect_depth_m", depth_m)?,
        })
    }
}

impl HalfSine {
    /// Length `a_d`, m.
    pub fn length_m(&self) -> f64 {
        2.0 * self.half_length
    }
    /// Depth `h_d` (the maximum), m.
    pub fn depth_m(&self) -> f64 {
        self.depth
    }
}

impl DefectProfile for HalfSine {
    fn half_length_m(&self) -> f64 {
        self.half_length
    }
    fn ball_centre_drop(&self, s_m: f64, _ball_radius_m: f64) -> (f64, f64) {
        if s_m.abs() < self.half_length {
            let k = PI / (2.0 * self.half_length);
            (
                self.depth * (k * s_m).cos(),
                -self.depth * k * (k * s_m).sin(),
            )
        } else {
            (0.0, 0.0)
        }
    }
}

/// The race (or the ball) that carries a defect.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Race {
    /// The fixed outer race: the defect stays at its angle.
    Outer,
    /// The inner race, turning with the shaft: the defect is at `φ_d + θ_s(t)`.
    Inner,
    /// The surface of one rolling element (0-based `ball`, at `θ_c + 2π ball / z`),
    /// spinning with the pure-rolling spin angle and carried round by the cage.
    Ball {
        /// Index of the ball (`0 ≤ ball < z`, checked when the model is built).
        ball: usize,
    },
}

impl Race {
    /// The races' labels (`outer`, `inner`, `ball`), as [`Race::label`] gives them and the
    /// file formats and flags spell them.
    pub const LABELS: [&'static str; 3] = ["outer", "inner", "ball"];

    /// A short label: `outer`, `inner` or `ball`.
    pub fn label(self) -> &'static str {
        match self {
            Race::Outer => Self::LABELS[0],
            Race::Inner => Self::LABELS[1],
            Race::Ball { .. } => Self::LABELS[2],
        }
    }

    /// The race of label `label` (one of [`Race::LABELS`]); `ball` is ball 0.
    pub fn from_label(label: &str) -> Option<Self> {
        [Race::Outer, Race::Inner, Race::Ball { ball: 0 }]
            .into_iter()
            .find(|r| r.label() == label)
    }
}

/// A defect: a profile placed on a race at an angular position.
#[derive(Debug, Clone)]
pub struct Defect {
    race: Race,
    position_rad: f64,
    profile: Arc<dyn DefectProfile>,
}

impl Defect {
    /// A defect of shape `profile` on `race` at `position_rad` (rad, from +x
    /// counter-clockwise), which means, per race:
    ///
    /// * [`Race::Outer`]: the defect's fixed centre (270° = `3π/2` is the bottom, on the
    ///   load line);
    /// * [`Race::Inner`]: the centre's angle at shaft angle 0 (`t = 0`); it turns with the
    ///   shaft, at `φ_d + θ_s(t)`;
    /// * [`Race::Ball`]: the direction in which the defect faces, seen from the ball's
    ///   centre, at cage angle 0 (`t = 0`): `2π ball / z` (the ball's own radial
    ///   direction) faces the outer race, `2π ball / z + π` the inner race.
    ///
    /// # Errors
    /// [`ModelError::Parameter`] (`defect_position_rad`) for a non-finite angle.
    pub fn new(
        race: Race,
        position_rad: f64,
        profile: Arc<dyn DefectProfile>,
    ) -> Result<Self, ModelError> {
        Ok(Self {
            race,
            position_rad: check::finite("defect_position_rad", position_rad)?,
            profile,
        })
    }

    /// A defect on the fixed outer race centred at `position_rad` (see [`Self::new`]).
    ///
    /// # Errors
    /// As [`Self::new`].
    pub fn outer<P: DefectProfile + 'static>(
        position_rad: f64,
        profile: P,
    ) -> Result<Self, ModelError> {
        Self::new(Race::Outer, position_rad, Arc::new(profile))
    }

    /// A defect on the inner race, centred at `position_rad` at `t = 0` (see [`Self::new`]).
    ///
    /// # Errors
    /// As [`Self::new`].
    pub fn inner<P: DefectProfile + 'static>(
        position_rad: f64,
        profile: P,
    ) -> Result<Self, ModelError> {
        Self::new(Race::Inner, position_rad, Arc::new(profile))
    }

    /// A defect on ball `ball`, facing `position_rad` at `t = 0` (see [`Self::new`]).
    ///
    /// # Errors
    /// As [`Self::new`].
    pub fn ball<P: DefectProfile + 'static>(
        ball: usize,
        position_rad: f64,
        profile: P,
    ) -> Result<Self, ModelError> {
        Self::new(Race::Ball { ball }, position_rad, Arc::new(profile))
    }

    /// The race.
    pub fn race(&self) -> Race {
        self.race
    }
    /// Angular position, rad.
    pub fn position_rad(&self) -> f64 {
        self.position_rad
    }
    /// The shape.
    pub fn profile(&self) -> &dyn DefectProfile {
        &*self.profile
    }
    /// The shape, shared.
    pub(crate) fn shared_profile(&self) -> &Arc<dyn DefectProfile> {
        &self.profile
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

/// Whether [`wrap_angle`]`(a)` may lie within `±span` (rad, `span < 3`): `false` only
/// where it certainly does not, so that a caller may skip the exact test (whose
/// `rem_euclid` is a library `fmod`) there and keep its result to the bit everywhere else.
///
/// The reduction `r = a − 2π·k`, `k` = `a/2π` rounded to an integer by adding and
/// subtracting `1.5·2⁵²` (no library call, no conversion), is within `2 ε |a|` of the exact
/// remainder (`ε` = 2.2e-16: the rounding of `2π·k`, the subtraction being exact, and that
/// of `a + π` in [`wrap_angle`]); the test's margin `1e-9 + 1e-14 |a|` is far above that.
/// Non-finite and huge angles (`|a| ≥ 1e12` rad) answer `true`: the exact test decides.
#[inline(always)]
pub(crate) fn may_wrap_within(a: f64, span: f64) -> bool {
    const TAU: f64 = 2.0 * PI;
    const ROUND: f64 = 6_755_399_441_055_744.0; // 1.5·2⁵²: x + ROUND − ROUND rounds x
    let m = a.abs();
    if m.is_nan() || m >= 1e12 {
        return true;
    }
    let k = (a * (1.0 / TAU) + ROUND) - ROUND;
    (a - TAU * k).abs() < span + 1e-9 + 1e-14 * m
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::drops::RaceDefects;
    use proptest::prelude::*;

    /// The Table I ball: R_b = 3.915 mm.
    const R_B: f64 = 3.915e-3;

    fn table_i() -> EdgeRadius {
        EdgeRadius::new(4e-3, 0.4e-3, 0.5e-3).unwrap()
    }

    #[test]
    fn table_i_caps() {
        // hand calculation: chord sag 3.915 − √(3.915² − 2²) = 0.54941 mm,
        // edge-limited 4.415 − √(4.415² − 2²) = 0.47898 mm, both above h_d = 0.4 mm
        let p = table_i();
        assert!((p.chord_depth_m(R_B) - 0.549_41e-3).abs() < 1e-8);
        assert!((p.edge_limited_depth_m(R_B) - 0.478_98e-3).abs() < 1e-8);
        // h = h_d where (R_b + r_d)(1 − cos β) >= h_d: |s| < 2 − √(4.415² − 4.015²) = 0.1638 mm
        assert_eq!(p.ball_centre_drop(0.16e-3, R_B).0, 0.4e-3);
        assert!(p.ball_centre_drop(0.17e-3, R_B).0 < 0.4e-3);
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
                let (hm, hp) = (p.ball_centre_drop(s - e, R_B).0, p.ball_centre_drop(s + e, R_B).0);
                let (h, dh) = p.ball_centre_drop(s, R_B);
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

        /// The cheap pre-test never rejects an angle that the exact test accepts: angles
        /// from −1e6 to 1e6 rad and spans up to π/2, drawn near the span's edges (where
        /// a wrong reduction would show) and anywhere; and it rejects most angles far
        /// from the span (it is a useful test, not `true` always).
        #[test]
        fn wrap_pre_test_never_rejects_an_angle_within_the_span(
            turns in -160_000i64..160_000, span in 1e-6f64..1.5,
            edge in -1e-9f64..1e-9, side in 0usize..2, any in -1e6f64..1e6,
        ) {
            let sign = [1.0, -1.0][side];
            let near = 2.0 * PI * turns as f64 + sign * (span + edge);
            for a in [near, any, any - 2.0 * PI * any.signum()] {
                if wrap_angle(a).abs() < span {
                    prop_assert!(may_wrap_within(a, span), "{a} {span}");
                }
                if (wrap_angle(a).abs() - span) > 1e-6 {
                    prop_assert!(!may_wrap_within(a, span), "{a} {span}");
                }
            }
            // non-finite and huge angles are left to the exact test
            for a in [f64::NAN, f64::INFINITY, -f64::INFINITY, 3e12] {
                prop_assert!(may_wrap_within(a, span));
            }
        }
    }

    #[test]
    fn defect_angle_conversion() {
        let d = Defect::outer(1.5 * PI, table_i()).unwrap();
        let races = RaceDefects::new(Race::Outer, &[d], 0.023, R_B, 9).unwrap();
        let depth_at = |theta: f64| {
            // ball 0 at `theta`
            let (mut h, mut dh) = ([0.0; 9], [0.0; 9]);
            races.deepest_drops(theta, &mut h, &mut dh);
            h[0]
        };
        // a ball at 270° + 1 full turn sits on the defect centre
        assert_eq!(depth_at(1.5 * PI + 2.0 * PI), 0.4e-3);
        assert_eq!(depth_at(0.5 * PI), 0.0);
        // an opening wider than the ball is named when the model is built
        let wide = Defect::outer(0.0, EdgeRadius::new(10e-3, 1e-4, 0.0).unwrap()).unwrap();
        let e = RaceDefects::new(Race::Outer, &[wide], 0.023, 3e-3, 9).unwrap_err();
        assert!(matches!(
            e,
            ModelError::Parameter(ParameterError {
                name: "defect_length_m",
                ..
            })
        ));
        let r = Rectangular::new(2e-3, 1e-4).unwrap();
        assert_eq!(r.ball_centre_drop(0.9e-3, R_B), (1e-4, 0.0));
        assert_eq!(r.ball_centre_drop(1.1e-3, R_B), (0.0, 0.0));
        let hs = HalfSine::new(2e-3, 1e-4).unwrap();
        assert!((hs.ball_centre_drop(0.0, R_B).0 - 1e-4).abs() < 1e-18);
        assert!((hs.ball_centre_drop(0.5e-3, R_B).0 - 1e-4 * (PI / 4.0).cos()).abs() < 1e-18);
        assert!(Defect::outer(f64::NAN, table_i()).is_err());
    }
}
