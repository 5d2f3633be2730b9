//! The diagnosis over shaft orders ([`diagnose_in_orders`]): for a record whose speed
//! varies (a run-up, a coast-down, a fluctuating drive), with its shaft angle known
//! from an angle array, a tacho or a speed profile ([`ShaftAngle`]).
//!
//! A fault line is a fixed multiple of the shaft speed (BPFO = 3.5848 f_r on a 6205),
//! so over a ±20 % ramp it smears over 40 % of its frequency in an envelope spectrum
//! and no comb stands out. Over orders it stays one line. The steps are those of
//! [`super::diagnose`], with three changes:
//!
//! * the band-pass and the (squared) envelope are taken **in time** (the resonance the
//!   kurtogram finds is fixed in Hz), then the envelope is **resampled to the shaft
//!   angle** and its spectrum taken over orders
//!   ([`crate::demodulation::Demodulation::apply_in_orders`]), with
//!   `R = `[`samples_per_rev_for`]`(top, speed)` samples per revolution, `top` the
//!   highest order the families look at, so that every searched order passes the
//!   anti-alias filter at the slowest speed;
//! * the fault frequencies are **orders** (`FaultFrequencies` at `shaft = 1`), and the
//!   shaft harmonics discounted are the integer orders; no speed is estimated (the
//!   angle gives it) and [`super::Diagnosis::speed`] holds the record's mean speed;
//! * mains multiples are not looked for: they are fixed in Hz and spread over orders.
//!
//! The kurtogram's width floor is taken at the fastest speed (the widest comb).

use crate::error::{check_signal, Result};
use crate::frequencies::Geometry;
use crate::order::{samples_per_rev_for, OrderPlanner, ShaftAngle};

use super::{Diagnosis, DiagnosisConfig, DiagnosisSpeed, Front};

/// Where the spectrum of a [`Diagnosis`] lives.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum Domain {
    /// Over frequency, Hz ([`super::diagnose`]).
    #[default]
    Time,
    /// Over shaft orders ([`diagnose_in_orders`]).
    Orders {
        /// Samples per revolution of the resampled envelope.
        samples_per_rev: usize,
    },
}

impl Domain {
    /// The unit of the spectrum's axis and of every line: `Hz` or `orders`.
    pub fn unit(self) -> &'static str {
        match self {
            Domain::Time => "Hz",
            Domain::Orders { .. } => "orders",
        }
    }
}

/// Diagnoses signal `x` (any acceleration unit) sampled at `angle.fs()` Hz over shaft
/// orders, the shaft angle of every sample given by `angle` (module docs).
///
/// # Errors
/// As [`super::diagnose`], and those of [`ShaftAngle::speed_range_hz`],
/// [`samples_per_rev_for`] and [`OrderPlanner::resample_into`] (an angle array of
/// another length than `x` is [`crate::DiagnosticsError::LengthMismatch`]).
pub fn diagnose_in_orders(
    x: &[f64],
    angle: &ShaftAngle,
    geometry: &Geometry,
    config: &DiagnosisConfig,
) -> Result<Diagnosis> {
    check_signal("x", x)?;
    let fs = angle.fs();
    let speed = angle.speed_range_hz(x.len())?;
    let given = geometry.fault_frequencies_hz(speed.max_hz)?;
    let rate = Front::working_rate(x, fs, &given, config, false)?;
    let mut front = Front::compute(x, x, &rate, &given, config)?;
    let orders = geometry.fault_frequencies_hz(1.0)?;
    let samples_per_rev = samples_per_rev_for(config.search_top_hz(&orders), &speed)?;
    let mut planner = OrderPlanner::new().with_samples_per_rev(samples_per_rev)?;
    let demodulation = config.demodulation();
    let mut demodulated =
        demodulation.apply_in_orders(&mut planner, front.signal(x), angle, &front.band)?;
    // The discrete lines are those of the record in Hz (step 2 of the module docs of
    // [`super`]): the decision is taken on the time signal, as in [`super::diagnose`].
    if front.remove_band_tones(x, &demodulated.filtered, &given, config)? {
        demodulated =
            demodulation.apply_in_orders(&mut planner, front.signal(x), angle, &front.band)?;
    }
    let speed = DiagnosisSpeed {
        given_shaft_hz: speed.mean_hz,
        shaft_hz: speed.mean_hz,
        estimate: None,
        spectrum: None,
    };
    front.assess(
        demodulated,
        orders,
        speed,
        Domain::Orders { samples_per_rev },
        config,
    )
}
