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
//! The re-planner of the re-planning method (the paper's future work) is in `replan.rs`; its types are
//! re-exported here.

use glam::DVec2;
use serde::{Deserialize, Serialize};

use super::fat::fat_command;
use super::team::TeamHome;
use super::{farthest_from, nearest_to, Decision, DogCommand, Phase, Repelled};
use crate::choice::{impl_choice, Choice};
use crate::error::{Error, Result};
use crate::route::SplitObjective;

pub use super::replan::{
    Replan, ReplanCause, ReplanFrom, ReplanOptions, Replanner, DEFAULT_REPLAN_DRIFT,
    DEFAULT_REPLAN_EVERY,
};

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

impl_choice!(serde: SwitchRule, NearestScope);
impl_choice!(JoinKind);

/// The proposed method's named options.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ProposedOptions {
    /// When Operation B starts.
    pub switch: SwitchRule,
    /// The range of the nearest-sheep search.
    pub nearest: NearestScope,
    /// With several dogs, what the route split minimises (docs/several-dogs.md); ignored with one dog. Written
    /// to JSON only when not the default `makespan`, so every one-dog configuration keeps its JSON and hash.
    #[serde(skip_serializing_if = "SplitObjective::is_default")]
    pub split: SplitObjective,
    /// With several dogs, what a dog does once its sheep are all in the goal ([`super::team`]); ignored with
    /// one dog, and written to JSON only when not the default `help`.
    #[serde(skip_serializing_if = "TeamHome::is_default")]
    pub home: TeamHome,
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
    /// Whether this is one dog of a team running Algorithm 1 over its own sheep ([`Proposed::for_group`]): then
    /// U, the sheep of Operation B and of "all sheep", is the route's sheep, not the whole flock.
    group: bool,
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
            group: false,
        })
    }

    /// One dog of a team (docs/several-dogs.md): Algorithm 1 over its own sheep only, the distinct sheep of
    /// `route` (indices into a flock of `n_sheep`), visited in that order. U is the route's sheep: Operation B
    /// is FAT over them (target the farthest of them from the goal, nearest the nearest of them), and
    /// [`NearestScope::All`] ranges over them; the capture and gather tests (eqs. 19, 21) are over them already.
    ///
    /// # Errors
    /// [`Error::Input`] if `route` is empty or repeats a sheep or names one that is not below `n_sheep`.
    pub fn for_group(
        route: Vec<usize>,
        n_sheep: usize,
        options: ProposedOptions,
        capture_radius: f64,
        goal_radius: f64,
    ) -> Result<Self> {
        let mut seen = vec![false; n_sheep];
        for &i in &route {
            if i >= n_sheep || std::mem::replace(&mut seen[i], true) {
                return Err(Error::Input(format!(
                    "the route {route:?} repeats a sheep or names one not below {n_sheep}"
                )));
            }
        }
        if route.is_empty() {
            return Err(Error::Input("the route is empty".into()));
        }
        let n = route.len();
        Ok(Self {
            order: route,
            options,
            capture_radius,
            goal_radius,
            next: 0,
            joined: Vec::with_capacity(n),
            in_set: vec![false; n_sheep],
            gathered: Vec::with_capacity(n),
            replanner: None,
            group: true,
        })
    }

    /// U, the sheep Algorithm 1 ranges over in a flock of `n`: every sheep, or a team dog's own
    /// ([`Proposed::for_group`]).
    #[must_use]
    pub fn flock(&self, n: usize) -> Repelled<'_> {
        if self.group {
            Repelled::listed(&self.order)
        } else {
            Repelled::every(n)
        }
    }

    /// Whether this is one dog of a team, over its own sheep ([`Proposed::for_group`]).
    #[must_use]
    pub fn is_group(&self) -> bool {
        self.group
    }

    /// The sheep the dog's repulsion ranges over in a step in `phase` with the nearest sheep `nearest` (see
    /// [`super::Guidance::repelled`]), in a flock of `n`: U ([`Proposed::flock`]) in Operation B and under
    /// [`NearestScope::All`]; under eq. 25 I while gathering (with `joining`) and {π₁} in the approach.
    #[must_use]
    pub fn repelled(
        &self,
        phase: Phase,
        nearest: usize,
        joining: Option<usize>,
        n: usize,
    ) -> Repelled<'_> {
        if self.options.nearest == NearestScope::Gathered {
            match phase {
                Phase::Approach => return Repelled::one(nearest),
                Phase::Gather => return Repelled::gathered(&self.gathered, joining),
                Phase::Fat | Phase::Drive | Phase::Strombom => {}
            }
        }
        self.flock(n)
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
        let flock = self.flock(sheep.len());
        match self.phase_at(next) {
            Phase::Drive | Phase::Fat | Phase::Strombom => fat_command(sheep, flock, dog, goal),
            Phase::Approach => {
                let first = self.order[0];
                let nearest = match self.options.nearest {
                    NearestScope::Gathered => first,
                    NearestScope::All => nearest_to(sheep, flock, dog).expect("non-empty flock"),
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
                    NearestScope::All => nearest_to(sheep, flock, dog),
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
                nearest: NearestScope::All,
                split: SplitObjective::Makespan,
                home: TeamHome::Help
            }
        );
        // The split is written only when not the default, so one-dog options keep their JSON.
        assert_eq!(
            serde_json::to_string(&ProposedOptions::default()).unwrap(),
            r#"{"switch":"all-joined","nearest":"gathered"}"#
        );
        let sum: ProposedOptions = serde_json::from_str(r#"{"split": "sum"}"#).unwrap();
        assert_eq!(sum.split, SplitObjective::Sum);
        assert!(serde_json::to_string(&sum)
            .unwrap()
            .contains(r#""split":"sum""#));
        assert!(serde_json::from_str::<ProposedOptions>(r#"{"split": "max"}"#).is_err());
        let rest: ProposedOptions = serde_json::from_str(r#"{"home": "rest"}"#).unwrap();
        assert_eq!(rest.home, TeamHome::Rest);
        assert!(serde_json::from_str::<ProposedOptions>(r#"{"home": "sleep"}"#).is_err());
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
}
