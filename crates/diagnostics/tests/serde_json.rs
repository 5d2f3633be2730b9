//! With the `serde` feature, results serialise to the JSON the facade prints
//! (`"verdict": "outer" | "inner" | "ball" | "none"`, `"grade"`).
#![cfg(feature = "serde")]

use bearing_kinematics::catalogue;
use diagnostics::diagnosis::{diagnose, DiagnosisConfig, Grade, Verdict};

#[test]
fn diagnosis_json_keys() {
    let (fs, shaft) = (12_000.0, 30.0);
    let g = catalogue::lookup("6205-2RS JEM").unwrap();
    let bpfo = g.fault_frequencies_hz(shaft).unwrap().bpfo;
    let x: Vec<f64> = (0..48_000)
        .map(|i| {
            let tau = (i as f64 / fs) % (1.0 / bpfo);
            (-600.0 * tau).exp() * (2.0 * std::f64::consts::PI * 3000.0 * tau).sin()
                + 0.05 * ((i * 7919 % 1000) as f64 / 500.0 - 1.0)
        })
        .collect();
    let d = diagnose(&x, fs, shaft, &g, &DiagnosisConfig::default()).unwrap();
    let v: serde_json::Value = serde_json::to_value(&d).unwrap();
    assert_eq!(v["verdict"], "outer");
    assert!(v["grade"].is_string());
    assert!(v["evidence"][0]["harmonics"][0]["level_db"].is_number());
    // The findings report: every family, best first, with its grade and support.
    assert_eq!(v["findings"][0]["kind"], "outer");
    assert_eq!(v["findings"].as_array().unwrap().len(), 3);
    assert!(v["findings"][0]["support"].is_string());
    assert!(v["coexistence"].is_null() || v["coexistence"]["named"].is_string());
    assert!(v["deterministic_lines"]["lines"].is_array());
    assert!(v["evidence"][0]["harmonics"][0]["discounted"].is_null());
    assert!(v["evidence"][2]["cage"]["level_db"].is_number());
    assert_eq!(v["config"]["harmonics"], 3);
    // issue 23: the significance of each family, the interference, the band's test
    assert_eq!(v["config"]["alpha"], 1e-3);
    assert!(v["evidence"][0]["p_value"].is_number());
    assert!(v["evidence"][0]["bin_alpha"].is_number());
    assert!(v["evidence"][0]["search"]["candidates"].is_number());
    assert!(v["evidence"][0]["harmonics"][0]["threshold_db"].is_number());
    assert!(v["evidence"][0]["harmonics"][0]["tail"].is_number());
    assert!(v["findings"][0]["p_value"].is_number());
    assert!(v["interference"]["source"].is_string());
    assert!(v["interference"]["discounted_mains_lines"].is_number());
    // the tonal-band decision (docs/diagnostics.md, "Tonal bands")
    assert!(v["interference"]["tonal_band"]["removed"].is_boolean());
    assert!(v["interference"]["tonal_band"]["impulsive"].is_boolean());
    let tones = &v["interference"]["tonal_band"]["tones"];
    assert!(tones.is_null() || tones["lines"].is_number(), "{tones}");
    assert!(v["cyclostationarity"]["kurtosis"]["p_value"].is_number());
    assert!(v["cyclostationarity"]["ses_p_value"].is_number());
    assert!(
        v.get("spectrum").is_none(),
        "the spectrum is not serialised"
    );
    assert_eq!(
        serde_json::to_value(Grade::NotDiagnosable).unwrap(),
        "not_diagnosable"
    );
    assert_eq!(serde_json::to_value(Verdict::None).unwrap(), "none");
    // Round trip of a config (and of a whole diagnosis, less its spectrum).
    let back: diagnostics::diagnosis::Diagnosis = serde_json::from_value(v).unwrap();
    assert_eq!(back.verdict, d.verdict);
    assert_eq!(back.findings, d.findings);
    assert_eq!(back.evidence, d.evidence);
    // The line test is flattened: a harmonic and a sideband written before
    // `threshold_db`, `tail` and `discounted` existed load with their defaults.
    let mut old = serde_json::to_value(d.evidence[0].harmonics[0]).unwrap();
    let mut old_sb = serde_json::to_value(d.evidence[1].sidebands[0]).unwrap();
    for o in [&mut old, &mut old_sb] {
        let fields = o.as_object_mut().unwrap();
        for k in ["threshold_db", "tail", "discounted"] {
            assert!(fields.remove(k).is_some(), "{k}");
        }
    }
    let h: diagnostics::diagnosis::HarmonicEvidence = serde_json::from_value(old).unwrap();
    let sb: diagnostics::diagnosis::SidebandEvidence = serde_json::from_value(old_sb).unwrap();
    for line in [h.line, sb.line] {
        assert_eq!((line.threshold_db, line.tail), (0.0, 1.0));
        assert!(line.discounted.is_none());
    }
    assert_eq!(h.line.level_db, d.evidence[0].harmonics[0].line.level_db);
    assert_eq!(sb.offset, d.evidence[1].sidebands[0].offset);
    let c = DiagnosisConfig::default()
        .with_harmonics(5)
        .unwrap()
        .with_mains_hz(Some(50.0))
        .unwrap();
    let back: DiagnosisConfig = serde_json::from_str(&serde_json::to_string(&c).unwrap()).unwrap();
    assert_eq!(back, c);
}

/// `Display` gives the JSON words; deserialising validates the settings.
#[test]
fn display_matches_json_and_deserialising_validates() {
    for v in [Verdict::Outer, Verdict::Inner, Verdict::Ball, Verdict::None] {
        assert_eq!(serde_json::to_value(v).unwrap(), v.to_string());
    }
    for g in [Grade::Clear, Grade::Probable, Grade::NotDiagnosable] {
        assert_eq!(serde_json::to_value(g).unwrap(), g.to_string());
    }
    let mut v = serde_json::to_value(DiagnosisConfig::default()).unwrap();
    assert_eq!(v["harmonics"], 3);
    v["slip"] = serde_json::json!(0.5);
    let e = serde_json::from_value::<DiagnosisConfig>(v.clone()).unwrap_err();
    assert!(e.to_string().contains("slip"), "{e}");
    v["slip"] = serde_json::json!(0.02);
    v["mains_hz"] = serde_json::json!(-60.0);
    let e = serde_json::from_value::<DiagnosisConfig>(v.clone()).unwrap_err();
    assert!(e.to_string().contains("mains_hz"), "{e}");
    // A configuration written before `mains_hz` and `speed_tolerance` existed.
    let mut old = v;
    let fields = old.as_object_mut().unwrap();
    fields.remove("mains_hz");
    fields.remove("speed_tolerance");
    let c: DiagnosisConfig = serde_json::from_value(old.clone()).unwrap();
    assert_eq!(c, DiagnosisConfig::default());
    // `alpha` (issue 23): defaults to 1e-3 when absent, validated when present.
    old.as_object_mut().unwrap().remove("alpha");
    let c: DiagnosisConfig = serde_json::from_value(old.clone()).unwrap();
    assert_eq!(c.alpha(), 1e-3);
    old["alpha"] = serde_json::json!(1.5);
    let e = serde_json::from_value::<DiagnosisConfig>(old).unwrap_err();
    assert!(e.to_string().contains("alpha"), "{e}");
    assert_eq!(
        serde_json::to_value(diagnostics::diagnosis::Discount::Mains).unwrap(),
        "mains"
    );
    // Pre-whitening options in snake case, as the cepstrum one: "none", "cepstrum", "drs".
    use diagnostics::diagnosis::Prewhitening;
    for (p, word) in [
        (Prewhitening::None, "none"),
        (Prewhitening::Cepstrum, "cepstrum"),
        (Prewhitening::Drs, "drs"),
    ] {
        assert_eq!(serde_json::to_value(p).unwrap(), word);
        let c = DiagnosisConfig::default().with_prewhitening(p).unwrap();
        let v = serde_json::to_value(c).unwrap();
        assert_eq!(v["prewhitening"], word);
        assert_eq!(serde_json::from_value::<DiagnosisConfig>(v).unwrap(), c);
    }
}
