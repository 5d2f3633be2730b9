//! Stage evaluation and stage combination, the arithmetic of every step:
//!
//! ```text
//! k_i   = f(t + c_i h,  y + h Σ_{j<i} a_ij k_j),   i = 1..s   (k_0 = f(t, y) given)
//! y_new = y + h Σ_i b_i k_i
//! ```
//!
//! Every combination `out = base + h Σ_j w_j k_j` is formed in one pass over
//! the components with the zero weights skipped. With a constant tableau
//! (each named method inlines the driver) the weights, their count and the
//! unrolled stage loop fold to constants, and each combination compiles to
//! one straight, vectorised loop; with a run-time tableau (a user's own) the
//! same code runs with the weights read at run time.

use crate::tableau::{ButcherTableau, MAX_STAGES};
use crate::{State, System};

/// The nonzero terms of a combination `h Σ_j w_j k_j`: coefficients
/// `c_l = h w_j` and the stage slices, each cut to the state length `n`.
/// The first `m` entries are used.
pub(crate) struct Terms<'a> {
    pub(crate) m: usize,
    c: [f64; MAX_STAGES],
    k: [&'a [f64]; MAX_STAGES],
}

impl<'a> Terms<'a> {
    /// Zero weights are skipped. With a constant tableau (every method's
    /// `integrate` inlines the engine) `m` and the coefficients fold to
    /// constants.
    #[inline(always)]
    pub(crate) fn new<S: State>(h: f64, w: &[f64], k: &'a [S], n: usize) -> Self {
        let mut t = Terms {
            m: 0,
            c: [0.0; MAX_STAGES],
            k: [&[]; MAX_STAGES],
        };
        // `k` cut to the weight count (a constant for a tableau), also where
        // it is the whole, run-time-length stage list; the count is a local
        // (a register), not the field, so that it folds to a constant for a
        // constant tableau
        let mut m = 0;
        for (&wj, kj) in w.iter().zip(&k[..w.len()]) {
            if wj != 0.0 && m < MAX_STAGES {
                t.c[m] = h * wj;
                t.k[m] = &kj.as_slice()[..n];
                m += 1;
            }
        }
        t.m = m;
        t
    }

    /// The terms of `h Σ_j w_j k_j` over two stage lists (the step's
    /// stages and the extra stages of an extended interpolant).
    #[inline(always)]
    pub(crate) fn two<S: State>(
        h: f64,
        (w1, k1): (&[f64], &'a [S]),
        (w2, k2): (&[f64], &'a [S]),
        n: usize,
    ) -> Self {
        let mut t = Self::new(h, w1, k1, n);
        for (&wj, kj) in w2.iter().zip(&k2[..w2.len()]) {
            if wj != 0.0 && t.m < MAX_STAGES {
                t.c[t.m] = h * wj;
                t.k[t.m] = &kj.as_slice()[..n];
                t.m += 1;
            }
        }
        t
    }

    /// `Σ_l c_l k_l[i]` over the `m` terms (a loop of run-time length).
    #[inline(always)]
    pub(crate) fn sum_at(&self, i: usize) -> f64 {
        let mut acc = 0.0;
        for l in 0..self.m.min(MAX_STAGES) {
            acc += self.c[l] * self.k[l][i];
        }
        acc
    }

    /// The first `M` terms as fixed-size arrays of slices of length exactly
    /// `n`, which lets the compiler drop the bounds checks in the component
    /// loops and vectorise them.
    #[inline(always)]
    pub(crate) fn fixed<const M: usize>(&self, n: usize) -> ([f64; M], [&'a [f64]; M]) {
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
pub(crate) fn term_sum<const M: usize>(
    mut acc: f64,
    c: &[f64; M],
    k: &[&[f64]; M],
    i: usize,
) -> f64 {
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
            8 => $f::<8>($($arg),*),
            9 => $f::<9>($($arg),*),
            10 => $f::<10>($($arg),*),
            11 => $f::<11>($($arg),*),
            12 => $f::<12>($($arg),*),
            13 => $f::<13>($($arg),*),
            14 => $f::<14>($($arg),*),
            15 => $f::<15>($($arg),*),
            _ => $f::<{ $crate::tableau::MAX_STAGES }>($($arg),*),
        }
    };
}
pub(crate) use with_term_count;

/// `out = base + h Σ_j w_j k_j`, zero weights skipped, in a single pass
/// over the components (each element's sum is formed in registers).
#[inline(always)]
pub(crate) fn combine<S: State>(out: &mut [f64], base: &[f64], h: f64, w: &[f64], k: &[S]) {
    let terms = Terms::new(h, w, k, out.len());
    with_term_count!(terms.m, combine_n(out, base, &terms));
}

/// `out = base + h (Σ_j w1_j k1_j + Σ_j w2_j k2_j)`: [`combine`] over two
/// stage lists (the extra stages of an extended interpolant).
#[inline]
pub(crate) fn combine_two<S: State>(
    out: &mut [f64],
    base: &[f64],
    h: f64,
    first: (&[f64], &[S]),
    second: (&[f64], &[S]),
) {
    let terms = Terms::two(h, first, second, out.len());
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
/// The stage loop is unrolled by hand (literal stage indices, one call per
/// stage up to [`MAX_STAGES`]): with a constant tableau every row's weights
/// are then constants, zero weights vanish and each combination is a
/// fixed-length loop.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(crate) fn rk_stages<S: State, Sys: System<S>>(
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
    rk_stage(8, tab, sys, t, y, h, k, y_out, y_stage);
    rk_stage(9, tab, sys, t, y, h, k, y_out, y_stage);
    rk_stage(10, tab, sys, t, y, h, k, y_out, y_stage);
    rk_stage(11, tab, sys, t, y, h, k, y_out, y_stage);
    rk_stage(12, tab, sys, t, y, h, k, y_out, y_stage);
    rk_stage(13, tab, sys, t, y, h, k, y_out, y_stage);
    rk_stage(14, tab, sys, t, y, h, k, y_out, y_stage);
    rk_stage(15, tab, sys, t, y, h, k, y_out, y_stage);
    if !tab.fsal {
        combine(y_out.as_mut_slice(), y.as_slice(), h, tab.b, k);
    }
    s - 1
}

// `rk_stages` writes one call per stage: it covers exactly `MAX_STAGES`.
const _: () = assert!(MAX_STAGES == 16);
