//! The fan end of the CWRU rig (`cwru_rig_fe`): its identified numbers against the
//! shared fan-end records (`docs/identification.md`, "The fan end"), the 6203's BPFO in
//! a measured and a simulated outer-race record, and typed errors.
//!
//! The real-data tests read `../shared/data/cwru` and `../shared/data/cwru-extra`; when
//! they are missing they print why and pass, except under `CI=true`, where they fail.

mod common;
use common::cwru_dir;

use bearing_vibration::prelude::{catalogue, io, EnvelopeAnalysis, Line};
use bearing_vibration::rig::fan_end::{
    fan_end_housing_of_mass, FE_HOUSING_DAMPING_RATIO, FE_HOUSING_FREQUENCY_HZ,
    FE_NOISE_DENSITY_M_S2, FE_RESONANCES,
};
use bearing_vibration::rig::identify::{self, ResonanceSearch};
use bearing_vibration::rig::{Error, RIG_RPM, RIG_SAMPLE_RATE_HZ};
use std::path::PathBuf;

/// `(cwru, cwru-extra)` folders, or `None` (after the message) when the fan-end records
/// are missing; under `CI=true` a missing folder fails the test.
fn fan_end_dirs() -> Option<(PathBuf, PathBuf)> {
    let dir = cwru_dir()?;
    let extra = dir.with_file_name("cwru-extra");
    if extra.join("1797_OR_at6_7_FE.npz").exists() {
        return Some((dir, extra));
    }
    assert!(
        std::env::var("CI").as_deref() != Ok("true"),
        "fan-end records not found at {} (required when CI=true)",
        extra.display()
    );
    eprintln!("skipping: fan-end records not found at {}", extra.display());
    None
}

/// The `FE` channel of `1797_Normal` decimated to 12 kHz (q = 4, the project's
/// resampler), as the identification reads it.
fn healthy_fe(dir: &std::path::Path) -> Vec<f64> {
    let x = io::read_npz(dir.join("1797_Normal.npz"), "FE").unwrap();
    bearing_vibration::diagnostics::resample::decimate(&x, 4).unwrap()
}

fn rms(x: &[f64]) -> f64 {
    (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt()
}

/// The resonances `1797_OR_at6_7_FE` excites over `1797_Normal` FE are the preset's:
/// the strongest (its dominant band) is the first of the chain, and every peak found is
/// the housing mode or a mode of the chain, at the frequency the preset holds within half
/// the 6203's BPFO (the PSD of periodic impacts is a line comb BPFO apart, so a peak is
/// known to about that) and with the damping ratio of the decay fit within 5 %.
#[test]
fn fan_end_resonances_are_where_the_identification_puts_them() {
    let Some((dir, extra)) = fan_end_dirs() else {
        return;
    };
    let healthy = healthy_fe(&dir);
    let faulty = io::read_npz(extra.join("1797_OR_at6_7_FE.npz"), "FE").unwrap();
    let found = identify::resonances(
        &faulty,
        &healthy,
        RIG_SAMPLE_RATE_HZ,
        &ResonanceSearch::default(),
    )
    .unwrap();
    let bpfo = catalogue::lookup("6203")
        .unwrap()
        .fault_frequencies_hz(RIG_RPM / 60.0)
        .unwrap()
        .bpfo;
    let mut preset: Vec<(f64, f64)> = FE_RESONANCES.iter().map(|&(_, f, z)| (f, z)).collect();
    preset.push((FE_HOUSING_FREQUENCY_HZ, FE_HOUSING_DAMPING_RATIO));
    assert_eq!(found.len(), preset.len(), "{found:?}");
    assert!(
        (found[0].frequency_hz - FE_RESONANCES[0].1).abs() < bpfo / 2.0,
        "dominant band at {} Hz, preset {} Hz",
        found[0].frequency_hz,
        FE_RESONANCES[0].1
    );
    for r in &found {
        let (f, z) = preset
            .iter()
            .copied()
            .min_by(|a, b| {
                (a.0 - r.frequency_hz)
                    .abs()
                    .total_cmp(&(b.0 - r.frequency_hz).abs())
            })
            .unwrap();
        assert!(
            (r.frequency_hz - f).abs() < bpfo / 2.0,
            "{} Hz vs preset {f} Hz",
            r.frequency_hz
        );
        assert!(
            (r.damping_ratio / z - 1.0).abs() < 0.05,
            "{} Hz: zeta {} vs preset {z}",
            r.frequency_hz,
            r.damping_ratio
        );
    }
}

/// The fan-end noise density is the one `1797_Normal` FE gives (white noise with its
/// RMS at 12 kHz, within 1 %), and white noise of that density has the record's RMS.
#[test]
fn fan_end_noise_density_is_identified_from_the_healthy_fe_record() {
    let Some((dir, _)) = fan_end_dirs() else {
        return;
    };
    let x = healthy_fe(&dir);
    let rho = identify::noise_density(&x, RIG_SAMPLE_RATE_HZ).unwrap() * 9.80665;
    assert!(
        (FE_NOISE_DENSITY_M_S2 / rho - 1.0).abs() < 0.01,
        "preset {FE_NOISE_DENSITY_M_S2} vs identified {rho} (m/s²)/√Hz"
    );
    let sigma_g = FE_NOISE_DENSITY_M_S2 * (RIG_SAMPLE_RATE_HZ / 2.0).sqrt() / 9.80665;
    assert!(
        (sigma_g / rms(&x) - 1.0).abs() < 0.01,
        "{sigma_g} g vs {} g",
        rms(&x)
    );
}

/// The measured outer-race record of the 6203 (`1797_OR_at6_7_FE`, channel FE): its
/// envelope spectrum, demodulated in the band of the dominant identified resonance
/// (±500 Hz), holds a line at CWRU's BPFO of the 6203 (3.0530 × shaft, within the 1 %
/// search window) standing 10 dB over its background — and no such line at the drive-end
/// 6205's BPFO (3.5848 × shaft), so the line tells the two bearings apart.
#[test]
fn outer_race_fe_record_shows_the_6203s_bpfo() {
    let Some((_, extra)) = fan_end_dirs() else {
        return;
    };
    let x = io::read_npz(extra.join("1797_OR_at6_7_FE.npz"), "FE").unwrap();
    let f0 = FE_RESONANCES[0].1;
    let analysis = EnvelopeAnalysis::new()
        .with_band(f0 - 500.0, f0 + 500.0)
        .unwrap();
    let shaft_hz = RIG_RPM / 60.0;
    let level_at = |name: &str| {
        let lines = catalogue::lookup(name)
            .unwrap()
            .fault_frequencies_hz(shaft_hz)
            .unwrap();
        let r = analysis.run(&x, RIG_SAMPLE_RATE_HZ, &lines).unwrap();
        let l = *r.line(Line::Bpfo).unwrap();
        (l, lines.bpfo)
    };
    let (fe, bpfo) = level_at("6203");
    assert!((bpfo / shaft_hz - 3.0530).abs() < 1e-3);
    assert!(
        (fe.detected_hz / bpfo - 1.0).abs() < 0.01,
        "line at {} Hz, BPFO {bpfo} Hz",
        fe.detected_hz
    );
    assert!(fe.level_db > 10.0, "6203 BPFO line {} dB", fe.level_db);
    let (de, _) = level_at("6205");
    eprintln!(
        "6203 BPFO line {:.2} Hz, {:.1} dB; 6205 BPFO {:.1} dB",
        fe.detected_hz, fe.level_db, de.level_db
    );
    assert!(
        de.level_db < fe.level_db - 10.0,
        "6205 BPFO {} dB vs 6203 {} dB",
        de.level_db,
        fe.level_db
    );
}

/// A bad housing mass is a typed error naming it.
#[test]
fn bad_fan_end_housing_mass_names_the_parameter() {
    for m in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let e = fan_end_housing_of_mass(m).unwrap_err();
        assert!(
            matches!(&e, Error::Model(_)) && e.to_string().contains("housing_mass_kg"),
            "{m}: {e}"
        );
    }
}
