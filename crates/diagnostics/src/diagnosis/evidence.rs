//! Evidence of each fault family in the envelope spectrum (step 5 of the module
//! docs of [`super`]), measured with [`crate::lines`] and [`crate::background`], with
//! the known deterministic lines of [`crate::discount`] masked; each line's frequency
//! estimated between the bins ([`crate::lines::sub_bin_hz`]).

use crate::background::{local_median, BackgroundWindow};
use crate::discount::{DeterministicLines, Discount};
use crate::error::Result;
use crate::frequencies::{FaultFrequencies, FaultKind, Line, LineKey};
use crate::lines::{
    comb_candidates, comb_fundamental_masked, harmonic_tolerance_bins, level_db, peak_near,
    peak_near_where, sub_bin_hz, Peak,
};
use crate::peak::LineEstimator;
use crate::significance::{line_tail, ratio_sq_for_tail, FamilySearch};
use crate::spectrum::Spectrum;

use super::{DiagnosisConfig, Grade, Support};

/// The test of one line of the envelope spectrum against its background: what a
/// harmonic ([`HarmonicEvidence`]) and a sideband ([`SidebandEvidence`]) share. Held
/// by both as their `line`; in serde its fields sit at the level of the holder
/// (flattened), so the keys are those of the holder.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct LineTest {
    /// Frequency of the line found, Hz: between the bins, by the interpolated peak of
    /// [`crate::peak`] at the peak's bin (the bin's frequency if it is not a local
    /// maximum).
    pub frequency_hz: f64,
    /// Peak amplitude (units of the envelope spectrum): the value of the peak's bin.
    pub amplitude: f64,
    /// `20 log10(amplitude / background)`: over the local median background of the
    /// line (a sideband: of its harmonic).
    pub level_db: f64,
    /// The line's detection threshold, dB: the level whose noise tail is the family's
    /// per-bin `p*` at `alpha` ([`crate::significance`]).
    #[cfg_attr(feature = "serde", serde(default))]
    pub threshold_db: f64,
    /// Probability that one bin of Gaussian noise stands this high over a median of
    /// as many bins as this line's background ([`crate::significance::line_tail`]).
    #[cfg_attr(feature = "serde", serde(default = "one"))]
    pub tail: f64,
    /// `level_db >= threshold_db`.
    pub detected: bool,
    /// The peak is a known deterministic line (shaft harmonic, mains multiple): not
    /// counted ([`crate::discount`]).
    #[cfg_attr(feature = "serde", serde(default))]
    pub discounted: Option<Discount>,
}

impl LineTest {
    /// Detected and not discounted: the line stands, as far as its own test goes (a
    /// harmonic is counted if, besides, it is not shared:
    /// [`HarmonicEvidence::counted`]).
    pub fn stands(&self) -> bool {
        self.detected && self.discounted.is_none()
    }

    /// The test of `peak` over `background`.
    fn of(peak: Peak, background: Background, discounted: Option<Discount>) -> Self {
        let level_db = level_db(peak.amplitude, background.median);
        LineTest {
            frequency_hz: peak.frequency_hz,
            amplitude: peak.amplitude,
            level_db,
            threshold_db: background.threshold_db,
            tail: background.tail(level_db),
            detected: level_db >= background.threshold_db,
            discounted,
        }
    }
}

/// One harmonic of a fault family (or the cage line of the ball family) in the
/// envelope spectrum.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct HarmonicEvidence {
    /// Harmonic number (1 = fundamental).
    pub order: usize,
    /// The line's test (its keys at this level in serde).
    #[cfg_attr(feature = "serde", serde(flatten))]
    pub line: LineTest,
    /// Local median background.
    pub background: f64,
    /// Another family with a harmonic in an overlapping search band and a stronger
    /// principal line: the line is attributed to it and not counted here.
    pub shared_with: Option<FaultKind>,
}

impl HarmonicEvidence {
    /// Detected, not shared with another family and not discounted: evidence of this
    /// family.
    pub fn counted(&self) -> bool {
        self.line.stands() && self.shared_with.is_none()
    }
}

/// One sideband around a harmonic.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct SidebandEvidence {
    /// Harmonic it surrounds.
    pub harmonic: usize,
    /// Offset in spacings (−1 = one spacing below).
    pub offset: i32,
    /// The line's test, over the background of the harmonic (its keys at this level
    /// in serde).
    #[cfg_attr(feature = "serde", serde(flatten))]
    pub line: LineTest,
}

/// Evidence for one fault family.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct FaultEvidence {
    /// Fault family.
    pub kind: FaultKind,
    /// Nominal fundamental in Hz (from geometry and shaft speed).
    pub nominal_hz: f64,
    /// Fundamental estimated by the harmonic comb, Hz.
    pub estimated_hz: f64,
    /// Harmonics (those below the top of the spectrum).
    pub harmonics: Vec<HarmonicEvidence>,
    /// Sidebands (inner: shaft; ball: FTF; none for outer).
    pub sidebands: Vec<SidebandEvidence>,
    /// Ball family only: the cage line FTF (scaled like the comb), the cage-rate
    /// modulation of a ball fault seen on its own (Randall & Antoni 2011).
    #[cfg_attr(feature = "serde", serde(default))]
    pub cage: Option<HarmonicEvidence>,
    /// Number of counted harmonics ([`HarmonicEvidence::counted`]).
    pub detected_harmonics: usize,
    /// Number of counted sidebands: detected, not discounted, around a counted
    /// harmonic.
    pub detected_sidebands: usize,
    /// Sum of the levels (dB) of the counted harmonics.
    pub score_db: f64,
    /// Grade of this family alone.
    pub grade: Grade,
    /// What the grade rests on.
    #[cfg_attr(feature = "serde", serde(default))]
    pub support: Support,
    /// The size of the family's search, which sets its thresholds
    /// ([`crate::significance`]).
    #[cfg_attr(feature = "serde", serde(default))]
    pub search: FamilySearch,
    /// Per-bin noise tail `p*` of every line's threshold: `F(p*) = alpha`.
    #[cfg_attr(feature = "serde", serde(default))]
    pub bin_alpha: f64,
    /// The family's p-value against stationary Gaussian noise: `F` of the tail of the
    /// weakest line its best corroboration needs (1 if it has none); the family is
    /// corroborated at `alpha` exactly when `p_value <= alpha`.
    #[cfg_attr(feature = "serde", serde(default = "one"))]
    pub p_value: f64,
}

#[cfg(feature = "serde")]
fn one() -> f64 {
    1.0
}

impl FaultEvidence {
    /// The family's key line of harmonic `h` (`BPFO`, `2×BPFI`, `3×BSF`).
    pub fn key(&self, h: usize) -> Option<LineKey> {
        LineKey::new(self.kind.line(), h).ok()
    }

    /// The harmonics that may be the principal line: the fundamental, and for the ball
    /// family also 2×BSF (a ball defect strikes both races, so 2×BSF is often the
    /// stronger; Randall & Antoni 2011).
    pub fn principal_candidates(&self) -> impl Iterator<Item = &HarmonicEvidence> {
        let orders = match self.kind {
            FaultKind::Ball => 2,
            FaultKind::Outer | FaultKind::Inner => 1,
        };
        self.harmonics.iter().filter(move |h| h.order <= orders)
    }

    /// The principal line: the strongest counted candidate
    /// ([`FaultEvidence::principal_candidates`]), if one is counted.
    pub fn principal(&self) -> Option<&HarmonicEvidence> {
        self.principal_candidates()
            .filter(|h| h.counted())
            .max_by(|a, b| a.line.level_db.total_cmp(&b.line.level_db))
    }

    /// Lines of the family's modulation that are counted: sidebands around counted
    /// harmonics, and the cage line.
    pub fn counted_modulation(&self) -> usize {
        let cage = self.cage.is_some_and(|c| c.line.stands());
        self.detected_sidebands + usize::from(cage)
    }
}

/// Measures one family: backgrounds at `h f0`, the comb estimate `f̂` blind to the
/// deterministic `lines`, then the harmonics at `h f̂`, their sidebands and (ball) the
/// cage line (ungraded: [`Grade::NotDiagnosable`]).
pub(super) fn family_evidence(
    s: &Spectrum,
    kind: FaultKind,
    freqs: &FaultFrequencies,
    lines: &DeterministicLines,
    cfg: &DiagnosisConfig,
) -> Result<FaultEvidence> {
    let f0 = kind.fundamental(freqs);
    let top = s.frequency(s.len() - 1);
    let window = BackgroundWindow::default();
    let half = window.half_width_hz(f0, s.frequency_step_hz);
    // Harmonics whose background window fits in the spectrum, with their background.
    let teeth: Vec<(usize, f64)> = (1..=cfg.harmonics())
        .filter(|&h| h as f64 * f0 * (1.0 + cfg.slip()) + half <= top)
        .map(|h| (h, local_median(s, h as f64 * f0, half)))
        .collect();
    let bins_of = |centre: f64, half: f64| s.bin_range(centre - half, centre + half).len();
    let search = family_search(s, kind, freqs, &teeth, cfg);
    let bin_alpha = search.bin_tail_for(cfg.alpha());
    let mut thresholds: Vec<(usize, f64)> = Vec::new();
    let mut threshold_for = |n: usize| -> Result<f64> {
        if let Some(&(_, t)) = thresholds.iter().find(|(m, _)| *m == n) {
            return Ok(t);
        }
        let t = 10.0 * ratio_sq_for_tail(bin_alpha, n)?.log10();
        thresholds.push((n, t));
        Ok(t)
    };
    let estimated_hz = comb_fundamental_masked(s, f0, cfg.slip(), &teeth, lines)?;
    let scale = estimated_hz / f0;
    let spacing = kind.sideband_spacing(freqs).map(|sb| sb * scale);
    let estimator = LineEstimator::new(cfg.demodulation().window());
    let line = |f: (f64, f64), h: usize, b: Background| {
        let (mut peak, discounted) = measure(s, lines, f, h, b, cfg);
        peak.frequency_hz = sub_bin_hz(&estimator, s, peak.bin);
        (peak, discounted)
    };
    let mut harmonics = Vec::new();
    let mut sidebands = Vec::new();
    for &(h, median) in &teeth {
        let n = bins_of(h as f64 * f0, half);
        let b = Background {
            median,
            bins: n,
            threshold_db: threshold_for(n)?,
        };
        let (peak, discounted) = line((h as f64 * estimated_hz, h as f64 * f0), h, b);
        harmonics.push(harmonic(h, peak, b, discounted));
        let Some(sb) = spacing else { continue };
        for o in 1..=cfg.sidebands() as i32 {
            for sign in [-1, 1] {
                let offset = (sign * o) as f64;
                let f = h as f64 * estimated_hz + offset * sb;
                if f <= 0.0 || f > top {
                    continue;
                }
                let nominal = h as f64 * f0 + offset * sb / scale;
                let (peak, discounted) = line((f, nominal), h, b);
                sidebands.push(SidebandEvidence {
                    harmonic: h,
                    offset: sign * o,
                    line: LineTest::of(peak, b, discounted),
                });
            }
        }
    }
    let cage = match kind {
        FaultKind::Ball => {
            let ftf = Line::Ftf.frequency(freqs);
            let cage_half = window.half_width_hz(ftf, s.frequency_step_hz);
            let n = bins_of(ftf, cage_half);
            let b = Background {
                median: local_median(s, ftf, cage_half),
                bins: n,
                threshold_db: threshold_for(n)?,
            };
            let (peak, discounted) = line((ftf * scale, ftf), 1, b);
            Some(harmonic(1, peak, b, discounted))
        }
        FaultKind::Outer | FaultKind::Inner => None,
    };
    Ok(FaultEvidence {
        kind,
        nominal_hz: f0,
        estimated_hz,
        harmonics,
        sidebands,
        cage,
        detected_harmonics: 0,
        detected_sidebands: 0,
        score_db: 0.0,
        grade: Grade::NotDiagnosable,
        support: Support::Nothing,
        search,
        bin_alpha,
        p_value: 1.0,
    })
}

/// A line's background: the median, the number of bins it is the median of, and the
/// detection threshold that follows.
#[derive(Clone, Copy)]
struct Background {
    median: f64,
    bins: usize,
    threshold_db: f64,
}

impl Background {
    /// The noise tail of a level of `level_db` over this background.
    fn tail(&self, level_db: f64) -> f64 {
        line_tail(10f64.powf(level_db / 10.0), self.bins)
    }
}

/// The size of one family's search ([`crate::significance`]): the comb's candidates,
/// the window of each harmonic `teeth` and those of its modulation lines (the
/// sidebands within the spectrum, each as wide as its harmonic's window, and for the
/// ball the cage line's 3 bins).
fn family_search(
    s: &Spectrum,
    kind: FaultKind,
    freqs: &FaultFrequencies,
    teeth: &[(usize, f64)],
    cfg: &DiagnosisConfig,
) -> FamilySearch {
    let f0 = kind.fundamental(freqs);
    let top = s.frequency(s.len() - 1);
    let width = |h: usize| 2 * harmonic_tolerance_bins(h) + 1;
    let widths: Vec<usize> = teeth.iter().map(|&(h, _)| width(h)).collect();
    let spacing = kind.sideband_spacing(freqs);
    let modulation: Vec<Vec<usize>> = teeth
        .iter()
        .map(|&(h, _)| {
            let mut v = Vec::new();
            if let Some(sb) = spacing {
                for o in 1..=cfg.sidebands() {
                    for sign in [-1.0, 1.0] {
                        let f = h as f64 * f0 + sign * o as f64 * sb;
                        if f > 0.0 && f <= top {
                            v.push(width(h));
                        }
                    }
                }
            }
            if kind == FaultKind::Ball {
                v.push(width(1));
            }
            v
        })
        .collect();
    FamilySearch::new(
        comb_candidates(f0, cfg.slip(), s.frequency_step_hz),
        &widths,
        &modulation,
    )
}

fn harmonic(
    order: usize,
    peak: Peak,
    background: Background,
    discounted: Option<Discount>,
) -> HarmonicEvidence {
    HarmonicEvidence {
        order,
        line: LineTest::of(peak, background, discounted),
        background: background.median,
        shared_with: None,
    }
}

/// The line near `f` (harmonic `h`'s tolerance, [`harmonic_tolerance_bins`]), sought
/// for a line of nominal frequency `nominal_hz` in the search window
/// `nominal_hz (1 ± slip)`, with its reason if it is discounted:
///
/// * the largest bin not masked by `lines`, if it is detected against `background`;
///   discounted if a stronger deterministic line lies in the window (it cannot be told
///   from that line's sidebands and leakage);
/// * otherwise the strongest deterministic line in the window (or masking the
///   tolerance), if one is there: the line a fault line would have been confused with;
/// * otherwise the largest unmasked bin, not detected.
fn measure(
    s: &Spectrum,
    lines: &DeterministicLines,
    (f, nominal_hz): (f64, f64),
    h: usize,
    background: Background,
    cfg: &DiagnosisConfig,
) -> (Peak, Option<Discount>) {
    let tol = harmonic_tolerance_bins(h);
    let level = |p: &Peak| level_db(p.amplitude, background.median);
    let any = peak_near(s, f, tol);
    let free = peak_near_where(s, f, tol, |b| lines.is_free(b));
    let (lo, hi) = (
        nominal_hz * (1.0 - cfg.slip()),
        nominal_hz * (1.0 + cfg.slip()),
    );
    let strongest = lines.strongest_in(lo.min(f), hi.max(f));
    match free {
        Some(p) if level(&p) >= background.threshold_db => {
            let dominated = strongest.filter(|l| l.level_db > level(&p));
            (p, dominated.map(|l| l.discount))
        }
        _ => match (lines.line_at(any.bin), strongest) {
            (Some(l), _) => (any, Some(l.discount)),
            (None, Some(l)) => {
                let bin = s.nearest_bin(l.detected_hz);
                let peak = Peak {
                    bin,
                    frequency_hz: s.frequency(bin),
                    amplitude: s.values[bin],
                };
                (peak, Some(l.discount))
            }
            (None, None) => (free.unwrap_or(any), None),
        },
    }
}
