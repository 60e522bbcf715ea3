//! Elaboration of declarations: typedefs, functions, variables, clocks, channels and
//! constants (arrays expanded into one per element), with their ranges and initial values.

use super::fold::fold;
use super::interpreter::{Exec, FrameRef};
use super::types::{Elab, Place, R, Scope, Shape, Sym};
use crate::ta::{self, Expr, VarKind};
use crate::uppaal::ast::{self, Decl, Dim, Expr as E, Init};
use std::rc::Rc;

pub const INT_MIN: i64 = -32768;

/// Makes the place of one scalar of a struct: its name, and its range and whether
/// it is a `bool` (`None` for a clock field).
type ScalarLeaf<'a> = dyn FnMut(&mut Elab, String, Option<(i64, i64, bool)>) -> R<Place> + 'a;
pub const INT_MAX: i64 = 32767;

impl Elab {
    pub(super) fn declare(&mut self, d: &Decl, scope: &mut Scope, prefix: &str) -> R<()> {
        match d {
            Decl::Typedef { ty, name, .. } if self.struct_shape(ty, scope)?.is_some() => {
                let shape = self.struct_shape(ty, scope)?.expect("a struct");
                scope.map.insert(name.clone(), Sym::Struct(Rc::new(shape)));
            }
            Decl::Typedef { ty, name, span } => {
                let (lo, hi) = self.range_of(ty, scope)?.ok_or_else(|| {
                    self.err(
                        "E0806",
                        *span,
                        "a typedef of a type other than a bounded integer is outside the subset",
                        "typedef",
                    )
                })?;
                scope.map.insert(name.clone(), Sym::Type(lo, hi));
            }
            Decl::Func(f) => {
                let frame = scope.freeze();
                scope.map.insert(f.name.clone(), Sym::Func(Rc::new(f.clone()), frame));
            }
            Decl::Var { ty, vars } => {
                for v in vars {
                    let p = self.declare_var(ty, v, scope, prefix)?;
                    if !prefix.is_empty() {
                        self.qualified.insert(format!("{prefix}.{}", v.name), p.clone());
                    }
                    scope.map.insert(v.name.clone(), Sym::Place(p));
                }
            }
            Decl::Instance { span, .. } | Decl::System { span, .. } => {
                return Err(self.err(
                    "E0817",
                    *span,
                    "instantiations and `system` belong in the system declarations",
                    "here",
                ));
            }
        }
        Ok(())
    }

    /// The range of a bounded integer type (or of `bool`), `None` for other types.
    pub(super) fn range_of(&self, ty: &ast::Type, scope: &Scope) -> R<Option<(i64, i64)>> {
        Ok(match &ty.base {
            ast::Base::Int(Some((lo, hi))) => {
                let lo = self.const_int(lo, scope)?;
                let hi = self.const_int(hi, scope)?;
                if lo > hi {
                    return Err(self.err(
                        "E0811",
                        ty.span,
                        format!("empty range [{lo},{hi}]"),
                        "empty range",
                    ));
                }
                Some((lo, hi))
            }
            ast::Base::Int(None) => Some((INT_MIN, INT_MAX)),
            ast::Base::Bool => Some((0, 1)),
            // a scalar set's elements are 0..N-1 (`elab::scalars` checks UPPAAL's rules)
            ast::Base::Scalar(n) => {
                let n = self.const_int(n, scope)?;
                if n < 1 {
                    return Err(self.err(
                        "E0811",
                        ty.span,
                        format!("a scalar set of {n} elements"),
                        "empty set",
                    ));
                }
                Some((0, n - 1))
            }
            ast::Base::Named(n) => match scope.get(n) {
                Some(Sym::Type(lo, hi)) => Some((*lo, *hi)),
                Some(Sym::Struct(_)) => None,
                _ => {
                    return Err(self.err(
                        "E0810",
                        ty.span,
                        format!("unknown type `{n}`"),
                        "no such type",
                    ));
                }
            },
            _ => None,
        })
    }

    /// The shape of a `struct` type (inline, or a typedef's name), `None` for other
    /// types. Fields are integers, booleans, structs and arrays of them.
    pub(super) fn struct_shape(&self, ty: &ast::Type, scope: &Scope) -> R<Option<Shape>> {
        let fields = match &ty.base {
            ast::Base::Named(n) => {
                return Ok(match scope.get(n) {
                    Some(Sym::Struct(s)) => Some((**s).clone()),
                    _ => None,
                });
            }
            ast::Base::Struct(fields) => fields,
            _ => return Ok(None),
        };
        let mut out: Vec<(String, Shape)> = Vec::new();
        for f in fields {
            if out.iter().any(|(n, _)| *n == f.name) {
                return Err(self.err(
                    "E0811",
                    f.span,
                    format!("the field `{}` is declared twice", f.name),
                    "again",
                ));
            }
            let mut shape = match self.struct_shape(&f.ty, scope)? {
                Some(s) => s,
                None if f.ty.base == ast::Base::Clock => Shape::Clock,
                None => match self.range_of(&f.ty, scope)? {
                    Some((lo, hi)) => {
                        Shape::Scalar { lo, hi, boolean: f.ty.base == ast::Base::Bool }
                    }
                    None if matches!(f.ty.base, ast::Base::Chan { .. }) => {
                        return Err(self.err(
                            "E0811",
                            f.ty.span,
                            "a struct field cannot be a channel (UPPAAL's type checker refuses it too)",
                            "channel field",
                        )
                        .help("declare the channel (or an array of channels) beside the struct"));
                    }
                    None => {
                        return Err(self.err(
                            "E0806",
                            f.ty.span,
                            "a struct field of a type other than an integer, a boolean, a scalar, a clock or a struct (a hybrid clock) is outside the subset",
                            "field type",
                        ));
                    }
                },
            };
            for n in self.sizes(&f.dims, scope)?.into_iter().rev() {
                shape = Shape::Arr(n, Box::new(shape));
            }
            out.push((f.name.clone(), shape));
        }
        Ok(Some(Shape::Struct(out)))
    }

    /// A variable (or constant) of a struct type, or an array of them: one variable
    /// per scalar, named `s.f`, `q[1].f`, initialised in declaration order.
    fn declare_struct(
        &mut self,
        ty: &ast::Type,
        shape: Shape,
        v: &ast::Declarator,
        scope: &Scope,
        full: &str,
    ) -> R<Place> {
        let mut shape = shape;
        for n in self.sizes(&v.dims, scope)?.into_iter().rev() {
            shape = Shape::Arr(n, Box::new(shape));
        }
        let mut inits = Vec::new();
        match &v.init {
            None => inits.resize(shape.size(), 0),
            Some(i) => self.flatten(i, scope, &mut inits)?,
        }
        if inits.len() != shape.size() {
            return Err(self.err(
                "E0811",
                v.span,
                format!("the initialiser has {} values for {} fields", inits.len(), shape.size()),
                "initialiser",
            ));
        }
        if ty.is_const && v.init.is_none() {
            return Err(self.err("E0811", v.span, "a constant needs a value", "no value"));
        }
        let origin = self.origin(v.span, format!("`{full}`"));
        let mut it = inits.into_iter();
        self.shape_tree(&shape, full, &mut |el, name, scalar| {
            let k = it.next().unwrap_or(0);
            let Some((lo, hi, boolean)) = scalar else {
                if ty.is_const || k != 0 {
                    return Err(el.err(
                        "E0811",
                        v.span,
                        format!("the clock `{name}` cannot be a constant or start other than at 0"),
                        "clock field",
                    ));
                }
                return Ok(Place::Clock(el.net.add_clock(&name, origin.clone())));
            };
            if ty.is_const {
                return Ok(Place::Const(k));
            }
            if k < lo || k > hi {
                return Err(el.err(
                    "E0811",
                    v.span,
                    format!("initial value {k} of `{name}` is outside [{lo},{hi}]"),
                    "out of range",
                ));
            }
            let kind = if boolean { VarKind::Bool } else { VarKind::Int { min: lo, max: hi } };
            Ok(Place::Var(el.net.add_var(&name, kind, k, origin.clone())))
        })
    }

    /// Builds the places of a shape, leaves named `s.f[1]`, in declaration order.
    pub(super) fn shape_tree(
        &mut self,
        shape: &Shape,
        name: &str,
        leaf: &mut ScalarLeaf<'_>,
    ) -> R<Place> {
        Ok(match shape {
            Shape::Scalar { lo, hi, boolean } => {
                leaf(self, name.to_string(), Some((*lo, *hi, *boolean)))?
            }
            Shape::Clock => leaf(self, name.to_string(), None)?,
            Shape::Arr(n, s) => Place::Arr(
                (0..*n)
                    .map(|i| self.shape_tree(s, &format!("{name}[{i}]"), leaf))
                    .collect::<R<_>>()?,
            ),
            Shape::Struct(fs) => Place::Struct(
                fs.iter()
                    .map(|(f, s)| {
                        Ok((f.clone(), self.shape_tree(s, &format!("{name}.{f}"), leaf)?))
                    })
                    .collect::<R<_>>()?,
            ),
        })
    }

    fn sizes(&self, dims: &[Dim], scope: &Scope) -> R<Vec<usize>> {
        dims.iter()
            .map(|d| {
                let (n, sp) = match d {
                    Dim::Size(E::Name(n, sp)) if matches!(scope.get(n), Some(Sym::Type(..))) => {
                        let Some(Sym::Type(lo, hi)) = scope.get(n) else { unreachable!() };
                        (hi - lo + 1, *sp)
                    }
                    Dim::Size(e) => (self.const_int(e, scope)?, e.span()),
                    Dim::Type(t) => {
                        let (lo, hi) = self.range_of(t, scope)?.unwrap_or((0, -1));
                        (hi - lo + 1, t.span)
                    }
                };
                if !(1..=100_000).contains(&n) {
                    return Err(self.err(
                        "E0811",
                        sp,
                        format!("array size {n} is not in 1..100000"),
                        "size",
                    ));
                }
                Ok(n as usize)
            })
            .collect()
    }

    fn declare_var(
        &mut self,
        ty: &ast::Type,
        v: &ast::Declarator,
        scope: &Scope,
        prefix: &str,
    ) -> R<Place> {
        let full = if prefix.is_empty() { v.name.clone() } else { format!("{prefix}.{}", v.name) };
        if let Some(shape) = self.struct_shape(ty, scope)? {
            return self.declare_struct(ty, shape, v, scope, &full);
        }
        let sizes = self.sizes(&v.dims, scope)?;
        let origin = self.origin(v.span, format!("`{full}`"));
        match &ty.base {
            ast::Base::Clock => {
                if v.init.is_some() {
                    return Err(self.err(
                        "E0811",
                        v.span,
                        "a clock cannot have an initialiser",
                        "initialiser",
                    ));
                }
                Ok(self.tree(&sizes, &full, &mut |el, n| {
                    Place::Clock(el.net.add_clock(n, origin.clone()))
                }))
            }
            ast::Base::HybridClock => {
                Ok(self.tree(&sizes, &full, &mut |_, n| Place::Hybrid(n.to_string())))
            }
            ast::Base::Chan { urgent, broadcast } => {
                let b = *broadcast;
                Ok(self.tree(&sizes, &full, &mut |el, n| {
                    let c = el.net.add_channel(n, b, origin.clone());
                    el.net.channels[c].urgent = *urgent;
                    Place::Chan(c)
                }))
            }
            ast::Base::Void => {
                Err(self.err("E0811", ty.span, "a variable cannot be `void`", "void"))
            }
            _ => {
                let (lo, hi) = self.range_of(ty, scope)?.expect("integer type");
                let kind = if ty.base == ast::Base::Bool {
                    VarKind::Bool
                } else {
                    VarKind::Int { min: lo, max: hi }
                };
                let inits = self.inits(v, &sizes, scope)?;
                if ty.is_const {
                    if v.init.is_none() {
                        return Err(self.err(
                            "E0811",
                            v.span,
                            "a constant needs a value",
                            "no value",
                        ));
                    }
                    if prefix.is_empty() && sizes.is_empty() {
                        self.net
                            .constants
                            .push(ta::Constant { name: full.clone(), value: inits[0] });
                    }
                    let mut it = inits.into_iter();
                    return Ok(
                        self.tree(&sizes, &full, &mut |_, _| Place::Const(it.next().unwrap_or(0)))
                    );
                }
                if let Some(bad) = inits.iter().find(|&&x| x < lo || x > hi) {
                    return Err(self.err(
                        "E0811",
                        v.span,
                        format!("initial value {bad} is outside [{lo},{hi}]"),
                        "out of range",
                    ));
                }
                let mut it = inits.into_iter();
                Ok(self.tree(&sizes, &full, &mut |el, n| {
                    Place::Var(el.net.add_var(n, kind, it.next().unwrap_or(0), origin.clone()))
                }))
            }
        }
    }

    /// Builds an array tree (or a leaf) with element names `a[0][1]`.
    fn tree(
        &mut self,
        sizes: &[usize],
        name: &str,
        leaf: &mut dyn FnMut(&mut Elab, String) -> Place,
    ) -> Place {
        match sizes.split_first() {
            None => leaf(self, name.to_string()),
            Some((&n, rest)) => {
                Place::Arr((0..n).map(|i| self.tree(rest, &format!("{name}[{i}]"), leaf)).collect())
            }
        }
    }

    /// The initial values of a declarator, flattened (0 where none is given).
    fn inits(&self, v: &ast::Declarator, sizes: &[usize], scope: &Scope) -> R<Vec<i64>> {
        let total: usize = sizes.iter().product();
        let mut out = Vec::new();
        match &v.init {
            None => out.resize(total, 0),
            Some(i) => self.flatten(i, scope, &mut out)?,
        }
        if out.len() != total {
            return Err(self.err(
                "E0811",
                v.span,
                format!("the initialiser has {} values for {total} elements", out.len()),
                "initialiser",
            ));
        }
        Ok(out)
    }

    fn flatten(&self, i: &Init, scope: &Scope, out: &mut Vec<i64>) -> R<()> {
        match i {
            Init::Expr(e) => out.push(self.const_int(e, scope)?),
            Init::List(items, _) => {
                for it in items {
                    self.flatten(it, scope, out)?;
                }
            }
        }
        Ok(())
    }

    /// A constant integer expression (constants, typedef'd ranges not allowed).
    pub(super) fn const_int(&self, e: &E, scope: &Scope) -> R<i64> {
        let mut x = Exec::new(self, FrameRef::Scope(scope));
        let v = x.rv(e)?;
        match fold(v) {
            Expr::Int(k) => Ok(k),
            Expr::Bool(b) => Ok(b as i64),
            _ => {
                Err(self.err("E0811", e.span(), "expected a constant expression", "not a constant"))
            }
        }
    }
}
