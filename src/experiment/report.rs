//! The files of a report (native only): what `sheepdog report` writes for the rows of one sweep configuration
//! ([`report_files`]) and `sheepdog figures` for the single case ([`single_case_files`]). The CLI only writes
//! them; the tests regenerate the committed `www/figures/` folders from them byte for byte.

use super::claims::claims;
use super::grid::SweepMethod;
use super::heatmap::Metric;
use super::markdown::{report_index, table2_markdown};
use super::plot;
use super::record::RunRow;
use super::single::SingleCase;
use super::summary::{configs, summarize, summary_csv};
use super::table2::{table2, table2_csv};
use super::team::{paired_markdown, team_markdown, team_summary_csv, TeamMetric};
use super::{ExperimentError, Result};
use crate::choice::Choice;

/// One file of a report: its name in the output folder, its contents and what it holds.
#[derive(Debug, Clone, PartialEq)]
pub struct ReportFile {
    /// The file name.
    pub name: String,
    /// Its contents.
    pub contents: String,
    /// What it holds, in words (for the index).
    pub description: &'static str,
}

impl ReportFile {
    fn new(name: impl Into<String>, contents: String, description: &'static str) -> Self {
        Self {
            name: name.into(),
            contents,
            description,
        }
    }
}

/// The report of the rows of one configuration (of one dog; with rows of several dogs, [`team_report_files`]):
/// `summary.csv`, the heatmaps and the paper-layout panels of
/// Figures 12 and 13, Table 2 (CSV and Markdown), `claims.md`, with re-planning rows `heatmap_replan.svg`, and
/// the index `README.md` (last).
///
/// # Errors
/// [`ExperimentError::Input`] if `rows` is empty or holds more than one configuration; as [`plot::heatmaps`].
pub fn report_files(rows: &[RunRow]) -> Result<Vec<ReportFile>> {
    if rows.iter().any(|r| !r.team.is_one()) {
        return team_report_files(rows);
    }
    let claims = claims(rows)?;
    let config = configs(rows)
        .first()
        .copied()
        .ok_or_else(|| ExperimentError::Input("no rows to report".into()))?;
    let summary = summarize(rows);
    let t2 = table2();
    let subtitle = format!(
        "{}; {} runs per cell and method",
        config.describe(),
        claims.min_runs
    );
    let files = vec![
        ReportFile::new(
            "summary.csv",
            summary_csv(&summary),
            "per cell and method: success rate, mean and sd of J over successful runs, mean k_end, mean J over \
             all runs, mean W",
        ),
        ReportFile::new(
            "heatmap_success.svg",
            plot::heatmaps(&summary, Metric::Success, &subtitle)?,
            "Figure 12 as heatmaps: success rate, one panel per method, N × ρ",
        ),
        ReportFile::new(
            "heatmap_distance.svg",
            plot::heatmaps(&summary, Metric::Distance, &subtitle)?,
            "Figure 13 as heatmaps: mean J over successful runs, one panel per method, N × ρ",
        ),
        ReportFile::new(
            "figure12_success.svg",
            plot::paper_panels(&summary, Metric::Success, &subtitle)?,
            "Figure 12 in the paper's layout: one panel per N, ρ horizontal, one line per method",
        ),
        ReportFile::new(
            "figure13_distance.svg",
            plot::paper_panels(&summary, Metric::Distance, &subtitle)?,
            "Figure 13 in the paper's layout: one panel per N, ρ horizontal, one line per method",
        ),
        ReportFile::new(
            "table2_initial_radius.csv",
            table2_csv(&t2),
            "Table 2: R_init from eq. 27 against the printed values",
        ),
        ReportFile::new(
            "table2_initial_radius.md",
            table2_markdown(&t2),
            "Table 2 in the paper's layout",
        ),
        ReportFile::new(
            "claims.md",
            claims.to_markdown(),
            "the paper's claims with the measured numbers, the runs behind them and the verdicts",
        ),
    ];
    let mut files = files;
    if !claims.replanning.is_empty() {
        files.push(ReportFile::new(
            "heatmap_replan.svg",
            plot::replan_heatmaps(&claims.replanning, &subtitle)?,
            "the re-planning method against each baseline per cell, trial by trial: success difference and \
             mean paired J ratio",
        ));
    }
    let listed: Vec<(&str, &str)> = files
        .iter()
        .map(|f| (f.name.as_str(), f.description))
        .collect();
    let index = report_index(&config, rows.len(), &listed, &claims);
    files.push(ReportFile::new(
        "README.md",
        index,
        "the index: these files and the verdicts",
    ));
    Ok(files)
}

/// The report of a sweep over several dogs (rows with M > 1; issue 25 item 4): `dogs_summary.csv`, the four
/// figures against M (success, k_end, Σ_j J_j, max_j J_j: one panel per N, one line per method and FAT rule) and
/// the index `README.md` with their tables (last). The paper's claims, heatmaps and Table 2 are of one dog's
/// N × ρ grid and are not written.
///
/// # Errors
/// [`ExperimentError::Input`] if `rows` is empty or mixes flight combines; as [`plot::team_figure`].
pub fn team_report_files(rows: &[RunRow]) -> Result<Vec<ReportFile>> {
    let config = configs(rows)
        .first()
        .copied()
        .ok_or_else(|| ExperimentError::Input("no rows to report".into()))?;
    let mut combines: Vec<&str> = rows
        .iter()
        .filter_map(|r| r.team.flight_combine.map(|c| c.name()))
        .collect();
    combines.sort_unstable();
    combines.dedup();
    if combines.len() > 1 {
        return Err(ExperimentError::Input(format!(
            "the rows mix the flight combines {}: report each sweep on its own",
            combines.join(" and ")
        )));
    }
    let summary = summarize(rows);
    let min_runs = summary.cells().iter().map(|c| c.runs).min().unwrap_or(0);
    let max_runs = summary.cells().iter().map(|c| c.runs).max().unwrap_or(0);
    let runs = if min_runs == max_runs {
        format!("{min_runs} runs per point")
    } else {
        format!("{min_runs}–{max_runs} runs per point")
    };
    let combine = combines.first().copied().unwrap_or("sum");
    let subtitle = format!(
        "model {}, T = {}, RLS iterations {}, dog start {}, flight combine {combine}; {runs}",
        config.model, config.max_steps, config.iterations, config.dog_start
    );
    let mut files = vec![ReportFile::new(
        "dogs_summary.csv",
        team_summary_csv(&summary),
        "per cell, M, method and FAT rule: success rate, and over the successful runs the mean and sd of k_end, \
         of the team's Σ_j J_j and of max_j J_j",
    )];
    for metric in TeamMetric::ALL {
        files.push(ReportFile::new(
            metric.file(),
            plot::team_figure(&summary, metric, &subtitle)?,
            match metric {
                TeamMetric::Success => {
                    "the success rate against M, one panel per N, one line per method"
                }
                TeamMetric::Steps => "mean k_end over the successful runs against M",
                TeamMetric::Distance => {
                    "mean Σ_j J_j (the team's distance) over the successful runs against M"
                }
                TeamMetric::MaxDistance => {
                    "mean max_j J_j (the longest dog's path) over the successful runs against M"
                }
            },
        ));
    }
    let mut index = format!(
        "# Several dogs: a sweep against M\n\n{} runs. Configuration: {}; flight combine {combine}; {runs}.\n\nFAT \
         runs once with one dog (its target rule changes nothing there), so that run is the M = 1 point of both FAT \
         lines (drawn a little apart, as every line is, so that equal values stay visible). k_end and the distances \
         are means over the successful runs; `–`: not run, or no successful run.\n\n| file | what |\n|---|---|\n",
        rows.len(),
        config.describe()
    );
    for f in &files {
        index.push_str(&format!(
            "| [`{}`]({}) | {} |\n",
            f.name, f.name, f.description
        ));
    }
    index.push_str("\n## The numbers\n\n");
    index.push_str(&team_markdown(&summary));
    let paired = paired_markdown(rows);
    if !paired.is_empty() {
        index.push_str(
            "## Trial by trial\n\nThe same flocks under two lines: successes (the method's / FAT's), gains and \
             losses (trials only one of them succeeds in) with the exact sign test's p; on the pairs (trials both \
             succeed in), how many the method's Σ J is lower or higher, the sign test's p and the ratio of the two \
             mean Σ J over those pairs.\n\n",
        );
        index.push_str(&paired);
    }
    files.push(ReportFile::new(
        "README.md",
        index.trim_end().to_string() + "\n",
        "the index: these files and the tables",
    ));
    Ok(files)
}

/// The single-case figures of section 4.2: `route_<operator>.svg` (Figures 3–5), `convergence.svg` (Figure 6),
/// `trajectory_<method>.svg` (Figure 11) and `single_case.md`.
///
/// # Errors
/// As the figures of [`plot`].
pub fn single_case_files(case: &SingleCase) -> Result<Vec<ReportFile>> {
    let mut files = Vec::new();
    for (i, op) in case.operators.iter().enumerate() {
        files.push(ReportFile::new(
            format!("route_{}.svg", op.operator),
            plot::route_figure(case, i)?,
            "the route design with one operator (Figures 3–5)",
        ));
    }
    files.push(ReportFile::new(
        "convergence.svg",
        plot::convergence_figure(case)?,
        "W(π) per iteration for every operator (Figure 6)",
    ));
    for (i, run) in case.runs.iter().enumerate() {
        files.push(ReportFile::new(
            format!("trajectory_{}.svg", run.method),
            plot::trajectory_figure(case, i)?,
            if run.method == SweepMethod::Fat {
                "the dog's trajectory with FAT (Figure 11)"
            } else {
                "the dog's trajectory with the proposed method (Figure 11)"
            },
        ));
    }
    files.push(ReportFile::new(
        "single_case.md",
        case.to_markdown(),
        "the single case's numbers beside the paper's",
    ));
    Ok(files)
}
