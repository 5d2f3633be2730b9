//! The run's tolerances, the error norm of a step and the finiteness checks.
//!
//! Error norm (Hairer, Nørsett & Wanner I, eq. II.4.11; also SciPy's), with
//! `e = h Σ_j e_j k_j` the embedded error estimate of a step from `y` to
//! `y_new`:
//!
//! ```text
//! sc_i = atol_i + rtol_i * max(|y_i|, |y_new_i|)
//! err  = sqrt( (1/n) Σ_i (e_i / sc_i)^2 )
//! ```
//!
//! `e` is formed component by component inside the norm pass and never
//! stored; the same pass checks `y_new` for NaN/inf. The initial-step norm
//! (see `hinit`) is the same RMS with `sc_i = atol_i + rtol_i |y_i|`.

use super::kernel::{term_sum, with_term_count, Terms};
use crate::error::OdeError;
use crate::tableau::CombinedEstimate;
use crate::State;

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

/// `Ok` if every component of `v` is finite, else
/// [`OdeError::NonFiniteState`] at `t`.
pub(crate) fn check_finite<S: State>(v: &S, t: f64) -> Result<(), OdeError> {
    if all_finite(v.as_slice()) {
        Ok(())
    } else {
        Err(OdeError::NonFiniteState { t })
    }
}

/// Per-run tolerance data (one value per component) and the Hairer error norm.
pub(crate) struct Tol {
    pub(crate) rtol: Vec<f64>,
    pub(crate) atol: Vec<f64>,
}

impl Tol {
    /// RMS of `e_i / (atol_i + rtol_i max(|y_i|, |y_new_i|))` (Hairer's
    /// norm) of the error `e = h Σ_j w_j k_j`, formed component by component
    /// in the same pass (never stored); `None` if it or `y_new` is not finite.
    /// `K` as for [`combine`](super::kernel::combine): `K > 0`, constant
    /// weights (at most `K` nonzero) fold the dispatch on the term count;
    /// `K = 0`, run-time weights go through [`Tol::norm_terms`].
    #[inline(always)]
    pub(crate) fn norm<const K: usize, S: State>(
        &self,
        h: f64,
        w: &[f64],
        k: &[S],
        y: &[f64],
        yn: &[f64],
    ) -> Option<f64> {
        let terms = Terms::new(h, w, k, y.len());
        if const { K == 0 } {
            self.norm_terms(&terms, y, yn)
        } else {
            with_term_count!(
                K; terms.m,
                norm_n(self, &terms, y, yn),
                self.norm_terms(&terms, y, yn)
            )
        }
    }

    /// [`Tol::norm`] of terms whose weights are only known at run time (a
    /// user's tableau): not inlined and not generic (one copy in the
    /// crate), bit-identical to the inlined form.
    #[inline(never)]
    pub(crate) fn norm_terms(&self, terms: &Terms<'_>, y: &[f64], yn: &[f64]) -> Option<f64> {
        with_term_count!(terms.m, norm_n(self, terms, y, yn))
    }

    /// The combined error norm of a [`CombinedEstimate`] (Hairer's
    /// `dop853.f`, SciPy's `DOP853`): with `sc_i` the scale of [`Tol::norm`],
    /// `E_x = Σ_i (Σ_j e_x,j k_j,i / sc_i)^2` for the tableau's `e_hi` and
    /// the estimate's `e_lo`, `err = |h| E_hi / sqrt(n (E_hi + weight
    /// E_lo))` (0 if both sums are 0); `None` if it or `y_new` is not finite.
    #[inline(always)]
    pub(crate) fn combined_norm<S: State>(
        &self,
        h: f64,
        (e_hi, est): (&[f64], &CombinedEstimate),
        k: &[S],
        y: &[f64],
        yn: &[f64],
    ) -> Option<f64> {
        let n = y.len();
        if n == 0 {
            return Some(0.0);
        }
        let hi = Terms::new(1.0, e_hi, k, n);
        let lo = Terms::new(1.0, est.e_lo, k, n);
        let (y, yn) = (&y[..n], &yn[..n]);
        let (atol, rtol) = (&self.atol[..n], &self.rtol[..n]);
        let (mut s_hi, mut s_lo) = (0.0f64, 0.0f64);
        for i in 0..n {
            let sc = atol[i] + rtol[i] * y[i].abs().max(yn[i].abs());
            let (a, b) = (hi.sum_at(i) / sc, lo.sum_at(i) / sc);
            s_hi += a * a + yn[i] * 0.0;
            s_lo += b * b;
        }
        if s_hi == 0.0 && s_lo == 0.0 {
            return Some(0.0);
        }
        let err = h.abs() * s_hi / (n as f64 * (s_hi + est.weight * s_lo)).sqrt();
        err.is_finite().then_some(err)
    }

    /// RMS of `v_i / (atol_i + rtol_i |y_i|)` (initial-step norm).
    pub(crate) fn start_norm(&self, v: impl Iterator<Item = f64>, y: &[f64]) -> f64 {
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

/// Components per block of [`norm_n`] (a multiple of 4).
const BLOCK: usize = 32;

/// [`Tol::norm`] with `M` error terms known at compile time. Four partial
/// sums (`acc[j]` takes the components `i ≡ j mod 4` in increasing order,
/// the last `n mod 4` go to `acc[0]`), then `(acc0 + acc1) + (acc2 + acc3)`.
/// The scaled squares are formed a block of [`BLOCK`] components at a time
/// into a stack buffer, a plain loop over the components which the
/// compiler vectorises like a stage combination, and then summed; the
/// order of every addition is that of a direct four-way sum. Each term
/// carries `y_new_i * 0`, which is 0 for finite `y_new_i` and NaN
/// otherwise, so the finiteness check of `y_new` costs no extra pass
/// (`f64::max` in the scale would ignore a NaN).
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
    let mut buf = [0.0f64; BLOCK];
    let mut start = 0;
    while start < body {
        let len = (body - start).min(BLOCK);
        let block = &mut buf[..len];
        for (i, q) in block.iter_mut().enumerate() {
            *q = sq.at(start + i);
        }
        for quad in block.chunks_exact(4) {
            for (a, q) in acc.iter_mut().zip(quad) {
                *a += q;
            }
        }
        start += len;
    }
    for i in body..n {
        acc[0] += sq.at(i);
    }
    let err = (((acc[0] + acc[1]) + (acc[2] + acc[3])) / n as f64).sqrt();
    err.is_finite().then_some(err)
}

#[cfg(test)]
mod tests {
    use super::Tol;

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
        let got = tol.norm::<2, _>(h, &w, &k, &y, &yn).unwrap();
        assert!((got - want).abs() <= 1e-14 * want, "{got} vs {want}");
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            for i in 0..n {
                let mut yb = yn;
                yb[i] = bad;
                assert_eq!(
                    tol.norm::<2, _>(h, &w, &k, &y, &yb),
                    None,
                    "y_new[{i}] = {bad}"
                );
            }
        }
    }

    /// The blocked norm sums in the order of a direct four-way sum
    /// (`acc[i % 4]` in increasing `i`, the last `n mod 4` into `acc[0]`,
    /// then `(acc0 + acc1) + (acc2 + acc3)`), bit for bit, for every length
    /// up to three blocks and beyond, so that no result of a run moves; the
    /// inlined (constant tableau) and the non-inlined (run-time tableau)
    /// forms alike.
    #[test]
    fn blocked_norm_is_bit_identical_to_the_direct_four_way_sum() {
        for n in 1..=3 * super::BLOCK + 7 {
            let x = |i: usize, s: f64| ((i as f64 + 1.0) * s).sin();
            let tol = Tol {
                rtol: (0..n).map(|i| 1e-6 * (1.0 + x(i, 0.3).abs())).collect(),
                atol: (0..n).map(|i| 1e-9 * (1.0 + x(i, 0.7).abs())).collect(),
            };
            let y: Vec<f64> = (0..n).map(|i| x(i, 1.1)).collect();
            let yn: Vec<f64> = (0..n).map(|i| x(i, 1.3)).collect();
            let k: Vec<Vec<f64>> = (0..3)
                .map(|j| (0..n).map(|i| x(i, 2.0 + j as f64)).collect())
                .collect();
            let (h, w) = (1e-3, [0.25, -0.5, 0.125]);
            let sq = |i: usize| {
                let mut e = 0.0;
                for j in 0..3 {
                    e += h * w[j] * k[j][i];
                }
                let q = e / (tol.atol[i] + tol.rtol[i] * y[i].abs().max(yn[i].abs()));
                q * q + yn[i] * 0.0
            };
            let mut acc = [0.0f64; 4];
            let body = n - n % 4;
            for i in 0..body {
                acc[i % 4] += sq(i);
            }
            for i in body..n {
                acc[0] += sq(i);
            }
            let want = (((acc[0] + acc[1]) + (acc[2] + acc[3])) / n as f64).sqrt();
            let got = tol.norm::<2, _>(h, &w, &k, &y, &yn).unwrap();
            assert_eq!(got.to_bits(), want.to_bits(), "n = {n}: {got} vs {want}");
            // the run-time-tableau path (one non-inlined copy) sums alike
            let run_time = tol.norm::<0, _>(h, &w, &k, &y, &yn).unwrap();
            assert_eq!(
                run_time.to_bits(),
                want.to_bits(),
                "n = {n}: {run_time} vs {want}"
            );
        }
    }
}
