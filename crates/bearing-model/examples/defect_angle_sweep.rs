//! Defect-angle curve: peak vertical acceleration of the inner race and the envelope
//! spectrum's BPFO line for the paper's Table I spall on the outer race at 0°, 10°, …,
//! 350°, for the `cwru_6205` preset (default) or the paper's Table I bearing (`paper`).
//!
//! The model's acceleration has most of its power far above the 24 kHz Nyquist frequency
//! of a 48 kHz output (ball contact modes ≈ 45 kHz for `cwru_6205`), so point-sampling the
//! integrator at 48 kHz would fold it into the band and make peaks, kurtosis and envelope
//! lines depend on the sample rate. As a data-acquisition system does, the example
//! therefore samples at [`OVERSAMPLING`] × 48 kHz and reduces the rate with
//! [`diagnostics::resample::decimate`] (zero-phase order-8 Butterworth anti-alias low-pass,
//! cut-off 0.8 × 24 kHz = 19.2 kHz), then analyses the 48 kHz signal. The first 0.04 s
//! (start-up from the static state) are discarded; a 5 ms tail beyond `duration_s` is
//! simulated and dropped so that the filter's end transient stays out of the window.
//! The column `point_peak_ay` is the peak of the same run point-sampled at 48 kHz (every
//! [`OVERSAMPLING`]-th sample), for comparison.
//!
//! `cargo run --release -p bearing-model --example defect_angle_sweep [-- paper] [duration_s]`

use bearing_model::{
    presets, simulate_with, velocity_tolerance_integrator, BearingModel, DEFAULT_RTOL,
};
use diagnostics::indicators::{kurtosis, peak, rms};
use diagnostics::resample::decimate;
use diagnostics::spectrum::{SpectrumPlanner, Window};

/// Output rate of the analysed signal, Hz.
const FS: f64 = 48_000.0;
/// Integer oversampling factor of the simulation (8 × 48 kHz = 384 kHz).
const OVERSAMPLING: usize = 8;
/// Start-up transient discarded, s.
const SKIP: f64 = 0.04;
/// Extra simulated time beyond the analysed window, dropped after decimation, s.
const TAIL: f64 = 0.005;

/// The analysed signals of one run.
struct Run {
    /// Anti-aliased vertical acceleration at [`FS`], m/s².
    ay: Vec<f64>,
    /// Anti-aliased horizontal acceleration at [`FS`], m/s².
    ax: Vec<f64>,
    /// Point-sampled vertical acceleration at [`FS`] (same window), m/s².
    ay_point: Vec<f64>,
}

fn run(model: &BearingModel, duration: f64) -> Run {
    let method = velocity_tolerance_integrator(model, DEFAULT_RTOL).unwrap();
    let out = simulate_with(
        model,
        &method,
        duration + TAIL,
        FS * OVERSAMPLING as f64,
        false,
    )
    .unwrap();
    let skip = (SKIP * FS).round() as usize;
    let keep = ((duration - SKIP) * FS).floor() as usize + 1;
    let window = |x: Vec<f64>| x[skip..skip + keep].to_vec();
    Run {
        ay: window(decimate(&out.ay, OVERSAMPLING).unwrap()),
        ax: window(decimate(&out.ax, OVERSAMPLING).unwrap()),
        ay_point: window(out.ay.iter().step_by(OVERSAMPLING).copied().collect()),
    }
}

/// Largest of the three bins nearest to `f` in the envelope spectrum of `x` (Hilbert
/// envelope of the whole band, mean removed, rectangular window, single-sided amplitude).
fn envelope_line(planner: &mut SpectrumPlanner, x: &[f64], f: f64) -> f64 {
    let s = planner
        .envelope_spectrum(x, FS, Window::Rectangular)
        .unwrap();
    let k = s.nearest_bin(f);
    s.values[k - 1..=k + 1].iter().fold(0.0, |m, v| m.max(*v))
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let paper = args.iter().any(|a| a == "paper");
    let duration: f64 = args
        .iter()
        .filter_map(|a| a.parse().ok())
        .next()
        .unwrap_or(0.5);
    let builder = if paper {
        presets::paper_table_i_builder().unwrap()
    } else {
        presets::cwru_6205_builder().unwrap()
    };
    let mut planner = SpectrumPlanner::new();
    let healthy = run(&builder.clone().build().unwrap(), duration);
    println!(
        "# {} preset, {duration} s simulated at {} Hz, anti-alias decimated to {FS} Hz, first {SKIP} s skipped",
        if paper { "paper_table_i" } else { "cwru_6205" },
        FS * OVERSAMPLING as f64
    );
    println!(
        "# healthy: peak |ay| {:.4e} m/s2, peak |ax| {:.4e}, kurtosis ay {:.3} (point-sampled peak |ay| {:.4e})",
        peak(&healthy.ay).unwrap(),
        peak(&healthy.ax).unwrap(),
        kurtosis(&healthy.ay).unwrap(),
        peak(&healthy.ay_point).unwrap()
    );
    println!(
        "angle_deg  peak_|ay|_m/s2  peak_|ax|_m/s2  rms_ay  kurtosis_ay  env_BPFO_line_m/s2  point_peak_ay"
    );
    for k in 0..36 {
        let angle = 10.0 * k as f64;
        let model = builder
            .clone()
            .with_defect(presets::paper_defect(angle.to_radians()).unwrap())
            .unwrap()
            .build()
            .unwrap();
        let r = run(&model, duration);
        println!(
            "{angle:6.0}  {:12.4e}  {:12.4e}  {:10.4e}  {:8.3}  {:12.4e}  {:12.4e}",
            peak(&r.ay).unwrap(),
            peak(&r.ax).unwrap(),
            rms(&r.ay).unwrap(),
            kurtosis(&r.ay).unwrap(),
            envelope_line(&mut planner, &r.ay, model.bpfo_hz()),
            peak(&r.ay_point).unwrap()
        );
    }
}
