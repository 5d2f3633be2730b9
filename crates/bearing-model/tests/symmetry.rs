//! Symmetries of the equations (reference: the geometry — reflection about the load axis
//! with reversed rotation, for defects on every race and a varying speed, and the z-fold
//! rotational symmetry of the healthy bearing).
use bearing_kinematics::units;
use bearing_model::{
    presets, BearingModel, Defect, EdgeRadius, LinearRamp, ModelBuilder, RollingElements,
};
use ode::{IntegratorExt, Rk4};
use std::f64::consts::PI;

fn run(model: &BearingModel, cage0: f64) -> Vec<Vec<f64>> {
    let y0 = model.static_equilibrium_at(cage0).unwrap().state;
    let sol = Rk4::new(2e-6)
        .unwrap()
        .solve_uniform(model, 0.0, &y0, 0.02, 10_000.0)
        .unwrap();
    sol.y
}

#[test]
fn mirror_about_the_load_axis() {
    // defect at φ with counter-clockwise rotation  ↔  defect at π − φ, clockwise rotation,
    // cage started at the mirrored ball set (π − 2πi/z = π + 2π(−i)/z): x ↦ −x, y ↦ y.
    let phi = 250f64.to_radians();
    let make = |angle: f64, rpm: f64| paper_defect_at(angle, rpm).build().unwrap();
    assert_mirror_of_defect_at(phi, make);
}

/// The `cwru_6205` preset at `rpm` (negative: clockwise) with the Table I spall at `angle`.
fn paper_defect_at(angle: f64, rpm: f64) -> ModelBuilder {
    presets::cwru_6205_builder()
        .unwrap()
        .with_shaft_speed_rad_s(units::rpm_to_rad_per_s(rpm))
        .unwrap()
        .with_defect(presets::paper_defect(angle).unwrap())
        .unwrap()
}

/// [`assert_mirrored`] for a model `make(defect angle, rpm)`: the defect at `phi`
/// counter-clockwise against its mirror at `π − phi` turning clockwise, with the mirror
/// without the reversed rotation as the control.
fn assert_mirror_of_defect_at(phi: f64, make: impl Fn(f64, f64) -> BearingModel) {
    assert_mirrored(
        &make(phi, 1797.0),
        &make(PI - phi, -1797.0),
        &make(PI - phi, 1797.0),
    );
}

/// Runs `a` from cage angle 0 and its mirror image `b` from cage angle π (both at shaft
/// angle 0) and checks `x ↦ −x`, `y ↦ y`, ball `i ↦ (z − i) mod z`; and that `c`, the
/// mirrored defects without the reversed rotation, breaks the symmetry (the test can
/// fail). Rounding differences (cos(π − a) vs −cos a) are amplified by the impacts, hence
/// the 1e-6 relative tolerance; the control run differs by > 1e-3.
fn assert_mirrored(a: &BearingModel, b: &BearingModel, c: &BearingModel) {
    let l = *a.state_layout();
    let a = run(a, 0.0);
    let b = run(b, PI);
    let x_scale = a.iter().map(|y| y[0].abs()).fold(0.0, f64::max);
    let y_scale = a.iter().map(|y| y[1].abs()).fold(0.0, f64::max);
    assert!(x_scale > 1e-8, "the defect must make x move");
    // (quasi-static balls have no coordinates)
    let z = l.n_ball_dofs();
    for (ya, yb) in a.iter().zip(&b) {
        assert!(
            (ya[0] + yb[0]).abs() < 1e-6 * x_scale,
            "x: {} vs {}",
            ya[0],
            yb[0]
        );
        assert!(
            (ya[1] - yb[1]).abs() < 1e-6 * y_scale,
            "y: {} vs {}",
            ya[1],
            yb[1]
        );
        for i in 0..z {
            let j = (z - i) % z;
            assert!((ya[2 + i] - yb[2 + j]).abs() < 1e-6 * y_scale);
        }
        // the housing and its resonances: x ↦ −x, y ↦ y
        for k in 0..l.n_bodies() {
            let j = l.body_index(k);
            assert!((ya[j] + yb[j]).abs() < 1e-6 * y_scale, "body {k} x");
            assert!((ya[j + 1] - yb[j + 1]).abs() < 1e-6 * y_scale, "body {k} y");
        }
    }
    let c = run(c, 0.0);
    let diff = a
        .iter()
        .zip(&c)
        .map(|(p, q)| (p[0] + q[0]).abs())
        .fold(0.0, f64::max);
    assert!(diff > 1e-3 * x_scale);
}

#[test]
fn mirror_about_the_load_axis_with_a_housing() {
    // the same mirror with a moving housing and two resonances (isotropic supports), for
    // inertial and for quasi-static balls
    let phi = 250f64.to_radians();
    let housing = presets::example_housing(2).unwrap();
    for rolling in [RollingElements::Inertial, RollingElements::QuasiStatic] {
        let make = |angle: f64, rpm: f64| {
            paper_defect_at(angle, rpm)
                .with_housing(housing.clone())
                .unwrap()
                .with_rolling_elements(rolling)
                .unwrap()
                .build()
                .unwrap()
        };
        assert_mirror_of_defect_at(phi, make);
    }
}

#[test]
fn mirror_about_the_load_axis_with_inner_race_and_ball_defects_and_a_ramp() {
    // an inner-race spall at φ_i (at t = 0, turning with the shaft) ↦ π − φ_i; a pit on
    // ball k facing β₀ from its radial direction at cage angle 0 ↦ on ball (z − k) mod z,
    // facing ρπ − β₀ (the mirror reverses the spin, ψ = ρ θ_c, and the mirrored cage
    // starts at π); the speed ramp reversed. The pit's ball (6, at 240°) stays in the load
    // zone: unloaded, a ball rattles after an impact, and its motion amplifies rounding
    // differences by orders of magnitude per millisecond.
    let z = 9.0;
    let (phi_o, phi_i, k, beta0) = (250f64.to_radians(), 200f64.to_radians(), 6usize, 0.7);
    let rho = {
        let f = presets::cwru_6205().unwrap().geometry().fault_multiples();
        f.bsf / f.ftf
    };
    let w = units::rpm_to_rad_per_s(1797.0);
    let spall = || EdgeRadius::new(2e-3, 0.1e-3, 0.2e-3).unwrap();
    let pit = || EdgeRadius::new(1e-3, 50e-6, 0.1e-3).unwrap();
    let make = |mirror: bool, reversed: bool, rolling: RollingElements| -> BearingModel {
        let s = if reversed { -1.0 } else { 1.0 };
        let (po, pi_, kk, b0) = if mirror {
            (PI - phi_o, PI - phi_i, (9 - k) % 9, rho * PI - beta0)
        } else {
            (phi_o, phi_i, k, beta0)
        };
        let b: ModelBuilder = presets::cwru_6205_builder()
            .unwrap()
            .with_speed_profile(LinearRamp::new(s * 0.8 * w, s * 1.2 * w, 0.02).unwrap())
            .unwrap()
            .with_defect(Defect::outer(po, spall()).unwrap())
            .unwrap()
            .with_defect(Defect::inner(pi_, spall()).unwrap())
            .unwrap()
            // the defect's direction at cage angle 0: β₀ from ball kk's radial direction
            .with_defect(Defect::ball(kk, b0 + 2.0 * PI * kk as f64 / z, pit()).unwrap())
            .unwrap()
            .with_rolling_elements(rolling)
            .unwrap();
        b.build().unwrap()
    };
    // inertial and quasi-static balls (rigid housing)
    for r in [RollingElements::Inertial, RollingElements::QuasiStatic] {
        assert_mirrored(
            &make(false, false, r),
            &make(true, true, r),
            &make(true, false, r),
        );
    }
}

#[test]
fn z_fold_rotational_symmetry_of_a_healthy_bearing() {
    let m = presets::cwru_6205().unwrap();
    let z = m.n_balls();
    let n = m.state_layout().n_dof();
    let step = 2.0 * PI / z as f64;
    // equilibrium: advancing the cage by one pitch relabels the balls
    let e0 = m.static_equilibrium_at(0.37).unwrap().state;
    let e1 = m.static_equilibrium_at(0.37 + step).unwrap().state;
    assert!((e0[0] - e1[0]).abs() < 1e-12 && (e0[1] - e1[1]).abs() < 1e-12);
    for i in 0..z {
        assert!((e1[2 + i] - e0[2 + (i + 1) % z]).abs() < 1e-13);
    }
    // equations: rhs(relabelled state) = relabelled rhs, for an arbitrary moving state
    let mut y = e0.clone();
    for k in 0..n {
        y[k] += 1e-7 * ((3 * k) as f64).sin();
        y[n + k] = 1e-3 * (k as f64).cos();
    }
    let mut y1 = y.clone();
    y1[2 * n] += step;
    for i in 0..z {
        y1[2 + i] = y[2 + (i + 1) % z];
        y1[n + 2 + i] = y[n + 2 + (i + 1) % z];
    }
    let (mut d0, mut d1) = (vec![0.0; y.len()], vec![0.0; y.len()]);
    m.derivatives(0.0, &y, &mut d0);
    m.derivatives(0.0, &y1, &mut d1);
    let scale = d0.iter().map(|v| v.abs()).fold(0.0, f64::max);
    assert!((d0[n] - d1[n]).abs() < 1e-10 * scale && (d0[n + 1] - d1[n + 1]).abs() < 1e-10 * scale);
    for i in 0..z {
        assert!((d1[n + 2 + i] - d0[n + 2 + (i + 1) % z]).abs() < 1e-10 * scale);
    }
}
