//! WAVE `.wav` files, read and written with `hound`: integer PCM scaled to `[-1, 1)`,
//! 32-bit float taken as it is, one channel selected by index.

use std::fs::File;
use std::io::{BufReader, Read};
use std::path::Path;

use super::{check_columns, FormatError};
use crate::Error;

/// Samples of one channel of a WAVE file and the file's sample rate.
#[derive(Debug, Clone, PartialEq)]
pub struct WavSignal {
    /// The selected channel, scaled as described in the module docs.
    pub samples: Vec<f64>,
    /// Sample rate in Hz.
    pub sample_rate_hz: f64,
    /// Number of channels in the file.
    pub channels: usize,
}

fn wav_err(e: hound::Error) -> Error {
    match e {
        hound::Error::IoError(io) if io.kind() != std::io::ErrorKind::UnexpectedEof => {
            Error::Io(io)
        }
        other => FormatError::Wav(other.to_string()).into(),
    }
}

/// Reads channel `channel` (zero-based) from a WAVE byte stream.
///
/// # Errors
/// [`FormatError::Wav`] for malformed or truncated data, [`FormatError::MissingChannel`]
/// if the channel does not exist, [`FormatError::Empty`] if there are no samples.
pub fn read_wav_from<R: Read>(reader: R, channel: usize) -> Result<WavSignal, Error> {
    let reader = hound::WavReader::new(reader).map_err(wav_err)?;
    let spec = reader.spec();
    let channels = spec.channels as usize;
    if channel >= channels {
        return Err(FormatError::MissingChannel { channel, channels }.into());
    }
    let all: Vec<f64> = match spec.sample_format {
        hound::SampleFormat::Float => reader
            .into_samples::<f32>()
            .map(|s| s.map(f64::from))
            .collect::<Result<_, _>>()
            .map_err(wav_err)?,
        hound::SampleFormat::Int => {
            if spec.bits_per_sample == 0 || spec.bits_per_sample > 32 {
                return Err(FormatError::Wav(format!(
                    "unsupported bits per sample {}",
                    spec.bits_per_sample
                ))
                .into());
            }
            let scale = 2f64.powi(i32::from(spec.bits_per_sample) - 1);
            reader
                .into_samples::<i32>()
                .map(|s| s.map(|v| f64::from(v) / scale))
                .collect::<Result<_, _>>()
                .map_err(wav_err)?
        }
    };
    let samples: Vec<f64> = all.into_iter().skip(channel).step_by(channels).collect();
    if samples.is_empty() {
        return Err(FormatError::Empty.into());
    }
    Ok(WavSignal {
        samples,
        sample_rate_hz: f64::from(spec.sample_rate),
        channels,
    })
}

/// Reads channel `channel` (zero-based) of a `.wav` file.
///
/// # Errors
/// [`Error::Io`] if the file cannot be opened, otherwise as [`read_wav_from`].
pub fn read_wav(path: impl AsRef<Path>, channel: usize) -> Result<WavSignal, Error> {
    read_wav_from(BufReader::new(File::open(path)?), channel)
}

/// How samples are scaled when written to a 32-bit float WAVE file.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum WavNormalization {
    /// Write the values as they are (physical units; audio tools may clip beyond ±1).
    None,
    /// Divide every channel by the largest absolute value over all channels, so the
    /// loudest sample is ±1 (relative amplitudes of the channels are kept). This is the
    /// default: it makes the file playable.
    #[default]
    Peak,
    /// Divide by the given positive factor.
    Factor(f64),
}

/// Writes equal-length channels to a 32-bit IEEE-float WAVE file.
///
/// Returns the factor the samples were divided by (1 for [`WavNormalization::None`]), so
/// that physical units can be recovered as `wav_sample * factor`.
///
/// # Errors
/// [`FormatError::RaggedColumns`] for unequal channel lengths, [`FormatError::Unwritable`]
/// for a non-finite sample, a non-positive factor or a sample rate that is not a positive
/// integer below 2^32, [`Error::Io`] on write failure.
pub fn write_wav(
    path: impl AsRef<Path>,
    channels: &[&[f64]],
    sample_rate_hz: f64,
    normalization: WavNormalization,
) -> Result<f64, Error> {
    let n = check_columns(channels)?;
    if channels.len() > usize::from(u16::MAX) {
        return Err(FormatError::Unwritable(format!("{} channels", channels.len())).into());
    }
    if !((1.0..4.294_967e9).contains(&sample_rate_hz) && sample_rate_hz.fract() == 0.0) {
        return Err(FormatError::Unwritable(format!(
            "sample_rate_hz = {sample_rate_hz} (WAVE needs a positive integer rate)"
        ))
        .into());
    }
    if let Some(bad) = channels
        .iter()
        .flat_map(|c| c.iter())
        .find(|v| !v.is_finite())
    {
        return Err(FormatError::Unwritable(format!("non-finite sample {bad}")).into());
    }
    let factor = match normalization {
        WavNormalization::None => 1.0,
        WavNormalization::Peak => {
            let peak = channels
                .iter()
                .flat_map(|c| c.iter())
                .fold(0.0f64, |m, v| m.max(v.abs()));
            if peak > 0.0 {
                peak
            } else {
                1.0
            }
        }
        WavNormalization::Factor(f) => {
            if !(f.is_finite() && f > 0.0) {
                return Err(FormatError::Unwritable(format!(
                    "normalisation factor = {f} (must be finite and > 0)"
                ))
                .into());
            }
            f
        }
    };
    let spec = hound::WavSpec {
        channels: channels.len() as u16,
        sample_rate: sample_rate_hz as u32,
        bits_per_sample: 32,
        sample_format: hound::SampleFormat::Float,
    };
    let mut w = hound::WavWriter::create(path, spec).map_err(wav_err)?;
    for i in 0..n {
        for c in channels {
            w.write_sample((c[i] / factor) as f32).map_err(wav_err)?;
        }
    }
    w.finalize().map_err(wav_err)?;
    Ok(factor)
}
