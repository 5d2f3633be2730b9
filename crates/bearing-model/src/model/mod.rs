//! The bearing model: a validated, immutable parameter set with its derived constants.
//!
//! # Coordinates and state
//!
//! Outer race fixed, centred at the origin; angles from +x counter-clockwise (90° top,
//! 270° bottom). Generalised coordinates `q = (x, y, q_1 … q_z)`: the inner-race centre and
//! the radial distance of each ball centre from the origin (m). Ball `i` (0-based) sits at
//! `θ_i = θ_c + 2π i / z`; the cage angle `θ_c` is *prescribed* (pure rolling,
//! `θ̇_c = ω_c = ω_s (1 − γ)/2` rad/s, the cage ratio of
//! [`bearing_kinematics::Geometry::cage_ratio`]), a rheonomic constraint, but carried in
//! the state so that a varying speed needs no change of the equations. The state vector
//! ([`StateLayout`]) is
//!
//! `[x, y, ξ_1 … ξ_z, ẋ, ẏ, ξ̇_1 … ξ̇_z, θ_c, θ_s]` (length `2z + 6`),
//!
//! where `ξ_i = q_i − (R_o − D/2)` (m) is the ball's radial position measured from where it
//! touches the undamaged outer race (`q_i` itself is ~20 mm while the contact deflections
//! are µm; storing the offset keeps the integrator's relative tolerance meaningful) and
//! `θ_s` the shaft angle (`θ̇_s = ω_s`, for shaft-synchronous outputs and inner-race
//! defects). Angles grow without bound; only their sine and cosine are used. Quasi-static
//! balls ([`crate::RollingElements::QuasiStatic`], [`crate::quasi_static`]) have no
//! coordinates: `[x, y, ẋ, ẏ, θ_c, θ_s]`.
//!
//! # Where the equations live
//!
//! The fields are private to this module; the modules below it, which hold the rest of
//! `impl BearingModel`, read them (they import nothing from each other but the shared
//! `ball` and [`quasi_static`] definitions, which know nothing of the model):
//!
//! * the validation and the derived constants: [`builder`] (the one constructor);
//! * the contact kinematics and forces of one ball: `crate::model::ball`; of a
//!   quasi-static ball: [`quasi_static`];
//! * the right-hand side: [`kernel`]; the bodies' part with a moving housing:
//!   `crate::model::bodies` (the housing itself: [`crate::housing`]);
//! * the energies, generalised forces and Lagrangian residual: [`energies`];
//! * the static equilibrium: [`equilibrium`]; the switching functions and the other
//!   outputs of a state: [`outputs`];
//! * the defect drops: [`crate::defect`]; the state's index arithmetic: [`crate::state`].
//!
//! ```
//! use bearing_model::presets;
//! let model = presets::cwru_6205().unwrap();
//! let y = model.static_equilibrium().unwrap().state;
//! let a = model.inner_race_acceleration(0.0, &y).unwrap();
//! // at rest in equilibrium: only the contact dampers see the rolling over the displaced
//! // ring (δ̇ = −∂X/∂θ ω_c ≠ 0), a tiny force compared with the load W/M = 1000 m/s²
//! assert!(a[0].abs() < 1.0 && a[1].abs() < 1.0);
//! ```

use std::sync::Arc;

mod ball;
mod bodies;
pub mod builder;
pub mod energies;
pub mod equilibrium;
pub mod kernel;
pub mod outputs;
pub mod quasi_static;

use self::ball::Contacts;
use self::quasi_static::{RollingElements, SeriesContact};
use crate::contact::ContactLaw;
use crate::defect::Defect;
use crate::drops::DefectDrops;
use crate::error::ModelError;
use crate::housing::{Housing, HousingModel};
use crate::rotor::Rotor;
use crate::slip::Slip;
use crate::speed::{Drive, SpeedProfile, Speeds};
use crate::state::StateLayout;
use crate::surface::Surfaces;
use bearing_kinematics::{units, Geometry};

/// A validated 2-D ball-bearing model (see the module docs for the equations); built with
/// [`BearingModel::builder`] or a [`crate::presets`] builder.
#[derive(Debug, Clone)]
pub struct BearingModel {
    geometry: Geometry,
    layout: StateLayout,
    contacts: Contacts,
    /// Outer raceway radius `R_o` and the ball radius `D/2`, m.
    r_out: f64,
    half_ball: f64,
    /// Reference radius `R_o − D/2` of the ball coordinate: `q_i = q_ref + ξ_i`, m.
    q_ref: f64,
    inner_mass: f64,
    ball_mass: f64,
    /// `1 / m_b`, 1/kg.
    inv_ball_mass: f64,
    support_stiffness: f64,
    support_damping: f64,
    load: f64,
    /// Shaft and cage speed, rad/s: the constants of a constant drive, the values at
    /// `t = 0` of a varying one.
    shaft_speed: f64,
    cage_speed: f64,
    /// The varying drive (speed profile, slip), `None` at constant speed without slip.
    drive: Option<Drive>,
    defects: Vec<Defect>,
    /// The form of the rolling surfaces ([`crate::surface`]).
    surfaces: Surfaces,
    /// The rotor's forces on the inner race ([`crate::rotor`]), `None` without any.
    rotor: Option<Rotor>,
    /// The defects, cached for the ball search by the contact they act on.
    drops: DefectDrops,
    /// `(cos, sin)` of the pitch angles `2πi/z`.
    pitch: Vec<[f64; 2]>,
    /// The moving housing and its resonance chain, `None` for a rigid housing.
    housing: Option<HousingModel>,
    /// How the balls are modelled.
    rolling: RollingElements,
    /// The constants of quasi-static balls (derived for either model).
    series: SeriesContact,
}

impl BearingModel {
    /// The geometry.
    pub fn geometry(&self) -> &Geometry {
        &self.geometry
    }
    /// The layout of the state vector.
    pub fn state_layout(&self) -> &StateLayout {
        &self.layout
    }
    /// Number of balls `z`.
    pub fn n_balls(&self) -> usize {
        self.layout.n_balls()
    }
    /// Inner-race(+shaft) mass `M`, kg.
    pub fn inner_mass_kg(&self) -> f64 {
        self.inner_mass
    }
    /// Ball mass `m_b`, kg.
    pub fn ball_mass_kg(&self) -> f64 {
        self.ball_mass
    }
    /// How the rolling elements are modelled ([`RollingElements`]).
    pub fn rolling_elements(&self) -> RollingElements {
        self.rolling
    }
    /// Series stiffness `K = (K_i^(−1/n) + K_o^(−1/n))^(−n)` of one ball's two contacts,
    /// N/m^n (what a quasi-static ball uses, [`crate::quasi_static`]).
    pub fn series_contact_stiffness(&self) -> f64 {
        self.series.k
    }
    /// Equivalent damper of one ball's two contact dampers in series, N·s/m (what a
    /// quasi-static ball uses, [`crate::contact::series_damping`]).
    pub fn series_contact_damping_n_s_per_m(&self) -> f64 {
        self.series.damping
    }
    /// Number of switching functions of [`Self::contact_switches`]: `2z` (inner and
    /// outer contacts) for inertial balls, `z` for quasi-static ones.
    pub fn n_switches(&self) -> usize {
        match self.rolling {
            RollingElements::Inertial => 2 * self.layout.n_balls(),
            RollingElements::QuasiStatic => self.layout.n_balls(),
        }
    }
    /// Contact law.
    pub fn contact_law(&self) -> ContactLaw {
        self.contacts.law
    }
    /// Radial stiffnesses `(K_i, K_o)` of the inner and outer contact, N/m^n.
    pub fn contact_stiffness(&self) -> (f64, f64) {
        (self.contacts.k_in, self.contacts.k_out)
    }
    /// Contact damping `c`, N·s/m.
    pub fn contact_damping_n_s_per_m(&self) -> f64 {
        self.contacts.damping
    }
    /// Support stiffness `K_s`, N/m.
    pub fn support_stiffness_n_per_m(&self) -> f64 {
        self.support_stiffness
    }
    /// Support damping `C_s`, N·s/m.
    pub fn support_damping_n_s_per_m(&self) -> f64 {
        self.support_damping
    }
    /// Radial load `W` (towards 270°), N.
    pub fn load_n(&self) -> f64 {
        self.load
    }
    /// Shaft speed `ω_s`, rad/s (with a speed profile: at `t = 0`).
    pub fn shaft_speed_rad_s(&self) -> f64 {
        self.shaft_speed
    }
    /// Cage speed `ω_c = ω_s (1 − γ)/2`, rad/s (with a speed profile: at `t = 0`, without
    /// slip).
    pub fn cage_speed_rad_s(&self) -> f64 {
        self.cage_speed
    }
    /// Shaft speed `ω_s(t)` at `t_s` (s), rad/s.
    pub fn shaft_speed_at_rad_s(&self, t_s: f64) -> f64 {
        self.speeds(t_s, 0.0).shaft
    }
    /// Cage speed `ω_c` at `t_s` (s) and shaft angle `shaft_angle_rad` (rad; the slip is a
    /// function of it, see [`crate::slip`]), rad/s.
    pub fn cage_speed_at_rad_s(&self, t_s: f64, shaft_angle_rad: f64) -> f64 {
        self.speeds(t_s, shaft_angle_rad).cage
    }
    /// The speed profile, if the speed varies (`None` at constant speed).
    pub fn speed_profile(&self) -> Option<&Arc<dyn SpeedProfile>> {
        self.drive.as_ref().map(|d| &d.profile)
    }
    /// The slip, if any.
    pub fn slip(&self) -> Option<&Slip> {
        self.drive.as_ref().and_then(|d| d.slip.as_ref())
    }
    /// The semi-axes `(a, b)` (m) of the Hertz contact ellipses of the outer and the
    /// inner contact (`[outer, inner]`; `a` across, `b` along the rolling direction)
    /// under the ball load `q_n` (N), from the model's contact stiffnesses
    /// ([`crate::contact::hertz_semi_axes`]).
    ///
    /// # Errors
    /// [`ModelError::Parameter`] for a groove whose curvature difference is outside
    /// `[0, 1)`.
    pub fn contact_semi_axes_m(&self, q_n: f64) -> Result<[(f64, f64); 2], ModelError> {
        use crate::contact::{hertz_semi_axes, inner_curvature, outer_curvature};
        let g = &self.geometry;
        let proj = self.contacts.law.radial_projection(g.contact_angle_rad());
        let d = g.ball_diameter_m();
        let (so, fo) = outer_curvature(d, g.outer_raceway_radius_m(), g.outer_groove_factor());
        let (si, fi) = inner_curvature(d, g.inner_raceway_radius_m(), g.inner_groove_factor());
        Ok([
            hertz_semi_axes(so, fo, self.contacts.k_out / proj, q_n)?,
            hertz_semi_axes(si, fi, self.contacts.k_in / proj, q_n)?,
        ])
    }
    /// The balls' wandering spin axis ([`crate::axis_wander`]), if any.
    pub fn ball_axis_wander(&self) -> Option<crate::BallAxisWander> {
        self.drops.ball_axis_wander()
    }
    /// Shaft frequency `ω_s / 2π`, Hz (at `t = 0`).
    pub fn shaft_frequency_hz(&self) -> f64 {
        units::rad_per_s_to_hz(self.shaft_speed)
    }
    /// Ball-pass frequency of the outer race, Hz (negative for clockwise rotation).
    pub fn bpfo_hz(&self) -> f64 {
        self.geometry.fault_multiples().bpfo * self.shaft_frequency_hz()
    }
    /// The housing (with its resonances and the sensor's direction), `None` for a rigid
    /// housing (outer race fixed).
    pub fn housing(&self) -> Option<&Housing> {
        self.housing.as_ref().map(|h| &h.spec)
    }
    /// The defects.
    pub fn defects(&self) -> &[Defect] {
        &self.defects
    }
    /// The form of the rolling surfaces (smooth unless set, [`crate::surface`]).
    pub fn surfaces(&self) -> &Surfaces {
        &self.surfaces
    }
    /// The rotor's forces on the inner race ([`crate::rotor`]; `None` without any).
    pub fn rotor(&self) -> Option<&Rotor> {
        self.rotor.as_ref()
    }
    /// The external force on the inner race, N: the load `(0, −W)` and the rotor's
    /// forces at time `t` (s), shaft angle `shaft_angle` (rad) and speed `shaft_speed`
    /// (rad/s). One definition for the right-hand sides, the energies and the residual.
    fn external_force(&self, t: f64, shaft_angle: f64, shaft_speed: f64) -> [f64; 2] {
        match self.rotor_force(t, shaft_angle, shaft_speed) {
            None => [0.0, -self.load],
            Some(f) => [f[0], f[1] - self.load],
        }
    }
    /// The rotor's part of [`Self::external_force`], N (`None` without a rotor: the
    /// right-hand sides then add nothing, and stay the rotor-free model to the bit).
    #[inline(always)]
    fn rotor_force(&self, t: f64, shaft_angle: f64, shaft_speed: f64) -> Option<[f64; 2]> {
        self.rotor.as_ref().map(|r| {
            // the unbalance's tangential part needs the shaft's acceleration
            let accel = match &self.drive {
                Some(d) if r.unbalance_kg_m() != 0.0 => d.profile.acceleration_rad_s2(t),
                _ => 0.0,
            };
            r.force(t, shaft_angle, shaft_speed, accel)
        })
    }
    /// Angle of ball `i` for the cage angle `cage_rad`, rad.
    pub fn ball_angle_rad(&self, i: usize, cage_rad: f64) -> f64 {
        cage_rad + 2.0 * std::f64::consts::PI * i as f64 / self.n_balls() as f64
    }
    /// Reference radius `R_o − D/2` of the ball coordinate: `q_i = (R_o − D/2) + ξ_i`, m.
    pub fn ball_reference_radius_m(&self) -> f64 {
        self.q_ref
    }
    /// The defects as the ball search sees them (for the tests of `crate::drops`).
    #[cfg(test)]
    pub(crate) fn defect_drops(&self) -> &DefectDrops {
        &self.drops
    }

    /// Shaft and cage speeds at time `t` (s) and shaft angle `shaft` (rad): the model's
    /// constants at constant speed (the arithmetic of every constant-speed run).
    #[inline(always)]
    fn speeds(&self, t: f64, shaft: f64) -> Speeds {
        match &self.drive {
            None => Speeds {
                shaft: self.shaft_speed,
                cage: self.cage_speed,
                cage_acceleration: None,
            },
            Some(d) => d.speeds(t, shaft),
        }
    }

    /// [`Self::speeds`] with the cage's angular acceleration `ω̇_c` (rad/s²; zero at
    /// constant speed), computed together (`crate::speed::Drive::speeds_and_cage_acceleration`).
    #[inline(always)]
    fn speeds_and_cage_acceleration(&self, t: f64, shaft: f64) -> Speeds {
        match &self.drive {
            None => Speeds {
                cage_acceleration: Some(0.0),
                ..self.speeds(t, shaft)
            },
            Some(d) => d.speeds_and_cage_acceleration(t, shaft),
        }
    }

    /// The cage's angular acceleration `ω̇_c` (rad/s²) at `t` (s), shaft angle `shaft`.
    fn cage_acceleration(&self, t: f64, shaft: f64) -> f64 {
        self.speeds_and_cage_acceleration(t, shaft)
            .cage_acceleration
            .unwrap_or(0.0)
    }
}

impl<S: ode::State> ode::System<S> for BearingModel {
    #[inline]
    fn rhs(&self, t: f64, y: &S, dydt: &mut S) {
        self.derivatives(t, y.as_slice(), dydt.as_mut_slice());
    }

    fn switch_count(&self) -> usize {
        self.n_switches()
    }

    fn switches(&self, t: f64, y: &S, g: &mut [f64]) {
        self.contact_switches(t, y.as_slice(), g);
    }
}
