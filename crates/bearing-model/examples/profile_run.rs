//! Runs the `cwru_6205` preset (Table I spall at 270°) for a given duration with
//! Dormand-Prince rtol 1e-6 at 48 kHz (`SimulationSettings`' tolerances), five times, and
//! prints steps and the best simulated seconds per wall second (the best of five is
//! robust on a shared machine) — also a target for `perf record` and `valgrind`.
//! `tsit5` runs Tsitouras 5(4) at the same tolerances instead.
//!
//! `cargo run --release -p bearing-model --example profile_run [-- duration_s] [tsit5]`
use bearing_model::{presets, simulate, simulate_with, SimulationSettings};
use std::time::Instant;

fn main() {
    let duration: f64 = std::env::args()
        .filter_map(|a| a.parse().ok())
        .next()
        .unwrap_or(1.0);
    let tsit5 = std::env::args().any(|a| a == "tsit5");
    let model = presets::cwru_6205_builder()
        .unwrap()
        .with_defect(presets::paper_defect(270f64.to_radians()).unwrap())
        .unwrap()
        .build()
        .unwrap();
    let settings = SimulationSettings::new(duration, 48_000.0).unwrap();
    let mut best = f64::INFINITY;
    let mut stats = None;
    for _ in 0..5 {
        let t0 = Instant::now();
        let out = if tsit5 {
            let method = ode::Tsitouras54::new()
                .with_rtol(settings.rtol())
                .and_then(|m| m.with_atol_vec(settings.atol_vec(&model)))
                .unwrap();
            simulate_with(&model, &method, duration, settings.sample_rate_hz(), false).unwrap()
        } else {
            simulate(&model, &settings).unwrap()
        };
        best = best.min(t0.elapsed().as_secs_f64());
        stats = Some(out.stats);
    }
    let stats = stats.unwrap();
    println!(
        "{duration} s simulated in {best:.3} s (best of 5, {:.2} s/s): {} accepted, {} rejected, {} rhs evaluations ({:.0} ns wall per evaluation)",
        duration / best,
        stats.accepted,
        stats.rejected,
        stats.rhs_evals,
        best / stats.rhs_evals as f64 * 1e9
    );
}
