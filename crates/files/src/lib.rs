//! The file formats of the roadchaos shells (`roadchaos` and `cargo xtask`), written once:
//!
//! - [`Outputs`]: every output of a run planned and checked before the work, staged, and made
//!   visible together ([`write_atomic`] for one file); links followed, FIFOs and devices
//!   written through.
//! - [`read_table`] and [`read_records`]: the one table reader (on the `csv` crate), which
//!   never guesses in silence and names the file's own line and column in every error;
//!   [`read_data`] also reads NumPy `.npy` arrays and gzip-compressed input.
//! - [`Csv`] and [`Cell`]: tables with typed cells in one fixed format, read back as
//!   [`Column`]s by the Python package.
//! - [`sweep_table`], [`basin_table`], [`simulation_table`]: one formatter per kind of row of
//!   the experiments of `roadchaos-escape`; [`branch_table`] and [`diagram_table`]: the
//!   branches and diagrams of `roadchaos-bifurcation`; [`NetworkResult`]: a recurrence
//!   network's measures and nodes; [`invariants_json`], [`divergence_table`] and
//!   [`correlation_table`]: the invariants of a series; [`rqa_part_bytes`] and
//!   [`read_rqa_part`]: the compact, sealed part files of a split RQA.
//! - [`plot`]: SVG plots sized for a slide (series, rasters of classes, the experiments' maps).
//! - [`write_json`]: the JSON sidecars; [`recurrence_png`]: recurrence plots; [`sha256_hex`]:
//!   the digests of manifests and tiles.
//!
//! Only the shells depend on this crate; the libraries do no I/O.
#![deny(missing_docs)]

mod attractor_tables;
mod csv;
mod data;
mod digest;
mod invariants_record;
mod json;
mod network_record;
mod output;
pub mod plot;
mod png;
mod read;
mod rqa_part;
mod tables;

pub use attractor_tables::{
    attractor_label_table, attractor_name, attractor_table, fractions_along_table,
    sampled_label_table, track_name, tracks_table,
};
pub use csv::{Cell, Column, Csv};
pub use data::read_data;
pub use digest::sha256_hex;
pub use invariants_record::{
    DIVERGENCE_COLUMNS, correlation_table, divergence_table, invariants_json,
};
pub use json::{json_text, write_json};
pub use network_record::NetworkResult;
pub use output::{OutputError, OutputId, Outputs, remove_staged_copies, write_atomic};
pub use png::recurrence_png;
pub use read::{
    Delimiter, ReadOptions, Record, Records, Table, TableError, read_records, read_table,
    read_written,
};
pub use rqa_part::{
    PartFileError, RQA_PART_FORMAT, read_rqa_part, read_rqa_part_header, rqa_part_bytes,
    rqa_part_memory,
};
pub use tables::{
    DRIVE_COLUMNS, ESCAPE_MAP_COLUMNS, ROAD_COLUMNS, SWEEP_COLUMNS, TAU_RECURRENCE_COLUMNS,
    basin_table, basin_table_memory, branch_table, diagram_table, diagram_table_memory,
    drive_table, escape_map_columns_doc, escape_map_row_statistics, escape_map_table, ride_summary,
    road_table, simulation_table, sweep_columns_doc, sweep_row_outcome, sweep_table,
    sweep_table_memory, tau_recurrence_table,
};
