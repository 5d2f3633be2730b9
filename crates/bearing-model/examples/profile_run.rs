//! Runs the `cwru_6205` preset (Table I spall at 270°) for a given duration with
//! Dormand-Prince rtol 1e-6 at 48 kHz (the studies' tolerances, `bearing_model::velocity_tolerance_integrator`), five times, and
//! prints steps and the best simulated seconds per wall second (the best of five is
//! robust on a shared machine) — also a target for `perf record` and `valgrind`.
//! `tsit5` runs Tsitouras 5(4) at the same tolerances instead; `switch` steps onto the
//! contact switches (`with_switch_location(true)`, `docs/numerics.md` §1.14), with either.
//! `vern6` runs Verner's 6(5) pair (`ode::Verner65`, §1.17) instead, also with `switch`.
//! `qs` makes the balls quasi-static (massless, `RollingElements::QuasiStatic`,
//! `docs/model.md` §15) instead of inertial.
//!
//! `cargo run --release -p bearing-model --example profile_run [-- duration_s [resonances]] [tsit5|vern6] [switch] [qs]`
//!
//! With a second number `R` (0, 1 or 2) the bearing sits in a moving housing (5 kg on
//! 2e8 N/m, ζ ≈ 3 %) with the first `R` of a 3 kHz (0.05 kg, ζ 3 %) and an 8 kHz (0.01 kg,
//! ζ 5 %) resonance, the sensor on the last body (the housing case of `docs/model.md` §14).
#[path = "common/faults.rs"]
mod faults;

use bearing_model::{
    component_atol, presets, simulate_with, velocity_tolerance_integrator, RollingElements,
    DEFAULT_ATOL, DEFAULT_RTOL, VELOCITY_ATOL_M_PER_S,
};
use std::time::Instant;

fn main() {
    let numbers: Vec<f64> = std::env::args().filter_map(|a| a.parse().ok()).collect();
    let duration = numbers.first().copied().unwrap_or(1.0);
    let tsit5 = std::env::args().any(|a| a == "tsit5");
    let vern6 = std::env::args().any(|a| a == "vern6");
    let switch = std::env::args().any(|a| a == "switch");
    let rolling = if std::env::args().any(|a| a == "qs") {
        RollingElements::QuasiStatic
    } else {
        RollingElements::Inertial
    };
    let rigid = presets::cwru_6205_builder()
        .unwrap()
        .with_defect(presets::paper_defect(270f64.to_radians()).unwrap())
        .unwrap()
        .with_rolling_elements(rolling)
        .unwrap()
        .build()
        .unwrap();
    let model = match numbers.get(1) {
        Some(&r) => faults::in_housing(&rigid, r as usize),
        None => rigid,
    };
    const FS: f64 = 48_000.0;
    let mut best = f64::INFINITY;
    let mut stats = None;
    for _ in 0..5 {
        let t0 = Instant::now();
        // A method at the studies' tolerances (rtol, per-component atol), switch location
        // as asked.
        macro_rules! run {
            ($method:expr) => {{
                let method = $method
                    .with_rtol(DEFAULT_RTOL)
                    .and_then(|m| {
                        m.with_atol_vec(component_atol(&model, DEFAULT_ATOL, VELOCITY_ATOL_M_PER_S))
                    })
                    .and_then(|m| m.with_switch_location(switch))
                    .unwrap();
                simulate_with(&model, &method, duration, FS, false).unwrap()
            }};
        }
        let out = if vern6 {
            run!(ode::Verner65::new())
        } else if tsit5 {
            run!(ode::Tsitouras54::new())
        } else if switch {
            run!(ode::DormandPrince54::new())
        } else {
            let method = velocity_tolerance_integrator(&model, DEFAULT_RTOL).unwrap();
            simulate_with(&model, &method, duration, FS, false).unwrap()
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
