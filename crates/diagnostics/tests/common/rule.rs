//! The documented rule of `docs/diagnostics.md` ("Diagnosis: evidence, grade and
//! verdict"), written again from the text, independently of the crate's code: from
//! the line evidence a diagnosis returns, it re-derives every family's counts,
//! support and grade, the ranking, the coexistence resolution and the verdict, and
//! checks them against what the diagnosis says.

use diagnostics::diagnosis::{Diagnosis, FaultEvidence, Grade, Support, Verdict};
use diagnostics::frequencies::FaultKind;

struct Derived {
    kind: FaultKind,
    grade: Grade,
    score: f64,
    support: Support,
    counted: usize,
    sidebands: usize,
}

fn derive(e: &FaultEvidence, clear_db: f64) -> Derived {
    let counted: Vec<_> = e
        .harmonics
        .iter()
        .filter(|h| h.line.detected && h.shared_with.is_none() && h.line.discounted.is_none())
        .collect();
    let orders: Vec<usize> = counted.iter().map(|h| h.order).collect();
    let sidebands = e
        .sidebands
        .iter()
        .filter(|s| s.line.detected && s.line.discounted.is_none() && orders.contains(&s.harmonic))
        .count();
    let cage = e.cage.map_or(0, |c| {
        usize::from(c.line.detected && c.line.discounted.is_none())
    });
    let modulation = sidebands + cage;
    let n = counted.len();
    let support = match (n, modulation) {
        (0, _) => Support::Nothing,
        (1, m) if m >= 2 => Support::Modulation,
        (1, _) => Support::LoneLine,
        _ => Support::Harmonics,
    };
    // Principal line: the fundamental; for the ball the stronger of BSF and 2×BSF.
    let principal_orders = if e.kind == FaultKind::Ball { 2 } else { 1 };
    let principal = counted
        .iter()
        .filter(|h| h.order <= principal_orders)
        .map(|h| h.line.level_db)
        .fold(f64::NEG_INFINITY, f64::max);
    let grade = if principal >= clear_db && n >= 2 {
        Grade::Clear
    } else if matches!(support, Support::Harmonics | Support::Modulation) {
        Grade::Probable
    } else {
        Grade::NotDiagnosable
    };
    Derived {
        kind: e.kind,
        grade,
        score: counted.iter().map(|h| h.line.level_db).sum(),
        support,
        counted: n,
        sidebands,
    }
}

/// Panics (naming `case`) unless the verdict, its grade, the findings and the
/// coexistence note follow from the returned evidence by the documented rule.
pub fn assert_verdict_follows_from_evidence(case: &str, d: &Diagnosis) {
    let clear_db = d.config.clear_db();
    let mut families: Vec<Derived> = d.evidence.iter().map(|e| derive(e, clear_db)).collect();
    for (f, e) in families.iter().zip(&d.evidence) {
        assert_eq!(
            f.counted, e.detected_harmonics,
            "{case}: {:?} counted",
            f.kind
        );
        assert_eq!(
            f.sidebands, e.detected_sidebands,
            "{case}: {:?} sidebands",
            f.kind
        );
        assert_eq!(f.grade, e.grade, "{case}: {:?} grade", f.kind);
        assert_eq!(f.support, e.support, "{case}: {:?} support", f.kind);
        assert!(
            (f.score - e.score_db).abs() < 1e-9,
            "{case}: {:?} score",
            f.kind
        );
    }
    families.sort_by(|a, b| b.grade.cmp(&a.grade).then(b.score.total_cmp(&a.score)));
    let order: Vec<FaultKind> = families.iter().map(|f| f.kind).collect();
    let reported: Vec<FaultKind> = d.findings.iter().map(|f| f.kind).collect();
    assert_eq!(order, reported, "{case}: findings order");

    let candidates: Vec<&Derived> = families
        .iter()
        .filter(|f| f.grade >= Grade::Probable)
        .collect();
    let Some(best) = candidates.first() else {
        assert_eq!(d.verdict, Verdict::None, "{case}");
        assert_eq!(d.grade, Grade::NotDiagnosable, "{case}");
        assert!(d.coexistence.is_none(), "{case}");
        return;
    };
    let ball = candidates.iter().find(|f| f.kind == FaultKind::Ball);
    let race = candidates
        .iter()
        .find(|f| matches!(f.kind, FaultKind::Outer | FaultKind::Inner));
    let race_first_not_clear =
        matches!(best.kind, FaultKind::Outer | FaultKind::Inner) && best.grade < Grade::Clear;
    let named = match (ball, race) {
        (Some(b), Some(_)) if race_first_not_clear => *b,
        _ => *best,
    };
    // A race comb whose detected lines (two or more) are all the ball's: reported
    // with the ball corroborated, with the grade the comb would have alone.
    let on_ball_lines = d
        .evidence
        .iter()
        .filter(|e| matches!(e.kind, FaultKind::Outer | FaultKind::Inner))
        .filter(|e| {
            let detected: Vec<_> = e
                .harmonics
                .iter()
                .filter(|h| h.line.detected && h.line.discounted.is_none())
                .collect();
            detected.len() >= 2
                && detected
                    .iter()
                    .all(|h| h.shared_with == Some(FaultKind::Ball))
        })
        .map(|e| {
            let mut alone = e.clone();
            alone
                .harmonics
                .iter_mut()
                .for_each(|h| h.shared_with = None);
            derive(&alone, clear_db)
        })
        .filter(|a| a.grade >= Grade::Probable)
        .max_by(|a, b| a.grade.cmp(&b.grade).then(a.score.total_cmp(&b.score)));
    let lattice = ball.is_some() && race.is_none() && on_ball_lines.is_some();
    assert_eq!(
        d.coexistence.is_some(),
        (ball.is_some() && race.is_some()) || lattice,
        "{case}: coexistence"
    );
    if let Some(c) = d.coexistence {
        assert_eq!(c.named, named.kind, "{case}: coexistence names");
        assert_eq!(c.race_on_ball_lines, lattice, "{case}: race on ball lines");
        if let (true, Some(a)) = (lattice, &on_ball_lines) {
            assert_eq!(
                (c.race, c.race_grade),
                (a.kind, a.grade),
                "{case}: race alone"
            );
        }
    }
    let dominated = candidates
        .iter()
        .any(|o| o.kind != named.kind && named.score < 2.0 * o.score);
    let grade = if named.grade == Grade::Clear && dominated {
        Grade::Probable
    } else {
        named.grade
    };
    let verdict = match named.kind {
        FaultKind::Outer => Verdict::Outer,
        FaultKind::Inner => Verdict::Inner,
        FaultKind::Ball => Verdict::Ball,
    };
    assert_eq!((d.verdict, d.grade), (verdict, grade), "{case}: verdict");
    let text = d.explanation();
    assert!(
        text.starts_with(&format!("verdict: {} ({})", d.verdict, d.grade)),
        "{case}: {text}"
    );
}
