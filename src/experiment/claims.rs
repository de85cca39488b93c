//! The paper's claims about its evaluation, measured on the rows of one sweep configuration.
//!
//! The claims and where they come from:
//! * **1.** "The success rate of shepherding is high, almost 100 %, for both the proposed and the comparison
//!   methods" (section 4.2); **1b.** "the proposed method reduces […] the guidance failure rate" (abstract).
//! * **2.** "the total distance traveled by the sheepdog is almost the same for the proposed and the comparison
//!   methods when the number of sheep was N = 10" (**2a**); "as N increases, the total distance traveled by the
//!   sheepdog is smaller for the proposed method […], regardless of the value of ρ" (**2b**) (section 4.2).
//! * **3.** "Reverse is the best RLS operator" is **not stated** by the paper: it is what its single example
//!   suggests (section 4.2: W(π_opt) = 459.1970 with Reverse, 739.3775 with Exchange, 532.2572 with Jump,
//!   eqs. 29–31; k_end = 275, 4686 and 353), so it is measured as an inference.
//!
//! * **R.** Not the paper's: the re-planning method (its future work) against the proposed method with the same
//!   solver and against FAT, trial by trial ([`super::paired`]). The paper's claims 1–3 are judged on the paper's
//!   methods only (FAT and the proposed method); the re-planning rows are listed in claim 1's table but do not
//!   enter its verdict.
//!
//! Every number comes with the runs behind it: a mean over a handful of successful runs is a weak measurement,
//! and the reader must be able to see it. J has heavy tails, so the ratio of J to FAT's is given by two
//! statistics (see [`RatioAtN`]) and claim 2a is judged under both: where they disagree the verdict is
//! [`Verdict::DependsOnStatistic`]. The Markdown of the claims is in [`super::markdown`].

use std::collections::HashMap;

use super::grid::{Config, SweepMethod};
use super::paired::{compare, Comparison, PairedStats};
use super::record::RunRow;
use super::stats::{mean, min_max};
use super::summary::{configs, summarize, Axes, CellSummary, Summary};
use super::{ExperimentError, Result};
use crate::choice::Choice;
use crate::route::{Operator, Solver};

/// The tolerance of claim 2a ("almost the same"): a ratio within ±10 % of 1.
pub const SAME_DISTANCE_TOLERANCE: f64 = 0.10;
/// Claim 1's "almost 100 %": the mean success over the cells at least this …
pub const NEAR_100_MEAN: f64 = 0.95;
/// … and no cell below this.
pub const NEAR_100_MIN: f64 = 0.90;
/// The significance level of the re-planning claims' sign tests.
pub const SIGNIFICANCE: f64 = 0.05;

/// The verdict on one claim.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verdict {
    /// The numbers meet the claim's criterion.
    Confirmed,
    /// They do not.
    NotConfirmed,
    /// Two statistics of the same quantity disagree: one meets the criterion, the other does not.
    DependsOnStatistic,
    /// Nothing to compare (e.g. FAT never succeeds, so it has no J).
    NotMeasurable,
}

impl Verdict {
    /// Confirmed if `true`, not confirmed if `false`, not measurable if `None`.
    #[must_use]
    pub fn of(holds: Option<bool>) -> Self {
        match holds {
            Some(true) => Verdict::Confirmed,
            Some(false) => Verdict::NotConfirmed,
            None => Verdict::NotMeasurable,
        }
    }

    /// The verdict of a criterion judged under two statistics: each alone if the other is missing.
    #[must_use]
    pub fn of_both(a: Option<bool>, b: Option<bool>) -> Self {
        match (a, b) {
            (Some(x), Some(y)) if x != y => Verdict::DependsOnStatistic,
            (Some(x), _) | (None, Some(x)) => Verdict::of(Some(x)),
            (None, None) => Verdict::NotMeasurable,
        }
    }

    /// The verdict in words.
    #[must_use]
    pub fn word(self) -> &'static str {
        match self {
            Verdict::Confirmed => "confirmed",
            Verdict::NotConfirmed => "not confirmed",
            Verdict::DependsOnStatistic => "depends on the statistic",
            Verdict::NotMeasurable => "not measurable",
        }
    }
}

/// Success rates of one method over the cells.
#[derive(Debug, Clone, PartialEq)]
pub struct SuccessStats {
    /// The method.
    pub method: SweepMethod,
    /// The lowest cell success rate.
    pub min: f64,
    /// The mean of the cell success rates.
    pub mean: f64,
    /// The highest cell success rate.
    pub max: f64,
    /// Cells below 95 %.
    pub cells_below_95: usize,
    /// Cells.
    pub cells: usize,
    /// Runs over all cells.
    pub runs: usize,
    /// Successful runs over all cells.
    pub successes: usize,
}

impl SuccessStats {
    /// Failed (censored) runs over all cells.
    #[must_use]
    pub fn failures(&self) -> usize {
        self.runs - self.successes
    }
}

/// One statistic of J(method) / J(FAT), with what it rests on.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Ratio {
    /// The ratio (`None` if nothing is comparable).
    pub value: Option<f64>,
    /// The cells that contribute.
    pub cells: usize,
    /// The method's runs behind it (successful runs, all runs, or pairs, as the statistic says).
    pub method_runs: usize,
    /// FAT's runs behind it (for pairs, equal to `method_runs`).
    pub fat_runs: usize,
}

/// J of a proposed method relative to FAT at one N, by three statistics.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RatioAtN {
    /// N.
    pub n: usize,
    /// The ratio of means: per cell, mean J(method) / mean J(FAT), both over successful runs; averaged over the
    /// ρ where both have a successful run. The runs behind it are the successful runs of those cells.
    pub of_means: Ratio,
    /// The same over all runs (a censored run counts its J at T); over the ρ where both ran.
    pub all_runs: Ratio,
    /// The mean paired ratio: J(method) / J(FAT) of the same trial (the same seed, hence the same flock),
    /// averaged over the trials of this N where both succeeded. The runs behind it are those pairs.
    pub paired: Ratio,
}

/// J of one proposed method relative to FAT, per N.
#[derive(Debug, Clone, PartialEq)]
pub struct RatioRow {
    /// The proposed method.
    pub method: SweepMethod,
    /// Per N of the axes, ascending.
    pub per_n: Vec<RatioAtN>,
    /// Cells with N above the smallest where both have a mean J (successful runs).
    pub cells_compared: usize,
    /// Of those, the cells where mean J(method) < mean J(FAT).
    pub cells_below_fat: usize,
}

/// One proposed method's standing among the operators.
#[derive(Debug, Clone, PartialEq)]
pub struct OperatorStanding {
    /// The method.
    pub method: SweepMethod,
    /// The mean over cells of the cell's mean J (successful runs).
    pub mean_distance: Option<f64>,
    /// The mean of the cell's mean J over the common cells (where every proposed method has a mean J), so that
    /// the methods are compared on the same cells.
    pub mean_distance_common: Option<f64>,
    /// The successful runs behind `mean_distance_common`.
    pub successes_common: usize,
    /// The mean over cells of the cell's mean W(π_opt).
    pub mean_route_cost: Option<f64>,
    /// The mean over cells of the success rate.
    pub mean_success: f64,
    /// Cells in which this method has the lowest mean J among the proposed methods.
    pub cells_best_distance: usize,
}

/// The paper's claims measured on one configuration of a sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct Claims {
    /// The configuration.
    pub config: Config,
    /// The grid's axes.
    pub axes: Axes,
    /// Runs per cell and method (the smallest count seen).
    pub min_runs: usize,
    /// Claim 1: success per method, in canonical order.
    pub success: Vec<SuccessStats>,
    /// Claim 2: J relative to FAT per N (empty without FAT rows).
    pub ratios: Vec<RatioRow>,
    /// Claim 3: the proposed methods ranked by mean J over the common cells (best first).
    pub ranking: Vec<OperatorStanding>,
    /// The number of common cells of the ranking.
    pub common_cells: usize,
    /// Claims R: each re-planning method against the proposed method with its solver, then against FAT (where
    /// those ran), trial by trial.
    pub replanning: Vec<Comparison>,
}

/// One line of the verdicts: the claim, its verdict and the key numbers behind it.
#[derive(Debug, Clone, PartialEq)]
pub struct VerdictLine {
    /// The claim, e.g. `2a. J(reverse) ≈ J(FAT) at N = 10`.
    pub claim: String,
    /// The verdict.
    pub verdict: Verdict,
    /// The numbers behind it, e.g. `ratio of means 0.401 (n = 500 / 500), paired 0.509 (500 pairs)`.
    pub detail: String,
}

/// Measures the claims on the rows of a single configuration.
///
/// # Errors
/// [`ExperimentError::Input`] if `rows` is empty or holds more than one configuration.
pub fn claims(rows: &[RunRow]) -> Result<Claims> {
    let cfgs = configs(rows);
    if cfgs.len() != 1 {
        return Err(ExperimentError::Input(format!(
            "the claims need exactly one configuration, found {}",
            cfgs.len()
        )));
    }
    let summary = summarize(rows);
    let axes = summary.axes().clone();
    let success = axes
        .methods
        .iter()
        .map(|&m| success_stats(&summary, m))
        .collect();
    // The paper's claims are about the paper's methods: the re-planning rows have their own claims (R).
    let proposed: Vec<SweepMethod> = axes
        .methods
        .iter()
        .copied()
        .filter(|&m| m != SweepMethod::Fat && !m.replans())
        .collect();
    let replanning = axes
        .methods
        .iter()
        .filter_map(|m| m.baseline().map(|b| (*m, b)))
        .flat_map(|(m, b)| [(m, b), (m, SweepMethod::Fat)])
        .filter_map(|(m, b)| compare(rows, m, b))
        .collect();
    let ratios = if axes.methods.contains(&SweepMethod::Fat) {
        // FAT's run of each trial, by (N, ρ bits, trial), for the paired ratio.
        let fat: FatRuns = rows
            .iter()
            .filter(|r| r.method == SweepMethod::Fat)
            .map(|r| ((r.n, r.rho.to_bits(), r.trial), r))
            .collect();
        proposed
            .iter()
            .map(|&m| ratio_row(&summary, rows, &fat, m))
            .collect()
    } else {
        Vec::new()
    };
    let (ranking, common_cells) = ranking(&summary, &proposed);
    Ok(Claims {
        config: cfgs[0],
        min_runs: summary.cells().iter().map(|c| c.runs).min().unwrap_or(0),
        axes,
        success,
        ratios,
        ranking,
        common_cells,
        replanning,
    })
}

fn success_stats(summary: &Summary, method: SweepMethod) -> SuccessStats {
    let cells: Vec<&CellSummary> = summary.of_method(method).collect();
    let rates: Vec<f64> = cells.iter().map(|c| c.success_rate).collect();
    let (min, max) = min_max(&rates).unwrap_or((f64::NAN, f64::NAN));
    SuccessStats {
        method,
        min,
        mean: mean(&rates).unwrap_or(f64::NAN),
        max,
        cells_below_95: rates.iter().filter(|&&r| r < 0.95).count(),
        cells: rates.len(),
        runs: cells.iter().map(|c| c.runs).sum(),
        successes: cells.iter().map(|c| c.successes).sum(),
    }
}

/// FAT's run of each trial, by (N, ρ bits, trial).
type FatRuns<'a> = HashMap<(usize, u64, u32), &'a RunRow>;

fn ratio_row(
    summary: &Summary,
    rows: &[RunRow],
    fat: &FatRuns<'_>,
    method: SweepMethod,
) -> RatioRow {
    let axes = summary.axes();
    let (mut cells_compared, mut cells_below_fat) = (0, 0);
    let mut per_n = Vec::with_capacity(axes.ns.len());
    for &n in &axes.ns {
        let (mut of_means, mut all_runs) = (Ratio::default(), Ratio::default());
        let (mut means, mut alls) = (Vec::new(), Vec::new());
        for &rho in &axes.rhos {
            let (Some(p), Some(f)) = (
                summary.cell(n, rho, method),
                summary.cell(n, rho, SweepMethod::Fat),
            ) else {
                continue;
            };
            if let (Some(jp), Some(jf)) = (p.mean_distance, f.mean_distance) {
                means.push(jp / jf);
                of_means.cells += 1;
                of_means.method_runs += p.successes;
                of_means.fat_runs += f.successes;
                if n > axes.ns[0] {
                    cells_compared += 1;
                    cells_below_fat += usize::from(jp < jf);
                }
            }
            alls.push(p.mean_distance_all / f.mean_distance_all);
            all_runs.cells += 1;
            all_runs.method_runs += p.runs;
            all_runs.fat_runs += f.runs;
        }
        of_means.value = mean(&means);
        all_runs.value = mean(&alls);
        let mut pair_cells: Vec<u64> = Vec::new();
        let pairs: Vec<f64> = rows
            .iter()
            .filter(|r| r.method == method && r.n == n && r.success)
            .filter_map(|r| {
                let f = fat
                    .get(&(r.n, r.rho.to_bits(), r.trial))
                    .filter(|f| f.success)?;
                if !pair_cells.contains(&r.rho.to_bits()) {
                    pair_cells.push(r.rho.to_bits());
                }
                Some(r.distance / f.distance)
            })
            .collect();
        let paired = Ratio {
            value: mean(&pairs),
            cells: pair_cells.len(),
            method_runs: pairs.len(),
            fat_runs: pairs.len(),
        };
        per_n.push(RatioAtN {
            n,
            of_means,
            all_runs,
            paired,
        });
    }
    RatioRow {
        method,
        per_n,
        cells_compared,
        cells_below_fat,
    }
}

/// The proposed methods ranked by mean J over the cells where every one has a mean J, and that number of cells.
fn ranking(summary: &Summary, proposed: &[SweepMethod]) -> (Vec<OperatorStanding>, usize) {
    let axes = summary.axes();
    let common: Vec<(usize, f64)> = axes
        .ns
        .iter()
        .flat_map(|&n| axes.rhos.iter().map(move |&rho| (n, rho)))
        .filter(|&(n, rho)| {
            !proposed.is_empty()
                && proposed.iter().all(|&m| {
                    summary
                        .cell(n, rho, m)
                        .is_some_and(|c| c.mean_distance.is_some())
                })
        })
        .collect();
    let mean_j = |n: usize, rho: f64, m: SweepMethod| summary.cell(n, rho, m)?.mean_distance;
    let mut ranking: Vec<OperatorStanding> = proposed
        .iter()
        .map(|&m| {
            let common_cells: Vec<&CellSummary> = common
                .iter()
                .filter_map(|&(n, rho)| summary.cell(n, rho, m))
                .collect();
            let jc: Vec<f64> = common_cells
                .iter()
                .filter_map(|c| c.mean_distance)
                .collect();
            let cs: Vec<&CellSummary> = summary.of_method(m).collect();
            let j: Vec<f64> = cs.iter().filter_map(|c| c.mean_distance).collect();
            let w: Vec<f64> = cs.iter().filter_map(|c| c.mean_route_cost).collect();
            let s: Vec<f64> = cs.iter().map(|c| c.success_rate).collect();
            let best = cs
                .iter()
                .filter(|c| {
                    c.mean_distance.is_some_and(|jc| {
                        proposed
                            .iter()
                            .all(|&o| mean_j(c.n, c.rho, o).map_or(true, |jo| jc <= jo))
                    })
                })
                .count();
            OperatorStanding {
                method: m,
                mean_distance: mean(&j),
                mean_distance_common: mean(&jc),
                successes_common: common_cells.iter().map(|c| c.successes).sum(),
                mean_route_cost: mean(&w),
                mean_success: mean(&s).unwrap_or(f64::NAN),
                cells_best_distance: best,
            }
        })
        .collect();
    let key = |o: &OperatorStanding| {
        (
            o.mean_distance_common.unwrap_or(f64::INFINITY),
            o.mean_distance.unwrap_or(f64::INFINITY),
        )
    };
    ranking.sort_by(|a, b| {
        let (ka, kb) = (key(a), key(b));
        ka.0.total_cmp(&kb.0).then(ka.1.total_cmp(&kb.1))
    });
    (ranking, common.len())
}

/// The paper's RLS operators, the methods of claim 3.
const PAPER_OPERATORS: [SweepMethod; 3] = [
    SweepMethod::Proposed(Solver::paper(Operator::Reverse)),
    SweepMethod::Proposed(Solver::paper(Operator::Exchange)),
    SweepMethod::Proposed(Solver::paper(Operator::Jump)),
];

fn is_paper_operator(m: SweepMethod) -> bool {
    PAPER_OPERATORS.iter().any(|o| o.name() == m.name())
}

fn within_tolerance(x: f64) -> bool {
    (1.0 - SAME_DISTANCE_TOLERANCE..=1.0 + SAME_DISTANCE_TOLERANCE).contains(&x)
}

impl Claims {
    /// FAT's success, if FAT ran.
    #[must_use]
    pub fn fat_success(&self) -> Option<&SuccessStats> {
        self.success.iter().find(|s| s.method == SweepMethod::Fat)
    }

    /// The ratios of `method` to FAT.
    #[must_use]
    pub fn ratio_row(&self, method: SweepMethod) -> Option<&RatioRow> {
        self.ratios.iter().find(|r| r.method == method)
    }

    /// Claim 1 ("high, almost 100 %"): for every method the mean success over the cells is at least
    /// [`NEAR_100_MEAN`] and no cell is below [`NEAR_100_MIN`].
    #[must_use]
    pub fn success_near_100(&self) -> Verdict {
        Verdict::of(Some(
            self.paper_success()
                .all(|s| s.mean >= NEAR_100_MEAN && s.min >= NEAR_100_MIN),
        ))
    }

    /// The success of the paper's methods (FAT and the proposed method), the methods of claims 1 and 1b.
    pub fn paper_success(&self) -> impl Iterator<Item = &SuccessStats> {
        self.success.iter().filter(|s| !s.method.replans())
    }

    /// Claim R1 for `c`: the method succeeds more often than the baseline on the same flocks: more gains than
    /// losses, and the sign test below [`SIGNIFICANCE`].
    #[must_use]
    pub fn replan_succeeds_more(c: &Comparison) -> Verdict {
        let a = &c.all;
        Verdict::of(Some(
            a.gains > a.losses && a.success_p().is_some_and(|p| p < SIGNIFICANCE),
        ))
    }

    /// Claim R2 for `c`: the method's J is lower than the baseline's on the flocks where both succeed, by the
    /// mean paired ratio and by the ratio of means over the same pairs ([`Verdict::DependsOnStatistic`] where
    /// they disagree). Not measurable without a pair.
    #[must_use]
    pub fn replan_shorter(c: &Comparison) -> Verdict {
        Verdict::of_both(
            c.all.paired_ratio.map(|r| r < 1.0),
            c.all.ratio_of_means().map(|r| r < 1.0),
        )
    }

    /// Claim 1b for `method`: its mean success over the cells above FAT's (it fails less often). Not confirmed
    /// when FAT never fails: there is no failure rate to reduce. Not measurable without FAT rows.
    #[must_use]
    pub fn fails_less_than_fat(&self, method: SweepMethod) -> Verdict {
        let m = self.success.iter().find(|s| s.method == method);
        Verdict::of(self.fat_success().zip(m).map(|(fat, m)| m.mean > fat.mean))
    }

    /// Claim 2a for `method`: at the smallest N its J is within ±10 % of FAT's, judged by the ratio of means
    /// and by the mean paired ratio ([`Verdict::DependsOnStatistic`] where they disagree).
    #[must_use]
    pub fn equal_at_smallest_n(&self, method: SweepMethod) -> Verdict {
        let Some(at) = self.ratio_row(method).and_then(|r| r.per_n.first()) else {
            return Verdict::NotMeasurable;
        };
        Verdict::of_both(
            at.of_means.value.map(within_tolerance),
            at.paired.value.map(within_tolerance),
        )
    }

    /// Claim 2b for `method` ("as N increases, the distance is smaller for the proposed method, regardless of
    /// ρ"): mean J below FAT's in every cell with N above the smallest where both are measured, and the ratio of
    /// means lower at the largest N than at the smallest. Not measurable if nothing is comparable.
    #[must_use]
    pub fn smaller_as_n_grows(&self, method: SweepMethod) -> Verdict {
        let Some(r) = self.ratio_row(method) else {
            return Verdict::NotMeasurable;
        };
        if r.cells_compared == 0 {
            return Verdict::NotMeasurable;
        }
        let first = r.per_n.first().and_then(|a| a.of_means.value);
        let last = r.per_n.last().and_then(|a| a.of_means.value);
        Verdict::of(
            first
                .zip(last)
                .map(|(first, last)| r.cells_below_fat == r.cells_compared && last < first),
        )
    }

    /// Whether the ratio of means of `method` to FAT falls at every step of N (`None` if a value is missing).
    #[must_use]
    pub fn strictly_falling(&self, method: SweepMethod) -> Option<bool> {
        let r = self.ratio_row(method)?;
        let v: Option<Vec<f64>> = r.per_n.iter().map(|a| a.of_means.value).collect();
        Some(v?.windows(2).all(|w| w[1] < w[0]))
    }

    /// Claim 3 (inferred, see the module documentation): Reverse has the lowest mean J among the paper's RLS
    /// operators (Reverse, Exchange, Jump; the stronger solvers, if present, are ranked but not part of the
    /// claim). Not measurable without Reverse and at least one other operator.
    #[must_use]
    pub fn reverse_best(&self) -> Verdict {
        let ops: Vec<&OperatorStanding> = self
            .ranking
            .iter()
            .filter(|s| is_paper_operator(s.method))
            .collect();
        let reverse = PAPER_OPERATORS[0];
        if ops.len() < 2 || !ops.iter().any(|s| s.method.name() == reverse.name()) {
            return Verdict::NotMeasurable;
        }
        Verdict::of(Some(ops[0].method.name() == reverse.name()))
    }

    /// One line per claim (and per proposed method where the claim is per method), with the key numbers and
    /// the runs behind them.
    #[must_use]
    pub fn verdicts(&self) -> Vec<VerdictLine> {
        let mut out = Vec::new();
        let lowest = self
            .paper_success()
            .min_by(|a, b| a.mean.total_cmp(&b.mean))
            .map_or(String::new(), |m| {
                format!(
                    "{} lowest, mean {}, lowest cell {}",
                    m.method,
                    pct(m.mean),
                    pct(m.min)
                )
            });
        out.push(VerdictLine {
            claim: "1. success ≈ 100 % for all methods".into(),
            verdict: self.success_near_100(),
            detail: lowest,
        });
        if let Some(fat) = self.fat_success() {
            for m in self
                .paper_success()
                .filter(|m| m.method != SweepMethod::Fat)
            {
                out.push(VerdictLine {
                    claim: format!("1b. {} fails less often than FAT", m.method),
                    verdict: self.fails_less_than_fat(m.method),
                    detail: format!(
                        "fails in {} of {} runs, FAT in {} of {}",
                        m.failures(),
                        m.runs,
                        fat.failures(),
                        fat.runs
                    ),
                });
            }
        }
        let n0 = self.axes.ns.first().copied().unwrap_or(0);
        let n1 = self.axes.ns.last().copied().unwrap_or(0);
        for r in &self.ratios {
            let (first, last) = (r.per_n.first(), r.per_n.last());
            out.push(VerdictLine {
                claim: format!("2a. J({}) ≈ J(FAT) at N = {n0}", r.method),
                verdict: self.equal_at_smallest_n(r.method),
                detail: first.map_or(String::new(), |a| {
                    format!(
                        "ratio of means {}, paired {}",
                        of_means_text(&a.of_means),
                        paired_text(&a.paired)
                    )
                }),
            });
            out.push(VerdictLine {
                claim: format!("2b. J({}) < J(FAT) for larger N, whatever ρ", r.method),
                verdict: self.smaller_as_n_grows(r.method),
                detail: format!(
                    "{} of {} cells below FAT; ratio of means at N = {n1}: {}",
                    r.cells_below_fat,
                    r.cells_compared,
                    last.map_or("—".into(), |a| of_means_text(&a.of_means))
                ),
            });
        }
        let order: Vec<&str> = self.ranking.iter().map(|o| o.method.name()).collect();
        out.push(VerdictLine {
            claim: "3. Reverse is the best operator (inferred from the paper's one example)".into(),
            verdict: self.reverse_best(),
            detail: format!("by mean J, {}", order.join(" < ")),
        });
        for c in &self.replanning {
            out.push(VerdictLine {
                claim: format!("R1. {} succeeds more often than {}", c.method, c.baseline),
                verdict: Self::replan_succeeds_more(c),
                detail: success_text(&c.all),
            });
            out.push(VerdictLine {
                claim: format!("R2. J({}) < J({}) on the same flocks", c.method, c.baseline),
                verdict: Self::replan_shorter(c),
                detail: distance_text(&c.all),
            });
        }
        out
    }
}

/// A paired success comparison in words: `58.0 % vs 53.4 % (1450 / 1335 of 2500 trials): 160 gains, 45 losses,
/// sign test p = 1.2e-15`.
pub(crate) fn success_text(s: &PairedStats) -> String {
    let rate = |k: usize| pct(k as f64 / s.trials.max(1) as f64);
    format!(
        "{} vs {} ({} / {} of {} trials): {} gains, {} losses, sign test p = {}",
        rate(s.method_successes),
        rate(s.baseline_successes),
        s.method_successes,
        s.baseline_successes,
        s.trials,
        s.gains,
        s.losses,
        p_text(s.success_p())
    )
}

/// A paired J comparison in words: `mean paired ratio 0.721, ratio of means 0.803 (1200 pairs); lower in 900,
/// higher in 300, sign test p = 1e-50`.
pub(crate) fn distance_text(s: &PairedStats) -> String {
    if s.pairs == 0 {
        return "no trial where both succeed".into();
    }
    format!(
        "mean paired ratio {}, ratio of means {} ({} pair{}); lower in {}, higher in {}, sign test p = {}",
        opt3(s.paired_ratio),
        opt3(s.ratio_of_means()),
        s.pairs,
        if s.pairs == 1 { "" } else { "s" },
        s.lower,
        s.higher,
        p_text(s.distance_p())
    )
}

/// A p-value: `0.042`, `3.1e-7`, or `—`.
pub(crate) fn p_text(p: Option<f64>) -> String {
    match p {
        Some(p) if p >= 0.001 => format!("{p:.3}"),
        Some(p) => format!("{p:.1e}"),
        None => "—".into(),
    }
}

/// `99.8 %`.
pub(crate) fn pct(x: f64) -> String {
    format!("{:.1} %", 100.0 * x)
}

/// `0.123`, or `—` for a missing value.
pub(crate) fn opt3(x: Option<f64>) -> String {
    x.map_or_else(|| "—".to_string(), |v| format!("{v:.3}"))
}

/// A ratio of means with the successful runs behind it: `0.401 (n = 500 / 500)` (method / FAT), or `—`.
pub(crate) fn of_means_text(r: &Ratio) -> String {
    match r.value {
        Some(v) => format!("{v:.3} (n = {} / {})", r.method_runs, r.fat_runs),
        None => "—".into(),
    }
}

/// A mean paired ratio with its number of pairs: `0.509 (500 pairs)`, `2.383 (1 pair)`, or `—`.
pub(crate) fn paired_text(r: &Ratio) -> String {
    match (r.value, r.method_runs) {
        (Some(v), 1) => format!("{v:.3} (1 pair)"),
        (Some(v), pairs) => format!("{v:.3} ({pairs} pairs)"),
        (None, _) => "—".into(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn verdicts_under_two_statistics() {
        use Verdict::*;
        assert_eq!(Verdict::of_both(Some(true), Some(true)), Confirmed);
        assert_eq!(Verdict::of_both(Some(false), Some(false)), NotConfirmed);
        assert_eq!(
            Verdict::of_both(Some(false), Some(true)),
            DependsOnStatistic
        );
        assert_eq!(Verdict::of_both(Some(true), None), Confirmed);
        assert_eq!(Verdict::of_both(None, Some(false)), NotConfirmed);
        assert_eq!(Verdict::of_both(None, None), NotMeasurable);
        assert!(within_tolerance(1.03) && within_tolerance(0.9) && !within_tolerance(0.639));
    }
}
