//! Dynamic response of the CWRU bearing with an outer-race spall.
//!
//! References: CWRU Bearing Data Center's published fault multiple BPFO = 3.5848 × shaft
//! frequency for the 6205-2RS JEM; the paper's and CWRU's observation that a defect in
//! the load zone (270°, 6:00) gives the strongest response. The envelope spectrum is a
//! plain FFT (Hilbert envelope via rustfft, `examples/common/envelope.rs`), not the
//! diagnostics crate.
use bearing_model::{presets, simulate, BearingModel};

// the examples' signal helpers (one copy for both); not every helper is used here
#[allow(dead_code)]
#[path = "../examples/common/envelope.rs"]
mod envelope;

const FS: f64 = 48_000.0;
const SKIP: f64 = 0.04; // start-up from the static state

fn with_defect(angle_deg: f64) -> BearingModel {
    presets::cwru_6205_builder()
        .unwrap()
        .with_defect(presets::paper_defect(angle_deg.to_radians()).unwrap())
        .unwrap()
        .build()
        .unwrap()
}

fn vertical_acceleration(m: &BearingModel, duration: f64) -> Vec<f64> {
    let out = simulate(m, duration, FS).unwrap();
    out.ay[(SKIP * FS) as usize..].to_vec()
}

#[test]
fn impacts_repeat_at_the_ball_pass_frequency() {
    let m = with_defect(270.0);
    let fs_shaft = 1797.0 / 60.0;
    assert!(
        (m.bpfo_hz() / fs_shaft - 3.5848).abs() < 1e-4,
        "BPFO multiple {}",
        m.bpfo_hz() / fs_shaft
    );
    let ay = vertical_acceleration(&m, 0.3);
    let peak = envelope::peak(&ay);
    // impact times: first sample above half the peak after a quiet gap of half a period
    let period = 1.0 / m.bpfo_hz();
    let gap = (0.5 * period * FS) as usize;
    let mut times = Vec::new();
    let mut last: Option<usize> = None;
    for (k, a) in ay.iter().enumerate() {
        if a.abs() > 0.5 * peak && last.is_none_or(|l| k - l > gap) {
            times.push(k as f64 / FS);
        }
        if a.abs() > 0.5 * peak {
            last = Some(k);
        }
    }
    assert!(times.len() >= 20, "found {} impacts", times.len());
    // typical interval = median (robust to an occasional extra detection at defect entry)
    let mut iv: Vec<f64> = times.windows(2).map(|w| w[1] - w[0]).collect();
    iv.sort_by(|a, b| a.total_cmp(b));
    let median = iv[iv.len() / 2];
    let regular = iv
        .iter()
        .filter(|d| ((*d / median) - 1.0).abs() < 0.02)
        .count();
    assert!(regular * 10 >= iv.len() * 8, "irregular impacts: {iv:?}");
    // least-squares slope of impact time against impact number (numbered by the median
    // interval), far more precise than one interval (one sample = 0.2 % of a period)
    // keep the chain of detections that sit on whole multiples of the median interval
    let start = times
        .windows(2)
        .position(|w| ((w[1] - w[0]) / median - 1.0).abs() < 0.02)
        .unwrap();
    let (mut idx, mut chain) = (vec![0.0], vec![times[start]]);
    for &t in &times[start + 1..] {
        let k = (t - chain[chain.len() - 1]) / median;
        if k.round() >= 1.0 && (k - k.round()).abs() < 0.05 {
            idx.push(idx[idx.len() - 1] + k.round());
            chain.push(t);
        }
    }
    let times = chain;
    let n = times.len() as f64;
    let mi = idx.iter().sum::<f64>() / n;
    let mt = times.iter().sum::<f64>() / n;
    let (mut sxy, mut sxx) = (0.0, 0.0);
    for (i, t) in idx.iter().zip(&times) {
        sxy += (i - mi) * (t - mt);
        sxx += (i - mi).powi(2);
    }
    let t_fit = sxy / sxx;
    assert!(
        (t_fit / period - 1.0).abs() < 1e-3,
        "impact period {t_fit} s vs 1/BPFO {period} s"
    );
}

#[test]
fn load_zone_defect_gives_the_strongest_response() {
    let res: Vec<(f64, f64, f64)> = [270.0, 0.0, 90.0, 180.0]
        .iter()
        .map(|&a| {
            let m = with_defect(a);
            let ay = vertical_acceleration(&m, 0.24);
            let peak = envelope::peak(&ay);
            (a, peak, envelope::envelope_line(&ay, FS, m.bpfo_hz()))
        })
        .collect();
    let (_, p270, l270) = res[0];
    for &(a, p, l) in &res[1..] {
        assert!(p270 > 2.0 * p, "peak at 270°: {p270}, at {a}°: {p}");
        assert!(l270 > 3.0 * l, "BPFO line at 270°: {l270}, at {a}°: {l}");
    }
}

#[test]
fn a_run_starts_at_rest_in_equilibrium() {
    // reference: a static equilibrium is a fixed point of the equations — without rotation
    // the inner race must stay still (no ringing from the initial state), while the same
    // model started with the ring at the origin rings at ~W/M = 1000 m/s²
    let m = presets::cwru_6205_builder()
        .unwrap()
        .with_shaft_speed_rad_s(0.0)
        .unwrap()
        .build()
        .unwrap();
    let out = simulate(&m, 0.02, FS).unwrap();
    let worst = out
        .ax
        .iter()
        .chain(&out.ay)
        .fold(0.0f64, |a, b| a.max(b.abs()));
    // what remains is integration noise: the position tolerance 1e-12 m times the
    // bearing stiffness ~1e8 N/m over M = 1 kg is 1e-4 m/s² (1e-7 of W/M); a start 1 nm off
    // equilibrium would already ring at ~0.1 m/s²
    assert!(
        worst < 1e-3,
        "peak acceleration {worst} m/s² from the equilibrium start"
    );
    let y0 = m
        .state_layout()
        .state_at_rest(&vec![0.0; m.state_layout().n_dof()], 0.0, 0.0)
        .unwrap();
    assert!(m.inner_race_acceleration(0.0, &y0).unwrap()[1] < -500.0);
}
