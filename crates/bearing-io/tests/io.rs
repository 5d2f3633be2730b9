//! I/O through the public API: round trips, files written by NumPy/SciPy (the independent
//! reference: `tests/data/*` were produced by `numpy.save`, `numpy.savez`,
//! `numpy.savez_compressed` and `scipy.io.wavfile.write`, values listed in each test), the
//! real CWRU records (reference values from `numpy.load`), and malformed files.

use bearing_io::Error;
use bearing_io::{self as io, CsvColumn, FormatError, WavNormalization};
use proptest::prelude::*;
use std::io::Cursor;
use std::path::{Path, PathBuf};

fn data(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name)
}

fn tmp(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("bv-io");
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// The values `v` used by the fixture script: `[0.5, -1.25, 3.0, 1e-3]`.
const V: [f64; 4] = [0.5, -1.25, 3.0, 1e-3];

#[test]
fn numpy_dtypes_and_shapes_convert_by_value() {
    // float32 (4,1): exact f32 -> f64 conversion of each value.
    let f32v: Vec<f64> = V.iter().map(|&x| f64::from(x as f32)).collect();
    assert_eq!(io::read_npy(data("f32_col.npy")).unwrap(), f32v);
    // int16 (1,5): by value, no scaling.
    assert_eq!(
        io::read_npy(data("i16_row.npy")).unwrap(),
        [-32768.0, -1.0, 0.0, 1000.0, 32767.0]
    );
    assert_eq!(io::read_npy(data("f8_big.npy")).unwrap(), V);
    assert_eq!(io::read_npy(data("u8.npy")).unwrap(), [0.0, 255.0, 7.0]);
    // Fortran-ordered (3,2): column 1 is [10, 20, 30].
    assert_eq!(
        io::read_npy_column(data("f8_2col_fortran.npy"), 1).unwrap(),
        [10.0, 20.0, 30.0]
    );
    // int32 (3,2) C order: column 1 is [-2, -4, -6].
    assert_eq!(
        io::read_npy_column(data("i32_2col.npy"), 1).unwrap(),
        [-2.0, -4.0, -6.0]
    );
}

#[test]
fn numpy_unsupported_dtype_shape_and_empty_are_typed_errors() {
    assert!(matches!(
        io::read_npy(data("c16.npy")),
        Err(Error::Format(FormatError::UnsupportedDtype(_)))
    ));
    assert!(matches!(
        io::read_npy(data("f8_3d.npy")),
        Err(Error::Format(FormatError::UnsupportedShape(ref s))) if s == &[2, 2, 2]
    ));
    assert!(matches!(
        io::read_npy(data("empty.npy")),
        Err(Error::Format(FormatError::Empty))
    ));
    assert!(matches!(
        io::read_npy(data("missing.npy")),
        Err(Error::Io(_))
    ));
}

#[test]
fn npz_keys_plain_and_compressed() {
    assert_eq!(io::npz_keys(data("two_keys.npz")).unwrap(), ["DE", "FE"]);
    assert_eq!(io::read_npz(data("two_keys.npz"), "DE").unwrap(), V);
    let fe: Vec<f64> = V.iter().map(|x| 2.0 * x).collect();
    assert_eq!(io::read_npz(data("two_keys.npz"), "FE").unwrap(), fe);
    assert_eq!(io::read_npz(data("compressed.npz"), "DE").unwrap(), V);
    match io::read_npz(data("two_keys.npz"), "BA") {
        Err(Error::Format(FormatError::MissingKey { key, available })) => {
            assert_eq!(key, "BA");
            assert_eq!(available.len(), 2);
        }
        other => panic!("expected MissingKey, got {other:?}"),
    }
}

#[test]
fn npz_truncated_or_not_a_zip_is_error() {
    let bytes = std::fs::read(data("two_keys.npz")).unwrap();
    for len in (0..bytes.len()).step_by(7) {
        let r = io::read_npz_from(Cursor::new(&bytes[..len]), "DE");
        assert!(r.is_err(), "truncated to {len} bytes must fail");
    }
    let npy = std::fs::read(data("f8_big.npy")).unwrap();
    assert!(matches!(
        io::read_npz_from(Cursor::new(npy), "DE"),
        Err(Error::Format(FormatError::Npz(_)))
    ));
}

#[test]
fn npy_wrong_magic_and_empty_file() {
    let mut bytes = std::fs::read(data("f8_big.npy")).unwrap();
    assert!(io::read_npy_from(Cursor::new(&[] as &[u8])).is_err());
    bytes[0] = 0;
    assert!(matches!(
        io::read_npy_from(Cursor::new(bytes)),
        Err(Error::Format(FormatError::Npy(_)))
    ));
}

/// A header length over NumPy's limit (`numpy.lib.format._MAX_HEADER_SIZE`, 10 000
/// bytes) is refused from the preamble, before any buffer of that size exists: the `npy`
/// fuzz target found a 12-byte version-3 preamble claiming 3 632 594 826 bytes, for which
/// `npyz` allocated 3.6 GB (`fuzz/artifacts/npy/`). Versions 1 (`u16` length) and 2–3
/// (`u32`) are checked, in `.npy` files and inside `.npz` archives.
#[test]
fn npy_header_longer_than_numpys_limit_is_refused() {
    for (version, len_bytes) in [
        (3u8, 3_632_594_826u32.to_le_bytes().to_vec()),
        (2, 10_001u32.to_le_bytes().to_vec()),
        (1, 60_000u16.to_le_bytes().to_vec()),
    ] {
        let mut bytes = b"\x93NUMPY".to_vec();
        bytes.extend([version, 0]);
        bytes.extend(&len_bytes);
        bytes.extend(b"{'descr': '<f8', 'fortran_order': False, 'shape': (1,), }\n");
        match io::read_npy_from(Cursor::new(&bytes)) {
            Err(Error::Format(FormatError::Npy(msg))) => {
                assert!(msg.contains("header length"), "version {version}: {msg}")
            }
            other => panic!("version {version}: {other:?}"),
        }
        let path = tmp(&format!("long_header_v{version}.npz"));
        let member: &[u8] = &bytes;
        let mut zip = zip::ZipWriter::new(std::fs::File::create(&path).unwrap());
        zip.start_file("DE.npy", zip::write::FileOptions::default())
            .unwrap();
        std::io::Write::write_all(&mut zip, member).unwrap();
        zip.finish().unwrap();
        match io::read_npz(&path, "DE") {
            Err(Error::Format(FormatError::Npy(msg))) => {
                assert!(
                    msg.contains("header length"),
                    "npz, version {version}: {msg}"
                )
            }
            other => panic!("npz, version {version}: {other:?}"),
        }
    }
}

/// A header whose brackets nest deeper than 8 is refused before `npyz`'s literal parser
/// sees it: the `npy` fuzz target found a 145-byte file opening 16 dicts on which that
/// parser backtracked for minutes (`fuzz/artifacts/npy/slow-…`). A plain header (2 deep)
/// and brackets inside quotes are not affected.
#[test]
fn npy_header_nesting_is_bounded() {
    let npy = |dict: &str| {
        let mut bytes = b"\x93NUMPY\x01\x00".to_vec();
        bytes.extend((dict.len() as u16).to_le_bytes());
        bytes.extend(dict.as_bytes());
        bytes.extend(1.5f64.to_le_bytes());
        bytes
    };
    let plain = "{'descr': '<f8', 'fortran_order': False, 'shape': (1,), }\n";
    assert_eq!(io::read_npy_from(Cursor::new(npy(plain))).unwrap(), [1.5]);
    let quoted = "{'descr': '<f8', 'fortran_order': False, 'shape': (1,), '{{{{{{{{{{': 0}\n";
    let r = io::read_npy_from(Cursor::new(npy(quoted)));
    assert!(
        !matches!(&r, Err(Error::Format(FormatError::Npy(m))) if m.contains("nest")),
        "{r:?}"
    );
    let deep = format!("{}{}\n", "{".repeat(16), &plain[1..plain.len() - 1]);
    match io::read_npy_from(Cursor::new(npy(&deep))) {
        Err(Error::Format(FormatError::Npy(msg))) => assert!(msg.contains("nest 17 deep"), "{msg}"),
        other => panic!("{other:?}"),
    }
}

#[test]
fn npy_roundtrip_1d_and_columns() {
    let x: Vec<f64> = (0..1000).map(|i| (i as f64 * 0.37).sin() * 1e3).collect();
    let y: Vec<f64> = x.iter().map(|v| -v * 0.5).collect();
    let p = tmp("rt.npy");
    io::write_npy(&p, &x).unwrap();
    assert_eq!(io::read_npy(&p).unwrap(), x);
    let p2 = tmp("rt2.npy");
    io::write_npy_columns(&p2, &[&x, &y]).unwrap();
    assert_eq!(io::read_npy_column(&p2, 0).unwrap(), x);
    assert_eq!(io::read_npy_column(&p2, 1).unwrap(), y);
    assert!(matches!(
        io::read_npy_column(&p2, 2),
        Err(Error::Format(FormatError::MissingColumn(_)))
    ));
    // a 2-column array is not a single signal
    assert!(matches!(
        io::read_npy(&p2),
        Err(Error::Format(FormatError::UnsupportedShape(_)))
    ));
    assert!(matches!(
        io::write_npy_columns(tmp("rag.npy"), &[&x, &y[..10]]),
        Err(Error::Format(FormatError::RaggedColumns(_)))
    ));
}

#[test]
fn wav_written_by_scipy() {
    // int16 stereo [[0,100],[-32768,32767],[16384,-16384]] at 8 kHz, scaled by 1/32768.
    let l = io::read_wav(data("i16_stereo.wav"), 0).unwrap();
    assert_eq!(l.sample_rate_hz, 8000.0);
    assert_eq!(l.channels, 2);
    assert_eq!(l.samples, [0.0, -1.0, 0.5]);
    let r = io::read_wav(data("i16_stereo.wav"), 1).unwrap();
    assert_eq!(r.samples, [100.0 / 32768.0, 32767.0 / 32768.0, -0.5]);
    assert!(matches!(
        io::read_wav(data("i16_stereo.wav"), 2),
        Err(Error::Format(FormatError::MissingChannel {
            channel: 2,
            channels: 2
        }))
    ));
    let f = io::read_wav(data("f32_mono.wav"), 0).unwrap();
    assert_eq!(f.sample_rate_hz, 44100.0);
    let f32v: Vec<f64> = V.iter().map(|&x| f64::from(x as f32)).collect();
    assert_eq!(f.samples, f32v);
    // int32 [2^30, -2^31, 5] scaled by 1/2^31.
    let i = io::read_wav(data("i32_mono.wav"), 0).unwrap();
    assert_eq!(i.samples, [0.5, -1.0, 5.0 / 2f64.powi(31)]);
}

#[test]
fn wav_roundtrip_and_normalisation() {
    let x: Vec<f64> = (0..500).map(|i| (i as f64 * 0.1).sin() * 4.0).collect();
    let y: Vec<f64> = x.iter().map(|v| v * 0.25).collect();
    let p = tmp("rt.wav");
    let factor = io::write_wav(&p, &[&x, &y], 12_000.0, WavNormalization::Peak).unwrap();
    let peak = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    assert_eq!(factor, peak);
    let back = io::read_wav(&p, 1).unwrap();
    assert_eq!(back.sample_rate_hz, 12_000.0);
    for (b, v) in back.samples.iter().zip(&y) {
        // 32-bit float storage: relative error at most 2^-24.
        assert!((b * factor - v).abs() <= 6e-8 * peak, "{b} vs {v}");
    }
    let p = tmp("rt_none.wav");
    assert_eq!(
        io::write_wav(&p, &[&x], 100.0, WavNormalization::None).unwrap(),
        1.0
    );
    let back = io::read_wav(&p, 0).unwrap().samples;
    let x32: Vec<f64> = x.iter().map(|&v| f64::from(v as f32)).collect();
    assert_eq!(back, x32);
    assert!(io::write_wav(&p, &[&x], 100.5, WavNormalization::None).is_err());
    assert!(io::write_wav(&p, &[&[f64::NAN]], 100.0, WavNormalization::None).is_err());
}

#[test]
fn wav_truncated_is_error() {
    let bytes = std::fs::read(data("i16_stereo.wav")).unwrap();
    for len in 0..bytes.len() {
        assert!(
            io::read_wav_from(Cursor::new(&bytes[..len]), 0).is_err(),
            "truncated to {len} bytes must fail"
        );
    }
}

#[test]
fn csv_roundtrip_with_time_column() {
    let fs = 48_000.0;
    let t: Vec<f64> = (0..300).map(|i| i as f64 / fs).collect();
    let ax: Vec<f64> = t.iter().map(|t| (t * 1e3).sin() * 1e-7).collect();
    let ay: Vec<f64> = t.iter().map(|t| (t * 7e2).cos() * 3e5).collect();
    let p = tmp("rt.csv");
    io::write_csv(&p, &[("time_s", &t), ("accel_x", &ax), ("accel_y", &ay)]).unwrap();
    let text = std::fs::read_to_string(&p).unwrap();
    assert!(text.starts_with("time_s,accel_x,accel_y\n"));
    let sig = io::read_csv(&p, &"accel_y".into(), Some(&"time_s".into())).unwrap();
    assert_eq!(sig.samples, ay);
    assert_eq!(sig.time_s.as_deref(), Some(&t[..]));
    assert!((sig.sample_rate_hz.unwrap() - fs).abs() < 1e-6 * fs);
    let by_index = io::read_csv(&p, &CsvColumn::Index(1), None).unwrap();
    assert_eq!(by_index.samples, ax);
}

#[test]
fn csv_malformed_cases() {
    assert!(matches!(
        io::read_csv(data("bad.csv"), &"accel".into(), None),
        Err(Error::Format(FormatError::NonNumeric {
            row: 3,
            column: 1,
            ..
        }))
    ));
    assert!(matches!(
        io::read_csv_from(Cursor::new(""), &0.into(), None),
        Err(Error::Format(FormatError::Empty))
    ));
    assert!(matches!(
        io::read_csv_from(Cursor::new("a,b\n"), &0.into(), None),
        Err(Error::Format(FormatError::Empty))
    ));
    assert!(matches!(
        io::read_csv_from(Cursor::new("a,b\n1,2\n"), &"c".into(), None),
        Err(Error::Format(FormatError::MissingColumn(_)))
    ));
    // ragged record
    assert!(matches!(
        io::read_csv_from(Cursor::new("a,b\n1,2\n3\n"), &"a".into(), None),
        Err(Error::Format(FormatError::Csv(_)))
    ));
}

#[test]
fn cwru_record_matches_numpy() {
    // The CWRU data folder: `$CWRU_DATA_DIR`, else `<workspace>/../shared/data/cwru`.
    let dir = std::env::var_os("CWRU_DATA_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data/cwru"));
    let file = dir.join("1797_OR_at6_7_DE12.npz");
    if !file.exists() {
        assert!(
            std::env::var("CI").as_deref() != Ok("true"),
            "CWRU data missing at {} (required when CI=true)",
            file.display()
        );
        eprintln!("skipping: CWRU data not found at {}", file.display());
        return;
    }
    assert_eq!(io::npz_keys(&file).unwrap(), ["BA", "DE", "FE"]);
    let de = io::read_npz(&file, "DE").unwrap();
    // numpy.load(...)['DE']: shape (121991, 1), first values and sum below.
    assert_eq!(de.len(), 121_991);
    assert_eq!(
        &de[..3],
        &[
            0.008527844311377245,
            0.4235496007984032,
            0.012994810379241517
        ]
    );
    let sum: f64 = de.iter().sum();
    assert!((sum - 2826.7115590818366).abs() < 1e-6);
}

#[test]
fn read_signal_dispatches_by_extension_and_key() {
    // .npz: key = array name, default DE.
    let r = io::read_signal(data("two_keys.npz"), None).unwrap();
    assert_eq!((r.key(), r.samples()), ("DE", &V[..]));
    let fe: Vec<f64> = V.iter().map(|x| 2.0 * x).collect();
    assert_eq!(
        io::read_signal(data("two_keys.npz"), Some("FE"))
            .unwrap()
            .samples(),
        fe
    );
    // .npy: whole array, or a column of a 2-D array.
    assert_eq!(
        io::read_signal(data("f8_big.npy"), None).unwrap().samples(),
        V
    );
    let c = io::read_signal(data("i32_2col.npy"), Some("1")).unwrap();
    assert_eq!(c.into_samples(), [-2.0, -4.0, -6.0]);
    // .wav: channel index, and the sample rate the header states.
    let w = io::read_signal(data("i16_stereo.wav"), Some("1")).unwrap();
    assert_eq!(w.samples(), [100.0 / 32768.0, 32767.0 / 32768.0, -0.5]);
    let fs = w.sample_rate_hz().unwrap();
    assert_eq!((fs.value(), fs.source()), (8000.0, "WAVE header"));
    // .csv: column by name or index, no sample rate.
    let p = tmp("dispatch.csv");
    io::write_csv(&p, &[("t", &[0.0, 0.5]), ("accel", &[1.5, -2.0])]).unwrap();
    let r = io::read_signal(&p, Some("accel")).unwrap();
    assert_eq!(r.samples(), [1.5, -2.0]);
    assert!(r.sample_rate_hz().is_none());
    assert_eq!(
        io::read_signal(&p, Some("0")).unwrap().samples(),
        [0.0, 0.5]
    );
    // Typed errors: a non-index key where an index is needed, an unknown extension.
    for (file, key) in [("i16_stereo.wav", Some("left")), ("f8_big.npy", Some("x"))] {
        assert!(matches!(
            io::read_signal(data(file), key),
            Err(Error::Format(FormatError::KeyNotAnIndex { .. }))
        ));
    }
    assert!(matches!(
        io::read_signal(data("make_fixtures.py"), None),
        Err(Error::Format(FormatError::UnknownExtension { .. }))
    ));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]
    /// Arbitrary bytes never panic any reader.
    #[test]
    fn random_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..300)) {
        let _ = io::read_npy_from(Cursor::new(&bytes));
        let _ = io::read_npz_from(Cursor::new(&bytes), "DE");
        let _ = io::read_wav_from(Cursor::new(&bytes), 0);
        let _ = io::read_csv_from(Cursor::new(&bytes), &0.into(), None);
    }

    /// Corrupting one byte of a valid file never panics the reader.
    #[test]
    fn corrupted_valid_files_never_panic(pos in 0usize..200, val in any::<u8>()) {
        for name in ["f8_big.npy", "two_keys.npz", "i16_stereo.wav"] {
            let mut b = std::fs::read(data(name)).unwrap();
            let p = pos % b.len();
            b[p] = val;
            let _ = io::read_npy_from(Cursor::new(&b));
            let _ = io::read_npz_from(Cursor::new(&b), "DE");
            let _ = io::read_wav_from(Cursor::new(&b), 0);
        }
    }

    /// Write-then-read is the identity for any finite samples (npy and csv).
    #[test]
    fn roundtrip_any_finite(x in proptest::collection::vec(-1e300f64..1e300, 1..50)) {
        let mut buf = Vec::new();
        io::write_npy_to(&mut buf, &x).unwrap();
        prop_assert_eq!(io::read_npy_from(Cursor::new(&buf)).unwrap(), x.clone());
        let mut csv = Vec::new();
        io::write_csv_to(&mut csv, &[("a", &x)]).unwrap();
        prop_assert_eq!(io::read_csv_from(Cursor::new(&csv), &"a".into(), None).unwrap().samples, x);
    }
}

/// A simulated `.npz` states its sample rate and shaft speed in its `meta` text (as the
/// `simulate` example writes it: `scenario.sample_rate_hz`, `scenario.shaft_rpm`), and
/// `read_signal` reports them with their source; without a usable `meta` (none, not
/// JSON, or a non-positive rate) the record states nothing.
#[test]
fn simulated_npz_states_its_rate_and_speed_in_its_meta() {
    use io::NpzArray;
    let x = [0.5, -0.25, 1.0];
    let write = |name: &str, meta: Option<&str>| {
        let path = tmp(name);
        let mut arrays = vec![("DE", NpzArray::F64(&x))];
        if let Some(m) = meta {
            arrays.push((io::NPZ_META_KEY, NpzArray::Text(m)));
        }
        io::write_npz(&path, &arrays).unwrap();
        io::read_signal(&path, None).unwrap()
    };
    let r = write(
        "meta_ok.npz",
        Some(r#"{"scenario": {"sample_rate_hz": 12000.0, "shaft_rpm": 1797.5}}"#),
    );
    assert_eq!(r.samples(), x);
    let (fs, rpm) = (r.sample_rate_hz().unwrap(), r.rpm().unwrap());
    assert_eq!((fs.value(), rpm.value()), (12000.0, 1797.5));
    assert_eq!(fs.source(), "meta of the .npz");
    for (name, meta) in [
        ("meta_none.npz", None),
        ("meta_text.npz", Some("not json")),
        (
            "meta_bad.npz",
            Some(r#"{"scenario": {"sample_rate_hz": -1}}"#),
        ),
    ] {
        let r = write(name, meta);
        assert!(r.sample_rate_hz().is_none() && r.rpm().is_none(), "{name}");
    }
}
