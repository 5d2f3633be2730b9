//! Stepping onto switches: the adaptive driver's handling of a right-hand
//! side that jumps where a switching function `g_i(t, y)` of the system
//! ([`System::switches`]) changes sign (`docs/numerics.md` §1.14).
//!
//! A step across a jump of `f` has a local error of order `h J` (`J` the
//! jump) instead of `h^(q+1)`: the controller rejects it, shrinks the step
//! by its factor, rejects again, and after the switch regrows from a tiny
//! step by at most `facmax` per step. Here instead:
//!
//! 1. After a trial step `[t, t + h]` rejected by the controller (and after
//!    every trial while a switch is being approached) the driver evaluates
//!    `g` at both ends and compares the signs (`g > 0` against `g <= 0`); the
//!    values at `t` are kept for further trials from `t`. Accepted steps
//!    elsewhere cost nothing.
//! 2. Such a trial across a sign change with an error norm above
//!    [`CROSSING_ACCEPT`] is not shrunk by the controller: the first crossing
//!    of any `g_i` on the trial's dense output `u(t + θ h)` is bracketed in
//!    `(lo, hi)` (the vector Illinois method below) and [`Switches::retry`]
//!    gives the crossing step `h_c` (the error of a step across a jump grows
//!    like its length past the jump; the trial measured it) and the retry:
//!    the crossing step `lo h + h_c/2` if the switch is that close, else the
//!    approach step `lo h − h_c/2`, ending just before the switch, with the
//!    crossing step `h_c` next. The size `h` tried first is remembered.
//! 3. A retry that crosses with a large error is located again on its own
//!    (shorter, hence more accurate) dense output, at most [`MAX_LOCATIONS`]
//!    times in a row; after that, or after any rejection by the controller,
//!    the controller takes over and the approach is abandoned.
//! 4. After the accepted step that crosses the switch the next step starts at
//!    `max(h_controller, h_remembered)` instead of regrowing from the short
//!    step (controller memory reset: the PI controller's "no growth after a
//!    rejection" rule does not apply).
//!
//! Accepted steps are never changed: a step across a switch that passes the
//! error test outside an approach is kept, as without switching functions.
//! Two crossings of one `g_i` inside one step cancel and go unnoticed (as for
//! events, §1.7).
//!
//! Location (Illinois variant of regula falsi, Dowell & Jarratt 1971, on the
//! earliest crossing of the vector `g`): the bracket `[lo, hi]` of `θ` starts
//! as `[0, 1]` with the end values `g(lo)`, `g(hi)`; the next point is the
//! smallest secant root `θ_i = lo + (hi − lo) g_i(lo)/(g_i(lo) − g_i(hi))`
//! over the components that change sign in the bracket. If some component
//! changes sign in `[lo, θ]` it becomes `hi`, else `lo`; when the same end
//! is kept twice in a row the other end's values are halved (Illinois), and a
//! point that did not halve the bracket is followed by the midpoint. It stops
//! at a bracket of `1e-10` of the step (or 4 ulp of `t`) or after 40 points.

use crate::dense::{DenseStep, ExtraWork};
use crate::tableau::Interpolant;
use crate::{State, System};

/// Width of the final bracket, as a fraction of the trial step (or 4 ulp of
/// `t` if wider).
const THETA_TOL: f64 = 1e-10;

/// Most points of `g` evaluated in one location.
const MAX_POINTS: usize = 40;

/// Largest error norm at which a trial step across a switch is accepted
/// during an approach (and above which a crossing trial is located): the
/// embedded estimate sees a jump `J` of `f` only through the small error
/// weights `e_i` of the stages beyond it, while the solution's error is
/// `J h` times the larger `b_i` (§1.14), so across a switch the estimate
/// is trusted only well below 1.
pub(crate) const CROSSING_ACCEPT: f64 = 0.05;

/// Located retries in a row before the controller takes over again.
pub(crate) const MAX_LOCATIONS: u32 = 4;

/// Work space and memory of the switch handling of one run.
pub(crate) struct Switches<S> {
    /// `g` at the start of the current step (if `prev_valid`).
    prev: Vec<f64>,
    prev_valid: bool,
    /// `g` at the end of the trial step.
    new: Vec<f64>,
    /// Bracket values during location.
    lo: Vec<f64>,
    hi: Vec<f64>,
    mid: Vec<f64>,
    /// Interpolated state during location.
    u: S,
    /// The step size tried before the switch, while one is being approached.
    pub(crate) resume: Option<f64>,
    /// Located retries since the last accepted step.
    pub(crate) locations: u32,
    /// The crossing step, after an approach step.
    cross_next: Option<f64>,
}

/// `g` on the positive side.
#[inline]
fn side(g: f64) -> bool {
    g > 0.0
}

/// Some component of `a` and `b` on different sides.
#[inline]
fn any_crossed(a: &[f64], b: &[f64]) -> bool {
    a.iter().zip(b).any(|(x, y)| side(*x) != side(*y))
}

impl<S: State> Switches<S> {
    /// The switch handling of `sys` (work space cloned from `y0`), or `None` when it has
    /// no switching functions.
    pub(crate) fn new<Sys: System<S>>(sys: &Sys, y0: &S) -> Option<Self> {
        let n = sys.switch_count();
        if n == 0 {
            return None;
        }
        Some(Self {
            prev: vec![0.0; n],
            prev_valid: false,
            new: vec![0.0; n],
            lo: vec![0.0; n],
            hi: vec![0.0; n],
            mid: vec![0.0; n],
            u: y0.clone(),
            resume: None,
            locations: 0,
            cross_next: None,
        })
    }

    /// Whether `g` must be looked at for a trial step: its error norm is
    /// above [`CROSSING_ACCEPT`] (`large`), or a switch is being approached. Elsewhere `g` is not
    /// evaluated at all.
    pub(crate) fn wanted(&self, large: bool) -> bool {
        large || self.resume.is_some()
    }

    /// Evaluates `g` at the trial step's end (and at its start `(t, y)`,
    /// unless known); `true` if some `g_i` changed sign on the step.
    pub(crate) fn trial<Sys: System<S>>(
        &mut self,
        sys: &Sys,
        (t, y): (f64, &S),
        (t_new, y_new): (f64, &S),
    ) -> bool {
        if !self.prev_valid {
            sys.switches(t, y, &mut self.prev);
            self.prev_valid = true;
        }
        sys.switches(t_new, y_new, &mut self.new);
        any_crossed(&self.prev, &self.new)
    }

    /// The trial step was accepted with the controller's next step `h`;
    /// `looked` says whether [`Self::trial`] evaluated `g` at its end (which
    /// then becomes the next start's) and `crossed` whether it crossed a
    /// switch. Returns the next step: after the crossing step the size tried
    /// before the switch (if larger), after an approach step the crossing
    /// step, else `h`.
    pub(crate) fn accepted(&mut self, looked: bool, crossed: bool, h: f64) -> f64 {
        if looked {
            std::mem::swap(&mut self.prev, &mut self.new);
        }
        self.prev_valid = looked;
        self.locations = 0;
        match (self.resume, crossed, self.cross_next.take()) {
            (Some(h_before), true, _) => {
                self.resume = None;
                h.max(h_before)
            }
            (_, _, Some(h_cross)) => h_cross,
            _ => h,
        }
    }

    /// A trial step was rejected by the controller: the approach, if any, is
    /// abandoned.
    pub(crate) fn rejected(&mut self) {
        self.resume = None;
        self.cross_next = None;
    }

    /// The retry after a trial step `h` with error norm `err` whose first
    /// switch lies in the bracket `(lo, hi)` (fractions of `h`; module docs,
    /// step 2): the crossing step `h_c = max(0.5 CROSSING_ACCEPT (1 − lo) h / err,
    /// (hi − lo) h, h_floor)` (the error of a step across a jump grows like
    /// its length past the jump, measured here by the trial), then either the
    /// crossing step itself, `lo h + h_c/2`, if the switch is that close, or
    /// the approach step `lo h − h_c/2`, with the crossing step next.
    pub(crate) fn retry(&mut self, (lo, hi): (f64, f64), err: f64, h: f64, h_floor: f64) -> f64 {
        self.locations += 1;
        self.resume.get_or_insert(h);
        let h_cross = (0.5 * CROSSING_ACCEPT * (1.0 - lo) * h / err)
            .max((hi - lo) * h)
            .max(h_floor);
        if lo * h <= 0.5 * h_cross {
            self.cross_next = None;
            lo * h + 0.5 * h_cross
        } else {
            self.cross_next = Some(h_cross);
            lo * h - 0.5 * h_cross
        }
    }

    /// The first crossing on the trial step's dense output `step`: the final
    /// bracket `(lo, hi)`, fractions of the step, `hi` on the crossed side
    /// (module docs). `ulp_t` is the spacing of doubles at the step's start.
    pub(crate) fn locate<Sys: System<S>>(
        &mut self,
        sys: &Sys,
        step: &DenseStep<'_, S>,
        ulp_t: f64,
    ) -> (f64, f64) {
        let (t, h) = (step.t_prev(), step.h());
        self.lo.copy_from_slice(&self.prev);
        self.hi.copy_from_slice(&self.new);
        let (mut lo, mut hi) = (0.0f64, 1.0f64);
        let tol = THETA_TOL.max(4.0 * ulp_t / h);
        // which end was kept last: -1 lo moved, +1 hi moved, 0 none yet
        let mut last = 0i8;
        let mut slow = false;
        for _ in 0..MAX_POINTS {
            let span = hi - lo;
            if span <= tol {
                break;
            }
            // smallest secant root over the components crossing in [lo, hi],
            // or the midpoint after a step that did not halve the bracket
            let mut theta = hi;
            if slow {
                theta = lo + 0.5 * span;
            } else {
                for (a, b) in self.lo.iter().zip(&self.hi) {
                    if side(*a) != side(*b) {
                        let r = lo + span * (*a / (*a - *b));
                        if r.is_finite() && r < theta {
                            theta = r;
                        }
                    }
                }
                // strictly inside the bracket
                theta = theta.clamp(lo + 1e-3 * span, hi - 1e-3 * span);
            }
            let tm = t + theta * h;
            // `u` has the state's length, so eval cannot fail
            if step.eval(tm, self.u.as_mut_slice()).is_err() {
                break;
            }
            sys.switches(tm, &self.u, &mut self.mid);
            if any_crossed(&self.lo, &self.mid) {
                hi = theta;
                std::mem::swap(&mut self.hi, &mut self.mid);
                if last == 1 {
                    self.lo.iter_mut().for_each(|g| *g *= 0.5);
                }
                last = 1;
            } else {
                lo = theta;
                std::mem::swap(&mut self.lo, &mut self.mid);
                if last == -1 {
                    self.hi.iter_mut().for_each(|g| *g *= 0.5);
                }
                last = -1;
            }
            slow = !slow && hi - lo > 0.5 * span;
        }
        (lo, hi)
    }
}

/// The dense output of a trial step (accepted or not): `k` holds its stages
/// and, at `f_idx`, `f(t_new, y_new)`; the extra stages of an extended
/// interpolant, if any, are marked as not yet evaluated.
#[inline]
pub(crate) fn trial_dense<'a, S: State>(
    (t, t_new): (f64, f64),
    (y, y_new): (&'a S, &'a S),
    k: &'a [S],
    (stages, f_idx): (usize, usize),
    interpolant: Interpolant,
    extra: Option<&'a ExtraWork<'a, S>>,
) -> DenseStep<'a, S> {
    if let Some(x) = extra {
        x.begin_step();
    }
    DenseStep {
        t_prev: t,
        t_new,
        y_prev: y,
        y_new,
        k: &k[..stages],
        f_new: &k[f_idx],
        interpolant,
        extra,
    }
}
