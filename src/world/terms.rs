//! The terms of the next step: for the state at k, everything that moves each agent from k to k + 1.
//!
//! [`StepTerms::compute`] looks at a [`World`] at step k and fills, in reused flat buffers:
//! * per sheep, the unweighted and weighted terms of eq. 3 (eqs. 4–7), |S_i| and v_i\[k\] ([`SheepTerms`]; layout
//!   in [`crate::sim::terms`]);
//! * the dog's [`Decision`] for step k: its command (target t\[k\] or t̃\[k\], nearest n\[k\] or ñ\[k\], push point
//!   x_g or x_πν), the phase, ν, and the proposed method's join test with the distance behind it (eq. 19 against
//!   r_d, eq. 21 against g_r);
//! * the dog's terms v_d1 … v_d3 (eqs. 12–14, or 26 in Operation A) for that command, weighted, and v_d (eq. 11)
//!   ([`DogTerms`]).
//!
//! These are the terms of the step the world takes next, **not** of the last one: [`World::step`] from the same
//! state moves every sheep by exactly [`SheepTerms::velocities`] and the dog by exactly [`DogTerms::velocity`],
//! with exactly [`StepTerms::command`]. The proposed method's join test runs at the start of step k and may
//! advance ν (and so change the command); [`Guidance::decide`](crate::guidance::Guidance::decide) runs it
//! without acting on it (and, under re-planning, runs a re-plan due in step k on a copy), so the command shown
//! is the one step k uses. Everything is computed by the functions the step itself calls (see
//! [`crate::sim::terms`]); `tests/terms.rs` checks it bit for bit against [`World::step`] for FAT, for the
//! proposed method in each phase and for the re-planning method across its re-plans, under every model reading.
//!
//! With several dogs (FAT or the proposed method, see [`crate::world`]) the decision is dog 1's and [`StepTerms::dogs`] and
//! [`StepTerms::commands`] hold every dog's terms and command, from the computation [`World::step`] itself makes;
//! the sheep's flight terms are the combined ones.
//!
//! Strömbom's dog ([`crate::guidance::strombom`]) takes its own rule's step, not eq. 11: its [`DogTerms`] have
//! zero terms and its step as v_d, and [`StepTerms::strombom`] holds the rule's decision (the mode, Γ, the
//! target point, f(N), whether it stops).
//!
//! Computed on demand (the page calls [`StepTerms::compute`] once per frame while the force overlay or the
//! inspector is on; the CLI once, in `sheepdog step --terms`), allocation-free once warm; the cost is one
//! neighbour search (as in a step) plus O(N).

use super::World;
use crate::error::{Error, Result};
use crate::guidance::{Decision, DogCommand, JoinTest, Phase, StrombomDecision};
use crate::params::MAX_DOGS;
use crate::sim::terms::{neighbours_of, DogTerm, DogTerms, SheepTerms};

/// The terms of the next step of a world, in reused buffers.
#[derive(Debug, Clone, Default)]
pub struct StepTerms {
    k: Option<u32>,
    sheep: SheepTerms,
    dog: DogTerms,
    decision: Option<Decision>,
    strombom: Option<StrombomDecision>,
    neighbour_list: Vec<u32>,
    team: Option<Team>,
}

/// Every dog's command and terms, with several dogs.
#[derive(Debug, Clone, Copy)]
struct Team {
    len: usize,
    commands: [DogCommand; MAX_DOGS],
    terms: [DogTerms; MAX_DOGS],
    decisions: [Option<Decision>; MAX_DOGS],
    resting: [bool; MAX_DOGS],
}

impl StepTerms {
    /// Empty buffers; nothing computed yet.
    #[must_use]
    pub fn new() -> Self {
        Self::default()
    }

    /// Computes the terms of the step `world` takes next, from its state at k (also for a finished run: then
    /// the terms of the step [`World::force_step`] would take).
    pub fn compute(&mut self, world: &World) {
        if world.pack.len() > 1 {
            self.compute_team(world);
            return;
        }
        self.team = None;
        let x = &world.flock.positions;
        let decision = world
            .guidance
            .decide(world.k, x, world.dog(), world.params.goal);
        let c = decision.command;
        let joining = decision.join.filter(|t| t.passed).map(|t| t.candidate);
        let repelled = world
            .guidance
            .repelled(decision.phase, c.nearest, joining, x.len())
            .map(|i| x[i]);
        self.strombom = world.guidance.strombom(x, world.dog(), world.params.goal);
        self.dog = match self.strombom {
            Some(d) => DogTerms {
                velocity: d.velocity,
                ..DogTerms::default()
            },
            None => DogTerms::with_law(
                &world.law,
                world.dog(),
                x[c.target],
                x[c.nearest],
                c.push_point,
                repelled,
            ),
        };
        self.sheep
            .compute(&world.params, &world.flock, Some(world.dog()));
        self.decision = Some(decision);
        self.k = Some(world.k);
    }

    /// [`StepTerms::compute`] with several dogs.
    fn compute_team(&mut self, world: &World) {
        let step = world.team_terms();
        self.strombom = None; // Strömbom's dog runs alone (World refuses it with several dogs)
        self.dog = step.terms[0];
        self.sheep
            .compute_with_dogs(&world.params, &world.flock, world.pack.positions());
        self.decision = Some(step.decisions[0].unwrap_or(Decision {
            command: step.commands[0],
            phase: world.guidance.phase(),
            nu: None,
            destination: None,
            join: None,
        }));
        self.team = Some(Team {
            len: world.pack.len(),
            commands: step.commands,
            terms: step.terms,
            decisions: step.decisions,
            resting: step.resting,
        });
        self.k = Some(world.k);
    }

    /// Every dog's terms (one dog: [`StepTerms::dog`] alone; empty before the first [`StepTerms::compute`]).
    #[must_use]
    pub fn dogs(&self) -> &[DogTerms] {
        match &self.team {
            Some(t) => &t.terms[..t.len],
            None if self.decision.is_some() => std::slice::from_ref(&self.dog),
            None => &[],
        }
    }

    /// Every dog's command (one dog: [`StepTerms::command`] alone; empty before the first
    /// [`StepTerms::compute`]).
    #[must_use]
    pub fn commands(&self) -> &[DogCommand] {
        match (&self.team, &self.decision) {
            (Some(t), _) => &t.commands[..t.len],
            (None, Some(d)) => std::slice::from_ref(&d.command),
            (None, None) => &[],
        }
    }

    /// Every dog's decision with the proposed method for several dogs (`None` for a dog that rests in the
    /// step, and for FAT); empty with one dog and before the first [`StepTerms::compute`].
    #[must_use]
    pub fn decisions(&self) -> &[Option<Decision>] {
        self.team.as_ref().map_or(&[], |t| &t.decisions[..t.len])
    }

    /// Which dogs rest in the step (the proposed method for several dogs; all `false` for FAT); empty with one
    /// dog.
    #[must_use]
    pub fn resting(&self) -> &[bool] {
        self.team.as_ref().map_or(&[], |t| &t.resting[..t.len])
    }

    /// The step k whose state the terms were computed from (`None` before the first [`StepTerms::compute`]).
    #[must_use]
    pub fn k(&self) -> Option<u32> {
        self.k
    }

    /// Every sheep's terms, |S_i| and v_i\[k\].
    #[must_use]
    pub fn sheep(&self) -> &SheepTerms {
        &self.sheep
    }

    /// The dog's terms v_d1 … v_d3, weighted, and v_d\[k\] (zeros before the first [`StepTerms::compute`]).
    #[must_use]
    pub fn dog(&self) -> &DogTerms {
        &self.dog
    }

    /// The strategy's decision for step k: command, phase, ν, join test.
    #[must_use]
    pub fn decision(&self) -> Option<&Decision> {
        self.decision.as_ref()
    }

    /// Strömbom's decision for step k (mode, Γ, target point, f(N), stop), for Strömbom's dog only.
    #[must_use]
    pub fn strombom(&self) -> Option<&StrombomDecision> {
        self.strombom.as_ref()
    }

    /// The command step k uses: the target, the nearest sheep (0-based) and the push point.
    #[must_use]
    pub fn command(&self) -> Option<DogCommand> {
        self.decision.map(|d| d.command)
    }

    /// The phase step k runs in.
    #[must_use]
    pub fn phase(&self) -> Option<Phase> {
        self.decision.map(|d| d.phase)
    }

    /// The proposed method's join test in step k (eq. 19 or 21), with its distance and radius.
    #[must_use]
    pub fn join_test(&self) -> Option<JoinTest> {
        self.decision.and_then(|d| d.join)
    }

    /// The equation of the dog's term `t` in this step: 12, 13, and for v_d3 26 in the gather phase (pushing
    /// away from x_πν), 14 otherwise.
    #[must_use]
    pub fn dog_equation(&self, t: DogTerm) -> u8 {
        t.equation(self.phase() == Some(Phase::Gather))
    }

    /// The neighbours S_i (eq. 1) of sheep `i` in `world`'s state, 0-based and in increasing order, for
    /// highlighting; their number is [`SheepTerms::neighbour_counts`]`[i]` of the same state. O(N), into a reused
    /// buffer (also [`StepTerms::neighbour_list`]).
    ///
    /// # Errors
    /// [`Error::OutOfRange`] on `sheep` if `i` is not a sheep of `world`.
    pub fn neighbours_of(&mut self, world: &World, i: usize) -> Result<&[u32]> {
        let n = world.flock.len();
        if i >= n {
            return Err(Error::out_of_range(
                "sheep",
                i,
                format!("a sheep index in 0..{n}"),
            ));
        }
        let law = world.dynamics.law();
        neighbours_of(law, &world.flock.positions, i, &mut self.neighbour_list);
        Ok(&self.neighbour_list)
    }

    /// The neighbours found by the last [`StepTerms::neighbours_of`] (`u32` sheep indices).
    #[must_use]
    pub fn neighbour_list(&self) -> &[u32] {
        &self.neighbour_list
    }
}
