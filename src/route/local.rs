//! A strong heuristic: 2-opt plus Or-opt to a local optimum, then iterated local search.
//!
//! [`improve`] runs first-improvement 2-opt and Or-opt (segments of 1–3 sheep, moved in either orientation)
//! on the path with fixed endpoints until neither finds an improving move. Candidate moves come from each
//! node's nearest neighbours (the 10 nearest, or all nodes when there are fewer) and a queue of "dirty" nodes
//! (don't-look bits), so a local optimum after a small change costs only a few microseconds. The lists are
//! ordered by (distance, index); beyond 1 024 nodes they come from a uniform grid of about two nodes a cell,
//! searched ring by ring until nothing outside can be nearer, which gives the same lists as scanning every node
//! (tested), in O(N) instead of O(N²).
//!
//! [`LocalSearch`] is the steppable solver behind [`Solver::TwoOpt`](super::Solver::TwoOpt), an iterated local
//! search. Round 0 is [`improve`] from the initial order. Each further round ("restart") either
//! * kicks the walk's current order with a random double bridge (the segments B and C of A B C D are swapped,
//!   A C B D, with the start in A and the goal in D; three distinct uniform cuts), re-optimises from the six
//!   nodes at the new junctions, and keeps the result when it is no longer than the current order; or,
//! * after [`stagnation_limit`] (max(100, 2N)) rounds without a strict improvement, restarts the walk from a
//!   fresh uniformly random order, descended with [`improve`].
//!
//! The best order over all rounds is the result. Kicks and fresh orders draw from
//! `rng::stream(seed, Stream::Restarts)`. On 200 settled N = 50 placements at ρ = 0.001, 1000 restarts reach
//! the reference W (the best of 8 runs of 5000, proven optimal by branch and bound on 190 of them) on 198,
//! and 2000 restarts (the default, about 3–5 ms) on all 200.

use std::collections::VecDeque;

use rand::Rng as _;

use super::cost::{tour_to_order, RouteProblem};
use super::state::{shuffle, SearchState};
use super::Progress;
use crate::error::Result;
use crate::rng::Rng;

/// How many nearest neighbours each node considers.
const NEIGHBOURS: usize = 10;

/// The 2-opt + Or-opt engine: neighbour lists, node positions and the queue of nodes to examine.
#[derive(Debug, Clone)]
struct Opt {
    m: usize,
    k: usize,
    neigh: Vec<u32>,
    pos: Vec<u32>,
    queue: VecDeque<u32>,
    queued: Vec<bool>,
    eps: f64,
}

/// Above this many nodes the neighbour lists come from a uniform grid instead of a scan of every node.
const SCAN_MAX_NODES: usize = 1024;

/// The `k` nearest other nodes of `a` by (distance, index) among `candidates` (which must contain them), in
/// that order, replacing `candidates`.
fn k_nearest(p: &RouteProblem, a: u32, k: usize, candidates: &mut Vec<u32>) {
    let key = |&b: &u32| (p.dist(a, b), b);
    let cmp = |x: &u32, y: &u32| key(x).partial_cmp(&key(y)).expect("finite distances");
    if candidates.len() > k {
        candidates.select_nth_unstable_by(k, cmp);
        candidates.truncate(k);
    }
    candidates.sort_unstable_by(cmp);
}

/// Every node's `k` nearest other nodes, ordered by (distance, index), as one flat list (`k` per node).
///
/// Up to `scan_max` nodes each node scans all others (O(N²)); beyond, the nodes are binned into a uniform grid of
/// about two per cell, and each node examines rings of cells around its own until its k-th nearest is closer
/// than anything outside the rings can be. The candidates then hold every node that can be among the k nearest,
/// and the same selection by (distance, index) gives the same lists, in the same order, as the scan.
fn neighbour_lists(p: &RouteProblem, k: usize, scan_max: usize) -> Vec<u32> {
    let m = p.n_nodes();
    let mut neigh = Vec::with_capacity(m * k);
    let mut candidates: Vec<u32> = Vec::with_capacity(m);
    if m <= scan_max {
        for a in 0..m as u32 {
            candidates.clear();
            candidates.extend((0..m as u32).filter(|&b| b != a));
            k_nearest(p, a, k, &mut candidates);
            neigh.extend_from_slice(&candidates);
        }
        return neigh;
    }
    let points = p.points();
    let (lo, hi) = points.iter().fold((points[0], points[0]), |(lo, hi), &q| {
        (lo.min(q), hi.max(q))
    });
    let side = (m as f64 / 2.0).sqrt().ceil().max(1.0) as usize;
    let extent = (hi - lo).max_element();
    let cell = if extent > 0.0 {
        extent / side as f64
    } else {
        1.0
    };
    let cell_of = |q: glam::DVec2| {
        let c = ((q - lo) / cell).floor();
        let clamp = |v: f64| (v.max(0.0) as usize).min(side - 1);
        (clamp(c.x), clamp(c.y))
    };
    // Counting sort of the nodes into the side × side cells.
    let mut start = vec![0u32; side * side + 1];
    let cells: Vec<usize> = points
        .iter()
        .map(|&q| {
            let (cx, cy) = cell_of(q);
            cy * side + cx
        })
        .collect();
    for &c in &cells {
        start[c + 1] += 1;
    }
    for c in 1..start.len() {
        start[c] += start[c - 1];
    }
    let mut fill = start.clone();
    let mut entries = vec![0u32; m];
    for (node, &c) in cells.iter().enumerate() {
        entries[fill[c] as usize] = node as u32;
        fill[c] += 1;
    }
    let mut best: Vec<u32> = Vec::with_capacity(m);
    for a in 0..m as u32 {
        let (ax, ay) = cell_of(points[a as usize]);
        candidates.clear();
        for r in 0..=side {
            // The cells at Chebyshev distance exactly r from (ax, ay), inside the grid.
            let (x0, x1) = (ax.saturating_sub(r), (ax + r).min(side - 1));
            let (y0, y1) = (ay.saturating_sub(r), (ay + r).min(side - 1));
            for cy in y0..=y1 {
                let edge_row = cy + r == ay || cy == ay + r;
                for cx in x0..=x1 {
                    if edge_row || cx + r == ax || cx == ax + r {
                        let c = cy * side + cx;
                        let bucket = &entries[start[c] as usize..start[c + 1] as usize];
                        candidates.extend(bucket.iter().copied().filter(|&b| b != a));
                    }
                }
            }
            let covered = x0 == 0 && y0 == 0 && x1 == side - 1 && y1 == side - 1;
            if covered {
                break;
            }
            if candidates.len() >= k {
                // Every node outside the rings is at least r cells away along one axis, so farther than
                // (r − ½) cells (half a cell of margin for the rounding of the binning).
                best.clear();
                best.extend_from_slice(&candidates);
                k_nearest(p, a, k, &mut best);
                if p.dist(a, best[k - 1]) < (r as f64 - 0.5) * cell {
                    break;
                }
            }
        }
        k_nearest(p, a, k, &mut candidates);
        neigh.extend_from_slice(&candidates);
    }
    neigh
}

impl Opt {
    fn new(p: &RouteProblem) -> Self {
        let m = p.n_nodes();
        let k = NEIGHBOURS.min(m - 1);
        let neigh = neighbour_lists(p, k, SCAN_MAX_NODES);
        let max_d = neigh
            .chunks(k.max(1))
            .enumerate()
            .flat_map(|(a, list)| list.iter().map(move |&b| p.dist(a as u32, b)))
            .fold(0.0f64, f64::max);
        // The largest nearest-neighbour distance sets the scale; improvements below 1e-12 of it are noise.
        let eps = max_d * 1e-12;
        Self {
            m,
            k,
            neigh,
            pos: vec![0; m],
            queue: VecDeque::with_capacity(m),
            queued: vec![false; m],
            eps,
        }
    }

    fn load(&mut self, t: &[u32]) {
        for (i, &node) in t.iter().enumerate() {
            self.pos[node as usize] = i as u32;
        }
    }

    fn push(&mut self, node: u32) {
        if !std::mem::replace(&mut self.queued[node as usize], true) {
            self.queue.push_back(node);
        }
    }

    /// Runs to a local optimum from the nodes already queued; returns the total change in W.
    fn run(&mut self, p: &RouteProblem, t: &mut [u32]) -> f64 {
        let mut gain = 0.0;
        while let Some(a) = self.queue.pop_front() {
            self.queued[a as usize] = false;
            if let Some(d) = self.two_opt(p, t, a).or_else(|| self.or_opt(p, t, a)) {
                gain += d;
            }
        }
        gain
    }

    fn reverse(&mut self, t: &mut [u32], i: usize, j: usize) {
        t[i..=j].reverse();
        for (q, &node) in t.iter().enumerate().take(j + 1).skip(i) {
            self.pos[node as usize] = q as u32;
        }
    }

    fn neighbours(&self, a: u32) -> std::ops::Range<usize> {
        let s = a as usize * self.k;
        s..s + self.k
    }

    /// The first improving 2-opt move with a new edge from `a` to a near neighbour, applied.
    fn two_opt(&mut self, p: &RouteProblem, t: &mut [u32], a: u32) -> Option<f64> {
        let last = self.m - 1;
        let pa = self.pos[a as usize] as usize;
        // Successor side: edges (a, b = succ a) and (c, succ c) become (a, c) and (b, succ c).
        if pa < last {
            let b = t[pa + 1];
            let dab = p.dist(a, b);
            for x in self.neighbours(a) {
                let c = self.neigh[x];
                let dac = p.dist(a, c);
                if dac >= dab - self.eps {
                    break;
                }
                let pc = self.pos[c as usize] as usize;
                if pc == last || c == b {
                    continue;
                }
                let e = t[pc + 1];
                if e == a {
                    continue;
                }
                let delta = (dac + p.dist(b, e)) - (dab + p.dist(c, e));
                if delta < -self.eps {
                    if pa < pc {
                        self.reverse(t, pa + 1, pc);
                    } else {
                        self.reverse(t, pc + 1, pa);
                    }
                    for node in [a, b, c, e] {
                        self.push(node);
                    }
                    return Some(delta);
                }
            }
        }
        // Predecessor side: edges (b = pred a, a) and (pred c, c) become (c, a) and (pred c, b).
        if pa > 0 {
            let b = t[pa - 1];
            let dab = p.dist(a, b);
            for x in self.neighbours(a) {
                let c = self.neigh[x];
                let dac = p.dist(a, c);
                if dac >= dab - self.eps {
                    break;
                }
                let pc = self.pos[c as usize] as usize;
                if pc == 0 || c == b {
                    continue;
                }
                let e = t[pc - 1];
                if e == a {
                    continue;
                }
                let delta = (dac + p.dist(b, e)) - (dab + p.dist(c, e));
                if delta < -self.eps {
                    if pa < pc {
                        self.reverse(t, pa, pc - 1);
                    } else {
                        self.reverse(t, pc, pa - 1);
                    }
                    for node in [a, b, c, e] {
                        self.push(node);
                    }
                    return Some(delta);
                }
            }
        }
        None
    }

    /// The first improving Or-opt move of a segment of 1–3 sheep with `a` at one end, applied.
    fn or_opt(&mut self, p: &RouteProblem, t: &mut [u32], a: u32) -> Option<f64> {
        let last = self.m - 1;
        let pa = self.pos[a as usize] as usize;
        if pa == 0 || pa == last {
            return None;
        }
        for len in 1..=3usize {
            for side in 0..if len == 1 { 1 } else { 2 } {
                let (i, j) = if side == 0 {
                    (pa, pa + len - 1)
                } else {
                    if pa < len {
                        continue;
                    }
                    (pa + 1 - len, pa)
                };
                if i < 1 || j > last - 1 {
                    continue;
                }
                let (s1, s2, prev, next) = (t[i], t[j], t[i - 1], t[j + 1]);
                let removal = (p.dist(prev, s1) + p.dist(s2, next)) - p.dist(prev, next);
                if removal <= self.eps {
                    continue;
                }
                let ends = [s1, s2];
                for &end in &ends[..if len == 1 { 1 } else { 2 }] {
                    let other = if end == s1 { s2 } else { s1 };
                    for x in self.neighbours(end) {
                        let c = self.neigh[x];
                        let dec = p.dist(end, c);
                        if dec >= removal - self.eps {
                            break;
                        }
                        let pc = self.pos[c as usize] as usize;
                        if (i..=j).contains(&pc) {
                            continue;
                        }
                        // Between c and its successor, `end` next to c.
                        if pc < last && c != prev {
                            let c2 = t[pc + 1];
                            let delta = (dec + p.dist(other, c2) - p.dist(c, c2)) - removal;
                            if delta < -self.eps {
                                self.move_segment(t, i, j, pc, end != s1);
                                for node in [prev, next, s1, s2, c, c2] {
                                    self.push(node);
                                }
                                return Some(delta);
                            }
                        }
                        // Between c's predecessor and c, `end` next to c.
                        if pc > 0 && c != next {
                            let c0 = t[pc - 1];
                            let delta = (dec + p.dist(other, c0) - p.dist(c0, c)) - removal;
                            if delta < -self.eps {
                                self.move_segment(t, i, j, pc - 1, end == s1);
                                for node in [prev, next, s1, s2, c0, c] {
                                    self.push(node);
                                }
                                return Some(delta);
                            }
                        }
                    }
                }
            }
        }
        None
    }

    /// Moves t\[i..=j\] to just after the node now at position `q` (q ∉ i−1..=j), reversed if asked.
    fn move_segment(&mut self, t: &mut [u32], i: usize, j: usize, q: usize, reversed: bool) {
        let len = j - i + 1;
        let (lo, hi, seg) = if q > j {
            t[i..=q].rotate_left(len);
            (i, q, q + 1 - len)
        } else {
            t[q + 1..=j].rotate_right(len);
            (q + 1, j, q + 1)
        };
        if reversed {
            t[seg..seg + len].reverse();
        }
        for (r, &node) in t.iter().enumerate().take(hi + 1).skip(lo) {
            self.pos[node as usize] = r as u32;
        }
    }

    /// A local optimum from the tour `t` with every node queued (in tour order); returns the change in W.
    fn optimise(&mut self, p: &RouteProblem, t: &mut [u32]) -> f64 {
        self.load(t);
        for &node in t.iter() {
            self.push(node);
        }
        self.run(p, t)
    }
}

/// Runs 2-opt + Or-opt from `order` (0-based sheep indices) to a local optimum, in place; returns its W.
///
/// # Errors
/// [`crate::Error::Input`] if `order` is not a permutation of the sheep.
pub fn improve(problem: &RouteProblem, order: &mut [usize]) -> Result<f64> {
    problem.check_order(order)?;
    let mut t = problem.tour(order);
    Opt::new(problem).optimise(problem, &mut t);
    tour_to_order(&t, order);
    Ok(problem.cost(order))
}

/// The double-bridge kick on a path: three distinct cuts 1 ≤ p₁ < p₂ < p₃ ≤ N + 1 turn A B C D into A C B D.
/// Returns the positions of the first node of C, B and D in the new tour (the junctions to re-examine).
fn double_bridge(t: &mut [u32], rng: &mut Rng) -> [usize; 3] {
    let top = (t.len() - 1) as u32; // cuts in 1..=N+1
    let mut c = [0u32; 3];
    loop {
        for x in &mut c {
            *x = rng.random_range(1..=top);
        }
        c.sort_unstable();
        if c[0] < c[1] && c[1] < c[2] {
            break;
        }
    }
    let [p1, p2, p3] = c.map(|x| x as usize);
    t[p1..p3].rotate_left(p2 - p1);
    [p1, p1 + (p3 - p2), p3]
}

/// Rounds without an improvement after which [`LocalSearch`] restarts from a fresh random order.
#[must_use]
pub fn stagnation_limit(n_sheep: usize) -> u64 {
    MIN_STAGNATION_ROUNDS.max(2 * n_sheep as u64)
}

/// The smallest [`stagnation_limit`].
const MIN_STAGNATION_ROUNDS: u64 = 100;

/// Iterated 2-opt + Or-opt with restarts on stagnation, steppable: one round per iteration (see the module
/// docs).
#[derive(Debug, Clone)]
pub struct LocalSearch {
    problem: RouteProblem,
    opt: Opt,
    rng: Rng,
    /// The walk's current tour (its W is `state.current_cost`).
    tour: Vec<u32>,
    /// Scratch for the kicked tour.
    candidate: Vec<u32>,
    /// The best tour found (its W is `state.best_cost`, its order `state.order`).
    best: Vec<u32>,
    since_improvement: u64,
    state: SearchState,
}

impl LocalSearch {
    /// The search from `order`, with `restarts` further rounds after the first descent, drawing its kicks and
    /// fresh orders from `rng`.
    ///
    /// # Errors
    /// [`crate::Error::Input`] if `order` is not a permutation of the sheep.
    pub fn new(problem: RouteProblem, order: &[usize], restarts: u32, rng: Rng) -> Result<Self> {
        problem.check_order(order)?;
        let tour = problem.tour(order);
        let state = SearchState::new(order, problem.cost(order), u64::from(restarts) + 1);
        Ok(Self {
            opt: Opt::new(&problem),
            rng,
            candidate: tour.clone(),
            best: tour.clone(),
            tour,
            since_improvement: 0,
            state,
            problem,
        })
    }

    /// Runs up to `k` more rounds (never past the budget of restarts + 1) and reports where it stands.
    pub fn step(&mut self, k: u64) -> Progress {
        let todo = k.min(self.state.remaining());
        for _ in 0..todo {
            self.round();
            self.state.record(self.state.best_cost);
        }
        if todo > 0 {
            self.state.set_order_from_tour(&self.best);
        }
        self.state.progress()
    }

    fn round(&mut self) {
        let p = &self.problem;
        let n = p.n_sheep();
        let st = &mut self.state;
        if st.iteration == 0 {
            self.opt.optimise(p, &mut self.tour);
            st.current_cost = p.tour_cost(&self.tour);
            st.accepted += 1;
        } else if n >= 2 && self.since_improvement >= stagnation_limit(n) {
            // Restart the walk from a fresh uniformly random order.
            shuffle(&mut self.tour[1..=n], &mut self.rng);
            self.opt.optimise(p, &mut self.tour);
            st.current_cost = p.tour_cost(&self.tour);
            self.since_improvement = 0;
            st.accepted += 1;
        } else if n >= 2 {
            self.candidate.copy_from_slice(&self.tour);
            let cuts = double_bridge(&mut self.candidate, &mut self.rng);
            self.opt.load(&self.candidate);
            for c in cuts {
                self.opt.push(self.candidate[c - 1]);
                self.opt.push(self.candidate[c]);
            }
            self.opt.run(p, &mut self.candidate);
            let w = p.tour_cost(&self.candidate);
            self.since_improvement = if w < st.current_cost {
                0
            } else {
                self.since_improvement + 1
            };
            if w <= st.current_cost {
                std::mem::swap(&mut self.tour, &mut self.candidate);
                st.current_cost = w;
                st.accepted += 1;
            }
        }
        if st.current_cost < st.best_cost || st.iteration == 0 {
            self.best.copy_from_slice(&self.tour);
            st.best_cost = st.current_cost;
        }
        st.iteration += 1;
    }

    /// Where the search stands: `current_cost` is the walk's W, `best_cost` the best W found.
    #[must_use]
    pub fn progress(&self) -> Progress {
        self.state.progress()
    }

    /// The orders (the reported one is the best found), costs, counters and trace.
    #[must_use]
    pub fn state(&self) -> &SearchState {
        &self.state
    }

    /// Starts (clearing any previous trace) or stops recording the best W after every round (see
    /// [`SearchState::trace`]; the trace is reserved up front).
    pub fn record_trace(&mut self, on: bool) {
        self.state.record_trace(on);
    }

    /// The best order found.
    #[must_use]
    pub fn order(&self) -> &[usize] {
        self.state.order()
    }

    /// W of the best order found.
    #[must_use]
    pub fn cost(&self) -> f64 {
        self.state.best_cost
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
    use crate::rng::{stream, Stream};
    use crate::route::cost::Move;

    fn instance(n: usize, seed: u64) -> RouteProblem {
        crate::route::cost::random_instance(n, seed)
    }

    #[test]
    fn improve_reaches_a_two_opt_local_optimum_on_small_instances() {
        // With N + 2 ≤ 11 nodes the neighbour lists are complete, and the gain criterion is exact for 2-opt,
        // so no 2-opt move (= Reverse) may improve. (Or-opt's neighbour pruning is a heuristic.)
        for seed in 0..20 {
            let p = instance(9, seed);
            let mut order: Vec<usize> = (0..9).collect();
            let w = improve(&p, &mut order).unwrap();
            assert!((w - p.cost(&order)).abs() < 1e-9);
            let t = p.tour(&order);
            for i in 0..9 {
                for j in 0..9 {
                    if i != j {
                        let mv = Move::Reverse(i, j);
                        assert!(
                            p.delta(&t, mv) > -1e-9,
                            "seed {seed}: {mv:?} improves by {}",
                            p.delta(&t, mv)
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn grid_neighbour_lists_equal_the_scan() {
        // Spread, clustered and tied (duplicate points, equal distances on a lattice) instances.
        let lattice: Vec<glam::DVec2> = (0..300)
            .map(|i| glam::DVec2::new((i % 17) as f64, (i / 17) as f64))
            .collect();
        let mut dup = lattice.clone();
        dup.extend_from_slice(&lattice[..40]);
        let instances = [
            instance(500, 1),
            instance(40, 2),
            RouteProblem::new(glam::DVec2::new(-30.0, 50.0), &lattice, glam::DVec2::ZERO).unwrap(),
            RouteProblem::new(glam::DVec2::new(-3e3, 5e3), &dup, glam::DVec2::ZERO).unwrap(),
            RouteProblem::new(
                glam::DVec2::ZERO,
                &[glam::DVec2::ONE; 30],
                glam::DVec2::ZERO,
            )
            .unwrap(),
        ];
        for p in &instances {
            let k = NEIGHBOURS.min(p.n_nodes() - 1);
            assert_eq!(
                neighbour_lists(p, k, 0),
                neighbour_lists(p, k, usize::MAX),
                "{} nodes",
                p.n_nodes()
            );
        }
    }

    #[test]
    fn the_same_tours_with_and_without_the_matrix() {
        use crate::route::{plan, Operator, Solver};
        let stored = instance(80, 6);
        let fly = RouteProblem::with_matrix(
            stored.point(0),
            &stored.points()[1..=80],
            stored.point(81),
            false,
        )
        .unwrap();
        for solver in [
            Solver::TwoOpt { restarts: 200 },
            Solver::paper(Operator::Reverse),
            Solver::paper(Operator::Jump),
            Solver::paper(Operator::Exchange),
        ] {
            let (a, b) = (
                plan(&stored, &solver, 3).unwrap(),
                plan(&fly, &solver, 3).unwrap(),
            );
            assert_eq!(a, b, "{solver:?}");
            assert_eq!(a.cost.to_bits(), b.cost.to_bits());
        }
    }

    #[test]
    fn double_bridge_is_a_permutation_keeping_the_ends() {
        let mut rng = stream(1, Stream::Restarts);
        for n in 2..8 {
            for _ in 0..50 {
                let mut t: Vec<u32> = (0..n + 2).collect();
                double_bridge(&mut t, &mut rng);
                assert_eq!(t[0], 0);
                assert_eq!(t[n as usize + 1], n + 1);
                let mut s = t.clone();
                s.sort_unstable();
                assert_eq!(s, (0..n + 2).collect::<Vec<_>>());
            }
        }
    }

    #[test]
    fn rounds_never_increase_the_cost() {
        let p = instance(40, 4);
        let order: Vec<usize> = (0..40).collect();
        let mut ls = LocalSearch::new(p, &order, 100, stream(4, Stream::Restarts)).unwrap();
        ls.record_trace(true);
        let pr = ls.step(1000);
        assert!(pr.done);
        assert_eq!(pr.iteration, 101);
        assert_eq!(ls.state().trace().len(), 102);
        assert!(ls.state().trace().windows(2).all(|w| w[1] <= w[0]));
        assert!((ls.problem().cost(ls.order()) - ls.cost()).abs() < 1e-9);
        ls.problem().check_order(ls.order()).unwrap();
    }
}
