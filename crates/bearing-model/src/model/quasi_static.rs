//! Quasi-static (massless) rolling elements: each ball a nonlinear spring and damper
//! between the races, its inner and outer contact in series.
//!
//! [`RollingElements`] chooses the model of the balls ([`crate::ModelBuilder::with_rolling_elements`]):
//! [`RollingElements::Inertial`] (the default, a radial degree of freedom and the mass
//! `m_b` per ball, [`crate::kernel`]) or [`RollingElements::QuasiStatic`] (no ball degrees
//! of freedom, this module; `docs/model.md` §15).
//!
//! # One ball
//!
//! Ball `i` at `θ_i = θ_c + 2πi/z`, `e_i = (cos θ_i, sin θ_i)`, `n_i = (−sin θ_i, cos θ_i)`;
//! the inner race at `s = r − r_h` (m) relative to the outer race (`r_h = 0` for a rigid
//! housing). Total approach of the two contacts (m, positive = compression), linearised
//! in `s` (Harris' load distribution; `docs/model.md` §15 for why):
//!
//! `δ_i = s·e_i + (R_i + D − R_o) − h_i,in − h_i,out = s·e_i − P_d/2 − h_i`
//!
//! (`P_d` the diametral clearance of [`crate::Geometry`], `h` the drops the defects put
//! into the ball's inner and outer contact, `crate::drops`). Its rate (m/s):
//! `δ̇_i = ṡ·e_i + ω_c s·n_i − ḣ_i` (the relative part `ṡ·e_i`, the rolling over the
//! displaced ring `ω_c s·n_i`, the moving defects `ḣ_i`). Force along `e_i` (N):
//! elastic `E_i = K δ_i^n` ([`crate::ContactLaw::compressed_force`]) with the series
//! stiffness `K = (K_i^(−1/n) + K_o^(−1/n))^(−n)` ([`crate::contact::series_stiffness`]),
//! total `N_i = max(0, E_i + c δ̇_i)` while `δ_i > 0` (the damper never pulls), zero
//! otherwise, with the equivalent damper `c = a_i² c + a_o² c` of the two contact
//! dampers of the inertial model ([`crate::contact::series_damping`]; `a_i`, `a_o` the
//! shares of the approach, [`crate::contact::series_share`]).
//!
//! # Equations of motion
//!
//! `M r̈ = −K_s r − C_s ṙ − Σ N_i e_i − W ŷ`; with a housing the housing feels `+Σ N_i e_i`
//! (equal and opposite) and its mass matrix is `m_h I` (no balls ride on it);
//! `θ̇_c = ω_c`, `θ̇_s = ω_s`. Potential `V = Σ K/(n+1) δ_i,+^(n+1)` (J), so `E_i e_i =
//! ∂V/∂s`; the Jacobi integral `h = T + U` obeys `dh/dt = ∂U/∂t − P − W ẏ` with
//! `∂U/∂t = Σ E_i (ω_c s·n_i − ḣ_i)` and `P = C_s |ṙ|² + Σ (N_i − E_i) ṡ·e_i` (+ the
//! housing's links), [`crate::Energies`].
//!
//! This module holds the one definition of a quasi-static ball (`SeriesContact::ball`);
//! the right-hand side built on it is in [`crate::kernel`] (next to the inertial one),
//! its energies and generalised forces in [`crate::energies`], its switching functions
//! in [`crate::outputs`].

use super::ball::Ring;
use crate::contact::ContactLaw;

/// How the rolling elements are modelled.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum RollingElements {
    /// Each ball a body of mass `m_b` with a radial degree of freedom between its two
    /// contacts (the default; `docs/model.md` §4).
    #[default]
    Inertial,
    /// Massless balls: each ball's two contacts in series, a function of the races'
    /// relative position (no ball degrees of freedom, no ball mode, no centrifugal force;
    /// `docs/model.md` §15).
    QuasiStatic,
}

impl RollingElements {
    /// The label of tables, specs and metadata: `inertial`, `quasi_static`.
    pub fn name(self) -> &'static str {
        match self {
            RollingElements::Inertial => "inertial",
            RollingElements::QuasiStatic => "quasi_static",
        }
    }

    /// The setting of a label ([`RollingElements::name`]; `-` for `_` accepted), `None`
    /// for another text.
    pub fn from_name(name: &str) -> Option<Self> {
        match name.replace('-', "_").as_str() {
            "inertial" => Some(RollingElements::Inertial),
            "quasi_static" => Some(RollingElements::QuasiStatic),
            _ => None,
        }
    }
}

/// The constants of the quasi-static balls, derived when the model is built.
#[derive(Debug, Clone)]
pub(crate) struct SeriesContact {
    /// Series stiffness `K` of a ball's two contacts, N/m^n.
    pub k: f64,
    /// Equivalent damper `c` of the two contact dampers, N·s/m.
    pub damping: f64,
    /// `R_i + D − R_o = −P_d/2`, m.
    pub offset: f64,
    /// Share `a_i` of the inner contact in the approach (the outer's is `1 − a_i`).
    pub inner_share: f64,
}

/// Approach, rates and forces of one quasi-static ball (rates and forces zero out of
/// contact).
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct SeriesBall {
    /// Total approach `δ`, m.
    pub delta: f64,
    /// `ṡ·e`, the part of `δ̇` due to the velocities, m/s.
    pub rate_rel: f64,
    /// `∂δ/∂t = ω_c s·n − ḣ` at fixed `s`, m/s.
    pub rate_explicit: f64,
    /// Elastic force `E = K δ^n`, N.
    pub elastic: f64,
    /// Total force `N = max(0, E + c δ̇)`, N.
    pub force: f64,
}

impl SeriesContact {
    /// The one definition of a quasi-static ball (module docs): the inner race at `s`
    /// relative to the outer race, the ball's direction `(c, sn)`, the cage speed `w`
    /// (rad/s), the total drop `h` (m) and its rate `h_rate` (m/s).
    #[inline(always)]
    pub(crate) fn ball(
        &self,
        law: ContactLaw,
        s: Ring,
        (c, sn): (f64, f64),
        w: f64,
        (h, h_rate): (f64, f64),
    ) -> SeriesBall {
        let delta = s.x * c + s.y * sn + self.offset - h;
        let mut b = SeriesBall {
            delta,
            ..SeriesBall::default()
        };
        if delta > 0.0 {
            b.rate_rel = s.xd * c + s.yd * sn;
            b.rate_explicit = w * (s.y * c - s.x * sn) - h_rate;
            b.elastic = law.compressed_force(self.k, delta);
            b.force = (b.elastic + self.damping * (b.rate_rel + b.rate_explicit)).max(0.0);
        }
        b
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for r in [RollingElements::Inertial, RollingElements::QuasiStatic] {
            assert_eq!(RollingElements::from_name(r.name()), Some(r));
        }
        assert_eq!(
            RollingElements::from_name("quasi-static"),
            Some(RollingElements::QuasiStatic)
        );
        assert_eq!(RollingElements::from_name("massless"), None);
    }
    use crate::presets;

    /// The ball's rates are the time derivatives of its approach along the motion
    /// `s + ṡ t`, `θ + ω t`, with a drop `h(θ)` moving with the ball (finite differences).
    #[test]
    fn series_rates_are_the_approach_derivatives() {
        let m = presets::cwru_6205_builder()
            .unwrap()
            .with_rolling_elements(RollingElements::QuasiStatic)
            .unwrap()
            .build()
            .unwrap();
        let k = &m.series;
        let law = m.contacts.law;
        let w = 80.0;
        let drop = |th: f64| 2e-6 * (3.0 * th).sin();
        let drop_rate = |th: f64| 2e-6 * 3.0 * (3.0 * th).cos() * w;
        let at = |t: f64| {
            let ring = Ring {
                x: 3e-6 + 0.01 * t,
                y: -12e-6 - 0.02 * t,
                xd: 0.01,
                yd: -0.02,
            };
            let th = 4.4 + w * t;
            k.ball(
                law,
                ring,
                (th.cos(), th.sin()),
                w,
                (drop(th), drop_rate(th)),
            )
        };
        let b = at(0.0);
        assert!(b.delta > 0.0 && b.force > 0.0);
        let dt = 1e-9;
        let fd = (at(dt).delta - at(-dt).delta) / (2.0 * dt);
        let rate = b.rate_rel + b.rate_explicit;
        assert!(
            (fd - rate).abs() < 1e-7 * (1.0 + rate.abs()),
            "{fd} vs {rate}"
        );
        // a separating ball: the damper would pull, the clamp holds 0
        let ring = Ring {
            x: 0.0,
            y: -10e-6,
            xd: 0.0,
            yd: 50.0,
        };
        let th = 1.5 * std::f64::consts::PI;
        let b = k.ball(law, ring, (th.cos(), th.sin()), 0.0, (0.0, 0.0));
        assert!(b.elastic > 0.0 && b.force == 0.0);
    }
}
