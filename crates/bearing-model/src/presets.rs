//! Named parameter sets, each value with its source or the reason it was chosen
//! (the full table with reasons is in `docs/model.md`).
//!
//! * [`paper_table_i`]: Table I of the source paper with its corrections: raceway radii
//!   from the pitch and ball diameters (the printed 12.5 / 26 mm are bore and outside
//!   radii), linear contacts `K_i = K_o = 1e4 N/m` (n = 1) as the paper uses, the paper's
//!   `C_r = 50 µm` read as the radial gap per ball line (`P_d = 100 µm`), and the values the
//!   paper omits chosen: `c_b = 1 N·s/m`, `C_s = 10 N·s/m`, `W = 60 N`, 1797 rpm.
//! * [`cwru_6205`]: the CWRU drive-end SKF 6205-2RS JEM at 1797 rpm with Hertz contacts,
//!   its geometry from [`bearing_kinematics::catalogue`].
//! * [`cwru_6203`]: the CWRU fan-end SKF 6203-2RS JEM at 1797 rpm, built as
//!   [`cwru_6205`] (geometry from the catalogue, steel balls, Hertz contacts of steel,
//!   the catalogue's 10 µm clearance, the same chosen inner mass, supports and load).
//! * [`cwru_6205_with_n_balls_builder`]: the 6205's balls, masses, contacts and supports
//!   with any number of balls on a 60 mm pitch circle (so that 2 … 20 balls fit): the
//!   case of the cost-per-ball benches and the housing tests.
//!
//! * [`example_housing`]: the moving housing of `docs/model.md` §14 that the tests, benches
//!   and examples use (a 5 kg pedestal, 3 kHz and 8 kHz resonances); the CWRU rig's
//!   identified housing is the facade's `rig::cwru` preset.
//!
//! Both bearings come without a defect; add one with [`crate::ModelBuilder::with_defect`], e.g.
//! [`paper_defect`] (Table I: a_d = 4 mm, h_d = 0.4 mm, r_d = 0.5 mm, [`paper_spall`]: the
//! one definition of that spall in the workspace).
//!
//! ```
//! let m = bearing_model::presets::cwru_6205().unwrap();
//! assert!((m.bpfo_hz() - 107.36).abs() < 0.01);
//! ```

use crate::builder::{ContactStiffness, ModelBuilder};
use crate::contact::{ContactLaw, Material};
use crate::defect::{Defect, EdgeRadius};
use crate::error::ModelError;
use crate::housing::{Housing, Resonance};
use crate::model::BearingModel;
use bearing_kinematics::{catalogue, units, Geometry};

/// The presets' shaft speed, rpm (CWRU's records at 0 HP; the paper's BPFO ≈ 107 Hz).
const PRESET_RPM: f64 = 1797.0;

/// Builder for the paper's Table I bearing (corrected), healthy.
///
/// # Errors
/// Never in practice (the values are valid); the `Result` comes from the validating builder.
pub fn paper_table_i_builder() -> Result<ModelBuilder, ModelError> {
    // D = 2 R_b = 7.83 mm, d_m = 38.5 mm, z = 9; P_d = 2 C_r = 100 µm; f = 0.52 (typical
    // deep-groove conformity, unused with explicit linear springs).
    let g = Geometry::from_mm(9, 7.83, 38.5)?.with_diametral_clearance_m(100e-6)?;
    BearingModel::builder()
        .with_geometry(g)?
        .with_inner_mass_kg(0.15)?
        .with_ball_mass_kg(0.008)?
        .with_contact(ContactStiffness::Explicit {
            law: ContactLaw::Linear,
            inner: 1e4,
            outer: 1e4,
        })?
        .with_contact_damping_n_s_per_m(1.0)?
        .with_support_stiffness_n_per_m(1e5)?
        .with_support_damping_n_s_per_m(10.0)?
        .with_load_n(60.0)?
        .with_shaft_speed_rad_s(units::rpm_to_rad_per_s(PRESET_RPM))
}

/// The paper's Table I bearing (corrected), healthy.
///
/// # Errors
/// See [`paper_table_i_builder`].
pub fn paper_table_i() -> Result<BearingModel, ModelError> {
    paper_table_i_builder()?.build()
}

/// The paper's Table I spall: edge-radius profile, a_d = 4 mm, h_d = 0.4 mm, r_d = 0.5 mm.
///
/// # Errors
/// Never in practice (the values are valid).
pub fn paper_spall() -> Result<EdgeRadius, ModelError> {
    EdgeRadius::new(
        PAPER_SPALL_LENGTH_M,
        PAPER_SPALL_DEPTH_M,
        PAPER_SPALL_EDGE_RADIUS_M,
    )
}

/// Length of the paper's Table I spall ([`paper_spall`]), `a_d` = 4 mm, in m.
pub const PAPER_SPALL_LENGTH_M: f64 = 4e-3;
/// Depth of the paper's Table I spall, `h_d` = 0.4 mm, in m.
pub const PAPER_SPALL_DEPTH_M: f64 = 0.4e-3;
/// Edge radius of the paper's Table I spall, `r_d` = 0.5 mm, in m.
pub const PAPER_SPALL_EDGE_RADIUS_M: f64 = 0.5e-3;

/// The paper's Table I spall ([`paper_spall`]) on the outer race at `position_rad` (rad,
/// from +x counter-clockwise; 270° is the bottom). The ball that meets it is the model's.
///
/// # Errors
/// [`ModelError::Parameter`] (`defect_position_rad`) for a non-finite position.
pub fn paper_defect(position_rad: f64) -> Result<Defect, ModelError> {
    Defect::outer(position_rad, paper_spall()?)
}

/// Builder for the CWRU drive-end bearing (SKF 6205-2RS JEM) at 1797 rpm, healthy.
///
/// # Errors
/// Never in practice; see [`paper_table_i_builder`].
pub fn cwru_6205_builder() -> Result<ModelBuilder, ModelError> {
    // CWRU: D = 7.94 mm, d_m = 39.04 mm, 9 balls, α = 0; f_i = f_o = 0.52 (issue's
    // reference), P_d = 10 µm (within ISO 5753 group N for a 25 mm bore, 5-20 µm).
    let g = catalogue::lookup("6205-2RS JEM")?;
    let steel = Material::STEEL;
    BearingModel::builder()
        .with_geometry(g)?
        .with_ball_mass_kg(g.ball_mass_kg(steel.density_kg_m3()))? // 2.05 g
        .with_inner_mass_kg(1.0)? // inner ring + drive-end share of the rotor (chosen, see docs)
        .with_contact(ContactStiffness::Hertz(steel))?
        .with_contact_damping_n_s_per_m(50.0)?
        .with_support_stiffness_n_per_m(1e6)?
        .with_support_damping_n_s_per_m(300.0)?
        .with_load_n(1000.0)?
        .with_shaft_speed_rad_s(units::rpm_to_rad_per_s(PRESET_RPM))
}

/// The CWRU drive-end bearing at 1797 rpm, healthy.
///
/// # Errors
/// See [`cwru_6205_builder`].
pub fn cwru_6205() -> Result<BearingModel, ModelError> {
    cwru_6205_builder()?.build()
}

/// Builder for the CWRU fan-end bearing (SKF 6203-2RS JEM) at 1797 rpm, healthy: the
/// 6203's geometry from [`bearing_kinematics::catalogue`] (8 balls of 6.746 mm on a
/// 28.50 mm pitch circle, contact angle 0, diametral clearance 10 µm, within ISO 5753
/// group N for a 17 mm bore, 3–18 µm), each ball's mass from the steel density
/// (1.26 g), Hertz contacts of steel (their stiffness from this geometry), and the
/// inner mass, supports, contact damping and 1 kN load of [`cwru_6205_builder`]: the
/// same motor's rotor, so the same chosen order of magnitude for the inner ring plus
/// the fan-end share of shaft and rotor (`docs/model.md`).
///
/// ```
/// let m = bearing_model::presets::cwru_6203().unwrap();
/// assert_eq!(m.n_balls(), 8);
/// ```
///
/// # Errors
/// Never in practice; see [`paper_table_i_builder`].
pub fn cwru_6203_builder() -> Result<ModelBuilder, ModelError> {
    let g = catalogue::lookup("6203-2RS JEM")?;
    let steel = Material::STEEL;
    cwru_6205_builder()?
        .with_geometry(g)?
        .with_ball_mass_kg(g.ball_mass_kg(steel.density_kg_m3()))?
        .with_contact(ContactStiffness::Hertz(steel))
}

/// The CWRU fan-end bearing at 1797 rpm, healthy.
///
/// # Errors
/// See [`cwru_6203_builder`].
pub fn cwru_6203() -> Result<BearingModel, ModelError> {
    cwru_6203_builder()?.build()
}

/// Builder for [`cwru_6205_builder`]'s bearing with `n_balls` steel balls of its 7.94 mm
/// on a 60 mm pitch circle (so that 2 … 20 balls fit), 10 µm diametral clearance, each
/// ball's mass from the steel density and Hertz contacts of steel (their stiffness from
/// this geometry); healthy.
///
/// ```
/// let m = bearing_model::presets::cwru_6205_with_n_balls_builder(15)?.build()?;
/// assert_eq!(m.n_balls(), 15);
/// # Ok::<(), bearing_model::ModelError>(())
/// ```
///
/// # Errors
/// [`ModelError::Parameter`] for a number of balls the geometry rejects (e.g. `0`, or
/// more than fit on the pitch circle).
pub fn cwru_6205_with_n_balls_builder(n_balls: usize) -> Result<ModelBuilder, ModelError> {
    let steel = Material::STEEL;
    let g = Geometry::new(n_balls, 7.94e-3, 60e-3)?.with_diametral_clearance_m(10e-6)?;
    cwru_6205_builder()?
        .with_geometry(g)?
        .with_ball_mass_kg(g.ball_mass_kg(steel.density_kg_m3()))?
        .with_contact(ContactStiffness::Hertz(steel))
}

/// The housing case of `docs/model.md` §14: a 5 kg pedestal on 2e8 N/m with 2e3 N·s/m
/// (≈ 1 kHz, ζ ≈ 3 %), carrying the first `n_resonances` of a 3 kHz (0.05 kg, ζ 3 %) and
/// an 8 kHz (0.01 kg, ζ 5 %) resonance; the sensor on the last body, vertical.
///
/// # Errors
/// [`ModelError::Parameter`] naming `n_resonances` if it exceeds 2.
pub fn example_housing(n_resonances: usize) -> Result<Housing, ModelError> {
    const RESONANCES: [(f64, f64, f64); 2] = [(0.05, 3000.0, 0.03), (0.01, 8000.0, 0.05)];
    if n_resonances > RESONANCES.len() {
        return Err(bearing_kinematics::ParameterError::new(
            "n_resonances",
            n_resonances as f64,
            "0, 1 or 2",
        )
        .into());
    }
    let mut h = Housing::new(5.0, 2e8, 2e3)?;
    for &(mass_kg, f_hz, zeta) in &RESONANCES[..n_resonances] {
        h = h.with_resonance(Resonance::new(mass_kg, f_hz, zeta)?)?;
    }
    Ok(h)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The presets' inputs are the values they have always been built from, to the last
    /// bit (the integration is sensitive to the last bit of its inputs): the 6205 of
    /// CWRU's specification in metres, 1797 rpm as `1797 · 2π / 60`, and the Table I
    /// geometry.
    #[test]
    fn preset_inputs_are_bit_identical_to_the_literals() {
        let bits = |v: f64| v.to_bits();
        let g = *cwru_6205().unwrap().geometry();
        assert_eq!(bits(g.ball_diameter_m()), bits(7.94e-3));
        assert_eq!(bits(g.pitch_diameter_m()), bits(39.04e-3));
        assert_eq!(bits(g.diametral_clearance_m()), bits(10e-6));
        assert_eq!((g.n_balls(), g.inner_groove_factor()), (9, 0.52));
        let p = *paper_table_i().unwrap().geometry();
        assert_eq!(bits(p.ball_diameter_m()), bits(7.83e-3));
        assert_eq!(bits(p.pitch_diameter_m()), bits(38.5e-3));
        assert_eq!(bits(p.diametral_clearance_m()), bits(100e-6));
        let w = cwru_6205().unwrap().shaft_speed_rad_s();
        assert_eq!(bits(w), bits(1797.0 * 2.0 * std::f64::consts::PI / 60.0));
    }

    /// The fan-end preset is the catalogue's 6203 with steel balls: its fault frequencies
    /// are CWRU's published multiples of the 6203 (BPFI 4.9469, BPFO 3.0530, FTF 0.3817,
    /// BSF 1.9940 × shaft, to the 1e-3 CWRU's rounded inch figures allow), its ball mass
    /// is `ρ π D³ / 6` of steel, and everything but the bearing is the 6205 preset's.
    #[test]
    fn cwru_6203_has_cwrus_fault_multiples_and_steel_balls() {
        let m = cwru_6203().unwrap();
        let g = *m.geometry();
        assert_eq!(g, catalogue::lookup("6203").unwrap());
        let f = g.fault_multiples();
        for (got, want, name) in [
            (f.bpfi, 4.9469, "BPFI"),
            (f.bpfo, 3.0530, "BPFO"),
            (f.ftf, 0.3817, "FTF"),
            (f.bsf, 1.9940, "BSF"),
        ] {
            assert!((got - want).abs() < 1e-3, "{name}: {got} vs CWRU's {want}");
        }
        let shaft_hz = 1797.0 / 60.0;
        assert!((m.bpfo_hz() / shaft_hz - 3.0530).abs() < 1e-3);
        let d = 6.746e-3;
        let mb = Material::STEEL.density_kg_m3() * std::f64::consts::PI * d * d * d / 6.0;
        assert!((m.ball_mass_kg() / mb - 1.0).abs() < 1e-12);
        let de = cwru_6205().unwrap();
        assert_eq!(m.inner_mass_kg(), de.inner_mass_kg());
        assert_eq!(m.load_n(), de.load_n());
        assert_eq!(m.shaft_speed_rad_s(), de.shaft_speed_rad_s());
    }
}
