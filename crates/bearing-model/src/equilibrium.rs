//! Static equilibrium: the state at rest from which a run starts without ringing.
//!
//! At rest (all `q̇ = 0`, cage angle fixed, but the balls' centrifugal force
//! `m_b q_i ω_c²` at the run's cage speed included) the equations of motion reduce to
//!
//! * balls: `g_i(q_i) = E_o,i − E_i,i ∂X_i/∂q_i − m_b q_i ω_c² = 0`,
//! * inner race: `R(x, y) = −K_s r − W ŷ − Σ E_i,i u_i = 0`,
//!
//! with the elastic contact forces `E = K δ_+^n`. For a given inner-race position each
//! ball equation is one-dimensional and monotone, solved by bisection to rounding (a ball
//! touching neither race and without centrifugal force is placed against the outer race,
//! where any spin would put it). The remaining two equations `R(x, y) = 0` are solved by a
//! damped Newton method (nalgebra `Matrix2`, central-difference Jacobian, backtracking
//! line search on `|R|`; a unit step along `R` of the size of the clearance when the
//! Jacobian is singular, e.g. with no contact and no support spring).
//!
//! ```
//! let model = bearing_model::presets::cwru_6205().unwrap();
//! let eq = model.static_equilibrium().unwrap();
//! assert!(eq.residual < 1e-6);
//! assert!(eq.state[1] < 0.0); // the load pushes the inner race down
//! ```

use crate::error::ModelError;
use crate::model::BearingModel;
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

impl BearingModel {
    /// Static equilibrium with the cage at angle 0 (see [`Self::static_equilibrium_at`]).
    ///
    /// # Errors
    /// [`ModelError::EquilibriumNotConverged`] if Newton fails.
    pub fn static_equilibrium(&self) -> Result<Equilibrium, ModelError> {
        self.static_equilibrium_at(0.0)
    }

    /// Static equilibrium for cage angle `cage_angle` (rad): velocities zero, centrifugal
    /// force of the balls at the model's cage speed included.
    ///
    /// # Errors
    /// [`ModelError::EquilibriumNotConverged`] if Newton fails to bring the force residual
    /// below `1e-9 · max(W, 1 N)` in 100 iterations; [`ModelError::InvalidParameter`] for a
    /// non-finite angle.
    pub fn static_equilibrium_at(&self, cage_angle: f64) -> Result<Equilibrium, ModelError> {
        crate::error::check_finite("cage_angle", cage_angle)?;
        let z = self.n_balls();
        let thetas: Vec<(f64, f64, f64)> = (0..z)
            .map(|i| {
                let th = self.ball_angle(i, cage_angle);
                let (s, c) = th.sin_cos();
                (c, s, self.outer_drop_at(th).0)
            })
            .collect();
        let mut qs = vec![0.0; z];
        let tol = 1e-9 * self.load().abs().max(1.0);
        let (_, _, hb) = self.raceway_radii();
        let step_scale = (0.5 * self.geometry().diametral_clearance().abs()).max(1e-4 * 2.0 * hb);
        let mut r = Vector2::new(0.0, 0.0);
        let mut res = self.ring_residual(r, &thetas, &mut qs);
        let mut iterations = 0;
        while res.norm() > tol && iterations < MAX_ITER {
            iterations += 1;
            let eps = 1e-10 * (1.0 + r.norm() / 1e-6);
            let mut jac = Matrix2::zeros();
            for k in 0..2 {
                let mut e = Vector2::zeros();
                e[k] = eps;
                let fp = self.ring_residual(r + e, &thetas, &mut qs);
                let fm = self.ring_residual(r - e, &thetas, &mut qs);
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
                let rt = self.ring_residual(trial, &thetas, &mut qs);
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
                res = self.ring_residual(r, &thetas, &mut qs);
            }
        }
        let residual = res.norm();
        if residual > tol || !residual.is_finite() {
            return Err(ModelError::EquilibriumNotConverged {
                iterations,
                residual,
            });
        }
        self.ring_residual(r, &thetas, &mut qs);
        let mut q = vec![r[0], r[1]];
        q.extend(qs.iter().map(|&qi| qi - self.ball_reference_radius()));
        let state = self.state_at_rest(&q, cage_angle, 0.0)?;
        Ok(Equilibrium {
            state,
            iterations,
            residual,
        })
    }

    /// Solves every ball for inner-race position `r` (into `qs`) and returns the net force
    /// on the inner race.
    fn ring_residual(
        &self,
        r: Vector2<f64>,
        thetas: &[(f64, f64, f64)],
        qs: &mut [f64],
    ) -> Vector2<f64> {
        let mut f = Vector2::new(
            -self.support_stiffness() * r[0],
            -self.support_stiffness() * r[1] - self.load(),
        );
        for (&(c, s, h), q) in thetas.iter().zip(qs.iter_mut()) {
            *q = self.solve_ball(r, c, s, h);
            let (ux, uy, _, e_in) = self.ball_static(r, c, s, *q);
            f[0] -= e_in * ux;
            f[1] -= e_in * uy;
        }
        f
    }

    /// `(u_x, u_y, ∂X/∂q, E_in)` of a ball at `q` in direction `(c, s)`.
    fn ball_static(&self, r: Vector2<f64>, c: f64, s: f64, q: f64) -> (f64, f64, f64, f64) {
        let (r_in, _, hb) = self.raceway_radii();
        let dx = q * c - r[0];
        let dy = q * s - r[1];
        let dist = (dx * dx + dy * dy).sqrt();
        let (ux, uy) = (dx / dist, dy / dist);
        let e_in = self.contact_force_static(true, r_in + hb - dist).0;
        (ux, uy, ux * c + uy * s, e_in)
    }

    /// Ball equation `g(q) = E_o − E_i ∂X/∂q − m_b q ω_c²`.
    fn ball_balance(&self, r: Vector2<f64>, c: f64, s: f64, h: f64, q: f64) -> f64 {
        let (_, r_out, hb) = self.raceway_radii();
        let (_, _, dxdq, e_in) = self.ball_static(r, c, s, q);
        let e_out = self.contact_force_static(false, q + hb - r_out - h).0;
        let w = self.cage_speed();
        e_out - e_in * dxdq - self.ball_mass() * q * w * w
    }

    fn solve_ball(&self, r: Vector2<f64>, c: f64, s: f64, h: f64) -> f64 {
        let (_, r_out, hb) = self.raceway_radii();
        let centre = r_out - hb + h;
        let mut span = r.norm() + self.geometry().diametral_clearance().abs() + h + 1e-3 * hb;
        let (mut lo, mut hi) = (centre - span, centre + span);
        for _ in 0..60 {
            if self.ball_balance(r, c, s, h, hi) > 0.0 {
                break;
            }
            span *= 2.0;
            hi = centre + span;
        }
        let mut span_lo = centre - lo;
        for _ in 0..60 {
            if self.ball_balance(r, c, s, h, lo) <= 0.0 || lo <= 1e-9 {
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
            if self.ball_balance(r, c, s, h, mid) > 0.0 {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        0.5 * (lo + hi)
    }
}
