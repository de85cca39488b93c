//! Every Markdown text of the experiment, in one place: the claims ([`Claims::to_markdown`]) and their verdict
//! tables, Table 2 ([`table2_markdown`]), a report folder's index ([`report_index`]) and the single case
//! ([`SingleCase::to_markdown`]).

use std::fmt::Write as _;

use super::claims::{
    distance_text, of_means_text, opt3, p_text, paired_text, pct, success_text, Claims, RatioAtN,
    Verdict, VerdictLine, NEAR_100_MEAN, NEAR_100_MIN, SAME_DISTANCE_TOLERANCE, SIGNIFICANCE,
};
use super::grid::{Config, SweepMethod};
use super::paired::{Comparison, PairedStats};
use super::single::{paper, SingleCase};
use super::table2::{sig4, Table2Entry, TABLE2_NS, TABLE2_PRINTED};
use crate::choice::Choice;
use crate::route::Operator;

/// How one statistic of a [`RatioAtN`] is printed.
type StatisticText = fn(&RatioAtN) -> String;

/// The statistics of J(method) / J(FAT), in the order of the claims' table.
const STATISTICS: [(&str, StatisticText); 3] = [
    ("ratio of means", |a| of_means_text(&a.of_means)),
    ("paired", |a| paired_text(&a.paired)),
    ("all runs", |a| of_means_text(&a.all_runs)),
];

fn bold(v: Verdict) -> String {
    match v {
        Verdict::NotMeasurable => v.word().to_string(),
        _ => format!("**{}**", v.word()),
    }
}

/// `verdict: detail`, or the verdict alone without a detail.
fn verdict_text(line: &VerdictLine) -> String {
    if line.detail.is_empty() {
        line.verdict.word().to_string()
    } else {
        format!("{}: {}", line.verdict.word(), line.detail)
    }
}

impl Claims {
    /// The claims as Markdown: each claim as the paper words it, the criterion it is judged by, the numbers with
    /// the runs behind them, and the verdict.
    #[must_use]
    pub fn to_markdown(&self) -> String {
        let mut s = String::new();
        let axes = &self.axes;
        let _ = writeln!(s, "# The paper's claims, measured\n");
        let _ = writeln!(s, "Configuration: {}.", self.config);
        let _ = writeln!(
            s,
            "Grid: N ∈ {:?}, ρ ∈ {:?}; at least {} runs per cell and method.\n",
            axes.ns, axes.rhos, self.min_runs
        );
        let _ = writeln!(
            s,
            "Each claim is quoted from the paper with the criterion it is judged by. Every mean comes with the \
             runs behind it (n): a mean over a few successful runs measures little.\n"
        );
        self.success_markdown(&mut s);
        self.failure_markdown(&mut s);
        self.distance_markdown(&mut s);
        self.ranking_markdown(&mut s);
        self.replanning_markdown(&mut s);
        s
    }

    fn success_markdown(&self, s: &mut String) {
        let _ = writeln!(s, "## 1. Success ≈ 100 % for all methods\n");
        let _ = writeln!(
            s,
            "Section 4.2: \"The success rate of shepherding is high, almost 100 %, for both the proposed and the \
             comparison methods.\" Criterion: for every method, the mean over the cells ≥ {:.0} % and no cell \
             below {:.0} %.\n",
            100.0 * NEAR_100_MEAN,
            100.0 * NEAR_100_MIN
        );
        let _ = writeln!(
            s,
            "| method | min | mean | max | cells < 95 % | successful runs |\n|---|---|---|---|---|---|"
        );
        for m in &self.success {
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {} of {} | {} of {} |",
                m.method,
                pct(m.min),
                pct(m.mean),
                pct(m.max),
                m.cells_below_95,
                m.cells,
                m.successes,
                m.runs
            );
        }
        let _ = writeln!(s, "\nVerdict: {}.\n", bold(self.success_near_100()));
    }

    fn failure_markdown(&self, s: &mut String) {
        let Some(fat) = self.fat_success() else {
            return;
        };
        let _ = writeln!(s, "## 1b. The proposed method reduces the failure rate\n");
        let _ = writeln!(
            s,
            "Abstract: \"the proposed method reduces both the guidance failure rate and the guidance distance\". \
             Criterion: the method's mean success over the cells above FAT's ({}), i.e. it fails less often. \
             FAT fails in {} of {} runs.\n",
            pct(fat.mean),
            fat.failures(),
            fat.runs
        );
        for m in self
            .paper_success()
            .filter(|m| m.method != SweepMethod::Fat)
        {
            let _ = writeln!(
                s,
                "* {}: fails in {} of {} runs (mean success {}) → {}",
                m.method,
                m.failures(),
                m.runs,
                pct(m.mean),
                bold(self.fails_less_than_fat(m.method))
            );
        }
        if fat.failures() == 0 {
            let _ = writeln!(
                s,
                "\nFAT never fails under this reading: there is no failure rate for the proposed method to \
                 reduce, so the claim cannot hold here."
            );
        }
        s.push('\n');
    }

    fn distance_markdown(&self, s: &mut String) {
        let axes = &self.axes;
        let n0 = axes.ns.first().copied().unwrap_or(0);
        let _ = writeln!(
            s,
            "## 2. J(proposed) ≈ J(FAT) at N = {n0}, increasingly smaller as N grows\n"
        );
        let _ = writeln!(
            s,
            "Section 4.2: \"the total distance traveled by the sheepdog is almost the same for the proposed and \
             the comparison methods when the number of sheep was N = 10; however, as N increases, the total \
             distance traveled by the sheepdog is smaller for the proposed method than for the comparison \
             methods, regardless of the value of ρ.\"\n"
        );
        if self.ratios.is_empty() {
            let _ = writeln!(s, "No FAT rows: not measurable.\n");
            return;
        }
        let _ = writeln!(
            s,
            "J(proposed) / J(FAT) per N by three statistics, which need not agree (J has heavy tails):\n\n\
             * **ratio of means**: per cell, the mean J of the method's successful runs over the mean J of FAT's, \
             averaged over the ρ of that N where both have a successful run; n = the successful runs behind it, \
             method / FAT;\n\
             * **paired**: J(method) / J(FAT) of the same trial (the same seed, hence the same flock), averaged \
             over the trials of that N where both succeeded; n = those pairs;\n\
             * **all runs**: as the ratio of means, over all runs (a censored run counts its J at T); n = the \
             runs, method / FAT.\n\n\
             Criterion 2a (\"almost the same at N = 10\"): the ratio within ±{:.0} % at the smallest N, judged by \
             the ratio of means and by the paired ratio: confirmed if both are within, not confirmed if neither \
             is, *depends on the statistic* if only one is. Criterion 2b (\"as N increases, smaller for the \
             proposed method, regardless of ρ\"): mean J below FAT's in every cell with N above the smallest \
             where both are measured, and the ratio of means lower at the largest N than at the smallest.\n",
            100.0 * SAME_DISTANCE_TOLERANCE
        );
        let _ = write!(s, "| method | statistic |");
        for n in &axes.ns {
            let _ = write!(s, " N = {n} |");
        }
        let _ = writeln!(s, "\n|---|---|{}", "---|".repeat(axes.ns.len()));
        for r in &self.ratios {
            for (i, (label, text)) in STATISTICS.iter().enumerate() {
                let method = if i == 0 { r.method.name() } else { "" };
                let _ = write!(s, "| {method} | {label} |");
                for a in &r.per_n {
                    let _ = write!(s, " {} |", text(a));
                }
                s.push('\n');
            }
        }
        let _ = writeln!(
            s,
            "\n| method | 2b: cells below FAT | ratio of means falls at every step of N | 2a | 2b |\n\
             |---|---|---|---|---|"
        );
        for r in &self.ratios {
            let falling = match self.strictly_falling(r.method) {
                Some(true) => "yes",
                Some(false) => "no",
                None => "—",
            };
            let _ = writeln!(
                s,
                "| {} | {} of {} | {falling} | {} | {} |",
                r.method,
                r.cells_below_fat,
                r.cells_compared,
                bold(self.equal_at_smallest_n(r.method)),
                bold(self.smaller_as_n_grows(r.method))
            );
        }
        let _ = writeln!(
            s,
            "\n— : no cell of that N where both FAT and the method have a successful run (so no mean J to \
             compare); 2b is then not measurable at the largest N.\n"
        );
    }

    fn ranking_markdown(&self, s: &mut String) {
        let _ = writeln!(
            s,
            "## 3. Reverse is the best operator (an inference, not a statement of the paper)\n"
        );
        let w = |operator: Operator| {
            paper::OPERATORS
                .iter()
                .find(|(op, _, _)| *op == operator)
                .map_or((f64::NAN, 0), |&(_, w, k)| (w, k))
        };
        let (r, e, j) = (
            w(Operator::Reverse),
            w(Operator::Exchange),
            w(Operator::Jump),
        );
        let _ = writeln!(
            s,
            "The paper does not state this. Its one example (section 4.2: N = 20, ρ = 0.0012, one flock) has \
             Reverse plan the cheapest route (W(π_opt) = {:.4}, against {:.4} with Jump and {:.4} with \
             Exchange, eqs. 29–31) and finish first (k_end = {}, {} and {}); the claim generalises that one \
             example and is measured as such.\n",
            r.0, j.0, e.0, r.1, j.1, e.1
        );
        let _ = writeln!(
            s,
            "The proposed methods ranked by the mean of the cells' mean J (successful runs) over the {} cells \
             where every one of them has a mean (so all are compared on the same cells), with the successful \
             runs behind it; also the mean over all their cells, the planned route's cost W, the success rate, \
             and the cells where each has the lowest mean J. Criterion: Reverse first among Reverse, Exchange \
             and Jump.\n",
            self.common_cells
        );
        let _ = writeln!(
            s,
            "| rank | method | mean J (common cells) | successful runs (common cells) | mean J (all its cells) | \
             mean W(π_opt) | mean success | cells with lowest J |"
        );
        let _ = writeln!(s, "|---|---|---|---|---|---|---|---|");
        let opt0 = |x: Option<f64>| x.map_or_else(|| "—".to_string(), |v| format!("{v:.0}"));
        for (i, o) in self.ranking.iter().enumerate() {
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {} | {} | {} | {} of {} |",
                i + 1,
                o.method,
                opt0(o.mean_distance_common),
                o.successes_common,
                opt0(o.mean_distance),
                opt3(o.mean_route_cost),
                pct(o.mean_success),
                o.cells_best_distance,
                self.axes.cells()
            );
        }
        let _ = writeln!(s, "\nVerdict: {}.", bold(self.reverse_best()));
    }

    fn replanning_markdown(&self, s: &mut String) {
        if self.replanning.is_empty() {
            return;
        }
        let r = self.config.replan;
        let _ = writeln!(
            s,
            "\n## R. Re-planning while herding (the paper's future work, not its claim)\n"
        );
        let _ = writeln!(
            s,
            "Section 5: \"Future tasks include constructing a framework that allows the sheepdog to sequentially \
             update the guidance paths for guiding the sheep while performing guidance control\". The re-planning \
             method (`replan-*`) re-solves the order of the sheep not yet gathered when a trigger fires (here: \
             every {} steps, drift {}, the path from the {}). It is compared trial by trial with the proposed \
             method of the same solver and with FAT: the same seed, hence the same flock and dog.\n\n\
             * **success**: trials where the method succeeds and the baseline fails (gains) or the reverse \
             (losses); the exact two-sided sign test on gains against losses. Criterion R1: more gains than \
             losses with p < {SIGNIFICANCE};\n\
             * **J**, on the trials where both succeed (pairs): the mean paired ratio J(method) / J(baseline), \
             the ratio of the two means over the same pairs, the pairs where J is lower / higher and the sign \
             test on them. Criterion R2: both ratios below 1 (*depends on the statistic* if only one is).\n",
            r.every.map_or("— (off)".to_string(), |k| k.to_string()),
            r.drift.map_or("— (off)".to_string(), |d| d.to_string()),
            r.from
        );
        for c in &self.replanning {
            comparison_markdown(s, c);
        }
    }

    /// The verdicts as a Markdown table: `| claim | verdict |`, the verdict with its numbers.
    #[must_use]
    pub fn verdict_table(&self) -> String {
        let mut s = String::from("| claim | verdict |\n|---|---|\n");
        for line in self.verdicts() {
            let _ = writeln!(s, "| {} | {} |", line.claim, verdict_text(&line));
        }
        s
    }
}

/// The verdicts of several readings side by side: `| claim | paper | raw | … |`, one row per claim of the first
/// reading (the readings must measure the same claims, e.g. the same methods).
#[must_use]
pub fn verdicts_by_reading(readings: &[(&str, &Claims)]) -> String {
    let mut s = String::from("| claim |");
    for (name, _) in readings {
        let _ = write!(s, " {name} |");
    }
    let _ = writeln!(s, "\n|---|{}", "---|".repeat(readings.len()));
    let lines: Vec<Vec<VerdictLine>> = readings.iter().map(|(_, c)| c.verdicts()).collect();
    if let Some(first) = lines.first() {
        for (i, line) in first.iter().enumerate() {
            let _ = write!(s, "| {} |", line.claim);
            for l in &lines {
                let cell = l
                    .get(i)
                    .filter(|x| x.claim == line.claim)
                    .map_or("—".into(), verdict_text);
                let _ = write!(s, " {cell} |");
            }
            s.push('\n');
        }
    }
    s
}

/// The index of a report folder: what it was generated from, its files (name and description) and the verdicts.
#[must_use]
pub fn report_index(
    config: &Config,
    runs: usize,
    files: &[(&str, &str)],
    claims: &Claims,
) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "# Reproduction of section 4: {}\n", config.model);
    let _ = writeln!(
        s,
        "Generated by `sheepdog report` from {runs} runs ({}).\n",
        config.describe()
    );
    let _ = writeln!(s, "| file | contents |\n|---|---|");
    for (name, what) in files {
        let _ = writeln!(s, "| [{name}]({name}) | {what} |");
    }
    let _ = writeln!(
        s,
        "\nVerdicts (details and criteria in claims.md; n = the runs behind a mean):\n"
    );
    s.push_str(&claims.verdict_table());
    s
}

/// Table 2 as a Markdown table in the paper's layout (rows ρ, columns N), mismatches marked.
#[must_use]
pub fn table2_markdown(t: &[Table2Entry]) -> String {
    let mut s = String::from(
        "# Table 2: R_init = sqrt(N / (pi rho)) (eq. 27), to 4 significant figures\n\n| ρ \\ N |",
    );
    for n in TABLE2_NS {
        let _ = write!(s, " {n} |");
    }
    let _ = writeln!(s, "\n|---|{}", "---|".repeat(TABLE2_NS.len()));
    for (rho, _) in TABLE2_PRINTED {
        let _ = write!(s, "| {rho:.5} |");
        for e in t.iter().filter(|e| e.rho == rho) {
            if e.matches {
                let _ = write!(s, " {} |", sig4(e.r_init));
            } else {
                let _ = write!(s, " **{}** (paper: {}) |", sig4(e.r_init), e.printed);
            }
        }
        s.push('\n');
    }
    let bad = t.iter().filter(|e| !e.matches).count();
    let _ = writeln!(
        s,
        "\n{} of {} entries equal the printed table to 4 significant figures{}.",
        t.len() - bad,
        t.len(),
        if bad > 0 {
            "; the others are marked in bold with the printed value"
        } else {
            ""
        }
    );
    s
}

impl SingleCase {
    /// The single case's numbers as Markdown, beside the paper's (whose flock is not reproducible: only the
    /// orderings and orders of magnitude compare).
    #[must_use]
    pub fn to_markdown(&self) -> String {
        let one_based = |o: &[usize]| {
            o.iter()
                .map(|i| (i + 1).to_string())
                .collect::<Vec<_>>()
                .join(", ")
        };
        let mut s = String::new();
        let _ = writeln!(
            s,
            "# Single case (section 4.2): N = {}, ρ = {}, R_init = {:.2}, seed {}, model {}\n",
            self.params.n,
            self.params.density,
            self.params.initial_radius(),
            self.seed,
            self.params.model
        );
        let _ = writeln!(
            s,
            "Orders are 1-based sheep indices, as in the paper. The paper's flock is its own random draw, so its \
             numbers are not expected to recur; compare the orderings (which operator plans the cheapest route, \
             which run is shortest) and the convergence.\n"
        );
        let _ = writeln!(s, "π_ini = [{}]\n", one_based(&self.initial_order));
        let _ = writeln!(
            s,
            "W(π_ini) = {:.4} (paper: {:.4})\n",
            self.initial_cost,
            paper::INITIAL_COST
        );
        let _ = writeln!(
            s,
            "| operator | W(π_opt) | paper W | last improvement at i | within 1 % of final at i | success | k_end | \
             paper k_end | J |"
        );
        let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|");
        for op in &self.operators {
            let run = self.run_of(op.operator);
            let (pw, pk) = paper::OPERATORS
                .iter()
                .find(|(o, _, _)| *o == op.operator)
                .map_or((f64::NAN, 0), |&(_, w, k)| (w, k));
            let _ = writeln!(
                s,
                "| {} | {:.4} | {:.4} | {} | {} | {} | {} | {} | {:.1} |",
                op.operator,
                op.last().cost,
                pw,
                op.last_improvement(),
                op.within_of_final(0.01),
                run.map_or("—".into(), |r| r.summary.success.to_string()),
                run.map_or("—".into(), |r| r.summary.steps.to_string()),
                pk,
                run.map_or(f64::NAN, |r| r.summary.distance)
            );
        }
        if let Some(fat) = self.runs.iter().find(|r| r.method == SweepMethod::Fat) {
            let _ = writeln!(
                s,
                "| FAT | — | — | — | — | {} | {} | {} | {:.1} |",
                fat.summary.success,
                fat.summary.steps,
                paper::FAT_K_END,
                fat.summary.distance
            );
        }
        s.push('\n');
        for op in &self.operators {
            let _ = writeln!(
                s,
                "π_opt ({}) = [{}]\n",
                op.operator,
                one_based(&op.last().order)
            );
        }
        s
    }
}

/// One row of a paired table: `| label | trials | successes | gains / losses | p | pairs | mean J | ratio of
/// means | paired ratio | lower / higher | p |`.
fn paired_row(s: &mut String, label: &str, p: &PairedStats) {
    let opt0 = |x: Option<f64>| x.map_or_else(|| "—".to_string(), |v| format!("{v:.0}"));
    let _ = writeln!(
        s,
        "| {label} | {} | {} / {} | {} / {} | {} | {} | {} / {} | {} | {} | {} / {} | {} |",
        p.trials,
        p.method_successes,
        p.baseline_successes,
        p.gains,
        p.losses,
        p_text(p.success_p()),
        p.pairs,
        opt0(p.method_mean_j),
        opt0(p.baseline_mean_j),
        opt3(p.ratio_of_means()),
        opt3(p.paired_ratio),
        p.lower,
        p.higher,
        p_text(p.distance_p())
    );
}

/// A cell of the N × ρ grid of a comparison: `+12 (14 / 2); 0.71 (80)`, the success difference in points with
/// gains / losses, then the mean paired J ratio with its pairs.
fn paired_cell(p: &PairedStats) -> String {
    let points = p
        .success_difference()
        .map_or("—".to_string(), |d| format!("{:+.0}", 100.0 * d));
    format!(
        "{points} ({} / {}); {} ({})",
        p.gains,
        p.losses,
        opt3(p.paired_ratio),
        p.pairs
    )
}

fn comparison_markdown(s: &mut String, c: &Comparison) {
    let _ = writeln!(s, "### {} against {}\n", c.method, c.baseline);
    let _ = writeln!(
        s,
        "| N | trials | successes {m} / {b} | gains / losses | p | pairs | mean J {m} / {b} (pairs) | ratio of \
         means | mean paired ratio | J lower / higher | p |\n|---|---|---|---|---|---|---|---|---|---|---|",
        m = c.method,
        b = c.baseline
    );
    for (n, p) in &c.per_n {
        paired_row(s, &n.to_string(), p);
    }
    paired_row(s, "all", &c.all);
    let own = |(j, k): (Option<f64>, usize)| {
        j.map_or_else(|| "—".to_string(), |j| format!("{j:.0} (n = {k})"))
    };
    let _ = writeln!(
        s,
        "\nMean J over each method's own successful runs (different flocks, as in the heatmaps): {} {}, {} {}.\n",
        c.method,
        own(c.method_mean_j),
        c.baseline,
        own(c.baseline_mean_j)
    );
    let mut ns: Vec<usize> = c.cells.iter().map(|x| x.n).collect();
    ns.dedup();
    let mut rhos: Vec<f64> = c.cells.iter().map(|x| x.rho).collect();
    rhos.sort_by(f64::total_cmp);
    rhos.dedup_by(|a, b| a.to_bits() == b.to_bits());
    let _ = writeln!(
        s,
        "Per cell: the success difference in points (gains / losses); the mean paired J ratio (pairs).\n"
    );
    let _ = write!(s, "| N \\ ρ |");
    for rho in &rhos {
        let _ = write!(s, " {rho} |");
    }
    let _ = writeln!(s, "\n|---|{}", "---|".repeat(rhos.len()));
    for n in ns.iter().rev() {
        let _ = write!(s, "| {n} |");
        for rho in &rhos {
            let cell = c
                .cells
                .iter()
                .find(|x| x.n == *n && x.rho.to_bits() == rho.to_bits())
                .map_or("—".to_string(), |x| paired_cell(&x.stats));
            let _ = write!(s, " {cell} |");
        }
        s.push('\n');
    }
    let _ = writeln!(
        s,
        "\nR1 ({} succeeds more often than {}): {} — {}.\n\nR2 (J({}) < J({}) on the same flocks): {} — {}.\n",
        c.method,
        c.baseline,
        bold(Claims::replan_succeeds_more(c)),
        success_text(&c.all),
        c.method,
        c.baseline,
        bold(Claims::replan_shorter(c)),
        distance_text(&c.all)
    );
}
