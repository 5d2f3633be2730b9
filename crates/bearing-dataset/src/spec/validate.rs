//! Parsing a spec (TOML or JSON) and checking every field, each error naming the field.
//!
//! Every error is a [`DatasetError::Invalid`] naming the field as `signal.field` or
//! `group[i].field` with the value and the rule it breaks (a positive duration and
//! sample rate, a slip in [0, 10] %, a roughness in [0, 10] µm, the rig's 12 kHz and
//! settling time, one noise setting, ...). A valid spec also holds its record numbering
//! (each group's first id) and its presets' default speed and load.

use std::path::Path;

use super::axes::{dynamics_fields, AXES, DEFECT_DEG, DYNAMICS_START, ROTOR_START, SLIP};
use super::grammar::{SignalSpec, Spec};
use super::param::Param;
use crate::DatasetError;
use bearing_kinematics::check;
use bearing_model::RollingElements;
use bearing_model::{Race, Shape};
use bearing_rig::fan_end::RigEnd;
use bearing_rig::measurement::Background;
use bearing_rig::{CwruRig, RigDynamics, RIG_SAMPLE_RATE_HZ};
use bearing_simulation::scenario::{check_clearance_um, check_roughness_um, RotorForces};
use bearing_simulation::{Bearing, Scenario};

impl Param {
    /// Checks that every value a record can take satisfies `ok` (the fixed, grid and
    /// choice values, the bounds of a uniform or log-uniform range; a normal draw is
    /// checked when its record is built), else an error naming `name` with `reason`.
    fn check_values(
        &self,
        name: &str,
        ok: impl Fn(f64) -> bool,
        reason: &str,
    ) -> Result<(), DatasetError> {
        let values: &[f64] = match self {
            Param::Fixed(v) => std::slice::from_ref(v),
            Param::Grid(v) | Param::Choice(v) => v,
            Param::Uniform { low, high } | Param::LogUniform { low, high } => &[*low, *high],
            Param::Normal { .. } => &[],
        };
        match values.iter().find(|&&v| !ok(v)) {
            Some(v) => Err(DatasetError::invalid(name, v, reason)),
            None => Ok(()),
        }
    }

    fn validate(&self, name: &str) -> Result<(), DatasetError> {
        let bad = |reason: &str| Err(DatasetError::invalid(name, format!("{self:?}"), reason));
        let all_finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        match self {
            Param::Fixed(v) if !v.is_finite() => bad("must be finite"),
            Param::Grid(v) | Param::Choice(v) if v.is_empty() => bad("needs at least one value"),
            Param::Grid(v) | Param::Choice(v) if !all_finite(v) => bad("values must be finite"),
            Param::Uniform { low, high } if !(all_finite(&[*low, *high]) && low < high) => {
                bad("needs finite bounds with low < high")
            }
            Param::LogUniform { low, high }
                if !(all_finite(&[*low, *high]) && *low > 0.0 && low < high) =>
            {
                bad("needs finite bounds with 0 < low < high")
            }
            Param::Normal { mean, std } if !(all_finite(&[*mean, *std]) && *std >= 0.0) => {
                bad("needs a finite mean and a finite std >= 0")
            }
            _ => Ok(()),
        }
    }
}

impl SignalSpec {
    fn validate(&self) -> Result<(), DatasetError> {
        if let Some(d) = self.duration_s {
            return Err(DatasetError::invalid(
                "signal.duration_s",
                d,
                "renamed `record_s` (the record's length after settle_s); `duration_s` means \
                 the simulated time, the settling included, everywhere else",
            ));
        }
        let record_s = self.record_s.ok_or_else(|| {
            DatasetError::invalid("signal.record_s", "missing", "the record's length, s")
        })?;
        check::positive("signal.record_s", record_s)?;
        check::positive("signal.sample_rate_hz", self.sample_rate_hz)?;
        check::non_negative("signal.settle_s", self.settle_s)?;
        if self.samples() == 0 {
            return Err(DatasetError::invalid(
                "signal.record_s",
                record_s,
                "gives no sample at this sample rate",
            ));
        }
        if self.channels.is_empty() {
            return Err(DatasetError::invalid(
                "signal.channels",
                "[]",
                "name at least one channel",
            ));
        }
        if self.oversampling == Some(0) {
            return Err(DatasetError::invalid(
                "signal.oversampling",
                0,
                "must be >= 1 (1 = point sampling)",
            ));
        }
        Ok(())
    }
}

impl Spec {
    /// Parses and validates a TOML spec.
    ///
    /// # Errors
    /// [`DatasetError::Toml`] with line and column for a syntax error, an unknown field or
    /// a wrong type; [`DatasetError::Invalid`] for a value out of range.
    pub fn from_toml_str(text: &str) -> Result<Self, DatasetError> {
        toml::from_str::<Spec>(text)?.validated()
    }

    /// Parses and validates a JSON spec (same structure as the TOML one).
    ///
    /// # Errors
    /// As [`Spec::from_toml_str`], with [`DatasetError::Json`].
    pub fn from_json_str(text: &str) -> Result<Self, DatasetError> {
        serde_json::from_str::<Spec>(text)?.validated()
    }

    /// Reads a spec file: JSON if its extension is `.json`, TOML otherwise.
    ///
    /// # Errors
    /// [`DatasetError::Io`] if it cannot be read, otherwise as [`Spec::from_toml_str`].
    pub fn from_path(path: impl AsRef<Path>) -> Result<Self, DatasetError> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(DatasetError::io(path))?;
        if path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("json"))
        {
            Self::from_json_str(&text)
        } else {
            Self::from_toml_str(&text)
        }
    }

    fn validated(mut self) -> Result<Self, DatasetError> {
        self.signal.validate()?;
        if self.records_per_shard == 0 {
            return Err(DatasetError::invalid(
                "records_per_shard",
                0,
                "must be >= 1",
            ));
        }
        if self.groups.is_empty() {
            return Err(DatasetError::invalid(
                "group",
                "[]",
                "the spec needs at least one [[group]]",
            ));
        }
        let mut starts = vec![0u64];
        for (gi, g) in self.groups.iter().enumerate() {
            let field = |f: &str| format!("group[{gi}].{f}");
            if g.repeats == 0 {
                return Err(DatasetError::invalid(field("repeats"), 0, "must be >= 1"));
            }
            let (bearing, defaults) = if let Some(end) = g.rig_end() {
                let r = CwruRig::for_end(end);
                (end.bearing(), (r.shaft_rpm(), r.load_n()))
            } else {
                let bearing = Bearing::from_name(&g.preset).map_err(|e| {
                    DatasetError::invalid(
                        field("preset"),
                        &g.preset,
                        format!("{e}, or the sensor presets cwru_rig, cwru_rig_fe"),
                    )
                })?;
                let s = Scenario::new(bearing.clone())?;
                (bearing, (s.shaft_rpm(), s.load_n()))
            };
            self.preset_defaults.push(defaults);
            for (name, p) in AXES.iter().zip(g.params()) {
                if let Some(p) = p {
                    p.validate(&field(name))?;
                }
            }
            if let Some(p) = &g.slip_percent {
                p.check_values(
                    &field("slip_percent"),
                    |v| (0.0..=10.0).contains(&v),
                    "a percentage in [0, 10]",
                )?;
            }
            if let Some(p) = &g.ball_axis_wander_deg {
                p.check_values(
                    &field("ball_axis_wander_deg"),
                    |v| (0.0..=180.0).contains(&v),
                    "an rms angle in [0, 180] degrees",
                )?;
            }
            if let Some(p) = &g.roughness_um {
                p.check_values(
                    &field("roughness_um"),
                    |v| check_roughness_um(v).is_ok(),
                    "an rms roughness in [0, 10] µm",
                )?;
            }
            if let Some(p) = &g.diametral_clearance_um {
                // the geometry's rule (its preload limit), as its error words it
                let rule = match check_clearance_um(&bearing, f64::MIN) {
                    Err(bearing_simulation::Error::Parameter(e)) => e.expected,
                    _ => "a diametral clearance above the geometry's preload limit, µm",
                };
                p.check_values(
                    &field("diametral_clearance_um"),
                    |v| check_clearance_um(&bearing, v).is_ok(),
                    rule,
                )?;
            }
            let params = g.params();
            for (i, name) in RotorForces::NAMES.iter().enumerate() {
                if let Some(p) = params[ROTOR_START + i] {
                    p.check_values(
                        &field(name),
                        |v| RotorForces::check_field(i, v).is_ok(),
                        RotorForces::RULES[i],
                    )?;
                }
            }
            if let Some(r) = &g.rolling_elements {
                if RollingElements::from_name(r).is_none() {
                    return Err(DatasetError::invalid(
                        field("rolling_elements"),
                        r,
                        "inertial or quasi_static",
                    ));
                }
            }
            self.validate_sensor(gi)?;
            match g.fault {
                None => {
                    if let Some(name) = AXES[DEFECT_DEG..SLIP]
                        .iter()
                        .zip(&g.params()[DEFECT_DEG..SLIP])
                        .find_map(|(n, p)| p.as_ref().map(|_| n))
                    {
                        return Err(DatasetError::invalid(
                            field(name),
                            "given",
                            "a group with fault = \"none\" has no defect",
                        ));
                    }
                }
                Some(race) => {
                    // the rig places its inner and ball pits itself (`pit_position_deg`)
                    let positioned = !g.is_rig() || race == Race::Outer;
                    if g.defect_deg.is_some() && !positioned {
                        return Err(DatasetError::invalid(
                            field("defect_deg"),
                            "given",
                            "preset cwru_rig places an inner-race pit at 270° and a ball \
                             pit facing the outer race at t = 0; only an outer-race pit \
                             takes a position",
                        ));
                    }
                    if g.defect_deg.is_none() && positioned {
                        return Err(DatasetError::invalid(
                            field("defect_deg"),
                            "missing",
                            "a defect needs its position",
                        ));
                    }
                }
            }
            let n = g.records().ok_or_else(|| {
                DatasetError::invalid(
                    field("repeats"),
                    g.repeats,
                    "the group's record count overflows 64 bits",
                )
            })?;
            let last = *starts.last().unwrap_or(&0);
            starts.push(last.checked_add(n).ok_or_else(|| {
                DatasetError::invalid("group", gi, "the record count overflows 64 bits")
            })?);
        }
        if let Some(c) = self.signal.channels.iter().find(|c| c.needs_sensor()) {
            if let Some((gi, g)) = self.groups.iter().enumerate().find(|(_, g)| !g.is_rig()) {
                return Err(DatasetError::invalid(
                    "signal.channels",
                    c.name(),
                    format!(
                        "needs the sensor of preset {} in every group; group[{gi}] has \
                         preset `{}`",
                        c.rig_end()
                            .map_or("cwru_rig or cwru_rig_fe", |e| e.preset()),
                        g.preset
                    ),
                ));
            }
        }
        // a measured channel is one end's: `DE` every group cwru_rig, `FE` cwru_rig_fe,
        // unless both are listed (each record fills its own end's, the other is zeros)
        let listed = |e: RigEnd| self.signal.channels.iter().any(|c| c.rig_end() == Some(e));
        for c in &self.signal.channels {
            let Some(end) = c.rig_end() else { continue };
            let other = self
                .groups
                .iter()
                .enumerate()
                .find(|(_, g)| g.rig_end().is_some_and(|e| e != end && !listed(e)));
            if let Some((gi, g)) = other {
                return Err(DatasetError::invalid(
                    "signal.channels",
                    c.name(),
                    format!(
                        "is the measured channel of preset {} only; group[{gi}] has preset \
                         `{}` (its channel: {}; `sensor` is every rig's)",
                        end.preset(),
                        g.preset,
                        RigEnd::from_preset(&g.preset).unwrap_or_default().channel()
                    ),
                ));
            }
        }
        self.starts = starts;
        Ok(self)
    }

    /// Checks the sensor fields of group `gi`: only on `cwru_rig` (or `cwru_rig_fe`), which takes no
    /// defect sizes, runs at 12 kHz with its own settling time and oversampling, and
    /// takes at most one of the noise settings.
    fn validate_sensor(&self, gi: usize) -> Result<(), DatasetError> {
        let g = &self.groups[gi];
        let field = |f: &str| format!("group[{gi}].{f}");
        let sensor_fields = [
            ("cwru_size_in", g.cwru_size_in.is_some()),
            ("noise_snr_db", g.noise_snr_db.is_some()),
            ("noise_density", g.noise_density.is_some()),
            ("no_noise", g.no_noise),
            ("background", g.background.is_some()),
            ("contact_patch", g.contact_patch),
            ("backgrounds", g.backgrounds.is_some()),
            ("background_offset", g.background_offset.is_some()),
        ];
        let params = g.params();
        let dynamics = dynamics_fields().iter().zip(&params[DYNAMICS_START..]);
        let sensor_fields: Vec<(&str, bool)> = sensor_fields
            .into_iter()
            .chain(dynamics.map(|(n, p)| (*n, p.is_some())))
            .collect();
        if !g.is_rig() {
            return match sensor_fields.iter().find(|(_, given)| *given) {
                Some((name, _)) => Err(DatasetError::invalid(
                    field(name),
                    "given",
                    format!(
                        "needs the sensor of preset = \"cwru_rig\" (or \"cwru_rig_fe\"), not `{}`",
                        g.preset
                    ),
                )),
                None => Ok(()),
            };
        }
        let rig = g.rig_end().unwrap_or_default().preset();
        let mut sizes = AXES[DEFECT_DEG + 1..SLIP]
            .iter()
            .zip(&params[DEFECT_DEG + 1..SLIP]);
        if let Some((name, _)) = sizes.find(|(_, p)| p.is_some()) {
            return Err(DatasetError::invalid(
                field(name),
                "given",
                format!("preset {rig}'s defects are EDM pits of cwru_size_in inches"),
            ));
        }
        if g.shape != Shape::EdgeRadius {
            return Err(DatasetError::invalid(
                field("shape"),
                g.shape.name(),
                format!("preset {rig}'s defects are EDM pits of cwru_size_in inches"),
            ));
        }
        let fs = self.signal.sample_rate_hz;
        if fs != RIG_SAMPLE_RATE_HZ {
            return Err(DatasetError::invalid(
                "signal.sample_rate_hz",
                fs,
                format!("preset {rig} (group[{gi}]) records at {RIG_SAMPLE_RATE_HZ} Hz"),
            ));
        }
        let settle = CwruRig::new().settle_s();
        if self.signal.settle_s != settle {
            return Err(DatasetError::invalid(
                "signal.settle_s",
                self.signal.settle_s,
                format!("preset {rig} (group[{gi}]) settles for {settle} s"),
            ));
        }
        if let Some(q) = self.signal.oversampling {
            return Err(DatasetError::invalid(
                "signal.oversampling",
                q,
                format!("preset {rig} (group[{gi}]) uses its automatic oversampling"),
            ));
        }
        if let Some(p) = &g.cwru_size_in {
            p.check_values(
                &field("cwru_size_in"),
                |v| v > 0.0,
                "must be positive (inches)",
            )?;
        }
        if let Some(p) = &g.noise_density {
            p.check_values(
                &field("noise_density"),
                |v| v > 0.0,
                "must be positive ((m/s²)/√Hz)",
            )?;
        }
        for (name, p) in dynamics_fields().iter().zip(&params[DYNAMICS_START..]) {
            let Some(p) = p else { continue };
            if name.ends_with("_deg") {
                continue; // any finite angle (checked by `Param::validate`)
            }
            if *name == "resonance_frequency_ratio" {
                let ok = |v| {
                    RigDynamics::default()
                        .with_resonance_frequency_ratio(v)
                        .is_ok()
                };
                p.check_values(&field(name), ok, "must lie in [0.2, 5]")?;
            } else if name.ends_with("damping_ratio") {
                p.check_values(&field(name), |v| v > 0.0 && v < 1.0, "must be in (0, 1)")?;
            } else {
                p.check_values(&field(name), |v| v > 0.0, "must be positive")?;
            }
        }
        let noises = [
            ("noise_snr_db", g.noise_snr_db.is_some()),
            ("noise_density", g.noise_density.is_some()),
            ("no_noise", g.no_noise),
        ];
        let given: Vec<&str> = noises.iter().filter(|n| n.1).map(|n| n.0).collect();
        if given.len() > 1 {
            return Err(DatasetError::invalid(
                field(given[1]),
                "given",
                format!("conflicts with `{}`: give one noise setting", given[0]),
            ));
        }
        if let Some(b) = &g.background {
            Background::read_cwru_spec(b, fs)
                .map_err(|e| DatasetError::invalid(field("background"), b, e.to_string()))?;
        }
        if let Some(list) = &g.backgrounds {
            if g.background.is_some() {
                return Err(DatasetError::invalid(
                    field("backgrounds"),
                    "given",
                    "conflicts with `background`: give one or the other",
                ));
            }
            if list.is_empty() {
                return Err(DatasetError::invalid(
                    field("backgrounds"),
                    "[]",
                    "needs at least one recording",
                ));
            }
            for (i, b) in list.iter().enumerate() {
                Background::read_cwru_spec(b, fs).map_err(|e| {
                    DatasetError::invalid(field(&format!("backgrounds[{i}]")), b, e.to_string())
                })?;
            }
        }
        if let Some(p) = &g.background_offset {
            if g.background.is_none() && g.backgrounds.is_none() {
                return Err(DatasetError::invalid(
                    field("background_offset"),
                    "given",
                    "needs a `background` or `backgrounds`",
                ));
            }
            p.check_values(
                &field("background_offset"),
                |v| (0.0..=1.0).contains(&v),
                "a fraction in [0, 1]",
            )?;
        }
        Ok(())
    }
}
