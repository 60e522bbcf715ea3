//! Time-optimal strategies for reachability objectives (`A<> q`, `A[ p U q ]`;
//! UPPAAL-TIGA's `control_t*`): the least time `T` within which the controller
//! can force the goal whatever nature does, and a strategy that does.
//!
//! The network gets one more clock `t`, never reset (the time since the start),
//! and the objective becomes `A[ (p ∧ (target ∨ t ≤ T)) U q ]`: the goal `q` is
//! still to be reached, and the `target` (the goal itself by default; for a plan,
//! every timeline in its last token) by time `T`. Winning is monotone in `T`, so the least
//! winning `T` is found by doubling from the largest constant of the network, then
//! by bisection. The strategy of that game is checked in closed loop like every
//! strategy (which proves the bound: no play of the closed loop reaches the goal
//! later than `T`), and the same strategy is checked against the bound `T-1`,
//! which it must fail (so some play of the closed loop takes `T` exactly: the bound
//! claimed is the worst play's, not a loose one). `T` is an integer: where the
//! optimum is only approached (a strict bound such as `x > 2`), `T` is the least
//! integer above it.

use super::game::{Limit, Objective, Stats};
use super::semantics::System;
use super::{Decision, Rendered, check};
use crate::diagnostic::Diagnostic;
use crate::source::Origin;
use crate::ta::{Clock, ClockAtom, Network, Prop, Query, Rel};
use std::time::Instant;

/// The largest bound tried before giving up (E0631): the zones' constant limit (E0610).
pub const MAX_BOUND: i64 = (1 << 29) - 1;

/// What a time-optimal solve ends with (one per solve: its size does not matter).
#[allow(clippy::large_enum_variant)]
pub enum TimeOutcome {
    /// The least worst-case time to the goal, with the checked strategy of the
    /// game `goal ∧ t ≤ bound` on `net` (the network with the clock `t`).
    Optimal {
        bound: i64,
        net: Network,
        query: Query,
        evidence: Rendered,
        stats: Stats,
        solves: usize,
    },
    /// The plain game was not won, or a limit stopped it: the plain decision.
    Plain(Decision),
}

/// The name of the clock added: `t` unless the network has one, then `t_1`, ...
fn fresh_clock_name(net: &Network) -> String {
    let taken = |n: &str| net.clocks.iter().any(|c| c.name == n);
    std::iter::once("t".to_string())
        .chain((1..).map(|i| format!("t_{i}")))
        .find(|n| !taken(n))
        .expect("an unused name")
}

/// `net` with the clock `t` and the objective "reach the goal, and `target` by
/// `t <= bound`" (`target` defaults to the goal): `A[ (p ∧ (target ∨ t <= bound)) U q ]`.
/// A plan's target is the start of the last token of every timeline (the end of
/// its activities): the whole plan is still executed, its makespan bounded.
pub fn with_time(
    net: &Network,
    query: &Query,
    target: Option<&Prop>,
    bound: i64,
) -> Result<(Network, Query), Diagnostic> {
    let mut out = net.clone();
    let clock = out.clocks.len();
    out.clocks.push(Clock {
        name: fresh_clock_name(net),
        origin: Origin::generated("the time since the start (time-optimal objective)"),
    });
    let within = Prop::Clock(ClockAtom { clock, minus: None, rel: Rel::Le, constant: bound });
    let (safe, goal) = match query {
        Query::Reach { goal } => (Prop::True, goal),
        Query::Until { safe, goal } => (safe.clone(), goal),
        _ => return Err(not_reachability()),
    };
    let target = target.unwrap_or(goal).clone();
    let safe = Prop::And(vec![safe, Prop::Or(vec![target, within])]);
    let q = Query::Until { safe, goal: goal.clone() };
    out.queries = vec![q.clone()];
    Ok((out, q))
}

/// E0630: the objective is not a reachability one.
pub fn not_reachability() -> Diagnostic {
    Diagnostic::error(
        "E0630",
        "`--objective time` needs a reachability objective (`control: A<> q` or `control: A[ p U q ]`)",
    )
    .help("safety objectives (`A[] p`, `A[ p W q ]`) have no time to minimise")
}

/// The solves of one time-optimal run share its `--timeout` (`opts.timeout`, the
/// run's total): each game gets what the games before it left (the bisection solves up
/// to about sixty), and a time limit is reported for the whole run.
struct Run {
    started: Instant,
}

impl Run {
    fn decide(
        &self,
        net: &Network,
        query: &Query,
        opts: &mut super::Options,
        evidence: bool,
    ) -> Result<Decision, Diagnostic> {
        let mut left = super::game::remaining(opts, self.started);
        Ok(match super::decide(net, query, &mut left, evidence)? {
            Decision::Unknown { limit, stats } => {
                Decision::Unknown { limit: self.of_run(limit), stats }
            }
            d => d,
        })
    }

    /// A limit reached by one of the run's games, as the run's: a timeout counts the
    /// run's time.
    fn of_run(&self, limit: Limit) -> Limit {
        match limit {
            Limit::Timeout(_) => Limit::Timeout(self.started.elapsed()),
            l => l,
        }
    }
}

/// Solves `query` on `net` for the least worst-case time to `target` (the goal
/// when `None`), the goal still being reached; `opts`' limits bound the whole run
/// (a limit reached is the plain decision `Unknown` of the game it stopped).
pub fn time_optimal(
    net: &Network,
    query: &Query,
    target: Option<&Prop>,
    opts: &mut super::Options,
) -> Result<TimeOutcome, Diagnostic> {
    if !matches!(query, Query::Reach { .. } | Query::Until { .. }) {
        return Err(not_reachability());
    }
    let run = Run { started: Instant::now() };
    let plain = run.decide(net, query, opts, false)?;
    if !matches!(plain, Decision::Decided { verdict: super::Verdict::Controllable, .. }) {
        return Ok(TimeOutcome::Plain(plain));
    }
    let mut solves = 1;
    // Ok(won) when the game of `bound` was decided, Err(the undecided game) at a limit.
    let mut wins =
        |bound: i64, opts: &mut super::Options| -> Result<Result<bool, Decision>, Diagnostic> {
            solves += 1;
            let (n, q) = with_time(net, query, target, bound)?;
            Ok(match run.decide(&n, &q, opts, false)? {
                Decision::Decided { verdict, .. } => Ok(verdict == super::Verdict::Controllable),
                unknown => Err(unknown),
            })
        };
    let mut hi = largest_constant(net).max(1);
    let mut lo = -1;
    loop {
        match wins(hi, opts)? {
            Err(unknown) => return Ok(TimeOutcome::Plain(unknown)),
            Ok(true) => break,
            Ok(false) if hi >= MAX_BOUND => {
                return Err(Diagnostic::error(
                    "E0631",
                    format!("the controller wins, but not within {MAX_BOUND} time units"),
                )
                .help("the worst-case time to the goal is unbounded or beyond the zones' range"));
            }
            Ok(false) => (lo, hi) = (hi, (hi * 2).min(MAX_BOUND)),
        }
    }
    while hi - lo > 1 {
        let mid = lo + (hi - lo) / 2;
        match wins(mid, opts)? {
            Err(unknown) => return Ok(TimeOutcome::Plain(unknown)),
            Ok(true) => hi = mid,
            Ok(false) => lo = mid,
        }
    }
    let (n, q) = with_time(net, query, target, hi)?;
    let (evidence, stats) = match run.decide(&n, &q, opts, true)? {
        Decision::Decided {
            verdict: super::Verdict::Controllable,
            evidence: Some(evidence),
            stats,
        } => (evidence, stats),
        Decision::Decided { .. } => {
            return Err(Diagnostic::error(
                "E0632",
                format!(
                    "internal error: the game of the time-optimal bound {hi}, won before, gave no controller's strategy"
                ),
            )
            .help("this is a bug of tgac's solver; please report it with the network"));
        }
        unknown => return Ok(TimeOutcome::Plain(unknown)),
    };
    let budget = check::Budget::left(opts, run.started.elapsed());
    if let Some(limit) = check_tight(&n, query, target, hi, &evidence.strategy, budget)? {
        return Ok(TimeOutcome::Plain(Decision::Unknown { limit: run.of_run(limit), stats }));
    }
    Ok(TimeOutcome::Optimal { bound: hi, net: n, query: q, evidence, stats, solves: solves + 1 })
}

/// The strategy of bound `bound` (on `n`, the network with the clock of [`with_time`])
/// must fail the goal within `bound - 1`: some play
/// of its closed loop takes `bound` (else the claimed optimum is loose: E0632).
/// `Some(limit)` when the check stopped at a limit of `budget`.
pub fn check_tight(
    n: &Network,
    query: &Query,
    target: Option<&Prop>,
    bound: i64,
    strat: &super::strategy::Strategy,
    budget: check::Budget,
) -> Result<Option<Limit>, Diagnostic> {
    if bound == 0 {
        return Ok(None);
    }
    let (_, tighter) = with_time(&strip_clock(n), query, target, bound - 1)?;
    let obj = Objective::of(&tighter);
    let sys = System::new(n, &[&obj.goal, &obj.bad])?;
    let wins = match check::closed_loop_wins(&sys, &obj, strat, budget) {
        Ok(wins) => wins,
        Err(check::Stopped::Limit(limit)) => return Ok(Some(limit)),
        Err(check::Stopped::Error(d)) => return Err(d),
    };
    if wins {
        return Err(Diagnostic::error(
            "E0632",
            format!(
                "internal error: the time-optimal strategy claimed {bound} but every play of its closed loop reaches the goal by {}",
                bound - 1
            ),
        )
        .help("this is a bug of tgac's solver; please report it with the network"));
    }
    Ok(None)
}

/// `n` without its last clock (the one [`with_time`] added), so that adding it
/// again gives the same index.
fn strip_clock(n: &Network) -> Network {
    let mut out = n.clone();
    out.clocks.pop();
    out
}

/// The largest constant of invariants and clock guards (the horizon of a plan).
fn largest_constant(net: &Network) -> i64 {
    let inv = net.automata.iter().flat_map(|a| a.locations.iter()).flat_map(|l| l.invariant.iter());
    let guards =
        net.automata.iter().flat_map(|a| a.edges.iter()).flat_map(|e| e.guard.clocks.iter());
    inv.map(|u| u.bound.abs()).chain(guards.map(|g| g.constant.abs())).max().unwrap_or(0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ta::builder::NetBuilder;
    use std::time::Duration;

    /// `l0 -> goal` once `x >= 2`, and a counter `v` that `l0` may count to 50 first
    /// (enough states for the solver to look at its limits).
    fn wait_two() -> (Network, Query) {
        use crate::ta::builder::var_op;
        use crate::ta::{BinOp, Expr};
        let mut b = NetBuilder::new("wait");
        let x = b.clock("x");
        let v = b.int("v", 0, 50, 0);
        let a = b.automaton("A");
        let l0 = b.loc(a, "l0");
        let goal = b.loc(a, "goal");
        b.edge(a, l0, goal).when(x, Rel::Ge, 2);
        let incr = Expr::Bin(BinOp::Add, Box::new(Expr::Var(v)), Box::new(Expr::Int(1)));
        b.edge(a, l0, l0).data(var_op(v, BinOp::Lt, 50)).set(v, incr);
        (b.build(), Query::Reach { goal: Prop::At(a, goal) })
    }

    /// The games of a time-optimal run share its time limit: once the run has spent it,
    /// the next game stops at once (before, each of the sixty games could take the whole
    /// limit again), the limit reported is the run's, and `opts` keeps the user's limit.
    #[test]
    fn the_games_of_a_run_share_its_time_limit() {
        let (net, q) = wait_two();
        let total = Duration::from_millis(50);
        let fresh = Run { started: Instant::now() };
        let decided = fresh.decide(&net, &q, &mut Default::default(), false).unwrap();
        assert!(matches!(decided, Decision::Decided { .. }));
        let mut opts = super::super::Options { timeout: Some(total), ..Default::default() };
        let started = Instant::now().checked_sub(total).expect("the machine has run 50 ms");
        let spent = Run { started };
        match spent.decide(&net, &q, &mut opts, false).unwrap() {
            Decision::Unknown { limit: Limit::Timeout(t), .. } => assert!(t >= total, "{t:?}"),
            _ => panic!("the run's time is spent: no verdict expected"),
        }
        assert_eq!(opts.timeout, Some(total));
    }
}
