//! Compilation of UPPAAL functions into [`crate::ta::program`], for the solver to run
//! on the state when an edge is taken: the functions (and the assignment labels and
//! guard conjuncts that call them) that the load-time interpreter cannot reduce to
//! expressions over the state before the edge — a loop whose condition reads the
//! state, recursion on the state, `break`/`continue`, a clock reset under a condition
//! on the state, updates that exchange values. Names are resolved here, once per
//! process (a process's variables are its own ids); arrays become base addresses
//! with strides, so the solver's state stays a vector of integers.

use super::declarations::{INT_MAX, INT_MIN};
use super::fold::binop;
use super::layout::{Ty, Val, bin, dims_of, elem, fold_int, from_place};
use super::types::{Elab, Frame, R, Sym};
use crate::ta::BinOp;
use crate::ta::program::{self as p, Arg, ClockPlace, FuncId, Param, Place, Slot, Term};
use crate::uppaal::ast::{self, BinOp as A, Dim, Expr as E, Func, Init, Sp, Stmt, UnOp};
use std::rc::Rc;

mod comp;
mod records;
use comp::Comp;
use records::{copy, returns_record};

impl Elab {
    /// The function `f` of `frame`, compiled once (recursive calls included).
    fn compile_fn(&self, f: &Rc<Func>, frame: &Rc<Frame>) -> R<FuncId> {
        let key = (Rc::as_ptr(f) as usize, Rc::as_ptr(frame) as usize);
        if let Some(&id) = self.compiled.borrow().get(&key) {
            return Ok(id);
        }
        let id = {
            let mut fs = self.functions.borrow_mut();
            fs.push(p::Function {
                name: f.name.clone(),
                slots: Vec::new(),
                refs: 0,
                params: Vec::new(),
                body: Vec::new(),
                ret: None,
            });
            fs.len() - 1
        };
        self.compiled.borrow_mut().insert(key, id);
        let mut c = Comp::new(self, frame.clone(), &[]);
        c.current = Some((f.name.clone(), id, f.clone()));
        let mut params = f.params.iter().map(|q| c.param(q)).collect::<R<Vec<_>>>()?;
        let record = returns_record(f, frame);
        if let Some(t) = record.clone() {
            c.refs += 1;
            params.push(Param::Ref(c.refs - 1));
            c.result = Some((Place::Ref(c.refs - 1), t));
        }
        let body = c.block(&f.body)?;
        let ret = match f.ret.base {
            _ if record.is_some() => None,
            ast::Base::Void => None,
            _ => Some(c.range(&f.ret)?),
        };
        self.functions.borrow_mut()[id] =
            p::Function { name: f.name.clone(), slots: c.slots, refs: c.refs, params, body, ret };
        Ok(id)
    }

    /// An edge's assignment label as a function without parameters, `selects` bound.
    pub(super) fn compile_label(
        &self,
        frame: &Rc<Frame>,
        selects: &[(String, i64)],
        exprs: &[E],
        name: String,
    ) -> R<FuncId> {
        let mut c = Comp::new(self, frame.clone(), selects);
        let body = exprs.iter().map(|e| Ok(p::Stmt::Do(c.effect(e)?))).collect::<R<Vec<_>>>()?;
        Ok(self.push_fn(p::Function {
            name,
            slots: c.slots,
            refs: 0,
            params: vec![],
            body,
            ret: None,
        }))
    }

    /// Guard conjuncts as a function returning their conjunction.
    pub(super) fn compile_test(
        &self,
        frame: &Rc<Frame>,
        selects: &[(String, i64)],
        parts: &[&E],
        name: String,
    ) -> R<FuncId> {
        let mut c = Comp::new(self, frame.clone(), selects);
        let mut all = Term::Int(1);
        for e in parts {
            all = Term::Bin(BinOp::And, Box::new(all), Box::new(c.term(e)?));
        }
        let body = vec![p::Stmt::Return(Some(all))];
        Ok(self.push_fn(p::Function {
            name,
            slots: c.slots,
            refs: 0,
            params: vec![],
            body,
            ret: None,
        }))
    }

    fn push_fn(&self, f: p::Function) -> FuncId {
        let mut fs = self.functions.borrow_mut();
        fs.push(f);
        fs.len() - 1
    }
}

impl<'a> Comp<'a> {
    fn new(el: &'a Elab, frame: Rc<Frame>, selects: &[(String, i64)]) -> Comp<'a> {
        let names = selects.iter().map(|(n, v)| (n.clone(), Val::Const(*v))).collect();
        Comp { el, frame, names, slots: Vec::new(), refs: 0, current: None, result: None }
    }

    fn err(
        &self,
        code: &str,
        sp: Sp,
        msg: impl Into<String>,
        label: &str,
    ) -> crate::diagnostic::Diagnostic {
        self.el.err(code, sp, msg, label)
    }

    fn lookup(&self, n: &str, sp: Sp) -> R<Val> {
        if let Some((_, v)) = self.names.iter().rev().find(|(k, _)| k == n) {
            return Ok(v.clone());
        }
        match self.frame.get(n) {
            Some(Sym::Place(pl)) => from_place(self.el, pl, sp),
            Some(Sym::Type(lo, hi)) => Ok(Val::Type(*lo, *hi)),
            Some(Sym::Struct(s)) => Ty::of(s).map(Val::StructType).ok_or_else(|| {
                crate::uppaal::parse::refuse(
                    self.el.file,
                    sp,
                    "E0806",
                    "a struct with a clock field as a parameter or a local of a function run on the state",
                )
            }),
            Some(Sym::Func(f, fr)) => Ok(Val::Func(f.clone(), fr.clone())),
            None => match &self.current {
                Some((m, id, f)) if m == n => Ok(Val::Myself(*id, f.clone())),
                _ => Err(self.err("E0810", sp, format!("unknown name `{n}`"), "not declared")),
            },
        }
    }

    /// Slots for a local of shape `ty` named `name` (elements `name[k]`, fields
    /// `name.f`): the first.
    fn alloc(&mut self, name: &str, ty: &Ty) -> usize {
        let first = self.slots.len();
        match ty {
            Ty::Int(lo, hi) => self.slots.push(Slot { name: name.into(), min: *lo, max: *hi }),
            Ty::Arr(n, t) => {
                for k in 0..*n {
                    self.alloc(&format!("{name}[{k}]"), t);
                }
            }
            Ty::Struct(fs) => {
                for (f, t) in fs {
                    self.alloc(&format!("{name}.{f}"), t);
                }
            }
        }
        first
    }

    fn konst(&mut self, e: &E) -> R<i64> {
        let t = self.term(e)?;
        fold_int(&t)
            .ok_or_else(|| self.err("E0811", e.span(), "expected a constant", "not a constant"))
    }

    fn range(&mut self, ty: &ast::Type) -> R<(i64, i64)> {
        match &ty.base {
            ast::Base::Int(Some((lo, hi))) => Ok((self.konst(lo)?, self.konst(hi)?)),
            ast::Base::Int(None) => Ok((INT_MIN, INT_MAX)),
            ast::Base::Bool => Ok((0, 1)),
            ast::Base::Scalar(n) => Ok((0, self.konst(n)? - 1)),
            ast::Base::Named(n) => match self.lookup(n, ty.span)? {
                Val::Type(lo, hi) => Ok((lo, hi)),
                Val::StructType(_) => Err(crate::uppaal::parse::refuse(
                    self.el.file,
                    ty.span,
                    "E0806",
                    "a struct where an integer is expected (a function returning a struct, a quantifier over one)",
                )),
                _ => Err(self.err("E0810", ty.span, format!("`{n}` is not a type"), "type")),
            },
            _ => Err(self.err("E0811", ty.span, "expected an integer or boolean type", "type")),
        }
    }

    /// The shape of a declared type with its array dimensions.
    fn shape(&mut self, ty: &ast::Type, dims: &[Dim]) -> R<Ty> {
        let mut t = match &ty.base {
            ast::Base::Named(n) => match self.lookup(n, ty.span)? {
                Val::StructType(t) => t,
                _ => {
                    let (lo, hi) = self.range(ty)?;
                    Ty::Int(lo, hi)
                }
            },
            ast::Base::Struct(_) => {
                return Err(crate::uppaal::parse::refuse(
                    self.el.file,
                    ty.span,
                    "E0806",
                    "a `struct` type written inside a function (declare it with `typedef`)",
                ));
            }
            _ => {
                let (lo, hi) = self.range(ty)?;
                Ty::Int(lo, hi)
            }
        };
        for d in dims.iter().rev() {
            let n = match d {
                Dim::Size(E::Name(n, sp)) if matches!(self.lookup(n, *sp), Ok(Val::Type(..))) => {
                    let Ok(Val::Type(lo, hi)) = self.lookup(n, *sp) else { unreachable!() };
                    hi - lo + 1
                }
                Dim::Size(e) => self.konst(e)?,
                Dim::Type(t) => {
                    let (lo, hi) = self.range(t)?;
                    hi - lo + 1
                }
            };
            if !(1..=100_000).contains(&n) {
                return Err(self.err(
                    "E0811",
                    ty.span,
                    format!("array size {n} is not in 1..100000"),
                    "size",
                ));
            }
            t = Ty::Arr(n as usize, Box::new(t));
        }
        Ok(t)
    }

    fn param(&mut self, q: &ast::Param) -> R<Param> {
        let dims: Vec<usize>;
        if let ast::Base::Clock = q.ty.base {
            dims =
                match self.shape(&ast::Type { base: ast::Base::Bool, ..q.ty.clone() }, &q.dims)? {
                    Ty::Int(..) => Vec::new(),
                    t => dims_of(&t),
                };
            self.refs += 1;
            self.names.push((q.name.clone(), Val::Clock(ClockPlace::Ref(self.refs - 1), dims)));
            return Ok(Param::Ref(self.refs - 1));
        }
        if let ast::Base::Chan { .. } | ast::Base::HybridClock | ast::Base::Void = q.ty.base {
            return Err(self.err(
                "E0806",
                q.span,
                "a channel parameter of a function run on the state",
                "parameter",
            ));
        }
        let ty = self.shape(&q.ty, &q.dims)?;
        if q.by_ref {
            self.refs += 1;
            self.names.push((q.name.clone(), Val::Data(Place::Ref(self.refs - 1), ty)));
            return Ok(Param::Ref(self.refs - 1));
        }
        let s = self.alloc(&q.name, &ty);
        let out = match ty {
            Ty::Int(..) => Param::Value(s),
            ref t => Param::Copy(s, t.size()),
        };
        self.names.push((q.name.clone(), Val::Data(Place::Slot(s), ty)));
        Ok(out)
    }

    fn block(&mut self, stmts: &[Stmt]) -> R<Vec<p::Stmt>> {
        let mark = self.names.len();
        let mut out = Vec::new();
        for s in stmts {
            self.stmt(s, &mut out)?;
        }
        self.names.truncate(mark);
        Ok(out)
    }

    fn body(&mut self, s: &Stmt) -> R<Vec<p::Stmt>> {
        self.block(std::slice::from_ref(s))
    }

    fn stmt(&mut self, s: &Stmt, out: &mut Vec<p::Stmt>) -> R<()> {
        match s {
            Stmt::Empty => {}
            Stmt::Expr(e) => out.push(p::Stmt::Do(self.effect(e)?)),
            Stmt::Block(b) => out.extend(self.block(b)?),
            Stmt::Local { ty, vars } => {
                if !matches!(
                    ty.base,
                    ast::Base::Int(_)
                        | ast::Base::Bool
                        | ast::Base::Named(_)
                        | ast::Base::Scalar(_)
                ) {
                    return Err(self.err(
                        "E0806",
                        ty.span,
                        "a local clock or channel is outside the subset",
                        "local",
                    ));
                }
                for v in vars {
                    let t = self.shape(ty, &v.dims)?;
                    let mut inits = Vec::new();
                    match &v.init {
                        None => inits.resize(t.size(), Term::Int(0)),
                        Some(Init::Expr(e)) if matches!(t, Ty::Int(..)) => {
                            inits.push(self.term(e)?)
                        }
                        Some(Init::Expr(e)) => {
                            let (pre, src) = self.aggregate(e, &t)?;
                            out.extend(pre.into_iter().map(p::Stmt::Do));
                            inits
                                .extend((0..t.size()).map(|k| Term::Load(elem(&src, k, t.size()))));
                        }
                        Some(i) => self.flatten(i, &mut inits)?,
                    }
                    if inits.len() != t.size() {
                        return Err(self.err(
                            "E0811",
                            v.span,
                            format!(
                                "the initialiser has {} values for {} elements",
                                inits.len(),
                                t.size()
                            ),
                            "initialiser",
                        ));
                    }
                    let s0 = self.alloc(&v.name, &t);
                    out.extend(
                        inits.into_iter().enumerate().map(|(k, i)| p::Stmt::Init(s0 + k, i)),
                    );
                    self.names.push((v.name.clone(), Val::Data(Place::Slot(s0), t)));
                }
            }
            Stmt::If(c, a, b, _) => {
                let c = self.term(c)?;
                let a = self.body(a)?;
                let b = match b {
                    Some(b) => self.body(b)?,
                    None => Vec::new(),
                };
                out.push(p::Stmt::If(c, a, b));
            }
            Stmt::For(init, cond, step, body, _) => {
                if let Some(i) = init {
                    out.push(p::Stmt::Do(self.term(i)?));
                }
                let cond = cond.as_ref().map(|c| self.term(c)).transpose()?;
                let step = step.as_ref().map(|c| self.term(c)).transpose()?;
                let body = self.body(body)?;
                out.push(p::Stmt::Loop { test_first: true, cond, body, step });
            }
            Stmt::ForRange(n, ty, body, _) => {
                let (lo, hi) = self.range(ty)?;
                let s = self.alloc(n, &Ty::Int(lo, hi));
                self.names.push((n.clone(), Val::Data(Place::Slot(s), Ty::Int(lo, hi))));
                let body = self.body(body)?;
                self.names.pop();
                out.push(p::Stmt::Range(s, lo, hi, body));
            }
            Stmt::While(c, body, _) | Stmt::DoWhile(body, c, _) => {
                let cond = Some(self.term(c)?);
                let body = self.body(body)?;
                let test_first = matches!(s, Stmt::While(..));
                out.push(p::Stmt::Loop { test_first, cond, body, step: None });
            }
            Stmt::Return(Some(e), _) if self.result.is_some() => {
                let (dst, t) = self.result.clone().expect("a struct returned");
                let (pre, src) = self.aggregate(e, &t)?;
                out.extend(pre.into_iter().map(p::Stmt::Do));
                out.push(p::Stmt::Do(Term::Seq(copy(&dst, &src, t.size()))));
                out.push(p::Stmt::Return(None));
            }
            Stmt::Return(e, _) => {
                out.push(p::Stmt::Return(e.as_ref().map(|e| self.term(e)).transpose()?))
            }
            Stmt::Break(_) => out.push(p::Stmt::Break),
            Stmt::Continue(_) => out.push(p::Stmt::Continue),
        }
        Ok(())
    }

    fn flatten(&mut self, i: &Init, out: &mut Vec<Term>) -> R<()> {
        match i {
            Init::Expr(e) => out.push(self.term(e)?),
            Init::List(items, _) => {
                for it in items {
                    self.flatten(it, out)?;
                }
            }
        }
        Ok(())
    }

    /// What an access (a name, an element, ...) stands for.
    fn access(&mut self, e: &E) -> R<Val> {
        match e {
            E::Name(n, sp) => self.lookup(n, *sp),
            E::Index(a, i, sp) => {
                let base = self.access(a)?;
                let index = self.term(i)?;
                self.index(base, index, *sp)
            }
            E::Field(a, f, sp) => {
                let base = self.access(a)?;
                self.field(base, f, *sp)
            }
            _ => Err(self.err("E0811", e.span(), "expected a variable", "not assignable")),
        }
    }

    /// A field, an element, ... of the struct a call returns (`mk(1).id`): the terms
    /// that make the call and what the access stands for; `None` for an access that
    /// names no call.
    fn of_call(&mut self, e: &E) -> R<Option<(Vec<Term>, Val)>> {
        Ok(match e {
            E::Call(..) => self.whole(e)?.map(|(pre, pl, t)| (pre, Val::Data(pl, t))),
            E::Field(a, f, sp) => match self.of_call(a)? {
                Some((pre, base)) => Some((pre, self.field(base, f, *sp)?)),
                None => None,
            },
            E::Index(a, i, sp) => match self.of_call(a)? {
                Some((pre, base)) => {
                    let index = self.term(i)?;
                    Some((pre, self.index(base, index, *sp)?))
                }
                None => None,
            },
            _ => None,
        })
    }

    /// The field `f` of the struct `base`.
    fn field(&mut self, base: Val, f: &str, sp: Sp) -> R<Val> {
        match base {
            Val::Fields(fs) => {
                fs.into_iter().find(|(n, _)| n == f).map(|(_, v)| v).ok_or_else(|| {
                    self.err("E0810", sp, format!("the struct has no field `{f}`"), "no such field")
                })
            }
            Val::Data(pl, t @ Ty::Struct(_)) => {
                let Ty::Struct(fs) = &t else { unreachable!() };
                let mut offset = 0;
                for (n, ft) in fs {
                    if n == f {
                        return Ok(Val::Data(elem(&pl, offset, t.size()), ft.clone()));
                    }
                    offset += ft.size();
                }
                Err(self.err(
                    "E0810",
                    sp,
                    format!("the struct has no field `{f}`"),
                    "no such field",
                ))
            }
            _ => Err(self.err(
                "E0811",
                sp,
                format!("`.{f}` of something that is not a struct"),
                "not a struct",
            )),
        }
    }

    fn index(&mut self, base: Val, index: Term, sp: Sp) -> R<Val> {
        let len = match &base {
            Val::Data(_, Ty::Arr(n, _)) => *n,
            Val::Consts(_, d, _) | Val::Clock(_, d) if !d.is_empty() => d[0],
            _ => {
                return Err(self.err(
                    "E0811",
                    sp,
                    "indexing something that is not an array",
                    "not an array",
                ));
            }
        };
        if let Some(k) = fold_int(&index).filter(|&k| k < 0 || k >= len as i64) {
            return Err(self.err(
                "E0815",
                sp,
                format!("index {k} is outside the array (size {len})"),
                "out of bounds",
            ));
        }
        let index = Box::new(index);
        Ok(match base {
            Val::Data(b, Ty::Arr(n, t)) => {
                Val::Data(Place::Elem { base: Box::new(b), index, len: n, stride: t.size() }, *t)
            }
            Val::Consts(vs, d, off) => {
                let stride: usize = d[1..].iter().product();
                let at = bin(BinOp::Add, off, bin(BinOp::Mul, *index, Term::Int(stride as i64)));
                Val::Consts(vs, d[1..].to_vec(), at)
            }
            Val::Clock(b, d) => {
                let stride = d[1..].iter().product();
                Val::Clock(
                    ClockPlace::Elem { base: Box::new(b), index, len: d[0], stride },
                    d[1..].to_vec(),
                )
            }
            _ => unreachable!("checked above"),
        })
    }

    fn read(&mut self, v: Val, sp: Sp) -> R<Term> {
        Ok(match v {
            Val::Data(pl, Ty::Int(..)) => Term::Load(pl),
            Val::Const(k) => Term::Int(k),
            Val::Consts(vs, d, off) if d.is_empty() => match fold_int(&off) {
                Some(k) => Term::Int(vs[k as usize]),
                None => Term::Table(vs.to_vec(), Box::new(off)),
            },
            Val::Clock(..) => {
                return Err(self.err(
                    "E0812",
                    sp,
                    "a clock is read as a value in a function (clock constraints belong in guards and invariants)",
                    "clock",
                ));
            }
            Val::Hybrid => {
                return Err(self.err(
                    "E0803",
                    sp,
                    "a hybrid clock is read by the symbolic semantics",
                    "hybrid clock",
                ));
            }
            _ => {
                return Err(self.err(
                    "E0811",
                    sp,
                    "this is not a value (an array, a type or a function)",
                    "not a value",
                ));
            }
        })
    }

    fn data_place(&mut self, l: &E) -> R<Place> {
        match self.access(l)? {
            Val::Data(pl, Ty::Int(..)) => Ok(pl),
            Val::Const(_) | Val::Consts(..) => {
                Err(self.err("E0811", l.span(), "assignment to a constant", "constant"))
            }
            _ => Err(self.err(
                "E0811",
                l.span(),
                "assignment to something that is not a variable",
                "not assignable",
            )),
        }
    }

    pub(super) fn term(&mut self, e: &E) -> R<Term> {
        Ok(match e {
            E::Int(k, _) => Term::Int(*k),
            E::Bool(b, _) => Term::Int(*b as i64),
            E::Name(..) | E::Index(..) | E::Field(..) => match self.of_call(e)? {
                // `mk(1).id`: the call, then the field of the struct it returned
                Some((mut pre, v)) => {
                    pre.push(self.read(v, e.span())?);
                    Term::Seq(pre)
                }
                None => {
                    let v = self.access(e)?;
                    self.read(v, e.span())?
                }
            },
            E::Rate(_, sp) => {
                return Err(self.err("E0803", *sp, "a clock rate `x'` in a function", "rate"));
            }
            E::Call(f, args, sp) => self.call(f, args, *sp)?,
            E::Unary(op, a, _) => {
                let a = Box::new(self.term(a)?);
                match op {
                    UnOp::Neg => Term::Neg(a),
                    UnOp::Not => Term::Not(a),
                    UnOp::Plus => *a,
                    UnOp::BitNot => bin(BinOp::Sub, Term::Neg(a), Term::Int(1)),
                }
            }
            E::Binary(op @ (A::Eq | A::Ne), a, b, sp) => match (self.whole(a), self.whole(b)) {
                (Ok(Some(x)), Ok(Some(y))) => self.compare(x, y, *op == A::Eq, *sp)?,
                (Ok(Some(_)), other) | (other, Ok(Some(_))) => {
                    other?;
                    return Err(self.el.mixed_comparison(*sp));
                }
                _ => self.binary(*op, a, b)?,
            },
            E::Binary(op, a, b, _) => self.binary(*op, a, b)?,
            E::Cond(c, a, b, _) => Term::Cond(
                Box::new(self.term(c)?),
                Box::new(self.term(a)?),
                Box::new(self.term(b)?),
            ),
            E::Assign(op, l, r, sp) => {
                let op = op.map(|o| binop(o).expect("the parser's compound assignments"));
                match self.access(l)? {
                    Val::Clock(c, d) if d.is_empty() && op.is_none() => {
                        let v = self.term(r)?;
                        if let Some(k) = fold_int(&v).filter(|&k| k < 0) {
                            return Err(self.err(
                                "E0820",
                                *sp,
                                format!("a clock cannot be reset to a negative value ({k})"),
                                "negative reset",
                            ));
                        }
                        Term::Reset(c, Box::new(v))
                    }
                    Val::Clock(..) => {
                        return Err(self.err(
                            "E0820",
                            *sp,
                            "a clock can only be assigned (`x = e`)",
                            "clock",
                        ));
                    }
                    // a hybrid clock's reset is for statistical model checking only
                    Val::Hybrid => self.term(r)?,
                    // a struct (or an array) assigned whole: scalar by scalar
                    Val::Data(pl, t @ (Ty::Struct(_) | Ty::Arr(..))) if op.is_none() => {
                        let (mut pre, src) = self.aggregate(r, &t)?;
                        pre.extend(copy(&pl, &src, t.size()));
                        Term::Seq(pre)
                    }
                    _ => {
                        let pl = self.data_place(l)?;
                        Term::Assign(pl, op, Box::new(self.term(r)?))
                    }
                }
            }
            E::Step(d, prefix, l, _) => Term::Step(self.data_place(l)?, *d, *prefix),
            E::Quant(q, n, ty, body, _) => {
                let (lo, hi) = self.range(ty)?;
                let s = self.alloc(n, &Ty::Int(lo, hi));
                self.names.push((n.clone(), Val::Data(Place::Slot(s), Ty::Int(lo, hi))));
                let b = self.term(body)?;
                self.names.pop();
                let op = match q {
                    ast::Quant::Forall => BinOp::And,
                    ast::Quant::Exists => BinOp::Or,
                    ast::Quant::Sum => BinOp::Add,
                };
                Term::Quant(op, s, lo, hi, Box::new(b))
            }
        })
    }

    /// `a op b` of scalars.
    fn binary(&mut self, op: A, a: &E, b: &E) -> R<Term> {
        let (x, y) = (self.term(a)?, self.term(b)?);
        Ok(match op {
            A::Imply => bin(BinOp::Or, Term::Not(Box::new(x)), y),
            A::Min | A::Max => Term::MinMax(op == A::Max, Box::new(x), Box::new(y)),
            op => bin(binop(op).expect("imply, <? and >? are above"), x, y),
        })
    }

    fn call(&mut self, f: &str, args: &[E], sp: Sp) -> R<Term> {
        if self.record_of_call(f, sp)?.is_some() {
            return Err(self.el.struct_as_number(f, sp));
        }
        let (pre, id, out) = self.call_parts(f, args, sp)?;
        let call = Term::Call(id, out);
        Ok(if pre.is_empty() { call } else { Term::Seq([pre, vec![call]].concat()) })
    }

    /// A call: the terms its arguments need first (calls returning structs passed
    /// by value), the function and its arguments.
    fn call_parts(&mut self, f: &str, args: &[E], sp: Sp) -> R<(Vec<Term>, FuncId, Vec<Arg>)> {
        let (id, func) = match self.lookup(f, sp)? {
            Val::Func(func, frame) => (self.el.compile_fn(&func, &frame)?, func),
            Val::Myself(id, func) => (id, func),
            _ => {
                return Err(self.err(
                    "E0811",
                    sp,
                    format!("`{f}` is not a function"),
                    "not a function",
                ));
            }
        };
        if args.len() != func.params.len() {
            return Err(self.err(
                "E0816",
                sp,
                format!("`{f}` takes {} arguments, {} given", func.params.len(), args.len()),
                "call",
            ));
        }
        let (mut pre, mut out) = (Vec::new(), Vec::new());
        for (q, a) in func.params.iter().zip(args) {
            if let (false, E::Call(..)) = (q.by_ref, a)
                && let Some((before, pl, t)) = self.whole(a)?
            {
                pre.extend(before);
                out.push(Arg::Copy(pl, t.size()));
                continue;
            }
            out.push(match (&q.ty.base, self.access(a)) {
                (ast::Base::Clock, Ok(Val::Clock(c, _))) => Arg::ClockRef(c),
                (ast::Base::Clock, _) => {
                    return Err(self.err(
                        "E0811",
                        a.span(),
                        "a clock parameter needs a clock",
                        "not a clock",
                    ));
                }
                (_, Ok(Val::Data(pl, _))) if q.by_ref => Arg::Ref(pl),
                (_, _) if q.by_ref => {
                    return Err(self.err(
                        "E0811",
                        a.span(),
                        "a reference parameter needs a variable",
                        "not a variable",
                    ));
                }
                (_, Ok(Val::Data(pl, t @ (Ty::Arr(..) | Ty::Struct(_))))) => {
                    Arg::Copy(pl, t.size())
                }
                _ => Arg::Value(self.term(a)?),
            });
        }
        Ok((pre, id, out))
    }
}
