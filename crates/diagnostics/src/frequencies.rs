//! Characteristic fault frequencies of a rolling-element bearing, fault bands and
//! band metrics.
//!
//! For `n` rolling elements of diameter `d` on pitch diameter `D`, contact angle
//! `α`, stationary outer ring and shaft (inner ring) frequency `f_r`, with
//! `γ = (d/D) cos α` (pure rolling, no slip):
//!
//! ```text
//! FTF  = f_r/2 (1 − γ)            cage (fundamental train) frequency
//! BPFO = n f_r/2 (1 − γ)          ball pass frequency, outer race
//! BPFI = n f_r/2 (1 + γ)          ball pass frequency, inner race
//! BSF  = D f_r/(2d) (1 − γ²)      ball spin frequency (once per ball revolution)
//! 2BSF = 2 BSF                    a ball defect strikes both races each revolution
//! ```
//!
//! Lengths may be in any unit (only `d/D` matters); the angle is in radians.
//! [`BearingGeometry::fault_multiples`] gives the frequencies as multiples of shaft
//! speed, [`BearingGeometry::fault_frequencies`] in Hz for a shaft speed in Hz.
//! Real bearings slip by 1–2 %, so a fault line is searched in a band
//! `f (1 ± slip)` around each nominal frequency ([`FaultBand`]).
//!
//! ```
//! use diagnostics::frequencies::BearingGeometry;
//! let m = BearingGeometry::cwru_6205().fault_multiples();
//! assert!((m.bpfo - 3.5848).abs() < 1e-3); // CWRU's published multiple
//! ```

use crate::error::{check_positive, DiagnosticsError, Result};
use crate::spectrum::Spectrum;

/// Bearing geometry needed for the kinematic frequencies.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct BearingGeometry {
    n_balls: usize,
    ball_diameter: f64,
    pitch_diameter: f64,
    contact_angle_rad: f64,
}

impl BearingGeometry {
    /// Validated geometry.
    ///
    /// # Errors
    /// [`DiagnosticsError::OutOfRange`] if `n_balls == 0`, the contact angle is not in
    /// `[0, π/2)` or `ball_diameter >= pitch_diameter`;
    /// [`DiagnosticsError::NotPositive`] for a non-positive diameter.
    pub fn new(
        n_balls: usize,
        ball_diameter: f64,
        pitch_diameter: f64,
        contact_angle_rad: f64,
    ) -> Result<Self> {
        if n_balls == 0 {
            return Err(DiagnosticsError::OutOfRange {
                name: "n_balls",
                value: 0.0,
                expected: "at least 1",
            });
        }
        check_positive("ball_diameter", ball_diameter)?;
        check_positive("pitch_diameter", pitch_diameter)?;
        if ball_diameter >= pitch_diameter {
            return Err(DiagnosticsError::OutOfRange {
                name: "ball_diameter",
                value: ball_diameter,
                expected: "smaller than pitch_diameter",
            });
        }
        if !(0.0..core::f64::consts::FRAC_PI_2).contains(&contact_angle_rad) {
            return Err(DiagnosticsError::OutOfRange {
                name: "contact_angle_rad",
                value: contact_angle_rad,
                expected: "in [0, π/2) radians",
            });
        }
        Ok(Self {
            n_balls,
            ball_diameter,
            pitch_diameter,
            contact_angle_rad,
        })
    }

    /// SKF 6205-2RS JEM, drive end of the CWRU rig: 9 balls, d = 0.3126 in,
    /// D = 1.537 in, α = 0 (CWRU Bearing Data Center).
    pub fn cwru_6205() -> Self {
        Self {
            n_balls: 9,
            ball_diameter: 0.3126,
            pitch_diameter: 1.537,
            contact_angle_rad: 0.0,
        }
    }

    /// SKF 6203-2RS JEM, fan end of the CWRU rig: 8 balls, d = 0.2656 in,
    /// D = 1.122 in, α = 0 (CWRU Bearing Data Center).
    pub fn cwru_6203() -> Self {
        Self {
            n_balls: 8,
            ball_diameter: 0.2656,
            pitch_diameter: 1.122,
            contact_angle_rad: 0.0,
        }
    }

    /// Number of rolling elements.
    pub fn n_balls(&self) -> usize {
        self.n_balls
    }
    /// Ball diameter `d`.
    pub fn ball_diameter(&self) -> f64 {
        self.ball_diameter
    }
    /// Pitch diameter `D`.
    pub fn pitch_diameter(&self) -> f64 {
        self.pitch_diameter
    }
    /// Contact angle `α` in radians.
    pub fn contact_angle_rad(&self) -> f64 {
        self.contact_angle_rad
    }

    /// Fault frequencies as multiples of shaft speed (`shaft = 1`).
    pub fn fault_multiples(&self) -> FaultFrequencies {
        let g = self.ball_diameter / self.pitch_diameter * self.contact_angle_rad.cos();
        let n = self.n_balls as f64;
        let bsf = self.pitch_diameter / (2.0 * self.ball_diameter) * (1.0 - g * g);
        FaultFrequencies {
            shaft: 1.0,
            ftf: 0.5 * (1.0 - g),
            bpfo: 0.5 * n * (1.0 - g),
            bpfi: 0.5 * n * (1.0 + g),
            bsf,
            two_bsf: 2.0 * bsf,
        }
    }

    /// Fault frequencies in Hz for a shaft speed in Hz.
    ///
    /// # Errors
    /// [`DiagnosticsError::NotPositive`] for a bad `shaft_hz`.
    pub fn fault_frequencies(&self, shaft_hz: f64) -> Result<FaultFrequencies> {
        let s = check_positive("shaft_hz", shaft_hz)?;
        let m = self.fault_multiples();
        Ok(FaultFrequencies {
            shaft: s,
            ftf: m.ftf * s,
            bpfo: m.bpfo * s,
            bpfi: m.bpfi * s,
            bsf: m.bsf * s,
            two_bsf: m.two_bsf * s,
        })
    }
}

/// Kinematic frequencies, either in Hz or as multiples of shaft speed (`shaft = 1`).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct FaultFrequencies {
    /// Shaft rotation frequency.
    pub shaft: f64,
    /// Fundamental train (cage) frequency.
    pub ftf: f64,
    /// Ball pass frequency, outer race.
    pub bpfo: f64,
    /// Ball pass frequency, inner race.
    pub bpfi: f64,
    /// Ball spin frequency.
    pub bsf: f64,
    /// Twice the ball spin frequency.
    pub two_bsf: f64,
}

/// The three localised fault types and the line families they produce.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum FaultKind {
    /// Outer-race fault: harmonics of BPFO, no modulation (stationary defect).
    Outer,
    /// Inner-race fault: harmonics of BPFI with sidebands at the shaft frequency
    /// (the defect rotates through the load zone once per revolution).
    Inner,
    /// Rolling-element fault: harmonics of BSF (even ones often strongest, 2×BSF)
    /// with sidebands at the cage frequency FTF.
    Ball,
}

impl FaultKind {
    /// All kinds, in this order: outer, inner, ball.
    pub const ALL: [FaultKind; 3] = [FaultKind::Outer, FaultKind::Inner, FaultKind::Ball];

    /// Fundamental frequency of the family (BPFO, BPFI or BSF).
    pub fn fundamental(self, f: &FaultFrequencies) -> f64 {
        match self {
            FaultKind::Outer => f.bpfo,
            FaultKind::Inner => f.bpfi,
            FaultKind::Ball => f.bsf,
        }
    }

    /// Sideband spacing of the family: none (outer), shaft (inner), FTF (ball).
    pub fn sideband_spacing(self, f: &FaultFrequencies) -> Option<f64> {
        match self {
            FaultKind::Outer => None,
            FaultKind::Inner => Some(f.shaft),
            FaultKind::Ball => Some(f.ftf),
        }
    }

    /// Search bands for harmonics `1..=harmonics` and, around each, sidebands
    /// `±1..=sidebands` (none for the outer race), each `centre (1 ± slip)`.
    ///
    /// # Errors
    /// [`DiagnosticsError::OutOfRange`] if `harmonics == 0` or `slip` is not in
    /// `[0, 0.2]`.
    pub fn bands(
        self,
        f: &FaultFrequencies,
        harmonics: usize,
        sidebands: usize,
        slip: f64,
    ) -> Result<Vec<FaultBand>> {
        check_harmonics_slip(harmonics, slip)?;
        let f0 = self.fundamental(f);
        let spacing = self.sideband_spacing(f);
        let mut out = Vec::new();
        for h in 1..=harmonics {
            let c = h as f64 * f0;
            out.push(FaultBand::new(self, h, 0, c, slip));
            if let Some(sb) = spacing {
                for s in 1..=sidebands as i32 {
                    for sign in [-1, 1] {
                        let cs = c + (sign * s) as f64 * sb;
                        if cs > 0.0 {
                            out.push(FaultBand::new(self, h, sign * s, cs, slip));
                        }
                    }
                }
            }
        }
        Ok(out)
    }
}

pub(crate) fn check_harmonics_slip(harmonics: usize, slip: f64) -> Result<()> {
    if harmonics == 0 {
        return Err(DiagnosticsError::OutOfRange {
            name: "harmonics",
            value: 0.0,
            expected: "at least 1",
        });
    }
    if !(0.0..=0.2).contains(&slip) {
        return Err(DiagnosticsError::OutOfRange {
            name: "slip",
            value: slip,
            expected: "in [0, 0.2] (fraction of the nominal frequency)",
        });
    }
    Ok(())
}

/// A frequency band where one line of a fault family is expected.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct FaultBand {
    /// Fault family.
    pub kind: FaultKind,
    /// Harmonic number (1 = fundamental).
    pub harmonic: usize,
    /// Sideband index (0 = the harmonic itself, ±k = k spacings above/below).
    pub sideband: i32,
    /// Nominal frequency in Hz.
    pub centre_hz: f64,
    /// Lower edge `centre (1 − slip)` in Hz.
    pub low_hz: f64,
    /// Upper edge `centre (1 + slip)` in Hz.
    pub high_hz: f64,
}

impl FaultBand {
    fn new(kind: FaultKind, harmonic: usize, sideband: i32, centre_hz: f64, slip: f64) -> Self {
        Self {
            kind,
            harmonic,
            sideband,
            centre_hz,
            low_hz: centre_hz * (1.0 - slip),
            high_hz: centre_hz * (1.0 + slip),
        }
    }

    /// Peak and power of `spectrum` (an amplitude spectrum) in this band.
    ///
    /// If the band is narrower than a bin, the bin nearest to the centre is used.
    ///
    /// # Errors
    /// [`DiagnosticsError::OutOfRange`] if the band lies above the spectrum's last
    /// bin.
    pub fn metrics(&self, spectrum: &Spectrum) -> Result<BandMetrics> {
        BandMetrics::in_band(spectrum, self.low_hz, self.high_hz)
    }
}

/// Peak amplitude, its frequency and the power of an amplitude spectrum in a band.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct BandMetrics {
    /// Largest amplitude in the band.
    pub peak_amplitude: f64,
    /// Frequency of that bin in Hz.
    pub peak_frequency_hz: f64,
    /// Power in the band, `Σ A[k]² / (2 ENBW)` (the mean square of the sinusoids
    /// in the band; ENBW is [`Spectrum::noise_bandwidth_bins`]).
    pub band_power: f64,
}

impl BandMetrics {
    /// Metrics of `spectrum` on `[low_hz, high_hz]` (nearest bin to the centre if
    /// no bin falls inside).
    ///
    /// # Errors
    /// [`DiagnosticsError::OutOfRange`] if the band starts above the last bin or is
    /// not a finite increasing interval; [`DiagnosticsError::EmptyInput`] for an
    /// empty spectrum.
    pub fn in_band(spectrum: &Spectrum, low_hz: f64, high_hz: f64) -> Result<Self> {
        if spectrum.is_empty() {
            return Err(DiagnosticsError::EmptyInput { name: "spectrum" });
        }
        if !(low_hz.is_finite() && high_hz.is_finite() && low_hz <= high_hz) {
            return Err(DiagnosticsError::OutOfRange {
                name: "low_hz",
                value: low_hz,
                expected: "finite and not above high_hz",
            });
        }
        let top = spectrum.frequency(spectrum.len() - 1);
        if low_hz > top {
            return Err(DiagnosticsError::OutOfRange {
                name: "low_hz",
                value: low_hz,
                expected: "below the spectrum's highest frequency",
            });
        }
        let mut range = spectrum.bin_range(low_hz, high_hz);
        if range.is_empty() {
            let k = spectrum.nearest_bin(0.5 * (low_hz + high_hz));
            range = k..k + 1;
        }
        let (mut kmax, mut amax, mut sum2) = (range.start, f64::NEG_INFINITY, 0.0);
        for k in range {
            let a = spectrum.values[k];
            sum2 += a * a;
            if a > amax {
                amax = a;
                kmax = k;
            }
        }
        Ok(Self {
            peak_amplitude: amax,
            peak_frequency_hz: spectrum.frequency(kmax),
            band_power: sum2 / (2.0 * spectrum.noise_bandwidth_bins),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// CWRU's published multiples (Bearing Data Center, "bearing information").
    #[test]
    fn cwru_multiples() {
        let m = BearingGeometry::cwru_6205().fault_multiples();
        for (got, want) in [
            (m.bpfi, 5.4152),
            (m.bpfo, 3.5848),
            (m.ftf, 0.39828),
            (m.bsf, 2.3570),
        ] {
            assert!((got - want).abs() < 1e-3, "{got} vs {want}");
        }
        let m = BearingGeometry::cwru_6203().fault_multiples();
        for (got, want) in [
            (m.bpfi, 4.9469),
            (m.bpfo, 3.0530),
            (m.ftf, 0.3817),
            (m.bsf, 1.9940),
        ] {
            assert!((got - want).abs() < 1e-3, "{got} vs {want}");
        }
    }

    /// Identities of the kinematics: BPFO + BPFI = n f_r, BPFO = n FTF.
    #[test]
    fn kinematic_identities() {
        let g = BearingGeometry::new(11, 7.0, 40.0, 0.3).unwrap();
        let f = g.fault_frequencies(25.0).unwrap();
        assert!((f.bpfo + f.bpfi - 11.0 * 25.0).abs() < 1e-12);
        assert!((f.bpfo - 11.0 * f.ftf).abs() < 1e-12);
    }

    #[test]
    fn invalid_geometry() {
        assert!(BearingGeometry::new(0, 1.0, 5.0, 0.0).is_err());
        assert!(BearingGeometry::new(9, 5.0, 5.0, 0.0).is_err());
        assert!(BearingGeometry::new(9, 1.0, 5.0, 1.6).is_err());
        assert!(BearingGeometry::new(9, f64::NAN, 5.0, 0.0).is_err());
        assert!(BearingGeometry::cwru_6205()
            .fault_frequencies(-1.0)
            .is_err());
    }

    #[test]
    fn bands_and_metrics() {
        let f = BearingGeometry::cwru_6205()
            .fault_frequencies(30.0)
            .unwrap();
        let b = FaultKind::Inner.bands(&f, 2, 1, 0.02).unwrap();
        assert_eq!(b.len(), 6);
        assert_eq!((b[1].harmonic, b[1].sideband), (1, -1));
        assert!((b[1].centre_hz - (f.bpfi - 30.0)).abs() < 1e-12);
        assert_eq!(FaultKind::Outer.bands(&f, 3, 2, 0.02).unwrap().len(), 3);
        let s = Spectrum {
            frequency_step_hz: 1.0,
            values: vec![0.0, 1.0, 3.0, 2.0, 0.0],
            noise_bandwidth_bins: 1.0,
        };
        let m = BandMetrics::in_band(&s, 1.0, 3.0).unwrap();
        assert_eq!((m.peak_amplitude, m.peak_frequency_hz), (3.0, 2.0));
        assert!((m.band_power - 7.0).abs() < 1e-12);
        assert!(BandMetrics::in_band(&s, 10.0, 11.0).is_err());
    }
}
