//! The resource observer (docs/resources.md, *The resource observer*): a bounded
//! integer per counter of `resource_model` (a renewable resource's usage, a consumable
//! one's low and high levels), changed on the edges that start and end the resource
//! tokens' twins, and an Observer edge of nature's to `ERR` when a counter is past its
//! limit. A clock `res_clock`, reset whenever a counter changes, lets that edge fire
//! only once the counter has stayed past its limit for some time: a token that ends at
//! the instant another starts does not overlap it (the profile check's reading, where
//! tokens hold from their start up to their end), whichever of the two moves the
//! automata take first.

use super::lowering::Lowering;
use crate::source::Origin;
use crate::ta::lower::resource_model::Counter;
use crate::ta::*;

impl<'a> Lowering<'a> {
    pub(super) fn declare_counters(&mut self) {
        if self.counters.is_empty() {
            return;
        }
        for i in 0..self.counters.len() {
            let c = &self.counters[i];
            let (min, max) = c.range();
            let init = c.init + self.first_starts(c);
            let origin = Origin::generated(format!("{} {RESOURCE_OBSERVER}", c.origin.what));
            let v = self.net.add_var(c.name.clone(), VarKind::Int { min, max }, init, origin);
            self.counter_vars.push(v);
        }
        self.counter_clock = Some(self.net.add_clock(
            "res_clock",
            Origin::generated("time since a resource counter last changed"),
        ));
    }

    /// The changes of the tokens that start at time 0 (the first of their timeline).
    fn first_starts(&self, c: &Counter) -> i64 {
        c.changes
            .iter()
            .filter(|x| self.position(x.timeline, &x.token) == Some(0))
            .map(|x| x.at_start)
            .sum()
    }

    fn position(&self, tl: usize, token: &str) -> Option<usize> {
        self.plan.timelines[tl].tokens.iter().position(|t| t.id == token)
    }

    /// The counter updates of the edge that ends token `k` of `tl` (and starts `k + 1`),
    /// with the reset of `res_clock` when there are any.
    pub(super) fn counter_updates(&self, tl: usize, k: usize, edge: &mut Edge) {
        let mut changed = false;
        for (c, &var) in self.counters.iter().zip(&self.counter_vars) {
            let delta: i64 = c
                .changes
                .iter()
                .filter(|x| x.timeline == tl)
                .map(|x| match self.position(tl, &x.token) {
                    Some(p) if p == k => x.at_end,
                    Some(p) if p == k + 1 => x.at_start,
                    _ => 0,
                })
                .sum();
            if delta != 0 {
                let op = if delta > 0 { BinOp::Add } else { BinOp::Sub };
                edge.updates.push((var, Expr::bin(op, Expr::Var(var), Expr::Int(delta.abs()))));
                changed = true;
            }
        }
        if let (true, Some(clock)) = (changed, self.counter_clock) {
            edge.resets.push((clock, 0));
        }
    }

    /// The Observer's edges to `ERR`: a counter past its limit for some time.
    pub(super) fn resource_checks(&self, ok: LocId, err: LocId, edges: &mut Vec<Edge>) {
        let Some(clock) = self.counter_clock else { return };
        for (c, &var) in self.counters.iter().zip(&self.counter_vars) {
            let mut e = Edge::new(ok, err, false, c.origin.clone());
            e.guard.and_data(c.passed(var));
            e.guard.clocks.push(ClockAtom::new(clock, Rel::Gt, 0));
            edges.push(e);
        }
    }

    /// The goal keeps every counter within its limit (a consumable resource's level
    /// when the plan ends).
    pub(super) fn resource_goal(&self) -> Vec<Prop> {
        self.counters
            .iter()
            .zip(&self.counter_vars)
            .map(|(c, &var)| Prop::Data(Expr::Not(Box::new(c.passed(var)))))
            .collect()
    }
}
