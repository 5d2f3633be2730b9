//! Order tracking ([`diagnostics::order`]) on signals of known order content during
//! a ±20 % speed ramp: the shaft frequency rises linearly from 0.8 f0 to 1.2 f0
//! (f0 = 30 Hz) over T = 10 s at 12 kHz, `θ(t) = 2π f0 (0.8 t + 0.2 t²/T)`.

mod common;

use std::f64::consts::PI;

use common::synth::{noise, ring_at};
use diagnostics::filter::{butter, sosfiltfilt, BandType};
use diagnostics::order::{OrderPlanner, OrderSpectrum, ShaftAngle};
use diagnostics::peak::LineEstimator;
use diagnostics::spectrum::{Spectrum, SpectrumPlanner, Window};
use diagnostics::DiagnosticsError;

const FS: f64 = 12_000.0;
const T: f64 = 10.0;
const N: usize = 120_000;
const F0: f64 = 30.0;
const BPFO_ORDER: f64 = 3.5848;

fn theta(t: f64) -> f64 {
    2.0 * PI * F0 * (0.8 * t + 0.2 * t * t / T)
}

/// Time at which the ramp reaches angle `angle` (the root of the quadratic, in the
/// cancellation-free form `2c / (b + √(b² + 4ac))`).
fn time_of(angle: f64) -> f64 {
    let (a, b, c) = (0.2 * F0 / T, 0.8 * F0, angle / (2.0 * PI));
    2.0 * c / (b + (b * b + 4.0 * a * c).sqrt())
}

fn sample_angles() -> Vec<f64> {
    (0..N).map(|i| theta(i as f64 / FS)).collect()
}

/// Orders 1, 3.5848 and 5.4152 (amplitudes 1, 0.5, 0.3) plus Gaussian noise σ = 0.1.
fn ramp_signal() -> Vec<f64> {
    let w = noise(N, 0.1, 21);
    sample_angles()
        .iter()
        .zip(&w)
        .map(|(th, w)| th.cos() + 0.5 * (BPFO_ORDER * th).cos() + 0.3 * (5.4152 * th).cos() + w)
        .collect()
}

/// The three ways of knowing the angle: the array, a once-per-revolution tacho and
/// a speed profile sampled every 0.5 s (exact for a linear ramp).
fn angles() -> Vec<(&'static str, ShaftAngle)> {
    let pulses: Vec<f64> = (0..)
        .map(|i| time_of(2.0 * PI * i as f64))
        .take_while(|&t| t <= T)
        .collect();
    let times: Vec<f64> = (0..=20).map(|j| 0.5 * j as f64).collect();
    let rpm: Vec<f64> = times
        .iter()
        .map(|t| 60.0 * F0 * (0.8 + 0.4 * t / T))
        .collect();
    vec![
        (
            "angle array",
            ShaftAngle::from_angle_rad(&sample_angles(), FS).unwrap(),
        ),
        ("tacho", ShaftAngle::from_tacho(&pulses, 1, FS).unwrap()),
        (
            "speed profile",
            ShaftAngle::from_speed_profile(&times, &rpm, FS).unwrap(),
        ),
    ]
}

/// Impacts at `order` per revolution over the ramp, each ringing a 3 kHz resonance
/// (decay 800 /s), plus Gaussian noise of `sigma` from `seed`.
fn impacts_on_the_ramp(order: f64, sigma: f64, seed: u64) -> Vec<f64> {
    let impacts: Vec<f64> = (0..)
        .map(|i| time_of(2.0 * PI * i as f64 / order))
        .take_while(|&t| t < T)
        .collect();
    let ring = ring_at(&impacts, FS, N, 3000.0, 800.0);
    let w = noise(N, sigma, seed);
    ring.iter().zip(&w).map(|(r, w)| r + w).collect()
}

/// Width of the peak in `s` between `lo` and `hi` at half its height, relative to
/// its position: (peak value, relative width).
fn peak_and_relative_width(s: &Spectrum, lo: f64, hi: f64) -> (f64, f64) {
    let r = s.bin_range(lo, hi);
    let (k, peak) =
        r.clone()
            .map(|k| (k, s.values[k]))
            .fold((0, 0.0), |b, c| if c.1 > b.1 { c } else { b });
    let above = r.filter(|&j| s.values[j] >= 0.5 * peak).count();
    (peak, above as f64 * s.frequency_step_hz / s.frequency(k))
}

fn tracked_line(spectrum: &OrderSpectrum, order: f64) -> (f64, f64) {
    let l = spectrum
        .strongest_line(Window::Hann, order * 0.95, order * 1.05)
        .unwrap()
        .expect("a line");
    (l.order, l.amplitude)
}

/// Each angle source recovers the three orders within 0.1 % (the bound) and
/// their amplitudes within 1 %.
#[test]
fn order_tracking_recovers_known_orders_on_a_ramp() {
    let x = ramp_signal();
    let mut planner = OrderPlanner::new();
    for (name, angle) in angles() {
        let s = planner.order_spectrum(&x, &angle, Window::Hann).unwrap();
        for (order, amplitude) in [(1.0, 1.0), (BPFO_ORDER, 0.5), (5.4152, 0.3)] {
            let (o, a) = tracked_line(&s, order);
            println!("{name}: order {o:.5} (want {order}), amplitude {a:.4} (want {amplitude})");
            assert!((o - order).abs() / order < 1e-3, "{name}: {o}");
            assert!((a - amplitude).abs() / amplitude < 1e-2, "{name}: {a}");
        }
    }
}

/// Without tracking the BPFO-order line sweeps 86–129 Hz: in the plain spectrum its
/// peak is less than a quarter of the tracked one and its half-height width, relative
/// to its position, more than ten times the tracked line's.
#[test]
fn without_tracking_the_line_smears() {
    let x = ramp_signal();
    let tracked = OrderPlanner::new()
        .order_spectrum(&x, &angles()[0].1, Window::Hann)
        .unwrap();
    let (peak_t, width_t) =
        peak_and_relative_width(tracked.as_spectrum(), 0.95 * BPFO_ORDER, 1.05 * BPFO_ORDER);
    let plain = SpectrumPlanner::new()
        .amplitude_spectrum(&x, FS, Window::Hann)
        .unwrap();
    let (peak_p, width_p) =
        peak_and_relative_width(&plain, 0.75 * BPFO_ORDER * F0, 1.25 * BPFO_ORDER * F0);
    println!(
        "tracked: peak {peak_t:.4}, width {:.3} %; plain: peak {peak_p:.4}, width {:.3} %",
        100.0 * width_t,
        100.0 * width_p
    );
    assert!(peak_p < 0.25 * peak_t);
    assert!(width_p > 10.0 * width_t);
}

/// An outer-race fault at a fixed order: a 3 kHz ring (fixed in Hz) at every
/// 1/3.5848 revolution during the ramp, in noise. Band-pass 2–4 kHz in time, then
/// the squared-envelope order spectrum: the line lies within 0.1 % of order 3.5848,
/// while the plain squared envelope spectrum in Hz is smeared (peak below a quarter).
#[test]
fn order_envelope_spectrum_finds_a_fault_order_on_a_ramp() {
    let x = impacts_on_the_ramp(BPFO_ORDER, 0.1, 8);
    let sos = butter(4, BandType::Bandpass(2000.0, 4000.0), FS).unwrap();
    let y = sosfiltfilt(&sos, &x).unwrap();
    let mut planner = OrderPlanner::new();
    for (name, angle) in angles() {
        let s = planner
            .squared_envelope_order_spectrum(&y, &angle, Window::Hann)
            .unwrap();
        let (o, a) = tracked_line(&s, BPFO_ORDER);
        println!("{name}: envelope order {o:.5}, amplitude {a:.4e}");
        assert!((o - BPFO_ORDER).abs() / BPFO_ORDER < 1e-3, "{name}: {o}");
    }
    let tracked = planner
        .squared_envelope_order_spectrum(&y, &angles()[0].1, Window::Hann)
        .unwrap();
    let (_, a_t) = tracked_line(&tracked, BPFO_ORDER);
    let plain = SpectrumPlanner::new()
        .squared_envelope_spectrum(&y, FS, Window::Hann)
        .unwrap();
    let line = LineEstimator::new(Window::Hann)
        .strongest_line(&plain, 0.75 * BPFO_ORDER * F0, 1.25 * BPFO_ORDER * F0)
        .unwrap()
        .unwrap();
    println!(
        "plain SES peak {:.4e} at {:.2} Hz",
        line.amplitude, line.frequency_hz
    );
    assert!(line.amplitude < 0.25 * a_t);
}

/// Resampled values against the closed form `cos(o θ_m)` at constant speed (30 Hz,
/// order 7.3 = 219 Hz = 0.018 fs): upsampling (R = 1024, no low-pass) within the kernel's
/// bound below 0.05 fs, 1.7e-5 (module docs), so 2e-5; decimating (R = 64,
/// Butterworth low-pass at 768 Hz, flat to 1e-5 at 219 Hz) within 1e-3 away from
/// the filter's end transients.
#[test]
fn resampling_matches_the_closed_form() {
    let theta: Vec<f64> = (0..24_000).map(|i| 2.0 * PI * F0 * i as f64 / FS).collect();
    let x: Vec<f64> = theta.iter().map(|th| (7.3 * th + 0.4).cos()).collect();
    let angle = ShaftAngle::from_angle_rad(&theta, FS).unwrap();
    for (spr, tol) in [(1024usize, 2e-5), (64, 1e-3)] {
        let mut planner = OrderPlanner::new().with_samples_per_rev(spr).unwrap();
        let a = planner.resample(&x, &angle).unwrap();
        assert_eq!(a.samples_per_rev, spr);
        let step = 2.0 * PI / spr as f64;
        assert!(((a.start_angle_rad / step).round() * step - a.start_angle_rad).abs() < 1e-9);
        let m = a.values.len();
        let mut worst = 0.0f64;
        for (i, v) in a.values.iter().enumerate().skip(m / 20).take(m - m / 10) {
            let th = a.start_angle_rad + i as f64 * step;
            worst = worst.max((v - (7.3 * th + 0.4).cos()).abs());
        }
        println!("R = {spr}: {m} samples, worst error {worst:.2e}");
        assert!(worst < tol);
    }
}

#[test]
fn bad_inputs_give_typed_errors() {
    assert!(matches!(
        ShaftAngle::from_angle_rad(&[0.0, 1.0, 1.0], FS),
        Err(DiagnosticsError::Parameter(e)) if e.name == "angle_rad"
    ));
    assert!(ShaftAngle::from_angle_rad(&[0.0, f64::NAN], FS).is_err());
    assert!(ShaftAngle::from_angle_rad(&[0.0], FS).is_err());
    assert!(ShaftAngle::from_angle_rad(&[0.0, 1.0], 0.0).is_err());
    assert!(ShaftAngle::from_tacho(&[0.0, 0.1], 0, FS).is_err());
    assert!(ShaftAngle::from_tacho(&[0.2, 0.1], 1, FS).is_err());
    assert!(matches!(
        ShaftAngle::from_speed_profile(&[0.0, 1.0], &[1800.0], FS),
        Err(DiagnosticsError::LengthMismatch { .. })
    ));
    assert!(matches!(
        ShaftAngle::from_speed_profile(&[0.0, 1.0], &[1800.0, -1.0], FS),
        Err(DiagnosticsError::Parameter(e)) if e.name == "speed_rpm"
    ));
    assert!(OrderPlanner::new().with_samples_per_rev(3).is_err());
    let theta = sample_angles();
    let angle = ShaftAngle::from_angle_rad(&theta, FS).unwrap();
    let mut p = OrderPlanner::new();
    assert!(matches!(
        p.resample(&[1.0; 10], &angle),
        Err(DiagnosticsError::LengthMismatch { .. })
    ));
    // A tacho whose pulses lie after the signal ends covers no sample.
    let late = ShaftAngle::from_tacho(&[20.0, 20.1, 20.2], 1, FS).unwrap();
    assert!(p.resample(&ramp_signal(), &late).is_err());
    // A span too short for one output sample with the kernel inside the signal.
    let short = ShaftAngle::from_angle_rad(&theta[..40], FS).unwrap();
    assert!(matches!(
        p.resample(&ramp_signal()[..40], &short),
        Err(DiagnosticsError::TooShort { .. })
    ));
}

/// The diagnosis over orders on a run-up. A BPFO impulse train of the 6205 (order
/// 3.5848) through a 3 kHz resonance, speed ramping 24 → 36 Hz (±20 %) over 10 s,
/// white noise: [`diagnose_in_orders`] calls it outer race with its three harmonics
/// within 0.1 % of `h × 3.5848` orders, by each of the three angle sources; the
/// diagnosis over frequency at the mean speed (30 Hz) finds no outer comb: the line
/// is smeared over 40 % of its frequency.
#[test]
fn a_run_up_is_diagnosed_over_orders() {
    use bearing_kinematics::catalogue;
    use diagnostics::diagnosis::{diagnose, diagnose_in_orders, DiagnosisConfig, Domain, Verdict};
    let geometry = catalogue::lookup("6205").unwrap();
    let bpfo_order = geometry.fault_frequencies_hz(1.0).unwrap().bpfo;
    let x = impacts_on_the_ramp(bpfo_order, 0.3, 9);
    let config = DiagnosisConfig::default();
    for (name, angle) in angles() {
        let d = diagnose_in_orders(&x, &angle, &geometry, &config).unwrap();
        assert!(matches!(d.domain, Domain::Orders { .. }), "{name}");
        assert_eq!(d.verdict, Verdict::Outer, "{name}: {}", d.summary);
        let outer = &d.evidence[0];
        for h in &outer.harmonics {
            let want = h.order as f64 * bpfo_order;
            println!(
                "{name}: {}×BPFO at {:.5} orders ({:.1} dB)",
                h.order, h.line.frequency_hz, h.line.level_db
            );
            assert!(
                h.counted() && (h.line.frequency_hz - want).abs() / want < 1e-3,
                "{name}: {h:?}"
            );
        }
        assert!(
            (d.speed.shaft_hz - F0).abs() / F0 < 1e-3,
            "{name}: mean speed {}",
            d.speed.shaft_hz
        );
    }
    let over_time = diagnose(&x, FS, F0, &geometry, &config).unwrap();
    println!("over frequency at the mean speed: {}", over_time.summary);
    assert_ne!(over_time.verdict, Verdict::Outer);
    assert_eq!(over_time.domain, Domain::Time);
}
