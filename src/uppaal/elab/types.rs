//! The elaborator's shared state: what a name stands for ([`Place`], symbols), the
//! frames of names, and [`Elab`], the network being built with its diagnostics.

use crate::diagnostic::Diagnostic;
use crate::source::{FileId, Origin, Span};
use crate::ta::{self, Expr, Network};
use crate::uppaal::ast::{Func, Sp};
use std::collections::HashMap;
use std::rc::Rc;

pub(super) type R<T> = Result<T, Diagnostic>;

/// What a name stands for. Arrays are trees of places.
#[derive(Clone, Debug)]
pub enum Place {
    Var(ta::VarId),
    Local(usize),
    Clock(ta::ClockId),
    /// A `hybrid clock` (its name): for statistical model checking only; the
    /// symbolic semantics neither reads it (E0803; in a query, E0827) nor keeps its
    /// resets.
    Hybrid(String),
    Chan(ta::ChanId),
    Const(i64),
    Arr(Vec<Place>),
    /// An element picked by an index known only in the state.
    Dyn(Expr, Vec<Place>),
    /// A struct: its fields in order.
    Struct(Vec<(String, Place)>),
}

impl Place {
    /// Whether the place holds more than one value (an array or a struct).
    pub fn is_aggregate(&self) -> bool {
        match self {
            Place::Arr(_) | Place::Struct(_) => true,
            Place::Dyn(_, es) => es.first().is_some_and(Place::is_aggregate),
            _ => false,
        }
    }

    /// The scalar places of an aggregate, in declaration order (an element picked
    /// by an index on the state gives one such element per scalar).
    pub fn leaves(&self) -> Vec<Place> {
        match self {
            Place::Arr(es) => es.iter().flat_map(Place::leaves).collect(),
            Place::Struct(fs) => fs.iter().flat_map(|(_, p)| p.leaves()).collect(),
            Place::Dyn(i, es) if self.is_aggregate() => {
                let per: Vec<Vec<Place>> = es.iter().map(Place::leaves).collect();
                (0..per[0].len())
                    .map(|k| Place::Dyn(i.clone(), per.iter().map(|l| l[k].clone()).collect()))
                    .collect()
            }
            p => vec![p.clone()],
        }
    }

    /// Whether two places have the same fields and array sizes.
    pub fn same_shape(&self, other: &Place) -> bool {
        match (self.template(), other.template()) {
            (Place::Arr(a), Place::Arr(b)) => {
                a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.same_shape(y))
            }
            (Place::Struct(a), Place::Struct(b)) => {
                a.len() == b.len()
                    && a.iter().zip(b).all(|((n, x), (m, y))| n == m && x.same_shape(y))
            }
            (a, b) => !a.is_aggregate() && !b.is_aggregate(),
        }
    }

    /// An aggregate picked on the state has the shape of its first element.
    fn template(&self) -> &Place {
        match self {
            Place::Dyn(_, es) if self.is_aggregate() => es[0].template(),
            p => p,
        }
    }

    /// The same shape with its scalars taken in order from `vals` (the shape of an
    /// element picked on the state is its first element's).
    pub fn rebuild(&self, vals: &mut dyn Iterator<Item = Place>) -> Place {
        match self {
            Place::Arr(es) => Place::Arr(es.iter().map(|p| p.rebuild(vals)).collect()),
            Place::Struct(fs) => {
                Place::Struct(fs.iter().map(|(n, p)| (n.clone(), p.rebuild(vals))).collect())
            }
            Place::Dyn(_, es) if self.is_aggregate() => es[0].rebuild(vals),
            p => vals.next().unwrap_or_else(|| p.clone()),
        }
    }
}

/// The data of a `struct` type (its fields resolved): what a typedef of a struct
/// names.
#[derive(Clone, Debug, PartialEq)]
pub enum Shape {
    /// An integer or a boolean, with its range.
    Scalar {
        lo: i64,
        hi: i64,
        boolean: bool,
    },
    /// A clock field.
    Clock,
    Arr(usize, Box<Shape>),
    Struct(Vec<(String, Shape)>),
}

impl Shape {
    /// How many scalars it holds.
    pub fn size(&self) -> usize {
        match self {
            Shape::Scalar { .. } | Shape::Clock => 1,
            Shape::Arr(n, s) => n * s.size(),
            Shape::Struct(fs) => fs.iter().map(|(_, s)| s.size()).sum(),
        }
    }

    /// Whether it holds a clock (a struct with a clock field).
    pub fn has_clock(&self) -> bool {
        match self {
            Shape::Scalar { .. } => false,
            Shape::Clock => true,
            Shape::Arr(_, s) => s.has_clock(),
            Shape::Struct(fs) => fs.iter().any(|(_, s)| s.has_clock()),
        }
    }
}

#[derive(Clone, Debug)]
pub(super) enum Sym {
    Place(Place),
    Type(i64, i64),
    /// A typedef of a `struct`.
    Struct(Rc<Shape>),
    Func(Rc<Func>, Rc<Frame>),
}

#[derive(Debug, Default)]
pub(super) struct Frame {
    pub(super) map: HashMap<String, Sym>,
    pub(super) parent: Option<Rc<Frame>>,
}

impl Frame {
    pub(super) fn get(&self, n: &str) -> Option<&Sym> {
        self.map.get(n).or_else(|| self.parent.as_ref().and_then(|p| p.get(n)))
    }
}

/// A frame being filled by declarations, over a finished parent.
pub(super) struct Scope {
    pub(super) map: HashMap<String, Sym>,
    pub(super) parent: Option<Rc<Frame>>,
}

impl Scope {
    pub(super) fn get(&self, n: &str) -> Option<&Sym> {
        self.map.get(n).or_else(|| self.parent.as_ref().and_then(|p| p.get(n)))
    }

    pub(super) fn freeze(&self) -> Rc<Frame> {
        Rc::new(Frame { map: self.map.clone(), parent: self.parent.clone() })
    }
}

pub struct Elab {
    pub(super) file: FileId,
    pub net: Network,
    pub(super) warnings: std::cell::RefCell<Vec<Diagnostic>>,
    /// `Process.name` of every process-local variable, clock and constant (for queries).
    pub(super) qualified: HashMap<String, Place>,
    /// The model's text (the names of compiled labels are their text).
    pub(super) text: String,
    /// Functions compiled to run on the state (`compile`), the network's at the end.
    pub(super) functions: std::cell::RefCell<Vec<ta::program::Function>>,
    /// The compiled function of each (function, frame) pair.
    pub(super) compiled: std::cell::RefCell<HashMap<(usize, usize), ta::program::FuncId>>,
}

impl Elab {
    pub(super) fn span(&self, sp: Sp) -> Span {
        Span::new(self.file, sp.0, sp.1)
    }

    pub(super) fn err(
        &self,
        code: &str,
        sp: Sp,
        msg: impl Into<String>,
        label: &str,
    ) -> Diagnostic {
        Diagnostic::error(code, msg).at(self.span(sp), label.to_string())
    }

    /// E0811: a struct (or an array) compared with a scalar.
    pub(super) fn mixed_comparison(&self, sp: Sp) -> Diagnostic {
        let msg = "a struct (or an array) compared with a value of another type";
        self.err("E0811", sp, msg, "different types")
    }

    /// E0811: two structs (or arrays) of different types compared.
    pub(super) fn unlike_comparison(&self, sp: Sp) -> Diagnostic {
        let msg = "a comparison between values of different types (UPPAAL compares structs and arrays of the same type)";
        self.err("E0811", sp, msg, "different types")
    }

    /// E0811: a struct (or an array) assigned from a value of another type.
    pub(super) fn unlike_assignment(&self, sp: Sp) -> Diagnostic {
        let msg = "an assignment between values of different types";
        self.err("E0811", sp, msg, "different types")
    }

    /// E0811: the struct a call of `f` returns, used as a number.
    pub(super) fn struct_as_number(&self, f: &str, sp: Sp) -> Diagnostic {
        let msg = format!("`{f}` returns a struct, used here as a number");
        self.err("E0811", sp, msg, "struct")
    }

    /// The text of the model at `sp`, with XML's entities replaced, on one line.
    pub(super) fn snippet(&self, sp: Sp) -> String {
        let t = self.text.get(sp.0..sp.1).unwrap_or_default();
        let t = t.replace("&lt;", "<").replace("&gt;", ">").replace("&amp;", "&");
        t.split_whitespace().collect::<Vec<_>>().join(" ")
    }

    pub(super) fn origin(&self, sp: Sp, what: String) -> Origin {
        Origin { span: Some(self.span(sp)), what }
    }
}
