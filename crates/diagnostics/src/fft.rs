//! FFT plans shared by the envelope and spectrum planners.
//!
//! rustfft's planner handles lengths with a large prime factor (e.g. the CWRU
//! record length 121 991 = 43 × 2837) by nested Rader steps, several times slower
//! per point than a power of two. For a length `n = p·m` with one prime factor
//! `p > 1000` coprime to `m`, this module builds instead the Good–Thomas
//! (prime-factor) algorithm of `m` and Bluestein's algorithm for `p` over a fast
//! `2^a 3^b` inner size — the same DFT, about twice as fast on such lengths.
//! Real input of odd length goes through the complex transform (realfft has no
//! half-length trick for odd lengths either); even lengths use realfft.

use std::sync::Arc;

use num_complex::Complex64;
use realfft::{RealFftPlanner, RealToComplex};
use rustfft::algorithm::{BluesteinsAlgorithm, GoodThomasAlgorithm};
use rustfft::{Fft, FftDirection, FftPlanner};

use crate::error::{DiagnosticsError, Result};

/// Largest prime factor of `n ≥ 2` and its multiplicity.
fn largest_prime_factor(mut n: usize) -> (usize, u32) {
    let mut best = (1, 0);
    let mut d = 2;
    while d * d <= n {
        let mut k = 0;
        while n % d == 0 {
            n /= d;
            k += 1;
        }
        if k > 0 {
            best = (d, k);
        }
        d += 1;
    }
    if n > 1 {
        best = (n, 1);
    }
    best
}

/// Smallest `2^a 3^b >= n`.
fn smooth_at_least(n: usize) -> usize {
    let mut best = usize::MAX;
    let mut p3 = 1usize;
    while p3 < 2 * n {
        let mut v = p3;
        while v < n {
            v *= 2;
        }
        best = best.min(v);
        p3 *= 3;
    }
    best
}

/// Cached complex and real FFT plans.
pub(crate) struct Plans {
    complex: FftPlanner<f64>,
    real: RealFftPlanner<f64>,
    cache: Vec<(usize, FftDirection, Arc<dyn Fft<f64>>)>,
    real_cache: Option<Arc<dyn RealToComplex<f64>>>,
    buf: Vec<Complex64>,
    scratch: Vec<Complex64>,
}

impl Plans {
    pub(crate) fn new() -> Self {
        Self {
            complex: FftPlanner::new(),
            real: RealFftPlanner::new(),
            cache: Vec::new(),
            real_cache: None,
            buf: Vec::new(),
            scratch: Vec::new(),
        }
    }

    /// A complex FFT of length `n` in direction `dir`.
    pub(crate) fn complex(&mut self, n: usize, dir: FftDirection) -> Arc<dyn Fft<f64>> {
        if let Some((_, _, f)) = self.cache.iter().find(|(l, d, _)| *l == n && *d == dir) {
            return Arc::clone(f);
        }
        let (p, k) = if n >= 2 {
            largest_prime_factor(n)
        } else {
            (1, 0)
        };
        let f: Arc<dyn Fft<f64>> = if p > 1000 && k == 1 {
            let inner = self.complex.plan_fft(smooth_at_least(2 * p - 1), dir);
            let blue: Arc<dyn Fft<f64>> = Arc::new(BluesteinsAlgorithm::new(p, inner));
            if p == n {
                blue
            } else {
                let m = self.complex.plan_fft(n / p, dir);
                Arc::new(GoodThomasAlgorithm::new(m, blue))
            }
        } else {
            self.complex.plan_fft(n, dir)
        };
        if self.cache.len() >= 8 {
            self.cache.remove(0);
        }
        self.cache.push((n, dir, Arc::clone(&f)));
        f
    }

    /// Forward DFT bins `0..=n/2` of the real signal `x` into `out`
    /// (`x` is used as work space and destroyed).
    pub(crate) fn forward_real(&mut self, x: &mut [f64], out: &mut Vec<Complex64>) -> Result<()> {
        let n = x.len();
        out.resize(n / 2 + 1, Complex64::default());
        if n % 2 == 0 {
            let plan = match &self.real_cache {
                Some(p) if p.len() == n => Arc::clone(p),
                _ => {
                    let p = self.real.plan_fft_forward(n);
                    self.real_cache = Some(Arc::clone(&p));
                    p
                }
            };
            self.scratch
                .resize(plan.get_scratch_len(), Complex64::default());
            plan.process_with_scratch(x, out, &mut self.scratch)
                .map_err(|_| DiagnosticsError::Internal {
                    reason: "FFT buffer size",
                })
        } else {
            let plan = self.complex(n, FftDirection::Forward);
            self.buf.clear();
            self.buf.extend(x.iter().map(|&v| Complex64::new(v, 0.0)));
            self.scratch
                .resize(plan.get_inplace_scratch_len(), Complex64::default());
            plan.process_with_scratch(&mut self.buf, &mut self.scratch);
            out.copy_from_slice(&self.buf[..n / 2 + 1]);
            Ok(())
        }
    }

    /// In-place forward complex DFT of `data`.
    pub(crate) fn forward_inplace(&mut self, data: &mut [Complex64]) {
        self.inplace(data, FftDirection::Forward);
    }

    /// In-place inverse complex DFT (unnormalised) of `data`.
    pub(crate) fn inverse_inplace(&mut self, data: &mut [Complex64]) {
        self.inplace(data, FftDirection::Inverse);
    }

    fn inplace(&mut self, data: &mut [Complex64], dir: FftDirection) {
        let plan = self.complex(data.len(), dir);
        self.scratch
            .resize(plan.get_inplace_scratch_len(), Complex64::default());
        plan.process_with_scratch(data, &mut self.scratch);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn factor_helpers() {
        assert_eq!(largest_prime_factor(121_991), (2837, 1));
        assert_eq!(largest_prime_factor(2 * 2837 * 2837), (2837, 2));
        assert_eq!(largest_prime_factor(1024), (2, 10));
        assert_eq!(smooth_at_least(5673), 5832); // 2^3 3^6
        assert_eq!(smooth_at_least(17), 18);
    }

    /// The special plans compute the DFT: against the O(n²) definition.
    #[test]
    fn special_plan_is_a_dft() {
        let n = 3 * 1009;
        let x: Vec<f64> = (0..n).map(|i| ((i * 37 % 101) as f64).sin()).collect();
        let mut plans = Plans::new();
        let mut out = Vec::new();
        plans.forward_real(&mut x.clone(), &mut out).unwrap();
        for k in [0usize, 1, 500, 1513] {
            let w = -2.0 * core::f64::consts::PI * k as f64 / n as f64;
            let d: Complex64 = x
                .iter()
                .enumerate()
                .map(|(i, &v)| v * Complex64::from_polar(1.0, w * i as f64))
                .sum();
            assert!((out[k] - d).norm() < 1e-9 * (1.0 + d.norm()), "bin {k}");
        }
    }
}
