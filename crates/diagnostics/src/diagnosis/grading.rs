//! Grade of each fault family from its evidence (steps 6–7 of the module docs of
//! [`super`]): shared lines, corroboration, grade.

use core::fmt;

use crate::frequencies::{FaultFrequencies, FaultKind};
use crate::lines::harmonic_tolerance_bins;

use super::{Cyclostationarity, DiagnosisConfig, FaultEvidence, HarmonicEvidence};

/// Confidence of a family or a verdict (Smith & Randall's categories).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum Grade {
    /// No family reaches the probable level.
    NotDiagnosable,
    /// Corroborated indications of the family, but not all the criteria of a clear
    /// diagnosis.
    Probable,
    /// The family's principal line and harmonics stand clearly above the background.
    Clear,
}

impl Grade {
    /// The snake-case name shown by the JSON and the command line: `clear`,
    /// `probable`, `not_diagnosable`.
    pub fn name(self) -> &'static str {
        match self {
            Grade::Clear => "clear",
            Grade::Probable => "probable",
            Grade::NotDiagnosable => "not_diagnosable",
        }
    }
}

impl fmt::Display for Grade {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// What a family's grade rests on: its corroboration.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum Support {
    /// At least two counted harmonics.
    Harmonics,
    /// One counted harmonic and at least two counted lines of the modulation the
    /// family must have (shaft sidebands for the inner race; FTF sidebands and the
    /// cage line for the ball).
    Modulation,
    /// One counted line and no corroboration: never a fault verdict.
    LoneLine,
    /// No counted line.
    #[default]
    Nothing,
}

impl Support {
    /// `harmonics`, `modulation`, `lone line`, `nothing`.
    pub fn name(self) -> &'static str {
        match self {
            Support::Harmonics => "harmonics",
            Support::Modulation => "modulation",
            Support::LoneLine => "lone line",
            Support::Nothing => "nothing",
        }
    }

    /// `true` if it corroborates a fault (harmonics or modulation).
    pub fn corroborates(self) -> bool {
        matches!(self, Support::Harmonics | Support::Modulation)
    }
}

impl fmt::Display for Support {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Strength of a family for the attribution of shared lines: the level of its
/// strongest non-discounted principal candidate (fundamental; ball: BSF or 2×BSF).
fn strength(e: &FaultEvidence) -> f64 {
    e.principal_candidates()
        .filter(|h| h.line.discounted.is_none())
        .map(|h| h.line.level_db)
        .fold(f64::NEG_INFINITY, f64::max)
}

/// Number of detected lines of a family's modulation for it to be **present**: the
/// count [`Support::Modulation`] asks for.
pub const MODULATION_LINES: usize = 2;

/// `true` if the family has a modulation (inner: shaft sidebands; ball: FTF sidebands
/// and the cage line) and at least [`MODULATION_LINES`] of its lines are detected and
/// not discounted (around any harmonic: this is the spectrum's content, before any
/// attribution). The outer race, a fixed defect under a fixed load, has none.
pub(super) fn modulation_present(e: &FaultEvidence) -> bool {
    let sidebands = e.sidebands.iter().filter(|s| s.line.stands()).count();
    let cage = e.cage.is_some_and(|c| c.line.stands());
    e.kind.sideband_line().is_some() && sidebands + usize::from(cage) >= MODULATION_LINES
}

/// What a family's lines are compared with when another family's are attributed.
struct Rival {
    kind: FaultKind,
    nominal_hz: f64,
    estimated_hz: f64,
    /// Its modulation spacing (shaft, FTF) scaled like its comb.
    spacing_hz: Option<f64>,
    strength: f64,
    /// Its modulation is present ([`modulation_present`]).
    modulated: bool,
}

impl Rival {
    /// `true` if harmonic `h` of another family, nominal `f` Hz, is in the search band
    /// of one of this family's harmonics (the bands `f (1 ± slip)` overlap).
    fn overlaps(&self, f: f64, cfg: &DiagnosisConfig) -> bool {
        (1..=cfg.harmonics()).any(|m| {
            let fg = m as f64 * self.nominal_hz;
            (f - fg).abs() <= cfg.slip() * (f + fg)
        })
    }

    /// `true` if another family's comb `f̂ = estimated_hz` is an image of this family's
    /// modulation: it lies at `m f̂_r + s Δ_r` (`m = 1..=harmonics`, `|s| ≤`
    /// [`MODULATION_ORDER`]) within the search tolerances of both fundamentals
    /// (`⌈m/2⌉ + 1` bins) and the speed uncertainty of `s` spacings; its harmonics
    /// `h f̂` are then this family's lines `h m f̂_r + h s Δ_r` too.
    fn images(&self, estimated_hz: f64, df: f64, cfg: &DiagnosisConfig) -> bool {
        let Some(d) = self.spacing_hz else {
            return false;
        };
        (1..=cfg.harmonics()).any(|m| {
            let c = m as f64 * self.estimated_hz;
            let s = ((estimated_hz - c) / d).round();
            let bins = (harmonic_tolerance_bins(m) + 1) as f64;
            let tol = bins * df + s.abs() * d * cfg.speed_tolerance();
            s.abs() <= MODULATION_ORDER && (estimated_hz - c - s * d).abs() <= tol
        })
    }
}

/// Highest modulation order `|s|` of the lattice `m f̂ + s Δ` an image is sought on: the
/// load-zone modulation of a radially loaded bearing (Stribeck, load zone of half the
/// circumference) has its Fourier coefficients beyond the third more than 26 dB below
/// the first.
pub const MODULATION_ORDER: f64 = 3.0;

/// Attributes shared lines, then grades every family. A harmonic is attributed to
/// another family with a stronger principal line when their search bands overlap
/// (e.g. 2×BPFO ≈ 3×BSF and 3×BPFO ≈ 2×BPFI on a 6205). A whole comb is attributed
/// to another family when it is an image of that family's modulation
/// ([`Rival::images`]: on the 6205, the ball's search band around BSF = 2.357 f_r
/// holds BPFI − 3 f_r = 2.415 f_r, and 2 (BPFI − 3 f_r), 3 (BPFI − 3 f_r) are
/// inner-race lines too; the outer race's around BPFO = z·FTF = 3.585 f_r holds
/// BSF + 3 FTF = 3.552 f_r and 2 BSF − 3 FTF = 3.519 f_r, the inner race's around
/// BPFI = 5.415 f_r holds 2 BSF + 2 FTF = 5.511 f_r, cage-rate sidebands of a ball
/// fault), provided that modulation is present ([`modulation_present`]: an image of
/// lines that are not there explains nothing) and either that family is the stronger
/// or the comb's own family should show a modulation and does not (an inner race
/// without shaft sidebands): such a comb, on a present lattice, cannot be told from
/// it. The outer race has no modulation to show and keeps its comb against a weaker
/// family: BPFO = z·FTF lies on every ball lattice, and letting a weaker ball take it
/// called 2 s segments of the real outer-race records `ball` (`docs/diagnostics.md`).
pub(super) fn attribute_shared_lines(
    evidence: &mut [FaultEvidence],
    freqs: &FaultFrequencies,
    df: f64,
    cfg: &DiagnosisConfig,
) {
    let rivals: Vec<Rival> = evidence
        .iter()
        .map(|e| Rival {
            kind: e.kind,
            nominal_hz: e.nominal_hz,
            estimated_hz: e.estimated_hz,
            spacing_hz: e
                .kind
                .sideband_spacing(freqs)
                .map(|d| d * e.estimated_hz / e.nominal_hz),
            strength: strength(e),
            modulated: modulation_present(e),
        })
        .collect();
    for e in evidence.iter_mut() {
        let own = strength(e);
        // a family that should show a modulation (inner: shaft sidebands) and does not
        // cannot defend its comb against a present lattice; the outer race, which has no
        // modulation to show, is taken only by a stronger family, as before
        let undefended = e.kind.sideband_line().is_some() && !modulation_present(e);
        let stronger = || {
            rivals
                .iter()
                .filter(|r| r.kind != e.kind && r.strength > own)
        };
        let image_of = rivals
            .iter()
            .filter(|r| r.kind != e.kind && r.modulated && (r.strength > own || undefended))
            .find(|r| r.images(e.estimated_hz, df, cfg));
        for h in &mut e.harmonics {
            let f = h.order as f64 * e.nominal_hz;
            h.shared_with = image_of
                .or_else(|| stronger().find(|r| r.overlaps(f, cfg)))
                .map(|r| r.kind);
        }
        grade_family(e, cfg);
    }
}

/// Counts, scores and grades one family (rule 5 of the module docs of [`super`]).
pub(super) fn grade_family(e: &mut FaultEvidence, cfg: &DiagnosisConfig) {
    let counted: Vec<&HarmonicEvidence> = e.harmonics.iter().filter(|h| h.counted()).collect();
    let n = counted.len();
    e.detected_harmonics = n;
    e.score_db = counted.iter().fold(0.0, |sum, h| sum + h.line.level_db);
    let orders: Vec<usize> = counted.iter().map(|h| h.order).collect();
    e.detected_sidebands = e
        .sidebands
        .iter()
        .filter(|s| s.line.stands() && orders.contains(&s.harmonic))
        .count();
    e.support = match n {
        0 => Support::Nothing,
        1 if e.counted_modulation() >= 2 => Support::Modulation,
        1 => Support::LoneLine,
        _ => Support::Harmonics,
    };
    e.p_value = e.search.false_alarm(needed_tail(e));
    let principal_clear = e
        .principal()
        .is_some_and(|h| h.line.level_db >= cfg.clear_db());
    e.grade = if principal_clear && n >= 2 {
        Grade::Clear
    } else if e.support.corroborates() {
        Grade::Probable
    } else {
        Grade::NotDiagnosable
    };
}

/// Step 7's last condition: a family graded probable or better whose SES comb is not
/// significant at `alpha`, in a band whose kurtosis is not significantly above 3, is
/// not diagnosable (its lines cannot be told from those of stationary Gaussian noise).
pub(super) fn require_cyclostationarity(evidence: &mut [FaultEvidence], c: &Cyclostationarity) {
    for e in evidence {
        if e.grade > Grade::NotDiagnosable && !c.admits(e.p_value) {
            e.grade = Grade::NotDiagnosable;
        }
    }
}

/// The noise tail of the weakest line the family's best corroboration needs (module
/// docs of [`crate::significance`]): the second-smallest tail of its eligible
/// harmonics (not shared, not discounted), or for one eligible harmonic the larger of
/// its tail and the second-smallest tail of its eligible modulation lines (sidebands
/// around it, the cage line), whichever is smaller; 1 if there is neither. The family
/// is corroborated at `alpha` exactly when `F(tail) ≤ alpha`, since a line is
/// detected exactly when its tail is at most `F⁻¹(alpha)`.
fn needed_tail(e: &FaultEvidence) -> f64 {
    let eligible = |h: &&HarmonicEvidence| h.shared_with.is_none() && h.line.discounted.is_none();
    let second = |mut t: Vec<f64>| -> f64 {
        t.sort_by(f64::total_cmp);
        t.get(1).copied().unwrap_or(1.0)
    };
    let harmonics = second(
        e.harmonics
            .iter()
            .filter(eligible)
            .map(|h| h.line.tail)
            .collect(),
    );
    let cage = e
        .cage
        .iter()
        .filter(|c| c.line.discounted.is_none())
        .map(|c| c.line.tail);
    let modulation = e
        .harmonics
        .iter()
        .filter(eligible)
        .map(|h| {
            let lines: Vec<f64> = e
                .sidebands
                .iter()
                .filter(|s| s.harmonic == h.order && s.line.discounted.is_none())
                .map(|s| s.line.tail)
                .chain(cage.clone())
                .collect();
            h.line.tail.max(second(lines))
        })
        .fold(1.0, f64::min);
    harmonics.min(modulation)
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::diagnosis::{HarmonicEvidence, LineTest, SidebandEvidence};
    use crate::significance::FamilySearch;

    fn family(
        kind: FaultKind,
        nominal_hz: f64,
        estimated_hz: f64,
        levels: &[f64],
    ) -> FaultEvidence {
        FaultEvidence {
            kind,
            nominal_hz,
            estimated_hz,
            harmonics: levels
                .iter()
                .enumerate()
                .map(|(i, &level_db)| HarmonicEvidence {
                    order: i + 1,
                    line: line_at((i + 1) as f64 * estimated_hz, level_db),
                    background: 1.0,
                    shared_with: None,
                })
                .collect(),
            sidebands: Vec::new(),
            cage: None,
            detected_harmonics: 0,
            detected_sidebands: 0,
            score_db: 0.0,
            grade: Grade::NotDiagnosable,
            support: Support::Nothing,
            search: FamilySearch::default(),
            bin_alpha: 0.0,
            p_value: 1.0,
        }
    }

    /// A line at `frequency_hz` of `level_db` over a unit background, not discounted
    /// (detected at 10 dB).
    fn line_at(frequency_hz: f64, level_db: f64) -> LineTest {
        LineTest {
            frequency_hz,
            amplitude: 1.0,
            level_db,
            threshold_db: 10.0,
            tail: tail_of(level_db),
            detected: level_db >= 10.0,
            discounted: None,
        }
    }

    /// The tail `2^{−r²}` of a level over a known median.
    fn tail_of(level_db: f64) -> f64 {
        crate::significance::line_tail(10f64.powf(level_db / 10.0), 0)
    }

    /// A ball comb at BPFI − 3 f_r (and its harmonics) is an image of a stronger inner
    /// race and is attributed to it; the same comb 1 Hz away is not (6205 at 29.95 Hz:
    /// BPFI 162.19 Hz, BSF 70.58 Hz; 0.1 Hz bins).
    #[test]
    fn images_of_a_stronger_modulated_family_are_shared() {
        let freqs = bearing_kinematics::catalogue::lookup("6205")
            .unwrap()
            .fault_frequencies_hz(29.95)
            .unwrap();
        let cfg = DiagnosisConfig::default();
        let inner_hz = 161.70;
        let image_hz = inner_hz - 3.0 * freqs.shaft * inner_hz / freqs.bpfi;
        for (ball_hz, shared) in [(image_hz, true), (image_hz - 1.0, false)] {
            let mut inner = family(FaultKind::Inner, freqs.bpfi, inner_hz, &[48.0, 41.0, 37.0]);
            inner.sidebands = sidebands(1, &[31.0, 27.5]);
            let mut e = vec![
                inner,
                family(FaultKind::Ball, freqs.bsf, ball_hz, &[24.0, 21.0, 14.0]),
            ];
            attribute_shared_lines(&mut e, &freqs, 0.1, &cfg);
            let ball = &e[1];
            assert_eq!(
                ball.harmonics
                    .iter()
                    .all(|h| h.shared_with == Some(FaultKind::Inner)),
                shared,
                "{ball_hz}: {:?}",
                ball.harmonics
            );
            assert_eq!(ball.grade == Grade::NotDiagnosable, shared);
            assert_eq!(e[0].grade, Grade::Clear);
        }
    }

    /// Sidebands `∓1` around harmonic `h` at `levels` dB (detected at 10 dB).
    fn sidebands(h: usize, levels: &[f64]) -> Vec<SidebandEvidence> {
        levels
            .iter()
            .zip([-1, 1])
            .map(|(&level_db, offset)| SidebandEvidence {
                harmonic: h,
                offset,
                line: line_at(0.0, level_db),
            })
            .collect()
    }

    /// An image needs the modulation it is an image of: the same inner comb without
    /// detected shaft sidebands does not take the ball comb at BPFI − 3 f_r.
    #[test]
    fn an_unmodulated_family_takes_no_image() {
        let freqs = bearing_kinematics::catalogue::lookup("6205")
            .unwrap()
            .fault_frequencies_hz(29.95)
            .unwrap();
        let inner_hz = 161.70;
        let image_hz = inner_hz - 3.0 * freqs.shaft * inner_hz / freqs.bpfi;
        let mut e = vec![
            family(FaultKind::Inner, freqs.bpfi, inner_hz, &[48.0, 41.0, 37.0]),
            family(FaultKind::Ball, freqs.bsf, image_hz, &[24.0, 21.0, 14.0]),
        ];
        attribute_shared_lines(&mut e, &freqs, 0.1, &DiagnosisConfig::default());
        assert!(e[1].harmonics.iter().all(|h| h.shared_with.is_none()));
        assert_eq!(e[1].grade, Grade::Clear);
    }

    /// The simulated ball fault's mechanism (6205 at 29.95 Hz, 1 Hz bins): an inner comb
    /// at 2 BSF + 2 FTF = 5.511 f_r (+1.8 % of BPFI, in its search band), without shaft
    /// sidebands, is an image of the ball's cage-rate modulation, present with two
    /// detected FTF sidebands and the cage line: its lines go to the ball although its
    /// fundamental (23 dB) is stronger than the ball's 2×BSF (21 dB). With the ball's
    /// modulation absent, or with the inner comb's shaft sidebands present (and its
    /// principal stronger), the inner comb keeps its lines.
    #[test]
    fn a_race_comb_on_the_modulated_ball_lattice_is_the_balls() {
        let freqs = bearing_kinematics::catalogue::lookup("6205")
            .unwrap()
            .fault_frequencies_hz(29.95)
            .unwrap();
        let image_hz = 2.0 * freqs.bsf + 2.0 * freqs.ftf;
        let cage = HarmonicEvidence {
            order: 1,
            line: line_at(freqs.ftf, 30.0),
            background: 1.0,
            shared_with: None,
        };
        let cfg = DiagnosisConfig::default();
        for (ball_modulated, inner_modulated, shared) in [
            (true, false, true),
            (false, false, false),
            (true, true, false),
        ] {
            let mut inner = family(FaultKind::Inner, freqs.bpfi, image_hz, &[23.0, 12.0, 13.0]);
            if inner_modulated {
                inner.sidebands = sidebands(1, &[12.0, 11.0]);
            }
            let mut ball = family(FaultKind::Ball, freqs.bsf, freqs.bsf, &[11.5, 21.0, 15.7]);
            if ball_modulated {
                ball.sidebands = sidebands(2, &[20.5, 20.7]);
                ball.cage = Some(cage);
            }
            let mut e = vec![inner, ball];
            attribute_shared_lines(&mut e, &freqs, 1.0, &cfg);
            let on_ball = e[0]
                .harmonics
                .iter()
                .all(|h| h.shared_with == Some(FaultKind::Ball));
            assert_eq!(
                on_ball, shared,
                "{ball_modulated} {inner_modulated}: {:?}",
                e[0]
            );
            assert_eq!(e[0].grade == Grade::NotDiagnosable, shared);
        }
    }

    /// The words of the JSON output (serde names) and of the command line.
    #[test]
    fn display_names() {
        let g: Vec<String> = [Grade::Clear, Grade::Probable, Grade::NotDiagnosable]
            .iter()
            .map(Grade::to_string)
            .collect();
        assert_eq!(g, ["clear", "probable", "not_diagnosable"]);
        assert_eq!(Support::LoneLine.to_string(), "lone line");
        assert!(Support::Modulation.corroborates() && !Support::LoneLine.corroborates());
    }
}
