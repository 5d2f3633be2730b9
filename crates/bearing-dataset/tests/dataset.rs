//! The dataset engine through its public API: the spec's record enumeration against
//! nested loops written here, shard splits / thread counts / interrupted runs giving the
//! same bytes, the shard files read back with npyz against direct simulations, the table
//! read back with parquet's reader, and spec errors that name the field. Groups of the
//! sensor preset `cwru_rig`: a record of the spec is the record the rig's own API builds
//! from the same values (bit for bit: the measured channel `DE` in g, the simulated sensor
//! signal, the inner race's acceleration), split shards give the bytes of one run, the
//! table holds the sensor settings, and every bad value is an error naming the field.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use bearing_dataset::{generate, DatasetError, Options, Selection, Spec, MANIFEST, METADATA};
use bearing_model::{Race, RollingElements};
use bearing_rig::measurement::NoiseLevel;
use bearing_rig::{edm_fault, ChannelOptions, CwruRig};
use parquet::record::Field;

mod common;
use common::{bits, field, table};

fn out(name: &str) -> PathBuf {
    common::out("bv-dataset", name)
}

const TINY: &str = r#"
master_seed = 5
records_per_shard = 2
[signal]
record_s = 0.1
settle_s = 0.02
sample_rate_hz = 4000.0
channels = ["ax", "ay"]
[[group]]
label = "normal"
rpm = { uniform = [1500, 1800] }
load_n = { choice = [500, 1000] }
repeats = 2
[[group]]
label = "outer"
fault = "outer"
defect_deg = [0, 270, 90]
dtype_check = 0
"#;

fn tiny() -> Spec {
    Spec::from_toml_str(&TINY.replace("dtype_check = 0\n", "")).unwrap()
}

fn quiet() -> Options {
    Options::default().with_progress(false)
}

/// Every file of a folder (name → bytes), hidden temporary files included.
fn files(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| {
            let e = e.unwrap();
            (
                e.file_name().to_string_lossy().into_owned(),
                std::fs::read(e.path()).unwrap(),
            )
        })
        .collect()
}

#[test]
fn records_follow_the_grid_order_and_are_pure() {
    let spec = Spec::from_path(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/specs/cwru_like.toml"
    ))
    .unwrap();
    assert_eq!(spec.n_records(), 4 * 27 + 4 * 3 * 3 * 3 + 2 * 4 * 3 * 9);
    assert_eq!(spec.n_shards(), spec.n_records().div_ceil(32));
    // Group 1 (outer): nested loops rpm → position → size → repeat, the last fastest.
    let mut id = 4 * 27;
    for rpm in [1797.0, 1772.0, 1750.0, 1730.0] {
        for deg in [0.0, 270.0, 90.0] {
            for len in [1.778e-4, 3.556e-4, 5.334e-4] {
                for _ in 0..3 {
                    let r = spec.record(id).unwrap();
                    let f = r.fault.unwrap();
                    assert_eq!(
                        (r.label.as_str(), f.race(), r.rpm),
                        ("outer", Race::Outer, rpm)
                    );
                    assert_eq!(
                        (
                            f.position_deg(),
                            f.profile().length_m(),
                            f.profile().depth_m()
                        ),
                        (deg, len, 2.794e-4)
                    );
                    assert!((800.0..1200.0).contains(&r.load_n));
                    assert_eq!(spec.record(id).unwrap(), r, "pure function of (spec, id)");
                    id += 1;
                }
            }
        }
    }
    // Groups 2 and 3 (inner, ball): rpm → size → repeat, the position drawn per record.
    for (label, race) in [("inner", Race::Inner), ("ball", Race::Ball { ball: 0 })] {
        for rpm in [1797.0, 1772.0, 1750.0, 1730.0] {
            for len in [1.778e-4, 3.556e-4, 5.334e-4] {
                for _ in 0..9 {
                    let r = spec.record(id).unwrap();
                    let f = r.fault.unwrap();
                    assert_eq!((r.label.as_str(), f.race(), r.rpm), (label, race, rpm));
                    assert_eq!(f.race().label(), label);
                    let p = f.profile();
                    assert_eq!((p.length_m(), p.depth_m()), (len, 2.794e-4));
                    assert!((0.0..360.0).contains(&f.position_deg()));
                    id += 1;
                }
            }
        }
    }
    assert_eq!(id, spec.n_records());
    assert!(spec.record(id).is_err());
    let r0 = spec.record(0).unwrap();
    assert_eq!(
        (r0.label.as_str(), r0.rpm, r0.fault),
        ("normal", 1797.0, None)
    );
    // Seeds: distinct, and the uniform load differs between repetitions.
    let seeds: std::collections::BTreeSet<u64> = (0..spec.n_records())
        .map(|i| spec.record(i).unwrap().seed)
        .collect();
    assert_eq!(seeds.len() as u64, spec.n_records());
    assert_ne!(
        spec.record(0).unwrap().load_n,
        spec.record(1).unwrap().load_n
    );
}

#[test]
fn shard_splits_and_thread_counts_give_the_same_bytes() {
    let spec = tiny();
    assert_eq!((spec.n_records(), spec.n_shards()), (5, 3));
    let whole = out("whole");
    let s = generate(&spec, &whole, &Selection::All, &quiet()).unwrap();
    assert_eq!(
        (s.records_written, s.shards_written, s.shards_missing),
        (5, 3, 0)
    );
    let reference = files(&whole);
    assert_eq!(
        reference.keys().cloned().collect::<Vec<_>>(),
        [
            MANIFEST,
            METADATA,
            "shard-00000.npz",
            "shard-00001.npz",
            "shard-00002.npz"
        ]
    );

    let split = out("split");
    let a = generate(&spec, &split, &"0/2".parse().unwrap(), &quiet()).unwrap();
    assert_eq!((a.shards_written, a.shards_missing), (2, 1));
    assert!(
        !split.join(METADATA).exists(),
        "no table before every shard file exists"
    );
    let b = generate(&spec, &split, &"1/2".parse().unwrap(), &quiet()).unwrap();
    assert_eq!((b.shards_written, b.shards_missing), (1, 0));
    assert_eq!(files(&split), reference);

    let one_thread = out("one-thread");
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    pool.install(|| {
        generate(
            &spec,
            &one_thread,
            &Selection::Shards(vec![2, 0, 1]),
            &quiet(),
        )
    })
    .unwrap();
    assert_eq!(files(&one_thread), reference);
}

#[test]
fn an_interrupted_run_resumes_to_the_same_bytes() {
    let spec = tiny();
    let dir = out("resume");
    generate(&spec, &dir, &Selection::All, &quiet()).unwrap();
    let reference = files(&dir);
    // What a killed run leaves: a shard file missing, its half-written temporary file,
    // no table yet.
    std::fs::remove_file(dir.join("shard-00001.npz")).unwrap();
    std::fs::remove_file(dir.join(METADATA)).unwrap();
    std::fs::write(dir.join(".shard-00001.npz.tmp-999-0"), b"PK\x03\x04 half").unwrap();
    let s = generate(&spec, &dir, &Selection::All, &quiet()).unwrap();
    assert_eq!(
        (s.records_written, s.shards_written, s.shards_skipped),
        (2, 1, 2)
    );
    assert_eq!(files(&dir), reference);
}

#[test]
fn shard_files_hold_the_records_and_the_table_their_parameters() {
    let spec = tiny();
    let dir = out("content");
    generate(&spec, &dir, &Selection::All, &quiet()).unwrap();
    let mut npz = npyz::npz::NpzArchive::open(dir.join("shard-00001.npz")).unwrap();
    let ids: Vec<i64> = npz.by_name("id").unwrap().unwrap().into_vec().unwrap();
    assert_eq!(ids, [2, 3]);
    let ay = npz.by_name("ay").unwrap().unwrap();
    assert_eq!(ay.shape(), [2, 400]);
    let ay: Vec<f32> = ay.into_vec().unwrap();
    for (row, id) in ids.iter().enumerate() {
        let direct = spec
            .record(*id as u64)
            .unwrap()
            .simulate(spec.signal())
            .unwrap();
        let expect: Vec<f32> = direct[1].iter().map(|&v| v as f32).collect();
        assert_eq!(&ay[row * 400..(row + 1) * 400], &expect[..]);
    }

    let rows = table(&dir);
    assert_eq!(rows.len(), 5);
    for (i, r) in rows.iter().enumerate() {
        let rec = spec.record(i as u64).unwrap();
        assert_eq!(field(r, "id"), Field::Long(i as i64));
        assert_eq!(field(r, "seed"), Field::Long(rec.seed as i64));
        assert_eq!(field(r, "label"), Field::Str(rec.label.clone()));
        assert_eq!(field(r, "rpm"), Field::Double(rec.rpm));
        assert_eq!(field(r, "load_n"), Field::Double(rec.load_n));
        let deg = rec
            .fault
            .map_or(Field::Null, |f| Field::Double(f.position_deg()));
        assert_eq!(field(r, "defect_deg"), deg);
        let bpfo = rec
            .scenario(spec.signal())
            .unwrap()
            .frequencies()
            .unwrap()
            .bpfo;
        assert_eq!(field(r, "bpfo_hz"), Field::Double(bpfo));
    }
}

#[test]
fn another_spec_in_the_same_folder_is_refused() {
    let dir = out("mismatch");
    generate(&tiny(), &dir, &"0/3".parse().unwrap(), &quiet()).unwrap();
    let other = Spec::from_toml_str(
        &TINY
            .replace("master_seed = 5", "master_seed = 6")
            .replace("dtype_check = 0\n", ""),
    )
    .unwrap();
    let e = generate(&other, &dir, &Selection::All, &quiet()).unwrap_err();
    assert!(matches!(e, DatasetError::ManifestMismatch { .. }), "{e}");
}

#[test]
fn spec_errors_name_the_field_and_value() {
    let cases = [
        ("dtype_check = 0", "unknown field `dtype_check`"),
        ("defect_deg = [0, 270, 90]", "defect_deg"), // removed: an outer group without position
        ("fault = \"outer\"", "unknown variant `cage`"),
        ("rpm = { uniform = [1500, 1800] }", "low < high"),
        ("load_n = { choice = [500, 1000] }", "log_uniform"),
        ("repeats = 2", "repeats"),
        ("record_s = 0.1", "signal.record_s"),
        ("records_per_shard = 2", "records_per_shard"),
    ];
    let replacement = [
        "dtype_check = 0",
        "",
        "fault = \"cage\"",
        "rpm = { uniform = [1800, 1500] }",
        "load_n = { gamma = [1, 2] }",
        "repeats = 0",
        "record_s = -1",
        "records_per_shard = 0",
    ];
    for ((from, needle), to) in cases.iter().zip(replacement) {
        let text = TINY.replace(from, to);
        let text = if *from == "dtype_check = 0" {
            text
        } else {
            text.replace("dtype_check = 0\n", "")
        };
        let e = Spec::from_toml_str(&text).unwrap_err().to_string();
        assert!(e.contains(needle), "{from} → {to}: {e}");
    }
    let e = "3/2".parse::<Selection>().unwrap_err().to_string();
    assert!(e.contains("`shard` = 3/2"), "{e}");
    let e = generate(
        &tiny(),
        &out("bad-shard"),
        &Selection::Shards(vec![7]),
        &quiet(),
    )
    .unwrap_err();
    assert!(e.to_string().contains("3 shard files"), "{e}");
}

#[test]
fn a_value_the_model_rejects_names_the_record() {
    let text = TINY
        .replace(
            "rpm = { uniform = [1500, 1800] }",
            "rpm = { uniform = [-100, -50] }",
        )
        .replace("dtype_check = 0\n", "");
    let spec = Spec::from_toml_str(&text).unwrap();
    let e = generate(&spec, &out("bad-record"), &Selection::All, &quiet())
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("record 0: ") && e.contains("shaft_rpm"),
        "{e}"
    );
}

#[test]
fn inner_and_ball_groups_simulate_the_models_defects() {
    // Each group's record against the same defect built directly on the model's race.
    use bearing_model::{EdgeRadius, Race};
    use bearing_simulation::{Bearing, Scenario};
    for (fault, race) in [
        ("outer", Race::Outer),
        ("inner", Race::Inner),
        ("ball", Race::Ball { ball: 0 }),
    ] {
        let text = TINY
            .replace("fault = \"outer\"", &format!("fault = \"{fault}\""))
            .replace(
                "defect_deg = [0, 270, 90]",
                "defect_deg = { uniform = [0, 360] }\nedge_radius_m = 5e-5\n\
                 defect_length_m = 1.778e-4\ndefect_depth_m = 2.794e-4",
            )
            .replace("dtype_check = 0\n", "");
        let spec = Spec::from_toml_str(&text).unwrap();
        let r = spec.record(spec.n_records() - 1).unwrap();
        let f = r.fault.unwrap();
        assert_eq!(f.race().label(), fault);
        let s = spec.signal();
        let healthy = Scenario::new(Bearing::Cwru6205)
            .unwrap()
            .with_shaft_rpm(r.rpm)
            .unwrap()
            .with_load_n(r.load_n)
            .unwrap()
            .with_duration_s(s.settle_s() + s.record_s())
            .unwrap()
            .with_sample_rate_hz(s.sample_rate_hz())
            .unwrap();
        let direct = healthy
            .clone()
            .with_defect(
                race,
                f.position_deg(),
                EdgeRadius::new(1.778e-4, 2.794e-4, 5e-5).unwrap(),
            )
            .unwrap()
            .simulate()
            .unwrap();
        let rows = r.simulate(s).unwrap();
        let from = s.first_sample();
        assert_eq!(rows[1], direct.ay[from..from + s.samples()], "{fault}");
        // and the defect changes the signal
        let healthy = healthy.simulate().unwrap();
        assert_ne!(rows[1], healthy.ay[from..from + s.samples()], "{fault}");
    }
}

/// Two rig groups, 0.15 s records (+ the rig's 0.1 s settling): an outer-race pit of two
/// widths at 6:00 with the preset's noise and slip, and a ball pit at an SNR drawn per
/// record with a given slip.
const RIG: &str = r#"
master_seed = 11
records_per_shard = 2
[signal]
record_s = 0.15
sample_rate_hz = 12000.0
channels = ["DE", "sensor", "ay"]
dtype = "float64"
[[group]]
label = "outer"
fault = "outer"
preset = "cwru_rig"
defect_deg = 270
cwru_size_in = [0.007, 0.021]
[[group]]
label = "ball"
fault = "ball"
preset = "cwru_rig"
rpm = 1772
cwru_size_in = 0.014
noise_snr_db = { uniform = [-5.0, 5.0] }
slip_percent = 0.5
"#;

fn spec() -> Spec {
    Spec::from_toml_str(RIG).unwrap()
}

#[test]
fn a_record_of_the_spec_is_the_rigs_record() {
    let spec = spec();
    assert_eq!(spec.n_records(), 3);
    let n = spec.signal().samples();
    let from = spec.signal().first_sample();
    for (id, fault, rpm, slip, snr) in [
        (
            1u64,
            edm_fault(Race::Outer, 270.0, 0.021),
            1797.0,
            CwruRig::SLIP_PERCENT,
            None,
        ),
        (
            2,
            edm_fault(Race::Ball { ball: 0 }, 0.0, 0.014),
            1772.0,
            0.5,
            Some(()),
        ),
    ] {
        let rec = spec.record(id).unwrap();
        let got = rec.simulate(spec.signal()).unwrap();
        // the same record through the rig's API, with the record's seed for slip and noise
        let mut rig = CwruRig::new()
            .with_fault(fault.unwrap())
            .with_duration_s(0.25)
            .unwrap()
            .with_shaft_rpm(rpm)
            .unwrap()
            .with_slip_percent(slip)
            .unwrap()
            .with_slip_seed(rec.seed)
            .with_seed(rec.seed);
        if snr.is_some() {
            let db = rec.sensor.as_ref().unwrap().noise_snr_db.unwrap();
            assert!((-5.0..5.0).contains(&db), "{db}");
            rig = rig.with_noise(Some(NoiseLevel::snr_db(db).unwrap()));
        }
        let want = rig.simulate().unwrap();
        assert_eq!(bits(&got[0]), bits(&want.sensor_g[..n]), "record {id}: DE");
        let sensor = want.signal.sensor.as_ref().unwrap();
        assert_eq!(bits(&got[1]), bits(&sensor[from..from + n]), "sensor");
        assert_eq!(bits(&got[2]), bits(&want.signal.ay[from..from + n]), "ay");
        // the chain the CLI and Python build for the same options is the record's
        let chain = ChannelOptions::new()
            .with_noise_snr_db(rec.sensor.as_ref().unwrap().noise_snr_db)
            .chain("cwru_rig", rec.seed, 12_000.0)
            .unwrap()
            .unwrap();
        assert_eq!(chain.metadata(), rig.chain().metadata());
    }
    assert_eq!(spec.record(2).unwrap().slip_percent, 0.5);
    assert_eq!(spec.record(0).unwrap().slip_percent, CwruRig::SLIP_PERCENT);
}

/// `rolling_elements = "quasi_static"` gives the rig's record with massless balls
/// (`CwruRig::with_rolling_elements`) to the bit, another record than the default's,
/// and the metadata table names the model of each record.
#[test]
fn quasi_static_records_are_the_rigs_and_the_table_says_so() {
    let text = RIG.replacen(
        "slip_percent = 0.5",
        "slip_percent = 0.5\nrolling_elements = \"quasi_static\"",
        1,
    );
    let qs = Spec::from_toml_str(&text).unwrap();
    let n = qs.signal().samples();
    let rec = qs.record(2).unwrap();
    assert_eq!(rec.rolling_elements, RollingElements::QuasiStatic);
    assert_eq!(
        qs.record(0).unwrap().rolling_elements,
        RollingElements::Inertial
    );
    let got = rec.simulate(qs.signal()).unwrap();
    let rig = CwruRig::new()
        .with_fault(edm_fault(Race::Ball { ball: 0 }, 0.0, 0.014).unwrap())
        .with_duration_s(0.25)
        .unwrap()
        .with_shaft_rpm(1772.0)
        .unwrap()
        .with_slip_percent(0.5)
        .unwrap()
        .with_slip_seed(rec.seed)
        .with_seed(rec.seed)
        .with_noise(Some(
            NoiseLevel::snr_db(rec.sensor.as_ref().unwrap().noise_snr_db.unwrap()).unwrap(),
        ))
        .with_rolling_elements(RollingElements::QuasiStatic)
        .unwrap();
    let want = rig.simulate().unwrap();
    assert_eq!(bits(&got[0]), bits(&want.sensor_g[..n]), "DE");
    let inertial = spec_record_de(&spec().record(2).unwrap(), &spec());
    assert_ne!(bits(&got[0]), bits(&inertial));
    let dir = out("rig-quasi-static");
    generate(&qs, &dir, &Selection::All, &quiet()).unwrap();
    let rows = table(&dir);
    assert_eq!(
        field(&rows[0], "rolling_elements"),
        Field::Str("inertial".into())
    );
    assert_eq!(
        field(&rows[2], "rolling_elements"),
        Field::Str("quasi_static".into())
    );
}

fn spec_record_de(rec: &bearing_dataset::Record, spec: &Spec) -> Vec<f64> {
    rec.simulate(spec.signal()).unwrap().swap_remove(0)
}

#[test]
fn rig_shards_split_or_not_give_the_same_bytes_and_the_table_its_settings() {
    let spec = spec();
    let whole = out("rig-whole");
    generate(&spec, &whole, &Selection::All, &quiet()).unwrap();
    let split = out("rig-split");
    generate(&spec, &split, &"1/2".parse().unwrap(), &quiet()).unwrap();
    generate(&spec, &split, &"0/2".parse().unwrap(), &quiet()).unwrap();
    assert_eq!(files(&whole), files(&split));

    let rows = table(&whole);
    assert_eq!(field(&rows[1], "cwru_size_in"), Field::Double(0.021));
    assert_eq!(field(&rows[1], "preset"), Field::Str("cwru_rig".into()));
    assert_eq!(
        field(&rows[1], "noise_density"),
        Field::Double(CwruRig::NOISE_DENSITY_M_S2)
    );
    assert_eq!(field(&rows[1], "noise_snr_db"), Field::Null);
    assert_eq!(field(&rows[2], "noise_density"), Field::Null);
    assert_eq!(field(&rows[2], "slip_percent"), Field::Double(0.5));
    // the pit as the table describes it: 0.021 in wide, 0.011 in deep, sharp edges
    assert_eq!(
        field(&rows[1], "defect_length_m"),
        Field::Double(0.021 * 0.0254)
    );
    assert_eq!(field(&rows[1], "edge_radius_m"), Field::Double(0.0));
    assert_eq!(field(&rows[2], "defect_deg"), Field::Double(0.0));
}

#[test]
fn bad_rig_values_name_the_field_and_value() {
    let cases: [(&str, &str, &str); 12] = [
        (
            "slip_percent = 0.5",
            "slip_percent = 0.5\nrolling_elements = \"massless\"",
            "`group[1].rolling_elements` = massless",
        ),
        (
            "cwru_size_in = 0.014",
            "cwru_size_in = -0.014",
            "`group[1].cwru_size_in` = -0.014",
        ),
        (
            "cwru_size_in = [0.007, 0.021]",
            "cwru_size_in = [0.007, 0.021]\nnoise_density = 0.0",
            "`group[0].noise_density` = 0",
        ),
        (
            "slip_percent = 0.5",
            "slip_percent = 12",
            "`group[1].slip_percent` = 12",
        ),
        (
            "slip_percent = 0.5",
            "slip_percent = 0.5\nno_noise = true",
            "`group[1].no_noise`",
        ),
        (
            "sample_rate_hz = 12000.0",
            "sample_rate_hz = 20000.0",
            "`signal.sample_rate_hz` = 20000",
        ),
        (
            "record_s = 0.15",
            "record_s = 0.15\nsettle_s = 0.2",
            "`signal.settle_s` = 0.2",
        ),
        (
            "[[group]]\nlabel = \"ball\"",
            "[[group]]\nlabel = \"normal\"\n[[group]]\nlabel = \"ball\"",
            "`signal.channels` = DE: needs the sensor of preset cwru_rig in every group; group[1]",
        ),
        (
            "defect_deg = 270",
            "defect_deg = 270\ndefect_length_m = 1e-3",
            "`group[0].defect_length_m`",
        ),
        (
            "cwru_size_in = 0.014",
            "cwru_size_in = 0.014\ndefect_deg = 90",
            "`group[1].defect_deg`",
        ),
        (
            "cwru_size_in = 0.014",
            "cwru_size_in = 0.014\nbackground = \"missing/1797_Normal.npz\"",
            "`group[1].background` = missing/1797_Normal.npz",
        ),
        (
            "preset = \"cwru_rig\"\nrpm",
            "preset = \"cwru_rug\"\nrpm",
            "`group[1].preset` = cwru_rug",
        ),
    ];
    for (from, to, needle) in cases {
        assert!(RIG.contains(from), "{from}");
        let e = Spec::from_toml_str(&RIG.replacen(from, to, 1))
            .unwrap_err()
            .to_string();
        assert!(e.contains(needle), "{from} → {to}: {e}");
    }
    // a sensor field on a model preset
    let e = Spec::from_toml_str(&common::model_spec("noise_snr_db = 3"))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("`group[0].noise_snr_db`") && e.contains("cwru_rig"),
        "{e}"
    );
}

/// `[signal] duration_s`, the record's length in 0.1, is an error that names its new key
/// (`duration_s` is the simulated time, the settling included, everywhere else), and the
/// spec's run settings are the settling time plus the record's length.
#[test]
fn the_old_duration_key_names_record_s() {
    // TINY's `dtype_check` line is another test's deliberate error
    let tiny = TINY.replace("dtype_check = 0\n", "");
    let old = tiny.replace("record_s = 0.1", "duration_s = 0.1");
    let e = Spec::from_toml_str(&old).unwrap_err().to_string();
    assert!(
        e.contains("`signal.duration_s`") && e.contains("record_s"),
        "{e}"
    );
    let spec = Spec::from_toml_str(&tiny).unwrap();
    let s = spec.signal();
    let run = s.run_settings(RollingElements::Inertial).unwrap();
    assert_eq!(run.duration_s(), s.settle_s() + s.record_s());
    assert_eq!(
        (run.settle_s(), run.sample_rate_hz()),
        (s.settle_s(), s.sample_rate_hz())
    );
}
