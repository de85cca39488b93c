//! `simulate`, `placement`, `step` and `compare`: one run, one settled flock, one synchronous step, and every
//! method on one flock.

use std::fmt::Write as _;
use std::io::Write;
use std::path::{Path, PathBuf};

use clap::Args;
use glam::DVec2;
use serde::{Deserialize, Serialize};
use sheepdog::guidance::{
    Fat, Guidance, Method, MethodKind, Phase, Replan, ReplanOptions, StrombomMode,
};
use sheepdog::params::{DogStart, FatDogs, FlightCombine, Params};
use sheepdog::route::{Solver, SolverKind, SplitObjective};
use sheepdog::sim::placement::dog_starts;
use sheepdog::sim::terms::{DogTerm, SheepTerm};
use sheepdog::sim::{dog_start, place, Flock};
use sheepdog::{Choice, StepTerms, World};

use crate::io::{
    self, choice, input_name, parse_json, read_input, CliResult, ParamArgs, ProposedArgs,
    ReplanArgs, SplitArgs, StrombomArgs, TeamArgs,
};

/// The flags that choose the guidance method.
#[derive(Debug, Clone, Args)]
pub struct MethodArgs {
    /// The guidance method.
    #[arg(long, default_value_t = MethodKind::Fat, value_parser = choice::<MethodKind>())]
    method: MethodKind,
    /// The route solver of the proposed method.
    #[arg(long, default_value_t = Solver::default(), value_parser = choice::<Solver>())]
    operator: Solver,
    #[command(flatten)]
    proposed: ProposedArgs,
    #[command(flatten)]
    split: SplitArgs,
    #[command(flatten)]
    replan: ReplanArgs,
    #[command(flatten)]
    strombom: StrombomArgs,
}

impl MethodArgs {
    /// The method these flags describe.
    ///
    /// # Errors
    /// Re-planning flags without `--method replan`.
    fn method(&self) -> CliResult<Method> {
        self.replan.refuse_unless(
            self.method == MethodKind::Replan,
            &format!("--method {}", self.method),
        )?;
        self.strombom.refuse_unless(
            self.method == MethodKind::Strombom,
            &format!("--method {}", self.method),
        )?;
        Ok(match self.method {
            MethodKind::Fat => Method::Fat,
            MethodKind::Proposed => self.split.apply(self.proposed.method(self.operator)),
            MethodKind::Replan => self
                .proposed
                .replan_method(self.operator, self.replan.options()),
            MethodKind::Strombom => self.strombom.method()?,
        })
    }
}

/// `sheepdog simulate`.
#[derive(Debug, Args)]
pub struct SimulateArgs {
    #[command(flatten)]
    params: ParamArgs,
    #[command(flatten)]
    team: TeamArgs,
    #[command(flatten)]
    method: MethodArgs,
    /// The run's seed (placement and route search derive their own streams from it).
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Print one JSON object instead of text.
    #[arg(long)]
    json: bool,
    /// Write the trajectory to FILE: CSV (long format k,agent,x,y,phase) if it ends in .csv, JSON otherwise.
    #[arg(long, value_name = "FILE")]
    trace: Option<PathBuf>,
}

/// The JSON printed by `simulate --json`.
#[derive(Debug, Serialize)]
struct SimulateReport {
    /// "fat", "proposed" or "replan".
    method: MethodKind,
    /// The route solver (proposed) or null.
    operator: Option<&'static str>,
    /// The seed.
    seed: u64,
    /// N.
    n: usize,
    /// ρ.
    rho: f64,
    /// The model reading's name: a preset's (`paper`, `lab`, …) or the options as the runs CSV writes them
    /// (e.g. `lab+range=20`).
    model: String,
    /// "fixed" (Table 1's x_d[0]) or "random" (drawn per seed).
    dog_start_mode: DogStart,
    /// x_d[0] of this run.
    dog_start: DVec2,
    /// Whether the flock reached the goal within T.
    success: bool,
    /// k_end on success, else T.
    steps: u32,
    /// J (eq. 9); with several dogs Σ_j J_j.
    distance: f64,
    /// M, the number of dogs.
    dogs: usize,
    /// J_j of each dog (eq. 9 for that dog), dog 1 first.
    dog_distances: Vec<f64>,
    /// max_j J_j.
    max_distance: f64,
    /// Each dog's x_dj[0], with several dogs only (dog 1's is `dog_start`).
    #[serde(skip_serializing_if = "Option::is_none")]
    dog_starts: Option<Vec<DVec2>>,
    /// With several dogs only: how eq. 7 combined them and FAT's target rule.
    #[serde(skip_serializing_if = "Option::is_none")]
    flight_combine: Option<FlightCombine>,
    /// With several dogs only: FAT's target rule.
    #[serde(skip_serializing_if = "Option::is_none")]
    fat_dogs: Option<FatDogs>,
    /// W of the planned route (proposed) or null.
    route_cost: Option<f64>,
    /// W of the random initial route (proposed) or null.
    initial_route_cost: Option<f64>,
    /// The planned order (0-based sheep indices), proposed only (with several dogs: null, see `routes`).
    planned_order: Option<Vec<usize>>,
    /// Each dog's planned sheep in visiting order (0-based, disjoint, covering every sheep), proposed only: one
    /// dog's is `[planned_order]`.
    routes: Option<Vec<Vec<usize>>>,
    /// With several dogs, the proposed method's split objective (`makespan` or `sum`).
    #[serde(skip_serializing_if = "Option::is_none")]
    split: Option<SplitObjective>,
    /// With several dogs, each dog's planned W_j (eq. 17 from its start; 0 for an empty route).
    #[serde(skip_serializing_if = "Option::is_none")]
    route_costs: Option<Vec<f64>>,
    /// With several dogs, each dog's joins (its own sheep), proposed only.
    #[serde(skip_serializing_if = "Option::is_none")]
    dog_joins: Option<Vec<Vec<sheepdog::guidance::proposed::Join>>>,
    /// The actual order of joins with their steps, proposed only.
    joins: Option<Vec<sheepdog::guidance::proposed::Join>>,
    /// The re-planning settings (triggers and the path's start), re-planning only.
    replan: Option<ReplanOptions>,
    /// The number of re-plans, re-planning only.
    replan_count: Option<usize>,
    /// The step of each re-plan, re-planning only.
    replan_steps: Option<Vec<u32>>,
    /// Each re-plan: step, cause, W of the current and the solved order, whether adopted, the order after it.
    replans: Option<Vec<Replan>>,
    /// The order followed at the end (the planned order as rewritten by the re-plans), proposed only.
    final_order: Option<Vec<usize>>,
    /// The final phase.
    phase: Phase,
}

impl SimulateReport {
    /// The report of a finished world.
    fn of(world: &World, method: &Method, seed: u64) -> Self {
        let p = world.params();
        let s = world.summary();
        let plan = world.plan();
        let pack = world.dogs();
        let several = (p.dogs > 1).then_some(());
        let split = world.team_plan();
        let team = world.guidance().team();
        SimulateReport {
            method: method.kind(),
            operator: method.solver().map(|s| s.name()),
            seed,
            n: p.n,
            rho: p.density,
            model: p.model.name(),
            dog_start_mode: p.dog_start_mode,
            dog_start: p.dog_start,
            success: s.success,
            steps: s.steps,
            distance: s.distance,
            dogs: pack.len(),
            dog_distances: pack.distances().to_vec(),
            max_distance: pack.max_distance(),
            dog_starts: several.map(|()| world.dog_starts().to_vec()),
            flight_combine: several.map(|()| p.flight_combine),
            fat_dogs: several.map(|()| p.fat_dogs),
            route_cost: plan.map(|p| p.cost).or(split.map(|s| s.cost)),
            initial_route_cost: plan
                .map(|p| p.initial_cost)
                .or(split.map(|s| s.initial_cost)),
            planned_order: plan.map(|p| p.order.clone()),
            routes: plan
                .map(|p| vec![p.order.clone()])
                .or(split.map(|s| s.routes.clone())),
            split: split.map(|s| s.objective),
            route_costs: split.map(|s| s.costs.clone()),
            dog_joins: team.map(|t| {
                (0..t.len())
                    .map(|j| t.dog(j).map_or_else(Vec::new, |d| d.joins().to_vec()))
                    .collect()
            }),
            joins: if team.is_some() {
                None
            } else {
                world.guidance().proposed().map(|p| p.joins().to_vec())
            },
            replan: method.replan(),
            replan_count: method.replan().map(|_| world.replans().len()),
            replan_steps: method
                .replan()
                .map(|_| world.replans().iter().map(|r| r.step).collect()),
            replans: method.replan().map(|_| world.replans().to_vec()),
            final_order: if team.is_some() {
                None
            } else {
                world.order().map(<[usize]>::to_vec)
            },
            phase: world.phase(),
        }
    }

    /// The report as text, one quantity per line.
    fn to_text(&self) -> String {
        let mut out = String::new();
        let _ = writeln!(
            out,
            "method     {}{}",
            self.method,
            self.operator.map(|o| format!(" ({o})")).unwrap_or_default()
        );
        let _ = writeln!(
            out,
            "flock      N = {}, rho = {}, seed = {}, model = {}",
            self.n, self.rho, self.seed, self.model
        );
        let _ = writeln!(
            out,
            "dog start  ({}, {}) ({})",
            self.dog_start.x, self.dog_start.y, self.dog_start_mode
        );
        match (
            self.initial_route_cost,
            self.route_cost,
            self.split,
            &self.route_costs,
        ) {
            (Some(w0), Some(w), Some(split), Some(each)) => {
                let each: Vec<String> = each.iter().map(|w| format!("{w:.4}")).collect();
                let _ = writeln!(
                    out,
                    "routes     {split} = {w:.4} (initial split {w0:.4}): W_j = {}",
                    each.join(", ")
                );
            }
            (Some(w0), Some(w), ..) => {
                let _ = writeln!(out, "route      W = {w:.4} (random initial route {w0:.4})");
            }
            _ => {}
        }
        if let (Some(replans), Some(settings)) = (&self.replans, &self.replan) {
            let adopted = replans.iter().filter(|r| r.adopted).count();
            let every = settings.every.map_or("off".to_string(), |k| k.to_string());
            let drift = settings.drift.map_or("off".to_string(), |d| d.to_string());
            let steps: Vec<String> = replans.iter().map(|r| r.step.to_string()).collect();
            let _ = writeln!(
                out,
                "re-plans   {} ({adopted} changed the order; every = {every}, drift = {drift}, from {}){}",
                replans.len(),
                settings.from,
                if steps.is_empty() {
                    String::new()
                } else {
                    format!(" at k = {}", steps.join(", "))
                }
            );
        }
        let _ = writeln!(out, "success    {}", self.success);
        let _ = writeln!(
            out,
            "steps      {}{}",
            self.steps,
            if self.success { "" } else { " (censored at T)" }
        );
        let _ = writeln!(out, "distance   J = {:.4}", self.distance);
        if let (Some(combine), Some(fat)) = (self.flight_combine, self.fat_dogs) {
            let each: Vec<String> = self
                .dog_distances
                .iter()
                .map(|j| format!("{j:.4}"))
                .collect();
            let rule = if self.split.is_some() {
                String::new()
            } else {
                format!(", FAT {fat}")
            };
            let _ = writeln!(
                out,
                "dogs       M = {} (flight {combine}{rule}): J_j = {}, max {:.4}",
                self.dogs,
                each.join(", "),
                self.max_distance
            );
        }
        out
    }
}

/// A run's trajectory: one frame per step k = 0 ..= k_end, each the dog (every dog, with several), the sheep and
/// the phase.
struct Trace {
    /// N.
    n: usize,
    /// M.
    m: usize,
    /// The frames' dogs, one frame after the other (dog 1 only when M = 1).
    dog: Vec<DVec2>,
    /// The frames' sheep, one frame after the other.
    sheep: Vec<DVec2>,
    phase: Vec<Phase>,
}

impl Trace {
    /// A trace holding the world's current state as its first frame.
    fn start(world: &World) -> Self {
        let mut trace = Trace {
            n: world.sheep().len(),
            m: world.dogs().len(),
            dog: Vec::new(),
            sheep: Vec::new(),
            phase: Vec::new(),
        };
        trace.record(world);
        trace
    }

    fn record(&mut self, world: &World) {
        self.dog.extend_from_slice(world.dogs().positions());
        self.sheep.extend_from_slice(world.sheep());
        self.phase.push(world.phase());
    }

    /// The sheep of each frame.
    fn sheep_frames(&self) -> std::slice::Chunks<'_, DVec2> {
        self.sheep.chunks(self.n)
    }

    /// Writes the trace as CSV in long format: `k,agent,x,y,phase`, the dog's row (with several dogs `dog1`,
    /// `dog2`, …) then the sheep's per frame.
    fn write_csv(&self, out: impl Write) -> csv::Result<()> {
        let mut csv = csv::Writer::from_writer(out);
        csv.write_record(["k", "agent", "x", "y", "phase"])?;
        let frames = self
            .dog
            .chunks(self.m)
            .zip(self.sheep_frames())
            .zip(&self.phase);
        let several = self.m > 1;
        for (k, ((dogs, sheep), phase)) in frames.enumerate() {
            let (k, phase) = (k.to_string(), phase.name());
            let agents = dogs
                .iter()
                .enumerate()
                .map(|(j, d)| {
                    let name = if several {
                        format!("dog{}", j + 1)
                    } else {
                        "dog".to_string()
                    };
                    (name, d)
                })
                .chain(sheep.iter().enumerate().map(|(i, x)| (i.to_string(), x)));
            for (agent, p) in agents {
                let (x, y) = (p.x.to_string(), p.y.to_string());
                csv.write_record([k.as_str(), agent.as_str(), x.as_str(), y.as_str(), phase])?;
            }
        }
        csv.flush()?;
        Ok(())
    }

    /// Writes the trace as one JSON object {"dog": [[x, y], …], "sheep": [[[x, y], …], …], "phase": […]}; with
    /// several dogs `"dogs": [[[x, y], …], …]` (every dog per frame) instead of `"dog"`.
    fn write_json(&self, out: impl Write) -> serde_json::Result<()> {
        #[derive(Serialize)]
        struct Frames<'a> {
            #[serde(skip_serializing_if = "Option::is_none")]
            dog: Option<&'a [DVec2]>,
            #[serde(skip_serializing_if = "Option::is_none")]
            dogs: Option<Vec<&'a [DVec2]>>,
            sheep: Vec<&'a [DVec2]>,
            phase: &'a [Phase],
        }
        let several = self.m > 1;
        let frames = Frames {
            dog: (!several).then_some(&self.dog[..]),
            dogs: several.then(|| self.dog.chunks(self.m).collect()),
            sheep: self.sheep_frames().collect(),
            phase: &self.phase,
        };
        serde_json::to_writer(out, &frames)
    }

    /// Writes the trace to `path`: CSV if its name ends in `.csv`, JSON otherwise.
    fn write(&self, path: &Path) -> CliResult {
        let is_csv = path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("csv"));
        io::write_with(path, |out| {
            if is_csv {
                self.write_csv(out).map_err(|e| e.to_string())
            } else {
                self.write_json(out).map_err(|e| e.to_string())
            }
        })
    }
}

/// Runs `simulate`.
pub fn simulate(a: SimulateArgs) -> CliResult {
    let mut params = a.params.params()?;
    a.team.apply(&mut params)?;
    let method = a.method.method()?;
    let mut world = World::new(params, &method, a.seed)?;
    let mut trace = a.trace.is_some().then(|| Trace::start(&world));
    loop {
        let k = world.k();
        let running = world.step();
        // The step that ends the run (the flock reached the goal, or T) is a frame too.
        if let Some(t) = trace.as_mut().filter(|_| world.k() > k) {
            t.record(&world);
        }
        if !running {
            break;
        }
    }
    if let (Some(t), Some(path)) = (&trace, &a.trace) {
        t.write(path)?;
    }
    let report = SimulateReport::of(&world, &method, a.seed);
    if a.json {
        io::print_json(&report)
    } else {
        io::print(&report.to_text())
    }
}

/// `sheepdog placement`.
#[derive(Debug, Args)]
pub struct PlacementArgs {
    #[command(flatten)]
    params: ParamArgs,
    #[command(flatten)]
    team: TeamArgs,
    /// The seed.
    #[arg(long, default_value_t = 1)]
    seed: u64,
}

/// Where a state came from: printed by `placement`, accepted (and not used) by `step`.
#[derive(Debug, Clone, Copy, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct Origin {
    /// The seed of the placement.
    seed: u64,
    /// R_init = √(N / (π ρ)) (eq. 27), the radius of the placement disk around x_g.
    initial_radius: f64,
}

/// The input of `step`, and the output of `placement`.
#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct StepInput {
    /// x_i[k].
    sheep: Vec<DVec2>,
    /// v_i[k − 1]; zeros if absent.
    #[serde(default)]
    prev_velocity: Option<Vec<DVec2>>,
    /// x_d[k] (one dog; exactly one of `dog` and `dogs`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    dog: Option<DVec2>,
    /// x_dj[k] of every dog, `[[x, y], …]`, 1 to 8 dogs (several dogs step FAT under `params.fat_dogs`).
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        deserialize_with = "de_dogs"
    )]
    dogs: Option<Vec<DVec2>>,
    /// Parameter overrides (Table 1 otherwise); `n`, `density`, `dog_start` and `dogs` are ignored.
    #[serde(default)]
    params: Option<Params>,
    /// Where the state came from (`placement`); not used by the step.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    origin: Option<Origin>,
}

/// Reads `dogs` as a list of points, naming the field and the dog when one is not a point `[x, y]`.
fn de_dogs<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Option<Vec<DVec2>>, D::Error> {
    use serde::de::Error as _;
    let Some(items) = Option::<Vec<serde_json::Value>>::deserialize(d)? else {
        return Ok(None);
    };
    items
        .into_iter()
        .enumerate()
        .map(|(j, v)| {
            serde_json::from_value::<[f64; 2]>(v.clone())
                .map(DVec2::from)
                .map_err(|_| D::Error::custom(format!("dogs[{j}] = {v}: expected a point [x, y]")))
        })
        .collect::<Result<Vec<_>, _>>()
        .map(Some)
}

impl StepInput {
    /// The dogs of the state: `dog` or `dogs`, exactly one of them.
    fn dogs(&self, source: &str) -> CliResult<Vec<DVec2>> {
        match (self.dog, &self.dogs) {
            (Some(d), None) => Ok(vec![d]),
            (None, Some(dogs)) => {
                sheepdog::params::validate_dogs(dogs.len())?;
                Ok(dogs.clone())
            }
            (Some(_), Some(_)) => Err(format!(
                "{source}: both `dog` and `dogs` given: give `dog` for one dog or `dogs` for several, not both"
            )
            .into()),
            (None, None) => {
                Err(format!("{source}: missing field `dog` (one dog) or `dogs` (several dogs)").into())
            }
        }
    }
}

/// Runs `placement`: prints the settled flock of (parameters, seed) as the state at k = 0 in `step`'s input
/// format, `{"sheep", "prev_velocity", "dog", "params", "origin": {"seed", "initial_radius"}}`.
pub fn placement(a: PlacementArgs) -> CliResult {
    let mut params = a.params.params()?;
    a.team.apply(&mut params)?;
    let flock = place(&params, a.seed)?;
    let several = params.dogs > 1;
    let starts = dog_starts(&params, a.seed)?;
    io::print_json(&StepInput {
        sheep: flock.positions,
        prev_velocity: Some(flock.velocities),
        dog: (!several).then(|| dog_start(&params, a.seed)),
        dogs: several.then(|| starts.positions().to_vec()),
        origin: Some(Origin {
            seed: a.seed,
            initial_radius: params.initial_radius(),
        }),
        params: Some(params),
    })
}

/// `sheepdog step`.
#[derive(Debug, Args)]
pub struct StepArgs {
    /// The state as JSON (a file, or `-`/absent for stdin).
    input: Option<PathBuf>,
    /// Also print the terms of this step, computed from the state at k: per sheep the unweighted separation,
    /// alignment, cohesion and flight (v_i,1 … v_i,4, eqs. 4–7) and the neighbour count |S_i| (eq. 1); for the
    /// dog the unweighted attraction, repulsion and push (v_d1 … v_d3, eqs. 12–14) and its target t[k] and nearest
    /// sheep n[k] (eqs. 15–16; 0-based indices).
    #[arg(long)]
    terms: bool,
    /// The dog's rule: fat (eq. 11 with FAT's command) or strombom (Strömbom's dog; the proposed method needs a
    /// route, so it has no bare step).
    #[arg(long, default_value_t = MethodKind::Fat, value_parser = choice::<MethodKind>())]
    method: MethodKind,
    #[command(flatten)]
    strombom: StrombomArgs,
}

/// The output of `step`.
#[derive(Debug, Serialize)]
struct StepOutput<'a> {
    /// x_i[k + 1].
    sheep: &'a [DVec2],
    /// v_i[k].
    velocity: &'a [DVec2],
    /// x_d[k + 1] (when the input gave `dog`).
    #[serde(skip_serializing_if = "Option::is_none")]
    dog: Option<DVec2>,
    /// x_dj[k + 1] of every dog (when the input gave `dogs`).
    #[serde(skip_serializing_if = "Option::is_none")]
    dogs: Option<&'a [DVec2]>,
    /// With `--terms`: the terms that moved every agent from k to k + 1.
    #[serde(skip_serializing_if = "Option::is_none")]
    terms: Option<TermsOutput>,
}

/// The `terms` of `step --terms`: the unweighted terms of every sheep (one array per term, in sheep order) and
/// of the dog.
#[derive(Debug, Serialize)]
struct TermsOutput {
    /// v_i,1 (eq. 4).
    separation: Vec<DVec2>,
    /// v_i,2 (eq. 5).
    alignment: Vec<DVec2>,
    /// v_i,3 (eq. 6).
    cohesion: Vec<DVec2>,
    /// v_i,4 (eq. 7).
    flight: Vec<DVec2>,
    /// |S_i| (eq. 1).
    neighbours: Vec<u32>,
    /// The dog's terms and command (when the input gave `dog`).
    #[serde(skip_serializing_if = "Option::is_none")]
    dog: Option<DogTermsOutput>,
    /// Each dog's terms and command (when the input gave `dogs`).
    #[serde(skip_serializing_if = "Option::is_none")]
    dogs: Option<Vec<DogTermsOutput>>,
}

/// The dog's part of `step --terms`.
#[derive(Debug, Serialize)]
struct DogTermsOutput {
    /// v_d1 (eq. 12).
    attraction: DVec2,
    /// v_d2 (eq. 13).
    repulsion: DVec2,
    /// v_d3 (eq. 14).
    push: DVec2,
    /// t[k] (eq. 15), 0-based.
    target: usize,
    /// n[k] (eq. 16), 0-based.
    nearest: usize,
    /// Strömbom's decision (`--method strombom` only; then the three terms are 0 and the dog moves by its rule).
    #[serde(skip_serializing_if = "Option::is_none")]
    strombom: Option<StrombomTermsOutput>,
}

/// Strömbom's part of `step --terms --method strombom`.
#[derive(Debug, Serialize)]
struct StrombomTermsOutput {
    /// "collect" or "drive".
    mode: StrombomMode,
    /// Γ, the flock's centre of mass.
    centre: DVec2,
    /// The sheep farthest from Γ, 0-based.
    farthest: usize,
    /// The point the dog heads for (P_c or P_d).
    target_point: DVec2,
    /// f(N) = r_a·N^(2/3).
    cohesion_radius: f64,
    /// Whether the dog is within the stop distance of a sheep (and so does not move).
    stopped: bool,
    /// The dog's step.
    velocity: DVec2,
}

impl TermsOutput {
    /// The JSON form of `terms`: every dog's under `dogs` when `listed` (the input gave `dogs`), else the one
    /// dog's under `dog`.
    fn of(terms: &StepTerms, listed: bool) -> Self {
        let sheep = terms.sheep();
        let column = |t: SheepTerm| sheep.column(t).collect();
        // Strömbom's decision (dog 1's: his dog runs alone).
        let mut strombom = terms.strombom().map(|d| StrombomTermsOutput {
            mode: d.mode,
            centre: d.centre,
            farthest: d.farthest,
            target_point: d.target_point,
            cohesion_radius: d.cohesion_radius,
            stopped: d.stopped,
            velocity: d.velocity,
        });
        let mut dogs = terms
            .dogs()
            .iter()
            .zip(terms.commands())
            .map(|(dog, command)| DogTermsOutput {
                attraction: dog.term(DogTerm::Attraction),
                repulsion: dog.term(DogTerm::Repulsion),
                push: dog.term(DogTerm::Push),
                target: command.target,
                nearest: command.nearest,
                strombom: strombom.take(),
            });
        let (dog, dogs) = if listed {
            (None, Some(dogs.collect()))
        } else {
            (dogs.next(), None)
        };
        TermsOutput {
            separation: column(SheepTerm::Separation),
            alignment: column(SheepTerm::Alignment),
            cohesion: column(SheepTerm::Cohesion),
            flight: column(SheepTerm::Flight),
            neighbours: sheep.neighbour_counts().to_vec(),
            dog,
            dogs,
        }
    }
}

/// Runs `step`: one synchronous FAT (or, with `--method strombom`, Strömbom) step of an explicit state (the
/// cross-implementation check), with `--terms` also the terms of that step.
pub fn step(a: StepArgs) -> CliResult {
    a.strombom.refuse_unless(
        a.method == MethodKind::Strombom,
        &format!("--method {}", a.method),
    )?;
    let guidance = match a.method {
        MethodKind::Fat => Guidance::Fat(Fat),
        MethodKind::Strombom => Guidance::Strombom(a.strombom.options()?),
        MethodKind::Proposed | MethodKind::Replan => {
            return Err(format!(
            "--method {}: step takes fat or strombom (the proposed method needs a planned route)",
            a.method
        )
            .into())
        }
    };
    let source = input_name(a.input.as_deref());
    let input: StepInput = parse_json(&read_input(a.input.as_deref())?, &source)?;
    let dogs = input.dogs(&source)?;
    let listed = input.dogs.is_some();
    let mut params = input.params.unwrap_or_default();
    params.dog_start = dogs[0];
    params.dogs = dogs.len();
    params.max_steps = params.max_steps.max(1);
    let flock = Flock {
        velocities: input
            .prev_velocity
            .unwrap_or_else(|| vec![DVec2::ZERO; input.sheep.len()]),
        positions: input.sheep,
    };
    // A `dogs` list is FAT's several dogs; Strömbom's dog runs alone (World refuses it with more than one).
    let mut world = if listed && matches!(guidance, Guidance::Fat(_)) {
        World::with_dogs(params, flock, &dogs)?
    } else {
        World::from_flock(params, flock, guidance)?
    };
    let terms = a.terms.then(|| {
        let mut terms = StepTerms::new();
        terms.compute(&world);
        TermsOutput::of(&terms, listed)
    });
    // A state already in the goal is still advanced: `step` is the bare dynamics, not a run.
    world.force_step();
    io::print_json(&StepOutput {
        sheep: world.sheep(),
        velocity: &world.flock().velocities,
        dog: (!listed).then(|| world.dog()),
        dogs: listed.then(|| world.dogs().positions()),
        terms,
    })
}

/// `sheepdog compare`.
#[derive(Debug, Args)]
pub struct CompareArgs {
    #[command(flatten)]
    params: ParamArgs,
    #[command(flatten)]
    team: TeamArgs,
    /// The seed (the same settled flock for every row).
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// The route solvers of the proposed method to compare (comma-separated).
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "reverse,exchange,jump,two-opt",
        value_parser = choice::<Solver>()
    )]
    operators: Vec<Solver>,
    #[command(flatten)]
    proposed: ProposedArgs,
    #[command(flatten)]
    split: SplitArgs,
    /// Also run the re-planning method with each of --operators (implied by any re-planning flag).
    #[arg(long)]
    replan: bool,
    #[command(flatten)]
    replan_args: ReplanArgs,
    /// Also run Strömbom's dog (implied by --strombom).
    #[arg(long)]
    with_strombom: bool,
    #[command(flatten)]
    strombom: StrombomArgs,
    /// Print a JSON array instead of a table.
    #[arg(long)]
    json: bool,
}

impl CompareArgs {
    /// The default `--operators` list.
    fn default_operators() -> Vec<Solver> {
        ["reverse", "exchange", "jump", "two-opt"]
            .iter()
            .map(|s| s.parse().expect("solver names"))
            .collect()
    }
}

/// One row of `compare --json`.
#[derive(Serialize)]
struct CompareRow {
    method: MethodKind,
    operator: Option<&'static str>,
    success: bool,
    steps: u32,
    distance: f64,
    /// FAT's target rule, with several dogs only.
    #[serde(skip_serializing_if = "Option::is_none")]
    fat_dogs: Option<FatDogs>,
    /// J_j of each dog, with several dogs only.
    #[serde(skip_serializing_if = "Option::is_none")]
    dog_distances: Option<Vec<f64>>,
    /// The split objective, for the proposed rows with several dogs only.
    #[serde(skip_serializing_if = "Option::is_none")]
    split: Option<SplitObjective>,
    /// Each dog's route, for the proposed rows with several dogs only.
    #[serde(skip_serializing_if = "Option::is_none")]
    routes: Option<Vec<Vec<usize>>>,
    route_cost: Option<f64>,
    initial_route_cost: Option<f64>,
    /// The number of re-plans (re-planning rows only).
    replan_count: Option<usize>,
    /// The step of each re-plan (re-planning rows only).
    replan_steps: Option<Vec<u32>>,
}

/// Runs `compare`: FAT, the proposed method (each solver), with `--replan` the re-planning method (each
/// solver) and with `--with-strombom` Strömbom's dog, on the same settled flock. With several dogs: FAT under
/// each target rule (`shared`, `partitioned`), then the proposed method with each solver the split takes (the
/// default list's `two-opt`, which the split does not take, is left out; named explicitly it is an error).
pub fn compare(a: CompareArgs) -> CliResult {
    let mut params = a.params.params()?;
    a.team.apply(&mut params)?;
    let replan = (a.replan || a.replan_args.given()).then(|| a.replan_args.options());
    let replanning = replan
        .into_iter()
        .flat_map(|r| a.operators.iter().map(move |&s| (s, r)))
        .map(|(s, r)| a.proposed.replan_method(s, r));
    let strombom = if a.with_strombom || a.strombom.strombom.is_some() {
        Some(a.strombom.method()?)
    } else {
        None
    };
    let proposed = |s: &Solver| a.split.apply(a.proposed.method(*s));
    // Each method with, for several dogs' FAT, its target rule.
    let methods: Vec<(Method, Option<FatDogs>)> = if params.dogs > 1 {
        if strombom.is_some() {
            return Err(format!(
                "invalid dogs = {}: Strömbom's dog runs alone (compare --with-strombom takes --dogs 1)",
                params.dogs
            )
            .into());
        }
        let defaults = CompareArgs::default_operators();
        let operators = a
            .operators
            .iter()
            .filter(|s| !(a.operators == defaults && s.kind() == SolverKind::TwoOpt));
        FatDogs::ALL
            .iter()
            .map(|&f| (Method::Fat, Some(f)))
            .chain(operators.map(|s| (proposed(s), None)))
            .chain(replanning.map(|m| (m, None)))
            .collect()
    } else {
        std::iter::once(Method::Fat)
            .chain(a.operators.iter().map(proposed))
            .chain(replanning)
            .chain(strombom)
            .map(|m| (m, None))
            .collect()
    };
    let mut rows = Vec::new();
    for (m, fat_dogs) in &methods {
        let mut p = params.clone();
        if let Some(f) = fat_dogs {
            p.fat_dogs = *f;
        }
        let mut world = World::new(p, m, a.seed)?;
        world.run();
        rows.push(SimulateReport::of(&world, m, a.seed));
    }
    if a.json {
        let rows: Vec<CompareRow> = rows
            .into_iter()
            .map(|r| CompareRow {
                method: r.method,
                operator: r.operator,
                success: r.success,
                steps: r.steps,
                distance: r.distance,
                fat_dogs: r.fat_dogs.filter(|_| r.split.is_none()),
                dog_distances: (r.dogs > 1).then_some(r.dog_distances),
                split: r.split,
                routes: r.split.and(r.routes),
                route_cost: r.route_cost,
                initial_route_cost: r.initial_route_cost,
                replan_count: r.replan_count,
                replan_steps: r.replan_steps,
            })
            .collect();
        return io::print_json(&rows);
    }
    let mut out = String::new();
    let _ = writeln!(
        out,
        "N = {}, rho = {}, seed = {}, model = {}, dog start ({}, {}) ({})",
        params.n,
        params.density,
        a.seed,
        rows[0].model,
        rows[0].dog_start.x,
        rows[0].dog_start.y,
        rows[0].dog_start_mode
    );
    // The operator column holds FAT's target rule with several dogs ("partitioned").
    let w = if params.dogs > 1 {
        let _ = writeln!(
            out,
            "dogs M = {} (flight {}); the proposed rows split the sheep ({}; W is that objective)",
            params.dogs, params.flight_combine, a.split.split
        );
        11
    } else {
        9
    };
    if let Some(r) = replan {
        let every = r.every.map_or("off".to_string(), |k| k.to_string());
        let drift = r.drift.map_or("off".to_string(), |d| d.to_string());
        let _ = writeln!(
            out,
            "re-planning: every = {every}, drift = {drift}, from {}",
            r.from
        );
    }
    let _ = writeln!(
        out,
        "{:<10} {:<w$} {:>7} {:>7} {:>12} {:>12} {:>8}",
        "method", "operator", "success", "k_end", "J", "W", "re-plans"
    );
    for r in &rows {
        let _ = writeln!(
            out,
            "{:<10} {:<w$} {:>7} {:>7} {:>12.3} {:>12} {:>8}",
            r.method.name(),
            r.operator
                .or(r.fat_dogs.filter(|_| r.split.is_none()).map(FatDogs::name))
                .unwrap_or("-"),
            r.success,
            r.steps,
            r.distance,
            r.route_cost
                .map_or_else(|| "-".to_string(), |w| format!("{w:.3}")),
            r.replan_count
                .map_or_else(|| "-".to_string(), |c| c.to_string())
        );
    }
    io::print(&out)
}
