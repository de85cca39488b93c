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
use super::{ExperimentError, Result};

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

/// The report of the rows of one configuration: `summary.csv`, the heatmaps and the paper-layout panels of
/// Figures 12 and 13, Table 2 (CSV and Markdown), `claims.md`, with re-planning rows `heatmap_replan.svg`, and
/// the index `README.md` (last).
///
/// # Errors
/// [`ExperimentError::Input`] if `rows` is empty or holds more than one configuration; as [`plot::heatmaps`].
pub fn report_files(rows: &[RunRow]) -> Result<Vec<ReportFile>> {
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
