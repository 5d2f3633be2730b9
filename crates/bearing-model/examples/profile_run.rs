//! Runs the `cwru_6205` preset (Table I spall at 270°) for a given duration with
//! Dormand-Prince rtol 1e-6 at 48 kHz, five times, and prints steps and the best
//! simulated seconds per wall second (the best of five is robust on a shared machine) —
//! also a target for `perf record`.
//!
//! `cargo run --release -p bearing-model --example profile_run [-- duration_s [resonances]]`
//!
//! With a second number `R` (0, 1 or 2) the bearing sits in a moving housing (5 kg on
//! 2e8 N/m, ζ ≈ 3 %) with the first `R` of a 3 kHz (0.05 kg, ζ 3 %) and an 8 kHz (0.01 kg,
//! ζ 5 %) resonance, the sensor on the last body (the housing case of `docs/model.md` §13).
use bearing_model::{presets, simulate, Housing, Resonance, SimulationSettings};
use std::time::Instant;

fn main() {
    let numbers: Vec<f64> = std::env::args().filter_map(|a| a.parse().ok()).collect();
    let duration = numbers.first().copied().unwrap_or(1.0);
    let mut builder = presets::cwru_6205_builder()
        .unwrap()
        .with_defect(presets::paper_defect(270f64.to_radians()).unwrap())
        .unwrap();
    if let Some(&r) = numbers.get(1) {
        let mut h = Housing::new(5.0, 2e8, 2e3).unwrap();
        for (m, f, z) in [(0.05, 3000.0, 0.03), (0.01, 8000.0, 0.05)]
            .into_iter()
            .take(r as usize)
        {
            h = h.with_resonance(Resonance::new(m, f, z).unwrap()).unwrap();
        }
        builder = builder.with_housing(h).unwrap();
    }
    let model = builder.build().unwrap();
    let settings = SimulationSettings::new(duration, 48_000.0).unwrap();
    let mut best = f64::INFINITY;
    let mut stats = None;
    for _ in 0..5 {
        let t0 = Instant::now();
        let out = simulate(&model, &settings).unwrap();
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
