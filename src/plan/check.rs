//! The checks of a plan: on its own ([`check_structure`]: bounds, horizon,
//! relations, observed tokens) and against its domain ([`resolve`]: state variables,
//! values, parameters, transitions, durations, controllability), and the
//! consistency of its temporal network ([`check`], [`check_alone`]).

use crate::diagnostic::{Diagnostic, has_errors};
use crate::ir::stn::Stn;
use crate::ir::{Domain, Interval, Plan, StateVar, SvId, Token, ValueId};
use crate::source::Span;

/// How a plan maps onto its domain, as [`resolve`] finds it; what lowering needs.
/// Token vectors are in global token order ([`Plan::tokens`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ResolvedPlan {
    /// The state variable of each plan timeline.
    pub sv_of_timeline: Vec<SvId>,
    /// The timeline of each token.
    pub timeline_of_token: Vec<usize>,
    /// The value of each token; `None` for unallocated tokens.
    pub value_of_token: Vec<Option<ValueId>>,
    /// The ground parameters of each token: as written in parentheses, or taken from
    /// PLATINUm's `Value-p1-p2` form of the value name; empty when left open.
    pub params_of_token: Vec<Vec<String>>,
    /// Final controllability of each token's end: `false` when nature decides it
    /// (observed timeline, external state variable, uncontrollable value, or the
    /// plan's `uncontrollable` tag).
    pub controllable: Vec<bool>,
    /// Whether each timeline is observed: the plan's `observation` section or a state
    /// variable the domain labels external.
    pub external: Vec<bool>,
}

/// All checks against `domain`: structure, resolution and, when those found no
/// error, the consistency of the temporal network.
pub fn check(plan: &Plan, domain: &Domain) -> Vec<Diagnostic> {
    let mut diags = check_structure(plan);
    let (resolved, more) = resolve(plan, domain);
    diags.extend(more);
    if !has_errors(&diags) {
        diags.extend(consistency(plan, resolved.as_ref(), Some(domain)));
    }
    if !has_errors(&diags) {
        let stn = Stn::from_plan(plan, resolved.as_ref(), Some(domain));
        diags.extend(super::resources::check_profile(plan, domain, &stn));
    }
    diags
}

/// The checks that need no domain (plans whose domain is unknown): structure and,
/// when it is sound, the consistency of the temporal network.
pub fn check_alone(plan: &Plan) -> Vec<Diagnostic> {
    let mut diags = check_structure(plan);
    if !has_errors(&diags) {
        diags.extend(consistency(plan, None, None));
    }
    diags
}

fn consistency(
    plan: &Plan,
    resolved: Option<&ResolvedPlan>,
    domain: Option<&Domain>,
) -> Vec<Diagnostic> {
    let stn = Stn::from_plan(plan, resolved, domain);
    match stn.propagate() {
        Ok(_) => Vec::new(),
        Err(cycle) => {
            vec![
                super::overlap::forced_overlap(plan, &stn)
                    .unwrap_or_else(|| cycle.diagnostic(&stn)),
            ]
        }
    }
}

fn span_of(t: &Token) -> Span {
    t.origin.span.unwrap_or_default()
}

/// Bounds non-empty, durations non-negative, ends in `[0, horizon]`, relations on
/// existing tokens, no observed token tagged controllable.
pub fn check_structure(plan: &Plan) -> Vec<Diagnostic> {
    let mut diags = Vec::new();
    for tl in &plan.timelines {
        for t in &tl.tokens {
            token_bounds(plan, t, &mut diags);
            if tl.external && t.controllable == Some(true) {
                diags.push(
                    Diagnostic::error(
                        "E0315",
                        format!(
                            "token {} of the observed timeline `{}` is tagged controllable",
                            t.id, tl.name
                        ),
                    )
                    .at(span_of(t), "nature decides the tokens of an observed timeline")
                    .help("remove the `controllable` tag"),
                );
            }
        }
    }
    let n = plan.tokens().count();
    for r in &plan.relations {
        for b in r.bounds.iter().filter(|b| b.is_empty()) {
            let d = Diagnostic::error(
                "E0311",
                format!("the bound {b} of relation `{}` is empty", r.name),
            )
            .help("write `[lb, ub]` with lb ≤ ub");
            diags.push(match r.origin.span {
                Some(s) => d.at(s, format!("{b}: the lower bound exceeds the upper")),
                None => d.note(r.origin.what.clone()),
            });
        }
        if r.reference >= n || r.target.is_some_and(|t| t >= n) {
            let d = Diagnostic::error(
                "E0314",
                format!("relation `{}` refers to no token of the plan", r.name),
            );
            diags.push(match r.origin.span {
                Some(s) => d.at(s, "this relation"),
                None => d.note(r.origin.what.clone()),
            });
        }
    }
    diags
}

fn token_bounds(plan: &Plan, t: &Token, diags: &mut Vec<Diagnostic>) {
    let span = span_of(t);
    for (what, b) in [("end", t.end), ("duration", t.duration)] {
        if b.is_empty() {
            diags.push(
                Diagnostic::error(
                    "E0311",
                    format!("the {what} bound {b} of token {} is empty", t.id),
                )
                .at(span, format!("{what} {b}: the lower bound exceeds the upper"))
                .help("write `[lb, ub]` with lb ≤ ub"),
            );
        }
    }
    if t.duration.lb < 0 {
        diags.push(
            Diagnostic::error(
                "E0313",
                format!("token {} may last {} (a negative time)", t.id, t.duration.lb),
            )
            .at(span, format!("duration {}", t.duration)),
        );
    }
    if t.end.lb < 0 || t.end.lb > plan.horizon {
        diags.push(
            Diagnostic::error(
                "E0312",
                format!(
                    "token {} ends in {}, outside the horizon [0, {}]",
                    t.id, t.end, plan.horizon
                ),
            )
            .at(span, format!("end {}", t.end)),
        );
    }
}

/// Maps the plan onto `domain`: each timeline to a state variable, each token to a
/// value, with the domain checks (E0320-E0328). The mapping is returned when no error
/// was found.
pub fn resolve(plan: &Plan, domain: &Domain) -> (Option<ResolvedPlan>, Vec<Diagnostic>) {
    let mut diags = Vec::new();
    let mut r = ResolvedPlan {
        sv_of_timeline: Vec::new(),
        timeline_of_token: Vec::new(),
        value_of_token: Vec::new(),
        params_of_token: Vec::new(),
        controllable: Vec::new(),
        external: Vec::new(),
    };
    let mut seen: Vec<(SvId, usize)> = Vec::new();
    let mut complete = true;
    for (i, tl) in plan.timelines.iter().enumerate() {
        let Some(sv_id) = timeline_sv(plan, i, domain, &mut seen, &mut diags) else {
            complete = false;
            continue;
        };
        let sv = &domain.state_vars[sv_id];
        let external = tl.external || sv.external;
        r.sv_of_timeline.push(sv_id);
        r.external.push(external);
        complete &= resolve_tokens(sv, i, tl, external, &mut r, &mut diags);
    }
    let ok = complete && !has_errors(&diags);
    (ok.then_some(r), diags)
}

/// The state variable of timeline `i` (E0320 when none, E0328 when another
/// timeline has it, W0327 when it is external but planned).
fn timeline_sv(
    plan: &Plan,
    i: usize,
    domain: &Domain,
    seen: &mut Vec<(SvId, usize)>,
    diags: &mut Vec<Diagnostic>,
) -> Option<SvId> {
    let tl = &plan.timelines[i];
    let tl_span = tl.origin.span.unwrap_or_default();
    let Some(sv_id) = domain.find_sv(&tl.name) else {
        let names: Vec<String> = domain.state_vars.iter().map(StateVar::qualified_name).collect();
        diags.push(
            Diagnostic::error(
                "E0320",
                format!("no state variable `{}` in domain `{}`", tl.name, domain.name),
            )
            .at(tl_span, "this timeline")
            .help(format!("the domain's state variables are {}", names.join(", "))),
        );
        return None;
    };
    let sv = &domain.state_vars[sv_id];
    if let Some(&(_, j)) = seen.iter().find(|(s, _)| *s == sv_id) {
        diags.push(
            Diagnostic::error(
                "E0328",
                format!("two timelines of the plan name `{}`", sv.qualified_name()),
            )
            .at(tl_span, "this timeline")
            .also(plan.timelines[j].origin.span.unwrap_or_default(), "and this one"),
        );
    }
    seen.push((sv_id, i));
    if sv.external && !tl.external {
        diags.push(
            Diagnostic::warning(
                "W0327",
                format!("`{}` is external in the domain; its tokens are observed", tl.name),
            )
            .at(tl_span, "listed among the planned timelines")
            .help("move this timeline to the `observation` section"),
        );
    }
    Some(sv_id)
}

/// Values, parameters, transitions and controllability of the tokens of timeline
/// `i` on `sv`, appended to `r`; false when a value could not be found.
fn resolve_tokens(
    sv: &StateVar,
    i: usize,
    tl: &crate::ir::PlanTimeline,
    external: bool,
    r: &mut ResolvedPlan,
    diags: &mut Vec<Diagnostic>,
) -> bool {
    let mut complete = true;
    let mut prev: Option<(ValueId, &Token)> = None;
    for t in &tl.tokens {
        let (value, params) = match token_value(sv, t, diags) {
            Some((v, p)) => (Some(v), p),
            None => (None, Vec::new()),
        };
        complete &= value.is_some() || t.unallocated;
        if let (Some((pv, pt)), Some(v), true) = (prev, value, t.joined) {
            transition(sv, (pv, pt), (v, t), diags);
        }
        prev = value.map(|v| (v, t));
        r.timeline_of_token.push(i);
        r.value_of_token.push(value);
        r.params_of_token.push(params);
        r.controllable.push(controllability(sv, value, t, external, tl.external, diags));
    }
    complete
}

/// The value a token names on `sv` and its ground parameters: the name as written,
/// or PLATINUm's exporter's `Value-p1-p2` form (parameters appended with `-`; `--1`
/// is the parameter -1).
pub fn split_value(sv: &StateVar, t: &Token) -> Option<(ValueId, Vec<String>)> {
    if let Some(v) = sv.find_value(&t.value) {
        return Some((v, t.params.clone()));
    }
    if !t.params.is_empty() {
        return None;
    }
    let mut parts: Vec<String> = Vec::new();
    let mut negative = false;
    for p in t.value.split('-') {
        match (p.is_empty(), negative) {
            (true, _) => negative = true,
            (false, true) => {
                parts.push(format!("-{p}"));
                negative = false;
            }
            (false, false) => parts.push(p.to_string()),
        }
    }
    (1..parts.len())
        .rev()
        .find_map(|k| sv.find_value(&parts[..k].join("-")).map(|v| (v, parts[k..].to_vec())))
}

/// The token's value on `sv` and its parameters, with the parameter and duration checks.
fn token_value(
    sv: &StateVar,
    t: &Token,
    diags: &mut Vec<Diagnostic>,
) -> Option<(ValueId, Vec<String>)> {
    if t.unallocated {
        return None;
    }
    let span = span_of(t);
    let Some((v, params)) = split_value(sv, t) else {
        let names: Vec<&str> = sv.values.iter().map(|v| v.name.as_str()).collect();
        diags.push(
            Diagnostic::error(
                "E0321",
                format!(
                    "`{}` is not a value of `{}` ({})",
                    t.value,
                    sv.qualified_name(),
                    sv.type_name
                ),
            )
            .at(span, "unknown value")
            .help(format!("its values are {}", names.join(", "))),
        );
        return None;
    };
    let value = &sv.values[v];
    if !params.is_empty() && params.len() != value.params.len() {
        diags.push(
            Diagnostic::error(
                "E0322",
                format!(
                    "`{}` takes {} parameter(s), token {} gives {}",
                    value.name,
                    value.params.len(),
                    t.id,
                    params.len()
                ),
            )
            .at(span, format!("{}({})", value.name, params.join(", "))),
        );
    }
    if !t.duration.within(&value.duration) {
        let which = if t.duration.lb < value.duration.lb {
            format!(
                "its lower bound {} is below the value's minimum {}",
                t.duration.lb, value.duration.lb
            )
        } else {
            let ub = t.duration.ub.map_or("+INF".to_string(), |u| u.to_string());
            format!(
                "its upper bound {ub} exceeds the value's maximum {}",
                value.duration.ub.unwrap_or_default()
            )
        };
        let mut d = Diagnostic::error(
            "E0325",
            format!(
                "token {} may last {}, but `{}` lasts {}: {which}",
                t.id, t.duration, value.name, value.duration
            ),
        )
        .at(span, format!("duration {}", t.duration));
        if let Some(s) = value.origin.span {
            d = d.also(s, format!("`{}` lasts {}", value.name, value.duration));
        }
        diags.push(d);
    }
    Some((v, params))
}

fn transition(
    sv: &StateVar,
    (pv, pt): (ValueId, &Token),
    (v, t): (ValueId, &Token),
    diags: &mut Vec<Diagnostic>,
) {
    if sv.values[pv].successors.contains(&v) {
        return;
    }
    let (from, to) = (&sv.values[pv].name, &sv.values[v].name);
    let d = if pv == v {
        Diagnostic::warning(
            "W0324",
            format!("`{from}` follows itself on `{}`", sv.qualified_name()),
        )
        .at(span_of(t), format!("`{to}` again"))
        .also(span_of(pt), "after this token")
        .note("read as the value holding on across both tokens")
    } else {
        let next: Vec<&str> =
            sv.values[pv].successors.iter().map(|&s| sv.values[s].name.as_str()).collect();
        Diagnostic::error(
            "E0323",
            format!("`{to}` cannot follow `{from}` on `{}`", sv.qualified_name()),
        )
        .at(span_of(t), format!("`{to}` here"))
        .also(span_of(pt), format!("follows `{from}`"))
        .help(format!(
            "after `{from}` the domain allows {}",
            if next.is_empty() { "nothing".into() } else { next.join(", ") }
        ))
    };
    diags.push(d);
}

/// Final controllability: the plan's tag, else the domain's (nature decides for
/// external timelines and uncontrollable values); a `controllable` tag where nature
/// decides is E0326 (E0315 on an observation timeline, reported by the structure check).
fn controllability(
    sv: &StateVar,
    value: Option<ValueId>,
    t: &Token,
    external: bool,
    observed_in_plan: bool,
    diags: &mut Vec<Diagnostic>,
) -> bool {
    let nature = external || value.is_some_and(|v| !sv.values[v].controllable);
    match t.controllable {
        Some(true) if nature => {
            if !observed_in_plan {
                let why = if external {
                    format!("`{}` is external in the domain", sv.qualified_name())
                } else {
                    format!("the domain makes the end of `{}` uncontrollable", t.value)
                };
                let mut d = Diagnostic::error(
                    "E0326",
                    format!("token {} is tagged controllable, but {why}", t.id),
                )
                .at(span_of(t), "tagged controllable");
                if let Some(s) = value.and_then(|v| sv.values[v].origin.span) {
                    d = d.also(s, "nature decides this value's end");
                }
                diags.push(d);
            }
            false
        }
        Some(c) => c,
        None => !nature,
    }
}

/// The contingent bound of a token: its value's duration (for the temporal network).
pub fn value_bound(domain: &Domain, r: &ResolvedPlan, token: usize) -> Option<Interval> {
    let v = r.value_of_token[token]?;
    Some(domain.state_vars[r.sv_of_timeline[r.timeline_of_token[token]]].values[v].duration)
}
