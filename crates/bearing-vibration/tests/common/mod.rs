//! Helpers shared by the integration tests.

use std::path::PathBuf;

use bearing_vibration::study;

/// The CWRU data folder, or `None` (with a message) when it is absent; absent data fail
/// the test under `CI=true`.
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
