//! Cost and accuracy of the adaptive integrators on the `cwru_6205` preset (1797 rpm,
//! Table I spall at 270°), all at the studies' tolerances
//! (`bearing_model::velocity_tolerance_integrator`: rtol 1e-6, atol 1e-12 m / 1e-8 m/s /
//! 1e-9 rad), output at 48 kHz: steps, rejections, evaluations, the
//! best-of-3 simulated seconds per wall second, and the relative RMS difference of the
//! `a_y` signal (after 40 ms) from a Dormand-Prince rtol 1e-10 reference, against which
//! the default's own error is the accuracy to keep.
//!
//! The rows "switch location" step onto the contact switches
//! (`with_switch_location(true)`, `docs/numerics.md` §1.14). The rows "Vern6" run
//! Verner's 6(5) pair (`ode::Verner65`, `docs/numerics.md` §1.17) and follow the default;
//! `vern6` stops after them, `switches` after the switch-location rows and Tsit5.
//!
//! `cargo run --release -p bearing-model --example integrator_compare [-- duration_s] [switches|vern6]`
#[path = "common/faults.rs"]
mod faults;
#[path = "common/study.rs"]
mod study;

use bearing_model::{
    component_atol, simulate_with, BearingModel, DEFAULT_ATOL, VELOCITY_ATOL_M_PER_S,
};
use ode::{Controller, DormandPrince54, Integrator, Tsitouras54, Verner65};
use std::time::Instant;
use study::{rel_rms_diff, FS};

fn row<I: Integrator>(name: &str, m: &BearingModel, method: &I, duration: f64, reference: &[f64]) {
    let mut best = f64::INFINITY;
    let mut out = None;
    for _ in 0..3 {
        let t0 = Instant::now();
        let o = simulate_with(m, method, duration, FS, false).unwrap();
        best = best.min(t0.elapsed().as_secs_f64());
        out = Some(o);
    }
    let out = out.unwrap();
    let s = out.stats;
    println!(
        "| {name} | {} | {} ({:.1} %) | {} | {:.2} | {:.2e} |",
        s.accepted,
        s.rejected,
        100.0 * s.rejected as f64 / (s.accepted + s.rejected) as f64,
        s.rhs_evals,
        duration / best,
        rel_rms_diff(&out.ay, reference)
    );
}

fn pi(beta: f64, safety: f64) -> Controller {
    Controller::HairerPi {
        safety,
        facmin: 0.2,
        facmax: 10.0,
        beta,
    }
}

fn main() {
    let duration: f64 = std::env::args()
        .filter_map(|a| a.parse().ok())
        .next()
        .unwrap_or(0.3);
    let switches_only = std::env::args().any(|a| a == "switches");
    let vern6_only = std::env::args().any(|a| a == "vern6");
    let m = faults::outer_spall();
    let reference_method = DormandPrince54::new()
        .with_rtol(1e-10)
        .and_then(|d| d.with_atol_vec(component_atol(&m, DEFAULT_ATOL, 1e-12)))
        .unwrap();
    let reference = simulate_with(&m, &reference_method, duration, FS, false)
        .unwrap()
        .ay;
    let atol = component_atol(&m, DEFAULT_ATOL, VELOCITY_ATOL_M_PER_S);
    let dp = DormandPrince54::new()
        .with_rtol(1e-6)
        .and_then(|d| d.with_atol_vec(atol.clone()))
        .unwrap();
    let ts = Tsitouras54::new()
        .with_rtol(1e-6)
        .and_then(|d| d.with_atol_vec(atol.clone()))
        .unwrap();
    println!("{duration} s simulated, output at {FS} Hz, reference DP54 rtol 1e-10");
    println!("| method | accepted | rejected | rhs evals | sim s / wall s | rel. RMS diff |");
    println!("|---|---:|---:|---:|---:|---:|");
    row("DP54 (default)", &m, &dp, duration, &reference);
    let vn = Verner65::new()
        .with_rtol(1e-6)
        .and_then(|d| d.with_atol_vec(atol.clone()))
        .unwrap();
    row("Vern6", &m, &vn, duration, &reference);
    let vn_sw = vn.clone().with_switch_location(true).unwrap();
    row("Vern6, switch location", &m, &vn_sw, duration, &reference);
    if vern6_only {
        return;
    }
    let dp_sw = dp.clone().with_switch_location(true).unwrap();
    row("DP54, switch location", &m, &dp_sw, duration, &reference);
    let ts_sw = ts.clone().with_switch_location(true).unwrap();
    row("Tsit5, switch location", &m, &ts_sw, duration, &reference);
    if switches_only {
        row("Tsit5", &m, &ts, duration, &reference);
        return;
    }
    for (beta, safety) in [(0.08, 0.9), (0.13, 0.9), (0.04, 0.8), (0.08, 0.8)] {
        let c = dp.clone().with_controller(pi(beta, safety)).unwrap();
        row(
            &format!("DP54 β {beta} safety {safety}"),
            &m,
            &c,
            duration,
            &reference,
        );
    }
    row("Tsit5", &m, &ts, duration, &reference);
    for va in [3e-8, 1e-7, 3e-7] {
        let a = component_atol(&m, DEFAULT_ATOL, va);
        let d = dp.clone().with_atol_vec(a.clone()).unwrap();
        row(&format!("DP54 v-atol {va}"), &m, &d, duration, &reference);
        let t = ts.clone().with_atol_vec(a).unwrap();
        row(&format!("Tsit5 v-atol {va}"), &m, &t, duration, &reference);
        let d = d.with_switch_location(true).unwrap();
        row(
            &format!("DP54 v-atol {va}, switch location"),
            &m,
            &d,
            duration,
            &reference,
        );
        let t = t.with_switch_location(true).unwrap();
        row(
            &format!("Tsit5 v-atol {va}, switch location"),
            &m,
            &t,
            duration,
            &reference,
        );
    }
    for (beta, safety) in [(0.08, 0.9), (0.04, 0.8)] {
        let c = ts.clone().with_controller(pi(beta, safety)).unwrap();
        row(
            &format!("Tsit5 β {beta} safety {safety}"),
            &m,
            &c,
            duration,
            &reference,
        );
    }
}
