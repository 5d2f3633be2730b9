//! The two drivers: fixed step and adaptive. Both take a step with the
//! `kernel`, hand every accepted step to the observer as a [`DenseStep`] and
//! count the work in [`Stats`].
//!
//! * Fixed step: `n = ceil((t_end - t0)/h)` steps (a span within 1e-12
//!   relative of a multiple of `h` takes that many), ending at `t0 + i h`, the
//!   last one exactly at `t_end`. A non-finite `y_new` or `f(t_new, y_new)`
//!   ends the run with `OdeError::NonFiniteState` at `t_new`.
//! * Adaptive: a trial step of the `scheme`, its error norm (`norm`),
//!   acceptance and the next step from the controller (`control`), the first
//!   step from `hinit` unless given. A step below `max(h_min, 10 ulp(t))` is
//!   `OdeError::StepSizeUnderflow` (or `NonFiniteState` if the last trial was
//!   non-finite); more than `max_steps` attempts is `MaxStepsReached`. With
//!   `locate_switches` and a system with switching functions, a trial step
//!   across a switch is handled by `switch` (an approach step, a short
//!   crossing step, then the step size from before the switch).
//!
//! Both are always inlined into each method's `integrate`, so that for the
//! named methods the tableau is a compile-time constant and the stage loops,
//! zero weights and the `combine` dispatch fold away. `UNROLL` is the
//! method's stage count (`Scheme::unroll`): only that many stages are
//! unrolled, and stage `i`'s dispatch on its term count only compiles the
//! counts up to `i`. The methods of a run-time tableau (`FixedRk`,
//! `AdaptiveRk`) pass `UNROLL = 0`: their stages run in a loop and their
//! combinations and norm are single non-generic functions. Either way the
//! code inlined into each state and system type before the constants fold
//! stays small; with 16 stages allowed, 15 unrolled stages of 17 term counts
//! each had multiplied the build time of the test binaries.

use super::control::{ulp, StepControl};
use super::hinit::initial_step;
use super::kernel::rk_stages;
use super::norm::{check_finite, Tol};
use super::scheme::{Layout, Scheme};
use super::switch::{trial_dense, Switches, CROSSING_ACCEPT, MAX_LOCATIONS};
use crate::dense::{Control, DenseStep, ExtraWork, Observer};
use crate::error::{check_span, OdeError};
use crate::settings::AdaptiveSettings;
use crate::stats::Stats;
use crate::tableau::{ButcherTableau, RK4};

/// The stages of [`RK4`], the unrolled count of step doubling.
const RK4_STAGES: usize = RK4.stages();
use crate::{State, System};

/// One attempted adaptive step: writes `y_new`, returns the error norm
/// (`None` if non-finite) and counts evaluations.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn attempt<const UNROLL: usize, S: State, Sys: System<S>>(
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
            *evals += rk_stages::<UNROLL, S, Sys>(tab, sys, t, y, h, k, y_new, y_stage);
            let e = tab.e.unwrap_or(&[]);
            tol.norm::<UNROLL, S>(h, e, k, y.as_slice(), y_new.as_slice())
        }
        Scheme::Combined(tab, est) => {
            let [y_stage, _, _] = aux;
            *evals += rk_stages::<UNROLL, S, Sys>(tab, sys, t, y, h, k, y_new, y_stage);
            let e = tab.e.unwrap_or(&[]);
            tol.combined_norm(h, (e, est), k, y.as_slice(), y_new.as_slice())
        }
        Scheme::StepDoubling => {
            let [y_stage, y_big, y_mid] = aux;
            let (first, second) = k.split_at_mut(4);
            // one step of h, then two of h/2 (k[0] = f(t, y) is shared)
            *evals += rk_stages::<RK4_STAGES, S, Sys>(&RK4, sys, t, y, h, first, y_big, y_stage);
            *evals +=
                rk_stages::<RK4_STAGES, S, Sys>(&RK4, sys, t, y, 0.5 * h, first, y_mid, y_stage);
            sys.rhs(t + 0.5 * h, y_mid, &mut second[0]);
            *evals += 1 + rk_stages::<RK4_STAGES, S, Sys>(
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
            tol.norm::<1, S>(1.0, &[1.0], e, y.as_slice(), y_new.as_slice())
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

/// A run's state `y`, the next one `y_new` and the derivatives `k` in the
/// step's [`Layout`]: `k[..stages]` the stages, one more buffer for
/// `f(t_new, y_new)` unless FSAL.
struct Buffers<S> {
    lay: Layout,
    y: S,
    y_new: S,
    k: Vec<S>,
}

impl<S: State> Buffers<S> {
    /// The buffers of a run from `(t0, y0)`, with `k[0] = f(t0, y0)`
    /// evaluated (counted in `stats`) and checked for NaN/inf.
    #[inline(always)]
    fn start<Sys: System<S>>(
        lay: Layout,
        sys: &Sys,
        t0: f64,
        y0: &S,
        stats: &mut Stats,
    ) -> Result<Self, OdeError> {
        let mut k: Vec<S> = vec![y0.clone(); lay.stages + 1];
        sys.rhs(t0, y0, &mut k[0]);
        stats.rhs_evals += 1;
        check_finite(&k[0], t0)?;
        Ok(Buffers {
            lay,
            y: y0.clone(),
            y_new: y0.clone(),
            k,
        })
    }

    /// The end of an accepted step `(t, t_new, h)`: `f(t_new, y_new)` into
    /// `k[f_idx]` (evaluated unless FSAL, checked for NaN/inf if the layout
    /// says so), the step counted and handed to the observer (with the extra
    /// stages of an extended interpolant, if any, marked as not yet
    /// evaluated), then [`advance`]. Returns the observer's answer.
    #[inline(always)]
    fn finish_step<Sys: System<S>, O: Observer<S>>(
        &mut self,
        sys: &Sys,
        extra: Option<&ExtraWork<'_, S>>,
        observer: &mut O,
        stats: &mut Stats,
        (t, t_new, h): (f64, f64, f64),
    ) -> Result<Control, OdeError> {
        let Buffers { lay, y, y_new, k } = self;
        if !lay.fsal {
            sys.rhs(t_new, y_new, &mut k[lay.f_idx]);
            stats.rhs_evals += 1;
        }
        if lay.check_f_new {
            check_finite(&k[lay.f_idx], t_new)?;
        }
        stats.record_step(h, t_new);
        if let Some(x) = extra {
            x.begin_step();
        }
        let control = observer.observe(&DenseStep {
            t_prev: t,
            t_new,
            y_prev: y,
            y_new,
            k: &k[..lay.stages],
            f_new: &k[lay.f_idx],
            interpolant: lay.interpolant,
            extra,
        });
        advance(y, y_new, k, lay.f_idx);
        Ok(control)
    }
}

/// The adaptive driver shared by every embedded pair and step doubling.
#[inline(always)]
pub(crate) fn integrate_adaptive<const UNROLL: usize, S: State, Sys: System<S>, O: Observer<S>>(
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

    let lay = scheme.layout();
    let mut aux = [y0.clone(), y0.clone(), y0.clone()];
    let rhs = |t: f64, y: &S, d: &mut S| sys.rhs(t, y, d);
    let extra = ExtraWork::new(lay.interpolant, &rhs, y0);
    let mut buf = Buffers::start(lay, sys, t0, y0, &mut stats)?;

    let q = scheme.error_order();
    let mut h = match set.h_init {
        Some(h) => h,
        None => {
            stats.rhs_evals += 1;
            let [y1, f1, _] = &mut aux;
            let (y, f0) = (&buf.y, &buf.k[0]);
            initial_step(sys, t0, y, f0, t_end - t0, set.h_max, q, &tol, y1, f1)
        }
    };
    h = h.min(set.h_max);
    let mut ctl = StepControl::new(set.controller, q);
    let mut switches = if set.locate_switches {
        Switches::new(sys, &buf.y)
    } else {
        None
    };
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
        let err = attempt::<UNROLL, S, Sys>(
            scheme,
            sys,
            t,
            &buf.y,
            h_step,
            &mut buf.k,
            &mut buf.y_new,
            &mut aux,
            &tol,
            &mut stats.rhs_evals,
        );
        // a trial across a switch with a large error: retried onto the switch
        // (`switch.rs`) instead of shrunk by the controller
        let (mut looked, mut crossed) = (false, false);
        if let (Some(sw), Some(e)) = (switches.as_mut(), err) {
            looked = sw.wanted(!ctl.accepts(e));
            crossed = looked && sw.trial(sys, (t, &buf.y), (t_new, &buf.y_new));
            if crossed && e > CROSSING_ACCEPT && sw.locations < MAX_LOCATIONS {
                if !lay.fsal {
                    sys.rhs(t_new, &buf.y_new, &mut buf.k[lay.f_idx]);
                    stats.rhs_evals += 1;
                }
                let trial = trial_dense(
                    (t, t_new),
                    (&buf.y, &buf.y_new),
                    &buf.k,
                    (lay.stages, lay.f_idx),
                    lay.interpolant,
                    extra.as_ref(),
                );
                let bracket = sw.locate(sys, &trial, ulp(t));
                h = sw.retry(bracket, e, h_step, 2.0 * h_floor);
                stats.rejected += 1;
                last_non_finite = false;
                continue;
            }
        }
        match err {
            Some(err) if ctl.accepts(err) => {
                h = ctl.accept(err, h_step).min(set.h_max);
                if let Some(sw) = switches.as_mut() {
                    h = sw.accepted(looked, crossed, h).min(set.h_max);
                }
                let step = (t, t_new, h_step);
                let control = buf.finish_step(sys, extra.as_ref(), observer, &mut stats, step)?;
                t = t_new;
                last_non_finite = false;
                if t >= t_end || control == Control::Stop {
                    stats.rhs_evals += extra.as_ref().map_or(0, |x| x.evals());
                    return Ok(stats);
                }
            }
            Some(err) => {
                stats.rejected += 1;
                h = ctl.reject(err, h_step).min(set.h_max);
                last_non_finite = false;
                if let Some(sw) = switches.as_mut() {
                    sw.rejected();
                }
            }
            None => {
                stats.rejected += 1;
                h = ctl.reject_non_finite(h_step);
                last_non_finite = true;
            }
        }
    }
}

/// The fixed-step driver for any tableau: `n = ceil((t_end - t0)/h)` steps
/// at `t0 + i h`, the last one ending exactly at `t_end`.
#[inline(always)]
pub(crate) fn integrate_fixed<const UNROLL: usize, S: State, Sys: System<S>, O: Observer<S>>(
    tab: &ButcherTableau,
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
    let lay = Layout::of(tab);
    let mut y_stage = y0.clone();
    let rhs = |t: f64, y: &S, d: &mut S| sys.rhs(t, y, d);
    let extra = ExtraWork::new(lay.interpolant, &rhs, y0);
    let mut buf = Buffers::start(lay, sys, t0, y0, &mut stats)?;
    let mut t = t0;
    let mut i = 1.0;
    while i <= n {
        let t_new = if i == n { t_end } else { t0 + i * h };
        let h_step = t_new - t;
        if h_step <= 0.0 {
            return Err(OdeError::StepSizeUnderflow { t, h });
        }
        let (y, k, y_new) = (&buf.y, &mut buf.k, &mut buf.y_new);
        stats.rhs_evals +=
            rk_stages::<UNROLL, S, Sys>(tab, sys, t, y, h_step, k, y_new, &mut y_stage);
        check_finite(&buf.y_new, t_new)?;
        let step = (t, t_new, h_step);
        let control = buf.finish_step(sys, extra.as_ref(), observer, &mut stats, step)?;
        t = t_new;
        if control == Control::Stop {
            break;
        }
        i += 1.0;
    }
    stats.rhs_evals += extra.as_ref().map_or(0, |x| x.evals());
    Ok(stats)
}

#[cfg(test)]
mod tests {
    use crate::{DormandPrince54, IntegratorExt, Rk4, Rk4StepDoubling};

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
