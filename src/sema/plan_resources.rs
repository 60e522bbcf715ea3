//! Resource timelines of tgac's PLAN unit (docs/resources.md, *Plans with
//! resources*): a `TIMELINE` of a resource component, or (without a domain) one whose
//! tokens are all `REQUIREMENT`, `PRODUCTION` or `CONSUMPTION`, holds tokens that may
//! overlap, each with a start of its own and one ground amount:
//!
//! ```text
//! TIMELINE TM_EnergyTrace.energy {
//!     TOKEN r1 REQUIREMENT(3) END [10, 20] DURATION [5, 10];
//! }
//! ```
//!
//! Checks: a use that does not fit the resource's kind (E0205), an amount count other
//! than one or an amount that is not a non-negative number (E0207), an amount larger
//! than the resource can hold (E0237), resource uses on a state variable (E0238).

use super::hir::{CompKind, DomainHir};
use super::resolve::Names;
use crate::diagnostic::Diagnostic;
use crate::ir::{self, Interval, UseKind};
use crate::source::Origin;
use crate::syntax::ast::{self, Literal, NumKind, ParValue};

/// Whether plan timeline `t` is a resource timeline.
pub fn is_resource(t: &ast::PlanTimeline, domain: Option<&DomainHir>) -> bool {
    let of_resource = domain
        .and_then(|d| d.find_component(&t.component.text).map(|c| (d, c)))
        .is_some_and(|(d, c)| d.comp_types[d.components[c].type_id].kind.is_resource());
    let all_uses = !t.tokens.is_empty()
        && t.tokens
            .iter()
            .all(|k| k.value.as_ref().is_some_and(|v| UseKind::from_name(&v.name.text).is_some()));
    of_resource || all_uses
}

/// The resource timeline of `t`, its tokens checked (see the module).
/// `kind`: the kind and type name of the component the domain gives it.
pub fn timeline(
    t: &ast::PlanTimeline,
    kind: Option<(CompKind, String)>,
    names: &mut Names,
    diags: &mut Vec<Diagnostic>,
) -> ir::PlanTimeline {
    let name = match &t.timeline {
        Some(tl) => format!("{}.{}", t.component.text, tl.text),
        None => t.component.text.clone(),
    };
    let mut tokens = Vec::new();
    for k in &t.tokens {
        if names.add(&k.id, diags) {
            tokens.push(token(k, kind.as_ref(), diags));
        }
    }
    ir::PlanTimeline {
        name,
        external: false,
        tokens,
        origin: Origin::new(t.span, "resource timeline"),
    }
}

fn token(
    k: &ast::PlanToken,
    kind: Option<&(CompKind, String)>,
    diags: &mut Vec<Diagnostic>,
) -> ir::Token {
    let end = super::bounds::nonneg_interval(&k.end, "E0234", "the end bound", diags)
        .unwrap_or(Interval::ANY_NONNEG);
    let duration =
        super::bounds::nonneg_interval(&k.duration, "E0234", "the duration bound", diags)
            .unwrap_or(Interval::ANY_NONNEG);
    let (value, params) = match &k.value {
        Some(d) => {
            let amount = check_use(d, kind, diags);
            (d.name.text.clone(), amount.map(|a| a.to_string()).into_iter().collect())
        }
        None => {
            diags.push(
                Diagnostic::error("E0205", "a resource timeline has no unallocated tokens")
                    .at(k.span, "expected REQUIREMENT, PRODUCTION or CONSUMPTION"),
            );
            (String::new(), Vec::new())
        }
    };
    ir::Token {
        id: k.id.text.clone(),
        value,
        params,
        end,
        duration,
        controllable: None,
        unallocated: false,
        joined: false,
        origin: Origin::new(k.span, format!("resource token {}", k.id.text)),
    }
}

/// The checks of the module on one token; its amount.
fn check_use(
    d: &ast::Decision,
    kind: Option<&(CompKind, String)>,
    diags: &mut Vec<Diagnostic>,
) -> Option<i64> {
    if let Some((kind, ty)) = kind {
        if !kind.is_resource() {
            diags.extend(super::resources::token_on_state_variable(&d.name, ty));
            return None;
        }
        let fits = UseKind::from_name(&d.name.text)
            .is_some_and(|u| super::ground::resource_kind(*kind).is_some_and(|k| u.fits(k)));
        if !fits {
            let expected = match kind {
                CompKind::Renewable { .. } => "REQUIREMENT",
                _ => "PRODUCTION or CONSUMPTION",
            };
            diags.push(
                Diagnostic::error(
                    "E0205",
                    format!("`{}` is not a use of the resource type `{ty}`", d.name.text),
                )
                .at(d.name.span, format!("expected {expected}")),
            );
            return None;
        }
    }
    let amount = match d.args.as_slice() {
        [ParValue::Literal(Literal::Num(n))] => match n.kind {
            NumKind::Int(a) if a >= 0 => Some(a),
            _ => None,
        },
        _ => None,
    };
    let Some(amount) = amount else {
        diags.push(
            Diagnostic::error("E0207", format!("`{}` takes 1 argument (the amount)", d.name.text))
                .at(d.span, "write one non-negative number: REQUIREMENT(3)"),
        );
        return None;
    };
    if let Some((kind, ty)) = kind {
        let room = super::resources::room(*kind);
        if amount > room {
            diags.push(
                Diagnostic::error(
                    "E0237",
                    format!("`{}({amount})` is more than `{ty}` can hold ({room})", d.name.text),
                )
                .at(d.span, "amount larger than the capacity"),
            );
        }
    }
    Some(amount)
}
