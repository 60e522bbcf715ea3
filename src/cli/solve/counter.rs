//! Nature's counter-play on a plan that is not controllable, as the Gantt chart marks
//! it: the tokens and relations along the STNU path's negative cycle (and which end
//! of its window nature pushes each contingent token to), or the tokens and
//! relations whose edges nature takes in the zone solver's counter-strategy.

use crate::ir::stn::Stn;
use crate::ir::{Domain, Plan};
use crate::picture::CounterPlay;
use crate::solver::strategy::{Action, Strategy};
use crate::source::Origin;
use crate::stnu::{CycleEdge, NotDc, Recognised};
use crate::ta;

/// The counter-play of the negative cycle `cycle` of `rec`, the STNU of `plan` over
/// `domain` (with nature's tokens as `uncontrollable` names them).
pub fn of_cycle(
    plan: &Plan,
    domain: &Domain,
    uncontrollable: &[String],
    rec: &Recognised,
    cycle: &NotDc,
) -> CounterPlay {
    let resolved = crate::plan::resolve_with(plan, domain, uncontrollable).0;
    let stn = Stn::from_plan(plan, resolved.as_ref(), Some(domain));
    let n = plan.tokens().count();
    let token_of = |p: usize| (0..n).find(|&g| stn.end(g) == p || stn.start(g) == p);
    let mut c = CounterPlay::default();
    for e in &cycle.edges {
        match e {
            CycleEdge::Requirement { index, from, to, .. } => {
                c.tokens.extend([token_of(*from), token_of(*to)].into_iter().flatten());
                let origin = &rec.network.requirements[*index].origin;
                c.relations.extend(stn.constraints.iter().filter_map(|k| {
                    (same(&k.origin, origin)
                        && [k.from, k.to].contains(from)
                        && [k.from, k.to].contains(to))
                    .then_some(k.relation)
                    .flatten()
                }));
            }
            CycleEdge::Link { link, late, .. } => {
                let g = rec.link_token[*link];
                c.tokens.push(g);
                if !c.pushes.contains(&(g, *late)) {
                    c.pushes.push((g, *late));
                }
            }
        }
    }
    dedup(&mut c.tokens);
    dedup(&mut c.relations);
    c.lines = lines(&crate::stnu::nature_text(&rec.network, cycle));
    c
}

/// The counter-play of nature's counter-strategy `strategy` on `net`, the lowering of
/// `plan`: the tokens and relations whose origins nature's moves carry, and the
/// relations between two such tokens.
pub fn of_strategy(
    net: &ta::Network,
    plan: &Plan,
    strategy: &Strategy,
    explained: &str,
) -> CounterPlay {
    let mut c = CounterPlay::default();
    let tokens: Vec<&Origin> = plan.tokens().map(|(_, t)| &t.origin).collect();
    for rule in strategy.states.iter().flat_map(|s| &s.rules) {
        let Action::Take(edges) = &rule.action else { continue };
        for &(a, e) in edges {
            let edge = &net.automata[a].edges[e];
            if edge.controllable || edge.origin.span.is_none() {
                continue;
            }
            let at = |o: &Origin| o.span == edge.origin.span;
            c.tokens.extend(tokens.iter().position(|o| at(o)));
            c.relations.extend(plan.relations.iter().position(|r| at(&r.origin)));
        }
    }
    dedup(&mut c.tokens);
    // The relations that tie two tokens of the counter-play together.
    let played = |g: usize| c.tokens.binary_search(&g).is_ok();
    c.relations.extend(
        plan.relations
            .iter()
            .enumerate()
            .filter(|(_, r)| played(r.reference) && r.target.is_some_and(played))
            .map(|(i, _)| i),
    );
    dedup(&mut c.relations);
    let nature = explained.lines().map(str::trim).filter(|l| l.starts_with("nature:"));
    c.lines = std::iter::once("nature wins; its moves:".to_string())
        .chain(nature.map(String::from))
        .collect();
    dedup_lines(&mut c.lines);
    c
}

fn same(a: &Origin, b: &Origin) -> bool {
    a.span == b.span && a.what == b.what
}

fn dedup(v: &mut Vec<usize>) {
    v.sort_unstable();
    v.dedup();
}

fn dedup_lines(v: &mut Vec<String>) {
    let mut seen = std::collections::HashSet::new();
    v.retain(|l| seen.insert(l.clone()));
}

/// The words of nature's strategy, a line each, without their indentation.
fn lines(text: &str) -> Vec<String> {
    text.lines().map(|l| l.trim().to_string()).filter(|l| !l.is_empty()).collect()
}
