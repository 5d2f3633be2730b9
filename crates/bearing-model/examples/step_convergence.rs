//! Step-convergence study: peak vertical acceleration and envelope BPFO line of the
//! `cwru_6205` preset with the Table I spall at 270°, against the Dormand-Prince tolerance
//! and the fixed RK4 step, plus the relative RMS difference of the acceleration signal
//! from a reference run (Dormand-Prince, rtol 1e-11, the default absolute tolerances).
//!
//! Those columns measure the integrator's convergence on the point-sampled signal at fixed
//! sample instants (48 kHz, no anti-alias filter), the right quantity for integrator
//! accuracy; the timed run is that 48 kHz one. The last two columns repeat the peak and the
//! signal difference for the band-limited signal users get: the same method run at
//! 8 × 48 kHz and reduced to 48 kHz by `diagnostics::resample::decimate` (zero-phase
//! anti-alias low-pass at 19.2 kHz), compared with the reference treated the same way.
//!
//! With `switch` the Dormand-Prince sweep (not the reference) steps onto the contact
//! switches (`with_switch_location(true)`, `docs/numerics.md` §1.14).
//!
//! `cargo run --release -p bearing-model --example step_convergence [-- duration_s] [switch]`
#[path = "common/envelope.rs"]
mod envelope;

#[path = "common/faults.rs"]
mod faults;
#[path = "common/study.rs"]
mod study;

use bearing_model::{component_atol, simulate_with, BearingModel, Response, DEFAULT_ATOL};
use diagnostics::resample::decimate;
use ode::{DormandPrince54, Integrator, Rk4};
use std::time::Instant;
use study::{rel_rms_diff, FS, SKIP};

/// Oversampling factor of the anti-aliased run.
const OVERSAMPLING: usize = 8;

/// Vertical acceleration of `method` run at `OVERSAMPLING × FS` and decimated to `FS`.
fn anti_aliased<I: Integrator>(model: &BearingModel, method: &I, duration: f64) -> Vec<f64> {
    let fs = FS * OVERSAMPLING as f64;
    let out = simulate_with(model, method, duration, fs, false).unwrap();
    decimate(&out.ay, OVERSAMPLING).unwrap()
}

/// Point-sampled run, its wall time, and the anti-aliased signal of the same method.
struct Row<'a> {
    out: &'a Response,
    wall: f64,
    aa: &'a [f64],
}

/// `reference`: the reference's point-sampled and anti-aliased `a_y` (none for itself).
fn row(
    name: &str,
    model: &BearingModel,
    r: Row,
    reference: Option<(&[f64], &[f64])>,
    duration: f64,
) {
    let ay = &r.out.ay[SKIP..];
    let (diff, diff_aa) = reference.map_or((0.0, 0.0), |(p, a)| {
        (rel_rms_diff(&r.out.ay, p), rel_rms_diff(r.aa, a))
    });
    println!(
        "{name:22} {:12.5e} {:12.5e} {:10.2e} {:9} {:8} {:7.3} {:6.2} {:12.5e} {:10.2e}",
        envelope::peak(ay),
        envelope::envelope_line(ay, FS, model.bpfo_hz()),
        diff,
        r.out.stats.accepted,
        r.out.stats.rejected,
        r.wall,
        duration / r.wall,
        envelope::peak(&r.aa[SKIP..]),
        diff_aa
    );
}

fn main() {
    let duration: f64 = std::env::args()
        .filter_map(|a| a.parse().ok())
        .next()
        .unwrap_or(0.3);
    let model = faults::outer_spall();
    // the studies' tolerances (atol 1e-12 m, 1e-8 m/s, 1e-9 rad), with the
    // velocity tolerance tightened with rtol below 1e-6 (down to 1e-12 m/s) so that it does
    // not cap the convergence
    let switch = std::env::args().any(|a| a == "switch");
    let dp = |rtol: f64, switch: bool| {
        let velocity_atol = (1e-8 * (rtol / 1e-6).min(1.0)).max(1e-12);
        let atol = component_atol(&model, DEFAULT_ATOL, velocity_atol);
        DormandPrince54::new()
            .with_rtol(rtol)
            .unwrap()
            .with_atol_vec(atol)
            .and_then(|d| d.with_switch_location(switch))
            .unwrap()
    };
    let t0 = Instant::now();
    let reference = simulate_with(&model, &dp(1e-11, false), duration, FS, false).unwrap();
    let wall_ref = t0.elapsed().as_secs_f64();
    let reference_aa = anti_aliased(&model, &dp(1e-11, false), duration);
    println!("# cwru_6205 at 1797 rpm, spall at 270 deg, {duration} s, output {FS} Hz (first 0.04 s skipped)");
    println!("# method                 peak|ay|     BPFO_line    rel_rms_diff  accepted rejected  wall_s  sim_s/s  aa_peak|ay|  aa_rel_rms_diff");
    let r = Row {
        out: &reference,
        wall: wall_ref,
        aa: &reference_aa,
    };
    row("DP54 rtol 1e-11 (ref)", &model, r, None, duration);
    let refs = Some((&reference.ay[..], &reference_aa[..]));
    for rtol in [1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9] {
        let t0 = Instant::now();
        match simulate_with(&model, &dp(rtol, switch), duration, FS, false) {
            Ok(out) => {
                let wall = t0.elapsed().as_secs_f64();
                let aa = anti_aliased(&model, &dp(rtol, switch), duration);
                let r = Row {
                    out: &out,
                    wall,
                    aa: &aa,
                };
                row(&format!("DP54 rtol {rtol:.0e}"), &model, r, refs, duration);
            }
            Err(e) => println!("DP54 rtol {rtol:.0e}         failed: {e}"),
        }
    }
    for h in [8e-6, 4e-6, 2e-6, 1e-6, 5e-7, 2.5e-7, 1.25e-7] {
        let t0 = Instant::now();
        match simulate_with(&model, &Rk4::new(h).unwrap(), duration, FS, false) {
            Ok(out) => {
                let wall = t0.elapsed().as_secs_f64();
                let aa = anti_aliased(&model, &Rk4::new(h).unwrap(), duration);
                let r = Row {
                    out: &out,
                    wall,
                    aa: &aa,
                };
                row(&format!("RK4 h {h:.3e} s"), &model, r, refs, duration);
            }
            Err(e) => println!("RK4 h {h:.3e} s      failed: {e}"),
        }
    }
}
