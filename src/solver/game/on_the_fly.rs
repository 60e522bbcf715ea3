//! The on-the-fly algorithm itself: interning discrete states, exploring zones
//! forward, and growing the reacher's sets backward through the dependency graph
//! (see the rules in [`super`]).

use super::model::*;
use crate::diagnostic::Diagnostic;
use crate::solver::semantics::{Discrete, Move, System, eval, join};
use crate::solver::zone::{Dbm, Federation};
use crate::ta::Prop;
use std::collections::{BinaryHeap, HashMap, VecDeque};
use std::time::{Duration, Instant};

impl<'n> Game<'n> {
    pub(super) fn new(sys: System<'n>, obj: Objective) -> Game<'n> {
        Game {
            sys,
            obj,
            ds: Vec::new(),
            syms: Vec::new(),
            index: HashMap::new(),
            sink: None,
            rank: 0,
            algorithm: Algorithm::OnTheFly,
        }
    }

    /// The on-the-fly algorithm: forward exploration interleaved with backward
    /// propagation, until the initial state is decided or nothing is left.
    pub(super) fn on_the_fly(mut self, opts: &mut Options) -> Result<Outcome<'n>, Diagnostic> {
        let d0 = self.sys.initial();
        let z0 = self.sys.initial_zone(&d0)?;
        let d0 = self.intern(d0)?;
        let s0 = self.add_sym(d0, z0);
        let start = Instant::now();
        let mut explore = VecDeque::from([s0]);
        let mut back: BinaryHeap<usize> = BinaryHeap::new();
        let mut stats = Stats::default();
        let mut tick = 0u64;
        let mut last_progress = Instant::now();
        let decided_early = loop {
            tick += 1;
            if let Some(limit) = check_limits(opts, &self, start, tick) {
                stats = self.stats(start, explore.len(), stats.evaluations);
                return Ok(Outcome::Unknown { limit, stats });
            }
            if let Some(p) = opts.progress.as_mut()
                && last_progress.elapsed() > Duration::from_millis(100)
            {
                last_progress = Instant::now();
                p(&self.stats(start, explore.len(), stats.evaluations));
            }
            if let Some(s) = back.pop() {
                self.syms[s].queued = false;
                stats.evaluations += 1;
                if self.reevaluate(s, &mut back) && self.initial_won(d0) {
                    break true;
                }
            } else if let Some(s) = explore.pop_front() {
                if self.syms[s].subsumed {
                    continue;
                }
                self.expand(s, &mut explore)?;
                self.enqueue(s, &mut back);
            } else {
                break false;
            }
        };
        let stats = self.stats(start, explore.len(), stats.evaluations);
        Ok(self.decided(stats, !decided_early))
    }

    /// The outcome once the initial state's winner is known.
    pub(super) fn decided(self, stats: Stats, complete: bool) -> Outcome<'n> {
        let reacher_wins = self.initial_won(self.initial());
        let controller_wins = match self.obj.reacher {
            Reacher::Controller => reacher_wins,
            Reacher::Nature => !reacher_wins,
        };
        let verdict =
            if controller_wins { Verdict::Controllable } else { Verdict::NotControllable };
        Outcome::Decided(Box::new(Solved { verdict, stats, game: self, complete }))
    }
}

impl<'n> Game<'n> {
    pub(super) fn intern(&mut self, disc: Discrete) -> Result<usize, Diagnostic> {
        if let Some(&i) = self.index.get(&disc) {
            return Ok(i);
        }
        let prop_err =
            |m: String| Diagnostic::error("E0602", format!("run-time error in the query: {m}"));
        let goal = self.sys.prop(&self.obj.goal, &disc).map_err(prop_err)?;
        let bad = self.sys.prop(&self.obj.bad, &disc).map_err(prop_err)?;
        let dim = self.sys.dim;
        let sink = is_sink(dim, &goal, &bad);
        if let Some(s) = self.sink.filter(|_| sink) {
            return Ok(s);
        }
        // A state decided by its discrete part (the goal everywhere, or the sink) is
        // terminal whatever its zone: its moves are never taken.
        let decided = sink || goal.contains_dbm(&Dbm::universe(dim));
        let moves = if decided { Vec::new() } else { self.sys.moves(&disc)? };
        let inv = self.sys.invariant(&disc);
        let to_sink: Vec<bool> =
            moves.iter().map(|m| !m.controllable && self.leads_to_sink(&m.target)).collect();
        let mut doomed = Federation::empty(dim);
        for (m, _) in moves.iter().zip(&to_sink).filter(|(_, s)| **s) {
            doomed.union(&self.sys.enabled_zone(m, &inv));
        }
        self.ds.push(DState {
            disc: disc.clone(),
            moves,
            inv,
            to_sink,
            doomed,
            goal,
            bad,
            zones: Vec::new(),
            win: Federation::empty(dim),
            layers: Vec::new(),
            preds: Vec::new(),
            reduced_len: 0,
        });
        let id = self.ds.len() - 1;
        if sink {
            self.sink = Some(id);
        } else {
            self.index.insert(disc, id);
        }
        Ok(id)
    }

    /// Whether `disc` is one of the states the sink stands for (without interning it).
    pub fn leads_to_sink(&self, disc: &Discrete) -> bool {
        // Decided on the discrete state alone when the objective's propositions do
        // not depend on the clocks there (no federation is built): every nature move
        // of every state is tested when the state is interned.
        match (truth(&self.obj.goal, disc), truth(&self.obj.bad, disc)) {
            (Err(_), _) | (_, Err(_)) => return false,
            (Ok(Some(true)), _) | (_, Ok(Some(false))) => return false,
            (Ok(Some(false)), Ok(Some(true))) => return true,
            _ => {}
        }
        let goal = self.sys.prop(&self.obj.goal, disc);
        let bad = self.sys.prop(&self.obj.bad, disc);
        matches!((goal, bad), (Ok(g), Ok(b)) if is_sink(self.sys.dim, &g, &b))
    }

    /// Whether `t` is the sink.
    pub fn is_sink(&self, t: usize) -> bool {
        self.sink == Some(t)
    }

    /// The valuations of `d` from which move `m` (into the explored state `t`) leads into
    /// `set`, a set of `t`. The sink's set may hold points outside the invariant of the
    /// move's real target: those are taken away.
    pub fn pre_into(&self, d: usize, m: &Move, t: usize, set: &Federation) -> Federation {
        let inv = &self.ds[d].inv;
        let pre = self.sys.pre(m, set, inv);
        if self.is_sink(t) { pre.intersect(&self.sys.enabled_zone(m, inv)) } else { pre }
    }

    pub(super) fn add_sym(&mut self, d: usize, zone: Dbm) -> usize {
        let empty = Federation::empty(self.sys.dim);
        self.syms.push(Sym {
            d,
            zone,
            succ: Vec::new(),
            enabled: Vec::new(),
            post: Vec::new(),
            ctrl_enabled: empty.clone(),
            unc_enabled: empty,
            cache: Default::default(),
            expanded: false,
            subsumed: false,
            queued: false,
        });
        let id = self.syms.len() - 1;
        self.ds[d].zones.push(id);
        id
    }

    fn enqueue(&mut self, s: usize, back: &mut BinaryHeap<usize>) {
        if !self.syms[s].queued {
            self.syms[s].queued = true;
            back.push(s);
        }
    }

    /// Whether move `mi` of `d` is nature's and leads into the sink.
    pub(super) fn to_sink(&self, d: usize, mi: usize) -> bool {
        self.ds[d].to_sink[mi]
    }

    /// The part of a zone (a hull) that is explored further: the zone without the points where
    /// nature can move into the sink at once (they are lost by the controller, won by
    /// nature, whatever follows), or a convex zone around what is left. See
    /// "Reductions" in docs/solver.md.
    pub(super) fn live_part(&self, d: usize, zone: &Dbm) -> Dbm {
        let doomed = &self.ds[d].doomed;
        if doomed.is_empty() {
            return zone.clone();
        }
        let live = Federation::from_dbm(zone.clone()).subtract(doomed);
        let mut zones = live.zones().iter();
        let Some(first) = zones.next() else { return Dbm::empty(self.sys.dim) };
        zones.fold(first.clone(), |h, z| h.convex_hull(z))
    }

    /// Computes the successors of `s`, adding new symbolic states to `explore`.
    fn expand(&mut self, s: usize, explore: &mut VecDeque<usize>) -> Result<(), Diagnostic> {
        let d = self.syms[s].d;
        let zone = self.syms[s].zone.clone();
        if self.terminal(d, &zone) {
            self.syms[s].expanded = true;
            return Ok(());
        }
        let mut succ = Vec::new();
        let mut posts = Vec::new();
        let live = self.live_part(d, &zone);
        for mi in 0..self.ds[d].moves.len() {
            // Nature's moves into the sink from the whole zone, the others from its
            // live part (as in the backward algorithm).
            let from = if self.to_sink(d, mi) { &zone } else { &live };
            let Some(mut z2) = self.sys.post(&self.ds[d].moves[mi], from) else { continue };
            let target = self.ds[d].moves[mi].target.clone();
            let t = self.intern(target)?;
            if self.is_sink(t) {
                // One zone for the sink, every valuation (see `pre_into`).
                z2 = Dbm::universe(self.sys.dim);
            }
            succ.push((mi, t));
            if !self.ds[t].preds.contains(&s) {
                self.ds[t].preds.push(s);
            }
            let known =
                self.ds[t].zones.iter().copied().find(|&o| z2.is_subset_of(&self.syms[o].zone));
            if let Some(o) = known {
                posts.push(o);
            } else {
                // Zones of `t` inside the new one that are still waiting are
                // subsumed: they are neither expanded nor evaluated.
                for &o in &self.ds[t].zones {
                    if !self.syms[o].expanded && self.syms[o].zone.is_subset_of(&z2) {
                        self.syms[o].subsumed = true;
                    }
                }
                let id = self.add_sym(t, z2);
                posts.push(id);
                explore.push_back(id);
            }
        }
        let sym = &mut self.syms[s];
        sym.expanded = true;
        sym.succ = succ;
        sym.post = posts;
        self.enable(s);
        Ok(())
    }

    /// Where in the zone of `s` each of its successor moves is enabled (guard and
    /// target invariant), and the unions of the controller's and of nature's.
    pub(super) fn enable(&mut self, s: usize) {
        let dim = self.sys.dim;
        let sym = &self.syms[s];
        let ds = &self.ds[sym.d];
        let (mut ce, mut ue) = (Federation::empty(dim), Federation::empty(dim));
        let mut enabled = Vec::with_capacity(sym.succ.len());
        for &(mi, _) in &sym.succ {
            let m = &ds.moves[mi];
            let inv_t = Federation::from_dbm(self.sys.invariant_zone(&m.target));
            let en = self.sys.pre_within(m, &inv_t, &ds.inv, Some(&sym.zone));
            if m.controllable {
                ce.union(&en)
            } else {
                ue.union(&en)
            }
            enabled.push(en);
        }
        let sym = &mut self.syms[s];
        sym.enabled = enabled;
        sym.ctrl_enabled = ce;
        sym.unc_enabled = ue;
    }

    /// A zone inside the goal, or inside the bad states outside the goal, is decided
    /// whatever follows: the update gives the same set with or without successors
    /// (all of `zone` for the controller in the goal and for nature in a bad state,
    /// nothing for the other player: `Pred_t` only reaches `G` within the zone), so it
    /// is not expanded. This cuts the play after the Observer's `ERR` and after the goal.
    pub(super) fn terminal(&self, d: usize, zone: &Dbm) -> bool {
        let ds = &self.ds[d];
        ds.goal.contains_dbm(zone) || ds.bad.subtract(&ds.goal).contains_dbm(zone)
    }

    /// Re-evaluates `s`; true when the reacher's set of its discrete state grew.
    fn reevaluate(&mut self, s: usize, back: &mut BinaryHeap<usize>) -> bool {
        if self.syms[s].subsumed {
            return false;
        }
        let d = self.syms[s].d;
        let w = self.update(s);
        let new = w.subtract(&self.ds[d].win);
        if new.is_empty() {
            return false;
        }
        self.rank += 1;
        let ds = &mut self.ds[d];
        ds.win.union(&new);
        // Reduction (merging zones into fewer) is costly: only when the federation
        // has doubled since the last one.
        if ds.win.len() > 2 * ds.reduced_len + 16 {
            ds.win.reduce();
            ds.reduced_len = ds.win.len();
        }
        // Only the predecessors whose moves can reach the new part.
        let reaching: Vec<usize> = self.ds[d]
            .preds
            .iter()
            .copied()
            .filter(|&p| {
                let sym = &self.syms[p];
                sym.succ.iter().zip(&sym.post).any(|(&(_, t), &o)| {
                    t == d && new.zones().iter().any(|m| m.intersects(&self.syms[o].zone))
                })
            })
            .collect();
        self.ds[d].layers.push((self.rank, new));
        for p in reaching {
            self.enqueue(p, back);
        }
        true
    }

    fn initial_won(&self, d0: usize) -> bool {
        self.ds[d0].win.contains_dbm(&Dbm::zero(self.sys.dim))
    }

    /// The reacher's winning part of the symbolic state `s`, given the current sets.
    pub fn update(&self, s: usize) -> Federation {
        let sym = &self.syms[s];
        let z = Federation::from_dbm(sym.zone.clone());
        let parts = self.move_sets(s);
        match self.obj.reacher {
            Reacher::Controller => self.update_controller(s, &z, parts),
            Reacher::Nature => self.update_nature(s, &z, parts),
        }
    }

    fn update_controller(&self, s: usize, z: &Federation, p: MoveSets) -> Federation {
        let ds = &self.ds[self.syms[s].d];
        let goal = ds.goal.intersect(z);
        let bad = ds.bad.intersect(z).subtract(&goal);
        // p.ctrl_into: cPred(Win); p.unc_out: uPred(¬Win).
        let sym = &self.syms[s];
        let forcing = self.forcing(&ds.disc, &sym.zone, &sym.ctrl_enabled);
        let forced = forcing.intersect(&sym.unc_enabled).subtract(&p.unc_out);
        let g = join(join(goal.clone(), &p.ctrl_into), &forced).intersect(z);
        let b = join(p.unc_out, &bad).intersect(z).subtract(&goal);
        self.timed_pred(&ds.disc, &g, &b, z)
    }

    fn update_nature(&self, s: usize, z: &Federation, p: MoveSets) -> Federation {
        let ds = &self.ds[self.syms[s].d];
        let goal = ds.goal.intersect(z);
        // p.unc_into: uPred(L); p.ctrl_out: cPred(¬L).
        let sym = &self.syms[s];
        let zone = &sym.zone;
        let boundary = self.sys.time_boundary(&ds.disc, zone, false);
        let forced = self.forcing(&ds.disc, zone, &sym.ctrl_enabled).intersect(&sym.unc_enabled);
        let timelock = boundary.subtract(&p.ctrl_out).subtract(&forced);
        let g = join(join(ds.bad.clone(), &p.unc_into), &timelock).intersect(z).subtract(&goal);
        let b = join(p.ctrl_out, &goal).intersect(z).subtract(&g);
        self.timed_pred(&ds.disc, &g, &b, z)
    }

    /// Where nature must move: time is stopped by one of her invariants, or it is
    /// stopped and the controller has no move at all.
    fn forcing(&self, d: &Discrete, z: &Dbm, ctrl_enabled: &Federation) -> Federation {
        forcing(&self.sys, d, z, ctrl_enabled)
    }

    /// `Pred_t(g, b) ∩ z`, or `g \ b` where time cannot pass.
    fn timed_pred(
        &self,
        d: &Discrete,
        g: &Federation,
        b: &Federation,
        z: &Federation,
    ) -> Federation {
        if g.is_empty() {
            return Federation::empty(self.sys.dim);
        }
        if self.sys.can_delay(d) { Federation::pred_t(g, b).intersect(z) } else { g.subtract(b) }
    }

    /// The discrete predecessor sets of `s` for a reacher set given by `set`.
    fn move_sets(&self, s: usize) -> MoveSets {
        let sym = &self.syms[s];
        let ds = &self.ds[sym.d];
        let dim = self.sys.dim;
        let mut out = MoveSets {
            ctrl_into: Federation::empty(dim),
            ctrl_out: Federation::empty(dim),
            unc_into: Federation::empty(dim),
            unc_out: Federation::empty(dim),
        };
        let mut cache = sym.cache.borrow_mut();
        cache.resize(sym.succ.len(), None);
        for (k, &(mi, t)) in sym.succ.iter().enumerate() {
            let m = &ds.moves[mi];
            let win_t = &self.ds[t].win;
            // Recomputed only when the target's set grew since the last time.
            let version = self.ds[t].layers.len();
            if cache[k].as_ref().is_none_or(|c| c.0 != version) {
                let mut into = if win_t.is_empty() {
                    Federation::empty(dim)
                } else {
                    self.sys.pre_within(m, win_t, &ds.inv, Some(&sym.zone))
                };
                if self.is_sink(t) {
                    // (the sink's set is not within the real target's invariant)
                    into = into.intersect(&sym.enabled[k]);
                }
                // pre is a preimage under a function: pre(inv \ W) = pre(inv) \ pre(W).
                let out_ = sym.enabled[k].subtract(&into);
                cache[k] = Some((version, into, out_));
            }
            let (_, into, out_) = cache[k].as_ref().expect("just filled");
            if m.controllable {
                out.ctrl_into.union(into);
                out.ctrl_out.union(out_);
            } else {
                out.unc_into.union(into);
                out.unc_out.union(out_);
            }
        }
        out
    }

    pub(super) fn stats(&self, start: Instant, waiting: usize, evaluations: usize) -> Stats {
        Stats {
            algorithm: self.algorithm,
            // (the backward algorithm gives unreached discrete states an empty zone)
            states: self.syms.iter().filter(|s| !s.zone.is_empty()).count(),
            discrete_states: self.ds.len(),
            waiting,
            evaluations,
            zones: self.ds.iter().map(|d| d.win.len()).sum(),
            seconds: start.elapsed().as_secs_f64(),
        }
    }

    /// The index of an explored discrete state (the sink for the states it stands for).
    pub fn find(&self, d: &Discrete) -> Option<usize> {
        self.index.get(d).copied().or_else(|| self.sink.filter(|_| self.leads_to_sink(d)))
    }

    /// The initial discrete state's index (always 0).
    pub fn initial(&self) -> usize {
        0
    }

    /// The time boundary of every explored zone of `d`.
    pub fn boundary(&self, d: usize) -> Federation {
        let mut f = Federation::empty(self.sys.dim);
        for &s in &self.ds[d].zones {
            f.union(&self.sys.time_boundary(&self.ds[d].disc, &self.syms[s].zone, false));
        }
        f
    }

    /// The union of the explored zones of a discrete state.
    pub fn reached(&self, d: usize) -> Federation {
        let mut f = Federation::empty(self.sys.dim);
        for &s in &self.ds[d].zones {
            f.add(self.syms[s].zone.clone());
        }
        f
    }

    /// Layers of `d` with rank below `k`.
    pub fn win_below(&self, d: usize, k: u64) -> Federation {
        let mut f = Federation::empty(self.sys.dim);
        for (r, l) in &self.ds[d].layers {
            if *r < k {
                f.union(l);
            }
        }
        f
    }
}

/// A state whose goal holds nowhere and whose bad states are everywhere is lost by
/// the controller at once, whatever its zone and its moves: the sink stands for all.
fn is_sink(dim: usize, goal: &Federation, bad: &Federation) -> bool {
    goal.is_empty() && bad.contains_dbm(&Dbm::universe(dim))
}

/// Whether `p` holds in `d` for every clock valuation (`Some(true)`) or for none
/// (`Some(false)`), told from the discrete state alone; `None` when that depends on
/// the clocks. Fails where [`System::prop`] fails (every operand is evaluated, as
/// there).
fn truth(p: &Prop, d: &Discrete) -> Result<Option<bool>, String> {
    Ok(match p {
        Prop::True => Some(true),
        Prop::False => Some(false),
        Prop::At(a, l) => Some(d.locs[*a] == *l),
        Prop::Data(e) => Some(eval(e, &d.vars)? != 0),
        Prop::Clock(_) => None,
        Prop::Not(q) => truth(q, d)?.map(|b| !b),
        Prop::And(qs) | Prop::Or(qs) => {
            // An operand at `!and` decides; all at `and`, or unknown. No early return:
            // every operand is evaluated, so that an error is found as `prop` finds it.
            let and = matches!(p, Prop::And(_));
            let (mut decided, mut known) = (false, true);
            for q in qs {
                match truth(q, d)? {
                    Some(b) => decided |= b != and,
                    None => known = false,
                }
            }
            if decided { Some(!and) } else { known.then_some(and) }
        }
    })
}

/// Where nature must move (see [`Game`]'s update rules).
pub fn forcing(sys: &System, d: &Discrete, z: &Dbm, ctrl_enabled: &Federation) -> Federation {
    let stuck = sys.time_boundary(d, z, false).subtract(ctrl_enabled);
    join(sys.time_boundary(d, z, true), &stuck)
}

pub(crate) struct MoveSets {
    pub ctrl_into: Federation,
    pub ctrl_out: Federation,
    pub unc_into: Federation,
    pub unc_out: Federation,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ta::builder::NetBuilder;
    use crate::ta::{BinOp, ClockAtom, Expr, Rel};

    /// `truth` agrees with `System::prop`: where it decides, the set is every
    /// valuation or none; it fails where `prop` fails.
    #[test]
    fn truth_decides_what_prop_finds_without_clocks() {
        let mut b = NetBuilder::new("t");
        let x = b.clock("x");
        let v = b.int("v", 0, 3, 2);
        let a = b.automaton("A");
        let (l0, l1) = (b.loc(a, "l0"), b.loc(a, "l1"));
        b.edge(a, l0, l1);
        let net = b.build();
        let sys = System::new(&net, &[]).expect("a system");
        let d = sys.initial();
        let at = |l| Prop::At(a, l);
        let not = |p: Prop| Prop::Not(Box::new(p));
        let data =
            |op, c| Prop::Data(Expr::Bin(op, Box::new(Expr::Var(v)), Box::new(Expr::Int(c))));
        let clock = Prop::Clock(ClockAtom { clock: x, minus: None, rel: Rel::Le, constant: 3 });
        let fails = data(BinOp::Div, 0);
        let cases: Vec<(Prop, Result<Option<bool>, ()>)> = vec![
            (Prop::True, Ok(Some(true))),
            (Prop::False, Ok(Some(false))),
            (at(l0), Ok(Some(true))),
            (at(l1), Ok(Some(false))),
            (not(not(at(l1))), Ok(Some(false))),
            (data(BinOp::Eq, 2), Ok(Some(true))),
            (clock.clone(), Ok(None)),
            (not(clock.clone()), Ok(None)),
            (Prop::And(vec![at(l0), clock.clone()]), Ok(None)),
            (Prop::And(vec![at(l1), clock.clone()]), Ok(Some(false))),
            (Prop::Or(vec![at(l0), clock.clone()]), Ok(Some(true))),
            (Prop::Or(vec![at(l1), clock.clone()]), Ok(None)),
            (Prop::And(vec![]), Ok(Some(true))),
            (Prop::Or(vec![]), Ok(Some(false))),
            (fails.clone(), Err(())),
            // (every operand is evaluated, as `prop` does)
            (Prop::And(vec![at(l1), fails.clone()]), Err(())),
            (Prop::Or(vec![at(l0), fails]), Err(())),
        ];
        for (p, want) in cases {
            let got = truth(&p, &d).map_err(|_| ());
            assert_eq!(got, want, "{p:?}");
            match (sys.prop(&p, &d), got) {
                (Ok(f), Ok(Some(true))) => {
                    assert!(f.contains_dbm(&Dbm::universe(sys.dim)), "{p:?}")
                }
                (Ok(f), Ok(Some(false))) => assert!(f.is_empty(), "{p:?}"),
                (Ok(_), Ok(None)) | (Err(_), Err(())) => {}
                (prop, _) => panic!("{p:?}: prop gives {prop:?}"),
            }
        }
    }
}
