//! The browser bindings (`sheepdog::wasm`), tested in headless Chromium:
//! `wasm-pack test --headless --chrome --chromedriver /usr/bin/chromedriver -- --test web`
//! (or, without a browser, `wasm-pack test --node -- --test web`).
//!
//! * creating a simulation and a route design, stepping them, and reading the typed-array views;
//! * the per-frame snapshot (the one way a per-frame value crosses) equal to the core's state stepped alongside,
//!   bit for bit, after every kind of change, and the design's kept W equal to the core's recomputed one;
//! * the exported enums, option lists, defaults and limits equal to the core's;
//! * bad parameters, seeds, solvers and indices throwing JS `Error`s that name their `field` (never panicking);
//! * the teaching views (`Terms`, `RouteDesign::step_one`, `term_table`, `check_agent`): every term, the dog's
//!   decision and join test, the neighbour list and each RLS candidate move equal to the core's, bit for bit;
//! * a seed's result through the bindings equal, bit for bit, to the core run in the same module and to the
//!   native result pinned in `tests/common/pinned.rs` — `tests/wasm_parity.rs` asserts the same constants
//!   natively, so a divergence between native and wasm fails one of the two (and the e2e test compares the page
//!   with the CLI).
//!
//! One test target in modules: `errors` (bad input names its field), `runs` (simulations and route designs:
//! views, snapshots, the pinned runs), `choices` (enums, lists, seeds, readings), `teach` (the teaching views),
//! `sweep` (sweeps, runs CSVs); the helpers they share are here.
#![cfg(target_arch = "wasm32")]

use js_sys::{Array, Float64Array, Object, Reflect, Uint32Array, WebAssembly};
use sheepdog::choice::Choice;
use sheepdog::guidance::{self, Method, MethodKind, NearestScope, ProposedOptions, SwitchRule};
use sheepdog::params::{Alignment, MAX_DENSITY, MAX_N, MIN_DENSITY};
use sheepdog::route::{self, Operator, Solver};
use sheepdog::wasm::{
    self, DesignSlot, DogLayout, FieldError, Outcome, Phase, RouteDesign, Simulation,
    SimulationSlot,
};
use sheepdog::{ModelPreset, OutcomeKind, Params, World};
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);
#[path = "../common/pinned.rs"]
mod pinned;
use pinned::{Pinned, PINNED, PINNED_REPLAN};

const SEED: &str = "7";

fn obj(fields: &[(&str, JsValue)]) -> JsValue {
    let o = Object::new();
    for (k, v) in fields {
        Reflect::set(&o, &JsValue::from_str(k), v).unwrap();
    }
    o.into()
}

fn get(value: &JsValue, key: &str) -> JsValue {
    Reflect::get(value, &key.into()).unwrap()
}

fn paper_params() -> JsValue {
    obj(&[("n", 20.into()), ("density", 0.0012.into())])
}

fn rls(operator: &str, iterations: u32) -> JsValue {
    obj(&[
        ("solver", "rls".into()),
        ("operator", operator.into()),
        ("iterations", iterations.into()),
    ])
}

/// The JS value thrown for `r`'s error.
#[track_caller]
fn thrown<T>(r: Result<T, FieldError>) -> JsValue {
    let Err(e) = r else {
        panic!("expected an error")
    };
    e.into()
}

/// The thrown JS `Error`'s message and `field` property (`None` for null).
#[track_caller]
fn error<T>(r: Result<T, FieldError>) -> (String, Option<String>) {
    let v = thrown(r);
    let field = get(&v, "field");
    assert!(
        field.is_null() || field.is_string(),
        "field is a string or null: {field:?}"
    );
    let e = v.dyn_into::<js_sys::Error>().expect("a JS Error");
    (e.message().into(), field.as_string())
}

#[track_caller]
fn message<T>(r: Result<T, FieldError>) -> String {
    error(r).0
}

/// Asserts that `r` fails on `field` with a message starting with `start`.
#[track_caller]
fn fails_on<T>(r: Result<T, FieldError>, field: Option<&str>, start: &str) {
    let (m, f) = error(r);
    assert_eq!(f.as_deref(), field, "{m}");
    assert!(m.starts_with(start), "{m:?} should start with {start:?}");
}

/// The thrown JS `Error`'s `code` and `value` properties (`None` for null).
#[track_caller]
fn code_of<T>(r: Result<T, FieldError>) -> (String, Option<String>) {
    let v = thrown(r);
    let value = get(&v, "value");
    assert!(
        value.is_null() || value.is_string(),
        "value is a string or null: {value:?}"
    );
    (
        get(&v, "code").as_string().expect("code is a string"),
        value.as_string(),
    )
}

mod choices;
mod errors;
mod runs;
mod strombom;
mod sweep;
mod teach;

fn buffer() -> js_sys::ArrayBuffer {
    wasm_bindgen::memory()
        .dyn_into::<WebAssembly::Memory>()
        .unwrap()
        .buffer()
        .dyn_into()
        .unwrap()
}

fn f64_view(ptr: *const f64, len: usize) -> Vec<f64> {
    Float64Array::new_with_byte_offset_and_length(&buffer(), ptr as u32, len as u32).to_vec()
}

fn u32_view(ptr: *const usize, len: usize) -> Vec<u32> {
    Uint32Array::new_with_byte_offset_and_length(&buffer(), ptr as u32, len as u32).to_vec()
}

fn strings(a: &JsValue) -> Vec<String> {
    Array::from(a)
        .iter()
        .map(|v| v.as_string().unwrap())
        .collect()
}

fn summary_field(sim: &Simulation, field: &str) -> JsValue {
    get(&sim.summary().unwrap(), field)
}

/// The page's reads of a simulation's per-frame snapshot, by slot: every per-frame value crosses the boundary
/// once, as a [`SimulationSlot`] (the bindings have no getter for it), so the tests read it as the page does.
trait SimulationSnapshot {
    fn slot(&self, slot: SimulationSlot) -> f64;
    fn k(&self) -> u32 {
        self.slot(SimulationSlot::K) as u32
    }
    fn distance(&self) -> f64 {
        self.slot(SimulationSlot::Distance)
    }
    fn outcome(&self) -> Outcome {
        let v = self.slot(SimulationSlot::Outcome);
        [Outcome::Running, Outcome::Success, Outcome::Censored]
            .into_iter()
            .find(|&o| f64::from(o as u8) == v)
            .expect("an Outcome value")
    }
    fn running(&self) -> bool {
        self.outcome() == Outcome::Running
    }
    fn phase(&self) -> Phase {
        let v = self.slot(SimulationSlot::Phase);
        [Phase::Fat, Phase::Approach, Phase::Gather, Phase::Drive]
            .into_iter()
            .find(|&p| f64::from(p as u8) == v)
            .expect("a Phase value")
    }
    fn dog_x(&self) -> f64 {
        self.slot(SimulationSlot::DogX)
    }
    fn dog_y(&self) -> f64 {
        self.slot(SimulationSlot::DogY)
    }
    fn target(&self) -> i32 {
        self.slot(SimulationSlot::Target) as i32
    }
    fn destination(&self) -> i32 {
        self.slot(SimulationSlot::Destination) as i32
    }
    fn sheep_ptr(&self) -> *const f64 {
        self.slot(SimulationSlot::SheepPtr) as usize as *const f64
    }
    fn sheep_len(&self) -> usize {
        self.slot(SimulationSlot::SheepLen) as usize
    }
    fn trail_ptr(&self) -> *const f64 {
        self.slot(SimulationSlot::TrailPtr) as usize as *const f64
    }
    fn trail_len(&self) -> usize {
        self.slot(SimulationSlot::TrailLen) as usize
    }
    fn distance_trail_ptr(&self) -> *const f64 {
        self.slot(SimulationSlot::DistanceTrailPtr) as usize as *const f64
    }
    fn distance_trail_len(&self) -> usize {
        self.slot(SimulationSlot::DistanceTrailLen) as usize
    }
    fn gathered_len(&self) -> usize {
        self.slot(SimulationSlot::GatheredLen) as usize
    }
    fn nu(&self) -> usize {
        self.slot(SimulationSlot::Nu) as usize
    }
    fn replan_count(&self) -> usize {
        self.slot(SimulationSlot::Replans) as usize
    }
}

impl SimulationSnapshot for Simulation {
    fn slot(&self, slot: SimulationSlot) -> f64 {
        f64_view(self.snapshot_ptr(), self.snapshot_len())[slot as usize]
    }
}

/// The page's reads of a route design's per-frame snapshot, by [`DesignSlot`] (as [`SimulationSnapshot`]).
trait DesignSnapshot {
    fn slot(&self, slot: DesignSlot) -> f64;
    fn iteration(&self) -> f64 {
        self.slot(DesignSlot::Iteration)
    }
    fn accepted(&self) -> f64 {
        self.slot(DesignSlot::Accepted)
    }
    fn cost(&self) -> f64 {
        self.slot(DesignSlot::Cost)
    }
    fn done(&self) -> bool {
        self.slot(DesignSlot::Done) == 1.0
    }
    fn order_ptr(&self) -> *const usize {
        self.slot(DesignSlot::OrderPtr) as usize as *const usize
    }
    fn order_len(&self) -> usize {
        self.slot(DesignSlot::OrderLen) as usize
    }
    fn trace_ptr(&self) -> *const f64 {
        self.slot(DesignSlot::TracePtr) as usize as *const f64
    }
    fn trace_len(&self) -> usize {
        self.slot(DesignSlot::TraceLen) as usize
    }
}

impl DesignSnapshot for RouteDesign {
    fn slot(&self, slot: DesignSlot) -> f64 {
        f64_view(self.snapshot_ptr(), self.snapshot_len())[slot as usize]
    }
}

/// The simulation's snapshot, read as the page reads it, equals the state of `core`, the same run in the core
/// stepped alongside, bit for bit: every scalar slot, and the view behind every pointer slot.
#[track_caller]
fn assert_snapshot(sim: &Simulation, core: &World) {
    let snap = f64_view(sim.snapshot_ptr(), sim.snapshot_len());
    assert_eq!(snap.len(), SimulationSlot::ALL.len());
    let at = |slot: SimulationSlot| snap[slot as usize];
    let proposed = core.guidance().proposed();
    let index = |i: Option<usize>| i.map_or(-1.0, |i| i as f64);
    let scalar = |slot: SimulationSlot| -> Option<f64> {
        Some(match slot {
            SimulationSlot::K => f64::from(core.k()),
            SimulationSlot::Distance => core.distance(),
            SimulationSlot::InGoal => core.in_goal() as f64,
            SimulationSlot::Outcome => f64::from(Outcome::from(core.outcome().kind()) as u8),
            SimulationSlot::Phase => f64::from(Phase::from(core.phase()) as u8),
            SimulationSlot::DogX => core.dog().x,
            SimulationSlot::DogY => core.dog().y,
            SimulationSlot::Target => index(core.last_command().map(|c| c.target)),
            SimulationSlot::Destination => index(proposed.and_then(|p| p.destination_sheep())),
            SimulationSlot::SheepLen => (2 * core.sheep().len()) as f64,
            SimulationSlot::TrailLen => (2 * core.dog_trail().len()) as f64,
            SimulationSlot::DistanceTrailLen => core.distance_trail().len() as f64,
            SimulationSlot::GatheredLen => proposed.map_or(0, |p| p.gathered().len()) as f64,
            SimulationSlot::Nu => proposed.map_or(0, |p| p.nu()) as f64,
            SimulationSlot::Replans => core.replans().len() as f64,
            SimulationSlot::RouteVersion => {
                core.replans().iter().filter(|r| r.adopted).count() as f64
            }
            SimulationSlot::Dogs => core.dogs().len() as f64,
            SimulationSlot::SheepPtr
            | SimulationSlot::DogsPtr
            | SimulationSlot::TrailPtr
            | SimulationSlot::DistanceTrailPtr
            | SimulationSlot::GatheredPtr
            | SimulationSlot::ReplanStepsPtr => return None,
        })
    };
    let k = core.k();
    for slot in SimulationSlot::ALL {
        if let Some(expected) = scalar(slot) {
            assert_eq!(
                at(slot).to_bits(),
                expected.to_bits(),
                "{slot:?} at k = {k}"
            );
        }
    }
    let f64s = |ptr: SimulationSlot, len: SimulationSlot| {
        bits_of(&f64_view(at(ptr) as usize as *const f64, at(len) as usize))
    };
    assert_eq!(
        f64s(SimulationSlot::SheepPtr, SimulationSlot::SheepLen),
        bits_of(&flat(core.sheep())),
        "the sheep at k = {k}"
    );
    assert_eq!(
        f64s(SimulationSlot::TrailPtr, SimulationSlot::TrailLen),
        bits_of(&flat(core.dog_trail())),
        "the dog's trail at k = {k}"
    );
    assert_eq!(
        f64s(
            SimulationSlot::DistanceTrailPtr,
            SimulationSlot::DistanceTrailLen
        ),
        bits_of(core.distance_trail()),
        "J's trail at k = {k}"
    );
    // Every dog's row (DogLayout), its trail through the row's pointer.
    let m = core.dogs().len();
    let stride = DogLayout::Stride as usize;
    let rows = f64_view(
        at(SimulationSlot::DogsPtr) as usize as *const f64,
        stride * m,
    );
    for j in 0..m {
        let row = &rows[stride * j..stride * (j + 1)];
        let field = |f: DogLayout| row[f as usize];
        let p = core.dogs().positions()[j];
        let command = core.last_commands().get(j);
        assert_eq!(
            [field(DogLayout::X), field(DogLayout::Y)].map(f64::to_bits),
            p.to_array().map(f64::to_bits),
            "dog {j} at k = {k}"
        );
        assert_eq!(
            field(DogLayout::Distance).to_bits(),
            core.dogs().distances()[j].to_bits(),
            "J of dog {j} at k = {k}"
        );
        let route = core.route(j).unwrap_or_default();
        assert_eq!(
            field(DogLayout::RouteLen),
            route.len() as f64,
            "route of dog {j}"
        );
        if !route.is_empty() {
            assert_eq!(
                u32_view(
                    field(DogLayout::RoutePtr) as usize as *const usize,
                    route.len()
                ),
                route.iter().map(|&i| i as u32).collect::<Vec<_>>(),
                "route of dog {j}"
            );
        }
        assert_eq!(field(DogLayout::Target), index(command.map(|c| c.target)));
        assert_eq!(field(DogLayout::Nearest), index(command.map(|c| c.nearest)));
        assert_eq!(
            bits_of(&f64_view(
                field(DogLayout::TrailPtr) as usize as *const f64,
                field(DogLayout::TrailLen) as usize
            )),
            bits_of(&flat(core.trail(j).unwrap())),
            "the trail of dog {j} at k = {k}"
        );
    }
    if m == 1 {
        assert_eq!(
            rows[DogLayout::TrailPtr as usize],
            at(SimulationSlot::TrailPtr)
        );
    }
    let u32s = |ptr: SimulationSlot, len: usize| u32_view(at(ptr) as usize as *const usize, len);
    assert_eq!(
        u32s(
            SimulationSlot::GatheredPtr,
            at(SimulationSlot::GatheredLen) as usize
        ),
        proposed.map_or(Vec::new(), |p| p
            .gathered()
            .iter()
            .map(|&i| i as u32)
            .collect()),
        "I at k = {k}"
    );
    assert_eq!(
        u32s(
            SimulationSlot::ReplanStepsPtr,
            at(SimulationSlot::Replans) as usize
        ),
        core.replans().iter().map(|r| r.step).collect::<Vec<_>>(),
        "the re-plans' steps at k = {k}"
    );
}

/// The design's snapshot equals the state of `core`, the same search stepped alongside, bit for bit (W: the
/// core's recomputed W of the order).
#[track_caller]
fn assert_design_snapshot(d: &RouteDesign, core: &sheepdog::RouteDesign) {
    let snap = f64_view(d.snapshot_ptr(), d.snapshot_len());
    assert_eq!(snap.len(), DesignSlot::ALL.len());
    let search = core.search();
    let progress = search.progress();
    let scalar = |slot: DesignSlot| -> Option<f64> {
        Some(match slot {
            DesignSlot::Iteration => progress.iteration as f64,
            DesignSlot::Accepted => progress.accepted as f64,
            DesignSlot::Cost => search.problem().cost(search.order()),
            DesignSlot::Done => f64::from(u8::from(core.is_done())),
            DesignSlot::OrderLen => search.order().len() as f64,
            DesignSlot::TraceLen => search.trace().len() as f64,
            DesignSlot::OrderPtr | DesignSlot::TracePtr => return None,
        })
    };
    for slot in DesignSlot::ALL {
        if let Some(expected) = scalar(slot) {
            assert_eq!(
                snap[slot as usize].to_bits(),
                expected.to_bits(),
                "{slot:?} at iteration {}",
                progress.iteration
            );
        }
    }
    assert_eq!(
        u32_view(d.order_ptr(), d.order_len()),
        search.order().iter().map(|&i| i as u32).collect::<Vec<_>>()
    );
    assert_eq!(
        bits_of(&f64_view(d.trace_ptr(), d.trace_len())),
        bits_of(search.trace()),
        "the trace"
    );
    let plan = search.plan();
    assert_eq!(d.cost().to_bits(), plan.cost.to_bits(), "W is the full W");
}

fn bits_of(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

/// The DVec2s as a flat f64 list.
fn flat(v: &[glam::DVec2]) -> Vec<f64> {
    v.iter().flat_map(|p| [p.x, p.y]).collect()
}
