//! Phase 2: the herding world, advanced by fixed steps.

use serde::Serialize;
use wasm_bindgen::prelude::*;

use super::convert::{
    f64s, from_js, parse_method, parse_params, parse_replan, parse_seed, sheep_index, strictly,
    to_js,
};
use super::{FieldError, Outcome, Phase, RouteDesign};
use crate::choice::Choice;
use crate::guidance::{ProposedOptions, ReplanOptions, Replanner};
use crate::params::MAX_DOGS;
use crate::route::Plan;
use crate::world::World;

/// The slots of [`Simulation::snapshot_ptr`]'s `Float64Array` (JS: `snap[SimulationSlot.DogX]`).
#[wasm_bindgen]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SimulationSlot {
    /// The step k.
    K = 0,
    /// J\[k\] (eq. 9).
    Distance = 1,
    /// The sheep within g_r of x_g.
    InGoal = 2,
    /// How the run stands: an [`Outcome`] value.
    Outcome = 3,
    /// What the dog is doing: a [`Phase`] value.
    Phase = 4,
    /// x_d\[k\].x
    DogX = 5,
    /// x_d\[k\].y
    DogY = 6,
    /// The sheep the dog was attracted to in the last step (t\[k\] or t̃\[k\], 0-based); −1 before the first step.
    Target = 7,
    /// π_ν, the sheep whose position is the provisional destination (gather phase, 0-based), else −1.
    Destination = 8,
    /// The sheep positions x_i\[k\] (`Float64Array` of `SheepLen` values).
    SheepPtr = 9,
    /// 2N.
    SheepLen = 10,
    /// The dog's trail x_d\[0..=k\] (`Float64Array` of `TrailLen` values; stable for the run: the core reserves
    /// [`Simulation::trail_capacity`] points).
    TrailPtr = 11,
    /// 2(k + 1).
    TrailLen = 12,
    /// J\[0..=k\] (`Float64Array` of `DistanceTrailLen` values; stable pointer).
    DistanceTrailPtr = 13,
    /// k + 1.
    DistanceTrailLen = 14,
    /// The set I in joining order (`Uint32Array` of `GatheredLen` sheep indices); length 0 under FAT.
    GatheredPtr = 15,
    /// |I|.
    GatheredLen = 16,
    /// ν (1-based; N + 1 once every sheep joined), 0 under FAT.
    Nu = 17,
    /// The re-plans so far (0 unless the method re-plans).
    Replans = 18,
    /// The re-plans that changed the order (redraw the route when it changes).
    RouteVersion = 19,
    /// The step k of each re-plan so far, in order (`Uint32Array`; its length is the `Replans` slot). The
    /// pointer may move when a re-plan is added: read it here every frame.
    ReplanStepsPtr = 20,
    /// M, the number of dogs (1: the paper's one dog).
    Dogs = 21,
    /// Every dog's row (`Float64Array` of [`DogLayout::Stride`] × M values; stable pointer): dog j (0-based)'s
    /// field f at `DogLayout.Stride * j + f` ([`DogLayout`]). Dog 1's row repeats `DogX`, `DogY`, `TrailPtr`,
    /// `TrailLen` and `Target`.
    DogsPtr = 22,
}

/// The fields of one dog's row in the [`SimulationSlot::DogsPtr`] view (JS:
/// `dogs[DogLayout.Stride * j + DogLayout.Distance]`), dogs 0-based (the page shows dog j + 1).
#[wasm_bindgen]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DogLayout {
    /// x_dj\[k\].x
    X = 0,
    /// x_dj\[k\].y
    Y = 1,
    /// J_j\[k\], this dog's path length (eq. 9 for one dog; the team's J is their sum, [`SimulationSlot::Distance`]).
    Distance = 2,
    /// This dog's trail x_dj\[0..=k\] (`Float64Array` of `TrailLen` values; stable for the run, reserved for
    /// [`Simulation::trail_capacity`] points).
    TrailPtr = 3,
    /// 2(k + 1).
    TrailLen = 4,
    /// The sheep this dog was attracted to in the last step (0-based); −1 before the first step.
    Target = 5,
    /// The sheep this dog was repelled from in the last step (0-based); −1 before the first step.
    Nearest = 6,
    /// This dog's planned route, its sheep in visiting order (`Uint32Array` of `RouteLen` 0-based indices;
    /// [`crate::World::route`]), under the proposed method; null (length 0) otherwise or for a dog the split gave
    /// no sheep. With one dog it is the order π ([`Simulation::order_ptr`]).
    RoutePtr = 7,
    /// The length of this dog's route.
    RouteLen = 8,
    /// The `f64` per dog.
    Stride = 9,
}

/// [`DogLayout::Stride`] as a `usize`.
const DOG_STRIDE: usize = DogLayout::Stride as usize;

impl SimulationSlot {
    /// Every slot, in snapshot order.
    pub const ALL: [SimulationSlot; 23] = [
        SimulationSlot::K,
        SimulationSlot::Distance,
        SimulationSlot::InGoal,
        SimulationSlot::Outcome,
        SimulationSlot::Phase,
        SimulationSlot::DogX,
        SimulationSlot::DogY,
        SimulationSlot::Target,
        SimulationSlot::Destination,
        SimulationSlot::SheepPtr,
        SimulationSlot::SheepLen,
        SimulationSlot::TrailPtr,
        SimulationSlot::TrailLen,
        SimulationSlot::DistanceTrailPtr,
        SimulationSlot::DistanceTrailLen,
        SimulationSlot::GatheredPtr,
        SimulationSlot::GatheredLen,
        SimulationSlot::Nu,
        SimulationSlot::Replans,
        SimulationSlot::RouteVersion,
        SimulationSlot::ReplanStepsPtr,
        SimulationSlot::Dogs,
        SimulationSlot::DogsPtr,
    ];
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
    replans: usize,
    replan_steps: Vec<u32>,
    /// M.
    dogs: usize,
    /// Each dog's J_j, dog 1 first (the CLI's `dog_distances`).
    dog_distances: Vec<f64>,
    /// max_j J_j (the CLI's `max_distance`).
    max_distance: f64,
    /// FAT's target rule with several dogs (the core's name; no effect with one).
    fat_dogs: &'static str,
    /// How eq. 7 combines several dogs (the core's name; no effect with one).
    flight_combine: &'static str,
    /// Each dog's route under the proposed method (the CLI's `routes`, 0-based), empty otherwise.
    routes: Vec<Vec<usize>>,
}

/// One re-plan, for the inspector ([`Simulation::replan`]).
#[derive(Serialize)]
struct ReplanView {
    step: u32,
    cause: &'static str,
    current_cost: f64,
    solved_cost: f64,
    adopted: bool,
}

/// Phase 2: the herding world (sections 2 and 3.2), advanced by fixed steps; wraps one core [`World`].
#[wasm_bindgen]
pub struct Simulation {
    inner: World,
    snapshot: [f64; SimulationSlot::ALL.len()],
    /// Every dog's row ([`DogLayout`]), M rows used (boxed: its pointer, kept in the snapshot, must not move
    /// when the object does).
    dogs: Box<[f64; DOG_STRIDE * MAX_DOGS]>,
    /// The step of each re-plan so far (the core's records, copied as they appear: one push per re-plan).
    replan_steps: Vec<u32>,
    /// How many of them changed the order.
    route_version: usize,
}

impl Simulation {
    /// The wrapped core world.
    pub(crate) fn core(&self) -> &World {
        &self.inner
    }

    fn wrap(inner: World) -> Self {
        let mut sim = Self {
            inner,
            snapshot: [0.0; SimulationSlot::ALL.len()],
            dogs: Box::new([0.0; DOG_STRIDE * MAX_DOGS]),
            replan_steps: Vec::new(),
            route_version: 0,
        };
        sim.refresh();
        sim
    }

    /// Brings the snapshot (and the re-plan steps) up to date after a change.
    fn refresh(&mut self) {
        let replans = self.inner.replans();
        for r in &replans[self.replan_steps.len()..] {
            self.replan_steps.push(r.step);
            self.route_version += usize::from(r.adopted);
        }
        self.refresh_dogs();
        for slot in SimulationSlot::ALL {
            self.snapshot[slot as usize] = self.value(slot);
        }
    }

    /// Fills every dog's row ([`DogLayout`]).
    fn refresh_dogs(&mut self) {
        let w = &self.inner;
        let pack = w.dogs();
        let commands = w.last_commands();
        for (j, row) in self
            .dogs
            .chunks_exact_mut(DOG_STRIDE)
            .take(pack.len())
            .enumerate()
        {
            let trail = w.trail(j).unwrap_or_default();
            let command = commands.get(j);
            row[DogLayout::X as usize] = pack.positions()[j].x;
            row[DogLayout::Y as usize] = pack.positions()[j].y;
            row[DogLayout::Distance as usize] = pack.distances()[j];
            row[DogLayout::TrailPtr as usize] = f64s(trail) as usize as f64;
            row[DogLayout::TrailLen as usize] = (2 * trail.len()) as f64;
            row[DogLayout::Target as usize] = command.map_or(-1.0, |c| c.target as f64);
            row[DogLayout::Nearest as usize] = command.map_or(-1.0, |c| c.nearest as f64);
            let route = w.route(j).unwrap_or_default();
            row[DogLayout::RoutePtr as usize] = if route.is_empty() {
                0.0
            } else {
                route.as_ptr() as usize as f64
            };
            row[DogLayout::RouteLen as usize] = route.len() as f64;
        }
    }

    /// The proposed options and the re-planning settings (K checked against the design's T) of a re-planning
    /// world built from `design`.
    fn replanning_settings(
        design: &RouteDesign,
        options: JsValue,
        replan: JsValue,
    ) -> Result<(ProposedOptions, ReplanOptions), FieldError> {
        let options: ProposedOptions = from_js(options, "options")?;
        let replan = parse_replan(replan, design.core().params().max_steps)?;
        Ok((options, replan))
    }

    fn replanner(&self) -> Option<&Replanner> {
        self.inner.guidance().proposed().and_then(|p| p.replanner())
    }

    fn value(&self, slot: SimulationSlot) -> f64 {
        let w = &self.inner;
        let proposed = w.guidance().proposed();
        match slot {
            SimulationSlot::K => f64::from(w.k()),
            SimulationSlot::Distance => w.distance(),
            SimulationSlot::InGoal => w.in_goal() as f64,
            SimulationSlot::Outcome => f64::from(Outcome::from(w.outcome().kind()) as u8),
            SimulationSlot::Phase => f64::from(Phase::from(w.phase()) as u8),
            SimulationSlot::DogX => w.dog().x,
            SimulationSlot::DogY => w.dog().y,
            SimulationSlot::Target => w.last_command().map_or(-1.0, |c| c.target as f64),
            SimulationSlot::Destination => proposed
                .and_then(|p| p.destination_sheep())
                .map_or(-1.0, |s| s as f64),
            SimulationSlot::SheepPtr => f64s(w.sheep()) as usize as f64,
            SimulationSlot::SheepLen => (2 * w.sheep().len()) as f64,
            SimulationSlot::TrailPtr => f64s(w.dog_trail()) as usize as f64,
            SimulationSlot::TrailLen => (2 * w.dog_trail().len()) as f64,
            SimulationSlot::DistanceTrailPtr => w.distance_trail().as_ptr() as usize as f64,
            SimulationSlot::DistanceTrailLen => w.distance_trail().len() as f64,
            SimulationSlot::GatheredPtr => {
                proposed.map_or(std::ptr::null(), |p| p.gathered().as_ptr()) as usize as f64
            }
            SimulationSlot::GatheredLen => proposed.map_or(0, |p| p.gathered().len()) as f64,
            SimulationSlot::Nu => proposed.map_or(0, |p| p.nu()) as f64,
            SimulationSlot::Replans => self.replan_steps.len() as f64,
            SimulationSlot::RouteVersion => self.route_version as f64,
            SimulationSlot::ReplanStepsPtr => self.replan_steps.as_ptr() as usize as f64,
            SimulationSlot::Dogs => w.dogs().len() as f64,
            SimulationSlot::DogsPtr => self.dogs.as_ptr() as usize as f64,
        }
    }
}

#[wasm_bindgen]
impl Simulation {
    /// The settled flock of (`params`, `seed`) guided by `method` (`{method: "fat"}`,
    /// `{method: "proposed", solver: {…}}` or `{method: "replan", solver: {…}, replan: {every, drift, from}}`);
    /// the proposed and the re-planning method plan their route to the end here.
    ///
    /// # Errors
    /// Invalid parameters, method or seed; a solver that cannot handle the instance.
    #[wasm_bindgen(constructor)]
    pub fn new(params: JsValue, method: JsValue, seed: &str) -> Result<Simulation, FieldError> {
        let params = parse_params(params)?;
        let method = parse_method(method)?;
        let seed = parse_seed(seed)?;
        Ok(Self::wrap(World::new(params, &method, seed)?))
    }

    /// The settled flock of (`params`, `seed`) guided by FAT.
    ///
    /// # Errors
    /// Invalid parameters or seed.
    pub fn fat(params: JsValue, seed: &str) -> Result<Simulation, FieldError> {
        let params = parse_params(params)?;
        let seed = parse_seed(seed)?;
        Ok(Self::wrap(World::fat(params, seed)?))
    }

    /// The proposed method along the route `design` found, on the same settled flock (`options`:
    /// [`ProposedOptions`], `undefined` for the defaults).
    ///
    /// # Errors
    /// If the design has not finished (the route would not be the one the CLI plans), or bad options.
    pub fn from_design(design: &RouteDesign, options: JsValue) -> Result<Simulation, FieldError> {
        let options: ProposedOptions = from_js(options, "options")?;
        Ok(Self::wrap(design.core().to_world(options)?))
    }

    /// The proposed method along `plan`, a route planned elsewhere for `design` (a Web Worker's `planned`
    /// message, see [`super::worker_main`]), on the design's settled flock (`options`: [`ProposedOptions`],
    /// `undefined` for the defaults). With the plan of the same solver this is exactly
    /// [`Simulation::from_design`] once the design has finished, i.e. the CLI's run: the flock is a function of
    /// (params, seed), and the plan is checked against the design (its initial order and W, a permutation of
    /// the flock, its W recomputed on this flock bit for bit). The design itself is not stepped.
    ///
    /// # Errors
    /// A plan that is not shaped as `{order, cost, initial_cost, initial_order}` (field `plan`), or not this
    /// design's (field null); bad options.
    pub fn from_plan(
        design: &RouteDesign,
        plan: JsValue,
        options: JsValue,
    ) -> Result<Simulation, FieldError> {
        let plan: Plan = strictly(plan, "plan")?;
        let options: ProposedOptions = from_js(options, "options")?;
        Ok(Self::wrap(design.core().to_world_with(plan, options)?))
    }

    /// The re-planning method along the route `design` found, on the same settled flock, re-planning with
    /// `replan` (`{every: K, drift: D, from: "dog" | "destination"}`, a missing trigger off; `undefined`: the
    /// defaults, as `{method: "replan"}`) with the design's solver and seed: exactly
    /// `new Simulation(params, {method: "replan", solver, options, replan}, seed)`, the CLI's
    /// `sheepdog simulate --method replan` run.
    ///
    /// # Errors
    /// As [`Simulation::from_design`]; bad triggers (field `replan_every`, `replan_drift` or `replan_from`, with
    /// the core's message, as the CLI's).
    pub fn replanning_from_design(
        design: &RouteDesign,
        options: JsValue,
        replan: JsValue,
    ) -> Result<Simulation, FieldError> {
        let (options, replan) = Self::replanning_settings(design, options, replan)?;
        Ok(Self::wrap(
            design.core().to_replanning_world(options, replan)?,
        ))
    }

    /// As [`Simulation::from_plan`] for the re-planning method (`replan` as in
    /// [`Simulation::replanning_from_design`]): with the plan of the same solver, exactly
    /// [`Simulation::replanning_from_design`] once the design has finished.
    ///
    /// # Errors
    /// As [`Simulation::from_plan`] and [`Simulation::replanning_from_design`].
    pub fn replanning_from_plan(
        design: &RouteDesign,
        plan: JsValue,
        options: JsValue,
        replan: JsValue,
    ) -> Result<Simulation, FieldError> {
        let plan: Plan = strictly(plan, "plan")?;
        let (options, replan) = Self::replanning_settings(design, options, replan)?;
        Ok(Self::wrap(
            design
                .core()
                .to_replanning_world_with(plan, options, replan)?,
        ))
    }

    /// One step k → k + 1; returns whether the run is still going.
    pub fn step(&mut self) -> bool {
        let going = self.inner.step();
        self.refresh();
        going
    }

    /// At most `steps` steps; returns whether the run is still going.
    pub fn advance(&mut self, steps: u32) -> bool {
        let going = self.inner.advance(steps);
        self.refresh();
        going
    }

    /// Runs to success or censoring.
    pub fn finish(&mut self) {
        self.inner.run();
        self.refresh();
    }

    /// The snapshot of [`SimulationSlot`] values (`Float64Array` of [`Simulation::snapshot_len`] values), as
    /// of the last change.
    pub fn snapshot_ptr(&self) -> *const f64 {
        self.snapshot.as_ptr()
    }

    /// The number of snapshot slots.
    pub fn snapshot_len(&self) -> usize {
        self.snapshot.len()
    }

    /// T, the censoring time.
    pub fn max_steps(&self) -> u32 {
        self.inner.params().max_steps
    }

    /// N.
    pub fn n(&self) -> usize {
        self.inner.sheep().len()
    }

    /// The method's name (one of `choices().method.names`).
    pub fn method(&self) -> String {
        self.inner.guidance().kind().name().to_string()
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

    /// Points reserved for each trail: T + 1 (the trail pointers do not move during a run).
    pub fn trail_capacity(&self) -> usize {
        self.inner.params().max_steps as usize + 1
    }

    /// The order π followed now (`Uint32Array`; stable pointer): the planned order, as rewritten by each re-plan
    /// that changed it (the `RouteVersion` slot); length 0 under FAT.
    pub fn order_ptr(&self) -> *const usize {
        self.inner
            .guidance()
            .proposed()
            .map_or(std::ptr::null(), |p| p.order().as_ptr())
    }

    /// N under the proposed and the re-planning method, else 0.
    pub fn order_len(&self) -> usize {
        self.inner
            .guidance()
            .proposed()
            .map_or(0, |p| p.order().len())
    }

    /// Whether sheep `i` is in I.
    ///
    /// # Errors
    /// If `i` ≥ N (field `index`).
    pub fn is_gathered(&self, i: u32) -> Result<bool, FieldError> {
        let i = sheep_index(i, self.n())?;
        Ok(self
            .inner
            .guidance()
            .proposed()
            .is_some_and(|p| p.is_gathered(i)))
    }

    /// The position x_i\[k\] of sheep `i` as `[x, y]`.
    ///
    /// # Errors
    /// If `i` ≥ N (field `index`).
    pub fn sheep_position(&self, i: u32) -> Result<Vec<f64>, FieldError> {
        let p = self.inner.sheep()[sheep_index(i, self.n())?];
        Ok(vec![p.x, p.y])
    }

    /// The sheep positions the order followed now was planned on (`Float64Array`, 2N values; stable pointer):
    /// x_i\[0\] until the first re-plan, then the positions at the last re-plan (the drift trigger's reference);
    /// null unless the method re-plans.
    pub fn planned_positions_ptr(&self) -> *const f64 {
        self.replanner()
            .map_or(std::ptr::null(), |r| f64s(r.planned_positions()))
    }

    /// 2N if the method re-plans, else 0.
    pub fn planned_positions_len(&self) -> usize {
        self.replanner()
            .map_or(0, |r| 2 * r.planned_positions().len())
    }

    /// Re-plan `i` (0-based, in order): `{step, cause, current_cost, solved_cost, adopted}` (`cause`: `every`,
    /// `drift` or `both`; both W on the re-plan's instance; `adopted`: whether the solved order replaced the
    /// current one).
    ///
    /// # Errors
    /// If there is no re-plan `i` (field `index`).
    pub fn replan(&self, i: u32) -> Result<JsValue, FieldError> {
        let replans = self.inner.replans();
        let r = replans.get(i as usize).ok_or_else(|| {
            FieldError::from(crate::Error::out_of_range(
                "index",
                i,
                format!("a re-plan index in 0..{}", replans.len()),
            ))
        })?;
        to_js(&ReplanView {
            step: r.step,
            cause: r.cause.name(),
            current_cost: r.current_cost,
            solved_cost: r.solved_cost,
            adopted: r.adopted,
        })
    }

    /// The re-planning settings in use, `{every, drift, from}` (a trigger that is off is null); null unless the
    /// method re-plans.
    ///
    /// # Errors
    /// None in practice (a conversion failure would be a bug).
    pub fn replan_options(&self) -> Result<JsValue, FieldError> {
        let options = self.replanner().map(Replanner::options);
        to_js(&options)
    }

    /// W of the planned route; NaN under FAT.
    pub fn route_cost(&self) -> f64 {
        self.inner.plan().map_or(f64::NAN, |p| p.cost)
    }

    /// `{success, steps, distance, outcome, k_end, phase, in_goal, n, method, route_cost, route_initial_cost,
    /// joins, replans, replan_steps, dogs, dog_distances, max_distance, fat_dogs, flight_combine, routes}` (`steps`/`success`/`distance` as the CLI's `--json`; names as [`outcome_names`](super::outcome_names),
    /// [`phase_names`](super::phase_names) and `choices().method.names`).
    ///
    /// # Errors
    /// None in practice (a conversion failure would be a bug).
    pub fn summary(&self) -> Result<JsValue, FieldError> {
        let w = &self.inner;
        let s = w.summary();
        let plan = w.plan();
        to_js(&SimulationSummary {
            success: s.success,
            steps: s.steps,
            distance: s.distance,
            outcome: w.outcome().kind().name(),
            k_end: w.outcome().k_end(),
            phase: w.phase().name(),
            in_goal: w.in_goal(),
            n: self.n(),
            method: w.guidance().kind().name(),
            route_cost: plan.map(|p| p.cost),
            route_initial_cost: plan.map(|p| p.initial_cost),
            joins: w.guidance().proposed().map_or(0, |p| p.joins().len()),
            replans: self.replan_steps.len(),
            replan_steps: self.replan_steps.clone(),
            dogs: w.dogs().len(),
            dog_distances: w.dogs().distances().to_vec(),
            max_distance: w.dogs().max_distance(),
            fat_dogs: w.params().fat_dogs.name(),
            flight_combine: w.params().flight_combine.name(),
            routes: (0..w.route_count())
                .map(|j| w.route(j).unwrap_or_default().to_vec())
                .collect(),
        })
    }

    /// The parameters in use, as a plain object.
    ///
    /// # Errors
    /// None in practice (a conversion failure would be a bug).
    pub fn params(&self) -> Result<JsValue, FieldError> {
        to_js(self.inner.params())
    }
}
