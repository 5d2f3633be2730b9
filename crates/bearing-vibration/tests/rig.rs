//! The `cwru_rig` preset and the measurement chain: the diagnosis of simulated records
//! (healthy → none, outer-race pit at 6:00 → outer, inner-race pit → inner, ball pit →
//! ball, with the preset's default noise), determinism of the noise, typed errors of every new
//! parameter, and the preset's identified numbers against the shared records.
//!
//! The diagnosis tests check physics, not tuned numbers: the verdict of the project's
//! rule (thresholds set by noise statistics, `docs/diagnostics.md`) on a 1 s record.

mod common;
use common::cwru_dir;

use bearing_vibration::bearing_model::{Fault, Race};
use bearing_vibration::diagnostics::diagnosis::{DiagnosisConfig, Verdict};
use bearing_vibration::measurement::{Background, MeasurementChain, NoiseLevel, SensorBand};
use bearing_vibration::rig::Error;
use bearing_vibration::rig::{
    edm_fault, edm_pit, identify, CwruRig, RigDynamics, RIG_RPM, RIG_SAMPLE_RATE_HZ,
};
use bearing_vibration::{io, study};

fn verdict(fault: Option<Fault>) -> (Verdict, String) {
    verdict_of(CwruRig::new().with_fault(fault))
}

fn verdict_of(rig: CwruRig) -> (Verdict, String) {
    let rec = rig.simulate().unwrap();
    let g = study::cwru_drive_end().unwrap();
    let d = study::diagnose_signal(
        &rec.sensor_g,
        RIG_SAMPLE_RATE_HZ,
        RIG_RPM,
        &g,
        &DiagnosisConfig::default(),
    )
    .unwrap();
    (d.verdict, d.summary)
}

#[test]
fn healthy_rig_is_diagnosed_none() {
    let (v, why) = verdict(None);
    assert_eq!(v, Verdict::None, "{why}");
}

#[test]
fn outer_race_pit_in_the_load_zone_is_diagnosed_outer() {
    let (v, why) = verdict(edm_fault(Race::Outer, 270.0, 0.007).ok());
    assert_eq!(v, Verdict::Outer, "{why}");
}

/// The pit at 3:00 (0°) pushes the ring along x. Through the rig's coupled housing
/// (resonance links with principal axes at 55°, `docs/model.md` §20) the vertical sensor
/// diagnoses it outer; with isotropic links, whose x and y motions are uncoupled, the
/// same pit and sensor give nothing, and only a horizontal sensor sees it
/// (`docs/validation.md`, "Angular position").
#[test]
fn a_pit_at_3_00_reaches_the_vertical_sensor_through_the_coupled_housing() {
    let at_3 = CwruRig::new().with_fault(edm_fault(Race::Outer, 0.0, 0.007).unwrap());
    assert_eq!(at_3.sensor_direction_deg(), 90.0);
    let (v, why) = verdict_of(at_3.clone());
    assert_eq!(v, Verdict::Outer, "coupled housing, vertical sensor: {why}");
    let isotropic = RigDynamics::drive_end()
        .with_resonance_frequency_ratio(1.0)
        .unwrap();
    let uncoupled = at_3.with_dynamics(isotropic);
    let (v, why) = verdict_of(uncoupled.clone().with_sensor_direction_deg(0.0).unwrap());
    assert_eq!(
        v,
        Verdict::Outer,
        "isotropic links, horizontal sensor: {why}"
    );
    let (v, why) = verdict_of(uncoupled);
    assert_eq!(v, Verdict::None, "isotropic links, vertical sensor: {why}");
}

/// The three clock positions against the shared records (`docs/identification.md`,
/// step 8): the preset's 3:00/6:00 and 12:00/6:00 BPFO line ratios (the position study's
/// line, 2 s noise-free records) lie within the range of the measured ratios over the
/// five 2-s segments of the 10-s records, and its 6:00 RMS within 15 % of the measured
/// one (the level the housing mass calibrates). The clearance was identified from the
/// 12:00/6:00 ratio of the first segment and the coupling from the 3:00 and 6:00 records'
/// first segment; the other four segments are not used by the identification.
#[test]
fn clock_position_ratios_land_in_the_measured_range() {
    use bearing_vibration::rig::positions::{simulate_positions, twelve_over_six, PositionFigures};
    let Some(dir) = cwru_dir() else { return };
    let fs = RIG_SAMPLE_RATE_HZ;
    let rec = |n: &str| io::read_npz(dir.join(format!("{n}.npz")), "DE").unwrap();
    let (six, three, twelve) = (
        rec("1797_OR_at6_7_DE12"),
        rec("1797_OR_at3_7_DE12"),
        rec("1797_OR_at12_7_DE12"),
    );
    let healthy = io::read_npz(dir.join("1797_Normal.npz"), "DE").unwrap();
    let healthy = bearing_vibration::diagnostics::resample::decimate(&healthy, 4).unwrap();
    let h_rms = (healthy.iter().map(|v| v * v).sum::<f64>() / healthy.len() as f64).sqrt();
    let n = (2.0 * fs) as usize;
    let segments: Vec<[PositionFigures; 3]> = (0..5)
        .map(|k| {
            let f = |x: &[f64]| {
                PositionFigures::of(&x[k * n..(k + 1) * n], fs, RIG_RPM, h_rms).unwrap()
            };
            [f(&six), f(&three), f(&twelve)]
        })
        .collect();
    let range = |r: &dyn Fn(&[PositionFigures; 3]) -> f64| {
        segments
            .iter()
            .map(r)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                (lo.min(v), hi.max(v))
            })
    };
    let three_over_six = |f: &[PositionFigures; 3]| f[1].line_g / f[0].line_g;
    let sim = simulate_positions(&CwruRig::new().with_duration_s(2.1).unwrap()).unwrap();
    for (name, ratio, (lo, hi)) in [
        ("3:00/6:00", three_over_six(&sim), range(&three_over_six)),
        ("12:00/6:00", twelve_over_six(&sim), range(&twelve_over_six)),
    ] {
        eprintln!("{name}: simulated {ratio:.3}, measured {lo:.3}-{hi:.3}");
        assert!(
            lo <= ratio && ratio <= hi,
            "{name}: simulated {ratio:.3}, measured {lo:.3}-{hi:.3}"
        );
    }
    let measured_rms = segments[0][0].rms_g;
    assert!(
        (sim[0].rms_g / measured_rms - 1.0).abs() < 0.15,
        "6:00 RMS {} g against {measured_rms} g",
        sim[0].rms_g
    );
}

/// A ball pit (each CWRU size, default seeds and noise): the simulated envelope
/// spectrum is the ball's lattice `m BSF + k FTF` with cage-rate sidebands up to
/// `|k|` ≈ 6 (`docs/validation.md`, "Detectability"), some of them in the race combs'
/// search bands (`2 BSF + 2 FTF` at +1.75 % of BPFI); the diagnosis names the ball,
/// not a race (before the image rule of `docs/diagnostics.md` step 6 took the ball's
/// modulation into account, the 0.014 in record was called inner).
#[test]
fn ball_pit_is_diagnosed_ball_not_a_race() {
    for size_in in [0.007, 0.014, 0.021] {
        let (v, why) = verdict(edm_fault(Race::Ball { ball: 0 }, 0.0, size_in).ok());
        assert_eq!(v, Verdict::Ball, "{size_in} in: {why}");
    }
}

#[test]
fn inner_race_pit_is_diagnosed_inner() {
    let (v, why) = verdict(edm_fault(Race::Inner, 270.0, 0.007).ok());
    assert_eq!(v, Verdict::Inner, "{why}");
}

#[test]
fn same_seed_same_record_other_seed_other_noise() {
    let rig = CwruRig::new()
        .with_fault(edm_fault(Race::Outer, 270.0, 0.007).unwrap())
        .with_duration_s(0.3)
        .unwrap();
    let a = rig.clone().with_seed(1).simulate().unwrap();
    let b = rig.clone().with_seed(1).simulate().unwrap();
    let c = rig.clone().with_seed(2).simulate().unwrap();
    let bits = |x: &[f64]| x.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&a.sensor_g), bits(&b.sensor_g));
    assert_eq!(
        a.signal, c.signal,
        "the simulation does not depend on the noise seed"
    );
    let differ = a
        .sensor_g
        .iter()
        .zip(&c.sensor_g)
        .filter(|(x, y)| x != y)
        .count();
    assert_eq!(differ, a.sensor_g.len(), "every sample gets other noise");
    // the noise is the difference; its σ is the preset's density × √(fs/2), in g
    let d: Vec<f64> = a
        .sensor_g
        .iter()
        .zip(&c.sensor_g)
        .map(|(x, y)| x - y)
        .collect();
    let rms = (d.iter().map(|v| v * v).sum::<f64>() / d.len() as f64).sqrt();
    let sigma_g = CwruRig::NOISE_DENSITY_M_S2 * (RIG_SAMPLE_RATE_HZ / 2.0).sqrt() / 9.80665;
    // difference of two independent noises: σ√2; 2 400 samples → 1.5 % standard error
    assert!(
        (rms / (sigma_g * 2f64.sqrt()) - 1.0).abs() < 0.1,
        "{rms} vs {sigma_g}"
    );
}

fn name_of(e: Error) -> &'static str {
    e.parameter_name()
        .unwrap_or_else(|| panic!("not a parameter error: {e}"))
}

#[test]
fn bad_parameters_give_typed_errors_naming_them() {
    assert_eq!(
        name_of(NoiseLevel::snr_db(f64::NAN).unwrap_err()),
        "noise_snr_db"
    );
    assert_eq!(
        name_of(NoiseLevel::density(-1.0).unwrap_err()),
        "noise_density"
    );
    assert_eq!(
        name_of(SensorBand::lowpass(0.0).unwrap_err()),
        "sensor_high_hz"
    );
    assert_eq!(
        name_of(SensorBand::bandpass(-5.0, 10.0).unwrap_err()),
        "sensor_low_hz"
    );
    assert_eq!(
        name_of(
            SensorBand::lowpass(100.0)
                .unwrap()
                .with_order(9)
                .unwrap_err()
        ),
        "sensor_order"
    );
    assert_eq!(name_of(edm_pit(0.0).unwrap_err()), "size_in");
    assert_eq!(name_of(edm_pit(f64::INFINITY).unwrap_err()), "size_in");
    let rig = CwruRig::new();
    assert_eq!(
        name_of(rig.clone().with_duration_s(-1.0).unwrap_err()),
        "duration_s"
    );
    assert_eq!(
        name_of(rig.clone().with_duration_s(0.15).unwrap_err()),
        "duration_s"
    );
    assert_eq!(
        name_of(rig.clone().with_sensor_direction_deg(f64::NAN).unwrap_err()),
        "sensor_direction_deg"
    );
    assert_eq!(
        name_of(edm_fault(Race::Inner, 270.0, -0.007).unwrap_err()),
        "size_in"
    );
    assert_eq!(
        name_of(edm_fault(Race::Outer, f64::NAN, 0.007).unwrap_err()),
        "defect_deg"
    );
    // SNR of a zero signal has no reference
    let chain = MeasurementChain::new().with_noise(NoiseLevel::snr_db(10.0).unwrap());
    assert_eq!(
        name_of(chain.apply(&[0.0; 100], 1000.0).unwrap_err()),
        "noise_snr_db"
    );
    assert_eq!(name_of(chain.apply(&[], 1000.0).unwrap_err()), "signal");
    assert_eq!(
        name_of(chain.apply(&[1.0; 10], -1.0).unwrap_err()),
        "sample_rate_hz"
    );
    // background: rate not an integer multiple, too short, unreadable scale
    let b = Background::from_samples(vec![0.0; 100], 44_100.0, "test").unwrap();
    let chain = MeasurementChain::new().with_background(b);
    assert_eq!(
        name_of(chain.apply(&[1.0; 10], 12_000.0).unwrap_err()),
        "background"
    );
    assert_eq!(
        name_of(Background::read("x.npz", None, 12_000.0, 0.0).unwrap_err()),
        "background_scale"
    );
    // and the measured record never holds NaN for valid input
    let ok = MeasurementChain::new()
        .with_noise(NoiseLevel::snr_db(-15.0).unwrap())
        .apply(&[1.0, -1.0, 0.5], 1000.0)
        .unwrap();
    assert!(ok.samples.iter().all(|v| v.is_finite()));
}

/// The preset's noise density is the one `1797_Normal` gives by the documented
/// identification (white noise with its RMS after decimation to 12 kHz).
#[test]
fn preset_noise_density_is_identified_from_the_healthy_record() {
    let Some(dir) = cwru_dir() else { return };
    let x = io::read_npz(dir.join("1797_Normal.npz"), "DE").unwrap();
    let x = bearing_vibration::diagnostics::resample::decimate(&x, 4).unwrap();
    let rho_g = identify::noise_density(&x, RIG_SAMPLE_RATE_HZ).unwrap();
    let rho = rho_g * 9.80665;
    assert!(
        (CwruRig::NOISE_DENSITY_M_S2 / rho - 1.0).abs() < 0.01,
        "preset {} vs identified {rho} (m/s²)/√Hz",
        CwruRig::NOISE_DENSITY_M_S2
    );
}

/// A background recording at 48 kHz is decimated to 12 kHz and added sample for sample.
#[test]
fn background_recording_is_resampled_and_added() {
    let Some(dir) = cwru_dir() else { return };
    let path = dir.join("1797_Normal.npz");
    let b = Background::read_cwru_spec(&format!("{}:DE", path.display()), 12_000.0).unwrap();
    assert_eq!(b.sample_rate_hz(), 48_000.0);
    let n = 6000;
    let chain = MeasurementChain::new().with_background(b.clone());
    let zero = vec![0.0; n];
    let y = chain.apply(&zero, 12_000.0).unwrap().samples;
    let x = io::read_npz(&path, "DE").unwrap();
    let want = bearing_vibration::diagnostics::resample::decimate(&x, 4).unwrap();
    // away from the end of the decimated segment the samples agree with decimating all
    for k in 0..n - 100 {
        assert!((y[k] / 9.80665 - want[k]).abs() < 1e-9, "sample {k}");
    }
}

/// The rough surfaces (`docs/model.md` §18, `docs/identification.md` step 6): at the
/// roughness fitted to the healthy record's level (0.0043 µm with the coupled housing and
/// the preload of step 8; 0.006 µm before them), the noiseless healthy rig's
/// share of power in 2–5 kHz is a prediction, and lands within 10 points of the measured
/// record's; with smooth surfaces the noiseless rig has almost nothing there. Its level
/// is within 20 % of the measured (the fit, with the seed's spread).
#[test]
fn rough_surfaces_give_the_healthy_record_its_resonance_band() {
    let Some(dir) = cwru_dir() else { return };
    let x = io::read_npz(dir.join("1797_Normal.npz"), "DE").unwrap();
    let x = bearing_vibration::diagnostics::resample::decimate(&x, 4).unwrap();
    let band = bearing_vibration::rig::compare::RESONANCE_BAND_HZ;
    let measured = identify::summarize(&x, RIG_SAMPLE_RATE_HZ, band.0, band.1).unwrap();
    let healthy = |rms_um: f64| {
        let rec = CwruRig::new()
            .with_duration_s(1.1)
            .unwrap()
            .with_roughness_um(rms_um)
            .unwrap()
            .with_chain(MeasurementChain::new())
            .simulate()
            .unwrap();
        identify::summarize(&rec.sensor_g, RIG_SAMPLE_RATE_HZ, band.0, band.1).unwrap()
    };
    let rough = healthy(0.0043);
    assert!(
        (rough.band_power_fraction - measured.band_power_fraction).abs() < 0.10,
        "2–5 kHz share: simulated {} vs measured {}",
        rough.band_power_fraction,
        measured.band_power_fraction
    );
    assert!(
        (rough.rms / measured.rms - 1.0).abs() < 0.2,
        "rms {} g vs measured {} g",
        rough.rms,
        measured.rms
    );
    let smooth = healthy(0.0);
    assert!(smooth.rms < 0.2 * rough.rms, "smooth {} g", smooth.rms);
}
