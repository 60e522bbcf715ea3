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

pub use crate::plan::{names_value, names_value_of};
pub(crate) use naming::horizon as plan_horizon;
pub use naming::{Event, event_of};
pub use options::{Encoding, Options, Resolution, resolve, value_controllable};

use super::Network;
use crate::diagnostic::Diagnostic;
use crate::ir::{Domain, Plan};

/// Lowers with the encoding of `opts`. Without a domain the paper encoding reads
/// what it needs from the plan (`paper::lower_alone`); the plan2tiga one uses the
/// domain only for controllability when given.
pub fn lower(
    domain: Option<&Domain>,
    plan: &Plan,
    opts: &Options,
) -> (Option<Network>, Vec<Diagnostic>) {
    let projected;
    let plan = match resources(domain, plan) {
        Ok(Some(p)) => {
            projected = p;
            &projected
        }
        Ok(None) => plan,
        Err(d) => return (None, vec![d]),
    };
    let gapped;
    let plan = if plan.tokens().all(|(_, t)| t.joined) {
        plan
    } else {
        gapped = gaps::explicit_gaps(plan);
        &gapped
    };
    match (opts.encoding, domain) {
        (Encoding::Paper, Some(d)) => paper::lower(d, plan, opts),
        (Encoding::Paper, None) => paper::lower_alone(plan, opts),
        (Encoding::Plan2tiga, d) => plan2tiga::lower(d, plan, opts),
    }
}

/// A plan with resources for the automata, which have no resource observer yet
/// (docs/resources.md): when its profile is safe (`plan::check_profile`: its
/// precedences already keep every resource within bounds) and every resource token
/// equals a token of a state variable, the plan with its resource relations moved onto
/// those tokens (`plan::project_resources`) — every run the automata accept then meets
/// the precedences, so no resource leaves its bounds. Otherwise E0526; `Ok(None)`: no
/// resources.
fn resources(domain: Option<&Domain>, plan: &Plan) -> Result<Option<Plan>, Diagnostic> {
    let used = domain.and_then(|d| {
        let r = d.syncs.iter().flat_map(|s| &s.bodies).flat_map(|b| &b.uses).next()?;
        Some(d.resources[r.resource].qualified_name())
    });
    let Some(name) = plan.resources.first().map(|t| t.name.clone()).or(used) else {
        return Ok(None);
    };
    let refused = |why: &str| {
        Diagnostic::error("E0526", format!("the resource {name} is not modelled in the automata"))
            .note(why.to_string())
            .note("a plan with resources is decided on its temporal network: `tgac solve` (auto, or `--algorithm stnu`) when the plan is an STNU (docs/resources.md)")
    };
    if plan.resources.is_empty() {
        return Err(refused(
            "the plan has no timeline of it, so nothing says which of its tokens use it",
        ));
    }
    let Some(d) = domain else { return Err(refused("the plan's resources need their domain")) };
    let resolved = crate::plan::resolve_with(plan, d, &[]).0;
    let stn = crate::ir::stn::Stn::from_plan(plan, resolved.as_ref(), Some(d));
    if crate::diagnostic::has_errors(&crate::plan::check_profile(plan, d, &stn)) {
        return Err(refused(
            "its profile is not safe (E0332, E0333): the automata cannot tell a run that overloads it",
        ));
    }
    match crate::plan::project_resources(plan) {
        Some(p) => Ok(Some(p)),
        None => Err(refused(
            "a resource token equals no token of a state variable, so its precedences have no place in the automata",
        )),
    }
}
