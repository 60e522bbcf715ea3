//! A timeline's load (E0911): the tokens a goal's requirement tree and the facts put on
//! one timeline, in the order their bounds force, with the cheapest path of transitions
//! between consecutive values, at nature's longest durations, must fit the horizon.
//!
//! Two tokens of one planned timeline that surely hold different values are two tokens
//! and cannot overlap. When the tree's network (with the facts, which start at their
//! `AT` bounds) allows only one order of the two, the second starts at least the
//! cheapest transition path after the first ends; when it allows neither, no plan
//! exists. A value every path of transitions between the two takes (`Mounting` between
//! `Mounted(T1)` and `Mounted(T3)`) holds a token between them, whose own
//! synchronization is expanded too (the tool change's human task and arm position).
//! The network grows to a fixpoint; a negative cycle refutes the problem.

use super::tree::{Req, Tree, TreeTok, end, may_be_fact, req_of, start};
use crate::diagnostic::Diagnostic;
use crate::ir::{SvId, ValueId};
use crate::planner::model::Model;
use std::collections::HashSet;

/// What the load needs of the bounds: the model and the values every path of
/// transitions between two values takes (`mandatory(sv, from, to)`).
pub(super) struct Ctx<'a> {
    pub m: &'a Model,
    pub mandatory: &'a mut dyn FnMut(SvId, ValueId, ValueId) -> Vec<ValueId>,
}

/// The most tokens the load network holds, and its rounds to a fixpoint.
const CAP: usize = 64;
const ROUNDS: usize = 8;

/// Why the network failed: the pair ordered last, on a timeline.
struct Failure {
    sv: SvId,
    first: usize,
    second: usize,
    /// Least end of `second` after `first`, and its latest end (`None`: neither
    /// order is possible).
    bound: Option<(i64, i64)>,
}

/// E0911 when goal `i`'s requirement tree and the facts cannot be sequenced on their
/// timelines within the horizon.
pub(super) fn refute(
    ctx: &mut Ctx,
    i: usize,
    observed: &dyn Fn(SvId, ValueId) -> Option<(i64, i64)>,
) -> Option<Diagnostic> {
    let (_, fail) = network(ctx, i, observed, ctx.m.horizon)?;
    let fail = fail?;
    // The load itself: the same network without the horizon, its latest least end.
    let load = network(ctx, i, observed, RELAXED)
        .filter(|(_, f)| f.is_none())
        .and_then(|(t, _)| heaviest(ctx, &t).map(|(sv, bound)| (t, sv, bound)))
        .filter(|&(_, _, bound)| bound > ctx.m.horizon);
    Some(match load {
        Some((t, sv, bound)) => diagnose_load(ctx, &t, i, sv, bound),
        None => {
            let (t, _) = network(ctx, i, observed, ctx.m.horizon)?;
            diagnose(ctx, &t, i, &fail)
        }
    })
}

/// A horizon no bound reaches.
const RELAXED: i64 = 1 << 40;

/// Goal `i`'s tree with the facts, sequenced within `horizon` (`None`: the tree alone is
/// inconsistent, which [`super::Bounds`] reports).
fn network(
    ctx: &mut Ctx,
    i: usize,
    observed: &dyn Fn(SvId, ValueId) -> Option<(i64, i64)>,
    horizon: i64,
) -> Option<(Tree, Option<Failure>)> {
    let m = ctx.m;
    let e = &m.elements[i];
    let req = req_of(e);
    let fact_like = !e.mandatory && may_be_fact(m, &req);
    let root = TreeTok { req, fact_like };
    let mut t = Tree::with_cap(m, root, [e.start, e.end, e.duration], observed, 3, CAP);
    for f in m.elements.iter().filter(|f| !f.goal) {
        let k = t.push(m, TreeTok { req: req_of(f), fact_like: true }, observed);
        t.constrain(0, start(k), f.start);
        t.constrain(0, end(k), f.end);
        t.constrain(start(k), end(k), f.duration);
    }
    t.solve(horizon);
    if t.inconsistent() {
        return None;
    }
    let fail = sequence(ctx, &mut t, observed, horizon);
    Some((t, fail))
}

/// The planned timeline whose tokens end latest at the earliest (of two, the one with
/// more tokens), and that end.
fn heaviest(ctx: &Ctx, t: &Tree) -> Option<(SvId, i64)> {
    let m = ctx.m;
    let (k, bound) = (0..t.toks.len())
        .filter(|&k| end(k) < t.dist.len() && !m.domain.state_vars[t.toks[k].req.sv].external)
        .map(|k| (k, t.least(0, end(k))))
        .max_by_key(|&(k, b)| {
            let sv = t.toks[k].req.sv;
            (b, t.toks.iter().filter(|x| x.req.sv == sv).count(), std::cmp::Reverse(k))
        })?;
    Some((t.toks[k].req.sv, bound))
}

/// Orders the distinct tokens of each planned timeline where the network forces it,
/// to a fixpoint; the pair that leaves no consistent network, if any.
fn sequence(
    ctx: &mut Ctx,
    t: &mut Tree,
    observed: &dyn Fn(SvId, ValueId) -> Option<(i64, i64)>,
    horizon: i64,
) -> Option<Failure> {
    let m = ctx.m;
    let mut done: HashSet<(usize, usize)> = HashSet::new();
    let mut last = None;
    for _ in 0..ROUNDS {
        let (mut grew, before) = (false, done.len());
        let n = t.toks.len();
        for a in 0..n {
            for b in (a + 1)..n {
                let (ra, rb) = (t.toks[a].req.clone(), t.toks[b].req.clone());
                if ra.sv != rb.sv
                    || m.domain.state_vars[ra.sv].external
                    || !ra.differs(&rb)
                    || done.contains(&(a, b))
                    || done.contains(&(b, a))
                {
                    continue;
                }
                let gab = m.gap_lower_bound_at_max(ra.sv, ra.value, rb.value);
                let gba = m.gap_lower_bound_at_max(ra.sv, rb.value, ra.value);
                let fits = |x: usize, y: usize, g: Option<i64>| {
                    g.is_some_and(|g| t.most(end(x), start(y)) >= g)
                };
                let (first, second, g) = match (fits(a, b, gab), fits(b, a, gba)) {
                    (true, true) => continue,
                    (true, false) => (a, b, gab.unwrap_or(0)),
                    (false, true) => (b, a, gba.unwrap_or(0)),
                    (false, false) => {
                        return Some(Failure { sv: ra.sv, first: a, second: b, bound: None });
                    }
                };
                let bound = t.least(0, end(first)) + g + t.least(start(second), end(second));
                let latest = t.most(0, end(second));
                done.insert((first, second));
                last = Some((first, second));
                if !add_edge(t, start(second), end(first), -g) {
                    let bound = Some((bound, latest));
                    return Some(Failure { sv: ra.sv, first, second, bound });
                }
                grew |= insert_forced(ctx, t, first, second, observed);
            }
        }
        if grew {
            t.solve(horizon);
            if t.inconsistent() {
                let (first, second) = last?;
                let sv = t.toks[first].req.sv;
                return Some(Failure { sv, first, second, bound: None });
            }
        } else if done.len() == before {
            break;
        }
    }
    None
}

/// Adds `y − x ≤ w` to the tree's network, updating its distances; false when it
/// makes a negative cycle.
fn add_edge(t: &mut Tree, x: usize, y: usize, w: i64) -> bool {
    t.edges.push((x, y, w));
    if t.dist[y][x].saturating_add(w) < 0 {
        return false;
    }
    let n = t.dist.len();
    let to_x: Vec<i64> = (0..n).map(|i| t.dist[i][x]).collect();
    let from_y = t.dist[y].clone();
    for (i, &ix) in to_x.iter().enumerate() {
        if ix >= i64::MAX / 8 {
            continue;
        }
        let row = &mut t.dist[i];
        for (j, &yj) in from_y.iter().enumerate() {
            let via = ix + w + yj;
            if yj < i64::MAX / 8 && via < row[j] {
                row[j] = via;
            }
        }
    }
    true
}

/// Puts a token of each value that every path of transitions from `first`'s value to
/// `second`'s takes, and has a synchronization, between the two (unless one is there
/// already); true when it added one.
fn insert_forced(
    ctx: &mut Ctx,
    t: &mut Tree,
    first: usize,
    second: usize,
    observed: &dyn Fn(SvId, ValueId) -> Option<(i64, i64)>,
) -> bool {
    let m = ctx.m;
    let (ra, rb) = (t.toks[first].req.clone(), t.toks[second].req.clone());
    let mut added = false;
    for u in (ctx.mandatory)(ra.sv, ra.value, rb.value) {
        if m.syncs[ra.sv][u].len() != 1 || t.toks.len() >= CAP {
            continue;
        }
        let between = |x: usize| {
            t.toks[x].req.sv == ra.sv
                && t.toks[x].req.value == u
                && t.least(end(first), start(x)) >= 0
                && t.least(end(x), start(second)) >= 0
        };
        if (0..t.toks.len()).filter(|&x| end(x) < t.dist.len()).any(between) {
            continue;
        }
        let req = Req { sv: ra.sv, value: u, args: vec![None; m.params[ra.sv][u].len()] };
        let fact_like = may_be_fact(m, &req);
        let k = t.push(m, TreeTok { req, fact_like }, observed);
        let into = m.gap_lower_bound_at_max(ra.sv, ra.value, u).unwrap_or(0);
        let out = m.gap_lower_bound_at_max(ra.sv, u, rb.value).unwrap_or(0);
        t.edges.push((start(k), end(first), -into));
        t.edges.push((start(second), end(k), -out));
        if !fact_like {
            t.expand(m, k, 1, observed);
        }
        added = true;
    }
    added
}

/// The E0911 diagnostic: the timeline, its tokens in their order, the bound, the
/// horizon.
fn diagnose(ctx: &Ctx, t: &Tree, i: usize, f: &Failure) -> Diagnostic {
    let m = ctx.m;
    let show = |k: usize| show(ctx, t, k);
    let why = match f.bound {
        Some((bound, latest)) if bound > latest => format!(
            "with the cheapest transitions between them, {} after {} ends at {bound} at the earliest, but must end by {latest} (the horizon is {})",
            show(f.second),
            show(f.first),
            m.horizon
        ),
        _ => format!(
            "{} and {} cannot come in either order within the horizon {}",
            show(f.first),
            show(f.second),
            m.horizon
        ),
    };
    report(ctx, t, i, f.sv, why)
}

/// E0911 from the load: timeline `sv`'s tokens end at `bound` at the earliest.
fn diagnose_load(ctx: &Ctx, t: &Tree, i: usize, sv: SvId, bound: i64) -> Diagnostic {
    let why = format!(
        "with the cheapest transitions between them, the last one ends at {bound} at the earliest, past the horizon {}",
        ctx.m.horizon
    );
    report(ctx, t, i, sv, why)
}

/// A token of the network as written (`?` for a free argument).
fn show(ctx: &Ctx, t: &Tree, k: usize) -> String {
    let m = ctx.m;
    let r = &t.toks[k].req;
    let s = &m.domain.state_vars[r.sv];
    let args: Vec<String> = r
        .args
        .iter()
        .enumerate()
        .map(|(j, a)| a.map_or("?".into(), |v| m.show_param(r.sv, r.value, j, v)))
        .collect();
    format!("{}({})", s.values[r.value].name, args.join(", "))
}

fn report(ctx: &Ctx, t: &Tree, i: usize, sv: SvId, why: String) -> Diagnostic {
    let m = ctx.m;
    let e = &m.elements[i];
    let tl = m.domain.state_vars[sv].qualified_name();
    let mut on: Vec<usize> =
        (0..t.toks.len()).filter(|&k| t.toks[k].req.sv == sv && end(k) < t.dist.len()).collect();
    on.sort_by_key(|&k| (t.least(0, start(k)), k));
    let mut list: Vec<String> = Vec::new();
    for k in on {
        let name = show(ctx, t, k);
        if !list.contains(&name) {
            list.push(name);
        }
    }
    Diagnostic::error("E0911", format!("no plan exists: goal `{}` overloads {tl}", e.id))
        .at(e.span, format!("this goal's tokens cannot all fit on {tl} in time"))
        .note(format!(
            "at nature's longest durations {tl} must hold, in this order: {}",
            list.join(", ")
        ))
        .note(why)
        .help("widen the horizon or the values' durations, or ask for fewer tasks")
}
