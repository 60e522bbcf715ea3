//! Resources in the search (docs/resources.md, *The planner*): the uses a
//! synchronization body makes of a resource become resource tokens of the partial plan
//! ([`UseTok`], each with a start and an end of its own, tied to the body's tokens by its
//! relations), and a resource that may be overloaded is a flaw whose resolvers post
//! precedences between its uses — the precedence-constraint posting of Cesta, Oddi and
//! Smith ("A constraint-based method for project scheduling with time windows", 2002),
//! as PLATINUm's resource resolvers do.
//!
//! - A **renewable** resource's flaw is a *minimal critical set*: uses that may overlap
//!   two by two (no precedence posted between them and their windows do not order them)
//!   whose largest amounts together exceed the capacity, and from which no use can be
//!   left out. Its resolvers are `a` before `b` for every ordered pair of the set.
//! - A **consumable** resource's level changes by a token's amount at an instant of the
//!   token that the check does not know, so the worst case is taken: before a consumption
//!   starts, every consumption that may come first has happened and only the productions
//!   that end before it have; before a production, the converse. A level that could so
//!   fall below `min` (or rise above `max`) is a flaw; its resolvers order one more
//!   production before the consumption (a consumption after another), or one more
//!   consumption before the production.
//!
//! Two uses are ordered when a precedence was posted between them or when the end of the
//! first cannot come after the start of the second (its latest end is at most the
//! other's earliest start). Every resolver only tightens the temporal network, so the
//! plan stays an STNU and the controllability check decides it as before.

use super::node::{Choice, Fail, Node, SyncWork, USE_BASE, UseTok};
use crate::ir::{Interval, ResourceKind, TokenPoint, UseKind};
use crate::planner::model::Model;
use crate::planner::stn::Point;
use crate::syntax::ast::CmpOp;
use std::rc::Rc;

impl Node {
    /// The resource tokens of the body `w` just completed (`map`: its tokens in `toks`).
    pub(super) fn add_uses(&mut self, m: &Model, w: &SyncWork, map: &[usize]) -> Result<(), Fail> {
        let trig = &self.toks[w.trigger];
        let sb = &m.syncs[trig.sv][trig.value][w.body];
        if sb.body.uses.is_empty() {
            return Ok(());
        }
        let first = self.uses.len();
        let n = sb.body.targets.len() + 1;
        for (j, u) in sb.body.uses.iter().enumerate() {
            let (start, end) = (self.add_point(), self.add_point());
            self.constrain(start, end, Interval::ANY_NONNEG).map_err(|_| Fail)?;
            let local = sb.scope.args.get(n + j).and_then(|a| a.first()).ok_or(Fail)?;
            let amount = w.locals[*local];
            let room = room(m.domain.resources[u.resource].kind);
            self.params.relate_const(amount, CmpOp::Ge, 0).map_err(|_| Fail)?;
            self.params.relate_const(amount, CmpOp::Le, room).map_err(|_| Fail)?;
            let tok = UseTok {
                resource: u.resource,
                kind: u.kind,
                amount,
                start,
                end,
                trigger: w.trigger,
            };
            self.uses.push_back(tok);
        }
        let index = |k: usize| if k < n { map[k] } else { USE_BASE + first + (k - n) };
        for r in &sb.body.use_relations {
            for c in &r.constraints {
                let (a, b) = (self.any_point(c.from, &index), self.any_point(c.to, &index));
                self.constrain(a, b, c.bounds).map_err(|_| Fail)?;
            }
            let mut r = r.clone();
            r.reference = index(r.reference);
            r.target = r.target.map(index);
            for c in &mut r.constraints {
                for p in [&mut c.from, &mut c.to] {
                    *p = match *p {
                        TokenPoint::Start(i) => TokenPoint::Start(index(i)),
                        TokenPoint::End(i) => TokenPoint::End(index(i)),
                        TokenPoint::Zero => TokenPoint::Zero,
                    };
                }
            }
            self.use_relations.push_back(Rc::new(r));
        }
        Ok(())
    }

    /// A point of a token of `toks` or, from [`USE_BASE`], of a use.
    fn any_point(&self, p: TokenPoint, index: &dyn Fn(usize) -> usize) -> Point {
        let ends = |i: usize| {
            if i >= USE_BASE {
                let u = &self.uses[i - USE_BASE];
                (u.start, u.end)
            } else {
                let t = &self.toks[self.rep(i)];
                (t.start, t.end)
            }
        };
        match p {
            TokenPoint::Zero => self.zero,
            TokenPoint::Start(k) => ends(index(k)).0,
            TokenPoint::End(k) => ends(index(k)).1,
        }
    }

    /// `Choice::Precede(a, b)`: use `a` ends before use `b` starts.
    pub(super) fn precede(&mut self, a: usize, b: usize) -> Result<(), Fail> {
        let (e, s) = (self.uses[a].end, self.uses[b].start);
        self.constrain(e, s, Interval::ANY_NONNEG).map_err(|_| Fail)?;
        self.precedences.push_back((a, b));
        Ok(())
    }

    /// Whether use `a` ends before use `b` starts in every execution of the network.
    fn ordered(&self, a: usize, b: usize) -> bool {
        let (e, s) = (self.stn.bounds(self.uses[a].end), self.stn.bounds(self.uses[b].start));
        e.ub.is_some_and(|u| u <= s.lb) || self.precedences.iter().any(|&p| p == (a, b))
    }

    fn apart(&self, a: usize, b: usize) -> bool {
        self.ordered(a, b) || self.ordered(b, a)
    }

    fn most(&self, u: usize) -> i64 {
        self.params.range(self.uses[u].amount).1.max(0)
    }

    fn least(&self, u: usize) -> i64 {
        self.params.range(self.uses[u].amount).0.max(0)
    }

    /// The first resource that may be overloaded.
    pub(super) fn resource_flaw(&self) -> Option<usize> {
        if self.uses.is_empty() {
            return None;
        }
        (0..self.resources.len()).find(|&r| self.conflict(r).is_some())
    }

    /// The precedences that resolve the first conflict of resource `r`.
    pub(super) fn resource_choices(&self, r: usize) -> Vec<Choice> {
        self.conflict(r).unwrap_or_default()
    }

    /// The first conflict of resource `r`, as its resolvers (`None`: no conflict; an
    /// empty list: a conflict nothing resolves, a dead end).
    fn conflict(&self, r: usize) -> Option<Vec<Choice>> {
        match self.resources[r] {
            ResourceKind::Renewable { capacity } => {
                self.critical_set(r, capacity).map(|set| pairs(&set))
            }
            ResourceKind::Consumable { min, max, initial } => {
                self.level_conflict(r, min, max, initial)
            }
        }
    }

    /// A minimal critical set of renewable resource `r` (see the module).
    pub fn critical_set(&self, r: usize, capacity: i64) -> Option<Vec<usize>> {
        let mut us: Vec<usize> =
            (0..self.uses.len()).filter(|&u| self.uses[u].resource == r).collect();
        us.sort_by_key(|&u| std::cmp::Reverse(self.most(u)));
        let mut set = Vec::new();
        if !self.clique(&us, 0, capacity, &mut set) {
            return None;
        }
        // minimal: leave out uses, the smallest first, while the rest still exceed
        set.sort_by_key(|&u| self.most(u));
        let mut k = 0;
        while k < set.len() {
            let total: i64 = set.iter().map(|&u| self.most(u)).sum();
            if total - self.most(set[k]) > capacity {
                set.remove(k);
            } else {
                k += 1;
            }
        }
        Some(set)
    }

    /// Depth-first search of uses among `cands` that may overlap two by two and, with
    /// `set`, exceed `capacity`; `cands` by decreasing amount.
    fn clique(&self, cands: &[usize], sum: i64, capacity: i64, set: &mut Vec<usize>) -> bool {
        if sum > capacity {
            return true;
        }
        for (i, &u) in cands.iter().enumerate() {
            let rest: i64 = cands[i..].iter().map(|&c| self.most(c)).sum();
            if sum + rest <= capacity {
                return false;
            }
            let next: Vec<usize> =
                cands[i + 1..].iter().copied().filter(|&c| !self.apart(u, c)).collect();
            set.push(u);
            if self.clique(&next, sum + self.most(u), capacity, set) {
                return true;
            }
            set.pop();
        }
        false
    }

    /// The resolvers of the first use of consumable resource `r` whose worst-case level
    /// leaves `[min, max]` (see the module).
    fn level_conflict(&self, r: usize, min: i64, max: i64, initial: i64) -> Option<Vec<Choice>> {
        let us: Vec<usize> = (0..self.uses.len()).filter(|&u| self.uses[u].resource == r).collect();
        let of = |k: UseKind| us.iter().copied().filter(move |&u| self.uses[u].kind == k);
        for &x in &us {
            let consumes = self.uses[x].kind == UseKind::Consumption;
            let (down, up) = if consumes {
                (UseKind::Consumption, UseKind::Production)
            } else {
                (UseKind::Production, UseKind::Consumption)
            };
            // the same kind as x, possibly first (x itself included); the other kind, surely first
            let same: Vec<usize> = of(down).filter(|&u| u == x || !self.ordered(x, u)).collect();
            let other: i64 = of(up).filter(|&u| self.ordered(u, x)).map(|u| self.least(u)).sum();
            let pushed: i64 = same.iter().map(|&u| self.most(u)).sum();
            let bad = if consumes {
                initial + other - pushed < min
            } else {
                initial - other + pushed > max
            };
            if bad {
                let mut out: Vec<Choice> = of(up)
                    .filter(|&u| !self.ordered(u, x))
                    .map(|u| Choice::Precede(u, x))
                    .collect();
                out.extend(same.iter().filter(|&&u| u != x).map(|&u| Choice::Precede(x, u)));
                return Some(out);
            }
        }
        None
    }
}

/// `a` before `b` for every ordered pair of `set`.
fn pairs(set: &[usize]) -> Vec<Choice> {
    let mut out = Vec::new();
    for &a in set {
        for &b in set {
            if a != b {
                out.push(Choice::Precede(a, b));
            }
        }
    }
    out
}

fn room(kind: ResourceKind) -> i64 {
    match kind {
        ResourceKind::Renewable { capacity } => capacity,
        ResourceKind::Consumable { min, max, .. } => max - min,
    }
}
