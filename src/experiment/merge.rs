//! The way back from shards: the runs CSVs of one sweep's shards merged into the file a single machine writes,
//! and everything that is not one complete sweep refused (`sheepdog merge`).
//!
//! [`merge`] takes the shards' rows (any order of files and rows; repeated headers are fine) and checks that
//! they are **one complete sweep**:
//!
//! * one producer and configuration: every row has the `version`, `config_hash` and configuration columns of
//!   the first row (see [`super::record`] for what they identify); a row that differs is named with what differs;
//! * no run twice: each (cell, method, trial) once, its `seed` the trial seed of the row's base seed;
//! * no run missing: every run of the sweep's grid is there.
//!
//! It then returns the rows in the single-machine order (grid order: cells N-major then ρ as listed, inside a
//! cell by trial, then method as listed), so writing them with [`super::record::to_csv_string`] gives the bytes
//! `sheepdog sweep` writes without `--shard`.
//!
//! # The grid: given, or inferred
//! The rows do not record the grid they were run in (see [`super::record`]: the grid is the sweep's extent, not
//! a setting of its runs). So merge checks completeness against either
//!
//! * **the sweep** ([`Extent::Given`]: `sheepdog merge` with the sweep's own flags, `$SWEEP_ARGS`), which must
//!   have the rows' configuration and this code's producer (the merged file is then exactly what `sheepdog sweep`
//!   with those flags writes here); every run of it must be present and no other; or
//! * **the grid the rows span** ([`Extent::Inferred`]): the N values, the ρ values and the methods that occur,
//!   N and ρ ascending and the methods in [`SweepMethod::ALL`] order (the defaults' order), and trials
//!   0..=(the largest trial index). Every run of that product must be present. The limit: what is lost from
//!   **every** shard cannot be seen — a whole N, ρ or method, or the last trials of every cell (say, every task
//!   stopped by its time limit before its last cells). A lost shard, a lost cell of one shard or a truncated
//!   shard is seen, since the other shards span the grid. And the order is the canonical one, which is the
//!   single-machine order only for a sweep over ascending lists with its methods in that order (the defaults).

use std::collections::HashMap;

use super::grid::{Config, Sweep, SweepMethod, Team};
use super::identity::{describe, differences, kind, Producer};
use super::record::{read_located_from, RunRow};
use super::{ExperimentError, Result};
use crate::choice::Choice;
use crate::params::{FatDogs, FlightCombine};

/// The rows of one input (a shard's CSV), each with its line number.
#[derive(Debug, Clone, PartialEq)]
pub struct Input {
    /// Its name in messages (the file's path).
    pub name: String,
    /// Its rows with their line numbers.
    pub rows: Vec<(u64, RunRow)>,
}

impl Input {
    /// Parses the runs CSV `text`, named `name`.
    ///
    /// # Errors
    /// [`ExperimentError::Input`] if `text` is empty (not even the header) or not a runs CSV (naming the line).
    pub fn parse(name: &str, text: &str) -> Result<Self> {
        if text.is_empty() {
            return Err(ExperimentError::Input(format!(
                "{name}: empty file, not a runs CSV (a shard starts with the header line)"
            )));
        }
        Ok(Self {
            name: name.to_string(),
            rows: read_located_from(text.as_bytes(), name)?,
        })
    }
}

/// What the inputs are checked against.
#[derive(Debug, Clone, Copy)]
pub enum Extent<'a> {
    /// The grid the rows span (see the module documentation for its limit).
    Inferred,
    /// This sweep, with this code as its producer.
    Given(&'a Sweep),
}

/// A successful merge.
#[derive(Debug, Clone, PartialEq)]
pub struct Merged {
    /// Every run of the sweep once, in the single-machine order.
    pub rows: Vec<RunRow>,
    /// The sweep they complete (given, or inferred from the rows).
    pub sweep: Sweep,
}

/// A run in messages: `N = 20, ρ = 0.001, reverse, trial 3` (with several dogs: `N = 20, ρ = 0.001, 2 dogs
/// (sum, partitioned), fat, trial 3`).
fn run_name(n: usize, rho: f64, team: Team, method: SweepMethod, trial: u32) -> String {
    if team.is_one() {
        format!("N = {n}, ρ = {rho}, {method}, trial {trial}")
    } else {
        format!(
            "N = {n}, ρ = {rho}, {}, {method}, trial {trial}",
            team.describe()
        )
    }
}

/// A grid in messages: `N 10,20 × ρ 0.001,0.0012 × fat,reverse × 8 trials`.
#[must_use]
pub fn describe_grid(sweep: &Sweep) -> String {
    let list = |v: Vec<String>| v.join(",");
    let dogs = if sweep.is_one_dog() {
        String::new()
    } else {
        format!(
            " × M {} (FAT {}, flight {})",
            list(sweep.dogs().iter().map(ToString::to_string).collect()),
            list(
                sweep
                    .fat_dogs()
                    .iter()
                    .map(|r| r.name().to_string())
                    .collect()
            ),
            sweep.flight_combine().name()
        )
    };
    format!(
        "N {} × ρ {}{dogs} × {} × {} trials",
        list(sweep.ns().iter().map(ToString::to_string).collect()),
        list(sweep.rhos().iter().map(ToString::to_string).collect()),
        list(sweep.methods().iter().map(ToString::to_string).collect()),
        sweep.trials()
    )
}

/// The sweep the rows span: N and ρ ascending, M ascending, the methods in [`SweepMethod::ALL`] order, FAT's
/// rules in their `ALL` order, trials up to the largest index, under `config`.
fn infer(config: Config, rows: impl Iterator<Item = RunRow>) -> Result<Sweep> {
    let (mut ns, mut rhos, mut methods, mut trials) = (Vec::new(), Vec::new(), Vec::new(), 0);
    let (mut dogs, mut rules, mut combines) = (Vec::new(), Vec::new(), Vec::new());
    for r in rows {
        ns.push(r.n);
        rhos.push(r.rho);
        methods.push(r.method);
        trials = trials.max(r.trial + 1);
        dogs.push(r.team.dogs);
        rules.extend(r.team.fat_dogs);
        combines.extend(r.team.flight_combine);
    }
    dogs.sort_unstable();
    dogs.dedup();
    rules.sort_by_key(|r| FatDogs::ALL.iter().position(|x| x == r));
    rules.dedup();
    if rules.is_empty() {
        rules.push(FatDogs::Shared);
    }
    combines.sort_by_key(|c| FlightCombine::ALL.iter().position(|x| x == c));
    combines.dedup();
    if combines.len() > 1 {
        return Err(ExperimentError::Input(
            "cannot infer the sweep from the rows: they mix the flight combines sum and mean (a sweep has one)"
                .into(),
        ));
    }
    let combine = combines.first().copied().unwrap_or_default();
    ns.sort_unstable();
    ns.dedup();
    rhos.sort_by(f64::total_cmp);
    rhos.dedup_by(|a, b| a.to_bits() == b.to_bits());
    methods.sort_by_key(|m| m.index());
    methods.dedup_by(|a, b| a.name() == b.name());
    Sweep::new(config, ns, rhos, methods, trials)
        .and_then(|s| s.with_team(dogs, rules, combine))
        .map_err(|e| ExperimentError::Input(format!("cannot infer the sweep from the rows: {e}")))
}

/// Checks that `inputs` are one complete sweep (see the module documentation) and returns its rows in the
/// single-machine order.
///
/// # Errors
/// [`ExperimentError::Input`] with one line naming the first problem: no rows at all; a row of another
/// producer or configuration than the first row (or than the given sweep); a run outside the grid, with a seed
/// that is not its trial's, or present twice (naming both places); runs missing (how many, with examples).
pub fn merge(inputs: &[Input], extent: Extent<'_>) -> Result<Merged> {
    let input = |m: String| Err(ExperimentError::Input(m));
    let all = || {
        inputs
            .iter()
            .flat_map(|i| i.rows.iter().map(move |(line, r)| (&i.name, *line, r)))
    };
    let Some((first_name, first_line, first)) = all().next() else {
        return input(format!(
            "no runs in {}: only header lines (nothing to merge)",
            match inputs {
                [one] => one.name.clone(),
                _ => format!("the {} files", inputs.len()),
            }
        ));
    };
    let (config, producer) = match extent {
        Extent::Given(sweep) => {
            let ours = (
                *sweep.config(),
                Producer::of_team(sweep.config(), first.team),
            );
            let d = differences((&first.config, &first.producer), (&ours.0, &ours.1));
            if !d.is_empty() {
                let ours = if kind(&d) == "another configuration" {
                    "the flags"
                } else {
                    "this sheepdog"
                };
                return input(format!(
                    "{first_name}:{first_line}: not a run of the sweep the flags describe, but of {}: {}",
                    kind(&d),
                    describe(&d, ours)
                ));
            }
            ours
        }
        Extent::Inferred => (first.config, first.producer.clone()),
    };
    // Each team hashes its own settings (M and the combine where M > 1): a row's producer is this code's for its
    // team under the sweep, or (inferred) the first row's of the same team, of the first row's version.
    let mut by_team: HashMap<Team, Producer> = HashMap::new();
    by_team.insert(first.team.hashed(), producer.clone());
    for (name, line, r) in all() {
        let producer = match extent {
            Extent::Given(sweep) => Producer::of_team(sweep.config(), r.team),
            Extent::Inferred => by_team
                .entry(r.team.hashed())
                .or_insert_with(|| Producer {
                    version: producer.version.clone(),
                    config_hash: r.producer.config_hash,
                })
                .clone(),
        };
        let d = differences((&r.config, &r.producer), (&config, &producer));
        if !d.is_empty() {
            let other = format!("{first_name}:{first_line}");
            return input(format!(
                "{name}:{line}: a run of {} than {other}: {}",
                kind(&d),
                describe(&d, &other)
            ));
        }
    }
    let sweep = match extent {
        Extent::Given(sweep) => sweep.clone(),
        Extent::Inferred => infer(config, all().map(|(_, _, r)| r.clone()))?,
    };
    let jobs = sweep.jobs(super::grid::Shard::WHOLE);
    let index: HashMap<(usize, u64, usize, Team, u32), usize> = jobs
        .iter()
        .enumerate()
        .map(|(i, j)| {
            (
                (
                    j.cell.n,
                    j.cell.rho.to_bits(),
                    j.method.index(),
                    j.team,
                    j.trial,
                ),
                i,
            )
        })
        .collect();
    let mut slots: Vec<Option<(&String, u64, &RunRow)>> = vec![None; jobs.len()];
    for (name, line, r) in all() {
        let here = || run_name(r.n, r.rho, r.team, r.method, r.trial);
        let Some(&i) = index.get(&(r.n, r.rho.to_bits(), r.method.index(), r.team, r.trial)) else {
            return input(format!(
                "{name}:{line}: run {} is not part of the sweep ({})",
                here(),
                describe_grid(&sweep)
            ));
        };
        if r.seed != jobs[i].seed {
            return input(format!(
                "{name}:{line}: run {} has seed {}, but its trial seed under base seed {} is {}: an edited or \
                 corrupt row",
                here(),
                r.seed,
                config.base_seed,
                jobs[i].seed
            ));
        }
        if let Some((other, other_line, _)) = slots[i] {
            return input(format!(
                "{name}:{line}: duplicate run {} (also in {other}:{other_line})",
                here()
            ));
        }
        slots[i] = Some((name, line, r));
    }
    let missing: Vec<usize> = (0..jobs.len()).filter(|&i| slots[i].is_none()).collect();
    if !missing.is_empty() {
        let examples: Vec<String> = missing
            .iter()
            .take(3)
            .map(|&i| {
                let j = &jobs[i];
                run_name(j.cell.n, j.cell.rho, j.team, j.method, j.trial)
            })
            .collect();
        return input(format!(
            "missing {} of the {} runs of the sweep ({}), e.g. {}{}",
            missing.len(),
            jobs.len(),
            describe_grid(&sweep),
            examples.join("; "),
            if missing.len() > examples.len() {
                "; …"
            } else {
                ""
            }
        ));
    }
    let rows = slots
        .into_iter()
        .map(|s| s.expect("every slot is filled").2.clone())
        .collect();
    Ok(Merged { rows, sweep })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::grid::Shard;
    use crate::experiment::record::to_csv_string;
    use crate::experiment::run_job;

    fn sweep() -> Sweep {
        let config = Config {
            max_steps: 60,
            iterations: 30,
            ..Config::default()
        };
        Sweep::with_method_names(
            config,
            vec![6, 5],
            vec![0.002, 0.001],
            &["fat", "reverse"],
            3,
        )
        .unwrap()
    }

    fn shards(sweep: &Sweep, count: u64) -> Vec<Input> {
        (1..=count)
            .rev()
            .map(|i| {
                let shard = Shard { index: i, count };
                let rows: Vec<RunRow> = sweep
                    .jobs(shard)
                    .iter()
                    .map(|j| run_job(sweep.config(), j).unwrap())
                    .collect();
                Input::parse(&format!("shard-{i}.csv"), &to_csv_string(&rows)).unwrap()
            })
            .collect()
    }

    #[test]
    fn shards_merge_into_the_single_machine_order() {
        let s = sweep();
        let whole: Vec<RunRow> = s
            .jobs(Shard::WHOLE)
            .iter()
            .map(|j| run_job(s.config(), j).unwrap())
            .collect();
        let parts = shards(&s, 3);
        let merged = merge(&parts, Extent::Given(&s)).unwrap();
        assert_eq!(merged.rows, whole, "the sweep's own order (N 6 before 5)");
        // Inferred: the same runs in the canonical order (ascending lists).
        let inferred = merge(&parts, Extent::Inferred).unwrap();
        assert_eq!(inferred.sweep.ns(), [5, 6]);
        assert_eq!(inferred.sweep.trials(), 3);
        let mut sorted = whole.clone();
        crate::experiment::record::sort_canonical(&mut sorted);
        assert_eq!(inferred.rows, sorted);
    }

    #[test]
    fn what_inference_cannot_see_the_sweep_flags_do() {
        let s = sweep();
        let mut parts = shards(&s, 2);
        for p in &mut parts {
            p.rows.retain(|(_, r)| r.n != 5);
        }
        assert_eq!(merge(&parts, Extent::Inferred).unwrap().sweep.ns(), [6]);
        let e = merge(&parts, Extent::Given(&s)).unwrap_err().to_string();
        assert!(
            e.starts_with("missing 12 of the 24 runs of the sweep (N 6,5 × ρ 0.002,0.001 × fat,reverse × 3 trials), e.g. N = 5, ρ = 0.002, fat, trial 0; "),
            "{e}"
        );
    }
}
