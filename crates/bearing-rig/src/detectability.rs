//! Detection rates of the project's diagnosis on simulated `cwru_rig` records against
//! the signal-to-noise ratio.
//!
//! For each fault (outer race at 6:00, inner race, ball), size and seed `0..seeds`, the
//! noise-free sensor response `s` is simulated with the rig's random slip drawn from the
//! seed (without slip the model is deterministic and the response is simulated **once**
//! per fault, shared by every seed). Each record is then `y = s + σ g`
//! ([`crate::measurement`], SNR relative to `RMS(s)`, the noise drawn from the same
//! seed), diagnosed by [`diagnostics::diagnosis::diagnose`] with its default settings at
//! the nominal 1797 rpm, and counted as **correct** (verdict = the fault), **wrong
//! fault** (another fault named) or **missed** (`none`). Responses and records are
//! computed in parallel ([`crate::sweep::par_map`]); each is a pure function of (fault,
//! size, SNR, seed), so the counts do not depend on the number of threads.

use diagnostics::diagnosis::{DiagnosisConfig, Verdict};

use super::cwru::{sensor_channel, CwruRig, RIG_RPM, RIG_SAMPLE_RATE_HZ};
use crate::compare::expected_kind;
use crate::measurement::NoiseLevel;
use crate::Error;
use bearing_model::Fault;
use bearing_report::labels::{cwru_drive_end, diagnose_signal};
use bearing_simulation::sweep::par_map;

/// One cell of the detection-rate table.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct DetectionRow {
    /// `outer`, `inner` or `ball`.
    pub fault: &'static str,
    /// Defect width, inches.
    pub size_in: f64,
    /// SNR, dB relative to the response's RMS.
    pub snr_db: f64,
    /// Records diagnosed.
    pub records: usize,
    /// Fraction diagnosed as the simulated fault.
    pub correct: f64,
    /// Fraction given another fault.
    pub wrong_fault: f64,
    /// Fraction diagnosed `none`.
    pub missed: f64,
}

/// The detection-rate table: every fault of `faults` (each with its width in inches, as
/// the table gives it: e.g. [`crate::edm_fault`]'s `size_in`) at every SNR of `snrs_db`
/// with seeds `0..seeds` (module docs), rows in the order fault, SNR.
///
/// # Errors
/// [`Error::Parameter`] (`seeds`) for zero seeds; the simulation's, the chain's
/// and the diagnosis' errors.
pub fn detection_rates(
    rig: &CwruRig,
    faults: &[(Fault, f64)],
    snrs_db: &[f64],
    seeds: u64,
) -> Result<Vec<DetectionRow>, Error> {
    if seeds == 0 {
        return Err(bearing_kinematics::ParameterError::new(
            "seeds",
            0.0,
            "at least one seed per SNR",
        )
        .into());
    }
    let levels = snrs_db
        .iter()
        .map(|&db| NoiseLevel::snr_db(db))
        .collect::<Result<Vec<_>, _>>()?;
    let geometry = cwru_drive_end()?;
    let config = DiagnosisConfig::default();
    // the simulated part: once per fault without slip, else once per fault and seed
    let slip_seeds = if rig.slip_percent() > 0.0 { seeds } else { 1 };
    let runs: Vec<(usize, u64)> = (0..faults.len())
        .flat_map(|f| (0..slip_seeds).map(move |s| (f, s)))
        .collect();
    let responses = par_map(&runs, |&(f, seed)| -> Result<Vec<f64>, Error> {
        let r = rig.clone().with_fault(faults[f].0).with_slip_seed(seed);
        let (signal, from) = r.response()?;
        Ok(sensor_channel(&signal, from).to_vec())
    })
    .into_iter()
    .collect::<Result<Vec<_>, _>>()?;
    let response =
        |f: usize, seed: u64| &responses[f * slip_seeds as usize + (seed % slip_seeds) as usize];
    let jobs: Vec<(usize, usize, u64)> = (0..faults.len())
        .flat_map(|f| (0..levels.len()).flat_map(move |l| (0..seeds).map(move |s| (f, l, s))))
        .collect();
    let verdicts = par_map(&jobs, |&(f, l, seed)| -> Result<Verdict, Error> {
        let r = rig.clone().with_noise(Some(levels[l])).with_seed(seed);
        let (x, _) = r.measure(response(f, seed))?;
        Ok(diagnose_signal(&x, RIG_SAMPLE_RATE_HZ, RIG_RPM, &geometry, &config)?.verdict)
    })
    .into_iter()
    .collect::<Result<Vec<_>, _>>()?;
    let mut rows = Vec::new();
    let per = seeds as usize;
    for (fi, (fault, size_in)) in faults.iter().enumerate() {
        let want = Verdict::from(expected_kind(fault.race()));
        for (li, &snr_db) in snrs_db.iter().enumerate() {
            let start = (fi * levels.len() + li) * per;
            let v = &verdicts[start..start + per];
            let frac = |p: &dyn Fn(&Verdict) -> bool| {
                v.iter().filter(|x| p(x)).count() as f64 / per as f64
            };
            rows.push(DetectionRow {
                fault: fault.race().label(),
                size_in: *size_in,
                snr_db,
                records: per,
                correct: frac(&|x| *x == want),
                wrong_fault: frac(&|x| *x != want && *x != Verdict::None),
                missed: frac(&|x| *x == Verdict::None && want != Verdict::None),
            });
        }
    }
    Ok(rows)
}
