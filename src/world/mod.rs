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
//! [`RouteDesign`] (`design.rs`: the settled flock of (parameters, seed) and a steppable
//! [`RouteSearch`](crate::route::RouteSearch) on it), then, once its search is done, the [`World`] that follows
//! the planned route ([`RouteDesign::into_world`]).
//! [`World::new`] is exactly those two stages run back to back, so a design stepped in any batches and then
//! turned into a world is the same run, bit for bit. The re-planning method ([`Method::Replan`]) is built the
//! same way ([`RouteDesign::into_replanning_world`]); its re-plans then happen inside the world's steps, each
//! recorded with its step and new order ([`World::replans`]).
//!
//! The dog starts at x_d\[0\] = [`crate::sim::dog_start`]`(params, seed)`: Table 1's point, or a draw per seed
//! with `dog_start_mode = random`; the world's (and the design's) `params().dog_start` is that start.
//!
//! # Several dogs (an extension; docs/several-dogs.md)
//! With `params.dogs` = M > 1 the world holds M dogs in a [`Pack`] (fixed capacity, no allocation while stepping),
//! each moved by eq. 11 from its own FAT command ([`crate::guidance::fat::team_commands`] under `fat_dogs`), the
//! sheep fleeing all of them (`flight_combine`, [`crate::sim::flock::SheepLaw::combined_flight`]). J is then the
//! team's Σ_j J_j (each dog's in [`Pack::distances`]); [`World::dog`], [`World::dog_trail`] and
//! [`World::last_command`] are dog 1's ([`World::trail`] is any dog's). The proposed method takes several dogs too: [`World::new`] splits the
//! sheep among the dogs ([`crate::route::split`], under the option `split`) and each dog runs Algorithm 1 on its
//! own route ([`crate::guidance::Team`]; a dog whose sheep are all in the goal rests); [`World::route`] gives each
//! dog's route. The re-planning method and Strömbom's dog refuse M > 1 with an error naming `dogs`. With M = 1 a
//! step makes exactly the operations it made before the extension, and the one-dog proposed method never goes
//! through the split.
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
use crate::guidance::fat::team_commands;
use crate::guidance::{
    Decision, DogCommand, Fat, Guidance, Method, Phase, Proposed, ProposedOptions, Replan,
    ReplanOptions, Replanner, Team,
};
use crate::params::{Params, MAX_DOGS};
use crate::route::{plan_split, Plan, Solver, TeamPlan, TeamProblem};
use crate::sim::dog::{fixed_starts, DogLaw, Pack};
use crate::sim::placement::dog_starts;
use crate::sim::terms::DogTerms;
use crate::sim::{dog_start, place, Flock, FlockDynamics};

/// The error of a method that does not take several dogs (the re-planning method, Strömbom's dog).
fn refuse_dogs(params: &Params) -> Result<()> {
    refuse_dogs_in(
        params,
        "1 with this method (several dogs run FAT or the proposed method; the re-planning method and \
         Strömbom's dog take one dog, docs/several-dogs.md)",
    )
}

/// The error naming `dogs` when `params` has several dogs, with `expected` as its message.
fn refuse_dogs_in(params: &Params, expected: &str) -> Result<()> {
    if params.dogs > 1 {
        return Err(Error::out_of_range("dogs", params.dogs, expected));
    }
    Ok(())
}

/// `params` with `dog_start` set to the run's x_d\[0\] ([`crate::sim::dog_start`]).
fn with_dog_start(mut params: Params, seed: u64) -> Result<Params> {
    params.validate()?;
    params.dog_start = dog_start(&params, seed);
    Ok(params)
}

mod design;
pub mod terms;

pub use design::RouteDesign;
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
    pack: Pack,
    starts: Pack,
    k: u32,
    outcome: Outcome,
    in_goal: usize,
    guidance: Guidance,
    dynamics: FlockDynamics,
    law: DogLaw,
    command: Option<DogCommand>,
    team: Option<[DogCommand; MAX_DOGS]>,
    dog_trail: Vec<DVec2>,
    /// Dogs 2..=M's trails x_dj\[0..=k\] (empty with one dog), reserved as dog 1's (for the page's drawing).
    team_trails: Vec<Vec<DVec2>>,
    distance_trail: Vec<f64>,
    plan: Option<Plan>,
    team_plan: Option<Box<TeamPlan>>,
    /// Which dogs rested in the last step (the proposed method for several dogs).
    resting: [bool; MAX_DOGS],
}

/// Every dog's command, terms and decision for one step with several dogs ([`World::team_terms`]).
#[derive(Debug, Clone, Copy)]
pub(crate) struct TeamStep {
    /// Each dog's command (a resting dog's is FAT's over every sheep, not acted on).
    pub commands: [DogCommand; MAX_DOGS],
    /// Each dog's terms of eq. 11 (zero for a resting dog).
    pub terms: [DogTerms; MAX_DOGS],
    /// Each dog's decision, for the proposed method (`None` for FAT and for a resting dog).
    pub decisions: [Option<Decision>; MAX_DOGS],
    /// Which dogs rest.
    pub resting: [bool; MAX_DOGS],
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
                if params.dogs == 1 {
                    Self::from_flock(params, flock, Guidance::Fat(Fat))
                } else {
                    let pack = dog_starts(&params, seed)?;
                    Self::from_pack(params, flock, Guidance::Fat(Fat), pack)
                }
            }
            Method::Strombom { options } => {
                options.validate()?;
                let params = with_dog_start(params, seed)?;
                let flock = place(&params, seed)?;
                Self::from_flock(params, flock, Guidance::Strombom(*options))
            }
            Method::Proposed { solver, options } if params.dogs > 1 => {
                Self::team(params, solver, *options, seed)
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
                refuse_dogs(&params)?;
                let mut design = RouteDesign::new(params, *solver, seed)?;
                design.finish();
                design.into_replanning_world(*options, *replan)
            }
        }
    }

    /// The proposed method for several dogs: the route split of the settled flock from the dogs' starts (under
    /// `options.split`, by `solver`), then each dog's Algorithm 1 over its own route.
    fn team(params: Params, solver: &Solver, options: ProposedOptions, seed: u64) -> Result<Self> {
        let params = with_dog_start(params, seed)?;
        let flock = place(&params, seed)?;
        let pack = dog_starts(&params, seed)?;
        let problem = TeamProblem::new(pack.positions(), &flock.positions, params.goal)?;
        let plan = plan_split(&problem, solver, options.split, seed)?;
        Self::with_team_plan(params, flock, pack.positions(), plan, options)
    }

    /// A world guided by the proposed method for several dogs along an already planned split: the dogs at
    /// `starts` (`params.dogs` and `dog_start` are set from them), dog j following `plan.routes[j]`.
    ///
    /// # Errors
    /// As [`World::from_flock`]; [`Error::OutOfRange`] naming `dogs` for fewer than two or more than
    /// [`MAX_DOGS`] dogs; [`Error::Input`] if the plan's routes are not one per dog, disjoint and covering the
    /// flock.
    pub fn with_team_plan(
        mut params: Params,
        flock: Flock,
        starts: &[DVec2],
        plan: TeamPlan,
        options: ProposedOptions,
    ) -> Result<Self> {
        let pack = Pack::at(starts)?;
        if starts.len() < 2 {
            return Err(Error::out_of_range(
                "dogs",
                starts.len(),
                format!("an integer in 2..={MAX_DOGS} for a split (one dog follows a route)"),
            ));
        }
        let n = flock.len();
        let mut seen = vec![false; n];
        let covered = plan.routes.len() == starts.len()
            && plan
                .routes
                .iter()
                .flatten()
                .all(|&i| i < n && !std::mem::replace(&mut seen[i], true))
            && seen.iter().all(|&s| s);
        if !covered {
            return Err(Error::Input(format!(
                "the split's routes are not one per dog ({}), disjoint and covering the {n} sheep",
                starts.len()
            )));
        }
        params.dogs = starts.len();
        params.dog_start = starts[0];
        let team = Team::new(
            &plan.routes,
            n,
            options,
            params.capture_radius,
            params.goal_radius,
        )?;
        let mut world = Self::from_pack(params, flock, Guidance::Team(Box::new(team)), pack)?;
        world.team_plan = Some(Box::new(plan));
        Ok(world)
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

    /// A world from an explicit flock and strategy, the dog at `params.dog_start` (with M > 1 dogs, their
    /// `fixed` starts about it, [`fixed_starts`]).
    ///
    /// # Errors
    /// [`Error::OutOfRange`] if the dynamics parameters are invalid; as [`Flock::validate`] for the flock.
    pub fn from_flock(params: Params, flock: Flock, guidance: Guidance) -> Result<Self> {
        params.validate_dynamics()?;
        let pack = fixed_starts(params.dog_start, params.goal, params.dogs)?;
        Self::from_pack(params, flock, guidance, pack)
    }

    /// A FAT world from an explicit flock and explicit dogs (`params.dogs` and `dog_start` are set from them).
    ///
    /// # Errors
    /// As [`World::from_flock`]; [`Error::OutOfRange`] naming `dogs` for no dog or more than [`MAX_DOGS`], or
    /// `dog_start` for a dog off the plane.
    pub fn with_dogs(mut params: Params, flock: Flock, dogs: &[DVec2]) -> Result<Self> {
        let pack = Pack::at(dogs)?;
        if let Some(j) = dogs.iter().position(|d| {
            !(d.is_finite() && d.abs().max_element() <= crate::params::MAX_COORDINATE)
        }) {
            return Err(Error::out_of_range(
                "dogs",
                format!("[{}, {}] (dog {})", dogs[j].x, dogs[j].y, j + 1),
                format!(
                    "finite coordinates within ±{:e}",
                    crate::params::MAX_COORDINATE
                ),
            ));
        }
        params.dogs = dogs.len();
        params.dog_start = dogs[0];
        Self::from_pack(params, flock, Guidance::Fat(Fat), pack)
    }

    /// A world from an explicit flock, strategy and dogs.
    fn from_pack(params: Params, flock: Flock, guidance: Guidance, pack: Pack) -> Result<Self> {
        params.validate_dynamics()?;
        flock.validate()?;
        if !matches!(guidance, Guidance::Fat(_) | Guidance::Team(_)) {
            refuse_dogs(&params)?;
        }
        let dog = pack.positions()[0];
        let dynamics = FlockDynamics::new(&params);
        let law = DogLaw::from_params(&params);
        let capacity = params.max_steps as usize + 1;
        let mut dog_trail = Vec::with_capacity(capacity);
        dog_trail.push(dog);
        let mut distance_trail = Vec::with_capacity(capacity);
        distance_trail.push(0.0);
        let team_trails = pack.positions()[1..]
            .iter()
            .map(|&d| {
                let mut trail = Vec::with_capacity(capacity);
                trail.push(d);
                trail
            })
            .collect();
        let mut world = Self {
            params,
            flock,
            pack,
            starts: pack,
            k: 0,
            outcome: Outcome::Running,
            in_goal: 0,
            guidance,
            dynamics,
            law,
            command: None,
            team: None,
            dog_trail,
            team_trails,
            distance_trail,
            plan: None,
            team_plan: None,
            resting: [false; MAX_DOGS],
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
        if self.pack.len() == 1 {
            self.step_one_dog();
        } else {
            self.step_team();
        }
        self.k += 1;
        if self.dog_trail.len() == self.dog_trail.capacity() {
            // Only after a clone (which keeps length, not capacity) or past T: reserve the rest of the run at once,
            // so stepping stays allocation-free.
            let rest = (self.params.max_steps as usize + 1)
                .saturating_sub(self.dog_trail.len())
                .max(1);
            self.dog_trail.reserve_exact(rest);
            self.distance_trail.reserve_exact(rest);
            for trail in &mut self.team_trails {
                trail.reserve_exact(rest);
            }
        }
        self.dog_trail.push(self.dog());
        for (trail, &d) in self.team_trails.iter_mut().zip(&self.pack.positions()[1..]) {
            trail.push(d);
        }
        self.distance_trail.push(self.distance());
        self.check_goal();
        self.outcome == Outcome::Running
    }

    /// The moves of one step with one dog (the paper's): its command, eq. 11, the sheep law, eqs. 2 and 10.
    fn step_one_dog(&mut self) {
        let dog = self.dog();
        let cmd = self
            .guidance
            .command(self.k, &self.flock.positions, dog, self.params.goal);
        let x = &self.flock.positions;
        let repelled = self
            .guidance
            .repelled(self.guidance.phase(), cmd.nearest, None, x.len())
            .map(|i| x[i]);
        // Strömbom's dog takes its own rule's step (a fixed speed towards its target point, or none), not eq. 11.
        let vd = match self.guidance.strombom(x, dog, self.params.goal) {
            Some(d) => d.velocity,
            None => self.law.velocity(self.law.unweighted_terms(
                dog,
                x[cmd.target],
                x[cmd.nearest],
                cmd.push_point,
                repelled,
            )),
        };
        self.dynamics.velocities(&self.flock, Some(dog));
        self.dynamics.apply(&mut self.flock);
        self.pack.advance(0, vd);
        self.command = Some(cmd);
    }

    /// The moves of one step with several dogs: each dog's command (FAT under `fat_dogs`, or its own
    /// Algorithm 1 with the proposed method, whose join tests run here) and eq. 11, the sheep law fleeing every
    /// dog, then everything moves. Allocation-free.
    fn step_team(&mut self) {
        let step = if let Guidance::Team(team) = &mut self.guidance {
            let x = &self.flock.positions;
            let mut acted: [Option<(DogCommand, Phase)>; MAX_DOGS] = [None; MAX_DOGS];
            for (j, (a, &dog)) in acted.iter_mut().zip(self.pack.positions()).enumerate() {
                *a = team.command(j, self.k, x, dog, self.params.goal);
            }
            // After the join tests ran: the repulsion sets are the updated ones (no sheep joining any more).
            self.proposed_terms(|j| acted[j].map(|(c, phase)| (c, phase, None)))
        } else {
            self.team_terms()
        };
        self.dynamics
            .velocities_with_dogs(&self.flock, self.pack.positions());
        self.dynamics.apply(&mut self.flock);
        for (j, t) in step.terms.iter().enumerate().take(self.pack.len()) {
            self.pack.advance(j, t.velocity);
        }
        self.command = Some(step.commands[0]);
        self.team = Some(step.commands);
        self.resting = step.resting;
    }

    /// Each dog's command and its terms of eq. 11 (whose `velocity` the step moves it by), from the state at
    /// k, without acting: FAT's under `fat_dogs` ([`team_commands`]), or each dog's decision with the proposed
    /// method for several dogs; the first M entries are the dogs'. The one computation behind [`World::step`]
    /// with several dogs and [`StepTerms`].
    pub(crate) fn team_terms(&self) -> TeamStep {
        let x = &self.flock.positions;
        if let Guidance::Team(team) = &self.guidance {
            let mut decisions: [Option<Decision>; MAX_DOGS] = [None; MAX_DOGS];
            for (j, (d, &dog)) in decisions.iter_mut().zip(self.pack.positions()).enumerate() {
                *d = team.decide(j, self.k, x, dog, self.params.goal);
            }
            let mut step = self.proposed_terms(|j| {
                decisions[j].map(|d| {
                    let joining = d.join.filter(|t| t.passed).map(|t| t.candidate);
                    (d.command, d.phase, joining)
                })
            });
            step.decisions = decisions;
            return step;
        }
        let mut cmds = [DogCommand {
            target: 0,
            nearest: 0,
            push_point: self.params.goal,
        }; MAX_DOGS];
        team_commands(
            x,
            self.pack.positions(),
            self.params.goal,
            self.params.fat_dogs,
            &mut cmds,
        );
        let mut terms = [DogTerms::default(); MAX_DOGS];
        for ((t, cmd), &dog) in terms.iter_mut().zip(&cmds).zip(self.pack.positions()) {
            let repelled = self
                .guidance
                .repelled(Phase::Fat, cmd.nearest, None, x.len());
            *t = self.law_terms(dog, cmd, repelled);
        }
        TeamStep {
            commands: cmds,
            terms,
            decisions: [None; MAX_DOGS],
            resting: [false; MAX_DOGS],
        }
    }

    /// The terms of the proposed method for several dogs: `acting(j)` is dog j's command, phase and the sheep
    /// joining in the step (`None` if it rests). A resting dog's terms are zero (it does not move) and its
    /// command is FAT's over every sheep, for display only.
    fn proposed_terms(
        &self,
        acting: impl Fn(usize) -> Option<(DogCommand, Phase, Option<usize>)>,
    ) -> TeamStep {
        let x = &self.flock.positions;
        let goal = self.params.goal;
        let mut step = TeamStep {
            commands: [DogCommand {
                target: 0,
                nearest: 0,
                push_point: goal,
            }; MAX_DOGS],
            terms: [DogTerms::default(); MAX_DOGS],
            decisions: [None; MAX_DOGS],
            resting: [false; MAX_DOGS],
        };
        let Some(team) = self.guidance.team() else {
            return step;
        };
        for (j, &dog) in self.pack.positions().iter().enumerate() {
            let Some((cmd, phase, joining)) = acting(j) else {
                step.commands[j] = Fat.command(x, dog, goal);
                step.resting[j] = true;
                continue;
            };
            let repelled = team.repelled(j, phase, cmd.nearest, joining, x.len());
            step.commands[j] = cmd;
            step.terms[j] = self.law_terms(dog, &cmd, repelled);
        }
        step
    }

    /// The terms of eq. 11 for the dog at `dog` under `cmd`, its repulsion over the sheep `repelled`.
    fn law_terms(
        &self,
        dog: DVec2,
        cmd: &DogCommand,
        repelled: impl Iterator<Item = usize>,
    ) -> DogTerms {
        let x = &self.flock.positions;
        DogTerms::with_law(
            &self.law,
            dog,
            x[cmd.target],
            x[cmd.nearest],
            cmd.push_point,
            repelled.map(|i| x[i]),
        )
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
            distance: self.distance(),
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

    /// The dog's position x_d\[k\] (dog 1's with several dogs).
    #[must_use]
    pub fn dog(&self) -> DVec2 {
        self.pack.positions()[0]
    }

    /// The dog's last velocity v_d\[k − 1\] (0 before the first step; dog 1's with several dogs).
    #[must_use]
    pub fn dog_velocity(&self) -> DVec2 {
        self.pack.velocities()[0]
    }

    /// Every dog: positions, last velocities and each dog's J_j (one dog: the paper's).
    #[must_use]
    pub fn dogs(&self) -> &Pack {
        &self.pack
    }

    /// Each dog's start x_dj\[0\] (dog 1's is `params().dog_start`).
    #[must_use]
    pub fn dog_starts(&self) -> &[DVec2] {
        self.starts.positions()
    }

    /// The command of each dog in the last step (empty before the first): one for one dog.
    #[must_use]
    pub fn last_commands(&self) -> &[DogCommand] {
        match (&self.team, &self.command) {
            (Some(team), _) => &team[..self.pack.len()],
            (None, Some(one)) => std::slice::from_ref(one),
            (None, None) => &[],
        }
    }

    /// The dog's positions x_d\[0..=k\] (dog 1's with several dogs).
    #[must_use]
    pub fn dog_trail(&self) -> &[DVec2] {
        &self.dog_trail
    }

    /// Dog `j`'s positions x_dj\[0..=k\] (0-based: dog 1 is `j` = 0, [`World::dog_trail`]); `None` for `j` ≥ M.
    #[must_use]
    pub fn trail(&self, j: usize) -> Option<&[DVec2]> {
        match j {
            0 => Some(&self.dog_trail),
            _ => self.team_trails.get(j - 1).map(Vec::as_slice),
        }
    }

    /// J\[0..=k\]: the dog's cumulative distance after each step (the team's Σ_j J_j with several dogs).
    #[must_use]
    pub fn distance_trail(&self) -> &[f64] {
        &self.distance_trail
    }

    /// The current step k.
    #[must_use]
    pub fn k(&self) -> u32 {
        self.k
    }

    /// J\[k\] (eq. 9); with several dogs the team's Σ_j J_j ([`Pack::total_distance`]; dog 1's J itself when
    /// M = 1).
    #[must_use]
    pub fn distance(&self) -> f64 {
        self.pack.total_distance()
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
    /// re-plan. With several dogs, dog 1's route ([`World::route`]`(0)`).
    #[must_use]
    pub fn order(&self) -> Option<&[usize]> {
        match &self.guidance {
            Guidance::Team(t) => t.route(0),
            g => g.proposed().map(Proposed::order),
        }
    }

    /// Dog `dog`'s planned sheep, in visiting order (0-based sheep indices; empty for a dog the split gave no
    /// sheep), for the proposed method: with one dog, `route(0)` is [`World::order`]. `None` for another
    /// method or a dog beyond [`World::route_count`].
    #[must_use]
    pub fn route(&self, dog: usize) -> Option<&[usize]> {
        match &self.guidance {
            Guidance::Team(t) => t.route(dog),
            _ if dog == 0 => self.order(),
            _ => None,
        }
    }

    /// The number of routes [`World::route`] gives: M with the proposed method for several dogs, 1 with the
    /// one-dog proposed (or re-planning) method, 0 otherwise.
    #[must_use]
    pub fn route_count(&self) -> usize {
        match &self.guidance {
            Guidance::Team(t) => t.len(),
            g => usize::from(g.proposed().is_some()),
        }
    }

    /// The split planned at k = 0 with several dogs (each dog's route and W_j, the makespan and the sum).
    #[must_use]
    pub fn team_plan(&self) -> Option<&TeamPlan> {
        self.team_plan.as_deref()
    }

    /// Which dogs rested in the last step (the proposed method for several dogs: a dog whose sheep were all in
    /// the goal, or that has none, does not move); all `false` otherwise and before the first step.
    #[must_use]
    pub fn resting(&self) -> &[bool] {
        &self.resting[..self.pack.len()]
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
    fn every_dog_keeps_its_trail() {
        let params = Params {
            n: 10,
            dogs: 3,
            max_steps: 30,
            ..Params::default()
        };
        let mut w = World::fat(params, 5).unwrap();
        assert_eq!(w.trail(0).unwrap(), w.dog_trail());
        assert!(w.trail(3).is_none());
        w.run();
        for j in 0..3 {
            let trail = w.trail(j).unwrap();
            assert_eq!(trail.len() as u32, w.k() + 1);
            assert_eq!(trail[0], w.dog_starts()[j]);
            assert_eq!(*trail.last().unwrap(), w.dogs().positions()[j]);
        }
        let alone = World::fat(Params::default(), 5).unwrap();
        assert!(alone.trail(1).is_none());
    }

    #[test]
    fn bad_flocks_are_refused() {
        let p = Params::default();
        assert!(World::from_flock(p.clone(), Flock::at_rest(vec![]), Guidance::Fat(Fat)).is_err());
        let nan = Flock::at_rest(vec![DVec2::new(f64::NAN, 0.0)]);
        assert!(World::from_flock(p, nan, Guidance::Fat(Fat)).is_err());
    }

    #[test]
    fn routes_of_one_dog_and_of_a_team() {
        let solver = Solver::Rls {
            operator: crate::route::Operator::Reverse,
            iterations: 500,
        };
        let method = Method::Proposed {
            solver,
            options: ProposedOptions::default(),
        };
        let one = World::new(Params::with_flock(9, 0.001), &method, 2).unwrap();
        assert_eq!(one.route_count(), 1);
        assert_eq!(one.route(0), one.order());
        assert_eq!(one.route(0), Some(&one.plan().unwrap().order[..]));
        assert_eq!((one.route(1), one.team_plan()), (None, None));
        let fat = World::fat(Params::with_flock(9, 0.001), 2).unwrap();
        assert_eq!((fat.route_count(), fat.route(0)), (0, None));

        let params = Params {
            dogs: 3,
            ..Params::with_flock(9, 0.001)
        };
        let team = World::new(params.clone(), &method, 2).unwrap();
        assert_eq!(team.route_count(), 3);
        let plan = team.team_plan().unwrap();
        let mut all: Vec<usize> = (0..3)
            .flat_map(|j| team.route(j).unwrap().to_vec())
            .collect();
        assert_eq!(team.route(3), None);
        assert_eq!(team.order(), team.route(0));
        for (j, r) in plan.routes.iter().enumerate() {
            assert_eq!(team.route(j), Some(&r[..]));
        }
        all.sort_unstable();
        assert_eq!(all, (0..9).collect::<Vec<_>>());
        assert_eq!(team.dog_starts().len(), 3);
        // The same (params, method, seed): the same run, bit for bit.
        let (mut a, mut b) = (
            team.clone(),
            World::new(params.clone(), &method, 2).unwrap(),
        );
        assert_eq!(a.run(), b.run());
        assert_eq!(a.dogs().positions(), b.dogs().positions());
        // A plan that does not fit the flock or the dogs is refused.
        let flock = team.flock().clone();
        let mut bad = plan.clone();
        let stolen = bad.routes[1][0];
        bad.routes[0].push(stolen);
        let starts = team.dog_starts().to_vec();
        let e = World::with_team_plan(
            params.clone(),
            flock.clone(),
            &starts,
            bad,
            method.options().unwrap(),
        );
        assert!(matches!(e, Err(Error::Input(_))));
        let e = World::with_team_plan(
            params.clone(),
            flock,
            &starts[..1],
            plan.clone(),
            ProposedOptions::default(),
        )
        .unwrap_err();
        assert_eq!(e.field(), Some("dogs"));
        // Re-planning still takes one dog.
        let replan = Method::Replan {
            solver,
            options: ProposedOptions::default(),
            replan: ReplanOptions::recommended(),
        };
        let e = World::new(params, &replan, 2).unwrap_err();
        assert_eq!(e.field(), Some("dogs"));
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
}
