//! Builders of IR values for the tests of the lowering and the exporters, and
//! IR mirrors of the example plans (until the front end reads them).
#![allow(dead_code)]

pub mod rover;
pub mod xta;

use tgac::ir::*;
use tgac::source::Origin;

pub fn o(what: &str) -> Origin {
    Origin::generated(what)
}

pub fn iv(lb: i64, ub: Option<i64>) -> Interval {
    Interval::new(lb, ub)
}

/// A value: name, duration, controllable, successors (by name, resolved by [`sv`]).
pub struct V(pub &'static str, pub Interval, pub bool, pub &'static [&'static str]);

pub fn sv(component: &str, timeline: &str, external: bool, values: &[V]) -> StateVar {
    let find =
        |n: &str| values.iter().position(|v| v.0 == n).unwrap_or_else(|| panic!("no value {n}"));
    StateVar {
        component: component.into(),
        timeline: timeline.into(),
        type_name: format!("{component}Type"),
        external,
        values: values
            .iter()
            .map(|v| Value {
                name: v.0.into(),
                params: Vec::new(),
                duration: v.1,
                controllable: v.2,
                successors: v.3.iter().map(|s| find(s)).collect(),
                origin: o(v.0),
            })
            .collect(),
        origin: o(component),
    }
}

/// `s` with the parameter types of its values given: `(value, types)`, as the
/// domain declares them (`At(coordinate, coordinate)`), so that the plan's tokens
/// may give them arguments.
pub fn with_params(mut s: StateVar, params: &[(&str, &[&str])]) -> StateVar {
    for (value, types) in params {
        let v = s
            .values
            .iter_mut()
            .find(|v| v.name == *value)
            .unwrap_or_else(|| panic!("no value {value}"));
        v.params = types.iter().map(|t| t.to_string()).collect();
    }
    s
}

pub fn tok(
    id: &str,
    value: &str,
    end: Interval,
    dur: Interval,
    controllable: Option<bool>,
) -> Token {
    Token {
        id: id.into(),
        value: value.into(),
        params: Vec::new(),
        end,
        duration: dur,
        controllable,
        unallocated: value.is_empty(),
        joined: true,
        origin: o(id),
    }
}

pub fn timeline(name: &str, external: bool, tokens: Vec<Token>) -> PlanTimeline {
    PlanTimeline { name: name.into(), external, tokens, origin: o(name) }
}

pub fn pc(from: TokenPoint, to: TokenPoint, bounds: Interval) -> PointConstraint {
    PointConstraint { from, to, bounds }
}

pub fn rel(
    name: &str,
    reference: usize,
    target: Option<usize>,
    constraints: Vec<PointConstraint>,
) -> Relation {
    Relation {
        name: name.into(),
        reference,
        target,
        bounds: Vec::new(),
        constraints,
        origin: o(name),
    }
}

/// Global index of the token with this id.
pub fn idx(plan: &Plan, id: &str) -> usize {
    plan.tokens().position(|(_, t)| t.id == id).unwrap_or_else(|| panic!("no token {id}"))
}

pub use TokenPoint::{End, Start};

pub fn before(plan: &Plan, a: &str, b: &str, lb: i64, ub: Option<i64>) -> Relation {
    let (a, b) = (idx(plan, a), idx(plan, b));
    rel("BEFORE", a, Some(b), vec![pc(End(a), Start(b), iv(lb, ub))])
}

pub fn during(plan: &Plan, a: &str, b: &str) -> Relation {
    let (a, b) = (idx(plan, a), idx(plan, b));
    rel(
        "DURING",
        a,
        Some(b),
        vec![pc(Start(b), Start(a), iv(0, None)), pc(End(a), End(b), iv(0, None))],
    )
}

pub fn end_end(plan: &Plan, a: &str, b: &str, lb: i64, ub: Option<i64>) -> Relation {
    let (a, b) = (idx(plan, a), idx(plan, b));
    rel("END-END", a, Some(b), vec![pc(End(a), End(b), iv(lb, ub))])
}

/// The STNU domain of DESIGN.md §4 (mirror of examples/stnu/stnu.ddl).
pub fn stnu_domain() -> Domain {
    Domain {
        name: "Stnu".into(),
        origin_time: 0,
        horizon: 10,
        state_vars: vec![
            sv(
                "Work",
                "work",
                false,
                &[V("Busy", iv(1, Some(3)), false, &["Done"]), V("Done", iv(0, None), true, &[])],
            ),
            sv(
                "Exec",
                "exec",
                false,
                &[V("Wait", iv(0, None), true, &["Fired"]), V("Fired", iv(0, None), true, &[])],
            ),
        ],
        syncs: Vec::new(),
        par_types: Vec::new(),
        resources: Vec::new(),
        origin: o("Stnu"),
    }
}

/// The STNU pair as plans: contingent A→C in [1,3] (A = 0, C = end of `c`),
/// B = end of `b` with B − A ∈ [0, b_ub], C − B ∈ [0, 1].
pub fn stnu_plan(name: &str, b_ub: i64) -> Plan {
    let mut p = Plan {
        name: name.into(),
        domain: "Stnu".into(),
        horizon: 10,
        timelines: vec![
            timeline(
                "Work.work",
                false,
                vec![
                    tok("c", "Busy", iv(1, Some(3)), iv(1, Some(3)), Some(false)),
                    tok("c_done", "Done", iv(10, Some(10)), iv(0, None), None),
                ],
            ),
            timeline(
                "Exec.exec",
                false,
                vec![
                    tok("b", "Wait", iv(0, Some(b_ub)), iv(0, Some(b_ub)), None),
                    tok("b_done", "Fired", iv(10, Some(10)), iv(0, None), None),
                ],
            ),
        ],
        relations: Vec::new(),
        resources: Vec::new(),
        resource_relations: Vec::new(),
        origin: o(name),
    };
    p.relations.push(end_end(&p, "b", "c", 0, Some(1)));
    p
}

/// `infty` upper bound.
pub const INF: Option<i64> = None;

fn plan_of(name: &str, horizon: i64, timelines: Vec<PlanTimeline>) -> Plan {
    Plan {
        name: name.into(),
        domain: String::new(),
        horizon,
        timelines,
        relations: Vec::new(),
        resources: Vec::new(),
        resource_relations: Vec::new(),
        origin: o(name),
    }
}

fn t(
    id: &str,
    value: &str,
    end: (i64, Option<i64>),
    dur: (i64, Option<i64>),
    uncontrollable: bool,
) -> Token {
    tok(id, value, iv(end.0, end.1), iv(dur.0, dur.1), uncontrollable.then_some(false))
}

/// Token `id` of timeline `tl` (PLATINUm plans name tokens by number within a timeline).
pub fn at_tl(plan: &Plan, tl: &str, id: &str) -> usize {
    let ti = plan.timelines.iter().position(|t| t.name == tl).expect("timeline");
    let k = plan.timelines[ti].tokens.iter().position(|t| t.id == id).expect("token");
    plan.token_index(ti, k)
}

/// IR mirrors of PLATINUm example plans (`corpus/platinum/plans/examples/STEM.plan`),
/// written by hand from the files, for use before the PLATINUm reader is merged.
pub fn platinum_mirror(stem: &str) -> Option<Plan> {
    match stem {
        "nonDC" => {
            let mut p = plan_of(
                "nonDC",
                100,
                vec![
                    timeline(
                        "pm",
                        false,
                        vec![
                            t("1", "earth", (10, Some(20)), (10, Some(20)), true),
                            t("2", "comm", (40, Some(50)), (20, Some(40)), true),
                            t("3", "qualcosa", (100, Some(100)), (1, Some(100)), false),
                        ],
                    ),
                    timeline(
                        "gv",
                        true,
                        vec![
                            t("1", "not_visible", (10, Some(40)), (10, Some(40)), false),
                            t("2", "visible", (20, Some(80)), (1, Some(100)), false),
                            t("3", "not_visible", (100, Some(100)), (1, Some(100)), false),
                        ],
                    ),
                ],
            );
            let (gv2, pm2) = (at_tl(&p, "gv", "2"), at_tl(&p, "pm", "2"));
            p.relations.push(rel(
                "start_before_start",
                gv2,
                Some(pm2),
                vec![pc(Start(gv2), Start(pm2), iv(0, INF))],
            ));
            p.relations.push(rel(
                "end_before_end",
                pm2,
                Some(gv2),
                vec![pc(End(pm2), End(gv2), iv(0, INF))],
            ));
            Some(p)
        }
        "observation" => {
            let mut p = plan_of(
                "observation",
                100,
                vec![
                    timeline(
                        "pm",
                        false,
                        vec![
                            t("1", "earth", (10, Some(20)), (10, Some(20)), false),
                            t("9", "earth", (100, Some(100)), (0, INF), false),
                        ],
                    ),
                    timeline(
                        "prima",
                        true,
                        vec![
                            t("1", "visible", (50, Some(80)), (0, INF), false),
                            t("2", "bo", (100, Some(100)), (0, INF), false),
                        ],
                    ),
                    timeline(
                        "seconda",
                        true,
                        vec![
                            t("1", "bo", (50, Some(80)), (0, INF), false),
                            t("2", "bo", (100, Some(100)), (0, INF), false),
                        ],
                    ),
                ],
            );
            let (a, b) = (at_tl(&p, "prima", "1"), at_tl(&p, "seconda", "2"));
            p.relations.push(rel("meets", a, Some(b), vec![pc(End(a), Start(b), iv(0, Some(0)))]));
            Some(p)
        }
        "simple-non-alloc" => {
            let mut p = plan_of(
                "simple-non-alloc",
                100,
                vec![timeline(
                    "pm",
                    false,
                    vec![
                        t("1", "earth", (10, Some(20)), (10, Some(20)), false),
                        t("2", "", (70, Some(80)), (50, Some(70)), false),
                        t("3", "slewing", (100, Some(100)), (20, Some(30)), false),
                    ],
                )],
            );
            p.relations.push(before(&p, "1", "3", 60, Some(70)));
            Some(p)
        }
        _ => None,
    }
}

/// Reads a domain file and a plan file (tgac PLAN unit or PLATINUm text) through the
/// front end and the plan reader, as `tgac build` does. Errors are returned.
pub fn load(
    domain: &std::path::Path,
    plan: &std::path::Path,
) -> Result<(Domain, Plan), Vec<tgac::diagnostic::Diagnostic>> {
    use tgac::diagnostic::has_errors;
    let mut sources = tgac::source::SourceMap::new();
    let d_id = sources.add(domain.display().to_string(), std::fs::read_to_string(domain).unwrap());
    let p_text = std::fs::read_to_string(plan).unwrap();
    let p_id = sources.add(plan.display().to_string(), p_text.clone());
    let platinum = tgac::plan::is_platinum(&p_text);
    let mut diags = Vec::new();
    let mut parsed = Vec::new();
    for id in if platinum { vec![d_id] } else { vec![d_id, p_id] } {
        let (f, d) = tgac::syntax::parse(id, &sources.get(id).text);
        diags.extend(d);
        parsed.push((sources.get(id).name.clone(), f));
    }
    let named: Vec<(&str, &tgac::syntax::ast::File)> =
        parsed.iter().map(|(n, f)| (n.as_str(), f)).collect();
    let checked = tgac::sema::check_units(&named);
    diags.extend(checked.diagnostics);
    let (dom, d) = tgac::sema::lower_domain(checked.domains.first().expect("a domain"));
    diags.extend(d);
    let plan = if platinum {
        let (p, d) = tgac::plan::read_platinum(p_id, &p_text, &tgac::sema::standard_library().0);
        diags.extend(d);
        p
    } else {
        checked.plans.into_iter().next()
    };
    match (dom, plan) {
        (Some(d), Some(p)) if !has_errors(&diags) => {
            let more = tgac::plan::check(&p, &d);
            if has_errors(&more) { Err(more) } else { Ok((d, p)) }
        }
        _ => Err(diags),
    }
}

/// Reads a PLATINUm plan alone (no domain).
pub fn read_platinum(path: &std::path::Path) -> Result<Plan, Vec<tgac::diagnostic::Diagnostic>> {
    let text = std::fs::read_to_string(path).unwrap();
    let (p, mut diags) = tgac::plan::read_platinum(
        tgac::source::FileId(0),
        &text,
        &tgac::sema::standard_library().0,
    );
    match p {
        Some(mut p) if !tgac::diagnostic::has_errors(&diags) => {
            if p.name.is_empty() {
                p.name = path.file_stem().unwrap().to_string_lossy().into_owned();
            }
            diags = tgac::plan::check_alone(&p);
            if tgac::diagnostic::has_errors(&diags) { Err(diags) } else { Ok(p) }
        }
        _ => Err(diags),
    }
}
