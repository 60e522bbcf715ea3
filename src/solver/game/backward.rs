//! The backward algorithm, for games whose discrete graph is acyclic (lowered plans:
//! every move ends a token or breaks a requirement, so no discrete state comes back).
//!
//! The whole discrete graph is explored first, without clocks: from every discrete
//! state, the moves enabled somewhere inside its invariant. When that graph has no
//! cycle, the reacher's winning set of a discrete state depends only on the sets of
//! its successors, so one evaluation per discrete state, successors first, decides
//! the game exactly: the update of [`Game::update`] on the state's whole invariant
//! zone (not a reachable zone), with no waiting list, no re-evaluation and no
//! extrapolation. The forward algorithm's cost (zones per discrete state multiply
//! with the interleavings of concurrent timelines) is gone; the price is that
//! discrete states unreachable in time are evaluated too.
//!
//! The result is a [`Game`] like the on-the-fly one: one symbolic state per discrete
//! state (its invariant zone), one layer per discrete state ranked after all its
//! successors, so strategies and counter-plays are extracted the same way.

use super::{Algorithm, Diagnostic, Federation, Game, Instant, Outcome, Stats, check_limits};
use crate::solver::Options;
use std::time::Duration;

/// What the backward algorithm ended with.
pub(super) enum Backward<'n> {
    Solved(Outcome<'n>),
    /// Why not: a state on a cycle of the discrete graph, or more states than the cap.
    NotApplicable(String),
}

impl<'n> Game<'n> {
    /// Solves the game backwards, or says why that does not apply.
    pub(super) fn backward(
        mut self,
        opts: &mut Options,
        cap: Option<usize>,
    ) -> Result<Backward<'n>, Diagnostic> {
        self.algorithm = Algorithm::Backward;
        let start = Instant::now();
        let d0 = self.sys.initial();
        self.sys.initial_zone(&d0)?;
        self.intern(d0)?;
        let mut clock = Ticker::new(start);
        let mut next = 0;
        while next < self.ds.len() {
            if cap.is_some_and(|c| self.ds.len() > c) {
                return Ok(Backward::NotApplicable(format!(
                    "it has more than {} states",
                    self.ds.len() - 1
                )));
            }
            if let Some(stats) = clock.tick(opts, &self, self.ds.len() - next, 0) {
                return Ok(Backward::Solved(stats));
            }
            self.explore_discrete(next)?;
            next += 1;
        }
        let order = match self.successors_first() {
            Ok(order) => order,
            Err(d) => {
                let name = self.sys.state_name(&self.ds[d].disc);
                return Ok(Backward::NotApplicable(format!("{name} is on a cycle")));
            }
        };
        for (done, &d) in order.iter().enumerate() {
            if let Some(stats) = clock.tick(opts, &self, order.len() - done, done) {
                return Ok(Backward::Solved(stats));
            }
            self.evaluate(d);
        }
        let stats = self.stats(start, 0, order.len());
        Ok(Backward::Solved(self.decided(stats, true)))
    }

    /// Gives discrete state `d` its symbolic state (the invariant zone, index `d`)
    /// and the moves enabled somewhere in it, interning their targets.
    fn explore_discrete(&mut self, d: usize) -> Result<(), Diagnostic> {
        let zone = self.sys.invariant_zone(&self.ds[d].disc);
        let s = self.add_sym(d, zone.clone());
        debug_assert_eq!(s, d, "one symbolic state per discrete state, in order");
        self.syms[s].expanded = true;
        if zone.is_empty() || self.terminal(d, &zone) {
            // Decided here whatever follows: its moves are never looked at.
            self.ds[d].moves = Vec::new();
            return Ok(());
        }
        let dim = self.sys.dim;
        let (mut ce, mut ue) = (Federation::empty(dim), Federation::empty(dim));
        let (mut succ, mut enabled) = (Vec::new(), Vec::new());
        for mi in 0..self.ds[d].moves.len() {
            let m = &self.ds[d].moves[mi];
            let inv_t = Federation::from_dbm(self.sys.invariant_zone(&m.target));
            let en = self.sys.pre_within(m, &inv_t, &self.ds[d].inv, Some(&zone));
            if en.is_empty() {
                continue;
            }
            if m.controllable {
                ce.union(&en)
            } else {
                ue.union(&en)
            }
            let target = m.target.clone();
            succ.push((mi, self.intern(target)?));
            enabled.push(en);
        }
        let sym = &mut self.syms[s];
        sym.post = succ.iter().map(|&(_, t)| t).collect();
        sym.succ = succ;
        sym.enabled = enabled;
        sym.ctrl_enabled = ce;
        sym.unc_enabled = ue;
        Ok(())
    }

    /// The discrete states with every successor before its predecessors (a DFS
    /// post-order), or a state on a cycle.
    fn successors_first(&self) -> Result<Vec<usize>, usize> {
        const NEW: u8 = 0;
        const OPEN: u8 = 1;
        const DONE: u8 = 2;
        let mut mark = vec![NEW; self.ds.len()];
        let mut order = Vec::with_capacity(self.ds.len());
        for root in 0..self.ds.len() {
            if mark[root] != NEW {
                continue;
            }
            mark[root] = OPEN;
            let mut stack = vec![(root, 0usize)];
            while let Some((d, k)) = stack.last_mut() {
                let d = *d;
                if let Some(&(_, t)) = self.syms[d].succ.get(*k) {
                    *k += 1;
                    match mark[t] {
                        OPEN => return Err(t),
                        NEW => {
                            mark[t] = OPEN;
                            stack.push((t, 0));
                        }
                        _ => {}
                    }
                } else {
                    mark[d] = DONE;
                    order.push(d);
                    stack.pop();
                }
            }
        }
        Ok(order)
    }

    /// The reacher's set of `d`, from the sets of its (already evaluated) successors.
    /// What only the update needed (enabled sets, the predecessor cache) is dropped.
    fn evaluate(&mut self, d: usize) {
        let mut win = self.update(d);
        if win.len() > 1 {
            win.reduce();
        }
        let sym = &mut self.syms[d];
        sym.cache.take();
        sym.enabled = Vec::new();
        self.rank += 1;
        let ds = &mut self.ds[d];
        ds.layers = vec![(self.rank, win.clone())];
        ds.win = win;
    }
}

/// Limits and the progress hook, polled as the backward algorithm goes.
struct Ticker {
    start: Instant,
    tick: u64,
    last: Instant,
}

impl Ticker {
    fn new(start: Instant) -> Ticker {
        Ticker { start, tick: 0, last: start }
    }

    /// `Some(outcome)` when a limit stopped the solve.
    fn tick<'n>(
        &mut self,
        opts: &mut Options,
        game: &Game<'n>,
        waiting: usize,
        evaluations: usize,
    ) -> Option<Outcome<'n>> {
        self.tick += 1;
        if let Some(limit) = check_limits(opts, game, self.start, self.tick) {
            let stats: Stats = game.stats(self.start, waiting, evaluations);
            return Some(Outcome::Unknown { limit, stats });
        }
        if let Some(p) = opts.progress.as_mut()
            && self.last.elapsed() > Duration::from_millis(100)
        {
            self.last = Instant::now();
            p(&game.stats(self.start, waiting, evaluations));
        }
        None
    }
}
