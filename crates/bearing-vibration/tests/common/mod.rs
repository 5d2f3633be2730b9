//! Helpers shared by the facade's integration tests.
#![allow(dead_code)]

use bearing_vibration::study;
use std::path::PathBuf;

/// The CWRU data folder (`$CWRU_DATA_DIR`, else `../shared/data/cwru`), or `None` with a
/// message when it is missing. Under `CI=true` a missing folder fails the test instead.
pub fn cwru_dir() -> Option<PathBuf> {
    let dir = study::default_cwru_dir();
    if dir.join("1797_OR_at6_7_DE12.npz").exists() {
        return Some(dir);
    }
    assert!(
        std::env::var("CI").as_deref() != Ok("true"),
        "CWRU data not found at {} (required when CI=true; set CWRU_DATA_DIR)",
        dir.display()
    );
    eprintln!("skipping: CWRU data not found at {}", dir.display());
    None
}
