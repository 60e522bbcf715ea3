//! Resource tokens derived from the domain's synchronizations (docs/resources.md,
//! *Resources in PLATINUm's plans*). PLATINUm's plan text has no resource timelines: its
//! plan writer keeps the requirements apart. PLATINUm itself knows them from the domain:
//! a token of a value whose synchronization asks `R.REQUIREMENT(?a)` (or `PRODUCTION`,
//! `CONSUMPTION`) has one such token of `R`, related to it as the body says. So when a
//! plan has no timeline of a resource that the synchronizations use, [`derive_resources`]
//! adds one, with a token for each use each of the plan's tokens implies:
//!
//! - its relations are the body's relations between the use and the trigger (or
//!   another use of the same body), on the plan's token and the derived tokens;
//! - its amount is the use's constant or binding, else the range the body's parameter
//!   constraints give it with the token's ground parameters ([`amounts`](super::amounts)).
//!   A renewable resource takes the largest amount of a range (the worst case: a
//!   profile safe with it is safe with any smaller amount); a range on a consumable
//!   resource has no worst case for both of its bounds (W0334);
//! - a synchronization with several bodies that ask different things of the resource
//!   (the plan does not say which holds), and a use related to a target of its body
//!   (the plan does not say which of its tokens that is) are W0334.
//!
//! A resource gets a timeline only when every token's uses of it are derived; otherwise
//! it has none and its profile stays unchecked (W0332). N0334 says which tokens were
//! derived.

use super::amounts::{Range, amount_range};
use super::check::{ResolvedPlan, resolve};
use crate::diagnostic::Diagnostic;
use crate::ir::{
    Domain, Interval, Plan, PlanTimeline, Relation, ResId, ResourceKind, SyncBody, Token,
    TokenPoint, UseKind,
};
use crate::source::{Origin, Span};

/// Most derived tokens N0334 lists one by one.
const LISTED: usize = 6;

/// What one body asks of a resource for one trigger token: its uses, their relations
/// on local indices (0 the trigger, `1 + k` the `k`-th use of the resource).
#[derive(Clone, Debug, PartialEq, Eq)]
struct Ask {
    uses: Vec<(UseKind, i64)>,
    /// Uses whose amount had a range, `(k, lo)`: the worst case `hi` was taken.
    ranged: Vec<(usize, i64)>,
    relations: Vec<Relation>,
}

/// Adds a timeline to `plan` for each resource that the domain's synchronizations use
/// and the plan has none of, when every token's uses of it can be derived (see the
/// module); N0334 for each derived, W0334 for each that cannot be.
pub fn derive_resources(plan: &mut Plan, domain: &Domain) -> Vec<Diagnostic> {
    let missing: Vec<ResId> = (0..domain.resources.len())
        .filter(|&r| used_by_syncs(domain, r))
        .filter(|&r| !plan.resources.iter().any(|tl| domain.resources[r].named(&tl.name)))
        .collect();
    if missing.is_empty() {
        return Vec::new();
    }
    let Some(resolved) = resolve(plan, domain).0 else { return Vec::new() };
    let mut diags = Vec::new();
    for r in missing {
        match derive_one(plan, domain, &resolved, r) {
            Ok((tl, relations, note)) => {
                plan.resources.push(tl);
                plan.resource_relations.extend(relations);
                diags.push(note);
            }
            Err(d) => diags.push(d),
        }
    }
    diags
}

/// Whether a synchronization body uses resource `r`.
pub(super) fn used_by_syncs(domain: &Domain, r: ResId) -> bool {
    domain.syncs.iter().flat_map(|s| &s.bodies).flat_map(|b| &b.uses).any(|u| u.resource == r)
}

type Derived = (PlanTimeline, Vec<Relation>, Diagnostic);

/// The timeline of resource `r` for `plan` (empty when no token of the plan uses it), its
/// relations and N0334; W0334 when a token's uses cannot be derived.
fn derive_one(
    plan: &Plan,
    domain: &Domain,
    resolved: &ResolvedPlan,
    r: ResId,
) -> Result<Derived, Diagnostic> {
    let res = &domain.resources[r];
    let name = res.qualified_name();
    let base = plan.token_count() + plan.resource_tokens().count();
    let (mut tokens, mut relations, mut lines, mut worst) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for (g, (tl, t)) in plan.tokens().enumerate() {
        let Some(value) = resolved.value_of_token[g] else { continue };
        let sv = resolved.sv_of_timeline[tl];
        let here = format!("{} {}", plan.timelines[tl].name, t.id);
        for sync in domain.syncs.iter().filter(|s| s.sv == sv && s.value == value) {
            let trigger = &domain.state_vars[sv].values[value];
            let params = &resolved.params_of_token[g];
            let asks: Vec<Ask> = sync
                .bodies
                .iter()
                .map(|b| ask(domain, b, trigger, params, r))
                .collect::<Result<_, String>>()
                .map_err(|why| cannot(&name, t, &here, &why))?;
            let Some(first) = asks.first() else { continue };
            if asks.iter().any(|a| !same(a, first)) {
                let why = format!(
                    "the synchronization of {} has {} bodies that ask different things of it, and the plan does not say which holds",
                    trigger.name,
                    asks.len()
                );
                return Err(cannot(&name, t, &here, &why));
            }
            if first.uses.is_empty() {
                continue;
            }
            if let ResourceKind::Consumable { .. } = res.kind
                && let Some(&(k, lo)) = first.ranged.first()
            {
                let (kind, hi) = first.uses[k];
                let why = format!(
                    "its {} amount lies in [{lo}, {hi}] and no amount is the worst case for both bounds of a consumable resource's level",
                    kind.name()
                );
                return Err(cannot(&name, t, &here, &why));
            }
            let at = base + tokens.len();
            let map = |i: usize| if i == 0 { g } else { at + i - 1 };
            relations.extend(first.relations.iter().map(|rel| renumber(rel, &map, t)));
            for (k, &(kind, amount)) in first.uses.iter().enumerate() {
                let id = if first.uses.len() == 1 { here.clone() } else { format!("{here}/{k}") };
                lines.push(format!("{id} ({}): {}({amount})", trigger.name, kind.name()));
                if let Some(&(_, lo)) = first.ranged.iter().find(|(j, _)| *j == k) {
                    worst.push(format!("{id}: [{lo}, {amount}], {amount} taken"));
                }
                tokens.push(token(id, kind, amount, t));
            }
        }
    }
    let note = derived(plan, &name, &lines, &worst);
    let tl = PlanTimeline {
        name,
        external: false,
        tokens,
        origin: Origin::generated("resource timeline derived from the synchronizations"),
    };
    Ok((tl, relations, note))
}

/// What body `b` asks of resource `r` for a trigger of value `trigger` with ground
/// parameters `params`; why it cannot be told.
fn ask(
    domain: &Domain,
    b: &SyncBody,
    trigger: &crate::ir::Value,
    params: &[String],
    r: ResId,
) -> Result<Ask, String> {
    let mine: Vec<usize> = (0..b.uses.len()).filter(|&j| b.uses[j].resource == r).collect();
    let local = |i: usize| -> Result<usize, String> {
        if i == 0 {
            return Ok(0);
        }
        if let Some(k) = mine.iter().position(|&j| b.use_token(j) == i) {
            return Ok(k + 1);
        }
        Err(match b.targets.get(i - 1) {
            Some(t) => format!(
                "a use is related to `{}`, a target of the synchronization, and the plan does not say which of its tokens that is",
                t.var
            ),
            None => "a use is related to a use of another resource".to_string(),
        })
    };
    let mut uses = Vec::new();
    let mut ranged = Vec::new();
    for (k, &j) in mine.iter().enumerate() {
        let u = &b.uses[j];
        let room = room(domain.resources[r].kind);
        let (lo, hi) = clamp(amount_range(domain, b, trigger, params, &u.amount), room);
        let Some(hi) = hi.filter(|&h| h >= lo) else {
            return Err(format!("no amount of its {} fits [0, {room}]", u.kind.name()));
        };
        if lo < hi {
            ranged.push((k, lo));
        }
        uses.push((u.kind, hi));
    }
    let touches = |rel: &Relation| {
        let ends = std::iter::once(rel.reference).chain(rel.target);
        ends.into_iter().any(|i| mine.iter().any(|&j| b.use_token(j) == i))
    };
    let mut relations = Vec::new();
    for rel in b.use_relations.iter().filter(|rel| touches(rel)) {
        let mut out = rel.clone();
        out.reference = local(rel.reference)?;
        out.target = rel.target.map(local).transpose()?;
        for c in &mut out.constraints {
            for p in [&mut c.from, &mut c.to] {
                *p = match *p {
                    TokenPoint::Start(i) => TokenPoint::Start(local(i)?),
                    TokenPoint::End(i) => TokenPoint::End(local(i)?),
                    TokenPoint::Zero => TokenPoint::Zero,
                };
            }
        }
        relations.push(out);
    }
    Ok(Ask { uses, ranged, relations })
}

/// How much of a resource one token can use.
fn room(kind: ResourceKind) -> i64 {
    match kind {
        ResourceKind::Renewable { capacity } => capacity,
        ResourceKind::Consumable { min, max, .. } => max - min,
    }
}

/// The range within `[0, room]`: its lower end, and its upper end when bounded.
fn clamp((lo, hi): Range, room: i64) -> (i64, Option<i64>) {
    (lo.unwrap_or(0).max(0), hi.map(|h| h.min(room)))
}

/// Two asks alike but for where they were written.
fn same(a: &Ask, b: &Ask) -> bool {
    let key = |x: &Ask| -> Vec<_> {
        x.relations
            .iter()
            .map(|r| (r.reference, r.target, r.constraints.clone(), r.name.clone()))
            .collect()
    };
    a.uses == b.uses && a.ranged == b.ranged && key(a) == key(b)
}

/// A relation of local indices on global ones, placed at the plan's token `t`.
fn renumber(rel: &Relation, map: &dyn Fn(usize) -> usize, t: &Token) -> Relation {
    let mut out = rel.renumbered(map);
    out.origin = Origin { span: t.origin.span, what: format!("{} (synchronization)", rel.name) };
    out
}

fn token(id: String, kind: UseKind, amount: i64, twin: &Token) -> Token {
    Token {
        origin: Origin { span: twin.origin.span, what: format!("resource token {id}") },
        id,
        value: kind.name().to_string(),
        params: vec![amount.to_string()],
        end: Interval::ANY_NONNEG,
        duration: Interval::ANY_NONNEG,
        controllable: None,
        unallocated: false,
        joined: false,
    }
}

/// W0334: the uses of `name` by token `t` cannot be derived.
fn cannot(name: &str, t: &Token, here: &str, why: &str) -> Diagnostic {
    let d = Diagnostic::warning(
        "W0334",
        format!("the resource tokens of {name} cannot be derived from the synchronizations"),
    )
    .note(format!("for the token {here} ({}): {why}", t.value))
    .note("so the plan has no timeline of it and its profile is not checked (W0332)")
    .help("give the plan's resource timeline in a tgac PLAN unit (docs/resources.md)");
    at(d, t.origin.span, "its uses of the resource are not determined")
}

/// N0334: the tokens derived for `name`.
fn derived(plan: &Plan, name: &str, lines: &[String], worst: &[String]) -> Diagnostic {
    let mut list: Vec<String> = lines.iter().take(LISTED).cloned().collect();
    if lines.len() > LISTED {
        list.push(format!("and {} more", lines.len() - LISTED));
    }
    let mut d = Diagnostic::warning(
        "N0334",
        format!(
            "the plan has no timeline of the resource {name}: {} resource token{} derived from the domain's synchronizations",
            lines.len(),
            if lines.len() == 1 { "" } else { "s" }
        ),
    )
    .note(match list.is_empty() {
        true => "no token of the plan asks it: the timeline is empty".to_string(),
        false => format!("derived: {}", list.join("; ")),
    });
    if !worst.is_empty() {
        d = d.note(format!(
            "amounts the plan does not fix, the largest taken (the worst case for a renewable resource): {}",
            worst.join("; ")
        ));
    }
    at(d, plan.origin.span, "its profile is checked with these tokens")
}

fn at(d: Diagnostic, span: Option<Span>, label: &str) -> Diagnostic {
    match span {
        Some(s) => d.at(s, label),
        None => d,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/planner/");

    fn file(name: &str) -> String {
        std::fs::read_to_string(format!("{DIR}{name}")).unwrap()
    }

    /// The domain and the plan of two texts, read as `tgac` reads them.
    fn load(ddl: &str, plan: &str) -> (Domain, Plan) {
        let mut sources = crate::source::SourceMap::new();
        let platinum = super::super::platinum::is_platinum(plan);
        let mut files = Vec::new();
        for (name, text) in [("d.ddl", ddl), ("p.tplan", plan)] {
            let id = sources.add(name.to_string(), text.to_string());
            if !platinum || name == "d.ddl" {
                files.push((name, crate::syntax::parse(id, &sources.get(id).text).0));
            }
        }
        let named: Vec<(&str, &crate::syntax::ast::File)> =
            files.iter().map(|(n, f)| (*n, f)).collect();
        let checked = crate::sema::check_units(&named);
        assert!(!crate::diagnostic::has_errors(&checked.diagnostics), "{:?}", checked.diagnostics);
        let domain = crate::sema::lower_domain(&checked.domains[0]).0.unwrap();
        if platinum {
            let id = crate::source::FileId(1);
            let read = super::super::platinum::read_platinum(id, plan, &checked.domains[0].library);
            return (domain, read.0.unwrap());
        }
        (domain, checked.plans.into_iter().next().unwrap())
    }

    /// A plan of `tests/planner/` less its resource timeline and the relations that name it.
    fn without_resources(name: &str) -> String {
        let text = file(name);
        let mut out = String::new();
        let mut skip = false;
        for line in text.lines() {
            skip |=
                line.trim_start().starts_with("TIMELINE Water") || line.contains("TIMELINE Power");
            let names_use = line.contains("EQUALS") || line.contains("BEFORE");
            if !skip && !names_use {
                out.push_str(line);
                out.push('\n');
            }
            skip &= line.trim() != "}";
        }
        out
    }

    const RIGHT: &str = "SYNCHRONIZE Right.arm {\n        VALUE Weld() {\n            r <!> Power.energy.REQUIREMENT(?a = 7);\n            EQUALS r;\n        }";

    /// A two_arms domain whose right weld takes a power `?p` of `[0, 10]` and requires it.
    fn powered() -> String {
        file("two_arms.ddl")
            .replace("COMP_TYPE RenewableResource", "PAR_TYPE NumericParameterType power = [0, 10];\n    COMP_TYPE RenewableResource")
            .replace("ArmType (Idle(), Weld())", "ArmType (Idle(), Weld(power))")
            .replace("VALUE Idle() [1, +INF] MEETS { Weld(); }", "VALUE Idle() [1, +INF] MEETS { Weld(?q); }")
            .replace("VALUE Weld() [5, 10]", "VALUE Weld(?p) [5, 10]")
            .replace(RIGHT, "SYNCHRONIZE Right.arm {\n        VALUE Weld(?p) {\n            r <!> Power.energy.REQUIREMENT(?a);\n            ?a = ?p;\n            EQUALS r;\n        }")
    }

    struct Case {
        what: &'static str,
        domain: fn() -> String,
        plan: fn() -> String,
        /// The code of derivation, the amounts derived, and a text of its notes.
        code: &'static str,
        amounts: &'static [i64],
        says: &'static str,
        /// What the profile check then finds (`""`: nothing).
        profile: &'static str,
    }

    const CASES: &[Case] = &[
        Case {
            what: "two requirements of 7, one per weld",
            domain: || file("two_arms.ddl"),
            plan: || file("two_arms_no_resource.tplan"),
            code: "N0334",
            amounts: &[7, 7],
            says: "Left.arm lw (_Weld): REQUIREMENT(7); Right.arm rw (Weld): REQUIREMENT(7)",
            profile: "E0332",
        },
        Case {
            what: "an amount with a range: the largest",
            domain: || {
                file("two_arms.ddl")
                    .replace("REQUIREMENT(?a = 7);", "REQUIREMENT(?a);\n ?a >= 3;\n ?a <= 7;")
            },
            plan: || file("two_arms_no_resource.tplan"),
            code: "N0334",
            amounts: &[7, 7],
            says: "Right.arm rw: [3, 7], 7 taken",
            profile: "E0332",
        },
        Case {
            what: "an amount from the token's parameter",
            domain: powered,
            plan: || file("two_arms_no_resource.tplan").replace("rw Weld()", "rw Weld(2)"),
            code: "N0334",
            amounts: &[7, 2],
            says: "Right.arm rw (Weld): REQUIREMENT(2)",
            profile: "",
        },
        Case {
            what: "an open parameter: the worst case of its type",
            domain: powered,
            plan: || file("two_arms_overlap.plan"),
            code: "N0334",
            amounts: &[7, 10],
            says: "Right.arm 7: [0, 10], 10 taken",
            profile: "E0332",
        },
        Case {
            what: "alternative bodies that ask alike",
            domain: || {
                file("two_arms.ddl").replace(RIGHT, &format!("{}\n        VALUE Weld() {{\n            r <!> Power.energy.REQUIREMENT(7);\n            EQUALS r;\n        }}", RIGHT))
            },
            plan: || file("two_arms_no_resource.tplan"),
            code: "N0334",
            amounts: &[7, 7],
            says: "Right.arm rw (Weld): REQUIREMENT(7)",
            profile: "E0332",
        },
        Case {
            what: "alternative bodies that ask differently",
            domain: || {
                file("two_arms.ddl").replace(RIGHT, &format!("{}\n        VALUE Weld() {{\n            r <!> Power.energy.REQUIREMENT(3);\n            EQUALS r;\n        }}", RIGHT))
            },
            plan: || file("two_arms_no_resource.tplan"),
            code: "W0334",
            amounts: &[],
            says: "2 bodies that ask different things of it",
            profile: "W0332",
        },
        Case {
            what: "a use related to a target",
            domain: || {
                file("two_arms.ddl").replace(RIGHT, "SYNCHRONIZE Right.arm {\n        VALUE Weld() {\n            i Right.arm.Idle();\n            r <!> Power.energy.REQUIREMENT(?a = 7);\n            EQUALS r;\n            MEETS i;\n            r BEFORE [0, +INF] i;\n        }")
            },
            plan: || file("two_arms_no_resource.tplan"),
            code: "W0334",
            amounts: &[],
            says: "related to `i`, a target",
            profile: "W0332",
        },
        Case {
            what: "no token that asks the resource",
            domain: || file("two_arms.ddl"),
            plan: || {
                let text = file("two_arms_no_resource.tplan");
                let keep =
                    |l: &&str| !["Weld", "MEETS", " t4 ", " t5 "].iter().any(|w| l.contains(w));
                text.lines().filter(keep).map(|l| format!("{l}\n")).collect()
            },
            code: "N0334",
            amounts: &[],
            says: "no token of the plan asks it",
            profile: "",
        },
        Case {
            what: "a production and a consumption",
            domain: || file("tank.ddl"),
            plan: || without_resources("tank_empty.tplan"),
            code: "N0334",
            amounts: &[5, 8],
            says: "Pump.pump pu (Pumping): PRODUCTION(5); Sprayer.sprayer sp (Spraying): CONSUMPTION(8)",
            profile: "E0333",
        },
        Case {
            what: "a consumption with a range",
            domain: || {
                file("tank.ddl")
                    .replace("CONSUMPTION(?a = 8);", "CONSUMPTION(?a);\n ?a >= 6;\n ?a <= 8;")
            },
            plan: || without_resources("tank_empty.tplan"),
            code: "W0334",
            amounts: &[],
            says: "CONSUMPTION amount lies in [6, 8]",
            profile: "W0332",
        },
    ];

    fn text(d: &Diagnostic) -> String {
        format!("{} {:?}", d.message, d.notes)
    }

    #[test]
    fn resource_tokens_are_derived_from_the_synchronizations() {
        for c in CASES {
            let (domain, mut plan) = load(&(c.domain)(), &(c.plan)());
            let before = plan.clone();
            let diags = derive_resources(&mut plan, &domain);
            let [d] = diags.as_slice() else { panic!("{}: {diags:?}", c.what) };
            assert_eq!(d.code, c.code, "{}: {}", c.what, text(d));
            assert!(text(d).contains(c.says), "{}: {}", c.what, text(d));
            let amounts: Vec<i64> =
                plan.resource_tokens().map(|(_, t)| t.params[0].parse().unwrap()).collect();
            assert_eq!(amounts, c.amounts, "{}", c.what);
            let found: Vec<String> =
                super::super::check::check(&plan, &domain).into_iter().map(|d| d.code).collect();
            let want: Vec<&str> = [c.profile].into_iter().filter(|p| !p.is_empty()).collect();
            assert_eq!(found, want, "{}", c.what);
            // PLATINUm's text of the plan is the same: the derived tokens equal their twins
            let written = super::super::write_platinum::write_platinum(&plan);
            assert!(!written.contains("REQUIREMENT"), "{}: {written}", c.what);
            if c.what.starts_with("two requirements") {
                assert_eq!(written, super::super::write_platinum::write_platinum(&before));
            }
        }
    }
}
