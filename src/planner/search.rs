//! Partial-plan refinement: a partial plan ([`Node`]) holds tokens, the order of the
//! tokens on each timeline, a temporal network and a parameter store. Its flaws are
//! taken in a fixed order — a synchronization being instantiated (bind its next
//! token variable), a token not yet on its timeline (scheduling: unify a goal with a
//! token, or insert the token at a free place; done as soon as a token is made, so
//! that the network knows its place before other choices), then, earliest first, a
//! token whose synchronization is pending (choose a body) or a gap between two tokens
//! of a timeline (a direct transition or a path of transitions), and last the head
//! and the tail of each timeline. Every resolver is applied to a
//! copy of the node; a copy whose network or store becomes inconsistent is pruned.
//! The search is a depth-first backtracking over the resolvers, ordered by the
//! heuristics of `Search::children` in the planner's module.

use super::model::{Model, PCons, PTerm, Scope};
use super::params::{Params, Var};
use super::stn::{Point, Stn};
use crate::ir::{Interval, Relation, SvId, TokenPoint, ValueId};

/// A token of a partial plan.
#[derive(Clone, Debug)]
pub struct Tok {
    pub sv: SvId,
    pub value: ValueId,
    pub params: Vec<Var>,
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

/// A synchronization body being instantiated.
#[derive(Clone, Debug)]
pub struct SyncWork {
    pub trigger: usize,
    pub body: usize,
    pub locals: Vec<Var>,
    /// The token bound to each token variable.
    pub bound: Vec<Option<usize>>,
}

#[derive(Clone, Debug)]
pub struct Node {
    pub toks: Vec<Tok>,
    /// Token order of each state variable.
    pub seqs: Vec<Vec<usize>>,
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
    pub relations: Vec<Relation>,
    pub work: Option<SyncWork>,
    /// A point fixed at time 0.
    pub zero: Point,
    /// The order of the flaws after binding and scheduling.
    pub order: FlawOrder,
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
            toks: Vec::new(),
            seqs: vec![Vec::new(); n],
            head_done: vec![false; n],
            tail_done: vec![false; n],
            stn,
            params: Params::default(),
            relations: Vec::new(),
            work: None,
            zero,
            order: FlawOrder::default(),
        }
    }

    fn add_point(&mut self) -> Point {
        for x in &mut self.extremes {
            x.add_point();
        }
        self.stn.add_point()
    }

    /// `p ∈ window`, in every network.
    pub fn restrict(&mut self, p: Point, window: Interval) -> Result<(), super::stn::Inconsistent> {
        self.stn.restrict(p, window)?;
        for x in &mut self.extremes {
            x.restrict(p, window)?;
        }
        Ok(())
    }

    /// `bounds.lb ≤ b − a ≤ bounds.ub`, in every network.
    pub fn constrain(
        &mut self,
        a: Point,
        b: Point,
        bounds: Interval,
    ) -> Result<(), super::stn::Inconsistent> {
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
        let (start, end) = (self.add_point(), self.add_point());
        let duration = m.domain.state_vars[sv].values[value].duration;
        self.stn.constrain(start, end, duration).map_err(|_| Fail)?;
        let nature = m.nature.as_ref().is_some_and(|n| n[sv][value]);
        for (k, x) in self.extremes.iter_mut().enumerate() {
            let d = match (nature, duration.ub) {
                (true, Some(u)) if k == 0 => Interval::exactly(u),
                (true, _) if k == 1 => Interval::exactly(duration.lb),
                _ => duration,
            };
            x.constrain(start, end, d).map_err(|_| Fail)?;
        }
        let params = m.params[sv][value].iter().map(|r| self.params.var(r.lo, r.hi)).collect();
        self.toks.push(Tok {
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

    fn point(&self, p: TokenPoint, map: &[usize]) -> Point {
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
        let mut r = r.clone();
        r.reference = map[r.reference];
        r.target = r.target.map(|t| map[t]);
        for c in &mut r.constraints {
            for p in [&mut c.from, &mut c.to] {
                *p = match *p {
                    TokenPoint::Start(i) => TokenPoint::Start(map[i]),
                    TokenPoint::End(i) => TokenPoint::End(map[i]),
                    TokenPoint::Zero => TokenPoint::Zero,
                };
            }
        }
        self.relations.push(r);
        Ok(())
    }

    /// Applies a scope: fresh locals, unified with the arguments of `tokens[k]`.
    fn apply_scope(&mut self, scope: &Scope, tokens: &[Option<usize>]) -> Result<Vec<Var>, Fail> {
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

    fn bind_args(&mut self, scope: &Scope, locals: &[Var], k: usize, t: usize) -> Result<(), Fail> {
        let t = self.rep(t);
        let params = self.toks[t].params.clone();
        for (l, p) in scope.args[k].iter().zip(params) {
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
                if ok { Ok(()) } else { Err(super::params::Conflict) }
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
        self.relations.push(Relation {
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
        });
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

    /// The first flaw, in the order of the module's documentation: the pending
    /// synchronizations and the gaps between two tokens of a timeline are taken
    /// together, earliest first (a synchronization at its trigger's earliest start, a
    /// gap at the earliest end of the token before it; a synchronization first on a
    /// tie), so that the transitions and synchronizations of the first part of the plan
    /// tighten the network before any choice about a later part is made; the heads
    /// and tails of the timelines come last, earliest first.
    pub fn next_flaw(&self) -> Option<Flaw> {
        if let Some(w) = &self.work {
            return Some(Flaw::Bind(w.trigger));
        }
        let live = |t: &&Tok| t.alias.is_none();
        if let Some((i, _)) = self.toks.iter().enumerate().find(|(_, t)| live(t) && !t.placed) {
            return Some(Flaw::Schedule(i));
        }
        if self.order == FlawOrder::SyncsFirst
            && let Some((i, _)) =
                self.toks.iter().enumerate().find(|(_, t)| live(t) && t.placed && !t.synced)
        {
            return Some(Flaw::Sync(i));
        }
        let mut best: Option<(i64, Flaw)> = None;
        let consider = |best: &mut Option<(i64, Flaw)>, time: i64, f: Flaw| {
            if best.is_none_or(|(b, _)| time < b) {
                *best = Some((time, f));
            }
        };
        for (i, t) in self.toks.iter().enumerate() {
            if live(&t) && t.placed && !t.synced {
                consider(&mut best, self.stn.bounds(t.start).lb, Flaw::Sync(i));
            }
        }
        for (sv, seq) in self.seqs.iter().enumerate() {
            for (i, &a) in seq.iter().enumerate().take(seq.len().saturating_sub(1)) {
                if !self.toks[a].meets_next {
                    consider(&mut best, self.stn.bounds(self.toks[a].end).lb, Flaw::Gap(sv, i));
                }
            }
        }
        if best.is_some() && self.order == FlawOrder::Interleaved {
            return best.map(|(_, f)| f);
        }
        for (sv, seq) in self.seqs.iter().enumerate() {
            let (Some(&first), Some(&last)) = (seq.first(), seq.last()) else { continue };
            if !self.head_done[sv] {
                consider(&mut best, self.stn.bounds(self.toks[first].start).lb, Flaw::Head(sv));
            }
            if !self.tail_done[sv] {
                consider(&mut best, self.stn.bounds(self.toks[last].end).lb, Flaw::Tail(sv));
            }
        }
        best.map(|(_, f)| f)
    }

    /// The resolvers of a flaw (not yet checked for consistency).
    pub fn choices(&self, m: &Model, flaw: Flaw) -> Vec<Choice> {
        match flaw {
            Flaw::Bind(_) => self.bind_choices(m),
            Flaw::Sync(t) => {
                let tok = &self.toks[t];
                (0..m.syncs[tok.sv][tok.value].len()).map(|b| Choice::Body(t, b)).collect()
            }
            Flaw::Schedule(t) => self.schedule_choices(m, t),
            Flaw::Head(sv) => {
                let first = &self.toks[self.seqs[sv][0]];
                let mut c = vec![Choice::HeadZero(sv)];
                c.extend(
                    m.predecessor_paths(sv, first.value, MAX_PATH)
                        .into_iter()
                        .map(|p| Choice::HeadPath(sv, p)),
                );
                c
            }
            Flaw::Gap(sv, i) => {
                let (a, b) = (&self.toks[self.seqs[sv][i]], &self.toks[self.seqs[sv][i + 1]]);
                m.paths(sv, a.value, Some(b.value), MAX_PATH)
                    .into_iter()
                    .map(|p| Choice::Connect(sv, i, p))
                    .collect()
            }
            Flaw::Tail(sv) => {
                let last = &self.toks[*self.seqs[sv].last().expect("non-empty")];
                let mut c = Vec::new();
                if m.domain.state_vars[sv].values[last.value].duration.ub.is_none()
                    || self.stn.bounds(last.end).ub == Some(m.horizon)
                {
                    c.push(Choice::TailHorizon(sv));
                }
                c.extend(
                    m.paths(sv, last.value, None, MAX_PATH)
                        .into_iter()
                        .map(|p| Choice::TailPath(sv, p)),
                );
                c
            }
        }
    }

    /// The next token variable to bind: `<?>` ones first, then plain, then `<!>`.
    fn next_target(&self, m: &Model) -> Option<usize> {
        let w = self.work.as_ref()?;
        let trig = &self.toks[w.trigger];
        let body = &m.syncs[trig.sv][trig.value][w.body].body;
        let rank = |f: Option<char>| match f {
            Some('?') => 0,
            None => 1,
            _ => 2,
        };
        (0..body.targets.len())
            .filter(|&k| w.bound[k].is_none())
            .min_by_key(|&k| rank(body.targets[k].flag))
    }

    fn bind_choices(&self, m: &Model) -> Vec<Choice> {
        let Some(w) = &self.work else { return vec![] };
        let Some(k) = self.next_target(m) else { return vec![] };
        let trig = &self.toks[w.trigger];
        let target = &m.syncs[trig.sv][trig.value][w.body].body.targets[k];
        let mut out = Vec::new();
        if target.flag != Some('!') {
            let mut existing: Vec<usize> = (0..self.toks.len())
                .filter(|&o| {
                    let t = &self.toks[o];
                    o != w.trigger
                        && t.alias.is_none()
                        && t.sv == target.sv
                        && t.value == target.value
                        && !w.bound.contains(&Some(o))
                })
                .collect();
            existing.sort_by_key(|&o| self.stn.bounds(self.toks[o].start).lb);
            out.extend(existing.into_iter().map(|o| Choice::BindExisting(k, o)));
        }
        if target.flag != Some('?') && !m.domain.state_vars[target.sv].external {
            out.push(Choice::BindNew(k));
        }
        out
    }

    fn schedule_choices(&self, m: &Model, t: usize) -> Vec<Choice> {
        let tok = &self.toks[t];
        let mut out = Vec::new();
        if let Some(e) = tok.element
            && !m.elements[e].mandatory
        {
            for (o, other) in self.toks.iter().enumerate() {
                if o != t
                    && other.alias.is_none()
                    && other.placed
                    && other.sv == tok.sv
                    && other.value == tok.value
                {
                    out.push(Choice::Unify(t, o));
                }
            }
        }
        let seq = &self.seqs[tok.sv];
        for pos in 0..=seq.len() {
            let free = if pos == 0 {
                seq.is_empty() || !self.head_done[tok.sv]
            } else if pos == seq.len() {
                !self.tail_done[tok.sv]
            } else {
                !self.toks[seq[pos - 1]].meets_next
            };
            if free {
                out.push(Choice::Place(t, pos));
            }
        }
        out
    }

    /// Applies a resolver to a copy of the node; `None` when it is inconsistent.
    pub fn apply(&self, m: &Model, c: &Choice) -> Option<Node> {
        let mut n = self.clone();
        n.apply_in_place(m, c).ok()?;
        Some(n)
    }

    pub fn apply_in_place(&mut self, m: &Model, c: &Choice) -> Result<(), Fail> {
        match c {
            Choice::Body(t, b) => self.start_body(m, *t, *b),
            Choice::BindExisting(k, o) => self.bind(m, *k, *o),
            Choice::BindNew(k) => {
                let w = self.work.as_ref().ok_or(Fail)?;
                let trig = &self.toks[w.trigger];
                let target = &m.syncs[trig.sv][trig.value][w.body].body.targets[*k];
                let (sv, value, goal) = (target.sv, target.value, trig.goal);
                let o = self.new_token(m, sv, value, goal)?;
                self.bind(m, *k, o)
            }
            Choice::Unify(t, o) => self.unify(*t, *o),
            Choice::Place(t, pos) => self.place(m, *t, *pos),
            Choice::HeadZero(sv) => {
                let first = self.seqs[*sv][0];
                self.head_done[*sv] = true;
                let s = self.toks[first].start;
                self.restrict(s, Interval::exactly(0)).map_err(|_| Fail)
            }
            Choice::HeadPath(sv, path) => {
                let first = self.seqs[*sv][0];
                let goal = self.toks[first].goal;
                let made = self.insert_path(m, *sv, 0, path, goal)?;
                self.head_done[*sv] = true;
                let s = self.toks[made[0]].start;
                self.restrict(s, Interval::exactly(0)).map_err(|_| Fail)?;
                self.chain(m, &made, Some(first))
            }
            Choice::Connect(sv, i, path) => {
                let (a, b) = (self.seqs[*sv][*i], self.seqs[*sv][*i + 1]);
                let goal = self.toks[b].goal.or(self.toks[a].goal);
                let made = self.insert_path(m, *sv, *i + 1, path, goal)?;
                let mut all = vec![a];
                all.extend(made);
                self.chain(m, &all, Some(b))
            }
            Choice::TailHorizon(sv) => {
                let last = *self.seqs[*sv].last().ok_or(Fail)?;
                self.tail_done[*sv] = true;
                let e = self.toks[last].end;
                self.restrict(e, Interval::exactly(m.horizon)).map_err(|_| Fail)
            }
            Choice::TailPath(sv, path) => {
                let last = *self.seqs[*sv].last().ok_or(Fail)?;
                let goal = self.toks[last].goal;
                let at = self.seqs[*sv].len();
                let made = self.insert_path(m, *sv, at, path, goal)?;
                let mut all = vec![last];
                all.extend(made.iter().copied());
                self.chain(m, &all, None)?;
                self.tail_done[*sv] = true;
                let e = self.toks[*made.last().ok_or(Fail)?].end;
                self.restrict(e, Interval::exactly(m.horizon)).map_err(|_| Fail)
            }
        }
    }

    fn insert_path(
        &mut self,
        m: &Model,
        sv: SvId,
        at: usize,
        path: &[ValueId],
        goal: Option<usize>,
    ) -> Result<Vec<usize>, Fail> {
        let mut made = Vec::new();
        for (k, &v) in path.iter().enumerate() {
            let t = self.new_token(m, sv, v, goal)?;
            self.seqs[sv].insert(at + k, t);
            self.toks[t].placed = true;
            made.push(t);
        }
        Ok(made)
    }

    /// Connects consecutive tokens of `tokens`, then the last to `then`.
    fn chain(&mut self, m: &Model, tokens: &[usize], then: Option<usize>) -> Result<(), Fail> {
        let mut all = tokens.to_vec();
        all.extend(then);
        for w in all.windows(2) {
            self.connect(m, w[0], w[1])?;
        }
        Ok(())
    }

    fn unify(&mut self, t: usize, o: usize) -> Result<(), Fail> {
        let (a, b) = (&self.toks[t], &self.toks[o]);
        let pairs: Vec<(Var, Var)> =
            a.params.iter().copied().zip(b.params.iter().copied()).collect();
        let points = [(a.start, b.start), (a.end, b.end)];
        for (x, y) in pairs {
            self.params.unify(x, y).map_err(|_| Fail)?;
        }
        for (x, y) in points {
            self.constrain(x, y, Interval::exactly(0)).map_err(|_| Fail)?;
        }
        self.toks[t].alias = Some(o);
        Ok(())
    }

    fn start_body(&mut self, m: &Model, t: usize, b: usize) -> Result<(), Fail> {
        let tok = &self.toks[t];
        let sb = &m.syncs[tok.sv][tok.value][b];
        let mut tokens = vec![None; sb.scope.args.len()];
        tokens[0] = Some(t);
        let locals = self.apply_scope(&sb.scope, &tokens)?;
        self.toks[t].synced = true;
        self.work = Some(SyncWork {
            trigger: t,
            body: b,
            locals,
            bound: vec![None; sb.body.targets.len()],
        });
        self.finish_body(m)
    }

    fn bind(&mut self, m: &Model, k: usize, o: usize) -> Result<(), Fail> {
        let w = self.work.clone().ok_or(Fail)?;
        let trig = &self.toks[w.trigger];
        let sb = &m.syncs[trig.sv][trig.value][w.body];
        self.bind_args(&sb.scope, &w.locals, k + 1, o)?;
        let mut map: Vec<Option<usize>> = vec![Some(w.trigger)];
        map.extend(w.bound.iter().copied());
        map[k + 1] = Some(o);
        for r in &sb.body.relations {
            let ends = [Some(r.reference), r.target];
            let touches = ends.contains(&Some(k + 1));
            let ready = ends.iter().flatten().all(|&i| map[i].is_some());
            if touches && ready {
                let full: Vec<usize> = map.iter().map(|x| x.unwrap_or(usize::MAX)).collect();
                self.relate(r, &full)?;
            }
        }
        if let Some(w) = &mut self.work {
            w.bound[k] = Some(o);
        }
        self.finish_body(m)
    }

    /// Closes the body when every token variable is bound (relations on the trigger
    /// alone are added then too).
    fn finish_body(&mut self, m: &Model) -> Result<(), Fail> {
        let Some(w) = &self.work else { return Ok(()) };
        if w.bound.iter().any(Option::is_none) {
            return Ok(());
        }
        let w = self.work.take().ok_or(Fail)?;
        let trig = &self.toks[w.trigger];
        let sb = &m.syncs[trig.sv][trig.value][w.body];
        let mut map = vec![w.trigger];
        map.extend(w.bound.iter().flatten());
        for r in &sb.body.relations {
            if r.reference == 0 && r.target.is_none_or(|t| t == 0) {
                self.relate(r, &map)?;
            }
        }
        Ok(())
    }
}
