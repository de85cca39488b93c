//! The proposed method for several dogs (an extension beyond the paper; docs/several-dogs.md, issue 25 item 3).
//!
//! The route split ([`crate::route::split`]) gives each dog j a route over its own sheep. Each dog then runs
//! Algorithm 1 on its own sheep ([`Proposed::for_group`]): capture π_j1 (eq. 19), gather its sheep along its
//! route (eqs. 20–26, the tests over its own sheep) and drive its group to the goal (Operation B: FAT over its
//! own sheep). The dogs do not coordinate after the split.
//!
//! **Once its group is home** ([`TeamHome`], the option `home`). Each step, on the state at k and before its
//! command, a dog whose sheep are all in the goal disk (‖x_i − x_g‖ ≤ g_r, the test of eq. 8 over its group) is
//! *home*; its state machine is then not advanced (no join test runs), and it resumes Algorithm 1 where it
//! stopped as soon as one of its sheep leaves the disk. A dog with an empty route (the split gave it no sheep)
//! is home from the start; its route costs 0. While home, the dog
//! * `help` (default): runs FAT over every sheep (target the sheep farthest from the goal, eq. 15; nearest the
//!   sheep nearest to it, eq. 16; push point the goal; its repulsion over every sheep), the rule of the public
//!   program's dogs, until every sheep is home;
//! * `rest`: does not move (v_dj = 0, so J_j does not grow).
//!
//! `help` is the default because a dog that stops near the goal still repels the sheep the others bring in
//! (the paper's flight term has no range), so resting does not keep it out of the way, and in a first look
//! (docs/several-dogs.md) helping succeeded at least as often, much more often under the `sum` split, whose
//! empty routes would otherwise leave dogs idle. Success is eq. 8 over every sheep either way (k_end unchanged).

use glam::DVec2;

use super::fat::fat_command;
use super::{Decision, DogCommand, Phase, Proposed, ProposedOptions, Repelled};
use crate::choice::{impl_choice, Choice};
use crate::error::Result;

/// What a dog of the team does once every sheep of its route is in the goal (the option `home`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum TeamHome {
    /// FAT over every sheep until all are home (see the module docs). Default.
    #[default]
    Help,
    /// Stand still.
    Rest,
}

impl Choice for TeamHome {
    const FIELD: &'static str = "home";
    const ALL: &'static [Self] = &[TeamHome::Help, TeamHome::Rest];

    fn name(self) -> &'static str {
        match self {
            TeamHome::Help => "help",
            TeamHome::Rest => "rest",
        }
    }
}

impl_choice!(serde: TeamHome);

impl TeamHome {
    /// Whether this is the default (the JSON leaves it out).
    #[must_use]
    pub fn is_default(&self) -> bool {
        *self == TeamHome::default()
    }
}

/// Every dog's Algorithm 1 over its own route (see the module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct Team {
    /// One strategy per dog, dog 1 first; `None` for a dog with an empty route.
    dogs: Vec<Option<Proposed>>,
    home: TeamHome,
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
        Ok(Self {
            dogs,
            home: options.home,
            goal_radius,
        })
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

    /// What a dog does once its group is home.
    #[must_use]
    pub fn home(&self) -> TeamHome {
        self.home
    }

    /// Whether dog j's group is home in the state `sheep`: every sheep of its route is within g_r of `goal`
    /// (vacuously for an empty route).
    #[must_use]
    pub fn is_home(&self, j: usize, sheep: &[DVec2], goal: DVec2) -> bool {
        let r2 = self.goal_radius * self.goal_radius;
        self.route(j)
            .unwrap_or(&[])
            .iter()
            .all(|&i| sheep[i].distance_squared(goal) <= r2)
    }

    /// The decision of a dog whose group is home: `help`'s FAT over every sheep (phase [`Phase::Fat`]), or
    /// `None` to rest.
    fn at_home(&self, sheep: &[DVec2], dog: DVec2, goal: DVec2) -> Option<Decision> {
        (self.home == TeamHome::Help).then(|| Decision {
            command: fat_command(sheep, 0..sheep.len(), dog, goal),
            phase: Phase::Fat,
            nu: None,
            destination: None,
            join: None,
        })
    }

    /// Dog j's command for step `k` and the phase it runs in (its join test runs first); a dog whose group is
    /// home helps (phase [`Phase::Fat`]) or rests (`None`).
    pub fn command(
        &mut self,
        j: usize,
        k: u32,
        sheep: &[DVec2],
        dog: DVec2,
        goal: DVec2,
    ) -> Option<(DogCommand, Phase)> {
        if self.is_home(j, sheep, goal) {
            return self.at_home(sheep, dog, goal).map(|d| (d.command, d.phase));
        }
        self.dogs[j]
            .as_mut()
            .map(|p| (p.command(k, sheep, dog, goal), p.phase()))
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
        if self.is_home(j, sheep, goal) {
            return self.at_home(sheep, dog, goal);
        }
        self.dog(j).map(|p| p.decide(k, sheep, dog, goal))
    }

    /// The sheep dog j's repulsion ranges over in a step in `phase`: every sheep for a helping dog
    /// ([`Phase::Fat`]), else [`Proposed::repelled`] over its own sheep (none for an empty route).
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
            _ if phase == Phase::Fat => Repelled::every(n),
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
        assert_eq!((t.len(), t.home()), (3, TeamHome::Help));
        assert_eq!(t.route(0), Some(&[2, 0][..]));
        assert_eq!(t.route(2), Some(&[][..]));
        assert_eq!(t.route(3), None);
        // Dog 2 captures sheep 1 alone: its route has one sheep, so it drives at once, FAT over {1}.
        let (c, phase) = t
            .command(1, 0, &x, DVec2::new(200.0, 20.0), DVec2::ZERO)
            .unwrap();
        assert_eq!(
            (phase, t.dog(1).unwrap().phase()),
            (Phase::Drive, Phase::Drive)
        );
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
        // The empty route is home from the start: it helps, FAT over every sheep (the farthest is sheep 1).
        assert!(t.is_home(2, &x, DVec2::ZERO));
        let (c, phase) = t
            .command(2, 0, &x, DVec2::new(4.0, 4.0), DVec2::ZERO)
            .unwrap();
        assert_eq!((c.target, c.nearest, phase), (1, 3, Phase::Fat));
        assert_eq!(t.repelled(2, Phase::Fat, 3, None, 4).count(), 4);
        let mut home = x.clone();
        home[1] = DVec2::new(3.0, 0.0);
        assert!(t.is_home(1, &home, DVec2::ZERO));
        let d = t.decide(1, 1, &home, DVec2::ZERO, DVec2::ZERO).unwrap();
        assert_eq!((d.phase, d.nu, d.join), (Phase::Fat, None, None));
        assert!(!t.is_home(0, &home, DVec2::ZERO));
        assert_eq!(t.repelled(2, Phase::Drive, 0, None, 4).count(), 0);
        // Resting instead: no command.
        let rest = ProposedOptions {
            home: TeamHome::Rest,
            ..ProposedOptions::default()
        };
        let mut r = Team::new(&[vec![2, 0], vec![1], vec![]], 4, rest, 30.0, 20.0).unwrap();
        assert_eq!(r.command(2, 0, &x, DVec2::ZERO, DVec2::ZERO), None);
        assert_eq!(r.decide(1, 1, &home, DVec2::ZERO, DVec2::ZERO), None);
        crate::choice::assert_serde_names::<TeamHome>();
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
