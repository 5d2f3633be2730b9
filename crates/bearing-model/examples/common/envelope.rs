//! Shared signal helpers of `step_convergence` and of `tests/response.rs` (plain FFTs,
//! kept independent of the diagnostics crate so that the model's tests do not rest on it;
//! `defect_angle_sweep` uses diagnostics' envelope spectrum and decimation).
use rustfft::{num_complex::Complex, FftPlanner};

/// Amplitude of the Hilbert-envelope spectrum of `x` (sampled at `fs`) at `f`: largest of
/// the three bins nearest to `f`, single-sided amplitude scaling.
pub fn envelope_line(x: &[f64], fs: f64, f: f64) -> f64 {
    let n = x.len();
    let mean = x.iter().sum::<f64>() / n as f64;
    let mut buf: Vec<Complex<f64>> = x.iter().map(|v| Complex::new(v - mean, 0.0)).collect();
    let mut planner = FftPlanner::new();
    planner.plan_fft_forward(n).process(&mut buf);
    for (k, c) in buf.iter_mut().enumerate() {
        if k == 0 || (n.is_multiple_of(2) && k == n / 2) {
        } else if k < n.div_ceil(2) {
            *c *= 2.0;
        } else {
            *c = Complex::new(0.0, 0.0);
        }
    }
    planner.plan_fft_inverse(n).process(&mut buf);
    let env: Vec<f64> = buf.iter().map(|c| c.norm() / n as f64).collect();
    let em = env.iter().sum::<f64>() / n as f64;
    let mut spec: Vec<Complex<f64>> = env.iter().map(|v| Complex::new(v - em, 0.0)).collect();
    planner.plan_fft_forward(n).process(&mut spec);
    let bin = (f * n as f64 / fs).round() as usize;
    (bin - 1..=bin + 1)
        .map(|k| 2.0 * spec[k].norm() / n as f64)
        .fold(0.0, f64::max)
}

/// Largest absolute value.
pub fn peak(x: &[f64]) -> f64 {
    x.iter().fold(0.0f64, |m, v| m.max(v.abs()))
}
