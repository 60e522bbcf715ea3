//! The plan2tiga translator's encoding, reproduced: one process per timeline with
//! locations `start`, `<tl><id>` per token and `finish`; a global `plan_clock`; a
//! clock `<tl>_clock` per timeline reset at each token change; one clock `R<n>_clock`
//! per point constraint of a relation (numbered in the order of the relations, time
//! relations included but given no clock), set to the constant `H` (twice the
//! horizon) at the first event and tested at the second (`R1_clock >= H + l`);
//! queries `control: A<> tl.finish`, one per timeline.
//!
//! Unlike the paper encoding, the bounds of nature's tokens are written as guards and
//! invariants here, as the translator does.

use super::naming::{Event, at, event_of, horizon, ident};
use super::options::{Options, value_controllable};
use crate::diagnostic::Diagnostic;
use crate::ir::{Domain, Plan};
use crate::source::Origin;
use crate::ta::lower::resource_model::Counter;
use crate::ta::*;

/// Lowers `plan` the way plan2tiga does. The domain, when given, adds its
/// controllability (nature's values) to the plan's `uncontrollable` tags.
pub fn lower(
    domain: Option<&Domain>,
    plan: &Plan,
    opts: &Options,
) -> (Option<Network>, Vec<Diagnostic>) {
    lower_observed(domain, plan, opts, &[])
}

/// Lowers `plan` the way plan2tiga does, with the resource observer of `counters`
/// (`plan2tiga_resources`; the counters name tokens of `plan`'s timelines). With
/// counters the network has one query, over every timeline (`plan2tiga_resources`).
pub fn lower_observed(
    domain: Option<&Domain>,
    plan: &Plan,
    opts: &Options,
    counters: &[Counter],
) -> (Option<Network>, Vec<Diagnostic>) {
    let mut diags = Vec::new();
    let hz = horizon(plan, domain);
    let mut net = Network { name: super::naming::network_name(plan), ..Network::default() };
    // saturating: a horizon near the 64-bit limit is refused by the solver (E0610)
    let h = hz.saturating_mul(2);
    net.constants.push(Constant { name: "H".into(), value: h });
    let plan_clock = net.add_clock("plan_clock", Origin::generated("absolute time of the plan"));
    // relation clocks: (from event, to event, bounds, clock)
    let mut rel = Vec::new();
    let mut number = 0;
    for r in &plan.relations {
        for c in &r.constraints {
            number += 1;
            let (Some(from), Some(to)) = (event_of(plan, c.from), event_of(plan, c.to)) else {
                diags.push(at(
                    Diagnostic::error("E0505", "a relation names a token that does not exist"),
                    &r.origin,
                    "here",
                ));
                continue;
            };
            if from == Event::Zero || to == Event::Zero || from == to {
                continue;
            }
            let clock = net.add_clock(format!("R{number}_clock"), r.origin.clone());
            rel.push((start_or(plan, c.from), start_or(plan, c.to), c.bounds, clock));
        }
    }
    if crate::diagnostic::has_errors(&diags) {
        return (None, diags);
    }
    let observed = super::plan2tiga_resources::declare(&mut net, counters);
    let mut finishes = Vec::new();
    for (tl, t) in plan.timelines.iter().enumerate() {
        let name = ident(&t.name);
        let clock = net.add_clock(format!("{name}_clock"), t.origin.clone());
        let mut aut = Automaton::new(name.clone(), t.origin.clone());
        let start =
            aut.add_location("start", Vec::new(), Origin::generated("before the plan starts"));
        let n = t.tokens.len();
        for tok in &t.tokens {
            let mut inv = Vec::new();
            if let Some(u) = tok.end.ub {
                inv.push(UpperBound { clock: plan_clock, minus: None, bound: u });
            }
            if let Some(u) = tok.duration.ub {
                inv.push(UpperBound { clock, minus: None, bound: u });
            }
            aut.add_location(
                format!("{name}{}", ident(&tok.id).trim_start_matches('_')),
                inv,
                tok.origin.clone(),
            );
        }
        let finish =
            aut.add_location("finish", Vec::new(), Origin::generated(format!("{} done", t.name)));
        aut.initial = start;
        // the start edge: the start of the first token
        let mut e = Edge::new(start, 1.min(n), true, t.origin.clone());
        e.guard.clocks.push(ClockAtom::new(plan_clock, Rel::Eq, 0));
        apply_relations(&mut e, Point::Start(tl), &rel, h);
        observed.updates(tl, None, t.tokens.first().map(|x| x.id.as_str()), &mut e);
        if n > 0 {
            aut.edges.push(e);
        }
        for (k, tok) in t.tokens.iter().enumerate() {
            let last = k + 1 == n;
            let g = plan.token_index(tl, k);
            let controllable = last
                || !t.external
                    && tok.controllable != Some(false)
                    && domain_controllable(domain, plan, tl, g, opts);
            let target = if last { finish } else { k + 2 };
            let mut e = Edge::new(k + 1, target, controllable, tok.origin.clone());
            e.guard.clocks.push(ClockAtom::new(plan_clock, Rel::Ge, tok.end.lb));
            if !(last && t.external) {
                e.guard.clocks.push(ClockAtom::new(clock, Rel::Ge, tok.duration.lb));
            }
            if !last {
                e.resets.push((clock, 0));
            }
            apply_relations(&mut e, Point::End(Event::End { tl, k }), &rel, h);
            let next = t.tokens.get(k + 1).map(|x| x.id.as_str());
            observed.updates(tl, Some(&tok.id), next, &mut e);
            aut.edges.push(e);
        }
        finishes.push(Prop::At(net.automata.len(), finish));
        net.automata.push(aut);
    }
    match observed.automaton(&mut net) {
        Some(o) => net.queries.push(observed.query(o, finishes)),
        None => net.queries.extend(finishes.into_iter().map(|goal| Query::Reach { goal })),
    }
    diags.extend(net.validate());
    (Some(net), diags)
}

/// Where a relation clock is set or tested: the start edge of a timeline, or the
/// move that ends a token (the start of a later token is the end of the one before).
#[derive(Clone, Copy, PartialEq, Eq)]
enum Point {
    Start(usize),
    End(Event),
}

fn start_or(plan: &Plan, p: crate::ir::TokenPoint) -> Point {
    match (p, event_of(plan, p)) {
        (crate::ir::TokenPoint::Start(i), Some(Event::Zero)) => {
            Point::Start(plan.token_at(i).expect("token").0)
        }
        (_, Some(e)) => Point::End(e),
        (_, None) => Point::End(Event::Zero),
    }
}

fn apply_relations(
    e: &mut Edge,
    here: Point,
    rel: &[(Point, Point, crate::ir::Interval, ClockId)],
    h: i64,
) {
    for &(from, to, bounds, clock) in rel {
        if from == here {
            e.resets.push((clock, h));
        }
        if to == here {
            e.guard.clocks.push(ClockAtom::new(clock, Rel::Ge, h + bounds.lb));
            if let Some(u) = bounds.ub {
                e.guard.clocks.push(ClockAtom::new(clock, Rel::Le, h + u));
            }
        }
    }
}

fn domain_controllable(
    domain: Option<&Domain>,
    plan: &Plan,
    tl: usize,
    g: usize,
    opts: &Options,
) -> bool {
    let tok = plan.tokens().nth(g).map(|(_, t)| t);
    let Some(d) = domain else {
        // no domain: a qualified entry names the value on the timeline of that name
        let tl_name = &plan.timelines[tl].name;
        return tok.is_none_or(|t| {
            !opts
                .uncontrollable
                .iter()
                .any(|u| crate::plan::names_value_of(u, &[tl_name], &t.value))
        });
    };
    let Some(sv) = d.find_sv(&plan.timelines[tl].name) else { return true };
    match tok.and_then(|t| d.state_vars[sv].find_value(&t.value)) {
        Some(v) => value_controllable(d, sv, v, opts),
        None => !d.state_vars[sv].external,
    }
}
