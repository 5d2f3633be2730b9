//! The bearing-model rows of the work-precision benchmark (issue 25; the
//! problem rows are `cargo bench -p ode --bench work_precision`, which may
//! not depend on the bearing crates): the `cwru_6205` preset at 1797 rpm
//! with the Table I outer-race spall at 270°, output at 48 kHz, run with
//! the adaptive pairs of `ode` at rtol = 1e-6 .. 1e-10 (the absolute
//! tolerances of `bearing_model::velocity_tolerance_integrator`, 1e-12 m /
//! 1e-8 m/s / 1e-9 rad at rtol 1e-6, scaled with rtol). Columns: the relative RMS difference of the
//! `a_y` signal after 40 ms from a DOP853 reference at rtol 1e-12, the
//! evaluations, accepted and rejected steps, and the best-of-3 wall time and
//! simulated seconds per wall second. The last table ranks the runs by
//! signal error per wall second (error × wall time, smaller is better).
//!
//! Writes `target/work-precision/bearing.csv` and `.md`.
//!
//! `cargo run --release -p bearing-model --example work_precision_bearing [-- duration_s]`
use std::fmt::Write as _;
use std::path::Path;
use std::time::Instant;

#[path = "common/faults.rs"]
mod faults;
#[path = "common/study.rs"]
mod study;

use bearing_model::{
    component_atol, simulate_with, BearingModel, DEFAULT_ATOL, VELOCITY_ATOL_M_PER_S,
};
use ode::{DormandPrince54, DormandPrince853, Integrator, Tsitouras54, Verner65};
use study::{rel_rms_diff, FS};

struct Row {
    method: &'static str,
    rtol: f64,
    error: f64,
    evals: usize,
    accepted: usize,
    rejected: usize,
    wall_s: f64,
}

fn run<I: Integrator>(
    m: &BearingModel,
    method: &I,
    duration: f64,
) -> (f64, bearing_model::Response) {
    let mut best = f64::INFINITY;
    let mut out = None;
    for _ in 0..3 {
        let t0 = Instant::now();
        let o = simulate_with(m, method, duration, FS, false).expect("simulation");
        best = best.min(t0.elapsed().as_secs_f64());
        out = Some(o);
    }
    (best, out.expect("three runs"))
}

fn main() {
    let duration: f64 = std::env::args()
        .filter_map(|a| a.parse().ok())
        .next()
        .unwrap_or(0.2);
    let m = faults::outer_spall();
    let atol = |rtol: f64| -> Vec<f64> {
        component_atol(&m, DEFAULT_ATOL, VELOCITY_ATOL_M_PER_S)
            .iter()
            .map(|a| a * rtol / 1e-6)
            .collect()
    };
    let reference = {
        let dop = DormandPrince853::new()
            .with_rtol(1e-12)
            .and_then(|d| d.with_atol_vec(atol(1e-12)))
            .expect("settings");
        simulate_with(&m, &dop, duration, FS, false)
            .expect("reference")
            .ay
    };
    let mut rows = Vec::new();
    for k in 6..=10 {
        let rtol = 10f64.powi(-k);
        macro_rules! row {
            ($name:expr, $m:expr) => {{
                let method = $m
                    .with_rtol(rtol)
                    .and_then(|d| d.with_atol_vec(atol(rtol)))
                    .expect("settings");
                let (wall_s, out) = run(&m, &method, duration);
                rows.push(Row {
                    method: $name,
                    rtol,
                    error: rel_rms_diff(&out.ay, &reference),
                    evals: out.stats.rhs_evals,
                    accepted: out.stats.accepted,
                    rejected: out.stats.rejected,
                    wall_s,
                });
            }};
        }
        row!("DP5 (default of simulate)", DormandPrince54::new());
        row!("Tsit5", Tsitouras54::new());
        row!("Vern6", Verner65::new());
        row!("DOP853", DormandPrince853::new());
    }
    let mut md = format!(
        "# Bearing model, 270° outer-race spall ({duration} s at 48 kHz)\n\n\
         error: relative RMS difference of a_y after 40 ms from DOP853 at rtol 1e-12\n\n\
         | method | rtol | signal error | evals | accepted | rejected | wall (s) | sim s / wall s |\n\
         |---|---|---|---|---|---|---|---|\n"
    );
    let mut csv = String::from("method,rtol,error,evals,accepted,rejected,wall_s\n");
    for r in &rows {
        let _ = writeln!(
            md,
            "| {} | {:.0e} | {:.3e} | {} | {} | {} | {:.4} | {:.2} |",
            r.method,
            r.rtol,
            r.error,
            r.evals,
            r.accepted,
            r.rejected,
            r.wall_s,
            duration / r.wall_s
        );
        let _ = writeln!(
            csv,
            "{},{:e},{:e},{},{},{},{:e}",
            r.method, r.rtol, r.error, r.evals, r.accepted, r.rejected, r.wall_s
        );
    }
    md.push_str(
        "\n## For each error level: the fastest run reaching it\n\n\
         | error at most that of DP5 at | DP5's error | fastest run | its wall (s) | DP5's wall (s) |\n|---|---|---|---|---|\n",
    );
    for r in rows.iter().filter(|r| r.method.starts_with("DP5")) {
        let best = rows
            .iter()
            .filter(|o| o.error <= r.error)
            .min_by(|a, b| a.wall_s.total_cmp(&b.wall_s))
            .expect("DP5 itself");
        let _ = writeln!(
            md,
            "| rtol {:.0e} | {:.3e} | {} at rtol {:.0e} ({:.3e}) | {:.4} | {:.4} |",
            r.rtol, r.error, best.method, best.rtol, best.error, best.wall_s, r.wall_s
        );
    }
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target/work-precision");
    std::fs::create_dir_all(&dir).expect("output directory");
    std::fs::write(dir.join("bearing.csv"), csv).expect("csv");
    std::fs::write(dir.join("bearing.md"), &md).expect("md");
    println!("{md}");
}
