//! The verdict explained from the evidence it returns ([`Diagnosis::explanation`]).

use core::fmt::Write;

use crate::discount::Discount;
use crate::frequencies::{FaultKind, LineKey};

use super::{
    Diagnosis, FaultEvidence, Grade, HarmonicEvidence, MainsSource, Verdict, DOMINANCE,
    MODULATION_LINES,
};

impl Diagnosis {
    /// A multi-line explanation of the verdict from the returned evidence, by the rule
    /// of the module docs of [`super`]: the verdict and why it is named, the rule's
    /// thresholds, then every family best first with each line's level and whether it
    /// is counted, shared, discounted (with its reason) or not detected, its counted
    /// modulation lines and its support, then the deterministic lines discounted.
    pub fn explanation(&self) -> String {
        let mut out = String::new();
        let c = &self.config;
        let _ = writeln!(out, "verdict: {} ({})", self.verdict, self.grade);
        let _ = writeln!(out, "  {}", self.reason());
        let _ = writeln!(
            out,
            "rule: a line counts if its level over its local median passes its family's threshold (the level that \
             Gaussian noise reaches with the per-bin probability that keeps the family's false-alarm rate at alpha = {}), \
             is not shared with a stronger family and not a deterministic line; a comb lying on the lattice of another family whose modulation is present ({MODULATION_LINES} of its \
             modulation lines detected, not discounted) is that family's image, taken from a stronger family, and from a weaker one \
             when an inner comb shows no shaft sidebands of its own; a family is clear with its principal line at {:.1} dB and 2 counted harmonics, \
             probable with 2 counted harmonics or 1 and 2 counted modulation lines; a lone line gives no verdict; \
             a clear verdict needs {DOMINANCE} times the score of every other probable family; with ball evidence \
             present a race is named only if its comb is clear; a fault needs its comb's p-value at most alpha or the band's \
             kurtosis significantly above 3",
            c.alpha(),
            c.clear_db()
        );
        let _ = writeln!(out, "findings, best first:");
        for f in &self.findings {
            let _ = writeln!(out, "  {f}");
            if let Some(e) = self.evidence_for(f.kind) {
                self.write_family(&mut out, e);
            }
        }
        let count = |d: Discount| {
            self.deterministic_lines
                .lines
                .iter()
                .filter(|l| l.discount == d)
                .count()
        };
        let _ = writeln!(
            out,
            "deterministic lines found: {} shaft harmonics, {} mains multiples{}",
            count(Discount::Shaft),
            count(Discount::Mains),
            match (self.interference.mains_hz, self.interference.source) {
                (Some(m), MainsSource::Stated) => format!(" ({m} Hz stated)"),
                (Some(m), _) => format!(" ({m} Hz detected)"),
                (None, _) => " (no mains frequency stated or detected)".into(),
            }
        );
        let _ = writeln!(out, "interference: {}", self.interference);
        let _ = writeln!(out, "cyclostationarity: {}", self.cyclostationarity);
        out
    }

    /// Why the verdict is named.
    fn reason(&self) -> String {
        let corroborated: Vec<_> = self
            .findings
            .iter()
            .filter(|f| f.grade > Grade::NotDiagnosable)
            .collect();
        let Some(named) = corroborated
            .iter()
            .find(|f| Verdict::from(f.kind) == self.verdict)
        else {
            let best = self.findings.first();
            return match best {
                Some(b) => format!(
                    "no family is corroborated (best: {} with {})",
                    b.kind, b.support
                ),
                None => "no family evaluated".into(),
            };
        };
        let mut why = match self.coexistence {
            Some(c) => c.to_string(),
            None => format!("{} has the best grade and score", named.kind),
        };
        let rival = corroborated
            .iter()
            .filter(|f| f.kind != named.kind)
            .max_by(|a, b| a.score_db.total_cmp(&b.score_db));
        match rival {
            Some(r) if named.score_db < DOMINANCE * r.score_db => {
                let _ = write!(
                    why,
                    "; score {:.1} dB < {DOMINANCE} × {:.1} dB of {}: not dominant",
                    named.score_db, r.score_db, r.kind
                );
                if named.grade == Grade::Clear {
                    why.push_str(", clear comb graded probable");
                }
            }
            Some(r) => {
                let _ = write!(
                    why,
                    "; score {:.1} dB ≥ {DOMINANCE} × {:.1} dB of {}: dominant",
                    named.score_db, r.score_db, r.kind
                );
            }
            None => why.push_str("; no other family is corroborated"),
        }
        why
    }

    fn write_family(&self, out: &mut String, e: &FaultEvidence) {
        let unit = self.domain.unit();
        let _ = writeln!(
            out,
            "    comb {:.2} {unit} (nominal {:.2} {unit}): {} harmonics and {} modulation lines counted; \
             p-value {:.3e} ({} comb candidates, per-line tail {:.2e})",
            e.estimated_hz,
            e.nominal_hz,
            e.detected_harmonics,
            e.counted_modulation(),
            e.p_value,
            e.search.candidates,
            e.bin_alpha
        );
        for h in &e.harmonics {
            let name = e.key(h.order).map_or_else(String::new, |k| k.to_string());
            let nominal = h.order as f64 * e.nominal_hz;
            let _ = writeln!(out, "    {}", self.line(&name, h, nominal));
        }
        for s in e.sidebands.iter().filter(|s| s.line.detected) {
            let name = sideband_name(e.kind, s.harmonic, s.offset);
            let state = match s.line.discounted {
                Some(d) => self.discount(d, s.line.frequency_hz, s.line.frequency_hz),
                None if e
                    .harmonics
                    .iter()
                    .any(|h| h.order == s.harmonic && h.counted()) =>
                {
                    "counted".into()
                }
                None => "not counted: its harmonic is not counted".into(),
            };
            let _ = writeln!(
                out,
                "    {name} {:.1} dB (threshold {:.1} dB) at {:.2} {unit}: {state}",
                s.line.level_db, s.line.threshold_db, s.line.frequency_hz
            );
        }
        if let Some(cage) = &e.cage {
            let nominal = self.fault_frequencies.ftf;
            let _ = writeln!(out, "    {} (cage)", self.line("FTF", cage, nominal));
        }
    }

    /// `BPFO 47.7 dB at 107.61 Hz: counted` (or shared, discounted, not detected), for
    /// a line sought at `nominal_hz`.
    fn line(&self, name: &str, h: &HarmonicEvidence, nominal_hz: f64) -> String {
        let state = if !h.line.detected {
            "not detected".to_string()
        } else if let Some(d) = h.line.discounted {
            self.discount(d, h.line.frequency_hz, nominal_hz)
        } else if let Some(k) = h.shared_with {
            format!("shared with {k}")
        } else {
            "counted".to_string()
        };
        format!(
            "{name} {:.1} dB (threshold {:.1} dB) at {:.2} {}: {state}",
            h.line.level_db,
            h.line.threshold_db,
            h.line.frequency_hz,
            self.domain.unit()
        )
    }

    /// `discounted: shaft (4×f_r = 119.72 Hz)`: the deterministic line masking
    /// `frequency_hz`, or else the strongest one in the search window of `nominal_hz`.
    fn discount(&self, d: Discount, frequency_hz: f64, nominal_hz: f64) -> String {
        let lines = &self.deterministic_lines;
        let slip = self.config.slip();
        let masking = (!self.spectrum.is_empty())
            .then(|| lines.line_at(self.spectrum.nearest_bin(frequency_hz)))
            .flatten();
        let lo = (nominal_hz * (1.0 - slip)).min(frequency_hz);
        let hi = (nominal_hz * (1.0 + slip)).max(frequency_hz);
        match masking.or_else(|| lines.strongest_in(lo, hi)) {
            Some(l) => {
                let base = match l.discount {
                    Discount::Shaft => "f_r",
                    Discount::Mains => "f_mains",
                };
                format!(
                    "{d} ({}×{base} = {:.2} {})",
                    l.harmonic,
                    l.expected_hz,
                    self.domain.unit()
                )
            }
            None => d.to_string(),
        }
    }
}

/// `2×BPFI−f_r`, `BSF+2×FTF`.
fn sideband_name(kind: FaultKind, harmonic: usize, offset: i32) -> String {
    let centre =
        LineKey::new(kind.line(), harmonic).map_or_else(|_| String::new(), |k| k.to_string());
    let spacing = kind.sideband_line().map_or("", |l| l.name());
    let sign = if offset < 0 { '−' } else { '+' };
    match offset.unsigned_abs() {
        1 => format!("{centre}{sign}{spacing}"),
        n => format!("{centre}{sign}{n}×{spacing}"),
    }
}
