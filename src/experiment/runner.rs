//! Running a sweep's jobs: one job ([`run_job`]), the jobs still to run ([`pending_jobs`]), and putting
//! finished runs back in grid order ([`GridOrder`]).
//!
//! This part compiles for `wasm32`: a page that runs the jobs in Web Workers, in whatever order they finish,
//! feeds their rows to a [`GridOrder`] and writes the cells it releases with [`super::record::write_rows`],
//! which gives exactly the bytes of `sheepdog sweep`. The native, parallel runner is [`super::run_sweep`].

use std::collections::HashSet;

use super::grid::{Config, Job, Shard, Sweep};
use super::record::{RunKey, RunRow};
use super::Result;
use crate::world::World;

/// Runs one job: builds the world of (N, ρ, team, method, seed) under `config` and runs it to success or T.
///
/// # Errors
/// [`super::ExperimentError::Model`] if the model refuses the run (invalid parameters, a solver limit).
pub fn run_job(config: &Config, job: &Job) -> Result<RunRow> {
    let params = config.team_params(job.cell.n, job.cell.rho, job.team);
    let method = config.method(&job.method);
    let mut world = World::new(params, &method, job.seed)?;
    let summary = world.run();
    let max_distance = world.dogs().max_distance();
    Ok(RunRow::from_run(
        config,
        job,
        &summary,
        max_distance,
        world.plan(),
    ))
}

/// The jobs of `sweep` in `shard` whose keys are not in `done`, in grid order.
#[must_use]
pub fn pending_jobs(sweep: &Sweep, shard: Shard, done: &HashSet<RunKey>) -> Vec<Job> {
    let config = sweep.config();
    sweep
        .jobs(shard)
        .into_iter()
        .filter(|j| !done.contains(&RunKey::of(config, j)))
        .collect()
}

/// The rows of one cell, complete and in order (by trial, then method as listed).
#[derive(Debug, Clone, PartialEq)]
pub struct CellRows {
    /// The cell's index in grid order ([`super::Cell::index`]).
    pub cell: usize,
    /// Its rows.
    pub rows: Vec<RunRow>,
}

/// Puts the rows of finished jobs back in grid order, whatever order the jobs finish in.
///
/// Built from the jobs to run (e.g. [`pending_jobs`]), it buffers the rows of each cell until every job of the
/// cell has finished, then releases whole cells in grid order (cells by index; inside a cell by trial, then
/// method as listed). Writing the released cells one after the other gives the bytes of an uninterrupted,
/// sequential run of those jobs; only the cells in flight are buffered.
#[derive(Debug, Clone)]
pub struct GridOrder {
    /// Per cell index: the buffered rows with (trial, slot), and the jobs still to finish.
    buffers: Vec<Vec<(u32, usize, RunRow)>>,
    remaining: Vec<usize>,
    /// The cells with jobs, in grid order, and the next one to release.
    order: Vec<usize>,
    next: usize,
}

impl GridOrder {
    /// The order of `jobs` of `sweep`.
    #[must_use]
    pub fn new(sweep: &Sweep, jobs: &[Job]) -> Self {
        let cells = sweep.cells().len();
        let mut remaining = vec![0usize; cells];
        let mut order = Vec::new();
        for j in jobs {
            if remaining[j.cell.index] == 0 {
                order.push(j.cell.index);
            }
            remaining[j.cell.index] += 1;
        }
        order.sort_unstable();
        Self {
            buffers: vec![Vec::new(); cells],
            remaining,
            order,
            next: 0,
        }
    }

    /// Adds the row of a finished `job` (one of the jobs this order was built from, each once) and returns the
    /// cells it completes at the front of the queue, in grid order (often none, sometimes several).
    ///
    /// # Panics
    /// If `job` has already been pushed as often as it was listed, or was not listed.
    pub fn push(&mut self, job: &Job, row: RunRow) -> Vec<CellRows> {
        let c = job.cell.index;
        assert!(
            self.remaining[c] > 0,
            "a job of cell {c} pushed more often than listed"
        );
        self.buffers[c].push((job.trial, job.slot, row));
        self.remaining[c] -= 1;
        let mut out = Vec::new();
        while self.next < self.order.len() && self.remaining[self.order[self.next]] == 0 {
            let cell = self.order[self.next];
            let mut buf = std::mem::take(&mut self.buffers[cell]);
            buf.sort_by_key(|(trial, m, _)| (*trial, *m));
            out.push(CellRows {
                cell,
                rows: buf.into_iter().map(|(_, _, r)| r).collect(),
            });
            self.next += 1;
        }
        out
    }

    /// Whether every cell has been released.
    #[must_use]
    pub fn is_done(&self) -> bool {
        self.next == self.order.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::grid::SweepMethod;

    #[test]
    fn rows_come_out_in_grid_order_whatever_the_finishing_order() {
        let config = Config {
            max_steps: 50,
            iterations: 20,
            ..Config::default()
        };
        let methods = vec![
            SweepMethod::Fat,
            SweepMethod::parse_with_iterations("reverse", 20).unwrap(),
        ];
        let sweep = Sweep::new(config, vec![5, 6], vec![0.001, 0.002], methods, 2).unwrap();
        let jobs = sweep.jobs(Shard::WHOLE);
        let rows: Vec<RunRow> = jobs.iter().map(|j| run_job(&config, j).unwrap()).collect();
        let mut order = GridOrder::new(&sweep, &jobs);
        let mut released = Vec::new();
        // Finish the jobs backwards: nothing can be released before the first cell's jobs are all done.
        for (j, r) in jobs.iter().zip(&rows).rev() {
            released.extend(order.push(j, r.clone()));
        }
        assert!(order.is_done());
        let cells: Vec<usize> = released.iter().map(|c| c.cell).collect();
        assert_eq!(cells, [0, 1, 2, 3]);
        let flat: Vec<RunRow> = released.into_iter().flat_map(|c| c.rows).collect();
        assert_eq!(flat, rows, "the rows of a sequential run, in its order");
    }
}
