//! The single explicit Runge-Kutta engine: stage evaluation from tableau
//! data, the error norm, the step-size controllers and the two drivers
//! (fixed step and adaptive). Work vectors are cloned from `y0` once per run.

use crate::dense::{Control, DenseStep, Observer};
use crate::error::{check_span, OdeError};
use crate::methods::Stats;
use crate::settings::{AdaptiveSettings, Controller};
use crate::tableau::{ButcherTableau, Interpolant, RK4};
use crate::{State, System};

/// What an adaptive step is made of.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Scheme {
    /// An embedded pair given by its tableau.
    Embedded(&'static ButcherTableau),
    /// RK4 with step doubling and Richardson extrapolation.
    StepDoubling,
}

impl Scheme {
    /// Number of stage buffers, excluding the `f_new` slot.
    fn stages(&self) -> usize {
        match self {
            Scheme::Embedded(t) => t.stages(),
            Scheme::StepDoubling => 8,
        }
    }
    fn fsal(&self) -> bool {
        matches!(self, Scheme::Embedded(t) if t.fsal)
    }
    /// Index of the buffer holding `f(t_new, y_new)` after an accepted step.
    fn f_new_index(&self) -> usize {
        if self.fsal() {
            self.stages() - 1
        } else {
            self.stages()
        }
    }
    fn error_order(&self) -> u32 {
        match self {
            Scheme::Embedded(t) => t.error_order,
            Scheme::StepDoubling => RK4.order,
        }
    }
    fn interpolant(&self) -> Interpolant {
        match self {
            Scheme::Embedded(t) => t.interpolant,
            Scheme::StepDoubling => Interpolant::Hermite,
        }
    }
}

/// Largest number of stages of a tableau in this crate.
pub(crate) const MAX_STAGES: usize = 8;

/// The nonzero terms of a combination `h Σ_j w_j k_j`: coefficients
/// `c_l = h w_j` and the stage slices, each cut to the state length `n`.
/// The first `m` entries are used.
struct Terms<'a> {
    m: usize,
    c: [f64; MAX_STAGES],
    k: [&'a [f64]; MAX_STAGES],
}

impl<'a> Terms<'a> {
    /// Zero weights are skipped. With a constant tableau (every method's
    /// `integrate` inlines the engine) `m` and the coefficients fold to
    /// constants.
    #[inline(always)]
    fn new<S: State>(h: f64, w: &[f64], k: &'a [S], n: usize) -> Self {
        let mut t = Terms {
            m: 0,
            c: [0.0; MAX_STAGES],
            k: [&[]; MAX_STAGES],
        };
        // `k` cut to the weight count (a constant for a tableau), also where
        // it is the whole, run-time-length stage list
        for (&wj, kj) in w.iter().zip(&k[..w.len()]) {
            if wj != 0.0 && t.m < MAX_STAGES {
                t.c[t.m] = h * wj;
                t.k[t.m] = &kj.as_slice()[..n];
                t.m += 1;
            }
        }
        t
    }

    /// The first `M` terms as fixed-size arrays of slices of length exactly
    /// `n`, which lets the compiler drop the bounds checks in the component
    /// loops and vectorise them.
    #[inline(always)]
    fn fixed<const M: usize>(&self, n: usize) -> ([f64; M], [&'a [f64]; M]) {
        let mut c = [0.0; M];
        let mut k: [&[f64]; M] = [&[]; M];
        for l in 0..M {
            c[l] = self.c[l];
            k[l] = &self.k[l][..n];
        }
        (c, k)
    }
}

/// `acc + Σ_{l<M} c_l k_l[i]`, summed in stage order.
#[inline(always)]
fn term_sum<const M: usize>(mut acc: f64, c: &[f64; M], k: &[&[f64]; M], i: usize) -> f64 {
    for l in 0..M {
        acc += c[l] * k[l][i];
    }
    acc
}

/// Calls `f::<M>(args..)` with `M` the run-time term count `m` (a constant
/// after inlining for a constant tableau, so the match folds away).
macro_rules! with_term_count {
    ($m:expr, $f:ident($($arg:expr),*)) => {
        match $m {
            0 => $f::<0>($($arg),*),
            1 => $f::<1>($($arg),*),
            2 => $f::<2>($($arg),*),
            3 => $f::<3>($($arg),*),
            4 => $f::<4>($($arg),*),
            5 => $f::<5>($($arg),*),
            6 => $f::<6>($($arg),*),
            7 => $f::<7>($($arg),*),
            _ => $f::<MAX_STAGES>($($arg),*),
        }
    };
}

/// `out = base + h Σ_j w_j k_j`, zero weights skipped, in a single pass
/// over the components (each element's sum is formed in registers).
#[inline(always)]
pub(crate) fn combine<S: State>(out: &mut [f64], base: &[f64], h: f64, w: &[f64], k: &[S]) {
    let terms = Terms::new(h, w, k, out.len());
    with_term_count!(terms.m, combine_n(out, base, &terms));
}

/// [`combine`] with `M` terms known at compile time.
#[inline(always)]
fn combine_n<const M: usize>(out: &mut [f64], base: &[f64], terms: &Terms<'_>) {
    let n = out.len();
    let (c, k) = terms.fixed::<M>(n);
    for (i, (o, &bi)) in out.iter_mut().zip(&base[..n]).enumerate() {
        *o = term_sum(bi, &c, &k, i);
    }
}

/// One stage `i` of `tab` (see [`rk_stages`]); nothing for `i >= s`.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn rk_stage<S: State, Sys: System<S>>(
    i: usize,
    tab: &ButcherTableau,
    sys: &Sys,
    t: f64,
    y: &S,
    h: f64,
    k: &mut [S],
    y_out: &mut S,
    y_stage: &mut S,
) {
    let s = tab.stages();
    if i >= s {
        return;
    }
    let (done, rest) = k.split_at_mut(i);
    let arg: &mut S = if tab.fsal && i == s - 1 {
        y_out
    } else {
        y_stage
    };
    combine(arg.as_mut_slice(), y.as_slice(), h, tab.a[i], done);
    sys.rhs(t + tab.c[i] * h, arg, &mut rest[0]);
}

/// Stages `1..s` of one step of `tab` from `(t, y)` with `k[0] = f(t, y)`
/// given; writes the propagated solution into `y_out`. For FSAL tableaux the
/// last stage is `f(t + h, y_out)`. Returns the number of evaluations.
///
/// The stage loop is unrolled by hand (literal stage indices): with a
/// constant tableau every row's weights are then constants, zero weights
/// vanish and each combination is a fixed-length loop.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn rk_stages<S: State, Sys: System<S>>(
    tab: &ButcherTableau,
    sys: &Sys,
    t: f64,
    y: &S,
    h: f64,
    k: &mut [S],
    y_out: &mut S,
    y_stage: &mut S,
) -> usize {
    let s = tab.stages();
    debug_assert!(s <= MAX_STAGES);
    rk_stage(1, tab, sys, t, y, h, k, y_out, y_stage);
    rk_stage(2, tab, sys, t, y, h, k, y_out, y_stage);
    rk_stage(3, tab, sys, t, y, h, k, y_out, y_stage);
    rk_stage(4, tab, sys, t, y, h, k, y_out, y_stage);
    rk_stage(5, tab, sys, t, y, h, k, y_out, y_stage);
    rk_stage(6, tab, sys, t, y, h, k, y_out, y_stage);
    rk_stage(7, tab, sys, t, y, h, k, y_out, y_stage);
    if !tab.fsal {
        combine(y_out.as_mut_slice(), y.as_slice(), h, tab.b, k);
    }
    s - 1
}

/// All components finite, branch-free: `x * 0` is 0 for finite `x` and NaN
/// for NaN and ±inf; four independent sums keep the dependency chain short.
fn all_finite(v: &[f64]) -> bool {
    let mut acc = [0.0f64; 4];
    let mut chunks = v.chunks_exact(4);
    for c in &mut chunks {
        for j in 0..4 {
            acc[j] += c[j] * 0.0;
        }
    }
    for x in chunks.remainder() {
        acc[0] += x * 0.0;
    }
    (acc[0] + acc[1]) + (acc[2] + acc[3]) == 0.0
}

fn check_finite<S: State>(v: &S, t: f64) -> Result<(), OdeError> {
    if all_finite(v.as_slice()) {
        Ok(())
    } else {
        Err(OdeError::NonFiniteState { t })
    }
}

/// Distance from `|t|` to the next larger double (SciPy's `nextafter` spacing).
fn ulp(t: f64) -> f64 {
    let a = t.abs();
    f64::from_bits(a.to_bits() + 1) - a
}

/// Per-run tolerance data and the Hairer error norm.
struct Tol {
    rtol: Vec<f64>,
    atol: Vec<f64>,
}

impl Tol {
    /// RMS of `e_i / (atol_i + rtol_i max(|y_i|, |y_new_i|))` (Hairer's
    /// norm) of the error `e = h Σ_j w_j k_j`, formed component by component
    /// in the same pass (never stored); `None` if it or `y_new` is not finite.
    #[inline(always)]
    fn norm<S: State>(&self, h: f64, w: &[f64], k: &[S], y: &[f64], yn: &[f64]) -> Option<f64> {
        let terms = Terms::new(h, w, k, y.len());
        with_term_count!(terms.m, norm_n(self, &terms, y, yn))
    }

    /// RMS of `v_i / (atol_i + rtol_i |y_i|)` (initial-step norm).
    fn start_norm(&self, v: impl Iterator<Item = f64>, y: &[f64]) -> f64 {
        let n = y.len();
        let s: f64 = v
            .zip(y)
            .enumerate()
            .map(|(i, (vi, yi))| {
                let r = vi / (self.atol[i] + self.rtol[i] * yi.abs());
                r * r
            })
            .sum();
        (s / n as f64).sqrt()
    }
}

/// The terms of [`norm_n`], as a struct so that their evaluation is
/// reliably inlined into the unrolled sum.
struct ScaledSquare<'a, const M: usize> {
    c: [f64; M],
    k: [&'a [f64]; M],
    y: &'a [f64],
    yn: &'a [f64],
    atol: &'a [f64],
    rtol: &'a [f64],
}

impl<const M: usize> ScaledSquare<'_, M> {
    /// `(e_i / sc_i)^2 + y_new_i * 0`.
    #[inline(always)]
    fn at(&self, i: usize) -> f64 {
        let e = term_sum(0.0, &self.c, &self.k, i);
        let q = e / (self.atol[i] + self.rtol[i] * self.y[i].abs().max(self.yn[i].abs()));
        q * q + self.yn[i] * 0.0
    }
}

/// [`Tol::norm`] with `M` error terms known at compile time. Four partial
/// sums: independent chains the compiler can vectorise. Each term carries
/// `y_new_i * 0`, which is 0 for finite `y_new_i` and NaN otherwise, so the
/// finiteness check of `y_new` costs no extra pass (`f64::max` in the scale
/// would ignore a NaN).
#[inline(always)]
fn norm_n<const M: usize>(tol: &Tol, terms: &Terms<'_>, y: &[f64], yn: &[f64]) -> Option<f64> {
    let n = y.len();
    if n == 0 {
        return Some(0.0);
    }
    let (c, k) = terms.fixed::<M>(n);
    let sq = ScaledSquare {
        c,
        k,
        y: &y[..n],
        yn: &yn[..n],
        atol: &tol.atol[..n],
        rtol: &tol.rtol[..n],
    };
    let mut acc = [0.0f64; 4];
    let body = n - n % 4;
    for i in (0..body).step_by(4) {
        for (j, a) in acc.iter_mut().enumerate() {
            *a += sq.at(i + j);
        }
    }
    for i in body..n {
        acc[0] += sq.at(i);
    }
    let err = (((acc[0] + acc[1]) + (acc[2] + acc[3])) / n as f64).sqrt();
    err.is_finite().then_some(err)
}

/// Automatic first step (HNW I Sec. II.4 = SciPy `select_initial_step`).
/// Costs one evaluation, written into `f1`.
#[allow(clippy::too_many_arguments)]
fn initial_step<S: State, Sys: System<S>>(
    sys: &Sys,
    t0: f64,
    y0: &S,
    f0: &S,
    span: f64,
    h_max: f64,
    q: u32,
    tol: &Tol,
    y1: &mut S,
    f1: &mut S,
) -> f64 {
    let (y, f) = (y0.as_slice(), f0.as_slice());
    if y.is_empty() {
        return span.min(h_max);
    }
    let d0 = tol.start_norm(y.iter().copied(), y);
    let d1 = tol.start_norm(f.iter().copied(), y);
    let h0 = if d0 < 1e-5 || d1 < 1e-5 {
        1e-6
    } else {
        0.01 * d0 / d1
    }
    .min(span);
    for ((o, &yi), &fi) in y1.as_mut_slice().iter_mut().zip(y).zip(f) {
        *o = yi + h0 * fi;
    }
    sys.rhs(t0 + h0, y1, f1);
    let d2 = tol.start_norm(f1.as_slice().iter().zip(f).map(|(a, b)| a - b), y) / h0;
    let h1 = if d1 <= 1e-15 && d2 <= 1e-15 {
        (1e-6f64).max(h0 * 1e-3)
    } else {
        (0.01 / d1.max(d2)).powf(1.0 / (q as f64 + 1.0))
    };
    // f64::min ignores a NaN h1 (non-finite f1): fall back to the other bounds
    (100.0 * h0).min(h1).min(span).min(h_max)
}

/// Step-size controller state for one run.
struct StepControl {
    kind: Controller,
    /// `1/(q+1)`.
    expo: f64,
    /// `ln(max(err_prev, 1e-4))` of the last accepted step.
    ln_err_prev: f64,
    rejected_prev: bool,
}

impl StepControl {
    fn new(kind: Controller, q: u32) -> Self {
        StepControl {
            kind,
            expo: 1.0 / (q as f64 + 1.0),
            ln_err_prev: (1e-4f64).ln(),
            rejected_prev: false,
        }
    }

    fn accepts(&self, err: f64) -> bool {
        match self.kind {
            Controller::HairerPi { .. } => err <= 1.0,
            Controller::ScipyRk45 => err < 1.0,
        }
    }

    /// The step actually taken from `t` with proposed `h <= h_max`, and its
    /// end time (exactly `t_end` for the last step).
    fn clip(&self, t: f64, h: f64, t_end: f64, h_max: f64) -> (f64, f64) {
        let stretch = match self.kind {
            // Hairer's codes stretch the step by up to 1 % to reach t_end;
            // here never beyond h_max (up to rounding of t, 1e-9 relative)
            Controller::HairerPi { .. } if t_end - t <= h_max * (1.0 + 1e-9) => 1.01,
            _ => 1.0,
        };
        if t + stretch * h >= t_end {
            (t_end - t, t_end)
        } else {
            (h, t + h)
        }
    }

    fn min_factor(&self) -> f64 {
        match self.kind {
            Controller::HairerPi { facmin, .. } => facmin,
            Controller::ScipyRk45 => 0.2,
        }
    }

    /// Next step after accepting a step `h` with error `err`.
    fn accept(&mut self, err: f64, h: f64) -> f64 {
        let h_new = match self.kind {
            Controller::HairerPi {
                safety,
                facmin,
                facmax,
                beta,
            } => {
                // fac = err^(expo - 0.75 beta) / err_prev^beta, in logs
                // (one ln and one exp per step instead of two powers)
                let ln_err = err.ln();
                let fac = ((self.expo - 0.75 * beta) * ln_err - beta * self.ln_err_prev).exp();
                let fac = (fac / safety).clamp(1.0 / facmax, 1.0 / facmin);
                self.ln_err_prev = ln_err.max((1e-4f64).ln());
                let h_new = h / fac;
                if self.rejected_prev {
                    h_new.min(h)
                } else {
                    h_new
                }
            }
            Controller::ScipyRk45 => {
                let mut factor = if err == 0.0 {
                    10.0
                } else {
                    (0.9 * err.powf(-self.expo)).min(10.0)
                };
                if self.rejected_prev {
                    factor = factor.min(1.0);
                }
                h * factor
            }
        };
        self.rejected_prev = false;
        h_new
    }

    /// Retry step after rejecting a step `h` with error `err`.
    fn reject(&mut self, err: f64, h: f64) -> f64 {
        self.rejected_prev = true;
        match self.kind {
            Controller::HairerPi { safety, facmin, .. } => {
                let fac11 = err.powf(self.expo);
                h / (1.0 / facmin).min(fac11 / safety)
            }
            Controller::ScipyRk45 => h * (0.9 * err.powf(-self.expo)).max(0.2),
        }
    }
}

/// One attempted adaptive step: writes `y_new`, returns the error norm
/// (`None` if non-finite) and counts evaluations.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn attempt<S: State, Sys: System<S>>(
    scheme: Scheme,
    sys: &Sys,
    t: f64,
    y: &S,
    h: f64,
    k: &mut [S],
    y_new: &mut S,
    aux: &mut [S; 3],
    tol: &Tol,
    evals: &mut usize,
) -> Option<f64> {
    match scheme {
        Scheme::Embedded(tab) => {
            let [y_stage, _, _] = aux;
            *evals += rk_stages(tab, sys, t, y, h, k, y_new, y_stage);
            let e = tab.e.unwrap_or(&[]);
            tol.norm(h, e, k, y.as_slice(), y_new.as_slice())
        }
        Scheme::StepDoubling => {
            let [y_stage, y_big, y_mid] = aux;
            let (first, second) = k.split_at_mut(4);
            // one step of h, then two of h/2 (k[0] = f(t, y) is shared)
            *evals += rk_stages(&RK4, sys, t, y, h, first, y_big, y_stage);
            *evals += rk_stages(&RK4, sys, t, y, 0.5 * h, first, y_mid, y_stage);
            sys.rhs(t + 0.5 * h, y_mid, &mut second[0]);
            *evals += 1 + rk_stages(
                &RK4,
                sys,
                t + 0.5 * h,
                y_mid,
                0.5 * h,
                &mut second[..4],
                y_new,
                y_stage,
            );
            // Richardson: error of the half-step result e = (y2 - y1)/15,
            // stored in y_big; extrapolate y2 + e
            for (b, n) in y_big.as_mut_slice().iter_mut().zip(y_new.as_mut_slice()) {
                *b = (*n - *b) / 15.0;
                *n += *b;
            }
            let e = std::slice::from_ref(y_big);
            tol.norm(1.0, &[1.0], e, y.as_slice(), y_new.as_slice())
        }
    }
}

/// After an accepted step: `y <- y_new`, `k[0] <- f(t_new, y_new)`
/// (`y_new` and `k[f_idx]` are overwritten by the next step anyway). A swap
/// moves `size_of::<S>()` bytes three times, a copy the components once: heap
/// states (`Vec`, `DVector`) are swapped (a pointer swap), inline ones
/// (arrays, `SVector`) copied. The choice folds at compile time.
#[inline]
fn advance<S: State>(y: &mut S, y_new: &mut S, k: &mut [S], f_idx: usize) {
    let n = y.dim();
    if 3 * std::mem::size_of::<S>() < n * std::mem::size_of::<f64>() {
        std::mem::swap(y, y_new);
        k.swap(0, f_idx);
    } else {
        y.as_mut_slice().copy_from_slice(y_new.as_slice());
        let (first, rest) = k.split_at_mut(1);
        first[0]
            .as_mut_slice()
            .copy_from_slice(rest[f_idx - 1].as_slice());
    }
}

/// The adaptive driver shared by every embedded pair and step doubling.
/// Always inlined into each method's `integrate`, so that there the scheme
/// (the tableau) is a compile-time constant and the stage loops, zero
/// weights and the `combine` dispatch fold away.
#[inline(always)]
pub(crate) fn integrate_adaptive<S: State, Sys: System<S>, O: Observer<S>>(
    scheme: &Scheme,
    set: &AdaptiveSettings,
    sys: &Sys,
    t0: f64,
    y0: &S,
    t_end: f64,
    observer: &mut O,
) -> Result<Stats, OdeError> {
    let scheme = *scheme;
    check_span(t0, t_end)?;
    let (rtol, atol) = set.resolve(y0.dim())?;
    let tol = Tol { rtol, atol };
    let mut stats = Stats::new(t0);
    if t_end == t0 {
        return Ok(stats);
    }
    check_finite(y0, t0)?;

    let f_idx = scheme.f_new_index();
    let mut k: Vec<S> = vec![y0.clone(); scheme.stages() + 1];
    let mut y = y0.clone();
    let mut y_new = y0.clone();
    let mut aux = [y0.clone(), y0.clone(), y0.clone()];
    sys.rhs(t0, &y, &mut k[0]);
    stats.rhs_evals += 1;
    check_finite(&k[0], t0)?;

    let q = scheme.error_order();
    let mut h = match set.h_init {
        Some(h) => h,
        None => {
            stats.rhs_evals += 1;
            let [y1, f1, _] = &mut aux;
            initial_step(sys, t0, &y, &k[0], t_end - t0, set.h_max, q, &tol, y1, f1)
        }
    };
    h = h.min(set.h_max);
    let mut ctl = StepControl::new(set.controller, q);
    let mut t = t0;
    let mut attempts = 0usize;
    let mut last_non_finite = false;
    loop {
        let h_floor = set.h_min.max(10.0 * ulp(t));
        if h.is_nan() || h < h_floor {
            return Err(if last_non_finite {
                OdeError::NonFiniteState { t }
            } else {
                OdeError::StepSizeUnderflow { t, h }
            });
        }
        if attempts >= set.max_steps {
            return Err(OdeError::MaxStepsReached { t, steps: attempts });
        }
        attempts += 1;
        let (h_step, t_new) = ctl.clip(t, h, t_end, set.h_max);
        let err = attempt(
            scheme,
            sys,
            t,
            &y,
            h_step,
            &mut k,
            &mut y_new,
            &mut aux,
            &tol,
            &mut stats.rhs_evals,
        );
        match err {
            Some(err) if ctl.accepts(err) => {
                h = ctl.accept(err, h_step).min(set.h_max);
                if !scheme.fsal() {
                    sys.rhs(t_new, &y_new, &mut k[f_idx]);
                    stats.rhs_evals += 1;
                    check_finite(&k[f_idx], t_new)?;
                }
                stats.record_step(h_step, t_new);
                let control = observer.observe(&DenseStep {
                    t_prev: t,
                    t_new,
                    y_prev: &y,
                    y_new: &y_new,
                    k: &k[..scheme.stages()],
                    f_new: &k[f_idx],
                    interpolant: scheme.interpolant(),
                });
                advance(&mut y, &mut y_new, &mut k, f_idx);
                t = t_new;
                last_non_finite = false;
                if t >= t_end || control == Control::Stop {
                    return Ok(stats);
                }
            }
            Some(err) => {
                stats.rejected += 1;
                h = ctl.reject(err, h_step).min(set.h_max);
                last_non_finite = false;
            }
            None => {
                stats.rejected += 1;
                ctl.rejected_prev = true;
                h = h_step * ctl.min_factor();
                last_non_finite = true;
            }
        }
    }
}

/// Fixed-step RK4 driver: `n = ceil((t_end - t0)/h)` steps at `t0 + i h`,
/// the last one ending exactly at `t_end`.
pub(crate) fn integrate_fixed<S: State, Sys: System<S>, O: Observer<S>>(
    h: f64,
    sys: &Sys,
    t0: f64,
    y0: &S,
    t_end: f64,
    observer: &mut O,
) -> Result<Stats, OdeError> {
    check_span(t0, t_end)?;
    let mut stats = Stats::new(t0);
    if t_end == t0 {
        return Ok(stats);
    }
    check_finite(y0, t0)?;
    // a span within 1e-12 relative of a multiple of h takes that many steps
    let n = ((t_end - t0) / h * (1.0 - 1e-12)).ceil().max(1.0);
    let tab = &RK4;
    let f_idx = tab.stages();
    let mut k: Vec<S> = vec![y0.clone(); f_idx + 1];
    let mut y = y0.clone();
    let mut y_new = y0.clone();
    let mut y_stage = y0.clone();
    sys.rhs(t0, &y, &mut k[0]);
    stats.rhs_evals += 1;
    check_finite(&k[0], t0)?;
    let mut t = t0;
    let mut i = 1.0;
    while i <= n {
        let t_new = if i == n { t_end } else { t0 + i * h };
        let h_step = t_new - t;
        if h_step <= 0.0 {
            return Err(OdeError::StepSizeUnderflow { t, h });
        }
        stats.rhs_evals += rk_stages(tab, sys, t, &y, h_step, &mut k, &mut y_new, &mut y_stage);
        check_finite(&y_new, t_new)?;
        sys.rhs(t_new, &y_new, &mut k[f_idx]);
        stats.rhs_evals += 1;
        check_finite(&k[f_idx], t_new)?;
        stats.record_step(h_step, t_new);
        let control = observer.observe(&DenseStep {
            t_prev: t,
            t_new,
            y_prev: &y,
            y_new: &y_new,
            k: &k[..f_idx],
            f_new: &k[f_idx],
            interpolant: tab.interpolant,
        });
        advance(&mut y, &mut y_new, &mut k, f_idx);
        t = t_new;
        if control == Control::Stop {
            break;
        }
        i += 1.0;
    }
    Ok(stats)
}

#[cfg(test)]
mod tests {
    use super::Tol;
    use crate::{DormandPrince54, IntegratorExt, Rk4, Rk4StepDoubling};

    /// The fused norm against Hairer's formula written out by hand
    /// (HNW I eq. II.4.11), and its finiteness check of `y_new`: a NaN or inf
    /// in `y_new` must give `None` even where the error terms are finite
    /// (`f64::max` in the scale would drop a NaN, an inf scale gives q = 0).
    #[test]
    fn fused_norm_matches_formula_and_rejects_non_finite_y_new() {
        let n = 5;
        let tol = Tol {
            rtol: vec![1e-3; n],
            atol: vec![1e-6, 1e-5, 1e-4, 1e-3, 1e-2],
        };
        let y: [f64; 5] = [1.0, -2.0, 0.5, 0.0, 3.0];
        let yn: [f64; 5] = [1.1, -1.9, 0.4, 1e-3, 2.5];
        let k = [
            vec![1.0, 2.0, 3.0, 4.0, 5.0],
            vec![-0.5, 0.25, 1.0, 0.0, 2.0],
        ];
        let (h, w) = (0.1, [0.3, -0.7]);
        let mut sum = 0.0;
        for i in 0..n {
            let e = h * w[0] * k[0][i] + h * w[1] * k[1][i];
            let sc = tol.atol[i] + tol.rtol[i] * f64::max(y[i].abs(), yn[i].abs());
            sum += (e / sc).powi(2);
        }
        let want = (sum / n as f64).sqrt();
        let got = tol.norm(h, &w, &k, &y, &yn).unwrap();
        assert!((got - want).abs() <= 1e-14 * want, "{got} vs {want}");
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            for i in 0..n {
                let mut yb = yn;
                yb[i] = bad;
                assert_eq!(tol.norm(h, &w, &k, &y, &yb), None, "y_new[{i}] = {bad}");
            }
        }
    }

    const N: usize = 12;

    /// Decoupled decays `y_i' = -(i + 1) y_i`, closed form
    /// `y_i(t) = exp(-(i + 1) t)`.
    fn rate(i: usize) -> f64 {
        (i + 1) as f64
    }

    /// `advance` swaps heap states (`Vec`, 12 components) and copies array
    /// states: both must give bit-identical runs, close to the closed form.
    #[test]
    fn heap_and_inline_states_agree() {
        let arr = |_t: f64, y: &[f64; N], d: &mut [f64; N]| {
            for i in 0..N {
                d[i] = -rate(i) * y[i];
            }
        };
        let vec = |_t: f64, y: &Vec<f64>, d: &mut Vec<f64>| {
            for i in 0..N {
                d[i] = -rate(i) * y[i];
            }
        };
        let (ya, yv) = ([1.0; N], vec![1.0; N]);
        let check = |a: &[f64], v: &[f64], tol: f64| {
            assert_eq!(a, v);
            for (i, x) in a.iter().enumerate() {
                assert!((x - (-rate(i)).exp()).abs() < tol, "component {i}: {x}");
            }
        };
        let dp = DormandPrince54::new();
        let a = dp.solve_steps(&arr, 0.0, &ya, 1.0).unwrap();
        let v = dp.solve_steps(&vec, 0.0, &yv, 1.0).unwrap();
        assert_eq!(a.stats, v.stats);
        check(&a.y[a.y.len() - 1], &v.y[v.y.len() - 1], 1e-6);
        let sd = Rk4StepDoubling::new();
        let a = sd.solve_steps(&arr, 0.0, &ya, 1.0).unwrap();
        let v = sd.solve_steps(&vec, 0.0, &yv, 1.0).unwrap();
        assert_eq!(a.stats, v.stats);
        check(&a.y[a.y.len() - 1], &v.y[v.y.len() - 1], 1e-6);
        let rk = Rk4::new(1e-3).unwrap();
        let a = rk.solve_steps(&arr, 0.0, &ya, 1.0).unwrap();
        let v = rk.solve_steps(&vec, 0.0, &yv, 1.0).unwrap();
        check(&a.y[a.y.len() - 1], &v.y[v.y.len() - 1], 1e-9);
    }
}
