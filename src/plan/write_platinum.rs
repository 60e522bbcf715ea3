//! The writer of PLATINUm plan text.
//!
//! Planned timelines go to the `plan` section, external ones to `observation`.
//! Token ids become numbers again: a numeric id is kept, `t<N>` and `<timeline>_<N>`
//! (as [`write_unit`](super::write_unit) writes them) give back `N`, any other id gets
//! the next number not used on its timeline. Relations stay in order: the longest
//! tail of them that only concerns external tokens is written in `observation`.

use super::ids::platinum_ids;
use crate::ir::{Interval, Plan, Relation, Token, TokenPoint};
use std::fmt::Write;

/// PLATINUm plan text for `plan` (read back by [`read_platinum`](super::read_platinum)
/// it gives the same plan, up to spans). PLATINUm's text has no resource timelines: a
/// plan with some is written as [`project_resources`](super::project_resources) gives it
/// (their relations moved onto the tokens they equal), else without them.
pub fn write_platinum(plan: &Plan) -> String {
    if !plan.resources.is_empty()
        && let Some(p) = super::projection::project_resources(plan)
    {
        return write_platinum(&p);
    }
    let ids = platinum_ids(plan);
    let mut out = format!("horizon = {}\n", plan.horizon);
    let split = observed_tail(plan);
    let (planned, observed) = plan.relations.split_at(split);
    for external in [false, true] {
        let has_timelines = plan.timelines.iter().any(|t| t.external == external);
        let relations = if external { observed } else { planned };
        if !has_timelines && relations.is_empty() && external {
            continue;
        }
        out.push_str(if external { "\nobservation {\n" } else { "\nplan {\n" });
        out.push_str("\ttimelines {\n");
        for (i, tl) in plan.timelines.iter().enumerate().filter(|(_, t)| t.external == external) {
            writeln!(out, "\t\t{} {{", tl.name).unwrap();
            for (k, t) in tl.tokens.iter().enumerate() {
                out.push_str("\t\t\t");
                out.push_str(&token(t, &ids[plan.token_index(i, k)]));
                out.push('\n');
            }
            out.push_str("\t\t}\n");
        }
        out.push_str("\t}\n");
        if !relations.is_empty() {
            out.push_str("\trelations {\n");
            for r in relations {
                writeln!(out, "\t\t{}", relation(plan, &ids, r)).unwrap();
            }
            out.push_str("\t}\n");
        }
        out.push_str("}\n");
    }
    out
}

/// Index of the first relation of the longest tail of relations between external tokens.
fn observed_tail(plan: &Plan) -> usize {
    let external = |i: usize| plan.token_at(i).is_some_and(|(tl, _)| plan.timelines[tl].external);
    let mut split = plan.relations.len();
    while split > 0 {
        let r = &plan.relations[split - 1];
        if !(external(r.reference) && r.target.is_none_or(external)) {
            break;
        }
        split -= 1;
    }
    split
}

fn token(t: &Token, id: &str) -> String {
    if t.unallocated {
        let duration = if t.duration == Interval::ANY_NONNEG {
            String::new()
        } else {
            format!(" {}", bound(t.duration))
        };
        return format!("unallocated {id} {{ {}{duration} }}", bound(t.end));
    }
    let tag = match t.controllable {
        Some(false) => " uncontrollable",
        Some(true) => " controllable",
        None => "",
    };
    let params =
        if t.params.is_empty() { String::new() } else { format!("({})", t.params.join(", ")) };
    format!("token {id}{tag} {{ {}{params} {} {} }}", t.value, bound(t.end), bound(t.duration))
}

/// `[lb, ub]` with `infty` for +INF.
pub fn bound(b: Interval) -> String {
    match b.ub {
        Some(u) => format!("[{}, {}]", b.lb, u),
        None => format!("[{}, infty]", b.lb),
    }
}

fn token_ref(plan: &Plan, ids: &[String], i: usize) -> String {
    let tl = plan.token_at(i).map_or("?", |(tl, _)| plan.timelines[tl].name.as_str());
    format!("{tl} {}", ids[i])
}

fn relation(plan: &Plan, ids: &[String], r: &Relation) -> String {
    let mut s = format!("{} {}", token_ref(plan, ids, r.reference), r.name);
    match r.target {
        Some(t) => {
            for b in &r.bounds {
                write!(s, " {}", bound(*b)).unwrap();
            }
            write!(s, " {}", token_ref(plan, ids, t)).unwrap();
        }
        None => s.push_str(&time_tail(r)),
    }
    s
}

/// A time relation: `starts_at T` when it fixes a point at `T`, else its bounds
/// relative to time 0 (`starts_before [l, u] 0`).
fn time_tail(r: &Relation) -> String {
    let from_zero = r.constraints.iter().all(|c| c.from == TokenPoint::Zero);
    if let [b] = r.bounds.as_slice()
        && from_zero
        && b.ub == Some(b.lb)
    {
        return format!(" {}", b.lb);
    }
    let mut s = String::new();
    for b in &r.bounds {
        write!(s, " {}", bound(*b)).unwrap();
    }
    s.push_str(" 0");
    s
}
