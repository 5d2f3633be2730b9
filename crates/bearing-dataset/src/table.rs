//! The metadata table `metadata.parquet`: one row per record, in id order, with its
//! labels and every parameter, written with the `parquet` crate's column writers (no
//! Arrow), uncompressed, one row group.
//!
//! Columns: `id`, `shard`, `row` (position in the shard file), `seed`, `group`, `label`,
//! `fault` (`none`, `outer`, `inner`, `ball`), `preset`, `rpm`, `shaft_hz`, `load_n`, `defect_deg`,
//! `shape`, `defect_length_m`, `defect_depth_m`, `edge_radius_m` (null where a record has
//! no defect, or `edge_radius_m` for a shape without one), the kinematic `ftf_hz`,
//! `bpfo_hz`, `bpfi_hz`, `bsf_hz`, `slip_percent`, `ball_axis_wander_deg`, `roughness_um`,
//! `diametral_clearance_um` (the operating clearance the record runs with, µm: the drawn
//! one, else `cwru_rig`'s identified one; NaN where the bearing keeps its geometry's: a
//! model preset or `cwru_rig_fe` whose group gives none), the sensor settings of a `cwru_rig`
//! record (`cwru_size_in`, `noise_snr_db`, `noise_density` in (m/s²)/√Hz — the preset's
//! when neither is given, null without noise — `sensor_channel` (`DE` or `FE`: the channel that holds the
//! record; in a spec listing both, the other end's is zeros), `contact_patch` (`true`/`false`),
//! `background` (the one drawn from `backgrounds`) and `background_offset`; null for the model
//! presets), the rotor's forces (`unbalance_g_mm`, `misalignment_n`, `misalignment_4x_n`,
//! `mains_pull_n`, `mains_hz`; every record), the transmission path of a `cwru_rig` record (`housing_mass_kg`,
//! `housing_frequency_hz`, `housing_damping_ratio`, `resonance_frequency_scale`,
//! `resonance_damping_scale`, `resonance_frequency_ratio`, `resonance_axis_deg`,
//! `sensor_direction_deg`, `sensor_gain`: the drawn values, the
//! preset's where the group gives none; null for the model presets), and
//! `sample_rate_hz`, `record_s`, `settle_s`.

use std::io::Write;
use std::sync::Arc;

use parquet::basic::Compression;
use parquet::data_type::{ByteArray, ByteArrayType, DoubleType, Int64Type};
use parquet::file::properties::WriterProperties;
use parquet::file::writer::SerializedFileWriter;
use parquet::schema::parser::parse_message_type;
use rayon::prelude::*;

use super::spec::{dynamics_fields, Record, Spec};
use super::DatasetError;
use bearing_simulation::scenario::RotorForces;

/// One column's values.
enum Values {
    Int(Vec<i64>),
    Float(Vec<f64>),
    OptFloat(Vec<Option<f64>>),
    Text(Vec<String>),
    OptText(Vec<Option<String>>),
}

impl Values {
    fn schema(&self, name: &str) -> String {
        match self {
            Values::Int(_) => format!("REQUIRED INT64 {name};"),
            Values::Float(_) => format!("REQUIRED DOUBLE {name};"),
            Values::OptFloat(_) => format!("OPTIONAL DOUBLE {name};"),
            Values::Text(_) => format!("REQUIRED BYTE_ARRAY {name} (UTF8);"),
            Values::OptText(_) => format!("OPTIONAL BYTE_ARRAY {name} (UTF8);"),
        }
    }
}

fn text(v: &str) -> ByteArray {
    ByteArray::from(v.as_bytes().to_vec())
}

/// The definition levels and the present values of an optional column.
fn present<T: Clone, U>(v: &[Option<T>], f: impl Fn(&T) -> U) -> (Vec<U>, Vec<i16>) {
    let levels = v.iter().map(|x| i16::from(x.is_some())).collect();
    (v.iter().flatten().map(f).collect(), levels)
}

/// One record's row: the record, its fault frequencies (Hz) `[ftf, bpfo, bpfi, bsf]` and
/// shaft frequency.
struct Row {
    record: Record,
    shaft_hz: f64,
    lines_hz: [f64; 4],
}

/// The operating diametral clearance a record runs with, µm: the drawn one, else the
/// rig's own (`cwru_rig`: [`bearing_rig::DIAMETRAL_CLEARANCE_UM`]), NaN where none is
/// set (a model preset's or `cwru_rig_fe`'s geometry's).
fn clearance_used_um(record: &Record) -> f64 {
    record
        .diametral_clearance_um
        .or_else(|| {
            let end = record.sensor.as_ref()?.end;
            bearing_rig::CwruRig::for_end(end).diametral_clearance_um()
        })
        .unwrap_or(f64::NAN)
}

fn columns(spec: &Spec, rows: &[Row]) -> Vec<(&'static str, Values)> {
    let s = spec.signal();
    let rps = spec.records_per_shard();
    let int = |f: &dyn Fn(&Row) -> i64| Values::Int(rows.iter().map(f).collect());
    let float = |f: &dyn Fn(&Row) -> f64| Values::Float(rows.iter().map(f).collect());
    let opt = |f: &dyn Fn(&Row) -> Option<f64>| Values::OptFloat(rows.iter().map(f).collect());
    let fault = |r: &Row| r.record.fault;
    let mut cols = vec![
        ("id", int(&|r| r.record.id as i64)),
        ("shard", int(&|r| (r.record.id / rps) as i64)),
        ("row", int(&|r| (r.record.id % rps) as i64)),
        ("seed", int(&|r| r.record.seed as i64)),
        ("group", int(&|r| r.record.group as i64)),
        (
            "label",
            Values::Text(rows.iter().map(|r| r.record.label.clone()).collect()),
        ),
        (
            "fault",
            Values::Text(
                rows.iter()
                    .map(|r| {
                        r.record
                            .fault
                            .map_or("none", |f| f.race().label())
                            .to_owned()
                    })
                    .collect(),
            ),
        ),
        (
            "preset",
            Values::Text(rows.iter().map(|r| r.record.preset.clone()).collect()),
        ),
        ("rpm", float(&|r| r.record.rpm)),
        ("shaft_hz", float(&|r| r.shaft_hz)),
        ("load_n", float(&|r| r.record.load_n)),
        ("defect_deg", opt(&|r| fault(r).map(|f| f.position_deg()))),
        (
            "shape",
            Values::OptText(
                rows.iter()
                    .map(|r| fault(r).map(|f| f.profile().shape().name().to_owned()))
                    .collect(),
            ),
        ),
        (
            "defect_length_m",
            opt(&|r| fault(r).map(|f| f.profile().length_m())),
        ),
        (
            "defect_depth_m",
            opt(&|r| fault(r).map(|f| f.profile().depth_m())),
        ),
        (
            "edge_radius_m",
            opt(&|r| fault(r).and_then(|f| f.profile().edge_radius_m())),
        ),
        ("ftf_hz", float(&|r| r.lines_hz[0])),
        ("bpfo_hz", float(&|r| r.lines_hz[1])),
        ("bpfi_hz", float(&|r| r.lines_hz[2])),
        ("bsf_hz", float(&|r| r.lines_hz[3])),
        ("slip_percent", float(&|r| r.record.slip_percent)),
        (
            "rolling_elements",
            Values::Text(
                rows.iter()
                    .map(|r| r.record.rolling_elements.name().to_owned())
                    .collect(),
            ),
        ),
        (
            "ball_axis_wander_deg",
            float(&|r| r.record.ball_axis_wander_deg),
        ),
        ("roughness_um", float(&|r| r.record.roughness_um)),
        (
            "diametral_clearance_um",
            float(&|r| clearance_used_um(&r.record)),
        ),
        (
            "cwru_size_in",
            opt(&|r| r.record.sensor.as_ref().map(|x| x.cwru_size_in)),
        ),
        (
            "noise_snr_db",
            opt(&|r| r.record.sensor.as_ref().and_then(|x| x.noise_snr_db)),
        ),
        (
            "noise_density",
            opt(&|r| {
                r.record
                    .sensor
                    .as_ref()
                    .and_then(|x| x.noise_density_m_s2())
            }),
        ),
        (
            "sensor_channel",
            Values::OptText(
                rows.iter()
                    .map(|r| r.record.sensor.as_ref().map(|x| x.end.channel().to_owned()))
                    .collect(),
            ),
        ),
        (
            "contact_patch",
            Values::OptText(
                rows.iter()
                    .map(|r| {
                        r.record
                            .sensor
                            .as_ref()
                            .map(|x| x.contact_patch.to_string())
                    })
                    .collect(),
            ),
        ),
        (
            "background",
            Values::OptText(
                rows.iter()
                    .map(|r| r.record.sensor.as_ref().and_then(|x| x.background.clone()))
                    .collect(),
            ),
        ),
    ];
    for (i, name) in RotorForces::NAMES.iter().enumerate() {
        cols.push((name, float(&|r| r.record.rotor.values()[i])));
    }
    for (i, name) in dynamics_fields().iter().enumerate() {
        cols.push((
            name,
            opt(&|r| r.record.sensor.as_ref().map(|x| x.dynamics[i])),
        ));
    }
    cols.extend([
        (
            "background_offset",
            opt(&|r| r.record.sensor.as_ref().and_then(|x| x.background_offset)),
        ),
        ("sample_rate_hz", float(&|_| s.sample_rate_hz())),
        ("record_s", float(&|_| s.record_s())),
        ("settle_s", float(&|_| s.settle_s())),
    ]);
    cols
}

/// Writes the table of every record of `spec` to `w`.
///
/// # Errors
/// [`DatasetError::Record`] if a record's scenario is invalid, [`DatasetError::Parquet`]
/// for an encoding or write failure.
pub(crate) fn write_table<W: Write + Send>(spec: &Spec, w: W) -> Result<(), DatasetError> {
    let rows = (0..spec.n_records())
        .into_par_iter()
        .map(|id| {
            let record = spec.record(id)?;
            let f = record
                .scenario(spec.signal())
                .and_then(|s| Ok(s.frequencies()?))
                .map_err(|source| DatasetError::Record { id, source })?;
            Ok(Row {
                record,
                shaft_hz: f.shaft,
                lines_hz: [f.ftf, f.bpfo, f.bpfi, f.bsf],
            })
        })
        .collect::<Result<Vec<_>, DatasetError>>()?;
    let cols = columns(spec, &rows);
    let schema: String = cols
        .iter()
        .map(|(n, v)| v.schema(n))
        .collect::<Vec<_>>()
        .join(" ");
    let schema = Arc::new(parse_message_type(&format!(
        "message record {{ {schema} }}"
    ))?);
    let props = Arc::new(
        WriterProperties::builder()
            .set_compression(Compression::UNCOMPRESSED)
            .set_max_row_group_row_count(None)
            .build(),
    );
    let mut writer = SerializedFileWriter::new(w, schema, props)?;
    let mut group = writer.next_row_group()?;
    for (_, values) in &cols {
        let mut col = group.next_column()?.ok_or_else(|| {
            parquet::errors::ParquetError::General("schema has fewer columns".into())
        })?;
        match values {
            Values::Int(v) => {
                col.typed::<Int64Type>().write_batch(v, None, None)?;
            }
            Values::Float(v) => {
                col.typed::<DoubleType>().write_batch(v, None, None)?;
            }
            Values::OptFloat(v) => {
                let (vals, levels) = present(v, |x| *x);
                col.typed::<DoubleType>()
                    .write_batch(&vals, Some(&levels), None)?;
            }
            Values::Text(v) => {
                let vals: Vec<ByteArray> = v.iter().map(|s| text(s)).collect();
                col.typed::<ByteArrayType>()
                    .write_batch(&vals, None, None)?;
            }
            Values::OptText(v) => {
                let (vals, levels) = present(v, |s| text(s));
                col.typed::<ByteArrayType>()
                    .write_batch(&vals, Some(&levels), None)?;
            }
        }
        col.close()?;
    }
    group.close()?;
    writer.close()?;
    Ok(())
}
