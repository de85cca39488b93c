//! Browser bindings: a thin `#[wasm_bindgen]` layer over the core, for the classroom page in `www/`.
//!
//! Nothing here models anything: [`Simulation`] wraps one [`crate::World`], [`RouteDesign`] one
//! [`crate::world::RouteDesign`], and every function only translates (JS values in, numbers, pointers, names and
//! small summaries out). The shape follows the rustwasm Game of Life: JS reads per-frame data through typed-array
//! views into wasm memory and compares states against exported enums, never magic numbers.
//!
//! # Conventions
//! * **Errors.** Every fallible call throws a JS `Error` ([`FieldError`]) whose `message` is the core's
//!   [`crate::Error`] text, e.g. `invalid n = 0: must be an integer in 1..=20000`, and whose `field` property
//!   names the field at fault (`"n"`, `"density"`, `"seed"`, `"iterations"`, `"solver"`, …; `null` when no
//!   single field is). Nothing needs to read the message. No call panics on any input; [`start`] installs
//!   `console_error_panic_hook` so a bug would still be readable.
//! * **Parameters** are plain JS objects deserialised into [`Params`] (every field optional, Table 1 defaults,
//!   unknown fields refused, then [`Params::validate`]); `undefined`/`null` means all defaults.
//!   Solvers are the core's [`Solver`] JSON form, e.g. `{solver: "rls", operator: "reverse", iterations: 10000}`,
//!   `{solver: "two-opt", restarts: 2000}`, `{solver: "exact"}`; methods the core's
//!   [`crate::guidance::Method`] form, `{method: "fat"}`, `{method: "proposed", solver: {…}, options: {…}}` or
//!   `{method: "replan", solver: {…}, options: {…}, replan: {every: 100, drift: 20, from: "destination"}}`.
//!   The re-planning settings alone (the page's phase-1 design followed by
//!   [`Simulation::replanning_from_design`]) cross as the `replan` object, checked by [`check_replan`]; their
//!   errors name the CLI's settings `replan_every` (K), `replan_drift` (D) and `replan_from`. The dog's start
//!   is a parameter (`dog_start_mode: "fixed" | "random"`, the CLI's `--dog-start`).
//! * **Re-plans** of a run: their count, how many changed the order, and a `Uint32Array` of their steps are
//!   snapshot slots (`Replans`, `RouteVersion`, `ReplanStepsPtr`); the order followed now is the view at
//!   [`Simulation::order_ptr`] (stable), and [`Simulation::replan`] gives one re-plan's record.
//! * **Names, defaults and limits** come from the core: [`choices`] (every named option's values and default,
//!   from [`Choice`](crate::Choice)), [`limits`] (the `MAX_*` constants), [`default_params`] (Table 1),
//!   [`phase_names`] and [`outcome_names`]; [`check_choice`] validates a name as the core does, and
//!   [`solver_kind`] gives a solver's family (its JSON tag).
//! * **States** cross as exported C-style enums: [`Phase`] and [`Outcome`] (JS: `Phase.Gather`,
//!   `Outcome.Success`), translations of the core's [`crate::guidance::Phase`] and [`crate::OutcomeKind`]
//!   whose values are the core's [`Choice::index`](crate::Choice::index), so
//!   `phase_names()[Phase.Gather] === "gather"`.
//! * **One snapshot per frame.** Each object keeps its per-frame scalars (counters, costs, the dog, and the
//!   pointers and lengths of the per-frame arrays) in a small `f64` array, refreshed by every call that changes
//!   the state (construction, `step`, `advance`, `finish`). JS reads it through one `Float64Array` view of
//!   `snapshot_len()` values at `snapshot_ptr()`, indexed by the exported slot enums [`SimulationSlot`] and
//!   [`DesignSlot`] (`snap[SimulationSlot.DogX]`): no getter call per value, and no getter for it at all (the
//!   snapshot is a per-frame value's one way across). The snapshot's pointer is stable for the object's life
//!   (the object lives on the wasm heap once handed to JS).
//! * **Seeds** cross the boundary as **decimal strings** (`"7"`, `"18446744073709551615"`): the full u64 range
//!   of the CLI's `--seed`, with no BigInt juggling and no precision loss in URLs, inputs and data attributes.
//!   They are parsed here ([`check_seed`]), never in JS.
//! * **Views.** A `*_ptr` (method or slot) is a byte offset into `memory.buffer`; a `*_len` counts elements of
//!   the view's type: positions are `Float64Array`s of interleaved x, y (glam's `DVec2` is `#[repr(C)] {x, y}`,
//!   so `&[DVec2]` is a flat f64 array of twice the length), indices are `Uint32Array`s (`usize` is 32 bits on
//!   wasm32). A view must be rebuilt whenever `memory.buffer` changes (memory growth detaches the old buffer)
//!   and whenever a pointer changes. The dog and J trails are reserved for x_d\[0..=T\] up front by the core,
//!   so their pointers are stable for the whole run and one view of `trail_capacity()` points (T + 1: twice
//!   that many f64 for the dog's trail) serves every frame.
//! * Counters that may exceed 2³² (RLS iterations) are returned as `f64` (exact below 2⁵³).
//! * **Teaching views** (`terms.rs`): [`Terms`] holds the terms of the step a [`Simulation`] takes next (the
//!   force overlay and the inspector; computed on demand, one [`Terms::compute`] per frame while either is on),
//!   read through the [`TermsSlot`] snapshot and its views, laid out by [`TermsLayout`] (the core's layout,
//!   exported); [`RouteDesign::step_one`] runs one RLS iteration and keeps its candidate move in the
//!   [`MoveSlot`] snapshot; [`term_table`] gives each term's name, equation, symbol and Table 1 gain;
//!   [`check_agent`] reads the page's `inspect=` (sheep 1…N or `dog`). The exported enums [`SheepTerm`],
//!   [`DogTerm`], [`JoinKind`] and [`Operator`] are valued by the core's [`Choice::index`](crate::Choice::index).
//! * **Sweeps and workers** (`sweep.rs`, `worker.rs`): [`SweepRun`] is a sweep under `sheepdog sweep`'s settings
//!   (its method names through [`crate::experiment::grid::Sweep::with_method_names`], as the CLI) and the log of
//!   its runs as they arrive, in any order, written as the CLI writes them; [`open_runs`] reads a runs CSV;
//!   [`worker_main`] is a Web Worker's entry (sweep jobs, route plans, runs CSVs), and [`plan_route`] its plan on
//!   the calling thread, followed by [`Simulation::from_plan`].

use wasm_bindgen::prelude::*;

use crate::params::{ModelOptions, ModelPreset, Params};
use crate::route::Solver;

mod choices;
mod convert;
mod design;
mod simulation;
mod strict;
// The sweep view and the workers (`sweep-view`, a default feature): left out of the main view's lean module
// (`make wasm`'s www/pkg/sheepdog_bg.wasm, built with --no-default-features; docs/performance.md).
#[cfg(feature = "sweep-view")]
mod sweep;
mod terms;
#[cfg(feature = "sweep-view")]
mod worker;

pub use choices::{
    check_choice, choices, limits, outcome_names, phase_names, solver_kind, Outcome, Phase,
    StrombomMode,
};
pub use convert::FieldError;
pub use design::{DesignSlot, RouteDesign};
pub use simulation::{DogLayout, Simulation, SimulationSlot};
#[cfg(feature = "sweep-view")]
pub use sweep::{
    check_sweep, heatmap_metric_names, open_runs, runs_header, sweep_defaults, sweep_method_names,
    sweep_replan_keys, sweep_setting_keys, HeatmapMetric, SweepRun,
};
pub use terms::{
    check_agent, term_table, CommandLayout, DogTerm, JoinKind, MoveSlot, Operator, SheepTerm,
    Terms, TermsLayout, TermsSlot,
};
#[cfg(feature = "sweep-view")]
pub use worker::{plan_route, worker_main};

use convert::{from_js, parse_params, parse_replan, parse_seed, to_js};

/// Installs the panic hook (runs once when the module is instantiated).
#[wasm_bindgen(start)]
pub fn start() {
    console_error_panic_hook::set_once();
}

/// The crate version, e.g. `"0.1.0"`.
#[wasm_bindgen]
#[must_use]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}

/// A fresh seed from the browser's CSPRNG (`crypto.getRandomValues`, through `getrandom`), as a decimal
/// string in 0..=4294967295 (short enough to read out in class; any u64 is accepted back).
///
/// # Errors
/// If the environment has no cryptographic random source (`field` null).
#[wasm_bindgen]
pub fn random_seed() -> Result<String, FieldError> {
    let seed =
        getrandom::u32().map_err(|e| FieldError::general(format!("no random source: {e}")))?;
    Ok(seed.to_string())
}

/// Parses and normalises a seed (`" 007 "` → `"7"`).
///
/// # Errors
/// `invalid seed = …` (field `seed`) unless `text` is a decimal integer in 0..=2⁶⁴ − 1.
#[wasm_bindgen]
pub fn check_seed(text: &str) -> Result<String, FieldError> {
    Ok(parse_seed(text)?.to_string())
}

/// R_init = √(N / (π ρ)) (eq. 27) of a parameter object (`{n, density}`; the rest Table 1), for the page's
/// display next to ρ.
///
/// # Errors
/// As [`check_params`].
#[wasm_bindgen]
pub fn initial_radius(params: JsValue) -> Result<f64, FieldError> {
    Ok(parse_params(params)?.initial_radius())
}

/// Validates a parameter object exactly as the constructors do.
///
/// # Errors
/// The first offending field.
#[wasm_bindgen]
pub fn check_params(params: JsValue) -> Result<(), FieldError> {
    parse_params(params).map(|_| ())
}

/// Checks a number of dogs M as the core does (1 ≤ M ≤ `limits().max_dogs`): the page's `dogs` field and URL key.
///
/// # Errors
/// `invalid dogs = 9: must be an integer in 1..=8` (field `dogs`).
#[wasm_bindgen]
pub fn check_dogs(m: f64) -> Result<(), FieldError> {
    // A whole number in range converts exactly; anything else is out of range (named as given).
    let whole = m.fract() == 0.0 && (1.0..=crate::params::MAX_DOGS as f64).contains(&m);
    if whole {
        // m ≤ MAX_DOGS.
        return Ok(crate::params::validate_dogs(m as usize)?);
    }
    Err(crate::Error::out_of_range(
        "dogs",
        m,
        format!("an integer in 1..={}", crate::params::MAX_DOGS),
    )
    .into())
}

/// Validates a solver object (`{solver: "rls", operator, iterations}` …) as far as it can be without a flock
/// ([`Solver::validate`]; the exact solver's size limit is checked when a design is built).
///
/// # Errors
/// An unknown solver or operator, or an iteration/restart count out of range.
#[wasm_bindgen]
pub fn check_solver(solver: JsValue) -> Result<(), FieldError> {
    let solver: Solver = from_js(solver, "solver")?;
    Ok(solver.validate()?)
}

/// Validates a re-planning object (`{every, drift, from}`; `undefined`: the defaults) for a run with the
/// parameters `params` (K must be at most their T) and returns it normalised (`{every, drift, from}`, a trigger
/// that is off null).
///
/// # Errors
/// As [`check_params`] for the parameters; a bad K, D or start on `replan_every`, `replan_drift` or
/// `replan_from`, with the core's message (the CLI's).
#[wasm_bindgen]
pub fn check_replan(replan: JsValue, params: JsValue) -> Result<JsValue, FieldError> {
    let params = parse_params(params)?;
    to_js(&parse_replan(replan, params.max_steps)?)
}

/// The model options of a named reading (a [`ModelPreset`] name, as the CLI's `--model`), as the plain object
/// to put in `params.model`.
///
/// # Errors
/// `invalid model …` (field `model`) for an unknown name.
#[wasm_bindgen]
pub fn model_options(name: &str) -> Result<JsValue, FieldError> {
    to_js(&ModelOptions::preset(name.parse::<ModelPreset>()?))
}

/// Table 1 (the core's `Params::default()`: N = 20, ρ = 0.0012, the paper's worked example), as a plain object.
///
/// # Errors
/// None in practice (a conversion failure would be a bug).
#[wasm_bindgen]
pub fn default_params() -> Result<JsValue, FieldError> {
    to_js(&Params::default())
}
