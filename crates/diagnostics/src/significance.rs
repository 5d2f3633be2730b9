//! Significance of envelope-spectrum lines and of band kurtosis against stationary
//! Gaussian noise: the false-alarm rate of the diagnosis, stated and calibrated.
//!
//! ## The squared envelope spectrum of Gaussian noise
//!
//! The diagnosis's spectrum ([`crate::demodulation`]) is the **amplitude** spectrum of
//! the whole record's squared envelope `e = |y + iH{y}|²`, mean removed, with one
//! rectangular window and no averaging: `S[k] = 2|E[k]|/N`. For Gaussian noise `y`
//! through a band-pass, `e` is a stationary, mixing (chi-square, 2 dof) process, and
//! its periodogram bins away from 0 Hz are asymptotically independent and
//! exponentially distributed about their local mean `μ(f)` (Brillinger, *Time Series*,
//! 1981, th. 5.2.6; Antoni, "Cyclic spectral analysis of rolling-element bearing
//! signals: facts and fictions", *JSV* 304 (2007) 497–529, §5; Borghesani, Pennacchi,
//! Ricci, Chatterton, "Testing second order cyclostationarity in the squared envelope
//! spectrum of non-white vibration signals", *MSSP* 40 (2013) 38–55, who derive
//! this exponential law for the SES of Gaussian noise and set thresholds by its
//! quantiles). (With Welch averaging over `K` segments the power would be
//! Gamma(`K`, `μ/K`); the diagnosis does not average.) So
//!
//! ```text
//! P = S[k]²  ~  μ · Exp(1)          S[k] Rayleigh;  median(P) = ln 2 · μ
//! ```
//!
//! **Normalisation by a local median.** A line's level is `r = A / B`, `B` the median
//! of the `n` amplitude bins of its background window ([`crate::background`]), the
//! line's own bin among them. If `B` were the true median, `P(A > r B) = exp(−ln 2 ·
//! r²) = 2^{−r²}`. With `B` the sample median: for `r ≥ 1` the event puts `A` in the
//! window's upper half, so `B` is an order statistic of the `m = n − 1` other bins —
//! the `k`-th smallest, `k = (n + 1)/2`, for odd `n`. By Rényi's representation of
//! exponential order statistics (David & Nagaraja, *Order Statistics*, 3rd ed. 2003,
//! §2.5) the `k`-th smallest of `m` powers is `μ Σ_{i=1}^{k} E_i/(m − i + 1)`, `E_i`
//! iid Exp(1), independent of `A`, so ([`line_tail`])
//!
//! ```text
//! odd n:   P(A > r B) = E[exp(−r² P_(k)/μ)] = Π_{i=1}^{k} (m − i + 1) / (m − i + 1 + r²),    k = (n + 1)/2
//! even n:  P(A > r B) ≈ Π_{i=1}^{j} (m − i + 1) / (m − i + 1 + r²) · 2(m − j) / (2(m − j) + r²),   j = n/2
//! ```
//!
//! exact for odd `n`. For even `n` the median of amplitudes is the mean `(a + b)/2` of
//! the two middle ones, `a² = P_(j)`, `b² = P_(j+1)`; the second line replaces `B²` by
//! `(a² + b²)/2 = B² + (a − b)²/4` (the same representation gives its transform): a
//! lower bound of the tail, short of it by a relative `O(r² (a − b)²/a²) = O(r²/m²)`.
//! As `n → ∞` both tend to `2^{−r²}`; at `n = 55` (1 s records) and `r² = 10` the tail
//! is about twice that.
//!
//! ## The bins searched, family-wise
//!
//! A family (outer, inner, ball) is corroborated by two counted harmonics, or one and
//! two counted lines of its modulation ([`crate::diagnosis`]). The comb
//! ([`crate::lines::comb_fundamental_masked`]) chooses `f̂` among the `m` bins of
//! `f₀ (1 ± slip)`, then harmonic `h` is the largest bin within `±⌈h/2⌉` of `h f̂`
//! (`w_h = 2⌈h/2⌉ + 1` bins), each sideband likewise around its harmonic, the cage
//! line within `±1` bin (3 bins). Under noise each bin exceeds its line's threshold
//! with probability at most `p` (the per-bin tail above), bins of different lines are
//! distinct, and the event at `f̂` is contained in the union over the `m` candidates,
//! so (Bonferroni over the candidates and the pairs, [`FamilySearch::false_alarm`])
//!
//! ```text
//! P(family corroborated | noise) ≤ F(p) = m [ e₂(w) p² + Σ_h w_h e₂(v_h) p³ ]
//! ```
//!
//! `e₂` the second elementary symmetric sum (`Σ_{i<j} w_i w_j`), `v_h` the widths of
//! the modulation lines of harmonic `h`. The per-bin tail is set by `F(p*) = α`
//! ([`FamilySearch::bin_tail_for`]), and each line's threshold by
//! `line_tail(r², n) = p*` ([`ratio_sq_for_tail`]): the family's false-alarm rate is
//! at most `α` (default `1e-3`, [`crate::diagnosis::DiagnosisConfig::alpha`]). The
//! family's **p-value** is `F(p_needed)`, `p_needed` the tail of the weakest line its
//! best corroboration needs: the family is corroborated at `α` exactly when its
//! p-value is at most `α`. On a 10 s record at 12 kHz (6205, BPFO: `m = 43`,
//! `n ≈ 537`) the threshold is 10.2 dB; on a 1 s record (`m = 5`, `n = 55`) 9.8 dB.
//!
//! ## Band kurtosis
//!
//! The kurtosis `κ = ⟨y⁴⟩/⟨y²⟩²` of `n` samples of a stationary Gaussian process has
//! mean 3 and, for large `n`, variance
//!
//! ```text
//! var κ ≈ (24 / n) Σ_τ ρ(τ)⁴          (iid samples: 24/n)
//! ```
//!
//! `ρ` the autocorrelation of `y` (Lomnicki, "Tests for departure from normality in
//! the case of linear stochastic processes", *Metrika* 4 (1961) 37–62; Lobato &
//! Velasco, "A simple test of normality for time series", *Econometric Theory* 20
//! (2004) 671–689, who use it for the same test). With
//! `n_eff = n / Σ_{|τ| ≤ L} ρ(τ)⁴` (`ρ` estimated by FFT, `L` = [`kurtosis_lags`],
//! four correlation times `1/B` of a band `B` Hz wide) the one-sided statistic
//! `z = (κ − 3) / √(24/n_eff)` is compared with the standard normal tail
//! ([`KurtosisTest`], [`normal_tail`]). When the band is the kurtogram's maximum it was
//! chosen for its kurtosis among the kurtogram's `c` cells, so the p-value is
//! corrected by Bonferroni: `p = min(1, c (1 − Φ(z)))`. The band is **impulsive** at
//! `α` when `p ≤ α`; the test has size at most `α` for a band not chosen by kurtosis,
//! and at most `α` over the `c` cells for the kurtogram's (the normal approximation of
//! `κ` is slightly light in its upper tail for `n_eff` of a few thousand: its skewness
//! is `≈ √(216/n_eff)`; `tests/false_alarm.rs` measures the size).
//!
//! ## What a test measures
//!
//! `tests/false_alarm.rs` measures, on seeded Gaussian noise through a resonance, the
//! per-line law (the tails are uniform within the binomial interval) and each
//! family's false-alarm rate, which stays below `α`: the Bonferroni bound `F` counts
//! the comb candidates' overlapping windows separately and is conservative by a factor
//! 1.3 to 2 (at `α = 10⁻²`, 12 kHz, 1 s records, 2 000 records: `5.0·10⁻³` outer,
//! `6.0·10⁻³` inner, `7.5·10⁻³` ball).

use bearing_kinematics::{check, ParameterError};

/// `P(A > r B)` for an SES amplitude bin `A` of Gaussian noise and `B` the sample
/// median of the `n` bins of its background window, `A`'s own bin among them, bins
/// independent of one law; `ratio_sq = r²` (module docs: exact for odd `n`, a close
/// lower bound for even `n`). `n = 0` gives the limit `2^{−r²}` of a known median;
/// `n ≤ 2` (no other bin, or one) the window's median without `A`'s bin, `1/(1 + r²)`
/// at `n = 1` as for a single independent bin. 1 for `r² ≤ 0`.
pub fn line_tail(ratio_sq: f64, n: usize) -> f64 {
    if ratio_sq.is_nan() || ratio_sq <= 0.0 {
        return 1.0;
    }
    if n == 0 {
        return (-core::f64::consts::LN_2 * ratio_sq).exp();
    }
    let term = |a: f64| -(ratio_sq / a).ln_1p();
    if n <= 2 {
        return (0..n.div_ceil(2))
            .map(|i| term((n - i) as f64))
            .sum::<f64>()
            .exp();
    }
    let m = n - 1;
    let log: f64 = if n % 2 == 1 {
        (0..n.div_ceil(2)).map(|i| term((m - i) as f64)).sum()
    } else {
        let j = n / 2;
        (0..j).map(|i| term((m - i) as f64)).sum::<f64>() + term(2.0 * (m - j) as f64)
    };
    log.exp()
}

/// The `r²` at which [`line_tail`]`(r², n) = p`, for `p` in `(0, 1)` (bisection on
/// `ln r²` to a relative `1e-10`; the tail decreases in `r²`).
///
/// # Errors
/// [`ParameterError`] for `p` outside `(0, 1)`.
pub fn ratio_sq_for_tail(p: f64, n: usize) -> Result<f64, ParameterError> {
    check::in_range("p", p, f64::MIN_POSITIVE..1.0, "must lie in (0, 1)")?;
    // 2^{-r²} ≤ tail, so r² ≥ log2(1/p); and the tail is at most (n/(n/2 + r²))^{n/2}…
    // simply widen the upper end until it brackets.
    let mut lo = (1.0 / p).log2().max(1e-12);
    let mut hi = 2.0 * lo;
    while line_tail(hi, n) > p {
        lo = hi;
        hi *= 2.0;
        if !hi.is_finite() {
            return Ok(f64::MAX);
        }
    }
    while hi / lo - 1.0 > 1e-10 {
        let mid = (lo * hi).sqrt();
        if line_tail(mid, n) > p {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(hi)
}

/// The size of one family's search (module docs): its `m` comb candidates and the
/// coefficients of `F(p) = m (pairs · p² + triples · p³)`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct FamilySearch {
    /// Comb candidates `m`: the bins of `f₀ (1 ± slip)`.
    pub candidates: usize,
    /// `e₂(w)`: pairs of harmonic windows, bins².
    pub pairs: f64,
    /// `Σ_h w_h e₂(v_h)`: a harmonic and two of its modulation lines, bins³.
    pub triples: f64,
    /// `Σ_h w_h`: the bins a single harmonic may be found in, per candidate (for a
    /// family that cannot be corroborated at all, the threshold of one line).
    pub singles: f64,
}

impl FamilySearch {
    /// The search of a family with harmonic windows `harmonic_widths` (bins) and, per
    /// harmonic, the windows of its modulation lines `modulation_widths[h]`, over
    /// `candidates` comb candidates.
    pub fn new(
        candidates: usize,
        harmonic_widths: &[usize],
        modulation_widths: &[Vec<usize>],
    ) -> Self {
        let w: Vec<f64> = harmonic_widths.iter().map(|&x| x as f64).collect();
        let triples = w
            .iter()
            .zip(modulation_widths)
            .map(|(&wh, v)| {
                let v: Vec<f64> = v.iter().map(|&x| x as f64).collect();
                wh * e2(&v)
            })
            .sum();
        Self {
            candidates: candidates.max(1),
            pairs: e2(&w),
            triples,
            singles: w.iter().sum(),
        }
    }

    /// `F(p)`: the bound on the family's false-alarm rate when every searched bin
    /// exceeds its threshold with probability `p` (module docs), at most 1.
    pub fn false_alarm(&self, p: f64) -> f64 {
        let m = self.candidates as f64;
        let f = if self.pairs > 0.0 || self.triples > 0.0 {
            m * (self.pairs * p * p + self.triples * p * p * p)
        } else {
            m * self.singles * p
        };
        f.min(1.0)
    }

    /// The per-bin tail `p*` with `F(p*) = alpha` (bisection on `ln p`).
    pub fn bin_tail_for(&self, alpha: f64) -> f64 {
        let (mut lo, mut hi) = (1e-300_f64, 1.0_f64);
        if self.false_alarm(hi) <= alpha {
            return hi;
        }
        for _ in 0..200 {
            let mid = (lo * hi).sqrt();
            if self.false_alarm(mid) > alpha {
                hi = mid;
            } else {
                lo = mid;
            }
            if hi / lo - 1.0 < 1e-9 {
                break;
            }
        }
        lo
    }
}

/// Second elementary symmetric sum `Σ_{i<j} x_i x_j`.
fn e2(x: &[f64]) -> f64 {
    let s: f64 = x.iter().sum();
    let q: f64 = x.iter().map(|v| v * v).sum();
    0.5 * (s * s - q)
}

/// The one-sided test of band kurtosis above 3 (module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct KurtosisTest {
    /// Non-excess kurtosis of the band-passed signal.
    pub kurtosis: f64,
    /// Effective number of independent samples `n / Σ_τ ρ(τ)⁴`.
    pub effective_samples: f64,
    /// `z = (κ − 3) / √(24 / n_eff)`.
    pub z: f64,
    /// Bands the band was chosen among by its kurtosis (the kurtogram's cells; 1 for a
    /// band not chosen by kurtosis).
    pub bands: usize,
    /// Bonferroni-corrected one-sided p-value `min(1, bands · (1 − Φ(z)))`.
    pub p_value: f64,
}

/// Lags of the autocorrelation that [`KurtosisTest::of`] sums: `4 fs / B` for a band
/// `B` Hz wide (the band-pass's correlation time is about `1/B`; at `4/B` its
/// autocorrelation, to the fourth power, is negligible), at least 8.
pub fn kurtosis_lags(fs: f64, bandwidth_hz: f64) -> usize {
    let lags = (4.0 * fs / bandwidth_hz.max(f64::MIN_POSITIVE)).ceil();
    if lags.is_finite() {
        (lags as usize).max(8)
    } else {
        8
    }
}

/// Samples of the band-passed signal whose autocorrelation [`KurtosisTest::of`]
/// estimates (`2¹⁶`: the relative error of `Σ ρ⁴` is then a few percent).
pub const KURTOSIS_ACF_SAMPLES: usize = 1 << 16;

impl KurtosisTest {
    /// The test of `kurtosis` computed from `y` (the band-passed signal), chosen among
    /// `bands` bands by its kurtosis: `n_eff` from `y`'s autocorrelation up to lag
    /// `max_lag` (biased estimate by FFT over the first [`KURTOSIS_ACF_SAMPLES`]
    /// samples; `Σ_τ ρ(τ)⁴` over `|τ| ≤ max_lag`).
    pub fn of(y: &[f64], kurtosis: f64, max_lag: usize, bands: usize) -> Self {
        let n = y.len();
        let sum4 = fourth_power_acf_sum(&y[..n.min(KURTOSIS_ACF_SAMPLES)], max_lag);
        let effective_samples = n as f64 / sum4;
        let z = (kurtosis - 3.0) / (24.0 / effective_samples).sqrt();
        let bands = bands.max(1);
        let p = if z.is_nan() { 1.0 } else { normal_tail(z) };
        Self {
            kurtosis,
            effective_samples,
            z,
            bands,
            p_value: (bands as f64 * p).min(1.0),
        }
    }

    /// `true` if the kurtosis is significantly above 3 at size `alpha`.
    pub fn significant(&self, alpha: f64) -> bool {
        self.p_value <= alpha
    }
}

/// `Σ_{|τ| ≤ max_lag} ρ(τ)⁴` of `y` (biased autocorrelation, mean removed, by FFT of
/// `y` zero-padded to at least twice its length); 1 for a constant or empty `y`.
fn fourth_power_acf_sum(y: &[f64], max_lag: usize) -> f64 {
    let n = y.len();
    if n < 2 {
        return 1.0;
    }
    let mean = y.iter().sum::<f64>() / n as f64;
    let m = crate::fft::smooth_at_least(2 * n);
    let mut padded = vec![0.0; m];
    for (p, v) in padded.iter_mut().zip(y) {
        *p = v - mean;
    }
    let mut plans = crate::fft::Plans::new();
    let Ok(half) = plans.forward_real(&padded) else {
        return 1.0;
    };
    for c in half.iter_mut() {
        *c = num_complex::Complex64::new(c.norm_sqr(), 0.0);
    }
    let Ok(acf) = plans.inverse_real(m) else {
        return 1.0;
    };
    let c0 = acf[0];
    if c0 <= 0.0 || !c0.is_finite() {
        return 1.0;
    }
    1.0 + 2.0
        * acf[1..=max_lag.min(n - 1)]
            .iter()
            .map(|c| (c / c0).powi(4))
            .sum::<f64>()
}

/// `1 − Φ(z)`, the standard normal upper tail (`erfc(z/√2)/2`, by the continued
/// fraction of Numerical Recipes' `erfcc`, relative error below 1.2e-7).
pub fn normal_tail(z: f64) -> f64 {
    let x = z / core::f64::consts::SQRT_2;
    0.5 * erfc(x)
}

fn erfc(x: f64) -> f64 {
    let z = x.abs();
    let t = 1.0 / (1.0 + 0.5 * z);
    let poly = -z * z - 1.265_512_23
        + t * (1.000_023_68
            + t * (0.374_091_96
                + t * (0.096_784_18
                    + t * (-0.186_288_06
                        + t * (0.278_868_07
                            + t * (-1.135_203_98
                                + t * (1.488_515_87 + t * (-0.822_152_23 + t * 0.170_872_77))))))));
    let r = t * poly.exp();
    if x >= 0.0 {
        r
    } else {
        2.0 - r
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The product form tends to `2^{−r²}` and is exact at `n = 1` (the median is the
    /// one bin: `P(Y > r² X) = 1/(1 + r²)` for independent Exp(1) `X`, `Y`).
    #[test]
    fn tail_limits() {
        assert!((line_tail(3.0, 1) - 0.25).abs() < 1e-15);
        let r2 = 10.0;
        let big = line_tail(r2, 100_001);
        assert!((big / 2f64.powf(-r2) - 1.0).abs() < 1e-3, "{big}");
        assert_eq!(line_tail(0.0, 10), 1.0);
        for n in [1, 2, 3, 21, 54, 55, 537] {
            let p = 1e-4;
            let r2 = ratio_sq_for_tail(p, n).unwrap();
            assert!((line_tail(r2, n) / p - 1.0).abs() < 1e-8);
        }
        assert!(ratio_sq_for_tail(0.0, 3).is_err());
        assert!(ratio_sq_for_tail(1.0, 3).is_err());
    }

    /// `F(p*) = α` against its closed form: with no modulation `F(p) = m e₂(w) p²`, so
    /// `p* = √(α / (m e₂(w)))`; with modulation the cubic's root, checked by
    /// substitution. The thresholds of the module docs follow.
    #[test]
    fn family_threshold() {
        // BPFO on a 10 s record: 43 candidates, windows 3, 3, 5; no modulation.
        let s = FamilySearch::new(43, &[3, 3, 5], &[vec![], vec![], vec![]]);
        assert_eq!(s.pairs, 39.0);
        let p = s.bin_tail_for(1e-3);
        let closed = (1e-3 / (43.0 * 39.0_f64)).sqrt();
        assert!((p / closed - 1.0).abs() < 1e-8, "{p} {closed}");
        let db = 10.0 * ratio_sq_for_tail(p, 537).unwrap().log10();
        // above the known-median limit 10 log10(log2(1/p*)), by less than 0.2 dB
        let limit = 10.0 * (1.0 / p).log2().log10();
        assert!(db > limit && db - limit < 0.2, "{db} {limit}");
        let s1 = FamilySearch::new(5, &[3, 3, 5], &[vec![], vec![], vec![]]);
        let db1 = 10.0
            * ratio_sq_for_tail(s1.bin_tail_for(1e-3), 55)
                .unwrap()
                .log10();
        println!("thresholds: 10 s {db:.2} dB, 1 s {db1:.2} dB");
        // inner race: sidebands ±1 around each harmonic (windows 3, 3, 5)
        let m = FamilySearch::new(43, &[3, 3, 5], &[vec![3, 3], vec![3, 3], vec![5, 5]]);
        assert_eq!(m.triples, 3.0 * 9.0 + 3.0 * 9.0 + 5.0 * 25.0);
        let pm = m.bin_tail_for(1e-3);
        let f = 43.0 * (39.0 * pm * pm + m.triples * pm * pm * pm);
        assert!((f / 1e-3 - 1.0).abs() < 1e-6, "{f}");
        assert_eq!(m.false_alarm(1.0), 1.0);
    }

    /// The product form against a direct simulation of its definition: a window of
    /// `n` amplitudes `√E`, `E` iid Exp(1) (SplitMix64 uniforms by inversion), its
    /// first the line, `P(A > r · median)` for `r² = 3`; odd `n = 5`: `4/7 · 3/6 · 2/5 =
    /// 0.114286` exactly; even `n = 40` (the median the mean of the middle two), the
    /// approximation of the module docs, short by `O(r²/m²)` ≈ 0.2 %; at `n = 6` it is
    /// 5 % short (`5/8 · 4/7 · 3/6 · 4/7 = 0.10204` against 0.1079 simulated), which is
    /// why the diagnosis's windows (20 bins or more) are where it is used. 200 000 draws
    /// each, tolerance 4 standard errors (about 2.8e-3).
    #[test]
    fn tail_matches_its_definition() {
        assert!((line_tail(3.0, 5) - 4.0 / 7.0 * 3.0 / 6.0 * 2.0 / 5.0).abs() < 1e-15);
        assert!((line_tail(3.0, 6) - 5.0 / 8.0 * 4.0 / 7.0 * 3.0 / 6.0 * 4.0 / 7.0).abs() < 1e-15);
        let mut state = 0x1234_5678_u64;
        let mut exp1 = || {
            state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = state;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^= z >> 31;
            let u = ((z >> 11) as f64 + 0.5) / (1u64 << 53) as f64;
            -u.ln()
        };
        let draws = 200_000;
        for n in [5usize, 40] {
            let closed = line_tail(3.0, n);
            let mut hits = 0usize;
            for _ in 0..draws {
                let w: Vec<f64> = (0..n).map(|_| exp1().sqrt()).collect();
                let line = w[0];
                let mut sorted = w;
                sorted.sort_by(f64::total_cmp);
                let median = if n % 2 == 1 {
                    sorted[n / 2]
                } else {
                    0.5 * (sorted[n / 2 - 1] + sorted[n / 2])
                };
                if line * line > 3.0 * median * median {
                    hits += 1;
                }
            }
            let p = hits as f64 / draws as f64;
            let se = (closed * (1.0 - closed) / draws as f64).sqrt();
            assert!((p - closed).abs() < 4.0 * se, "n = {n}: {p} {closed}");
        }
    }

    #[test]
    fn normal_tail_values() {
        // Φ(−1.959964) = 0.025, Φ(−3.090232) = 0.001 (tables).
        assert!((normal_tail(1.959_964) - 0.025).abs() < 1e-7);
        assert!((normal_tail(3.090_232) - 0.001).abs() < 1e-8);
        assert!((normal_tail(0.0) - 0.5).abs() < 1e-7);
        assert!((normal_tail(-1.959_964) - 0.975).abs() < 1e-7);
    }
}
