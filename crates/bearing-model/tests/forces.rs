//! Generalised forces against the energies they derive from.
//!
//! Reference: Lagrange's equations themselves — the conservative forces must equal
//! `−∂U/∂q` and the damping forces `−∂F/∂q̇` (central finite differences of the model's
//! own energy functions `U` and `F`, which are written from the energies independently of
//! the force code), and the accelerations of the right-hand side must make the Lagrangian
//! residual vanish.
use bearing_model::{
    presets, BearingModel, ContactLaw, ContactStiffness, Defect, HalfSine, RollingElements,
    SinusoidalSpeed, Slip,
};
use proptest::prelude::*;

fn models() -> Vec<BearingModel> {
    // a smooth 3 mm, 5 µm half-sine on the outer race at 270°
    let outer_half_sine = || {
        Defect::outer(
            1.5 * std::f64::consts::PI,
            HalfSine::new(3e-3, 5e-6).unwrap(),
        )
        .unwrap()
    };
    let hertz = presets::cwru_6205_builder()
        .unwrap()
        .with_defect(outer_half_sine())
        .unwrap()
        .build()
        .unwrap();
    let linear = presets::paper_table_i_builder()
        .unwrap()
        .with_defect(presets::paper_defect(1.5 * std::f64::consts::PI).unwrap())
        .unwrap()
        .build()
        .unwrap();
    let roller_law = presets::cwru_6205_builder()
        .unwrap()
        .with_contact(ContactStiffness::Explicit {
            law: ContactLaw::Line,
            inner: 5e8,
            outer: 6e8,
        })
        .unwrap()
        .build()
        .unwrap();
    // smooth defects on every race (a 6 mm half-sine on ball 0 faces a race over a
    // quarter of each spin turn each), a fluctuating speed and slip: the forces at a time t
    let all_races = presets::cwru_6205_builder()
        .unwrap()
        .with_defect(outer_half_sine())
        .unwrap()
        .with_defect(Defect::inner(4.0, HalfSine::new(3e-3, 5e-6).unwrap()).unwrap())
        .unwrap()
        .with_defect(Defect::ball(0, 0.0, HalfSine::new(6e-3, 5e-6).unwrap()).unwrap())
        .unwrap()
        .with_speed_profile(SinusoidalSpeed::new(188.0, 30.0, 20.0).unwrap())
        .unwrap()
        .with_slip(Slip::new(0.02, 11).unwrap())
        .unwrap()
        .build()
        .unwrap();
    // a moving housing with two resonances (the contacts see the ring relative to it, the
    // balls' coordinates are measured in it), on the spalled bearing and on the one with
    // defects on every race and a fluctuating, slipping speed
    let housing = presets::example_housing(2).unwrap();
    let hertz_housing = hertz
        .to_builder()
        .with_housing(housing.clone())
        .unwrap()
        .build()
        .unwrap();
    let all_races_housing = all_races
        .to_builder()
        .with_housing(housing)
        .unwrap()
        .build()
        .unwrap();
    // quasi-static balls (no ball coordinates): defects on every race with the varying,
    // slipping speed, rigid and in the housing, and the spalled bearing in the housing
    let quasi_static = |m: &BearingModel| {
        m.to_builder()
            .with_rolling_elements(RollingElements::QuasiStatic)
            .unwrap()
            .build()
            .unwrap()
    };
    let qs = [
        quasi_static(&all_races),
        quasi_static(&all_races_housing),
        quasi_static(&hertz_housing),
    ];
    // the fan-end 6203 (8 balls, its own Hertz stiffnesses) with the half-sine at 270°
    let fan_end = presets::cwru_6203_builder()
        .unwrap()
        .with_defect(outer_half_sine())
        .unwrap()
        .build()
        .unwrap();
    let mut all = vec![
        hertz,
        linear,
        roller_law,
        all_races,
        hertz_housing,
        all_races_housing,
    ];
    all.extend(qs);
    all.push(fan_end);
    all
}

/// Number of models of [`models`].
const N_MODELS: usize = 10;

/// A loaded state: static equilibrium, perturbed in every position by up to `scale` and
/// given small velocities.
fn perturbed(m: &BearingModel, cage: f64, dq: &[f64], dv: &[f64]) -> Vec<f64> {
    let mut y = m.static_equilibrium_at(cage).unwrap().state;
    let n = m.state_layout().n_dof();
    let scale = (-y[1]).abs().max(1e-7) * 0.2;
    for j in 0..n {
        y[j] += scale * dq[j % dq.len()];
        y[n + j] = 1e-6 * dv[j % dv.len()];
    }
    y
}

/// True if some contact is in compression (`δ > 0`) but carries no force: the clamp
/// `max(0, K δ^n + c δ̇)` is active.
fn any_contact_clamped(m: &BearingModel, t: f64, y: &[f64]) -> bool {
    let z = m.n_balls();
    let (mut fi, mut fo, mut di, mut d_o) =
        (vec![0.0; z], vec![0.0; z], vec![0.0; z], vec![0.0; z]);
    m.contact_forces(t, y, &mut fi, &mut fo).unwrap();
    m.contact_deflections(y, &mut di, &mut d_o).unwrap();
    (0..z).any(|i| (di[i] > 0.0 && fi[i] == 0.0) || (d_o[i] > 0.0 && fo[i] == 0.0))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    #[test]
    fn forces_are_energy_gradients(
        cage in 0.0f64..7.0,
        dq in proptest::collection::vec(-1.0f64..1.0, 17),
        dv in proptest::collection::vec(-1.0f64..1.0, 17),
        which in 0usize..N_MODELS,
        t in 0.0f64..0.05,
    ) {
        let m = &models()[which];
        let mut y = perturbed(m, cage, &dq, &dv);
        let n = m.state_layout().n_dof();
        y[2 * n + 1] = 150.0 * t; // the shaft angle at t (the inner-race defect turns)
        // `−∂F/∂q̇` is the damping force only while no contact force is clamped at zero
        // (documented on `generalized_forces`); a state with a clamped contact (in
        // compression, yet zero force because the damper would pull) is outside this
        // identity — e.g. a ball on the spall's edge, where the rolling term h'(θ)·ω_c of
        // the compression rate is large. The clamp itself is tested in the crate's units.
        prop_assume!(!any_contact_clamped(m, t, &y));
        let (mut cons, mut diss) = (vec![0.0; n], vec![0.0; n]);
        m.generalized_forces(t, &y, &mut cons, &mut diss).unwrap();
        let force_scale = m.load_n().abs().max(1.0);
        for j in 0..n {
            // −∂U/∂q_j by central differences (step 1e-11 m, far below the µm deflections)
            let h = 1e-11;
            let (mut yp, mut ym) = (y.clone(), y.clone());
            yp[j] += h;
            ym[j] -= h;
            let du = (m.energies(t, &yp).unwrap().potential - m.energies(t, &ym).unwrap().potential) / (2.0 * h);
            prop_assert!((cons[j] + du).abs() < 1e-5 * force_scale, "dU/dq[{j}]: {} vs {}", cons[j], -du);
            // −∂F/∂q̇_j (F is quadratic in q̇: central differences are exact up to rounding)
            let hv = 1e-7;
            let (mut yp, mut ym) = (y.clone(), y.clone());
            yp[n + j] += hv;
            ym[n + j] -= hv;
            let df = (m.energies(t, &yp).unwrap().rayleigh - m.energies(t, &ym).unwrap().rayleigh) / (2.0 * hv);
            prop_assert!((diss[j] + df).abs() < 1e-6 * force_scale.max(diss[j].abs()), "dF/dqd[{j}]: {} vs {}", diss[j], -df);
        }
    }

    #[test]
    fn residual_vanishes_at_the_equations_accelerations(
        cage in 0.0f64..7.0,
        dq in proptest::collection::vec(-1.0f64..1.0, 17),
        dv in proptest::collection::vec(-1.0f64..1.0, 17),
        which in 0usize..N_MODELS,
        t in 0.0f64..0.05,
    ) {
        let m = &models()[which];
        let mut y = perturbed(m, cage, &dq, &dv);
        let n = m.state_layout().n_dof();
        y[2 * n + 1] = 150.0 * t;
        // larger velocities too: the clamp (no pulling) may be active here
        for v in &mut y[n..2 * n] {
            *v *= 1e3;
        }
        let mut dy = vec![0.0; y.len()];
        m.derivatives(t, &y, &mut dy);
        let mut r = vec![0.0; n];
        m.residual(t, &y, &dy[n..2 * n], &mut r).unwrap();
        let scale = m.load_n().abs().max(1.0);
        for (j, rj) in r.iter().enumerate() {
            prop_assert!(rj.abs() < 1e-9 * scale, "residual[{j}] = {rj}");
        }
        // the acceleration output is the same as the right-hand side's
        let a = m.inner_race_acceleration(t, &y).unwrap();
        prop_assert_eq!(a[0], dy[n]);
        prop_assert_eq!(a[1], dy[n + 1]);
    }

    #[test]
    fn dissipated_power_is_twice_rayleigh_without_clamp_and_rotation(
        dq in proptest::collection::vec(-1.0f64..1.0, 11),
        dv in proptest::collection::vec(-1.0f64..1.0, 11),
    ) {
        // Rayleigh's theorem: for F quadratic in q̇, Σ q̇ ∂F/∂q̇ = 2F
        let m = presets::cwru_6205_builder().unwrap().with_shaft_speed_rad_s(0.0).unwrap().build().unwrap();
        let mut y = perturbed(&m, 0.0, &dq, &dv);
        for v in &mut y[11..22] {
            *v *= 100.0; // |q̇| < 1e-4 m/s
        }
        // smooth case only: every contact clearly open or clearly closed (|δ| > 10 nm, so
        // the elastic force K δ^1.5 > 0.026 N exceeds any damper force c|δ̇| < 0.01 N here)
        let (mut di, mut d_o) = (vec![0.0; 9], vec![0.0; 9]);
        m.contact_deflections(&y, &mut di, &mut d_o).unwrap();
        prop_assume!(di.iter().chain(&d_o).all(|d| d.abs() > 1e-8));
        let e = m.energies(0.0, &y).unwrap();
        // P is formed as (N − E)·δ̇ with N ≈ E ≈ 500 N: rounding 1e-16·500 N against c δ̇
        prop_assert!((e.dissipated_power - 2.0 * e.rayleigh).abs() <= 1e-8 * e.rayleigh.abs().max(1e-30));
    }
}

#[test]
fn wrong_lengths_are_errors() {
    let m = presets::cwru_6205().unwrap();
    assert!(m.energies(0.0, &[0.0; 3]).is_err());
    let y = m.static_equilibrium().unwrap().state;
    let mut r = vec![0.0; 3];
    assert!(m.residual(0.0, &y, &[0.0; 11], &mut r).is_err());
}
