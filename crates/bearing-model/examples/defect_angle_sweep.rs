//! Defect-angle curve: peak inner-race acceleration and envelope BPFO line for an outer-race
//! defect (Table I spall) at 0°, 10°, …, 350°, for the `cwru_6205` preset (or the paper's
//! Table I bearing with argument `paper`).
//!
//! `cargo run --release -p bearing-model --example defect_angle_sweep [-- paper] [duration_s]`
use bearing_model::{presets, simulate, SimulationSettings};
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let paper = args.iter().any(|a| a == "paper");
    let duration: f64 = args.iter().filter_map(|a| a.parse().ok()).next().unwrap_or(0.5);
    let (builder, ball_radius) = if paper {
        (presets::paper_table_i_builder().unwrap(), 7.83e-3 / 2.0)
    } else {
        (presets::cwru_6205_builder().unwrap(), 7.94e-3 / 2.0)
    };
    let fs = 48_000.0;
    println!("angle_deg  peak_|a|_m/s2  peak_|ay|  rms_ay  bpfo_line_env  wall_s  steps");
    for k in 0..36 {
        let angle = 10.0 * k as f64;
        let model = builder
            .clone()
            .defect(presets::paper_defect(angle.to_radians(), ball_radius).unwrap())
            .build()
            .unwrap();
        let t0 = Instant::now();
        let out = simulate(&model, &SimulationSettings::new(duration, fs).unwrap()).unwrap();
        let wall = t0.elapsed().as_secs_f64();
        // skip the first 0.05 s (start-up from the static state)
        let skip = (0.05 * fs) as usize;
        let ax = &out.ax[skip..];
        let ay = &out.ay[skip..];
        let peak = ax.iter().zip(ay).map(|(a, b)| a.hypot(*b)).fold(0.0, f64::max);
        let peak_y = ay.iter().fold(0.0f64, |m, a| m.max(a.abs()));
        let rms = (ay.iter().map(|a| a * a).sum::<f64>() / ay.len() as f64).sqrt();
        let line = bearing_model_examples::envelope_line(ay, fs, model.bpfo());
        println!(
            "{angle:6.0}  {peak:12.4e}  {peak_y:12.4e}  {rms:10.4e}  {line:12.4e}  {wall:6.3}  {}",
            out.stats.accepted
        );
    }
}

mod bearing_model_examples {
    /// Amplitude of the envelope spectrum of `x` at `f` (largest bin within ±1 bin), by
    /// a naive analytic signal (DFT with Goertzel-free direct sums would be slow; this uses
    /// a squared-envelope approximation: mean-removed x², single DFT bin).
    pub fn envelope_line(x: &[f64], fs: f64, f: f64) -> f64 {
        let n = x.len();
        let mean = x.iter().sum::<f64>() / n as f64;
        let sq: Vec<f64> = x.iter().map(|v| (v - mean) * (v - mean)).collect();
        let m2 = sq.iter().sum::<f64>() / n as f64;
        let df = fs / n as f64;
        let mut best = 0.0f64;
        for k in -2..=2 {
            let fk = f + k as f64 * df / 2.0;
            let (mut re, mut im) = (0.0, 0.0);
            for (j, v) in sq.iter().enumerate() {
                let ph = 2.0 * std::f64::consts::PI * fk * j as f64 / fs;
                re += (v - m2) * ph.cos();
                im += (v - m2) * ph.sin();
            }
            best = best.max(2.0 * (re * re + im * im).sqrt() / n as f64);
        }
        best
    }
}
