//! Known-answer timed games, solved by hand. Each case is a small network, a
//! query and the expected verdict, with the reasoning in its comment. Every case is
//! solved with evidence: a controllable verdict must come with a strategy that
//! passes the closed-loop check, a lost one with a counter-play.

mod builders;

use tgac::diagnostic::Diagnostic;
use tgac::solver::game::Algorithm;
use tgac::solver::{self, Decision, Options, Verdict};
use tgac::ta::builder::{NetBuilder, var_op};
use tgac::ta::{BinOp, Expr, Network, Prop, Query, Rel};

use Verdict::{Controllable as WIN, NotControllable as LOSE};

fn at(a: usize, l: usize) -> Prop {
    Prop::At(a, l)
}
fn not(p: Prop) -> Prop {
    Prop::Not(Box::new(p))
}

/// The verdict of the on-the-fly algorithm; the backward one, where the discrete
/// graph is acyclic, must give the same (otherwise it refuses with E0611).
fn solve(net: &Network, q: &Query) -> Verdict {
    let verdict = solve_with(net, q, Algorithm::OnTheFly).expect("solves");
    match solve_with(net, q, Algorithm::Backward) {
        Ok(v) => assert_eq!(v, verdict, "backward and on-the-fly disagree"),
        Err(d) => assert_eq!(d.code, "E0611", "{}", d.message),
    }
    verdict
}

fn solve_with(net: &Network, q: &Query, algorithm: Algorithm) -> Result<Verdict, Box<Diagnostic>> {
    let mut opts = Options { algorithm, ..Options::default() };
    match solver::decide(net, q, &mut opts, true).map_err(Box::new)? {
        Decision::Decided { verdict, evidence, .. } => {
            let ev = evidence.expect("evidence requested");
            assert!(ev.text.contains("State:") || ev.rules == 0, "{}", ev.text);
            Ok(verdict)
        }
        Decision::Unknown { limit, .. } => panic!("no verdict: {limit}"),
    }
}

/// One automaton `A` with `l0` (initial), `goal` and `bad`; clock `x`.
struct One {
    b: NetBuilder,
    a: usize,
    x: usize,
    l0: usize,
    goal: usize,
    bad: usize,
}

fn one() -> One {
    let mut b = NetBuilder::new("one");
    let x = b.clock("x");
    let a = b.automaton("A");
    let l0 = b.loc(a, "l0");
    let goal = b.loc(a, "goal");
    let bad = b.loc(a, "bad");
    One { b, a, x, l0, goal, bad }
}

impl One {
    fn reach(self) -> Verdict {
        let q = Query::Reach { goal: at(self.a, self.goal) };
        solve(&self.b.build(), &q)
    }
    fn until(self) -> Verdict {
        let q = Query::Until { safe: not(at(self.a, self.bad)), goal: at(self.a, self.goal) };
        solve(&self.b.build(), &q)
    }
    fn weak(self) -> Verdict {
        let q = Query::WeakUntil { safe: not(at(self.a, self.bad)), goal: at(self.a, self.goal) };
        solve(&self.b.build(), &q)
    }
    fn safety(self) -> Verdict {
        let q = Query::Safety { safe: not(at(self.a, self.bad)) };
        solve(&self.b.build(), &q)
    }
}

/// `one()` with a location `l1` and nature forced round `l0 -> l1 -> l0` by the
/// invariants `x <= 2` (each edge resets `x`).
fn forced_cycle() -> (One, usize) {
    let mut g = one();
    let l1 = g.b.loc(g.a, "l1");
    g.b.loc_mut(g.a, g.l0).inv(g.x, 2);
    g.b.loc_mut(g.a, l1).inv(g.x, 2);
    g.b.edge(g.a, g.l0, l1).reset(g.x).nature();
    g.b.edge(g.a, l1, g.l0).reset(g.x).nature();
    (g, l1)
}

type Case = (&'static str, fn() -> Verdict, Verdict);

const CASES: &[Case] = &[
    // Cyclic discrete graphs (the backward algorithm refuses them, E0611): the
    // controller goes round l0 -> l1 -> l0 as often as it likes and leaves from l1
    // to the goal once x >= 2 there.
    (
        "cycle the controller leaves",
        || {
            let mut g = one();
            let l1 = g.b.loc(g.a, "l1");
            g.b.edge(g.a, g.l0, l1).when(g.x, Rel::Ge, 1).reset(g.x);
            g.b.edge(g.a, l1, g.l0).reset(g.x);
            g.b.edge(g.a, l1, g.goal).when(g.x, Rel::Ge, 2);
            g.reach()
        },
        WIN,
    ),
    // Nature is forced round l0 -> l1 -> l0 by the invariants x <= 2 forever; the
    // bad location is never entered: the safety game is won.
    ("forced cycle that stays safe", || forced_cycle().0.safety(), WIN),
    // The same cycle with a way out for nature from l1 into bad: lost.
    (
        "forced cycle with a way into bad",
        || {
            let (mut g, l1) = forced_cycle();
            g.b.edge(g.a, l1, g.bad).nature();
            g.safety()
        },
        LOSE,
    ),
    // The controller takes its edge at x = 2.
    (
        "unforced controllable move",
        || {
            let mut g = one();
            g.b.edge(g.a, g.l0, g.goal).when(g.x, Rel::Ge, 2);
            g.reach()
        },
        WIN,
    ),
    // The guard x >= 2 && x <= 1 is empty: the goal cannot be reached.
    (
        "empty guard",
        || {
            let mut g = one();
            g.b.edge(g.a, g.l0, g.goal).when(g.x, Rel::Ge, 2).when(g.x, Rel::Le, 1);
            g.reach()
        },
        LOSE,
    ),
    // Only nature can move, and nothing forces her: she waits forever.
    (
        "unforced nature may wait forever",
        || {
            let mut g = one();
            g.b.edge(g.a, g.l0, g.goal).nature();
            g.reach()
        },
        LOSE,
    ),
    // The invariant x <= 3 forces nature's only move, which reaches the goal.
    (
        "nature forced by an invariant",
        || {
            let mut g = one();
            g.b.loc_mut(g.a, g.l0).inv(g.x, 3);
            g.b.edge(g.a, g.l0, g.goal).nature();
            g.reach()
        },
        WIN,
    ),
    // Forced, but nature may choose the bad sink instead.
    (
        "forced nature chooses",
        || {
            let mut g = one();
            g.b.loc_mut(g.a, g.l0).inv(g.x, 3);
            g.b.edge(g.a, g.l0, g.goal).nature();
            g.b.edge(g.a, g.l0, g.bad).nature();
            g.reach()
        },
        LOSE,
    ),
    // Nature goes bad from x >= 1, the controller can only win from x >= 2: preempted.
    (
        "nature preempts",
        || {
            let mut g = one();
            g.b.edge(g.a, g.l0, g.goal).when(g.x, Rel::Ge, 2);
            g.b.edge(g.a, g.l0, g.bad).when(g.x, Rel::Ge, 1).nature();
            g.reach()
        },
        LOSE,
    ),
    // The controller acts at once, before nature's x >= 1.
    (
        "controller acts first",
        || {
            let mut g = one();
            g.b.edge(g.a, g.l0, g.goal).when(g.x, Rel::Le, 1);
            g.b.edge(g.a, g.l0, g.bad).when(g.x, Rel::Ge, 1).nature();
            g.reach()
        },
        WIN,
    ),
    // Both can act only at x == 1: at one instant nature's move preempts.
    (
        "tie at one instant goes to nature",
        || {
            let mut g = one();
            g.b.edge(g.a, g.l0, g.goal).when(g.x, Rel::Eq, 1);
            g.b.edge(g.a, g.l0, g.bad).when(g.x, Rel::Ge, 1).nature();
            g.reach()
        },
        LOSE,
    ),
    // Non-strict controller guard, strict nature guard: the controller wins at x = 1.
    (
        "non-strict beats strict",
        || {
            let mut g = one();
            g.b.edge(g.a, g.l0, g.goal).when(g.x, Rel::Ge, 1);
            g.b.edge(g.a, g.l0, g.bad).when(g.x, Rel::Gt, 1).nature();
            g.reach()
        },
        WIN,
    ),
    // Both strict at 1: every instant the controller may use, nature may use too.
    (
        "strict against strict",
        || {
            let mut g = one();
            g.b.edge(g.a, g.l0, g.goal).when(g.x, Rel::Gt, 1);
            g.b.edge(g.a, g.l0, g.bad).when(g.x, Rel::Gt, 1).nature();
            g.reach()
        },
        LOSE,
    ),
    // x > 1 against x >= 2: the controller acts at 1.5.
    (
        "open interval before nature",
        || {
            let mut g = one();
            g.b.edge(g.a, g.l0, g.goal).when(g.x, Rel::Gt, 1);
            g.b.edge(g.a, g.l0, g.bad).when(g.x, Rel::Ge, 2).nature();
            g.reach()
        },
        WIN,
    ),
    // x >= 2 against x > 1: nature acts at 1.5, before the controller can.
    (
        "strict nature just before",
        || {
            let mut g = one();
            g.b.edge(g.a, g.l0, g.goal).when(g.x, Rel::Ge, 2);
            g.b.edge(g.a, g.l0, g.bad).when(g.x, Rel::Gt, 1).nature();
            g.reach()
        },
        LOSE,
    ),
    // Time stops at x = 2 (invariant) and the goal edge needs x >= 3: a time-lock.
    (
        "time-lock",
        || {
            let mut g = one();
            g.b.loc_mut(g.a, g.l0).inv(g.x, 2);
            g.b.edge(g.a, g.l0, g.goal).when(g.x, Rel::Ge, 3);
            g.reach()
        },
        LOSE,
    ),
    // Nature is forced by x <= 2 into l1, from which the controller reaches the goal;
    // the controller's own way (x >= 3) is cut by the invariant.
    (
        "forced nature hands over",
        || {
            let mut g = one();
            let l1 = g.b.loc(g.a, "l1");
            g.b.loc_mut(g.a, g.l0).inv(g.x, 2);
            g.b.edge(g.a, g.l0, g.goal).when(g.x, Rel::Ge, 3);
            g.b.edge(g.a, g.l0, l1).nature();
            g.b.edge(g.a, l1, g.goal);
            g.reach()
        },
        WIN,
    ),
    // Urgent l0: no time may pass, so x >= 1 is never reached.
    (
        "urgent location blocks delay",
        || {
            let mut g = one();
            g.b.loc_mut(g.a, g.l0).urgent();
            g.b.edge(g.a, g.l0, g.goal).when(g.x, Rel::Ge, 1);
            g.reach()
        },
        LOSE,
    ),
    // Urgent l0 with a move available at x = 0.
    (
        "urgent location, immediate move",
        || {
            let mut g = one();
            g.b.loc_mut(g.a, g.l0).urgent();
            g.b.edge(g.a, g.l0, g.goal).when(g.x, Rel::Le, 0);
            g.reach()
        },
        WIN,
    ),
    // Until: nature goes bad from x >= 1; the controller reaches the goal at 0.
    (
        "until won before the threat",
        || {
            let mut g = one();
            g.b.edge(g.a, g.l0, g.goal);
            g.b.edge(g.a, g.l0, g.bad).when(g.x, Rel::Ge, 1).nature();
            g.until()
        },
        WIN,
    ),
    // Until: nothing happens in l0, and staying safe forever is not enough.
    (
        "until needs the goal",
        || {
            let g = one();
            g.until()
        },
        LOSE,
    ),
    // Weak until: staying safe forever is enough.
    (
        "weak until: safe forever",
        || {
            let g = one();
            g.weak()
        },
        WIN,
    ),
    // Weak until: nature may go bad at any time and nothing stops her.
    (
        "weak until: nature goes bad",
        || {
            let mut g = one();
            g.b.edge(g.a, g.l0, g.bad).nature();
            g.weak()
        },
        LOSE,
    ),
    // Weak until: the goal reached at once protects from nature's x >= 1.
    (
        "weak until: goal first",
        || {
            let mut g = one();
            g.b.edge(g.a, g.l0, g.goal);
            g.b.edge(g.a, g.l0, g.bad).when(g.x, Rel::Ge, 1).nature();
            g.weak()
        },
        WIN,
    ),
    // Safety: nature goes bad from x >= 5, the controller escapes to a safe sink first.
    (
        "safety: escape in time",
        || {
            let mut g = one();
            let safe = g.b.loc(g.a, "safe");
            g.b.edge(g.a, g.l0, g.bad).when(g.x, Rel::Ge, 5).nature();
            g.b.edge(g.a, g.l0, safe).when(g.x, Rel::Ge, 3);
            g.safety()
        },
        WIN,
    ),
    // Safety: the escape opens at x >= 5, the same instant as nature's move.
    (
        "safety: escape too late",
        || {
            let mut g = one();
            let safe = g.b.loc(g.a, "safe");
            g.b.edge(g.a, g.l0, g.bad).when(g.x, Rel::Ge, 5).nature();
            g.b.edge(g.a, g.l0, safe).when(g.x, Rel::Ge, 5);
            g.safety()
        },
        LOSE,
    ),
    // Safety with a time-lock: time stops at x = 2 and nobody can move. A time-lock
    // is the controller's failure (documented in docs/solver.md).
    (
        "safety: time-lock loses",
        || {
            let mut g = one();
            g.b.loc_mut(g.a, g.l0).inv(g.x, 2);
            g.safety()
        },
        LOSE,
    ),
    // Safety: the controller must leave l0 by x = 2, and a safe sink is available.
    (
        "safety: leave before the invariant",
        || {
            let mut g = one();
            let safe = g.b.loc(g.a, "safe");
            g.b.loc_mut(g.a, g.l0).inv(g.x, 2);
            g.b.edge(g.a, g.l0, safe).when(g.x, Rel::Ge, 2);
            g.safety()
        },
        WIN,
    ),
    // Clock differences: l0 must be left by x = 3 (resetting y), the goal needs
    // x - y >= 4, i.e. x >= 4 at the reset: impossible.
    (
        "difference guard impossible",
        || {
            let mut g = one();
            let y = g.b.clock("y");
            let l1 = g.b.loc(g.a, "l1");
            g.b.loc_mut(g.a, g.l0).inv(g.x, 3);
            g.b.edge(g.a, g.l0, l1).reset(y);
            g.b.edge(g.a, l1, g.goal).diff(g.x, y, Rel::Ge, 4);
            g.reach()
        },
        LOSE,
    ),
    // The same with x - y >= 3: reset y at x = 3.
    (
        "difference guard possible",
        || {
            let mut g = one();
            let y = g.b.clock("y");
            let l1 = g.b.loc(g.a, "l1");
            g.b.loc_mut(g.a, g.l0).inv(g.x, 3);
            g.b.edge(g.a, g.l0, l1).reset(y);
            g.b.edge(g.a, l1, g.goal).diff(g.x, y, Rel::Ge, 3);
            g.reach()
        },
        WIN,
    ),
    // Data: count v up to 3 with resets of x, one step per time unit, then the goal.
    (
        "data guards and updates",
        || {
            let mut g = one();
            let v = g.b.int("v", 0, 3, 0);
            let incr = Expr::Bin(BinOp::Add, Box::new(Expr::Var(v)), Box::new(Expr::Int(1)));
            g.b.edge(g.a, g.l0, g.l0)
                .data(var_op(v, BinOp::Lt, 3))
                .when(g.x, Rel::Ge, 1)
                .reset(g.x)
                .set(v, incr);
            g.b.edge(g.a, g.l0, g.goal).data(var_op(v, BinOp::Eq, 3));
            g.reach()
        },
        WIN,
    ),
    // Binary sync with nature's receiver: the move is nature's, nobody forces it.
    ("binary sync with an uncontrollable receiver", || binary(false), LOSE),
    // Binary sync, both controllable: the controller syncs at once.
    ("binary sync, both controllable", || binary(true), WIN),
    // Binary sync with no receiver ready: the sender is blocked.
    ("binary sync without a receiver", binary_blocked, LOSE),
    // Broadcast to two controllable receivers.
    ("broadcast, controllable receivers", || broadcast(true, true), WIN),
    // One receiver is nature's: the whole broadcast is uncontrollable.
    ("broadcast with a nature receiver", || broadcast(false, true), LOSE),
    // A broadcast sends even when no receiver is ready.
    ("broadcast without receivers", || broadcast(true, false), WIN),
    // The controller's own deadline (A.a0: x <= 1) stops time at 1, but it does not
    // force nature (her location N.n0 allows x up to 3): at 1 the controller must
    // move, and the goal "nature moved while A is still in a0" is not forced.
    ("the controller's deadline does not force nature", deadline, LOSE),
    // Committed A.c0: only A may move, so nature's B cannot go bad first.
    ("committed location has priority", || committed(true), WIN),
    // Urgent instead: time is stopped but nature's B may still move first.
    ("urgent location has no priority", || committed(false), LOSE),
];

fn binary(recv_ctrl: bool) -> Verdict {
    let mut b = NetBuilder::new("binary");
    let c = b.chan("c", false);
    let a = b.automaton("A");
    let (l0, l1) = (b.loc(a, "l0"), b.loc(a, "l1"));
    let r = b.automaton("B");
    let (r0, r1) = (b.loc(r, "r0"), b.loc(r, "r1"));
    b.edge(a, l0, l1).send(c);
    let e = b.edge(r, r0, r1).recv(c);
    if !recv_ctrl {
        e.nature();
    }
    solve(&b.build(), &Query::Reach { goal: at(a, l1) })
}

fn binary_blocked() -> Verdict {
    let mut b = NetBuilder::new("blocked");
    let c = b.chan("c", false);
    let a = b.automaton("A");
    let (l0, l1) = (b.loc(a, "l0"), b.loc(a, "l1"));
    let r = b.automaton("B");
    let (r0, r1) = (b.loc(r, "r0"), b.loc(r, "r1"));
    b.edge(a, l0, l1).send(c);
    // B's receiving edge leaves r1, where B never is.
    b.edge(r, r1, r0).recv(c);
    solve(&b.build(), &Query::Reach { goal: at(a, l1) })
}

fn broadcast(c_ctrl: bool, receivers: bool) -> Verdict {
    let mut b = NetBuilder::new("broadcast");
    let ch = b.chan("go", true);
    let a = b.automaton("A");
    let (l0, l1) = (b.loc(a, "l0"), b.loc(a, "l1"));
    b.edge(a, l0, l1).send(ch);
    let mut goal = vec![at(a, l1)];
    for (name, ctrl) in [("B", true), ("C", c_ctrl)] {
        let r = b.automaton(name);
        let (r0, r1) = (b.loc(r, "r0"), b.loc(r, "r1"));
        if receivers {
            let e = b.edge(r, r0, r1).recv(ch);
            if !ctrl {
                e.nature();
            }
            goal.push(at(r, r1));
        }
    }
    solve(&b.build(), &Query::Reach { goal: Prop::And(goal) })
}

fn deadline() -> Verdict {
    let mut b = NetBuilder::new("deadline");
    let x = b.clock("x");
    let a = b.automaton("A");
    let (a0, a1) = (b.loc(a, "a0"), b.loc(a, "a1"));
    b.loc_mut(a, a0).inv(x, 1);
    b.edge(a, a0, a1);
    let n = b.automaton("N");
    let (n0, n1) = (b.loc(n, "n0"), b.loc(n, "n1"));
    b.loc_mut(n, n0).inv(x, 3);
    b.edge(n, n0, n1).when(x, Rel::Ge, 1).nature();
    solve(&b.build(), &Query::Reach { goal: Prop::And(vec![at(n, n1), at(a, a0)]) })
}

fn committed(is_committed: bool) -> Verdict {
    let mut b = NetBuilder::new("committed");
    let a = b.automaton("A");
    let (c0, c1) = (b.loc(a, "c0"), b.loc(a, "c1"));
    let l = b.loc_mut(a, c0);
    if is_committed {
        l.committed();
    } else {
        l.urgent();
    }
    b.edge(a, c0, c1);
    let n = b.automaton("B");
    let (r0, bad) = (b.loc(n, "r0"), b.loc(n, "bad"));
    b.edge(n, r0, bad).nature();
    let q = Query::Until { safe: not(at(n, bad)), goal: at(a, c1) };
    solve(&b.build(), &q)
}

#[test]
fn known_answer_games() {
    let mut failed = Vec::new();
    for (name, game, expected) in CASES {
        let got = game();
        if got != *expected {
            failed.push(format!("{name}: expected {expected:?}, got {got:?}"));
        }
    }
    assert!(CASES.len() >= 20);
    assert!(failed.is_empty(), "{}", failed.join("\n"));
}

/// `--algorithm backward` refuses a cyclic discrete graph (E0611) and names a state
/// on the cycle; `auto` (the default) decides it with the on-the-fly algorithm, and
/// decides an acyclic game with whichever algorithm it ends with.
#[test]
fn backward_needs_an_acyclic_graph_and_auto_falls_back() {
    let mut g = one();
    let l1 = g.b.loc(g.a, "l1");
    g.b.edge(g.a, g.l0, l1).reset(g.x);
    g.b.edge(g.a, l1, g.l0).reset(g.x);
    g.b.edge(g.a, l1, g.goal).when(g.x, Rel::Ge, 2);
    let net = g.b.build();
    let q = Query::Reach { goal: at(g.a, g.goal) };
    let err = solve_with(&net, &q, Algorithm::Backward).unwrap_err();
    assert_eq!(err.code, "E0611");
    assert!(err.message.contains("A.l0") || err.message.contains("A.l1"), "{}", err.message);
    match solver::decide(&net, &q, &mut Options::default(), false).unwrap() {
        Decision::Decided { verdict, stats, .. } => {
            assert_eq!((verdict, stats.algorithm), (WIN, Algorithm::OnTheFly))
        }
        Decision::Unknown { limit, .. } => panic!("no verdict: {limit}"),
    }
}

/// An update out of its range is a run-time error (E0601), as in UPPAAL.
#[test]
fn out_of_range_update_is_a_runtime_error() {
    let mut g = one();
    let v = g.b.int("v", 0, 2, 0);
    let incr = Expr::Bin(BinOp::Add, Box::new(Expr::Var(v)), Box::new(Expr::Int(1)));
    g.b.edge(g.a, g.l0, g.l0).set(v, incr);
    let net = g.b.build();
    let q = Query::Reach { goal: at(g.a, g.goal) };
    let err = solver::decide(&net, &q, &mut Options::default(), false).unwrap_err();
    assert_eq!(err.code, "E0601", "{err:?}");
}

/// A clock guard on a broadcast receiver is rejected (E0604).
#[test]
fn clock_guard_on_broadcast_receiver_is_rejected() {
    let mut b = NetBuilder::new("bad-broadcast");
    let x = b.clock("x");
    let ch = b.chan("go", true);
    let a = b.automaton("A");
    let (l0, l1) = (b.loc(a, "l0"), b.loc(a, "l1"));
    b.edge(a, l0, l1).send(ch);
    let r = b.automaton("B");
    let (r0, r1) = (b.loc(r, "r0"), b.loc(r, "r1"));
    b.edge(r, r0, r1).recv(ch).when(x, Rel::Ge, 1);
    let net = b.build();
    let err =
        solver::decide(&net, &Query::Reach { goal: at(a, l1) }, &mut Options::default(), false)
            .unwrap_err();
    assert_eq!(err.code, "E0604");
}

/// A state limit ends the solve without a verdict.
#[test]
fn state_limit_gives_unknown() {
    let mut g = one();
    let v = g.b.int("v", 0, 50, 0);
    let incr = Expr::Bin(BinOp::Add, Box::new(Expr::Var(v)), Box::new(Expr::Int(1)));
    g.b.edge(g.a, g.l0, g.l0).data(var_op(v, BinOp::Lt, 50)).set(v, incr);
    let net = g.b.build();
    let mut opts = Options { max_states: Some(10), ..Options::default() };
    let q = Query::Reach { goal: at(g.a, g.goal) };
    match solver::decide(&net, &q, &mut opts, false).unwrap() {
        Decision::Unknown { limit, .. } => {
            assert_eq!(limit.to_string(), "state limit reached after 10 states")
        }
        Decision::Decided { .. } => panic!("expected no verdict"),
    }
}

/// A wrong strategy (wait everywhere, where the goal needs a move) fails the
/// closed-loop check with E0606 instead of being written; the check stops at the
/// solve's time limit and at its cancel flag.
#[test]
fn wrong_strategy_fails_the_check() {
    use tgac::solver::game::{self, Outcome};
    use tgac::solver::strategy::{Action, Player, Rule, StateRules, Strategy};
    let mut g = one();
    g.b.edge(g.a, g.l0, g.goal).when(g.x, Rel::Ge, 2);
    let net = g.b.build();
    let q = Query::Reach { goal: at(g.a, g.goal) };
    let Outcome::Decided(solved) = game::solve(&net, &q, &mut Options::default()).unwrap() else {
        panic!("decided")
    };
    let good = tgac::solver::strategy::controller_strategy(&solved.game);
    use tgac::solver::check::{Budget, Stopped, check_strategy};
    assert!(check_strategy(&solved.game, &good, Budget::unlimited()).is_ok());
    // A check out of time stops with the solve's time limit, not a verdict.
    let no_time = Options { timeout: Some(std::time::Duration::ZERO), ..Options::default() };
    let stopped = check_strategy(&solved.game, &good, Budget::left(&no_time, Default::default()));
    assert!(matches!(stopped, Err(Stopped::Limit(game::Limit::Timeout(_)))));
    // and a cancelled solve (the language server's flag) stops its check too
    let flag = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(true));
    let cancelled = Options { cancel: Some(flag), ..Options::default() };
    let stopped = check_strategy(&solved.game, &good, Budget::left(&cancelled, Default::default()));
    assert!(matches!(stopped, Err(Stopped::Limit(game::Limit::Cancelled))));
    let zone = tgac::solver::zone::Federation::universe(net.clocks.len() + 1);
    let disc = solved.game.ds[0].disc.clone();
    let wrong = Strategy {
        player: Player::Controller,
        states: vec![StateRules { disc, rules: vec![Rule { zone, action: Action::Wait }] }],
    };
    let err = check_strategy(&solved.game, &wrong, Budget::unlimited()).unwrap_err();
    assert_eq!(err.into_diagnostic().code, "E0606");
}

/// A zero timeout ends the solve without a verdict.
#[test]
fn timeout_gives_unknown() {
    let mut g = one();
    let v = g.b.int("v", 0, 50, 0);
    let incr = Expr::Bin(BinOp::Add, Box::new(Expr::Var(v)), Box::new(Expr::Int(1)));
    g.b.edge(g.a, g.l0, g.l0).data(var_op(v, BinOp::Lt, 50)).set(v, incr);
    let net = g.b.build();
    let mut opts = Options { timeout: Some(std::time::Duration::ZERO), ..Options::default() };
    let q = Query::Reach { goal: at(g.a, g.goal) };
    match solver::decide(&net, &q, &mut opts, false).unwrap() {
        Decision::Unknown { limit, .. } => {
            assert!(limit.to_string().starts_with("time limit reached"))
        }
        Decision::Decided { .. } => panic!("expected no verdict"),
    }
}

/// The TIGA text form of a small strategy.
#[test]
fn strategy_text_form() {
    let mut g = one();
    g.b.edge(g.a, g.l0, g.goal).when(g.x, Rel::Ge, 2);
    let net = g.b.build();
    let q = Query::Reach { goal: at(g.a, g.goal) };
    let Decision::Decided { evidence: Some(ev), .. } =
        solver::decide(&net, &q, &mut Options::default(), true).unwrap()
    else {
        panic!("expected a strategy")
    };
    // (TIGA ends `State:` lines with a space; trimmed here.)
    insta::assert_snapshot!(ev.text.replace(" \n", "\n"), @r"
    $v_gameInfoPlayInitial state:
    ( A.l0 )
    (x==0)

    Strategy to win:

    State: ( A.l0 )
    When you are in (x>=2), take transition A.l0->A.goal { x >= 2, tau, 1 }
    While you are in	(x<2), wait.
    ");
}

/// Division by zero in a data guard is a run-time error (E0602).
#[test]
fn division_by_zero_is_a_runtime_error() {
    let mut g = one();
    let v = g.b.int("v", 0, 2, 0);
    let div = Expr::Bin(BinOp::Div, Box::new(Expr::Int(1)), Box::new(Expr::Var(v)));
    g.b.edge(g.a, g.l0, g.goal).data(Expr::Bin(BinOp::Eq, Box::new(div), Box::new(Expr::Int(1))));
    let net = g.b.build();
    let err = solver::decide(
        &net,
        &Query::Reach { goal: at(g.a, g.goal) },
        &mut Options::default(),
        false,
    )
    .unwrap_err();
    assert_eq!(err.code, "E0602");
}

/// An initial invariant that 0 violates (E0603) and a reference to an unknown clock (E0607).
#[test]
fn broken_initial_state_and_malformed_network() {
    let mut g = one();
    let y = g.b.clock("y");
    g.b.loc_mut(g.a, g.l0).0.invariant.push(tgac::ta::UpperBound {
        clock: g.x,
        minus: Some(y),
        bound: -1,
    });
    let net = g.b.build();
    let q = Query::Reach { goal: at(g.a, g.goal) };
    let err = solver::decide(&net, &q, &mut Options::default(), false).unwrap_err();
    assert_eq!(err.code, "E0603");
    let mut g = one();
    g.b.edge(g.a, g.l0, g.goal).when(7, Rel::Ge, 1);
    let err = solver::decide(&g.b.build(), &q, &mut Options::default(), false).unwrap_err();
    assert_eq!(err.code, "E0607");
}

/// A clock constant beyond what a 32-bit bound holds is refused (E0610), not truncated.
#[test]
fn huge_clock_constant_is_refused() {
    let mut g = one();
    g.b.edge(g.a, g.l0, g.goal).when(g.x, Rel::Ge, i64::MAX / 2);
    let q = Query::Reach { goal: at(g.a, g.goal) };
    let err = solver::decide(&g.b.build(), &q, &mut Options::default(), false).unwrap_err();
    assert_eq!(err.code, "E0610");
    let mut g = one();
    g.b.edge(g.a, g.l0, g.goal).when(g.x, Rel::Ge, tgac::solver::semantics::MAX_CLOCK_CONSTANT);
    assert!(solver::decide(&g.b.build(), &q, &mut Options::default(), false).is_ok());
}

// ------------------------------------------------------------------ the CLI

mod cli {
    use super::*;
    use std::path::{Path, PathBuf};
    use std::process::Command;

    fn dir() -> PathBuf {
        let d = std::env::temp_dir().join(format!("tgac-games-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    /// Writes the network of case `name` (`win`: goal reachable at x >= 2; `lose`:
    /// nature preempts) as JSON.
    fn net_file(dir: &Path, name: &str) -> PathBuf {
        let mut g = one();
        g.b.edge(g.a, g.l0, g.goal).when(g.x, Rel::Ge, 2).origin("end of token go1 on Robot.base");
        if name == "lose" {
            g.b.edge(g.a, g.l0, g.bad)
                .when(g.x, Rel::Ge, 1)
                .nature()
                .origin("nature ends go1 early");
        }
        g.b.query(Query::Reach { goal: at(g.a, g.goal) });
        let path = dir.join(format!("{name}.json"));
        std::fs::write(&path, serde_json::to_string(&g.b.build()).unwrap()).unwrap();
        path
    }

    fn tgac(args: &[&str]) -> (i32, String, String) {
        let out = Command::new(env!("CARGO_BIN_EXE_tgac")).args(args).output().unwrap();
        let s = |b: &[u8]| String::from_utf8_lossy(b).into_owned();
        (out.status.code().unwrap_or(-1), s(&out.stdout), s(&out.stderr))
    }

    #[test]
    fn solve_writes_checked_strategies_and_counter_plays() {
        let d = dir();
        let win = net_file(&d, "win");
        let lose = net_file(&d, "lose");
        let strat = d.join("win.strategy.txt");
        let (code, out, _) = tgac(&[
            "solve",
            win.to_str().unwrap(),
            "--strategy",
            strat.to_str().unwrap(),
            "--explain",
        ]);
        assert_eq!(code, 0);
        assert_eq!(out.lines().next(), Some("controllable"));
        assert!(out.contains("end of token go1 on Robot.base when x>=2"), "{out}");
        let text = std::fs::read_to_string(&strat).unwrap();
        assert!(text.contains("\nStrategy to win:"), "{text}");
        let counter = d.join("lose.json.out.json");
        let (code, out, _) = tgac(&[
            "solve",
            lose.to_str().unwrap(),
            "--format",
            "json",
            "--strategy",
            counter.to_str().unwrap(),
        ]);
        assert_eq!(code, 0);
        let v: serde_json::Value = serde_json::from_str(out.trim()).unwrap();
        assert_eq!(v["verdict"], "not-controllable");
        let c: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&counter).unwrap()).unwrap();
        assert_eq!(c["player"], "nature");
        let (code, out, _) = tgac(&["solve", win.to_str().unwrap(), "--max-states", "0"]);
        assert_eq!(code, 3);
        assert!(out.starts_with("unknown: state limit reached after 0 states"), "{out}");
    }

    /// The examples: DOMAIN.ddl PLAN through the front end and the lowering, each
    /// with its verdict and a checked strategy or a counter-play written.
    #[test]
    fn solve_the_examples() {
        let d = dir();
        let root = env!("CARGO_MANIFEST_DIR");
        let cases = [
            ("stnu/stnu.ddl", "stnu/dc.plan", "controllable"),
            ("stnu/stnu.ddl", "stnu/not_dc.plan", "not controllable"),
            ("rover/rover.ddl", "rover/rover_1p1w.plan", "controllable"),
            ("rover/rover.ddl", "rover/rover_2p2w.plan", "controllable"),
        ];
        for (dom, plan, expected) in cases {
            let out_file = d.join(format!("{}.strategy.txt", plan.replace('/', "_")));
            let (code, out, err) = tgac(&[
                "solve",
                &format!("{root}/examples/{dom}"),
                &format!("{root}/examples/{plan}"),
                "--strategy",
                out_file.to_str().unwrap(),
                // the zone solver writes TIGA's text form (`auto` picks the STNU path here)
                "--algorithm",
                "zones",
            ]);
            assert_eq!(code, 0, "{plan}: {err}");
            assert_eq!(out.lines().next(), Some(expected), "{plan}: {out}");
            let text = std::fs::read_to_string(&out_file).unwrap();
            let head =
                if expected == "controllable" { "Strategy to win:" } else { "Counter strategy" };
            assert!(
                text.starts_with("Verifying property 1 at line 1\n -- Property is"),
                "{plan}: {text}"
            );
            assert!(text.contains("\n$v_gameInfoPlayInitial state:\n"), "{plan}: {text}");
            assert!(text.contains(&format!("\n{head}")), "{plan}: {text}");
        }
    }

    #[test]
    fn solve_input_errors() {
        let d = dir();
        let win = net_file(&d, "win");
        let (code, _, err) = tgac(&["solve", win.to_str().unwrap(), "--query", "2"]);
        assert_eq!(code, 1);
        assert!(err.contains("E0605"), "{err}");
        let junk = d.join("junk.json");
        std::fs::write(&junk, "{\"name\": 3}").unwrap();
        let (code, _, err) = tgac(&["solve", junk.to_str().unwrap()]);
        assert_eq!(code, 1);
        assert!(err.contains("E0511"), "{err}");
        let (code, _, err) = tgac(&["solve", "a.ddl", "b.pdl", "c.plan"]);
        assert_eq!(code, 1);
        assert!(err.contains("E0609"), "{err}");
    }
}

// ------------------------------------------------------ networks of the lowering

fn lowered(domain: &tgac::ir::Domain, plan: &tgac::ir::Plan) -> Network {
    let (net, diags) = tgac::ta::lower::lower(Some(domain), plan, &Default::default());
    assert!(!tgac::diagnostic::has_errors(&diags), "{diags:#?}");
    net.expect("a network")
}

/// DESIGN.md §4 through the paper's encoding: contingent A→C in [1,3], B−A in
/// [0,2], C−B in [0,1] is controllable (B at C if C <= 2, else at 2); with B−A in
/// [0,1] it is not (C may come at 3, and B must be by 1). The second one would be
/// won if the controller's own deadline on B forced nature to end C by 1.
#[test]
fn design_stnu_pair_through_the_lowering() {
    let dc = lowered(&builders::stnu_domain(), &builders::stnu_plan("dc", 2));
    assert_eq!(solve(&dc, &dc.queries[0]), WIN);
    let not_dc = lowered(&builders::stnu_domain(), &builders::stnu_plan("not_dc", 1));
    assert_eq!(solve(&not_dc, &not_dc.queries[0]), LOSE);
}

/// The rover plan with one picture and one window (the paper's smallest cell) is
/// controllable, and its strategy passes the closed-loop check.
#[test]
fn rover_one_picture_one_window() {
    let net = lowered(&builders::rover::rover_domain(), &builders::rover::rover_plan(1, 1));
    assert_eq!(solve(&net, &net.queries[0]), WIN);
}

/// The rover cells stay small: with `Extra+_M`, the implied bounds left out and the
/// goal and `ERR` zones not expanded, each is decided within 1000 symbolic states
/// (about 200 now; 1500-2300 before), the strategy closed-loop checked.
#[test]
fn rover_cells_are_decided_within_a_state_cap() {
    for (n, w) in [(1, 1), (1, 2), (2, 1), (2, 2), (3, 3)] {
        let net = lowered(&builders::rover::rover_domain(), &builders::rover::rover_plan(n, w));
        let mut opts = Options { max_states: Some(1000), ..Options::default() };
        match solver::decide(&net, &net.queries[0], &mut opts, true).expect("solves") {
            Decision::Decided { verdict, .. } => assert_eq!(verdict, WIN, "{n}x{w}"),
            Decision::Unknown { limit, .. } => panic!("{n}x{w}: {limit}"),
        }
    }
}

/// Time-optimal games (`--objective time`), solved by hand. From `l0` the controller
/// picks a way at once: through `n`, where nature ends within [1, `nat`] of entering,
/// or through `m`, which it leaves itself exactly `ctl` after entering. The worst
/// case of the first way is `nat`, of the second `ctl`: the optimum is the smaller.
fn two_ways(nat: i64, ctl: i64) -> (Network, Query) {
    let mut b = NetBuilder::new("two_ways");
    let x = b.clock("x");
    let a = b.automaton("A");
    let l0 = b.loc(a, "l0");
    let n = b.loc(a, "n");
    let m = b.loc(a, "m");
    let goal = b.loc(a, "goal");
    b.loc_mut(a, l0).inv(x, 0);
    b.loc_mut(a, n).inv(x, nat);
    b.loc_mut(a, m).inv(x, ctl);
    b.edge(a, l0, n).reset(x);
    b.edge(a, l0, m).reset(x);
    b.edge(a, n, goal).when(x, Rel::Ge, 1).nature();
    b.edge(a, m, goal).when(x, Rel::Ge, ctl);
    (b.build(), Query::Reach { goal: at(a, goal) })
}

fn optimum(net: &Network, q: &Query) -> (i64, solver::Rendered) {
    use tgac::solver::optimal::{TimeOutcome, time_optimal};
    match time_optimal(net, q, None, &mut Options::default()).expect("solves") {
        TimeOutcome::Optimal { bound, evidence, .. } => (bound, evidence),
        TimeOutcome::Plain(_) => panic!("not won"),
    }
}

#[test]
fn time_optimal_games() {
    // Nature's way (worst 5) against the controller's (exactly 3, or 7).
    let (net, q) = two_ways(5, 3);
    let (t, ev) = optimum(&net, &q);
    assert_eq!(t, 3);
    assert!(ev.text.contains("A.l0->A.m"), "{}", ev.text);
    let (net, q) = two_ways(5, 7);
    let (t, ev) = optimum(&net, &q);
    assert_eq!(t, 5);
    assert!(ev.text.contains("A.l0->A.n"), "{}", ev.text);
    // A strict bound: the goal needs x > 2, so the least integer bound is 3.
    let mut o = one();
    o.b.loc_mut(o.a, o.l0).inv(o.x, 4);
    o.b.edge(o.a, o.l0, o.goal).when(o.x, Rel::Gt, 2);
    let q = Query::Reach { goal: at(o.a, o.goal) };
    assert_eq!(optimum(&o.b.build(), &q).0, 3);
    // The goal at once: 0.
    let o = one();
    let q = Query::Reach { goal: at(o.a, o.l0) };
    assert_eq!(optimum(&o.b.build(), &q).0, 0);
}

/// The optimum claimed is what the worst play of the closed loop takes: the
/// strategy of bound T wins `goal ∧ t <= T` and loses `goal ∧ t <= T - 1`.
#[test]
fn time_optimum_is_the_worst_closed_loop_play() {
    use tgac::solver::check::{Budget, closed_loop_wins};
    use tgac::solver::game::Objective;
    use tgac::solver::optimal::with_time;
    use tgac::solver::semantics::System;
    for (nat, ctl) in [(5, 3), (5, 7), (2, 2)] {
        let (net, q) = two_ways(nat, ctl);
        let (t, ev) = optimum(&net, &q);
        assert_eq!(t, nat.min(ctl));
        for (bound, wins) in [(t, true), (t - 1, false)] {
            let (n, qt) = with_time(&net, &q, None, bound).unwrap();
            let obj = Objective::of(&qt);
            let sys = System::new(&n, &[&obj.goal, &obj.bad]).unwrap();
            assert_eq!(
                closed_loop_wins(&sys, &obj, &ev.strategy, Budget::unlimited()).unwrap(),
                wins,
                "{nat} {ctl} {bound}"
            );
        }
    }
}

/// Safety objectives have no time to minimise: E0630.
#[test]
fn time_objective_needs_reachability() {
    let o = one();
    let q = Query::Safety { safe: not(at(o.a, o.bad)) };
    let r = tgac::solver::optimal::time_optimal(&o.b.build(), &q, None, &mut Options::default());
    assert_eq!(r.err().map(|d| d.code), Some("E0630".into()));
}

/// A bound beyond the zones' range is refused (E0631); a loose claim fails the tightness check
/// (E0632).
#[test]
fn time_bounds_out_of_range_or_loose() {
    use tgac::solver::check::Budget;
    use tgac::solver::optimal::{check_tight, with_time};
    // Two waits of 3e8 in a row: 6e8 is beyond the zones' 536,870,911.
    let mut o = one();
    let mid = o.b.loc(o.a, "mid");
    o.b.loc_mut(o.a, o.l0).inv(o.x, 300_000_000);
    o.b.loc_mut(o.a, mid).inv(o.x, 300_000_000);
    o.b.edge(o.a, o.l0, mid).when(o.x, Rel::Ge, 300_000_000).reset(o.x);
    o.b.edge(o.a, mid, o.goal).when(o.x, Rel::Ge, 300_000_000);
    let q = Query::Reach { goal: at(o.a, o.goal) };
    let r = tgac::solver::optimal::time_optimal(&o.b.build(), &q, None, &mut Options::default());
    assert_eq!(r.err().map(|d| d.code), Some("E0631".into()));
    let (net, q) = two_ways(5, 3);
    let (t, ev) = optimum(&net, &q);
    let (n, _) = with_time(&net, &q, None, t + 1).unwrap();
    let err = check_tight(&n, &q, None, t + 1, &ev.strategy, Budget::unlimited()).unwrap_err();
    assert_eq!(err.code, "E0632");
    assert!(check_tight(&n, &q, None, t, &ev.strategy, Budget::unlimited()).unwrap().is_none());
}

// ------------------------------------------------------------------- reductions

/// The verdict of both algorithms (with evidence, checked) and the discrete states
/// the backward one explored.
fn solve_counting(net: &Network, q: &Query) -> (Verdict, usize) {
    let verdict = solve(net, q);
    let mut opts = Options { algorithm: Algorithm::Backward, ..Options::default() };
    match solver::decide(net, q, &mut opts, true).expect("solves") {
        Decision::Decided { verdict: v, stats, .. } => {
            assert_eq!(v, verdict);
            (v, stats.discrete_states)
        }
        Decision::Unknown { limit, .. } => panic!("no verdict: {limit}"),
    }
}

/// The losing sink stands for `bad2` (no invariant, met first) and `bad` (invariant
/// `x <= 1`): nature's move `l1 -> bad` is possible only while `x <= 1`. The
/// controller waits in `l0` until `x = 2` (nature may go to `bad2` only after 3),
/// moves to `l1`, where nature can no longer move, and on to the goal: won, in the
/// `U` game (controller reaching) and in the `W` game (nature reaching). Had the
/// sink lent `bad2`'s invariant to the move into `bad`, nature would win from `l1`.
#[test]
fn the_sink_keeps_each_target_invariant() {
    let build = || {
        let mut o = one();
        let (l1, bad2) = (o.b.loc(o.a, "l1"), o.b.loc(o.a, "bad2"));
        o.b.edge(o.a, o.l0, l1);
        o.b.edge(o.a, o.l0, bad2).when(o.x, Rel::Gt, 3).nature();
        o.b.loc_mut(o.a, o.bad).inv(o.x, 1);
        o.b.edge(o.a, l1, o.bad).nature();
        o.b.edge(o.a, l1, o.goal).when(o.x, Rel::Ge, 2);
        (o, bad2)
    };
    let (o, bad2) = build();
    let safe = Prop::And(vec![not(at(o.a, o.bad)), not(at(o.a, bad2))]);
    let goal = at(o.a, o.goal);
    let net = o.b.build();
    let until = Query::Until { safe: safe.clone(), goal: goal.clone() };
    assert_eq!(solve_counting(&net, &until), (WIN, 4), "l0, l1, goal and the sink");
    assert_eq!(solve(&net, &Query::WeakUntil { safe, goal }), WIN);
}

/// The live part of a hull: an Observer `O` goes to `err` (nature's move) as soon as
/// `x > 1`. The controller's way `l0 -> l1 -> l2 -> goal` takes no time; its other way
/// `l0 -> m1 -> m2 -> goal` opens at `x >= 2`, where nature has already been able to
/// break the Observer: `m1` and `m2` are reached only from points already lost, and
/// are not explored (`l0`, `l1`, `l2`, `goal` and the sink). With `l2 -> goal` at
/// `x >= 2` as well, every way to the goal passes a point where nature can move to
/// `err` first: lost.
#[test]
fn points_nature_can_doom_at_once_are_not_explored_further() {
    let build = |slow: bool| {
        let mut b = NetBuilder::new("observer");
        let x = b.clock("x");
        let a = b.automaton("A");
        let [l0, l1, l2, m1, m2, goal] =
            ["l0", "l1", "l2", "m1", "m2", "goal"].map(|n| b.loc(a, n));
        let o = b.automaton("O");
        let (ok, err) = (b.loc(o, "ok"), b.loc(o, "err"));
        b.edge(o, ok, err).when(x, Rel::Gt, 1).nature();
        b.edge(a, l0, l1);
        b.edge(a, l1, l2);
        let last = b.edge(a, l2, goal);
        if slow {
            last.when(x, Rel::Ge, 2);
        }
        b.edge(a, l0, m1).when(x, Rel::Ge, 2);
        b.edge(a, m1, m2);
        b.edge(a, m2, goal);
        let net = b.build();
        (net, Query::Until { safe: not(at(o, err)), goal: at(a, goal) })
    };
    let (net, q) = build(false);
    assert_eq!(solve_counting(&net, &q), (WIN, 5));
    let (net, q) = build(true);
    assert_eq!(solve_counting(&net, &q).0, LOSE);
    let Query::Until { safe, goal } = q else { unreachable!() };
    assert_eq!(solve(&net, &Query::WeakUntil { safe, goal }), LOSE);
}

/// A solve whose cancel flag is raised from another thread stops with
/// [`Limit::Cancelled`](tgac::solver::game::Limit) (E0617), not at its time limit: a
/// counter to ten million would keep it busy far longer than the 20 s it may run.
#[test]
fn cancelled_solve_stops_with_the_cancelled_outcome() {
    use std::sync::Arc;
    use std::sync::atomic::{AtomicBool, Ordering};
    use tgac::solver::game::Limit;
    const MAX: i64 = 10_000_000;
    let mut g = one();
    let v = g.b.int("v", 0, MAX, 0);
    let incr = Expr::Bin(BinOp::Add, Box::new(Expr::Var(v)), Box::new(Expr::Int(1)));
    g.b.edge(g.a, g.l0, g.l0).data(var_op(v, BinOp::Lt, MAX)).set(v, incr);
    let net = g.b.build();
    let q = Query::Reach { goal: at(g.a, g.goal) };
    let cancel = Arc::new(AtomicBool::new(false));
    let flag = cancel.clone();
    let solving = std::thread::spawn(move || {
        let timeout = Some(std::time::Duration::from_secs(20));
        let mut opts = Options { timeout, cancel: Some(flag), ..Options::default() };
        solver::decide(&net, &q, &mut opts, false).unwrap()
    });
    cancel.store(true, Ordering::Relaxed);
    match solving.join().expect("the solving thread ends") {
        Decision::Unknown { limit, .. } => {
            assert_eq!(limit, Limit::Cancelled);
            assert_eq!(limit.code(), "E0617");
            assert_eq!(limit.to_string(), "the solve was cancelled");
        }
        Decision::Decided { .. } => panic!("a cancelled solve gives no verdict"),
    }
}
