//! Renewable resources that no plan can overload (docs/resources.md, *Resources that
//! cannot bind*): every requirement on the resource is made by a synchronization of a
//! value of one and the same state variable, `EQUALS` its trigger, and the requirements of
//! one body ask at most the capacity together; and nothing synchronizes on the resource itself. The tokens of one
//! timeline never overlap, so at most one requirement holds at a time, and the profile
//! never exceeds the capacity. Such a resource is grounded away with W0205 (its
//! requirements, their relations and the constraints on their amounts are dropped), so
//! that the planner has no resource flaws to resolve and the lowering, which has no
//! resources yet, takes the domain.

use super::hir::{BodyH, CompKind, DomainHir, TimelineRef};
use super::resources::{max_amount, room};
use crate::diagnostic::Diagnostic;

/// Whether resource component `c` can never exceed its capacity (see the module).
pub fn never_binds(hir: &DomainHir, c: usize) -> bool {
    let kind = hir.comp_types[hir.components[c].type_id].kind;
    if !matches!(kind, CompKind::Renewable { .. }) {
        return false;
    }
    if hir.syncs.iter().any(|s| s.timeline.component == c) {
        return false;
    }
    let mut trigger: Option<TimelineRef> = None;
    for s in &hir.syncs {
        for b in &s.bodies {
            // the requirements of one body hold together, with their trigger
            let mut together = 0i64;
            for (k, _) in b.targets.iter().enumerate().filter(|(_, t)| t.timeline.component == c) {
                let Some(amount) = max_amount(hir, s.timeline, s.value, b, k) else { return false };
                together = together.saturating_add(amount.max(0));
                if s.value.is_none() || together > room(kind) || !equals_trigger(b, k) {
                    return false;
                }
                if trigger.is_some_and(|tl| tl != s.timeline) {
                    return false;
                }
                trigger = Some(s.timeline);
            }
        }
    }
    true
}

/// Target `k` of `body` has the trigger's interval (`EQUALS` either way).
fn equals_trigger(body: &BodyH, k: usize) -> bool {
    body.relations.iter().any(|r| {
        r.name.eq_ignore_ascii_case("EQUALS")
            && ((r.from == 0 && r.to == Some(k + 1)) || (r.from == k + 1 && r.to == Some(0)))
    })
}

/// W0205 on resource component `c`, grounded away.
pub fn grounded_away(hir: &DomainHir, c: usize) -> Diagnostic {
    let comp = &hir.components[c];
    let ty = &hir.comp_types[comp.type_id];
    Diagnostic::warning(
        "W0205",
        format!("resource `{}` can never exceed its capacity: grounded away", comp.name),
    )
    .at(comp.span, "no plan can overload this resource")
    .note(format!(
        "every requirement on it equals a token of one state variable and asks at most its capacity ({}), so at most one holds at a time",
        room(ty.kind)
    ))
}

/// `body` without its targets on the components in `dropped`: the relations that
/// name them go, the others are renumbered, and the constraints that name only
/// variables of dropped targets go.
pub fn without(body: &BodyH, dropped: &[usize]) -> BodyH {
    let gone = |k: usize| dropped.contains(&body.targets[k].timeline.component);
    let mut index = vec![Some(0)];
    let mut next = 1;
    for k in 0..body.targets.len() {
        index.push((!gone(k)).then(|| {
            next += 1;
            next - 1
        }));
    }
    let mut out = body.clone();
    out.targets = body
        .targets
        .iter()
        .enumerate()
        .filter(|(k, _)| !gone(*k))
        .map(|(_, t)| t.clone())
        .collect();
    out.relations = body
        .relations
        .iter()
        .filter_map(|r| {
            let mut r = r.clone();
            r.from = index[r.from]?;
            r.to = match r.to {
                Some(t) => Some(index[t]?),
                None => None,
            };
            Some(r)
        })
        .collect();
    let vars_of = |t: &super::hir::TargetH| -> Vec<String> {
        t.args
            .iter()
            .filter_map(|a| match a {
                crate::ir::ParamArg::Var { name, .. } => Some(name.clone()),
                _ => None,
            })
            .collect()
    };
    let dropped_vars: Vec<String> = body
        .targets
        .iter()
        .enumerate()
        .filter(|(k, _)| gone(*k))
        .flat_map(|(_, t)| vars_of(t))
        .collect();
    let mut kept_vars: Vec<String> = out.targets.iter().flat_map(vars_of).collect();
    kept_vars.extend(body.trigger_args.iter().filter_map(|a| match a {
        crate::ir::ParamArg::Var { name, .. } => Some(name.clone()),
        _ => None,
    }));
    out.constraints.retain(|c| {
        !c.terms.iter().any(|(_, v)| dropped_vars.contains(v) && !kept_vars.contains(v))
    });
    out
}
