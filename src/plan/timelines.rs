//! Timeline reading: the order of a timeline's tokens and where each one starts.
//!
//! A timeline's tokens are read as chains: a token starts where the token before it
//! in its chain ends. The joins come from the file in one of two ways:
//! - *written*: PLATINUm's exports (the 2016 GOAC plans, the grid plans) write a
//!   `MEETS` (or `MET_BY`) between two tokens of a timeline for every join, and list
//!   tokens in any order. A plan *writes its joins* when such relations join at least
//!   half of its pairs of consecutive tokens. Then only they join: a token no MEETS
//!   joins to a predecessor (the first of a chain, a token outside every chain) may
//!   start after the token before it ends — an unallocated interval lies between, its
//!   length decided by the relations. The first token of a timeline starts at 0 when
//!   its duration bound is its end bound (the exporter's mark of a start at 0: it
//!   writes the duration as end minus start), else when the relations say.
//! - *listed* (the plan2tiga examples, hand-written plans, PLATINUm's current exporter,
//!   which leaves out MEETS within a timeline): after the MEETS the file writes, each
//!   token is joined to the one listed before it where neither already has another
//!   join; the chains so formed follow one another with no gap, and the first token
//!   starts at time 0 — unless a `MEETS`/`MET_BY` relation
//!   joins its start to the end of a token of another timeline, which then decides it.
//!   Gaps are written as `unallocated` tokens.
//!
//! Chains follow one another in the order their first tokens are listed; W0331 says
//! where this order is not the listing. A MEETS that would give a token a second
//! predecessor or successor, or close a cycle, stays a plain relation (the temporal
//! network then finds the overlap it forces: E0331).
//!
//! [`read_timelines`] applies this to a plan (both syntaxes), setting
//! [`Token::joined`](crate::ir::Token::joined) and reordering tokens;
//! [`with_gaps`] makes every unallocated interval an explicit unallocated token, as the
//! lowerings need.

use crate::diagnostic::Diagnostic;
use crate::ir::stn::token_name;
use crate::ir::{Interval, Plan, RelationLibrary, Token, TokenPoint};
use crate::source::Origin;

/// Orders each timeline's tokens and sets which ones are joined to the token before
/// them (see the module documentation); W0331 where a chain's order is not the
/// listing's. Relations are renumbered with the tokens.
pub fn read_timelines(plan: &mut Plan) -> Vec<Diagnostic> {
    let mut links = same_timeline_links(plan);
    let writes_joins = writes_its_joins(plan, &links);
    let mut diags = Vec::new();
    let mut orders = Vec::new();
    for (tl, links) in links.iter_mut().enumerate() {
        let n = plan.timelines[tl].tokens.len();
        if !writes_joins {
            // listing joins neighbours, after the MEETS that the file writes
            links.extend((1..n).map(|k| (k - 1, k, usize::MAX)));
        }
        // chains in the order their first tokens are listed
        let chains = chains(n, links);
        // listed, every token follows the one before it; written, only the chains join
        let mut order: Vec<(usize, bool)> = chains
            .iter()
            .flat_map(|c| c.iter().enumerate().map(|(i, &k)| (k, i > 0 || !writes_joins)))
            .collect();
        if let Some(first) = order.first_mut() {
            let tok = &plan.timelines[tl].tokens[first.0];
            first.1 = if writes_joins {
                starts_at_zero(tok)
            } else {
                !start_decided(plan, plan.token_index(tl, first.0))
            };
        }
        if order.iter().enumerate().any(|(i, (k, _))| i != *k) {
            diags.push(disagreement(plan, tl, &order));
        }
        orders.push(order);
    }
    *plan = reordered(plan, &orders);
    diags
}

/// Does the plan write its joins, as PLATINUm's exports do? When MEETS relations join at
/// least half of the pairs of consecutive tokens of its timelines (a hand-written plan
/// may add a MEETS or two to a listing; an export writes one per join).
fn writes_its_joins(plan: &Plan, links: &[Vec<(usize, usize, usize)>]) -> bool {
    let pairs: usize = plan.timelines.iter().map(|t| t.tokens.len().saturating_sub(1)).sum();
    let joined: usize = links.iter().map(Vec::len).sum();
    joined > 0 && 2 * joined >= pairs
}

/// PLATINUm's exporter writes a token's duration bound as its end bound minus its start
/// bound: a token whose duration bound is its end bound started at 0 (the problem's
/// facts, `AT [0, 0]`). A first token written otherwise starts when the relations say.
fn starts_at_zero(tok: &crate::ir::Token) -> bool {
    tok.duration == tok.end
}

/// Does a MEETS/MET_BY relation with a token of another timeline decide the start of
/// token `g`?
fn start_decided(plan: &Plan, g: usize) -> bool {
    plan.relations.iter().any(|r| match RelationLibrary::normalise(&r.name).as_str() {
        "meets" => r.target == Some(g),
        "met-by" => r.reference == g && r.target.is_some(),
        _ => false,
    })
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

/// The chains of a timeline of `n` tokens joined by `links`, each in order, listed by
/// their first token. A join that would give a token a second predecessor or successor, or close a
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
    let point = |p: TokenPoint| p.renumbered(&map);
    let n = plan.tokens().count();
    // a relation naming no token of the plan (E0314) keeps its index
    let keep = |t: usize| if t < n { map(t) } else { t };
    for r in &mut plan.relations {
        r.target = r.target.map(&keep);
        r.reference = keep(r.reference);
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
            if !(tok.joined || k == 0 && start == Interval::exactly(0)) {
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
