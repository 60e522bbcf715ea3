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
use crate::ta::{
    BinOp, ClockAtom, ClockId, Edge, Expr, LocId, Network, Prop, RESOURCE_OBSERVER, Rel, VarId,
    VarKind,
};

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

/// The counters' variables in a network being built (in the counters' order), and
/// `res_clock`, reset whenever one changes (none without counters). Both encodings
/// declare, change and check them alike; what differs is which edges carry a change.
#[derive(Debug, Default)]
pub struct CounterVars {
    vars: Vec<VarId>,
    clock: Option<ClockId>,
}

impl CounterVars {
    /// Declares the variables of `counters`, each at `init` of its counter, and
    /// `res_clock`.
    pub fn declare(
        net: &mut Network,
        counters: &[Counter],
        init: impl Fn(&Counter) -> i64,
    ) -> Self {
        let mut vars = Vec::new();
        for c in counters {
            let (min, max) = c.range();
            let origin = Origin::generated(format!("{} {RESOURCE_OBSERVER}", c.origin.what));
            vars.push(net.add_var(c.name.clone(), VarKind::Int { min, max }, init(c), origin));
        }
        let clock = (!counters.is_empty()).then(|| {
            net.add_clock(
                "res_clock",
                Origin::generated("time since a resource counter last changed"),
            )
        });
        CounterVars { vars, clock }
    }

    /// The updates of an edge of timeline `tl`, where `delta` says what each change of
    /// that timeline adds, with the reset of `res_clock` when there are any.
    pub fn update(
        &self,
        counters: &[Counter],
        tl: usize,
        delta: impl Fn(&Change) -> i64,
        e: &mut Edge,
    ) {
        let mut changed = false;
        for (c, &var) in counters.iter().zip(&self.vars) {
            let d: i64 = c.changes.iter().filter(|x| x.timeline == tl).map(&delta).sum();
            if d != 0 {
                let op = if d > 0 { BinOp::Add } else { BinOp::Sub };
                e.updates.push((var, Expr::bin(op, Expr::Var(var), Expr::Int(d.abs()))));
                changed = true;
            }
        }
        if let (true, Some(clock)) = (changed, self.clock) {
            e.resets.push((clock, 0));
        }
    }

    /// The observer's edges (nature's) from `ok` to `err`: a counter past its limit for
    /// some time.
    pub fn checks(&self, counters: &[Counter], ok: LocId, err: LocId) -> Vec<Edge> {
        let Some(clock) = self.clock else { return Vec::new() };
        let check = |(c, &var): (&Counter, &VarId)| {
            let mut e = Edge::new(ok, err, false, c.origin.clone());
            e.guard.and_data(c.passed(var));
            e.guard.clocks.push(ClockAtom::new(clock, Rel::Gt, 0));
            e
        };
        counters.iter().zip(&self.vars).map(check).collect()
    }

    /// Every counter within its limit (for a goal).
    pub fn within(&self, counters: &[Counter]) -> Vec<Prop> {
        let within = |(c, &var): (&Counter, &VarId)| Prop::Data(Expr::Not(Box::new(c.passed(var))));
        counters.iter().zip(&self.vars).map(within).collect()
    }

    /// Whether there are counters (and so `res_clock`).
    pub fn any(&self) -> bool {
        self.clock.is_some()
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
