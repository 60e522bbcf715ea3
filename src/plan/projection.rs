//! A plan with resources as a plan of state variables alone (docs/resources.md,
//! *Resources in the automata and in PLATINUm's text*): when every resource token
//! `EQUALS` a token of a state variable (as the synchronizations of PLATINUm's GECKO
//! domains make them), each relation that names a resource token is moved onto that
//! twin, and the resource timelines are dropped. The precedences the planner posted
//! between resource tokens so become precedences between the state variables' tokens,
//! which PLATINUm's plan text and the automata can carry.

use crate::ir::{Interval, Plan, Relation, TokenPoint};

/// The plan without resource timelines, their relations moved onto the state-variable
/// tokens they equal; `None` when a resource token equals none.
pub fn project_resources(plan: &Plan) -> Option<Plan> {
    let n = plan.token_count();
    let (twin, equalities) = twins(plan);
    let twin: Vec<usize> = twin.into_iter().collect::<Option<_>>()?;
    let map = |i: usize| if i >= n { twin[i - n] } else { i };
    let mut out = plan.clone();
    out.resources.clear();
    out.resource_relations.clear();
    for (i, r) in plan.resource_relations.iter().enumerate() {
        if equalities[i] {
            continue;
        }
        let r = r.renumbered(map);
        if r.target != Some(r.reference) {
            out.relations.push(r);
        }
    }
    Some(out)
}

/// The state-variable token each resource token equals (in [`Plan::resource_tokens`]
/// order, global indices), `None` for one that equals none.
pub fn resource_twins(plan: &Plan) -> Vec<Option<usize>> {
    twins(plan).0
}

/// The twins, and which resource relations are the equalities that make them.
fn twins(plan: &Plan) -> (Vec<Option<usize>>, Vec<bool>) {
    let n = plan.token_count();
    let mut twin: Vec<Option<usize>> = vec![None; plan.resource_tokens().count()];
    let mut equalities = vec![false; plan.resource_relations.len()];
    for (i, r) in plan.resource_relations.iter().enumerate() {
        let Some((res, sv)) = equality(r, n) else { continue };
        if twin[res - n].is_none() {
            twin[res - n] = Some(sv);
            equalities[i] = true;
        }
    }
    (twin, equalities)
}

/// `(resource token, state-variable token)` when `r` makes their starts and their ends
/// equal (`EQUALS`, either way round).
fn equality(r: &Relation, n: usize) -> Option<(usize, usize)> {
    let t = r.target?;
    let (res, sv) = match (r.reference >= n, t >= n) {
        (true, false) => (r.reference, t),
        (false, true) => (t, r.reference),
        _ => return None,
    };
    let zero = Interval::exactly(0);
    let joins = |end: fn(usize) -> TokenPoint| {
        r.constraints.iter().any(|c| {
            c.bounds == zero
                && ((c.from == end(res) && c.to == end(sv))
                    || (c.from == end(sv) && c.to == end(res)))
        })
    };
    (joins(TokenPoint::Start) && joins(TokenPoint::End)).then_some((res, sv))
}
