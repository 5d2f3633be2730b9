//! Switch location (`with_switch_location`, `docs/numerics.md` §1.14) on a
//! textbook discontinuous ODE with a closed-form solution: a unit mass
//! falling under gravity onto a Kelvin-Voigt contact (linear spring `k` and
//! dashpot `c` acting while `x <= 0`; Hunt & Crossley, J. Appl. Mech. 42
//! (1975) 440, discuss this model and its force jump `c ẋ` at impact):
//!
//! ```text
//! ẍ = −g                 (x > 0, flight)
//! ẍ = −g − k x − c ẋ     (x <= 0, contact)
//! ```
//!
//! Flight is a parabola, `x = x₀ + v₀ τ − g τ²/2`, landing at the positive
//! root of the quadratic. Contact (from `x = 0`, `ẋ = v_in`) is the damped
//! oscillator about `−g/k`: with `ω = √k`, `ζ = c/(2ω)`, `ω_d = ω √(1−ζ²)`,
//! `x = −g/k + e^(−ζωτ) (A cos ω_d τ + B sin ω_d τ)`, `A = g/k`,
//! `B = (v_in + ζω A)/ω_d`; it ends where `x` returns to 0 (found by
//! bisection of this expression to the last bit). The right-hand side jumps
//! by `c ẋ` (280 m/s² here, against g = 9.81 m/s²) at every impact and every
//! lift-off; the switching function is `g(t, y) = x`.

use ode::{
    CashKarp54, DormandPrince54, IntegratorExt, Rk4StepDoubling, State, System, Tsitouras54,
};

const G: f64 = 9.81;
const K: f64 = 1e6;
const C: f64 = 200.0; // ζ = 0.1
const X0: f64 = 0.1;
const T_END: f64 = 0.9;

/// The bouncing mass, with its switching function.
struct Bounce;

impl System<[f64; 2]> for Bounce {
    fn rhs(&self, _t: f64, y: &[f64; 2], d: &mut [f64; 2]) {
        d[0] = y[1];
        d[1] = if y[0] > 0.0 {
            -G
        } else {
            -G - K * y[0] - C * y[1]
        };
    }
    fn switch_count(&self) -> usize {
        1
    }
    fn switches(&self, _t: f64, y: &[f64; 2], g: &mut [f64]) {
        g[0] = y[0];
    }
}

/// The same right-hand side without switching functions.
struct Plain;

impl System<[f64; 2]> for Plain {
    fn rhs(&self, t: f64, y: &[f64; 2], d: &mut [f64; 2]) {
        Bounce.rhs(t, y, d);
    }
}

/// Contact solution `(x, ẋ)` at `τ` after an impact at speed `v_in`.
fn contact(v_in: f64, tau: f64) -> (f64, f64) {
    let w = K.sqrt();
    let z = C / (2.0 * w);
    let wd = w * (1.0 - z * z).sqrt();
    let a = G / K;
    let b = (v_in + z * w * a) / wd;
    let (s, c) = (wd * tau).sin_cos();
    let e = (-z * w * tau).exp();
    let x = -G / K + e * (a * c + b * s);
    let v = e * ((-z * w) * (a * c + b * s) + wd * (-a * s + b * c));
    (x, v)
}

/// The closed-form state at each of `times` (increasing), and the impact
/// and lift-off times up to `T_END`.
fn reference(times: &[f64]) -> (Vec<[f64; 2]>, Vec<f64>) {
    let mut out = Vec::new();
    let mut switches = Vec::new();
    let mut next = 0;
    let (mut t0, mut x0, mut v0) = (0.0, X0, 0.0);
    while next < times.len() {
        // flight from (t0, x0 >= 0, v0): lands at the positive root
        let tau_land = (v0 + (v0 * v0 + 2.0 * G * x0).sqrt()) / G;
        while next < times.len() && times[next] <= t0 + tau_land {
            let tau = times[next] - t0;
            out.push([x0 + v0 * tau - 0.5 * G * tau * tau, v0 - G * tau]);
            next += 1;
        }
        let t_imp = t0 + tau_land;
        let v_in = v0 - G * tau_land;
        switches.push(t_imp);
        // contact: x < 0 until lift-off; bracket it on a coarse grid, then bisect
        let mut hi = 1e-6;
        while contact(v_in, hi).0 < 0.0 {
            hi += 1e-5;
        }
        let mut lo = hi - 1e-5;
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if contact(v_in, mid).0 < 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let tau_c = hi;
        while next < times.len() && times[next] <= t_imp + tau_c {
            let (x, v) = contact(v_in, times[next] - t_imp);
            out.push([x, v]);
            next += 1;
        }
        t0 = t_imp + tau_c;
        switches.push(t0);
        x0 = 0.0;
        v0 = contact(v_in, tau_c).1;
    }
    switches.retain(|t| *t <= T_END);
    (out, switches)
}

/// Largest error of a run sampled at 10 kHz against the closed form, in
/// units of (1 mm, 10 mm/s), over the samples in flight at least 1 ms from
/// an impact or lift-off (near a switch a timing error `δt` alone gives a
/// velocity error of the jump times `δt`/contact time), and the run's
/// statistics.
fn run<I: IntegratorExt>(method: &I, sys: &impl System<[f64; 2]>) -> (f64, ode::Stats) {
    let sol = method
        .solve_uniform(sys, 0.0, &[X0, 0.0], T_END, 1e4)
        .unwrap();
    let (exact, switches) = reference(&sol.t);
    let mut worst = 0.0f64;
    for ((t, y), r) in sol.t.iter().zip(&sol.y).zip(&exact) {
        if r[0] > 0.0 && switches.iter().all(|s| (t - s).abs() > 1e-3) {
            worst = worst.max(
                ((y[0] - r[0]) / 1e-3)
                    .abs()
                    .max(((y[1] - r[1]) / 1e-2).abs()),
            );
        }
    }
    (worst, sol.stats)
}

#[test]
fn reference_bounces_with_the_restitution_of_a_spring_dashpot() {
    // the reference itself: three impacts before T_END, and the speed ratio of the
    // first bounce close to the gravity-free restitution exp(−ζπ/√(1−ζ²)) = 0.729
    // (gravity shortens the contact a little; the ratio differs by < 1 %)
    let (_, sw) = reference(&[T_END]);
    assert!(sw.len() >= 6, "switches {sw:?}");
    let t_imp = (2.0 * X0 / G).sqrt();
    assert!((sw[0] - t_imp).abs() < 1e-15);
    let v_in = -G * t_imp;
    let v_out = contact(v_in, sw[1] - sw[0]).1;
    let z: f64 = C / (2.0 * K.sqrt());
    let e = (-z * std::f64::consts::PI / (1.0 - z * z).sqrt()).exp();
    assert!(((v_out / -v_in) - e).abs() < 0.01 * e, "{}", v_out / -v_in);
}

/// Bound on the flight-phase error of a run at `rtol` (the units above):
/// the drop height is 100 units, and the error grows with each of the
/// eleven bounces.
fn bound(rtol: f64) -> f64 {
    1e4 * rtol
}

#[test]
fn switch_location_meets_the_closed_form_with_fewer_steps() {
    for rtol in [1e-6, 1e-9] {
        let plain = DormandPrince54::new()
            .with_rtol(rtol)
            .unwrap()
            .with_atol(rtol * 1e-3)
            .unwrap();
        let located = plain.clone().with_switch_location(true).unwrap();
        let (err_plain, st_plain) = run(&plain, &Bounce);
        let (err_sw, st_sw) = run(&located, &Bounce);
        assert!(err_sw < bound(rtol), "rtol {rtol}: located {err_sw:e}");
        // more accurate than rejecting into the switches, with fewer rejected
        // steps and evaluations
        assert!(
            err_sw < err_plain,
            "rtol {rtol}: located {err_sw:e}, plain {err_plain:e}"
        );
        assert!(
            st_sw.rejected < st_plain.rejected && st_sw.rhs_evals < st_plain.rhs_evals,
            "rtol {rtol}: located {st_sw:?}, plain {st_plain:?}"
        );
    }
}

#[test]
fn every_adaptive_scheme_locates() {
    // FSAL with its own interpolant (Tsit5), non-FSAL with Hermite output
    // (Cash-Karp: one extra evaluation per location) and step doubling
    let rtol = 1e-8;
    let atol = 1e-11;
    let tsit5 = Tsitouras54::new()
        .with_rtol(rtol)
        .unwrap()
        .with_atol(atol)
        .unwrap();
    let ck = CashKarp54::new()
        .with_rtol(rtol)
        .unwrap()
        .with_atol(atol)
        .unwrap();
    let sd = Rk4StepDoubling::new()
        .with_rtol(rtol)
        .unwrap()
        .with_atol(atol)
        .unwrap();
    let runs = [
        (
            "tsit5",
            run(&tsit5.with_switch_location(true).unwrap(), &Bounce),
        ),
        (
            "cash-karp",
            run(&ck.with_switch_location(true).unwrap(), &Bounce),
        ),
        (
            "step doubling",
            run(&sd.with_switch_location(true).unwrap(), &Bounce),
        ),
    ];
    for (name, (err, _)) in runs {
        assert!(err < bound(rtol), "{name}: {err:e}");
    }
}

#[test]
fn switching_functions_are_ignored_unless_asked_for() {
    // default settings: the switching system runs bit for bit as the plain one
    let dp = DormandPrince54::new().with_rtol(1e-7).unwrap();
    let a = dp.solve_steps(&Bounce, 0.0, &[X0, 0.0], T_END).unwrap();
    let b = dp.solve_steps(&Plain, 0.0, &[X0, 0.0], T_END).unwrap();
    assert_eq!(a, b);
    // and asking for it on a system without switching functions changes nothing
    let on = dp.clone().with_switch_location(true).unwrap();
    let c = on.solve_steps(&Plain, 0.0, &[X0, 0.0], T_END).unwrap();
    assert_eq!(b, c);
    assert_eq!(a.y.last().map(|y| y.dim()), Some(2));
    // while with them it takes other steps
    let d = on.solve_steps(&Bounce, 0.0, &[X0, 0.0], T_END).unwrap();
    assert_ne!(d.stats, a.stats);
}
