//! Groups of the fan-end preset `cwru_rig_fe`: a record of the spec is the fan-end rig's
//! record built with the same values (channel `FE`, bit for bit), the transmission path's
//! defaults are the fan end's, the metadata table says which preset and noise each record
//! had, and a measured channel of the other end is a typed error naming
//! `signal.channels`.

use std::path::PathBuf;

use bearing_dataset::{generate, DatasetError, Options, Selection, Spec};
use bearing_model::Race;
use bearing_rig::fan_end::{RigEnd, FE_HOUSING_MASS_KG, FE_LOAD_N, FE_NOISE_DENSITY_M_S2};
use bearing_rig::{edm_fault, CwruRig, RigDynamics};
use parquet::record::Field;

mod common;
use common::{bits, field, table};

fn out(name: &str) -> PathBuf {
    common::out("bv-dataset-fe", name)
}

/// A fan-end outer-race group (0.15 s records after the rig's 0.1 s settling) and a
/// healthy fan-end group whose housing mass is drawn per record.
const FE: &str = r#"
master_seed = 3
records_per_shard = 2
[signal]
record_s = 0.15
sample_rate_hz = 12000.0
channels = ["FE", "sensor"]
dtype = "float64"
[[group]]
label = "outer"
fault = "outer"
preset = "cwru_rig_fe"
defect_deg = 270
[[group]]
label = "normal"
preset = "cwru_rig_fe"
housing_mass_kg = { uniform = [2.0, 3.5] }
"#;

#[test]
fn a_fan_end_record_of_the_spec_is_the_fan_end_rigs_record() {
    let spec = Spec::from_toml_str(FE).unwrap();
    let (n, from) = (spec.signal().samples(), spec.signal().first_sample());
    let outer = spec.record(0).unwrap();
    assert_eq!(outer.load_n, FE_LOAD_N);
    let sensor = outer.sensor.as_ref().unwrap();
    assert_eq!(sensor.end, RigEnd::FanEnd);
    assert_eq!(sensor.rig_dynamics().unwrap(), RigDynamics::fan_end());
    assert_eq!(sensor.noise_density_m_s2(), Some(FE_NOISE_DENSITY_M_S2));
    let got = outer.simulate(spec.signal()).unwrap();
    let want = CwruRig::fan_end()
        .with_fault(edm_fault(Race::Outer, 270.0, 0.007).unwrap())
        .with_duration_s(0.25)
        .unwrap()
        .with_slip_seed(outer.seed)
        .with_seed(outer.seed)
        .simulate()
        .unwrap();
    assert_eq!(bits(&got[0]), bits(&want.sensor_g[..n]), "FE");
    let s = want.signal.sensor.as_ref().unwrap();
    assert_eq!(bits(&got[1]), bits(&s[from..from + n]), "sensor");
    // the drawn housing mass is the record's, on the fan end's path
    let healthy = spec.record(1).unwrap();
    let d = healthy.sensor.as_ref().unwrap().rig_dynamics().unwrap();
    assert!((2.0..3.5).contains(&d.housing_mass_kg()));
    assert_ne!(d.housing_mass_kg(), FE_HOUSING_MASS_KG);
    assert_eq!(
        d.with_housing_mass_kg(FE_HOUSING_MASS_KG).unwrap(),
        RigDynamics::fan_end()
    );
}

#[test]
fn the_table_names_the_fan_end_preset_and_its_noise() {
    let spec = Spec::from_toml_str(FE).unwrap();
    let dir = out("table");
    generate(
        &spec,
        &dir,
        &Selection::All,
        &Options::default().with_progress(false),
    )
    .unwrap();
    let rows = table(&dir);
    assert_eq!(rows.len(), 2);
    for r in &rows {
        assert_eq!(field(r, "preset"), Field::Str("cwru_rig_fe".into()));
        assert_eq!(field(r, "load_n"), Field::Double(FE_LOAD_N));
        assert_eq!(
            field(r, "noise_density"),
            Field::Double(FE_NOISE_DENSITY_M_S2)
        );
    }
}

#[test]
fn a_measured_channel_of_the_other_end_names_signal_channels() {
    let message = |text: &str| match Spec::from_toml_str(text) {
        Err(e @ DatasetError::Invalid { .. }) => e.to_string(),
        other => panic!("expected an invalid spec: {other:?}"),
    };
    let de = message(&FE.replace(r#"channels = ["FE", "sensor"]"#, r#"channels = ["DE"]"#));
    assert!(
        de.contains("`signal.channels` = DE") && de.contains("cwru_rig_fe"),
        "{de}"
    );
    // a drive-end group beside fan-end ones: FE is the fan end's channel only
    let mixed = FE.replace(
        "[[group]]\nlabel = \"normal\"\npreset = \"cwru_rig_fe\"",
        "[[group]]\nlabel = \"normal\"\npreset = \"cwru_rig\"",
    );
    let e = message(&mixed);
    assert!(
        e.contains("`signal.channels` = FE") && e.contains("group[1]"),
        "{e}"
    );
    // `sensor` is every rig's channel: a mixed spec of both ends takes it
    let both = mixed.replace(r#"channels = ["FE", "sensor"]"#, r#"channels = ["sensor"]"#);
    let spec = Spec::from_toml_str(&both).unwrap();
    assert_eq!(spec.record(0).unwrap().preset, "cwru_rig_fe");
    assert_eq!(spec.record(1).unwrap().preset, "cwru_rig");
    // the fan-end group takes no model-preset sizes
    let sized = FE.replace(
        "defect_deg = 270",
        "defect_deg = 270\ndefect_length_m = 1e-3",
    );
    let e = message(&sized);
    assert!(
        e.contains("`group[0].defect_length_m`") && e.contains("cwru_rig_fe"),
        "{e}"
    );
}

/// A spec listing both measured channels holds both ends: each record fills its own end's
/// channel (the rig's record, bit for bit) and the other end's is zeros, and the table
/// says which channel holds it.
#[test]
fn a_two_end_spec_fills_each_records_own_channel() {
    let text = FE
        .replace(
            r#"channels = ["FE", "sensor"]"#,
            r#"channels = ["DE", "FE"]"#,
        )
        .replace(
            "[[group]]\nlabel = \"normal\"\npreset = \"cwru_rig_fe\"",
            "[[group]]\nlabel = \"normal\"\npreset = \"cwru_rig\"",
        )
        .replace("housing_mass_kg = { uniform = [2.0, 3.5] }", "");
    let spec = Spec::from_toml_str(&text).unwrap();
    let n = spec.signal().samples();
    for (id, end) in [(0u64, RigEnd::FanEnd), (1, RigEnd::DriveEnd)] {
        let rec = spec.record(id).unwrap();
        let got = rec.simulate(spec.signal()).unwrap();
        let rig = rec.cwru_rig(spec.signal()).unwrap().unwrap();
        let want = rig.simulate().unwrap().sensor_g;
        let (own, other) = match end {
            RigEnd::DriveEnd => (&got[0], &got[1]),
            RigEnd::FanEnd => (&got[1], &got[0]),
        };
        assert_eq!(bits(own), bits(&want[..n]), "record {id}");
        assert!(
            other.iter().all(|&v| v == 0.0),
            "record {id}: the other end"
        );
    }
    let dir = out("two-ends");
    generate(
        &spec,
        &dir,
        &Selection::All,
        &Options::default().with_progress(false),
    )
    .unwrap();
    let rows = table(&dir);
    assert_eq!(field(&rows[0], "sensor_channel"), Field::Str("FE".into()));
    assert_eq!(field(&rows[1], "sensor_channel"), Field::Str("DE".into()));
}
