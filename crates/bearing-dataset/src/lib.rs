#![forbid(unsafe_code)]
#![deny(missing_docs)]
//! # bearing-dataset — labelled datasets of simulated records
//!
//! Labelled datasets of simulated records, reproducible bit for bit, on one core, a
//! job array or a Dask cluster (`docs/dataset.md` has the spec format and recipes).
//!
//! * [`Spec`] ([`spec`]): a TOML (or JSON) file with a master seed, the signal settings
//!   and groups of records, each parameter fixed, a grid axis or a distribution.
//! * **Determinism rule.** Record `i` is a pure function of (spec, `i`): its parameters
//!   come from the grid position of `i` and from random streams seeded by a hash of
//!   (master seed, `i`, parameter name) ([`seed`]), and its simulation is sequential. No
//!   state passes between records, so any split of the work gives the same records.
//! * **Layout** of the output folder: [`MANIFEST`] (`dataset.json`, the normalised spec
//!   and layout), shard files `shard-00000.npz`, ... each holding records
//!   `k·R .. (k+1)·R` (`R = records_per_shard`) as `id` (int64) and one
//!   `(records, samples)` array per channel (`ay`, ...), and, once every shard file
//!   exists, the table [`METADATA`] (`metadata.parquet`, one row per record with its
//!   labels and every parameter). The files depend on the spec and the generator version only: not on
//!   how the shard files were split among tasks ([`Selection`]), nor on thread counts.
//! * **Crash safety**: every file is written to a temporary name, synced and
//!   renamed, so a killed run leaves only complete files under final names; a rerun
//!   skips the shard files that exist and writes the others.
//!
//! ```no_run
//! use bearing_dataset::{generate, Options, Selection, Spec};
//! # fn main() -> Result<(), bearing_dataset::DatasetError> {
//! let spec = Spec::from_path("examples/specs/cwru_like.toml")?;
//! // Task 0 of a 4-task job array; the last task to finish writes the table.
//! let summary = generate(&spec, "target/cwru_like".as_ref(), &"0/4".parse()?, &Options::default())?;
//! println!("{summary}");
//! # let _ = Selection::All;
//! # Ok(())
//! # }
//! ```

mod error;
mod generate;
pub use bearing_model::seed;
pub mod spec;
mod table;
mod writer;

pub use bearing_model::{Fault, Profile, Race, Shape};
pub use error::{DatasetError, RecordError};
pub use generate::{
    finalize, generate, manifest, shard_file_name, Options, Selection, Summary, MANIFEST, METADATA,
};
pub use spec::{Channel, Dtype, Param, Record, SensorSettings, SignalSpec, Spec};
