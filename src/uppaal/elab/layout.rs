//! The data of compiled functions: the shape of a value ([`Ty`]: scalars, arrays,
//! structs laid out one scalar after the other), what a name stands for while
//! compiling ([`Val`]), the elaborator's places as such values, and small helpers
//! on terms (constant folding, field and element addresses, operators).

use super::types::{Elab, Frame, Place as EPlace, R, Shape};
use crate::ta::program::{ClockPlace, FuncId, Place, Term};
use crate::ta::{BinOp, Expr, VarKind};
use crate::uppaal::ast::{Func, Sp};
use std::rc::Rc;

/// The shape of data: a scalar with its range, an array of `n` elements, or a
/// struct (its fields laid out one after the other).
#[derive(Clone, Debug, PartialEq)]
pub(super) enum Ty {
    Int(i64, i64),
    Arr(usize, Box<Ty>),
    Struct(Vec<(String, Ty)>),
}

impl Ty {
    pub(super) fn size(&self) -> usize {
        match self {
            Ty::Int(..) => 1,
            Ty::Arr(n, t) => n * t.size(),
            Ty::Struct(fs) => fs.iter().map(|(_, t)| t.size()).sum(),
        }
    }

    /// The layout of a struct type's data (`None` when it has a clock field: its
    /// clocks are no data).
    pub(super) fn of(s: &Shape) -> Option<Ty> {
        Some(match s {
            Shape::Scalar { lo, hi, .. } => Ty::Int(*lo, *hi),
            Shape::Clock => return None,
            Shape::Arr(n, s) => Ty::Arr(*n, Box::new(Ty::of(s)?)),
            Shape::Struct(fs) => Ty::Struct(
                fs.iter().map(|(f, s)| Some((f.clone(), Ty::of(s)?))).collect::<Option<_>>()?,
            ),
        })
    }
}

/// What a name or an access stands for while compiling.
#[derive(Clone, Debug)]
pub(super) enum Val {
    Data(Place, Ty),
    Const(i64),
    /// A constant array (flattened), its remaining dimensions and the offset so far.
    Consts(Rc<Vec<i64>>, Vec<usize>, Term),
    /// A clock or a clock array (its dimensions).
    Clock(ClockPlace, Vec<usize>),
    Hybrid,
    Func(Rc<Func>, Rc<Frame>),
    /// The function being compiled (a recursive call).
    Myself(FuncId, Rc<Func>),
    Type(i64, i64),
    /// A typedef of a struct.
    StructType(Ty),
    /// A struct with a clock field, field by field (its clocks and data are not
    /// laid out one after the other).
    Fields(Vec<(String, Val)>),
}

/// The value of a place of the elaborator (a global or a process's variable,
/// constant, clock, or an array of them).
pub(super) fn from_place(el: &Elab, pl: &EPlace, sp: Sp) -> R<Val> {
    Ok(match pl {
        EPlace::Var(v) => {
            let (lo, hi) = match el.net.vars[*v].kind {
                VarKind::Int { min, max } => (min, max),
                VarKind::Bool => (0, 1),
            };
            Val::Data(Place::Var(*v), Ty::Int(lo, hi))
        }
        EPlace::Const(k) => Val::Const(*k),
        EPlace::Clock(c) => Val::Clock(ClockPlace::Clock(*c), Vec::new()),
        EPlace::Hybrid(_) => Val::Hybrid,
        EPlace::Arr(es) => array(el, es, sp)?,
        EPlace::Struct(fs) => record(el, fs, sp)?,
        _ => return Err(el.err("E0811", sp, "this name cannot be used in a function", "here")),
    })
}

/// A struct of the elaborator's places as one value: its fields must be laid out
/// one after the other (as declarations lay them).
pub(super) fn record(el: &Elab, fs: &[(String, EPlace)], sp: Sp) -> R<Val> {
    let leaves = EPlace::Struct(fs.to_vec()).leaves();
    if leaves.iter().any(|l| matches!(l, EPlace::Clock(_))) {
        let fields = fs.iter().map(|(f, q)| Ok((f.clone(), from_place(el, q, sp)?)));
        return Ok(Val::Fields(fields.collect::<R<_>>()?));
    }
    let mut fields = Vec::new();
    let mut first = None;
    for (f, q) in fs {
        match from_place(el, q, sp)? {
            Val::Data(Place::Var(b), t) => {
                let at = first.get_or_insert(b);
                let offset: usize = fields.iter().map(|(_, t): &(String, Ty)| t.size()).sum();
                if b != *at + offset {
                    return Err(el.err(
                        "E0811",
                        sp,
                        "this struct cannot be used in a function",
                        "struct",
                    ));
                }
                fields.push((f.clone(), t));
            }
            _ => {
                return Err(crate::uppaal::parse::refuse(
                    el.file,
                    sp,
                    "E0806",
                    "a constant struct in a function run on the state",
                ));
            }
        }
    }
    let b = first.ok_or_else(|| el.err("E0811", sp, "an empty struct", "struct"))?;
    Ok(Val::Data(Place::Var(b), Ty::Struct(fields)))
}

/// An array of the elaborator's places as one value: its elements must be laid out
/// one after the other (as declarations lay them).
pub(super) fn array(el: &Elab, es: &[EPlace], sp: Sp) -> R<Val> {
    let vals = es.iter().map(|q| from_place(el, q, sp)).collect::<R<Vec<_>>>()?;
    let n = vals.len();
    let bad = || el.err("E0811", sp, "this array cannot be used in a function", "array");
    Ok(match &vals[0] {
        Val::Data(Place::Var(b), t) => {
            let ok = vals.iter().enumerate().all(|(k, v)| {
                matches!(v, Val::Data(Place::Var(x), u) if *x == b + k * t.size() && u == t)
            });
            if !ok {
                return Err(bad());
            }
            Val::Data(Place::Var(*b), Ty::Arr(n, Box::new(t.clone())))
        }
        Val::Const(_) | Val::Consts(..) => {
            let mut flat = Vec::new();
            let mut dims = Vec::new();
            for v in &vals {
                match v {
                    Val::Const(k) => flat.push(*k),
                    Val::Consts(vs, d, _) => {
                        flat.extend(vs.iter());
                        dims = d.clone();
                    }
                    _ => return Err(bad()),
                }
            }
            Val::Consts(Rc::new(flat), [vec![n], dims].concat(), Term::Int(0))
        }
        Val::Clock(ClockPlace::Clock(c0), d) => {
            let size: usize = d.iter().product();
            let ok = vals.iter().enumerate().all(|(k, v)| {
                matches!(v, Val::Clock(ClockPlace::Clock(x), e) if *x == c0 + k * size && e == d)
            });
            if !ok {
                return Err(bad());
            }
            Val::Clock(ClockPlace::Clock(*c0), [vec![n], d.clone()].concat())
        }
        Val::Hybrid => Val::Hybrid,
        Val::Fields(_) => {
            return Err(crate::uppaal::parse::refuse(
                el.file,
                sp,
                "E0806",
                "an array of structs with clock fields in a function run on the state",
            ));
        }
        _ => return Err(bad()),
    })
}

pub(super) fn fold_int(t: &Term) -> Option<i64> {
    match t {
        Term::Int(k) => Some(*k),
        Term::Neg(a) => fold_int(a)?.checked_neg(),
        Term::Bin(op, a, b) => {
            let e = Expr::bin(*op, Expr::Int(fold_int(a)?), Expr::Int(fold_int(b)?));
            crate::solver::semantics::eval(&e, &[]).ok()
        }
        _ => None,
    }
}

pub(super) fn bin(op: BinOp, a: Term, b: Term) -> Term {
    Term::Bin(op, Box::new(a), Box::new(b))
}

pub(super) fn dims_of(t: &Ty) -> Vec<usize> {
    match t {
        Ty::Int(..) | Ty::Struct(_) => Vec::new(),
        Ty::Arr(n, t) => [vec![*n], dims_of(t)].concat(),
    }
}

/// The scalar at `offset` (of `len`) of the data at `base`.
pub(super) fn elem(base: &Place, offset: usize, len: usize) -> Place {
    Place::Elem {
        base: Box::new(base.clone()),
        index: Box::new(Term::Int(offset as i64)),
        len,
        stride: 1,
    }
}

/// Whether two shapes have the same fields and array sizes (ranges may differ).
pub(super) fn same_layout(a: &Ty, b: &Ty) -> bool {
    match (a, b) {
        (Ty::Int(..), Ty::Int(..)) => true,
        (Ty::Arr(n, x), Ty::Arr(m, y)) => n == m && same_layout(x, y),
        (Ty::Struct(x), Ty::Struct(y)) => {
            x.len() == y.len()
                && x.iter().zip(y).all(|((f, s), (g, t))| f == g && same_layout(s, t))
        }
        _ => false,
    }
}
