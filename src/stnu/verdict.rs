//! The dynamic-controllability verdict alone, without the dispatchable network:
//! Morris 2014's backpropagation from the upper-case edges only, over a potential
//! function, so that no other edge is derived.
//!
//! Morris's algorithm (`super::dc`) searches backwards from every negative node
//! over non-negative edges, and derives an edge `u→S: d ≥ 0` wherever a search
//! stops, so that later searches can cross the negative edges it summarises. On
//! networks where most nodes are negative that is `n²` derived edges. Here the graph
//! `P` holds the requirements, the links' ordinary bounds, the lower-case edges
//! `A→C: l` and the derived edges; a potential function `h` of `P` (queue-based
//! Bellman–Ford, kept up to date as edges are derived) makes every reduced weight
//! `w + h(u) − h(v)` non-negative, so a Dijkstra crosses negative edges directly.
//! Then only the upper-case edges need searches: for link `k = (A, l, u, C)` a
//! backward search from `C` at `−u` expands the nodes at a negative distance from
//! `A` over `P`'s edges (not the link's own lower-case edge: Morris's suppression)
//! and stops at the nodes at `d ≥ 0`, each giving the label-removed edge `node→A:
//! d`, added to `P`. Crossing a lower-case edge `A'→C'` backwards happens only from
//! `C'` at a negative distance, as Morris's searches do. The links are searched in
//! turn until none derives anything new.
//!
//! Not DC: a negative cycle of `P` (a cycle of the potential's predecessor graph),
//! or an upper-case search that comes back to its `A` at a negative distance. The
//! evidence is that cycle, its derived edges expanded into the network's own edges.

use super::dc::{CycleEdge, NotDc};
use super::intern::FastMap;
use super::network::{Link, Network, Point};
use std::collections::VecDeque;

use super::search::{Dijkstra, EdgeId, NONE};

#[derive(Clone, Copy, Debug)]
enum Kind {
    Requirement(usize),
    /// The ordinary upper (`A→C: u`, `true`) or lower (`C→A: −l`) bound of a link.
    LinkBound(usize, bool),
    /// `A→C: c:l`.
    Lower(usize),
    /// `C→A: C:−u`: only the start of its link's search, not in `P`.
    Upper(usize),
    /// Derived by an upper-case search (index into `Graph::paths`).
    Derived(usize),
    /// A lower-case edge and the negative extension that bypasses it (its
    /// link, and the index into `Graph::paths` of the extension).
    Bypass(usize, usize),
}

#[derive(Clone, Copy, Debug)]
struct Edge {
    from: Point,
    to: Point,
    weight: i64,
    kind: Kind,
}

/// Decides dynamic controllability of `net` (which must pass
/// [`Network::validate`]): `Ok(())` when DC, else a semi-reducible negative cycle.
/// The verdict is [`super::check`]'s; `check` also builds the dispatchable network.
pub fn decide(net: &Network) -> Result<(), NotDc> {
    let mut g = Graph::new(net);
    g.settle()?;
    let mut links_of = vec![Vec::new(); net.points.len()];
    for (k, l) in net.links.iter().enumerate() {
        links_of[l.activation].push(k);
    }
    let mut state = vec![OPEN; net.points.len()];
    let mut pool = Vec::new();
    for root in 0..net.points.len() {
        if !links_of[root].is_empty() && state[root] == OPEN {
            g.process(net, root, &links_of, &mut state, &mut pool)?;
        }
    }
    // Every activation point is processed; search again until nothing changes.
    let mut frame = pool.pop().unwrap_or_else(|| Frame::new(net.points.len()));
    loop {
        let mut changed = false;
        for k in 0..net.links.len() {
            match g.run(net, k, &mut frame, &links_of, &state)? {
                Run::Done(c) => changed |= c,
                Run::Reached(_) => unreachable!("every activation point is processed"),
            }
        }
        if !changed {
            return Ok(());
        }
    }
}

/// The processing state of an activation point.
const OPEN: u8 = 0;
const ON_STACK: u8 = 1;
const DONE: u8 = 2;

/// One upper-case search (a frame of Morris's recursion): its link, its distances
/// (reduced, to the activation point), the next edge towards it, and where it
/// stopped to let another activation point be processed first.
struct Frame {
    link: usize,
    /// The index of `link` among its activation point's links.
    nth: usize,
    /// Distances (reduced) to the activation point and the next edge towards it.
    state: Dijkstra,
    stopped_at: Point,
}

impl Frame {
    fn new(n: usize) -> Frame {
        Frame { link: 0, nth: 0, state: Dijkstra::new(n), stopped_at: 0 }
    }

    /// The search's path from `u` to its source `a` (edge ids in order).
    fn path(&self, u: Point, a: Point, edges: &[Edge]) -> Vec<EdgeId> {
        let next = &self.state.via;
        let mut path = vec![next[u]];
        let mut x = edges[next[u]].to;
        while x != a && path.len() <= next.len() {
            path.push(next[x]);
            x = edges[next[x]].to;
        }
        path
    }
}

/// How a search ended.
enum Run {
    /// Searched through; did it derive or tighten an edge?
    Done(bool),
    /// Met an activation point not processed yet at a negative distance.
    Reached(Point),
}

struct Graph {
    n: usize,
    edges: Vec<Edge>,
    /// `P`'s edges out of and into each point.
    out: Vec<Vec<EdgeId>>,
    inn: Vec<Vec<EdgeId>>,
    /// The upper-case and the lower-case edge of each link.
    upper: Vec<EdgeId>,
    lower: Vec<EdgeId>,
    /// Each derived edge's path: edge ids from its `from` to its `to`.
    paths: Vec<Vec<EdgeId>>,
    by_pair: FastMap<(Point, Point), EdgeId>,
    /// The potential (shortest distances in `P` from a virtual source joined to
    /// every point by 0), its predecessor edges, and the Bellman–Ford queue.
    h: Vec<i64>,
    /// The least of `h` (which only ever decreases).
    min_h: i64,
    pred: Vec<EdgeId>,
    queued: Vec<bool>,
    queue: VecDeque<Point>,
    /// The state of the lower-case searches.
    scratch: Frame,
}

impl Graph {
    fn new(net: &Network) -> Graph {
        let n = net.points.len();
        let mut edges = Vec::with_capacity(net.requirements.len() + 4 * net.links.len());
        for (i, r) in net.requirements.iter().enumerate() {
            edges.push(Edge {
                from: r.from,
                to: r.to,
                weight: r.weight,
                kind: Kind::Requirement(i),
            });
        }
        let (mut upper, mut lower_edges) = (Vec::new(), Vec::new());
        for (k, l) in net.links.iter().enumerate() {
            let Link { activation: a, contingent: c, lower, upper: u, .. } = *l;
            edges.push(Edge { from: a, to: c, weight: u, kind: Kind::LinkBound(k, true) });
            edges.push(Edge { from: c, to: a, weight: -lower, kind: Kind::LinkBound(k, false) });
            lower_edges.push(edges.len());
            edges.push(Edge { from: a, to: c, weight: lower, kind: Kind::Lower(k) });
            upper.push(edges.len());
            edges.push(Edge { from: c, to: a, weight: -u, kind: Kind::Upper(k) });
        }
        // Each point's lists made at their size (and a little room for the derived
        // edges), not grown an edge at a time.
        let (mut degree_out, mut degree_in) = (vec![0u32; n], vec![0u32; n]);
        for e in edges.iter().filter(|e| !matches!(e.kind, Kind::Upper(_))) {
            degree_out[e.from] += 1;
            degree_in[e.to] += 1;
        }
        let lists = |d: Vec<u32>| -> Vec<Vec<EdgeId>> {
            d.into_iter().map(|k| Vec::with_capacity(k as usize + 2)).collect()
        };
        let (mut out, mut inn) = (lists(degree_out), lists(degree_in));
        for (i, e) in edges.iter().enumerate() {
            if !matches!(e.kind, Kind::Upper(_)) {
                out[e.from].push(i);
                inn[e.to].push(i);
            }
        }
        Graph {
            n,
            edges,
            out,
            inn,
            upper,
            lower: lower_edges,
            paths: Vec::new(),
            by_pair: FastMap::default(),
            h: vec![0; n],
            min_h: 0,
            pred: vec![NONE; n],
            queued: vec![true; n],
            queue: (0..n).collect(),
            scratch: Frame::new(n),
        }
    }

    /// Brings the potential up to date from the queued points, or returns the
    /// negative cycle that makes that impossible (the predecessor graph is searched
    /// for a cycle every `n` relaxations).
    fn settle(&mut self) -> Result<(), NotDc> {
        let mut relaxed = 0usize;
        while let Some(u) = self.queue.pop_front() {
            self.queued[u] = false;
            for i in 0..self.out[u].len() {
                let e = self.out[u][i];
                let Edge { to: v, weight, .. } = self.edges[e];
                if self.h[u] + weight >= self.h[v] {
                    continue;
                }
                self.h[v] = self.h[u] + weight;
                self.min_h = self.min_h.min(self.h[v]);
                self.pred[v] = e;
                if !self.queued[v] {
                    self.queued[v] = true;
                    self.queue.push_back(v);
                }
                relaxed += 1;
                if relaxed.is_multiple_of(self.n)
                    && let Some(cycle) = self.pred_cycle()
                {
                    return Err(self.evidence(&cycle));
                }
            }
        }
        Ok(())
    }

    /// A cycle of the predecessor graph (edge ids in order), which is a negative
    /// cycle of `P`.
    fn pred_cycle(&self) -> Option<Vec<EdgeId>> {
        // 0: unseen, 1: on the current walk, 2: done.
        let mut mark = vec![0u8; self.n];
        for s in 0..self.n {
            let mut walk = Vec::new();
            let mut v = s;
            while mark[v] == 0 {
                mark[v] = 1;
                walk.push(v);
                match self.pred[v] {
                    NONE => break,
                    e => v = self.edges[e].from,
                }
            }
            if mark[v] == 1 && self.pred[v] != NONE && walk.contains(&v) {
                let mut cycle = vec![self.pred[v]];
                let mut u = self.edges[self.pred[v]].from;
                while u != v {
                    cycle.push(self.pred[u]);
                    u = self.edges[self.pred[u]].from;
                }
                cycle.reverse();
                return Some(cycle);
            }
            for w in walk {
                mark[w] = 2;
            }
        }
        None
    }

    /// Processes activation point `root` as Morris's `DCbackprop` does a negative
    /// node, with an explicit stack: each of its links' upper-case searches in
    /// turn; a search that meets an activation point not processed yet at a
    /// negative distance waits for it (and starts again after: the potential may
    /// have changed); meeting one being processed closes a negative cycle.
    fn process(
        &mut self,
        net: &Network,
        root: Point,
        links_of: &[Vec<usize>],
        state: &mut [u8],
        pool: &mut Vec<Frame>,
    ) -> Result<(), NotDc> {
        let n = net.points.len();
        let mut stack = vec![frame(pool, n, links_of[root][0])];
        state[root] = ON_STACK;
        while let Some(top) = stack.last_mut() {
            let k = top.link;
            match self.run(net, k, top, links_of, state)? {
                Run::Reached(u) if state[u] == ON_STACK => {
                    return Err(self.stack_cycle(net, &stack, u));
                }
                Run::Reached(u) => {
                    top.stopped_at = u;
                    state[u] = ON_STACK;
                    stack.push(frame(pool, n, links_of[u][0]));
                }
                Run::Done(_) => {
                    let a = net.links[k].activation;
                    let nth = top.nth + 1;
                    if nth < links_of[a].len() {
                        top.link = links_of[a][nth];
                        top.nth = nth;
                        continue;
                    }
                    state[a] = DONE;
                    pool.extend(stack.pop());
                }
            }
        }
        Ok(())
    }

    /// The cycle closed when the top search meets `u`, whose processing is open
    /// below it: each search's path from where it stopped to its source.
    fn stack_cycle(&self, net: &Network, stack: &[Frame], u: Point) -> NotDc {
        let src = |f: &Frame| net.links[f.link].activation;
        let start = stack.iter().position(|f| src(f) == u).expect("u is on the stack");
        let top = stack.last().expect("a search");
        let mut cycle = top.path(u, src(top), &self.edges);
        for f in stack[start..stack.len() - 1].iter().rev() {
            cycle.extend(f.path(f.stopped_at, src(f), &self.edges));
        }
        self.evidence(&cycle)
    }

    /// The search of link `k`'s upper-case edge, after its lower-case bypasses.
    /// Derived edges are added (and the potential brought up to date) when it
    /// searched through.
    fn run(
        &mut self,
        net: &Network,
        k: usize,
        f: &mut Frame,
        links_of: &[Vec<usize>],
        state: &[u8],
    ) -> Result<Run, NotDc> {
        let bypassed = self.search_lower(net, k)?;
        let Link { activation: a, contingent: c, upper, .. } = net.links[k];
        let ha = self.h[a];
        f.state.reset();
        f.state.relax(c, -upper + self.h[c] - ha, self.upper[k]);
        let mut stops = Vec::new();
        while let Some((d, u)) = f.state.pop() {
            if d > f.state.dist[u] {
                continue;
            }
            let true_d = d - self.h[u] + ha;
            if u == a {
                if true_d < 0 {
                    let cycle = f.path(a, a, &self.edges);
                    return Err(self.evidence(&cycle));
                }
                continue;
            }
            if true_d >= 0 {
                stops.push((u, true_d));
                continue;
            }
            if !links_of[u].is_empty() && state[u] != DONE {
                return Ok(Run::Reached(u));
            }
            for i in 0..self.inn[u].len() {
                let e = self.inn[u][i];
                let edge = self.edges[e];
                if matches!(edge.kind, Kind::Lower(j) if j == k) {
                    continue; // suppression: not the link's own lower-case edge
                }
                let reduced = edge.weight + self.h[edge.from] - self.h[u];
                f.state.relax(edge.from, d + reduced, e);
            }
        }
        let mut changed = bypassed;
        for (u, d) in stops {
            let path = f.path(u, a, &self.edges);
            changed |= self.add_edge(u, a, d, path, None);
        }
        if changed {
            self.settle()?;
        }
        Ok(Run::Done(changed))
    }

    /// Adds (or tightens to) `u→v: w` with its path, unless an edge as tight joins
    /// them; queues `u` for the potential. `bypass`: the link whose lower-case edge
    /// the path follows.
    fn add_edge(
        &mut self,
        u: Point,
        v: Point,
        w: i64,
        path: Vec<EdgeId>,
        bypass: Option<usize>,
    ) -> bool {
        let old = match self.by_pair.get(&(u, v)) {
            Some(&e) if self.edges[e].weight <= w => return false,
            old => old.copied(),
        };
        // A new edge, even for a tighter weight: the paths of the derived edges
        // name older edges only, so that they expand to the network's edges.
        let e = self.edges.len();
        let p = self.paths.len();
        let kind = match bypass {
            Some(k) => Kind::Bypass(k, p),
            None => Kind::Derived(p),
        };
        self.edges.push(Edge { from: u, to: v, weight: w, kind });
        self.paths.push(path);
        self.by_pair.insert((u, v), e);
        match old {
            Some(o) => {
                for list in [&mut self.out[u], &mut self.inn[v]] {
                    if let Some(slot) = list.iter_mut().find(|x| **x == o) {
                        *slot = e;
                    }
                }
            }
            None => {
                self.out[u].push(e);
                self.inn[v].push(e);
            }
        }
        if self.h[u] + w < self.h[v] && !self.queued[u] {
            self.queued[u] = true;
            self.queue.push_back(u);
        }
        true
    }

    /// The forward search from link `k`'s contingent point: every point `v` that
    /// must precede it (`δ(C, v) < 0`), first on its branch of the shortest-path
    /// tree, gets the bypass `A→v: l + δ`. `Ok(true)` when one was added or
    /// tightened (the potential is then brought up to date).
    fn search_lower(&mut self, net: &Network, k: usize) -> Result<bool, NotDc> {
        let Link { activation: a, contingent: c, lower, .. } = net.links[k];
        let min_h = self.min_h;
        let hc = self.h[c];
        self.scratch.state.reset();
        self.scratch.state.relax(c, 0, NONE);
        let mut found = Vec::new();
        while let Some((d, u)) = self.scratch.state.pop() {
            if d > self.scratch.state.dist[u] {
                continue;
            }
            if d - hc + min_h >= 0 {
                break; // no point left can be at a negative distance
            }
            let delta = d - hc + self.h[u];
            let p = self.scratch.state.via[u];
            if delta < 0
                && (p == NONE
                    || self.scratch.state.dist[self.edges[p].from] - hc
                        + self.h[self.edges[p].from]
                        >= 0)
            {
                found.push((u, delta));
            }
            for i in 0..self.out[u].len() {
                let e = self.out[u][i];
                let edge = self.edges[e];
                if matches!(edge.kind, Kind::Lower(j) if j == k) {
                    continue;
                }
                let reduced = edge.weight + self.h[u] - self.h[edge.to];
                self.scratch.state.relax(edge.to, d + reduced, e);
            }
        }
        let mut changed = false;
        for (v, delta) in found {
            let w = lower + delta;
            if v == a && w >= 0 {
                continue;
            }
            let mut path = Vec::new();
            let mut x = v;
            while self.scratch.state.via[x] != NONE && path.len() <= self.n {
                path.push(self.scratch.state.via[x]);
                x = self.edges[self.scratch.state.via[x]].from;
            }
            path.reverse();
            if v == a {
                let mut cycle = vec![self.lower[k]];
                cycle.extend(path);
                return Err(self.evidence(&cycle));
            }
            changed |= self.add_edge(a, v, w, path, Some(k));
        }
        if changed {
            self.settle()?;
        }
        Ok(changed)
    }

    /// The cycle (edge ids) as the network's own edges (at most 10,000 expansions:
    /// a derived edge's path may hold edges tightened since).
    fn evidence(&self, cycle: &[EdgeId]) -> NotDc {
        let weight = cycle.iter().map(|&e| self.edges[e].weight).sum();
        let mut edges = Vec::new();
        let mut budget = 10_000usize;
        let mut stack: Vec<EdgeId> = cycle.iter().rev().copied().collect();
        while let Some(e) = stack.pop() {
            if budget == 0 {
                break;
            }
            budget -= 1;
            let edge = self.edges[e];
            let push = |out: &mut Vec<CycleEdge>, link, late, labelled| {
                out.push(CycleEdge::Link { link, late, labelled })
            };
            match edge.kind {
                Kind::Requirement(index) => edges.push(CycleEdge::Requirement {
                    index,
                    from: edge.from,
                    to: edge.to,
                    weight: edge.weight,
                }),
                Kind::LinkBound(link, late) => push(&mut edges, link, late, false),
                Kind::Lower(link) => push(&mut edges, link, false, true),
                Kind::Upper(link) => push(&mut edges, link, true, true),
                Kind::Derived(p) => stack.extend(self.paths[p].iter().rev()),
                Kind::Bypass(link, p) => {
                    stack.extend(self.paths[p].iter().rev());
                    stack.push(self.lower[link]);
                }
            }
        }
        NotDc { edges, weight }
    }
}

/// A frame for the search of `link` (its activation point's first).
fn frame(pool: &mut Vec<Frame>, n: usize, link: usize) -> Frame {
    let mut f = pool.pop().unwrap_or_else(|| Frame::new(n));
    f.state.reset();
    f.link = link;
    f.nth = 0;
    f
}
