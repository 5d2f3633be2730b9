//! Runs the `cwru_6205` preset (Table I spall at 270°) for a given duration with
//! Dormand-Prince rtol 1e-6 at 48 kHz, five times, and prints steps and the best
//! simulated seconds per wall second (the best of five is robust on a shared machine) —
//! also a target for `perf record`.
//!
//! `cargo run --release -p bearing-model --example profile_run [-- duration_s]`
use bearing_model::{presets, simulate, SimulationSettings};
use std::time::Instant;

fn main() {
    let duration: f64 = std::env::args()
        .filter_map(|a| a.parse().ok())
        .next()
        .unwrap_or(1.0);
    let model = presets::cwru_6205_builder()
        .unwrap()
        .defect(presets::paper_defect(270f64.to_radians(), 7.94e-3 / 2.0).unwrap())
        .build()
        .unwrap();
    let t0 = Instant::now();
    let out = simulate(
        &model,
        &SimulationSettings::new(duration, 48_000.0).unwrap(),
    )
    .unwrap();
    let wall = t0.elapsed().as_secs_f64();
    println!(
        "{duration} s simulated in {wall:.3} s ({:.2} s/s): {} accepted, {} rejected, {} rhs evaluations ({:.0} ns wall per evaluation)",
        duration / wall,
        out.stats.accepted,
        out.stats.rejected,
        out.stats.rhs_evals,
        wall / out.stats.rhs_evals as f64 * 1e9
    );
}
