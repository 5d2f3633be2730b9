//! What each fuzz target does with its input: the one definition, used by the libFuzzer
//! binaries (`fuzz_targets/*.rs`) and by the stable regression test that replays the
//! committed corpus (`crates/bearing-vibration/tests/fuzz_corpus.rs`). Each reader must
//! return `Ok` or a typed error for any bytes, never panic.

//!
//! The fuzz crate reaches `bearing_io` directly and `bearing_dataset` only with its
//! `spec` feature (on by default); the facade's test has both as dev-dependencies. The
//! spec target is compiled with the feature, or wherever `cfg(fuzzing)` is not set (the
//! facade's test, where neither is known: hence the `unexpected_cfgs` allowance).

#![allow(dead_code)] // each binary uses one of them
#![allow(unexpected_cfgs)]

#[cfg(any(feature = "spec", not(fuzzing)))]
use bearing_dataset::Spec;
use bearing_io::{self as io, CsvColumn};
use std::io::Cursor;

/// What a target does with its input.
pub type Target = fn(&[u8]);

/// The fuzz targets, by name (the corpus folders).
pub const TARGETS: &[(&str, Target)] = &[
    ("npy", npy),
    ("npz", npz),
    ("wav", wav),
    ("csv", csv),
    ("mat", mat),
    #[cfg(any(feature = "spec", not(fuzzing)))]
    ("spec", spec),
];

/// `.npy`: the 1-D reader.
pub fn npy(data: &[u8]) {
    let _ = io::read_npy_from(data);
}

/// `.npz`: the archive reader, by a key that may or may not be there.
pub fn npz(data: &[u8]) {
    let _ = io::read_npz_from(Cursor::new(data), "DE");
}

/// `.wav`: channels 0 and 1.
pub fn wav(data: &[u8]) {
    let _ = io::read_wav_from(data, 0);
    let _ = io::read_wav_from(data, 1);
}

/// `.csv`: a column by index with a time column, and a column by name.
pub fn csv(data: &[u8]) {
    let _ = io::read_csv_from(data, &CsvColumn::Index(1), Some(&CsvColumn::Index(0)));
    let _ = io::read_csv_from(data, &CsvColumn::Name("ay".into()), None);
}

/// `.mat`: the level-5 reader without a key (the only signal, or `DE`), by CWRU's
/// suffix and by an MFPT struct path.
pub fn mat(data: &[u8]) {
    for key in [None, Some("DE"), Some("bearing.gs")] {
        let _ = io::read_mat_bytes(data, key);
    }
}

/// The dataset spec as TOML and as JSON; a spec that parses has its first and last
/// records resolved (no simulation).
#[cfg(any(feature = "spec", not(fuzzing)))]
pub fn spec(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    for s in [Spec::from_toml_str(text), Spec::from_json_str(text)]
        .into_iter()
        .flatten()
    {
        let n = s.n_records();
        for id in [0, n / 2, n.saturating_sub(1), n] {
            let _ = s.record(id);
        }
        let _ = s.shard_ids(s.n_shards());
    }
}
