//! One CSV row per run, its resume key, and reading and appending the runs file.
//!
//! Everything but the file functions ([`read_rows`], [`read_located`], [`repair_tail`], [`open_append`], native
//! only) compiles for `wasm32`: a page that runs a sweep writes its rows with [`to_csv_string`] / [`write_rows`]
//! and gets the bytes `sheepdog sweep` writes, and reads a runs file from a string with [`read_rows_from`].
//!
//! # The runs CSV
//! A header line, then one row per run, columns in this order ([`HEADER`]):
//!
//! | column | meaning |
//! |---|---|
//! | `model` | the model reading: a preset ([`crate::params::ModelPreset`]: `paper`, `raw`, `capped`, `raw-capped`, `lab`, `lab-dog`), or any options as [`crate::params::ModelOptions::name`] writes them (`lab+range=20`, `paper+floor=3`) |
//! | `switch` | the proposed method's switch rule ([`crate::guidance::SwitchRule`]: `all-joined`, `pseudocode`; recorded for FAT too) |
//! | `nearest` | the proposed method's nearest-sheep scope ([`crate::guidance::NearestScope`]: `gathered`, `all`; recorded for FAT too) |
//! | `max_steps` | T, the censoring time |
//! | `iterations` | RLS iterations of the sweep (recorded for every method; only the RLS operators use it) |
//! | `base_seed` | the sweep's base seed |
//! | `dog_start_mode` | where the dog starts ([`crate::params::DogStart`]: `fixed`, Table 1's x_d\[0\]; `random`, drawn per seed) |
//! | `replan_every` | K of the re-planning method ([`crate::guidance::ReplanOptions`]; empty: off; recorded for every method, only `replan-*` use it) |
//! | `replan_drift` | D of the re-planning method (empty: off; recorded for every method) |
//! | `replan_from` | where a re-planned path starts ([`crate::guidance::ReplanFrom`]: `dog`, `destination`; recorded for every method) |
//! | `n`, `rho` | the cell: N and ρ |
//! | `method` | the method ([`SweepMethod`]: `fat`, `reverse`, `exchange`, `jump`, `two-opt`, `exact`, and `replan-` + each solver) |
//! | `trial` | the trial index in the cell, 0-based |
//! | `seed` | the trial seed, `derive_seed(base_seed, [n, rho.to_bits(), trial])` |
//! | `success` | `true` if every sheep reached the goal disk within T |
//! | `k_end` | k_end on success; the number of steps taken (= T) when censored |
//! | `distance` | J (eq. 9) over those steps |
//! | `route_cost` | W(π_opt) of the planned route (empty for FAT) |
//! | `initial_route_cost` | W(π_ini) of the random initial route (empty for FAT) |
//! | `version` | the producer: the crate version that ran it ([`VERSION`], e.g. `0.1.0`) |
//! | `config_hash` | the producer: the hash of every setting the run depends on besides its cell and trial (below), 16 lowercase hex digits |
//!
//! Names are the options' [`Choice`] names, written and read through the one list of each option (a name that is
//! not one of them is refused, naming the line and the column). Floats are written with Rust's `Display` for
//! `f64` (the shortest string that reads back to the same bits), so a file round-trips exactly. The resume key
//! ([`RunKey`]) is every column up to and including `seed`. The producer columns come last, so every column
//! before them keeps the place it had before they were added.
//!
//! # The producer identity: `version` and `config_hash`
//! A run is a pure function of its cell, its trial and its sweep's settings, under one version of the code.
//! The configuration columns name what a user chooses, not what the code fixes (Table 1's gains and radii, the
//! settling steps, the model reading's options, a solver's default budget), and nothing names the code; so
//! every row carries both ([`Producer`]):
//!
//! * **`version`** is `CARGO_PKG_VERSION` ([`VERSION`]). A change of the code that changes a result (a number in
//!   any row) must bump it, unless the change is one of the settings below and so changes `config_hash`
//!   instead. The tests hold this: `tests/pinned.rs` keeps, per version and hash, a digest of the results of a
//!   probe sweep over every method and fails when those results change under the same version and hash; and
//!   the committed `www/figures/*/runs.csv` must carry this code's version and hash.
//! * **`config_hash`** is [`ConfigHash`]: **FNV-1a 64** ([`fnv1a64`]; offset basis `0xcbf29ce484222325`, prime
//!   `0x100000001b3`, over bytes) of `serde_json::to_string` of [`Settings`]`::of(config)` ([`Config::hash`]),
//!   written as 16 lowercase hex digits. `serde_json` writes a struct's fields in declaration order without
//!   whitespace, floats in their shortest round-trip form and integers exactly, on every target, so the hash is
//!   the same natively and in wasm32 (a browser test asserts the pinned value). [`Settings`] holds
//!   1. `config`: the whole [`Config`] (`model`, `options` {`switch`, `nearest`}, `max_steps`, `iterations`,
//!      `base_seed`, and `dog_start` and `replan` where they are set: below);
//!   2. `params`: the resolved [`crate::params::Params`] every run starts from ([`Config::params`]: all gains,
//!      radii, goal, dog start, T, settling steps and the model reading's `ModelOptions`), with `n` and
//!      `density` set to 0: they are the row's cell and stand in its own columns;
//!   3. `methods`: the [`crate::guidance::Method`] each method of [`SweepMethod::ALL`] gets under the
//!      configuration ([`Config::method`]): every solver with its budget (RLS iterations, two-opt restarts)
//!      and the proposed method's options; the `replan-*` methods (with their triggers) only where the
//!      configuration re-plans; never `strombom`, which a sweep runs with its default parameters only (the
//!      code's, so covered by `version`), so that no configuration's hash changed when it was added.
//!
//!   All three are derived from the configuration by the code that runs it and serialised, so a setting added
//!   later (a field of `Config`, `Params`, `ModelOptions`, a solver or a method, or a method added to
//!   `SweepMethod::ALL`) joins the hash without a change here. **An option added later is serialised only where
//!   it is set** (`skip_serializing_if` at its default, the paper's value): the model options of the public
//!   program (`distance_floor`, `alignment_sign`, `flight_range`, `dog_offset`,
//!   `dog_repulsion_range`), the dog's start (`dog_start` of `Config`,
//!   `dog_start_mode` of `Params`, omitted when `fixed`) and the re-planning settings (`replan`, omitted when
//!   [`ReplanOptions::NEVER`], and with it the `replan-*` methods). So every configuration that existed before
//!   an option keeps its hash, and its committed rows stay valid; a configuration that sets the option hashes
//!   it. A new configuration column is still written in every row (`fixed`, empty triggers, `dog` for a sweep
//!   without them). `Config::default()`'s hash is pinned in `tests/common/pinned.rs` (checked natively and in
//!   the browser), so an accidental change of the serialisation shows.
//!
//!   **Not hashed: the grid** (the N, ρ and method lists and the number of trials). It is the sweep's extent,
//!   not a setting of its runs: a run's row is the same bytes whatever grid it ran in, which is what lets a
//!   sweep be resumed with more trials or another N, shards be merged, and the single-machine file equal the
//!   merged shards byte for byte; the row's cell, method and trial are in its own columns. `sheepdog merge`
//!   checks the extent against the sweep's flags instead ([`super::merge`]).
//!
//! `sheepdog sweep` refuses to resume a file holding rows of another producer or configuration, `sheepdog
//! merge` refuses shards that disagree on either, and `sheepdog report` refuses to mix them, naming the settings
//! that differ ([`super::identity::differences`]). A file written before the producer columns existed (its header
//! ends at `initial_route_cost`) is refused by name: its producer cannot be known.
//!
//! [`VERSION`]: super::identity::VERSION
//! [`Settings`]: super::identity::Settings
//! [`fnv1a64`]: super::identity::fnv1a64
//! [`Config::hash`]: super::grid::Config::hash

use std::collections::HashSet;
use std::io::{Read, Write};

use super::grid::{trigger_text, Config, Job, SweepMethod};
use super::identity::{ConfigHash, Producer};
use super::{ExperimentError, Result};
use crate::choice::{self, Choice};
use crate::guidance::{ProposedOptions, ReplanOptions};
use crate::params::ModelOptions;
use crate::route::Plan;
use crate::world::RunSummary;

/// The number of configuration columns: the first of [`HEADER`], up to `replan_from`.
pub const CONFIG_COLUMNS: usize = 10;

/// The column names of the runs CSV, in order.
///
/// A new configuration column (a setting of [`Config`]) is added in three places: here, in [`config_fields`]
/// (which writes it, and through which [`super::identity::differences`] names it) and in [`RunRow::parse`]. The
/// hash needs no change: `config_hash` serialises the [`Config`] ([`super::identity::Settings`]); a setting at
/// its default is left out of it (`skip_serializing_if`) so that existing configurations keep their hash.
pub const HEADER: [&str; 22] = [
    "model",
    "switch",
    "nearest",
    "max_steps",
    "iterations",
    "base_seed",
    "dog_start_mode",
    "replan_every",
    "replan_drift",
    "replan_from",
    "n",
    "rho",
    "method",
    "trial",
    "seed",
    "success",
    "k_end",
    "distance",
    "route_cost",
    "initial_route_cost",
    "version",
    "config_hash",
];

/// The header of runs files written before the producer columns (`version`, `config_hash`) existed: refused by
/// name, since their producer cannot be known. A past format, spelt out (not derived from [`HEADER`]), so that it
/// stays recognised when columns are added.
const HEADER_WITHOUT_PRODUCER: &str =
    "model,switch,nearest,max_steps,iterations,base_seed,n,rho,method,trial,seed,success,k_end,distance,route_cost,initial_route_cost";

/// The header of runs files written with the producer columns but before the dog's start and the re-planning
/// settings were recorded (version 0.1.0 without `dog_start_mode` … `replan_from`): refused by name, with how to
/// bring it up to date. Their rows are runs with the fixed start and no re-planning (those settings are not
/// hashed at their defaults, so the `config_hash` is the same), but a file has one header: a sweep resumed into
/// it would append rows of another width. A past format, spelt out.
const HEADER_WITHOUT_REPLAN: &str =
    "model,switch,nearest,max_steps,iterations,base_seed,n,rho,method,trial,seed,success,k_end,distance,route_cost,initial_route_cost,version,config_hash";

/// What identifies a run: the configuration, the cell, the method, the trial and its seed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct RunKey {
    /// The configuration columns.
    pub config: Config,
    /// N.
    pub n: usize,
    /// ρ, as its bit pattern.
    pub rho_bits: u64,
    /// The method (with the configuration's RLS iterations).
    pub method: SweepMethod,
    /// The trial index.
    pub trial: u32,
    /// The trial seed.
    pub seed: u64,
}

impl RunKey {
    /// The key of `job` under `config`.
    #[must_use]
    pub fn of(config: &Config, job: &Job) -> Self {
        Self {
            config: *config,
            n: job.cell.n,
            rho_bits: job.cell.rho.to_bits(),
            method: job.method,
            trial: job.trial,
            seed: job.seed,
        }
    }
}

/// One run: one row of the runs CSV (see the module documentation for the columns).
#[derive(Debug, Clone, PartialEq)]
pub struct RunRow {
    /// The configuration columns.
    pub config: Config,
    /// N.
    pub n: usize,
    /// ρ.
    pub rho: f64,
    /// The method (an RLS solver has the configuration's iterations).
    pub method: SweepMethod,
    /// The trial index in the cell.
    pub trial: u32,
    /// The trial seed.
    pub seed: u64,
    /// Whether the run succeeded within T.
    pub success: bool,
    /// k_end on success, the steps taken (T) when censored.
    pub k_end: u32,
    /// J.
    pub distance: f64,
    /// W(π_opt) (proposed only).
    pub route_cost: Option<f64>,
    /// W(π_ini) (proposed only).
    pub initial_route_cost: Option<f64>,
    /// Who ran it: the crate version and the configuration's hash.
    pub producer: Producer,
}

impl RunRow {
    /// The row of a finished run of `job`, by this code ([`Producer::of`] `config`).
    #[must_use]
    pub fn from_run(config: &Config, job: &Job, summary: &RunSummary, plan: Option<&Plan>) -> Self {
        Self {
            config: *config,
            n: job.cell.n,
            rho: job.cell.rho,
            method: job.method,
            trial: job.trial,
            seed: job.seed,
            success: summary.success,
            k_end: summary.steps,
            distance: summary.distance,
            route_cost: plan.map(|p| p.cost),
            initial_route_cost: plan.map(|p| p.initial_cost),
            producer: Producer::of(config),
        }
    }

    /// The row's resume key.
    #[must_use]
    pub fn key(&self) -> RunKey {
        RunKey {
            config: self.config,
            n: self.n,
            rho_bits: self.rho.to_bits(),
            method: self.method,
            trial: self.trial,
            seed: self.seed,
        }
    }

    /// The row's fields as strings, in [`HEADER`] order: choices by their [`Choice`] names, numbers with
    /// `Display`, missing costs empty.
    #[must_use]
    pub fn fields(&self) -> [String; HEADER.len()] {
        let opt = |v: Option<f64>| v.map_or_else(String::new, |x| x.to_string());
        let [model, switch, nearest, max_steps, iterations, base_seed, dog_start, every, drift, from] =
            config_fields(&self.config);
        [
            model,
            switch,
            nearest,
            max_steps,
            iterations,
            base_seed,
            dog_start,
            every,
            drift,
            from,
            self.n.to_string(),
            self.rho.to_string(),
            self.method.name().to_string(),
            self.trial.to_string(),
            self.seed.to_string(),
            self.success.to_string(),
            self.k_end.to_string(),
            self.distance.to_string(),
            opt(self.route_cost),
            opt(self.initial_route_cost),
            self.producer.version.clone(),
            self.producer.config_hash.to_string(),
        ]
    }

    /// Parses a record (in [`HEADER`] order); `at` names the place (file and line) for errors.
    ///
    /// # Errors
    /// [`ExperimentError::Input`] naming the place and the column of the first malformed field: a wrong
    /// number of fields, a number that does not parse, or a name that is not one of its column's choices.
    pub fn parse(record: &csv::StringRecord, at: &str) -> Result<Self> {
        if record.len() != HEADER.len() {
            return Err(ExperimentError::Input(format!(
                "{at}: {} fields, expected {} ({})",
                record.len(),
                HEADER.len(),
                HEADER.join(",")
            )));
        }
        let field = Field { record, at };
        let config = Config {
            model: field.model(0)?,
            options: ProposedOptions {
                switch: field.choice(1)?,
                nearest: field.choice(2)?,
                ..ProposedOptions::default()
            },
            max_steps: field.number(3)?,
            iterations: field.number(4)?,
            base_seed: field.number(5)?,
            dog_start: field.choice(6)?,
            replan: ReplanOptions {
                every: field.optional(7)?,
                drift: field.optional(8)?,
                from: field.choice(9)?,
            },
        };
        if let Err(e) = config.replan.validate(config.max_steps) {
            let column = if e.field() == Some("replan_every") {
                7
            } else {
                8
            };
            return Err(field.invalid(column, e));
        }
        Ok(Self {
            config,
            n: field.number(10)?,
            rho: field.number(11)?,
            method: field
                .choice::<SweepMethod>(12)?
                .with_iterations(config.iterations),
            trial: field.number(13)?,
            seed: field.number(14)?,
            success: field.number(15)?,
            k_end: field.number(16)?,
            distance: field.number(17)?,
            route_cost: field.optional(18)?,
            initial_route_cost: field.optional(19)?,
            producer: Producer {
                version: field.version(20)?,
                config_hash: field.parsed::<ConfigHash>(21)?,
            },
        })
    }
}

/// The configuration columns of a row (the first [`CONFIG_COLUMNS`] of [`HEADER`]), as strings (an off
/// trigger is empty).
#[must_use]
pub fn config_fields(c: &Config) -> [String; CONFIG_COLUMNS] {
    [
        c.model.name(),
        c.options.switch.name().to_string(),
        c.options.nearest.name().to_string(),
        c.max_steps.to_string(),
        c.iterations.to_string(),
        c.base_seed.to_string(),
        c.dog_start.name().to_string(),
        trigger_text(c.replan.every, ""),
        trigger_text(c.replan.drift, ""),
        c.replan.from.name().to_string(),
    ]
}

/// One record being parsed, for errors that name the place and the column.
struct Field<'a> {
    record: &'a csv::StringRecord,
    at: &'a str,
}

impl Field<'_> {
    fn invalid(&self, column: usize, why: impl std::fmt::Display) -> ExperimentError {
        ExperimentError::Input(format!("{}: column {}: {why}", self.at, HEADER[column]))
    }

    fn number<T: std::str::FromStr>(&self, column: usize) -> Result<T> {
        let s = &self.record[column];
        s.parse()
            .map_err(|_| self.invalid(column, format_args!("invalid value {s:?}")))
    }

    fn optional<T: std::str::FromStr>(&self, column: usize) -> Result<Option<T>> {
        if self.record[column].is_empty() {
            Ok(None)
        } else {
            self.number(column).map(Some)
        }
    }

    fn model(&self, column: usize) -> Result<ModelOptions> {
        ModelOptions::from_name(&self.record[column]).map_err(|e| self.invalid(column, e))
    }

    fn choice<T: Choice>(&self, column: usize) -> Result<T> {
        choice::parse(&self.record[column]).map_err(|e| self.invalid(column, e))
    }

    fn parsed<T: std::str::FromStr<Err = String>>(&self, column: usize) -> Result<T> {
        self.record[column]
            .parse()
            .map_err(|e| self.invalid(column, e))
    }

    /// A version: non-empty, without spaces.
    fn version(&self, column: usize) -> Result<String> {
        let s = &self.record[column];
        if s.is_empty() || s.chars().any(char::is_whitespace) {
            return Err(self.invalid(column, format_args!("invalid version {s:?}")));
        }
        Ok(s.to_string())
    }
}

/// Sorts rows canonically: configuration, N, ρ, trial, then method (in [`SweepMethod::ALL`]). An uninterrupted
/// sweep over ascending lists with its methods in that order is written in exactly this order.
pub fn sort_canonical(rows: &mut [RunRow]) {
    rows.sort_by(|a, b| {
        a.config
            .cmp(&b.config)
            .then(a.n.cmp(&b.n))
            .then(a.rho.total_cmp(&b.rho))
            .then(a.trial.cmp(&b.trial))
            .then(a.method.index().cmp(&b.method.index()))
    });
}

/// Writes `rows` (no header) as CSV lines to `out`.
///
/// # Errors
/// [`ExperimentError::Io`] if writing fails.
pub fn write_rows<W: Write>(out: &mut W, rows: &[RunRow]) -> Result<()> {
    let mut w = csv::WriterBuilder::new()
        .has_headers(false)
        .from_writer(out);
    for r in rows {
        w.write_record(r.fields())
            .map_err(|e| ExperimentError::Io(format!("cannot write a row: {e}")))?;
    }
    w.flush()
        .map_err(|e| ExperimentError::Io(format!("cannot write a row: {e}")))
}

/// One row as its CSV line, with its newline: the bytes [`write_rows`] writes for it.
#[must_use]
pub fn to_line(row: &RunRow) -> String {
    let mut buf = Vec::new();
    write_rows(&mut buf, std::slice::from_ref(row)).expect("writing to memory cannot fail");
    String::from_utf8(buf).expect("the CSV is UTF-8")
}

/// Parses one CSV line of a runs file (no header; a trailing newline is allowed); `at` names the place in
/// errors.
///
/// # Errors
/// [`ExperimentError::Input`] naming `at` and the column if the line is not exactly one well-formed row.
pub fn parse_line(line: &str, at: &str) -> Result<RunRow> {
    let mut rdr = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .from_reader(line.as_bytes());
    let mut record = csv::StringRecord::new();
    let one = rdr
        .read_record(&mut record)
        .map_err(|e| ExperimentError::Input(format!("{at}: {e}")))?;
    if !one {
        return Err(ExperimentError::Input(format!("{at}: an empty line")));
    }
    let row = RunRow::parse(&record, at)?;
    let mut rest = csv::StringRecord::new();
    if rdr.read_record(&mut rest).unwrap_or(true) {
        return Err(ExperimentError::Input(format!("{at}: more than one line")));
    }
    Ok(row)
}

/// The header line of the runs CSV, with its newline.
#[must_use]
pub fn header_line() -> String {
    let mut s = HEADER.join(",");
    s.push('\n');
    s
}

/// A whole runs CSV (header and rows) as a string: the bytes `sheepdog sweep` writes for these rows.
#[must_use]
pub fn to_csv_string(rows: &[RunRow]) -> String {
    let mut buf = header_line().into_bytes();
    write_rows(&mut buf, rows).expect("writing to memory cannot fail");
    String::from_utf8(buf).expect("the CSV is UTF-8")
}

/// The text of a CSV writer over memory.
pub(crate) fn into_string(w: csv::Writer<Vec<u8>>) -> String {
    let bytes = w.into_inner().expect("flushing to memory cannot fail");
    String::from_utf8(bytes).expect("the CSV is UTF-8")
}

/// Reads the rows of a runs CSV from `reader`; `source` names it in errors. Lines equal to the header are
/// skipped wherever they occur, so concatenated files (`cat shard*.csv`) read as one.
///
/// # Errors
/// [`ExperimentError::Input`] if the first line is not the header (naming a file written before the producer
/// columns or before the dog-start and re-planning columns existed as such) or a row is malformed (naming the
/// line and the column).
pub fn read_rows_from<R: Read>(reader: R, source: &str) -> Result<Vec<RunRow>> {
    Ok(read_located_from(reader, source)?
        .into_iter()
        .map(|(_, row)| row)
        .collect())
}

/// As [`read_rows_from`], each row with its line number (1-based; the header is line 1).
///
/// # Errors
/// As [`read_rows_from`].
pub fn read_located_from<R: Read>(reader: R, source: &str) -> Result<Vec<(u64, RunRow)>> {
    let mut rdr = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .from_reader(reader);
    let mut rows = Vec::new();
    let mut saw_header = false;
    let mut record = csv::StringRecord::new();
    loop {
        let line = rdr.position().line();
        let at = format!("{source}:{line}");
        match rdr.read_record(&mut record) {
            Ok(true) => {}
            Ok(false) => break,
            Err(e) => return Err(ExperimentError::Input(format!("{at}: {e}"))),
        }
        if record.iter().eq(HEADER.iter().copied()) {
            saw_header = true;
            continue;
        }
        if record.iter().eq(HEADER_WITHOUT_REPLAN.split(',')) {
            return Err(ExperimentError::Input(format!(
                "{at}: a runs CSV without the configuration columns dog_start_mode, replan_every, replan_drift and \
                 replan_from (written by an older sheepdog): its runs are of the fixed dog start without \
                 re-planning, with the same config_hash; add the four columns (fixed,,,dog after base_seed) or run \
                 the sweep again"
            )));
        }
        // Before the producer columns: their first header, or this one without them.
        if record.iter().eq(HEADER_WITHOUT_PRODUCER.split(','))
            || record.iter().eq(HEADER[..HEADER.len() - 2].iter().copied())
        {
            return Err(ExperimentError::Input(format!(
                "{at}: a runs CSV without the producer columns version and config_hash (written by an older \
                 sheepdog): which code and settings produced its runs cannot be known; run the sweep again"
            )));
        }
        if !saw_header {
            return Err(ExperimentError::Input(format!(
                "{source}: not a runs CSV: the first line must be the header {}",
                HEADER.join(",")
            )));
        }
        rows.push((line, RunRow::parse(&record, &at)?));
    }
    Ok(rows)
}

/// The keys of `rows`.
#[must_use]
pub fn keys(rows: &[RunRow]) -> HashSet<RunKey> {
    rows.iter().map(RunRow::key).collect()
}

#[cfg(not(target_arch = "wasm32"))]
pub use files::{open_append, read_located, read_rows, repair_tail};

/// The runs file on disk (native only).
#[cfg(not(target_arch = "wasm32"))]
mod files {
    use std::fs::{File, OpenOptions};
    use std::io::{Read, Seek, SeekFrom, Write};
    use std::path::Path;

    use super::{header_line, read_located_from, read_rows_from, RunRow, HEADER};
    use crate::experiment::{ExperimentError, Result};

    fn open(path: &Path) -> Result<std::io::BufReader<File>> {
        File::open(path)
            .map(std::io::BufReader::new)
            .map_err(|e| ExperimentError::Io(format!("cannot read {}: {e}", path.display())))
    }

    /// Reads the rows of the runs CSV at `path` (see [`read_rows_from`]).
    ///
    /// # Errors
    /// [`ExperimentError::Io`] if the file cannot be opened; as [`read_rows_from`] otherwise.
    pub fn read_rows(path: &Path) -> Result<Vec<RunRow>> {
        read_rows_from(open(path)?, &path.display().to_string())
    }

    /// Reads the rows of the runs CSV at `path` with their line numbers (see [`read_located_from`]).
    ///
    /// # Errors
    /// As [`read_rows`].
    pub fn read_located(path: &Path) -> Result<Vec<(u64, RunRow)>> {
        read_located_from(open(path)?, &path.display().to_string())
    }

    /// Removes a partial last line (one without its newline, left by a kill in the middle of a write) from the file
    /// at `path`. Returns the number of bytes removed (0 if the file is absent, empty or ends in a newline).
    ///
    /// # Errors
    /// [`ExperimentError::Io`] if the file cannot be read or truncated.
    pub fn repair_tail(path: &Path) -> Result<u64> {
        let io = |e: std::io::Error| {
            ExperimentError::Io(format!("cannot repair {}: {e}", path.display()))
        };
        let mut file = match OpenOptions::new().read(true).write(true).open(path) {
            Ok(f) => f,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(0),
            Err(e) => return Err(io(e)),
        };
        let len = file.metadata().map_err(io)?.len();
        if len == 0 {
            return Ok(0);
        }
        // Scan backwards in blocks for the last newline.
        let mut end = len;
        let mut buf = vec![0u8; 64 * 1024];
        let mut keep = 0u64;
        while end > 0 {
            let start = end.saturating_sub(buf.len() as u64);
            let chunk = &mut buf[..(end - start) as usize];
            file.seek(SeekFrom::Start(start)).map_err(io)?;
            file.read_exact(chunk).map_err(io)?;
            if let Some(p) = chunk.iter().rposition(|&b| b == b'\n') {
                keep = start + p as u64 + 1;
                break;
            }
            end = start;
        }
        if keep == len {
            return Ok(0);
        }
        file.set_len(keep).map_err(io)?;
        Ok(len - keep)
    }

    /// Opens the runs CSV at `path` for appending, creating it with the header if it is absent or empty. An
    /// existing file must start with the header line.
    ///
    /// # Errors
    /// [`ExperimentError::Io`] if the file cannot be opened or written; [`ExperimentError::Input`] if an existing
    /// file does not start with the header.
    pub fn open_append(path: &Path) -> Result<File> {
        let io =
            |e: std::io::Error| ExperimentError::Io(format!("cannot open {}: {e}", path.display()));
        let mut file = OpenOptions::new()
            .create(true)
            .read(true)
            .append(true)
            .open(path)
            .map_err(io)?;
        let len = file.metadata().map_err(io)?.len();
        let header = header_line();
        if len == 0 {
            file.write_all(header.as_bytes()).map_err(io)?;
            file.flush().map_err(io)?;
        } else {
            let mut first = vec![0u8; header.len().min(len as usize)];
            file.seek(SeekFrom::Start(0)).map_err(io)?;
            file.read_exact(&mut first).map_err(io)?;
            if first != header.as_bytes() {
                return Err(ExperimentError::Input(format!(
                    "{} exists but is not a runs CSV of this version: its first line must be {}",
                    path.display(),
                    HEADER.join(",")
                )));
            }
        }
        Ok(file)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::route::{Operator, Solver};

    fn row() -> RunRow {
        RunRow {
            config: Config::default(),
            n: 20,
            rho: 0.0012,
            method: SweepMethod::Proposed(Solver::paper(Operator::Reverse)),
            trial: 3,
            seed: 12_345_678_901_234,
            success: true,
            k_end: 275,
            distance: 1_234.567_890_123_456_7,
            route_cost: Some(459.197),
            initial_route_cost: Some(1619.3436),
            producer: Producer::of(&Config::default()),
        }
    }

    #[test]
    fn rows_round_trip_exactly() {
        let mut r = row();
        r.distance = 0.1 + 0.2;
        let fat = RunRow {
            method: SweepMethod::Fat,
            route_cost: None,
            initial_route_cost: None,
            ..row()
        };
        let replanning = RunRow {
            config: Config {
                dog_start: crate::params::DogStart::Random,
                replan: ReplanOptions {
                    every: None,
                    drift: Some(12.5),
                    from: crate::guidance::ReplanFrom::Destination,
                },
                ..Config::default()
            },
            method: SweepMethod::Replan(Solver::paper(Operator::Jump)),
            ..row()
        };
        let text = to_csv_string(&[r.clone(), fat.clone(), replanning.clone()]);
        assert!(text.starts_with("model,switch,nearest,"));
        assert!(
            text.contains(",1,random,,12.5,destination,20,0.0012,replan-jump,"),
            "{text}"
        );
        assert!(text.contains(",1,fixed,,,dog,20,"), "{text}");
        assert!(text.contains(",0.0012,reverse,3,"));
        let hash = Config::default().hash();
        assert!(text.contains(&format!(
            ",1619.3436,{},{hash}\n",
            super::super::identity::VERSION
        )));
        assert!(text.contains(&format!(",,,{},{hash}\n", super::super::identity::VERSION)));
        let back = read_rows_from(text.as_bytes(), "mem").unwrap();
        assert_eq!(back, vec![r, fat, replanning]);
        assert_eq!(back[0].distance.to_bits(), (0.1f64 + 0.2).to_bits());
    }

    #[test]
    fn rls_rows_carry_the_recorded_iterations() {
        let text = to_csv_string(&[row()]).replace(",10000,1,fixed,", ",300,1,fixed,");
        let back = read_rows_from(text.as_bytes(), "mem").unwrap();
        assert_eq!(
            back[0].method,
            SweepMethod::Proposed(Solver::Rls {
                operator: Operator::Reverse,
                iterations: 300
            })
        );
        assert_eq!(back[0].method, back[0].method.with_iterations(300));
    }

    #[test]
    fn one_line_round_trips_and_anything_else_is_refused() {
        let r = row();
        let line = to_line(&r);
        assert!(line.ends_with('\n') && line.matches('\n').count() == 1);
        assert_eq!(
            to_csv_string(std::slice::from_ref(&r)),
            header_line() + &line
        );
        assert_eq!(parse_line(&line, "mem").unwrap(), r);
        assert_eq!(parse_line(line.trim_end(), "mem").unwrap(), r);
        let two = line.repeat(2);
        assert_eq!(
            parse_line(&two, "mem").unwrap_err().to_string(),
            "mem: more than one line"
        );
        assert!(parse_line("", "mem").is_err());
        assert!(parse_line(&header_line(), "mem").is_err());
        assert!(parse_line("paper,all-joined\n", "mem").is_err());
    }

    #[test]
    fn files_without_the_replan_columns_are_refused_by_name() {
        let new = to_csv_string(&[row()]);
        let old: String = new
            .lines()
            .map(|l| {
                let f: Vec<&str> = l.split(',').collect();
                [&f[..6], &f[10..]].concat().join(",") + "\n"
            })
            .collect();
        assert!(old.starts_with(HEADER_WITHOUT_REPLAN));
        let err = read_rows_from(old.as_bytes(), "old")
            .unwrap_err()
            .to_string();
        assert!(
            err.starts_with("old:1: a runs CSV without the configuration columns dog_start_mode"),
            "{err}"
        );
    }

    #[test]
    fn repeated_headers_are_skipped_and_bad_files_refused() {
        let one = to_csv_string(&[row()]);
        let both = format!("{one}{one}");
        assert_eq!(read_rows_from(both.as_bytes(), "mem").unwrap().len(), 2);
        assert!(read_rows_from("a,b\n1,2\n".as_bytes(), "mem").is_err());
        let bad = one.replace(",true,", ",yes,");
        let err = read_rows_from(bad.as_bytes(), "mem")
            .unwrap_err()
            .to_string();
        assert_eq!(err, "mem:2: column success: invalid value \"yes\"");
        let short = format!("{}paper,all-joined\n", header_line());
        assert!(read_rows_from(short.as_bytes(), "mem").is_err());
    }

    #[test]
    fn producer_columns_are_parsed_and_checked() {
        let mut lines: Vec<String> = to_csv_string(&[row()])
            .lines()
            .map(str::to_string)
            .collect();
        let with_last = |lines: &[String], version: &str, hash: &str| {
            let mut l = lines.to_vec();
            let mut fields: Vec<&str> = l[1].split(',').collect();
            let n = fields.len();
            fields[n - 2] = version;
            fields[n - 1] = hash;
            l[1] = fields.join(",");
            l.join("\n") + "\n"
        };
        let other = with_last(&lines, "9.8.7-rc.1", "00000000000000ff");
        let back = read_rows_from(other.as_bytes(), "mem").unwrap();
        assert_eq!(back[0].producer.version, "9.8.7-rc.1");
        assert_eq!(back[0].producer.config_hash, ConfigHash(255));
        assert_eq!(
            to_csv_string(&back),
            other,
            "another producer round-trips too"
        );
        let err = |text: String| {
            read_rows_from(text.as_bytes(), "mem")
                .unwrap_err()
                .to_string()
        };
        assert_eq!(
            err(with_last(&lines, "", "00000000000000ff")),
            "mem:2: column version: invalid version \"\""
        );
        assert!(err(with_last(&lines, "0.1.0", "ff")).starts_with(
            "mem:2: column config_hash: invalid config_hash \"ff\": expected 16 lowercase hex digits"
        ));
        // A file from before the producer columns: its header ends at initial_route_cost.
        lines[0] = super::HEADER_WITHOUT_PRODUCER.to_string();
        assert!(err(lines.join("\n"))
            .starts_with("mem:1: a runs CSV without the producer columns version and config_hash"));
    }

    #[test]
    fn rows_are_located_by_line() {
        let one = to_csv_string(&[row(), row()]);
        let text = format!("{one}{one}");
        let lines: Vec<u64> = read_located_from(text.as_bytes(), "mem")
            .unwrap()
            .into_iter()
            .map(|(line, _)| line)
            .collect();
        assert_eq!(lines, [2, 3, 5, 6], "the repeated header is line 4");
    }

    #[test]
    fn unknown_names_are_refused_with_the_line_and_the_column() {
        let two = to_csv_string(&[row(), row()]);
        let at_line_3 = |from: &str, to: &str| {
            let mut lines: Vec<String> = two.lines().map(str::to_string).collect();
            lines[2] = lines[2].replacen(from, to, 1);
            let text = lines.join("\n") + "\n";
            read_rows_from(text.as_bytes(), "runs.csv")
                .unwrap_err()
                .to_string()
        };
        assert_eq!(
            at_line_3("paper,", "literal,"),
            "runs.csv:3: column model: invalid model = literal: must be one of paper, raw, capped, raw-capped, lab, lab-dog"
        );
        assert_eq!(
            at_line_3(",reverse,", ",greedy,"),
            "runs.csv:3: column method: invalid method = greedy: must be one of fat, reverse, exchange, jump, \
             two-opt, exact, replan-reverse, replan-exchange, replan-jump, replan-two-opt, replan-exact, strombom"
        );
        assert!(at_line_3(",fixed,", ",roaming,")
            .starts_with("runs.csv:3: column dog_start_mode: invalid dog_start_mode = roaming"));
        assert!(at_line_3(",,dog,", ",,goal,")
            .starts_with("runs.csv:3: column replan_from: invalid replan_from = goal"));
        assert!(at_line_3(",fixed,,", ",fixed,0,")
            .starts_with("runs.csv:3: column replan_every: invalid replan_every = 0"));
        assert!(at_line_3(",fixed,,,", ",fixed,,-2,")
            .starts_with("runs.csv:3: column replan_drift: invalid replan_drift = -2"));
        assert!(at_line_3(",gathered,", ",some,")
            .starts_with("runs.csv:3: column nearest: invalid nearest = some"));
        assert!(at_line_3(",all-joined,", ",never,")
            .starts_with("runs.csv:3: column switch: invalid switch = never"));
    }
}
