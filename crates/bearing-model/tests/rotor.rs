//! The rotor's forces against the closed form of a forced oscillator.
//!
//! Far below the bearing's own resonance (kHz) the inner race follows a slow force `F`
//! quasi-statically: its vertical displacement is `F_y / K_yy`, corrected by the dynamic
//! factor `1 / (1 − M ω² / K_yy)` of a mass `M` on the spring `K_yy` (any vibrations text,
//! e.g. Rao, *Mechanical Vibrations*, §3.3), so the vertical acceleration's line at `ω` has
//! the amplitude `ω² F_y / (K_yy − M ω²)`. `K_yy` comes from an independent path, the
//! static equilibrium under the load `W ± ΔW`, averaged as `⟨1/K⟩` over the cage positions
//! of one ball pitch (the stiffness varies with the balls' positions, the "varying
//! compliance"; a slow force sees its mean compliance).
use bearing_kinematics::units;
use bearing_model::{presets, simulate, BearingModel, Rotor};
use std::f64::consts::PI;

/// The mean vertical compliance `⟨1/K_yy⟩` of `model` at its load `W` (m/N), from the
/// static equilibria at `W ± ΔW` over 8 cage positions of one ball pitch.
fn mean_vertical_compliance(model: &BearingModel) -> f64 {
    let w = model.load_n();
    let dw = 0.01 * w;
    let y_at = |load: f64, cage: f64| {
        let m = model
            .to_builder()
            .with_load_n(load)
            .unwrap()
            .build()
            .unwrap();
        m.static_equilibrium_at(cage).unwrap().state[1]
    };
    let pitch = 2.0 * PI / model.n_balls() as f64;
    let n = 8;
    (0..n)
        .map(|k| {
            let cage = pitch * k as f64 / n as f64;
            // y falls (more negative) as the downward load grows
            (y_at(w - dw, cage) - y_at(w + dw, cage)) / (2.0 * dw)
        })
        .sum::<f64>()
        / n as f64
}

/// The amplitude of the line at `f` Hz of `x` sampled at `fs` (Hann window, exact bin).
fn line_amplitude(x: &[f64], fs: f64, f: f64) -> f64 {
    let n = x.len();
    let (mut re, mut im, mut wsum) = (0.0, 0.0, 0.0);
    for (k, v) in x.iter().enumerate() {
        let w = 0.5 - 0.5 * (2.0 * PI * k as f64 / n as f64).cos();
        let ph = 2.0 * PI * f * k as f64 / fs;
        re += w * v * ph.cos();
        im += w * v * ph.sin();
        wsum += w;
    }
    2.0 * re.hypot(im) / wsum
}

#[test]
fn unbalance_misalignment_and_the_pull_give_the_forced_response() {
    let rpm = 1800.0; // 30 Hz: whole periods of 30, 60, 100 and 120 Hz in the window
    let omega = units::rpm_to_rad_per_s(rpm);
    let (f_u, f_m, f_m4, f_e) = (20.0, 12.0, 6.0, 8.0); // N, small beside W = 1000 N
    let rotor = Rotor::default()
        .with_unbalance_kg_m(f_u / (omega * omega))
        .unwrap()
        .with_misalignment_n(f_m, f_m4)
        .unwrap()
        .with_mains_pull(50.0, f_e)
        .unwrap()
        .with_mains_direction_deg(90.0)
        .unwrap();
    let base = presets::cwru_6205_builder()
        .unwrap()
        .with_shaft_speed_rad_s(omega)
        .unwrap();
    let model = base.clone().with_rotor(rotor).unwrap().build().unwrap();
    let compliance = mean_vertical_compliance(&model);
    let fs = 20_000.0;
    let run = simulate(&model, 1.2, fs).unwrap();
    // the start transient (the forces switched on at t = 0) rings down in the first 0.2 s
    let ay = &run.ay[(0.2 * fs) as usize..(1.2 * fs) as usize];
    let m = model.inner_mass_kg();
    let lines = [(30.0, f_u), (60.0, f_m), (100.0, f_e), (120.0, f_m4)].map(|(f_hz, force)| {
        let w = 2.0 * PI * f_hz;
        (f_hz, w * w * force / (1.0 / compliance - m * w * w))
    });
    for (f_hz, want) in lines {
        let got = line_amplitude(ay, fs, f_hz);
        eprintln!("{f_hz} Hz: {got:.4e} m/s², closed form {want:.4e} m/s²");
        // neglected: the force's second order in F/W (≤ 2 %·2 % here) and the balls'
        // inertia (their modes are tens of kHz): 1 % is ample and still fails on a
        // wrong sign, factor or frequency
        assert!(
            (got / want - 1.0).abs() < 0.01,
            "{f_hz} Hz: {got} m/s² vs closed form {want} m/s²"
        );
    }
    // and the model without a rotor has next to nothing there (its varying compliance's
    // lines leak a little): each line is the rotor's
    let quiet = simulate(&base.build().unwrap(), 1.2, fs).unwrap();
    let ay0 = &quiet.ay[(0.2 * fs) as usize..(1.2 * fs) as usize];
    for (f_hz, want) in lines {
        let floor = line_amplitude(ay0, fs, f_hz);
        assert!(floor < 1e-2 * want, "{f_hz} Hz: {floor} vs the line {want}");
    }
}

#[test]
fn a_rotor_without_forces_is_the_model_without_a_rotor_to_the_bit() {
    let base = presets::cwru_6205_builder()
        .unwrap()
        .with_defect(presets::paper_defect(1.5 * PI).unwrap())
        .unwrap();
    let a = simulate(&base.clone().build().unwrap(), 0.02, 20_000.0).unwrap();
    let none = Rotor::default().with_mains_pull(60.0, 0.0).unwrap();
    let model = base.with_rotor(none).unwrap().build().unwrap();
    assert!(model.rotor().is_none());
    let b = simulate(&model, 0.02, 20_000.0).unwrap();
    assert_eq!(a.ay, b.ay);
}
