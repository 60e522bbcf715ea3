//! Executing controllers: the [`Executive`] that a controller drives at run time,
//! the plan-level monitor that checks every run against the plan's temporal network,
//! the zone-strategy controller ([`zone::ZoneController`]) and the simulation of
//! runs against nature ([`simulate`]), from a strategy solved now or read from the
//! file `solve --strategy` wrote ([`strategy_file`]).
//!
//! Time is counted in *ticks*, `ticks_per_unit` of them per time unit of the plan
//! (10 by default), so that strict bounds (`x > 2`) are met exactly at the first
//! tick after the bound. A controller is anything that implements [`Controller`]:
//! it is told the ends of nature's tokens as they are observed and asked, at each
//! instant, which of its tokens to end now and when it wants to be asked again.
//! The zone strategy of a solved game is one ([`zone`]); the dispatcher of a plan
//! that is an STNU is another ([`dispatch`]).

mod controller;
pub mod dispatch;
pub mod dispatcher_file;
pub mod fingerprint;
pub mod live;
pub mod simulate;
pub mod strategy_file;
pub mod zone;

use crate::diagnostic::{CodeInfo, Diagnostic};
use crate::ir::stn::{ConstraintKind, Stn};
use crate::ir::{Interval, Plan};
pub use controller::{Controller, Next, Step, Tick, TokenId};

/// Who ended a token.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, schemars::JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum Who {
    Controller,
    Nature,
}

/// One event of a run: a token's end.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct Event {
    pub time: Tick,
    pub token: TokenId,
    pub by: Who,
}

/// A token as the executive sees it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TokenInfo {
    pub name: String,
    pub timeline: usize,
    /// The next token of the same timeline (which starts when this one ends).
    pub next: Option<TokenId>,
    /// The last token of its timeline (it lasts to the horizon).
    pub last: bool,
    /// On an observed timeline.
    pub external: bool,
    pub controllable: bool,
    /// Nature's duration bounds (time units) for nature's tokens.
    pub contingent: Interval,
    /// Absolute end bounds that bind nature too: an observed timeline's tokens
    /// happen as the observation says (unbounded for the others).
    pub observed_end: Interval,
}

/// The plan as the executive and the simulation need it: its tokens, its temporal
/// network, and the tick scale.
#[derive(Clone, Debug)]
pub struct PlanModel {
    pub tokens: Vec<TokenInfo>,
    /// The timelines' names ([`TokenInfo::timeline`] indexes them): the plan's, and a
    /// resource token's own timeline when the model is the plan as the automata take it.
    pub timelines: Vec<String>,
    /// The first token of every timeline (they start at time 0).
    pub firsts: Vec<TokenId>,
    pub stn: Stn,
    pub horizon: i64,
    pub ticks_per_unit: i64,
}

impl PlanModel {
    /// The model of `plan`, whose token ends are the controller's where
    /// `controllable` says so (in practice: as the network was lowered). The
    /// temporal network should come from the same plan, with contingent links for
    /// exactly the tokens that are nature's.
    pub fn new(plan: &Plan, stn: Stn, controllable: &[bool], ticks_per_unit: i64) -> PlanModel {
        let mut tokens = Vec::new();
        let mut firsts = Vec::new();
        for (i, tl) in plan.timelines.iter().enumerate() {
            for (k, t) in tl.tokens.iter().enumerate() {
                let g = plan.token_index(i, k);
                if k == 0 {
                    firsts.push(g);
                }
                let contingent = match tl.external {
                    true => t.duration,
                    false => stn
                        .contingent_links()
                        .find(|c| c.token == Some(g))
                        .map_or(t.duration, |c| c.bounds),
                };
                let observed_end = if tl.external { t.end } else { Interval::ANY_NONNEG };
                tokens.push(TokenInfo {
                    name: t.id.clone(),
                    timeline: i,
                    next: (k + 1 < tl.tokens.len()).then(|| g + 1),
                    last: k + 1 == tl.tokens.len(),
                    external: tl.external,
                    controllable: controllable.get(g).copied().unwrap_or(true),
                    contingent,
                    observed_end,
                });
            }
        }
        let timelines = plan.timelines.iter().map(|t| t.name.clone()).collect();
        PlanModel { tokens, timelines, firsts, stn, horizon: plan.horizon, ticks_per_unit }
    }

    /// Nature's window for `token` started at `start`, in ticks: her value's
    /// duration from its start, within the observation's end bounds on observed
    /// timelines (an unbounded duration ends by the horizon).
    pub fn nature_window(&self, token: TokenId, start: Tick) -> (Tick, Tick) {
        let s = self.ticks_per_unit;
        let t = &self.tokens[token];
        let (b, e) = (t.contingent, t.observed_end);
        let lo = (start + b.lb * s).max(e.lb * s);
        let hi = b.ub.map_or(self.horizon * s, |u| start + u * s);
        let hi = e.ub.map_or(hi, |u| hi.min(u * s));
        (lo, hi.max(lo))
    }

    /// For each of the model's tokens, the same token of `plan`, the plan the model was
    /// made from (its global index); `None` for a token the model adds: an unallocated
    /// interval made explicit, a resource token on a timeline of its own
    /// ([`zone_controller`]). The model's timelines begin with the plan's, each with the
    /// plan's tokens in order, gaps (ids no token of the timeline has) between them.
    pub fn plan_tokens(&self, plan: &Plan) -> Vec<Option<TokenId>> {
        let mut next = vec![0; plan.timelines.len()];
        let mut same = |t: &TokenInfo| {
            let tl = plan.timelines.get(t.timeline)?;
            let k = next[t.timeline];
            if self.timelines[t.timeline] != tl.name || tl.tokens.get(k)?.id != t.name {
                return None;
            }
            next[t.timeline] += 1;
            Some(plan.token_index(t.timeline, k))
        };
        self.tokens.iter().map(&mut same).collect()
    }

    /// A time in plan units.
    pub fn units(&self, t: Tick) -> f64 {
        t as f64 / self.ticks_per_unit as f64
    }
}

/// The plan's makespan as a target for the time objective
/// ([`crate::solver::optimal`]): every planned timeline in its last token (or past
/// it), i.e. the locations that the end of its second-to-last token leads to, and
/// every location after them. `None` when some token has no edge (E1002).
pub fn makespan_target(
    net: &crate::ta::Network,
    plan: &Plan,
) -> Result<crate::ta::Prop, Diagnostic> {
    use crate::ta::Prop;
    let edges = zone::token_edges(net, plan)?;
    let mut conj = Vec::new();
    for (a, aut) in net.automata.iter().enumerate() {
        let mut seen = vec![false; aut.locations.len()];
        let mut stack = Vec::new();
        for (e, edge) in aut.edges.iter().enumerate() {
            let Some(g) = edges[a][e] else { continue };
            let (tl, k) = locate(plan, g);
            let timeline = &plan.timelines[tl];
            if !timeline.external && k + 2 == timeline.tokens.len() && !seen[edge.target] {
                seen[edge.target] = true;
                stack.push(edge.target);
            }
        }
        if stack.is_empty() {
            continue;
        }
        while let Some(l) = stack.pop() {
            for e in aut.edges.iter().filter(|e| e.source == l) {
                if !seen[e.target] {
                    seen[e.target] = true;
                    stack.push(e.target);
                }
            }
        }
        let locs = (0..seen.len()).filter(|&l| seen[l]).map(|l| Prop::At(a, l)).collect();
        conj.push(Prop::Or(locs));
    }
    Ok(Prop::And(conj))
}

/// Timeline and position of a token.
fn locate(plan: &Plan, g: TokenId) -> (usize, usize) {
    let mut k = g;
    for (i, tl) in plan.timelines.iter().enumerate() {
        if k < tl.tokens.len() {
            return (i, k);
        }
        k -= tl.tokens.len();
    }
    (plan.timelines.len(), 0)
}

/// The model of `plan` over `domain` whose token ends are the controller's where
/// `controllable` says (as a controller has them, for the tokens of [`model_plan`]):
/// nature's tokens get their value's duration in the domain as contingent bounds.
/// (The STNU dispatcher's reading; the zones' controller takes the plan as the automata
/// do: [`zone_controller`].)
pub fn plan_model(
    plan: &Plan,
    domain: Option<&crate::ir::Domain>,
    controllable: &[bool],
    ticks_per_unit: i64,
) -> PlanModel {
    model_of(&model_plan(plan), domain, controllable, ticks_per_unit)
}

/// The plan as [`plan_model`] takes it: a plan with resources with its resource
/// relations moved onto the state variables' tokens its resource tokens equal
/// (`plan::project_resources`), and every unallocated interval a token of its own
/// (`ta::lower::joined_plan`): the executive and the world know only token ends, and a
/// token starts where the one before it ends.
pub fn model_plan(plan: &Plan) -> std::borrow::Cow<'_, Plan> {
    use std::borrow::Cow;
    let projected = match plan.resources.is_empty() {
        true => None,
        false => crate::plan::project_resources(plan),
    };
    let plan = projected.map_or(Cow::Borrowed(plan), Cow::Owned);
    match crate::ta::lower::joined_plan(&plan) {
        Some(joined) => Cow::Owned(joined),
        None => plan,
    }
}

fn model_of(
    plan: &Plan,
    domain: Option<&crate::ir::Domain>,
    controllable: &[bool],
    ticks_per_unit: i64,
) -> PlanModel {
    let mut resolved = domain.and_then(|d| crate::plan::resolve(plan, d).0);
    if let Some(r) = &mut resolved {
        r.controllable = controllable.to_vec();
    }
    let stn = Stn::from_plan(plan, resolved.as_ref(), domain);
    PlanModel::new(plan, stn, controllable, ticks_per_unit)
}

/// The zone controller of `strategy` (a checked strategy of `query` on `net`, the
/// network lowered from `plan` over `domain`) and the plan's model, with
/// `ticks_per_unit` ticks per time unit. The plan is modelled as the automata take it
/// (`ta::lower::automata_plan`): its resource tokens are tokens of state variables (a
/// twin's or their own timeline's, after an unallocated interval), and its unallocated
/// intervals are tokens (`ta::lower::joined_plan`).
pub fn zone_controller<'n>(
    net: &'n crate::ta::Network,
    query: &crate::ta::Query,
    strategy: crate::solver::strategy::Strategy,
    plan: &Plan,
    domain: Option<&crate::ir::Domain>,
    ticks_per_unit: i64,
) -> Result<(PlanModel, zone::ZoneController<'n>), Diagnostic> {
    let folded = match (plan.resources.is_empty(), domain) {
        (false, Some(d)) => Some(crate::ta::lower::automata_plan(d, plan)),
        _ => crate::ta::lower::joined_plan(plan).map(|p| (p, None)),
    };
    let (plan, domain) = match &folded {
        Some((p, d)) => (p, d.as_ref().or(domain)),
        None => (plan, domain),
    };
    let edges = zone::token_edges(net, plan)?;
    let controllable = zone::controllable_tokens(net, &edges, plan.tokens().count());
    let model = model_of(plan, domain, &controllable, ticks_per_unit);
    let ctl = zone::ZoneController::new(net, query, strategy, edges, ticks_per_unit)?;
    Ok((model, ctl))
}

/// The executive: drives a [`Controller`] through a run, records its trace and
/// checks every event against the plan's temporal network (a requirement broken
/// under a checked controller is an internal error, E1003).
pub struct Executive<'m, C: Controller> {
    pub controller: C,
    model: &'m PlanModel,
    /// Time of every point of the temporal network, once known.
    points: Vec<Option<Tick>>,
    trace: Vec<Event>,
    now: Tick,
    done: bool,
}

impl<'m, C: Controller> Executive<'m, C> {
    pub fn new(controller: C, model: &'m PlanModel) -> Executive<'m, C> {
        let mut ex = Executive {
            controller,
            model,
            points: Vec::new(),
            trace: Vec::new(),
            now: 0,
            done: false,
        };
        ex.reset();
        ex
    }

    /// Back to time 0 for a new run.
    pub fn reset(&mut self) {
        self.controller.reset();
        self.points = vec![None; self.model.stn.points.len()];
        self.points[Stn::ZERO] = Some(0);
        self.trace.clear();
        self.now = 0;
        self.done = false;
    }

    pub fn trace(&self) -> &[Event] {
        &self.trace
    }

    pub fn is_done(&self) -> bool {
        self.done
    }

    /// When `token` ended in this run, if it did.
    pub fn end_of(&self, token: TokenId) -> Option<Tick> {
        self.points[self.model.stn.end(token)]
    }

    /// Nature ended `token` at `now`.
    pub fn observe(&mut self, now: Tick, token: TokenId) -> Result<(), Diagnostic> {
        self.advance(now)?;
        self.controller.observe(now, token)?;
        self.record(now, token, Who::Nature)
    }

    /// At `now`: which tokens the controller ends now, and when to ask again.
    pub fn step(&mut self, now: Tick) -> Result<Step, Diagnostic> {
        self.advance(now)?;
        let step = self.controller.decide(now)?;
        for &t in &step.ended {
            self.record(now, t, Who::Controller)?;
        }
        if step.next == Next::Done {
            self.done = true;
            if let Some(t) = (0..self.model.tokens.len()).find(|&t| self.end_of(t).is_none()) {
                return Err(Diagnostic::error(
                    "E1003",
                    format!(
                        "internal error: the controller says the plan is executed but token {} has not ended",
                        self.model.tokens[t].name
                    ),
                ));
            }
        }
        Ok(step)
    }

    fn advance(&mut self, now: Tick) -> Result<(), Diagnostic> {
        if now < self.now {
            return Err(Diagnostic::error(
                "E1005",
                format!(
                    "event at {} is before the last one ({})",
                    self.model.units(now),
                    self.model.units(self.now)
                ),
            ));
        }
        self.now = now;
        self.check_overdue()
    }

    fn record(&mut self, now: Tick, token: TokenId, by: Who) -> Result<(), Diagnostic> {
        let p = self.model.stn.end(token);
        if self.points[p].is_some() {
            return Err(Diagnostic::error(
                "E1005",
                format!("token {} ended twice", self.model.tokens[token].name),
            ));
        }
        self.points[p] = Some(now);
        self.trace.push(Event { time: now, token, by });
        self.check_point(p)
    }

    /// Every constraint between `p` and a point already known.
    fn check_point(&self, p: usize) -> Result<(), Diagnostic> {
        let s = self.model.ticks_per_unit;
        for c in self.model.stn.constraints.iter().filter(|c| c.from == p || c.to == p) {
            let (Some(a), Some(b)) = (self.points[c.from], self.points[c.to]) else { continue };
            let d = b - a;
            if d < c.bounds.lb * s || c.bounds.ub.is_some_and(|u| d > u * s) {
                return Err(self.violation(c, Some(d)));
            }
        }
        Ok(())
    }

    /// Upper bounds from a known point to one still unknown that time has passed.
    fn check_overdue(&self) -> Result<(), Diagnostic> {
        let s = self.model.ticks_per_unit;
        for c in &self.model.stn.constraints {
            let (Some(a), None, Some(u)) = (self.points[c.from], self.points[c.to], c.bounds.ub)
            else {
                continue;
            };
            if self.now - a > u * s {
                return Err(self.violation(c, None));
            }
        }
        Ok(())
    }

    fn violation(&self, c: &crate::ir::stn::StnConstraint, d: Option<Tick>) -> Diagnostic {
        let (from, to) = &c.names;
        let what = match c.kind {
            ConstraintKind::Requirement => "requirement",
            ConstraintKind::Contingent => "contingent duration",
        };
        let got = match d {
            Some(d) => format!("it is {}", self.model.units(d)),
            None => format!("at {} {to} has not happened yet", self.model.units(self.now)),
        };
        let mut diag = Diagnostic::error(
            "E1003",
            format!(
                "internal error: a run under a checked controller breaks the {what} {to} - {from} in {} ({got})",
                c.bounds
            ),
        )
        .help("this is a bug of tgac (solver, lowering or executive); please report it with the plan and the seed");
        if let Some(span) = c.origin.span {
            diag = diag.at(span, c.origin.what.clone());
        }
        diag
    }
}

/// Codes of the execution stage (`tgac simulate` and the executive).
pub const CODES: &[CodeInfo] = &[
    CodeInfo {
        code: "E1001",
        title: "no controller: the plan is not controllable",
        explanation: "`tgac simulate` runs the controller that `tgac solve` finds. The game of this \
plan is lost: nature has a counter-play that breaks a constraint whatever the executive does, so \
no strategy exists and nothing can be simulated. `tgac solve --explain` prints nature's counter-play \
on the plan's tokens; loosen the plan's bounds or make the tokens that nature exploits controllable.",
    },
    CodeInfo {
        code: "E1002",
        title: "the network does not show the plan's tokens",
        explanation: "The executive follows a strategy on the network lowered from the plan and \
reports token ends; it finds the edges that end a token through their origins (`token ID`). The \
network given has no such edge for some token (it was not lowered from this plan, or by an \
encoding whose edges do not name tokens). Simulate the plan with its domain and the paper encoding.",
    },
    CodeInfo {
        code: "E1003",
        title: "internal error: a run breaks a constraint under a checked controller",
        explanation: "Every simulated run is monitored twice: on the network (no move of nature may \
lead the Observer to its error location, or the query's safety to fail) and on the plan's temporal \
network (every requirement and duration between token ends that have happened, and every deadline \
that time has passed). The controller was checked in closed loop before it ran, so a violation is \
a bug of tgac (solver, lowering or executive). Please report it with the plan and the seed. The \
exit status is 3.",
    },
    CodeInfo {
        code: "E1004",
        title: "internal error: the strategy has no rule for the state reached",
        explanation: "At some instant of a run, the controller's strategy had no rule (neither wait \
nor take a transition) for the discrete state and clock valuation reached, or time passed beyond an \
invariant. A checked strategy covers every state its closed loop reaches, so this is a bug of tgac. \
The exit status is 3.",
    },
    CodeInfo {
        code: "E1005",
        title: "an observed event is not possible here",
        explanation: "The executive was told that nature ended a token that is not nature's, has not \
started, has already ended, or ends at a time that the model does not allow from the state reached \
(outside its value's duration), or an event came before an earlier one. The controller only works \
for the world that the model describes.",
    },
    CodeInfo {
        code: "E1006",
        title: "no verdict within the limits: nothing to simulate",
        explanation: "No longer emitted: `tgac simulate` solves the plan first, and a solve \
stopped at a limit (`--timeout`, `--max-states`, `--max-memory`) before a verdict is reported with \
the solver's codes E0612-E0614 and the partial statistics (exit status 3): there is no controller \
to run. Raise the limit.",
    },
    CodeInfo {
        code: "E1008",
        title: "the STNU dispatcher has no time-optimal form",
        explanation: "`tgac simulate --controller stnu --objective time` asks for a time-optimal \
controller from the STNU path, which has none: its dispatcher executes every point as early as it \
may, and it is not synthesised against a time bound. Use `--controller zones --objective time`.",
    },
    CodeInfo {
        code: "W1001",
        title: "--gantt without a plan",
        explanation: "`--gantt FILE.svg` draws the plan; `tgac solve NET.json` solves a network \
file, which holds no plan, so no chart is drawn. Solve the domain and the plan instead.",
    },
    CodeInfo {
        code: "W1026",
        title: "the strategy file's name and form disagree",
        explanation: "`--strategy FILE.json` writes JSON and any other name the text form, unless \
`--strategy-format` says otherwise. When it does (`--strategy s.json --strategy-format tiga`, or \
`--strategy s.txt --strategy-format json`), the file is written in the form asked for, and tools \
that go by the name will misread it. `simulate` and `execute` go by the content and read it either \
way; rename the file to match its form.",
    },
    CodeInfo {
        code: "E1007",
        title: "internal error: a run does not progress",
        explanation: "A simulated run took more than the step limit of moves without reaching the \
end of the plan, or the controller waited for nature while nature had nothing left to do. A checked \
controller always makes progress, so this is a bug of tgac. The exit status is 3.",
    },
    CodeInfo {
        code: "E1009",
        title: "the STNU dispatcher does not run resource tokens of their own",
        explanation: "The STNU dispatcher runs the plan by its tokens' ends; a resource token \
that equals a state variable's token is run by that token. A resource token that equals none (a \
requirement `DURING` a token, or with start-start bounds) has a start and an end of its own, which \
the zones' controller runs on the token's own automaton (docs/resources.md, *The resource \
observer*) and the dispatcher does not. `tgac simulate` and `tgac execute` without `--controller \
stnu` take the zones' controller for such a plan; use `--controller zones`.",
    },
];
