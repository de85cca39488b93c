//! Running a sweep in parallel (native only): the jobs on the rayon pool, the rows appended a whole cell at a
//! time in grid order ([`GridOrder`]) and flushed after each cell.

use std::io::Write;
use std::ops::ControlFlow;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Mutex;

use rayon::iter::{ParallelBridge, ParallelIterator};

use super::grid::{Cell, Job, Sweep};
use super::record::write_rows;
use super::runner::{run_job, CellRows, GridOrder};
use super::{ExperimentError, Result};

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
    order: GridOrder,
    stats: SweepStats,
    error: Option<ExperimentError>,
}

impl<W: Write> Sink<'_, W> {
    /// Writes and flushes the cells `row` completes; returns each cell's index and row count.
    fn finish(&mut self, job: &Job, row: super::RunRow) -> Result<Vec<(usize, usize)>> {
        self.stats.runs += 1;
        let mut written = Vec::new();
        for CellRows { cell, rows } in self.order.push(job, row) {
            write_rows(self.out, &rows)?;
            self.out
                .flush()
                .map_err(|e| ExperimentError::Io(format!("cannot flush the runs file: {e}")))?;
            self.stats.rows_written += rows.len();
            self.stats.cells_written += 1;
            written.push((cell, rows.len()));
        }
        Ok(written)
    }
}

/// Runs `jobs` (from [`super::pending_jobs`], in grid order) of `sweep` on the current rayon pool and appends
/// their rows to `out`, a whole cell at a time, in grid order (inside a cell: by trial, then method as listed),
/// flushing after each cell. Jobs are handed to the threads in the order given, so cells complete roughly in
/// order and only the cells in flight are buffered.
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
    let sink = Mutex::new(Sink {
        out,
        order: GridOrder::new(sweep, jobs),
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
        let written = match result.and_then(|row| s.finish(job, row)) {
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
