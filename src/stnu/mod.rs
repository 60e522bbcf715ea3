//! Simple temporal networks with uncertainty (STNUs): an exact, polynomial path for
//! plans that are STNUs, beside the zone solver (`docs/stnu.md`).
//!
//! - [`Network`]: time points (point 0 is `Z`, time 0), requirement edges
//!   `to − from ≤ w` and contingent links `(A, l, u, C)`, each with its origin;
//! - [`recognise`]: a plan over its domain as an STNU, or the reasons it is not one;
//! - [`decide`]: the verdict alone, fast on large networks (Morris 2014's
//!   upper-case searches over a potential function, no other derived edge); a
//!   negative cycle when not DC;
//! - [`check`]: dynamic controllability by Morris's 2014 algorithm; the
//!   dispatchable network when DC (for the dispatcher), a semi-reducible negative
//!   cycle when not;
//! - [`Dispatcher`]: the controller, a real-time execution strategy (events in,
//!   points to execute out);
//! - [`graphml`]: the CSTNU Tool's GraphML format, read (one streaming pass of a small
//!   XML scanner, `xml`, with node ids interned, `intern`) and written;
//! - [`tga`]: the STNU as a timed game (Cimatti et al. 2016), for the zone solver and
//!   UPPAAL-TIGA.

mod dc;
mod dispatch;
pub mod graphml;
mod graphml_links;
mod intern;
mod network;
mod recognise;
mod report;
mod search;
pub mod tga;
mod verdict;
mod xml;

pub use dc::{Check, CycleEdge, Dispatchable, NotDc, Wait, check};
pub use dispatch::{Dispatcher, Event, Violation};
pub use network::{Link, Network, Point, Requirement};
pub use recognise::{Recognised, recognise};
pub use report::{controller_json, controller_text, nature_json, nature_text};
pub use verdict::decide;

use crate::diagnostic::CodeInfo;

/// Codes of the STNU stage.
pub const CODES: &[CodeInfo] = &[
    CodeInfo {
        code: "E0701",
        title: "the plan is not an STNU",
        explanation: "`--algorithm stnu` decides a plan as a simple temporal network with \
                      uncertainty, which needs: every token of a planned timeline holds a known \
                      value (no unallocated token), no two consecutive tokens of a timeline hold \
                      the same value, every token whose end nature decides has a finite \
                      duration in the domain (a contingent link), every observed token's end is \
                      given (fixed, or its end bound implied by its start and duration), and \
                      every synchronization of the domain that a token triggers is instantiated \
                      by relations of the plan that imply one of its bodies (with targets \
                      whose parameters, where the plan gives them, meet the body's parameter \
                      constraints), and no parameter \
                      constraint of a synchronization (other than an equality) reads a \
                      parameter the plan leaves open: such parameters are chosen by the \
                      controller, which an STNU cannot express. The notes name the \
                      tokens and synchronizations that break a rule. Without `--algorithm stnu` \
                      (`auto`), such a plan is solved with zones.",
    },
    CodeInfo {
        code: "E0702",
        title: "bad STNU in GraphML",
        explanation: "A GraphML STNU (the CSTNU Tool's format) has a `<graph>` of `<node id=..>` \
                      and `<edge source=.. target=..>` elements; each edge has data `Type` \
                      (`requirement` or `contingent`) and `Value` (an integer). A requirement \
                      X→Y with value w means Y − X ≤ w; a contingent link (A, l, u, C) is two \
                      contingent edges, A→C with u and C→A with −l. The message says which \
                      element or value could not be read, or which contingent edge lacks its \
                      companion.",
    },
    CodeInfo {
        code: "E0703",
        title: "the STNU is not well formed",
        explanation: "Each contingent point ends exactly one contingent link, a link's bounds \
                      satisfy 0 ≤ l ≤ u, and `Z` (the first point) is never contingent.",
    },
    CodeInfo {
        code: "E0704",
        title: "the STNU path does not apply to these inputs",
        explanation: "The STNU path decides a GraphML STNU given alone, or a plan over its domain \
                      with the paper encoding's controllability (`--uncontrollable`, `<u>` values, \
                      observed timelines). A JSON network, a plan alone (`--encoding plan2tiga`) \
                      or a GraphML STNU with `--algorithm zones`/`on-the-fly`/`backward` is none \
                      of these: drop `--algorithm stnu`, or give the domain and the plan.",
    },
    CodeInfo {
        code: "E0705",
        title: "a GraphML STNU is exported alone, as a timed game",
        explanation: "`tgac export NET.stnu --to tga-cimatti -o NET.xml` writes a GraphML STNU as \
                      the timed game of Cimatti et al. 2016 (UPPAAL-TIGA XML). The STNU must be \
                      the only input (a domain and a plan are exported from their own STNU), and \
                      `--to stnu` would write the same GraphML back: use `--to tga-cimatti`.",
    },
    CodeInfo {
        code: "N0706",
        title: "which path `--algorithm auto` took for a plan with resources",
        explanation: "A plan with resource timelines is decided on the STNU path when its \
                      precedences already keep every resource within bounds in every execution \
                      (the profile check of `tgac check` finds no E0332 or E0333): then its \
                      temporal network decides it. Otherwise the zones decide it, with the \
                      paper encoding's resource observer, which finds whether the controller \
                      can keep the resources within bounds by the way it dispatches the plan \
                      (docs/resources.md). This note says which path answered and why; \
                      `--algorithm stnu` or `zones` forces one.",
    },
];
