//! tgac's own PLAN unit → [`ir::Plan`]: timelines of tokens with end and
//! duration bounds, observed timelines, resource timelines (a `TIMELINE` of a
//! resource, or whose tokens are all `REQUIREMENT`, `PRODUCTION` or `CONSUMPTION`:
//! [`ir::Plan::resources`]), relations between named tokens expanded into point
//! constraints over global token indices (those naming a resource token in
//! [`ir::Plan::resource_relations`]).

use super::bounds;
use super::hir::{DomainHir, RelationH, TimelineRef};
use super::params::{self, Scope};
use super::relations;
use super::resolve::{Names, unknown_value};
use super::sync::find_timeline;
use crate::diagnostic::Diagnostic;
use crate::ir::{self, Interval, RelationLibrary};
use crate::source::Origin;
use crate::syntax::ast::{self, Literal, NumKind, ParValue, PlanItem};

/// Converts a PLAN unit. With a domain, timelines, values and parameters are
/// checked against it; token names in relations are always resolved.
pub fn lower_plan(
    plan: &ast::Plan,
    domain: Option<&DomainHir>,
    library: &RelationLibrary,
) -> (Option<ir::Plan>, Vec<Diagnostic>) {
    let mut diags = Vec::new();
    let horizon = horizon(plan, domain, &mut diags);
    let mut names = Names::new("token");
    let mut timelines = Vec::new();
    let mut resources = Vec::new();
    for item in &plan.items {
        if let PlanItem::Timeline(t) = item {
            if super::plan_resources::is_resource(t, domain) {
                let kind = domain.and_then(|d| {
                    let r = resolve_timeline(d, t, &mut diags)?;
                    Some((d.type_of(r).kind, d.type_of(r).name.clone()))
                });
                resources.push(super::plan_resources::timeline(t, kind, &mut names, &mut diags));
            } else {
                timelines.push(timeline(t, domain, &mut names, &mut diags));
            }
        }
    }
    let ids: Vec<String> = timelines
        .iter()
        .chain(&resources)
        .flat_map(|tl| &tl.tokens)
        .map(|k| k.id.clone())
        .collect();
    let n_tokens: usize = timelines.iter().map(|t| t.tokens.len()).sum();
    let (resource_relations, relations): (Vec<_>, Vec<_>) = plan
        .items
        .iter()
        .filter_map(|i| if let PlanItem::Relation(u) = i { Some(u) } else { None })
        .filter_map(|u| relation(library, u, &ids, &mut diags))
        .partition(|r| r.reference >= n_tokens || r.target.is_some_and(|t| t >= n_tokens));
    if crate::diagnostic::has_errors(&diags) {
        return (None, diags);
    }
    let origin = Origin::new(plan.span, format!("plan {}", plan.name.text));
    let plan = ir::Plan {
        name: plan.name.text.clone(),
        domain: plan.domain.text.clone(),
        horizon: horizon.unwrap_or(0),
        timelines,
        relations,
        resources,
        resource_relations,
        origin,
    };
    (Some(plan), diags)
}

fn horizon(
    plan: &ast::Plan,
    domain: Option<&DomainHir>,
    diags: &mut Vec<Diagnostic>,
) -> Option<i64> {
    let hs: Vec<(&ast::Num, crate::source::Span)> = plan
        .items
        .iter()
        .filter_map(|i| if let PlanItem::Horizon(n, s) = i { Some((n, *s)) } else { None })
        .collect();
    for (_, extra) in hs.iter().skip(1) {
        diags.push(
            Diagnostic::error("E0201", "a plan has one HORIZON")
                .at(*extra, "second HORIZON")
                .also(hs[0].1, "first"),
        );
    }
    match hs.first() {
        Some((n, _)) => match n.kind {
            NumKind::Int(h) if h >= 0 => Some(h),
            _ => {
                diags.push(
                    Diagnostic::error("E0226", "the horizon must be a non-negative number")
                        .at(n.span, ""),
                );
                None
            }
        },
        None => {
            let h = domain.map(|d| d.horizon);
            if h.is_none() {
                diags.push(
                    Diagnostic::error("E0233", format!("plan `{}` has no HORIZON", plan.name.text))
                        .at(plan.name.span, "the horizon is unknown")
                        .help("add `HORIZON 100;` or give the plan's domain"),
                );
            }
            h
        }
    }
}

fn timeline(
    t: &ast::PlanTimeline,
    domain: Option<&DomainHir>,
    names: &mut Names,
    diags: &mut Vec<Diagnostic>,
) -> ir::PlanTimeline {
    let name = match &t.timeline {
        Some(tl) => format!("{}.{}", t.component.text, tl.text),
        None => t.component.text.clone(),
    };
    let resolved = domain.and_then(|d| resolve_timeline(d, t, diags).map(|r| (d, r)));
    let external = t.observed || resolved.is_some_and(|(d, r)| d.timeline(r).external);
    let mut tokens = Vec::new();
    for k in &t.tokens {
        if names.add(&k.id, diags) {
            tokens.push(token(k, resolved, diags));
        }
    }
    ir::PlanTimeline { name, external, tokens, origin: Origin::new(t.span, "plan timeline") }
}

fn resolve_timeline(
    d: &DomainHir,
    t: &ast::PlanTimeline,
    diags: &mut Vec<Diagnostic>,
) -> Option<TimelineRef> {
    match &t.timeline {
        Some(tl) => find_timeline(d, &t.component, tl, diags),
        None => {
            let c = d.find_component(&t.component.text);
            let only = c.filter(|c| d.components[*c].timelines.len() == 1);
            if only.is_none() {
                diags.push(
                    Diagnostic::error(
                        "E0204",
                        format!("`{}` does not name one timeline", t.component.text),
                    )
                    .at(t.component.span, "write Component.timeline"),
                );
            }
            only.map(|c| TimelineRef { component: c, timeline: 0 })
        }
    }
}

fn token(
    k: &ast::PlanToken,
    tl: Option<(&DomainHir, TimelineRef)>,
    diags: &mut Vec<Diagnostic>,
) -> ir::Token {
    let end = bounds::nonneg_interval(&k.end, "E0234", "the end bound", diags)
        .unwrap_or(Interval::ANY_NONNEG);
    let duration = bounds::nonneg_interval(&k.duration, "E0234", "the duration bound", diags)
        .unwrap_or(Interval::ANY_NONNEG);
    let (value, params, controllable) = match &k.value {
        None => (String::new(), Vec::new(), None),
        Some(d) => {
            if let Some((hir, r)) = tl {
                check_value(hir, r, d, diags);
            }
            (d.name.text.clone(), ground_params(d, diags), controllability(d, diags))
        }
    };
    ir::Token {
        id: k.id.text.clone(),
        value,
        params,
        end,
        duration,
        controllable,
        unallocated: k.value.is_none(),
        joined: true,
        origin: Origin::new(k.span, format!("token {}", k.id.text)),
    }
}

fn check_value(hir: &DomainHir, r: TimelineRef, d: &ast::Decision, diags: &mut Vec<Diagnostic>) {
    let ty = hir.type_of(r);
    match ty.find_value(&d.name.text) {
        // `Value()` leaves the parameters open (PLATINUm's plans give none)
        Some(_) if d.args.is_empty() => {}
        Some(v) => {
            let params = ty.values[v].arg_types();
            params::check_args(hir, d, &params, &mut Scope::default(), diags);
        }
        None => diags.push(unknown_value(&d.name, ty, "E0205")),
    }
}

fn ground_params(d: &ast::Decision, diags: &mut Vec<Diagnostic>) -> Vec<String> {
    d.args
        .iter()
        .filter_map(|a| match a {
            ParValue::Literal(Literal::Num(n)) => Some(match n.kind {
                NumKind::Int(i) => i.to_string(),
                NumKind::PosInf => "+INF".to_string(),
                NumKind::NegInf => "-INF".to_string(),
            }),
            ParValue::Literal(Literal::Sym(s)) => Some(s.text.clone()),
            ParValue::Var { span, .. } => {
                diags.push(
                    Diagnostic::error("E0235", "parameters of plan tokens are ground constants")
                        .at(*span, "a variable is not allowed here"),
                );
                None
            }
        })
        .collect()
}

fn controllability(d: &ast::Decision, diags: &mut Vec<Diagnostic>) -> Option<bool> {
    let mut c = None;
    for f in &d.flags {
        match f.text.as_str() {
            "u" | "uncontrollable" => c = Some(false),
            "c" | "controllable" => c = Some(true),
            other => diags.push(
                Diagnostic::error("E0222", format!("unknown token tag `{other}`"))
                    .at(f.span, "expected <u> or <c>"),
            ),
        }
    }
    c
}

fn relation(
    lib: &RelationLibrary,
    u: &ast::RelationUse,
    ids: &[String],
    diags: &mut Vec<Diagnostic>,
) -> Option<ir::Relation> {
    let checked = relations::check_use(lib, u, diags)?;
    let find = |id: &ast::Ident, diags: &mut Vec<Diagnostic>| {
        let i = ids.iter().position(|t| *t == id.text);
        if i.is_none() {
            diags.push(
                Diagnostic::error("E0206", format!("unknown token `{}`", id.text))
                    .at(id.span, "no TOKEN of this name")
                    .did_you_mean(id.span, &id.text, ids.iter().map(String::as_str)),
            );
        }
        i
    };
    let Some(from_id) = checked.from else {
        diags.push(
            Diagnostic::error("E0206", "a plan relation needs its reference token")
                .at(u.span, "write `a NAME bounds b;`"),
        );
        return None;
    };
    let from = find(from_id, diags);
    let to = match checked.to {
        Some(t) => Some(find(t, diags)?),
        None => None,
    };
    let r = RelationH {
        name: checked.def.name.clone(),
        from: from?,
        to,
        bounds: checked.bounds,
        span: u.span,
    };
    super::ground::expand(lib, &r)
}
