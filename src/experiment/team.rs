//! A sweep over several dogs in its report (issue 25 item 4, docs/several-dogs.md): the figures' lines, their
//! values against M, the summary CSV and the Markdown tables of `sheepdog report` for rows with M > 1.
//!
//! A **line** is a method, and for FAT one target rule: `FAT-shared`, `FAT-partitioned`, `proposed (Reverse)`, ….
//! FAT runs once where M = 1 (the rule changes nothing with one dog), so that run is the M = 1 point of every FAT
//! line. The values are per (N, ρ, line, M): the success rate, and over the successful runs the means of k_end,
//! of the team's Σ_j J_j and of max_j J_j (as Figure 13 takes J over the successful runs).
//!
//! Everything here is plain data and compiles for `wasm32` (the figures are `plot`'s).

use std::collections::HashMap;

use super::claims::p_text;
use super::grid::SweepMethod;
use super::paired::{stats, PairedStats};
use super::record::RunRow;
use super::record::{config_fields, into_string, HEADER};
use super::summary::{CellSummary, Summary};
use crate::choice::Choice;
use crate::params::{initial_radius, FatDogs};

/// One line of the figures against M: a method, and for FAT with several dogs its target rule.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Line {
    /// The method.
    pub method: SweepMethod,
    /// FAT's target rule (`None` for the other methods, and for FAT in rows of one dog only).
    pub rule: Option<FatDogs>,
}

impl Line {
    /// The line's label in figures and tables: `FAT-shared`, `FAT-partitioned`, `proposed (Reverse)`, ….
    #[must_use]
    pub fn label(&self) -> String {
        match self.rule {
            Some(r) => format!("FAT-{}", r.name()),
            None => self.method.label(),
        }
    }

    /// Whether the cell `c` is a point of this line (FAT's one-dog cell is a point of every FAT line).
    #[must_use]
    pub fn holds(&self, c: &CellSummary) -> bool {
        c.method == self.method && (c.team.is_one() || c.team.fat_dogs == self.rule)
    }
}

/// The lines of `summary`: its methods in [`SweepMethod::ALL`] order, FAT once per target rule it ran with
/// (in [`FatDogs::ALL`] order; once, without a rule, if it ran with one dog only).
#[must_use]
pub fn lines(summary: &Summary) -> Vec<Line> {
    let mut out = Vec::new();
    for &method in &summary.axes().methods {
        let rules: Vec<FatDogs> = FatDogs::ALL
            .iter()
            .copied()
            .filter(|r| {
                summary
                    .of_method(method)
                    .any(|c| c.team.fat_dogs == Some(*r))
            })
            .collect();
        if method == SweepMethod::Fat && !rules.is_empty() {
            out.extend(rules.into_iter().map(|r| Line {
                method,
                rule: Some(r),
            }));
        } else {
            out.push(Line { method, rule: None });
        }
    }
    out
}

/// What a figure against M shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TeamMetric {
    /// The success rate, in %.
    Success,
    /// The mean k_end over the successful runs.
    Steps,
    /// The mean Σ_j J_j over the successful runs.
    Distance,
    /// The mean max_j J_j over the successful runs.
    MaxDistance,
}

impl TeamMetric {
    /// Every metric, in the report's order.
    pub const ALL: [TeamMetric; 4] = [
        TeamMetric::Success,
        TeamMetric::Steps,
        TeamMetric::Distance,
        TeamMetric::MaxDistance,
    ];

    /// The value of the cell `c` (the success rate in %; `None` without a successful run).
    #[must_use]
    pub fn value(self, c: &CellSummary) -> Option<f64> {
        match self {
            TeamMetric::Success => Some(100.0 * c.success_rate),
            TeamMetric::Steps => c.mean_k_end,
            TeamMetric::Distance => c.mean_distance,
            TeamMetric::MaxDistance => c.mean_max_distance,
        }
    }

    /// The figure's file name: `dogs_success.svg`, ….
    #[must_use]
    pub fn file(self) -> &'static str {
        match self {
            TeamMetric::Success => "dogs_success.svg",
            TeamMetric::Steps => "dogs_k_end.svg",
            TeamMetric::Distance => "dogs_distance.svg",
            TeamMetric::MaxDistance => "dogs_max_distance.svg",
        }
    }

    /// The figure's title.
    #[must_use]
    pub fn title(self) -> &'static str {
        match self {
            TeamMetric::Success => "Success rate against the number of dogs M",
            TeamMetric::Steps => "Mean k_end (successful runs) against the number of dogs M",
            TeamMetric::Distance => {
                "Mean team distance, J summed over the dogs (successful runs), against M"
            }
            TeamMetric::MaxDistance => {
                "Mean longest path, the largest J of the dogs (successful runs), against M"
            }
        }
    }

    /// The y axis' label.
    #[must_use]
    pub fn axis(self) -> &'static str {
        match self {
            TeamMetric::Success => "success (%)",
            TeamMetric::Steps => "mean k_end",
            TeamMetric::Distance => "mean Σ J",
            TeamMetric::MaxDistance => "mean max J",
        }
    }

    /// The column's heading in the Markdown tables.
    #[must_use]
    pub fn heading(self) -> &'static str {
        match self {
            TeamMetric::Success => "success (%)",
            TeamMetric::Steps => "mean k_end",
            TeamMetric::Distance => "mean Σ J",
            TeamMetric::MaxDistance => "mean max J",
        }
    }
}

/// The panels of the figures: the (N, ρ) cells of `summary`, N then ρ ascending.
#[must_use]
pub fn panels(summary: &Summary) -> Vec<(usize, f64)> {
    let a = summary.axes();
    a.ns.iter()
        .flat_map(|&n| a.rhos.iter().map(move |&rho| (n, rho)))
        .filter(|&(n, rho)| {
            summary
                .cells()
                .iter()
                .any(|c| c.n == n && c.rho.to_bits() == rho.to_bits())
        })
        .collect()
}

/// The M values of `summary`, ascending.
#[must_use]
pub fn dogs(summary: &Summary) -> Vec<usize> {
    let mut m: Vec<usize> = summary.cells().iter().map(|c| c.team.dogs).collect();
    m.sort_unstable();
    m.dedup();
    m
}

/// The cell of `line` at (`n`, `rho`) with `m` dogs.
#[must_use]
pub fn point<'a>(
    summary: &'a Summary,
    line: &Line,
    n: usize,
    rho: f64,
    m: usize,
) -> Option<&'a CellSummary> {
    summary
        .cells()
        .iter()
        .find(|c| c.n == n && c.rho.to_bits() == rho.to_bits() && c.team.dogs == m && line.holds(c))
}

/// The column names of `dogs_summary.csv`.
/// The configuration and the cell as in the runs CSV ([`HEADER`]), then the team and the statistics.
pub const TEAM_SUMMARY_HEADER: [&str; 29] = [
    HEADER[0],
    HEADER[1],
    HEADER[2],
    HEADER[3],
    HEADER[4],
    HEADER[5],
    HEADER[6],
    HEADER[7],
    HEADER[8],
    HEADER[9],
    HEADER[10],
    HEADER[11],
    "r_init",
    HEADER[12],
    HEADER[13],
    HEADER[14],
    HEADER[15],
    "runs",
    "successes",
    "success_rate",
    "mean_k_end",
    "sd_k_end",
    "mean_distance",
    "sd_distance",
    "mean_max_distance",
    "sd_max_distance",
    "mean_distance_all",
    "mean_route_cost",
    "mean_initial_route_cost",
];

/// `dogs_summary.csv`: one row per (configuration, N, ρ, M, method, FAT rule), in the summary's order; floats in
/// full precision, missing values empty. The statistics over the successful runs, except `mean_distance_all`.
#[must_use]
pub fn team_summary_csv(summary: &Summary) -> String {
    let opt = |v: Option<f64>| v.map_or_else(String::new, |x| x.to_string());
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record(TEAM_SUMMARY_HEADER)
        .expect("writing to memory cannot fail");
    for c in summary.cells() {
        w.write_record(
            config_fields(&c.config).into_iter().chain([
                c.n.to_string(),
                c.rho.to_string(),
                initial_radius(c.n, c.rho).to_string(),
                c.team.dogs.to_string(),
                c.team
                    .flight_combine
                    .map_or_else(String::new, |f| f.name().to_string()),
                c.method.name().to_string(),
                c.team
                    .fat_dogs
                    .map_or_else(String::new, |r| r.name().to_string()),
                c.runs.to_string(),
                c.successes.to_string(),
                c.success_rate.to_string(),
                opt(c.mean_k_end),
                opt(c.sd_k_end),
                opt(c.mean_distance),
                opt(c.sd_distance),
                opt(c.mean_max_distance),
                opt(c.sd_max_distance),
                c.mean_distance_all.to_string(),
                opt(c.mean_route_cost),
                opt(c.mean_initial_route_cost),
            ]),
        )
        .expect("writing to memory cannot fail");
    }
    into_string(w)
}

/// A value in the Markdown tables: the success rate to one decimal, the others to whole numbers; `–` without.
fn cell_text(metric: TeamMetric, v: Option<f64>) -> String {
    match (metric, v) {
        (_, None) => "–".into(),
        (TeamMetric::Success, Some(v)) => format!("{v:.0}"),
        (_, Some(v)) => format!("{v:.0}"),
    }
}

/// The Markdown tables of a team sweep: one per metric, a row per (N, ρ, M), a column per line.
#[must_use]
pub fn team_markdown(summary: &Summary) -> String {
    let lines = lines(summary);
    let ms = dogs(summary);
    let several_rhos = summary.axes().rhos.len() > 1;
    let mut out = String::new();
    for metric in TeamMetric::ALL {
        out.push_str(&format!("### {}\n\n", metric.title()));
        let head: Vec<String> = lines.iter().map(Line::label).collect();
        let cell = if several_rhos { "N, ρ" } else { "N" };
        out.push_str(&format!("| {cell} | M | {} |\n", head.join(" | ")));
        out.push_str(&format!("|---|---:|{}\n", "---:|".repeat(lines.len())));
        for (n, rho) in panels(summary) {
            for &m in &ms {
                let values: Vec<String> = lines
                    .iter()
                    .map(|l| {
                        cell_text(
                            metric,
                            point(summary, l, n, rho, m).and_then(|c| metric.value(c)),
                        )
                    })
                    .collect();
                let at = if several_rhos {
                    format!("{n}, {rho}")
                } else {
                    n.to_string()
                };
                out.push_str(&format!("| {at} | {m} | {} |\n", values.join(" | ")));
            }
        }
        out.push('\n');
    }
    out
}

/// Each method other than FAT against each FAT rule, trial by trial at every (N, ρ, M > 1) both ran: the same
/// flocks, so the comparison carries no flock-to-flock spread ([`super::paired`]): success gains and losses with
/// the exact sign test, and on the trials both succeed the pairs where the method's Σ_j J_j is lower or higher,
/// with the sign test and the ratio of the two means over those pairs.
#[must_use]
pub fn paired_markdown(rows: &[RunRow]) -> String {
    type At = (usize, u64, usize);
    let mut by: HashMap<(At, &'static str, Option<FatDogs>, u32), &RunRow> = HashMap::new();
    let mut cells: Vec<At> = Vec::new();
    let mut methods: Vec<SweepMethod> = Vec::new();
    let mut rules: Vec<FatDogs> = Vec::new();
    for r in rows.iter().filter(|r| !r.team.is_one()) {
        let at = (r.n, r.rho.to_bits(), r.team.dogs);
        by.insert((at, r.method.name(), r.team.fat_dogs, r.trial), r);
        cells.push(at);
        if r.method == SweepMethod::Fat {
            rules.extend(r.team.fat_dogs);
        } else {
            methods.push(r.method);
        }
    }
    cells.sort_unstable();
    cells.dedup();
    methods.sort_by_key(|m| m.index());
    methods.dedup();
    rules.sort_by_key(|r| FatDogs::ALL.iter().position(|x| x == r));
    rules.dedup();
    let several_rhos = cells.iter().any(|c| c.1 != cells[0].1);
    let mut out = String::new();
    for m in &methods {
        for rule in &rules {
            let baseline = Line {
                method: SweepMethod::Fat,
                rule: Some(*rule),
            };
            out.push_str(&format!(
                "### {} against {}, trial by trial\n\n| N | M | trials | successes | gains / losses | p | pairs | \
                 lower / higher Σ J | p | ratio of mean Σ J |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n",
                m.label(),
                baseline.label()
            ));
            for &(n, rho_bits, dogs) in &cells {
                let at = (n, rho_bits, dogs);
                let mut trials: Vec<u32> = by
                    .keys()
                    .filter(|(a, name, _, _)| *a == at && *name == m.name())
                    .map(|k| k.3)
                    .collect();
                trials.sort_unstable();
                let pairs = trials.iter().filter_map(|t| {
                    Some((
                        *by.get(&(at, m.name(), None, *t))?,
                        *by.get(&(at, "fat", Some(*rule), *t))?,
                    ))
                });
                let s: PairedStats = stats(pairs);
                if s.trials == 0 {
                    continue;
                }
                let cell = if several_rhos {
                    format!("{n}, ρ = {}", f64::from_bits(rho_bits))
                } else {
                    n.to_string()
                };
                out.push_str(&format!(
                    "| {cell} | {dogs} | {} | {} / {} | {} / {} | {} | {} | {} / {} | {} | {} |\n",
                    s.trials,
                    s.method_successes,
                    s.baseline_successes,
                    s.gains,
                    s.losses,
                    p_text(s.success_p()),
                    s.pairs,
                    s.lower,
                    s.higher,
                    p_text(s.distance_p()),
                    s.ratio_of_means()
                        .map_or_else(|| "–".to_string(), |r| format!("{r:.2}"))
                ));
            }
            out.push('\n');
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::grid::{Config, Team};
    use crate::experiment::identity::Producer;
    use crate::experiment::record::RunRow;
    use crate::experiment::summary::summarize;
    use crate::params::FlightCombine;
    use crate::route::{Operator, Solver};

    fn row(method: SweepMethod, team: Team, trial: u32, success: bool, j: f64) -> RunRow {
        RunRow {
            config: Config::default(),
            n: 10,
            rho: 0.001,
            method,
            team,
            trial,
            seed: u64::from(trial),
            success,
            k_end: if success { 100 } else { 10_000 },
            distance: j,
            max_distance: j / team.dogs as f64,
            route_cost: None,
            initial_route_cost: None,
            producer: Producer::of_team(&Config::default(), team),
        }
    }

    #[test]
    fn fat_has_a_line_per_rule_and_shares_its_one_dog_point() {
        let fat = SweepMethod::Fat;
        let rev = SweepMethod::Proposed(Solver::paper(Operator::Reverse));
        let two = |r| Team::of(2, FlightCombine::Sum, r);
        let rows = vec![
            row(fat, Team::ONE, 0, true, 900.0),
            row(rev, Team::ONE, 0, true, 300.0),
            row(fat, two(Some(FatDogs::Shared)), 0, false, 2000.0),
            row(fat, two(Some(FatDogs::Partitioned)), 0, true, 800.0),
            row(rev, two(None), 0, true, 400.0),
        ];
        let s = summarize(&rows);
        let ls = lines(&s);
        let labels: Vec<String> = ls.iter().map(Line::label).collect();
        assert_eq!(
            labels,
            ["FAT-shared", "FAT-partitioned", "proposed (Reverse)"]
        );
        assert_eq!(dogs(&s), [1, 2]);
        for l in &ls[..2] {
            let one = point(&s, l, 10, 0.001, 1).unwrap();
            assert_eq!(one.mean_distance, Some(900.0));
        }
        let shared = point(&s, &ls[0], 10, 0.001, 2).unwrap();
        assert_eq!(TeamMetric::Success.value(shared), Some(0.0));
        assert_eq!(TeamMetric::Distance.value(shared), None);
        let part = point(&s, &ls[1], 10, 0.001, 2).unwrap();
        assert_eq!(TeamMetric::MaxDistance.value(part), Some(400.0));
        let md = team_markdown(&s);
        assert!(
            md.contains("| N | M | FAT-shared | FAT-partitioned | proposed (Reverse) |"),
            "{md}"
        );
        assert!(md.contains("| 10 | 2 | – | 800 | 400 |"), "{md}");
        let csv = team_summary_csv(&s);
        assert!(csv.starts_with(&TEAM_SUMMARY_HEADER.join(",")));
        assert_eq!(csv.lines().count(), 1 + 5);
        assert!(
            csv.contains(",2,sum,fat,partitioned,1,1,1,100,,800,,400,"),
            "{csv}"
        );
    }
}
