//! The ground timeline model, between the checked source and the automata.
//!
//! - [`Domain`]: state variables with their values, value durations, transitions and
//!   controllability, and the synchronizations reduced to point constraints;
//! - [`Plan`]: a flexible plan — timelines of tokens with end and duration bounds —
//!   and its relations, named as written and reduced to point constraints;
//! - [`RelationLibrary`]: the named relations, defined from the four point primitives
//!   (the bundled ones come from `stdlib/`, users add their own the same way);
//! - [`stn`]: the plan as a temporal network, checked by propagation;
//! - [`resource`]: resources and the uses synchronizations make of them.

pub mod resource;
pub mod stn;

pub use resource::{Amount, ResId, Resource, ResourceKind, ResourceUse, UseKind};

use crate::source::Origin;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

pub type SvId = usize;
pub type ValueId = usize;

/// A closed interval `[lb, ub]` of integers; `ub == None` is `+INF`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct Interval {
    pub lb: i64,
    pub ub: Option<i64>,
}

impl Interval {
    pub const ANY_NONNEG: Interval = Interval { lb: 0, ub: None };

    pub fn new(lb: i64, ub: Option<i64>) -> Interval {
        Interval { lb, ub }
    }

    pub fn exactly(v: i64) -> Interval {
        Interval { lb: v, ub: Some(v) }
    }

    pub fn is_empty(&self) -> bool {
        self.ub.is_some_and(|u| u < self.lb)
    }

    pub fn contains(&self, v: i64) -> bool {
        v >= self.lb && self.ub.is_none_or(|u| v <= u)
    }

    /// Is `self` a subset of `other`?
    pub fn within(&self, other: &Interval) -> bool {
        self.lb >= other.lb
            && match (self.ub, other.ub) {
                (_, None) => true,
                (None, Some(_)) => false,
                (Some(a), Some(b)) => a <= b,
            }
    }
}

impl std::fmt::Display for Interval {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.ub {
            Some(u) => write!(f, "[{}, {}]", self.lb, u),
            None => write!(f, "[{}, +INF]", self.lb),
        }
    }
}

// ---------------------------------------------------------------- domain

#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
pub struct Domain {
    pub name: String,
    /// `TEMPORAL_MODULE name = [origin, horizon], resolution;`
    pub origin_time: i64,
    pub horizon: i64,
    pub state_vars: Vec<StateVar>,
    pub syncs: Vec<Synchronization>,
    /// The parameter types (`PAR_TYPE`), which [`Value::params`] name.
    #[serde(default)]
    pub par_types: Vec<ParType>,
    /// The resource timelines that can bind (the others are grounded away, W0205).
    #[serde(default)]
    pub resources: Vec<Resource>,
    pub origin: Origin,
}

/// `PAR_TYPE NumericParameterType name = [lo, hi];` or
/// `PAR_TYPE EnumerationParameterType name = { A, B };`.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct ParType {
    pub name: String,
    pub kind: ParDomain,
}

/// The values of a parameter type.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum ParDomain {
    /// An integer range; `None` is `-INF` (`lo`) or `+INF` (`hi`).
    Numeric { lo: Option<i64>, hi: Option<i64> },
    /// The literals, in the declared order (a literal's index is its code).
    Enumeration(Vec<String>),
}

impl Domain {
    /// A parameter type by name.
    pub fn par_type(&self, name: &str) -> Option<&ParType> {
        self.par_types.iter().find(|p| p.name == name)
    }

    /// Finds a state variable by `Component.timeline`, by component or by timeline
    /// name (PLATINUm plans name timelines by component).
    pub fn find_sv(&self, name: &str) -> Option<SvId> {
        self.state_vars.iter().position(|s| s.qualified_name() == name).or_else(|| {
            self.state_vars.iter().position(|s| s.component == name || s.timeline == name)
        })
    }
}

#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct StateVar {
    pub component: String,
    pub timeline: String,
    /// The component's type name.
    pub type_name: String,
    /// Labelled `uncontrollable` or `external`: nature decides its values.
    pub external: bool,
    pub values: Vec<Value>,
    pub origin: Origin,
}

impl StateVar {
    pub fn qualified_name(&self) -> String {
        format!("{}.{}", self.component, self.timeline)
    }

    pub fn find_value(&self, name: &str) -> Option<ValueId> {
        self.values.iter().position(|v| v.name == name)
    }
}

#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Value {
    pub name: String,
    /// Parameter type names, in order.
    pub params: Vec<String>,
    pub duration: Interval,
    /// False when nature decides the end (`<u>` tag, leading `_`, external timeline).
    pub controllable: bool,
    /// Values allowed next (the MEETS list).
    pub successors: Vec<ValueId>,
    pub origin: Origin,
}

/// `SYNCHRONIZE sv { VALUE v(...) { body } ... }`: when `trigger` holds, one of the
/// bodies must hold.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Synchronization {
    pub sv: SvId,
    pub value: ValueId,
    pub bodies: Vec<SyncBody>,
    pub origin: Origin,
}

#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct SyncBody {
    /// The trigger's arguments in this body (`VALUE GoingTo(?x, ?y)`).
    #[serde(default)]
    pub trigger_args: Vec<ParamArg>,
    /// Token variables; token 0 of [`TokenPoint`] is the trigger, token `i` is `targets[i - 1]`.
    pub targets: Vec<SyncTarget>,
    /// Relations as written, each with its reduction to point constraints.
    pub relations: Vec<Relation>,
    /// Parameter constraints between the arguments (`?x1 = ?x2`, `?a < ?b + 2`).
    #[serde(default)]
    pub constraints: Vec<ParamConstraint>,
    /// The body's resource tokens (`REQUIREMENT`, `PRODUCTION`, `CONSUMPTION`).
    #[serde(default)]
    pub uses: Vec<ResourceUse>,
    /// The relations that name a use: token `targets.len() + 1 + j` is `uses[j]`
    /// (see [`resource`]); [`SyncBody::relations`] never names one.
    #[serde(default)]
    pub use_relations: Vec<Relation>,
    pub origin: Origin,
}

impl SyncBody {
    /// The body token index of use `j`.
    pub fn use_token(&self, j: usize) -> usize {
        self.targets.len() + 1 + j
    }

    /// The body as far as its first `k` targets: those targets, the relations between
    /// the trigger and them, and the parameter constraints whose variables they bind.
    /// A choice of tokens for the first `k` targets that breaks the prefix breaks the
    /// whole body, so a search of targets can prune there.
    pub fn prefix(&self, k: usize) -> SyncBody {
        let targets: Vec<SyncTarget> = self.targets.iter().take(k).cloned().collect();
        let bound: std::collections::HashSet<&str> = std::iter::once(&self.trigger_args)
            .chain(targets.iter().map(|t| &t.args))
            .flatten()
            .filter_map(|a| match a {
                ParamArg::Var { name, .. } => Some(name.as_str()),
                ParamArg::Const(_) => None,
            })
            .collect();
        let within = |p: &TokenPoint| match p {
            TokenPoint::Zero => true,
            TokenPoint::Start(j) | TokenPoint::End(j) => *j <= k,
        };
        let relations = self
            .relations
            .iter()
            .filter(|r| r.reference <= k && r.target.is_none_or(|t| t <= k))
            .filter(|r| r.constraints.iter().all(|c| within(&c.from) && within(&c.to)))
            .cloned()
            .collect();
        let constraints = self
            .constraints
            .iter()
            .filter(|c| c.terms.iter().all(|(_, v)| bound.contains(v.as_str())))
            .cloned()
            .collect();
        SyncBody {
            trigger_args: self.trigger_args.clone(),
            targets,
            relations,
            constraints,
            uses: Vec::new(),
            use_relations: Vec::new(),
            origin: self.origin.clone(),
        }
    }
}

/// An argument of a value in a synchronization: a variable, possibly bound inline
/// (`?pan = 0`), or a constant.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum ParamArg {
    Var { name: String, binding: Option<String> },
    Const(String),
}

/// `sum(coef * var) + constant  op  0`, or an enumeration comparison written with
/// symbols: `terms` name variables, `symbols` enumeration literals (then the
/// constraint is `lhs op rhs` with one term or symbol on each side, `op` `=` or `!=`).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct ParamConstraint {
    /// Left side minus right side: `(coefficient, variable)`.
    pub terms: Vec<(i64, String)>,
    pub constant: i64,
    /// Enumeration literals with their sign (+1 left, -1 right).
    pub symbols: Vec<(i64, String)>,
    pub op: ParamOp,
    pub origin: Origin,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum ParamOp {
    Eq,
    Ne,
    Lt,
    Le,
    Gt,
    Ge,
}

#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct SyncTarget {
    pub var: String,
    pub sv: SvId,
    pub value: ValueId,
    /// `<!>`: must be a new token; `<?>`: must unify with an existing one; none: either.
    pub flag: Option<char>,
    /// The value's arguments as written.
    #[serde(default)]
    pub args: Vec<ParamArg>,
    pub origin: Origin,
}

// ---------------------------------------------------------------- relations

/// One end of a token, or the time origin.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum TokenPoint {
    Start(usize),
    End(usize),
    /// Absolute time 0.
    Zero,
}

impl TokenPoint {
    /// The same end of the token `map` gives for this one's index.
    pub fn renumbered(self, map: impl Fn(usize) -> usize) -> TokenPoint {
        match self {
            TokenPoint::Start(t) => TokenPoint::Start(map(t)),
            TokenPoint::End(t) => TokenPoint::End(map(t)),
            TokenPoint::Zero => TokenPoint::Zero,
        }
    }
}

/// `bounds.lb <= to - from <= bounds.ub`.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct PointConstraint {
    pub from: TokenPoint,
    pub to: TokenPoint,
    pub bounds: Interval,
}

/// A relation as written (`ref NAME bounds tgt`) and its reduction to point constraints.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Relation {
    pub name: String,
    /// The reference token (`from`).
    pub reference: usize,
    /// The target token, or `None` for relations with a time (`starts_at 0`).
    pub target: Option<usize>,
    pub bounds: Vec<Interval>,
    pub constraints: Vec<PointConstraint>,
    pub origin: Origin,
}

impl Relation {
    /// The relation between the tokens `map` gives for its tokens' indices (a plan's
    /// tokens renumbered, or local indices placed among a plan's).
    pub fn renumbered(&self, map: impl Fn(usize) -> usize) -> Relation {
        let mut out = self.clone();
        out.reference = map(self.reference);
        out.target = self.target.map(&map);
        for c in &mut out.constraints {
            c.from = c.from.renumbered(&map);
            c.to = c.to.renumbered(&map);
        }
        out
    }
}

/// Which interval a primitive speaks of in a relation definition.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Side {
    Reference,
    Target,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum End {
    Start,
    End,
}

/// A point of a relation definition: an end of the reference or target interval, or time 0.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum DefPoint {
    Point(Side, End),
    Zero,
}

/// Where the bounds of a primitive come from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum DefBound {
    /// The i-th bound argument of the relation.
    Param(usize),
    Fixed(Interval),
}

/// `to - from ∈ bound`, one of the point primitives a relation reduces to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct Primitive {
    pub from: DefPoint,
    pub to: DefPoint,
    pub bound: DefBound,
}

#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct RelationDef {
    pub name: String,
    /// Number of bound arguments.
    pub params: usize,
    /// Bound arguments used when the relation is written without bounds.
    pub defaults: Vec<Interval>,
    /// True for relations between a token and a time (`starts_at 0`, `AT-START`).
    pub with_time: bool,
    pub primitives: Vec<Primitive>,
    pub origin: Origin,
}

/// The named relations known to a run, keyed by normalised name (lower case, `_` as `-`).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
pub struct RelationLibrary {
    defs: BTreeMap<String, RelationDef>,
}

impl RelationLibrary {
    pub fn normalise(name: &str) -> String {
        name.to_ascii_lowercase().replace('_', "-")
    }

    /// Adds a definition; returns the previous one of the same name, if any.
    pub fn define(&mut self, def: RelationDef) -> Option<RelationDef> {
        self.defs.insert(Self::normalise(&def.name), def)
    }

    pub fn get(&self, name: &str) -> Option<&RelationDef> {
        self.defs.get(&Self::normalise(name))
    }

    pub fn iter(&self) -> impl Iterator<Item = &RelationDef> {
        self.defs.values()
    }

    /// Reduces `reference NAME bounds target` to point constraints. With fewer
    /// bounds than parameters, the definition's defaults fill the rest. `Err` gives
    /// the expected number of bounds. For a time relation, `target` is ignored and
    /// `time` is the absolute time argument.
    pub fn expand(
        &self,
        def: &RelationDef,
        reference: usize,
        target: Option<usize>,
        bounds: &[Interval],
    ) -> Result<Vec<PointConstraint>, usize> {
        if bounds.len() != def.params && !(bounds.is_empty() && def.defaults.len() == def.params) {
            return Err(def.params);
        }
        let args: &[Interval] = if bounds.is_empty() { &def.defaults } else { bounds };
        let point = |p: DefPoint| match p {
            DefPoint::Zero => TokenPoint::Zero,
            DefPoint::Point(side, end) => {
                let tok = match side {
                    Side::Reference => reference,
                    Side::Target => target.unwrap_or(reference),
                };
                match end {
                    End::Start => TokenPoint::Start(tok),
                    End::End => TokenPoint::End(tok),
                }
            }
        };
        Ok(def
            .primitives
            .iter()
            .map(|p| PointConstraint {
                from: point(p.from),
                to: point(p.to),
                bounds: match p.bound {
                    DefBound::Param(i) => args[i],
                    DefBound::Fixed(b) => b,
                },
            })
            .collect())
    }
}

// ---------------------------------------------------------------- plans

/// A flexible plan over `[0, horizon]`.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
pub struct Plan {
    pub name: String,
    /// The domain it is written for (PLATINUm plans do not say; then empty).
    pub domain: String,
    pub horizon: i64,
    pub timelines: Vec<PlanTimeline>,
    /// Relations between tokens; token indices are global ([`Plan::tokens`] order).
    pub relations: Vec<Relation>,
    /// Resource timelines: their tokens (`REQUIREMENT(3)`, ...) may overlap, each has
    /// a start of its own. Their global indices follow those of [`Plan::tokens`]
    /// ([`Plan::resource_token_index`]).
    #[serde(default)]
    pub resources: Vec<PlanTimeline>,
    /// Relations that name a resource token (global indices as above).
    #[serde(default)]
    pub resource_relations: Vec<Relation>,
    pub origin: Origin,
}

#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct PlanTimeline {
    /// As written: `Component.timeline`, or a component/timeline name.
    pub name: String,
    /// Observed, never decided (PLATINUm's `observation` section).
    pub external: bool,
    pub tokens: Vec<Token>,
    pub origin: Origin,
}

/// A token: its value holds from its start to its end. A *joined* token starts where
/// the previous token of its timeline ends (time 0 for the first); before a token that
/// is not joined an unallocated interval may lie, as long as the constraints allow.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Token {
    /// The id as written (PLATINUm numbers; tgac names).
    pub id: String,
    /// Value name; empty for an `unallocated` token of a PLATINUm plan.
    pub value: String,
    /// Ground parameters as written.
    pub params: Vec<String>,
    /// Absolute end bounds.
    pub end: Interval,
    pub duration: Interval,
    /// Stated in the plan: `Some(false)` for `uncontrollable`/`<u>`, `Some(true)` for `<c>`.
    pub controllable: Option<bool>,
    pub unallocated: bool,
    /// Starts where the previous token of its timeline ends (time 0 for the first);
    /// false: its start is a time point of its own, after that end (`plan::read_timelines`).
    #[serde(default = "joined_by_default")]
    pub joined: bool,
    pub origin: Origin,
}

fn joined_by_default() -> bool {
    true
}

impl Plan {
    /// All tokens in global order (timeline by timeline), with their timeline index.
    pub fn tokens(&self) -> impl Iterator<Item = (usize, &Token)> {
        self.timelines.iter().enumerate().flat_map(|(i, tl)| tl.tokens.iter().map(move |t| (i, t)))
    }

    /// Global index of token `k` of timeline `tl`.
    pub fn token_index(&self, tl: usize, k: usize) -> usize {
        self.timelines[..tl].iter().map(|t| t.tokens.len()).sum::<usize>() + k
    }

    /// Number of tokens of the state-variable timelines.
    pub fn token_count(&self) -> usize {
        self.timelines.iter().map(|t| t.tokens.len()).sum()
    }

    /// Global index of token `k` of resource timeline `r`.
    pub fn resource_token_index(&self, r: usize, k: usize) -> usize {
        self.token_count() + self.resources[..r].iter().map(|t| t.tokens.len()).sum::<usize>() + k
    }

    /// (resource timeline, position) of a global index past the state-variable tokens.
    pub fn resource_token_at(&self, index: usize) -> Option<(usize, usize)> {
        let mut index = index.checked_sub(self.token_count())?;
        for (i, tl) in self.resources.iter().enumerate() {
            if index < tl.tokens.len() {
                return Some((i, index));
            }
            index -= tl.tokens.len();
        }
        None
    }

    /// The resource tokens, with their resource timeline index, in global order.
    pub fn resource_tokens(&self) -> impl Iterator<Item = (usize, &Token)> {
        self.resources.iter().enumerate().flat_map(|(i, tl)| tl.tokens.iter().map(move |t| (i, t)))
    }

    /// (timeline, position) of a global token index.
    pub fn token_at(&self, mut index: usize) -> Option<(usize, usize)> {
        for (i, tl) in self.timelines.iter().enumerate() {
            if index < tl.tokens.len() {
                return Some((i, index));
            }
            index -= tl.tokens.len();
        }
        None
    }
}
