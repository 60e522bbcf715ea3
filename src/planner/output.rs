//! A complete partial plan written as an [`ir::Plan`]: timelines in the domain's
//! order with their tokens in time order, end bounds as propagated, durations as the
//! domain gives them (nature's bounds are never squeezed), ground parameters, and
//! every relation the planner relied on (transitions as `MEETS`, synchronizations
//! as the relations of their bodies, the problem's relations), and one resource
//! timeline per resource used, with the relations that tie its tokens to the others
//! and the precedences the resource's flaws posted (`BEFORE [0, +INF]`).

use super::model::Model;
use super::search::{Node, USE_BASE};
use crate::ir::{self, Interval, TokenPoint};
use crate::source::Origin;

/// The plan of a node without flaws. `nature` says which values' ends nature decides
/// (they are written `<u>` on planned timelines).
pub fn write(
    m: &Model,
    node: &Node,
    name: &str,
    nature: &dyn Fn(usize, usize) -> bool,
) -> ir::Plan {
    let mut params = node.params.clone();
    let _ = params.ground();
    let mut index = vec![usize::MAX; node.toks.len()];
    let mut next = 0;
    let mut timelines = Vec::new();
    let mut used_ids: std::collections::HashSet<String> =
        m.elements.iter().map(|e| e.id.clone()).collect();
    for (sv, seq) in node.seqs.iter().enumerate() {
        if seq.is_empty() {
            continue;
        }
        let s = &m.domain.state_vars[sv];
        let mut tokens = Vec::new();
        for &t in seq {
            index[t] = next;
            next += 1;
            let tok = &node.toks[t];
            let value = &s.values[tok.value];
            let id = match tok.element {
                Some(e) => m.elements[e].id.clone(),
                None => fresh_id(t, &mut used_ids),
            };
            let ps = tok
                .params
                .iter()
                .enumerate()
                .map(|(i, p)| {
                    let v = params.value(*p).unwrap_or(params.range(*p).0);
                    m.show_param(sv, tok.value, i, v)
                })
                .collect();
            let natures = nature(sv, tok.value);
            // an observed fact is nature's own description of that token
            let duration = match tok.element {
                Some(e) if !natures => intersect(value.duration, m.elements[e].duration),
                Some(e) if s.external => observed_duration(m, node, t, e),
                _ => value.duration,
            };
            tokens.push(ir::Token {
                id,
                value: value.name.clone(),
                params: ps,
                end: node.stn.bounds(tok.end),
                duration,
                controllable: (natures && !s.external).then_some(false),
                unallocated: false,
                joined: true,
                origin: Origin::new(Default::default(), "planned token"),
            });
        }
        mark_start_at_zero(&mut tokens);
        timelines.push(ir::PlanTimeline {
            name: s.qualified_name(),
            external: s.external,
            tokens,
            origin: Origin::new(Default::default(), "planned timeline"),
        });
    }
    for t in 0..node.toks.len() {
        if index[t] == usize::MAX {
            index[t] = index[node.rep(t)];
        }
    }
    let relations = node
        .relations
        .iter()
        .filter_map(|r| remap(r, &index))
        .filter(|r| r.target != Some(r.reference))
        .collect();
    let (resources, resource_relations) =
        resource_timelines(m, node, &params, next, &index, &mut used_ids);
    ir::Plan {
        name: name.to_string(),
        domain: m.domain.name.clone(),
        horizon: m.horizon,
        timelines,
        relations,
        resources,
        resource_relations,
        origin: Origin::new(Default::default(), "plan made by tgac plan"),
    }
}

/// The resource timelines of `node` (their tokens numbered from `first`), and the
/// relations that name their tokens (`index`: the plan index of each token of `toks`).
fn resource_timelines(
    m: &Model,
    node: &Node,
    params: &super::params::Params,
    first: usize,
    index: &[usize],
    used: &mut std::collections::HashSet<String>,
) -> (Vec<ir::PlanTimeline>, Vec<ir::Relation>) {
    let mut of_use = vec![usize::MAX; node.uses.len()];
    let mut next = first;
    let mut timelines = Vec::new();
    for (r, res) in m.domain.resources.iter().enumerate() {
        let mut tokens = Vec::new();
        for (j, u) in node.uses.iter().enumerate().filter(|(_, u)| u.resource == r) {
            of_use[j] = next;
            next += 1;
            let amount = params.value(u.amount).unwrap_or(params.range(u.amount).1);
            let (s, e) = (node.stn.bounds(u.start), node.stn.bounds(u.end));
            let longest = e.ub.map(|eu| eu - s.lb);
            tokens.push(ir::Token {
                id: fresh_use_id(j, used),
                value: u.kind.name().to_string(),
                params: vec![amount.to_string()],
                end: e,
                duration: Interval::new(0, longest),
                controllable: None,
                unallocated: false,
                joined: false,
                origin: Origin::new(Default::default(), "resource token"),
            });
        }
        if !tokens.is_empty() {
            timelines.push(ir::PlanTimeline {
                name: res.qualified_name(),
                external: false,
                tokens,
                origin: Origin::new(Default::default(), "planned resource timeline"),
            });
        }
    }
    let map: Vec<usize> = index.to_vec();
    let at = |i: usize| {
        if i >= USE_BASE { of_use.get(i - USE_BASE).copied() } else { map.get(i).copied() }
            .filter(|&x| x != usize::MAX)
    };
    let mut relations: Vec<ir::Relation> =
        node.use_relations.iter().filter_map(|r| remap_with(r, &at)).collect();
    for &(a, b) in &node.precedences {
        let (a, b) = (of_use[a], of_use[b]);
        relations.push(ir::Relation {
            name: "BEFORE".into(),
            reference: a,
            target: Some(b),
            bounds: vec![Interval::ANY_NONNEG],
            constraints: vec![ir::PointConstraint {
                from: TokenPoint::End(a),
                to: TokenPoint::Start(b),
                bounds: Interval::ANY_NONNEG,
            }],
            origin: Origin::new(Default::default(), "precedence of a resource's uses"),
        });
    }
    (timelines, relations)
}

/// The first token of a timeline starts at 0: its duration is its end. Written so
/// (duration bound = end bound, the mark `plan::read_timelines` reads as a start at 0
/// in plans that write their joins as MEETS), the plan read back keeps the start at
/// 0. Nature's first tokens keep their bounds (never squeezed).
fn mark_start_at_zero(tokens: &mut [ir::Token]) {
    if let Some(first) = tokens.first_mut()
        && first.controllable != Some(false)
    {
        let d = intersect(first.duration, first.end);
        first.duration = d;
        first.end = d;
    }
}

/// What nature promises of an observed fact's token ([`super::facts::promised_duration`]
/// over the propagated windows of its start and end): the link `stnu::recognise` reads
/// when the end bound is implied by the start and this duration.
fn observed_duration(m: &Model, node: &Node, t: usize, e: usize) -> Interval {
    let tok = &node.toks[t];
    let value = m.domain.state_vars[tok.sv].values[tok.value].duration;
    let mut fact = m.elements[e].clone();
    fact.start = node.stn.bounds(tok.start);
    fact.end = node.stn.bounds(tok.end);
    super::facts::promised_duration(value, &fact)
        .unwrap_or_else(|| intersect(value, m.elements[e].duration))
}

fn fresh_use_id(j: usize, used: &mut std::collections::HashSet<String>) -> String {
    let mut k = j;
    loop {
        let id = format!("r{k}");
        if used.insert(id.clone()) {
            return id;
        }
        k += 1000;
    }
}

fn fresh_id(t: usize, used: &mut std::collections::HashSet<String>) -> String {
    let mut k = t;
    loop {
        let id = format!("t{k}");
        if used.insert(id.clone()) {
            return id;
        }
        k += 1000;
    }
}

fn intersect(a: Interval, b: Interval) -> Interval {
    let ub = match (a.ub, b.ub) {
        (Some(x), Some(y)) => Some(x.min(y)),
        (x, None) => x,
        (None, y) => y,
    };
    Interval::new(a.lb.max(b.lb), ub)
}

fn remap(r: &ir::Relation, index: &[usize]) -> Option<ir::Relation> {
    remap_with(r, &|i: usize| index.get(i).copied().filter(|&x| x != usize::MAX))
}

fn remap_with(r: &ir::Relation, map: &dyn Fn(usize) -> Option<usize>) -> Option<ir::Relation> {
    let mut r = r.clone();
    r.reference = map(r.reference)?;
    r.target = match r.target {
        Some(t) => Some(map(t)?),
        None => None,
    };
    for c in &mut r.constraints {
        for p in [&mut c.from, &mut c.to] {
            *p = match *p {
                TokenPoint::Start(i) => TokenPoint::Start(map(i)?),
                TokenPoint::End(i) => TokenPoint::End(map(i)?),
                TokenPoint::Zero => TokenPoint::Zero,
            };
        }
    }
    Some(r)
}

/// Needless tokens of a complete plan: on a planned timeline, a token between two tokens
/// of the same value and parameters that neither the problem nor any relation but a
/// transition's `MEETS` asks for: a move to where the robot already is, a pointing it
/// already has.
pub fn detours(m: &Model, node: &Node) -> usize {
    let mut required: Vec<bool> = node.toks.iter().map(|t| t.element.is_some()).collect();
    for r in node.relations.iter().filter(|r| r.name != "MEETS") {
        if let Some(t) = r.target {
            required[node.rep(t)] = true;
        }
    }
    let same = |a: usize, b: usize| {
        let (a, b) = (&node.toks[a], &node.toks[b]);
        a.value == b.value
            && a.params.iter().zip(b.params.iter()).all(|(x, y)| {
                node.params.find(*x) == node.params.find(*y)
                    || node.params.value(*x).is_some_and(|v| node.params.value(*y) == Some(v))
            })
    };
    (0..node.seqs.len())
        .filter(|&sv| !m.domain.state_vars[sv].external)
        .map(|sv| {
            let seq: Vec<usize> = node.seqs[sv].iter().copied().collect();
            seq.windows(3).filter(|w| same(w[0], w[2]) && !required[w[1]]).count()
        })
        .sum()
}
