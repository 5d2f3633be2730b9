//! Energy balances along runs (reference: Lagrangian mechanics — conservation of `T + U`
//! for a conservative scleronomic system, the power balance `dE/dt = −2F + Q·q̇` with a
//! Rayleigh function, and the Jacobi-integral balance `dh/dt = −∂L/∂t − P + Q·q̇` for the
//! rheonomic cage constraint, with defects on every race and a time-varying, slipping
//! cage speed, where `−∂L/∂t = ∂U/∂t − ∂T/∂t`).
//!
//! Each run integrates the model's state together with the integral of the predicted rate,
//! so the check is `E(t) − E(0) = ∫ rate dt` to the integrator's accuracy.
use bearing_kinematics::units;
use bearing_model::{
    presets, BearingModel, Defect, EdgeRadius, Energies, HalfSine, Housing, LinearRamp,
    ModelBuilder, Resonance, RollingElements, SinusoidalSpeed, Slip,
};
use ode::{DormandPrince54, IntegratorExt};

/// Integrates `model` from `y0` for `t_end` with extra components `∫ rates(y) dt`, and
/// returns the worst `|value(y) − value(y0) − ∫ rate|` relative to `∫ |flows| dt + |value|`
/// for each of the `k` balances.
fn worst_mismatch<const K: usize>(
    model: &BearingModel,
    y0: &[f64],
    t_end: f64,
    rtol: f64,
    value: impl Fn(f64, &[f64]) -> [f64; K],
    rates: impl Fn(f64, &[f64]) -> ([f64; K], f64),
) -> [f64; K] {
    let m = y0.len();
    let sys = |t: f64, y: &Vec<f64>, dy: &mut Vec<f64>| {
        model.derivatives(t, &y[..m], &mut dy[..m]);
        let (r, flow) = rates(t, &y[..m]);
        dy[m..m + K].copy_from_slice(&r);
        dy[m + K] = flow;
    };
    let mut ya = y0.to_vec();
    ya.extend([0.0; K]);
    ya.push(0.0);
    let v0 = value(0.0, y0);
    let mut worst = [0.0f64; K];
    let dp = DormandPrince54::new()
        .with_rtol(rtol)
        .unwrap()
        .with_atol(1e-16)
        .unwrap();
    dp.sample_uniform(&sys, 0.0, &ya, t_end, 20_000.0, |t, y| {
        let v = value(t, &y[..m]);
        let scale = y[m + K] + v.iter().chain(&v0).fold(0.0f64, |a, b| a.max(b.abs()));
        for k in 0..K {
            worst[k] = worst[k].max((v[k] - v0[k] - y[m + k]).abs() / scale);
        }
    })
    .unwrap();
    worst
}

/// The Jacobi balance of `model` from its static equilibrium over 25 ms with the term
/// `missing(e)` (W) left out of the rate: the worst mismatch, which must be far above the
/// balance's own for the balance test to be able to fail.
fn jacobi_mismatch_without(model: &BearingModel, missing: impl Fn(&Energies) -> f64) -> f64 {
    let y0 = model.static_equilibrium().unwrap().state;
    let e = |t: f64, y: &[f64]| model.energies(t, y).unwrap();
    worst_mismatch(
        model,
        &y0,
        0.025,
        1e-10,
        |t, y| [e(t, y).jacobi()],
        |t, y| {
            let en = e(t, y);
            (
                [en.jacobi_rate() - missing(&en)],
                en.potential_explicit_rate.abs() + en.dissipated_power.abs() + en.load_power.abs(),
            )
        },
    )[0]
}

#[test]
fn conservative_energy_is_constant() {
    // no damping, no load, no rotation: E = T + U is a first integral
    let model = presets::cwru_6205_builder()
        .unwrap()
        .with_contact_damping_n_s_per_m(0.0)
        .unwrap()
        .with_support_damping_n_s_per_m(0.0)
        .unwrap()
        .with_load_n(0.0)
        .unwrap()
        .with_shaft_speed_rad_s(0.0)
        .unwrap()
        .build()
        .unwrap();
    let mut q = vec![0.0; model.state_layout().n_dof()];
    q[0] = 3e-6;
    q[1] = -15e-6; // ring pushed into the bottom balls, released at rest
    let y0 = model.state_layout().state_at_rest(&q, 0.1, 0.0).unwrap();
    let w = energy_drift(&model, &y0);
    // the drift is the integrator's: it converges with the tolerance (1.7e-3 at rtol 1e-6,
    // 1.2e-6 at 1e-10, 1.7e-8 at 1e-12: rattling balls without damping make many contact
    // onsets, where the δ^1.5 law is not smooth)
    assert!(w < 1e-7, "relative energy drift {w}");
}

#[test]
fn power_balance_with_damping_and_load() {
    // damping and load, no rotation: dE/dt = −2F + Q·q̇ (smooth case: all contacts stay
    // engaged, no force clamped, so the model's dissipated power P equals 2F)
    let model = presets::cwru_6205_builder()
        .unwrap()
        .with_shaft_speed_rad_s(0.0)
        .unwrap()
        .build()
        .unwrap();
    let mut y0 = model.static_equilibrium().unwrap().state;
    y0[0] += 5e-8;
    y0[model.state_layout().n_dof() + 1] = 1e-4;
    assert_power_balance(&model, &y0);
}

#[test]
fn jacobi_integral_balance_with_rotation_and_defect() {
    // balls driven round at the cage speed (rheonomic), defect on the load line, damping,
    // clamped contacts, impacts: dh/dt = ∂U/∂t − P + Q·q̇ with h = T2 − T0 + U
    let model = presets::cwru_6205_builder()
        .unwrap()
        .with_defect(presets::paper_defect(1.5 * std::f64::consts::PI).unwrap())
        .unwrap()
        .build()
        .unwrap();
    let (w, wrong) = jacobi_and_energy_mismatch(&model, 0.025);
    assert!(w < 1e-6, "Jacobi balance violated: {w}");
    // and T + U alone is NOT conserved here (the constraint does work): the test can fail
    assert!(
        wrong > 100.0 * w,
        "T + U balance should fail with rotation: {wrong} vs {w}"
    );
}

/// The worst mismatch of the Jacobi balance `dh/dt = jacobi_rate` and of the (wrong with
/// rotation) balance `dE/dt = −P + Q·q̇` along a run of `model` from its equilibrium.
fn jacobi_and_energy_mismatch(model: &BearingModel, t_end: f64) -> (f64, f64) {
    let y0 = model.static_equilibrium().unwrap().state;
    let e = |t: f64, y: &[f64]| model.energies(t, y).unwrap();
    let w = worst_mismatch(
        model,
        &y0,
        t_end,
        1e-10,
        |t, y| [e(t, y).jacobi()],
        |t, y| {
            let en = e(t, y);
            (
                [en.jacobi_rate()],
                en.potential_explicit_rate.abs()
                    + en.kinetic_explicit_rate.abs()
                    + en.dissipated_power.abs()
                    + en.load_power.abs(),
            )
        },
    );
    let wrong = worst_mismatch(
        model,
        &y0,
        t_end,
        1e-10,
        |t, y| [e(t, y).total()],
        |t, y| {
            let en = e(t, y);
            (
                [-en.dissipated_power + en.load_power],
                en.dissipated_power + en.load_power.abs(),
            )
        },
    );
    (w[0], wrong[0])
}

/// The 6205 with a defect on each race: an inner-race spall on the load line at t = 0 and
/// a pit on ball 2.
fn all_races() -> ModelBuilder {
    let pi = std::f64::consts::PI;
    presets::cwru_6205_builder()
        .unwrap()
        .with_defect(presets::paper_defect(0.3 * pi).unwrap())
        .unwrap()
        .with_defect(
            Defect::inner(1.5 * pi, EdgeRadius::new(2e-3, 0.1e-3, 0.2e-3).unwrap()).unwrap(),
        )
        .unwrap()
        .with_defect(Defect::ball(2, 0.5, HalfSine::new(1e-3, 20e-6).unwrap()).unwrap())
        .unwrap()
}

#[test]
fn jacobi_integral_balance_with_inner_race_and_ball_defects() {
    let model = all_races().build().unwrap();
    let (w, wrong) = jacobi_and_energy_mismatch(&model, 0.025);
    assert!(w < 1e-6, "Jacobi balance violated: {w}");
    assert!(wrong > 100.0 * w, "{wrong} vs {w}");
}

#[test]
fn jacobi_integral_balance_with_varying_speed_and_slip() {
    // a fast ramp (1797 → 3000 rpm in 20 ms), 2 % slip: the explicit time derivative of
    // the kinetic energy, ∂T/∂t = Σ m_b q² ω_c ω̇_c, enters the balance
    let w0 = units::rpm_to_rad_per_s(1797.0);
    let ramp = all_races()
        .with_speed_profile(LinearRamp::new(w0, units::rpm_to_rad_per_s(3000.0), 0.02).unwrap())
        .unwrap()
        .with_slip(Slip::new(0.02, 3).unwrap())
        .unwrap()
        .build()
        .unwrap();
    let (w, _) = jacobi_and_energy_mismatch(&ramp, 0.025);
    assert!(
        w < 1e-6,
        "Jacobi balance with a ramp and slip violated: {w}"
    );
    // the same without the term −∂T/∂t does not balance: the test can fail
    let without = jacobi_mismatch_without(&ramp, |en| -en.kinetic_explicit_rate);
    assert!(without > 100.0 * w, "without ∂T/∂t: {without} vs {w}");
    // a sinusoidal fluctuation too
    let fluct = all_races()
        .with_speed_profile(SinusoidalSpeed::new(w0, 0.2 * w0, 80.0).unwrap())
        .unwrap()
        .build()
        .unwrap();
    let (w, _) = jacobi_and_energy_mismatch(&fluct, 0.025);
    assert!(
        w < 1e-6,
        "Jacobi balance with a fluctuating speed violated: {w}"
    );
}

#[test]
fn jacobi_integral_balance_with_a_wandering_ball_axis() {
    // the ball pit's latitude wanders (rms 40°, knots every 0.002 cage revolution, so
    // that it crosses the band's edges during the passes of this short run): its drop
    // g(λ(θ_c))·h is another explicit function of time, whose rate must enter ∂U/∂t
    // (without the term h·dg/dθ_c the mismatch is 1e-5)
    let wander = bearing_model::BallAxisWander::new(40.0, 5)
        .unwrap()
        .with_knot_spacing_rev(0.002)
        .unwrap();
    let model = all_races()
        .with_ball_axis_wander(wander)
        .unwrap()
        .build()
        .unwrap();
    assert_eq!(model.ball_axis_wander(), Some(wander));
    let (w, wrong) = jacobi_and_energy_mismatch(&model, 0.025);
    assert!(
        w < 1e-6,
        "Jacobi balance with a wandering axis violated: {w}"
    );
    assert!(wrong > 100.0 * w, "{wrong} vs {w}");
}

#[test]
fn jacobi_integral_balance_with_rough_and_wavy_surfaces() {
    // the surfaces' drops are explicit functions of the cage and shaft angles, on every
    // contact at every instant: their rates must enter ∂U/∂t (bearing_model::surface);
    // 0.1 µm of roughness on every surface and 1 µm of waviness on each race and a ball
    use bearing_model::{Race, Roughness, Surfaces, Waviness};
    let mut surfaces = Surfaces::new()
        .with_all(Roughness::new(0.1e-6).unwrap())
        .with_seed(7);
    for (race, order) in [
        (Race::Outer, 10),
        (Race::Inner, 8),
        (Race::Ball { ball: 1 }, 2),
    ] {
        surfaces = surfaces.with_waviness(Waviness::new(race, order, 1e-6, 0.4).unwrap());
    }
    let rough = all_races().with_surfaces(surfaces).unwrap();
    let model = rough.clone().build().unwrap();
    let (w, wrong) = jacobi_and_energy_mismatch(&model, 0.025);
    assert!(w < 1e-6, "Jacobi balance with rough surfaces violated: {w}");
    assert!(wrong > 100.0 * w, "{wrong} vs {w}");
    // the quasi-static balls take them too, rigid and in the housing
    for housed in [false, true] {
        let (w, _) = jacobi_and_energy_mismatch(&quasi_static(rough.clone(), housed), 0.025);
        assert!(w < 1e-6, "quasi-static, housing {housed}: {w}");
    }
}

#[test]
fn jacobi_integral_balance_with_the_rotors_forces() {
    // the rotor's forces (bearing_model::rotor) are prescribed external forces on the
    // inner race: their power F·ṙ enters Q·q̇ (`load_power`); large ones (beside
    // W = 1000 N: 280 N unbalance, 100 + 50 N misalignment, 100 N pull at 120 Hz) over
    // the defects of every race, inertial and quasi-static balls, rigid and in the
    // housing, and along a speed ramp (the unbalance's tangential part m e ω̇_s)
    use bearing_model::Rotor;
    let rotor = Rotor::default()
        .with_unbalance_kg_m(8e-3)
        .unwrap()
        .with_misalignment_n(100.0, 50.0)
        .unwrap()
        .with_mains_pull(60.0, 100.0)
        .unwrap()
        .with_mains_direction_deg(250.0)
        .unwrap();
    let driven = all_races().with_rotor(rotor).unwrap();
    // and a speed ramp (the unbalance's tangential part m e ω̇_s)
    let ramp = LinearRamp::new(
        units::rpm_to_rad_per_s(1797.0),
        units::rpm_to_rad_per_s(2400.0),
        0.02,
    )
    .unwrap();
    let inertial = [
        driven.clone().build().unwrap(),
        driven
            .clone()
            .with_housing(housing())
            .unwrap()
            .build()
            .unwrap(),
        driven
            .clone()
            .with_speed_profile(ramp)
            .unwrap()
            .build()
            .unwrap(),
    ];
    let models = inertial
        .into_iter()
        .chain([false, true].map(|housed| quasi_static(driven.clone(), housed)));
    for model in models {
        let (w, wrong) = jacobi_and_energy_mismatch(&model, 0.025);
        assert!(
            w < 1e-6,
            "Jacobi balance with the rotor's forces violated: {w}"
        );
        assert!(wrong > 100.0 * w, "{wrong} vs {w}");
        // without the rotor's power (the rate of the same model without a rotor, whose
        // energies differ in the load power only) it does not balance: the test can fail
        let twin = model
            .to_builder()
            .with_rotor(Rotor::default())
            .unwrap()
            .build()
            .unwrap();
        let y0 = model.static_equilibrium().unwrap().state;
        let missing = worst_mismatch(
            &model,
            &y0,
            0.025,
            1e-10,
            |t, y| [model.energies(t, y).unwrap().jacobi()],
            |t, y| {
                let (en, en0) = (model.energies(t, y).unwrap(), twin.energies(t, y).unwrap());
                (
                    [en.jacobi_rate() - en.load_power + en0.load_power],
                    en.potential_explicit_rate.abs()
                        + en.dissipated_power.abs()
                        + en.load_power.abs(),
                )
            },
        )[0];
        assert!(missing > 100.0 * w, "{missing} vs {w}");
    }
}

/// A housing (5 kg on 2e8 N/m) with two resonances (3 kHz and 8 kHz), damped.
fn housing() -> Housing {
    presets::example_housing(2).unwrap()
}

#[test]
fn conservative_energy_is_constant_with_a_housing() {
    // an undamped housing (no resonance: a resonance is damped by definition), no contact
    // damping, no load, no rotation: T + U is a first integral, with the balls' kinetic
    // energy ½ m_b |ṙ_h + q̇ e|² coupling them to the housing
    let model = presets::cwru_6205_builder()
        .unwrap()
        .with_contact_damping_n_s_per_m(0.0)
        .unwrap()
        .with_support_damping_n_s_per_m(0.0)
        .unwrap()
        .with_load_n(0.0)
        .unwrap()
        .with_shaft_speed_rad_s(0.0)
        .unwrap()
        .with_housing(Housing::new(2.0, 5e7, 0.0).unwrap())
        .unwrap()
        .build()
        .unwrap();
    let l = *model.state_layout();
    let mut q = vec![0.0; l.n_dof()];
    q[0] = 3e-6;
    q[1] = -15e-6; // ring pushed into the bottom balls
    q[l.housing_index()] = 2e-6; // and the housing off centre, released at rest
    let y0 = l.state_at_rest(&q, 0.1, 0.0).unwrap();
    let w = energy_drift(&model, &y0);
    assert!(w < 1e-7, "relative energy drift {w}");
}

#[test]
fn power_balance_with_a_housing_and_resonances() {
    // damping and load, no rotation: dE/dt = −2F + Q·q̇ (smooth: contacts stay engaged)
    let model = presets::cwru_6205_builder()
        .unwrap()
        .with_shaft_speed_rad_s(0.0)
        .unwrap()
        .with_housing(housing())
        .unwrap()
        .build()
        .unwrap();
    let l = *model.state_layout();
    let mut y0 = model.static_equilibrium().unwrap().state;
    y0[0] += 5e-8;
    y0[l.velocity_index(1)] = 1e-4;
    y0[l.velocity_index(l.body_index(2))] = 1e-3; // the 8 kHz resonance moving
    assert_power_balance(&model, &y0);
}

#[test]
fn jacobi_integral_balance_with_a_housing() {
    // rotation, a spall on the load line, clamped contacts and impacts, the housing and
    // its resonances ringing: dh/dt = ∂U/∂t − ∂T/∂t − P + Q·q̇ with h = T₂ − T₀ + U, T₂
    // and ∂T/∂t holding the balls carried by the housing (T₁ = Σ m_b q ω_c ṙ_h·n drops
    // out of h); with isotropic links and with links of principal axes
    for (name, h) in [
        ("isotropic", housing()),
        ("anisotropic", anisotropic_housing()),
    ] {
        let model = presets::cwru_6205_builder()
            .unwrap()
            .with_defect(presets::paper_defect(1.5 * std::f64::consts::PI).unwrap())
            .unwrap()
            .with_housing(h)
            .unwrap()
            .build()
            .unwrap();
        let (w, wrong) = jacobi_and_energy_mismatch(&model, 0.025);
        assert!(w < 1e-6, "{name} links: Jacobi balance violated: {w}");
        assert!(wrong > 100.0 * w, "{name} links: {wrong} vs {w}");
    }
}

/// The test housing with anisotropic resonance links: principal axes at 40° and 115°,
/// the transverse frequencies 0.8 and 1.3 times the principal ones.
fn anisotropic_housing() -> Housing {
    let r = |m, f, z, ratio, axis_deg: f64| {
        Resonance::new(m, f, z)
            .unwrap()
            .with_anisotropy(ratio, axis_deg.to_radians())
            .unwrap()
    };
    Housing::new(5.0, 2e8, 2e3)
        .unwrap()
        .with_resonance(r(0.05, 3000.0, 0.03, 0.8, 40.0))
        .unwrap()
        .with_resonance(r(0.01, 8000.0, 0.05, 1.3, 115.0))
        .unwrap()
}

#[test]
fn power_balance_with_anisotropic_resonances() {
    // the links' stiffness and damping are 2×2 matrices R diag(k, ρ²k) Rᵀ, R diag(c, ρc) Rᵀ:
    // the right-hand side's forces −K Δp − C Δṗ against the energies' ½ ΔpᵀKΔp and
    // ½ ΔṗᵀCΔṗ (dE/dt = −2F + Q·q̇ holds only if the forces derive from them)
    let model = presets::cwru_6205_builder()
        .unwrap()
        .with_shaft_speed_rad_s(0.0)
        .unwrap()
        .with_housing(anisotropic_housing())
        .unwrap()
        .build()
        .unwrap();
    let l = *model.state_layout();
    let mut y0 = model.static_equilibrium().unwrap().state;
    y0[0] += 5e-8;
    y0[l.velocity_index(l.body_index(1))] = 1e-3; // the 3 kHz resonance moving along x
    y0[l.velocity_index(l.body_index(2)) + 1] = -1e-3; // the 8 kHz one along y
    assert_power_balance(&model, &y0);
}

#[test]
fn jacobi_integral_balance_with_a_housing_varying_speed_and_slip() {
    // the explicit time derivative of T now also holds the housing-ball coupling
    // Σ m_b [(q̇ ω_c + q ω̇_c) ṙ_h·n − q ω_c² ṙ_h·e], and ω̇_c ≠ 0 (ramp, slip)
    let w0 = units::rpm_to_rad_per_s(1797.0);
    let ramp = all_races()
        .with_speed_profile(LinearRamp::new(w0, units::rpm_to_rad_per_s(3000.0), 0.02).unwrap())
        .unwrap()
        .with_slip(Slip::new(0.02, 3).unwrap())
        .unwrap()
        .with_housing(housing())
        .unwrap()
        .build()
        .unwrap();
    let (w, _) = jacobi_and_energy_mismatch(&ramp, 0.025);
    assert!(
        w < 1e-6,
        "Jacobi balance with a housing, a ramp and slip violated: {w}"
    );
}

/// Over 0.01 s from `y0` (rtol 1e-10): `dE/dt = −2F + Q·q̇` and `dE/dt = −P + Q·q̇`
/// (Rayleigh function `F`, dissipated power `P`, load power `Q·q̇`), within 1e-7.
fn assert_power_balance(model: &BearingModel, y0: &[f64]) {
    let e = |t: f64, y: &[f64]| model.energies(t, y).unwrap();
    let w = worst_mismatch(
        model,
        y0,
        0.01,
        1e-10,
        |t, y| [e(t, y).total(), e(t, y).total()],
        |t, y| {
            let en = e(t, y);
            (
                [
                    -2.0 * en.rayleigh + en.load_power,
                    -en.dissipated_power + en.load_power,
                ],
                2.0 * en.rayleigh + en.load_power.abs(),
            )
        },
    );
    assert!(w[0] < 1e-7, "dE/dt = -2F + Q.q' violated: {}", w[0]);
    assert!(w[1] < 1e-7, "dE/dt = -P + Q.q' violated: {}", w[1]);
}

/// The worst relative drift of `T + U` over 0.01 s from `y0` (rtol 1e-12), after checking
/// that the run stores energy at all.
fn energy_drift(model: &BearingModel, y0: &[f64]) -> f64 {
    let e = |t: f64, y: &[f64]| model.energies(t, y).unwrap();
    assert!(e(0.0, y0).potential > 1e-4, "the run must store energy");
    worst_mismatch(
        model,
        y0,
        0.01,
        1e-12,
        |t, y| [e(t, y).total()],
        |_, _| ([0.0], 0.0),
    )[0]
}

/// `b` with quasi-static balls, in the test housing if `housed`.
fn quasi_static(b: ModelBuilder, housed: bool) -> BearingModel {
    let b = b
        .with_rolling_elements(RollingElements::QuasiStatic)
        .unwrap();
    let b = if housed {
        b.with_housing(housing()).unwrap()
    } else {
        b
    };
    b.build().unwrap()
}

#[test]
fn quasi_static_balls_power_balance() {
    // massless balls (no ball coordinates, T = ½ M |ṙ|² (+ the bodies')), damping and
    // load, no rotation: dE/dt = −2F + Q·q̇, rigid and in the housing
    for housed in [false, true] {
        let at_rest = presets::cwru_6205_builder()
            .unwrap()
            .with_shaft_speed_rad_s(0.0)
            .unwrap();
        let model = quasi_static(at_rest, housed);
        let l = *model.state_layout();
        let mut y0 = model.static_equilibrium().unwrap().state;
        y0[0] += 5e-8;
        y0[l.velocity_index(1)] = 1e-4;
        if housed {
            y0[l.velocity_index(l.body_index(2))] = 1e-3;
        }
        assert_power_balance(&model, &y0);
    }
}

#[test]
fn quasi_static_balls_jacobi_integral_with_varying_speed_and_slip() {
    // defects on every race, a ramp with slip: dh/dt = ∂U/∂t − P + Q·q̇ with h = T + U
    // (no ball kinetic energy: T₀ = T₁ = 0, ∂T/∂t = 0), ∂U/∂t = Σ E (ω_c s·n − ḣ); rigid
    // and in the housing; and without ∂U/∂t it does not balance (the test can fail)
    let w0 = units::rpm_to_rad_per_s(1797.0);
    for housed in [false, true] {
        let ramp = all_races()
            .with_speed_profile(LinearRamp::new(w0, units::rpm_to_rad_per_s(3000.0), 0.02).unwrap())
            .unwrap()
            .with_slip(Slip::new(0.02, 3).unwrap())
            .unwrap();
        let model = quasi_static(ramp, housed);
        let (w, wrong) = jacobi_and_energy_mismatch(&model, 0.025);
        assert!(w < 1e-6, "Jacobi balance violated (housing {housed}): {w}");
        assert!(wrong > 100.0 * w, "{wrong} vs {w}");
        let y0 = model.static_equilibrium().unwrap().state;
        assert_eq!(model.energies(0.0, &y0).unwrap().kinetic_orbital, 0.0);
        let without = jacobi_mismatch_without(&model, |en| en.potential_explicit_rate);
        assert!(without > 100.0 * w, "without ∂U/∂t: {without} vs {w}");
    }
}
