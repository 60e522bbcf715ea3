//! Dynamic controllability by Morris's algorithm ("Dynamic controllability and
//! dispatchability relationships", CPAIOR 2014), O(n³).
//!
//! The labelled distance graph has the requirement edges, and for each contingent
//! link `(A, l, u, C)` the ordinary edges `A→C: u`, `C→A: −l`, the lower-case edge
//! `A→C: c:l` and the upper-case edge `C→A: C:−u`. A *negative node* has a negative
//! incoming edge. For each negative node (the source) a backward Dijkstra runs from
//! its negative in-edges over non-negative edges only, stopping at nodes whose
//! distance reaches 0 (those get a new non-negative edge to the source). A negative
//! node met on the way is processed first (recursively); meeting a node whose call is
//! still open closes a semi-reducible negative cycle: the network is not DC. The
//! lower-case edge of the link whose upper-case edge started a search is suppressed
//! (each upper-case in-edge gets a search of its own, so that suppression is exact;
//! chained links, a contingent point that activates another link, need nothing else).
//!
//! The searches also yield the constraints a dispatcher needs: every node met at a
//! negative distance `d` from the source gives `source − node ≤ d` (the node follows
//! the source), or, in the search of an upper-case edge of link `C`, a *wait*: the
//! node follows the source by `−d` unless `C` has happened.

use super::network::{Link, Network, Point};
use std::collections::HashMap;

use super::search::{Dijkstra, EdgeId, NONE};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    /// A requirement of the network (index).
    Requirement(usize),
    /// The ordinary upper (`A→C: u`) or lower (`C→A: −l`) bound of a link.
    /// `true` for the upper bound.
    LinkBound(usize, bool),
    /// `A→C: c:l`.
    Lower(usize),
    /// `C→A: C:−u`.
    Upper(usize),
    /// Added by a search; its path is in `derived`.
    Derived,
}

#[derive(Clone, Copy, Debug)]
struct Edge {
    from: Point,
    to: Point,
    weight: i64,
    kind: Kind,
}

/// One edge of a negative cycle, as the network has it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum CycleEdge {
    /// `to − from ≤ weight` from requirement `index`.
    Requirement { index: usize, from: Point, to: Point, weight: i64 },
    /// Nature ends link `link` as early as it may (`C − A ≥ l`), or as late (`C − A ≤ u`):
    /// `late` is the upper-case side.
    Link { link: usize, late: bool, labelled: bool },
}

/// Evidence of non-controllability: a semi-reducible negative cycle.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct NotDc {
    /// The cycle's original edges in order (derived edges expanded).
    pub edges: Vec<CycleEdge>,
    /// The total weight of the cycle as found (negative).
    pub weight: i64,
}

/// `point − activation ≥ delay` unless the link's contingent point has happened.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Wait {
    pub point: Point,
    pub link: usize,
    pub delay: i64,
}

/// A DC network made dispatchable: `edges` are `(from, to, w)` meaning `to − from ≤ w`
/// (the requirements, the links' bounds and the derived constraints), `waits` the
/// conditional ones. Serialised as the `dispatchable` member of the controller's JSON
/// (`tgac solve --strategy FILE.json`), so an executive can rebuild the dispatcher.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Dispatchable {
    pub points: usize,
    pub links: Vec<(Point, Point, i64, i64)>,
    pub edges: Vec<(Point, Point, i64)>,
    pub waits: Vec<Wait>,
}

/// The verdict of [`check`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Check {
    Controllable(Dispatchable),
    NotControllable(NotDc),
}

/// Decides dynamic controllability of `net` (which must pass [`Network::validate`]).
pub fn check(net: &Network) -> Check {
    let mut g = Graph::new(net);
    match g.run() {
        Ok(()) => Check::Controllable(g.dispatchable(net)),
        Err(cycle) => Check::NotControllable(cycle),
    }
}

struct Graph {
    n: usize,
    edges: Vec<Edge>,
    /// Path (edge ids, from the edge's `from` towards its `to`) of each derived edge.
    derived: HashMap<EdgeId, Vec<EdgeId>>,
    in_edges: Vec<Vec<EdgeId>>,
    /// Derived edge from `.0` to `.1`, to keep one per pair.
    by_pair: HashMap<(Point, Point), EdgeId>,
    negative: Vec<bool>,
    done: Vec<bool>,
    on_stack: Vec<bool>,
    /// Constraints for the dispatcher: `(node, source, d)`: `source − node ≤ d < 0`.
    follows: HashMap<(Point, Point), i64>,
    waits: HashMap<(Point, usize), i64>,
    pool: Vec<Search>,
}

/// One backward search (one frame of Morris's recursion).
struct Search {
    source: Point,
    /// Initial edges still to search from: one search for all negative ordinary
    /// in-edges, one per upper-case in-edge.
    runs: Vec<Option<EdgeId>>,
    /// The upper-case edge whose search this is, if any.
    upper: Option<(EdgeId, usize)>,
    /// Distances to the source, and the edge towards it (`via`, marked by
    /// [`SETTLED`] once settled).
    state: Dijkstra,
    /// A negative node whose own search is running; its in-edges are expanded after.
    resume: Option<Point>,
}

impl Graph {
    fn new(net: &Network) -> Graph {
        let n = net.points.len();
        let mut edges = Vec::new();
        for (i, r) in net.requirements.iter().enumerate() {
            edges.push(Edge {
                from: r.from,
                to: r.to,
                weight: r.weight,
                kind: Kind::Requirement(i),
            });
        }
        for (k, l) in net.links.iter().enumerate() {
            let Link { activation: a, contingent: c, lower, upper, .. } = *l;
            edges.push(Edge { from: a, to: c, weight: upper, kind: Kind::LinkBound(k, true) });
            edges.push(Edge { from: c, to: a, weight: -lower, kind: Kind::LinkBound(k, false) });
            edges.push(Edge { from: a, to: c, weight: lower, kind: Kind::Lower(k) });
            edges.push(Edge { from: c, to: a, weight: -upper, kind: Kind::Upper(k) });
        }
        let mut in_edges = vec![Vec::new(); n];
        let mut negative = vec![false; n];
        for (i, e) in edges.iter().enumerate() {
            in_edges[e.to].push(i);
            negative[e.to] |= e.weight < 0;
        }
        Graph {
            n,
            edges,
            derived: HashMap::new(),
            in_edges,
            by_pair: HashMap::new(),
            negative,
            done: vec![false; n],
            on_stack: vec![false; n],
            follows: HashMap::new(),
            waits: HashMap::new(),
            pool: Vec::new(),
        }
    }

    fn run(&mut self) -> Result<(), NotDc> {
        for s in 0..self.n {
            if self.negative[s] && !self.done[s] {
                self.process(s)?;
            }
        }
        Ok(())
    }

    fn search(&mut self, source: Point) -> Search {
        let mut s = self.pool.pop().unwrap_or_else(|| Search {
            source,
            runs: Vec::new(),
            upper: None,
            state: Dijkstra::new(self.n),
            resume: None,
        });
        s.source = source;
        s.runs.clear();
        s.runs.push(None);
        for &e in &self.in_edges[source] {
            if matches!(self.edges[e].kind, Kind::Upper(_)) {
                s.runs.push(Some(e));
            }
        }
        s
    }

    fn recycle(&mut self, mut s: Search) {
        s.reset();
        self.pool.push(s);
    }

    /// Morris's `DCbackprop(source)`, with an explicit stack of searches.
    fn process(&mut self, root: Point) -> Result<(), NotDc> {
        let mut stack = vec![self.search(root)];
        self.on_stack[root] = true;
        while let Some(top) = stack.last_mut() {
            if let Some(u) = top.resume.take() {
                self.expand(top, u);
                continue;
            }
            let Some(u) = self.next_node(top) else {
                let s = stack.pop().expect("top");
                self.on_stack[s.source] = false;
                self.done[s.source] = true;
                self.recycle(s);
                continue;
            };
            let d = top.state.dist[u];
            self.record(top, u, d);
            if d >= 0 {
                continue;
            }
            if self.negative[u] && !self.done[u] {
                if self.on_stack[u] {
                    return Err(self.cycle(&stack, u));
                }
                top.resume = Some(u);
                let child = self.search(u);
                self.on_stack[u] = true;
                stack.push(child);
                continue;
            }
            self.expand(stack.last_mut().expect("top"), u);
        }
        Ok(())
    }

    /// The next node of the current search, starting the next run when one ends.
    fn next_node(&self, s: &mut Search) -> Option<Point> {
        loop {
            while let Some((d, u)) = s.state.pop() {
                if d == s.state.dist[u] && !s.settled(u) {
                    s.pred_settle(u);
                    return Some(u);
                }
            }
            let run = s.runs.pop()?;
            s.reset();
            s.upper = None;
            match run {
                Some(e) => {
                    let Kind::Upper(k) = self.edges[e].kind else { unreachable!("upper") };
                    s.upper = Some((e, k));
                    s.state.relax(self.edges[e].from, self.edges[e].weight, e);
                }
                None => {
                    for &e in &self.in_edges[s.source] {
                        let edge = &self.edges[e];
                        if edge.weight < 0 && !matches!(edge.kind, Kind::Upper(_)) {
                            s.state.relax(edge.from, edge.weight, e);
                        }
                    }
                }
            }
        }
    }

    /// What reaching `u` at distance `d` from the search's source means: a new
    /// non-negative edge (`d ≥ 0`), or a constraint for the dispatcher.
    fn record(&mut self, s: &Search, u: Point, d: i64) {
        if u == s.source {
            return;
        }
        if d >= 0 {
            self.add_derived(s, u, d);
            return;
        }
        match s.upper {
            Some((_, k)) => {
                let w = self.waits.entry((u, k)).or_insert(-d);
                *w = (*w).max(-d);
            }
            None => {
                let w = self.follows.entry((u, s.source)).or_insert(d);
                *w = (*w).min(d);
            }
        }
    }

    fn add_derived(&mut self, s: &Search, u: Point, d: i64) {
        let path = s.path(u, &self.edges);
        match self.by_pair.get(&(u, s.source)) {
            Some(&e) if self.edges[e].weight <= d => {}
            Some(&e) => {
                self.edges[e].weight = d;
                self.derived.insert(e, path);
            }
            None => {
                let e = self.edges.len();
                self.edges.push(Edge { from: u, to: s.source, weight: d, kind: Kind::Derived });
                self.in_edges[s.source].push(e);
                self.by_pair.insert((u, s.source), e);
                self.derived.insert(e, path);
            }
        }
    }

    /// Relaxes the non-negative, unsuppressed in-edges of `u`.
    fn expand(&self, s: &mut Search, u: Point) {
        let d = s.state.dist[u];
        for &e in &self.in_edges[u] {
            let edge = &self.edges[e];
            if edge.weight < 0 {
                continue;
            }
            if let (Kind::Lower(k), Some((_, j))) = (edge.kind, s.upper)
                && k == j
            {
                continue;
            }
            s.state.relax(edge.from, d + edge.weight, e);
        }
    }

    /// The cycle closed when the search on top meets `u`, whose search is open below.
    fn cycle(&self, stack: &[Search], u: Point) -> NotDc {
        let start = stack.iter().position(|s| s.source == u).expect("u is on the stack");
        let mut ids = Vec::new();
        let mut at = u;
        for s in stack[start..].iter().rev() {
            ids.extend(s.path(at, &self.edges));
            at = s.source;
        }
        let weight = ids.iter().map(|&e| self.edges[e].weight).sum();
        let mut edges = Vec::new();
        let mut budget = 10_000usize;
        for e in ids {
            self.expand_edge(e, &mut edges, &mut budget);
        }
        NotDc { edges, weight }
    }

    fn expand_edge(&self, e: EdgeId, out: &mut Vec<CycleEdge>, budget: &mut usize) {
        if *budget == 0 {
            return;
        }
        *budget -= 1;
        let edge = self.edges[e];
        match edge.kind {
            Kind::Requirement(index) => out.push(CycleEdge::Requirement {
                index,
                from: edge.from,
                to: edge.to,
                weight: edge.weight,
            }),
            Kind::LinkBound(link, late) => {
                out.push(CycleEdge::Link { link, late, labelled: false })
            }
            Kind::Lower(link) => out.push(CycleEdge::Link { link, late: false, labelled: true }),
            Kind::Upper(link) => out.push(CycleEdge::Link { link, late: true, labelled: true }),
            Kind::Derived => {
                for &p in &self.derived[&e] {
                    self.expand_edge(p, out, budget);
                }
            }
        }
    }

    fn dispatchable(&self, net: &Network) -> Dispatchable {
        let mut edges: Vec<(Point, Point, i64)> = self
            .edges
            .iter()
            .filter(|e| !matches!(e.kind, Kind::Lower(_) | Kind::Upper(_)))
            .map(|e| (e.from, e.to, e.weight))
            .collect();
        edges.extend(self.follows.iter().map(|(&(u, s), &d)| (u, s, d)));
        edges.sort_unstable();
        edges.dedup_by(|a, b| a.0 == b.0 && a.1 == b.1);
        let mut waits: Vec<Wait> =
            self.waits.iter().map(|(&(point, link), &delay)| Wait { point, link, delay }).collect();
        waits.sort_unstable_by_key(|w| (w.point, w.link));
        Dispatchable {
            points: self.n,
            links: net
                .links
                .iter()
                .map(|l| (l.activation, l.contingent, l.lower, l.upper))
                .collect(),
            edges,
            waits,
        }
    }
}

impl Search {
    fn reset(&mut self) {
        self.state.reset();
        self.resume = None;
    }

    /// Settled nodes are marked by a set high bit in `pred`.
    fn settled(&self, u: Point) -> bool {
        self.state.via[u] != NONE && self.state.via[u] & SETTLED != 0
    }

    fn pred_settle(&mut self, u: Point) {
        self.state.via[u] |= SETTLED;
    }

    /// Edge ids from `u` to the source (following predecessors).
    fn path(&self, mut u: Point, edges: &[Edge]) -> Vec<EdgeId> {
        let mut p = Vec::new();
        while self.state.via[u] != NONE && p.len() <= self.state.dist.len() {
            let e = self.state.via[u] & !SETTLED;
            p.push(e);
            u = edges[e].to;
            if u == self.source {
                break;
            }
        }
        p
    }
}

const SETTLED: usize = 1 << (usize::BITS - 2);
