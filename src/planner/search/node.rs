//! A partial plan ([`Node`]): its tokens, their order on each timeline, its temporal
//! networks and parameter store, the flaws and resolvers named on it, and the
//! operations that add tokens, relations, transitions and places to it.

use super::forced::Forced;
use crate::ir::{Interval, Relation, ResId, ResourceKind, SvId, TokenPoint, UseKind, ValueId};
use crate::planner::model::{Model, PCons, PTerm, Scope};
use crate::planner::params::{Conflict, Params, Var};
use crate::planner::stn::{Inconsistent, Point, Stn};
use imbl::Vector;
use std::rc::Rc;

/// A token of a partial plan.
#[derive(Clone, Debug)]
pub struct Tok {
    pub sv: SvId,
    pub value: ValueId,
    /// Its parameters' variables (shared: a token's copy does not copy them).
    pub params: Rc<[Var]>,
    pub start: Point,
    pub end: Point,
    /// The problem element it stands for.
    pub element: Option<usize>,
    /// The goal whose refinement made it (for diagnostics).
    pub goal: Option<usize>,
    pub placed: bool,
    /// Its synchronization has been chosen (or it has none, or it is a fact).
    pub synced: bool,
    /// Connected by a transition (MEETS) to the next token of its timeline.
    pub meets_next: bool,
    /// Merged with another token (a goal resolved by unification).
    pub alias: Option<usize>,
}

/// A resource token of a partial plan (`search::resources`): a synchronization's use
/// of a resource, with its own start and end.
#[derive(Clone, Debug)]
pub struct UseTok {
    pub resource: ResId,
    pub kind: UseKind,
    pub amount: Var,
    pub start: Point,
    pub end: Point,
    /// The token whose synchronization made it.
    pub trigger: usize,
}

/// Token `USE_BASE + j` of [`Node::use_relations`] is `uses[j]`.
pub const USE_BASE: usize = 1 << 40;

/// A synchronization body being instantiated.
#[derive(Clone, Debug)]
pub struct SyncWork {
    pub trigger: usize,
    pub body: usize,
    pub locals: Vec<Var>,
    /// The token bound to each token variable.
    pub bound: Vec<Option<usize>>,
    /// Its trigger is forced content (`search::forced`): the new tokens it makes are too.
    pub eager: bool,
}

/// A partial plan. Its large parts are persistent vectors (`imbl`): a child node
/// shares them with its parent and copies only what its resolver changes.
#[derive(Clone, Debug)]
pub struct Node {
    pub toks: Vector<Tok>,
    /// Token order of each state variable.
    pub seqs: Vec<Vector<usize>>,
    /// The first token of the timeline starts at 0.
    pub head_done: Vec<bool>,
    /// The last token of the timeline ends at the horizon.
    pub tail_done: Vec<bool>,
    pub stn: Stn,
    /// With nature's durations at their maximum, then at their minimum (present when
    /// the plan must be dynamically controllable): both must stay consistent, since a
    /// controllable plan has a consistent execution for every choice of nature.
    pub extremes: Vec<Stn>,
    pub params: Params,
    /// Relations the plan relies on, token indices into `toks`.
    pub relations: Vector<Rc<Relation>>,
    pub work: Option<SyncWork>,
    /// A point fixed at time 0.
    pub zero: Point,
    /// The order of the flaws after binding and scheduling.
    pub order: FlawOrder,
    /// The domain's resources (`search::resources`).
    pub resources: std::rc::Rc<[ResourceKind]>,
    /// Resource tokens, and the relations that name them (indices: tokens of `toks`,
    /// uses from [`USE_BASE`]).
    pub uses: Vector<UseTok>,
    pub use_relations: Vector<Rc<Relation>>,
    /// Precedences posted between uses (`a` ends before `b` starts).
    pub precedences: Vector<(usize, usize)>,
    /// The domain's forcing values and gaps (`search::forced`).
    pub forced: Rc<Forced>,
    /// Forced content whose synchronization comes before any other flaw.
    pub eager: Vec<usize>,
}

/// The order in which pending synchronizations and timeline gaps are taken.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum FlawOrder {
    /// Synchronizations and the gaps between two tokens together, earliest first, then
    /// the heads and tails: the first part of the plan tightens the network before a
    /// later part is chosen (fast on the GOAC grid), but a gap filled before a later
    /// synchronization makes its token leaves no free place inside it.
    #[default]
    Interleaved,
    /// Every pending synchronization first (in token order), then the gaps, heads and
    /// tails, earliest first: every token exists before any gap is filled, so the
    /// search is complete over its resolvers. Tried when the interleaved search is
    /// exhausted.
    SyncsFirst,
}

/// A flaw of a partial plan.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Flaw {
    Bind(usize),
    Sync(usize),
    Schedule(usize),
    Head(SvId),
    Gap(SvId, usize),
    Tail(SvId),
    /// A resource whose uses may exceed it (`search::resources`).
    Resource(ResId),
}

/// A resolver of a flaw.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Choice {
    Body(usize, usize),
    BindExisting(usize, usize),
    BindNew(usize),
    Unify(usize, usize),
    Place(usize, usize),
    HeadZero(SvId),
    HeadPath(SvId, Vec<ValueId>),
    Connect(SvId, usize, Vec<ValueId>),
    TailHorizon(SvId),
    TailPath(SvId, Vec<ValueId>),
    /// The timeline ends with its last token, before the horizon if need be: PLATINUm's
    /// reading, which completes only the gaps between a timeline's tokens. Tried only
    /// where every other resolver of the tail fails (`Search::run`).
    TailOpen(SvId),
    /// Use `a` ends before use `b` starts.
    Precede(usize, usize),
}

impl Choice {
    /// Tokens the resolver adds (least commitment: fewer first).
    pub fn added_tokens(&self) -> usize {
        match self {
            Choice::BindNew(_) => 1,
            Choice::HeadPath(_, p) | Choice::Connect(_, _, p) | Choice::TailPath(_, p) => p.len(),
            _ => 0,
        }
    }
}

/// Longest path of transitions tried to fill a gap.
pub const MAX_PATH: usize = 3;

/// A resolver made the partial plan inconsistent.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Fail;

impl Node {
    pub fn new(m: &Model) -> Node {
        let n = m.domain.state_vars.len();
        let mut stn = Stn::new(m.horizon);
        let zero = stn.add_point();
        stn.restrict(zero, Interval::exactly(0)).expect("a fresh point");
        let extremes = if m.nature.is_some() { vec![stn.clone(), stn.clone()] } else { vec![] };
        Node {
            extremes,
            toks: Vector::new(),
            seqs: vec![Vector::new(); n],
            head_done: vec![false; n],
            tail_done: vec![false; n],
            stn,
            params: Params::default(),
            relations: Vector::new(),
            work: None,
            zero,
            order: FlawOrder::default(),
            resources: m.domain.resources.iter().map(|r| r.kind).collect(),
            uses: Vector::new(),
            use_relations: Vector::new(),
            precedences: Vector::new(),
            forced: Rc::new(Forced::new(m)),
            eager: Vec::new(),
        }
    }

    pub(super) fn add_point(&mut self) -> Point {
        for x in &mut self.extremes {
            x.add_point();
        }
        self.stn.add_point()
    }

    /// `p ∈ window`, in every network.
    pub fn restrict(&mut self, p: Point, window: Interval) -> Result<(), Inconsistent> {
        self.stn.restrict(p, window)?;
        for x in &mut self.extremes {
            x.restrict(p, window)?;
        }
        Ok(())
    }

    /// `bounds.lb ≤ b − a ≤ bounds.ub`, in every network.
    pub fn constrain(&mut self, a: Point, b: Point, bounds: Interval) -> Result<(), Inconsistent> {
        self.stn.constrain(a, b, bounds)?;
        for x in &mut self.extremes {
            x.constrain(a, b, bounds)?;
        }
        Ok(())
    }

    /// The room left for nature: the sum over the tokens of the width of the window in
    /// which each can end, in the network with nature's durations at their maximum (the
    /// plain network when no value is nature's). Nature's tokens have their longest
    /// durations there, so what is left is what the controller can still give and take
    /// when nature takes its longest.
    pub fn worst_case_slack(&self) -> i64 {
        let net = self.extremes.first().unwrap_or(&self.stn);
        self.toks.iter().filter(|t| t.alias.is_none()).map(|t| net.width(t.end)).sum()
    }

    pub fn rep(&self, mut t: usize) -> usize {
        while let Some(a) = self.toks[t].alias {
            t = a;
        }
        t
    }

    /// A new token (not placed) with its duration and parameter ranges.
    pub fn new_token(
        &mut self,
        m: &Model,
        sv: SvId,
        value: ValueId,
        goal: Option<usize>,
    ) -> Result<usize, Fail> {
        self.new_token_promised(m, sv, value, goal, None)
    }

    /// As [`Node::new_token`]; with `promised`, a token of nature's whose duration
    /// nature keeps within those bounds (a fact's word, `planner::facts`): the copies
    /// of the network with nature at its extremes hold it within them, not at them.
    pub fn new_token_promised(
        &mut self,
        m: &Model,
        sv: SvId,
        value: ValueId,
        goal: Option<usize>,
        promised: Option<Interval>,
    ) -> Result<usize, Fail> {
        let (start, end) = (self.add_point(), self.add_point());
        let duration = m.domain.state_vars[sv].values[value].duration;
        self.stn.constrain(start, end, duration).map_err(|_| Fail)?;
        let nature = m.nature.as_ref().is_some_and(|n| n[sv][value]);
        for (k, x) in self.extremes.iter_mut().enumerate() {
            let d = match (nature, duration.ub, promised) {
                (true, _, Some(p)) => p,
                (true, Some(u), _) if k == 0 => Interval::exactly(u),
                (true, _, _) if k == 1 => Interval::exactly(duration.lb),
                _ => duration,
            };
            x.constrain(start, end, d).map_err(|_| Fail)?;
        }
        let params = m.params[sv][value].iter().map(|r| self.params.var(r.lo, r.hi)).collect();
        self.toks.push_back(Tok {
            sv,
            value,
            params,
            start,
            end,
            element: None,
            goal,
            placed: false,
            synced: m.syncs[sv][value].is_empty(),
            meets_next: false,
            alias: None,
        });
        Ok(self.toks.len() - 1)
    }

    pub(super) fn point(&self, p: TokenPoint, map: &[usize]) -> Point {
        match p {
            TokenPoint::Start(i) => self.toks[self.rep(map[i])].start,
            TokenPoint::End(i) => self.toks[self.rep(map[i])].end,
            TokenPoint::Zero => self.zero,
        }
    }

    /// Adds a relation between tokens (`map`: its token indices to `toks`).
    pub fn relate(&mut self, r: &Relation, map: &[usize]) -> Result<(), Fail> {
        for c in &r.constraints {
            let (a, b) = (self.point(c.from, map), self.point(c.to, map));
            self.constrain(a, b, c.bounds).map_err(|_| Fail)?;
        }
        let r = r.renumbered(|i| map[i]);
        self.relations.push_back(Rc::new(r));
        Ok(())
    }

    /// Applies a scope: fresh locals, unified with the arguments of `tokens[k]`.
    pub(super) fn apply_scope(
        &mut self,
        scope: &Scope,
        tokens: &[Option<usize>],
    ) -> Result<Vec<Var>, Fail> {
        let locals: Vec<Var> =
            (0..scope.vars).map(|_| self.params.var(i64::MIN / 4, i64::MAX / 4)).collect();
        for (k, t) in tokens.iter().enumerate() {
            if let Some(t) = t {
                self.bind_args(scope, &locals, k, *t)?;
            }
        }
        for c in &scope.constraints {
            self.constraint(c, &locals)?;
        }
        Ok(locals)
    }

    pub(super) fn bind_args(
        &mut self,
        scope: &Scope,
        locals: &[Var],
        k: usize,
        t: usize,
    ) -> Result<(), Fail> {
        let t = self.rep(t);
        let params = self.toks[t].params.clone();
        for (l, &p) in scope.args[k].iter().zip(params.iter()) {
            self.params.unify(locals[*l], p).map_err(|_| Fail)?;
        }
        Ok(())
    }

    fn constraint(&mut self, c: &PCons, locals: &[Var]) -> Result<(), Fail> {
        use crate::syntax::ast::CmpOp;
        let flip = |op| match op {
            CmpOp::Lt => CmpOp::Gt,
            CmpOp::Le => CmpOp::Ge,
            CmpOp::Gt => CmpOp::Lt,
            CmpOp::Ge => CmpOp::Le,
            o => o,
        };
        let r = match (c.lhs, c.rhs) {
            (PTerm::Var(a), PTerm::Var(b)) => self.params.relate(locals[a], c.op, locals[b]),
            (PTerm::Var(a), PTerm::Const(k)) => self.params.relate_const(locals[a], c.op, k),
            (PTerm::Const(k), PTerm::Var(a)) => self.params.relate_const(locals[a], flip(c.op), k),
            (PTerm::Const(a), PTerm::Const(b)) => {
                let ok = match c.op {
                    CmpOp::Eq => a == b,
                    CmpOp::Ne => a != b,
                    CmpOp::Lt => a < b,
                    CmpOp::Le => a <= b,
                    CmpOp::Gt => a > b,
                    CmpOp::Ge => a >= b,
                };
                if ok { Ok(()) } else { Err(Conflict) }
            }
        };
        r.map_err(|_| Fail)
    }

    /// `a` MEETS `b` by the transition `a.value → b.value`.
    pub fn connect(&mut self, m: &Model, a: usize, b: usize) -> Result<(), Fail> {
        let (ta, tb) = (&self.toks[a], &self.toks[b]);
        let sv = ta.sv;
        let Some(tr) = m.transitions[sv][ta.value].iter().find(|t| t.to == tb.value) else {
            return Err(Fail);
        };
        let scope = tr.scope.clone();
        self.apply_scope(&scope, &[Some(a), Some(b)])?;
        let (ea, sb) = (self.toks[a].end, self.toks[b].start);
        self.constrain(ea, sb, Interval::exactly(0)).map_err(|_| Fail)?;
        self.toks[a].meets_next = true;
        self.relations.push_back(Rc::new(Relation {
            name: "MEETS".into(),
            reference: a,
            target: Some(b),
            bounds: vec![],
            constraints: vec![crate::ir::PointConstraint {
                from: TokenPoint::End(a),
                to: TokenPoint::Start(b),
                bounds: Interval::exactly(0),
            }],
            origin: crate::source::Origin::new(
                crate::source::Span::default(),
                "transition of the domain",
            ),
        }));
        Ok(())
    }

    /// Inserts `t` at position `pos` of its timeline, with the cheap lower bound of
    /// the transitions needed on each side.
    pub fn place(&mut self, m: &Model, t: usize, pos: usize) -> Result<(), Fail> {
        let sv = self.toks[t].sv;
        let seq = &self.seqs[sv];
        let prev = pos.checked_sub(1).map(|p| seq[p]);
        let next = seq.get(pos).copied();
        if let Some(p) = prev {
            self.separate(m, p, t)?;
        }
        if let Some(n) = next {
            self.separate(m, t, n)?;
        }
        self.seqs[sv].insert(pos, t);
        self.toks[t].placed = true;
        Ok(())
    }

    /// `a` before `b` on their timeline, at least the cheap lower bound of the path of
    /// transitions between their values apart: its minimum durations in the network and
    /// in the copy with nature at its minimum, nature's maximum durations in the copy
    /// with nature at its maximum (where nature's values on the path last their longest).
    fn separate(&mut self, m: &Model, a: usize, b: usize) -> Result<(), Fail> {
        let (sv, va, vb) = (self.toks[a].sv, self.toks[a].value, self.toks[b].value);
        let gap = m.gap_lower_bound(sv, va, vb).ok_or(Fail)?;
        let (e, s) = (self.toks[a].end, self.toks[b].start);
        self.constrain(e, s, Interval::new(gap, None)).map_err(|_| Fail)?;
        if let Some(x) = self.extremes.first_mut() {
            let gap = m.gap_lower_bound_at_max(sv, va, vb).ok_or(Fail)?;
            x.constrain(e, s, Interval::new(gap, None)).map_err(|_| Fail)?;
        }
        Ok(())
    }
}
