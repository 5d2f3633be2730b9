//! Where the CWRU records are looked for: `$CWRU_DATA_DIR` if set, else
//! `<workspace>/../shared/data/cwru`. Shared by the tests (`common/mod.rs`) and the
//! bench (`benches/diagnostics.rs`, through `#[path]`).

use std::path::PathBuf;

/// The folder that should hold the CWRU `.npz` records (it may not exist).
pub fn cwru_data_dir() -> PathBuf {
    std::env::var_os("CWRU_DATA_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/../../../shared/data/cwru"
            ))
        })
}
