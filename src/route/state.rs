//! The bookkeeping every route solver shares, written once (argmin's `IterState`): the initial and the reported
//! order, the current and the best W, the iteration and acceptance counters, the budget and the trace; and the
//! uniformly random order every search starts from.
//!
//! [`super::Rls`], [`super::LocalSearch`] and [`super::ExactSearch`] each own one [`SearchState`] and update it as
//! they step; [`super::RouteSearch`] reads its [`Progress`], its [`Plan`] and its trace from it, whichever solver
//! runs.

use rand::Rng as _;

use super::cost::{tour_to_order, RouteProblem};
use super::{Plan, Progress, MAX_TRACE_LEN};
use crate::rng::Rng;

/// Fisher–Yates with 32-bit draws (portable across targets): a uniformly random permutation of `items`, in
/// place.
pub(crate) fn shuffle<T>(items: &mut [T], rng: &mut Rng) {
    for i in (1..items.len()).rev() {
        let j = rng.random_range(0..=i as u32) as usize;
        items.swap(i, j);
    }
}

/// A uniformly random order of `n` sheep ([`shuffle`] of `0..n`).
pub(crate) fn random_order(n: usize, rng: &mut Rng) -> Vec<usize> {
    let mut order: Vec<usize> = (0..n).collect();
    shuffle(&mut order, rng);
    order
}

/// Where a route search stands: its orders, costs, counters, budget and trace.
///
/// The *iteration* is the solver's unit of work: one RLS mutation, one two-opt round (the first descent, then
/// each restart), or the one Held–Karp solve. The search is done when `iteration` reaches `budget`.
#[derive(Debug, Clone, PartialEq)]
pub struct SearchState {
    pub(super) initial_order: Vec<usize>,
    pub(super) initial_cost: f64,
    /// The reported order: RLS's current order, two-opt's best, exact's optimum once solved.
    pub(super) order: Vec<usize>,
    pub(super) current_cost: f64,
    pub(super) best_cost: f64,
    pub(super) iteration: u64,
    pub(super) accepted: u64,
    budget: u64,
    recording: bool,
    pub(super) trace: Vec<f64>,
}

impl SearchState {
    /// A search that has not run yet, from `order` of W `cost`, with `budget` iterations.
    pub(super) fn new(order: &[usize], cost: f64, budget: u64) -> Self {
        Self {
            initial_order: order.to_vec(),
            initial_cost: cost,
            order: order.to_vec(),
            current_cost: cost,
            best_cost: cost,
            iteration: 0,
            accepted: 0,
            budget,
            recording: false,
            trace: Vec::new(),
        }
    }

    /// The random order the search started from.
    #[must_use]
    pub fn initial_order(&self) -> &[usize] {
        &self.initial_order
    }

    /// W of the initial order.
    #[must_use]
    pub fn initial_cost(&self) -> f64 {
        self.initial_cost
    }

    /// The order the search reports (0-based sheep indices): RLS's current order, the best for two-opt, the
    /// optimum once exact has solved.
    #[must_use]
    pub fn order(&self) -> &[usize] {
        &self.order
    }

    /// Iterations run so far.
    #[must_use]
    pub fn iteration(&self) -> u64 {
        self.iteration
    }

    /// The whole budget, in iterations: RLS's iterations, two-opt's restarts + 1, exact's 1.
    #[must_use]
    pub fn budget(&self) -> u64 {
        self.budget
    }

    /// Iterations left in the budget.
    #[must_use]
    pub fn remaining(&self) -> u64 {
        self.budget - self.iteration
    }

    /// Whether the budget is spent.
    #[must_use]
    pub fn is_done(&self) -> bool {
        self.iteration >= self.budget
    }

    /// The counters and costs as a [`Progress`].
    #[must_use]
    pub fn progress(&self) -> Progress {
        Progress {
            iteration: self.iteration,
            current_cost: self.current_cost,
            best_cost: self.best_cost,
            accepted: self.accepted,
            done: self.is_done(),
        }
    }

    /// The reported order as a [`Plan`], its W fully recomputed on `problem` (the running W of a search may
    /// differ from it in the last bits).
    #[must_use]
    pub fn plan(&self, problem: &RouteProblem) -> Plan {
        Plan {
            order: self.order.clone(),
            cost: problem.cost(&self.order),
            initial_cost: self.initial_cost,
            initial_order: self.initial_order.clone(),
        }
    }

    /// The recorded W per iteration, once the solver's `record_trace(true)` switched recording on: it starts
    /// with the best W at that moment, so `trace()[t]` is the best W after `t` further iterations, up to
    /// [`MAX_TRACE_LEN`] values (the first ones). Empty when not recording.
    #[must_use]
    pub fn trace(&self) -> &[f64] {
        &self.trace
    }

    /// Starts (clearing any previous trace) or stops recording the best W after every iteration (see
    /// [`SearchState::trace`]). The rest of the budget is reserved at once, so recording allocates nothing while
    /// the search steps.
    pub(super) fn record_trace(&mut self, on: bool) {
        self.recording = on;
        self.trace.clear();
        if on {
            let values = usize::try_from(self.remaining().saturating_add(1)).unwrap_or(usize::MAX);
            self.trace.reserve_exact(values.min(MAX_TRACE_LEN));
            self.trace.push(self.best_cost);
        }
    }

    /// How many more values the trace takes: 0 when not recording.
    pub(super) fn trace_room(&self) -> u64 {
        if self.recording {
            (MAX_TRACE_LEN - self.trace.len()) as u64
        } else {
            0
        }
    }

    /// Appends `w` to the trace if recording and below [`MAX_TRACE_LEN`].
    pub(super) fn record(&mut self, w: f64) {
        if self.trace_room() > 0 {
            self.trace.push(w);
        }
    }

    /// Sets the reported order to that of `tour` (see [`tour_to_order`]).
    pub(super) fn set_order_from_tour(&mut self, tour: &[u32]) {
        tour_to_order(tour, &mut self.order);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::{stream, Stream};

    #[test]
    fn budget_progress_and_trace() {
        let mut s = SearchState::new(&[1, 0, 2], 7.0, 3);
        assert_eq!((s.remaining(), s.is_done()), (3, false));
        s.record_trace(true);
        assert_eq!(s.trace(), &[7.0]);
        assert!(s.trace.capacity() >= 4);
        s.iteration = 3;
        s.record(5.0);
        assert!(s.progress().done);
        assert_eq!(s.trace(), &[7.0, 5.0]);
        s.record_trace(false);
        s.record(4.0);
        assert!(s.trace().is_empty());
        s.set_order_from_tour(&[0, 3, 1, 2, 4]);
        assert_eq!(s.order(), &[2, 0, 1]);
        assert_eq!(s.initial_order(), &[1, 0, 2]);
    }

    #[test]
    fn random_orders_are_permutations() {
        let mut rng = stream(1, Stream::Route);
        for n in 0..20 {
            let mut o = random_order(n, &mut rng);
            o.sort_unstable();
            assert_eq!(o, (0..n).collect::<Vec<_>>());
        }
    }
}
