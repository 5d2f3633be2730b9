//! scratch
use bearing_model::{presets, BearingModel};
use ode::{DormandPrince54, IntegratorExt, Rk4};
use std::f64::consts::PI;
fn run(model: &BearingModel, cage0: f64) -> Vec<Vec<f64>> {
    let y0 = model.static_equilibrium_at(cage0).unwrap().state;
    Rk4::new(2e-6).unwrap().solve_uniform(model, 0.0, &y0, 0.02, 10_000.0).unwrap().y
}
fn main() {
    let phi = 250f64.to_radians();
    let make = |angle: f64, rpm: f64| presets::cwru_6205_builder().unwrap().shaft_speed_rpm(rpm)
            .defect(presets::paper_defect(angle, 7.94e-3 / 2.0).unwrap()).build().unwrap();
    let a = run(&make(phi, 1797.0), 0.0);
    let b = run(&make(PI - phi, -1797.0), PI);
    for k in [0usize, 1, 10, 100, 200] {
        let (ya, yb) = (&a[k], &b[k]);
        let mut worst = 0.0f64;
        for i in 0..9 { worst = worst.max((ya[2 + i] - yb[2 + (9 - i) % 9]).abs()); }
        println!("k {k}: x {:e} {:e} y {:e} {:e} ball worst {:e}", ya[0], yb[0], ya[1], yb[1], worst);
    }
    // energy drift vs rtol
    let model = presets::cwru_6205_builder().unwrap().contact_damping(0.0).support_damping(0.0).load(0.0).shaft_speed(0.0).build().unwrap();
    let mut q = vec![0.0; model.n_dof()];
    q[0] = 3e-6; q[1] = -15e-6;
    let y0 = model.state_at_rest(&q, 0.1, 0.0).unwrap();
    let e0 = model.energies(&y0).unwrap().total();
    for rtol in [1e-6, 1e-8, 1e-10, 1e-12] {
        let dp = DormandPrince54::new().with_rtol(rtol).unwrap().with_atol(1e-18).unwrap();
        let mut worst = 0.0f64;
        let st = dp.sample_uniform(&model, 0.0, &y0, 0.01, 20000.0, |_t, y| {
            worst = worst.max((model.energies(y).unwrap().total() - e0).abs() / e0);
        }).unwrap();
        println!("rtol {rtol}: drift {worst:e}, steps {}", st.accepted);
    }
    for h in [1e-6, 5e-7, 2.5e-7] {
        let mut worst = 0.0f64;
        Rk4::new(h).unwrap().sample_uniform(&model, 0.0, &y0, 0.01, 20000.0, |_t, y| {
            worst = worst.max((model.energies(y).unwrap().total() - e0).abs() / e0);
        }).unwrap();
        println!("rk4 h {h}: drift {worst:e}");
    }
}
