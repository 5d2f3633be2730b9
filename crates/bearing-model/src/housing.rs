//! The housing (pedestal) the outer race sits in, and the transmission path to the
//! sensor: a chain of lightly damped resonances (after Sawalhi & Randall 2008, MSSP
//! 22:1924, who put the bearing in a pedestal with a high-frequency sprung mass).
//!
//! # The bodies and their coordinates
//!
//! * Housing (with the outer race, which moves with it): centre `r_h = (x_h, y_h)` (m,
//!   absolute, from its static position without load), mass `m_h` (kg), tied to the
//!   ground by `k_h` (N/m) and `c_h` (N·s/m) in `x` and in `y`.
//! * Resonances `k = 1 … R`, a chain: mass `m_k` (kg) at `r_k` (m, absolute) tied to the
//!   body before it (`r_0 = r_h`) by `k_k = m_k (2π f_k)²` (N/m) and `c_k = 2 ζ_k m_k (2π f_k)`
//!   (N·s/m), from the natural frequency `f_k` (Hz) and damping ratio `ζ_k` of the mass
//!   on a rigid base. With `m_k` small against the bodies below it, the chain's modes are
//!   near the `f_k`; each `(f_k, ζ_k)` is the fixed-base value, not a mode of the coupled
//!   chain (the coupled modes are the eigenvalues of the whole system).
//! * The sensor sits on the last body of the chain (the last resonance, or the housing
//!   without resonance) and reads its absolute acceleration along the direction
//!   `(cos φ_s, sin φ_s)` (angle `φ_s` from +x counter-clockwise, 90° = top, the
//!   model's convention), m/s².
//!
//! # Anisotropic links
//!
//! A resonance's link may have principal axes ([`Resonance::with_anisotropy`]): its
//! natural frequency is `f_k` along `u = (cos φ, sin φ)` and `ρ f_k` across it, at the same
//! damping ratio, so its stiffness and damping are the symmetric matrices
//! `K_k = R(φ) diag(k_k, ρ² k_k) R(φ)ᵀ` (N/m) and `C_k = R(φ) diag(c_k, ρ c_k) R(φ)ᵀ`
//! (N·s/m). A force along x then moves the body along y unless `ρ = 1` or `φ` is a
//! multiple of 90°: the coupling of a structure whose principal axes are not the sensor's
//! (`docs/model.md` §20). `ρ = 1` is the isotropic link, bit for bit. The housing's own
//! support stays isotropic.
//!
//! The balls' radial coordinates `ξ_i` are measured from the **outer race's** centre
//! (the housing): ball `i`'s centre is at `r_h + q_i e_i`. The outer contact then keeps
//! its form `δ_o = ξ_i − h_o`, the inner contact sees the inner race relative to the
//! housing, `r − r_h`, and the balls' kinetic energy couples them to the housing. The
//! equations are derived in `docs/model.md` §14; the housing's mass matrix and
//! acceleration are here, the bodies' part of the right-hand side (the chain's links) in
//! `crate::model::bodies`, the balls' coupling in [`crate::kernel`].
//!
//! ```
//! use bearing_model::{Housing, Resonance};
//! let h = Housing::new(5.0, 2e8, 2e3)?
//!     .with_resonance(Resonance::new(0.05, 3000.0, 0.02)?)?
//!     .with_sensor_direction_rad(std::f64::consts::FRAC_PI_2)?;
//! assert_eq!(h.resonances().len(), 1);
//! let k = h.resonances()[0].stiffness_n_per_m();
//! assert!((k / (0.05 * (2.0 * std::f64::consts::PI * 3000.0f64).powi(2)) - 1.0).abs() < 1e-15);
//! assert!(Resonance::new(0.05, 3000.0, 1.0).is_err()); // ζ must lie in (0, 1)
//! # Ok::<(), bearing_model::ModelError>(())
//! ```

use crate::error::ModelError;
use bearing_kinematics::check;
use std::f64::consts::{FRAC_PI_2, PI};
use std::ops::Bound::Excluded;

/// One resonance of the transmission path: a mass on a spring and damper to the body
/// before it in the chain, set by its fixed-base natural frequency and damping ratio;
/// isotropic, or with principal axes ([`Resonance::with_anisotropy`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Resonance {
    mass_kg: f64,
    natural_frequency_hz: f64,
    damping_ratio: f64,
    frequency_ratio: f64,
    principal_axis_rad: f64,
}

impl Resonance {
    /// A resonance of mass `mass_kg` (kg) with natural frequency `natural_frequency_hz`
    /// (Hz, on a rigid base) and damping ratio `damping_ratio` (of critical).
    ///
    /// # Errors
    /// [`ModelError::Parameter`]: `resonance_mass_kg`, `resonance_frequency_hz` unless
    /// finite and `> 0`; `resonance_damping_ratio` unless in `(0, 1)`.
    pub fn new(
        mass_kg: f64,
        natural_frequency_hz: f64,
        damping_ratio: f64,
    ) -> Result<Self, ModelError> {
        Ok(Self {
            mass_kg: check::positive("resonance_mass_kg", mass_kg)?,
            natural_frequency_hz: check::positive("resonance_frequency_hz", natural_frequency_hz)?,
            damping_ratio: check::in_range(
                "resonance_damping_ratio",
                damping_ratio,
                (Excluded(0.0), Excluded(1.0)),
                "must lie in (0, 1) (a lightly damped resonance)",
            )?,
            frequency_ratio: 1.0,
            principal_axis_rad: 0.0,
        })
    }
    /// Gives the link principal axes (module docs, *Anisotropic links*): along
    /// `u = (cos φ, sin φ)`, `principal_axis_rad` = φ from +x counter-clockwise, the natural
    /// frequency stays `f_k`; across it, along `u⊥`, it is `ρ f_k`, `ρ = frequency_ratio`,
    /// at the same damping ratio. `ρ = 1` is the isotropic link, bit for bit.
    ///
    /// # Errors
    /// [`ModelError::Parameter`]: `resonance_frequency_ratio` unless finite and `> 0`;
    /// `resonance_axis_rad` unless finite.
    pub fn with_anisotropy(
        mut self,
        frequency_ratio: f64,
        principal_axis_rad: f64,
    ) -> Result<Self, ModelError> {
        self.frequency_ratio = check::positive("resonance_frequency_ratio", frequency_ratio)?;
        self.principal_axis_rad = check::finite("resonance_axis_rad", principal_axis_rad)?;
        Ok(self)
    }
    /// Mass `m_k`, kg.
    pub fn mass_kg(&self) -> f64 {
        self.mass_kg
    }
    /// Natural frequency `f_k` on a rigid base, Hz.
    pub fn natural_frequency_hz(&self) -> f64 {
        self.natural_frequency_hz
    }
    /// Damping ratio `ζ_k`.
    pub fn damping_ratio(&self) -> f64 {
        self.damping_ratio
    }
    /// Ratio `ρ` of the natural frequency across the principal axis to `f_k` (1: an
    /// isotropic link).
    pub fn frequency_ratio(&self) -> f64 {
        self.frequency_ratio
    }
    /// Direction `φ` of the principal axis (the one at `f_k`), rad from +x
    /// counter-clockwise (no meaning while `ρ = 1`).
    pub fn principal_axis_rad(&self) -> f64 {
        self.principal_axis_rad
    }
    /// The link's stiffness and damping matrices in `(x, y)` (module docs).
    pub(crate) fn link(&self) -> (LinkMatrix, LinkMatrix) {
        let (k, c) = (self.stiffness_n_per_m(), self.damping_n_s_per_m());
        if self.frequency_ratio == 1.0 {
            return (LinkMatrix::isotropic(k), LinkMatrix::isotropic(c));
        }
        let (r, phi) = (self.frequency_ratio, self.principal_axis_rad);
        (
            LinkMatrix::principal(k, r * r * k, phi),
            LinkMatrix::principal(c, r * c, phi),
        )
    }
    /// Stiffness `k_k = m_k (2π f_k)²`, N/m (along the principal axis).
    pub fn stiffness_n_per_m(&self) -> f64 {
        let w = 2.0 * PI * self.natural_frequency_hz;
        self.mass_kg * w * w
    }
    /// Damping `c_k = 2 ζ_k m_k (2π f_k)`, N·s/m (along the principal axis).
    pub fn damping_n_s_per_m(&self) -> f64 {
        2.0 * self.damping_ratio * self.mass_kg * 2.0 * PI * self.natural_frequency_hz
    }
}

/// The housing the outer race sits in, its resonance chain and the sensor's direction
/// (module docs). Validated at construction and by each `with_*` setter.
#[derive(Debug, Clone, PartialEq)]
pub struct Housing {
    mass_kg: f64,
    stiffness_n_per_m: f64,
    damping_n_s_per_m: f64,
    resonances: Vec<Resonance>,
    sensor_direction_rad: f64,
}

impl Housing {
    /// A housing of mass `mass_kg` (kg, with the outer race) on a support of stiffness
    /// `stiffness_n_per_m` (N/m) and damping `damping_n_s_per_m` (N·s/m), the same in `x`
    /// and `y`; no resonance (the sensor on the housing), sensor direction 90° (vertical,
    /// up).
    ///
    /// # Errors
    /// [`ModelError::Parameter`]: `housing_mass_kg`, `housing_stiffness_n_per_m` unless
    /// finite and `> 0`; `housing_damping_n_s_per_m` unless finite and `>= 0`.
    pub fn new(
        mass_kg: f64,
        stiffness_n_per_m: f64,
        damping_n_s_per_m: f64,
    ) -> Result<Self, ModelError> {
        Ok(Self {
            mass_kg: check::positive("housing_mass_kg", mass_kg)?,
            stiffness_n_per_m: check::positive("housing_stiffness_n_per_m", stiffness_n_per_m)?,
            damping_n_s_per_m: check::non_negative("housing_damping_n_s_per_m", damping_n_s_per_m)?,
            resonances: Vec::new(),
            sensor_direction_rad: FRAC_PI_2,
        })
    }
    /// Appends a resonance to the chain (tied to the last body: the housing, or the
    /// resonance added before); the sensor moves onto it.
    ///
    /// # Errors
    /// None (the resonance is validated by its constructor); the `Result` keeps every
    /// setter alike.
    pub fn with_resonance(mut self, resonance: Resonance) -> Result<Self, ModelError> {
        self.resonances.push(resonance);
        Ok(self)
    }
    /// Removes every resonance (the sensor on the housing).
    pub fn without_resonances(mut self) -> Self {
        self.resonances.clear();
        self
    }
    /// The sensor's measuring direction, rad from +x counter-clockwise (90° = up).
    ///
    /// # Errors
    /// [`ModelError::Parameter`] (`sensor_direction_rad`) unless finite.
    pub fn with_sensor_direction_rad(mut self, angle_rad: f64) -> Result<Self, ModelError> {
        self.sensor_direction_rad = check::finite("sensor_direction_rad", angle_rad)?;
        Ok(self)
    }
    /// Housing mass `m_h`, kg.
    pub fn mass_kg(&self) -> f64 {
        self.mass_kg
    }
    /// Support stiffness `k_h`, N/m.
    pub fn stiffness_n_per_m(&self) -> f64 {
        self.stiffness_n_per_m
    }
    /// Support damping `c_h`, N·s/m.
    pub fn damping_n_s_per_m(&self) -> f64 {
        self.damping_n_s_per_m
    }
    /// The resonance chain, from the housing outwards.
    pub fn resonances(&self) -> &[Resonance] {
        &self.resonances
    }
    /// The sensor's direction, rad.
    pub fn sensor_direction_rad(&self) -> f64 {
        self.sensor_direction_rad
    }
}

/// A link's symmetric 2×2 matrix in `(x, y)` (stiffness, N/m, or damping, N·s/m):
/// `v I` for an isotropic link, `R(φ) diag(a, b) R(φ)ᵀ` with principal axes.
#[derive(Debug, Clone, Copy)]
pub(crate) struct LinkMatrix {
    xx: f64,
    xy: f64,
    yy: f64,
    isotropic: bool,
}

impl LinkMatrix {
    /// `v I`.
    pub(crate) fn isotropic(v: f64) -> Self {
        Self {
            xx: v,
            xy: 0.0,
            yy: v,
            isotropic: true,
        }
    }
    /// `R(φ) diag(along, across) R(φ)ᵀ`: `along` on `(cos φ, sin φ)`, `across` on the
    /// perpendicular.
    pub(crate) fn principal(along: f64, across: f64, phi_rad: f64) -> Self {
        let (s, c) = phi_rad.sin_cos();
        Self {
            xx: along * c * c + across * s * s,
            xy: (along - across) * c * s,
            yy: along * s * s + across * c * c,
            isotropic: false,
        }
    }
    /// The matrix times `d`.
    #[inline]
    pub(crate) fn apply(&self, d: [f64; 2]) -> [f64; 2] {
        if self.isotropic {
            [self.xx * d[0], self.xx * d[1]]
        } else {
            [
                self.xx * d[0] + self.xy * d[1],
                self.xy * d[0] + self.yy * d[1],
            ]
        }
    }
    /// The quadratic form `dᵀ M d`.
    #[inline]
    pub(crate) fn quadratic(&self, d: [f64; 2]) -> f64 {
        let m = self.apply(d);
        d[0] * m[0] + d[1] * m[1]
    }
}

/// One linear body of the model's chain (housing or resonance): mass, the spring and
/// damper to the body before it (the ground for the housing), derived at build time.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Body {
    pub mass: f64,
    pub inv_mass: f64,
    pub stiffness: LinkMatrix,
    pub damping: LinkMatrix,
}

impl Body {
    /// Force (N) of the body's link on it, for the stretch `dp` (m) and its rate `dv`
    /// (m/s): `−K dp − C dv`.
    #[inline]
    pub(crate) fn link_force(&self, dp: [f64; 2], dv: [f64; 2]) -> [f64; 2] {
        let (kd, cd) = (self.stiffness.apply(dp), self.damping.apply(dv));
        [-kd[0] - cd[0], -kd[1] - cd[1]]
    }
}

/// The housing as the model uses it: the chain of bodies (housing first) and the
/// constants of the housing's equation.
#[derive(Debug, Clone)]
pub(crate) struct HousingModel {
    pub spec: Housing,
    /// `[housing, resonance 1, …, resonance R]`.
    pub bodies: Vec<Body>,
    /// `m_h + z m_b / 2`: the housing's effective mass (the balls follow it tangentially,
    /// not radially; for `z >= 3` equally spaced balls `Σ n_i n_iᵀ = (z/2) I`), kg.
    pub effective_mass: f64,
    /// With two balls `Σ n_i n_iᵀ = 2 n_0 n_0ᵀ` depends on the cage angle: `m_b`, else 0.
    pub two_ball_mass: f64,
    /// `(cos φ_s, sin φ_s)` of the sensor direction.
    pub sensor_axis: [f64; 2],
}

impl HousingModel {
    pub(crate) fn new(spec: Housing, n_balls: usize, ball_mass: f64) -> Self {
        let mut bodies = vec![Body {
            mass: spec.mass_kg,
            inv_mass: 1.0 / spec.mass_kg,
            stiffness: LinkMatrix::isotropic(spec.stiffness_n_per_m),
            damping: LinkMatrix::isotropic(spec.damping_n_s_per_m),
        }];
        bodies.extend(spec.resonances.iter().map(|r| {
            let (stiffness, damping) = r.link();
            Body {
                mass: r.mass_kg,
                inv_mass: 1.0 / r.mass_kg,
                stiffness,
                damping,
            }
        }));
        let (s, c) = spec.sensor_direction_rad.sin_cos();
        Self {
            effective_mass: spec.mass_kg + 0.5 * n_balls as f64 * ball_mass,
            two_ball_mass: if n_balls == 2 { ball_mass } else { 0.0 },
            bodies,
            sensor_axis: [c, s],
            spec,
        }
    }

    /// The housing's acceleration `r̈_h` (m/s²) under the generalised force `f` (N, with
    /// the balls' radial inertia eliminated): solves `A r̈_h = f` with the housing's mass
    /// matrix `A = m_h I + m_b Σ n_i n_iᵀ` (`n_i` the balls' tangential directions;
    /// `docs/model.md` §14) for the cage angle's `(cos, sin)` `cage`. For `z >= 3`,
    /// `A = (m_h + z m_b/2) I`; for `z = 2`, `A = a I − m_b R(2θ_c)` with `a = m_h + m_b`
    /// and the reflection `R(φ) = [[cos φ, sin φ], [sin φ, −cos φ]]` (`R² = I`), so
    /// `A⁻¹ = (a I + m_b R) / (a² − m_b²)`.
    #[inline]
    pub(crate) fn housing_acceleration(&self, f: [f64; 2], cage: [f64; 2]) -> [f64; 2] {
        let a = self.effective_mass;
        if self.two_ball_mass == 0.0 {
            return [f[0] / a, f[1] / a];
        }
        let m = self.two_ball_mass;
        let [c, s] = cage;
        let (c2, s2) = (c * c - s * s, 2.0 * s * c);
        let det = a * a - m * m;
        [
            (a * f[0] + m * (c2 * f[0] + s2 * f[1])) / det,
            (a * f[1] + m * (s2 * f[0] - c2 * f[1])) / det,
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use bearing_kinematics::ParameterError;

    fn named(e: ModelError) -> (&'static str, f64) {
        match e {
            ModelError::Parameter(ParameterError { name, value, .. }) => (name, value),
            other => panic!("not a parameter error: {other:?}"),
        }
    }

    #[test]
    fn every_parameter_rejects_bad_values_by_name() {
        let nan = f64::NAN;
        for (e, name, value) in [
            (
                Housing::new(-1.0, 1e8, 0.0).unwrap_err(),
                "housing_mass_kg",
                -1.0,
            ),
            (
                Housing::new(0.0, 1e8, 0.0).unwrap_err(),
                "housing_mass_kg",
                0.0,
            ),
            (
                Housing::new(1.0, 0.0, 0.0).unwrap_err(),
                "housing_stiffness_n_per_m",
                0.0,
            ),
            (
                Housing::new(1.0, f64::INFINITY, 0.0).unwrap_err(),
                "housing_stiffness_n_per_m",
                f64::INFINITY,
            ),
            (
                Housing::new(1.0, 1e8, -2.0).unwrap_err(),
                "housing_damping_n_s_per_m",
                -2.0,
            ),
            (
                Resonance::new(-0.1, 3e3, 0.05).unwrap_err(),
                "resonance_mass_kg",
                -0.1,
            ),
            (
                Resonance::new(0.1, 0.0, 0.05).unwrap_err(),
                "resonance_frequency_hz",
                0.0,
            ),
            (
                Resonance::new(0.1, -5.0, 0.05).unwrap_err(),
                "resonance_frequency_hz",
                -5.0,
            ),
            (
                Resonance::new(0.1, 3e3, 0.0).unwrap_err(),
                "resonance_damping_ratio",
                0.0,
            ),
            (
                Resonance::new(0.1, 3e3, 1.0).unwrap_err(),
                "resonance_damping_ratio",
                1.0,
            ),
            (
                Resonance::new(0.1, 3e3, -0.3).unwrap_err(),
                "resonance_damping_ratio",
                -0.3,
            ),
            (
                Housing::new(1.0, 1e8, 0.0)
                    .unwrap()
                    .with_sensor_direction_rad(f64::INFINITY)
                    .unwrap_err(),
                "sensor_direction_rad",
                f64::INFINITY,
            ),
        ] {
            assert_eq!(named(e), (name, value));
        }
        // NaN is named too (NaN != NaN, so compared by name and is_nan)
        for e in [
            Housing::new(nan, 1e8, 0.0).unwrap_err(),
            Housing::new(1.0, nan, 0.0).unwrap_err(),
            Housing::new(1.0, 1e8, nan).unwrap_err(),
            Resonance::new(nan, 3e3, 0.05).unwrap_err(),
            Resonance::new(0.1, nan, 0.05).unwrap_err(),
            Resonance::new(0.1, 3e3, nan).unwrap_err(),
        ] {
            let (name, value) = named(e);
            assert!(value.is_nan(), "{name}");
        }
    }

    #[test]
    fn resonance_constants_are_the_single_dof_ones() {
        // k = m ω², c = 2 ζ m ω: the free decay x'' + 2ζω x' + ω² x = 0
        let r = Resonance::new(0.2, 1000.0, 0.1).unwrap();
        let w = 2.0 * PI * 1000.0;
        assert!((r.stiffness_n_per_m() - 0.2 * w * w).abs() <= 1e-9 * r.stiffness_n_per_m());
        assert!(
            (r.damping_n_s_per_m() - 2.0 * 0.1 * 0.2 * w).abs() <= 1e-12 * r.damping_n_s_per_m()
        );
    }
}
