//! What a sweep is: its configuration, its grid of cells, its jobs and their seeds, and the shards.

use crate::choice::Choice;
use crate::guidance::{Method, ProposedOptions};
use crate::params::{self, ModelOptions, ModelPreset, Params};
use crate::rng::derive_seed;
use crate::route::{Solver, DEFAULT_ITERATIONS, MAX_EXACT_N};

use super::{ExperimentError, Result};

/// The paper's flock sizes N (Table 1).
pub const DEFAULT_NS: [usize; 5] = [10, 20, 30, 40, 50];
/// The paper's initial densities ρ (Table 1).
pub const DEFAULT_RHOS: [f64; 5] = [0.0006, 0.0008, 0.0010, 0.0012, 0.0014];
/// The paper's methods: FAT and the proposed method with each RLS operator.
pub const DEFAULT_METHODS: [&str; 4] = ["fat", "reverse", "exchange", "jump"];
/// The paper's number of trials per cell and method.
pub const DEFAULT_TRIALS: u32 = 100;
/// The paper's censoring time T.
pub const DEFAULT_MAX_STEPS: u32 = 10_000;
/// The canonical order of the method names (for files, tables and panels); unknown names come after, sorted.
pub const METHOD_ORDER: [&str; 6] = ["fat", "reverse", "exchange", "jump", "two-opt", "exact"];

/// The rank of a method name in [`METHOD_ORDER`] (unknown names rank after every known one).
pub fn method_rank(name: &str) -> usize {
    METHOD_ORDER
        .iter()
        .position(|m| *m == name)
        .unwrap_or(METHOD_ORDER.len())
}

/// One method of a sweep: FAT, or the proposed method with a route solver.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum SweepMethod {
    /// Farthest Agent Targeting.
    Fat,
    /// The proposed method with this route solver.
    Proposed(Solver),
}

impl SweepMethod {
    /// The method by name (`fat`, `reverse`, `exchange`, `jump`, `two-opt`, `exact`), RLS with `iterations`.
    ///
    /// # Errors
    /// [`ExperimentError::Input`] for an unknown name or an iteration count out of range.
    pub fn parse(name: &str, iterations: u32) -> Result<Self> {
        if name == "fat" {
            return Ok(SweepMethod::Fat);
        }
        Solver::parse_with_iterations(name, u64::from(iterations))
            .map(SweepMethod::Proposed)
            .map_err(|_| {
                ExperimentError::Input(format!(
                    "invalid method {name:?}: must be one of fat, reverse, exchange, jump, two-opt, exact"
                ))
            })
    }

    /// The method's name in files and on the command line.
    pub fn name(&self) -> &'static str {
        match self {
            SweepMethod::Fat => "fat",
            SweepMethod::Proposed(s) => s.name(),
        }
    }

    /// Whether the method can run on a flock of `n` sheep (Held–Karp is limited to [`MAX_EXACT_N`]).
    pub fn supports(&self, n: usize) -> bool {
        !matches!(self, SweepMethod::Proposed(Solver::Exact) if n > MAX_EXACT_N)
    }
}

/// The settings shared by every run of a sweep (written into every row, so readings never mix silently).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Config {
    /// The model reading.
    pub model: ModelPreset,
    /// The proposed method's options (recorded in FAT rows too, where they have no effect).
    pub options: ProposedOptions,
    /// T: the censoring time.
    pub max_steps: u32,
    /// RLS iterations (recorded in every row; only the RLS operators use it).
    pub iterations: u32,
    /// The base seed the trial seeds derive from.
    pub base_seed: u64,
}

impl Default for Config {
    /// The paper's protocol: literal model, default options, T = 10 000, 10 000 RLS iterations, base seed 1.
    fn default() -> Self {
        Self {
            model: ModelPreset::Paper,
            options: ProposedOptions::default(),
            max_steps: DEFAULT_MAX_STEPS,
            iterations: DEFAULT_ITERATIONS,
            base_seed: 1,
        }
    }
}

impl Config {
    /// Table 1 with flock (`n`, `rho`), this configuration's model and T.
    pub fn params(&self, n: usize, rho: f64) -> Params {
        Params {
            max_steps: self.max_steps,
            model: ModelOptions::preset(self.model),
            ..Params::with_flock(n, rho)
        }
    }

    /// The guidance method of `m` under this configuration.
    pub fn method(&self, m: &SweepMethod) -> Method {
        match *m {
            SweepMethod::Fat => Method::Fat,
            SweepMethod::Proposed(solver) => Method::Proposed {
                solver,
                options: self.options,
            },
        }
    }
}

/// The seed of trial `trial` of cell (`n`, `rho`): `derive_seed(base, [n, rho.to_bits(), trial])`.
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

/// A sweep: a configuration, the N and ρ lists, the methods and the number of trials.
#[derive(Debug, Clone, PartialEq)]
pub struct Sweep {
    config: Config,
    ns: Vec<usize>,
    rhos: Vec<f64>,
    methods: Vec<SweepMethod>,
    trials: u32,
}

impl Sweep {
    /// The paper's sweep under `config` (the default lists, 100 trials).
    pub fn paper(config: Config) -> Self {
        let methods = DEFAULT_METHODS
            .iter()
            .map(|m| SweepMethod::parse(m, config.iterations).expect("the default methods parse"))
            .collect();
        Self {
            config,
            ns: DEFAULT_NS.to_vec(),
            rhos: DEFAULT_RHOS.to_vec(),
            methods,
            trials: DEFAULT_TRIALS,
        }
    }

    /// A sweep over the given lists.
    ///
    /// # Errors
    /// [`ExperimentError::Input`] for an empty or repeated list entry, zero trials, or a method whose solver
    /// disagrees with `config.iterations`; [`ExperimentError::Model`] for an N, ρ or T out of range.
    pub fn new(
        config: Config,
        ns: Vec<usize>,
        rhos: Vec<f64>,
        methods: Vec<SweepMethod>,
        trials: u32,
    ) -> Result<Self> {
        let input = |m: String| Err(ExperimentError::Input(m));
        if ns.is_empty() || rhos.is_empty() || methods.is_empty() {
            return input("the N, ρ and method lists must not be empty".into());
        }
        if trials == 0 {
            return input("--trials must be at least 1".into());
        }
        for (i, n) in ns.iter().enumerate() {
            params::validate_n(*n)?;
            if ns[..i].contains(n) {
                return input(format!("N = {n} is listed twice"));
            }
        }
        for (i, rho) in rhos.iter().enumerate() {
            params::validate_density(*rho)?;
            if rhos[..i].iter().any(|r| r.to_bits() == rho.to_bits()) {
                return input(format!("ρ = {rho} is listed twice"));
            }
        }
        for (i, m) in methods.iter().enumerate() {
            if methods[..i].iter().any(|o| o.name() == m.name()) {
                return input(format!("method {} is listed twice", m.name()));
            }
            if let SweepMethod::Proposed(Solver::Rls { iterations, .. }) = m {
                if *iterations != config.iterations {
                    return input(format!(
                        "method {} has {iterations} RLS iterations but the sweep records {}",
                        m.name(),
                        config.iterations
                    ));
                }
            }
        }
        config.params(ns[0], rhos[0]).validate()?;
        Ok(Self {
            config,
            ns,
            rhos,
            methods,
            trials,
        })
    }

    /// The configuration.
    pub fn config(&self) -> &Config {
        &self.config
    }

    /// The N list.
    pub fn ns(&self) -> &[usize] {
        &self.ns
    }

    /// The ρ list.
    pub fn rhos(&self) -> &[f64] {
        &self.rhos
    }

    /// The methods.
    pub fn methods(&self) -> &[SweepMethod] {
        &self.methods
    }

    /// Trials per cell and method.
    pub fn trials(&self) -> u32 {
        self.trials
    }

    /// The cells in grid order: N-major, then ρ, as listed.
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

    /// Every runnable job in grid order (cell, then trial, then method as listed), restricted to `shard`.
    /// Methods that cannot run on a cell (see [`SweepMethod::supports`]) are left out; see [`Sweep::skipped`].
    pub fn jobs(&self, shard: Shard) -> Vec<Job> {
        let mut out = Vec::new();
        for cell in self.cells() {
            for trial in 0..self.trials {
                let seed = trial_seed(self.config.base_seed, cell.n, cell.rho, trial);
                if !shard.contains(seed) {
                    continue;
                }
                for (method_index, method) in self.methods.iter().enumerate() {
                    if method.supports(cell.n) {
                        out.push(Job {
                            cell,
                            trial,
                            method_index,
                            method: *method,
                            seed,
                        });
                    }
                }
            }
        }
        out
    }

    /// The (cell, method) pairs left out of [`Sweep::jobs`] because the method cannot run on the cell.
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
        let names: Vec<_> = s.methods().iter().map(|m| m.name()).collect();
        assert_eq!(names, DEFAULT_METHODS);
    }

    #[test]
    fn exact_is_skipped_above_its_limit() {
        let c = Config::default();
        let m = vec![
            SweepMethod::Fat,
            SweepMethod::parse("exact", c.iterations).unwrap(),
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
        assert!(SweepMethod::parse("greedy", 10).is_err());
        let other = SweepMethod::parse("reverse", 5).unwrap();
        assert!(Sweep::new(c, vec![10], vec![0.001], vec![other], 1).is_err());
    }
}
