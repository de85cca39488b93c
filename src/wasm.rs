//! Browser bindings: a thin `#[wasm_bindgen]` layer over the core, for the demo page in `www/`.
//!
//! Nothing here models anything: every type wraps one core type and only translates (JS values in, numbers,
//! pointers and small summaries out). The shape follows the rustwasm Game of Life: JS reads the per-frame
//! arrays (sheep, dog trail, J trail, route, the set I) through typed-array views into wasm memory, built from
//! the `*_ptr` / `*_len` getters below; serde-wasm-bindgen is used only for parameters in and summaries out.
//!
//! # Conventions
//! * **Errors.** Every fallible call returns a `JsError` (a JS `Error`, thrown by the generated glue) whose
//!   message is the core's [`crate::Error`] text, e.g. `invalid n = 0: must be an integer in 1..=20000`. No
//!   call panics on any input; [`start`] installs `console_error_panic_hook` so a bug would still be readable.
//! * **Parameters** are plain JS objects deserialised into [`Params`] (every field optional, Table 1 defaults,
//!   unknown fields refused, then [`Params::validate`]); `undefined`/`null` means all defaults.
//!   Solvers are the core's [`Solver`] JSON form, e.g. `{solver: "rls", operator: "reverse", iterations: 10000}`,
//!   `{solver: "two-opt", restarts: 300}`, `{solver: "exact"}`; methods the core's [`Method`] form,
//!   `{method: "fat"}` or `{method: "proposed", solver: {…}, options: {…}}`.
//! * **Seeds** cross the boundary as **decimal strings** (`"7"`, `"18446744073709551615"`): the full u64 range
//!   of the CLI's `--seed`, with no BigInt juggling and no precision loss in URLs, inputs and data attributes.
//!   They are parsed here ([`check_seed`]), never in JS.
//! * **Views.** `*_ptr` is a byte offset into `memory.buffer`; `*_len` counts elements of the view's type:
//!   positions are `Float64Array`s of interleaved x, y (glam's `DVec2` is `#[repr(C)] {x, y}`, so `&[DVec2]` is
//!   a flat f64 array of twice the length), indices are `Uint32Array`s (`usize` is 32 bits on wasm32). A view
//!   must be rebuilt whenever `memory.buffer` changes (memory growth detaches the old buffer) and whenever a
//!   pointer changes. The dog and J trails are reserved for x_d[0..=T] up front by the core, so their pointers
//!   are stable for the whole run and one view of `trail_capacity()` points (T + 1: twice that many f64 for
//!   the dog's trail) serves every frame.
//! * Counters that may exceed 2³² (RLS iterations) are returned as `f64` (exact below 2⁵³).

use glam::DVec2;
use serde::{Deserialize, Serialize};
use wasm_bindgen::prelude::*;

use crate::choice::Choice;
use crate::error::Error;
use crate::guidance::{Method, Phase, ProposedOptions};
use crate::params::{self, ModelOptions, ModelPreset, Params};
use crate::route::{self, Solver};
use crate::world::{self, OutcomeKind, World};

/// Installs the panic hook (runs once when the module is instantiated).
#[wasm_bindgen(start)]
pub fn start() {
    console_error_panic_hook::set_once();
}

/// The crate version, e.g. `"0.1.0"`.
#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}

/// A fresh seed from the browser's CSPRNG (`crypto.getRandomValues`, through `getrandom`), as a decimal
/// string in 0..=4294967295 (short enough to read out in class; any u64 is accepted back).
///
/// # Errors
/// If the environment has no cryptographic random source.
#[wasm_bindgen]
pub fn random_seed() -> Result<String, JsError> {
    let seed = getrandom::u32().map_err(|e| JsError::new(&format!("no random source: {e}")))?;
    Ok(seed.to_string())
}

fn parse_seed(text: &str) -> Result<u64, Error> {
    let t = text.trim();
    if !t.is_empty() && t.bytes().all(|b| b.is_ascii_digit()) {
        if let Ok(seed) = t.parse::<u64>() {
            return Ok(seed);
        }
    }
    Err(Error::out_of_range(
        "seed",
        format!("{text:?}"),
        format!("an integer in 0..={}", u64::MAX),
    ))
}

/// Parses and normalises a seed (`" 007 "` → `"7"`).
///
/// # Errors
/// `invalid seed = …` unless `text` is a decimal integer in 0..=2⁶⁴ − 1.
#[wasm_bindgen]
pub fn check_seed(text: &str) -> Result<String, JsError> {
    Ok(parse_seed(text)?.to_string())
}

/// R_init = √(N / (π ρ)) (eq. 27), for the page's display next to ρ.
///
/// # Errors
/// `invalid n …` / `invalid density …` when N is not an integer in 1..=MAX_N or ρ is out of range.
#[wasm_bindgen]
pub fn initial_radius(n: f64, density: f64) -> Result<f64, JsError> {
    if !(n.fract() == 0.0 && n >= 1.0 && n <= params::MAX_N as f64) {
        return Err(
            Error::out_of_range("n", n, format!("an integer in 1..={}", params::MAX_N)).into(),
        );
    }
    params::validate_density(density)?;
    Ok(params::initial_radius(n as usize, density))
}

/// Validates a parameter object exactly as the constructors do.
///
/// # Errors
/// The first offending field.
#[wasm_bindgen]
pub fn check_params(params: JsValue) -> Result<(), JsError> {
    parse_params(params).map(|_| ())
}

/// Validates a solver object (`{solver: "rls", operator, iterations}` …) exactly as the constructors do.
///
/// # Errors
/// An unknown solver or operator, or an iteration/restart count out of range.
#[wasm_bindgen]
pub fn check_solver(solver: JsValue) -> Result<(), JsError> {
    let solver: Solver = from_js(solver, "solver")?;
    solver.validate()?;
    Ok(())
}

/// The model options of a named reading (`paper`, `raw`, `capped`, `raw-capped`, as the CLI's `--model`), as
/// the plain object to put in `params.model`.
///
/// # Errors
/// `invalid model …` for an unknown name.
#[wasm_bindgen]
pub fn model_options(name: &str) -> Result<JsValue, JsError> {
    to_js(&ModelOptions::preset(name.parse::<ModelPreset>()?))
}

/// The core's limits, for the page's help texts and input ranges.
#[derive(Serialize)]
struct Limits {
    n_max: usize,
    route_max_sheep: usize,
    exact_max_sheep: usize,
    density_min: f64,
    density_max: f64,
    max_iterations: u32,
    max_restarts: u32,
    default_iterations: u32,
    default_restarts: u32,
}

/// `{n_max, route_max_sheep, exact_max_sheep, density_min, density_max, max_iterations, max_restarts,
/// default_iterations, default_restarts}`.
#[wasm_bindgen]
pub fn limits() -> Result<JsValue, JsError> {
    to_js(&Limits {
        n_max: params::MAX_N,
        route_max_sheep: route::MAX_ROUTE_N,
        exact_max_sheep: route::MAX_EXACT_N,
        density_min: params::MIN_DENSITY,
        density_max: params::MAX_DENSITY,
        max_iterations: route::MAX_ITERATIONS,
        max_restarts: route::MAX_RESTARTS,
        default_iterations: route::DEFAULT_ITERATIONS,
        default_restarts: route::DEFAULT_RESTARTS,
    })
}

/// The phase names, indexed by [`Simulation::phase_code`]: `["fat", "approach", "gather", "drive"]`.
#[wasm_bindgen]
pub fn phase_names() -> Vec<String> {
    Phase::names().map(str::to_string).collect()
}

fn from_js<T: for<'de> Deserialize<'de> + Default>(
    value: JsValue,
    what: &str,
) -> Result<T, JsError> {
    if value.is_undefined() || value.is_null() {
        return Ok(T::default());
    }
    T::deserialize(strict::Strict(value)).map_err(|e| JsError::new(&format!("invalid {what}: {e}")))
}

/// serde-wasm-bindgen reads only a struct's declared fields (and aliases) from a JS object and silently ignores
/// the rest, which would defeat the core's `deny_unknown_fields` (a typo like `k_seperation` must be refused,
/// as it is from JSON). This deserializer checks an object's own keys against the struct's fields first, and
/// does so recursively for nested structs; everything else is serde-wasm-bindgen's.
mod strict {
    use serde::de::{self, value::StrDeserializer, DeserializeSeed, MapAccess, Visitor};
    use serde_wasm_bindgen::{Deserializer as Inner, Error};
    use wasm_bindgen::{JsCast, JsValue};

    pub struct Strict(pub JsValue);

    macro_rules! forward {
        ($($method:ident)*) => {$(
            fn $method<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, Error> {
                de::Deserializer::$method(Inner::from(self.0), visitor)
            }
        )*};
    }

    impl<'de> de::Deserializer<'de> for Strict {
        type Error = Error;

        forward! {
            deserialize_any deserialize_bool deserialize_i8 deserialize_i16 deserialize_i32 deserialize_i64
            deserialize_i128 deserialize_u8 deserialize_u16 deserialize_u32 deserialize_u64 deserialize_u128
            deserialize_f32 deserialize_f64 deserialize_char deserialize_str deserialize_string deserialize_bytes
            deserialize_byte_buf deserialize_option deserialize_unit deserialize_seq deserialize_map
            deserialize_identifier deserialize_ignored_any
        }

        fn deserialize_unit_struct<V: Visitor<'de>>(
            self,
            name: &'static str,
            v: V,
        ) -> Result<V::Value, Error> {
            de::Deserializer::deserialize_unit_struct(Inner::from(self.0), name, v)
        }

        fn deserialize_newtype_struct<V: Visitor<'de>>(
            self,
            name: &'static str,
            v: V,
        ) -> Result<V::Value, Error> {
            de::Deserializer::deserialize_newtype_struct(Inner::from(self.0), name, v)
        }

        fn deserialize_tuple<V: Visitor<'de>>(self, len: usize, v: V) -> Result<V::Value, Error> {
            de::Deserializer::deserialize_tuple(Inner::from(self.0), len, v)
        }

        fn deserialize_tuple_struct<V: Visitor<'de>>(
            self,
            name: &'static str,
            len: usize,
            v: V,
        ) -> Result<V::Value, Error> {
            de::Deserializer::deserialize_tuple_struct(Inner::from(self.0), name, len, v)
        }

        fn deserialize_enum<V: Visitor<'de>>(
            self,
            name: &'static str,
            variants: &'static [&'static str],
            v: V,
        ) -> Result<V::Value, Error> {
            de::Deserializer::deserialize_enum(Inner::from(self.0), name, variants, v)
        }

        fn deserialize_struct<V: Visitor<'de>>(
            self,
            name: &'static str,
            fields: &'static [&'static str],
            visitor: V,
        ) -> Result<V::Value, Error> {
            if !self.0.is_object() {
                return de::Deserializer::deserialize_struct(
                    Inner::from(self.0),
                    name,
                    fields,
                    visitor,
                );
            }
            let obj: js_sys::Object = self.0.unchecked_into();
            for key in js_sys::Object::keys(&obj).iter() {
                let key = key.as_string().unwrap_or_default();
                if !fields.contains(&key.as_str()) {
                    return Err(de::Error::unknown_field(&key, fields));
                }
            }
            visitor.visit_map(Fields {
                obj,
                fields,
                next: 0,
                value: None,
            })
        }
    }

    /// The declared fields present (not `undefined`) in an object, values deserialised strictly.
    struct Fields {
        obj: js_sys::Object,
        fields: &'static [&'static str],
        next: usize,
        value: Option<JsValue>,
    }

    impl<'de> MapAccess<'de> for Fields {
        type Error = Error;

        fn next_key_seed<K: DeserializeSeed<'de>>(
            &mut self,
            seed: K,
        ) -> Result<Option<K::Value>, Error> {
            while let Some(&field) = self.fields.get(self.next) {
                self.next += 1;
                let value = js_sys::Reflect::get(&self.obj, &JsValue::from_str(field))
                    .unwrap_or(JsValue::UNDEFINED);
                if !value.is_undefined() {
                    self.value = Some(value);
                    return seed
                        .deserialize(StrDeserializer::<Error>::new(field))
                        .map(Some);
                }
            }
            Ok(None)
        }

        fn next_value_seed<V: DeserializeSeed<'de>>(&mut self, seed: V) -> Result<V::Value, Error> {
            seed.deserialize(Strict(self.value.take().unwrap_or(JsValue::UNDEFINED)))
        }
    }
}

fn to_js<T: Serialize>(value: &T) -> Result<JsValue, JsError> {
    value
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(|e| JsError::new(&format!("cannot convert to JS: {e}")))
}

fn parse_params(value: JsValue) -> Result<Params, JsError> {
    let p: Params = from_js(value, "parameters")?;
    p.validate()?;
    Ok(p)
}

fn parse_method(value: JsValue) -> Result<Method, JsError> {
    if value.is_undefined() || value.is_null() {
        return Err(JsError::new(
            "invalid method: expected {method: \"fat\"} or {method: \"proposed\", solver: …}",
        ));
    }
    Method::deserialize(strict::Strict(value))
        .map_err(|e| JsError::new(&format!("invalid method: {e}")))
}

fn f64s(points: &[DVec2]) -> *const f64 {
    points.as_ptr().cast()
}

/// Phase 1: the route design on the settled flock, steppable (section 3.1).
///
/// Wraps the core [`world::RouteDesign`] (the settled flock of (params, seed) and a route search on it, started
/// from the seed's random order), recording W after every iteration (RLS) or round (two-opt) for the live plot.
/// Finishing it and handing it to [`Simulation::from_design`] gives exactly
/// `World::new(params, Method::Proposed{solver, ..}, seed)`, i.e. the CLI's
/// `sheepdog simulate --method proposed --seed …` run.
#[wasm_bindgen]
pub struct RouteDesign {
    inner: world::RouteDesign,
}

#[wasm_bindgen]
impl RouteDesign {
    /// Places and settles the flock of (`params`, `seed`) and prepares `solver` on it (nothing is run yet).
    ///
    /// # Errors
    /// Invalid parameters, seed or solver; more sheep than the route planner takes; `exact` beyond N = 20.
    #[wasm_bindgen(constructor)]
    pub fn new(params: JsValue, solver: JsValue, seed: &str) -> Result<RouteDesign, JsError> {
        let params = parse_params(params)?;
        let solver: Solver = from_js(solver, "solver")?;
        solver.validate()?;
        let seed = parse_seed(seed)?;
        let mut inner = world::RouteDesign::new(params, solver, seed)?;
        inner.record_trace(true);
        Ok(RouteDesign { inner })
    }

    /// Runs up to `count` more iterations (RLS), rounds (two-opt) or the whole solve (exact); returns whether
    /// the search is still going.
    pub fn step(&mut self, count: u32) -> bool {
        !self.inner.step(u64::from(count)).done
    }

    /// Runs the search to the end of its budget.
    pub fn finish(&mut self) {
        self.inner.finish();
    }

    /// Whether the budget is spent.
    pub fn done(&self) -> bool {
        self.inner.is_done()
    }

    /// Iterations (RLS) or rounds (two-opt) run; 1 once exact has solved.
    pub fn iteration(&self) -> f64 {
        self.inner.search().progress().iteration as f64
    }

    /// The total budget in the same unit as [`RouteDesign::iteration`].
    pub fn budget(&self) -> f64 {
        self.inner.search().budget() as f64
    }

    /// Accepted moves (RLS) or rounds (two-opt).
    pub fn accepted(&self) -> f64 {
        self.inner.search().progress().accepted as f64
    }

    /// W of the current order (the best so far: no solver here accepts a worse one), fully recomputed in
    /// O(N) — the CLI's `route_cost` once done. (The trace holds the search's running values, which may differ
    /// from it in the last bits.)
    pub fn cost(&self) -> f64 {
        let search = self.inner.search();
        search.problem().cost(search.order())
    }

    /// W of the random initial order.
    pub fn initial_cost(&self) -> f64 {
        self.inner.search().initial_cost()
    }

    /// The solver's name: `exchange`, `jump`, `reverse`, `two-opt` or `exact`.
    pub fn solver_name(&self) -> String {
        self.inner.search().solver().name().to_string()
    }

    /// N.
    pub fn n(&self) -> usize {
        self.inner.flock().len()
    }

    /// The settled sheep positions x_i[0] (`Float64Array`, 2N values).
    pub fn sheep_ptr(&self) -> *const f64 {
        f64s(&self.inner.flock().positions)
    }

    /// 2N.
    pub fn sheep_len(&self) -> usize {
        2 * self.inner.flock().len()
    }

    /// The current order π (`Uint32Array` of 0-based sheep indices).
    pub fn order_ptr(&self) -> *const usize {
        self.inner.search().order().as_ptr()
    }

    /// N.
    pub fn order_len(&self) -> usize {
        self.inner.search().order().len()
    }

    /// W after each iteration/round so far (`Float64Array`; entry 0 is the initial W). May move when it grows
    /// past its reservation (more than 2²⁴ iterations): re-read the pointer every frame.
    pub fn trace_ptr(&self) -> *const f64 {
        self.inner.search().trace().as_ptr()
    }

    /// The number of trace entries.
    pub fn trace_len(&self) -> usize {
        self.inner.search().trace().len()
    }

    /// The parameters in use (Table 1 defaults filled in), as a plain object.
    pub fn params(&self) -> Result<JsValue, JsError> {
        to_js(self.inner.params())
    }
}

/// A summary of a run, for the page's captions and the tests.
#[derive(Serialize)]
struct SimulationSummary {
    success: bool,
    steps: u32,
    distance: f64,
    outcome: &'static str,
    k_end: Option<u32>,
    phase: &'static str,
    in_goal: usize,
    n: usize,
    method: &'static str,
    route_cost: Option<f64>,
    route_initial_cost: Option<f64>,
    joins: usize,
}

/// Phase 2: the herding world (section 2 and 3.2), advanced by fixed steps.
#[wasm_bindgen]
pub struct Simulation {
    inner: World,
}

#[wasm_bindgen]
impl Simulation {
    /// The settled flock of (`params`, `seed`) guided by `method` (`{method: "fat"}` or
    /// `{method: "proposed", solver: {…}}`); the proposed method plans its route to the end here.
    ///
    /// # Errors
    /// Invalid parameters, method or seed; a solver that cannot handle the instance.
    #[wasm_bindgen(constructor)]
    pub fn new(params: JsValue, method: JsValue, seed: &str) -> Result<Simulation, JsError> {
        let params = parse_params(params)?;
        let method = parse_method(method)?;
        if let Some(solver) = method.solver() {
            solver.validate()?;
        }
        let seed = parse_seed(seed)?;
        Ok(Simulation {
            inner: World::new(params, &method, seed)?,
        })
    }

    /// The settled flock of (`params`, `seed`) guided by FAT.
    ///
    /// # Errors
    /// Invalid parameters or seed.
    pub fn fat(params: JsValue, seed: &str) -> Result<Simulation, JsError> {
        let params = parse_params(params)?;
        let seed = parse_seed(seed)?;
        Ok(Simulation {
            inner: World::fat(params, seed)?,
        })
    }

    /// The proposed method along the route `design` found, on the same settled flock (`options`:
    /// [`ProposedOptions`], `undefined` for the defaults).
    ///
    /// # Errors
    /// If the design has not finished (the route would not be the one the CLI plans), or bad options.
    pub fn from_design(design: &RouteDesign, options: JsValue) -> Result<Simulation, JsError> {
        let options: ProposedOptions = from_js(options, "options")?;
        Ok(Simulation {
            inner: design.inner.to_world(options)?,
        })
    }

    /// One step k → k + 1; returns whether the run is still going.
    pub fn step(&mut self) -> bool {
        self.inner.step()
    }

    /// At most `steps` steps; returns whether the run is still going.
    pub fn advance(&mut self, steps: u32) -> bool {
        self.inner.advance(steps)
    }

    /// Runs to success or censoring.
    pub fn finish(&mut self) {
        self.inner.run();
    }

    /// Whether the run is still going.
    pub fn running(&self) -> bool {
        self.inner.outcome().kind() == OutcomeKind::Running
    }

    /// 0 running, 1 success, 2 censored.
    pub fn outcome_code(&self) -> u8 {
        self.inner.outcome().kind().index() as u8
    }

    /// The step k.
    pub fn k(&self) -> u32 {
        self.inner.k()
    }

    /// T, the censoring time.
    pub fn max_steps(&self) -> u32 {
        self.inner.params().max_steps
    }

    /// J[k] (eq. 9).
    pub fn distance(&self) -> f64 {
        self.inner.distance()
    }

    /// Sheep within g_r of x_g.
    pub fn in_goal(&self) -> usize {
        self.inner.in_goal()
    }

    /// N.
    pub fn n(&self) -> usize {
        self.inner.sheep().len()
    }

    /// Index into [`phase_names`]: 0 fat, 1 approach, 2 gather, 3 drive.
    pub fn phase_code(&self) -> u8 {
        self.inner.phase().index() as u8
    }

    /// `"fat"` or `"proposed"`.
    pub fn method(&self) -> String {
        self.inner.guidance().kind().name().to_string()
    }

    /// x_d[k].x
    pub fn dog_x(&self) -> f64 {
        self.inner.dog().x
    }

    /// x_d[k].y
    pub fn dog_y(&self) -> f64 {
        self.inner.dog().y
    }

    /// The sheep the dog was attracted to in the last step (t[k] or t̃[k]); −1 before the first step.
    pub fn target(&self) -> i32 {
        self.inner.last_command().map_or(-1, |c| c.target as i32)
    }

    /// The point the flock was pushed towards in the last step (x_g or x_πν), x; NaN before the first step.
    pub fn push_x(&self) -> f64 {
        self.inner
            .last_command()
            .map_or(f64::NAN, |c| c.push_point.x)
    }

    /// As [`Simulation::push_x`], y.
    pub fn push_y(&self) -> f64 {
        self.inner
            .last_command()
            .map_or(f64::NAN, |c| c.push_point.y)
    }

    /// The sheep positions x_i[k] (`Float64Array`, 2N values).
    pub fn sheep_ptr(&self) -> *const f64 {
        f64s(self.inner.sheep())
    }

    /// 2N.
    pub fn sheep_len(&self) -> usize {
        2 * self.inner.sheep().len()
    }

    /// The dog's trail x_d[0..=k] (`Float64Array`, 2(k + 1) values; stable pointer).
    pub fn trail_ptr(&self) -> *const f64 {
        f64s(self.inner.dog_trail())
    }

    /// 2(k + 1).
    pub fn trail_len(&self) -> usize {
        2 * self.inner.dog_trail().len()
    }

    /// Points reserved for each trail: T + 1 (the trail pointers do not move during a run).
    pub fn trail_capacity(&self) -> usize {
        self.inner.params().max_steps as usize + 1
    }

    /// J[0..=k] (`Float64Array`, k + 1 values; stable pointer).
    pub fn distance_trail_ptr(&self) -> *const f64 {
        self.inner.distance_trail().as_ptr()
    }

    /// k + 1.
    pub fn distance_trail_len(&self) -> usize {
        self.inner.distance_trail().len()
    }

    /// The planned order π (`Uint32Array`); length 0 under FAT.
    pub fn order_ptr(&self) -> *const usize {
        self.inner
            .guidance()
            .proposed()
            .map_or(std::ptr::null(), |p| p.order().as_ptr())
    }

    /// N under the proposed method, else 0.
    pub fn order_len(&self) -> usize {
        self.inner
            .guidance()
            .proposed()
            .map_or(0, |p| p.order().len())
    }

    /// The set I in joining order (`Uint32Array`); length 0 under FAT.
    pub fn gathered_ptr(&self) -> *const usize {
        self.inner
            .guidance()
            .proposed()
            .map_or(std::ptr::null(), |p| p.gathered().as_ptr())
    }

    /// |I|.
    pub fn gathered_len(&self) -> usize {
        self.inner
            .guidance()
            .proposed()
            .map_or(0, |p| p.gathered().len())
    }

    /// Whether sheep `i` is in I.
    ///
    /// # Errors
    /// If `i` ≥ N.
    pub fn is_gathered(&self, i: u32) -> Result<bool, JsError> {
        let n = self.n();
        if i as usize >= n {
            return Err(
                Error::out_of_range("sheep index", i, format!("an integer in 0..{n}")).into(),
            );
        }
        Ok(self
            .inner
            .guidance()
            .proposed()
            .is_some_and(|p| p.is_gathered(i as usize)))
    }

    /// The position x_i[k] of sheep `i` as `[x, y]`.
    ///
    /// # Errors
    /// If `i` ≥ N.
    pub fn sheep_position(&self, i: u32) -> Result<Vec<f64>, JsError> {
        let sheep = self.inner.sheep();
        let p = sheep.get(i as usize).ok_or_else(|| {
            Error::out_of_range(
                "sheep index",
                i,
                format!("an integer in 0..{}", sheep.len()),
            )
        })?;
        Ok(vec![p.x, p.y])
    }

    /// π_ν, the sheep whose position is the provisional destination (gather phase), else −1.
    pub fn destination(&self) -> i32 {
        self.inner
            .guidance()
            .proposed()
            .and_then(|p| p.destination_sheep())
            .map_or(-1, |s| s as i32)
    }

    /// ν (1-based, N + 1 once every sheep joined); 0 under FAT.
    pub fn nu(&self) -> usize {
        self.inner.guidance().proposed().map_or(0, |p| p.nu())
    }

    /// W of the planned route; NaN under FAT.
    pub fn route_cost(&self) -> f64 {
        self.inner.plan().map_or(f64::NAN, |p| p.cost)
    }

    /// `{success, steps, distance, outcome, k_end, phase, in_goal, n, method, route_cost, route_initial_cost,
    /// joins}` (`steps`/`success`/`distance` as the CLI's `--json`).
    pub fn summary(&self) -> Result<JsValue, JsError> {
        let s = self.inner.summary();
        let outcome = self.inner.outcome();
        let proposed = self.inner.guidance().proposed();
        to_js(&SimulationSummary {
            success: s.success,
            steps: s.steps,
            distance: s.distance,
            outcome: outcome.kind().name(),
            k_end: outcome.k_end(),
            phase: self.inner.phase().name(),
            in_goal: self.inner.in_goal(),
            n: self.n(),
            method: self.inner.guidance().kind().name(),
            route_cost: self.inner.plan().map(|p| p.cost),
            route_initial_cost: self.inner.plan().map(|p| p.initial_cost),
            joins: proposed.map_or(0, |p| p.joins().len()),
        })
    }

    /// The parameters in use, as a plain object.
    pub fn params(&self) -> Result<JsValue, JsError> {
        to_js(self.inner.params())
    }
}
