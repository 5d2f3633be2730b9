//! The dataset spec: what every record is, as a pure function of (spec, record id).
//!
//! A spec (TOML, or the same structure in JSON) holds a master seed, the signal
//! settings shared by every record, and one or more groups. A group fixes the fault type
//! and the bearing preset, and gives each numeric parameter as
//!
//! * a number (`rpm = 1797`): every record of the group;
//! * an array (`rpm = [1797, 1772, 1750, 1730]`): a grid axis; the group holds the
//!   Cartesian product of its axes (the last listed axis varies fastest, in the order
//!   `rpm`, `load_n`, `defect_deg`, `defect_length_m`, `defect_depth_m`, `edge_radius_m`),
//!   each grid point `repeats` times;
//! * a distribution, drawn per record from the record's own stream
//!   ([`super::seed`]): `{ uniform = [low, high] }`, `{ log_uniform = [low, high] }`,
//!   `{ normal = [mean, std] }`, `{ choice = [a, b, ...] }`.
//!
//! Records are numbered group after group: the records of group 0, then group 1, ...;
//! within a group, record `j` is grid point `j / repeats`, repetition `j % repeats`.
//!
//! A group with `preset = "cwru_rig"` holds records of the sensor preset
//! ([`bearing_rig::CwruRig`]): EDM pits `cwru_size_in` inches wide, the sensor channel
//! (`DE`, g; `sensor`, the simulated sensor signal in m/s²) with the preset's noise or
//! `noise_snr_db` / `noise_density` / `no_noise`, an optional `background` recording, and
//! the rig's slip unless `slip_percent` is given; slip and noise are drawn from the
//! record's seed. Such a record is exactly the rig's record built with the same values
//! ([`Record::cwru_rig`]). A group with `preset = "cwru_rig_fe"` holds records of the
//! rig's fan end ([`bearing_rig::CwruRig::fan_end`]: the 6203, its housing, noise and
//! load) the same way; its measured channel is `FE`.
//!
//! The code, in its dependency order (each module uses only the ones before it):
//!
//! * `param`: one numeric parameter ([`Param`]) and its serde form;
//! * `grammar`: the spec file's tables ([`Spec`], [`SignalSpec`], [`Group`]) and names
//!   ([`Channel`], [`Dtype`]), with serde;
//! * `axes`: the grid axes of a group in their fixed order, and the grid's size;
//! * `validate`: parsing and the checks, each error naming `group[i].field`;
//! * `draw`: the values of record `id`, from its grid point and its seed ([`Record`],
//!   [`SensorSettings`]);
//! * `run`: a drawn record as a run: its [`bearing_rig::CwruRig`] or
//!   [`bearing_simulation::Scenario`], and its simulated channels.

mod axes;
mod draw;
mod grammar;
mod param;
mod run;
mod validate;

pub use axes::dynamics_fields;
pub use draw::{Record, SensorSettings};
pub use grammar::{Channel, Dtype, Group, SignalSpec, Spec};
pub use param::Param;
