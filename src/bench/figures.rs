//! What a cell's run measures: how each stage ended ([`Status`]) and its figures, up to
//! the whole [`CellResult`]; the plan's [`flexibility`] and the first error of a stage.

use super::cells::Cell;
use crate::diagnostic::{Diagnostic, Severity};
use crate::exec::simulate::{self, Summary};
use crate::ir;
use serde::Serialize;
use std::time::Instant;

/// How a stage ended.
#[derive(Clone, Debug, PartialEq, Serialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case", tag = "status", content = "detail")]
pub enum Status {
    Done,
    /// A limit stopped it (`unknown (limit)` in the tables).
    Limit(String),
    /// It could not run: the reason (a code and its message).
    Failed(String),
    /// An earlier stage did not give it its input.
    Skipped,
}

/// The planning stage.
#[derive(Clone, Debug, Serialize, schemars::JsonSchema)]
pub struct PlanFigures {
    pub status: Status,
    /// `controllable`, `not controllable`, `not checked`, or why there is no plan.
    pub verdict: String,
    pub tokens: usize,
    /// Sum of the widths of the end bounds, see [`flexibility`].
    pub flexibility: i64,
    pub seconds: f64,
    pub nodes: u64,
    /// Errors `plan::check` found in the plan written (0 expected).
    pub check_errors: usize,
}

/// The network's size (the paper's Table 1).
#[derive(Clone, Debug, Default, Serialize, schemars::JsonSchema)]
pub struct ModelFigures {
    pub automata: usize,
    pub locations: usize,
    pub edges: usize,
    pub clocks: usize,
    pub xml_bytes: usize,
    pub seconds: f64,
}

/// A verdict with what it took.
#[derive(Clone, Debug, Serialize, schemars::JsonSchema)]
pub struct VerdictFigures {
    pub status: Status,
    /// `controllable` or `not controllable` (empty unless done).
    pub verdict: String,
    /// `stnu` (Morris 2014) or the zone algorithm's name.
    pub path: String,
    pub seconds: f64,
}

/// A synthesised strategy.
#[derive(Clone, Debug, Serialize, schemars::JsonSchema)]
pub struct StrategyFigures {
    pub status: Status,
    pub verdict: String,
    pub seconds: f64,
    /// Rules of the strategy as tgac writes it (UPPAAL-TIGA's counting: one per
    /// state and action).
    pub rules: usize,
    /// Bytes of its text (UPPAAL-TIGA's form).
    pub bytes: usize,
    /// Lines of its text form (one per zone and action: UPPAAL-TIGA's rules).
    pub lines: usize,
    /// Lines after the readable post-pass ([`crate::solver::readable`]).
    pub readable_lines: usize,
    /// Conditions of its "end it when ..." view (per token the controller ends).
    pub token_conditions: usize,
    /// Time-optimal only: the worst-case time to the goal.
    pub bound: Option<i64>,
}

/// Simulated runs of a controller.
#[derive(Clone, Debug, Serialize, schemars::JsonSchema)]
pub struct RunFigures {
    pub status: Status,
    pub summary: Summary,
    pub seconds: f64,
}

impl RunFigures {
    /// The figures of a simulation started at `t0`: its summary, or the code that stopped it.
    pub(super) fn of(report: Result<simulate::Report, Diagnostic>, t0: Instant) -> RunFigures {
        let seconds = t0.elapsed().as_secs_f64();
        match report {
            Ok(r) => RunFigures { status: Status::Done, summary: r.summary, seconds },
            Err(d) => RunFigures {
                status: Status::Failed(format!("{}: {}", d.code, d.message)),
                summary: Summary::default(),
                seconds,
            },
        }
    }
}

/// Everything measured on one cell.
#[derive(Clone, Debug, Serialize, schemars::JsonSchema)]
pub struct CellResult {
    pub name: String,
    pub cell: Option<Cell>,
    pub plan: PlanFigures,
    pub model: Option<ModelFigures>,
    pub dc: VerdictFigures,
    pub strategy: StrategyFigures,
    pub optimal: StrategyFigures,
    pub execution: RunFigures,
    /// The STNU dispatcher (the controller of the fastest exact path), run the same way.
    pub dispatch_execution: RunFigures,
    /// The readable form of the plain strategy, run the same way.
    pub readable_execution: RunFigures,
    pub optimal_execution: RunFigures,
    /// Wall time of the whole cell (s): every stage and what lies between them
    /// (reading the plan back, writing the XML, the readable post-pass).
    pub wall_s: f64,
}

impl CellResult {
    /// Each stage's time (s), in the order the cell runs them: plan, model (the
    /// lowering), DC check, strategy, time-optimal strategy, simulated runs (of every
    /// controller).
    pub fn stage_times(&self) -> [(&'static str, f64); 6] {
        let runs = [
            &self.execution,
            &self.dispatch_execution,
            &self.readable_execution,
            &self.optimal_execution,
        ];
        [
            ("plan", self.plan.seconds),
            ("model", self.model.as_ref().map_or(0.0, |m| m.seconds)),
            ("DC check", self.dc.seconds),
            ("strategy", self.strategy.seconds),
            ("time-optimal", self.optimal.seconds),
            ("runs", runs.iter().map(|r| r.seconds).sum()),
        ]
    }
}

/// The first error of `diags` as `CODE: message`.
pub fn first_error(diags: &[Diagnostic]) -> String {
    diags
        .iter()
        .find(|d| d.severity == Severity::Error)
        .map_or_else(|| "failed".to_string(), |d| format!("{}: {}", d.code, d.message))
}

/// The flexibility a plan leaves: the sum over the tokens of its planned (not
/// observed) timelines of the width of their end bounds, `ub - lb`, with an
/// unbounded end counted up to the horizon and the last token of each timeline
/// (which lasts to the horizon) left out.
pub fn flexibility(plan: &ir::Plan) -> i64 {
    let mut sum = 0;
    for tl in plan.timelines.iter().filter(|t| !t.external) {
        for t in tl.tokens.iter().rev().skip(1) {
            let ub = t.end.ub.unwrap_or(plan.horizon).min(plan.horizon);
            sum += (ub - t.end.lb).max(0);
        }
    }
    sum
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flexibility_sums_the_end_windows_of_planned_tokens() {
        let tok = |lb, ub| ir::Token {
            id: "t".into(),
            value: "V".into(),
            params: Vec::new(),
            end: ir::Interval::new(lb, ub),
            duration: ir::Interval::ANY_NONNEG,
            controllable: None,
            unallocated: false,
            joined: true,
            origin: Default::default(),
        };
        let tl = |external, tokens| ir::PlanTimeline {
            name: "c.t".into(),
            external,
            tokens,
            origin: Default::default(),
        };
        let plan = ir::Plan {
            name: "p".into(),
            domain: String::new(),
            horizon: 100,
            timelines: vec![
                // 10 + (100 - 50), the last token left out
                tl(false, vec![tok(0, Some(10)), tok(50, None), tok(100, Some(100))]),
                // observed: not the plan's flexibility
                tl(true, vec![tok(0, Some(90)), tok(100, Some(100))]),
            ],
            relations: Vec::new(),
            resources: Vec::new(),
            resource_relations: Vec::new(),
            origin: Default::default(),
        };
        assert_eq!(flexibility(&plan), 60);
    }
}
