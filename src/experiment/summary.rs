//! Per-cell statistics of a sweep: duplicates dropped ([`dedupe`]), one [`CellSummary`] per (configuration,
//! N, ρ, method) ([`summarize`]), the grid's axes derived once ([`Axes`]), and the summary CSV.

use std::collections::HashMap;

use super::grid::{Config, SweepMethod, Team};
use super::identity::{differences, Producer, VERSION};
use super::record::{config_fields, into_string, RunKey, RunRow, HEADER};
use super::stats::{mean, sample_sd};
use super::{ExperimentError, Result};
use crate::choice::Choice;
use crate::params::initial_radius;

/// The statistics of one (configuration, cell, method).
#[derive(Debug, Clone, PartialEq)]
pub struct CellSummary {
    /// The configuration columns.
    pub config: Config,
    /// N.
    pub n: usize,
    /// ρ.
    pub rho: f64,
    /// The method.
    pub method: SweepMethod,
    /// The team ([`Team::ONE`] for one dog).
    pub team: Team,
    /// Runs.
    pub runs: usize,
    /// Successful runs.
    pub successes: usize,
    /// successes / runs.
    pub success_rate: f64,
    /// Mean J over the successful runs (`None` without any).
    pub mean_distance: Option<f64>,
    /// Sample standard deviation (n − 1) of J over the successful runs (`None` with fewer than two).
    pub sd_distance: Option<f64>,
    /// Mean k_end over the successful runs.
    pub mean_k_end: Option<f64>,
    /// Sample standard deviation (n − 1) of k_end over the successful runs (`None` with fewer than two).
    pub sd_k_end: Option<f64>,
    /// Mean J over all runs (a censored run counts its J at T).
    pub mean_distance_all: f64,
    /// Mean max_j J_j over the successful runs (J itself with one dog).
    pub mean_max_distance: Option<f64>,
    /// Sample standard deviation (n − 1) of max_j J_j over the successful runs.
    pub sd_max_distance: Option<f64>,
    /// Mean W(π_opt) (proposed only).
    pub mean_route_cost: Option<f64>,
    /// Mean W(π_ini) (proposed only).
    pub mean_initial_route_cost: Option<f64>,
}

/// The axes of a summary: N ascending, ρ ascending, the methods in [`SweepMethod::ALL`] order.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Axes {
    /// The N values, ascending.
    pub ns: Vec<usize>,
    /// The ρ values, ascending.
    pub rhos: Vec<f64>,
    /// The methods, in canonical order.
    pub methods: Vec<SweepMethod>,
}

impl Axes {
    /// The axes of `cells`.
    #[must_use]
    pub fn of(cells: &[CellSummary]) -> Self {
        let mut ns: Vec<usize> = cells.iter().map(|c| c.n).collect();
        ns.sort_unstable();
        ns.dedup();
        let mut rhos: Vec<f64> = cells.iter().map(|c| c.rho).collect();
        rhos.sort_by(f64::total_cmp);
        rhos.dedup_by(|a, b| a.to_bits() == b.to_bits());
        let mut methods: Vec<SweepMethod> = cells.iter().map(|c| c.method).collect();
        methods.sort_by_key(|m| m.index());
        methods.dedup();
        Self { ns, rhos, methods }
    }

    /// The number of (N, ρ) cells.
    #[must_use]
    pub fn cells(&self) -> usize {
        self.ns.len() * self.rhos.len()
    }
}

/// The statistics of a set of runs: one [`CellSummary`] per (configuration, N, ρ, method), sorted by
/// configuration, N, ρ and method (in [`SweepMethod::ALL`] order), and their [`Axes`].
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Summary {
    cells: Vec<CellSummary>,
    axes: Axes,
}

impl Summary {
    /// The cells, sorted.
    #[must_use]
    pub fn cells(&self) -> &[CellSummary] {
        &self.cells
    }

    /// The axes.
    #[must_use]
    pub fn axes(&self) -> &Axes {
        &self.axes
    }

    /// The cell (`n`, `rho`) of `method` (of the first configuration holding it).
    #[must_use]
    pub fn cell(&self, n: usize, rho: f64, method: SweepMethod) -> Option<&CellSummary> {
        self.cells
            .iter()
            .find(|c| c.n == n && c.rho.to_bits() == rho.to_bits() && c.method == method)
    }

    /// The cells of `method`.
    pub fn of_method(&self, method: SweepMethod) -> impl Iterator<Item = &CellSummary> {
        self.cells.iter().filter(move |c| c.method == method)
    }
}

/// Drops exact duplicate rows (the same run read twice, e.g. a shard concatenated twice) and returns the rows
/// left with the number dropped.
///
/// # Errors
/// [`ExperimentError::Input`] if two rows share a key but differ in their results (files from different code
/// versions mixed, or a corrupt file).
pub fn dedupe(rows: Vec<RunRow>) -> Result<(Vec<RunRow>, usize)> {
    let mut seen: HashMap<RunKey, usize> = HashMap::with_capacity(rows.len());
    let mut out: Vec<RunRow> = Vec::with_capacity(rows.len());
    let mut dropped = 0;
    for r in rows {
        let key = r.key();
        if let Some(&i) = seen.get(&key) {
            if out[i].producer != r.producer {
                let (a, b) = (&out[i].producer, &r.producer);
                return Err(ExperimentError::Input(format!(
                    "the same run ({}, N = {}, ρ = {}, {} trial {}) from two producers, version {} config_hash {} \
                     and version {} config_hash {}: report each producer's runs on their own",
                    r.config, r.n, r.rho, r.method, r.trial, a.version, a.config_hash, b.version, b.config_hash
                )));
            }
            if out[i] != r {
                return Err(ExperimentError::Input(format!(
                    "two different results for the same run ({}, N = {}, ρ = {}, {} trial {}): the files mix \
                     code versions",
                    r.config, r.n, r.rho, r.method, r.trial
                )));
            }
            dropped += 1;
        } else {
            seen.insert(key, out.len());
            out.push(r);
        }
    }
    Ok((out, dropped))
}

/// The statistics per (configuration, N, ρ, team, method). Rows are taken as given (see [`dedupe`]); within a group
/// they are summed in trial order, so the result does not depend on the order of the file.
#[must_use]
pub fn summarize(rows: &[RunRow]) -> Summary {
    let mut groups: HashMap<(Config, usize, u64, SweepMethod, Team), Vec<&RunRow>> = HashMap::new();
    for r in rows {
        groups
            .entry((r.config, r.n, r.rho.to_bits(), r.method, r.team))
            .or_default()
            .push(r);
    }
    let mut cells: Vec<CellSummary> = groups.into_values().map(cell_summary).collect();
    cells.sort_by(|a, b| {
        a.config
            .cmp(&b.config)
            .then(a.n.cmp(&b.n))
            .then(a.rho.total_cmp(&b.rho))
            .then(a.team.dogs.cmp(&b.team.dogs))
            .then(a.method.index().cmp(&b.method.index()))
            .then(a.team.sort_key().cmp(&b.team.sort_key()))
    });
    let axes = Axes::of(&cells);
    Summary { cells, axes }
}

/// The summary of one non-empty group of rows.
fn cell_summary(mut rs: Vec<&RunRow>) -> CellSummary {
    rs.sort_by_key(|r| r.trial);
    let first = rs[0];
    let ok: Vec<&RunRow> = rs.iter().copied().filter(|r| r.success).collect();
    let j_ok: Vec<f64> = ok.iter().map(|r| r.distance).collect();
    let k_ok: Vec<f64> = ok.iter().map(|r| f64::from(r.k_end)).collect();
    let j_all: Vec<f64> = rs.iter().map(|r| r.distance).collect();
    let max_ok: Vec<f64> = ok.iter().map(|r| r.max_distance).collect();
    let w: Vec<f64> = rs.iter().filter_map(|r| r.route_cost).collect();
    let w0: Vec<f64> = rs.iter().filter_map(|r| r.initial_route_cost).collect();
    CellSummary {
        config: first.config,
        n: first.n,
        rho: first.rho,
        method: first.method,
        team: first.team,
        runs: rs.len(),
        successes: ok.len(),
        success_rate: ok.len() as f64 / rs.len() as f64,
        mean_distance: mean(&j_ok),
        sd_distance: sample_sd(&j_ok),
        mean_k_end: mean(&k_ok),
        sd_k_end: sample_sd(&k_ok),
        mean_distance_all: mean(&j_all).expect("a group holds at least one row"),
        mean_max_distance: mean(&max_ok),
        sd_max_distance: sample_sd(&max_ok),
        mean_route_cost: mean(&w),
        mean_initial_route_cost: mean(&w0),
    }
}

/// The column names of the summary CSV: the configuration and the cell as in the runs CSV ([`HEADER`]), then
/// the statistics.
pub const SUMMARY_HEADER: [&str; 23] = [
    HEADER[0],
    HEADER[1],
    HEADER[2],
    HEADER[3],
    HEADER[4],
    HEADER[5],
    HEADER[6],
    HEADER[7],
    HEADER[8],
    HEADER[9],
    HEADER[10],
    HEADER[11],
    "r_init",
    "method",
    "runs",
    "successes",
    "success_rate",
    "mean_distance",
    "sd_distance",
    "mean_k_end",
    "mean_distance_all",
    "mean_route_cost",
    "mean_initial_route_cost",
];

/// The summary CSV (header and one row per cell); floats in full precision, missing values empty.
#[must_use]
pub fn summary_csv(summary: &Summary) -> String {
    let opt = |v: Option<f64>| v.map_or_else(String::new, |x| x.to_string());
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record(SUMMARY_HEADER)
        .expect("writing to memory cannot fail");
    for c in summary.cells() {
        let config = config_fields(&c.config);
        w.write_record(config.into_iter().chain([
            c.n.to_string(),
            c.rho.to_string(),
            initial_radius(c.n, c.rho).to_string(),
            c.method.name().to_string(),
            c.runs.to_string(),
            c.successes.to_string(),
            c.success_rate.to_string(),
            opt(c.mean_distance),
            opt(c.sd_distance),
            opt(c.mean_k_end),
            c.mean_distance_all.to_string(),
            opt(c.mean_route_cost),
            opt(c.mean_initial_route_cost),
        ]))
        .expect("writing to memory cannot fail");
    }
    into_string(w)
}

/// The distinct configurations among `rows`, sorted.
#[must_use]
pub fn configs(rows: &[RunRow]) -> Vec<Config> {
    let mut c: Vec<Config> = rows.iter().map(|r| r.config).collect();
    c.sort();
    c.dedup();
    c
}

/// The distinct identities (configuration and producer) among `rows`, sorted. A row of several dogs by this code
/// with its team's hash ([`Producer::of_team`]) counts as its configuration's one-dog identity, so the teams of one
/// sweep are one identity.
#[must_use]
pub fn identities(rows: &[RunRow]) -> Vec<(Config, Producer)> {
    let mut c: Vec<(Config, Producer)> = rows
        .iter()
        .map(|r| {
            if !r.team.is_one()
                && r.producer.version == VERSION
                && r.producer == Producer::of_team(&r.config, r.team)
            {
                (r.config, Producer::of(&r.config))
            } else {
                (r.config, r.producer.clone())
            }
        })
        .collect();
    c.sort();
    c.dedup();
    c
}

/// How the `identities` of a set of rows differ, for a refusal: `model (paper, raw), version (0.1.0, 0.2.0)`:
/// each configuration column and `version` that takes more than one value, with its values; `config_hash`
/// only when nothing else differs (see [`super::identity::differences`]).
#[must_use]
pub fn describe_mix(identities: &[(Config, Producer)]) -> String {
    let mut settings: Vec<(&'static str, Vec<String>)> = Vec::new();
    for (a, b) in identities
        .iter()
        .flat_map(|x| identities.iter().map(move |y| (x, y)))
    {
        for d in differences((&a.0, &a.1), (&b.0, &b.1)) {
            let i = match settings.iter().position(|(s, _)| *s == d.setting) {
                Some(i) => i,
                None => {
                    settings.push((d.setting, Vec::new()));
                    settings.len() - 1
                }
            };
            for v in [d.this, d.other] {
                if !settings[i].1.contains(&v) {
                    settings[i].1.push(v);
                }
            }
        }
    }
    let order = |s: &str| HEADER.iter().position(|h| *h == s).unwrap_or(HEADER.len());
    settings.sort_by_key(|(s, _)| order(s));
    settings
        .into_iter()
        .map(|(s, v)| format!("{s} ({})", v.join(", ")))
        .collect::<Vec<_>>()
        .join(", ")
}
