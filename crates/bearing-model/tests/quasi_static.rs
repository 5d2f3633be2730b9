//! Quasi-static (massless) rolling elements against textbook results and against the
//! inertial model.
//!
//! References:
//! * Stribeck's load distribution of a radially loaded ball bearing with zero clearance,
//!   `Q_max = W / (z J_r(1/2))`, `J_r(1/2) = 0.2288`, i.e. `Q_max ≈ 4.37 W / z`, and with a
//!   diametral clearance `P_d` the load zone `ψ_l = arccos(P_d / (2 δ_r))`, `ε = ½ (1 −
//!   P_d/(2 δ_r))`, `Q_max = W / (z J_r(ε))` (Harris & Kotzalas, *Rolling Bearing
//!   Analysis*, 5th ed., the chapter on the distribution of internal loading; `J_r(ε) =
//!   1/2π ∫ [1 − (1 − cos ψ)/(2ε)]^(3/2) cos ψ dψ` over the load zone, computed here by
//!   quadrature), and the discrete sum over the balls of which the integral is the limit
//!   (`W = Σ K_n (δ_r cos ψ_j − P_d/2)_+^(3/2) cos ψ_j`, solved here by bisection with
//!   Harris' series stiffness `K_n = [(1/K_i)^(2/3) + (1/K_o)^(2/3)]^(−3/2)`);
//! * the inertial model's static equilibrium (the same contacts with a ball mass): the
//!   loads agree up to the balls' centrifugal force and the linearised geometry;
//! * the BPFO line in the envelope spectrum of an outer-race spall (CWRU's published
//!   multiple 3.5848).
use bearing_model::{
    default_integrator, presets, simulate_with, BearingModel, Defect, ModelBuilder, RollingElements,
};
use std::f64::consts::PI;

mod common;
use common::{envelope_spectrum, largest, line, run, SHAFT_HZ};

/// Harris' load distribution integral `J_r(ε)` for a point contact (`n = 3/2`), by the
/// composite Simpson rule over the load zone `|ψ| ≤ ψ_l`, `cos ψ_l = 1 − 2ε`.
fn j_r(eps: f64) -> f64 {
    let psi_l = if eps >= 1.0 {
        PI
    } else {
        (1.0 - 2.0 * eps).acos()
    };
    let n = 20_000;
    let h = 2.0 * psi_l / n as f64;
    let f = |psi: f64| {
        let a = (1.0 - (1.0 - psi.cos()) / (2.0 * eps)).max(0.0);
        a.powf(1.5) * psi.cos()
    };
    let mut s = f(-psi_l) + f(psi_l);
    for k in 1..n {
        let w = if k % 2 == 1 { 4.0 } else { 2.0 };
        s += w * f(-psi_l + k as f64 * h);
    }
    s * h / 3.0 / (2.0 * PI)
}

/// A quasi-static model from `b` without support spring, damping, speed: the load `w_n`
/// (N) carried by the balls alone.
fn statically_loaded(b: ModelBuilder, w_n: f64) -> BearingModel {
    b.with_support_stiffness_n_per_m(0.0)
        .unwrap()
        .with_shaft_speed_rad_s(0.0)
        .unwrap()
        .with_load_n(w_n)
        .unwrap()
        .with_rolling_elements(RollingElements::QuasiStatic)
        .unwrap()
        .build()
        .unwrap()
}

/// The balls' loads (N) of the static equilibrium with ball 0 on the load line (270°).
fn loads(m: &BearingModel) -> (Vec<f64>, Vec<f64>) {
    let y = m.static_equilibrium_at(1.5 * PI).unwrap().state;
    let z = m.n_balls();
    let (mut fi, mut fo) = (vec![0.0; z], vec![0.0; z]);
    m.contact_forces(0.0, &y, &mut fi, &mut fo).unwrap();
    assert_eq!(fi, fo, "one load through both contacts of a massless ball");
    (fi, y)
}

#[test]
fn j_r_quadrature_matches_harris_table() {
    // Harris' table of J_r(ε) for point contact (4 decimals), against the quadrature
    for (eps, table) in [
        (0.1, 0.1156),
        (0.3, 0.1892),
        (0.5, 0.2288),
        (0.8, 0.2559),
        (1.0, 0.2546),
    ] {
        assert!((j_r(eps) - table).abs() < 6e-5, "J_r({eps}) = {}", j_r(eps));
    }
}

#[test]
fn stribeck_zero_clearance_load_distribution() {
    let w = 1000.0;
    for z in [9usize, 20] {
        let b = presets::cwru_6205_with_n_balls_builder(z).unwrap();
        let g = b
            .clone()
            .build()
            .unwrap()
            .geometry()
            .with_diametral_clearance_m(0.0)
            .unwrap();
        let m = statically_loaded(b.with_geometry(g).unwrap(), w);
        let (q, y) = loads(&m);
        let q_max = q.iter().cloned().fold(0.0, f64::max);
        assert_eq!(q_max, q[0], "the bottom ball carries the most");
        assert!(
            y[0].abs() < 1e-12 && y[1] < 0.0,
            "ring straight down: {y:?}"
        );
        // the discrete Stribeck sum: W = Q_max Σ cos^(5/2) ψ_j over the lower half
        let sum: f64 = (0..z)
            .map(|j| (2.0 * PI * j as f64 / z as f64).cos())
            .filter(|c| *c > 0.0)
            .map(|c| c.powf(2.5))
            .sum();
        assert!(
            (q_max / (w / sum) - 1.0).abs() < 1e-6,
            "z {z}: Q_max {q_max} vs {}",
            w / sum
        );
        // against the integral: Q_max z / W = 1 / J_r(1/2) = 4.37 (the discrete sum for 9
        // balls is 0.35 % above it, for 20 balls 0.02 %), far from the design rule's 5
        let ratio = q_max * z as f64 / w;
        let tol = if z == 9 { 5e-3 } else { 1e-3 };
        assert!(
            (ratio * j_r(0.5) - 1.0).abs() < tol,
            "z {z}: Q_max z/W = {ratio}, 1/J_r = {}",
            1.0 / j_r(0.5)
        );
        // only the lower half carries load (a ball at exactly 90° is on the zone's edge)
        for (j, qj) in q.iter().enumerate() {
            let c = (2.0 * PI * j as f64 / z as f64).cos();
            if c.abs() > 1e-9 {
                assert_eq!(*qj > 0.0, c > 0.0, "ball {j}: {qj}");
            }
        }
    }
}

#[test]
fn load_zone_with_clearance_follows_harris() {
    // the 6205 with its 10 µm diametral clearance under 1 kN: δ_r from the discrete sum,
    // the load zone ψ_l = arccos(P_d/(2δ_r)) (≈ 75°: the balls at 0, ±40° loaded, ±80°
    // not), Q_max against W/(z J_r(ε)) (the integral over the continuous load zone, 0.8 %
    // above the discrete result for 9 balls)
    let w = 1000.0;
    let m = statically_loaded(presets::cwru_6205_builder().unwrap(), w);
    let z = m.n_balls();
    let pd = m.geometry().diametral_clearance_m();
    let (ki, ko) = m.contact_stiffness();
    let kn = ((1.0 / ki).powf(2.0 / 3.0) + (1.0 / ko).powf(2.0 / 3.0)).powf(-1.5);
    assert!((m.series_contact_stiffness() / kn - 1.0).abs() < 1e-13);
    let (q, y) = loads(&m);
    let delta_r = -y[1];
    // the discrete reference by bisection on δ_r
    let cos_j: Vec<f64> = (0..z)
        .map(|j| (2.0 * PI * j as f64 / z as f64).cos())
        .collect();
    let carried = |d: f64| -> f64 {
        cos_j
            .iter()
            .map(|c| kn * (d * c - 0.5 * pd).max(0.0).powf(1.5) * c)
            .sum()
    };
    let (mut lo, mut hi) = (0.0, 1e-3);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if carried(mid) > w {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    assert!(
        (delta_r / lo - 1.0).abs() < 1e-9,
        "δ_r {delta_r} vs {lo} (discrete sum)"
    );
    let psi_l = (pd / (2.0 * delta_r)).acos();
    assert!(psi_l > 41f64.to_radians() && psi_l < 79f64.to_radians());
    for (j, qj) in q.iter().enumerate() {
        let psi = (2.0 * PI * j as f64 / z as f64).cos().acos();
        assert_eq!(*qj > 0.0, psi < psi_l, "ball {j} at ψ {psi}: {qj}");
    }
    let eps = 0.5 * (1.0 - pd / (2.0 * delta_r));
    let q_max = q[0];
    let continuous = w / (z as f64 * j_r(eps));
    assert!(
        (q_max / continuous - 1.0).abs() < 0.015,
        "Q_max {q_max} vs W/(z J_r(ε)) {continuous} (ε = {eps})"
    );
    // and Q_max = K_n (δ_r − P_d/2)^(3/2) for the ball on the load line
    assert!((q_max / (kn * (delta_r - 0.5 * pd).powf(1.5)) - 1.0).abs() < 1e-9);
}

#[test]
fn quasi_static_and_inertial_equilibria_agree() {
    // the same bearing with massive balls: each ball's load differs by its centrifugal
    // force m_b q ω_c² (held by the outer contact only) and by the geometry the
    // quasi-static model linearises, |X − (q − s·e)| ≤ |s|²/(2 (R_i + D/2)) in the inner
    // contact's approach, i.e. ΔQ ≤ (3/2) Q/δ · |s|²/(2 (R_i + D/2)); the bound is the sum
    for rpm in [0.0, 1797.0] {
        let b = presets::cwru_6205_builder()
            .unwrap()
            .with_shaft_speed_rad_s(bearing_kinematics::units::rpm_to_rad_per_s(rpm))
            .unwrap();
        let inertial = b.clone().build().unwrap();
        let qs = b
            .with_rolling_elements(RollingElements::QuasiStatic)
            .unwrap()
            .build()
            .unwrap();
        let z = qs.n_balls();
        let cage = 1.5 * PI + 0.1;
        let yi = inertial.static_equilibrium_at(cage).unwrap().state;
        let yq = qs.static_equilibrium_at(cage).unwrap().state;
        let (mut fi, mut fo) = (vec![0.0; z], vec![0.0; z]);
        inertial.contact_forces(0.0, &yi, &mut fi, &mut fo).unwrap();
        let (mut q, mut q2) = (vec![0.0; z], vec![0.0; z]);
        qs.contact_forces(0.0, &yq, &mut q, &mut q2).unwrap();
        let (mut dq, mut dq2) = (vec![0.0; z], vec![0.0; z]);
        qs.contact_deflections(&yq, &mut dq, &mut dq2).unwrap();
        let g = qs.geometry();
        let reach = g.inner_raceway_radius_m() + 0.5 * g.ball_diameter_m();
        let s2 = yq[0] * yq[0] + yq[1] * yq[1];
        let wc = inertial.cage_speed_rad_s();
        let centrifugal = inertial.ball_mass_kg() * inertial.ball_reference_radius_m() * wc * wc;
        let mut worst: f64 = 0.0;
        for i in 0..z {
            let delta = dq[i] + dq2[i];
            let geometric = if q[i] > 0.0 {
                1.5 * q[i] / delta * s2 / (2.0 * reach)
            } else {
                0.0
            };
            let bound = centrifugal + geometric + 1e-9 * inertial.load_n();
            let d = (q[i] - fi[i]).abs();
            assert!(
                d <= bound,
                "{rpm} rpm, ball {i}: quasi-static {} N, inertial inner {} N, bound {bound} N",
                q[i],
                fi[i]
            );
            worst = worst.max(d / inertial.load_n());
        }
        // the ring's positions agree to a fraction of the deflection
        let dr = ((yq[0] - yi[0]).powi(2) + (yq[1] - yi[1]).powi(2)).sqrt();
        assert!(dr < 1e-3 * yi[1].abs(), "{rpm} rpm: |Δr| {dr} m");
        println!("{rpm} rpm: worst |ΔQ|/W {worst:.2e}, |Δr| {dr:.2e} m");
    }
}

#[test]
fn outer_race_spall_gives_the_bpfo_line() {
    // the paper's spall on the load line: the envelope spectrum of the inner race's
    // vertical acceleration peaks at BPFO (within 1 %) and stands out of its background;
    // the healthy bearing's ball passes (varying compliance) also put a line at BPFO into
    // that envelope, so the spall's line must also exceed the healthy one's 10× (without
    // the spall's drops the two are the same: the test can fail)
    let envelope_at_bpfo = |defects: &[Defect]| {
        let m = common::builder_with(defects)
            .with_rolling_elements(RollingElements::QuasiStatic)
            .unwrap()
            .build()
            .unwrap();
        let (fs, skip) = (48_000.0, 0.05);
        let r = run(&m, 1.0 + skip, fs, false);
        let ay = &r.ay[(skip * fs) as usize..];
        envelope_spectrum(ay, fs, 5_000.0, 20_000.0)
    };
    let bpfo = 3.5848 * SHAFT_HZ;
    let s = envelope_at_bpfo(&[presets::paper_defect(1.5 * PI).unwrap()]);
    let (f_peak, _) = largest(&s, bpfo - 0.5 * SHAFT_HZ, bpfo + 0.5 * SHAFT_HZ);
    assert!(
        (f_peak / bpfo - 1.0).abs() < 0.01,
        "envelope peak at {f_peak} Hz, BPFO {bpfo} Hz"
    );
    let e = line(&s, bpfo, bpfo);
    assert!(e.level_db >= 10.0, "BPFO line {:.1} dB", e.level_db);
    let healthy = line(&envelope_at_bpfo(&[]), bpfo, bpfo);
    println!(
        "BPFO line {:.1} dB over its background, {:.0}× the healthy bearing's",
        e.level_db,
        e.amplitude / healthy.amplitude
    );
    assert!(
        e.amplitude > 10.0 * healthy.amplitude,
        "BPFO line {} (spall) vs {} (healthy)",
        e.amplitude,
        healthy.amplitude
    );
}

#[test]
fn every_output_works_without_ball_coordinates() {
    // all defect kinds, a housing with resonances (sensor), slip and a varying speed:
    // the layout has no ball block, the outputs are sized by the balls, nothing panics
    let pit = || bearing_model::EdgeRadius::new(1e-3, 50e-6, 0.1e-3).unwrap();
    let m = common::builder_with(&[
        presets::paper_defect(1.5 * PI).unwrap(),
        Defect::inner(1.0, pit()).unwrap(),
        Defect::ball(3, 0.4, pit()).unwrap(),
    ])
    .with_housing(presets::example_housing(2).unwrap())
    .unwrap()
    .with_speed_profile(bearing_model::SinusoidalSpeed::new(188.0, 20.0, 10.0).unwrap())
    .unwrap()
    .with_slip(bearing_model::Slip::new(0.01, 5).unwrap())
    .unwrap()
    .with_rolling_elements(RollingElements::QuasiStatic)
    .unwrap()
    .build()
    .unwrap();
    assert_eq!(m.rolling_elements(), RollingElements::QuasiStatic);
    let l = *m.state_layout();
    assert_eq!((l.n_balls(), l.n_ball_dofs(), l.n_dof()), (9, 0, 8));
    assert!(l.ball_positions().is_empty() && l.ball_velocities().is_empty());
    assert_eq!(m.n_switches(), 9);
    let y = m.static_equilibrium().unwrap().state;
    assert_eq!(y.len(), 18);
    let mut g = vec![0.0; 9];
    m.contact_switches(0.0, &y, &mut g);
    assert!(g.iter().any(|d| *d > 0.0) && g.iter().any(|d| *d < 0.0));
    let out = simulate_with(&m, &default_integrator(), 0.02, 48_000.0, true).unwrap();
    assert_eq!(out.inner_forces.len(), 9 * out.t.len());
    assert_eq!(out.inner_forces, out.outer_forces);
    let sensor = out.sensor.as_ref().unwrap();
    assert!(sensor.iter().chain(&out.ay).all(|a| a.is_finite()));
    assert!(m.energies(0.01, &y).unwrap().total().is_finite());
    // wrong lengths are errors, not panics
    assert!(m.energies(0.0, &y[1..]).is_err());
    assert!(m
        .contact_forces(0.0, &y, &mut [0.0; 9], &mut [0.0; 8])
        .is_err());
    // the inertial model of the same parameters is back with to_builder
    let back = m
        .to_builder()
        .with_rolling_elements(RollingElements::Inertial)
        .unwrap()
        .build()
        .unwrap();
    assert_eq!(back.state_layout().n_dof(), 17);
}
