//! Domain randomisation of the rig's transmission path (issue 22): the values a spec
//! draws, over many records, follow the distribution it names (Kolmogorov–Smirnov for
//! the continuous ones, binomial counts for a choice, the sample moments for a normal);
//! a record with drawn values is the rig's record built with the same values, bit for
//! bit, and another record than the identified rig's; the table holds every drawn value;
//! every kind of bad input is a typed error naming `group[i].field`.

use bearing_dataset::spec::dynamics_fields;
use bearing_dataset::{generate, Options, Selection, Spec};
use bearing_rig::RigDynamics;
use parquet::record::Field;

mod common;
use common::{bits, field, outer_rig, table};

/// Records drawn for the distribution tests (no simulation: the spec alone).
const DRAWS: u64 = 4000;

fn rig_spec(group_fields: &str, repeats: u64) -> String {
    format!(
        r#"
master_seed = 22
records_per_shard = 2
[signal]
record_s = 0.15
sample_rate_hz = 12000.0
channels = ["DE"]
dtype = "float64"
[[group]]
label = "outer"
fault = "outer"
preset = "cwru_rig"
defect_deg = 270
repeats = {repeats}
{group_fields}
"#
    )
}

/// The drawn values of field `name` over every record of `spec`.
fn drawn(spec: &Spec, name: &str) -> Vec<f64> {
    let i = dynamics_fields().iter().position(|f| *f == name).unwrap();
    (0..spec.n_records())
        .map(|id| spec.record(id).unwrap().sensor.unwrap().dynamics[i])
        .collect()
}

/// The Kolmogorov–Smirnov statistic of `x` against the CDF `cdf`.
fn ks(mut x: Vec<f64>, cdf: impl Fn(f64) -> f64) -> f64 {
    x.sort_by(f64::total_cmp);
    let n = x.len() as f64;
    x.iter()
        .enumerate()
        .map(|(i, &v)| {
            let f = cdf(v);
            (f - i as f64 / n).abs().max(((i + 1) as f64 / n - f).abs())
        })
        .fold(0.0, f64::max)
}

/// The Kolmogorov distribution's critical value at α = 0.001, `1.949/√n` (asymptotic;
/// Smirnov 1948, Table 1): a correct sampler exceeds it once in a thousand seeds.
fn ks_critical(n: usize) -> f64 {
    1.949 / (n as f64).sqrt()
}

#[test]
fn drawn_values_follow_their_distributions() {
    let spec = Spec::from_toml_str(&rig_spec(
        "housing_frequency_hz = { uniform = [1000.0, 1600.0] }\n\
         resonance_frequency_scale = { log_uniform = [0.8, 1.25] }\n\
         sensor_gain = { normal = [1.0, 0.1] }\n\
         sensor_direction_deg = { choice = [60.0, 90.0, 120.0] }\n\
         resonance_frequency_ratio = { log_uniform = [0.5, 2.0] }\n\
         resonance_axis_deg = { uniform = [-30.0, 60.0] }\n\
         diametral_clearance_um = { normal = [4.0, 1.5] }\n\
         housing_mass_kg = 3.5",
        DRAWS,
    ))
    .unwrap();
    let n = DRAWS as usize;

    let f = drawn(&spec, "housing_frequency_hz");
    let d = ks(f, |v| ((v - 1000.0) / 600.0).clamp(0.0, 1.0));
    assert!(d < ks_critical(n), "uniform: D = {d}");

    let s = drawn(&spec, "resonance_frequency_scale");
    let (lo, hi) = (0.8f64.ln(), 1.25f64.ln());
    assert!(s.iter().all(|v| (0.8..1.25).contains(v)));
    let d = ks(s, |v| ((v.ln() - lo) / (hi - lo)).clamp(0.0, 1.0));
    assert!(d < ks_critical(n), "log-uniform: D = {d}");

    // the links' principal axes: log-uniform and uniform
    let r = drawn(&spec, "resonance_frequency_ratio");
    let (lo, hi) = (0.5f64.ln(), 2.0f64.ln());
    assert!(r.iter().all(|v| (0.5..2.0).contains(v)));
    let d = ks(r, |v| ((v.ln() - lo) / (hi - lo)).clamp(0.0, 1.0));
    assert!(d < ks_critical(n), "log-uniform ratio: D = {d}");
    let a = drawn(&spec, "resonance_axis_deg");
    let d = ks(a, |v| ((v + 30.0) / 90.0).clamp(0.0, 1.0));
    assert!(d < ks_critical(n), "uniform axis: D = {d}");

    // normal: the sample mean within 4 standard errors, the sample variance within 4 of
    // its standard deviations (σ²·√(2/(n−1)) for a normal population)
    let g = drawn(&spec, "sensor_gain");
    let mean = g.iter().sum::<f64>() / n as f64;
    let var = g.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
    assert!((mean - 1.0).abs() < 4.0 * 0.1 / (n as f64).sqrt(), "{mean}");
    let var_se = 0.01 * (2.0 / (n - 1) as f64).sqrt();
    assert!((var - 0.01).abs() < 4.0 * var_se, "{var}");
    // the operating clearance, a physics field: the same moments of N(4, 1.5²)
    let c: Vec<f64> = (0..spec.n_records())
        .map(|id| spec.record(id).unwrap().diametral_clearance_um.unwrap())
        .collect();
    let mean = c.iter().sum::<f64>() / n as f64;
    let var = c.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
    assert!((mean - 4.0).abs() < 4.0 * 1.5 / (n as f64).sqrt(), "{mean}");
    let var_se = 2.25 * (2.0 / (n - 1) as f64).sqrt();
    assert!((var - 2.25).abs() < 4.0 * var_se, "{var}");

    // choice: each value's count within 4 binomial standard deviations of n/3
    let dir = drawn(&spec, "sensor_direction_deg");
    let sd = (n as f64 * (1.0 / 3.0) * (2.0 / 3.0)).sqrt();
    for value in [60.0, 90.0, 120.0] {
        let count = dir.iter().filter(|&&v| v == value).count() as f64;
        assert!(
            (count - n as f64 / 3.0).abs() < 4.0 * sd,
            "{value}: {count}"
        );
    }
    assert!(dir.iter().all(|v| [60.0, 90.0, 120.0].contains(v)));

    // a fixed value is every record's; a field not given is the identified rig's
    assert!(drawn(&spec, "housing_mass_kg").iter().all(|&m| m == 3.5));
    let identified = RigDynamics::drive_end().housing_damping_ratio();
    assert!(drawn(&spec, "housing_damping_ratio")
        .iter()
        .all(|&z| z == identified));
    // ... also the links' principal axes and the clearance (the rig's own: `None`)
    let plain = Spec::from_toml_str(&rig_spec("", 3)).unwrap();
    let rig = RigDynamics::drive_end();
    assert!(drawn(&plain, "resonance_frequency_ratio")
        .iter()
        .all(|&r| r == rig.resonance_frequency_ratio()));
    assert!(drawn(&plain, "resonance_axis_deg")
        .iter()
        .all(|&a| a == rig.resonance_axis_deg()));
    assert!((0..3).all(|id| plain.record(id).unwrap().diametral_clearance_um.is_none()));

    // two fields of one record are drawn from independent streams: their correlation
    // stays within 4 standard errors (1/√n) of 0
    let (a, b) = (
        drawn(&spec, "housing_frequency_hz"),
        drawn(&spec, "resonance_frequency_scale"),
    );
    let corr = correlation(&a, &b);
    assert!(corr.abs() < 4.0 / (n as f64).sqrt(), "{corr}");
}

fn correlation(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len() as f64;
    let (ma, mb) = (a.iter().sum::<f64>() / n, b.iter().sum::<f64>() / n);
    let cov: f64 = a.iter().zip(b).map(|(x, y)| (x - ma) * (y - mb)).sum();
    let va: f64 = a.iter().map(|x| (x - ma).powi(2)).sum();
    let vb: f64 = b.iter().map(|y| (y - mb).powi(2)).sum();
    cov / (va * vb).sqrt()
}

#[test]
fn a_randomised_record_is_the_rigs_record_with_the_drawn_path() {
    let spec = Spec::from_toml_str(&rig_spec(
        "housing_mass_kg = { uniform = [2.0, 3.5] }\n\
         housing_frequency_hz = { uniform = [1100.0, 1500.0] }\n\
         housing_damping_ratio = { uniform = [0.03, 0.07] }\n\
         resonance_frequency_scale = { uniform = [0.9, 1.1] }\n\
         resonance_damping_scale = { uniform = [0.7, 1.5] }\n\
         resonance_frequency_ratio = { uniform = [0.6, 1.4] }\n\
         resonance_axis_deg = { uniform = [0.0, 90.0] }\n\
         sensor_direction_deg = { uniform = [80.0, 100.0] }\n\
         sensor_gain = { uniform = [0.8, 1.2] }",
        2,
    ))
    .unwrap();
    let rec = spec.record(1).unwrap();
    let [m, f, z, fs, zs, ratio, axis, dir, gain] = rec.sensor.as_ref().unwrap().dynamics;
    let dynamics = RigDynamics::drive_end()
        .with_housing_mass_kg(m)
        .unwrap()
        .with_housing_frequency_hz(f)
        .unwrap()
        .with_housing_damping_ratio(z)
        .unwrap()
        .with_resonance_frequency_scale(fs)
        .unwrap()
        .with_resonance_damping_scale(zs)
        .unwrap()
        .with_resonance_frequency_ratio(ratio)
        .unwrap()
        .with_resonance_axis_deg(axis)
        .unwrap()
        .with_sensor_direction_deg(dir)
        .unwrap()
        .with_sensor_gain(gain)
        .unwrap();
    let rig = outer_rig(rec.seed).with_seed(rec.seed);
    let n = spec.signal().samples();
    let got = rec.simulate(spec.signal()).unwrap();
    let want = rig.clone().with_dynamics(dynamics).simulate().unwrap();
    assert_eq!(bits(&got[0]), bits(&want.sensor_g[..n]));
    // and the identified rig's record is another one
    let identified = rig.simulate().unwrap();
    assert_ne!(bits(&got[0]), bits(&identified.sensor_g[..n]));
}

/// Record 1 of `spec` is `outer_rig` with `with_drawn` applied (the record's own values)
/// and the record's seed, bit for bit, and another record than the rig's without them;
/// the generated table's row 1 holds `columns`.
fn assert_record_is_the_rigs_with(
    spec: &Spec,
    with_drawn: impl Fn(bearing_rig::CwruRig) -> bearing_rig::CwruRig,
    columns: &[(&str, f64)],
) {
    let rec = spec.record(1).unwrap();
    let rig = outer_rig(rec.seed).with_seed(rec.seed);
    let n = spec.signal().samples();
    let got = rec.simulate(spec.signal()).unwrap();
    let want = with_drawn(rig.clone()).simulate().unwrap();
    assert_eq!(bits(&got[0]), bits(&want.sensor_g[..n]));
    assert_ne!(bits(&got[0]), bits(&rig.simulate().unwrap().sensor_g[..n]));
    let dir =
        std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("bv-{}", columns[0].0));
    let _ = std::fs::remove_dir_all(&dir);
    let opts = Options::default().with_progress(false);
    generate(spec, &dir, &Selection::All, &opts).unwrap();
    let rows = table(&dir);
    for (name, want) in columns {
        assert_eq!(field(&rows[1], name), Field::Double(*want), "{name}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// The surfaces' roughness (`docs/model.md` §18): drawn per record, written in the
/// table, and the record is the rig's record with that roughness and the record's seed,
/// bit for bit (another record than the smooth rig's).
#[test]
fn a_rough_record_is_the_rigs_record_with_the_drawn_roughness() {
    let spec = Spec::from_toml_str(&rig_spec(
        "roughness_um = { log_uniform = [0.003, 0.012] }",
        2,
    ))
    .unwrap();
    let sigma = spec.record(1).unwrap().roughness_um;
    assert!((0.003..=0.012).contains(&sigma), "{sigma}");
    assert_record_is_the_rigs_with(
        &spec,
        |rig| rig.with_roughness_um(sigma).unwrap(),
        &[("roughness_um", sigma)],
    );
}

/// The operating diametral clearance (issue 21 item 2): drawn per record, written in the
/// table, and the record is the rig's record with that clearance, bit for bit (another
/// record than the rig's with its identified clearance).
#[test]
fn a_record_with_a_drawn_clearance_is_the_rigs_record_with_that_clearance() {
    let spec = Spec::from_toml_str(&rig_spec(
        "diametral_clearance_um = { uniform = [4.0, 12.0] }",
        2,
    ))
    .unwrap();
    let c = spec.record(1).unwrap().diametral_clearance_um.unwrap();
    assert!((4.0..=12.0).contains(&c), "{c}");
    assert_record_is_the_rigs_with(
        &spec,
        |rig| rig.with_diametral_clearance_um(c).unwrap(),
        &[("diametral_clearance_um", c)],
    );
}

/// The clearance of a model preset's and of a fan-end group: the record's scenario has it
/// (unset: the preset's own), and the table writes the value used (NaN: the geometry's).
#[test]
fn the_clearance_reaches_model_presets_and_the_fan_end() {
    let model = Spec::from_toml_str(&common::model_spec("diametral_clearance_um = 5.0")).unwrap();
    let rec = model.record(0).unwrap();
    assert_eq!(rec.diametral_clearance_um, Some(5.0));
    let s = rec.scenario(model.signal()).unwrap();
    assert_eq!(s.diametral_clearance_um(), Some(5.0));
    let plain = Spec::from_toml_str(&common::model_spec("")).unwrap();
    let s = plain.record(0).unwrap().scenario(plain.signal()).unwrap();
    assert_eq!(s.diametral_clearance_um(), None);
    let fe = rig_spec("diametral_clearance_um = 3.0", 1)
        .replace("\"cwru_rig\"", "\"cwru_rig_fe\"")
        .replace("[\"DE\"]", "[\"FE\"]");
    let fe = Spec::from_toml_str(&fe).unwrap();
    let s = fe.record(0).unwrap().scenario(fe.signal()).unwrap();
    assert_eq!(s.diametral_clearance_um(), Some(3.0));
    // unset on the drive end: the rig's identified clearance, in the scenario
    let de = Spec::from_toml_str(&rig_spec("", 1)).unwrap();
    let s = de.record(0).unwrap().scenario(de.signal()).unwrap();
    let rig = bearing_rig::CwruRig::new().diametral_clearance_um();
    assert_eq!(s.diametral_clearance_um(), rig);
    // the table: the value used, NaN where the geometry's
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("bv-clearance-model");
    let _ = std::fs::remove_dir_all(&dir);
    let opts = Options::default().with_progress(false);
    generate(&plain, &dir, &Selection::All, &opts).unwrap();
    match field(&table(&dir)[0], "diametral_clearance_um") {
        Field::Double(v) => assert!(v.is_nan(), "{v}"),
        other => panic!("{other:?}"),
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// The rotor's forces (`docs/model.md` §19): drawn per record, written in the table, and
/// the record is the rig's record with those forces and the record's seed (which draws
/// their phases), bit for bit; another record than the rig's without them.
#[test]
fn a_driven_record_is_the_rigs_record_with_the_drawn_rotor_forces() {
    use bearing_simulation::scenario::RotorForces;
    let spec = Spec::from_toml_str(&rig_spec(
        "unbalance_g_mm = { log_uniform = [30.0, 300.0] }\nmisalignment_n = { uniform = [0.0, 4.0] }\nmisalignment_4x_n = 1.5\nmains_pull_n = { uniform = [0.0, 4.0] }\nmains_hz = { choice = [50.0, 60.0] }",
        2,
    ))
    .unwrap();
    let f = spec.record(1).unwrap().rotor;
    assert!((30.0..=300.0).contains(&f.unbalance_g_mm), "{f:?}");
    assert!((0.0..=4.0).contains(&f.misalignment_n), "{f:?}");
    assert_eq!(f.misalignment_4x_n, 1.5);
    assert!([50.0, 60.0].contains(&f.mains_hz), "{f:?}");
    let columns: Vec<(&str, f64)> = RotorForces::NAMES.into_iter().zip(f.values()).collect();
    assert_record_is_the_rigs_with(
        &spec,
        |rig| rig.with_rotor(f.rotor().unwrap()).unwrap(),
        &columns,
    );
}

#[test]
fn the_table_holds_every_drawn_value() {
    let text = rig_spec(
        "housing_frequency_hz = { uniform = [1100.0, 1500.0] }\nsensor_gain = { normal = [1.0, 0.05] }",
        2,
    );
    let spec = Spec::from_toml_str(&text).unwrap();
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("bv-randomisation");
    let _ = std::fs::remove_dir_all(&dir);
    let opts = Options::default().with_progress(false);
    generate(&spec, &dir, &Selection::All, &opts).unwrap();
    let rows = table(&dir);
    assert_eq!(rows.len(), 2);
    for (id, row) in rows.iter().enumerate() {
        let rec = spec.record(id as u64).unwrap();
        let values = rec.sensor.unwrap().dynamics;
        for (name, want) in dynamics_fields().iter().zip(values) {
            assert_eq!(field(row, name), Field::Double(want), "record {id}: {name}");
        }
        // the clearance not given: the rig's identified one, the one it runs with
        let rig = bearing_rig::CwruRig::new()
            .diametral_clearance_um()
            .unwrap();
        assert_eq!(field(row, "diametral_clearance_um"), Field::Double(rig));
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_randomisation_is_a_typed_error_naming_the_field() {
    for (field, why) in [
        ("housing_mass_kg = -2.0", "`group[0].housing_mass_kg` = -2"),
        (
            "housing_frequency_hz = { uniform = [0.0, 1000.0] }",
            "`group[0].housing_frequency_hz` = 0",
        ),
        (
            "housing_damping_ratio = { choice = [0.05, 1.5] }",
            "`group[0].housing_damping_ratio` = 1.5",
        ),
        (
            "resonance_damping_scale = { uniform = [2.0, 1.0] }",
            "`group[0].resonance_damping_scale`",
        ),
        (
            "sensor_gain = { normal = [1.0, -0.1] }",
            "`group[0].sensor_gain`",
        ),
        (
            "sensor_direction_deg = { log_uniform = [-10.0, 10.0] }",
            "`group[0].sensor_direction_deg`",
        ),
        (
            "resonance_frequency_scale = { gamma = [1.0, 2.0] }",
            "resonance_frequency_scale",
        ),
        (
            "ball_axis_wander_deg = { uniform = [0.0, 200.0] }",
            "`group[0].ball_axis_wander_deg` = 200",
        ),
        (
            "roughness_um = { log_uniform = [0.001, 20.0] }",
            "`group[0].roughness_um` = 20",
        ),
        ("roughness_um = -0.01", "`group[0].roughness_um` = -0.01"),
        ("unbalance_g_mm = -1.0", "`group[0].unbalance_g_mm` = -1"),
        (
            "misalignment_n = { uniform = [0.0, 2e4] }",
            "`group[0].misalignment_n` = 20000",
        ),
        (
            "misalignment_4x_n = nan",
            "`group[0].misalignment_4x_n` = Fixed(NaN)",
        ),
        ("mains_pull_n = -3.0", "`group[0].mains_pull_n` = -3"),
        (
            "diametral_clearance_um = -100.0",
            "`group[0].diametral_clearance_um` = -100",
        ),
        (
            "diametral_clearance_um = { uniform = [-100.0, 5.0] }",
            "`group[0].diametral_clearance_um` = -100",
        ),
        (
            "diametral_clearance_um = { normal = [0.0, -1.0] }",
            "`group[0].diametral_clearance_um`",
        ),
        (
            "resonance_frequency_ratio = { uniform = [0.1, 2.0] }",
            "`group[0].resonance_frequency_ratio` = 0.1",
        ),
        (
            "resonance_frequency_ratio = { choice = [1.0, 6.0] }",
            "`group[0].resonance_frequency_ratio` = 6",
        ),
        (
            "resonance_axis_deg = inf",
            "`group[0].resonance_axis_deg` = Fixed(inf)",
        ),
        (
            "resonance_axis_deg = { log_uniform = [-10.0, 10.0] }",
            "`group[0].resonance_axis_deg`",
        ),
        (
            "mains_hz = { choice = [50.0, 0.0] }",
            "`group[0].mains_hz` = 0",
        ),
    ] {
        let e = Spec::from_toml_str(&rig_spec(field, 1))
            .unwrap_err()
            .to_string();
        assert!(e.contains(why), "{field}: {e}");
    }
    // on a model preset, which has no transmission path
    let model = common::model_spec("sensor_gain = 1.1");
    let e = Spec::from_toml_str(&model).unwrap_err().to_string();
    assert!(
        e.contains("`group[0].sensor_gain`") && e.contains("cwru_rig"),
        "{e}"
    );
    for extra in [
        "resonance_frequency_ratio = 1.2",
        "resonance_axis_deg = 30.0",
    ] {
        let e = Spec::from_toml_str(&common::model_spec(extra))
            .unwrap_err()
            .to_string();
        let name = extra.split(' ').next().unwrap();
        assert!(
            e.contains(&format!("`group[0].{name}`")) && e.contains("cwru_rig"),
            "{e}"
        );
    }
    // the clearance is a physics field: a model preset takes it, within its geometry's
    // preload limit
    assert!(Spec::from_toml_str(&common::model_spec("diametral_clearance_um = 5.0")).is_ok());
    let e = Spec::from_toml_str(&common::model_spec("diametral_clearance_um = -100.0"))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("`group[0].diametral_clearance_um` = -100"),
        "{e}"
    );
    // a normal draw out of range is an error of that record naming the field
    let spec = Spec::from_toml_str(&rig_spec(
        "diametral_clearance_um = { normal = [-50.0, 1.0] }",
        1,
    ))
    .unwrap();
    let e = spec
        .record(0)
        .unwrap()
        .scenario(spec.signal())
        .unwrap_err()
        .to_string();
    assert!(e.contains("diametral_clearance_um"), "{e}");
    // a normal draw out of range is an error of that record naming the field
    let spec =
        Spec::from_toml_str(&rig_spec("housing_mass_kg = { normal = [0.0, 1.0] }", 8)).unwrap();
    let negative = (0..8)
        .map(|id| spec.record(id).unwrap())
        .find(|r| r.sensor.as_ref().unwrap().dynamics[0] <= 0.0)
        .expect("a negative draw among 8 of N(0, 1)");
    let e = negative.simulate(spec.signal()).unwrap_err().to_string();
    assert!(e.contains("housing_mass_kg"), "{e}");
}

/// Two synthetic healthy recordings (CSV, column `DE`, in g, at the rig's 12 kHz): a list
/// of backgrounds is drawn per record, each at a drawn offset, and the record is the
/// rig's record with that recording at that offset, bit for bit.
#[test]
fn backgrounds_are_drawn_per_record_at_a_drawn_offset() {
    use bearing_rig::ChannelOptions;
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("bv-backgrounds");
    std::fs::create_dir_all(&dir).unwrap();
    let files: Vec<String> = (0..2)
        .map(|j| {
            let p = dir.join(format!("healthy_{j}.csv"));
            let x: Vec<f64> = (0..30_000)
                .map(|k| 0.05 * ((k as f64) * (0.3 + 0.2 * j as f64)).sin())
                .collect();
            bearing_io::write_csv(&p, &[("DE", &x)]).unwrap();
            format!("{}:DE", p.display())
        })
        .collect();
    let list = format!("[\"{}\", \"{}\"]", files[0], files[1]);
    let spec = Spec::from_toml_str(&rig_spec(
        &format!("backgrounds = {list}\nbackground_offset = {{ uniform = [0.0, 1.0] }}"),
        12,
    ))
    .unwrap();
    let recs: Vec<_> = (0..12).map(|id| spec.record(id).unwrap()).collect();
    let chosen: Vec<&str> = recs
        .iter()
        .map(|r| r.sensor.as_ref().unwrap().background.as_deref().unwrap())
        .collect();
    assert!(
        files.iter().all(|f| chosen.contains(&f.as_str())),
        "{chosen:?}"
    );
    let offsets: Vec<f64> = recs
        .iter()
        .map(|r| r.sensor.as_ref().unwrap().background_offset.unwrap())
        .collect();
    assert!(offsets.iter().all(|o| (0.0..=1.0).contains(o)));
    assert!(offsets.windows(2).any(|w| w[0] != w[1]));
    // record 1 through the rig's API with the same recording and offset
    let rec = &recs[1];
    let sensor = rec.sensor.as_ref().unwrap();
    let chain = ChannelOptions::new()
        .with_background(sensor.background.clone())
        .with_background_offset(sensor.background_offset)
        .chain("cwru_rig", rec.seed, 12_000.0)
        .unwrap()
        .unwrap();
    let rig = outer_rig(rec.seed).with_chain(chain);
    let n = spec.signal().samples();
    let got = rec.simulate(spec.signal()).unwrap();
    assert_eq!(bits(&got[0]), bits(&rig.simulate().unwrap().sensor_g[..n]));
    // errors name the field
    for (fields, why) in [
        (
            format!("backgrounds = {list}\nbackground = \"{}\"", files[0]),
            "`group[0].backgrounds`",
        ),
        ("backgrounds = []".to_owned(), "`group[0].backgrounds` = []"),
        (
            format!("backgrounds = [\"{}\", \"missing.csv:DE\"]", files[0]),
            "`group[0].backgrounds[1]` = missing.csv:DE",
        ),
        (
            format!("backgrounds = {list}\nbackground_offset = 1.5"),
            "`group[0].background_offset` = 1.5",
        ),
        (
            "background_offset = 0.5".to_owned(),
            "`group[0].background_offset`",
        ),
    ] {
        let e = Spec::from_toml_str(&rig_spec(&fields, 1))
            .unwrap_err()
            .to_string();
        assert!(e.contains(why), "{fields}: {e}");
    }
}
