//! The finished runs of one sweep, collected in whatever order they arrive (a page's workers, rows kept from an
//! interrupted session), checked against the sweep, and written as `sheepdog sweep` writes them.
//!
//! A [`SweepLog`] knows every job of its sweep (in grid order) and which are done. A row is accepted only for
//! its own job (its [`RunKey`] must be the job's); the same row twice is a no-op, and two different results for
//! one run are refused (rows from different code versions). The runs CSV so far ([`SweepLog::csv`]) holds the
//! header and every *released* cell: cells leave a [`GridOrder`] in grid order once all their jobs are done, so
//! the text is always the bytes that `sheepdog sweep` (with the same settings, from scratch) has written by the
//! time it finishes those cells, and the whole file once every job is done. A (cell, method) group gets its
//! [`CellSummary`] when its last trial arrives, so a heatmap of the log shows final values only.

use std::collections::HashMap;

use super::grid::{Job, Shard, Sweep};
use super::heatmap::{Heatmap, Metric};
use super::record::{header_line, write_rows, RunKey, RunRow};
use super::runner::GridOrder;
use super::summary::{summarize, Axes, CellSummary};
use super::{ExperimentError, Result};
use crate::choice::Choice;

/// One (cell, method) of the sweep: its jobs, how many are done, and its summary once all are.
#[derive(Debug, Clone, Default)]
struct Group {
    jobs: Vec<usize>,
    done: usize,
    summary: Option<CellSummary>,
}

/// The finished runs of a sweep (see the module documentation).
#[derive(Debug, Clone)]
pub struct SweepLog {
    sweep: Sweep,
    jobs: Vec<Job>,
    index: HashMap<RunKey, usize>,
    rows: Vec<Option<RunRow>>,
    done: usize,
    order: GridOrder,
    csv: String,
    written: usize,
    /// Per cell index, per method index.
    groups: Vec<Vec<Group>>,
}

/// What [`SweepLog::add`] did with a row.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Added {
    /// A new run: now done.
    New,
    /// The same row was already there.
    Again,
}

impl SweepLog {
    /// An empty log of every job of `sweep`.
    #[must_use]
    pub fn new(sweep: Sweep) -> Self {
        let jobs = sweep.jobs(Shard::WHOLE);
        let config = *sweep.config();
        let index = jobs
            .iter()
            .enumerate()
            .map(|(i, j)| (RunKey::of(&config, j), i))
            .collect();
        let mut groups = vec![vec![Group::default(); sweep.methods().len()]; sweep.cells().len()];
        for (i, j) in jobs.iter().enumerate() {
            groups[j.cell.index][j.method_index].jobs.push(i);
        }
        let order = GridOrder::new(&sweep, &jobs);
        Self {
            rows: vec![None; jobs.len()],
            sweep,
            jobs,
            index,
            done: 0,
            order,
            csv: header_line(),
            written: 0,
            groups,
        }
    }

    /// The sweep.
    #[must_use]
    pub fn sweep(&self) -> &Sweep {
        &self.sweep
    }

    /// Every job, in grid order ([`Sweep::jobs`] of the whole sweep): a job's index here is its number.
    #[must_use]
    pub fn jobs(&self) -> &[Job] {
        &self.jobs
    }

    /// The number of jobs.
    #[must_use]
    pub fn total(&self) -> usize {
        self.jobs.len()
    }

    /// The number of jobs done.
    #[must_use]
    pub fn done(&self) -> usize {
        self.done
    }

    /// Whether every job is done.
    #[must_use]
    pub fn is_complete(&self) -> bool {
        self.done == self.jobs.len()
    }

    /// Whether job `job` is done (`false` for a number beyond the jobs).
    #[must_use]
    pub fn is_done(&self, job: usize) -> bool {
        self.rows.get(job).is_some_and(Option::is_some)
    }

    /// The jobs not done yet, in grid order.
    #[must_use]
    pub fn pending(&self) -> Vec<usize> {
        (0..self.jobs.len())
            .filter(|&j| self.rows[j].is_none())
            .collect()
    }

    /// The number of the job whose key is `key`, if it is one of this sweep's.
    #[must_use]
    pub fn job_of(&self, key: &RunKey) -> Option<usize> {
        self.index.get(key).copied()
    }

    /// Records `row` as the result of job `job`.
    ///
    /// # Errors
    /// [`ExperimentError::Input`] if there is no such job, if the row is not that job's (its key differs), or if
    /// the job already has a different result.
    pub fn add(&mut self, job: usize, row: RunRow) -> Result<Added> {
        let Some(j) = self.jobs.get(job).copied() else {
            return Err(ExperimentError::Input(format!(
                "no job {job}: the sweep has {} jobs",
                self.jobs.len()
            )));
        };
        if row.key() != RunKey::of(self.sweep.config(), &j) {
            return Err(ExperimentError::Input(format!(
                "the row of N = {}, ρ = {}, {} trial {} is not the result of job {job} (N = {}, ρ = {}, {} trial {})",
                row.n,
                row.rho,
                row.method,
                row.trial,
                j.cell.n,
                j.cell.rho,
                j.method,
                j.trial
            )));
        }
        if let Some(old) = &self.rows[job] {
            if *old == row {
                return Ok(Added::Again);
            }
            return Err(ExperimentError::Input(format!(
                "two different results for the same run (N = {}, ρ = {}, {} trial {}): rows from different code \
                 versions",
                row.n, row.rho, row.method, row.trial
            )));
        }
        self.rows[job] = Some(row.clone());
        self.done += 1;
        let group = &mut self.groups[j.cell.index][j.method_index];
        group.done += 1;
        if group.done == group.jobs.len() {
            let rows: Vec<RunRow> = group
                .jobs
                .iter()
                .filter_map(|&i| self.rows[i].clone())
                .collect();
            group.summary = summarize(&rows).cells().first().cloned();
        }
        for cell in self.order.push(&j, row) {
            let mut buf = Vec::new();
            write_rows(&mut buf, &cell.rows).expect("writing to memory cannot fail");
            self.csv
                .push_str(std::str::from_utf8(&buf).expect("the CSV is UTF-8"));
            self.written += cell.rows.len();
        }
        Ok(Added::New)
    }

    /// Records `row` as the result of the job with its key. Returns the job's number, or `None` (and nothing
    /// changes) if the row is not a run of this sweep.
    ///
    /// # Errors
    /// As [`SweepLog::add`], for a run the log already holds with a different result.
    pub fn add_row(&mut self, row: RunRow) -> Result<Option<(usize, Added)>> {
        match self.job_of(&row.key()) {
            Some(job) => Ok(Some((job, self.add(job, row)?))),
            None => Ok(None),
        }
    }

    /// The runs CSV so far: the header and the rows of every cell whose jobs are all done and whose earlier
    /// cells are too, in grid order (the bytes `sheepdog sweep` writes for this sweep, up to that cell).
    #[must_use]
    pub fn csv(&self) -> &str {
        &self.csv
    }

    /// The number of rows in [`SweepLog::csv`].
    #[must_use]
    pub fn written(&self) -> usize {
        self.written
    }

    /// The rows done, in grid order.
    pub fn rows(&self) -> impl Iterator<Item = &RunRow> {
        self.rows.iter().flatten()
    }

    /// (done, total) jobs of the method at `method` (its index in [`Sweep::methods`]) in the cell at `cell`
    /// (its [`super::Cell::index`]); (0, 0) for a method that cannot run on the cell, or indices out of range.
    #[must_use]
    pub fn progress(&self, cell: usize, method: usize) -> (usize, usize) {
        self.groups
            .get(cell)
            .and_then(|g| g.get(method))
            .map_or((0, 0), |g| (g.done, g.jobs.len()))
    }

    /// The summary of a (cell, method) whose trials are all done.
    #[must_use]
    pub fn summary(&self, cell: usize, method: usize) -> Option<&CellSummary> {
        self.groups.get(cell)?.get(method)?.summary.as_ref()
    }

    /// The axes of the sweep as the report orders them: N and ρ ascending, the methods in
    /// [`super::SweepMethod::ALL`] order.
    #[must_use]
    pub fn axes(&self) -> Axes {
        let mut ns = self.sweep.ns().to_vec();
        ns.sort_unstable();
        let mut rhos = self.sweep.rhos().to_vec();
        rhos.sort_by(f64::total_cmp);
        let mut methods = self.sweep.methods().to_vec();
        methods.sort_by_key(|m| m.index());
        Axes { ns, rhos, methods }
    }

    /// The cell index and method index of (N, ρ, method) in this sweep.
    #[must_use]
    pub fn locate(&self, n: usize, rho: f64, method: super::SweepMethod) -> Option<(usize, usize)> {
        let (ni, ri) = (
            self.sweep.ns().iter().position(|&x| x == n)?,
            self.sweep
                .rhos()
                .iter()
                .position(|r| r.to_bits() == rho.to_bits())?,
        );
        let mi = self.sweep.methods().iter().position(|m| *m == method)?;
        Some((ni * self.sweep.rhos().len() + ri, mi))
    }

    /// The heatmap of `metric` over the sweep's axes: a (cell, method) shows its value once all its trials are
    /// done.
    #[must_use]
    pub fn heatmap(&self, metric: Metric) -> Heatmap {
        Heatmap::new(metric, self.axes(), |n, rho, m| {
            let (cell, method) = self.locate(n, rho, m)?;
            self.summary(cell, method)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::grid::{Config, SweepMethod};
    use crate::experiment::record::to_csv_string;
    use crate::experiment::runner::run_job;

    fn small() -> Sweep {
        let config = Config {
            max_steps: 60,
            iterations: 30,
            ..Config::default()
        };
        let methods = vec![
            SweepMethod::parse_with_iterations("reverse", 30).unwrap(),
            SweepMethod::Fat,
            SweepMethod::parse_with_iterations("exact", 30).unwrap(),
        ];
        Sweep::new(config, vec![6, 25], vec![0.002, 0.001], methods, 2).unwrap()
    }

    #[test]
    fn rows_in_any_order_give_the_sequential_csv() {
        let sweep = small();
        let config = *sweep.config();
        let mut log = SweepLog::new(sweep.clone());
        // Exact is skipped at N = 25: 2 cells × 3 methods + 2 cells × 2 methods, 2 trials each.
        assert_eq!(log.total(), 20);
        let rows: Vec<RunRow> = log
            .jobs()
            .iter()
            .map(|j| run_job(&config, j).unwrap())
            .collect();
        let whole = to_csv_string(&rows);
        // Arrival order: every third job first, then the rest, the last cell's before the others.
        let mut order: Vec<usize> = (0..rows.len()).step_by(3).collect();
        let rest: Vec<usize> = (0..rows.len()).filter(|i| i % 3 != 0).collect();
        order.extend(rest.iter().filter(|&&i| i >= 16));
        order.extend(rest.iter().filter(|&&i| i < 16));
        let mut prefixes = 0;
        for (k, &i) in order.iter().enumerate() {
            assert_eq!(log.add(i, rows[i].clone()).unwrap(), Added::New);
            assert_eq!(log.done(), k + 1);
            assert!(
                whole.starts_with(log.csv()),
                "the CSV so far is a prefix of the whole"
            );
            assert_eq!(log.csv().lines().count(), 1 + log.written());
            prefixes += usize::from(log.written() > 0 && !log.is_complete());
        }
        assert!(prefixes > 0);
        assert!(log.is_complete() && log.pending().is_empty());
        assert_eq!(log.csv(), whole);
        // Again: a no-op; a different result or another job's row: refused, nothing changes.
        assert_eq!(log.add(3, rows[3].clone()).unwrap(), Added::Again);
        let mut other = rows[3].clone();
        other.distance += 1.0;
        assert!(log.add(3, other).is_err());
        assert!(log.add(4, rows[3].clone()).is_err());
        assert!(log.add(99, rows[3].clone()).is_err());
        assert_eq!(log.csv(), whole);
    }

    #[test]
    fn groups_summarise_when_complete_and_foreign_rows_are_left_out() {
        let sweep = small();
        let config = *sweep.config();
        let mut log = SweepLog::new(sweep);
        let jobs = log.jobs().to_vec();
        // Cell 0 (N = 6, ρ = 0.002): trials 0 and 1 of reverse are jobs 0 and 3.
        let (c, m) = log.locate(6, 0.002, jobs[0].method).unwrap();
        assert_eq!((c, m, log.progress(c, m)), (0, 0, (0, 2)));
        log.add(0, run_job(&config, &jobs[0]).unwrap()).unwrap();
        assert_eq!(log.progress(0, 0), (1, 2));
        assert!(log.summary(0, 0).is_none());
        let map = log.heatmap(Metric::Success);
        assert!(map.cells.iter().all(|c| c.value.is_none()));
        log.add(3, run_job(&config, &jobs[3]).unwrap()).unwrap();
        let s = log.summary(0, 0).unwrap();
        assert_eq!((s.runs, s.n, s.rho), (2, 6, 0.002));
        let map = log.heatmap(Metric::Success);
        // Panels in canonical order (fat, reverse, exact); reverse's first cell is N = 6, ρ = 0.001 (ascending).
        let names: Vec<&str> = map.axes.methods.iter().map(|m| m.name()).collect();
        assert_eq!(names, ["fat", "reverse", "exact"]);
        assert_eq!(map.axes.rhos, [0.001, 0.002]);
        assert!(map.panel(1)[1].value.is_some());
        assert_eq!(map.cells.iter().filter(|c| c.value.is_some()).count(), 1);
        // Exact at N = 25 has no jobs.
        let (c, m) = log.locate(25, 0.001, jobs[2].method).unwrap();
        assert_eq!(log.progress(c, m), (0, 0));
        // A row of another sweep is not taken.
        let foreign = RunRow {
            trial: 7,
            ..run_job(&config, &jobs[0]).unwrap()
        };
        assert_eq!(log.add_row(foreign).unwrap(), None);
        assert_eq!(log.done(), 2);
    }
}
