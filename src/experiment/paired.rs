//! Paired comparisons of two methods on the same trials: the re-planning method against the proposed method it
//! extends and against FAT.
//!
//! Every method of a trial starts from the same settled flock (the same seed), so two methods can be compared
//! trial by trial, which removes the flock-to-flock spread from the comparison:
//! * **success**: the trials where one method succeeds and the other fails (*gains* and *losses* of the method
//!   over the baseline); the difference in success is (gains − losses) / trials, and the exact two-sided sign
//!   test (McNemar's exact test) on gains against losses says whether it is more than chance;
//! * **J**, on the trials where both succeed (the *pairs*): the mean paired ratio J(method) / J(baseline), the
//!   ratio of the two means over those same pairs, how many pairs the method's J is lower or higher, and the
//!   sign test on those counts. Each method's own mean J over all its successful runs is given too (with their
//!   number): it is what the heatmaps show, but it compares different sets of flocks.
//!
//! Every statistic carries the counts behind it.

use std::collections::HashMap;

use super::grid::SweepMethod;
use super::record::RunRow;
use super::stats::{mean, sign_test};

/// The paired statistics of a method against a baseline over a set of trials.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PairedStats {
    /// Trials where both methods ran.
    pub trials: usize,
    /// Of those, the trials the method succeeded in.
    pub method_successes: usize,
    /// Of those, the trials the baseline succeeded in.
    pub baseline_successes: usize,
    /// Trials the method succeeded in and the baseline did not.
    pub gains: usize,
    /// Trials the baseline succeeded in and the method did not.
    pub losses: usize,
    /// Trials both succeeded in: the pairs of the J statistics.
    pub pairs: usize,
    /// The mean over the pairs of J(method) / J(baseline).
    pub paired_ratio: Option<f64>,
    /// The method's mean J over the pairs.
    pub method_mean_j: Option<f64>,
    /// The baseline's mean J over the pairs.
    pub baseline_mean_j: Option<f64>,
    /// Pairs where the method's J is lower.
    pub lower: usize,
    /// Pairs where the method's J is higher.
    pub higher: usize,
}

impl PairedStats {
    /// The method's mean J over the pairs over the baseline's (the ratio of means on the same flocks).
    #[must_use]
    pub fn ratio_of_means(&self) -> Option<f64> {
        Some(self.method_mean_j? / self.baseline_mean_j?)
    }

    /// The difference in success rate, method minus baseline, over the trials (`None` without trials).
    #[must_use]
    pub fn success_difference(&self) -> Option<f64> {
        (self.trials > 0).then(|| {
            (self.method_successes as f64 - self.baseline_successes as f64) / self.trials as f64
        })
    }

    /// The exact two-sided sign test of gains against losses (`None` if there is neither).
    #[must_use]
    pub fn success_p(&self) -> Option<f64> {
        sign_test(self.gains, self.losses)
    }

    /// The exact two-sided sign test of the pairs with lower J against those with higher J.
    #[must_use]
    pub fn distance_p(&self) -> Option<f64> {
        sign_test(self.lower, self.higher)
    }
}

/// The paired statistics of the trials yielded by `trials`: (method's run, baseline's run) of the same trial.
pub(crate) fn stats<'a>(trials: impl Iterator<Item = (&'a RunRow, &'a RunRow)>) -> PairedStats {
    let mut s = PairedStats::default();
    let (mut ratios, mut jm, mut jb) = (Vec::new(), Vec::new(), Vec::new());
    for (m, b) in trials {
        s.trials += 1;
        s.method_successes += usize::from(m.success);
        s.baseline_successes += usize::from(b.success);
        match (m.success, b.success) {
            (true, false) => s.gains += 1,
            (false, true) => s.losses += 1,
            (true, true) => {
                ratios.push(m.distance / b.distance);
                jm.push(m.distance);
                jb.push(b.distance);
                s.lower += usize::from(m.distance < b.distance);
                s.higher += usize::from(m.distance > b.distance);
            }
            (false, false) => {}
        }
    }
    s.pairs = ratios.len();
    s.paired_ratio = mean(&ratios);
    s.method_mean_j = mean(&jm);
    s.baseline_mean_j = mean(&jb);
    s
}

/// One cell's paired statistics.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CellPaired {
    /// N.
    pub n: usize,
    /// ρ.
    pub rho: f64,
    /// The statistics.
    pub stats: PairedStats,
}

/// A method against a baseline, trial by trial: per cell, per N and over the whole grid.
#[derive(Debug, Clone, PartialEq)]
pub struct Comparison {
    /// The method.
    pub method: SweepMethod,
    /// The baseline.
    pub baseline: SweepMethod,
    /// Per cell, N-major then ρ ascending.
    pub cells: Vec<CellPaired>,
    /// Per N, ascending: (N, statistics).
    pub per_n: Vec<(usize, PairedStats)>,
    /// Over every trial of the grid.
    pub all: PairedStats,
    /// The method's mean J over all its successful runs, and their number.
    pub method_mean_j: (Option<f64>, usize),
    /// The baseline's mean J over all its successful runs, and their number.
    pub baseline_mean_j: (Option<f64>, usize),
}

/// Compares `method` with `baseline` on the trials of `rows` (one configuration) where both ran; `None` if they
/// share no trial.
#[must_use]
pub fn compare(rows: &[RunRow], method: SweepMethod, baseline: SweepMethod) -> Option<Comparison> {
    type Key = (usize, u64, u32);
    let key = |r: &RunRow| -> Key { (r.n, r.rho.to_bits(), r.trial) };
    let base: HashMap<Key, &RunRow> = rows
        .iter()
        .filter(|r| r.method == baseline)
        .map(|r| (key(r), r))
        .collect();
    let mut pairs: Vec<(&RunRow, &RunRow)> = rows
        .iter()
        .filter(|r| r.method == method)
        .filter_map(|r| Some((r, *base.get(&key(r))?)))
        .collect();
    if pairs.is_empty() {
        return None;
    }
    pairs.sort_by(|(a, _), (b, _)| {
        (a.n, a.trial)
            .cmp(&(b.n, b.trial))
            .then(a.rho.total_cmp(&b.rho))
    });
    let mut cell_keys: Vec<(usize, f64)> = pairs.iter().map(|(m, _)| (m.n, m.rho)).collect();
    cell_keys.sort_by(|a, b| a.0.cmp(&b.0).then(a.1.total_cmp(&b.1)));
    cell_keys.dedup_by(|a, b| a.0 == b.0 && a.1.to_bits() == b.1.to_bits());
    let cells = cell_keys
        .iter()
        .map(|&(n, rho)| CellPaired {
            n,
            rho,
            stats: stats(
                pairs
                    .iter()
                    .copied()
                    .filter(|(m, _)| m.n == n && m.rho.to_bits() == rho.to_bits()),
            ),
        })
        .collect();
    let mut ns: Vec<usize> = cell_keys.iter().map(|c| c.0).collect();
    ns.dedup();
    let per_n = ns
        .iter()
        .map(|&n| (n, stats(pairs.iter().copied().filter(|(m, _)| m.n == n))))
        .collect();
    let own = |m: SweepMethod| {
        let j: Vec<f64> = rows
            .iter()
            .filter(|r| r.method == m && r.success)
            .map(|r| r.distance)
            .collect();
        (mean(&j), j.len())
    };
    Some(Comparison {
        method,
        baseline,
        cells,
        per_n,
        all: stats(pairs.iter().copied()),
        method_mean_j: own(method),
        baseline_mean_j: own(baseline),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::grid::Config;
    use crate::route::{Operator, Solver};

    fn row(method: SweepMethod, n: usize, trial: u32, success: bool, distance: f64) -> RunRow {
        RunRow {
            config: Config::default(),
            n,
            rho: 0.001,
            method,
            team: crate::experiment::grid::Team::ONE,
            trial,
            seed: u64::from(trial),
            success,
            k_end: 10,
            distance,
            max_distance: distance,
            route_cost: None,
            initial_route_cost: None,
            producer: crate::experiment::identity::Producer::of(&Config::default()),
        }
    }

    #[test]
    fn trial_by_trial_counts_and_ratios() {
        let r = SweepMethod::Replan(Solver::paper(Operator::Reverse));
        let p = SweepMethod::Proposed(Solver::paper(Operator::Reverse));
        let rows = vec![
            // Both succeed: J 50 vs 100, 300 vs 200.
            row(r, 10, 0, true, 50.0),
            row(p, 10, 0, true, 100.0),
            row(r, 10, 1, true, 300.0),
            row(p, 10, 1, true, 200.0),
            // A gain and a loss, and a trial both fail.
            row(r, 20, 0, true, 80.0),
            row(p, 20, 0, false, 9e9),
            row(r, 20, 1, false, 9e9),
            row(p, 20, 1, true, 70.0),
            row(r, 20, 2, false, 1.0),
            row(p, 20, 2, false, 2.0),
            // A trial the baseline did not run is not compared.
            row(r, 20, 3, true, 1.0),
            row(SweepMethod::Fat, 10, 0, true, 400.0),
        ];
        let c = compare(&rows, r, p).unwrap();
        let a = c.all;
        assert_eq!(
            (a.trials, a.method_successes, a.baseline_successes),
            (5, 3, 3)
        );
        assert_eq!((a.gains, a.losses, a.pairs), (1, 1, 2));
        assert_eq!(a.paired_ratio, Some((0.5 + 1.5) / 2.0));
        assert_eq!(a.ratio_of_means(), Some(175.0 / 150.0));
        assert_eq!((a.lower, a.higher), (1, 1));
        assert_eq!(a.success_difference(), Some(0.0));
        assert_eq!(a.success_p(), Some(1.0));
        assert_eq!(c.per_n.len(), 2);
        assert_eq!(c.per_n[1].1.trials, 3);
        assert_eq!(c.cells.len(), 2);
        assert_eq!(
            c.method_mean_j,
            (Some((50.0 + 300.0 + 80.0 + 1.0) / 4.0), 4)
        );
        assert_eq!(c.baseline_mean_j.1, 3);
        let fat = compare(&rows, r, SweepMethod::Fat).unwrap();
        assert_eq!((fat.all.trials, fat.all.pairs), (1, 1));
        assert!(compare(&rows, p, SweepMethod::Proposed(Solver::Exact)).is_none());
    }
}
