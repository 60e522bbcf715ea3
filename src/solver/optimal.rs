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

/// Solves `query` on `net` for the least worst-case time to `target` (the goal
/// when `None`), the goal still being reached.
pub fn time_optimal(
    net: &Network,
    query: &Query,
    target: Option<&Prop>,
    opts: &mut super::Options,
) -> Result<TimeOutcome, Diagnostic> {
    if !matches!(query, Query::Reach { .. } | Query::Until { .. }) {
        return Err(not_reachability());
    }
    let plain = super::decide(net, query, opts, false)?;
    if !matches!(plain, Decision::Decided { verdict: super::Verdict::Controllable, .. }) {
        return Ok(TimeOutcome::Plain(plain));
    }
    let mut solves = 1;
    let mut wins = |bound: i64, opts: &mut super::Options| -> Result<Option<bool>, Diagnostic> {
        solves += 1;
        let (n, q) = with_time(net, query, target, bound)?;
        Ok(match super::decide(&n, &q, opts, false)? {
            Decision::Decided { verdict, .. } => Some(verdict == super::Verdict::Controllable),
            Decision::Unknown { .. } => None,
        })
    };
    let unknown = |opts: &mut super::Options| -> Result<TimeOutcome, Diagnostic> {
        // Solve the plain game again to report the limit the way `decide` does.
        super::decide(net, query, opts, false).map(TimeOutcome::Plain)
    };
    let mut hi = largest_constant(net).max(1);
    let mut lo = -1;
    loop {
        match wins(hi, opts)? {
            None => return unknown(opts),
            Some(true) => break,
            Some(false) if hi >= MAX_BOUND => {
                return Err(Diagnostic::error(
                    "E0631",
                    format!("the controller wins, but not within {MAX_BOUND} time units"),
                )
                .help("the worst-case time to the goal is unbounded or beyond the zones' range"));
            }
            Some(false) => (lo, hi) = (hi, (hi * 2).min(MAX_BOUND)),
        }
    }
    while hi - lo > 1 {
        let mid = lo + (hi - lo) / 2;
        match wins(mid, opts)? {
            None => return unknown(opts),
            Some(true) => hi = mid,
            Some(false) => lo = mid,
        }
    }
    let (n, q) = with_time(net, query, target, hi)?;
    let Decision::Decided { evidence: Some(evidence), stats, .. } =
        super::decide(&n, &q, opts, true)?
    else {
        return unknown(opts);
    };
    if check_tight(
        &n,
        query,
        target,
        hi,
        &evidence.strategy,
        check::Budget::left(opts, std::time::Duration::ZERO),
    )?
    .is_some()
    {
        return unknown(opts);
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
