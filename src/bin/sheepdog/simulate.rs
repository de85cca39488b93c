//! `simulate`, `placement` and `step`: one run, one settled flock, one synchronous step.

use std::fmt::Write as _;
use std::path::PathBuf;

use clap::Args;
use glam::DVec2;
use serde::{Deserialize, Serialize};
use sheepdog::guidance::{
    Fat, Guidance, Method, MethodKind, NearestScope, ProposedOptions, SwitchRule,
};
use sheepdog::params::Params;
use sheepdog::route::Solver;
use sheepdog::sim::{place, Flock};
use sheepdog::{Choice, World};

use crate::io::{choice, parse_json, read_input, write_file, ParamArgs};

/// The flags that choose the guidance method.
#[derive(Debug, Clone, Args)]
pub struct MethodArgs {
    /// The guidance method.
    #[arg(long, default_value_t = MethodKind::Fat, value_parser = choice::<MethodKind>())]
    pub method: MethodKind,
    /// The route solver of the proposed method: reverse, exchange, jump (RLS moves), two-opt or exact.
    #[arg(long, default_value = "reverse")]
    pub operator: String,
    /// RLS iterations.
    #[arg(long, default_value_t = 10_000)]
    pub iterations: u64,
    /// When Operation B starts: all-joined (the text, eq. 23) or pseudocode (Algorithm 1's ν < N).
    #[arg(long, default_value_t = SwitchRule::AllJoined, value_parser = choice::<SwitchRule>())]
    pub switch: SwitchRule,
    /// Over which sheep "nearest" ranges in Operation A: gathered (eq. 25) or all (Algorithm 1's wording).
    #[arg(long, default_value_t = NearestScope::Gathered, value_parser = choice::<NearestScope>())]
    pub nearest: NearestScope,
}

/// Parses an operator / solver name with an RLS iteration budget.
pub fn solver_from(name: &str, iterations: u64) -> Result<Solver, String> {
    Solver::parse_with_iterations(name, iterations).map_err(|e| e.to_string())
}

impl MethodArgs {
    /// The proposed method's options.
    pub fn options(&self) -> ProposedOptions {
        ProposedOptions {
            switch: self.switch,
            nearest: self.nearest,
        }
    }

    /// The method these flags describe.
    pub fn method(&self) -> Result<Method, String> {
        Ok(match self.method {
            MethodKind::Fat => Method::Fat,
            MethodKind::Proposed => Method::Proposed {
                solver: solver_from(&self.operator, self.iterations)?,
                options: self.options(),
            },
        })
    }
}

/// `sheepdog simulate`.
#[derive(Debug, Args)]
pub struct SimulateArgs {
    #[command(flatten)]
    params: ParamArgs,
    #[command(flatten)]
    method: MethodArgs,
    /// The run's seed (placement and route search derive their own streams from it).
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Print one JSON object instead of text.
    #[arg(long)]
    json: bool,
    /// Write the trajectory to FILE: CSV (long format k,agent,x,y) if it ends in .csv, JSON otherwise.
    #[arg(long, value_name = "FILE")]
    trace: Option<PathBuf>,
}

/// The JSON printed by `simulate --json`.
#[derive(Debug, Serialize)]
pub struct SimulateReport {
    /// "fat" or "proposed".
    pub method: String,
    /// The route solver (proposed) or null.
    pub operator: Option<String>,
    /// The seed.
    pub seed: u64,
    /// N.
    pub n: usize,
    /// ρ.
    pub rho: f64,
    /// The model preset name, or "custom".
    pub model: String,
    /// Whether the flock reached the goal within T.
    pub success: bool,
    /// k_end on success, else T.
    pub steps: u32,
    /// J.
    pub distance: f64,
    /// W of the planned route (proposed) or null.
    pub route_cost: Option<f64>,
    /// W of the random initial route (proposed) or null.
    pub initial_route_cost: Option<f64>,
    /// The planned order (0-based sheep indices), proposed only.
    pub planned_order: Option<Vec<usize>>,
    /// The actual order of joins with their steps, proposed only.
    pub joins: Option<Vec<sheepdog::guidance::proposed::Join>>,
    /// The final phase.
    pub phase: String,
}

/// Builds the report of a finished world.
pub fn report(world: &World, method: &Method, seed: u64) -> SimulateReport {
    let p = world.params();
    let s = world.summary();
    let plan = world.plan();
    SimulateReport {
        method: method.kind().name().to_string(),
        operator: method.solver().map(|s| s.name().to_string()),
        seed,
        n: p.n,
        rho: p.density,
        model: p
            .model
            .as_preset()
            .map_or_else(|| "custom".to_string(), |m| m.name().to_string()),
        success: s.success,
        steps: s.steps,
        distance: s.distance,
        route_cost: plan.map(|p| p.cost),
        initial_route_cost: plan.map(|p| p.initial_cost),
        planned_order: plan.map(|p| p.order.clone()),
        joins: world.guidance().proposed().map(|p| p.joins().to_vec()),
        phase: world.phase().name().to_string(),
    }
}

struct Trace {
    dog: Vec<DVec2>,
    sheep: Vec<Vec<DVec2>>,
    phase: Vec<&'static str>,
}

/// Runs `simulate`.
pub fn simulate(a: SimulateArgs) -> Result<(), String> {
    let params = a.params.params()?;
    let method = a.method.method()?;
    let mut world = World::new(params, &method, a.seed).map_err(|e| e.to_string())?;
    let mut trace = a.trace.as_ref().map(|_| Trace {
        dog: vec![world.dog()],
        sheep: vec![world.sheep().to_vec()],
        phase: vec![world.phase().name()],
    });
    while world.step() {
        if let Some(t) = trace.as_mut() {
            t.dog.push(world.dog());
            t.sheep.push(world.sheep().to_vec());
            t.phase.push(world.phase().name());
        }
    }
    if let (Some(t), Some(path)) = (trace.as_mut(), a.trace.as_ref()) {
        // The final state (the step that reached the goal) is recorded too.
        if t.dog.len() < world.dog_trail().len() {
            t.dog.push(world.dog());
            t.sheep.push(world.sheep().to_vec());
            t.phase.push(world.phase().name());
        }
        write_trace(path, t)?;
    }
    let r = report(&world, &method, a.seed);
    if a.json {
        println!("{}", serde_json::to_string(&r).map_err(|e| e.to_string())?);
    } else {
        let mut out = String::new();
        let _ = writeln!(
            out,
            "method     {}{}",
            r.method,
            r.operator
                .as_deref()
                .map(|o| format!(" ({o})"))
                .unwrap_or_default()
        );
        let _ = writeln!(
            out,
            "flock      N = {}, rho = {}, seed = {}, model = {}",
            r.n, r.rho, r.seed, r.model
        );
        if let (Some(w0), Some(w)) = (r.initial_route_cost, r.route_cost) {
            let _ = writeln!(out, "route      W = {w:.4} (random initial route {w0:.4})");
        }
        let _ = writeln!(out, "success    {}", r.success);
        let _ = writeln!(
            out,
            "steps      {}{}",
            r.steps,
            if r.success { "" } else { " (censored at T)" }
        );
        let _ = writeln!(out, "distance   J = {:.4}", r.distance);
        print!("{out}");
    }
    Ok(())
}

fn write_trace(path: &std::path::Path, t: &Trace) -> Result<(), String> {
    let is_csv = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("csv"));
    let text = if is_csv {
        let mut s = String::from("k,agent,x,y,phase\n");
        for (k, (dog, sheep)) in t.dog.iter().zip(&t.sheep).enumerate() {
            let _ = writeln!(s, "{k},dog,{},{},{}", dog.x, dog.y, t.phase[k]);
            for (i, x) in sheep.iter().enumerate() {
                let _ = writeln!(s, "{k},{i},{},{},{}", x.x, x.y, t.phase[k]);
            }
        }
        s
    } else {
        #[derive(Serialize)]
        struct J<'a> {
            dog: Vec<[f64; 2]>,
            sheep: Vec<Vec<[f64; 2]>>,
            phase: &'a [&'static str],
        }
        let j = J {
            dog: t.dog.iter().map(|p| p.to_array()).collect(),
            sheep: t
                .sheep
                .iter()
                .map(|s| s.iter().map(|p| p.to_array()).collect())
                .collect(),
            phase: &t.phase,
        };
        serde_json::to_string(&j).map_err(|e| e.to_string())?
    };
    write_file(path, &text)
}

/// `sheepdog placement`.
#[derive(Debug, Args)]
pub struct PlacementArgs {
    #[command(flatten)]
    params: ParamArgs,
    /// The seed.
    #[arg(long, default_value_t = 1)]
    seed: u64,
}

/// Runs `placement`: prints {"sheep", "velocity", "dog", "goal", "initial_radius", "seed", "params"}.
pub fn placement(a: PlacementArgs) -> Result<(), String> {
    let params = a.params.params()?;
    let flock = place(&params, a.seed).map_err(|e| e.to_string())?;
    let out = serde_json::json!({
        "seed": a.seed,
        "initial_radius": params.initial_radius(),
        "sheep": flock.positions.iter().map(|p| p.to_array()).collect::<Vec<_>>(),
        "velocity": flock.velocities.iter().map(|p| p.to_array()).collect::<Vec<_>>(),
        "dog": params.dog_start.to_array(),
        "goal": params.goal.to_array(),
        "params": params,
    });
    println!("{out}");
    Ok(())
}

/// `sheepdog step`.
#[derive(Debug, Args)]
pub struct StepArgs {
    /// The state as JSON (a file, or `-`/absent for stdin).
    input: Option<PathBuf>,
}

/// The input of `step`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StepInput {
    /// x_i[k].
    pub sheep: Vec<[f64; 2]>,
    /// v_i[k − 1]; zeros if absent.
    #[serde(default)]
    pub prev_velocity: Option<Vec<[f64; 2]>>,
    /// x_d[k].
    pub dog: [f64; 2],
    /// Parameter overrides (Table 1 otherwise); `n`, `density` and `dog_start` are ignored.
    #[serde(default)]
    pub params: Option<Params>,
}

/// The output of `step`.
#[derive(Debug, Serialize)]
pub struct StepOutput {
    /// x_i[k + 1].
    pub sheep: Vec<[f64; 2]>,
    /// v_i[k].
    pub velocity: Vec<[f64; 2]>,
    /// x_d[k + 1].
    pub dog: [f64; 2],
}

/// One synchronous FAT step of an explicit state (the cross-implementation check).
pub fn step_state(input: StepInput) -> Result<StepOutput, String> {
    let mut params = input.params.unwrap_or_default();
    let positions: Vec<DVec2> = input.sheep.iter().map(|&p| DVec2::from_array(p)).collect();
    let velocities: Vec<DVec2> = match input.prev_velocity {
        Some(v) => v.iter().map(|&p| DVec2::from_array(p)).collect(),
        None => vec![DVec2::ZERO; positions.len()],
    };
    params.dog_start = DVec2::from_array(input.dog);
    params.max_steps = params.max_steps.max(1);
    let flock = Flock {
        positions,
        velocities,
    };
    let mut world =
        World::from_flock(params, flock, Guidance::Fat(Fat)).map_err(|e| e.to_string())?;
    // A state already in the goal is still advanced: `step` is the bare dynamics, not a run.
    world.force_step();
    Ok(StepOutput {
        sheep: world.sheep().iter().map(|p| p.to_array()).collect(),
        velocity: world
            .flock()
            .velocities
            .iter()
            .map(|p| p.to_array())
            .collect(),
        dog: world.dog().to_array(),
    })
}

/// Runs `step`.
pub fn step(a: StepArgs) -> Result<(), String> {
    let source = a
        .input
        .as_ref()
        .map_or_else(|| "stdin".to_string(), |p| p.display().to_string());
    let input: StepInput = parse_json(&read_input(a.input.as_deref())?, &source)?;
    let out = step_state(input)?;
    println!(
        "{}",
        serde_json::to_string(&out).map_err(|e| e.to_string())?
    );
    Ok(())
}

/// `sheepdog compare`.
#[derive(Debug, Args)]
pub struct CompareArgs {
    #[command(flatten)]
    params: ParamArgs,
    /// The seed (the same settled flock for every row).
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// The route solvers of the proposed method to compare (comma-separated).
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "reverse,exchange,jump,two-opt"
    )]
    operators: Vec<String>,
    /// RLS iterations.
    #[arg(long, default_value_t = 10_000)]
    iterations: u64,
    /// When Operation B starts: all-joined or pseudocode.
    #[arg(long, default_value_t = SwitchRule::AllJoined, value_parser = choice::<SwitchRule>())]
    switch: SwitchRule,
    /// Over which sheep "nearest" ranges in Operation A: gathered or all.
    #[arg(long, default_value_t = NearestScope::Gathered, value_parser = choice::<NearestScope>())]
    nearest: NearestScope,
    /// Print a JSON array instead of a table.
    #[arg(long)]
    json: bool,
}

/// Runs `compare`: FAT and the proposed method (each solver) on the same settled flock.
pub fn compare(a: CompareArgs) -> Result<(), String> {
    let params = a.params.params()?;
    let options = ProposedOptions {
        switch: a.switch,
        nearest: a.nearest,
    };
    let mut methods = vec![Method::Fat];
    for op in &a.operators {
        methods.push(Method::Proposed {
            solver: solver_from(op, a.iterations)?,
            options,
        });
    }
    let mut rows = Vec::new();
    for m in &methods {
        let mut w = World::new(params.clone(), m, a.seed).map_err(|e| e.to_string())?;
        w.run();
        rows.push(report(&w, m, a.seed));
    }
    if a.json {
        #[derive(Serialize)]
        struct Row<'a> {
            method: &'a str,
            operator: Option<&'a str>,
            success: bool,
            steps: u32,
            distance: f64,
            route_cost: Option<f64>,
            initial_route_cost: Option<f64>,
        }
        let out: Vec<Row> = rows
            .iter()
            .map(|r| Row {
                method: &r.method,
                operator: r.operator.as_deref(),
                success: r.success,
                steps: r.steps,
                distance: r.distance,
                route_cost: r.route_cost,
                initial_route_cost: r.initial_route_cost,
            })
            .collect();
        println!(
            "{}",
            serde_json::to_string(&out).map_err(|e| e.to_string())?
        );
    } else {
        println!(
            "N = {}, rho = {}, seed = {}, model = {}",
            params.n, params.density, a.seed, rows[0].model
        );
        println!(
            "{:<10} {:<9} {:>7} {:>7} {:>12} {:>12}",
            "method", "operator", "success", "k_end", "J", "W"
        );
        for r in &rows {
            println!(
                "{:<10} {:<9} {:>7} {:>7} {:>12.3} {:>12}",
                r.method,
                r.operator.as_deref().unwrap_or("-"),
                r.success,
                r.steps,
                r.distance,
                r.route_cost
                    .map_or_else(|| "-".to_string(), |w| format!("{w:.3}"))
            );
        }
    }
    Ok(())
}
