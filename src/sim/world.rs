//! The world: the flock, the dog, a guidance strategy and the metrics, advanced by a fixed step.
//!
//! One call of [`World::step`] is one time step k → k + 1 of eqs. 2 and 10, **synchronous**: the sheep velocities
//! (eq. 3) and the dog's command and velocity (eq. 11) are all computed from the state at k, then everything
//! moves. Before each step the world checks the goal condition (eq. 8) on the state at k; the first k at which
//! every sheep is within g_r of x_g is k_end (possibly 0, if the settled flock already sits in the goal). A run
//! that has not succeeded after T steps is **censored**: a failure, not an error. J (eq. 9) is the dog's path
//! length Σ_{k=1}^{k_end} ‖x_d[k] − x_d[k−1]‖.
//!
//! Same (parameters, method, seed) ⇒ bit-identical trajectory: every operation is IEEE-754 `+ − × ÷ √` in a fixed
//! order, with no platform math function, no hashing of floats and no parallelism inside a run.

use glam::DVec2;
use serde::{Deserialize, Serialize};

use super::dog::{control_velocity, DogGains};
use super::placement::{place, Flock, FlockDynamics};
use crate::error::Result;
use crate::guidance::{DogCommand, Fat, Guidance, Method, Phase, Proposed, ProposedOptions};
use crate::params::Params;
use crate::route::{self, Plan, RouteProblem};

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
    /// The settled flock of (`params`, `seed`) with the dog at x_d[0], guided by FAT.
    ///
    /// # Errors
    /// [`crate::Error::OutOfRange`] if `params` is invalid.
    pub fn fat(params: Params, seed: u64) -> Result<Self> {
        Self::new(params, &Method::Fat, seed)
    }

    /// The settled flock of (`params`, `seed`), guided by `method`.
    ///
    /// The flock depends on (`params`, `seed`) only, never on the method, so FAT and every operator of the
    /// proposed method start from the identical flock. The proposed method plans its route on the settled
    /// flock with [`route::plan`] and the same `seed` (the route search draws from its own stream).
    ///
    /// # Errors
    /// [`crate::Error::OutOfRange`] if `params` is invalid; [`crate::Error::Solver`] if the route solver cannot
    /// handle the instance (e.g. Held–Karp beyond its size limit).
    pub fn new(params: Params, method: &Method, seed: u64) -> Result<Self> {
        let flock = place(&params, seed)?;
        match method {
            Method::Fat => Self::from_flock(params, flock, Guidance::Fat(Fat)),
            Method::Proposed { solver, options } => {
                let problem = RouteProblem::new(params.dog_start, &flock.positions, params.goal)?;
                let plan = route::plan(&problem, solver, seed)?;
                Self::with_plan(params, flock, plan, *options)
            }
        }
    }

    /// A world guided by the proposed method along an already planned route (e.g. the one the page animated).
    ///
    /// # Errors
    /// As [`World::from_flock`]; [`crate::Error::Input`] if the plan's order is not a permutation of the flock.
    pub fn with_plan(
        params: Params,
        flock: Flock,
        plan: Plan,
        options: ProposedOptions,
    ) -> Result<Self> {
        let strategy = Proposed::new(
            plan.order.clone(),
            options,
            params.capture_radius,
            params.goal_radius,
        )?;
        if plan.order.len() != flock.len() {
            return Err(crate::Error::Input(format!(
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
    /// [`crate::Error::OutOfRange`] if the dynamics parameters are invalid; [`crate::Error::Input`] if the flock
    /// is empty, its arrays disagree in length, or a coordinate is not finite.
    pub fn from_flock(params: Params, flock: Flock, guidance: Guidance) -> Result<Self> {
        params.validate_dynamics()?;
        validate_flock(&flock)?;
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
    pub fn summary(&self) -> RunSummary {
        RunSummary {
            success: matches!(self.outcome, Outcome::Success { .. }),
            steps: self.k,
            distance: self.distance,
        }
    }

    /// The parameters.
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// The flock (positions x[k] and velocities v[k − 1]).
    pub fn flock(&self) -> &Flock {
        &self.flock
    }

    /// The sheep positions x_i[k].
    pub fn sheep(&self) -> &[DVec2] {
        &self.flock.positions
    }

    /// The dog's position x_d[k].
    pub fn dog(&self) -> DVec2 {
        self.dog
    }

    /// The dog's last velocity v_d[k − 1] (0 before the first step).
    pub fn dog_velocity(&self) -> DVec2 {
        self.dog_velocity
    }

    /// The dog's positions x_d[0..=k].
    pub fn dog_trail(&self) -> &[DVec2] {
        &self.dog_trail
    }

    /// J[0..=k]: the dog's cumulative distance after each step.
    pub fn distance_trail(&self) -> &[f64] {
        &self.distance_trail
    }

    /// The current step k.
    pub fn k(&self) -> u32 {
        self.k
    }

    /// J[k] (eq. 9).
    pub fn distance(&self) -> f64 {
        self.distance
    }

    /// The number of sheep within g_r of x_g.
    pub fn in_goal(&self) -> usize {
        self.in_goal
    }

    /// The outcome so far.
    pub fn outcome(&self) -> Outcome {
        self.outcome
    }

    /// The strategy and its state.
    pub fn guidance(&self) -> &Guidance {
        &self.guidance
    }

    /// The current phase.
    pub fn phase(&self) -> Phase {
        self.guidance.phase()
    }

    /// The planned route (proposed method only).
    pub fn plan(&self) -> Option<&Plan> {
        self.plan.as_ref()
    }

    /// The command used in the last step (`None` before the first).
    pub fn last_command(&self) -> Option<DogCommand> {
        self.command
    }
}

/// Checks that a flock is non-empty, its arrays agree and every coordinate is finite.
///
/// # Errors
/// [`crate::Error::Input`] naming the problem.
pub fn validate_flock(flock: &Flock) -> Result<()> {
    use crate::error::Error;
    if flock.positions.is_empty() {
        return Err(Error::Input(
            "the flock is empty: at least one sheep is needed".into(),
        ));
    }
    if flock.positions.len() > crate::params::N_MAX {
        return Err(Error::out_of_range(
            "n",
            flock.positions.len(),
            format!("at most {}", crate::params::N_MAX),
        ));
    }
    if flock.velocities.len() != flock.positions.len() {
        return Err(Error::Input(format!(
            "{} positions but {} velocities",
            flock.positions.len(),
            flock.velocities.len()
        )));
    }
    let bound = crate::params::COORDINATE_BOUND;
    for (i, (p, v)) in flock.positions.iter().zip(&flock.velocities).enumerate() {
        if !(p.is_finite()
            && v.is_finite()
            && p.abs().max_element() <= bound
            && v.abs().max_element() <= bound)
        {
            return Err(Error::Input(format!(
                "sheep {i}: coordinates must be finite and within ±{bound:e}"
            )));
        }
    }
    Ok(())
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
        assert!(World::from_flock(p.clone(), nan, Guidance::Fat(Fat)).is_err());
        let mismatched = Flock {
            positions: vec![DVec2::ZERO],
            velocities: vec![],
        };
        assert!(World::from_flock(p, mismatched, Guidance::Fat(Fat)).is_err());
    }
}
