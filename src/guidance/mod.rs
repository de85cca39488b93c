//! Guidance strategies: what the dog aims at each step.
//!
//! Every strategy answers one question per step — given the state at k, which sheep is the target, which sheep
//! is "nearest" for the repulsion term, and which point is the flock pushed towards — as a [`DogCommand`]. The
//! world then applies the one control law of eq. 11 ([`crate::sim::dog::control_velocity`]) to it. So FAT and the
//! proposed method differ only in the command, never in the physics, and the page, the CLI and the experiments
//! treat them alike through [`Guidance`].
//!
//! * [`fat`]: Farthest Agent Targeting, the selection rules t\[k\] (eq. 15) and n\[k\] (eq. 16).
//! * [`proposed`]: the route-based gathering of section 3.2 (eqs. 19–26): the capture test (eq. 19), the
//!   I-updates (eqs. 20, 22), the gather test (eq. 21), the end of Operation A (eq. 23), t̃\[k\] and ñ\[k\]
//!   (eqs. 24–25) and the push point x_πν of v_d3 (eq. 26).
//! * [`Guidance::decide`]: what the next step will do (command, phase, ν, the join test and its distance),
//!   without doing it, for the page's inspector and `sheepdog step --terms`.
//! * [`proposed`] also holds the re-planning method ([`Method::Replan`], [`proposed::Replanner`]): the proposed
//!   method that re-solves the order of the sheep not yet gathered when a trigger fires (the paper's future work).
//! * [`farthest_from`] and [`nearest_to`] here: the arg max / arg min behind eqs. 15–16 and 24–25, over any
//!   index set. **Ties** go to the **lowest sheep index**.
//! * [`Guidance::repelled`]: the set of a step's nearest-sheep search (every sheep for FAT and Operation B, I
//!   while gathering under eq. 25), over which the averaged repulsion of the `dog_repulsion_range` option
//!   ([`crate::sim::dog::averaged_repulsion`]) ranges.
//! * [`team`]: the proposed method for several dogs (an extension, docs/several-dogs.md): each dog runs
//!   Algorithm 1 over its own route of the split ([`Guidance::Team`]); the world steps the dogs one by one
//!   through [`Team`], and the one-dog calls here answer for dog 1.
//! * [`strombom`]: Strömbom's collect-and-drive dog (issue 26), the field's standard baseline: its own rule
//!   for the dog's step ([`Guidance::strombom`]), not the control law of eq. 11.

pub mod fat;
pub mod proposed;
mod replan;
pub mod strombom;
pub mod team;

use glam::DVec2;
use serde::{Deserialize, Serialize};

use crate::choice::{impl_choice, Choice};
use crate::route::Solver;

pub use fat::Fat;
pub use proposed::{
    JoinKind, JoinTest, NearestScope, Proposed, ProposedOptions, Replan, ReplanCause, ReplanFrom,
    ReplanOptions, Replanner, SwitchRule,
};
pub use strombom::{StrombomDecision, StrombomMode, StrombomOptions};
pub use team::{Team, TeamHome};

/// The arguments of the control law for one step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DogCommand {
    /// The sheep the dog is attracted to (t\[k\] or t̃\[k\]).
    pub target: usize,
    /// The sheep the dog is repelled from (n\[k\] or ñ\[k\]).
    pub nearest: usize,
    /// The point the flock is pushed towards (x_g, or x_πν in Operation A).
    pub push_point: DVec2,
}

/// What a strategy does in step k, looked up on the state at k without changing anything ([`Guidance::decide`]):
/// the command, the phase and, for the proposed method, ν and its join test.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Decision {
    /// The command step k uses (after its join test).
    pub command: DogCommand,
    /// The phase step k runs in (after its join test).
    pub phase: Phase,
    /// ν in step k, 1-based, after its join test (N + 1 once every sheep has joined); `None` for FAT.
    pub nu: Option<usize>,
    /// π_ν, the sheep whose position is the push point, in the gather phase.
    pub destination: Option<usize>,
    /// The join test of step k, with its distance; `None` for FAT and once every sheep has joined.
    pub join: Option<JoinTest>,
}

/// The index in `ids` of the sheep farthest from `point` (the arg max of eqs. 15 and 24); ties to the lowest
/// index; `None` if `ids` is empty.
#[must_use]
pub fn farthest_from(
    positions: &[DVec2],
    ids: impl IntoIterator<Item = usize>,
    point: DVec2,
) -> Option<usize> {
    extremum(positions, ids, point, |d, best| d > best)
}

/// The index in `ids` of the sheep nearest to `point` (the arg min of eqs. 16 and 25); ties to the lowest
/// index; `None` if `ids` is empty.
#[must_use]
pub fn nearest_to(
    positions: &[DVec2],
    ids: impl IntoIterator<Item = usize>,
    point: DVec2,
) -> Option<usize> {
    extremum(positions, ids, point, |d, best| d < best)
}

#[inline]
fn extremum(
    positions: &[DVec2],
    ids: impl IntoIterator<Item = usize>,
    point: DVec2,
    better: impl Fn(f64, f64) -> bool,
) -> Option<usize> {
    let mut best: Option<(usize, f64)> = None;
    for i in ids {
        let d = positions[i].distance_squared(point);
        best = match best {
            Some((bi, bd)) if !(better(d, bd) || (d == bd && i < bi)) => Some((bi, bd)),
            _ => Some((i, d)),
        };
    }
    best.map(|(i, _)| i)
}

/// Strömbom's decision as a [`DogCommand`], for display: the farthest sheep from Γ, the sheep nearest the dog
/// and the target point.
fn strombom_command(d: &StrombomDecision) -> DogCommand {
    DogCommand {
        target: d.farthest,
        nearest: d.nearest,
        push_point: d.target_point,
    }
}

/// The sheep a step's repulsion ranges over ([`Guidance::repelled`]): sheep indices, each once, without
/// allocating.
#[derive(Debug, Clone)]
pub struct Repelled<'a> {
    all: std::ops::Range<usize>,
    listed: std::slice::Iter<'a, usize>,
    extra: Option<usize>,
}

impl<'a> Repelled<'a> {
    /// Every sheep of a flock of `n`.
    fn every(n: usize) -> Self {
        Self {
            all: 0..n,
            ..Self::none()
        }
    }

    /// The sheep `ids`.
    fn listed(ids: &'a [usize]) -> Self {
        Self {
            listed: ids.iter(),
            ..Self::none()
        }
    }

    /// The one sheep `i`.
    fn one(i: usize) -> Self {
        Self {
            extra: Some(i),
            ..Self::none()
        }
    }

    /// The sheep `ids` and `extra`.
    fn gathered(ids: &'a [usize], extra: Option<usize>) -> Self {
        Self {
            listed: ids.iter(),
            extra,
            ..Self::none()
        }
    }

    fn none() -> Self {
        Self {
            all: 0..0,
            listed: [].iter(),
            extra: None,
        }
    }
}

impl Iterator for Repelled<'_> {
    type Item = usize;

    fn next(&mut self) -> Option<usize> {
        self.all
            .next()
            .or_else(|| self.listed.next().copied())
            .or_else(|| self.extra.take())
    }
}

/// What the dog is doing, as shown on the page and printed by the CLI.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Phase {
    /// Plain FAT towards the goal (the baseline method).
    Fat,
    /// Proposed method, ν = 1: closing on the first sheep of the route.
    Approach,
    /// Proposed method, Operation A with ν ≥ 2: gathering I at the provisional destination x_πν.
    Gather,
    /// Proposed method, Operation B: FAT over all sheep towards the goal.
    Drive,
    /// Strömbom's dog (collecting or driving: [`StrombomMode`]).
    Strombom,
}

impl Choice for Phase {
    const FIELD: &'static str = "phase";
    const ALL: &'static [Self] = &[
        Phase::Fat,
        Phase::Approach,
        Phase::Gather,
        Phase::Drive,
        Phase::Strombom,
    ];

    /// One word, as in `data-metric="phase"` on the page.
    fn name(self) -> &'static str {
        match self {
            Phase::Fat => "fat",
            Phase::Approach => "approach",
            Phase::Gather => "gather",
            Phase::Drive => "drive",
            Phase::Strombom => "strombom",
        }
    }
}

/// The kind of a [`Method`], without its settings.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum MethodKind {
    /// Farthest Agent Targeting, the baseline.
    #[default]
    Fat,
    /// The proposed route-based method.
    Proposed,
    /// The proposed method, re-planning the order while herding.
    Replan,
    /// Strömbom's collect-and-drive dog.
    Strombom,
}

impl Choice for MethodKind {
    const FIELD: &'static str = "method";
    const ALL: &'static [Self] = &[
        MethodKind::Fat,
        MethodKind::Proposed,
        MethodKind::Replan,
        MethodKind::Strombom,
    ];

    fn name(self) -> &'static str {
        match self {
            MethodKind::Fat => "fat",
            MethodKind::Proposed => "proposed",
            MethodKind::Replan => "replan",
            MethodKind::Strombom => "strombom",
        }
    }
}

impl_choice!(serde: Phase, MethodKind);

/// The guidance method of a run, as chosen by a user: what [`crate::World::new`] builds its strategy from.
///
/// In JSON, tagged by its [`MethodKind`] name: `{"method": "fat"}`,
/// `{"method": "proposed", "solver": {…}, "options": {…}}`,
/// `{"method": "replan", "solver": {…}, "options": {…}, "replan": {"every": 100, "drift": 20, "from": "destination"}}`
/// (without `replan`, the defaults [`ReplanOptions::recommended`]; inside it, a missing trigger is off),
/// `{"method": "strombom", "options": {"r_a": 7.07, "speed": 6.2, "stop_factor": 3}}` (every field optional).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case", tag = "method")]
pub enum Method {
    /// Farthest Agent Targeting, the baseline.
    Fat,
    /// The proposed method: plan the route with `solver`, then gather and drive.
    Proposed {
        /// The route solver (an RLS operator with its iterations, Held–Karp or 2-opt).
        solver: Solver,
        /// The proposed method's named options.
        #[serde(default)]
        options: ProposedOptions,
    },
    /// The proposed method re-planning while herding: plan with `solver`, then re-solve the order of the sheep
    /// not yet gathered (with the same solver and budget) whenever a trigger of `replan` fires.
    Replan {
        /// The route solver of the first plan and of every re-plan.
        solver: Solver,
        /// The proposed method's named options.
        #[serde(default)]
        options: ProposedOptions,
        /// The triggers and the path's start.
        #[serde(default = "ReplanOptions::recommended")]
        replan: ReplanOptions,
    },
    /// Strömbom's collect-and-drive dog ([`strombom`]).
    Strombom {
        /// Its parameters (r_a, δ_s, the stop distance).
        #[serde(default)]
        options: StrombomOptions,
    },
}

impl Method {
    /// The method's kind (its name is the JSON tag).
    #[must_use]
    pub fn kind(&self) -> MethodKind {
        match self {
            Method::Fat => MethodKind::Fat,
            Method::Proposed { .. } => MethodKind::Proposed,
            Method::Replan { .. } => MethodKind::Replan,
            Method::Strombom { .. } => MethodKind::Strombom,
        }
    }

    /// The route solver, for the proposed and the re-planning method.
    #[must_use]
    pub fn solver(&self) -> Option<&Solver> {
        match self {
            Method::Fat | Method::Strombom { .. } => None,
            Method::Proposed { solver, .. } | Method::Replan { solver, .. } => Some(solver),
        }
    }

    /// The proposed method's options, for the proposed and the re-planning method.
    #[must_use]
    pub fn options(&self) -> Option<ProposedOptions> {
        match self {
            Method::Fat | Method::Strombom { .. } => None,
            Method::Proposed { options, .. } | Method::Replan { options, .. } => Some(*options),
        }
    }

    /// The re-planning settings, for the re-planning method.
    #[must_use]
    pub fn replan(&self) -> Option<ReplanOptions> {
        match self {
            Method::Replan { replan, .. } => Some(*replan),
            Method::Fat | Method::Proposed { .. } | Method::Strombom { .. } => None,
        }
    }

    /// Strömbom's parameters, for Strömbom's dog.
    #[must_use]
    pub fn strombom(&self) -> Option<StrombomOptions> {
        match self {
            Method::Strombom { options } => Some(*options),
            Method::Fat | Method::Proposed { .. } | Method::Replan { .. } => None,
        }
    }
}

/// A guidance strategy the world calls each step.
#[derive(Debug, Clone, PartialEq)]
pub enum Guidance {
    /// Farthest Agent Targeting (section 2.3).
    Fat(Fat),
    /// The route-based method of section 3.2 (re-planning if it holds a [`Replanner`]).
    Proposed(Box<Proposed>),
    /// Strömbom's collect-and-drive dog ([`strombom`]): its command names the farthest sheep (target), the
    /// nearest sheep and the rule's target point (push point), for display; the world moves the dog by
    /// [`Guidance::strombom`] instead of eq. 11.
    Strombom(StrombomOptions),
    /// The proposed method for several dogs ([`team`]): each dog's Algorithm 1 over its own route. The world
    /// steps each dog through the [`Team`]; the one-dog calls of [`Guidance`] answer for dog 1 (FAT's command
    /// over every sheep when dog 1 has no sheep or rests, for display only).
    Team(Box<Team>),
}

impl Guidance {
    /// Decides the command for step `k` from the sheep positions at k and the dog's position.
    ///
    /// # Panics
    /// If `sheep` is empty (a world always holds at least one sheep).
    pub fn command(&mut self, k: u32, sheep: &[DVec2], dog: DVec2, goal: DVec2) -> DogCommand {
        match self {
            Guidance::Fat(f) => f.command(sheep, dog, goal),
            Guidance::Proposed(p) => p.command(k, sheep, dog, goal),
            Guidance::Strombom(o) => strombom_command(&strombom::decide(o, sheep, dog, goal)),
            Guidance::Team(t) => t
                .command(0, k, sheep, dog, goal)
                .map_or_else(|| Fat.command(sheep, dog, goal), |(c, _)| c),
        }
    }

    /// What [`Guidance::command`] will do in step `k` for the state at k, without doing it: the command, the
    /// phase, ν and the join test that step k will use (the proposed method's join test runs at the start of the
    /// step and may advance ν, and with it the command; a re-planning trigger due in step k re-orders the route
    /// before the command). Pure, and allocation-free except in a step that re-plans ([`Proposed::decide`]);
    /// [`Guidance::command`] on the same state then returns exactly this command.
    ///
    /// # Panics
    /// If `sheep` is empty.
    #[must_use]
    pub fn decide(&self, k: u32, sheep: &[DVec2], dog: DVec2, goal: DVec2) -> Decision {
        match self {
            Guidance::Fat(f) => Decision {
                command: f.command(sheep, dog, goal),
                phase: Phase::Fat,
                nu: None,
                destination: None,
                join: None,
            },
            Guidance::Proposed(p) => p.decide(k, sheep, dog, goal),
            Guidance::Team(t) => t.decide(0, k, sheep, dog, goal).unwrap_or(Decision {
                command: Fat.command(sheep, dog, goal),
                phase: t.phase(),
                nu: None,
                destination: None,
                join: None,
            }),
            Guidance::Strombom(o) => Decision {
                command: strombom_command(&strombom::decide(o, sheep, dog, goal)),
                phase: Phase::Strombom,
                nu: None,
                destination: None,
                join: None,
            },
        }
    }

    /// Strömbom's decision for the state at k (`None` for the other methods): the mode, Γ, the target point,
    /// f(N) and the dog's step, which the world then takes instead of eq. 11.
    ///
    /// # Panics
    /// If `sheep` is empty.
    #[must_use]
    pub fn strombom(&self, sheep: &[DVec2], dog: DVec2, goal: DVec2) -> Option<StrombomDecision> {
        match self {
            Guidance::Strombom(o) => Some(strombom::decide(o, sheep, dog, goal)),
            Guidance::Fat(_) | Guidance::Proposed(_) | Guidance::Team(_) => None,
        }
    }

    /// The sheep the dog's repulsion ranges over in a step that runs in `phase` with the nearest sheep
    /// `nearest` (a flock of `n`): the set its nearest-sheep search ranges over. Every sheep for FAT, in
    /// Operation B and under [`NearestScope::All`]; under eq. 25 ([`NearestScope::Gathered`]) I while gathering
    /// (with `joining`, the sheep the step's join test adds when [`Guidance::decide`] looks ahead; `None` once it
    /// has joined) and {π₁} (the nearest sheep itself) in the approach. Only the averaged repulsion of the
    /// `dog_repulsion_range` option reads it ([`crate::sim::dog::DogLaw::repulsion`]).
    #[must_use]
    pub fn repelled(
        &self,
        phase: Phase,
        nearest: usize,
        joining: Option<usize>,
        n: usize,
    ) -> Repelled<'_> {
        match self {
            Guidance::Proposed(p) => p.repelled(phase, nearest, joining, n),
            Guidance::Team(t) => t.repelled(0, phase, nearest, joining, n),
            Guidance::Fat(_) | Guidance::Strombom(_) => Repelled::every(n),
        }
    }

    /// The strategy's kind.
    #[must_use]
    pub fn kind(&self) -> MethodKind {
        match self {
            Guidance::Fat(_) => MethodKind::Fat,
            Guidance::Proposed(p) if p.replanner().is_some() => MethodKind::Replan,
            Guidance::Proposed(_) | Guidance::Team(_) => MethodKind::Proposed,
            Guidance::Strombom(_) => MethodKind::Strombom,
        }
    }

    /// The current phase.
    #[must_use]
    pub fn phase(&self) -> Phase {
        match self {
            Guidance::Fat(_) => Phase::Fat,
            Guidance::Proposed(p) => p.phase(),
            Guidance::Team(t) => t.phase(),
            Guidance::Strombom(_) => Phase::Strombom,
        }
    }

    /// The proposed strategy's state, if this is the proposed method (dog 1's with several dogs, `None` if
    /// dog 1 has no sheep).
    #[must_use]
    pub fn proposed(&self) -> Option<&Proposed> {
        match self {
            Guidance::Proposed(p) => Some(p),
            Guidance::Team(t) => t.dog(0),
            Guidance::Fat(_) | Guidance::Strombom(_) => None,
        }
    }

    /// The team of the proposed method for several dogs.
    #[must_use]
    pub fn team(&self) -> Option<&Team> {
        match self {
            Guidance::Team(t) => Some(t),
            Guidance::Fat(_) | Guidance::Proposed(_) | Guidance::Strombom(_) => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn replan_json_defaults_and_partial_triggers() {
        let m: Method =
            serde_json::from_str(r#"{"method": "replan", "solver": {"solver": "exact"}}"#).unwrap();
        assert_eq!(m.replan(), Some(ReplanOptions::recommended()));
        let m: Method = serde_json::from_str(
            r#"{"method": "replan", "solver": {"solver": "exact"}, "replan": {"every": 50}}"#,
        )
        .unwrap();
        assert_eq!(
            m.replan(),
            Some(ReplanOptions {
                every: Some(50),
                drift: None,
                from: ReplanFrom::Destination
            })
        );
        assert!(serde_json::from_str::<Method>(
            r#"{"method": "replan", "solver": {"solver": "exact"}, "replan": {"evry": 50}}"#
        )
        .is_err());
    }

    #[test]
    fn farthest_and_nearest_with_ties_to_lowest_index() {
        let pos = [
            DVec2::new(1.0, 0.0),
            DVec2::new(0.0, 5.0),
            DVec2::new(-5.0, 0.0),
            DVec2::new(0.0, 1.0),
        ];
        assert_eq!(farthest_from(&pos, 0..4, DVec2::ZERO), Some(1));
        assert_eq!(farthest_from(&pos, [2, 1], DVec2::ZERO), Some(1));
        assert_eq!(nearest_to(&pos, 0..4, DVec2::ZERO), Some(0));
        assert_eq!(nearest_to(&pos, [3, 0], DVec2::ZERO), Some(0));
        assert_eq!(nearest_to(&pos, [2], DVec2::ZERO), Some(2));
        assert_eq!(nearest_to(&pos, [], DVec2::ZERO), None);
    }

    #[test]
    fn repelled_is_the_nearest_search_set() {
        let sheep = [
            DVec2::new(0.0, 0.0),
            DVec2::new(100.0, 0.0),
            DVec2::new(0.0, 100.0),
        ];
        let ids = |g: &Guidance, phase, nearest, joining| -> Vec<usize> {
            g.repelled(phase, nearest, joining, sheep.len()).collect()
        };
        assert_eq!(ids(&Guidance::Fat(Fat), Phase::Fat, 1, None), [0, 1, 2]);
        let proposed = |nearest| {
            Guidance::Proposed(Box::new(
                Proposed::new(
                    vec![2, 0, 1],
                    ProposedOptions {
                        nearest,
                        ..ProposedOptions::default()
                    },
                    30.0,
                    20.0,
                )
                .unwrap(),
            ))
        };
        let mut g = proposed(NearestScope::Gathered);
        // The approach: {π₁}; looking ahead at its capture, I ∪ {π₁}.
        assert_eq!(ids(&g, Phase::Approach, 2, None), [2]);
        assert_eq!(ids(&g, Phase::Gather, 2, Some(2)), [2]);
        // Capture π₁ (the dog on sheep 2), then gather: I = {2}.
        let dog = sheep[2];
        let c = g.command(0, &sheep, dog, DVec2::ZERO);
        assert_eq!(g.phase(), Phase::Gather);
        assert_eq!(ids(&g, Phase::Gather, c.nearest, None), [2]);
        assert_eq!(ids(&g, Phase::Gather, c.nearest, Some(0)), [2, 0]);
        assert_eq!(ids(&g, Phase::Drive, c.nearest, None), [0, 1, 2]);
        let g = proposed(NearestScope::All);
        assert_eq!(ids(&g, Phase::Approach, 2, None), [0, 1, 2]);
        assert_eq!(ids(&g, Phase::Gather, 2, Some(2)), [0, 1, 2]);
    }

    #[test]
    fn names_are_one_set() {
        crate::choice::assert_serde_names::<Phase>();
        crate::choice::assert_serde_names::<MethodKind>();
        crate::choice::assert_serde_names::<ReplanFrom>();
        crate::choice::assert_serde_names::<ReplanCause>();
        for m in [
            Method::Fat,
            Method::Proposed {
                solver: Solver::default(),
                options: ProposedOptions::default(),
            },
            Method::Replan {
                solver: Solver::default(),
                options: ProposedOptions::default(),
                replan: ReplanOptions::recommended(),
            },
            Method::Strombom {
                options: StrombomOptions::default(),
            },
        ] {
            let json = serde_json::to_value(m).unwrap();
            assert_eq!(json["method"], m.kind().name(), "{json}");
            assert_eq!(serde_json::from_value::<Method>(json).unwrap(), m);
        }
    }
}
