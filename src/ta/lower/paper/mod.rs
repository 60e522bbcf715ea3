//! The paper's encoding (its Figures 3 and 4), made sound for games.
//!
//! - one Plan automaton per timeline of the plan (planned and observed): a chain of
//!   token locations and a `goal` location; leaving a token sends `go_<sv>_<value>!`
//!   to the StateVar automaton and counts `step_<tl>`;
//! - one StateVar automaton per state variable of those timelines: a location per
//!   value, the domain's transitions as edges receiving `go_<sv>_<value>?`, the
//!   value durations as guard and invariant on the timeline clock (one clock serves
//!   both automata: both are reset by the same moves), nature's edges out of nature's
//!   values, and a `released` location for "no planned value" (after the last token,
//!   and in unallocated intervals, entered on `release_<sv>` and left on the `go` of
//!   the value after the interval);
//! - one Observer with `OK` and `ERR` and only uncontrollable edges to `ERR`.
//!
//! Controllable tokens carry the plan's bounds as guards and invariants. Nature's
//! tokens carry only the domain's bounds (through the StateVar); the plan's bounds
//! and relations on them are requirements, checked either at the move itself (the
//! uncontrollable edge is split into a good edge and violating edges that
//! synchronise with the Observer on `violation`) or by a deadline edge of the
//! Observer. See `docs/encoding.md`.

use super::clocks::{self, Windows};
use super::{Event, Options, Resolution, at, event_of, horizon, ident, resolve};
use crate::diagnostic::Diagnostic;
use crate::ir::{Domain, Interval, Plan, PointConstraint, TokenPoint};
use crate::source::Origin;
use crate::ta::*;
use std::collections::BTreeMap;

mod alone;
mod observer;
mod params;
mod syncs;

pub use syncs::body_parameters;

/// A condition that must hold when event `at` happens: `since` happened at least `gap` before.
#[derive(Clone, Debug)]
struct LowerBound {
    at: Event,
    since: Event,
    gap: i64,
    origin: Origin,
}

/// A deadline: once `since` happened, `event` must happen within `delay`.
#[derive(Clone, Debug)]
struct Deadline {
    since: Event,
    event: Event,
    delay: i64,
    origin: Origin,
}

struct Timeline {
    aut: AutId,
    clock: ClockId,
    step: VarId,
    /// The clock of the state variable: time since its value last changed. The
    /// timeline's clock unless a value follows itself on the timeline (then the
    /// value goes on across tokens and needs a clock of its own).
    sv_clock: ClockId,
    locs: Vec<LocId>,
    /// Committed copy of each controller's token, entered when its deadline is reached.
    due: Vec<Option<LocId>>,
    goal: LocId,
}

struct Lowering<'a> {
    domain: &'a Domain,
    plan: &'a Plan,
    res: Resolution,
    opts: &'a Options,
    net: Network,
    horizon: i64,
    plan_clock: ClockId,
    tls: Vec<Timeline>,
    sv_value_var: BTreeMap<usize, VarId>,
    go: BTreeMap<(usize, usize), ChanId>,
    /// Per state variable: the channel on which the last token of its timeline ends
    /// and the state variable is released.
    release: BTreeMap<usize, ChanId>,
    violation: Option<ChanId>,
    /// Synchronizations that no choice of the plan's tokens meets: an unguarded
    /// Observer edge to `ERR` each (see `syncs`).
    broken: Vec<Origin>,
    /// The open parameters that constraints read, chosen by the controller, and the
    /// constraints the Observer checks on them (see `params`).
    param_vars: Vec<params::ParamVar>,
    param_guards: Vec<params::ParamGuard>,
    lower_bounds: Vec<LowerBound>,
    deadlines: Vec<Deadline>,
    event_clock: BTreeMap<Event, ClockId>,
    /// Per token: which of its bounds the automaton enforces (end lb, end ub, duration
    /// lb, duration ub); a controller's bound implied by the others is not (see
    /// [`Lowering::drop_implied_bounds`]).
    kept: Vec<[bool; 4]>,
    diags: Vec<Diagnostic>,
}

/// Lowers `plan` over `domain` to the paper's network.
pub fn lower(domain: &Domain, plan: &Plan, opts: &Options) -> (Option<Network>, Vec<Diagnostic>) {
    let (res, diags) = resolve(domain, plan, opts);
    let Some(res) = res else { return (None, diags) };
    lower_resolved(domain, plan, res, diags, opts)
}

/// Lowers a plan given alone: over the domain it implies (see [`alone`]).
pub fn lower_alone(plan: &Plan, opts: &Options) -> (Option<Network>, Vec<Diagnostic>) {
    let (domain, res, diags) = alone::domain_of_plan(plan, opts);
    if crate::diagnostic::has_errors(&diags) {
        return (None, diags);
    }
    lower_resolved(&domain, plan, res, diags, opts)
}

/// The parameter constraints that the Observer of `plan`'s paper encoding checks on
/// parameters the plan leaves open (the controller chooses them: `Parameters`), and
/// those it cannot encode (E0522, E0524, with the message); empty when the plan
/// cannot be lowered for another reason. Only a constraint other than a plain
/// equality makes an Observer check, so without one the model is not built.
pub fn open_parameter_checks(domain: &Domain, plan: &Plan, opts: &Options) -> Vec<Origin> {
    let constraints = domain.syncs.iter().flat_map(|s| &s.bodies).flat_map(|b| &b.constraints);
    if constraints.clone().all(|c| syncs::simple_equality(c).is_some()) {
        return Vec::new();
    }
    // the plan as `ta::lower::lower` gives it to the encoding
    let gapped;
    let plan = if plan.tokens().all(|(_, t)| t.joined) {
        plan
    } else {
        gapped = super::explicit_gaps(plan);
        &gapped
    };
    let (res, diags) = resolve(domain, plan, opts);
    let Some(res) = res.filter(|_| !crate::diagnostic::has_errors(&diags)) else {
        return Vec::new();
    };
    let mut l = Lowering::new(domain, plan, res, opts);
    l.check_transitions();
    if crate::diagnostic::has_errors(&l.diags) {
        return Vec::new();
    }
    l.build();
    let mut out = l.parameter_guards();
    for d in l.diags.iter().filter(|d| d.code == "E0522" || d.code == "E0524") {
        let span = d.labels.iter().find(|x| x.primary).map(|x| x.span);
        out.push(Origin { span, what: format!("{} ({})", d.message, d.code) });
    }
    out
}

fn lower_resolved(
    domain: &Domain,
    plan: &Plan,
    res: Resolution,
    mut diags: Vec<Diagnostic>,
    opts: &Options,
) -> (Option<Network>, Vec<Diagnostic>) {
    if plan.timelines.iter().all(|t| t.tokens.is_empty()) {
        diags.push(at(
            Diagnostic::error("E0507", "the plan has no tokens"),
            &plan.origin,
            "empty plan",
        ));
        return (None, diags);
    }
    let mut l = Lowering::new(domain, plan, res, opts);
    l.check_transitions();
    if crate::diagnostic::has_errors(&l.diags) {
        diags.extend(l.diags);
        return (None, diags);
    }
    l.build();
    diags.extend(l.diags);
    if crate::diagnostic::has_errors(&diags) {
        return (None, diags);
    }
    let mut net = l.net;
    net.prune_unused();
    diags.extend(net.validate());
    (Some(net), diags)
}

impl<'a> Lowering<'a> {
    fn new(domain: &'a Domain, plan: &'a Plan, res: Resolution, opts: &'a Options) -> Lowering<'a> {
        let mut net = Network { name: super::network_name(plan), ..Network::default() };
        let plan_clock =
            net.add_clock("plan_clock", Origin::generated("absolute time of the plan"));
        Lowering {
            domain,
            plan,
            res,
            opts,
            net,
            horizon: horizon(plan, Some(domain)),
            plan_clock,
            tls: Vec::new(),
            sv_value_var: BTreeMap::new(),
            go: BTreeMap::new(),
            release: BTreeMap::new(),
            violation: None,
            broken: Vec::new(),
            param_vars: Vec::new(),
            param_guards: Vec::new(),
            lower_bounds: Vec::new(),
            deadlines: Vec::new(),
            event_clock: BTreeMap::new(),
            kept: vec![[true; 4]; plan.tokens().count()],
            diags: Vec::new(),
        }
    }

    fn token(&self, tl: usize, k: usize) -> (usize, &'a crate::ir::Token) {
        let g = self.plan.token_index(tl, k);
        (g, &self.plan.timelines[tl].tokens[k])
    }

    /// The value of token `k` of `tl`, or for an unallocated token the code of the
    /// StateVar's `released` location (one past the values, see [`Lowering::released`]).
    fn value_of(&self, tl: usize, k: usize) -> usize {
        self.res.token_value[self.plan.token_index(tl, k)]
            .unwrap_or_else(|| self.sv(tl).values.len())
    }

    /// The value of token `k` of `tl`; `None` for an unallocated token.
    fn allocated(&self, tl: usize, k: usize) -> Option<usize> {
        self.res.token_value[self.plan.token_index(tl, k)]
    }

    fn sv(&self, tl: usize) -> &'a crate::ir::StateVar {
        &self.domain.state_vars[self.res.timeline_sv[tl]]
    }

    /// Consecutive tokens must follow a transition of the domain.
    fn check_transitions(&mut self) {
        for (tl, t) in self.plan.timelines.iter().enumerate() {
            let sv = self.sv(tl);
            for k in 1..t.tokens.len() {
                let (Some(a), Some(b)) = (self.allocated(tl, k - 1), self.allocated(tl, k)) else {
                    continue;
                };
                if a != b && !sv.values[a].successors.contains(&b) {
                    self.diags.push(at(
                        Diagnostic::error(
                            "E0504",
                            format!(
                                "`{}` cannot follow `{}` on `{}`",
                                sv.values[b].name,
                                sv.values[a].name,
                                sv.qualified_name()
                            ),
                        ),
                        &t.tokens[k].origin,
                        "no such transition in the domain",
                    ));
                }
            }
        }
    }

    fn build(&mut self) {
        self.drop_implied_bounds();
        self.declare_timelines();
        self.collect_requirements();
        self.sync_requirements();
        self.allocate_clocks();
        for tl in 0..self.plan.timelines.len() {
            self.plan_edges(tl);
        }
        self.state_vars();
        self.parameters();
        self.observer();
    }

    /// Token `k` has the value of token `k - 1`: the value goes on, the StateVar does
    /// not move.
    fn stutters(&self, tl: usize, k: usize) -> bool {
        k > 0
            && k < self.plan.timelines[tl].tokens.len()
            && self.value_of(tl, k) == self.value_of(tl, k - 1)
    }

    /// Does the controller end value `a` of the state variable of timeline `tl`? Never
    /// on an observed timeline.
    fn sv_value_controllable(&self, tl: usize, a: usize) -> bool {
        let sv = self.res.timeline_sv[tl];
        !self.plan.timelines[tl].external
            && super::value_controllable(self.domain, sv, a, self.opts)
    }

    fn end_ub(&self, i: Interval) -> i64 {
        i.ub.map_or(self.horizon, |u| u.min(self.horizon.max(i.lb)))
    }

    fn declare_timelines(&mut self) {
        for (tl, t) in self.plan.timelines.iter().enumerate() {
            let name = ident(&t.name);
            let n = t.tokens.len();
            let sv_id = self.res.timeline_sv[tl];
            let clock = self.net.add_clock(
                format!("c_{name}"),
                Origin::generated(format!("time in the current value of {}", t.name)),
            );
            let sv_clock = if (1..n).any(|k| self.stutters(tl, k)) {
                self.net.add_clock(
                    format!("v_{name}"),
                    Origin::generated(format!("time in the current value of {}", t.name)),
                )
            } else {
                clock
            };
            let step = self.net.add_var(
                format!("step_{name}"),
                VarKind::Int { min: 0, max: n as i64 },
                0,
                Origin::generated(format!("index of the current token of {}", t.name)),
            );
            if !self.sv_value_var.contains_key(&sv_id) && n > 0 {
                let sv = self.sv(tl);
                let v = self.net.add_var(
                    format!("val_{}", ident(&sv.qualified_name())),
                    // one more than the values: `released` (see `Lowering::released`)
                    VarKind::Int { min: 0, max: sv.values.len() as i64 },
                    self.value_of(tl, 0) as i64,
                    Origin::generated(format!("current value of {}", sv.qualified_name())),
                );
                self.sv_value_var.insert(sv_id, v);
            }
            let kind = if t.external { "Obs" } else { "Plan" };
            let mut aut = Automaton::new(format!("{kind}_{name}"), t.origin.clone());
            let mut locs = Vec::new();
            for k in 0..n {
                let (g, tok) = self.token(tl, k);
                let inv =
                    if self.assumed(g) { self.token_invariant(g, tok, clock) } else { Vec::new() };
                locs.push(aut.add_location(
                    format!("t{k}_{}", ident(&tok.id)),
                    inv,
                    tok.origin.clone(),
                ));
            }
            // the controller's tokens get a committed `due` copy (see `plan_edges`)
            let mut due = Vec::new();
            for k in 0..n {
                let (g, tok) = self.token(tl, k);
                due.push(self.res.token_controllable[g].then(|| {
                    let o = Origin {
                        span: tok.origin.span,
                        what: format!("deadline of token {} reached", tok.id),
                    };
                    let l = aut.add_location(format!("t{k}_{}_due", ident(&tok.id)), Vec::new(), o);
                    aut.locations[l].kind = LocKind::Committed;
                    l
                }));
            }
            let goal =
                aut.add_location("goal", Vec::new(), Origin::generated(format!("{} done", t.name)));
            self.net.automata.push(aut);
            self.tls.push(Timeline {
                aut: self.net.automata.len() - 1,
                clock,
                sv_clock,
                step,
                locs,
                due,
                goal,
            });
        }
    }

    /// Bounds the automaton itself obeys: the controller's tokens and the observed
    /// (assumed) tokens. Nature's planned tokens obey only the domain.
    fn assumed(&self, g: usize) -> bool {
        let (tl, _) = self.plan.token_at(g).expect("token");
        self.res.token_controllable[g] || self.plan.timelines[tl].external
    }

    fn token_invariant(&self, g: usize, tok: &crate::ir::Token, clock: ClockId) -> Vec<UpperBound> {
        let mut inv = Vec::new();
        if self.kept[g][1] {
            inv.push(UpperBound {
                clock: self.plan_clock,
                minus: None,
                bound: self.end_ub(tok.end),
            });
        }
        if let Some(u) = tok.duration.ub.filter(|_| self.kept[g][3]) {
            inv.push(UpperBound { clock, minus: None, bound: u });
        }
        inv
    }

    /// Drops the controller's token bounds (guards and invariants) that the other
    /// enforced bounds imply: the ordering of each timeline's ends, the domain's
    /// durations the StateVars enforce, the observed tokens' bounds and the kept bounds
    /// of the controller's tokens. No run can break an implied bound, so neither player
    /// gains or loses anything (docs/encoding.md); the timeline clocks keep smaller
    /// constants and the zones fewer distinctions.
    fn drop_implied_bounds(&mut self) {
        let ev = |tl: usize, k: usize| 1 + self.plan.token_index(tl, k);
        let start = |tl: usize, k: usize| if k == 0 { 0 } else { ev(tl, k - 1) };
        let mut fixed = Vec::new();
        let mut cands: Vec<(usize, usize, super::implied::Diff)> = Vec::new();
        for (g, (tl, tok)) in self.plan.tokens().enumerate() {
            let (_, k) = self.plan.token_at(g).expect("token");
            let (s, e) = (start(tl, k), ev(tl, k));
            fixed.push((e, s, 0));
            let (dlb, dub) = self.domain_duration(tl, k);
            fixed.push((e, s, -dlb));
            fixed.extend(dub.map(|u| (s, e, u)));
            let bounds = [
                (e, 0, -tok.end.lb.max(0)),
                (0, e, self.end_ub(tok.end)),
                (e, s, -tok.duration.lb.max(0)),
                (s, e, tok.duration.ub.unwrap_or(i64::MAX / 8)),
            ];
            if self.plan.timelines[tl].external {
                fixed.extend(bounds);
            } else if self.res.token_controllable[g] {
                cands.extend([3, 2, 1, 0].map(|i| (g, i, bounds[i])));
            }
        }
        let n = 1 + self.plan.tokens().count();
        let diffs: Vec<_> = cands.iter().map(|c| c.2).collect();
        let drop = super::implied::redundant(n, &fixed, &diffs);
        for ((g, i, _), d) in cands.into_iter().zip(drop) {
            if d {
                self.kept[g][i] = false;
            }
        }
    }

    /// Turns the plan's relations (and nature's token bounds) into lower bounds at
    /// events and deadlines.
    fn collect_requirements(&mut self) {
        let mut atoms = Vec::new();
        for r in &self.plan.relations {
            for c in &r.constraints {
                atoms.push((c.clone(), r.origin.clone()));
            }
        }
        for (g, (tl, tok)) in self.plan.tokens().enumerate() {
            if self.plan.timelines[tl].external {
                continue;
            }
            if self.res.token_controllable[g] {
                continue;
            }
            let (_, k) = self.plan.token_at(g).expect("token");
            let sv = self.sv(tl);
            let whole = !self.stutters(tl, k) && !self.stutters(tl, k + 1);
            let dom = match self.allocated(tl, k) {
                Some(v) if whole => sv.values[v].duration,
                _ => Interval::ANY_NONNEG,
            };
            let o = Origin { span: tok.origin.span, what: format!("bounds of token {}", tok.id) };
            // what the previous end (held by its own bounds) and the domain already imply
            let prev = (k > 0).then(|| self.plan.timelines[tl].tokens[k - 1].end);
            let earliest = prev.map_or(0, |p| p.lb) + dom.lb;
            let latest = dom.ub.map(|u| prev.map_or(0, |p| self.end_ub(p)) + u);
            let end_lb = if tok.end.lb > earliest { tok.end.lb } else { 0 };
            let end_ub = Some(self.end_ub(tok.end)).filter(|&u| latest.is_none_or(|l| u < l));
            let end = Interval::new(end_lb, end_ub);
            atoms.push((
                PointConstraint { from: TokenPoint::Zero, to: TokenPoint::End(g), bounds: end },
                o.clone(),
            ));
            let lb = if tok.duration.lb > dom.lb { tok.duration.lb } else { 0 };
            let ub = tok.duration.ub.filter(|&u| dom.ub.is_none_or(|d| u < d));
            atoms.push((
                PointConstraint {
                    from: TokenPoint::Start(g),
                    to: TokenPoint::End(g),
                    bounds: Interval::new(lb, ub),
                },
                o,
            ));
        }
        for (c, origin) in atoms {
            self.split_constraint(&c, origin);
        }
    }

    /// `to - from ∈ [l, u]` as `to - from <= u` and `from - to <= -l`.
    fn split_constraint(&mut self, c: &PointConstraint, origin: Origin) {
        let (Some(from), Some(to)) = (event_of(self.plan, c.from), event_of(self.plan, c.to))
        else {
            self.diags.push(at(
                Diagnostic::error("E0505", "a relation names a token that does not exist"),
                &origin,
                "here",
            ));
            return;
        };
        if let Some(u) = c.bounds.ub {
            self.difference(from, to, u, origin.clone());
        }
        self.difference(to, from, -c.bounds.lb, origin);
    }

    /// `y - x <= d`.
    fn difference(&mut self, x: Event, y: Event, d: i64, origin: Origin) {
        let precedes = |a: Event, b: Event| match (a, b) {
            (Event::Zero, _) => true,
            (Event::End { tl: t1, k: k1 }, Event::End { tl: t2, k: k2 }) => t1 == t2 && k1 < k2,
            _ => false,
        };
        if x == y || precedes(y, x) && d >= 0 {
            if d < 0 {
                self.diags.push(at(
                    Diagnostic::error("E0506", "this relation asks a point to precede itself"),
                    &origin,
                    "never holds",
                ));
            }
            return;
        }
        if d >= self.horizon && x != Event::Zero {
            // every end happens within [0, horizon] (nature's ends by their absolute
            // deadline, kept above), so a distance of at least the horizon holds
        } else if d >= 0 {
            self.deadlines.push(Deadline { since: x, event: y, delay: d, origin });
        } else if x == Event::Zero {
            self.diags.push(at(
                Diagnostic::error("E0506", "this relation asks a point to lie before time 0"),
                &origin,
                "never holds",
            ));
        } else {
            self.lower_bounds.push(LowerBound { at: x, since: y, gap: -d, origin });
        }
    }

    fn window(&self, e: Event) -> (i64, i64) {
        match e {
            Event::Zero => (0, 0),
            Event::End { tl, k } => {
                let t = &self.plan.timelines[tl].tokens[k];
                (t.end.lb.max(0), self.end_ub(t.end))
            }
        }
    }

    fn allocate_clocks(&mut self) {
        let mut reads: BTreeMap<Event, Vec<clocks::Read>> = BTreeMap::new();
        for (since, until, deadline) in self
            .deadlines
            .iter()
            .map(|d| (d.since, d.event, Some(d.delay)))
            .chain(self.lower_bounds.iter().map(|l| (l.since, l.at, None)))
        {
            let r = clocks::Read {
                until_time: self.window(until).1,
                until_event: Some(until),
                deadline,
            };
            reads.entry(since).or_default().push(r);
        }
        let w = Windows {
            window: self
                .plan
                .tokens()
                .enumerate()
                .map(|(g, _)| {
                    let (tl, k) = self.plan.token_at(g).expect("token");
                    (Event::End { tl, k }, self.window(Event::End { tl, k }))
                })
                .collect(),
            lengths: self.plan.timelines.iter().map(|t| t.tokens.len()).collect(),
            min_duration: self
                .plan
                .tokens()
                .enumerate()
                .map(|(g, _)| {
                    let (tl, k) = self.plan.token_at(g).expect("token");
                    (Event::End { tl, k }, self.enforced_duration(tl, k).0)
                })
                .collect(),
        };
        let alloc = clocks::allocate(&reads, &w);
        let pool: Vec<ClockId> = (0..alloc.pool)
            .map(|i| {
                self.net.add_clock(
                    format!("r{i}"),
                    Origin::generated("time since an event of a plan relation"),
                )
            })
            .collect();
        let tl_clocks: Vec<ClockId> = self.tls.iter().map(|t| t.clock).collect();
        for (e, slot) in alloc.of_event {
            self.event_clock.insert(e, clocks::clock_of(slot, self.plan_clock, &tl_clocks, &pool));
        }
    }

    /// The duration of token `k` of `tl` as the automata enforce it, whoever ends it:
    /// the plan's bounds of the tokens the automaton obeys (guard and invariant on the
    /// timeline clock), the domain's minimal duration when the value changes at both
    /// ends (the StateVar's guard), the domain's maximal duration of nature's values
    /// (the StateVar's invariant).
    fn enforced_duration(&self, tl: usize, k: usize) -> (i64, Option<i64>) {
        let (g, tok) = self.token(tl, k);
        let (mut lb, mut ub) = self.domain_duration(tl, k);
        if self.assumed(g) {
            if self.kept[g][2] {
                lb = lb.max(tok.duration.lb);
            }
            if let Some(u) = tok.duration.ub.filter(|_| self.kept[g][3]) {
                ub = Some(ub.map_or(u, |b| b.min(u)));
            }
        }
        (lb, ub)
    }

    /// The part of [`Lowering::enforced_duration`] the StateVar enforces.
    fn domain_duration(&self, tl: usize, k: usize) -> (i64, Option<i64>) {
        let n = self.plan.timelines[tl].tokens.len();
        let (mut lb, mut ub) = (0, None::<i64>);
        if let (false, Some(a)) = (self.stutters(tl, k), self.allocated(tl, k)) {
            let dom = self.sv(tl).values[a].duration;
            // the value changes at its end, or the state variable is released there
            if k + 1 == n || !self.stutters(tl, k + 1) {
                lb = lb.max(dom.lb);
            }
            if !self.sv_value_controllable(tl, a)
                && let Some(u) = dom.ub
            {
                ub = Some(ub.map_or(u, |b| b.min(u)));
            }
        }
        (lb, ub)
    }

    /// `e` has happened.
    fn done(&self, e: Event) -> Option<Expr> {
        match e {
            Event::Zero => None,
            Event::End { tl, k } => Some(Expr::var_cmp(self.tls[tl].step, BinOp::Gt, k as i64)),
        }
    }

    fn not_done(&self, e: Event) -> Option<Expr> {
        match e {
            Event::Zero => Some(Expr::Bool(false)),
            Event::End { tl, k } => Some(Expr::var_cmp(self.tls[tl].step, BinOp::Le, k as i64)),
        }
    }

    fn plan_edges(&mut self, tl: usize) {
        let n = self.plan.timelines[tl].tokens.len();
        for k in 0..n {
            let (g, tok) = self.token(tl, k);
            let t = &self.tls[tl];
            let (src, dst) = (t.locs[k], if k + 1 < n { t.locs[k + 1] } else { t.goal });
            let controllable = self.res.token_controllable[g];
            let ev = Event::End { tl, k };
            let mut base = Edge::new(src, dst, controllable, tok.origin.clone());
            if self.assumed(g) {
                if self.kept[g][0] {
                    push_lb(&mut base.guard, self.plan_clock, tok.end.lb);
                }
                if self.kept[g][2] {
                    push_lb(&mut base.guard, t.clock, tok.duration.lb);
                }
            }
            let value_changes = k + 1 < n && !self.stutters(tl, k + 1);
            // the last token's end releases the state variable: it leaves its value
            let sv_moves = value_changes || k + 1 == n;
            if let (false, true, Some(v)) = (controllable, sv_moves, self.allocated(tl, k)) {
                // nature's own bound, also on the violating edges that skip the StateVar
                let dom = self.sv(tl).values[v].duration;
                let sc = t.sv_clock;
                if !base.guard.clocks.iter().any(|c| c.clock == sc && c.constant >= dom.lb) {
                    push_lb(&mut base.guard, sc, dom.lb);
                }
            }
            base.updates.push((t.step, Expr::Int(k as i64 + 1)));
            if k + 1 < n {
                base.resets.push((t.clock, 0));
            }
            if value_changes && t.sv_clock != t.clock {
                base.resets.push((t.sv_clock, 0));
            }
            for (&e, &c) in &self.event_clock {
                if e == ev && c != t.clock && !(value_changes && c == t.sv_clock) {
                    base.resets.push((c, 0));
                }
            }
            let conds: Vec<(Option<Expr>, ClockAtom, Origin)> = self
                .lower_bounds
                .iter()
                .filter(|l| l.at == ev)
                .map(|l| {
                    (
                        self.done(l.since),
                        ClockAtom::new(self.event_clock[&l.since], Rel::Ge, l.gap),
                        l.origin.clone(),
                    )
                })
                .collect();
            let mut good = base.clone();
            if value_changes {
                good.sync =
                    Some(SyncLabel { channel: self.go_channel(tl, k + 1), dir: SyncDir::Send });
            } else if k + 1 == n && self.allocated(tl, k).is_some() {
                good.sync =
                    Some(SyncLabel { channel: self.release_channel(tl), dir: SyncDir::Send });
            }
            for (d, c, _) in &conds {
                if let Some(d) = d {
                    good.guard.and_data(d.clone());
                }
                good.guard.clocks.push(*c);
            }
            let aut = self.tls[tl].aut;
            if let Some(due) = self.tls[tl].due[k] {
                self.deadline_escape(aut, src, due, g, tok, &good);
            }
            self.net.automata[aut].edges.push(good);
            if controllable {
                continue;
            }
            for (d, c, origin) in conds {
                let mut bad = base.clone();
                bad.sync =
                    Some(SyncLabel { channel: self.violation_channel(), dir: SyncDir::Send });
                bad.origin = Origin {
                    span: origin.span,
                    what: format!("{} ends too early for {}", tok.id, origin.what),
                };
                if let Some(d) = d {
                    let mut early = bad.clone();
                    early.guard.and_data(Expr::Not(Box::new(d)));
                    self.net.automata[aut].edges.push(early);
                }
                bad.guard.clocks.push(ClockAtom { rel: Rel::Lt, ..c });
                self.net.automata[aut].edges.push(bad);
            }
        }
    }

    /// At the controller's deadline nature may move the token to its committed `due`
    /// copy, from which only the controller's end edge leaves, at once. Without it the
    /// controller could idle at the deadline, stop time with the invariant and leave
    /// nature no choice but to move (a contingent end, say) in its place.
    fn deadline_escape(
        &mut self,
        aut: AutId,
        src: LocId,
        due: LocId,
        g: usize,
        tok: &crate::ir::Token,
        good: &Edge,
    ) {
        let tl_clock = self.tls.iter().find(|t| t.aut == aut).expect("timeline").clock;
        let mut bounds = Vec::new();
        if self.kept[g][1] {
            bounds.push((self.plan_clock, self.end_ub(tok.end)));
        }
        bounds.extend(tok.duration.ub.filter(|_| self.kept[g][3]).map(|u| (tl_clock, u)));
        for (clock, bound) in bounds {
            let o = Origin {
                span: tok.origin.span,
                what: format!("deadline of token {} reached", tok.id),
            };
            let mut e = Edge::new(src, due, false, o);
            e.guard.clocks.push(ClockAtom::new(clock, Rel::Ge, bound));
            self.net.automata[aut].edges.push(e);
        }
        let mut copy = good.clone();
        copy.source = due;
        self.net.automata[aut].edges.push(copy);
    }

    fn violation_channel(&mut self) -> ChanId {
        if let Some(c) = self.violation {
            return c;
        }
        let c = self.net.add_channel(
            "violation",
            false,
            Origin::generated("violations of requirements at nature's moves"),
        );
        self.violation = Some(c);
        c
    }

    /// The channel on which token `k` of `tl` begins: `go_<sv>_<value>`, or the
    /// release channel for an unallocated token (the StateVar leaves its value).
    fn go_channel(&mut self, tl: usize, k: usize) -> ChanId {
        if self.allocated(tl, k).is_none() {
            return self.release_channel(tl);
        }
        let key = (self.res.timeline_sv[tl], self.value_of(tl, k));
        if let Some(&c) = self.go.get(&key) {
            return c;
        }
        let sv = self.sv(tl);
        let name = format!("go_{}_{}", ident(&sv.qualified_name()), ident(&sv.values[key.1].name));
        let c = self.net.add_channel(
            name,
            false,
            Origin::generated(format!("{} becomes {}", sv.qualified_name(), sv.values[key.1].name)),
        );
        self.go.insert(key, c);
        c
    }

    fn release_channel(&mut self, tl: usize) -> ChanId {
        let sv_id = self.res.timeline_sv[tl];
        if let Some(&c) = self.release.get(&sv_id) {
            return c;
        }
        let sv = self.sv(tl);
        let c = self.net.add_channel(
            format!("release_{}", ident(&sv.qualified_name())),
            false,
            Origin::generated(format!(
                "the last token of {} ends: the plan no longer holds its value",
                sv.qualified_name()
            )),
        );
        self.release.insert(sv_id, c);
        c
    }

    /// The code of `val_<sv>` once the state variable is released (one past its values).
    fn released(&self, sv_id: usize) -> i64 {
        self.domain.state_vars[sv_id].values.len() as i64
    }

    /// The values the state variable of `tl` leaves for its `released` location (a
    /// token followed by an unallocated one, or the last token), and the values it
    /// takes from there with who decides (the tokens after unallocated ones, the
    /// controller unless the unallocated token is nature's).
    fn unallocated_edges(&self, tl: usize) -> (Vec<usize>, Vec<(usize, bool)>) {
        let n = self.plan.timelines[tl].tokens.len();
        let (mut into, mut out_of) = (Vec::new(), Vec::new());
        for k in 0..n {
            let next = (k + 1 < n).then(|| self.allocated(tl, k + 1));
            match (self.allocated(tl, k), next) {
                (Some(a), None | Some(None)) if !into.contains(&a) => into.push(a),
                (None, Some(Some(b))) => {
                    let owner = self.res.token_controllable[self.plan.token_index(tl, k)];
                    if !out_of.contains(&(b, owner)) {
                        out_of.push((b, owner));
                    }
                }
                _ => {}
            }
        }
        (into, out_of)
    }

    fn state_vars(&mut self) {
        for tl in 0..self.plan.timelines.len() {
            if self.plan.timelines[tl].tokens.is_empty() {
                continue;
            }
            let sv_id = self.res.timeline_sv[tl];
            let sv = self.sv(tl);
            let clock = self.tls[tl].sv_clock;
            let var = self.sv_value_var[&sv_id];
            let mut aut =
                Automaton::new(format!("SV_{}", ident(&sv.qualified_name())), sv.origin.clone());
            if self.net.find_automaton(&aut.name).is_some() {
                continue;
            }
            for (a, v) in sv.values.iter().enumerate() {
                let natures = !self.sv_value_controllable(tl, a);
                let inv = v
                    .duration
                    .ub
                    .filter(|_| natures)
                    .map(|u| vec![UpperBound { clock, minus: None, bound: u }]);
                aut.add_location(ident(&v.name), inv.unwrap_or_default(), v.origin.clone());
            }
            aut.initial = self.value_of(tl, 0);
            // after the last token, and in an unallocated interval, the plan holds no value
            // of the state variable: it leaves its value (the value's duration respected,
            // as on the other edges out of it) for a location without invariant, so time
            // is not blocked, and leaves that location for the value of the token after
            // the interval when the interval's owner ends it (docs/encoding.md)
            let mut name = "released".to_string();
            while sv.values.iter().any(|v| ident(&v.name) == name) {
                name.push('_');
            }
            let released = aut.add_location(
                name,
                Vec::new(),
                Origin::generated(format!(
                    "{} holds no planned value (unallocated, or after the plan)",
                    sv.qualified_name()
                )),
            );
            let (into, out_of) = self.unallocated_edges(tl);
            if let Some(&ch) = self.release.get(&sv_id) {
                for a in into {
                    let v = &sv.values[a];
                    let mut e = Edge::new(
                        a,
                        released,
                        self.sv_value_controllable(tl, a),
                        Origin { span: v.origin.span, what: format!("{} → released", v.name) },
                    );
                    push_lb(&mut e.guard, clock, v.duration.lb);
                    e.sync = Some(SyncLabel { channel: ch, dir: SyncDir::Receive });
                    e.updates.push((var, Expr::Int(self.released(sv_id))));
                    aut.edges.push(e);
                }
            }
            for (b, controllable) in out_of {
                let Some(&ch) = self.go.get(&(sv_id, b)) else { continue };
                let what = format!("released → {}", sv.values[b].name);
                let mut e = Edge::new(released, b, controllable, Origin::generated(what));
                e.sync = Some(SyncLabel { channel: ch, dir: SyncDir::Receive });
                e.updates.push((var, Expr::Int(b as i64)));
                aut.edges.push(e);
            }
            for (a, v) in sv.values.iter().enumerate() {
                let controllable = self.sv_value_controllable(tl, a);
                for &b in &v.successors {
                    let Some(&ch) = self.go.get(&(sv_id, b)) else { continue };
                    let mut e = Edge::new(
                        a,
                        b,
                        controllable,
                        Origin {
                            span: v.origin.span,
                            what: format!("{} → {}", v.name, sv.values[b].name),
                        },
                    );
                    push_lb(&mut e.guard, clock, v.duration.lb);
                    e.sync = Some(SyncLabel { channel: ch, dir: SyncDir::Receive });
                    e.updates.push((var, Expr::Int(b as i64)));
                    aut.edges.push(e);
                }
            }
            self.net.automata.push(aut);
        }
    }
}

fn push_lb(g: &mut Guard, clock: ClockId, lb: i64) {
    if lb > 0 {
        g.clocks.push(ClockAtom::new(clock, Rel::Ge, lb));
    }
}
