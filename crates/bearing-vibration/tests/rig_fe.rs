//! The fan end of the CWRU rig (`cwru_rig_fe`): its identified numbers against the
//! shared fan-end records (`docs/identification.md`, "The fan end"), the 6203's BPFO in
//! a measured and a simulated outer-race record, and typed errors.
//!
//! The real-data tests read `../shared/data/cwru` and `../shared/data/cwru-extra`; when
//! they are missing they print why and pass, except under `CI=true`, where they fail.

mod common;
use common::cwru_dir;

use bearing_vibration::bearing_model::Race;
use bearing_vibration::bearing_simulation::Error as SimulationError;
use bearing_vibration::diagnostics::diagnosis::{DiagnosisConfig, Verdict};
use bearing_vibration::measurement::NoiseLevel;
use bearing_vibration::prelude::{catalogue, io, study, EnvelopeAnalysis, Line};
use bearing_vibration::rig::fan_end::{
    fan_end_housing_of_mass, FE_HOUSING_DAMPING_RATIO, FE_HOUSING_FREQUENCY_HZ, FE_HOUSING_MASS_KG,
    FE_LOAD_N, FE_NOISE_DENSITY_M_S2, FE_RESONANCES, FE_SENSOR_DIRECTION_DEG,
};
use bearing_vibration::rig::identify::{self, ResonanceSearch};
use bearing_vibration::rig::{
    edm_fault, CwruRig, Error, RigDynamics, RigEnd, RIG_RPM, RIG_SAMPLE_RATE_HZ,
};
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
            matches!(&e, Error::Simulation(SimulationError::Model(_)))
                && e.to_string().contains("housing_mass_kg"),
            "{m}: {e}"
        );
    }
}

/// The fan-end rig is the 6203 with the fan end's dynamics, load, noise and channel; the
/// drive end built through [`RigEnd`] is `CwruRig::new()`, record for record.
#[test]
fn fan_end_rig_is_the_6203_in_the_fan_end_housing() {
    let fe = CwruRig::fan_end();
    assert_eq!(fe.end(), RigEnd::FanEnd);
    assert_eq!(fe.end().channel(), "FE");
    assert_eq!(RigEnd::from_preset("cwru_rig_fe"), Some(RigEnd::FanEnd));
    assert_eq!(RigEnd::from_preset("CWRU-rig"), Some(RigEnd::DriveEnd));
    assert_eq!(RigEnd::from_preset("cwru_6203"), None);
    assert_eq!(fe.scenario().unwrap().bearing().name(), "cwru_6203");
    assert_eq!(fe.load_n(), FE_LOAD_N);
    assert_eq!(fe.dynamics(), &RigDynamics::fan_end());
    assert_eq!(fe.sensor_direction_deg(), FE_SENSOR_DIRECTION_DEG);
    assert_eq!(
        fe.chain().noise(),
        Some(NoiseLevel::Density(FE_NOISE_DENSITY_M_S2))
    );
    assert_eq!(fe.metadata()["preset"], "cwru_rig_fe");
    let d = RigDynamics::fan_end();
    assert_eq!(d.housing_mass_kg(), FE_HOUSING_MASS_KG);
    assert_eq!(d.housing_frequency_hz(), FE_HOUSING_FREQUENCY_HZ);
    assert_eq!(d.resonances(), FE_RESONANCES.to_vec());
    let short = |r: CwruRig| r.with_duration_s(0.25).unwrap().simulate().unwrap();
    let de = short(CwruRig::for_end(RigEnd::DriveEnd));
    let new = short(CwruRig::new());
    assert_eq!(de.sensor_g, new.sensor_g);
    assert_eq!(CwruRig::new().metadata()["preset"], "cwru_rig");
}

/// The simulated healthy fan end (the 6203's own response plus the preset's noise) has
/// the RMS of `1797_Normal` FE at 12 kHz within 5 %: the RMS of 12 000 samples of white
/// noise scatters by `1/√(2N)` = 0.65 % (3σ ≈ 2 %), and the healthy bearing's response,
/// adding in quadrature, may add up to 3 %.
#[test]
fn fan_end_healthy_record_has_the_rms_of_1797_normal_fe() {
    let Some((dir, _)) = fan_end_dirs() else {
        return;
    };
    let measured = rms(&healthy_fe(&dir)[..12_000]);
    let rec = CwruRig::fan_end().simulate().unwrap();
    let simulated = rms(&rec.sensor_g);
    eprintln!("healthy fan end: simulated {simulated:.5} g, 1797_Normal FE {measured:.5} g");
    assert!(
        (simulated / measured - 1.0).abs() < 0.05,
        "simulated {simulated} g vs 1797_Normal FE {measured} g"
    );
}

/// A simulated outer-race pit at 6:00 in the fan end: demodulated in the dominant
/// identified band, its envelope spectrum has the line at CWRU's BPFO of the 6203
/// (3.0530 × shaft) within the 1 % search window, 10 dB over its background, and the
/// project's diagnosis with the 6203's geometry names the outer race. The record's
/// strongest band above 1 kHz is the identified dominant resonance (within ±300 Hz, the
/// search's separation of modes). The record is 2 s long, as `sim_vs_measured`'s: at 1 s
/// (1 Hz bins) the 6203's BPFO, 91.44 Hz, falls between two bins and the diagnosis's
/// comb estimate (91.0 Hz) misses the harmonics, though each stands 27–35 dB high.
#[test]
fn fan_end_outer_race_record_shows_the_6203s_bpfo_in_the_identified_band() {
    let rec = CwruRig::fan_end()
        .with_fault(edm_fault(Race::Outer, 270.0, 0.007).unwrap())
        .with_duration_s(2.1)
        .unwrap()
        .simulate()
        .unwrap();
    let x = &rec.sensor_g;
    let shaft_hz = RIG_RPM / 60.0;
    let g = catalogue::lookup("6203").unwrap();
    let lines = g.fault_frequencies_hz(shaft_hz).unwrap();
    let f0 = FE_RESONANCES[0].1;
    let r = EnvelopeAnalysis::new()
        .with_band(f0 - 500.0, f0 + 500.0)
        .unwrap()
        .run(x, RIG_SAMPLE_RATE_HZ, &lines)
        .unwrap();
    let l = r.line(Line::Bpfo).unwrap();
    assert!(
        (l.detected_hz / (3.0530 * shaft_hz) - 1.0).abs() < 0.01,
        "line at {} Hz",
        l.detected_hz
    );
    assert!(l.level_db > 10.0, "BPFO line {} dB", l.level_db);
    let d = study::diagnose_signal(
        x,
        RIG_SAMPLE_RATE_HZ,
        RIG_RPM,
        &g,
        &DiagnosisConfig::default(),
    )
    .unwrap();
    assert_eq!(d.verdict, Verdict::Outer, "{}", d.summary);
    let p = identify::psd(x, RIG_SAMPLE_RATE_HZ).unwrap();
    let peak = (0..p.values.len())
        .filter(|&k| p.frequency(k) >= 1000.0)
        .max_by(|&a, &b| p.values[a].total_cmp(&p.values[b]))
        .map(|k| p.frequency(k))
        .unwrap();
    eprintln!(
        "simulated FE outer 6:00: BPFO {:.2} Hz {:.1} dB, PSD peak {peak:.0} Hz",
        l.detected_hz, l.level_db
    );
    assert!((peak - f0).abs() < 300.0, "PSD peak {peak} Hz vs {f0} Hz");
}

/// Bad settings of the fan-end rig are typed errors naming the parameter.
#[test]
fn bad_fan_end_rig_settings_name_the_parameter() {
    let name = |e: Error| e.parameter_name().map(str::to_owned);
    let fe = CwruRig::fan_end;
    assert_eq!(
        name(fe().with_load_n(-1.0).unwrap_err()).as_deref(),
        Some("load_n")
    );
    assert_eq!(
        name(fe().with_duration_s(f64::NAN).unwrap_err()).as_deref(),
        Some("duration_s")
    );
    assert_eq!(
        name(edm_fault(Race::Outer, 270.0, -0.007).unwrap_err()).as_deref(),
        Some("size_in")
    );
    assert_eq!(
        name(
            RigDynamics::fan_end()
                .with_housing_mass_kg(0.0)
                .unwrap_err()
        )
        .as_deref(),
        Some("housing_mass_kg")
    );
}
