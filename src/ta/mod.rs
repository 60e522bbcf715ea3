//! Networks of timed game automata (nTGA): the model that the lowering produces,
//! the exporters print and the solver plays on.
//!
//! Conventions (UPPAAL-TIGA's):
//! - clocks are global and all start at 0; the reference clock "0" is implicit;
//! - a location invariant is a conjunction of non-strict upper bounds (`x <= c`,
//!   `x - y <= c`); UPPAAL-TIGA rejects strict invariants, so the type allows only `<=`;
//! - an edge's guard is a conjunction of clock atoms (possibly clock differences)
//!   and one data expression over bounded integers and booleans;
//! - an edge is the controller's unless `controllable` is false; a synchronised
//!   product move is the controller's only if every edge in it is;
//! - every element carries an [`Origin`] back to the source it was made from.

pub mod builder;
pub mod lower;
mod ops;
pub mod program;
mod validate;

use crate::diagnostic::{CodeInfo, Diagnostic};
use crate::source::Origin;
pub use ops::BinOp;
use serde::{Deserialize, Serialize};

pub type ClockId = usize;
pub type VarId = usize;
pub type ChanId = usize;
pub type AutId = usize;
pub type LocId = usize;

#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
pub struct Network {
    pub name: String,
    /// Named integer constants (printed as `const int`); expressions may use them by value only.
    pub constants: Vec<Constant>,
    pub clocks: Vec<Clock>,
    pub vars: Vec<Var>,
    pub channels: Vec<Channel>,
    pub automata: Vec<Automaton>,
    pub queries: Vec<Query>,
    /// Functions run on the discrete state when an edge is taken ([`Edge::run`],
    /// [`Guard::test`]); UPPAAL models only.
    #[serde(skip_serializing_if = "Vec::is_empty", default)]
    pub functions: Vec<program::Function>,
}

#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Constant {
    pub name: String,
    pub value: i64,
}

#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Clock {
    pub name: String,
    pub origin: Origin,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase", tag = "type")]
pub enum VarKind {
    /// `int[min,max]`
    Int {
        min: i64,
        max: i64,
    },
    Bool,
}

/// How the origin of a resource observer's counter ends (`ta::lower::resource_model`):
/// the readable strategies and the executives print these variables.
pub const RESOURCE_OBSERVER: &str = "(resource observer)";

#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Var {
    pub name: String,
    pub kind: VarKind,
    /// Initial value (booleans: 0 or 1).
    pub init: i64,
    pub origin: Origin,
}

#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Channel {
    pub name: String,
    pub broadcast: bool,
    /// `urgent chan`: time may not pass while a synchronisation on it is enabled
    /// (its edges have no clock guards).
    #[serde(skip_serializing_if = "std::ops::Not::not", default)]
    pub urgent: bool,
    pub origin: Origin,
}

#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Automaton {
    pub name: String,
    pub locations: Vec<Location>,
    pub initial: LocId,
    pub edges: Vec<Edge>,
    pub origin: Origin,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum LocKind {
    #[default]
    Normal,
    /// Time may not pass while any automaton is here.
    Urgent,
    /// Time may not pass, and the next move must leave a committed location.
    Committed,
}

#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Location {
    pub name: String,
    /// Conjunction of non-strict upper bounds.
    pub invariant: Vec<UpperBound>,
    pub kind: LocKind,
    pub origin: Origin,
}

/// `clock - minus <= bound` (or `clock <= bound` when `minus` is `None`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct UpperBound {
    pub clock: ClockId,
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub minus: Option<ClockId>,
    pub bound: i64,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Rel {
    #[serde(rename = "<")]
    Lt,
    #[serde(rename = "<=")]
    Le,
    #[serde(rename = "==")]
    Eq,
    #[serde(rename = ">=")]
    Ge,
    #[serde(rename = ">")]
    Gt,
}

impl Rel {
    pub fn symbol(self) -> &'static str {
        match self {
            Rel::Lt => "<",
            Rel::Le => "<=",
            Rel::Eq => "==",
            Rel::Ge => ">=",
            Rel::Gt => ">",
        }
    }
}

/// A clock atom `clock - minus REL constant` (`clock REL constant` without `minus`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct ClockAtom {
    pub clock: ClockId,
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub minus: Option<ClockId>,
    pub rel: Rel,
    pub constant: i64,
}

/// Data expressions over constants and variables (ints and booleans, C-like).
#[derive(Clone, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Expr {
    Int(i64),
    Bool(bool),
    Var(VarId),
    Not(Box<Expr>),
    Neg(Box<Expr>),
    Bin(BinOp, Box<Expr>, Box<Expr>),
    /// `c ? a : b` (from UPPAAL models: conditionals, functions, dynamic array indices).
    Cond(Box<Expr>, Box<Expr>, Box<Expr>),
}

#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
pub struct Guard {
    pub clocks: Vec<ClockAtom>,
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub data: Option<Expr>,
    /// A function of the network returning the rest of the data guard, run on the
    /// discrete state (a guard calling a function that loops over the state).
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub test: Option<program::FuncId>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SyncDir {
    /// `ch!`
    Send,
    /// `ch?`
    Receive,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct SyncLabel {
    pub channel: ChanId,
    pub dir: SyncDir,
}

#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Edge {
    pub source: LocId,
    pub target: LocId,
    pub guard: Guard,
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub sync: Option<SyncLabel>,
    /// Clock assignments `x := c` (c >= 0), applied after data updates.
    pub resets: Vec<(ClockId, i64)>,
    /// Data assignments `v := e`, applied in order.
    pub updates: Vec<(VarId, Expr)>,
    /// A function of the network run after the updates on the discrete state (an
    /// UPPAAL assignment label that cannot be computed at load time); its clock
    /// resets are applied with `resets`.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub run: Option<program::FuncId>,
    pub controllable: bool,
    pub origin: Origin,
}

/// State formulas of queries.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Prop {
    True,
    False,
    /// `Automaton.location`
    At(AutId, LocId),
    Data(Expr),
    Clock(ClockAtom),
    Not(Box<Prop>),
    And(Vec<Prop>),
    Or(Vec<Prop>),
}

/// The objectives of UPPAAL-TIGA control queries.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "objective")]
pub enum Query {
    /// `control: A<> goal`
    Reach { goal: Prop },
    /// `control: A[ safe U goal ]`
    Until { safe: Prop, goal: Prop },
    /// `control: A[ safe W goal ]`
    WeakUntil { safe: Prop, goal: Prop },
    /// `control: A[] safe`
    Safety { safe: Prop },
}

/// Codes of the lowering and of network files.
pub const CODES: &[CodeInfo] = &[
    CodeInfo {
        code: "E0501",
        title: "plan timeline names no state variable of the domain",
        explanation: "Every timeline of a plan (planned or observed) is lowered to a Plan automaton \
                      and a StateVar automaton of the domain's state variable of that name \
                      (`Component.timeline`, the component or the timeline). No state variable \
                      of the domain has the timeline's name. An alias of E0320: the lowering \
                      resolves plans with the plan checks' resolver (`plan::resolve_with`) and \
                      reports E0320 under this code, with a note naming E0320.",
    },
    CodeInfo {
        code: "E0502",
        title: "token value is not a value of its state variable",
        explanation: "A token's value must be one of the values of the state variable of its \
                      timeline; the lowering needs it to build the StateVar automaton. An alias \
                      of E0321, reported by the lowering (the plan checks' resolver, \
                      `plan::resolve_with`) under this code.",
    },
    CodeInfo {
        code: "E0503",
        title: "unallocated token cannot be lowered in the paper encoding",
        explanation: "No longer emitted. The paper encoding once refused `unallocated` \
                      tokens; it now lowers them, and the unallocated intervals the timeline \
                      reading leaves before late tokens: the state variable waits in its \
                      `released` location, for a time the plan bounds, until the interval's \
                      owner ends it (docs/encoding.md, Unallocated intervals).",
    },
    CodeInfo {
        code: "E0504",
        title: "consecutive tokens follow no transition of the domain",
        explanation: "In the paper encoding, leaving a token synchronises the Plan automaton \
                      with the StateVar automaton on the domain transition to the next value. \
                      The domain has no transition between these two values, so the plan could \
                      never be executed. Where the lowering resolves the plan against its \
                      domain this is E0323 of the plan checks, reported under this code.",
    },
    CodeInfo {
        code: "E0505",
        title: "relation names a token that does not exist",
        explanation: "A relation of the plan refers to a token index outside the plan.",
    },
    CodeInfo {
        code: "E0506",
        title: "relation can never hold",
        explanation: "A point constraint of a relation asks a token point to lie before time 0 \
                      or to differ from itself; no execution satisfies it.",
    },
    CodeInfo {
        code: "E0507",
        title: "empty plan",
        explanation: "The plan has no timeline with tokens: there is nothing to lower.",
    },
    CodeInfo {
        code: "W0508",
        title: "synchronization not encoded in the Observer (no longer emitted)",
        explanation: "No longer emitted: the Observer now checks every synchronization of the \
                      domain on the plan's tokens (E0520-E0524 and W0520 report what it cannot \
                      encode or what never holds). It was the warning that a synchronization was \
                      checked only through its containment relations (DURING-like and EQUALS: \
                      the target value holds whenever the trigger value holds), as in the \
                      paper's Figure 4, with other relations (BEFORE, CONTAINS, MEETS, ...), \
                      upper bounds and parameters left to the plan's own relations.",
    },
    CodeInfo {
        code: "E0510",
        title: "network refers to something that does not exist",
        explanation: "A network (read from JSON or built by a stage) refers to a clock, variable, \
                      channel, automaton or location index out of range, or declares two things \
                      of the same name.",
    },
    CodeInfo {
        code: "E0511",
        title: "network file is not valid JSON of a network",
        explanation: "`tgac solve NET.json` reads the JSON written by `tgac build --emit json`. \
                      The file does not parse as such a network; the message gives the line and \
                      column.",
    },
    CodeInfo {
        code: "E0512",
        title: "unknown value name in --uncontrollable",
        explanation: "`--uncontrollable` lists values whose ends nature decides, by name \
                      (`TakingPicture`: that value of every state variable) or qualified by \
                      the component, the timeline or both (`Camera.TakingPicture`, \
                      `Camera.camera.TakingPicture`: that value of that state variable only); \
                      a name given there names no value of the domain's state variables.",
    },
    CodeInfo {
        code: "E0520",
        title: "synchronization met by several choices of targets, none implied",
        explanation: "The Observer checks a synchronization on each token that holds its trigger \
                      value: some body's targets must be tokens of the plan whose relations and \
                      parameter constraints hold. When the plan's own relations imply one choice \
                      of targets, nothing more is checked; when exactly one choice is possible, \
                      its relations become requirements. Here several choices remain possible \
                      and the plan's relations pick none: the Observer would have to check a \
                      disjunction, which it does not encode. State the chosen instance as \
                      relations of the plan, as PLATINUm's plans do (`tp1 DURING [0, +INF] \
                      [0, +INF] at1`).",
    },
    CodeInfo {
        code: "E0521",
        title: "synchronization needs a timeline the plan does not have, within the horizon",
        explanation: "A synchronization's targets are looked for among the plan's tokens. A \
                      target on a state variable that has no timeline (or no token) in the plan \
                      may lie past the horizon, outside the plan (W0525); here its relations \
                      place it within the horizon (`DURING`, `CONTAINS`, `BEFORE [0, 10]` of a \
                      token that ends before the horizon less 10), and no other body of the \
                      synchronization can be met: the plan says nothing of that timeline, so the \
                      synchronization cannot be checked. Add the timeline to the plan.",
    },
    CodeInfo {
        code: "W0525",
        title: "a synchronization met by a target past the horizon",
        explanation: "A target of the synchronization lies on a state variable that has no \
                      timeline in the plan, and its relations allow it to start at the horizon \
                      or later (`BEFORE [0, +INF]`: a `Communicating` token some time after a \
                      `TakeSample`, as PLATINUm's europa-rover plans leave it). PLATINUm accepts \
                      such plans: the target may come after the plan. tgac accepts them too, \
                      taking the synchronization as met past the horizon, and warns: the check \
                      of that target is outside the plan. Whatever the relations ask of the \
                      plan's own tokens so that such a target is possible is still checked.",
    },
    CodeInfo {
        code: "E0522",
        title: "parameter constraint on an open parameter that cannot be encoded",
        explanation: "Parameter constraints are compared when the model is built where the \
                      plan fixes the parameters. Where it leaves them open (PLATINUm's plans \
                      often omit them), equalities are solved for the whole plan, and every \
                      other constraint that reads an open parameter (`!=`, `<`, `?a + 2 <= ?b`) \
                      is carried into the automata: the parameter becomes a bounded variable \
                      that the controller chooses before execution (the `Parameters` \
                      automaton), and the Observer checks the constraint when its trigger \
                      token starts (docs/encoding.md, Open parameters). This code says that \
                      such a constraint cannot be encoded: the parameter's numeric type is \
                      unbounded (`[0, +INF]`) or has more than 2^20 values, or more than 1024 \
                      values are left to choose from (a variable that a constraint reads \
                      with another keeps every value of its type; one read alone keeps one \
                      value per outcome of its constraints), or equalities join parameters \
                      of different types into one variable, or the constraint \
                      names a variable that is no argument of the values it relates. Give the \
                      parameter in the plan, or bound its type in the domain.",
    },
    CodeInfo {
        code: "E0523",
        title: "too many choices of target tokens",
        explanation: "A synchronization is checked by examining every choice of the plan's \
                      tokens for its targets (the product over its token variables); more than \
                      4096 choices for one trigger token and body are not examined.",
    },
    CodeInfo {
        code: "E0524",
        title: "open parameters cannot meet every synchronization",
        explanation: "The plan leaves a token's parameter open, and the synchronizations met on \
                      the plan's tokens ask it to equal two different constants (through \
                      equalities such as `?x1 = ?x2` with other tokens' parameters), or \
                      equalities join it with parameters whose types have no value in common: \
                      no choice of the parameter meets them all.",
    },
    CodeInfo {
        code: "W0520",
        title: "a synchronization that no execution meets",
        explanation: "No choice of the plan's tokens can meet this synchronization on a token \
                      that holds its trigger value: each candidate's relations contradict the \
                      plan's bounds and relations, or its parameters differ. Every execution \
                      breaks the domain, so the Observer gets an unguarded edge to ERR and the \
                      plan is not controllable. A target may also be a new token after the last \
                      token of a timeline (the plan's unplanned future), if the domain lets \
                      its value follow.",
    },
    CodeInfo {
        code: "E0526",
        title: "resources are not modelled in the automata",
        explanation: "Both encodings model a plan's resource timelines with a resource observer \
                      (docs/resources.md): bounded counters changed when each resource token \
                      starts and ends, on the edges of the state variable's token it EQUALS or \
                      of a token automaton of its own. What they cannot model: a plan over a \
                      domain whose synchronizations use a resource but with no timeline of it \
                      (PLATINUm's plan text, where the \
                      tokens its synchronizations imply cannot be derived, W0334: nothing says \
                      which of its tokens use it), and a \
                      plan with resource timelines given without its domain. Such a plan is \
                      decided on its temporal network by the STNU path when it is an STNU.",
    },
    CodeInfo {
        code: "E0513",
        title: "unknown output format",
        explanation: "`--emit` takes a comma-separated list of xml, q, xta, dot and json.",
    },
];

impl Network {
    pub fn add_clock(&mut self, name: impl Into<String>, origin: Origin) -> ClockId {
        self.clocks.push(Clock { name: name.into(), origin });
        self.clocks.len() - 1
    }

    pub fn add_var(
        &mut self,
        name: impl Into<String>,
        kind: VarKind,
        init: i64,
        origin: Origin,
    ) -> VarId {
        self.vars.push(Var { name: name.into(), kind, init, origin });
        self.vars.len() - 1
    }

    pub fn add_channel(
        &mut self,
        name: impl Into<String>,
        broadcast: bool,
        origin: Origin,
    ) -> ChanId {
        self.channels.push(Channel { name: name.into(), broadcast, urgent: false, origin });
        self.channels.len() - 1
    }

    pub fn find_automaton(&self, name: &str) -> Option<AutId> {
        self.automata.iter().position(|a| a.name == name)
    }

    /// Sizes of the network, as in the paper's Table 1 (bytes are added by the exporter).
    pub fn stats(&self) -> Stats {
        Stats {
            automata: self.automata.len(),
            locations: self.automata.iter().map(|a| a.locations.len()).sum(),
            edges: self.automata.iter().map(|a| a.edges.len()).sum(),
            clocks: self.clocks.len(),
            variables: self.vars.len(),
            channels: self.channels.len(),
        }
    }
}

/// Sizes of a network.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Stats {
    pub automata: usize,
    pub locations: usize,
    pub edges: usize,
    pub clocks: usize,
    pub variables: usize,
    pub channels: usize,
}

impl Automaton {
    pub fn new(name: impl Into<String>, origin: Origin) -> Automaton {
        Automaton {
            name: name.into(),
            locations: Vec::new(),
            initial: 0,
            edges: Vec::new(),
            origin,
        }
    }

    pub fn add_location(
        &mut self,
        name: impl Into<String>,
        invariant: Vec<UpperBound>,
        origin: Origin,
    ) -> LocId {
        self.locations.push(Location {
            name: name.into(),
            invariant,
            kind: LocKind::Normal,
            origin,
        });
        self.locations.len() - 1
    }

    pub fn find_location(&self, name: &str) -> Option<LocId> {
        self.locations.iter().position(|l| l.name == name)
    }
}

impl Edge {
    /// An edge with no guard, sync, reset or update.
    pub fn new(source: LocId, target: LocId, controllable: bool, origin: Origin) -> Edge {
        Edge {
            source,
            target,
            guard: Guard::default(),
            sync: None,
            resets: Vec::new(),
            updates: Vec::new(),
            run: None,
            controllable,
            origin,
        }
    }
}

impl ClockAtom {
    pub fn new(clock: ClockId, rel: Rel, constant: i64) -> ClockAtom {
        ClockAtom { clock, minus: None, rel, constant }
    }
}

impl Guard {
    /// Adds a data conjunct.
    pub fn and_data(&mut self, e: Expr) {
        self.data = Some(match self.data.take() {
            None => e,
            Some(d) => Expr::Bin(BinOp::And, Box::new(d), Box::new(e)),
        });
    }
}

impl Expr {
    pub fn bin(op: BinOp, a: Expr, b: Expr) -> Expr {
        Expr::Bin(op, Box::new(a), Box::new(b))
    }

    pub fn var_cmp(v: VarId, op: BinOp, c: i64) -> Expr {
        Expr::bin(op, Expr::Var(v), Expr::Int(c))
    }

    /// Calls `f` on every variable the expression reads.
    pub fn visit_vars(&self, f: &mut impl FnMut(VarId)) {
        match self {
            Expr::Var(v) => f(*v),
            Expr::Not(e) | Expr::Neg(e) => e.visit_vars(f),
            Expr::Bin(_, a, b) => {
                a.visit_vars(f);
                b.visit_vars(f);
            }
            Expr::Cond(c, a, b) => {
                c.visit_vars(f);
                a.visit_vars(f);
                b.visit_vars(f);
            }
            Expr::Int(_) | Expr::Bool(_) => {}
        }
    }

    /// Renumbers variables.
    pub fn map_vars(&mut self, f: &impl Fn(VarId) -> VarId) {
        match self {
            Expr::Var(v) => *v = f(*v),
            Expr::Not(e) | Expr::Neg(e) => e.map_vars(f),
            Expr::Bin(_, a, b) => {
                a.map_vars(f);
                b.map_vars(f);
            }
            Expr::Cond(c, a, b) => {
                c.map_vars(f);
                a.map_vars(f);
                b.map_vars(f);
            }
            Expr::Int(_) | Expr::Bool(_) => {}
        }
    }
}
