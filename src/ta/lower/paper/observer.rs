//! The Observer of the paper encoding (its Figure 4): `OK` and `ERR`, only nature's
//! edges, each guarded by a violation: a plan value the state variable does not hold, a
//! requirement past its deadline, a controller's value past its maximal duration, or a
//! synchronization of the domain that does not hold.

use super::super::at;
use super::Lowering;
use crate::diagnostic::Diagnostic;
use crate::ir::{PointConstraint, TokenPoint};
use crate::source::Origin;
use crate::ta::*;

impl<'a> Lowering<'a> {
    pub(super) fn observer(&mut self) {
        let mut obs = Automaton::new(
            "Observer",
            Origin::generated(
                "checks the plan's values, requirements and the domain's synchronizations",
            ),
        );
        let ok = obs.add_location("OK", Vec::new(), Origin::generated("no violation so far"));
        let err = obs.add_location("ERR", Vec::new(), Origin::generated("a violation happened"));
        let mut edges = Vec::new();
        if let Some(channel) = self.violation {
            let mut e =
                Edge::new(ok, err, false, Origin::generated("a nature's move broke a requirement"));
            e.sync = Some(SyncLabel { channel, dir: SyncDir::Receive });
            edges.push(e);
        }
        self.value_checks(ok, err, &mut edges);
        for d in &self.deadlines {
            let mut e = Edge::new(ok, err, false, d.origin.clone());
            if let Some(x) = self.done(d.since) {
                e.guard.and_data(x);
            }
            if let Some(x) = self.not_done(d.event) {
                e.guard.and_data(x);
            }
            e.guard.clocks.push(ClockAtom::new(self.event_clock[&d.since], Rel::Gt, d.delay));
            edges.push(e);
        }
        self.value_deadlines(ok, err, &mut edges);
        self.sync_checks(ok, err, &mut edges);
        obs.edges = edges;
        self.net.automata.push(obs);
        let observer = self.net.automata.len() - 1;
        let goal = Prop::And(
            self.tls
                .iter()
                .filter(|t| !t.locs.is_empty())
                .map(|t| Prop::At(t.aut, t.goal))
                .collect(),
        );
        self.net.queries.push(Query::Until { safe: Prop::At(observer, ok), goal });
    }

    /// The domain's maximal durations of the controller's values (nature's are invariants).
    fn value_deadlines(&self, ok: LocId, err: LocId, edges: &mut Vec<Edge>) {
        for (&sv_id, &var) in &self.sv_value_var {
            let tl = self.res.timeline_sv.iter().position(|&s| s == sv_id).expect("timeline");
            let sv = &self.domain.state_vars[sv_id];
            for (a, v) in sv.values.iter().enumerate() {
                let Some(u) = v.duration.ub else { continue };
                if !self.sv_value_controllable(tl, a) {
                    continue;
                }
                let mut e = Edge::new(
                    ok,
                    err,
                    false,
                    Origin { span: v.origin.span, what: format!("maximal duration of {}", v.name) },
                );
                e.guard.clocks.push(ClockAtom::new(self.tls[tl].sv_clock, Rel::Gt, u));
                // the last token too: its end releases the state variable (`val` changes)
                e.guard.and_data(Expr::var_cmp(var, BinOp::Eq, a as i64));
                edges.push(e);
            }
        }
    }

    /// The plan's value and the state variable's value agree (Fig. 4, first part).
    fn value_checks(&self, ok: LocId, err: LocId, edges: &mut Vec<Edge>) {
        for (tl, t) in self.plan.timelines.iter().enumerate() {
            let var = self.sv_value_var.get(&self.res.timeline_sv[tl]);
            for k in 0..t.tokens.len() {
                let mut e = Edge::new(
                    ok,
                    err,
                    false,
                    Origin {
                        span: t.tokens[k].origin.span,
                        what: format!("value of token {}", t.tokens[k].id),
                    },
                );
                e.guard.and_data(Expr::var_cmp(self.tls[tl].step, BinOp::Eq, k as i64));
                e.guard.and_data(Expr::var_cmp(
                    *var.expect("declared"),
                    BinOp::Ne,
                    self.value_of(tl, k) as i64,
                ));
                edges.push(e);
            }
        }
    }

    /// Synchronizations whose relations make the trigger lie within targets, checked
    /// as in Fig. 4: both clocks positive, trigger value on, target value off.
    fn sync_checks(&mut self, ok: LocId, err: LocId, edges: &mut Vec<Edge>) {
        let tl_of_sv = |sv: usize| {
            self.res
                .timeline_sv
                .iter()
                .position(|&s| s == sv)
                .filter(|&tl| !self.plan.timelines[tl].tokens.is_empty())
        };
        for s in &self.domain.syncs {
            let Some(ttl) = tl_of_sv(s.sv) else { continue };
            let mut bodies: Vec<Vec<(usize, usize)>> = Vec::new();
            let mut partial = false;
            for b in &s.bodies {
                let mut within = Vec::new();
                for (i, t) in b.targets.iter().enumerate() {
                    let contained = contains_trigger(b, i + 1);
                    match tl_of_sv(t.sv) {
                        Some(tl) if contained && t.sv != s.sv => within.push((tl, t.value)),
                        _ => partial = true,
                    }
                }
                bodies.push(within);
            }
            if partial || bodies.iter().any(Vec::is_empty) {
                let d = Diagnostic::warning(
                    "W0508",
                    "this synchronization is checked only in part: the Observer encodes containment (DURING, EQUALS) of the trigger in targets on the plan's timelines",
                );
                self.diags.push(at(d, &s.origin, "partly encoded"));
            }
            if bodies.is_empty() || bodies.iter().any(Vec::is_empty) {
                continue;
            }
            let mut combos: Vec<Vec<(usize, usize)>> = vec![Vec::new()];
            for b in &bodies {
                combos = combos
                    .iter()
                    .flat_map(|c| b.iter().map(move |t| [c.clone(), vec![*t]].concat()))
                    .take(64)
                    .collect();
            }
            for combo in combos {
                let mut e = Edge::new(ok, err, false, s.origin.clone());
                e.guard.clocks.push(ClockAtom::new(self.tls[ttl].sv_clock, Rel::Gt, 0));
                e.guard.and_data(Expr::var_cmp(
                    self.sv_value_var[&s.sv],
                    BinOp::Eq,
                    s.value as i64,
                ));
                for (tl, value) in combo {
                    let c = ClockAtom::new(self.tls[tl].sv_clock, Rel::Gt, 0);
                    if !e.guard.clocks.contains(&c) {
                        e.guard.clocks.push(c);
                    }
                    let (sv, var) =
                        (self.res.timeline_sv[tl], self.sv_value_var[&self.res.timeline_sv[tl]]);
                    e.guard.and_data(Expr::var_cmp(var, BinOp::Ne, value as i64));
                    // a released target is no longer planned: nothing to check against
                    e.guard.and_data(Expr::var_cmp(var, BinOp::Ne, self.released(sv)));
                }
                edges.push(e);
            }
        }
    }
}

/// Do the relations of `body` put the trigger (token 0) within target `i`?
fn contains_trigger(body: &crate::ir::SyncBody, i: usize) -> bool {
    let cs: Vec<&PointConstraint> = body.relations.iter().flat_map(|r| &r.constraints).collect();
    let before = |a: TokenPoint, b: TokenPoint| {
        cs.iter().any(|c| {
            (c.from == a && c.to == b && c.bounds.lb >= 0)
                || (c.from == b && c.to == a && c.bounds.ub.is_some_and(|u| u <= 0))
        })
    };
    before(TokenPoint::Start(i), TokenPoint::Start(0))
        && before(TokenPoint::End(0), TokenPoint::End(i))
}
