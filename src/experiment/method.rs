//! The methods of a sweep ([`SweepMethod`]): FAT, the proposed method with a route solver, the re-planning
//! method with one, and Strömbom's dog, under one list of names for the CLI's `--methods`, the runs CSV's `method` column and the
//! figures.

use crate::choice::{self, impl_choice, Choice};
use crate::guidance::{Method, MethodKind, ProposedOptions, ReplanOptions, StrombomOptions};
use crate::route::{Operator, Solver, DEFAULT_RESTARTS, MAX_EXACT_N};

/// One method of a sweep: FAT, the proposed method with a route solver, or the re-planning method with one.
///
/// Named ([`Choice`]) `fat` (the name of [`MethodKind::Fat`]), by its solver's name ([`Solver`]'s [`Choice`]
/// names) for the proposed method, and `replan-` + the solver's name for the re-planning method (its triggers
/// are the configuration's, [`Config::replan`](super::grid::Config::replan)): one list of names for the CLI's `--methods`, the runs CSV's
/// `method` column and the figures. [`Choice::ALL`] is the canonical order of files, tables and panels.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum SweepMethod {
    /// Farthest Agent Targeting.
    Fat,
    /// The proposed method with this route solver.
    Proposed(Solver),
    /// The re-planning method ([`Method::Replan`]) with this route solver.
    Replan(Solver),
    /// Strömbom's collect-and-drive dog ([`Method::Strombom`]) with its default parameters.
    Strombom,
}

impl Choice for SweepMethod {
    const FIELD: &'static str = "method";
    /// FAT, the paper's operators in the order of its figures (Reverse, Exchange, Jump), then the stronger
    /// solvers (`two-opt`, `exact`), then the re-planning method with each of them in the same order; each
    /// solver with its default budget; last Strömbom's dog (`strombom`, added last so that the order, and so the
    /// bytes, of every earlier runs file stay as they were).
    const ALL: &'static [Self] = &[
        SweepMethod::Fat,
        SweepMethod::Proposed(Solver::paper(Operator::Reverse)),
        SweepMethod::Proposed(Solver::paper(Operator::Exchange)),
        SweepMethod::Proposed(Solver::paper(Operator::Jump)),
        SweepMethod::Proposed(Solver::TwoOpt {
            restarts: DEFAULT_RESTARTS,
        }),
        SweepMethod::Proposed(Solver::Exact),
        SweepMethod::Replan(Solver::paper(Operator::Reverse)),
        SweepMethod::Replan(Solver::paper(Operator::Exchange)),
        SweepMethod::Replan(Solver::paper(Operator::Jump)),
        SweepMethod::Replan(Solver::TwoOpt {
            restarts: DEFAULT_RESTARTS,
        }),
        SweepMethod::Replan(Solver::Exact),
        SweepMethod::Strombom,
    ];

    fn name(self) -> &'static str {
        match self {
            SweepMethod::Fat => MethodKind::Fat.name(),
            SweepMethod::Strombom => MethodKind::Strombom.name(),
            SweepMethod::Proposed(solver) => solver.name(),
            SweepMethod::Replan(solver) => match solver {
                Solver::Rls { operator, .. } => match operator {
                    Operator::Exchange => "replan-exchange",
                    Operator::Jump => "replan-jump",
                    Operator::Reverse => "replan-reverse",
                },
                Solver::Exact => "replan-exact",
                Solver::TwoOpt { .. } => "replan-two-opt",
            },
        }
    }

    /// The position of the named method in [`Choice::ALL`] (the budget does not count).
    fn index(self) -> usize {
        Self::ALL
            .iter()
            .position(|m| m.name() == self.name())
            .expect("ALL names every method")
    }
}

impl_choice!(SweepMethod);

impl SweepMethod {
    /// The method named `name` (see [`Choice::ALL`]), RLS with `iterations` iterations.
    ///
    /// # Errors
    /// [`crate::Error::OutOfRange`] naming `method` for an unknown name, or `iterations` beyond
    /// [`crate::route::MAX_ITERATIONS`].
    pub fn parse_with_iterations(name: &str, iterations: u32) -> crate::Result<Self> {
        let method = choice::parse::<Self>(name)?.with_iterations(iterations);
        if let Some(solver) = method.solver() {
            solver.validate()?;
        }
        Ok(method)
    }

    /// The same method with `iterations` RLS iterations (methods other than RLS are unchanged).
    #[must_use]
    pub const fn with_iterations(self, iterations: u32) -> Self {
        match self {
            SweepMethod::Proposed(solver) => {
                SweepMethod::Proposed(solver.with_iterations(iterations))
            }
            SweepMethod::Replan(solver) => SweepMethod::Replan(solver.with_iterations(iterations)),
            SweepMethod::Fat => SweepMethod::Fat,
            SweepMethod::Strombom => SweepMethod::Strombom,
        }
    }

    /// The route solver (proposed and re-planning methods).
    #[must_use]
    pub const fn solver(self) -> Option<Solver> {
        match self {
            SweepMethod::Fat | SweepMethod::Strombom => None,
            SweepMethod::Proposed(solver) | SweepMethod::Replan(solver) => Some(solver),
        }
    }

    /// Whether this is a re-planning method.
    #[must_use]
    pub const fn replans(self) -> bool {
        matches!(self, SweepMethod::Replan(_))
    }

    /// The proposed method a re-planning method is compared with (the same solver, planning once).
    #[must_use]
    pub const fn baseline(self) -> Option<SweepMethod> {
        match self {
            SweepMethod::Replan(solver) => Some(SweepMethod::Proposed(solver)),
            SweepMethod::Fat | SweepMethod::Proposed(_) | SweepMethod::Strombom => None,
        }
    }

    /// The guidance method of a run: FAT, the proposed method with this solver and `options`, the
    /// re-planning method with this solver, `options` and `replan`, or Strömbom's dog with its defaults.
    #[must_use]
    pub fn guidance(self, options: ProposedOptions, replan: ReplanOptions) -> Method {
        match self {
            SweepMethod::Fat => Method::Fat,
            SweepMethod::Strombom => Method::Strombom {
                options: StrombomOptions::default(),
            },
            SweepMethod::Proposed(solver) => Method::Proposed { solver, options },
            SweepMethod::Replan(solver) => Method::Replan {
                solver,
                options,
                replan,
            },
        }
    }

    /// Whether the method can run on a flock of `n` sheep (Held–Karp is limited to [`MAX_EXACT_N`]).
    #[must_use]
    pub fn supports(&self, n: usize) -> bool {
        !(self.solver() == Some(Solver::Exact) && n > MAX_EXACT_N)
    }

    /// The method's label in figures and tables: `FAT`, `proposed (Reverse)`, …, `proposed (2-opt)`,
    /// `proposed (exact)`, `re-planning (Reverse)`, …, `Strömbom`.
    #[must_use]
    pub fn label(&self) -> String {
        let (kind, solver) = match *self {
            SweepMethod::Fat => return "FAT".to_string(),
            SweepMethod::Strombom => return "Strömbom".to_string(),
            SweepMethod::Proposed(solver) => ("proposed", solver),
            SweepMethod::Replan(solver) => ("re-planning", solver),
        };
        let solver = match solver {
            Solver::Rls { operator, .. } => match operator {
                crate::route::Operator::Reverse => "Reverse",
                crate::route::Operator::Exchange => "Exchange",
                crate::route::Operator::Jump => "Jump",
            },
            Solver::TwoOpt { .. } => "2-opt",
            Solver::Exact => "exact",
        };
        format!("{kind} ({solver})")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::grid::Config;

    #[test]
    fn sweep_methods_have_one_name_each_and_reuse_the_solvers() {
        crate::choice::assert_round_trip::<SweepMethod>();
        assert_eq!(SweepMethod::ALL.len(), 2 * Solver::ALL.len() + 2);
        assert_eq!(
            SweepMethod::parse_with_iterations("strombom", 300).unwrap(),
            SweepMethod::Strombom
        );
        assert_eq!(
            SweepMethod::Strombom
                .guidance(ProposedOptions::default(), ReplanOptions::NEVER)
                .kind(),
            MethodKind::Strombom
        );
        for solver in Solver::ALL {
            let m = SweepMethod::Proposed(*solver);
            assert!(SweepMethod::ALL.contains(&m), "{solver}");
            assert_eq!(m.name(), solver.name());
            let r = SweepMethod::Replan(*solver);
            assert!(SweepMethod::ALL.contains(&r), "{solver}");
            assert_eq!(r.name(), format!("replan-{}", solver.name()));
            assert_eq!(r.baseline(), Some(m));
            assert_eq!(r.solver(), Some(*solver));
            assert!(r.replans() && !m.replans());
        }
        assert_eq!(
            SweepMethod::parse_with_iterations("replan-jump", 300).unwrap(),
            SweepMethod::Replan(Solver::Rls {
                operator: Operator::Jump,
                iterations: 300
            })
        );
        assert!(!SweepMethod::Replan(Solver::Exact).supports(MAX_EXACT_N + 1));
        let c = Config {
            replan: ReplanOptions::recommended(),
            ..Config::default()
        };
        let m = c.method(&SweepMethod::Replan(Solver::Exact));
        assert_eq!(m.replan(), Some(ReplanOptions::recommended()));
        assert_eq!(
            c.method(&SweepMethod::Proposed(Solver::Exact)).replan(),
            None
        );
        let m = SweepMethod::parse_with_iterations("jump", 300).unwrap();
        assert_eq!(
            m,
            SweepMethod::Proposed(Solver::Rls {
                operator: Operator::Jump,
                iterations: 300
            })
        );
        assert_eq!(m.index(), 3);
        assert_eq!(
            SweepMethod::parse_with_iterations("exact", 300).unwrap(),
            SweepMethod::Proposed(Solver::Exact)
        );
        let e = SweepMethod::parse_with_iterations("greedy", 10).unwrap_err();
        assert_eq!(e.field(), Some("method"));
        let e = SweepMethod::parse_with_iterations("reverse", u32::MAX).unwrap_err();
        assert_eq!(e.field(), Some("iterations"));
    }
}
