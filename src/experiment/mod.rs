//! The paper's evaluation (section 4) as a batch experiment: the N × ρ sweep, its summaries, the heatmaps of
//! Figures 12 and 13, Table 2, the claims, and the single-case figures of section 4.2.
//!
//! * [`grid`]: what a sweep is — the configuration ([`Config`]), the methods ([`SweepMethod`]), the grid
//!   ([`Sweep`]), the trial seeds ([`trial_seed`]), the jobs in grid order and the deterministic shards
//!   ([`Shard`]); [`method`]: the methods by name.
//! * [`settings`]: the grammar of a sweep's settings, text under the CLI's flag names to a validated [`Sweep`]
//!   and back to flags ([`Settings`]), shared by the CLI and the page.
//! * [`record`]: one CSV row per run ([`RunRow`]), its resume key ([`RunKey`]), writing and reading the runs CSV;
//!   [`identity`]: who wrote a row ([`Producer`]: the crate version and [`ConfigHash`], the hash of the
//!   configuration's [`identity::Settings`]).
//! * [`merge`](mod@merge): the shards of one sweep back into the single-machine file, refusing anything that is
//!   not one complete sweep ([`merge()`]).
//! * [`runner`]: running one job ([`run_job`]), the jobs still to run, and putting finished rows back in grid
//!   order ([`GridOrder`]); `parallel` (native, feature `parallel`): a whole sweep on the rayon pool ([`run_sweep`]), appending the
//!   rows cell by cell in grid order and flushing after each cell.
//! * [`log`]: the finished runs of one sweep collected in any order ([`SweepLog`]: a page's workers, rows kept
//!   from an interrupted session), checked against the sweep's jobs, written as the CLI writes them.
//! * [`heatmap`]: the report's heatmaps as data ([`Heatmap`], [`Metric`]): values, texts, plotters' viridis and
//!   the colour scale, shared by the SVG figures and the page.
//! * [`summary`]: per-cell statistics ([`CellSummary`], [`Summary`]) and the grid's axes ([`Axes`]), derived once
//!   for the claims and the figures; [`stats`]: the means they use.
//! * [`paired`]: two methods compared trial by trial on the same flocks (the re-planning method against the
//!   proposed method and FAT), with the counts behind every number.
//! * [`mod@table2`]: Table 2 recomputed; [`mod@claims`]: the paper's claims measured, with the runs behind each number;
//!   [`markdown`]: every Markdown text (claims, verdicts, Table 2, a report's index, the single case).
//! * [`single`]: the single-case data of section 4.2 ([`SingleCase`]).
//! * [`team`]: a sweep over several dogs (issue 25) in its report: the lines (FAT per target rule, the other
//!   methods), their values against M, `dogs_summary.csv` and the Markdown tables.
//! * `plot` and `report` (native, feature `plot`): SVG figures with plotters, and the files of `sheepdog report` and
//!   `sheepdog figures`.
//!
//! Everything but `parallel`, `plot`, `report` and the file functions of [`record`] compiles for `wasm32`, so a
//! page can run a sweep's jobs in Web Workers and offer the CSV `sheepdog sweep` writes, byte for byte.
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
//! after [`record::sort_canonical`]; [`merge()`] checks they are one complete sweep and puts them in the
//! single-machine order. A resume refuses a file of another producer or configuration.

pub mod claims;
pub mod grid;
pub mod heatmap;
pub mod identity;
pub mod log;
pub mod markdown;
pub mod merge;
pub mod method;
pub mod paired;
#[cfg(all(feature = "parallel", not(target_arch = "wasm32")))]
mod parallel;
#[cfg(all(feature = "plot", not(target_arch = "wasm32")))]
pub mod plot;
pub mod record;
#[cfg(all(feature = "plot", not(target_arch = "wasm32")))]
pub mod report;
pub mod runner;
pub mod settings;
pub mod single;
pub mod stats;
pub mod summary;
pub mod table2;
pub mod team;

pub use claims::{claims, Claims, Verdict};
pub use grid::{trial_seed, Cell, Config, Job, Shard, Sweep, SweepMethod};
pub use heatmap::{Heatmap, Metric};
pub use identity::{ConfigHash, Producer, VERSION};
pub use log::SweepLog;
pub use merge::merge;
#[cfg(all(feature = "parallel", not(target_arch = "wasm32")))]
pub use parallel::{run_sweep, Event, SweepStats};
pub use record::{RunKey, RunRow};
pub use runner::{pending_jobs, run_job, GridOrder};
pub use settings::{Key, Settings, Spelling};
pub use single::SingleCase;
pub use summary::{summarize, Axes, CellSummary, Summary};
pub use table2::table2;

/// Everything that can go wrong in an experiment.
#[derive(Debug, thiserror::Error)]
pub enum ExperimentError {
    /// The model refused a run (invalid parameters, a solver limit).
    #[error(transparent)]
    Model(#[from] crate::Error),
    /// An input (a list, a CSV file) is malformed.
    #[error("{0}")]
    Input(String),
    /// A setting of a sweep is refused (a repeated or empty list, zero trials): `field` names it as
    /// [`crate::Error::field`] does (`n`, `density`, `method`, `trials`, `iterations`), `reason` says what is
    /// wrong with it as a stable code (`empty`, `twice`, `zero`, `mismatch`, `no_trigger`) that bindings word
    /// in their own language, and `value` is the refused entry, if one is.
    #[error("{message}")]
    Setting {
        /// The setting at fault.
        field: &'static str,
        /// What is wrong, as a stable code.
        reason: &'static str,
        /// The refused entry (a repeated N, ρ or method), if one is.
        value: Option<String>,
        /// What is wrong, in words.
        message: String,
    },
    /// Reading or writing a file failed.
    #[error("{0}")]
    Io(String),
    /// Drawing a figure failed.
    #[error("plot: {0}")]
    Plot(String),
}

impl ExperimentError {
    /// The setting at fault, if a single one is (a stable code for bindings: [`crate::Error::field`] for a
    /// model error, the field of a [`ExperimentError::Setting`]); `None` for files and figures.
    #[must_use]
    pub fn field(&self) -> Option<&'static str> {
        match self {
            ExperimentError::Model(e) => e.field(),
            ExperimentError::Setting { field, .. } => Some(field),
            ExperimentError::Input(_) | ExperimentError::Io(_) | ExperimentError::Plot(_) => None,
        }
    }
}

/// The result type of the experiment module.
pub type Result<T, E = ExperimentError> = std::result::Result<T, E>;
