//! The outer-race pit at three clock positions, 6:00, 3:00 and 12:00: the figures that
//! identify the drive end's operating clearance and the coupling of its housing
//! (`docs/identification.md`, step 8; `identify_rig --clearance`, `--coupling`).
//!
//! A pit at 6:00 (270°) and one at 12:00 (90°) both push the ring vertically, so their
//! ratio on the vertical sensor does not depend on how the housing couples its horizontal
//! and vertical motions; it depends on how strongly the ball meets each pit, which the
//! load zone sets, and the load zone follows the operating clearance `P_d`. A pit at 3:00
//! (0°) pushes the ring horizontally; the vertical sensor sees it only through the
//! housing's coupling. So:
//!
//! 1. `P_d` from the 12:00/6:00 ratio of the BPFO line, with isotropic links
//!    ([`clearance_at_ratio`] on a scan of `P_d`);
//! 2. the links' principal axes `(ρ, φ)` at that `P_d` from the 3:00 record against the
//!    6:00 one: the least sum of squared log ratios ([`coupling_misfit`]) of the 3:00/6:00
//!    line ratio and of the 6:00 RMS (which keeps the housing mass's calibration of
//!    step 4), over `ρ ≥ 1`: none of the three records has power below 2.4 kHz, where
//!    links softer across their axis (`ρ < 0.93`) would put the chain's transverse modes.
//!    The 3:00 record's RMS is then a prediction.
//!
//! The line is the position study's (`bearing_simulation::analysis::position_analysis`,
//! the envelope amplitude at BPFO in the band `[4 BPFO, 0.45 fs]`, g), as
//! `sim_vs_measured` measures it; a measured record's RMS is taken with the healthy
//! record's level removed in quadrature, `√(RMS² − RMS_h²)`, as step 4 does, since the
//! simulations it is compared with are noise-free.

use bearing_model::Race;
use bearing_report::labels::cwru_drive_end;
use bearing_simulation::analysis::position_analysis;
use diagnostics::frequencies::{FaultFrequencies, Line};

use crate::{edm_fault, CwruRig, Error};

/// The clock positions of the pit, degrees: 6:00, 3:00, 12:00.
pub const POSITIONS_DEG: [f64; 3] = [270.0, 0.0, 90.0];

/// The pit width of the position records, inches (CWRU's `OR_at3_7`, `OR_at6_7`,
/// `OR_at12_7`).
pub const POSITION_PIT_IN: f64 = 0.007;

/// The figures of one record of the pit at a clock position.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct PositionFigures {
    /// The position study's BPFO line, g.
    pub line_g: f64,
    /// The RMS, g (a measured record's with the healthy level removed).
    pub rms_g: f64,
}

impl PositionFigures {
    /// The figures of record `x` (g) at `fs` Hz from a shaft at `rpm` (the drive end's
    /// 6205), its RMS with `background_rms_g` removed in quadrature (0 for a noise-free
    /// simulation).
    ///
    /// # Errors
    /// The analysis' errors (a record too short, non-finite samples).
    pub fn of(x: &[f64], fs: f64, rpm: f64, background_rms_g: f64) -> Result<Self, Error> {
        let f = cwru_drive_end()?.fault_frequencies_hz(rpm / 60.0)?;
        let line_g = bpfo_line_g(x, fs, &f)?.unwrap_or(0.0);
        let rms = (x.iter().map(|v| v * v).sum::<f64>() / x.len().max(1) as f64).sqrt();
        let rms_g = (rms * rms - background_rms_g * background_rms_g)
            .max(0.0)
            .sqrt();
        Ok(Self { line_g, rms_g })
    }
}

/// The position study's BPFO line of record `x` (g) at `fs` Hz with the fault
/// frequencies `f`: the envelope amplitude at BPFO in the band `[4 BPFO, 0.45 fs]`
/// (`bearing_simulation::analysis::position_analysis`), g; `None` if the line is not
/// found.
///
/// # Errors
/// The analysis' errors (a record too short, non-finite samples).
pub fn bpfo_line_g(x: &[f64], fs: f64, f: &FaultFrequencies) -> Result<Option<f64>, Error> {
    Ok(position_analysis(x, fs, f)?
        .line(Line::Bpfo)
        .map(|l| l.amplitude))
}

/// The noise-free records of `rig` (its settings, clearance and transmission path) with
/// the [`POSITION_PIT_IN`] pit at each of [`POSITIONS_DEG`], measured by
/// [`PositionFigures::of`].
///
/// # Errors
/// The rig's and the analysis' errors.
pub fn simulate_positions(rig: &CwruRig) -> Result<[PositionFigures; 3], Error> {
    let figures = bearing_simulation::sweep::par_map(&POSITIONS_DEG, |&deg| {
        let r = rig
            .clone()
            .with_noise(None)
            .with_fault(edm_fault(Race::Outer, deg, POSITION_PIT_IN)?)
            .simulate()?;
        PositionFigures::of(&r.sensor_g, r.sample_rate_hz, rig.shaft_rpm(), 0.0)
    });
    let mut out = [PositionFigures {
        line_g: 0.0,
        rms_g: 0.0,
    }; 3];
    for (o, f) in out.iter_mut().zip(figures) {
        *o = f?;
    }
    Ok(out)
}

/// The 12:00/6:00 ratio of the BPFO line of figures in [`POSITIONS_DEG`] order.
pub fn twelve_over_six(f: &[PositionFigures; 3]) -> f64 {
    f[2].line_g / f[0].line_g
}

/// The operating clearance at which a scan `(P_d, 12:00/6:00 ratio)`, ordered from the
/// loosest to the tightest clearance, first reaches `measured`: linear interpolation in
/// the first bracket that holds it. `None` if no bracket does.
pub fn clearance_at_ratio(scan: &[(f64, f64)], measured: f64) -> Option<f64> {
    scan.windows(2).find_map(|w| {
        let ((p0, r0), (p1, r1)) = (w[0], w[1]);
        let holds = (r0 - measured) * (r1 - measured) <= 0.0 && r0 != r1;
        holds.then(|| p0 + (measured - r0) * (p1 - p0) / (r1 - r0))
    })
}

/// How far simulated figures lie from measured ones, both in [`POSITIONS_DEG`] order:
/// the sum of the squared natural logs of the ratios simulated/measured of the 3:00/6:00
/// line ratio and of the 6:00 RMS (module docs).
pub fn coupling_misfit(sim: &[PositionFigures; 3], measured: &[PositionFigures; 3]) -> f64 {
    let figures = |f: &[PositionFigures; 3]| [f[1].line_g / f[0].line_g, f[0].rms_g];
    figures(sim)
        .iter()
        .zip(figures(measured))
        .map(|(s, m)| (s / m).ln().powi(2))
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_first_bracket_holding_the_ratio_is_interpolated() {
        let scan = [
            (10.0, 0.14),
            (0.0, 0.16),
            (-1.0, 0.06),
            (-2.0, 0.1),
            (-3.0, 0.5),
        ];
        // 0.15 lies first between 10 and 0 µm
        assert!((clearance_at_ratio(&scan, 0.15).unwrap() - 5.0).abs() < 1e-12);
        // 0.3 only between −2 and −3 µm: halfway
        assert!((clearance_at_ratio(&scan, 0.3).unwrap() + 2.5).abs() < 1e-12);
        assert_eq!(clearance_at_ratio(&scan, 0.9), None);
        assert_eq!(clearance_at_ratio(&[(1.0, 0.2)], 0.2), None);
    }

    #[test]
    fn the_misfit_is_zero_at_the_measured_figures_and_grows_away() {
        let f = |l6, l3, r6, r3| {
            [
                PositionFigures {
                    line_g: l6,
                    rms_g: r6,
                },
                PositionFigures {
                    line_g: l3,
                    rms_g: r3,
                },
                PositionFigures {
                    line_g: 0.1,
                    rms_g: 0.2,
                },
            ]
        };
        let m = f(0.6, 0.4, 0.66, 0.75);
        assert_eq!(coupling_misfit(&m, &m), 0.0);
        // the 3:00 line doubled: ln 2 squared
        let d = coupling_misfit(&f(0.6, 0.8, 0.66, 0.75), &m);
        assert!((d - 2f64.ln().powi(2)).abs() < 1e-12);
        // every figure scaled by the same factor: only the 6:00 RMS moves
        let s = coupling_misfit(&f(1.2, 0.8, 1.32, 1.5), &m);
        assert!((s - 2f64.ln().powi(2)).abs() < 1e-12);
        // the 3:00 RMS is a prediction, not fitted
        assert_eq!(coupling_misfit(&f(0.6, 0.4, 0.66, 0.1), &m), 0.0);
    }
}
