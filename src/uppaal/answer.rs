//! Answering a query of a read model: the game of its players
//! ([`game_network`]), and for `control_t*(u, g)` the time-optimal solver
//! (`solver::optimal`): satisfied when the least worst-case time to the goal is at
//! most `u` (or, without `u`, when the goal can be forced at all).

use super::elab::LoadedQuery;
use crate::diagnostic::Diagnostic;
use crate::solver::optimal::{self, TimeOutcome};
use crate::solver::{self, Decision, Verdict};
use crate::ta::Network;

/// A query's decision and, for `control_t*`, its time.
pub struct Answer {
    pub decision: Decision,
    pub time: Option<TimeAnswer>,
}

pub struct TimeAnswer {
    /// The least worst-case time to the goal.
    pub optimum: i64,
    /// `u` of `control_t*(u, g)`.
    pub limit: Option<i64>,
    /// The number of games solved for it.
    pub solves: usize,
}

impl TimeAnswer {
    /// The line printed under the verdict.
    pub fn line(&self) -> String {
        let within = match self.limit {
            Some(u) if self.optimum > u => format!(", beyond the limit {u}"),
            Some(u) => format!(", within the limit {u}"),
            None => String::new(),
        };
        format!(
            "    least worst-case time to the goal: {}{within} ({} games solved)",
            self.optimum, self.solves
        )
    }
}

/// Decides query `n` (1-based) of the read model: one `... under S` by checking the
/// strategy of `S` on every run it allows ([`answer_under`]), the others as
/// [`answer`] does.
pub fn answer_in(
    model: &super::elab::Elaborated,
    n: usize,
    opts: &mut solver::Options,
    evidence: bool,
) -> Result<Answer, Diagnostic> {
    answer_in_forms(model, n, opts, evidence.then_some(solver::Forms::ALL))
}

/// [`answer_in`] with the evidence rendered in `forms` only (`None`: no evidence).
pub fn answer_in_forms(
    model: &super::elab::Elaborated,
    n: usize,
    opts: &mut solver::Options,
    forms: Option<solver::Forms>,
) -> Result<Answer, Diagnostic> {
    let q = &model.queries[n - 1];
    match q.under {
        Some(s) if q.refused.is_none() => answer_under(&model.net, q, &model.queries[s], opts),
        _ => answer_forms(&model.net, q, opts, forms),
    }
}

/// `A<> p under S`, `A[] p under S`, ...: the controller's strategy for `S` (the one
/// `--strategy` writes, checked in closed loop) is played against nature on `q`'s
/// objective (`solver::check::closed_loop_wins`): satisfied when every run it allows
/// meets the objective. When `S` is not won there is no strategy: E0828.
pub fn answer_under(
    net: &Network,
    q: &LoadedQuery,
    s: &LoadedQuery,
    opts: &mut solver::Options,
) -> Result<Answer, Diagnostic> {
    use solver::check::{self, Budget, Stopped};
    let start = std::time::Instant::now();
    let game = game_network(net, s);
    let strategy = match solver::decide(&game, &s.query, opts, true)? {
        Decision::Decided { verdict: Verdict::Controllable, evidence: Some(ev), .. } => ev.strategy,
        Decision::Decided { .. } => {
            let name = s.name.as_deref().unwrap_or_default();
            return Err(Diagnostic::error(
                "E0828",
                format!(
                    "query {} is checked under `{name}`, which the controller does not win (query {}): there is no strategy to check it under",
                    q.line, s.line
                ),
            ));
        }
        unknown @ Decision::Unknown { .. } => return Ok(Answer { decision: unknown, time: None }),
    };
    let obj = solver::game::Objective::of(&q.query);
    let sys = solver::semantics::System::new(&game, &[&obj.goal, &obj.bad])?;
    let budget = Budget::left(opts, start.elapsed());
    let mut stats = solver::Stats::default();
    let wins = match check::closed_loop_wins(&sys, &obj, &strategy, budget) {
        Ok(w) => w,
        Err(Stopped::Limit(limit)) => {
            stats.seconds = start.elapsed().as_secs_f64();
            return Ok(Answer { decision: Decision::Unknown { limit, stats }, time: None });
        }
        Err(Stopped::Error(d)) => return Err(d),
    };
    stats.seconds = start.elapsed().as_secs_f64();
    let verdict = if wins { Verdict::Controllable } else { Verdict::NotControllable };
    Ok(Answer { decision: Decision::Decided { verdict, stats, evidence: None }, time: None })
}

/// Decides query `q` of `net`: a `control_t*` query on the time-optimal solver.
/// With `evidence`, the strategy or counter-play in every form.
pub fn answer(
    net: &Network,
    q: &LoadedQuery,
    opts: &mut solver::Options,
    evidence: bool,
) -> Result<Answer, Diagnostic> {
    answer_forms(net, q, opts, evidence.then_some(solver::Forms::ALL))
}

/// [`answer`] with the evidence of a plain (not `control_t*`) query rendered in
/// `forms` only (`None`: no evidence).
pub fn answer_forms(
    net: &Network,
    q: &LoadedQuery,
    opts: &mut solver::Options,
    forms: Option<solver::Forms>,
) -> Result<Answer, Diagnostic> {
    if let Some(d) = &q.refused {
        return Err(d.clone());
    }
    let evidence = forms.is_some();
    let game = game_network(net, q);
    let Some(tq) = q.time else {
        let decision = solver::decide_forms(&game, &q.query, opts, forms)?;
        return Ok(Answer { decision, time: None });
    };
    let (bound, ev, stats, solves) = match optimal::time_optimal(&game, &q.query, None, opts)? {
        TimeOutcome::Plain(decision) => {
            // Lost (or stopped) without a time limit: the plain game's counter-play.
            let decision = match decision {
                Decision::Decided { verdict: Verdict::NotControllable, .. } if evidence => {
                    solver::decide(&game, &q.query, opts, true)?
                }
                d => d,
            };
            return Ok(Answer { decision, time: None });
        }
        TimeOutcome::Optimal { bound, evidence, stats, solves, .. } => {
            (bound, evidence, stats, solves)
        }
    };
    let time = Some(TimeAnswer { optimum: bound, limit: tq.bound, solves });
    match tq.bound {
        Some(u) if bound > u => {
            // Won, but not within `u`: nature's counter-play of the game of bound `u`.
            let (n, bounded) = optimal::with_time(&game, &q.query, None, u)?;
            let decision = match solver::decide(&n, &bounded, opts, evidence)? {
                Decision::Decided { verdict: Verdict::Controllable, .. } => {
                    return Err(Diagnostic::error(
                        "E0632",
                        format!(
                            "internal error: the optimum {bound} exceeds {u}, yet the game of bound {u} is won"
                        ),
                    ));
                }
                d => d,
            };
            Ok(Answer { decision, time })
        }
        _ => Ok(Answer {
            decision: Decision::Decided {
                verdict: Verdict::Controllable,
                stats,
                evidence: evidence.then_some(ev),
            },
            time,
        }),
    }
}

/// The network a query is played on: for the plain `E<>`/`E[]` every edge is the
/// controller's, for the plain `A<>`/`A[]` every edge is nature's.
pub fn game_network(net: &Network, q: &LoadedQuery) -> Network {
    let mut g = net.clone();
    if let Some(controller) = q.plain {
        for a in &mut g.automata {
            for e in &mut a.edges {
                e.controllable = controller;
            }
        }
    }
    g
}
