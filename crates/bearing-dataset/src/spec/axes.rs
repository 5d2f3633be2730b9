//! The grid axes of a group in their fixed order, and the size of a group's grid.
//!
//! [`AXES`] lists the numeric fields (the last varies fastest), with the index of each
//! axis the other modules read; [`Group::params`] gives a group's fields in that order
//! and [`Group::records`] its record count, `repeats · Π len(axis)` over its grid axes.

use super::grammar::Group;
use super::param::Param;
#[cfg(doc)]
use bearing_rig::RigDynamics;
#[cfg(doc)]
use bearing_simulation::scenario::RotorForces;

/// The grid axes of a group, in their fixed order (the last varies fastest).
pub(super) const AXES: [&str; 28] = [
    "rpm",
    "load_n",
    "defect_deg",
    "defect_length_m",
    "defect_depth_m",
    "edge_radius_m",
    "slip_percent",
    "cwru_size_in",
    "noise_snr_db",
    "noise_density",
    "ball_axis_wander_deg",
    "background_offset",
    "roughness_um",
    "diametral_clearance_um",
    "unbalance_g_mm",
    "misalignment_n",
    "misalignment_4x_n",
    "mains_pull_n",
    "mains_hz",
    "housing_mass_kg",
    "housing_frequency_hz",
    "housing_damping_ratio",
    "resonance_frequency_scale",
    "resonance_damping_scale",
    "resonance_frequency_ratio",
    "resonance_axis_deg",
    "sensor_direction_deg",
    "sensor_gain",
];

/// Index of each axis in [`AXES`].
pub(super) const RPM: usize = 0;
pub(super) const LOAD: usize = 1;
pub(super) const DEFECT_DEG: usize = 2;
pub(super) const SLIP: usize = 6;
pub(super) const SIZE: usize = 7;
pub(super) const SNR: usize = 8;
pub(super) const DENSITY: usize = 9;
pub(super) const WANDER: usize = 10;
pub(super) const OFFSET: usize = 11;
pub(super) const ROUGHNESS: usize = 12;
pub(super) const CLEARANCE: usize = 13;
/// The rotor's fields, in [`RotorForces::NAMES`] order.
pub(super) const ROTOR_START: usize = 14;
/// The first of the transmission path's axes ([`RigDynamics`], in [`dynamics_fields`] order).
pub(super) const DYNAMICS_START: usize = 19;

/// The transmission path's fields of a `cwru_rig` group ([`RigDynamics`]), the order of
/// [`SensorSettings::dynamics`](crate::SensorSettings::dynamics) and the metadata
/// table's column names.
pub fn dynamics_fields() -> &'static [&'static str] {
    &AXES[DYNAMICS_START..]
}

/// Number of the transmission path's fields.
pub(super) const N_DYNAMICS: usize = AXES.len() - DYNAMICS_START;

impl Param {
    /// Number of grid points (1 unless a grid).
    pub(super) fn grid_len(&self) -> u64 {
        match self {
            Param::Grid(v) => v.len() as u64,
            _ => 1,
        }
    }
}

impl Group {
    /// The parameters in [`AXES`] order.
    pub(super) fn params(&self) -> [&Option<Param>; AXES.len()] {
        [
            &self.rpm,
            &self.load_n,
            &self.defect_deg,
            &self.defect_length_m,
            &self.defect_depth_m,
            &self.edge_radius_m,
            &self.slip_percent,
            &self.cwru_size_in,
            &self.noise_snr_db,
            &self.noise_density,
            &self.ball_axis_wander_deg,
            &self.background_offset,
            &self.roughness_um,
            &self.diametral_clearance_um,
            &self.unbalance_g_mm,
            &self.misalignment_n,
            &self.misalignment_4x_n,
            &self.mains_pull_n,
            &self.mains_hz,
            &self.housing_mass_kg,
            &self.housing_frequency_hz,
            &self.housing_damping_ratio,
            &self.resonance_frequency_scale,
            &self.resonance_damping_scale,
            &self.resonance_frequency_ratio,
            &self.resonance_axis_deg,
            &self.sensor_direction_deg,
            &self.sensor_gain,
        ]
    }

    pub(super) fn records(&self) -> Option<u64> {
        self.params()
            .iter()
            .flat_map(|p| p.as_ref())
            .try_fold(self.repeats, |n, p| n.checked_mul(p.grid_len()))
    }
}
