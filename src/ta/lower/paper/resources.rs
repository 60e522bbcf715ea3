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
use crate::ir::Plan;
use crate::ta::lower::resource_model::{Change, Counter, CounterVars};
use crate::ta::*;

impl<'a> Lowering<'a> {
    pub(super) fn declare_counters(&mut self) {
        let plan = self.plan;
        let init = |c: &Counter| c.init + first_starts(plan, c);
        self.counter_vars = CounterVars::declare(&mut self.net, &self.counters, init);
    }

    fn position(&self, tl: usize, token: &str) -> Option<usize> {
        position(self.plan, tl, token)
    }

    /// The counter updates of the edge that ends token `k` of `tl` (and starts `k + 1`),
    /// with the reset of `res_clock` when there are any.
    pub(super) fn counter_updates(&self, tl: usize, k: usize, edge: &mut Edge) {
        let delta = |x: &Change| match self.position(tl, &x.token) {
            Some(p) if p == k => x.at_end,
            Some(p) if p == k + 1 => x.at_start,
            _ => 0,
        };
        self.counter_vars.update(&self.counters, tl, delta, edge);
    }

    /// The Observer's edges to `ERR`: a counter past its limit for some time.
    pub(super) fn resource_checks(&self, ok: LocId, err: LocId, edges: &mut Vec<Edge>) {
        edges.extend(self.counter_vars.checks(&self.counters, ok, err));
    }

    /// The goal keeps every counter within its limit (a consumable resource's level
    /// when the plan ends).
    pub(super) fn resource_goal(&self) -> Vec<Prop> {
        self.counter_vars.within(&self.counters)
    }
}

/// The changes of `c` by the tokens that start at time 0 (the first of their timeline).
fn first_starts(plan: &Plan, c: &Counter) -> i64 {
    c.changes
        .iter()
        .filter(|x| position(plan, x.timeline, &x.token) == Some(0))
        .map(|x| x.at_start)
        .sum()
}

/// Where the token `token` stands on timeline `tl` of `plan`.
fn position(plan: &Plan, tl: usize, token: &str) -> Option<usize> {
    plan.timelines[tl].tokens.iter().position(|t| t.id == token)
}
