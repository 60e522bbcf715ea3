//! The resource profile of a plan (docs/resources.md, *Plans with resources*), on the
//! plan's temporal network ([`Stn::from_plan`], which holds the resource tokens and the
//! relations that name them):
//!
//! - a **renewable** resource is overloaded when some of its tokens can all hold at one
//!   instant of an execution and their amounts exceed the capacity (E0332). Two tokens
//!   may overlap unless the network orders them; a set is confirmed by adding "each
//!   starts before every other ends" to the network and propagating, which also gives
//!   the window where they meet. The set reported is minimal (a *minimal critical set*:
//!   leave any token out and the rest fit);
//! - a **consumable** resource's level changes by a token's amount at an instant of the
//!   token the plan does not fix, so the worst case is taken (E0333): before a
//!   consumption starts, every consumption that may come before it has happened and only
//!   the productions that surely end before it; before a production, the converse. The
//!   level must stay within `[min, max]` in every execution;
//! - a domain whose synchronizations use a resource, and a plan with no timeline of it
//!   even after [`derive_resources`](super::derive_resources) (W0334 says why), cannot be
//!   checked for that resource (W0332: PLATINUm's plan text has none).

use crate::diagnostic::Diagnostic;
use crate::ir::stn::{PointId, Stn};
use crate::ir::{Domain, Interval, Plan, ResourceKind, Token, UseKind};
use crate::source::Origin;

/// At most this many candidate sets are confirmed on the network per resource.
const MAX_CANDIDATES: usize = 2000;

/// A resource token of the plan: its global index, its kind and amount.
#[derive(Clone, Copy, Debug)]
struct Use {
    g: usize,
    kind: UseKind,
    amount: i64,
}

/// E0332, E0333 and W0332 on `plan` over `domain`, whose network is `stn`.
pub fn check_profile(plan: &Plan, domain: &Domain, stn: &Stn) -> Vec<Diagnostic> {
    let mut diags = Vec::new();
    let dist = Distances::new(plan, stn);
    for (ri, res) in domain.resources.iter().enumerate() {
        let Some(r) = plan.resources.iter().position(|tl| res.named(&tl.name)) else {
            if used_by_syncs(domain, ri) {
                let d = Diagnostic::warning(
                        "W0332",
                        format!("the plan has no timeline of the resource {}: its profile is not checked", res.qualified_name()),
                    )
                    .note("the domain's synchronizations use it, and its tokens could not be derived from them (W0334); PLATINUm's plan text lists state variables only (docs/resources.md)");
                diags.push(match plan.origin.span {
                    Some(s) => d.at(s, "no resource timeline in this plan"),
                    None => d,
                });
            }
            continue;
        };
        let uses: Vec<Use> = plan.resources[r]
            .tokens
            .iter()
            .enumerate()
            .filter_map(|(k, t)| {
                let amount = t.params.first()?.parse().ok()?;
                Some(Use {
                    g: plan.resource_token_index(r, k),
                    kind: UseKind::from_name(&t.value)?,
                    amount,
                })
            })
            .collect();
        match res.kind {
            ResourceKind::Renewable { capacity } => {
                if let Some((set, window)) = critical_set(stn, &dist, &uses, capacity) {
                    diags.push(overloaded(plan, &res.qualified_name(), capacity, &set, window));
                }
            }
            ResourceKind::Consumable { min, max, initial } => {
                let name = res.qualified_name();
                diags.extend(level(plan, stn, &dist, &uses, &name, [min, max, initial]));
            }
        }
    }
    diags
}

fn used_by_syncs(domain: &Domain, r: usize) -> bool {
    domain.syncs.iter().flat_map(|s| &s.bodies).flat_map(|b| &b.uses).any(|u| u.resource == r)
}

/// Shortest paths from the points of the resource tokens (`b − a ≤ d(a, b)`).
pub(super) struct Distances {
    from: std::collections::HashMap<PointId, Vec<Option<i64>>>,
}

impl Distances {
    pub(super) fn new(plan: &Plan, stn: &Stn) -> Distances {
        let edges = stn.edges();
        let n = stn.points.len();
        let mut from = std::collections::HashMap::new();
        for g in plan.token_count()..plan.token_count() + plan.resource_tokens().count() {
            for p in [stn.start(g), stn.end(g)] {
                from.entry(p).or_insert_with(|| bellman_ford(n, &edges, p));
            }
        }
        Distances { from }
    }

    fn get(&self, a: PointId, b: PointId) -> Option<i64> {
        self.from.get(&a).and_then(|d| d[b])
    }

    /// Use `a` ends before use `b` starts in every execution: `e_a − s_b ≤ 0`.
    pub(super) fn ordered(&self, stn: &Stn, a: usize, b: usize) -> bool {
        self.get(stn.start(b), stn.end(a)).is_some_and(|d| d <= 0)
    }

    /// Some execution has `s_a < e_b` and `s_b < e_a` (integer times).
    pub(super) fn may_overlap(&self, stn: &Stn, a: usize, b: usize) -> bool {
        let longer = |x: usize, y: usize| self.get(stn.start(x), stn.end(y)).is_none_or(|d| d >= 1);
        longer(a, b) && longer(b, a)
    }
}

/// Single-source shortest paths (the network is consistent when this runs).
fn bellman_ford(n: usize, edges: &[crate::ir::stn::Edge], src: PointId) -> Vec<Option<i64>> {
    let mut d: Vec<Option<i64>> = vec![None; n];
    d[src] = Some(0);
    for _ in 0..n {
        let mut changed = false;
        for e in edges {
            if let Some(x) = d[e.from] {
                let y = x.saturating_add(e.weight);
                if d[e.to].is_none_or(|v| y < v) {
                    d[e.to] = Some(y);
                    changed = true;
                }
            }
        }
        if !changed {
            break;
        }
    }
    d
}

/// A minimal critical set of `uses` confirmed on the network, with the window in
/// which its tokens can all hold.
fn critical_set(
    stn: &Stn,
    dist: &Distances,
    uses: &[Use],
    capacity: i64,
) -> Option<(Vec<Use>, Interval)> {
    let mut order: Vec<usize> = (0..uses.len()).filter(|&i| uses[i].amount > 0).collect();
    order.sort_by_key(|&i| std::cmp::Reverse(uses[i].amount));
    let mut search = Search { stn, dist, uses, capacity, tried: 0, found: None };
    search.grow(&order, &mut Vec::new(), 0);
    search.found
}

struct Search<'a> {
    stn: &'a Stn,
    dist: &'a Distances,
    uses: &'a [Use],
    capacity: i64,
    tried: usize,
    found: Option<(Vec<Use>, Interval)>,
}

impl Search<'_> {
    /// Depth-first over sets of uses that may overlap two by two, by decreasing amount;
    /// a set that exceeds the capacity is made minimal and confirmed.
    fn grow(&mut self, cands: &[usize], set: &mut Vec<usize>, sum: i64) -> bool {
        if sum > self.capacity {
            self.tried += 1;
            let minimal = self.minimal(set);
            if let Some(window) = self.meet(&minimal) {
                self.found = Some((minimal.iter().map(|&i| self.uses[i]).collect(), window));
                return true;
            }
            return self.tried >= MAX_CANDIDATES;
        }
        for (k, &u) in cands.iter().enumerate() {
            let rest: i64 = cands[k..].iter().map(|&c| self.uses[c].amount).sum();
            if sum + rest <= self.capacity {
                return false;
            }
            let (gu, stn, dist) = (self.uses[u].g, self.stn, self.dist);
            let next: Vec<usize> = cands[k + 1..]
                .iter()
                .copied()
                .filter(|&c| dist.may_overlap(stn, gu, self.uses[c].g))
                .collect();
            set.push(u);
            if self.grow(&next, set, sum + self.uses[u].amount) {
                return true;
            }
            set.pop();
        }
        false
    }

    /// `set` less its smallest uses while the rest still exceed the capacity.
    fn minimal(&self, set: &[usize]) -> Vec<usize> {
        let mut out = set.to_vec();
        out.sort_by_key(|&i| self.uses[i].amount);
        let mut k = 0;
        while k < out.len() {
            let total: i64 = out.iter().map(|&i| self.uses[i].amount).sum();
            if total - self.uses[out[k]].amount > self.capacity {
                out.remove(k);
            } else {
                k += 1;
            }
        }
        out
    }

    /// The window where the tokens of `set` can all hold at once, if any execution has one.
    fn meet(&self, set: &[usize]) -> Option<Interval> {
        let mut net = self.stn.clone();
        for &a in set {
            for &b in set.iter().filter(|&&b| b != a) {
                let (s, e) = (net.start(self.uses[a].g), net.end(self.uses[b].g));
                net.require(s, e, Interval::new(1, None), Origin::generated("overlap"), None);
            }
        }
        let tight = net.propagate().ok()?;
        let from = set.iter().map(|&i| tight.start[self.uses[i].g].lb).max()?;
        let to = set.iter().filter_map(|&i| tight.end[self.uses[i].g].ub).min();
        Some(Interval::new(from, to))
    }
}

fn token(plan: &Plan, g: usize) -> &Token {
    let (r, k) = plan.resource_token_at(g).expect("a resource token");
    &plan.resources[r].tokens[k]
}

fn overloaded(plan: &Plan, res: &str, capacity: i64, set: &[Use], window: Interval) -> Diagnostic {
    let total: i64 = set.iter().map(|u| u.amount).sum();
    let names: Vec<String> =
        set.iter().map(|u| format!("{} ({})", token(plan, u.g).id, u.amount)).collect();
    let mut d = Diagnostic::error(
        "E0332",
        format!(
            "the resource {res} can be overloaded: {} may hold together, {total} > {capacity}",
            names.join(", ")
        ),
    );
    for u in set {
        let t = token(plan, u.g);
        d = match t.origin.span {
            Some(s) => d.at(s, format!("{} of {res}", t.value)),
            None => d,
        };
    }
    d.note(format!("they can all hold within {window} (a minimal critical set: without any one of them the rest fit)"))
        .help("order two of them (`a BEFORE [0, +INF] b;`), or let `tgac plan` schedule the resource")
}

/// E0333 for the first use at which the level can leave `[min, max]` (see the module).
fn level(
    plan: &Plan,
    stn: &Stn,
    dist: &Distances,
    uses: &[Use],
    res: &str,
    [min, max, initial]: [i64; 3],
) -> Option<Diagnostic> {
    for x in uses {
        let consumes = x.kind == UseKind::Consumption;
        let (down, up) = if consumes {
            (UseKind::Consumption, UseKind::Production)
        } else {
            (UseKind::Production, UseKind::Consumption)
        };
        let same: Vec<&Use> = uses
            .iter()
            .filter(|u| u.kind == down && (u.g == x.g || !dist.ordered(stn, x.g, u.g)))
            .collect();
        let before: i64 = uses
            .iter()
            .filter(|u| u.kind == up && dist.ordered(stn, u.g, x.g))
            .map(|u| u.amount)
            .sum();
        let moved: i64 = same.iter().map(|u| u.amount).sum();
        let (worst, bad, bound) = if consumes {
            let l = initial + before - moved;
            (l, l < min, format!("below its minimum {min}"))
        } else {
            let l = initial - before + moved;
            (l, l > max, format!("above its maximum {max}"))
        };
        if !bad {
            continue;
        }
        let t = token(plan, x.g);
        let names: Vec<String> = same.iter().map(|u| token(plan, u.g).id.clone()).collect();
        let d = Diagnostic::error(
            "E0333",
            format!("the level of {res} can reach {worst} at {}, {bound}", t.id),
        );
        let d = match t.origin.span {
            Some(s) => d.at(s, format!("{}({})", t.value, x.amount)),
            None => d,
        };
        return Some(
            d.note(format!(
                "from {initial}, in the worst execution the {} {} have happened by then, and only the {} that surely end before it",
                if consumes { "consumptions" } else { "productions" },
                names.join(", "),
                if consumes { "productions" } else { "consumptions" }
            ))
            .help(if consumes {
                "order a production before it (`p BEFORE [0, +INF] c;`)"
            } else {
                "order a consumption before it (`c BEFORE [0, +INF] p;`)"
            }),
        );
    }
    None
}
