//! With the `serde` feature, results serialise to the JSON the facade prints
//! (`"verdict": "outer" | "inner" | "ball" | "none"`, `"grade"`).
#![cfg(feature = "serde")]

use diagnostics::diagnosis::{diagnose, DiagnosisConfig, Grade, Verdict};
use diagnostics::frequencies::BearingGeometry;

#[test]
fn diagnosis_json_keys() {
    let (fs, shaft) = (12_000.0, 30.0);
    let g = BearingGeometry::cwru_6205();
    let bpfo = g.fault_frequencies(shaft).unwrap().bpfo;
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
    assert!(
        v.get("spectrum").is_none(),
        "the spectrum is not serialised"
    );
    assert_eq!(
        serde_json::to_value(Grade::NotDiagnosable).unwrap(),
        "not_diagnosable"
    );
    assert_eq!(serde_json::to_value(Verdict::None).unwrap(), "none");
    // Round trip of a config.
    let c = DiagnosisConfig::default().with_harmonics(5);
    let back: DiagnosisConfig = serde_json::from_str(&serde_json::to_string(&c).unwrap()).unwrap();
    assert_eq!(back, c);
}
