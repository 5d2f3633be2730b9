//! Butterworth design as second-order sections, causal and zero-phase filtering.
//!
//! # Design ([`butter`])
//!
//! The same algorithm, step by step, as `scipy.signal.butter(N, Wn, btype, fs=fs,
//! output='sos')` (SciPy ≥ 1.2), so that coefficients agree to about 1e-14:
//!
//! 1. analog prototype (`buttap`): no zeros, poles `p_m = -exp(iπm/(2N))`,
//!    `m = -N+1, -N+3, …, N-1`, gain 1;
//! 2. pre-warping of the edges: `Wn = 2 f / fs` and `ω = 4 tan(π Wn / 2)`
//!    (bilinear transform with SciPy's internal `fs = 2`);
//! 3. frequency transformation `lp2lp_zpk`, `lp2hp_zpk`, `lp2bp_zpk`
//!    (`ω0 = √(ω_lo ω_hi)`, `bw = ω_hi − ω_lo`) or `lp2bs_zpk`;
//! 4. bilinear transform `z = (4 + s)/(4 − s)`, zeros at infinity moved to `z = −1`;
//! 5. `zpk2sos` with `pairing='nearest'`: poles closest to the unit circle go to the
//!    *last* section, each paired with its nearest zero; the overall gain multiplies
//!    the numerator of the *first* section.
//!
//! A band-pass or band-stop of order `N` thus has order `2N` and `N` sections; a
//! low- or high-pass has `ceil(N/2)` sections.
//!
//! # Filtering
//!
//! Each section is run in transposed direct form II, as SciPy's `sosfilt`:
//!
//! ```text
//! y[n]  = b0 x[n] + z0
//! z0   <- b1 x[n] − a1 y[n] + z1
//! z1   <- b2 x[n] − a2 y[n]
//! ```
//!
//! [`sosfilt_zi`] gives the state of the step response's steady state (SciPy's
//! `sosfilt_zi`), and [`sosfiltfilt`] is SciPy's `sosfiltfilt(sos, x)` with
//! `padtype='odd'`: the signal is extended at both ends by `padlen` samples of its
//! point reflection (`2 x[0] − x[padlen..1]`, `2 x[n−1] − x[n−2..n−1−padlen]`),
//! filtered forward with initial state `zi · ext[0]`, then backward with
//! `zi · y[last]`, and the extension is cut off. The default
//! `padlen = 3 (2 n_sections + 1 − min(#{b2 = 0}, #{a2 = 0}))` ([`Sos::default_padlen`]),
//! and a signal must be strictly longer than `padlen`.
//!
//! ```
//! use diagnostics::filter::{butter, sosfiltfilt, sosfreqz, BandType};
//! # fn main() -> Result<(), diagnostics::DiagnosticsError> {
//! let fs = 12_000.0;
//! let sos = butter(4, BandType::Bandpass(2_000.0, 4_000.0), fs)?;
//! assert_eq!(sos.len(), 4);
//! // −3.01 dB (|H| = 1/√2) at both edges.
//! let h = sosfreqz(&sos, &[2_000.0, 4_000.0], fs);
//! assert!((h[0].norm() - 0.5f64.sqrt()).abs() < 1e-9);
//! let x: Vec<f64> = (0..1000).map(|i| (i as f64 * 0.3).sin()).collect();
//! let y = sosfiltfilt(&sos, &x)?;
//! assert_eq!(y.len(), x.len());
//! # Ok(())
//! # }
//! ```

use core::f64::consts::PI;
use num_complex::Complex64;

use bearing_kinematics::check;

use crate::error::{check_finite, check_signal, DiagnosticsError, Result};

/// Largest Butterworth order accepted by [`butter`].
pub const MAX_ORDER: usize = 24;

/// A cascade of second-order sections `[b0, b1, b2, a0, a1, a2]` with `a0 = 1`,
/// laid out as SciPy's `sos` array (one row per section).
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Sos {
    sections: Vec<[f64; 6]>,
}

impl Sos {
    /// Builds a cascade from its rows.
    ///
    /// # Errors
    /// [`DiagnosticsError::InvalidSos`] if there is no section, a coefficient is not
    /// finite or a section has `a0 ≠ 1` (SciPy's requirement too).
    pub fn new(sections: Vec<[f64; 6]>) -> Result<Self> {
        if sections.is_empty() {
            return Err(DiagnosticsError::InvalidSos {
                reason: "no section",
            });
        }
        if sections.iter().flatten().any(|c| !c.is_finite()) {
            return Err(DiagnosticsError::InvalidSos {
                reason: "non-finite coefficient",
            });
        }
        if sections.iter().any(|s| s[3] != 1.0) {
            return Err(DiagnosticsError::InvalidSos {
                reason: "a0 (column 3) must be 1 in every section",
            });
        }
        Ok(Self { sections })
    }

    /// The rows `[b0, b1, b2, 1, a1, a2]`.
    pub fn sections(&self) -> &[[f64; 6]] {
        &self.sections
    }

    /// Number of sections.
    pub fn len(&self) -> usize {
        self.sections.len()
    }

    /// Always `false`: a valid cascade has at least one section.
    pub fn is_empty(&self) -> bool {
        self.sections.is_empty()
    }

    /// SciPy's default `padlen` for `sosfiltfilt`:
    /// `3 (2 n + 1 − min(#{b2 = 0}, #{a2 = 0}))`.
    pub fn default_padlen(&self) -> usize {
        let n = self.sections.len();
        let zb = self.sections.iter().filter(|s| s[2] == 0.0).count();
        let za = self.sections.iter().filter(|s| s[5] == 0.0).count();
        3 * (2 * n + 1 - zb.min(za))
    }
}

/// The kind of Butterworth filter and its edge frequencies in Hz.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum BandType {
    /// Low-pass with cut-off (−3.01 dB) frequency in Hz.
    Lowpass(f64),
    /// High-pass with cut-off frequency in Hz.
    Highpass(f64),
    /// Band-pass between two edges `(low, high)` in Hz.
    Bandpass(f64, f64),
    /// Band-stop between two edges `(low, high)` in Hz.
    Bandstop(f64, f64),
}

/// `order` if it lies in `1..=MAX_ORDER`.
pub(crate) fn check_order(order: usize) -> Result<usize> {
    if order == 0 || order > MAX_ORDER {
        return Err(DiagnosticsError::InvalidOrder {
            order,
            max: MAX_ORDER,
        });
    }
    Ok(order)
}

fn check_edge(name: &'static str, f: f64, fs: f64) -> Result<f64> {
    if f.is_finite() && f > 0.0 && f < fs / 2.0 {
        Ok(f)
    } else {
        Err(DiagnosticsError::InvalidFrequency {
            name,
            value: f,
            nyquist: fs / 2.0,
            extra: "",
        })
    }
}

/// Designs a digital Butterworth filter as second-order sections, exactly as
/// `scipy.signal.butter(order, edges, btype, fs=fs, output='sos')`.
///
/// `order` is the prototype order `N` (band filters have order `2N`).
///
/// # Errors
/// [`DiagnosticsError::InvalidOrder`] if `order` is 0 or above [`MAX_ORDER`];
/// [`DiagnosticsError::Parameter`] for a non-finite or non-positive `fs`;
/// [`DiagnosticsError::InvalidFrequency`] if an edge is not in `(0, fs/2)` or the
/// band edges are not increasing.
pub fn butter(order: usize, band: BandType, fs: f64) -> Result<Sos> {
    let (z, p, k) = butter_zpk(order, band, fs)?;
    Sos::new(zpk2sos(z, p, k)?)
}

/// Zeros, poles and gain of the digital filter (SciPy's `output='zpk'`).
fn butter_zpk(
    order: usize,
    band: BandType,
    fs: f64,
) -> Result<(Vec<Complex64>, Vec<Complex64>, f64)> {
    check_order(order)?;
    check::positive("fs", fs)?;
    let warp = |f: f64| 4.0 * (PI * (2.0 * f / fs) / 2.0).tan();
    let edges = |lo: f64, hi: f64| -> Result<(f64, f64)> {
        let lo = check_edge("low", lo, fs)?;
        let hi = check_edge("high", hi, fs)?;
        if lo >= hi {
            return Err(DiagnosticsError::InvalidFrequency {
                name: "high",
                value: hi,
                nyquist: fs / 2.0,
                extra: " and exceed the low edge",
            });
        }
        let (wl, wh) = (warp(lo), warp(hi));
        Ok(((wl * wh).sqrt(), wh - wl))
    };
    // Analog prototype.
    let n = order as f64;
    let proto: Vec<Complex64> = (0..order)
        .map(|i| {
            let m = -n + 1.0 + 2.0 * i as f64;
            // NumPy evaluates `1j*pi*m/(2N)` as a complex division, i.e. a
            // multiplication by the reciprocal `1/(2N)`; rounding alike keeps the
            // tie-breaks of the pole pairing identical to SciPy's.
            -Complex64::new(0.0, (PI * m) * (1.0 / (2.0 * n))).exp()
        })
        .collect();
    let one = Complex64::new(1.0, 0.0);
    let prod_neg = |v: &[Complex64]| v.iter().fold(one, |acc, &p| acc * -p);
    let (z, p, k): (Vec<Complex64>, Vec<Complex64>, f64) = match band {
        BandType::Lowpass(f) => {
            let wo = warp(check_edge("cutoff", f, fs)?);
            let p = proto.iter().map(|&p| p * wo).collect();
            (Vec::new(), p, wo.powi(order as i32))
        }
        BandType::Highpass(f) => {
            let wo = warp(check_edge("cutoff", f, fs)?);
            let k = (one / prod_neg(&proto)).re;
            let p = proto
                .iter()
                .map(|&p| cdiv(Complex64::new(wo, 0.0), p))
                .collect();
            (vec![Complex64::new(0.0, 0.0); order], p, k)
        }
        BandType::Bandpass(lo, hi) => {
            let (wo, bw) = edges(lo, hi)?;
            let lp: Vec<Complex64> = proto.iter().map(|&p| p * bw / 2.0).collect();
            let p = shift_pairs(&lp, wo);
            (
                vec![Complex64::new(0.0, 0.0); order],
                p,
                bw.powi(order as i32),
            )
        }
        BandType::Bandstop(lo, hi) => {
            let (wo, bw) = edges(lo, hi)?;
            let k = (one / prod_neg(&proto)).re;
            let hp: Vec<Complex64> = proto
                .iter()
                .map(|&p| cdiv(Complex64::new(bw / 2.0, 0.0), p))
                .collect();
            let p = shift_pairs(&hp, wo);
            let mut z = vec![Complex64::new(0.0, wo); order];
            z.extend(vec![Complex64::new(0.0, -wo); order]);
            (z, p, k)
        }
    };
    // Bilinear transform with fs2 = 2 * 2.
    let fs2 = Complex64::new(4.0, 0.0);
    let degree = p.len() - z.len();
    let k = k
        * (z.iter().fold(one, |a, &v| a * (fs2 - v)) / p.iter().fold(one, |a, &v| a * (fs2 - v)))
            .re;
    let mut zz: Vec<Complex64> = z.iter().map(|&v| cdiv(fs2 + v, fs2 - v)).collect();
    zz.resize(zz.len() + degree, Complex64::new(-1.0, 0.0));
    let pz: Vec<Complex64> = p.iter().map(|&v| cdiv(fs2 + v, fs2 - v)).collect();
    Ok((zz, pz, k))
}

/// `[v + √(v² − ω0²)…, v − √(v² − ω0²)…]`, the shift of SciPy's `lp2bp_zpk`/`lp2bs_zpk`.
fn shift_pairs(v: &[Complex64], wo: f64) -> Vec<Complex64> {
    let w2 = wo * wo;
    let plus = v.iter().map(|&x| x + csqrt(x * x - w2));
    let minus = v.iter().map(|&x| x - csqrt(x * x - w2));
    plus.chain(minus).collect()
}

/// Principal complex square root by the C99 `csqrt` formula (as NumPy), which
/// rounds differently from the polar form and decides near-ties in the pairing.
fn csqrt(z: Complex64) -> Complex64 {
    let (a, b) = (z.re, z.im);
    if a == 0.0 && b == 0.0 {
        return Complex64::new(0.0, b);
    }
    let t = ((a.abs() + a.hypot(b)) * 0.5).sqrt();
    if a >= 0.0 {
        Complex64::new(t, b / (2.0 * t))
    } else {
        Complex64::new(b.abs() / (2.0 * t), t.copysign(b))
    }
}

/// Complex division by Smith's algorithm with a reciprocal scale, exactly as
/// NumPy's `complex128` division loop.
fn cdiv(n: Complex64, d: Complex64) -> Complex64 {
    if d.re.abs() >= d.im.abs() {
        let rat = d.im / d.re;
        let scl = 1.0 / (d.re + d.im * rat);
        Complex64::new((n.re + n.im * rat) * scl, (n.im - n.re * rat) * scl)
    } else {
        let rat = d.re / d.im;
        let scl = 1.0 / (d.im + d.re * rat);
        Complex64::new((n.re * rat + n.im) * scl, (n.im * rat - n.re) * scl)
    }
}

/// `|z|` as NumPy's SIMD `absolute` for `complex128` computes it:
/// `max · √(fma(r, r, 1))`, `r = min/max` of `|re|, |im|`. The pairing compares
/// such magnitudes, and exact ties (poles mirrored about `fs/4`, e.g. the band
/// 2–4 kHz at 12 kHz) are broken by their rounding.
fn np_abs(z: Complex64) -> f64 {
    let (a, b) = (z.re.abs(), z.im.abs());
    let (large, small) = if a >= b { (a, b) } else { (b, a) };
    if large == 0.0 || small.is_infinite() {
        return large.max(small);
    }
    let r = small / large;
    r.mul_add(r, 1.0).sqrt() * large
}

/// SciPy's `_cplxreal`: complex values (one per conjugate pair, positive imaginary
/// part, sorted by real part then |imag|), followed by the real values, sorted.
fn cplxreal(mut z: Vec<Complex64>) -> Result<Vec<Complex64>> {
    let tol = 100.0 * f64::EPSILON;
    z.sort_by(|a, b| {
        a.re.total_cmp(&b.re)
            .then_with(|| a.im.abs().total_cmp(&b.im.abs()))
    });
    let is_real = |c: &Complex64| c.im.abs() <= tol * np_abs(*c);
    let zr: Vec<Complex64> = z
        .iter()
        .filter(|c| is_real(c))
        .map(|c| Complex64::new(c.re, 0.0))
        .collect();
    let mut zp: Vec<Complex64> = z
        .iter()
        .filter(|c| !is_real(c) && c.im > 0.0)
        .copied()
        .collect();
    let mut zn: Vec<Complex64> = z
        .iter()
        .filter(|c| !is_real(c) && c.im < 0.0)
        .copied()
        .collect();
    let unmatched = DiagnosticsError::InvalidSos {
        reason: "complex value without matching conjugate",
    };
    if zp.len() != zn.len() {
        return Err(unmatched);
    }
    // Runs of (nearly) equal real parts are sorted by |imag|.
    let mut start = 0;
    while start < zp.len() {
        let mut stop = start + 1;
        while stop < zp.len() && zp[stop].re - zp[stop - 1].re <= tol * np_abs(zp[stop - 1]) {
            stop += 1;
        }
        if stop - start > 1 {
            let key = |c: &Complex64, d: &Complex64| c.im.abs().total_cmp(&d.im.abs());
            zp[start..stop].sort_by(key);
            zn[start..stop].sort_by(key);
        }
        start = stop;
    }
    let mut out = Vec::with_capacity(zp.len() + zr.len());
    for (a, b) in zp.iter().zip(&zn) {
        if np_abs(a - b.conj()) > tol * np_abs(*b) {
            return Err(unmatched);
        }
        out.push((a + b.conj()) / 2.0);
    }
    out.extend(zr);
    Ok(out)
}

#[derive(Clone, Copy, PartialEq)]
enum Which {
    Real,
    Complex,
    Any,
}

/// SciPy's `_nearest_real_complex_idx`.
fn nearest(from: &[Complex64], to: Complex64, which: Which) -> Result<usize> {
    let mut order: Vec<usize> = (0..from.len()).collect();
    order.sort_by(|&a, &b| np_abs(from[a] - to).total_cmp(&np_abs(from[b] - to)));
    order
        .into_iter()
        .find(|&i| match which {
            Which::Any => true,
            Which::Real => from[i].im == 0.0,
            Which::Complex => from[i].im != 0.0,
        })
        .ok_or(DiagnosticsError::InvalidSos {
            reason: "pole/zero pairing found no zero of the needed kind",
        })
}

/// Index of the value closest to the unit circle (first one on ties, as `argmin`).
fn idx_worst(p: &[Complex64], candidates: impl Iterator<Item = usize>) -> Option<usize> {
    let mut best: Option<(usize, f64)> = None;
    for i in candidates {
        let d = (1.0 - np_abs(p[i])).abs();
        if best.is_none_or(|(_, bd)| d < bd) {
            best = Some((i, d));
        }
    }
    best.map(|(i, _)| i)
}

/// One section from up to two zeros and two poles (SciPy's `_single_zpksos`, k = 1).
fn single_section(z: &[Complex64], p: &[Complex64]) -> [f64; 6] {
    fn poly(r: &[Complex64]) -> Vec<f64> {
        match r {
            [] => vec![1.0],
            [a] => vec![1.0, (-a).re],
            [a, b] => vec![1.0, ((-a) + (-b)).re, ((-a) * (-b)).re],
            _ => unreachable!("at most two roots per section"),
        }
    }
    let (b, a) = (poly(z), poly(p));
    let mut s = [0.0; 6];
    s[3 - b.len()..3].copy_from_slice(&b);
    s[6 - a.len()..6].copy_from_slice(&a);
    s
}

/// SciPy's `zpk2sos(z, p, k, pairing='nearest')` for digital filters.
fn zpk2sos(mut z: Vec<Complex64>, mut p: Vec<Complex64>, k: f64) -> Result<Vec<[f64; 6]>> {
    let zero = Complex64::new(0.0, 0.0);
    if z.is_empty() && p.is_empty() {
        return Ok(vec![[k, 0.0, 0.0, 1.0, 0.0, 0.0]]);
    }
    while p.len() < z.len() {
        p.push(zero);
    }
    while z.len() < p.len() {
        z.push(zero);
    }
    let n_sections = p.len().div_ceil(2);
    if p.len() % 2 == 1 {
        p.push(zero);
        z.push(zero);
    }
    let mut z = cplxreal(z)?;
    let mut p = cplxreal(p)?;
    let mut sos = vec![[0.0; 6]; n_sections];
    let real = |c: &Complex64| c.im == 0.0;
    for si in (0..n_sections).rev() {
        let Some(i1) = idx_worst(&p, 0..p.len()) else {
            return Err(DiagnosticsError::InvalidSos {
                reason: "ran out of poles while pairing",
            });
        };
        let p1 = p.remove(i1);
        let real_p = p.iter().filter(|c| real(c)).count();
        let real_z = z.iter().filter(|c| real(c)).count();
        if real(&p1) && real_p == 0 {
            let z1 = z.remove(nearest(&z, p1, Which::Real)?);
            sos[si] = single_section(&[z1, zero], &[p1, zero]);
        } else if p.len() + 1 == z.len() && !real(&p1) && real_p == 1 && real_z == 1 {
            let z1 = z.remove(nearest(&z, p1, Which::Complex)?);
            sos[si] = single_section(&[z1, z1.conj()], &[p1, p1.conj()]);
        } else {
            let p2 = if real(&p1) {
                let reals: Vec<usize> = (0..p.len()).filter(|&i| real(&p[i])).collect();
                let i2 = idx_worst(&p, reals.into_iter()).ok_or(DiagnosticsError::InvalidSos {
                    reason: "no real pole left to pair",
                })?;
                p.remove(i2)
            } else {
                p1.conj()
            };
            if z.is_empty() {
                sos[si] = single_section(&[], &[p1, p2]);
            } else {
                let z1 = z.remove(nearest(&z, p1, Which::Any)?);
                if !real(&z1) {
                    sos[si] = single_section(&[z1, z1.conj()], &[p1, p2]);
                } else if z.is_empty() {
                    sos[si] = single_section(&[z1], &[p1, p2]);
                } else {
                    let z2 = z.remove(nearest(&z, p1, Which::Real)?);
                    sos[si] = single_section(&[z1, z2], &[p1, p2]);
                }
            }
        }
    }
    for c in &mut sos[0][..3] {
        *c *= k;
    }
    Ok(sos)
}

/// Runs the cascade over `samples` (in the iterator's order), updating `state`.
///
/// Cascades of up to 8 sections run with their coefficients and state in fixed-size
/// local arrays, which the compiler keeps in registers (about 3× faster than
/// through the slices); the arithmetic is the same.
fn run_cascade<'a>(
    sections: &[[f64; 6]],
    state: &mut [[f64; 2]],
    samples: impl Iterator<Item = &'a mut f64>,
) {
    match sections.len() {
        1 => run_fixed::<1>(sections, state, samples),
        2 => run_fixed::<2>(sections, state, samples),
        3 => run_fixed::<3>(sections, state, samples),
        4 => run_fixed::<4>(sections, state, samples),
        5 => run_fixed::<5>(sections, state, samples),
        6 => run_fixed::<6>(sections, state, samples),
        7 => run_fixed::<7>(sections, state, samples),
        8 => run_fixed::<8>(sections, state, samples),
        _ => {
            for v in samples {
                *v = step(sections, state, *v);
            }
        }
    }
}

/// One sample through every section (transposed direct form II).
#[inline(always)]
fn step(sections: &[[f64; 6]], state: &mut [[f64; 2]], mut x: f64) -> f64 {
    for (s, z) in sections.iter().zip(state.iter_mut()) {
        let y = s[0] * x + z[0];
        z[0] = s[1] * x - s[4] * y + z[1];
        z[1] = s[2] * x - s[5] * y;
        x = y;
    }
    x
}

fn run_fixed<'a, const K: usize>(
    sections: &[[f64; 6]],
    state: &mut [[f64; 2]],
    samples: impl Iterator<Item = &'a mut f64>,
) {
    let sec: [[f64; 6]; K] = core::array::from_fn(|i| sections[i]);
    let mut z: [[f64; 2]; K] = core::array::from_fn(|i| state[i]);
    for v in samples {
        *v = step(&sec, &mut z, *v);
    }
    state.copy_from_slice(&z);
}

/// Filters `x` in place through the cascade (SciPy's `sosfilt`).
///
/// `zi`, if given, is the initial state (one `[z0, z1]` per section, SciPy's
/// `zi` layout) and holds the final state on return; `None` starts from rest.
///
/// # Errors
/// [`DiagnosticsError::NonFinite`] for a non-finite sample (x is then untouched);
/// [`DiagnosticsError::LengthMismatch`] if `zi` does not have one row per section.
pub fn sosfilt(sos: &Sos, x: &mut [f64], zi: Option<&mut [[f64; 2]]>) -> Result<()> {
    check_finite("x", x)?;
    match zi {
        Some(state) => {
            if state.len() != sos.len() {
                return Err(DiagnosticsError::LengthMismatch {
                    name: "zi",
                    len: state.len(),
                    expected: sos.len(),
                });
            }
            check_finite("zi", state.as_flattened())?;
            run_cascade(&sos.sections, state, x.iter_mut());
        }
        None => {
            let mut state = vec![[0.0; 2]; sos.len()];
            run_cascade(&sos.sections, &mut state, x.iter_mut());
        }
    }
    Ok(())
}

/// Initial state of each section for the steady state of a unit step
/// (SciPy's `sosfilt_zi`: `lfilter_zi` of each section times the DC gain of the
/// sections before it). Multiply by `x[0]` to start a filter without transient.
pub fn sosfilt_zi(sos: &Sos) -> Vec<[f64; 2]> {
    let mut scale = 1.0;
    sos.sections
        .iter()
        .map(|s| {
            let (b0, b1, b2, a1, a2) = (s[0], s[1], s[2], s[4], s[5]);
            // (I − Aᵀ) zi = B with I − Aᵀ = [[1 + a1, −1], [a2, 1]], solved by
            // Gaussian elimination with partial pivoting as LAPACK's dgesv.
            let (r0, r1) = (b1 - a1 * b0, b2 - a2 * b0);
            let m00 = 1.0 + a1;
            let (zi0, zi1) = if m00.abs() >= a2.abs() {
                let l = a2 / m00;
                let zi1 = (r1 - l * r0) / (1.0 + l);
                ((r0 + zi1) / m00, zi1)
            } else {
                let l = m00 / a2;
                let zi1 = (r0 - l * r1) / (-1.0 - l);
                ((r1 - zi1) / a2, zi1)
            };
            let out = [scale * zi0, scale * zi1];
            scale *= (b0 + b1 + b2) / (1.0 + a1 + a2);
            out
        })
        .collect()
}

/// Zero-phase forward-backward filtering with SciPy's defaults
/// (`sosfiltfilt(sos, x)`: odd extension of [`Sos::default_padlen`] samples).
///
/// # Errors
/// [`DiagnosticsError::EmptyInput`], [`DiagnosticsError::NonFinite`], and
/// [`DiagnosticsError::TooShort`] if `x.len() <= padlen`.
pub fn sosfiltfilt(sos: &Sos, x: &[f64]) -> Result<Vec<f64>> {
    sosfiltfilt_with_padlen(sos, x, sos.default_padlen())
}

/// [`sosfiltfilt`] with an explicit odd-extension length (`padlen = 0`: no
/// extension).
///
/// # Errors
/// As [`sosfiltfilt`].
pub fn sosfiltfilt_with_padlen(sos: &Sos, x: &[f64], padlen: usize) -> Result<Vec<f64>> {
    check_signal("x", x)?;
    let n = x.len();
    if n <= padlen {
        return Err(DiagnosticsError::TooShort {
            name: "x",
            len: n,
            required: padlen + 1,
            reason: "sosfiltfilt needs more samples than padlen",
        });
    }
    let (first, last) = (x[0], x[n - 1]);
    let mut ext = Vec::with_capacity(n + 2 * padlen);
    ext.extend(x[1..=padlen].iter().rev().map(|v| 2.0 * first - v));
    ext.extend_from_slice(x);
    ext.extend(
        x[n - 1 - padlen..n - 1]
            .iter()
            .rev()
            .map(|v| 2.0 * last - v),
    );
    let zi = sosfilt_zi(sos);
    let mut state: Vec<[f64; 2]> = zi.iter().map(|z| [z[0] * ext[0], z[1] * ext[0]]).collect();
    run_cascade(&sos.sections, &mut state, ext.iter_mut());
    let y_last = ext[ext.len() - 1];
    let mut state: Vec<[f64; 2]> = zi.iter().map(|z| [z[0] * y_last, z[1] * y_last]).collect();
    run_cascade(&sos.sections, &mut state, ext.iter_mut().rev());
    ext.truncate(padlen + n);
    ext.drain(..padlen);
    Ok(ext)
}

/// Complex frequency response `H(e^{iω})` of the cascade at the given frequencies
/// in Hz (`ω = 2π f / fs`), as SciPy's `sosfreqz(sos, worN=freqs, fs=fs)`.
pub fn sosfreqz(sos: &Sos, freqs_hz: &[f64], fs: f64) -> Vec<Complex64> {
    freqs_hz
        .iter()
        .map(|&f| {
            let w = 2.0 * PI * f / fs;
            let z1 = Complex64::from_polar(1.0, -w);
            let z2 = z1 * z1;
            sos.sections.iter().fold(Complex64::new(1.0, 0.0), |h, s| {
                h * (s[0] + z1 * s[1] + z2 * s[2]) / (s[3] + z1 * s[4] + z2 * s[5])
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Closed form: order-1 low-pass by bilinear transform,
    /// b = [K, K, 0]/(1+K), a1 = (K−1)/(K+1), K = tan(π fc / fs).
    #[test]
    fn first_order_lowpass_closed_form() {
        let (fc, fs) = (1000.0, 8000.0);
        let sos = butter(1, BandType::Lowpass(fc), fs).unwrap();
        let kk = (PI * fc / fs).tan();
        let s = sos.sections()[0];
        assert!((s[0] - kk / (1.0 + kk)).abs() < 1e-15);
        assert!((s[1] - kk / (1.0 + kk)).abs() < 1e-15);
        assert_eq!(s[2], 0.0);
        assert!((s[4] - (kk - 1.0) / (kk + 1.0)).abs() < 1e-15);
        assert_eq!(s[5], 0.0);
        // Only one of the padding zeros is at the origin in both b and a.
        assert_eq!(sos.default_padlen(), 3 * (2 + 1 - 1));
    }

    #[test]
    fn rejects_bad_design_input() {
        assert!(matches!(
            butter(0, BandType::Lowpass(1.0), 10.0),
            Err(DiagnosticsError::InvalidOrder { order: 0, .. })
        ));
        assert!(matches!(
            butter(2, BandType::Bandpass(100.0, 6000.0), 12000.0),
            Err(DiagnosticsError::InvalidFrequency { name: "high", .. })
        ));
        assert!(butter(2, BandType::Bandpass(300.0, 200.0), 12000.0).is_err());
        assert!(butter(2, BandType::Lowpass(f64::NAN), 12000.0).is_err());
        assert!(butter(2, BandType::Lowpass(10.0), 0.0).is_err());
    }

    #[test]
    fn sosfiltfilt_rejects_short_and_nan() {
        let sos = butter(4, BandType::Bandpass(1.0, 2.0), 10.0).unwrap();
        assert_eq!(sos.default_padlen(), 27);
        assert!(matches!(
            sosfiltfilt(&sos, &[0.0; 27]),
            Err(DiagnosticsError::TooShort { required: 28, .. })
        ));
        assert!(sosfiltfilt(&sos, &[0.0; 28]).is_ok());
        let mut x = vec![0.0; 40];
        x[7] = f64::INFINITY;
        assert!(matches!(
            sosfiltfilt(&sos, &x),
            Err(DiagnosticsError::NonFinite { index: 7, .. })
        ));
    }

    /// The steady state of a unit step: filtering ones from `zi` gives the DC gain
    /// at once (definition of `sosfilt_zi`).
    #[test]
    fn zi_is_step_steady_state() {
        let sos = butter(3, BandType::Lowpass(50.0), 1000.0).unwrap();
        let mut zi = sosfilt_zi(&sos);
        let mut x = vec![1.0; 20];
        sosfilt(&sos, &mut x, Some(&mut zi)).unwrap();
        for v in x {
            assert!((v - 1.0).abs() < 1e-12);
        }
    }
}
