//! The findings report and the verdict (step 8 of the module docs of [`super`]).

use core::fmt;

use crate::frequencies::FaultKind;

use super::{FaultEvidence, Grade, Support};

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
}

impl fmt::Display for Finding {
    /// `outer: clear (harmonics), score 145.5 dB`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}: {} ({}), score {:.1} dB",
            self.kind, self.grade, self.support, self.score_db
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
}

impl fmt::Display for Coexistence {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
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

/// Ranks the families (grade, then score) and names the verdict (step 8 of the
/// module docs of [`super`]).
pub(super) fn decide(evidence: &[FaultEvidence]) -> Decision {
    let mut findings: Vec<Finding> = evidence
        .iter()
        .map(|e| Finding {
            kind: e.kind,
            grade: e.grade,
            score_db: e.score_db,
            support: e.support,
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
    let coexistence = ball.zip(race).map(|(b, r)| Coexistence {
        race: r.kind,
        race_grade: r.grade,
        ball_grade: b.grade,
        named: if best.kind.is_race() && best.grade < Grade::Clear {
            FaultKind::Ball
        } else {
            best.kind
        },
    });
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
    let mut summary = evidence
        .iter()
        .find(|e| e.kind == named.kind)
        .map(|e| {
            format!(
                "{} fault: {} of {} harmonics counted at {:.2} Hz (nominal {:.2} Hz), {} modulation lines, score {:.1} dB",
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
        };
        assert_eq!(
            c.to_string(),
            "inner race (probable) and ball (probable) evidence coexist; ball named (the inner comb is not clear)"
        );
    }
}
