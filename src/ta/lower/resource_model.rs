//! What the resource observer of the paper encoding counts (docs/resources.md, *The
//! resource observer*): for each resource timeline of a plan, bounded integer counters
//! that change when its tokens start and end, and the limit each must keep.
//!
//! A resource token's changes are carried by the edges that start and end a token of
//! the plan's timelines: its *twin*, the state variable's token it `EQUALS`, or the
//! token of a timeline of its own (`resource_tokens`).
//!
//! - A renewable resource has one counter, its usage: `+amount` when a requirement
//!   starts, `-amount` when it ends, at most the capacity.
//! - A consumable resource changes at an instant of a token the plan does not fix, so
//!   the observer keeps the two worst cases the profile check takes (E0333): the *low*
//!   level, where a consumption takes effect at its start and a production at its end
//!   (at least `min`), and the *high* level, where a production takes effect at its start
//!   and a consumption at its end (at most `max`). A counter that cannot pass its limit
//!   (the high level when nothing is produced) is left out.

use crate::ir::{Domain, Plan, ResourceKind, UseKind};
use crate::source::Origin;
use crate::ta::{BinOp, Expr, VarId};

/// A bounded integer of the observer.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Counter {
    /// The variable's name in the network (`use_Power_energy`, `low_Tank_level`).
    pub name: String,
    /// The resource's `Component.timeline`.
    pub resource: String,
    pub init: i64,
    pub limit: Limit,
    pub changes: Vec<Change>,
    pub origin: Origin,
}

/// The limit a counter must keep: the game is lost when it is passed for some time.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Limit {
    AtMost(i64),
    AtLeast(i64),
}

/// What one resource token does to a counter, on the edges of the token that carries
/// it: state-variable timeline `timeline`, the token named `token` there.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Change {
    pub timeline: usize,
    pub token: String,
    pub at_start: i64,
    pub at_end: i64,
}

impl Counter {
    /// Every value the counter can take, whatever the order of its changes.
    pub fn range(&self) -> (i64, i64) {
        let mut lo = self.init;
        let mut hi = self.init;
        for c in &self.changes {
            let steps = [0, c.at_start, c.at_start + c.at_end];
            lo += steps.iter().min().copied().unwrap_or(0);
            hi += steps.iter().max().copied().unwrap_or(0);
        }
        (lo, hi)
    }

    /// The counter's variable `var` is past its limit.
    pub fn passed(&self, var: VarId) -> Expr {
        match self.limit {
            Limit::AtMost(m) => Expr::var_cmp(var, BinOp::Gt, m),
            Limit::AtLeast(m) => Expr::var_cmp(var, BinOp::Lt, m),
        }
    }

    /// Whether some order of its changes passes the limit.
    fn can_pass(&self) -> bool {
        let (lo, hi) = self.range();
        match self.limit {
            Limit::AtMost(c) => hi > c,
            Limit::AtLeast(m) => lo < m,
        }
    }
}

/// The counters of `plan`'s resource timelines over `domain`, or why the observer cannot
/// count them. `places` gives, for each resource token (in `Plan::resource_tokens`
/// order), the state-variable timeline and token whose edges start and end it
/// (`resource_tokens::fold`).
pub fn counters(
    plan: &Plan,
    domain: &Domain,
    places: &[(usize, String)],
) -> Result<Vec<Counter>, String> {
    let mut out = Vec::new();
    let mut g = 0;
    for tl in &plan.resources {
        let Some(res) = domain.resources.iter().find(|r| r.named(&tl.name)) else {
            return Err(format!("{} is no resource of the domain", tl.name));
        };
        let mut uses = Vec::new();
        for t in &tl.tokens {
            let (timeline, token) = places[g].clone();
            g += 1;
            let (kind, amount) = match (UseKind::from_name(&t.value), amount(t)) {
                (Some(k), Some(a)) => (k, a),
                _ => return Err(format!("its token {} has no ground amount", t.id)),
            };
            uses.push((kind, amount, timeline, token));
        }
        out.extend(of_resource(&res.qualified_name(), res.kind, &res.origin, &uses));
    }
    Ok(out)
}

fn amount(t: &crate::ir::Token) -> Option<i64> {
    t.params.first()?.parse().ok()
}

type Use = (UseKind, i64, usize, String);

/// The counters of one resource (see the module).
fn of_resource(name: &str, kind: ResourceKind, origin: &Origin, uses: &[Use]) -> Vec<Counter> {
    let id = crate::ta::lower::naming::ident(name);
    let counter = |prefix: &str, init, limit, effect: &dyn Fn(UseKind, i64) -> (i64, i64)| {
        let changes = uses
            .iter()
            .map(|(k, a, timeline, token)| {
                let (at_start, at_end) = effect(*k, *a);
                Change { timeline: *timeline, token: token.clone(), at_start, at_end }
            })
            .collect();
        let what = match limit {
            Limit::AtMost(c) => format!("{name} above {c}"),
            Limit::AtLeast(m) => format!("{name} below {m}"),
        };
        Counter {
            name: format!("{prefix}_{id}"),
            resource: name.to_string(),
            init,
            limit,
            changes,
            origin: Origin { span: origin.span, what },
        }
    };
    match kind {
        ResourceKind::Renewable { capacity } => {
            vec![counter("use", 0, Limit::AtMost(capacity), &|_, a| (a, -a))]
        }
        ResourceKind::Consumable { min, max, initial } => {
            let low = counter("low", initial, Limit::AtLeast(min), &|k, a| match k {
                UseKind::Consumption => (-a, 0),
                _ => (0, a),
            });
            let high = counter("high", initial, Limit::AtMost(max), &|k, a| match k {
                UseKind::Consumption => (0, -a),
                _ => (a, 0),
            });
            [low, high].into_iter().filter(Counter::can_pass).collect()
        }
    }
}
