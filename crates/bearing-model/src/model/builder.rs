//! The validating builder of a [`BearingModel`].
//!
//! Every setter is a `with_*` method that validates its value at once and returns
//! `Result<Self, ModelError>` (the parameter named with its unit suffix in the error);
//! [`ModelBuilder::build`] then checks what needs several parameters together (the Hertz
//! stiffness from the geometry and the material, each defect against its raceway and the
//! ball) and derives the model's constants. Required: geometry, both masses, the contact
//! stiffness. Everything else defaults to zero (no damping, no support spring, no load, no
//! rotation, no defect, no slip). The speed is a constant ([`ModelBuilder::with_shaft_speed_rad_s`])
//! or a [`crate::SpeedProfile`] ([`ModelBuilder::with_speed_profile`]); the last one set
//! counts.
//!
//! Derived at build time, with `D` the ball diameter, `R_i`, `R_o` the raceway radii and
//! `α` the contact angle: the radial contact stiffnesses `K cos^(n+1) α` (N/m^n), the
//! reach `R_i + D/2` (m) below which a ball touches the inner race, the ball reference
//! radius `R_o − D/2` (m), the cage speed `ω_c = ω_s (1 − γ)/2` (rad/s), the drive (a
//! varying speed or a non-zero slip; at constant speed without slip the model keeps the
//! constant rates, the path of every constant-speed run) and the defect caches by the
//! contact they act on (`crate::drops`).
//!
//! ```
//! use bearing_model::{BearingModel, ContactLaw, ContactStiffness, Geometry};
//! let m = BearingModel::builder()
//!     .with_geometry(Geometry::from_mm(9, 7.94, 39.04)?)?
//!     .with_inner_mass_kg(1.0)?
//!     .with_ball_mass_kg(2e-3)?
//!     .with_contact(ContactStiffness::Explicit { law: ContactLaw::Linear, inner: 1e8, outer: 1e8 })?
//!     .with_load_n(100.0)?
//!     .build()?;
//! assert_eq!(m.load_n(), 100.0);
//! assert!(BearingModel::builder().with_load_n(f64::NAN).is_err());
//! # Ok::<(), bearing_model::ModelError>(())
//! ```

use super::ball::Contacts;
use super::quasi_static::{RollingElements, SeriesContact};
use super::BearingModel;
use crate::axis_wander::BallAxisWander;
use crate::contact::{
    hertz_point_contact, hertz_semi_axes, inner_curvature, outer_curvature, series_damping,
    series_share, series_stiffness, ContactLaw, Material,
};
use crate::defect::Defect;
use crate::drops::DefectDrops;
use crate::error::ModelError;
use crate::housing::{Housing, HousingModel};
use crate::rotor::Rotor;
use crate::slip::Slip;
use crate::speed::{ConstantSpeed, Drive, SpeedProfile};
use crate::state::StateLayout;
use crate::surface::{SurfaceDrops, SurfaceGeometry, Surfaces};
use bearing_kinematics::{check, Geometry, ParameterError};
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

/// Validating builder of a [`BearingModel`] (see the module docs).
#[derive(Debug, Clone, Default)]
pub struct ModelBuilder {
    geometry: Option<Geometry>,
    inner_mass_kg: Option<f64>,
    ball_mass_kg: Option<f64>,
    contact: Option<ContactStiffness>,
    contact_damping_n_s_per_m: f64,
    support_stiffness_n_per_m: f64,
    support_damping_n_s_per_m: f64,
    load_n: f64,
    shaft_speed_rad_s: f64,
    speed_profile: Option<Arc<dyn SpeedProfile>>,
    slip: Option<Slip>,
    ball_axis_wander: Option<BallAxisWander>,
    surfaces: Surfaces,
    rotor: Rotor,
    defects: Vec<Defect>,
    housing: Option<Housing>,
    rolling_elements: RollingElements,
}

impl ModelBuilder {
    /// Sets the geometry (validated by its own constructors).
    ///
    /// # Errors
    /// None; the `Result` keeps every `with_*` setter alike.
    pub fn with_geometry(mut self, geometry: Geometry) -> Result<Self, ModelError> {
        self.geometry = Some(geometry);
        Ok(self)
    }
    /// Sets the diametral clearance `P_d` of the geometry set before (m; negative: an
    /// interference, the balls preloaded; `Geometry::with_diametral_clearance_m`): the
    /// operating clearance of a mounted bearing, whose fits take up part of the clearance
    /// it was made with.
    ///
    /// # Errors
    /// [`ModelError::Missing`] (`geometry`) if no geometry is set;
    /// [`ModelError::Parameter`] (`diametral_clearance_m`) as the geometry's setter.
    pub fn with_diametral_clearance_m(mut self, clearance_m: f64) -> Result<Self, ModelError> {
        let g = self
            .geometry
            .ok_or(ModelError::Missing { name: "geometry" })?;
        self.geometry = Some(g.with_diametral_clearance_m(clearance_m)?);
        Ok(self)
    }
    /// Mass `M` of the inner race with its share of the shaft, kg.
    ///
    /// # Errors
    /// [`ModelError::Parameter`] (`inner_mass_kg`) unless finite and positive.
    pub fn with_inner_mass_kg(mut self, mass_kg: f64) -> Result<Self, ModelError> {
        self.inner_mass_kg = Some(check::positive("inner_mass_kg", mass_kg)?);
        Ok(self)
    }
    /// Mass `m_b` of one ball, kg.
    ///
    /// # Errors
    /// [`ModelError::Parameter`] (`ball_mass_kg`) unless finite and positive.
    pub fn with_ball_mass_kg(mut self, mass_kg: f64) -> Result<Self, ModelError> {
        self.ball_mass_kg = Some(check::positive("ball_mass_kg", mass_kg)?);
        Ok(self)
    }
    /// Contact stiffness (Hertz from the material, or explicit).
    ///
    /// # Errors
    /// [`ModelError::Parameter`]: `contact_exponent` for an exponent below 1,
    /// `contact_stiffness_inner` / `contact_stiffness_outer` (N/m^n) unless finite and
    /// positive.
    pub fn with_contact(mut self, contact: ContactStiffness) -> Result<Self, ModelError> {
        self.contact = Some(match contact {
            ContactStiffness::Hertz(material) => ContactStiffness::Hertz(material),
            ContactStiffness::Explicit { law, inner, outer } => ContactStiffness::Explicit {
                law: ContactLaw::from_exponent(law.exponent())?,
                inner: check::positive("contact_stiffness_inner", inner)?,
                outer: check::positive("contact_stiffness_outer", outer)?,
            },
        });
        Ok(self)
    }
    /// Viscous damping `c` of each ball-race contact, N·s/m (active only in contact).
    ///
    /// # Errors
    /// [`ModelError::Parameter`] (`contact_damping_n_s_per_m`) unless finite and `>= 0`.
    pub fn with_contact_damping_n_s_per_m(mut self, c: f64) -> Result<Self, ModelError> {
        self.contact_damping_n_s_per_m = check::non_negative("contact_damping_n_s_per_m", c)?;
        Ok(self)
    }
    /// Support stiffness `K_s` between inner race and ground, N/m.
    ///
    /// # Errors
    /// [`ModelError::Parameter`] (`support_stiffness_n_per_m`) unless finite and `>= 0`.
    pub fn with_support_stiffness_n_per_m(mut self, k: f64) -> Result<Self, ModelError> {
        self.support_stiffness_n_per_m = check::non_negative("support_stiffness_n_per_m", k)?;
        Ok(self)
    }
    /// Support damping `C_s`, N·s/m.
    ///
    /// # Errors
    /// [`ModelError::Parameter`] (`support_damping_n_s_per_m`) unless finite and `>= 0`.
    pub fn with_support_damping_n_s_per_m(mut self, c: f64) -> Result<Self, ModelError> {
        self.support_damping_n_s_per_m = check::non_negative("support_damping_n_s_per_m", c)?;
        Ok(self)
    }
    /// Static radial load `W` on the inner race towards 270° (downwards), N.
    ///
    /// # Errors
    /// [`ModelError::Parameter`] (`load_n`) unless finite.
    pub fn with_load_n(mut self, load_n: f64) -> Result<Self, ModelError> {
        self.load_n = check::finite("load_n", load_n)?;
        Ok(self)
    }
    /// Shaft speed `ω_s`, rad/s (positive = counter-clockwise). Users give rpm: convert
    /// once with [`bearing_kinematics::units::rpm_to_rad_per_s`].
    ///
    /// # Errors
    /// [`ModelError::Parameter`] (`shaft_speed_rad_s`) unless finite.
    pub fn with_shaft_speed_rad_s(mut self, speed: f64) -> Result<Self, ModelError> {
        self.shaft_speed_rad_s = check::finite("shaft_speed_rad_s", speed)?;
        self.speed_profile = None;
        Ok(self)
    }
    /// A time-varying shaft speed (replaces a constant one; see [`crate::speed`]). A
    /// profile that is constant ([`SpeedProfile::constant_speed_rad_s`]) is the
    /// constant-speed model.
    ///
    /// # Errors
    /// None here; [`Self::build`] checks that the speed at `t = 0` is finite.
    pub fn with_speed_profile<P: SpeedProfile + 'static>(
        self,
        profile: P,
    ) -> Result<Self, ModelError> {
        self.with_shared_speed_profile(Arc::new(profile))
    }
    /// [`Self::with_speed_profile`] with a shared profile.
    ///
    /// # Errors
    /// As [`Self::with_speed_profile`].
    pub fn with_shared_speed_profile(
        mut self,
        profile: Arc<dyn SpeedProfile>,
    ) -> Result<Self, ModelError> {
        self.speed_profile = Some(profile);
        Ok(self)
    }
    /// Seeded random slip of the cage ([`crate::slip`]); a zero slip is no slip (the
    /// slip-free model, to the last bit).
    ///
    /// # Errors
    /// None; the slip is validated by its constructor.
    pub fn with_slip(mut self, slip: Slip) -> Result<Self, ModelError> {
        self.slip = Some(slip);
        Ok(self)
    }
    /// The balls' seeded wandering spin axis ([`crate::axis_wander`]): a defect on a ball
    /// strikes the races only while it crosses the contact band; a zero rms is a fixed
    /// axis (the fixed-axis model, to the last bit). It acts on ball defects only.
    ///
    /// # Errors
    /// None; the process is validated by its constructor.
    pub fn with_ball_axis_wander(mut self, wander: BallAxisWander) -> Result<Self, ModelError> {
        self.ball_axis_wander = Some(wander);
        Ok(self)
    }
    /// The form of the rolling surfaces: roughness and waviness of the races and the
    /// balls ([`crate::surface`]). Smooth surfaces (the default) are the model without
    /// them, to the last bit.
    ///
    /// # Errors
    /// None here (a waviness' ball index is checked by [`Self::build`]); the `Result`
    /// keeps every setter alike.
    pub fn with_surfaces(mut self, surfaces: Surfaces) -> Result<Self, ModelError> {
        self.surfaces = surfaces;
        Ok(self)
    }
    /// The rotor's forces on the inner race: unbalance, misalignment and the motor's
    /// magnetic pull ([`crate::rotor`]). No forces (the default) is the model without
    /// them, to the last bit.
    ///
    /// # Errors
    /// None (the forces are validated by their setters); the `Result` keeps every setter
    /// alike.
    pub fn with_rotor(mut self, rotor: Rotor) -> Result<Self, ModelError> {
        self.rotor = rotor;
        Ok(self)
    }
    /// Adds a defect (several may be added; see [`crate::defect`]).
    ///
    /// # Errors
    /// None here (the defect is validated by its constructor; its fit to the raceway and
    /// the ball is checked by [`Self::build`]); the `Result` keeps every setter alike.
    pub fn with_defect(mut self, defect: Defect) -> Result<Self, ModelError> {
        self.defects.push(defect);
        Ok(self)
    }
    /// Puts the outer race in a moving housing with its resonance chain and sensor
    /// ([`crate::housing`]); replaces a housing set before.
    ///
    /// # Errors
    /// None (the housing is validated by its constructor and setters); the `Result`
    /// keeps every setter alike.
    pub fn with_housing(mut self, housing: Housing) -> Result<Self, ModelError> {
        self.housing = Some(housing);
        Ok(self)
    }
    /// How the balls are modelled ([`RollingElements`]; default
    /// [`RollingElements::Inertial`]). With [`RollingElements::QuasiStatic`] the balls have
    /// no degrees of freedom ([`crate::StateLayout::without_ball_dofs`]) and the ball mass
    /// (still required, for [`Self::build`] to stay one contract and the model to switch
    /// back with [`BearingModel::to_builder`]) enters no equation.
    ///
    /// # Errors
    /// None (every variant is valid with every other setting); the `Result` keeps every
    /// setter alike.
    pub fn with_rolling_elements(
        mut self,
        rolling_elements: RollingElements,
    ) -> Result<Self, ModelError> {
        self.rolling_elements = rolling_elements;
        Ok(self)
    }
    /// A rigid housing: the outer race fixed (the default; no housing degrees of freedom).
    pub fn with_rigid_housing(mut self) -> Self {
        self.housing = None;
        self
    }
    /// Removes all defects (healthy bearing).
    pub fn without_defects(mut self) -> Self {
        self.defects.clear();
        self
    }

    /// Validates the combination and builds the model.
    ///
    /// # Errors
    /// [`ModelError::Missing`] naming `geometry`, `inner_mass_kg`, `ball_mass_kg` or
    /// `contact` if not set; [`ModelError::Parameter`] for a Hertz contact the geometry
    /// does not allow, a defect longer than its raceway's circumference
    /// (`defect_length_m`) or one the ball cannot bridge (the profile's
    /// [`crate::DefectProfile::check_ball_radius`]).
    pub fn build(self) -> Result<BearingModel, ModelError> {
        let missing = |name| ModelError::Missing { name };
        let geometry = self.geometry.ok_or(missing("geometry"))?;
        let inner_mass = self.inner_mass_kg.ok_or(missing("inner_mass_kg"))?;
        let ball_mass = self.ball_mass_kg.ok_or(missing("ball_mass_kg"))?;
        let contact = self.contact.ok_or(missing("contact"))?;
        let d = geometry.ball_diameter_m();
        let r_in = geometry.inner_raceway_radius_m();
        let r_out = geometry.outer_raceway_radius_m();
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
            ContactStiffness::Explicit { law, inner, outer } => (law, inner, outer),
        };
        let proj = law.radial_projection(geometry.contact_angle_rad());
        let z = geometry.n_balls();
        let n_balls = u32::try_from(z)
            .map_err(|_| ParameterError::new("n_balls", z as f64, "at most 2^32 - 1 balls"))?;
        let layout_inertial = match &self.housing {
            None => StateLayout::new(n_balls),
            Some(h) => StateLayout::with_housing(
                n_balls,
                u32::try_from(h.resonances().len()).map_err(|_| {
                    ParameterError::new(
                        "n_resonances",
                        h.resonances().len() as f64,
                        "at most 2^32 - 2 resonances",
                    )
                })?,
            ),
        };
        let layout = match self.rolling_elements {
            RollingElements::Inertial => layout_inertial,
            RollingElements::QuasiStatic => layout_inertial.without_ball_dofs(),
        };
        // the balls' mass on the housing: none for quasi-static balls
        let riding_ball_mass = match self.rolling_elements {
            RollingElements::Inertial => ball_mass,
            RollingElements::QuasiStatic => 0.0,
        };
        let damping = self.contact_damping_n_s_per_m;
        let series = SeriesContact {
            k: series_stiffness(k_in * proj, k_out * proj, law),
            damping: series_damping(k_in * proj, k_out * proj, law, damping, damping),
            offset: r_in + d - r_out,
            inner_share: series_share(k_in * proj, k_out * proj, law),
        };
        let pitch = (0..z)
            .map(|i| {
                let (s, c) = (2.0 * PI * i as f64 / z as f64).sin_cos();
                [c, s]
            })
            .collect();
        let half_ball = 0.5 * d;
        // the contact ellipses (outer, inner) at Stribeck's most loaded ball, Q = 5 F_r / z:
        // the wandering axis' bands and the surfaces' filter
        let stribeck_contacts = || -> Result<[(f64, f64); 2], ModelError> {
            let q = 5.0 * self.load_n / z as f64;
            let (si, fi) = inner_curvature(d, r_in, geometry.inner_groove_factor());
            let (so, fo) = outer_curvature(d, r_out, geometry.outer_groove_factor());
            Ok([
                hertz_semi_axes(so, fo, k_out, q)?,
                hertz_semi_axes(si, fi, k_in, q)?,
            ])
        };
        let wander = match self.ball_axis_wander.filter(|w| !w.is_zero()) {
            None => None,
            Some(w) => {
                let [(a_out, _), (a_in, _)] = stribeck_contacts()?;
                Some((w, [a_out, a_in]))
            }
        };
        let reach = r_in + 0.5 * d;
        let cage_ratio = geometry.cage_ratio();
        // a constant profile is the constant speed; a zero slip is no slip
        let (shaft_speed, profile) = match self.speed_profile {
            Some(p) => match p.constant_speed_rad_s() {
                Some(w) => (check::finite("shaft_speed_rad_s", w)?, None),
                None => (
                    check::finite("shaft_speed_rad_s", p.speed_rad_s(0.0))?,
                    Some(p),
                ),
            },
            None => (self.shaft_speed_rad_s, None),
        };
        let surface = if self.surfaces.is_smooth() {
            None
        } else {
            let [(_, b_out), (_, b_in)] = stribeck_contacts()?;
            let m = geometry.fault_multiples();
            SurfaceDrops::new(
                &self.surfaces,
                SurfaceGeometry {
                    n_balls: z,
                    radii: [r_out, r_in, half_ball],
                    half_widths: [b_out, b_in],
                    spin_ratio: m.bsf / m.ftf,
                    order_rates_hz: {
                        let f_s = (shaft_speed / (2.0 * PI)).abs();
                        [f_s * m.ftf, f_s * (1.0 - m.ftf), f_s * m.bsf]
                    },
                },
            )?
        };
        let drops = DefectDrops::new(&self.defects, &geometry, wander, surface)?;
        let slip = self.slip.filter(|s| !s.is_zero());
        let drive = if profile.is_some() || slip.is_some() {
            Some(Drive {
                profile: match profile {
                    Some(p) => p,
                    None => Arc::new(ConstantSpeed::new(shaft_speed)?),
                },
                slip,
                cage_ratio,
            })
        } else {
            None
        };
        Ok(BearingModel {
            geometry,
            layout,
            contacts: Contacts {
                law,
                k_in: k_in * proj,
                k_out: k_out * proj,
                damping,
                reach,
                reach2: reach * reach,
            },
            r_out,
            half_ball,
            q_ref: r_out - 0.5 * d,
            inner_mass,
            ball_mass,
            inv_ball_mass: 1.0 / ball_mass,
            support_stiffness: self.support_stiffness_n_per_m,
            support_damping: self.support_damping_n_s_per_m,
            load: self.load_n,
            shaft_speed,
            cage_speed: shaft_speed * cage_ratio,
            drive,
            defects: self.defects,
            surfaces: self.surfaces,
            rotor: (!self.rotor.is_none()).then_some(self.rotor),
            drops,
            pitch,
            housing: self
                .housing
                .map(|h| HousingModel::new(h, z, riding_ball_mass)),
            rolling: self.rolling_elements,
            series,
        })
    }
}

impl BearingModel {
    /// A builder with nothing set (see [`ModelBuilder`]).
    pub fn builder() -> ModelBuilder {
        ModelBuilder::default()
    }

    /// A builder holding this model's parameters, to derive a variant (the contact as
    /// the explicit stiffnesses the model uses).
    pub fn to_builder(&self) -> ModelBuilder {
        let proj = self
            .contacts
            .law
            .radial_projection(self.geometry.contact_angle_rad());
        ModelBuilder {
            geometry: Some(self.geometry),
            inner_mass_kg: Some(self.inner_mass),
            ball_mass_kg: Some(self.ball_mass),
            contact: Some(ContactStiffness::Explicit {
                law: self.contacts.law,
                inner: self.contacts.k_in / proj,
                outer: self.contacts.k_out / proj,
            }),
            contact_damping_n_s_per_m: self.contacts.damping,
            support_stiffness_n_per_m: self.support_stiffness,
            support_damping_n_s_per_m: self.support_damping,
            load_n: self.load,
            shaft_speed_rad_s: self.shaft_speed,
            speed_profile: self.speed_profile().cloned(),
            slip: self.slip().copied(),
            ball_axis_wander: self.drops.ball_axis_wander(),
            surfaces: self.surfaces.clone(),
            rotor: self.rotor.unwrap_or_default(),
            defects: self.defects.clone(),
            housing: self.housing().cloned(),
            rolling_elements: self.rolling,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::presets;

    #[test]
    fn builder_names_the_bad_field() {
        let e = BearingModel::builder().build().unwrap_err();
        assert!(matches!(e, ModelError::Missing { name: "geometry" }));
        let e = presets::cwru_6205_builder()
            .unwrap()
            .with_contact_damping_n_s_per_m(-1.0)
            .unwrap_err();
        assert!(
            matches!(e, ModelError::Parameter(ParameterError { name: "contact_damping_n_s_per_m", value, .. }) if value == -1.0)
        );
        let e = presets::cwru_6205_builder()
            .unwrap()
            .with_inner_mass_kg(0.0)
            .unwrap_err();
        assert!(matches!(
            e,
            ModelError::Parameter(ParameterError {
                name: "inner_mass_kg",
                ..
            })
        ));
        let e = presets::cwru_6205_builder()
            .unwrap()
            .with_load_n(f64::INFINITY)
            .unwrap_err();
        assert!(matches!(
            e,
            ModelError::Parameter(ParameterError { name: "load_n", .. })
        ));
        let e = presets::cwru_6205_builder()
            .unwrap()
            .with_contact(ContactStiffness::Explicit {
                law: ContactLaw::Hertz,
                inner: -1.0,
                outer: 1.0,
            })
            .unwrap_err();
        assert!(matches!(
            e,
            ModelError::Parameter(ParameterError {
                name: "contact_stiffness_inner",
                ..
            })
        ));
        let m = presets::cwru_6205().unwrap();
        assert!(matches!(
            m.inner_race_acceleration(0.0, &[0.0; 4]),
            Err(ModelError::StateLength {
                expected: 24,
                got: 4
            })
        ));
        // the model supplies the ball radius: a spall wider than the ball is named at build
        let wide = crate::defect::EdgeRadius::new(9e-3, 1e-4, 0.0).unwrap();
        let e = presets::cwru_6205_builder()
            .unwrap()
            .with_defect(Defect::outer(0.0, wide).unwrap())
            .unwrap()
            .build()
            .unwrap_err();
        assert!(
            matches!(e, ModelError::Parameter(ParameterError { name: "defect_length_m", value, .. }) if value == 9e-3)
        );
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
