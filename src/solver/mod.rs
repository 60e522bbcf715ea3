//! The timed game solver: zones and federations ([`zone`]), the symbolic semantics
//! of a network ([`semantics`]), the game algorithms, on the fly and backward
//! ([`game`], with the successors-first orders of [`order`]), the controller's
//! strategies and nature's counter-plays ([`strategy`]), the closed-loop check of
//! every strategy ([`check`]) and their printing ([`print`]).
//!
//! The entry point for other stages is [`decide`]: a network and one of its
//! queries in, a verdict (with the checked strategy or the counter-play) out.

mod arith;
pub mod check;
pub mod game;
pub mod optimal;
pub mod order;
pub mod print;
pub mod readable;
pub mod run;
pub mod semantics;
pub mod strategy;
pub mod zone;

use crate::diagnostic::{CodeInfo, Diagnostic};
use crate::ta::{Network, Query};
pub use game::{Limit, Options, Stats, Verdict};

/// A strategy rendered in the forms its caller shows or writes ([`Forms`]); a form
/// not asked for is empty (`text` and `explained` `""`, `json` `null`).
#[derive(Clone, Debug)]
pub struct Rendered {
    /// `controller` (winning strategy) or `nature` (counter-play).
    pub player: strategy::Player,
    pub rules: usize,
    /// UPPAAL-TIGA's text form.
    pub text: String,
    pub json: serde_json::Value,
    /// Explained through the origins of locations and edges.
    pub explained: String,
    /// The strategy itself (for the executive, `exec`).
    pub strategy: strategy::Strategy,
}

/// Which forms of the evidence [`decide_forms`] renders. Each is a pass over the
/// whole strategy, and a large counter-play's JSON tree can outweigh the solve: a
/// caller asks only for what it shows or writes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Forms {
    /// UPPAAL-TIGA's text form (`-w0`, a strategy file not named `.json`).
    pub text: bool,
    /// JSON (`--strategy FILE.json`).
    pub json: bool,
    /// Explained on the origins (`--explain`, `-t0`, the Gantt chart's counter-play).
    pub explained: bool,
}

impl Forms {
    /// Every form.
    pub const ALL: Forms = Forms { text: true, json: true, explained: true };
}

/// What a solve ends with.
#[derive(Clone, Debug)]
pub enum Decision {
    Decided { verdict: Verdict, stats: Stats, evidence: Option<Rendered> },
    Unknown { limit: Limit, stats: Stats },
}

impl Decision {
    /// The statistics of the solve, decided or not.
    pub fn stats_mut(&mut self) -> &mut Stats {
        match self {
            Decision::Decided { stats, .. } | Decision::Unknown { stats, .. } => stats,
        }
    }
}

/// Solves `query` on `net`. With `evidence`, also extracts the controller's
/// strategy (checked on the closed loop first: a failure is E0606) or nature's
/// counter-play, rendered in every form.
pub fn decide(
    net: &Network,
    query: &Query,
    opts: &mut Options,
    evidence: bool,
) -> Result<Decision, Diagnostic> {
    decide_forms(net, query, opts, evidence.then_some(Forms::ALL))
}

/// [`decide`] with the evidence rendered in `forms` only (`None`: no evidence).
pub fn decide_forms(
    net: &Network,
    query: &Query,
    opts: &mut Options,
    forms: Option<Forms>,
) -> Result<Decision, Diagnostic> {
    let start = std::time::Instant::now();
    let solved = match game::solve(net, query, opts)? {
        game::Outcome::Unknown { limit, stats } => return Ok(Decision::Unknown { limit, stats }),
        game::Outcome::Decided(s) => s,
    };
    let mut stats = solved.stats.clone();
    let evidence = if let Some(forms) = forms {
        let strat = match solved.verdict {
            Verdict::Controllable => {
                let s = strategy::controller_strategy(&solved.game);
                let spent = std::time::Duration::from_secs_f64(solved.stats.seconds);
                match check::check_strategy(&solved.game, &s, check::Budget::left(opts, spent)) {
                    Ok(()) => {}
                    // The strategy is written only once checked: within the limits, or not at all.
                    Err(check::Stopped::Limit(limit)) => {
                        return Ok(Decision::Unknown { limit, stats });
                    }
                    Err(check::Stopped::Error(d)) => return Err(d),
                }
                s
            }
            Verdict::NotControllable => strategy::nature_strategy(&solved.game),
        };
        Some(render(&solved.game.sys, strat, forms))
    } else {
        None
    };
    // Everything this call did: the solve, and the evidence's extraction, check and
    // rendering.
    stats.seconds = start.elapsed().as_secs_f64();
    Ok(Decision::Decided { verdict: solved.verdict, stats, evidence })
}

/// `strat` in `forms` (the zones' texts computed once for all of them).
pub fn render(sys: &semantics::System, strat: strategy::Strategy, forms: Forms) -> Rendered {
    let texts = if forms == Forms::default() { Vec::new() } else { print::zone_texts(sys, &strat) };
    let text = if forms.text { print::tiga_text_with(sys, &strat, &texts) } else { String::new() };
    let json =
        if forms.json { print::json_with(sys, &strat, &texts) } else { serde_json::Value::Null };
    let explained =
        if forms.explained { print::explained_with(sys, &strat, &texts) } else { String::new() };
    Rendered {
        player: strat.player,
        rules: strat.rule_count(),
        text,
        json,
        explained,
        strategy: strat,
    }
}

/// The coded message of a solve stopped by `limit`, with the partial statistics.
pub fn limit_diagnostic(limit: &Limit, stats: &Stats) -> Diagnostic {
    Diagnostic::error(limit.code(), format!("no verdict: {limit}"))
        .note(format!(
            "explored so far: {} symbolic states ({} discrete), {} waiting, {} zones, {:.3} s",
            stats.states, stats.discrete_states, stats.waiting, stats.zones, stats.seconds
        ))
        .help("raise the limit (`--max-states`, `--timeout`, `--max-memory`) to get a verdict")
}

/// Codes of the solver.
pub const CODES: &[CodeInfo] = &[
    CodeInfo {
        code: "E0601",
        title: "run-time error: a variable is assigned a value outside its range",
        explanation: "While exploring the network, an edge's update assigned a bounded integer \
a value outside its declared range `int[min,max]` (or a boolean a value other than 0 and 1). As in \
UPPAAL, this is an error of the model, not a move that is silently disabled: the solve stops. \
Widen the range or guard the edge so that the update cannot overflow.",
    },
    CodeInfo {
        code: "E0602",
        title: "run-time error in an expression (division by zero, overflow)",
        explanation: "A data guard, an update or the query divided by zero or overflowed 64-bit \
arithmetic in a reachable state. The solve stops; fix the expression or guard it.",
    },
    CodeInfo {
        code: "E0615",
        title: "run-time error: an array index out of bounds in a function",
        explanation: "A function of an UPPAAL model that tgac runs on the state when an edge is \
taken (one that loops over the state, or recurses) indexed an array outside its bounds. As in \
UPPAAL, this is an error of the model: the solve stops, and the message names the function and the \
index. Guard the index (`if (i < N) ...`) or give it a type within the array's bounds.",
    },
    CodeInfo {
        code: "E0616",
        title: "run-time error: a function ran too deep or too long",
        explanation: "A function that tgac runs on the state when an edge is taken called \
functions more than 100 deep (recursion that does not end soon enough), or ran more than 1,000,000 \
steps (loop iterations and calls) in one edge: a loop that does not end, as UPPAAL would hang on \
it. The solve stops with this message rather than overflowing the stack or running for ever.",
    },
    CodeInfo {
        code: "E0603",
        title: "the initial state violates an invariant",
        explanation: "With every clock at 0, the invariant of some initial location does not \
hold, so the network has no initial state and no game can be played.",
    },
    CodeInfo {
        code: "E0604",
        title: "clock guard on a broadcast receiver or an urgent channel",
        explanation: "An edge receiving on a broadcast channel, or synchronising on an urgent \
channel, has a clock guard. As in UPPAAL, receivers of broadcast channels may only have data \
guards (whether a receiver takes part must not depend on clocks), and so may edges of urgent \
channels (whether time may pass must not depend on clocks). Move the clock condition elsewhere \
or use a plain binary channel.",
    },
    CodeInfo {
        code: "E0605",
        title: "no such query",
        explanation: "`tgac solve --query N` names a query that the network does not have, or \
the network has no query at all. Queries are numbered from 1 in the order of the network file.",
    },
    CodeInfo {
        code: "E0606",
        title: "internal error: a strategy failed its closed-loop check",
        explanation: "Before a controller is written, tgac explores the closed loop of the \
strategy and the network and decides the objective on it again. This check failed, so the \
strategy was not written: this is a bug of tgac's solver (the verdict may be wrong as well). \
Please report it with the network (`tgac build --emit json`). The exit status is 3.",
    },
    CodeInfo {
        code: "E0607",
        title: "malformed network",
        explanation: "The network refers to a clock, location, variable or channel that it does \
not declare, or resets a clock to a negative value. Networks written by `tgac build` are always \
well-formed; this comes from a hand-written or edited JSON file.",
    },
    CodeInfo {
        code: "E0609",
        title: "unsupported solve input",
        explanation: "`tgac solve` takes one network file (`NET.json`), a domain and a plan \
(`DOMAIN.ddl PLAN`), or a plan alone (`PLAN`, either encoding). The files given are none of these.",
    },
    CodeInfo {
        code: "E0610",
        title: "clock constant too large",
        explanation: "Zones store each bound as a 32-bit number, so the solver accepts clock \
constants (in invariants, guards, resets and queries) up to 536,870,911 in absolute value. A \
larger one (for instance a plan whose horizon is near the 64-bit limit) is refused instead of \
being truncated. Use a coarser time unit or a shorter horizon.",
    },
    CodeInfo {
        code: "E0611",
        title: "the backward algorithm needs an acyclic discrete graph",
        explanation: "`tgac solve --algorithm backward` evaluates every discrete state once, after \
all of its successors, which is exact only when no discrete state can come back (networks lowered \
from plans never come back: every move ends a token or breaks a requirement). This network has a \
cycle of discrete states through the one named. Use `--algorithm on-the-fly`, or `auto`, which \
picks the backward algorithm only for acyclic graphs.",
    },
    CodeInfo {
        code: "E0612",
        title: "state limit reached",
        explanation: "The solve explored as many symbolic states as `--max-states N` allows \
without deciding the game, and stopped: no verdict (`unknown`, exit status 3). The statistics of \
the partial exploration are printed. Raise the limit, or omit it. The same code ends `tgac simulate`'s \
solve, and `tgac plan` when its search made N partial plans (`--max-states`, `--max-nodes`).",
    },
    CodeInfo {
        code: "E0613",
        title: "time limit reached",
        explanation: "The solve ran for the `--timeout SECONDS` given without deciding the game, \
and stopped: no verdict (`unknown`, exit status 3), with the statistics of the partial \
exploration. Raise the limit, or omit it. `tgac plan` and `tgac simulate` stop with it too.",
    },
    CodeInfo {
        code: "E0614",
        title: "memory limit reached",
        explanation: "The resident memory of the process (read from /proc/self/status) went over \
`--max-memory MIB` (by default half of the machine's memory, at most 90% of what is available at \
start), so the solve stopped before the machine ran out: no verdict (`unknown`, exit status 3), \
with the statistics of the partial exploration. Raise the limit, or solve a smaller plan. \
`tgac plan` and `tgac simulate` stop with it too.",
    },
    CodeInfo {
        code: "E0617",
        title: "solve cancelled",
        explanation: "The solve was stopped by its caller before it decided the game: no verdict. \
The command line never cancels a solve; `tgac lsp` does when the editor cancels a `tgac.solve` \
request (`$/cancelRequest`) or changes the plan while it is solved. Ask for the solve again.",
    },
    CodeInfo {
        code: "E0630",
        title: "the time objective needs a reachability objective",
        explanation: "`tgac solve --objective time` minimises the worst-case time to reach the goal \
(UPPAAL-TIGA's `control_t*`), which exists only for reachability objectives: `control: A<> q` and \
`control: A[ p U q ]`. Safety objectives (`A[] p`, `A[ p W q ]`) are won by staying safe forever; \
they have no time to minimise. Solve them without `--objective time`.",
    },
    CodeInfo {
        code: "E0631",
        title: "no bound on the time to the goal",
        explanation: "The controller wins the reachability game, but no strategy guarantees the goal \
within 536,870,911 time units (the largest constant zones hold): the worst-case time is unbounded or \
beyond that range. This happens when a loop lets plays last as long as nature likes while the \
controller still wins in the end.",
    },
    CodeInfo {
        code: "E0632",
        title: "internal error: the time-optimal bound is not the worst play's",
        explanation: "The time-optimal strategy of bound T is checked twice in closed loop: every \
play reaches the goal by T, and not every play reaches it by T-1 (so the bound claimed is what the \
worst play takes). The second check failed: the bisection stopped above the optimum, a bug of \
tgac's solver. The exit status is 3.",
    },
];
