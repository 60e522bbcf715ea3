//! The paper encoding of a plan given alone (no domain): each timeline becomes a state
//! variable of its own, with one value per token, so that the Plan, StateVar and
//! Observer automata are built as for a plan over a domain.
//!
//! What the domain would say is read from the plan: a token's value may follow only
//! the previous token's (the plan's order); a nature's token (`uncontrollable`, an
//! observation, or named by `--uncontrollable`) lasts what its duration bounds allow
//! (a contingent duration, as in an STNU); a controller's token is unbounded by the
//! "domain" (its plan bounds are enforced anyway). Everything else the plan says of
//! nature's tokens (their end bounds, the relations) is a requirement that the
//! Observer checks: nature may break it, and then the controller loses. An
//! `unallocated` token holds no value, as over a domain (the StateVar's `released`).

use crate::diagnostic::Diagnostic;
use crate::ir::{Domain, Interval, Plan, StateVar, Value};
use crate::plan::names_value_of;
use crate::ta::lower::options::{Options, Resolution};

/// The domain the plan implies, the plan's resolution against it, and E0512 for
/// `--uncontrollable` names that name no token's value.
pub fn domain_of_plan(plan: &Plan, opts: &Options) -> (Domain, Resolution, Vec<Diagnostic>) {
    let mut diags = Vec::new();
    for u in &opts.uncontrollable {
        let named = plan
            .timelines
            .iter()
            .any(|tl| tl.tokens.iter().any(|t| names_value_of(u, &[&tl.name], &t.value)));
        if !named {
            diags.push(Diagnostic::error(
                "E0512",
                format!("`--uncontrollable {u}`: no token of the plan has this value"),
            ));
        }
    }
    let mut res = Resolution {
        timeline_sv: Vec::new(),
        token_value: Vec::new(),
        token_controllable: Vec::new(),
    };
    let mut state_vars = Vec::new();
    for (i, tl) in plan.timelines.iter().enumerate() {
        let mut values: Vec<Value> = Vec::new();
        for t in &tl.tokens {
            if t.unallocated || t.value.is_empty() {
                res.token_value.push(None);
                res.token_controllable.push(!tl.external && t.controllable != Some(false));
                continue;
            }
            let mut name = t.value.clone();
            if values.iter().any(|v| v.name == name) {
                name = format!("{}_{}", t.value, t.id);
            }
            while values.iter().any(|v| v.name == name) {
                name.push('_');
            }
            let natures = tl.external
                || t.controllable == Some(false)
                || opts.uncontrollable.iter().any(|u| names_value_of(u, &[&tl.name], &t.value));
            // the previous allocated token's value is followed by this one's
            let id = values.len();
            if let Some(prev) = values.last_mut() {
                prev.successors.push(id);
            }
            values.push(Value {
                name,
                params: Vec::new(),
                duration: if natures { t.duration } else { Interval::ANY_NONNEG },
                controllable: !natures,
                successors: Vec::new(),
                origin: t.origin.clone(),
            });
            res.token_value.push(Some(id));
            res.token_controllable.push(!natures);
        }
        res.timeline_sv.push(i);
        state_vars.push(StateVar {
            component: tl.name.clone(),
            timeline: tl.name.clone(),
            type_name: tl.name.clone(),
            external: tl.external,
            values,
            origin: tl.origin.clone(),
        });
    }
    let domain = Domain {
        name: plan.name.clone(),
        origin_time: 0,
        horizon: plan.horizon,
        state_vars,
        syncs: Vec::new(),
        par_types: Vec::new(),
        resources: Vec::new(),
        origin: plan.origin.clone(),
    };
    (domain, res, diags)
}
