//! `roadchaos._roadchaos`, the compiled half of the Python package `roadchaos` (the other half,
//! `python/roadchaos/`, adds the `pandas` conversions and the `melnikov` namespace). Glue
//! only: every number comes from the library crates.
//!
//! - [`analysis`] holds `rqa`, `cross_rqa`, `joint_rqa`, `windowed_rqa`, `recurrence_rates`,
//!   `epsilon_for_recurrence_rate`, `recurrence_matrix`;
//! - [`thresholds`] holds `rqa_thresholds` (every measure at many ε in one sweep),
//!   [`neighbours`] `fan_rqa` and `adaptive_rqa` (thresholds by neighbours);
//! - [`parts`] holds `rqa_part` and `merge_rqa_parts` (split runs);
//! - [`significance`] holds `surrogate_test`, [`embedding`] `embedding`, [`network`]
//!   `recurrence_network`, [`invariants`] `invariants`;
//! - [`experiments`] holds `simulate`, `sweep`, `basin`, `melnikov_critical`;
//! - [`attractors`] holds `attractor_basin` and `fractions_along`, [`sampled`] `sampled_basin`;
//! - [`bifurcation`] holds `continuation`, [`curves`] `bifurcation_curve`, [`diagram`]
//!   `bifurcation_diagram`;
//! - [`roads`] holds `ride` and `escape_map`.
//! - [`tables`]: the command line's tables as dicts of columns.
//! - [`model`]: `model=` and the macros over the models' sizes; [`errors`]: the exceptions (`roadchaos.errors`) raised by name; [`input`]: NumPy arrays to the engine's points; [`options`]: keyword options, checked by
//!   name; [`run`]: long calls without the GIL, interrupted by Ctrl-C, on `threads` threads.

mod analysis;
mod attractors;
mod bifurcation;
mod curves;
mod diagram;
mod embedding;
mod errors;
mod experiments;
mod input;
mod invariants;
mod model;
mod neighbours;
mod network;
mod options;
mod parts;
mod roads;
mod run;
mod sampled;
mod significance;
mod tables;
mod thresholds;

use pyo3::prelude::*;

/// The compiled module.
#[pymodule]
fn _roadchaos(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(analysis::rqa, m)?)?;
    m.add_function(wrap_pyfunction!(analysis::cross_rqa, m)?)?;
    m.add_function(wrap_pyfunction!(analysis::joint_rqa, m)?)?;
    m.add_function(wrap_pyfunction!(analysis::windowed_rqa, m)?)?;
    m.add_function(wrap_pyfunction!(thresholds::rqa_thresholds, m)?)?;
    m.add_function(wrap_pyfunction!(neighbours::fan_rqa, m)?)?;
    m.add_function(wrap_pyfunction!(neighbours::adaptive_rqa, m)?)?;
    m.add_function(wrap_pyfunction!(analysis::recurrence_rates, m)?)?;
    m.add_function(wrap_pyfunction!(analysis::epsilon_for_recurrence_rate, m)?)?;
    m.add_function(wrap_pyfunction!(analysis::recurrence_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(parts::rqa_part, m)?)?;
    m.add_function(wrap_pyfunction!(parts::merge_rqa_parts, m)?)?;
    m.add_function(wrap_pyfunction!(significance::surrogate_test, m)?)?;
    m.add_function(wrap_pyfunction!(embedding::embedding, m)?)?;
    m.add_function(wrap_pyfunction!(network::recurrence_network, m)?)?;
    m.add_function(wrap_pyfunction!(invariants::invariants, m)?)?;
    m.add_function(wrap_pyfunction!(experiments::simulate_py, m)?)?;
    m.add_function(wrap_pyfunction!(experiments::sweep, m)?)?;
    m.add_function(wrap_pyfunction!(experiments::basin, m)?)?;
    m.add_function(wrap_pyfunction!(attractors::attractor_basin, m)?)?;
    m.add_function(wrap_pyfunction!(attractors::fractions_along, m)?)?;
    m.add_function(wrap_pyfunction!(sampled::sampled_basin, m)?)?;
    m.add_function(wrap_pyfunction!(experiments::melnikov_critical, m)?)?;
    m.add_function(wrap_pyfunction!(bifurcation::continuation, m)?)?;
    m.add_function(wrap_pyfunction!(diagram::bifurcation_diagram, m)?)?;
    m.add_function(wrap_pyfunction!(curves::bifurcation_curve, m)?)?;
    m.add_function(wrap_pyfunction!(roads::ride, m)?)?;
    m.add_function(wrap_pyfunction!(roads::escape_map, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
