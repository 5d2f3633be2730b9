//! Criterion benches of the bearing model: one right-hand-side evaluation (9 balls, and
//! growth with 7..20 balls; per fault type: outer, inner, ball, all three; rigid housing,
//! and a moving housing with two resonances) and simulated seconds per wall-clock second
//! for `cwru_6205` at 1797 rpm with Dormand-Prince 5(4) and Tsitouras 5(4) (each also with
//! switch location, `docs/numerics.md` §1.14), rtol 1e-6,
//! output at 48 kHz, per fault type, and with the housing (one and two resonances).
//!
//! The fault types: outer = the Table I spall at 270°; inner = a 2 mm, 0.1 mm deep spall
//! (0.2 mm edge radius) on the inner race, on the load line at t = 0; ball = a 1 mm,
//! 50 µm deep pit (0.1 mm edge radius) on ball 0, facing the outer race at t = 0 (the
//! defects of `crates/bearing-model/tests/faults.rs`, in `examples/common/faults.rs`).
//!
//! `cargo bench -p bearing-model --bench model_rhs`
use bearing_model::{
    component_atol, presets, simulate_with, velocity_tolerance_integrator, BearingModel,
    DEFAULT_ATOL, DEFAULT_RTOL, VELOCITY_ATOL_M_PER_S,
};
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use std::hint::black_box;
use std::time::Duration;

#[path = "../crates/bearing-model/examples/common/faults.rs"]
mod faults;
use faults::{cwru_with_defects, fault_types, in_housing, outer_spall as cwru_with_defect};

/// The spalled `cwru_6205` in the housing of `faults::in_housing`.
fn cwru_in_housing(n_resonances: usize) -> BearingModel {
    in_housing(&cwru_with_defect(), n_resonances)
}

fn loaded_state(m: &BearingModel) -> Vec<f64> {
    let mut y = m.static_equilibrium().unwrap().state;
    // small velocities so every branch (damping, clamp) is exercised
    let l = m.state_layout();
    for (k, v) in y[l.velocities()].iter_mut().enumerate() {
        *v = 1e-4 * ((k as f64) * 0.7).sin();
    }
    y[l.cage_angle_index()] = 0.3; // cage angle: one ball near the defect
    y
}

fn bench_rhs(c: &mut Criterion) {
    let m = cwru_with_defect();
    let y = loaded_state(&m);
    let mut dy = vec![0.0; y.len()];
    c.bench_function("rhs_cwru_6205_9_balls", |b| {
        b.iter(|| m.derivatives(0.0, black_box(&y), black_box(&mut dy)))
    });
    let mh = cwru_in_housing(2);
    let yh = loaded_state(&mh);
    let mut dyh = vec![0.0; yh.len()];
    c.bench_function("rhs_cwru_6205_9_balls_housing_2_resonances", |b| {
        b.iter(|| mh.derivatives(0.0, black_box(&yh), black_box(&mut dyh)))
    });
    let mut g = c.benchmark_group("rhs_vs_balls");
    for z in [7usize, 9, 12, 15, 20] {
        // pitch diameter 60 mm so that up to 20 balls of 7.94 mm fit
        let m = presets::cwru_6205_with_n_balls_builder(z)
            .unwrap()
            .with_defect(presets::paper_defect(270f64.to_radians()).unwrap())
            .unwrap()
            .build()
            .unwrap();
        let y = loaded_state(&m);
        let mut dy = vec![0.0; y.len()];
        g.throughput(Throughput::Elements(z as u64));
        g.bench_with_input(BenchmarkId::from_parameter(z), &z, |b, _| {
            b.iter(|| m.derivatives(0.0, black_box(&y), black_box(&mut dy)))
        });
    }
    g.finish();
    let mut g = c.benchmark_group("rhs_fault_type");
    for (name, defects) in fault_types() {
        let m = cwru_with_defects(&defects);
        let y = loaded_state(&m);
        let mut dy = vec![0.0; y.len()];
        g.bench_function(name, |b| {
            b.iter(|| m.derivatives(0.0, black_box(&y), black_box(&mut dy)))
        });
    }
    g.finish();
}

/// One 0.1-s run of `m` at 48 kHz with `method`.
fn run<I: ode::Integrator>(m: &BearingModel, method: &I) -> bearing_model::Response {
    simulate_with(black_box(m), method, 0.1, 48_000.0, false).unwrap()
}

/// Dormand-Prince 5(4) at the studies' tolerances (rtol 1e-6, atol 1e-12 m / 1e-8 m/s /
/// 1e-9 rad, `docs/numerics.md`) for `m`'s state.
fn dp54(m: &BearingModel) -> ode::DormandPrince54 {
    velocity_tolerance_integrator(m, DEFAULT_RTOL).unwrap()
}

fn bench_simulate(c: &mut Criterion) {
    let m = cwru_with_defect();
    let dp = dp54(&m);
    let mut g = c.benchmark_group("simulate_cwru_6205_1797rpm_dp54_rtol1e-6_48kHz");
    g.sample_size(10).measurement_time(Duration::from_secs(8));
    g.bench_function("0.1_s_simulated", |b| b.iter(|| run(&m, &dp)));
    let tsit5 = ode::Tsitouras54::new()
        .with_rtol(DEFAULT_RTOL)
        .and_then(|t| t.with_atol_vec(component_atol(&m, DEFAULT_ATOL, VELOCITY_ATOL_M_PER_S)))
        .unwrap();
    g.bench_function("0.1_s_simulated_tsit5", |b| b.iter(|| run(&m, &tsit5)));
    // stepping onto the contact switches (`docs/numerics.md` §1.14), same tolerances
    let dp_switch = dp.clone().with_switch_location(true).unwrap();
    g.bench_function("0.1_s_simulated_switch_location", |b| {
        b.iter(|| run(&m, &dp_switch))
    });
    let tsit5_switch = tsit5.clone().with_switch_location(true).unwrap();
    g.bench_function("0.1_s_simulated_tsit5_switch_location", |b| {
        b.iter(|| run(&m, &tsit5_switch))
    });
    for n_res in [1usize, 2] {
        let mh = cwru_in_housing(n_res);
        let dp = dp54(&mh);
        g.bench_function(format!("0.1_s_simulated_housing_{n_res}_resonances"), |b| {
            b.iter(|| run(&mh, &dp))
        });
    }
    g.finish();
    // simulated seconds per wall second = 0.1 s / the time of one iteration
    let mut g = c.benchmark_group("simulate_fault_type_0.1_s_dp54_rtol1e-6_48kHz");
    g.sample_size(10).measurement_time(Duration::from_secs(8));
    for (name, defects) in fault_types() {
        let m = cwru_with_defects(&defects);
        let dp = dp54(&m);
        g.bench_function(name, |b| b.iter(|| run(&m, &dp)));
    }
    g.finish();
}

criterion_group! {
    name = rhs;
    config = Criterion::default().sample_size(20).measurement_time(Duration::from_secs(2)).warm_up_time(Duration::from_millis(500));
    targets = bench_rhs
}
criterion_group!(sim, bench_simulate);
criterion_main!(rhs, sim);
