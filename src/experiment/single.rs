//! The single case of section 4.2 (N = 20, ρ = 0.0012, one seed): the placement, the settled flock, the route
//! of each RLS operator with snapshots and its W-per-iteration trace, and the guided runs of every method.
//! Its Markdown is [`SingleCase::to_markdown`] (in [`super::markdown`]), its figures are in `plot`.

use glam::DVec2;

use super::grid::SweepMethod;
use super::Result;
use crate::guidance::{ProposedOptions, ReplanOptions};
use crate::params::Params;
use crate::rng::{self, Stream};
use crate::route::{Operator, Plan, RouteProblem, RouteSearch, Solver};
use crate::sim::placement::{place, scatter};
use crate::world::{RunSummary, World};

/// The paper's reported values for its own single case (section 4.2), for comparison.
pub mod paper {
    use crate::route::Operator;

    /// W(π_ini) (eq. 28).
    pub const INITIAL_COST: f64 = 1619.3436;
    /// W(π_opt) (eqs. 29–31) and k_end per operator: Reverse, Exchange, Jump.
    pub const OPERATORS: [(Operator, f64, u32); 3] = [
        (Operator::Reverse, 459.1970, 275),
        (Operator::Exchange, 739.3775, 4686),
        (Operator::Jump, 532.2572, 353),
    ];
    /// k_end of FAT.
    pub const FAT_K_END: u32 = 479;
}

/// The route at one point of the search.
#[derive(Debug, Clone, PartialEq)]
pub struct RouteSnapshot {
    /// Iterations run.
    pub iteration: u64,
    /// The order (0-based sheep indices).
    pub order: Vec<usize>,
    /// W of the order.
    pub cost: f64,
}

/// One RLS operator on the single case.
#[derive(Debug, Clone, PartialEq)]
pub struct OperatorCase {
    /// The operator.
    pub operator: Operator,
    /// The route at the snapshot iterations (the last is the final route).
    pub snapshots: Vec<RouteSnapshot>,
    /// W after every iteration, starting with W(π_ini).
    pub trace: Vec<f64>,
}

impl OperatorCase {
    /// The final route.
    #[must_use]
    pub fn last(&self) -> &RouteSnapshot {
        self.snapshots.last().expect("at least one snapshot")
    }

    /// The last iteration at which W decreased (0 if it never did).
    #[must_use]
    pub fn last_improvement(&self) -> usize {
        self.trace
            .windows(2)
            .rposition(|w| w[1] < w[0])
            .map_or(0, |i| i + 1)
    }

    /// The first iteration at which W is within `fraction` (e.g. 0.01) of its final value.
    #[must_use]
    pub fn within_of_final(&self, fraction: f64) -> usize {
        let last = self.trace.last().copied().unwrap_or(f64::NAN);
        self.trace
            .iter()
            .position(|&w| w <= last * (1.0 + fraction))
            .unwrap_or(0)
    }
}

/// One guided run of the single case.
#[derive(Debug, Clone, PartialEq)]
pub struct MethodCase {
    /// The method (RLS with the case's iterations, or FAT).
    pub method: SweepMethod,
    /// Success, k_end and J.
    pub summary: RunSummary,
    /// The dog's positions x_d[0..=k_end].
    pub dog_trail: Vec<DVec2>,
    /// The sheep at the end of the run.
    pub final_sheep: Vec<DVec2>,
    /// The planned route (proposed only).
    pub plan: Option<Plan>,
}

/// The single-case data.
#[derive(Debug, Clone, PartialEq)]
pub struct SingleCase {
    /// The parameters.
    pub params: Params,
    /// The seed (placement and route search).
    pub seed: u64,
    /// The random placement before settling.
    pub raw: Vec<DVec2>,
    /// The settled flock (k = 0).
    pub settled: Vec<DVec2>,
    /// The random initial order π_ini (shared by every operator).
    pub initial_order: Vec<usize>,
    /// W(π_ini).
    pub initial_cost: f64,
    /// Reverse, Exchange and Jump.
    pub operators: Vec<OperatorCase>,
    /// The guided runs: Reverse, Exchange, Jump, FAT (Figures 7–11).
    pub runs: Vec<MethodCase>,
}

impl SingleCase {
    /// Computes the single case for (`params`, `seed`) with `iterations` RLS iterations, snapshots of the route
    /// after 0, 100 and 1 000 iterations (those below `iterations`) and at the end.
    ///
    /// # Errors
    /// [`super::ExperimentError::Model`] if the parameters are invalid.
    pub fn compute(
        params: Params,
        seed: u64,
        iterations: u32,
        options: ProposedOptions,
    ) -> Result<Self> {
        let flock = place(&params, seed)?;
        let raw = scatter(&params, &mut rng::stream(seed, Stream::Placement));
        let problem = RouteProblem::for_flock(&params, &flock)?;
        let order = [Operator::Reverse, Operator::Exchange, Operator::Jump];
        let mut operators = Vec::new();
        let (mut initial_order, mut initial_cost) = (Vec::new(), f64::NAN);
        for op in order {
            let mut search = RouteSearch::new(
                problem.clone(),
                Solver::Rls {
                    operator: op,
                    iterations,
                },
                seed,
            )?;
            search.record_trace(true);
            initial_order = search.initial_order().to_vec();
            initial_cost = search.initial_cost();
            let mut snapshots = Vec::new();
            let mut marks: Vec<u64> = [0u64, 100, 1000]
                .into_iter()
                .filter(|&m| m < u64::from(iterations))
                .collect();
            marks.push(u64::from(iterations));
            let mut done = 0;
            for m in marks {
                search.step(m - done);
                done = m;
                let Plan { order, cost, .. } = search.plan();
                snapshots.push(RouteSnapshot {
                    iteration: m,
                    order,
                    cost,
                });
            }
            operators.push(OperatorCase {
                operator: op,
                snapshots,
                trace: search.trace().to_vec(),
            });
        }
        let mut runs = Vec::new();
        let methods = order
            .iter()
            .map(|&operator| {
                SweepMethod::Proposed(Solver::Rls {
                    operator,
                    iterations,
                })
            })
            .chain(std::iter::once(SweepMethod::Fat));
        for method in methods {
            let mut world = World::new(
                params.clone(),
                &method.guidance(options, ReplanOptions::NEVER),
                seed,
            )?;
            let summary = world.run();
            runs.push(MethodCase {
                method,
                summary,
                dog_trail: world.dog_trail().to_vec(),
                final_sheep: world.sheep().to_vec(),
                plan: world.plan().cloned(),
            });
        }
        Ok(Self {
            params,
            seed,
            raw,
            settled: flock.positions,
            initial_order,
            initial_cost,
            operators,
            runs,
        })
    }

    /// The guided run of the proposed method with `operator`.
    #[must_use]
    pub fn run_of(&self, operator: Operator) -> Option<&MethodCase> {
        self.runs.iter().find(|r| {
            matches!(r.method, SweepMethod::Proposed(Solver::Rls { operator: o, .. }) if o == operator)
        })
    }
}
