//! The plan built from the raw syntax: timelines checked for repeated names and
//! token ids, relations resolved to tokens (of either section) and expanded through
//! the relation library, with their bounds checked and time relations' times folded in.

use super::raw::{Name, RawFile, RawRelation, RawTarget};
use crate::diagnostic::Diagnostic;
use crate::ir::{self, DefPoint, Interval, Plan, PlanTimeline, Relation, RelationDef};
use crate::plan::relations::{alias_names, lookup, platinum_relations};
use crate::source::{Origin, Span};
use std::collections::HashMap;

pub(super) fn build(raw: RawFile, lib: &ir::RelationLibrary, diags: &mut Vec<Diagnostic>) -> Plan {
    let mut plan = Plan {
        name: String::new(),
        domain: String::new(),
        horizon: raw.horizon,
        timelines: Vec::new(),
        relations: Vec::new(),
        resources: Vec::new(),
        resource_relations: Vec::new(),
        origin: Origin::new(raw.horizon_span, "PLATINUm plan"),
    };
    for tl in raw.timelines {
        add_timeline(&mut plan, tl, diags);
    }
    let index = token_index(&plan);
    let builtin = platinum_relations();
    for r in raw.relations {
        if let Some(rel) = relation(&r, &index, lib, &builtin, diags) {
            plan.relations.push(rel);
        }
    }
    plan
}

fn add_timeline(plan: &mut Plan, mut tl: PlanTimeline, diags: &mut Vec<Diagnostic>) {
    let span = tl.origin.span.unwrap_or_default();
    if let Some(prev) = plan.timelines.iter().find(|t| t.name == tl.name) {
        diags.push(
            Diagnostic::error("E0310", format!("timeline `{}` is declared twice", tl.name))
                .at(span, "declared again here")
                .also(prev.origin.span.unwrap_or_default(), "first declared here")
                .help("write all tokens of a timeline in one block"),
        );
        return;
    }
    let mut seen: HashMap<String, Span> = HashMap::new();
    tl.tokens.retain(|t| {
        let span = t.origin.span.unwrap_or_default();
        match seen.get(&t.id) {
            Some(first) => {
                diags.push(
                    Diagnostic::error(
                        "E0305",
                        format!("token id {} is used twice on timeline `{}`", t.id, tl.name),
                    )
                    .at(span, "used again here")
                    .also(*first, "first used here")
                    .help("relations name tokens by timeline and id, so ids must differ"),
                );
                false
            }
            None => {
                seen.insert(t.id.clone(), span);
                true
            }
        }
    });
    plan.timelines.push(tl);
}

/// (timeline name, token id) → global token index.
fn token_index(plan: &Plan) -> HashMap<(String, String), usize> {
    let mut index = HashMap::new();
    for (i, tl) in plan.timelines.iter().enumerate() {
        for (k, t) in tl.tokens.iter().enumerate() {
            index.insert((tl.name.clone(), t.id.clone()), plan.token_index(i, k));
        }
    }
    index
}

fn find_token(
    index: &HashMap<(String, String), usize>,
    tl: &Name,
    id: &Name,
    diags: &mut Vec<Diagnostic>,
) -> Option<usize> {
    if let Some(&i) = index.get(&(tl.text.clone(), id.text.clone())) {
        return Some(i);
    }
    let mut ids: Vec<&str> =
        index.keys().filter(|(t, _)| *t == tl.text).map(|(_, i)| i.as_str()).collect();
    let diag = if ids.is_empty() {
        Diagnostic::error("E0306", format!("no timeline `{}` in this plan", tl.text))
            .at(tl.span, "no such timeline")
    } else {
        ids.sort_by_key(|i| (i.parse::<i64>().unwrap_or(i64::MAX), i.to_string()));
        Diagnostic::error("E0306", format!("timeline `{}` has no token {}", tl.text, id.text))
            .at(tl.span.to(id.span), "no such token")
            .help(format!("its tokens are {}", ids.join(", ")))
    };
    diags.push(diag);
    None
}

fn relation(
    r: &RawRelation,
    index: &HashMap<(String, String), usize>,
    lib: &ir::RelationLibrary,
    builtin: &ir::RelationLibrary,
    diags: &mut Vec<Diagnostic>,
) -> Option<Relation> {
    let reference = find_token(index, &r.from_tl, &r.from_id, diags);
    let (target, time) = match &r.target {
        RawTarget::Token(tl, id) => (find_token(index, tl, id, diags), None),
        RawTarget::Time(t, _) => (None, Some(*t)),
    };
    let Some(def) = lookup(lib, builtin, &r.name.text) else {
        let aliases = alias_names().map(str::to_string);
        let mut known: Vec<String> =
            builtin.iter().chain(lib.iter()).map(|d| d.name.clone()).chain(aliases).collect();
        known.sort_unstable();
        known.dedup();
        diags.push(
            Diagnostic::error("E0307", format!("unknown relation `{}`", r.name.text))
                .at(r.name.span, "no relation of this name")
                .help(format!("known relations: {}", known.join(", "))),
        );
        return None;
    };
    let reference = reference?;
    if def.with_time != time.is_some() {
        let (msg, label) = if def.with_time {
            ("relates a token to a time", "expected a time here, not a token")
        } else {
            ("relates two tokens", "expected a target `TIMELINE ID` here, not a time")
        };
        diags.push(
            Diagnostic::error("E0309", format!("`{}` {msg}", r.name.text))
                .at(r.target.span(), label)
                .also(r.name.span, format!("`{}` {msg}", r.name.text)),
        );
        return None;
    }
    if time.is_none() && target.is_none() {
        return None;
    }
    let bounds = relation_bounds(r, &def, time, diags)?;
    let constraints = lib
        .expand(&def, reference, target, &bounds)
        .expect("bounds were checked against the definition");
    Some(Relation {
        name: r.name.text.clone(),
        reference,
        target,
        bounds,
        constraints,
        origin: Origin::new(r.span, relation_what(r)),
    })
}

fn relation_what(r: &RawRelation) -> String {
    let target = match &r.target {
        RawTarget::Token(tl, id) => format!("{} {}", tl.text, id.text),
        RawTarget::Time(t, _) => t.to_string(),
    };
    format!("relation {} {} {} {}", r.from_tl.text, r.from_id.text, r.name.text, target)
}

/// The bounds to store: a relation without bound parameters (`MEETS`) may carry
/// `[0, 0]` bounds (PLATINUm writes them), which are dropped; a time relation has
/// its time folded into its bounds (`starts_at 5` is STARTS-AT `[5, 5]`).
fn relation_bounds(
    r: &RawRelation,
    def: &RelationDef,
    time: Option<i64>,
    diags: &mut Vec<Diagnostic>,
) -> Option<Vec<Interval>> {
    let written: Vec<Interval> = r.bounds.iter().map(|b| b.0).collect();
    if def.params == 0 && written.iter().all(|b| *b == Interval::exactly(0)) {
        return Some(Vec::new());
    }
    let usable =
        written.len() == def.params || (written.is_empty() && def.defaults.len() == def.params);
    if !usable {
        let span = r.bounds.iter().map(|b| b.1).reduce(Span::to).unwrap_or(r.name.span);
        diags.push(
            Diagnostic::error(
                "E0308",
                format!(
                    "`{}` takes {} bound{}, {} given",
                    r.name.text,
                    def.params,
                    if def.params == 1 { "" } else { "s" },
                    written.len()
                ),
            )
            .at(span, "wrong number of bounds")
            .also(r.name.span, format!("`{}` is defined with {} bound(s)", def.name, def.params)),
        );
        return None;
    }
    let args = if written.is_empty() { def.defaults.clone() } else { written };
    let Some(t) = time else { return Some(args) };
    Some(args.iter().enumerate().map(|(i, b)| shift(*b, time_shift(def, i, t))).collect())
}

/// How much the time `t` moves bound `i`: `+t` when the primitive reads from the
/// origin (`start - 0 ∈ b + t`), `-t` when it reads towards it (`0 - start ∈ b - t`).
fn time_shift(def: &RelationDef, i: usize, t: i64) -> i64 {
    let p = def.primitives.iter().find(|p| p.bound == ir::DefBound::Param(i));
    match p {
        Some(p) if p.from == DefPoint::Zero => t,
        Some(p) if p.to == DefPoint::Zero => -t,
        _ => 0,
    }
}

fn shift(b: Interval, by: i64) -> Interval {
    Interval::new(b.lb.saturating_add(by), b.ub.map(|u| u.saturating_add(by)))
}
