//! The proposed method for several dogs (an extension beyond the paper; docs/several-dogs.md, issue 25 item 3).
//!
//! The route split ([`crate::route::split`]) gives each dog j a route over its own sheep. Each dog then runs
//! Algorithm 1 on its own sheep ([`Proposed::for_group`]): capture π_j1 (eq. 19), gather its sheep along its
//! route (eqs. 20–26, the tests over its own sheep) and drive its group to the goal (Operation B: FAT over its
//! own sheep). The dogs do not coordinate after the split.
//!
//! **Resting.** Each step, on the state at k and before its command, a dog whose sheep are all in the goal disk
//! (‖x_i − x_g‖ ≤ g_r, the test of eq. 8 over its group) *rests*: it does not move (v_dj = 0, so J_j does not
//! grow) and its state machine is not advanced (no join test runs). It resumes where it stopped as soon as one
//! of its sheep leaves the disk. A dog with an empty route (more dogs than the split uses) rests throughout: it
//! stays at its start, its route costing 0. Resting rather than helping keeps each dog to its own group (the
//! split is the whole coordination), and a dog that reaches the goal first does not push its group back out
//! while it waits; success is still eq. 8 over every sheep (k_end unchanged).

use glam::DVec2;

use super::{Decision, DogCommand, Phase, Proposed, ProposedOptions, Repelled};
use crate::error::Result;

/// Every dog's Algorithm 1 over its own route (see the module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct Team {
    /// One strategy per dog, dog 1 first; `None` for a dog with an empty route.
    dogs: Vec<Option<Proposed>>,
    goal_radius: f64,
}

impl Team {
    /// The team following `routes` (one per dog, disjoint, in a flock of `n_sheep`) with `options` and the radii
    /// r_d and g_r.
    ///
    /// # Errors
    /// As [`Proposed::for_group`] for a route that repeats a sheep or names one outside the flock.
    pub fn new(
        routes: &[Vec<usize>],
        n_sheep: usize,
        options: ProposedOptions,
        capture_radius: f64,
        goal_radius: f64,
    ) -> Result<Self> {
        let dogs = routes
            .iter()
            .map(|r| {
                (!r.is_empty())
                    .then(|| {
                        Proposed::for_group(
                            r.clone(),
                            n_sheep,
                            options,
                            capture_radius,
                            goal_radius,
                        )
                    })
                    .transpose()
            })
            .collect::<Result<Vec<_>>>()?;
        Ok(Self { dogs, goal_radius })
    }

    /// M, the number of dogs (of routes).
    #[must_use]
    pub fn len(&self) -> usize {
        self.dogs.len()
    }

    /// Whether the team has no dog (never: a team has at least one).
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.dogs.is_empty()
    }

    /// Dog j's strategy (`None` for an empty route or `j` ≥ M).
    #[must_use]
    pub fn dog(&self, j: usize) -> Option<&Proposed> {
        self.dogs.get(j).and_then(Option::as_ref)
    }

    /// Dog j's route (0-based sheep indices, in order; empty for a dog with no sheep); `None` for `j` ≥ M.
    #[must_use]
    pub fn route(&self, j: usize) -> Option<&[usize]> {
        self.dogs
            .get(j)
            .map(|d| d.as_ref().map_or(&[][..], Proposed::order))
    }

    /// Whether dog j rests in a step from the state `sheep`: every sheep of its route is within g_r of `goal`
    /// (vacuously for an empty route).
    #[must_use]
    pub fn rests(&self, j: usize, sheep: &[DVec2], goal: DVec2) -> bool {
        let r2 = self.goal_radius * self.goal_radius;
        self.route(j)
            .unwrap_or(&[])
            .iter()
            .all(|&i| sheep[i].distance_squared(goal) <= r2)
    }

    /// Dog j's command for step `k` (its join test runs first), or `None` if it rests.
    pub fn command(
        &mut self,
        j: usize,
        k: u32,
        sheep: &[DVec2],
        dog: DVec2,
        goal: DVec2,
    ) -> Option<DogCommand> {
        if self.rests(j, sheep, goal) {
            return None;
        }
        self.dogs[j]
            .as_mut()
            .map(|p| p.command(k, sheep, dog, goal))
    }

    /// What [`Team::command`] will do for dog j in step `k`, without doing it; `None` if it rests.
    #[must_use]
    pub fn decide(
        &self,
        j: usize,
        k: u32,
        sheep: &[DVec2],
        dog: DVec2,
        goal: DVec2,
    ) -> Option<Decision> {
        if self.rests(j, sheep, goal) {
            return None;
        }
        self.dog(j).map(|p| p.decide(k, sheep, dog, goal))
    }

    /// The sheep dog j's repulsion ranges over ([`Proposed::repelled`] over its own sheep; none for an empty
    /// route).
    #[must_use]
    pub fn repelled(
        &self,
        j: usize,
        phase: Phase,
        nearest: usize,
        joining: Option<usize>,
        n: usize,
    ) -> Repelled<'_> {
        match self.dog(j) {
            Some(p) => p.repelled(phase, nearest, joining, n),
            None => Repelled::none(),
        }
    }

    /// The team's phase: the earliest of its dogs' (approach, then gather, then drive; dogs with no sheep do
    /// not count), so the team is in Operation A until every dog has gathered all its sheep.
    #[must_use]
    pub fn phase(&self) -> Phase {
        let rank = |p: Phase| match p {
            Phase::Approach => 0,
            Phase::Gather => 1,
            Phase::Drive | Phase::Fat | Phase::Strombom => 2,
        };
        self.dogs
            .iter()
            .flatten()
            .map(Proposed::phase)
            .min_by_key(|&p| rank(p))
            .unwrap_or(Phase::Drive)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::guidance::NearestScope;

    fn sheep() -> Vec<DVec2> {
        vec![
            DVec2::new(100.0, 0.0),
            DVec2::new(200.0, 0.0),
            DVec2::new(0.0, 100.0),
            DVec2::new(5.0, 5.0),
        ]
    }

    #[test]
    fn each_dog_runs_algorithm_1_over_its_own_sheep() {
        let x = sheep();
        let mut t = Team::new(
            &[vec![2, 0], vec![1], vec![]],
            4,
            ProposedOptions::default(),
            30.0,
            20.0,
        )
        .unwrap();
        assert_eq!(t.len(), 3);
        assert_eq!(t.route(0), Some(&[2, 0][..]));
        assert_eq!(t.route(2), Some(&[][..]));
        assert_eq!(t.route(3), None);
        // Dog 2 captures sheep 1 alone: its route has one sheep, so it drives at once, FAT over {1}.
        let c = t
            .command(1, 0, &x, DVec2::new(200.0, 20.0), DVec2::ZERO)
            .unwrap();
        assert_eq!(t.dog(1).unwrap().phase(), Phase::Drive);
        assert_eq!(
            (c.target, c.nearest),
            (1, 1),
            "its own sheep, not sheep 3 or 0"
        );
        // Dog 1 approaches sheep 2.
        let d = t
            .decide(0, 0, &x, DVec2::new(0.0, 200.0), DVec2::ZERO)
            .unwrap();
        assert_eq!((d.phase, d.command.target), (Phase::Approach, 2));
        assert_eq!(t.phase(), Phase::Approach, "the earliest phase");
        // The empty route rests; so would a dog whose sheep are all home.
        assert!(t.rests(2, &x, DVec2::ZERO));
        assert_eq!(t.command(2, 0, &x, DVec2::ZERO, DVec2::ZERO), None);
        let mut home = x.clone();
        home[1] = DVec2::new(3.0, 0.0);
        assert!(t.rests(1, &home, DVec2::ZERO));
        assert_eq!(t.decide(1, 1, &home, DVec2::ZERO, DVec2::ZERO), None);
        assert!(!t.rests(0, &home, DVec2::ZERO));
        assert_eq!(t.repelled(2, Phase::Drive, 0, None, 4).count(), 0);
        assert_eq!(
            t.repelled(1, Phase::Drive, 1, None, 4).collect::<Vec<_>>(),
            [1]
        );
    }

    #[test]
    fn nearest_all_means_the_dogs_own_sheep() {
        let x = sheep();
        let options = ProposedOptions {
            nearest: NearestScope::All,
            ..ProposedOptions::default()
        };
        let t = Team::new(&[vec![2, 0], vec![1, 3]], 4, options, 30.0, 20.0).unwrap();
        // Dog 1 stands on sheep 3 (dog 2's): its nearest is still one of its own.
        let d = t
            .decide(0, 0, &x, DVec2::new(5.0, 5.0), DVec2::ZERO)
            .unwrap();
        assert!([2, 0].contains(&d.command.nearest), "{d:?}");
        assert!(Team::new(&[vec![0, 0]], 4, options, 30.0, 20.0).is_err());
        assert!(Team::new(&[vec![4]], 4, options, 30.0, 20.0).is_err());
    }
}
