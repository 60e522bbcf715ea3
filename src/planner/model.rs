//! The planning model: the ground domain ([`ir::Domain`]) together with what the
//! planner needs of the source that the IR does not keep — the parameter variables of
//! every transition and synchronization and their constraints — and the problem's
//! facts and goals with their `AT` bounds.

use crate::diagnostic::Diagnostic;
use crate::ir::{self, Interval, SvId, ValueId};
use crate::sema::DomainHir;
use crate::sema::hir::ParKind;
use crate::source::Span;
use crate::syntax::ast::{self, CmpOp, Factor, Literal, NumKind, ParValue, Statement};
use std::collections::HashMap;

/// A term of a parameter constraint: a local variable of a [`Scope`] or a constant.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PTerm {
    Var(usize),
    Const(i64),
}

/// `lhs op rhs` between two terms.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PCons {
    pub lhs: PTerm,
    pub op: CmpOp,
    pub rhs: PTerm,
}

/// Local parameter variables of a transition or a synchronization body: `args[k]`
/// are the variables of token k's arguments (0 = the predecessor or trigger).
#[derive(Clone, Debug, Default)]
pub struct Scope {
    pub vars: usize,
    pub args: Vec<Vec<usize>>,
    pub constraints: Vec<PCons>,
}

/// The range of a parameter type (enumerations by index).
#[derive(Clone, Debug)]
pub struct ParRange {
    pub lo: i64,
    pub hi: i64,
    pub symbols: Option<Vec<String>>,
}

/// An allowed transition `from → to` with its parameter scope (token 0 = from, 1 = to).
#[derive(Clone, Debug)]
pub struct Transition {
    pub to: ValueId,
    pub scope: Scope,
}

/// One alternative body of a synchronization, with its scope (token 0 = trigger).
#[derive(Clone, Debug)]
pub struct SyncBody {
    pub body: ir::SyncBody,
    pub scope: Scope,
}

/// A fact or a goal of the problem.
#[derive(Clone, Debug)]
pub struct Element {
    pub id: String,
    pub goal: bool,
    /// `<goal,!>`: a token of its own, never merged with another.
    pub mandatory: bool,
    pub sv: SvId,
    pub value: ValueId,
    /// Each argument: a constant, or free.
    pub args: Vec<Option<i64>>,
    pub start: Interval,
    pub end: Interval,
    pub duration: Interval,
    pub span: Span,
}

#[derive(Clone, Debug)]
pub struct Model {
    pub domain: ir::Domain,
    pub horizon: i64,
    /// `[sv][value]`: parameter ranges of the value's arguments.
    pub params: Vec<Vec<Vec<ParRange>>>,
    /// `[sv][value]`: the transitions out of the value.
    pub transitions: Vec<Vec<Vec<Transition>>>,
    /// `[sv][value]`: alternative bodies of the value's synchronization.
    pub syncs: Vec<Vec<Vec<SyncBody>>>,
    pub elements: Vec<Element>,
    /// Relations between problem elements, by element index.
    pub relations: Vec<ir::Relation>,
    /// `[sv][value]`: nature decides the value's end, when the plan must be dynamically
    /// controllable (see [`Model::set_nature`]); `None`: consistency is enough.
    pub nature: Option<Vec<Vec<bool>>>,
    /// Parameter constraints the planner does not understand (linear ones), reported once.
    pub warnings: Vec<Diagnostic>,
}

impl Model {
    /// Builds the model of `problem` over `domain` (its AST, its resolved model and
    /// its grounding).
    pub fn new(
        ast_domain: &ast::Domain,
        hir: &DomainHir,
        domain: &ir::Domain,
        problem: &ast::Problem,
    ) -> Model {
        let n = domain.state_vars.len();
        let mut m = Model {
            domain: domain.clone(),
            horizon: domain.horizon,
            params: vec![Vec::new(); n],
            transitions: vec![Vec::new(); n],
            syncs: vec![Vec::new(); n],
            elements: Vec::new(),
            relations: Vec::new(),
            nature: None,
            warnings: Vec::new(),
        };
        for (sv, s) in domain.state_vars.iter().enumerate() {
            m.params[sv] = s
                .values
                .iter()
                .map(|v| v.params.iter().map(|p| par_range(hir, p)).collect())
                .collect();
            m.transitions[sv] = vec![Vec::new(); s.values.len()];
            m.syncs[sv] = vec![Vec::new(); s.values.len()];
        }
        for el in &ast_domain.elements {
            match el {
                ast::DomainElement::CompType(ct) => m.add_transitions(ct),
                ast::DomainElement::Synchronize(s) => m.add_syncs(s),
                _ => {}
            }
        }
        m.add_problem(problem, hir);
        m
    }

    fn svs_of_type(&self, ty: &str) -> Vec<SvId> {
        (0..self.domain.state_vars.len())
            .filter(|&i| self.domain.state_vars[i].type_name == ty)
            .collect()
    }

    fn add_transitions(&mut self, ct: &ast::CompType) {
        let Some(trans) = &ct.transitions else { return };
        for sv in self.svs_of_type(&ct.name.text) {
            let s = self.domain.state_vars[sv].clone();
            for t in trans {
                let Some(from) = s.find_value(&t.value.name.text) else { continue };
                let mut succs = Vec::new();
                let mut cons = Vec::new();
                for e in t.meets.iter().flatten() {
                    match e {
                        ast::TransElem::Successor(d) => succs.push(d),
                        ast::TransElem::Constraint(c) => cons.push(c),
                    }
                }
                for d in succs {
                    let Some(to) = s.find_value(&d.name.text) else { continue };
                    let mut b = ScopeBuilder::default();
                    b.token(&t.value, &self.params[sv][from], &mut self.warnings);
                    b.token(d, &self.params[sv][to], &mut self.warnings);
                    for c in &cons {
                        b.constraint(c, &mut self.warnings);
                    }
                    self.transitions[sv][from].push(Transition { to, scope: b.scope });
                }
            }
        }
    }

    fn add_syncs(&mut self, s: &ast::Synchronize) {
        let Some(sv) = self.domain.find_sv(&format!("{}.{}", s.component.text, s.timeline.text))
        else {
            return;
        };
        for rule in &s.rules {
            let Some(value) = self.domain.state_vars[sv].find_value(&rule.trigger.name.text) else {
                continue;
            };
            let Some(sync) = self.domain.syncs.iter().find(|x| x.sv == sv && x.value == value)
            else {
                continue;
            };
            let Some(body) = sync.bodies.get(self.syncs[sv][value].len()) else { continue };
            let mut b = ScopeBuilder::default();
            b.token(&rule.trigger, &self.params[sv][value], &mut self.warnings);
            // the targets of the IR body: those on state variables (a resource that
            // cannot bind is grounded away, `sema::unbound_resources`)
            let decls = rule.body.iter().filter_map(|st| match st {
                Statement::Token(t)
                    if self
                        .domain
                        .find_sv(&format!("{}.{}", t.component.text, t.timeline.text))
                        .is_some() =>
                {
                    Some(t)
                }
                _ => None,
            });
            for (decl, target) in decls.zip(&body.targets) {
                let ranges = self.params[target.sv][target.value].clone();
                b.token(&decl.value, &ranges, &mut self.warnings);
            }
            // then the uses of resources, numbered after the targets (`ir::resource`)
            let uses =
                rule.body.iter().filter_map(|st| match st {
                    Statement::Token(t)
                        if self.domain.resources.iter().any(|r| {
                            r.named(&format!("{}.{}", t.component.text, t.timeline.text))
                        }) =>
                    {
                        Some(t)
                    }
                    _ => None,
                });
            let amount = ParRange { lo: 0, hi: i64::MAX / 4, symbols: None };
            for decl in uses.take(body.uses.len()) {
                b.token(&decl.value, std::slice::from_ref(&amount), &mut self.warnings);
            }
            for st in &rule.body {
                if let Statement::Constraint(c) = st {
                    b.constraint(c, &mut self.warnings);
                }
            }
            self.syncs[sv][value].push(SyncBody { body: body.clone(), scope: b.scope });
        }
    }

    fn add_problem(&mut self, problem: &ast::Problem, hir: &DomainHir) {
        let mut ids: HashMap<String, usize> = HashMap::new();
        let bound = self.problem_bindings(problem);
        for st in &problem.statements {
            let Statement::Token(t) = st else { continue };
            let name = format!("{}.{}", t.component.text, t.timeline.text);
            let Some(sv) = self.domain.find_sv(&name) else {
                if hir.find_timeline(&t.component.text, &t.timeline.text).is_some() {
                    self.warnings.push(
                        Diagnostic::error(
                            "E0228",
                            format!("`{}` is a use of the resource {name}, which is not planned", t.id.text),
                        )
                        .at(t.span, "a fact or goal on a resource")
                        .note(if self.domain.resources.iter().any(|r| r.named(&name)) {
                            "the planner schedules the uses of resources that synchronizations make, not a problem's own"
                        } else {
                            "the grounding dropped the resource because no synchronization can overload it (W0205); a problem's own requirements could, and the planner has no resource profile"
                        }),
                    );
                }
                continue;
            };
            let Some(value) = self.domain.state_vars[sv].find_value(&t.value.name.text) else {
                continue;
            };
            let ranges = &self.params[sv][value];
            let args = t
                .value
                .args
                .iter()
                .zip(ranges)
                .map(|(a, r)| match a {
                    ParValue::Var { binding: Some(l), .. } | ParValue::Literal(l) => literal(l, r),
                    ParValue::Var { var, binding: None, .. } => {
                        bound.get(&var.text).and_then(|f| factor_value(f, r))
                    }
                })
                .collect();
            let [start, end, duration] = match &t.at {
                Some(at) => [0, 1, 2].map(|i| interval(&at[i])),
                None => [Interval::ANY_NONNEG; 3],
            };
            let goal = t.flags.iter().any(|f| f.text == "goal");
            let mandatory = t.flags.iter().any(|f| f.text == "!");
            ids.insert(t.id.text.clone(), self.elements.len());
            self.elements.push(Element {
                id: t.id.text.clone(),
                goal,
                mandatory,
                sv,
                value,
                args,
                start,
                end,
                duration,
                span: t.span,
            });
        }
        for st in &problem.statements {
            let Statement::Relation(r) = st else { continue };
            let Some(def) = hir.library.get(&r.name.text) else { continue };
            let from = r.from.as_ref().and_then(|f| ids.get(&f.text)).copied();
            let to = r.to.as_ref().and_then(|f| ids.get(&f.text)).copied();
            let Some(from) = from else { continue };
            let bounds: Vec<Interval> = r.bounds.iter().map(interval).collect();
            let Ok(constraints) = hir.library.expand(def, from, to, &bounds) else { continue };
            self.relations.push(ir::Relation {
                name: def.name.clone(),
                reference: from,
                target: to,
                bounds: if bounds.is_empty() { def.defaults.clone() } else { bounds },
                constraints,
                origin: crate::source::Origin::new(r.span, "relation of the problem"),
            });
        }
    }

    /// The problem's own parameter constraints `?x = constant` (or `constant = ?x`),
    /// by variable name: they ground the arguments of its facts and goals (PLATINUm's
    /// problems write `At(?p) ...; ?p = 0;`). Any other constraint of a problem is
    /// reported once with W0901 and ignored.
    fn problem_bindings(&mut self, problem: &ast::Problem) -> HashMap<String, Factor> {
        let mut bound = HashMap::new();
        for st in &problem.statements {
            let Statement::Constraint(c) = st else { continue };
            let single = |e: &ast::Expr| match e.terms.as_slice() {
                [t] if !t.negative => Some(t.factor.clone()),
                _ => None,
            };
            match (c.op, single(&c.lhs), single(&c.rhs)) {
                (
                    CmpOp::Eq,
                    Some(Factor::Var(v)),
                    Some(k @ (Factor::Const(_) | Factor::Sym(_))),
                )
                | (
                    CmpOp::Eq,
                    Some(k @ (Factor::Const(_) | Factor::Sym(_))),
                    Some(Factor::Var(v)),
                ) => {
                    bound.insert(v.text.clone(), k);
                }
                _ => self.warnings.push(
                    Diagnostic::warning(
                        "W0901",
                        "the planner ignores a parameter constraint it cannot represent",
                    )
                    .at(c.span, "a problem's constraints are kept only as `?x = constant`")
                    .note("the plan may not satisfy this constraint; check it with `tgac check`"),
                ),
            }
        }
        bound
    }

    /// Nature decides the ends of the domain's `<u>` values and of those named in
    /// `uncontrollable` (as `--uncontrollable` takes them) on planned timelines.
    pub fn set_nature(&mut self, uncontrollable: &[String]) {
        let opts = crate::ta::lower::Options {
            encoding: crate::ta::lower::Encoding::Paper,
            uncontrollable: uncontrollable.to_vec(),
        };
        let d = &self.domain;
        self.nature = Some(
            (0..d.state_vars.len())
                .map(|sv| {
                    (0..d.state_vars[sv].values.len())
                        .map(|v| {
                            !d.state_vars[sv].external
                                && !crate::ta::lower::value_controllable(d, sv, v, &opts)
                        })
                        .collect()
                })
                .collect(),
        );
    }

    /// The value as written in a plan (enumeration symbols by name).
    pub fn show_param(&self, sv: SvId, value: ValueId, i: usize, v: i64) -> String {
        match &self.params[sv][value][i].symbols {
            Some(s) => s.get(v as usize).cloned().unwrap_or_else(|| v.to_string()),
            None => v.to_string(),
        }
    }

    /// The smallest total of minimum durations of the values strictly between `from`
    /// and `to` on a path of transitions (0 when `to` follows `from` directly).
    pub fn gap_lower_bound(&self, sv: SvId, from: ValueId, to: ValueId) -> Option<i64> {
        self.gap_bound(sv, from, to, false)
    }

    /// As [`Model::gap_lower_bound`] when nature takes its longest durations: a value
    /// whose end nature decides counts with its maximum (the bound of the network
    /// that keeps nature's durations at their maximum, [`super::search::Node::extremes`]).
    pub fn gap_lower_bound_at_max(&self, sv: SvId, from: ValueId, to: ValueId) -> Option<i64> {
        self.gap_bound(sv, from, to, true)
    }

    fn gap_bound(&self, sv: SvId, from: ValueId, to: ValueId, at_max: bool) -> Option<i64> {
        let duration = |v: ValueId| {
            let d = self.domain.state_vars[sv].values[v].duration;
            let nature = self.nature.as_ref().is_some_and(|n| n[sv][v]);
            match d.ub {
                Some(u) if at_max && nature => u,
                _ => d.lb,
            }
        };
        let values: Vec<i64> = (0..self.domain.state_vars[sv].values.len()).map(duration).collect();
        let mut dist = vec![i64::MAX; values.len()];
        let mut queue = std::collections::VecDeque::new();
        for t in &self.transitions[sv][from] {
            if t.to == to {
                return Some(0);
            }
            if dist[t.to] > values[t.to] {
                dist[t.to] = values[t.to];
                queue.push_back(t.to);
            }
        }
        let mut best = None::<i64>;
        while let Some(v) = queue.pop_front() {
            for t in &self.transitions[sv][v] {
                if t.to == to {
                    best = Some(best.map_or(dist[v], |b| b.min(dist[v])));
                } else {
                    let d = dist[v] + values[t.to];
                    if d < dist[t.to] {
                        dist[t.to] = d;
                        queue.push_back(t.to);
                    }
                }
            }
        }
        best
    }

    /// Paths of intermediate values from `from` to `to`, shortest first, at most `max`
    /// values long (the empty path when `to` follows `from` directly).
    pub fn paths(
        &self,
        sv: SvId,
        from: ValueId,
        to: Option<ValueId>,
        max: usize,
    ) -> Vec<Vec<ValueId>> {
        let mut out = Vec::new();
        let mut frontier = vec![vec![]];
        for len in 0..=max {
            let mut next = Vec::new();
            for p in &frontier {
                let last = p.last().copied().unwrap_or(from);
                for t in &self.transitions[sv][last] {
                    if Some(t.to) == to {
                        out.push(p.clone());
                    }
                    if len < max {
                        let mut q = p.clone();
                        q.push(t.to);
                        next.push(q);
                    }
                }
            }
            if to.is_none() {
                out.extend(
                    next.iter()
                        .filter(|p| {
                            p.last().is_some_and(|&v| {
                                self.domain.state_vars[sv].values[v].duration.ub.is_none()
                            })
                        })
                        .cloned(),
                );
            }
            frontier = next;
        }
        if out.is_empty()
            && let Some(to) = to
            && let Some(p) = self.shortest_path(sv, from, to)
        {
            // no path of at most `max` values: the shortest one, however long (the fbt
            // assembly chains seven process steps, five of them between two tokens)
            out.push(p);
        }
        out.dedup();
        out
    }

    /// The values strictly between `from` and `to` on a shortest path of transitions
    /// (breadth-first over values; the first one found).
    fn shortest_path(&self, sv: SvId, from: ValueId, to: ValueId) -> Option<Vec<ValueId>> {
        let n = self.domain.state_vars[sv].values.len();
        let mut parent: Vec<Option<ValueId>> = vec![None; n];
        let mut seen = vec![false; n];
        let mut queue = std::collections::VecDeque::from([from]);
        seen[from] = true;
        while let Some(v) = queue.pop_front() {
            for t in &self.transitions[sv][v] {
                if t.to == to {
                    let mut path = Vec::new();
                    let mut at = v;
                    while at != from {
                        path.push(at);
                        at = parent[at].expect("reached from `from`");
                    }
                    path.reverse();
                    return Some(path);
                }
                if !seen[t.to] {
                    seen[t.to] = true;
                    parent[t.to] = Some(v);
                    queue.push_back(t.to);
                }
            }
        }
        None
    }

    /// Paths of values `p1 .. pk` such that `pk → to` is a transition, shortest first.
    pub fn predecessor_paths(&self, sv: SvId, to: ValueId, max: usize) -> Vec<Vec<ValueId>> {
        let n = self.domain.state_vars[sv].values.len();
        let mut out = Vec::new();
        let mut frontier: Vec<Vec<ValueId>> = vec![vec![to]];
        for _ in 0..max {
            let mut next = Vec::new();
            for p in &frontier {
                for v in 0..n {
                    if self.transitions[sv][v].iter().any(|t| t.to == p[0]) {
                        let mut q = vec![v];
                        q.extend_from_slice(p);
                        next.push(q);
                    }
                }
            }
            for p in &next {
                out.push(p[..p.len() - 1].to_vec());
            }
            frontier = next;
        }
        out
    }
}

fn par_range(hir: &DomainHir, name: &str) -> ParRange {
    match hir.find_par_type(name).map(|p| &hir.par_types[p].kind) {
        Some(ParKind::Numeric { lo, hi }) => ParRange { lo: *lo, hi: *hi, symbols: None },
        Some(ParKind::Enumeration(s)) => {
            ParRange { lo: 0, hi: s.len() as i64 - 1, symbols: Some(s.clone()) }
        }
        None => ParRange { lo: i64::MIN / 4, hi: i64::MAX / 4, symbols: None },
    }
}

fn literal(l: &Literal, r: &ParRange) -> Option<i64> {
    match l {
        Literal::Num(n) => num(n),
        Literal::Sym(s) => r.symbols.as_ref()?.iter().position(|x| *x == s.text).map(|i| i as i64),
    }
}

/// The value of a constant of a problem constraint for an argument of range `r`.
fn factor_value(f: &Factor, r: &ParRange) -> Option<i64> {
    match f {
        Factor::Const(n) => num(n),
        Factor::Sym(s) => r.symbols.as_ref()?.iter().position(|x| *x == s.text).map(|i| i as i64),
        _ => None,
    }
}

fn num(n: &ast::Num) -> Option<i64> {
    match n.kind {
        NumKind::Int(v) => Some(v),
        _ => None,
    }
}

fn interval(b: &ast::Bound) -> Interval {
    let lb = match b.lb.kind {
        NumKind::Int(v) => v.max(0),
        _ => 0,
    };
    Interval::new(lb, num(&b.ub))
}

/// Builds a [`Scope`] from token arguments and constraints, variables by name.
#[derive(Default)]
struct ScopeBuilder {
    names: HashMap<String, usize>,
    symbols: HashMap<String, i64>,
    scope: Scope,
}

impl ScopeBuilder {
    fn var(&mut self, name: &str) -> usize {
        if let Some(v) = self.names.get(name) {
            return *v;
        }
        let v = self.fresh();
        self.names.insert(name.to_string(), v);
        v
    }

    fn token(&mut self, d: &ast::Decision, ranges: &[ParRange], _w: &mut Vec<Diagnostic>) {
        let mut vars = Vec::new();
        for (i, a) in d.args.iter().enumerate() {
            let range = ranges.get(i);
            if let Some(syms) = range.and_then(|r| r.symbols.as_ref()) {
                for (k, s) in syms.iter().enumerate() {
                    self.symbols.insert(s.clone(), k as i64);
                }
            }
            let v = match a {
                ParValue::Var { var, binding, .. } => {
                    let v = self.var(&var.text);
                    if let Some(c) =
                        binding.as_ref().and_then(|l| range.and_then(|r| literal(l, r)))
                    {
                        self.push(PTerm::Var(v), CmpOp::Eq, PTerm::Const(c));
                    }
                    v
                }
                ParValue::Literal(l) => {
                    let v = self.fresh();
                    if let Some(c) = range.and_then(|r| literal(l, r)) {
                        self.push(PTerm::Var(v), CmpOp::Eq, PTerm::Const(c));
                    }
                    v
                }
            };
            vars.push(v);
        }
        self.scope.args.push(vars);
    }

    fn fresh(&mut self) -> usize {
        self.scope.vars += 1;
        self.scope.vars - 1
    }

    fn push(&mut self, lhs: PTerm, op: CmpOp, rhs: PTerm) {
        self.scope.constraints.push(PCons { lhs, op, rhs });
    }

    fn term(&mut self, e: &ast::Expr) -> Option<PTerm> {
        let [t] = e.terms.as_slice() else { return None };
        match (&t.factor, t.negative) {
            (Factor::Var(v), false) | (Factor::Scaled(1, v), false) => {
                Some(PTerm::Var(self.var(&v.text)))
            }
            (Factor::Const(n), neg) => num(n).map(|v| PTerm::Const(if neg { -v } else { v })),
            (Factor::Sym(s), false) => self.symbols.get(&s.text).map(|v| PTerm::Const(*v)),
            _ => None,
        }
    }

    fn constraint(&mut self, c: &ast::Constraint, warnings: &mut Vec<Diagnostic>) {
        match (self.term(&c.lhs), self.term(&c.rhs)) {
            (Some(l), Some(r)) => self.push(l, c.op, r),
            _ => warnings.push(
                Diagnostic::warning(
                    "W0901",
                    "the planner ignores a parameter constraint it cannot represent",
                )
                .at(c.span, "only `?x op ?y` and `?x op constant` are kept")
                .note("the plan may not satisfy this constraint; check it with `tgac check`"),
            ),
        }
    }
}
