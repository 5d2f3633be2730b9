//! The contact kinematics and forces of one ball — one function, `Contacts::ball`, for
//! every caller (the right-hand side of `crate::kernel`, the energies, the contact outputs,
//! the static equilibrium) — and the small types they share: the ring, a ball, its drops,
//! the ball directions and the scratch buffers of the ball loops.
//!
//! # One ball's contacts
//!
//! Ball `i` at `θ_i = θ_c + 2πi/z` (direction `e_i = (cos θ_i, sin θ_i)`), radial position
//! `q_i = (R_o − D/2) + ξ_i` (m), inner race at `r = (x, y)` (m). With
//! `X_i = |q_i e_i − r|` and the unit vector `u_i = (q_i e_i − r)/X_i`:
//!
//! * deflections (m, positive = compression), with the drops `h_i`, `h_o` (m) the defects
//!   put into the inner and the outer contact ([`crate::defect`], `crate::drops`; functions
//!   of the angles only, hence of time): `δ_i = R_i + D/2 − X_i − h_i`, `δ_o = ξ_i − h_o`;
//! * derivatives: `∂X/∂x = −u_x`, `∂X/∂y = −u_y`, `∂X/∂q = u·e`,
//!   `∂X/∂θ = q (u_y cos θ − u_x sin θ)`;
//! * compression rates (m/s): `δ̇_i = u_x ẋ + u_y ẏ − (u·e) q̇ − ∂X/∂θ ω_c − ḣ_i`,
//!   `δ̇_o = q̇ − ḣ_o` (the rolling terms: the ball rolls over the displaced ring at the cage
//!   speed `ω_c`, rad/s, and the drops change as the defects move);
//! * forces (N): elastic `E = K δ^n` ([`crate::ContactLaw::compressed_force`]) and total
//!   `N = max(0, E + c δ̇)` while `δ > 0` (the damper never pulls), zero otherwise.
//!
//! The inner contact is evaluated only for a ball within reach of the inner race (tested
//! on the squared distance, so a ball out of reach costs no square root or division).
//!
//! What a caller needs is a compile-time choice (`Needs`): the right-hand side wants the
//! dampers and, unless it only asks for the ring's force, the outer contact; the contact
//! outputs also want the gap of a ball out of reach; the static equilibrium wants no
//! velocities and no dampers. The unused parts are never computed.

use crate::contact::ContactLaw;
use crate::state::StateLayout;

/// What a caller of [`Contacts::ball`] needs, as compile-time flags: the kernel pays only
/// for what it uses.
pub(crate) trait Needs {
    /// Compression rates and dampers. `false` is the static equilibrium: no velocities,
    /// no dampers, and the unit vector `u` by two correctly rounded divisions (the
    /// dynamic path multiplies by one reciprocal, for speed; the static solve keeps its
    /// divisions so that the start state of a run, to which the integration is sensitive
    /// to the last bit, stays what it has always been).
    const DAMPED: bool;
    /// The outer contact (`false`: only the ring's force is asked for).
    const OUTER: bool;
    /// The (negative) inner deflection of a ball out of reach of the inner race
    /// (`false`: it is left at `−1`).
    const GAP: bool;
}

/// The right-hand side, energies, generalised forces and contact forces.
pub(crate) struct Dynamic;
impl Needs for Dynamic {
    const DAMPED: bool = true;
    const OUTER: bool = true;
    const GAP: bool = false;
}

/// The inner race's acceleration alone.
pub(crate) struct RingOnly;
impl Needs for RingOnly {
    const DAMPED: bool = true;
    const OUTER: bool = false;
    const GAP: bool = false;
}

/// The contact deflections, gaps included.
pub(crate) struct WithGap;
impl Needs for WithGap {
    const DAMPED: bool = true;
    const OUTER: bool = true;
    const GAP: bool = true;
}

/// The deflections alone, gaps included (the switching functions).
pub(crate) struct Deflections;
impl Needs for Deflections {
    const DAMPED: bool = false;
    const OUTER: bool = true;
    const GAP: bool = true;
}

/// The static equilibrium.
pub(crate) struct Static;
impl Needs for Static {
    const DAMPED: bool = false;
    const OUTER: bool = true;
    const GAP: bool = false;
}

/// The inner race: centre `(x, y)` (m) and its velocity `(ẋ, ẏ)` (m/s).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Ring {
    pub x: f64,
    pub y: f64,
    pub xd: f64,
    pub yd: f64,
}

impl Ring {
    /// The ring of state `y`.
    #[inline(always)]
    pub(crate) fn of_state(l: &StateLayout, y: &[f64]) -> Self {
        Self {
            x: y[StateLayout::RING_X],
            y: y[StateLayout::RING_Y],
            xd: y[l.velocity_index(StateLayout::RING_X)],
            yd: y[l.velocity_index(StateLayout::RING_Y)],
        }
    }

    /// The housing's centre and velocity in state `y` (a layout with a housing).
    #[inline(always)]
    pub(crate) fn of_housing(l: &StateLayout, y: &[f64]) -> Self {
        let j = l.housing_index();
        Self {
            x: y[j],
            y: y[j + 1],
            xd: y[l.velocity_index(j)],
            yd: y[l.velocity_index(j + 1)],
        }
    }

    /// This ring relative to the outer race at `o` (positions and velocities).
    #[inline(always)]
    pub(crate) fn relative_to(self, o: Ring) -> Self {
        Self {
            x: self.x - o.x,
            y: self.y - o.y,
            xd: self.xd - o.xd,
            yd: self.yd - o.yd,
        }
    }
}

/// One ball: direction `(cos θ, sin θ)`, radial position `q` (m), its offset from the
/// undamaged outer race `ξ = q − (R_o − D/2)` (m; `δ_o` is formed from it, the small
/// number) and radial velocity `q̇` (m/s). The state holds `ξ` (then `q = q_ref + ξ`);
/// the static solve holds `q` (then `ξ = q + D/2 − R_o`).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Ball {
    pub c: f64,
    pub s: f64,
    pub q: f64,
    pub xi: f64,
    pub qd: f64,
}

/// The drops the defects put into one ball's contacts: depths `h` (m) and their time
/// rates `ḣ` (m/s), zero where no defect is.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Drops {
    pub h_in: f64,
    pub rate_in: f64,
    pub h_out: f64,
    pub rate_out: f64,
}

/// Direction `(cos θ_i, sin θ_i)` of a ball at pitch angle `2πi/z` (`pitch` = its cosine
/// and sine) for the cage angle's cosine `cc` and sine `sc`, by angle addition.
#[inline(always)]
pub(crate) fn ball_direction(pitch: [f64; 2], cc: f64, sc: f64) -> (f64, f64) {
    let [cp, sp] = pitch;
    (cc * cp - sc * sp, sc * cp + cc * sp)
}

/// Kinematics and forces of one ball's two contacts (zero where not computed).
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct BallContact {
    pub ux: f64,
    pub uy: f64,
    /// `∂X/∂q = u·e`.
    pub dx_dq: f64,
    /// `∂X/∂θ`, m/rad.
    pub dx_dtheta: f64,
    pub delta_in: f64,
    pub delta_out: f64,
    /// Compression rates due to the velocities `q̇` (without the rolling terms), m/s.
    pub rate_in_rel: f64,
    pub rate_out_rel: f64,
    /// Time rates `ḣ` of the defects' drops into the inner and outer contact, m/s.
    pub drop_rate_in: f64,
    pub drop_rate_out: f64,
    /// Total normal forces `N`, N.
    pub force_in: f64,
    pub force_out: f64,
    /// Elastic forces `E = K δ^n`, N.
    pub elastic_in: f64,
    pub elastic_out: f64,
}

/// The constants of the contact equations, derived once when the model is built.
#[derive(Debug, Clone)]
pub(crate) struct Contacts {
    pub law: ContactLaw,
    /// Radial stiffnesses `K_i`, `K_o` (N/m^n, the contact angle's projection included).
    pub k_in: f64,
    pub k_out: f64,
    /// Viscous damping `c` of each contact, N·s/m.
    pub damping: f64,
    /// `R_i + D/2`: the centre distance below which a ball touches the inner race, m.
    pub reach: f64,
    /// `reach²`, m².
    pub reach2: f64,
}

impl Contacts {
    /// The contact kinematics and forces of one ball (module docs): the one definition,
    /// for the law `law` (the hot path passes it as a constant), the ring `ring`, the ball
    /// `ball`, the cage speed `w` (rad/s) and the defects' drops at the ball.
    #[inline(always)]
    pub(crate) fn ball<N: Needs>(
        &self,
        law: ContactLaw,
        ring: Ring,
        ball: Ball,
        w: f64,
        drops: Drops,
    ) -> BallContact {
        let mut b = BallContact::default();
        let Ball { c, s, q, xi, qd } = ball;
        let dx = q * c - ring.x;
        let dy = q * s - ring.y;
        let d2 = dx * dx + dy * dy;
        if d2 < self.reach2 {
            let dist = d2.sqrt();
            b.delta_in = self.reach - dist - drops.h_in;
            // without a drop, being within reach is the contact test (as it always was);
            // a drop may open a contact within reach
            if drops.h_in == 0.0 || b.delta_in > 0.0 {
                (b.ux, b.uy) = if N::DAMPED {
                    let inv = 1.0 / dist;
                    (dx * inv, dy * inv)
                } else {
                    (dx / dist, dy / dist)
                };
                b.dx_dq = b.ux * c + b.uy * s;
                b.elastic_in = law.compressed_force(self.k_in, b.delta_in);
                b.force_in = if N::DAMPED {
                    b.dx_dtheta = q * (b.uy * c - b.ux * s);
                    b.rate_in_rel = b.ux * ring.xd + b.uy * ring.yd - b.dx_dq * qd;
                    self.damped(
                        b.elastic_in,
                        b.rate_in_rel - b.dx_dtheta * w - drops.rate_in,
                    )
                } else {
                    b.elastic_in
                };
            }
        } else {
            // out of reach: the (negative) deflection only when asked for
            b.delta_in = if N::GAP {
                self.reach - d2.sqrt() - drops.h_in
            } else {
                -1.0
            };
        }
        b.drop_rate_in = drops.rate_in;
        if N::OUTER {
            b.delta_out = xi - drops.h_out;
            b.drop_rate_out = drops.rate_out;
            b.rate_out_rel = qd;
            if b.delta_out > 0.0 {
                b.elastic_out = law.compressed_force(self.k_out, b.delta_out);
                b.force_out = if N::DAMPED {
                    self.damped(b.elastic_out, qd - drops.rate_out)
                } else {
                    b.elastic_out
                };
            }
        }
        b
    }

    /// Total normal force `N = max(0, E + c δ̇)` of a compressed contact with elastic force
    /// `e` (N) and compression rate `rate` (m/s): the damper never makes a contact pull.
    #[inline(always)]
    fn damped(&self, e: f64, rate: f64) -> f64 {
        (e + self.damping * rate).max(0.0)
    }
}

/// Balls whose drops the right-hand side keeps on the stack (more balls: one allocation
/// per call).
pub(crate) const INLINE_BALLS: usize = 32;

/// Two scratch buffers of `z` values each (the drops `h` and their rates): in `inline`,
/// on the caller's stack, for up to [`INLINE_BALLS`] balls, else in `heap`.
#[inline(always)]
pub(crate) fn ball_buffers<'a>(
    inline: &'a mut [[f64; INLINE_BALLS]; 2],
    heap: &'a mut Vec<f64>,
    z: usize,
) -> (&'a mut [f64], &'a mut [f64]) {
    if z <= INLINE_BALLS {
        let [h, r] = inline;
        (&mut h[..z], &mut r[..z])
    } else {
        heap.resize(2 * z, 0.0);
        heap.split_at_mut(z)
    }
}
