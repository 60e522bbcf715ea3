//! Timeline reading: the order of a timeline's tokens and where each one starts.
//!
//! A plan file says in one of two ways that a token starts where another ends:
//! - by relations: `MEETS` (or `MET_BY`) between two tokens of one timeline, as
//!   PLATINUm's exports write every join (the 2016 GOAC plans and the grid plans). A
//!   timeline with such relations is read as its MEETS chains: a token starts where the
//!   token its MEETS names ends, wherever it is listed. A token no chain joins to a
//!   predecessor (the first of a chain, a token outside every chain) may start after
//!   the token before it ends: an unallocated interval lies between, as long as the
//!   relations decide. Chains are ordered by the earliest start of their first token
//!   that the plan's constraints allow (then by listing); W0331 says when this order is
//!   not the one listed.
//! - by listing (the plan2tiga examples, hand-written plans, PLATINUm's current
//!   exporter, which leaves out MEETS within a timeline): a timeline without such
//!   relations is read in its listing order, each token starting where the one listed
//!   before it ends. Gaps are written as `unallocated` tokens.
//!
//! The first token of a timeline starts at time 0 — unless the plan writes its joins
//! (it has a MEETS within some timeline: then a start at 0 would be written too, and
//! is not), or a `MEETS`/`MET_BY` relation joins the first token's start to the end of a
//! token of another timeline; then an unallocated interval may lie before it.
//!
//! [`read_timelines`] applies this to a plan (both syntaxes), setting
//! [`Token::joined`](crate::ir::Token::joined) and reordering tokens;
//! [`with_gaps`] makes every unallocated interval an explicit unallocated token, as the
//! lowerings need.

use crate::diagnostic::Diagnostic;
use crate::ir::stn::{Stn, token_name};
use crate::ir::{Interval, Plan, RelationLibrary, Token, TokenPoint};
use crate::source::Origin;

/// Orders each timeline's tokens and sets which ones are joined to the token before
/// them (see the module documentation); W0331 where a chain's order is not the
/// listing's. Relations are renumbered with the tokens.
pub fn read_timelines(plan: &mut Plan) -> Vec<Diagnostic> {
    let links = same_timeline_links(plan);
    let writes_joins = links.iter().any(|l| !l.is_empty());
    let chains: Vec<Vec<Vec<usize>>> = (0..plan.timelines.len())
        .map(|tl| chains(plan.timelines[tl].tokens.len(), &links[tl]))
        .collect();
    let starts = if writes_joins { earliest_starts(plan, &chains) } else { None };
    let mut diags = Vec::new();
    let mut orders = Vec::new();
    for (tl, mut cs) in chains.into_iter().enumerate() {
        if links[tl].is_empty() {
            orders.push(listed_order(plan, tl, writes_joins));
            continue;
        }
        cs.sort_by_key(|c| (starts.as_ref().map(|s| s[tl][c[0]]), c[0]));
        let order: Vec<(usize, bool)> =
            cs.iter().flat_map(|c| c.iter().enumerate().map(|(i, &k)| (k, i > 0))).collect();
        if order.iter().enumerate().any(|(i, (k, _))| i != *k) {
            diags.push(disagreement(plan, tl, &order));
        }
        orders.push(order);
    }
    *plan = reordered(plan, &orders);
    diags
}

/// Per timeline, the MEETS joins `(before, after, relation)` between two of its tokens
/// (positions in the timeline), in the order of the relations.
fn same_timeline_links(plan: &Plan) -> Vec<Vec<(usize, usize, usize)>> {
    let mut links = vec![Vec::new(); plan.timelines.len()];
    for (ri, r) in plan.relations.iter().enumerate() {
        let Some(target) = r.target else { continue };
        let (a, b) = match RelationLibrary::normalise(&r.name).as_str() {
            "meets" => (r.reference, target),
            "met-by" => (target, r.reference),
            _ => continue,
        };
        if let (Some((ta, ka)), Some((tb, kb))) = (plan.token_at(a), plan.token_at(b))
            && ta == tb
            && ka != kb
        {
            links[ta].push((ka, kb, ri));
        }
    }
    links
}

/// The MEETS chains of a timeline of `n` tokens, each in order, listed by their first
/// token. A join that would give a token a second predecessor or successor, or close a
/// cycle, is left to the temporal network as a plain relation (where it makes two
/// tokens overlap, the plan check says so: E0331).
fn chains(n: usize, links: &[(usize, usize, usize)]) -> Vec<Vec<usize>> {
    let mut succ: Vec<Option<usize>> = vec![None; n];
    let mut pred: Vec<Option<usize>> = vec![None; n];
    for &(a, b, _) in links {
        if succ[a].is_some() || pred[b].is_some() || reaches(&succ, b, a) {
            continue;
        }
        succ[a] = Some(b);
        pred[b] = Some(a);
    }
    (0..n)
        .filter(|&k| pred[k].is_none())
        .map(|head| {
            let mut chain = vec![head];
            while let Some(next) = succ[*chain.last().expect("non-empty")] {
                chain.push(next);
            }
            chain
        })
        .collect()
}

fn reaches(succ: &[Option<usize>], from: usize, to: usize) -> bool {
    let mut k = from;
    loop {
        if k == to {
            return true;
        }
        match succ[k] {
            Some(next) => k = next,
            None => return false,
        }
    }
}

/// Listing order; every token joined, the first to time 0 unless the plan writes its
/// joins (`free_first`) or a MEETS/MET_BY relation with a token of another timeline
/// decides its start.
fn listed_order(plan: &Plan, tl: usize, free_first: bool) -> Vec<(usize, bool)> {
    let n = plan.timelines[tl].tokens.len();
    let first = (n > 0).then(|| plan.token_index(tl, 0));
    let decided = free_first
        || first.is_some_and(|f| {
            plan.relations.iter().any(|r| match RelationLibrary::normalise(&r.name).as_str() {
                "meets" => r.target == Some(f),
                "met-by" => r.reference == f && r.target.is_some(),
                _ => false,
            })
        });
    (0..n).map(|k| (k, k > 0 || !decided)).collect()
}

/// The earliest start of every token (per timeline, by position) that the plan's
/// constraints allow with the chains joined and no order between chains; `None` when
/// those constraints are already inconsistent (the plan check reports it).
fn earliest_starts(plan: &Plan, chains: &[Vec<Vec<usize>>]) -> Option<Vec<Vec<i64>>> {
    let orders: Vec<Vec<(usize, bool)>> = chains
        .iter()
        .map(|cs| cs.iter().flat_map(|c| c.iter().enumerate().map(|(i, &k)| (k, i > 0))).collect())
        .collect();
    let provisional = reordered(plan, &orders);
    let mut stn = Stn::from_plan(&provisional, None, None);
    stn.constraints.retain(|c| c.gap.is_none());
    let tight = stn.propagate().ok()?;
    let mut out: Vec<Vec<i64>> = plan.timelines.iter().map(|t| vec![0; t.tokens.len()]).collect();
    for (tl, order) in orders.iter().enumerate() {
        for (pos, &(k, _)) in order.iter().enumerate() {
            out[tl][k] = tight.start[provisional.token_index(tl, pos)].lb;
        }
    }
    Some(out)
}

/// W0331: the MEETS chains order the timeline otherwise than its listing.
fn disagreement(plan: &Plan, tl: usize, order: &[(usize, bool)]) -> Diagnostic {
    let t = &plan.timelines[tl];
    let ids = |ks: &mut dyn Iterator<Item = usize>| {
        ks.map(|k| t.tokens[k].id.clone()).collect::<Vec<_>>().join(", ")
    };
    let read = ids(&mut order.iter().map(|(k, _)| *k));
    let listed = ids(&mut (0..t.tokens.len()));
    let first = order.iter().enumerate().find(|(i, (k, _))| i != k).map(|(_, (k, _))| *k);
    let mut d = Diagnostic::warning(
        "W0331",
        format!("the tokens of `{}` are read in the order of their MEETS chains: {read}", t.name),
    )
    .note(format!("listed: {listed}"));
    if let Some(s) = t.origin.span {
        d = d.at(s, "this timeline");
    }
    if let Some(s) = first.and_then(|k| t.tokens[k].origin.span) {
        d = d.also(s, "listed out of its place");
    }
    d.help("a token starts where the token its MEETS relation names ends, wherever it is listed")
}

/// The plan with each timeline's tokens in `orders[tl]` (positions in the old
/// timeline, with the new `joined`), relations renumbered.
fn reordered(plan: &Plan, orders: &[Vec<(usize, bool)>]) -> Plan {
    let mut new_index = vec![0; plan.tokens().count()];
    let mut out = plan.clone();
    let mut next = 0;
    for (tl, order) in orders.iter().enumerate() {
        out.timelines[tl].tokens = order
            .iter()
            .map(|&(k, joined)| {
                new_index[plan.token_index(tl, k)] = next;
                next += 1;
                Token { joined, ..plan.timelines[tl].tokens[k].clone() }
            })
            .collect();
    }
    renumber(&mut out, |g| new_index[g]);
    out
}

fn renumber(plan: &mut Plan, map: impl Fn(usize) -> usize) {
    let point = |p: TokenPoint| match p {
        TokenPoint::Start(t) => TokenPoint::Start(map(t)),
        TokenPoint::End(t) => TokenPoint::End(map(t)),
        TokenPoint::Zero => TokenPoint::Zero,
    };
    let n = plan.tokens().count();
    for r in &mut plan.relations {
        // a relation naming no token of the plan (E0314) keeps its index
        let keep = |t: usize| if t < n { map(t) } else { t };
        r.reference = keep(r.reference);
        r.target = r.target.map(keep);
        for c in &mut r.constraints {
            let inside = |p: TokenPoint| match p {
                TokenPoint::Start(t) | TokenPoint::End(t) => t < n,
                TokenPoint::Zero => true,
            };
            if inside(c.from) && inside(c.to) {
                c.from = point(c.from);
                c.to = point(c.to);
            }
        }
    }
}

/// The plan with an explicit unallocated token before every token that is not joined
/// to the one before it: the gap's end is that token's start, bounded by `starts`
/// (its tightened start, per global token index) or else by the horizon; its duration
/// is free. A first token whose start is fixed at 0 is joined instead. The result has
/// every token joined, as the lowerings read plans; relations are renumbered.
pub fn with_gaps(plan: &Plan, starts: Option<&[Interval]>) -> Plan {
    let mut out = plan.clone();
    let mut new_index = vec![0; plan.tokens().count()];
    let mut next = 0;
    for (tl, t) in plan.timelines.iter().enumerate() {
        let mut tokens = Vec::new();
        for (k, tok) in t.tokens.iter().enumerate() {
            let g = plan.token_index(tl, k);
            let start = starts.map_or(Interval::new(0, Some(plan.horizon)), |s| s[g]);
            if !tok.joined && !(k == 0 && start == Interval::exactly(0)) {
                tokens.push(gap_before(plan, tl, k, start));
                next += 1;
            }
            new_index[g] = next;
            next += 1;
            tokens.push(Token { joined: true, ..tok.clone() });
        }
        out.timelines[tl].tokens = tokens;
    }
    renumber(&mut out, |g| new_index[g]);
    out
}

fn gap_before(plan: &Plan, tl: usize, k: usize, start: Interval) -> Token {
    let t = &plan.timelines[tl];
    let tok = &t.tokens[k];
    let mut id = format!("gap_{}", tok.id);
    while t.tokens.iter().any(|o| o.id == id) {
        id.push('_');
    }
    let what = format!("unallocated interval before {}", token_name(plan, plan.token_index(tl, k)));
    Token {
        id,
        value: String::new(),
        params: Vec::new(),
        end: start,
        duration: Interval::ANY_NONNEG,
        controllable: None,
        unallocated: true,
        joined: true,
        origin: Origin { span: tok.origin.span, what },
    }
}
