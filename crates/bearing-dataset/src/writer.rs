//! Crash-safe files: every file of a dataset is written to a hidden temporary file in the
//! same folder, flushed and `fsync`ed, then renamed over its final name (atomic on POSIX
//! file systems), and the folder is `fsync`ed. A killed process therefore leaves either
//! the complete file or no file under the final name; what it leaves is a hidden
//! `.NAME.tmp-PID-N` file, which a later run removes before it writes `NAME` again.

use std::fs::{self, File};
use std::io::{BufWriter, Seek, Write};
use std::path::Path;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{Duration, SystemTime};

use npyz::npz::NpzWriter;
use npyz::WriterBuilder;
use zip::write::FileOptions;
use zip::{CompressionMethod, DateTime};

use super::spec::Dtype;
use super::DatasetError;

static COUNTER: AtomicU64 = AtomicU64::new(0);

fn temp_prefix(name: &str) -> String {
    format!(".{name}.tmp-")
}

/// Removes leftover temporary files of `name` in `dir` last modified at least `min_age`
/// ago (`Duration::ZERO`: all of them, for a file only this process writes).
///
/// # Errors
/// [`DatasetError::Io`] if the folder cannot be listed or a file removed.
pub(crate) fn remove_stale_temps(
    dir: &Path,
    name: &str,
    min_age: Duration,
) -> Result<(), DatasetError> {
    let prefix = temp_prefix(name);
    for entry in fs::read_dir(dir).map_err(DatasetError::io(dir))? {
        let entry = entry.map_err(DatasetError::io(dir))?;
        if !entry.file_name().to_string_lossy().starts_with(&prefix) {
            continue;
        }
        let age = entry
            .metadata()
            .and_then(|m| m.modified())
            .ok()
            .and_then(|t| SystemTime::now().duration_since(t).ok())
            .unwrap_or(Duration::MAX);
        if age >= min_age {
            match fs::remove_file(entry.path()) {
                Err(e) if e.kind() != std::io::ErrorKind::NotFound => {
                    return Err(DatasetError::io(entry.path())(e))
                }
                _ => {}
            }
        }
    }
    Ok(())
}

/// Writes `dir/name` atomically with `write` (module docs).
///
/// # Errors
/// [`DatasetError::Io`] for a file-system failure, or `write`'s error; the temporary
/// file is removed in both cases.
pub(crate) fn write_atomic<F>(dir: &Path, name: &str, write: F) -> Result<(), DatasetError>
where
    F: FnOnce(&mut BufWriter<File>) -> Result<(), DatasetError>,
{
    let tmp = dir.join(format!(
        "{}{}-{}",
        temp_prefix(name),
        std::process::id(),
        COUNTER.fetch_add(1, Ordering::Relaxed)
    ));
    let result = (|| {
        let file = File::create_new(&tmp).map_err(DatasetError::io(&tmp))?;
        let mut w = BufWriter::new(file);
        write(&mut w)?;
        let file = w
            .into_inner()
            .map_err(|e| DatasetError::io(&tmp)(e.into_error()))?;
        file.sync_all().map_err(DatasetError::io(&tmp))?;
        fs::rename(&tmp, dir.join(name)).map_err(DatasetError::io(dir.join(name)))?;
        // Persist the rename itself.
        File::open(dir)
            .and_then(|d| d.sync_all())
            .map_err(DatasetError::io(dir))
    })();
    if result.is_err() {
        let _ = fs::remove_file(&tmp);
    }
    result
}

/// Writes a shard as an uncompressed `.npz`: `id` (int64, one per record), then one
/// `(records, samples)` array per channel in `dtype`. Entries carry the zip epoch
/// (1980-01-01) as their time, so the bytes depend on the data only.
///
/// # Errors
/// [`DatasetError::Write`] wrapping the I/O error of the writer.
pub(crate) fn write_npz<W: Write + Seek>(
    w: W,
    ids: &[u64],
    channels: &[(&str, Vec<f64>)],
    samples: usize,
    dtype: Dtype,
) -> Result<(), DatasetError> {
    let io = |e: std::io::Error| DatasetError::Write(bearing_io::Error::Io(e));
    let rows = ids.len() as u64;
    let bytes = rows * samples as u64 * 8;
    let options = FileOptions::default()
        .compression_method(CompressionMethod::Stored)
        .last_modified_time(DateTime::default())
        .large_file(bytes >= u64::from(u32::MAX));
    let mut npz = NpzWriter::new(w);
    array(
        &mut npz,
        "id",
        options,
        &[rows],
        ids.iter().map(|&i| i as i64),
    )
    .map_err(io)?;
    for (name, values) in channels {
        let shape = [rows, samples as u64];
        match dtype {
            Dtype::Float32 => array(
                &mut npz,
                name,
                options,
                &shape,
                values.iter().map(|&v| v as f32),
            ),
            Dtype::Float64 => array(&mut npz, name, options, &shape, values.iter().copied()),
        }
        .map_err(io)?;
    }
    npz.zip_writer().finish().map_err(|e| io(e.into()))?;
    Ok(())
}

/// Writes one array of `shape` (C order) as the npz entry `name`.
fn array<W: Write + Seek, T: npyz::AutoSerialize>(
    npz: &mut NpzWriter<W>,
    name: &str,
    options: FileOptions,
    shape: &[u64],
    values: impl IntoIterator<Item = T>,
) -> std::io::Result<()> {
    let mut a = npz
        .array::<T>(name, options)?
        .default_dtype()
        .shape(shape)
        .begin_nd()?;
    a.extend(values)?;
    a.finish()
}
