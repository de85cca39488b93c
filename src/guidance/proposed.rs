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
//! most one sheep joins per step, and the dog's command at step k already uses the updated ν.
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

use glam::DVec2;
use serde::{Deserialize, Serialize};

use super::fat::fat_command;
use super::{farthest_from, nearest_to, DogCommand, Phase};
use crate::choice::{impl_choice, Choice};
use crate::error::{Error, Result};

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

/// The state machine of Algorithm 1.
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
        })
    }

    /// The planned order π (0-based sheep indices).
    #[must_use]
    pub fn order(&self) -> &[usize] {
        &self.order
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
        let n = self.order.len();
        let driving = match self.options.switch {
            SwitchRule::AllJoined => self.next >= n,
            SwitchRule::Pseudocode => self.next + 1 >= n,
        };
        if driving {
            Phase::Drive
        } else if self.next == 0 {
            Phase::Approach
        } else {
            Phase::Gather
        }
    }

    /// π_ν joins I: I\[k + 1\] = I\[k\] ∪ {π_ν} (eq. 20 for ν = 1, eq. 22 after).
    fn join(&mut self, k: u32) {
        let s = self.order[self.next];
        self.in_set[s] = true;
        self.gathered.push(s);
        self.joined.push(Join { sheep: s, step: k });
        self.next += 1;
    }

    /// Runs the join test on the state at k, then returns the dog's command for step k.
    pub fn command(&mut self, k: u32, sheep: &[DVec2], dog: DVec2, goal: DVec2) -> DogCommand {
        let n = self.order.len();
        if self.next == 0 {
            // The capture test, eq. 19.
            if sheep[self.order[0]].distance_squared(dog)
                <= self.capture_radius * self.capture_radius
            {
                self.join(k);
            }
        } else if self.next < n {
            // The gather test, eq. 21.
            let dest = sheep[self.order[self.next]];
            let r2 = self.goal_radius * self.goal_radius;
            if self
                .gathered
                .iter()
                .all(|&i| sheep[i].distance_squared(dest) <= r2)
            {
                self.join(k);
            }
        }
        match self.phase() {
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
                let dest = sheep[self.order[self.next]];
                let target = farthest_from(sheep, self.gathered.iter().copied(), dest)
                    .expect("I is non-empty");
                let nearest = match self.options.nearest {
                    NearestScope::Gathered => nearest_to(sheep, self.gathered.iter().copied(), dog),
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
}
