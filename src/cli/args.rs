//! Argument types that several commands share (output format, algorithm, objective,
//! strategy form, plan syntax). Imports no command, so that commands import down only.

use crate::solver;

#[derive(Copy, Clone, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum AlgorithmArg {
    /// `backward` when the discrete graph is acyclic (lowered plans are), else `on-the-fly`
    Auto,
    /// Forward exploration of zones with backward propagation (Cassez et al. 2005)
    OnTheFly,
    /// One exact evaluation per discrete state, successors first (acyclic graphs only)
    Backward,
    /// The exact STNU path (Morris 2014 and a dispatcher); fails with the reason when
    /// the plan is not an STNU
    Stnu,
    /// Zones even when the plan is an STNU (`auto` among the zone algorithms)
    Zones,
}

impl AlgorithmArg {
    pub fn algorithm(self) -> solver::game::Algorithm {
        use solver::game::Algorithm;
        match self {
            AlgorithmArg::Auto | AlgorithmArg::Zones | AlgorithmArg::Stnu => Algorithm::Auto,
            AlgorithmArg::OnTheFly => Algorithm::OnTheFly,
            AlgorithmArg::Backward => Algorithm::Backward,
        }
    }
}

#[derive(Copy, Clone, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum StrategyFormat {
    /// UPPAAL-TIGA's strategy text (the zone solver's)
    Tiga,
    /// The STNU dispatcher's text (the STNU path's)
    Dispatcher,
    /// JSON (either path)
    Json,
}

#[derive(Copy, Clone, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum ObjectiveArg {
    /// Any winning strategy
    Control,
    /// A strategy that minimises the worst-case time to the goal
    Time,
}

#[derive(Copy, Clone, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    Human,
    Json,
}

#[derive(Copy, Clone, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Syntax {
    /// PLATINUm's plan text (`horizon = N plan { ... }`).
    Platinum,
    /// tgac's PLAN unit (`PLAN name (DOMAIN d) { ... }`).
    Tgac,
}

/// `tgac execute --clock`: whose clock times the run.
#[derive(
    Copy, Clone, Debug, PartialEq, Eq, clap::ValueEnum, serde::Serialize, schemars::JsonSchema,
)]
#[serde(rename_all = "lowercase")]
pub enum ClockArg {
    /// tgac's clock: observations are timed when they arrive
    Wall,
    /// The system's: `{"now": T}` ticks, and every observation's `at`
    External,
}
