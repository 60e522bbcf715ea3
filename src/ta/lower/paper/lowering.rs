//! The state of the paper encoding being built ([`Lowering`]): the plan's timelines
//! and their automata, the requirements, the channels, and the small queries on the
//! plan's tokens that every part of the encoding asks.

use crate::diagnostic::Diagnostic;
use crate::ir::{Domain, Interval, Plan};
use crate::source::Origin;
use crate::ta::lower::naming::{Event, horizon, network_name};
use crate::ta::lower::options::{Options, Resolution, value_controllable};
use crate::ta::lower::resource_model::{Counter, CounterVars};
use crate::ta::*;
use std::collections::BTreeMap;

/// A condition that must hold when event `at` happens: `since` happened at least `gap` before.
#[derive(Clone, Debug)]
pub(super) struct LowerBound {
    pub(super) at: Event,
    pub(super) since: Event,
    pub(super) gap: i64,
    pub(super) origin: Origin,
}

/// A deadline: once `since` happened, `event` must happen within `delay`.
#[derive(Clone, Debug)]
pub(super) struct Deadline {
    pub(super) since: Event,
    pub(super) event: Event,
    pub(super) delay: i64,
    pub(super) origin: Origin,
}

pub(super) struct Timeline {
    pub(super) aut: AutId,
    pub(super) clock: ClockId,
    pub(super) step: VarId,
    /// The clock of the state variable: time since its value last changed. The
    /// timeline's clock unless a value follows itself on the timeline (then the
    /// value goes on across tokens and needs a clock of its own).
    pub(super) sv_clock: ClockId,
    pub(super) locs: Vec<LocId>,
    /// Committed copy of each controller's token, entered when its deadline is reached.
    pub(super) due: Vec<Option<LocId>>,
    pub(super) goal: LocId,
}

pub(super) struct Lowering<'a> {
    pub(super) domain: &'a Domain,
    pub(super) plan: &'a Plan,
    pub(super) res: Resolution,
    pub(super) opts: &'a Options,
    pub(super) net: Network,
    pub(super) horizon: i64,
    pub(super) plan_clock: ClockId,
    pub(super) tls: Vec<Timeline>,
    pub(super) sv_value_var: BTreeMap<usize, VarId>,
    pub(super) go: BTreeMap<(usize, usize), ChanId>,
    /// Per state variable: the channel on which the last token of its timeline ends
    /// and the state variable is released.
    pub(super) release: BTreeMap<usize, ChanId>,
    pub(super) violation: Option<ChanId>,
    /// Synchronizations that no choice of the plan's tokens meets: an unguarded
    /// Observer edge to `ERR` each (see `syncs`).
    pub(super) broken: Vec<Origin>,
    /// The open parameters that constraints read, chosen by the controller, and the
    /// constraints the Observer checks on them (see `params`).
    pub(super) param_vars: Vec<ParamVar>,
    pub(super) param_guards: Vec<ParamGuard>,
    pub(super) lower_bounds: Vec<LowerBound>,
    pub(super) deadlines: Vec<Deadline>,
    pub(super) event_clock: BTreeMap<Event, ClockId>,
    /// Per token: which of its bounds the automaton enforces (end lb, end ub, duration
    /// lb, duration ub); a controller's bound implied by the others is not (see
    /// [`Lowering::drop_implied_bounds`]).
    pub(super) kept: Vec<[bool; 4]>,
    pub(super) diags: Vec<Diagnostic>,
    /// The resource observer's counters (see `resources`), their variables, and the
    /// clock reset whenever one changes.
    pub(super) counters: Vec<Counter>,
    pub(super) counter_vars: CounterVars,
}

/// A parameter variable the controller chooses: the values it chooses from (codes;
/// the enumeration's literals name them).
pub(super) struct ParamVar {
    pub(super) var: VarId,
    pub(super) values: Vec<i64>,
    pub(super) lits: Option<Vec<String>>,
    pub(super) origin: Origin,
}

/// A constraint on parameter variables that the Observer checks when `trigger` starts.
pub(super) struct ParamGuard {
    pub(super) trigger: usize,
    /// True when the constraint is broken.
    pub(super) violated: Expr,
    pub(super) origin: Origin,
}

impl<'a> Lowering<'a> {
    pub(super) fn new(
        domain: &'a Domain,
        plan: &'a Plan,
        res: Resolution,
        opts: &'a Options,
    ) -> Lowering<'a> {
        let mut net = Network { name: network_name(plan), ..Network::default() };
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
            counters: Vec::new(),
            counter_vars: CounterVars::default(),
        }
    }

    pub(super) fn token(&self, tl: usize, k: usize) -> (usize, &'a crate::ir::Token) {
        let g = self.plan.token_index(tl, k);
        (g, &self.plan.timelines[tl].tokens[k])
    }

    /// The value of token `k` of `tl`, or for an unallocated token the code of the
    /// StateVar's `released` location (one past the values, see [`Lowering::released`]).
    pub(super) fn value_of(&self, tl: usize, k: usize) -> usize {
        self.res.token_value[self.plan.token_index(tl, k)]
            .unwrap_or_else(|| self.sv(tl).values.len())
    }

    /// The value of token `k` of `tl`; `None` for an unallocated token.
    pub(super) fn allocated(&self, tl: usize, k: usize) -> Option<usize> {
        self.res.token_value[self.plan.token_index(tl, k)]
    }

    pub(super) fn sv(&self, tl: usize) -> &'a crate::ir::StateVar {
        &self.domain.state_vars[self.res.timeline_sv[tl]]
    }

    /// Token `k` has the value of token `k - 1`: the value goes on, the StateVar does
    /// not move.
    pub(super) fn stutters(&self, tl: usize, k: usize) -> bool {
        k > 0
            && k < self.plan.timelines[tl].tokens.len()
            && self.value_of(tl, k) == self.value_of(tl, k - 1)
    }

    /// Does the controller end value `a` of the state variable of timeline `tl`? Never
    /// on an observed timeline, nor when the plan makes a token of that value nature's
    /// (`<u>`): nature then ends it within the value's duration in the domain, as the
    /// STNU path takes it (its contingent bound), instead of holding it past its maximum.
    pub(super) fn sv_value_controllable(&self, tl: usize, a: usize) -> bool {
        let sv = self.res.timeline_sv[tl];
        let tagged = (0..self.plan.timelines[tl].tokens.len()).any(|k| {
            self.allocated(tl, k) == Some(a)
                && !self.res.token_controllable[self.plan.token_index(tl, k)]
        });
        !self.plan.timelines[tl].external
            && !tagged
            && value_controllable(self.domain, sv, a, self.opts)
    }

    pub(super) fn end_ub(&self, i: Interval) -> i64 {
        i.ub.map_or(self.horizon, |u| u.min(self.horizon.max(i.lb)))
    }

    /// Bounds the automaton itself obeys: the controller's tokens and the observed
    /// (assumed) tokens. Nature's planned tokens obey only the domain.
    pub(super) fn assumed(&self, g: usize) -> bool {
        let (tl, _) = self.plan.token_at(g).expect("token");
        self.res.token_controllable[g] || self.plan.timelines[tl].external
    }

    /// `e` has happened.
    pub(super) fn done(&self, e: Event) -> Option<Expr> {
        match e {
            Event::Zero => None,
            Event::End { tl, k } => Some(Expr::var_cmp(self.tls[tl].step, BinOp::Gt, k as i64)),
        }
    }

    pub(super) fn not_done(&self, e: Event) -> Option<Expr> {
        match e {
            Event::Zero => Some(Expr::Bool(false)),
            Event::End { tl, k } => Some(Expr::var_cmp(self.tls[tl].step, BinOp::Le, k as i64)),
        }
    }
}

pub(super) fn push_lb(g: &mut Guard, clock: ClockId, lb: i64) {
    if lb > 0 {
        g.clocks.push(ClockAtom::new(clock, Rel::Ge, lb));
    }
}
