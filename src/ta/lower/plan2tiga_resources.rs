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
use crate::ta::lower::resource_model::Counter;
use crate::ta::*;

/// The observer's variables in a network being built.
pub(super) struct Observed<'c> {
    counters: &'c [Counter],
    vars: Vec<VarId>,
    clock: Option<ClockId>,
}

/// Declares the counters' variables (at their initial level) and `res_clock`.
pub(super) fn declare<'c>(net: &mut Network, counters: &'c [Counter]) -> Observed<'c> {
    let mut vars = Vec::new();
    for c in counters {
        let (min, max) = c.range();
        let origin = Origin::generated(format!("{} {RESOURCE_OBSERVER}", c.origin.what));
        vars.push(net.add_var(c.name.clone(), VarKind::Int { min, max }, c.init, origin));
    }
    let clock = (!counters.is_empty()).then(|| {
        net.add_clock("res_clock", Origin::generated("time since a resource counter last changed"))
    });
    Observed { counters, vars, clock }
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
        let mut changed = false;
        for (c, &var) in self.counters.iter().zip(&self.vars) {
            let delta: i64 = c
                .changes
                .iter()
                .filter(|x| x.timeline == tl)
                .map(|x| {
                    let end = if ends == Some(x.token.as_str()) { x.at_end } else { 0 };
                    end + if starts == Some(x.token.as_str()) { x.at_start } else { 0 }
                })
                .sum();
            if delta != 0 {
                let op = if delta > 0 { BinOp::Add } else { BinOp::Sub };
                e.updates.push((var, Expr::bin(op, Expr::Var(var), Expr::Int(delta.abs()))));
                changed = true;
            }
        }
        if let (true, Some(clock)) = (changed, self.clock) {
            e.resets.push((clock, 0));
        }
    }

    /// The `Resources` automaton; `None` without counters. Its `OK` location, for the
    /// queries.
    pub(super) fn automaton(&self, net: &mut Network) -> Option<(AutId, LocId)> {
        let clock = self.clock?;
        let mut aut = Automaton::new(
            "Resources",
            Origin::generated("checks that the resources stay within their limits"),
        );
        let ok = aut.add_location("OK", Vec::new(), Origin::generated("within the limits so far"));
        let err =
            aut.add_location("ERR", Vec::new(), Origin::generated("a resource past its limit"));
        for (c, &var) in self.counters.iter().zip(&self.vars) {
            let mut e = Edge::new(ok, err, false, c.origin.clone());
            e.guard.and_data(c.passed(var));
            e.guard.clocks.push(ClockAtom::new(clock, Rel::Gt, 0));
            aut.edges.push(e);
        }
        net.automata.push(aut);
        Some((net.automata.len() - 1, ok))
    }

    /// The query with the observer: `control: A[ Resources.OK U tl1.finish && ... &&
    /// every counter within its limit ]`, over every timeline at once. The translator's
    /// query per timeline would let the controller keep the other timelines in `start`
    /// (its edge out is the controller's), so that the resource is never used together.
    pub(super) fn query(&self, observer: (AutId, LocId), finishes: Vec<Prop>) -> Query {
        let safe = Prop::At(observer.0, observer.1);
        let within = self
            .counters
            .iter()
            .zip(&self.vars)
            .map(|(c, &var)| Prop::Data(Expr::Not(Box::new(c.passed(var)))));
        let goal = Prop::And(finishes.into_iter().chain(within).chain([safe.clone()]).collect());
        Query::Until { safe, goal }
    }
}
