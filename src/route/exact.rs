//! The exact optimum by Held–Karp dynamic programming over subsets, start and goal fixed.
//!
//! `C(S, j)` is the length of the shortest path that leaves the start, visits exactly the sheep of `S` and ends
//! at sheep `j ∈ S`: `C({j}, j) = d(start, j)` and `C(S, j) = min_{k ∈ S∖{j}} C(S∖{j}, k) + d(k, j)`. The
//! optimum is `min_j C(all, j) + d(j, goal)`. Only the entries with `j ∈ S` are stored (N · 2^(N−1) of them,
//! 84 MB at N = 20) and the optimal order is recovered by re-deriving each arg min, so there is no parent
//! table. Time is Θ(N² 2^N): about 0.1–0.3 s at N = 20.

use super::cost::RouteProblem;
use crate::error::{Error, Result};

/// The largest N the exact solver accepts.
pub const EXACT_MAX_SHEEP: usize = 20;

/// An optimal order and its W, by Held–Karp.
///
/// Among equally short orders the one found first is returned (deterministically: lowest index wins ties).
///
/// # Errors
/// [`Error::Solver`] if the instance has more than [`EXACT_MAX_SHEEP`] sheep.
pub fn held_karp(problem: &RouteProblem) -> Result<(Vec<usize>, f64)> {
    let n = problem.n_sheep();
    if n > EXACT_MAX_SHEEP {
        return Err(Error::Solver(format!(
            "the exact (Held–Karp) solver is limited to N ≤ {EXACT_MAX_SHEEP} sheep (its table has N·2^(N−1) \
             entries), but this instance has N = {n}; use the two-opt solver instead"
        )));
    }
    // Sheep-only matrix (sheep k is node k + 1), and the distances from the start and to the goal.
    let ds: Vec<f64> = (0..n * n)
        .map(|x| problem.dist(x / n + 1, x % n + 1))
        .collect();
    let from_start: Vec<f64> = (0..n).map(|k| problem.dist(0, k + 1)).collect();
    let to_goal: Vec<f64> = (0..n).map(|k| problem.dist(k + 1, n + 1)).collect();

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
    fn limit_is_a_solver_error() {
        let sheep = vec![DVec2::ONE; EXACT_MAX_SHEEP + 1];
        let p = RouteProblem::new(DVec2::ZERO, &sheep, DVec2::ZERO).unwrap();
        assert!(matches!(held_karp(&p), Err(Error::Solver(_))));
    }
}
