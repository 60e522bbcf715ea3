//! UPPAAL's rules for scalar sets (`typedef scalar[N] T;`), checked on the syntax
//! tree before elaboration. A scalar is an unordered value of its set: it may be
//! assigned (from a scalar of the same set), compared with `==` and `!=` (with one
//! of the same set), used as an index of an array indexed by its set (`int a[T]`)
//! and passed to a parameter of its set; it is not a number (no arithmetic, no
//! `<`, no conversion to or from `int`). Selects, quantifiers, `for (i : T)` and
//! template parameters range over a set. The elaborator reads a set of `N`
//! elements as the values `0..N-1` (`int[0,N-1]`); these rules are what keeps a
//! model's answers the same under every renaming of a set's elements, which is
//! why UPPAAL may reduce its state space by symmetry (tgac explores it whole).

use crate::diagnostic::Diagnostic;
use crate::source::{FileId, Span};
use crate::uppaal::ast::{self, BinOp as A, Decl, Dim, Expr as E, Init, Sp, Stmt};
use crate::uppaal::model::Model;
use std::collections::HashMap;
use std::rc::Rc;

type R<T> = Result<T, Diagnostic>;

/// The type of an expression as far as scalar sets go.
#[derive(Clone, Debug, PartialEq)]
enum T {
    /// An integer or a boolean.
    Num,
    /// An element of the scalar set with this index.
    Scalar(usize),
    /// An array of elements, indexed by a scalar set (`Some`) or by integers.
    Arr(Box<T>, Option<usize>),
    Rec(Rc<Vec<(String, T)>>),
    /// Clocks, channels, processes, what this check does not follow.
    Other,
}

#[derive(Clone, Debug)]
enum Entry {
    Var(T),
    Type(T),
    Func(T, Vec<T>),
}

struct Check {
    file: FileId,
    /// The name of each scalar set (its typedef's, or `scalar[N]`).
    sets: Vec<String>,
    scopes: Vec<HashMap<String, Entry>>,
}

/// Checks the model's use of scalar sets (nothing to check without them).
pub(super) fn check(file: FileId, m: &Model) -> R<()> {
    let mut c = Check { file, sets: Vec::new(), scopes: vec![HashMap::new()] };
    for d in &m.globals {
        c.decl(d)?;
    }
    let mut templates = HashMap::new();
    for t in &m.templates {
        c.scopes.push(HashMap::new());
        let params = t.params.iter().map(|p| c.param(p)).collect::<Vec<_>>();
        for d in &t.decls {
            c.decl(d)?;
        }
        for l in &t.locations {
            if let Some(i) = &l.invariant {
                c.cond(i)?;
            }
        }
        for tr in &t.edges {
            c.scopes.push(HashMap::new());
            for s in &tr.select {
                let ty = c.ty(&s.ty);
                c.bind(&s.name, Entry::Var(ty));
            }
            if let Some(g) = &tr.guard {
                c.cond(g)?;
            }
            if let Some((ch, _)) = &tr.sync {
                c.ex(ch)?;
            }
            for a in &tr.assign {
                c.ex(a)?;
            }
            c.scopes.pop();
        }
        c.scopes.pop();
        templates.insert(t.name.clone(), params);
    }
    for d in &m.system {
        if let Decl::Instance { template, args, .. } = d
            && let Some(ps) = templates.get(template)
        {
            for (p, a) in ps.iter().zip(args) {
                let ta = c.ex(a)?;
                c.assignable(p, &ta, a.span())?;
            }
        }
    }
    for q in &m.queries {
        c.file = q.file;
        c.query(&q.query.kind)?;
    }
    Ok(())
}

impl Check {
    fn err(&self, sp: Sp, msg: String, label: &str) -> Diagnostic {
        Diagnostic::error("E0811", msg)
            .at(Span::new(self.file, sp.0, sp.1), label.to_string())
            .note("a scalar of a scalar set (`scalar[N]`) is assigned, compared with `==` and `!=`, used as an index of an array indexed by its set and passed to a parameter of its set; it is no number (as in UPPAAL)")
    }

    fn bind(&mut self, n: &str, e: Entry) {
        self.scopes.last_mut().expect("a scope").insert(n.to_string(), e);
    }

    fn lookup(&self, n: &str) -> Option<&Entry> {
        self.scopes.iter().rev().find_map(|s| s.get(n))
    }

    fn set_name(&self, t: &T) -> String {
        match t {
            T::Scalar(s) => format!("`{}`", self.sets[*s]),
            T::Num => "a number".to_string(),
            _ => "a value".to_string(),
        }
    }

    /// The type a declaration's type names (each `scalar[N]` written is a set of
    /// its own; a typedef names one).
    fn ty(&mut self, t: &ast::Type) -> T {
        match &t.base {
            ast::Base::Int(_) | ast::Base::Bool => T::Num,
            ast::Base::Scalar(_) => {
                self.sets.push("scalar[...]".to_string());
                T::Scalar(self.sets.len() - 1)
            }
            ast::Base::Named(n) => match self.lookup(n) {
                Some(Entry::Type(t)) => t.clone(),
                _ => T::Other,
            },
            ast::Base::Struct(fields) => {
                let fs = fields
                    .iter()
                    .map(|f| {
                        let base = self.ty(&f.ty);
                        (f.name.clone(), self.dims(base, &f.dims))
                    })
                    .collect();
                T::Rec(Rc::new(fs))
            }
            _ => T::Other,
        }
    }

    /// `base` with the array dimensions `dims` (outermost first).
    fn dims(&mut self, base: T, dims: &[Dim]) -> T {
        let mut t = base;
        for d in dims.iter().rev() {
            let set = match d {
                Dim::Size(E::Name(n, _)) => match self.lookup(n) {
                    Some(Entry::Type(T::Scalar(s))) => Some(*s),
                    _ => None,
                },
                Dim::Type(ty) => match self.ty(ty) {
                    T::Scalar(s) => Some(s),
                    _ => None,
                },
                Dim::Size(_) => None,
            };
            t = T::Arr(Box::new(t), set);
        }
        t
    }

    fn param(&mut self, p: &ast::Param) -> T {
        let base = self.ty(&p.ty);
        let t = self.dims(base, &p.dims);
        self.bind(&p.name, Entry::Var(t.clone()));
        t
    }

    fn decl(&mut self, d: &Decl) -> R<()> {
        match d {
            Decl::Typedef { ty, name, .. } => {
                let t = self.ty(ty);
                if let (T::Scalar(s), ast::Base::Scalar(_)) = (&t, &ty.base) {
                    self.sets[*s] = name.clone();
                }
                self.bind(name, Entry::Type(t));
            }
            Decl::Var { ty, vars } => {
                let base = self.ty(ty);
                for v in vars {
                    let t = self.dims(base.clone(), &v.dims);
                    if let Some(i) = &v.init {
                        self.init(&t, i)?;
                    }
                    self.bind(&v.name, Entry::Var(t));
                }
            }
            Decl::Func(f) => {
                let ret = self.ty(&f.ret);
                self.scopes.push(HashMap::new());
                let params = f.params.iter().map(|p| self.param(p)).collect::<Vec<_>>();
                let entry = Entry::Func(ret.clone(), params);
                let outer = self.scopes.len() - 2;
                self.scopes[outer].insert(f.name.clone(), entry);
                let r = f.body.iter().try_for_each(|s| self.stmt(s, &ret));
                self.scopes.pop();
                r?;
            }
            Decl::Instance { .. } | Decl::System { .. } => {}
        }
        Ok(())
    }

    fn init(&mut self, t: &T, i: &Init) -> R<()> {
        match (t, i) {
            (_, Init::Expr(e)) => {
                let te = self.ex(e)?;
                self.assignable(t, &te, e.span())
            }
            (T::Arr(el, _), Init::List(items, _)) => {
                items.iter().try_for_each(|i| self.init(el, i))
            }
            (T::Rec(fs), Init::List(items, _)) => {
                fs.iter().zip(items).try_for_each(|((_, ft), i)| self.init(ft, i))
            }
            (_, Init::List(..)) => Ok(()),
        }
    }

    fn stmt(&mut self, s: &Stmt, ret: &T) -> R<()> {
        match s {
            Stmt::Local { ty, vars } => {
                self.decl(&Decl::Var { ty: ty.clone(), vars: vars.clone() })
            }
            Stmt::Expr(e) => self.ex(e).map(drop),
            Stmt::Block(b) => {
                self.scopes.push(HashMap::new());
                let r = b.iter().try_for_each(|s| self.stmt(s, ret));
                self.scopes.pop();
                r
            }
            Stmt::If(c, a, b, _) => {
                self.cond(c)?;
                self.stmt(a, ret)?;
                b.as_ref().map_or(Ok(()), |b| self.stmt(b, ret))
            }
            Stmt::For(init, c, step, body, _) => {
                for e in [init, step].into_iter().flatten() {
                    self.ex(e)?;
                }
                if let Some(c) = c {
                    self.cond(c)?;
                }
                self.stmt(body, ret)
            }
            Stmt::ForRange(n, ty, body, _) => {
                self.scopes.push(HashMap::new());
                let t = self.ty(ty);
                self.bind(n, Entry::Var(t));
                let r = self.stmt(body, ret);
                self.scopes.pop();
                r
            }
            Stmt::While(c, body, _) | Stmt::DoWhile(body, c, _) => {
                self.cond(c)?;
                self.stmt(body, ret)
            }
            Stmt::Return(Some(e), _) => {
                let t = self.ex(e)?;
                self.assignable(ret, &t, e.span())
            }
            Stmt::Return(None, _) | Stmt::Break(_) | Stmt::Continue(_) | Stmt::Empty => Ok(()),
        }
    }

    fn query(&mut self, k: &ast::QueryKind) -> R<()> {
        use ast::QueryKind as K;
        match k {
            K::Eventually(p) | K::Always(p) | K::Reachable(p) | K::Possibly(p) => self.cond(p),
            K::Until(p, q) | K::WeakUntil(p, q) => {
                self.cond(p)?;
                self.cond(q)
            }
            K::Statistical(_) => Ok(()),
        }
    }

    /// A condition (a guard, an invariant, a loop's test): no scalar.
    fn cond(&mut self, e: &E) -> R<()> {
        let t = self.ex(e)?;
        self.number(&t, e.span())
    }

    fn number(&self, t: &T, sp: Sp) -> R<()> {
        match t {
            T::Scalar(_) => Err(self.err(
                sp,
                format!("a scalar of {} used as a number", self.set_name(t)),
                "a scalar",
            )),
            _ => Ok(()),
        }
    }

    /// Whether a value of type `src` may go where `dst` is expected (an assignment,
    /// an argument, a returned value, an index).
    fn assignable(&self, dst: &T, src: &T, sp: Sp) -> R<()> {
        match (dst, src) {
            (T::Scalar(a), T::Scalar(b)) if a == b => Ok(()),
            (T::Scalar(_), T::Scalar(_) | T::Num) => Err(self.err(
                sp,
                format!(
                    "{} where a scalar of {} is expected",
                    self.set_name(src),
                    self.set_name(dst)
                ),
                "not of this scalar set",
            )),
            (T::Num, T::Scalar(_)) => self.number(src, sp),
            _ => Ok(()),
        }
    }

    fn ex(&mut self, e: &E) -> R<T> {
        Ok(match e {
            E::Int(..) | E::Bool(..) => T::Num,
            E::Name(n, _) => match self.lookup(n) {
                Some(Entry::Var(t)) => t.clone(),
                _ => T::Other,
            },
            E::Index(a, i, _) => {
                let (ta, ti) = (self.ex(a)?, self.ex(i)?);
                match ta {
                    T::Arr(el, Some(s)) => {
                        self.assignable(&T::Scalar(s), &ti, i.span())?;
                        *el
                    }
                    T::Arr(el, None) => {
                        self.number(&ti, i.span())?;
                        *el
                    }
                    _ => T::Other,
                }
            }
            E::Field(a, f, _) => match self.ex(a)? {
                T::Rec(fs) => fs.iter().find(|(n, _)| n == f).map_or(T::Other, |(_, t)| t.clone()),
                _ => T::Other,
            },
            E::Call(f, args, _) => {
                let sig = match self.lookup(f) {
                    Some(Entry::Func(r, ps)) => Some((r.clone(), ps.clone())),
                    _ => None,
                };
                let mut ts = Vec::new();
                for a in args {
                    ts.push(self.ex(a)?);
                }
                match sig {
                    Some((r, ps)) => {
                        for ((p, t), a) in ps.iter().zip(&ts).zip(args) {
                            self.assignable(p, t, a.span())?;
                        }
                        r
                    }
                    None => T::Other,
                }
            }
            E::Unary(_, a, _) | E::Step(_, _, a, _) => {
                let t = self.ex(a)?;
                self.number(&t, a.span())?;
                T::Num
            }
            E::Binary(op, a, b, sp) => {
                let (ta, tb) = (self.ex(a)?, self.ex(b)?);
                match op {
                    A::Eq | A::Ne => self.same_set(&ta, &tb, *sp)?,
                    _ => {
                        self.number(&ta, a.span())?;
                        self.number(&tb, b.span())?;
                    }
                }
                T::Num
            }
            E::Cond(c, a, b, sp) => {
                self.cond(c)?;
                let (ta, tb) = (self.ex(a)?, self.ex(b)?);
                self.same_set(&ta, &tb, *sp)?;
                ta
            }
            E::Assign(op, l, r, sp) => {
                let (tl, tr) = (self.ex(l)?, self.ex(r)?);
                match op {
                    None => self.assignable(&tl, &tr, *sp)?,
                    Some(_) => {
                        self.number(&tl, l.span())?;
                        self.number(&tr, r.span())?;
                    }
                }
                tl
            }
            E::Quant(_, n, ty, body, _) => {
                self.scopes.push(HashMap::new());
                let t = self.ty(ty);
                self.bind(n, Entry::Var(t));
                let r = self.cond(body);
                self.scopes.pop();
                r?;
                T::Num
            }
            E::Rate(..) => T::Other,
        })
    }

    /// Operands of `==`, `!=` or `c ? a : b`: two scalars of one set, or no scalar.
    fn same_set(&self, a: &T, b: &T, sp: Sp) -> R<()> {
        match (a, b) {
            (T::Scalar(x), T::Scalar(y)) if x != y => Err(self.err(
                sp,
                format!("scalars of {} and {} compared", self.set_name(a), self.set_name(b)),
                "different scalar sets",
            )),
            (T::Scalar(_), T::Num) | (T::Num, T::Scalar(_)) => Err(self.err(
                sp,
                "a scalar compared with a number".to_string(),
                "a scalar and a number",
            )),
            _ => Ok(()),
        }
    }
}
