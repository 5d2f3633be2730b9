//! The bearing model: parameters, energies, generalised forces and equations of motion.
//!
//! # Coordinates and state
//!
//! Outer race fixed, centred at the origin; angles from +x counter-clockwise (90° top,
//! 270° bottom). Generalised coordinates `q = (x, y, q_1 … q_z)`: the inner-race centre and
//! the radial distance of each ball centre from the origin. Ball `i` (0-based) sits at
//! `θ_i = θ_c + 2π i / z`; the cage angle `θ_c` is *prescribed* (pure rolling,
//! `θ̇_c = ω_c = ω_s (1 − γ)/2`), a rheonomic constraint, but carried in the state so that
//! a varying speed needs no change of the equations. The state vector is
//!
//! `[x, y, ξ_1 … ξ_z, ẋ, ẏ, ξ̇_1 … ξ̇_z, θ_c, θ_s]` (length `2z + 6`),
//!
//! where `ξ_i = q_i − (R_o − D/2)` is the ball's radial position measured from where it
//! touches the undamaged outer race (`q_i` itself is ~20 mm while the contact deflections
//! are µm; storing the offset keeps the integrator's relative tolerance meaningful),
//!
//! `θ_s` being the shaft angle (`θ̇_s = ω_s`, for shaft-synchronous outputs and
//! inner-race defects). Angles grow without bound; only their sine and cosine are used.
//!
//! # Energies
//!
//! * `T = ½ M (ẋ² + ẏ²) + Σ ½ m_b (q̇_i² + q_i² ω_c²)` (+ constant spin energies) =
//!   `T₂ + T₀`, with `T₀ = Σ ½ m_b q_i² ω_c²`;
//! * `U = ½ K_s (x² + y²) + Σ [K_i/(n+1) δ_i,+^(n+1) + K_o/(n+1) δ_o,+^(n+1)]`;
//! * `F = ½ C_s (ẋ² + ẏ²) + Σ ½ c (δ̇_i² [δ_i > 0] + δ̇_o² [δ_o > 0])`;
//! * load: `Q_y = −W` (W pushes the inner race towards 270°).
//!
//! Deflections (positive = compression), `e_i = (cos θ_i, sin θ_i)`,
//! `X_i = |q_i e_i − (x, y)|`, `h(θ)` the defect drop on the outer race:
//!
//! `δ_i = R_i + D/2 − X_i`, `δ_o = q_i + D/2 − (R_o + h(θ_i))`.
//!
//! With `u_i = (q_i e_i − r)/X_i`: `∂X/∂x = −u_x`, `∂X/∂y = −u_y`, `∂X/∂q = u·e`,
//! `∂X/∂θ = q (u_y cos θ − u_x sin θ)`.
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
//! `dh/dt = ∂U/∂t − P − W ẏ` with `∂U/∂t = Σ ω_c (E_i ∂δ_i/∂θ + E_o ∂δ_o/∂θ)`; with `ω_c = 0`
//! this is `dE/dt = −2F + Q·q̇` for `E = T + U`. [`BearingModel::energies`] returns every term.
//!
//! ```
//! use bearing_model::presets;
//! let model = presets::cwru_6205().unwrap();
//! let y = model.static_equilibrium().unwrap().state;
//! let a = model.inner_race_acceleration(&y).unwrap();
//! // at rest in equilibrium: only the contact dampers see the rolling over the displaced
//! // ring (δ̇ = −∂X/∂θ ω_c ≠ 0), a tiny force compared with the load W/M = 1000 m/s²
//! assert!(a[0].abs() < 1.0 && a[1].abs() < 1.0);
//! ```

use crate::contact::{hertz_point_contact, inner_curvature, outer_curvature, ContactLaw, Material};
use crate::defect::{wrap_angle, Defect, DefectProfile, Race};
use crate::error::{check_finite, check_non_negative, check_positive, ModelError};
use crate::geometry::Geometry;
use std::f64::consts::PI;
use std::sync::Arc;

/// How the contact stiffnesses are obtained.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ContactStiffness {
    /// Hertz point contacts (`n = 3/2`) computed from the geometry and the material.
    Hertz(Material),
    /// Given stiffnesses `K_i`, `K_o` (N/m^n) of the inner and outer contact, law `F = K δ^n`.
    Explicit {
        /// Contact law (exponent).
        law: ContactLaw,
        /// Inner race/ball stiffness, N/m^n.
        inner: f64,
        /// Outer race/ball stiffness, N/m^n.
        outer: f64,
    },
}

/// Validating builder of a [`BearingModel`] (see [`BearingModel::builder`]).
///
/// Required: geometry, masses, contact stiffness. Everything else defaults to zero
/// (no damping, no support spring, no load, no rotation, no defect).
#[derive(Debug, Clone)]
pub struct ModelBuilder {
    geometry: Option<Geometry>,
    inner_mass: f64,
    ball_mass: f64,
    contact: Option<ContactStiffness>,
    contact_damping: f64,
    support_stiffness: f64,
    support_damping: f64,
    load: f64,
    shaft_speed: f64,
    defects: Vec<Defect>,
}

impl ModelBuilder {
    /// Sets the geometry.
    pub fn geometry(mut self, g: Geometry) -> Self {
        self.geometry = Some(g);
        self
    }
    /// Mass of the inner race with its share of the shaft, kg.
    pub fn inner_mass(mut self, m: f64) -> Self {
        self.inner_mass = m;
        self
    }
    /// Mass of one ball, kg.
    pub fn ball_mass(mut self, m: f64) -> Self {
        self.ball_mass = m;
        self
    }
    /// Contact stiffness (Hertz from material or explicit).
    pub fn contact(mut self, c: ContactStiffness) -> Self {
        self.contact = Some(c);
        self
    }
    /// Viscous damping `c` of each ball-race contact, N·s/m (active only in contact).
    pub fn contact_damping(mut self, c: f64) -> Self {
        self.contact_damping = c;
        self
    }
    /// Support stiffness `K_s` between inner race and ground, N/m.
    pub fn support_stiffness(mut self, k: f64) -> Self {
        self.support_stiffness = k;
        self
    }
    /// Support damping `C_s`, N·s/m.
    pub fn support_damping(mut self, c: f64) -> Self {
        self.support_damping = c;
        self
    }
    /// Static radial load `W` on the inner race towards 270° (downwards), N.
    pub fn load(mut self, w: f64) -> Self {
        self.load = w;
        self
    }
    /// Shaft speed `ω_s`, rad/s (positive = counter-clockwise).
    pub fn shaft_speed(mut self, w: f64) -> Self {
        self.shaft_speed = w;
        self
    }
    /// Shaft speed in rev/min (positive = counter-clockwise).
    pub fn shaft_speed_rpm(self, rpm: f64) -> Self {
        self.shaft_speed(rpm * 2.0 * PI / 60.0)
    }
    /// Adds a defect (several may be added).
    pub fn defect(mut self, d: Defect) -> Self {
        self.defects.push(d);
        self
    }
    /// Removes all defects (healthy bearing).
    pub fn clear_defects(mut self) -> Self {
        self.defects.clear();
        self
    }

    /// Validates and builds the model.
    ///
    /// # Errors
    /// [`ModelError::InvalidParameter`] naming the field: geometry or contact stiffness not
    /// set (`geometry`/`contact` = NaN), non-positive masses or stiffnesses, negative
    /// damping or support stiffness, non-finite load or speed, a defect longer than the
    /// outer raceway's circumference.
    pub fn build(self) -> Result<BearingModel, ModelError> {
        let geometry = self.geometry.ok_or(ModelError::InvalidParameter {
            field: "geometry",
            value: f64::NAN,
            reason: "not set",
        })?;
        let contact = self.contact.ok_or(ModelError::InvalidParameter {
            field: "contact",
            value: f64::NAN,
            reason: "not set",
        })?;
        let inner_mass = check_positive("inner_mass", self.inner_mass)?;
        let ball_mass = check_positive("ball_mass", self.ball_mass)?;
        let contact_damping = check_non_negative("contact_damping", self.contact_damping)?;
        let support_stiffness = check_non_negative("support_stiffness", self.support_stiffness)?;
        let support_damping = check_non_negative("support_damping", self.support_damping)?;
        let load = check_finite("load", self.load)?;
        let shaft_speed = check_finite("shaft_speed", self.shaft_speed)?;
        let d = geometry.ball_diameter();
        let r_in = geometry.inner_raceway_radius();
        let r_out = geometry.outer_raceway_radius();
        let (law, k_in, k_out) = match contact {
            ContactStiffness::Hertz(mat) => {
                let (si, fi) = inner_curvature(d, r_in, geometry.inner_groove_factor());
                let (so, fo) = outer_curvature(d, r_out, geometry.outer_groove_factor());
                (
                    ContactLaw::Hertz,
                    hertz_point_contact(si, fi, mat)?,
                    hertz_point_contact(so, fo, mat)?,
                )
            }
            ContactStiffness::Explicit { law, inner, outer } => (
                ContactLaw::from_exponent(law.exponent())?,
                check_positive("contact_stiffness_inner", inner)?,
                check_positive("contact_stiffness_outer", outer)?,
            ),
        };
        // radial projection of a contact at angle α: F_r = K cos^(n+1)α δ_r^n
        let proj = geometry.contact_angle().cos().powf(law.exponent() + 1.0);
        let z = geometry.n_balls();
        let pitch = (0..z)
            .map(|i| {
                let (s, c) = (2.0 * PI * i as f64 / z as f64).sin_cos();
                [c, s]
            })
            .collect();
        let mut outer_defects = Vec::new();
        for def in &self.defects {
            match def.race() {
                Race::Outer => {
                    let half = def.profile().half_length() / r_out;
                    if half >= PI {
                        return Err(ModelError::InvalidParameter {
                            field: "defect_length",
                            value: 2.0 * def.profile().half_length(),
                            reason: "longer than the outer raceway circumference",
                        });
                    }
                    let (s, c) = def.position().sin_cos();
                    // a little wider than the defect: the filter must never miss a ball in it
                    let span = (half * (1.0 + 1e-9) + 1e-12).min(PI);
                    outer_defects.push(DefectCache {
                        cos: c,
                        sin: s,
                        cos_span: span.cos(),
                        position: wrap_angle(def.position()),
                        span,
                        profile: def.profile_arc(),
                    });
                }
            }
        }
        let cage_speed = shaft_speed * geometry.cage_ratio();
        Ok(BearingModel {
            geometry,
            r_in,
            r_out,
            half_ball: 0.5 * d,
            inner_mass,
            ball_mass,
            law,
            k_in: k_in * proj,
            k_out: k_out * proj,
            contact_damping,
            support_stiffness,
            support_damping,
            load,
            shaft_speed,
            cage_speed,
            defects: self.defects,
            outer_defects,
            pitch,
            inv_ball_mass: 1.0 / ball_mass,
            reach: r_in + 0.5 * d,
            q_ref: r_out - 0.5 * d,
        })
    }
}

#[derive(Debug, Clone)]
struct DefectCache {
    /// `cos φ_d`, `sin φ_d` of the position `φ_d`.
    cos: f64,
    sin: f64,
    /// `cos` of `span`: a ball at `θ` can be in the defect only if `cos(θ − φ_d) >= cos_span`.
    cos_span: f64,
    /// `φ_d` wrapped to `(−π, π]`, rad.
    position: f64,
    /// Half-angle of the arc searched for balls (the defect's half-length over `R_o`,
    /// slightly widened), rad.
    span: f64,
    profile: Arc<dyn DefectProfile>,
}

/// A validated 2-D ball-bearing model (see the module docs for the equations).
#[derive(Debug, Clone)]
pub struct BearingModel {
    geometry: Geometry,
    r_in: f64,
    r_out: f64,
    half_ball: f64,
    inner_mass: f64,
    ball_mass: f64,
    law: ContactLaw,
    k_in: f64,
    k_out: f64,
    contact_damping: f64,
    support_stiffness: f64,
    support_damping: f64,
    load: f64,
    shaft_speed: f64,
    cage_speed: f64,
    defects: Vec<Defect>,
    outer_defects: Vec<DefectCache>,
    /// `(cos, sin)` of the pitch angles `2πi/z`.
    pitch: Vec<[f64; 2]>,
    /// `1 / m_b`.
    inv_ball_mass: f64,
    /// `R_i + D/2`: the centre distance below which a ball touches the inner race.
    reach: f64,
    q_ref: f64,
}

/// Kinematics and forces of one ball's two contacts.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct BallContact {
    pub ux: f64,
    pub uy: f64,
    pub dx_dq: f64,
    pub dx_dtheta: f64,
    pub delta_in: f64,
    pub delta_out: f64,
    pub rate_in_rel: f64,
    pub rate_out_rel: f64,
    pub dh_dtheta: f64,
    pub force_in: f64,
    pub force_out: f64,
    pub elastic_in: f64,
    pub elastic_out: f64,
}

/// Every energy-like quantity of a state (J and W).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Energies {
    /// `T₂ = ½ M |ṙ|² + Σ ½ m_b q̇_i²`, J.
    pub kinetic_quadratic: f64,
    /// `T₀ = Σ ½ m_b q_i² ω_c²` (orbital energy of the balls), J.
    pub kinetic_orbital: f64,
    /// Potential energy `U` (support spring + contacts), J.
    pub potential: f64,
    /// Rayleigh function `F` (support damping + contact dampers in contact), W.
    pub rayleigh: f64,
    /// Power dissipated by the dampers, `P = C_s|ṙ|² + Σ D δ̇_rel` (= 2F without clamping and
    /// rotation), W.
    pub dissipated_power: f64,
    /// Explicit time derivative of the potential at fixed `q`, `∂U/∂t`, W.
    pub potential_explicit_rate: f64,
    /// Power of the load, `Q·q̇ = −W ẏ`, W.
    pub load_power: f64,
}

impl Energies {
    /// Mechanical energy `E = T + U`, J.
    pub fn total(&self) -> f64 {
        self.kinetic_quadratic + self.kinetic_orbital + self.potential
    }
    /// Jacobi integral `h = T₂ − T₀ + U`, J.
    pub fn jacobi(&self) -> f64 {
        self.kinetic_quadratic - self.kinetic_orbital + self.potential
    }
    /// `dh/dt = ∂U/∂t − P + Q·q̇`, W (the balance the Jacobi integral obeys).
    pub fn jacobi_rate(&self) -> f64 {
        self.potential_explicit_rate - self.dissipated_power + self.load_power
    }
}

impl BearingModel {
    /// A builder with nothing set.
    pub fn builder() -> ModelBuilder {
        ModelBuilder {
            geometry: None,
            inner_mass: f64::NAN,
            ball_mass: f64::NAN,
            contact: None,
            contact_damping: 0.0,
            support_stiffness: 0.0,
            support_damping: 0.0,
            load: 0.0,
            shaft_speed: 0.0,
            defects: Vec::new(),
        }
    }

    /// A builder holding this model's parameters, to derive a variant.
    pub fn to_builder(&self) -> ModelBuilder {
        let proj = self
            .geometry
            .contact_angle()
            .cos()
            .powf(self.law.exponent() + 1.0);
        ModelBuilder {
            geometry: Some(self.geometry),
            inner_mass: self.inner_mass,
            ball_mass: self.ball_mass,
            contact: Some(ContactStiffness::Explicit {
                law: self.law,
                inner: self.k_in / proj,
                outer: self.k_out / proj,
            }),
            contact_damping: self.contact_damping,
            support_stiffness: self.support_stiffness,
            support_damping: self.support_damping,
            load: self.load,
            shaft_speed: self.shaft_speed,
            defects: self.defects.clone(),
        }
    }

    /// The geometry.
    pub fn geometry(&self) -> &Geometry {
        &self.geometry
    }
    /// Number of balls `z`.
    pub fn n_balls(&self) -> usize {
        self.pitch.len()
    }
    /// Degrees of freedom `2 + z`.
    pub fn n_dof(&self) -> usize {
        self.n_balls() + 2
    }
    /// Length of the state vector, `2 (2 + z) + 2`.
    pub fn state_dim(&self) -> usize {
        2 * self.n_dof() + 2
    }
    /// Index of the cage angle in the state.
    pub fn cage_angle_index(&self) -> usize {
        2 * self.n_dof()
    }
    /// Inner-race(+shaft) mass `M`, kg.
    pub fn inner_mass(&self) -> f64 {
        self.inner_mass
    }
    /// Ball mass `m_b`, kg.
    pub fn ball_mass(&self) -> f64 {
        self.ball_mass
    }
    /// Contact law.
    pub fn contact_law(&self) -> ContactLaw {
        self.law
    }
    /// Radial stiffnesses `(K_i, K_o)` of the inner and outer contact, N/m^n.
    pub fn contact_stiffness(&self) -> (f64, f64) {
        (self.k_in, self.k_out)
    }
    /// Contact damping `c`, N·s/m.
    pub fn contact_damping(&self) -> f64 {
        self.contact_damping
    }
    /// Support stiffness `K_s`, N/m.
    pub fn support_stiffness(&self) -> f64 {
        self.support_stiffness
    }
    /// Support damping `C_s`, N·s/m.
    pub fn support_damping(&self) -> f64 {
        self.support_damping
    }
    /// Radial load `W` (towards 270°), N.
    pub fn load(&self) -> f64 {
        self.load
    }
    /// Shaft speed `ω_s`, rad/s.
    pub fn shaft_speed(&self) -> f64 {
        self.shaft_speed
    }
    /// Cage speed `ω_c = ω_s (1 − γ)/2`, rad/s.
    pub fn cage_speed(&self) -> f64 {
        self.cage_speed
    }
    /// Shaft frequency `ω_s / 2π`, Hz.
    pub fn shaft_frequency(&self) -> f64 {
        self.shaft_speed / (2.0 * PI)
    }
    /// Ball-pass frequency of the outer race, Hz (negative for clockwise rotation).
    pub fn bpfo(&self) -> f64 {
        self.geometry.bpfo_ratio() * self.shaft_frequency()
    }
    /// The defects.
    pub fn defects(&self) -> &[Defect] {
        &self.defects
    }
    /// Angle of ball `i` for cage angle `cage`, rad.
    pub fn ball_angle(&self, i: usize, cage: f64) -> f64 {
        cage + 2.0 * PI * i as f64 / self.n_balls() as f64
    }

    /// Checks that a state has [`Self::state_dim`] components.
    ///
    /// # Errors
    /// [`ModelError::StateLength`] otherwise.
    pub fn check_state(&self, y: &[f64]) -> Result<(), ModelError> {
        if y.len() == self.state_dim() {
            Ok(())
        } else {
            Err(ModelError::StateLength {
                expected: self.state_dim(),
                got: y.len(),
            })
        }
    }

    /// Drop `h` and `dh/dθ` of the outer race at the ball direction `(c, s)`.
    #[inline(always)]
    fn outer_drop(&self, c: f64, s: f64) -> (f64, f64) {
        let mut h = 0.0;
        let mut dh = 0.0;
        for d in &self.outer_defects {
            let cd = c * d.cos + s * d.sin; // cos(θ − φ_d)
            if cd >= d.cos_span {
                let sd = s * d.cos - c * d.sin; // sin(θ − φ_d)
                let (hh, dd) = d.profile.depth(self.r_out * sd.atan2(cd));
                if hh > h {
                    h = hh;
                    dh = dd * self.r_out;
                }
            }
        }
        (h, dh)
    }

    /// Normal force `(N, E)`: total (clamped at zero) and elastic, for deflection `delta`
    /// and total rate `rate`.
    #[inline(always)]
    fn normal_force(&self, k: f64, delta: f64, rate: f64) -> (f64, f64) {
        if delta > 0.0 {
            let e = k * self.law.pow(delta);
            ((e + self.contact_damping * rate).max(0.0), e)
        } else {
            (0.0, 0.0)
        }
    }

    /// Contact kinematics and forces of one ball at direction `(c, s)`, radial offset `xi`
    /// (`q = q_ref + ξ`). The inner-contact geometry (`u`, `∂X/∂q`, `∂X/∂θ`) is only
    /// evaluated, and only non-zero, while the ball touches the inner race: a ball out of
    /// inner contact costs no square root or division there.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn ball<const GAP: bool>(
        &self,
        c: f64,
        s: f64,
        x: f64,
        y: f64,
        xd: f64,
        yd: f64,
        xi: f64,
        qd: f64,
    ) -> BallContact {
        let mut b = BallContact::default();
        let q = self.q_ref + xi;
        let dx = q * c - x;
        let dy = q * s - y;
        let d2 = dx * dx + dy * dy;
        let reach = self.reach;
        if d2 < reach * reach {
            let dist = d2.sqrt();
            let inv = 1.0 / dist;
            b.ux = dx * inv;
            b.uy = dy * inv;
            b.dx_dq = b.ux * c + b.uy * s;
            b.dx_dtheta = q * (b.uy * c - b.ux * s);
            b.delta_in = reach - dist;
            b.rate_in_rel = b.ux * xd + b.uy * yd - b.dx_dq * qd;
            let rate_in = b.rate_in_rel - b.dx_dtheta * self.cage_speed;
            (b.force_in, b.elastic_in) = self.normal_force(self.k_in, b.delta_in, rate_in);
        } else {
            // out of contact: the (negative) deflection only when asked for (GAP)
            b.delta_in = if GAP { reach - d2.sqrt() } else { -1.0 };
        }
        let (h, dh) = if self.outer_defects.is_empty() {
            (0.0, 0.0)
        } else {
            self.outer_drop(c, s)
        };
        // δ_o = q + D/2 − R_o − h = ξ − h
        b.delta_out = xi - h;
        b.dh_dtheta = dh;
        b.rate_out_rel = qd;
        (b.force_out, b.elastic_out) =
            self.normal_force(self.k_out, b.delta_out, qd - dh * self.cage_speed);
        b
    }

    /// Calls `f(i, q_i, contact)` for every ball of state `y` (unchecked length).
    #[inline(always)]
    fn for_each_ball<const GAP: bool>(
        &self,
        y: &[f64],
        mut f: impl FnMut(usize, f64, &BallContact),
    ) {
        let n = self.n_dof();
        let (x, yy, xd, yd) = (y[0], y[1], y[n], y[n + 1]);
        let (sc, cc) = y[2 * n].sin_cos();
        let qs = &y[2..n];
        let qds = &y[n + 2..2 * n];
        for (i, ((&xi, &qd), &[cp, sp])) in qs.iter().zip(qds).zip(&self.pitch).enumerate() {
            // angle addition: θ_i = θ_c + 2πi/z from one sin_cos per call
            let c = cc * cp - sc * sp;
            let s = sc * cp + cc * sp;
            let b = self.ball::<GAP>(c, s, x, yy, xd, yd, xi, qd);
            f(i, self.q_ref + xi, &b);
        }
    }

    /// The state-space right-hand side `dy/dt = f(t, y)` on slices (what the
    /// [`ode::System`] implementation calls). Allocation-free.
    ///
    /// `y` and `dydt` must have [`Self::state_dim`] components (the integrators keep the
    /// length of the initial state, which [`crate::simulate()`] checks).
    pub fn derivatives(&self, _t: f64, y: &[f64], dydt: &mut [f64]) {
        let n = self.n_dof();
        let dydt = &mut dydt[..2 * n + 2];
        let (fx, fy) = self.forces_fast::<true>(y, dydt);
        dydt[n] = fx / self.inner_mass;
        dydt[n + 1] = fy / self.inner_mass;
        dydt[2 * n] = self.cage_speed;
        dydt[2 * n + 1] = self.shaft_speed;
    }

    /// Net force on the inner race and, if `RHS`, the rest of the right-hand side in
    /// `dydt` (velocities and the balls' radial accelerations; `dydt` is unused otherwise):
    /// the hot path, dispatched once on the contact law so the inner loops are branch-light.
    #[inline]
    fn forces_fast<const RHS: bool>(&self, y: &[f64], dydt: &mut [f64]) -> (f64, f64) {
        match self.law {
            ContactLaw::Linear => self.forces_kernel::<RHS>(y, dydt, |d| ContactLaw::Linear.pow(d)),
            ContactLaw::Hertz => self.forces_kernel::<RHS>(y, dydt, |d| ContactLaw::Hertz.pow(d)),
            ContactLaw::Line => self.forces_kernel::<RHS>(y, dydt, |d| ContactLaw::Line.pow(d)),
            ContactLaw::Power(e) => self.forces_kernel::<RHS>(y, dydt, |d| d.powf(e)),
        }
    }

    /// The same equations as [`Self::ball`] (module docs, "Equations of motion"), lean for
    /// the hot path: the contact law is fixed by the caller (no `match` per ball), every
    /// slice is cut to its length once so the ball loop indexes without bounds checks, the
    /// velocities are copied in the same loop, and a ball out of reach of the inner race
    /// (tested on the squared distance) costs no square root or division for that contact.
    /// The Lagrangian-residual test checks this path against the generalised forces built
    /// from [`Self::ball`].
    #[inline(always)]
    fn forces_kernel<const RHS: bool>(
        &self,
        y: &[f64],
        dydt: &mut [f64],
        pow: impl Fn(f64) -> f64,
    ) -> (f64, f64) {
        let z = self.pitch.len();
        let n = z + 2;
        let y = &y[..2 * n + 1];
        let (x, yy, xd, yd) = (y[0], y[1], y[n], y[n + 1]);
        let (sc, cc) = y[2 * n].sin_cos();
        let xs = &y[2..n];
        let qds = &y[n + 2..2 * n];
        let pitch = &self.pitch[..z];
        let has_defects = !self.outer_defects.is_empty();
        let (vel, acc) = if RHS {
            let (vel, rest) = dydt[..2 * n].split_at_mut(n);
            (&mut vel[2..], &mut rest[2..])
        } else {
            (&mut [][..], &mut [][..])
        };
        if RHS && has_defects {
            // outer-race drops `h`, `dh/dθ` of the balls in a defect, parked in `acc`/`vel`
            // until the ball loop reads them
            acc.fill(0.0);
            vel.fill(0.0);
            self.outer_drops(y[2 * n], |i, h, dh| {
                if h > acc[i] {
                    acc[i] = h;
                    vel[i] = dh;
                }
            });
        }
        let w = self.cage_speed;
        let w2 = w * w;
        let inv_mb = self.inv_ball_mass;
        let reach = self.reach;
        let reach2 = reach * reach;
        let damp = self.contact_damping;
        let mut fx = -self.support_stiffness * x - self.support_damping * xd;
        let mut fy = -self.support_stiffness * yy - self.support_damping * yd - self.load;
        for i in 0..z {
            let (xi, qd) = (xs[i], qds[i]);
            let [cp, sp] = pitch[i];
            let c = cc * cp - sc * sp;
            let s = sc * cp + cc * sp;
            let q = self.q_ref + xi;
            let dx = q * c - x;
            let dy = q * s - yy;
            let d2 = dx * dx + dy * dy;
            let mut radial = 0.0;
            if d2 < reach2 {
                let dist = d2.sqrt();
                let inv = 1.0 / dist;
                let (u, v) = (dx * inv, dy * inv);
                let dq = u * c + v * s;
                let dth = q * (v * c - u * s);
                let rate = u * xd + v * yd - dq * qd - dth * w;
                let n_in = (self.k_in * pow(reach - dist) + damp * rate).max(0.0);
                fx -= n_in * u;
                fy -= n_in * v;
                radial = n_in * dq;
            }
            // the outer contact acts on the ball only: not needed for the ring's force
            if RHS {
                let (h, dh) = if has_defects {
                    (acc[i], vel[i])
                } else {
                    (0.0, 0.0)
                };
                let d_out = xi - h;
                if d_out > 0.0 {
                    radial -= (self.k_out * pow(d_out) + damp * (qd - dh * w)).max(0.0);
                }
                vel[i] = qd;
                acc[i] = q * w2 + radial * inv_mb;
            }
        }
        if RHS {
            dydt[0] = xd;
            dydt[1] = yd;
        }
        (fx, fy)
    }

    /// Calls `f(i, h, dh/dθ)` for every ball `i` within the span of an outer-race defect
    /// at cage angle `cage` (a ball in several defects: once per defect). The balls are
    /// found from the angles themselves, `θ_i − φ_d = θ_c + 2πj/z − φ_d` for the integers
    /// `j` (`i = j mod z`) that put the difference within the span: no trigonometry, and
    /// nothing at all for the balls away from every defect.
    #[inline]
    fn outer_drops(&self, cage: f64, mut f: impl FnMut(usize, f64, f64)) {
        let z = self.pitch.len();
        let step = 2.0 * PI / z as f64;
        let inv_step = z as f64 / (2.0 * PI);
        for d in &self.outer_defects {
            let base = d.position - cage;
            let (lo, hi) = ((base - d.span) * inv_step, (base + d.span) * inv_step);
            if !(lo.is_finite() && hi.is_finite()) {
                continue; // a non-finite cage angle meets no defect
            }
            // ⌈lo⌉ and ⌊hi⌋ by truncation (`ceil`/`floor` are library calls on the
            // baseline x86-64 target); the span is at most π, so at most z/2 + 1 balls
            let (t_lo, t_hi) = (lo as i64, hi as i64);
            let j_lo = t_lo.saturating_add(i64::from((t_lo as f64) < lo));
            let j_hi = t_hi.saturating_sub(i64::from((t_hi as f64) > hi));
            let count = j_hi
                .saturating_sub(j_lo)
                .saturating_add(1)
                .clamp(0, z as i64 + 1);
            if count == 0 {
                continue;
            }
            let mut i = j_lo.rem_euclid(z as i64) as usize;
            for j in j_lo..j_lo.saturating_add(count) {
                let (h, dh) = d.profile.depth(self.r_out * (j as f64 * step - base));
                f(i, h, dh * self.r_out);
                i = if i + 1 == z { 0 } else { i + 1 };
            }
        }
    }

    /// Acceleration `(ẍ, ÿ)` of the inner race, m/s², from the forces of state `y`.
    ///
    /// # Errors
    /// [`ModelError::StateLength`] for a state of the wrong length.
    pub fn inner_race_acceleration(&self, y: &[f64]) -> Result<[f64; 2], ModelError> {
        self.check_state(y)?;
        Ok(self.inner_race_acceleration_unchecked(y))
    }

    pub(crate) fn inner_race_acceleration_unchecked(&self, y: &[f64]) -> [f64; 2] {
        let (fx, fy) = self.forces_fast::<false>(y, &mut []);
        [fx / self.inner_mass, fy / self.inner_mass]
    }

    /// Normal contact forces per ball (N, `>= 0`): inner contacts into `inner`, outer into
    /// `outer` (each of length `z`).
    ///
    /// # Errors
    /// [`ModelError::StateLength`] if `y` or an output slice has the wrong length.
    pub fn contact_forces(
        &self,
        y: &[f64],
        inner: &mut [f64],
        outer: &mut [f64],
    ) -> Result<(), ModelError> {
        self.per_ball::<false>(y, inner, outer, |b| (b.force_in, b.force_out))
    }

    /// Contact deflections per ball (m, positive = compression), inner and outer.
    ///
    /// # Errors
    /// [`ModelError::StateLength`] if `y` or an output slice has the wrong length.
    pub fn contact_deflections(
        &self,
        y: &[f64],
        inner: &mut [f64],
        outer: &mut [f64],
    ) -> Result<(), ModelError> {
        self.per_ball::<true>(y, inner, outer, |b| (b.delta_in, b.delta_out))
    }

    /// Checks the lengths, then writes `pick(contact)` of every ball into `inner[i]`,
    /// `outer[i]`.
    fn per_ball<const GAP: bool>(
        &self,
        y: &[f64],
        inner: &mut [f64],
        outer: &mut [f64],
        pick: impl Fn(&BallContact) -> (f64, f64),
    ) -> Result<(), ModelError> {
        self.check_state(y)?;
        for out in [&*inner, &*outer] {
            if out.len() != self.n_balls() {
                return Err(ModelError::StateLength {
                    expected: self.n_balls(),
                    got: out.len(),
                });
            }
        }
        self.for_each_ball::<GAP>(y, |i, _, b| (inner[i], outer[i]) = pick(b));
        Ok(())
    }

    /// Energies, dissipation and power terms of state `y` (see [`Energies`]).
    ///
    /// # Errors
    /// [`ModelError::StateLength`] for a state of the wrong length.
    pub fn energies(&self, y: &[f64]) -> Result<Energies, ModelError> {
        self.check_state(y)?;
        let n = self.n_dof();
        let (x, yy, xd, yd) = (y[0], y[1], y[n], y[n + 1]);
        let v2 = xd * xd + yd * yd;
        let mut e = Energies {
            kinetic_quadratic: 0.5 * self.inner_mass * v2,
            kinetic_orbital: 0.0,
            potential: 0.5 * self.support_stiffness * (x * x + yy * yy),
            rayleigh: 0.5 * self.support_damping * v2,
            dissipated_power: self.support_damping * v2,
            potential_explicit_rate: 0.0,
            load_power: -self.load * yd,
        };
        let w = self.cage_speed;
        let c = self.contact_damping;
        self.for_each_ball::<false>(y, |i, q, b| {
            let qd = y[n + 2 + i];
            e.kinetic_quadratic += 0.5 * self.ball_mass * qd * qd;
            e.kinetic_orbital += 0.5 * self.ball_mass * q * q * w * w;
            e.potential +=
                self.law.energy(self.k_in, b.delta_in) + self.law.energy(self.k_out, b.delta_out);
            let rate_in = b.rate_in_rel - b.dx_dtheta * w;
            let rate_out = b.rate_out_rel - b.dh_dtheta * w;
            if b.delta_in > 0.0 {
                e.rayleigh += 0.5 * c * rate_in * rate_in;
            }
            if b.delta_out > 0.0 {
                e.rayleigh += 0.5 * c * rate_out * rate_out;
            }
            e.dissipated_power += (b.force_in - b.elastic_in) * b.rate_in_rel
                + (b.force_out - b.elastic_out) * b.rate_out_rel;
            // ∂δ_i/∂θ = −∂X/∂θ, ∂δ_o/∂θ = −dh/dθ
            e.potential_explicit_rate -=
                w * (b.elastic_in * b.dx_dtheta + b.elastic_out * b.dh_dtheta);
        });
        Ok(e)
    }

    /// Generalised forces of state `y` on `(x, y, q_1 … q_z)`: `conservative = −∂U/∂q`,
    /// `dissipative` = force of the support damper and of the contact dampers (equal to
    /// `−∂F/∂q̇` while no contact force is clamped). The load `−W` on `y` is not included.
    ///
    /// # Errors
    /// [`ModelError::StateLength`] if `y` or an output has the wrong length.
    pub fn generalized_forces(
        &self,
        y: &[f64],
        conservative: &mut [f64],
        dissipative: &mut [f64],
    ) -> Result<(), ModelError> {
        self.check_state(y)?;
        let n = self.n_dof();
        for out in [&*conservative, &*dissipative] {
            if out.len() != n {
                return Err(ModelError::StateLength {
                    expected: n,
                    got: out.len(),
                });
            }
        }
        conservative[0] = -self.support_stiffness * y[0];
        conservative[1] = -self.support_stiffness * y[1];
        dissipative[0] = -self.support_damping * y[n];
        dissipative[1] = -self.support_damping * y[n + 1];
        self.for_each_ball::<false>(y, |i, _, b| {
            let d_in = b.force_in - b.elastic_in;
            let d_out = b.force_out - b.elastic_out;
            conservative[0] -= b.elastic_in * b.ux;
            conservative[1] -= b.elastic_in * b.uy;
            conservative[2 + i] = b.elastic_in * b.dx_dq - b.elastic_out;
            dissipative[0] -= d_in * b.ux;
            dissipative[1] -= d_in * b.uy;
            dissipative[2 + i] = d_in * b.dx_dq - d_out;
        });
        Ok(())
    }

    /// Lagrangian residual `r_j = d/dt ∂T/∂q̇_j − ∂T/∂q_j + ∂F/∂q̇_j + ∂U/∂q_j − Q_j` for the
    /// state `y` and generalised accelerations `qdd` (length `2 + z`), written into `out`.
    /// Zero for the accelerations of the equations of motion.
    ///
    /// # Errors
    /// [`ModelError::StateLength`] if a slice has the wrong length.
    pub fn residual(&self, y: &[f64], qdd: &[f64], out: &mut [f64]) -> Result<(), ModelError> {
        let n = self.n_dof();
        if qdd.len() != n {
            return Err(ModelError::StateLength {
                expected: n,
                got: qdd.len(),
            });
        }
        let mut diss = vec![0.0; n];
        self.generalized_forces(y, out, &mut diss)?;
        let w2 = self.cage_speed * self.cage_speed;
        for j in 0..n {
            let (mass, dt_dq) = if j < 2 {
                (self.inner_mass, 0.0)
            } else {
                (self.ball_mass, self.ball_mass * (self.q_ref + y[j]) * w2)
            };
            let load = if j == 1 { -self.load } else { 0.0 };
            // r = M q̈ − ∂T/∂q − (−∂U/∂q) − Q_diss − Q_load
            out[j] = mass * qdd[j] - dt_dq - out[j] - diss[j] - load;
        }
        Ok(())
    }

    /// A state at rest: positions `(x, y, ξ_1 … ξ_z)` (length `2 + z`), zero velocities,
    /// cage and shaft angles.
    ///
    /// # Errors
    /// [`ModelError::StateLength`] if `q` has the wrong length.
    pub fn state_at_rest(
        &self,
        q: &[f64],
        cage_angle: f64,
        shaft_angle: f64,
    ) -> Result<Vec<f64>, ModelError> {
        let n = self.n_dof();
        if q.len() != n {
            return Err(ModelError::StateLength {
                expected: n,
                got: q.len(),
            });
        }
        let mut y = vec![0.0; self.state_dim()];
        y[..n].copy_from_slice(q);
        y[2 * n] = cage_angle;
        y[2 * n + 1] = shaft_angle;
        Ok(y)
    }

    /// Reference radius `R_o − D/2` of the ball coordinate: `q_i = (R_o − D/2) + ξ_i`, m.
    pub fn ball_reference_radius(&self) -> f64 {
        self.q_ref
    }

    pub(crate) fn raceway_radii(&self) -> (f64, f64, f64) {
        (self.r_in, self.r_out, self.half_ball)
    }

    pub(crate) fn outer_drop_at(&self, theta: f64) -> (f64, f64) {
        let (s, c) = theta.sin_cos();
        self.outer_drop(c, s)
    }

    pub(crate) fn contact_force_static(&self, k_inner: bool, delta: f64) -> (f64, f64) {
        // elastic force and its derivative d/dδ (static: no damping)
        if delta <= 0.0 {
            return (0.0, 0.0);
        }
        let k = if k_inner { self.k_in } else { self.k_out };
        let f = k * self.law.pow(delta);
        (f, self.law.exponent() * f / delta)
    }
}

impl<S: ode::State> ode::System<S> for BearingModel {
    fn rhs(&self, t: f64, y: &S, dydt: &mut S) {
        self.derivatives(t, y.as_slice(), dydt.as_mut_slice());
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::defect::HalfSine;
    use crate::presets;

    #[test]
    fn builder_names_the_bad_field() {
        let e = BearingModel::builder().build().unwrap_err();
        assert!(matches!(
            e,
            ModelError::InvalidParameter {
                field: "geometry",
                ..
            }
        ));
        let e = presets::cwru_6205_builder()
            .unwrap()
            .contact_damping(-1.0)
            .build()
            .unwrap_err();
        assert!(
            matches!(e, ModelError::InvalidParameter { field: "contact_damping", value, .. } if value == -1.0)
        );
        let e = presets::cwru_6205_builder()
            .unwrap()
            .inner_mass(0.0)
            .build()
            .unwrap_err();
        assert!(matches!(
            e,
            ModelError::InvalidParameter {
                field: "inner_mass",
                ..
            }
        ));
        let e = presets::cwru_6205_builder()
            .unwrap()
            .load(f64::INFINITY)
            .build()
            .unwrap_err();
        assert!(matches!(
            e,
            ModelError::InvalidParameter { field: "load", .. }
        ));
        let e = presets::cwru_6205_builder()
            .unwrap()
            .contact(ContactStiffness::Explicit {
                law: ContactLaw::Hertz,
                inner: -1.0,
                outer: 1.0,
            })
            .build()
            .unwrap_err();
        assert!(matches!(
            e,
            ModelError::InvalidParameter {
                field: "contact_stiffness_inner",
                ..
            }
        ));
        let m = presets::cwru_6205().unwrap();
        assert!(matches!(
            m.inner_race_acceleration(&[0.0; 4]),
            Err(ModelError::StateLength {
                expected: 24,
                got: 4
            })
        ));
    }

    #[test]
    fn contacts_never_pull() {
        // a ball separating fast from both races: the damper would pull, the clamp holds 0
        let m = presets::cwru_6205().unwrap();
        let mut y = m.static_equilibrium_at(1.5 * PI).unwrap().state;
        let n = m.n_dof();
        y[n + 2] = -20.0; // ball 0 (on the load line) moving inwards at 20 m/s
        let (mut fi, mut fo) = (vec![0.0; 9], vec![0.0; 9]);
        m.contact_forces(&y, &mut fi, &mut fo).unwrap();
        assert!(fi.iter().chain(&fo).all(|f| *f >= 0.0));
        assert_eq!(fo[0], 0.0); // outer contact opening at 20 m/s: c δ̇ = −1000 N, K δ^1.5 ≈ 530 N
                                // compressed contacts only: ball 4 (at 70°, above the displaced ring, inner gap
                                // ≈ 5 + 19 µm) moved 1 µm off the outer race floats free
        y[n + 2] = 0.0;
        y[2 + 4] = -1e-6;
        m.contact_forces(&y, &mut fi, &mut fo).unwrap();
        assert_eq!((fi[4], fo[4]), (0.0, 0.0));
    }

    #[test]
    fn ball_search_finds_the_drops_of_the_direct_evaluation() {
        // reference: the drop evaluated at each ball's own angle (`outer_drop_at`: the
        // angle difference by atan2 of the direction, a different algorithm from the
        // integer search of `outer_drops`), for overlapping defects, one longer than the
        // ball spacing, positions given beyond ±π, and cage angles up to 1000 rad
        let r_out = presets::cwru_6205()
            .unwrap()
            .geometry()
            .outer_raceway_radius();
        let m = presets::cwru_6205_builder()
            .unwrap()
            .defect(presets::paper_defect(1.5 * PI, 7.94e-3 / 2.0).unwrap())
            .defect(Defect::outer(-0.45 * PI, HalfSine::new(5e-3, 2e-5).unwrap()).unwrap())
            .defect(Defect::outer(7.0, HalfSine::new(2.2 * r_out, 1e-5).unwrap()).unwrap())
            .build()
            .unwrap();
        let z = m.n_balls();
        let (mut hits, mut found) = (0, vec![(0.0, 0.0); z]);
        for k in 0..4000 {
            let cage = -20.0 + 0.2531 * k as f64 + 1e-3 * (k as f64).sin();
            found.fill((0.0, 0.0));
            m.outer_drops(cage, |i, h, dh| {
                if h > found[i].0 {
                    found[i] = (h, dh);
                }
            });
            for (i, &(h, dh)) in found.iter().enumerate() {
                let (h_ref, dh_ref) = m.outer_drop_at(m.ball_angle(i, cage));
                assert!(
                    (h - h_ref).abs() <= 1e-13,
                    "cage {cage}, ball {i}: h {h} vs {h_ref}"
                );
                assert!(
                    (dh - dh_ref).abs() <= 1e-10,
                    "cage {cage}, ball {i}: {dh} vs {dh_ref}"
                );
                hits += usize::from(h_ref > 0.0);
            }
        }
        assert!(hits > 4000, "only {hits} balls met a defect");
    }

    #[test]
    fn to_builder_round_trips() {
        let m = presets::cwru_6205().unwrap();
        let m2 = m.to_builder().build().unwrap();
        let y = m.static_equilibrium().unwrap().state;
        let (mut a, mut b) = (vec![0.0; y.len()], vec![0.0; y.len()]);
        m.derivatives(0.0, &y, &mut a);
        m2.derivatives(0.0, &y, &mut b);
        for (p, q) in a.iter().zip(&b) {
            assert!((p - q).abs() <= 1e-9 * p.abs().max(1.0));
        }
    }
}
