//! The compiler's state ([`Comp`]): the names of the body being compiled, the
//! slots of its frame, and where a struct it returns goes.

use crate::ta::program::{FuncId, Place, Slot};
use crate::uppaal::ast::Func;
use crate::uppaal::elab::layout::{Ty, Val};
use crate::uppaal::elab::types::{Elab, Frame};
use std::rc::Rc;

/// A compiler of one function body (or one label) in its frame of names.
pub(super) struct Comp<'a> {
    pub(super) el: &'a Elab,
    pub(super) frame: Rc<Frame>,
    pub(super) names: Vec<(String, Val)>,
    pub(super) slots: Vec<Slot>,
    pub(super) refs: usize,
    pub(super) current: Option<(String, FuncId, Rc<Func>)>,
    /// Where a function returning a struct writes it: the reference its caller
    /// passes after the arguments, and the struct's shape.
    pub(super) result: Option<(Place, Ty)>,
}
