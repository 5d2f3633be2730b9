//! The scenario's defects on every race, speed profiles, slip and seed: validation at the
//! user's edge (rpm, percent, degrees), the shaft angle of a ramp against its closed form,
//! determinism per seed, and the metadata a run's file carries.
use bearing_vibration::bearing_model::{EdgeRadius, HalfSine, ModelError, Race};
use bearing_vibration::prelude::*;
use bearing_vibration::{bearing_kinematics::ParameterError, bearing_simulation::Error};

fn base() -> Scenario {
    Scenario::new(Bearing::Cwru6205)
        .unwrap()
        .with_duration_s(0.06)
        .unwrap()
        .with_sample_rate_hz(20_000.0)
        .unwrap()
}

fn parameter_name(e: Error) -> &'static str {
    match e {
        Error::Parameter(ParameterError { name, .. }) => name,
        Error::Model(ModelError::Parameter(ParameterError { name, .. })) => name,
        other => panic!("not a parameter error: {other:?}"),
    }
}

#[test]
fn setters_name_the_bad_parameter() {
    assert_eq!(
        parameter_name(base().with_slip_percent(-1.0).unwrap_err()),
        "slip_percent"
    );
    assert_eq!(
        parameter_name(base().with_slip_percent(11.0).unwrap_err()),
        "slip_percent"
    );
    assert_eq!(
        parameter_name(base().with_rpm_ramp(1000.0, 2000.0, 0.0).unwrap_err()),
        "ramp_duration_s"
    );
    assert_eq!(
        parameter_name(base().with_rpm_samples(&[(0.0, 1000.0)]).unwrap_err()),
        "speed_samples"
    );
    assert_eq!(
        parameter_name(base().with_rpm_fluctuation(1000.0, -5.0, 2.0).unwrap_err()),
        "fluctuation_amplitude_rad_s"
    );
    // a ball the bearing does not have is named when the model is built
    let s = base()
        .with_defect(
            Race::Ball { ball: 9 },
            0.0,
            HalfSine::new(1e-3, 1e-5).unwrap(),
        )
        .unwrap();
    assert_eq!(parameter_name(s.model().unwrap_err()), "defect_ball");
}

#[test]
fn a_ramp_turns_the_shaft_by_its_integral_and_slip_repeats_per_seed() {
    // 1500 → 1800 rpm over the 0.06 s run, an inner-race spall and a ball pit, 1 % slip
    let (w0, w1, duration) = (
        1500.0 * std::f64::consts::PI / 30.0,
        1800.0 * std::f64::consts::PI / 30.0,
        0.06,
    );
    let s = base()
        .with_rpm_ramp(1500.0, 1800.0, duration)
        .unwrap()
        .with_defect(
            Race::Inner,
            270.0,
            EdgeRadius::new(2e-3, 0.1e-3, 0.2e-3).unwrap(),
        )
        .unwrap()
        .with_defect(
            Race::Ball { ball: 0 },
            0.0,
            HalfSine::new(1e-3, 2e-5).unwrap(),
        )
        .unwrap()
        .with_slip_percent(1.0)
        .unwrap()
        .with_seed(7)
        .unwrap();
    assert!(
        (s.shaft_rpm() - 1650.0).abs() < 1e-9,
        "mean speed {}",
        s.shaft_rpm()
    );
    let a = s.simulate().unwrap();
    assert_eq!(a.shaft_angle.len(), a.t.len());
    for (t, angle) in a.t.iter().zip(&a.shaft_angle) {
        let exact = w0 * t + 0.5 * (w1 - w0) / duration * t * t;
        assert!(
            (angle - exact).abs() < 1e-6,
            "θ_s({t}) = {angle}, closed form {exact}"
        );
    }
    let bits = |sig: &Signal| sig.ay.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
    assert_eq!(
        bits(&a),
        bits(&s.simulate().unwrap()),
        "same seed, same bits"
    );
    let other = s.clone().with_seed(8).unwrap().simulate().unwrap();
    assert_ne!(bits(&a), bits(&other), "another seed, another run");
    // slip 0 is the slip-free scenario, whatever the seed
    let plain = base().with_paper_defect_deg(270.0).unwrap();
    let zero = plain
        .clone()
        .with_slip_percent(0.0)
        .unwrap()
        .with_seed(99)
        .unwrap();
    assert_eq!(
        bits(&plain.simulate().unwrap()),
        bits(&zero.simulate().unwrap())
    );
}

#[test]
fn metadata_names_every_parameter_the_faults_and_the_version() {
    let s = base()
        .with_rpm_ramp(1500.0, 1800.0, 0.06)
        .unwrap()
        .with_defect(Race::Inner, 270.0, HalfSine::new(1e-3, 1e-5).unwrap())
        .unwrap()
        .with_defect(
            Race::Ball { ball: 3 },
            45.0,
            HalfSine::new(1e-3, 1e-5).unwrap(),
        )
        .unwrap()
        .with_slip_percent(1.5)
        .unwrap()
        .with_seed(11)
        .unwrap();
    let m = s.metadata();
    assert_eq!(m["version"], env!("CARGO_PKG_VERSION"));
    assert_eq!(m["faults"], serde_json::json!(["inner", "ball"]));
    assert_eq!(m["defects"][1]["ball"], 3);
    assert_eq!(m["defects"][1]["position_deg"], 45.0);
    assert_eq!(
        (m["slip_percent"].as_f64(), m["seed"].as_u64()),
        (Some(1.5), Some(11))
    );
    for key in [
        "bearing",
        "shaft_rpm",
        "speed_profile_rad_s",
        "load_n",
        "duration_s",
        "sample_rate_hz",
        "oversampling",
        "settle_s",
        "integrator",
    ] {
        assert!(!m[key].is_null(), "{key} missing from {m}");
    }
}

#[test]
fn housing_setters_name_the_bad_parameter() {
    assert_eq!(
        parameter_name(base().with_sensor_direction_deg(f64::NAN).unwrap_err()),
        "sensor_direction_deg"
    );
    let e = Housing::new(-1.0, 1e8, 0.0).unwrap_err();
    assert_eq!(parameter_name(Error::Model(e)), "housing_mass_kg");
    let e = Resonance::new(0.05, 3000.0, 1.5).unwrap_err();
    assert_eq!(parameter_name(Error::Model(e)), "resonance_damping_ratio");
    // a resonance needs a moving housing
    let r = Resonance::new(0.05, 3000.0, 0.05).unwrap();
    match base().with_resonance(r).unwrap_err() {
        Error::ResonanceWithoutHousing => {}
        other => panic!("{other:?}"),
    }
}

#[test]
fn a_housing_gives_the_sensor_channel_in_m_s2_and_g() {
    // rigid (the preset's default): no sensor channel, no housing in the metadata
    let spall = base().with_paper_defect_deg(270.0).unwrap();
    let rigid = spall.simulate().unwrap();
    assert!(rigid.sensor.is_none() && rigid.sensor_g().is_none());
    assert!(spall.metadata().get("housing").is_none());
    assert_eq!(spall.sensor_direction_deg(), None);
    // with a housing and a 3 kHz resonance, read along 90° (default) and along 0°
    let h = Housing::new(5.0, 2e8, 2e3).unwrap();
    let moving = spall
        .clone()
        .with_housing(h)
        .unwrap()
        .with_resonance(Resonance::new(0.05, 3000.0, 0.03).unwrap())
        .unwrap();
    assert_eq!(moving.sensor_direction_deg(), Some(90.0));
    let s = moving.simulate().unwrap();
    let v = s.sensor.as_ref().unwrap();
    assert_eq!(v.len(), s.ay.len());
    assert!(v.iter().all(|a| a.is_finite()));
    let rms = |v: &[f64]| (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt();
    assert!(rms(v) > 1e-3, "the spall must reach the sensor: {}", rms(v));
    let g = s.sensor_g().unwrap();
    for (a, b) in v.iter().zip(&g) {
        assert_eq!(*b, a / 9.806_65);
    }
    // the inner race's acceleration stays available (and differs from the rigid one)
    assert_eq!(s.ay.len(), rigid.ay.len());
    assert_ne!(s.ay, rigid.ay);
    let meta = moving.metadata();
    assert_eq!(meta["housing"]["mass_kg"], 5.0);
    assert_eq!(
        meta["housing"]["resonances"][0]["natural_frequency_hz"],
        3000.0
    );
    assert_eq!(meta["housing"]["sensor_direction_deg"], 90.0);
    // a horizontal sensor reads a different channel of the same run (same inner race)
    let horizontal = moving.with_sensor_direction_deg(0.0).unwrap();
    assert_eq!(horizontal.sensor_direction_deg(), Some(0.0));
    let sh = horizontal.simulate().unwrap();
    assert_eq!(sh.ay, s.ay);
    assert_ne!(sh.sensor, s.sensor);
    // and back to rigid
    let back = horizontal.with_rigid_housing().simulate().unwrap();
    assert_eq!(back, rigid);
}
