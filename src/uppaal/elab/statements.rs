//! The interpreter's function calls and statements: calls bound to their frames,
//! blocks, loops unrolled at load time, and `if`s on the state merged into conditions.

use super::fold::fold;
use super::interpreter::{Exec, FrameRef, Operand};
use super::types::{Place, R, Shape, Sym};
use crate::ta::{self, Expr};
use crate::uppaal::ast::{self, Dim, Expr as E, Init, Sp, Stmt};
use std::rc::Rc;

const MAX_STEPS: usize = 100_000;
const MAX_DEPTH: usize = 64;

impl Exec<'_> {
    /// A call: its value, or the struct it returns (slots of the call).
    pub(super) fn invoke(&mut self, f: &str, args: &[E], sp: Sp) -> R<Operand> {
        let sym = self.lookup(f, sp)?;
        let Sym::Func(func, frame) = sym.clone() else {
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
        if self.calling.iter().any(|(n, _)| n == f) {
            return Err(self.err(
                "E0814",
                sp,
                "a recursive call is run on the state, not at load time",
                "recursion",
            ));
        }
        if self.depth >= MAX_DEPTH {
            return Err(self.err(
                "E0814",
                sp,
                "functions call each other too deeply to be run at load time",
                "call",
            ));
        }
        self.tick(sp)?;
        let mut bound = Vec::new();
        for (p, a) in func.params.iter().zip(args) {
            let place =
                if p.by_ref || matches!(p.ty.base, ast::Base::Clock | ast::Base::Chan { .. }) {
                    self.place(a)?
                } else if !p.dims.is_empty() || self.struct_type(&p.ty)?.is_some() {
                    let src = self.whole(a)?;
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
            self.ret_place.take(),
        );
        self.base = self.names.len();
        self.names.extend(bound);
        self.frames.push(FrameRef::Frame(frame));
        self.calling.push((f.to_string(), sym));
        self.depth += 1;
        // a struct returned: slots of the call, zero until a `return` writes them
        let r = match self.struct_type(&func.ret) {
            Ok(Some(shape)) if shape.has_clock() => Err(self.err(
                "E0811",
                func.ret.span,
                "a function cannot return a struct with a clock field (UPPAAL's type checker refuses it too)",
                "return type",
            )),
            Ok(shape) => {
                self.ret_place = shape.map(|s| self.struct_local(&s, &mut std::iter::empty()));
                self.block(&func.body)
            }
            Err(d) => Err(d),
        };
        self.depth -= 1;
        self.calling.pop();
        self.frames.pop();
        let ret = std::mem::replace(&mut self.ret, saved.2);
        let whole = std::mem::replace(&mut self.ret_place, saved.4);
        self.done = saved.1;
        self.base = saved.0;
        self.names.truncate(saved.3);
        r?;
        Ok(match whole {
            Some(p) => Operand::Whole(p),
            None => Operand::Value(ret.unwrap_or(Expr::Int(0))),
        })
    }

    /// A by-value copy of an array or a struct into fresh local slots.
    fn copy(&mut self, p: &Place, sp: Sp) -> R<Place> {
        let mut locals = Vec::new();
        for q in p.leaves() {
            let v = self.read(&q, sp)?;
            self.slots.push(v);
            locals.push(Place::Local(self.slots.len() - 1));
        }
        Ok(p.rebuild(&mut locals.into_iter()))
    }

    /// The shape of a typedef'd struct type (`None` for other types; an inline
    /// `struct { ... }` in a function is refused: name it with a typedef).
    pub(super) fn struct_type(&self, ty: &ast::Type) -> R<Option<Rc<Shape>>> {
        match &ty.base {
            ast::Base::Named(n) => match self.lookup(n, ty.span)? {
                Sym::Struct(s) => Ok(Some(s)),
                _ => Ok(None),
            },
            ast::Base::Struct(_) => Err(crate::uppaal::parse::refuse(
                self.el.file,
                ty.span,
                "E0806",
                "a `struct` type written inside a function (declare it with `typedef`)",
            )),
            _ => Ok(None),
        }
    }

    /// A local of a struct shape, its scalars taken from `init` in order.
    fn struct_local(&mut self, shape: &Shape, init: &mut dyn Iterator<Item = Expr>) -> Place {
        match shape {
            // (a struct with a clock field is no local, nor a returned value: refused above)
            Shape::Scalar { .. } | Shape::Clock => {
                self.slots.push(init.next().unwrap_or(Expr::Int(0)));
                Place::Local(self.slots.len() - 1)
            }
            Shape::Arr(n, s) => Place::Arr((0..*n).map(|_| self.struct_local(s, init)).collect()),
            Shape::Struct(fs) => Place::Struct(
                fs.iter().map(|(f, s)| (f.clone(), self.struct_local(s, init))).collect(),
            ),
        }
    }

    /// The initial scalars of a struct local: none (zeros), a list, or a struct.
    fn struct_init(&mut self, shape: &Shape, init: Option<&Init>, sp: Sp) -> R<Vec<Expr>> {
        let vals = match init {
            None => vec![Expr::Int(0); shape.size()],
            Some(Init::Expr(e)) => {
                let src = self.whole(e)?;
                src.leaves().iter().map(|q| self.read(q, sp)).collect::<R<Vec<_>>>()?
            }
            Some(Init::List(..)) => {
                let mut out = Vec::new();
                self.flatten_init(init.expect("a list"), &mut out)?;
                out
            }
        };
        if vals.len() != shape.size() {
            return Err(self.err(
                "E0811",
                sp,
                format!("the initialiser has {} values for {} fields", vals.len(), shape.size()),
                "initialiser",
            ));
        }
        Ok(vals)
    }

    fn flatten_init(&mut self, i: &Init, out: &mut Vec<Expr>) -> R<()> {
        match i {
            Init::Expr(e) => out.push(fold(self.rv(e)?)),
            Init::List(items, _) => {
                for it in items {
                    self.flatten_init(it, out)?;
                }
            }
        }
        Ok(())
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
                format!("the function runs more than {MAX_STEPS} steps at load time"),
                "here",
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
                self.operand(e)?;
            }
            Stmt::Block(b) => self.block(b)?,
            Stmt::Local { ty, vars } if self.struct_type(ty)?.is_some() => {
                let shape = self.struct_type(ty)?.expect("a struct");
                if shape.has_clock() {
                    return Err(self.err(
                        "E0806",
                        ty.span,
                        "a local struct with a clock field (a local clock) is outside the subset",
                        "local",
                    ));
                }
                for v in vars {
                    let mut shape = (*shape).clone();
                    for n in self.local_sizes(&v.dims)?.into_iter().rev() {
                        shape = Shape::Arr(n, Box::new(shape));
                    }
                    let init = self.struct_init(&shape, v.init.as_ref(), v.span)?;
                    let p = self.struct_local(&shape, &mut init.into_iter());
                    self.bind(&v.name, p);
                }
            }
            Stmt::Local { ty, vars } => {
                for v in vars {
                    let sizes = self.local_sizes(&v.dims)?;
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
            Stmt::Break(sp) | Stmt::Continue(sp) => {
                return Err(self.err(
                    "E0814",
                    *sp,
                    "`break` and `continue` are run on the state, not at load time",
                    "here",
                ));
            }
            Stmt::Return(Some(e), sp) if self.ret_place.is_some() => {
                let src = self.whole(e)?;
                let dst = self.ret_place.clone().expect("a struct returned");
                self.assign_aggregate(&dst, &src, *sp)?;
                self.done = Expr::Bool(true);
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

    /// The sizes of a local array's dimensions (constants, or bounded types).
    fn local_sizes(&mut self, dims: &[Dim]) -> R<Vec<usize>> {
        let mut out = Vec::new();
        for d in dims {
            out.push(match d {
                Dim::Size(e) => match fold(self.rv(e)?) {
                    Expr::Int(k) if k > 0 => k as usize,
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
                    (hi - lo + 1) as usize
                }
            });
        }
        Ok(out)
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
}
