//! The fast right-hand side, built on the one contact function of a ball
//! (`Contacts::ball`, `crate::model::ball`, whose module docs state the contact equations).
//!
//! # The right-hand side
//!
//! `M ẍ = −K_s x − C_s ẋ − Σ N_i,i u_x + F_x`, `M ÿ = −K_s y − C_s ẏ − Σ N_i,i u_y − W + F_y`
//! (`F` the rotor's forces of [`crate::rotor`], when it has any),
//! `m_b q̈_i = m_b q_i ω_c² + N_i,i (u·e) − N_o,i`, `θ̇_c = ω_c`, `θ̇_s = ω_s`, with the
//! speeds of the drive at `t` ([`crate::speed`]; constants at constant speed)
//! ([`BearingModel::derivatives`]). The hot path is dispatched once per call on the
//! contact law and on whether some inner contact may have a drop at this instant (no
//! `match` per ball; `crate::drops`: a turning or ball defect puts drops into the inner
//! contacts a fraction of the time only, and the variant without inner drops neither
//! zeroes nor reads their buffers; with all inner drops zero both variants give the same
//! numbers to the bit), cuts every slice to its length once (no bounds checks in the ball loop), finds
//! the balls on a defect before the loop (`crate::drops`), copies the velocities in the
//! same loop and skips the outer contacts when only the ring's force is asked for (the
//! outer contact acts on the ball alone).
//!
//! Quasi-static (massless) balls ([`crate::RollingElements::QuasiStatic`]; their equations
//! in [`crate::quasi_static`]) have their own small kernel here (`series_forces`, sharing
//! the contact law, the drops, the ball directions and the bodies' equations):
//! [`BearingModel::derivatives`] and the ring's acceleration dispatch on the rolling
//! elements once per call.
//!
//! # With a moving housing
//!
//! ([`crate::housing`], `docs/model.md` §14.) The contacts see the ring relative to the
//! housing, `s = r − r_h` (m), in place of `r`; the ball loop also sums each ball's force
//! on the housing, `[N_i (u·n) − m_b (2 q̇ ω_c + q ω̇_c)] n + N_o e` (N, `n` the tangential
//! direction), and after the loop the bodies' equations give the housing's acceleration
//! `(m_h I + m_b Σ n nᵀ) r̈_h = g − k_h r_h − c_h ṙ_h + (link to the first resonance)` and
//! the resonances' `m_k r̈_k` (each its own link and the reaction of the one above); a
//! second pass over the balls then subtracts `r̈_h·e_i` from their radial accelerations
//! (the balls' coordinates are measured in the housing). The rigid housing is a separate
//! instantiation (`HOUSING = false`) with none of this.

use super::ball::{
    ball_buffers, ball_direction, Ball, BallContact, Drops, Dynamic, Needs, Ring, RingOnly,
    INLINE_BALLS,
};
use super::quasi_static::{RollingElements, SeriesBall};
use super::BearingModel;
use crate::contact::ContactLaw;
use crate::speed::Speeds;
use crate::state::StateLayout;

impl BearingModel {
    /// The state-space right-hand side `dy/dt = f(t, y)` on slices (what the
    /// [`ode::System`] implementation calls). Allocation-free for up to 32 balls.
    ///
    /// `y` and `dydt` must have [`StateLayout::state_dim`] components (the integrators
    /// keep the length of the initial state, which [`crate::simulate()`] checks).
    #[inline] // small: inlined into the integrator, as before the dispatch on the balls
    pub fn derivatives(&self, t: f64, y: &[f64], dydt: &mut [f64]) {
        let shaft = y[self.layout.shaft_angle_index()];
        // with a housing the balls' Euler term needs `ω̇_c`: drawn with the speeds
        let speeds = if self.housing.is_some() {
            self.speeds_and_cage_acceleration(t, shaft)
        } else {
            self.speeds(t, shaft)
        };
        // the kernel also writes the ring's accelerations and the angles' rates
        match self.rolling {
            RollingElements::Inertial => self.forces_fast::<true>(t, speeds, y, dydt),
            RollingElements::QuasiStatic => self.series_forces::<true>(t, speeds, y, dydt),
        };
    }

    /// Net force on the inner race and, if `RHS`, the rest of the right-hand side in
    /// `dydt` (velocities, the balls' radial accelerations and, with a housing, the
    /// bodies' derivatives; `dydt` is unused otherwise), dispatched once on whether the
    /// housing moves and whether some inner contact may have a drop now (a defect acts on
    /// the inner contacts and puts a drop into one at this instant; if none may, the
    /// variant without inner drops, module docs).
    #[inline]
    pub(super) fn forces_fast<const RHS: bool>(
        &self,
        t: f64,
        sp: Speeds,
        y: &[f64],
        dydt: &mut [f64],
    ) -> (f64, f64) {
        let l = &self.layout;
        let inner = self.drops.has_inner()
            && self
                .drops
                .inner_may_act([y[l.cage_angle_index()], y[l.shaft_angle_index()]]);
        match (self.housing.is_some(), inner) {
            (false, true) => self.forces_law::<RHS, true, false>(t, sp, y, dydt),
            (false, false) => self.forces_law::<RHS, false, false>(t, sp, y, dydt),
            (true, true) => self.forces_law::<RHS, true, true>(t, sp, y, dydt),
            (true, false) => self.forces_law::<RHS, false, true>(t, sp, y, dydt),
        }
    }

    /// [`Self::forces_body`] dispatched on the contact law (`INNER`: some inner contact
    /// may have a drop now, [`Self::forces_fast`]).
    #[inline]
    fn forces_law<const RHS: bool, const INNER: bool, const HOUSING: bool>(
        &self,
        t: f64,
        sp: Speeds,
        y: &[f64],
        dydt: &mut [f64],
    ) -> (f64, f64) {
        match self.contacts.law {
            ContactLaw::Linear => {
                self.forces_body::<RHS, INNER, HOUSING>(ContactLaw::Linear, t, sp, y, dydt)
            }
            ContactLaw::Hertz => {
                self.forces_body::<RHS, INNER, HOUSING>(ContactLaw::Hertz, t, sp, y, dydt)
            }
            ContactLaw::Line => {
                self.forces_body::<RHS, INNER, HOUSING>(ContactLaw::Line, t, sp, y, dydt)
            }
            law @ ContactLaw::Power(_) => {
                self.forces_body::<RHS, INNER, HOUSING>(law, t, sp, y, dydt)
            }
        }
    }

    /// The ball loop of the right-hand side for a contact law fixed by the caller (module
    /// docs, "The right-hand side"); `INNER`: the inner drops are evaluated;
    /// `HOUSING`: the housing moves (the contacts see the ring relative to it, and the
    /// bodies' equations follow the ball loop).
    #[inline(always)]
    fn forces_body<const RHS: bool, const INNER: bool, const HOUSING: bool>(
        &self,
        law: ContactLaw,
        t: f64,
        sp: Speeds,
        y: &[f64],
        dydt: &mut [f64],
    ) -> (f64, f64) {
        // a rigid layout built here, so that its zero bodies are a constant of the
        // rigid instantiation (the index arithmetic of the rigid housing stays as it was)
        let rigid = StateLayout::new(self.layout.n_balls() as u32);
        let l = if HOUSING { &self.layout } else { &rigid };
        let z = l.n_balls();
        let y = &y[..l.state_dim()];
        let ring_abs = Ring::of_state(l, y);
        // the contacts see the inner race relative to the outer race (the housing)
        let ring = if HOUSING {
            ring_abs.relative_to(Ring::of_housing(l, y))
        } else {
            ring_abs
        };
        let cage = y[l.cage_angle_index()];
        let (sc, cc) = cage.sin_cos();
        let xs = &y[l.ball_positions()];
        let qds = &y[l.ball_velocities()];
        let pitch = &self.pitch[..z];
        let has_outer = self.drops.has_outer();
        let (vel, acc) = if RHS {
            let (vel, rest) = dydt[..l.velocities().end].split_at_mut(l.n_dof());
            (&mut vel[l.ball_positions()], &mut rest[l.ball_positions()])
        } else {
            (&mut [][..], &mut [][..])
        };
        if RHS && has_outer {
            // outer drops `h`, `dh/dθ_c` of the balls, parked in `acc`/`vel` until the
            // ball loop reads them
            self.drops.outer_drops(cage, acc, vel);
        }
        // inner drops `h`, `ḣ`: on the stack (only in the `INNER` variant)
        let mut inline = [[0.0f64; INLINE_BALLS]; 2];
        let mut heap = Vec::new();
        let (h_in, rate_in): (&mut [f64], &mut [f64]) = if !INNER {
            (&mut [], &mut [])
        } else {
            ball_buffers(&mut inline, &mut heap, z)
        };
        if INNER {
            let angles = [cage, y[l.shaft_angle_index()]];
            self.drops
                .inner_drops(angles, [sp.cage, sp.shaft], h_in, rate_in);
        }
        let (h_in, rate_in) = if INNER {
            (&h_in[..z], &rate_in[..z])
        } else {
            (&h_in[..0], &rate_in[..0])
        };
        let w = sp.cage;
        let w2 = w * w;
        let inv_mb = self.inv_ball_mass;
        let mut fx = -self.support_stiffness * ring_abs.x - self.support_damping * ring_abs.xd;
        let mut fy =
            -self.support_stiffness * ring_abs.y - self.support_damping * ring_abs.yd - self.load;
        if let Some(f) = self.rotor_force(t, y[l.shaft_angle_index()], sp.shaft) {
            fx += f[0];
            fy += f[1];
        }
        // with a housing: the balls' forces on it, and the cage's angular acceleration
        let (mut hx, mut hy) = (0.0, 0.0);
        let w_dot = if HOUSING && RHS {
            sp.cage_acceleration
                .unwrap_or_else(|| self.cage_acceleration(t, y[l.shaft_angle_index()]))
        } else {
            0.0
        };
        let mb = self.ball_mass;
        for i in 0..z {
            let (xi, qd) = (xs[i], qds[i]);
            let (c, s) = ball_direction(pitch[i], cc, sc);
            let q = self.q_ref + xi;
            let ball = Ball { c, s, q, xi, qd };
            let mut drops = Drops::default();
            if INNER {
                (drops.h_in, drops.rate_in) = (h_in[i], rate_in[i]);
            }
            let b = if RHS {
                if has_outer {
                    (drops.h_out, drops.rate_out) = (acc[i], vel[i] * w);
                }
                self.contacts.ball::<Dynamic>(law, ring, ball, w, drops)
            } else {
                self.contacts.ball::<RingOnly>(law, ring, ball, w, drops)
            };
            // a contact not engaged contributes exact zeros (`f − 0·0` is `f` to the bit)
            fx -= b.force_in * b.ux;
            fy -= b.force_in * b.uy;
            let mut radial = b.force_in * b.dx_dq;
            // the outer contact acts on the ball only: not needed for the ring's force
            if RHS {
                radial -= b.force_out;
                vel[i] = qd;
                acc[i] = q * w2 + radial * inv_mb;
                if HOUSING {
                    // the ball's pull on the housing: the inner contact's tangential part,
                    // the outer contact, and the tangential (Coriolis, Euler) inertia of the
                    // ball carried round in the housing: N_i (u·n) n + N_o e − τ n
                    let tau = mb * (2.0 * qd * w + q * w_dot);
                    hx += b.force_in * b.ux - radial * c + tau * s;
                    hy += b.force_in * b.uy - radial * s - tau * c;
                }
            }
        }
        if RHS {
            let dydt = &mut dydt[..l.state_dim()];
            self.ring_and_angle_rates(ring_abs, [fx, fy], sp, dydt);
            if HOUSING {
                if let Some(h) = &self.housing {
                    let a_h = self.bodies_rhs(h, [hx, hy], [cc, sc], y, dydt);
                    // the balls' radial accelerations are relative to the accelerating
                    // housing: q̈_i = (…)/m_b − r̈_h·e_i
                    let (_, acc) = dydt[..l.velocities().end].split_at_mut(l.n_dof());
                    let acc = &mut acc[l.ball_positions()];
                    for i in 0..z {
                        let (c, s) = ball_direction(pitch[i], cc, sc);
                        acc[i] -= a_h[0] * c + a_h[1] * s;
                    }
                }
            }
        }
        (fx, fy)
    }

    /// The inner race's rows of `dydt` (velocity `ring`, acceleration `force / m`, the
    /// net force on it `force` in N) and the cage and shaft angles' rates `sp`: the part
    /// of the right-hand side that the inertial and the quasi-static kernels share.
    pub(super) fn ring_and_angle_rates(
        &self,
        ring: Ring,
        force: [f64; 2],
        sp: Speeds,
        dydt: &mut [f64],
    ) {
        let l = &self.layout;
        dydt[StateLayout::RING_X] = ring.xd;
        dydt[StateLayout::RING_Y] = ring.yd;
        dydt[l.velocity_index(StateLayout::RING_X)] = force[0] / self.inner_mass;
        dydt[l.velocity_index(StateLayout::RING_Y)] = force[1] / self.inner_mass;
        dydt[l.cage_angle_index()] = sp.cage;
        dydt[l.shaft_angle_index()] = sp.shaft;
    }

    /// The inner race as the contacts see it: relative to the housing if it moves.
    pub(super) fn contact_ring(&self, y: &[f64]) -> Ring {
        let l = &self.layout;
        let ring = Ring::of_state(l, y);
        if l.has_housing() {
            ring.relative_to(Ring::of_housing(l, y))
        } else {
            ring
        }
    }

    /// Calls `f(i, q_i, contact)` for every ball of state `y` (unchecked length) with the
    /// contact function's `N` flags at the speeds `sp`: the reference path of the
    /// energies, generalised forces and contact outputs (the same function as the
    /// right-hand side's).
    pub(super) fn for_each_ball<N: Needs>(
        &self,
        sp: Speeds,
        y: &[f64],
        mut f: impl FnMut(usize, f64, &BallContact),
    ) {
        let l = &self.layout;
        let z = l.n_balls();
        let ring = self.contact_ring(y);
        let cage = y[l.cage_angle_index()];
        let (sc, cc) = cage.sin_cos();
        let (mut h, mut dh) = (vec![0.0; z], vec![0.0; z]);
        if N::OUTER {
            self.drops.outer_drops(cage, &mut h, &mut dh);
        }
        let (mut h_in, mut rate_in) = (vec![0.0; z], vec![0.0; z]);
        self.drops.inner_drops(
            [cage, y[l.shaft_angle_index()]],
            [sp.cage, sp.shaft],
            &mut h_in,
            &mut rate_in,
        );
        let xs = &y[l.ball_positions()];
        let qds = &y[l.ball_velocities()];
        for i in 0..z {
            let (c, s) = ball_direction(self.pitch[i], cc, sc);
            let (xi, qd) = (xs[i], qds[i]);
            let q = self.q_ref + xi;
            let ball = Ball { c, s, q, xi, qd };
            let drops = Drops {
                h_in: h_in[i],
                rate_in: rate_in[i],
                h_out: h[i],
                rate_out: dh[i] * sp.cage,
            };
            let b = self
                .contacts
                .ball::<N>(self.contacts.law, ring, ball, sp.cage, drops);
            f(i, q, &b);
        }
    }

    /// The total drops `h_i = h_i,in + h_i,out` (m) and their rates (m/s) of state `y` at
    /// speeds `sp` into `h`, `rate` (length `z`).
    fn series_drops(&self, sp: Speeds, y: &[f64], h: &mut [f64], rate: &mut [f64]) {
        let l = &self.layout;
        let cage = y[l.cage_angle_index()];
        let angles = [cage, y[l.shaft_angle_index()]];
        if self.drops.has_outer() {
            self.drops.outer_drops(cage, h, rate);
            for r in rate.iter_mut() {
                *r *= sp.cage;
            }
        } else {
            h.fill(0.0);
            rate.fill(0.0);
        }
        if self.drops.has_inner() && self.drops.inner_may_act(angles) {
            // the inner drops' own buffers, only where some inner contact may have one
            let z = h.len();
            let mut inline = [[0.0f64; INLINE_BALLS]; 2];
            let mut heap = Vec::new();
            let (hi, ri) = ball_buffers(&mut inline, &mut heap, z);
            self.drops.inner_drops(angles, [sp.cage, sp.shaft], hi, ri);
            for i in 0..z {
                h[i] += hi[i];
                rate[i] += ri[i];
            }
        }
    }

    /// Calls `f(i, e_i, ball)` for every quasi-static ball of state `y` at speeds `sp`;
    /// returns the cage direction `(cos, sin)` of the cage angle.
    pub(super) fn for_each_series_ball(
        &self,
        sp: Speeds,
        y: &[f64],
        mut f: impl FnMut(usize, (f64, f64), &SeriesBall),
    ) -> [f64; 2] {
        let z = self.layout.n_balls();
        let mut inline = [[0.0f64; INLINE_BALLS]; 2];
        let mut heap = Vec::new();
        let (h, rate) = ball_buffers(&mut inline, &mut heap, z);
        self.series_drops(sp, y, h, rate);
        let ring = self.contact_ring(y);
        let (sc, cc) = y[self.layout.cage_angle_index()].sin_cos();
        let law = self.contacts.law;
        let pitch = &self.pitch[..z];
        let (h, rate) = (&h[..z], &rate[..z]);
        for i in 0..z {
            let e = ball_direction(pitch[i], cc, sc);
            let b = self.series.ball(law, ring, e, sp.cage, (h[i], rate[i]));
            f(i, e, &b);
        }
        [cc, sc]
    }

    /// Net force on the inner race (N) and, if `RHS`, the whole right-hand side into
    /// `dydt` for quasi-static balls (module docs). Out of line: inlined into
    /// [`BearingModel::derivatives`] it changes how the inertial path next to it is
    /// compiled (±1.5 % instructions per default run).
    #[inline(never)]
    pub(super) fn series_forces<const RHS: bool>(
        &self,
        t: f64,
        sp: Speeds,
        y: &[f64],
        dydt: &mut [f64],
    ) -> (f64, f64) {
        let l = &self.layout;
        let y = &y[..l.state_dim()];
        let ring = Ring::of_state(l, y);
        // Σ N_i e_i: on the housing, and reversed on the ring
        let (mut gx, mut gy) = (0.0, 0.0);
        let cage_direction = self.for_each_series_ball(sp, y, |_, (c, s), b| {
            gx += b.force * c;
            gy += b.force * s;
        });
        let mut fx = -self.support_stiffness * ring.x - self.support_damping * ring.xd - gx;
        let mut fy =
            -self.support_stiffness * ring.y - self.support_damping * ring.yd - self.load - gy;
        if let Some(f) = self.rotor_force(t, y[l.shaft_angle_index()], sp.shaft) {
            fx += f[0];
            fy += f[1];
        }
        if RHS {
            let dydt = &mut dydt[..l.state_dim()];
            self.ring_and_angle_rates(ring, [fx, fy], sp, dydt);
            if let Some(h) = &self.housing {
                self.bodies_rhs(h, [gx, gy], cage_direction, y, dydt);
            }
        }
        (fx, fy)
    }
}

#[cfg(test)]
mod tests;
