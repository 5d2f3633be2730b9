//! A recording and its diagnosis: what a report row and its figures are drawn from.

use bearing_kinematics::check;
use diagnostics::diagnosis::{diagnose_in_orders, Diagnosis, DiagnosisConfig, Verdict};
use diagnostics::frequencies::Geometry;
use diagnostics::order::ShaftAngle;

use crate::error::Error;
use crate::labels::{diagnose_signal, CwruRecord};
use bearing_io as io;
use bearing_simulation::ScenarioResult;

/// One vibration signal to diagnose and draw: its name, samples, sample rate, shaft
/// speed, the unit of its samples and, when known, the fault it is labelled with.
#[derive(Debug, Clone, PartialEq)]
pub struct Recording {
    name: String,
    samples: Vec<f64>,
    sample_rate_hz: f64,
    rpm: f64,
    unit: String,
    label: Option<Verdict>,
    shaft_angle: Option<ShaftAngle>,
}

impl Recording {
    /// A measured signal `samples` at `sample_rate_hz` (Hz) from a shaft turning at `rpm`;
    /// the unit is `g` until [`Recording::with_unit`] says otherwise, and there is no label.
    ///
    /// # Errors
    /// [`Error::Parameter`] for a sample rate or speed that is not finite and positive,
    /// [`Error::NoSamples`] for no samples, [`Error::NonFiniteSample`] for a sample
    /// that is not finite.
    pub fn new(
        name: impl Into<String>,
        samples: Vec<f64>,
        sample_rate_hz: f64,
        rpm: f64,
    ) -> Result<Self, Error> {
        check::positive("sample_rate_hz", sample_rate_hz)?;
        check::positive("rpm", rpm)?;
        if let Some(i) = samples.iter().position(|v| !v.is_finite()) {
            return Err(Error::NonFiniteSample {
                index: i,
                value: samples[i],
            });
        }
        if samples.is_empty() {
            return Err(Error::NoSamples);
        }
        Ok(Self {
            name: name.into(),
            samples,
            sample_rate_hz,
            rpm,
            unit: "g".into(),
            label: None,
            shaft_angle: None,
        })
    }

    /// The vertical acceleration `ÿ` of a simulation after its settling time (the part
    /// its envelope analysis reads), in m/s², named after the bearing, defect angles and
    /// speed, e.g. `simulated cwru_6205, defect at 270°, 1797 rpm`.
    ///
    /// # Errors
    /// As [`Recording::new`].
    pub fn from_scenario(result: &ScenarioResult) -> Result<Self, Error> {
        let defects: Vec<String> = result
            .defect_deg
            .iter()
            .map(|d| format!("{d:.0}°"))
            .collect();
        let defects = if defects.is_empty() {
            "no defect".to_owned()
        } else {
            format!("defect at {}", defects.join(", "))
        };
        let samples = result.signal.ay[result.analysed_from.min(result.signal.ay.len())..].to_vec();
        Self::new(
            format!(
                "simulated {}, {defects}, {} rpm",
                result.bearing, result.shaft_rpm
            ),
            samples,
            result.signal.sample_rate_hz,
            result.shaft_rpm,
        )?
        .with_unit("m/s²")
    }

    /// The faulty bearing's channel (in g; `DE`, or `FE` for fan-end records,
    /// [`CwruRecord::channel`]) of a CWRU record, named by its file stem and labelled
    /// with the fault its name states, at its name's sample rate and speed.
    ///
    /// # Errors
    /// [`Error::Io`] if the file cannot be read; as [`Recording::new`].
    pub fn from_cwru(record: &CwruRecord) -> Result<Self, Error> {
        let name = record.name.strip_suffix(".npz").unwrap_or(&record.name);
        Ok(Self::new(
            name,
            io::read_npz(&record.path, &record.channel)?,
            record.sample_rate_hz,
            record.rpm,
        )?
        .with_label(record.expected))
    }

    /// Names the unit of the samples, e.g. `g` or `m/s²` (shown on the figures' axes).
    ///
    /// # Errors
    /// [`Error::BlankUnit`] for an empty name.
    pub fn with_unit(mut self, unit: &str) -> Result<Self, Error> {
        if unit.trim().is_empty() {
            return Err(Error::BlankUnit {
                unit: unit.to_owned(),
            });
        }
        self.unit = unit.trim().to_owned();
        Ok(self)
    }

    /// The samples multiplied by `factor`, in `unit`: e.g. a simulation in m/s² shown in
    /// g beside a measured record, `.with_scale(1.0 / STANDARD_GRAVITY_M_S2, "g")` ([`bearing_kinematics::units::STANDARD_GRAVITY_M_S2`]).
    ///
    /// # Errors
    /// [`Error::Parameter`] for a factor that is not finite and positive; as
    /// [`Recording::with_unit`].
    pub fn with_scale(mut self, factor: f64, unit: &str) -> Result<Self, Error> {
        check::positive("factor", factor)?;
        self = self.with_unit(unit)?;
        for v in &mut self.samples {
            *v *= factor;
        }
        Ok(self)
    }

    /// Labels the recording with the fault it is known to have ([`Verdict::None`] for a
    /// healthy bearing), e.g. read from a CWRU file name.
    pub fn with_label(mut self, label: Verdict) -> Self {
        self.label = Some(label);
        self
    }

    /// Order-tracks the recording by `angle`, the shaft angle of its samples (an angle
    /// array such as the simulation's `shaft_angle`, a tacho or a speed profile): it is
    /// diagnosed over shaft orders ([`diagnose_in_orders`]) and its figures show the
    /// envelope order spectrum instead of the envelope spectrum.
    ///
    /// # Errors
    /// [`Error::ShaftAngleRate`] if the angle's sample rate is not the recording's.
    pub fn with_shaft_angle(mut self, angle: ShaftAngle) -> Result<Self, Error> {
        if angle.fs() != self.sample_rate_hz {
            return Err(Error::ShaftAngleRate {
                angle_hz: angle.fs(),
                recording_hz: self.sample_rate_hz,
            });
        }
        self.shaft_angle = Some(angle);
        Ok(self)
    }

    /// The shaft angle, for an order-tracked recording.
    pub fn shaft_angle(&self) -> Option<&ShaftAngle> {
        self.shaft_angle.as_ref()
    }

    /// The name shown in the report and the figures' titles.
    pub fn name(&self) -> &str {
        &self.name
    }
    /// The samples.
    pub fn samples(&self) -> &[f64] {
        &self.samples
    }
    /// Sample rate, Hz.
    pub fn sample_rate_hz(&self) -> f64 {
        self.sample_rate_hz
    }
    /// Shaft speed given for the diagnosis, rpm.
    pub fn rpm(&self) -> f64 {
        self.rpm
    }
    /// Unit of the samples.
    pub fn unit(&self) -> &str {
        &self.unit
    }
    /// The fault it is labelled with, if known.
    pub fn label(&self) -> Option<Verdict> {
        self.label
    }
}

/// A [`Recording`] with its [`Diagnosis`] and the settings that made it.
#[derive(Debug, Clone, PartialEq)]
pub struct DiagnosedRecord {
    recording: Recording,
    config: DiagnosisConfig,
    diagnosis: Diagnosis,
}

impl DiagnosedRecord {
    /// Diagnoses `recording` for a bearing of `geometry` with `config`: over shaft
    /// orders ([`diagnose_in_orders`]) when it is order-tracked
    /// ([`Recording::with_shaft_angle`]), else over frequency.
    ///
    /// # Errors
    /// [`Error::Diagnostics`] as [`diagnostics::diagnosis::diagnose`] and
    /// [`diagnose_in_orders`].
    pub fn new(
        recording: Recording,
        geometry: &Geometry,
        config: &DiagnosisConfig,
    ) -> Result<Self, Error> {
        let diagnosis = match &recording.shaft_angle {
            Some(angle) => diagnose_in_orders(&recording.samples, angle, geometry, config)?,
            None => diagnose_signal(
                &recording.samples,
                recording.sample_rate_hz,
                recording.rpm,
                geometry,
                config,
            )?,
        };
        Ok(Self {
            recording,
            config: *config,
            diagnosis,
        })
    }

    /// The recording.
    pub fn recording(&self) -> &Recording {
        &self.recording
    }
    /// The settings of the diagnosis.
    pub fn config(&self) -> &DiagnosisConfig {
        &self.config
    }
    /// The diagnosis.
    pub fn diagnosis(&self) -> &Diagnosis {
        &self.diagnosis
    }
    /// Whether the verdict equals the label (`None` without a label).
    pub fn is_correct(&self) -> Option<bool> {
        self.recording.label.map(|l| l == self.diagnosis.verdict)
    }
}
