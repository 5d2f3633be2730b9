//! Behaviour through the public API: settings validation, time spans,
//! state types, uniform sampling, statistics, stopping and failures.
//! References: closed forms (exp, cos), counting formulas of the methods.
// `System<Vec<f64>>` fixes the argument types to `&Vec<f64>`/`&mut Vec<f64>`
#![allow(clippy::ptr_arg)]

use nalgebra::{DVector, SVector};
use ode::{
    Control, Controller, DenseStep, DormandPrince54, Integrator, IntegratorExt, OdeError, Rk4,
    Rk4StepDoubling,
};

fn decay(_t: f64, y: &Vec<f64>, d: &mut Vec<f64>) {
    d[0] = -y[0];
}

#[test]
fn invalid_settings_are_typed_errors_naming_the_value() {
    for h in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        match Rk4::new(h) {
            Err(OdeError::InvalidSetting {
                name: "h", value, ..
            }) => {
                assert!(value.is_nan() && h.is_nan() || value == h)
            }
            other => panic!("h = {h}: {other:?}"),
        }
    }
    let dp = DormandPrince54::new;
    assert!(matches!(
        dp().with_rtol(-1e-3),
        Err(OdeError::InvalidSetting { name: "rtol", .. })
    ));
    assert!(matches!(
        dp().with_atol(f64::NAN),
        Err(OdeError::InvalidSetting { name: "atol", .. })
    ));
    assert!(matches!(
        dp().with_h_init(0.0),
        Err(OdeError::InvalidSetting { name: "h_init", .. })
    ));
    assert!(matches!(
        dp().with_h_max(-1.0),
        Err(OdeError::InvalidSetting { name: "h_max", .. })
    ));
    assert!(matches!(
        dp().with_h_min(f64::INFINITY),
        Err(OdeError::InvalidSetting { name: "h_min", .. })
    ));
    assert!(matches!(
        dp().with_max_steps(0),
        Err(OdeError::InvalidSetting {
            name: "max_steps",
            ..
        })
    ));
    assert!(matches!(
        dp().with_atol_vec(vec![1e-6, -1.0]),
        Err(OdeError::InvalidSetting { name: "atol", value, .. }) if value == -1.0
    ));
    let bad = Controller::HairerPi {
        safety: 1.5,
        facmin: 0.2,
        facmax: 10.0,
        beta: 0.04,
    };
    assert!(matches!(
        dp().with_controller(bad),
        Err(OdeError::InvalidSetting { name: "safety", .. })
    ));
    // messages name the parameter and value
    let msg = dp().with_rtol(-2.0).unwrap_err().to_string();
    assert!(msg.contains("rtol") && msg.contains("-2"), "{msg}");
}

#[test]
fn spans_and_dimensions() {
    let y0 = vec![1.0];
    let dp = DormandPrince54::new();
    let err = dp.solve_steps(&decay, 1.0, &y0, 0.0).unwrap_err();
    assert!(matches!(err, OdeError::InvalidSpan { t0, t_end, .. } if t0 == 1.0 && t_end == 0.0));
    assert!(matches!(
        Rk4::new(0.1)
            .unwrap()
            .solve_steps(&decay, 0.0, &y0, f64::NAN),
        Err(OdeError::InvalidSpan { .. })
    ));
    // t_end == t0: Ok, no step; uniform sampling yields y0
    let sol = dp.solve_steps(&decay, 2.0, &y0, 2.0).unwrap();
    assert_eq!((sol.t, sol.stats.accepted), (vec![2.0], 0));
    let sol = dp.solve_uniform(&decay, 2.0, &y0, 2.0, 10.0).unwrap();
    assert_eq!((sol.t, sol.y), (vec![2.0], vec![y0.clone()]));
    // per-component tolerances of the wrong length
    let dp3 = DormandPrince54::new().with_rtol_vec(vec![1e-6; 3]).unwrap();
    assert!(matches!(
        dp3.solve_steps(&decay, 0.0, &y0, 1.0),
        Err(OdeError::DimensionMismatch {
            name: "rtol",
            expected: 1,
            found: 3
        })
    ));
    // rtol = atol = 0 for a component
    let zero = DormandPrince54::new()
        .with_rtol(0.0)
        .unwrap()
        .with_atol(0.0)
        .unwrap();
    assert!(matches!(
        zero.solve_steps(&decay, 0.0, &y0, 1.0),
        Err(OdeError::InvalidSetting { .. })
    ));
    // bad sample rate
    assert!(matches!(
        dp.solve_uniform(&decay, 0.0, &y0, 1.0, 0.0),
        Err(OdeError::InvalidSetting {
            name: "sample_rate_hz",
            ..
        })
    ));
    // dense eval into a buffer of the wrong length
    let mut seen = None;
    Rk4::new(0.5)
        .unwrap()
        .integrate(&decay, 0.0, &y0, 1.0, &mut |s: &DenseStep<'_, Vec<f64>>| {
            seen = Some(s.eval(0.1, &mut [0.0, 0.0]));
            Control::Stop
        })
        .unwrap();
    assert!(matches!(
        seen,
        Some(Err(OdeError::DimensionMismatch {
            name: "out",
            expected: 1,
            found: 2
        }))
    ));
}

/// The same oscillator through every supported state type gives the same
/// answer (reference: x = cos t).
#[test]
fn generic_over_state_types() {
    let solver = DormandPrince54::new()
        .with_rtol(1e-10)
        .unwrap()
        .with_atol(1e-12)
        .unwrap();
    let arr = solver
        .solve_steps(
            &|_t: f64, y: &[f64; 2], d: &mut [f64; 2]| *d = [y[1], -y[0]],
            0.0,
            &[1.0, 0.0],
            3.0,
        )
        .unwrap();
    let sv = solver
        .solve_steps(
            &|_t: f64, y: &SVector<f64, 2>, d: &mut SVector<f64, 2>| {
                *d = SVector::from([y[1], -y[0]])
            },
            0.0,
            &SVector::from([1.0, 0.0]),
            3.0,
        )
        .unwrap();
    let dv = solver
        .solve_steps(
            &|_t: f64, y: &DVector<f64>, d: &mut DVector<f64>| {
                d[0] = y[1];
                d[1] = -y[0];
            },
            0.0,
            &DVector::from_vec(vec![1.0, 0.0]),
            3.0,
        )
        .unwrap();
    let x_end = [
        arr.y.last().unwrap()[0],
        sv.y.last().unwrap()[0],
        dv.y.last().unwrap()[0],
    ];
    for x in x_end {
        assert!((x - 3f64.cos()).abs() < 1e-9);
        assert_eq!(x, x_end[0]);
    }
    assert_eq!(arr.stats, sv.stats);
    assert_eq!(arr.stats, dv.stats);
}

/// Uniform sampling: grid t0 + k/fs including t_end, values from the dense
/// output (reference e^{-t}); the grid does not depend on the steps.
#[test]
fn uniform_sampling_grid_and_accuracy() {
    let y0 = vec![1.0];
    let fs = 1000.0;
    let sol = DormandPrince54::new()
        .solve_uniform(&decay, 0.5, &y0, 2.5, fs)
        .unwrap();
    assert_eq!(sol.t.len(), 2001);
    for (k, (&t, y)) in sol.t.iter().zip(&sol.y).enumerate() {
        assert!((t - (0.5 + k as f64 / fs)).abs() < 1e-12);
        assert!((y[0] - (-(t - 0.5f64)).exp()).abs() < 1e-6, "t = {t}");
    }
    assert_eq!(*sol.t.last().unwrap(), 2.5);
    assert!(
        sol.stats.accepted < 100,
        "adaptive run: {} steps for 2001 samples",
        sol.stats.accepted
    );
    // a span that is not a multiple of the period: last sample <= t_end
    let sol = Rk4::new(0.01)
        .unwrap()
        .solve_uniform(&decay, 0.0, &y0, 1.00049, fs)
        .unwrap();
    assert_eq!(sol.t.len(), 1001);
    // streaming version sees the same samples
    let mut n = 0;
    Rk4::new(0.01)
        .unwrap()
        .sample_uniform(&decay, 0.0, &y0, 1.00049, fs, |t, y| {
            assert_eq!(t, sol.t[n]);
            assert_eq!(y[0], sol.y[n][0]);
            n += 1;
        })
        .unwrap();
    assert_eq!(n, 1001);
}

/// Counting: RK4 takes ceil(span/h) steps, 4 evaluations each plus f(t0);
/// DP5 (FSAL) 6 per attempted step plus f(t0) and the starting-step Euler
/// evaluation (Hairer's DOPRI5 count); step doubling 11 per attempt.
#[test]
fn statistics_count_steps_and_evaluations() {
    let y0 = vec![1.0];
    let s = Rk4::new(0.3)
        .unwrap()
        .solve_steps(&decay, 0.0, &y0, 1.0)
        .unwrap();
    assert_eq!(s.stats.accepted, 4);
    assert_eq!(s.stats.rhs_evals, 17);
    // steps at t0 + i h (no accumulation), the last one exactly t_end
    let want = [0.0, 0.3, 2.0 * 0.3, 3.0 * 0.3, 1.0];
    assert_eq!(s.t, want);
    assert!((s.stats.h_min_taken - 0.1).abs() < 1e-12 && s.stats.h_max_taken == 0.3);
    // exact multiple: no sliver step
    let s = Rk4::new(0.1)
        .unwrap()
        .solve_steps(&decay, 0.0, &y0, 1.0)
        .unwrap();
    assert_eq!(s.stats.accepted, 10);
    assert_eq!(*s.t.last().unwrap(), 1.0);
    let s = DormandPrince54::new()
        .solve_steps(&decay, 0.0, &y0, 10.0)
        .unwrap()
        .stats;
    assert_eq!(s.rhs_evals, 2 + 6 * (s.accepted + s.rejected));
    let s = Rk4StepDoubling::new()
        .with_h_init(0.1)
        .unwrap()
        .solve_steps(&decay, 0.0, &y0, 10.0)
        .unwrap()
        .stats;
    assert_eq!(s.rhs_evals, 1 + 11 * (s.accepted + s.rejected));
    assert!(s.accepted > 0 && s.t_final == 10.0);
}

#[test]
fn observer_can_stop_the_run() {
    let mut calls = 0;
    let stats = Rk4::new(0.1)
        .unwrap()
        .integrate(&decay, 0.0, &vec![1.0], 1.0, &mut |s: &DenseStep<
            '_,
            Vec<f64>,
        >| {
            calls += 1;
            if s.t_new() >= 0.45 {
                Control::Stop
            } else {
                Control::Continue
            }
        })
        .unwrap();
    assert_eq!(calls, 5);
    assert_eq!(stats.accepted, 5);
    assert!((stats.t_final - 0.5).abs() < 1e-15);
}

/// y' = y^2, y(0) = 1 blows up at t = 1 (y = 1/(1-t)).
#[test]
fn failures_are_typed_errors_naming_t() {
    let blow = |_t: f64, y: &[f64; 1], d: &mut [f64; 1]| d[0] = y[0] * y[0];
    match DormandPrince54::new().solve_steps(&blow, 0.0, &[1.0], 2.0) {
        Err(OdeError::StepSizeUnderflow { t, .. }) | Err(OdeError::NonFiniteState { t }) => {
            assert!((t - 1.0).abs() < 1e-2, "stopped at {t}")
        }
        other => panic!("{other:?}"),
    }
    match Rk4::new(0.1).unwrap().solve_steps(&blow, 0.0, &[1.0], 2.0) {
        Err(OdeError::NonFiniteState { t }) => assert!(t > 1.0 && t <= 2.0, "t = {t}"),
        other => panic!("{other:?}"),
    }
    // a right-hand side that returns NaN from t = 0.5 on
    let nan = |t: f64, _y: &[f64; 1], d: &mut [f64; 1]| d[0] = if t > 0.5 { f64::NAN } else { 1.0 };
    match DormandPrince54::new().solve_steps(&nan, 0.0, &[0.0], 1.0) {
        Err(OdeError::NonFiniteState { t }) => assert!((t - 0.5).abs() < 1e-6, "t = {t}"),
        other => panic!("{other:?}"),
    }
    assert!(matches!(
        DormandPrince54::new().solve_steps(&decay, 0.0, &vec![f64::NAN], 1.0),
        Err(OdeError::NonFiniteState { t }) if t == 0.0
    ));
    assert!(matches!(
        DormandPrince54::new()
            .with_max_steps(5)
            .unwrap()
            .solve_steps(&decay, 0.0, &vec![1.0], 100.0),
        Err(OdeError::MaxStepsReached { steps: 5, .. })
    ));
    assert!(matches!(
        DormandPrince54::new()
            .with_rtol(1e-12)
            .unwrap()
            .with_h_min(0.5)
            .unwrap()
            .solve_steps(&decay, 0.0, &vec![1.0], 100.0),
        Err(OdeError::StepSizeUnderflow { t, .. }) if t == 0.0
    ));
}

#[test]
fn h_max_bounds_every_step() {
    let s = DormandPrince54::new()
        .with_h_max(0.01)
        .unwrap()
        .solve_steps(&decay, 0.0, &vec![1.0], 1.0)
        .unwrap();
    assert!(s.t.windows(2).all(|w| w[1] - w[0] <= 0.01 * (1.0 + 1e-12)));
    assert!(s.stats.accepted >= 100);
    // a span that is not a multiple of h_max: the last step is not stretched beyond it
    let s = DormandPrince54::new()
        .with_h_max(0.01)
        .unwrap()
        .solve_steps(&decay, 0.0, &vec![1.0], 1.005)
        .unwrap();
    assert!(s.t.windows(2).all(|w| w[1] - w[0] <= 0.01 * (1.0 + 1e-12)));
    assert_eq!(*s.t.last().unwrap(), 1.005);
}

/// A state that counts its clones (the only way the engine obtains storage).
#[derive(Debug)]
struct Counted(Vec<f64>);
static CLONES: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
impl Clone for Counted {
    fn clone(&self) -> Self {
        CLONES.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
        Counted(self.0.clone())
    }
}
impl ode::State for Counted {
    fn as_slice(&self) -> &[f64] {
        &self.0
    }
    fn as_mut_slice(&mut self) -> &mut [f64] {
        &mut self.0
    }
}

/// Work vectors are cloned from y0 once per run: the number of clones does
/// not grow with the number of steps (no allocation inside a step).
#[test]
fn storage_is_built_once_per_run() {
    let f = |_t: f64, y: &Counted, d: &mut Counted| {
        d.0[0] = y.0[1];
        d.0[1] = -y.0[0];
    };
    let clones = |run: &dyn Fn() -> ode::Stats| {
        let before = CLONES.load(std::sync::atomic::Ordering::SeqCst);
        let stats = run();
        (
            CLONES.load(std::sync::atomic::Ordering::SeqCst) - before,
            stats.accepted,
        )
    };
    let y0 = Counted(vec![1.0, 0.0]);
    let noop = |_: &DenseStep<'_, Counted>| Control::Continue;
    let rk4 = |t_end: f64| {
        Rk4::new(0.01)
            .unwrap()
            .integrate(&f, 0.0, &y0, t_end, &mut { noop })
            .unwrap()
    };
    let dp = |t_end: f64| {
        DormandPrince54::new()
            .integrate(&f, 0.0, &y0, t_end, &mut { noop })
            .unwrap()
    };
    let sd = |t_end: f64| {
        Rk4StepDoubling::new()
            .integrate(&f, 0.0, &y0, t_end, &mut { noop })
            .unwrap()
    };
    for (name, run) in [
        ("rk4", &rk4 as &dyn Fn(f64) -> ode::Stats),
        ("dp5", &dp),
        ("doubling", &sd),
    ] {
        let (c_short, n_short) = clones(&|| run(0.1));
        let (c_long, n_long) = clones(&|| run(50.0));
        assert!(n_long > 10 * n_short, "{name}: {n_short} vs {n_long} steps");
        assert_eq!(
            c_short, c_long,
            "{name}: clones grow with the number of steps"
        );
    }
}
