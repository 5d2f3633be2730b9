//! Energies, generalised forces, the Lagrangian residual and the per-ball contact outputs:
//! the reference path, built on the same contact function as the right-hand side
//! (`Contacts::ball` of `crate::model::ball`, the quasi-static balls' of
//! [`crate::quasi_static`]).
//!
//! # Energies (J) and power terms (W)
//!
//! * `T = ½ M (ẋ² + ẏ²) + Σ ½ m_b (q̇_i² + q_i² ω_c²)` (+ constant spin energies) =
//!   `T₂ + T₀`, with `T₀ = Σ ½ m_b q_i² ω_c²`;
//! * `U = ½ K_s (x² + y²) + Σ [K_i/(n+1) δ_i,+^(n+1) + K_o/(n+1) δ_o,+^(n+1)]`;
//! * `F = ½ C_s (ẋ² + ẏ²) + Σ ½ c (δ̇_i² [δ_i > 0] + δ̇_o² [δ_o > 0])`;
//! * load: `Q = (0, −W) + F(t)` (N; W pushes the inner race towards 270°; `F` the rotor's
//!   forces of [`crate::rotor`], zero without a rotor).
//!
//! # Equations of motion (Lagrange)
//!
//! Each contact pushes with `N = max(0, K δ^n + c δ̇)` while `δ > 0` (the damper never pulls);
//! `δ̇` is the full rate including the rolling term `∂δ/∂θ ω_c`.
//!
//! * `M ẍ = −K_s x − C_s ẋ − Σ N_i u_x`
//! * `M ÿ = −K_s y − C_s ẏ − Σ N_i u_y − W`
//! * `m_b q̈_i = m_b q_i ω_c² + N_i (u·e) − N_o`
//!
//! (derivation and the paper's slips in `docs/model.md`). Dividing `N = E + D` into its
//! elastic part `E = K δ^n = ∂U/∂δ` and dissipative part `D`, the dissipated power is
//! `P = C_s |ṙ|² + Σ D δ̇_rel` where `δ̇_rel` is the part of `δ̇` due to `q̇`; without the clamp
//! and without rotation `P = 2F`. The Jacobi integral `h = T₂ − T₀ + U` then obeys
//! `dh/dt = −∂L/∂t − P − W ẏ = ∂U/∂t − ∂T/∂t − P − W ẏ` with the explicit time derivatives
//! at fixed `q`: `∂U/∂t = Σ (E_i ∂δ_i/∂t + E_o ∂δ_o/∂t)`, `∂δ_i/∂t = −∂X/∂θ ω_c − ḣ_i`,
//! `∂δ_o/∂t = −ḣ_o` (the ring displaced under the rolling balls, and the drops of moving
//! defects), and `∂T/∂t = ∂T₀/∂t = Σ m_b q_i² ω_c ω̇_c` (a varying cage speed, see
//! [`crate::speed`]; zero at constant speed). With `ω_c = 0` this is `dE/dt = −2F + Q·q̇`
//! for `E = T + U`. [`BearingModel::energies`] returns every term. (The spin energies of
//! the balls and the ring are functions of time alone: they enter `h` and `∂T/∂t` equally
//! and cancel.)
//!
//! With a moving housing ([`crate::housing`]) `T` gains the housing's and the
//! resonances' `½ m |ṙ|²` and the balls ride on the housing,
//! `½ m_b |ṙ_h + q̇_i e_i + q_i ω_c n_i|²`, which adds a part linear in the velocities,
//! `T₁ = Σ m_b q_i ω_c ṙ_h·n_i` (it drops out of `h`), and to `∂T/∂t` the term
//! `Σ m_b [(q̇_i ω_c + q_i ω̇_c) ṙ_h·n_i − q_i ω_c² ṙ_h·e_i]`; `U` and `F` gain the links'
//! `½ k |Δr|²`, `½ c |Δṙ|²`, and the contacts see `r − r_h` (equations in
//! `docs/model.md` §14).

use super::ball::{ball_direction, BallContact, Dynamic, Needs, WithGap};
use super::quasi_static::{RollingElements, SeriesBall};
use super::BearingModel;
use crate::error::ModelError;
use crate::speed::Speeds;
use crate::state::{check_len, StateLayout};

/// Every energy-like quantity of a state (J and W).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Energies {
    /// `T₂ = ½ M |ṙ|² + Σ ½ m_b q̇_i²` (with a housing, `docs/model.md` §14, also its
    /// bodies' and the balls' motion with it), J.
    pub kinetic_quadratic: f64,
    /// `T₀ = Σ ½ m_b q_i² ω_c²` (orbital energy of the balls), J.
    pub kinetic_orbital: f64,
    /// `T₁ = Σ m_b q_i ω_c ṙ_h·n_i`, the part of `T` linear in the velocities (a moving
    /// housing; 0 for a rigid one), J.
    pub kinetic_linear: f64,
    /// Potential energy `U` (support spring + contacts), J.
    pub potential: f64,
    /// Rayleigh function `F` (support damping + contact dampers in contact), W.
    pub rayleigh: f64,
    /// Power dissipated by the dampers, `P = C_s|ṙ|² + Σ D δ̇_rel` (= 2F without clamping and
    /// rotation), W.
    pub dissipated_power: f64,
    /// Explicit time derivative of the potential at fixed `q`, `∂U/∂t`, W.
    pub potential_explicit_rate: f64,
    /// Explicit time derivative of the kinetic energy at fixed `q`, `q̇`,
    /// `∂T/∂t = Σ m_b q_i² ω_c ω̇_c` (varying cage speed), W.
    pub kinetic_explicit_rate: f64,
    /// Power of the external forces on the inner race, `Q·ṙ = −W ẏ + F·ṙ` (`F` the rotor's
    /// forces, [`crate::rotor`]), W.
    pub load_power: f64,
}

impl Energies {
    /// Mechanical energy `E = T + U`, J.
    pub fn total(&self) -> f64 {
        self.kinetic_quadratic + self.kinetic_linear + self.kinetic_orbital + self.potential
    }
    /// Jacobi integral `h = T₂ − T₀ + U`, J.
    pub fn jacobi(&self) -> f64 {
        self.kinetic_quadratic - self.kinetic_orbital + self.potential
    }
    /// `dh/dt = ∂U/∂t − ∂T/∂t − P + Q·q̇`, W (the balance the Jacobi integral obeys).
    pub fn jacobi_rate(&self) -> f64 {
        self.potential_explicit_rate - self.kinetic_explicit_rate - self.dissipated_power
            + self.load_power
    }
}

impl BearingModel {
    /// Normal contact forces per ball (N, `>= 0`) of state `y` at time `t_s` (s; the
    /// dampers see the rolling speed): inner contacts into `inner`, outer into `outer`
    /// (each of length `z`).
    ///
    /// # Errors
    /// [`ModelError::StateLength`] if `y` or an output slice has the wrong length.
    pub fn contact_forces(
        &self,
        t_s: f64,
        y: &[f64],
        inner: &mut [f64],
        outer: &mut [f64],
    ) -> Result<(), ModelError> {
        self.per_ball::<Dynamic>(
            t_s,
            y,
            inner,
            outer,
            |b| (b.force_in, b.force_out),
            // one force through both contacts of a quasi-static ball
            |_, b| (b.force, b.force),
        )
    }

    /// Contact deflections per ball (m, positive = compression), inner and outer (they
    /// depend on the state alone).
    ///
    /// # Errors
    /// [`ModelError::StateLength`] if `y` or an output slice has the wrong length.
    pub fn contact_deflections(
        &self,
        y: &[f64],
        inner: &mut [f64],
        outer: &mut [f64],
    ) -> Result<(), ModelError> {
        // the time only sets the speeds, which only enter the rates
        self.per_ball::<WithGap>(
            0.0,
            y,
            inner,
            outer,
            |b| (b.delta_in, b.delta_out),
            // a quasi-static ball's approach, split by the series shares
            |a_in, b| (a_in * b.delta, (1.0 - a_in) * b.delta),
        )
    }

    /// Checks the lengths, then writes `pick(contact)` of every ball into `inner[i]`,
    /// `outer[i]`.
    fn per_ball<N: Needs>(
        &self,
        t: f64,
        y: &[f64],
        inner: &mut [f64],
        outer: &mut [f64],
        pick: impl Fn(&BallContact) -> (f64, f64),
        pick_series: impl Fn(f64, &SeriesBall) -> (f64, f64),
    ) -> Result<(), ModelError> {
        self.layout.check_state(y)?;
        check_len(inner.len(), self.n_balls())?;
        check_len(outer.len(), self.n_balls())?;
        let sp = self.speeds(t, y[self.layout.shaft_angle_index()]);
        match self.rolling {
            RollingElements::Inertial => {
                self.for_each_ball::<N>(sp, y, |i, _, b| (inner[i], outer[i]) = pick(b));
            }
            RollingElements::QuasiStatic => {
                let a_in = self.series.inner_share;
                self.for_each_series_ball(sp, y, |i, _, b| {
                    (inner[i], outer[i]) = pick_series(a_in, b);
                });
            }
        }
        Ok(())
    }

    /// Energies, dissipation and power terms of state `y` at time `t_s` (s) (see
    /// [`Energies`]).
    ///
    /// # Errors
    /// [`ModelError::StateLength`] for a state of the wrong length.
    pub fn energies(&self, t_s: f64, y: &[f64]) -> Result<Energies, ModelError> {
        let l = &self.layout;
        l.check_state(y)?;
        let (x, yy) = (y[StateLayout::RING_X], y[StateLayout::RING_Y]);
        let xd = y[l.velocity_index(StateLayout::RING_X)];
        let yd = y[l.velocity_index(StateLayout::RING_Y)];
        let v2 = xd * xd + yd * yd;
        let mut e = Energies {
            kinetic_quadratic: 0.5 * self.inner_mass * v2,
            kinetic_orbital: 0.0,
            kinetic_linear: 0.0,
            potential: 0.5 * self.support_stiffness * (x * x + yy * yy),
            rayleigh: 0.5 * self.support_damping * v2,
            dissipated_power: self.support_damping * v2,
            potential_explicit_rate: 0.0,
            kinetic_explicit_rate: 0.0,
            load_power: 0.0,
        };
        let shaft = y[l.shaft_angle_index()];
        let sp = self.speeds(t_s, shaft);
        let q = self.external_force(t_s, shaft, sp.shaft);
        e.load_power = q[0] * xd + q[1] * yd;
        let w = sp.cage;
        let w_dot = self.cage_acceleration(t_s, shaft);
        if self.rolling == RollingElements::QuasiStatic {
            self.add_series_energies(&mut e, sp, y);
            self.add_bodies_energies(&mut e, y);
            return Ok(e);
        }
        let c = self.contacts.damping;
        let (law, k_in, k_out) = (self.contacts.law, self.contacts.k_in, self.contacts.k_out);
        let qds = &y[l.ball_velocities()];
        // the housing's velocity (zero for a rigid one) and the cage angle's (cos, sin)
        let vh = if l.has_housing() {
            let j = l.velocity_index(l.housing_index());
            [y[j], y[j + 1]]
        } else {
            [0.0; 2]
        };
        let (sc, cc) = y[l.cage_angle_index()].sin_cos();
        let mb = self.ball_mass;
        self.for_each_ball::<Dynamic>(sp, y, |i, q, b: &BallContact| {
            let qd = qds[i];
            e.kinetic_quadratic += 0.5 * mb * qd * qd;
            e.kinetic_orbital += 0.5 * mb * q * q * w * w;
            e.kinetic_explicit_rate += mb * q * q * w * w_dot;
            if l.has_housing() {
                // the ball carried by the housing: ½ m_b |ṙ_h + q̇ e + q ω n|²
                let (c, s) = ball_direction(self.pitch[i], cc, sc);
                let (ve, vn) = (vh[0] * c + vh[1] * s, -vh[0] * s + vh[1] * c);
                e.kinetic_quadratic += 0.5 * mb * (vh[0] * vh[0] + vh[1] * vh[1]) + mb * qd * ve;
                e.kinetic_linear += mb * q * w * vn;
                // ∂/∂t at fixed q, q̇ through θ_i(t) and ω_c(t)
                e.kinetic_explicit_rate += mb * ((qd * w + q * w_dot) * vn - q * w * w * ve);
            }
            e.potential += law.energy(k_in, b.delta_in) + law.energy(k_out, b.delta_out);
            // the full rates: relative, rolling over the displaced ring, moving drops
            let explicit_in = b.dx_dtheta * w + b.drop_rate_in;
            let rate_in = b.rate_in_rel - explicit_in;
            let rate_out = b.rate_out_rel - b.drop_rate_out;
            if b.delta_in > 0.0 {
                e.rayleigh += 0.5 * c * rate_in * rate_in;
            }
            if b.delta_out > 0.0 {
                e.rayleigh += 0.5 * c * rate_out * rate_out;
            }
            e.dissipated_power += (b.force_in - b.elastic_in) * b.rate_in_rel
                + (b.force_out - b.elastic_out) * b.rate_out_rel;
            // ∂δ_i/∂t = −(∂X/∂θ ω_c + ḣ_i), ∂δ_o/∂t = −ḣ_o
            e.potential_explicit_rate -=
                b.elastic_in * explicit_in + b.elastic_out * b.drop_rate_out;
        });
        self.add_bodies_energies(&mut e, y);
        Ok(e)
    }

    /// The housing's and the resonances' kinetic energies, the links' potential and
    /// Rayleigh function and their dissipated power, added to `e` (nothing for a rigid
    /// housing).
    fn add_bodies_energies(&self, e: &mut Energies, y: &[f64]) {
        let l = &self.layout;
        if let Some(h) = &self.housing {
            for (k, body) in h.bodies.iter().enumerate() {
                let j = l.velocity_index(l.body_index(k));
                e.kinetic_quadratic += 0.5 * body.mass * (y[j] * y[j] + y[j + 1] * y[j + 1]);
                let (dp, dv) = self.link_stretch(k, y);
                let dissipated = body.damping.quadratic(dv);
                e.potential += 0.5 * body.stiffness.quadratic(dp);
                e.rayleigh += 0.5 * dissipated;
                e.dissipated_power += dissipated;
            }
        }
    }

    /// Generalised forces of state `y` at time `t_s` (s) on `(x, y, q_1 … q_z)` (and the
    /// housing's bodies, if it moves):
    /// `conservative = −∂U/∂q`,
    /// `dissipative` = force of the support damper and of the contact dampers (equal to
    /// `−∂F/∂q̇` while no contact force is clamped). The load `−W` on `y` is not included.
    ///
    /// # Errors
    /// [`ModelError::StateLength`] if `y` or an output has the wrong length.
    pub fn generalized_forces(
        &self,
        t_s: f64,
        y: &[f64],
        conservative: &mut [f64],
        dissipative: &mut [f64],
    ) -> Result<(), ModelError> {
        let l = &self.layout;
        l.check_state(y)?;
        check_len(conservative.len(), l.n_dof())?;
        check_len(dissipative.len(), l.n_dof())?;
        let (rx, ry) = (StateLayout::RING_X, StateLayout::RING_Y);
        conservative[rx] = -self.support_stiffness * y[rx];
        conservative[ry] = -self.support_stiffness * y[ry];
        dissipative[rx] = -self.support_damping * y[l.velocity_index(rx)];
        dissipative[ry] = -self.support_damping * y[l.velocity_index(ry)];
        let sp = self.speeds(t_s, y[l.shaft_angle_index()]);
        // the inner contacts pull the housing as they push the ring (they see r − r_h)
        let mut on_housing = [0.0; 4];
        if self.rolling == RollingElements::QuasiStatic {
            on_housing = self.series_generalized_forces(sp, y, conservative, dissipative);
        } else {
            self.for_each_ball::<Dynamic>(sp, y, |i, _, b| {
                let d_in = b.force_in - b.elastic_in;
                let d_out = b.force_out - b.elastic_out;
                let j = l.ball_index(i);
                conservative[rx] -= b.elastic_in * b.ux;
                conservative[ry] -= b.elastic_in * b.uy;
                conservative[j] = b.elastic_in * b.dx_dq - b.elastic_out;
                dissipative[rx] -= d_in * b.ux;
                dissipative[ry] -= d_in * b.uy;
                dissipative[j] = d_in * b.dx_dq - d_out;
                on_housing[0] += b.elastic_in * b.ux;
                on_housing[1] += b.elastic_in * b.uy;
                on_housing[2] += d_in * b.ux;
                on_housing[3] += d_in * b.uy;
            });
        }
        if let Some(h) = &self.housing {
            let hi = l.housing_index();
            conservative[hi..hi + 2].copy_from_slice(&on_housing[..2]);
            dissipative[hi..hi + 2].copy_from_slice(&on_housing[2..]);
            // each link acts on its body and, reversed, on the body below
            for (k, body) in h.bodies.iter().enumerate() {
                let (dp, dv) = self.link_stretch(k, y);
                let (elastic, viscous) = (body.stiffness.apply(dp), body.damping.apply(dv));
                for axis in 0..2 {
                    let j = l.body_index(k) + axis;
                    if k > 0 {
                        conservative[j] = 0.0;
                        dissipative[j] = 0.0;
                    }
                    conservative[j] -= elastic[axis];
                    dissipative[j] -= viscous[axis];
                    if k > 0 {
                        conservative[j - 2] += elastic[axis];
                        dissipative[j - 2] += viscous[axis];
                    }
                }
            }
        }
        Ok(())
    }

    /// Lagrangian residual `r_j = d/dt ∂T/∂q̇_j − ∂T/∂q_j + ∂F/∂q̇_j + ∂U/∂q_j − Q_j` for the
    /// state `y` at time `t_s` (s) and generalised accelerations `qdd` (length
    /// [`StateLayout::n_dof`]), written into `out`. Zero for the accelerations of the
    /// equations of motion. `d/dt ∂T/∂q̇ − ∂T/∂q` is formed from `T` as written (with a
    /// housing its mass matrix couples the housing and the balls), independently of the
    /// right-hand side's elimination.
    ///
    /// # Errors
    /// [`ModelError::StateLength`] if a slice has the wrong length.
    pub fn residual(
        &self,
        t_s: f64,
        y: &[f64],
        qdd: &[f64],
        out: &mut [f64],
    ) -> Result<(), ModelError> {
        let l = &self.layout;
        check_len(qdd.len(), l.n_dof())?;
        let mut diss = vec![0.0; l.n_dof()];
        self.generalized_forces(t_s, y, out, &mut diss)?;
        let shaft = y[l.shaft_angle_index()];
        let w = self.speeds(t_s, shaft).cage;
        let w2 = w * w;
        let balls = l.ball_positions();
        // d/dt ∂T/∂q̇_j − ∂T/∂q_j, from T as written (docs/model.md §4, §14)
        let mut inertia = vec![0.0; l.n_dof()];
        for j in l.positions() {
            inertia[j] = if balls.contains(&j) {
                self.ball_mass * qdd[j] - self.ball_mass * (self.q_ref + y[j]) * w2
            } else if j < balls.start {
                self.inner_mass * qdd[j]
            } else {
                0.0
            };
        }
        if let Some(h) = &self.housing {
            let w_dot = self.cage_acceleration(t_s, shaft);
            let hi = l.housing_index();
            let a_h = [qdd[hi], qdd[hi + 1]];
            let (sc, cc) = y[l.cage_angle_index()].sin_cos();
            let mb = self.ball_mass;
            let mut hf = [0.0; 2];
            for (i, j) in balls.clone().enumerate() {
                let (c, s) = ball_direction(self.pitch[i], cc, sc);
                // ball: m_b (q̈_i + r̈_h·e_i − q_i ω_c²)
                inertia[j] += mb * (a_h[0] * c + a_h[1] * s);
                // housing: m_b [q̈_i e_i + (2 q̇_i ω_c + q_i ω̇_c) n_i − q_i ω_c² e_i]
                let q = self.q_ref + y[j];
                let tang = 2.0 * y[l.velocity_index(j)] * w + q * w_dot;
                let rad = qdd[j] - q * w2;
                hf[0] += mb * (rad * c - tang * s);
                hf[1] += mb * (rad * s + tang * c);
            }
            // the balls riding on the housing (none without ball degrees of freedom)
            let m_total = h.bodies[0].mass + l.n_ball_dofs() as f64 * mb;
            for axis in 0..2 {
                inertia[hi + axis] = m_total * a_h[axis] + hf[axis];
            }
            for (k, body) in h.bodies.iter().enumerate().skip(1) {
                let j = l.body_index(k);
                inertia[j] = body.mass * qdd[j];
                inertia[j + 1] = body.mass * qdd[j + 1];
            }
        }
        let q = self.external_force(t_s, shaft, self.speeds(t_s, shaft).shaft);
        for j in l.positions() {
            let load = match j {
                StateLayout::RING_X => q[0],
                StateLayout::RING_Y => q[1],
                _ => 0.0,
            };
            // r = d/dt ∂T/∂q̇ − ∂T/∂q − (−∂U/∂q) − Q_diss − Q_load
            out[j] = inertia[j] - out[j] - diss[j] - load;
        }
        Ok(())
    }

    /// The balls' terms of [`Energies`] for quasi-static balls: no kinetic energy, the
    /// potential `Σ K/(n+1) δ_+^(n+1)`, the dampers' Rayleigh function `Σ ½ c δ̇²` and
    /// dissipated power `Σ (N − E) ṡ·e`, and `∂U/∂t = Σ E ∂δ/∂t`.
    pub(super) fn add_series_energies(&self, e: &mut Energies, sp: Speeds, y: &[f64]) {
        let (law, k, c) = (self.contacts.law, self.series.k, self.series.damping);
        self.for_each_series_ball(sp, y, |_, _, b| {
            e.potential += law.energy(k, b.delta);
            if b.delta > 0.0 {
                let rate = b.rate_rel + b.rate_explicit;
                e.rayleigh += 0.5 * c * rate * rate;
            }
            e.dissipated_power += (b.force - b.elastic) * b.rate_rel;
            e.potential_explicit_rate += b.elastic * b.rate_explicit;
        });
    }

    /// The balls' generalised forces for quasi-static balls: `−E_i e_i` (elastic) and
    /// `−(N_i − E_i) e_i` (dampers) on the ring, into `conservative`, `dissipative`
    /// (their `x`, `y` entries); returns their reaction on the housing
    /// `[Σ E e, Σ (N − E) e]` (x, y each).
    pub(super) fn series_generalized_forces(
        &self,
        sp: Speeds,
        y: &[f64],
        conservative: &mut [f64],
        dissipative: &mut [f64],
    ) -> [f64; 4] {
        let (rx, ry) = (StateLayout::RING_X, StateLayout::RING_Y);
        let mut on_housing = [0.0; 4];
        self.for_each_series_ball(sp, y, |_, (c, s), b| {
            let d = b.force - b.elastic;
            conservative[rx] -= b.elastic * c;
            conservative[ry] -= b.elastic * s;
            dissipative[rx] -= d * c;
            dissipative[ry] -= d * s;
            on_housing[0] += b.elastic * c;
            on_housing[1] += b.elastic * s;
            on_housing[2] += d * c;
            on_housing[3] += d * s;
        });
        on_housing
    }
}
