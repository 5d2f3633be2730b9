//! The contact function's and the fast right-hand side's own tests (`super`).

use crate::contact::ContactLaw;
use crate::defect::{wrap_angle, Defect, HalfSine};
use crate::model::ball::{Ball, Contacts, Drops, Dynamic, Ring, Static, WithGap};
use crate::presets;
use proptest::prelude::*;
use std::f64::consts::PI;

/// A drop `h(θ)` of the outer race (m) and its slope (m/rad): a half-sine of 40 µm over
/// ±0.1 rad about 4.5 rad, independent of the model's defect code.
fn drop_at(theta: f64) -> (f64, f64) {
    half_sine_drop(theta, 4.5, 0.1, 4e-5)
}

/// A half-sine drop of `depth` (m) over `centre ± half_width` (rad) and its slope (m/rad).
fn half_sine_drop(theta: f64, centre: f64, half_width: f64, depth: f64) -> (f64, f64) {
    let a = theta - centre;
    if a.abs() < half_width {
        let k = PI / (2.0 * half_width);
        (depth * (k * a).cos(), -depth * k * (k * a).sin())
    } else {
        (0.0, 0.0)
    }
}

/// A drop of the inner contact (m) and its slope against the ball angle (m/rad): a
/// half-sine of 30 µm over ±0.05 rad about 4.42 rad (overlapping the outer one).
fn inner_drop_at(theta: f64) -> (f64, f64) {
    half_sine_drop(theta, 4.42, 0.05, 3e-5)
}

/// Both drops at the ball angle `theta` for a ball moving at `w` (rad/s).
fn drops_at(theta: f64, w: f64) -> Drops {
    let ((h_out, dh_out), (h_in, dh_in)) = (drop_at(theta), inner_drop_at(theta));
    Drops {
        h_in,
        rate_in: dh_in * w,
        h_out,
        rate_out: dh_out * w,
    }
}

/// The contact function at the generalised position `(x, y, q)` of the ring and one
/// ball at angle `θ`, with rates `(ẋ, ẏ, q̇)` and cage speed `w`.
fn contact_at(k: &Contacts, q_ref: f64, p: [f64; 4], v: [f64; 3], w: f64) -> super::BallContact {
    let [x, y, q, th] = p;
    let ring = Ring {
        x,
        y,
        xd: v[0],
        yd: v[1],
    };
    let ball = Ball {
        c: th.cos(),
        s: th.sin(),
        q,
        xi: q - q_ref,
        qd: v[2],
    };
    k.ball::<WithGap>(k.law, ring, ball, w, drops_at(th, w))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]
    /// The one contact function against finite differences of the contact potential
    /// `V = K_i/(n+1) δ_i,+^(n+1) + K_o/(n+1) δ_o,+^(n+1)` of its own deflections: the
    /// elastic forces are `∂V/∂δ`, the kinematic derivatives give `∂V/∂x = E_i u_x`,
    /// `∂V/∂y = E_i u_y`, `∂V/∂q = −E_i (u·e) + E_o`,
    /// `∂V/∂θ = −E_i (∂X/∂θ + h_i') − E_o h_o'`, and the compression rates are the time
    /// derivatives of the deflections along the motion (`θ̇ = w`; drops in both
    /// contacts). The static flavour gives the same elastic forces.
    #[test]
    fn contact_function_is_the_gradient_of_its_potential(
        x in -30e-6f64..30e-6, y in -30e-6f64..30e-6, dq in -10e-6f64..25e-6,
        th in 4.3f64..4.7, v in proptest::array::uniform3(-1e-2f64..1e-2),
    ) {
        let m = presets::cwru_6205().unwrap();
        let (k, q_ref) = (&m.contacts, m.q_ref);
        let w = m.cage_speed;
        let p = [x, y, q_ref + dq, th];
        let b = contact_at(k, q_ref, p, v, w);
        let potential = |p: [f64; 4]| {
            let b = contact_at(k, q_ref, p, v, w);
            k.law.energy(k.k_in, b.delta_in) + k.law.energy(k.k_out, b.delta_out)
        };
        let grad = [
            b.elastic_in * b.ux,
            b.elastic_in * b.uy,
            -b.elastic_in * b.dx_dq + b.elastic_out,
            -b.elastic_in * (b.dx_dtheta + inner_drop_at(th).1) - b.elastic_out * drop_at(th).1,
        ];
        let scale = 1.0 + b.elastic_in.abs() + b.elastic_out.abs();
        for j in 0..4 {
            // steps far below the µm deflections (1e-11 m, 1e-9 rad ≈ 2e-11 m)
            let e = if j == 3 { 1e-9 } else { 1e-11 };
            let (mut pp, mut pm) = (p, p);
            pp[j] += e;
            pm[j] -= e;
            // skip the kinks of δ_+^(n+1) (contact onset) and of the drop's edges
            let kink = |b: &super::BallContact| b.delta_in.abs() < 1e-9 || b.delta_out.abs() < 1e-9;
            prop_assume!(!kink(&b) && ((th - 4.5).abs() - 0.1).abs() > 1e-6);
            prop_assume!(((th - 4.42).abs() - 0.05).abs() > 1e-6);
            let fd = (potential(pp) - potential(pm)) / (2.0 * e);
            prop_assert!((fd - grad[j]).abs() < 1e-5 * scale, "dV/dp[{j}]: {fd} vs {}", grad[j]);
        }
        // rates: d/dt δ along x + ẋ t, y + ẏ t, q + q̇ t, θ + w t
        let dt = 1e-9;
        let at = |t: f64| {
            let p = [x + v[0] * t, y + v[1] * t, q_ref + dq + v[2] * t, th + w * t];
            contact_at(k, q_ref, p, v, w)
        };
        let (bp, bm) = (at(dt), at(-dt));
        let rate_in = (bp.delta_in - bm.delta_in) / (2.0 * dt);
        let rate_out = (bp.delta_out - bm.delta_out) / (2.0 * dt);
        // (the inner rate is formed only while the ball is within reach)
        if b.delta_in > 0.0 {
prop_assert!((rate_in - (b.rate_in_rel - b.dx_dtheta * w - b.drop_rate_in)).abs() < 1e-6 * (1.0 + rate_in.abs()));
        }
        prop_assert!((rate_out - (b.rate_out_rel - b.drop_rate_out)).abs() < 1e-6 * (1.0 + rate_out.abs()));
        // the static flavour: the same elastic forces, no dampers
        let ring = Ring { x, y, xd: 0.0, yd: 0.0 };
        let ball = Ball { c: th.cos(), s: th.sin(), q: q_ref + dq, xi: (q_ref + dq) - q_ref, qd: 0.0 };
        let st = k.ball::<Static>(k.law, ring, ball, 0.0, drops_at(th, 0.0));
        prop_assert!((st.elastic_in - b.elastic_in).abs() <= 1e-12 * scale);
        prop_assert!((st.elastic_out - b.elastic_out).abs() <= 1e-12 * scale);
        prop_assert_eq!((st.force_in, st.force_out), (st.elastic_in, st.elastic_out));
        // and the right-hand side's flavour the same forces as the reference's
        let dy = k.ball::<Dynamic>(k.law, ring, ball, w, drops_at(th, w));
        prop_assert_eq!((dy.force_in, dy.force_out), {
            let r = k.ball::<WithGap>(k.law, ring, ball, w, drops_at(th, w));
            (r.force_in, r.force_out)
        });
    }
}

#[test]
fn skipping_absent_inner_drops_changes_no_bit() {
    // The right-hand side takes its variant without inner drops where no inner
    // contact may have one now; against the variant that always evaluates them, bit
    // for bit, over cage and shaft angles that bring a ball defect (facing either
    // race) and an inner-race defect under every ball, rigid and in a housing, for
    // the right-hand side and the ring's force; and the skip must be taken at most
    // angles (else it saves nothing).
    use crate::defect::EdgeRadius;
    let pit = || EdgeRadius::new(1e-3, 50e-6, 0.1e-3).unwrap();
    let mut skipped = 0;
    for housing in [false, true] {
        let mut b = presets::cwru_6205_builder()
            .unwrap()
            .with_defect(Defect::ball(3, 0.4, pit()).unwrap())
            .unwrap()
            .with_defect(Defect::inner(1.0, pit()).unwrap())
            .unwrap();
        if housing {
            b = b
                .with_housing(presets::example_housing(2).unwrap())
                .unwrap();
        }
        let m = b.build().unwrap();
        let l = *m.state_layout();
        let mut y = m.static_equilibrium().unwrap().state;
        for (k, v) in y[l.velocities()].iter_mut().enumerate() {
            *v = 1e-3 * (0.7 * k as f64).sin();
        }
        let (mut fast, mut full) = (vec![0.0; y.len()], vec![0.0; y.len()]);
        for k in 0..4000 {
            y[l.cage_angle_index()] = -3.0 + 2.3e-3 * k as f64;
            y[l.shaft_angle_index()] = 0.7 - 5.9e-3 * k as f64;
            let t = 1e-5 * k as f64;
            let sp = m.speeds(t, y[l.shaft_angle_index()]);
            m.derivatives(t, &y, &mut fast);
            let ring_fast = m.inner_race_acceleration_unchecked(t, &y);
            // the kernel with the inner drops evaluated always (the law is Hertz)
            let law = ContactLaw::Hertz;
            let ring_full = if housing {
                m.forces_body::<true, true, true>(law, t, sp, &y, &mut full);
                m.forces_body::<false, true, true>(law, t, sp, &y, &mut [])
            } else {
                m.forces_body::<true, true, false>(law, t, sp, &y, &mut full);
                m.forces_body::<false, true, false>(law, t, sp, &y, &mut [])
            };
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&fast), bits(&full), "state {k}, housing {housing}");
            let ring_full = [ring_full.0 / m.inner_mass, ring_full.1 / m.inner_mass];
            assert_eq!(bits(&ring_fast), bits(&ring_full), "state {k}");
            let angles = [y[l.cage_angle_index()], y[l.shaft_angle_index()]];
            skipped += usize::from(!m.drops.inner_may_act(angles));
        }
    }
    assert!(skipped > 4000, "the skip was taken {skipped} times of 8000");
}

#[test]
fn switching_functions_are_the_contact_deflections() {
    // the deflections of the reference path (`contact_deflections`, allocating, its
    // own drop buffers) bit for bit, for outer, inner and ball defects at perturbed
    // states; and no contact force where a switching function is <= 0
    let spall = || HalfSine::new(2e-3, 2e-5).unwrap();
    let defects = [
        presets::paper_defect(1.5 * PI).unwrap(),
        Defect::inner(1.5 * PI, spall()).unwrap(),
        Defect::ball(0, 0.3, spall()).unwrap(),
    ];
    for d in defects {
        let m = presets::cwru_6205_builder()
            .unwrap()
            .with_defect(d)
            .unwrap()
            .build()
            .unwrap();
        let z = m.n_balls();
        let n = m.state_layout().n_dof();
        let mut g = vec![0.0; 2 * z];
        let (mut di, mut d_o) = (vec![0.0; z], vec![0.0; z]);
        let (mut fi, mut fo) = (vec![0.0; z], vec![0.0; z]);
        let mut closed = 0;
        for k in 0..200 {
            let cage = 0.0137 * k as f64;
            let mut y = m.static_equilibrium_at(cage).unwrap().state;
            for (j, v) in y.iter_mut().enumerate().take(2 + z) {
                *v += 3e-6 * ((j * 7 + k) as f64).sin();
            }
            y[n + 2] = 0.01 * (k as f64).cos(); // ball 0 moving
            let t = 1e-3 * k as f64;
            m.contact_switches(t, &y, &mut g);
            m.contact_deflections(&y, &mut di, &mut d_o).unwrap();
            assert_eq!(&g[..z], &d_o[..]);
            assert_eq!(&g[z..], &di[..]);
            m.contact_forces(t, &y, &mut fi, &mut fo).unwrap();
            for i in 0..z {
                assert!(
                    g[i] > 0.0 || fo[i] == 0.0,
                    "outer {i}: g {} f {}",
                    g[i],
                    fo[i]
                );
                assert!(
                    g[z + i] > 0.0 || fi[i] == 0.0,
                    "inner {i}: g {} f {}",
                    g[z + i],
                    fi[i]
                );
                closed += usize::from(g[i] > 0.0) + usize::from(g[z + i] > 0.0);
            }
        }
        assert!(
            closed > 200 && closed < 200 * 2 * z,
            "{closed} closed contacts"
        );
    }
}

#[test]
fn contacts_never_pull() {
    // a ball separating fast from both races: the damper would pull, the clamp holds 0
    let m = presets::cwru_6205().unwrap();
    let mut y = m.static_equilibrium_at(1.5 * PI).unwrap().state;
    let n = m.state_layout().n_dof();
    y[n + 2] = -20.0; // ball 0 (on the load line) moving inwards at 20 m/s
    let (mut fi, mut fo) = (vec![0.0; 9], vec![0.0; 9]);
    m.contact_forces(0.0, &y, &mut fi, &mut fo).unwrap();
    assert!(fi.iter().chain(&fo).all(|f| *f >= 0.0));
    assert_eq!(fo[0], 0.0); // outer contact opening at 20 m/s: c δ̇ = −1000 N, K δ^1.5 ≈ 530 N
                            // compressed contacts only: ball 4 (at 70°, above the displaced ring, inner gap
                            // ≈ 5 + 19 µm) moved 1 µm off the outer race floats free
    y[n + 2] = 0.0;
    y[2 + 4] = -1e-6;
    m.contact_forces(0.0, &y, &mut fi, &mut fo).unwrap();
    assert_eq!((fi[4], fo[4]), (0.0, 0.0));
}

#[test]
fn ball_search_finds_the_drops_of_the_direct_evaluation() {
    // reference: the drop evaluated at each ball's own angle (the angle difference
    // wrapped by `rem_euclid`, a different algorithm from the integer search of
    // `RaceDefects::deepest_drops`), for overlapping defects, one longer than the ball
    // spacing, positions given beyond ±π, and cage angles up to 1000 rad
    let r_out = presets::cwru_6205()
        .unwrap()
        .geometry()
        .outer_raceway_radius_m();
    let defects = [
        presets::paper_defect(1.5 * PI).unwrap(),
        Defect::outer(-0.45 * PI, HalfSine::new(5e-3, 2e-5).unwrap()).unwrap(),
        Defect::outer(7.0, HalfSine::new(2.2 * r_out, 1e-5).unwrap()).unwrap(),
    ];
    let mut b = presets::cwru_6205_builder().unwrap();
    for d in &defects {
        b = b.with_defect(d.clone()).unwrap();
    }
    let m = b.build().unwrap();
    let z = m.n_balls();
    let rb = 0.5 * m.geometry().ball_diameter_m();
    let direct = |theta: f64| {
        let mut best = (0.0, 0.0);
        for d in &defects {
            let a = wrap_angle(theta - d.position_rad());
            let (h, dh) = d.profile().ball_centre_drop(r_out * a, rb);
            if h > best.0 {
                best = (h, dh * r_out);
            }
        }
        best
    };
    let (mut hits, mut h, mut dh) = (0, vec![0.0; z], vec![0.0; z]);
    for k in 0..4000 {
        let cage = -20.0 + 0.2531 * k as f64 + 1e-3 * (k as f64).sin();
        m.drops.outer_drops(cage, &mut h, &mut dh);
        for i in 0..z {
            let (h_ref, dh_ref) = direct(m.ball_angle_rad(i, cage));
            assert!(
                (h[i] - h_ref).abs() <= 1e-13,
                "cage {cage}, ball {i}: h {} vs {h_ref}",
                h[i]
            );
            assert!(
                (dh[i] - dh_ref).abs() <= 1e-10,
                "cage {cage}, ball {i}: {} vs {dh_ref}",
                dh[i]
            );
            hits += usize::from(h_ref > 0.0);
        }
    }
    assert!(hits > 4000, "only {hits} balls met a defect");
}
