//! The route design that precedes a run of the proposed method (and of the re-planning method): the settled
//! flock of (parameters, seed) and a steppable route search on it, turned into the [`World`] that follows its plan.

use super::{with_dog_start, Replanning, World};
use crate::error::{Error, Result};
use crate::guidance::{ProposedOptions, ReplanOptions};
use crate::params::Params;
use crate::route::{Plan, Progress, RouteProblem, RouteSearch, SearchStep, Solver};
use crate::sim::{place, Flock};

/// The route design of a run of the proposed method: the settled flock of (parameters, seed) and a steppable
/// route search on it, started from the seed's random order (section 3.1).
///
/// Step it in any batches (the page runs one per frame), then turn it into the [`World`] that follows its plan
/// with [`RouteDesign::into_world`] or [`RouteDesign::to_world`]: the result is exactly
/// `World::new(params, &Method::Proposed { solver, options }, seed)`, the CLI's run.
#[derive(Debug, Clone)]
pub struct RouteDesign {
    params: Params,
    flock: Flock,
    search: RouteSearch,
    seed: u64,
}

impl RouteDesign {
    /// Places and settles the flock of (`params`, `seed`) and prepares `solver` on it (nothing is run yet).
    ///
    /// # Errors
    /// [`Error::OutOfRange`] for invalid parameters or solver budgets, on `n` for more sheep than the route
    /// planner takes, on `solver` for the exact solver beyond its size limit.
    pub fn new(params: Params, solver: Solver, seed: u64) -> Result<Self> {
        let params = with_dog_start(params, seed)?;
        super::refuse_dogs_in(
            &params,
            "1 for a route design, which plans one dog's route (with several dogs the proposed method \
             plans its route split in World::new, World::with_team_plan; docs/several-dogs.md)",
        )?;
        let flock = place(&params, seed)?;
        let problem = RouteProblem::for_flock(&params, &flock)?;
        let search = RouteSearch::new(problem, solver, seed)?;
        Ok(Self {
            params,
            flock,
            search,
            seed,
        })
    }

    /// The run's seed.
    #[must_use]
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// Runs up to `k` more iterations of the search (see [`RouteSearch::step`]).
    pub fn step(&mut self, k: u64) -> Progress {
        self.search.step(k)
    }

    /// Runs one iteration of the search and reports it (for RLS the candidate move, its ΔW and whether it was
    /// kept; see [`RouteSearch::step_one`]); `None` once the search is done.
    pub fn step_one(&mut self) -> Option<SearchStep> {
        self.search.step_one()
    }

    /// Runs the search to the end of its budget.
    pub fn finish(&mut self) -> Progress {
        self.search.finish()
    }

    /// Starts or stops recording the search's W per iteration (see [`RouteSearch::record_trace`]).
    pub fn record_trace(&mut self, on: bool) {
        self.search.record_trace(on);
    }

    /// Whether the search's budget is spent (the design can become a world).
    #[must_use]
    pub fn is_done(&self) -> bool {
        self.search.progress().done
    }

    /// The parameters.
    #[must_use]
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// The settled flock (the state at k = 0 of the run).
    #[must_use]
    pub fn flock(&self) -> &Flock {
        &self.flock
    }

    /// The route search: progress, budget, orders, trace and plan.
    #[must_use]
    pub fn search(&self) -> &RouteSearch {
        &self.search
    }

    /// The world that follows the finished design's plan with `options`.
    ///
    /// # Errors
    /// [`Error::Input`] if the search has not finished (its route would not be the one [`World::new`] plans).
    pub fn into_world(self, options: ProposedOptions) -> Result<World> {
        let plan = self.finished_plan()?;
        World::with_plan(self.params, self.flock, plan, options)
    }

    /// As [`RouteDesign::into_world`], keeping the design (the page keeps it on screen).
    ///
    /// # Errors
    /// As [`RouteDesign::into_world`].
    pub fn to_world(&self, options: ProposedOptions) -> Result<World> {
        let plan = self.finished_plan()?;
        World::with_plan(self.params.clone(), self.flock.clone(), plan, options)
    }

    /// The world that follows `plan`, a plan computed elsewhere for this design (a Web Worker finished a copy of
    /// it), with `options`. The plan must be this search's: its initial order and W are the ones this design
    /// started from, its order visits every sheep once, and its W is this flock's W of that order, bit for bit.
    /// The world is then exactly [`RouteDesign::to_world`]'s once this design is finished with the same solver:
    /// the flock is this design's (a pure function of parameters and seed), and the route is the plan's.
    ///
    /// # Errors
    /// [`Error::Input`] naming what does not match; as [`World::with_plan`] otherwise.
    pub fn to_world_with(&self, plan: Plan, options: ProposedOptions) -> Result<World> {
        self.check_plan(&plan)?;
        World::with_plan(self.params.clone(), self.flock.clone(), plan, options)
    }

    /// As [`RouteDesign::to_world_with`], re-planning with `replan` (this design's solver and seed): exactly
    /// [`RouteDesign::to_replanning_world`]'s world once this design is finished with the same solver.
    ///
    /// # Errors
    /// As [`RouteDesign::to_world_with`]; as [`ReplanOptions::validate`] for bad triggers.
    pub fn to_replanning_world_with(
        &self,
        plan: Plan,
        options: ProposedOptions,
        replan: ReplanOptions,
    ) -> Result<World> {
        self.check_plan(&plan)?;
        self.replanning_world(plan, options, replan)
    }

    /// Whether `plan` is this search's plan (see [`RouteDesign::to_world_with`]).
    fn check_plan(&self, plan: &Plan) -> Result<()> {
        let search = &self.search;
        let mismatch = |what: &str| {
            Err(Error::Input(format!(
                "the plan was not made for this route design: {what}"
            )))
        };
        if plan.initial_order != search.initial_order()
            || plan.initial_cost.to_bits() != search.initial_cost().to_bits()
        {
            return mismatch("another initial order");
        }
        let mut seen = vec![false; self.flock.len()];
        if plan.order.len() != seen.len()
            || !plan
                .order
                .iter()
                .all(|&i| i < seen.len() && !std::mem::replace(&mut seen[i], true))
        {
            return mismatch("its order does not visit every sheep once");
        }
        if plan.cost.to_bits() != search.problem().cost(&plan.order).to_bits() {
            return mismatch("its W is not this flock's W of its order");
        }
        Ok(())
    }

    /// The world that follows the finished design's plan with `options`, re-planning with `replan` (the same
    /// solver and budget as the design, and the design's seed): exactly
    /// `World::new(params, &Method::Replan { solver, options, replan }, seed)`.
    ///
    /// # Errors
    /// As [`RouteDesign::into_world`]; as [`ReplanOptions::validate`] for bad triggers.
    pub fn into_replanning_world(
        self,
        options: ProposedOptions,
        replan: ReplanOptions,
    ) -> Result<World> {
        let plan = self.finished_plan()?;
        let replanning = self.replanning(replan);
        World::with_replanning(self.params, self.flock, plan, options, replanning)
    }

    /// As [`RouteDesign::into_replanning_world`], keeping the design.
    ///
    /// # Errors
    /// As [`RouteDesign::into_replanning_world`].
    pub fn to_replanning_world(
        &self,
        options: ProposedOptions,
        replan: ReplanOptions,
    ) -> Result<World> {
        let plan = self.finished_plan()?;
        self.replanning_world(plan, options, replan)
    }

    /// The re-planning world on a copy of this design's flock, following `plan`.
    fn replanning_world(
        &self,
        plan: Plan,
        options: ProposedOptions,
        replan: ReplanOptions,
    ) -> Result<World> {
        World::with_replanning(
            self.params.clone(),
            self.flock.clone(),
            plan,
            options,
            self.replanning(replan),
        )
    }

    /// Re-planning with `replan` and this design's solver and seed.
    fn replanning(&self, replan: ReplanOptions) -> Replanning {
        Replanning {
            replan,
            solver: self.search.solver(),
            seed: self.seed,
        }
    }

    fn finished_plan(&self) -> Result<Plan> {
        if self.is_done() {
            Ok(self.search.plan())
        } else {
            Err(Error::Input(
                "the route design has not finished: step or finish it first".into(),
            ))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::guidance::Method;

    #[test]
    fn a_design_stepped_in_batches_is_world_new() {
        let params = Params::with_flock(8, 0.001);
        let solver = Solver::Rls {
            operator: crate::route::Operator::Jump,
            iterations: 300,
        };
        let options = ProposedOptions::default();
        let mut design = RouteDesign::new(params.clone(), solver, 4).unwrap();
        design.record_trace(true);
        assert!(design.to_world(options).is_err(), "not finished yet");
        while !design.step(37).done {}
        assert_eq!(design.search().trace().len(), 301);
        let mut paged = design.to_world(options).unwrap();
        let mut direct = World::new(params, &Method::Proposed { solver, options }, 4).unwrap();
        assert_eq!(paged.plan(), direct.plan());
        assert_eq!(paged.run(), direct.run());
        assert_eq!(paged.dog_trail(), direct.dog_trail());
        assert_eq!(design.into_world(options).unwrap().plan(), direct.plan());
    }
}
