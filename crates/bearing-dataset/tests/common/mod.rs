//! The dataset tests' shared harness: an output folder per test, the metadata table read
//! back with parquet's reader, a column of a row, the bits of a signal, and the rig record
//! the randomisation tests rebuild by hand.
#![allow(dead_code)] // each test binary uses its part

use std::path::{Path, PathBuf};

use bearing_dataset::METADATA;
use bearing_model::Race;
use bearing_rig::{edm_fault, CwruRig};
use parquet::record::Field;

/// An empty folder `name` under the test's target folder, in `group`.
pub fn out(group: &str, name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join(group)
        .join(name);
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// Every row of the metadata table of the dataset in `dir`.
pub fn table(dir: &Path) -> Vec<parquet::record::Row> {
    use parquet::file::reader::{FileReader, SerializedFileReader};
    let reader =
        SerializedFileReader::new(std::fs::File::open(dir.join(METADATA)).unwrap()).unwrap();
    reader
        .get_row_iter(None)
        .unwrap()
        .map(|r| r.unwrap())
        .collect()
}

/// The value of column `name` in a table row.
pub fn field(r: &parquet::record::Row, name: &str) -> Field {
    r.get_column_iter()
        .find(|(n, _)| n.as_str() == name)
        .map(|(_, v)| v.clone())
        .unwrap_or_else(|| panic!("no column {name}"))
}

/// The bit patterns of a signal (to compare records bit for bit).
pub fn bits(x: &[f64]) -> Vec<u64> {
    x.iter().map(|v| v.to_bits()).collect()
}

/// The drive-end rig with a 0.007 in pit at 6:00, 0.1 s settling and 0.15 s kept, its
/// slip seeded with `seed`: the record of the randomisation tests' groups before their
/// drawn values are applied.
pub fn outer_rig(seed: u64) -> CwruRig {
    CwruRig::new()
        .with_fault(edm_fault(Race::Outer, 270.0, 0.007).unwrap())
        .with_duration_s(0.25)
        .unwrap()
        .with_slip_seed(seed)
}

/// A spec of one healthy group of the model preset (12 kHz, 0.1 s) with the extra line
/// `field`: for the errors of a rig field given to a preset without a sensor.
pub fn model_spec(field: &str) -> String {
    format!(
        "master_seed = 1\n[signal]\nrecord_s = 0.1\nsample_rate_hz = 12000.0\n\
         [[group]]\nlabel = \"normal\"\n{field}\n"
    )
}
