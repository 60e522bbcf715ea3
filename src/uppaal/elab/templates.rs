//! Elaboration of processes: the instances `system` names (explicit or over bounded
//! parameter values), each instantiated into an automaton with its invariants and edges.

use super::fold::fold;
use super::interpreter::{Exec, FrameRef};
use super::types::{Elab, Frame, Place, R, Scope, Sym};
use crate::ta::{self, Expr, Rel};
use crate::uppaal::ast::{self, BinOp as A, Decl, Expr as E, Sp};
use crate::uppaal::model::{self, Model, Template, Trans};
use std::collections::HashMap;
use std::rc::Rc;

/// The edges a transition's selects may expand into (one per combination of values).
const MAX_SELECT_EDGES: u128 = 100_000;

/// A process to create: its name, template and arguments (values or places).
pub(super) struct Instance<'m> {
    name: String,
    template: &'m Template,
    args: Vec<Sym>,
    span: Sp,
}

impl Elab {
    pub(super) fn instances<'m>(&self, m: &'m Model, global: &Rc<Frame>) -> R<Vec<Instance<'m>>> {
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
                } else if self.struct_shape(&p.ty, scope)?.is_some() {
                    // a struct by value: a constant per instance
                    let v = x.place(a)?;
                    if !v.leaves().iter().all(|l| matches!(l, Place::Const(_))) {
                        return Err(self.err(
                            "E0811",
                            a.span(),
                            "a struct passed by value to a template must be a constant",
                            "not a constant",
                        ));
                    }
                    Sym::Place(v)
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

    pub(super) fn instantiate(&mut self, inst: &Instance, global: &Rc<Frame>) -> R<()> {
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
            let mut x = self.exec(frame, &c);
            let mut guard = ta::Guard::default();
            // conjuncts that call functions that run on the state
            let mut late = Vec::new();
            if let Some(g) = &tr.guard {
                for part in conjuncts(g) {
                    let mark = self.warnings.borrow().len();
                    match x.clock_atom(part)? {
                        Some(a) => guard.clocks.push(a),
                        None => {
                            x.index_on_state = true;
                            let value = x.rv(part);
                            x.index_on_state = false;
                            match value {
                                Ok(d) => {
                                    let d = fold(d);
                                    if !matches!(d, Expr::Bool(true) | Expr::Int(1)) {
                                        guard.and_data(d);
                                    }
                                }
                                Err(d) if runs_on_state(&d) => {
                                    self.warnings.borrow_mut().truncate(mark);
                                    x = self.exec(frame, &c);
                                    late.push(part);
                                }
                                Err(d) => return Err(d),
                            }
                        }
                    }
                }
            }
            if !late.is_empty() {
                let sp = (late[0].span().0, late[late.len() - 1].span().1);
                guard.test = Some(self.compile_test(frame, &c, &late, self.snippet(sp))?);
            }
            let syncs = match &tr.sync {
                None => vec![(None, None)],
                Some((ch, send)) => {
                    x.channels(ch)?.into_iter().map(|(g, c)| (g, Some((c, *send)))).collect()
                }
            };
            let (updates, resets, run) = self.assignments(tr, frame, &c)?;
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
                edge.run = run;
                out.push(edge);
            }
        }
        Ok(out)
    }
}

impl Elab {
    /// The load-time interpreter in `frame` with the selected values bound.
    fn exec(&self, frame: &Rc<Frame>, selects: &[(String, i64)]) -> Exec<'_> {
        let mut x = Exec::new(self, FrameRef::Frame(frame.clone()));
        for (n, v) in selects {
            x.bind(n, Place::Const(*v));
        }
        x
    }

    /// A transition's assignments: updates and resets computed at load time, or,
    /// when they cannot be, the label compiled into a function run on the state.
    fn assignments(&self, tr: &Trans, frame: &Rc<Frame>, selects: &[(String, i64)]) -> R<Assigned> {
        let mark = self.warnings.borrow().len();
        let mut x = self.exec(frame, selects);
        x.index_on_state = true;
        let effect = tr
            .assign
            .iter()
            .try_for_each(|e| x.operand(e).map(drop))
            .and_then(|_| x.finish(tr.span));
        match effect {
            Ok((updates, resets)) => Ok((updates, resets, None)),
            Err(d) if runs_on_state(&d) => {
                self.warnings.borrow_mut().truncate(mark);
                let sp = (tr.assign[0].span().0, tr.assign[tr.assign.len() - 1].span().1);
                let f = self.compile_label(frame, selects, &tr.assign, self.snippet(sp))?;
                Ok((Vec::new(), Vec::new(), Some(f)))
            }
            Err(d) => Err(d),
        }
    }
}

type Assigned = (Vec<(ta::VarId, Expr)>, Vec<(ta::ClockId, i64)>, Option<ta::program::FuncId>);

/// Whether the load-time interpreter gave up on something a function run on the
/// state does: a loop or recursion on the state or an index that may leave its
/// array (E0814), a clock reset under a condition (E0820), updates that exchange
/// values (E0821).
fn runs_on_state(d: &crate::diagnostic::Diagnostic) -> bool {
    matches!(d.code.as_str(), "E0814" | "E0820" | "E0821")
}

/// The top-level conjuncts of a guard or invariant.
fn conjuncts(e: &E) -> Vec<&E> {
    match e {
        E::Binary(A::And, a, b, _) => [conjuncts(a), conjuncts(b)].concat(),
        _ => vec![e],
    }
}
