//! Order tracking: resampling to uniform shaft angle, order spectra and order
//! envelope spectra.
//!
//! A line whose frequency is a fixed multiple `o` of the shaft speed (an *order*:
//! shaft harmonics, BPFO = 3.5848 f_r on a 6205, …) smears over `o · Δf_r` in a
//! spectrum when the speed varies. Sampled at equal steps of shaft angle instead of
//! time, it is periodic: `cos(o θ)` has `o` cycles per revolution whatever the speed.
//!
//! # Shaft angle
//!
//! [`ShaftAngle`] gives the unwrapped shaft angle `θ(t)` in rad, with sample `n` at
//! `t_n = n / fs`, from one of:
//!
//! * **an angle array** `θ[n]` per sample (as the simulation writes it), used as is;
//! * **a tacho**: pulse times `t_i` (s) of a once- or `p`-times-per-revolution pulse,
//!   `θ(t_i) = 2π i / p`, interpolated by the monotone piecewise-cubic Hermite
//!   interpolant (PCHIP; F. N. Fritsch & R. E. Carlson, *SIAM J. Numer. Anal.* 17
//!   (1980) 238, with SciPy's `PchipInterpolator` slopes). Monotone, so pulse jitter
//!   never makes the angle run backwards (a natural cubic spline can overshoot), and
//!   `C¹`, so the speed between pulses is continuous (linear interpolation gives a
//!   piecewise-constant speed and a kink at every pulse);
//! * **a speed profile**: samples `(t_j, n_j)` in s and rpm, `ω_j = 2π n_j / 60`
//!   rad/s, linear in between, integrated exactly:
//!   `θ(t) = Θ_j + ω_j τ + (ω_{j+1} − ω_j) τ² / (2 h_j)`, `τ = t − t_j`,
//!   `h_j = t_{j+1} − t_j`, `Θ_0 = 0`, `Θ_{j+1} = Θ_j + (ω_j + ω_{j+1}) h_j / 2`.
//!
//! Only the samples whose time lies within the pulses' (the profile's) time span are
//! tracked; outside it the angle is not extrapolated.
//!
//! # Resampling ([`OrderPlanner::resample_into`])
//!
//! With `R` samples per revolution (`Δθ = 2π / R`), output sample `m` lies at
//! `θ_m = m Δθ` (so the angle reference, e.g. the tacho's first pulse, is kept),
//! for every `m` whose angle the tracked samples cover. Its time, in samples, is
//! `u_m = n + (θ_m − θ[n]) / (θ[n+1] − θ[n])` for `θ[n] ≤ θ_m < θ[n+1]` (linear in
//! the angle between two samples: error `Δt² |θ''| / 8`, below `10⁻⁸` rad at 12 kHz
//! for a 30 Hz shaft gaining 12 Hz/s).
//!
//! **Interpolation: band-limited.** `x(u) = Σ_j x[j] k(u − j)` over the `2A = 32`
//! samples around `u`, with the Blackman-windowed sinc
//! `k(v) = sinc(v) · (0.42 + 0.5 cos(π v / A) + 0.08 cos(2π v / A))`, `|v| < A = 16`
//! (the coefficients are those of [`crate::spectrum::Window::Blackman`]). Its
//! error `|H(f) − 1|` against the ideal delay (worst fractional delay) is at most
//! `1.7 × 10⁻⁵` up to 0.05 fs (the largest at DC), `9.5 × 10⁻⁵` up to 0.3 fs,
//! `3.4 × 10⁻⁴` up to 0.4 fs, and 7.6 % at 0.45 fs. `u` is split as nearest sample
//! plus `|d| ≤ 1/2`, so `sin(π d)` never cancels. A cubic (Keys, `a = −1/2`) would lose 5 % at 0.2 fs and 22 % at
//! 0.3 fs — where bearing resonances often lie — which is why it is not used.
//!
//! **Anti-alias.** The output rate in time is `R f_r(t)`: where it falls below `fs`
//! the resampling decimates, and content above half of it would alias. So if the
//! slowest rate `ρ fs` (`ρ = R min_n (θ[n+1] − θ[n]) / 2π` output samples per input
//! sample) is below `fs`, `x` is first low-passed, zero-phase, with the anti-alias
//! filter of [`crate::resample::decimate`]: Butterworth of order
//! [`crate::resample::DECIMATE_ORDER`] at [`crate::resample::DECIMATE_CUTOFF`]`× ρ fs/2`
//! (flat to 0.12 dB up to `0.7 × ρ fs/2`). An order `o` then passes everywhere if
//! `o f_max ≤ 0.7 × R f_min / 2`, i.e. `o ≤ 0.35 R f_min / f_max` (11 orders for
//! `R = 64` and a ±20 % ramp).
//!
//! # Order spectra
//!
//! The angle-domain signal goes through [`SpectrumPlanner::amplitude_spectrum`] with
//! "sample rate" `R` (samples per revolution), so the axis is in **orders** (cycles
//! per revolution), bin spacing `1 / revolutions`: an [`OrderSpectrum`].
//! [`OrderPlanner::envelope_order_spectrum`] (resp. `squared_`) computes the
//! envelope `|a|` (resp. `|a|²`) of the band-passed `x` **in time** (the resonance
//! is fixed in Hz, not in orders), resamples it to the angle, removes its mean and
//! takes the amplitude spectrum, as [`SpectrumPlanner::envelope_spectrum`] does in
//! time.
//!
//! ```
//! use diagnostics::order::{OrderPlanner, ShaftAngle};
//! use diagnostics::spectrum::Window;
//! # fn main() -> Result<(), diagnostics::DiagnosticsError> {
//! // 10 s at 2 kHz, the shaft ramping from 24 to 36 Hz; a component at order 3.5.
//! let (fs, n) = (2000.0, 20_000);
//! let theta: Vec<f64> = (0..n)
//!     .map(|i| {
//!         let t = i as f64 / fs;
//!         2.0 * std::f64::consts::PI * (24.0 * t + 0.6 * t * t)
//!     })
//!     .collect();
//! let x: Vec<f64> = theta.iter().map(|th| (3.5 * th).cos()).collect();
//! let angle = ShaftAngle::from_angle_rad(&theta, fs)?;
//! let mut planner = OrderPlanner::new().with_samples_per_rev(32)?;
//! let spectrum = planner.order_spectrum(&x, &angle, Window::Hann)?;
//! let line = spectrum.strongest_line(Window::Hann, 3.0, 4.0)?.expect("a line");
//! assert!((line.order - 3.5).abs() < 1e-3);
//! assert!((line.amplitude - 1.0).abs() < 1e-2);
//! # Ok(())
//! # }
//! ```

use core::f64::consts::PI;

use bearing_kinematics::check::{in_range, positive};
use bearing_kinematics::units::rpm_to_rad_per_s;
use bearing_kinematics::ParameterError;

use crate::error::{check_signal, DiagnosticsError, Result};
use crate::filter::{butter, sosfiltfilt, BandType};
use crate::peak::{cosine_terms, LineEstimator, TERMS};
use crate::resample::{DECIMATE_CUTOFF, DECIMATE_ORDER};
use crate::spectrum::{Spectrum, SpectrumPlanner, Window};

/// Half-width `A` of the interpolation kernel, in input samples.
pub const INTERPOLATION_HALF_WIDTH: usize = 16;

/// Orders up to `PASSBAND · R · f_min / f_max` (`R` samples per revolution, `f_min`
/// and `f_max` the slowest and fastest shaft speed) pass the anti-alias filter within
/// 0.12 dB over the whole record: it is flat to `0.7 × ρ fs / 2` (module docs).
pub const PASSBAND: f64 = 0.35;

/// The samples per revolution `R` for orders up to `top_order` over `speed`: the
/// smallest power of two, at least 64, with `top_order ≤ PASSBAND · R · f_min / f_max`.
///
/// # Errors
/// [`DiagnosticsError::Parameter`] if `top_order` is not finite and positive, or if
/// `R` would exceed 65 536.
pub fn samples_per_rev_for(top_order: f64, speed: &SpeedRange) -> Result<usize> {
    let top = positive("top_order", top_order)?;
    let need = top * speed.max_hz / (PASSBAND * speed.min_hz);
    if need.is_nan() || need > 65_536.0 {
        return Err(ParameterError::new(
            "top_order",
            top_order,
            "needs more than 65536 samples per revolution over this speed range",
        )
        .into());
    }
    Ok((need.ceil() as usize).next_power_of_two().max(64))
}

/// Output samples at most per input sample (guards against absurd resampling).
const MAX_UPSAMPLING: usize = 64;

/// How the angle is known.
#[derive(Debug, Clone, PartialEq)]
enum Source {
    /// `θ[n]` per sample.
    Samples(Vec<f64>),
    /// `θ(t)` between knots in time.
    Knots(Knots),
}

/// An angle known at knots in time and interpolated between them.
#[derive(Debug, Clone, PartialEq)]
enum Knots {
    /// PCHIP through `(t_i, θ_i)` with slopes `d_i` (rad/s).
    Tacho {
        times_s: Vec<f64>,
        angle_rad: Vec<f64>,
        slopes: Vec<f64>,
    },
    /// Piecewise-linear `ω` integrated: knots `(t_j, ω_j, Θ_j)`.
    Profile {
        times_s: Vec<f64>,
        omega_rad_s: Vec<f64>,
        angle_rad: Vec<f64>,
    },
}

impl Knots {
    fn times_s(&self) -> &[f64] {
        match self {
            Knots::Tacho { times_s, .. } | Knots::Profile { times_s, .. } => times_s,
        }
    }

    /// `θ(t)` for `t` in knot interval `j` (module docs).
    fn angle_at(&self, j: usize, t: f64) -> f64 {
        match self {
            Knots::Tacho {
                times_s,
                angle_rad,
                slopes,
            } => {
                let h = times_s[j + 1] - times_s[j];
                let s = (t - times_s[j]) / h;
                let (s2, s3) = (s * s, s * s * s);
                (2.0 * s3 - 3.0 * s2 + 1.0) * angle_rad[j]
                    + (s3 - 2.0 * s2 + s) * h * slopes[j]
                    + (3.0 * s2 - 2.0 * s3) * angle_rad[j + 1]
                    + (s3 - s2) * h * slopes[j + 1]
            }
            Knots::Profile {
                times_s,
                omega_rad_s,
                angle_rad,
            } => {
                let (h, tau) = (times_s[j + 1] - times_s[j], t - times_s[j]);
                angle_rad[j]
                    + omega_rad_s[j] * tau
                    + 0.5 * (omega_rad_s[j + 1] - omega_rad_s[j]) / h * tau * tau
            }
        }
    }
}

/// The unwrapped shaft angle of a signal sampled at `fs` (module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct ShaftAngle {
    fs: f64,
    source: Source,
}

/// Checks that `t` has at least two finite, strictly increasing values.
fn check_increasing(name: &'static str, t: &[f64]) -> Result<()> {
    check_signal(name, t)?;
    if t.len() < 2 {
        return Err(DiagnosticsError::TooShort {
            name,
            len: t.len(),
            required: 2,
            reason: "an angle needs two points in time",
        });
    }
    match t.windows(2).find(|w| w[1] <= w[0]) {
        Some(w) => Err(ParameterError::new(name, w[1], "must increase strictly").into()),
        None => Ok(()),
    }
}

/// SciPy's `PchipInterpolator` slopes for increasing data (all secants `> 0`).
fn pchip_slopes(t: &[f64], y: &[f64]) -> Vec<f64> {
    let n = t.len();
    let h: Vec<f64> = t.windows(2).map(|w| w[1] - w[0]).collect();
    let m: Vec<f64> = y
        .windows(2)
        .zip(&h)
        .map(|(w, h)| (w[1] - w[0]) / h)
        .collect();
    if n == 2 {
        return vec![m[0]; 2];
    }
    let mut d = vec![0.0; n];
    for k in 1..n - 1 {
        let (w1, w2) = (2.0 * h[k] + h[k - 1], h[k] + 2.0 * h[k - 1]);
        d[k] = (w1 + w2) / (w1 / m[k - 1] + w2 / m[k]);
    }
    // One-sided three-point ends, limited to keep the interpolant monotone.
    let end = |h0: f64, h1: f64, m0: f64, m1: f64| {
        let d = ((2.0 * h0 + h1) * m0 - h0 * m1) / (h0 + h1);
        if d <= 0.0 {
            0.0
        } else {
            d.min(3.0 * m0)
        }
    };
    d[0] = end(h[0], h[1], m[0], m[1]);
    d[n - 1] = end(h[n - 2], h[n - 3], m[n - 2], m[n - 3]);
    d
}

impl ShaftAngle {
    /// The angle `θ[n]` (rad, unwrapped, strictly increasing) of every sample of a
    /// signal sampled at `fs` Hz.
    ///
    /// # Errors
    /// [`DiagnosticsError::EmptyInput`] / [`DiagnosticsError::NonFinite`] /
    /// [`DiagnosticsError::TooShort`] for fewer than two finite angles;
    /// [`DiagnosticsError::Parameter`] for a non-increasing angle or a bad `fs`.
    pub fn from_angle_rad(angle_rad: &[f64], fs: f64) -> Result<Self> {
        let fs = positive("fs", fs)?;
        check_increasing("angle_rad", angle_rad)?;
        Ok(Self {
            fs,
            source: Source::Samples(angle_rad.to_vec()),
        })
    }

    /// The angle from tacho pulse times (s, on the clock of sample `n` at `n/fs`),
    /// `pulses_per_rev` pulses per revolution, the first pulse at angle 0.
    ///
    /// # Errors
    /// As [`ShaftAngle::from_angle_rad`] for `pulse_times_s`, and
    /// [`DiagnosticsError::Parameter`] for `pulses_per_rev = 0`.
    pub fn from_tacho(pulse_times_s: &[f64], pulses_per_rev: usize, fs: f64) -> Result<Self> {
        let fs = positive("fs", fs)?;
        check_increasing("pulse_times_s", pulse_times_s)?;
        let p = in_range(
            "pulses_per_rev",
            pulses_per_rev as f64,
            1.0..,
            "must be at least 1",
        )?;
        let angle_rad: Vec<f64> = (0..pulse_times_s.len())
            .map(|i| 2.0 * PI * i as f64 / p)
            .collect();
        let slopes = pchip_slopes(pulse_times_s, &angle_rad);
        Ok(Self {
            fs,
            source: Source::Knots(Knots::Tacho {
                times_s: pulse_times_s.to_vec(),
                angle_rad,
                slopes,
            }),
        })
    }

    /// The angle from a speed profile: times (s) and shaft speeds (rpm, `> 0`),
    /// linear in between, angle 0 at the first time.
    ///
    /// # Errors
    /// As [`ShaftAngle::from_angle_rad`] for `times_s`;
    /// [`DiagnosticsError::LengthMismatch`] if the two lengths differ;
    /// [`DiagnosticsError::Parameter`] for a speed that is not finite and `> 0`.
    pub fn from_speed_profile(times_s: &[f64], speed_rpm: &[f64], fs: f64) -> Result<Self> {
        let fs = positive("fs", fs)?;
        check_increasing("times_s", times_s)?;
        if speed_rpm.len() != times_s.len() {
            return Err(DiagnosticsError::LengthMismatch {
                name: "speed_rpm",
                len: speed_rpm.len(),
                expected: times_s.len(),
            });
        }
        let mut omega_rad_s = Vec::with_capacity(speed_rpm.len());
        for &n in speed_rpm {
            omega_rad_s.push(rpm_to_rad_per_s(positive("speed_rpm", n)?));
        }
        let mut angle_rad = vec![0.0; times_s.len()];
        for j in 1..times_s.len() {
            let h = times_s[j] - times_s[j - 1];
            angle_rad[j] = angle_rad[j - 1] + 0.5 * (omega_rad_s[j - 1] + omega_rad_s[j]) * h;
        }
        Ok(Self {
            fs,
            source: Source::Knots(Knots::Profile {
                times_s: times_s.to_vec(),
                omega_rad_s,
                angle_rad,
            }),
        })
    }

    /// Sample rate of the signal, Hz.
    pub fn fs(&self) -> f64 {
        self.fs
    }

    /// The shaft speed over the tracked samples of a signal of `len` samples: the
    /// slowest and fastest sample-to-sample speed `(θ[n+1] − θ[n]) fs / 2π` and the
    /// mean `(θ_last − θ_first) fs / (2π (count − 1))`, Hz.
    ///
    /// # Errors
    /// As [`OrderPlanner::resample_into`] for the angle; [`DiagnosticsError::TooShort`]
    /// if fewer than two samples are tracked.
    pub fn speed_range_hz(&self, len: usize) -> Result<SpeedRange> {
        let mut theta = Vec::new();
        self.sample_angles(len, &mut theta)?;
        if theta.len() < 2 {
            return Err(DiagnosticsError::TooShort {
                name: "x",
                len,
                required: 2,
                reason: "the shaft speed needs two tracked samples",
            });
        }
        let per_step = self.fs / (2.0 * PI);
        let (lo, hi) = theta
            .windows(2)
            .map(|w| w[1] - w[0])
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), d| {
                (lo.min(d), hi.max(d))
            });
        let span = theta[theta.len() - 1] - theta[0];
        Ok(SpeedRange {
            min_hz: lo * per_step,
            mean_hz: span * per_step / (theta.len() - 1) as f64,
            max_hz: hi * per_step,
        })
    }

    /// Writes `θ[n]` of the tracked samples of a signal of `len` samples into
    /// `theta`; returns the index of the first tracked sample.
    fn sample_angles(&self, len: usize, theta: &mut Vec<f64>) -> Result<usize> {
        theta.clear();
        let knots = match &self.source {
            Source::Samples(a) => {
                if a.len() != len {
                    return Err(DiagnosticsError::LengthMismatch {
                        name: "x",
                        len,
                        expected: a.len(),
                    });
                }
                theta.extend_from_slice(a);
                return Ok(0);
            }
            Source::Knots(k) => k,
        };
        let times = knots.times_s();
        let (t0, t1) = (times[0], times[times.len() - 1]);
        // Times and fs are finite, so these are never NaN (at most +∞).
        let first = (t0 * self.fs).ceil().max(0.0);
        let last = (t1 * self.fs).floor().min(len as f64 - 1.0);
        if first > last {
            return Err(ParameterError::new(
                "x",
                len as f64,
                "must have samples within the time span of the tacho or speed profile",
            )
            .into());
        }
        let (first, last) = (first as usize, last as usize);
        let mut j = 0;
        for n in first..=last {
            let t = n as f64 / self.fs;
            while j + 2 < times.len() && times[j + 1] <= t {
                j += 1;
            }
            theta.push(knots.angle_at(j, t));
        }
        Ok(first)
    }
}

/// The shaft speed over a record ([`ShaftAngle::speed_range_hz`]), Hz.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct SpeedRange {
    /// The slowest sample-to-sample speed, Hz.
    pub min_hz: f64,
    /// The mean speed, Hz.
    pub mean_hz: f64,
    /// The fastest sample-to-sample speed, Hz.
    pub max_hz: f64,
}

/// A signal sampled at equal steps of shaft angle.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct AngleSignal {
    /// Samples per revolution `R`.
    pub samples_per_rev: usize,
    /// Angle of `values[0]`, rad (a multiple of `2π / R`).
    pub start_angle_rad: f64,
    /// The samples, `values[m]` at `start_angle_rad + 2π m / R`.
    pub values: Vec<f64>,
}

/// A one-sided amplitude spectrum over orders (cycles per revolution).
#[derive(Debug, Clone, PartialEq)]
pub struct OrderSpectrum {
    spectrum: Spectrum,
}

/// A line of an order spectrum.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct OrderLine {
    /// Sub-bin order (cycles per revolution).
    pub order: f64,
    /// Amplitude, units of the signal (or of its envelope).
    pub amplitude: f64,
}

impl OrderSpectrum {
    /// Bin spacing in orders, `1 / revolutions`.
    pub fn order_step(&self) -> f64 {
        self.spectrum.frequency_step_hz
    }

    /// Order of bin `k`.
    pub fn order(&self, k: usize) -> f64 {
        self.spectrum.frequency(k)
    }

    /// Amplitude per bin.
    pub fn values(&self) -> &[f64] {
        &self.spectrum.values
    }

    /// The spectrum with its axis in orders: `frequency_step_hz` holds the order
    /// step and frequencies read as orders (for [`crate::peak`], [`crate::comb`]).
    pub fn as_spectrum(&self) -> &Spectrum {
        &self.spectrum
    }

    /// The spectrum with its axis in orders, by value (as [`OrderSpectrum::as_spectrum`]).
    pub fn into_spectrum(self) -> Spectrum {
        self.spectrum
    }

    /// The strongest line between `low_order` and `high_order` (sub-bin, as
    /// [`LineEstimator::strongest_line`]) for a spectrum computed with `window`.
    ///
    /// # Errors
    /// As [`LineEstimator::strongest_line`].
    pub fn strongest_line(
        &self,
        window: Window,
        low_order: f64,
        high_order: f64,
    ) -> Result<Option<OrderLine>> {
        let line =
            LineEstimator::new(window).strongest_line(&self.spectrum, low_order, high_order)?;
        Ok(line.map(|l| OrderLine {
            order: l.frequency_hz,
            amplitude: l.amplitude,
        }))
    }
}

/// Resampling to the shaft angle and order spectra, with reusable buffers and plans.
pub struct OrderPlanner {
    samples_per_rev: usize,
    spectrum: SpectrumPlanner,
    theta: Vec<f64>,
    envelope: Vec<f64>,
    angle_domain: Vec<f64>,
}

impl Default for OrderPlanner {
    fn default() -> Self {
        Self::new()
    }
}

impl core::fmt::Debug for OrderPlanner {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("OrderPlanner")
            .field("samples_per_rev", &self.samples_per_rev)
            .finish_non_exhaustive()
    }
}

/// The interpolation kernel: sinc tapered by the centred Blackman window.
struct Kernel {
    /// Cosine-sum coefficients of [`Window::Blackman`], signed: `(−1)^m c_m`.
    c: [f64; TERMS],
    /// `cos(mπk/A)` and `sin(mπk/A)` of every tap offset `k = −A ..= A` (index
    /// `k + A`), for the taper by angle addition.
    taps: Vec<[(f64, f64); TERMS]>,
}

/// `(cos(mπw), sin(mπw))` for `m = 0 .. TERMS`.
fn angle_terms(w: f64) -> [(f64, f64); TERMS] {
    core::array::from_fn(|m| {
        let (s, c) = (m as f64 * PI * w).sin_cos();
        (c, s)
    })
}

impl Kernel {
    fn new() -> Self {
        let c = cosine_terms(Window::Blackman);
        let a = INTERPOLATION_HALF_WIDTH as f64;
        let taps = (-(INTERPOLATION_HALF_WIDTH as i64)..=INTERPOLATION_HALF_WIDTH as i64)
            .map(|k| angle_terms(k as f64 / a))
            .collect();
        Self {
            c: core::array::from_fn(|m| if m % 2 == 0 { c[m] } else { -c[m] }),
            taps,
        }
    }

    /// The taper `w(v)`, `|v| ≤ 1`: the periodic window `Σ c_m cos(2π m n/N)`
    /// centred at `n = N/2`, i.e. `Σ c_m (−1)^m cos(mπv)`.
    #[cfg(test)]
    fn taper(&self, v: f64) -> f64 {
        self.c
            .iter()
            .enumerate()
            .map(|(m, cm)| cm * (m as f64 * PI * v).cos())
            .sum()
    }

    /// The taper at `v = (d + k)/A` from `cos(mπd/A)`, `sin(mπd/A)` (`shift`) and the
    /// tap's table: `cos(mπ(d + k)/A) = cos(mπd/A) cos(mπk/A) − sin(mπd/A) sin(mπk/A)`,
    /// so that a sample costs `TERMS` sines and cosines instead of `TERMS` per tap.
    fn taper_at(&self, shift: &[(f64, f64); TERMS], tap: &[(f64, f64); TERMS]) -> f64 {
        (0..TERMS)
            .map(|m| {
                let ((cd, sd), (ck, sk)) = (shift[m], tap[m]);
                self.c[m] * (cd * ck - sd * sk)
            })
            .sum()
    }

    /// Band-limited value of `x` at fractional sample `u` (module docs), from the
    /// taps within `A` of `u`; the caller keeps `u` within `[A, len − 1 − A]`.
    fn interpolate(&self, x: &[f64], u: f64) -> f64 {
        let a = INTERPOLATION_HALF_WIDTH as i64;
        // Nearest sample and |d| ≤ 1/2: sin(πd) stays accurate as d → 0 (near d = 1
        // it would cancel).
        let i0 = u.round() as i64;
        let d = u - i0 as f64;
        let sin_pd = (PI * d).sin();
        let shift = angle_terms(d / a as f64);
        let mut acc = 0.0;
        for k in -a..=a {
            // tap i0 − k, at distance v = d + k from u
            let v = d + k as f64;
            if v.abs() >= a as f64 {
                continue;
            }
            let sinc = if v == 0.0 {
                1.0
            } else {
                let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
                sign * sin_pd / (PI * v)
            };
            let taper = self.taper_at(&shift, &self.taps[(k + a) as usize]);
            acc += x[(i0 - k) as usize] * sinc * taper;
        }
        acc
    }
}

impl OrderPlanner {
    /// A planner with 64 samples per revolution.
    pub fn new() -> Self {
        Self {
            samples_per_rev: 64,
            spectrum: SpectrumPlanner::new(),
            theta: Vec::new(),
            envelope: Vec::new(),
            angle_domain: Vec::new(),
        }
    }

    /// Sets the samples per revolution `R`, 4 ..= 65 536.
    ///
    /// # Errors
    /// [`DiagnosticsError::Parameter`] outside that range.
    pub fn with_samples_per_rev(mut self, samples_per_rev: usize) -> Result<Self> {
        in_range(
            "samples_per_rev",
            samples_per_rev as f64,
            4.0..=65_536.0,
            "must be 4 ..= 65536",
        )?;
        self.samples_per_rev = samples_per_rev;
        Ok(self)
    }

    /// Samples per revolution.
    pub fn samples_per_rev(&self) -> usize {
        self.samples_per_rev
    }

    /// Resamples `x` (sampled at `angle.fs()`) to `R` samples per revolution into
    /// `out` (cleared first); returns the angle of `out[0]` in rad (module docs).
    ///
    /// # Errors
    /// [`DiagnosticsError::EmptyInput`] / [`DiagnosticsError::NonFinite`] for bad `x`;
    /// [`DiagnosticsError::LengthMismatch`] if an angle array's length differs from
    /// `x`'s; [`DiagnosticsError::TooShort`] if the tracked span holds no output
    /// sample with the kernel inside `x`, or `x` is too short for the anti-alias
    /// filter; [`DiagnosticsError::Parameter`] if the tacho or profile covers no
    /// sample, or the output would exceed 64 samples per input sample.
    pub fn resample_into(
        &mut self,
        x: &[f64],
        angle: &ShaftAngle,
        out: &mut Vec<f64>,
    ) -> Result<f64> {
        check_signal("x", x)?;
        out.clear();
        let mut theta = core::mem::take(&mut self.theta);
        let r = self.resample_with(x, angle, &mut theta, out);
        self.theta = theta;
        r
    }

    fn resample_with(
        &self,
        x: &[f64],
        angle: &ShaftAngle,
        theta: &mut Vec<f64>,
        out: &mut Vec<f64>,
    ) -> Result<f64> {
        let a = INTERPOLATION_HALF_WIDTH;
        let first = angle.sample_angles(x.len(), theta)?;
        // Output samples need the kernel's taps (within A samples) inside x.
        let s0 = first.max(a);
        let s1 = (first + theta.len() - 1).min(x.len().saturating_sub(a + 1));
        let too_short = DiagnosticsError::TooShort {
            name: "x",
            len: x.len(),
            required: 2 * a + 2,
            reason: "the tracked span must hold an output sample with the interpolation kernel inside the signal",
        };
        if s1 <= s0 {
            return Err(too_short);
        }
        let th = &theta[s0 - first..=s1 - first];
        let step = 2.0 * PI / self.samples_per_rev as f64;
        let (m0, m1) = ((th[0] / step).ceil(), (th[th.len() - 1] / step).floor());
        let count = m1 - m0 + 1.0;
        if count.is_nan() || count < 1.0 {
            return Err(too_short);
        }
        if count > (MAX_UPSAMPLING * x.len()) as f64 {
            return Err(ParameterError::new(
                "samples_per_rev",
                self.samples_per_rev as f64,
                "gives more than 64 output samples per input sample",
            )
            .into());
        }
        // Slowest output rate, in output samples per input sample.
        let min_step = th
            .windows(2)
            .map(|w| w[1] - w[0])
            .fold(f64::INFINITY, f64::min);
        let rho = min_step / step;
        let filtered;
        let src: &[f64] = if rho < 1.0 {
            let fs = angle.fs;
            let sos = butter(
                DECIMATE_ORDER,
                BandType::Lowpass(DECIMATE_CUTOFF * rho * fs / 2.0),
                fs,
            )?;
            filtered = sosfiltfilt(&sos, x)?;
            &filtered
        } else {
            x
        };
        let kernel = Kernel::new();
        let mut n = 0;
        out.reserve(count as usize);
        for i in 0..count as usize {
            let target = (m0 + i as f64) * step;
            while n + 2 < th.len() && th[n + 1] <= target {
                n += 1;
            }
            let span = th[n + 1] - th[n];
            let frac = if span > 0.0 {
                ((target - th[n]) / span).clamp(0.0, 1.0)
            } else {
                0.0
            };
            out.push(kernel.interpolate(src, (s0 + n) as f64 + frac));
        }
        Ok(m0 * step)
    }

    /// Allocating form of [`OrderPlanner::resample_into`].
    ///
    /// # Errors
    /// As [`OrderPlanner::resample_into`].
    pub fn resample(&mut self, x: &[f64], angle: &ShaftAngle) -> Result<AngleSignal> {
        let mut values = Vec::new();
        let start_angle_rad = self.resample_into(x, angle, &mut values)?;
        Ok(AngleSignal {
            samples_per_rev: self.samples_per_rev,
            start_angle_rad,
            values,
        })
    }

    /// Amplitude spectrum over orders of `self.angle_domain` (mean removed first
    /// if asked).
    fn spectrum_of_angle_domain(
        &mut self,
        window: Window,
        remove_mean: bool,
    ) -> Result<OrderSpectrum> {
        let v = &mut self.angle_domain;
        if remove_mean {
            let mean = v.iter().sum::<f64>() / v.len() as f64;
            v.iter_mut().for_each(|s| *s -= mean);
        }
        let spectrum = self
            .spectrum
            .amplitude_spectrum(v, self.samples_per_rev as f64, window)?;
        Ok(OrderSpectrum { spectrum })
    }

    /// Resamples `x` into `self.angle_domain`.
    fn resample_to_buffer(&mut self, x: &[f64], angle: &ShaftAngle) -> Result<()> {
        let mut v = core::mem::take(&mut self.angle_domain);
        let r = self.resample_into(x, angle, &mut v);
        self.angle_domain = v;
        r.map(|_| ())
    }

    /// Order spectrum of `x`: resampled to the angle, then the amplitude spectrum
    /// (scaling of [`crate::spectrum`]) over orders.
    ///
    /// # Errors
    /// As [`OrderPlanner::resample_into`] and [`SpectrumPlanner::amplitude_spectrum`].
    pub fn order_spectrum(
        &mut self,
        x: &[f64],
        angle: &ShaftAngle,
        window: Window,
    ) -> Result<OrderSpectrum> {
        self.resample_to_buffer(x, angle)?;
        self.spectrum_of_angle_domain(window, false)
    }

    fn envelope_like(
        &mut self,
        x: &[f64],
        angle: &ShaftAngle,
        window: Window,
        squared: bool,
    ) -> Result<OrderSpectrum> {
        check_signal("x", x)?;
        let mut env = core::mem::take(&mut self.envelope);
        env.resize(x.len(), 0.0);
        let planner = self.spectrum.envelope_planner();
        let r = if squared {
            planner.squared_envelope_into(x, &mut env)
        } else {
            planner.envelope_into(x, &mut env)
        };
        let r = r.and_then(|()| self.resample_to_buffer(&env, angle));
        self.envelope = env;
        r?;
        self.spectrum_of_angle_domain(window, true)
    }

    /// Order envelope spectrum: the envelope `|a|` of the (band-passed) `x` in
    /// time, resampled to the angle, mean removed, amplitude spectrum over orders.
    ///
    /// # Errors
    /// As [`OrderPlanner::order_spectrum`].
    pub fn envelope_order_spectrum(
        &mut self,
        x: &[f64],
        angle: &ShaftAngle,
        window: Window,
    ) -> Result<OrderSpectrum> {
        self.envelope_like(x, angle, window, false)
    }

    /// Squared-envelope order spectrum: as
    /// [`OrderPlanner::envelope_order_spectrum`] with `|a|²`.
    ///
    /// # Errors
    /// As [`OrderPlanner::order_spectrum`].
    pub fn squared_envelope_order_spectrum(
        &mut self,
        x: &[f64],
        angle: &ShaftAngle,
        window: Window,
    ) -> Result<OrderSpectrum> {
        self.envelope_like(x, angle, window, true)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The taper is the centred Blackman window: 1 at the centre, 0 at the ends.
    #[test]
    fn taper_is_blackman() {
        let k = Kernel::new();
        // The table form equals the direct one at every tap and fractional delay.
        for i in 0..=20 {
            let d = -0.5 + i as f64 / 20.0;
            let a = INTERPOLATION_HALF_WIDTH as f64;
            let shift = angle_terms(d / a);
            for (j, tap) in k.taps.iter().enumerate() {
                let v = (d + j as f64 - a) / a;
                assert!(
                    (k.taper_at(&shift, tap) - k.taper(v)).abs() < 1e-15,
                    "d {d}, tap {j}"
                );
            }
        }
        assert!((k.taper(0.0) - 1.0).abs() < 1e-15);
        assert!(k.taper(1.0).abs() < 1e-15 && k.taper(-1.0).abs() < 1e-15);
        let v: f64 = 0.3;
        let want = 0.42 + 0.5 * (PI * v).cos() + 0.08 * (2.0 * PI * v).cos();
        assert!((k.taper(v) - want).abs() < 1e-15);
    }

    /// SciPy's `PchipInterpolator` slopes (SciPy 1.17,
    /// `PchipInterpolator(x, y).derivative()(x)`), including a limited end.
    #[test]
    fn pchip_slopes_match_scipy() {
        let cases: [(&[f64], &[f64], &[f64]); 2] = [
            (
                &[0.0, 1.0, 3.0, 4.0],
                &[0.0, 1.0, 2.0, 5.0],
                &[
                    1.1666666666666667,
                    0.6923076923076923,
                    0.9310344827586208,
                    3.833333333333333,
                ],
            ),
            (
                &[0.0, 0.5, 1.7, 2.0, 3.1],
                &[0.0, 1.0, 1.5, 4.0, 4.2],
                &[
                    2.4656862745098045,
                    0.7578008915304605,
                    0.9689922480620154,
                    0.4352331606217619,
                    0.0,
                ],
            ),
        ];
        for (x, y, want) in cases {
            let d = pchip_slopes(x, y);
            for (a, b) in d.iter().zip(want) {
                assert!((a - b).abs() < 1e-12, "{d:?}");
            }
        }
    }

    /// Integer `u` returns the sample itself (sinc zeros at the other taps).
    #[test]
    fn interpolation_is_exact_on_samples() {
        let x: Vec<f64> = (0..64).map(|i| ((i * 7 % 13) as f64).sin()).collect();
        for i in 16..48 {
            assert!((Kernel::new().interpolate(&x, i as f64) - x[i]).abs() < 1e-15);
        }
    }
}
