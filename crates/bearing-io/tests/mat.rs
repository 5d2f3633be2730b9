//! MATLAB `.mat` files through the public API. The fixtures in `tests/data/` were written
//! by `tests/data/make_mat_fixtures.py` with `scipy.io.savemat` (and h5py for the v7.3
//! file); the values are the ones listed there, the longer signals are compared with the
//! same arrays saved by the same script to `mat_expected.npz`.

use bearing_io::Error;
use bearing_io::{self as io, FormatError, MatError};
use proptest::prelude::*;
use std::path::{Path, PathBuf};

fn data(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name)
}

fn expected(key: &str) -> Vec<f64> {
    io::read_npz(data("mat_expected.npz"), key).unwrap()
}

fn read(name: &str, key: Option<&str>) -> Result<io::Record, Error> {
    io::read_mat(data(name), key)
}

/// The values `v` of the fixture script: `[0.5, -1.25, 3.0, 1e-3]`.
const V: [f64; 4] = [0.5, -1.25, 3.0, 1e-3];

#[test]
fn plain_array_with_and_without_key() {
    let r = read("plain.mat", None).unwrap();
    assert_eq!((r.key(), r.samples()), ("x", &V[..]));
    assert_eq!(read("plain.mat", Some("x")).unwrap().samples(), V);
    assert!(r.sample_rate_hz().is_none() && r.rpm().is_none());
    assert_eq!(io::mat_keys(data("plain.mat")).unwrap(), ["x"]);
}

#[test]
fn every_real_class_converts_by_value() {
    let get = |k: &str| read("types.mat", Some(k)).unwrap().into_samples();
    let f32v: Vec<f64> = V.iter().map(|&x| f64::from(x as f32)).collect();
    assert_eq!(get("x_double"), V);
    assert_eq!(get("x_single"), f32v);
    assert_eq!(get("x_int8"), [-128.0, -1.0, 0.0, 127.0]);
    assert_eq!(get("x_uint8"), [0.0, 255.0, 7.0]);
    assert_eq!(get("x_int16"), [-32768.0, -1.0, 0.0, 1000.0, 32767.0]);
    assert_eq!(get("x_uint16"), [0.0, 65535.0]);
    assert_eq!(get("x_int32"), [-2147483648.0, 5.0]);
    assert_eq!(get("x_uint32"), [4294967295.0, 3.0]);
    assert_eq!(get("x_int64"), [-(2f64.powi(53)), 2f64.powi(53)]);
    assert_eq!(get("x_uint64"), [2f64.powi(53), 0.0]);
    assert_eq!(get("x_logical"), [1.0, 0.0, 1.0]);
}

#[test]
fn non_signals_are_typed_errors() {
    assert!(matches!(
        read("types.mat", Some("x_complex")),
        Err(Error::Format(FormatError::Mat(MatError::Complex { ref key }))) if key == "x_complex"
    ));
    assert!(matches!(
        read("types.mat", Some("x_matrix")),
        Err(Error::Format(FormatError::UnsupportedShape(ref s))) if s == &[2, 3]
    ));
    assert!(matches!(
        read("types.mat", Some("x_text")),
        Err(Error::Format(FormatError::Mat(MatError::NotNumeric { .. })))
    ));
    match read("types.mat", None) {
        Err(Error::Format(FormatError::KeyNeeded { candidates })) => {
            assert!(
                candidates.contains(&"x_double".to_owned()),
                "{candidates:?}"
            );
            assert!(!candidates.contains(&"x_text".to_owned()), "{candidates:?}");
        }
        other => panic!("expected KeyNeeded, got {other:?}"),
    }
    match read("types.mat", Some("nope")) {
        Err(Error::Format(FormatError::MissingKey { key, available })) => {
            assert_eq!(key, "nope");
            assert!(available.contains(&"x_int16".to_owned()));
        }
        other => panic!("expected MissingKey, got {other:?}"),
    }
}

#[test]
fn mfpt_struct_field_with_sample_rate_and_speed() {
    for key in [Some("bearing.gs"), Some("gs"), None] {
        let r = read("mfpt_struct.mat", key).unwrap();
        assert_eq!(r.key(), "bearing.gs");
        assert_eq!(r.samples(), expected("gs"));
        let fs = r.sample_rate_hz().unwrap();
        assert_eq!((fs.value(), fs.source()), (48828.0, "bearing.sr"));
        // MFPT's `rate` is the shaft rate in Hz: 25 Hz = 1500 rpm.
        let rpm = r.rpm().unwrap();
        assert_eq!(rpm.value(), 1500.0);
        assert!(rpm.source().contains("bearing.rate"), "{}", rpm.source());
    }
    assert_eq!(
        io::mat_keys(data("mfpt_struct.mat")).unwrap(),
        ["bearing.gs", "bearing.sr", "bearing.rate", "bearing.load"]
    );
    // a scalar field can be read too, but it is not a signal by default
    assert_eq!(
        read("mfpt_struct.mat", Some("bearing.load"))
            .unwrap()
            .samples(),
        [270.0]
    );
}

#[test]
fn compressed_variables() {
    let r = read("compressed.mat", Some("sig")).unwrap();
    assert_eq!(r.samples(), expected("comp"));
    assert!(r.sample_rate_hz().is_none(), "no `sr` at the top level");
    let g = read("compressed.mat", Some("bearing.gs")).unwrap();
    assert_eq!(g.samples(), expected("gs"));
    assert_eq!(g.sample_rate_hz().unwrap().value(), 97656.0);
    assert_eq!(g.rpm().unwrap().value(), 1500.0);
    assert!(matches!(
        read("compressed.mat", None),
        Err(Error::Format(FormatError::KeyNeeded { ref candidates })) if candidates.len() == 2
    ));
}

#[test]
fn cwru_names_by_suffix_and_speed() {
    let de = read("cwru_like.mat", Some("DE")).unwrap();
    assert_eq!(
        (de.key(), de.samples()),
        ("X097_DE_time", &expected("de")[..])
    );
    let rpm = de.rpm().unwrap();
    assert_eq!((rpm.value(), rpm.source()), (1796.0, "X097RPM"));
    assert!(de.sample_rate_hz().is_none(), "CWRU files do not state it");
    assert_eq!(read("cwru_like.mat", None).unwrap().key(), "X097_DE_time");
    assert_eq!(
        read("cwru_like.mat", Some("FE")).unwrap().samples(),
        expected("fe")
    );
    assert_eq!(
        read("cwru_like.mat", Some("X097_FE_time"))
            .unwrap()
            .samples(),
        expected("fe")
    );
    // Two records' DE channels: `DE` is ambiguous, the full names are not.
    match read("cwru_two_records.mat", Some("DE")) {
        Err(Error::Format(FormatError::AmbiguousKey { key, candidates })) => {
            assert_eq!(key, "DE");
            assert_eq!(candidates, ["X098_DE_time", "X099_DE_time"]);
        }
        other => panic!("expected AmbiguousKey, got {other:?}"),
    }
    let r98 = read("cwru_two_records.mat", Some("X098_DE_time")).unwrap();
    assert_eq!(r98.rpm().unwrap().value(), 1772.0);
    let r99 = read("cwru_two_records.mat", Some("X099_DE_time")).unwrap();
    assert_eq!(r99.samples(), expected("fe"));
    assert!(r99.rpm().is_none(), "no X099RPM in the file");
}

#[test]
fn other_containers_say_what_they_are() {
    let e = read("v73.mat", None).unwrap_err();
    assert!(matches!(
        e,
        Error::Format(FormatError::Mat(MatError::Version73))
    ));
    let msg = e.to_string();
    for part in ["v7.3", "HDF5", "-v7", "h5py", "scipy.io.savemat"] {
        assert!(msg.contains(part), "{part} not in: {msg}");
    }
    // v4 (scipy.io.savemat(format='4')) is not read: a typed error saying how to convert.
    let e = read("v4.mat", None).unwrap_err();
    assert!(matches!(
        e,
        Error::Format(FormatError::Mat(MatError::Version4))
    ));
    assert!(e.to_string().contains("-v7"), "{e}");
    assert!(matches!(
        read("garbage.mat", None),
        Err(Error::Format(FormatError::Mat(MatError::NotMat)))
    ));
    assert!(matches!(
        read("truncated.mat", None),
        Err(Error::Format(FormatError::Mat(MatError::Truncated { .. })))
    ));
    assert!(matches!(read("missing.mat", None), Err(Error::Io(_))));
}

#[test]
fn every_truncation_is_a_typed_error() {
    // The key is the file's last variable, so that every shorter file lacks it.
    for (name, key) in [
        ("plain.mat", "x"),
        ("mfpt_struct.mat", "bearing.gs"),
        ("compressed.mat", "bearing.gs"),
        ("cwru_like.mat", "X097RPM"),
    ] {
        let bytes = std::fs::read(data(name)).unwrap();
        assert!(io::read_mat_bytes(&bytes, Some(key)).is_ok());
        for len in 0..bytes.len() {
            match io::read_mat_bytes(&bytes[..len], Some(key)) {
                Err(Error::Format(_)) => {}
                other => panic!("{name} cut to {len} bytes: {other:?}"),
            }
        }
    }
}

#[test]
fn read_signal_dispatches_mat() {
    let r = io::read_signal(data("mfpt_struct.mat"), Some("bearing.gs")).unwrap();
    assert_eq!(r.samples(), expected("gs"));
    assert_eq!(r.sample_rate_hz().unwrap().value(), 48828.0);
    assert_eq!(
        io::read_signal(data("cwru_like.mat"), Some("DE"))
            .unwrap()
            .key(),
        "X097_DE_time"
    );
}

/// The `diagnose` example takes `--fs`/`--rpm` from the file when they are not given, and
/// says so in its text and JSON output.
#[test]
fn diagnose_example_says_where_fs_and_rpm_come_from() {
    let exe = std::env::current_exe().unwrap();
    let bin = exe
        .parent()
        .unwrap()
        .parent()
        .unwrap()
        .join("examples/diagnose");
    if !bin.exists() {
        eprintln!("skipping: example diagnose not built");
        return;
    }
    let run = |extra: &[&str]| {
        let out = std::process::Command::new(&bin)
            .arg(data("mfpt_struct.mat"))
            .args(["--key", "bearing.gs"])
            .args(extra)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        String::from_utf8(out.stdout).unwrap()
    };
    let text = run(&[]);
    assert!(
        text.contains("sample rate from the file: bearing.sr (--fs not given)"),
        "{text}"
    );
    assert!(
        text.contains("shaft speed from the file: bearing.rate"),
        "{text}"
    );
    let json: serde_json::Value = serde_json::from_str(&run(&["--json", "--rpm", "1497"])).unwrap();
    assert_eq!(json["sample_rate_hz"], 48828.0);
    assert_eq!(json["sample_rate_source"], "file: bearing.sr");
    assert_eq!(json["rpm"], 1497.0);
    assert_eq!(json["rpm_source"], "--rpm");
    assert_eq!(json["key"], "bearing.gs");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]
    /// Arbitrary bytes, with or without a level-5 header in front, never panic.
    #[test]
    fn random_bytes_never_panic(body in proptest::collection::vec(any::<u8>(), 0..400)) {
        let _ = io::read_mat_bytes(&body, None);
        let mut with_header = std::fs::read(data("plain.mat")).unwrap()[..128].to_vec();
        with_header.extend_from_slice(&body);
        let _ = io::read_mat_bytes(&with_header, Some("x"));
    }

    /// Corrupting one byte of a valid file never panics the reader.
    #[test]
    fn corrupted_valid_files_never_panic(pos in 0usize..3000, val in any::<u8>()) {
        for name in ["plain.mat", "types.mat", "mfpt_struct.mat", "compressed.mat", "cwru_like.mat"] {
            let mut b = std::fs::read(data(name)).unwrap();
            let p = pos % b.len();
            b[p] = val;
            let _ = io::read_mat_bytes(&b, None);
        }
    }
}
