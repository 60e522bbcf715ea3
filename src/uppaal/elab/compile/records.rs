//! Structs (and arrays) whole in functions run on the state: a struct compared
//! (`==`, `!=`), assigned or passed from a call that returns it, and returned. A
//! function returning a struct writes it through a reference its caller passes
//! after the arguments (to slots of the caller's frame), so the solver's calls
//! stay calls of scalars.

use super::comp::Comp;
use crate::ta::BinOp;
use crate::ta::program::{Arg, Place, Term};
use crate::uppaal::ast::{self, Expr as E, Func, Sp};
use crate::uppaal::elab::layout::{Ty, Val, bin, elem, same_layout};
use crate::uppaal::elab::types::{Frame, R, Sym};

/// A struct or an array whole: the terms that compute it (a call returning a
/// struct), its place and its shape.
pub(super) type Whole = (Vec<Term>, Place, Ty);

/// The shape of the struct `f` returns (`None` for other return types).
pub(super) fn returns_record(f: &Func, frame: &Frame) -> Option<Ty> {
    match &f.ret.base {
        ast::Base::Named(n) => match frame.get(n) {
            Some(Sym::Struct(s)) => Ty::of(s),
            _ => None,
        },
        _ => None,
    }
}

/// `dst = src`, scalar by scalar (`n` of them).
pub(super) fn copy(dst: &Place, src: &Place, n: usize) -> Vec<Term> {
    (0..n)
        .map(|k| Term::Assign(elem(dst, k, n), None, Box::new(Term::Load(elem(src, k, n)))))
        .collect()
}

impl Comp<'_> {
    /// A struct or array `e` of the shape `t` (the source of a copy): the terms
    /// that compute it and its place.
    pub(super) fn aggregate(&mut self, e: &E, t: &Ty) -> R<(Vec<Term>, Place)> {
        match self.whole(e)? {
            Some((pre, pl, u)) if u.size() == t.size() && same_layout(&u, t) => Ok((pre, pl)),
            _ => Err(self.el.unlike_assignment(e.span())),
        }
    }

    /// `e` when it is a struct or an array whole (a variable, an element, a field,
    /// a call returning a struct), `None` for a scalar.
    pub(super) fn whole(&mut self, e: &E) -> R<Option<Whole>> {
        match e {
            E::Name(..) | E::Index(..) | E::Field(..) => match self.access(e)? {
                Val::Data(pl, t @ (Ty::Arr(..) | Ty::Struct(_))) => Ok(Some((vec![], pl, t))),
                _ => Ok(None),
            },
            E::Call(f, args, sp) => {
                let Some(t) = self.record_of_call(f, *sp)? else { return Ok(None) };
                let (mut pre, id, mut args) = self.call_parts(f, args, *sp)?;
                let s = self.alloc(&format!("{f}()"), &t);
                args.push(Arg::Ref(Place::Slot(s)));
                pre.push(Term::Call(id, args));
                Ok(Some((pre, Place::Slot(s), t)))
            }
            // `c ? a : b` of structs: the one picked copied to slots of the frame
            E::Cond(c, a, b, sp) => {
                let cond = self.term(c)?;
                let (Some((pa, xa, ta)), Some((pb, xb, tb))) = (self.whole(a)?, self.whole(b)?)
                else {
                    return Ok(None);
                };
                if ta.size() != tb.size() || !same_layout(&ta, &tb) {
                    return Err(self.err(
                        "E0811",
                        *sp,
                        "the two values of `c ? a : b` have different types",
                        "different types",
                    ));
                }
                let s = self.alloc("(c ? a : b)", &ta);
                let n = ta.size();
                let pick = |mut pre: Vec<Term>, x: &Place| {
                    pre.extend(copy(&Place::Slot(s), x, n));
                    Term::Seq(pre)
                };
                let both =
                    Term::Cond(Box::new(cond), Box::new(pick(pa, &xa)), Box::new(pick(pb, &xb)));
                Ok(Some((vec![both], Place::Slot(s), ta)))
            }
            _ => Ok(None),
        }
    }

    /// An expression evaluated for its effect (a statement, an update): a call
    /// returning a struct is made and its struct dropped.
    pub(super) fn effect(&mut self, e: &E) -> R<Term> {
        if let E::Call(..) = e
            && let Some((pre, _, _)) = self.whole(e)?
        {
            return Ok(Term::Seq(pre));
        }
        self.term(e)
    }

    /// `a == b` (`eq`) or `a != b` for structs or arrays of the same shape.
    pub(super) fn compare(&mut self, a: Whole, b: Whole, eq: bool, sp: Sp) -> R<Term> {
        let ((mut pre, pa, ta), (pre_b, pb, tb)) = (a, b);
        if ta.size() != tb.size() || !same_layout(&ta, &tb) {
            return Err(self.el.unlike_comparison(sp));
        }
        let n = ta.size();
        let mut all = Term::Int(1);
        for k in 0..n {
            let e = bin(BinOp::Eq, Term::Load(elem(&pa, k, n)), Term::Load(elem(&pb, k, n)));
            all = bin(BinOp::And, all, e);
        }
        pre.extend(pre_b);
        pre.push(if eq { all } else { Term::Not(Box::new(all)) });
        Ok(Term::Seq(pre))
    }

    /// The shape of the struct the function `f` returns (`None` for other types).
    pub(super) fn record_of_call(&self, f: &str, sp: Sp) -> R<Option<Ty>> {
        Ok(match self.lookup(f, sp)? {
            Val::Func(func, frame) => returns_record(&func, &frame),
            Val::Myself(..) => self.result.clone().map(|(_, t)| t),
            _ => None,
        })
    }
}
