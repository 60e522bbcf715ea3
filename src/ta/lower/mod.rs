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
    if let Some(d) = resources_refused(domain, plan) {
        return (None, vec![d]);
    }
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

/// E0526: the automata have no resources yet (docs/resources.md); a plan with resource
/// timelines, or over a domain whose synchronizations use a resource, is decided by the
/// STNU path (`stnu::recognise`, whose network holds the resource tokens and their
/// precedences) after `plan::check_profile`.
fn resources_refused(domain: Option<&Domain>, plan: &Plan) -> Option<Diagnostic> {
    let used = domain.and_then(|d| {
        let r = d.syncs.iter().flat_map(|s| &s.bodies).flat_map(|b| &b.uses).next()?;
        Some(d.resources[r.resource].qualified_name())
    });
    let name = plan.resources.first().map(|t| t.name.clone()).or(used)?;
    Some(
        Diagnostic::error("E0526", format!("the resource {name} is not modelled in the automata"))
            .note("a plan with resources is decided on its temporal network: `tgac solve` (auto, or `--algorithm stnu`) when the plan is an STNU (docs/resources.md)"),
    )
}
