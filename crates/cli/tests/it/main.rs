//! The integration tests of `cli`, one binary (one link of the crate and its dependencies
//! instead of one per file): each module is one file of tests.

mod attractor_tiles;
mod attractors;
mod bifurcation;
mod cli;
mod common;
mod corpus;
mod corpus_runs;
mod faults;
mod invariants;
mod model_files;
mod option_values;
mod plots;
mod ride;
mod rqa_confidence;
mod rqa_inputs;
mod rqa_modes;
mod rqa_neighbours;
mod rqa_network;
mod rqa_parts;
mod rqa_surrogates;
mod rqa_thresholds;
mod shell;
mod slurm;
mod sweep;
