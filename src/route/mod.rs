//! Route design (section 3.1): the order in which the dog visits the sheep, as a path TSP.
//!
//! # The cost
//! The dog starts at x_d\[0\], visits every sheep once in the order π (a permutation of the sheep) and ends at
//! the goal x_g. The guidance cost is
//!
//! W(π) = ‖x_d\[0\] − x_π₁‖ + Σ_{i=1}^{N−1} ‖x_πᵢ − x_πᵢ₊₁‖ + ‖x_π_N − x_g‖,
//!
//! on the positions at the moment of planning. (The paper's case formula for r_πᵢ has an index slip: read
//! literally it drops the edge π_{N−1} → π_N and charges the first sheep twice; the formula above is the reading
//! that matches its text, "a path passing through each of the N + 1 locations only once", and Figure 2.)
//! [`RouteProblem`] precomputes the (N + 2)² distances once per instance; orders are 0-based sheep indices.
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
//! * [`Solver::Exact`]: Held–Karp over subsets ([`held_karp`]), for N ≤ [`EXACT_MAX_SHEEP`] (= 20); larger
//!   instances are an [`Error::Solver`].
//! * [`Solver::TwoOpt`]: 2-opt + Or-opt to a local optimum, then `restarts` further rounds of iterated local
//!   search (double-bridge kicks, and a fresh random order after a stagnation limit; [`LocalSearch`]); any N.
//!
//! # Stepping, randomness, determinism
//! [`RouteSearch`] is the single steppable front door over all three (the page runs a batch of
//! [`RouteSearch::step`] per frame); [`plan`] runs one to the end. A search with seed `s` draws its initial π
//! and its RLS moves only from `rng::stream(s, Stream::Route)` and the local search's kicks only from
//! `rng::stream(s, Stream::Restarts)`, so changing the operator never changes the flock, and all solvers start
//! from the same initial π for the same seed (their `initial_cost` means the same thing). Only `+ − × ÷` and
//! `sqrt` are used on floating-point numbers, and integer draws are 32-bit, so a seed gives bit-identical
//! routes natively and in `wasm32`.

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::rng::{stream, Rng, Stream};

pub mod cost;
pub mod exact;
pub mod local;
pub mod rls;

pub use cost::{Move, RouteProblem, MAX_SHEEP};
pub use exact::{held_karp, EXACT_MAX_SHEEP};
pub use local::{improve, LocalSearch};
pub use rls::Rls;

/// The paper's number of RLS iterations (section 4.1).
pub const DEFAULT_ITERATIONS: u32 = 10_000;
/// The default number of kicked restarts of [`Solver::TwoOpt`].
pub const DEFAULT_RESTARTS: u32 = 2000;
/// The largest number of RLS iterations a [`RouteSearch`] accepts.
pub const MAX_ITERATIONS: u32 = 100_000_000;
/// The most values a trace keeps (the first ones; 128 MB of `f64`): recording stops there.
pub const TRACE_CAP: usize = 1 << 24;
/// The largest number of restarts a [`RouteSearch`] accepts.
pub const MAX_RESTARTS: u32 = 10_000_000;

/// One of the paper's three RLS mutation operators.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Operator {
    /// Swap two elements.
    Exchange,
    /// Move one element to another position.
    Jump,
    /// Reverse a segment (the paper's best operator, and the default).
    #[default]
    Reverse,
}

impl Operator {
    /// The three operators, in the paper's order of description.
    pub const ALL: [Operator; 3] = [Operator::Exchange, Operator::Jump, Operator::Reverse];

    /// The operator's name: `exchange`, `jump` or `reverse`.
    pub fn name(self) -> &'static str {
        match self {
            Operator::Exchange => "exchange",
            Operator::Jump => "jump",
            Operator::Reverse => "reverse",
        }
    }

    /// The move this operator makes with positions `i` and `j`.
    pub fn mutation(self, i: usize, j: usize) -> Move {
        match self {
            Operator::Exchange => Move::Exchange(i, j),
            Operator::Jump => Move::Jump(i, j),
            Operator::Reverse => Move::Reverse(i, j),
        }
    }
}

impl std::str::FromStr for Operator {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        Operator::ALL
            .into_iter()
            .find(|o| o.name() == s)
            .ok_or_else(|| Error::out_of_range("operator", s, "one of exchange, jump, reverse"))
    }
}

impl std::fmt::Display for Operator {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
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
/// By name ([`FromStr`](std::str::FromStr) / [`Display`](std::fmt::Display)): `exchange`, `jump`, `reverse`
/// (RLS with [`DEFAULT_ITERATIONS`]), `exact`, `two-opt` (with [`DEFAULT_RESTARTS`]). In JSON:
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
    /// Held–Karp: the proven optimum, N ≤ [`EXACT_MAX_SHEEP`].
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

impl Solver {
    /// Every solver name accepted by [`FromStr`](std::str::FromStr).
    pub const NAMES: [&'static str; 5] = ["exchange", "jump", "reverse", "exact", "two-opt"];

    /// RLS with `operator` and the paper's 10 000 iterations.
    pub const fn paper(operator: Operator) -> Self {
        Solver::Rls {
            operator,
            iterations: DEFAULT_ITERATIONS,
        }
    }

    /// The solver named `name` (see [`Solver::NAMES`]), with `iterations` RLS iterations if it is an RLS
    /// operator (ignored for `exact` and `two-opt`).
    ///
    /// # Errors
    /// [`Error::OutOfRange`] naming `solver` for an unknown name, or `iterations` beyond [`MAX_ITERATIONS`].
    pub fn parse_with_iterations(name: &str, iterations: u64) -> Result<Self> {
        let solver = match name.parse::<Solver>()? {
            Solver::Rls { operator, .. } => {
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
                Solver::Rls {
                    operator,
                    iterations,
                }
            }
            other => other,
        };
        Ok(solver)
    }

    /// The solver's name (an RLS solver is named by its operator).
    pub fn name(&self) -> &'static str {
        match self {
            Solver::Rls { operator, .. } => operator.name(),
            Solver::Exact => "exact",
            Solver::TwoOpt { .. } => "two-opt",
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

impl std::str::FromStr for Solver {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "exact" => Ok(Solver::Exact),
            "two-opt" => Ok(Solver::TwoOpt {
                restarts: DEFAULT_RESTARTS,
            }),
            _ => s.parse::<Operator>().map(Solver::paper).map_err(|_| {
                Error::out_of_range(
                    "solver",
                    s,
                    "one of exchange, jump, reverse, exact, two-opt",
                )
            }),
        }
    }
}

impl std::fmt::Display for Solver {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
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

/// A uniformly random order of `n` sheep: Fisher–Yates with 32-bit draws (portable across targets).
pub(crate) fn random_order(n: usize, rng: &mut Rng) -> Vec<usize> {
    use rand::Rng as _;
    let mut order: Vec<usize> = (0..n).collect();
    for i in (1..n).rev() {
        let j = rng.random_range(0..=i as u32) as usize;
        order.swap(i, j);
    }
    order
}

/// The exact solver as a one-step search.
#[derive(Debug, Clone)]
struct ExactRun {
    problem: RouteProblem,
    initial_order: Vec<usize>,
    initial_cost: f64,
    order: Vec<usize>,
    cost: f64,
    solved: bool,
    recording: bool,
    trace: Vec<f64>,
}

#[derive(Debug, Clone)]
enum Engine {
    Rls { rls: Rls, budget: u64 },
    Local(LocalSearch),
    Exact(ExactRun),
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
    /// [`Error::OutOfRange`] for an iteration or restart count beyond [`MAX_ITERATIONS`] / [`MAX_RESTARTS`];
    /// [`Error::Solver`] for [`Solver::Exact`] on more than [`EXACT_MAX_SHEEP`] sheep.
    pub fn new(problem: RouteProblem, solver: Solver, seed: u64) -> Result<Self> {
        solver.validate()?;
        let n = problem.n_sheep();
        if solver == Solver::Exact && n > EXACT_MAX_SHEEP {
            return Err(Error::Solver(format!(
                "the exact (Held–Karp) solver is limited to N ≤ {EXACT_MAX_SHEEP} sheep, but this instance has \
                 N = {n}; use the two-opt solver instead"
            )));
        }
        let mut rng = stream(seed, Stream::Route);
        let initial = random_order(n, &mut rng);
        let engine = match solver {
            Solver::Rls {
                operator,
                iterations,
            } => Engine::Rls {
                rls: Rls::from_order(problem, operator, &initial, rng)?,
                budget: u64::from(iterations),
            },
            Solver::TwoOpt { restarts } => Engine::Local(LocalSearch::new(
                problem,
                &initial,
                restarts,
                stream(seed, Stream::Restarts),
            )?),
            Solver::Exact => {
                let cost = problem.cost(&initial);
                Engine::Exact(ExactRun {
                    problem,
                    order: initial.clone(),
                    initial_order: initial,
                    initial_cost: cost,
                    cost,
                    solved: false,
                    recording: false,
                    trace: Vec::new(),
                })
            }
        };
        Ok(Self { solver, engine })
    }

    /// Advances up to `k` iterations (RLS), rounds (two-opt) or the whole solve (exact, for any `k ≥ 1`),
    /// never past the solver's budget, and reports where the search stands.
    pub fn step(&mut self, k: u64) -> Progress {
        match &mut self.engine {
            Engine::Rls { rls, budget } => {
                let todo = k.min(*budget - rls.iteration());
                rls.step(todo);
            }
            Engine::Local(ls) => {
                ls.step(k);
            }
            Engine::Exact(run) => {
                if !run.solved && k > 0 {
                    // The size limit was checked in `new`, so this cannot fail.
                    if let Ok((order, cost)) = held_karp(&run.problem) {
                        run.order = order;
                        run.cost = cost;
                        run.solved = true;
                        if run.recording {
                            run.trace.push(cost);
                        }
                    }
                }
            }
        }
        self.progress()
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

    /// Where the search stands, without stepping.
    pub fn progress(&self) -> Progress {
        match &self.engine {
            Engine::Rls { rls, budget } => Progress {
                done: rls.iteration() >= *budget,
                ..rls.progress()
            },
            Engine::Local(ls) => ls.progress(),
            Engine::Exact(run) => Progress {
                iteration: u64::from(run.solved),
                current_cost: run.cost,
                best_cost: run.cost,
                accepted: u64::from(run.solved),
                done: run.solved,
            },
        }
    }

    /// Starts (clearing any previous trace) or stops recording W after every iteration (RLS) or round
    /// (two-opt; exact records its one solve). When switched on, the trace starts with the current W, so
    /// `trace()[t]` is W after `t` further iterations, up to [`TRACE_CAP`] values. The trace is reserved up front, so
    /// recording allocates nothing inside `step`.
    pub fn record_trace(&mut self, on: bool) {
        match &mut self.engine {
            Engine::Rls { rls, budget } => {
                rls.record_trace(on);
                if on {
                    let remaining =
                        usize::try_from(*budget - rls.iteration()).unwrap_or(usize::MAX);
                    rls.reserve_trace(remaining);
                }
            }
            Engine::Local(ls) => ls.record_trace(on),
            Engine::Exact(run) => {
                run.recording = on;
                run.trace.clear();
                if on {
                    run.trace.reserve(2);
                    run.trace.push(run.cost);
                }
            }
        }
    }

    /// The recorded W per iteration (see [`RouteSearch::record_trace`]).
    pub fn trace(&self) -> &[f64] {
        match &self.engine {
            Engine::Rls { rls, .. } => rls.trace(),
            Engine::Local(ls) => ls.trace(),
            Engine::Exact(run) => &run.trace,
        }
    }

    /// The current order (0-based sheep indices); for two-opt, the best found so far.
    pub fn order(&self) -> &[usize] {
        match &self.engine {
            Engine::Rls { rls, .. } => rls.order(),
            Engine::Local(ls) => ls.order(),
            Engine::Exact(run) => &run.order,
        }
    }

    /// W of [`RouteSearch::order`] (for RLS, the running value maintained by O(1) deltas).
    pub fn cost(&self) -> f64 {
        self.progress().best_cost
    }

    /// The random initial order the search started from.
    pub fn initial_order(&self) -> &[usize] {
        match &self.engine {
            Engine::Rls { rls, .. } => rls.initial_order(),
            Engine::Local(ls) => ls.initial_order(),
            Engine::Exact(run) => &run.initial_order,
        }
    }

    /// W of the initial order.
    pub fn initial_cost(&self) -> f64 {
        match &self.engine {
            Engine::Rls { rls, .. } => rls.initial_cost(),
            Engine::Local(ls) => ls.initial_cost(),
            Engine::Exact(run) => run.initial_cost,
        }
    }

    /// The solver.
    pub fn solver(&self) -> Solver {
        self.solver
    }

    /// The instance.
    pub fn problem(&self) -> &RouteProblem {
        match &self.engine {
            Engine::Rls { rls, .. } => rls.problem(),
            Engine::Local(ls) => ls.problem(),
            Engine::Exact(run) => &run.problem,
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

/// Runs `solver` on `problem` with `seed` to the end (the guidance's entry point).
///
/// # Errors
/// As [`RouteSearch::new`].
pub fn plan(problem: &RouteProblem, solver: &Solver, seed: u64) -> Result<Plan> {
    let mut search = RouteSearch::new(problem.clone(), *solver, seed)?;
    search.finish();
    Ok(Plan {
        order: search.order().to_vec(),
        cost: problem.cost(search.order()),
        initial_cost: search.initial_cost(),
        initial_order: search.initial_order().to_vec(),
    })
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
        for name in Solver::NAMES {
            let s: Solver = name.parse().unwrap();
            assert_eq!(s.to_string(), name);
        }
        for op in Operator::ALL {
            assert_eq!(op.name().parse::<Operator>().unwrap(), op);
        }
        assert!("2opt".parse::<Solver>().is_err());
        assert!("swap".parse::<Operator>().is_err());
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

        let mut e = RouteSearch::new(instance(10), Solver::Exact, 1).unwrap();
        assert_eq!(e.progress().iteration, 0);
        assert_eq!(e.order(), e.initial_order());
        let p = e.step(1);
        assert!(p.done && p.iteration == 1 && p.current_cost <= e.initial_cost());
    }

    #[test]
    fn limits_are_errors() {
        assert!(matches!(
            RouteSearch::new(instance(21), Solver::Exact, 0),
            Err(Error::Solver(_))
        ));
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
}
