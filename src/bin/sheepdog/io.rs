//! Shared CLI plumbing: the value parsers of the core's choices, the common flags, reading input, and output
//! that ends quietly when its reader goes away.
//!
//! # Errors and closed pipes
//! A subcommand returns a [`Stop`] when it cannot go on. Bad input is [`Stop::Failed`]: one line on stderr and
//! exit code 2. A reader that closes the pipe early (`sheepdog placement … | head -c 10`) is normal use, not an
//! error: Rust ignores SIGPIPE, so the next write fails with `BrokenPipe`, and every write to stdout or to an
//! output file (a named pipe, `/dev/stdout`) goes through a [`Sink`], which turns that into
//! [`Stop::ReaderGone`]: the subcommand stops at once and the process exits with 0, printing nothing more.
//! Notes on stderr ([`note`]) are for a person watching and never stop a run.

use std::fmt::Display;
use std::fs::{File, OpenOptions};
use std::io::{BufWriter, Read, Write};
use std::marker::PhantomData;
use std::path::{Path, PathBuf};

use clap::builder::{PossibleValue, TypedValueParser};
use clap::Args;
use serde::Serialize;
use sheepdog::experiment::settings::{self, Key, Spelling};
use sheepdog::experiment::ExperimentError;
use sheepdog::guidance::proposed::{DEFAULT_REPLAN_DRIFT, DEFAULT_REPLAN_EVERY};
use sheepdog::guidance::{
    Method, MethodKind, NearestScope, ProposedOptions, ReplanFrom, ReplanOptions, StrombomOptions,
    SwitchRule, TeamHome,
};
use sheepdog::params::{
    Alignment, DogStart, FatDogs, FlightCombine, ModelOptions, ModelPreset, Params,
    DEFAULT_STEP_CAP, LAB_DISTANCE_FLOOR, LAB_DOG_OFFSET, LAB_DOG_REPULSION_RANGE, MAX_DOGS,
};
use sheepdog::route::{
    Operator, Solver, SolverKind, SplitObjective, DEFAULT_ITERATIONS, MAX_EXACT_N, MAX_ITERATIONS,
};
use sheepdog::Choice;

/// Why a subcommand ended before it finished.
#[derive(Debug)]
pub enum Stop {
    /// Bad input, or an output that cannot be written: one line on stderr, exit code 2.
    Failed(String),
    /// The reader of an output (stdout, or a pipe named as an output file) closed it: exit code 0, silently.
    ReaderGone,
}

/// What a subcommand returns.
pub type CliResult<T = ()> = Result<T, Stop>;

impl From<String> for Stop {
    fn from(message: String) -> Self {
        Stop::Failed(message)
    }
}

impl From<sheepdog::Error> for Stop {
    fn from(e: sheepdog::Error) -> Self {
        Stop::Failed(e.to_string())
    }
}

impl From<ExperimentError> for Stop {
    fn from(e: ExperimentError) -> Self {
        Stop::Failed(e.to_string())
    }
}

/// Writes one line to stderr for a person watching. A closed stderr is ignored: the run goes on.
pub fn note(line: impl Display) {
    let _ = writeln!(std::io::stderr(), "{line}");
}

/// An output that notices when its reader has gone away: a write that fails with `BrokenPipe` marks it, and
/// [`Sink::stop`] then turns any error met while writing to it into [`Stop::ReaderGone`].
pub struct Sink<W> {
    inner: W,
    name: String,
    reader_gone: bool,
}

impl<W: Write> Sink<W> {
    /// `inner`, named `name` in error messages.
    pub fn new(inner: W, name: impl Into<String>) -> Self {
        Self {
            inner,
            name: name.into(),
            reader_gone: false,
        }
    }

    /// Whether a write found the reader gone.
    pub fn reader_gone(&self) -> bool {
        self.reader_gone
    }

    /// The [`Stop`] for `error`, met while writing to this sink.
    pub fn stop(&self, error: impl Display) -> Stop {
        if self.reader_gone {
            Stop::ReaderGone
        } else {
            Stop::Failed(format!("cannot write {}: {error}", self.name))
        }
    }

    /// Writes all of `bytes` and flushes.
    pub fn write_all_and_flush(&mut self, bytes: &[u8]) -> CliResult {
        self.write_all(bytes)
            .and_then(|()| self.flush())
            .map_err(|e| self.stop(e))
    }

    fn watch<T>(&mut self, result: std::io::Result<T>) -> std::io::Result<T> {
        if let Err(e) = &result {
            self.reader_gone |= e.kind() == std::io::ErrorKind::BrokenPipe;
        }
        result
    }
}

impl<W: Write> Write for Sink<W> {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        let result = self.inner.write(buf);
        self.watch(result)
    }

    fn flush(&mut self) -> std::io::Result<()> {
        let result = self.inner.flush();
        self.watch(result)
    }
}

/// Stdout as a [`Sink`].
pub fn stdout() -> Sink<std::io::StdoutLock<'static>> {
    Sink::new(std::io::stdout().lock(), "stdout")
}

/// Prints `text` on stdout.
pub fn print(text: &str) -> CliResult {
    stdout().write_all_and_flush(text.as_bytes())
}

/// Prints `value` on stdout as one line of JSON.
pub fn print_json(value: &impl Serialize) -> CliResult {
    let mut line = serde_json::to_string(value).map_err(|e| e.to_string())?;
    line.push('\n');
    print(&line)
}

/// The file at `path`, opened by `options`, as a buffered [`Sink`].
pub fn open(path: &Path, options: &OpenOptions) -> CliResult<Sink<BufWriter<File>>> {
    let file = options
        .open(path)
        .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    Ok(Sink::new(BufWriter::new(file), path.display().to_string()))
}

/// Creates (or truncates) the file at `path`, writes it with `write` and flushes it.
pub fn write_with<E: Display>(
    path: &Path,
    write: impl FnOnce(&mut Sink<BufWriter<File>>) -> Result<(), E>,
) -> CliResult {
    let mut out = open(
        path,
        File::options().write(true).create(true).truncate(true),
    )?;
    write(&mut out).map_err(|e| out.stop(e))?;
    out.flush().map_err(|e| out.stop(e))
}

/// Writes `text` to the file at `path`.
pub fn write_file(path: &Path, text: &str) -> CliResult {
    write_with(path, |out| out.write_all(text.as_bytes()))
}

/// Reads a whole file, or stdin when `path` is `None` or `-`.
pub fn read_input(path: Option<&Path>) -> Result<String, String> {
    match path {
        Some(p) if p != Path::new("-") => {
            std::fs::read_to_string(p).map_err(|e| format!("cannot read {}: {e}", p.display()))
        }
        _ => {
            let mut s = String::new();
            std::io::stdin()
                .read_to_string(&mut s)
                .map_err(|e| format!("cannot read stdin: {e}"))?;
            Ok(s)
        }
    }
}

/// The name of an input in messages: its path, or `stdin`.
pub fn input_name(path: Option<&Path>) -> String {
    match path {
        Some(p) if p != Path::new("-") => p.display().to_string(),
        _ => "stdin".to_string(),
    }
}

/// Parses JSON into `T`, naming the source in the error.
pub fn parse_json<T: serde::de::DeserializeOwned>(text: &str, source: &str) -> Result<T, String> {
    serde_json::from_str(text).map_err(|e| format!("{source}: invalid JSON: {e}"))
}

/// A core [`Choice`] as the CLI offers it: one line of `--help` per value.
pub trait Described: Choice + Send + Sync {
    /// What the value means, in a few words.
    fn help(self) -> String;
}

impl Described for ModelPreset {
    fn help(self) -> String {
        match self {
            ModelPreset::Paper => "the literal reading: unit alignment (eq. 5), no step cap".into(),
            ModelPreset::Raw => "alignment over the neighbours' raw velocities".into(),
            ModelPreset::Capped => {
                format!("the paper's model with each step capped at {DEFAULT_STEP_CAP}")
            }
            ModelPreset::RawCapped => "raw alignment and the step cap together".into(),
            ModelPreset::Lab => format!(
                "distance floor {LAB_DISTANCE_FLOOR} and negated alignment, as argyili/shepherding-public \
                 (authorship not confirmed)"
            ),
            ModelPreset::LabDog => format!(
                "lab with the same program's dog: target offset {LAB_DOG_OFFSET}, repulsion averaged over \
                 the sheep within {LAB_DOG_REPULSION_RANGE} (authorship not confirmed)"
            ),
        }
    }
}

impl Described for Alignment {
    fn help(self) -> String {
        match self {
            Alignment::Unit => "the mean of the neighbours' unit velocities (eq. 5)",
            Alignment::Raw => "the mean of the neighbours' raw velocities",
        }
        .into()
    }
}

impl Described for MethodKind {
    fn help(self) -> String {
        match self {
            MethodKind::Fat => "Farthest Agent Targeting, the baseline (section 2.3)",
            MethodKind::Proposed => {
                "the proposed method: plan a route, gather along it, drive (section 3)"
            }
            MethodKind::Replan => {
                "the proposed method, re-planning the order of the sheep not yet gathered while herding"
            }
            MethodKind::Strombom => {
                "Strömbom's collect-and-drive dog (Strömbom et al. 2014), the field's baseline"
            }
        }
        .into()
    }
}

impl Described for DogStart {
    fn help(self) -> String {
        match self {
            DogStart::Fixed => "x_d[0] = dog_start, Table 1's (−30, 50)",
            DogStart::Random => "x_d[0] uniform on the sheep's disk of eq. 27, drawn per seed",
        }
        .into()
    }
}

impl Described for FlightCombine {
    fn help(self) -> String {
        match self {
            FlightCombine::Sum => "each sheep flees the sum of every dog's eq. 7 term",
            FlightCombine::Mean => {
                "the mean over the dogs acting on the sheep (in range, not on it), as the public program"
            }
        }
        .into()
    }
}

impl Described for FatDogs {
    fn help(self) -> String {
        match self {
            FatDogs::Shared => "every dog targets the sheep farthest from the goal (eq. 15)",
            FatDogs::Partitioned => {
                "each dog targets the farthest of the sheep nearer to it than to any other dog"
            }
        }
        .into()
    }
}

impl Described for SplitObjective {
    fn help(self) -> String {
        match self {
            SplitObjective::Makespan => {
                "the longest dog's route, ties broken by the sum of the routes (the default)"
            }
            SplitObjective::Sum => "the sum of the dogs' routes",
        }
        .into()
    }
}

impl Described for TeamHome {
    fn help(self) -> String {
        match self {
            TeamHome::Help => {
                "FAT over every sheep (farthest from the goal, eq. 15) until all are home (the default)"
            }
            TeamHome::Rest => "stand still",
        }
        .into()
    }
}

impl Described for ReplanFrom {
    fn help(self) -> String {
        match self {
            ReplanFrom::Dog => {
                "from the dog through every sheep not yet gathered (the destination may change)"
            }
            ReplanFrom::Destination => {
                "from the current provisional destination (kept) through the sheep after it"
            }
        }
        .into()
    }
}

impl Described for SwitchRule {
    fn help(self) -> String {
        match self {
            SwitchRule::AllJoined => {
                "when every sheep has joined the gathered set I (the text, eq. 23)"
            }
            SwitchRule::Pseudocode => "when N − 1 sheep have joined I (Algorithm 1's ν < N)",
        }
        .into()
    }
}

impl Described for NearestScope {
    fn help(self) -> String {
        match self {
            NearestScope::Gathered => "the gathered set I (ñ, eq. 25)",
            NearestScope::All => "every sheep (Algorithm 1's wording)",
        }
        .into()
    }
}

impl Described for Operator {
    fn help(self) -> String {
        match self {
            Operator::Exchange => "swap two sheep in the order",
            Operator::Jump => "move one sheep to another place in the order",
            Operator::Reverse => "reverse a stretch of the order (the paper's best)",
        }
        .into()
    }
}

impl Described for Solver {
    fn help(self) -> String {
        match self {
            Solver::Rls { operator, .. } => format!("RLS, {}", operator.help()),
            Solver::Exact => SolverKind::Exact.help(),
            Solver::TwoOpt { .. } => "2-opt + Or-opt with kicked restarts (any N)".into(),
        }
    }
}

impl Described for SolverKind {
    fn help(self) -> String {
        match self {
            SolverKind::Rls => {
                "the paper's Randomized Local Search with --operator for --iterations".into()
            }
            SolverKind::Exact => format!("Held–Karp: the proven optimum (N ≤ {MAX_EXACT_N})"),
            SolverKind::TwoOpt => "2-opt + Or-opt with --restarts kicked restarts (any N)".into(),
        }
    }
}

/// The clap value parser of a [`Described`] choice; see [`choice`].
#[derive(Clone)]
pub struct ChoiceParser<T>(PhantomData<fn() -> T>);

/// The value parser of a core [`Choice`]: the core parses the value (and words the error), and `--help` lists
/// every name with what it means.
pub fn choice<T: Described + Clone>() -> ChoiceParser<T> {
    ChoiceParser(PhantomData)
}

impl<T: Described + Clone> TypedValueParser for ChoiceParser<T> {
    type Value = T;

    fn parse_ref(
        &self,
        cmd: &clap::Command,
        arg: Option<&clap::Arg>,
        value: &std::ffi::OsStr,
    ) -> Result<T, clap::Error> {
        // clap's parser for a function: an error names the flag, then gives the core's message.
        (|name: &str| sheepdog::choice::parse::<T>(name)).parse_ref(cmd, arg, value)
    }

    fn possible_values(&self) -> Option<Box<dyn Iterator<Item = PossibleValue> + '_>> {
        Some(Box::new(
            T::ALL
                .iter()
                .map(|&c| PossibleValue::new(c.name()).help(c.help())),
        ))
    }
}

/// The value parser of a model name as the runs CSV writes it ([`ModelOptions::from_name`]): a preset (listed
/// in `--help` with what it means) or a preset with `+key=value` changes.
#[derive(Clone)]
pub struct ModelNameParser;

impl TypedValueParser for ModelNameParser {
    type Value = ModelOptions;

    fn parse_ref(
        &self,
        cmd: &clap::Command,
        arg: Option<&clap::Arg>,
        value: &std::ffi::OsStr,
    ) -> Result<ModelOptions, clap::Error> {
        (|name: &str| ModelOptions::from_name(name)).parse_ref(cmd, arg, value)
    }

    fn possible_values(&self) -> Option<Box<dyn Iterator<Item = PossibleValue> + '_>> {
        ChoiceParser::<ModelPreset>(PhantomData).possible_values()
    }
}

/// The value parser of an RLS iteration count: an integer in `0..=MAX_ITERATIONS`.
pub fn iterations() -> clap::builder::RangedI64ValueParser<u32> {
    clap::value_parser!(u32).range(..=i64::from(MAX_ITERATIONS))
}

/// The value of `--step-cap`, `--distance-floor` and `--flight-range`: a length, or `none` for none (the core
/// checks its range).
#[derive(Debug, Clone, Copy)]
pub struct Length(Option<f64>);

fn length(text: &str) -> Result<Length, String> {
    match text {
        "none" => Ok(Length(None)),
        _ => text
            .parse()
            .map(|v| Length(Some(v)))
            .map_err(|_| "expected a number or none".to_string()),
    }
}

/// The flags that choose the model reading: a preset, then any of its options overridden. Shared by every
/// subcommand that runs a flock (`simulate`, `compare`, `route`, `trace`, `sweep`, `figures`).
#[derive(Debug, Clone, Args)]
pub struct ModelArgs {
    /// The model reading.
    #[arg(long, default_value_t = ModelPreset::Paper, value_parser = choice::<ModelPreset>())]
    pub model: ModelPreset,
    /// Override the alignment reading of the preset.
    #[arg(long, value_parser = choice::<Alignment>())]
    pub alignment: Option<Alignment>,
    /// Override the step cap of the preset (a positive length; `none` removes it).
    #[arg(long, value_name = "LEN|none", value_parser = length)]
    pub step_cap: Option<Length>,
    /// Whether the standing dog repels the flock while it settles (paper: yes).
    #[arg(long, value_name = "BOOL")]
    pub settle_with_dog: Option<bool>,
    /// Override the distance floor of separation (eq. 4) and flight (eq. 7): a pair closer than D counts as at
    /// D (a positive length; `none` removes it; `lab`: 3).
    #[arg(long, value_name = "D|none", value_parser = length)]
    pub distance_floor: Option<Length>,
    /// Override the sign of the alignment term v_i,2 in eq. 3: 1 (eq. 5) or -1 (`lab`).
    #[arg(long, value_name = "1|-1", allow_negative_numbers = true)]
    pub alignment_sign: Option<f64>,
    /// The flight range R: the dog repels only the sheep closer than R (a positive length; `none`, the paper:
    /// at every distance).
    #[arg(long, value_name = "R|none", value_parser = length)]
    pub flight_range: Option<Length>,
    /// The dog's target offset D: eq. 12 aims D behind the target sheep on the line from the push point (a
    /// positive length; `none`, the paper: at the sheep; `lab-dog`: 2).
    #[arg(long, value_name = "D|none", value_parser = length)]
    pub dog_offset: Option<Length>,
    /// The dog's repulsion range R: eq. 13 becomes the mean over the sheep within R of the dog (a positive
    /// length; `none`, the paper: the nearest sheep; `lab-dog`: 60).
    #[arg(long, value_name = "R|none", value_parser = length)]
    pub dog_repulsion_range: Option<Length>,
}

impl ModelArgs {
    /// Puts the overridden options into `m`.
    pub fn apply(&self, m: &mut ModelOptions) {
        if let Some(a) = self.alignment {
            m.alignment = a;
        }
        if let Some(Length(cap)) = self.step_cap {
            m.step_cap = cap;
        }
        if let Some(b) = self.settle_with_dog {
            m.settle_with_dog = b;
        }
        if let Some(Length(floor)) = self.distance_floor {
            m.distance_floor = floor;
        }
        if let Some(sign) = self.alignment_sign {
            m.alignment_sign = sign;
        }
        if let Some(Length(range)) = self.flight_range {
            m.flight_range = range;
        }
        if let Some(Length(offset)) = self.dog_offset {
            m.dog_offset = offset;
        }
        if let Some(Length(range)) = self.dog_repulsion_range {
            m.dog_repulsion_range = range;
        }
    }

    /// The validated options: the preset with the overrides.
    pub fn options(&self) -> CliResult<ModelOptions> {
        let mut m = ModelOptions::preset(self.model);
        self.apply(&mut m);
        m.validate()?;
        Ok(m)
    }
}

/// The flags that set the flock, the parameters and the model reading; shared by every subcommand that runs a
/// flock.
#[derive(Debug, Clone, Args)]
pub struct ParamArgs {
    /// N: the number of sheep.
    #[arg(long, default_value_t = 20)]
    pub n: usize,
    /// ρ: the initial density (R_init = sqrt(N / (π ρ)), eq. 27).
    #[arg(long, default_value_t = 0.0012)]
    pub rho: f64,
    /// A JSON file of parameter overrides (any subset of the Params fields; see the README).
    #[arg(long, value_name = "FILE")]
    pub params: Option<PathBuf>,
    #[command(flatten)]
    pub model: ModelArgs,
    /// T: the censoring time.
    #[arg(long)]
    pub max_steps: Option<u32>,
    /// Where the dog starts (default: the parameters' `dog_start_mode`, Table 1's fixed start).
    #[arg(long, value_parser = choice::<DogStart>())]
    pub dog_start: Option<DogStart>,
}

impl ParamArgs {
    /// The validated parameters these flags describe.
    pub fn params(&self) -> CliResult<Params> {
        let mut p = match &self.params {
            Some(path) => {
                parse_json::<Params>(&read_input(Some(path))?, &path.display().to_string())?
            }
            None => Params::default(),
        };
        p.n = self.n;
        p.density = self.rho;
        if self.params.is_none() || self.model.model != ModelPreset::Paper {
            p.model = ModelOptions::preset(self.model.model);
        }
        self.model.apply(&mut p.model);
        if let Some(t) = self.max_steps {
            p.max_steps = t;
        }
        if let Some(d) = self.dog_start {
            p.dog_start_mode = d;
        }
        p.validate()?;
        Ok(p)
    }
}

fn dogs_count(text: &str) -> Result<usize, String> {
    match text.trim().parse::<i128>() {
        Ok(m) if (1..=MAX_DOGS as i128).contains(&m) => Ok(m as usize),
        Ok(m) => Err(format!(
            "dogs must be an integer in 1..={MAX_DOGS}, not {m}"
        )),
        Err(_) => Err(format!("dogs must be an integer in 1..={MAX_DOGS}")),
    }
}

/// The team of dogs (an extension beyond the paper's one dog; docs/several-dogs.md).
#[derive(Debug, Clone, Copy, Args)]
pub struct TeamArgs {
    /// M: the number of dogs, 1..=8 (default: the parameters' `dogs`, 1 as in the paper). Several dogs run FAT
    /// or the proposed method (which splits the sheep among them, --split; re-planning and Strömbom's dog
    /// refuse M > 1). Dog 1 starts at x_d[0]; with the fixed start the others
    /// stand on the same circle about the goal at equal angles, with the random start each is drawn per seed.
    #[arg(long, value_name = "M", value_parser = dogs_count)]
    pub dogs: Option<usize>,
    /// How each sheep's flight term (eq. 7) combines several dogs. With one dog it is accepted and changes
    /// nothing.
    #[arg(long, value_parser = choice::<FlightCombine>())]
    pub flight_combine: Option<FlightCombine>,
    /// FAT's target rule with several dogs (ties: a sheep equally near two dogs is the lower-numbered dog's; a
    /// dog with no sheep targets the farthest of all). With one dog it is accepted and changes nothing.
    #[arg(long, value_parser = choice::<FatDogs>())]
    pub fat_dogs: Option<FatDogs>,
}

impl TeamArgs {
    /// Sets the team of `params` from these flags. With one dog `--flight-combine` and `--fat-dogs` are left out
    /// (they would change nothing), so the parameters stay those of the paper's one dog.
    pub fn apply(&self, params: &mut Params) -> CliResult<()> {
        if let Some(m) = self.dogs {
            params.dogs = m;
        }
        if params.dogs > 1 {
            if let Some(c) = self.flight_combine {
                params.flight_combine = c;
            }
            if let Some(f) = self.fat_dogs {
                params.fat_dogs = f;
            }
        }
        params.validate()?;
        Ok(())
    }
}

/// The settings of the proposed method other than its route solver; shared by every subcommand that runs it.
#[derive(Debug, Clone, Copy, Args)]
pub struct ProposedArgs {
    /// RLS iterations of the route search.
    #[arg(long, default_value_t = DEFAULT_ITERATIONS, value_parser = iterations())]
    pub iterations: u32,
    /// When Operation B starts.
    #[arg(long, default_value_t = SwitchRule::AllJoined, value_parser = choice::<SwitchRule>())]
    pub switch: SwitchRule,
    /// Over which sheep "nearest" ranges in Operation A.
    #[arg(long, default_value_t = NearestScope::Gathered, value_parser = choice::<NearestScope>())]
    pub nearest: NearestScope,
}

/// The proposed method's options with several dogs (docs/several-dogs.md): the route split and what a dog does
/// once home; `simulate` and `compare`.
#[derive(Debug, Clone, Copy, Args)]
pub struct SplitArgs {
    /// With several dogs (--dogs M > 1), what the proposed method's route split among them minimises: the
    /// longest route (makespan, ties broken by the sum) or the sum of the routes. With one dog it is accepted and
    /// changes nothing.
    #[arg(long, default_value_t = SplitObjective::Makespan, value_parser = choice::<SplitObjective>())]
    pub split: SplitObjective,
    /// With several dogs, what a dog of the proposed method does once its own sheep are all in the goal while
    /// others are not. With one dog it is accepted and changes nothing.
    #[arg(long, default_value_t = TeamHome::Help, value_parser = choice::<TeamHome>())]
    pub home: TeamHome,
}

impl SplitArgs {
    /// `method` with this split objective, if it is the proposed method (any other is returned unchanged).
    pub fn apply(&self, method: Method) -> Method {
        match method {
            Method::Proposed {
                solver,
                mut options,
            } => {
                options.split = self.split;
                options.home = self.home;
                Method::Proposed { solver, options }
            }
            other => other,
        }
    }
}

impl ProposedArgs {
    /// The proposed method's options.
    pub fn options(&self) -> ProposedOptions {
        ProposedOptions {
            switch: self.switch,
            nearest: self.nearest,
            ..ProposedOptions::default()
        }
    }

    /// The proposed method with `solver`, run for `--iterations` if it is RLS.
    pub fn method(&self, solver: Solver) -> Method {
        Method::Proposed {
            solver: solver.with_iterations(self.iterations),
            options: self.options(),
        }
    }
}

fn replan_every(text: &str) -> Result<u32, String> {
    match text.trim().parse::<i128>() {
        Ok(k) if k >= 1 => {
            u32::try_from(k).map_err(|_| format!("{k} steps is more than any T allows"))
        }
        Ok(k) => Err(format!(
            "must be a whole number of steps ≥ 1 (and at most T), not {k}"
        )),
        Err(_) => Err("expected a whole number of steps ≥ 1".into()),
    }
}

fn replan_drift(text: &str) -> Result<f64, String> {
    let d: f64 = text
        .trim()
        .parse()
        .map_err(|_| "expected a distance (a positive number)".to_string())?;
    ReplanOptions {
        drift: Some(d),
        ..ReplanOptions::NEVER
    }
    .validate(u32::MAX)
    .map_err(|e| e.to_string())?;
    Ok(d)
}

/// The triggers of the re-planning method; shared by every subcommand that runs it.
#[derive(Debug, Clone, Copy, Args)]
pub struct ReplanArgs {
    /// K: re-plan once K steps have passed since the order was last planned (1 ≤ K ≤ T). With neither
    /// --replan-every nor --replan-drift, both defaults apply.
    #[arg(long, value_name = "K", value_parser = replan_every,
          help = format!("K: re-plan once K steps have passed since the last plan (1 ≤ K ≤ T); with neither trigger flag, K = {DEFAULT_REPLAN_EVERY} and D = {DEFAULT_REPLAN_DRIFT}"))]
    pub replan_every: Option<u32>,
    /// D: re-plan once a sheep not yet gathered is more than D from where it was at the last plan (D > 0).
    #[arg(long, value_name = "D", value_parser = replan_drift)]
    pub replan_drift: Option<f64>,
    /// Where a re-planned path starts (default: destination).
    #[arg(long, value_parser = choice::<ReplanFrom>())]
    pub replan_from: Option<ReplanFrom>,
}

impl ReplanArgs {
    /// Whether any re-planning flag was given.
    pub fn given(&self) -> bool {
        self.replan_every.is_some() || self.replan_drift.is_some() || self.replan_from.is_some()
    }

    /// The re-planning settings: the triggers given (the others off), or both defaults if none is
    /// ([`settings::replan_options`]).
    pub fn options(&self) -> ReplanOptions {
        settings::replan_options(self.replan_every, self.replan_drift, self.replan_from)
    }

    /// An error if re-planning flags were given to a run without the re-planning method
    /// ([`settings::replan_only`]).
    pub fn refuse_unless(&self, replanning: bool, what: &str) -> CliResult {
        let given = [
            (Key::ReplanEvery, self.replan_every.is_some()),
            (Key::ReplanDrift, self.replan_drift.is_some()),
            (Key::ReplanFrom, self.replan_from.is_some()),
        ];
        match given.iter().find(|(_, g)| *g) {
            Some(&(key, _)) if !replanning => {
                Err(settings::replan_only(key, None, Spelling::Flag, what).into())
            }
            _ => Ok(()),
        }
    }
}

impl ProposedArgs {
    /// The re-planning method with `solver` (run for `--iterations` if it is RLS) and `replan`.
    pub fn replan_method(&self, solver: Solver, replan: ReplanOptions) -> Method {
        Method::Replan {
            solver: solver.with_iterations(self.iterations),
            options: self.options(),
            replan,
        }
    }
}

/// Strömbom's parameters (`--method strombom`): a JSON object `{"r_a", "speed", "stop_factor"}`, every field
/// optional, each a positive finite number.
#[derive(Debug, Clone, Args)]
pub struct StrombomArgs {
    /// Strömbom's parameters as JSON, e.g. '{"r_a": 7.07, "speed": 6.2, "stop_factor": 3}' (each optional;
    /// only with --method strombom).
    #[arg(long, value_name = "JSON")]
    pub strombom: Option<String>,
}

impl StrombomArgs {
    /// Strömbom's dog with these parameters (the defaults where not given).
    ///
    /// # Errors
    /// JSON that does not parse, an unknown field, or a parameter that is not positive and finite (naming it).
    pub fn method(&self) -> CliResult<Method> {
        Ok(Method::Strombom {
            options: self.options()?,
        })
    }

    /// The parameters (the defaults where not given), validated.
    ///
    /// # Errors
    /// As [`StrombomArgs::method`].
    pub fn options(&self) -> CliResult<StrombomOptions> {
        let options = match &self.strombom {
            None => StrombomOptions::default(),
            Some(text) => serde_json::from_str::<StrombomOptions>(text)
                .map_err(|e| format!("--strombom: {e}"))?,
        };
        options.validate().map_err(|e| format!("--strombom: {e}"))?;
        Ok(options)
    }

    /// An error if `--strombom` was given to a run without Strömbom's dog.
    pub fn refuse_unless(&self, strombom: bool, what: &str) -> CliResult {
        if self.strombom.is_some() && !strombom {
            return Err(
                format!("--strombom applies only to --method strombom, not to {what}").into(),
            );
        }
        Ok(())
    }
}
