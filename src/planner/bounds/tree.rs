//! A goal's requirement tree: the tokens its synchronizations force (recursively, where
//! the synchronization has one body and the token cannot be a fact, whose
//! synchronizations are never expanded), their ground parameters where constants fix
//! them, and the point constraints between them in a small temporal network solved by
//! Floyd-Warshall. Durations are those of the run nature plays at its longest (a value
//! whose end nature decides lasts its maximum), which every dynamically controllable
//! plan must survive; without nature ([`Model::nature`] `None`), the minimum.

use crate::ir::{Interval, SvId, TokenPoint, ValueId};
use crate::planner::model::{Model, PTerm, SyncBody};
use crate::syntax::ast::CmpOp;

/// A token the tree requires: a value with its arguments (a constant or unknown).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Req {
    pub sv: SvId,
    pub value: ValueId,
    pub args: Vec<Option<i64>>,
}

impl Req {
    /// Surely not the same ground value (another value, or a constant argument that
    /// differs): two tokens of a timeline that hold them are two tokens.
    pub fn differs(&self, other: &Req) -> bool {
        self.value != other.value
            || self
                .args
                .iter()
                .zip(&other.args)
                .any(|(a, b)| matches!((a, b), (Some(x), Some(y)) if x != y))
    }
}

/// One token of the tree; `fact_like`: it may be a fact (or a token of an observed
/// timeline), so its synchronization is not expanded and its duration is not nature's.
#[derive(Clone, Debug)]
pub struct TreeTok {
    pub req: Req,
    pub fact_like: bool,
}

/// Deeper synchronizations are not expanded (the bound stays sound, only weaker).
const MAX_DEPTH: usize = 3;
const MAX_TOKENS: usize = 24;
const INF: i64 = i64::MAX / 4;

/// The tree and its network: point 0 is time 0, token `k` has points `1 + 2k` (start)
/// and `2 + 2k` (end); `dist[a][b]` bounds `b − a` from above.
pub struct Tree {
    pub toks: Vec<TreeTok>,
    pub(super) edges: Vec<(usize, usize, i64)>,
    pub(super) dist: Vec<Vec<i64>>,
    /// The most tokens the tree expands to.
    cap: usize,
    /// Observed values the tree's tokens must lie within: (sv, value, latest end).
    pub windows: Vec<(SvId, ValueId, i64)>,
}

pub fn start(k: usize) -> usize {
    1 + 2 * k
}

pub fn end(k: usize) -> usize {
    2 + 2 * k
}

impl Tree {
    /// The tree of a token `root` (token 0), within `at` = its (start, end, duration)
    /// bounds; `observed` gives, for an observed value, the earliest start and the
    /// latest end of the tokens a target on it may unify with. `depth` = 0 expands
    /// only the root's own synchronization.
    pub fn new(
        m: &Model,
        root: TreeTok,
        at: [Interval; 3],
        observed: &dyn Fn(SvId, ValueId) -> Option<(i64, i64)>,
        depth: usize,
    ) -> Tree {
        Tree::with_cap(m, root, at, observed, depth, MAX_TOKENS)
    }

    /// As [`Tree::new`], expanding to at most `cap` tokens.
    pub(super) fn with_cap(
        m: &Model,
        root: TreeTok,
        at: [Interval; 3],
        observed: &dyn Fn(SvId, ValueId) -> Option<(i64, i64)>,
        depth: usize,
        cap: usize,
    ) -> Tree {
        let mut t =
            Tree { toks: Vec::new(), edges: Vec::new(), dist: Vec::new(), windows: vec![], cap };
        let k = t.push(m, root, observed);
        t.constrain(0, start(k), at[0]);
        t.constrain(0, end(k), at[1]);
        t.constrain(start(k), end(k), at[2]);
        t.expand(m, k, depth.min(MAX_DEPTH), observed);
        t.solve(m.horizon);
        t
    }

    pub(super) fn constrain(&mut self, a: usize, b: usize, i: Interval) {
        if let Some(u) = i.ub {
            self.edges.push((a, b, u));
        }
        self.edges.push((b, a, -i.lb));
    }

    pub(super) fn push(
        &mut self,
        m: &Model,
        tok: TreeTok,
        observed: &dyn Fn(SvId, ValueId) -> Option<(i64, i64)>,
    ) -> usize {
        let k = self.toks.len();
        let (sv, value) = (tok.req.sv, tok.req.value);
        let d = m.domain.state_vars[sv].values[value].duration;
        let nature = m.nature.as_ref().is_some_and(|n| n[sv][value]);
        let d = match d.ub {
            Some(u) if nature && !tok.fact_like => Interval::exactly(u),
            _ => d,
        };
        if m.domain.state_vars[sv].external
            && let Some((lb, ub)) = observed(sv, value)
        {
            self.edges.push((start(k), 0, -lb));
            self.edges.push((0, end(k), ub));
            self.windows.push((sv, value, ub));
        }
        self.toks.push(tok);
        self.constrain(start(k), end(k), d);
        k
    }

    /// Adds the targets of token `k`'s synchronization when it has a single body.
    pub(super) fn expand(
        &mut self,
        m: &Model,
        k: usize,
        depth: usize,
        observed: &dyn Fn(SvId, ValueId) -> Option<(i64, i64)>,
    ) {
        let req = self.toks[k].req.clone();
        let [body] = m.syncs[req.sv][req.value].as_slice() else { return };
        let vals = ground(body, &req.args);
        let mut ids = vec![k];
        for (j, target) in body.body.targets.iter().enumerate() {
            if self.toks.len() >= self.cap {
                return;
            }
            let args = body.scope.args[j + 1].iter().map(|&v| vals[v]).collect();
            let req = Req { sv: target.sv, value: target.value, args };
            let fact_like = target.flag != Some('!')
                && (m.domain.state_vars[target.sv].external || may_be_fact(m, &req));
            ids.push(self.push(m, TreeTok { req, fact_like }, observed));
        }
        let point = |p: TokenPoint| match p {
            TokenPoint::Start(i) => start(ids[i]),
            TokenPoint::End(i) => end(ids[i]),
            TokenPoint::Zero => 0,
        };
        for r in &body.body.relations {
            for c in &r.constraints {
                self.constrain(point(c.from), point(c.to), c.bounds);
            }
        }
        if depth > 0 {
            for &child in &ids[1..] {
                if !self.toks[child].fact_like {
                    self.expand(m, child, depth - 1, observed);
                }
            }
        }
    }

    pub(super) fn solve(&mut self, horizon: i64) {
        let n = 1 + 2 * self.toks.len();
        let mut d = vec![vec![INF; n]; n];
        for (i, row) in d.iter_mut().enumerate() {
            row[i] = 0;
            if i > 0 {
                row[0] = 0;
            }
        }
        d[0].iter_mut().skip(1).for_each(|x| *x = horizon);
        for &(a, b, w) in &self.edges {
            d[a][b] = d[a][b].min(w);
        }
        for k in 0..n {
            let through = d[k].clone();
            for row in d.iter_mut() {
                let dik = row[k];
                if dik >= INF {
                    continue;
                }
                for (x, &kj) in row.iter_mut().zip(&through) {
                    let w = dik + kj;
                    if w < *x {
                        *x = w;
                    }
                }
            }
        }
        self.dist = d;
    }

    /// The constraints cannot hold together (a negative cycle).
    pub fn inconsistent(&self) -> bool {
        (0..self.dist.len()).any(|i| self.dist[i][i] < 0)
    }

    /// The least `b − a` the tree allows.
    pub fn least(&self, a: usize, b: usize) -> i64 {
        -self.dist[b][a]
    }

    /// The most `b − a` the tree allows.
    pub fn most(&self, a: usize, b: usize) -> i64 {
        self.dist[a][b]
    }

    /// Whether token `outer` surely holds all the time token `inner` does.
    pub fn contains(&self, outer: usize, inner: usize) -> bool {
        self.least(start(outer), start(inner)) >= 0 && self.least(end(inner), end(outer)) >= 0
    }

    /// The tokens that hold throughout token `x`, one per timeline (`x` itself first).
    pub fn snapshot(&self, x: usize) -> Vec<Req> {
        let mut out: Vec<Req> = vec![self.toks[x].req.clone()];
        for (r, tok) in self.toks.iter().enumerate() {
            if r != x && self.contains(r, x) && !out.iter().any(|q| q.sv == tok.req.sv) {
                out.push(tok.req.clone());
            }
        }
        out
    }
}

/// The values of a body's variables that constants fix, from the trigger's arguments
/// and the body's equalities.
fn ground(body: &SyncBody, trigger: &[Option<i64>]) -> Vec<Option<i64>> {
    let scope = &body.scope;
    let mut vals: Vec<Option<i64>> = vec![None; scope.vars];
    for (&v, a) in scope.args[0].iter().zip(trigger) {
        vals[v] = *a;
    }
    let value = |vals: &[Option<i64>], t: PTerm| match t {
        PTerm::Var(v) => vals[v],
        PTerm::Const(c) => Some(c),
    };
    let mut changed = true;
    while changed {
        changed = false;
        for c in scope.constraints.iter().filter(|c| c.op == CmpOp::Eq) {
            for (from, to) in [(c.lhs, c.rhs), (c.rhs, c.lhs)] {
                if let (Some(x), PTerm::Var(v)) = (value(&vals, from), to)
                    && vals[v].is_none()
                {
                    vals[v] = Some(x);
                    changed = true;
                }
            }
        }
    }
    vals
}

/// A fact of the problem might be this token (same value, no constant that differs).
pub fn may_be_fact(m: &Model, req: &Req) -> bool {
    m.elements.iter().any(|e| {
        !e.goal
            && e.sv == req.sv
            && !Req { sv: e.sv, value: e.value, args: e.args.clone() }.differs(req)
    })
}

/// The token a problem's element asks for.
pub fn req_of(e: &crate::planner::model::Element) -> Req {
    Req { sv: e.sv, value: e.value, args: e.args.clone() }
}
