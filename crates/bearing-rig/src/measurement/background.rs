//! A real recording of a healthy machine to add the simulated response to (Kahr et al.
//! 2022: the simulated fault signature on top of a measured healthy record closes much of
//! the gap between simulation and measurement).
//!
//! The recording is read from a file ([`bearing_io::read_signal`]: `.npz` array, `.npy`,
//! `.wav`, `.csv`, `.mat`), multiplied by `scale` to m/s² (9.806 65 for records in g, such
//! as CWRU's) and brought to the output rate `fs` with the project's resampler
//! [`diagnostics::resample::decimate`] (zero-phase order-16 Butterworth anti-alias
//! low-pass at 0.8 × the new Nyquist frequency, then every q-th sample). That resampler
//! changes the rate by an integer factor only, so the recording's rate must be `q · fs`
//! for an integer `q ≥ 1` (`1797_Normal.npz`: 48 kHz = 4 × 12 kHz); any other ratio is
//! rejected with an error naming `background`, not interpolated. Its first `n` samples
//! (after resampling) are added to an `n`-sample record; a shorter recording is an error.

use std::path::{Path, PathBuf};

use bearing_kinematics::check;

use crate::Error;
use bearing_io as io;
use bearing_kinematics::units::STANDARD_GRAVITY_M_S2;

/// A healthy recording in m/s² at its own sample rate (module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct Background {
    samples_m_s2: Vec<f64>,
    sample_rate_hz: f64,
    source: String,
}

/// Largest relative distance of a rate ratio from an integer still taken as that integer.
const RATIO_TOLERANCE: f64 = 1e-9;

impl Background {
    /// A recording from samples already in m/s², sampled at `sample_rate_hz`.
    ///
    /// # Errors
    /// [`Error::Parameter`] (`background_rate_hz`) for a bad rate,
    /// [`Error::BadBackground`] for an empty recording or one holding NaN or ±∞.
    pub fn from_samples(
        samples_m_s2: Vec<f64>,
        sample_rate_hz: f64,
        source: impl Into<String>,
    ) -> Result<Self, Error> {
        let sample_rate_hz = check::positive("background_rate_hz", sample_rate_hz)?;
        let source = source.into();
        if samples_m_s2.is_empty() || samples_m_s2.iter().any(|v| !v.is_finite()) {
            return Err(Error::BadBackground { recording: source });
        }
        Ok(Self {
            samples_m_s2,
            sample_rate_hz,
            source,
        })
    }

    /// Reads array `key` of `path` (e.g. `DE` of a CWRU `.npz`), sampled at
    /// `sample_rate_hz`, and multiplies it by `scale` to m/s².
    ///
    /// # Errors
    /// As [`io::read_signal`], [`Background::from_samples`], and
    /// [`Error::Parameter`] (`background_scale`) for a scale that is not finite and
    /// positive.
    pub fn read(
        path: impl AsRef<Path>,
        key: Option<&str>,
        sample_rate_hz: f64,
        scale: f64,
    ) -> Result<Self, Error> {
        let scale = check::positive("background_scale", scale)?;
        let path = path.as_ref();
        let record = io::read_signal(path, key)?;
        let source = format!("{}:{}", path.display(), record.key());
        let x = record
            .into_samples()
            .into_iter()
            .map(|v| v * scale)
            .collect();
        Self::from_samples(x, sample_rate_hz, source)
    }

    /// Reads a CWRU-style `.npz` given as `FILE.npz[:KEY]` (key `DE` if omitted), in g,
    /// at the rate its name states (`*_DE12`: 12 kHz, `*_DE48` and `*_Normal`: 48 kHz;
    /// see [`bearing_report::labels::CwruRecord::parse`]) or, for another name, at
    /// `default_rate_hz`.
    ///
    /// # Errors
    /// As [`Background::read`].
    pub fn read_cwru_spec(spec: &str, default_rate_hz: f64) -> Result<Self, Error> {
        let (path, key) = split_spec(spec);
        let rate = bearing_report::labels::CwruRecord::parse(&path)
            .map(|r| r.sample_rate_hz)
            .unwrap_or(default_rate_hz);
        Self::read(&path, Some(key), rate, STANDARD_GRAVITY_M_S2)
    }

    /// The samples, m/s², at [`Background::sample_rate_hz`].
    pub fn samples_m_s2(&self) -> &[f64] {
        &self.samples_m_s2
    }
    /// Sample rate of the recording, Hz.
    pub fn sample_rate_hz(&self) -> f64 {
        self.sample_rate_hz
    }
    /// Where it came from (`path:key`, or the caller's label).
    pub fn source(&self) -> &str {
        &self.source
    }

    /// The first `n` samples at the output rate `fs` (module docs).
    ///
    /// # Errors
    /// [`Error::BackgroundRate`] if the rates are not in an integer ratio,
    /// [`Error::BackgroundTooShort`] if the recording is too short, and the resampler's
    /// errors.
    pub fn at_rate(&self, fs: f64, n: usize) -> Result<Vec<f64>, Error> {
        self.window_at_rate(fs, 0.0, n)
    }

    /// `n` samples at the output rate `fs` from the offset `offset` of the recording, a
    /// fraction in `[0, 1]` of the room it leaves: the window starts at sample
    /// `round(offset · (N − n))` of the `N` samples at `fs` (`0`: the first `n`, as
    /// [`Background::at_rate`]). The resampler runs over the window and 64 samples either
    /// side, so a window's samples do not depend on the rest of the recording.
    ///
    /// # Errors
    /// As [`Background::at_rate`], and [`Error::Parameter`] (`background_offset`) unless
    /// `offset` is finite and in `[0, 1]`.
    pub fn window_at_rate(&self, fs: f64, offset: f64, n: usize) -> Result<Vec<f64>, Error> {
        check_offset(offset)?;
        let ratio = self.sample_rate_hz / fs;
        let q = ratio.round();
        if !(q >= 1.0 && (ratio - q).abs() <= RATIO_TOLERANCE * ratio) {
            return Err(Error::BackgroundRate {
                recording: self.source.clone(),
                rate_hz: self.sample_rate_hz,
                fs_hz: fs,
            });
        }
        let q = q as usize;
        let available = self.samples_m_s2.len().div_ceil(q);
        if available < n {
            return Err(Error::BackgroundTooShort {
                recording: self.source.clone(),
                available,
                needed: n,
                fs_hz: fs,
            });
        }
        let first = (offset * (available - n) as f64).round() as usize;
        // decimate only what is needed (plus the filter's settling on either side)
        let from = first.saturating_sub(64) * q;
        let take = ((first + n) * q + 64 * q).min(self.samples_m_s2.len());
        let mut y = diagnostics::resample::decimate(&self.samples_m_s2[from..take], q)?;
        let skip = first - from / q;
        y.drain(..skip);
        y.truncate(n);
        Ok(y)
    }
}

/// `offset` if it is a valid background offset, a fraction in `[0, 1]` of the room a
/// recording leaves, else [`Error::Parameter`] naming `background_offset`.
pub(crate) fn check_offset(offset: f64) -> Result<f64, Error> {
    Ok(check::in_range(
        "background_offset",
        offset,
        0.0..=1.0,
        "a fraction in [0, 1] of the recording's room",
    )?)
}

/// `FILE[:KEY]` → (file, key), key `DE` when absent (a `:` followed by a path separator,
/// as in `C:\`, is part of the file name).
pub fn split_spec(spec: &str) -> (PathBuf, &str) {
    match spec.rsplit_once(':') {
        Some((file, key)) if !file.is_empty() && !key.is_empty() && !key.contains(['/', '\\']) => {
            (PathBuf::from(file), key)
        }
        _ => (PathBuf::from(spec), "DE"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spec_splits_file_and_key() {
        assert_eq!(split_spec("a/b.npz:FE"), (PathBuf::from("a/b.npz"), "FE"));
        assert_eq!(split_spec("a/b.npz"), (PathBuf::from("a/b.npz"), "DE"));
        assert_eq!(split_spec("C:\\x.npz"), (PathBuf::from("C:\\x.npz"), "DE"));
    }

    #[test]
    fn rates_must_be_in_integer_ratio_and_the_recording_long_enough() {
        let b = Background::from_samples(vec![0.1; 4000], 48_000.0, "test").unwrap();
        assert_eq!(b.at_rate(12_000.0, 1000).unwrap().len(), 1000);
        let name = |e: Error| e.parameter_name().unwrap_or_else(|| panic!("{e}"));
        assert_eq!(name(b.at_rate(20_000.0, 100).unwrap_err()), "background");
        assert_eq!(name(b.at_rate(12_000.0, 1001).unwrap_err()), "background");
        assert_eq!(name(b.at_rate(96_000.0, 10).unwrap_err()), "background");
        // a window at an offset: the samples of the whole recording's resampling there
        let ramp: Vec<f64> = (0..48_000).map(|k| (k as f64 * 0.01).sin()).collect();
        let r = Background::from_samples(ramp, 48_000.0, "ramp").unwrap();
        let whole = r.at_rate(12_000.0, 12_000).unwrap();
        let w = r.window_at_rate(12_000.0, 0.5, 1000).unwrap();
        let first = (0.5 * (12_000 - 1000) as f64).round() as usize;
        for (a, b) in w.iter().zip(&whole[first..]).skip(8).take(984) {
            assert!((a - b).abs() < 1e-6, "{a} vs {b}");
        }
        assert_eq!(
            name(r.window_at_rate(12_000.0, 1.5, 10).unwrap_err()),
            "background_offset"
        );
        let e = Background::from_samples(vec![f64::NAN], 1.0, "x").unwrap_err();
        assert_eq!(name(e), "background");
        assert!(matches!(
            Background::from_samples(vec![1.0], -1.0, "x"),
            Err(Error::Parameter(p)) if p.name == "background_rate_hz"
        ));
    }
}
