//! UPPAAL syntax of the parts of a network: expressions, clock atoms, guards,
//! invariants, synchronisations, updates, state formulas and queries.

use crate::ta::*;

pub fn expr(net: &Network, e: &Expr) -> String {
    match e {
        Expr::Int(i) => i.to_string(),
        Expr::Bool(b) => b.to_string(),
        Expr::Var(v) => net.vars[*v].name.clone(),
        Expr::Not(x) => format!("!{}", operand(net, x)),
        Expr::Neg(x) => format!("-{}", operand(net, x)),
        Expr::Bin(BinOp::And, ..) => {
            let mut parts = Vec::new();
            conjuncts(e, &mut parts);
            parts.iter().map(|p| operand(net, p)).collect::<Vec<_>>().join(" && ")
        }
        Expr::Bin(op, a, b) => format!("{} {} {}", operand(net, a), op.symbol(), operand(net, b)),
        Expr::Cond(c, a, b) => {
            format!("{} ? {} : {}", operand(net, c), operand(net, a), operand(net, b))
        }
    }
}

fn conjuncts<'e>(e: &'e Expr, out: &mut Vec<&'e Expr>) {
    match e {
        Expr::Bin(BinOp::And, a, b) => {
            conjuncts(a, out);
            conjuncts(b, out);
        }
        _ => out.push(e),
    }
}

fn operand(net: &Network, e: &Expr) -> String {
    match e {
        Expr::Bin(..) | Expr::Cond(..) => format!("({})", expr(net, e)),
        _ => expr(net, e),
    }
}

pub fn atom(net: &Network, a: &ClockAtom) -> String {
    let lhs = match a.minus {
        Some(m) => format!("{} - {}", net.clocks[a.clock].name, net.clocks[m].name),
        None => net.clocks[a.clock].name.clone(),
    };
    format!("{lhs} {} {}", a.rel.symbol(), a.constant)
}

/// The guard, or `None` when it is `true`.
pub fn guard(net: &Network, g: &Guard) -> Option<String> {
    let mut parts: Vec<String> = g.clocks.iter().map(|a| atom(net, a)).collect();
    if let Some(d) = &g.data {
        let mut cs = Vec::new();
        conjuncts(d, &mut cs);
        parts.extend(cs.iter().map(|c| operand(net, c)));
    }
    (!parts.is_empty()).then(|| parts.join(" && "))
}

pub fn invariant(net: &Network, inv: &[UpperBound]) -> Option<String> {
    let parts: Vec<String> = inv
        .iter()
        .map(|u| {
            atom(
                net,
                &ClockAtom { clock: u.clock, minus: u.minus, rel: Rel::Le, constant: u.bound },
            )
        })
        .collect();
    (!parts.is_empty()).then(|| parts.join(" && "))
}

pub fn sync(net: &Network, s: &SyncLabel) -> String {
    let dir = match s.dir {
        SyncDir::Send => "!",
        SyncDir::Receive => "?",
    };
    format!("{}{dir}", net.channels[s.channel].name)
}

/// Updates then clock resets, with `op` as the assignment operator (`=` or `:=`).
pub fn updates(net: &Network, e: &Edge, op: &str) -> Option<String> {
    let parts = assignments(net, e, op);
    (!parts.is_empty()).then(|| parts.join(", "))
}

/// The assignments of [`updates`], one string each.
pub fn assignments(net: &Network, e: &Edge, op: &str) -> Vec<String> {
    let mut parts: Vec<String> = e
        .updates
        .iter()
        .map(|(v, x)| format!("{} {op} {}", net.vars[*v].name, expr(net, x)))
        .collect();
    parts.extend(
        e.resets
            .iter()
            .map(|(c, k)| format!("{} {op} {}", net.clocks[*c].name, const_or_name(net, *k))),
    );
    parts
}

/// A reset value, printed as a named constant when one has that value (plan2tiga's `H`).
fn const_or_name(net: &Network, k: i64) -> String {
    match net.constants.iter().find(|c| c.value == k && k != 0) {
        Some(c) => c.name.clone(),
        None => k.to_string(),
    }
}

pub fn prop(net: &Network, p: &Prop) -> String {
    match p {
        Prop::True => "true".into(),
        Prop::False => "false".into(),
        Prop::At(a, l) => {
            format!("{}.{}", net.automata[*a].name, net.automata[*a].locations[*l].name)
        }
        Prop::Data(e) => expr(net, e),
        Prop::Clock(a) => atom(net, a),
        Prop::Not(q) => format!("!({})", prop(net, q)),
        Prop::And(qs) if qs.is_empty() => "true".into(),
        Prop::Or(qs) if qs.is_empty() => "false".into(),
        Prop::And(qs) => {
            format!("({})", qs.iter().map(|q| prop(net, q)).collect::<Vec<_>>().join(" && "))
        }
        Prop::Or(qs) => {
            format!("({})", qs.iter().map(|q| prop(net, q)).collect::<Vec<_>>().join(" || "))
        }
    }
}

pub fn query(net: &Network, q: &Query) -> String {
    match q {
        Query::Reach { goal } => format!("control: A<> {}", prop(net, goal)),
        Query::Until { safe, goal } => {
            format!("control: A[ {} U {} ]", prop(net, safe), prop(net, goal))
        }
        Query::WeakUntil { safe, goal } => {
            format!("control: A[ {} W {} ]", prop(net, safe), prop(net, goal))
        }
        Query::Safety { safe } => format!("control: A[] {}", prop(net, safe)),
    }
}

/// The global declarations, one per line, UPPAAL syntax.
pub fn declarations(net: &Network) -> String {
    let mut out = String::new();
    for c in &net.constants {
        out.push_str(&format!("const int {} = {};\n", c.name, c.value));
    }
    if !net.clocks.is_empty() {
        let names: Vec<&str> = net.clocks.iter().map(|c| c.name.as_str()).collect();
        out.push_str(&format!("clock {};\n", names.join(", ")));
    }
    for v in &net.vars {
        match v.kind {
            VarKind::Int { min, max } => {
                out.push_str(&format!("int[{min},{max}] {} = {};\n", v.name, v.init))
            }
            VarKind::Bool => out.push_str(&format!("bool {} = {};\n", v.name, v.init != 0)),
        }
    }
    for c in &net.channels {
        let urgent = if c.urgent { "urgent " } else { "" };
        let broadcast = if c.broadcast { "broadcast " } else { "" };
        out.push_str(&format!("{urgent}{broadcast}chan {};\n", c.name));
    }
    out
}

/// `system A, B, C;`
pub fn system(net: &Network) -> String {
    let names: Vec<&str> = net.automata.iter().map(|a| a.name.as_str()).collect();
    format!("system {};\n", names.join(", "))
}
