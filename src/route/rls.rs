//! Randomized Local Search (section 3.1, Algorithm 1's `RLS` procedure), steppable.
//!
//! Each iteration draws two distinct positions `i ≠ j` of the order uniformly, scores the operator's [`Move`]
//! by [`RouteProblem::delta`] from the edges it touches, and applies it only when it does not increase W
//! (ties accepted). The running W is updated by the same delta; in debug builds every accepted move is checked
//! against a full recomputation of W (relative tolerance 1e-9). Accept/reject decisions never read the
//! running W, so the tiny drift of the running sum cannot change the search.
//!
//! [`Rls::step`] runs its iterations in one monomorphised loop per operator. [`Rls::step_one`] runs a single
//! iteration and reports it ([`Candidate`]: the operator, the positions i and j, the sheep there, ΔW and
//! whether it was kept), for the page's phase-1 "Step"; it draws the pair with the same [`distinct_pair`] from
//! the same stream, scores it with the same delta and applies the same accept test ([`accepts`]), so stepping one
//! iteration at a time is the same search as batch stepping, bit for bit.

use rand::RngCore;

use super::cost::{Move, RouteProblem};
use super::state::{random_order, SearchState};
use super::{Operator, Progress};
use crate::error::Result;
use crate::rng::{stream, Rng, Stream};

/// A steppable RLS run on one instance, with a budget of iterations.
#[derive(Debug, Clone)]
pub struct Rls {
    problem: RouteProblem,
    operator: Operator,
    rng: Rng,
    /// The current order as a tour (with the start and goal sentinels); `state.order` is kept in sync with it
    /// at the end of every step.
    tour: Vec<u32>,
    state: SearchState,
}

/// Two distinct positions in `0..n` (`n ≥ 2`), uniform over the n (n − 1) ordered pairs, from one 64-bit draw
/// (Lemire's multiply-and-reject on each 32-bit half; a rejection, probability below n / 2³², draws again).
#[inline(always)]
pub(super) fn distinct_pair(rng: &mut Rng, n: u32) -> (usize, usize) {
    let n1 = n - 1;
    loop {
        let r = rng.next_u64();
        let a = (r & 0xFFFF_FFFF) * u64::from(n);
        let b = (r >> 32) * u64::from(n1);
        if ((a as u32) < n && (a as u32) < n.wrapping_neg() % n)
            || ((b as u32) < n1 && (b as u32) < n1.wrapping_neg() % n1)
        {
            continue;
        }
        let i = (a >> 32) as usize;
        let j = (b >> 32) as usize;
        return (i, if j >= i { j + 1 } else { j });
    }
}

/// RLS's accept test: keep a move that does not increase W (ties accepted).
#[inline(always)]
fn accepts(delta: f64) -> bool {
    delta <= 0.0
}

/// One RLS iteration as drawn and decided ([`Rls::step_one`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Candidate {
    /// The mutation operator.
    pub operator: Operator,
    /// The first drawn position in the order (0-based): the element moved by Jump; one end of the swap or of the
    /// reversed stretch.
    pub i: usize,
    /// The second drawn position (0-based, ≠ `i`): where Jump's element ends; the other end of the swap or of
    /// the stretch.
    pub j: usize,
    /// The sheep at position `i` before the move (0-based sheep index).
    pub sheep_i: usize,
    /// The sheep at position `j` before the move.
    pub sheep_j: usize,
    /// ΔW = W(π′) − W(π) from the touched edges: exactly the value the accept test compared with 0.
    pub delta: f64,
    /// Whether the move was kept (ΔW ≤ 0) and the order changed.
    pub kept: bool,
}

impl Candidate {
    /// The move, as [`Operator::mutation`] of the two positions.
    #[must_use]
    pub fn mv(&self) -> Move {
        self.operator.mutation(self.i, self.j)
    }
}

/// What one iteration did ([`Rls::step_one`], [`super::RouteSearch::step_one`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SearchStep {
    /// The counters and costs after it (`accepted` is the running count of kept moves).
    pub progress: Progress,
    /// The RLS move it drew; `None` for a two-opt round, the exact solve, and RLS with fewer than two sheep (no
    /// two distinct positions: the iteration only counts).
    pub candidate: Option<Candidate>,
}

const EXCHANGE: u8 = 0;
const JUMP: u8 = 1;
const REVERSE: u8 = 2;

impl Rls {
    /// RLS with `operator` for `iterations` iterations, from a uniformly random initial order drawn from
    /// `rng::stream(seed, Stream::Route)`; the moves continue on the same stream.
    #[must_use]
    pub fn new(problem: RouteProblem, operator: Operator, iterations: u32, seed: u64) -> Self {
        let mut rng = stream(seed, Stream::Route);
        let order = random_order(problem.n_sheep(), &mut rng);
        Self::build(problem, operator, iterations, &order, rng)
    }

    /// RLS with `operator` for `iterations` iterations from the given initial `order`, drawing its moves from
    /// `rng`.
    ///
    /// # Errors
    /// [`crate::Error::Input`] if `order` is not a permutation of the sheep.
    pub fn from_order(
        problem: RouteProblem,
        operator: Operator,
        iterations: u32,
        order: &[usize],
        rng: Rng,
    ) -> Result<Self> {
        problem.check_order(order)?;
        Ok(Self::build(problem, operator, iterations, order, rng))
    }

    fn build(
        problem: RouteProblem,
        operator: Operator,
        iterations: u32,
        order: &[usize],
        rng: Rng,
    ) -> Self {
        let tour = problem.tour(order);
        let state = SearchState::new(order, problem.cost(order), u64::from(iterations));
        Self {
            problem,
            operator,
            rng,
            tour,
            state,
        }
    }

    /// Runs up to `k` more iterations (never past the budget) and reports where the search stands.
    pub fn step(&mut self, k: u64) -> Progress {
        let k = k.min(self.state.remaining());
        let accepted_before = self.state.accepted;
        // The first `recorded` iterations go to the trace (which keeps at most MAX_TRACE_LEN values), the rest
        // not.
        let recorded = k.min(self.state.trace_room());
        if recorded > 0 {
            self.run_with(true, recorded);
        }
        if k > recorded {
            self.run_with(false, k - recorded);
        }
        if self.state.accepted != accepted_before {
            self.state.set_order_from_tour(&self.tour);
        }
        self.state.progress()
    }

    fn run_with(&mut self, trace: bool, k: u64) {
        match (self.operator, trace) {
            (Operator::Exchange, false) => self.run::<EXCHANGE, false>(k),
            (Operator::Exchange, true) => self.run::<EXCHANGE, true>(k),
            (Operator::Jump, false) => self.run::<JUMP, false>(k),
            (Operator::Jump, true) => self.run::<JUMP, true>(k),
            (Operator::Reverse, false) => self.run::<REVERSE, false>(k),
            (Operator::Reverse, true) => self.run::<REVERSE, true>(k),
        }
    }

    #[inline(never)]
    fn run<const OP: u8, const TRACE: bool>(&mut self, k: u64) {
        let Self {
            problem,
            rng,
            tour,
            state,
            ..
        } = self;
        let n = problem.n_sheep();
        state.iteration += k;
        let trace = &mut state.trace;
        if n < 2 {
            // No two distinct positions: every iteration is a no-op.
            if TRACE {
                trace.resize(trace.len() + k as usize, state.current_cost);
            }
            return;
        }
        let n32 = n as u32;
        let mut w = state.current_cost;
        let mut acc = 0u64;
        for _ in 0..k {
            let (i, j) = distinct_pair(rng, n32);
            let d = match OP {
                EXCHANGE => problem.exchange_delta(tour, i, j),
                JUMP => problem.jump_delta(tour, i, j),
                _ => problem.reverse_delta(tour, i, j),
            };
            if accepts(d) {
                let mv = match OP {
                    EXCHANGE => Move::Exchange(i, j),
                    JUMP => Move::Jump(i, j),
                    _ => Move::Reverse(i, j),
                };
                mv.apply_to_tour(tour);
                w += d;
                acc += 1;
                debug_assert!(
                    (w - problem.tour_cost(tour)).abs()
                        <= 1e-9 * problem.tour_cost(tour).max(f64::MIN_POSITIVE),
                    "running W {w} drifted from {}",
                    problem.tour_cost(tour)
                );
            }
            if TRACE {
                trace.push(w);
            }
        }
        // RLS never accepts a worse order: the current W is the best.
        state.current_cost = w;
        state.best_cost = w;
        state.accepted += acc;
    }

    /// Runs one iteration and reports its move; `None` (and nothing runs) once the budget is spent.
    ///
    /// The same iteration as one of [`Rls::step`]'s: any mix of `step_one` and `step` calls is the same search.
    pub fn step_one(&mut self) -> Option<SearchStep> {
        if self.state.remaining() == 0 {
            return None;
        }
        let n = self.problem.n_sheep();
        if n < 2 {
            let progress = self.step(1);
            return Some(SearchStep {
                progress,
                candidate: None,
            });
        }
        let (i, j) = distinct_pair(&mut self.rng, n as u32);
        let mv = self.operator.mutation(i, j);
        let sheep = |p: usize| self.tour[p + 1] as usize - 1;
        let (sheep_i, sheep_j) = (sheep(i), sheep(j));
        let delta = self.problem.delta(&self.tour, mv);
        let kept = accepts(delta);
        let state = &mut self.state;
        if kept {
            mv.apply_to_tour(&mut self.tour);
            state.current_cost += delta;
            state.best_cost = state.current_cost;
            state.accepted += 1;
            state.set_order_from_tour(&self.tour);
        }
        state.iteration += 1;
        state.record(state.current_cost);
        Some(SearchStep {
            progress: state.progress(),
            candidate: Some(Candidate {
                operator: self.operator,
                i,
                j,
                sheep_i,
                sheep_j,
                delta,
                kept,
            }),
        })
    }

    /// Where the search stands.
    #[must_use]
    pub fn progress(&self) -> Progress {
        self.state.progress()
    }

    /// The orders, costs, counters and trace.
    #[must_use]
    pub fn state(&self) -> &SearchState {
        &self.state
    }

    /// Starts (clearing any previous trace) or stops recording W after every iteration (see
    /// [`SearchState::trace`]; the trace is reserved up front).
    pub fn record_trace(&mut self, on: bool) {
        self.state.record_trace(on);
    }

    /// The current order (0-based sheep indices).
    #[must_use]
    pub fn order(&self) -> &[usize] {
        self.state.order()
    }

    /// The current W, maintained by O(1) deltas.
    #[must_use]
    pub fn cost(&self) -> f64 {
        self.state.current_cost
    }

    /// The mutation operator.
    #[must_use]
    pub fn operator(&self) -> Operator {
        self.operator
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
    use crate::choice::Choice;
    use glam::DVec2;

    fn instance(n: usize, seed: u64) -> RouteProblem {
        crate::route::cost::random_instance(n, seed)
    }

    #[test]
    fn pairs_are_distinct_and_cover_all_ordered_pairs() {
        let mut rng = stream(3, Stream::Route);
        let n = 5;
        let mut seen = vec![0u32; n * n];
        for _ in 0..20_000 {
            let (i, j) = distinct_pair(&mut rng, n as u32);
            assert!(i < n && j < n && i != j);
            seen[i * n + j] += 1;
        }
        for i in 0..n {
            for j in 0..n {
                if i != j {
                    // 20 000 / 20 = 1000 expected per pair.
                    assert!(
                        (800..1200).contains(&seen[i * n + j]),
                        "pair ({i},{j}): {}",
                        seen[i * n + j]
                    );
                }
            }
        }
    }

    #[test]
    fn never_increases_and_tracks_full_recomputation() {
        for &op in Operator::ALL {
            let mut rls = Rls::new(instance(30, 1), op, 5000, 9);
            rls.record_trace(true);
            let mut last = rls.cost();
            for _ in 0..50 {
                let p = rls.step(100);
                assert!(p.current_cost <= last);
                last = p.current_cost;
                let full = rls.problem().cost(rls.order());
                assert!((full - p.current_cost).abs() <= 1e-9 * full);
            }
            let trace = rls.state().trace();
            assert_eq!(trace.len(), 5001);
            assert!(trace.windows(2).all(|w| w[1] <= w[0]));
            assert!(rls.cost() < rls.state().initial_cost());
            assert!(rls.progress().done);
            assert_eq!(rls.step(10).iteration, 5000, "never past the budget");
        }
    }

    #[test]
    fn batching_does_not_change_the_run() {
        let mut a = Rls::new(instance(20, 2), Operator::Jump, 1000, 5);
        let mut b = a.clone();
        a.step(1000);
        for _ in 0..10 {
            b.step(73);
        }
        b.step(270);
        assert_eq!(a.order(), b.order());
        assert_eq!(a.cost().to_bits(), b.cost().to_bits());
        assert_eq!(a.state(), b.state());
    }

    #[test]
    fn ties_are_accepted() {
        // Every sheep on one spot: every move leaves W unchanged, so every move is accepted.
        let p = RouteProblem::new(
            DVec2::new(-30.0, 50.0),
            &[DVec2::new(5.0, 5.0); 6],
            DVec2::ZERO,
        )
        .unwrap();
        for &op in Operator::ALL {
            let mut rls = Rls::new(p.clone(), op, 500, 1);
            let pr = rls.step(500);
            assert_eq!(pr.accepted, 500);
            assert_eq!(pr.iteration, 500);
        }
    }

    #[test]
    fn one_sheep_is_a_no_op() {
        let p =
            RouteProblem::new(DVec2::ZERO, &[DVec2::new(1.0, 0.0)], DVec2::new(2.0, 0.0)).unwrap();
        let mut rls = Rls::new(p, Operator::Reverse, 10, 0);
        rls.record_trace(true);
        let pr = rls.step(10);
        assert_eq!((pr.iteration, pr.accepted, pr.current_cost), (10, 0, 2.0));
        assert_eq!(rls.state().trace(), &[2.0; 11]);
    }

    #[test]
    fn one_at_a_time_is_the_batch_search() {
        for &op in Operator::ALL {
            let start = Rls::new(instance(25, 3), op, 3000, 11);
            let mut batch = start.clone();
            batch.record_trace(true);
            batch.step(1500);
            batch.step(1500);
            let mut single = start.clone();
            single.record_trace(true);
            let mut kept = 0;
            let mut it = 0;
            while let Some(s) = single.step_one() {
                let c = s.candidate.expect("25 sheep: every iteration draws a move");
                it += 1;
                kept += u64::from(c.kept);
                assert_eq!((s.progress.iteration, s.progress.accepted), (it, kept));
                assert_eq!(c.operator, op);
                assert_ne!(c.i, c.j);
                // Mix in batches: still the same search.
                if it % 500 == 0 && it < 3000 {
                    let p = single.step(7);
                    it += 7;
                    kept = p.accepted;
                }
            }
            assert_eq!(it, 3000);
            assert_eq!(single.state(), batch.state(), "{op}");
            assert_eq!(single.cost().to_bits(), batch.cost().to_bits());
            assert_eq!(single.state().trace(), batch.state().trace());
            assert_eq!(single.step_one(), None, "the budget is spent");
        }
    }

    #[test]
    fn a_candidate_is_the_move_the_accept_test_saw() {
        for &op in Operator::ALL {
            let mut rls = Rls::new(instance(12, 8), op, 400, 2);
            let (mut kept, mut rejected) = (0, 0);
            for _ in 0..400 {
                let before = rls.order().to_vec();
                let w = rls.problem().cost(&before);
                let c = rls.step_one().unwrap().candidate.unwrap();
                assert_eq!((before[c.i], before[c.j]), (c.sheep_i, c.sheep_j));
                let mut moved = before.clone();
                c.mv().apply(&mut moved);
                // ΔW is W(π′) − W(π) (up to the rounding of the two full sums).
                let full = rls.problem().cost(&moved) - w;
                assert!((c.delta - full).abs() <= 1e-9 * w, "{c:?}: {full}");
                assert_eq!(c.kept, c.delta <= 0.0);
                if c.kept {
                    kept += 1;
                    assert_eq!(rls.order(), moved.as_slice());
                } else {
                    rejected += 1;
                    assert_eq!(rls.order(), before.as_slice());
                }
            }
            assert!(
                kept > 0 && rejected > 0,
                "{op}: {kept} kept, {rejected} rejected"
            );
        }
    }

    #[test]
    fn one_sheep_steps_without_a_move() {
        let p =
            RouteProblem::new(DVec2::ZERO, &[DVec2::new(1.0, 0.0)], DVec2::new(2.0, 0.0)).unwrap();
        let mut rls = Rls::new(p, Operator::Jump, 2, 0);
        let s = rls.step_one().unwrap();
        assert_eq!((s.candidate, s.progress.iteration), (None, 1));
        assert!(rls.step_one().is_some());
        assert_eq!(rls.step_one(), None);
    }
}
