//! Running a sweep: one job, and many in parallel, with the rows appended cell by cell.

use std::collections::HashSet;
use std::io::Write;
use std::ops::ControlFlow;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Mutex;

use rayon::iter::{ParallelBridge, ParallelIterator};

use super::grid::{Cell, Config, Job, Shard, Sweep};
use super::record::{write_rows, RunKey, RunRow};
use super::{ExperimentError, Result};
use crate::world::World;

/// Runs one job: builds the world of (N, ρ, method, seed) under `config` and runs it to success or T.
///
/// # Errors
/// [`ExperimentError::Model`] if the model refuses the run (invalid parameters, a solver limit).
pub fn run_job(config: &Config, job: &Job) -> Result<RunRow> {
    let params = config.params(job.cell.n, job.cell.rho);
    let method = config.method(&job.method);
    let mut world = World::new(params, &method, job.seed)?;
    let summary = world.run();
    Ok(RunRow::from_run(config, job, &summary, world.plan()))
}

/// The jobs of `sweep` in `shard` whose keys are not in `done`, in grid order.
pub fn pending_jobs(sweep: &Sweep, shard: Shard, done: &HashSet<RunKey>) -> Vec<Job> {
    let config = sweep.config();
    sweep
        .jobs(shard)
        .into_iter()
        .filter(|j| !done.contains(&RunKey::of(config, j)))
        .collect()
}

/// What [`run_sweep`] reports while it works.
#[derive(Debug, Clone, Copy)]
pub enum Event<'a> {
    /// A run finished (its row is buffered until its cell is complete).
    Run(&'a Job),
    /// All pending runs of a cell finished and its rows were written and flushed.
    CellWritten {
        /// The cell.
        cell: Cell,
        /// The number of rows written.
        rows: usize,
    },
}

/// What a finished (or stopped) [`run_sweep`] did.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct SweepStats {
    /// Runs completed (including those of cells not written because the sweep was stopped).
    pub runs: usize,
    /// Rows written.
    pub rows_written: usize,
    /// Cells written.
    pub cells_written: usize,
    /// Whether the callback stopped the sweep before every job ran.
    pub stopped: bool,
}

struct Sink<'w, W: Write> {
    out: &'w mut W,
    /// Per cell index: the buffered rows (with their method index for ordering) and the jobs still to finish.
    buffers: Vec<Vec<(u32, usize, RunRow)>>,
    remaining: Vec<usize>,
    /// Cells with pending jobs, in grid order, and the next one to write.
    order: Vec<usize>,
    next: usize,
    stats: SweepStats,
    error: Option<ExperimentError>,
}

impl<W: Write> Sink<'_, W> {
    /// Writes every complete cell at the front of the queue; returns the cells written.
    fn drain(&mut self) -> Result<Vec<(usize, usize)>> {
        let mut written = Vec::new();
        while self.next < self.order.len() && self.remaining[self.order[self.next]] == 0 {
            let c = self.order[self.next];
            let mut buf = std::mem::take(&mut self.buffers[c]);
            buf.sort_by_key(|(trial, m, _)| (*trial, *m));
            let rows: Vec<RunRow> = buf.into_iter().map(|(_, _, r)| r).collect();
            write_rows(self.out, &rows)?;
            self.out
                .flush()
                .map_err(|e| ExperimentError::Io(format!("cannot flush the runs file: {e}")))?;
            self.stats.rows_written += rows.len();
            self.stats.cells_written += 1;
            written.push((c, rows.len()));
            self.next += 1;
        }
        Ok(written)
    }
}

/// Runs `jobs` (from [`pending_jobs`], in grid order) of `sweep` on the current rayon pool and appends their rows
/// to `out`, a whole cell at a time, in grid order (inside a cell: by trial, then method as listed), flushing
/// after each cell. Jobs are handed to the threads in the order given, so cells complete roughly in order and
/// only the cells in flight are buffered.
///
/// `on_event` is called (from the worker threads) after every run and every written cell; returning
/// [`ControlFlow::Break`] stops the sweep: no new job starts, and cells not complete are not written (as if the
/// process had been killed, but without a partial line).
///
/// # Errors
/// The first error of a run or of writing; the rows of the cells written before it stay in `out`.
pub fn run_sweep<W, F>(sweep: &Sweep, jobs: &[Job], out: &mut W, on_event: F) -> Result<SweepStats>
where
    W: Write + Send,
    F: Fn(Event<'_>) -> ControlFlow<()> + Sync,
{
    let cells = sweep.cells();
    let mut remaining = vec![0usize; cells.len()];
    let mut order = Vec::new();
    for j in jobs {
        if remaining[j.cell.index] == 0 {
            order.push(j.cell.index);
        }
        remaining[j.cell.index] += 1;
    }
    order.sort_unstable();
    let sink = Mutex::new(Sink {
        out,
        buffers: vec![Vec::new(); cells.len()],
        remaining,
        order,
        next: 0,
        stats: SweepStats::default(),
        error: None,
    });
    let stop = AtomicBool::new(false);
    let config = sweep.config();
    jobs.iter().par_bridge().for_each(|job| {
        if stop.load(Ordering::Relaxed) {
            return;
        }
        let result = run_job(config, job);
        let mut s = sink.lock().unwrap_or_else(|e| e.into_inner());
        let written = match result {
            Ok(row) => {
                s.stats.runs += 1;
                s.buffers[job.cell.index].push((job.trial, job.method_index, row));
                s.remaining[job.cell.index] -= 1;
                s.drain()
            }
            Err(e) => Err(e),
        };
        let written = match written {
            Ok(w) => w,
            Err(e) => {
                s.error.get_or_insert(e);
                stop.store(true, Ordering::Relaxed);
                return;
            }
        };
        drop(s);
        let mut brk = on_event(Event::Run(job)).is_break();
        for (c, rows) in written {
            brk |= on_event(Event::CellWritten {
                cell: cells[c],
                rows,
            })
            .is_break();
        }
        if brk {
            stop.store(true, Ordering::Relaxed);
        }
    });
    let s = sink.into_inner().unwrap_or_else(|e| e.into_inner());
    if let Some(e) = s.error {
        return Err(e);
    }
    let mut stats = s.stats;
    stats.stopped = stop.load(Ordering::Relaxed);
    Ok(stats)
}
