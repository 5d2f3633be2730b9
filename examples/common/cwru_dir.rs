//! The `--cwru-dir` flag of the examples that read the measured CWRU records.

use std::path::PathBuf;

use bearing_vibration::study;

/// Where the measured CWRU records are (`#[command(flatten)]` into an example's flags).
#[derive(clap::Args, Debug)]
pub struct CwruDir {
    /// Folder of the CWRU records (default: $CWRU_DATA_DIR, else ../shared/data/cwru)
    #[arg(long)]
    cwru_dir: Option<PathBuf>,
}

impl CwruDir {
    /// The folder given, else [`study::default_cwru_dir`].
    pub fn path(&self) -> PathBuf {
        self.cwru_dir
            .clone()
            .unwrap_or_else(study::default_cwru_dir)
    }
}
