//! Simple temporal networks with uncertainty (STNUs): an exact, polynomial path for
//! plans that are STNUs, beside the zone solver (`docs/stnu.md`).
//!
//! - [`Network`]: time points (point 0 is `Z`, time 0), requirement edges
//!   `to − from ≤ w` and contingent links `(A, l, u, C)`, each with its origin;
//! - [`recognise`]: a plan over its domain as an STNU, or the reasons it is not one;
//! - [`check`]: dynamic controllability by Morris's 2014 algorithm; the
//!   dispatchable network when DC, a semi-reducible negative cycle when not;
//! - [`Dispatcher`]: the controller, a real-time execution strategy (events in,
//!   points to execute out);
//! - [`graphml`]: the CSTNU Tool's GraphML format, read and written.

mod dc;
mod dispatch;
pub mod graphml;
mod recognise;
mod report;

pub use dc::{Check, CycleEdge, Dispatchable, NotDc, Wait, check};
pub use dispatch::{Dispatcher, Event, Violation};
pub use recognise::{Recognised, recognise};
pub use report::{controller_json, controller_text, nature_json, nature_text};

use crate::diagnostic::CodeInfo;
use crate::source::Origin;

/// Index of a time point; [`Network::ZERO`] is `Z`.
pub type Point = usize;

/// `to − from ≤ weight`, a constraint the executive must satisfy.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Requirement {
    pub from: Point,
    pub to: Point,
    pub weight: i64,
    pub origin: Origin,
}

/// A contingent link: nature executes `contingent` between `lower` and `upper`
/// after `activation` has been executed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Link {
    pub activation: Point,
    pub contingent: Point,
    pub lower: i64,
    pub upper: i64,
    pub origin: Origin,
}

/// An STNU. Every point that is not the end of a contingent link is executed by the
/// controller (point 0, `Z`, at time 0).
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct Network {
    pub name: String,
    /// Names of the points ("Z", "end of pm 5").
    pub points: Vec<String>,
    pub requirements: Vec<Requirement>,
    pub links: Vec<Link>,
}

impl Network {
    pub const ZERO: Point = 0;

    /// A network with `Z` alone.
    pub fn new(name: impl Into<String>) -> Network {
        Network { name: name.into(), points: vec!["Z".into()], ..Network::default() }
    }

    pub fn add_point(&mut self, name: impl Into<String>) -> Point {
        self.points.push(name.into());
        self.points.len() - 1
    }

    /// `lb ≤ to − from ≤ ub` as one or two requirement edges.
    pub fn require(&mut self, from: Point, to: Point, lb: i64, ub: Option<i64>, origin: Origin) {
        if let Some(u) = ub {
            self.requirements.push(Requirement { from, to, weight: u, origin: origin.clone() });
        }
        self.requirements.push(Requirement { from: to, to: from, weight: -lb, origin });
    }

    /// The link each point ends, if it is contingent.
    pub fn link_of(&self) -> Vec<Option<usize>> {
        let mut of = vec![None; self.points.len()];
        for (k, l) in self.links.iter().enumerate() {
            of[l.contingent] = Some(k);
        }
        of
    }

    /// Structural problems that make the network no STNU: a contingent point ending
    /// two links or being `Z`, bounds with `l > u` or `l < 0`, points out of range.
    pub fn validate(&self) -> Result<(), String> {
        let n = self.points.len();
        let mut seen = vec![false; n];
        for l in &self.links {
            if l.activation >= n || l.contingent >= n {
                return Err(format!("contingent link `{}` names a missing point", l.origin.what));
            }
            if l.contingent == Network::ZERO || l.activation == l.contingent {
                return Err(format!(
                    "contingent link `{}` ends at its start or at Z",
                    l.origin.what
                ));
            }
            if std::mem::replace(&mut seen[l.contingent], true) {
                return Err(format!(
                    "point `{}` ends two contingent links",
                    self.points[l.contingent]
                ));
            }
            if l.lower < 0 || l.upper < l.lower {
                return Err(format!(
                    "contingent link `{}` has bounds [{}, {}]: they need 0 ≤ l ≤ u",
                    l.origin.what, l.lower, l.upper
                ));
            }
        }
        if let Some(r) = self.requirements.iter().find(|r| r.from >= n || r.to >= n) {
            return Err(format!("requirement `{}` names a missing point", r.origin.what));
        }
        Ok(())
    }
}

/// Origin without a span (networks read from GraphML, derived constraints).
pub(crate) fn named(what: impl Into<String>) -> Origin {
    Origin { span: None, what: what.into() }
}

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
];
