//! Bring your own tableau: Butcher tableaux defined here, outside the crate,
//! run through `FixedRk` and `AdaptiveRk`.
//!
//! References: the tableaux are cited where they are defined; the expected
//! orders are their published orders; the errors are measured against the
//! closed-form solutions in `common` (elementary calculus).
// `System<Vec<f64>>` fixes the argument types to `&Vec<f64>`/`&mut Vec<f64>`
#![allow(clippy::ptr_arg)]

mod common;

use common::{order, problems, run_errors, Problem};
use ode::tableau::{ButcherTableau, Interpolant, BS32, DOPRI5, MAX_STAGES, RK4};
use ode::{
    AdaptiveRk, DormandPrince54, FixedRk, Integrator, IntegratorExt, OdeError, Rk4, TableauError,
};
use proptest::prelude::*;

/// Kutta's 3/8 rule, order 4. Source: W. Kutta, Z. Math. Phys. 46 (1901)
/// 435-453; Hairer, Nørsett & Wanner, *Solving ODEs I*, 2nd ed., Sec. II.1
/// (the "3/8-Rule" beside the classic RK4).
static KUTTA_38: ButcherTableau = ButcherTableau {
    name: "Kutta 3/8 rule",
    source: "Kutta 1901; HNW I Sec. II.1",
    c: &[0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0],
    a: &[&[], &[1.0 / 3.0], &[-1.0 / 3.0, 1.0], &[1.0, -1.0, 1.0]],
    b: &[1.0 / 8.0, 3.0 / 8.0, 3.0 / 8.0, 1.0 / 8.0],
    e: None,
    order: 4,
    error_order: 4,
    fsal: false,
    interpolant: Interpolant::Hermite,
};

/// Ralston's third-order method (minimum error bound). Source: A. Ralston,
/// *Runge-Kutta methods with minimum error bounds*, Math. Comp. 16 (1962)
/// 431-437.
static RALSTON_3: ButcherTableau = ButcherTableau {
    name: "Ralston 3",
    source: "Ralston 1962",
    c: &[0.0, 0.5, 0.75],
    a: &[&[], &[0.5], &[0.0, 0.75]],
    b: &[2.0 / 9.0, 1.0 / 3.0, 4.0 / 9.0],
    e: None,
    order: 3,
    error_order: 3,
    fsal: false,
    interpolant: Interpolant::Hermite,
};

/// Fehlberg's RK4(5), Formula 2, propagating the 4th-order solution (as in
/// the original RKF45); `e = b4 - b5`. Source: E. Fehlberg, *Low-order
/// classical Runge-Kutta formulas with stepsize control and their
/// application to some heat transfer problems*, NASA TR R-315 (1969);
/// reproduced in HNW I Sec. II.4.
static FEHLBERG_45: ButcherTableau = ButcherTableau {
    name: "Fehlberg 4(5)",
    source: "Fehlberg 1969, NASA TR R-315; HNW I Sec. II.4",
    c: &[0.0, 0.25, 3.0 / 8.0, 12.0 / 13.0, 1.0, 0.5],
    a: &[
        &[],
        &[0.25],
        &[3.0 / 32.0, 9.0 / 32.0],
        &[1932.0 / 2197.0, -7200.0 / 2197.0, 7296.0 / 2197.0],
        &[439.0 / 216.0, -8.0, 3680.0 / 513.0, -845.0 / 4104.0],
        &[
            -8.0 / 27.0,
            2.0,
            -3544.0 / 2565.0,
            1859.0 / 4104.0,
            -11.0 / 40.0,
        ],
    ],
    b: &[
        25.0 / 216.0,
        0.0,
        1408.0 / 2565.0,
        2197.0 / 4104.0,
        -0.2,
        0.0,
    ],
    // b4 - b5, b5 = (16/135, 0, 6656/12825, 28561/56430, -9/50, 2/55)
    e: Some(&[
        25.0 / 216.0 - 16.0 / 135.0,
        0.0,
        1408.0 / 2565.0 - 6656.0 / 12825.0,
        2197.0 / 4104.0 - 28561.0 / 56430.0,
        -0.2 + 9.0 / 50.0,
        -2.0 / 55.0,
    ]),
    order: 4,
    error_order: 4,
    fsal: false,
    interpolant: Interpolant::Hermite,
};

fn assert_order(what: &str, got: f64, expected: f64) {
    assert!(
        (got - expected).abs() < 0.3,
        "{what}: observed order {got:.3}, expected {expected}"
    );
}

/// Observed global order at the step ends of `make(h)` on `p` from runs
/// with `n` and `2n` steps: `log2` of the error ratio when halving `h`.
fn global_order<I: Integrator>(make: impl Fn(f64) -> I, p: &Problem, n: f64) -> f64 {
    let h = (p.t_end - p.t0) / n;
    order(run_errors(&make(h), p).0, run_errors(&make(h / 2.0), p).0)
}

#[test]
fn fixed_step_user_tableaux_converge_at_their_orders() {
    for p in problems() {
        for tab in [&KUTTA_38, &RALSTON_3, &FEHLBERG_45] {
            let got = global_order(|h| FixedRk::new(tab, h).unwrap(), &p, 40.0);
            assert_order(&format!("{} {}", tab.name, p.name), got, tab.order as f64);
        }
        // an FSAL tableau with a polynomial interpolant at a fixed step:
        // Bogacki-Shampine's 3rd-order solution
        let got = global_order(|h| FixedRk::new(&BS32, h).unwrap(), &p, 40.0);
        assert_order(&format!("fixed BS32 {}", p.name), got, 3.0);
    }
}

/// The adaptive driver with a user pair, pinned to a constant step: the
/// propagated 4th-order solution of Fehlberg 4(5).
#[test]
fn adaptive_user_pair_at_a_fixed_step_has_its_order() {
    for p in problems() {
        let got = global_order(
            |h| at_fixed_step!(AdaptiveRk::new(&FEHLBERG_45).unwrap(), h),
            &p,
            40.0,
        );
        assert_order(&format!("adaptive Fehlberg {}", p.name), got, 4.0);
    }
}

/// Fehlberg 4(5) with rtol = atol = tol reaches the requested accuracy.
/// The problems are non-expansive (decay, logistic from 1/2: contractive;
/// oscillator: norm-preserving; Riccati on [0, 0.8]: expansive, left out),
/// so the global error is at most the sum of the local errors, each held
/// to about one tolerance scale `atol + rtol |y|` by the controller (the
/// estimate `e = b4 - b5` is the local error of the propagated 4th-order
/// solution; the RMS norm <= 1 bounds each component by `sqrt(n)` scales):
/// `error <= accepted steps * sqrt(n) * tol * (1 + max |y|)`. Tightening
/// the tolerance by 100 must shrink the error by at least 10 (the theory of
/// error-per-step control gives `tol^(p/(p+1))`, 100^0.8 = 40).
#[test]
fn adaptive_user_pair_reaches_the_requested_tolerance() {
    for p in problems().iter().filter(|p| p.name != "riccati") {
        let y_max = 1.0; // |y| <= 1 on every kept problem
        let run = |tol: f64| {
            let m = AdaptiveRk::new(&FEHLBERG_45)
                .unwrap()
                .with_rtol(tol)
                .unwrap()
                .with_atol(tol)
                .unwrap();
            let (err, _) = run_errors(&m, p);
            let y0 = (p.exact)(p.t0);
            let steps = m
                .solve_steps(&p.f, p.t0, &y0, p.t_end)
                .unwrap()
                .stats
                .accepted;
            (err, steps)
        };
        let mut last = f64::INFINITY;
        for tol in [1e-4, 1e-6, 1e-8] {
            let (err, steps) = run(tol);
            let n = (p.exact)(p.t0).len() as f64;
            let bound = steps as f64 * n.sqrt() * tol * (1.0 + y_max);
            assert!(
                err <= bound,
                "{} tol {tol:e}: error {err:e} > {bound:e}",
                p.name
            );
            assert!(
                err * 10.0 <= last,
                "{} tol {tol:e}: error {err:e}, at 100x the tolerance {last:e}",
                p.name
            );
            last = err;
        }
    }
}

/// The crate's own tableaux through the user path give the named methods'
/// results bit for bit: one engine, one driver.
#[test]
fn user_path_with_the_crate_tableaux_matches_the_named_methods_exactly() {
    for p in problems() {
        let y0 = (p.exact)(p.t0);
        let a = DormandPrince54::new().with_rtol(1e-8).unwrap();
        let b = AdaptiveRk::new(&DOPRI5).unwrap().with_rtol(1e-8).unwrap();
        let (sa, sb) = (
            a.solve_uniform(&p.f, p.t0, &y0, p.t_end, 50.0).unwrap(),
            b.solve_uniform(&p.f, p.t0, &y0, p.t_end, 50.0).unwrap(),
        );
        assert_eq!(sa, sb, "DP5 {}", p.name);
        let (sa, sb) = (
            Rk4::new(0.01)
                .unwrap()
                .solve_steps(&p.f, p.t0, &y0, p.t_end)
                .unwrap(),
            FixedRk::new(&RK4, 0.01)
                .unwrap()
                .solve_steps(&p.f, p.t0, &y0, p.t_end)
                .unwrap(),
        );
        assert_eq!(sa, sb, "RK4 {}", p.name);
    }
}

/// `RK4` with one coefficient changed, for the error cases.
fn rk4_with(f: impl FnOnce(&mut ButcherTableau)) -> &'static ButcherTableau {
    let mut t = RK4;
    f(&mut t);
    Box::leak(Box::new(t))
}

#[test]
fn malformed_tableaux_are_typed_errors_naming_the_field() {
    let fixed = |t| match FixedRk::new(t, 0.1) {
        Err(OdeError::InvalidTableau(e)) => e,
        other => panic!("{other:?}"),
    };
    assert!(matches!(
        fixed(rk4_with(|t| t.b = &[0.5, 0.5])),
        TableauError::Length {
            field: "b",
            row: None,
            expected: 4,
            found: 2
        }
    ));
    assert!(matches!(
        fixed(rk4_with(|t| t.a = &[&[], &[0.5], &[0.0, 0.5]])),
        TableauError::Length {
            field: "a",
            row: None,
            expected: 4,
            found: 3
        }
    ));
    assert!(matches!(
        fixed(rk4_with(
            |t| t.a = &[&[], &[0.5], &[0.0, 0.5], &[0.0, 0.0, 1.0, 0.0]]
        )),
        TableauError::Length {
            field: "a",
            row: Some(3),
            expected: 3,
            found: 4
        }
    ));
    assert!(matches!(
        fixed(rk4_with(
            |t| t.a = &[&[], &[f64::NAN], &[0.0, 0.5], &[0.0, 0.0, 1.0]]
        )),
        TableauError::NonFinite {
            field: "a",
            row: Some(1),
            index: Some(0),
            ..
        }
    ));
    assert!(matches!(
        fixed(rk4_with(|t| t.c = &[0.0, 0.5, 0.5, 0.9])),
        TableauError::Condition {
            field: "c",
            index: Some(3),
            ..
        }
    ));
    assert!(matches!(
        fixed(rk4_with(|t| t.b = &[0.25, 0.25, 0.25, 0.3])),
        TableauError::Condition {
            field: "b",
            index: None,
            ..
        }
    ));
    assert!(matches!(
        fixed(rk4_with(|t| t.e = Some(&[0.1, 0.0, 0.0, 0.0]))),
        TableauError::Condition {
            field: "e",
            index: None,
            ..
        }
    ));
    // FSAL claimed, but the last row of `a` is not `b`
    let fsal = rk4_with(|t| {
        t.b = &[0.5, 0.0, 0.5, 0.0];
        t.fsal = true;
    });
    assert!(matches!(
        fixed(fsal),
        TableauError::Condition {
            field: "a",
            row: Some(3),
            index: Some(0),
            ..
        }
    ));
    // an interpolant that does not end on y_new
    assert!(matches!(
        fixed(rk4_with(
            |t| t.interpolant = Interpolant::Polynomial(&[&[1.0], &[0.0], &[0.0], &[0.0]])
        )),
        TableauError::Condition {
            field: "interpolant",
            row: Some(0),
            ..
        }
    ));
    // more stages than the engine runs
    let many: &'static [f64] = Box::leak(vec![0.0; MAX_STAGES + 1].into_boxed_slice());
    assert!(matches!(
        fixed(rk4_with(|t| t.c = many)),
        TableauError::Stages { stages, max: MAX_STAGES } if stages == MAX_STAGES + 1
    ));
    assert!(matches!(
        fixed(rk4_with(|t| t.order = 0)),
        TableauError::Order { field: "order", .. }
    ));
    // an adaptive method needs error weights
    let err = AdaptiveRk::new(&KUTTA_38).unwrap_err();
    assert!(matches!(
        err,
        OdeError::InvalidTableau(TableauError::NoErrorEstimate { .. })
    ));
    // the tableau error is kept as the source, and both messages name the field
    let err = FixedRk::new(rk4_with(|t| t.c = &[0.0, 0.5, 0.5, 0.9]), 0.1).unwrap_err();
    let source = std::error::Error::source(&err).expect("source");
    assert!(source.to_string().contains("c[3]"), "{source}");
    assert!(err.to_string().contains("c[3]"), "{err}");
    // a valid tableau with a bad step is still a setting error
    assert!(matches!(
        FixedRk::new(&KUTTA_38, -1.0),
        Err(OdeError::InvalidSetting { name: "h", .. })
    ));
}

/// The raw material of a random tableau: stage count, row lengths, a pool of
/// finite coefficients and at most one poisoned (NaN, inf, huge) entry,
/// whether the tableau is made consistent, the kind of `e` and interpolant,
/// FSAL, and the orders.
#[derive(Debug, Clone)]
struct Shape {
    s: usize,
    row_len: Vec<usize>,
    pool: Vec<f64>,
    poison: Option<(usize, f64)>,
    consistent: bool,
    e_kind: u8,
    p_rows: usize,
    fsal: bool,
    order: u32,
    error_order: u32,
}

fn shape() -> impl Strategy<Value = Shape> {
    let special = prop_oneof![
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
        Just(1e300)
    ];
    let pool = prop::collection::vec(prop_oneof![4 => -2.0..2.0f64, 1 => Just(0.0)], 200);
    (
        (
            0usize..=MAX_STAGES + 2,
            prop::collection::vec(0usize..=MAX_STAGES + 2, MAX_STAGES + 2),
            pool,
            prop::option::weighted(0.2, (0usize..200, special)),
        ),
        (
            prop::bool::weighted(0.8),
            prop_oneof![1 => Just(0u8), 1 => Just(1u8), 3 => Just(2u8)],
            0usize..=MAX_STAGES + 2,
            any::<bool>(),
            0u32..6,
            // mostly `order - 0..2`, sometimes anything
            prop_oneof![4 => (0u32..2).prop_map(Err), 1 => (0u32..7).prop_map(Ok)],
        ),
    )
        .prop_map(
            |((s, row_len, pool, poison), (consistent, e_kind, p_rows, fsal, order, eo))| {
                let error_order = eo.unwrap_or_else(|below| order.saturating_sub(below));
                Shape {
                    s,
                    row_len,
                    pool,
                    poison,
                    consistent,
                    e_kind,
                    p_rows,
                    fsal,
                    order,
                    error_order,
                }
            },
        )
}

fn leak(v: Vec<f64>) -> &'static [f64] {
    Box::leak(v.into_boxed_slice())
}

/// Builds a (leaked, so `'static`) tableau from `sh`. With `consistent` the
/// rows of `a` have their right lengths, `c` is their row sums, `b` sums to
/// 1, an FSAL tableau has `b` as its last row, and a polynomial interpolant
/// has `s` rows summing to `b`; so a good share of the tableaux is valid.
fn build(sh: &Shape) -> &'static ButcherTableau {
    let mut pool = sh.pool.clone();
    if let Some((i, x)) = sh.poison {
        pool[i] = x;
    }
    let mut next = pool.into_iter().cycle();
    let mut take = |n: usize| {
        (0..n)
            .map(|_| next.next().unwrap_or(0.0))
            .collect::<Vec<f64>>()
    };
    let s = sh.s;
    let ok = sh.consistent && s > 0;
    let mut rows: Vec<Vec<f64>> = (0..s)
        .map(|i| take(if ok { i } else { sh.row_len[i] }))
        .collect();
    let mut b = take(s);
    if ok {
        let fsal = sh.fsal && s >= 2;
        let free = if fsal { s - 1 } else { s };
        let sum: f64 = b[1..free].iter().sum();
        b[0] = 1.0 - sum;
        if fsal {
            b[s - 1] = 0.0;
            rows[s - 1] = b[..s - 1].to_vec();
        }
    }
    let c = if ok {
        rows.iter().map(|r| r.iter().sum()).collect()
    } else {
        take(s)
    };
    let e = match sh.e_kind {
        0 => None,
        1 => Some(leak(take(s))),
        _ => {
            let mut e = take(s);
            if !e.is_empty() {
                let sum: f64 = e[1..].iter().sum();
                e[0] = -sum;
            }
            Some(leak(e))
        }
    };
    let interpolant = match sh.p_rows {
        0 => Interpolant::Hermite,
        n => {
            let n = if ok { s } else { n };
            let p: Vec<&'static [f64]> = (0..n)
                .map(|i| {
                    let mut row = take(1 + i % 3);
                    if ok {
                        let sum: f64 = row[1..].iter().sum();
                        row[0] = b[i] - sum;
                    }
                    leak(row)
                })
                .collect();
            Interpolant::Polynomial(Box::leak(p.into_boxed_slice()))
        }
    };
    let a: Vec<&'static [f64]> = rows.into_iter().map(leak).collect();
    Box::leak(Box::new(ButcherTableau {
        name: "random",
        source: "proptest",
        c: leak(c),
        a: Box::leak(a.into_boxed_slice()),
        b: leak(b),
        e,
        order: sh.order,
        error_order: sh.error_order,
        fsal: sh.fsal,
        interpolant,
    }))
}

/// Random tableau shapes never panic: construction gives the method or
/// `InvalidTableau`, exactly as `validate` says, and a run of a valid one
/// gives a finite state at `t_end` or a typed error. At least a tenth of
/// the cases must be valid and run, else the property would be vacuous.
#[test]
fn random_tableaux_give_a_method_or_a_typed_error() {
    use std::cell::Cell;
    let config = ProptestConfig {
        cases: 400,
        failure_persistence: None,
        ..ProptestConfig::default()
    };
    let mut runner = proptest::test_runner::TestRunner::new(config);
    let (cases, ran_fixed, ran_adaptive) = (Cell::new(0), Cell::new(0), Cell::new(0));
    let decay = |_t: f64, y: &[f64; 2], d: &mut [f64; 2]| {
        d[0] = -y[0];
        d[1] = y[0] - 0.5 * y[1];
    };
    runner
        .run(&shape(), |sh| {
            cases.set(cases.get() + 1);
            let tab = build(&sh);
            let valid = tab.validate();
            match FixedRk::new(tab, 0.05) {
                Ok(m) => {
                    prop_assert!(valid.is_ok());
                    ran_fixed.set(ran_fixed.get() + 1);
                    if let Ok(sol) = m.solve_steps(&decay, 0.0, &[1.0, 0.5], 1.0) {
                        prop_assert_eq!(*sol.t.last().unwrap(), 1.0);
                        prop_assert!(sol.y.iter().all(|y| y.iter().all(|v| v.is_finite())));
                    }
                    // dense output of whatever interpolant the tableau has
                    let _ = m.solve_uniform(&decay, 0.0, &[1.0, 0.5], 1.0, 30.0);
                }
                // (compared as text: a NaN coefficient is not equal to itself)
                Err(OdeError::InvalidTableau(e)) => {
                    prop_assert_eq!(format!("{:?}", Err::<(), _>(e)), format!("{:?}", valid))
                }
                Err(other) => prop_assert!(false, "unexpected {:?}", other),
            }
            match AdaptiveRk::new(tab).and_then(|m| m.with_max_steps(2000)) {
                Ok(m) => {
                    prop_assert!(valid.is_ok() && tab.e.is_some());
                    ran_adaptive.set(ran_adaptive.get() + 1);
                    if let Ok(sol) = m.solve_uniform(&decay, 0.0, &[1.0, 0.5], 1.0, 30.0) {
                        prop_assert!(sol.y.iter().all(|y| y.iter().all(|v| v.is_finite())));
                    }
                }
                Err(OdeError::InvalidTableau(_)) => {
                    prop_assert!(valid.is_err() || tab.e.is_none())
                }
                Err(other) => prop_assert!(false, "unexpected {:?}", other),
            }
            Ok(())
        })
        .unwrap();
    let (n, f, a) = (cases.get(), ran_fixed.get(), ran_adaptive.get());
    assert!(
        f * 10 >= n && a * 10 >= n,
        "{f} fixed and {a} adaptive runs of {n} cases"
    );
}
