#![forbid(unsafe_code)]
#![deny(missing_docs)]
//! # bearing-rig — test rigs and the measurement chain
//!
//! Test rigs: simulated records that a detector should not tell from a measurement.
//!
//! | module | what it holds |
//! |---|---|
//! | `cwru` | the `cwru_rig` preset ([`CwruRig`]): the CWRU drive end at 0 HP, 1797 rpm, 12 kHz, with its identified transmission path, noise and EDM-pit defects |
//! | [`fan_end`] | the fan end of the CWRU rig (`cwru_rig_fe`): the 6203's housing, resonances, noise, sensor and load, identified from the `FE` records |
//! | `channel` | the sensor channel of a simulated record from the `simulate` tools' options ([`ChannelOptions`], [`is_cwru_rig`], [`measure_g`]) |
//! | [`compare`] | the same figures of a simulated and a measured record ([`compare::RecordMetrics`]) |
//! | [`measurement`] | the measurement chain: sensor band limit, a healthy background recording, seeded noise at an SNR or density ([`measurement::MeasurementChain`]) |
//! | [`dynamics`] | the transmission path of a rig as one value a dataset can vary: housing mode, resonance chain (scalable), sensor direction and gain ([`RigDynamics`]) |
//! | `detectability` | detection rates of the diagnosis against the SNR ([`detection_rates`]) |
//! | [`identify`] | the identification of a rig from one healthy and one faulty record ([`identify::resonances`], [`identify::noise_density`]) |
//! | [`error`] | [`Error`] |

mod channel;
pub mod compare;
mod cwru;
mod detectability;
pub mod dynamics;
pub mod error;
pub mod fan_end;
pub mod identify;
pub mod measurement;
pub mod positions;

pub use channel::{
    is_cwru_rig, measure_g, preset_slip_percent, with_resonance_axes, with_sensor_direction,
    ChannelOptions,
};
pub use cwru::{
    cwru_housing, edm_fault, edm_pit, pit_position_deg, CwruRig, RigRecord, CWRU_DEPTH_M,
    CWRU_SIZES_IN, DIAMETRAL_CLEARANCE_UM, HOUSING_DAMPING_RATIO, HOUSING_FREQUENCY_HZ,
    HOUSING_MASS_KG, INCH_M, RESONANCES, RESONANCE_AXIS_DEG, RESONANCE_FREQUENCY_RATIO, RIG_LOAD_N,
    RIG_RPM, RIG_SAMPLE_RATE_HZ,
};
pub use detectability::{detection_rates, DetectionRow};
pub use dynamics::RigDynamics;
pub use error::Error;
pub use fan_end::RigEnd;
