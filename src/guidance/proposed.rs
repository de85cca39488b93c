//! The proposed guidance (section 3.2, Algorithm 1): gather the sheep one by one along a planned route
//! (Operation A), then drive the whole flock to the goal (Operation B).
//!
//! With the planned order π (from [`crate::route`]) and the set I of provisionally guided sheep (I\[0\] = ∅):
//! * **ν = 1 — approach.** The dog closes on π₁ with the FAT law *targeting π₁*: target π₁, push point x_g
//!   (the text says "the sheepdog moves to the location of the sheep using FAT"; FAT's push point is the goal).
//!   When ‖x_π₁ − x_d‖ ≤ r_d (the capture test, eq. 19), π₁ joins I (eq. 20) and ν = 2.
//! * **ν ≥ 2 — gather.** The current position x_πν\[k\] is the provisional destination. The dog runs the FAT law
//!   restricted to I: target t̃ = arg max_{i∈I} ‖x_πν − x_i‖ (eq. 24), nearest ñ = arg min_{i∈I} ‖x_d − x_i‖
//!   (eq. 25), push point x_πν (v_d3 of eq. 26). When every sheep of I is within g_r of x_πν (the gather test,
//!   eq. 21), π_ν joins I (eq. 22) and ν increases.
//! * **Operation B — drive.** Once U = I (eq. 23): plain FAT over all sheep towards x_g.
//!
//! The join test is evaluated once per step on the state at k, before the dog moves (as in Algorithm 1), so at
//! most one sheep joins per step, and the dog's command at step k already uses the updated ν. So what step k
//! does is only known once its join test has run: [`Proposed::decide`] runs that test on the state at k without
//! acting on it ([`Proposed::join_test`], which also reports the distance behind it) and returns the command,
//! phase and ν that step k will use, through the same functions [`Proposed::command`] calls.
//!
//! # Readings the paper leaves open (named options)
//! * **When Operation B starts** ([`SwitchRule`]). The text says when U = I (eq. 23, every sheep joined):
//!   [`SwitchRule::AllJoined`], the default. Algorithm 1 literally drives once `ν < N` fails, i.e. as soon as
//!   π_{N−1} has joined, *before* π_N does: [`SwitchRule::Pseudocode`]. (Under it the join test keeps running
//!   for π_N, so the join record stays complete, but the dog already drives.)
//! * **Which sheep is "nearest"** in v_d2 ([`NearestScope`]). Eq. 25 takes ñ over I: [`NearestScope::Gathered`],
//!   the default. Algorithm 1's "sheep which is the closest from sheepdog" ranges over all sheep:
//!   [`NearestScope::All`]. During the approach (I = ∅) the gathered reading uses {π₁}.
//! * Ties in arg max / arg min go to the lowest sheep index, as in FAT.
//!
//! Success (eq. 8) is checked by the world independently of the phase: if the whole flock happens to be in the
//! goal during Operation A, the run succeeds there.
//!
//! # Re-planning while herding (the paper's future work)
//! The paper plans π once, at k = 0, and closes with "sequentially update the guidance paths … while performing
//! guidance control" as future work. [`Proposed::with_replanner`] adds that: when a trigger fires, the order
//! of the sheep not yet gathered is re-solved from their *current* positions with the method's own route
//! solver and budget, and gathering carries on in the new order. Every choice, named:
//! * **Triggers** ([`ReplanOptions`]; either or both). *Every K steps*: a re-plan is due once K steps have
//!   passed since the order was last planned (k − k_plan ≥ K, with k_plan = 0 for the plan of section 3.1 and
//!   the step of the last re-plan after that), so with this trigger alone it fires at k = K, 2K, …. *Drift D*:
//!   a re-plan is due when some sheep not yet gathered (π_ν included) is more than D (strictly) from where it
//!   was when the order was last planned. Both are evaluated on the state at k, **after** the join test of
//!   that step (so I is up to date) and **before** the command, so a re-plan at k already steers the dog at k.
//!   Each re-plan resets both clocks (k_plan = k and the drift reference = the positions at k), whether or not
//!   it changed the order, so a drift trigger does not fire again at once.
//! * **When a re-plan can fire.** Only in Operation A (the approach, ν = 1, and the gather phase), never in
//!   Operation B (nothing is left to order), and only while at least two sheep are free to be re-ordered
//!   (otherwise the order is forced and no re-plan happens). Under [`SwitchRule::Pseudocode`] Operation B
//!   starts with one sheep left, so it too ends the re-planning.
//! * **The path re-solved** ([`ReplanFrom`]). [`ReplanFrom::Dog`]: from the dog's position x_d\[k\]
//!   through every sheep not yet gathered (U ∖ I, the current provisional destination π_ν included) to x_g: the
//!   instance of eqs. 17–18 on the state at k, restricted to U ∖ I and started where the dog is, so at k = 0 it
//!   is exactly the problem of section 3.1. The current provisional destination may therefore change (the new
//!   π_ν is the first sheep of the new order; in the approach, the new π₁ is the sheep to capture). The gathered
//!   set I is never touched. [`ReplanFrom::Destination`]: the current provisional destination π_ν (π₁ in the
//!   approach) is kept, and the sheep after it are re-ordered on the path from x_πν\[k\] through them to x_g.
//!   `Destination` is the default: in the trigger study (README) it gained as many successes as the best setting
//!   from the dog and lowered J more; re-planning from the dog may abandon a sheep the dog has nearly brought in.
//! * **The search.** The method's solver with its full budget, started (as the paper's RLS is) from a uniformly
//!   random order: re-plan r (1-based) of the run seeded with s draws only from its own seed
//!   `rng::child_seed(s, Stream::Replan, r)`, so a run stays a pure function of (parameters, method, seed) and
//!   re-planning never shifts the placement or the first plan.
//! * **Ties.** The re-solved order replaces the current one only if its W is *strictly* smaller than the W of the
//!   current order on the same instance (both full recomputations); otherwise the current order is kept. So a
//!   re-plan never lengthens the remaining route as measured at that step, and a tie keeps the order. Every
//!   re-plan is recorded ([`Replan`]: step, cause, both W, whether adopted, the order after it).
//! * A re-plan whose instance the route planner refuses (a sheep thrown beyond ±10⁹, which only the literal
//!   model's unbounded 1/d² kicks could do) keeps the order, is not recorded, and resets the clocks.
//!
//! With triggers that never fire (both off, K ≥ T, or D larger than any drift) the run is the proposed method's,
//! bit for bit: the triggers only read the state.

use glam::DVec2;
use serde::{Deserialize, Serialize};

use super::fat::fat_command;
use super::{farthest_from, nearest_to, Decision, DogCommand, Phase};
use crate::choice::{impl_choice, Choice};
use crate::error::{Error, Result};
use crate::params::MAX_COORDINATE;
use crate::rng::{child_seed, Stream};
use crate::route::{self, RouteProblem, Solver};

/// When Operation B (drive to the goal) begins.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum SwitchRule {
    /// When every sheep has joined I (the text, "U = I\[k\]", eq. 23). Default.
    #[default]
    AllJoined,
    /// Algorithm 1's `ν < N` read literally: as soon as N − 1 sheep have joined.
    Pseudocode,
}

impl Choice for SwitchRule {
    const FIELD: &'static str = "switch";
    const ALL: &'static [Self] = &[SwitchRule::AllJoined, SwitchRule::Pseudocode];

    fn name(self) -> &'static str {
        match self {
            SwitchRule::AllJoined => "all-joined",
            SwitchRule::Pseudocode => "pseudocode",
        }
    }
}

/// Over which sheep the "nearest sheep" of v_d2 ranges in Operation A.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum NearestScope {
    /// Over I, the gathered sheep (ñ of eq. 25). Default.
    #[default]
    Gathered,
    /// Over all sheep (Algorithm 1's wording).
    All,
}

impl Choice for NearestScope {
    const FIELD: &'static str = "nearest";
    const ALL: &'static [Self] = &[NearestScope::Gathered, NearestScope::All];

    fn name(self) -> &'static str {
        match self {
            NearestScope::Gathered => "gathered",
            NearestScope::All => "all",
        }
    }
}

/// Where the path of a re-plan starts, and so what becomes of the current provisional destination.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum ReplanFrom {
    /// From the dog x_d\[k\] through every sheep not yet gathered (π_ν included) to x_g: the destination may
    /// change.
    Dog,
    /// From the current provisional destination x_πν\[k\] (kept) through the sheep after it to x_g. Default
    /// (chosen by the trigger study in the README).
    #[default]
    Destination,
}

impl Choice for ReplanFrom {
    const FIELD: &'static str = "replan_from";
    const ALL: &'static [Self] = &[ReplanFrom::Dog, ReplanFrom::Destination];

    fn name(self) -> &'static str {
        match self {
            ReplanFrom::Dog => "dog",
            ReplanFrom::Destination => "destination",
        }
    }
}

/// Which trigger made a re-plan happen.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ReplanCause {
    /// K steps had passed since the last plan.
    Every,
    /// A sheep not yet gathered had drifted more than D.
    Drift,
    /// Both at the same step.
    Both,
}

impl Choice for ReplanCause {
    const FIELD: &'static str = "cause";
    const ALL: &'static [Self] = &[ReplanCause::Every, ReplanCause::Drift, ReplanCause::Both];

    fn name(self) -> &'static str {
        match self {
            ReplanCause::Every => "every",
            ReplanCause::Drift => "drift",
            ReplanCause::Both => "both",
        }
    }
}

impl_choice!(serde: SwitchRule, NearestScope, ReplanFrom, ReplanCause);
impl_choice!(JoinKind);

/// The default K of the re-planning method (chosen by the trigger study in the README).
pub const DEFAULT_REPLAN_EVERY: u32 = 100;
/// The default D of the re-planning method (chosen by the trigger study in the README).
pub const DEFAULT_REPLAN_DRIFT: f64 = 20.0;

/// When the re-planning method re-solves the order, and from where ([`Proposed::with_replanner`]).
///
/// In JSON: `{"every": 100, "drift": 20, "from": "destination"}`; a missing or null trigger is off. Equality and
/// hashing compare `drift` by its bits (a validated D is finite and positive, where bits and value agree).
#[derive(Debug, Clone, Copy, Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ReplanOptions {
    /// K: re-plan once K steps have passed since the order was last planned; `None`: off.
    pub every: Option<u32>,
    /// D: re-plan once a sheep not yet gathered is more than D from where it was at the last plan; `None`: off.
    pub drift: Option<f64>,
    /// Where the re-solved path starts.
    pub from: ReplanFrom,
}

impl PartialEq for ReplanOptions {
    fn eq(&self, other: &Self) -> bool {
        self.every == other.every
            && self.drift.map(f64::to_bits) == other.drift.map(f64::to_bits)
            && self.from == other.from
    }
}

impl Eq for ReplanOptions {}

impl std::hash::Hash for ReplanOptions {
    fn hash<H: std::hash::Hasher>(&self, state: &mut H) {
        self.every.hash(state);
        self.drift.map(f64::to_bits).hash(state);
        self.from.hash(state);
    }
}

impl ReplanOptions {
    /// No trigger: the proposed method itself. (Its `from` is never used; it is recorded as `dog`, as in the
    /// runs CSVs written before the default became [`ReplanFrom::Destination`].)
    pub const NEVER: Self = Self {
        every: None,
        drift: None,
        from: ReplanFrom::Dog,
    };

    /// The re-planning method's defaults: both triggers, K = [`DEFAULT_REPLAN_EVERY`], D =
    /// [`DEFAULT_REPLAN_DRIFT`], from the provisional destination (the trigger study in the README).
    #[must_use]
    pub const fn recommended() -> Self {
        Self {
            every: Some(DEFAULT_REPLAN_EVERY),
            drift: Some(DEFAULT_REPLAN_DRIFT),
            from: ReplanFrom::Destination,
        }
    }

    /// Whether these are the settings of a configuration without re-planning ([`ReplanOptions::NEVER`]). A
    /// configuration serialises its re-planning settings only when they are not (`skip_serializing_if`), so
    /// every configuration that existed before re-planning keeps its `config_hash`.
    #[must_use]
    #[allow(clippy::trivially_copy_pass_by_ref)] // serde's skip_serializing_if passes a reference
    pub fn is_never(&self) -> bool {
        *self == Self::NEVER
    }

    /// Checks K against 1..=T (`max_steps`) and D against (0, 10⁹].
    ///
    /// # Errors
    /// [`Error::OutOfRange`] naming `replan_every` or `replan_drift`.
    pub fn validate(&self, max_steps: u32) -> Result<()> {
        if let Some(k) = self.every {
            if !(1..=max_steps).contains(&k) {
                return Err(Error::out_of_range(
                    "replan_every",
                    k,
                    format!("a whole number of steps in 1..={max_steps} (T, the censoring time)"),
                ));
            }
        }
        if let Some(d) = self.drift {
            if !(d.is_finite() && d > 0.0 && d <= MAX_COORDINATE) {
                return Err(Error::out_of_range(
                    "replan_drift",
                    d,
                    format!("a finite distance in (0, {MAX_COORDINATE:e}]"),
                ));
            }
        }
        Ok(())
    }
}

/// The proposed method's named options.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ProposedOptions {
    /// When Operation B starts.
    pub switch: SwitchRule,
    /// The range of the nearest-sheep search.
    pub nearest: NearestScope,
}

/// A sheep's entry into I.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Join {
    /// The sheep's index.
    pub sheep: usize,
    /// The step k at which it joined (the join test passed on the state at k).
    pub step: u32,
}

/// Which join test of Algorithm 1 a step runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum JoinKind {
    /// ν = 1: the capture test ‖x_π1 − x_d‖ ≤ r_d (eq. 19).
    Capture,
    /// ν ≥ 2: the gather test ‖x_i − x_πν‖ ≤ g_r for every i ∈ I (eq. 21).
    Gather,
}

impl Choice for JoinKind {
    const FIELD: &'static str = "join-test";
    const ALL: &'static [Self] = &[JoinKind::Capture, JoinKind::Gather];

    fn name(self) -> &'static str {
        match self {
            JoinKind::Capture => "capture",
            JoinKind::Gather => "gather",
        }
    }
}

impl JoinKind {
    /// The test's equation number: 19 or 21.
    #[must_use]
    pub fn equation(self) -> u8 {
        match self {
            JoinKind::Capture => 19,
            JoinKind::Gather => 21,
        }
    }
}

/// The join test of one step and the distance behind it ([`Proposed::join_test`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JoinTest {
    /// The capture test (eq. 19) or the gather test (eq. 21).
    pub kind: JoinKind,
    /// π_ν: the sheep that joins I if the test passes (0-based).
    pub candidate: usize,
    /// The sheep whose distance is tested: π_1 itself in the capture test; in the gather test the sheep of I
    /// farthest from x_πν (ties to the lowest index), which attains max_{i∈I} ‖x_i − x_πν‖.
    pub farthest: usize,
    /// ‖x_π1 − x_d‖ (capture) or max_{i∈I} ‖x_i − x_πν‖ (gather).
    pub distance: f64,
    /// The radius it is tested against: r_d (capture) or g_r (gather).
    pub radius: f64,
    /// Whether the test passes, i.e. π_ν joins I in this step (the test compares squared distances, as the
    /// step does).
    pub passed: bool,
}

/// One re-plan of a re-planning run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Replan {
    /// The step k at which it happened (on the state at k, after that step's join test).
    pub step: u32,
    /// The trigger that fired.
    pub cause: ReplanCause,
    /// W of the order being followed, on the re-plan's instance (its start, the free sheep at k, x_g).
    pub current_cost: f64,
    /// W of the order the solver found on the same instance.
    pub solved_cost: f64,
    /// Whether the solved order replaced the current one (`solved_cost < current_cost`).
    pub adopted: bool,
    /// π after the re-plan: every sheep, I first in joining order (0-based indices).
    pub order: Vec<usize>,
}

/// The re-planning state of a [`Proposed`] strategy: triggers, solver, seed, the reference of the last plan and
/// the record.
#[derive(Debug, Clone, PartialEq)]
pub struct Replanner {
    options: ReplanOptions,
    solver: Solver,
    seed: u64,
    /// k_plan: the step of the last plan (0 for the first).
    planned_step: u32,
    /// Every sheep's position when the order was last planned (the drift reference).
    planned_at: Vec<DVec2>,
    /// The free sheep's positions of the instance being built (kept to reuse its allocation).
    scratch: Vec<DVec2>,
    records: Vec<Replan>,
}

impl Replanner {
    /// Re-planning with `options` and `solver` for the run seeded with `seed`, whose order was planned on the
    /// positions `sheep` at k = 0.
    ///
    /// # Errors
    /// As [`ReplanOptions::validate`] with T = `max_steps`; as [`Solver::validate`].
    pub fn new(
        options: ReplanOptions,
        solver: Solver,
        seed: u64,
        sheep: &[DVec2],
        max_steps: u32,
    ) -> Result<Self> {
        options.validate(max_steps)?;
        solver.validate()?;
        Ok(Self {
            options,
            solver,
            seed,
            planned_step: 0,
            planned_at: sheep.to_vec(),
            scratch: Vec::with_capacity(sheep.len()),
            records: Vec::new(),
        })
    }

    /// The triggers and the path's start.
    #[must_use]
    pub fn options(&self) -> ReplanOptions {
        self.options
    }

    /// The route solver each re-plan runs.
    #[must_use]
    pub fn solver(&self) -> Solver {
        self.solver
    }

    /// Every re-plan so far, in order.
    #[must_use]
    pub fn replans(&self) -> &[Replan] {
        &self.records
    }

    /// The step of the last plan (0 before any re-plan).
    #[must_use]
    pub fn planned_step(&self) -> u32 {
        self.planned_step
    }

    /// Every sheep's position when the order was last planned (the drift trigger's reference).
    #[must_use]
    pub fn planned_positions(&self) -> &[DVec2] {
        &self.planned_at
    }

    /// The trigger due at step `k` for the free sheep `free`, if any.
    fn due(&self, k: u32, sheep: &[DVec2], free: &[usize]) -> Option<ReplanCause> {
        let every = self
            .options
            .every
            .is_some_and(|every| k - self.planned_step >= every);
        let drift = self.options.drift.is_some_and(|d| {
            let d2 = d * d;
            free.iter()
                .any(|&i| sheep[i].distance_squared(self.planned_at[i]) > d2)
        });
        match (every, drift) {
            (true, true) => Some(ReplanCause::Both),
            (true, false) => Some(ReplanCause::Every),
            (false, true) => Some(ReplanCause::Drift),
            (false, false) => None,
        }
    }

    /// Re-solves the order of `tail` (the sheep to re-order, in their current order) on the path from `start`
    /// through their positions to `goal`; rewrites `tail` if the solved order is strictly shorter. Returns
    /// `None` if the instance is refused.
    fn resolve(
        &mut self,
        tail: &mut [usize],
        sheep: &[DVec2],
        start: DVec2,
        goal: DVec2,
    ) -> Option<(f64, f64, bool)> {
        self.scratch.clear();
        self.scratch.extend(tail.iter().map(|&i| sheep[i]));
        let problem = RouteProblem::new(start, &self.scratch, goal).ok()?;
        let current: Vec<usize> = (0..tail.len()).collect();
        let current_cost = problem.cost(&current);
        let seed = child_seed(self.seed, Stream::Replan, self.records.len() as u64 + 1);
        let plan = route::plan(&problem, &self.solver, seed).ok()?;
        let adopted = plan.cost < current_cost;
        if adopted {
            let solved: Vec<usize> = plan.order.iter().map(|&j| tail[j]).collect();
            tail.copy_from_slice(&solved);
        }
        Some((current_cost, plan.cost, adopted))
    }

    /// Resets the clocks to the state at `k`.
    fn mark_planned(&mut self, k: u32, sheep: &[DVec2]) {
        self.planned_step = k;
        self.planned_at.copy_from_slice(sheep);
    }
}

/// The state machine of Algorithm 1, optionally re-planning ([`Proposed::with_replanner`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Proposed {
    order: Vec<usize>,
    options: ProposedOptions,
    capture_radius: f64,
    goal_radius: f64,
    /// ν − 1: the index in `order` of the current provisional destination (== N once all joined).
    next: usize,
    joined: Vec<Join>,
    in_set: Vec<bool>,
    gathered: Vec<usize>,
    replanner: Option<Replanner>,
}

impl Proposed {
    /// The strategy for the planned `order` (a permutation of 0..N) with radii r_d and g_r.
    ///
    /// # Errors
    /// [`Error::Input`] if `order` is not a permutation of 0..N with N ≥ 1.
    pub fn new(
        order: Vec<usize>,
        options: ProposedOptions,
        capture_radius: f64,
        goal_radius: f64,
    ) -> Result<Self> {
        let n = order.len();
        let mut seen = vec![false; n];
        for &i in &order {
            if i >= n || std::mem::replace(&mut seen[i], true) {
                return Err(Error::Input(format!(
                    "the route {order:?} is not a permutation of 0..{n}"
                )));
            }
        }
        if n == 0 {
            return Err(Error::Input("the route is empty".into()));
        }
        Ok(Self {
            order,
            options,
            capture_radius,
            goal_radius,
            next: 0,
            joined: Vec::with_capacity(n),
            in_set: vec![false; n],
            gathered: Vec::with_capacity(n),
            replanner: None,
        })
    }

    /// The same strategy, re-planning with `replanner` (see the module docs).
    ///
    /// # Errors
    /// [`Error::Input`] if the replanner's reference positions are not one per sheep of the order.
    pub fn with_replanner(mut self, replanner: Replanner) -> Result<Self> {
        if replanner.planned_at.len() != self.order.len() {
            return Err(Error::Input(format!(
                "the re-planning reference holds {} sheep but the route visits {}",
                replanner.planned_at.len(),
                self.order.len()
            )));
        }
        self.replanner = Some(replanner);
        Ok(self)
    }

    /// The order π being followed (0-based sheep indices): the planned order, as rewritten by each adopted
    /// re-plan (I is always its prefix, in joining order). Its buffer never moves.
    #[must_use]
    pub fn order(&self) -> &[usize] {
        &self.order
    }

    /// The re-planning state, if this strategy re-plans.
    #[must_use]
    pub fn replanner(&self) -> Option<&Replanner> {
        self.replanner.as_ref()
    }

    /// Every re-plan so far (empty if the strategy does not re-plan).
    #[must_use]
    pub fn replans(&self) -> &[Replan] {
        self.replanner.as_ref().map_or(&[], Replanner::replans)
    }

    /// How many re-plans changed the order: the page redraws the route when this changes.
    #[must_use]
    pub fn route_version(&self) -> usize {
        self.replans().iter().filter(|r| r.adopted).count()
    }

    /// The options in use.
    #[must_use]
    pub fn options(&self) -> ProposedOptions {
        self.options
    }

    /// ν (1-based, as in the paper): the position in π of the current provisional destination; N + 1 once every
    /// sheep has joined.
    #[must_use]
    pub fn nu(&self) -> usize {
        self.next + 1
    }

    /// The sheep of I, in the order they joined.
    #[must_use]
    pub fn gathered(&self) -> &[usize] {
        &self.gathered
    }

    /// Whether sheep `i` is in I.
    #[must_use]
    pub fn is_gathered(&self, i: usize) -> bool {
        self.in_set.get(i).copied().unwrap_or(false)
    }

    /// Every join so far, in order, with its step.
    #[must_use]
    pub fn joins(&self) -> &[Join] {
        &self.joined
    }

    /// The sheep whose position is the current provisional destination (π_ν), if Operation A is still on.
    #[must_use]
    pub fn destination_sheep(&self) -> Option<usize> {
        if self.phase() == Phase::Gather {
            self.order.get(self.next).copied()
        } else {
            None
        }
    }

    /// The current phase.
    #[must_use]
    pub fn phase(&self) -> Phase {
        self.phase_at(self.next)
    }

    /// The phase with ν − 1 = `next` sheep joined.
    fn phase_at(&self, next: usize) -> Phase {
        let n = self.order.len();
        let driving = match self.options.switch {
            SwitchRule::AllJoined => next >= n,
            SwitchRule::Pseudocode => next + 1 >= n,
        };
        if driving {
            Phase::Drive
        } else if next == 0 {
            Phase::Approach
        } else {
            Phase::Gather
        }
    }

    /// Whether the join test of Algorithm 1 passes on the state at k: the capture test (eq. 19) while ν = 1, the
    /// gather test (eq. 21) while ν ≤ N; `false` once every sheep has joined. The one test [`Proposed::command`]
    /// acts on and [`Proposed::join_test`] reports.
    fn join_passes(&self, sheep: &[DVec2], dog: DVec2) -> bool {
        let n = self.order.len();
        if self.next == 0 {
            // The capture test, eq. 19.
            sheep[self.order[0]].distance_squared(dog) <= self.capture_radius * self.capture_radius
        } else if self.next < n {
            // The gather test, eq. 21.
            let dest = sheep[self.order[self.next]];
            let r2 = self.goal_radius * self.goal_radius;
            self.gathered
                .iter()
                .all(|&i| sheep[i].distance_squared(dest) <= r2)
        } else {
            false
        }
    }

    /// The join test step k runs on the state at k, with the distance behind it, without running it; `None`
    /// once every sheep has joined.
    ///
    /// In the approach (ν = 1) it is the capture test, eq. 19: ‖x_π1 − x_d‖ against r_d. Afterwards it is the
    /// gather test, eq. 21: max_{i∈I} ‖x_i − x_πν‖ against g_r, attained by the gathered sheep farthest from x_πν
    /// (ties to the lowest index; that is t̃\[k\] of eq. 24 before π_ν joins). `passed` is the very test
    /// [`Proposed::command`] acts on.
    #[must_use]
    pub fn join_test(&self, sheep: &[DVec2], dog: DVec2) -> Option<JoinTest> {
        let candidate = *self.order.get(self.next)?;
        let passed = self.join_passes(sheep, dog);
        Some(if self.next == 0 {
            JoinTest {
                kind: JoinKind::Capture,
                candidate,
                farthest: candidate,
                distance: sheep[candidate].distance(dog),
                radius: self.capture_radius,
                passed,
            }
        } else {
            let dest = sheep[candidate];
            let farthest = farthest_from(sheep, self.gathered.iter().copied(), dest)
                .expect("I is non-empty once ν ≥ 2");
            JoinTest {
                kind: JoinKind::Gather,
                candidate,
                farthest,
                distance: sheep[farthest].distance(dest),
                radius: self.goal_radius,
                passed,
            }
        })
    }

    /// π_ν joins I: I\[k + 1\] = I\[k\] ∪ {π_ν} (eq. 20 for ν = 1, eq. 22 after).
    fn join(&mut self, k: u32) {
        let s = self.order[self.next];
        self.in_set[s] = true;
        self.gathered.push(s);
        self.joined.push(Join { sheep: s, step: k });
        self.next += 1;
    }

    /// The index in `order` from which a re-plan re-orders with ν − 1 = `next` sheep joined, if one may happen
    /// then (Operation A, at least two sheep to re-order).
    fn replan_tail(&self, next: usize) -> Option<usize> {
        let from = self.replanner.as_ref()?.options.from;
        if !matches!(self.phase_at(next), Phase::Approach | Phase::Gather) {
            return None;
        }
        let first = match from {
            ReplanFrom::Dog => next,
            ReplanFrom::Destination => next + 1,
        };
        (self.order.len().saturating_sub(first) >= 2).then_some(first)
    }

    /// Whether step k re-plans with ν − 1 = `next` sheep joined (after its join test), and why.
    fn replan_due(&self, k: u32, next: usize, sheep: &[DVec2]) -> Option<ReplanCause> {
        self.replan_tail(next)?;
        self.replanner.as_ref()?.due(k, sheep, &self.order[next..])
    }

    /// Re-plans at step k if a trigger is due (see the module docs).
    fn replan_if_due(&mut self, k: u32, sheep: &[DVec2], dog: DVec2, goal: DVec2) {
        let Some(cause) = self.replan_due(k, self.next, sheep) else {
            return;
        };
        let Some(first) = self.replan_tail(self.next) else {
            return;
        };
        let (order, next) = (&mut self.order, self.next);
        let Some(r) = self.replanner.as_mut() else {
            return;
        };
        let start = match r.options.from {
            ReplanFrom::Dog => dog,
            ReplanFrom::Destination => sheep[order[next]],
        };
        let solved = r.resolve(&mut order[first..], sheep, start, goal);
        r.mark_planned(k, sheep);
        if let Some((current_cost, solved_cost, adopted)) = solved {
            r.records.push(Replan {
                step: k,
                cause,
                current_cost,
                solved_cost,
                adopted,
                order: order.clone(),
            });
        }
    }

    /// Runs the join test on the state at k, then returns the dog's command for step k.
    pub fn command(&mut self, k: u32, sheep: &[DVec2], dog: DVec2, goal: DVec2) -> DogCommand {
        if self.join_passes(sheep, dog) {
            self.join(k);
        }
        self.replan_if_due(k, sheep, dog, goal);
        self.command_with(self.next, None, sheep, dog, goal)
    }

    /// What step k will do on the state at k, without doing it: the join test, then the phase, ν and the command
    /// the step uses, exactly as [`Proposed::command`] will find them (it mutates nothing, and allocates nothing
    /// unless step k re-plans).
    ///
    /// When a re-planning trigger is due in step k (after its join test), the step re-solves the order before
    /// its command; `decide` then runs that step on a copy of the state machine (the same re-plan, from the same
    /// seed) and reports what the copy does, so the command and ν shown are those of the re-planned order.
    #[must_use]
    pub fn decide(&self, k: u32, sheep: &[DVec2], dog: DVec2, goal: DVec2) -> Decision {
        let join = self.join_test(sheep, dog);
        let joining = join.filter(|t| t.passed).map(|t| t.candidate);
        let next = self.next + usize::from(joining.is_some());
        if self.replan_due(k, next, sheep).is_some() {
            let mut ahead = self.clone();
            let command = ahead.command(k, sheep, dog, goal);
            return Decision {
                command,
                phase: ahead.phase(),
                nu: Some(ahead.nu()),
                destination: ahead.destination_sheep(),
                join,
            };
        }
        let phase = self.phase_at(next);
        Decision {
            command: self.command_with(next, joining, sheep, dog, goal),
            phase,
            nu: Some(next + 1),
            destination: (phase == Phase::Gather).then(|| self.order[next]),
            join,
        }
    }

    /// The command with ν − 1 = `next` and I = the gathered sheep plus `joining` (the sheep joining in this
    /// step, when [`Proposed::decide`] looks ahead; `None` once it has joined).
    fn command_with(
        &self,
        next: usize,
        joining: Option<usize>,
        sheep: &[DVec2],
        dog: DVec2,
        goal: DVec2,
    ) -> DogCommand {
        let gathered = self.gathered.iter().copied().chain(joining);
        match self.phase_at(next) {
            Phase::Drive | Phase::Fat => fat_command(sheep, 0..sheep.len(), dog, goal),
            Phase::Approach => {
                let first = self.order[0];
                let nearest = match self.options.nearest {
                    NearestScope::Gathered => first,
                    NearestScope::All => {
                        nearest_to(sheep, 0..sheep.len(), dog).expect("non-empty flock")
                    }
                };
                DogCommand {
                    target: first,
                    nearest,
                    push_point: goal,
                }
            }
            Phase::Gather => {
                // t̃[k] (eq. 24), ñ[k] (eq. 25) and the push point x_πν of v_d3 (eq. 26).
                let dest = sheep[self.order[next]];
                let target = farthest_from(sheep, gathered.clone(), dest).expect("I is non-empty");
                let nearest = match self.options.nearest {
                    NearestScope::Gathered => nearest_to(sheep, gathered, dog),
                    NearestScope::All => nearest_to(sheep, 0..sheep.len(), dog),
                }
                .expect("non-empty set");
                DogCommand {
                    target,
                    nearest,
                    push_point: dest,
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn strategy(order: Vec<usize>, switch: SwitchRule) -> Proposed {
        Proposed::new(
            order,
            ProposedOptions {
                switch,
                ..Default::default()
            },
            30.0,
            20.0,
        )
        .unwrap()
    }

    #[test]
    fn option_names() {
        crate::choice::assert_serde_names::<SwitchRule>();
        crate::choice::assert_serde_names::<NearestScope>();
        let o: ProposedOptions =
            serde_json::from_str(r#"{"switch": "pseudocode", "nearest": "all"}"#).unwrap();
        assert_eq!(
            o,
            ProposedOptions {
                switch: SwitchRule::Pseudocode,
                nearest: NearestScope::All
            }
        );
    }

    #[test]
    fn rejects_non_permutations() {
        assert!(Proposed::new(vec![0, 0], ProposedOptions::default(), 30.0, 20.0).is_err());
        assert!(Proposed::new(vec![0, 2], ProposedOptions::default(), 30.0, 20.0).is_err());
        assert!(Proposed::new(vec![], ProposedOptions::default(), 30.0, 20.0).is_err());
    }

    #[test]
    fn approach_then_gather_then_drive() {
        // Three sheep; route 2 → 0 → 1.
        let mut sheep = vec![
            DVec2::new(100.0, 0.0),
            DVec2::new(200.0, 0.0),
            DVec2::new(0.0, 100.0),
        ];
        let goal = DVec2::ZERO;
        let mut p = strategy(vec![2, 0, 1], SwitchRule::AllJoined);
        // Dog far from π1 = 2: approach, targeting sheep 2, pushing to the goal.
        let c = p.command(0, &sheep, DVec2::new(0.0, 200.0), goal);
        assert_eq!(p.phase(), Phase::Approach);
        assert_eq!(
            c,
            DogCommand {
                target: 2,
                nearest: 2,
                push_point: goal
            }
        );
        // Dog within r_d of sheep 2: it joins; ν = 2; destination = sheep 0.
        let c = p.command(1, &sheep, DVec2::new(0.0, 125.0), goal);
        assert_eq!(p.gathered(), &[2]);
        assert_eq!(p.nu(), 2);
        assert_eq!(p.phase(), Phase::Gather);
        assert_eq!(
            c,
            DogCommand {
                target: 2,
                nearest: 2,
                push_point: sheep[0]
            }
        );
        // Sheep 2 not yet near sheep 0: no join.
        p.command(2, &sheep, DVec2::new(0.0, 125.0), goal);
        assert_eq!(p.gathered(), &[2]);
        // Move sheep 2 within g_r of sheep 0: sheep 0 joins; destination = sheep 1.
        sheep[2] = DVec2::new(85.0, 5.0);
        let c = p.command(3, &sheep, DVec2::new(60.0, 10.0), goal);
        assert_eq!(p.gathered(), &[2, 0]);
        assert_eq!(c.push_point, sheep[1]);
        assert_eq!(
            c.target, 2,
            "sheep 2 at (85,5) is farther from (200,0) than sheep 0"
        );
        assert_eq!(p.destination_sheep(), Some(1));
        // Bring both within g_r of sheep 1: it joins, Operation B.
        sheep[0] = DVec2::new(190.0, 0.0);
        sheep[2] = DVec2::new(185.0, 5.0);
        let c = p.command(4, &sheep, DVec2::new(150.0, 10.0), goal);
        assert_eq!(p.phase(), Phase::Drive);
        assert_eq!(c.push_point, goal);
        assert_eq!(
            p.joins()
                .iter()
                .map(|j| (j.sheep, j.step))
                .collect::<Vec<_>>(),
            vec![(2, 1), (0, 3), (1, 4)]
        );
        assert_eq!(p.destination_sheep(), None);
        assert_eq!(p.nu(), 4);
    }

    #[test]
    fn pseudocode_switch_drives_before_the_last_join() {
        let sheep = vec![DVec2::new(10.0, 0.0), DVec2::new(500.0, 0.0)];
        let mut p = strategy(vec![0, 1], SwitchRule::Pseudocode);
        p.command(0, &sheep, DVec2::new(0.0, 0.0), DVec2::ZERO);
        assert_eq!(p.gathered(), &[0]);
        assert_eq!(p.phase(), Phase::Drive, "ν = N = 2 fails ν < N");
        let mut q = strategy(vec![0, 1], SwitchRule::AllJoined);
        q.command(0, &sheep, DVec2::new(0.0, 0.0), DVec2::ZERO);
        assert_eq!(q.phase(), Phase::Gather);
    }

    #[test]
    fn nearest_scope_all_looks_beyond_the_gathered_set() {
        let sheep = vec![
            DVec2::new(0.0, 0.0),
            DVec2::new(100.0, 0.0),
            DVec2::new(0.0, 60.0),
        ];
        let opts = ProposedOptions {
            nearest: NearestScope::All,
            ..Default::default()
        };
        let mut p = Proposed::new(vec![0, 1, 2], opts, 30.0, 20.0).unwrap();
        let c = p.command(0, &sheep, DVec2::new(0.0, 50.0), DVec2::ZERO);
        assert_eq!(
            c.nearest, 2,
            "sheep 2 is nearest to the dog although it is not gathered"
        );
        let mut q = strategy(vec![0, 1, 2], SwitchRule::AllJoined);
        let c = q.command(0, &sheep, DVec2::new(0.0, 50.0), DVec2::ZERO);
        assert_eq!(c.nearest, 0);
    }

    /// `decide` on a clone, then `command` on the original: the same command, phase and ν, and the join
    /// happens exactly when the reported test passed.
    fn decide_then_command(
        p: &mut Proposed,
        k: u32,
        sheep: &[DVec2],
        dog: DVec2,
    ) -> (Decision, DogCommand) {
        let before = p.clone();
        let d = p.decide(k, sheep, dog, DVec2::ZERO);
        assert_eq!(*p, before, "decide changes nothing");
        let joined = p.joins().len();
        let c = p.command(k, sheep, dog, DVec2::ZERO);
        assert_eq!(d.command, c);
        assert_eq!(d.phase, p.phase());
        assert_eq!(d.nu, Some(p.nu()));
        assert_eq!(d.destination, p.destination_sheep());
        let passed = d.join.is_some_and(|t| t.passed);
        assert_eq!(p.joins().len(), joined + usize::from(passed));
        if passed {
            assert_eq!(p.joins().last().unwrap().sheep, d.join.unwrap().candidate);
        }
        (d, c)
    }

    #[test]
    fn join_tests_by_hand_and_decide_looks_ahead() {
        // Route 2 → 0 → 1, as in approach_then_gather_then_drive.
        let mut sheep = vec![
            DVec2::new(100.0, 0.0),
            DVec2::new(200.0, 0.0),
            DVec2::new(0.0, 100.0),
        ];
        let mut p = strategy(vec![2, 0, 1], SwitchRule::AllJoined);
        // Capture test (eq. 19): the dog 40 from π1 = 2, r_d = 30: not captured.
        let (d, _) = decide_then_command(&mut p, 0, &sheep, DVec2::new(0.0, 140.0));
        assert_eq!(
            d.join,
            Some(JoinTest {
                kind: JoinKind::Capture,
                candidate: 2,
                farthest: 2,
                distance: 40.0,
                radius: 30.0,
                passed: false
            })
        );
        assert_eq!(
            (d.phase, d.nu, d.destination),
            (Phase::Approach, Some(1), None)
        );
        // Exactly r_d away: the closed test captures; the step's command is already the gather's (push x_π2).
        let (d, c) = decide_then_command(&mut p, 1, &sheep, DVec2::new(0.0, 130.0));
        let t = d.join.unwrap();
        assert!(t.passed && t.distance == 30.0 && t.kind.equation() == 19);
        assert_eq!(
            (d.phase, d.nu, d.destination),
            (Phase::Gather, Some(2), Some(0))
        );
        assert_eq!(
            c.push_point, sheep[0],
            "the command after the join, not before"
        );
        // Gather test (eq. 21): I = {2}, x_π2 = sheep 0: max distance ‖(0,100) − (100,0)‖ = 100√2 > g_r.
        let (d, _) = decide_then_command(&mut p, 2, &sheep, DVec2::new(0.0, 130.0));
        let t = d.join.unwrap();
        assert_eq!(
            (t.kind, t.candidate, t.farthest, t.radius),
            (JoinKind::Gather, 0, 2, 20.0)
        );
        assert_eq!(t.distance, sheep[2].distance(sheep[0]));
        assert!(!t.passed);
        // Sheep 2 within g_r of sheep 0: sheep 0 joins; the command targets over I = {2, 0} towards sheep 1.
        sheep[2] = DVec2::new(85.0, 5.0);
        let (d, c) = decide_then_command(&mut p, 3, &sheep, DVec2::new(60.0, 10.0));
        assert!(d.join.unwrap().passed);
        assert_eq!(
            (d.nu, d.destination, c.push_point),
            (Some(3), Some(1), sheep[1])
        );
        // I = {2, 0}, x_π3 = sheep 1 at (200, 0): sheep 2 at (85, 5) is the farthest, 115.1… > 20.
        let (d, _) = decide_then_command(&mut p, 4, &sheep, DVec2::new(60.0, 10.0));
        let t = d.join.unwrap();
        assert_eq!((t.candidate, t.farthest), (1, 2));
        assert_eq!(t.distance, sheep[2].distance(sheep[1]));
        // Both within g_r: the last join, and the step already drives (FAT towards the goal).
        sheep[0] = DVec2::new(190.0, 0.0);
        sheep[2] = DVec2::new(185.0, 5.0);
        let (d, c) = decide_then_command(&mut p, 5, &sheep, DVec2::new(150.0, 10.0));
        assert!(d.join.unwrap().passed);
        assert_eq!(
            (d.phase, d.nu, d.destination),
            (Phase::Drive, Some(4), None)
        );
        assert_eq!(c.push_point, DVec2::ZERO);
        // Every sheep joined: no test any more.
        let (d, _) = decide_then_command(&mut p, 6, &sheep, DVec2::new(150.0, 10.0));
        assert_eq!(d.join, None);
    }

    #[test]
    fn the_pseudocode_switch_still_tests_the_last_sheep() {
        let sheep = vec![DVec2::new(10.0, 0.0), DVec2::new(500.0, 0.0)];
        let mut p = strategy(vec![0, 1], SwitchRule::Pseudocode);
        let (d, _) = decide_then_command(&mut p, 0, &sheep, DVec2::ZERO);
        assert_eq!(d.phase, Phase::Drive);
        let (d, _) = decide_then_command(&mut p, 1, &sheep, DVec2::ZERO);
        assert_eq!(d.phase, Phase::Drive);
        let t = d.join.unwrap();
        assert_eq!(
            (t.kind, t.candidate, t.passed),
            (JoinKind::Gather, 1, false)
        );
        crate::choice::assert_round_trip::<JoinKind>();
        assert_eq!(JoinKind::Gather.equation(), 21);
    }

    fn replanning(order: Vec<usize>, replan: ReplanOptions, sheep: &[DVec2]) -> Proposed {
        let r = Replanner::new(replan, Solver::Exact, 1, sheep, 1000).unwrap();
        Proposed::new(order, ProposedOptions::default(), 30.0, 20.0)
            .unwrap()
            .with_replanner(r)
            .unwrap()
    }

    fn line(n: usize) -> Vec<DVec2> {
        (1..=n).map(|i| DVec2::new(100.0 * i as f64, 0.0)).collect()
    }

    #[test]
    fn every_k_fires_k_steps_after_the_last_plan_and_a_tie_keeps_the_order() {
        // Sheep at x = 100, 200, 300, 400; the dog at x = 500 (no capture); the order 0,1,2,3 runs out and back.
        let sheep = line(4);
        let dog = DVec2::new(500.0, 0.0);
        let every = ReplanOptions {
            every: Some(3),
            ..ReplanOptions::NEVER
        };
        let mut p = replanning(vec![0, 1, 2, 3], every, &sheep);
        for k in 0..10 {
            let c = p.command(k, &sheep, dog, DVec2::ZERO);
            let expect_target = if k < 3 { 0 } else { 3 };
            assert_eq!(
                c.target, expect_target,
                "k = {k}: the re-plan at k = 3 steers k = 3 already"
            );
        }
        let steps: Vec<u32> = p.replans().iter().map(|r| r.step).collect();
        assert_eq!(steps, [3, 6, 9]);
        let first = &p.replans()[0];
        assert_eq!(first.cause, ReplanCause::Every);
        assert_eq!((first.current_cost, first.solved_cost), (1100.0, 500.0));
        assert!(first.adopted);
        assert_eq!(first.order, [3, 2, 1, 0]);
        for r in &p.replans()[1..] {
            assert!(!r.adopted, "the same instance again: a tie keeps the order");
            assert_eq!(r.current_cost, r.solved_cost);
        }
        assert_eq!(p.order(), &[3, 2, 1, 0]);
        assert_eq!(p.route_version(), 1);
        assert_eq!(p.replanner().unwrap().planned_step(), 9);
    }

    #[test]
    fn drift_fires_strictly_beyond_d_on_free_sheep_only_and_resets_its_reference() {
        let mut sheep = line(4);
        let goal = DVec2::ZERO;
        let drift = ReplanOptions {
            drift: Some(10.0),
            ..ReplanOptions::NEVER
        };
        // Order 3,2,1,0 from a dog within r_d of sheep 3: it joins at k = 0.
        let mut p = replanning(vec![3, 2, 1, 0], drift, &sheep);
        let dog = DVec2::new(420.0, 0.0);
        p.command(0, &sheep, dog, goal);
        assert_eq!(p.gathered(), &[3]);
        // A gathered sheep drifting does not count.
        sheep[3].y = 50.0;
        p.command(1, &sheep, dog, goal);
        assert!(p.replans().is_empty());
        // A free sheep exactly D away: not "more than D".
        sheep[1].x += 10.0;
        p.command(2, &sheep, dog, goal);
        assert!(p.replans().is_empty());
        sheep[1].x += 0.5;
        p.command(3, &sheep, dog, goal);
        assert_eq!(p.replans().len(), 1);
        assert_eq!(p.replans()[0].step, 3);
        assert_eq!(p.replans()[0].cause, ReplanCause::Drift);
        assert_eq!(&p.replans()[0].order[..1], &[3], "I is never re-ordered");
        // The reference is now the state at k = 3: no new re-plan until a sheep moves again.
        p.command(4, &sheep, dog, goal);
        assert_eq!(p.replans().len(), 1);
        assert_eq!(p.replanner().unwrap().planned_positions(), &sheep[..]);
    }

    #[test]
    fn both_triggers_at_once_and_never_in_operation_b_or_with_one_free_sheep() {
        let mut sheep = line(3);
        let both = ReplanOptions {
            every: Some(2),
            drift: Some(5.0),
            from: ReplanFrom::Dog,
        };
        let dog = DVec2::new(1000.0, 0.0);
        let mut p = replanning(vec![0, 1, 2], both, &sheep);
        p.command(0, &sheep, dog, DVec2::ZERO);
        p.command(1, &sheep, dog, DVec2::ZERO);
        sheep[2].y += 6.0;
        p.command(2, &sheep, dog, DVec2::ZERO);
        assert_eq!(p.replans().len(), 1);
        assert_eq!(p.replans()[0].cause, ReplanCause::Both);

        // Two sheep, the first captured at k = 0: one free sheep is a forced order, no re-plan.
        let two = line(2);
        let every = ReplanOptions {
            every: Some(1),
            ..ReplanOptions::NEVER
        };
        let mut q = replanning(vec![0, 1], every, &two);
        for k in 0..5 {
            q.command(k, &two, DVec2::new(100.0, 10.0), DVec2::ZERO);
        }
        assert_eq!(q.gathered(), &[0]);
        assert!(q.replans().is_empty());

        // Operation B: every sheep joined, nothing left to order.
        let one_spot = vec![DVec2::new(100.0, 0.0); 3];
        let mut d = replanning(vec![0, 1, 2], every, &one_spot);
        for k in 0..3 {
            d.command(k, &one_spot, DVec2::new(100.0, 10.0), DVec2::ZERO);
        }
        assert_eq!(d.phase(), Phase::Drive);
        let before = d.replans().len();
        for k in 3..8 {
            d.command(k, &one_spot, DVec2::new(100.0, 10.0), DVec2::ZERO);
        }
        assert_eq!(d.replans().len(), before);
    }

    #[test]
    fn from_the_destination_keeps_it_and_reorders_the_rest() {
        // Order 0,2,1,3: from x_0 = (100, 0) the rest costs 200 + 100 + 200 + 400 = 900; out and back is 700.
        let sheep = line(4);
        let opts = ReplanOptions {
            every: Some(1),
            drift: None,
            from: ReplanFrom::Destination,
        };
        let mut p = replanning(vec![0, 2, 1, 3], opts, &sheep);
        let c = p.command(1, &sheep, DVec2::new(-500.0, 0.0), DVec2::ZERO);
        let r = &p.replans()[0];
        assert_eq!(
            (r.current_cost, r.solved_cost, r.adopted),
            (900.0, 700.0, true)
        );
        assert_eq!(p.order()[0], 0, "the provisional destination stays");
        assert_eq!(c.target, 0);
    }

    #[test]
    fn bad_triggers_name_their_field() {
        let field = |o: ReplanOptions| o.validate(100).unwrap_err().field();
        let every = |k| ReplanOptions {
            every: Some(k),
            ..ReplanOptions::NEVER
        };
        let drift = |d| ReplanOptions {
            drift: Some(d),
            ..ReplanOptions::NEVER
        };
        assert_eq!(field(every(0)), Some("replan_every"));
        assert_eq!(field(every(101)), Some("replan_every"));
        for d in [0.0, -1.0, f64::NAN, f64::INFINITY, 2e9] {
            assert_eq!(field(drift(d)), Some("replan_drift"), "{d}");
        }
        assert!(every(100).validate(100).is_ok());
        assert!(drift(1e-3).validate(100).is_ok());
        assert!(ReplanOptions::NEVER.validate(1).is_ok());
        assert!(ReplanOptions::recommended().validate(10_000).is_ok());
        let sheep = line(3);
        assert!(Replanner::new(every(0), Solver::Exact, 1, &sheep, 100).is_err());
        let r = Replanner::new(every(5), Solver::Exact, 1, &sheep[..2], 100).unwrap();
        let p = Proposed::new(vec![0, 1, 2], ProposedOptions::default(), 30.0, 20.0).unwrap();
        assert!(
            p.with_replanner(r).is_err(),
            "one reference position per sheep"
        );
    }

    #[test]
    fn replan_options_compare_drift_by_value() {
        let a = ReplanOptions {
            drift: Some(20.0),
            ..ReplanOptions::NEVER
        };
        assert_eq!(a, a);
        assert_ne!(a, ReplanOptions::NEVER);
        let json = serde_json::to_string(&ReplanOptions::recommended()).unwrap();
        assert_eq!(json, r#"{"every":100,"drift":20.0,"from":"destination"}"#);
        assert_eq!(
            serde_json::from_str::<ReplanOptions>(&json).unwrap(),
            ReplanOptions::recommended()
        );
    }
}
