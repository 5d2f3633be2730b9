//! Step-convergence study: peak vertical acceleration and envelope BPFO line of the
//! `cwru_6205` preset with the Table I spall at 270°, against the Dormand-Prince tolerance
//! and the fixed RK4 step, plus the relative RMS difference of the acceleration signal
//! from a reference run (Dormand-Prince, rtol 1e-11, the default absolute tolerances).
//!
//! `cargo run --release -p bearing-model --example step_convergence [-- duration_s]`
#[path = "common/envelope.rs"]
mod envelope;

use bearing_model::{presets, simulate_with, BearingModel, Response, SimulationSettings};
use ode::{DormandPrince54, Rk4};
use std::time::Instant;

const FS: f64 = 48_000.0;

fn row(
    name: &str,
    model: &BearingModel,
    out: &Response,
    wall: f64,
    reference: Option<&[f64]>,
    duration: f64,
) {
    let skip = (0.04 * FS) as usize;
    let ay = &out.ay[skip..];
    let diff = reference.map_or(0.0, |r| {
        let d: Vec<f64> = ay.iter().zip(&r[skip..]).map(|(a, b)| a - b).collect();
        envelope::rms(&d) / envelope::rms(&r[skip..])
    });
    println!(
        "{name:22} {:12.5e} {:12.5e} {:10.2e} {:9} {:8} {:7.3} {:6.2}",
        envelope::peak(ay),
        envelope::envelope_line(ay, FS, model.bpfo()),
        diff,
        out.stats.accepted,
        out.stats.rejected,
        wall,
        duration / wall
    );
}

fn main() {
    let duration: f64 = std::env::args()
        .filter_map(|a| a.parse().ok())
        .next()
        .unwrap_or(0.3);
    let model = presets::cwru_6205_builder()
        .unwrap()
        .defect(presets::paper_defect(270f64.to_radians(), 7.94e-3 / 2.0).unwrap())
        .build()
        .unwrap();
    // the tolerances of `SimulationSettings` (atol 1e-12 m, 1e-8 m/s, 1e-9 rad), with the
    // velocity tolerance tightened with rtol below 1e-6 (down to 1e-12 m/s) so that it does
    // not cap the convergence
    let dp = |rtol: f64| {
        let atol = SimulationSettings::new(duration, FS)
            .unwrap()
            .with_velocity_atol((1e-8 * (rtol / 1e-6).min(1.0)).max(1e-12))
            .unwrap()
            .atol_vec(&model);
        DormandPrince54::new()
            .with_rtol(rtol)
            .unwrap()
            .with_atol_vec(atol)
            .unwrap()
    };
    let t0 = Instant::now();
    let reference = simulate_with(&model, &dp(1e-11), duration, FS, false).unwrap();
    let wall_ref = t0.elapsed().as_secs_f64();
    println!("# cwru_6205 at 1797 rpm, spall at 270 deg, {duration} s, output {FS} Hz (first 0.04 s skipped)");
    println!("# method                 peak|ay|     BPFO_line    rel_rms_diff  accepted rejected  wall_s  sim_s/s");
    row(
        "DP54 rtol 1e-11 (ref)",
        &model,
        &reference,
        wall_ref,
        None,
        duration,
    );
    for rtol in [1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9] {
        let t0 = Instant::now();
        match simulate_with(&model, &dp(rtol), duration, FS, false) {
            Ok(out) => {
                let wall = t0.elapsed().as_secs_f64();
                row(
                    &format!("DP54 rtol {rtol:.0e}"),
                    &model,
                    &out,
                    wall,
                    Some(&reference.ay),
                    duration,
                );
            }
            Err(e) => println!("DP54 rtol {rtol:.0e}         failed: {e}"),
        }
    }
    for h in [8e-6, 4e-6, 2e-6, 1e-6, 5e-7, 2.5e-7, 1.25e-7] {
        let t0 = Instant::now();
        match simulate_with(&model, &Rk4::new(h).unwrap(), duration, FS, false) {
            Ok(out) => {
                let wall = t0.elapsed().as_secs_f64();
                row(
                    &format!("RK4 h {h:.3e} s"),
                    &model,
                    &out,
                    wall,
                    Some(&reference.ay),
                    duration,
                );
            }
            Err(e) => println!("RK4 h {h:.3e} s      failed: {e}"),
        }
    }
}
