//! Shared test harness: closed-form problems, a way to run any adaptive
//! method at a fixed step, and observed-order estimation.
// `System<Vec<f64>>` fixes the argument types to `&Vec<f64>`/`&mut Vec<f64>`
#![allow(clippy::ptr_arg)]
#![allow(dead_code)]

pub mod nonstiff;

use ode::{Control, DenseStep, Integrator};

/// A problem `y' = f(t, y)`, `y(t0) = y0`, with its closed-form solution.
pub struct Problem {
    /// Name for messages.
    pub name: &'static str,
    /// Right-hand side.
    pub f: fn(f64, &Vec<f64>, &mut Vec<f64>),
    /// Exact solution.
    pub exact: fn(f64) -> Vec<f64>,
    /// Initial time.
    pub t0: f64,
    /// End time.
    pub t_end: f64,
}

fn decay(_t: f64, y: &Vec<f64>, d: &mut Vec<f64>) {
    d[0] = -2.0 * y[0];
}
fn oscillator(_t: f64, y: &Vec<f64>, d: &mut Vec<f64>) {
    d[0] = y[1];
    d[1] = -y[0];
}
fn riccati(_t: f64, y: &Vec<f64>, d: &mut Vec<f64>) {
    d[0] = y[0] * y[0];
}

fn logistic(_t: f64, y: &Vec<f64>, d: &mut Vec<f64>) {
    d[0] = y[0] * (1.0 - y[0]);
}

/// The closed-form problems (references: elementary calculus).
/// * linear decay `y' = -2y`, `y = e^{-2t}` on `[0, 2]`;
/// * harmonic oscillator `x'' = -x`, `x = cos t`, `v = -sin t` on `[0, 6]`;
/// * Riccati `y' = y^2`, `y(0) = 1`, `y = 1/(1-t)` on `[0, 0.8]` (singular at 1);
/// * logistic `y' = y(1-y)`, `y(0) = 1/2`, `y = 1/(1+e^{-t})` on `[0, 10]`.
pub fn problems() -> Vec<Problem> {
    vec![
        Problem {
            name: "decay",
            f: decay,
            exact: |t| vec![(-2.0 * t).exp()],
            t0: 0.0,
            t_end: 2.0,
        },
        Problem {
            name: "oscillator",
            f: oscillator,
            exact: |t| vec![t.cos(), -t.sin()],
            t0: 0.0,
            t_end: 6.0,
        },
        Problem {
            name: "riccati",
            f: riccati,
            exact: |t| vec![1.0 / (1.0 - t)],
            t0: 0.0,
            t_end: 0.8,
        },
        Problem {
            name: "logistic",
            f: logistic,
            exact: |t| vec![1.0 / (1.0 + (-t).exp())],
            t0: 0.0,
            t_end: 10.0,
        },
    ]
}

fn kepler(_t: f64, y: &Vec<f64>, d: &mut Vec<f64>) {
    let r3 = (y[0] * y[0] + y[1] * y[1]).powf(1.5);
    d[0] = y[2];
    d[1] = y[3];
    d[2] = -y[0] / r3;
    d[3] = -y[1] / r3;
}

/// Eccentricity of [`kepler_orbit`].
const KEPLER_E: f64 = 0.5;

/// The Kepler orbit of eccentricity `e = 0.5` (semi-major axis 1, period
/// 2π) at time `t` from the pericentre: Kepler's equation `E - e sin E = t`
/// solved by Newton's method to round-off, then `x = cos E - e`,
/// `y = √(1-e²) sin E`, `ẋ = -sin E / (1 - e cos E)`,
/// `ẏ = √(1-e²) cos E / (1 - e cos E)` (HNW I Sec. I.16 and II.10).
fn kepler_exact(t: f64) -> Vec<f64> {
    let e = KEPLER_E;
    let mut big_e = t;
    for _ in 0..50 {
        let step = (big_e - e * big_e.sin() - t) / (1.0 - e * big_e.cos());
        big_e -= step;
        if step.abs() < 1e-16 {
            break;
        }
    }
    let (s, c) = big_e.sin_cos();
    let w = (1.0 - e * e).sqrt();
    let den = 1.0 - e * c;
    vec![c - e, w * s, -s / den, w * c / den]
}

/// A nonlinear system with a closed-form solution, for methods whose error
/// on the scalar and linear problems of [`problems`] is of higher order
/// than their order (Verner 6(5) is of order 7 on linear problems): the
/// Kepler orbit `x'' = -x/|x|^3` of eccentricity 0.5 over one period
/// `[0, 2π]`, from the pericentre (HNW I Sec. II.10).
pub fn kepler_orbit() -> Problem {
    Problem {
        name: "kepler",
        f: kepler,
        exact: kepler_exact,
        t0: 0.0,
        t_end: 2.0 * std::f64::consts::PI,
    }
}

/// Max-norm distance.
pub fn max_err(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// Runs `method` on `p` and returns (max error at the step ends, max error
/// of the dense output at the midpoint of every step). Maxima over the run
/// rather than the error at `t_end` alone, whose leading term can vanish at
/// a particular `t` and fake the order.
pub fn run_errors<I: Integrator>(method: &I, p: &Problem) -> (f64, f64) {
    let y0 = (p.exact)(p.t0);
    let mut dense_err = 0.0f64;
    let mut step_err = 0.0f64;
    let mut buf = y0.clone();
    let mut obs = |s: &DenseStep<'_, Vec<f64>>| {
        let tm = 0.5 * (s.t_prev() + s.t_new());
        s.eval(tm, &mut buf).unwrap();
        dense_err = dense_err.max(max_err(&buf, &(p.exact)(tm)));
        step_err = step_err.max(max_err(s.y_new(), &(p.exact)(s.t_new())));
        Control::Continue
    };
    method
        .integrate(&p.f, p.t0, &y0, p.t_end, &mut obs)
        .unwrap();
    (step_err, dense_err)
}

/// One step of size `h` from the exact value at `t0`: (local error at the
/// step end, local error of the dense output at the midpoint).
pub fn local_errors<I: Integrator>(method: &I, p: &Problem, h: f64) -> (f64, f64) {
    let y0 = (p.exact)(p.t0);
    let mut out = (f64::NAN, f64::NAN);
    let mut buf = y0.clone();
    let mut obs = |s: &DenseStep<'_, Vec<f64>>| {
        let tm = s.t_prev() + 0.5 * s.h();
        s.eval(tm, &mut buf).unwrap();
        out = (
            max_err(s.y_new(), &(p.exact)(s.t_new())),
            max_err(&buf, &(p.exact)(tm)),
        );
        Control::Stop
    };
    method
        .integrate(&p.f, p.t0, &y0, p.t0 + h, &mut obs)
        .unwrap();
    out
}

/// Observed order from errors at step sizes `h` and `h/2`.
pub fn order(e_h: f64, e_half: f64) -> f64 {
    (e_h / e_half).log2()
}

/// An adaptive method forced to a constant step `h`: first step `h`,
/// `h_max = h`, and tolerances so loose (rtol = atol = 1e3) that every step
/// is accepted.
#[macro_export]
macro_rules! at_fixed_step {
    ($method:expr, $h:expr) => {
        $method
            .with_h_init($h)
            .unwrap()
            .with_h_max($h)
            .unwrap()
            .with_rtol(1e3)
            .unwrap()
            .with_atol(1e3)
            .unwrap()
    };
}
