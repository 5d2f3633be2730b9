//! The envelope order spectrum of an order-tracked record (one given a shaft angle,
//! [`super::Recording::with_shaft_angle`]), drawn in place of the envelope spectrum:
//! the signal band-passed to the chosen band (the diagnosis's zero-phase Butterworth),
//! its envelope `|a|` or squared envelope `|a|²` (the diagnosis's flavour) in time,
//! resampled to equal steps of shaft angle and transformed over orders
//! ([`diagnostics::order::OrderPlanner`]). A line at order `o` repeats `o` times per
//! revolution whatever the speed, so the fault lines stay sharp on a run-up. The
//! markers are the fault frequencies as orders, `f / f_r` (`f_r`, FTF, and the
//! verdict's family — outer race when there is no verdict — with 5 harmonics), up to
//! 5 × the highest of BPFO, BPFI and BSF.

use diagnostics::demodulation::EnvelopeKind;
use diagnostics::frequencies::{FaultFrequencies, FaultKind};
use diagnostics::order::{OrderPlanner, ShaftAngle};
use diagnostics::spectrum::{SpectrumPlanner, Window};

use super::figures::{squared, verdict_family, verdict_text};
use super::record::DiagnosedRecord;
use crate::plot::{self, Panel};
use crate::Error;

/// Harmonics of the family marked.
const HARMONICS: usize = 5;

/// The fault frequencies of `f` as orders of its shaft frequency.
fn as_orders(f: &FaultFrequencies) -> FaultFrequencies {
    let r = f.shaft;
    FaultFrequencies {
        shaft: 1.0,
        ftf: f.ftf / r,
        bpfo: f.bpfo / r,
        bpfi: f.bpfi / r,
        bsf: f.bsf / r,
        two_bsf: f.two_bsf / r,
    }
}

/// Draws the envelope order spectrum of `r` tracked by `angle`.
pub(super) fn figure(r: &DiagnosedRecord, angle: &ShaftAngle) -> Result<String, Error> {
    let rec = r.recording();
    let d = r.diagnosis();
    let cfg = r.config();
    let filtered = cfg
        .demodulation()
        .apply(
            &mut SpectrumPlanner::new(),
            rec.samples(),
            rec.sample_rate_hz(),
            &d.band,
        )?
        .filtered;
    let mut planner = OrderPlanner::new();
    let window = Window::Rectangular;
    let (spectrum, quantity, unit) = match cfg.envelope() {
        EnvelopeKind::Squared => (
            planner.squared_envelope_order_spectrum(&filtered, angle, window)?,
            "squared envelope order spectrum",
            squared(rec.unit()),
        ),
        EnvelopeKind::Envelope => (
            planner.envelope_order_spectrum(&filtered, angle, window)?,
            "envelope order spectrum",
            rec.unit().to_owned(),
        ),
    };
    let orders = as_orders(&d.fault_frequencies);
    let top = 5.0 * orders.bpfo.max(orders.bpfi).max(orders.bsf);
    let n = ((top / spectrum.order_step()).ceil() as usize + 1).min(spectrum.values().len());
    let x: Vec<f64> = (0..n).map(|k| spectrum.order(k)).collect();
    let family = verdict_family(d.verdict).unwrap_or(FaultKind::Outer);
    let panel = Panel {
        title: format!(
            "band {:.0}–{:.0} Hz, order-tracked; verdict {}",
            d.band.low_hz,
            d.band.high_hz,
            verdict_text(d.verdict, d.grade)
        ),
        x: &x,
        y: &spectrum.values()[..n],
        markers: plot::fault_markers(&orders, family, HARMONICS),
    };
    plot::order_panels(rec.name(), quantity, &unit, &[panel])
}
