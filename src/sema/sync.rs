//! Synchronizations and the statements they share with problems: token
//! variables on `Component.timeline.Value(...)`, relation uses, constraints.

use super::hir::*;
use super::params::{self, Scope};
use super::relations;
use super::resolve::{Names, unknown_value};
use crate::diagnostic::Diagnostic;
use crate::syntax::ast::{self, DomainElement as El, Statement};

/// Resolves every `SYNCHRONIZE` of the domain into `hir.syncs`; several blocks for
/// the same trigger value become alternative bodies of one synchronization.
pub fn synchronizations(domain: &ast::Domain, hir: &mut DomainHir, diags: &mut Vec<Diagnostic>) {
    let mut syncs: Vec<SyncH> = Vec::new();
    for el in &domain.elements {
        let El::Synchronize(s) = el else { continue };
        let Some(tl) = find_timeline(hir, &s.component, &s.timeline, diags) else { continue };
        for rule in &s.rules {
            let Some((value, body)) = sync_rule(hir, tl, rule, diags) else { continue };
            match syncs.iter_mut().find(|x| x.timeline == tl && x.value == value) {
                Some(existing) => existing.bodies.push(body),
                None => {
                    syncs.push(SyncH { timeline: tl, value, bodies: vec![body], span: rule.span })
                }
            }
        }
    }
    hir.syncs = syncs;
}

fn sync_rule(
    hir: &DomainHir,
    tl: TimelineRef,
    rule: &ast::SyncRule,
    diags: &mut Vec<Diagnostic>,
) -> Option<(Option<usize>, BodyH)> {
    let ty = hir.type_of(tl);
    let mut scope = Scope::default();
    let value = if ty.kind.is_resource() {
        resource_use(ty, &rule.trigger, &mut scope, diags)?;
        None
    } else {
        let Some(value) = ty.find_value(&rule.trigger.name.text) else {
            diags.push(
                super::resources::token_on_state_variable(&rule.trigger.name, &ty.name)
                    .unwrap_or_else(|| unknown_value(&rule.trigger.name, ty, "E0205")),
            );
            return None;
        };
        let params = ty.values[value].arg_types();
        params::check_args(hir, &rule.trigger, &params, &mut scope, diags);
        Some(value)
    };
    let body = statements(hir, &rule.body, &mut scope, Context::Sync, diags);
    let body = BodyH {
        trigger_args: params::ir_args(&rule.trigger),
        targets: body.targets,
        relations: body.relations,
        constraints: body.constraints,
        span: rule.span,
    };
    super::resources::check_body(hir, tl, value, &body, diags);
    Some((value, body))
}

/// Where statements are: a synchronization body (token 0 is the trigger) or a problem.
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Context {
    Sync,
    Problem,
}

pub struct Statements<'a> {
    pub targets: Vec<TargetH>,
    pub decls: Vec<&'a ast::TokenDecl>,
    pub relations: Vec<RelationH>,
    pub constraints: Vec<crate::ir::ParamConstraint>,
}

/// Resolves token declarations, then relation uses and constraints (which may
/// name tokens and variables declared after them).
pub fn statements<'a>(
    hir: &DomainHir,
    body: &'a [Statement],
    scope: &mut Scope,
    ctx: Context,
    diags: &mut Vec<Diagnostic>,
) -> Statements<'a> {
    let mut out = Statements {
        targets: Vec::new(),
        decls: Vec::new(),
        relations: Vec::new(),
        constraints: Vec::new(),
    };
    let mut names = Names::new("token variable");
    let mut declared: Vec<&str> = Vec::new();
    for st in body {
        if let Statement::Token(t) = st
            && names.add(&t.id, diags)
        {
            declared.push(&t.id.text);
            match token(hir, t, scope, ctx, diags) {
                Some(target) => {
                    out.targets.push(target);
                    out.decls.push(t);
                }
                // Already an error: its variables are known, of no type.
                None => params::bind_unchecked(&t.value, scope),
            }
        }
    }
    for st in body {
        match st {
            Statement::Relation(u) => {
                if let Some(r) = relation(hir, u, &out.targets, &declared, ctx, diags) {
                    out.relations.push(r);
                }
            }
            Statement::Constraint(c) => {
                params::check_constraint(hir, c, scope, diags);
                out.constraints.push(params::ir_constraint(c));
            }
            Statement::Token(_) => {}
        }
    }
    out
}

pub fn find_timeline(
    hir: &DomainHir,
    comp: &ast::Ident,
    tl: &ast::Ident,
    diags: &mut Vec<Diagnostic>,
) -> Option<TimelineRef> {
    let Some(c) = hir.find_component(&comp.text) else {
        if !hir.unresolved_components.contains(&comp.text) {
            let names = hir.components.iter().map(|c| c.name.as_str());
            diags.push(
                Diagnostic::error("E0204", format!("unknown component `{}`", comp.text))
                    .at(comp.span, "no COMPONENT of this name")
                    .did_you_mean(comp.span, &comp.text, names),
            );
        }
        return None;
    };
    let found = hir.find_timeline(&comp.text, &tl.text);
    if found.is_none() {
        let names: Vec<&str> =
            hir.components[c].timelines.iter().map(|t| t.name.as_str()).collect();
        diags.push(
            Diagnostic::error("E0204", format!("`{}` has no timeline `{}`", comp.text, tl.text))
                .at(tl.span, "unknown timeline")
                .help(format!("its timelines: {}", names.join(", ")))
                .did_you_mean(tl.span, &tl.text, names.iter().copied()),
        );
    }
    found
}

fn token(
    hir: &DomainHir,
    t: &ast::TokenDecl,
    scope: &mut Scope,
    ctx: Context,
    diags: &mut Vec<Diagnostic>,
) -> Option<TargetH> {
    let tl = find_timeline(hir, &t.component, &t.timeline, diags)?;
    let flag = token_flags(t, ctx, diags);
    let ty = hir.type_of(tl);
    let value = if ty.kind.is_resource() {
        resource_use(ty, &t.value, scope, diags)?;
        None
    } else {
        let Some(v) = ty.find_value(&t.value.name.text) else {
            diags.push(
                super::resources::token_on_state_variable(&t.value.name, &ty.name)
                    .unwrap_or_else(|| unknown_value(&t.value.name, ty, "E0205")),
            );
            return None;
        };
        let params = ty.values[v].arg_types();
        params::check_args(hir, &t.value, &params, scope, diags);
        Some(v)
    };
    let args = params::ir_args(&t.value);
    let use_kind =
        if value.is_none() { crate::ir::UseKind::from_name(&t.value.name.text) } else { None };
    Some(TargetH {
        var: t.id.text.clone(),
        timeline: tl,
        value,
        use_kind,
        flag,
        args,
        span: t.span,
    })
}

/// `REQUIREMENT(?a)` on a renewable resource, `PRODUCTION(?a)` / `CONSUMPTION(?a)` on a consumable one.
fn resource_use(
    ty: &CompTypeH,
    d: &ast::Decision,
    scope: &mut Scope,
    diags: &mut Vec<Diagnostic>,
) -> Option<()> {
    let allowed: &[&str] = match ty.kind {
        CompKind::Renewable { .. } => &["REQUIREMENT"],
        _ => &["PRODUCTION", "CONSUMPTION"],
    };
    if !allowed.contains(&d.name.text.as_str()) {
        diags.push(
            Diagnostic::error(
                "E0205",
                format!("`{}` is not a use of the resource type `{}`", d.name.text, ty.name),
            )
            .at(d.name.span, format!("expected {}", allowed.join(" or "))),
        );
        return None;
    }
    if d.args.len() != 1 {
        diags.push(
            Diagnostic::error("E0207", format!("`{}` takes 1 argument (the amount)", d.name.text))
                .at(d.span, format!("{} given", d.args.len())),
        );
    }
    for a in &d.args {
        if let ast::ParValue::Var { var, .. } = a {
            scope.bind(&var.text, None);
        }
    }
    Some(())
}

/// Sync tokens take `!` / `?`; problem elements take `fact`, `goal` and `!`.
fn token_flags(t: &ast::TokenDecl, ctx: Context, diags: &mut Vec<Diagnostic>) -> Option<char> {
    let mut flag = None;
    for f in &t.flags {
        let ok = match (ctx, f.text.as_str()) {
            (_, "!") => {
                flag = Some('!');
                true
            }
            (Context::Sync, "?") => {
                flag = Some('?');
                true
            }
            (Context::Problem, "fact" | "goal") => true,
            _ => false,
        };
        if !ok {
            let expected =
                if ctx == Context::Sync { "<!> or <?>" } else { "<fact>, <goal> or <goal,!>" };
            diags.push(
                Diagnostic::error("E0222", format!("unknown token flag `{}`", f.text))
                    .at(f.span, format!("expected {expected}")),
            );
        }
    }
    flag
}

fn relation(
    hir: &DomainHir,
    u: &ast::RelationUse,
    targets: &[TargetH],
    declared: &[&str],
    ctx: Context,
    diags: &mut Vec<Diagnostic>,
) -> Option<RelationH> {
    let checked = relations::check_use(&hir.library, u, diags)?;
    let offset = usize::from(ctx == Context::Sync);
    let find = |id: &ast::Ident, diags: &mut Vec<Diagnostic>| {
        let i = targets.iter().position(|t| t.var == id.text).map(|i| i + offset);
        // A token declared here whose own declaration failed is already an error.
        if i.is_none() && !declared.contains(&id.text.as_str()) {
            diags.push(
                Diagnostic::error("E0206", format!("unknown token variable `{}`", id.text))
                    .at(id.span, "not declared in this body")
                    .did_you_mean(id.span, &id.text, declared.iter().copied()),
            );
        }
        i
    };
    let from = match checked.from {
        Some(f) => find(f, diags),
        None if ctx == Context::Sync => Some(0),
        None => {
            diags.push(
                Diagnostic::error(
                    "E0206",
                    "a relation between problem elements needs its reference token",
                )
                .at(u.span, "write `a NAME bounds b;`"),
            );
            None
        }
    };
    let to = match checked.to {
        Some(t) => Some(find(t, diags)?),
        None => None,
    };
    Some(RelationH {
        name: checked.def.name.clone(),
        from: from?,
        to,
        bounds: checked.bounds,
        span: u.span,
    })
}
