//! The resource observer of the plan2tiga encoding (docs/resources.md, *The resource
//! observer*): the counters of `resource_model` as bounded integers, changed on the
//! edges of the timeline processes that start and end the tokens carrying the resource
//! tokens (the `start` edge starts a timeline's first token, the edge out of a token
//! ends it and starts the next), and an automaton `Resources` with `OK` and `ERR`
//! whose edges of nature's to `ERR` fire once a counter has stayed past its limit for
//! some time (`res_clock > 0`, the clock reset whenever a counter changes), as in the
//! paper encoding. The network then has one query, over every timeline (see
//! [`Observed::query`]).

use crate::source::Origin;
use crate::ta::lower::resource_model::{Change, Counter, CounterVars};
use crate::ta::*;

/// The observer's variables in a network being built.
pub(super) struct Observed<'c> {
    counters: &'c [Counter],
    vars: CounterVars,
}

/// Declares the counters' variables (at their initial level) and `res_clock`.
pub(super) fn declare<'c>(net: &mut Network, counters: &'c [Counter]) -> Observed<'c> {
    Observed { counters, vars: CounterVars::declare(net, counters, |c| c.init) }
}

impl Observed<'_> {
    /// The updates of an edge of timeline `tl` that ends the token `ends` and starts the
    /// token `starts` (token ids), with the reset of `res_clock` when there are any.
    pub(super) fn updates(
        &self,
        tl: usize,
        ends: Option<&str>,
        starts: Option<&str>,
        e: &mut Edge,
    ) {
        let delta = |x: &Change| {
            let end = if ends == Some(x.token.as_str()) { x.at_end } else { 0 };
            end + if starts == Some(x.token.as_str()) { x.at_start } else { 0 }
        };
        self.vars.update(self.counters, tl, delta, e);
    }

    /// The `Resources` automaton; `None` without counters. Its `OK` location, for the
    /// queries.
    pub(super) fn automaton(&self, net: &mut Network) -> Option<(AutId, LocId)> {
        if !self.vars.any() {
            return None;
        }
        let mut aut = Automaton::new(
            "Resources",
            Origin::generated("checks that the resources stay within their limits"),
        );
        let ok = aut.add_location("OK", Vec::new(), Origin::generated("within the limits so far"));
        let err =
            aut.add_location("ERR", Vec::new(), Origin::generated("a resource past its limit"));
        aut.edges.extend(self.vars.checks(self.counters, ok, err));
        net.automata.push(aut);
        Some((net.automata.len() - 1, ok))
    }

    /// The query with the observer: `control: A[ Resources.OK U tl1.finish && ... &&
    /// every counter within its limit ]`, over every timeline at once. The translator's
    /// query per timeline would let the controller keep the other timelines in `start`
    /// (its edge out is the controller's), so that the resource is never used together.
    pub(super) fn query(&self, observer: (AutId, LocId), finishes: Vec<Prop>) -> Query {
        let safe = Prop::At(observer.0, observer.1);
        let within = self.vars.within(self.counters);
        let goal = Prop::And(finishes.into_iter().chain(within).chain([safe.clone()]).collect());
        Query::Until { safe, goal }
    }
}
