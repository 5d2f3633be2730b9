//! The moving housing and its resonance chain against independent references:
//! Lagrange's equations written from the kinetic energy (the residual, for 2, 3 and 9
//! balls, where the housing's mass matrix differs), Newton's third law at rest (the
//! supports carry the load), the rigid-housing model as the limit of a heavy, stiff
//! housing, and the closed-form free decay of a single-DOF resonance on a fixed base,
//! `x(t) = x₀ e^(−ζωt) (cos ω_d t + ζ/√(1−ζ²) sin ω_d t)`, `ω_d = ω √(1−ζ²)`.
use bearing_kinematics::units;
use bearing_model::{
    presets, simulate_with, velocity_tolerance_integrator, BearingModel, Housing, LinearRamp,
    ModelBuilder, Resonance,
};
use std::f64::consts::PI;

fn housing() -> Housing {
    presets::example_housing(2)
        .unwrap()
        .with_sensor_direction_rad(60f64.to_radians())
        .unwrap()
}

/// The 6205 builder with `z` balls on a 60 mm pitch circle (so that 2 … 20 balls fit).
fn with_balls(z: usize) -> ModelBuilder {
    presets::cwru_6205_with_n_balls_builder(z).unwrap()
}

#[test]
fn residual_vanishes_for_two_three_and_nine_balls() {
    // d/dt ∂T/∂q̇ − ∂T/∂q from T written out (the housing's mass matrix
    // m_h I + m_b Σ n nᵀ depends on the cage angle for 2 balls only), against the
    // right-hand side's elimination of the balls' radial inertia; arbitrary moving states
    // (not equilibria), an accelerating cage (the Euler term q ω̇_c)
    let w0 = units::rpm_to_rad_per_s(1797.0);
    for z in [2usize, 3, 9] {
        let m = with_balls(z)
            .with_defect(presets::paper_defect(1.5 * PI).unwrap())
            .unwrap()
            .with_speed_profile(LinearRamp::new(w0, 2.0 * w0, 0.01).unwrap())
            .unwrap()
            .with_housing(housing())
            .unwrap()
            .build()
            .unwrap();
        let l = *m.state_layout();
        let n = l.n_dof();
        for k in 0..20 {
            let mut y = vec![0.0; l.state_dim()];
            let f = |a: f64| (a * (k as f64 + 1.3)).sin();
            for j in 0..n {
                y[j] = 8e-6 * f(0.7 * j as f64 + 0.1);
                y[n + j] = 1e-2 * f(1.9 * j as f64 + 0.4);
            }
            for i in 0..z {
                // balls pressed into the races
                y[l.ball_index(i)] = 2e-6 + 3e-6 * f(i as f64);
            }
            y[l.cage_angle_index()] = 0.37 * k as f64;
            y[l.shaft_angle_index()] = 1.1 * k as f64;
            let t = 1e-3 * k as f64;
            let mut dy = vec![0.0; y.len()];
            m.derivatives(t, &y, &mut dy);
            let mut r = vec![0.0; n];
            m.residual(t, &y, &dy[n..2 * n], &mut r).unwrap();
            let scale = m.load_n().abs().max(1.0)
                + dy[n..2 * n].iter().fold(0.0f64, |a, b| a.max(b.abs())) * 1e-3;
            for (j, rj) in r.iter().enumerate() {
                assert!(
                    rj.abs() < 1e-9 * scale,
                    "z = {z}, state {k}: residual[{j}] = {rj}"
                );
            }
            // the ring's acceleration output is the right-hand side's
            let a = m.inner_race_acceleration(t, &y).unwrap();
            assert_eq!(a, [dy[n], dy[n + 1]]);
            // and the sensor's reading is the right-hand side's acceleration of the last
            // body along 60°
            let js = l.velocity_index(l.sensor_index().unwrap());
            let (s, c) = 60f64.to_radians().sin_cos();
            let reading = m.sensor_acceleration(t, &y).unwrap().unwrap();
            assert_eq!(reading, dy[js] * c + dy[js + 1] * s);
        }
    }
}

#[test]
fn residual_sees_the_balls_in_the_housings_mass_matrix() {
    // a control: the right-hand side's housing acceleration scaled as if the housing's
    // mass were m_h alone (no ball carried with it) breaks Lagrange's equations
    let m = with_balls(9)
        .with_housing(housing())
        .unwrap()
        .build()
        .unwrap();
    let l = *m.state_layout();
    let n = l.n_dof();
    let mut y = m.static_equilibrium().unwrap().state;
    y[l.velocity_index(l.housing_index())] = 0.05;
    y[l.body_index(1)] += 1e-6;
    let mut dy = vec![0.0; y.len()];
    m.derivatives(0.0, &y, &mut dy);
    let hi = l.housing_index();
    let mut r = vec![0.0; n];
    m.residual(0.0, &y, &dy[n..2 * n], &mut r).unwrap();
    assert!(r.iter().all(|v| v.abs() < 1e-9 * m.load_n()));
    let mut wrong = dy[n..2 * n].to_vec();
    let mb = m.ball_mass_kg();
    wrong[hi] *= (5.0 + 4.5 * mb) / 5.0;
    m.residual(0.0, &y, &wrong, &mut r).unwrap();
    assert!(
        r[hi].abs() > 1e-3,
        "the residual must see the mass matrix: {}",
        r[hi]
    );
}

#[test]
fn sensor_on_the_housing_reads_the_housing() {
    // no resonance: the sensor is on the housing (one right-hand side per reading)
    let h = Housing::new(3.0, 1e8, 500.0).unwrap();
    let m = presets::cwru_6205_builder()
        .unwrap()
        .with_defect(presets::paper_defect(1.5 * PI).unwrap())
        .unwrap()
        .with_housing(h)
        .unwrap()
        .build()
        .unwrap();
    let l = *m.state_layout();
    assert_eq!(l.sensor_index(), Some(l.housing_index()));
    let mut y = m.static_equilibrium().unwrap().state;
    y[l.velocity_index(l.housing_index())] = 1e-3;
    y[l.cage_angle_index()] = 0.3;
    let mut dy = vec![0.0; y.len()];
    m.derivatives(0.0, &y, &mut dy);
    let j = l.velocity_index(l.housing_index());
    let (s, c) = std::f64::consts::FRAC_PI_2.sin_cos();
    assert_eq!(
        m.sensor_acceleration(0.0, &y).unwrap(),
        Some(dy[j] * c + dy[j + 1] * s)
    );
    // a rigid housing has no sensor
    let rigid = presets::cwru_6205().unwrap();
    let y = rigid.static_equilibrium().unwrap().state;
    assert_eq!(rigid.sensor_acceleration(0.0, &y).unwrap(), None);
}

#[test]
fn the_supports_carry_the_load_at_rest() {
    // Newton's third law at rest (no rotation): K_s y + k_h y_h = −W and K_s x + k_h x_h = 0;
    // every resonance sits where the housing is (its links unstretched), and the state is
    // a rest state of the equations (all accelerations vanish)
    let m = presets::cwru_6205_builder()
        .unwrap()
        .with_shaft_speed_rad_s(0.0)
        .unwrap()
        .with_housing(housing())
        .unwrap()
        .build()
        .unwrap();
    let l = *m.state_layout();
    let eq = m.static_equilibrium_at(0.2).unwrap();
    let y = &eq.state;
    let (ks, kh) = (m.support_stiffness_n_per_m(), 2e8);
    let hi = l.housing_index();
    assert!(
        (ks * y[1] + kh * y[hi + 1] + m.load_n()).abs() < 1e-6 * m.load_n(),
        "{}",
        ks * y[1] + kh * y[hi + 1]
    );
    assert!((ks * y[0] + kh * y[hi]).abs() < 1e-6 * m.load_n());
    // the housing drops by about W/k_h (the support spring K_s carries ~1 %)
    assert!(
        (y[hi + 1] / (-m.load_n() / kh) - 1.0).abs() < 0.03,
        "{}",
        y[hi + 1]
    );
    for k in 1..l.n_bodies() {
        assert_eq!(y[l.body_index(k)], y[hi]);
        assert_eq!(y[l.body_index(k) + 1], y[hi + 1]);
    }
    let mut dy = vec![0.0; y.len()];
    m.derivatives(0.0, y, &mut dy);
    let n = l.n_dof();
    for (j, a) in dy[n..2 * n].iter().enumerate() {
        assert!(a.abs() < 1e-4, "acceleration [{j}] = {a} at rest");
    }
}

#[test]
fn a_heavy_stiff_housing_is_the_rigid_housing() {
    // m_h = 1e6 kg on 1e13 N/m: the housing moves by < 1 nm; the ring's response is the
    // rigid model's (the references' run: cwru_6205 with the Table I spall at 270°)
    let rigid = presets::cwru_6205_builder()
        .unwrap()
        .with_defect(presets::paper_defect(1.5 * PI).unwrap())
        .unwrap();
    let heavy = rigid
        .clone()
        .with_housing(Housing::new(1e6, 1e13, 1e6).unwrap())
        .unwrap()
        .build()
        .unwrap();
    let rigid = rigid.build().unwrap();
    // at rtol 1e-8: the integration error of the ring's acceleration is then ≈ 3e-5 of
    // its rms (at the default 1e-6 it is 6e-4: rigid runs at 1e-6 and 1e-8 differ by that)
    let run = |m: &BearingModel| {
        let method = velocity_tolerance_integrator(m, 1e-8).unwrap();
        simulate_with(m, &method, 0.02, 50_000.0, false).unwrap()
    };
    let a = run(&rigid);
    let b = run(&heavy);
    assert!(a.sensor.is_none());
    assert_eq!(b.sensor.as_ref().map(Vec::len), Some(b.t.len()));
    let rms = |v: &[f64]| (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt();
    let diff: Vec<f64> = a.ay.iter().zip(&b.ay).map(|(p, q)| p - q).collect();
    assert!(
        rms(&a.ay) > 10.0,
        "the spall must excite the ring: {}",
        rms(&a.ay)
    );
    assert!(
        rms(&diff) < 1e-3 * rms(&a.ay),
        "{} vs {}",
        rms(&diff),
        rms(&a.ay)
    );
    // and the housing hardly moves: its reading is 1e-6 of the ring's
    assert!(rms(b.sensor.as_ref().unwrap()) < 1e-5 * rms(&a.ay));
}

/// The free decay from `x₀` at rest of a single-DOF oscillator `(f, ζ)`: displacement and
/// velocity at `t`, `x(t) = x₀ e^(−ζωt) (cos ω_d t + ζ/√(1−ζ²) sin ω_d t)`.
fn free_decay(f: f64, zeta: f64, x0: f64, t: f64) -> (f64, f64) {
    let w = 2.0 * PI * f;
    let s = (1.0 - zeta * zeta).sqrt();
    let wd = w * s;
    let e = (-zeta * w * t).exp();
    let x = x0 * e * ((wd * t).cos() + zeta / s * (wd * t).sin());
    let v = -x0 * e * w / s * (wd * t).sin();
    (x, v)
}

/// A 0.1 kg resonance on a 1e5 kg housing (effectively a fixed base: the housing moves
/// 1e-6 as much), no load, no rotation, nothing in contact, started `x0` off along x at
/// rest, run 2 ms; the worst errors of its `(x, y)` displacement and of the sensor's
/// reading (along `sensor_deg`) against `exact(t) -> ([x, y], [ẍ, ÿ])`.
fn decay_errors(
    resonance: Resonance,
    sensor_deg: f64,
    x0: f64,
    exact: impl Fn(f64) -> ([f64; 2], [f64; 2]),
) -> (f64, f64) {
    let m = presets::cwru_6205_builder()
        .unwrap()
        .with_load_n(0.0)
        .unwrap()
        .with_shaft_speed_rad_s(0.0)
        .unwrap()
        .with_housing(
            Housing::new(1e5, 1e12, 0.0)
                .unwrap()
                .with_resonance(resonance)
                .unwrap()
                .with_sensor_direction_rad(sensor_deg.to_radians())
                .unwrap(),
        )
        .unwrap()
        .build()
        .unwrap();
    let l = *m.state_layout();
    let mut y0 = m.static_equilibrium().unwrap().state;
    let jr = l.body_index(1);
    let eq = [y0[jr], y0[jr + 1]];
    y0[jr] += x0;
    use ode::{DormandPrince54, IntegratorExt};
    let dp = DormandPrince54::new()
        .with_rtol(1e-10)
        .unwrap()
        .with_atol(1e-16)
        .unwrap();
    let sol = dp.solve_uniform(&m, 0.0, &y0, 2e-3, 200_000.0).unwrap();
    let (s, c) = sensor_deg.to_radians().sin_cos();
    let mut worst = (0.0f64, 0.0f64);
    for (t, y) in sol.t.iter().zip(&sol.y) {
        let (p, a) = exact(*t);
        for axis in 0..2 {
            worst.0 = worst.0.max((y[jr + axis] - eq[axis] - p[axis]).abs());
        }
        let reading = m.sensor_acceleration(*t, y).unwrap().unwrap();
        worst.1 = worst.1.max((reading - (a[0] * c + a[1] * s)).abs());
    }
    worst
}

#[test]
fn resonance_free_decay_is_the_single_dof_closed_form() {
    // a 3 kHz, ζ = 0.05 resonance started 1 µm off along x decays as the closed form and
    // stays on x; the sensor (along 0°) reads its acceleration ẍ = −2ζω ẋ − ω² x
    let (f, zeta, x0) = (3000.0, 0.05, 1e-6);
    let w = 2.0 * PI * f;
    let worst = decay_errors(Resonance::new(0.1, f, zeta).unwrap(), 0.0, x0, |t| {
        let (x, v) = free_decay(f, zeta, x0, t);
        ([x, 0.0], [-2.0 * zeta * w * v - w * w * x, 0.0])
    });
    assert!(worst.0 < 1e-4 * x0, "displacement error {} m", worst.0);
    assert!(
        worst.1 < 1e-4 * w * w * x0,
        "acceleration error {} m/s²",
        worst.1
    );
}

#[test]
fn anisotropic_resonance_decays_along_its_principal_axes() {
    // K = R(φ) diag(k, ρ²k) R(φ)ᵀ, C = R(φ) diag(c, ρc) R(φ)ᵀ: two uncoupled modes, along
    // u = (cos φ, sin φ) at (f, ζ) and along u⊥ at (ρf, ζ). Started x₀ off along x, the mass
    // moves as x₀ cos φ X_f(t) u − x₀ sin φ X_ρf(t) u⊥ (X the unit free decay): an x-push
    // moves the vertical sensor (90°), by x₀ cos φ sin φ (X_f − X_ρf), which an isotropic
    // link (ρ = 1) never does
    let (f, zeta, x0) = (3000.0, 0.05, 1e-6);
    for (rho, phi_deg) in [(0.8, 45.0), (1.3, 20.0), (0.6, 100.0)] {
        let (s, c) = f64::to_radians(phi_deg).sin_cos();
        let r = Resonance::new(0.1, f, zeta)
            .unwrap()
            .with_anisotropy(rho, phi_deg.to_radians())
            .unwrap();
        let mode = |fm: f64, amp: f64, t: f64| {
            let w = 2.0 * PI * fm;
            let (x, v) = free_decay(fm, zeta, amp, t);
            (x, -2.0 * zeta * w * v - w * w * x)
        };
        let worst = decay_errors(r, 90.0, x0, |t| {
            let (a, aa) = mode(f, x0 * c, t); // along u
            let (b, ba) = mode(rho * f, -x0 * s, t); // along u⊥ = (−sin φ, cos φ)
            (
                [a * c - b * s, a * s + b * c],
                [aa * c - ba * s, aa * s + ba * c],
            )
        });
        let w = 2.0 * PI * f * rho.max(1.0);
        assert!(
            worst.0 < 1e-4 * x0,
            "ρ {rho}, φ {phi_deg}: displacement error {} m",
            worst.0
        );
        assert!(
            worst.1 < 1e-4 * w * w * x0,
            "ρ {rho}, φ {phi_deg}: acceleration error {} m/s²",
            worst.1
        );
    }
}

#[test]
fn anisotropy_is_validated_by_name_and_unit_ratio_is_isotropic() {
    use bearing_model::ModelError;
    let r = Resonance::new(0.1, 3000.0, 0.05).unwrap();
    for (e, name) in [
        (r.with_anisotropy(0.0, 0.3), "resonance_frequency_ratio"),
        (
            r.with_anisotropy(f64::NAN, 0.3),
            "resonance_frequency_ratio",
        ),
        (r.with_anisotropy(-1.0, 0.3), "resonance_frequency_ratio"),
        (r.with_anisotropy(0.8, f64::INFINITY), "resonance_axis_rad"),
    ] {
        match e {
            Err(ModelError::Parameter(p)) => assert_eq!(p.name, name),
            other => panic!("{name}: {other:?}"),
        }
    }
    // ρ = 1 at any axis is the isotropic link: the same free decay, bit for bit
    let run = |r: Resonance| decay_errors(r, 30.0, 1e-6, |_| ([0.0; 2], [0.0; 2]));
    assert_eq!(run(r), run(r.with_anisotropy(1.0, 0.7).unwrap()));
}

#[test]
fn rigid_housing_builder_round_trip() {
    let m: BearingModel = presets::cwru_6205_builder()
        .unwrap()
        .with_housing(housing())
        .unwrap()
        .build()
        .unwrap();
    assert_eq!(m.housing(), Some(&housing()));
    assert_eq!(m.state_layout().n_dof(), 2 + 9 + 6);
    let again = m.to_builder().build().unwrap();
    assert_eq!(again.housing(), Some(&housing()));
    let rigid = m.to_builder().with_rigid_housing().build().unwrap();
    assert_eq!(rigid.housing(), None);
    assert_eq!(
        *rigid.state_layout(),
        *presets::cwru_6205().unwrap().state_layout()
    );
}
