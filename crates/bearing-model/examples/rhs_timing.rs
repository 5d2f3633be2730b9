//! Best-of-many timing of one right-hand-side evaluation (the minimum over 2000 batches of
//! 1000 calls, robust on a shared machine where criterion's mean is inflated by other
//! load), for the `cwru_6205` preset and for 7-20 balls on a 60 mm pitch circle, each with
//! the Table I spall at 270°.
//!
//! `cargo run --release -p bearing-model --example rhs_timing [-- batches [housing]]`
//!
//! With `housing`, only the `cwru_6205` in a moving housing with two resonances
//! (`docs/model.md` §14) is timed (so that a callgrind run counts that path alone).
//!
//! A small batch count (e.g. `-- 10`) makes a quick, repeatable workload for
//! `valgrind --tool=callgrind` (instructions per evaluation).
use bearing_model::{
    presets, BearingModel, ContactStiffness, Geometry, Housing, Material, Resonance,
};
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
    let defect = || presets::paper_defect(270f64.to_radians()).unwrap();
    let m = presets::cwru_6205_builder()
        .unwrap()
        .with_defect(defect())
        .unwrap()
        .build()
        .unwrap();
    if std::env::args().any(|a| a == "housing") {
        // in a moving housing with two resonances (docs/model.md §14)
        let housing = Housing::new(5.0, 2e8, 2e3)
            .and_then(|h| h.with_resonance(Resonance::new(0.05, 3000.0, 0.03)?))
            .and_then(|h| h.with_resonance(Resonance::new(0.01, 8000.0, 0.05)?))
            .unwrap();
        let mh = m
            .to_builder()
            .with_housing(housing)
            .unwrap()
            .build()
            .unwrap();
        println!(
            "cwru_6205 (9 balls) in a housing with 2 resonances: {:.1} ns per evaluation",
            best_ns(&mh, batches)
        );
        return;
    }
    println!(
        "cwru_6205 (9 balls): {:.1} ns per evaluation",
        best_ns(&m, batches)
    );
    for z in [7usize, 9, 12, 15, 20] {
        let geo = Geometry::new(z, 7.94e-3, 60e-3)
            .and_then(|g| g.with_diametral_clearance_m(10e-6))
            .unwrap();
        let m = presets::cwru_6205_builder()
            .unwrap()
            .with_geometry(geo)
            .unwrap()
            .with_ball_mass_kg(geo.ball_mass_kg(Material::STEEL.density_kg_m3()))
            .unwrap()
            .with_contact(ContactStiffness::Hertz(Material::STEEL))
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
}
