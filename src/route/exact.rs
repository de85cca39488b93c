//! The exact optimum by Held–Karp dynamic programming over subsets, start and goal fixed.
//!
//! `C(S, j)` is the length of the shortest path that leaves the start, visits exactly the sheep of `S` and ends
//! at sheep `j ∈ S`: `C({j}, j) = d(start, j)` and `C(S, j) = min_{k ∈ S∖{j}} C(S∖{j}, k) + d(k, j)`. The
//! optimum is `min_j C(all, j) + d(j, goal)`. Only the entries with `j ∈ S` are stored (N · 2^(N−1) of them,
//! 84 MB at N = 20) and the optimal order is recovered by re-deriving each arg min, so there is no parent
//! table. Time is Θ(N² 2^N): about 0.1–0.3 s at N = 20.
//!
//! [`ExactSearch`] is the one-step search behind [`Solver::Exact`](super::Solver::Exact).

use super::cost::RouteProblem;
use super::state::SearchState;
use super::Progress;
use crate::error::{Error, Result};

/// The largest N the exact solver accepts.
pub const MAX_EXACT_N: usize = 20;

/// Checks that the exact solver can take `n` sheep.
///
/// # Errors
/// [`Error::OutOfRange`] on the field `solver` (the choice to change: the two-opt solver takes any N) beyond
/// [`MAX_EXACT_N`].
pub fn check_exact_n(n: usize) -> Result<()> {
    if n <= MAX_EXACT_N {
        Ok(())
    } else {
        Err(Error::out_of_range(
            "solver",
            "exact",
            format!(
                "two-opt or an RLS operator for N = {n}: the exact solver (Held–Karp) is limited to \
                 N ≤ {MAX_EXACT_N} sheep, its table having N·2^(N−1) entries"
            ),
        ))
    }
}

/// An optimal order and its W, by Held–Karp.
///
/// Among equally short orders the one found first is returned (deterministically: lowest index wins ties).
///
/// # Errors
/// As [`check_exact_n`], for more than [`MAX_EXACT_N`] sheep.
pub fn held_karp(problem: &RouteProblem) -> Result<(Vec<usize>, f64)> {
    let n = problem.n_sheep();
    check_exact_n(n)?;
    // Sheep-only matrix (sheep k is node k + 1), and the distances from the start and to the goal.
    let node = |k: usize| (k + 1) as u32;
    let ds: Vec<f64> = (0..n * n)
        .map(|x| problem.dist(node(x / n), node(x % n)))
        .collect();
    let from_start: Vec<f64> = (0..n).map(|k| problem.dist(0, node(k))).collect();
    let to_goal: Vec<f64> = (0..n)
        .map(|k| problem.dist(node(k), problem.goal_node()))
        .collect();

    let full: usize = (1 << n) - 1;
    // off[S] = Σ_{T < S} |T|: where the |S| entries of subset S start (in increasing order of j).
    let mut off = vec![0u32; 1 << n];
    for s in 1..=full {
        off[s] = off[s - 1] + (s - 1).count_ones();
    }
    let mut dp = vec![0.0f64; n << (n - 1)];

    // The best predecessor of j at the end of a path over `prev ∪ {j}`: (value, k). First strict minimum wins.
    let relax = |dp: &[f64], prev: usize, j: usize| -> (f64, usize) {
        let base = off[prev] as usize;
        let row = &ds[j * n..(j + 1) * n];
        let mut best = (f64::INFINITY, usize::MAX);
        let mut bits = prev;
        let mut r = 0;
        while bits != 0 {
            let k = bits.trailing_zeros() as usize;
            bits &= bits - 1;
            let v = dp[base + r] + row[k];
            if v < best.0 {
                best = (v, k);
            }
            r += 1;
        }
        best
    };

    for s in 1..=full {
        let base = off[s] as usize;
        if s.is_power_of_two() {
            dp[base] = from_start[s.trailing_zeros() as usize];
            continue;
        }
        let mut bits = s;
        let mut r = 0;
        while bits != 0 {
            let j = bits.trailing_zeros() as usize;
            bits &= bits - 1;
            dp[base + r] = relax(&dp, s ^ (1 << j), j).0;
            r += 1;
        }
    }

    // The last sheep, then walk back through the arg mins.
    let base = off[full] as usize;
    let mut last = (f64::INFINITY, 0);
    for j in 0..n {
        let v = dp[base + j] + to_goal[j];
        if v < last.0 {
            last = (v, j);
        }
    }
    let mut order = Vec::with_capacity(n);
    let (mut s, mut j) = (full, last.1);
    order.push(j);
    while !s.is_power_of_two() {
        let prev = s ^ (1 << j);
        let k = relax(&dp, prev, j).1;
        order.push(k);
        s = prev;
        j = k;
    }
    order.reverse();
    let cost = problem.cost(&order);
    Ok((order, cost))
}

/// The exact solver as a one-step search: its budget is the single solve.
#[derive(Debug, Clone)]
pub struct ExactSearch {
    problem: RouteProblem,
    state: SearchState,
}

impl ExactSearch {
    /// The search from the initial `order` (reported until it is solved).
    ///
    /// # Errors
    /// As [`check_exact_n`]; [`Error::Input`] if `order` is not a permutation of the sheep.
    pub fn new(problem: RouteProblem, order: &[usize]) -> Result<Self> {
        check_exact_n(problem.n_sheep())?;
        problem.check_order(order)?;
        let state = SearchState::new(order, problem.cost(order), 1);
        Ok(Self { problem, state })
    }

    /// Solves the instance if `k ≥ 1` and it is not yet solved; reports where the search stands.
    pub fn step(&mut self, k: u64) -> Progress {
        if k > 0 && !self.state.is_done() {
            // The size limit was checked in `new`, so this cannot fail.
            if let Ok((order, cost)) = held_karp(&self.problem) {
                let st = &mut self.state;
                st.order = order;
                st.current_cost = cost;
                st.best_cost = cost;
                st.iteration = 1;
                st.accepted = 1;
                st.record(cost);
            }
        }
        self.state.progress()
    }

    /// The orders, costs, counters and trace.
    #[must_use]
    pub fn state(&self) -> &SearchState {
        &self.state
    }

    /// Starts (clearing any previous trace) or stops recording W; the solve adds one value.
    pub fn record_trace(&mut self, on: bool) {
        self.state.record_trace(on);
    }

    /// The instance.
    #[must_use]
    pub fn problem(&self) -> &RouteProblem {
        &self.problem
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec2;

    #[test]
    fn collinear_sheep_are_visited_in_line() {
        let sheep: Vec<DVec2> = [3.0, 1.0, 4.0, 2.0]
            .iter()
            .map(|&x| DVec2::new(x, 0.0))
            .collect();
        let p = RouteProblem::new(DVec2::ZERO, &sheep, DVec2::new(5.0, 0.0)).unwrap();
        let (order, cost) = held_karp(&p).unwrap();
        assert_eq!(order, vec![1, 3, 0, 2]);
        assert_eq!(cost, 5.0);
    }

    #[test]
    fn one_sheep() {
        let p = RouteProblem::new(DVec2::ZERO, &[DVec2::new(3.0, 4.0)], DVec2::ZERO).unwrap();
        assert_eq!(held_karp(&p).unwrap(), (vec![0], 10.0));
    }

    #[test]
    fn limit_is_an_error_on_the_solver() {
        let sheep = vec![DVec2::ONE; MAX_EXACT_N + 1];
        let p = RouteProblem::new(DVec2::ZERO, &sheep, DVec2::ZERO).unwrap();
        let e = held_karp(&p).unwrap_err();
        assert_eq!(e.field(), Some("solver"));
        assert!(e.to_string().contains("N ≤ 20"), "{e}");
        assert!(ExactSearch::new(p, &(0..21).collect::<Vec<_>>()).is_err());
    }

    #[test]
    fn the_search_solves_in_one_step() {
        let sheep: Vec<DVec2> = [3.0, 1.0, 4.0, 2.0]
            .iter()
            .map(|&x| DVec2::new(x, 0.0))
            .collect();
        let p = RouteProblem::new(DVec2::ZERO, &sheep, DVec2::new(5.0, 0.0)).unwrap();
        let mut e = ExactSearch::new(p, &[0, 1, 2, 3]).unwrap();
        e.record_trace(true);
        assert_eq!(e.step(0).iteration, 0);
        let pr = e.step(7);
        assert_eq!((pr.iteration, pr.accepted, pr.done), (1, 1, true));
        assert_eq!((pr.current_cost, pr.best_cost), (5.0, 5.0));
        assert_eq!(e.state().order(), &[1, 3, 0, 2]);
        assert_eq!(e.state().initial_order(), &[0, 1, 2, 3]);
        assert_eq!(e.state().trace(), &[e.state().initial_cost(), 5.0]);
    }
}
