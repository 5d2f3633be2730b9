//! Static equilibrium: the state at rest from which a run starts without ringing.
//!
//! At rest (all `q̇ = 0`, cage angle fixed, but the balls' centrifugal force
//! `m_b q_i ω_c²` at the run's cage speed included) the equations of motion reduce to
//!
//! * balls: `g_i(q_i) = E_o,i − E_i,i ∂X_i/∂q_i − m_b q_i ω_c² = 0`,
//! * inner race: `R(x, y) = −K_s r − W ŷ − Σ E_i,i u_i = 0`,
//!
//! with the elastic contact forces `E = K δ_+^n` (N) of the model's one contact function
//! (`crate::model::ball`, without velocities and dampers) and the defects' drops `h` (m) into
//! each ball's outer and inner contact from the one defect search (`crate::drops`), at the
//! given cage angle and shaft angle 0 (where runs start). The centrifugal force uses the
//! cage speed at `t = 0`. For a given inner-race
//! position each ball equation is one-dimensional and monotone, solved by bisection to
//! rounding (a ball touching neither race and without centrifugal force is placed against
//! the outer race, where any spin would put it). The remaining two equations `R(x, y) = 0` are solved by a
//! damped Newton method (nalgebra `Matrix2`, central-difference Jacobian, backtracking
//! line search on `|R|`; a unit step along `R` of the size of the clearance when the
//! Jacobian is singular, e.g. with no contact and no support spring).
//!
//! Quasi-static balls ([`crate::RollingElements::QuasiStatic`]) need no ball equations:
//! `R(x, y) = −K_s r − W ŷ − Σ E_i e_i` with the series contacts' elastic forces
//! (`crate::quasi_static`), and with a housing `r_h = Σ E_i e_i / k_h`.
//!
//! ```
//! let model = bearing_model::presets::cwru_6205().unwrap();
//! let eq = model.static_equilibrium().unwrap();
//! assert!(eq.residual < 1e-6);
//! assert!(eq.state[1] < 0.0); // the load pushes the inner race down
//! ```

use super::ball::{ball_direction, Ball, BallContact, Drops, Ring, Static};
use super::quasi_static::RollingElements;
use super::BearingModel;
use crate::error::ModelError;
use crate::state::StateLayout;
use bearing_kinematics::check;
use nalgebra::{Matrix2, Vector2};

/// Result of [`BearingModel::static_equilibrium`].
#[derive(Debug, Clone, PartialEq)]
pub struct Equilibrium {
    /// The full state at rest in equilibrium (velocities zero, given cage angle).
    pub state: Vec<f64>,
    /// Newton iterations used.
    pub iterations: usize,
    /// Norm of the remaining force residual on the inner race, N.
    pub residual: f64,
}

const MAX_ITER: usize = 100;

/// A ball's direction `(c, s)` and the drops `h_out`, `h_in` (m) into its contacts.
#[derive(Debug, Clone, Copy)]
struct BallSite {
    c: f64,
    s: f64,
    h_out: f64,
    h_in: f64,
}

impl BearingModel {
    /// Static equilibrium with the cage at angle 0 (see [`Self::static_equilibrium_at`]).
    ///
    /// # Errors
    /// [`ModelError::EquilibriumNotConverged`] if Newton fails.
    pub fn static_equilibrium(&self) -> Result<Equilibrium, ModelError> {
        self.static_equilibrium_at(0.0)
    }

    /// Static equilibrium for cage angle `cage_angle_rad` (rad): velocities zero,
    /// centrifugal force of the balls at the model's cage speed included.
    ///
    /// # Errors
    /// [`ModelError::EquilibriumNotConverged`] if Newton fails to bring the force residual
    /// below `1e-9 · max(W, 1 N)` in 100 iterations; [`ModelError::Parameter`]
    /// (`cage_angle_rad`) for a non-finite angle.
    pub fn static_equilibrium_at(&self, cage_angle_rad: f64) -> Result<Equilibrium, ModelError> {
        let cage_angle = check::finite("cage_angle_rad", cage_angle_rad)?;
        let z = self.n_balls();
        // each ball's direction (as the right-hand side forms it) and drops, at shaft angle 0
        let (mut h, mut dh) = (vec![0.0; z], vec![0.0; z]);
        self.drops.outer_drops(cage_angle, &mut h, &mut dh);
        let (mut h_in, mut rate_in) = (vec![0.0; z], vec![0.0; z]);
        let sp = self.speeds(0.0, 0.0);
        self.drops.inner_drops(
            [cage_angle, 0.0],
            [sp.cage, sp.shaft],
            &mut h_in,
            &mut rate_in,
        );
        let (sc, cc) = cage_angle.sin_cos();
        let sites: Vec<BallSite> = (0..z)
            .map(|i| {
                let (c, s) = ball_direction(self.pitch[i], cc, sc);
                BallSite {
                    c,
                    s,
                    h_out: h[i],
                    h_in: h_in[i],
                }
            })
            .collect();
        let mut qs = vec![0.0; z];
        let tol = 1e-9 * self.load.abs().max(1.0);
        let hb = self.half_ball;
        let step_scale = (0.5 * self.geometry.diametral_clearance_m().abs()).max(1e-4 * 2.0 * hb);
        let mut r = Vector2::new(0.0, 0.0);
        let mut res = self.ring_residual(r, &sites, &mut qs);
        let mut iterations = 0;
        while res.norm() > tol && iterations < MAX_ITER {
            iterations += 1;
            let eps = 1e-10 * (1.0 + r.norm() / 1e-6);
            let mut jac = Matrix2::zeros();
            for k in 0..2 {
                let mut e = Vector2::zeros();
                e[k] = eps;
                let fp = self.ring_residual(r + e, &sites, &mut qs);
                let fm = self.ring_residual(r - e, &sites, &mut qs);
                jac.set_column(k, &((fp - fm) / (2.0 * eps)));
            }
            let dir = match jac.try_inverse() {
                Some(inv) if jac.determinant().abs() > 1e-30 => -(inv * res),
                _ => res / res.norm() * step_scale,
            };
            let mut alpha = 1.0;
            let norm0 = res.norm();
            let mut accepted = false;
            for _ in 0..40 {
                let trial = r + dir * alpha;
                let rt = self.ring_residual(trial, &sites, &mut qs);
                if rt.norm() < (1.0 - 1e-4 * alpha) * norm0 {
                    r = trial;
                    res = rt;
                    accepted = true;
                    break;
                }
                alpha *= 0.5;
            }
            if !accepted {
                // Newton direction failed: move along the force by the clearance scale.
                r += res / norm0 * step_scale;
                res = self.ring_residual(r, &sites, &mut qs);
            }
        }
        let residual = res.norm();
        if residual > tol || !residual.is_finite() {
            return Err(ModelError::EquilibriumNotConverged {
                iterations,
                residual,
            });
        }
        self.ring_residual(r, &sites, &mut qs);
        let l = &self.layout;
        let mut q = vec![0.0; l.n_dof()];
        // with a housing, `r` is the ring relative to it; the housing and every resonance
        // (unstretched links at rest) sit at r_h
        let r_h = self.housing_offset(r, &sites, &qs);
        q[StateLayout::RING_X] = r[0] + r_h[0];
        q[StateLayout::RING_Y] = r[1] + r_h[1];
        // (quasi-static balls have no coordinates)
        for (i, &qi) in qs.iter().enumerate().take(l.n_ball_dofs()) {
            q[l.ball_index(i)] = qi - self.q_ref;
        }
        for k in 0..l.n_bodies() {
            q[l.body_index(k)] = r_h[0];
            q[l.body_index(k) + 1] = r_h[1];
        }
        let state = l.state_at_rest(&q, cage_angle, 0.0)?;
        Ok(Equilibrium {
            state,
            iterations,
            residual,
        })
    }

    /// Solves every ball for inner-race position `r` (relative to the housing if it
    /// moves; into `qs`) and returns the net force on the inner race.
    fn ring_residual(&self, r: Vector2<f64>, sites: &[BallSite], qs: &mut [f64]) -> Vector2<f64> {
        let mut f = Vector2::new(
            -self.support_stiffness * r[0],
            -self.support_stiffness * r[1] - self.load,
        );
        for (site, q) in sites.iter().zip(qs.iter_mut()) {
            match self.rolling {
                RollingElements::Inertial => {
                    *q = self.solve_ball(r, site);
                    let b = self.ball_static(r, site, *q);
                    f[0] -= b.elastic_in * b.ux;
                    f[1] -= b.elastic_in * b.uy;
                }
                RollingElements::QuasiStatic => {
                    let e = self.series_static(r, site);
                    f[0] -= e * site.c;
                    f[1] -= e * site.s;
                }
            }
        }
        if self.housing.is_some() {
            // the support spring sees the ring's absolute position r + r_h
            let r_h = self.housing_offset(r, sites, qs);
            f[0] -= self.support_stiffness * r_h[0];
            f[1] -= self.support_stiffness * r_h[1];
        }
        f
    }

    /// The housing's static displacement `r_h = (Σ E_i,i u_i + Σ m_b q_i ω_c² e_i) / k_h`
    /// (m) for the ring at `r` relative to it and the balls at `qs`: the housing's
    /// equation at rest (the balls' inner-contact pull and centrifugal force on the outer
    /// race against the support spring). Zero for a rigid housing.
    fn housing_offset(&self, r: Vector2<f64>, sites: &[BallSite], qs: &[f64]) -> [f64; 2] {
        let Some(h) = &self.housing else {
            return [0.0; 2];
        };
        let w = self.speeds(0.0, 0.0).cage;
        let mut g = [0.0; 2];
        for (site, &q) in sites.iter().zip(qs) {
            match self.rolling {
                RollingElements::Inertial => {
                    let b = self.ball_static(r, site, q);
                    let centrifugal = self.ball_mass * q * w * w;
                    g[0] += b.elastic_in * b.ux + centrifugal * site.c;
                    g[1] += b.elastic_in * b.uy + centrifugal * site.s;
                }
                RollingElements::QuasiStatic => {
                    let e = self.series_static(r, site);
                    g[0] += e * site.c;
                    g[1] += e * site.s;
                }
            }
        }
        let k = h.spec.stiffness_n_per_m();
        [g[0] / k, g[1] / k]
    }

    /// The contacts of a ball at radius `q` (m) at `site`, the inner race at rest at `r`:
    /// the model's contact function without velocities and dampers (`ξ = q + D/2 − R_o`).
    fn ball_static(&self, r: Vector2<f64>, site: &BallSite, q: f64) -> BallContact {
        let BallSite { c, s, h_out, h_in } = *site;
        let ring = Ring {
            x: r[0],
            y: r[1],
            xd: 0.0,
            yd: 0.0,
        };
        let xi = q + self.half_ball - self.r_out;
        let ball = Ball {
            c,
            s,
            q,
            xi,
            qd: 0.0,
        };
        let drops = Drops {
            h_in,
            h_out,
            ..Drops::default()
        };
        self.contacts
            .ball::<Static>(self.contacts.law, ring, ball, 0.0, drops)
    }

    /// Elastic force `E = K δ_+^n` (N, along the ball's direction) of a quasi-static ball
    /// at `site`, the inner race at rest at `r`: the model's one quasi-static ball
    /// ([`crate::quasi_static`]) without velocities.
    fn series_static(&self, r: Vector2<f64>, site: &BallSite) -> f64 {
        let ring = Ring {
            x: r[0],
            y: r[1],
            xd: 0.0,
            yd: 0.0,
        };
        let drops = (site.h_in + site.h_out, 0.0);
        self.series
            .ball(self.contacts.law, ring, (site.c, site.s), 0.0, drops)
            .elastic
    }

    /// Ball equation `g(q) = E_o − E_i ∂X/∂q − m_b q ω_c²` (`ω_c` at `t = 0`).
    fn ball_balance(&self, r: Vector2<f64>, site: &BallSite, q: f64) -> f64 {
        let b = self.ball_static(r, site, q);
        let w = self.speeds(0.0, 0.0).cage;
        b.elastic_out - b.elastic_in * b.dx_dq - self.ball_mass * q * w * w
    }

    fn solve_ball(&self, r: Vector2<f64>, site: &BallSite) -> f64 {
        let (r_out, hb) = (self.r_out, self.half_ball);
        let h = site.h_out;
        let centre = r_out - hb + h;
        let mut span = r.norm() + self.geometry.diametral_clearance_m().abs() + h + 1e-3 * hb;
        let (mut lo, mut hi) = (centre - span, centre + span);
        for _ in 0..60 {
            if self.ball_balance(r, site, hi) > 0.0 {
                break;
            }
            span *= 2.0;
            hi = centre + span;
        }
        let mut span_lo = centre - lo;
        for _ in 0..60 {
            if self.ball_balance(r, site, lo) <= 0.0 || lo <= 1e-9 {
                break;
            }
            span_lo *= 2.0;
            lo = (centre - span_lo).max(1e-9);
        }
        // g <= 0 moves `lo` up: on a zero plateau (no contact, no spin) the ball ends at the
        // outer end, touching the outer race.
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if mid <= lo || mid >= hi {
                break;
            }
            if self.ball_balance(r, site, mid) > 0.0 {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        0.5 * (lo + hi)
    }
}
