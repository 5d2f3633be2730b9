//! Observed orders of convergence on closed-form problems (references: the
//! exact solutions in `common`; expected orders from the theory in
//! Hairer-Nørsett-Wanner I, Sec. II.1-II.6, and Shampine 1986 for the
//! Dormand-Prince continuous extension).
//!
//! Global orders come from runs at constant steps `h` and `h/2` (adaptive
//! methods are pinned to a constant step with `common::at_fixed_step!`),
//! using the maximum error over the run. Local orders come from one step
//! from exact data: local error `O(h^(p+1))`.

mod common;

use common::{local_errors, order, problems, run_errors, Problem};
use ode::{
    BogackiShampine32, CashKarp54, DormandPrince54, Integrator, Rk4, Rk4StepDoubling, Tsitouras54,
    Verner65,
};

fn assert_order(what: &str, got: f64, expected: f64) {
    assert!(
        (got - expected).abs() < 0.3,
        "{what}: observed order {got:.3}, expected {expected}"
    );
}

/// Global orders (step ends, dense midpoints) of `make(h)` on `p` with
/// `n` and `2n` steps.
fn global<I: Integrator>(make: impl Fn(f64) -> I, p: &Problem, n: f64) -> (f64, f64) {
    let h = (p.t_end - p.t0) / n;
    let (e1, d1) = run_errors(&make(h), p);
    let (e2, d2) = run_errors(&make(h / 2.0), p);
    (order(e1, e2), order(d1, d2))
}

#[test]
fn rk4_fixed_is_order_4_with_hermite_dense_output_of_the_same_order() {
    for p in problems() {
        let (end, dense) = global(|h| Rk4::new(h).unwrap(), &p, 40.0);
        assert_order(&format!("RK4 {}", p.name), end, 4.0);
        // Hermite interpolation error O(h^4) matches RK4's global error
        assert_order(&format!("RK4 dense {}", p.name), dense, 4.0);
    }
}

/// DP5 on Riccati `y' = y^2` is left out of the global test: its leading
/// local-error coefficient nearly vanishes for this scalar problem (the
/// local test below observes order > 8 there), so the global error is not
/// in its asymptotic regime at testable step sizes.
#[test]
fn dormand_prince_is_order_5() {
    for p in problems().iter().filter(|p| p.name != "riccati") {
        let (end, _) = global(|h| at_fixed_step!(DormandPrince54::new(), h), p, 40.0);
        assert_order(&format!("DP5 {}", p.name), end, 5.0);
    }
}

/// Tsitouras 5(4): solution of order 5 (global and local) and a continuous
/// extension of local order 4 (Tsitouras 2011, Sec. 3), on every problem but
/// the logistic one's inflection start for the local orders (as for DP5).
#[test]
fn tsitouras_is_order_5_with_dense_output_of_local_order_4() {
    for p in problems().iter().filter(|p| p.name != "riccati") {
        let (end, _) = global(|h| at_fixed_step!(Tsitouras54::new(), h), p, 80.0);
        assert_order(&format!("Tsit5 {}", p.name), end, 5.0);
    }
    // Tsitouras made the leading error coefficients small, so the next order
    // still shows at DP5's steps (observed 5.3 globally at n = 40, 5.4
    // locally on the decay at h = 0.1): twice as many steps, half the local
    // steps reach the asymptotic regime
    let hs = [0.05, 0.025];
    for p in problems().iter().filter(|p| p.name != "logistic") {
        let ts = |h| at_fixed_step!(Tsitouras54::new(), h);
        let (e1, d1) = local_errors(&ts(hs[0]), p, hs[0]);
        let (e2, d2) = local_errors(&ts(hs[1]), p, hs[1]);
        // on the Riccati problem the solution's local error reaches round-off
        // (2e-13) at h = 0.025, and at h = 0.1 its leading coefficient nearly
        // vanishes (observed 7.5), as for DP5: only its dense output is tested
        if p.name != "riccati" {
            assert_order(&format!("Tsit5 local {}", p.name), order(e1, e2) - 1.0, 5.0);
        }
        assert_order(
            &format!("Tsit5 dense local {}", p.name),
            order(d1, d2) - 1.0,
            4.0,
        );
    }
}

/// Verner 6(5): a solution of order at least 6 and cubic Hermite dense
/// output (HNW I eq. II.6.7) of global order 4 and local order 3.
///
/// Verner chose the pair's principal (7th-order) error coefficients small:
/// from the exact rational coefficients the largest residual of the 48
/// order-7 conditions is 1.0e-6 (`Σ b_i Φ_i(τ) - 1/γ(τ)`), and the method
/// is of order 7 on linear problems. At every step size above round-off the
/// 8th-order terms still dominate, so the observed orders lie between 6 and
/// 8 (global: 6.7 on the Kepler orbit at n = 80, 6.9-7.7 on the scalar and
/// linear problems at n = 10): the test asks for at least 6 (`> 5.7`), which
/// a wrong coefficient (order 5 or less) fails.
#[test]
fn verner_is_at_least_order_6_with_hermite_dense_output() {
    let vn = |h| at_fixed_step!(Verner65::new(), h);
    for (p, n) in problems()
        .into_iter()
        .map(|p| (p, 10.0))
        .chain([(common::kepler_orbit(), 80.0)])
    {
        let (end, dense) = global(vn, &p, n);
        assert!(end > 5.7, "Vern6 {}: observed order {end:.3}", p.name);
        if p.name == "oscillator" || p.name == "kepler" {
            // as for RK4: the Hermite error O(h^4) per step is the global order
            assert_order(&format!("Vern6 dense {}", p.name), dense, 4.0);
        }
    }
    // local: one step from exact data, Hermite error O(h^4); at these steps
    // the solution's own local error is at round-off (1e-13)
    let hs = [0.1, 0.05];
    for p in problems().iter().filter(|p| p.name != "logistic") {
        let (_, d1) = local_errors(&vn(hs[0]), p, hs[0]);
        let (_, d2) = local_errors(&vn(hs[1]), p, hs[1]);
        assert_order(
            &format!("Vern6 dense local {}", p.name),
            order(d1, d2) - 1.0,
            3.0,
        );
    }
}

#[test]
fn cash_karp_bogacki_shampine_and_step_doubling_have_their_orders() {
    for p in problems() {
        let (end, _) = global(|h| at_fixed_step!(CashKarp54::new(), h), &p, 40.0);
        assert_order(&format!("Cash-Karp {}", p.name), end, 5.0);
        let (end, dense) = global(|h| at_fixed_step!(BogackiShampine32::new(), h), &p, 40.0);
        assert_order(&format!("BS32 {}", p.name), end, 3.0);
        assert_order(&format!("BS32 dense {}", p.name), dense, 3.0);
        // local extrapolation of the Richardson estimate: order 5 (Riccati
        // left out as for DP5: not asymptotic at testable steps, observed
        // 5.8 at n = 40 and 4.3 at n = 160 where round-off sets in)
        if p.name != "riccati" {
            let (end, _) = global(|h| at_fixed_step!(Rk4StepDoubling::new(), h), &p, 40.0);
            assert_order(&format!("RK4 step doubling {}", p.name), end, 5.0);
        }
    }
}

/// Local orders of one step from exact data. Expected: DP5 solution p = 5
/// and continuous extension p* = 4; RK4 p = 4 with cubic Hermite p* = 3.
#[test]
fn local_orders_of_solution_and_dense_output() {
    let hs = [0.1, 0.05];
    // the logistic problem starts at its inflection point (y'' = 0), where
    // local error terms vanish; the others are generic
    for p in problems().iter().filter(|p| p.name != "logistic") {
        let dp = |h| at_fixed_step!(DormandPrince54::new(), h);
        let (e1, d1) = local_errors(&dp(hs[0]), p, hs[0]);
        let (e2, d2) = local_errors(&dp(hs[1]), p, hs[1]);
        let dp_local = order(e1, e2) - 1.0;
        if p.name == "riccati" {
            // vanishing leading coefficient (see above): at least order 5
            assert!(dp_local > 4.7, "DP5 local riccati {dp_local}");
        } else {
            assert_order(&format!("DP5 local {}", p.name), dp_local, 5.0);
        }
        assert_order(
            &format!("DP5 dense local {}", p.name),
            order(d1, d2) - 1.0,
            4.0,
        );
        let (e1, d1) = local_errors(&Rk4::new(hs[0]).unwrap(), p, hs[0]);
        let (e2, d2) = local_errors(&Rk4::new(hs[1]).unwrap(), p, hs[1]);
        assert_order(&format!("RK4 local {}", p.name), order(e1, e2) - 1.0, 4.0);
        if p.name != "decay" {
            // for y' = -2y the Hermite error's leading term is tiny at h = 0.1
            assert_order(
                &format!("Hermite local {}", p.name),
                order(d1, d2) - 1.0,
                3.0,
            );
        }
    }
}

/// Tolerance proportionality: tightening rtol = atol by 10^5 shrinks the
/// global error of adaptive DP5 by 10^3.5..10^6.5, and at 1e-9 the error is
/// below 1e-7: the controller, not only the tableau, delivers accuracy.
#[test]
fn dormand_prince_error_follows_tolerance() {
    for p in problems() {
        let run = |tol: f64| {
            let m = DormandPrince54::new()
                .with_rtol(tol)
                .unwrap()
                .with_atol(tol)
                .unwrap();
            run_errors(&m, &p).0
        };
        let (e_loose, e_tight) = (run(1e-4), run(1e-9));
        let ratio = (e_loose / e_tight).log10();
        assert!(
            ratio > 3.5 && ratio < 6.5,
            "{}: error ratio 10^{ratio:.2}",
            p.name
        );
        assert!(e_tight < 1e-7, "{}: error {e_tight:e} at tol 1e-9", p.name);
    }
}
