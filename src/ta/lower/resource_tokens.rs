//! A plan's resource tokens as the automata take them (docs/resources.md, *The resource
//! observer*): a plan of state-variable timelines only, where each resource token is a
//! token whose start and end edges carry its changes of the observer's counters.
//!
//! - A resource token that `EQUALS` a state variable's token (its *twin*,
//!   `plan::resource_twins`, as the synchronizations of PLATINUm's GECKO domains make
//!   them) is that token: the relations that name it are moved onto the twin (as
//!   `plan::project_resources` does).
//! - Any other resource token (a requirement that a synchronization places `DURING` a
//!   token, `BEFORE` one, or with start-start bounds; a plan's token related only by
//!   temporal bounds) gets a timeline of its own, `Resource.timeline.ID`, over a state
//!   variable of one value (the token's, `REQUIREMENT`) added to the domain: the token
//!   is not joined to time 0, so the lowering puts an unallocated interval before it
//!   (`plan::with_gaps`) whose end, the token's start, is the controller's; its end is
//!   the controller's too, unless the plan tags it nature's (`<u>`), with its duration
//!   as nature's bound. The Plan automaton of that timeline is the resource token's own
//!   automaton, and its relations to the other tokens are checked by the Observer as
//!   every relation of the plan.

use crate::ir::{Domain, Interval, Plan, PlanTimeline, StateVar, Token, Value};

/// The plan (and the domain, when a resource token needed a state variable of its own)
/// as the automata take them, and for each resource token (in `Plan::resource_tokens`
/// order) the state-variable timeline and token id whose edges start and end it.
pub struct Folded {
    pub domain: Option<Domain>,
    pub plan: Plan,
    pub places: Vec<(usize, String)>,
}

/// `plan` with its resource timelines folded into state-variable timelines (see the
/// module).
pub fn fold(domain: &Domain, plan: &Plan) -> Folded {
    let twins = crate::plan::resource_twins(plan);
    let n = plan.token_count();
    let mut out = plan.clone();
    out.resources.clear();
    out.resource_relations.clear();
    let mut own_domain: Option<Domain> = None;
    let mut index = Vec::with_capacity(twins.len());
    let mut places = Vec::with_capacity(twins.len());
    for ((r, tok), twin) in plan.resource_tokens().zip(&twins) {
        if let Some(g) = *twin {
            let (tl, k) = plan.token_at(g).expect("a state variable's token");
            places.push((tl, plan.timelines[tl].tokens[k].id.clone()));
            index.push(g);
            continue;
        }
        let resource = &plan.resources[r].name;
        own_domain
            .get_or_insert_with(|| domain.clone())
            .state_vars
            .push(own_state_var(resource, tok));
        index.push(out.token_count());
        out.timelines.push(own_timeline(resource, tok));
        places.push((out.timelines.len() - 1, tok.id.clone()));
    }
    let map = |i: usize| if i >= n { index[i - n] } else { i };
    for r in &plan.resource_relations {
        let r = r.renumbered(map);
        // a resource token's equality with its twin is the twin itself
        if r.target != Some(r.reference) {
            out.relations.push(r);
        }
    }
    Folded { domain: own_domain, plan: out, places }
}

/// The name of a resource token's own timeline and state variable.
fn own_name(resource: &str, tok: &Token) -> (String, String) {
    (resource.to_string(), tok.id.clone())
}

/// The state variable of a resource token's own timeline: one value, the token's, that
/// nature ends when the plan tags the token so (within the token's duration), the
/// controller otherwise (within the plan's bounds).
fn own_state_var(resource: &str, tok: &Token) -> StateVar {
    let (component, timeline) = own_name(resource, tok);
    let controllable = tok.controllable != Some(false);
    let value = Value {
        name: tok.value.clone(),
        params: Vec::new(),
        duration: if controllable { Interval::ANY_NONNEG } else { tok.duration },
        controllable,
        successors: Vec::new(),
        origin: tok.origin.clone(),
    };
    StateVar {
        component,
        timeline,
        type_name: tok.value.clone(),
        external: false,
        values: vec![value],
        origin: tok.origin.clone(),
    }
}

/// The resource token's own timeline: the token alone, with a start of its own.
fn own_timeline(resource: &str, tok: &Token) -> PlanTimeline {
    let (component, timeline) = own_name(resource, tok);
    PlanTimeline {
        name: format!("{component}.{timeline}"),
        external: false,
        tokens: vec![Token { params: Vec::new(), joined: false, ..tok.clone() }],
        origin: tok.origin.clone(),
    }
}
