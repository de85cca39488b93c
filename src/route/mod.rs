//! Route design (section 3.1): the order in which the dog visits the sheep, as a path TSP.
//!
//! # The cost
//! The dog starts at x_d\[0\], visits every sheep once in the order π (a permutation of the sheep) and ends at
//! the goal x_g. The guidance cost W(π) = Σ_{i=1}^{N} r_πᵢ (eq. 17) is computed here as
//!
//! W(π) = ‖x_d\[0\] − x_π₁‖ + Σ_{i=1}^{N−1} ‖x_πᵢ − x_πᵢ₊₁‖ + ‖x_π_N − x_g‖,
//!
//! on the positions at the moment of planning: the length of the path start → π₁ → … → π_N → goal.
//!
//! **A reading of eq. 18.** Its cases give r_π₁ = ‖x_d\[0\] − x_π₁‖ (i = 1), r_πᵢ = ‖x_πᵢ − x_πᵢ₊₁‖ for
//! i ≠ 1, N, and r_π_N = ‖x_π_N − x_g‖ (otherwise, i = N). Read literally, the sum therefore has **no
//! π₁ → π₂ term**: the i = 1 case is spent on the start edge, and the edges π₂ → π₃, …, π_{N−1} → π_N and
//! π_N → goal are all there (for N = 1 both end cases apply to the single sheep and the first one wins, so the
//! literal W would not even reach the goal). The formula above adds the missing edge π₁ → π₂, which is the
//! reading that matches the text ("a path passing through each of the N + 1 locations only once") and
//! Figure 2; the literal one would let the route jump from π₁ to π₂ for free.
//! [`RouteProblem`] precomputes the (N + 2)² distances once per instance up to [`MATRIX_MAX_N`] sheep and computes
//! them when asked beyond (the same values, bit for bit), so RLS and two-opt plan up to [`MAX_ROUTE_N`] = 20 000
//! sheep in O(N) memory; orders are 0-based sheep indices.
//!
//! # Randomized Local Search, as the paper runs it
//! [`Rls`] starts from a uniformly random π (Fisher–Yates) and, each iteration, applies one mutation with two
//! distinct positions `i ≠ j` drawn uniformly from the n (n − 1) ordered pairs; the mutated order replaces π
//! when W(π′) ≤ W(π) (ties accepted). The three operators ([`Operator`], [`Move`]):
//! * **Exchange**: swap the elements at positions i and j;
//! * **Jump**: remove the element at position i and reinsert it so that it ends at position j (the elements
//!   between shift by one towards i);
//! * **Reverse**: reverse positions min(i, j)..=max(i, j).
//!
//! Each candidate is scored in O(1) by its change in W from the (at most eight) edges it touches
//! ([`RouteProblem::delta`]), without building π′; only accepted moves are applied. The accept test compares
//! the sums of the added and the removed edges, so a tie on the touched edges is exactly a tie. The running W
//! is updated by the same deltas: in debug builds every accepted move asserts that it still equals a full
//! recomputation to 1e-9 relative; the reported [`Plan::cost`] is always a full recomputation. With N = 1
//! there are no two distinct positions and an iteration does nothing. Iterations default to 10 000
//! ([`DEFAULT_ITERATIONS`]).
//!
//! # Better than the paper, to measure it against
//! * [`Solver::Exact`]: Held–Karp over subsets ([`held_karp`]), for N ≤ [`MAX_EXACT_N`] (= 20); larger
//!   instances are an [`Error::OutOfRange`] on the field `solver`.
//! * [`Solver::TwoOpt`]: 2-opt + Or-opt to a local optimum, then `restarts` further rounds of iterated local
//!   search (double-bridge kicks, and a fresh random order after a stagnation limit; [`LocalSearch`]); any N.
//!   Its candidate moves come from each node's 10 nearest neighbours, found through a uniform grid beyond 1 024
//!   nodes (the same lists, in the same order, as scanning every node).
//!
//! # Several dogs (an extension; docs/several-dogs.md)
//! [`split`] splits the sheep among M dogs: RLS with the same operators on a giant tour of N + M − 1 symbols
//! (M − 1 separators), each dog's route costed by [`RouteProblem::cost`] from its start, minimising the longest
//! route (or the sum); and an exact split for small cases.
//!
//! # Stepping, randomness, determinism
//! [`RouteSearch`] is the single steppable front door over all three (the page runs a batch of
//! [`RouteSearch::step`] per frame, or [`RouteSearch::step_one`] to show each RLS move); it reports its own [`RouteSearch::budget`] and [`RouteSearch::plan`], and
//! its bookkeeping lives once in a [`SearchState`] whichever solver runs. [`plan`] runs one to the end. A
//! search with seed `s` draws its initial π and its RLS moves only from `rng::stream(s, Stream::Route)` and the
//! local search's kicks only from `rng::stream(s, Stream::Restarts)`, so changing the operator never changes
//! the flock, and all solvers start from the same initial π for the same seed (their `initial_cost` means the
//! same thing). Only `+ − × ÷` and `sqrt` are used on floating-point numbers, and integer draws are 32-bit, so a
//! seed gives bit-identical routes natively and in `wasm32`.

use serde::{Deserialize, Serialize};

use crate::choice::{impl_choice, Choice};
use crate::error::{Error, Result};
use crate::rng::{stream, Stream};

pub mod cost;
pub mod exact;
pub mod local;
pub mod rls;
pub mod split;
pub mod state;

pub use cost::{tour_to_order, Move, RouteProblem, MATRIX_MAX_N, MAX_ROUTE_N};
pub use exact::{held_karp, ExactSearch, MAX_EXACT_N};
pub use local::{improve, LocalSearch};
pub use rls::{Candidate, Rls, SearchStep};
pub use split::{
    exact_split, plan_split, SplitObjective, SplitSearch, TeamCost, TeamPlan, TeamProblem,
};
pub use state::SearchState;

/// The paper's number of RLS iterations (section 4.1).
pub const DEFAULT_ITERATIONS: u32 = 10_000;
/// The default number of kicked restarts of [`Solver::TwoOpt`].
pub const DEFAULT_RESTARTS: u32 = 2000;
/// The largest number of RLS iterations a [`RouteSearch`] accepts.
pub const MAX_ITERATIONS: u32 = 100_000_000;
/// The largest number of restarts a [`RouteSearch`] accepts.
pub const MAX_RESTARTS: u32 = 10_000_000;
/// The most values a trace keeps (the first ones; 128 MB of `f64`): recording stops there.
pub const MAX_TRACE_LEN: usize = 1 << 24;

/// One of the paper's three RLS mutation operators.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Operator {
    /// Swap two elements.
    Exchange,
    /// Move one element to another position.
    Jump,
    /// Reverse a segment (the paper's best operator, and the default).
    #[default]
    Reverse,
}

impl Choice for Operator {
    const FIELD: &'static str = "operator";
    /// In the paper's order of description.
    const ALL: &'static [Self] = &[Operator::Exchange, Operator::Jump, Operator::Reverse];

    fn name(self) -> &'static str {
        match self {
            Operator::Exchange => "exchange",
            Operator::Jump => "jump",
            Operator::Reverse => "reverse",
        }
    }
}

impl_choice!(serde: Operator);

impl Operator {
    /// The move this operator makes with positions `i` and `j`.
    #[must_use]
    pub fn mutation(self, i: usize, j: usize) -> Move {
        match self {
            Operator::Exchange => Move::Exchange(i, j),
            Operator::Jump => Move::Jump(i, j),
            Operator::Reverse => Move::Reverse(i, j),
        }
    }
}

fn default_iterations() -> u32 {
    DEFAULT_ITERATIONS
}

fn default_restarts() -> u32 {
    DEFAULT_RESTARTS
}

/// How to plan a route: the paper's RLS with one operator, the exact optimum, or the strong heuristic.
///
/// By name ([`Choice`], [`FromStr`](std::str::FromStr), [`Display`](std::fmt::Display)): `exchange`, `jump`,
/// `reverse` (RLS with [`DEFAULT_ITERATIONS`]), `exact`, `two-opt` (with [`DEFAULT_RESTARTS`]); a name stands
/// for that solver with its default budget, and [`Solver::with_iterations`] sets the RLS budget. In JSON:
/// `{"solver": "rls", "operator": "reverse", "iterations": 10000}`, `{"solver": "exact"}`,
/// `{"solver": "two-opt", "restarts": 2000}` (omitted fields take their defaults).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(tag = "solver", rename_all = "kebab-case", deny_unknown_fields)]
pub enum Solver {
    /// Randomized Local Search (section 3.1) with one operator for a number of iterations.
    Rls {
        /// The mutation operator.
        #[serde(default)]
        operator: Operator,
        /// The number of iterations (mutations proposed).
        #[serde(default = "default_iterations")]
        iterations: u32,
    },
    /// Held–Karp: the proven optimum, N ≤ [`MAX_EXACT_N`].
    Exact,
    /// 2-opt + Or-opt to a local optimum, then `restarts` kicked restarts (iterated local search).
    TwoOpt {
        /// The number of kicked restarts after the first descent.
        #[serde(default = "default_restarts")]
        restarts: u32,
    },
}

impl Default for Solver {
    /// The paper's best setting: RLS with Reverse, 10 000 iterations.
    fn default() -> Self {
        Solver::paper(Operator::Reverse)
    }
}

impl Choice for Solver {
    const FIELD: &'static str = "solver";
    /// The RLS operators in the paper's order, then `exact` and `two-opt`, each with its default budget.
    const ALL: &'static [Self] = &[
        Solver::paper(Operator::Exchange),
        Solver::paper(Operator::Jump),
        Solver::paper(Operator::Reverse),
        Solver::Exact,
        Solver::TwoOpt {
            restarts: DEFAULT_RESTARTS,
        },
    ];

    /// An RLS solver is named by its operator (whatever its budget).
    fn name(self) -> &'static str {
        match self {
            Solver::Rls { operator, .. } => operator.name(),
            Solver::Exact => "exact",
            Solver::TwoOpt { .. } => "two-opt",
        }
    }

    /// The position of the named default in [`Choice::ALL`] (the budget does not count).
    fn index(self) -> usize {
        Self::ALL
            .iter()
            .position(|c| c.name() == self.name())
            .expect("ALL names every solver")
    }
}

impl_choice!(Solver);

/// A solver family, without its settings: the `solver` tag of [`Solver`]'s JSON form.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum SolverKind {
    /// [`Solver::Rls`], the paper's Randomized Local Search.
    #[default]
    Rls,
    /// [`Solver::Exact`], Held–Karp.
    Exact,
    /// [`Solver::TwoOpt`], 2-opt + Or-opt with kicked restarts.
    TwoOpt,
}

impl Choice for SolverKind {
    const FIELD: &'static str = "solver";
    const ALL: &'static [Self] = &[SolverKind::Rls, SolverKind::Exact, SolverKind::TwoOpt];

    fn name(self) -> &'static str {
        match self {
            SolverKind::Rls => "rls",
            SolverKind::Exact => "exact",
            SolverKind::TwoOpt => "two-opt",
        }
    }
}

impl_choice!(SolverKind);

impl Solver {
    /// RLS with `operator` and the paper's 10 000 iterations.
    #[must_use]
    pub const fn paper(operator: Operator) -> Self {
        Solver::Rls {
            operator,
            iterations: DEFAULT_ITERATIONS,
        }
    }

    /// The solver's family.
    #[must_use]
    pub const fn kind(&self) -> SolverKind {
        match self {
            Solver::Rls { .. } => SolverKind::Rls,
            Solver::Exact => SolverKind::Exact,
            Solver::TwoOpt { .. } => SolverKind::TwoOpt,
        }
    }

    /// This solver with an RLS budget of `iterations` (`exact` and `two-opt` are returned unchanged).
    #[must_use]
    pub const fn with_iterations(self, iterations: u32) -> Self {
        match self {
            Solver::Rls { operator, .. } => Solver::Rls {
                operator,
                iterations,
            },
            other => other,
        }
    }

    /// The solver named `name` (see [`Choice::ALL`]), with `iterations` RLS iterations if it is an RLS
    /// operator (ignored for `exact` and `two-opt`).
    ///
    /// # Errors
    /// [`Error::OutOfRange`] naming `solver` for an unknown name, or `iterations` beyond [`MAX_ITERATIONS`].
    pub fn parse_with_iterations(name: &str, iterations: u64) -> Result<Self> {
        let solver = name.parse::<Solver>()?;
        if solver.kind() != SolverKind::Rls {
            return Ok(solver);
        }
        let iterations = u32::try_from(iterations)
            .ok()
            .filter(|&i| i <= MAX_ITERATIONS)
            .ok_or_else(|| {
                Error::out_of_range(
                    "iterations",
                    iterations,
                    format!("an integer in 0..={MAX_ITERATIONS}"),
                )
            })?;
        Ok(solver.with_iterations(iterations))
    }

    /// The whole budget in iterations, the unit of [`Progress::iteration`]: RLS's iterations, two-opt's
    /// restarts + 1 (the first descent), exact's one solve.
    #[must_use]
    pub fn budget(&self) -> u64 {
        match *self {
            Solver::Rls { iterations, .. } => u64::from(iterations),
            Solver::TwoOpt { restarts } => u64::from(restarts) + 1,
            Solver::Exact => 1,
        }
    }

    /// Checks the iteration and restart counts against [`MAX_ITERATIONS`] and [`MAX_RESTARTS`].
    ///
    /// # Errors
    /// [`Error::OutOfRange`] naming `iterations` or `restarts`.
    pub fn validate(&self) -> Result<()> {
        match *self {
            Solver::Rls { iterations, .. } if iterations > MAX_ITERATIONS => {
                Err(Error::out_of_range(
                    "iterations",
                    iterations,
                    format!("an integer in 0..={MAX_ITERATIONS}"),
                ))
            }
            Solver::TwoOpt { restarts } if restarts > MAX_RESTARTS => Err(Error::out_of_range(
                "restarts",
                restarts,
                format!("an integer in 0..={MAX_RESTARTS}"),
            )),
            _ => Ok(()),
        }
    }
}

/// Where a search stands after a [`RouteSearch::step`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Progress {
    /// Iterations run (RLS), rounds run (two-opt: the first descent and each restart), or 1 once exact is done.
    pub iteration: u64,
    /// W of the current order.
    pub current_cost: f64,
    /// The lowest W found: equal to `current_cost` for RLS and exact; for two-opt, the best over its restarts
    /// (the current walk may have restarted from a fresh order).
    pub best_cost: f64,
    /// Accepted moves (RLS) or accepted rounds (two-opt; exact counts its one solve).
    pub accepted: u64,
    /// Whether the solver's budget is spent.
    pub done: bool,
}

#[derive(Debug, Clone)]
enum Engine {
    Rls(Rls),
    Local(LocalSearch),
    Exact(ExactSearch),
}

/// A steppable route search with any [`Solver`]: the page's and the experiments' single entry point.
#[derive(Debug, Clone)]
pub struct RouteSearch {
    solver: Solver,
    engine: Engine,
}

impl RouteSearch {
    /// A search on `problem` with `solver`, from the random initial order of `seed` (nothing is run yet).
    ///
    /// # Errors
    /// [`Error::OutOfRange`] for an iteration or restart count beyond [`MAX_ITERATIONS`] / [`MAX_RESTARTS`],
    /// and on `solver` for [`Solver::Exact`] on more than [`MAX_EXACT_N`] sheep.
    pub fn new(problem: RouteProblem, solver: Solver, seed: u64) -> Result<Self> {
        solver.validate()?;
        if solver == Solver::Exact {
            exact::check_exact_n(problem.n_sheep())?;
        }
        let mut rng = stream(seed, Stream::Route);
        let initial = state::random_order(problem.n_sheep(), &mut rng);
        let engine = match solver {
            Solver::Rls {
                operator,
                iterations,
            } => Engine::Rls(Rls::from_order(
                problem, operator, iterations, &initial, rng,
            )?),
            Solver::TwoOpt { restarts } => Engine::Local(LocalSearch::new(
                problem,
                &initial,
                restarts,
                stream(seed, Stream::Restarts),
            )?),
            Solver::Exact => Engine::Exact(ExactSearch::new(problem, &initial)?),
        };
        Ok(Self { solver, engine })
    }

    /// Advances up to `k` iterations (RLS), rounds (two-opt) or the whole solve (exact, for any `k ≥ 1`),
    /// never past the solver's budget, and reports where the search stands.
    pub fn step(&mut self, k: u64) -> Progress {
        match &mut self.engine {
            Engine::Rls(e) => e.step(k),
            Engine::Local(e) => e.step(k),
            Engine::Exact(e) => e.step(k),
        }
    }

    /// Runs one iteration and reports it: for RLS the move it drew, with its ΔW and whether it was kept
    /// ([`Rls::step_one`]); for two-opt one round and for exact the solve, without a move. `None` (and nothing
    /// runs) once the budget is spent. Stepping one at a time is the same search as [`RouteSearch::step`].
    pub fn step_one(&mut self) -> Option<SearchStep> {
        if self.progress().done {
            return None;
        }
        match &mut self.engine {
            Engine::Rls(e) => e.step_one(),
            Engine::Local(e) => Some(SearchStep {
                progress: e.step(1),
                candidate: None,
            }),
            Engine::Exact(e) => Some(SearchStep {
                progress: e.step(1),
                candidate: None,
            }),
        }
    }

    /// Steps until the budget is spent.
    pub fn finish(&mut self) -> Progress {
        loop {
            let p = self.step(u64::from(u32::MAX));
            if p.done {
                return p;
            }
        }
    }

    /// The orders, costs, counters, budget and trace, whichever solver runs.
    #[must_use]
    pub fn state(&self) -> &SearchState {
        match &self.engine {
            Engine::Rls(e) => e.state(),
            Engine::Local(e) => e.state(),
            Engine::Exact(e) => e.state(),
        }
    }

    /// Where the search stands, without stepping.
    #[must_use]
    pub fn progress(&self) -> Progress {
        self.state().progress()
    }

    /// The whole budget in the unit of [`Progress::iteration`] ([`Solver::budget`]).
    #[must_use]
    pub fn budget(&self) -> u64 {
        self.state().budget()
    }

    /// The reported order as a [`Plan`], with its W fully recomputed: what the proposed method follows.
    #[must_use]
    pub fn plan(&self) -> Plan {
        self.state().plan(self.problem())
    }

    /// Starts (clearing any previous trace) or stops recording W after every iteration (RLS) or the best W
    /// after every round (two-opt; exact records its one solve). When switched on, the trace starts with the
    /// current W, so `trace()[t]` is W after `t` further iterations, up to [`MAX_TRACE_LEN`] values. The trace
    /// is reserved up front, so recording allocates nothing inside `step`.
    pub fn record_trace(&mut self, on: bool) {
        match &mut self.engine {
            Engine::Rls(e) => e.record_trace(on),
            Engine::Local(e) => e.record_trace(on),
            Engine::Exact(e) => e.record_trace(on),
        }
    }

    /// The recorded W per iteration (see [`RouteSearch::record_trace`]).
    #[must_use]
    pub fn trace(&self) -> &[f64] {
        self.state().trace()
    }

    /// The current order (0-based sheep indices); for two-opt, the best found so far.
    #[must_use]
    pub fn order(&self) -> &[usize] {
        self.state().order()
    }

    /// The running W of [`RouteSearch::order`] (for RLS, maintained by O(1) deltas; [`RouteSearch::plan`]
    /// recomputes it).
    #[must_use]
    pub fn cost(&self) -> f64 {
        self.progress().best_cost
    }

    /// The random initial order the search started from.
    #[must_use]
    pub fn initial_order(&self) -> &[usize] {
        self.state().initial_order()
    }

    /// W of the initial order.
    #[must_use]
    pub fn initial_cost(&self) -> f64 {
        self.state().initial_cost()
    }

    /// The solver.
    #[must_use]
    pub fn solver(&self) -> Solver {
        self.solver
    }

    /// The instance.
    #[must_use]
    pub fn problem(&self) -> &RouteProblem {
        match &self.engine {
            Engine::Rls(e) => e.problem(),
            Engine::Local(e) => e.problem(),
            Engine::Exact(e) => e.problem(),
        }
    }
}

/// A planned route: the order, its W, and the random initial order it was improved from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Plan {
    /// The order in which to visit the sheep (0-based indices into the sheep list).
    pub order: Vec<usize>,
    /// W(order), fully recomputed.
    pub cost: f64,
    /// W of the initial order.
    pub initial_cost: f64,
    /// The random initial order.
    pub initial_order: Vec<usize>,
}

/// Runs `solver` on `problem` with `seed` to the end and returns its [`RouteSearch::plan`].
///
/// # Errors
/// As [`RouteSearch::new`].
pub fn plan(problem: &RouteProblem, solver: &Solver, seed: u64) -> Result<Plan> {
    let mut search = RouteSearch::new(problem.clone(), *solver, seed)?;
    search.finish();
    Ok(search.plan())
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec2;

    fn instance(n: usize) -> RouteProblem {
        let sheep: Vec<DVec2> = (0..n)
            .map(|k| {
                DVec2::new(
                    (k * 37 % 23) as f64 * 5.0,
                    (k * 53 % 19) as f64 * 7.0 - 40.0,
                )
            })
            .collect();
        RouteProblem::new(DVec2::new(-30.0, 50.0), &sheep, DVec2::ZERO).unwrap()
    }

    #[test]
    fn names_round_trip() {
        crate::choice::assert_round_trip::<Solver>();
        crate::choice::assert_serde_names::<Operator>();
        let names: Vec<_> = Solver::names().collect();
        assert_eq!(names, ["exchange", "jump", "reverse", "exact", "two-opt"]);
        let e = "2opt".parse::<Solver>().unwrap_err();
        assert_eq!(
            e.to_string(),
            "invalid solver = 2opt: must be one of exchange, jump, reverse, exact, two-opt"
        );
        let rls = Solver::Rls {
            operator: Operator::Jump,
            iterations: 5,
        };
        assert_eq!((rls.name(), rls.index()), ("jump", 1));
        for &s in Solver::ALL {
            assert_eq!(
                s.budget(),
                RouteSearch::new(instance(3), s, 0).unwrap().budget()
            );
        }
    }

    #[test]
    fn kinds_are_the_json_tags() {
        crate::choice::assert_round_trip::<SolverKind>();
        for &s in Solver::ALL {
            let json = serde_json::to_value(s.with_iterations(7)).unwrap();
            assert_eq!(json["solver"], s.kind().name(), "{s}");
        }
        let jump = Solver::paper(Operator::Jump).with_iterations(7);
        assert_eq!(
            jump,
            Solver::Rls {
                operator: Operator::Jump,
                iterations: 7
            }
        );
        assert_eq!(Solver::Exact.with_iterations(7), Solver::Exact);
        assert_eq!(
            Solver::parse_with_iterations("two-opt", u64::MAX).unwrap(),
            Solver::TwoOpt {
                restarts: DEFAULT_RESTARTS
            }
        );
        assert_eq!(Solver::parse_with_iterations("jump", 7).unwrap(), jump);
        let e = Solver::parse_with_iterations("jump", u64::from(MAX_ITERATIONS) + 1).unwrap_err();
        assert_eq!(e.field(), Some("iterations"));
    }

    #[test]
    fn serde_forms() {
        let s: Solver = serde_json::from_str(r#"{"solver": "rls", "operator": "jump"}"#).unwrap();
        assert_eq!(
            s,
            Solver::Rls {
                operator: Operator::Jump,
                iterations: DEFAULT_ITERATIONS
            }
        );
        let s: Solver = serde_json::from_str(r#"{"solver": "two-opt"}"#).unwrap();
        assert_eq!(
            s,
            Solver::TwoOpt {
                restarts: DEFAULT_RESTARTS
            }
        );
        for s in [
            Solver::Exact,
            Solver::TwoOpt { restarts: 7 },
            Solver::paper(Operator::Exchange),
        ] {
            assert_eq!(
                serde_json::from_str::<Solver>(&serde_json::to_string(&s).unwrap()).unwrap(),
                s
            );
        }
        assert_eq!(
            serde_json::to_string(&Operator::Reverse).unwrap(),
            r#""reverse""#
        );
        // A misspelt field is an error (serde cannot check the fields of the unit variant `exact`).
        for typo in [
            r#"{"solver": "rls", "operater": "jump"}"#,
            r#"{"solver": "two-opt", "restart": 3}"#,
        ] {
            assert!(serde_json::from_str::<Solver>(typo).is_err(), "{typo}");
        }
    }

    #[test]
    fn all_solvers_share_the_initial_order() {
        let p = instance(12);
        let plans: Vec<Plan> = [
            Solver::paper(Operator::Jump),
            Solver::Exact,
            Solver::TwoOpt { restarts: 20 },
        ]
        .into_iter()
        .map(|s| plan(&p, &s, 42).unwrap())
        .collect();
        for pl in &plans {
            assert_eq!(pl.initial_order, plans[0].initial_order);
            assert_eq!(pl.initial_cost, plans[0].initial_cost);
            p.check_order(&pl.order).unwrap();
            assert!(pl.cost >= plans[1].cost - 1e-9);
        }
    }

    #[test]
    fn budget_and_progress() {
        let mut s = RouteSearch::new(
            instance(15),
            Solver::Rls {
                operator: Operator::Reverse,
                iterations: 250,
            },
            1,
        )
        .unwrap();
        s.record_trace(true);
        assert!(!s.progress().done);
        let p = s.step(100);
        assert_eq!((p.iteration, p.done), (100, false));
        let p = s.step(1000);
        assert_eq!((p.iteration, p.done), (250, true));
        assert_eq!(s.trace().len(), 251);
        assert_eq!(s.step(5).iteration, 250);
        assert_eq!(s.budget(), 250);
        let plan = s.plan();
        assert_eq!(plan.order, s.order());
        assert_eq!(plan.cost, s.problem().cost(s.order()));
        assert_eq!(plan.initial_order, s.initial_order());

        let mut e = RouteSearch::new(instance(10), Solver::Exact, 1).unwrap();
        assert_eq!(e.progress().iteration, 0);
        assert_eq!(e.order(), e.initial_order());
        let p = e.step(1);
        assert!(p.done && p.iteration == 1 && p.current_cost <= e.initial_cost());
        assert_eq!(e.budget(), 1);
        let mut t = RouteSearch::new(instance(10), Solver::TwoOpt { restarts: 4 }, 1).unwrap();
        assert_eq!(t.budget(), 5);
        assert_eq!(t.finish().iteration, 5);
    }

    #[test]
    fn limits_are_errors() {
        let e = RouteSearch::new(instance(21), Solver::Exact, 0).unwrap_err();
        assert_eq!(e.field(), Some("solver"));
        let big = Solver::Rls {
            operator: Operator::Jump,
            iterations: MAX_ITERATIONS + 1,
        };
        assert!(matches!(
            RouteSearch::new(instance(5), big, 0),
            Err(Error::OutOfRange { .. })
        ));
    }

    #[test]
    fn zero_iterations_is_the_initial_order() {
        let p = instance(8);
        let pl = plan(
            &p,
            &Solver::Rls {
                operator: Operator::Reverse,
                iterations: 0,
            },
            3,
        )
        .unwrap();
        assert_eq!(pl.order, pl.initial_order);
        assert_eq!(pl.cost, pl.initial_cost);
    }

    #[test]
    fn step_one_reports_moves_and_rounds() {
        let rls = Solver::Rls {
            operator: Operator::Exchange,
            iterations: 40,
        };
        for solver in [rls, Solver::TwoOpt { restarts: 3 }, Solver::Exact] {
            let mut one = RouteSearch::new(instance(9), solver, 5).unwrap();
            let mut batch = one.clone();
            let mut steps = 0;
            while let Some(s) = one.step_one() {
                steps += 1;
                assert_eq!(s.progress.iteration, steps);
                assert_eq!(s.candidate.is_some(), solver.kind() == SolverKind::Rls);
            }
            assert_eq!(steps, solver.budget());
            assert_eq!(batch.finish(), one.progress());
            assert_eq!(batch.plan(), one.plan());
        }
    }
}
