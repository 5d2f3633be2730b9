//! Named parameter sets, each value with its source or the reason it was chosen
//! (the full table with reasons is in `docs/model.md`).
//!
//! * [`paper_table_i`]: Table I of the source paper with its corrections: raceway radii
//!   from the pitch and ball diameters (the printed 12.5 / 26 mm are bore and outside
//!   radii), linear contacts `K_i = K_o = 1e4 N/m` (n = 1) as the paper uses, the paper's
//!   `C_r = 50 µm` read as the radial gap per ball line (`P_d = 100 µm`), and the values the
//!   paper omits chosen: `c_b = 1 N·s/m`, `C_s = 10 N·s/m`, `W = 60 N`, 1797 rpm.
//! * [`cwru_6205`]: the CWRU drive-end SKF 6205-2RS at 1797 rpm with Hertz contacts.
//!
//! Both come without a defect; add one with [`crate::ModelBuilder::defect`], e.g.
//! [`paper_defect`] (Table I: a_d = 4 mm, h_d = 0.4 mm, r_d = 0.5 mm).
//!
//! ```
//! let m = bearing_model::presets::cwru_6205().unwrap();
//! assert!((m.bpfo() - 107.36).abs() < 0.01);
//! ```

use crate::contact::{ContactLaw, Material};
use crate::defect::{Defect, EdgeRadius};
use crate::error::ModelError;
use crate::geometry::Geometry;
use crate::model::{BearingModel, ContactStiffness, ModelBuilder};

/// Builder for the paper's Table I bearing (corrected), healthy.
///
/// # Errors
/// Never in practice (the values are valid); the `Result` comes from the validating builder.
pub fn paper_table_i_builder() -> Result<ModelBuilder, ModelError> {
    // D = 2 R_b = 7.83 mm, d_m = 38.5 mm, z = 9; P_d = 2 C_r = 100 µm; f = 0.52 (typical
    // deep-groove conformity, unused with explicit linear springs).
    let g = Geometry::new(7.83e-3, 38.5e-3, 9, 0.0, 100e-6, 0.52, 0.52)?;
    Ok(BearingModel::builder()
        .geometry(g)
        .inner_mass(0.15)
        .ball_mass(0.008)
        .contact(ContactStiffness::Explicit {
            law: ContactLaw::Linear,
            inner: 1e4,
            outer: 1e4,
        })
        .contact_damping(1.0)
        .support_stiffness(1e5)
        .support_damping(10.0)
        .load(60.0)
        .shaft_speed_rpm(1797.0))
}

/// The paper's Table I bearing (corrected), healthy.
///
/// # Errors
/// See [`paper_table_i_builder`].
pub fn paper_table_i() -> Result<BearingModel, ModelError> {
    paper_table_i_builder()?.build()
}

/// The paper's Table I defect (a_d = 4 mm, h_d = 0.4 mm, r_d = 0.5 mm, edge-radius profile)
/// on the outer race at `position` (rad) for balls of radius `ball_radius` (m).
///
/// # Errors
/// [`ModelError::InvalidParameter`] for a non-finite position or an invalid ball radius.
pub fn paper_defect(position: f64, ball_radius: f64) -> Result<Defect, ModelError> {
    Defect::outer(
        position,
        EdgeRadius::new(4e-3, 0.4e-3, 0.5e-3, ball_radius)?,
    )
}

/// Builder for the CWRU drive-end bearing (SKF 6205-2RS JEM) at 1797 rpm, healthy.
///
/// # Errors
/// Never in practice; see [`paper_table_i_builder`].
pub fn cwru_6205_builder() -> Result<ModelBuilder, ModelError> {
    // CWRU: D = 7.94 mm, d_m = 39.04 mm, 9 balls, α = 0. f_i = f_o = 0.52 (issue's
    // reference), P_d = 10 µm (within ISO 5753 group N for a 25 mm bore, 5-20 µm).
    let g = Geometry::new(7.94e-3, 39.04e-3, 9, 0.0, 10e-6, 0.52, 0.52)?;
    let steel = Material::STEEL;
    Ok(BearingModel::builder()
        .geometry(g)
        .ball_mass(g.ball_mass(steel.density)) // 2.05 g
        .inner_mass(1.0) // inner ring + drive-end share of the rotor (chosen, see docs)
        .contact(ContactStiffness::Hertz(steel))
        .contact_damping(50.0)
        .support_stiffness(1e6)
        .support_damping(300.0)
        .load(1000.0)
        .shaft_speed_rpm(1797.0))
}

/// The CWRU drive-end bearing at 1797 rpm, healthy.
///
/// # Errors
/// See [`cwru_6205_builder`].
pub fn cwru_6205() -> Result<BearingModel, ModelError> {
    cwru_6205_builder()?.build()
}
