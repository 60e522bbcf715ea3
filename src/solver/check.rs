//! The closed-loop check of a controller strategy, done before any strategy is
//! written: the network is explored again with the controller restricted to the
//! strategy (it takes a move only inside that move's zones and waits only inside
//! its wait zones; nature plays everything), and the objective is decided on that
//! closed loop by a chaotic (worklist) iteration of its own, independent of the
//! solver's waiting lists, dependency graph and layers.
//!
//! - `A<> q` / `A[p U q]`: the least set `X` of points from which every run of the
//!   loop reaches `q` without `¬p ∧ ¬q`: a point is in `X` if, waiting, it reaches a
//!   point that is in `q`, takes a strategy move into `X`, or where nature is forced
//!   into `X` — before meeting a point where nature can leave `X`, a bad point, or a
//!   point where the strategy neither waits nor acts into `X`. The initial state
//!   must be in `X`.
//! - `A[p W q]` / `A[] p`: the least set `L` from which nature can force a bad point
//!   or a time-lock against the strategy; the initial state must not be in `L`.
//!
//! The check runs within what is left of the solve's limits ([`Budget`]): time and
//! memory, and the solve's cancel flag (the language server's), checked between states
//! of the loop and steps of the fixpoint.

use super::game::{Game, Limit, Objective, Options, Reacher, forcing, memory_kib};
use super::order::StateGraph;
use super::semantics::{Discrete, Move, System, join};
use super::strategy::{Action, Strategy};
use super::zone::{Dbm, Federation};
use crate::diagnostic::Diagnostic;
use std::collections::HashMap;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// The limits a closed-loop check runs within: what a solve's `--timeout` and
/// `--max-memory` leave (the states limit is the solver's, not the loop's), and the
/// solve's cancel flag.
#[derive(Clone, Debug)]
pub struct Budget {
    /// When the solve started (a timeout is reported from there).
    started: Instant,
    timeout: Option<Duration>,
    max_memory: Option<u64>,
    cancel: Option<Arc<AtomicBool>>,
}

impl Budget {
    /// No limit.
    pub fn unlimited() -> Budget {
        Budget { started: Instant::now(), timeout: None, max_memory: None, cancel: None }
    }

    /// The limits of `opts` for a solve that has already run for `spent`.
    pub fn left(opts: &Options, spent: Duration) -> Budget {
        let now = Instant::now();
        Budget {
            started: now.checked_sub(spent).unwrap_or(now),
            timeout: opts.timeout,
            max_memory: opts.max_memory,
            cancel: opts.cancel.clone(),
        }
    }

    /// The limit reached, if any (memory is read every 1,024 ticks).
    fn reached(&self, tick: u64) -> Option<Limit> {
        if self.cancel.as_ref().is_some_and(|c| c.load(Ordering::Relaxed)) {
            return Some(Limit::Cancelled);
        }
        if let Some(t) = self.timeout
            && self.started.elapsed() > t
        {
            return Some(Limit::Timeout(self.started.elapsed()));
        }
        if let Some(m) = self.max_memory
            && tick.is_multiple_of(1024)
            && let Some(rss) = memory_kib("VmRSS:")
            && rss * 1024 > m
        {
            return Some(Limit::Memory(rss * 1024));
        }
        None
    }
}

/// Why a closed-loop check did not answer.
#[derive(Debug)]
pub enum Stopped {
    /// A limit of its [`Budget`].
    Limit(Limit),
    /// A run-time error of the network or the query.
    Error(Diagnostic),
}

impl Stopped {
    /// The stop as a diagnostic (a limit as `solve` reports one, without statistics).
    pub fn into_diagnostic(self) -> Diagnostic {
        match self {
            Stopped::Limit(l) => Diagnostic::error(l.code(), format!("closed-loop check: {l}")),
            Stopped::Error(d) => d,
        }
    }
}

impl From<Diagnostic> for Stopped {
    fn from(d: Diagnostic) -> Stopped {
        Stopped::Error(d)
    }
}

impl From<Limit> for Stopped {
    fn from(l: Limit) -> Stopped {
        Stopped::Limit(l)
    }
}

struct Node {
    d: usize,
    zone: Dbm,
    /// (move index in the discrete state's moves, target discrete state, strategy zone if controllable)
    succ: Vec<(usize, usize)>,
}

struct Loop<'a, 'n> {
    sys: &'a System<'n>,
    obj: &'a Objective,
    strat: &'a Strategy,
    discs: Vec<(Discrete, Vec<Move>)>,
    /// Goal and bad (minus goal) of each discrete state.
    props: Vec<(Federation, Federation)>,
    index: HashMap<Discrete, usize>,
    nodes: Vec<Node>,
    by_disc: Vec<Vec<usize>>,
    /// The strategy's states by discrete state, and each interned state's entry.
    strat_index: HashMap<&'a Discrete, usize>,
    rules_at: Vec<Option<usize>>,
    budget: Budget,
}

/// Checks `strat` (the controller's) on the closed loop within `budget`; a
/// failure is E0606.
pub fn check_strategy(game: &Game, strat: &Strategy, budget: Budget) -> Result<(), Stopped> {
    let (ok, nodes, discs) = closed_loop(&game.sys, &game.obj, strat, budget)?;
    if ok {
        Ok(())
    } else {
        Err(Stopped::Error(
            Diagnostic::error(
                "E0606",
                "internal error: the controller failed its closed-loop check and was not written",
            )
            .note(format!("closed loop: {nodes} symbolic states over {discs} discrete states"))
            .help("this is a bug of tgac's solver; please report it with the network"),
        ))
    }
}

/// Whether `strat` (the controller's) wins `obj` on the closed loop with `sys`,
/// within `budget`.
pub fn closed_loop_wins(
    sys: &System,
    obj: &Objective,
    strat: &Strategy,
    budget: Budget,
) -> Result<bool, Stopped> {
    closed_loop(sys, obj, strat, budget).map(|(ok, _, _)| ok)
}

/// The verdict on the closed loop, with its numbers of symbolic and discrete states.
fn closed_loop(
    sys: &System,
    obj: &Objective,
    strat: &Strategy,
    budget: Budget,
) -> Result<(bool, usize, usize), Stopped> {
    let mut lp = Loop {
        sys,
        obj,
        strat,
        discs: Vec::new(),
        props: Vec::new(),
        index: HashMap::new(),
        nodes: Vec::new(),
        by_disc: Vec::new(),
        strat_index: strat.states.iter().enumerate().map(|(i, s)| (&s.disc, i)).collect(),
        rules_at: Vec::new(),
        budget,
    };
    lp.explore()?;
    let ok = match obj.reacher {
        Reacher::Controller => lp.reach_fixpoint()?,
        Reacher::Nature => !lp.nature_fixpoint()?,
    };
    Ok((ok, lp.nodes.len(), lp.discs.len()))
}

impl Loop<'_, '_> {
    fn sys(&self) -> &System<'_> {
        self.sys
    }

    fn intern(&mut self, d: Discrete) -> Result<usize, Diagnostic> {
        if let Some(&i) = self.index.get(&d) {
            return Ok(i);
        }
        let moves = self.sys.moves(&d)?;
        let err =
            |m: String| Diagnostic::error("E0602", format!("run-time error in the query: {m}"));
        let goal = self.sys.prop(&self.obj.goal, &d).map_err(err)?;
        let bad = self.sys.prop(&self.obj.bad, &d).map_err(err)?.subtract(&goal);
        self.props.push((goal, bad));
        self.discs.push((d.clone(), moves));
        self.by_disc.push(Vec::new());
        self.rules_at.push(self.strat_index.get(&d).copied());
        self.index.insert(d, self.discs.len() - 1);
        Ok(self.discs.len() - 1)
    }

    fn rules(&self, d: usize) -> &[super::strategy::Rule] {
        self.rules_at[d].map_or(&[], |i| self.strat.states[i].rules.as_slice())
    }

    /// The strategy zone of action `a` in `d`.
    fn zone_of(&self, d: usize, a: &Action) -> Federation {
        self.rules(d)
            .iter()
            .find(|r| &r.action == a)
            .map(|r| r.zone.clone())
            .unwrap_or_else(|| Federation::empty(self.sys().dim))
    }

    fn goal(&self, d: usize) -> Federation {
        self.props[d].0.clone()
    }

    fn bad(&self, d: usize) -> Federation {
        self.props[d].1.clone()
    }

    fn explore(&mut self) -> Result<(), Stopped> {
        let d0 = self.sys.initial();
        let z0 = self.sys.initial_zone(&d0)?;
        let d0 = self.intern(d0)?;
        self.push(d0, z0);
        let mut next = 0;
        while next < self.nodes.len() {
            if let Some(limit) = self.budget.reached(next as u64) {
                return Err(limit.into());
            }
            self.expand(next)?;
            next += 1;
        }
        Ok(())
    }

    fn push(&mut self, d: usize, zone: Dbm) -> bool {
        if self.by_disc[d].iter().any(|&o| zone.is_subset_of(&self.nodes[o].zone)) {
            return false;
        }
        self.nodes.push(Node { d, zone, succ: Vec::new() });
        self.by_disc[d].push(self.nodes.len() - 1);
        true
    }

    fn expand(&mut self, n: usize) -> Result<(), Diagnostic> {
        let d = self.nodes[n].d;
        // Runs stop at the goal, and at a bad point (lost for the controller, won by
        // nature, whatever follows: both fixpoints put it in `b` or `g` at once).
        let stopped = join(self.goal(d), &self.bad(d));
        let live = Federation::from_dbm(self.nodes[n].zone.clone()).subtract(&stopped);
        let mut succ = Vec::new();
        for mi in 0..self.discs[d].1.len() {
            let m = self.discs[d].1[mi].clone();
            let from = if m.controllable {
                live.intersect(&self.zone_of(d, &Action::Take(m.parts.clone())))
            } else {
                live.clone()
            };
            let mut any = false;
            let mut posts = Vec::new();
            for z in from.zones() {
                if let Some(z2) = self.sys.post(&m, z) {
                    any = true;
                    posts.push(z2);
                }
            }
            if !any {
                continue;
            }
            let t = self.intern(m.target.clone())?;
            succ.push((mi, t));
            for z2 in posts {
                self.push(t, z2);
            }
        }
        self.nodes[n].succ = succ;
        Ok(())
    }

    fn empty_sets(&self) -> Vec<Federation> {
        vec![Federation::empty(self.sys().dim); self.discs.len()]
    }

    /// Kleene iteration of the controller's reachability on the loop; true when the
    /// initial state is won.
    /// What a node's steps need that does not change during the fixpoint.
    fn statics(&self) -> Vec<Static> {
        let sys = self.sys();
        self.nodes
            .iter()
            .map(|node| {
                let (disc, moves) = &self.discs[node.d];
                let z = Federation::from_dbm(node.zone.clone());
                let inv = sys.invariant(disc);
                let dim = sys.dim;
                let (mut cen, mut uen) = (Federation::empty(dim), Federation::empty(dim));
                let mut succ = Vec::new();
                for &(mi, t) in &node.succ {
                    let m = &moves[mi];
                    let inv_t = Federation::from_dbm(sys.invariant_zone(&self.discs[t].0));
                    let enabled = sys.pre_within(m, &inv_t, &inv, Some(&node.zone));
                    let take = if m.controllable {
                        cen.union(&enabled);
                        Some(self.zone_of(node.d, &Action::Take(m.parts.clone())).intersect(&z))
                    } else {
                        uen.union(&enabled);
                        None
                    };
                    succ.push((mi, t, enabled, take));
                }
                Static {
                    goal: self.goal(node.d).intersect(&z),
                    bad: self.bad(node.d).intersect(&z),
                    wait: self.zone_of(node.d, &Action::Wait).intersect(&z),
                    boundary: sys.time_boundary(disc, &node.zone, false),
                    forcing: forcing(sys, disc, &node.zone, &cen),
                    uen,
                    succ,
                    inv,
                    z,
                }
            })
            .collect()
    }

    /// The controller's reachability on the loop; true when the initial state is won.
    fn reach_fixpoint(&self) -> Result<bool, Limit> {
        let st = self.statics();
        let x = self.fixpoint(|n, x| self.reach_step(n, &st[n], x))?;
        Ok(x[0].contains_dbm(&Dbm::zero(self.sys().dim)))
    }

    /// The least fixpoint of `step` by a worklist: a node is re-evaluated when the
    /// set of one of its successors' discrete states grew.
    fn fixpoint(
        &self,
        step: impl Fn(usize, &[Federation]) -> Federation,
    ) -> Result<Vec<Federation>, Limit> {
        let mut preds: Vec<Vec<usize>> = vec![Vec::new(); self.discs.len()];
        for (n, node) in self.nodes.iter().enumerate() {
            for &(_, t) in &node.succ {
                if preds[t].last() != Some(&n) {
                    preds[t].push(n);
                }
            }
        }
        let mut x = self.empty_sets();
        let mut reduced = vec![0; self.discs.len()];
        let mut queued = vec![true; self.nodes.len()];
        let mut work: std::collections::VecDeque<usize> = self.successors_first().into();
        let mut tick = 0u64;
        while let Some(n) = work.pop_front() {
            tick += 1;
            if let Some(limit) = self.budget.reached(tick) {
                return Err(limit);
            }
            queued[n] = false;
            let d = self.nodes[n].d;
            let w = step(n, &x);
            if w.is_subset_of(&x[d]) {
                continue;
            }
            x[d].union(&w);
            if x[d].len() > 2 * reduced[d] + 16 {
                x[d].reduce();
                reduced[d] = x[d].len();
            }
            for &p in &preds[d] {
                if !queued[p] {
                    queued[p] = true;
                    work.push_back(p);
                }
            }
        }
        Ok(x)
    }

    /// The nodes ordered so that those of a discrete state come after those of its
    /// successors wherever the loop's discrete graph allows (a depth-first post-order
    /// of it): on an acyclic loop the first pass of the worklist is the fixpoint.
    fn successors_first(&self) -> Vec<usize> {
        let edges = self.nodes.iter().flat_map(|n| n.succ.iter().map(move |&(_, t)| (n.d, t)));
        let mut rank = vec![0; self.discs.len()];
        let order = StateGraph::new(self.discs.len(), edges).successors_first();
        order.iter().enumerate().for_each(|(k, &d)| rank[d] = k);
        let mut nodes: Vec<usize> = (0..self.nodes.len()).rev().collect();
        nodes.sort_by_key(|&n| rank[self.nodes[n].d]);
        nodes
    }

    /// `pre(m, set) ∩ z`, empty without computing when `set` is.
    fn into(&self, n: usize, st: &Static, mi: usize, set: &Federation) -> Federation {
        if set.is_empty() {
            return Federation::empty(self.sys().dim);
        }
        let node = &self.nodes[n];
        let m = &self.discs[node.d].1[mi];
        self.sys().pre_within(m, set, &st.inv, Some(&node.zone))
    }

    fn reach_step(&self, n: usize, st: &Static, x: &[Federation]) -> Federation {
        let dim = self.sys().dim;
        let (mut cp, mut up) = (Federation::empty(dim), Federation::empty(dim));
        for (mi, t, enabled, take) in &st.succ {
            let into = self.into(n, st, *mi, &x[*t]);
            match take {
                Some(take) => cp.union(&into.intersect(take)),
                None => up.union(&enabled.subtract(&into)),
            }
        }
        let forced = st.forcing.intersect(&st.uen).subtract(&up).intersect(&st.wait);
        let g = join(join(st.goal.clone(), &cp), &forced);
        let acting = st.z.subtract(&join(st.wait.clone(), &st.goal));
        let b = join(join(up, &st.bad).subtract(&st.goal), &acting.subtract(&g));
        timed(self.sys(), &self.discs[self.nodes[n].d].0, &g, &b, &st.z)
    }

    /// Nature's reachability of a bad point against the strategy; true when nature
    /// wins the initial state.
    fn nature_fixpoint(&self) -> Result<bool, Limit> {
        let st = self.statics();
        let l = self.fixpoint(|n, l| self.nature_step(n, &st[n], l))?;
        Ok(l[0].contains_dbm(&Dbm::zero(self.sys().dim)))
    }

    fn nature_step(&self, n: usize, st: &Static, l: &[Federation]) -> Federation {
        let dim = self.sys().dim;
        let (mut cin, mut cout, mut up) =
            (Federation::empty(dim), Federation::empty(dim), Federation::empty(dim));
        for (mi, t, enabled, take) in &st.succ {
            let into = self.into(n, st, *mi, &l[*t]);
            match take {
                Some(take) => {
                    let inside = into.intersect(take);
                    cout.union(&enabled.intersect(take).subtract(&inside));
                    cin.union(&inside);
                }
                None => up.union(&into),
            }
        }
        let forced = st.forcing.intersect(&st.uen);
        let timelock = st.boundary.subtract(&cout).subtract(&forced);
        let g = join(join(join(st.bad.clone(), &up), &cin), &timelock).subtract(&st.goal);
        let b = join(cout, &st.goal).subtract(&g);
        timed(self.sys(), &self.discs[self.nodes[n].d].0, &g, &b, &st.z)
    }
}

/// Per closed-loop node: its zone, goal, bad and wait parts, where time stops and
/// where nature is forced, where nature can move, and per successor move its
/// enabled part and (for the controller's moves) the strategy's zone for it.
struct Static {
    z: Federation,
    goal: Federation,
    bad: Federation,
    wait: Federation,
    boundary: Federation,
    forcing: Federation,
    uen: Federation,
    succ: Vec<(usize, usize, Federation, Option<Federation>)>,
    inv: Vec<super::semantics::Constraint>,
}

fn timed(sys: &System, d: &Discrete, g: &Federation, b: &Federation, z: &Federation) -> Federation {
    if sys.can_delay(d) { Federation::pred_t(g, b).intersect(z) } else { g.subtract(b) }
}
