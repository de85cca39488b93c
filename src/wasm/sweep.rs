//! The sweep view: a sweep's settings under the CLI's names, the log of its finished runs ([`SweepRun`]), its
//! heatmaps, and runs CSVs opened from disk ([`open_runs`]).
//!
//! * **Settings** are a plain object of *text* values keyed by `sheepdog sweep`'s flag names, which are also the
//!   page's URL keys: `{n: "10,20", rho: "0.0006,0.001", methods: "fat,reverse", trials: "10", seed: "1",
//!   model: "paper", "max-steps": "10000", iterations: "10000", switch: "all-joined", nearest: "gathered",
//!   "dog-start": "fixed", "replan-every": "500", "replan-drift": "5", "replan-from": "destination"}`.
//!   Every key is optional (the CLI's default, [`sweep_defaults`]; an empty text is a flag not given); an unknown
//!   key is refused. The re-planning keys are the CLI's: they apply only when `methods` lists a `replan-*`
//!   method (otherwise they are refused, as `sheepdog sweep` refuses them), and with neither trigger given the
//!   re-planning method's defaults apply (K = 100 and D = 20, from the destination). Values are
//!   parsed as the CLI parses them (lists split at commas; surrounding spaces are ignored), so the rows are the
//!   rows of `sheepdog sweep` with the same flags ([`SweepRun::command`] spells them out). An error names the
//!   setting at fault by its key (`rho`, not the core's `density`; `methods`, `max-steps`), with a `reason` the
//!   page words it by (see [`FieldError`]): what is wrong for the binding's own refusals, the core's field for
//!   a core error.
//! * **Rows** cross as CSV lines written by the core ([`crate::experiment::record::to_line`]), never formatted
//!   in JS: a worker sends each job's line, [`SweepRun::add`] parses it back (floats round-trip exactly) and
//!   checks it is that job's run.
//! * **Heatmaps** ([`SweepRun::heatmap`], [`open_runs`]) are the report's ([`crate::experiment::heatmap`]): one
//!   object per metric `{metric, scale: {lo, hi, log, empty, ticks: [{at, label}], stops}, ns, rhos, methods,
//!   cells: [{method, n, rho, value, text, fill, ink, runs, successes, sd, partial, done, total}]}`, cells panel
//!   by panel (methods in the report's order), then N ascending, then ρ ascending; colours as CSS `#rrggbb`;
//!   `stops` are viridis's eight stops, evenly spaced, so a CSS linear gradient through them is the scale.

use serde::{Deserialize, Serialize};
use wasm_bindgen::prelude::*;

use super::convert::{from_js, parse_seed, to_js, FieldError};
use crate::choice::{self, Choice};
use crate::experiment::grid::{
    Config, Sweep, SweepMethod, DEFAULT_MAX_STEPS, DEFAULT_METHODS, DEFAULT_NS, DEFAULT_RHOS,
    DEFAULT_TRIALS,
};
use crate::experiment::heatmap::{Heatmap, Metric, VIRIDIS};
use crate::experiment::log::{Added, SweepLog};
use crate::experiment::record::{header_line, parse_line, read_rows_from};
use crate::experiment::summary::{configs, dedupe, summarize, Summary};
use crate::experiment::ExperimentError;
use crate::guidance::{NearestScope, ProposedOptions, ReplanFrom, ReplanOptions, SwitchRule};
use crate::params::{DogStart, ModelOptions};
use crate::route::{Operator, Solver, DEFAULT_ITERATIONS};

/// The quantity of a heatmap: the core's [`Metric`], valued by its [`Choice::index`] (the position of its
/// name in [`heatmap_metric_names`]).
#[wasm_bindgen]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HeatmapMetric {
    /// The success rate (Figure 12).
    Success = 0,
    /// The mean J over the successful runs (Figure 13).
    Distance = 1,
    /// The mean k_end over the successful runs.
    Steps = 2,
}

impl From<HeatmapMetric> for Metric {
    fn from(m: HeatmapMetric) -> Self {
        match m {
            HeatmapMetric::Success => Metric::Success,
            HeatmapMetric::Distance => Metric::Distance,
            HeatmapMetric::Steps => Metric::Steps,
        }
    }
}

/// The metric names, indexed by [`HeatmapMetric`]: `["success", "distance", "k-end"]`.
#[wasm_bindgen]
#[must_use]
pub fn heatmap_metric_names() -> Vec<String> {
    Metric::names().map(str::to_string).collect()
}

/// The sweep's methods by name, in the report's order: `["fat", "reverse", "exchange", "jump", "two-opt",
/// "exact", "replan-reverse", …]` (the values of the `methods` list; the `replan-*` methods re-plan with the
/// settings' triggers).
#[wasm_bindgen]
#[must_use]
pub fn sweep_method_names() -> Vec<String> {
    SweepMethod::ALL
        .iter()
        .map(|m| m.name().to_string())
        .collect()
}

/// The runs CSV's header line (with its newline): what a saved row's format is checked against.
#[wasm_bindgen]
#[must_use]
pub fn runs_header() -> String {
    header_line()
}

/// A sweep's settings: text under the CLI's flag names (see the module documentation).
#[derive(Debug, Clone, Default, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct SweepSettings {
    #[serde(default)]
    n: Option<String>,
    #[serde(default)]
    rho: Option<String>,
    #[serde(default)]
    methods: Option<String>,
    #[serde(default)]
    trials: Option<String>,
    #[serde(default)]
    seed: Option<String>,
    #[serde(default)]
    model: Option<String>,
    #[serde(default, rename = "max-steps")]
    max_steps: Option<String>,
    #[serde(default)]
    iterations: Option<String>,
    #[serde(default)]
    switch: Option<String>,
    #[serde(default)]
    nearest: Option<String>,
    #[serde(default, rename = "dog-start")]
    dog_start: Option<String>,
    #[serde(default, rename = "replan-every")]
    replan_every: Option<String>,
    #[serde(default, rename = "replan-drift")]
    replan_drift: Option<String>,
    #[serde(default, rename = "replan-from")]
    replan_from: Option<String>,
}

fn join<T: ToString>(xs: &[T]) -> String {
    xs.iter().map(T::to_string).collect::<Vec<_>>().join(",")
}

/// The settings key of a core field (the core says `density`, the CLI `--rho`).
fn setting_key(field: &'static str) -> &'static str {
    match field {
        "density" => "rho",
        "method" | "solver" | "restarts" => "methods",
        "max_steps" => "max-steps",
        "dog_start_mode" => "dog-start",
        "replan_every" => "replan-every",
        "replan_drift" => "replan-drift",
        "replan_from" => "replan-from",
        other => other,
    }
}

/// An experiment error, shown on the setting's key: a model error keeps its code, value and (as its reason)
/// the core's field; a refused setting is `invalid` with the setting's reason and value.
fn setting_error(e: ExperimentError) -> FieldError {
    match e {
        ExperimentError::Model(e) => model_error(e),
        ExperimentError::Setting {
            field,
            reason,
            value,
            message,
        } => FieldError::refused(setting_key(field), reason, value.as_deref(), message),
        other => FieldError::general(other.to_string()),
    }
}

/// A model error (its code and value kept), shown on the setting's key.
fn model_error(e: crate::Error) -> FieldError {
    match e.field() {
        Some(field) => FieldError::from(e).shown_on(setting_key(field)),
        None => FieldError::from(e),
    }
}

impl SweepSettings {
    /// The settings of `sweep`, every key filled in, normalised (as the CLI's arguments spell them).
    fn of(sweep: &Sweep) -> Self {
        let names: Vec<&str> = sweep.methods().iter().map(|m| m.name()).collect();
        Self {
            n: Some(join(sweep.ns())),
            rho: Some(join(sweep.rhos())),
            methods: Some(names.join(",")),
            trials: Some(sweep.trials().to_string()),
            ..Self::of_config(sweep.config())
        }
    }

    /// The CLI's defaults.
    fn defaults() -> Self {
        let config = Config::default();
        let methods: Vec<SweepMethod> = DEFAULT_METHODS
            .iter()
            .map(|m| m.with_iterations(config.iterations))
            .collect();
        let sweep = Sweep::new(
            config,
            DEFAULT_NS.to_vec(),
            DEFAULT_RHOS.to_vec(),
            methods,
            DEFAULT_TRIALS,
        )
        .expect("the paper's sweep is valid");
        debug_assert_eq!(config.max_steps, DEFAULT_MAX_STEPS);
        debug_assert_eq!(config.iterations, DEFAULT_ITERATIONS);
        Self::of(&sweep)
    }

    /// The canonical text of the settings (every key, in a fixed order): `n=10,20&rho=…&…&nearest=gathered`.
    fn key(&self) -> String {
        let all = [
            ("n", &self.n),
            ("rho", &self.rho),
            ("methods", &self.methods),
            ("trials", &self.trials),
            ("seed", &self.seed),
            ("model", &self.model),
            ("max-steps", &self.max_steps),
            ("iterations", &self.iterations),
            ("switch", &self.switch),
            ("nearest", &self.nearest),
            ("dog-start", &self.dog_start),
            ("replan-every", &self.replan_every),
            ("replan-drift", &self.replan_drift),
            ("replan-from", &self.replan_from),
        ];
        all.iter()
            .map(|(k, v)| format!("{k}={}", v.as_deref().unwrap_or("")))
            .collect::<Vec<_>>()
            .join("&")
    }

    /// The sweep the settings describe.
    fn sweep(&self) -> Result<Sweep, FieldError> {
        let d = Self::defaults();
        let text = |given: &Option<String>, default: &Option<String>| -> String {
            given
                .as_deref()
                .or(default.as_deref())
                .unwrap_or_default()
                .trim()
                .to_string()
        };
        let invalid = |key: &'static str, reason: &'static str, value: &str, expected: &str| {
            FieldError::refused(
                key,
                reason,
                Some(value),
                format!("invalid {key} = {value:?}: must be {expected}"),
            )
        };
        let number = |key: &'static str, value: String| -> Result<u32, FieldError> {
            value.parse().map_err(|_| {
                invalid(
                    key,
                    "whole",
                    &value,
                    &format!("a whole number in 0..={}", u32::MAX),
                )
            })
        };
        /// The comma-separated values of `text` (none for an empty text: the core refuses an empty list).
        fn list<T: std::str::FromStr>(text: &str) -> Option<Vec<T>> {
            if text.is_empty() {
                return Some(Vec::new());
            }
            text.split(',').map(|x| x.trim().parse().ok()).collect()
        }
        let n_text = text(&self.n, &d.n);
        let ns: Vec<usize> = list(&n_text).ok_or_else(|| {
            invalid(
                "n",
                "whole_list",
                &n_text,
                "whole numbers separated by commas, e.g. 10,20,30",
            )
        })?;
        let rho_text = text(&self.rho, &d.rho);
        let rhos: Vec<f64> = list(&rho_text).ok_or_else(|| {
            invalid(
                "rho",
                "decimal_list",
                &rho_text,
                "decimal numbers separated by commas, e.g. 0.0006,0.001",
            )
        })?;
        let iterations = number("iterations", text(&self.iterations, &d.iterations))?;
        Solver::paper(Operator::Reverse)
            .with_iterations(iterations)
            .validate()
            .map_err(model_error)?;
        let method_text = text(&self.methods, &d.methods);
        let methods: Vec<&str> = if method_text.is_empty() {
            Vec::new()
        } else {
            method_text.split(',').collect()
        };
        let seed = parse_seed(&text(&self.seed, &d.seed)).map_err(model_error)?;
        let replanning = methods.iter().any(|m| {
            SweepMethod::parse_with_iterations(m.trim(), 1).is_ok_and(SweepMethod::replans)
        });
        let replan = self.replan(replanning)?;
        let config = Config {
            model: ModelOptions::from_name(&text(&self.model, &d.model)).map_err(model_error)?,
            options: ProposedOptions {
                switch: choice::parse::<SwitchRule>(&text(&self.switch, &d.switch))
                    .map_err(model_error)?,
                nearest: choice::parse::<NearestScope>(&text(&self.nearest, &d.nearest))
                    .map_err(model_error)?,
            },
            max_steps: number("max-steps", text(&self.max_steps, &d.max_steps))?,
            iterations,
            base_seed: seed,
            dog_start: choice::parse::<DogStart>(&text(&self.dog_start, &d.dog_start))
                .map_err(model_error)?,
            replan,
        };
        let trials = number("trials", text(&self.trials, &d.trials))?;
        Sweep::with_method_names(config, ns, rhos, &methods, trials).map_err(setting_error)
    }
}

impl SweepSettings {
    /// The re-planning settings as `sheepdog sweep` reads its flags: refused unless the sweep re-plans
    /// (`replanning`), off if it does not; the triggers given (the others off), or both defaults if none is.
    /// (K and D are checked against T by the sweep itself.)
    fn replan(&self, replanning: bool) -> Result<ReplanOptions, FieldError> {
        let given = |v: &Option<String>| {
            v.as_deref()
                .map(str::trim)
                .filter(|t| !t.is_empty())
                .map(str::to_string)
        };
        let (every, drift, from) = (
            given(&self.replan_every),
            given(&self.replan_drift),
            given(&self.replan_from),
        );
        if !replanning {
            let keys = [
                ("replan-every", &every),
                ("replan-drift", &drift),
                ("replan-from", &from),
            ];
            if let Some(&(key, value)) = keys.iter().find(|(_, v)| v.is_some()) {
                return Err(FieldError::refused(
                    key,
                    "replan_only",
                    value.as_deref(),
                    "replan-every, replan-drift and replan-from apply to the re-planning method only \
                     (methods lists no replan-* method)",
                ));
            }
            return Ok(ReplanOptions::NEVER);
        }
        let every = every
            .map(|t| {
                t.parse::<u32>().map_err(|_| {
                    FieldError::refused(
                        "replan-every",
                        "steps",
                        Some(&t),
                        format!("invalid replan-every = {t:?}: must be a whole number of steps ≥ 1 (and at most T)"),
                    )
                })
            })
            .transpose()?;
        let drift = drift
            .map(|t| {
                t.parse::<f64>().map_err(|_| {
                    FieldError::refused(
                        "replan-drift",
                        "distance",
                        Some(&t),
                        format!(
                            "invalid replan-drift = {t:?}: must be a distance (a positive number)"
                        ),
                    )
                })
            })
            .transpose()?;
        let triggers = if every.is_none() && drift.is_none() {
            ReplanOptions::recommended()
        } else {
            ReplanOptions {
                every,
                drift,
                ..ReplanOptions::NEVER
            }
        };
        let from = match from {
            Some(t) => choice::parse::<ReplanFrom>(&t).map_err(model_error)?,
            None => ReplanFrom::default(),
        };
        Ok(ReplanOptions { from, ..triggers })
    }
}

/// Reads a settings object (`undefined`: every default).
pub(crate) fn parse_sweep(settings: JsValue) -> Result<Sweep, FieldError> {
    let s: SweepSettings = from_js(settings, "settings")?;
    s.sweep()
}

/// The CLI's defaults, as a settings object: the paper's grid (N 10…50, ρ 0.0006…0.0014), FAT and the three RLS
/// operators, 100 trials, base seed 1, the literal model, T = 10 000, 10 000 RLS iterations.
///
/// # Errors
/// None in practice (a conversion failure would be a bug).
#[wasm_bindgen]
pub fn sweep_defaults() -> Result<JsValue, FieldError> {
    to_js(&SweepSettings::defaults())
}

/// Validates a settings object and returns it normalised, every key filled in (`" 10, 20"` → `"10,20"`,
/// `"6e-4"` → `"0.0006"`).
///
/// # Errors
/// The first setting at fault (its key in `field`).
#[wasm_bindgen]
pub fn check_sweep(settings: JsValue) -> Result<JsValue, FieldError> {
    to_js(&SweepSettings::of(&parse_sweep(settings)?))
}

/// A heatmap as the page draws it.
#[derive(Serialize)]
struct HeatmapView {
    metric: &'static str,
    scale: ScaleView,
    ns: Vec<usize>,
    rhos: Vec<f64>,
    methods: Vec<&'static str>,
    cells: Vec<CellView>,
}

#[derive(Serialize)]
struct ScaleView {
    lo: f64,
    hi: f64,
    log: bool,
    empty: bool,
    ticks: Vec<Tick>,
    stops: Vec<String>,
}

#[derive(Serialize)]
struct Tick {
    at: f64,
    label: String,
}

#[derive(Serialize)]
struct CellView {
    method: &'static str,
    n: usize,
    rho: f64,
    value: Option<f64>,
    text: String,
    fill: String,
    ink: String,
    runs: usize,
    successes: usize,
    sd: Option<f64>,
    partial: Option<usize>,
    /// Runs done of the cell's `total` (for a file: its runs).
    done: usize,
    total: usize,
}

impl HeatmapView {
    /// `map` for JS; `progress(n, ρ, method)` gives (done, total) runs of a cell.
    fn of(map: &Heatmap, progress: impl Fn(usize, f64, SweepMethod) -> (usize, usize)) -> Self {
        let scale = &map.scale;
        Self {
            metric: map.metric.name(),
            scale: ScaleView {
                lo: scale.lo,
                hi: scale.hi,
                log: map.metric.is_log(),
                empty: scale.empty,
                ticks: scale
                    .ticks()
                    .into_iter()
                    .map(|(at, label)| Tick { at, label })
                    .collect(),
                stops: VIRIDIS.iter().map(|c| c.hex()).collect(),
            },
            ns: map.axes.ns.clone(),
            rhos: map.axes.rhos.clone(),
            methods: map.axes.methods.iter().map(|m| m.name()).collect(),
            cells: map
                .cells
                .iter()
                .map(|c| {
                    let (done, total) = progress(c.n, c.rho, c.method);
                    CellView {
                        method: c.method.name(),
                        n: c.n,
                        rho: c.rho,
                        value: c.value,
                        text: c.text.clone(),
                        fill: c.fill.hex(),
                        ink: c.ink.hex(),
                        runs: c.runs,
                        successes: c.successes,
                        sd: c.sd,
                        partial: c.partial,
                        done,
                        total,
                    }
                })
                .collect(),
        }
    }
}

/// What [`SweepRun::restore`] did with a batch of lines.
#[derive(Serialize)]
struct Restored {
    /// Runs of this sweep, now done.
    kept: usize,
    /// Lines that are runs of another sweep (left out).
    foreign: usize,
    /// Runs this log already held.
    again: usize,
}

/// A sweep in the page: its jobs and the log of its finished runs ([`SweepLog`]), filled by the workers' rows in
/// any order and read back as the CLI's CSV and as heatmaps.
#[wasm_bindgen]
pub struct SweepRun {
    log: SweepLog,
    settings: SweepSettings,
}

#[wasm_bindgen]
impl SweepRun {
    /// The sweep of a settings object (see the module documentation), with no run done.
    ///
    /// # Errors
    /// The first setting at fault (its key in `field`).
    #[wasm_bindgen(constructor)]
    pub fn new(settings: JsValue) -> Result<SweepRun, FieldError> {
        let sweep = parse_sweep(settings)?;
        Ok(Self {
            settings: SweepSettings::of(&sweep),
            log: SweepLog::new(sweep),
        })
    }

    /// The settings, normalised, every key filled in (see [`check_sweep`]).
    ///
    /// # Errors
    /// None in practice (a conversion failure would be a bug).
    pub fn settings(&self) -> Result<JsValue, FieldError> {
        to_js(&self.settings)
    }

    /// The settings as one canonical text (every key, fixed order), for telling sweeps apart:
    /// `n=10,20&rho=0.0006&methods=fat&trials=10&seed=1&model=paper&max-steps=10000&iterations=10000&…`.
    pub fn key(&self) -> String {
        self.settings.key()
    }

    /// The command line that writes this sweep's runs CSV:
    /// `sheepdog sweep --n 10,20 --rho … --iterations 10000 --out runs.csv`.
    pub fn command(&self) -> String {
        let args = self.log.sweep().cli_args().join(" ");
        format!("sheepdog sweep {args} --out runs.csv")
    }

    /// The number of runs.
    pub fn total(&self) -> usize {
        self.log.total()
    }

    /// The number of runs done.
    pub fn done(&self) -> usize {
        self.log.done()
    }

    /// Whether every run is done.
    pub fn complete(&self) -> bool {
        self.log.is_complete()
    }

    /// The job numbers still to run, in grid order (`Uint32Array`).
    pub fn pending(&self) -> Vec<u32> {
        self.log.pending().into_iter().map(|j| j as u32).collect()
    }

    /// Records a worker's `line` (one CSV row) as the result of job `job`; returns whether it was new (the same
    /// row again changes nothing).
    ///
    /// # Errors
    /// A malformed line, the row of another job, or a different result for a run already done (field null).
    pub fn add(&mut self, job: u32, line: &str) -> Result<bool, FieldError> {
        let row = parse_line(line, &format!("the row of job {job}"))
            .map_err(|e| FieldError::general(e.to_string()))?;
        match self.log.add(job as usize, row) {
            Ok(added) => Ok(added == Added::New),
            Err(e) => Err(FieldError::general(e.to_string())),
        }
    }

    /// Records saved rows (CSV lines, one a line, no header) whatever their order: the runs of this sweep are
    /// kept, rows of other sweeps left out. Returns `{kept, foreign, again}`.
    ///
    /// # Errors
    /// A malformed line, or a different result for a run already done (nothing after that line is taken).
    pub fn restore(&mut self, lines: &str) -> Result<JsValue, FieldError> {
        let mut r = Restored {
            kept: 0,
            foreign: 0,
            again: 0,
        };
        for (i, line) in lines.lines().enumerate().filter(|(_, l)| !l.is_empty()) {
            let row = parse_line(line, &format!("saved row {}", i + 1))
                .map_err(|e| FieldError::general(e.to_string()))?;
            match self.log.add_row(row) {
                Ok(Some((_, Added::New))) => r.kept += 1,
                Ok(Some((_, Added::Again))) => r.again += 1,
                Ok(None) => r.foreign += 1,
                Err(e) => return Err(FieldError::general(e.to_string())),
            }
        }
        to_js(&r)
    }

    /// The runs CSV so far: the header and every finished cell in grid order, the bytes `sheepdog sweep` with
    /// [`SweepRun::command`]'s flags writes (all of them once [`SweepRun::complete`]).
    pub fn csv(&self) -> String {
        self.log.csv().to_string()
    }

    /// The rows in [`SweepRun::csv`].
    pub fn written(&self) -> usize {
        self.log.written()
    }

    /// The finished runs as CSV lines (no header), in grid order: what to save for a later [`SweepRun::restore`].
    pub fn lines(&self) -> String {
        self.log
            .rows()
            .map(crate::experiment::record::to_line)
            .collect()
    }

    /// The heatmap of `metric` (see the module documentation): a cell gets its value once all its trials are
    /// done; `done` / `total` are its runs so far.
    ///
    /// # Errors
    /// None in practice (a conversion failure would be a bug).
    pub fn heatmap(&self, metric: HeatmapMetric) -> Result<JsValue, FieldError> {
        let map = self.log.heatmap(metric.into());
        to_js(&HeatmapView::of(&map, |n, rho, m| {
            self.log
                .locate(n, rho, m)
                .map_or((0, 0), |(c, mi)| self.log.progress(c, mi))
        }))
    }

    /// The (N, ρ, method) left out because the method cannot run there (Held–Karp above its size limit):
    /// `[{n, rho, method}]`.
    ///
    /// # Errors
    /// None in practice (a conversion failure would be a bug).
    pub fn skipped(&self) -> Result<JsValue, FieldError> {
        #[derive(Serialize)]
        struct Skipped {
            n: usize,
            rho: f64,
            method: &'static str,
        }
        let list: Vec<Skipped> = self
            .log
            .sweep()
            .skipped()
            .into_iter()
            .map(|(c, m)| Skipped {
                n: c.n,
                rho: c.rho,
                method: m.name(),
            })
            .collect();
        to_js(&list)
    }
}

/// An opened runs CSV, as the page shows it.
#[derive(Serialize)]
struct RunsView {
    /// Rows in the file, and exact duplicates among them (counted once).
    rows: usize,
    duplicates: usize,
    /// The configuration in words.
    describe: String,
    /// The settings of the sweep the rows come from, as far as the file tells (trials: the most in any cell).
    settings: SweepSettings,
    /// One heatmap per metric, in [`heatmap_metric_names`] order.
    heatmaps: Vec<HeatmapView>,
}

/// Reads a runs CSV (`text`; `name` names it in messages) and returns what the page shows of it: `{rows,
/// duplicates, describe, settings, heatmaps}` (see [`SweepRun::heatmap`] for a heatmap).
///
/// # Errors
/// The core's message naming the line and the column, for a file that is not a runs CSV of this version or
/// has a malformed row; a file without rows; rows of more than one configuration (`sheepdog report` asks for
/// a filter then; the page asks for one sweep a file). Field null.
#[wasm_bindgen]
pub fn open_runs(text: &str, name: &str) -> Result<JsValue, FieldError> {
    let general = |e: ExperimentError| FieldError::general(e.to_string());
    let rows = read_rows_from(text.as_bytes(), name).map_err(general)?;
    let total = rows.len();
    let (rows, duplicates) = dedupe(rows).map_err(general)?;
    let configs = configs(&rows);
    let config = match configs.as_slice() {
        [] => return Err(FieldError::general(format!("{name} holds no runs"))),
        [one] => *one,
        many => {
            let list: Vec<String> = many.iter().map(|c| format!("[{c}]")).collect();
            return Err(FieldError::general(format!(
                "{name} holds the runs of {} configurations, one sweep a file please: {}",
                many.len(),
                list.join(", ")
            )));
        }
    };
    let summary: Summary = summarize(&rows);
    let axes = summary.axes();
    let trials = summary.cells().iter().map(|c| c.runs).max().unwrap_or(0);
    let names: Vec<&str> = axes.methods.iter().map(|m| m.name()).collect();
    let settings = SweepSettings {
        n: Some(join(&axes.ns)),
        rho: Some(join(&axes.rhos)),
        methods: Some(names.join(",")),
        trials: Some(trials.to_string()),
        ..SweepSettings::of_config(&config)
    };
    let heatmaps = Metric::ALL
        .iter()
        .map(|&m| {
            HeatmapView::of(&Heatmap::of(&summary, m), |n, rho, method| {
                summary
                    .cell(n, rho, method)
                    .map_or((0, 0), |c| (c.runs, c.runs))
            })
        })
        .collect();
    to_js(&RunsView {
        rows: total,
        duplicates,
        describe: config.describe(),
        settings,
        heatmaps,
    })
}

impl SweepSettings {
    /// The configuration keys of `c` (the lists and trials left empty).
    fn of_config(c: &Config) -> Self {
        Self {
            seed: Some(c.base_seed.to_string()),
            model: Some(c.model.name().to_string()),
            max_steps: Some(c.max_steps.to_string()),
            iterations: Some(c.iterations.to_string()),
            switch: Some(c.options.switch.name().to_string()),
            nearest: Some(c.options.nearest.name().to_string()),
            dog_start: Some(c.dog_start.name().to_string()),
            // Only where the sweep re-plans (a trigger that is off stays unset, as a flag not given).
            replan_every: c.replan.every.map(|k| k.to_string()),
            replan_drift: c.replan.drift.map(|d| d.to_string()),
            replan_from: (!c.replan.is_never()).then(|| c.replan.from.name().to_string()),
            ..Self::default()
        }
    }
}
