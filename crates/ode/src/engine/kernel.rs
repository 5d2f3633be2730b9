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
//! one straight, vectorised loop. With a run-time tableau (a user's own,
//! `UNROLL = 0`) the stages run in a loop and every combination goes
//! through one non-generic function, [`combine_terms`], compiled once for
//! the crate: inlining and unrolling code whose weights are not constants
//! gains nothing and multiplies the code per state and system type (with
//! 16 stages, 15 unrolled stages of 17 term counts each).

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
///
/// `with_term_count!(K; m, f(args..), fallback)`: only the arms `M <= K`
/// are compiled, `K` a const generic of the caller (their guards are
/// constants, removed before any inlining), and a count above `K` (not
/// reached by a valid tableau) runs `fallback`. A stage row `i` has at most
/// `i` terms: bounding each stage's dispatch by its index keeps the code
/// that is inlined before the constants fold small.
macro_rules! with_term_count {
    ($k:ident; $m:expr, $f:ident($($arg:expr),*), $fallback:expr) => {
        match $m {
            0 => $f::<0>($($arg),*),
            1 if const { $k >= 1 } => $f::<1>($($arg),*),
            2 if const { $k >= 2 } => $f::<2>($($arg),*),
            3 if const { $k >= 3 } => $f::<3>($($arg),*),
            4 if const { $k >= 4 } => $f::<4>($($arg),*),
            5 if const { $k >= 5 } => $f::<5>($($arg),*),
            6 if const { $k >= 6 } => $f::<6>($($arg),*),
            7 if const { $k >= 7 } => $f::<7>($($arg),*),
            8 if const { $k >= 8 } => $f::<8>($($arg),*),
            9 if const { $k >= 9 } => $f::<9>($($arg),*),
            10 if const { $k >= 10 } => $f::<10>($($arg),*),
            11 if const { $k >= 11 } => $f::<11>($($arg),*),
            12 if const { $k >= 12 } => $f::<12>($($arg),*),
            13 if const { $k >= 13 } => $f::<13>($($arg),*),
            14 if const { $k >= 14 } => $f::<14>($($arg),*),
            15 if const { $k >= 15 } => $f::<15>($($arg),*),
            16 if const { $k >= 16 } => $f::<16>($($arg),*),
            _ => $fallback,
        }
    };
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
/// `K > 0`: the weights are constants (a named method's tableau) with at
/// most `K` nonzero ones, and the dispatch on the term count is inlined and
/// folds away. `K = 0`: run-time weights, the combination is
/// [`combine_terms`], the same arithmetic in one call.
#[inline(always)]
pub(crate) fn combine<const K: usize, S: State>(
    out: &mut [f64],
    base: &[f64],
    h: f64,
    w: &[f64],
    k: &[S],
) {
    let terms = Terms::new(h, w, k, out.len());
    if const { K == 0 } {
        combine_terms(out, base, &terms);
    } else {
        with_term_count!(
            K; terms.m,
            combine_n(out, base, &terms),
            combine_terms(out, base, &terms)
        );
    }
}

/// `out = base + Σ_l c_l k_l` over the terms of a combination whose weights
/// are only known at run time (a user's tableau, the dense output's
/// polynomial weights): [`combine_n`] for the run's term count, not inlined
/// and not generic, so the crate holds one copy. Bit-identical to the
/// inlined form (the same sums in the same order).
#[inline(never)]
pub(crate) fn combine_terms(out: &mut [f64], base: &[f64], terms: &Terms<'_>) {
    with_term_count!(terms.m, combine_n(out, base, terms));
}

/// `out = base + h (Σ_j w1_j k1_j + Σ_j w2_j k2_j)`: [`combine`] over two
/// stage lists (the extra stages of an extended interpolant), weights read
/// at run time ([`combine_terms`]).
#[inline]
pub(crate) fn combine_two<S: State>(
    out: &mut [f64],
    base: &[f64],
    h: f64,
    first: (&[f64], &[S]),
    second: (&[f64], &[S]),
) {
    let terms = Terms::two(h, first, second, out.len());
    combine_terms(out, base, &terms);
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

/// The inputs of one step of [`rk_stages`]: the tableau, the system and
/// the step from `(t, y)` by `h`.
struct Step<'a, S, Sys> {
    tab: &'a ButcherTableau,
    sys: &'a Sys,
    t: f64,
    y: &'a S,
    h: f64,
}

impl<S: State, Sys: System<S>> Step<'_, S, Sys> {
    /// Stage `i` of the step; nothing for `i >= s`. `K`: the bound of
    /// [`combine`] on the row's terms (`i` for a constant tableau, 0 for a
    /// run-time one).
    #[inline(always)]
    fn stage<const K: usize>(&self, i: usize, k: &mut [S], y_out: &mut S, y_stage: &mut S) {
        let Step { tab, sys, t, y, h } = *self;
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
        combine::<K, S>(arg.as_mut_slice(), y.as_slice(), h, tab.a[i], done);
        sys.rhs(t + tab.c[i] * h, arg, &mut rest[0]);
    }
}

/// Stages `1..s` of one step of `tab` from `(t, y)` with `k[0] = f(t, y)`
/// given; writes the propagated solution into `y_out`. For FSAL tableaux the
/// last stage is `f(t + h, y_out)`. Returns the number of evaluations.
///
/// `UNROLL > 0`: `tab` is a compile-time constant of `UNROLL` stages (a
/// named method). The stage loop is unrolled by hand (literal stage
/// indices, one call per stage up to `UNROLL`, the calls beyond it not
/// compiled), so that every row's weights are constants, zero weights
/// vanish and each combination is a fixed-length loop. `UNROLL = 0`: a
/// run-time tableau (`FixedRk`, `AdaptiveRk`); the stages run in a plain
/// loop, each combination a call of [`combine_terms`].
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(crate) fn rk_stages<const UNROLL: usize, S: State, Sys: System<S>>(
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
    let step = Step { tab, sys, t, y, h };
    if const { UNROLL > 0 } {
        debug_assert!(
            s <= UNROLL,
            "{} has {s} stages, unrolled {UNROLL}",
            tab.name
        );
        // stage `i` with the literal index `i` (bounding its combination
        // by `i` terms), compiled for `i < UNROLL` only
        macro_rules! unrolled {
            ($($i:literal)*) => {
                $(if const { $i < UNROLL } {
                    step.stage::<$i>($i, k, y_out, y_stage);
                })*
            };
        }
        unrolled!(1 2 3 4 5 6 7 8 9 10 11 12 13 14 15);
    } else {
        for i in 1..s.min(MAX_STAGES) {
            step.stage::<0>(i, k, y_out, y_stage);
        }
    }
    if !tab.fsal {
        combine::<UNROLL, S>(y_out.as_mut_slice(), y.as_slice(), h, tab.b, k);
    }
    s - 1
}

// `rk_stages` writes one call per stage: it covers exactly `MAX_STAGES`.
const _: () = assert!(MAX_STAGES == 16);
