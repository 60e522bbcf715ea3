//! Elaboration of queries: the model's control objectives as tgac plays them, their
//! state formulas, and the time limits of time-optimal queries.

use super::fold::fold;
use super::interpreter::{Exec, FrameRef};
use super::types::{Elab, Frame, Place, R, Scope};
use crate::diagnostic::Diagnostic;
use crate::ta::{self, Expr};
use crate::uppaal::ast::{self, BinOp as A, Expr as E, UnOp};
use crate::uppaal::model;
use std::collections::HashMap;
use std::rc::Rc;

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
    /// A query tgac reads but does not answer, with why: a statistical query (E0826),
    /// a symbolic one that reads a hybrid clock (E0827), one under a strategy (E0828).
    /// The model's other queries are answered; this one's `query` is a placeholder.
    pub refused: Option<Diagnostic>,
    /// `... under S`: the index (in the model's queries) of `strategy S = control: ...`,
    /// whose strategy the query is checked under.
    pub under: Option<usize>,
}

/// A time-optimal query `control_t*(u, g):`: solved for the least worst-case time
/// to the goal (`solver::optimal`); with `u`, satisfied only within `u`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TimeQuery {
    pub bound: Option<i64>,
}

impl Elab {
    pub(super) fn query(&self, q: &model::QueryText, global: &Rc<Frame>) -> R<LoadedQuery> {
        match self.symbolic_query(q, global) {
            Err(d) if d.code == "E0803" => {
                let d = Diagnostic::error(
                    "E0827",
                    format!("query {} reads a hybrid clock, which symbolic queries may not", q.line),
                )
                .at(self.span(q.query.span), "not answered")
                .note(d.message)
                .help("a hybrid clock is for statistical model checking (its rates); tgac answers symbolic queries only");
                Ok(self.refused(q, d))
            }
            r => r,
        }
    }

    /// `lq` under the strategy named `s`: the latest `strategy s = control: ...`
    /// among the `earlier` queries (E0828 when there is none).
    pub(super) fn under(
        &self,
        mut lq: LoadedQuery,
        s: &str,
        sp: ast::Sp,
        earlier: &[LoadedQuery],
    ) -> LoadedQuery {
        let named = earlier.iter().rposition(|e| {
            e.name.as_deref() == Some(s)
                && e.plain.is_none()
                && e.time.is_none()
                && e.refused.is_none()
        });
        match named {
            Some(i) => lq.under = Some(i),
            None => {
                let d = Diagnostic::error(
                    "E0828",
                    format!("query {} is checked under `{s}`, and no query before it is `strategy {s} = control: ...`", lq.line),
                )
                .at(self.span(sp), "no such strategy")
                .help("name a symbolic control query before it: `strategy S = control: A<> p`");
                lq.refused = Some(d);
            }
        }
        lq
    }

    /// A query tgac does not answer: its text, line and why.
    fn refused(&self, q: &model::QueryText, d: Diagnostic) -> LoadedQuery {
        LoadedQuery {
            query: ta::Query::Reach { goal: ta::Prop::False },
            plain: None,
            line: q.line,
            text: q.text.clone(),
            name: q.query.name.clone(),
            time: None,
            refused: Some(d),
            under: None,
        }
    }

    fn symbolic_query(&self, q: &model::QueryText, global: &Rc<Frame>) -> R<LoadedQuery> {
        use ast::QueryKind as K;
        if let K::Statistical(what) = &q.query.kind {
            let d = Diagnostic::error(
                "E0826",
                format!("query {} is {what}, a query of statistical model checking: not supported by tgac", q.line),
            )
            .at(self.span(q.query.span), "not answered")
            .help("tgac answers UPPAAL's symbolic queries (`control:`, `E<>`, `A[]`, ...); the model's other queries are answered");
            return Ok(self.refused(q, d));
        }
        if let Some((s, sp)) = &q.query.under {
            let all_paths = matches!(
                q.query.kind,
                K::Eventually(_) | K::Always(_) | K::Until(..) | K::WeakUntil(..)
            );
            if q.query.control || q.query.time.is_some() || !all_paths {
                let d = Diagnostic::error(
                    "E0828",
                    format!("query {} is checked under the strategy `{s}` in a form tgac does not answer", q.line),
                )
                .at(self.span(*sp), "not answered")
                .help("tgac answers `A<> p`, `A[] p`, `A[ p U q ]` and `A[ p W q ]` under a strategy (every run it allows), not `E<>`/`E[]`, `control:` or `control_t*` ones");
                return Ok(self.refused(q, d));
            }
        }
        let p = |e: &E| self.prop(e, global, &mut Vec::new());
        let (query, _) = match &q.query.kind {
            K::Statistical(_) => unreachable!("answered above"),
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
            refused: None,
            under: None,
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
            // a location is a boolean: `P.on == Q.on`, `P.on != true`
            E::Binary(op @ (A::Eq | A::Ne), a, b, _)
                if self.is_location(a, global, binds) || self.is_location(b, global, binds) =>
            {
                let (x, y) = (self.prop(a, global, binds)?, self.prop(b, global, binds)?);
                let not = |p: &Prop| Prop::Not(Box::new(p.clone()));
                let both = Prop::And(vec![x.clone(), y.clone()]);
                let same = Prop::Or(vec![both, Prop::And(vec![not(&x), not(&y)])]);
                if *op == A::Eq { same } else { Prop::Not(Box::new(same)) }
            }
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
                let proc = self.process_name(p, global, binds);
                let a = proc.as_ref().ok().and_then(|n| self.net.find_automaton(n));
                // not a process: a field of a struct (`s.busy`, `P.q[1].busy`)
                if a.is_none()
                    && let Ok(d) = self.data_prop(e, global, binds)
                {
                    return Ok(d);
                }
                let proc = proc?;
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

    /// True when `e` is `P.l` for a location `l` of a process `P`.
    fn is_location(&self, e: &E, global: &Rc<Frame>, binds: &[(String, i64)]) -> bool {
        let E::Field(p, l, _) = e else { return false };
        let Ok(proc) = self.process_name(p, global, binds) else { return false };
        let a = self.net.find_automaton(&proc);
        a.is_some_and(|a| self.net.automata[a].find_location(l).is_some())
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
