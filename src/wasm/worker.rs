//! The Web Worker entry: each worker of the page's pool (`www/pool.js`) holds its own instance of this module,
//! and `www/worker.js` only loads it and calls [`worker_main`], which answers the page's messages here, in Rust,
//! through web-sys (`DedicatedWorkerGlobalScope`, `MessageEvent`, `postMessage`, `performance.now()`).
//!
//! # Messages (plain objects)
//! In, from the page:
//! * `{type: "run", settings, jobs}`: run the jobs numbered `jobs` (numbers into the sweep's jobs in grid order,
//!   as [`super::SweepRun::pending`] gives them) of the sweep of `settings` (see [`super::sweep`]). Out: the
//!   finished runs in groups, `{type: "rows", jobs, lines, ms}` (`jobs[i]`'s CSV row as the core writes it in
//!   `lines[i]`, its run's time in this worker in `ms[i]`), one group at most every [`ROWS_EVERY_MS`] and the
//!   last at the end of the batch, then `{type: "ran", jobs, ms}`. (One message a group, not a run: a fast run
//!   takes under a millisecond, and every message is a task on the page's main thread.)
//! * `{type: "plan", id, params, solver, seed}`: plan the route of (params, seed) with `solver` to the end, as
//!   [`crate::RouteDesign`] does. Out: `{type: "planned", id, plan, ms}` (`plan`: the core's
//!   [`crate::route::Plan`], `{order, cost, initial_cost, initial_order}`), for
//!   [`super::Simulation::from_plan`]; a long search also sends `{type: "planning", id, iteration, budget,
//!   cost}` about ten times a second.
//! * `{type: "open", id, text, name}`: read a runs CSV. Out: `{type: "opened", id, file}` with what
//!   [`super::open_runs`] returns.
//!
//! Out on start: `{type: "ready", version}`; on any failure: `{type: "error", id, job, message, field}` (the
//! job or request it concerns; the worker then takes the next message). A worker runs one message at a time, to
//! the end: the page cancels by terminating the worker.
//!
//! A worker computes exactly what the main thread (and the CLI) computes: the same core, the same functions
//! ([`run_job`], [`crate::RouteDesign::finish`]); only the place differs.

use std::cell::RefCell;

use serde::Serialize;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{DedicatedWorkerGlobalScope, MessageEvent};

use super::convert::{from_js, parse_params, parse_seed, to_js, FieldError};
use super::sweep::{open_runs, parse_sweep};
use crate::experiment::grid::{Config, Job, Shard};
use crate::experiment::record::to_line;
use crate::experiment::runner::run_job;
use crate::route::Solver;
use crate::world;

/// The sweep a worker last ran: its settings (as sent), configuration and jobs.
struct Current {
    settings: String,
    config: Config,
    jobs: Vec<Job>,
}

thread_local! {
    static CURRENT: RefCell<Option<Current>> = const { RefCell::new(None) };
}

/// What a worker sends back.
#[derive(Serialize)]
#[serde(tag = "type", rename_all = "kebab-case")]
enum Reply {
    Ready {
        version: &'static str,
    },
    Rows {
        jobs: Vec<u32>,
        lines: Vec<String>,
        ms: Vec<f64>,
    },
    Ran {
        jobs: usize,
        ms: f64,
    },
    Planning {
        id: f64,
        iteration: f64,
        budget: f64,
        cost: f64,
    },
    Planned {
        id: f64,
        plan: crate::route::Plan,
        ms: f64,
    },
    Error {
        id: Option<f64>,
        job: Option<u32>,
        message: String,
        field: Option<&'static str>,
        /// The error's kind ([`FieldError`]'s codes).
        code: &'static str,
    },
}

/// The least time between two groups of finished rows sent to the page, in milliseconds of the worker's clock.
const ROWS_EVERY_MS: f64 = 50.0;

/// Finished rows not sent yet (see [`ROWS_EVERY_MS`]).
#[derive(Default)]
struct Outbox {
    jobs: Vec<u32>,
    lines: Vec<String>,
    ms: Vec<f64>,
}

impl Outbox {
    /// Sends the rows held, if any, and empties the box.
    fn send(&mut self, me: &Scope) {
        if self.jobs.is_empty() {
            return;
        }
        me.post(&Reply::Rows {
            jobs: std::mem::take(&mut self.jobs),
            lines: std::mem::take(&mut self.lines),
            ms: std::mem::take(&mut self.ms),
        });
    }
}

/// The worker's scope and clock.
struct Scope {
    scope: DedicatedWorkerGlobalScope,
    performance: web_sys::Performance,
}

impl Scope {
    /// The scope of the dedicated worker this runs in.
    fn here() -> Result<Self, FieldError> {
        let scope: DedicatedWorkerGlobalScope = js_sys::global()
            .dyn_into()
            .map_err(|_| FieldError::general("worker_main runs in a dedicated Web Worker only"))?;
        let performance = scope
            .performance()
            .ok_or_else(|| FieldError::general("the worker has no performance clock"))?;
        Ok(Self { scope, performance })
    }

    fn now(&self) -> f64 {
        self.performance.now()
    }

    fn post(&self, reply: &Reply) {
        // A conversion or posting failure would be a bug; there is nobody else to tell.
        if let Ok(v) = to_js(reply) {
            let _ = self.scope.post_message(&v);
        }
    }

    fn post_value(&self, value: &JsValue) {
        let _ = self.scope.post_message(value);
    }
}

/// `data[key]`.
fn get(data: &JsValue, key: &str) -> JsValue {
    js_sys::Reflect::get(data, &JsValue::from_str(key)).unwrap_or(JsValue::UNDEFINED)
}

/// `data[key]` as a string, or an error naming the key.
fn text(data: &JsValue, key: &'static str) -> Result<String, FieldError> {
    get(data, key)
        .as_string()
        .ok_or_else(|| FieldError::on(key, format!("the message has no text {key}")))
}

/// Starts answering the page's messages (see the module documentation) and says `ready`. Call it once, in a
/// dedicated worker, after `init()`.
///
/// # Errors
/// Outside a dedicated worker (field null).
#[wasm_bindgen]
pub fn worker_main() -> Result<(), FieldError> {
    let me = Scope::here()?;
    let scope = me.scope.clone();
    let on_message = Closure::<dyn FnMut(MessageEvent)>::new(move |e: MessageEvent| {
        let data = e.data();
        let id = get(&data, "id").as_f64();
        if let Err((job, err)) = handle(&me, &data) {
            me.post(&Reply::Error {
                id,
                job,
                message: err.message().to_string(),
                field: err.field(),
                code: err.code(),
            });
        }
    });
    scope.set_onmessage(Some(on_message.as_ref().unchecked_ref()));
    // The handler lives as long as the worker.
    on_message.forget();
    Scope::here()?.post(&Reply::Ready {
        version: env!("CARGO_PKG_VERSION"),
    });
    Ok(())
}

/// Answers one message; an error comes with the job it concerns, if any.
fn handle(me: &Scope, data: &JsValue) -> Result<(), (Option<u32>, FieldError)> {
    let kind = text(data, "type").map_err(|e| (None, e))?;
    match kind.as_str() {
        "run" => run(me, data),
        "plan" => plan(me, data).map_err(|e| (None, e)),
        "open" => {
            let id = get(data, "id");
            let file = open_runs(
                &text(data, "text").map_err(|e| (None, e))?,
                &text(data, "name").map_err(|e| (None, e))?,
            )
            .map_err(|e| (None, e))?;
            let reply = js_sys::Object::new();
            let set = |k: &str, v: &JsValue| js_sys::Reflect::set(&reply, &k.into(), v);
            let _ = set("type", &"opened".into());
            let _ = set("id", &id);
            let _ = set("file", &file);
            me.post_value(&reply);
            Ok(())
        }
        other => Err((
            None,
            FieldError::on("type", format!("unknown message type {other:?}")),
        )),
    }
}

/// `{type: "run", settings, jobs}`.
fn run(me: &Scope, data: &JsValue) -> Result<(), (Option<u32>, FieldError)> {
    let settings = get(data, "settings");
    let key = js_sys::JSON::stringify(&settings)
        .map(String::from)
        .unwrap_or_default();
    let jobs: Vec<u32> = from_js(get(data, "jobs"), "jobs").map_err(|e| (None, e))?;
    let cached = CURRENT.with_borrow(|c| c.as_ref().is_some_and(|c| c.settings == key));
    if !cached {
        let sweep = parse_sweep(settings).map_err(|e| (None, e))?;
        let current = Current {
            settings: key,
            config: *sweep.config(),
            jobs: sweep.jobs(Shard::WHOLE),
        };
        CURRENT.set(Some(current));
    }
    let start = me.now();
    let mut outbox = Outbox::default();
    let mut sent = start;
    let result = CURRENT.with_borrow(|current| {
        let current = current.as_ref().expect("set above");
        for &job in &jobs {
            let Some(j) = current.jobs.get(job as usize) else {
                return Err((
                    Some(job),
                    FieldError::on(
                        "jobs",
                        format!("no job {job}: the sweep has {} jobs", current.jobs.len()),
                    ),
                ));
            };
            let t = me.now();
            let row = run_job(&current.config, j)
                .map_err(|e| (Some(job), FieldError::general(e.to_string())))?;
            let now = me.now();
            outbox.jobs.push(job);
            outbox.lines.push(to_line(&row));
            outbox.ms.push(now - t);
            if now - sent >= ROWS_EVERY_MS {
                outbox.send(me);
                sent = now;
            }
        }
        Ok(())
    });
    // The rows finished before a failure are results too.
    outbox.send(me);
    result?;
    me.post(&Reply::Ran {
        jobs: jobs.len(),
        ms: me.now() - start,
    });
    Ok(())
}

/// The plan of (`params`, `seed`) with `solver`, run to the end (what a worker's `plan` message computes, here
/// on the calling thread): `{order, cost, initial_cost, initial_order}`, for [`super::Simulation::from_plan`].
///
/// # Errors
/// Invalid parameters, solver or seed; a solver that cannot handle the flock.
#[wasm_bindgen]
pub fn plan_route(params: JsValue, solver: JsValue, seed: &str) -> Result<JsValue, FieldError> {
    let params = parse_params(params)?;
    let solver: Solver = from_js(solver, "solver")?;
    let mut design = world::RouteDesign::new(params, solver, parse_seed(seed)?)?;
    design.finish();
    to_js(&design.search().plan())
}

/// `{type: "plan", id, params, solver, seed}`.
fn plan(me: &Scope, data: &JsValue) -> Result<(), FieldError> {
    let id = get(data, "id").as_f64().unwrap_or(0.0);
    let params = parse_params(get(data, "params"))?;
    let solver: Solver = from_js(get(data, "solver"), "solver")?;
    let seed = parse_seed(&text(data, "seed")?)?;
    let start = me.now();
    let mut design = world::RouteDesign::new(params, solver, seed)?;
    let mut last = start;
    // Steps of about 20 ms (a growing batch), with a progress message every 100 ms.
    let mut batch = 1u64;
    while !design.is_done() {
        let t = me.now();
        design.step(batch);
        let dt = me.now() - t;
        if dt < 20.0 {
            batch = batch.saturating_mul(2);
        }
        if me.now() - last > 100.0 {
            last = me.now();
            let search = design.search();
            me.post(&Reply::Planning {
                id,
                iteration: search.progress().iteration as f64,
                budget: search.budget() as f64,
                cost: search.cost(),
            });
        }
    }
    me.post(&Reply::Planned {
        id,
        plan: design.search().plan(),
        ms: me.now() - start,
    });
    Ok(())
}
