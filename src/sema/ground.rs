//! Grounding: a resolved domain becomes the [`ir::Domain`] — one state variable
//! per timeline of a component, values with durations, successors and
//! controllability, synchronizations with relations expanded into point constraints;
//! one resource per timeline of a resource component that can bind, and the uses the
//! bodies make of them (`ir::resource`).

use super::hir::{DomainHir, TimelineRef};
use crate::diagnostic::Diagnostic;
use crate::ir::{self, RelationLibrary};
use crate::source::Origin;

pub fn lower_domain(hir: &DomainHir) -> (Option<ir::Domain>, Vec<Diagnostic>) {
    let mut diags = Vec::new();
    let mut svs = Vec::new();
    let mut index: Vec<(TimelineRef, usize)> = Vec::new();
    let mut dropped = Vec::new();
    let mut resources = Vec::new();
    let mut res_index: Vec<(TimelineRef, usize)> = Vec::new();
    for (c, comp) in hir.components.iter().enumerate() {
        let ty = &hir.comp_types[comp.type_id];
        if ty.kind.is_resource() && super::unbound_resources::never_binds(hir, c) {
            diags.push(super::unbound_resources::grounded_away(hir, c));
            dropped.push(c);
            continue;
        }
        if let Some(kind) = resource_kind(ty.kind) {
            for (t, tl) in comp.timelines.iter().enumerate() {
                res_index.push((TimelineRef { component: c, timeline: t }, resources.len()));
                resources.push(ir::Resource {
                    component: comp.name.clone(),
                    timeline: tl.name.clone(),
                    type_name: ty.name.clone(),
                    kind,
                    origin: Origin::new(tl.span, format!("resource {}.{}", comp.name, tl.name)),
                });
            }
            continue;
        }
        for t in 0..comp.timelines.len() {
            index.push((TimelineRef { component: c, timeline: t }, svs.len()));
            svs.push(state_var(hir, c, t));
        }
    }
    let sv_of = |tl: TimelineRef| index.iter().find(|(r, _)| *r == tl).map(|(_, i)| *i);
    let res_of = |tl: TimelineRef| res_index.iter().find(|(r, _)| *r == tl).map(|(_, i)| *i);
    let mut syncs = Vec::new();
    for s in &hir.syncs {
        let (Some(sv), Some(value)) = (sv_of(s.timeline), s.value) else {
            if res_of(s.timeline).is_some() {
                diags.push(
                    Diagnostic::error(
                        "E0228",
                        format!("a synchronization on the resource {}", hir.qualified(s.timeline)),
                    )
                    .at(s.span, "triggered by a resource's token")
                    .help("tgac plans resources used by state variables' synchronizations; a synchronization triggered on a resource is not supported"),
                );
            }
            continue;
        };
        let bodies = s
            .bodies
            .iter()
            .map(|b| super::unbound_resources::without(b, &dropped))
            .filter_map(|b| body(hir, &b, &sv_of, &res_of, &mut diags))
            .collect();
        let origin =
            Origin::new(s.span, format!("synchronization of {}", hir.qualified(s.timeline)));
        syncs.push(ir::Synchronization { sv, value, bodies, origin });
    }
    if diagnostics_have_errors(&diags) {
        return (None, diags);
    }
    let domain = ir::Domain {
        name: hir.name.clone(),
        origin_time: hir.origin,
        horizon: hir.horizon,
        state_vars: svs,
        syncs,
        par_types: hir.par_types.iter().map(par_type).collect(),
        resources,
        origin: Origin::new(hir.span, format!("domain {}", hir.name)),
    };
    (Some(domain), diags)
}

pub(super) fn resource_kind(kind: super::hir::CompKind) -> Option<ir::ResourceKind> {
    use super::hir::CompKind;
    match kind {
        CompKind::Renewable { capacity } => Some(ir::ResourceKind::Renewable { capacity }),
        CompKind::Consumable { limits: [min, max, initial] } => {
            Some(ir::ResourceKind::Consumable { min, max, initial })
        }
        _ => None,
    }
}

fn par_type(p: &super::hir::ParTypeH) -> ir::ParType {
    use super::hir::ParKind;
    let finite = |v: i64| (v != i64::MIN && v != i64::MAX).then_some(v);
    let kind = match &p.kind {
        ParKind::Numeric { lo, hi } => ir::ParDomain::Numeric { lo: finite(*lo), hi: finite(*hi) },
        ParKind::Enumeration(lits) => ir::ParDomain::Enumeration(lits.clone()),
    };
    ir::ParType { name: p.name.clone(), kind }
}

fn diagnostics_have_errors(d: &[Diagnostic]) -> bool {
    crate::diagnostic::has_errors(d)
}

fn state_var(hir: &DomainHir, c: usize, t: usize) -> ir::StateVar {
    let comp = &hir.components[c];
    let tl = &comp.timelines[t];
    let ty = &hir.comp_types[comp.type_id];
    let values = ty
        .values
        .iter()
        .map(|v| ir::Value {
            name: v.name.clone(),
            params: v.params.iter().map(|p| hir.par_types[*p].name.clone()).collect(),
            duration: v.duration,
            controllable: !(v.uncontrollable || tl.external),
            successors: v.successors.clone(),
            origin: Origin::new(
                v.transition.unwrap_or(v.span),
                format!("value {} of {}", v.name, ty.name),
            ),
        })
        .collect();
    ir::StateVar {
        component: comp.name.clone(),
        timeline: tl.name.clone(),
        type_name: ty.name.clone(),
        external: tl.external,
        values,
        origin: Origin::new(tl.span, format!("timeline {}.{}", comp.name, tl.name)),
    }
}

fn body(
    hir: &DomainHir,
    b: &super::hir::BodyH,
    sv_of: &dyn Fn(TimelineRef) -> Option<usize>,
    res_of: &dyn Fn(TimelineRef) -> Option<usize>,
    diags: &mut Vec<Diagnostic>,
) -> Option<ir::SyncBody> {
    let mut targets = Vec::new();
    let mut uses = Vec::new();
    // the body's token k (0 = trigger) in the IR's numbering: targets, then uses
    let mut renumber = vec![0usize; b.targets.len() + 1];
    let mut use_of = Vec::new();
    for (k, t) in b.targets.iter().enumerate() {
        let what = format!("token variable {} on {}", t.var, hir.qualified(t.timeline));
        let origin = Origin::new(t.span, what);
        match (sv_of(t.timeline), t.value, res_of(t.timeline), t.use_kind, t.args.first()) {
            (Some(sv), Some(value), ..) => {
                renumber[k + 1] = targets.len() + 1;
                targets.push(ir::SyncTarget {
                    var: t.var.clone(),
                    sv,
                    value,
                    flag: t.flag,
                    args: t.args.clone(),
                    origin,
                });
            }
            (_, _, Some(resource), Some(kind), Some(amount)) => {
                use_of.push(k + 1);
                uses.push(ir::ResourceUse {
                    var: t.var.clone(),
                    resource,
                    kind,
                    amount: match amount {
                        ir::ParamArg::Const(c) => ir::Amount::Const(c.parse().unwrap_or(0)),
                        ir::ParamArg::Var { name, binding } => ir::Amount::Var {
                            name: name.clone(),
                            binding: binding.as_ref().and_then(|b| b.parse().ok()),
                        },
                    },
                    origin,
                });
            }
            _ => {
                diags.push(
                    Diagnostic::error("E0228", format!("token `{}` cannot be grounded", t.var))
                        .at(t.span, "not a value of a state variable nor a use of a resource"),
                );
                return None;
            }
        }
    }
    for (j, &k) in use_of.iter().enumerate() {
        renumber[k] = targets.len() + 1 + j;
    }
    let mut relations = Vec::new();
    let mut use_relations = Vec::new();
    for r in &b.relations {
        let mut r = r.clone();
        r.from = renumber[r.from];
        r.to = r.to.map(|t| renumber[t]);
        let Some(x) = expand(&hir.library, &r) else { continue };
        let on_use = |i: usize| i > targets.len();
        if on_use(x.reference) || x.target.is_some_and(on_use) {
            use_relations.push(x);
        } else {
            relations.push(x);
        }
    }
    Some(ir::SyncBody {
        trigger_args: b.trigger_args.clone(),
        targets,
        relations,
        constraints: b.constraints.clone(),
        uses,
        use_relations,
        origin: Origin::new(b.span, "synchronization body"),
    })
}

pub fn expand(lib: &RelationLibrary, r: &super::hir::RelationH) -> Option<ir::Relation> {
    let def = lib.get(&r.name)?;
    let constraints = lib.expand(def, r.from, r.to, &r.bounds).ok()?;
    Some(ir::Relation {
        name: def.name.clone(),
        reference: r.from,
        target: r.to,
        bounds: if r.bounds.is_empty() { def.defaults.clone() } else { r.bounds.clone() },
        constraints,
        origin: Origin::new(r.span, format!("relation {}", def.name)),
    })
}
