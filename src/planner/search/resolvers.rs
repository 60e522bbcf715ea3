//! Resolvers applied to a partial plan: a synchronization body started and its token
//! variables bound, goals unified, paths of transitions inserted and chained, and
//! timelines closed at 0 and at the horizon.

use super::node::{Choice, Fail, Node, SyncWork};
use crate::ir::{Interval, SvId, ValueId};
use crate::planner::model::Model;
use crate::planner::params::Var;

impl Node {
    /// Applies a resolver to a copy of the node; `None` when it is inconsistent.
    pub fn apply(&self, m: &Model, c: &Choice) -> Option<Node> {
        let mut n = self.clone();
        n.apply_in_place(m, c).ok()?;
        Some(n)
    }

    /// A necessary condition for [`Node::apply`] to succeed, checked without a copy:
    /// binding a target to an existing token needs their parameters' ranges to meet
    /// and, for each relation it completes, each point constraint to fit the current
    /// bounds of its points. A resolver it rules out would be pruned by `apply`
    /// (ranges that do not meet cannot be unified; a constraint the bounds exclude
    /// empties a window), so it only saves the copy and the propagation.
    pub fn may_apply(&self, m: &Model, c: &Choice) -> bool {
        let Choice::BindExisting(k, o) = *c else { return true };
        let Some(w) = &self.work else { return true };
        let trig = &self.toks[w.trigger];
        let sb = &m.syncs[trig.sv][trig.value][w.body];
        let params = &self.toks[self.rep(o)].params;
        let meets = |a: Var, b: Var| {
            let ((la, ha), (lb, hb)) = (self.params.range(a), self.params.range(b));
            la.max(lb) <= ha.min(hb)
        };
        if !sb.scope.args[k + 1].iter().zip(params.iter()).all(|(&l, &p)| meets(w.locals[l], p)) {
            return false;
        }
        let mut map: Vec<usize> = vec![w.trigger];
        map.extend(w.bound.iter().map(|b| b.unwrap_or(usize::MAX)));
        map[k + 1] = o;
        sb.body.relations.iter().all(|r| {
            let ends = [Some(r.reference), r.target];
            let ready = ends.iter().flatten().all(|&i| map[i] != usize::MAX);
            !(ends.contains(&Some(k + 1)) && ready)
                || r.constraints.iter().all(|pc| self.fits(pc, &map))
        })
    }

    /// Whether `to − from ∈ bounds` is possible within the points' current windows, in
    /// the network and in its copies with nature at its extremes (a constraint that one
    /// of them excludes makes `apply` fail there).
    fn fits(&self, pc: &crate::ir::PointConstraint, map: &[usize]) -> bool {
        let (from, to) = (self.point(pc.from, map), self.point(pc.to, map));
        std::iter::once(&self.stn).chain(&self.extremes).all(|net| {
            let (a, b) = (net.bounds(from), net.bounds(to));
            let (Some(aub), Some(bub)) = (a.ub, b.ub) else { return true };
            let most = bub - a.lb;
            let least = b.lb - aub;
            most >= pc.bounds.lb && pc.bounds.ub.is_none_or(|u| least <= u)
        })
    }

    pub fn apply_in_place(&mut self, m: &Model, c: &Choice) -> Result<(), Fail> {
        match c {
            Choice::Body(t, b) => self.start_body(m, *t, *b),
            Choice::BindExisting(k, o) => self.bind(m, *k, *o),
            Choice::BindNew(k) => {
                let w = self.work.as_ref().ok_or(Fail)?;
                let trig = &self.toks[w.trigger];
                let target = &m.syncs[trig.sv][trig.value][w.body].body.targets[*k];
                let (sv, value, goal, eager) = (target.sv, target.value, trig.goal, w.eager);
                let o = self.new_token(m, sv, value, goal)?;
                if eager && !self.toks[o].synced {
                    // a new token of forced content is forced content (`forced`)
                    self.eager.push(o);
                }
                self.bind(m, *k, o)
            }
            Choice::Unify(t, o) => self.unify(*t, *o),
            Choice::Precede(a, b) => self.precede(*a, *b),
            Choice::Place(t, pos) => self.place(m, *t, *pos),
            Choice::HeadZero(sv) => {
                let first = self.seqs[*sv][0];
                self.head_done[*sv] = true;
                let s = self.toks[first].start;
                self.restrict(s, Interval::exactly(0)).map_err(|_| Fail)
            }
            Choice::HeadPath(sv, path) => {
                let first = self.seqs[*sv][0];
                let goal = self.toks[first].goal;
                let made = self.insert_path(m, *sv, 0, path, goal)?;
                self.head_done[*sv] = true;
                let s = self.toks[made[0]].start;
                self.restrict(s, Interval::exactly(0)).map_err(|_| Fail)?;
                self.chain(m, &made, Some(first))
            }
            Choice::Connect(sv, i, path) => {
                let (a, b) = (self.seqs[*sv][*i], self.seqs[*sv][*i + 1]);
                let goal = self.toks[b].goal.or(self.toks[a].goal);
                let made = self.insert_path(m, *sv, *i + 1, path, goal)?;
                let mut all = vec![a];
                all.extend(made);
                self.chain(m, &all, Some(b))
            }
            Choice::TailHorizon(sv) => {
                let last = *self.seqs[*sv].last().ok_or(Fail)?;
                self.tail_done[*sv] = true;
                let e = self.toks[last].end;
                self.restrict(e, Interval::exactly(m.horizon)).map_err(|_| Fail)
            }
            Choice::TailOpen(sv) => {
                self.tail_done[*sv] = true;
                Ok(())
            }
            Choice::TailPath(sv, path) => {
                let last = *self.seqs[*sv].last().ok_or(Fail)?;
                let goal = self.toks[last].goal;
                let at = self.seqs[*sv].len();
                let made = self.insert_path(m, *sv, at, path, goal)?;
                let mut all = vec![last];
                all.extend(made.iter().copied());
                self.chain(m, &all, None)?;
                self.tail_done[*sv] = true;
                let e = self.toks[*made.last().ok_or(Fail)?].end;
                self.restrict(e, Interval::exactly(m.horizon)).map_err(|_| Fail)
            }
        }
    }

    fn insert_path(
        &mut self,
        m: &Model,
        sv: SvId,
        at: usize,
        path: &[ValueId],
        goal: Option<usize>,
    ) -> Result<Vec<usize>, Fail> {
        let mut made = Vec::new();
        for (k, &v) in path.iter().enumerate() {
            let t = self.new_token(m, sv, v, goal)?;
            self.seqs[sv].insert(at + k, t);
            self.toks[t].placed = true;
            if self.forced.makes_new[sv][v] {
                // its new tokens need places before other gaps close (`forced`)
                self.eager.push(t);
            }
            made.push(t);
        }
        Ok(made)
    }

    /// Connects consecutive tokens of `tokens`, then the last to `then`.
    fn chain(&mut self, m: &Model, tokens: &[usize], then: Option<usize>) -> Result<(), Fail> {
        let mut all = tokens.to_vec();
        all.extend(then);
        for w in all.windows(2) {
            self.connect(m, w[0], w[1])?;
        }
        Ok(())
    }

    fn unify(&mut self, t: usize, o: usize) -> Result<(), Fail> {
        let (a, b) = (&self.toks[t], &self.toks[o]);
        let pairs: Vec<(Var, Var)> =
            a.params.iter().copied().zip(b.params.iter().copied()).collect();
        let points = [(a.start, b.start), (a.end, b.end)];
        for (x, y) in pairs {
            self.params.unify(x, y).map_err(|_| Fail)?;
        }
        for (x, y) in points {
            self.constrain(x, y, Interval::exactly(0)).map_err(|_| Fail)?;
        }
        self.toks[t].alias = Some(o);
        Ok(())
    }

    fn start_body(&mut self, m: &Model, t: usize, b: usize) -> Result<(), Fail> {
        let tok = &self.toks[t];
        let sb = &m.syncs[tok.sv][tok.value][b];
        let mut tokens = vec![None; sb.scope.args.len()];
        tokens[0] = Some(t);
        let locals = self.apply_scope(&sb.scope, &tokens)?;
        self.toks[t].synced = true;
        let eager = self.eager.contains(&t);
        self.eager.retain(|&e| e != t);
        self.work = Some(SyncWork {
            trigger: t,
            body: b,
            locals,
            bound: vec![None; sb.body.targets.len()],
            eager,
        });
        self.finish_body(m)
    }

    fn bind(&mut self, m: &Model, k: usize, o: usize) -> Result<(), Fail> {
        let w = self.work.clone().ok_or(Fail)?;
        let trig = &self.toks[w.trigger];
        let sb = &m.syncs[trig.sv][trig.value][w.body];
        self.bind_args(&sb.scope, &w.locals, k + 1, o)?;
        let mut map: Vec<Option<usize>> = vec![Some(w.trigger)];
        map.extend(w.bound.iter().copied());
        map[k + 1] = Some(o);
        for r in &sb.body.relations {
            let ends = [Some(r.reference), r.target];
            let touches = ends.contains(&Some(k + 1));
            let ready = ends.iter().flatten().all(|&i| map[i].is_some());
            if touches && ready {
                let full: Vec<usize> = map.iter().map(|x| x.unwrap_or(usize::MAX)).collect();
                self.relate(r, &full)?;
            }
        }
        if let Some(w) = &mut self.work {
            w.bound[k] = Some(o);
        }
        self.finish_body(m)
    }

    /// Closes the body when every token variable is bound (relations on the trigger
    /// alone are added then too).
    fn finish_body(&mut self, m: &Model) -> Result<(), Fail> {
        let Some(w) = &self.work else { return Ok(()) };
        if w.bound.iter().any(Option::is_none) {
            return Ok(());
        }
        let w = self.work.take().ok_or(Fail)?;
        let trig = &self.toks[w.trigger];
        let sb = &m.syncs[trig.sv][trig.value][w.body];
        let mut map = vec![w.trigger];
        map.extend(w.bound.iter().flatten());
        for r in &sb.body.relations {
            if r.reference == 0 && r.target.is_none_or(|t| t == 0) {
                self.relate(r, &map)?;
            }
        }
        self.add_uses(m, &w, &map)
    }
}
