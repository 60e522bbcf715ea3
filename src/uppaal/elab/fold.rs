//! Expression folding: constant folding of tgac expressions, and the tgac form of
//! UPPAAL's binary operators and flipped comparisons.

use crate::ta::{BinOp, Expr, Rel};
use crate::uppaal::ast::BinOp as A;

pub(super) fn flip(r: Rel) -> Rel {
    match r {
        Rel::Lt => Rel::Gt,
        Rel::Le => Rel::Ge,
        Rel::Eq => Rel::Eq,
        Rel::Ge => Rel::Le,
        Rel::Gt => Rel::Lt,
    }
}

/// The tgac expression of a binary operator.
pub(super) fn binary(op: A, x: Expr, y: Expr) -> Expr {
    let cond = |c, a, b| Expr::Cond(Box::new(c), Box::new(a), Box::new(b));
    match op {
        A::Imply => Expr::bin(BinOp::Or, Expr::Not(Box::new(x)), y),
        A::Min => cond(Expr::bin(BinOp::Le, x.clone(), y.clone()), x, y),
        A::Max => cond(Expr::bin(BinOp::Ge, x.clone(), y.clone()), x, y),
        op => Expr::bin(binop(op).expect("imply, <? and >? are above"), x, y),
    }
}

/// The operator of a binary expression or a compound assignment (`None` for `<?`,
/// `>?` and `imply`, which are compiled apart and are no compound assignments).
pub(super) fn binop(op: A) -> Option<BinOp> {
    Some(match op {
        A::Add => BinOp::Add,
        A::Sub => BinOp::Sub,
        A::Mul => BinOp::Mul,
        A::Div => BinOp::Div,
        A::Mod => BinOp::Mod,
        A::And => BinOp::And,
        A::Or => BinOp::Or,
        A::Lt => BinOp::Lt,
        A::Le => BinOp::Le,
        A::Eq => BinOp::Eq,
        A::Ne => BinOp::Ne,
        A::Ge => BinOp::Ge,
        A::Gt => BinOp::Gt,
        A::BitAnd => BinOp::BitAnd,
        A::BitOr => BinOp::BitOr,
        A::BitXor => BinOp::BitXor,
        A::Shl => BinOp::Shl,
        A::Shr => BinOp::Shr,
        A::Imply | A::Min | A::Max => return None,
    })
}

/// Constant folding: a subexpression without variables is evaluated; `c ? a : b`,
/// `&&` and `||` with a constant side are simplified.
pub fn fold(e: Expr) -> Expr {
    let is_bool_op = |op: BinOp| {
        matches!(
            op,
            BinOp::And
                | BinOp::Or
                | BinOp::Lt
                | BinOp::Le
                | BinOp::Eq
                | BinOp::Ne
                | BinOp::Ge
                | BinOp::Gt
        )
    };
    let k = |e: &Expr| match e {
        Expr::Int(k) => Some(*k),
        Expr::Bool(b) => Some(*b as i64),
        _ => None,
    };
    match e {
        Expr::Not(a) => match fold(*a) {
            x if k(&x).is_some() => Expr::Bool(k(&x) == Some(0)),
            x => Expr::Not(Box::new(x)),
        },
        Expr::Neg(a) => match fold(*a) {
            Expr::Int(v) if v != i64::MIN => Expr::Int(-v),
            x => Expr::Neg(Box::new(x)),
        },
        Expr::Cond(c, a, b) => match fold(*c) {
            x if k(&x).is_some() => fold(if k(&x) != Some(0) { *a } else { *b }),
            x => {
                let (a, b) = (fold(*a), fold(*b));
                if a == b { a } else { Expr::Cond(Box::new(x), Box::new(a), Box::new(b)) }
            }
        },
        Expr::Bin(op, a, b) => {
            let (a, b) = (fold(*a), fold(*b));
            match (op, k(&a), k(&b)) {
                (BinOp::And, Some(0), _) | (BinOp::And, _, Some(0)) => Expr::Bool(false),
                (BinOp::Or, Some(x), _) | (BinOp::Or, _, Some(x)) if x != 0 => Expr::Bool(true),
                (BinOp::And | BinOp::Or, Some(_), None) => b,
                (BinOp::And | BinOp::Or, None, Some(_)) => a,
                (_, Some(_), Some(_)) => {
                    let e = Expr::bin(op, a, b);
                    match crate::solver::semantics::eval(&e, &[]) {
                        Ok(v) if is_bool_op(op) => Expr::Bool(v != 0),
                        Ok(v) => Expr::Int(v),
                        Err(_) => e,
                    }
                }
                _ => Expr::bin(op, a, b),
            }
        }
        e => e,
    }
}
