//! Lowering of a ground domain and a flexible plan (the IR) to a network of timed
//! game automata: the paper's encoding ([`paper`], the default) and the plan2tiga
//! encoding ([`plan2tiga`]).
//!
//! Both are pure functions: `ir::Domain` + `ir::Plan` (+ [`Options`]) in, a
//! [`Network`] and diagnostics out. The resolution of the plan against the domain
//! (timeline → state variable, token → value, controllability) is the plan checks'
//! own (`plan::resolve_with`, through [`resolve`]), so the lowering sees the same
//! facts as `tgac check` and needs nothing but the IR.

mod clocks;
mod gaps;
mod implied;
mod naming;
mod options;
pub mod paper;
pub mod plan2tiga;
mod plan2tiga_resources;
pub mod resource_model;
pub mod resource_tokens;

pub use crate::plan::{names_value, names_value_of};
pub(crate) use naming::horizon as plan_horizon;
pub use naming::{Event, event_of};
pub use options::{Encoding, Options, Resolution, resolve, value_controllable};

use super::Network;
use crate::diagnostic::Diagnostic;
use crate::ir::{Domain, Plan};

/// Lowers with the encoding of `opts`. Without a domain the paper encoding reads
/// what it needs from the plan (`paper::lower_alone`); the plan2tiga one uses the
/// domain only for controllability when given. A plan with resource timelines gets the
/// resource observer ([`resource_model`]) over its resource tokens as the automata take
/// them ([`resource_tokens`]), in either encoding.
pub fn lower(
    domain: Option<&Domain>,
    plan: &Plan,
    opts: &Options,
) -> (Option<Network>, Vec<Diagnostic>) {
    let folded;
    let (domain, plan, counters) = match resources(domain, plan) {
        Ok(Some((f, counters))) => {
            folded = f;
            (folded.domain.as_ref().or(domain), &folded.plan, counters)
        }
        Ok(None) => (domain, plan, Vec::new()),
        Err(d) => return (None, vec![d]),
    };
    let gapped = joined_plan(plan);
    let plan = gapped.as_ref().unwrap_or(plan);
    match (opts.encoding, domain) {
        (Encoding::Paper, Some(d)) => paper::lower_observed(d, plan, opts, counters),
        (Encoding::Paper, None) => paper::lower_alone(plan, opts),
        (Encoding::Plan2tiga, d) => plan2tiga::lower_observed(d, plan, opts, &counters),
    }
}

/// A plan with resources as the automata take it (the executive's model of the zones'
/// controller): its resource tokens folded into state-variable timelines
/// ([`resource_tokens::fold`]) and its unallocated intervals made tokens, with the
/// domain when a resource token needed a state variable of its own.
pub fn automata_plan(domain: &Domain, plan: &Plan) -> (Plan, Option<Domain>) {
    let f = resource_tokens::fold(domain, plan);
    (joined_plan(&f.plan).unwrap_or(f.plan), f.domain)
}

/// The plan with its unallocated intervals made tokens (as both encodings take it), so
/// that every token is joined to the one before it; `None` when every token is.
pub fn joined_plan(plan: &Plan) -> Option<Plan> {
    (!plan.tokens().all(|(_, t)| t.joined)).then(|| gaps::explicit_gaps(plan))
}

fn refused(name: &str, why: &str, help: &str) -> Diagnostic {
    Diagnostic::error("E0526", format!("the resource {name} is not modelled in the automata"))
        .note(why.to_string())
        .help(help.to_string())
}

/// A plan with resources for the automata (docs/resources.md, *The resource observer*):
/// the plan with its resource tokens folded into state-variable timelines
/// ([`resource_tokens::fold`]: a twin's token, or a timeline of its own), and the
/// observer's counters of those tokens' starts and ends. E0526 when that cannot be: the
/// plan has no timeline of a resource the domain's synchronizations use (nothing says
/// which of its tokens use it), or there is no domain. `Ok(None)`: no resources.
fn resources(
    domain: Option<&Domain>,
    plan: &Plan,
) -> Result<Option<(resource_tokens::Folded, Vec<resource_model::Counter>)>, Diagnostic> {
    let used = domain.and_then(|d| {
        let r = d.syncs.iter().flat_map(|s| &s.bodies).flat_map(|b| &b.uses).next()?;
        Some(d.resources[r.resource].qualified_name())
    });
    let Some(name) = plan.resources.first().map(|t| t.name.clone()).or(used) else {
        return Ok(None);
    };
    let help = "a plan with resources is decided on its temporal network: `tgac solve` (auto, or `--algorithm stnu`) when the plan is an STNU (docs/resources.md)";
    if plan.resources.is_empty() {
        return Err(refused(
            &name,
            "the plan has no timeline of it and its tokens could not be derived from the synchronizations (W0334), so nothing says which of its tokens use it",
            help,
        ));
    }
    let Some(d) = domain else {
        return Err(refused(&name, "the plan's resources need their domain", help));
    };
    let folded = resource_tokens::fold(d, plan);
    let counters = resource_model::counters(plan, d, &folded.places)
        .map_err(|why| refused(&name, &why, help))?;
    Ok(Some((folded, counters)))
}
