//! The findings report and the verdict (step 8 of the module docs of [`super`]).

use core::fmt;

use crate::frequencies::FaultKind;

use super::grading::grade_family;
use super::{DiagnosisConfig, Domain, FaultEvidence, Grade, HarmonicEvidence, Support};

/// The fault the spectrum points to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "lowercase"))]
pub enum Verdict {
    /// Outer-race fault.
    Outer,
    /// Inner-race fault.
    Inner,
    /// Rolling-element fault.
    Ball,
    /// No fault signature found.
    None,
}

impl Verdict {
    /// The family a fault verdict names; `None` for [`Verdict::None`].
    pub fn fault_kind(self) -> Option<FaultKind> {
        match self {
            Verdict::Outer => Some(FaultKind::Outer),
            Verdict::Inner => Some(FaultKind::Inner),
            Verdict::Ball => Some(FaultKind::Ball),
            Verdict::None => None,
        }
    }

    /// The lower-case name shown by the JSON and the command line: `outer`, `inner`,
    /// `ball`, `none`.
    pub fn name(self) -> &'static str {
        match self {
            Verdict::Outer => "outer",
            Verdict::Inner => "inner",
            Verdict::Ball => "ball",
            Verdict::None => "none",
        }
    }
}

impl From<FaultKind> for Verdict {
    fn from(kind: FaultKind) -> Self {
        match kind {
            FaultKind::Outer => Verdict::Outer,
            FaultKind::Inner => Verdict::Inner,
            FaultKind::Ball => Verdict::Ball,
        }
    }
}

impl fmt::Display for Verdict {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Score ratio by which a clear verdict must exceed every other corroborated family.
pub const DOMINANCE: f64 = 2.0;

/// One family of the findings report: its grade and what it rests on (the lines are
/// in [`super::Diagnosis::evidence`]).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Finding {
    /// The family.
    pub kind: FaultKind,
    /// Its grade alone.
    pub grade: Grade,
    /// Sum of the levels of its counted harmonics, dB.
    pub score_db: f64,
    /// What the grade rests on.
    pub support: Support,
    /// The p-value of its comb against stationary Gaussian noise
    /// ([`FaultEvidence::p_value`]).
    #[cfg_attr(feature = "serde", serde(default = "one"))]
    pub p_value: f64,
}

#[cfg(feature = "serde")]
fn one() -> f64 {
    1.0
}

impl fmt::Display for Finding {
    /// `outer: clear (harmonics), score 145.5 dB, p = 1.2e-40`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}: {} ({}), score {:.1} dB, p = {:.2e}",
            self.kind, self.grade, self.support, self.score_db, self.p_value
        )
    }
}

/// Race and ball evidence found together: both families probable or better.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Coexistence {
    /// The stronger race family (outer or inner) at probable or better.
    pub race: FaultKind,
    /// Its grade.
    pub race_grade: Grade,
    /// The ball family's grade.
    pub ball_grade: Grade,
    /// The family the verdict names: the race only if its own comb is clear.
    pub named: FaultKind,
    /// The race comb's detected lines are all attributed to the ball (step 6 of the
    /// module docs of [`super`]: cage-rate sidebands `m BSF + s FTF` of the ball's
    /// harmonics, or ball harmonics): `race_grade` is then the grade the comb would
    /// have alone, and it cannot make a race verdict. Serialised only when `true`.
    #[cfg_attr(
        feature = "serde",
        serde(default, skip_serializing_if = "core::ops::Not::not")
    )]
    pub race_on_ball_lines: bool,
}

impl fmt::Display for Coexistence {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.race_on_ball_lines {
            return write!(
                f,
                "{} race comb ({} alone) and ball ({}) evidence coexist, the race comb's detected lines all \
                 being the ball's (shared with ball); {} named (a race comb on the ball's lines cannot make a \
                 race verdict)",
                self.race, self.race_grade, self.ball_grade, self.named
            );
        }
        write!(
            f,
            "{} race ({}) and ball ({}) evidence coexist; {} named",
            self.race, self.race_grade, self.ball_grade, self.named
        )?;
        if self.named.is_race() {
            write!(f, " (its comb is clear)")
        } else {
            write!(f, " (the {} comb is not clear)", self.race)
        }
    }
}

/// The verdict and what it rests on.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Decision {
    pub verdict: Verdict,
    pub grade: Grade,
    pub findings: Vec<Finding>,
    pub coexistence: Option<Coexistence>,
    pub summary: String,
}

/// A race family whose comb has at least two detected lines, all attributed to the
/// ball ([`HarmonicEvidence::shared_with`]), with the grade that comb would have
/// alone, if it is probable or better: race evidence that coexists with the ball's
/// but cannot alone make a race verdict.
fn race_on_ball_lines(
    evidence: &[FaultEvidence],
    cfg: &DiagnosisConfig,
) -> Option<(FaultKind, Grade)> {
    evidence
        .iter()
        .filter(|e| e.kind.is_race())
        .filter_map(|e| {
            let detected: Vec<&HarmonicEvidence> =
                e.harmonics.iter().filter(|h| h.line.stands()).collect();
            let on_ball = detected.len() >= 2
                && detected
                    .iter()
                    .all(|h| h.shared_with == Some(FaultKind::Ball));
            on_ball.then(|| {
                let mut alone = e.clone();
                alone
                    .harmonics
                    .iter_mut()
                    .for_each(|h| h.shared_with = None);
                grade_family(&mut alone, cfg);
                (e.kind, alone.grade, alone.score_db)
            })
        })
        .filter(|&(_, g, _)| g > Grade::NotDiagnosable)
        .max_by(|a, b| a.1.cmp(&b.1).then(a.2.total_cmp(&b.2)))
        .map(|(k, g, _)| (k, g))
}

/// Ranks the families (grade, then score) and names the verdict (step 8 of the
/// module docs of [`super`]).
pub(super) fn decide(
    evidence: &[FaultEvidence],
    cfg: &DiagnosisConfig,
    domain: Domain,
) -> Decision {
    let mut findings: Vec<Finding> = evidence
        .iter()
        .map(|e| Finding {
            kind: e.kind,
            grade: e.grade,
            score_db: e.score_db,
            support: e.support,
            p_value: e.p_value,
        })
        .collect();
    findings.sort_by(|a, b| {
        b.grade
            .cmp(&a.grade)
            .then(b.score_db.total_cmp(&a.score_db))
    });
    let corroborated: Vec<&Finding> = findings
        .iter()
        .filter(|f| f.grade > Grade::NotDiagnosable)
        .collect();
    let Some(best) = corroborated.first().copied() else {
        return Decision {
            verdict: Verdict::None,
            grade: Grade::NotDiagnosable,
            findings,
            coexistence: None,
            summary: "no fault family reaches the probable level".into(),
        };
    };
    // Race and ball together: the race is named only if its own comb is clear.
    let ball = corroborated.iter().find(|f| f.kind == FaultKind::Ball);
    let race = corroborated.iter().find(|f| f.kind.is_race());
    let coexistence = match (ball, race) {
        (Some(b), Some(r)) => Some(Coexistence {
            race: r.kind,
            race_grade: r.grade,
            ball_grade: b.grade,
            named: if best.kind.is_race() && best.grade < Grade::Clear {
                FaultKind::Ball
            } else {
                best.kind
            },
            race_on_ball_lines: false,
        }),
        // The ball corroborated, a race comb only on its lines: said, not picked.
        (Some(b), None) => {
            race_on_ball_lines(evidence, cfg).map(|(race, race_grade)| Coexistence {
                race,
                race_grade,
                ball_grade: b.grade,
                named: FaultKind::Ball,
                race_on_ball_lines: true,
            })
        }
        _ => None,
    };
    let named = coexistence.map_or(best, |c| {
        if c.named == best.kind {
            best
        } else {
            ball.copied().unwrap_or(best)
        }
    });
    // Dominance: a clear verdict needs DOMINANCE times the score of every rival.
    let rival = corroborated
        .iter()
        .filter(|f| f.kind != named.kind)
        .max_by(|a, b| a.score_db.total_cmp(&b.score_db))
        .filter(|r| named.score_db < DOMINANCE * r.score_db);
    let grade = match rival {
        Some(_) if named.grade == Grade::Clear => Grade::Probable,
        _ => named.grade,
    };
    let unit = domain.unit();
    let mut summary = evidence
        .iter()
        .find(|e| e.kind == named.kind)
        .map(|e| {
            format!(
                "{} fault: {} of {} harmonics counted at {:.2} {unit} (nominal {:.2} {unit}), {} modulation lines, score {:.1} dB",
                named.kind,
                e.detected_harmonics,
                e.harmonics.len(),
                e.estimated_hz,
                e.nominal_hz,
                e.counted_modulation(),
                named.score_db
            )
        })
        .unwrap_or_default();
    if let Some(r) = rival {
        summary.push_str(&format!(
            "; {} family not dominated (score {:.1} dB)",
            r.kind, r.score_db
        ));
    }
    if let Some(c) = coexistence {
        summary.push_str(&format!("; {c}"));
    }
    Decision {
        verdict: named.kind.into(),
        grade,
        findings,
        coexistence,
        summary,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn display_names() {
        let v: Vec<String> = [Verdict::Outer, Verdict::Inner, Verdict::Ball, Verdict::None]
            .iter()
            .map(Verdict::to_string)
            .collect();
        assert_eq!(v, ["outer", "inner", "ball", "none"]);
        let c = Coexistence {
            race: FaultKind::Inner,
            race_grade: Grade::Probable,
            ball_grade: Grade::Probable,
            named: FaultKind::Ball,
            race_on_ball_lines: false,
        };
        assert_eq!(
            c.to_string(),
            "inner race (probable) and ball (probable) evidence coexist; ball named (the inner comb is not clear)"
        );
    }
}
