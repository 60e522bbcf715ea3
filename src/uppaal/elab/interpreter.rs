//! The symbolic interpreter [`Exec`]: its state, the places names stand for (read and
//! written under the conditions met so far), and the edge effect it ends with.

use super::fold::fold;
use super::types::{Elab, Frame, Place, R, Scope, Sym};
use crate::diagnostic::Diagnostic;
use crate::ta::{self, BinOp, Expr, VarKind};
use crate::uppaal::ast::{Expr as E, Sp};
use std::rc::Rc;

pub(super) enum FrameRef<'s> {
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
pub(super) struct Exec<'a> {
    pub(super) el: &'a Elab,
    pub(super) frames: Vec<FrameRef<'a>>,
    /// Local names (selects, parameters, locals) of the current call, innermost last.
    pub(super) names: Vec<(String, Place)>,
    pub(super) base: usize,
    pub(super) slots: Vec<Expr>,
    pub(super) writes: Vec<(ta::VarId, Expr)>,
    pub(super) resets: Vec<(ta::ClockId, i64, Sp)>,
    pub(super) done: Expr,
    pub(super) ret: Option<Expr>,
    /// The value a function returning a struct returns: slots of the call, written
    /// by its `return`s (under the conditions met so far).
    pub(super) ret_place: Option<Place>,
    pub(super) depth: usize,
    pub(super) steps: usize,
    /// The functions being called, innermost last: a body sees its own name.
    pub(super) calling: Vec<(String, Sym)>,
    pub(super) in_query: bool,
    /// Whether an index that may leave its array gives up (E0814) so that the label
    /// runs on the state, where the index is checked (E0615, as UPPAAL stops): for
    /// guards and assignments; elsewhere (invariants, synchronisations, queries) it
    /// is warned about (W0801).
    pub(super) index_on_state: bool,
}

impl<'a> Exec<'a> {
    pub(super) fn new(el: &'a Elab, frame: FrameRef<'a>) -> Exec<'a> {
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
            ret_place: None,
            depth: 0,
            steps: 0,
            calling: Vec::new(),
            in_query: false,
            index_on_state: false,
        }
    }

    pub(super) fn bind(&mut self, n: &str, p: Place) {
        self.names.push((n.to_string(), p));
    }

    pub(super) fn err(
        &self,
        code: &str,
        sp: Sp,
        msg: impl Into<String>,
        label: &str,
    ) -> Diagnostic {
        self.el.err(code, sp, msg, label)
    }

    pub(super) fn lookup(&self, n: &str, sp: Sp) -> R<Sym> {
        if let Some((_, p)) = self.names[self.base..].iter().rev().find(|(k, _)| k == n) {
            return Ok(Sym::Place(p.clone()));
        }
        self.frames
            .last()
            .and_then(|f| f.get(n))
            .or_else(|| self.calling.iter().rev().find(|(k, _)| k == n).map(|(_, s)| s.clone()))
            .ok_or_else(|| self.err("E0810", sp, format!("unknown name `{n}`"), "not declared"))
    }

    // ---- places ----

    pub(super) fn place(&mut self, e: &E) -> R<Place> {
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
                if let E::Name(proc, _) = &**p
                    && let Some(q) = self.el.qualified.get(&format!("{proc}.{f}"))
                {
                    return Ok(q.clone());
                }
                match self.place(p) {
                    Ok(base) if matches!(base, Place::Struct(_) | Place::Dyn(..)) => {
                        self.field(base, f, *sp)
                    }
                    _ => Err(self.err(
                        "E0819",
                        *sp,
                        format!("`{}` is not a variable of a process", self.el.snippet(*sp)),
                        "unknown",
                    )),
                }
            }
            E::Field(p, f, sp) => {
                let base = self.place(p)?;
                self.field(base, f, *sp)
            }
            // a struct a call returns (`mk(1).id`)
            E::Call(f, args, sp) => match self.invoke(f, args, *sp)? {
                Operand::Whole(p) => Ok(p),
                Operand::Value(_) => Err(self.err("E0811", *sp, "expected a variable", "a value")),
            },
            _ => Err(self.err("E0811", e.span(), "expected a variable", "not assignable")),
        }
    }

    /// The field `f` of a struct (of each element, for one picked on the state).
    fn field(&self, base: Place, f: &str, sp: Sp) -> R<Place> {
        match base {
            Place::Struct(fs) => {
                fs.into_iter().find(|(n, _)| n == f).map(|(_, p)| p).ok_or_else(|| {
                    self.err("E0810", sp, format!("the struct has no field `{f}`"), "no such field")
                })
            }
            Place::Dyn(i, es) => {
                let es = es.into_iter().map(|p| self.field(p, f, sp)).collect::<R<_>>()?;
                Ok(Place::Dyn(i, es))
            }
            _ => Err(self.err(
                "E0811",
                sp,
                format!("`.{f}` of something that is not a struct"),
                "not a struct",
            )),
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
                self.check_dyn_index(&idx, elems.len(), sp)?;
                Ok(Place::Dyn(idx, elems))
            }
        }
    }

    /// When an index variable's range is wider than the array: gives the label up to
    /// the state (`index_on_state`), or warns (W0801).
    fn check_dyn_index(&self, idx: &Expr, len: usize, sp: Sp) -> R<()> {
        let mut range = (i64::MIN, i64::MAX);
        if let Expr::Var(v) = idx {
            range = match self.el.net.vars[*v].kind {
                VarKind::Int { min, max } => (min, max),
                VarKind::Bool => (0, 1),
            };
        }
        if range.0 >= 0 && range.1 < len as i64 {
            return Ok(());
        }
        if self.index_on_state {
            return Err(self.err(
                "E0814",
                sp,
                format!("this index may leave the array (size {len}): it is checked on the state"),
                "index",
            ));
        }
        let d = Diagnostic::warning(
            "W0801",
            format!("this index may leave the array (size {len}) in some state"),
        )
        .at(self.el.span(sp), "index not known to be in bounds")
        .note(format!(
            "out of range, tgac reads element {} here (UPPAAL stops with an error)",
            len - 1
        ))
        .help("give the index a type within the array's bounds (e.g. `int[0,N-1]` or a typedef)");
        self.el.warnings.borrow_mut().push(d);
        Ok(())
    }

    pub(super) fn read(&self, p: &Place, sp: Sp) -> R<Expr> {
        if p.is_aggregate() && !matches!(p, Place::Arr(_)) {
            return Err(self.err(
                "E0811",
                sp,
                "a struct used as a number (a struct is assigned, compared with `==` or `!=`, passed and returned whole, or read field by field)",
                "struct",
            ));
        }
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
            Place::Hybrid(n) => {
                return Err(self.err(
                    "E0803",
                    sp,
                    format!("the hybrid clock `{n}` is for statistical model checking: the symbolic semantics does not read it"),
                    "hybrid clock",
                ));
            }
            Place::Chan(_) => {
                return Err(self.err("E0811", sp, "a channel is used as a value", "channel"));
            }
            Place::Arr(_) | Place::Struct(_) => {
                return Err(self.err("E0811", sp, "an array is used as a value", "array"));
            }
        })
    }

    pub(super) fn write(&mut self, p: &Place, val: Expr, sp: Sp) -> R<()> {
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
            // a hybrid clock's reset is for statistical model checking only
            Place::Hybrid(_) => {}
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

    /// The edge's effect: updates in an order where each reads the state as it was
    /// before the edge, and the clock resets.
    pub(super) fn finish(self, sp: Sp) -> R<Effect> {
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

/// A value the interpreter computed: a scalar (an expression over the state
/// before the edge), or a struct or an array whole (its places).
pub(super) enum Operand {
    Value(Expr),
    Whole(Place),
}

/// An edge's data updates (in order) and clock resets.
type Effect = (Vec<(ta::VarId, Expr)>, Vec<(ta::ClockId, i64)>);
