//! The paper's evaluation (section 4) as a batch experiment: the N × ρ sweep, its summaries, the heatmaps of
//! Figures 12 and 13, Table 2, the claims, and the single-case figures of section 4.2.
//!
//! * [`grid`]: what a sweep is — the configuration ([`Config`]), the grid ([`Sweep`]), the trial seeds
//!   ([`trial_seed`]), the jobs in grid order and the deterministic shards ([`Shard`]).
//! * [`record`]: one CSV row per run ([`RunRow`]), its resume key ([`RunKey`]), reading and appending CSV files.
//! * [`runner`]: running one job ([`run_job`]) and a whole sweep in parallel ([`run_sweep`]), appending the rows
//!   cell by cell in grid order and flushing after each cell.
//! * [`summary`]: per-cell statistics ([`CellSummary`]), Table 2 ([`table2`]) and the claims ([`claims`]).
//! * [`plot`]: SVG figures with plotters (heatmaps, the paper-layout panels, the single-case figures).
//! * [`single`]: the single-case data of section 4.2 ([`SingleCase`]).
//!
//! # The protocol (the defaults)
//! N ∈ {10, 20, 30, 40, 50} × ρ ∈ {6, 8, 10, 12, 14} × 10⁻⁴, methods FAT and the proposed method with the RLS
//! operators Reverse, Exchange and Jump, 100 trials per cell, T = 10 000, 10 000 RLS iterations, the literal
//! model (`paper`). Trial `t` of cell (N, ρ) uses the seed [`trial_seed`]`(base, N, ρ, t)` =
//! `derive_seed(base, [N, ρ.to_bits(), t])` for **every** method: the settled flock depends on the seed alone, so
//! all methods of a trial start from the identical flock (and all RLS operators from the identical random π).
//!
//! # Determinism, resume and shards
//! A run is a pure function of its [`RunKey`]. [`run_sweep`] writes the rows of a cell only once the whole cell
//! (its pending jobs) is done, in grid order (cells by N then ρ; inside a cell by trial then method), and
//! flushes after each cell; jobs are handed to the threads in grid order, so cells finish roughly in order and
//! an interruption loses at most the cells in flight. Resuming skips the rows already present (exact key
//! matches only), so an interrupted sweep that is resumed produces a file **byte-identical** to an uninterrupted
//! one (a kill in the middle of writing a row leaves a partial last line, which [`record::repair_tail`] removes
//! before appending). A shard `i/n` keeps the trials whose seed is `≡ i − 1 (mod n)`; the shards' files
//! concatenate (repeated header lines are skipped by the reader) into the same rows as a whole run, equal to it
//! after [`record::sort_canonical`].

pub mod grid;
pub mod plot;
pub mod record;
pub mod runner;
pub mod single;
pub mod summary;

pub use grid::{trial_seed, Cell, Config, Job, Shard, Sweep, SweepMethod};
pub use record::{RunKey, RunRow};
pub use runner::{pending_jobs, run_job, run_sweep, Event, SweepStats};
pub use single::SingleCase;
pub use summary::{claims, summarize, table2, CellSummary};

/// Everything that can go wrong in an experiment.
#[derive(Debug, thiserror::Error)]
pub enum ExperimentError {
    /// The model refused a run (invalid parameters, a solver limit).
    #[error(transparent)]
    Model(#[from] crate::Error),
    /// An input (a list, a CSV file) is malformed.
    #[error("{0}")]
    Input(String),
    /// Reading or writing a file failed.
    #[error("{0}")]
    Io(String),
    /// Drawing a figure failed.
    #[error("plot: {0}")]
    Plot(String),
}

/// The result type of the experiment module.
pub type Result<T, E = ExperimentError> = std::result::Result<T, E>;
