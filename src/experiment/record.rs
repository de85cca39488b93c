//! One CSV row per run, its resume key, and reading and appending the runs file.
//!
//! # The runs CSV
//! A header line, then one row per run, columns in this order ([`HEADER`]):
//!
//! | column | meaning |
//! |---|---|
//! | `model` | the model reading (`paper`, `raw`, `capped`, `raw-capped`) |
//! | `switch` | the proposed method's switch rule (`all-joined`, `pseudocode`; recorded for FAT too) |
//! | `nearest` | the proposed method's nearest-sheep scope (`gathered`, `all`; recorded for FAT too) |
//! | `max_steps` | T, the censoring time |
//! | `iterations` | RLS iterations of the sweep (recorded for every method; only the RLS operators use it) |
//! | `base_seed` | the sweep's base seed |
//! | `n`, `rho` | the cell: N and ρ |
//! | `method` | `fat`, `reverse`, `exchange`, `jump`, `two-opt`, `exact` |
//! | `trial` | the trial index in the cell, 0-based |
//! | `seed` | the trial seed, `derive_seed(base_seed, [n, rho.to_bits(), trial])` |
//! | `success` | `true` if every sheep reached the goal disk within T |
//! | `k_end` | k_end on success; the number of steps taken (= T) when censored |
//! | `distance` | J (eq. 9) over those steps |
//! | `route_cost` | W(π_opt) of the planned route (empty for FAT) |
//! | `initial_route_cost` | W(π_ini) of the random initial route (empty for FAT) |
//!
//! Floats are written with Rust's `Display` for `f64` (the shortest string that reads back to the same bits),
//! so a file round-trips exactly. The resume key ([`RunKey`]) is every column up to and including `seed`.

use std::collections::HashSet;
use std::fs::{File, OpenOptions};
use std::io::{Read, Seek, SeekFrom, Write};
use std::path::Path;

use super::grid::{method_rank, Config, Job};
use super::{ExperimentError, Result};
use crate::choice::Choice;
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

/// The configuration columns of a row: the settings shared by a sweep.
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ConfigKey {
    /// The model reading.
    pub model: String,
    /// The switch rule.
    pub switch: String,
    /// The nearest-sheep scope.
    pub nearest: String,
    /// T.
    pub max_steps: u32,
    /// RLS iterations.
    pub iterations: u32,
    /// The base seed.
    pub base_seed: u64,
}

impl ConfigKey {
    /// The key of a sweep configuration.
    pub fn of(config: &Config) -> Self {
        Self {
            model: config.model.name().to_string(),
            switch: config.options.switch.name().to_string(),
            nearest: config.options.nearest.name().to_string(),
            max_steps: config.max_steps,
            iterations: config.iterations,
            base_seed: config.base_seed,
        }
    }
}

impl std::fmt::Display for ConfigKey {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "model={} switch={} nearest={} max_steps={} iterations={} base_seed={}",
            self.model, self.switch, self.nearest, self.max_steps, self.iterations, self.base_seed
        )
    }
}

/// What identifies a run: the configuration, the cell, the method, the trial and its seed.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct RunKey {
    /// The configuration columns.
    pub config: ConfigKey,
    /// N.
    pub n: usize,
    /// ρ, as its bit pattern.
    pub rho_bits: u64,
    /// The method's name.
    pub method: String,
    /// The trial index.
    pub trial: u32,
    /// The trial seed.
    pub seed: u64,
}

impl RunKey {
    /// The key of `job` under `config`.
    pub fn of(config: &Config, job: &Job) -> Self {
        Self {
            config: ConfigKey::of(config),
            n: job.cell.n,
            rho_bits: job.cell.rho.to_bits(),
            method: job.method.name().to_string(),
            trial: job.trial,
            seed: job.seed,
        }
    }
}

/// One run: one row of the runs CSV (see the module documentation for the columns).
#[derive(Debug, Clone, PartialEq)]
pub struct RunRow {
    /// The configuration columns.
    pub config: ConfigKey,
    /// N.
    pub n: usize,
    /// ρ.
    pub rho: f64,
    /// The method's name.
    pub method: String,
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
    pub fn from_run(config: &Config, job: &Job, summary: &RunSummary, plan: Option<&Plan>) -> Self {
        Self {
            config: ConfigKey::of(config),
            n: job.cell.n,
            rho: job.cell.rho,
            method: job.method.name().to_string(),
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
    pub fn key(&self) -> RunKey {
        RunKey {
            config: self.config.clone(),
            n: self.n,
            rho_bits: self.rho.to_bits(),
            method: self.method.clone(),
            trial: self.trial,
            seed: self.seed,
        }
    }

    /// The row's fields as strings, in [`HEADER`] order.
    pub fn fields(&self) -> [String; 16] {
        let opt = |v: Option<f64>| v.map_or_else(String::new, |x| x.to_string());
        [
            self.config.model.clone(),
            self.config.switch.clone(),
            self.config.nearest.clone(),
            self.config.max_steps.to_string(),
            self.config.iterations.to_string(),
            self.config.base_seed.to_string(),
            self.n.to_string(),
            self.rho.to_string(),
            self.method.clone(),
            self.trial.to_string(),
            self.seed.to_string(),
            self.success.to_string(),
            self.k_end.to_string(),
            self.distance.to_string(),
            opt(self.route_cost),
            opt(self.initial_route_cost),
        ]
    }

    /// Parses a record (in [`HEADER`] order); `at` names the place for errors.
    ///
    /// # Errors
    /// [`ExperimentError::Input`] naming the column of the first malformed field.
    pub fn parse(record: &csv::StringRecord, at: &str) -> Result<Self> {
        if record.len() != HEADER.len() {
            return Err(ExperimentError::Input(format!(
                "{at}: {} fields, expected {} ({})",
                record.len(),
                HEADER.len(),
                HEADER.join(",")
            )));
        }
        let f = |i: usize| &record[i];
        fn num<T: std::str::FromStr>(s: &str, col: &str, at: &str) -> Result<T> {
            s.parse().map_err(|_| {
                ExperimentError::Input(format!("{at}: column {col}: invalid value {s:?}"))
            })
        }
        let opt = |i: usize| -> Result<Option<f64>> {
            if f(i).is_empty() {
                Ok(None)
            } else {
                num::<f64>(f(i), HEADER[i], at).map(Some)
            }
        };
        let success = match f(11) {
            "true" => true,
            "false" => false,
            s => {
                return Err(ExperimentError::Input(format!(
                    "{at}: column success: invalid value {s:?}"
                )))
            }
        };
        Ok(Self {
            config: ConfigKey {
                model: f(0).to_string(),
                switch: f(1).to_string(),
                nearest: f(2).to_string(),
                max_steps: num(f(3), HEADER[3], at)?,
                iterations: num(f(4), HEADER[4], at)?,
                base_seed: num(f(5), HEADER[5], at)?,
            },
            n: num(f(6), HEADER[6], at)?,
            rho: num(f(7), HEADER[7], at)?,
            method: f(8).to_string(),
            trial: num(f(9), HEADER[9], at)?,
            seed: num(f(10), HEADER[10], at)?,
            success,
            k_end: num(f(12), HEADER[12], at)?,
            distance: num(f(13), HEADER[13], at)?,
            route_cost: opt(14)?,
            initial_route_cost: opt(15)?,
        })
    }
}

/// Sorts rows canonically: configuration, N, ρ, trial, then method (in [`super::grid::METHOD_ORDER`]). An
/// uninterrupted sweep over ascending lists with its methods in that order is written in exactly this order.
pub fn sort_canonical(rows: &mut [RunRow]) {
    rows.sort_by(|a, b| {
        a.config
            .cmp(&b.config)
            .then(a.n.cmp(&b.n))
            .then(a.rho.total_cmp(&b.rho))
            .then(a.trial.cmp(&b.trial))
            .then(method_rank(&a.method).cmp(&method_rank(&b.method)))
            .then(a.method.cmp(&b.method))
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
pub fn header_line() -> String {
    let mut s = HEADER.join(",");
    s.push('\n');
    s
}

/// A whole runs CSV (header and rows) as a string.
pub fn to_csv_string(rows: &[RunRow]) -> String {
    let mut buf = header_line().into_bytes();
    write_rows(&mut buf, rows).expect("writing to memory cannot fail");
    String::from_utf8(buf).expect("the CSV is UTF-8")
}

/// Reads the rows of a runs CSV from `reader`; `source` names it in errors. Lines equal to the header are
/// skipped wherever they occur, so concatenated files (`cat shard*.csv`) read as one.
///
/// # Errors
/// [`ExperimentError::Input`] if the first line is not the header or a row is malformed.
pub fn read_rows_from<R: Read>(reader: R, source: &str) -> Result<Vec<RunRow>> {
    let mut rdr = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .from_reader(reader);
    let mut rows = Vec::new();
    let mut saw_header = false;
    for (i, rec) in rdr.records().enumerate() {
        let at = format!("{source}:{}", i + 1);
        let rec = rec.map_err(|e| ExperimentError::Input(format!("{at}: {e}")))?;
        if rec.iter().eq(HEADER.iter().copied()) {
            saw_header = true;
            continue;
        }
        if !saw_header {
            return Err(ExperimentError::Input(format!(
                "{source}: not a runs CSV: the first line must be the header {}",
                HEADER.join(",")
            )));
        }
        rows.push(RunRow::parse(&rec, &at)?);
    }
    Ok(rows)
}

/// Reads the rows of the runs CSV at `path` (see [`read_rows_from`]).
///
/// # Errors
/// [`ExperimentError::Io`] if the file cannot be opened; as [`read_rows_from`] otherwise.
pub fn read_rows(path: &Path) -> Result<Vec<RunRow>> {
    let file = File::open(path)
        .map_err(|e| ExperimentError::Io(format!("cannot read {}: {e}", path.display())))?;
    read_rows_from(std::io::BufReader::new(file), &path.display().to_string())
}

/// The keys of `rows`.
pub fn keys(rows: &[RunRow]) -> HashSet<RunKey> {
    rows.iter().map(RunRow::key).collect()
}

/// Removes a partial last line (one without its newline, left by a kill in the middle of a write) from the file
/// at `path`. Returns the number of bytes removed (0 if the file is absent, empty or ends in a newline).
///
/// # Errors
/// [`ExperimentError::Io`] if the file cannot be read or truncated.
pub fn repair_tail(path: &Path) -> Result<u64> {
    let io =
        |e: std::io::Error| ExperimentError::Io(format!("cannot repair {}: {e}", path.display()));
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

#[cfg(test)]
mod tests {
    use super::*;

    fn row() -> RunRow {
        RunRow {
            config: ConfigKey::of(&Config::default()),
            n: 20,
            rho: 0.0012,
            method: "reverse".into(),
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
            method: "fat".into(),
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
    fn repeated_headers_are_skipped_and_bad_files_refused() {
        let one = to_csv_string(&[row()]);
        let both = format!("{one}{one}");
        assert_eq!(read_rows_from(both.as_bytes(), "mem").unwrap().len(), 2);
        assert!(read_rows_from("a,b\n1,2\n".as_bytes(), "mem").is_err());
        let bad = one.replace(",true,", ",yes,");
        let err = read_rows_from(bad.as_bytes(), "mem")
            .unwrap_err()
            .to_string();
        assert!(err.contains("success"), "{err}");
        let short = format!("{}paper,all-joined\n", header_line());
        assert!(read_rows_from(short.as_bytes(), "mem").is_err());
    }
}
