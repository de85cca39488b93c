//! What a sweep is: its configuration, its grid of cells, its methods ([`SweepMethod`], in `method.rs`), its jobs
//! and their seeds, and the shards. Its settings as text, and back to flags, are [`super::settings`]'s.
//!
//! Everything here is plain data and compiles for `wasm32` too: a browser running a sweep in workers builds the
//! same [`Sweep`], hands out the same [`Job`]s with the same [`trial_seed`]s and gets the same rows.

use std::cmp::Ordering;

use serde::Serialize;

use crate::choice::Choice;
use crate::guidance::{Method, ProposedOptions, ReplanOptions};
use crate::params::{self, DogStart, FatDogs, FlightCombine, ModelOptions, Params};
use crate::rng::derive_seed;
use crate::route::{Solver, DEFAULT_ITERATIONS};

pub use super::method::SweepMethod;
use super::{ExperimentError, Result};

/// The paper's flock sizes N (Table 1).
pub const DEFAULT_NS: [usize; 5] = [10, 20, 30, 40, 50];
/// The paper's initial densities ρ (Table 1).
pub const DEFAULT_RHOS: [f64; 5] = [0.0006, 0.0008, 0.0010, 0.0012, 0.0014];
/// The paper's methods, FAT and the proposed method with each RLS operator: the first four of
/// [`SweepMethod::ALL`], with the paper's 10 000 iterations.
pub const DEFAULT_METHODS: &[SweepMethod] = SweepMethod::ALL.split_at(4).0;
/// The paper's number of trials per cell and method.
pub const DEFAULT_TRIALS: u32 = 100;
/// The paper's censoring time T.
pub const DEFAULT_MAX_STEPS: u32 = 10_000;

/// The settings shared by every run of a sweep (written into every row, so readings never mix silently).
///
/// Configurations are ordered as the rows of a sorted runs file: by the names of the model, the switch rule and
/// the nearest-sheep scope, then by T, the RLS iterations, the base seed, the dog's start and the re-planning
/// settings. Serialised into the [`super::identity::Settings`] that `config_hash` hashes, so a field added here
/// joins every row's identity (an option added later only where it is set, so existing configurations keep
/// their hash).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
pub struct Config {
    /// The model reading: a preset or any options (written as [`ModelOptions::name`], e.g. `lab+range=20`, in
    /// the runs CSV and in the serialised settings, so a preset serialises as its name, as it always has).
    #[serde(serialize_with = "serialize_model_name")]
    pub model: ModelOptions,
    /// The proposed method's options (recorded in FAT rows too, where they have no effect).
    pub options: ProposedOptions,
    /// T: the censoring time.
    pub max_steps: u32,
    /// RLS iterations (recorded in every row; only the RLS operators use it).
    pub iterations: u32,
    /// The base seed the trial seeds derive from.
    pub base_seed: u64,
    /// Where the dog starts (Table 1's fixed x_d\[0\], or drawn per seed). Serialised only when random, so a
    /// configuration with the fixed start keeps the `config_hash` it had before the option existed.
    #[serde(skip_serializing_if = "DogStart::is_fixed")]
    pub dog_start: DogStart,
    /// The re-planning method's triggers and path start (recorded in every row; only the `replan-*` methods
    /// use them, and a sweep with one needs a trigger; off in a sweep without). Serialised only when not
    /// [`ReplanOptions::NEVER`], for the same reason.
    #[serde(skip_serializing_if = "ReplanOptions::is_never")]
    pub replan: ReplanOptions,
}

fn serialize_model_name<S: serde::Serializer>(
    model: &ModelOptions,
    s: S,
) -> std::result::Result<S::Ok, S::Error> {
    s.serialize_str(&model.name())
}

impl Default for Config {
    /// The paper's protocol: literal model, default options, T = 10 000, 10 000 RLS iterations, base seed 1,
    /// Table 1's dog start, no re-planning (a sweep with a `replan-*` method needs a trigger).
    fn default() -> Self {
        Self {
            model: ModelOptions::paper(),
            options: ProposedOptions::default(),
            max_steps: DEFAULT_MAX_STEPS,
            iterations: DEFAULT_ITERATIONS,
            base_seed: 1,
            dog_start: DogStart::Fixed,
            replan: ReplanOptions::NEVER,
        }
    }
}

/// A re-planning trigger as a CSV field and in words: its value, or empty / `off`.
pub(crate) fn trigger_text<T: std::fmt::Display>(t: Option<T>, off: &str) -> String {
    t.map_or_else(|| off.to_string(), |v| v.to_string())
}

/// The team of one run (issue 25, docs/several-dogs.md): M, and where M > 1 how eq. 7 combines the dogs and, for
/// FAT, the target rule. A run of one dog has neither ([`Team::ONE`]): with one dog both options change nothing,
/// so a one-dog row is the same whatever a sweep sets them to, and the same as before they existed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Team {
    /// M, 1..=[`params::MAX_DOGS`].
    pub dogs: usize,
    /// How eq. 7 combines the dogs: `Some` exactly where M > 1.
    pub flight_combine: Option<FlightCombine>,
    /// FAT's target rule: `Some` exactly for a FAT run with M > 1.
    pub fat_dogs: Option<FatDogs>,
}

impl Default for Team {
    fn default() -> Self {
        Team::ONE
    }
}

impl Team {
    /// One dog: the paper's.
    pub const ONE: Team = Team {
        dogs: 1,
        flight_combine: None,
        fat_dogs: None,
    };

    /// The team of `dogs` dogs combined by `combine`, FAT's rule `fat` (for a FAT run), normalised: with one
    /// dog, [`Team::ONE`].
    #[must_use]
    pub fn of(dogs: usize, combine: FlightCombine, fat: Option<FatDogs>) -> Self {
        if dogs <= 1 {
            return Team::ONE;
        }
        Team {
            dogs,
            flight_combine: Some(combine),
            fat_dogs: fat,
        }
    }

    /// Whether this is one dog.
    #[must_use]
    pub fn is_one(&self) -> bool {
        self.dogs == 1
    }

    /// The team without FAT's rule: what the run's `config_hash` covers (the rule, like the method, is the
    /// row's own column).
    #[must_use]
    pub fn hashed(&self) -> Self {
        Team {
            fat_dogs: None,
            ..*self
        }
    }

    /// `params` with this team (M, the combine and FAT's rule where set; the one-dog defaults otherwise).
    #[must_use]
    pub fn apply(&self, params: Params) -> Params {
        Params {
            dogs: self.dogs,
            flight_combine: self.flight_combine.unwrap_or_default(),
            fat_dogs: self.fat_dogs.unwrap_or_default(),
            ..params
        }
    }

    /// The order of runs within a cell and trial and of sorted rows: M, then the combine, then the rule.
    pub(crate) fn sort_key(&self) -> (usize, Option<usize>, Option<usize>) {
        (
            self.dogs,
            self.flight_combine
                .map(|c| FlightCombine::ALL.iter().position(|x| *x == c).unwrap_or(0)),
            self.fat_dogs
                .map(|r| FatDogs::ALL.iter().position(|x| *x == r).unwrap_or(0)),
        )
    }

    /// The team in words: `1 dog`, `3 dogs (sum, partitioned)`.
    #[must_use]
    pub fn describe(&self) -> String {
        if self.is_one() {
            return "1 dog".into();
        }
        let mut parts = vec![self.flight_combine.unwrap_or_default().name()];
        if let Some(r) = self.fat_dogs {
            parts.push(r.name());
        }
        format!("{} dogs ({})", self.dogs, parts.join(", "))
    }
}

/// Whether `method` runs with `dogs` dogs (FAT always; the other methods as [`crate::world::World`] accepts them:
/// probed once on a small flock, so a method that gains several dogs is swept with them without a change here).
#[must_use]
pub fn runs_with_dogs(config: &Config, method: &SweepMethod, dogs: usize) -> bool {
    if dogs <= 1 || *method == SweepMethod::Fat {
        return true;
    }
    let params = Params {
        max_steps: 1,
        ..Team::of(dogs, FlightCombine::Sum, None).apply(config.params(2, 0.001))
    };
    let probe = method.with_iterations(1);
    // Only a refusal naming `dogs` says the method does not take several dogs; any other error is the run's own
    // and is reported when the job runs.
    match crate::world::World::new(params, &config.method(&probe), 0) {
        Ok(_) => true,
        Err(e) => e.field() != Some("dogs"),
    }
}

impl Config {
    /// Table 1 with flock (`n`, `rho`), this configuration's model, T and dog start.
    #[must_use]
    pub fn params(&self, n: usize, rho: f64) -> Params {
        Params {
            max_steps: self.max_steps,
            model: self.model,
            dog_start_mode: self.dog_start,
            ..Params::with_flock(n, rho)
        }
    }

    /// [`Config::params`] with the team `team` ([`Team::apply`]).
    #[must_use]
    pub fn team_params(&self, n: usize, rho: f64, team: Team) -> Params {
        team.apply(self.params(n, rho))
    }

    /// The guidance method of `m` under this configuration.
    #[must_use]
    pub fn method(&self, m: &SweepMethod) -> Method {
        m.guidance(self.options, self.replan)
    }

    /// The configuration in words, for titles and reports: `model paper, switch all-joined, nearest gathered,
    /// T = 10000, RLS iterations 10000, base seed 1, dog start fixed, re-planning every 100 / drift 20 / from
    /// dog`.
    #[must_use]
    pub fn describe(&self) -> String {
        format!(
            "model {}, switch {}, nearest {}, T = {}, RLS iterations {}, base seed {}, dog start {}, \
             re-planning every {} / drift {} / from {}",
            self.model,
            self.options.switch,
            self.options.nearest,
            self.max_steps,
            self.iterations,
            self.base_seed,
            self.dog_start,
            trigger_text(self.replan.every, "off"),
            trigger_text(self.replan.drift, "off"),
            self.replan.from
        )
    }

    #[allow(clippy::type_complexity)]
    fn sort_key(
        &self,
    ) -> (
        (String, &'static str, &'static str, u32, u32, u64),
        (&'static str, Option<u32>, Option<u64>, &'static str),
    ) {
        (
            (
                self.model.name(),
                self.options.switch.name(),
                self.options.nearest.name(),
                self.max_steps,
                self.iterations,
                self.base_seed,
            ),
            (
                self.dog_start.name(),
                self.replan.every,
                // A validated D is finite and positive, where the bit order is the numeric order.
                self.replan.drift.map(f64::to_bits),
                self.replan.from.name(),
            ),
        )
    }
}

impl PartialOrd for Config {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Config {
    fn cmp(&self, other: &Self) -> Ordering {
        self.sort_key().cmp(&other.sort_key())
    }
}

/// The configuration as its CSV columns: `model=paper switch=all-joined nearest=gathered max_steps=10000
/// iterations=10000 base_seed=1 dog_start_mode=fixed replan_every=100 replan_drift=20 replan_from=dog` (an off
/// trigger is empty).
impl std::fmt::Display for Config {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "model={} switch={} nearest={} max_steps={} iterations={} base_seed={} dog_start_mode={} \
             replan_every={} replan_drift={} replan_from={}",
            self.model,
            self.options.switch,
            self.options.nearest,
            self.max_steps,
            self.iterations,
            self.base_seed,
            self.dog_start,
            trigger_text(self.replan.every, ""),
            trigger_text(self.replan.drift, ""),
            self.replan.from
        )
    }
}

/// The seed of trial `trial` of cell (`n`, `rho`): `derive_seed(base, [n, rho.to_bits(), trial])`.
#[must_use]
pub fn trial_seed(base: u64, n: usize, rho: f64, trial: u32) -> u64 {
    derive_seed(base, &[n as u64, rho.to_bits(), u64::from(trial)])
}

/// One cell of the grid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cell {
    /// The cell's index in grid order (N-major, then ρ).
    pub index: usize,
    /// N.
    pub n: usize,
    /// ρ.
    pub rho: f64,
}

/// One run of a sweep.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Job {
    /// The cell.
    pub cell: Cell,
    /// The trial index within the cell (0-based).
    pub trial: u32,
    /// The method's index in the sweep's method list.
    pub method_index: usize,
    /// The method.
    pub method: SweepMethod,
    /// The trial seed ([`trial_seed`]).
    pub seed: u64,
    /// The team ([`Team::ONE`] unless the sweep lists several dogs).
    pub team: Team,
    /// The job's place among the jobs of its cell and trial (0-based, in grid order).
    pub slot: usize,
}

/// A deterministic slice of a sweep: shard `index` of `count` (1-based), written `i/n`.
///
/// Shard `i/n` holds the trials whose seed is congruent to `i − 1` modulo `n` (with all their methods). The
/// trial seeds are well mixed, so the shards are balanced across cells, and the assignment does not depend on
/// the order or extent of the lists, so extending a grid never moves a run to another shard.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// 1..=count.
    pub index: u64,
    /// The number of shards, ≥ 1.
    pub count: u64,
}

impl Shard {
    /// The whole sweep (`1/1`).
    pub const WHOLE: Shard = Shard { index: 1, count: 1 };

    /// Whether the trial with this seed belongs to the shard.
    #[must_use]
    pub fn contains(&self, seed: u64) -> bool {
        seed % self.count == self.index - 1
    }
}

impl std::str::FromStr for Shard {
    type Err = ExperimentError;
    fn from_str(s: &str) -> Result<Self> {
        let bad =
            || ExperimentError::Input(format!("invalid shard {s:?}: expected i/n with 1 ≤ i ≤ n"));
        let (i, n) = s.split_once('/').ok_or_else(bad)?;
        let index: u64 = i.trim().parse().map_err(|_| bad())?;
        let count: u64 = n.trim().parse().map_err(|_| bad())?;
        if count == 0 || index == 0 || index > count {
            return Err(bad());
        }
        Ok(Shard { index, count })
    }
}

impl std::fmt::Display for Shard {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

/// A sweep: a configuration, the N and ρ lists, the methods and the number of trials; and the teams (issue 25):
/// the M list, FAT's target rules and the flight combine (one dog unless set, [`Sweep::with_team`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Sweep {
    config: Config,
    ns: Vec<usize>,
    rhos: Vec<f64>,
    methods: Vec<SweepMethod>,
    trials: u32,
    dogs: Vec<usize>,
    fat_dogs: Vec<FatDogs>,
    flight_combine: FlightCombine,
    /// The (M, method index) pairs whose method does not run with M dogs ([`runs_with_dogs`]).
    without: Vec<(usize, usize)>,
}

impl Sweep {
    /// The paper's sweep under `config` (the default lists, 100 trials).
    #[must_use]
    pub fn paper(config: Config) -> Self {
        let methods = DEFAULT_METHODS
            .iter()
            .map(|m| m.with_iterations(config.iterations))
            .collect();
        Self {
            config,
            ns: DEFAULT_NS.to_vec(),
            rhos: DEFAULT_RHOS.to_vec(),
            methods,
            trials: DEFAULT_TRIALS,
            dogs: vec![1],
            fat_dogs: vec![FatDogs::Shared],
            flight_combine: FlightCombine::Sum,
            without: Vec::new(),
        }
    }

    /// A sweep over the given lists.
    ///
    /// # Errors
    /// [`ExperimentError::Setting`] for an empty or repeated list entry, zero trials, or a method whose solver
    /// disagrees with `config.iterations`; [`ExperimentError::Model`] for an N, ρ, T or budget out of range.
    pub fn new(
        config: Config,
        ns: Vec<usize>,
        rhos: Vec<f64>,
        methods: Vec<SweepMethod>,
        trials: u32,
    ) -> Result<Self> {
        let refuse =
            |field: &'static str, reason: &'static str, value: Option<String>, message: String| {
                Err(ExperimentError::Setting {
                    field,
                    reason,
                    value,
                    message,
                })
            };
        for (field, empty, what) in [
            ("n", ns.is_empty(), "N"),
            ("density", rhos.is_empty(), "ρ"),
            ("method", methods.is_empty(), "method"),
        ] {
            if empty {
                return refuse(
                    field,
                    "empty",
                    None,
                    format!("the {what} list must not be empty"),
                );
            }
        }
        if trials == 0 {
            return refuse("trials", "zero", None, "--trials must be at least 1".into());
        }
        for (i, n) in ns.iter().enumerate() {
            params::validate_n(*n)?;
            if ns[..i].contains(n) {
                return refuse(
                    "n",
                    "twice",
                    Some(n.to_string()),
                    format!("N = {n} is listed twice"),
                );
            }
        }
        for (i, rho) in rhos.iter().enumerate() {
            params::validate_density(*rho)?;
            if rhos[..i].iter().any(|r| r.to_bits() == rho.to_bits()) {
                return refuse(
                    "density",
                    "twice",
                    Some(rho.to_string()),
                    format!("ρ = {rho} is listed twice"),
                );
            }
        }
        for (i, m) in methods.iter().enumerate() {
            if let Some(solver) = m.solver() {
                solver.validate()?;
            }
            if methods[..i].iter().any(|o| o.name() == m.name()) {
                return refuse(
                    "method",
                    "twice",
                    Some(m.name().to_string()),
                    format!("method {} is listed twice", m.name()),
                );
            }
            if let Some(Solver::Rls { iterations, .. }) = m.solver() {
                if iterations != config.iterations {
                    return refuse(
                        "iterations",
                        "mismatch",
                        Some(iterations.to_string()),
                        format!(
                            "method {} has {iterations} RLS iterations but the sweep records {}",
                            m.name(),
                            config.iterations
                        ),
                    );
                }
            }
        }
        config.params(ns[0], rhos[0]).validate()?;
        if methods.iter().any(|m| m.replans()) {
            let r = config.replan;
            if r.every.is_none() && r.drift.is_none() {
                return refuse(
                    "replan_every",
                    "no_trigger",
                    None,
                    "the replan-* methods need a trigger: set replan every K and/or drift D".into(),
                );
            }
            r.validate(config.max_steps)?;
        }
        Ok(Self {
            config,
            ns,
            rhos,
            methods,
            trials,
            dogs: vec![1],
            fat_dogs: vec![FatDogs::Shared],
            flight_combine: FlightCombine::Sum,
            without: Vec::new(),
        })
    }

    /// This sweep over the teams of `dogs` dogs (each M in 1..=[`params::MAX_DOGS`], once), FAT with each of the
    /// target rules `fat_dogs` where M > 1 (one FAT run where M = 1, where the rule changes nothing), the dogs'
    /// flight terms combined by `combine` where M > 1. Every method runs with every M it can run with
    /// ([`runs_with_dogs`]); see [`Sweep::skipped_teams`] for the others.
    ///
    /// # Errors
    /// [`ExperimentError::Setting`] naming `dogs` or `fat_dogs` for an empty or repeated list entry;
    /// [`ExperimentError::Model`] naming `dogs` for an M out of range.
    pub fn with_team(
        mut self,
        dogs: Vec<usize>,
        fat_dogs: Vec<FatDogs>,
        combine: FlightCombine,
    ) -> Result<Self> {
        let refuse = |field: &'static str, reason: &'static str, value: Option<String>, message| {
            Err(ExperimentError::Setting {
                field,
                reason,
                value,
                message,
            })
        };
        if dogs.is_empty() {
            return refuse("dogs", "empty", None, "the M list must not be empty".into());
        }
        if fat_dogs.is_empty() {
            return refuse(
                "fat_dogs",
                "empty",
                None,
                "the list of FAT's target rules must not be empty".into(),
            );
        }
        for (i, m) in dogs.iter().enumerate() {
            params::validate_dogs(*m)?;
            if dogs[..i].contains(m) {
                return refuse(
                    "dogs",
                    "twice",
                    Some(m.to_string()),
                    format!("M = {m} is listed twice"),
                );
            }
        }
        for (i, r) in fat_dogs.iter().enumerate() {
            if fat_dogs[..i].contains(r) {
                return refuse(
                    "fat_dogs",
                    "twice",
                    Some(r.name().to_string()),
                    format!("FAT's target rule {} is listed twice", r.name()),
                );
            }
        }
        self.without = dogs
            .iter()
            .flat_map(|&m| {
                let config = self.config;
                self.methods
                    .iter()
                    .enumerate()
                    .filter(move |(_, method)| !runs_with_dogs(&config, method, m))
                    .map(move |(i, _)| (m, i))
            })
            .collect();
        self.dogs = dogs;
        self.fat_dogs = fat_dogs;
        self.flight_combine = combine;
        Ok(self)
    }

    /// The M list.
    #[must_use]
    pub fn dogs(&self) -> &[usize] {
        &self.dogs
    }

    /// FAT's target rules (for M > 1).
    #[must_use]
    pub fn fat_dogs(&self) -> &[FatDogs] {
        &self.fat_dogs
    }

    /// How eq. 7 combines the dogs (for M > 1).
    #[must_use]
    pub fn flight_combine(&self) -> FlightCombine {
        self.flight_combine
    }

    /// Whether the sweep has only one dog (the paper's sweep, and every sweep before issue 25).
    #[must_use]
    pub fn is_one_dog(&self) -> bool {
        self.dogs == [1]
    }

    /// The teams method `method_index` runs with, in grid order: per M as listed, FAT once per target rule
    /// where M > 1; none for an M the method cannot run with.
    #[must_use]
    pub fn teams(&self, method_index: usize) -> Vec<Team> {
        let fat = self.methods[method_index] == SweepMethod::Fat;
        let mut out = Vec::new();
        for &m in &self.dogs {
            if self.without.contains(&(m, method_index)) {
                continue;
            }
            if m > 1 && fat {
                out.extend(
                    self.fat_dogs
                        .iter()
                        .map(|&r| Team::of(m, self.flight_combine, Some(r))),
                );
            } else {
                out.push(Team::of(m, self.flight_combine, None));
            }
        }
        out
    }

    /// The (M, method) pairs left out because the method does not run with M dogs.
    #[must_use]
    pub fn skipped_teams(&self) -> Vec<(usize, SweepMethod)> {
        self.without
            .iter()
            .map(|&(m, i)| (m, self.methods[i]))
            .collect()
    }

    /// A sweep over the given lists, its methods by name ([`SweepMethod`]'s [`Choice`] names, RLS with the
    /// configuration's iterations): what `sheepdog sweep --methods fat,reverse` runs.
    ///
    /// # Errors
    /// [`ExperimentError::Model`] naming `method` for an unknown name; otherwise as [`Sweep::new`].
    pub fn with_method_names(
        config: Config,
        ns: Vec<usize>,
        rhos: Vec<f64>,
        methods: &[&str],
        trials: u32,
    ) -> Result<Self> {
        let methods = methods
            .iter()
            .map(|m| SweepMethod::parse_with_iterations(m.trim(), config.iterations))
            .collect::<crate::Result<Vec<_>>>()?;
        Self::new(config, ns, rhos, methods, trials)
    }

    /// The configuration.
    #[must_use]
    pub fn config(&self) -> &Config {
        &self.config
    }

    /// The N list.
    #[must_use]
    pub fn ns(&self) -> &[usize] {
        &self.ns
    }

    /// The ρ list.
    #[must_use]
    pub fn rhos(&self) -> &[f64] {
        &self.rhos
    }

    /// The methods.
    #[must_use]
    pub fn methods(&self) -> &[SweepMethod] {
        &self.methods
    }

    /// Trials per cell and method.
    #[must_use]
    pub fn trials(&self) -> u32 {
        self.trials
    }

    /// The cells in grid order: N-major, then ρ, as listed.
    #[must_use]
    pub fn cells(&self) -> Vec<Cell> {
        let mut out = Vec::with_capacity(self.ns.len() * self.rhos.len());
        for &n in &self.ns {
            for &rho in &self.rhos {
                out.push(Cell {
                    index: out.len(),
                    n,
                    rho,
                });
            }
        }
        out
    }

    /// Every runnable job in grid order (cell, then trial, then M as listed, then method as listed, then FAT's
    /// target rule as listed), restricted to `shard`.
    /// Methods that cannot run on a cell (see [`SweepMethod::supports`]) are left out; see [`Sweep::skipped`].
    #[must_use]
    pub fn jobs(&self, shard: Shard) -> Vec<Job> {
        let mut out = Vec::new();
        for cell in self.cells() {
            for trial in 0..self.trials {
                let seed = trial_seed(self.config.base_seed, cell.n, cell.rho, trial);
                if !shard.contains(seed) {
                    continue;
                }
                let mut slot = 0;
                for &m in &self.dogs {
                    for (method_index, method) in self.methods.iter().enumerate() {
                        if !method.supports(cell.n) {
                            continue;
                        }
                        for team in self.teams(method_index) {
                            if team.dogs != m {
                                continue;
                            }
                            out.push(Job {
                                cell,
                                trial,
                                method_index,
                                method: *method,
                                seed,
                                team,
                                slot,
                            });
                            slot += 1;
                        }
                    }
                }
            }
        }
        out
    }

    /// The (cell, method) pairs left out of [`Sweep::jobs`] because the method cannot run on the cell.
    #[must_use]
    pub fn skipped(&self) -> Vec<(Cell, SweepMethod)> {
        let mut out = Vec::new();
        for cell in self.cells() {
            for m in &self.methods {
                if !m.supports(cell.n) {
                    out.push((cell, *m));
                }
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::ModelPreset;
    use crate::route::Operator;

    #[test]
    fn shard_parsing() {
        assert_eq!(
            "2/3".parse::<Shard>().unwrap(),
            Shard { index: 2, count: 3 }
        );
        for bad in ["0/3", "4/3", "1/0", "x", "1-3", "/3"] {
            assert!(bad.parse::<Shard>().is_err(), "{bad}");
        }
        assert_eq!(Shard { index: 1, count: 4 }.to_string(), "1/4");
    }

    #[test]
    fn paper_sweep_shape() {
        let s = Sweep::paper(Config::default());
        assert_eq!(s.cells().len(), 25);
        assert_eq!(s.jobs(Shard::WHOLE).len(), 25 * 100 * 4);
        assert!(s.skipped().is_empty());
        assert_eq!(s.methods(), DEFAULT_METHODS);
        let names: Vec<_> = s.methods().iter().map(|m| m.name()).collect();
        assert_eq!(names, ["fat", "reverse", "exchange", "jump"]);
    }

    #[test]
    fn configs_print_and_order_by_their_names() {
        assert_eq!(
            Config::default().to_string(),
            "model=paper switch=all-joined nearest=gathered max_steps=10000 iterations=10000 base_seed=1 \
             dog_start_mode=fixed replan_every= replan_drift= replan_from=dog"
        );
        let c = Config {
            replan: ReplanOptions::recommended(),
            ..Config::default()
        };
        assert!(c
            .to_string()
            .ends_with(" replan_every=100 replan_drift=20 replan_from=destination"));
        let off = Config {
            replan: ReplanOptions {
                every: None,
                ..c.replan
            },
            ..c
        };
        assert!(off.to_string().contains(" replan_every= replan_drift=20 "));
        assert!(off
            .describe()
            .contains("re-planning every off / drift 20 / from destination"));
        assert!(off < c, "an off trigger sorts first");
        let mut all: Vec<Config> = ModelPreset::ALL
            .iter()
            .map(|&model| Config {
                model: ModelOptions::preset(model),
                ..c
            })
            .chain(std::iter::once(Config {
                model: ModelOptions {
                    flight_range: Some(20.0),
                    ..ModelOptions::preset(ModelPreset::Lab)
                },
                ..c
            }))
            .collect();
        all.sort();
        let names: Vec<_> = all.iter().map(|c| c.model.name()).collect();
        assert_eq!(
            names,
            [
                "capped",
                "lab",
                "lab+range=20",
                "lab-dog",
                "paper",
                "raw",
                "raw-capped"
            ]
        );
        assert!(all[2]
            .to_string()
            .starts_with("model=lab+range=20 switch=all-joined"));
    }

    #[test]
    fn teams_run_fat_per_rule_and_skip_methods_without_several_dogs() {
        let c = Config::default();
        let m = vec![SweepMethod::Fat, SweepMethod::Strombom];
        let s = Sweep::new(c, vec![10], vec![0.001], m, 2)
            .unwrap()
            .with_team(
                vec![1, 3],
                vec![FatDogs::Shared, FatDogs::Partitioned],
                FlightCombine::Mean,
            )
            .unwrap();
        // Per trial: FAT and Strömbom with one dog, FAT twice with three (Strömbom runs alone).
        assert_eq!(s.skipped_teams(), [(3, SweepMethod::Strombom)]);
        let jobs = s.jobs(Shard::WHOLE);
        assert_eq!(jobs.len(), 2 * 4);
        let teams: Vec<Team> = jobs[..4].iter().map(|j| j.team).collect();
        assert_eq!(
            teams,
            [
                Team::ONE,
                Team::ONE,
                Team::of(3, FlightCombine::Mean, Some(FatDogs::Shared)),
                Team::of(3, FlightCombine::Mean, Some(FatDogs::Partitioned)),
            ]
        );
        let slots: Vec<usize> = jobs[..4].iter().map(|j| j.slot).collect();
        assert_eq!(slots, [0, 1, 2, 3]);
        assert!(
            jobs[..4].iter().all(|j| j.seed == jobs[0].seed),
            "one flock a trial"
        );
        for (dogs, rules, field) in [
            (vec![], vec![FatDogs::Shared], "dogs"),
            (vec![0], vec![FatDogs::Shared], "dogs"),
            (vec![9], vec![FatDogs::Shared], "dogs"),
            (vec![2, 2], vec![FatDogs::Shared], "dogs"),
            (vec![2], vec![], "fat_dogs"),
            (vec![2], vec![FatDogs::Shared, FatDogs::Shared], "fat_dogs"),
        ] {
            let e = s
                .clone()
                .with_team(dogs, rules, FlightCombine::Sum)
                .unwrap_err();
            assert_eq!(e.field(), Some(field), "{e}");
        }
    }

    #[test]
    fn exact_is_skipped_above_its_limit() {
        let c = Config::default();
        let m = vec![
            SweepMethod::Fat,
            SweepMethod::parse_with_iterations("exact", c.iterations).unwrap(),
        ];
        let s = Sweep::new(c, vec![10, 30], vec![0.001], m, 2).unwrap();
        assert_eq!(s.jobs(Shard::WHOLE).len(), 2 * 2 + 2);
        assert_eq!(s.skipped().len(), 1);
    }

    #[test]
    fn bad_lists_are_refused() {
        let c = Config::default();
        let fat = || vec![SweepMethod::Fat];
        assert!(Sweep::new(c, vec![], vec![0.001], fat(), 1).is_err());
        assert!(Sweep::new(c, vec![10, 10], vec![0.001], fat(), 1).is_err());
        assert!(Sweep::new(c, vec![10], vec![0.001, 0.001], fat(), 1).is_err());
        assert!(Sweep::new(c, vec![0], vec![0.001], fat(), 1).is_err());
        assert!(Sweep::new(c, vec![10], vec![-1.0], fat(), 1).is_err());
        assert!(Sweep::new(c, vec![10], vec![0.001], fat(), 0).is_err());
        assert!(Sweep::new(
            c,
            vec![10],
            vec![0.001],
            vec![SweepMethod::Fat, SweepMethod::Fat],
            1
        )
        .is_err());
        let other = SweepMethod::parse_with_iterations("reverse", 5).unwrap();
        assert!(Sweep::new(c, vec![10], vec![0.001], vec![other], 1).is_err());
        // The re-planning settings count only with a replan-* method, which needs a trigger.
        let replan = || vec![SweepMethod::Replan(Solver::paper(Operator::Reverse))];
        let late = Config {
            replan: ReplanOptions {
                every: Some(c.max_steps + 1),
                ..ReplanOptions::NEVER
            },
            ..c
        };
        assert!(Sweep::new(late, vec![10], vec![0.001], fat(), 1).is_ok());
        let e = Sweep::new(late, vec![10], vec![0.001], replan(), 1).unwrap_err();
        assert!(e.to_string().contains("replan_every"), "{e}");
        let e = Sweep::new(c, vec![10], vec![0.001], replan(), 1).unwrap_err();
        assert!(e.to_string().contains("need a trigger"), "{e}");
        let on = Config {
            replan: ReplanOptions::recommended(),
            ..c
        };
        assert!(Sweep::new(on, vec![10], vec![0.001], replan(), 1).is_ok());
    }

    #[test]
    fn methods_by_name_get_the_configurations_iterations() {
        let c = Config {
            iterations: 77,
            ..Config::default()
        };
        let s = Sweep::with_method_names(c, vec![10], vec![0.001], &["fat", " jump"], 1).unwrap();
        assert_eq!(
            s.methods(),
            [
                SweepMethod::Fat,
                SweepMethod::parse_with_iterations("jump", 77).unwrap()
            ]
        );
        let e = Sweep::with_method_names(c, vec![10], vec![0.001], &["fat", "greedy"], 1);
        match e.unwrap_err() {
            ExperimentError::Model(e) => assert_eq!(e.field(), Some("method")),
            other => panic!("{other}"),
        }
        assert!(Sweep::with_method_names(c, vec![10], vec![0.001], &["fat", "fat"], 1).is_err());
    }

    #[test]
    fn refused_settings_name_their_field() {
        let c = Config::default();
        let fat = || vec![SweepMethod::Fat];
        let field = |r: Result<Sweep>| r.unwrap_err().field();
        assert_eq!(
            field(Sweep::new(c, vec![], vec![0.001], fat(), 1)),
            Some("n")
        );
        assert_eq!(
            field(Sweep::new(c, vec![10], vec![], fat(), 1)),
            Some("density")
        );
        assert_eq!(
            field(Sweep::new(c, vec![10], vec![0.001], vec![], 1)),
            Some("method")
        );
        assert_eq!(
            field(Sweep::new(c, vec![10], vec![0.001], fat(), 0)),
            Some("trials")
        );
        assert_eq!(
            field(Sweep::new(c, vec![10, 10], vec![0.001], fat(), 1)),
            Some("n")
        );
        assert_eq!(
            field(Sweep::new(c, vec![0], vec![0.001], fat(), 1)),
            Some("n")
        );
        let rhos = vec![0.001, 0.001];
        assert_eq!(
            field(Sweep::new(c, vec![10], rhos, fat(), 1)),
            Some("density")
        );
        assert_eq!(
            field(Sweep::new(c, vec![10], vec![-1.0], fat(), 1)),
            Some("density")
        );
        let twice = vec![SweepMethod::Fat, SweepMethod::Fat];
        assert_eq!(
            field(Sweep::new(c, vec![10], vec![0.001], twice, 1)),
            Some("method")
        );
        let other = vec![SweepMethod::parse_with_iterations("reverse", 5).unwrap()];
        assert_eq!(
            field(Sweep::new(c, vec![10], vec![0.001], other, 1)),
            Some("iterations")
        );
        let long = Config {
            max_steps: u32::MAX,
            ..c
        };
        assert_eq!(
            field(Sweep::new(long, vec![10], vec![0.001], fat(), 1)),
            Some("max_steps")
        );
    }
}
