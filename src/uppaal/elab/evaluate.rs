//! The interpreter's expressions: values over the state before the edge, bounded
//! ranges, clock atoms of guards and invariants, and the channels a synchronisation names.

use super::fold::{binary, flip, fold};
use super::interpreter::{Exec, Operand};
use super::types::{Place, R, Sym};
use crate::ta::{self, BinOp, ClockAtom, Expr, Rel};
use crate::uppaal::ast::{self, BinOp as A, Expr as E, Sp, UnOp};

impl Exec<'_> {
    pub(super) fn rv(&mut self, e: &E) -> R<Expr> {
        Ok(match e {
            E::Rate(_, sp) => {
                return Err(self.err(
                    "E0803",
                    *sp,
                    "a clock rate `x'` may appear only in an invariant's conjunct `x' == e` (ignored: it is for statistical model checking)",
                    "rate",
                ));
            }
            E::Int(k, _) => Expr::Int(*k),
            E::Bool(b, _) => Expr::Bool(*b),
            E::Name(..) | E::Index(..) | E::Field(..) => {
                let p = self.place(e)?;
                self.read(&p, e.span())?
            }
            E::Call(f, args, sp) => match self.invoke(f, args, *sp)? {
                Operand::Value(v) => v,
                Operand::Whole(_) => return Err(self.el.struct_as_number(f, *sp)),
            },
            E::Unary(op, a, _) => {
                let a = self.rv(a)?;
                match op {
                    UnOp::Neg => Expr::Neg(Box::new(a)),
                    UnOp::Not => Expr::Not(Box::new(a)),
                    UnOp::Plus => a,
                    UnOp::BitNot => Expr::bin(BinOp::Sub, Expr::Neg(Box::new(a)), Expr::Int(1)),
                }
            }
            E::Binary(op @ (A::Eq | A::Ne), a, b, sp) => {
                match (self.operand(a)?, self.operand(b)?) {
                    (Operand::Value(x), Operand::Value(y)) => binary(*op, x, y),
                    (Operand::Whole(p), Operand::Whole(q)) => {
                        let eq = self.equal(&p, &q, *sp)?;
                        if *op == A::Eq { eq } else { fold(Expr::Not(Box::new(eq))) }
                    }
                    _ => return Err(self.el.mixed_comparison(*sp)),
                }
            }
            E::Binary(op, a, b, _) => {
                let (x, y) = (self.rv(a)?, self.rv(b)?);
                binary(*op, x, y)
            }
            E::Cond(c, a, b, _) => {
                let c = fold(self.rv(c)?);
                match c {
                    Expr::Bool(k) => return if k { self.rv(a) } else { self.rv(b) },
                    Expr::Int(k) => return if k != 0 { self.rv(a) } else { self.rv(b) },
                    c => Expr::Cond(Box::new(c), Box::new(self.rv(a)?), Box::new(self.rv(b)?)),
                }
            }
            E::Assign(None, l, r, sp) if self.place(l)?.is_aggregate() => {
                let dst = self.place(l)?;
                let src = self.whole(r)?;
                self.assign_aggregate(&dst, &src, *sp)?;
                Expr::Int(0)
            }
            E::Assign(op, l, r, sp) => {
                let p = self.place(l)?;
                let v = self.rv(r)?;
                let v = match op {
                    None => v,
                    Some(op) => binary(*op, self.read(&p, *sp)?, v),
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

    /// `e` as an operand of `==`/`!=` (or a `return`): a value, or a struct or an
    /// array whole (a variable, an element, a field, a call returning a struct).
    pub(super) fn operand(&mut self, e: &E) -> R<Operand> {
        match e {
            E::Name(..) | E::Index(..) | E::Field(..) => {
                let p = self.place(e)?;
                if p.is_aggregate() {
                    return Ok(Operand::Whole(p));
                }
                Ok(Operand::Value(self.read(&p, e.span())?))
            }
            E::Call(f, args, sp) => self.invoke(f, args, *sp),
            E::Cond(c, a, b, sp) => match fold(self.rv(c)?) {
                Expr::Int(k) => self.operand(if k != 0 { a } else { b }),
                Expr::Bool(k) => self.operand(if k { a } else { b }),
                c => match (self.operand(a)?, self.operand(b)?) {
                    (Operand::Value(x), Operand::Value(y)) => {
                        Ok(Operand::Value(Expr::Cond(Box::new(c), Box::new(x), Box::new(y))))
                    }
                    // the struct picked on the state: element 0 when `c` holds
                    (Operand::Whole(p), Operand::Whole(q)) if p.same_shape(&q) => {
                        let pick =
                            Expr::Cond(Box::new(c), Box::new(Expr::Int(0)), Box::new(Expr::Int(1)));
                        Ok(Operand::Whole(Place::Dyn(pick, vec![p, q])))
                    }
                    _ => Err(self.err(
                        "E0811",
                        *sp,
                        "the two values of `c ? a : b` have different types",
                        "different types",
                    )),
                },
            },
            _ => Ok(Operand::Value(self.rv(e)?)),
        }
    }

    /// `e`, which must be a struct or an array whole (the source of an assignment,
    /// an initialiser, a copy).
    pub(super) fn whole(&mut self, e: &E) -> R<Place> {
        match self.operand(e)? {
            Operand::Whole(p) => Ok(p),
            Operand::Value(_) => Err(self.el.unlike_assignment(e.span())),
        }
    }

    /// `p == q` for structs (or arrays) of the same type: every scalar equal. As in
    /// UPPAAL, the types must be the same: fields, sizes, and the ranges of the
    /// fields (of two variables).
    fn equal(&mut self, p: &Place, q: &Place, sp: Sp) -> R<Expr> {
        let (a, b) = (p.leaves(), q.leaves());
        let range = |x: &Place| match x {
            Place::Var(v) => Some(self.el.net.vars[*v].kind),
            _ => None,
        };
        let same_ranges = a.iter().zip(&b).all(|(x, y)| match (range(x), range(y)) {
            (Some(r), Some(s)) => r == s,
            _ => true,
        });
        if a.len() != b.len() || !p.same_shape(q) || !same_ranges {
            return Err(self.el.unlike_comparison(sp));
        }
        let mut all = Expr::Bool(true);
        for (x, y) in a.iter().zip(&b) {
            let eq = Expr::bin(BinOp::Eq, self.read(x, sp)?, self.read(y, sp)?);
            all = fold(Expr::bin(BinOp::And, all, eq));
        }
        Ok(all)
    }

    /// `dst = src` for structs (and arrays) of the same shape: every scalar of `src`
    /// is read before any is written.
    pub(super) fn assign_aggregate(&mut self, dst: &Place, src: &Place, sp: Sp) -> R<()> {
        let (d, s) = (dst.leaves(), src.leaves());
        let same = d.len() == s.len() && src.is_aggregate() && dst.same_shape(src);
        if !same {
            return Err(self.err(
                "E0811",
                sp,
                "an assignment between values of different types",
                "different types",
            ));
        }
        let vals = s.iter().map(|q| self.read(q, sp)).collect::<R<Vec<_>>>()?;
        for (q, v) in d.iter().zip(vals) {
            self.write(q, v, sp)?;
        }
        Ok(())
    }

    pub(super) fn range(&mut self, ty: &ast::Type, sp: Sp) -> R<(i64, i64)> {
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
            ast::Base::Scalar(n) => match fold(self.rv(n)?) {
                Expr::Int(k) if k > 0 => Some((0, k - 1)),
                _ => None,
            },
            _ => None,
        };
        range
            .filter(|(a, b)| b - a < 100_000)
            .ok_or_else(|| self.err("E0811", sp, "expected a bounded integer type", "unbounded"))
    }

    /// A clock atom `x ~ c`, `c ~ x`, `x - y ~ c` (`None` when `e` reads no clock).
    pub(super) fn clock_atom(&mut self, e: &E) -> R<Option<ClockAtom>> {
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
    pub(super) fn channels(&mut self, ch: &E) -> R<Vec<(Option<Expr>, ta::ChanId)>> {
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
}
