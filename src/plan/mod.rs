//! Flexible plans: the PLATINUm plan text (read and written), the writer of tgac's
//! own plan unit, and the checks of a plan against its domain.
//!
//! - [`read_platinum`] / [`is_platinum`]: PLATINUm plan text → [`ir::Plan`](crate::ir::Plan);
//! - [`write_platinum`], [`write_unit`]: a plan in either syntax;
//! - [`check_structure`], [`resolve`], [`check`], [`check_alone`]: the checks, and the
//!   mapping of a plan onto its domain ([`ResolvedPlan`]) that lowering needs;
//! - [`derive_resources`]: the resource tokens a plan without resource timelines (PLATINUm's
//!   text) implies through the domain's synchronizations;
//! - [`platinum_relations`]: the relation names PLATINUm plans use.
//!
//! See `docs/plans.md` for both syntaxes and the meaning of a token.

mod amounts;
mod check;
mod derive;
mod ids;
mod network;
mod overlap;
mod platinum;
pub mod platinum_lexer;
mod profile;
mod projection;
mod relations;
mod resolve;
mod resources;
mod timelines;
mod write_platinum;
mod write_unit;

pub use check::{
    ResolvedPlan, check, check_alone, check_structure, resolve, split_value, value_bound,
};
pub use derive::derive_resources;
pub use ids::{identifier, platinum_ids, unit_ids};
pub use overlap::forced_overlap;
pub use platinum::{fmt as platinum_fmt, tree as platinum_tree};
pub use platinum::{
    format_platinum, is_platinum, parse_platinum, read_platinum, read_platinum_tree,
};
pub use profile::{Profile, Step, profiles, unsafe_profile};
pub use projection::{project_resources, resource_twins};
pub use relations::{ddl_name, platinum_relations};
pub use resolve::{named_uncontrollable, names_value, names_value_of, resolve_with};
pub use resources::check_profile;
pub use timelines::{read_timelines, with_gaps};
pub use write_platinum::write_platinum;
pub use write_unit::write_unit;

use crate::diagnostic::CodeInfo;

/// True when the first word of `text` (after comments) is `PLAN`: a tgac plan unit.
pub fn is_unit(text: &str) -> bool {
    platinum_lexer::first(text).is_some_and(|l| {
        l.kind == Some(platinum_lexer::Tok::Word) && &text[l.start..l.end] == "PLAN"
    })
}

/// Codes of plan reading and plan checks.
pub const CODES: &[CodeInfo] = &[
    CodeInfo {
        code: "E0301",
        title: "unexpected character in a PLATINUm plan",
        explanation: "PLATINUm plan text holds names, numbers, `{ } [ ] ( ) , = +` and comments \
                      (`#` or `//` to the end of the line, `/* ... */`). A character outside \
                      these, or a `/*` comment never closed, cannot be read.",
    },
    CodeInfo {
        code: "E0302",
        title: "syntax error in a PLATINUm plan",
        explanation: "The plan text does not follow the grammar `horizon = N`, then `plan { \
                      timelines { NAME { token ID [uncontrollable] { VALUE[(params)] [end_lb, \
                      end_ub] [dur_lb, dur_ub] } ... } } relations { TL ID REL [bounds]* TL ID } }` \
                      and an optional `observation { ... }` section of the same shape. The \
                      message says what was expected; reading resumes at the next token or \
                      relation.",
    },
    CodeInfo {
        code: "E0303",
        title: "bad number in a PLATINUm plan",
        explanation: "Times, bounds and the horizon are non-negative whole numbers (bounds may \
                      use `infty` for +INF). A decimal number is allowed only as a value \
                      parameter.",
    },
    CodeInfo {
        code: "W0304",
        title: "token tag ignored",
        explanation: "A token may be tagged `uncontrollable` (nature decides its end) or \
                      `controllable` (the executive decides). Other words between the token id \
                      and `{` are ignored. An `unallocated` token takes no tag.",
    },
    CodeInfo {
        code: "E0305",
        title: "token id used twice on a timeline",
        explanation: "Relations name a token by its timeline and id, so two tokens of one \
                      timeline cannot share an id. The second one is dropped.",
    },
    CodeInfo {
        code: "E0306",
        title: "relation names a token that does not exist",
        explanation: "A relation `TL ID REL ... TL ID` must name timelines of the plan (or of \
                      its observation) and ids of tokens on them. A relation to a missing token \
                      is a mistake in the plan: tgac reports it rather than build a model \
                      without the constraint.",
    },
    CodeInfo {
        code: "E0307",
        title: "unknown relation",
        explanation: "The relation name is neither in the relation library (DDL names such as \
                      BEFORE, CONTAINS, DURING, MEETS, compared case-insensitively with `_` as \
                      `-`) nor one of the names of PLATINUm plan text (start_before_start, \
                      end_before_end, end_before_start, starts_at, starts_before, ...).",
    },
    CodeInfo {
        code: "E0308",
        title: "wrong number of bounds for a relation",
        explanation: "Each relation takes a fixed number of bounds: BEFORE one, CONTAINS and \
                      DURING two, MEETS none (PLATINUm's `MEETS [0, 0]` is accepted). Without \
                      bounds a relation takes its defaults ([0, +INF] each).",
    },
    CodeInfo {
        code: "E0309",
        title: "relation between a token and a time used the other way",
        explanation: "Relations such as `starts_at` and `starts_before` relate a token to a \
                      time (`pm 1 starts_at 0`); the others relate two tokens. The target must \
                      be of the kind the relation expects.",
    },
    CodeInfo {
        code: "E0310",
        title: "timeline declared twice",
        explanation: "Each timeline appears once in a plan, in either the `plan` or the \
                      `observation` section. The second block is dropped.",
    },
    CodeInfo {
        code: "E0311",
        title: "empty bound",
        explanation: "A bound `[lb, ub]` needs lb ≤ ub; an empty bound makes the plan \
                      impossible.",
    },
    CodeInfo {
        code: "E0312",
        title: "token end outside the horizon",
        explanation: "A plan spans [0, horizon]: every token must be able to end in it, so its \
                      end bound must meet [0, horizon]. The bound part beyond the horizon is \
                      cut by the temporal network.",
    },
    CodeInfo {
        code: "E0313",
        title: "negative duration",
        explanation: "A duration bound must have a non-negative lower bound.",
    },
    CodeInfo {
        code: "E0314",
        title: "relation refers to no token",
        explanation: "A relation of the plan names a token index that the plan does not have \
                      (an internal inconsistency of a plan built by another stage).",
    },
    CodeInfo {
        code: "E0315",
        title: "observed token claimed controllable",
        explanation: "Tokens of an `observation` timeline (or of a state variable the domain \
                      labels `uncontrollable`/`external`) are decided by nature. Tagging one \
                      `controllable` contradicts that.",
    },
    CodeInfo {
        code: "E0320",
        title: "timeline names no state variable of the domain",
        explanation: "A plan timeline must name a state variable of the domain, as \
                      `Component.timeline`, by its component (PLATINUm plans write `RobotBase`) \
                      or by its timeline name.",
    },
    CodeInfo {
        code: "E0321",
        title: "value not on the timeline's type",
        explanation: "A token's value must be one of the values of its state variable's \
                      component type.",
    },
    CodeInfo {
        code: "E0322",
        title: "wrong number of value parameters",
        explanation: "A token that states ground parameters must give one for each parameter \
                      of its value. A token without parameters leaves them open.",
    },
    CodeInfo {
        code: "E0323",
        title: "transition not allowed by the domain",
        explanation: "Consecutive tokens of a timeline must follow the MEETS list of the first \
                      one's value in the domain. Unallocated tokens may be followed and \
                      preceded by anything.",
    },
    CodeInfo {
        code: "W0324",
        title: "same value twice in a row",
        explanation: "Two consecutive tokens hold the same value although the domain lists no \
                      transition from that value to itself. PLATINUm plans do this (a value \
                      that holds on, split by the planner); tgac reads it as the value holding \
                      on across both tokens.",
    },
    CodeInfo {
        code: "E0325",
        title: "token duration outside the value's duration",
        explanation: "A token's duration bound must fit in the duration bound of its value in \
                      the domain (`VALUE X() [lb, ub]`). The message says which bound does not \
                      fit.",
    },
    CodeInfo {
        code: "E0326",
        title: "token claimed controllable where nature decides",
        explanation: "The domain says nature decides the end of this value (a `<u>` tag, a \
                      leading `_`, or an external state variable), but the plan tags the token \
                      `controllable`. Remove the tag or fix the domain.",
    },
    CodeInfo {
        code: "W0327",
        title: "planned timeline of an external state variable",
        explanation: "The domain labels this state variable `uncontrollable`/`external`, yet the \
                      plan lists it among the planned timelines. Its tokens are treated as \
                      observed (uncontrollable); put it in the `observation` section.",
    },
    CodeInfo {
        code: "E0328",
        title: "two timelines of the plan name one state variable",
        explanation: "Each state variable has at most one timeline in a plan.",
    },
    CodeInfo {
        code: "E0330",
        title: "a file to convert holds exactly one PLAN unit",
        explanation: "`tgac convert` translates one plan. A tgac file given to it must hold \
                      exactly one `PLAN name (DOMAIN d) { ... }` unit; split files with several \
                      plans, or give the file that holds the plan.",
    },
    CodeInfo {
        code: "W0331",
        title: "tokens read in the order of their MEETS chain, not as listed",
        explanation: "When a plan joins tokens of one timeline by MEETS (or MET_BY) relations, \
                      as PLATINUm's exports do, the timeline is read as these chains: a token \
                      starts where the token its MEETS names ends, wherever the file lists it. \
                      Chains (and tokens outside every chain) follow one another in the order \
                      their first tokens are listed. The warning gives the order read and the \
                      order listed; PLATINUm's exporter of 2016 listed tokens out of their \
                      order.",
    },
    CodeInfo {
        code: "E0331",
        title: "two tokens of one timeline must overlap",
        explanation: "A timeline holds one value at a time, so its tokens follow one another. \
                      The plan's own relations and bounds force the two tokens named to share \
                      time: with the one ending before the other starts, or the other way \
                      round, the constraints labelled cannot all hold (each note gives the \
                      cycle of constraints that fails). No order of the timeline's tokens can \
                      hold, so the plan is malformed — as PLATINUm's plans of 2016 are where \
                      a token outside the timeline's MEETS chain (a fact the planner unified) \
                      must hold while the chain moves on, or where two chains MEET one \
                      successor. Drop or correct one of the relations.",
    },
    CodeInfo {
        code: "E0332",
        title: "a renewable resource can be overloaded",
        explanation: "Some tokens of a renewable resource's timeline can all hold at one instant \
                      of an execution that the plan's temporal network allows (no constraint \
                      orders any two of them), and their amounts together exceed the capacity. \
                      The tokens named are a minimal critical set (without any one of them the \
                      rest fit) and the window is where they can meet. Order two of them, or \
                      let `tgac plan` post the precedences (docs/resources.md).",
    },
    CodeInfo {
        code: "E0333",
        title: "a consumable resource's level can leave its bounds",
        explanation: "A consumable resource's level changes by each PRODUCTION or CONSUMPTION \
                      token's amount at an instant of the token that the plan does not fix, so \
                      the check takes the worst case: before a consumption, every consumption \
                      that may come first has happened and only the productions that surely end \
                      before it; before a production, the converse. In some execution the level \
                      falls below its minimum or rises above its maximum there. Order a \
                      production before the consumption (or a consumption before the production).",
    },
    CodeInfo {
        code: "W0332",
        title: "a resource's profile is not checked",
        explanation: "The domain's synchronizations use a resource and the plan has no timeline \
                      of it, so nothing says which tokens use it: its profile is not checked. \
                      PLATINUm's plan text lists state variables only (its plan writer keeps \
                      resources in a separate profile); tgac's PLAN unit, and the plans `tgac \
                      plan` writes in it, hold resource timelines. When the tokens' uses of it \
                      can be derived from the synchronizations, they are (N0334) and this \
                      warning is not given; W0334 says why they could not.",
    },
    CodeInfo {
        code: "N0334",
        title: "resource tokens derived from the synchronizations",
        explanation: "The plan has no timeline of a resource that the domain's synchronizations \
                      use (PLATINUm's plan text never has one), so tgac derives it as PLATINUm \
                      does: each token of a value whose synchronization asks \
                      `R.REQUIREMENT(?a)` (or PRODUCTION, CONSUMPTION) gets one such token of \
                      R, related to it as the synchronization says, its amount from the \
                      synchronization's constant, binding or parameter constraints (with the \
                      token's ground parameters). An amount the plan does not fix on a \
                      renewable resource is taken at its largest, the worst case. The profile \
                      is then checked (E0332, E0333) and the automata's resource observer \
                      counts the derived tokens. The note lists them (docs/resources.md).",
    },
    CodeInfo {
        code: "W0334",
        title: "a resource's tokens cannot be derived from the synchronizations",
        explanation: "The plan has no timeline of a resource the synchronizations use, and for \
                      one of its tokens the plan does not determine what the synchronization \
                      asks of the resource: the synchronization has several bodies that ask \
                      different things of it, the amount of a PRODUCTION or CONSUMPTION has a \
                      range (no amount is the worst case for both bounds of the level), or a \
                      use is related to a target of the body (the plan does not say which of \
                      its tokens that is). The resource then gets no timeline and its profile \
                      is not checked (W0332). Give the resource timeline in a tgac PLAN unit.",
    },
];

#[cfg(test)]
mod tests {
    #[test]
    fn codes_are_in_the_plan_range() {
        for c in super::CODES {
            assert!(["E03", "W03", "N03"].iter().any(|p| c.code.starts_with(p)), "{}", c.code);
        }
    }
}
