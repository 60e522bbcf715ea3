//! Lower bounds from the domain: proofs that no plan exists (E0910), before the search,
//! and the same bound on the partial plans of the search.
//!
//! A dynamically controllable plan must hold when nature takes its longest durations,
//! so every bound here is a bound on that run (nature's values at their maximum, the
//! controller's at their minimum; without nature, every value at its minimum). For a
//! goal, its requirement tree ([`tree::Tree`]) gives an *anchor*: a token inside the
//! goal during which the most timelines are known (the GOAC picture's
//! `Camera.TakingPicture`, with the robot `At` the place and the platine `PointingAt`
//! the angles), its *snapshot*. Between two snapshots, each timeline must go from one
//! value to the other by transitions, and a transition every path must take (`GoingTo`
//! between two `At`) holds its synchronization's values on the other timelines
//! throughout (the platine `PointingAt(0, 0)`), so that timeline must go there and back
//! ([`Bounds::gap`]). The goals of one timeline come one after the other, so their
//! anchors do: the last anchor ends at least at the first's bound plus, for each other
//! goal, the least step from any goal to it, and at most at the latest its window
//! allows (the horizon, its `AT` bounds, and the observed windows its targets must lie
//! within).

mod load;
mod tree;

use crate::diagnostic::Diagnostic;
use crate::ir::{Interval, SvId, ValueId};
use crate::planner::model::Model;
use crate::planner::search::Node;
use std::collections::HashMap;
use tree::{Req, Tree, TreeTok, end, req_of, start};

/// One goal of a chain: its anchor's bounds.
#[derive(Clone, Debug)]
struct Goal {
    element: usize,
    /// Its token in the partial plans.
    token: usize,
    anchor: String,
    snapshot: Vec<Req>,
    /// Least end of the anchor from time 0.
    head: i64,
    /// Least (anchor start − goal start), anchor duration, (goal end − anchor end).
    lead: i64,
    dur: i64,
    tail: i64,
    /// Latest end of the anchor and of the goal.
    latest_x: i64,
    latest_end: i64,
    windows: Vec<(SvId, ValueId, i64)>,
}

/// The goals of one timeline that are surely distinct tokens, with the least time
/// between their anchors' ends (`step[a][b]`: `b` after `a`).
#[derive(Clone, Debug)]
struct Chain {
    sv: SvId,
    goals: Vec<Goal>,
    step: Vec<Vec<i64>>,
    /// The least step into each goal from another.
    into: Vec<i64>,
}

/// The chains of a problem, for the refutation and the search's pruning.
#[derive(Clone, Debug, Default)]
pub struct Bounds {
    chains: Vec<Chain>,
}

/// What the bounds need of the model, with caches.
struct Ctx<'m> {
    m: &'m Model,
    waypoints: HashMap<(SvId, ValueId), Vec<Req>>,
    mandatory: HashMap<(SvId, ValueId, ValueId), Vec<ValueId>>,
}

impl Bounds {
    /// The chains of `m`'s goals, on the root partial plan (its observed timelines
    /// complete), and the diagnostic that refutes the problem when a bound exceeds a
    /// window.
    pub fn new(m: &Model, root: &Node) -> (Bounds, Option<Diagnostic>) {
        let observed = |sv: SvId, value: ValueId| {
            let toks = root.toks.iter().filter(|t| t.sv == sv && t.value == value);
            toks.fold(None, |acc: Option<(i64, i64)>, t| {
                let (s, e) =
                    (root.stn.bounds(t.start).lb, root.stn.bounds(t.end).ub.unwrap_or(m.horizon));
                Some(acc.map_or((s, e), |(a, b)| (a.min(s), b.max(e))))
            })
        };
        let mut ctx = Ctx { m, waypoints: HashMap::new(), mandatory: HashMap::new() };
        let init: Vec<Req> = m
            .elements
            .iter()
            .filter(|e| !e.goal && e.start.ub == Some(0))
            .map(|e| Req { sv: e.sv, value: e.value, args: e.args.clone() })
            .collect();
        let mut by_sv: HashMap<SvId, Vec<Goal>> = HashMap::new();
        for (i, e) in m.elements.iter().enumerate().filter(|(_, e)| e.goal) {
            let req = req_of(e);
            let fact_like = !e.mandatory && tree::may_be_fact(m, &req);
            let t = Tree::new(
                m,
                TreeTok { req, fact_like },
                [e.start, e.end, e.duration],
                &observed,
                3,
            );
            let Some(token) = root.toks.iter().position(|t| t.element == Some(i)) else { continue };
            if t.inconsistent() {
                let d = Diagnostic::error("E0910", format!("no plan exists: goal `{}` cannot be met", e.id))
                    .at(e.span, "this goal cannot be met in time")
                    .note("its synchronizations' tokens cannot fit its window at nature's longest durations");
                return (Bounds::default(), Some(d));
            }
            let Some(g) = ctx.goal(&t, i, token, &init) else { continue };
            let chain = by_sv.entry(e.sv).or_default();
            let distinct = |o: &Goal| {
                let oe = &m.elements[o.element];
                (oe.mandatory && e.mandatory) || t.toks[0].req.differs(&req_of(oe))
            };
            if chain.iter().all(distinct) {
                chain.push(g);
            }
        }
        let mut chains: Vec<Chain> =
            by_sv.into_iter().map(|(sv, goals)| ctx.chain(sv, goals)).collect();
        chains.sort_by_key(|c| c.sv);
        let goals: Vec<usize> = (0..m.elements.len())
            .filter(|&i| m.elements[i].goal && root.toks.iter().any(|t| t.element == Some(i)))
            .collect();
        let refuted = chains.iter().find_map(|c| c.refute(m)).or_else(|| {
            let mut mandatory = |sv, a, b| ctx.mandatory(sv, a, b);
            let mut lc = load::Ctx { m, mandatory: &mut mandatory };
            goals.iter().find_map(|&i| load::refute(&mut lc, i, &observed))
        });
        (Bounds { chains }, refuted)
    }

    /// Whether a partial plan may still meet every chain's windows: the goals placed on
    /// their timeline, in their order, each anchor after the one before by its step
    /// (or by the least steps through a goal not yet placed), must end by its window.
    pub fn holds(&self, n: &Node) -> bool {
        let net = n.extremes.first().unwrap_or(&n.stn);
        self.chains.iter().all(|c| {
            let mut goal_of: HashMap<usize, usize> = HashMap::with_capacity(c.goals.len());
            let mut unplaced = Vec::new();
            for (i, g) in c.goals.iter().enumerate() {
                let rep = n.rep(g.token);
                if n.toks[rep].placed {
                    goal_of.insert(rep, i);
                } else {
                    unplaced.push(i);
                }
            }
            let order: Vec<usize> =
                n.seqs[c.sv].iter().filter_map(|t| goal_of.get(t).copied()).collect();
            let via = |a: usize, b: usize| {
                let through = unplaced.iter().map(|&u| c.step[a][u]).min();
                let out = unplaced.iter().map(|&u| c.step[u][b]).min();
                match (through, out) {
                    (Some(x), Some(y)) => c.step[a][b].min(x + y),
                    _ => c.step[a][b],
                }
            };
            let mut at = i64::MIN;
            let mut prev: Option<usize> = None;
            for &i in &order {
                let g = &c.goals[i];
                let tok = &n.toks[n.rep(g.token)];
                let own = g.head.max(net.bounds(tok.start).lb + g.lead + g.dur);
                at = match prev {
                    Some(p) => own.max(at + via(p, i)),
                    None => own,
                };
                let latest = net.bounds(tok.end).ub.unwrap_or(i64::MAX) - g.tail;
                if at > latest.min(g.latest_x) {
                    return false;
                }
                prev = Some(i);
            }
            true
        })
    }
}

impl Ctx<'_> {
    /// A goal's anchor (the token inside it whose snapshot covers the most timelines,
    /// with a positive duration) and its bounds.
    fn goal(&mut self, t: &Tree, element: usize, token: usize, init: &[Req]) -> Option<Goal> {
        let x = (0..t.toks.len())
            .filter(|&x| t.contains(0, x) && t.least(start(x), end(x)) > 0)
            .max_by_key(|&x| (t.snapshot(x).len(), std::cmp::Reverse(x)))?;
        let snapshot = t.snapshot(x);
        let dur = t.least(start(x), end(x));
        let from_init = self.gap(init, &snapshot) + dur;
        let sv = &self.m.domain.state_vars[snapshot[0].sv];
        Some(Goal {
            element,
            token,
            anchor: format!("{}.{}", sv.qualified_name(), sv.values[snapshot[0].value].name),
            head: t.least(0, end(x)).max(from_init),
            lead: t.least(start(0), start(x)),
            dur,
            tail: t.least(end(x), end(0)),
            latest_x: t.most(0, end(x)),
            latest_end: t.most(0, end(0)),
            windows: t.windows.clone(),
            snapshot,
        })
    }

    fn chain(&mut self, sv: SvId, goals: Vec<Goal>) -> Chain {
        let n = goals.len();
        let mut step = vec![vec![0; n]; n];
        for a in 0..n {
            for b in (0..n).filter(|&b| b != a) {
                let (ga, gb) = (&goals[a], &goals[b]);
                let (va, vb) =
                    (self.m.elements[ga.element].value, self.m.elements[gb.element].value);
                let sep = self.m.gap_lower_bound_at_max(sv, va, vb).unwrap_or(0);
                let between = self.gap(&ga.snapshot, &gb.snapshot).max(ga.tail + sep + gb.lead);
                step[a][b] = between + gb.dur;
            }
        }
        let into = (0..n)
            .map(|b| (0..n).filter(|&a| a != b).map(|a| step[a][b]).min().unwrap_or(0))
            .collect();
        Chain { sv, goals, step, into }
    }

    /// The least time from the end of snapshot `a` to the start of snapshot `b`: on
    /// each timeline both know, the transitions from one value to the other, and for
    /// a transition every path takes, the values its synchronization holds on another
    /// timeline throughout it, reached and left there.
    fn gap(&mut self, a: &[Req], b: &[Req]) -> i64 {
        let mut best = 0;
        for ra in a {
            let Some(rb) = b.iter().find(|r| r.sv == ra.sv) else { continue };
            best = best.max(self.dist(ra, rb));
            if !ra.differs(rb) {
                continue;
            }
            for u in self.mandatory(ra.sv, ra.value, rb.value) {
                let du = self.duration(ra.sv, u);
                if du <= 0 || tree::may_be_fact(self.m, &Req { sv: ra.sv, value: u, args: vec![] })
                {
                    continue;
                }
                for w in self.waypoints(ra.sv, u) {
                    let (Some(wa), Some(wb)) =
                        (a.iter().find(|r| r.sv == w.sv), b.iter().find(|r| r.sv == w.sv))
                    else {
                        continue;
                    };
                    best = best.max(self.dist(wa, &w) + du + self.dist(&w, wb));
                }
            }
        }
        best
    }

    /// The least time between a token holding `a` and a later one holding `b` on one
    /// timeline (0 when they may be the same token).
    fn dist(&self, a: &Req, b: &Req) -> i64 {
        if !a.differs(b) {
            return 0;
        }
        self.m.gap_lower_bound_at_max(a.sv, a.value, b.value).unwrap_or(0)
    }

    fn duration(&self, sv: SvId, v: ValueId) -> i64 {
        let d = self.m.domain.state_vars[sv].values[v].duration;
        match d.ub {
            Some(u) if self.m.nature.as_ref().is_some_and(|n| n[sv][v]) => u,
            _ => d.lb,
        }
    }

    /// Values every path of transitions from `a` to `b` (of one step at least) goes
    /// through.
    fn mandatory(&mut self, sv: SvId, a: ValueId, b: ValueId) -> Vec<ValueId> {
        let m = self.m;
        self.mandatory
            .entry((sv, a, b))
            .or_insert_with(|| {
                let n = m.domain.state_vars[sv].values.len();
                let reaches = |avoid: ValueId| {
                    let mut seen = vec![false; n];
                    let mut stack = vec![a];
                    while let Some(v) = stack.pop() {
                        for t in &m.transitions[sv][v] {
                            if t.to == b {
                                return true;
                            }
                            if t.to != avoid && !seen[t.to] {
                                seen[t.to] = true;
                                stack.push(t.to);
                            }
                        }
                    }
                    false
                };
                (0..n).filter(|&u| u != a && u != b && !reaches(u)).collect()
            })
            .clone()
    }

    /// The values a token of `u` holds on other timelines throughout itself (its
    /// synchronization's targets that contain it, when it has one body).
    fn waypoints(&mut self, sv: SvId, u: ValueId) -> Vec<Req> {
        let m = self.m;
        self.waypoints
            .entry((sv, u))
            .or_insert_with(|| {
                let n = m.params[sv][u].len();
                let req = Req { sv, value: u, args: vec![None; n] };
                let any = Interval::ANY_NONNEG;
                let t = Tree::new(m, TreeTok { req, fact_like: false }, [any; 3], &|_, _| None, 0);
                if t.inconsistent() { vec![] } else { t.snapshot(0).into_iter().skip(1).collect() }
            })
            .clone()
    }
}

impl Chain {
    /// E0910 when the chain's goals cannot all end within their windows.
    fn refute(&self, m: &Model) -> Option<Diagnostic> {
        for g in &self.goals {
            if g.head > g.latest_x {
                let e = &m.elements[g.element];
                let d = Diagnostic::error("E0910", format!("no plan exists: goal `{}` cannot be met", e.id))
                    .at(e.span, "this goal cannot be met in time")
                    .note(format!(
                        "at nature's longest durations its {} ends at {} at the earliest and the goal at {}, but the goal must end by {}",
                        g.anchor, g.head, g.head + g.tail, g.latest_end
                    ));
                return Some(self.windows_note(m, g, d));
            }
        }
        let n = self.goals.len();
        if n < 2 {
            return None;
        }
        let sum: i64 = self.into.iter().sum();
        let (first, least) =
            (0..n).map(|f| (f, self.goals[f].head + sum - self.into[f])).min_by_key(|x| x.1)?;
        let last = (0..n).max_by_key(|&g| (self.goals[g].latest_x, std::cmp::Reverse(g)))?;
        let g = &self.goals[last];
        if least <= g.latest_x {
            return None;
        }
        let e = &m.elements[g.element];
        let tail = self.goals.iter().map(|g| g.tail).min().unwrap_or(0);
        let latest = self.goals.iter().map(|g| g.latest_end).max().unwrap_or(m.horizon);
        let steps: Vec<i64> = (0..n).filter(|&i| i != first).map(|i| self.into[i]).collect();
        let (lo, hi) =
            (steps.iter().min().copied().unwrap_or(0), steps.iter().max().copied().unwrap_or(0));
        let each = if lo == hi { format!("{lo} s") } else { format!("{lo} to {hi} s") };
        let tl = m.domain.state_vars[self.sv].qualified_name();
        let others = if n == 2 {
            "the other goal".to_string()
        } else {
            format!("the other {} goals", n - 1)
        };
        let d = Diagnostic::error("E0910", format!("no plan exists: goal `{}` cannot be met", e.id))
            .at(e.span, format!("this goal and {others} on {tl} cannot all be met in time"))
            .note(format!(
                "the {n} goals on {tl} come one after the other: at nature's longest durations the first one's {} ends at {} at the earliest and each next one's {each} later, so the last one ends at {} at the earliest",
                self.goals[first].anchor, self.goals[first].head, least + tail
            ))
            .note(format!("but none of them can end after {latest}"));
        Some(self.windows_note(m, g, d))
    }

    fn windows_note(&self, m: &Model, g: &Goal, d: Diagnostic) -> Diagnostic {
        let mut seen: Vec<String> = Vec::new();
        for &(sv, v, ub) in &g.windows {
            let s = &m.domain.state_vars[sv];
            let w = format!("{}.{} ends by {ub}", s.qualified_name(), s.values[v].name);
            if !seen.contains(&w) {
                seen.push(w);
            }
        }
        let e = &m.elements[g.element];
        let mut text = format!("its window: the horizon {}", m.horizon);
        if let Some(u) = e.end.ub {
            text += &format!(", its `AT` end [{}, {u}]", e.end.lb);
        }
        if !seen.is_empty() {
            text += &format!(", and its synchronizations need the observed {}", seen.join(", "));
        }
        d.note(text).help("widen the windows or the horizon, or ask for fewer goals")
    }
}
