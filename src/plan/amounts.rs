//! The amount a synchronization body's resource use takes on one token of a plan
//! (docs/resources.md, *Resources in PLATINUm's plans*): the use's constant or binding,
//! else what the body's linear parameter constraints give it, with the trigger's
//! arguments bound to the token's ground parameters (or their numeric parameter types)
//! and the targets' arguments within their types. The bounds propagate through every
//! constraint until nothing changes, so the range is every amount the body may give the
//! use (an over-approximation: each bound holds in every solution).

use crate::ir::{Amount, Domain, ParDomain, ParamArg, ParamConstraint, ParamOp, SyncBody, Value};
use std::collections::HashMap;

/// A closed range of integers; `None` is unbounded on that side.
pub type Range = (Option<i64>, Option<i64>);

/// Most rounds of propagation over the body's constraints.
const ROUNDS: usize = 16;

/// The range of `amount` in `body`, triggered by a token of `trigger` whose ground
/// parameters are `params` (empty when the plan leaves them open).
pub fn amount_range(
    domain: &Domain,
    body: &SyncBody,
    trigger: &Value,
    params: &[String],
    amount: &Amount,
) -> Range {
    let name = match amount {
        Amount::Const(c) => return (Some(*c), Some(*c)),
        Amount::Var { binding: Some(b), .. } => return (Some(*b), Some(*b)),
        Amount::Var { name, binding: None } => name,
    };
    let mut vars = known(domain, body, trigger, params);
    for _ in 0..ROUNDS {
        let mut changed = false;
        for c in body.constraints.iter().filter(|c| c.symbols.is_empty()) {
            changed |= narrow(c, &mut vars);
        }
        if !changed {
            break;
        }
    }
    vars.get(name).copied().unwrap_or((None, None))
}

/// The ranges the arguments give their variables: a binding or a ground parameter
/// exactly, else the numeric parameter type.
fn known(
    domain: &Domain,
    body: &SyncBody,
    trigger: &Value,
    params: &[String],
) -> HashMap<String, Range> {
    let mut vars: HashMap<String, Range> = HashMap::new();
    let mut bind = |arg: &ParamArg, ground: Option<&String>, ty: Option<&String>| {
        let ParamArg::Var { name, binding } = arg else { return };
        let exact = binding.as_ref().or(ground).and_then(|v| v.parse::<i64>().ok());
        let range = match exact {
            Some(v) => (Some(v), Some(v)),
            None => typed(domain, ty),
        };
        let slot = vars.entry(name.clone()).or_insert((None, None));
        *slot = meet(*slot, range);
    };
    for (i, a) in body.trigger_args.iter().enumerate() {
        bind(a, params.get(i), trigger.params.get(i));
    }
    for t in &body.targets {
        let value = &domain.state_vars[t.sv].values[t.value];
        for (i, a) in t.args.iter().enumerate() {
            bind(a, None, value.params.get(i));
        }
    }
    for u in &body.uses {
        if let Amount::Var { name, binding } = &u.amount {
            let r = binding.map_or((None, None), |b| (Some(b), Some(b)));
            let slot = vars.entry(name.clone()).or_insert((None, None));
            *slot = meet(*slot, r);
        }
    }
    vars
}

fn typed(domain: &Domain, ty: Option<&String>) -> Range {
    match ty.and_then(|t| domain.par_type(t)).map(|p| &p.kind) {
        Some(ParDomain::Numeric { lo, hi }) => (*lo, *hi),
        _ => (None, None),
    }
}

fn meet(a: Range, b: Range) -> Range {
    let lo = match (a.0, b.0) {
        (Some(x), Some(y)) => Some(x.max(y)),
        (x, y) => x.or(y),
    };
    let hi = match (a.1, b.1) {
        (Some(x), Some(y)) => Some(x.min(y)),
        (x, y) => x.or(y),
    };
    (lo, hi)
}

/// Narrows each variable of `sum(coef * var) + constant op 0` by the others' ranges;
/// whether some range changed.
fn narrow(c: &ParamConstraint, vars: &mut HashMap<String, Range>) -> bool {
    if c.op == ParamOp::Ne {
        return false;
    }
    let mut changed = false;
    for (j, (coef, var)) in c.terms.iter().enumerate() {
        if *coef == 0 {
            continue;
        }
        // rest = constant + the other terms; coef * var op -rest
        let mut rest = (Some(c.constant), Some(c.constant));
        for (_, (k, v)) in c.terms.iter().enumerate().filter(|&(i, _)| i != j) {
            let r = scale(vars.get(v).copied().unwrap_or((None, None)), *k);
            rest = (add(rest.0, r.0), add(rest.1, r.1));
        }
        let neg = (rest.1.map(|x| -x), rest.0.map(|x| -x));
        let bound = match c.op {
            ParamOp::Eq => neg,
            ParamOp::Le => (None, neg.1),
            ParamOp::Lt => (None, neg.1.map(|x| x - 1)),
            ParamOp::Ge => (neg.0, None),
            ParamOp::Gt => (neg.0.map(|x| x + 1), None),
            ParamOp::Ne => (None, None),
        };
        let r = divide(bound, *coef);
        let old = vars.get(var).copied().unwrap_or((None, None));
        let new = meet(old, r);
        if new != old {
            vars.insert(var.clone(), new);
            changed = true;
        }
    }
    changed
}

fn add(a: Option<i64>, b: Option<i64>) -> Option<i64> {
    Some(a?.saturating_add(b?))
}

/// `k * r`.
fn scale(r: Range, k: i64) -> Range {
    let (lo, hi) = (r.0.map(|x| x.saturating_mul(k)), r.1.map(|x| x.saturating_mul(k)));
    if k >= 0 { (lo, hi) } else { (hi, lo) }
}

/// The integers `x` with `k * x` in `r` (`k != 0`).
fn divide(r: Range, k: i64) -> Range {
    let (lo, hi) = if k > 0 { r } else { (r.1.map(|x| -x), r.0.map(|x| -x)) };
    let k = k.abs();
    (lo.map(|x| x.div_euclid(k) + i64::from(x.rem_euclid(k) != 0)), hi.map(|x| x.div_euclid(k)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn division_rounds_inwards() {
        let cases: &[(Range, i64, Range)] = &[
            ((Some(3), Some(7)), 2, (Some(2), Some(3))),
            ((Some(-7), Some(-3)), 2, (Some(-3), Some(-2))),
            ((Some(3), Some(7)), -1, (Some(-7), Some(-3))),
            ((None, Some(5)), 1, (None, Some(5))),
        ];
        for &(r, k, want) in cases {
            assert_eq!(divide(r, k), want, "{r:?} / {k}");
        }
    }
}
