//! `sweep`, `merge`, `report` and `figures`: the paper's evaluation (section 4) from the command line.
//!
//! * `sheepdog sweep --out runs.csv` runs the N × ρ grid (resumable, shardable, parallel) into a runs CSV;
//!   `--out` may also be a pipe or `/dev/stdout`, which gets the whole CSV (nothing to resume there);
//! * `sheepdog merge shards/*.csv --out runs.csv [SWEEP FLAGS]` checks that shards are one complete sweep and
//!   writes them as the single-machine file;
//! * `sheepdog report runs.csv --out DIR` writes the summary, the heatmaps, Table 2 and the claims;
//! * `sheepdog figures --out DIR` writes the single-case figures of section 4.2.

use std::collections::HashSet;
use std::fs::File;
use std::io::BufWriter;
use std::ops::ControlFlow;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use sheepdog::experiment::grid::{Config, Shard, Sweep};
use sheepdog::experiment::identity::{self, Producer};
use sheepdog::experiment::merge::{describe_grid, Extent, Input};
use sheepdog::experiment::record::{self, RunKey};
use sheepdog::experiment::report::{report_files, single_case_files, ReportFile};
use sheepdog::experiment::settings::{Key, Settings, Spelling};
use sheepdog::experiment::summary::{self, dedupe};
use sheepdog::experiment::{pending_jobs, run_sweep, Event, SingleCase};
use sheepdog::guidance::{NearestScope, SwitchRule};
use sheepdog::params::{DogStart, ModelOptions, Params};
use sheepdog::route::MAX_EXACT_N;
use sheepdog::Choice;

use crate::io::{
    self, choice, note, write_file, CliResult, ModelArgs, ProposedArgs, ReplanArgs, Sink, Stop,
};

/// The flags that define a sweep: its grid and its configuration. `sheepdog sweep` takes them, and so does
/// `sheepdog merge`, to check the shards against the sweep they came from (what `SWEEP_ARGS` holds in
/// examples/slurm/sweep.sbatch).
#[derive(Debug, Args)]
pub struct SweepSpec {
    /// N values (comma-separated).
    #[arg(long, value_delimiter = ',', default_value = Key::N.default_text())]
    n: Vec<usize>,
    /// ρ values (comma-separated).
    #[arg(long, value_delimiter = ',', default_value = Key::Rho.default_text())]
    rho: Vec<f64>,
    /// Methods (comma-separated): fat, reverse, exchange, jump (RLS operators), two-opt, exact (N ≤ 20 only), and
    /// the re-planning method with any of these solvers: replan-reverse, replan-exchange, replan-jump,
    /// replan-two-opt, replan-exact (with --replan-every / --replan-drift / --replan-from), and strombom
    /// (Strömbom's collect-and-drive dog, its default parameters).
    #[arg(long, value_delimiter = ',', default_value = Key::Methods.default_text())]
    methods: Vec<String>,
    /// Trials per cell and method (trial t uses the same seed, hence the same flock, for every method).
    #[arg(long, default_value = Key::Trials.default_text())]
    trials: u32,
    /// The base seed; trial t of cell (N, ρ) uses derive_seed(seed, [N, ρ bits, t]).
    #[arg(long, default_value = Key::Seed.default_text())]
    seed: u64,
    #[command(flatten)]
    model: ModelArgs,
    #[command(flatten)]
    proposed: ProposedArgs,
    #[command(flatten)]
    replan: ReplanArgs,
    /// Where the dog starts.
    #[arg(long, default_value = Key::DogStart.default_text(), value_parser = choice::<DogStart>())]
    dog_start: DogStart,
    /// T: the censoring time.
    #[arg(long, default_value = Key::MaxSteps.default_text())]
    max_steps: u32,
    /// M values, the numbers of dogs (comma-separated, each in 1..=8; an extension beyond the paper,
    /// docs/several-dogs.md). Trial t has the same flock for every M. A method that does not run with M dogs
    /// is skipped at that M, with a note.
    #[arg(long, value_name = "M,…", default_value = Key::Dogs.default_text())]
    dogs: String,
    /// FAT's target rules where M > 1 (comma-separated): shared (every dog targets the farthest sheep),
    /// partitioned (each dog the farthest of the sheep nearest to it). FAT runs once per rule where M > 1, once
    /// where M = 1 (the rule changes nothing with one dog).
    #[arg(long, value_name = "RULE,…", default_value = Key::FatDogs.default_text())]
    fat_dogs: String,
    /// How each sheep's flight term (eq. 7) combines the dogs where M > 1: sum or mean (changes nothing with one
    /// dog).
    #[arg(long, value_name = "sum|mean", default_value = Key::FlightCombine.default_text())]
    flight_combine: String,
}

impl SweepSpec {
    /// The sweep these flags describe: their values handed to the core's grammar of a sweep's settings
    /// ([`Settings::sweep`]), which holds the defaults and the rules (the re-planning flags only with a replan-*
    /// method, neither trigger meaning both defaults).
    fn sweep(&self) -> CliResult<Sweep> {
        fn list<T: ToString>(xs: &[T]) -> String {
            xs.iter().map(T::to_string).collect::<Vec<_>>().join(",")
        }
        // The model by name, validated by the grammar (after the re-planning flags, as it always was).
        let mut model = ModelOptions::preset(self.model.model);
        self.model.apply(&mut model);
        let mut s = Settings::new()
            .with(Key::N, list(&self.n))
            .with(Key::Rho, list(&self.rho))
            .with(Key::Methods, self.methods.join(","))
            .with(Key::Trials, self.trials.to_string())
            .with(Key::Seed, self.seed.to_string())
            .with(Key::Model, model.name())
            .with(Key::MaxSteps, self.max_steps.to_string())
            .with(Key::Iterations, self.proposed.iterations.to_string())
            .with(Key::Switch, self.proposed.switch.name())
            .with(Key::Nearest, self.proposed.nearest.name())
            .with(Key::DogStart, self.dog_start.name())
            .with(Key::Dogs, self.dogs.as_str())
            .with(Key::FatDogs, self.fat_dogs.as_str())
            .with(Key::FlightCombine, self.flight_combine.as_str());
        let r = &self.replan;
        for (key, value) in [
            (Key::ReplanEvery, r.replan_every.map(|k| k.to_string())),
            (Key::ReplanDrift, r.replan_drift.map(|d| d.to_string())),
            (Key::ReplanFrom, r.replan_from.map(|f| f.name().to_string())),
        ] {
            if let Some(v) = value {
                s.set(key, v);
            }
        }
        Ok(s.sweep(Spelling::Flag)?)
    }

    /// Whether any of these flags is on the command line that `matches` parsed (not only at its default).
    pub fn given_in(matches: &clap::ArgMatches) -> bool {
        SweepSpec::augment_args(clap::Command::new("spec"))
            .get_arguments()
            .any(|a| {
                matches.value_source(a.get_id().as_str())
                    == Some(clap::parser::ValueSource::CommandLine)
            })
    }
}

/// `sheepdog sweep`.
#[derive(Debug, Args)]
pub struct SweepArgs {
    #[command(flatten)]
    spec: SweepSpec,
    /// Run only shard i of n (1-based): the trials whose seed ≡ i − 1 (mod n).
    #[arg(long, value_name = "i/n")]
    shard: Option<Shard>,
    /// The runs CSV to append to (created if absent; rows already there are skipped; a file of another
    /// configuration or sheepdog version is refused), or a pipe to stream the whole CSV to (e.g. /dev/stdout).
    #[arg(long, value_name = "FILE")]
    out: PathBuf,
    /// Worker threads (default: one per core).
    #[arg(long)]
    threads: Option<usize>,
    /// No progress bar.
    #[arg(long)]
    quiet: bool,
}

/// Whether `path` is a stream (a pipe, a terminal, `/dev/stdout` not redirected to a file) rather than a file.
fn is_stream(path: &Path) -> bool {
    std::fs::metadata(path).is_ok_and(|m| !m.is_file() && !m.is_dir())
}

/// The runs already in the runs CSV at `path` (none if it is absent), after removing a partial last line (and
/// bringing a file of the one-dog layout up to date). Every row must be a run of `config` by this code (with its
/// team's hash): a file of another configuration or producer is refused (a resume would otherwise mix them, or
/// run everything again beside them).
fn runs_done(path: &Path, config: &Config) -> CliResult<HashSet<RunKey>> {
    let removed = record::repair_tail(path)?;
    if removed > 0 {
        note(format!(
            "sweep: removed a partial last line ({removed} bytes) from {}",
            path.display()
        ));
    }
    if !path.exists() {
        return Ok(HashSet::new());
    }
    let rows = record::read_located(path)?;
    for (line, r) in &rows {
        let ours = Producer::of_team(config, r.team);
        let d = identity::differences((&r.config, &r.producer), (config, &ours));
        if !d.is_empty() {
            return Err(Stop::Failed(format!(
                "{}:{line}: the file holds runs of {}: {}; sweep into another file, or remove this one",
                path.display(),
                identity::kind(&d),
                identity::describe(&d, "this sweep")
            )));
        }
    }
    if record::upgrade_one_dog(path)? {
        note(format!(
            "sweep: {} had the one-dog layout; rewritten with the columns dogs, flight_combine, fat_dogs and \
             max_distance (its runs unchanged)",
            path.display()
        ));
    }
    Ok(rows.iter().map(|(_, r)| r.key()).collect())
}

/// The output of the rows: the runs CSV at `path` to append to, or a stream, which gets the header first.
fn open_rows(path: &Path, stream: bool) -> CliResult<Sink<BufWriter<File>>> {
    if !stream {
        let file = record::open_append(path)?;
        return Ok(Sink::new(BufWriter::new(file), path.display().to_string()));
    }
    let mut out = io::open(path, File::options().write(true))?;
    out.write_all_and_flush(record::header_line().as_bytes())?;
    Ok(out)
}

/// Runs `sweep`.
pub fn sweep(a: SweepArgs) -> CliResult {
    let sweep = a.spec.sweep()?;
    let config = *sweep.config();
    let shard = a.shard.unwrap_or(Shard::WHOLE);
    let stream = is_stream(&a.out);
    let done = if stream {
        HashSet::new()
    } else {
        runs_done(&a.out, &config)?
    };
    let all = sweep.jobs(shard);
    let pending = pending_jobs(&sweep, shard, &done);
    for (dogs, m) in sweep.skipped_teams() {
        note(format!(
            "sweep: skipping {} with M = {dogs} dogs (it runs with one dog only)",
            m.name()
        ));
    }
    for (cell, m) in sweep.skipped() {
        note(format!(
            "sweep: skipping {} at N = {}, ρ = {} (Held–Karp is limited to N ≤ {MAX_EXACT_N})",
            m.name(),
            cell.n,
            cell.rho
        ));
    }
    // Opened before the plan is announced, so an output that cannot be written is the only message. A file with
    // every run already in it is left alone; a new one is created even with nothing to run (a shard with no
    // trials of its own, say), so every task of a job array leaves its CSV, with at least the header.
    let out = if pending.is_empty() && !stream && a.out.exists() {
        None
    } else {
        Some(open_rows(&a.out, stream)?)
    };
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(a.threads.unwrap_or(0))
        .build()
        .map_err(|e| e.to_string())?;
    let dogs = if sweep.is_one_dog() {
        String::new()
    } else {
        let list: Vec<String> = sweep.dogs().iter().map(ToString::to_string).collect();
        format!(", M {}", list.join(","))
    };
    note(format!(
        "sweep: model {}, dog start {}{dogs}, {} cells × {} methods × {} trials, shard {shard}: {} runs, {} already in \
         {}, {} to run on {} threads",
        config.model,
        config.dog_start,
        sweep.cells().len(),
        sweep.methods().len(),
        sweep.trials(),
        all.len(),
        all.len() - pending.len(),
        a.out.display(),
        pending.len(),
        pool.current_num_threads()
    ));
    let Some(mut out) = out else {
        return Ok(());
    };
    let cells_total = {
        let mut c: Vec<usize> = pending.iter().map(|j| j.cell.index).collect();
        c.dedup();
        c.len()
    };
    let bar = if a.quiet {
        ProgressBar::hidden()
    } else {
        ProgressBar::new(pending.len() as u64)
    };
    bar.set_style(
        ProgressStyle::with_template(
            "{elapsed_precise} [{wide_bar}] {pos}/{len} runs, {msg}, ETA {eta}",
        )
        .map_err(|e| e.to_string())?
        .progress_chars("=> "),
    );
    bar.set_message(format!("cells 0/{cells_total}"));
    let cells_done = AtomicUsize::new(0);
    let start = Instant::now();
    let ran = pool.install(|| {
        run_sweep(&sweep, &pending, &mut out, |e| {
            match e {
                Event::Run(_) => bar.inc(1),
                Event::CellWritten { .. } => {
                    let c = cells_done.fetch_add(1, Ordering::Relaxed) + 1;
                    bar.set_message(format!("cells {c}/{cells_total}"));
                }
            }
            ControlFlow::Continue(())
        })
    });
    bar.finish_and_clear();
    let stats = ran.map_err(|e| {
        if out.reader_gone() {
            Stop::ReaderGone
        } else {
            e.into()
        }
    })?;
    note(format!(
        "sweep: {} runs in {} cells written to {} in {:.1} s",
        stats.rows_written,
        stats.cells_written,
        a.out.display(),
        start.elapsed().as_secs_f64()
    ));
    Ok(())
}

/// `sheepdog report`.
#[derive(Debug, Args)]
pub struct ReportArgs {
    /// Runs CSV files (e.g. the shards of one sweep); exact duplicate rows are counted once.
    #[arg(required = true, value_name = "RUNS_CSV")]
    inputs: Vec<PathBuf>,
    /// The output directory (created if absent).
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
    /// Keep only the rows of this model reading: a preset's name or a name as in the runs CSV's model column
    /// (e.g. lab+range=20).
    #[arg(long, value_name = "NAME", value_parser = io::ModelNameParser)]
    model: Option<ModelOptions>,
    /// Keep only the rows of this switch rule.
    #[arg(long, value_parser = choice::<SwitchRule>())]
    switch: Option<SwitchRule>,
    /// Keep only the rows of this nearest-sheep scope.
    #[arg(long, value_parser = choice::<NearestScope>())]
    nearest: Option<NearestScope>,
    /// Keep only the rows of this base seed.
    #[arg(long)]
    seed: Option<u64>,
}

/// Runs `report`.
pub fn report(a: ReportArgs) -> CliResult {
    let mut rows = Vec::new();
    for p in &a.inputs {
        rows.extend(record::read_rows(p)?);
    }
    let (rows, dropped) = dedupe(rows)?;
    if dropped > 0 {
        note(format!("report: {dropped} duplicate rows counted once"));
    }
    let rows: Vec<_> = rows
        .into_iter()
        .filter(|r| a.model.map_or(true, |m| r.config.model == m))
        .filter(|r| a.switch.map_or(true, |s| r.config.options.switch == s))
        .filter(|r| a.nearest.map_or(true, |n| r.config.options.nearest == n))
        .filter(|r| a.seed.map_or(true, |s| r.config.base_seed == s))
        .collect();
    let identities = summary::identities(&rows);
    if identities.is_empty() {
        return Err(Stop::Failed(
            "no rows left to report (check the files and the filters)".into(),
        ));
    }
    if identities.len() > 1 {
        let configs = summary::configs(&rows);
        let list: Vec<String> = configs.iter().map(|c| format!("[{c}]")).collect();
        let hint = if configs.len() > 1 {
            format!(
                "pick one with --model/--switch/--nearest/--seed, or report the files one by one: {}",
                list.join(", ")
            )
        } else {
            "report each producer's files on their own".to_string()
        };
        return Err(Stop::Failed(format!(
            "the rows hold {} configurations, differing in {}; {hint}",
            identities.len(),
            summary::describe_mix(&identities),
        )));
    }
    std::fs::create_dir_all(&a.out)
        .map_err(|e| format!("cannot create {}: {e}", a.out.display()))?;
    write_all(&a.out, &report_files(&rows)?)?;
    note(format!(
        "report: {} runs, {} cells → {}",
        rows.len(),
        summary::summarize(&rows).cells().len(),
        a.out.display()
    ));
    Ok(())
}

/// `sheepdog merge`.
#[derive(Debug, Args)]
pub struct MergeArgs {
    /// The shards' runs CSVs, in any order (e.g. shards/*.csv).
    #[arg(required = true, value_name = "SHARD_CSV")]
    inputs: Vec<PathBuf>,
    /// The merged runs CSV, written only if the shards are one complete sweep (replaced if it exists; never one
    /// of the inputs), or a pipe (e.g. /dev/stdout).
    #[arg(long, value_name = "FILE")]
    out: PathBuf,
    /// The sweep's own flags (its grid and configuration, as given to `sheepdog sweep`): with any of them, the
    /// shards must be exactly that sweep (the flags not given at sweep's defaults).
    #[command(
        flatten,
        next_help_heading = "The sweep's flags (as given to sweep; without any, the grid is inferred from the rows)"
    )]
    spec: SweepSpec,
    /// Whether any flag of `spec` was given (set by the caller from the parsed matches).
    #[arg(skip)]
    pub spec_given: bool,
}

/// Whether `out` names the same file as `input` (both exist, and resolve to one path).
fn same_file(out: &Path, input: &Path) -> bool {
    match (std::fs::canonicalize(out), std::fs::canonicalize(input)) {
        (Ok(a), Ok(b)) => a == b,
        _ => false,
    }
}

/// Writes `text` to the file `path` whole or not at all: into a new file beside it, renamed over `path` once
/// written and flushed (a failure removes the new file and leaves `path` as it was).
fn write_whole(path: &Path, text: &str) -> CliResult {
    let name = path
        .file_name()
        .ok_or_else(|| format!("--out {}: not a file name", path.display()))?;
    let mut tmp_name = std::ffi::OsString::from(".");
    tmp_name.push(name);
    tmp_name.push(format!(".merge-{}.tmp", std::process::id()));
    let tmp = path.with_file_name(tmp_name);
    let result = File::options()
        .write(true)
        .create_new(true)
        .open(&tmp)
        .and_then(|mut f| {
            use std::io::Write;
            f.write_all(text.as_bytes())?;
            f.sync_all()
        })
        .and_then(|()| std::fs::rename(&tmp, path));
    result.map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        Stop::Failed(format!("cannot write {}: {e}", path.display()))
    })
}

/// Runs `merge`.
pub fn merge(a: MergeArgs) -> CliResult {
    for (i, p) in a.inputs.iter().enumerate() {
        if let Some(q) = a.inputs[..i].iter().find(|q| same_file(p, q)) {
            return Err(Stop::Failed(format!(
                "{} is given twice (also as {}): each shard once",
                p.display(),
                q.display()
            )));
        }
    }
    if let Some(input) = a.inputs.iter().find(|i| same_file(&a.out, i)) {
        return Err(Stop::Failed(format!(
            "--out {} is also an input ({}): merge writes a new file; give another --out",
            a.out.display(),
            input.display()
        )));
    }
    let expected = if a.spec_given {
        Some(a.spec.sweep()?)
    } else {
        None
    };
    let mut inputs = Vec::with_capacity(a.inputs.len());
    for p in &a.inputs {
        let text =
            std::fs::read_to_string(p).map_err(|e| format!("cannot read {}: {e}", p.display()))?;
        inputs.push(Input::parse(&p.display().to_string(), &text)?);
    }
    let extent = expected.as_ref().map_or(Extent::Inferred, Extent::Given);
    let merged = sheepdog::experiment::merge(&inputs, extent)?;
    let text = record::to_csv_string(&merged.rows);
    if is_stream(&a.out) {
        io::open(&a.out, File::options().write(true))?.write_all_and_flush(text.as_bytes())?;
    } else {
        write_whole(&a.out, &text)?;
    }
    let grid = describe_grid(&merged.sweep);
    note(format!(
        "merge: {} runs from {} files → {} ({})",
        merged.rows.len(),
        inputs.len(),
        a.out.display(),
        if expected.is_some() {
            format!("the sweep of the flags: {grid}")
        } else {
            format!(
                "the grid the rows span: {grid}; give the sweep's flags to also catch an N, ρ, method or \
                 trials lost from every shard"
            )
        }
    ));
    Ok(())
}

/// Writes the files of a report into `dir`.
fn write_all(dir: &Path, files: &[ReportFile]) -> CliResult {
    for f in files {
        write_file(&dir.join(&f.name), &f.contents)?;
    }
    Ok(())
}

/// `sheepdog figures`.
#[derive(Debug, Args)]
pub struct FiguresArgs {
    /// N.
    #[arg(long, default_value_t = 20)]
    n: usize,
    /// ρ.
    #[arg(long, default_value_t = 0.0012)]
    rho: f64,
    /// The seed (placement and route search).
    #[arg(long, default_value_t = 1)]
    seed: u64,
    #[command(flatten)]
    model: ModelArgs,
    #[command(flatten)]
    proposed: ProposedArgs,
    /// The output directory (created if absent).
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
}

/// Runs `figures`.
pub fn figures(a: FiguresArgs) -> CliResult {
    let params = Params {
        model: a.model.options()?,
        ..Params::with_flock(a.n, a.rho)
    };
    params.validate()?;
    let case = SingleCase::compute(params, a.seed, a.proposed.iterations, a.proposed.options())?;
    std::fs::create_dir_all(&a.out)
        .map_err(|e| format!("cannot create {}: {e}", a.out.display()))?;
    write_all(&a.out, &single_case_files(&case)?)?;
    note(format!(
        "figures: N = {}, ρ = {}, seed {} → {}",
        a.n,
        a.rho,
        a.seed,
        a.out.display()
    ));
    Ok(())
}
