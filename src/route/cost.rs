//! The guidance cost W(π) of section 3.1 and the O(1) change in W of each RLS mutation.
//!
//! A [`RouteProblem`] numbers its points as *nodes* (`u32`): node 0 is the dog's start x_d\[0\], nodes 1..=N are
//! the sheep (sheep `s`, 0-based, is node `s + 1`) and node N + 1 is the goal x_g. Up to [`MATRIX_MAX_N`] sheep it
//! stores the (N + 2)² Euclidean distances once, in one flat row-major matrix, so that every cost evaluation
//! afterwards is table look-ups and additions; beyond, where the matrix would not fit (20 000 sheep would take
//! 3.2 GB), it computes each distance when asked. Both are `points[a].distance(points[b])`, the operation that
//! fills the matrix (and ‖a − b‖ = ‖b − a‖ bit for bit), so a route is the same with or without the matrix.
//!
//! An *order* π is a permutation of the 0-based sheep indices `0..N`. Its *tour* is the node sequence
//! `[0, π₁ + 1, …, π_N + 1, N + 1]`: the order with the two fixed endpoints as sentinels, which lets every
//! [`Move`] be scored from the few edges it touches without special cases at the ends. [`RouteProblem::tour`]
//! and [`tour_to_order`] convert between the two.

use glam::DVec2;

use crate::error::{Error, Result};
use crate::params::{Params, MAX_COORDINATE, MAX_N};
use crate::sim::Flock;

/// The largest number of sheep N a [`RouteProblem`] accepts: every flock the crate simulates ([`MAX_N`]).
pub const MAX_ROUTE_N: usize = MAX_N;

/// Up to this many sheep a [`RouteProblem`] keeps the distance matrix (2 MB at 500); beyond, distances are
/// computed when asked (bit-identical). The matrix pays only while it is small: at N = 1 000 building it takes
/// longer than 10 000 RLS iterations computing their distances, and it no longer fits the caches
/// (`cargo bench --bench route -- plan_large`).
pub const MATRIX_MAX_N: usize = 500;

/// One instance of the path TSP of section 3.1: start, sheep and goal, with all pairwise distances (stored or
/// computed when asked).
#[derive(Debug, Clone, PartialEq)]
pub struct RouteProblem {
    /// N, the number of sheep.
    n: usize,
    /// The node positions: start, the sheep in input order, goal.
    points: Vec<DVec2>,
    /// The (N + 2)² distances, row-major: `dist[a * (N + 2) + b]`; empty beyond [`MATRIX_MAX_N`] sheep.
    dist: Vec<f64>,
}

/// Checks one node position; `index` names the sheep (`None` for the start and the goal).
fn check_point(field: &'static str, index: Option<usize>, p: DVec2) -> Result<()> {
    if p.is_finite() && p.abs().max_element() <= MAX_COORDINATE {
        return Ok(());
    }
    let at = index.map_or_else(String::new, |i| format!(" (sheep {i})"));
    Err(Error::out_of_range(
        field,
        format!("[{}, {}]{at}", p.x, p.y),
        format!("finite coordinates within ±{MAX_COORDINATE:e}"),
    ))
}

impl RouteProblem {
    /// The instance with the dog at `start`, the given `sheep` and the `goal`, distances precomputed.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] naming `n` if there are no sheep or more than [`MAX_ROUTE_N`]; naming `start`,
    /// `goal` or `sheep` for a coordinate that is not finite or lies outside ±[`MAX_COORDINATE`].
    pub fn new(start: DVec2, sheep: &[DVec2], goal: DVec2) -> Result<Self> {
        Self::with_matrix(start, sheep, goal, sheep.len() <= MATRIX_MAX_N)
    }

    /// As [`RouteProblem::new`], keeping the distance matrix or not as asked (`matrix = false` computes every
    /// distance when asked: the same values, bit for bit, in O(N) memory).
    ///
    /// # Errors
    /// As [`RouteProblem::new`].
    pub fn with_matrix(start: DVec2, sheep: &[DVec2], goal: DVec2, matrix: bool) -> Result<Self> {
        if !(1..=MAX_ROUTE_N).contains(&sheep.len()) {
            return Err(Error::out_of_range(
                "n",
                sheep.len(),
                format!(
                    "an integer in 1..={MAX_ROUTE_N} for the route planner (the proposed method)"
                ),
            ));
        }
        check_point("start", None, start)?;
        check_point("goal", None, goal)?;
        for (i, &p) in sheep.iter().enumerate() {
            check_point("sheep", Some(i), p)?;
        }
        let n = sheep.len();
        let m = n + 2;
        let mut points = Vec::with_capacity(m);
        points.push(start);
        points.extend_from_slice(sheep);
        points.push(goal);
        let mut dist = Vec::new();
        if matrix {
            dist.resize(m * m, 0.0);
            for a in 0..m {
                for b in a + 1..m {
                    let d = points[a].distance(points[b]);
                    dist[a * m + b] = d;
                    dist[b * m + a] = d;
                }
            }
        }
        Ok(Self { n, points, dist })
    }

    /// The instance of a settled flock: the dog at x_d\[0\], the flock's positions, the goal x_g of `params`.
    /// The one way the world, the experiments and the bindings build the route problem of a run.
    ///
    /// # Errors
    /// As [`RouteProblem::new`].
    pub fn for_flock(params: &Params, flock: &Flock) -> Result<Self> {
        Self::new(params.dog_start, &flock.positions, params.goal)
    }

    /// N, the number of sheep.
    #[inline]
    #[must_use]
    pub fn n_sheep(&self) -> usize {
        self.n
    }

    /// N + 2, the number of nodes (start, sheep, goal).
    #[inline]
    #[must_use]
    pub fn n_nodes(&self) -> usize {
        self.n + 2
    }

    /// The goal's node number, N + 1 (the start is node 0).
    #[inline]
    #[must_use]
    pub fn goal_node(&self) -> u32 {
        (self.n + 1) as u32
    }

    /// The position of node `node` (0 = start, 1..=N sheep, N + 1 = goal).
    ///
    /// # Panics
    /// If `node > N + 1`.
    #[must_use]
    pub fn point(&self, node: u32) -> DVec2 {
        self.points[node as usize]
    }

    /// Whether the distances are stored (N ≤ [`MATRIX_MAX_N`], or as asked by [`RouteProblem::with_matrix`]).
    #[must_use]
    pub fn has_matrix(&self) -> bool {
        !self.dist.is_empty()
    }

    /// The node positions: start, the sheep in input order, goal.
    #[must_use]
    pub fn points(&self) -> &[DVec2] {
        &self.points
    }

    /// The distance between nodes `a` and `b`: a table look-up, or `points[a].distance(points[b])` without the
    /// matrix (the same value).
    ///
    /// # Panics
    /// If either node is greater than N + 1.
    #[inline(always)]
    #[must_use]
    pub fn dist(&self, a: u32, b: u32) -> f64 {
        if self.dist.is_empty() {
            self.points[a as usize].distance(self.points[b as usize])
        } else {
            self.dist[a as usize * (self.n + 2) + b as usize]
        }
    }

    /// W(π) for the order `order` (0-based sheep indices):
    /// ‖x_d\[0\] − x_π₁‖ + Σ ‖x_πᵢ − x_πᵢ₊₁‖ + ‖x_π_N − x_g‖.
    ///
    /// `order` is not checked to be a permutation (see [`RouteProblem::check_order`]); any sequence of sheep
    /// indices is costed as the path start → those sheep → goal.
    ///
    /// # Panics
    /// If an index is N or more.
    #[must_use]
    pub fn cost(&self, order: &[usize]) -> f64 {
        let mut prev = 0;
        let mut w = 0.0;
        for &s in order {
            let node = (s + 1) as u32;
            w += self.dist(prev, node);
            prev = node;
        }
        w + self.dist(prev, self.goal_node())
    }

    /// Checks that `order` is a permutation of `0..N`.
    ///
    /// # Errors
    /// [`Error::Input`] naming the wrong length, the out-of-range index or the repeated index.
    pub fn check_order(&self, order: &[usize]) -> Result<()> {
        if order.len() != self.n {
            return Err(Error::Input(format!(
                "the order has {} entries but there are {} sheep",
                order.len(),
                self.n
            )));
        }
        let mut seen = vec![false; self.n];
        for &s in order {
            if s >= self.n {
                return Err(Error::Input(format!(
                    "sheep index {s} in the order is not below {}",
                    self.n
                )));
            }
            if std::mem::replace(&mut seen[s], true) {
                return Err(Error::Input(format!(
                    "sheep index {s} appears twice in the order"
                )));
            }
        }
        Ok(())
    }

    /// The tour `[0, π₁ + 1, …, π_N + 1, N + 1]` of `order`: the node sequence that [`RouteProblem::delta`]
    /// and [`RouteProblem::tour_cost`] work on.
    ///
    /// # Panics
    /// In debug builds, if `order` has the wrong length.
    #[must_use]
    pub fn tour(&self, order: &[usize]) -> Vec<u32> {
        debug_assert_eq!(order.len(), self.n);
        let mut t = Vec::with_capacity(self.n + 2);
        t.push(0);
        t.extend(order.iter().map(|&s| (s + 1) as u32));
        t.push((self.n + 1) as u32);
        t
    }

    /// The length of the node path `tour` (the sum of its consecutive distances).
    ///
    /// # Panics
    /// If a node is greater than N + 1.
    #[must_use]
    pub fn tour_cost(&self, tour: &[u32]) -> f64 {
        tour.windows(2).map(|e| self.dist(e[0], e[1])).sum()
    }

    /// W(π′) − W(π), where π′ is `mv` applied to the order whose tour is `tour`, from the touched edges only.
    ///
    /// The value is `new − old` with `new` and `old` the sums of the (at most three) added and removed edges, so
    /// it is exactly zero when the two sums are equal: a tie in exact arithmetic on the touched edges is a tie.
    ///
    /// # Panics
    /// If a position of `mv` is N or more or `tour` is shorter than N + 2.
    #[inline]
    #[must_use]
    pub fn delta(&self, tour: &[u32], mv: Move) -> f64 {
        match mv {
            Move::Exchange(i, j) => self.exchange_delta(tour, i, j),
            Move::Jump(i, j) => self.jump_delta(tour, i, j),
            Move::Reverse(i, j) => self.reverse_delta(tour, i, j),
        }
    }

    /// The change in W of [`Move::Exchange`]`(i, j)` on `tour` (positions in the order, 0-based).
    #[inline(always)]
    pub(crate) fn exchange_delta(&self, t: &[u32], i: usize, j: usize) -> f64 {
        let (i, j) = if i < j {
            (i + 1, j + 1)
        } else {
            (j + 1, i + 1)
        };
        let (a, b, c, d) = (t[i - 1], t[i], t[j], t[j + 1]);
        if j == i + 1 {
            // … a b c d … → … a c b d …; the edge b–c stays.
            (self.dist(a, c) + self.dist(b, d)) - (self.dist(a, b) + self.dist(c, d))
        } else {
            let (b1, c0) = (t[i + 1], t[j - 1]);
            (self.dist(a, c) + self.dist(c, b1) + self.dist(c0, b) + self.dist(b, d))
                - (self.dist(a, b) + self.dist(b, b1) + self.dist(c0, c) + self.dist(c, d))
        }
    }

    /// The change in W of [`Move::Jump`]`(i, j)` on `tour`.
    #[inline(always)]
    pub(crate) fn jump_delta(&self, t: &[u32], i: usize, j: usize) -> f64 {
        let (i, j) = (i + 1, j + 1);
        let (p, x, q) = (t[i - 1], t[i], t[i + 1]);
        if i < j {
            // … p x q … t[j] r … → … p q … t[j] x r …
            let (y, r) = (t[j], t[j + 1]);
            (self.dist(p, q) + self.dist(y, x) + self.dist(x, r))
                - (self.dist(p, x) + self.dist(x, q) + self.dist(y, r))
        } else {
            // … l t[j] … p x q … → … l x t[j] … p q …
            let (l, y) = (t[j - 1], t[j]);
            (self.dist(l, x) + self.dist(x, y) + self.dist(p, q))
                - (self.dist(l, y) + self.dist(p, x) + self.dist(x, q))
        }
    }

    /// The change in W of [`Move::Reverse`]`(i, j)` on `tour`.
    #[inline(always)]
    pub(crate) fn reverse_delta(&self, t: &[u32], i: usize, j: usize) -> f64 {
        let (i, j) = if i < j {
            (i + 1, j + 1)
        } else {
            (j + 1, i + 1)
        };
        let (a, b, c, d) = (t[i - 1], t[i], t[j], t[j + 1]);
        (self.dist(a, c) + self.dist(b, d)) - (self.dist(a, b) + self.dist(c, d))
    }
}

/// One RLS mutation of an order, by 0-based positions `i ≠ j` in the order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Move {
    /// Swap the elements at positions `i` and `j`.
    Exchange(usize, usize),
    /// Remove the element at position `i` and reinsert it so that it ends at position `j` (the elements in
    /// between shift by one towards `i`).
    Jump(usize, usize),
    /// Reverse the segment of positions `min(i, j)..=max(i, j)`.
    Reverse(usize, usize),
}

impl Move {
    /// Applies the move to `order` in place (`order` may be an order or any slice of the same length).
    ///
    /// # Panics
    /// If a position is out of bounds.
    #[inline]
    pub fn apply<T>(self, order: &mut [T]) {
        match self {
            Move::Exchange(i, j) => order.swap(i, j),
            Move::Jump(i, j) if i < j => order[i..=j].rotate_left(1),
            Move::Jump(i, j) => order[j..=i].rotate_right(1),
            Move::Reverse(i, j) => order[i.min(j)..=i.max(j)].reverse(),
        }
    }

    /// Applies the move to a tour (the order with its two sentinel endpoints).
    ///
    /// # Panics
    /// If a position is out of bounds.
    #[inline]
    pub fn apply_to_tour(self, tour: &mut [u32]) {
        let end = tour.len() - 1;
        self.apply(&mut tour[1..end]);
    }
}

/// Writes the order of `tour` (`[0, π₁ + 1, …, π_N + 1, N + 1]`) into `order` (N entries): the inverse of
/// [`RouteProblem::tour`].
///
/// # Panics
/// In debug builds, if the lengths disagree; if an interior node is 0.
#[inline]
pub fn tour_to_order(tour: &[u32], order: &mut [usize]) {
    debug_assert_eq!(tour.len(), order.len() + 2);
    for (o, &node) in order.iter_mut().zip(&tour[1..]) {
        *o = node as usize - 1;
    }
}

/// A random test instance: N sheep uniform on \[−80, 80\]², the dog at (−30, 50), the goal at the origin.
#[cfg(test)]
pub(crate) fn random_instance(n: usize, seed: u64) -> RouteProblem {
    use crate::rng::{stream, Stream};
    use rand::Rng as _;
    let mut rng = stream(seed, Stream::Placement);
    let sheep: Vec<DVec2> = (0..n)
        .map(|_| DVec2::new(rng.random_range(-80.0..80.0), rng.random_range(-80.0..80.0)))
        .collect();
    RouteProblem::new(DVec2::new(-30.0, 50.0), &sheep, DVec2::ZERO).unwrap()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square() -> RouteProblem {
        // Start (0,0), sheep at (0,1) (1,1) (1,0), goal (2,0).
        RouteProblem::new(
            DVec2::ZERO,
            &[
                DVec2::new(0.0, 1.0),
                DVec2::new(1.0, 1.0),
                DVec2::new(1.0, 0.0),
            ],
            DVec2::new(2.0, 0.0),
        )
        .unwrap()
    }

    #[test]
    fn hand_made_costs() {
        let p = square();
        assert_eq!(p.cost(&[0, 1, 2]), 4.0);
        let diag = 2f64.sqrt();
        assert!((p.cost(&[2, 1, 0]) - (1.0 + 1.0 + 1.0 + 5f64.sqrt())).abs() < 1e-12);
        assert!((p.cost(&[1, 0, 2]) - (diag + 1.0 + diag + 1.0)).abs() < 1e-12);
        assert_eq!(p.tour_cost(&p.tour(&[0, 1, 2])), 4.0);
        let mut back = [9; 3];
        tour_to_order(&p.tour(&[2, 0, 1]), &mut back);
        assert_eq!(back, [2, 0, 1]);
        // One sheep: start → sheep → goal.
        let one =
            RouteProblem::new(DVec2::ZERO, &[DVec2::new(3.0, 4.0)], DVec2::new(3.0, 0.0)).unwrap();
        assert_eq!(one.cost(&[0]), 9.0);
    }

    #[test]
    fn matrix_is_symmetric_with_zero_diagonal() {
        let p = square();
        for a in 0..p.n_nodes() as u32 {
            assert_eq!(p.dist(a, a), 0.0);
            for b in 0..p.n_nodes() as u32 {
                assert_eq!(p.dist(a, b).to_bits(), p.dist(b, a).to_bits());
            }
        }
    }

    #[test]
    fn distances_on_the_fly_equal_the_matrix_bitwise() {
        let stored = random_instance(60, 4);
        assert!(stored.has_matrix());
        let sheep = &stored.points()[1..=60];
        let fly =
            RouteProblem::with_matrix(DVec2::new(-30.0, 50.0), sheep, DVec2::ZERO, false).unwrap();
        assert!(!fly.has_matrix());
        for a in 0..62 {
            for b in 0..62 {
                assert_eq!(stored.dist(a, b).to_bits(), fly.dist(a, b).to_bits());
            }
        }
        let big = RouteProblem::new(
            DVec2::ZERO,
            &vec![DVec2::ONE; MATRIX_MAX_N + 1],
            DVec2::ZERO,
        )
        .unwrap();
        assert!(!big.has_matrix(), "no matrix beyond MATRIX_MAX_N");
    }

    #[test]
    fn every_move_delta_matches_recomputation() {
        let p = RouteProblem::new(
            DVec2::new(-30.0, 50.0),
            &(0..7)
                .map(|k| DVec2::new((k * 37 % 11) as f64, (k * 53 % 13) as f64 * 1.5))
                .collect::<Vec<_>>(),
            DVec2::ZERO,
        )
        .unwrap();
        let order = [3, 0, 6, 2, 5, 1, 4];
        let tour = p.tour(&order);
        let w = p.cost(&order);
        for i in 0..7 {
            for j in 0..7 {
                if i == j {
                    continue;
                }
                for mv in [Move::Exchange(i, j), Move::Jump(i, j), Move::Reverse(i, j)] {
                    let mut o = order;
                    mv.apply(&mut o);
                    let mut t = tour.clone();
                    mv.apply_to_tour(&mut t);
                    assert_eq!(t, p.tour(&o));
                    let d = p.delta(&tour, mv);
                    assert!(
                        (w + d - p.cost(&o)).abs() < 1e-9,
                        "{mv:?}: {} vs {}",
                        w + d,
                        p.cost(&o)
                    );
                }
            }
        }
    }

    #[test]
    fn move_semantics() {
        let mut o = [0, 1, 2, 3, 4];
        Move::Jump(1, 3).apply(&mut o);
        assert_eq!(o, [0, 2, 3, 1, 4]);
        let mut o = [0, 1, 2, 3, 4];
        Move::Jump(3, 0).apply(&mut o);
        assert_eq!(o, [3, 0, 1, 2, 4]);
        let mut o = [0, 1, 2, 3, 4];
        Move::Reverse(4, 1).apply(&mut o);
        assert_eq!(o, [0, 4, 3, 2, 1]);
        let mut o = [0, 1, 2, 3, 4];
        Move::Exchange(4, 1).apply(&mut o);
        assert_eq!(o, [0, 4, 2, 3, 1]);
    }

    #[test]
    fn bad_input_is_an_error() {
        assert!(RouteProblem::new(DVec2::ZERO, &[], DVec2::ZERO).is_err());
        assert!(RouteProblem::new(DVec2::new(f64::NAN, 0.0), &[DVec2::ZERO], DVec2::ZERO).is_err());
        assert!(
            RouteProblem::new(DVec2::ZERO, &[DVec2::ZERO], DVec2::new(0.0, f64::INFINITY)).is_err()
        );
        let e = RouteProblem::new(
            DVec2::ZERO,
            &[DVec2::ZERO, DVec2::new(2e9, 0.0)],
            DVec2::ZERO,
        )
        .unwrap_err();
        assert_eq!(e.field(), Some("sheep"));
        assert!(e.to_string().contains("(sheep 1)"), "{e}");
        let e = RouteProblem::new(DVec2::ZERO, &[], DVec2::ZERO).unwrap_err();
        assert_eq!(e.field(), Some("n"));
        let e = RouteProblem::new(
            DVec2::ZERO,
            &vec![DVec2::ZERO; MAX_ROUTE_N + 1],
            DVec2::ZERO,
        )
        .unwrap_err();
        assert_eq!(e.field(), Some("n"));
        assert_eq!(
            e.to_string(),
            "invalid n = 20001: must be an integer in 1..=20000 for the route planner (the proposed method)"
        );
        let p = square();
        assert!(p.check_order(&[0, 1, 2]).is_ok());
        assert!(p.check_order(&[0, 1]).is_err());
        assert!(p.check_order(&[0, 1, 1]).is_err());
        assert!(p.check_order(&[0, 1, 3]).is_err());
    }
}
