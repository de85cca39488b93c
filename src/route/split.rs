//! The route split among several dogs (an extension beyond the paper; docs/several-dogs.md, issue 25 item 3).
//!
//! # The problem
//! A [`TeamProblem`] is M dogs' starts x_dj\[0\], the sheep at the moment of planning and the goal. A *split*
//! gives every sheep to exactly one dog and orders each dog's sheep: dog j's route goes from x_dj\[0\] through
//! its sheep to the goal and is costed exactly as eq. 17 costs the one-dog route, by [`RouteProblem::cost`] on
//! the instance with dog j's start (one [`RouteProblem`] per dog, [`TeamProblem::dog`]; the cost code exists
//! once). A dog with no sheep has a route of cost **0**: it need not move (it is not sent to the goal).
//!
//! The objective ([`SplitObjective`]):
//! * `makespan` (default): the longest route, max_j W_j. Ties in the maximum are broken by the sum Σ_j W_j: the
//!   comparison is **lexicographic** (max, then sum). RLS that compared the maximum alone would stall on its
//!   plateaus: a move that shortens a route other than the longest leaves the maximum unchanged, so it would be
//!   accepted only as a tie, never preferred, and the non-critical routes would drift instead of shortening.
//! * `sum`: the total Σ_j W_j alone.
//!
//! # The giant tour
//! A split is encoded as one permutation of N + M − 1 *symbols*: `0..N` are the sheep, `N..N+M−1` are
//! *separators*. The separators cut the permutation into M segments (some may be empty), and the j-th segment,
//! in position order, is dog j's route (the separators' own numbers do not matter). So the paper's three RLS
//! operators ([`super::Operator`], [`super::Move`]) apply to it unchanged: a move within a segment re-orders a
//! route, a move across a separator hands sheep from one dog to another.
//!
//! [`SplitSearch`] runs RLS on it exactly as [`super::Rls`] runs on one route: each iteration draws two
//! distinct positions uniformly from the n (n − 1) ordered pairs (the same draw, from
//! `rng::stream(seed, Stream::Route)`), applies the operator's move in place and keeps it when the team cost does
//! not get worse (ties accepted, as in the paper's RLS); otherwise the move is undone. Only the routes whose
//! segment (with its bounding separators) meets the moved stretch are recosted, each by a full eq. 17 sum, so
//! the kept per-dog costs always equal a fresh computation bit for bit (no running-sum drift). The bookkeeping
//! (orders, counters, budget, trace) is the one [`SearchState`] of every route solver: its order is the giant
//! tour and its cost the objective (the makespan or the sum). A search allocates nothing while it steps.
//!
//! **The initial giant tour**: the one-dog search's random initial order (the same Fisher–Yates draws from the
//! same stream), cut into M consecutive chunks of sizes as equal as possible (the first N mod M chunks one
//! larger), chunk j for dog j. A balanced start suits the makespan, and with M = 1 it is the one-dog initial
//! order itself.
//!
//! # Exact, for small cases
//! [`exact_split`] enumerates every assignment of the sheep to the dogs (M^N of them) and, for each, takes each
//! dog's optimal order of its sheep (Held–Karp, [`super::held_karp`], on the sub-instance with that dog's start;
//! routes are independent once assigned, so the per-route optima are optimal for both objectives). It takes
//! N ≤ [`MAX_EXACT_SPLIT_N`] and M^N ≤ [`MAX_EXACT_SPLIT_ASSIGNMENTS`]; larger cases are an error on the field
//! `solver`. It is there to test RLS against, and is what the exact solver means with several dogs.
//!
//! With one dog the team problem is the one-dog route problem: its cost is [`RouteProblem::cost`], bit for bit.
//! (The world plans one dog with [`super::RouteSearch`] as before, never through this module.)

use glam::DVec2;

use super::cost::{Move, RouteProblem};
use super::exact::held_karp;
use super::rls::distinct_pair;
use super::state::{random_order, SearchState};
use super::{Operator, Progress, Solver, SolverKind};
use crate::choice::{impl_choice, Choice};
use crate::error::{Error, Result};
use crate::params::MAX_DOGS;
use crate::rng::{stream, Rng, Stream};

/// The largest N [`exact_split`] takes.
pub const MAX_EXACT_SPLIT_N: usize = 10;
/// The most assignments M^N [`exact_split`] enumerates (2²⁰; e.g. N = 10 with M = 4, N = 6 with M = 8).
pub const MAX_EXACT_SPLIT_ASSIGNMENTS: u64 = 1 << 20;

/// What the route split minimises (the proposed method's option `split`, `--split`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum SplitObjective {
    /// The longest route, max_j W_j, ties broken by Σ_j W_j (lexicographic). Default.
    #[default]
    Makespan,
    /// The sum of the routes, Σ_j W_j.
    Sum,
}

impl Choice for SplitObjective {
    const FIELD: &'static str = "split";
    const ALL: &'static [Self] = &[SplitObjective::Makespan, SplitObjective::Sum];

    fn name(self) -> &'static str {
        match self {
            SplitObjective::Makespan => "makespan",
            SplitObjective::Sum => "sum",
        }
    }
}

impl_choice!(serde: SplitObjective);

impl SplitObjective {
    /// Whether this is the default (the one-dog JSON leaves it out).
    #[must_use]
    pub fn is_default(&self) -> bool {
        *self == SplitObjective::default()
    }
}

/// The two numbers a split is judged by: the longest route and the sum of the routes (summed in dog order).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TeamCost {
    /// max_j W_j.
    pub max: f64,
    /// Σ_j W_j, dog 1 first.
    pub sum: f64,
}

impl TeamCost {
    /// The cost of the per-dog route costs `costs` (dog 1 first).
    #[must_use]
    pub fn of(costs: &[f64]) -> Self {
        let mut max = 0.0f64;
        let mut sum = 0.0;
        for &c in costs {
            if c > max {
                max = c;
            }
            sum += c;
        }
        Self { max, sum }
    }

    /// The objective's value: the makespan or the sum.
    #[must_use]
    pub fn value(self, objective: SplitObjective) -> f64 {
        match objective {
            SplitObjective::Makespan => self.max,
            SplitObjective::Sum => self.sum,
        }
    }

    /// Whether `self` is at least as good as `other` under `objective`: (max, sum) lexicographically for the
    /// makespan, the sum for the sum. RLS's accept test (ties accepted).
    #[must_use]
    pub fn no_worse_than(self, other: TeamCost, objective: SplitObjective) -> bool {
        match objective {
            SplitObjective::Makespan => {
                self.max < other.max || (self.max == other.max && self.sum <= other.sum)
            }
            SplitObjective::Sum => self.sum <= other.sum,
        }
    }

    /// Whether `self` is strictly better than `other` under `objective`.
    #[must_use]
    pub fn better_than(self, other: TeamCost, objective: SplitObjective) -> bool {
        !other.no_worse_than(self, objective)
    }
}

/// The route split problem of a team: one [`RouteProblem`] per dog (its start, the same sheep, the same goal).
#[derive(Debug, Clone, PartialEq)]
pub struct TeamProblem {
    dogs: Vec<RouteProblem>,
}

impl TeamProblem {
    /// The problem with the dogs at `starts` (dog 1 first), the given `sheep` and the `goal`.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] naming `dogs` for no start or more than [`MAX_DOGS`]; as [`RouteProblem::new`]
    /// otherwise (naming `start` for a dog's start off the plane).
    pub fn new(starts: &[DVec2], sheep: &[DVec2], goal: DVec2) -> Result<Self> {
        if !(1..=MAX_DOGS).contains(&starts.len()) {
            return Err(Error::out_of_range(
                "dogs",
                starts.len(),
                format!("an integer in 1..={MAX_DOGS}"),
            ));
        }
        let dogs = starts
            .iter()
            .map(|&s| RouteProblem::new(s, sheep, goal))
            .collect::<Result<Vec<_>>>()?;
        Ok(Self { dogs })
    }

    /// N, the number of sheep.
    #[must_use]
    pub fn n_sheep(&self) -> usize {
        self.dogs[0].n_sheep()
    }

    /// M, the number of dogs.
    #[must_use]
    pub fn n_dogs(&self) -> usize {
        self.dogs.len()
    }

    /// N + M − 1, the length of a giant tour.
    #[must_use]
    pub fn n_symbols(&self) -> usize {
        self.n_sheep() + self.n_dogs() - 1
    }

    /// Dog j's route problem (its start, the sheep, the goal), 0-based.
    ///
    /// # Panics
    /// If `j` is not below M.
    #[must_use]
    pub fn dog(&self, j: usize) -> &RouteProblem {
        &self.dogs[j]
    }

    /// W_j of dog j's `route` (0-based sheep indices): eq. 17 from its start ([`RouteProblem::cost`]), 0 for an
    /// empty route.
    ///
    /// # Panics
    /// If `j` is not below M or a sheep index is N or more.
    #[must_use]
    pub fn route_cost(&self, j: usize, route: &[usize]) -> f64 {
        if route.is_empty() {
            0.0
        } else {
            self.dogs[j].cost(route)
        }
    }

    /// The M routes of `giant` (its segments between separators), dog 1 first.
    pub fn routes<'a>(&self, giant: &'a [usize]) -> impl Iterator<Item = &'a [usize]> + 'a {
        let n = self.n_sheep();
        giant.split(move |&s| s >= n)
    }

    /// Each dog's W_j for `giant`, written to `costs[..M]`, and the team cost.
    ///
    /// # Panics
    /// If `giant` has the wrong number of separators.
    pub fn costs(&self, giant: &[usize], costs: &mut [f64; MAX_DOGS]) -> TeamCost {
        let mut m = 0;
        for (j, route) in self.routes(giant).enumerate() {
            costs[j] = self.route_cost(j, route);
            m += 1;
        }
        assert_eq!(m, self.n_dogs(), "a giant tour has M − 1 separators");
        TeamCost::of(&costs[..m])
    }

    /// The team cost of `giant`.
    ///
    /// # Panics
    /// As [`TeamProblem::costs`].
    #[must_use]
    pub fn cost(&self, giant: &[usize]) -> TeamCost {
        self.costs(giant, &mut [0.0; MAX_DOGS])
    }

    /// Recosts the routes of `giant` whose segment, with its bounding separators, meets positions `lo..=hi`
    /// (the only ones a move on that stretch can change), into `costs`.
    fn recost(&self, giant: &[usize], lo: usize, hi: usize, costs: &mut [f64; MAX_DOGS]) {
        let n = self.n_sheep();
        let (mut dog, mut start) = (0, 0);
        for p in 0..=giant.len() {
            if p < giant.len() && giant[p] < n {
                continue;
            }
            // The segment start..p is dog `dog`'s; its separators sit at start − 1 and p.
            if p >= lo {
                costs[dog] = self.route_cost(dog, &giant[start..p]);
            }
            dog += 1;
            start = p + 1;
            if start > hi + 1 {
                break;
            }
        }
    }

    /// Checks that `giant` is a permutation of the N + M − 1 symbols.
    ///
    /// # Errors
    /// [`Error::Input`] naming the wrong length or the repeated or out-of-range symbol.
    pub fn check_giant(&self, giant: &[usize]) -> Result<()> {
        let len = self.n_symbols();
        if giant.len() != len {
            return Err(Error::Input(format!(
                "the giant tour has {} symbols but {} sheep and {} dogs need {len}",
                giant.len(),
                self.n_sheep(),
                self.n_dogs()
            )));
        }
        let mut seen = vec![false; len];
        for &s in giant {
            if s >= len || std::mem::replace(&mut seen[s], true) {
                return Err(Error::Input(format!(
                    "symbol {s} of the giant tour is repeated or not below {len}"
                )));
            }
        }
        Ok(())
    }

    /// The giant tour of `routes` (one per dog, dog 1 first): the routes joined by the separators N, N + 1, …
    ///
    /// # Panics
    /// In debug builds, if there are not M routes.
    #[must_use]
    pub fn giant_of(&self, routes: &[Vec<usize>]) -> Vec<usize> {
        debug_assert_eq!(routes.len(), self.n_dogs());
        let n = self.n_sheep();
        let mut giant = Vec::with_capacity(self.n_symbols());
        for (j, r) in routes.iter().enumerate() {
            if j > 0 {
                giant.push(n + j - 1);
            }
            giant.extend_from_slice(r);
        }
        giant
    }

    /// The [`TeamPlan`] of `giant`, every cost fully recomputed.
    fn plan(&self, giant: &[usize], objective: SplitObjective, initial: &[usize]) -> TeamPlan {
        let mut costs = [0.0; MAX_DOGS];
        let cost = self.costs(giant, &mut costs);
        TeamPlan {
            routes: self.routes(giant).map(<[usize]>::to_vec).collect(),
            costs: costs[..self.n_dogs()].to_vec(),
            objective,
            cost: cost.value(objective),
            makespan: cost.max,
            sum: cost.sum,
            giant: giant.to_vec(),
            initial_giant: initial.to_vec(),
            initial_cost: self.cost(initial).value(objective),
        }
    }
}

/// A planned split: each dog's route and W_j, the objective's value, and the giant tours.
#[derive(Debug, Clone, PartialEq)]
pub struct TeamPlan {
    /// Each dog's route (0-based sheep indices, in visiting order), dog 1 first; disjoint, covering every sheep.
    pub routes: Vec<Vec<usize>>,
    /// Each dog's W_j (0 for an empty route).
    pub costs: Vec<f64>,
    /// The objective the split minimised.
    pub objective: SplitObjective,
    /// The objective's value: the makespan or the sum.
    pub cost: f64,
    /// max_j W_j.
    pub makespan: f64,
    /// Σ_j W_j.
    pub sum: f64,
    /// The giant tour (the routes joined by separators N, N + 1, … in position order).
    pub giant: Vec<usize>,
    /// The initial giant tour the search started from.
    pub initial_giant: Vec<usize>,
    /// The objective's value on the initial giant tour.
    pub initial_cost: f64,
}

/// The initial giant tour of `problem` for `seed`: the one-dog random order (the Fisher–Yates draws of
/// `rng::stream(seed, Stream::Route)`) cut into M chunks of sizes as equal as possible, the first N mod M one
/// larger. Returns the tour and the stream, ready for the RLS moves.
#[must_use]
pub fn initial_giant(problem: &TeamProblem, seed: u64) -> (Vec<usize>, Rng) {
    let (n, m) = (problem.n_sheep(), problem.n_dogs());
    let mut rng = stream(seed, Stream::Route);
    let order = random_order(n, &mut rng);
    let (q, r) = (n / m, n % m);
    let mut giant = Vec::with_capacity(problem.n_symbols());
    let mut at = 0;
    for j in 0..m {
        if j > 0 {
            giant.push(n + j - 1);
        }
        let len = q + usize::from(j < r);
        giant.extend_from_slice(&order[at..at + len]);
        at += len;
    }
    (giant, rng)
}

/// The move that undoes `mv`.
fn inverse(mv: Move) -> Move {
    match mv {
        Move::Jump(i, j) => Move::Jump(j, i),
        Move::Exchange(..) | Move::Reverse(..) => mv,
    }
}

/// RLS on the giant tour (see the module docs), steppable.
#[derive(Debug, Clone)]
pub struct SplitSearch {
    problem: TeamProblem,
    operator: Operator,
    objective: SplitObjective,
    rng: Rng,
    /// Each dog's W_j for the current giant tour (`state.order`), always a fresh computation.
    costs: [f64; MAX_DOGS],
    cost: TeamCost,
    state: SearchState,
}

impl SplitSearch {
    /// RLS with `operator` for `iterations` iterations under `objective`, from [`initial_giant`] of `seed`.
    #[must_use]
    pub fn new(
        problem: TeamProblem,
        operator: Operator,
        iterations: u32,
        objective: SplitObjective,
        seed: u64,
    ) -> Self {
        let (giant, rng) = initial_giant(&problem, seed);
        Self::from_giant(problem, operator, iterations, objective, &giant, rng)
    }

    /// As [`SplitSearch::new`] from the given giant tour, drawing the moves from `rng`.
    ///
    /// # Panics
    /// If `giant` is not a giant tour of `problem` (see [`TeamProblem::check_giant`]).
    #[must_use]
    pub fn from_giant(
        problem: TeamProblem,
        operator: Operator,
        iterations: u32,
        objective: SplitObjective,
        giant: &[usize],
        rng: Rng,
    ) -> Self {
        assert!(problem.check_giant(giant).is_ok(), "not a giant tour");
        let mut costs = [0.0; MAX_DOGS];
        let cost = problem.costs(giant, &mut costs);
        let state = SearchState::new(giant, cost.value(objective), u64::from(iterations));
        Self {
            problem,
            operator,
            objective,
            rng,
            costs,
            cost,
            state,
        }
    }

    /// Runs up to `k` more iterations (never past the budget) and reports where the search stands.
    /// Allocation-free (the trace, when recording, was reserved by [`SplitSearch::record_trace`]).
    pub fn step(&mut self, k: u64) -> Progress {
        let k = k.min(self.state.remaining());
        let len = self.state.order.len();
        for _ in 0..k {
            if len >= 2 {
                self.iterate(len);
            }
            self.state.iteration += 1;
            let w = self.state.current_cost;
            self.state.record(w);
        }
        self.state.progress()
    }

    /// One RLS iteration on a giant tour of `len ≥ 2` symbols.
    fn iterate(&mut self, len: usize) {
        let (i, j) = distinct_pair(&mut self.rng, len as u32);
        let mv = self.operator.mutation(i, j);
        let giant = &mut self.state.order;
        mv.apply(giant);
        let mut costs = self.costs;
        self.problem.recost(giant, i.min(j), i.max(j), &mut costs);
        let cost = TeamCost::of(&costs[..self.problem.n_dogs()]);
        if cost.no_worse_than(self.cost, self.objective) {
            self.costs = costs;
            self.cost = cost;
            let w = cost.value(self.objective);
            self.state.current_cost = w;
            self.state.best_cost = w;
            self.state.accepted += 1;
            debug_assert_eq!(self.problem.cost(&self.state.order), cost);
        } else {
            inverse(mv).apply(&mut self.state.order);
        }
    }

    /// Steps until the budget is spent.
    pub fn finish(&mut self) -> Progress {
        let rest = self.state.remaining();
        self.step(rest)
    }

    /// Starts (clearing any previous trace) or stops recording the objective after every iteration.
    pub fn record_trace(&mut self, on: bool) {
        self.state.record_trace(on);
    }

    /// The orders (the giant tours), costs, counters, budget and trace.
    #[must_use]
    pub fn state(&self) -> &SearchState {
        &self.state
    }

    /// The current giant tour.
    #[must_use]
    pub fn giant(&self) -> &[usize] {
        self.state.order()
    }

    /// The current team cost (the per-dog costs are always a fresh computation).
    #[must_use]
    pub fn cost(&self) -> TeamCost {
        self.cost
    }

    /// The problem.
    #[must_use]
    pub fn problem(&self) -> &TeamProblem {
        &self.problem
    }

    /// The current split as a [`TeamPlan`].
    #[must_use]
    pub fn plan(&self) -> TeamPlan {
        self.problem.plan(
            self.state.order(),
            self.objective,
            self.state.initial_order(),
        )
    }
}

/// Checks that [`exact_split`] takes `n` sheep and `m` dogs.
///
/// # Errors
/// [`Error::OutOfRange`] on the field `solver` beyond [`MAX_EXACT_SPLIT_N`] sheep or
/// [`MAX_EXACT_SPLIT_ASSIGNMENTS`] assignments.
pub fn check_exact_split(n: usize, m: usize) -> Result<()> {
    let assignments = (m as u64).checked_pow(n as u32);
    if n <= MAX_EXACT_SPLIT_N && assignments.is_some_and(|a| a <= MAX_EXACT_SPLIT_ASSIGNMENTS) {
        return Ok(());
    }
    Err(Error::out_of_range(
        "solver",
        "exact",
        format!(
            "an RLS operator for N = {n} sheep and M = {m} dogs: the exact split enumerates the M^N \
             assignments and is limited to N ≤ {MAX_EXACT_SPLIT_N} and M^N ≤ {MAX_EXACT_SPLIT_ASSIGNMENTS}"
        ),
    ))
}

/// The optimal split under `objective`: every assignment of the sheep to the dogs, each dog's sheep in their
/// optimal order (Held–Karp from its start); the first optimum found wins ties (assignments in increasing
/// order of the base-M number whose digit i is sheep i's dog). Returns the giant tour and its cost.
///
/// # Errors
/// As [`check_exact_split`].
pub fn exact_split(
    problem: &TeamProblem,
    objective: SplitObjective,
) -> Result<(Vec<usize>, TeamCost)> {
    let (n, m) = (problem.n_sheep(), problem.n_dogs());
    check_exact_split(n, m)?;
    let subsets = 1usize << n;
    // best[j][S]: dog j's optimal route over the sheep of the bit set S, and its W.
    let mut best: Vec<Vec<(Vec<usize>, f64)>> = Vec::with_capacity(m);
    for j in 0..m {
        let dog = problem.dog(j);
        let mut row = Vec::with_capacity(subsets);
        row.push((Vec::new(), 0.0));
        for s in 1..subsets {
            let members: Vec<usize> = (0..n).filter(|&i| s >> i & 1 == 1).collect();
            let points: Vec<DVec2> = members.iter().map(|&i| dog.point((i + 1) as u32)).collect();
            let sub = RouteProblem::new(dog.point(0), &points, dog.point(dog.goal_node()))?;
            let (order, _) = held_karp(&sub)?;
            let route: Vec<usize> = order.iter().map(|&k| members[k]).collect();
            let w = problem.route_cost(j, &route);
            row.push((route, w));
        }
        best.push(row);
    }
    let mut digits = vec![0usize; n];
    let mut chosen: Option<(Vec<usize>, TeamCost)> = None;
    let mut masks = [0usize; MAX_DOGS];
    let mut costs = [0.0; MAX_DOGS];
    loop {
        masks[..m].fill(0);
        for (i, &d) in digits.iter().enumerate() {
            masks[d] |= 1 << i;
        }
        for j in 0..m {
            costs[j] = best[j][masks[j]].1;
        }
        let cost = TeamCost::of(&costs[..m]);
        if chosen
            .as_ref()
            .map_or(true, |(_, c)| cost.better_than(*c, objective))
        {
            chosen = Some((masks[..m].to_vec(), cost));
        }
        // The next assignment (base-M counter, digit 0 fastest).
        let mut i = 0;
        while i < n {
            digits[i] += 1;
            if digits[i] < m {
                break;
            }
            digits[i] = 0;
            i += 1;
        }
        if i == n {
            break;
        }
    }
    let (masks, _) = chosen.expect("at least one assignment");
    let routes: Vec<Vec<usize>> = masks
        .iter()
        .enumerate()
        .map(|(j, &s)| best[j][s].0.clone())
        .collect();
    let giant = problem.giant_of(&routes);
    let cost = problem.cost(&giant);
    Ok((giant, cost))
}

/// Plans the split of `problem` with `solver` under `objective`, from the initial giant tour of `seed`: RLS on
/// the giant tour for an RLS solver, [`exact_split`] for the exact one.
///
/// # Errors
/// [`Error::OutOfRange`] on `solver` for two-opt (not available with several dogs) and as
/// [`check_exact_split`] for the exact split; as [`Solver::validate`] for the budget.
pub fn plan_split(
    problem: &TeamProblem,
    solver: &Solver,
    objective: SplitObjective,
    seed: u64,
) -> Result<TeamPlan> {
    solver.validate()?;
    match *solver {
        Solver::Rls {
            operator,
            iterations,
        } => {
            let mut search = SplitSearch::new(problem.clone(), operator, iterations, objective, seed);
            search.finish();
            Ok(search.plan())
        }
        Solver::Exact => {
            let (initial, _) = initial_giant(problem, seed);
            let (giant, _) = exact_split(problem, objective)?;
            Ok(problem.plan(&giant, objective, &initial))
        }
        Solver::TwoOpt { .. } => Err(Error::out_of_range(
            "solver",
            SolverKind::TwoOpt.name(),
            "an RLS operator (exchange, jump, reverse) or exact with several dogs: the route split runs RLS \
             on a giant tour",
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::route::cost::random_instance;

    fn team(n: usize, m: usize, seed: u64) -> TeamProblem {
        let one = random_instance(n, seed);
        let sheep = &one.points()[1..=n];
        let starts: Vec<DVec2> = (0..m)
            .map(|j| DVec2::new(-30.0 + 20.0 * j as f64, 50.0 - 35.0 * j as f64))
            .collect();
        TeamProblem::new(&starts, sheep, DVec2::ZERO).unwrap()
    }

    fn rls(p: &TeamProblem, op: Operator, it: u32, obj: SplitObjective, seed: u64) -> TeamPlan {
        let solver = Solver::Rls {
            operator: op,
            iterations: it,
        };
        plan_split(p, &solver, obj, seed).unwrap()
    }

    fn check_routes(p: &TeamProblem, plan: &TeamPlan) {
        assert_eq!(plan.routes.len(), p.n_dogs());
        let mut all: Vec<usize> = plan.routes.concat();
        all.sort_unstable();
        assert_eq!(all, (0..p.n_sheep()).collect::<Vec<_>>());
    }

    #[test]
    fn names_round_trip() {
        crate::choice::assert_serde_names::<SplitObjective>();
        crate::choice::assert_round_trip::<SplitObjective>();
        assert_eq!(
            "max".parse::<SplitObjective>().unwrap_err().to_string(),
            "invalid split = max: must be one of makespan, sum"
        );
    }

    #[test]
    fn one_dog_is_the_route_problem() {
        let one = random_instance(12, 3);
        let p = TeamProblem::new(
            &[DVec2::new(-30.0, 50.0)],
            &one.points()[1..=12],
            DVec2::ZERO,
        )
        .unwrap();
        assert_eq!(*p.dog(0), one);
        let (giant, _) = initial_giant(&p, 9);
        let mut rng = stream(9, Stream::Route);
        assert_eq!(
            giant,
            random_order(12, &mut rng),
            "the one-dog initial order"
        );
        for order in [giant.clone(), (0..12).collect()] {
            let c = p.cost(&order);
            assert_eq!(c.max.to_bits(), one.cost(&order).to_bits());
            assert_eq!(c.sum.to_bits(), one.cost(&order).to_bits());
        }
    }

    #[test]
    fn a_giant_tour_costs_its_routes() {
        let p = team(9, 3, 1);
        // Routes [3, 0], [], [8, 1, 2, 7, 4, 6, 5]: separators 9 and 10 (their numbers do not matter).
        let giant = [3, 0, 10, 9, 8, 1, 2, 7, 4, 6, 5];
        p.check_giant(&giant).unwrap();
        let routes: Vec<&[usize]> = p.routes(&giant).collect();
        assert_eq!(routes, [&[3, 0][..], &[], &[8, 1, 2, 7, 4, 6, 5]]);
        let w: Vec<f64> = (0..3).map(|j| p.dog(j).cost(routes[j])).collect();
        let c = p.cost(&giant);
        assert_eq!(c.max, w[0].max(w[2]), "the empty route costs 0");
        assert_eq!(c.sum, w[0] + 0.0 + w[2]);
        assert_eq!(p.route_cost(1, &[]), 0.0);
        assert!(p.check_giant(&giant[1..]).is_err());
        assert!(p.check_giant(&[3, 0, 10, 10, 8, 1, 2, 7, 4, 6, 5]).is_err());
        let g = p.giant_of(&[vec![3, 0], vec![], vec![8, 1, 2, 7, 4, 6, 5]]);
        assert_eq!(g, [3, 0, 9, 10, 8, 1, 2, 7, 4, 6, 5]);
    }

    #[test]
    fn the_initial_giant_tour_is_balanced() {
        let p = team(10, 4, 2);
        let (giant, _) = initial_giant(&p, 5);
        p.check_giant(&giant).unwrap();
        let sizes: Vec<usize> = p.routes(&giant).map(<[usize]>::len).collect();
        assert_eq!(sizes, [3, 3, 2, 2]);
        // More dogs than sheep: the last routes are empty.
        let p = team(2, 4, 2);
        let (giant, _) = initial_giant(&p, 5);
        let sizes: Vec<usize> = p.routes(&giant).map(<[usize]>::len).collect();
        assert_eq!(sizes, [1, 1, 0, 0]);
    }

    #[test]
    fn lexicographic_makespan() {
        let a = TeamCost { max: 5.0, sum: 9.0 };
        let b = TeamCost { max: 5.0, sum: 8.0 };
        let c = TeamCost {
            max: 4.0,
            sum: 12.0,
        };
        let mk = SplitObjective::Makespan;
        assert!(b.better_than(a, mk) && c.better_than(b, mk) && a.no_worse_than(a, mk));
        assert!(!a.better_than(a, mk));
        assert!(b.better_than(c, SplitObjective::Sum));
        assert_eq!(c.value(mk), 4.0);
        assert_eq!(c.value(SplitObjective::Sum), 12.0);
        assert_eq!(
            TeamCost::of(&[1.0, 3.0, 2.0]),
            TeamCost { max: 3.0, sum: 6.0 }
        );
    }

    #[test]
    fn rls_keeps_fresh_costs_and_never_gets_worse() {
        for &op in Operator::ALL {
            for obj in [SplitObjective::Makespan, SplitObjective::Sum] {
                let p = team(25, 3, 4);
                let mut s = SplitSearch::new(p.clone(), op, 3000, obj, 7);
                s.record_trace(true);
                let mut last = s.cost();
                for _ in 0..30 {
                    s.step(100);
                    assert!(s.cost().no_worse_than(last, obj), "{op} {obj}");
                    last = s.cost();
                    assert_eq!(p.cost(s.giant()), s.cost(), "fresh costs");
                }
                assert!(s.state().trace().windows(2).all(|w| w[1] <= w[0]));
                assert_eq!(s.state().trace().len(), 3001);
                let plan = s.plan();
                check_routes(&p, &plan);
                assert!(plan.cost < plan.initial_cost, "{op} {obj}");
                assert_eq!(plan.cost, p.cost(&plan.giant).value(obj));
                for (j, r) in plan.routes.iter().enumerate() {
                    assert_eq!(plan.costs[j], p.route_cost(j, r));
                }
            }
        }
    }

    #[test]
    fn deterministic_and_batch_independent() {
        let p = team(15, 2, 8);
        let mut a = SplitSearch::new(p.clone(), Operator::Jump, 900, SplitObjective::Makespan, 3);
        let mut b = a.clone();
        a.finish();
        for _ in 0..9 {
            b.step(100);
        }
        assert_eq!(a.state(), b.state());
        assert_eq!(
            a.plan(),
            rls(&p, Operator::Jump, 900, SplitObjective::Makespan, 3)
        );
    }

    #[test]
    fn exact_is_never_worse_and_rls_reaches_it() {
        for (n, m, seed) in [(5, 2, 1), (6, 3, 2), (7, 3, 3), (7, 2, 4), (4, 3, 5)] {
            let p = team(n, m, seed);
            for obj in [SplitObjective::Makespan, SplitObjective::Sum] {
                let (giant, best) = exact_split(&p, obj).unwrap();
                p.check_giant(&giant).unwrap();
                assert_eq!(p.cost(&giant), best);
                let mut reached = false;
                for &op in Operator::ALL {
                    for s in 0..4 {
                        let plan = rls(&p, op, 20_000, obj, s);
                        let got = p.cost(&plan.giant);
                        let tol = 1e-9 * best.value(obj);
                        assert!(
                            got.value(obj) >= best.value(obj) - tol,
                            "{n} {m} {obj} {op}"
                        );
                        reached |= got.value(obj) <= best.value(obj) + tol;
                    }
                }
                assert!(
                    reached,
                    "RLS reaches the optimum of N = {n}, M = {m}, {obj}"
                );
            }
        }
    }

    #[test]
    fn exact_with_one_dog_is_held_karp() {
        let one = random_instance(8, 6);
        let p = TeamProblem::new(&[one.point(0)], &one.points()[1..=8], DVec2::ZERO).unwrap();
        let (giant, cost) = exact_split(&p, SplitObjective::Makespan).unwrap();
        let (order, w) = held_karp(&one).unwrap();
        assert_eq!((giant, cost.max), (order, w));
    }

    #[test]
    fn limits_are_errors_on_the_solver() {
        assert!(check_exact_split(10, 4).is_ok());
        assert!(check_exact_split(6, 8).is_ok());
        for (n, m) in [(11, 1), (7, 8), (10, 5)] {
            let e = check_exact_split(n, m).unwrap_err();
            assert_eq!(e.field(), Some("solver"), "{n} {m}");
        }
        let p = team(11, 2, 1);
        let e = plan_split(&p, &Solver::Exact, SplitObjective::Sum, 0).unwrap_err();
        assert_eq!(e.field(), Some("solver"));
        let e =
            plan_split(&p, &Solver::TwoOpt { restarts: 3 }, SplitObjective::Sum, 0).unwrap_err();
        assert_eq!(e.field(), Some("solver"));
        assert!(e.to_string().contains("several dogs"), "{e}");
        let e = TeamProblem::new(&[], &[DVec2::ONE], DVec2::ZERO).unwrap_err();
        assert_eq!(e.field(), Some("dogs"));
        let e = TeamProblem::new(&[DVec2::ZERO; 9], &[DVec2::ONE], DVec2::ZERO).unwrap_err();
        assert_eq!(e.field(), Some("dogs"));
    }

    #[test]
    fn the_exact_plan_keeps_the_initial_tour() {
        let p = team(6, 2, 9);
        let plan = plan_split(&p, &Solver::Exact, SplitObjective::Makespan, 4).unwrap();
        assert_eq!(plan.initial_giant, initial_giant(&p, 4).0);
        assert!(plan.cost <= plan.initial_cost);
        check_routes(&p, &plan);
    }
}
