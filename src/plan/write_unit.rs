//! The writer of tgac's PLAN unit (the DDL-style plan syntax, see `docs/plans.md`).
//!
//! ```text
//! PLAN name (DOMAIN d) {
//!     HORIZON 150;
//!     TIMELINE RobotBase.robot_base {
//!         TOKEN go1 <u> GoingTo(3, 5) END [11, 60] DURATION [10, 20];
//!         TOKEN gap UNALLOCATED END [110, 130] DURATION [100, 110];
//!     }
//!     OBSERVATION CommunicationVW.communication_windows { ... }
//!     TIMELINE TM_EnergyTrace.energy {
//!         TOKEN r0 REQUIREMENT(3) END [10, 20] DURATION [0, 20];
//!     }
//!     go1 BEFORE [0, +INF] tp1;
//!     at0 STARTS-AT [0, 0];
//! }
//! ```
//! Relations get their DDL names (plan2tiga's `end_before_start` is `BEFORE`); a
//! relation with a time becomes `STARTS-AT`/`ENDS-AT` with absolute bounds.

use super::ids::{identifier, unit_ids};
use super::relations::ddl_name;
use crate::ir::{Interval, Plan, PointConstraint, Relation, Token, TokenPoint};
use std::fmt::Write;

/// The PLAN unit text of `plan`. An empty plan name is written `plan`, an empty
/// domain name `unknown`.
pub fn write_unit(plan: &Plan) -> String {
    let ids = unit_ids(plan);
    let name = if plan.name.is_empty() { "plan".to_string() } else { identifier(&plan.name) };
    let domain =
        if plan.domain.is_empty() { "unknown".to_string() } else { identifier(&plan.domain) };
    let mut out = format!("PLAN {name} (DOMAIN {domain}) {{\n    HORIZON {};\n", plan.horizon);
    for (i, tl) in plan.timelines.iter().enumerate() {
        let kw = if tl.external { "OBSERVATION" } else { "TIMELINE" };
        writeln!(out, "    {kw} {} {{", tl.name).unwrap();
        for (k, t) in tl.tokens.iter().enumerate() {
            writeln!(out, "        {}", token(t, &ids[plan.token_index(i, k)])).unwrap();
        }
        out.push_str("    }\n");
    }
    for (i, tl) in plan.resources.iter().enumerate() {
        writeln!(out, "    TIMELINE {} {{", tl.name).unwrap();
        for (k, t) in tl.tokens.iter().enumerate() {
            writeln!(out, "        {}", token(t, &ids[plan.resource_token_index(i, k)])).unwrap();
        }
        out.push_str("    }\n");
    }
    for r in plan.relations.iter().chain(&plan.resource_relations) {
        for line in relation(r, &ids) {
            writeln!(out, "    {line}").unwrap();
        }
    }
    out.push_str("}\n");
    out
}

/// `[lb, ub]` with `+INF`.
fn bound(b: Interval) -> String {
    b.to_string()
}

fn token(t: &Token, id: &str) -> String {
    let bounds = format!("END {} DURATION {};", bound(t.end), bound(t.duration));
    if t.unallocated {
        return format!("TOKEN {id} UNALLOCATED {bounds}");
    }
    let tag = match t.controllable {
        Some(false) => "<u> ",
        Some(true) => "<c> ",
        None => "",
    };
    format!("TOKEN {id} {tag}{}({}) {bounds}", t.value, t.params.join(", "))
}

fn relation(r: &Relation, ids: &[String]) -> Vec<String> {
    let Some(target) = r.target else {
        return r.constraints.iter().filter_map(|c| time_relation(c, ids)).collect();
    };
    let mut s = format!("{} {}", ids[r.reference], ddl_name(&r.name));
    for b in &r.bounds {
        write!(s, " {}", bound(*b)).unwrap();
    }
    write!(s, " {};", ids[target]).unwrap();
    vec![s]
}

/// A point-versus-time constraint as `id STARTS-AT [l, u];` or `id ENDS-AT [l, u];`
/// with absolute bounds (a point's time is never negative, so `-INF` becomes 0).
fn time_relation(c: &PointConstraint, ids: &[String]) -> Option<String> {
    let (point, window) = match (c.from, c.to) {
        (TokenPoint::Zero, p) => (p, c.bounds),
        (p, TokenPoint::Zero) => {
            let lb = c.bounds.ub.map_or(0, |u| (-u).max(0));
            (p, Interval::new(lb, Some(-c.bounds.lb)))
        }
        _ => return None,
    };
    let (name, tok) = match point {
        TokenPoint::Start(t) => ("STARTS-AT", t),
        TokenPoint::End(t) => ("ENDS-AT", t),
        TokenPoint::Zero => return None,
    };
    Some(format!("{} {name} {};", ids[tok], bound(window)))
}
