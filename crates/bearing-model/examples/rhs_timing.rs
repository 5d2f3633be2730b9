//! Best-of-many timing of one right-hand-side evaluation (the minimum over 2000 batches of
//! 1000 calls, robust on a shared machine where criterion's mean is inflated by other
//! load), for the `cwru_6205` preset and for 7-20 balls on a 60 mm pitch circle, each with
//! the Table I spall at 270°; then for `cwru_6205` with each fault type (outer: the Table
//! I spall at 270°; inner: a 2 mm, 0.1 mm deep spall on the inner race, on the load line
//! at t = 0; ball: a 1 mm, 50 µm deep pit on ball 0; and all three at once — the defects
//! of `tests/faults.rs` and of the `model_rhs` bench).
//!
//! `cargo run --release -p bearing-model --example rhs_timing [-- batches] [fault | housing]`
//!
//! With a fault name (`outer`, `inner`, `ball`, `outer+inner+ball`) only that case runs:
//! one model per process, so that `callgrind` counts its instructions alone. With
//! `housing`, only the `cwru_6205` in a moving housing with two resonances
//! (`docs/model.md` §14) is timed.
//!
//! A small batch count (e.g. `-- 10`) makes a quick, repeatable workload for
//! `valgrind --tool=callgrind` (instructions per evaluation).
#[path = "common/faults.rs"]
mod faults;

use bearing_model::{presets, BearingModel};
use faults::{cwru_with_defects, fault_types, in_housing};
use std::hint::black_box;
use std::time::Instant;

fn best_ns(m: &BearingModel, batches: usize) -> f64 {
    let mut y = m.static_equilibrium().unwrap().state;
    let l = m.state_layout();
    for (k, v) in y[l.velocities()].iter_mut().enumerate() {
        *v = 1e-4 * ((k as f64) * 0.7).sin();
    }
    y[l.cage_angle_index()] = 0.3;
    let mut dy = vec![0.0; y.len()];
    let mut best = f64::INFINITY;
    for _ in 0..batches {
        let t0 = Instant::now();
        for _ in 0..1000 {
            m.derivatives(0.0, black_box(&y), black_box(&mut dy));
        }
        best = best.min(t0.elapsed().as_secs_f64() / 1000.0);
    }
    best * 1e9
}

fn main() {
    let batches: usize = std::env::args()
        .filter_map(|a| a.parse().ok())
        .next()
        .unwrap_or(2000);
    let only: Option<String> = std::env::args()
        .skip(1)
        .find(|a| a.parse::<usize>().is_err());
    let defect = || presets::paper_defect(270f64.to_radians()).unwrap();
    let m = presets::cwru_6205_builder()
        .unwrap()
        .with_defect(defect())
        .unwrap()
        .build()
        .unwrap();
    if only.as_deref() == Some("housing") {
        println!(
            "cwru_6205 (9 balls) in a housing with 2 resonances: {:.1} ns per evaluation",
            best_ns(&in_housing(&m, 2), batches)
        );
        return;
    }
    if only.is_none() {
        println!(
            "cwru_6205 (9 balls): {:.1} ns per evaluation",
            best_ns(&m, batches)
        );
    }
    for z in [7usize, 9, 12, 15, 20]
        .into_iter()
        .filter(|_| only.is_none())
    {
        let m = presets::cwru_6205_with_n_balls_builder(z)
            .unwrap()
            .with_defect(defect())
            .unwrap()
            .build()
            .unwrap();
        let t = best_ns(&m, batches);
        println!(
            "{z:2} balls (d_m 60 mm): {t:6.1} ns, {:.1} ns per ball",
            t / z as f64
        );
    }
    for (name, defects) in fault_types()
        .into_iter()
        .filter(|(n, _)| only.as_deref().is_none_or(|o| o == *n))
    {
        let t = best_ns(&cwru_with_defects(&defects), batches);
        println!("cwru_6205, fault {name}: {t:6.1} ns per evaluation");
    }
}
