//! Contact laws and Hertzian point-contact stiffness.
//!
//! # Contact law
//!
//! A ball-race contact pushes with the elastic force `E = K δ^n` while compressed (`δ > 0`,
//! metres) and not at all otherwise ([`ContactLaw::compressed_force`], the one definition);
//! its elastic energy is `K δ^(n+1) / (n+1)`. The exponent is a [`ContactLaw`]: `n = 1`
//! (the paper's linear springs), `n = 3/2` (Hertz point contact, balls), `n = 10/9`
//! (Palmgren's line contact, rollers) or any other `n >= 1`. The common exponents are
//! evaluated without `powf` (`δ^1.5 = δ·√δ`, `δ^(1/9) = ∛∛δ`). The contact damper and its
//! clamp, `N = max(0, E + c δ̇)`, are applied with the contact kinematics of one ball
//! (`crate::model::ball`).
//!
//! # Hertz stiffness of a ball on a race
//!
//! With the curvature sum `Σρ` and curvature difference `F(ρ)` of the two bodies
//! (Harris & Kotzalas, *Rolling Bearing Analysis*, 5th ed., ch. 6), the ellipticity
//! `κ = a/b` solves `F(ρ) = ((κ²+1) E(e) − 2 K(e)) / ((κ²−1) E(e))`, `e² = 1 − 1/κ²`, with the
//! **exact** complete elliptic integrals `K`, `E` (computed with the arithmetic-geometric
//! mean, not the Hamrock-Brewe fits). The dimensionless deflection is
//! `δ* = (2K/π) (π / (2κ² E))^(1/3)` and the approach of the two bodies under a load `Q`
//! is `δ = δ* (3Q / (E' Σρ))^(2/3) Σρ / 2` with `1/E' = (1−ν²)/E` (both bodies of the same
//! material), hence `K = Q/δ^1.5 = (δ* (3/(E'Σρ))^(2/3) Σρ/2)^(-3/2)`.
//!
//! For a deep-groove race at contact angle `α` (`γ = D cos α / d_m`), raceway radius `R`
//! (groove bottom) and groove curvature factor `f` (groove radius `f·D`):
//! inner `Σρ = 4/D + 1/R_i − 1/(f_i D)`, `F(ρ) = (1/R_i + 1/(f_i D)) / Σρ`;
//! outer `Σρ = 4/D − 1/R_o − 1/(f_o D)`, `F(ρ) = (−1/R_o + 1/(f_o D)) / Σρ`.
//!
//! The two contacts of one ball act in series:
//! `K = (K_i^(−1/n) + K_o^(−1/n))^(−n)` ([`series_stiffness`]), the inner contact taking
//! the share `a_i = K_i^(−1/n) / (K_i^(−1/n) + K_o^(−1/n))` of the approach
//! ([`series_share`]), and their dampers act as one, `c = a_i² c_i + a_o² c_o`
//! ([`series_damping`]; the quasi-static balls of [`crate::quasi_static`]).
//!
//! ```
//! use bearing_model::contact::{hertz_point_contact, dimensionless_deflection, Material};
//! // Harris' table: δ* = 0.5465 at F(ρ) = 0.96
//! let d = dimensionless_deflection(0.96).unwrap();
//! assert!((d - 0.5465).abs() < 5e-4);
//! // 6205 inner race: K ≈ 2.5e10 N/m^1.5
//! let (sum_rho, f_rho) = bearing_model::contact::inner_curvature(7.94e-3, 39.04e-3 / 2.0 - 7.94e-3 / 2.0, 0.52);
//! let k = hertz_point_contact(sum_rho, f_rho, Material::STEEL).unwrap();
//! assert!((k / 2.5e10 - 1.0).abs() < 0.05);
//! ```

use crate::error::ModelError;
use bearing_kinematics::check::{self, ParameterError};

/// Exponent `n` of the contact law `F = K δ^n`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ContactLaw {
    /// `n = 1`: linear spring (the paper's `K_in`, `K_out`).
    Linear,
    /// `n = 3/2`: Hertzian point contact (ball bearings).
    Hertz,
    /// `n = 10/9`: Palmgren's line contact (roller bearings).
    Line,
    /// Any exponent `n >= 1` (evaluated with `powf`).
    Power(f64),
}

impl ContactLaw {
    /// Builds a law from its exponent, picking the fast variant for 1, 1.5 and 10/9.
    ///
    /// # Errors
    /// [`ModelError::Parameter`] (`contact_exponent`) unless `n` is finite and `>= 1`.
    pub fn from_exponent(n: f64) -> Result<Self, ModelError> {
        check::in_range("contact_exponent", n, 1.0.., "must be finite and >= 1")?;
        Ok(if n == 1.0 {
            Self::Linear
        } else if n == 1.5 {
            Self::Hertz
        } else if (n - 10.0 / 9.0).abs() < 1e-15 {
            Self::Line
        } else {
            Self::Power(n)
        })
    }

    /// The exponent `n`.
    pub fn exponent(self) -> f64 {
        match self {
            Self::Linear => 1.0,
            Self::Hertz => 1.5,
            Self::Line => 10.0 / 9.0,
            Self::Power(n) => n,
        }
    }

    /// `δ^n` for `δ >= 0` (callers pass compressions only).
    #[inline(always)]
    pub fn pow(self, delta: f64) -> f64 {
        match self {
            Self::Linear => delta,
            Self::Hertz => delta * delta.sqrt(),
            Self::Line => delta * delta.cbrt().cbrt(),
            Self::Power(n) => delta.powf(n),
        }
    }

    /// Elastic force `E = K δ^n` (N) of a compression `δ >= 0` (m): the one definition of
    /// the contact law, used by the right-hand side, the energies and the static
    /// equilibrium (callers test the compression first, as part of the contact kinematics).
    #[inline(always)]
    pub fn compressed_force(self, k: f64, delta: f64) -> f64 {
        k * self.pow(delta)
    }

    /// Radial projection factor `cos^(n+1) α` of a contact at angle `α` (rad): the planar
    /// model's radial force is `F_r = K cos^(n+1)α · δ_r^n` (`docs/model.md` §3).
    pub fn radial_projection(self, contact_angle_rad: f64) -> f64 {
        contact_angle_rad.cos().powf(self.exponent() + 1.0)
    }

    /// Elastic force `K δ^n` for a compression `δ > 0`, zero otherwise (N).
    #[inline(always)]
    pub fn force(self, k: f64, delta: f64) -> f64 {
        if delta > 0.0 {
            self.compressed_force(k, delta)
        } else {
            0.0
        }
    }

    /// Elastic energy `K δ^(n+1) / (n+1)` for `δ > 0`, zero otherwise (J).
    pub fn energy(self, k: f64, delta: f64) -> f64 {
        if delta > 0.0 {
            let n = self.exponent();
            self.compressed_force(k, delta) * delta / (n + 1.0)
        } else {
            0.0
        }
    }
}

/// Isotropic elastic material of balls and races (validated).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Material {
    youngs_modulus_pa: f64,
    poisson_ratio: f64,
    density_kg_m3: f64,
}

impl Material {
    /// Bearing steel (AISI 52100): E = 208 GPa, ν = 0.3 (the issue's reference values,
    /// Harris & Kotzalas use 207.5 GPa), ρ = 7850 kg/m³.
    pub const STEEL: Material = Material {
        youngs_modulus_pa: 208e9,
        poisson_ratio: 0.3,
        density_kg_m3: 7850.0,
    };

    /// A material of Young's modulus `E` (Pa), Poisson's ratio `ν` and density `ρ` (kg/m³).
    ///
    /// # Errors
    /// [`ParameterError`] naming `youngs_modulus_pa` or `density_kg_m3` unless finite and
    /// positive, `poisson_ratio` unless in `(-1, 0.5)`.
    pub fn new(
        youngs_modulus_pa: f64,
        poisson_ratio: f64,
        density_kg_m3: f64,
    ) -> Result<Self, ParameterError> {
        check::positive("youngs_modulus_pa", youngs_modulus_pa)?;
        check::positive("density_kg_m3", density_kg_m3)?;
        if !(poisson_ratio.is_finite() && poisson_ratio > -1.0 && poisson_ratio < 0.5) {
            return Err(ParameterError::new(
                "poisson_ratio",
                poisson_ratio,
                "must lie in (-1, 0.5)",
            ));
        }
        Ok(Self {
            youngs_modulus_pa,
            poisson_ratio,
            density_kg_m3,
        })
    }

    /// Young's modulus `E`, Pa.
    pub fn youngs_modulus_pa(&self) -> f64 {
        self.youngs_modulus_pa
    }
    /// Poisson's ratio `ν`.
    pub fn poisson_ratio(&self) -> f64 {
        self.poisson_ratio
    }
    /// Density `ρ`, kg/m³.
    pub fn density_kg_m3(&self) -> f64 {
        self.density_kg_m3
    }

    /// Effective modulus `E' = E / (1 − ν²)` of two bodies of this material, Pa.
    pub fn effective_modulus_pa(&self) -> f64 {
        self.youngs_modulus_pa / (1.0 - self.poisson_ratio * self.poisson_ratio)
    }
}

/// Complete elliptic integrals `(K(m), E(m))` of parameter `m = k²` in `[0, 1)`, by the
/// arithmetic-geometric mean (Abramowitz & Stegun 17.6), accurate to rounding.
pub fn elliptic_k_e(m: f64) -> (f64, f64) {
    let mut a = 1.0_f64;
    let mut b = (1.0 - m).sqrt();
    let mut sum = 0.5 * m; // 2^(n-1) c_n^2 for n = 0, c_0^2 = m
    let mut pow2 = 0.5;
    for _ in 0..40 {
        let c = 0.5 * (a - b);
        let a_next = 0.5 * (a + b);
        b = (a * b).sqrt();
        a = a_next;
        pow2 *= 2.0;
        sum += pow2 * c * c;
        if c.abs() < 1e-17 * a {
            break;
        }
    }
    let k = std::f64::consts::PI / (2.0 * a);
    (k, k * (1.0 - sum))
}

/// Ellipticity `κ = a/b >= 1` of the contact ellipse for a curvature difference `F(ρ)`.
///
/// # Errors
/// [`ModelError::Parameter`] (`curvature_difference`) unless `0 <= F(ρ) < 1`.
pub fn ellipticity(curvature_difference: f64) -> Result<f64, ModelError> {
    let f = check::in_range(
        "curvature_difference",
        curvature_difference,
        0.0..1.0,
        "must lie in [0, 1)",
    )?;
    if f < 1e-12 {
        return Ok(1.0);
    }
    let g = |kappa: f64| {
        let (ke, ee) = elliptic_k_e(1.0 - 1.0 / (kappa * kappa));
        ((kappa * kappa + 1.0) * ee - 2.0 * ke) / ((kappa * kappa - 1.0) * ee) - f
    };
    // F(κ) increases monotonically from 0 (κ → 1) to 1 (κ → ∞): bisection on ln κ.
    let (mut lo, mut hi) = (1e-9_f64, 12.0_f64); // ln κ
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if g(mid.exp()) > 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
        if hi - lo < 1e-15 {
            break;
        }
    }
    Ok((0.5 * (lo + hi)).exp())
}

/// Harris' dimensionless contact deflection `δ*` for a curvature difference `F(ρ)`.
///
/// # Errors
/// As [`ellipticity`].
pub fn dimensionless_deflection(curvature_difference: f64) -> Result<f64, ModelError> {
    let kappa = ellipticity(curvature_difference)?;
    let (ke, ee) = elliptic_k_e(1.0 - 1.0 / (kappa * kappa));
    Ok(
        2.0 * ke / std::f64::consts::PI
            * (std::f64::consts::PI / (2.0 * kappa * kappa * ee)).cbrt(),
    )
}

/// Curvature sum `Σρ` (1/m) and difference `F(ρ)` of a ball of diameter `d` (m) on an inner
/// raceway of (groove-bottom) radius `r_race` (m) with groove curvature factor `f`.
pub fn inner_curvature(d: f64, r_race: f64, f: f64) -> (f64, f64) {
    let sum = 4.0 / d + 1.0 / r_race - 1.0 / (f * d);
    (sum, (1.0 / r_race + 1.0 / (f * d)) / sum)
}

/// Curvature sum `Σρ` (1/m) and difference `F(ρ)` of a ball of diameter `d` (m) on an outer
/// raceway of (groove-bottom) radius `r_race` (m) with groove curvature factor `f`.
pub fn outer_curvature(d: f64, r_race: f64, f: f64) -> (f64, f64) {
    let sum = 4.0 / d - 1.0 / r_race - 1.0 / (f * d);
    (sum, (-1.0 / r_race + 1.0 / (f * d)) / sum)
}

/// Hertz load-deflection constant `K` (N/m^1.5, `Q = K δ^1.5`) of a point contact between
/// two bodies of `material` with curvature sum `sum_rho` (1/m) and difference `f_rho`.
///
/// # Errors
/// [`ModelError::Parameter`] for a non-positive curvature sum or `F(ρ)` outside `[0, 1)`
/// (the material is valid by construction).
pub fn hertz_point_contact(
    sum_rho: f64,
    f_rho: f64,
    material: Material,
) -> Result<f64, ModelError> {
    check::positive("curvature_sum", sum_rho)?;
    let dstar = dimensionless_deflection(f_rho)?;
    let c =
        dstar * (3.0 / (material.effective_modulus_pa() * sum_rho)).powf(2.0 / 3.0) * sum_rho / 2.0;
    Ok(c.powf(-1.5))
}

/// The semi-axes `(a, b)` (m) of the Hertz contact ellipse — `a` across the rolling
/// direction, `b` along it — of a point contact of curvature sum `sum_rho` (1/m) and
/// difference `f_rho`, of stiffness `k` (N/m^1.5), under the load `q` (N) (Harris &
/// Kotzalas, *Rolling Bearing Analysis*, 5th ed., the chapter on contact stress and
/// deformation): `a = a* (3Q/(E'Σρ))^{1/3}`, `b = b* (3Q/(E'Σρ))^{1/3}`,
/// `a* = (2κ²ℰ/π)^{1/3}`, `b* = (2ℰ/(πκ))^{1/3}`, with the ellipticity `κ` and the
/// complete elliptic integral of the second kind `ℰ` of `F(ρ)`. The material enters
/// through the stiffness: the deflection `δ = (Q/K)^{2/3} = δ* (3Q/(E'Σρ))^{2/3} Σρ/2`
/// gives `(3Q/(E'Σρ))^{1/3} = √(2δ/(δ*Σρ))`.
///
/// # Errors
/// [`ModelError::Parameter`] for a curvature difference outside `[0, 1)`.
pub fn hertz_semi_axes(sum_rho: f64, f_rho: f64, k: f64, q: f64) -> Result<(f64, f64), ModelError> {
    let kappa = ellipticity(f_rho)?;
    let (_, e2) = elliptic_k_e(1.0 - 1.0 / (kappa * kappa));
    let delta = (q.max(0.0) / k).powf(2.0 / 3.0);
    let scale = (2.0 * delta / (dimensionless_deflection(f_rho)? * sum_rho)).sqrt();
    Ok((
        (2.0 * kappa * kappa * e2 / std::f64::consts::PI).cbrt() * scale,
        (2.0 * e2 / (std::f64::consts::PI * kappa)).cbrt() * scale,
    ))
}

/// Series stiffness of two contacts `F = K_a δ_a^n = K_b δ_b^n` carrying the same load:
/// `K = (K_a^(−1/n) + K_b^(−1/n))^(−n)` (N/m^n; for `n = 3/2` Harris & Kotzalas'
/// `K_n = [(1/K_i)^(2/3) + (1/K_o)^(2/3)]^(−3/2)` of the load–deflection relation of a
/// ball between two raceways, *Rolling Bearing Analysis*, 5th ed., the chapter on the
/// distribution of internal loading).
pub fn series_stiffness(k_a: f64, k_b: f64, law: ContactLaw) -> f64 {
    let n = law.exponent();
    (k_a.powf(-1.0 / n) + k_b.powf(-1.0 / n)).powf(-n)
}

/// Share `a = δ_a / (δ_a + δ_b)` of contact `a` in the total approach of two contacts in
/// series carrying the same load (`δ_j = (F/K_j)^(1/n)`):
/// `a = K_a^(−1/n) / (K_a^(−1/n) + K_b^(−1/n))`, independent of the load.
pub fn series_share(k_a: f64, k_b: f64, law: ContactLaw) -> f64 {
    let n = law.exponent();
    let (ca, cb) = (k_a.powf(-1.0 / n), k_b.powf(-1.0 / n));
    ca / (ca + cb)
}

/// Equivalent viscous damper (N·s/m) of two contacts in series, each a spring `K_j δ_j^n`
/// with a damper `c_j` in parallel, joined by a massless ball: `c = a² c_a + (1 − a)² c_b`
/// with `a` the [`series_share`] of contact `a`.
///
/// Derivation: the two tangent stiffnesses at a common load `F` are `k_j = n F / δ_j`, so
/// `k / k_j = δ_j / δ` (`k` the series tangent stiffness); the compliance of the two
/// Kelvin–Voigt elements in series, `1/(k_a + iωc_a) + 1/(k_b + iωc_b)
/// = 1/k − iω (c_a/k_a² + c_b/k_b²) + O(ω²)`, is to first order in `ω` that of one
/// Kelvin–Voigt element of stiffness `k` and damper `k² (c_a/k_a² + c_b/k_b²)`. Exact for
/// `c_a/k_a = c_b/k_b`; two equal contacts give `c/2`.
pub fn series_damping(k_a: f64, k_b: f64, law: ContactLaw, c_a: f64, c_b: f64) -> f64 {
    let a = series_share(k_a, k_b, law);
    a * a * c_a + (1.0 - a) * (1.0 - a) * c_b
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn elliptic_integrals_match_closed_forms() {
        // K(0) = E(0) = π/2 ; K(1/2), E(1/2) from A&S table 17.1 (scipy.special.ellipk/ellipe)
        let (k0, e0) = elliptic_k_e(0.0);
        assert!((k0 - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
        assert!((e0 - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
        let (k, e) = elliptic_k_e(0.5);
        assert!((k - 1.854_074_677_301_372).abs() < 1e-14);
        assert!((e - 1.350_643_881_047_675_5).abs() < 1e-14);
    }

    #[test]
    fn harris_dimensionless_deflection() {
        // Harris & Kotzalas table: δ* = 0.5465 at F(ρ) = 0.96 (scipy: 0.54651, κ = 11.926)
        assert!((dimensionless_deflection(0.96).unwrap() - 0.5465).abs() < 2e-4);
        assert!((ellipticity(0.96).unwrap() - 11.926).abs() < 2e-3);
        // circular contact: δ* = 1
        assert!((dimensionless_deflection(0.0).unwrap() - 1.0).abs() < 1e-12);
    }

    #[test]
    fn deep_groove_6205_stiffness() {
        // Issue reference (Harris-style calculation, also scipy: K_i 2.557e10, K_o 2.710e10)
        let d = 7.94e-3;
        let dm = 39.04e-3;
        let (si, fi) = inner_curvature(d, (dm - d) / 2.0, 0.52);
        let (so, fo) = outer_curvature(d, (dm + d) / 2.0, 0.52);
        let ki = hertz_point_contact(si, fi, Material::STEEL).unwrap();
        let ko = hertz_point_contact(so, fo, Material::STEEL).unwrap();
        assert!((ki / 2.557e10 - 1.0).abs() < 2e-3, "{ki}");
        assert!((ko / 2.710e10 - 1.0).abs() < 2e-3, "{ko}");
        let k = series_stiffness(ki, ko, ContactLaw::Hertz);
        assert!((k / 9.3e9 - 1.0).abs() < 0.02, "{k}");
    }

    #[test]
    fn series_contacts_share_the_load() {
        // two contacts under the same load F: δ_a + δ_b = (F/K)^(1/n) with the series K,
        // and δ_a = a (δ_a + δ_b); equal dampers in series halve, a lone stiff contact
        // leaves the soft one's damper (hand-derived limits)
        for law in [ContactLaw::Linear, ContactLaw::Hertz, ContactLaw::Line] {
            let (ka, kb, f) = (2.557e10f64, 2.710e10f64, 800.0f64);
            let n = law.exponent();
            let (da, db) = ((f / ka).powf(1.0 / n), (f / kb).powf(1.0 / n));
            let k = series_stiffness(ka, kb, law);
            assert!((k * (da + db).powf(n) / f - 1.0).abs() < 1e-12);
            assert!((series_share(ka, kb, law) - da / (da + db)).abs() < 1e-14);
            assert!((series_damping(ka, ka, law, 50.0, 50.0) - 25.0).abs() < 1e-12);
            assert!((series_damping(ka, 1e30 * ka, law, 50.0, 7.0) - 50.0).abs() < 1e-6);
        }
        // Harris' form for n = 3/2
        let (ki, ko) = (2.557e10f64, 2.710e10f64);
        let harris = ((1.0 / ki).powf(2.0 / 3.0) + (1.0 / ko).powf(2.0 / 3.0)).powf(-1.5);
        assert!((series_stiffness(ki, ko, ContactLaw::Hertz) / harris - 1.0).abs() < 1e-14);
    }

    #[test]
    fn laws_agree_with_powf() {
        for &d in &[1e-9, 3.7e-6, 2e-4] {
            for law in [ContactLaw::Linear, ContactLaw::Hertz, ContactLaw::Line] {
                let a = law.pow(d);
                let b = d.powf(law.exponent());
                assert!((a / b - 1.0).abs() < 1e-13);
            }
        }
        assert_eq!(ContactLaw::Hertz.force(1.0, -1e-6), 0.0);
        assert!(ContactLaw::from_exponent(0.5).is_err());
        assert_eq!(ContactLaw::from_exponent(1.5).unwrap(), ContactLaw::Hertz);
    }

    #[test]
    fn materials_are_validated() {
        let name = |r: Result<Material, ParameterError>| r.unwrap_err().name;
        assert_eq!(name(Material::new(0.0, 0.3, 7850.0)), "youngs_modulus_pa");
        assert_eq!(name(Material::new(2e11, 0.5, 7850.0)), "poisson_ratio");
        assert_eq!(name(Material::new(2e11, 0.3, f64::NAN)), "density_kg_m3");
        let m = Material::new(208e9, 0.3, 7850.0).unwrap();
        assert_eq!(m, Material::STEEL);
    }
}
