//! Parameter sweeps: many runs of one scenario (or optimal-control problem), each with values
//! drawn or taken from a grid, kept as one table row per run.
//!
//! A sweep flows through five stages, each a module:
//!
//! - [`read`]: a sweep file (TOML) in, a checked [`read::Sweep`] out, or a diagnostic naming
//!   file, line and column; the file it varies is held by [`base`], which sets values at dotted
//!   paths of its TOML and reads it back with the scenario's (or problem's) own reader;
//! - [`plan`]: a sweep and a run's index in, the run's values out; and the parts (shards) of a
//!   sweep for a cluster;
//! - [`run`]: the runs of a part in, their rows out, on all cores;
//! - [`record`]: a run's summary in, its row out, with columns that every run shares;
//! - [`report`]: the table in, CSV, statistics, JSON and markdown out.

pub mod base;
pub mod plan;
pub mod read;
pub mod record;
pub mod report;
pub mod run;
