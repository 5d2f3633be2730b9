//! Where the defects are at an instant: the balls on each race's defects, and the drops
//! `h` (m) and drop rates `ḣ` (m/s) they put into each ball's two contacts (formulas per
//! race in [`crate::defect`]).
//!
//! # Finding the balls on a race defect
//!
//! Ball `i` sits at `θ_i = θ_c + 2πi/z`, so its angle relative to a race is
//! `α_i = α_0 + 2πi/z` with `α_0 = θ_c` on the outer race and `α_0 = θ_c − θ_s` on the
//! inner race (which turns with the shaft). `α_i − φ_d = α_0 + 2πj/z − φ_d` for the
//! integers `j` (`i = j mod z`) that put the difference within the defect's half-angle `β`
//! (slightly widened): `j` from `⌈(φ_d − α_0 − β) z/2π⌉` to `⌊(φ_d − α_0 + β) z/2π⌋`
//! (`RaceDefects::deepest_drops`). No trigonometry, a few operations per defect, and the
//! profile is evaluated only for the balls on it. This is the one algorithm for the drops
//! of both races: the right-hand side, the energies, the contact outputs and the static
//! equilibrium all call it. Overlapping defects of one race: the deeper drop counts.
//!
//! # Ball defects
//!
//! A defect on ball `k` faces `β = β₀ − ρ θ_c` from the ball's radial direction; it is
//! evaluated on the outer contact when `β` is within its half-angle of 0 and on the inner
//! contact when within it of `π` (`BallDefects`). Its drop joins the race defects' drops
//! of that contact (the deeper one counts). The exact wrap of `β` (a library `fmod`) is
//! formed only where a cheap, conservative reduction (`crate::defect::may_wrap_within`)
//! finds the defect near a race, so the drops are those of the exact test to the bit.
//! With a wandering spin axis ([`crate::axis_wander`]) its drop is scaled by the share of
//! the spot inside the contact band at that instant.
//!
//! # Which contacts may have a drop now
//!
//! `DefectDrops::inner_may_act` answers, before any drop is evaluated, whether some
//! inner contact may have a drop at this instant: a ball within a search span of an
//! inner-race defect, or a ball defect near facing the inner race. Where it says no,
//! every inner drop is zero, and the right-hand side takes its variant without inner
//! drops (with zero drops both variants give the same numbers to the bit).

use std::f64::consts::PI;
use std::sync::Arc;

use crate::axis_wander::{band_share, BallAxisWander};
use crate::defect::{may_wrap_within, wrap_angle, Defect, DefectProfile, Race};
use crate::error::ModelError;
use crate::surface::SurfaceDrops;
use bearing_kinematics::{Geometry, ParameterError};

/// One defect as the ball search needs it.
#[derive(Debug, Clone)]
struct Placed {
    /// `φ_d` wrapped to `(−π, π]`, rad.
    position: f64,
    /// Half-angle of the arc searched for balls (the defect's half-length over the raceway
    /// radius, slightly widened), rad.
    span: f64,
    profile: Arc<dyn DefectProfile>,
}

/// The defects of one race, cached when the model is built, with what the search for the
/// balls on them needs (see the module docs).
#[derive(Debug, Clone)]
pub(crate) struct RaceDefects {
    /// Raceway radius `R_race` (arc length `s = R_race Δθ`), m.
    radius: f64,
    /// Radius of the balls that meet the defects, m.
    ball_radius: f64,
    /// `z`, `2π/z` and `z/2π`.
    n_balls: usize,
    step: f64,
    inv_step: f64,
    placed: Vec<Placed>,
}

impl RaceDefects {
    /// The defects of `race` among `defects`, on a raceway of radius `radius_m` met by `z`
    /// balls of radius `ball_radius_m`.
    ///
    /// # Errors
    /// [`ModelError::Parameter`]: `defect_length_m` for a defect longer than the raceway's
    /// circumference, or what the profile's [`DefectProfile::check_ball_radius`] rejects.
    pub(crate) fn new(
        race: Race,
        defects: &[Defect],
        radius_m: f64,
        ball_radius_m: f64,
        n_balls: usize,
    ) -> Result<Self, ModelError> {
        let mut placed = Vec::new();
        for def in defects.iter().filter(|d| d.race() == race) {
            let half_length = def.profile().half_length_m();
            let half = half_length / radius_m;
            if half >= PI {
                return Err(ParameterError::new(
                    "defect_length_m",
                    2.0 * half_length,
                    "longer than the raceway circumference",
                )
                .into());
            }
            def.profile().check_ball_radius(ball_radius_m)?;
            placed.push(Placed {
                position: wrap_angle(def.position_rad()),
                // a little wider than the defect: the search must never miss a ball in it
                span: (half * (1.0 + 1e-9) + 1e-12).min(PI),
                profile: Arc::clone(def.shared_profile()),
            });
        }
        Ok(Self {
            radius: radius_m,
            ball_radius: ball_radius_m,
            n_balls,
            step: 2.0 * PI / n_balls as f64,
            inv_step: n_balls as f64 / (2.0 * PI),
            placed,
        })
    }

    /// True if the race has no defect.
    #[inline(always)]
    pub(crate) fn is_empty(&self) -> bool {
        self.placed.is_empty()
    }

    /// Writes the drop `h` (m) and `dh/dα` (m/rad) of every ball into `h[i]`, `dh[i]`
    /// (zero for the balls on no defect; the deeper one where defects overlap), for the
    /// angle `ball0_angle` (rad) of ball 0 relative to the race (`θ_c` for the fixed outer
    /// race, `θ_c − θ_s` for the inner race). `h` and `dh` have one entry per ball.
    #[inline(always)]
    pub(crate) fn deepest_drops(&self, ball0_angle: f64, h: &mut [f64], dh: &mut [f64]) {
        h.fill(0.0);
        dh.fill(0.0);
        self.for_each_drop(ball0_angle, |i, hh, dd| deeper(h, dh, i, hh, dd));
    }

    /// True if some ball may be on a defect (within its search span) for the angle
    /// `ball0_angle` (rad) of ball 0 relative to the race: where this is false,
    /// [`Self::deepest_drops`] writes zeros only.
    #[inline(always)]
    pub(crate) fn may_meet_a_ball(&self, ball0_angle: f64) -> bool {
        self.placed
            .iter()
            .any(|d| self.balls_on(d, ball0_angle).1 > 0)
    }

    /// The balls within the search span of defect `d` for ball 0 at `ball0_angle` (rad)
    /// relative to the race: `(j_lo, count, base)`, the first unwrapped ball index `j`
    /// (ball `j mod z`), how many follow, and `base = φ_d − α_0` (rad).
    #[inline(always)]
    fn balls_on(&self, d: &Placed, ball0_angle: f64) -> (i64, i64, f64) {
        let inv_step = self.inv_step;
        let base = d.position - ball0_angle;
        let (lo, hi) = ((base - d.span) * inv_step, (base + d.span) * inv_step);
        if !(lo.is_finite() && hi.is_finite()) {
            return (0, 0, base); // a non-finite cage angle meets no defect
        }
        // ⌈lo⌉ and ⌊hi⌋ by truncation (`ceil`/`floor` are library calls on the
        // baseline x86-64 target); the span is at most π, so at most z/2 + 1 balls
        let (t_lo, t_hi) = (lo as i64, hi as i64);
        let j_lo = t_lo.saturating_add(i64::from((t_lo as f64) < lo));
        let j_hi = t_hi.saturating_sub(i64::from((t_hi as f64) > hi));
        let count = j_hi
            .saturating_sub(j_lo)
            .saturating_add(1)
            .clamp(0, self.n_balls as i64 + 1);
        (j_lo, count, base)
    }

    /// Calls `f(i, h, dh/dθ)` for every ball `i` within the span of a defect (a ball in
    /// several defects: once per defect).
    #[inline(always)]
    fn for_each_drop(&self, ball0_angle: f64, mut f: impl FnMut(usize, f64, f64)) {
        let z = self.n_balls;
        let step = self.step;
        for d in &self.placed {
            let (j_lo, count, base) = self.balls_on(d, ball0_angle);
            if count == 0 {
                continue;
            }
            let mut i = j_lo.rem_euclid(z as i64) as usize;
            for j in j_lo..j_lo.saturating_add(count) {
                let (h, dh) = d
                    .profile
                    .ball_centre_drop(self.radius * (j as f64 * step - base), self.ball_radius);
                f(i, h, dh * self.radius);
                i = if i + 1 == z { 0 } else { i + 1 };
            }
        }
    }
}

/// Which contact of its ball a ball defect meets.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Facing {
    Outer,
    Inner,
}

/// One defect on a ball, as the evaluation needs it.
#[derive(Debug, Clone)]
struct BallDefect {
    ball: usize,
    /// `β₀`: the direction the defect faces at cage angle 0, from the ball's radial
    /// direction, rad.
    beta0: f64,
    /// Half-angle on the ball, rad (slightly widened, below π/2).
    span: f64,
    profile: Arc<dyn DefectProfile>,
}

/// The defects on balls, cached when the model is built (module docs).
#[derive(Debug, Clone)]
pub(crate) struct BallDefects {
    list: Vec<BallDefect>,
    /// Ball radius `R_b` (arc length on the ball `s = R_b β`), m.
    ball_radius: f64,
    /// Spin ratio `ρ = dψ/dθ_c = BSF/FTF`.
    spin_ratio: f64,
    /// Radii of relative curvature of the ball and the outer / inner race, m.
    rolling_out: f64,
    rolling_in: f64,
    /// The wandering spin axis, if any, and the contact bands' half-widths (outer, inner).
    wander: Option<Wander>,
}

/// The balls' wandering spin axis as the drops need it: the process and the half-widths
/// (m) of the outer and the inner contact band ([`crate::axis_wander`]).
pub(crate) type Wander = (BallAxisWander, [f64; 2]);

impl BallDefects {
    /// The defects on balls among `defects`, for `geometry`.
    ///
    /// # Errors
    /// [`ModelError::Parameter`]: `defect_ball` for a ball index not below `z`,
    /// `defect_length_m` for a defect longer than half the ball's circumference, or what
    /// the profile's [`DefectProfile::check_ball_radius`] rejects for either race.
    fn new(
        defects: &[Defect],
        geometry: &Geometry,
        wander: Option<Wander>,
    ) -> Result<Self, ModelError> {
        let z = geometry.n_balls();
        let rb = 0.5 * geometry.ball_diameter_m();
        let m = geometry.fault_multiples();
        let rolling_out = 1.0 / (1.0 / rb - 1.0 / geometry.outer_raceway_radius_m());
        let rolling_in = 1.0 / (1.0 / rb + 1.0 / geometry.inner_raceway_radius_m());
        let mut list = Vec::new();
        for d in defects {
            let Race::Ball { ball } = d.race() else {
                continue;
            };
            if ball >= z {
                return Err(ParameterError::new(
                    "defect_ball",
                    ball as f64,
                    "a ball index below the number of balls",
                )
                .into());
            }
            let half_length = d.profile().half_length_m();
            let half = half_length / rb;
            if half >= 0.5 * PI {
                return Err(ParameterError::new(
                    "defect_length_m",
                    2.0 * half_length,
                    "at most half the ball's circumference",
                )
                .into());
            }
            d.profile().check_ball_radius(rolling_out)?;
            d.profile().check_ball_radius(rolling_in)?;
            list.push(BallDefect {
                ball,
                beta0: d.position_rad() - 2.0 * PI * ball as f64 / z as f64,
                span: half * (1.0 + 1e-9) + 1e-12,
                profile: Arc::clone(d.shared_profile()),
            });
        }
        Ok(Self {
            list,
            ball_radius: rb,
            spin_ratio: m.bsf / m.ftf,
            rolling_out,
            rolling_in,
            wander: wander.filter(|(w, _)| !w.is_zero()),
        })
    }

    /// The angle (rad, unwrapped) from the direction `facing`'s race lies in to where
    /// defect `d` faces at cage angle `cage` (rad): `β₀ − ρ θ_c` (outer), less `π` (inner).
    #[inline(always)]
    fn facing_angle(&self, d: &BallDefect, cage: f64, facing: Facing) -> f64 {
        let offset = match facing {
            Facing::Outer => 0.0,
            Facing::Inner => PI,
        };
        d.beta0 - self.spin_ratio * cage - offset
    }

    /// True if some ball defect may face `facing`'s race at cage angle `cage` (rad):
    /// where this is false, [`Self::for_each_drop`] finds no drop.
    #[inline(always)]
    fn may_face(&self, cage: f64, facing: Facing) -> bool {
        self.list
            .iter()
            .any(|d| may_wrap_within(self.facing_angle(d, cage, facing), d.span))
    }

    /// Calls `f(ball, h, dh/dθ_c)` for every ball defect facing `facing`'s race at cage
    /// angle `cage` (rad).
    fn for_each_drop(&self, cage: f64, facing: Facing, mut f: impl FnMut(usize, f64, f64)) {
        let rolling = match facing {
            Facing::Outer => self.rolling_out,
            Facing::Inner => self.rolling_in,
        };
        for d in &self.list {
            let a = self.facing_angle(d, cage, facing);
            // the exact wrap only near the race (module docs)
            if !may_wrap_within(a, d.span) {
                continue;
            }
            let beta = wrap_angle(a);
            if beta.abs() < d.span {
                let (h, dh) = d.profile.ball_centre_drop(self.ball_radius * beta, rolling);
                // dβ/dθ_c = −ρ
                let rate = -dh * self.ball_radius * self.spin_ratio;
                match &self.wander {
                    None => f(d.ball, h, rate),
                    Some((w, half_widths)) => {
                        // the share of the spot in the contact band (crate::axis_wander)
                        let band = half_widths[usize::from(facing == Facing::Inner)];
                        let (lat, lat_rate) = w.latitude_and_slope(cage);
                        let (s, c) = lat.sin_cos();
                        let width = 2.0 * d.profile.half_length_m();
                        let (g, dg) = band_share(self.ball_radius * s, width, band);
                        let g_rate = dg * self.ball_radius * c * lat_rate;
                        f(d.ball, g * h, g * rate + h * g_rate);
                    }
                }
            }
        }
    }
}

/// Every defect of a model, by the contact it acts on.
#[derive(Debug, Clone)]
pub(crate) struct DefectDrops {
    pub(crate) outer: RaceDefects,
    pub(crate) inner: RaceDefects,
    balls: BallDefects,
    /// The rough and wavy surfaces, if any ([`crate::surface`]): their drops add to the
    /// defects'.
    surface: Option<SurfaceDrops>,
}

impl DefectDrops {
    /// The defects of `defects` for `geometry`.
    ///
    /// # Errors
    /// As `RaceDefects::new` and `BallDefects::new`.
    pub(crate) fn new(
        defects: &[Defect],
        geometry: &Geometry,
        wander: Option<Wander>,
        surface: Option<SurfaceDrops>,
    ) -> Result<Self, ModelError> {
        let z = geometry.n_balls();
        let rb = 0.5 * geometry.ball_diameter_m();
        Ok(Self {
            outer: RaceDefects::new(
                Race::Outer,
                defects,
                geometry.outer_raceway_radius_m(),
                rb,
                z,
            )?,
            inner: RaceDefects::new(
                Race::Inner,
                defects,
                geometry.inner_raceway_radius_m(),
                rb,
                z,
            )?,
            balls: BallDefects::new(defects, geometry, wander)?,
            surface,
        })
    }

    /// The balls' wandering spin axis, if any.
    pub(crate) fn ball_axis_wander(&self) -> Option<BallAxisWander> {
        self.balls.wander.map(|(w, _)| w)
    }

    /// True if some defect acts on the outer contacts.
    #[inline(always)]
    pub(crate) fn has_outer(&self) -> bool {
        !(self.outer.is_empty() && self.balls.list.is_empty())
            || self.surface.as_ref().is_some_and(SurfaceDrops::has_outer)
    }
    /// True if some defect acts on the inner contacts.
    #[inline(always)]
    pub(crate) fn has_inner(&self) -> bool {
        !(self.inner.is_empty() && self.balls.list.is_empty()) || self.inner_surface()
    }

    /// True if a rough or wavy surface acts on the inner contacts (always, then).
    #[inline(always)]
    fn inner_surface(&self) -> bool {
        self.surface.as_ref().is_some_and(SurfaceDrops::has_inner)
    }

    /// True if some inner contact may have a drop at cage angle `cage` and shaft angle
    /// `shaft` (rad; module docs): where this is false, [`Self::inner_drops`] writes zero
    /// drops only. (Not inlined: it stays out of the ball loop's registers.)
    #[inline(never)]
    pub(crate) fn inner_may_act(&self, [cage, shaft]: [f64; 2]) -> bool {
        self.inner_surface()
            || self.inner.may_meet_a_ball(cage - shaft)
            || self.balls.may_face(cage, Facing::Inner)
    }

    /// The outer contacts' drops `h[i]` (m) and their slopes `dh[i]` against the cage
    /// angle (m/rad; `ḣ = dh · ω_c`) at cage angle `cage` (rad).
    #[inline(always)]
    pub(crate) fn outer_drops(&self, cage: f64, h: &mut [f64], dh: &mut [f64]) {
        self.outer.deepest_drops(cage, h, dh);
        self.balls
            .for_each_drop(cage, Facing::Outer, |i, hh, dd| deeper(h, dh, i, hh, dd));
        if let Some(s) = &self.surface {
            s.add_outer(cage, h, dh);
        }
    }

    /// The inner contacts' drops `h[i]` (m) and drop rates `rate[i]` (m/s) at cage angle
    /// `cage` and shaft angle `shaft` (rad), cage and shaft speeds `cage_speed`,
    /// `shaft_speed` (rad/s).
    #[inline(always)]
    pub(crate) fn inner_drops(
        &self,
        [cage, shaft]: [f64; 2],
        [cage_speed, shaft_speed]: [f64; 2],
        h: &mut [f64],
        rate: &mut [f64],
    ) {
        // the inner race turns with the shaft: ball 0 at θ_c − θ_s relative to it
        self.inner.deepest_drops(cage - shaft, h, rate);
        let relative_speed = cage_speed - shaft_speed;
        for r in rate.iter_mut() {
            *r *= relative_speed;
        }
        self.balls.for_each_drop(cage, Facing::Inner, |i, hh, dd| {
            deeper(h, rate, i, hh, dd * cage_speed)
        });
        if let Some(s) = &self.surface {
            s.add_inner([cage, shaft], [cage_speed, shaft_speed], h, rate);
        }
    }
}

/// Keeps the deeper of the drop in `h[i]`, `d[i]` and the drop `hh`, `dd`.
#[inline(always)]
fn deeper(h: &mut [f64], d: &mut [f64], i: usize, hh: f64, dd: f64) {
    if hh > h[i] {
        h[i] = hh;
        d[i] = dd;
    }
}

#[cfg(test)]
mod tests {
    use crate::defect::{wrap_angle, Defect, EdgeRadius, HalfSine, Race};
    use crate::presets;
    use std::f64::consts::PI;

    /// The inner contacts' drops against a direct evaluation at each ball's own angle
    /// relative to the turning race (`θ_i − θ_s − φ`, wrapped by `rem_euclid`), and the
    /// ball defect's against the angle between the defect's direction in the fixed frame
    /// (`θ_k + β₀ − ρ θ_c`) and the ball's outward or inward direction: overlapping inner
    /// defects, shaft and cage angles up to hundreds of radians, rates from the speeds.
    /// A wandering spin axis (crate::axis_wander) only ever lowers the pit's drop (the
    /// share in the band is at most 1), takes it to zero for part of the time, leaves the
    /// race defects alone, and its rate is the derivative of the drop in the cage angle.
    #[test]
    fn a_wandering_axis_makes_the_ball_pit_strike_less_often() {
        use crate::BallAxisWander;
        let pit = Defect::ball(0, 0.0, EdgeRadius::new(0.5e-3, 0.28e-3, 0.0).unwrap()).unwrap();
        let outer = Defect::outer(1.5 * PI, EdgeRadius::new(1e-3, 1e-4, 0.0).unwrap()).unwrap();
        let build = |rms: f64| {
            presets::cwru_6205_builder()
                .unwrap()
                .with_load_n(45.0)
                .unwrap()
                .with_defect(pit.clone())
                .unwrap()
                .with_defect(outer.clone())
                .unwrap()
                .with_ball_axis_wander(BallAxisWander::new(rms, 9).unwrap())
                .unwrap()
                .build()
                .unwrap()
        };
        let (fixed, wandering) = (build(0.0), build(30.0));
        assert_eq!(fixed.ball_axis_wander(), None); // a zero rms is the fixed axis
        let z = fixed.n_balls();
        let (mut h0, mut d0, mut h1, mut d1) =
            (vec![0.0; z], vec![0.0; z], vec![0.0; z], vec![0.0; z]);
        let (mut hits_fixed, mut hits_wandering) = (0, 0);
        for k in 0..400_000 {
            let cage = 1e-4 * k as f64;
            fixed.defect_drops().outer_drops(cage, &mut h0, &mut d0);
            wandering.defect_drops().outer_drops(cage, &mut h1, &mut d1);
            assert!(h1[0] <= h0[0] + 1e-18, "cage {cage}: {} > {}", h1[0], h0[0]);
            for i in 1..z {
                assert_eq!(
                    (h1[i], d1[i]),
                    (h0[i], d0[i]),
                    "the outer-race pit is untouched"
                );
            }
            hits_fixed += usize::from(h0[0] > 0.0);
            hits_wandering += usize::from(h1[0] > 0.0);
            if k % 997 == 0 && h1[0] > 0.0 {
                let e = 1e-9;
                let (mut hp, mut hm, mut dd) = (vec![0.0; z], vec![0.0; z], vec![0.0; z]);
                wandering
                    .defect_drops()
                    .outer_drops(cage + e, &mut hp, &mut dd);
                wandering
                    .defect_drops()
                    .outer_drops(cage - e, &mut hm, &mut dd);
                let fd = (hp[0] - hm[0]) / (2.0 * e);
                assert!(
                    (d1[0] - fd).abs() < 1e-3 * (1e-6 + fd.abs()),
                    "{} vs {fd}",
                    d1[0]
                );
            }
        }
        assert!(hits_fixed > 1000);
        assert!(
            hits_wandering < hits_fixed * 3 / 4,
            "{hits_wandering} of {hits_fixed}"
        );
    }

    #[test]
    fn inner_and_ball_drops_match_a_direct_evaluation() {
        let inner = [
            Defect::inner(1.5 * PI, EdgeRadius::new(2e-3, 0.1e-3, 0.2e-3).unwrap()).unwrap(),
            Defect::inner(-2.0, HalfSine::new(4e-3, 2e-5).unwrap()).unwrap(),
        ];
        let ball = Defect::ball(4, 1.0, HalfSine::new(1e-3, 3e-5).unwrap()).unwrap();
        let mut b = presets::cwru_6205_builder().unwrap();
        for d in inner.iter().chain([&ball]) {
            b = b.with_defect(d.clone()).unwrap();
        }
        let m = b.build().unwrap();
        let g = *m.geometry();
        let (z, rb) = (g.n_balls(), g.ball_radius_m());
        let (r_i, r_o) = (g.inner_raceway_radius_m(), g.outer_raceway_radius_m());
        let rho = g.fault_multiples().bsf / g.fault_multiples().ftf;
        let (wc, ws) = (m.cage_speed_rad_s(), m.shaft_speed_rad_s());
        let profile = |d: &Defect, s: f64, r: f64| d.profile().ball_centre_drop(s, r);
        let (mut h, mut rate, mut ho, mut dho) =
            (vec![0.0; z], vec![0.0; z], vec![0.0; z], vec![0.0; z]);
        let (mut inner_hits, mut ball_hits) = (0, [0, 0]);
        for k in 0..3000 {
            let cage = -30.0 + 0.1173 * k as f64;
            let shaft = cage / g.cage_ratio() + 0.37 * (k as f64).sin();
            m.defect_drops()
                .inner_drops([cage, shaft], [wc, ws], &mut h, &mut rate);
            m.defect_drops().outer_drops(cage, &mut ho, &mut dho);
            for i in 0..z {
                let theta = cage + 2.0 * PI * i as f64 / z as f64;
                // inner race: the deeper of the two defects, at θ_i − θ_s − φ
                let mut best = (0.0, 0.0);
                for d in &inner {
                    let a = (theta - shaft - d.position_rad() + PI).rem_euclid(2.0 * PI) - PI;
                    let (hh, dd) = profile(d, r_i * a, rb);
                    if hh > best.0 {
                        best = (hh, dd * r_i * (wc - ws));
                    }
                }
                let (mut h_out, mut dh_out) = (0.0, 0.0);
                if i == 4 {
                    // the pit's direction and the ball's outward (inward) direction
                    let facing =
                        theta + (ball.position_rad() - 2.0 * PI * 4.0 / z as f64) - rho * cage;
                    let r_out_eq = 1.0 / (1.0 / rb - 1.0 / r_o);
                    let r_in_eq = 1.0 / (1.0 / rb + 1.0 / r_i);
                    let out = wrap_angle(facing - theta);
                    let inw = wrap_angle(facing - theta - PI);
                    let (hh, dd) = profile(&ball, rb * out, r_out_eq);
                    (h_out, dh_out) = (hh, -dd * rb * rho);
                    let (hi, di) = profile(&ball, rb * inw, r_in_eq);
                    if hi > best.0 {
                        best = (hi, -di * rb * rho * wc);
                    }
                    ball_hits[0] += usize::from(hh > 0.0);
                    ball_hits[1] += usize::from(hi > 0.0);
                }
                assert!(
                    (h[i] - best.0).abs() <= 1e-13,
                    "cage {cage}, ball {i}: h {} vs {}",
                    h[i],
                    best.0
                );
                assert!(
                    (rate[i] - best.1).abs() <= 1e-9 * (1.0 + best.1.abs()),
                    "rate {} vs {}",
                    rate[i],
                    best.1
                );
                assert!((ho[i] - h_out).abs() <= 1e-13 && (dho[i] - dh_out).abs() <= 1e-10);
                inner_hits += usize::from(best.0 > 0.0 && i != 4);
            }
        }
        assert!(
            inner_hits > 1000 && ball_hits[0] > 20 && ball_hits[1] > 20,
            "{inner_hits} {ball_hits:?}"
        );
        // a ball defect on a ball the bearing does not have, or longer than half the ball
        let bad = |d: Defect| {
            presets::cwru_6205_builder()
                .unwrap()
                .with_defect(d)
                .unwrap()
                .build()
        };
        assert!(bad(Defect::ball(9, 0.0, HalfSine::new(1e-3, 1e-5).unwrap()).unwrap()).is_err());
        assert!(bad(Defect::ball(0, 0.0, HalfSine::new(13e-3, 1e-5).unwrap()).unwrap()).is_err());
        assert_eq!(Race::Ball { ball: 2 }.label(), "ball");
    }
}
