//! Writing a dataset: the manifest, the shard files of a selection, and — once every
//! shard file exists — the metadata table.

use std::fmt;
use std::path::{Path, PathBuf};
use std::str::FromStr;
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;

use super::spec::Spec;
use super::table::write_table;
use super::writer::{remove_stale_temps, write_atomic, write_npz};
use super::DatasetError;

/// The manifest: the normalised spec, the generator version and the layout.
pub const MANIFEST: &str = "dataset.json";
/// The metadata table (one row per record).
pub const METADATA: &str = "metadata.parquet";

/// Temporary files of the manifest and the table older than this are leftovers of a
/// killed run (writing them takes well under a second).
const STALE_SHARED_TEMP: Duration = Duration::from_secs(60);

/// Which shard files a run writes.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Selection {
    /// Every shard file.
    All,
    /// Task `index` of `count` (`--shard I/N`): the shard files `k` with
    /// `k mod count = index`. The tasks of any `count` together write every file once.
    Task {
        /// This task, `0 .. count`.
        index: u64,
        /// Number of tasks.
        count: u64,
    },
    /// The listed shard files (one Dask task each).
    Shards(Vec<u64>),
}

impl FromStr for Selection {
    type Err = DatasetError;

    /// Parses `I/N` (`0 <= I < N`).
    fn from_str(s: &str) -> Result<Self, DatasetError> {
        let bad = |reason: &str| DatasetError::invalid("shard", s, reason);
        let (i, n) = s
            .split_once('/')
            .ok_or_else(|| bad("expected I/N, e.g. 0/4"))?;
        let index: u64 = i
            .trim()
            .parse()
            .map_err(|_| bad("I must be an integer >= 0"))?;
        let count: u64 = n
            .trim()
            .parse()
            .map_err(|_| bad("N must be an integer >= 1"))?;
        if count == 0 || index >= count {
            return Err(bad("needs 0 <= I < N"));
        }
        Ok(Selection::Task { index, count })
    }
}

impl Selection {
    /// The shard files selected among `n_shards`.
    ///
    /// # Errors
    /// [`DatasetError::Invalid`] for a listed shard file that does not exist.
    pub fn shards(&self, n_shards: u64) -> Result<Vec<u64>, DatasetError> {
        match self {
            Selection::All => Ok((0..n_shards).collect()),
            Selection::Task { index, count } => {
                Ok((*index..n_shards).step_by(*count as usize).collect())
            }
            Selection::Shards(list) => {
                if let Some(k) = list.iter().find(|&&k| k >= n_shards) {
                    return Err(DatasetError::invalid(
                        "shard",
                        k,
                        format!("the spec has {n_shards} shard files"),
                    ));
                }
                Ok(list.clone())
            }
        }
    }
}

/// Run options.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Options {
    progress: bool,
}

impl Default for Options {
    /// A progress bar (when stderr is a terminal) and the summary line on stderr.
    fn default() -> Self {
        Self { progress: true }
    }
}

impl Options {
    /// Shows (or hides) the progress bar and the summary line on stderr.
    pub fn with_progress(mut self, progress: bool) -> Self {
        self.progress = progress;
        self
    }
}

/// What a run did.
#[derive(Debug, Clone, PartialEq)]
pub struct Summary {
    /// Records simulated and written by this run.
    pub records_written: u64,
    /// Shard files written by this run.
    pub shards_written: u64,
    /// Shard files of the selection that were already complete.
    pub shards_skipped: u64,
    /// Shard files of the whole dataset still missing after this run.
    pub shards_missing: u64,
    /// Wall time, s.
    pub seconds: f64,
    /// Worker threads (rayon).
    pub threads: usize,
    /// The output folder.
    pub out: PathBuf,
}

impl Summary {
    /// Records per minute of wall time.
    pub fn records_per_minute(&self) -> f64 {
        if self.seconds > 0.0 {
            60.0 * self.records_written as f64 / self.seconds
        } else {
            0.0
        }
    }
}

impl fmt::Display for Summary {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "dataset: {} records in {} shard files written ({} already complete) in {:.1} s, \
             {:.0} records/min on {} threads; ",
            self.records_written,
            self.shards_written,
            self.shards_skipped,
            self.seconds,
            self.records_per_minute(),
            self.threads
        )?;
        if self.shards_missing == 0 {
            write!(f, "complete, {METADATA} in {}", self.out.display())
        } else {
            write!(
                f,
                "{} shard files still to write in {}",
                self.shards_missing,
                self.out.display()
            )
        }
    }
}

/// The name of shard file `k` (`shard-00003.npz`; wider for more than 10⁵ files).
pub fn shard_file_name(spec: &Spec, k: u64) -> String {
    let width = spec.n_shards().saturating_sub(1).to_string().len().max(5);
    format!("shard-{k:0width$}.npz")
}

/// The manifest's JSON text for `spec`.
///
/// # Errors
/// [`DatasetError::Json`] if serialisation fails.
pub fn manifest(spec: &Spec) -> Result<String, DatasetError> {
    let s = spec.signal();
    let m = serde_json::json!({
        "format": "bearing-vibration dataset",
        "format_version": 1,
        "generator": concat!("bearing-vibration ", env!("CARGO_PKG_VERSION")),
        "n_records": spec.n_records(),
        "n_shards": spec.n_shards(),
        "records_per_shard": spec.records_per_shard(),
        "samples_per_record": s.samples(),
        "sample_rate_hz": s.sample_rate_hz(),
        "channels": s.channels(),
        "dtype": s.dtype(),
        "shard_file": shard_file_name(spec, 0),
        "metadata": METADATA,
        "seed_rule": "seed(i) = SplitMix64 output i (from 0) of the master seed, shifted right by 1; \
                      a random parameter draws from SplitMix64 started at seed(i) XOR FNV-1a-64(name)",
        "spec": spec,
    });
    Ok(serde_json::to_string_pretty(&m)? + "\n")
}

fn check_or_write_manifest(spec: &Spec, out: &Path) -> Result<(), DatasetError> {
    let text = manifest(spec)?;
    let path = out.join(MANIFEST);
    match std::fs::read_to_string(&path) {
        Ok(existing) if existing == text => Ok(()),
        Ok(_) => Err(DatasetError::ManifestMismatch { path }),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            remove_stale_temps(out, MANIFEST, STALE_SHARED_TEMP)?;
            write_atomic(out, MANIFEST, |w| {
                std::io::Write::write_all(w, text.as_bytes()).map_err(DatasetError::io(&path))
            })
        }
        Err(e) => Err(DatasetError::io(&path)(e)),
    }
}

fn missing_shards(spec: &Spec, out: &Path) -> u64 {
    (0..spec.n_shards())
        .filter(|&k| !out.join(shard_file_name(spec, k)).is_file())
        .count() as u64
}

/// Simulates and writes shard file `k`.
fn write_shard(spec: &Spec, out: &Path, k: u64, bar: &ProgressBar) -> Result<(), DatasetError> {
    let signal = spec.signal();
    let ids: Vec<u64> = spec.shard_ids(k).collect();
    let rows = ids
        .par_iter()
        .map(|&id| {
            let v = spec
                .record(id)?
                .simulate(signal)
                .map_err(|source| DatasetError::Record { id, source })?;
            bar.inc(1);
            Ok(v)
        })
        .collect::<Result<Vec<_>, DatasetError>>()?;
    let channels: Vec<(&str, Vec<f64>)> = signal
        .channels()
        .iter()
        .enumerate()
        .map(|(c, ch)| {
            (
                ch.name(),
                rows.iter().flat_map(|r| r[c].iter().copied()).collect(),
            )
        })
        .collect();
    let name = shard_file_name(spec, k);
    remove_stale_temps(out, &name, Duration::ZERO)?;
    write_atomic(out, &name, |w| {
        write_npz(w, &ids, &channels, signal.samples(), signal.dtype())
    })
}

/// Writes the metadata table if every shard file exists and the table does not yet.
/// Returns whether the dataset is complete (every shard file and the table present).
///
/// # Errors
/// [`DatasetError::Io`] for a file-system failure, [`DatasetError::Parquet`] for an
/// encoding failure.
pub fn finalize(spec: &Spec, out: &Path) -> Result<bool, DatasetError> {
    if missing_shards(spec, out) > 0 {
        return Ok(false);
    }
    if !out.join(METADATA).is_file() {
        remove_stale_temps(out, METADATA, STALE_SHARED_TEMP)?;
        write_atomic(out, METADATA, |w| write_table(spec, w))?;
    }
    Ok(true)
}

/// Writes the selected shard files of `spec` into `out` (created if needed), skipping
/// those already complete, then [`finalize`]s: the last task to finish writes the table.
/// The files do not depend on the selection, the thread count or earlier interrupted
/// runs (module docs).
///
/// # Errors
/// [`DatasetError::ManifestMismatch`] if `out` holds another dataset;
/// [`DatasetError::Record`] if a record is invalid (checked for every selected record
/// before the first simulation) or its simulation fails; [`DatasetError::Io`] for a
/// file-system failure.
pub fn generate(
    spec: &Spec,
    out: &Path,
    selection: &Selection,
    options: &Options,
) -> Result<Summary, DatasetError> {
    let start = Instant::now();
    std::fs::create_dir_all(out).map_err(DatasetError::io(out))?;
    check_or_write_manifest(spec, out)?;
    let selected = selection.shards(spec.n_shards())?;
    let todo: Vec<u64> = selected
        .iter()
        .copied()
        .filter(|&k| !out.join(shard_file_name(spec, k)).is_file())
        .collect();
    // Every record of the run must build before hours go into the first ones.
    let ids: Vec<u64> = todo.iter().flat_map(|&k| spec.shard_ids(k)).collect();
    ids.par_iter().try_for_each(|&id| {
        spec.record(id)?
            .scenario(spec.signal())
            .map(drop)
            .map_err(|source| DatasetError::Record { id, source })
    })?;
    let bar = if options.progress {
        ProgressBar::new(ids.len() as u64).with_style(
            ProgressStyle::with_template(
                "{elapsed_precise} [{wide_bar}] {pos}/{len} records, {per_sec}, ETA {eta}",
            )
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
        )
    } else {
        ProgressBar::hidden()
    };
    todo.par_iter()
        .try_for_each(|&k| write_shard(spec, out, k, &bar))?;
    bar.finish_and_clear();
    finalize(spec, out)?;
    let summary = Summary {
        records_written: ids.len() as u64,
        shards_written: todo.len() as u64,
        shards_skipped: (selected.len() - todo.len()) as u64,
        shards_missing: missing_shards(spec, out),
        seconds: start.elapsed().as_secs_f64(),
        threads: rayon::current_num_threads(),
        out: out.to_path_buf(),
    };
    if options.progress {
        eprintln!("{summary}");
    }
    Ok(summary)
}
