//! Per-cell statistics, Table 2, and the paper's claims measured on a sweep.

use std::collections::HashMap;
use std::fmt::Write as _;

use super::grid::method_rank;
use super::record::{ConfigKey, RunKey, RunRow};
use super::{ExperimentError, Result};
use crate::params::initial_radius;

/// The statistics of one (configuration, cell, method).
#[derive(Debug, Clone, PartialEq)]
pub struct CellSummary {
    /// The configuration columns.
    pub config: ConfigKey,
    /// N.
    pub n: usize,
    /// ρ.
    pub rho: f64,
    /// The method's name.
    pub method: String,
    /// Runs.
    pub runs: usize,
    /// Successful runs.
    pub successes: usize,
    /// successes / runs.
    pub success_rate: f64,
    /// Mean J over the successful runs (`None` without any).
    pub mean_distance: Option<f64>,
    /// Sample standard deviation (n − 1) of J over the successful runs (`None` with fewer than two).
    pub sd_distance: Option<f64>,
    /// Mean k_end over the successful runs.
    pub mean_k_end: Option<f64>,
    /// Mean J over all runs (a censored run counts its J at T).
    pub mean_distance_all: f64,
    /// Mean W(π_opt) (proposed only).
    pub mean_route_cost: Option<f64>,
    /// Mean W(π_ini) (proposed only).
    pub mean_initial_route_cost: Option<f64>,
}

/// The column names of the summary CSV.
pub const SUMMARY_HEADER: [&str; 19] = [
    "model",
    "switch",
    "nearest",
    "max_steps",
    "iterations",
    "base_seed",
    "n",
    "rho",
    "r_init",
    "method",
    "runs",
    "successes",
    "success_rate",
    "mean_distance",
    "sd_distance",
    "mean_k_end",
    "mean_distance_all",
    "mean_route_cost",
    "mean_initial_route_cost",
];

fn mean(xs: &[f64]) -> Option<f64> {
    (!xs.is_empty()).then(|| xs.iter().sum::<f64>() / xs.len() as f64)
}

fn sample_sd(xs: &[f64]) -> Option<f64> {
    if xs.len() < 2 {
        return None;
    }
    let m = mean(xs)?;
    let ss: f64 = xs.iter().map(|x| (x - m) * (x - m)).sum();
    Some((ss / (xs.len() - 1) as f64).sqrt())
}

/// Drops exact duplicate rows (the same run read twice, e.g. a shard concatenated twice) and returns the rows
/// left with the number dropped.
///
/// # Errors
/// [`ExperimentError::Input`] if two rows share a key but differ in their results (files from different code
/// versions mixed, or a corrupt file).
pub fn dedupe(rows: Vec<RunRow>) -> Result<(Vec<RunRow>, usize)> {
    let mut seen: HashMap<RunKey, usize> = HashMap::with_capacity(rows.len());
    let mut out: Vec<RunRow> = Vec::with_capacity(rows.len());
    let mut dropped = 0;
    for r in rows {
        let key = r.key();
        if let Some(&i) = seen.get(&key) {
            if out[i] != r {
                return Err(ExperimentError::Input(format!(
                    "two different results for the same run ({}, N = {}, ρ = {}, {} trial {}): the files mix \
                     code versions",
                    r.config, r.n, r.rho, r.method, r.trial
                )));
            }
            dropped += 1;
        } else {
            seen.insert(key, out.len());
            out.push(r);
        }
    }
    Ok((out, dropped))
}

/// The statistics per (configuration, N, ρ, method), sorted by configuration, N, ρ and method (in
/// [`super::grid::METHOD_ORDER`]). Rows are taken as given (see [`dedupe`]); within a group they are summed in
/// trial order, so the result does not depend on the order of the file.
pub fn summarize(rows: &[RunRow]) -> Vec<CellSummary> {
    let mut groups: HashMap<(&ConfigKey, usize, u64, &str), Vec<&RunRow>> = HashMap::new();
    for r in rows {
        groups
            .entry((&r.config, r.n, r.rho.to_bits(), r.method.as_str()))
            .or_default()
            .push(r);
    }
    let mut out: Vec<CellSummary> = groups
        .into_values()
        .map(|mut rs| {
            rs.sort_by_key(|r| r.trial);
            let first = rs[0];
            let ok: Vec<&RunRow> = rs.iter().copied().filter(|r| r.success).collect();
            let j_ok: Vec<f64> = ok.iter().map(|r| r.distance).collect();
            let k_ok: Vec<f64> = ok.iter().map(|r| f64::from(r.k_end)).collect();
            let j_all: Vec<f64> = rs.iter().map(|r| r.distance).collect();
            let w: Vec<f64> = rs.iter().filter_map(|r| r.route_cost).collect();
            let w0: Vec<f64> = rs.iter().filter_map(|r| r.initial_route_cost).collect();
            CellSummary {
                config: first.config.clone(),
                n: first.n,
                rho: first.rho,
                method: first.method.clone(),
                runs: rs.len(),
                successes: ok.len(),
                success_rate: ok.len() as f64 / rs.len() as f64,
                mean_distance: mean(&j_ok),
                sd_distance: sample_sd(&j_ok),
                mean_k_end: mean(&k_ok),
                mean_distance_all: mean(&j_all).unwrap_or(f64::NAN),
                mean_route_cost: mean(&w),
                mean_initial_route_cost: mean(&w0),
            }
        })
        .collect();
    out.sort_by(|a, b| {
        a.config
            .cmp(&b.config)
            .then(a.n.cmp(&b.n))
            .then(a.rho.total_cmp(&b.rho))
            .then(method_rank(&a.method).cmp(&method_rank(&b.method)))
            .then(a.method.cmp(&b.method))
    });
    out
}

/// The summary CSV (header and one row per [`CellSummary`]); floats in full precision, missing values empty.
pub fn summary_csv(summaries: &[CellSummary]) -> String {
    let opt = |v: Option<f64>| v.map_or_else(String::new, |x| x.to_string());
    let mut s = SUMMARY_HEADER.join(",");
    s.push('\n');
    for c in summaries {
        let fields = [
            c.config.model.clone(),
            c.config.switch.clone(),
            c.config.nearest.clone(),
            c.config.max_steps.to_string(),
            c.config.iterations.to_string(),
            c.config.base_seed.to_string(),
            c.n.to_string(),
            c.rho.to_string(),
            initial_radius(c.n, c.rho).to_string(),
            c.method.clone(),
            c.runs.to_string(),
            c.successes.to_string(),
            c.success_rate.to_string(),
            opt(c.mean_distance),
            opt(c.sd_distance),
            opt(c.mean_k_end),
            c.mean_distance_all.to_string(),
            opt(c.mean_route_cost),
            opt(c.mean_initial_route_cost),
        ];
        s.push_str(&fields.join(","));
        s.push('\n');
    }
    s
}

/// The distinct configurations among `rows`, sorted.
pub fn configs(rows: &[RunRow]) -> Vec<ConfigKey> {
    let mut c: Vec<ConfigKey> = rows.iter().map(|r| r.config.clone()).collect();
    c.sort();
    c.dedup();
    c
}

/// Formats `x` to 4 significant figures (`72.84`, `103.0`, `0.001200`).
pub fn sig4(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let mut decimals = 3 - x.abs().log10().floor() as i32;
    loop {
        let s = format!("{:.*}", decimals.max(0) as usize, x);
        let digits = s
            .trim_start_matches(['-', '0', '.'])
            .chars()
            .filter(char::is_ascii_digit)
            .count();
        if digits > 4 && decimals > 0 {
            decimals -= 1; // rounding carried into a new leading digit (9.9996 → 10.000)
            continue;
        }
        return s;
    }
}

/// Table 2 of the paper as printed: rows ρ, columns N = 10 … 50.
pub const TABLE2_PRINTED: [(f64, [f64; 5]); 5] = [
    (0.0006, [72.84, 103.0, 126.2, 145.7, 162.9]),
    (0.0008, [63.08, 89.21, 109.3, 126.2, 141.0]),
    (0.0010, [56.42, 79.79, 97.72, 112.8, 126.2]),
    (0.0012, [51.50, 72.84, 89.21, 103.0, 115.2]),
    (0.0014, [47.68, 67.43, 82.59, 95.47, 106.6]),
];

/// One entry of Table 2: eq. 27 against the printed value.
#[derive(Debug, Clone, PartialEq)]
pub struct Table2Entry {
    /// ρ.
    pub rho: f64,
    /// N.
    pub n: usize,
    /// R_init = √(N / (π ρ)).
    pub r_init: f64,
    /// The value printed in the paper.
    pub printed: f64,
    /// Whether eq. 27 to 4 significant figures equals the printed value.
    pub matches: bool,
}

/// Table 2 recomputed from eq. 27, entry by entry against the paper's printed values.
pub fn table2() -> Vec<Table2Entry> {
    let mut out = Vec::new();
    for (rho, row) in TABLE2_PRINTED {
        for (n, printed) in [10, 20, 30, 40, 50].into_iter().zip(row) {
            let r = initial_radius(n, rho);
            let matches = sig4(r).parse::<f64>().is_ok_and(|v| v == printed);
            out.push(Table2Entry {
                rho,
                n,
                r_init: r,
                printed,
                matches,
            });
        }
    }
    out
}

/// Table 2 as CSV: `rho,n,r_init,r_init_4sf,printed,matches`.
pub fn table2_csv(t: &[Table2Entry]) -> String {
    let mut s = String::from("rho,n,r_init,r_init_4sf,printed,matches\n");
    for e in t {
        let _ = writeln!(
            s,
            "{},{},{},{},{},{}",
            e.rho,
            e.n,
            e.r_init,
            sig4(e.r_init),
            e.printed,
            e.matches
        );
    }
    s
}

/// Table 2 as a Markdown table in the paper's layout (rows ρ, columns N), mismatches marked.
pub fn table2_markdown(t: &[Table2Entry]) -> String {
    let mut s = String::from(
        "# Table 2: R_init = sqrt(N / (pi rho)) (eq. 27), to 4 significant figures\n\n\
         | ρ \\ N | 10 | 20 | 30 | 40 | 50 |\n|---|---|---|---|---|---|\n",
    );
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

/// Success rates of one method over the cells.
#[derive(Debug, Clone, PartialEq)]
pub struct SuccessStats {
    /// The method.
    pub method: String,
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
}

/// J of one proposed method relative to FAT, per N (averaged over ρ).
#[derive(Debug, Clone, PartialEq)]
pub struct RatioRow {
    /// The proposed method (its solver's name).
    pub method: String,
    /// Per N: the mean over ρ of mean J(method) / mean J(FAT), both over successful runs.
    pub success_means: Vec<Option<f64>>,
    /// Per N: the mean over ρ of mean J(method) / mean J(FAT), both over all runs (censored J at T).
    pub all_runs: Vec<Option<f64>>,
    /// Per N: the mean of J(method) / J(FAT) over the trials where both succeeded (the same flock).
    pub paired: Vec<Option<f64>>,
    /// Cells with N above the smallest where both have a mean J (successful runs).
    pub cells_compared: usize,
    /// Of those, the cells where mean J(method) < mean J(FAT).
    pub cells_below_fat: usize,
}

/// One proposed method's standing among the operators.
#[derive(Debug, Clone, PartialEq)]
pub struct OperatorStanding {
    /// The method.
    pub method: String,
    /// The mean over cells of the cell's mean J (successful runs).
    pub mean_distance: Option<f64>,
    /// The mean of the cell's mean J over the common cells (where every proposed method has a mean J), so that
    /// the methods are compared on the same cells.
    pub mean_distance_common: Option<f64>,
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
    pub config: ConfigKey,
    /// The N values (ascending).
    pub ns: Vec<usize>,
    /// The ρ values (ascending).
    pub rhos: Vec<f64>,
    /// Runs per cell and method (the smallest count seen).
    pub min_runs: usize,
    /// Claim 1: success per method.
    pub success: Vec<SuccessStats>,
    /// Claim 2: J relative to FAT per N (empty without FAT rows).
    pub ratios: Vec<RatioRow>,
    /// Claim 3: the proposed methods ranked by mean J over the common cells (best first).
    pub ranking: Vec<OperatorStanding>,
    /// The number of common cells of the ranking.
    pub common_cells: usize,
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
    let summaries = summarize(rows);
    let mut ns: Vec<usize> = summaries.iter().map(|c| c.n).collect();
    ns.sort_unstable();
    ns.dedup();
    let mut rhos: Vec<f64> = summaries.iter().map(|c| c.rho).collect();
    rhos.sort_by(f64::total_cmp);
    rhos.dedup();
    let mut methods: Vec<String> = summaries.iter().map(|c| c.method.clone()).collect();
    methods.sort_by(|a, b| method_rank(a).cmp(&method_rank(b)).then(a.cmp(b)));
    methods.dedup();
    let cell = |n: usize, rho: f64, m: &str| {
        summaries
            .iter()
            .find(|c| c.n == n && c.rho.to_bits() == rho.to_bits() && c.method == m)
    };

    let success = methods
        .iter()
        .map(|m| {
            let rates: Vec<f64> = summaries
                .iter()
                .filter(|c| &c.method == m)
                .map(|c| c.success_rate)
                .collect();
            SuccessStats {
                method: m.clone(),
                min: rates.iter().copied().fold(f64::INFINITY, f64::min),
                mean: mean(&rates).unwrap_or(f64::NAN),
                max: rates.iter().copied().fold(f64::NEG_INFINITY, f64::max),
                cells_below_95: rates.iter().filter(|&&r| r < 0.95).count(),
                cells: rates.len(),
            }
        })
        .collect();

    let proposed: Vec<&String> = methods.iter().filter(|m| m.as_str() != "fat").collect();
    let mut ratios = Vec::new();
    if methods.iter().any(|m| m == "fat") {
        // Paired J by (n, rho bits, trial) for FAT.
        let fat: HashMap<(usize, u64, u32), &RunRow> = rows
            .iter()
            .filter(|r| r.method == "fat")
            .map(|r| ((r.n, r.rho.to_bits(), r.trial), r))
            .collect();
        for m in &proposed {
            let mut success_means = Vec::new();
            let mut all_runs = Vec::new();
            let mut paired = Vec::new();
            let (mut cells_compared, mut cells_below_fat) = (0, 0);
            for &n in &ns {
                let mut a = Vec::new();
                let mut b = Vec::new();
                for &rho in &rhos {
                    if let (Some(p), Some(f)) = (cell(n, rho, m), cell(n, rho, "fat")) {
                        if let (Some(jp), Some(jf)) = (p.mean_distance, f.mean_distance) {
                            a.push(jp / jf);
                            if n > ns[0] {
                                cells_compared += 1;
                                cells_below_fat += usize::from(jp < jf);
                            }
                        }
                        b.push(p.mean_distance_all / f.mean_distance_all);
                    }
                }
                let pairs: Vec<f64> = rows
                    .iter()
                    .filter(|r| r.method == **m && r.n == n && r.success)
                    .filter_map(|r| {
                        fat.get(&(r.n, r.rho.to_bits(), r.trial))
                            .filter(|f| f.success)
                            .map(|f| r.distance / f.distance)
                    })
                    .collect();
                success_means.push(mean(&a));
                all_runs.push(mean(&b));
                paired.push(mean(&pairs));
            }
            ratios.push(RatioRow {
                method: (*m).clone(),
                success_means,
                all_runs,
                paired,
                cells_compared,
                cells_below_fat,
            });
        }
    }

    // The cells where every proposed method has a mean J: the ranking compares the methods on these.
    let common: Vec<(usize, f64)> = ns
        .iter()
        .flat_map(|&n| rhos.iter().map(move |&rho| (n, rho)))
        .filter(|&(n, rho)| {
            !proposed.is_empty()
                && proposed
                    .iter()
                    .all(|m| cell(n, rho, m).is_some_and(|c| c.mean_distance.is_some()))
        })
        .collect();
    let mut ranking: Vec<OperatorStanding> = proposed
        .iter()
        .map(|m| {
            let jc: Vec<f64> = common
                .iter()
                .filter_map(|&(n, rho)| cell(n, rho, m).and_then(|c| c.mean_distance))
                .collect();
            let cs: Vec<&CellSummary> = summaries.iter().filter(|c| &c.method == *m).collect();
            let j: Vec<f64> = cs.iter().filter_map(|c| c.mean_distance).collect();
            let w: Vec<f64> = cs.iter().filter_map(|c| c.mean_route_cost).collect();
            let s: Vec<f64> = cs.iter().map(|c| c.success_rate).collect();
            let best = cs
                .iter()
                .filter(|c| {
                    c.mean_distance.is_some_and(|jc| {
                        proposed.iter().all(|o| {
                            cell(c.n, c.rho, o)
                                .and_then(|oc| oc.mean_distance)
                                .map_or(true, |jo| jc <= jo)
                        })
                    })
                })
                .count();
            OperatorStanding {
                method: (*m).clone(),
                mean_distance: mean(&j),
                mean_distance_common: mean(&jc),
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
    let min_runs = summaries.iter().map(|c| c.runs).min().unwrap_or(0);
    Ok(Claims {
        config: cfgs[0].clone(),
        ns,
        rhos,
        min_runs,
        success,
        ratios,
        ranking,
        common_cells: common.len(),
    })
}

fn pct(x: f64) -> String {
    format!("{:.1} %", 100.0 * x)
}

fn opt3(x: Option<f64>) -> String {
    x.map_or_else(|| "—".to_string(), |v| format!("{v:.3}"))
}

fn opt0(x: Option<f64>) -> String {
    x.map_or_else(|| "—".to_string(), |v| format!("{v:.0}"))
}

impl Claims {
    /// Claim 1 holds ("high, almost 100 %"): for every method the mean success over the cells is at least 95 %
    /// and no cell is below 90 %.
    pub fn success_near_100(&self) -> bool {
        self.success.iter().all(|s| s.mean >= 0.95 && s.min >= 0.90)
    }

    /// Claim 2a for `method`: at the smallest N its J is within ±10 % of FAT's (successful-run means).
    pub fn equal_at_smallest_n(&self, method: &str) -> Option<bool> {
        let r = self.ratios.iter().find(|r| r.method == method)?;
        r.success_means
            .first()
            .copied()
            .flatten()
            .map(|x| (0.9..=1.1).contains(&x))
    }

    /// Claim 2b for `method` ("as N increases, the distance is smaller for the proposed method, regardless of
    /// ρ"): mean J below FAT's in every cell with N above the smallest where both are measured, and the
    /// ρ-averaged ratio lower at the largest N than at the smallest. `None` if nothing is comparable.
    pub fn smaller_as_n_grows(&self, method: &str) -> Option<bool> {
        let r = self.ratios.iter().find(|r| r.method == method)?;
        if r.cells_compared == 0 {
            return None;
        }
        let first = r.success_means.first().copied().flatten()?;
        let last = r.success_means.last().copied().flatten()?;
        Some(r.cells_below_fat == r.cells_compared && last < first)
    }

    /// Whether the ρ-averaged ratio of `method` to FAT falls at every step of N (`None` if a value is missing).
    pub fn strictly_falling(&self, method: &str) -> Option<bool> {
        let r = self.ratios.iter().find(|r| r.method == method)?;
        let v: Option<Vec<f64>> = r.success_means.iter().copied().collect();
        Some(v?.windows(2).all(|w| w[1] < w[0]))
    }

    /// Claim 3 holds: Reverse has the lowest mean J among the paper's RLS operators (Reverse, Exchange, Jump;
    /// the stronger solvers, if present, are ranked but not part of the claim). `None` without Reverse and at
    /// least one other operator.
    pub fn reverse_best(&self) -> Option<bool> {
        let ops: Vec<&OperatorStanding> = self
            .ranking
            .iter()
            .filter(|s| ["reverse", "exchange", "jump"].contains(&s.method.as_str()))
            .collect();
        if ops.len() < 2 || !ops.iter().any(|s| s.method == "reverse") {
            return None;
        }
        Some(ops[0].method == "reverse")
    }

    /// One line per claim (and per proposed method where the claim is per method): its label and its verdict
    /// with the key number, e.g. `("2a. J(reverse) ≈ J(FAT) at N = 10", "not confirmed (ratio 0.401)")`.
    pub fn verdicts(&self) -> Vec<(String, String)> {
        let word = |b: Option<bool>| match b {
            Some(true) => "confirmed",
            Some(false) => "not confirmed",
            None => "not measurable",
        };
        let mut out = Vec::new();
        let lowest = self
            .success
            .iter()
            .min_by(|a, b| a.mean.total_cmp(&b.mean))
            .map_or(String::new(), |m| {
                format!(
                    " (lowest: {} mean {}, min {})",
                    m.method,
                    pct(m.mean),
                    pct(m.min)
                )
            });
        out.push((
            "1. success ≈ 100 % for all methods".to_string(),
            format!("{}{lowest}", word(Some(self.success_near_100()))),
        ));
        if let Some(fat) = self.success.iter().find(|m| m.method == "fat") {
            for m in self.success.iter().filter(|m| m.method != "fat") {
                out.push((
                    format!("1b. {} fails less often than FAT", m.method),
                    format!(
                        "{} ({} vs {})",
                        word(Some(m.mean > fat.mean)),
                        pct(m.mean),
                        pct(fat.mean)
                    ),
                ));
            }
        }
        let n0 = self.ns.first().copied().unwrap_or(0);
        for r in &self.ratios {
            out.push((
                format!("2a. J({}) ≈ J(FAT) at N = {n0}", r.method),
                format!(
                    "{} (ratio {})",
                    word(self.equal_at_smallest_n(&r.method)),
                    opt3(r.success_means.first().copied().flatten())
                ),
            ));
            out.push((
                format!("2b. J({}) < J(FAT) for larger N, whatever ρ", r.method),
                format!(
                    "{} ({} of {} cells below FAT; ratio at N = {}: {})",
                    word(self.smaller_as_n_grows(&r.method)),
                    r.cells_below_fat,
                    r.cells_compared,
                    self.ns.last().copied().unwrap_or(0),
                    opt3(r.success_means.last().copied().flatten())
                ),
            ));
        }
        let order: Vec<&str> = self.ranking.iter().map(|o| o.method.as_str()).collect();
        out.push((
            "3. Reverse is the best operator".to_string(),
            format!(
                "{} (order by mean J: {})",
                word(self.reverse_best()),
                order.join(" < ")
            ),
        ));
        out
    }

    /// The claims as Markdown: the numbers, the criterion and the verdict of each.
    pub fn to_markdown(&self) -> String {
        let yes = |b: Option<bool>| match b {
            Some(true) => "**confirmed**",
            Some(false) => "**not confirmed**",
            None => "not measurable",
        };
        let mut s = String::new();
        let _ = writeln!(s, "# The paper's claims, measured\n");
        let _ = writeln!(s, "Configuration: {}.", self.config);
        let _ = writeln!(
            s,
            "Grid: N ∈ {:?}, ρ ∈ {:?}; at least {} runs per cell and method.\n",
            self.ns, self.rhos, self.min_runs
        );

        let _ = writeln!(s, "## 1. Success ≈ 100 % for all methods\n");
        let _ = writeln!(s, "Criterion (\"high, almost 100 %\"): for every method, the mean over the cells ≥ 95 % and no cell \
             below 90 %.\n");
        let _ = writeln!(
            s,
            "| method | min | mean | max | cells < 95 % |\n|---|---|---|---|---|"
        );
        for m in &self.success {
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {} of {} |",
                m.method,
                pct(m.min),
                pct(m.mean),
                pct(m.max),
                m.cells_below_95,
                m.cells
            );
        }
        let _ = writeln!(s, "\nVerdict: {}.\n", yes(Some(self.success_near_100())));

        if let Some(fat) = self.success.iter().find(|m| m.method == "fat") {
            let _ = writeln!(
                s,
                "## 1b. The proposed method reduces the failure rate (abstract)\n"
            );
            let _ = writeln!(
                s,
                "Criterion: mean success over the cells above FAT's ({}).\n",
                pct(fat.mean)
            );
            for m in self.success.iter().filter(|m| m.method != "fat") {
                let _ = writeln!(
                    s,
                    "* {}: {} → {}",
                    m.method,
                    pct(m.mean),
                    yes(Some(m.mean > fat.mean))
                );
            }
            s.push('\n');
        }

        let _ = writeln!(
            s,
            "## 2. J(proposed) ≈ J(FAT) at N = 10, increasingly smaller as N grows\n"
        );
        if self.ratios.is_empty() {
            let _ = writeln!(s, "No FAT rows: not measurable.\n");
        } else {
            let _ = writeln!(
                s,
                "J(proposed) / J(FAT) per N, the mean over ρ of the cells' ratio of mean J over successful runs \
                 (in brackets: over all runs, censored J counted at T; and paired, the mean of J_p / J_FAT over \
                 the trials where both succeeded on the same flock).\n\
                 Criterion 2a (\"almost the same at N = 10\"): the ratio within ±10 % at the smallest N. \
                 Criterion 2b (\"as N increases, smaller for the proposed method, regardless of ρ\"): mean J below \
                 FAT's in every cell with N above the smallest where both are measured, and the ratio lower at \
                 the largest N than at the smallest. Columns: cells of 2b below FAT / compared; whether the ratio \
                 falls at every step of N.\n"
            );
            let _ = write!(s, "| method |");
            for n in &self.ns {
                let _ = write!(s, " N = {n} |");
            }
            let _ = writeln!(s, " cells below FAT | falls at every step | 2a | 2b |");
            let _ = writeln!(s, "|---|{}---|---|---|---|", "---|".repeat(self.ns.len()));
            for r in &self.ratios {
                let _ = write!(s, "| {} |", r.method);
                for i in 0..self.ns.len() {
                    let _ = write!(
                        s,
                        " {} ({}; {}) |",
                        opt3(r.success_means[i]),
                        opt3(r.all_runs[i]),
                        opt3(r.paired[i])
                    );
                }
                let falling = match self.strictly_falling(&r.method) {
                    Some(true) => "yes",
                    Some(false) => "no",
                    None => "—",
                };
                let _ = writeln!(
                    s,
                    " {} of {} | {falling} | {} | {} |",
                    r.cells_below_fat,
                    r.cells_compared,
                    yes(self.equal_at_smallest_n(&r.method)),
                    yes(self.smaller_as_n_grows(&r.method))
                );
            }
            let _ = writeln!(
                s,
                "\n— : no cell of that N where both FAT and the method have a successful run (so no mean J to \
                 compare); 2b is then not measurable at the largest N.\n"
            );
        }

        let _ = writeln!(s, "## 3. Reverse is the best operator\n");
        let _ = writeln!(
            s,
            "The proposed methods ranked by the mean of the cells' mean J (successful runs) over the {} cells \
             where every one of them has a mean (so all are compared on the same cells); also the mean over \
             all their cells, the planned route's cost W, the success rate, and the cells where each has the \
             lowest mean J. Criterion: Reverse first among Reverse, Exchange and Jump.\n",
            self.common_cells
        );
        let _ = writeln!(
            s,
            "| rank | method | mean J (common cells) | mean J (all its cells) | mean W(π_opt) | mean success | \
             cells with lowest J |"
        );
        let _ = writeln!(s, "|---|---|---|---|---|---|---|");
        for (i, o) in self.ranking.iter().enumerate() {
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {} | {} | {} of {} |",
                i + 1,
                o.method,
                opt0(o.mean_distance_common),
                opt0(o.mean_distance),
                opt3(o.mean_route_cost),
                pct(o.mean_success),
                o.cells_best_distance,
                self.ns.len() * self.rhos.len()
            );
        }
        let _ = writeln!(s, "\nVerdict: {}.", yes(self.reverse_best()));
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn four_significant_figures() {
        assert_eq!(sig4(72.8366), "72.84");
        assert_eq!(sig4(103.0), "103.0");
        assert_eq!(sig4(102.99), "103.0");
        assert_eq!(sig4(97.7205), "97.72");
        assert_eq!(sig4(9.99996), "10.00");
        assert_eq!(sig4(0.0012), "0.001200");
        assert_eq!(sig4(1234.6), "1235");
        assert_eq!(sig4(12345.6), "12346");
    }

    #[test]
    fn table2_matches_but_one() {
        let t = table2();
        assert_eq!(t.len(), 25);
        let bad: Vec<_> = t
            .iter()
            .filter(|e| !e.matches)
            .map(|e| (e.n, e.rho))
            .collect();
        assert_eq!(
            bad,
            vec![(40, 0.0014)],
            "the paper's one slip: 95.37 printed as 95.47"
        );
    }
}
