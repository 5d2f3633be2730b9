//! Hairer's DOP853 (`DormandPrince853`, tableau `DOP853`): its order and
//! that of its dense output against closed-form solutions, its step counts
//! and end errors on the Arenstorf orbit against SciPy's `DOP853` (a
//! transcription of Hairer's `dop853.f`: "the algorithmic core and
//! coefficients are the same", its docstring), and its settings.
//!
//! Reference data: `tests/data/scipy_dop853.csv`, written by
//! `tests/data/make_reference.py` with SciPy 1.17.1 (`solve_ivp(method =
//! "DOP853")`, rtol = atol = 1e-4 .. 1e-12, the Arenstorf orbit of
//! HNW I Sec. II.0 over one period; the exact end state is `y0`).
// `System<Vec<f64>>` fixes the argument types to `&Vec<f64>`/`&mut Vec<f64>`
#![allow(clippy::ptr_arg)]

mod common;

use common::nonstiff::{arenstorf, system, T_ARENSTORF, Y0_ARENSTORF};
use common::{kepler_orbit, local_errors, max_err, problems, run_errors};
use ode::tableau::{ButcherTableau, ExtraStages, Interpolant, DOP853, DOP853_DENSE, MAX_STAGES};
use ode::{
    Control, Controller, DenseStep, DormandPrince853, FixedRk, Integrator, IntegratorExt, OdeError,
    Stats, TableauError,
};

/// Least-squares slope of `ln e` against `ln h`.
fn slope(points: &[(f64, f64)]) -> f64 {
    let n = points.len() as f64;
    let (xs, ys): (Vec<f64>, Vec<f64>) = points.iter().map(|(h, e)| (h.ln(), e.ln())).unzip();
    let (mx, my) = (xs.iter().sum::<f64>() / n, ys.iter().sum::<f64>() / n);
    let sxy: f64 = xs.iter().zip(&ys).map(|(x, y)| (x - mx) * (y - my)).sum();
    let sxx: f64 = xs.iter().map(|x| (x - mx) * (x - mx)).sum();
    sxy / sxx
}

/// The problems of `common` by name.
fn problem(name: &str) -> common::Problem {
    problems()
        .into_iter()
        .chain([kepler_orbit()])
        .find(|p| p.name == name)
        .unwrap()
}

/// Convergence at order 8 over a range of fixed steps: the least-squares
/// slope of the maximum error at the step ends over the run (against the
/// closed form) against `h` is within 0.3 of 8, on the decay, the
/// oscillator and the (nonlinear) Riccati problem. Each range of step
/// counts ends at errors of about 1e-12, above round-off. Left out: the
/// logistic problem (started at its inflection point with a symmetric
/// solution, observed 9.3) and the Kepler orbit of eccentricity 0.5, whose
/// pericentre passage is not in the asymptotic regime above round-off
/// (local slopes 7.3, 7.6, 8.3 from 90 to 256 steps per period).
#[test]
fn fixed_steps_converge_at_order_8() {
    let cases: [(&str, &[f64]); 3] = [
        ("decay", &[4.0, 6.0, 8.0, 11.0, 16.0]),
        ("oscillator", &[4.0, 6.0, 8.0, 11.0, 16.0, 22.0]),
        ("riccati", &[11.0, 16.0, 22.0, 32.0, 45.0]),
    ];
    for (name, ns) in cases {
        let p = problem(name);
        let points: Vec<(f64, f64)> = ns
            .iter()
            .map(|n| {
                let h = (p.t_end - p.t0) / n;
                (h, run_errors(&FixedRk::new(&DOP853, h).unwrap(), &p).0)
            })
            .collect();
        let k = slope(&points);
        println!("{name}: slope {k:.3}, errors {points:?}");
        assert!((k - 8.0).abs() < 0.3, "{name}: observed order {k:.3}");
    }
}

/// The dense output is of order 7 (HNW I Chap. II; `dop853.f`): one step
/// of size `h` from exact data, its value at the midpoint against the
/// closed form, has a local error `O(h^8)`; the least-squares slope over a
/// range of `h` is within 0.3 of 8. (The step's own local error is
/// `O(h^9)`.) The ranges end above round-off (1e-13); the logistic problem
/// starts at its inflection point, where the leading terms vanish, and the
/// Kepler orbit's pericentre is not asymptotic above round-off (observed
/// 8.6), so both are left out.
#[test]
fn dense_output_is_of_order_7() {
    let cases: [(&str, &[f64]); 3] = [
        ("decay", &[0.56, 0.4, 0.28, 0.2, 0.14, 0.1]),
        ("oscillator", &[0.8, 0.56, 0.4, 0.28, 0.2]),
        ("riccati", &[0.14, 0.1, 0.07, 0.05]),
    ];
    for (name, hs) in cases {
        let p = problem(name);
        let points: Vec<(f64, f64)> = hs
            .iter()
            .map(|&h| (h, local_errors(&FixedRk::new(&DOP853, h).unwrap(), &p, h).1))
            .collect();
        let k = slope(&points);
        println!("{name}: dense slope {k:.3}, errors {points:?}");
        assert!(
            (k - 8.0).abs() < 0.3,
            "{name} dense: local order {:.3}",
            k - 1.0
        );
    }
}

/// The dense output of an adaptive run costs 3 extra evaluations in each
/// step where it is used (the first `eval` of the step; a second one is
/// free) and none otherwise, and it follows the Kepler orbit to the
/// accuracy of the step ends.
#[test]
fn dense_output_costs_three_evaluations_per_used_step() {
    let p = kepler_orbit();
    let y0 = (p.exact)(p.t0);
    let m = DormandPrince853::new()
        .with_rtol(1e-10)
        .unwrap()
        .with_atol(1e-10)
        .unwrap();
    let ends = m.solve_steps(&p.f, p.t0, &y0, p.t_end).unwrap().stats;
    let (mut worst, mut buf) = (0.0f64, y0.clone());
    let mut obs = |s: &DenseStep<'_, Vec<f64>>| {
        for theta in [0.3, 0.7] {
            let t = s.t_prev() + theta * s.h();
            s.eval(t, &mut buf).unwrap();
            worst = worst.max(max_err(&buf, &(p.exact)(t)));
        }
        Control::Continue
    };
    let dense = m.integrate(&p.f, p.t0, &y0, p.t_end, &mut obs).unwrap();
    assert_eq!(dense.accepted, ends.accepted);
    assert_eq!(dense.rhs_evals, ends.rhs_evals + 3 * ends.accepted);
    // without dense output: 2 + 12 per attempted step (FSAL)
    assert_eq!(ends.rhs_evals, 2 + 12 * (ends.accepted + ends.rejected));
    println!("dense error {worst:e}");
    assert!(worst < 1e-8, "dense error {worst:e}");
}

struct Reference {
    tol: f64,
    nfev: usize,
    accepted: usize,
    end: [f64; 4],
}

fn references() -> Vec<Reference> {
    include_str!("data/scipy_dop853.csv")
        .lines()
        .filter(|l| !l.starts_with('#'))
        .skip(1)
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            let num = |i: usize| f[i].parse::<f64>().unwrap();
            Reference {
                tol: num(0),
                nfev: f[1].parse().unwrap(),
                accepted: f[2].parse().unwrap(),
                end: [num(3), num(4), num(5), num(6)],
            }
        })
        .collect()
}

fn arenstorf_run(tol: f64, controller: Controller) -> ([f64; 4], Stats) {
    let m = DormandPrince853::new()
        .with_rtol(tol)
        .and_then(|m| m.with_atol(tol))
        .and_then(|m| m.with_controller(controller))
        .unwrap();
    let mut end = Y0_ARENSTORF;
    let stats = m
        .integrate(
            &system(arenstorf),
            0.0,
            &Y0_ARENSTORF,
            T_ARENSTORF,
            &mut |s: &DenseStep<'_, [f64; 4]>| {
                end = *s.y_new();
                Control::Continue
            },
        )
        .unwrap();
    (end, stats)
}

/// With SciPy's step-size logic (`Controller::ScipyRk45`: the same for
/// SciPy's `RK45` and `DOP853`) the evaluation and step counts equal SciPy's
/// at every tolerance from 1e-4 to 1e-12 (4286 evaluations at 1e-12), and
/// the end states agree to a tenth of the end error itself (the same
/// steps; the rounding of the stage sums differs and grows along the
/// orbit, to 1.3 % of the error at 1e-12).
#[test]
fn scipy_controller_takes_scipys_steps() {
    let refs = references();
    assert_eq!(refs.len(), 9);
    for r in &refs {
        let (end, s) = arenstorf_run(r.tol, Controller::ScipyRk45);
        assert_eq!(
            (s.rhs_evals, s.accepted),
            (r.nfev, r.accepted),
            "tol {:e}",
            r.tol
        );
        let err = max_err(&r.end, &Y0_ARENSTORF);
        assert!(max_err(&end, &r.end) < 0.1 * err, "tol {:e}", r.tol);
    }
}

/// With its own default controller (that of `dop853.f`) the evaluation
/// counts are within 5 % of SciPy's `DOP853` at every tolerance, since it
/// is the same method.
#[test]
fn default_controller_evaluations_within_5_percent_of_scipy() {
    for r in references() {
        let (_, s) = arenstorf_run(r.tol, Controller::HAIRER_DOP853);
        let dev = (s.rhs_evals as f64 / r.nfev as f64 - 1.0).abs();
        println!("tol {:e}: {} evals, SciPy {}", r.tol, s.rhs_evals, r.nfev);
        assert!(
            dev <= 0.05,
            "tol {:e}: {} vs SciPy {}",
            r.tol,
            s.rhs_evals,
            r.nfev
        );
        assert_eq!(
            DormandPrince853::new().settings().controller,
            Controller::HAIRER_DOP853
        );
    }
}

/// The return error of the Arenstorf orbit after one period at rtol =
/// atol = 1e-10 (the exact end state is `y0`) is at most that of SciPy's
/// `DOP853` (the transcription of `dop853.f`) at the same tolerance,
/// 1.28e-6 in max norm, and it is not below round-off (it is the method's
/// error, not a lucky cancellation).
#[test]
fn arenstorf_return_error_at_1e_10() {
    let r = references().into_iter().find(|r| r.tol == 1e-10).unwrap();
    let bound = max_err(&r.end, &Y0_ARENSTORF);
    assert!(bound < 2e-6 && bound > 1e-7, "SciPy's error {bound:e}");
    let (end, _) = arenstorf_run(1e-10, Controller::HAIRER_DOP853);
    let err = max_err(&end, &Y0_ARENSTORF);
    println!("return error {err:e}, SciPy's {bound:e}");
    assert!(
        err <= bound && err > 1e-9,
        "return error {err:e}, bound {bound:e}"
    );
}

/// Every bad setting of the method is a typed error naming the parameter
/// and the value, and so is every defect of an extended interpolant.
#[test]
fn bad_settings_and_tableaux_are_typed_errors() {
    let m = DormandPrince853::new;
    let named = |r: Result<DormandPrince853, OdeError>, want: &str, v: f64| match r {
        Err(OdeError::InvalidSetting { name, value, .. }) => {
            assert_eq!(name, want);
            assert!(
                value == v || value.is_nan() && v.is_nan(),
                "{name} = {value}"
            );
        }
        other => panic!("{want}: {other:?}"),
    };
    named(m().with_rtol(-1e-3), "rtol", -1e-3);
    named(m().with_rtol(f64::NAN), "rtol", f64::NAN);
    named(m().with_atol(f64::INFINITY), "atol", f64::INFINITY);
    named(m().with_atol_vec(vec![1e-6, -2.0]), "atol", -2.0);
    named(m().with_rtol_vec(vec![f64::NAN]), "rtol", f64::NAN);
    named(m().with_h_init(0.0), "h_init", 0.0);
    named(m().with_h_max(-1.0), "h_max", -1.0);
    named(m().with_h_min(f64::INFINITY), "h_min", f64::INFINITY);
    for (c, name, v) in [
        (
            Controller::HairerPi {
                safety: 0.0,
                facmin: 0.333,
                facmax: 6.0,
                beta: 0.0,
            },
            "safety",
            0.0,
        ),
        (
            Controller::HairerPi {
                safety: 0.9,
                facmin: 1.5,
                facmax: 6.0,
                beta: 0.0,
            },
            "facmin",
            1.5,
        ),
        (
            Controller::HairerPi {
                safety: 0.9,
                facmin: 0.333,
                facmax: 0.5,
                beta: 0.0,
            },
            "facmax",
            0.5,
        ),
        (
            Controller::HairerPi {
                safety: 0.9,
                facmin: 0.333,
                facmax: 6.0,
                beta: -0.1,
            },
            "beta",
            -0.1,
        ),
    ] {
        named(m().with_controller(c), name, v);
    }
    assert!(matches!(
        m().with_max_steps(0),
        Err(OdeError::InvalidSetting {
            name: "max_steps",
            ..
        })
    ));
    // per-component tolerances of the wrong length, a backward span
    let short = m().with_rtol_vec(vec![1e-6; 3]).unwrap();
    assert!(matches!(
        short.solve_steps(&system(arenstorf), 0.0, &Y0_ARENSTORF, 1.0),
        Err(OdeError::DimensionMismatch {
            name: "rtol",
            expected: 4,
            found: 3
        })
    ));
    assert!(matches!(
        m().solve_steps(&system(arenstorf), 1.0, &Y0_ARENSTORF, 0.0),
        Err(OdeError::InvalidSpan { .. })
    ));
    // defects of an extended interpolant
    let with = |x: ExtraStages| -> TableauError {
        let t: &'static ButcherTableau = Box::leak(Box::new(ButcherTableau {
            interpolant: Interpolant::Extended(Box::leak(Box::new(x))),
            ..DOP853
        }));
        match FixedRk::new(t, 0.1) {
            Err(OdeError::InvalidTableau(e)) => e,
            other => panic!("{other:?}"),
        }
    };
    let short_row: &'static [&'static [f64]] =
        Box::leak(vec![DOP853_DENSE.a[0], DOP853_DENSE.a[1], &[0.0][..]].into_boxed_slice());
    assert!(matches!(
        with(ExtraStages {
            a: short_row,
            ..DOP853_DENSE
        }),
        TableauError::Length {
            field: "interpolant.a",
            row: Some(2),
            expected: 15,
            found: 1
        }
    ));
    assert!(matches!(
        with(ExtraStages {
            c: &[0.1, 0.2, 0.5],
            ..DOP853_DENSE
        }),
        TableauError::Condition {
            field: "interpolant.c",
            index: Some(2),
            ..
        }
    ));
    assert!(matches!(
        with(ExtraStages {
            c: &[0.1, f64::NAN, 0.5],
            ..DOP853_DENSE
        }),
        TableauError::NonFinite {
            field: "interpolant.c",
            index: Some(1),
            ..
        }
    ));
    assert!(matches!(
        with(ExtraStages {
            p: &DOP853_DENSE.p[..13],
            ..DOP853_DENSE
        }),
        TableauError::Length {
            field: "interpolant",
            expected: 16,
            found: 13,
            ..
        }
    ));
    let four: &'static [f64] = &[0.1, 0.2, 0.3, 0.4];
    assert!(matches!(
        with(ExtraStages {
            c: four,
            ..DOP853_DENSE
        }),
        TableauError::Stages {
            stages: 17,
            max: MAX_STAGES
        }
    ));
}
