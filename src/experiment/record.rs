//! One CSV row per run, its resume key, and reading and appending the runs file.
//!
//! Everything but the file functions ([`read_rows`], [`repair_tail`], [`open_append`], native only) compiles
//! for `wasm32`: a page that runs a sweep writes its rows with [`to_csv_string`] / [`write_rows`] and gets the
//! bytes `sheepdog sweep` writes, and reads a runs file from a string with [`read_rows_from`].
//!
//! # The runs CSV
//! A header line, then one row per run, columns in this order ([`HEADER`]):
//!
//! | column | meaning |
//! |---|---|
//! | `model` | the model reading ([`crate::params::ModelPreset`]: `paper`, `raw`, `capped`, `raw-capped`) |
//! | `switch` | the proposed method's switch rule ([`crate::guidance::SwitchRule`]: `all-joined`, `pseudocode`; recorded for FAT too) |
//! | `nearest` | the proposed method's nearest-sheep scope ([`crate::guidance::NearestScope`]: `gathered`, `all`; recorded for FAT too) |
//! | `max_steps` | T, the censoring time |
//! | `iterations` | RLS iterations of the sweep (recorded for every method; only the RLS operators use it) |
//! | `base_seed` | the sweep's base seed |
//! | `n`, `rho` | the cell: N and ρ |
//! | `method` | the method ([`SweepMethod`]: `fat`, `reverse`, `exchange`, `jump`, `two-opt`, `exact`) |
//! | `trial` | the trial index in the cell, 0-based |
//! | `seed` | the trial seed, `derive_seed(base_seed, [n, rho.to_bits(), trial])` |
//! | `success` | `true` if every sheep reached the goal disk within T |
//! | `k_end` | k_end on success; the number of steps taken (= T) when censored |
//! | `distance` | J (eq. 9) over those steps |
//! | `route_cost` | W(π_opt) of the planned route (empty for FAT) |
//! | `initial_route_cost` | W(π_ini) of the random initial route (empty for FAT) |
//!
//! Names are the options' [`Choice`] names, written and read through the one list of each option (a name that is
//! not one of them is refused, naming the line and the column). Floats are written with Rust's `Display` for
//! `f64` (the shortest string that reads back to the same bits), so a file round-trips exactly. The resume key
//! ([`RunKey`]) is every column up to and including `seed`.

use std::collections::HashSet;
use std::io::{Read, Write};

use super::grid::{Config, Job, SweepMethod};
use super::{ExperimentError, Result};
use crate::choice::{self, Choice};
use crate::guidance::ProposedOptions;
use crate::route::Plan;
use crate::world::RunSummary;

/// The column names of the runs CSV, in order.
pub const HEADER: [&str; 16] = [
    "model",
    "switch",
    "nearest",
    "max_steps",
    "iterations",
    "base_seed",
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
];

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
}

impl RunRow {
    /// The row of a finished run of `job`.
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
    pub fn fields(&self) -> [String; 16] {
        let opt = |v: Option<f64>| v.map_or_else(String::new, |x| x.to_string());
        let [model, switch, nearest, max_steps, iterations, base_seed] =
            config_fields(&self.config);
        [
            model,
            switch,
            nearest,
            max_steps,
            iterations,
            base_seed,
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
            model: field.choice(0)?,
            options: ProposedOptions {
                switch: field.choice(1)?,
                nearest: field.choice(2)?,
            },
            max_steps: field.number(3)?,
            iterations: field.number(4)?,
            base_seed: field.number(5)?,
        };
        Ok(Self {
            config,
            n: field.number(6)?,
            rho: field.number(7)?,
            method: field
                .choice::<SweepMethod>(8)?
                .with_iterations(config.iterations),
            trial: field.number(9)?,
            seed: field.number(10)?,
            success: field.number(11)?,
            k_end: field.number(12)?,
            distance: field.number(13)?,
            route_cost: field.optional(14)?,
            initial_route_cost: field.optional(15)?,
        })
    }
}

/// The configuration columns of a row (the first six of [`HEADER`]), as strings.
#[must_use]
pub fn config_fields(c: &Config) -> [String; 6] {
    [
        c.model.name().to_string(),
        c.options.switch.name().to_string(),
        c.options.nearest.name().to_string(),
        c.max_steps.to_string(),
        c.iterations.to_string(),
        c.base_seed.to_string(),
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

    fn optional(&self, column: usize) -> Result<Option<f64>> {
        if self.record[column].is_empty() {
            Ok(None)
        } else {
            self.number(column).map(Some)
        }
    }

    fn choice<T: Choice>(&self, column: usize) -> Result<T> {
        choice::parse(&self.record[column]).map_err(|e| self.invalid(column, e))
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
/// [`ExperimentError::Input`] if the first line is not the header or a row is malformed (naming the line and
/// the column).
pub fn read_rows_from<R: Read>(reader: R, source: &str) -> Result<Vec<RunRow>> {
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
        if !saw_header {
            return Err(ExperimentError::Input(format!(
                "{source}: not a runs CSV: the first line must be the header {}",
                HEADER.join(",")
            )));
        }
        rows.push(RunRow::parse(&record, &at)?);
    }
    Ok(rows)
}

/// The keys of `rows`.
#[must_use]
pub fn keys(rows: &[RunRow]) -> HashSet<RunKey> {
    rows.iter().map(RunRow::key).collect()
}

#[cfg(not(target_arch = "wasm32"))]
pub use files::{open_append, read_rows, repair_tail};

/// The runs file on disk (native only).
#[cfg(not(target_arch = "wasm32"))]
mod files {
    use std::fs::{File, OpenOptions};
    use std::io::{Read, Seek, SeekFrom, Write};
    use std::path::Path;

    use super::{header_line, read_rows_from, RunRow, HEADER};
    use crate::experiment::{ExperimentError, Result};

    /// Reads the rows of the runs CSV at `path` (see [`read_rows_from`]).
    ///
    /// # Errors
    /// [`ExperimentError::Io`] if the file cannot be opened; as [`read_rows_from`] otherwise.
    pub fn read_rows(path: &Path) -> Result<Vec<RunRow>> {
        let file = File::open(path)
            .map_err(|e| ExperimentError::Io(format!("cannot read {}: {e}", path.display())))?;
        read_rows_from(std::io::BufReader::new(file), &path.display().to_string())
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
        let text = to_csv_string(&[r.clone(), fat.clone()]);
        assert!(text.starts_with("model,switch,nearest,"));
        assert!(text.contains(",0.0012,reverse,3,"));
        let back = read_rows_from(text.as_bytes(), "mem").unwrap();
        assert_eq!(back, vec![r, fat]);
        assert_eq!(back[0].distance.to_bits(), (0.1f64 + 0.2).to_bits());
    }

    #[test]
    fn rls_rows_carry_the_recorded_iterations() {
        let text = to_csv_string(&[row()]).replace(",10000,1,20,", ",300,1,20,");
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
            "runs.csv:3: column model: invalid model = literal: must be one of paper, raw, capped, raw-capped"
        );
        assert_eq!(
            at_line_3(",reverse,", ",greedy,"),
            "runs.csv:3: column method: invalid method = greedy: must be one of fat, reverse, exchange, jump, \
             two-opt, exact"
        );
        assert!(at_line_3(",gathered,", ",some,")
            .starts_with("runs.csv:3: column nearest: invalid nearest = some"));
        assert!(at_line_3(",all-joined,", ",never,")
            .starts_with("runs.csv:3: column switch: invalid switch = never"));
    }
}
