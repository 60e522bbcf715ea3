//! Elaboration of a parsed UPPAAL model into a tgac [`Network`]: templates are
//! instantiated (explicitly or over their bounded parameter types), arrays are
//! expanded into one variable, clock or channel per element, selects into one edge
//! per value, and functions are run at load time by a symbolic interpreter whose
//! results are expressions over the state before the edge (so a function becomes a
//! list of updates; a condition that depends on the state becomes `c ? a : b`).

use super::ast::{self, BinOp as A, Decl, Dim, Expr as E, Func, Init, Sp, Stmt, UnOp};
use super::model::{self, Model, Template, Trans};
use crate::diagnostic::Diagnostic;
use crate::source::{FileId, Origin, Span};
use crate::ta::{self, BinOp, ClockAtom, Expr, Network, Rel, VarKind};
use std::collections::HashMap;
use std::rc::Rc;

/// The edges a transition's selects may expand into (one per combination of values).
const MAX_SELECT_EDGES: u128 = 100_000;

type R<T> = Result<T, Diagnostic>;

/// What a name stands for. Arrays are trees of places.
#[derive(Clone, Debug)]
pub enum Place {
    Var(ta::VarId),
    Local(usize),
    Clock(ta::ClockId),
    Chan(ta::ChanId),
    Const(i64),
    Arr(Vec<Place>),
    /// An element picked by an index known only in the state.
    Dyn(Expr, Vec<Place>),
}

#[derive(Clone, Debug)]
enum Sym {
    Place(Place),
    Type(i64, i64),
    Func(Rc<Func>, Rc<Frame>),
}

#[derive(Debug, Default)]
struct Frame {
    map: HashMap<String, Sym>,
    parent: Option<Rc<Frame>>,
}

impl Frame {
    fn get(&self, n: &str) -> Option<&Sym> {
        self.map.get(n).or_else(|| self.parent.as_ref().and_then(|p| p.get(n)))
    }
}

/// A frame being filled by declarations, over a finished parent.
struct Scope {
    map: HashMap<String, Sym>,
    parent: Option<Rc<Frame>>,
}

impl Scope {
    fn get(&self, n: &str) -> Option<&Sym> {
        self.map.get(n).or_else(|| self.parent.as_ref().and_then(|p| p.get(n)))
    }

    fn freeze(&self) -> Rc<Frame> {
        Rc::new(Frame { map: self.map.clone(), parent: self.parent.clone() })
    }
}

/// The result of elaboration: the network (its queries are the model's control
/// objectives) and, per query, how to play it.
pub struct Elaborated {
    pub net: Network,
    pub queries: Vec<LoadedQuery>,
    pub warnings: Vec<Diagnostic>,
}

/// A query of the model as tgac plays it.
#[derive(Clone, Debug)]
pub struct LoadedQuery {
    pub query: ta::Query,
    /// `None` for `control:` queries; for plain `E<>`/`E[]` every edge is played by
    /// the controller (`Some(true)`), for plain `A<>`/`A[]` by nature (`Some(false)`).
    pub plain: Option<bool>,
    pub line: usize,
    pub text: String,
    pub name: Option<String>,
    /// `control_t*(u, g):` — a time-optimal query (its `query` a reachability one).
    pub time: Option<TimeQuery>,
}

/// A time-optimal query `control_t*(u, g):`: solved for the least worst-case time
/// to the goal (`solver::optimal`); with `u`, satisfied only within `u`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TimeQuery {
    pub bound: Option<i64>,
}

pub struct Elab {
    file: FileId,
    pub net: Network,
    warnings: std::cell::RefCell<Vec<Diagnostic>>,
    /// `Process.name` of every process-local variable, clock and constant (for queries).
    qualified: HashMap<String, Place>,
}

pub const INT_MIN: i64 = -32768;
pub const INT_MAX: i64 = 32767;
const MAX_STEPS: usize = 100_000;
const MAX_DEPTH: usize = 64;

pub fn elaborate(file: FileId, name: &str, m: &Model) -> R<Elaborated> {
    let mut el = Elab {
        file,
        net: Network { name: name.to_string(), ..Network::default() },
        warnings: Default::default(),
        qualified: HashMap::new(),
    };
    let mut globals = Scope { map: HashMap::new(), parent: None };
    for d in &m.globals {
        el.declare(d, &mut globals, "")?;
    }
    let global = globals.freeze();
    for inst in el.instances(m, &global)? {
        el.instantiate(&inst, &global)?;
    }
    if el.net.automata.is_empty() {
        return Err(Diagnostic::error("E0817", "the model instantiates no process")
            .at(el.span((0, 0)), "no `system` line names a template")
            .help("end the system declarations with `system P, Q;`"));
    }
    let mut queries = Vec::new();
    for q in &m.queries {
        // Diagnostics of a query point into its own file.
        el.file = q.file;
        let lq = el.query(q, &global)?;
        el.net.queries.push(lq.query.clone());
        queries.push(lq);
    }
    Ok(Elaborated { net: el.net, queries, warnings: el.warnings.into_inner() })
}

/// A process to create: its name, template and arguments (values or places).
struct Instance<'m> {
    name: String,
    template: &'m Template,
    args: Vec<Sym>,
    span: Sp,
}

impl Elab {
    fn span(&self, sp: Sp) -> Span {
        Span::new(self.file, sp.0, sp.1)
    }

    fn err(&self, code: &str, sp: Sp, msg: impl Into<String>, label: &str) -> Diagnostic {
        Diagnostic::error(code, msg).at(self.span(sp), label.to_string())
    }

    fn origin(&self, sp: Sp, what: String) -> Origin {
        Origin { span: Some(self.span(sp)), what }
    }

    // ---- declarations ----

    fn declare(&mut self, d: &Decl, scope: &mut Scope, prefix: &str) -> R<()> {
        match d {
            Decl::Typedef { ty, name, span } => {
                let (lo, hi) = self.range_of(ty, scope)?.ok_or_else(|| {
                    self.err(
                        "E0806",
                        *span,
                        "a typedef of a type other than a bounded integer is outside the subset",
                        "typedef",
                    )
                })?;
                scope.map.insert(name.clone(), Sym::Type(lo, hi));
            }
            Decl::Func(f) => {
                let frame = scope.freeze();
                scope.map.insert(f.name.clone(), Sym::Func(Rc::new(f.clone()), frame));
            }
            Decl::Var { ty, vars } => {
                for v in vars {
                    let p = self.declare_var(ty, v, scope, prefix)?;
                    if !prefix.is_empty() {
                        self.qualified.insert(format!("{prefix}.{}", v.name), p.clone());
                    }
                    scope.map.insert(v.name.clone(), Sym::Place(p));
                }
            }
            Decl::Instance { span, .. } | Decl::System { span, .. } => {
                return Err(self.err(
                    "E0817",
                    *span,
                    "instantiations and `system` belong in the system declarations",
                    "here",
                ));
            }
        }
        Ok(())
    }

    /// The range of a bounded integer type (or of `bool`), `None` for other types.
    fn range_of(&self, ty: &ast::Type, scope: &Scope) -> R<Option<(i64, i64)>> {
        Ok(match &ty.base {
            ast::Base::Int(Some((lo, hi))) => {
                let lo = self.const_int(lo, scope)?;
                let hi = self.const_int(hi, scope)?;
                if lo > hi {
                    return Err(self.err(
                        "E0811",
                        ty.span,
                        format!("empty range [{lo},{hi}]"),
                        "empty range",
                    ));
                }
                Some((lo, hi))
            }
            ast::Base::Int(None) => Some((INT_MIN, INT_MAX)),
            ast::Base::Bool => Some((0, 1)),
            ast::Base::Named(n) => match scope.get(n) {
                Some(Sym::Type(lo, hi)) => Some((*lo, *hi)),
                _ => {
                    return Err(self.err(
                        "E0810",
                        ty.span,
                        format!("unknown type `{n}`"),
                        "no such type",
                    ));
                }
            },
            _ => None,
        })
    }

    fn sizes(&self, dims: &[Dim], scope: &Scope) -> R<Vec<usize>> {
        dims.iter()
            .map(|d| {
                let (n, sp) = match d {
                    Dim::Size(E::Name(n, sp)) if matches!(scope.get(n), Some(Sym::Type(..))) => {
                        let Some(Sym::Type(lo, hi)) = scope.get(n) else { unreachable!() };
                        (hi - lo + 1, *sp)
                    }
                    Dim::Size(e) => (self.const_int(e, scope)?, e.span()),
                    Dim::Type(t) => {
                        let (lo, hi) = self.range_of(t, scope)?.unwrap_or((0, -1));
                        (hi - lo + 1, t.span)
                    }
                };
                if !(1..=100_000).contains(&n) {
                    return Err(self.err(
                        "E0811",
                        sp,
                        format!("array size {n} is not in 1..100000"),
                        "size",
                    ));
                }
                Ok(n as usize)
            })
            .collect()
    }

    fn declare_var(
        &mut self,
        ty: &ast::Type,
        v: &ast::Declarator,
        scope: &Scope,
        prefix: &str,
    ) -> R<Place> {
        let sizes = self.sizes(&v.dims, scope)?;
        let full = if prefix.is_empty() { v.name.clone() } else { format!("{prefix}.{}", v.name) };
        let origin = self.origin(v.span, format!("`{full}`"));
        match &ty.base {
            ast::Base::Clock => {
                if v.init.is_some() {
                    return Err(self.err(
                        "E0811",
                        v.span,
                        "a clock cannot have an initialiser",
                        "initialiser",
                    ));
                }
                Ok(self.tree(&sizes, &full, &mut |el, n| {
                    Place::Clock(el.net.add_clock(n, origin.clone()))
                }))
            }
            ast::Base::Chan { urgent, broadcast } => {
                let b = *broadcast;
                Ok(self.tree(&sizes, &full, &mut |el, n| {
                    let c = el.net.add_channel(n, b, origin.clone());
                    el.net.channels[c].urgent = *urgent;
                    Place::Chan(c)
                }))
            }
            ast::Base::Void => {
                Err(self.err("E0811", ty.span, "a variable cannot be `void`", "void"))
            }
            _ => {
                let (lo, hi) = self.range_of(ty, scope)?.expect("integer type");
                let kind = if ty.base == ast::Base::Bool {
                    VarKind::Bool
                } else {
                    VarKind::Int { min: lo, max: hi }
                };
                let inits = self.inits(v, &sizes, scope)?;
                if ty.is_const {
                    if v.init.is_none() {
                        return Err(self.err(
                            "E0811",
                            v.span,
                            "a constant needs a value",
                            "no value",
                        ));
                    }
                    if prefix.is_empty() && sizes.is_empty() {
                        self.net
                            .constants
                            .push(ta::Constant { name: full.clone(), value: inits[0] });
                    }
                    let mut it = inits.into_iter();
                    return Ok(
                        self.tree(&sizes, &full, &mut |_, _| Place::Const(it.next().unwrap_or(0)))
                    );
                }
                if let Some(bad) = inits.iter().find(|&&x| x < lo || x > hi) {
                    return Err(self.err(
                        "E0811",
                        v.span,
                        format!("initial value {bad} is outside [{lo},{hi}]"),
                        "out of range",
                    ));
                }
                let mut it = inits.into_iter();
                Ok(self.tree(&sizes, &full, &mut |el, n| {
                    Place::Var(el.net.add_var(n, kind, it.next().unwrap_or(0), origin.clone()))
                }))
            }
        }
    }

    /// Builds an array tree (or a leaf) with element names `a[0][1]`.
    fn tree(
        &mut self,
        sizes: &[usize],
        name: &str,
        leaf: &mut dyn FnMut(&mut Elab, String) -> Place,
    ) -> Place {
        match sizes.split_first() {
            None => leaf(self, name.to_string()),
            Some((&n, rest)) => {
                Place::Arr((0..n).map(|i| self.tree(rest, &format!("{name}[{i}]"), leaf)).collect())
            }
        }
    }

    /// The initial values of a declarator, flattened (0 where none is given).
    fn inits(&self, v: &ast::Declarator, sizes: &[usize], scope: &Scope) -> R<Vec<i64>> {
        let total: usize = sizes.iter().product();
        let mut out = Vec::new();
        match &v.init {
            None => out.resize(total, 0),
            Some(i) => self.flatten(i, scope, &mut out)?,
        }
        if out.len() != total {
            return Err(self.err(
                "E0811",
                v.span,
                format!("the initialiser has {} values for {total} elements", out.len()),
                "initialiser",
            ));
        }
        Ok(out)
    }

    fn flatten(&self, i: &Init, scope: &Scope, out: &mut Vec<i64>) -> R<()> {
        match i {
            Init::Expr(e) => out.push(self.const_int(e, scope)?),
            Init::List(items, _) => {
                for it in items {
                    self.flatten(it, scope, out)?;
                }
            }
        }
        Ok(())
    }

    /// A constant integer expression (constants, typedef'd ranges not allowed).
    fn const_int(&self, e: &E, scope: &Scope) -> R<i64> {
        let mut x = Exec::new(self, FrameRef::Scope(scope));
        let v = x.rv(e)?;
        match fold(v) {
            Expr::Int(k) => Ok(k),
            Expr::Bool(b) => Ok(b as i64),
            _ => {
                Err(self.err("E0811", e.span(), "expected a constant expression", "not a constant"))
            }
        }
    }

    // ---- processes ----

    fn instances<'m>(&self, m: &'m Model, global: &Rc<Frame>) -> R<Vec<Instance<'m>>> {
        let scope = Scope { map: HashMap::new(), parent: Some(global.clone()) };
        let find = |name: &str, sp: Sp| {
            m.templates.iter().find(|t| t.name == name).ok_or_else(|| {
                self.err("E0817", sp, format!("`{name}` is not a template"), "no such template")
            })
        };
        let mut declared: HashMap<&str, (&Template, &[E], Sp)> = HashMap::new();
        let mut out = Vec::new();
        for d in &m.system {
            match d {
                Decl::Instance { name, template, args, span } => {
                    declared.insert(name, (find(template, *span)?, args, *span));
                }
                Decl::System { names, .. } => {
                    for (n, sp) in names {
                        if let Some(&(t, args, isp)) = declared.get(n.as_str()) {
                            let args = self.args(t, args, &scope, isp)?;
                            out.push(Instance { name: n.clone(), template: t, args, span: isp });
                        } else {
                            out.extend(self.auto_instances(find(n, *sp)?, &scope, *sp)?);
                        }
                    }
                }
                _ => {}
            }
        }
        Ok(out)
    }

    fn args(&self, t: &Template, args: &[E], scope: &Scope, sp: Sp) -> R<Vec<Sym>> {
        if args.len() != t.params.len() {
            return Err(self.err(
                "E0816",
                sp,
                format!(
                    "template `{}` takes {} arguments, {} given",
                    t.name,
                    t.params.len(),
                    args.len()
                ),
                "here",
            ));
        }
        let mut out = Vec::new();
        for (p, a) in t.params.iter().zip(args) {
            let mut x = Exec::new(self, FrameRef::Scope(scope));
            out.push(
                if p.by_ref || matches!(p.ty.base, ast::Base::Clock | ast::Base::Chan { .. }) {
                    Sym::Place(x.place(a)?)
                } else {
                    Sym::Place(Place::Const(self.const_int(a, scope)?))
                },
            );
        }
        Ok(out)
    }

    /// A template named in `system` without instantiation: one process per value of
    /// its (bounded, by-value) parameters, named `T(1,2)`.
    fn auto_instances<'m>(&self, t: &'m Template, scope: &Scope, sp: Sp) -> R<Vec<Instance<'m>>> {
        let mut combos: Vec<Vec<i64>> = vec![Vec::new()];
        for p in &t.params {
            let range = if p.by_ref { None } else { self.range_of(&p.ty, scope)? };
            let Some((lo, hi)) = range.filter(|(lo, hi)| hi - lo < 10_000) else {
                return Err(self.err(
                    "E0817",
                    p.span,
                    format!("template `{}` is named in `system` but its parameter `{}` is not a bounded value", t.name, p.name),
                    "cannot be auto-instantiated",
                )
                .also(self.span(sp), "named here"));
            };
            combos = combos
                .iter()
                .flat_map(|c| (lo..=hi).map(move |v| [c.as_slice(), &[v]].concat()))
                .collect();
        }
        Ok(combos
            .into_iter()
            .map(|c| {
                let name = if t.params.is_empty() {
                    t.name.clone()
                } else {
                    let vs: Vec<String> = c.iter().map(|v| v.to_string()).collect();
                    format!("{}({})", t.name, vs.join(","))
                };
                Instance {
                    name,
                    template: t,
                    args: c.into_iter().map(|v| Sym::Place(Place::Const(v))).collect(),
                    span: sp,
                }
            })
            .collect())
    }

    fn instantiate(&mut self, inst: &Instance, global: &Rc<Frame>) -> R<()> {
        let t = inst.template;
        let mut scope = Scope { map: HashMap::new(), parent: Some(global.clone()) };
        for (p, a) in t.params.iter().zip(&inst.args) {
            let range = if p.by_ref { None } else { self.range_of(&p.ty, &scope)? };
            if let (Sym::Place(Place::Const(v)), Some((lo, hi))) = (a, range)
                && (*v < lo || *v > hi)
            {
                return Err(self.err(
                    "E0816",
                    inst.span,
                    format!("argument {v} of `{}` is outside [{lo},{hi}]", p.name),
                    "argument",
                ));
            }
            scope.map.insert(p.name.clone(), a.clone());
        }
        for d in &t.decls {
            self.declare(d, &mut scope, &inst.name)?;
        }
        let frame = scope.freeze();
        let mut aut = ta::Automaton::new(
            inst.name.clone(),
            self.origin(t.span, format!("process {}", inst.name)),
        );
        for l in &t.locations {
            let inv = match &l.invariant {
                Some(e) => self.invariant(e, &frame)?,
                None => Vec::new(),
            };
            let id = aut.add_location(
                l.name.clone(),
                inv,
                self.origin(l.span, format!("{}.{}", inst.name, l.name)),
            );
            aut.locations[id].kind = match l.kind {
                model::LocKind::Normal => ta::LocKind::Normal,
                model::LocKind::Urgent => ta::LocKind::Urgent,
                model::LocKind::Committed => ta::LocKind::Committed,
            };
        }
        aut.initial = t.init;
        for tr in &t.edges {
            let what = format!(
                "{}.{} -> {}.{}",
                inst.name, t.locations[tr.source].name, inst.name, t.locations[tr.target].name
            );
            for e in self.edges(tr, &frame, &what)? {
                aut.edges.push(e);
            }
        }
        self.net.automata.push(aut);
        Ok(())
    }

    fn invariant(&self, e: &E, frame: &Rc<Frame>) -> R<Vec<ta::UpperBound>> {
        let mut out = Vec::new();
        for c in conjuncts(e) {
            let mut x = Exec::new(self, FrameRef::Frame(frame.clone()));
            match x.clock_atom(c)? {
                Some(a) if a.rel == Rel::Le => {
                    out.push(ta::UpperBound { clock: a.clock, minus: a.minus, bound: a.constant })
                }
                Some(_) => {
                    return Err(self.err(
                        "E0813",
                        c.span(),
                        "an invariant must be a conjunction of non-strict upper bounds `x <= c` or `x - y <= c`",
                        "not an upper bound",
                    ));
                }
                None => {
                    if fold(x.rv(c)?) != Expr::Bool(true) && fold(x.rv(c)?) != Expr::Int(1) {
                        return Err(self.err(
                            "E0813",
                            c.span(),
                            "an invariant over data is outside the subset",
                            "data invariant",
                        ));
                    }
                }
            }
        }
        Ok(out)
    }

    /// The edges of a transition: one per value of its selects and per channel its
    /// synchronisation may name.
    fn edges(&self, tr: &Trans, frame: &Rc<Frame>, what: &str) -> R<Vec<ta::Edge>> {
        let mut combos: Vec<Vec<(String, i64)>> = vec![Vec::new()];
        let scope = Scope { map: frame.map.clone(), parent: frame.parent.clone() };
        let mut count: u128 = 1;
        for s in &tr.select {
            let Some((lo, hi)) = self.range_of(&s.ty, &scope)? else {
                return Err(self.err(
                    "E0811",
                    s.span,
                    "a select must range over a bounded integer type",
                    "select",
                ));
            };
            count = count
                .saturating_mul(u128::try_from(i128::from(hi) - i128::from(lo) + 1).unwrap_or(0));
            if count > MAX_SELECT_EDGES {
                return Err(self.err(
                    "E0825",
                    s.span,
                    format!(
                        "the selects of this edge range over more than {MAX_SELECT_EDGES} combinations of values"
                    ),
                    "too many values",
                ));
            }
            combos = combos
                .iter()
                .flat_map(|c| {
                    (lo..=hi).map(move |v| [c.as_slice(), &[(s.name.clone(), v)]].concat())
                })
                .collect();
        }
        let mut out = Vec::new();
        for c in combos {
            let mut x = Exec::new(self, FrameRef::Frame(frame.clone()));
            for (n, v) in &c {
                x.bind(n, Place::Const(*v));
            }
            let mut guard = ta::Guard::default();
            if let Some(g) = &tr.guard {
                for part in conjuncts(g) {
                    match x.clock_atom(part)? {
                        Some(a) => guard.clocks.push(a),
                        None => {
                            let d = fold(x.rv(part)?);
                            if !matches!(d, Expr::Bool(true) | Expr::Int(1)) {
                                guard.and_data(d);
                            }
                        }
                    }
                }
            }
            let syncs = match &tr.sync {
                None => vec![(None, None)],
                Some((ch, send)) => {
                    x.channels(ch)?.into_iter().map(|(g, c)| (g, Some((c, *send)))).collect()
                }
            };
            for e in &tr.assign {
                x.rv(e)?;
            }
            let (updates, resets) = x.finish(tr.span)?;
            let sel = if c.is_empty() {
                String::new()
            } else {
                format!(
                    " [{}]",
                    c.iter().map(|(n, v)| format!("{n}={v}")).collect::<Vec<_>>().join(", ")
                )
            };
            for (g, s) in syncs {
                let mut edge = ta::Edge::new(
                    tr.source,
                    tr.target,
                    tr.controllable,
                    self.origin(tr.span, format!("{what}{sel}")),
                );
                edge.guard = guard.clone();
                if let Some(g) = g {
                    edge.guard.and_data(g);
                }
                if let Some(d) = edge.guard.data.take() {
                    let d = fold(d);
                    if matches!(d, Expr::Bool(false) | Expr::Int(0)) {
                        continue;
                    }
                    edge.guard.data = Some(d);
                }
                if s.is_some_and(|(c, _)| self.net.channels[c].urgent)
                    && !edge.guard.clocks.is_empty()
                {
                    let sp = tr.guard.as_ref().map_or(tr.span, |g| g.span());
                    return Err(self.err(
                        "E0812",
                        sp,
                        "an edge on an urgent channel cannot have a clock guard (as in UPPAAL)",
                        "clock guard",
                    ));
                }
                edge.sync = s.map(|(channel, send)| ta::SyncLabel {
                    channel,
                    dir: if send { ta::SyncDir::Send } else { ta::SyncDir::Receive },
                });
                edge.updates = updates.clone();
                edge.resets = resets.clone();
                out.push(edge);
            }
        }
        Ok(out)
    }

    // ---- queries ----

    fn query(&self, q: &model::QueryText, global: &Rc<Frame>) -> R<LoadedQuery> {
        use ast::QueryKind as K;
        let p = |e: &E| self.prop(e, global, &mut Vec::new());
        let (query, _) = match &q.query.kind {
            K::Eventually(g) => (ta::Query::Reach { goal: p(g)? }, false),
            K::Always(s) => (ta::Query::Safety { safe: p(s)? }, false),
            K::Reachable(g) => (ta::Query::Reach { goal: p(g)? }, true),
            K::Possibly(s) => (ta::Query::Safety { safe: p(s)? }, true),
            K::Until(s, g) => (ta::Query::Until { safe: p(s)?, goal: p(g)? }, false),
            K::WeakUntil(s, g) => (ta::Query::WeakUntil { safe: p(s)?, goal: p(g)? }, false),
        };
        let plain = if q.query.control {
            if matches!(q.query.kind, K::Reachable(_) | K::Possibly(_)) {
                return Err(self.err(
                    "E0819",
                    q.query.span,
                    "a control query takes `A<>`, `A[]`, `A[ U ]` or `A[ W ]`",
                    "E-quantified control query",
                ));
            }
            None
        } else {
            match q.query.kind {
                K::Reachable(_) | K::Possibly(_) => Some(true),
                K::Eventually(_) | K::Always(_) => Some(false),
                _ => {
                    return Err(self.err(
                        "E0819",
                        q.query.span,
                        "`A[ p U q ]` and `A[ p W q ]` need `control:`",
                        "plain until",
                    ));
                }
            }
        };
        let time = match &q.query.time {
            Some(t) => Some(self.time_query(t, &q.query.kind, global)?),
            None => None,
        };
        Ok(LoadedQuery {
            query,
            plain,
            line: q.line,
            text: q.text.clone(),
            name: q.query.name.clone(),
            time,
        })
    }

    /// `control_t*(u, g):` on a reachability goal: `u` a non-negative constant (E0823),
    /// `g` TIGA's search heuristic, which the exact solver does not need (W0802).
    fn time_query(
        &self,
        t: &ast::TimeLimits,
        kind: &ast::QueryKind,
        global: &Rc<Frame>,
    ) -> R<TimeQuery> {
        use ast::QueryKind as K;
        if !matches!(kind, K::Eventually(_) | K::Until(..)) {
            return Err(self.err(
                "E0808",
                t.span,
                "a time-optimal query needs a reachability goal: `control_t*: A<> p` or `control_t*: A[ p U q ]`",
                "time-optimal safety query",
            )
            .help("a safety objective (`A[] p`, `A[ p W q ]`) has no time to minimise; use `control:`"));
        }
        let bound = match &t.bound {
            None => None,
            Some(u) => {
                let scope = Scope { map: HashMap::new(), parent: Some(global.clone()) };
                let not_constant = |_| {
                    self.err(
                        "E0823",
                        u.span(),
                        "the time limit `u` of `control_t*(u, g)` must be a constant",
                        "not a constant",
                    )
                    .help("UPPAAL-TIGA evaluates `u` once, at the start: write it over constants")
                };
                let k = self.const_int(u, &scope).map_err(not_constant)?;
                if k < 0 {
                    return Err(self.err(
                        "E0823",
                        u.span(),
                        format!("the time limit `u` of `control_t*(u, g)` is negative ({k})"),
                        "negative time limit",
                    ));
                }
                Some(k)
            }
        };
        if let Some(g) = &t.heuristic {
            self.warnings.borrow_mut().push(
                Diagnostic::warning(
                    "W0802",
                    "the heuristic `g` of `control_t*(u, g)` is not used",
                )
                .at(self.span(g.span()), "not used")
                .help("tgac computes the exact least worst-case time without pruning; for a true lower bound `g` the answer is the same"),
            );
        }
        Ok(TimeQuery { bound })
    }

    /// A state formula: locations, clock atoms and data, with `forall`/`exists`.
    fn prop(&self, e: &E, global: &Rc<Frame>, binds: &mut Vec<(String, i64)>) -> R<ta::Prop> {
        use ta::Prop;
        Ok(match e {
            // `&` and `|` between state formulas (booleans) are `&&` and `||`; translators
            // write them in queries.
            E::Binary(A::BitAnd, a, b, _) if self.is_formula(a) && self.is_formula(b) => {
                flat(true, self.prop(a, global, binds)?, self.prop(b, global, binds)?)
            }
            E::Binary(A::BitOr, a, b, _) if self.is_formula(a) && self.is_formula(b) => {
                flat(false, self.prop(a, global, binds)?, self.prop(b, global, binds)?)
            }
            E::Binary(A::And, a, b, _) => {
                flat(true, self.prop(a, global, binds)?, self.prop(b, global, binds)?)
            }
            E::Binary(A::Or, a, b, _) => {
                flat(false, self.prop(a, global, binds)?, self.prop(b, global, binds)?)
            }
            E::Binary(A::Imply, a, b, _) => Prop::Or(vec![
                Prop::Not(Box::new(self.prop(a, global, binds)?)),
                self.prop(b, global, binds)?,
            ]),
            E::Unary(UnOp::Not, a, _) => Prop::Not(Box::new(self.prop(a, global, binds)?)),
            E::Quant(q @ (ast::Quant::Forall | ast::Quant::Exists), n, ty, body, sp) => {
                let scope = Scope { map: HashMap::new(), parent: Some(global.clone()) };
                let (lo, hi) = self.range_of(ty, &scope)?.ok_or_else(|| {
                    self.err("E0811", *sp, "a quantifier ranges over a bounded type", "quantifier")
                })?;
                let mut parts = Vec::new();
                for v in lo..=hi {
                    binds.push((n.clone(), v));
                    parts.push(self.prop(body, global, binds)?);
                    binds.pop();
                }
                if *q == ast::Quant::Forall { Prop::And(parts) } else { Prop::Or(parts) }
            }
            E::Field(p, l, sp) => {
                let proc = self.process_name(p, global, binds)?;
                let a = self.net.find_automaton(&proc);
                match a.and_then(|a| self.net.automata[a].find_location(l).map(|li| (a, li))) {
                    Some((a, li)) => Prop::At(a, li),
                    None if self.qualified.contains_key(&format!("{proc}.{l}")) => {
                        self.data_prop(e, global, binds)?
                    }
                    None => {
                        let msg = match a {
                            None => format!("no process is named `{proc}`"),
                            Some(_) => {
                                format!("process `{proc}` has no location or variable `{l}`")
                            }
                        };
                        return Err(self.err("E0819", *sp, msg, "in this query"));
                    }
                }
            }
            _ => self.data_prop(e, global, binds)?,
        })
    }

    /// True when `e` is syntactically a boolean state formula (a location test, a
    /// comparison, a logical connective or a constant truth value).
    fn is_formula(&self, e: &E) -> bool {
        match e {
            E::Field(..) | E::Bool(..) | E::Quant(ast::Quant::Forall | ast::Quant::Exists, ..) => {
                true
            }
            E::Unary(UnOp::Not, ..) => true,
            E::Binary(op, a, b, _) => match op {
                A::And | A::Or | A::Imply | A::Lt | A::Le | A::Eq | A::Ne | A::Ge | A::Gt => true,
                A::BitAnd | A::BitOr => self.is_formula(a) && self.is_formula(b),
                _ => false,
            },
            _ => false,
        }
    }

    fn data_prop(&self, e: &E, global: &Rc<Frame>, binds: &[(String, i64)]) -> R<ta::Prop> {
        let mut x = Exec::new(self, FrameRef::Frame(global.clone()));
        x.in_query = true;
        for (n, v) in binds {
            x.bind(n, Place::Const(*v));
        }
        if let Some(a) = x.clock_atom(e)? {
            return Ok(ta::Prop::Clock(a));
        }
        Ok(match fold(x.rv(e)?) {
            Expr::Bool(true) => ta::Prop::True,
            Expr::Bool(false) => ta::Prop::False,
            d => ta::Prop::Data(d),
        })
    }

    /// `P` or `T(1,2)` in `P.l`.
    fn process_name(&self, p: &E, global: &Rc<Frame>, binds: &[(String, i64)]) -> R<String> {
        match p {
            E::Name(n, _) => Ok(n.clone()),
            E::Call(t, args, _) => {
                let mut x = Exec::new(self, FrameRef::Frame(global.clone()));
                for (n, v) in binds {
                    x.bind(n, Place::Const(*v));
                }
                let mut vs = Vec::new();
                for a in args {
                    match fold(x.rv(a)?) {
                        Expr::Int(k) => vs.push(k.to_string()),
                        _ => {
                            return Err(self.err(
                                "E0819",
                                a.span(),
                                "a process argument must be a constant",
                                "not a constant",
                            ));
                        }
                    }
                }
                Ok(format!("{t}({})", vs.join(",")))
            }
            _ => Err(self.err("E0819", p.span(), "expected a process name", "not a process")),
        }
    }
}

/// `a && b` (`and`) or `a || b` with the operands of nested ones spliced in.
fn flat(and: bool, a: ta::Prop, b: ta::Prop) -> ta::Prop {
    let mut out = Vec::new();
    for p in [a, b] {
        match p {
            ta::Prop::And(ps) if and => out.extend(ps),
            ta::Prop::Or(ps) if !and => out.extend(ps),
            p => out.push(p),
        }
    }
    if and { ta::Prop::And(out) } else { ta::Prop::Or(out) }
}

/// The top-level conjuncts of a guard or invariant.
fn conjuncts(e: &E) -> Vec<&E> {
    match e {
        E::Binary(A::And, a, b, _) => [conjuncts(a), conjuncts(b)].concat(),
        _ => vec![e],
    }
}

enum FrameRef<'s> {
    Scope(&'s Scope),
    Frame(Rc<Frame>),
}

impl FrameRef<'_> {
    fn get(&self, n: &str) -> Option<Sym> {
        match self {
            FrameRef::Scope(s) => s.get(n).cloned(),
            FrameRef::Frame(f) => f.get(n).cloned(),
        }
    }
}

/// The symbolic interpreter: values are expressions over the state before the
/// edge; `writes` holds the new value of every variable written so far.
struct Exec<'a> {
    el: &'a Elab,
    frames: Vec<FrameRef<'a>>,
    /// Local names (selects, parameters, locals) of the current call, innermost last.
    names: Vec<(String, Place)>,
    base: usize,
    slots: Vec<Expr>,
    writes: Vec<(ta::VarId, Expr)>,
    resets: Vec<(ta::ClockId, i64, Sp)>,
    done: Expr,
    ret: Option<Expr>,
    depth: usize,
    steps: usize,
    in_query: bool,
}

impl<'a> Exec<'a> {
    fn new(el: &'a Elab, frame: FrameRef<'a>) -> Exec<'a> {
        Exec {
            el,
            frames: vec![frame],
            names: Vec::new(),
            base: 0,
            slots: Vec::new(),
            writes: Vec::new(),
            resets: Vec::new(),
            done: Expr::Bool(false),
            ret: None,
            depth: 0,
            steps: 0,
            in_query: false,
        }
    }

    fn bind(&mut self, n: &str, p: Place) {
        self.names.push((n.to_string(), p));
    }

    fn err(&self, code: &str, sp: Sp, msg: impl Into<String>, label: &str) -> Diagnostic {
        self.el.err(code, sp, msg, label)
    }

    fn lookup(&self, n: &str, sp: Sp) -> R<Sym> {
        if let Some((_, p)) = self.names[self.base..].iter().rev().find(|(k, _)| k == n) {
            return Ok(Sym::Place(p.clone()));
        }
        self.frames
            .last()
            .and_then(|f| f.get(n))
            .ok_or_else(|| self.err("E0810", sp, format!("unknown name `{n}`"), "not declared"))
    }

    // ---- places ----

    fn place(&mut self, e: &E) -> R<Place> {
        match e {
            E::Name(n, sp) => match self.lookup(n, *sp)? {
                Sym::Place(p) => Ok(p),
                _ => Err(self.err("E0811", *sp, format!("`{n}` is not a variable"), "not a value")),
            },
            E::Index(a, i, sp) => {
                let base = self.place(a)?;
                let idx = fold(self.rv(i)?);
                self.index(base, idx, *sp)
            }
            E::Field(p, f, sp) if self.in_query => {
                let proc = match &**p {
                    E::Name(n, _) => n.clone(),
                    _ => return Err(self.err("E0819", *sp, "expected `Process.name`", "here")),
                };
                self.el.qualified.get(&format!("{proc}.{f}")).cloned().ok_or_else(|| {
                    self.err(
                        "E0819",
                        *sp,
                        format!("`{proc}.{f}` is not a variable of a process"),
                        "unknown",
                    )
                })
            }
            _ => Err(self.err("E0811", e.span(), "expected a variable", "not assignable")),
        }
    }

    fn index(&mut self, base: Place, idx: Expr, sp: Sp) -> R<Place> {
        let elems = match base {
            Place::Arr(es) => es,
            Place::Dyn(i0, es) => {
                let es: R<Vec<Place>> =
                    es.into_iter().map(|p| self.index(p, idx.clone(), sp)).collect();
                return Ok(Place::Dyn(i0, es?));
            }
            _ => {
                return Err(self.err(
                    "E0811",
                    sp,
                    "indexing something that is not an array",
                    "not an array",
                ));
            }
        };
        match idx {
            Expr::Int(k) => {
                usize::try_from(k).ok().and_then(|k| elems.get(k).cloned()).ok_or_else(|| {
                    self.err(
                        "E0815",
                        sp,
                        format!("index {k} is outside the array (size {})", elems.len()),
                        "out of bounds",
                    )
                })
            }
            Expr::Bool(_) => {
                Err(self.err("E0811", sp, "an array index must be an integer", "boolean index"))
            }
            idx => {
                self.check_dyn_index(&idx, elems.len(), sp);
                Ok(Place::Dyn(idx, elems))
            }
        }
    }

    /// Warns (W0801) when an index variable's range is wider than the array.
    fn check_dyn_index(&self, idx: &Expr, len: usize, sp: Sp) {
        let mut range = (i64::MIN, i64::MAX);
        if let Expr::Var(v) = idx {
            range = match self.el.net.vars[*v].kind {
                VarKind::Int { min, max } => (min, max),
                VarKind::Bool => (0, 1),
            };
        }
        if range.0 >= 0 && range.1 < len as i64 {
            return;
        }
        let d = Diagnostic::warning(
            "W0801",
            format!("this index may leave the array (size {len}) in some state"),
        )
        .at(self.el.span(sp), "index not known to be in bounds")
        .note(format!(
            "out of range, a read gives element {} and a write changes nothing (UPPAAL stops with an error)",
            len - 1
        ))
        .help("give the index a type within the array's bounds (e.g. `int[0,N-1]` or a typedef)");
        self.el.warnings.borrow_mut().push(d);
    }

    fn read(&self, p: &Place, sp: Sp) -> R<Expr> {
        Ok(match p {
            Place::Var(v) => self
                .writes
                .iter()
                .rev()
                .find(|(w, _)| w == v)
                .map_or(Expr::Var(*v), |(_, e)| e.clone()),
            Place::Local(s) => self.slots[*s].clone(),
            Place::Const(k) => Expr::Int(*k),
            Place::Dyn(idx, es) => {
                let mut acc = self.read(es.last().expect("non-empty array"), sp)?;
                for (k, p) in es.iter().enumerate().rev().skip(1) {
                    let c = Expr::bin(BinOp::Eq, idx.clone(), Expr::Int(k as i64));
                    acc = Expr::Cond(Box::new(c), Box::new(self.read(p, sp)?), Box::new(acc));
                }
                acc
            }
            Place::Clock(_) => {
                return Err(self.err("E0812", sp, "a clock is used as a value", "clock"));
            }
            Place::Chan(_) => {
                return Err(self.err("E0811", sp, "a channel is used as a value", "channel"));
            }
            Place::Arr(_) => {
                return Err(self.err("E0811", sp, "an array is used as a value", "array"));
            }
        })
    }

    fn write(&mut self, p: &Place, val: Expr, sp: Sp) -> R<()> {
        let guarded = |old: Expr, done: &Expr| match done {
            Expr::Bool(false) => val.clone(),
            d => fold(Expr::Cond(Box::new(d.clone()), Box::new(old), Box::new(val.clone()))),
        };
        match p {
            Place::Var(v) => {
                let new = guarded(self.read(p, sp)?, &self.done);
                self.writes.retain(|(w, _)| w != v);
                self.writes.push((*v, new));
            }
            Place::Local(s) => {
                let new = guarded(self.slots[*s].clone(), &self.done);
                self.slots[*s] = new;
            }
            Place::Dyn(idx, es) => {
                for (k, q) in es.iter().enumerate() {
                    let c = Expr::bin(BinOp::Eq, idx.clone(), Expr::Int(k as i64));
                    let old = self.read(q, sp)?;
                    let v = fold(Expr::Cond(Box::new(c), Box::new(val.clone()), Box::new(old)));
                    self.write(q, v, sp)?;
                }
            }
            Place::Clock(c) => {
                let Expr::Int(k) = fold(val.clone()) else {
                    return Err(self.err(
                        "E0820",
                        sp,
                        "a clock can only be reset to a constant",
                        "not a constant",
                    ));
                };
                if k < 0 {
                    return Err(self.err(
                        "E0820",
                        sp,
                        format!("a clock cannot be reset to a negative value ({k})"),
                        "negative reset",
                    ));
                }
                if self.done != Expr::Bool(false) {
                    return Err(self.err("E0820", sp, "a clock reset under a condition that depends on the state is outside the subset", "conditional reset"));
                }
                self.resets.retain(|(x, _, _)| x != c);
                self.resets.push((*c, k, sp));
            }
            Place::Const(_) => {
                return Err(self.err("E0811", sp, "assignment to a constant", "constant"));
            }
            _ => {
                return Err(self.err(
                    "E0811",
                    sp,
                    "assignment to something that is not a variable",
                    "not assignable",
                ));
            }
        }
        Ok(())
    }

    // ---- expressions ----

    fn rv(&mut self, e: &E) -> R<Expr> {
        Ok(match e {
            E::Int(k, _) => Expr::Int(*k),
            E::Bool(b, _) => Expr::Bool(*b),
            E::Name(..) | E::Index(..) | E::Field(..) => {
                let p = self.place(e)?;
                self.read(&p, e.span())?
            }
            E::Call(f, args, sp) => self.call(f, args, *sp)?,
            E::Unary(op, a, _) => {
                let a = self.rv(a)?;
                match op {
                    UnOp::Neg => Expr::Neg(Box::new(a)),
                    UnOp::Not => Expr::Not(Box::new(a)),
                    UnOp::Plus => a,
                }
            }
            E::Binary(op, a, b, sp) => {
                let (x, y) = (self.rv(a)?, self.rv(b)?);
                binary(*op, x, y).ok_or_else(|| {
                    super::parse::refuse(self.el.file, *sp, "E0806", "a bitwise operator")
                })?
            }
            E::Cond(c, a, b, _) => {
                let c = fold(self.rv(c)?);
                match c {
                    Expr::Bool(k) => return if k { self.rv(a) } else { self.rv(b) },
                    Expr::Int(k) => return if k != 0 { self.rv(a) } else { self.rv(b) },
                    c => Expr::Cond(Box::new(c), Box::new(self.rv(a)?), Box::new(self.rv(b)?)),
                }
            }
            E::Assign(op, l, r, sp) => {
                let p = self.place(l)?;
                let v = self.rv(r)?;
                let v = match op {
                    None => v,
                    Some(op) => binary(*op, self.read(&p, *sp)?, v).expect("arithmetic"),
                };
                let v = fold(v);
                if let Place::Clock(_) = p {
                    self.write(&p, v.clone(), *sp)?;
                    return Ok(v);
                }
                self.write(&p, v.clone(), *sp)?;
                v
            }
            E::Step(d, prefix, l, sp) => {
                let p = self.place(l)?;
                let old = self.read(&p, *sp)?;
                let new = fold(Expr::bin(BinOp::Add, old.clone(), Expr::Int(*d)));
                self.write(&p, new.clone(), *sp)?;
                if *prefix { new } else { old }
            }
            E::Quant(q, n, ty, body, sp) => {
                let (lo, hi) = self.range(ty, *sp)?;
                let (op, unit) = match q {
                    ast::Quant::Forall => (BinOp::And, Expr::Bool(true)),
                    ast::Quant::Exists => (BinOp::Or, Expr::Bool(false)),
                    ast::Quant::Sum => (BinOp::Add, Expr::Int(0)),
                };
                let mut acc = unit;
                for v in lo..=hi {
                    self.bind(n, Place::Const(v));
                    let x = self.rv(body)?;
                    self.names.pop();
                    acc = fold(Expr::bin(op, acc, x));
                }
                acc
            }
        })
    }

    fn range(&mut self, ty: &ast::Type, sp: Sp) -> R<(i64, i64)> {
        let range = match &ty.base {
            ast::Base::Named(n) => match self.lookup(n, ty.span)? {
                Sym::Type(lo, hi) => Some((lo, hi)),
                _ => None,
            },
            ast::Base::Int(Some((lo, hi))) => {
                let (lo, hi) = (fold(self.rv(lo)?), fold(self.rv(hi)?));
                match (lo, hi) {
                    (Expr::Int(a), Expr::Int(b)) => Some((a, b)),
                    _ => None,
                }
            }
            ast::Base::Bool => Some((0, 1)),
            _ => None,
        };
        range
            .filter(|(a, b)| b - a < 100_000)
            .ok_or_else(|| self.err("E0811", sp, "expected a bounded integer type", "unbounded"))
    }

    /// A clock atom `x ~ c`, `c ~ x`, `x - y ~ c` (`None` when `e` reads no clock).
    fn clock_atom(&mut self, e: &E) -> R<Option<ClockAtom>> {
        let E::Binary(op, a, b, sp) = e else {
            return self.no_clock(e).map(|_| None);
        };
        let rel = match op {
            A::Lt => Rel::Lt,
            A::Le => Rel::Le,
            A::Eq => Rel::Eq,
            A::Ge => Rel::Ge,
            A::Gt => Rel::Gt,
            _ => return self.no_clock(e).map(|_| None),
        };
        let (ca, cb) = (self.clock_term(a)?, self.clock_term(b)?);
        let (term, other, rel) = match (ca, cb) {
            (None, None) => return Ok(None),
            (Some(t), None) => (t, b, rel),
            (None, Some(t)) => (t, a, flip(rel)),
            (Some((x, None)), Some((y, None))) => {
                return Ok(Some(ClockAtom { clock: x, minus: Some(y), rel, constant: 0 }));
            }
            _ => {
                return Err(self.err(
                    "E0812",
                    *sp,
                    "this clock comparison is outside the subset",
                    "clock constraint",
                ));
            }
        };
        let k = match fold(self.rv(other)?) {
            Expr::Int(k) => k,
            _ => {
                return Err(self.err(
                    "E0812",
                    other.span(),
                    "a clock is compared with an expression that is not a constant",
                    "must be a constant",
                ));
            }
        };
        Ok(Some(ClockAtom { clock: term.0, minus: term.1, rel, constant: k }))
    }

    /// Errors (E0812) when `e` reads a clock somewhere other than in an atom.
    fn no_clock(&mut self, e: &E) -> R<()> {
        let reads = match e {
            E::Name(..) | E::Index(..) => matches!(self.place(e), Ok(Place::Clock(_))),
            E::Unary(_, a, _) => return self.no_clock(a),
            E::Binary(_, a, b, _) => {
                self.no_clock(a)?;
                return self.no_clock(b);
            }
            _ => false,
        };
        if reads {
            return Err(self.err(
                "E0812",
                e.span(),
                "clocks may only appear in conjunctions of comparisons `x ~ c` and `x - y ~ c`",
                "clock here",
            ));
        }
        Ok(())
    }

    /// `x` or `x - y` where `x` and `y` are clocks.
    fn clock_term(&mut self, e: &E) -> R<Option<(ta::ClockId, Option<ta::ClockId>)>> {
        let clock = |x: &mut Self, e: &E| -> Option<ta::ClockId> {
            match e {
                E::Name(..) | E::Index(..) | E::Field(..) => match x.place(e) {
                    Ok(Place::Clock(c)) => Some(c),
                    _ => None,
                },
                _ => None,
            }
        };
        if let Some(c) = clock(self, e) {
            return Ok(Some((c, None)));
        }
        if let E::Binary(A::Sub, a, b, _) = e
            && let (Some(x), Some(y)) = (clock(self, a), clock(self, b))
        {
            return Ok(Some((x, Some(y))));
        }
        Ok(None)
    }

    /// The channels `ch` may name, each with the data condition that picks it.
    fn channels(&mut self, ch: &E) -> R<Vec<(Option<Expr>, ta::ChanId)>> {
        let p = self.place(ch)?;
        let mut out = Vec::new();
        self.chan_leaves(&p, None, &mut out, ch.span())?;
        Ok(out)
    }

    fn chan_leaves(
        &self,
        p: &Place,
        cond: Option<Expr>,
        out: &mut Vec<(Option<Expr>, ta::ChanId)>,
        sp: Sp,
    ) -> R<()> {
        match p {
            Place::Chan(c) => out.push((cond, *c)),
            Place::Dyn(idx, es) => {
                for (k, q) in es.iter().enumerate() {
                    let c = Expr::bin(BinOp::Eq, idx.clone(), Expr::Int(k as i64));
                    let c = match &cond {
                        None => c,
                        Some(d) => Expr::bin(BinOp::And, d.clone(), c),
                    };
                    self.chan_leaves(q, Some(c), out, sp)?;
                }
            }
            _ => {
                return Err(self.err(
                    "E0811",
                    sp,
                    "a synchronisation must name a channel",
                    "not a channel",
                ));
            }
        }
        Ok(())
    }

    // ---- functions ----

    fn call(&mut self, f: &str, args: &[E], sp: Sp) -> R<Expr> {
        let Sym::Func(func, frame) = self.lookup(f, sp)? else {
            return Err(self.err(
                "E0811",
                sp,
                format!("`{f}` is not a function"),
                "not a function",
            ));
        };
        if args.len() != func.params.len() {
            return Err(self.err(
                "E0816",
                sp,
                format!("`{f}` takes {} arguments, {} given", func.params.len(), args.len()),
                "call",
            ));
        }
        if self.depth >= MAX_DEPTH {
            return Err(self.err(
                "E0814",
                sp,
                "functions call each other too deeply (recursion is outside the subset)",
                "call",
            ));
        }
        let mut bound = Vec::new();
        for (p, a) in func.params.iter().zip(args) {
            let place =
                if p.by_ref || matches!(p.ty.base, ast::Base::Clock | ast::Base::Chan { .. }) {
                    self.place(a)?
                } else if !p.dims.is_empty() {
                    let src = self.place(a)?;
                    self.copy(&src, a.span())?
                } else {
                    let v = fold(self.rv(a)?);
                    self.slots.push(v);
                    Place::Local(self.slots.len() - 1)
                };
            bound.push((p.name.clone(), place));
        }
        let saved = (
            self.base,
            std::mem::replace(&mut self.done, Expr::Bool(false)),
            self.ret.take(),
            self.names.len(),
        );
        self.base = self.names.len();
        self.names.extend(bound);
        self.frames.push(FrameRef::Frame(frame));
        self.depth += 1;
        let r = self.block(&func.body);
        self.depth -= 1;
        self.frames.pop();
        let ret = std::mem::replace(&mut self.ret, saved.2);
        self.done = saved.1;
        self.base = saved.0;
        self.names.truncate(saved.3);
        r?;
        Ok(ret.unwrap_or(Expr::Int(0)))
    }

    /// A by-value copy of an array into fresh local slots.
    fn copy(&mut self, p: &Place, sp: Sp) -> R<Place> {
        Ok(match p {
            Place::Arr(es) => Place::Arr(es.iter().map(|q| self.copy(q, sp)).collect::<R<_>>()?),
            q => {
                let v = self.read(q, sp)?;
                self.slots.push(v);
                Place::Local(self.slots.len() - 1)
            }
        })
    }

    fn block(&mut self, stmts: &[Stmt]) -> R<()> {
        let mark = self.names.len();
        for s in stmts {
            if self.done == Expr::Bool(true) {
                break;
            }
            self.stmt(s)?;
        }
        self.names.truncate(mark);
        Ok(())
    }

    fn tick(&mut self, sp: Sp) -> R<()> {
        self.steps += 1;
        if self.steps > MAX_STEPS {
            return Err(self.err(
                "E0814",
                sp,
                format!("the loop runs more than {MAX_STEPS} steps at load time"),
                "loop",
            ));
        }
        Ok(())
    }

    fn loop_cond(&mut self, c: &E) -> R<bool> {
        match fold(self.rv(c)?) {
            Expr::Int(k) => Ok(k != 0),
            Expr::Bool(b) => Ok(b),
            _ => Err(self.err(
                "E0814",
                c.span(),
                "a loop condition that depends on the state is outside the subset (loops are unrolled at load time)",
                "depends on the state",
            )),
        }
    }

    fn stmt(&mut self, s: &Stmt) -> R<()> {
        match s {
            Stmt::Empty => {}
            Stmt::Expr(e) => {
                self.rv(e)?;
            }
            Stmt::Block(b) => self.block(b)?,
            Stmt::Local { ty, vars } => {
                for v in vars {
                    let sizes = match &v.dims[..] {
                        [] => Vec::new(),
                        dims => {
                            let scope = Scope { map: HashMap::new(), parent: None };
                            let _ = scope;
                            let mut out = Vec::new();
                            for d in dims {
                                match d {
                                    Dim::Size(e) => match fold(self.rv(e)?) {
                                        Expr::Int(k) if k > 0 => out.push(k as usize),
                                        _ => {
                                            return Err(self.err(
                                                "E0811",
                                                e.span(),
                                                "a local array needs a constant size",
                                                "size",
                                            ));
                                        }
                                    },
                                    Dim::Type(t) => {
                                        let (lo, hi) = self.range(t, t.span)?;
                                        out.push((hi - lo + 1) as usize);
                                    }
                                }
                            }
                            out
                        }
                    };
                    if matches!(ty.base, ast::Base::Clock | ast::Base::Chan { .. }) {
                        return Err(self.err(
                            "E0806",
                            v.span,
                            "a local clock or channel is outside the subset",
                            "local",
                        ));
                    }
                    let init = match &v.init {
                        Some(Init::Expr(e)) => fold(self.rv(e)?),
                        Some(Init::List(_, sp)) => {
                            return Err(self.err(
                                "E0806",
                                *sp,
                                "a list initialiser of a local is outside the subset",
                                "initialiser",
                            ));
                        }
                        None => Expr::Int(0),
                    };
                    let p = self.local_tree(&sizes, &init);
                    self.bind(&v.name, p);
                }
            }
            Stmt::If(c, then, els, _) => {
                let c = fold(self.rv(c)?);
                match c {
                    Expr::Int(k) => self.branch(k != 0, then, els.as_deref())?,
                    Expr::Bool(k) => self.branch(k, then, els.as_deref())?,
                    c => self.both(c, then, els.as_deref())?,
                }
            }
            Stmt::While(c, body, sp) => {
                while self.done != Expr::Bool(true) && self.loop_cond(c)? {
                    self.tick(*sp)?;
                    self.stmt(body)?;
                }
            }
            Stmt::DoWhile(body, c, sp) => loop {
                self.tick(*sp)?;
                self.stmt(body)?;
                if self.done == Expr::Bool(true) || !self.loop_cond(c)? {
                    break;
                }
            },
            Stmt::For(init, c, step, body, sp) => {
                if let Some(i) = init {
                    self.rv(i)?;
                }
                while self.done != Expr::Bool(true)
                    && c.as_ref().map_or(Ok(true), |c| self.loop_cond(c))?
                {
                    self.tick(*sp)?;
                    self.stmt(body)?;
                    if let Some(st) = step {
                        self.rv(st)?;
                    }
                }
            }
            Stmt::ForRange(n, ty, body, sp) => {
                let (lo, hi) = self.range(ty, *sp)?;
                for v in lo..=hi {
                    if self.done == Expr::Bool(true) {
                        break;
                    }
                    self.tick(*sp)?;
                    self.bind(n, Place::Const(v));
                    self.stmt(body)?;
                    self.names.pop();
                }
            }
            Stmt::Return(e, _) => {
                let v = match e {
                    Some(e) => fold(self.rv(e)?),
                    None => Expr::Int(0),
                };
                self.ret = Some(match (self.ret.take(), &self.done) {
                    (Some(old), d) if *d != Expr::Bool(false) => {
                        fold(Expr::Cond(Box::new(d.clone()), Box::new(old), Box::new(v)))
                    }
                    _ => v,
                });
                self.done = Expr::Bool(true);
            }
        }
        Ok(())
    }

    fn local_tree(&mut self, sizes: &[usize], init: &Expr) -> Place {
        match sizes.split_first() {
            None => {
                self.slots.push(init.clone());
                Place::Local(self.slots.len() - 1)
            }
            Some((&n, rest)) => Place::Arr((0..n).map(|_| self.local_tree(rest, init)).collect()),
        }
    }

    fn branch(&mut self, take: bool, then: &Stmt, els: Option<&Stmt>) -> R<()> {
        if take {
            self.stmt(then)
        } else if let Some(e) = els {
            self.stmt(e)
        } else {
            Ok(())
        }
    }

    /// Both branches of an `if` whose condition `c` depends on the state, merged.
    fn both(&mut self, c: Expr, then: &Stmt, els: Option<&Stmt>) -> R<()> {
        let start = (
            self.slots.clone(),
            self.writes.clone(),
            self.resets.clone(),
            self.done.clone(),
            self.ret.clone(),
        );
        self.stmt(then)?;
        let a = (
            std::mem::replace(&mut self.slots, start.0.clone()),
            std::mem::replace(&mut self.writes, start.1.clone()),
            std::mem::replace(&mut self.resets, start.2.clone()),
            std::mem::replace(&mut self.done, start.3.clone()),
            std::mem::replace(&mut self.ret, start.4.clone()),
        );
        if let Some(e) = els {
            self.stmt(e)?;
        }
        let pick = |x: Expr, y: Expr| {
            if x == y { x } else { fold(Expr::Cond(Box::new(c.clone()), Box::new(x), Box::new(y))) }
        };
        let n = start.0.len();
        for s in 0..n {
            self.slots[s] = pick(a.0[s].clone(), self.slots[s].clone());
        }
        self.slots.truncate(n.max(self.slots.len().min(n)));
        let mut vars: Vec<ta::VarId> = a.1.iter().map(|(v, _)| *v).collect();
        vars.extend(self.writes.iter().map(|(v, _)| *v));
        vars.sort_unstable();
        vars.dedup();
        let get = |ws: &[(ta::VarId, Expr)], v: ta::VarId| {
            ws.iter().rev().find(|(w, _)| *w == v).map_or(Expr::Var(v), |(_, e)| e.clone())
        };
        let merged: Vec<(ta::VarId, Expr)> =
            vars.iter().map(|&v| (v, pick(get(&a.1, v), get(&self.writes, v)))).collect();
        self.writes = merged;
        let strip =
            |r: &[(ta::ClockId, i64, Sp)]| r.iter().map(|&(c, k, _)| (c, k)).collect::<Vec<_>>();
        if strip(&a.2) != strip(&self.resets) {
            let sp = a.2.iter().chain(&self.resets).last().map_or((0, 0), |r| r.2);
            return Err(self.err(
                "E0820",
                sp,
                "a clock reset under a condition that depends on the state is outside the subset",
                "conditional reset",
            ));
        }
        self.done = pick(a.3, self.done.clone());
        self.ret = match (a.4, self.ret.take()) {
            (None, None) => None,
            (x, y) => Some(pick(x.unwrap_or(Expr::Int(0)), y.unwrap_or(Expr::Int(0)))),
        };
        Ok(())
    }

    /// The edge's effect: updates in an order where each reads the state as it was
    /// before the edge, and the clock resets.
    fn finish(self, sp: Sp) -> R<Effect> {
        let mut pending: Vec<(ta::VarId, Expr)> =
            self.writes.into_iter().filter(|(v, e)| *e != Expr::Var(*v)).collect();
        let mut out = Vec::new();
        while !pending.is_empty() {
            let free = (0..pending.len()).find(|&i| {
                let v = pending[i].0;
                pending.iter().enumerate().all(|(j, (_, e))| {
                    let mut reads = false;
                    e.visit_vars(&mut |w| reads |= w == v);
                    j == i || !reads
                })
            });
            let Some(i) = free else {
                return Err(self.el.err(
                    "E0821",
                    sp,
                    "the updates of this edge exchange values (each reads what another writes); tgac cannot order them",
                    "cyclic updates",
                )
                .help("write the exchange through a variable of its own (`t = a; a = b; b = t;` with `t` a global)"));
            };
            out.push(pending.remove(i));
        }
        Ok((out, self.resets.into_iter().map(|(c, k, _)| (c, k)).collect()))
    }
}

/// An edge's data updates (in order) and clock resets.
type Effect = (Vec<(ta::VarId, Expr)>, Vec<(ta::ClockId, i64)>);

fn flip(r: Rel) -> Rel {
    match r {
        Rel::Lt => Rel::Gt,
        Rel::Le => Rel::Ge,
        Rel::Eq => Rel::Eq,
        Rel::Ge => Rel::Le,
        Rel::Gt => Rel::Lt,
    }
}

/// The tgac expression of a binary operator (`None` for bitwise operators).
fn binary(op: A, x: Expr, y: Expr) -> Option<Expr> {
    let b = |o, x, y| Some(Expr::bin(o, x, y));
    match op {
        A::Add => b(BinOp::Add, x, y),
        A::Sub => b(BinOp::Sub, x, y),
        A::Mul => b(BinOp::Mul, x, y),
        A::Div => b(BinOp::Div, x, y),
        A::Mod => b(BinOp::Mod, x, y),
        A::And => b(BinOp::And, x, y),
        A::Or => b(BinOp::Or, x, y),
        A::Imply => b(BinOp::Or, Expr::Not(Box::new(x)), y),
        A::Lt => b(BinOp::Lt, x, y),
        A::Le => b(BinOp::Le, x, y),
        A::Eq => b(BinOp::Eq, x, y),
        A::Ne => b(BinOp::Ne, x, y),
        A::Ge => b(BinOp::Ge, x, y),
        A::Gt => b(BinOp::Gt, x, y),
        A::Min => Some(Expr::Cond(
            Box::new(Expr::bin(BinOp::Le, x.clone(), y.clone())),
            Box::new(x),
            Box::new(y),
        )),
        A::Max => Some(Expr::Cond(
            Box::new(Expr::bin(BinOp::Ge, x.clone(), y.clone())),
            Box::new(x),
            Box::new(y),
        )),
        A::BitAnd | A::BitOr | A::BitXor | A::Shl | A::Shr => None,
    }
}

/// Constant folding: a subexpression without variables is evaluated; `c ? a : b`,
/// `&&` and `||` with a constant side are simplified.
pub fn fold(e: Expr) -> Expr {
    let is_bool_op = |op: BinOp| {
        matches!(
            op,
            BinOp::And
                | BinOp::Or
                | BinOp::Lt
                | BinOp::Le
                | BinOp::Eq
                | BinOp::Ne
                | BinOp::Ge
                | BinOp::Gt
        )
    };
    let k = |e: &Expr| match e {
        Expr::Int(k) => Some(*k),
        Expr::Bool(b) => Some(*b as i64),
        _ => None,
    };
    match e {
        Expr::Not(a) => match fold(*a) {
            x if k(&x).is_some() => Expr::Bool(k(&x) == Some(0)),
            x => Expr::Not(Box::new(x)),
        },
        Expr::Neg(a) => match fold(*a) {
            Expr::Int(v) if v != i64::MIN => Expr::Int(-v),
            x => Expr::Neg(Box::new(x)),
        },
        Expr::Cond(c, a, b) => match fold(*c) {
            x if k(&x).is_some() => fold(if k(&x) != Some(0) { *a } else { *b }),
            x => {
                let (a, b) = (fold(*a), fold(*b));
                if a == b { a } else { Expr::Cond(Box::new(x), Box::new(a), Box::new(b)) }
            }
        },
        Expr::Bin(op, a, b) => {
            let (a, b) = (fold(*a), fold(*b));
            match (op, k(&a), k(&b)) {
                (BinOp::And, Some(0), _) | (BinOp::And, _, Some(0)) => Expr::Bool(false),
                (BinOp::Or, Some(x), _) | (BinOp::Or, _, Some(x)) if x != 0 => Expr::Bool(true),
                (BinOp::And | BinOp::Or, Some(_), None) => b,
                (BinOp::And | BinOp::Or, None, Some(_)) => a,
                (_, Some(_), Some(_)) => {
                    let e = Expr::bin(op, a, b);
                    match crate::solver::semantics::eval(&e, &[]) {
                        Ok(v) if is_bool_op(op) => Expr::Bool(v != 0),
                        Ok(v) => Expr::Int(v),
                        Err(_) => e,
                    }
                }
                _ => Expr::bin(op, a, b),
            }
        }
        e => e,
    }
}
