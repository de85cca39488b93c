//! Guidance strategies: what the dog aims at each step.
//!
//! Every strategy answers one question per step — given the state at k, which sheep is the target, which sheep
//! is "nearest" for the repulsion term, and which point is the flock pushed towards — as a [`DogCommand`]. The
//! world then applies the one control law of eq. 11 ([`crate::sim::dog::control_velocity`]) to it. So FAT and the
//! proposed method differ only in the command, never in the physics, and the page, the CLI and the experiments
//! treat them alike through [`Guidance`].

pub mod fat;
pub mod proposed;

use glam::DVec2;
use serde::{Deserialize, Serialize};

use crate::route::Solver;

pub use fat::Fat;
pub use proposed::{NearestScope, Proposed, ProposedOptions, SwitchRule};

/// The arguments of the control law for one step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DogCommand {
    /// The sheep the dog is attracted to (t[k] or t̃[k]).
    pub target: usize,
    /// The sheep the dog is repelled from (n[k] or ñ[k]).
    pub nearest: usize,
    /// The point the flock is pushed towards (x_g, or x_πν in Operation A).
    pub push_point: DVec2,
}

/// What the dog is doing, as shown on the page and printed by the CLI.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Phase {
    /// Plain FAT towards the goal (the baseline method).
    Fat,
    /// Proposed method, ν = 1: closing on the first sheep of the route.
    Approach,
    /// Proposed method, Operation A with ν ≥ 2: gathering I at the provisional destination x_πν.
    Gather,
    /// Proposed method, Operation B: FAT over all sheep towards the goal.
    Drive,
}

impl Phase {
    /// The phase's name (one word, as in `data-metric="phase"` on the page).
    pub fn name(self) -> &'static str {
        match self {
            Phase::Fat => "fat",
            Phase::Approach => "approach",
            Phase::Gather => "gather",
            Phase::Drive => "drive",
        }
    }
}

/// The guidance method of a run, as chosen by a user: what [`crate::sim::World::new`] builds its strategy from.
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
}

impl Method {
    /// "fat" or "proposed".
    pub fn name(&self) -> &'static str {
        match self {
            Method::Fat => "fat",
            Method::Proposed { .. } => "proposed",
        }
    }

    /// The route solver, for the proposed method.
    pub fn solver(&self) -> Option<&Solver> {
        match self {
            Method::Fat => None,
            Method::Proposed { solver, .. } => Some(solver),
        }
    }
}

/// A guidance strategy the world calls each step.
#[derive(Debug, Clone, PartialEq)]
pub enum Guidance {
    /// Farthest Agent Targeting (section 2.3).
    Fat(Fat),
    /// The route-based method of section 3.2.
    Proposed(Box<Proposed>),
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
        }
    }

    /// The current phase.
    pub fn phase(&self) -> Phase {
        match self {
            Guidance::Fat(_) => Phase::Fat,
            Guidance::Proposed(p) => p.phase(),
        }
    }

    /// The proposed strategy's state, if this is the proposed method.
    pub fn proposed(&self) -> Option<&Proposed> {
        match self {
            Guidance::Proposed(p) => Some(p),
            Guidance::Fat(_) => None,
        }
    }
}
