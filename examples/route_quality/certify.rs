//! A certificate of optimality for a route: branch and bound on the path TSP of [`RouteProblem`], with
//! Held–Karp 1-tree lower bounds.
//!
//! The route-quality study (`examples/route_quality/main.rs`) uses it to prove that its N = 50
//! references (the best of several two-opt runs) are optimal; `tests/route.rs` checks it against Held–Karp.
//!
//! # The method
//! The path start → π₁ → … → π_N → goal is the Hamiltonian cycle through the N + 2 nodes that contains the
//! edge goal–start, fixed at zero cost. A lower bound of a node of the search is the Held–Karp bound: the
//! minimum 1-tree (a spanning tree of nodes 1… plus node 0's two cheapest edges) under node penalties π,
//! raised by subgradient ascent on π (Lagrangian relaxation of the degree-2 constraints). The search branches
//! on the edges of the node of highest degree in the 1-tree (ternary branching after Volgenant & Jonker:
//! exclude e₁; include e₁, exclude e₂; include both), propagates "two included edges at a node exclude the
//! rest", refuses included cycles short of a tour, and excludes free edges whose reduced cost alone lifts the
//! bound to the upper bound. A node is closed when its bound reaches the upper bound (within 1e-9 relative) or
//! its 1-tree is a tour (a new, shorter upper bound).
//!
//! The search is exact but not fast: [`optimum`] gives up after a node limit, and the study reports the
//! instances it could not certify.

use sheepdog::route::RouteProblem;

/// The discount of an included edge, so that the minimum 1-tree always takes it (the bound adds it back).
const BIG: f64 = 1e7;

/// The state of the search.
struct Bnb {
    /// Nodes: start (0), the sheep, goal (m − 1).
    m: usize,
    /// The m × m costs, the goal–start edge at zero.
    c: Vec<f64>,
    /// Per edge (both directions): 1 included, −1 excluded, 0 free.
    fix: Vec<i8>,
    /// The best path length known (the upper bound).
    ub: f64,
    /// The closing tolerance, 1e-9 × the first upper bound.
    tol: f64,
    /// Search nodes visited, and the limit.
    nodes: usize,
    limit: usize,
    /// The bound at the root, before any branching.
    root_bound: f64,
}

/// A 1-tree and its bound.
struct Tree {
    /// The Lagrangian bound: its weight under the penalties, minus twice their sum.
    value: f64,
    deg: Vec<u32>,
    edges: Vec<(usize, usize)>,
    /// Whether it respects the fixings (every included edge in the tree, no excluded edge needed).
    feasible: bool,
}

/// What [`optimum`] found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Certificate {
    /// The optimal W: the upper bound given if no path is shorter by more than 1e-9 relative, or the shorter
    /// path found; `None` if the search stopped at its node limit.
    pub optimum: Option<f64>,
    /// The branch-and-bound nodes visited.
    pub nodes: usize,
    /// The Held–Karp bound at the root (a lower bound of the optimum).
    pub root_bound: f64,
}

impl Bnb {
    /// The weight of edge (i, j) under the penalties: excluded ∞, included discounted by [`BIG`].
    fn w(&self, pi: &[f64], i: usize, j: usize) -> f64 {
        match self.fix[i * self.m + j] {
            1 => self.c[i * self.m + j] + pi[i] + pi[j] - BIG,
            -1 => f64::INFINITY,
            _ => self.c[i * self.m + j] + pi[i] + pi[j],
        }
    }

    /// The minimum 1-tree (node 0 special) under the penalties `pi` and the fixings.
    fn one_tree(&self, pi: &[f64]) -> Tree {
        let m = self.m;
        let mut deg = vec![0u32; m];
        let mut edges = Vec::with_capacity(m);
        let mut in_tree = vec![false; m];
        let mut best = vec![f64::INFINITY; m];
        let mut parent = vec![usize::MAX; m];
        let mut value = 0.0;
        let mut forced = 0;
        in_tree[1] = true;
        for j in 2..m {
            best[j] = self.w(pi, 1, j);
            parent[j] = 1;
        }
        for _ in 2..m {
            let mut v = usize::MAX;
            for j in 2..m {
                if !in_tree[j] && (v == usize::MAX || best[j] < best[v]) {
                    v = j;
                }
            }
            if !best[v].is_finite() {
                return Tree {
                    value,
                    deg,
                    edges,
                    feasible: false,
                };
            }
            in_tree[v] = true;
            value += best[v];
            forced += usize::from(self.fix[v * m + parent[v]] == 1);
            edges.push((parent[v], v));
            deg[v] += 1;
            deg[parent[v]] += 1;
            for j in 2..m {
                if !in_tree[j] {
                    let x = self.w(pi, v, j);
                    if x < best[j] {
                        best[j] = x;
                        parent[j] = v;
                    }
                }
            }
        }
        // Node 0's two cheapest edges.
        let mut two = [(f64::INFINITY, 0usize); 2];
        for j in 1..m {
            let x = self.w(pi, 0, j);
            if x < two[0].0 {
                two[1] = two[0];
                two[0] = (x, j);
            } else if x < two[1].0 {
                two[1] = (x, j);
            }
        }
        for (x, j) in two {
            if !x.is_finite() {
                return Tree {
                    value,
                    deg,
                    edges,
                    feasible: false,
                };
            }
            value += x;
            forced += usize::from(self.fix[j] == 1);
            edges.push((0, j));
            deg[0] += 1;
            deg[j] += 1;
        }
        let total_forced = self.fix.iter().filter(|&&f| f == 1).count() / 2;
        // Every fixed edge must be in the tree, or the fixings are contradictory.
        let feasible = forced == total_forced;
        let value = value + BIG * forced as f64 - 2.0 * pi.iter().sum::<f64>();
        Tree {
            value,
            deg,
            edges,
            feasible,
        }
    }

    /// Subgradient ascent from `pi`; the best bound and its tree.
    fn bound(&mut self, pi: &mut Vec<f64>, iterations: usize) -> Tree {
        let mut best: Option<(Tree, Vec<f64>)> = None;
        let mut lambda = 2.0;
        let mut stall = 0;
        let patience = if iterations >= 1000 { 50 } else { 10 };
        for _ in 0..iterations {
            let t = self.one_tree(pi);
            if !t.feasible {
                return t;
            }
            if t.deg.iter().all(|&d| d == 2) {
                return t; // a tour: the bound is its length
            }
            if best.as_ref().map_or(true, |(b, _)| t.value > b.value) {
                best = Some((
                    Tree {
                        value: t.value,
                        deg: t.deg.clone(),
                        edges: t.edges.clone(),
                        feasible: true,
                    },
                    pi.clone(),
                ));
                stall = 0;
            } else {
                stall += 1;
                if stall >= patience {
                    lambda /= 2.0;
                    stall = 0;
                }
            }
            if t.value >= self.ub - self.tol || lambda < 1e-5 {
                break;
            }
            let g2: f64 = t
                .deg
                .iter()
                .map(|&d| (d as f64 - 2.0) * (d as f64 - 2.0))
                .sum();
            let step = lambda * (self.ub - t.value) / g2;
            for (x, &d) in pi.iter_mut().zip(&t.deg) {
                *x += step * (d as f64 - 2.0);
            }
        }
        let (t, p) = best.unwrap();
        *pi = p;
        t
    }

    /// Fixes edge (a, b) in both directions.
    fn set(&mut self, a: usize, b: usize, v: i8) {
        self.fix[a * self.m + b] = v;
        self.fix[b * self.m + a] = v;
    }

    /// Applies the fixings, propagating "two included edges at a node exclude the rest"; false if
    /// contradictory (three included edges at a node, or a cycle of included edges short of a tour).
    fn apply(&mut self, fixes: &[(usize, usize, i8)]) -> bool {
        let m = self.m;
        for &(a, b, v) in fixes {
            if self.fix[a * m + b] != 0 && self.fix[a * m + b] != v {
                return false;
            }
            self.set(a, b, v);
        }
        for x in 0..m {
            let inc = (0..m).filter(|&y| self.fix[x * m + y] == 1).count();
            if inc > 2 {
                return false;
            }
            if inc == 2 {
                for y in 0..m {
                    if y != x && self.fix[x * m + y] == 0 {
                        self.set(x, y, -1);
                    }
                }
            }
        }
        // No cycle among the included edges unless it is the whole tour.
        let mut seen = vec![false; m];
        for s in 0..m {
            if seen[s] {
                continue;
            }
            let (mut prev, mut cur, mut len) = (usize::MAX, s, 0);
            seen[s] = true;
            loop {
                let next = (0..m).find(|&y| y != prev && y != cur && self.fix[cur * m + y] == 1);
                match next {
                    Some(n) if n == s => return len + 1 == m,
                    Some(n) if seen[n] => break,
                    Some(n) => {
                        seen[n] = true;
                        prev = cur;
                        cur = n;
                        len += 1;
                    }
                    None => break,
                }
            }
        }
        true
    }

    /// Reduced-cost elimination: excludes every free edge whose forced inclusion in the 1-tree `t` (under
    /// `pi`) would already lift the bound to `ub`.
    fn eliminate(&mut self, t: &Tree, pi: &[f64]) {
        let m = self.m;
        let mut adj: Vec<Vec<(usize, f64)>> = vec![Vec::new(); m];
        let mut zero: Vec<f64> = Vec::new();
        for &(a, b) in &t.edges {
            let w = if self.fix[a * m + b] == 1 {
                f64::NEG_INFINITY
            } else {
                self.w(pi, a, b)
            };
            if a == 0 {
                zero.push(w);
            } else {
                adj[a].push((b, w));
                adj[b].push((a, w));
            }
        }
        let zero_max = zero.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let mut maxw = vec![f64::NEG_INFINITY; m];
        let mut stack = Vec::with_capacity(m);
        for r in 1..m {
            maxw.iter_mut().for_each(|x| *x = f64::NEG_INFINITY);
            let mut seen = vec![false; m];
            seen[r] = true;
            stack.push(r);
            while let Some(x) = stack.pop() {
                for &(y, w) in &adj[x] {
                    if !seen[y] {
                        seen[y] = true;
                        maxw[y] = maxw[x].max(w);
                        stack.push(y);
                    }
                }
            }
            for (j, &mw) in maxw.iter().enumerate().skip(r + 1) {
                if self.fix[r * m + j] == 0
                    && mw.is_finite()
                    && t.value + self.w(pi, r, j) - mw >= self.ub - self.tol
                {
                    self.set(r, j, -1);
                }
            }
        }
        if zero_max.is_finite() {
            for j in 1..m {
                if self.fix[j] == 0 && t.value + self.w(pi, 0, j) - zero_max >= self.ub - self.tol {
                    self.set(0, j, -1);
                }
            }
        }
    }

    /// Searches the subtree of the current fixings, starting the ascent from `pi` with `iterations` steps;
    /// false if the node limit was reached (the result is then no proof).
    fn search(&mut self, mut pi: Vec<f64>, iterations: usize) -> bool {
        self.nodes += 1;
        if self.nodes > self.limit {
            return false;
        }
        let t = self.bound(&mut pi, iterations);
        if self.nodes == 1 {
            self.root_bound = t.value;
        }
        if !t.feasible || t.value >= self.ub - self.tol {
            return true;
        }
        if t.deg.iter().all(|&d| d == 2) {
            let m = self.m;
            let path: f64 = t.edges.iter().map(|&(a, b)| self.c[a * m + b]).sum();
            self.ub = self.ub.min(path);
            return true;
        }
        self.eliminate(&t, &pi);
        let m = self.m;
        let v = (0..m)
            .max_by_key(|&x| (t.deg[x], std::cmp::Reverse(x)))
            .unwrap();
        let free: Vec<usize> = t
            .edges
            .iter()
            .filter_map(|&(a, b)| {
                if a == v {
                    Some(b)
                } else if b == v {
                    Some(a)
                } else {
                    None
                }
            })
            .filter(|&y| self.fix[v * m + y] == 0)
            .collect();
        let included = (0..m).filter(|&y| self.fix[v * m + y] == 1).count();
        let (e1, e2) = (free[0], free[1]);
        let mut children: Vec<Vec<(usize, usize, i8)>> = vec![vec![(v, e1, -1)]];
        if included == 0 {
            children.push(vec![(v, e1, 1), (v, e2, -1)]);
            children.push(vec![(v, e1, 1), (v, e2, 1)]);
        } else {
            children.push(vec![(v, e1, 1)]);
        }
        for fixes in children {
            let saved = self.fix.clone();
            if self.apply(&fixes) && !self.search(pi.clone(), 60) {
                return false;
            }
            self.fix = saved;
        }
        true
    }
}

/// Proves `ub` (the W of a known route) optimal for `p`, or finds a shorter route, within `limit`
/// branch-and-bound nodes.
#[must_use]
pub fn optimum(p: &RouteProblem, ub: f64, limit: usize) -> Certificate {
    let m = p.n_nodes();
    let mut c: Vec<f64> = (0..m * m)
        .map(|x| p.dist((x / m) as u32, (x % m) as u32))
        .collect();
    c[m - 1] = 0.0;
    c[(m - 1) * m] = 0.0;
    let mut b = Bnb {
        m,
        c,
        fix: vec![0; m * m],
        ub,
        tol: 1e-9 * ub,
        nodes: 0,
        limit,
        root_bound: f64::NEG_INFINITY,
    };
    for i in 0..m {
        b.fix[i * m + i] = -1;
    }
    b.set(0, m - 1, 1);
    let finished = b.search(vec![0.0; m], 5000);
    Certificate {
        optimum: finished.then_some(b.ub),
        nodes: b.nodes,
        root_bound: b.root_bound,
    }
}
