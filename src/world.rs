//! One run: the flock, the dog, a guidance strategy and the metrics, advanced by a fixed step; and the route
//! design that precedes a run of the proposed method.
//!
//! One call of [`World::step`] is one time step k → k + 1 of eqs. 2 and 10, **synchronous**: the sheep velocities
//! (eq. 3) and the dog's command and velocity (eq. 11) are all computed from the state at k, then everything
//! moves. Before each step the world checks the goal condition (eq. 8) on the state at k; the first k at which
//! every sheep is within g_r of x_g is k_end (possibly 0, if the settled flock already sits in the goal). A run
//! that has not succeeded after T steps is **censored**: a failure, not an error. J (eq. 9) is the dog's path
//! length Σ_{k=1}^{k_end} ‖x_d\[k\] − x_d\[k−1\]‖.
//!
//! A run of the proposed method is built in two stages, which the page shows one after the other: a
//! [`RouteDesign`] (the settled flock of (parameters, seed) and a steppable [`RouteSearch`] on it), then, once
//! its search is done, the [`World`] that follows the planned route ([`RouteDesign::into_world`]).
//! [`World::new`] is exactly those two stages run back to back, so a design stepped in any batches and then
//! turned into a world is the same run, bit for bit. The re-planning method ([`Method::Replan`]) is built the
//! same way ([`RouteDesign::into_replanning_world`]); its re-plans then happen inside the world's steps, each
//! recorded with its step and new order ([`World::replans`]).
//!
//! The dog starts at x_d\[0\] = [`crate::sim::dog_start`]`(params, seed)`: Table 1's point, or a draw per seed
//! with `dog_start_mode = random`; the world's (and the design's) `params().dog_start` is that start.
//!
//! [`StepTerms`] ([`terms`]) shows what the next step will do: every term that moves each sheep and the dog from
//! the state at k, the command and the join test, the very numbers [`World::step`] then uses.
//!
//! Same (parameters, method, seed) ⇒ bit-identical trajectory: every operation is IEEE-754 `+ − × ÷ √` in a fixed
//! order, with no platform math function, no hashing of floats and no parallelism inside a run.

use glam::DVec2;
use serde::{Deserialize, Serialize};

use crate::choice::{impl_choice, Choice};
use crate::error::{Error, Result};
use crate::guidance::{
    DogCommand, Fat, Guidance, Method, Phase, Proposed, ProposedOptions, Replan, ReplanOptions,
    Replanner,
};
use crate::params::Params;
use crate::route::{Plan, Progress, RouteProblem, RouteSearch, SearchStep, Solver};
use crate::sim::dog::{control_velocity, DogGains};
use crate::sim::{dog_start, place, Flock, FlockDynamics};

/// `params` with `dog_start` set to the run's x_d\[0\] ([`crate::sim::dog_start`]).
fn with_dog_start(mut params: Params, seed: u64) -> Result<Params> {
    params.validate()?;
    params.dog_start = dog_start(&params, seed);
    Ok(params)
}

pub mod terms;

pub use terms::StepTerms;

/// How a run stands.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case", tag = "status")]
pub enum Outcome {
    /// Neither succeeded nor censored yet.
    Running,
    /// Every sheep reached the goal disk at step `k_end`.
    Success {
        /// The first k satisfying eq. 8.
        k_end: u32,
    },
    /// T steps passed without success.
    Censored,
}

impl Outcome {
    /// The outcome's kind (its name is the JSON `status`).
    #[must_use]
    pub fn kind(self) -> OutcomeKind {
        match self {
            Outcome::Running => OutcomeKind::Running,
            Outcome::Success { .. } => OutcomeKind::Success,
            Outcome::Censored => OutcomeKind::Censored,
        }
    }

    /// k_end, on success.
    #[must_use]
    pub fn k_end(self) -> Option<u32> {
        match self {
            Outcome::Success { k_end } => Some(k_end),
            Outcome::Running | Outcome::Censored => None,
        }
    }
}

/// The kind of an [`Outcome`], without its data.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum OutcomeKind {
    /// Neither succeeded nor censored yet.
    Running,
    /// Every sheep reached the goal disk (eq. 8).
    Success,
    /// T steps passed without success.
    Censored,
}

impl Choice for OutcomeKind {
    const FIELD: &'static str = "outcome";
    const ALL: &'static [Self] = &[
        OutcomeKind::Running,
        OutcomeKind::Success,
        OutcomeKind::Censored,
    ];

    fn name(self) -> &'static str {
        match self {
            OutcomeKind::Running => "running",
            OutcomeKind::Success => "success",
            OutcomeKind::Censored => "censored",
        }
    }
}

impl_choice!(serde: OutcomeKind);

/// A summary of a finished (or stopped) run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RunSummary {
    /// Whether eq. 8 was reached within T.
    pub success: bool,
    /// k_end on success, else the number of steps taken (T when censored).
    pub steps: u32,
    /// J: the dog's total distance over those steps.
    pub distance: f64,
}

/// The route design of a run of the proposed method: the settled flock of (parameters, seed) and a steppable
/// route search on it, started from the seed's random order (section 3.1).
///
/// Step it in any batches (the page runs one per frame), then turn it into the [`World`] that follows its plan
/// with [`RouteDesign::into_world`] or [`RouteDesign::to_world`]: the result is exactly
/// `World::new(params, &Method::Proposed { solver, options }, seed)`, the CLI's run.
#[derive(Debug, Clone)]
pub struct RouteDesign {
    params: Params,
    flock: Flock,
    search: RouteSearch,
    seed: u64,
}

impl RouteDesign {
    /// Places and settles the flock of (`params`, `seed`) and prepares `solver` on it (nothing is run yet).
    ///
    /// # Errors
    /// [`Error::OutOfRange`] for invalid parameters or solver budgets, on `n` for more sheep than the route
    /// planner takes, on `solver` for the exact solver beyond its size limit.
    pub fn new(params: Params, solver: Solver, seed: u64) -> Result<Self> {
        let params = with_dog_start(params, seed)?;
        let flock = place(&params, seed)?;
        let problem = RouteProblem::for_flock(&params, &flock)?;
        let search = RouteSearch::new(problem, solver, seed)?;
        Ok(Self {
            params,
            flock,
            search,
            seed,
        })
    }

    /// The run's seed.
    #[must_use]
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// Runs up to `k` more iterations of the search (see [`RouteSearch::step`]).
    pub fn step(&mut self, k: u64) -> Progress {
        self.search.step(k)
    }

    /// Runs one iteration of the search and reports it (for RLS the candidate move, its ΔW and whether it was
    /// kept; see [`RouteSearch::step_one`]); `None` once the search is done.
    pub fn step_one(&mut self) -> Option<SearchStep> {
        self.search.step_one()
    }

    /// Runs the search to the end of its budget.
    pub fn finish(&mut self) -> Progress {
        self.search.finish()
    }

    /// Starts or stops recording the search's W per iteration (see [`RouteSearch::record_trace`]).
    pub fn record_trace(&mut self, on: bool) {
        self.search.record_trace(on);
    }

    /// Whether the search's budget is spent (the design can become a world).
    #[must_use]
    pub fn is_done(&self) -> bool {
        self.search.progress().done
    }

    /// The parameters.
    #[must_use]
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// The settled flock (the state at k = 0 of the run).
    #[must_use]
    pub fn flock(&self) -> &Flock {
        &self.flock
    }

    /// The route search: progress, budget, orders, trace and plan.
    #[must_use]
    pub fn search(&self) -> &RouteSearch {
        &self.search
    }

    /// The world that follows the finished design's plan with `options`.
    ///
    /// # Errors
    /// [`Error::Input`] if the search has not finished (its route would not be the one [`World::new`] plans).
    pub fn into_world(self, options: ProposedOptions) -> Result<World> {
        let plan = self.finished_plan()?;
        World::with_plan(self.params, self.flock, plan, options)
    }

    /// As [`RouteDesign::into_world`], keeping the design (the page keeps it on screen).
    ///
    /// # Errors
    /// As [`RouteDesign::into_world`].
    pub fn to_world(&self, options: ProposedOptions) -> Result<World> {
        let plan = self.finished_plan()?;
        World::with_plan(self.params.clone(), self.flock.clone(), plan, options)
    }

    /// The world that follows `plan`, a plan computed elsewhere for this design (a Web Worker finished a copy of
    /// it), with `options`. The plan must be this search's: its initial order and W are the ones this design
    /// started from, its order visits every sheep once, and its W is this flock's W of that order, bit for bit.
    /// The world is then exactly [`RouteDesign::to_world`]'s once this design is finished with the same solver:
    /// the flock is this design's (a pure function of parameters and seed), and the route is the plan's.
    ///
    /// # Errors
    /// [`Error::Input`] naming what does not match; as [`World::with_plan`] otherwise.
    pub fn to_world_with(&self, plan: Plan, options: ProposedOptions) -> Result<World> {
        self.check_plan(&plan)?;
        World::with_plan(self.params.clone(), self.flock.clone(), plan, options)
    }

    /// As [`RouteDesign::to_world_with`], re-planning with `replan` (this design's solver and seed): exactly
    /// [`RouteDesign::to_replanning_world`]'s world once this design is finished with the same solver.
    ///
    /// # Errors
    /// As [`RouteDesign::to_world_with`]; as [`ReplanOptions::validate`] for bad triggers.
    pub fn to_replanning_world_with(
        &self,
        plan: Plan,
        options: ProposedOptions,
        replan: ReplanOptions,
    ) -> Result<World> {
        self.check_plan(&plan)?;
        self.replanning_world(plan, options, replan)
    }

    /// Whether `plan` is this search's plan (see [`RouteDesign::to_world_with`]).
    fn check_plan(&self, plan: &Plan) -> Result<()> {
        let search = &self.search;
        let mismatch = |what: &str| {
            Err(Error::Input(format!(
                "the plan was not made for this route design: {what}"
            )))
        };
        if plan.initial_order != search.initial_order()
            || plan.initial_cost.to_bits() != search.initial_cost().to_bits()
        {
            return mismatch("another initial order");
        }
        let mut seen = vec![false; self.flock.len()];
        if plan.order.len() != seen.len()
            || !plan
                .order
                .iter()
                .all(|&i| i < seen.len() && !std::mem::replace(&mut seen[i], true))
        {
            return mismatch("its order does not visit every sheep once");
        }
        if plan.cost.to_bits() != search.problem().cost(&plan.order).to_bits() {
            return mismatch("its W is not this flock's W of its order");
        }
        Ok(())
    }

    /// The world that follows the finished design's plan with `options`, re-planning with `replan` (the same
    /// solver and budget as the design, and the design's seed): exactly
    /// `World::new(params, &Method::Replan { solver, options, replan }, seed)`.
    ///
    /// # Errors
    /// As [`RouteDesign::into_world`]; as [`ReplanOptions::validate`] for bad triggers.
    pub fn into_replanning_world(
        self,
        options: ProposedOptions,
        replan: ReplanOptions,
    ) -> Result<World> {
        let plan = self.finished_plan()?;
        let replanning = self.replanning(replan);
        World::with_replanning(self.params, self.flock, plan, options, replanning)
    }

    /// As [`RouteDesign::into_replanning_world`], keeping the design.
    ///
    /// # Errors
    /// As [`RouteDesign::into_replanning_world`].
    pub fn to_replanning_world(
        &self,
        options: ProposedOptions,
        replan: ReplanOptions,
    ) -> Result<World> {
        let plan = self.finished_plan()?;
        self.replanning_world(plan, options, replan)
    }

    /// The re-planning world on a copy of this design's flock, following `plan`.
    fn replanning_world(
        &self,
        plan: Plan,
        options: ProposedOptions,
        replan: ReplanOptions,
    ) -> Result<World> {
        World::with_replanning(
            self.params.clone(),
            self.flock.clone(),
            plan,
            options,
            self.replanning(replan),
        )
    }

    /// Re-planning with `replan` and this design's solver and seed.
    fn replanning(&self, replan: ReplanOptions) -> Replanning {
        Replanning {
            replan,
            solver: self.search.solver(),
            seed: self.seed,
        }
    }

    fn finished_plan(&self) -> Result<Plan> {
        if self.is_done() {
            Ok(self.search.plan())
        } else {
            Err(Error::Input(
                "the route design has not finished: step or finish it first".into(),
            ))
        }
    }
}

/// How a world re-plans: the triggers, the route solver and the run's seed (for the re-plans' streams).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Replanning {
    /// The triggers and the path's start.
    pub replan: ReplanOptions,
    /// The solver (and budget) of every re-plan.
    pub solver: Solver,
    /// The run's seed.
    pub seed: u64,
}

/// The simulation state.
#[derive(Debug, Clone)]
pub struct World {
    params: Params,
    flock: Flock,
    dog: DVec2,
    dog_velocity: DVec2,
    k: u32,
    distance: f64,
    outcome: Outcome,
    in_goal: usize,
    guidance: Guidance,
    dynamics: FlockDynamics,
    gains: DogGains,
    command: Option<DogCommand>,
    dog_trail: Vec<DVec2>,
    distance_trail: Vec<f64>,
    plan: Option<Plan>,
}

impl World {
    /// The settled flock of (`params`, `seed`) with the dog at x_d\[0\], guided by FAT.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] if `params` is invalid.
    pub fn fat(params: Params, seed: u64) -> Result<Self> {
        Self::new(params, &Method::Fat, seed)
    }

    /// The settled flock of (`params`, `seed`), guided by `method`.
    ///
    /// The flock depends on (`params`, `seed`) only, never on the method, so FAT and every operator of the
    /// proposed method start from the identical flock. The proposed method plans its route on the settled
    /// flock with the same `seed` (the route search draws from its own stream): a [`RouteDesign`] run to the
    /// end, then [`RouteDesign::into_world`].
    ///
    /// # Errors
    /// As [`RouteDesign::new`] (FAT: invalid parameters only).
    pub fn new(params: Params, method: &Method, seed: u64) -> Result<Self> {
        match method {
            Method::Fat => {
                let params = with_dog_start(params, seed)?;
                let flock = place(&params, seed)?;
                Self::from_flock(params, flock, Guidance::Fat(Fat))
            }
            Method::Proposed { solver, options } => {
                let mut design = RouteDesign::new(params, *solver, seed)?;
                design.finish();
                design.into_world(*options)
            }
            Method::Replan {
                solver,
                options,
                replan,
            } => {
                replan.validate(params.max_steps)?;
                let mut design = RouteDesign::new(params, *solver, seed)?;
                design.finish();
                design.into_replanning_world(*options, *replan)
            }
        }
    }

    /// A world guided by the proposed method along an already planned route.
    ///
    /// # Errors
    /// As [`World::from_flock`]; [`Error::Input`] if the plan's order is not a permutation of the flock.
    pub fn with_plan(
        params: Params,
        flock: Flock,
        plan: Plan,
        options: ProposedOptions,
    ) -> Result<Self> {
        let strategy = Self::strategy(&params, &plan, options)?;
        Self::following(params, flock, plan, strategy)
    }

    /// A world guided by the re-planning method along an already planned route (planned on `flock`, at k = 0).
    ///
    /// # Errors
    /// As [`World::with_plan`]; as [`Replanner::new`] for bad triggers or solver budgets.
    pub fn with_replanning(
        params: Params,
        flock: Flock,
        plan: Plan,
        options: ProposedOptions,
        replanning: Replanning,
    ) -> Result<Self> {
        let replanner = Replanner::new(
            replanning.replan,
            replanning.solver,
            replanning.seed,
            &flock.positions,
            params.max_steps,
        )?;
        let strategy = Self::strategy(&params, &plan, options)?.with_replanner(replanner)?;
        Self::following(params, flock, plan, strategy)
    }

    /// The proposed strategy following `plan` with the radii r_d and g_r of `params`.
    fn strategy(params: &Params, plan: &Plan, options: ProposedOptions) -> Result<Proposed> {
        Proposed::new(
            plan.order.clone(),
            options,
            params.capture_radius,
            params.goal_radius,
        )
    }

    /// A world whose dog follows `plan` with `strategy`.
    fn following(params: Params, flock: Flock, plan: Plan, strategy: Proposed) -> Result<Self> {
        if plan.order.len() != flock.len() {
            return Err(Error::Input(format!(
                "the route visits {} sheep but the flock has {}",
                plan.order.len(),
                flock.len()
            )));
        }
        let mut world = Self::from_flock(params, flock, Guidance::Proposed(Box::new(strategy)))?;
        world.plan = Some(plan);
        Ok(world)
    }

    /// A world from an explicit flock and strategy, the dog at `params.dog_start`.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] if the dynamics parameters are invalid; as [`Flock::validate`] for the flock.
    pub fn from_flock(params: Params, flock: Flock, guidance: Guidance) -> Result<Self> {
        params.validate_dynamics()?;
        flock.validate()?;
        let dog = params.dog_start;
        let dynamics = FlockDynamics::new(&params);
        let gains = DogGains::from_params(&params);
        let capacity = params.max_steps as usize + 1;
        let mut dog_trail = Vec::with_capacity(capacity);
        dog_trail.push(dog);
        let mut distance_trail = Vec::with_capacity(capacity);
        distance_trail.push(0.0);
        let mut world = Self {
            params,
            flock,
            dog,
            dog_velocity: DVec2::ZERO,
            k: 0,
            distance: 0.0,
            outcome: Outcome::Running,
            in_goal: 0,
            guidance,
            dynamics,
            gains,
            command: None,
            dog_trail,
            distance_trail,
            plan: None,
        };
        world.check_goal();
        Ok(world)
    }

    fn check_goal(&mut self) {
        if self.outcome != Outcome::Running {
            return;
        }
        let (g, r2) = (
            self.params.goal,
            self.params.goal_radius * self.params.goal_radius,
        );
        self.in_goal = self
            .flock
            .positions
            .iter()
            .filter(|x| x.distance_squared(g) <= r2)
            .count();
        if self.in_goal == self.flock.len() {
            self.outcome = Outcome::Success { k_end: self.k };
        } else if self.k >= self.params.max_steps {
            self.outcome = Outcome::Censored;
        }
    }

    /// Advances one step k → k + 1 (no-op once finished). Returns whether the run is still going.
    pub fn step(&mut self) -> bool {
        if self.outcome != Outcome::Running {
            return false;
        }
        self.force_step()
    }

    /// Advances one step of the bare dynamics even if the run has finished (used by `sheepdog step`, which
    /// advances any given state). Returns whether the run is still going.
    pub fn force_step(&mut self) -> bool {
        let cmd = self
            .guidance
            .command(self.k, &self.flock.positions, self.dog, self.params.goal);
        let x = &self.flock.positions;
        let vd = control_velocity(
            &self.gains,
            self.dog,
            x[cmd.target],
            x[cmd.nearest],
            cmd.push_point,
        );
        self.dynamics.velocities(&self.flock, Some(self.dog));
        self.dynamics.apply(&mut self.flock);
        self.dog += vd;
        self.dog_velocity = vd;
        self.distance += vd.length();
        self.k += 1;
        self.command = Some(cmd);
        if self.dog_trail.len() == self.dog_trail.capacity() {
            // Only after a clone (which keeps length, not capacity) or past T: reserve the rest of the run at once,
            // so stepping stays allocation-free.
            let rest = (self.params.max_steps as usize + 1)
                .saturating_sub(self.dog_trail.len())
                .max(1);
            self.dog_trail.reserve_exact(rest);
            self.distance_trail.reserve_exact(rest);
        }
        self.dog_trail.push(self.dog);
        self.distance_trail.push(self.distance);
        self.check_goal();
        self.outcome == Outcome::Running
    }

    /// Steps until success or censoring; returns the summary.
    pub fn run(&mut self) -> RunSummary {
        while self.step() {}
        self.summary()
    }

    /// Steps at most `steps` times; returns whether the run is still going.
    pub fn advance(&mut self, steps: u32) -> bool {
        for _ in 0..steps {
            if !self.step() {
                return false;
            }
        }
        self.outcome == Outcome::Running
    }

    /// The summary so far.
    #[must_use]
    pub fn summary(&self) -> RunSummary {
        RunSummary {
            success: matches!(self.outcome, Outcome::Success { .. }),
            steps: self.k,
            distance: self.distance,
        }
    }

    /// The parameters.
    #[must_use]
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// The flock (positions x\[k\] and velocities v\[k − 1\]).
    #[must_use]
    pub fn flock(&self) -> &Flock {
        &self.flock
    }

    /// The sheep positions x_i\[k\].
    #[must_use]
    pub fn sheep(&self) -> &[DVec2] {
        &self.flock.positions
    }

    /// The dog's position x_d\[k\].
    #[must_use]
    pub fn dog(&self) -> DVec2 {
        self.dog
    }

    /// The dog's last velocity v_d\[k − 1\] (0 before the first step).
    #[must_use]
    pub fn dog_velocity(&self) -> DVec2 {
        self.dog_velocity
    }

    /// The dog's positions x_d\[0..=k\].
    #[must_use]
    pub fn dog_trail(&self) -> &[DVec2] {
        &self.dog_trail
    }

    /// J\[0..=k\]: the dog's cumulative distance after each step.
    #[must_use]
    pub fn distance_trail(&self) -> &[f64] {
        &self.distance_trail
    }

    /// The current step k.
    #[must_use]
    pub fn k(&self) -> u32 {
        self.k
    }

    /// J\[k\] (eq. 9).
    #[must_use]
    pub fn distance(&self) -> f64 {
        self.distance
    }

    /// The number of sheep within g_r of x_g.
    #[must_use]
    pub fn in_goal(&self) -> usize {
        self.in_goal
    }

    /// The outcome so far.
    #[must_use]
    pub fn outcome(&self) -> Outcome {
        self.outcome
    }

    /// The strategy and its state.
    #[must_use]
    pub fn guidance(&self) -> &Guidance {
        &self.guidance
    }

    /// The current phase.
    #[must_use]
    pub fn phase(&self) -> Phase {
        self.guidance.phase()
    }

    /// The route planned at k = 0 (proposed and re-planning methods); the order followed now is
    /// [`World::order`].
    #[must_use]
    pub fn plan(&self) -> Option<&Plan> {
        self.plan.as_ref()
    }

    /// The order π followed now (proposed and re-planning methods): the plan's, as rewritten by each adopted
    /// re-plan.
    #[must_use]
    pub fn order(&self) -> Option<&[usize]> {
        self.guidance.proposed().map(Proposed::order)
    }

    /// Every re-plan so far, with its step and new order (empty unless the method re-plans).
    #[must_use]
    pub fn replans(&self) -> &[Replan] {
        self.guidance.proposed().map_or(&[], Proposed::replans)
    }

    /// The command used in the last step (`None` before the first).
    #[must_use]
    pub fn last_command(&self) -> Option<DogCommand> {
        self.command
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn synchronous_update_by_hand() {
        // One sheep, no neighbours: its velocity is the flight term at k; the dog's is FAT at k.
        let params = Params::default();
        let flock = Flock::at_rest(vec![DVec2::new(-30.0, 40.0)]);
        let mut w = World::from_flock(params.clone(), flock, Guidance::Fat(Fat)).unwrap();
        w.step();
        // Dog at (-30,50), sheep 10 below: sheep moves 500/100 = 5 down; dog: 10*(0,-1) + 1000*(0,10)/1000 +
        // 4.5 * unit((-30,50)).
        assert_eq!(w.sheep()[0], DVec2::new(-30.0, 35.0));
        let u = DVec2::new(-30.0, 50.0) / DVec2::new(-30.0, 50.0).length();
        let expected =
            DVec2::new(-30.0, 50.0) + DVec2::new(0.0, -10.0) + DVec2::new(0.0, 10.0) + 4.5 * u;
        assert!((w.dog() - expected).length() < 1e-12);
        assert!((w.distance() - (expected - DVec2::new(-30.0, 50.0)).length()).abs() < 1e-12);
        assert_eq!(w.k(), 1);
    }

    #[test]
    fn success_at_k0_and_censoring() {
        let params = Params {
            max_steps: 3,
            ..Params::default()
        };
        let inside = Flock::at_rest(vec![DVec2::new(1.0, 1.0)]);
        let mut w = World::from_flock(params.clone(), inside, Guidance::Fat(Fat)).unwrap();
        assert_eq!(w.outcome(), Outcome::Success { k_end: 0 });
        assert!(!w.step());
        assert_eq!(
            w.summary(),
            RunSummary {
                success: true,
                steps: 0,
                distance: 0.0
            }
        );
        let far = Flock::at_rest(vec![DVec2::new(5000.0, 0.0)]);
        let mut w = World::from_flock(params, far, Guidance::Fat(Fat)).unwrap();
        let s = w.run();
        assert_eq!(w.outcome(), Outcome::Censored);
        assert!(!s.success);
        assert_eq!(s.steps, 3);
        assert_eq!(w.dog_trail().len(), 4);
    }

    #[test]
    fn bad_flocks_are_refused() {
        let p = Params::default();
        assert!(World::from_flock(p.clone(), Flock::at_rest(vec![]), Guidance::Fat(Fat)).is_err());
        let nan = Flock::at_rest(vec![DVec2::new(f64::NAN, 0.0)]);
        assert!(World::from_flock(p, nan, Guidance::Fat(Fat)).is_err());
    }

    #[test]
    fn outcome_names() {
        crate::choice::assert_serde_names::<OutcomeKind>();
        for o in [
            Outcome::Running,
            Outcome::Success { k_end: 3 },
            Outcome::Censored,
        ] {
            let json = serde_json::to_value(o).unwrap();
            assert_eq!(json["status"], o.kind().name(), "{json}");
        }
        assert_eq!(Outcome::Success { k_end: 3 }.k_end(), Some(3));
        assert_eq!(Outcome::Censored.k_end(), None);
    }

    #[test]
    fn a_design_stepped_in_batches_is_world_new() {
        let params = Params::with_flock(8, 0.001);
        let solver = Solver::Rls {
            operator: crate::route::Operator::Jump,
            iterations: 300,
        };
        let options = ProposedOptions::default();
        let mut design = RouteDesign::new(params.clone(), solver, 4).unwrap();
        design.record_trace(true);
        assert!(design.to_world(options).is_err(), "not finished yet");
        while !design.step(37).done {}
        assert_eq!(design.search().trace().len(), 301);
        let mut paged = design.to_world(options).unwrap();
        let mut direct = World::new(params, &Method::Proposed { solver, options }, 4).unwrap();
        assert_eq!(paged.plan(), direct.plan());
        assert_eq!(paged.run(), direct.run());
        assert_eq!(paged.dog_trail(), direct.dog_trail());
        assert_eq!(design.into_world(options).unwrap().plan(), direct.plan());
    }
}
