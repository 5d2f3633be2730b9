//! What a step is made of: the [`Scheme`] of an adaptive step (an embedded
//! pair given by its tableau, or RK4 applied three times: step doubling
//! with Richardson extrapolation), and the [`Layout`] of a step's
//! derivative buffers, which both drivers follow.

use crate::tableau::{ButcherTableau, CombinedEstimate, Interpolant, RK4};

/// What an adaptive step is made of.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Scheme {
    /// An embedded pair given by its (validated) tableau.
    Embedded(&'static ButcherTableau),
    /// An embedded pair whose estimate `e` is combined with a second,
    /// lower-order one (Hairer's DOP853).
    Combined(&'static ButcherTableau, &'static CombinedEstimate),
    /// RK4 with step doubling and Richardson extrapolation.
    StepDoubling,
}

impl Scheme {
    /// Order `q` of the error estimate's lower member (exponent `1/(q+1)`).
    pub(crate) fn error_order(&self) -> u32 {
        match self {
            Scheme::Embedded(t) => t.error_order,
            Scheme::Combined(t, est) => est.effective_order(t),
            Scheme::StepDoubling => RK4.order,
        }
    }

    /// The stages the kernel unrolls for this scheme when it is a
    /// compile-time constant (a named method): the tableau's stage count,
    /// [`RK4`]'s for step doubling.
    pub(crate) const fn unroll(&self) -> usize {
        match self {
            Scheme::Embedded(t) | Scheme::Combined(t, _) => t.stages(),
            Scheme::StepDoubling => RK4.stages(),
        }
    }

    /// The buffers of an adaptive step. An FSAL pair whose last error weight
    /// is nonzero has its `f(t_new, y_new)` checked by the error norm already.
    pub(crate) fn layout(&self) -> Layout {
        match self {
            Scheme::Embedded(t) | Scheme::Combined(t, _) => {
                let last = t.stages() - 1;
                let seen_by_norm = t.fsal && t.e.is_some_and(|e| e[last] != 0.0);
                Layout {
                    check_f_new: !seen_by_norm,
                    ..Layout::of(t)
                }
            }
            Scheme::StepDoubling => Layout {
                stages: 8,
                f_idx: 8,
                fsal: false,
                check_f_new: true,
                interpolant: Interpolant::Hermite,
            },
        }
    }
}

/// Where a step keeps its derivatives, and what the driver does with
/// `f(t_new, y_new)` after an accepted step.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Layout {
    /// Stage buffers `k[..stages]` (`k[0] = f(t, y)`); one more buffer
    /// follows for `f(t_new, y_new)`.
    pub(crate) stages: usize,
    /// Index of `f(t_new, y_new)`: the last stage if FSAL, else `stages`.
    pub(crate) f_idx: usize,
    /// The last stage is `f(t_new, y_new)`: the driver does not evaluate it.
    pub(crate) fsal: bool,
    /// Check `f(t_new, y_new)` for NaN/inf after an accepted step.
    pub(crate) check_f_new: bool,
    /// The dense output.
    pub(crate) interpolant: Interpolant,
}

impl Layout {
    /// A step of `tab`, with `f(t_new, y_new)` checked (as at a fixed step,
    /// where no error norm has seen it).
    #[inline(always)]
    pub(crate) fn of(tab: &ButcherTableau) -> Self {
        let stages = tab.stages();
        Layout {
            stages,
            f_idx: if tab.fsal { stages - 1 } else { stages },
            fsal: tab.fsal,
            check_f_new: true,
            interpolant: tab.interpolant,
        }
    }
}
