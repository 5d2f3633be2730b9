//! What a state gives besides its derivatives: the switching functions of the contacts
//! (for an integrator that locates them), the inner race's acceleration and the sensor's
//! reading — each from the same contact function (`crate::model::ball`) and kernels as
//! the right-hand side ([`crate::kernel`]).

use super::ball::{ball_direction, Ball, Deflections, Drops, INLINE_BALLS};
use super::quasi_static::RollingElements;
use super::BearingModel;

impl BearingModel {
    /// The switching functions of the right-hand side (what the [`ode::System::switches`]
    /// implementation writes, `2z` of them): the contact deflections of the ball loop,
    /// `g[i] = δ_o,i` and `g[z + i] = δ_i,i` (m; the inner one also for a ball out of reach,
    /// `R_i + D/2 − X_i − h_i`), from `Contacts::ball` as everywhere. Where one turns positive a contact closes and its force
    /// jumps by the damper's `c δ̇` (module docs, `N = max(0, E + c δ̇)` while `δ > 0`):
    /// the discontinuities an adaptive integrator with switch location steps onto
    /// (`docs/numerics.md` §1.14). `g` must have `2z` entries, `y` the state's length.
    ///
    /// Quasi-static balls ([`crate::RollingElements::QuasiStatic`]) have one switching
    /// function each, their total approach `g[i] = δ_i` (m, [`crate::quasi_static`]):
    /// `g` then needs [`BearingModel::n_switches`] `= z` entries.
    pub fn contact_switches(&self, t: f64, y: &[f64], g: &mut [f64]) {
        if self.rolling == RollingElements::QuasiStatic {
            return self.series_switches(t, y, g);
        }
        let l = &self.layout;
        let z = l.n_balls();
        let (g_out, g_in) = g[..2 * z].split_at_mut(z);
        let ring = self.contact_ring(y);
        let cage = y[l.cage_angle_index()];
        let (sc, cc) = cage.sin_cos();
        let xs = &y[l.ball_positions()];
        // the drops (their rates, not needed, into a scratch buffer)
        let mut inline = [0.0f64; INLINE_BALLS];
        let mut heap = Vec::new();
        let scratch: &mut [f64] = if z <= INLINE_BALLS {
            &mut inline[..z]
        } else {
            heap.resize(z, 0.0);
            &mut heap
        };
        if self.drops.has_inner() {
            let sp = self.speeds(t, y[l.shaft_angle_index()]);
            let angles = [cage, y[l.shaft_angle_index()]];
            self.drops
                .inner_drops(angles, [sp.cage, sp.shaft], g_in, scratch);
        } else {
            g_in.fill(0.0);
        }
        if self.drops.has_outer() {
            self.drops.outer_drops(cage, g_out, scratch);
        } else {
            g_out.fill(0.0);
        }
        let k = &self.contacts;
        for i in 0..z {
            let (c, s) = ball_direction(self.pitch[i], cc, sc);
            let xi = xs[i];
            let ball = Ball {
                c,
                s,
                q: self.q_ref + xi,
                xi,
                qd: 0.0,
            };
            let drops = Drops {
                h_in: g_in[i],
                h_out: g_out[i],
                ..Drops::default()
            };
            let b = k.ball::<Deflections>(k.law, ring, ball, 0.0, drops);
            (g_in[i], g_out[i]) = (b.delta_in, b.delta_out);
        }
    }

    /// Acceleration `(ẍ, ÿ)` of the inner race, m/s², from the forces of state `y` at time
    /// `t_s` (s; the speeds of a varying drive depend on it).
    ///
    /// # Errors
    /// [`crate::ModelError::StateLength`] for a state of the wrong length.
    pub fn inner_race_acceleration(
        &self,
        t_s: f64,
        y: &[f64],
    ) -> Result<[f64; 2], crate::ModelError> {
        self.layout.check_state(y)?;
        Ok(self.inner_race_acceleration_unchecked(t_s, y))
    }

    /// The sensor's reading (m/s²) for state `y` at time `t_s` (s): the absolute
    /// acceleration of the last body of the housing's chain (the last resonance, or the
    /// housing itself without resonance) along the sensor's direction
    /// ([`crate::Housing::with_sensor_direction_rad`]); `None` for a rigid housing.
    ///
    /// # Errors
    /// [`crate::ModelError::StateLength`] for a state of the wrong length.
    pub fn sensor_acceleration(
        &self,
        t_s: f64,
        y: &[f64],
    ) -> Result<Option<f64>, crate::ModelError> {
        self.layout.check_state(y)?;
        let mut scratch = Vec::new();
        Ok(self.sensor_acceleration_unchecked(t_s, y, &mut scratch))
    }

    /// [`Self::sensor_acceleration`] without the length check; `scratch` holds a
    /// right-hand side when the sensor is on the housing (resized as needed).
    pub(crate) fn sensor_acceleration_unchecked(
        &self,
        t: f64,
        y: &[f64],
        scratch: &mut Vec<f64>,
    ) -> Option<f64> {
        let h = self.housing.as_ref()?;
        let l = &self.layout;
        let [c, s] = h.sensor_axis;
        let top = h.bodies.len() - 1;
        let a = if top > 0 {
            // the last resonance feels its own link only: the right-hand side's arithmetic
            let inv = h.bodies[top].inv_mass;
            self.link_force(h, top, y).map(|f| f * inv)
        } else {
            scratch.resize(l.state_dim(), 0.0);
            self.derivatives(t, y, scratch);
            let j = l.velocity_index(l.housing_index());
            [scratch[j], scratch[j + 1]]
        };
        Some(a[0] * c + a[1] * s)
    }

    pub(crate) fn inner_race_acceleration_unchecked(&self, t: f64, y: &[f64]) -> [f64; 2] {
        let speeds = self.speeds(t, y[self.layout.shaft_angle_index()]);
        let (fx, fy) = match self.rolling {
            RollingElements::Inertial => self.forces_fast::<false>(t, speeds, y, &mut []),
            RollingElements::QuasiStatic => self.series_forces::<false>(t, speeds, y, &mut []),
        };
        [fx / self.inner_mass, fy / self.inner_mass]
    }

    /// The switching functions of quasi-static balls: `g[i] = δ_i` (m), `z` of them.
    pub(super) fn series_switches(&self, t: f64, y: &[f64], g: &mut [f64]) {
        let sp = self.speeds(t, y[self.layout.shaft_angle_index()]);
        let g = &mut g[..self.layout.n_balls()];
        self.for_each_series_ball(sp, y, |i, _, b| g[i] = b.delta);
    }
}
