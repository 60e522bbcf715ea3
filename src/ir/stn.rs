//! The plan as a simple temporal network with contingent links: time points,
//! requirement constraints and contingent durations, propagated to tightened bounds;
//! an inconsistency is explained by the negative cycle that causes it.
//!
//! Time points are the origin `Z` (time 0), the end of every token, and the start of
//! every token the plan does not join to the token before it (a *free start*: an
//! unallocated interval may lie before it); the start of a joined token is the end of
//! the previous token of its timeline, or `Z` for the first.
//! Constraints are `lb ≤ to − from ≤ ub`:
//! - the end bound of a token (`Z → end`), and the horizon on the last end of a timeline;
//! - `start − end of the previous token ≥ 0` for a free start (the timeline's order);
//! - the duration of a controllable token (`start → end`), a requirement;
//! - the duration of an uncontrollable token, a *contingent link*: the value's duration
//!   in the domain when known, else the plan's; a tighter plan bound is also a requirement;
//! - the point constraints of every relation.
//!
//! [`Stn::propagate`] checks consistency (contingent links taken as requirements, so
//! this is consistency, not controllability) with Bellman–Ford on the distance graph,
//! then tightens the bounds with Johnson's reweighting and Dijkstra.
//!
//! This module knows only the IR: the network of a plan checked against its domain is
//! built by the plan stage (`Stn::from_plan`, in `plan::network`), with the methods
//! [`Stn::new`], [`Stn::add_token`], [`Stn::require`] and [`Stn::add_relations`].

use crate::diagnostic::{CodeInfo, Diagnostic};
use crate::ir::{Interval, Plan, TokenPoint};
use crate::source::Origin;
use std::cmp::Reverse;
use std::collections::BinaryHeap;

/// Index of a time point; [`Stn::ZERO`] is time 0.
pub type PointId = usize;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ConstraintKind {
    /// Must hold; the executive is responsible.
    Requirement,
    /// The duration of an uncontrollable token: nature picks it in the bounds.
    Contingent,
}

/// `bounds.lb ≤ to − from ≤ bounds.ub`, with where it comes from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct StnConstraint {
    pub from: PointId,
    pub to: PointId,
    pub bounds: Interval,
    pub kind: ConstraintKind,
    /// The source of the constraint (a token, a relation, the horizon).
    pub origin: Origin,
    /// The token whose duration this is, for duration constraints.
    pub token: Option<usize>,
    /// The plan relation this constraint comes from (index in `Plan::relations`).
    pub relation: Option<usize>,
    /// `Some(token)` for `start of token − end of the token before it ≥ 0` (or
    /// `start − time 0 ≥ 0` for a first token): the order of a timeline where an
    /// unallocated interval may lie before `token` (see `docs/plans.md`).
    pub gap: Option<usize>,
    /// How the source names `from` and `to` ("start of pm 8" where the point is also
    /// "end of pm 7").
    pub names: (String, String),
}

/// A simple temporal network with contingent links, built from a plan.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Stn {
    /// Names of the time points ("time 0", "end of pm 5").
    pub points: Vec<String>,
    pub constraints: Vec<StnConstraint>,
    start_of: Vec<PointId>,
    end_of: Vec<PointId>,
}

/// Tightened bounds of every token (global order), relative to time 0 for
/// starts and ends.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Tightened {
    pub start: Vec<Interval>,
    pub end: Vec<Interval>,
    pub duration: Vec<Interval>,
}

/// One edge of the distance graph: `to − from ≤ weight`, from the upper (`upper`)
/// or the lower side of constraint `constraint`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Edge {
    pub from: PointId,
    pub to: PointId,
    pub weight: i64,
    pub constraint: usize,
    pub upper: bool,
}

/// A cycle of negative total weight in the distance graph: the constraints on it
/// cannot hold together.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct NegativeCycle {
    /// The edges in cycle order (each one's `to` is the next one's `from`).
    pub edges: Vec<Edge>,
    pub weight: i64,
}

impl Default for Stn {
    fn default() -> Stn {
        Stn::new()
    }
}

impl Stn {
    pub const ZERO: PointId = 0;

    /// An empty network: the origin alone.
    pub fn new() -> Stn {
        Stn {
            points: vec!["time 0".into()],
            constraints: Vec::new(),
            start_of: Vec::new(),
            end_of: Vec::new(),
        }
    }

    /// A new time point named `name`.
    pub fn add_point(&mut self, name: impl Into<String>) -> PointId {
        self.points.push(name.into());
        self.points.len() - 1
    }

    /// Declares the start and end points of the next token (global order).
    pub fn add_token_points(&mut self, start: PointId, end: PointId) -> usize {
        self.start_of.push(start);
        self.end_of.push(end);
        self.end_of.len() - 1
    }

    /// The end point of token `g` (starting at `start`), its end bound and its
    /// duration: a requirement, or a contingent link with bound `contingent` (plus
    /// the plan's bound as a requirement when it differs). Returns the end point.
    pub fn add_token(
        &mut self,
        plan: &Plan,
        g: usize,
        start: PointId,
        contingent: Option<Interval>,
    ) -> PointId {
        let (tl, k) = plan.token_at(g).expect("a token of the plan");
        let token = &plan.timelines[tl].tokens[k];
        let name = token_name(plan, g);
        let end = self.add_point(format!("end of {name}"));
        self.add_token_points(start, end);
        let origin = |what: String| Origin { span: token.origin.span, what };
        self.require(Stn::ZERO, end, token.end, origin(format!("end of {name}")), None);
        let what = format!("duration of {name}");
        if let Some(bounds) = contingent {
            self.constraints.push(StnConstraint {
                from: start,
                to: end,
                bounds: within_limit(bounds),
                kind: ConstraintKind::Contingent,
                origin: origin(format!("{what} (nature's)")),
                token: Some(g),
                relation: None,
                gap: None,
                names: (String::new(), self.points[end].clone()),
            });
            if bounds == token.duration {
                return end;
            }
        }
        self.require(start, end, token.duration, origin(what), Some(g));
        end
    }

    /// The point constraints of every relation of `plan`.
    pub fn add_relations(&mut self, plan: &Plan) {
        for (ri, r) in plan.relations.iter().enumerate() {
            for c in &r.constraints {
                let (Some(from), Some(to)) = (self.point(c.from), self.point(c.to)) else {
                    continue;
                };
                self.require(from, to, c.bounds, r.origin.clone(), None);
                let last = self.constraints.last_mut().expect("just pushed");
                last.names = (point_name(plan, c.from), point_name(plan, c.to));
                last.relation = Some(ri);
            }
        }
    }

    /// A requirement `bounds.lb ≤ to − from ≤ bounds.ub`.
    pub fn require(
        &mut self,
        from: PointId,
        to: PointId,
        bounds: Interval,
        origin: Origin,
        token: Option<usize>,
    ) {
        let names = (self.points[from].clone(), self.points[to].clone());
        self.constraints.push(StnConstraint {
            from,
            to,
            bounds,
            kind: ConstraintKind::Requirement,
            origin,
            token,
            relation: None,
            gap: None,
            names,
        });
    }

    /// The point of a token end; `None` for an index the plan does not have.
    pub fn point(&self, p: TokenPoint) -> Option<PointId> {
        match p {
            TokenPoint::Zero => Some(Stn::ZERO),
            TokenPoint::Start(t) => self.start_of.get(t).copied(),
            TokenPoint::End(t) => self.end_of.get(t).copied(),
        }
    }

    pub fn start(&self, token: usize) -> PointId {
        self.start_of[token]
    }

    pub fn end(&self, token: usize) -> PointId {
        self.end_of[token]
    }

    /// The contingent links (uncontrollable durations).
    pub fn contingent_links(&self) -> impl Iterator<Item = &StnConstraint> {
        self.constraints.iter().filter(|c| c.kind == ConstraintKind::Contingent)
    }

    /// The distance graph: `to − from ≤ ub` and `from − to ≤ −lb` for every constraint.
    pub fn edges(&self) -> Vec<Edge> {
        let mut edges = Vec::new();
        for (i, c) in self.constraints.iter().enumerate() {
            if let Some(u) = c.bounds.ub {
                edges.push(Edge { from: c.from, to: c.to, weight: u, constraint: i, upper: true });
            }
            edges.push(Edge {
                from: c.to,
                to: c.from,
                weight: -c.bounds.lb,
                constraint: i,
                upper: false,
            });
        }
        edges
    }

    /// Consistency (every contingent link taken as a requirement) and tightened bounds.
    pub fn propagate(&self) -> Result<Tightened, NegativeCycle> {
        let edges = self.edges();
        let potential = bellman_ford(self.points.len(), &edges)?;
        let graph = Graph::new(self.points.len(), &edges, &potential);
        let n_tokens = self.end_of.len();
        let from_zero = graph.dijkstra(Stn::ZERO, false);
        let to_zero = graph.dijkstra(Stn::ZERO, true);
        let point =
            |p: PointId| Interval::new(to_zero[p].map_or(0, |d| d.saturating_neg()), from_zero[p]);
        let mut tight = Tightened {
            start: (0..n_tokens).map(|t| point(self.start_of[t])).collect(),
            end: (0..n_tokens).map(|t| point(self.end_of[t])).collect(),
            duration: vec![Interval::ANY_NONNEG; n_tokens],
        };
        for t in 0..n_tokens {
            let (s, e) = (self.start_of[t], self.end_of[t]);
            let lb = graph.distance(e, s).map_or(0, |d| d.saturating_neg());
            tight.duration[t] = Interval::new(lb, graph.distance(s, e));
        }
        Ok(tight)
    }
}

/// Bounds beyond this magnitude are read as unbounded (upper) or clamped (lower), so
/// that path lengths cannot overflow (planners print "infinity" as a huge number).
pub const LIMIT: i64 = 1 << 50;

fn within_limit(b: Interval) -> Interval {
    Interval::new(b.lb.clamp(-LIMIT, LIMIT), b.ub.filter(|u| *u <= LIMIT).map(|u| u.max(-LIMIT)))
}

/// "time 0", "start of pm 8", "end of pm 8".
pub fn point_name(plan: &Plan, p: TokenPoint) -> String {
    match p {
        TokenPoint::Zero => "time 0".into(),
        TokenPoint::Start(t) => format!("start of {}", token_name(plan, t)),
        TokenPoint::End(t) => format!("end of {}", token_name(plan, t)),
    }
}

/// "pm 5" for PLATINUm's numbered tokens, the id itself for named ones.
pub fn token_name(plan: &Plan, token: usize) -> String {
    let Some((tl, k)) = plan.token_at(token) else {
        return match plan.resource_token_at(token) {
            Some((r, k)) => plan.resources[r].tokens[k].id.clone(),
            None => format!("token #{token}"),
        };
    };
    let id = &plan.timelines[tl].tokens[k].id;
    if id.chars().all(|c| c.is_ascii_digit()) {
        format!("{} {id}", plan.timelines[tl].name)
    } else {
        id.clone()
    }
}

/// Shortest distances from a virtual source joined to every point by 0-weight
/// edges (Johnson's potentials), or the negative cycle that prevents them.
fn bellman_ford(n: usize, edges: &[Edge]) -> Result<Vec<i64>, NegativeCycle> {
    let mut dist = vec![0i64; n];
    let mut pred: Vec<Option<usize>> = vec![None; n];
    let mut last_relaxed = None;
    for _ in 0..=n {
        last_relaxed = None;
        for (i, e) in edges.iter().enumerate() {
            let d = dist[e.from].saturating_add(e.weight);
            if d < dist[e.to] {
                dist[e.to] = d;
                pred[e.to] = Some(i);
                last_relaxed = Some(e.to);
            }
        }
        if last_relaxed.is_none() {
            return Ok(dist);
        }
    }
    let mut v = last_relaxed.expect("still relaxing after n rounds");
    for _ in 0..n {
        v = edges[pred[v].expect("relaxed points have a predecessor")].from;
    }
    Err(cycle_through(v, edges, &pred))
}

fn cycle_through(v: PointId, edges: &[Edge], pred: &[Option<usize>]) -> NegativeCycle {
    let mut cycle = Vec::new();
    let mut u = v;
    loop {
        let e = edges[pred[u].expect("points on the cycle have a predecessor")];
        cycle.push(e);
        u = e.from;
        if u == v {
            break;
        }
    }
    cycle.reverse();
    let weight = cycle.iter().fold(0i64, |w, e| w.saturating_add(e.weight));
    NegativeCycle { edges: cycle, weight }
}

impl NegativeCycle {
    /// The cycle rotated to start at its most telling constraint: the first relation
    /// (lowest constraint index), else the first constraint of the plan on it.
    fn rotated(&self, stn: &Stn) -> Vec<Edge> {
        let key = |e: &Edge| (stn.constraints[e.constraint].relation.is_none(), e.constraint);
        let first = (0..self.edges.len()).min_by_key(|&i| key(&self.edges[i])).unwrap_or(0);
        let mut edges = self.edges.clone();
        edges.rotate_left(first);
        edges
    }
}

/// Distances from (or to) one point; `None` is unreachable (+INF).
type Distances = Vec<Option<i64>>;

/// Adjacency lists with Johnson-reweighted (non-negative) weights.
struct Graph {
    forward: Vec<Vec<(PointId, i64)>>,
    backward: Vec<Vec<(PointId, i64)>>,
    potential: Vec<i64>,
}

impl Graph {
    fn new(n: usize, edges: &[Edge], potential: &[i64]) -> Graph {
        let mut forward = vec![Vec::new(); n];
        let mut backward = vec![Vec::new(); n];
        for e in edges {
            // Saturating, as the potentials are: bounds near 2^63 (a duration of
            // 5.7e18 in a plan of horizon 128) overflowed here.
            let w = e.weight.saturating_add(potential[e.from]).saturating_sub(potential[e.to]);
            forward[e.from].push((e.to, w));
            backward[e.to].push((e.from, w));
        }
        Graph { forward, backward, potential: potential.to_vec() }
    }

    /// The true distance from `from` to `to` (`None`: unreachable), searching only
    /// until `to` is settled.
    fn distance(&self, from: PointId, to: PointId) -> Option<i64> {
        let mut dist: Vec<Option<i64>> = vec![None; self.forward.len()];
        let mut heap = BinaryHeap::new();
        dist[from] = Some(0);
        heap.push(Reverse((0i64, from)));
        while let Some(Reverse((d, u))) = heap.pop() {
            if u == to {
                return Some(
                    d.saturating_sub(self.potential[from]).saturating_add(self.potential[to]),
                );
            }
            if dist[u].is_some_and(|best| d > best) {
                continue;
            }
            for &(v, w) in &self.forward[u] {
                let nd = d.saturating_add(w);
                if dist[v].is_none_or(|best| nd < best) {
                    dist[v] = Some(nd);
                    heap.push(Reverse((nd, v)));
                }
            }
        }
        None
    }

    /// True distances from `source` (or to it, when `reverse`); `None` when unreachable.
    fn dijkstra(&self, source: PointId, reverse: bool) -> Distances {
        let adj = if reverse { &self.backward } else { &self.forward };
        let mut dist: Vec<Option<i64>> = vec![None; adj.len()];
        let mut heap = BinaryHeap::new();
        dist[source] = Some(0);
        heap.push(Reverse((0i64, source)));
        while let Some(Reverse((d, u))) = heap.pop() {
            if dist[u].is_some_and(|best| d > best) {
                continue;
            }
            for &(v, w) in &adj[u] {
                let nd = d.saturating_add(w);
                if dist[v].is_none_or(|best| nd < best) {
                    dist[v] = Some(nd);
                    heap.push(Reverse((nd, v)));
                }
            }
        }
        let p = &self.potential;
        dist.iter()
            .enumerate()
            .map(|(v, d)| {
                d.map(|d| {
                    if reverse {
                        d.saturating_sub(p[v]).saturating_add(p[source])
                    } else {
                        d.saturating_sub(p[source]).saturating_add(p[v])
                    }
                })
            })
            .collect()
    }
}

impl NegativeCycle {
    /// The constraints of the cycle, labelled on their sources (constraints of one
    /// source share a label; `None`: no span), most telling first.
    pub fn labels(&self, stn: &Stn) -> Vec<(Option<crate::source::Span>, String)> {
        let mut labels: Vec<(Option<crate::source::Span>, String)> = Vec::new();
        for e in &self.rotated(stn) {
            let c = &stn.constraints[e.constraint];
            let edge = edge_text(c, e.upper);
            let text = if edge.starts_with(&c.origin.what) {
                edge
            } else {
                format!("{}: {edge}", c.origin.what)
            };
            match labels.iter_mut().find(|(s, _)| s.is_some() && *s == c.origin.span) {
                Some((_, l)) => {
                    l.push_str("; ");
                    l.push_str(&text);
                }
                None => labels.push((c.origin.span, text)),
            }
        }
        labels
    }

    /// The cycle as text: "end of pm 1 ≥ 30, duration of pm 2 = 20, ...".
    pub fn chain(&self, stn: &Stn) -> String {
        let edges = self.rotated(stn);
        let chain: Vec<String> =
            edges.iter().map(|e| edge_text(&stn.constraints[e.constraint], e.upper)).collect();
        chain.join(", ")
    }

    /// The E0401 diagnostic: every constraint of the cycle labelled on its source.
    pub fn diagnostic(&self, stn: &Stn) -> Diagnostic {
        let mut d = Diagnostic::error("E0401", "the plan's temporal constraints cannot all hold");
        let mut primary = true;
        for (span, text) in &self.labels(stn) {
            match span {
                Some(s) if primary => {
                    d = d.at(*s, text.clone());
                    primary = false;
                }
                Some(s) => d = d.also(*s, text.clone()),
                None => d = d.note(text.clone()),
            }
        }
        d.note(format!(
            "together they form a cycle of total weight {}: {}",
            self.weight,
            self.chain(stn)
        ))
        .note(
            "a token joined to the one before it on its timeline starts where that one ends; \
             another starts after it (docs/plans.md, timeline reading)",
        )
        .help("widen one of these bounds or drop one of these relations")
    }
}

/// "end of pm 5 ≤ 40", "duration of pm 5 ≥ 10", "start of pm 8 − end of pm 5 ≤ 50".
fn edge_text(c: &StnConstraint, upper: bool) -> String {
    let (from, to) = &c.names;
    let lhs = match c.token {
        Some(_) => to.replacen("end of", "duration of", 1),
        None if c.from == Stn::ZERO => to.clone(),
        None => format!("{to} − {from}"),
    };
    match (upper, c.bounds.ub) {
        (true, Some(u)) if u == c.bounds.lb => format!("{lhs} = {u}"),
        (false, Some(u)) if u == c.bounds.lb => format!("{lhs} = {u}"),
        (true, Some(u)) => format!("{lhs} ≤ {u}"),
        (true, None) => format!("{lhs} ≤ +INF"),
        (false, _) => format!("{lhs} ≥ {}", c.bounds.lb),
    }
}

/// Codes of the temporal-network checks.
pub const CODES: &[CodeInfo] = &[CodeInfo {
    code: "E0401",
    title: "the plan's temporal constraints are inconsistent",
    explanation: "The plan's time points (time 0, the ends of all tokens, and the starts of \
                  the tokens not joined to the one before them; a joined token starts where \
                  the previous one of its timeline ends) and its constraints (end bounds, \
                  duration bounds, the horizon, the relations) have no solution, even with \
                  nature's durations chosen freely in their bounds. The constraints listed form \
                  a cycle whose bounds add up to a negative number: going around it, a time \
                  point would have to come before itself. Widen one of the bounds or drop one \
                  of the relations.",
}];

#[cfg(test)]
mod tests {
    use super::*;

    fn edge(from: usize, to: usize, weight: i64) -> Edge {
        Edge { from, to, weight, constraint: 0, upper: true }
    }

    #[test]
    fn bellman_ford_finds_the_negative_cycle() {
        let edges = vec![edge(0, 1, 5), edge(1, 2, -3), edge(2, 1, 1), edge(2, 3, 1)];
        let cycle = bellman_ford(4, &edges).unwrap_err();
        assert_eq!(cycle.weight, -2);
        assert_eq!(cycle.edges.len(), 2);
        for w in cycle.edges.windows(2) {
            assert_eq!(w[0].to, w[1].from);
        }
        assert_eq!(cycle.edges.last().unwrap().to, cycle.edges[0].from);
    }

    #[test]
    fn dijkstra_undoes_the_reweighting() {
        let edges = vec![edge(0, 1, 5), edge(1, 0, -2), edge(1, 2, 3), edge(2, 1, -1)];
        let p = bellman_ford(3, &edges).unwrap();
        let g = Graph::new(3, &edges, &p);
        assert_eq!(g.dijkstra(0, false), vec![Some(0), Some(5), Some(8)]);
        assert_eq!(g.dijkstra(0, true), vec![Some(0), Some(-2), Some(-3)]);
        assert_eq!(g.distance(0, 2), Some(8));
        assert_eq!(g.distance(2, 0), Some(-3));
    }
}
